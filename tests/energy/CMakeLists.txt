# Energy budget (issue 13, point 1): the balance E + D - E(0) closes within 2 % of the potential
# energy released and no dissipation channel goes negative. Coarse scenes, seconds each.
sphdem_add_test(NAME sphdem_energy_tests
  SOURCES collapse_energy_tests.cpp rock_energy_tests.cpp interface_start_tests.cpp
  LINK $<TARGET_NAME_IF_EXISTS:sphdem::tbb>
  LABELS verification)
