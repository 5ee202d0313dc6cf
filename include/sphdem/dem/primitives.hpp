#pragma once
/// \file
/// \brief Bodies from primitives: a single sphere, a lattice-filled sphere and box.
///
/// Mass properties come from the solid's closed form, not from the particle count.
#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sphdem/dem/body.hpp"

namespace sphdem::dem {

namespace detail {
inline void check_positive(const char* what, double v) {
  if (!(v > 0) || !std::isfinite(v)) throw std::invalid_argument(std::string(what) + " must be > 0, got " + std::to_string(v));
}
}  // namespace detail

/// One-particle body: a sphere of radius r (the contact radius), density rho.
inline BodySpec single_sphere(const Eigen::Vector3d& center, double radius, double density, std::string name = "sphere") {
  detail::check_positive("single_sphere: radius", radius);
  detail::check_positive("single_sphere: density", density);
  BodySpec b;
  b.name = std::move(name);
  b.particles = {center};
  b.particle_radius = radius;
  b.particle_volume = 4.0 / 3.0 * M_PI * radius * radius * radius;
  b.mass = density * b.particle_volume;
  b.com = center;
  b.inertia = Eigen::Matrix3d::Identity() * (0.4 * b.mass * radius * radius);
  return b;
}

/// Box of half extents `half`, rotated by `rotation` about its centre, filled with particles of
/// diameter `spacing` on a cubic lattice whose outer spheres touch the faces (2 half / spacing
/// is rounded to whole particles; the closed-form mass uses the box itself).
inline BodySpec box_body(const Eigen::Vector3d& center, const Eigen::Vector3d& half, double spacing, double density,
                         const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity(), std::string name = "box") {
  for (int d = 0; d < 3; ++d) detail::check_positive("box_body: half extent", half[d]);
  detail::check_positive("box_body: spacing", spacing);
  detail::check_positive("box_body: density", density);
  BodySpec b;
  b.name = std::move(name);
  int n[3];
  for (int d = 0; d < 3; ++d) {
    n[d] = std::max(1, static_cast<int>(std::lround(2.0 * half[d] / spacing)));
  }
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const Eigen::Vector3d local((i + 0.5) * spacing - 0.5 * n[0] * spacing, (j + 0.5) * spacing - 0.5 * n[1] * spacing,
                                    (k + 0.5) * spacing - 0.5 * n[2] * spacing);
        b.particles.push_back(center + rotation * local);
      }
  b.particle_radius = 0.5 * spacing;
  b.particle_volume = spacing * spacing * spacing;
  b.mass = density * 8.0 * half.prod();
  b.com = center;
  const double a2 = half.x() * half.x(), b2 = half.y() * half.y(), c2 = half.z() * half.z();
  const Eigen::Vector3d diag(b2 + c2, a2 + c2, a2 + b2);
  b.inertia = rotation * Eigen::Matrix3d(diag.asDiagonal() * (b.mass / 3.0)) * rotation.transpose();
  return b;
}

/// Solid sphere of radius R filled on a cubic lattice of `spacing` (points with |p| <= R - spacing/2).
inline BodySpec sphere_body(const Eigen::Vector3d& center, double radius, double spacing, double density,
                            std::string name = "sphere") {
  detail::check_positive("sphere_body: radius", radius);
  detail::check_positive("sphere_body: spacing", spacing);
  detail::check_positive("sphere_body: density", density);
  BodySpec b;
  b.name = std::move(name);
  const int m = static_cast<int>(std::ceil(radius / spacing)) + 1;
  const double lim = std::max(radius - 0.5 * spacing, 0.0);
  for (int k = -m; k <= m; ++k)
    for (int j = -m; j <= m; ++j)
      for (int i = -m; i <= m; ++i) {
        const Eigen::Vector3d p(i * spacing, j * spacing, k * spacing);
        if (p.norm() <= lim + 1e-12 * radius) b.particles.push_back(center + p);
      }
  b.particle_radius = 0.5 * spacing;
  b.particle_volume = spacing * spacing * spacing;
  b.mass = density * 4.0 / 3.0 * M_PI * radius * radius * radius;
  b.com = center;
  b.inertia = Eigen::Matrix3d::Identity() * (0.4 * b.mass * radius * radius);
  return b;
}

}  // namespace sphdem::dem
