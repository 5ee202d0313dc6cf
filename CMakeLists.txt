cmake_minimum_required(VERSION 3.21)
project(sphdem VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Header-only SPH-DEM framework for soil-rock mixture slopes")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(SPHDEM_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(SPHDEM_BUILD_EXAMPLES "Build the example drivers" ${PROJECT_IS_TOP_LEVEL})
option(SPHDEM_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(SPHDEM_ENABLE_CUDA "Build the CUDA component where nvcc is found" ON)
option(SPHDEM_WARNINGS_AS_ERRORS "Treat compiler warnings as errors in project targets" OFF)
option(SPHDEM_SANITIZE "Build project targets with AddressSanitizer and UBSan" OFF)
option(SPHDEM_CUDA_ASYNC_DRIVERS "The CUDA study drivers on exec::CudaAsync (no wait after each launch) instead of exec::Cuda" OFF)
option(SPHDEM_UNITY_TESTS "Compile each test executable as one translation unit (faster builds)" ON)

# Core: header-only, needs only Eigen.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(sphdem INTERFACE)
add_library(sphdem::sphdem ALIAS sphdem)
target_include_directories(sphdem INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(sphdem INTERFACE cxx_std_17)
target_link_libraries(sphdem INTERFACE Eigen3::Eigen)
set(SPHDEM_EXPORTED sphdem)

# Optional components, each its own INTERFACE target.
find_package(TBB CONFIG QUIET)
if(TBB_FOUND)
  add_library(sphdem_tbb INTERFACE)
  add_library(sphdem::tbb ALIAS sphdem_tbb)
  target_link_libraries(sphdem_tbb INTERFACE sphdem TBB::tbb)
  target_compile_definitions(sphdem_tbb INTERFACE SPHDEM_HAVE_TBB=1)
  set_target_properties(sphdem_tbb PROPERTIES EXPORT_NAME tbb)
  list(APPEND SPHDEM_EXPORTED sphdem_tbb)
endif()

find_package(nanoflann QUIET)
if(nanoflann_FOUND)
  target_compile_definitions(sphdem INTERFACE SPHDEM_HAVE_NANOFLANN=1)
  target_link_libraries(sphdem INTERFACE nanoflann::nanoflann)
endif()

# Thrust on the TBB device system: the device code path, compiled by g++ alone.
# Headers: the CUDA toolkit's CCCL where it is installed, else Debian's libthrust-dev and
# libcub-dev (Thrust 1.17 in /usr/include), so that CI without the toolkit runs these suites.
set(SPHDEM_CCCL_INCLUDE "" CACHE PATH
    "Thrust/CUB headers for the Thrust-on-TBB suites (empty: the CUDA toolkit's CCCL, else /usr/include)")
set(_sphdem_thrust_include "${SPHDEM_CCCL_INCLUDE}")
if(NOT _sphdem_thrust_include)
  foreach(_dir /usr/local/cuda/include/cccl /usr/local/cuda/include /usr/include)
    if(EXISTS "${_dir}/thrust/version.h")
      set(_sphdem_thrust_include "${_dir}")
      break()
    endif()
  endforeach()
endif()
if(TBB_FOUND AND _sphdem_thrust_include AND NOT EXISTS "${_sphdem_thrust_include}/thrust/version.h")
  message(WARNING "SPHDEM_CCCL_INCLUDE=${_sphdem_thrust_include} has no thrust/version.h: "
                  "the Thrust-on-TBB suites are skipped")
endif()
if(TBB_FOUND AND _sphdem_thrust_include AND EXISTS "${_sphdem_thrust_include}/thrust/version.h")
  file(STRINGS "${_sphdem_thrust_include}/thrust/version.h" _v REGEX "^#define THRUST_VERSION [0-9]+")
  string(REGEX REPLACE "^#define THRUST_VERSION ([0-9]+).*" "\\1" _v "${_v}")
  message(STATUS "sphdem: Thrust-on-TBB with Thrust ${_v} from ${_sphdem_thrust_include}")
  add_library(sphdem_thrust_tbb INTERFACE)
  add_library(sphdem::thrust_tbb ALIAS sphdem_thrust_tbb)
  # /usr/include is searched anyway; naming it with -isystem would break libstdc++'s
  # #include_next, so only other folders are added.
  if(NOT _sphdem_thrust_include STREQUAL "/usr/include")
    target_include_directories(sphdem_thrust_tbb SYSTEM INTERFACE "${_sphdem_thrust_include}")
  endif()
  target_compile_definitions(sphdem_thrust_tbb INTERFACE THRUST_DEVICE_SYSTEM=THRUST_DEVICE_SYSTEM_TBB)
  target_link_libraries(sphdem_thrust_tbb INTERFACE sphdem_tbb)
  set_target_properties(sphdem_thrust_tbb PROPERTIES EXPORT_NAME thrust_tbb)
  if(SPHDEM_SANITIZE)
    # Thrust's own TBB-system code binds null references (thrust/detail/reference.h),
    # which UBSan's null check stops on: not ours to fix. Comes after the flags of
    # sphdem_project_options in sphdem_add_test (LINK targets are listed last).
    target_compile_options(sphdem_thrust_tbb INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-fno-sanitize=null>)
  endif()
  list(APPEND SPHDEM_EXPORTED sphdem_thrust_tbb)
endif()

include(CheckLanguage)
if(SPHDEM_ENABLE_CUDA)
  check_language(CUDA)
endif()
if(SPHDEM_ENABLE_CUDA AND CMAKE_CUDA_COMPILER)
  if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
    set(CMAKE_CUDA_ARCHITECTURES 90)
  endif()
  enable_language(CUDA)
  find_package(CUDAToolkit REQUIRED)
  add_library(sphdem_cuda INTERFACE)
  add_library(sphdem::cuda ALIAS sphdem_cuda)
  target_link_libraries(sphdem_cuda INTERFACE sphdem CUDA::cudart)
  target_compile_options(sphdem_cuda INTERFACE
    $<$<COMPILE_LANGUAGE:CUDA>:--extended-lambda --expt-relaxed-constexpr -diag-suppress=20012,20011,20014>)
  target_compile_definitions(sphdem_cuda INTERFACE SPHDEM_HAVE_CUDA=1)
  set_target_properties(sphdem_cuda PROPERTIES EXPORT_NAME cuda)
  list(APPEND SPHDEM_EXPORTED sphdem_cuda)
  set(SPHDEM_HAVE_CUDA ON)
endif()

# Driver utilities (scenes, summaries, series): TOML and JSON from Debian.
find_package(tomlplusplus QUIET)
find_package(nlohmann_json 3 QUIET)
if(tomlplusplus_FOUND AND nlohmann_json_FOUND)
  add_library(sphdem_io INTERFACE)
  add_library(sphdem::io ALIAS sphdem_io)
  target_link_libraries(sphdem_io INTERFACE sphdem tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
  set_target_properties(sphdem_io PROPERTIES EXPORT_NAME io)
  list(APPEND SPHDEM_EXPORTED sphdem_io)
endif()

find_package(VTK QUIET COMPONENTS CommonCore CommonDataModel IOXML IOGeometry IOPLY FiltersCore FiltersGeneral)
if(VTK_FOUND)
  add_library(sphdem_vtk INTERFACE)
  add_library(sphdem::vtk ALIAS sphdem_vtk)
  target_link_libraries(sphdem_vtk INTERFACE sphdem ${VTK_LIBRARIES})
  target_compile_definitions(sphdem_vtk INTERFACE SPHDEM_HAVE_VTK=1)
  set_target_properties(sphdem_vtk PROPERTIES EXPORT_NAME vtk)
  list(APPEND SPHDEM_EXPORTED sphdem_vtk)
endif()

# Warnings and sanitizers for the project's own targets only (never global flags).
add_library(sphdem_project_options INTERFACE)
target_compile_options(sphdem_project_options INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic>)
# GCC 12 reports -Wfree-nonheap-object inside std::vector<Eigen::Vector3d>'s destructor once
# SoilSolver::add_wall is inlined into a caller (a false positive: the pointer is the vector's own
# allocation, offset by nothing); it comes and goes with the inliner's choices.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12)
  target_compile_options(sphdem_project_options INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-Wno-free-nonheap-object>)
endif()
if(SPHDEM_WARNINGS_AS_ERRORS)
  target_compile_options(sphdem_project_options INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-Werror>)
endif()
if(SPHDEM_SANITIZE)
  # -O1, as ASan's authors advise: at -O0 the model tests ran 276 s (0.5 s in Release), at -O1 21 s.
  # -g1 (line tables: reports keep file and line) in place of -g: one unit compiled in 99 s, not 169.
  target_compile_options(sphdem_project_options INTERFACE
    $<$<COMPILE_LANGUAGE:CXX>:-O1 -g1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined>)
  target_link_options(sphdem_project_options INTERFACE -fsanitize=address,undefined)
endif()

# Subdirectories that carry their own CMakeLists.txt join the build automatically,
# so each area (core, soil, dem, model, ...) owns its files.
function(sphdem_add_subdirs parent)
  file(GLOB children RELATIVE ${PROJECT_SOURCE_DIR}/${parent} ${PROJECT_SOURCE_DIR}/${parent}/*)
  list(SORT children)
  foreach(child ${children})
    # tests/downstream is a separate project built against the installed package.
    if(EXISTS ${PROJECT_SOURCE_DIR}/${parent}/${child}/CMakeLists.txt AND NOT child STREQUAL "downstream")
      add_subdirectory(${parent}/${child})
    endif()
  endforeach()
endfunction()

include(${PROJECT_SOURCE_DIR}/cmake/SphdemTesting.cmake)
if(SPHDEM_BUILD_TESTS)
  enable_testing()
  find_package(doctest REQUIRED)
  sphdem_add_doctest_main()
  sphdem_add_subdirs(tests)
endif()
if(SPHDEM_BUILD_EXAMPLES)
  sphdem_add_subdirs(examples)
endif()
# Reader fuzz harnesses: replay tests with the tests; libFuzzer binaries with clang on request.
option(SPHDEM_BUILD_FUZZERS "Build the libFuzzer harnesses of fuzz/ (clang, ASan + UBSan)" OFF)
if(SPHDEM_BUILD_TESTS OR SPHDEM_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(SPHDEM_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    sphdem_add_subdirs(benchmarks)
  endif()
endif()

# Install and package config.
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS ${SPHDEM_EXPORTED} EXPORT sphdemTargets)
install(EXPORT sphdemTargets NAMESPACE sphdem:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sphdem)
configure_package_config_file(cmake/sphdemConfig.cmake.in
  ${PROJECT_BINARY_DIR}/sphdemConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sphdem)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sphdemConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/sphdemConfig.cmake ${PROJECT_BINARY_DIR}/sphdemConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sphdem)
