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
