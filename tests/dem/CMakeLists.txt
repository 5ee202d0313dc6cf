sphdem_add_test(NAME sphdem_dem_tests
  SOURCES main.cpp contact_tests.cpp
  LABELS unit)
