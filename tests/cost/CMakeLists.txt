# What a scene pays for (issue 15 part 4): bytes of each policy against the heap, and a
# soil-only scene through the coupled solver with no body (same arrays, same bits).
# Its own binary: heap_counter.hpp replaces the global operator new. Not under the
# sanitizers (they replace it too), hence the verification label.
sphdem_add_test(NAME sphdem_cost_tests
  SOURCES memory_tests.cpp
  OWN_MAIN
  LINK $<TARGET_NAME_IF_EXISTS:sphdem::tbb>
  LABELS verification cost)
