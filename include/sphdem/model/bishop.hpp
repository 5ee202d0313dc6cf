#pragma once
/// \file
/// \brief Bishop's simplified method of slices for circular slip surfaces, with a grid search
/// and a pattern-search refinement for the critical circle. Theory: docs/model.md.
#include "sphdem/model/slope_profile.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace sphdem::model {

/// \brief A slip circle in the section's (x, y) plane.
struct Circle {
  double xc = 0, yc = 0, r = 0;
  /// Lower arc height at x (NaN outside |x - xc| <= r).
  double lower(double x) const {
    const double d = r * r - (x - xc) * (x - xc);
    return d < 0 ? std::numeric_limits<double>::quiet_NaN() : yc - std::sqrt(d);
  }
};

/// \brief One slice of a trial circle (for plots and checks).
struct Slice {
  double x = 0, width = 0, y_base = 0, y_top = 0;
  double weight = 0;     ///< N per m of slope width
  double alpha = 0;      ///< base inclination (rad), positive where the base dips in the sliding direction
  double u = 0;          ///< pore pressure at the base (Pa)
  int layer = -1;        ///< layer holding the base
};

/// \brief Factor of safety of one circle.
struct BishopResult {
  bool valid = false;
  std::string reason;  ///< why a circle is invalid
  double fs = std::numeric_limits<double>::infinity();
  double fs_ordinary = std::numeric_limits<double>::infinity();  ///< Fellenius (ordinary method), for reference
  Circle circle;
  double x_entry = 0, x_exit = 0;  ///< where the arc meets the ground
  double area = 0;                 ///< sliding-mass area (m^2 per m)
  int slices = 0;
  int iterations = 0;
  int direction = 0;               ///< -1: mass moves to -x, +1: to +x
  std::vector<Slice> slice_data;   ///< filled when asked
};

/// \brief Options of one factor-of-safety evaluation.
struct BishopOptions {
  int slices = 200;        ///< equal-width slices between entry and exit
  double tolerance = 1e-7; ///< relative change of FS that ends the iteration
  int max_iterations = 200;
  double min_m_alpha = 0.0;  ///< reject circles with m_alpha below this at any slice (0: only non-physical)
  bool keep_slices = false;
};

namespace detail {
/// Finds the sub-intervals of [a, b] where f < 0 by sampling and bisection.
template <class F>
std::vector<std::array<double, 2>> negative_intervals(F f, double a, double b, int samples) {
  std::vector<std::array<double, 2>> out;
  auto refine = [&](double lo, double hi) {  // f(lo) and f(hi) differ in sign
    const bool lo_neg = f(lo) < 0;
    for (int it = 0; it < 60; ++it) {
      const double m = 0.5 * (lo + hi);
      if ((f(m) < 0) == lo_neg) lo = m;
      else hi = m;
    }
    return 0.5 * (lo + hi);
  };
  double x_prev = a;
  bool neg_prev = f(a) < 0;
  double start = neg_prev ? a : 0.0;
  for (int i = 1; i <= samples; ++i) {
    const double x = a + (b - a) * i / samples;
    const bool neg = f(x) < 0;
    if (neg && !neg_prev) start = refine(x_prev, x);
    if (!neg && neg_prev) out.push_back({start, refine(x_prev, x)});
    x_prev = x;
    neg_prev = neg;
  }
  if (neg_prev) out.push_back({start, b});
  return out;
}
}  // namespace detail

namespace detail {
/// Finds the one interval [xa, xb] where the arc lies below the ground; false (with
/// res.reason) when there is none, more than one, or the arc ends below the ground.
inline bool slip_interval(const SlopeSection& s, const Circle& c, double& xa, double& xb, BishopResult& res) {
  const double x0 = std::max(c.xc - c.r, s.surface.x_min());
  const double x1 = std::min(c.xc + c.r, s.surface.x_max());
  if (!(x1 > x0)) {
    res.reason = "circle outside the profile";
    return false;
  }
  auto below = [&](double x) { return c.lower(x) - s.surface(x); };
  const auto iv = negative_intervals(below, x0, x1, 400);
  if (iv.empty()) {
    res.reason = "circle does not cut the ground";
    return false;
  }
  if (iv.size() > 1) {
    res.reason = "circle cuts the ground more than twice";
    return false;
  }
  xa = iv[0][0];
  xb = iv[0][1];
  // An arc that ends below the ground (at the circle's side or the profile's end) would need a
  // vertical cut: not a valid slip surface.
  const double eps = 1e-9 * c.r;
  if (below(xa) < -eps * 1e3 || below(xb) < -eps * 1e3) {
    res.reason = "arc ends below the ground (circle side or profile end)";
    return false;
  }
  return true;
}

/// Weight per unit plan area of the column from y_base up to y_top at x: sum over layers of
/// gamma * thickness.
inline double column_weight(const SlopeSection& s, double x, double y_base, double y_top) {
  double w = 0, top = y_top;
  for (std::size_t k = 0; k < s.layers.size() && top > y_base; ++k) {
    const double bot = std::max(s.layers[k].bottom(x), y_base);
    if (top > bot) w += s.layers[k].unit_weight * (top - bot);
    top = std::min(top, s.layers[k].bottom(x));
  }
  return w;
}

/// Fills the equal-width slices of [xa, xb] (geometry, weight, base layer, pore pressure),
/// adds the sliding area to res.area and sum W (x - xc) to drive_dir; false
/// (with res.reason) when the circle cuts the firm base.
inline bool cut_slices(const SlopeSection& s, const Circle& c, double xa, double xb, std::vector<Slice>& sl,
                       double& drive_dir, BishopResult& res) {
  const int n = static_cast<int>(sl.size());
  const double b = (xb - xa) / n;
  for (int i = 0; i < n; ++i) {
    Slice& q = sl[static_cast<std::size_t>(i)];
    q.x = xa + (i + 0.5) * b;
    q.width = b;
    q.y_base = c.lower(q.x);
    q.y_top = s.surface(q.x);
    if (q.y_base < s.firm_base()(q.x)) {
      res.reason = "circle cuts the firm base";
      return false;
    }
    const double w = column_weight(s, q.x, q.y_base, q.y_top);
    q.weight = w * b;
    q.layer = s.layer_at(q.x, q.y_base + 1e-12 * c.r);
    if (q.layer < 0) q.layer = static_cast<int>(s.layers.size()) - 1;
    if (s.piezometric) q.u = s.unit_weight_water * std::max(0.0, (*s.piezometric)(q.x) - q.y_base);
    else q.u = s.ru * w;
    drive_dir += q.weight * (q.x - c.xc);
    res.area += (q.y_top - q.y_base) * b;
  }
  return true;
}

/// Sets each slice's base inclination for the sliding direction res.direction, the driving
/// sum W sin(alpha) and res.fs_ordinary (Fellenius); false (with res.reason) without a driving moment.
inline bool ordinary_fs(const SlopeSection& s, const Circle& c, std::vector<Slice>& sl, double& drive,
                        BishopResult& res) {
  const double sgn = -static_cast<double>(res.direction);  // sin(alpha) = sgn (x - xc) / r
  double num_ord = 0;
  for (auto& q : sl) {
    const double sa = sgn * (q.x - c.xc) / c.r;
    q.alpha = std::asin(std::clamp(sa, -1.0, 1.0));
    const auto& L = s.layers[static_cast<std::size_t>(q.layer)];
    const double tphi = std::tan(L.friction_deg * kPi / 180.0);
    const double ca = std::cos(q.alpha);
    const double base_len = q.width / ca;
    num_ord += L.cohesion * base_len + std::max(0.0, q.weight * ca - q.u * base_len) * tphi;
    drive += q.weight * sa;
  }
  if (!(drive > 0)) {
    res.reason = "no driving moment";
    return false;
  }
  res.fs_ordinary = num_ord / drive;
  return true;
}

/// Fixed-point iteration of Bishop's F from the ordinary-method value; false (with
/// res.reason) when m_alpha gets too small or the iteration does not converge.
inline bool bishop_iterate(const SlopeSection& s, const std::vector<Slice>& sl, double drive,
                           const BishopOptions& opt, double& F, BishopResult& res) {
  F = std::max(res.fs_ordinary, 1e-3);
  for (int it = 1; it <= opt.max_iterations; ++it) {
    double num = 0;
    double min_m = std::numeric_limits<double>::infinity();
    for (const auto& q : sl) {
      const auto& L = s.layers[static_cast<std::size_t>(q.layer)];
      const double tphi = std::tan(L.friction_deg * kPi / 180.0);
      const double m_alpha = std::cos(q.alpha) + std::sin(q.alpha) * tphi / F;
      min_m = std::min(min_m, m_alpha);
      num += (L.cohesion * q.width + (q.weight - q.u * q.width) * tphi) / m_alpha;
    }
    if (!(min_m > opt.min_m_alpha)) {
      res.reason = "m_alpha <= " + std::to_string(opt.min_m_alpha) + " at a slice (steep toe)";
      return false;
    }
    const double F_new = num / drive;
    res.iterations = it;
    if (std::abs(F_new - F) <= opt.tolerance * F) {
      F = F_new;
      res.valid = true;
      break;
    }
    F = F_new;
  }
  if (!res.valid) {
    res.reason = "iteration did not converge";
    return false;
  }
  return true;
}
}  // namespace detail

/// Bishop's simplified factor of safety of one circle:
/// F = sum [c b + (W - u b) tan(phi)] / m_alpha / sum W sin(alpha),
/// m_alpha = cos(alpha) + sin(alpha) tan(phi) / F, iterated from the ordinary-method value.
inline BishopResult bishop_fs(const SlopeSection& s, const Circle& c, const BishopOptions& opt = {}) {
  BishopResult res;
  res.circle = c;
  if (!(c.r > 0)) {
    res.reason = "radius <= 0";
    return res;
  }
  double xa = 0, xb = 0;
  if (!detail::slip_interval(s, c, xa, xb, res)) return res;
  res.x_entry = xa;
  res.x_exit = xb;
  const int n = opt.slices;
  std::vector<Slice> sl(static_cast<std::size_t>(n));
  double drive_dir = 0;
  if (!detail::cut_slices(s, c, xa, xb, sl, drive_dir, res)) return res;
  res.direction = drive_dir < 0 ? +1 : -1;  // mass moves away from the side with the moment
  double drive = 0;
  if (!detail::ordinary_fs(s, c, sl, drive, res)) return res;
  double F = 0;
  if (!detail::bishop_iterate(s, sl, drive, opt, F, res)) return res;
  res.fs = F;
  res.slices = n;
  if (opt.keep_slices) res.slice_data = std::move(sl);
  return res;
}

/// \brief Grid of trial centres and radii; empty ranges are chosen from the section.
struct CircleSearch {
  double xc_min = 0, xc_max = 0, yc_min = 0, yc_max = 0;  ///< centre box (automatic when min == max == 0)
  double r_min = 0, r_max = 0;                            ///< radius range (automatic when both 0)
  int nx = 21, ny = 21, nr = 21;
  bool refine = true;       ///< pattern search from the best grid circle
  double min_depth = 0;     ///< ignore circles whose deepest point is shallower than this below ground (m)
  BishopOptions bishop;
};

/// \brief Critical circle and bookkeeping of a search.
struct SearchResult {
  BishopResult best;
  int circles_tried = 0;
  int circles_valid = 0;
  CircleSearch grid;  ///< the grid actually used (after automatic choices)
};

namespace detail {
/// Fills the automatic centre box of the grid from the section's extent and height.
inline void complete_search_box(const SlopeSection& s, CircleSearch& g) {
  const double X0 = s.surface.x_min(), X1 = s.surface.x_max();
  const double L = X1 - X0;
  const double ytop = s.surface.y_max(), ylow = s.surface.y_min();
  const double H = std::max(ytop - ylow, 1e-3 * L);
  if (g.xc_min == 0 && g.xc_max == 0) {
    g.xc_min = X0;
    g.xc_max = X1;
  }
  if (g.yc_min == 0 && g.yc_max == 0) {
    g.yc_min = ytop + 0.1 * H;
    g.yc_max = ytop + std::max(2.0 * H, 0.5 * L);
  }
}

/// The trial evaluations of one search, with its bookkeeping in `out`.
struct CircleSearcher {
  const SlopeSection& s;
  CircleSearch g;
  double L = 0, H = 0;
  bool auto_r = false;
  SearchResult out;
  static constexpr double inf = std::numeric_limits<double>::infinity();

  CircleSearcher(const SlopeSection& sec, const CircleSearch& grid) : s(sec), g(grid) {
    L = s.surface.x_max() - s.surface.x_min();
    H = std::max(s.surface.y_max() - s.surface.y_min(), 1e-3 * L);
    auto_r = g.r_min == 0 && g.r_max == 0;
    out.grid = g;
  }

  /// Bishop FS of c (inf when invalid or shallower than min_depth); keeps the best.
  double evaluate(const Circle& c) {
    ++out.circles_tried;
    BishopResult r = bishop_fs(s, c, g.bishop);
    if (r.valid && g.min_depth > 0) {
      double depth = 0;  // of the slip below the ground, at the deepest of 51 stations
      for (int i = 0; i <= 50; ++i) {
        const double x = r.x_entry + (r.x_exit - r.x_entry) * i / 50.0;
        depth = std::max(depth, s.surface(x) - c.lower(x));
      }
      if (depth < g.min_depth) {
        r.valid = false;
        r.reason = "shallower than min_depth";
      }
    }
    if (r.valid) ++out.circles_valid;
    if (r.valid && r.fs < out.best.fs) out.best = r;
    return r.valid ? r.fs : inf;
  }

  std::array<double, 2> radius_range(double xc, double yc) const {
    if (!auto_r) return std::array<double, 2>{g.r_min, g.r_max};
    // From just touching the ground below the centre to tangent to the lowest firm base.
    return std::array<double, 2>{std::max(1e-3 * H, yc - s.surface(xc)), yc - s.firm_base().y_min()};
  }

  /// `nr` radii over (r0, r1] plus those through the profile's vertices, sorted.
  std::vector<double> trial_radii(double xc, double yc, double r0, double r1) const {
    std::vector<double> rs;
    for (int k = 0; k < g.nr; ++k) rs.push_back(g.nr == 1 ? r1 : r0 + (r1 - r0) * (k + 1.0) / g.nr);
    for (const auto& p : s.surface.points()) {
      const double rv = std::hypot(p.x() - xc, p.y() - yc);
      if (rv > r0 && rv <= r1) rs.push_back(rv);
    }
    std::sort(rs.begin(), rs.end());
    return rs;
  }

  /// Golden-section search of FS(r) on [a, b], 25 steps; returns {fs, r} of the better last probe.
  std::array<double, 2> golden_section(double xc, double yc, double a, double b) {
    const double gr = 0.5 * (std::sqrt(5.0) - 1.0);
    double c1 = b - gr * (b - a), c2 = a + gr * (b - a);
    double f1 = evaluate({xc, yc, c1}), f2 = evaluate({xc, yc, c2});
    for (int it = 0; it < 25; ++it) {
      if (f1 < f2) {
        b = c2;
        c2 = c1;
        f2 = f1;
        c1 = b - gr * (b - a);
        f1 = evaluate({xc, yc, c1});
      } else {
        a = c1;
        c1 = c2;
        f1 = f2;
        c2 = a + gr * (b - a);
        f2 = evaluate({xc, yc, c2});
      }
    }
    return std::array<double, 2>{std::min(f1, f2), f1 < f2 ? c1 : c2};
  }

  /// min over r of FS(xc, yc, r); returns {fs, r}.
  std::array<double, 2> best_radius(double xc, double yc) {
    const auto [r0, r1] = radius_range(xc, yc);
    if (!(r1 > r0)) return std::array<double, 2>{inf, 0.0};
    const std::vector<double> rs = trial_radii(xc, yc, r0, r1);
    double fbest = inf, rbest = 0;
    std::size_t ibest = 0;
    for (std::size_t i = 0; i < rs.size(); ++i) {
      const double f = evaluate({xc, yc, rs[i]});
      if (f < fbest) {
        fbest = f;
        rbest = rs[i];
        ibest = i;
      }
    }
    if (!(fbest < inf)) return std::array<double, 2>{inf, 0.0};
    // Golden section on each side of the best sample (the minimum may sit on a kink).
    for (int side = 0; side < 2; ++side) {
      const double a = side == 0 ? (ibest > 0 ? rs[ibest - 1] : r0) : rbest;
      const double b = side == 0 ? rbest : (ibest + 1 < rs.size() ? rs[ibest + 1] : r1);
      const auto [fm, rm] = golden_section(xc, yc, a, b);
      if (fm < fbest) {
        fbest = fm;
        rbest = rm;
      }
    }
    return std::array<double, 2>{fbest, rbest};
  }

  /// Best centre of the nx x ny grid; fc gets its FS.
  Circle grid_scan(double& fc) {
    Circle c;
    for (int i = 0; i < g.nx; ++i)
      for (int j = 0; j < g.ny; ++j) {
        const double xc = g.nx == 1 ? g.xc_min : g.xc_min + (g.xc_max - g.xc_min) * i / (g.nx - 1);
        const double yc = g.ny == 1 ? g.yc_min : g.yc_min + (g.yc_max - g.yc_min) * j / (g.ny - 1);
        const auto [f, r] = best_radius(xc, yc);
        if (f < fc) {
          fc = f;
          c = {xc, yc, r};
        }
      }
    return c;
  }

  /// Compass search of the centre from c, halving the step down to 1e-4 of the profile length.
  void compass_refine(Circle& c, double& fc) {
    double step = std::max({(g.xc_max - g.xc_min) / std::max(g.nx - 1, 1),
                            (g.yc_max - g.yc_min) / std::max(g.ny - 1, 1), 1e-3 * L});
    const double stop = 1e-4 * L;
    while (step > stop) {
      bool improved = false;
      for (const auto& d : {std::array<double, 2>{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const double xc = c.xc + d[0] * step, yc = c.yc + d[1] * step;
        const auto [f, r] = best_radius(xc, yc);
        if (f < fc) {
          fc = f;
          c = {xc, yc, r};
          improved = true;
          break;
        }
      }
      if (!improved) step *= 0.5;
    }
  }
};
}  // namespace detail

/// Searches for the circle of minimum Bishop FS. For every trial centre the radius is
/// minimised separately: `nr` radii over the range plus the radii through each vertex of the
/// ground profile (critical circles often pass through the toe, where FS(r) has a kink), then a
/// golden-section refinement. The centre is refined by a compass search from the grid optimum.
inline SearchResult search_critical_circle(const SlopeSection& s, CircleSearch g = {}) {
  detail::complete_search_box(s, g);
  detail::CircleSearcher search(s, g);
  double fc = detail::CircleSearcher::inf;
  Circle c = search.grid_scan(fc);
  if (g.refine && fc < detail::CircleSearcher::inf) search.compass_refine(c, fc);
  SearchResult& out = search.out;
  if (out.best.valid) {
    BishopOptions o = g.bishop;
    o.keep_slices = true;
    out.best = bishop_fs(s, out.best.circle, o);
  }
  return out;
}

}  // namespace sphdem::model
