# terrain_landslide.cpp: scene, model and report (host, g++); simulate.hpp: the simulation,
# the same code instantiated once per backend (simulate_tbb.cpp, simulate_cuda.cu).
set(TL_DEFS SPHDEM_DATA_DIR="${PROJECT_SOURCE_DIR}/data" SPHDEM_EXAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# The host file does not depend on the backend: compiled once for both drivers.
if(TARGET sphdem::io AND (TARGET sphdem::tbb OR SPHDEM_HAVE_CUDA))
  add_library(terrain_landslide_host OBJECT terrain_landslide.cpp)
  target_link_libraries(terrain_landslide_host PRIVATE sphdem::io sphdem_project_options)
  target_compile_definitions(terrain_landslide_host PRIVATE ${TL_DEFS})
endif()
if(TARGET sphdem::io AND TARGET sphdem::tbb)
  add_executable(terrain_landslide simulate_tbb.cpp ../common/backend_tbb.cpp)
  target_link_libraries(terrain_landslide PRIVATE terrain_landslide_host sphdem::io sphdem::tbb sphdem_project_options)
  target_compile_definitions(terrain_landslide PRIVATE ${TL_DEFS})
  if(COMMAND sphdem_add_smoke_test)
    # The physical gates are enforced (energy-consistent terrain walls, docs/validation.md:
    # balance 4.3 % against 5 % here). Volume-equivalent rock sizes: the default (a + b) / 2
    # gives 28 rocks below the 20 m spacing, one particle each, and a balance of 5.07 %.
    sphdem_add_smoke_test(NAME terrain_landslide DRIVER terrain_landslide
      ARGS --set resolution.dx=20 --set time.end=0.3 --set time.settle=0.05
           --set rocks.content=0.05 --set slide.thickness=90 --set rocks.size_definition=equivalent
      KEYS runout_m max_speed_mps gate_house_peak_impact_force_n gate_house_peak_impact_load_n gate_house_peak_over_weight
           camp_peak_impact_force_n mixing_plant_peak_impact_force_n particles steps simulated_s wall_s
      FILES summary.json energy.csv soil.pvd dem.pvd impact_force.csv time_series.csv deposit.csv)
  endif()
endif()
# The same driver on exec::Cuda, built where nvcc is found; runs on the GPU machine.
# No smoke test: CI has no GPU.
if(TARGET sphdem::io AND SPHDEM_HAVE_CUDA)
  add_executable(terrain_landslide_cuda simulate_cuda.cu ../common/backend_cuda.cu)
  target_link_libraries(terrain_landslide_cuda PRIVATE terrain_landslide_host sphdem::io sphdem::cuda sphdem_project_options)
  target_compile_features(terrain_landslide_cuda PRIVATE cxx_std_17 cuda_std_17)
  if(SPHDEM_CUDA_ASYNC_DRIVERS)
    target_compile_definitions(terrain_landslide_cuda PRIVATE SPHDEM_CUDA_ASYNC_DRIVERS=1)
  endif()
  target_compile_definitions(terrain_landslide_cuda PRIVATE ${TL_DEFS})
endif()
