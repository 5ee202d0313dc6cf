#pragma once
/// \file
/// \brief Rigid planar walls: a primitive of infinite mass and (by default) infinite stiffness.
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sphdem/core/macros.hpp"

namespace sphdem::dem {

/// \brief A plane through `origin` with unit `normal` (contact side), optionally bounded to the
/// rectangle |(p - origin).u| <= half_u, |(p - origin).w| <= half_w, w = normal x u.
/// young = inf makes it rigid, so E* = E/(1 - nu^2) of the particle and R* = r.
template <class Real>
struct PlanarWall {
  Real origin[3] = {0, 0, 0};
  Real normal[3] = {0, 0, 1};
  Real u[3] = {1, 0, 0};
  Real w[3] = {0, 1, 0};
  Real half_u = std::numeric_limits<Real>::infinity();
  Real half_w = std::numeric_limits<Real>::infinity();
  Real young = std::numeric_limits<Real>::infinity();
  Real poisson = 0;

  /// Host constructor; `u_axis` is any vector not parallel to the normal.
  static PlanarWall make(const Eigen::Vector3d& origin, const Eigen::Vector3d& normal,
                         double half_u = std::numeric_limits<double>::infinity(),
                         double half_w = std::numeric_limits<double>::infinity(),
                         Eigen::Vector3d u_axis = Eigen::Vector3d::Zero()) {
    if (!(normal.norm() > 0) || !normal.allFinite()) throw std::invalid_argument("PlanarWall: normal must be a non-zero finite vector");
    if (!origin.allFinite()) throw std::invalid_argument("PlanarWall: origin must be finite");
    if (!(half_u > 0) || !(half_w > 0)) throw std::invalid_argument("PlanarWall: half extents must be > 0");
    const Eigen::Vector3d n = normal.normalized();
    if (u_axis.squaredNorm() == 0) u_axis = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    Eigen::Vector3d uu = u_axis - n * n.dot(u_axis);
    if (!(uu.norm() > 1e-12)) throw std::invalid_argument("PlanarWall: u axis is parallel to the normal");
    uu.normalize();
    const Eigen::Vector3d ww = n.cross(uu);
    PlanarWall p;
    for (int d = 0; d < 3; ++d) {
      p.origin[d] = static_cast<Real>(origin[d]);
      p.normal[d] = static_cast<Real>(n[d]);
      p.u[d] = static_cast<Real>(uu[d]);
      p.w[d] = static_cast<Real>(ww[d]);
    }
    p.half_u = static_cast<Real>(half_u);
    p.half_w = static_cast<Real>(half_w);
    return p;
  }
};

}  // namespace sphdem::dem
