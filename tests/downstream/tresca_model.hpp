#pragma once
// A user's constitutive model, written outside sphdem: undrained clay as von Mises plasticity
// with a constant shear strength s_u (sqrt(J2) <= s_u), on the library's Jaumann predictor.
#include <sphdem/soil/constitutive.hpp>

#include <stdexcept>

namespace user {

struct UndrainedClay {
  template <class Real>
  struct Params {
    Real young = 0, poisson = 0;
    Real shear_strength = 0;  // s_u [Pa]
  };
  static constexpr bool needs_plastic_strain = false;
  static constexpr const char* name = "undrained_clay";

  template <class Real>
  static void validate(const Params<Real>& p) {
    if (!(p.young > 0) || !(p.shear_strength > 0))
      throw std::invalid_argument("undrained_clay: young and shear_strength must be > 0");
  }
  template <class Real>
  SPHDEM_INLINE static void update(const Params<Real>& p, sphdem::soil::PointState<Real>& st,
                                   const sphdem::soil::Stress<Real>& L, Real dt) {
    using namespace sphdem::soil;
    const Stress<Real> trial = jaumann_elastic_trial<Real>(bulk_modulus(p), shear_modulus(p), st.stress, L, dt);
    const Stress<Real> s = deviator(trial);
    const Real q = std::sqrt(second_invariant_dev(trial));
    st.stress = trial;
    if (q > p.shear_strength) st.stress = trial - s * (Real(1) - p.shear_strength / q);
  }
  template <class Real>
  static Real wave_speed(const Params<Real>& p, Real rho0) { return sphdem::soil::elastic_wave_speed(p, rho0); }
  template <class Real>
  static Real reference_modulus(const Params<Real>& p) { return p.young; }
};

}  // namespace user
