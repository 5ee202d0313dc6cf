// Per-pair terms of sph/terms/: the artificial viscosity's dissipation report against the
// power of its own pair forces, and the one viscosity shared with the soil-body coupling.
#include <doctest/doctest.h>

#include "sphdem/exec/serial.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/soil/linear_elastic.hpp"
#include "sphdem/soil/solver.hpp"
#include "sphdem/neighbor/pair_sweep.hpp"
#include "sphdem/sph/terms/coupling.hpp"
#include "sphdem/sph/terms/momentum.hpp"
#include "sphdem/sph/terms/viscosity.hpp"

using namespace sphdem;
using namespace sphdem::sph::terms;

namespace {
using K = kernel::WendlandC2<2, double>;
using P2 = Vec<double, 2>;

/// A particle's record and its position (the record keeps none: the pair geometry has x_ij).
struct Particle {
  Record<double, 2> r;
  P2 x;
};

/// Viscous acceleration of a from b (zero stress: the pair tensor is -Pi I).
P2 viscous_accel(const Particle& pa, const Particle& pb, const MonaghanViscosity::Params<double>& vp, double h) {
  const Record<double, 2>&a = pa.r, &b = pb.r;
  const P2 xab = pa.x - pb.x;
  const auto g = neighbor::detail::pair_geometry<true>(1, xab, xab.squaredNorm(), kernel::At<K, double>(h));
  const MomentumPair<double, 2> p{a, b, g, (a.v - b.v).dot(xab)};
  Mat<double, 2> T = StressMomentum::pair_tensor(p);
  MonaghanViscosity::add_to_pair_tensor(vp, p.vx, MonaghanViscosity::mu(vp, p.vx, g.r2), a.rho, b.rho, T);
  P2 acc = P2::Zero();
  StressMomentum::accelerate(p, T, acc);
  return acc;
}

Particle particle(P2 x, P2 v, double m, double rho) {
  Record<double, 2> r;
  r.s.setZero();
  r.v = v;
  r.m = m;
  r.rho = rho;
  r.vol = m / rho;
  r.kind = 0;
  return {r, x};
}
}  // namespace

TEST_CASE("Monaghan viscosity: the reported dissipation rate is the power its pair forces remove") {
  const double h = 0.015;
  const auto vp = MonaghanViscosity::make(0.1, 0.05, 60.0, h);
  const auto pa = particle(P2(0, 0), P2(0.3, 0.1), 0.26, 2650);
  const auto pb = particle(P2(0.012, 0.004), P2(-0.2, 0.05), 0.27, 2600);
  const auto &a = pa.r, &b = pb.r;
  const P2 fa = a.m * viscous_accel(pa, pb, vp, h), fb = b.m * viscous_accel(pb, pa, vp, h);
  CHECK((fa + fb).norm() <= 1e-15 * fa.norm());  // opposite pair forces
  const double power = fa.dot(a.v) + fb.dot(b.v);  // rate of kinetic energy
  const P2 xab = pa.x - pb.x;
  const auto g = neighbor::detail::pair_geometry<true>(1, xab, xab.squaredNorm(), kernel::At<K, double>(h));
  const double D = MonaghanViscosity::dissipation_rate(vp, a.m, b.m, a.rho, b.rho, P2(a.v - b.v), xab, g.r2, g.gw);
  CHECK(D > 0);
  CHECK(D == doctest::Approx(-power).epsilon(1e-12));
  // A separating pair dissipates nothing.
  const auto c = particle(P2(0.012, 0.004), P2(0.5, 0), 0.27, 2600).r;
  CHECK(MonaghanViscosity::dissipation_rate(vp, a.m, c.m, a.rho, c.rho, P2(a.v - c.v), xab, g.r2, g.gw) == 0.0);
}

TEST_CASE("The coupling's viscous term is the soil's Monaghan term with beta = 0 and rho_ab = rho0") {
  const double h = 0.02, rho0 = 2000, m_ab = 3.5;
  const auto vp = MonaghanViscosity::make(1.0, 0.0, 40.0, h);
  const Vec<double, 3> d(0.01, -0.005, 0.02), v(-0.4, 0.2, -0.3);
  const double r2 = d.squaredNorm(), vx = v.dot(d);
  REQUIRE(vx < 0);
  const double mu = h * vx / (r2 + 0.01 * h * h);
  CHECK(viscous_term(m_ab, rho0, v, d, r2, vp) == doctest::Approx(m_ab * (-1.0 * 40.0 * mu) / rho0).epsilon(1e-15));
  CHECK(viscous_term(m_ab, rho0, Vec<double, 3>(-v), d, r2, vp) == 0.0);
}

namespace {
/// A user's momentum option (no edit to sphdem): a pair repulsion k W_ij x_ij.
struct PairPush {
  static constexpr bool momentum_term = true;
  template <class Real, int Dim>
  SPHDEM_INLINE static void momentum(const MomentumPair<Real, Dim>& p, Vec<Real, Dim>& acc) {
    acc += Real(50) * p.g.w * p.g.xij;
  }
};
}  // namespace

TEST_CASE("A user momentum option joins the momentum sweep: two particles at rest feel k W x_ij") {
  using S = soil::SoilSolver<K, soil::LinearElastic, exec::Serial, double, 2, PairPush>;
  S::Params p;
  p.material.young = 1e6;
  p.material.poisson = 0.3;
  p.density = 2000;
  p.dx = 0.01;
  p.gravity[1] = 0;
  S s(p);
  s.add_soil({P2(0, 0), P2(0.008, 0.003)});
  s.step(0.1 * s.stable_dt());  // zero stress, velocity: only the option accelerates
  const auto a = exec::Serial::to_host(s.accel());
  const P2 x01(-0.008, -0.003);
  const double w = K::value(x01.norm(), s.h());
  CHECK((a[0] - 50 * w * x01).norm() <= 1e-12 * (50 * w * x01).norm());
  CHECK((a[0] + a[1]).norm() <= 1e-12 * a[0].norm());  // antisymmetric pair term
}
