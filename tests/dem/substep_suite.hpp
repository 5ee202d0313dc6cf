#pragma once
// Speculative DEM sub-steps (RigidBodySystem::run_substeps) against plain ones: boxes thrown at
// each other over a fixed floor, fast enough that the free bodies' grid goes stale inside
// passes of 20 sub-steps (the host's check at each sub-step rebuilds it there).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "sphdem/dem/hertz_mindlin.hpp"
#include "sphdem/dem/primitives.hpp"
#include "sphdem/dem/rigid_body_system.hpp"

namespace substep {

using Law = sphdem::dem::HertzMindlin<sphdem::dem::damping::Tsuji>;

struct Run {
  std::vector<sphdem::dem::BodyState<double>> bodies;
  long grid_builds = 0, redos = 0;
  double damping = 0, friction = 0, elastic = 0;
};

enum class Mode { plain, speculative, speculative_early };

/// 0.3 s in passes of 20 sub-steps of 1e-4 s.
template <class Exec>
Run tumble(Mode mode) {
  using namespace sphdem;
  dem::RigidBodySystem<Law, Exec, double> sys(Law::make_params<double>(0.5, dem::friction::Tanh::make_params<double>(0.4)));
  auto floor = dem::box_body(Eigen::Vector3d(0, 0, -0.05), Eigen::Vector3d(1.0, 0.4, 0.05), 0.05, 2650.0,
                             Eigen::Matrix3d::Identity(), "floor");
  floor.fixed = true;
  floor.young = 1e8;
  floor.poisson = 0.25;
  sys.add_body(floor);
  for (int b = 0; b < 6; ++b) {
    const double side = b % 2 == 0 ? -1.0 : 1.0;
    auto box = dem::box_body(Eigen::Vector3d(0.55 * side * (1 + b / 2) / 2, 0.02 * b - 0.05, 0.12 + 0.05 * b),
                             Eigen::Vector3d(0.06, 0.05, 0.05), 0.05, 2650.0,
                             Eigen::AngleAxisd(0.3 * b, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix(),
                             "box" + std::to_string(b));
    box.young = 1e8;
    box.poisson = 0.25;
    box.velocity = Eigen::Vector3d(-2.5 * side, 0.3 * (b - 2.5), -0.5);
    box.angular_velocity = Eigen::Vector3d(1.0 * b, -2.0, 0.5);
    sys.add_body(box);
  }
  sys.set_gravity(Eigen::Vector3d(0, 0, -9.81));
  sys.set_speculative_substeps(mode != Mode::plain, mode == Mode::speculative_early);
  const int n = 20;
  const double pass = 20 * 1e-4;
  for (int p = 0; p < 150; ++p) sys.run_substeps(pass, n, [](int) {});
  Run r;
  r.bodies = sys.bodies_host();
  r.grid_builds = sys.grid_builds();
  r.redos = sys.substep_redos();
  const auto e = sys.contact_energy();
  r.damping = e.damping_dissipated;
  r.friction = e.friction_dissipated;
  r.elastic = e.elastic;
  return r;
}

/// Bodies equal to the bit (pose, momenta, forces, impulses).
inline bool same_bits(const Run& a, const Run& b) {
  if (a.bodies.size() != b.bodies.size()) return false;
  for (std::size_t k = 0; k < a.bodies.size(); ++k) {
    const auto &x = a.bodies[k], &y = b.bodies[k];
    if (x.x != y.x || x.v != y.v || x.l != y.l || x.q.w != y.q.w || x.q.x != y.q.x || x.q.y != y.q.y ||
        x.q.z != y.q.z || x.f_contact != y.f_contact || x.impulse != y.impulse)
      return false;
  }
  return a.damping == b.damping && a.friction == b.friction && a.elastic == b.elastic;
}

/// Largest distance between the bodies' centres of two runs (m).
inline double largest_offset(const Run& a, const Run& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.bodies.size(); ++k) d = std::max(d, double((a.bodies[k].x - b.bodies[k].x).norm()));
  return d;
}

}  // namespace substep
