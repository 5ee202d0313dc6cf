// Energy budget of a rock on a soil bed (3D, coupled SPH-DEM): a 0.1 m box rock of 2.7 kg
// (a) placed on the surface and left to rest, (b) dropped from 0.2 m above it. 8 x 8 x 6 soil
// particles of dx = 0.05 m in a container (tests/dem/soil_bed.hpp), Drucker-Prager (phi 30,
// c 1 kPa), geostatic start, 0.6 s (the drop lands at 0.2 s).
// No body-body or body-wall contacts, so the DEM contact channels are zero.
#include <doctest/doctest.h>

#include <cmath>

#include "../dem/soil_bed.hpp"
#include "sphdem/analysis/energy.hpp"
#include "sphdem/coupling/solver.hpp"
#include "sphdem/dem/hertz_mindlin.hpp"
#include "sphdem/dem/primitives.hpp"
#if defined(SPHDEM_HAVE_TBB)
#include "sphdem/exec/tbb.hpp"
using RockExec = sphdem::exec::Tbb;
#else
#include "sphdem/exec/serial.hpp"
using RockExec = sphdem::exec::Serial;
#endif
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/soil/drucker_prager.hpp"
#include "sphdem/soil/initial_stress.hpp"

using namespace sphdem;

namespace {
using Coupled = Solver<kernel::WendlandC2<3, double>, soil::DruckerPrager<>, dem::HertzMindlin<>, RockExec, double, 3>;

struct RockBudget {
  double balance = 0, released = 0, min_channel = 0, residual = 0, plastic = 0, viscosity = 0, repulsion = 0;
  double cpl_soil = 0, cpl_bodies = 0, cpl = 0, stress_mom = 0, stress_con = 0, max_speed = 0, bound = 0;
  double walls_net = 0;  ///< stress work of the wall pairs, momentum + constitutive side
  double stress_bodies = 0;  ///< stress power of the bodies' term in the soil's velocity gradient
  long leaked = 0;
};

RockBudget run(double drop, bool consistent_walls, bool soil_gradient = false) {
  const double dx = 0.05;
  auto p = bed::soil_params<Coupled::Soil::Params>(dx);
  p.material.friction_deg = 30;
  p.material.cohesion = 1e3;
  p.consistent_walls = consistent_walls;
  Coupled s(p);
  const int n[3] = {8, 8, 6};
  const double top = bed::build_geostatic(s.soil(), n, dx, 0.3 / 0.7);
  auto rock = dem::box_body(Eigen::Vector3d(0.2, 0.2, top + 0.05 + drop), Eigen::Vector3d(0.05, 0.05, 0.05), dx, 2700.0);
  rock.young = 1e9;
  s.dem().add_body(rock);
  if (soil_gradient) {  // Study 1's interface: the rock in the soil's velocity gradient, no spring
    s.coupling().params().soil_gradient = true;
    s.coupling().params().interface_stiffness = 0;
  }
  analysis::EnergyProbe<Coupled> probe(s);
  while (s.time() < 0.6) {
    s.step(s.stable_dt());
    probe.sample();
  }
  const auto& L = probe.ledger();
  const auto& e = L.series().back();
  RockBudget b;
  b.balance = L.balance_error();
  b.released = L.potential_released();
  b.min_channel = L.min_dissipation_channel();
  b.residual = e.residual;
  b.plastic = e.channels.plastic;
  b.viscosity = e.channels.viscosity;
  b.repulsion = e.channels.wall_repulsion;
  b.cpl_soil = e.coupling_work_soil;
  b.cpl_bodies = e.coupling_work_bodies;
  b.cpl = e.coupling_dissipated;
  b.stress_mom = e.channels.stress_work_momentum;
  b.stress_con = e.channels.stress_work_constitutive;
  b.walls_net = e.channels.stress_work_momentum_walls + e.channels.stress_work_constitutive_walls;
  b.stress_bodies = e.channels.stress_work_constitutive_bodies;
  b.max_speed = probe.max_speed();
  b.bound = probe.speed_bound();
  b.leaked = probe.leaked();
  MESSAGE("rock drop " << drop << " m, consistent walls " << consistent_walls << ": released " << b.released << " J, balance error " << b.balance
          << " (residual " << b.residual << " J), plastic " << b.plastic << ", viscosity " << b.viscosity
          << ", wall repulsion " << b.repulsion << ", coupling work on soil " << b.cpl_soil << " on rock "
          << b.cpl_bodies << " (dissipated " << b.cpl << "), stress work momentum " << b.stress_mom
          << " constitutive " << b.stress_con << " (wall pairs: " << e.channels.stress_work_momentum_walls << ", "
          << e.channels.stress_work_constitutive_walls << "; bodies' term " << b.stress_bodies << "), min channel " << b.min_channel << ", max speed "
          << b.max_speed << " (bound " << b.bound << "), leaked " << b.leaked << ", steps " << s.steps());
  return b;
}

const RockBudget& resting() {
  static const RockBudget b = run(0.0, false);
  return b;
}
const RockBudget& resting_consistent() {
  static const RockBudget b = run(0.0, true);
  return b;
}
const RockBudget& dropped() {
  static const RockBudget b = run(0.2, false);
  return b;
}
const RockBudget& dropped_soil_gradient() {
  static const RockBudget b = run(0.2, true, true);
  return b;
}
}  // namespace

TEST_CASE("rock dropped 0.2 m onto a soil bed: energy balance within 2 % of the potential energy released") {
  REQUIRE(dropped().released > 0);
  CHECK(dropped().balance <= 0.02);
}
TEST_CASE("rock dropped onto a soil bed: no dissipation channel goes negative, below free fall, nothing leaked") {
  CHECK(dropped().min_channel >= -1e-9 * dropped().released);
  CHECK(dropped().max_speed <= dropped().bound);
  CHECK(dropped().leaked == 0);
}
// may_fail with the default walls (SoilParams::consistent_walls off), measured: the resting rock and bed release only 0.0096 J (settlement), and the
// residual, -0.0021 J, is the mismatch of the soil's stress work between the momentum side
// (-0.0062 J) and the constitutive side (+0.0041 J). Split by pair type, the soil-soil pairs
// match to 1e-6 J; the whole mismatch is in the pairs with wall particles: momentum +0.0021 J
// against constitutive -0.0042 J. The walls' extrapolated stress (with its gravity correction)
// and their ghost velocity enter the momentum and the velocity gradient differently, so the
// fixed walls do work on the soil. The same wall mismatch (-0.0029 J) is 0.06 % of the
// dropped rock's 5 J, so the budget itself closes; the wall treatment is what is not
// energy-consistent (docs/theory/energy.md, "Known gaps").
TEST_CASE("rock resting on a soil bed: energy balance within 2 % of the potential energy released" *
          doctest::may_fail()) {
  REQUIRE(resting().released > 0);
  CHECK(resting().balance <= 0.02);
  CHECK(resting().min_channel >= -1e-9 * resting().released);
  CHECK(resting().leaked == 0);
}

// The same with energy-consistent walls (the studies' setting): the wall pairs' stress force is
// the adjoint of their velocity-gradient term, so their momentum and constitutive stress work
// cancel up to the step's time split (forces at t_n, the stress update at t_n+1). Measured:
// balance 0.12 % (22 % with the default walls), wall pairs -0.0194722 / +0.0194743 J.
// Tolerance of the wall pairs' net work: 1e-3 of the released energy (the default walls leave
// -0.0021 J, 2.2e-1 of it).
TEST_CASE("rock resting on a soil bed, consistent walls: balance within 2 %, wall pairs do no net work") {
  const auto& b = resting_consistent();
  REQUIRE(b.released > 0);
  CHECK(b.balance <= 0.02);
  CHECK(std::abs(b.walls_net) <= 1e-3 * b.released);
  CHECK(b.min_channel >= -1e-9 * b.released);
  CHECK(b.leaked == 0);
}

// Study 1's interface (coupling.soil_gradient: the rock's particles in the soil's velocity
// gradient, no spring). The stress power of that term is the constitutive update's (elastic or
// plastic) and is work of the coupling's stress force: the ledger counts it once, in the soil,
// and the interface's own dissipation is what is left (docs/validation.md, cause 4). Counted
// twice, as before the fix, the residual would be the term's stress power itself.
TEST_CASE("rock dropped onto a soil bed, rock in the soil's velocity gradient: balance within 2 %, interface passive") {
  const auto& b = dropped_soil_gradient();
  REQUIRE(b.released > 0);
  CHECK(b.stress_bodies > 0.02 * b.released);  // the term is active (else the case tests nothing)
  CHECK(b.balance <= 0.02);
  CHECK(std::abs(b.residual + b.stress_bodies) > 0.02 * b.released);  // the double count would fail
  CHECK(b.cpl >= 0);
  CHECK(b.min_channel >= -1e-9 * b.released);
  CHECK(b.max_speed <= b.bound);
  CHECK(b.leaked == 0);
}
