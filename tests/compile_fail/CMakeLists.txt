# Compile-fail tests of the policy contracts (docs/design.md, "Policy contracts"). Each
# *.cpp here is one ctest (labels unit, compile_fail) that compiles the file with the
# project's compiler, C++17 and include paths (-fsyntax-only, so templates are instantiated
# but nothing is linked) and passes only if
#   - its first line is `// expect: <regex>`: compilation FAILS and the compiler's output
#     matches the CMake regular expression <regex> (no semicolons), or
#   - its first line is `// expect-compile`: it compiles (a positive control: it proves that
#     the command itself works, so a failure above is the contract's, not a missing path).
# New files join at the next configure (CONFIGURE_DEPENDS).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  message(STATUS "sphdem: compile-fail tests need a GCC- or Clang-style compiler (-fsyntax-only); skipped")
  return()
endif()

file(GLOB _cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(SORT _cases)

# The include paths as the library's consumers get them (generator expressions evaluated).
set(_config ${CMAKE_CURRENT_BINARY_DIR}/compile_fail_config.cmake)
file(GENERATE OUTPUT ${_config} CONTENT
"set(CF_CXX \"${CMAKE_CXX_COMPILER}\")
set(CF_STD \"${CMAKE_CXX17_STANDARD_COMPILE_OPTION}\")
set(CF_IMPLICIT \"${CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES}\")
set(CF_INCLUDES \"$<TARGET_PROPERTY:sphdem::sphdem,INTERFACE_INCLUDE_DIRECTORIES>;$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>\")
")

foreach(src IN LISTS _cases)
  get_filename_component(name ${src} NAME_WE)
  add_test(NAME compile_fail_${name}
           COMMAND ${CMAKE_COMMAND} -DSRC=${src} -DCONFIG=${_config} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_compile_fail.cmake)
  set_tests_properties(compile_fail_${name} PROPERTIES LABELS "unit;compile_fail" TIMEOUT 120)
endforeach()
