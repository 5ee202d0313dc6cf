if(TARGET sphdem::io)
  add_executable(rock_impact rock_impact.cpp)
  target_compile_definitions(rock_impact PRIVATE SPHDEM_EXAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(rock_impact PRIVATE sphdem::io $<TARGET_NAME_IF_EXISTS:sphdem::tbb> sphdem_project_options)
  # The scanned stones of data/rocks (rocks.library overrides).
  target_compile_definitions(rock_impact PRIVATE SPHDEM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()

if(COMMAND sphdem_add_smoke_test)
  sphdem_add_smoke_test(NAME rock_impact DRIVER rock_impact
    ARGS --set resolution.dx=0.1 --set rocks.count=1 --set rocks.radius=0.1 --set soil.height=0.3 --set time.end=0.05 --set time.frames=2
    KEYS peak_impact_force_n peak_impact_time_s particles steps simulated_s wall_s
    FILES summary.json energy.csv impact_force.csv soil.pvd dem_particles.pvd bodies.pvd boundary.pvd)
endif()
