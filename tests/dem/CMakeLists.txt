# Fast unit tests (also run under ASan/UBSan in CI): contact laws, builders, backends.
sphdem_add_test(NAME sphdem_dem_tests
  SOURCES contact_tests.cpp backend_tests.cpp mesh_body_tests.cpp energy_tests.cpp
  LINK $<TARGET_NAME_IF_EXISTS:sphdem::tbb>
  LABELS unit)

# Rigid-body dynamics and SPH-DEM coupling: seconds to a minute in Release, so verification.
sphdem_add_test(NAME sphdem_dem_verification_tests
  SOURCES body_tests.cpp coupling_tests.cpp subcycling_tests.cpp
  LINK $<TARGET_NAME_IF_EXISTS:sphdem::tbb>
  LABELS verification)

if(TARGET sphdem::thrust_tbb)
  sphdem_add_test(NAME sphdem_dem_thrust_tbb_tests
    SOURCES thrust_tbb_tests.cpp
    LINK sphdem::thrust_tbb
    LABELS unit)
  sphdem_add_test(NAME sphdem_dem_thrust_tbb_coupled_tests
    SOURCES thrust_tbb_coupled_tests.cpp
    LINK sphdem::thrust_tbb
    LABELS verification)
endif()

# Built where nvcc is found; run on the GPU machine.
if(SPHDEM_HAVE_CUDA)
  add_executable(sphdem_dem_cuda_tests cuda_tests.cu)
  target_link_libraries(sphdem_dem_cuda_tests PRIVATE sphdem::cuda doctest::doctest sphdem_doctest_main)
  target_compile_features(sphdem_dem_cuda_tests PRIVATE cxx_std_17 cuda_std_17)
endif()

# Energy bound and leak-free walls where bodies act (issue 13): seconds in Release.
sphdem_add_test(NAME sphdem_dem_energy_bound_tests
  SOURCES energy_bound_tests.cpp
  LABELS verification)
