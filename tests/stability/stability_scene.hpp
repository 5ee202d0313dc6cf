#pragma once
// Shared by the stability cases: the small 2D column of the collapse tests with the
// column_collapse driver's default sand, and a run loop that checks after every step that the
// state is finite (analysis::FiniteGuard) and records the bounds the cases assert.
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "sphdem/analysis/finite_guard.hpp"
#include "sphdem/exec/serial.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/soil.hpp"

namespace stab {

using namespace sphdem;
constexpr double kG = 9.81;

template <class Model = soil::DruckerPrager<>, class Real = double, class Exec = exec::Serial>
using Column2 = soil::SoilSolver<kernel::WendlandC2<2, Real>, Model, Exec, Real, 2>;

/// The column_collapse driver's default material (the set of SPHinXsys's column-collapse
/// test, not Bui's experiment: docs/validation.md): rho 2040, E 5.84 MPa, nu 0.3, phi 21.9 deg,
/// c 0, psi 0.
template <class S>
typename S::Params default_sand(double dx) {
  typename S::Params p;
  p.material.young = 5.84e6;
  p.material.poisson = 0.3;
  if constexpr (!std::is_same_v<typename S::constitutive_type, soil::LinearElastic>) {
    p.material.friction_deg = 21.9;
    p.material.cohesion = 0;
    p.material.dilatancy_deg = 0;
  }
  p.density = 2040;
  p.dx = dx;
  return p;
}

/// A 0.1 m x 0.05 m column (10 x 5 particles at dx = 0.01) against a wall at x = 0 on a floor
/// at y = 0 of `floor` m, in its geostatic state (K0 of nu).
template <class Real = double>
soil::ColumnGeometry<Real> tiny_column(double dx = 0.01, double floor = 0.5) {
  soil::ColumnGeometry<Real> g;
  g.width = Real(0.1);
  g.height = Real(0.05);
  g.dx = Real(dx);
  g.floor_length = Real(floor);
  return g;
}

template <class S>
void build_at_rest(S& s, const soil::ColumnGeometry<typename S::real_type>& g, double nu) {
  soil::build_column(s, g);
  const auto top = g.height;
  soil::set_geostatic_stress(s, [top](const auto&) { return top; }, soil::k0_elastic(nu));
}

struct Bounds {
  double vmax = 0;                                          ///< largest soil speed seen
  double xmin = std::numeric_limits<double>::infinity();    ///< smallest soil x (wall at 0)
  double ymin = std::numeric_limits<double>::infinity();    ///< smallest soil y (floor at 0)
  double ymax0 = -std::numeric_limits<double>::infinity();  ///< highest initial soil y
  long steps = 0;
};

template <class S>
void record(const S& s, Bounds& b, double x0 = 0, double y0 = 0) {
  using Exec = typename S::exec_type;
  const auto x = Exec::to_host(s.x());
  const auto v = Exec::to_host(s.v());
  const auto k = Exec::to_host(s.kind());
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (k[i] != soil::kSoil) continue;
    b.vmax = std::max(b.vmax, static_cast<double>(v[i].norm()));
    b.xmin = std::min(b.xmin, static_cast<double>(x[i][0]) - x0);
    b.ymin = std::min(b.ymin, static_cast<double>(x[i][1]) - y0);
  }
}

/// Steps `s` to t_end with dt = dt_factor * stable_dt(), checking for NaN/Inf after every step.
template <class S>
Bounds run_checked(S& s, double t_end, double dt_factor = 1.0) {
  Bounds b;
  {
    using Exec = typename S::exec_type;
    const auto x = Exec::to_host(s.x());
    const auto k = Exec::to_host(s.kind());
    for (std::size_t i = 0; i < x.size(); ++i)
      if (k[i] == soil::kSoil) b.ymax0 = std::max(b.ymax0, static_cast<double>(x[i][1]));
  }
  analysis::FiniteGuard guard;
  guard.check(s);
  while (s.time() < t_end) {
    s.step(dt_factor * s.stable_dt());
    guard.check(s);
    record(s, b);
  }
  b.steps = s.steps();
  return b;
}

/// Free-fall speed from the highest initial particle to the lowest ground point (y = 0), with
/// 5 % for the discrete energy: no particle of a scene released at rest may be faster.
inline double free_fall_bound(double dz) { return 1.05 * std::sqrt(2 * kG * dz); }

}  // namespace stab
