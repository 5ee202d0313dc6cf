// The coupled solver on the device code path (Thrust on TBB, compiled by g++).
#include <doctest/doctest.h>

#include "coupled_suite.hpp"
#include "sphdem/exec/thrust.hpp"

using namespace sphdem;

TEST_CASE("thrust: coupled soil + rock momentum conserved to round-off") {
  const auto r = coupled::momentum<exec::Thrust>(150);
  CHECK(r.rock_vx < 1.9);
  CHECK(r.drift < 1e-12 * r.rock_momentum * 150);
}
