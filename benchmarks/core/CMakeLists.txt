# Core micro-benchmarks (Google Benchmark): kernels, cell-grid build, density sweep.
# The CUDA counterpart, cuda_bench.cu, is self-timing (the GPU machine has no
# libbenchmark); it is built here when nvcc is found and run on the GPU machine.
set(_srcs core_bench.cpp)
set(_links sphdem::sphdem benchmark::benchmark sphdem_project_options)
if(TARGET sphdem::thrust_tbb)
  list(APPEND _srcs thrust_bench.cpp)
  list(APPEND _links sphdem::thrust_tbb)
elseif(TARGET sphdem::tbb)
  list(APPEND _links sphdem::tbb)
endif()
add_executable(sphdem_core_bench ${_srcs})
target_link_libraries(sphdem_core_bench PRIVATE ${_links})
if(TARGET sphdem::thrust_tbb)
  target_compile_definitions(sphdem_core_bench PRIVATE SPHDEM_BENCH_THRUST=1)
endif()

if(SPHDEM_HAVE_CUDA)
  add_executable(sphdem_cuda_bench cuda_bench.cu)
  target_link_libraries(sphdem_cuda_bench PRIVATE sphdem::cuda)
  target_compile_features(sphdem_cuda_bench PRIVATE cxx_std_17 cuda_std_17)
endif()
