#pragma once
/// \file
/// \brief What a contact law sees for one particle pair, and the user's contact settings.
#include <cmath>
#include <stdexcept>
#include <string>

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

/// \brief User-facing contact settings (SI), turned into a law's Params by `make_params`.
struct ContactSettings {
  double restitution = 0.5;      ///< normal coefficient of restitution, in (0, 1]
  double friction = 0.35;        ///< Coulomb friction coefficient mu_f (>= 0)
  double tanh_scale = 8.0;       ///< s/m; tanh(8 |xi_t|) of Canelas et al. (2016)
  double reference_speed = 1.0;  ///< m/s; Kuwabara-Kono damping is calibrated to hit `restitution` here
  double stiffness = 0.0;        ///< N/m; linear spring-dashpot only (> 0 there)
  double tangential_ratio = 2.0 / 7.0;  ///< k_t / k_n for the linear spring-dashpot

  void validate() const {
    if (!(restitution > 0.0 && restitution <= 1.0))
      throw std::invalid_argument("contact.restitution must be in (0, 1], got " + std::to_string(restitution));
    if (!(friction >= 0.0) || !std::isfinite(friction))
      throw std::invalid_argument("contact.friction must be >= 0, got " + std::to_string(friction));
    if (!(tanh_scale > 0.0)) throw std::invalid_argument("contact.tanh_scale must be > 0, got " + std::to_string(tanh_scale));
    if (!(reference_speed > 0.0))
      throw std::invalid_argument("contact.reference_speed must be > 0, got " + std::to_string(reference_speed));
  }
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
