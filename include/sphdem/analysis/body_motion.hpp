#pragma once
/// \file
/// \brief Motion of a rigid body relative to its start: displacement and tilt.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "sphdem/dem/quaternion.hpp"

namespace sphdem::analysis {

/// Angle (degrees) between the body's z axis and the vertical.
template <class Body>
double tilt_from_vertical_deg(const Body& b) {
  const auto r = dem::to_matrix(b.q);
  const double c = std::clamp(static_cast<double>(r(2, 2)), -1.0, 1.0);
  return std::acos(c) * 180.0 / M_PI;
}

/// Angle (degrees) between the body's z axis now and in `start`.
template <class Body>
double tilt_deg(const Body& now, const Body& start) {
  const Eigen::Vector3d z1 = dem::to_matrix(now.q).template cast<double>().col(2);
  const Eigen::Vector3d z0 = dem::to_matrix(start.q).template cast<double>().col(2);
  return std::acos(std::clamp(z1.dot(z0), -1.0, 1.0)) * 180 / M_PI;
}

/// Distance of the body's centre of mass from its place in `start`.
template <class Body>
double displacement(const Body& now, const Body& start) {
  return static_cast<double>((now.x - start.x).norm());
}

}  // namespace sphdem::analysis
