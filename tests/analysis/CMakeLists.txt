# Observers (include/sphdem/analysis): impact recorder, peaks, fronts, speed and force peaks.
sphdem_add_test(NAME sphdem_analysis_tests
  SOURCES analysis_tests.cpp
  LABELS unit)
