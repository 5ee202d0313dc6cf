#pragma once
/// \file
/// \brief Monaghan artificial viscosity (Monaghan 1992), the one implementation shared by the
/// soil momentum sweep and the soil-body coupling. docs/theory/soil.md, "Momentum".
#include "sphdem/core/macros.hpp"
#include "sphdem/core/types.hpp"

namespace sphdem::sph::terms {

/// \brief Pi_ij = (-alpha c mu_ij + beta mu_ij^2) / rho_ij for approaching pairs, 0 otherwise,
/// mu_ij = h v_ij.x_ij / (r^2 + eta^2), eta^2 = 0.01 h^2.
struct MonaghanViscosity {
  template <class Real>
  struct Params {
    Real alpha = Real(0);  ///< linear coefficient
    Real beta = Real(0);   ///< quadratic coefficient
    Real c = Real(0);      ///< sound speed [m/s]
    Real h = Real(0);      ///< smoothing length [m]
    Real eta2 = Real(0);   ///< 0.01 h^2
  };
  template <class Real>
  static Params<Real> make(Real alpha, Real beta, Real c, Real h) {
    return {alpha, beta, c, h, Real(0.01) * h * h};
  }

  /// mu_ij; also its magnitude bounds the time step (soil/time_step.hpp).
  template <class Real>
  SPHDEM_INLINE static Real mu(const Params<Real>& p, Real vx, Real r2) { return p.h * vx / (r2 + p.eta2); }

  /// rho_ij Pi_ij (zero for separating pairs, vx >= 0).
  template <class Real>
  SPHDEM_INLINE static Real rho_pi(const Params<Real>& p, Real vx, Real mu) {
    if (!(vx < Real(0))) return Real(0);
    return -p.alpha * p.c * mu + p.beta * mu * mu;
  }

  /// Pi_ij with rho_ij = (rho_i + rho_j) / 2 (zero for separating pairs).
  template <class Real>
  SPHDEM_INLINE static Real pi(const Params<Real>& p, Real vx, Real mu, Real rho_i, Real rho_j) {
    return rho_pi(p, vx, mu) / (Real(0.5) * (rho_i + rho_j));
  }

  /// Pi_ij taken off the pair stress tensor's diagonal.
  template <class Real, int Dim>
  SPHDEM_INLINE static void add_to_pair_tensor(const Params<Real>& p, Real vx, Real mu, Real rho_i, Real rho_j,
                                               Mat<Real, Dim>& T) {
    if (vx < Real(0)) T.diagonal().array() -= pi(p, vx, mu, rho_i, rho_j);
  }

  /// Rate of kinetic energy the pair's viscous forces remove, >= 0 [W]:
  /// m_i m_j Pi_ij v_ij . grad_i W_ij (the force on i is -m_i m_j Pi_ij grad_i W_ij, on j the
  /// opposite, so the pair's power is -m_i m_j Pi_ij v_ij . grad_i W_ij). Count each pair once.
  template <class Real, int Dim>
  SPHDEM_INLINE static Real dissipation_rate(const Params<Real>& p, Real m_i, Real m_j, Real rho_i, Real rho_j,
                                             const Vec<Real, Dim>& vij, const Vec<Real, Dim>& xij, Real r2,
                                             const Vec<Real, Dim>& gw) {
    const Real vx = vij.dot(xij);
    const Real pi = rho_pi(p, vx, mu(p, vx, r2)) / (Real(0.5) * (rho_i + rho_j));
    return m_i * m_j * pi * vij.dot(gw);
  }
};

}  // namespace sphdem::sph::terms
