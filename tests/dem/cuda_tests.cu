// The Hertz cases of docs/theory/dem.md section 8 on exec::Cuda (built with nvcc, run on the GPU machine).
#include <doctest/doctest.h>

#include "coupled_suite.hpp"
#include "energy_suite.hpp"
#include "hertz_suite.hpp"
#include "load_checks.hpp"
#include "substep_suite.hpp"
#include "sphdem/exec/cuda.hpp"
#include "sphdem/exec/serial.hpp"

using namespace sphdem;
using Law = dem::HertzMindlin<dem::damping::Tsuji>;

TEST_CASE("cuda: Hertz sphere-wall and sphere-sphere within 1 % of the Hertz solution") {
  const hertz::Material granite;
  const auto w = hertz::sphere_wall<Law, exec::Cuda>(granite, 1.0, 1.0);
  MESSAGE("cuda wall: t_c " << w.contact_time << " ref " << w.tc_ref << ", delta " << w.max_overlap << " ref "
                            << w.overlap_ref << ", F " << w.max_force << " ref " << w.force_ref);
  CHECK(hertz::rel(w.contact_time, w.tc_ref) < 0.01);
  CHECK(hertz::rel(w.max_overlap, w.overlap_ref) < 0.01);
  CHECK(hertz::rel(w.max_force, w.force_ref) < 0.01);
  const auto s = hertz::sphere_sphere<Law, exec::Cuda>(granite, 1.0, 1.0);
  MESSAGE("cuda sphere-sphere: t_c " << s.contact_time << " ref " << s.tc_ref << ", F " << s.max_force << " ref "
                                     << s.force_ref);
  CHECK(hertz::rel(s.contact_time, s.tc_ref) < 0.01);
  CHECK(hertz::rel(s.max_overlap, s.overlap_ref) < 0.01);
  CHECK(hertz::rel(s.max_force, s.force_ref) < 0.01);
}

TEST_CASE("cuda: Tsuji restitution within 1 % for e = 0.1, 0.5, 0.9 at 0.5 and 5 m/s") {
  const hertz::Material granite;
  for (double e : {0.1, 0.5, 0.9})
    for (double v0 : {0.5, 5.0}) {
      const auto r = hertz::sphere_wall<Law, exec::Cuda>(granite, v0, e);
      MESSAGE("cuda tsuji e " << e << " v0 " << v0 << " -> " << r.restitution);
      CHECK(hertz::rel(r.restitution, e) < 0.01);
    }
}

TEST_CASE("cuda: coupled soil + rock momentum conserved to round-off") {
  const auto r = coupled::momentum<exec::Cuda>(150);
  MESSAGE("cuda coupled: momentum drift " << r.drift << " kg m/s (rock momentum " << r.rock_momentum << "), rock vx "
                                          << r.rock_vx);
  CHECK(r.rock_vx < 1.9);
  CHECK(r.drift < 1e-12 * r.rock_momentum * 150);
}

TEST_CASE("cuda: coupled with soil_gradient equals serial and conserves momentum") {
  const auto c = coupled::momentum<exec::Cuda>(150, true);
  const auto h = coupled::momentum<exec::Serial>(150, true);
  MESSAGE("soil_gradient: cuda rock vx " << c.rock_vx << ", serial " << h.rock_vx << ", cuda drift " << c.drift);
  CHECK(std::abs(c.rock_vx - h.rock_vx) <= 1e-9 * std::abs(h.rock_vx));
  CHECK(c.drift < 1e-12 * c.rock_momentum * 150);
}

TEST_CASE("cuda: contact energy accounting equals serial (two-wall bounce, sliding sphere)") {
  const auto p = Law::make_params<double>(0.5, dem::friction::Tanh::make_params<double>(0.35));
  const auto c = energy::two_walls<Law, exec::Cuda>(p, 0.3);
  const auto h = energy::two_walls<Law, exec::Serial>(p, 0.3);
  MESSAGE("cuda energy: damping " << c.damping << " (serial " << h.damping << "), friction " << c.friction << " ("
                                  << h.friction << "), balance " << c.worst);
  CHECK(c.monotone);
  CHECK(c.damping == doctest::Approx(h.damping).epsilon(1e-9));
  CHECK(c.friction == doctest::Approx(h.friction).epsilon(1e-9));
  const auto s = energy::sliding_sphere<exec::Cuda>(0.3, 1.0, 0.3);
  CHECK(std::abs(s.friction - s.analytic) / s.analytic < 0.03);
}

TEST_CASE("cuda: a building's load (soil + rock contacts) equals the applied push at rest; support balances it") {
  load::check_pushed_house<exec::Cuda>();
  load::check_lone_house<exec::Cuda>();
  load::check_fixed_house<exec::Cuda>();
}

TEST_CASE("cuda: speculative sub-steps give the bits of plain ones on the card, and the serial motion") {
  const auto plain = substep::tumble<exec::Cuda>(substep::Mode::plain);
  const auto spec = substep::tumble<exec::Cuda>(substep::Mode::speculative);
  const auto early = substep::tumble<exec::CudaAsync>(substep::Mode::speculative_early);
  const auto serial = substep::tumble<exec::Serial>(substep::Mode::plain);
  MESSAGE("grid builds ", plain.grid_builds, " / ", spec.grid_builds, " (", spec.redos, " run twice) / early ",
          early.grid_builds, " (", early.redos, "); offset from serial ", substep::largest_offset(serial, plain), " m");
  CHECK(spec.redos > 0);
  CHECK(spec.grid_builds == plain.grid_builds);
  CHECK(substep::same_bits(spec, plain));
  // The card fuses multiply-adds the host does not: the same motion to a micron after 3 000
  // sub-steps of colliding boxes (0.1 m), rounding grown through the collisions.
  CHECK(substep::largest_offset(serial, plain) < 1e-6);
  CHECK(substep::largest_offset(serial, early) < 1e-6);
}
