# doctest's main, compiled once for every test executable (it took 5-10 s per executable).
function(sphdem_add_doctest_main)
  add_library(sphdem_doctest_main OBJECT ${PROJECT_SOURCE_DIR}/tests/doctest_main.cpp)
  target_link_libraries(sphdem_doctest_main PRIVATE doctest::doctest sphdem_project_options)
endfunction()

# sphdem_add_test(NAME name SOURCES a.cpp ... [LINK targets...] [LABELS labels...] [NO_UNITY]
#                 [OWN_MAIN])
# One doctest executable per call, registered in CTest with the given labels, linked with
# the shared doctest main unless OWN_MAIN (a source defines it). NO_UNITY: its sources are
# compiled apart (they define the same helper names).
function(sphdem_add_test)
  cmake_parse_arguments(T "NO_UNITY;OWN_MAIN" "NAME" "SOURCES;LINK;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE sphdem::sphdem doctest::doctest sphdem_project_options ${T_LINK})
  if(NOT T_OWN_MAIN)
    target_link_libraries(${T_NAME} PRIVATE sphdem_doctest_main)
  endif()
  # One translation unit per test executable: its sources instantiate the same solvers, and
  # compiling them together took a third of the time of compiling them apart (tests/dem).
  if(SPHDEM_UNITY_TESTS AND NOT T_NO_UNITY)
    set_target_properties(${T_NAME} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
  # The sanitizer build runs only the unit tests: the others are defined (so callers can
  # still set their properties) but not built or registered.
  if(SPHDEM_SANITIZE AND NOT "unit" IN_LIST T_LABELS)
    set_target_properties(${T_NAME} PROPERTIES EXCLUDE_FROM_ALL TRUE)
    return()
  endif()
  add_test(NAME ${T_NAME} COMMAND ${T_NAME})
  if(T_LABELS)
    set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

# sphdem_add_smoke_test(NAME name DRIVER target [ARGS driver args...]
#                       [KEYS summary keys...] [FILES output files...])
# Runs an example driver at a tiny setting and checks its outputs (label smoke).
function(sphdem_add_smoke_test)
  cmake_parse_arguments(S "" "NAME;DRIVER" "ARGS;KEYS;FILES" ${ARGN})
  if(NOT TARGET sphdem_check_outputs OR NOT TARGET ${S_DRIVER})
    return()
  endif()
  set(check_args --out ${CMAKE_BINARY_DIR}/smoke/${S_NAME})
  foreach(k ${S_KEYS})
    list(APPEND check_args --key ${k})
  endforeach()
  foreach(f ${S_FILES})
    list(APPEND check_args --file ${f})
  endforeach()
  add_test(NAME smoke_${S_NAME} COMMAND sphdem_check_outputs ${check_args} -- $<TARGET_FILE:${S_DRIVER}> ${S_ARGS})
  set_tests_properties(smoke_${S_NAME} PROPERTIES LABELS smoke WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

# sphdem_add_header_check(name sources [links...])
# A static library of generated units that each include one header twice: the header
# compiles alone and is include-guarded. Never merged into a unity unit (that would hide a
# missing include), built at -O0 (only compiling matters) and left out of the sanitizer
# build, which only runs tests.
function(sphdem_add_header_check name sources)
  if(NOT sources)
    return()
  endif()
  add_library(${name} STATIC ${sources})
  target_link_libraries(${name} PRIVATE sphdem::sphdem sphdem_project_options ${ARGN})
  target_compile_options(${name} PRIVATE -O0)
  set_target_properties(${name} PROPERTIES UNITY_BUILD OFF)
  if(SPHDEM_SANITIZE)
    set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL TRUE)
  endif()
endfunction()
