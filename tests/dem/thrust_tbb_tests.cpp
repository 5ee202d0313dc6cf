// The device code path (Thrust on TBB, compiled by g++): Hertz impacts and a clump pile.
#include <doctest/doctest.h>

#include "energy_suite.hpp"
#include "hertz_suite.hpp"
#include "load_checks.hpp"
#include "sphdem/exec/serial.hpp"
#include "sphdem/exec/thrust.hpp"
#include "substep_suite.hpp"

using namespace sphdem;
using Law = dem::HertzMindlin<dem::damping::Tsuji>;

TEST_CASE("thrust: Hertz sphere-wall and sphere-sphere within 1 %, Tsuji e within 1 %") {
  const hertz::Material granite;
  const auto w = hertz::sphere_wall<Law, exec::Thrust>(granite, 1.0, 1.0);
  CHECK(hertz::rel(w.contact_time, w.tc_ref) < 0.01);
  CHECK(hertz::rel(w.max_overlap, w.overlap_ref) < 0.01);
  CHECK(hertz::rel(w.max_force, w.force_ref) < 0.01);
  const auto s = hertz::sphere_sphere<Law, exec::Thrust>(granite, 1.0, 1.0);
  CHECK(hertz::rel(s.contact_time, s.tc_ref) < 0.01);
  CHECK(hertz::rel(s.max_force, s.force_ref) < 0.01);
  const auto e = hertz::sphere_wall<Law, exec::Thrust>(granite, 2.0, 0.5);
  CHECK(hertz::rel(e.restitution, 0.5) < 0.01);
}

TEST_CASE("thrust: contact energy accounting equals serial (two-wall bounce)") {
  const auto p = Law::make_params<double>(0.5, dem::friction::Tanh::make_params<double>(0.35));
  const auto t = energy::two_walls<Law, exec::Thrust>(p, 0.3);
  const auto h = energy::two_walls<Law, exec::Serial>(p, 0.3);
  CHECK(t.monotone);
  CHECK(t.damping == doctest::Approx(h.damping).epsilon(1e-9));
  CHECK(t.friction == doctest::Approx(h.friction).epsilon(1e-9));
  CHECK(t.worst == doctest::Approx(h.worst).epsilon(1e-6));
}

TEST_CASE("thrust: a building's load (soil + rock contacts) equals the applied push at rest; support balances it") {
  load::check_pushed_house<exec::Thrust>();
  load::check_lone_house<exec::Thrust>();
  load::check_fixed_house<exec::Thrust>();
}

TEST_CASE("thrust: speculative sub-steps (the stale flag raised from TBB threads) give the bits of plain ones") {
  const auto plain = substep::tumble<exec::Thrust>(substep::Mode::plain);
  const auto spec = substep::tumble<exec::Thrust>(substep::Mode::speculative);
  CHECK(spec.redos > 0);
  CHECK(spec.grid_builds == plain.grid_builds);
  CHECK(substep::same_bits(spec, plain));
  // And the serial backend's motion (the same sums, in another order of threads: to rounding).
  const auto serial = substep::tumble<exec::Serial>(substep::Mode::speculative_early);
  CHECK(substep::largest_offset(serial, plain) < 1e-9);
}
