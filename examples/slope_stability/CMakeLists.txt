if(TARGET sphdem::io)
  add_executable(slope_stability slope_stability.cpp)
  target_link_libraries(slope_stability PRIVATE sphdem::io sphdem_project_options)
endif()
