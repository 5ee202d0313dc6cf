#pragma once
/// \file
/// \brief Momentum from the stress (Bui et al. 2008): dv_i/dt += sum_j m_j (s_i + s_j) grad_i W_ij,
/// s = sigma / rho^2, and the short-range wall repulsion. docs/theory/soil.md.
#include "sphdem/core/macros.hpp"
#include "sphdem/core/types.hpp"
#include "sphdem/sph/terms/record.hpp"

namespace sphdem::sph::terms {

/// \brief The pair stress tensor s_i + s_j, to which viscosity and artificial stress add,
/// and its acceleration m_j T grad_i W_ij.
struct StressMomentum {
  template <class Real, int Dim>
  SPHDEM_INLINE static Mat<Real, Dim> pair_tensor(const MomentumPair<Real, Dim>& p) { return p.i.s + p.j.s; }
  template <class Real, int Dim>
  SPHDEM_INLINE static void accelerate(const MomentumPair<Real, Dim>& p, const Mat<Real, Dim>& T,
                                       Vec<Real, Dim>& acc) {
    acc.noalias() += p.j.m * (T * p.g.gw);
  }
};

/// \brief Stress acceleration of soil particle i from wall particle b, the exact adjoint of the
/// velocity gradient's wall term -V_b (v_i - A v~_b) (grad_i W_ib)^T, v~_b = sum_k W_bk v_k / sum_k W_bk
/// (docs/theory/soil.md, "Boundary"): m_i a_i = V_i V_b sigma_i grad_i W_ib - W_ib A^T t_b / sum_k W_bk.
/// The fixed walls' stress forces then do on the soil's kinetic energy exactly minus the stress
/// power their ghost velocities put into its stress update: they neither create nor remove energy.
/// `tw_j`: wall b's -A^T t_b / sum_k W_bk, t_b = sum_k V_k V_b sigma_k grad_k W_kb its soil
/// neighbors' stress traction and A the ghost-velocity map (no slip -I, free slip the mirror R).
struct WallStress {
  template <class Real, int Dim>
  SPHDEM_INLINE static void accelerate(const MomentumPair<Real, Dim>& p, const Vec<Real, Dim>& tw_j,
                                       Vec<Real, Dim>& acc) {
    acc.noalias() += (p.j.vol * p.i.rho) * (p.i.s * p.g.gw) + (p.g.w / p.i.m) * tw_j;
  }
};

/// \brief Repulsion of fixed wall particles closer than r0 (docs/theory/soil.md, "Boundary"):
/// a += k (c^2 + 4 u^2) ((r0/r)^4 - (r0/r)^2) / r^2 x_ij, u the approach speed, so a fast
/// particle stops as close as a slow one.
struct WallRepulsion {
  template <class Real>
  struct Params {
    Real strength = Real(0);  ///< k (0: off)
    Real r0sq = Real(0);      ///< r0^2 [m^2]
    Real c = Real(0);         ///< sound speed [m/s]
  };
  /// `wall_j`: j is a wall particle (soil-soil pairs never repel).
  template <class Real, int Dim>
  SPHDEM_INLINE static void accelerate(const Params<Real>& p, const MomentumPair<Real, Dim>& q, bool wall_j,
                                       Vec<Real, Dim>& acc) {
    if (!(wall_j && q.g.r2 < p.r0sq && p.strength > Real(0))) return;
    // r >= r0 / 100 in the magnitude: a soil particle on a wall particle (r = 0) got 0 / 0 = NaN;
    // below r0 / 100 the push fades linearly to 0 along the (vanishing) x_ij.
    const Real floor2 = Real(1e-4) * p.r0sq;
    const Real r2 = q.g.r2 > floor2 ? q.g.r2 : floor2;
    const Real q2 = p.r0sq / r2;
    const Real approach = q.vx < Real(0) ? q.vx * q.vx / r2 : Real(0);
    acc += (p.strength * (p.c * p.c + Real(4) * approach) * (q2 * q2 - q2) / r2) * q.g.xij;
  }
};

}  // namespace sphdem::sph::terms
