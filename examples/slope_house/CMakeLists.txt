if(TARGET sphdem::io AND TARGET sphdem::tbb)
  add_executable(slope_house slope_house.cpp)
  target_link_libraries(slope_house PRIVATE sphdem::io sphdem::tbb sphdem_project_options)
  target_compile_definitions(slope_house PRIVATE SPHDEM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  if(COMMAND sphdem_add_smoke_test)
    sphdem_add_smoke_test(NAME slope_house DRIVER slope_house
      ARGS --set resolution.dx=1.2 --set time.end=0.1 --set time.settle=0.02 --set rocks.content=0.05
      KEYS peak_impact_force_n peak_impact_time_s runout_m max_speed_mps house_displacement_m house_tilt_deg
           rock_content_achieved particles steps wall_s
      FILES summary.json soil.pvd dem.pvd impact_force.csv time_series.csv)
  endif()
endif()
# The same driver on exec::Cuda, built where nvcc is found; runs on the GPU machine
# (scripts/device_study.sh). No smoke test: CI has no GPU.
if(TARGET sphdem::io AND SPHDEM_HAVE_CUDA)
  # landslide_host.cpp: the scene and summary, compiled by g++ (toml++ does not compile under nvcc).
  add_executable(slope_house_cuda slope_house_cuda.cu ../common/landslide_host.cpp)
  target_link_libraries(slope_house_cuda PRIVATE sphdem::io sphdem::cuda sphdem_project_options)
  target_compile_features(slope_house_cuda PRIVATE cxx_std_17 cuda_std_17)
  target_compile_definitions(slope_house_cuda PRIVATE SPHDEM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()
