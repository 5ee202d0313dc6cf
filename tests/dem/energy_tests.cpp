// Energy accounting of the rigid-body system (dem/energy.hpp): balance and dissipation channels.
#include <doctest/doctest.h>

#include "energy_suite.hpp"
#include "sphdem/exec/serial.hpp"
#if defined(SPHDEM_HAVE_TBB)
#include "sphdem/exec/tbb.hpp"
#endif

using namespace sphdem;
using Law = dem::HertzMindlin<dem::damping::Tsuji>;

TEST_CASE("energy: sphere between two walls, Hertz + damping: balance within 2 %, channels never decrease") {
  // Normal and tangential dashpots (e = 0.5), frictionless: measured worst error 0.105 %.
  const auto p = Law::make_params<double>(0.5, dem::friction::Tanh::make_params<double>(0.0));
  const auto r = energy::two_walls<Law, exec::Serial>(p, 1.0);
  MESSAGE("damped: E0 " << r.e0 << " J, worst balance error " << r.worst << ", damping " << r.damping
                        << " J, friction " << r.friction << " J, " << r.bounces << " wall contacts");
  CHECK(r.bounces >= 4);
  CHECK(r.worst < 0.02);
  CHECK(r.monotone);
  CHECK(r.damping > 0.3 * r.e0);  // e = 0.5: most of the energy goes by the end
}

TEST_CASE("energy: with friction at the impacts the channels stay >= 0 and non-decreasing; the known imbalance") {
  // mu 0.35 (tanh) on a spinning sphere: measured worst error 8.8 % at dt = t_c / 50 (without
  // the >= 0 clamp of the friction power 7.2, 8.2, 7.9 % at t_c / 50, 200, 800), so not the time
  // step: the Mindlin spring (k_t ~ delta^1/2)
  // and the rule that the spring alone carries the capped force (dashpot share included) are not
  // energy-consistent (docs/theory/dem.md, section 3). This bound guards the measured value.
  const auto p = Law::make_params<double>(0.5, dem::friction::Tanh::make_params<double>(0.35));
  const auto r = energy::two_walls<Law, exec::Serial>(p, 1.0);
  MESSAGE("damped + friction: worst balance error " << r.worst << ", friction " << r.friction << " J");
  CHECK(r.monotone);
  CHECK(r.friction > 0.0);
  CHECK(r.worst < 0.10);
}

TEST_CASE("energy: the same without damping or friction conserves kinetic + potential + elastic") {
  const auto p = Law::make_params<double>(1.0, dem::friction::Tanh::make_params<double>(0.0));
  const auto r = energy::two_walls<Law, exec::Serial>(p, 1.0);
  MESSAGE("undamped: worst balance error " << r.worst << " over " << r.bounces << " wall contacts");
  CHECK(r.bounces >= 4);
  CHECK(r.damping == 0.0);
  CHECK(r.friction == 0.0);
  // Velocity Verlet at dt = t_c / 50: measured worst error 5.1e-4 (14 wall contacts); bound 1e-3.
  CHECK(r.worst < 1e-3);
}

TEST_CASE("energy: a sphere sliding on a wall dissipates mu m g times its slip, m v0^2 / 7 in all (analytic)") {
  // Rigid sphere thrown without spin on a plane with Coulomb friction (classical result): it
  // slides until v = omega R = 5/7 v0 after t* = 2 v0 / (7 mu g), over a slip distance
  // v0^2 / (7 mu g), so friction dissipates mu m g v0^2 / (7 mu g) = m v0^2 / 7.
  const auto s = energy::sliding_sphere<exec::Serial>(0.3, 1.0, 0.3);
  MESSAGE("slide: friction " << s.friction << " J, analytic m v0^2/7 " << s.analytic << " J, mu m g slip "
                             << s.mu_m_g * s.slip << " J, v_end " << s.v_end << " (5/7 v0 " << s.v_roll
                             << "), balance " << s.worst);
  // Measured: 0.06 % from the analytic value, 1.2 % from mu m g times the sampled slip.
  CHECK(std::abs(s.friction - s.analytic) / s.analytic < 0.03);
  CHECK(std::abs(s.friction - s.mu_m_g * s.slip) / s.analytic < 0.03);
  CHECK(std::abs(s.v_end - s.v_roll) / s.v_roll < 0.01);
  CHECK(s.worst < 0.02);
}

#if defined(SPHDEM_HAVE_TBB)
TEST_CASE("energy: tbb gives the serial energies") {
  const auto p = Law::make_params<double>(0.5, dem::friction::Tanh::make_params<double>(0.35));
  const auto a = energy::two_walls<Law, exec::Serial>(p, 0.3);
  const auto b = energy::two_walls<Law, exec::Tbb>(p, 0.3);
  CHECK(b.damping == doctest::Approx(a.damping).epsilon(1e-12));
  CHECK(b.friction == doctest::Approx(a.friction).epsilon(1e-12));
  CHECK(b.worst == doctest::Approx(a.worst).epsilon(1e-9));
}
#endif
