#pragma once
/// \file
/// \brief Linear spring-dashpot contact (Cundall & Strack 1979), for comparison with Hertz.
#include <cmath>
#include <stdexcept>
#include <string>

#include "sphdem/dem/contact_input.hpp"
#include "sphdem/dem/damping.hpp"
#include "sphdem/dem/friction.hpp"
#include "sphdem/dem/hertz_mindlin.hpp"

namespace sphdem::dem {

/// \brief F_n = k_n delta - 2 zeta sqrt(m* k_n) xi_n with zeta from e (exact for this law);
/// tangential k_t = ratio k_n, same dashpot ratio, Coulomb cap by `Friction`.
template <class Friction = friction::Tanh>
struct LinearSpringDashpot : ForceFromPower<LinearSpringDashpot<Friction>> {
  static constexpr bool enabled = true;
  using friction_type = Friction;

  template <class Real>
  struct Params {
    Real kn = 0;
    Real kt = 0;
    Real zeta = 0;
    typename Friction::template Params<Real> friction;
  };

  /// Host: normal stiffness k_n (N/m, > 0), restitution e in (0, 1], the friction law's
  /// parameters, k_t / k_n. Throws naming the scene key.
  template <class Real>
  static Params<Real> make_params(double stiffness, double restitution = 0.5,
                                  const typename Friction::template Params<Real>& friction =
                                      Friction::template make_params<Real>(),
                                  double tangential_ratio = 2.0 / 7.0) {
    damping::check_restitution(restitution);
    if (!(stiffness > 0.0))
      throw std::invalid_argument("contact.stiffness must be > 0 N/m for the linear spring-dashpot, got " +
                                  std::to_string(stiffness));
    if (!(tangential_ratio >= 0.0) || !std::isfinite(tangential_ratio))
      throw std::invalid_argument("contact.tangential_ratio must be >= 0, got " + std::to_string(tangential_ratio));
    Params<Real> p;
    p.kn = static_cast<Real>(stiffness);
    p.kt = static_cast<Real>(stiffness * tangential_ratio);
    p.zeta = static_cast<Real>(linear_damping_ratio(restitution));
    p.friction = friction;
    return p;
  }

  /// The force, and in `pw` the power of the dashpots and friction and k_n delta^2 / 2 plus the
  /// tangential spring's energy.
  template <class Real>
  SPHDEM_INLINE static Vec<Real, 3> force_and_power(const Params<Real>& p, const ContactInput<Real>& c,
                                                    Vec<Real, 3>& spring, ContactPower<Real>& pw) {
    const Real xi_n = c.v_rel.dot(c.normal);
    const Real gamma = Real(2) * p.zeta * sqrt(c.m_star * p.kn);
    const Real fn = p.kn * c.overlap - gamma * xi_n;
    const Real gt = Real(2) * p.zeta * sqrt(c.m_star * p.kt);
    const Vec<Real, 3> ft =
        tangential_force<Friction>(c.normal, c.v_rel, c.dt, p.kt, gt, p.friction, fn < 0 ? -fn : fn, spring, pw);
    pw.damping += gamma * xi_n * xi_n;
    pw.elastic += p.kn * c.overlap * c.overlap / 2;
    return c.normal * fn + ft;
  }

  /// Half period pi sqrt(m*/k_n) of the undamped oscillator.
  static double contact_time(double kn, double m_star) { return M_PI * std::sqrt(m_star / kn); }
};

}  // namespace sphdem::dem
