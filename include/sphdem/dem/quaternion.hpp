#pragma once
/// \file
/// \brief Unit quaternions for rigid-body orientation (device-safe, no Eigen::Quaternion).
#include <cmath>

#include "sphdem/core/macros.hpp"
#include "sphdem/core/types.hpp"

namespace sphdem::dem {

/// \brief Orientation quaternion w + x i + y j + z k, rotating body frame to world frame.
template <class Real>
struct Quat {
  Real w = 1, x = 0, y = 0, z = 0;
};

template <class Real>
SPHDEM_INLINE Quat<Real> operator*(const Quat<Real>& a, const Quat<Real>& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

template <class Real>
SPHDEM_INLINE Quat<Real> normalized(const Quat<Real>& q) {
  const Real s = Real(1) / sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w * s, q.x * s, q.y * s, q.z * s};
}

/// exp of the pure quaternion phi/2: the rotation by angle |phi| about phi/|phi|.
template <class Real>
SPHDEM_INLINE Quat<Real> rotation_from_vector(const Vec<Real, 3>& phi) {
  const Real a = phi.norm();
  if (a < Real(1e-12)) return normalized(Quat<Real>{Real(1), phi[0] / 2, phi[1] / 2, phi[2] / 2});
  const Real s = Real(sin(a / 2)) / a;  // Real(): on the host ::sin/::cos are the double ones
  return {Real(cos(a / 2)), phi[0] * s, phi[1] * s, phi[2] * s};
}

/// Rotation matrix of a unit quaternion.
template <class Real>
SPHDEM_INLINE Mat<Real, 3> to_matrix(const Quat<Real>& q) {
  Mat<Real, 3> r;
  const Real xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const Real xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const Real wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  r(0, 0) = 1 - 2 * (yy + zz); r(0, 1) = 2 * (xy - wz);     r(0, 2) = 2 * (xz + wy);
  r(1, 0) = 2 * (xy + wz);     r(1, 1) = 1 - 2 * (xx + zz); r(1, 2) = 2 * (yz - wx);
  r(2, 0) = 2 * (xz - wy);     r(2, 1) = 2 * (yz + wx);     r(2, 2) = 1 - 2 * (xx + yy);
  return r;
}

}  // namespace sphdem::dem
