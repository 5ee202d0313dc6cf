#pragma once
// Energy accounting of RigidBodySystem (dem/energy.hpp), written once for every backend:
// kinetic + potential + contact elastic + dissipated against the initial energy.
#include <algorithm>
#include <cmath>

#include "sphdem/dem/hertz_mindlin.hpp"
#include "sphdem/dem/primitives.hpp"
#include "sphdem/dem/rigid_body_system.hpp"

namespace energy {

struct Run {
  double e0 = 0;             ///< initial kinetic + potential (J)
  double worst = 0;          ///< max |E(t) + D(t) - E(0)| / E(0) over the run
  double damping = 0, friction = 0;  ///< dissipated by the end (J)
  bool monotone = true;      ///< both channels non-decreasing and >= 0 at every step
  int bounces = 0;           ///< wall contacts begun
};

inline const Eigen::Vector3d kGravity(0, 0, -9.81);

/// Sphere (R 0.05 m, 2650 kg/m^3, E 0.1 GPa for a cheap step) between a floor z = 0 and a
/// ceiling z = 0.3 m under gravity, launched up and sideways with spin, for t_end seconds at
/// dt = t_c / 50 (elastic Hertz contact time at 3 m/s).
template <class Law, class Exec>
Run two_walls(const typename Law::template Params<double>& params, double t_end, double spc = 50, double spin = 20.0) {
  using namespace sphdem;
  dem::RigidBodySystem<Law, Exec, double> sys(params);
  const double r = 0.05, h = 0.3;
  auto spec = dem::single_sphere(Eigen::Vector3d(0, 0, h / 2), r, 2650.0);
  spec.young = 1e8;
  spec.poisson = 0.25;
  spec.velocity = Eigen::Vector3d(1.0, 0.5, 3.0);
  spec.angular_velocity = Eigen::Vector3d(0, spin, -spin / 4);
  sys.add_body(spec);
  sys.add_wall(dem::PlanarWall<double>::make(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()));
  sys.add_wall(dem::PlanarWall<double>::make(Eigen::Vector3d(0, 0, h), -Eigen::Vector3d::UnitZ()));
  sys.set_gravity(kGravity);
  const double e_star = spec.young / (1 - spec.poisson * spec.poisson);
  const double dt = Law::contact_time(e_star, r, spec.mass, 3.0) / spc;
  Run out;
  auto total = [&](double& dissipated_d, double& dissipated_f) {
    const dem::ContactEnergy c = sys.contact_energy();
    dissipated_d = c.damping_dissipated;
    dissipated_f = c.friction_dissipated;
    return sys.body_kinetic_energy() + sys.body_potential_energy(kGravity) + c.elastic + c.damping_dissipated +
           c.friction_dissipated;
  };
  double d_prev = 0, f_prev = 0;
  out.e0 = total(d_prev, f_prev);
  bool touching = false;
  for (long k = 0; k * dt < t_end; ++k) {
    sys.step(dt);
    double d = 0, f = 0;
    const double e = total(d, f);
    out.worst = std::max(out.worst, std::abs(e - out.e0) / out.e0);
    out.monotone = out.monotone && d >= d_prev && f >= f_prev && d >= 0 && f >= 0;
    d_prev = d;
    f_prev = f;
    const double z = sys.bodies_host()[0].x.z();
    const bool now = z < r || z > h - r;
    if (now && !touching) ++out.bounces;
    touching = now;
  }
  out.damping = d_prev;
  out.friction = f_prev;
  return out;
}

struct Slide {
  double friction = 0;     ///< friction dissipation at the end (J)
  double slip = 0;         ///< integral of the contact point's speed (m)
  double analytic = 0;     ///< m v0^2 / 7 (J)
  double mu_m_g = 0;       ///< mu m g (N)
  double v_end = 0, v_roll = 0;  ///< final speed and the analytic 5/7 v0
  double worst = 0;        ///< balance error as in Run
};

/// Sphere placed at its static Hertz overlap on the floor, thrown along x at v0 without spin,
/// Coulomb friction mu, no dashpots (e = 1). It slides until v = omega R, then rolls.
template <class Exec>
Slide sliding_sphere(double mu, double v0, double t_end) {
  using namespace sphdem;
  using Law = dem::HertzMindlin<dem::damping::Tsuji, dem::friction::Coulomb>;
  dem::RigidBodySystem<Law, Exec, double> sys(
      Law::make_params<double>(1.0, dem::friction::Coulomb::make_params<double>(mu)));
  const double r = 0.05, young = 1e8, nu = 0.25;
  auto probe = dem::single_sphere(Eigen::Vector3d::Zero(), r, 2650.0);
  const double m = probe.mass, g = -kGravity.z();
  const double kh = 4.0 / 3.0 * young / (1 - nu * nu) * std::sqrt(r);
  const double d_eq = std::pow(m * g / kh, 2.0 / 3.0);
  auto spec = dem::single_sphere(Eigen::Vector3d(0, 0, r - d_eq), r, 2650.0);
  spec.young = young;
  spec.poisson = nu;
  spec.velocity = Eigen::Vector3d(v0, 0, 0);
  sys.add_body(spec);
  sys.add_wall(dem::PlanarWall<double>::make(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()));
  sys.set_gravity(kGravity);
  // Normal oscillation period about the rest overlap, 2 pi sqrt(m / (1.5 k_H sqrt(d_eq))): 200 steps.
  const double dt = 2 * M_PI * std::sqrt(m / (1.5 * kh * std::sqrt(d_eq))) / 200;
  auto total = [&] {
    const dem::ContactEnergy c = sys.contact_energy();
    return sys.body_kinetic_energy() + sys.body_potential_energy(kGravity) + c.elastic + c.damping_dissipated +
           c.friction_dissipated;
  };
  const double e0 = total();
  Slide s;
  for (long k = 0; k * dt < t_end; ++k) {
    sys.step(dt);
    const auto b = sys.bodies_host()[0];
    s.slip += std::abs(b.v.x() - b.omega.y() * r) * dt;
    s.worst = std::max(s.worst, std::abs(total() - e0) / e0);
  }
  s.friction = sys.contact_energy().friction_dissipated;
  s.analytic = m * v0 * v0 / 7;
  s.mu_m_g = mu * m * g;
  s.v_end = sys.bodies_host()[0].v.x();
  s.v_roll = 5.0 / 7.0 * v0;
  return s;
}

}  // namespace energy
