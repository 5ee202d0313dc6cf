// mu(I) friction (soil/mu_i.hpp): point tests in simple shear against the analytic mu(I) of
// Jop, Forterre & Pouliquen 2006 (Nature 441, 727), and a few solver steps with the model.
#include <doctest/doctest.h>

#include <cmath>

#include "sphdem/exec/serial.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/soil.hpp"
#include "sphdem/soil/mu_i.hpp"

using namespace sphdem;
using soil::MuI;

static_assert(soil::is_constitutive_model<MuI, double> && soil::is_constitutive_model<MuI, float>);

namespace {
soil::MuI::Params<double> beads() {
  soil::MuI::Params<double> p;  // Jop et al. 2006 glass beads (defaults)
  p.young = 5.84e6;
  p.poisson = 0.3;
  return p;
}

/// sqrt(J2) / p after a simple shear u_x = gamma_dot y at pressure p0 to a strain of 5 %
/// (about 15 times the yield strain mu p / G), 400 steps.
double sheared_ratio(const MuI::Params<double>& p, double p0, double gamma_dot, double* pressure) {
  soil::PointState<double> st{-p0 * soil::Stress<double>::Identity(), 0.0, 1.0, 0.005};
  soil::Stress<double> L = soil::Stress<double>::Zero();
  L(0, 1) = gamma_dot;
  const double dt = 0.05 / gamma_dot / 400;
  for (int k = 0; k < 400; ++k) MuI::update(p, st, L, dt);
  *pressure = -soil::first_invariant(st.stress) / 3;
  CHECK(st.stress(0, 1) > 0);  // shear stress along the shear (tension positive)
  return std::sqrt(soil::second_invariant_dev(st.stress)) / *pressure;
}
}  // namespace

TEST_CASE("mu(I): steady simple shear sits on sqrt(J2) = mu(I) p, Jop et al. 2006, to 1e-12") {
  const auto p = beads();
  const double p0 = 1e4, mu_s = std::tan(20.9 * M_PI / 180), mu_2 = std::tan(32.8 * M_PI / 180), I0 = 0.279;
  for (double I : {1e-3, 0.05, 0.279, 1.0, 5.0}) {
    CAPTURE(I);
    // gamma_dot from I = gamma_dot d / sqrt(p / rho_s).
    const double gamma_dot = I * std::sqrt(p0 / 2450.0) / 0.5e-3;
    double pressure = 0;
    const double ratio = sheared_ratio(p, p0, gamma_dot, &pressure);
    const double expected = mu_s + (mu_2 - mu_s) / (I0 / I + 1);  // the published form
    CHECK(pressure == doctest::Approx(p0).epsilon(1e-12));       // simple shear keeps the mean stress
    CHECK(ratio == doctest::Approx(expected).epsilon(1e-12));
  }
  // At I = I0 the friction is half way between mu_s and mu_2.
  CHECK(MuI::friction(p, 0.279) == doctest::Approx(0.5 * (mu_s + mu_2)).epsilon(1e-15));
}

TEST_CASE("mu(I): the I -> 0 limit is the static cone mu_s; tension leaves no strength") {
  const auto p = beads();
  CHECK(MuI::friction(p, 0.0) == p.mu_s);  // finite at I = 0 (no I0 / I)
  CHECK(MuI::friction(p, 1e12) == doctest::Approx(p.mu_2).epsilon(1e-10));
  double pressure = 0;
  CHECK(sheared_ratio(p, 1e4, 1e-6, &pressure) == doctest::Approx(p.mu_s).epsilon(1e-8));
  // Below the cone the update is elastic: a small shear gives s_xy = G gamma.
  soil::PointState<double> st{-1e4 * soil::Stress<double>::Identity(), 0.0, 1.0, 0.005};
  soil::Stress<double> L = soil::Stress<double>::Zero();
  L(0, 1) = 1.0;
  MuI::update(p, st, L, 1e-4);
  CHECK(st.stress(0, 1) == doctest::Approx(soil::shear_modulus(p) * 1e-4).epsilon(1e-12));
  // Tension: returned to the apex, sigma = 0.
  soil::PointState<double> t{1e3 * soil::Stress<double>::Identity(), 0.0, 1.0, 0.005};
  MuI::update(p, t, L, 1e-4);
  CHECK(t.stress.cwiseAbs().maxCoeff() == 0.0);
  auto bad = p;
  bad.mu_2 = 0.1;
  CHECK_THROWS_WITH(MuI::validate(bad), doctest::Contains("mu_2 must be >= mu_s"));
}

TEST_CASE("mu(I): SoilSolver runs a small column with the model, stresses inside mu_2 p") {
  using S = soil::SoilSolver<kernel::WendlandC2<2, double>, MuI, exec::Serial, double, 2>;
  S::Params sp;
  sp.material = beads();
  sp.density = 1500;
  sp.dx = 0.01;
  S s(sp);
  soil::ColumnGeometry<double> g;
  g.width = 0.1;
  g.height = 0.05;
  g.dx = 0.01;
  g.floor_length = 0.2;
  soil::build_column(s, g);
  for (int k = 0; k < 20; ++k) s.step(s.stable_dt());
  const auto sig = exec::Serial::to_host(s.stress());
  const auto kind = exec::Serial::to_host(s.kind());
  int checked = 0;
  for (std::size_t i = 0; i < sig.size(); ++i) {
    if (kind[i] != soil::kSoil) continue;
    const double pr = -soil::first_invariant(sig[i]) / 3;
    REQUIRE(std::isfinite(pr));
    CHECK(std::sqrt(soil::second_invariant_dev(sig[i])) <= sp.material.mu_2 * std::max(pr, 0.0) * (1 + 1e-12) + 1e-9);
    ++checked;
  }
  CHECK(checked == s.soil_count());
  CHECK(s.steps() == 20);
}
