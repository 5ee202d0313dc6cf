#pragma once
/// \file
/// \brief A landslide mass on a terrain raster: the release lens T(u, v) = T0 (1 - r^n)
/// (r^2 = u^2 + v^2, u and v the plan coordinates along and across the flow over the half
/// length and half width of the slide's ellipse) added on top of the terrain, which stays the
/// slip surface (bedrock); rocks placed in the mass; the soil lattice around them; the fixed
/// boundary particles that follow the bedrock. Host code: it builds, the drivers simulate.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sphdem/geometry/lattice.hpp"
#include "sphdem/geometry/mesh.hpp"
#include "sphdem/geometry/terrain.hpp"
#include "sphdem/model/mixture.hpp"

namespace sphdem::model {

/// \brief The release lens in the terrain's local plan frame.
struct ReleaseLens {
  Eigen::Vector2d center{435, 333};
  double azimuth_deg = 120;  ///< flow direction, from +x (east) counter-clockwise
  double half_length = 110, half_width = 95, depth = 70, exponent = 4;
  Eigen::Vector2d dir() const {
    const double a = azimuth_deg * M_PI / 180;
    return {std::cos(a), std::sin(a)};
  }
  Eigen::Vector2d lateral() const { return {-dir().y(), dir().x()}; }
  /// Vertical thickness of the release mass above the terrain at plan point (x, y).
  double depth_at(double x, double y) const {
    const Eigen::Vector2d p = Eigen::Vector2d(x, y) - center;
    const double u = p.dot(dir()) / half_length, v = p.dot(lateral()) / half_width;
    const double r2 = u * u + v * v;
    return r2 < 1 ? depth * (1 - std::pow(r2, 0.5 * exponent)) : 0.0;
  }
  /// Distance of point x from the lens centre along the flow (plan).
  template <class P>
  double along(const P& x) const {
    return (x[0] - center.x()) * dir().x() + (x[1] - center.y()) * dir().y();
  }
};

/// \brief The mass between the bedrock and the terrain over the lens, as model::place_rocks
/// wants it (volume(), box(), clearance()), with the rocks already placed as obstacles.
struct TerrainMass {
  const geometry::Raster* top = nullptr;
  const geometry::Raster* bed = nullptr;
  const ReleaseLens* lens = nullptr;
  double volume_ = 0;
  geometry::Aabb box_;
  /// Obstacles (already placed rocks): their meshes, centres and bounding radii.
  struct Obstacle {
    const geometry::TriangleMesh* mesh;
    Eigen::Vector3d center;
    double radius;
  };
  std::vector<Obstacle> obstacles;

  static double cos_slope(const geometry::Raster& r, double x, double y) {
    const double e = 1.0;
    const double gx = (r.height(x + e, y) - r.height(x - e, y)) / (2 * e);
    const double gy = (r.height(x, y + e) - r.height(x, y - e)) / (2 * e);
    const double c = 1.0 / std::sqrt(1 + gx * gx + gy * gy);
    return std::isfinite(c) ? c : 1.0;
  }
  double volume() const { return volume_; }
  geometry::Aabb box() const { return box_; }
  /// Is p between the bedrock and the terrain, over the lens?
  bool contains(const Eigen::Vector3d& p) const {
    if (lens->depth_at(p.x(), p.y()) <= 0) return false;
    const double zt = top->height(p.x(), p.y()), zb = bed->height(p.x(), p.y());
    return p.z() > zb && p.z() < zt;
  }
  /// Signed distance-like clearance (> 0 inside): vertical gaps to the bedrock and the
  /// terrain times the cosine of their slope, and the gaps to the obstacles.
  double clearance(const Eigen::Vector3d& p) const {
    const double zt = top->height(p.x(), p.y()), zb = bed->height(p.x(), p.y());
    if (!std::isfinite(zt) || !std::isfinite(zb) || lens->depth_at(p.x(), p.y()) <= 0) return -1e30;
    double c = std::min((p.z() - zb) * cos_slope(*bed, p.x(), p.y()), (zt - p.z()) * cos_slope(*top, p.x(), p.y()));
    for (const auto& o : obstacles) {
      if ((p - o.center).norm() - o.radius >= c) continue;  // cannot lower c
      c = std::min(c, geometry::MeshInside(*o.mesh)(p) ? -1.0 : geometry::distance_to_surface(*o.mesh, p));
    }
    return c;
  }
};

/// \brief The terrain with a release lens on it.
struct TerrainRelease {
  geometry::Raster bed;   ///< the terrain: slip surface, fixed
  geometry::Raster top;   ///< the terrain plus the lens
  ReleaseLens lens;
  geometry::Aabb plan;    ///< the lens ellipse's plan box (z = 0)
  double volume = 0;      ///< of the mass, summed on a 1 m plan grid (m^3)
  geometry::Aabb box;     ///< of the mass
  double downslope_azimuth_deg = 0;  ///< mean downslope direction over the lens
  /// The mass for place_rocks; points into this object (keep it alive and in place).
  TerrainMass mass() const { return {&top, &bed, &lens, volume, box, {}}; }
};

namespace detail {

/// The ellipse's plan box; throws where the ellipse leaves the valid terrain.
inline geometry::Aabb lens_plan(const geometry::Raster& top, const ReleaseLens& lens) {
  geometry::Aabb plan;
  for (int k = 0; k < 64; ++k) {
    const double a = 2 * M_PI * k / 64;
    const Eigen::Vector2d p = lens.center + lens.dir() * (lens.half_length * std::cos(a)) +
                              lens.lateral() * (lens.half_width * std::sin(a));
    if (!std::isfinite(top.height(p.x(), p.y())))
      throw std::invalid_argument("slide: the ellipse leaves the valid terrain at (" + std::to_string(p.x()) + ", " +
                                  std::to_string(p.y()) + ") m; move slide.center or shrink it");
    plan.extend(Eigen::Vector3d(p.x(), p.y(), 0));
  }
  return plan;
}

/// Volume and box of the mass on a 1 m plan grid.
inline void measure_mass(TerrainRelease& r) {
  double zlo = 1e30, zhi = -1e30, vol = 0;
  const double s = 1.0;
  for (double y = r.plan.lo.y(); y <= r.plan.hi.y(); y += s)
    for (double x = r.plan.lo.x(); x <= r.plan.hi.x(); x += s) {
      if (r.lens.depth_at(x, y) <= 0) continue;
      const double zt = r.top.height(x, y), zb = r.bed.height(x, y);
      vol += std::max(0.0, zt - zb) * s * s;
      zlo = std::min(zlo, zb), zhi = std::max(zhi, zt);
    }
  r.volume = vol;
  r.box.extend(Eigen::Vector3d(r.plan.lo.x(), r.plan.lo.y(), zlo));
  r.box.extend(Eigen::Vector3d(r.plan.hi.x(), r.plan.hi.y(), zhi));
}

/// Mean downslope azimuth (degrees) of the bedrock over the lens, on a 5 m grid.
inline double downslope_azimuth(const TerrainRelease& r) {
  Eigen::Vector2d downslope = Eigen::Vector2d::Zero();
  const auto& bed = r.bed;
  for (double y = r.plan.lo.y(); y <= r.plan.hi.y(); y += 5)
    for (double x = r.plan.lo.x(); x <= r.plan.hi.x(); x += 5)
      if (r.lens.depth_at(x, y) > 0)
        downslope -= Eigen::Vector2d(bed.height(x + 1, y) - bed.height(x - 1, y), bed.height(x, y + 1) - bed.height(x, y - 1));
  return std::atan2(downslope.y(), downslope.x()) * 180 / M_PI;
}

}  // namespace detail

/// The terrain `bed` (local frame) with `lens` on top; `name` (the terrain file) is for errors.
inline TerrainRelease make_release(geometry::Raster bed, const ReleaseLens& lens, const std::string& name) {
  TerrainRelease r;
  r.lens = lens;
  r.top = bed;
  double max_cut = 0;
  for (int j = 0; j < r.top.nrows; ++j)
    for (int i = 0; i < r.top.ncols; ++i) {
      const double d = lens.depth_at(r.top.x0 + i * r.top.cell, r.top.y0 + j * r.top.cell);
      if (d > 0 && !std::isnan(r.top.at(i, j))) r.top.at(i, j) += d, max_cut = std::max(max_cut, d);
    }
  if (max_cut <= 0) throw std::invalid_argument("slide: the ellipse lies outside the terrain '" + name + "'");
  r.bed = std::move(bed);
  r.plan = detail::lens_plan(r.top, lens);
  detail::measure_mass(r);
  r.downslope_azimuth_deg = detail::downslope_azimuth(r);
  return r;
}

/// \brief Two rock size classes: the large one placed first, the small one around it.
struct RockClasses {
  RockOptions base;  ///< content (both classes), seed, density, small class's sizes
  double large_min = 30, large_max = 50, large_fraction = 0.5;
};

/// Rocks of both classes in `mass`, `gap` clear of its surfaces and each other, shifted
/// onto the lattice of spacing `dx`; each discretised on it (a rock too small for any
/// lattice site gets one particle at its centroid).
inline std::vector<RockInstance> place_rock_classes(const TerrainMass& mass, const RockLibrary& lib,
                                                    const RockClasses& rc, double gap, double dx) {
  std::vector<RockInstance> rocks;
  RockOptions big = rc.base, small = rc.base;
  big.content = rc.base.content * rc.large_fraction;
  big.size_min = rc.large_min;
  big.size_max = rc.large_max;
  small.content = rc.base.content * (1 - rc.large_fraction);
  small.seed = rc.base.seed + 7919;
  if (big.content > 0) rocks = place_rocks(mass, lib, big, gap, dx);
  TerrainMass rest = mass;
  for (const auto& r : rocks) rest.obstacles.push_back({&r.part.mesh, r.position, bounding_radius(r.part.mesh, r.position)});
  if (small.content > 0) {
    auto more = place_rocks(rest, lib, small, gap, dx);
    for (auto& r : more) rocks.push_back(std::move(r));
  }
  for (auto& r : rocks) discretise(r.part, dx);
  for (auto& r : rocks)
    if (r.part.fill.empty()) r.part.fill.push_back(r.part.props.centroid);
  return rocks;
}

/// \brief The soil lattice of a mass.
struct SoilFill {
  std::vector<Eigen::Vector3d> soil;  ///< lattice sites in the mass, clear of the rocks
  long body_sites = 0;                ///< lattice sites in the mass (rocks included)
  long rock_particles = 0;
};

namespace detail {

/// Points by lattice cell: which lie within `radius` (< dx) of a point.
class CellPoints {
 public:
  CellPoints(const std::vector<Eigen::Vector3d>& pts, double dx) : dx_(dx) {
    for (const auto& p : pts) items_.push_back({cell(p), p});
    std::stable_sort(items_.begin(), items_.end(), [](const Item& a, const Item& b) { return a.key < b.key; });
  }
  bool any_within(const Eigen::Vector3d& p, double radius) const {
    const auto c = cell(p);
    for (long a = -1; a <= 1; ++a)
      for (long b = -1; b <= 1; ++b)
        for (long e = -1; e <= 1; ++e) {
          const Key k{c[0] + a, c[1] + b, c[2] + e};
          auto it = std::lower_bound(items_.begin(), items_.end(), k, [](const Item& i, const Key& q) { return i.key < q; });
          for (; it != items_.end() && it->key == k; ++it)
            if ((it->p - p).norm() < radius) return true;
        }
    return false;
  }

 private:
  using Key = std::array<long, 3>;
  struct Item {
    Key key;
    Eigen::Vector3d p;
  };
  Key cell(const Eigen::Vector3d& p) const {
    return {std::lround(std::floor(p.x() / dx_)), std::lround(std::floor(p.y() / dx_)), std::lround(std::floor(p.z() / dx_))};
  }
  double dx_;
  std::vector<Item> items_;
};

}  // namespace detail

/// Soil on the lattice of spacing dx in the mass, outside every rock and at least 0.99 dx
/// from every rock particle (so every soil-rock pair is about dx apart).
inline SoilFill fill_soil(const TerrainMass& mass, const std::vector<RockInstance>& rocks, double dx) {
  SoilFill f;
  std::vector<geometry::MeshInside> inside;
  std::vector<Eigen::Vector3d> rock_pts;
  for (const auto& r : rocks) {
    inside.emplace_back(r.part.mesh);
    rock_pts.insert(rock_pts.end(), r.part.fill.begin(), r.part.fill.end());
  }
  f.rock_particles = static_cast<long>(rock_pts.size());
  const detail::CellPoints near(rock_pts, dx);
  geometry::for_each_lattice_point(mass.box_, dx, [&](const Eigen::Vector3d& p) {
    if (!mass.contains(p)) return;
    ++f.body_sites;
    for (const auto& in : inside)
      if (in(p)) return;
    if (!near.any_within(p, 0.99 * dx)) f.soil.push_back(p);
  });
  if (f.soil.empty()) throw std::invalid_argument("slide: no soil particles at resolution.dx = " + std::to_string(dx));
  return f;
}

/// \brief Fixed boundary particles under a terrain, with the terrain's upward normal.
struct TerrainWall {
  std::vector<Eigen::Vector3d> points, normals;
};

/// `layers` lattice layers (spacing dx) under the terrain surface of `bed`.
inline TerrainWall terrain_wall(const geometry::Raster& bed, double dx, int layers) {
  TerrainWall w;
  for (const auto& p : geometry::terrain_boundary_particles(bed, dx, layers)) {
    const double gx = (bed.height(p.x() + 0.5, p.y()) - bed.height(p.x() - 0.5, p.y()));
    const double gy = (bed.height(p.x(), p.y() + 0.5) - bed.height(p.x(), p.y() - 0.5));
    Eigen::Vector3d n(-gx, -gy, 1);
    if (!n.allFinite()) n = Eigen::Vector3d::UnitZ();
    w.points.push_back(p);
    w.normals.push_back(n.normalized());
  }
  return w;
}

}  // namespace sphdem::model
