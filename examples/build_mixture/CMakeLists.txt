if(TARGET sphdem::vtk)
  # Maintainer tool: regenerates data/rocks/ from ../shared/data/rocks (see data/rocks/README.md).
  add_executable(decimate_rocks decimate_rocks.cpp)
  target_link_libraries(decimate_rocks PRIVATE sphdem::vtk sphdem_project_options)
endif()
