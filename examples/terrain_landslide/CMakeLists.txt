if(TARGET sphdem::io AND TARGET sphdem::tbb)
  add_executable(terrain_landslide terrain_landslide.cpp)
  target_link_libraries(terrain_landslide PRIVATE sphdem::io sphdem::tbb sphdem_project_options)
  target_compile_definitions(terrain_landslide PRIVATE SPHDEM_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                             SPHDEM_EXAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  if(COMMAND sphdem_add_smoke_test)
    sphdem_add_smoke_test(NAME terrain_landslide DRIVER terrain_landslide
      ARGS --set resolution.dx=20 --set time.end=0.3 --set time.settle=0.05
           --set rocks.content=0.05 --set slide.thickness=90
      KEYS runout_m max_speed_mps gate_house_peak_impact_force_n gate_house_peak_over_weight
           camp_peak_impact_force_n mixing_plant_peak_impact_force_n particles steps simulated_s wall_s
      FILES summary.json soil.pvd dem.pvd impact_force.csv time_series.csv deposit.csv)
  endif()
endif()
