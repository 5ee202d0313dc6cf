#pragma once
/// \file
/// \brief SPH-DEM coupling by stress interpolation (method.md section 4; Su et al. 2026):
/// DEM particles act on soil particles, and back, through
///   f_kj = V_k V_j (sigma_k + sigma_j) . grad_k W_kj  (+ artificial viscosity)
/// with sigma_k of a DEM particle the Shepard average of the soil stress around it.
#include <cmath>
#include <stdexcept>

#include "sphdem/core/macros.hpp"
#include "sphdem/core/types.hpp"
#include "sphdem/dem/body.hpp"
#include "sphdem/neighbor/cell_grid.hpp"
#include "sphdem/soil/boundary.hpp"
#include "sphdem/soil/stress.hpp"
#include "sphdem/sph/terms/coupling.hpp"

namespace sphdem::coupling {

/// \brief No soil-rock coupling (and, in the coupled solver, no DEM at all).
struct NoCoupling {
  static constexpr bool enabled = false;
};

/// \brief Run-time parameters of the stress coupling (trivially copyable).
template <class Real>
struct StressCouplingParams {
  Real visc_alpha = Real(1);  ///< Monaghan alpha on soil-rock pairs (0.1 lets a resting rock ring; docs/theory/dem.md)
  /// Linear repulsion k (d0 - r) between a soil and a DEM particle closer than d0: it carries
  /// a body's load into the soil (the stress term alone does not; docs/theory/dem.md).
  /// < 0: E_soil dx; 0: off.
  Real interface_stiffness = Real(-1);
  Real interface_distance = Real(0);  ///< d0 (m); 0: the soil spacing dx
  Real stress_scale = Real(1);        ///< weight of the stress term (1: method.md; 0: off, for studies)
  /// true: DEM particles also enter the soil's velocity gradient and continuity as moving
  /// boundary particles (their own rigid-body velocity), so soil squeezed against a body
  /// builds up stress, which the stress term then transmits; the interface spring can then
  /// be set to 0. false (default): method.md's coupling, stress term + spring only.
  bool soil_gradient = false;
  /// false: particles of fixed non-building bodies (e.g. a terrain the rocks stand on, whose
  /// soil side is already SPH boundary particles) neither feel nor exert soil forces.
  bool couple_fixed = true;
};

namespace detail {
using sph::terms::pair_force;
using sph::terms::viscous_term;

/// A DEM particle left out of the coupling: one of a fixed non-building body when
/// couple_fixed is false (e.g. a terrain whose soil side is already SPH boundary).
template <class Body>
SPHDEM_INLINE bool left_out(const Body* bodies, const Index* body_of, Index k, bool couple_fixed) {
  return !couple_fixed && bodies[body_of[k]].fixed && !bodies[body_of[k]].building;
}

/// The DEM particles' share of a soil particle's velocity gradient and density rate
/// (SoilSolver's GradientTerm): L -= V_k (v_i - v_k) grad W^T, drho += rho0 V_k (v_i - v_k).grad W.
template <class Kernel, class Real, class Body>
struct DemGradientTerm {
  using V3 = Vec<Real, 3>;
  bool active = false;
  neighbor::CellGridView<Real, 3> grid{};
  const V3* x = nullptr;
  const V3* v = nullptr;
  const Real* vol = nullptr;
  const Index* body_of = nullptr;
  const Body* bodies = nullptr;
  bool couple_fixed = true;
  Real rho0 = 0, h = 0, supp2 = 0;

  SPHDEM_HOST_DEVICE void operator()(Index, const V3& xi, const V3& vi, Mat<Real, 3>& L, Real& drho) const {
    if (!active) return;
    grid.for_each_candidate(xi, [&](Index k) {
      if (left_out(bodies, body_of, k, couple_fixed)) return;
      const V3 d = xi - x[k];
      const Real r2 = d.squaredNorm();
      if (r2 >= supp2 || r2 == Real(0)) return;
      const V3 gw = d * Kernel::grad_factor(sqrt(r2), h);
      const V3 vik = vi - v[k];
      L.noalias() -= vol[k] * vik * gw.transpose();
      drho += rho0 * vol[k] * vik.dot(gw);
    });
  }
};

}  // namespace detail

/// \brief Stress-interpolation coupling between a 3D SoilSolver and a RigidBodySystem.
///
/// apply(soil, dem) is called inside the soil step, after the soil's own rates: it sets the
/// DEM particles' external force and adds the reaction to the soil accelerations. The same
/// pair function on both sides makes the pair forces exactly opposite, so soil + bodies keep
/// their total momentum to round-off (gravity off). See docs/theory/dem.md.
/// \tparam Kernel the soil's kernel policy.
template <class Kernel, class Exec, class Real>
class StressCoupling {
 public:
  static constexpr bool enabled = true;
  using V3 = Vec<Real, 3>;
  using S3 = soil::Stress<Real>;
  using M3 = Mat<Real, 3>;
  template <class T>
  using vector = typename Exec::template vector<T>;

  explicit StressCoupling(const StressCouplingParams<Real>& p = {}) : params_(p) {
    if (!(p.visc_alpha >= Real(0))) throw std::invalid_argument("StressCoupling: visc_alpha must be >= 0");
  }
  StressCouplingParams<Real>& params() { return params_; }

  /// DEM-particle stresses, forces on DEM particles (written to dem.external_force()) and the
  /// reaction on soil particles (added to soil.accel()).
  template <class Soil, class Dem>
  void apply(Soil& soil, Dem& dem) {
    static_assert(Soil::dim == 3, "StressCoupling: the DEM is 3D, so the soil must be 3D");
    dem.prepare();  // uploads new bodies before any pointer is taken
    const Index nd = dem.n_particles();
    const Index ns = soil.size();
    term_.active = false;
    if (nd == 0 || ns == 0) return;
    const Real h = soil.h();
    const Real supp = Real(Kernel::support) * h;
    const Real supp2 = supp * supp;
    dem_grid_.build(dem.x(), supp);
    const auto dgrid = dem_grid_.view();
    const auto sgrid = soil.grid().view();
    sigma_.resize(nd);
    S3* psig = Exec::ptr(sigma_);
    const V3* pxd = Exec::ptr(dem.x());
    const V3* pvd = Exec::ptr(dem.v());
    const Real* pvol = Exec::ptr(dem.volume());
    V3* pext = Exec::ptr(dem.external_force());
    const V3* pxs = Exec::ptr(soil.x());
    const V3* pvs = Exec::ptr(soil.v());
    const Real* prho = Exec::ptr(soil.rho());
    const Real* pm = Exec::ptr(soil.mass());
    const S3* pss = Exec::ptr(soil.stress());
    const int* pk = Exec::ptr(soil.kind());
    V3* pa = Exec::ptr(soil.accel());
    const Real rho0 = soil.params().density;
    const auto visc = sph::terms::MonaghanViscosity::make(params_.visc_alpha, Real(0), soil.wave_speed(), h);
    const Real sscale = params_.stress_scale;
    const bool couple_fixed = params_.couple_fixed;
    const Index* bof = Exec::ptr(dem.body_of());
    const auto* pbody = Exec::ptr(dem.bodies());
    auto skip = [=] SPHDEM_HOST_DEVICE(Index k) { return detail::left_out(pbody, bof, k, couple_fixed); };
    if (params_.soil_gradient) term_ = {true, dgrid, pxd, pvd, pvol, bof, pbody, couple_fixed, rho0, h, supp2};
    // Interface spring: soil particle (diameter dx) against DEM particle, k = E_soil dx.
    const Real d0 = params_.interface_distance > Real(0) ? params_.interface_distance : soil.dx();
    const Real kp = params_.interface_stiffness >= Real(0) ? params_.interface_stiffness
                                                           : Real(Soil::constitutive_type::reference_modulus(soil.params().material)) * soil.dx();

    // Pass 1: Shepard-interpolated soil stress at each DEM particle (0 with no soil around).
    Exec::for_each(nd, SPHDEM_LAMBDA(int k) {
      const V3 xk = pxd[k];
      if (skip(k)) {
        psig[k] = S3::Zero();
        return;
      }
      Real sw = 0;
      S3 ss = S3::Zero();
      sgrid.for_each_candidate(xk, [&](Index j) {
        if (pk[j] != soil::kSoil) return;
        const Real r2 = (xk - pxs[j]).squaredNorm();
        if (r2 >= supp2) return;
        const Real w = Kernel::value(sqrt(r2), h) * pm[j] / prho[j];
        sw += w;
        ss += w * pss[j];
      });
      psig[k] = sw > Real(0) ? S3(ss / sw) : S3(S3::Zero());
    });
    // Pass 2: force on each DEM particle from the soil around it.
    Exec::for_each(nd, SPHDEM_LAMBDA(int k) {
      const V3 xk = pxd[k];
      const S3 sk = psig[k];
      V3 f = V3::Zero();
      if (skip(k)) {
        pext[k] = f;
        return;
      }
      sgrid.for_each_candidate(xk, [&](Index j) {
        if (pk[j] != soil::kSoil) return;
        const V3 d = xk - pxs[j];
        const Real r2 = d.squaredNorm();
        if (r2 >= supp2 || r2 == Real(0)) return;
        const Real gf = Kernel::grad_factor(sqrt(r2), h);
        const Real vj = pm[j] / prho[j];
        const Real vterm = detail::viscous_term(pm[j] * rho0 * pvol[k], rho0, V3(pvd[k] - pvs[j]), d, r2, visc);
        f += detail::pair_force(pvol[k] * vj * sscale, sk, pss[j], d, gf, vterm);
        const Real r = sqrt(r2);
        if (r < d0) f += d * (kp * (d0 - r) / r);
      });
      pext[k] = f;
    });
    // Pass 3: the reaction on each soil particle.
    Exec::for_each(ns, SPHDEM_LAMBDA(int i) {
      if (pk[i] != soil::kSoil) return;
      const V3 xi = pxs[i];
      const Real vi = pm[i] / prho[i];
      V3 f = V3::Zero();
      dgrid.for_each_candidate(xi, [&](Index k) {
        if (skip(k)) return;
        const V3 d = xi - pxd[k];
        const Real r2 = d.squaredNorm();
        if (r2 >= supp2 || r2 == Real(0)) return;
        const Real r = sqrt(r2);
        const Real gf = Kernel::grad_factor(r, h);
        const Real vterm = detail::viscous_term(pm[i] * rho0 * pvol[k], rho0, V3(pvs[i] - pvd[k]), d, r2, visc);
        f += detail::pair_force(pvol[k] * vi * sscale, psig[k], pss[i], d, gf, vterm);
        if (r < d0) f += d * (kp * (d0 - r) / r);
      });
      pa[i] += f / pm[i];
    });
  }

  /// Interpolated stress of every DEM particle from the last apply().
  const vector<S3>& dem_stress() const { return sigma_; }

  using GradientTerm = detail::DemGradientTerm<Kernel, Real, dem::BodyState<Real>>;
  /// The DEM share of the soil's velocity gradient, filled by apply() (inactive unless
  /// params().soil_gradient and there are DEM particles).
  const GradientTerm& gradient_term() const { return term_; }

 private:
  StressCouplingParams<Real> params_;
  neighbor::CellGrid<Exec, Real, 3> dem_grid_;
  vector<S3> sigma_;
  GradientTerm term_{};
};

}  // namespace sphdem::coupling
