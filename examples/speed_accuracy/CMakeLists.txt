# The speed-accuracy study (README.md): the rock-on-a-bed driver and a quick run of the study.
if(TARGET sphdem::io AND TARGET sphdem::tbb)
  add_executable(rock_bed rock_bed.cpp)
  target_include_directories(rock_bed PRIVATE ${PROJECT_SOURCE_DIR}/tests/dem)
  target_link_libraries(rock_bed PRIVATE sphdem::io sphdem::tbb sphdem_project_options)
endif()

# `ctest -L accuracy`: two Hertz runs through study.py, the plot, and a second pass that must
# find every run done (resuming). Needs a python3 with matplotlib (scripts/setup.sh installs it).
if(BUILD_TESTING OR SPHDEM_BUILD_TESTS)
  find_program(SPHDEM_PLOT_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(SPHDEM_PLOT_PYTHON AND TARGET hertz_impact)
    execute_process(COMMAND ${SPHDEM_PLOT_PYTHON} -c "import matplotlib" RESULT_VARIABLE sphdem_no_mpl OUTPUT_QUIET ERROR_QUIET)
    if(sphdem_no_mpl EQUAL 0)
      set(d ${CMAKE_BINARY_DIR}/accuracy_smoke)
      set(study ${SPHDEM_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/study.py --smoke --build ${CMAKE_BINARY_DIR}
                --out ${d}/runs --csv ${d}/smoke.csv --plots ${d})
      string(REPLACE ";" " " study "${study}")
      add_test(NAME speed_accuracy_smoke
               COMMAND /bin/sh -c "rm -rf ${d} && ${study} && ${study} --expect-done --no-plots && test -s ${d}/speed_accuracy_hertz.png && test -s ${d}/speed_accuracy_tables.md")
      set_tests_properties(speed_accuracy_smoke PROPERTIES LABELS accuracy TIMEOUT 120)
    endif()
  endif()
endif()

if(COMMAND sphdem_add_smoke_test)
  sphdem_add_smoke_test(NAME rock_bed DRIVER rock_bed
    ARGS --set time.end=0.05 --set numerics.threads=2
    KEYS settled_depth_m energy_balance_error particles steps simulated_s wall_s
    FILES summary.json)
endif()
