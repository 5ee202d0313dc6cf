# Bad-input cases (label bad_input): each runs a driver through its command line on one bad
# input and checks the refusal (check_bad_input.cpp: non-zero exit, no signal or sanitizer
# report, one stderr line matching the expected message, earlier outputs untouched). The cases
# live in cases.cmake; the drivers are defined after tests/, so the cases are registered at the
# end of the top-level directory, where every driver target exists (a missing one is skipped).
if(TARGET sphdem::io)
  sphdem_add_test(NAME sphdem_bad_input_reader_tests SOURCES reader_tests.cpp
    LINK sphdem::io LABELS "unit;bad_input")
  target_compile_definitions(sphdem_bad_input_reader_tests PRIVATE
    SPHDEM_BAD_INPUT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/inputs" SPHDEM_FUZZ_DIR="${PROJECT_SOURCE_DIR}/fuzz")
endif()
if(NOT (TARGET sphdem::io AND SPHDEM_BUILD_EXAMPLES) OR SPHDEM_SANITIZE)
  return()
endif()
add_executable(sphdem_check_bad_input check_bad_input.cpp)
target_link_libraries(sphdem_check_bad_input PRIVATE nlohmann_json::nlohmann_json sphdem_project_options)

set(SPHDEM_BAD_INPUT_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "bad-input fixtures")

# sphdem_bad_input(NAME n DRIVER target EXPECT regex [FSIZE_KB k] [TIMEOUT s] [NO_PREFILL]
#                  [VALID_JSON] ARGS driver args...)
# "--out @OUT@" is appended unless ARGS name --out or --restart; @IN@ is the fixture folder inputs/.
function(sphdem_bad_input)
  cmake_parse_arguments(B "NO_PREFILL;VALID_JSON" "NAME;DRIVER;EXPECT;FSIZE_KB;TIMEOUT" "ARGS" ${ARGN})
  if(NOT TARGET ${B_DRIVER})
    return()
  endif()
  set(args "")
  foreach(a IN LISTS B_ARGS)
    string(REPLACE "@IN@" "${SPHDEM_BAD_INPUT_DIR}/inputs" a "${a}")
    list(APPEND args "${a}")
  endforeach()
  if(NOT "--out" IN_LIST args AND NOT "--restart" IN_LIST args)
    list(APPEND args --out @OUT@)
  endif()
  set(opts "")
  if(B_NO_PREFILL)
    list(APPEND opts --no-prefill)
  endif()
  if(B_VALID_JSON)
    list(APPEND opts --valid-json)
  endif()
  if(B_FSIZE_KB)
    list(APPEND opts --fsize-kb ${B_FSIZE_KB})
  endif()
  if(NOT B_TIMEOUT)
    set(B_TIMEOUT 120)
  endif()
  add_test(NAME bad_input_${B_NAME}
    COMMAND sphdem_check_bad_input --out ${CMAKE_BINARY_DIR}/bad_input/${B_NAME} --expect "${B_EXPECT}"
            --timeout ${B_TIMEOUT} ${opts} -- $<TARGET_FILE:${B_DRIVER}> ${args})
  set_tests_properties(bad_input_${B_NAME} PROPERTIES LABELS bad_input WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

cmake_language(EVAL CODE
  "cmake_language(DEFER DIRECTORY [[${PROJECT_SOURCE_DIR}]] CALL include [[${CMAKE_CURRENT_SOURCE_DIR}/cases.cmake]])")
