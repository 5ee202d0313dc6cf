if(TARGET sphdem::io)
  add_executable(hertz_impact hertz_impact.cpp)
  target_compile_definitions(hertz_impact PRIVATE SPHDEM_EXAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(hertz_impact PRIVATE sphdem::io sphdem_project_options)
endif()

if(COMMAND sphdem_add_smoke_test)
  sphdem_add_smoke_test(NAME hertz_impact DRIVER hertz_impact
    ARGS --set contact.damping=kuwabara_kono --set impact.speed=2.0
    KEYS contact_time_s max_overlap_m max_force_n restitution particles steps simulated_s wall_s
    FILES summary.json energy.csv contact.csv)
endif()
