#pragma once
/// \file
/// \brief Particles on a simple cubic lattice of spacing dx anchored at the origin (points at
/// (i + 1/2) dx), so that every region filled with the same dx shares one lattice and regions
/// that do not overlap never put two particles on one site. Pure C++/Eigen.
#include "sphdem/geometry/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace sphdem::geometry {

/// \brief Integer lattice index range [lo, hi] per axis covering a box.
struct LatticeRange {
  Eigen::Vector3i lo, hi;
  long long count() const {
    const Eigen::Vector3i n = (hi - lo).array() + 1;
    return (n.array() > 0).all() ? static_cast<long long>(n.x()) * n.y() * n.z() : 0;
  }
};

inline double lattice_coord(int i, double dx) { return (i + 0.5) * dx; }

inline LatticeRange lattice_range(const Aabb& box, double dx) {
  if (!(dx > 0)) throw std::invalid_argument("lattice: dx must be > 0");
  LatticeRange r;
  for (int k = 0; k < 3; ++k) {
    r.lo[k] = static_cast<int>(std::ceil(box.lo[k] / dx - 0.5));
    r.hi[k] = static_cast<int>(std::floor(box.hi[k] / dx - 0.5));
  }
  return r;
}

/// Visits every lattice point inside `box`; `f(point)` is called in x-fastest order.
template <class F>
void for_each_lattice_point(const Aabb& box, double dx, F&& f) {
  const LatticeRange r = lattice_range(box, dx);
  for (int k = r.lo.z(); k <= r.hi.z(); ++k)
    for (int j = r.lo.y(); j <= r.hi.y(); ++j)
      for (int i = r.lo.x(); i <= r.hi.x(); ++i)
        f(Eigen::Vector3d(lattice_coord(i, dx), lattice_coord(j, dx), lattice_coord(k, dx)));
}

/// Lattice points of `box` for which `inside(point)` holds.
template <class Pred>
std::vector<Eigen::Vector3d> lattice_fill(const Aabb& box, double dx, Pred&& inside) {
  std::vector<Eigen::Vector3d> pts;
  for_each_lattice_point(box, dx, [&](const Eigen::Vector3d& p) {
    if (inside(p)) pts.push_back(p);
  });
  return pts;
}

/// Lattice points inside a closed mesh. Uses one ray per (x, y) column along +z and the
/// crossing parity, which is O(columns x triangles) instead of a winding number per point.
inline std::vector<Eigen::Vector3d> lattice_fill_mesh(const TriangleMesh& m, double dx) {
  const Aabb box = bounding_box(m);
  const LatticeRange r = lattice_range(box, dx);
  std::vector<Eigen::Vector3d> pts;
  if (r.count() == 0) return pts;
  const int nx = r.hi.x() - r.lo.x() + 1, ny = r.hi.y() - r.lo.y() + 1;
  std::vector<std::vector<double>> hits(static_cast<std::size_t>(nx) * ny);
  // Each triangle adds its crossing height to the columns whose (x, y) it covers. A tiny
  // irrational shift of the ray keeps it off edges and vertices.
  const double sx = 1.234567e-7 * dx, sy = 2.345678e-7 * dx;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d& a = m.vertices[t[0]];
    const Eigen::Vector3d& b = m.vertices[t[1]];
    const Eigen::Vector3d& c = m.vertices[t[2]];
    const double xmin = std::min({a.x(), b.x(), c.x()}), xmax = std::max({a.x(), b.x(), c.x()});
    const double ymin = std::min({a.y(), b.y(), c.y()}), ymax = std::max({a.y(), b.y(), c.y()});
    const int i0 = std::max(r.lo.x(), static_cast<int>(std::ceil((xmin - sx) / dx - 0.5)));
    const int i1 = std::min(r.hi.x(), static_cast<int>(std::floor((xmax - sx) / dx - 0.5)));
    const int j0 = std::max(r.lo.y(), static_cast<int>(std::ceil((ymin - sy) / dx - 0.5)));
    const int j1 = std::min(r.hi.y(), static_cast<int>(std::floor((ymax - sy) / dx - 0.5)));
    const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (det == 0) continue;  // vertical triangle: no crossing
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double px = lattice_coord(i, dx) + sx, py = lattice_coord(j, dx) + sy;
        // Barycentric coordinates of (px, py) in the projected triangle.
        const double l1 = ((px - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (py - a.y())) / det;
        const double l2 = ((b.x() - a.x()) * (py - a.y()) - (px - a.x()) * (b.y() - a.y())) / det;
        const double l0 = 1.0 - l1 - l2;
        if (l0 < 0 || l1 < 0 || l2 < 0) continue;
        hits[static_cast<std::size_t>(j - r.lo.y()) * nx + (i - r.lo.x())].push_back(l0 * a.z() + l1 * b.z() +
                                                                                     l2 * c.z());
      }
  }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      auto& h = hits[static_cast<std::size_t>(j) * nx + i];
      if (h.size() < 2) continue;
      std::sort(h.begin(), h.end());
      for (std::size_t q = 0; q + 1 < h.size(); q += 2) {
        const int k0 = std::max(r.lo.z(), static_cast<int>(std::ceil(h[q] / dx - 0.5)));
        const int k1 = std::min(r.hi.z(), static_cast<int>(std::floor(h[q + 1] / dx - 0.5)));
        for (int k = k0; k <= k1; ++k)
          pts.emplace_back(lattice_coord(i + r.lo.x(), dx), lattice_coord(j + r.lo.y(), dx), lattice_coord(k, dx));
      }
    }
  return pts;
}

}  // namespace sphdem::geometry
