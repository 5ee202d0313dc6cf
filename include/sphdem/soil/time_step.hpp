#pragma once
/// \file
/// \brief Wave speeds and the stable explicit time step of the soil solver.
#include <cmath>
#include <limits>

#include "sphdem/core/macros.hpp"

namespace sphdem::soil {

/// P-wave (constrained modulus) speed c_p = sqrt((K + 4G/3) / rho).
template <class Real>
SPHDEM_INLINE Real p_wave_speed(Real bulk, Real shear, Real rho) {
  return std::sqrt((bulk + Real(4) / Real(3) * shear) / rho);
}

/// Feng et al. 2021 form: dt = cfl * min( sqrt(h / |f|), h / (c + mu_max) ),
/// mu_max = max |h v_ij.x_ij / (r_ij^2 + eta^2)| over the particle's pairs,
/// |f| the acceleration magnitude (body force per unit mass). With the
/// P-wave speed for c (stricter than Feng's sqrt(E/rho)).
template <class Real>
SPHDEM_INLINE Real stable_time_step(Real cfl, Real h, Real accel, Real c, Real mu_max) {
  const Real acoustic = h / (c + mu_max);
  const Real body = accel > Real(0) ? std::sqrt(h / accel) : acoustic;
  return cfl * (body < acoustic ? body : acoustic);
}

}  // namespace sphdem::soil
