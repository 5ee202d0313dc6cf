if(TARGET sphdem::io)
  add_executable(build_mixture build_mixture.cpp)
  target_compile_definitions(build_mixture PRIVATE SPHDEM_EXAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(build_mixture PRIVATE sphdem::io sphdem_project_options)
  # Finds the carried rock library from the build tree; installed or moved binaries take
  # rocks.library or run from the source root (data/rocks).
  target_compile_definitions(build_mixture PRIVATE SPHDEM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()

if(TARGET sphdem::vtk)
  # Maintainer tool: regenerates data/rocks/ from the original scans (see data/rocks/SOURCES.md).
  add_executable(decimate_rocks decimate_rocks.cpp)
  target_link_libraries(decimate_rocks PRIVATE sphdem::vtk sphdem_project_options)
endif()

if(COMMAND sphdem_add_smoke_test)
  sphdem_add_smoke_test(NAME build_mixture DRIVER build_mixture
    ARGS --set particles.dx=0.5 --set rocks.content=0.05 --set particles.side_walls=false
    KEYS rock_content_target rock_content_achieved rocks soil_particles particles
    FILES summary.json soil.pvd rocks.pvd boundary.pvd rock_meshes.vtp model.json)
endif()
