# Soil solver tests (issue 3). Unit: constitutive point tests and solver
# mechanics (seconds). Verification: geostatic column and column collapses
# against published numbers (docs/validation.md), coarse resolution.
sphdem_add_test(NAME sphdem_soil_unit_tests
  SOURCES constitutive_tests.cpp solver_tests.cpp mu_i_tests.cpp terms_tests.cpp
  LINK $<TARGET_NAME_IF_EXISTS:sphdem::tbb>
  LABELS unit)

sphdem_add_test(NAME sphdem_soil_verification_tests
  SOURCES geostatic_tests.cpp collapse_tests.cpp
  LINK $<TARGET_NAME_IF_EXISTS:sphdem::tbb>
  LABELS verification)
# Tall column a = 2, mu(I) against Drucker-Prager at the same static cone (docs/accuracy.md).
sphdem_add_test(NAME sphdem_soil_tall_column_tests
  SOURCES tall_column_tests.cpp
  LINK $<TARGET_NAME_IF_EXISTS:sphdem::tbb>
  LABELS verification)

# The experimental Bui 2008 surface (data/validation) for collapse_tests.cpp.
target_compile_definitions(sphdem_soil_verification_tests PRIVATE SPHDEM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

if(TARGET sphdem::thrust_tbb)
  sphdem_add_test(NAME sphdem_soil_thrust_tbb_tests
    SOURCES thrust_tbb_collapse_tests.cpp
    LINK sphdem::thrust_tbb
    LABELS unit)
endif()

# 3D collapse on the GPU against the Serial backend: built with nvcc in CI
# (no GPU there), run on the GPU machine.
if(SPHDEM_HAVE_CUDA)
  add_executable(sphdem_soil_cuda_collapse cuda_collapse.cu)
  target_link_libraries(sphdem_soil_cuda_collapse PRIVATE sphdem::cuda)
  target_compile_features(sphdem_soil_cuda_collapse PRIVATE cxx_std_17 cuda_std_17)
endif()
