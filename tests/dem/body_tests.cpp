// Rigid-body dynamics: friction on an incline (analytic a = g (sin - mu cos)) and torque-free
// rotation (Euler's equations conserve L and kinetic energy).
#include <doctest/doctest.h>

#include <cmath>

#include "sphdem/dem/hertz_mindlin.hpp"
#include "sphdem/dem/primitives.hpp"
#include "sphdem/dem/rigid_body_system.hpp"
#include "sphdem/exec/serial.hpp"
#include "substep_suite.hpp"

using namespace sphdem;

namespace {

struct Slide {
  double accel = 0;       ///< fitted along-slope acceleration (m/s^2)
  double v_end = 0, x_end = 0;
  double tilt = 0;        ///< rotation angle of the block (rad)
};

/// Box block on the plane z = 0 with gravity tilted by theta (the same as a plane inclined
/// by theta). Velocity along x is sampled; the acceleration is the slope of v(t) over
/// [t_fit0, t_end] (least squares).
template <class Friction>
Slide incline(double theta_deg, double mu, double t_end, double t_fit0) {
  using Law = dem::HertzMindlin<dem::damping::Tsuji, Friction>;
  dem::RigidBodySystem<Law, exec::Serial, double> sys(Law::template make_params<double>(0.3, Friction::template make_params<double>(mu)));
  const double sp = 0.05;
  auto spec = dem::box_body(Eigen::Vector3d(0, 0, 0.05), Eigen::Vector3d(0.1, 0.1, 0.05), sp, 2650.0);
  spec.young = 1e8;  // soft, for a cheap time step; friction does not depend on stiffness
  spec.poisson = 0.25;
  sys.add_body(spec);
  sys.add_wall(dem::PlanarWall<double>::make(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()));
  const double th = theta_deg * M_PI / 180.0, g = 9.81;
  sys.set_gravity(Eigen::Vector3d(g * std::sin(th), 0, -g * std::cos(th)));
  const double dt = 1e-4;
  double st = 0, sv = 0, stt = 0, stv = 0;
  int n = 0;
  Slide out;
  const Eigen::Vector3d x0 = spec.com;
  while (sys.time() < t_end) {
    sys.step(dt);
    const auto b = sys.bodies_host()[0];
    if (sys.time() >= t_fit0) {
      const double t = sys.time(), v = b.v.x();
      st += t; sv += v; stt += t * t; stv += t * v; ++n;
    }
    out.v_end = b.v.x();
    out.x_end = b.x.x() - x0.x();
    out.tilt = 2 * std::acos(std::min(1.0, std::abs(b.q.w)));
  }
  out.accel = (n * stv - st * sv) / (n * stt - st * st);
  return out;
}

}  // namespace

TEST_CASE("block on an incline slides with a = g (sin theta - mu cos theta) within 2 % (Coulomb and tanh)") {
  const double theta = 30, mu = 0.3, g = 9.81;
  const double a_ref = g * (std::sin(theta * M_PI / 180) - mu * std::cos(theta * M_PI / 180));
  const auto c = incline<dem::friction::Coulomb>(theta, mu, 0.8, 0.3);
  const auto t = incline<dem::friction::Tanh>(theta, mu, 0.8, 0.3);  // v > 0.7 m/s: tanh(8 v) > 0.99999
  MESSAGE("a_ref " << a_ref << ", coulomb " << c.accel << ", tanh " << t.accel << ", tilt " << c.tilt);
  CHECK(std::abs(c.accel - a_ref) / a_ref < 0.02);
  CHECK(std::abs(t.accel - a_ref) / a_ref < 0.02);
  CHECK(c.tilt < 0.01);
}

TEST_CASE("block on an incline with tan theta < mu: Coulomb sticks, tanh creeps at atanh(tan/mu)/8") {
  const double theta = 10, mu = 0.35;  // tan 10 deg = 0.176 < 0.35
  const auto c = incline<dem::friction::Coulomb>(theta, mu, 1.0, 0.5);
  MESSAGE("coulomb: x after 1 s " << c.x_end << " m, v " << c.v_end << " m/s");
  CHECK(std::abs(c.x_end) < 1e-4);
  CHECK(std::abs(c.v_end) < 1e-4);
  // The tanh law of Su et al. 2026 has no static friction: at rest it carries no tangential force,
  // so the block creeps where mu F_n tanh(8 v) = m g sin theta (a finding, see docs/theory/dem.md).
  const auto t = incline<dem::friction::Tanh>(theta, mu, 1.0, 0.5);
  const double v_creep = std::atanh(std::tan(theta * M_PI / 180) / mu) / 8.0;
  MESSAGE("tanh: creep v " << t.v_end << " m/s vs atanh(tan/mu)/8 = " << v_creep << ", accel " << t.accel);
  CHECK(std::abs(t.v_end - v_creep) / v_creep < 0.02);
}

TEST_CASE("torque-free asymmetric body: angular momentum within 1e-6 over 1e4 steps, energy kept, it tumbles") {
  dem::RigidBodySystem<dem::HertzMindlin<>, exec::Serial, double> sys;
  // Half extents 0.3 x 0.2 x 0.1: I1 < I2 < I3, spun near the unstable intermediate axis.
  auto spec = dem::box_body(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0.3, 0.2, 0.1), 0.1, 1000.0);
  spec.angular_velocity = Eigen::Vector3d(0.05, 4.0, 0.05);
  spec.velocity = Eigen::Vector3d(0.1, 0, 0);
  sys.add_body(spec);
  sys.prepare();
  const auto b0 = sys.bodies_host()[0];
  const double e0 = sys.kinetic_energy();
  double worst_l = 0, worst_e = 0, min_wy = 1e9;
  for (int s = 0; s < 10000; ++s) {
    sys.step(1e-3);
    const auto b = sys.bodies_host()[0];
    worst_l = std::max(worst_l, (b.l - b0.l).norm() / b0.l.norm());
    worst_e = std::max(worst_e, std::abs(sys.kinetic_energy() - e0) / e0);
    // Body-frame angular velocity about the intermediate axis flips sign (Dzhanibekov effect).
    const Eigen::Vector3d wb = dem::to_matrix(b.q).transpose() * b.omega;
    min_wy = std::min(min_wy, wb.y());
  }
  MESSAGE("|dL|/|L| " << worst_l << ", |dE|/E " << worst_e << ", min body omega_y " << min_wy);
  CHECK(worst_l < 1e-6);
  CHECK(worst_e < 1e-4);
  CHECK(min_wy < -3.0);
}

TEST_CASE("body input errors name the body and the field") {
  dem::BodySpec b;
  b.name = "rock7";
  CHECK_THROWS_WITH_AS(b.validate(), doctest::Contains("rock7"), std::invalid_argument);
  b = dem::single_sphere(Eigen::Vector3d::Zero(), 0.1, 2000.0, "pebble");
  b.poisson = 0.7;
  CHECK_THROWS_WITH_AS(b.validate(), doctest::Contains("poisson"), std::invalid_argument);
  CHECK_THROWS_AS(dem::single_sphere(Eigen::Vector3d::Zero(), -1.0, 2000.0), std::invalid_argument);
  CHECK_THROWS_AS(dem::PlanarWall<double>::make(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), std::invalid_argument);
}

TEST_CASE("speculative sub-steps: the bits of plain ones, passes that found the grid stale run again") {
  const auto plain = substep::tumble<exec::Serial>(substep::Mode::plain);
  const auto spec = substep::tumble<exec::Serial>(substep::Mode::speculative);
  const auto early = substep::tumble<exec::Serial>(substep::Mode::speculative_early);
  MESSAGE("grid builds: plain ", plain.grid_builds, ", speculative ", spec.grid_builds, " (", spec.redos,
          " passes run twice), with early rebuilds ", early.grid_builds, " (", early.redos, " run twice); offset ",
          substep::largest_offset(plain, early), " m");
  CHECK(plain.redos == 0);
  CHECK(spec.redos > 0);  // the scene exercises the roll-back
  CHECK(spec.grid_builds == plain.grid_builds);
  CHECK(substep::same_bits(spec, plain));
  // Early rebuilds change when the grid is built (the order contacts are summed in), not which
  // contacts act: the same motion to rounding, and fewer passes run twice.
  CHECK(early.redos < spec.redos);
  CHECK(substep::largest_offset(plain, early) < 1e-9);
  CHECK(early.damping == doctest::Approx(plain.damping).epsilon(1e-9));
}
