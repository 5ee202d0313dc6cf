sphdem_add_test(NAME sphdem_core_tests
  SOURCES kernel_tests.cpp backend_host_tests.cpp
  LINK $<TARGET_NAME_IF_EXISTS:sphdem::tbb>
  LABELS unit)

if(TARGET sphdem::thrust_tbb)
  sphdem_add_test(NAME sphdem_thrust_tbb_tests
    SOURCES thrust_tbb_tests.cpp
    LINK sphdem::thrust_tbb
    LABELS unit)
endif()

# The CI sanitizer pass is a Debug build, where unoptimised Eigen makes the
# brute-force neighbor references take minutes; -O1 keeps ASan/UBSan useful
# and brings them to seconds.
foreach(t sphdem_core_tests sphdem_thrust_tbb_tests)
  if(TARGET ${t})
    target_compile_options(${t} PRIVATE $<$<CONFIG:Debug>:-O1>)
  endif()
endforeach()

# Built in CI with nvcc (no GPU there); run on the GPU machine.
if(SPHDEM_HAVE_CUDA)
  add_executable(sphdem_cuda_tests cuda_tests.cu)
  target_link_libraries(sphdem_cuda_tests PRIVATE sphdem::cuda doctest::doctest sphdem_doctest_main)
  target_compile_features(sphdem_cuda_tests PRIVATE cxx_std_17 cuda_std_17)
endif()

# Every public header of the core areas compiles on its own, and twice in one
# translation unit (include guard), under the project's warnings. One generated
# TU per header, built at -O0 into static libraries that nothing links: the
# build is the test. Headers needing an optional component get its target.
set(_inc ${PROJECT_SOURCE_DIR}/include)
file(GLOB_RECURSE _headers RELATIVE ${_inc} CONFIGURE_DEPENDS
  ${_inc}/sphdem/core/*.hpp ${_inc}/sphdem/exec/*.hpp ${_inc}/sphdem/kernel/*.hpp
  ${_inc}/sphdem/neighbor/*.hpp ${_inc}/sphdem/sph/*.hpp)
list(APPEND _headers sphdem/sphdem.hpp)
list(REMOVE_ITEM _headers sphdem/exec/cuda.hpp)  # needs nvcc: covered by sphdem_cuda_tests
set(_plain "")
set(_tbb "")
set(_thrust "")
foreach(h IN LISTS _headers)
  string(MAKE_C_IDENTIFIER "${h}" id)
  set(tu ${CMAKE_CURRENT_BINARY_DIR}/self_contained/${id}.cpp)
  file(CONFIGURE OUTPUT ${tu} CONTENT "#include <${h}>\n#include <${h}>\n")
  if(h STREQUAL "sphdem/exec/tbb.hpp")
    list(APPEND _tbb ${tu})
  elseif(h STREQUAL "sphdem/exec/thrust.hpp")
    list(APPEND _thrust ${tu})
  elseif(h STREQUAL "sphdem/neighbor/kdtree.hpp" AND NOT nanoflann_FOUND)
  else()
    list(APPEND _plain ${tu})
  endif()
endforeach()
sphdem_add_header_check(sphdem_headers_self_contained "${_plain}")
if(TARGET sphdem::tbb)
  sphdem_add_header_check(sphdem_headers_self_contained_tbb "${_tbb}" sphdem::tbb)
endif()
if(TARGET sphdem::thrust_tbb)
  sphdem_add_header_check(sphdem_headers_self_contained_thrust "${_thrust}" sphdem::thrust_tbb)
endif()
