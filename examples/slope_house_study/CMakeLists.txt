if(TARGET sphdem::io)
  add_executable(slope_house_study slope_house_study.cpp)
  target_link_libraries(slope_house_study PRIVATE sphdem::io sphdem_project_options)
endif()
