#pragma once
/// \file
/// \brief What a constitutive model works on, and the reusable pieces of a stress update:
/// the Jaumann elastic predictor, the elastic wave speed and the isotropic elastic part
/// (IsotropicElastic). The policy a model provides is spelled out (and checked) in
/// soil/constitutive_concept.hpp.
#include "sphdem/core/macros.hpp"
#include "sphdem/soil/stress.hpp"
#include "sphdem/soil/time_step.hpp"

namespace sphdem::soil {

namespace detail {
/// Empty stand-in for per-particle storage a model or option does not need.
struct Empty {};
}  // namespace detail

/// \brief One particle's constitutive state, updated in place by `Model::update`.
template <class Real>
struct PointState {
  Stress<Real> stress;  ///< Cauchy stress (tension positive), in: at t_n, out: at t_n+1
  Real kappa;           ///< equivalent plastic shear strain (0 and not kept unless needs_plastic_strain)
  Real volume_ratio;    ///< V / V0 = rho0 / rho at t_n+1
  Real dx;              ///< particle spacing [m] (regularised softening, grain-scale lengths)
};

/// Bulk modulus K = E / (3 (1 - 2 nu)).
template <class P>
SPHDEM_INLINE auto bulk_modulus(const P& p) { return p.young / (3 * (1 - 2 * p.poisson)); }
/// Shear modulus G = E / (2 (1 + nu)).
template <class P>
SPHDEM_INLINE auto shear_modulus(const P& p) { return p.young / (2 * (1 + p.poisson)); }

/// \brief Elastic trial stress by the Jaumann rate (Hooke's law in the co-rotated frame):
/// sigma + dt (W sigma - sigma W + 2 G D + (K - 2G/3) tr(D) I), D and W the symmetric and
/// skew parts of the velocity gradient L (3x3; zeros out of plane in 2D).
template <class Real>
SPHDEM_FORCE_INLINE Stress<Real> jaumann_elastic_trial(Real K, Real G, const Stress<Real>& s, const Stress<Real>& L,
                                                 Real dt) {
  const Stress<Real> D = Real(0.5) * (L + L.transpose());
  const Stress<Real> W = Real(0.5) * (L - L.transpose());
  Stress<Real> rate = W * s - s * W + Real(2) * G * D;
  const Real vol = (K - Real(2) / Real(3) * G) * D.trace();
  rate(0, 0) += vol;
  rate(1, 1) += vol;
  rate(2, 2) += vol;
  return s + dt * rate;
}

/// Stored elastic energy per unit volume of an isotropic linear elastic stress state:
/// w = I1^2 / (18 K) + J2 / (2 G) (docs/theory/energy.md). For `elastic_energy` of a model.
template <class Real>
SPHDEM_FORCE_INLINE Real isotropic_elastic_energy(Real K, Real G, const Stress<Real>& s) {
  const Real I1 = first_invariant(s);
  return I1 * I1 / (Real(18) * K) + second_invariant_dev(s) / (Real(2) * G);
}

/// P-wave speed sqrt((K + 4G/3) / rho0) of an isotropic elastic model with young, poisson.
template <class P, class Real>
SPHDEM_INLINE Real elastic_wave_speed(const P& p, Real rho0) {
  return p_wave_speed<Real>(bulk_modulus(p), shear_modulus(p), rho0);
}

/// \brief The isotropic linear elastic part shared by the models whose Params has `young` and
/// `poisson` (LinearElastic, DruckerPrager, MuI derive from it): the P-wave speed, the
/// reference modulus E and the stored elastic energy of the Hooke part of the update.
struct IsotropicElastic {
  template <class P, class Real>
  static Real wave_speed(const P& p, Real rho0) { return elastic_wave_speed(p, rho0); }
  template <class P>
  static auto reference_modulus(const P& p) { return p.young; }
  /// Stored elastic energy per unit volume.
  template <class P, class Real>
  SPHDEM_INLINE static Real elastic_energy(const P& p, const Stress<Real>& s) {
    return isotropic_elastic_energy<Real>(bulk_modulus(p), shear_modulus(p), s);
  }
};

}  // namespace sphdem::soil
