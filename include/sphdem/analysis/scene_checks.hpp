#pragma once
/// \file
/// \brief Host-side checks of a built scene before its first step, each throwing
/// std::invalid_argument with one line that names the input and the limit:
/// - `check_particle_spacing`: coincident (duplicated) soil particles, or a soil particle on a
///   wall particle (the wall repulsion divides by the pair distance squared: a NaN at step 1);
/// - `check_coordinate_precision`: coordinates so far from the origin that Real cannot give
///   the scene's results to a wanted accuracy (float at UTM scale), with the shift to apply;
/// - `check_initial_overlaps`: rigid bodies (or a body and a planar wall) overlapping at
///   start, whose contact would release the stored elastic energy as a spurious kick.
/// Nothing here changes the solvers; a driver calls these after building its scene.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "sphdem/core/types.hpp"
#include "sphdem/dem/rigid_body_system.hpp"
#include "sphdem/dem/wall.hpp"
#include "sphdem/exec/serial.hpp"
#include "sphdem/neighbor/cell_grid.hpp"

namespace sphdem::analysis {

namespace detail {
template <class P>
std::string point_str(const P& p) {
  std::string s = "(";
  char buf[32];
  for (int d = 0; d < static_cast<int>(p.size()); ++d) {
    std::snprintf(buf, sizeof buf, "%s%.9g", d ? ", " : "", static_cast<double>(p[d]));
    s += buf;
  }
  return s + ")";
}
inline std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
}  // namespace detail

/// \brief Refuses a soil particle closer than `min_fraction` dx to another particle (soil or
/// wall). A lattice scene has dx between neighbours (dx / 2 + dx / 2 to the first wall layer).
template <class Soil>
void check_particle_spacing(const Soil& s, double min_fraction = 0.1) {
  using Exec = typename Soil::exec_type;
  using Real = typename Soil::real_type;
  constexpr int Dim = Soil::dim;
  const auto x = Exec::to_host(s.x());
  const auto k = Exec::to_host(s.kind());
  if (x.size() < 2) return;
  if (!(min_fraction > 0 && min_fraction <= 1))
    throw std::invalid_argument("check_particle_spacing: min_fraction must be in (0, 1], got " + detail::num(min_fraction));
  const double lim = min_fraction * static_cast<double>(s.dx());
  neighbor::CellGrid<exec::Serial, Real, Dim> grid;
  grid.build(x, static_cast<Real>(s.dx()));  // cell >= lim: the 3^Dim cells hold every closer pair
  const auto view = grid.view();
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (k[i] != 0) continue;  // soil particles against everything
    std::size_t bad = x.size();
    view.for_each_candidate(x[i], [&](Index j) {
      if (static_cast<std::size_t>(j) == i || bad < x.size()) return;
      if (k[j] == 0 && static_cast<std::size_t>(j) < i) return;  // soil pairs once
      if (static_cast<double>((x[i] - x[j]).norm()) < lim) bad = static_cast<std::size_t>(j);
    });
    if (bad == x.size()) continue;
    throw std::invalid_argument("scene: soil particle " + std::to_string(i) + " and " +
                                std::string(k[bad] == 0 ? "soil" : "wall") + " particle " + std::to_string(bad) + " are " +
                                detail::num(static_cast<double>((x[i] - x[bad]).norm())) + " m apart at " +
                                detail::point_str(x[i]) + ", closer than " + detail::num(min_fraction) +
                                " dx = " + detail::num(lim) + " m (a duplicated particle?)");
  }
}

/// \brief Refuses coordinates too far from the origin for Real to give results to `accuracy`
/// (relative to the motion) of the same scene at the origin. The rounding step eps |x|_max
/// enters every pair distance x_i - x_j and every drift x += v dt. Measured on the 2D column
/// of tests/stability (0.2 s of collapse), the largest position difference from the scene at
/// the origin over the largest displacement is 14-18 times eps |x|_max / dx in double (at
/// 1e-9 and 1e-7), 16-46 times in float up to 1e-5, and 200-230 times at 2e-5 and 4e-5, where
/// the error starts to change the flow. Hence the limit eps |x|_max / dx <= accuracy / 100.
/// The message gives the shift that fixes it (the scene's centre).
template <class Real, class Points>
void check_coordinate_precision(const Points& x, double dx, double accuracy = 1e-3, const char* what = "particle") {
  if (x.empty()) return;
  const double max_fraction = accuracy / 100;
  const int dim = static_cast<int>(x[0].size());
  std::vector<double> lo(dim, std::numeric_limits<double>::infinity()), hi(dim, -std::numeric_limits<double>::infinity());
  double amax = 0;
  for (const auto& p : x)
    for (int d = 0; d < dim; ++d) {
      const double v = static_cast<double>(p[d]);
      lo[d] = std::min(lo[d], v);
      hi[d] = std::max(hi[d], v);
      amax = std::max(amax, std::abs(v));
    }
  const double eps = static_cast<double>(std::numeric_limits<Real>::epsilon());
  const double step = eps * amax;
  if (!(step > max_fraction * dx)) return;
  std::string shift = "(";
  char buf[32];
  for (int d = 0; d < dim; ++d) {
    std::snprintf(buf, sizeof buf, "%.15g", std::round(0.5 * (lo[d] + hi[d])));
    shift += (d ? ", " : "") + std::string(buf);
  }
  shift += ")";
  throw std::invalid_argument(std::string("scene: ") + what + " coordinates reach " + detail::num(amax) + " m, where " +
                              (sizeof(Real) == 4 ? "float" : "this Real") + " resolves only " + detail::num(step) +
                              " m, above " + detail::num(max_fraction) + " dx = " + detail::num(max_fraction * dx) +
                              " m (results to " + detail::num(accuracy) + "): shift the origin (subtract " + shift +
                              ")" + (sizeof(Real) == 4 ? " or use double" : ""));
}

/// \brief Refuses bodies whose particles overlap another body's (or a planar wall) by more
/// than `max_fraction` of the smaller particle radius at start. Call after adding the bodies
/// and before the first step (it prepares the system); `walls` are the planar walls added to
/// it (the system does not list them).
template <class Contact, class Exec, class Real>
void check_initial_overlaps(dem::RigidBodySystem<Contact, Exec, Real>& sys,
                            const std::vector<dem::PlanarWall<Real>>& walls = {}, double max_fraction = 1e-3) {
  sys.prepare();
  if (sys.n_particles() == 0) return;
  using V3 = Vec<Real, 3>;
  const auto x = Exec::to_host(sys.x());
  const auto r = Exec::to_host(sys.radius());
  const auto body = Exec::to_host(sys.body_of());
  const auto b = sys.bodies_host();
  neighbor::CellGrid<exec::Serial, Real, 3> grid;
  grid.build(x, Real(2) * sys.max_radius());
  const auto view = grid.view();
  for (std::size_t i = 0; i < x.size(); ++i) {
    view.for_each_candidate(x[i], [&](Index j) {
      if (static_cast<std::size_t>(j) <= i || body[j] == body[i]) return;
      if (b[body[i]].fixed && b[body[j]].fixed) return;
      const double overlap = static_cast<double>(r[i] + r[j] - (x[i] - x[j]).norm());
      const double lim = max_fraction * static_cast<double>(std::min(r[i], r[j]));
      if (overlap > lim)
        throw std::invalid_argument("scene: bodies '" + sys.name(body[i]) + "' and '" + sys.name(body[j]) + "' overlap by " +
                                    detail::num(overlap) + " m at start (particles " + std::to_string(i) + " and " +
                                    std::to_string(j) + " at " + detail::point_str(x[i]) + "), above " +
                                    detail::num(max_fraction) + " of the particle radius = " + detail::num(lim) +
                                    " m: move them apart");
    });
  }
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const auto& wl = walls[w];
    const V3 o(wl.origin[0], wl.origin[1], wl.origin[2]), n(wl.normal[0], wl.normal[1], wl.normal[2]);
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (b[body[i]].fixed) continue;
      const V3 rel = x[i] - o;
      const V3 u(wl.u[0], wl.u[1], wl.u[2]), ww(wl.w[0], wl.w[1], wl.w[2]);
      if (std::abs(static_cast<double>(rel.dot(u))) > static_cast<double>(wl.half_u) ||
          std::abs(static_cast<double>(rel.dot(ww))) > static_cast<double>(wl.half_w))
        continue;
      const double overlap = static_cast<double>(r[i] - rel.dot(n));
      const double lim = max_fraction * static_cast<double>(r[i]);
      if (overlap > lim)
        throw std::invalid_argument("scene: body '" + sys.name(body[i]) + "' overlaps planar wall " + std::to_string(w) +
                                    " by " + detail::num(overlap) + " m at start (particle " + std::to_string(i) + " at " +
                                    detail::point_str(x[i]) + "), above " + detail::num(max_fraction) +
                                    " of the particle radius = " + detail::num(lim) + " m: move it out of the wall");
    }
  }
}

}  // namespace sphdem::analysis
