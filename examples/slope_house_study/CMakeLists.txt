if(TARGET sphdem::io)
  add_executable(slope_house_study slope_house_study.cpp)
  target_compile_definitions(slope_house_study PRIVATE SPHDEM_EXAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(slope_house_study PRIVATE sphdem::io sphdem_project_options)
  if(TARGET slope_house)
    add_dependencies(slope_house_study slope_house)
    if(COMMAND sphdem_add_smoke_test)
      sphdem_add_smoke_test(NAME slope_house_study DRIVER slope_house_study
        ARGS --set "study.driver=\"$<TARGET_FILE:slope_house>\"" --set "study.contents=[0.0, 0.05]" --set study.seeds=1
             --set "study.set=[\"resolution.dx=1.2\", \"time.end=0.05\", \"time.settle=0.01\"]"
        KEYS runs
        FILES summary.json peaks.csv)
    endif()
  endif()
endif()
