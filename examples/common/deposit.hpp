#pragma once
// Runout at a fixed deposit thickness, shared by the landslide studies. The soil front
// (soil_observables.hpp) follows the farthest few particles, so it moves with the spacing:
// a particle is dx thick. This one follows the farthest point where the soil lies at least
// `thickness` deep, the depth measured as soil volume per plan area over a disk of fixed
// radius, so it compares runs at different spacings. Host code; nvcc-safe.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

namespace landslide {

/// How the deposit depth is measured: soil volume within `radius` (m) in plan (x, y) over
/// the disk's area, compared with `thickness` (m).
struct DepositRule {
  double radius = 0, thickness = 0;
};

/// The largest `along(x)` over the soil particles (kind == soil_kind) that `keep(x)`, where the deposit around the
/// particle (itself included) is at least `rule.thickness` deep; each particle stands for
/// `volume` m3. NaN when no particle qualifies.
template <class P, class Keep, class Along>
double runout_at_thickness(const std::vector<P>& x, const std::vector<int>& kind, int soil_kind, double volume,
                           const DepositRule& rule, Keep&& keep, Along&& along) {
  const double r = rule.radius, r2 = r * r;
  std::vector<Eigen::Vector2d> pts;
  std::vector<double> proj;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (kind[i] == soil_kind && keep(x[i])) {
      pts.emplace_back(static_cast<double>(x[i][0]), static_cast<double>(x[i][1]));
      proj.push_back(along(x[i]));
    }
  // Plan cells of the disk radius: the neighbours of a point lie in its 3 x 3 cells.
  auto cell = [&](double v) { return static_cast<std::int64_t>(std::floor(v / r)); };
  auto key = [](std::int64_t a, std::int64_t b) { return (a << 32) ^ (b & 0xffffffff); };
  std::unordered_map<std::int64_t, std::vector<std::size_t>> grid;
  for (std::size_t i = 0; i < pts.size(); ++i) grid[key(cell(pts[i].x()), cell(pts[i].y()))].push_back(i);
  const double needed = rule.thickness * 3.14159265358979323846 * r2 / volume;  // particles in the disk
  double best = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (proj[i] <= best) continue;
    const std::int64_t cx = cell(pts[i].x()), cy = cell(pts[i].y());
    double n = 0;
    for (std::int64_t a = cx - 1; a <= cx + 1; ++a)
      for (std::int64_t b = cy - 1; b <= cy + 1; ++b) {
        const auto it = grid.find(key(a, b));
        if (it == grid.end()) continue;
        for (const std::size_t j : it->second) n += (pts[j] - pts[i]).squaredNorm() <= r2;
      }
    if (n >= needed) best = proj[i];
  }
  return best;
}

}  // namespace landslide
