#pragma once
/// \file
/// \brief Stress tensor type and invariants of the soil solver.
///
/// Sign convention (as Bui et al. 2008): tension positive, so a soil at rest
/// under gravity has negative normal stresses and I1 < 0. Stress is always a
/// full symmetric 3x3 tensor; in 2D (plane strain) sigma_zz is tracked and the
/// out-of-plane shear components stay zero.
#include <cmath>

#include "sphdem/core/macros.hpp"
#include "sphdem/core/types.hpp"

namespace sphdem::soil {

/// Symmetric Cauchy stress (tension positive), always 3x3.
template <class Real>
using Stress = Eigen::Matrix<Real, 3, 3>;

/// First invariant I1 = tr(sigma).
template <class Real>
SPHDEM_INLINE Real first_invariant(const Stress<Real>& s) {
  return s(0, 0) + s(1, 1) + s(2, 2);
}

/// Deviator s = sigma - I1/3 * I.
template <class Real>
SPHDEM_INLINE Stress<Real> deviator(const Stress<Real>& s) {
  Stress<Real> d = s;
  const Real m = first_invariant(s) / Real(3);
  d(0, 0) -= m;
  d(1, 1) -= m;
  d(2, 2) -= m;
  return d;
}

/// Second invariant of the deviator, J2 = s:s / 2.
template <class Real>
SPHDEM_FORCE_INLINE Real second_invariant_dev(const Stress<Real>& s) {
  const Stress<Real> d = deviator(s);
  return Real(0.5) * d.cwiseProduct(d).sum();
}

/// Embeds a Dim x Dim in-plane tensor into 3x3 (zeros out of plane for Dim = 2).
template <class Real, int Dim>
SPHDEM_INLINE Stress<Real> embed3(const Mat<Real, Dim>& a) {
  Stress<Real> out = Stress<Real>::Zero();
  out.template topLeftCorner<Dim, Dim>() = a;
  return out;
}

}  // namespace sphdem::soil
