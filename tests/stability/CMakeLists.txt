# Stability at the extremes (issue 15 part 2), `ctest -L stability`: each case runs to its end
# with finite, physically bounded results or stops at once with a one-line error naming the
# input and the limit. Tiny scenes (2D columns of 50 particles, a 3D bed of a few hundred),
# seconds each in Release. Serial backend (TBB where found, for the cases that name it).
sphdem_add_test(NAME sphdem_stability_tests
  SOURCES soil_extremes_tests.cpp dem_extremes_tests.cpp scene_extremes_tests.cpp
  LINK $<TARGET_NAME_IF_EXISTS:sphdem::tbb>
  LABELS stability)
