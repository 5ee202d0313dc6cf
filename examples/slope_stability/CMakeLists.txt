if(TARGET sphdem::io)
  add_executable(slope_stability slope_stability.cpp)
  target_compile_definitions(slope_stability PRIVATE SPHDEM_EXAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(slope_stability PRIVATE sphdem::io sphdem_project_options)
endif()

if(COMMAND sphdem_add_smoke_test)
  sphdem_add_smoke_test(NAME slope_stability_fk DRIVER slope_stability
    ARGS --scene examples/slope_stability/fredlund_krahn.toml
    KEYS fs circle_xc circle_yc circle_r slices FILES summary.json slices.csv)
  sphdem_add_smoke_test(NAME slope_stability_search DRIVER slope_stability
    ARGS --set search.nx=7 --set search.ny=7 --set search.nr=7
    KEYS fs circle_xc circle_yc circle_r slices FILES summary.json)
endif()
