#pragma once
/// \file
/// \brief Observables of a column-collapse deposit against an experiment (Bui et al. 2008):
/// the free-surface profile h(x) from the particle volume, the front where the deposit has a
/// given thickness, the surface error Pd, the final failure line (edge of the undeformed
/// region) and the one-particle toe. Host-side, on soil positions `x` (x along the flow,
/// y up; in 3D z across) with the back wall at x = 0 and the floor at y = 0. Compute and return;
/// nothing is written.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sphdem::analysis {

/// A measured profile: stations x and values y (two-column CSV, '#' comments, one header line).
struct ReferenceCurve {
  std::vector<double> x, y;

  static ReferenceCurve read_csv(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::invalid_argument("reference curve: cannot open '" + path + "'");
    ReferenceCurve c;
    std::string line;
    bool header = false;
    int lineno = 0;
    while (std::getline(in, line)) {
      ++lineno;
      if (line.empty() || line[0] == '#') continue;
      if (!header) {  // the first non-comment line names the columns
        header = true;
        continue;
      }
      std::replace(line.begin(), line.end(), ',', ' ');
      std::istringstream row(line);
      double a = 0, b = 0;
      if (!(row >> a >> b) || !std::isfinite(a) || !std::isfinite(b))
        throw std::invalid_argument("reference curve '" + path + "' line " + std::to_string(lineno) + ": expected two numbers");
      c.x.push_back(a);
      c.y.push_back(b);
    }
    if (c.x.size() < 2) throw std::invalid_argument("reference curve '" + path + "': fewer than 2 rows");
    return c;
  }
};

/// Thickness of the deposit at `x_at`: each particle's area `particle_area` (dx^Dim / depth)
/// spread along x by a hat of half-width `half_width`, mirrored in the back wall (x = 0) so
/// that the wall does not halve the thickness next to it. Volume-based: a thin sheet of
/// scattered particles counts by its volume, not by its top particle, so the measure does not
/// shrink with dx.
template <class P>
double deposit_thickness(const std::vector<P>& x, double x_at, double particle_area, double half_width) {
  double h = 0;
  for (const auto& p : x) {
    const double xi = double(p[0]);
    h += std::max(0.0, 1 - std::abs(xi - x_at) / half_width) + std::max(0.0, 1 - std::abs(xi + x_at) / half_width);
  }
  return h * particle_area / half_width;
}

/// deposit_thickness at each station.
template <class P>
std::vector<double> deposit_profile(const std::vector<P>& x, const std::vector<double>& stations, double particle_area,
                                    double half_width) {
  std::vector<double> h;
  h.reserve(stations.size());
  for (const double s : stations) h.push_back(deposit_thickness(x, s, particle_area, half_width));
  return h;
}

/// The front where the deposit is `thickness` thick: scanning from the wall in steps of
/// `step`, the first x where deposit_thickness falls below `thickness` (linear between the
/// two samples); 0 when it is thinner already at the wall.
template <class P>
double thickness_front(const std::vector<P>& x, double thickness, double particle_area, double half_width,
                       double step = 5e-4) {
  if (!(thickness > 0) || !(particle_area > 0) || !(half_width > 0) || !(step > 0))
    throw std::invalid_argument("thickness_front: thickness, particle_area, half_width and step must be > 0");
  double xmax = 0;
  for (const auto& p : x) xmax = std::max(xmax, double(p[0]));
  double x_prev = 0, h_prev = deposit_thickness(x, 0.0, particle_area, half_width);
  if (h_prev < thickness) return 0;
  for (double s = step; s <= xmax + half_width + step; s += step) {
    const double h = deposit_thickness(x, s, particle_area, half_width);
    if (h < thickness) return x_prev + (h_prev - thickness) / (h_prev - h) * (s - x_prev);
    x_prev = s;
    h_prev = h;
  }
  return xmax + half_width;
}

/// Surface error Pd = sqrt(sum (h_num - h_exp)^2 / sum h_exp^2) over the stations.
inline double surface_error_pd(const std::vector<double>& h_num, const std::vector<double>& h_exp) {
  if (h_num.size() != h_exp.size() || h_exp.empty()) throw std::invalid_argument("surface_error_pd: profiles differ in size or are empty");
  double num = 0, den = 0;
  for (std::size_t i = 0; i < h_exp.size(); ++i) {
    num += (h_num[i] - h_exp[i]) * (h_num[i] - h_exp[i]);
    den += h_exp[i] * h_exp[i];
  }
  if (!(den > 0)) throw std::invalid_argument("surface_error_pd: the reference profile is zero");
  return std::sqrt(num / den);
}

/// Largest |h_num - h_exp| over the stations with x <= x_max.
inline double max_surface_deviation(const std::vector<double>& stations, const std::vector<double>& h_num,
                                    const std::vector<double>& h_exp, double x_max) {
  double m = 0;
  for (std::size_t i = 0; i < stations.size(); ++i)
    if (stations[i] <= x_max + 1e-12) m = std::max(m, std::abs(h_num[i] - h_exp[i]));
  return m;
}

/// Highest soil surface: top particle + dx/2.
template <class P>
double top_height(const std::vector<P>& x, double dx) {
  double h = 0;
  for (const auto& p : x) h = std::max(h, double(p[1]) + dx / 2);
  return h;
}

/// The one-particle toe: farthest particle + dx/2 (grows as dx falls: reported, not a
/// convergent measure).
template <class P>
double farthest_particle(const std::vector<P>& x, double dx) {
  double r = 0;
  for (const auto& p : x) r = std::max(r, double(p[0]) + dx / 2);
  return r;
}

/// Least-squares line through the edge of the undeformed region.
struct FailureLine {
  double angle_deg = std::numeric_limits<double>::quiet_NaN();  ///< from the horizontal
  double foot_m = std::numeric_limits<double>::quiet_NaN();     ///< where the line meets y = 0
  std::vector<double> x, y;                                     ///< the edge points
};

/// The final failure line: in each initial row of particles (height dx), the edge of the
/// undeformed region is halfway between the last particle from the wall that moved less than
/// `threshold` (accumulated displacement |x - x0|) and the first one that moved more. Rows
/// that moved from the wall on, or not at all, have no edge. x = a + b y by least squares
/// through the edges (x is what is measured in a row): angle atan(1/|b|), foot a.
/// NaN with fewer than 3 edges.
template <class P>
FailureLine failure_line(const std::vector<P>& x0, const std::vector<P>& x, double dx, double threshold) {
  if (x0.size() != x.size()) throw std::invalid_argument("failure_line: x0 and x differ in size");
  if (!(dx > 0) || !(threshold > 0)) throw std::invalid_argument("failure_line: dx and threshold must be > 0");
  double ymax = 0;
  for (const auto& p : x0) ymax = std::max(ymax, double(p[1]));
  const int nrow = static_cast<int>(ymax / dx) + 1;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> first_moved(nrow, inf), last_still(nrow, -inf);
  for (std::size_t i = 0; i < x0.size(); ++i) {
    const int r = std::clamp(static_cast<int>(double(x0[i][1]) / dx), 0, nrow - 1);
    double d2 = 0;
    for (int k = 0; k < static_cast<int>(x0[i].size()); ++k) d2 += double(x[i][k] - x0[i][k]) * double(x[i][k] - x0[i][k]);
    if (std::sqrt(d2) > threshold) first_moved[r] = std::min(first_moved[r], double(x0[i][0]));
  }
  for (std::size_t i = 0; i < x0.size(); ++i) {
    const int r = std::clamp(static_cast<int>(double(x0[i][1]) / dx), 0, nrow - 1);
    double d2 = 0;
    for (int k = 0; k < static_cast<int>(x0[i].size()); ++k) d2 += double(x[i][k] - x0[i][k]) * double(x[i][k] - x0[i][k]);
    if (std::sqrt(d2) <= threshold && double(x0[i][0]) < first_moved[r]) last_still[r] = std::max(last_still[r], double(x0[i][0]));
  }
  FailureLine f;
  for (int r = 0; r < nrow; ++r) {
    if (first_moved[r] == inf || last_still[r] == -inf) continue;
    f.x.push_back(0.5 * (first_moved[r] + last_still[r]));
    f.y.push_back((r + 0.5) * dx);
  }
  const int n = static_cast<int>(f.x.size());
  if (n < 3) return f;
  double sy = 0, sx = 0, syy = 0, sxy = 0;
  for (int k = 0; k < n; ++k) {
    sy += f.y[k];
    sx += f.x[k];
    syy += f.y[k] * f.y[k];
    sxy += f.y[k] * f.x[k];
  }
  const double b = (n * sxy - sx * sy) / (n * syy - sy * sy);
  f.foot_m = (sx - b * sy) / n;
  f.angle_deg = std::atan2(1.0, std::abs(b)) * 180.0 / 3.14159265358979323846;
  return f;
}

/// Everything the column-collapse validation reads from a final deposit.
struct ColumnDeposit {
  double final_height_m = 0;
  double front_2cm_m = 0, front_1cm_m = 0;  ///< where the deposit is 2 cm / 1 cm thick
  double surface_error_pd = 0;              ///< over all experimental stations
  double max_dh_m = 0;                      ///< over the stations with x <= dh_x_max
  double toe_m = 0;                         ///< farthest particle + dx/2
  FailureLine failure;
  std::vector<double> stations, h_num, h_exp;
};

/// Settings of ColumnDeposit::measure: fixed lengths, not multiples of dx.
struct DepositSettings {
  double half_width = 0.01;        ///< hat smoothing the particle volume along x [m]
  double dh_x_max = 0.40;          ///< |dh| is read out to here [m]
  double move_threshold = 0.0015;  ///< undeformed: moved less than this [m]
};

/// The deposit of soil positions `x` (initial `x0`, spacing dx, out-of-plane extent `across`:
/// 1 in 2D, the depth in 3D) against the experimental surface `surface`.
template <class P>
ColumnDeposit measure_deposit(const std::vector<P>& x0, const std::vector<P>& x, double dx, double across,
                              const ReferenceCurve& surface, const DepositSettings& set = {}) {
  if (!(dx > 0) || !(across > 0)) throw std::invalid_argument("measure_deposit: dx and across must be > 0");
  const int dim = x.empty() ? 2 : static_cast<int>(x[0].size());
  const double area = std::pow(dx, dim) / across;
  ColumnDeposit d;
  d.final_height_m = top_height(x, dx);
  d.front_2cm_m = thickness_front(x, 0.02, area, set.half_width);
  d.front_1cm_m = thickness_front(x, 0.01, area, set.half_width);
  d.stations = surface.x;
  d.h_exp = surface.y;
  d.h_num = deposit_profile(x, surface.x, area, set.half_width);
  d.surface_error_pd = surface_error_pd(d.h_num, d.h_exp);
  d.max_dh_m = max_surface_deviation(d.stations, d.h_num, d.h_exp, set.dh_x_max);
  d.toe_m = farthest_particle(x, dx);
  d.failure = failure_line(x0, x, dx, set.move_threshold);
  return d;
}

}  // namespace sphdem::analysis
