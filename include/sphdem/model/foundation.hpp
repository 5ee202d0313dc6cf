#pragma once
/// \file
/// \brief Buildings on a terrain: a foundation slab (a bounded plane fitted by least squares
/// to the terrain under the footprint), the building as a rigid box of DEM particles resting
/// on it, and the terrain as one fixed DEM body with the particles under the slabs left out
/// (so a building rests on a plane instead of the lattice staircase of a coarse terrain).
#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "sphdem/dem/body.hpp"
#include "sphdem/dem/primitives.hpp"
#include "sphdem/geometry/terrain.hpp"

namespace sphdem::model {

/// \brief A bounded plane: origin, upward normal, in-plane axis u and half extents.
struct Slab {
  Eigen::Vector3d origin, normal, u;
  double half_u, half_w;
  /// Is p over the slab's area and less than `depth` above its plane (or below it)?
  bool covers(const Eigen::Vector3d& p, double depth) const {
    const Eigen::Vector3d rel = p - origin;
    const Eigen::Vector3d w = normal.cross(u);
    return std::abs(rel.dot(u)) <= half_u && std::abs(rel.dot(w)) <= half_w && rel.dot(normal) < depth;
  }
};

/// \brief A building's footing: its slab, the building's rotation, the ground slope and
/// the footprint corners (plan).
struct Footing {
  Slab slab;
  Eigen::Matrix3d rotation;
  double slope_deg = 0;
  std::array<std::array<double, 2>, 4> corners{};
};

/// The footing of a box of `size` (along, across, height) centred at plan point `c`, turned
/// by `yaw` (rad) about z: the plane z = a x + b y + c fitted to the terrain on a 9 x 9 grid
/// over the footprint, `margin` wider on each side. `name` is for errors.
inline Footing fit_footing(const geometry::Raster& bed, const Eigen::Vector2d& c, double yaw, const Eigen::Vector3d& size,
                           double margin, const std::string& name) {
  const Eigen::Matrix3d Ry = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (int a = 0; a <= 8; ++a)
    for (int b = 0; b <= 8; ++b) {
      const Eigen::Vector3d q = Ry * Eigen::Vector3d((a / 8.0 - 0.5) * size.x(), (b / 8.0 - 0.5) * size.y(), 0);
      const double z = bed.height(c.x() + q.x(), c.y() + q.y());
      if (!std::isfinite(z)) throw std::invalid_argument("buildings." + name + ": footprint leaves the terrain; change distance/offset");
      const Eigen::Vector3d row(c.x() + q.x(), c.y() + q.y(), 1);
      A += row * row.transpose();
      rhs += row * z;
    }
  const Eigen::Vector3d pl = A.ldlt().solve(rhs);  // z = pl.x x + pl.y y + pl.z
  Footing f;
  f.slope_deg = std::atan(std::hypot(pl.x(), pl.y())) * 180 / M_PI;
  const Eigen::Vector3d n = Eigen::Vector3d(-pl.x(), -pl.y(), 1).normalized();
  f.rotation = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n).toRotationMatrix() * Ry;
  const Eigen::Vector3d o(c.x(), c.y(), pl.x() * c.x() + pl.y() * c.y() + pl.z());
  f.slab = {o, n, f.rotation * Eigen::Vector3d::UnitX(), 0.5 * size.x() + margin, 0.5 * size.y() + margin};
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d q =
        f.rotation * Eigen::Vector3d((k == 1 || k == 2 ? 0.5 : -0.5) * size.x(), (k >= 2 ? 0.5 : -0.5) * size.y(), 0);
    f.corners[k] = {c.x() + q.x(), c.y() + q.y()};
  }
  return f;
}

/// The terrain as DEM particles: the top `layers` lattice layers (spacing `spacing`) of
/// the bedrock surface, less the particles within `depth` over a slab.
inline std::vector<Eigen::Vector3d> terrain_particles(const geometry::Raster& bed, double spacing, int layers,
                                                      const std::vector<Footing>& footings, double depth) {
  std::vector<Eigen::Vector3d> pts;
  for (const auto& p : geometry::terrain_boundary_particles(bed, spacing, layers)) {
    bool under = false;
    for (const auto& f : footings) under = under || f.slab.covers(p, depth);
    if (!under) pts.push_back(p);
  }
  return pts;
}

/// A building of `size` and `weight` (N, under gravity `g`) as a box of DEM particles on
/// the box's own lattice (spacing `spacing`, bottom layer parallel to the slab), lowered
/// or lifted along the slab normal to rest on it; closed-form mass and inertia of the box
/// with the density that gives the weight.
inline dem::BodySpec building_on(const Footing& f, const Eigen::Vector3d& size, double weight, double g,
                                 double spacing, const std::string& name) {
  const Slab& sl = f.slab;
  dem::BodySpec b =
      dem::box_body(sl.origin + sl.normal * (0.5 * size.z()), 0.5 * size, spacing, weight / g / size.prod(), f.rotation, name);
  double dmin = 1e30;
  for (const auto& p : b.particles) dmin = std::min(dmin, (p - sl.origin).dot(sl.normal));
  const Eigen::Vector3d shift = sl.normal * (0.5 * spacing * (1 - 1e-3) - dmin);
  for (auto& p : b.particles) p += shift;
  b.com += shift;
  b.particle_volume = 0;  // (2 r)^3, as the other DEM particles
  b.building = true;
  return b;
}

}  // namespace sphdem::model
