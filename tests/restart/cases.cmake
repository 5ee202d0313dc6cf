# The kill/restart cases (see CMakeLists.txt). Each time loop lasts a few seconds after its
# first checkpoint (0.2 s of wall time), so the random kill lands inside it on a fast machine. Threads are fixed (numerics.threads or
# SPHDEM_THREADS = 2) so that TBB's results are bit-identical from run to run.

# sphdem_restart_test(NAME n DRIVER target [MAX_DELAY s] [OPTS script options...] ARGS driver args...)
function(sphdem_restart_test)
  cmake_parse_arguments(R "" "NAME;DRIVER;MAX_DELAY" "OPTS;ARGS" ${ARGN})
  if(NOT TARGET ${R_DRIVER})
    return()
  endif()
  if(NOT R_MAX_DELAY)
    set(R_MAX_DELAY 2)
  endif()
  add_test(NAME restart_${R_NAME}
    COMMAND ${SPHDEM_RESTART_PYTHON} ${SPHDEM_RESTART_DIR}/kill_restart.py --work ${CMAKE_BINARY_DIR}/restart/${R_NAME}
            --max-delay ${R_MAX_DELAY} ${R_OPTS} -- $<TARGET_FILE:${R_DRIVER}> ${R_ARGS})
  set_tests_properties(restart_${R_NAME} PROPERTIES LABELS restart TIMEOUT 600 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

sphdem_restart_test(NAME column_collapse DRIVER column_collapse MAX_DELAY 1
  OPTS --file time_series.csv --file profile.csv --file soil.pvd --file soil_0002.vtu
  # 0.3 s: a time loop of about 1.3 s here; at 0.05 s it lasted 0.27 s, so once the step got
  # faster the kill (after the first checkpoint at 0.2 s) mostly came after the end.
  ARGS --set resolution.dx=0.01 --set time.end=0.3 --set time.frames=2 --set numerics.threads=2
       --set numerics.cfl=0.2)

sphdem_restart_test(NAME rock_impact DRIVER rock_impact MAX_DELAY 2
  OPTS --file impact_force.csv --file soil.pvd --file bodies.pvd --file dem_particles.pvd --file soil_0002.vtu
       --file bodies_0002.vtu --file dem_particles_0002.vtu
  ARGS --set resolution.dx=0.1 --set rocks.count=1 --set rocks.radius=0.1 --set soil.height=0.3 --set time.end=2.0
       --set time.frames=2 --set numerics.threads=2)

sphdem_restart_test(NAME slope_house DRIVER slope_house MAX_DELAY 2
  OPTS --env SPHDEM_THREADS=2 --file impact_force.csv --file time_series.csv --file soil.pvd --file dem.pvd
       --file soil_0004.vtu --file dem_0004.vtu --file snapshots/soil_0004.csv
  ARGS --set resolution.dx=1.2 --set time.end=4 --set time.settle=0.02 --set rocks.content=0.05 --set output.frames=4)

# A two-run study killed (with its run) during the second run, after that run's first checkpoint:
# resumed with --restart, the first run is kept and the second continues from its checkpoint.
if(TARGET slope_house)
  sphdem_restart_test(NAME slope_house_study DRIVER slope_house_study MAX_DELAY 2
    OPTS --env SPHDEM_THREADS=2 --wait-for runs/c05_s02/checkpoint.bin --killpg
         --summaries summary.json --summaries runs/c05_s01/summary.json --summaries runs/c05_s02/summary.json
         --file peaks_raw.csv --file runs/c05_s02/impact_force.csv --file runs/c05_s02/time_series.csv
    ARGS --set "study.driver=\"$<TARGET_FILE:slope_house>\"" --set "study.contents=[0.05]" --set study.seeds=2
         --set "study.set=[\"resolution.dx=1.2\", \"time.end=1.0\", \"time.settle=0.02\"]")
endif()

# One sphere on a wall, at 1e5 steps per contact time so that the run lasts long enough to be killed.
sphdem_restart_test(NAME hertz_impact DRIVER hertz_impact MAX_DELAY 1
  OPTS --file contact.csv
  ARGS --set time.steps_per_contact=100000)

# SIGTERM: the run writes a checkpoint at the next step boundary and exits with 143.
sphdem_restart_test(NAME rock_impact_sigterm DRIVER rock_impact MAX_DELAY 2
  OPTS --sigterm --file impact_force.csv --file soil.pvd --file bodies_0002.vtu
  ARGS --set resolution.dx=0.1 --set rocks.count=1 --set rocks.radius=0.1 --set soil.height=0.3 --set time.end=2.0
       --set time.frames=2 --set numerics.threads=2)

# Study 2's coarse run, gates enforced (balance 0.18 % at 8 s with the energy-consistent walls).
sphdem_restart_test(NAME terrain_landslide DRIVER terrain_landslide MAX_DELAY 3
  OPTS --env SPHDEM_THREADS=2 --file impact_force.csv --file time_series.csv --file soil_force.csv --file deposit.csv
       --file buildings.csv --file soil.pvd --file dem.pvd --file soil_0013.vtu
  ARGS --set resolution.dx=20 --set time.end=8 --set time.settle=0.05 --set rocks.content=0.05 --set slide.thickness=90)

# Killed while settling (before "settled in" is printed): the restart settles on from the
# settling checkpoint, then runs the time loop as a new run would.
sphdem_restart_test(NAME slope_house_settling DRIVER slope_house MAX_DELAY 1
  OPTS --env SPHDEM_THREADS=2 --killed-before "settled in" --file impact_force.csv --file time_series.csv
       --file soil.pvd --file soil_0002.vtu --file dem_0002.vtu
  ARGS --set resolution.dx=1.2 --set time.end=0.05 --set time.settle=0.8 --set rocks.content=0.05 --set output.frames=2)
