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

# scripts/combine_study.py on the 21 paper-resolution runs alone must give the table that
# slope_house_study gave for them (docs/results.md: peaks and spreads 11 / 19 / 24 kN).
find_program(SPHDEM_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SPHDEM_DEBIAN_PYTHON)
  set(_combine "${SPHDEM_DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/combine_study.py --prior ${CMAKE_CURRENT_SOURCE_DIR}/paper_resolution_21_runs.csv --out ${CMAKE_CURRENT_BINARY_DIR}/combine_21")
  add_test(NAME combine_study_21_runs
    COMMAND bash -c "table=$(${_combine} 2>/dev/null) && echo \"$table\" && grep -qF '| 5 % | 7 | 426; 427 kN [413-443] | 418-432 kN | 11 kN' <<< \"$table\" && grep -qF '| 10 % | 7 | 432; 428 kN [414-473] | 422-432 kN | 19 kN' <<< \"$table\" && grep -qF '| 15 % | 6 | 436; 436 kN [404-477] | 425-439 kN | 24 kN' <<< \"$table\"")
  set_tests_properties(combine_study_21_runs PROPERTIES LABELS smoke)
endif()
