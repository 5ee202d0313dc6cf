#pragma once
/// \file
/// \brief What a contact law sees for one particle pair (each law carries its own Params).
#include <cmath>

#include "sphdem/core/macros.hpp"
#include "sphdem/core/types.hpp"

namespace sphdem::dem {

/// \brief Geometry and kinematics of one contact, seen from particle i.
///
/// `normal` points from j (or the wall) to i; `v_rel` = v_i - v_j at the contact point.
/// The force a law returns acts on i; j receives its negative (each side computes its own).
template <class Real>
struct ContactInput {
  Real overlap = 0;              ///< delta = r_i + r_j - |x_i - x_j| (> 0)
  Vec<Real, 3> normal;           ///< unit, from j to i
  Vec<Real, 3> v_rel;            ///< v_i - v_j at the contact point
  Real e_star = 0;               ///< [(1-nu_i^2)/E_i + (1-nu_j^2)/E_j]^-1
  Real g_star = 0;               ///< [(2-nu_i)/G_i + (2-nu_j)/G_j]^-1 (Mindlin)
  Real r_star = 0;               ///< r_i r_j / (r_i + r_j); r_i for a wall
  Real m_star = 0;               ///< reduced mass of the two bodies; the body mass against a fixed one
  Real dt = 0;                   ///< time step, for the tangential spring increment
};

/// E* of two materials; a non-finite or zero-compliance side (a rigid wall) contributes nothing.
template <class Real>
SPHDEM_INLINE Real effective_young(Real e_i, Real nu_i, Real e_j, Real nu_j) {
  const Real ci = (1 - nu_i * nu_i) / e_i;
  const Real cj = (1 - nu_j * nu_j) / e_j;  // 1/inf = 0 for a rigid wall
  return Real(1) / (ci + cj);
}

/// G* of Mindlin's tangential stiffness, G = E / (2 (1 + nu)).
template <class Real>
SPHDEM_INLINE Real effective_shear(Real e_i, Real nu_i, Real e_j, Real nu_j) {
  const Real ci = 2 * (2 - nu_i) * (1 + nu_i) / e_i;
  const Real cj = 2 * (2 - nu_j) * (1 + nu_j) / e_j;
  return Real(1) / (ci + cj);
}

}  // namespace sphdem::dem
