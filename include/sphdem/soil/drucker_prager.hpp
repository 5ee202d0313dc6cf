#pragma once
/// \file
/// \brief Drucker-Prager elastoplasticity (Bui et al. 2008) with optional softening.
#include <cmath>
#include <stdexcept>
#include <string>

#include "sphdem/core/macros.hpp"
#include "sphdem/soil/constitutive.hpp"
#include "sphdem/soil/linear_elastic.hpp"
#include "sphdem/soil/softening.hpp"
#include "sphdem/soil/stress.hpp"

namespace sphdem::soil {

/// The Drucker-Prager cone matched to Mohr-Coulomb in plane strain, phi in radians:
/// alpha = tan(phi) / sqrt(9 + 12 tan^2 phi), k_c = 3 c / sqrt(9 + 12 tan^2 phi), both from one
/// tan and one sqrt.
template <class Real>
SPHDEM_INLINE void dp_cone(Real c, Real phi, Real& a, Real& kc) {
  const Real t = std::tan(phi);
  const Real root = std::sqrt(Real(9) + Real(12) * t * t);
  a = t / root;
  kc = Real(3) * c / root;
}

/// alpha of dp_cone alone.
template <class Real>
SPHDEM_INLINE Real dp_alpha(Real phi) {
  Real a, kc;
  dp_cone(Real(0), phi, a, kc);
  return a;
}
/// k_c of dp_cone alone.
template <class Real>
SPHDEM_INLINE Real dp_kc(Real c, Real phi) {
  Real a, kc;
  dp_cone(c, phi, a, kc);
  return kc;
}

/// \brief The end of Bui et al. 2008's return, reusable by any model with a Drucker-Prager
/// cone sqrt(J2) <= kc - a I1: tension cracking (I1 moved back to the apex kc / a) and the
/// deviator s scaled back onto the cone; returns s + I1 / 3 I.
template <class Real>
SPHDEM_INLINE Stress<Real> dp_apex_and_scale(Real a, Real kc, Real I1, Stress<Real> s) {
  if (a > Real(0) && -a * I1 + kc < Real(0)) I1 = kc / a;
  const Real qmax = -a * I1 + kc;
  const Real qs = std::sqrt(Real(0.5) * s.cwiseProduct(s).sum());
  if (qs > qmax) s *= qmax > Real(0) ? qmax / qs : Real(0);
  Stress<Real> sig = s;
  sig(0, 0) += I1 / Real(3);
  sig(1, 1) += I1 / Real(3);
  sig(2, 2) += I1 / Real(3);
  return sig;
}

/// \brief Drucker-Prager with non-associated flow (dilatancy psi), tension
/// cracking and scaling back to the yield surface (Bui et al. 2008).
/// \tparam Softening a softening policy (softening::None, Exponential, Regularised).
///
/// Yield f = alpha_phi I1 + sqrt(J2) - k_c, potential g = alpha_psi I1 + sqrt(J2)
/// (tension positive). The return (docs/theory/soil.md): closed-form return
/// along the plastic potential (Newton on the multiplier when the strength
/// softens with kappa), then Bui's apex treatment and deviator scaling, so the
/// result satisfies f <= 0 to round-off.
template <class Softening = softening::None>
struct DruckerPrager : IsotropicElastic {
  using softening_type = Softening;
  template <class Real>
  struct Params {
    Real young = Real(0);          ///< E [Pa]
    Real poisson = Real(0);        ///< nu
    Real friction_deg = Real(0);   ///< peak friction angle phi [deg]
    Real cohesion = Real(0);       ///< peak cohesion c [Pa]
    Real dilatancy_deg = Real(0);  ///< dilatancy angle psi [deg]
    /// Dilatancy cut-off (critical state): psi acts only while the volume has grown by less
    /// than this fraction, V / V0 - 1 = rho0 / rho - 1 < max_dilation. Without it a constant
    /// psi dilates a shearing flow without bound.
    Real max_dilation = Real(0.1);
    typename Softening::template Params<Real> softening{};
  };
  static constexpr bool needs_plastic_strain = Softening::active;
  static constexpr const char* name = "drucker_prager";

  template <class Real>
  static void validate(const Params<Real>& p) {
    detail::check_elastic(p.young, p.poisson, name);
    if (!(p.friction_deg >= Real(0)) || !(p.friction_deg < Real(90)))
      throw std::invalid_argument(std::string(name) + ": friction_deg must be in [0, 90), got " +
                                  std::to_string(static_cast<double>(p.friction_deg)));
    if (!(p.cohesion >= Real(0)))
      throw std::invalid_argument(std::string(name) + ": cohesion must be >= 0, got " +
                                  std::to_string(static_cast<double>(p.cohesion)));
    if (!(p.dilatancy_deg >= Real(0)) || p.dilatancy_deg > p.friction_deg)
      throw std::invalid_argument(std::string(name) + ": dilatancy_deg must be in [0, friction_deg], got " +
                                  std::to_string(static_cast<double>(p.dilatancy_deg)));
    if (!(p.max_dilation >= Real(0)))
      throw std::invalid_argument(std::string(name) + ": max_dilation must be >= 0, got " +
                                  std::to_string(static_cast<double>(p.max_dilation)));
    if (p.friction_deg == Real(0) && p.cohesion == Real(0))
      throw std::invalid_argument(std::string(name) + ": friction_deg and cohesion are both 0 (no strength)");
    Softening::validate(p.softening, p.cohesion, p.friction_deg);
  }

  /// Current cohesion and friction angle (radians) at plastic strain kappa.
  template <class Real>
  SPHDEM_INLINE static void strength(const Params<Real>& p, Real kappa, Real dx, Real& c, Real& phi) {
    Real dc, dphi;
    Softening::strength(p.softening, p.cohesion, p.friction_deg * deg<Real>(), kappa, dx, c, dc, phi, dphi);
  }

  /// f(sigma, kappa) = alpha I1 + sqrt(J2) - k_c.
  template <class Real>
  SPHDEM_INLINE static Real yield_function(const Params<Real>& p, const Stress<Real>& s, Real kappa, Real dx) {
    Real c, phi, a, kc;
    strength(p, kappa, dx, c, phi);
    dp_cone(c, phi, a, kc);
    return a * first_invariant(s) + std::sqrt(second_invariant_dev(s)) - kc;
  }

  /// Jaumann elastic predictor, then the return of return_map.
  template <class Real>
  SPHDEM_FORCE_INLINE static void update(const Params<Real>& p, PointState<Real>& st, const Stress<Real>& L, Real dt) {
    st.stress = jaumann_elastic_trial<Real>(bulk_modulus(p), shear_modulus(p), st.stress, L, dt);
    return_map(p, st.stress, st.kappa, st.dx, st.volume_ratio);
  }

  /// `volume_ratio` = V / V0 = rho0 / rho of the particle (the solver passes it): at or beyond
  /// 1 + max_dilation the flow is isochoric (psi = 0).
  template <class Real>
  SPHDEM_FORCE_INLINE static void return_map(const Params<Real>& p, Stress<Real>& sig, Real& kappa, Real dx,
                                       Real volume_ratio = Real(1)) {
    const Real K = bulk_modulus(p);
    const Real G = shear_modulus(p);
    const Real sqrt3 = Real(1.7320508075688772);
    Real c, dc, phi, dphi;
    Softening::strength(p.softening, p.cohesion, p.friction_deg * deg<Real>(), kappa, dx, c, dc, phi, dphi);
    Real a, kc;
    dp_cone(c, phi, a, kc);
    // psi = 0 (the default) gives alpha_psi = 0 without its tan.
    const Real apsi = p.dilatancy_deg > Real(0) && volume_ratio - Real(1) < p.max_dilation
                          ? dp_alpha(p.dilatancy_deg * deg<Real>())
                          : Real(0);
    Real I1 = first_invariant(sig);
    Stress<Real> s = deviator(sig);
    const Real q = std::sqrt(Real(0.5) * s.cwiseProduct(s).sum());
    const Real f = a * I1 + q - kc;
    if (f > Real(0)) {
      // Plastic multiplier: sigma = trial - dl (3 K apsi I + G s / sqrt(J2)).
      Real dl = f / (Real(9) * K * a * apsi + G);
      if constexpr (Softening::active) dl = softening_multiplier(p, K, G, apsi, I1, q, dx, dl, kappa, a, kc);
      else kappa += dl / sqrt3;
      I1 -= Real(9) * K * apsi * dl;
      const Real qn = q - G * dl;
      s *= qn > Real(0) ? qn / q : Real(0);
    }
    sig = dp_apex_and_scale(a, kc, I1, s);
  }

 private:
  /// Newton on the multiplier dl with the strength softening along kappa + dl / sqrt(3);
  /// advances kappa and returns a, kc at the new kappa.
  template <class Real>
  SPHDEM_INLINE static Real softening_multiplier(const Params<Real>& p, Real K, Real G, Real apsi, Real I1, Real q,
                                                 Real dx, Real dl, Real& kappa, Real& a, Real& kc) {
    const Real sqrt3 = Real(1.7320508075688772);
    Real c, dc, phi, dphi;
    for (int it = 0; it < 30; ++it) {
      const Real kap = kappa + dl / sqrt3;
      Softening::strength(p.softening, p.cohesion, p.friction_deg * deg<Real>(), kap, dx, c, dc, phi, dphi);
      const Real t = std::tan(phi);
      const Real w = Real(9) + Real(12) * t * t;
      const Real sec2 = Real(1) + t * t;
      const Real rw = Real(1) / std::sqrt(w);
      a = t * rw;
      kc = Real(3) * c * rw;
      const Real da = sec2 * Real(9) * rw / w * dphi;
      const Real dkc = Real(3) * dc * rw - Real(36) * c * t * sec2 * rw / w * dphi;
      const Real I1n = I1 - Real(9) * K * apsi * dl;
      const Real F = a * I1n + q - G * dl - kc;
      const Real dF = -Real(9) * K * a * apsi - G + (da * I1n - dkc) / sqrt3;
      const Real step = F / dF;
      dl -= step;
      if (dl < Real(0)) dl = Real(0);
      if (std::abs(step) <= Real(1e-13) * (std::abs(dl) + Real(1e-300))) break;
    }
    kappa += dl / sqrt3;
    Softening::strength(p.softening, p.cohesion, p.friction_deg * deg<Real>(), kappa, dx, c, dc, phi, dphi);
    dp_cone(c, phi, a, kc);
    return dl;
  }

  template <class Real>
  SPHDEM_INLINE static constexpr Real deg() { return Real(3.14159265358979323846) / Real(180); }
};

}  // namespace sphdem::soil
