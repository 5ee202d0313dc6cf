# slope_house.cpp: scene, model and report (host, g++); simulate.hpp: the simulation, the
# same code instantiated once per backend (simulate_tbb.cpp, simulate_cuda.cu).
set(SH_DEFS SPHDEM_DATA_DIR="${PROJECT_SOURCE_DIR}/data" SPHDEM_EXAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# The host file does not depend on the backend: compiled once for both drivers.
if(TARGET sphdem::io AND (TARGET sphdem::tbb OR SPHDEM_HAVE_CUDA))
  add_library(slope_house_host OBJECT slope_house.cpp)
  target_link_libraries(slope_house_host PRIVATE sphdem::io sphdem_project_options)
  target_compile_definitions(slope_house_host PRIVATE ${SH_DEFS})
endif()
if(TARGET sphdem::io AND TARGET sphdem::tbb)
  add_executable(slope_house simulate_tbb.cpp ../common/backend_tbb.cpp)
  target_link_libraries(slope_house PRIVATE slope_house_host sphdem::io sphdem::tbb sphdem_project_options)
  target_compile_definitions(slope_house PRIVATE ${SH_DEFS})
  if(COMMAND sphdem_add_smoke_test)
    sphdem_add_smoke_test(NAME slope_house DRIVER slope_house
      ARGS --set resolution.dx=1.2 --set time.end=0.1 --set time.settle=0.02 --set rocks.content=0.05
      KEYS peak_impact_force_n peak_impact_time_s peak_impact_load_n runout_m max_speed_mps house_displacement_m house_tilt_deg
           rock_content_achieved particles steps wall_s
      FILES summary.json energy.csv soil.pvd dem.pvd impact_force.csv time_series.csv)
    # The open layout (slope.layout = "open"): the same slide beside ground and scarps, no walls.
    sphdem_add_smoke_test(NAME slope_house_open DRIVER slope_house
      ARGS --set slope.layout=open --set resolution.dx=1.2 --set time.end=0.1 --set time.settle=0.02 --set rocks.content=0.05
      KEYS slope_layout peak_impact_force_n runout_m max_speed_mps house_displacement_m body_volume_m3 slope_width_m
           boundary_particles particles steps wall_s
      FILES summary.json energy.csv soil.pvd dem.pvd impact_force.csv time_series.csv)
  endif()
endif()
# The same driver on exec::Cuda, built where nvcc is found; runs on the GPU machine
# (scripts/device_study.sh). No smoke test: CI has no GPU.
if(TARGET sphdem::io AND SPHDEM_HAVE_CUDA)
  add_executable(slope_house_cuda simulate_cuda.cu ../common/backend_cuda.cu)
  target_link_libraries(slope_house_cuda PRIVATE slope_house_host sphdem::io sphdem::cuda sphdem_project_options)
  target_compile_features(slope_house_cuda PRIVATE cxx_std_17 cuda_std_17)
  if(SPHDEM_CUDA_ASYNC_DRIVERS)
    target_compile_definitions(slope_house_cuda PRIVATE SPHDEM_CUDA_ASYNC_DRIVERS=1)
  endif()
  target_compile_definitions(slope_house_cuda PRIVATE ${SH_DEFS})
endif()
