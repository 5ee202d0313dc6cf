#pragma once
/// \file
/// \brief Energy of the contacts: what a contact law reports per contact (ContactPower) and
/// what RigidBodySystem returns summed over the run (ContactEnergy).
///
/// Per contact, the law reports the power its dashpots remove (normal gamma xi_n^2 plus
/// tangential g_t |v_t|^2 while sticking), the power friction removes while sliding at the
/// cap (-F_t . v_t less the tangential spring's gain over the step), and the elastic energy its
/// springs hold (normal: integral of F_n d(delta), (2/5) k_H delta^(5/2) for Hertz,
/// k_n delta^2 / 2 linear; tangential: k_t |s|^2 / 2). RigidBodySystem integrates the powers
/// over the run: damping by the trapezoid rule between the sweeps at the two ends of a step
/// (the velocity-Verlet kick averages the two ends' forces), friction by the slip of the
/// step. Every term is >= 0, so neither accumulated channel ever decreases.
#include "sphdem/core/macros.hpp"
#include "sphdem/core/types.hpp"
#include "sphdem/dem/contact_input.hpp"

namespace sphdem::dem {

/// Energy of a system's contacts (J): stored now, and dissipated since the start.
struct ContactEnergy {
  double elastic = 0, damping_dissipated = 0, friction_dissipated = 0;
};

/// What one contact reports for one sweep (a law that does not report leaves zeros).
template <class Real>
struct ContactPower {
  Real damping = 0;   ///< W removed by the dashpots (>= 0)
  Real friction = 0;  ///< W removed by sliding at the friction cap (>= 0)
  Real elastic = 0;   ///< J held in the springs (>= 0)
};

/// \brief `force` of a law that writes `force_and_power` (the power left unread): derive
/// `struct MyLaw : ForceFromPower<MyLaw>`.
template <class Law>
struct ForceFromPower {
  template <class Params, class Real>  // Params: Law::Params<Real> (Law is incomplete here)
  SPHDEM_INLINE static Vec<Real, 3> force(const Params& p, const ContactInput<Real>& c, Vec<Real, 3>& spring) {
    ContactPower<Real> unused;
    return Law::force_and_power(p, c, spring, unused);
  }
};

}  // namespace sphdem::dem
