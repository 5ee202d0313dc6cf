#pragma once
/// \file
/// \brief The passes of one SoilSolver step, as functors run by neighbor::sweep. Each pass
/// composes the per-pair terms of sph/terms/; the solver runs them in the one order of
/// docs/theory/soil.md ("Time integration") and keeps them private.
#include <cmath>
#include <limits>

#include "sphdem/core/macros.hpp"
#include "sphdem/core/types.hpp"
#include "sphdem/exec/ops.hpp"
#include "sphdem/neighbor/pair_sweep.hpp"
#include "sphdem/soil/boundary.hpp"
#include "sphdem/soil/constitutive.hpp"
#include "sphdem/soil/constitutive_concept.hpp"
#include "sphdem/soil/energy.hpp"
#include "sphdem/soil/options.hpp"
#include "sphdem/soil/records.hpp"
#include "sphdem/soil/stress.hpp"
#include "sphdem/soil/time_step.hpp"
#include "sphdem/sph/terms/artificial_stress.hpp"
#include "sphdem/sph/terms/continuity.hpp"
#include "sphdem/sph/terms/momentum.hpp"
#include "sphdem/sph/terms/record.hpp"
#include "sphdem/sph/terms/viscosity.hpp"

namespace sphdem::soil::detail {

/// Pass 1: every particle's record; walls get the Shepard-extrapolated soil stress and density
/// (with the body-force correction), mirrored for free slip. Walls list soil neighbors only.
/// `Records`: a RecordSource (records.hpp), which keeps the record or only its density.
template <class Real, int Dim, bool ArtStress, class Records>
struct RecordPass {
  using Point = Vec<Real, Dim>;
  const Point *x, *v, *vg, *normal;
  const Real *rho, *m;
  const int* kind;
  Stress<Real>* stress;
  Records records;
  Mat<Real, Dim>* art;  ///< R of the artificial stress (ArtStress only)
  Point* tw;            ///< consistent walls: -A^T t_b / sum_j W_bj of each wall b; else null
  Point g;
  Real rho0, art_eps;

  template <class Pairs>
  SPHDEM_INLINE void operator()(Index i, const Pairs& pairs) const {
    if (kind[i] == kSoil) {
      write(i, stress[i], v[i], rho[i], kSoil);  // tw: walls' only (WallStress reads j = wall)
      return;
    }
    Real sw = 0, srho = 0, sg = 0;
    Stress<Real> ss = Stress<Real>::Zero();
    Point vsg = Point::Zero();  // sum_j V_j sigma_j grad_b W_bj (consistent walls only)
    const bool traction = tw != nullptr;
    pairs.for_each(i, x[i], [&](const auto& p) {
      sw += p.w;
      ss += p.w * stress[p.j];
      srho += p.w * rho[p.j];
      sg += p.w * rho[p.j] * g.dot(p.xij);
      if (traction) vsg.noalias() += (m[p.j] / rho[p.j]) * (stress[p.j].template topLeftCorner<Dim, Dim>() * p.gw);
    });
    Stress<Real> sb = Stress<Real>::Zero();
    Real rb = rho0;
    if (sw > Real(0)) {
      const Real inv = Real(1) / sw;
      sb = ss * inv;
      // rho g.(x_b - x_j): pressure grows toward a wall below the soil; never
      // tension (a wall particle above the free surface would pull soil up).
      const Real corr = sg > Real(0) ? sg * inv : Real(0);
      sb(0, 0) -= corr;
      sb(1, 1) -= corr;
      sb(2, 2) -= corr;
      rb = srho * inv;
    }
    // t_b = sum_j V_j V_b sigma_j grad_j W_jb = -V_b vsg; tw keeps -A^T t_b / sw with
    // A = -I (no slip) or R (free slip): the momentum's WallStress term (sph/terms/momentum.hpp).
    Point t = sw > Real(0) ? Point((m[i] / rb / sw) * vsg) : Point(Point::Zero());
    if (kind[i] == kFreeSlipWall) {
      Stress<Real> refl = Stress<Real>::Identity();
      refl.template topLeftCorner<Dim, Dim>() -= Real(2) * normal[i] * normal[i].transpose();
      sb = refl * sb * refl;
      t -= Real(2) * t.dot(normal[i]) * normal[i];  // -R t = R V_b vsg / sw
    } else {
      t = -t;  // -A^T t = t = -V_b vsg / sw
    }
    stress[i] = sb;
    write(i, sb, vg[i], rb, kind[i]);
    if (traction) tw[i] = t;
  }

  SPHDEM_INLINE void write(Index i, const Stress<Real>& s, const Point& vi, Real rhoi, int k) const {
    if constexpr (ArtStress) {
      const Real inv2 = Real(1) / (rhoi * rhoi);
      art[i] = sph::terms::ArtificialStress::particle_tensor<Real, Dim>(s.template topLeftCorner<Dim, Dim>(), art_eps,
                                                                        inv2);
    }
    records.store(i, s, vi, m[i], rhoi, k);
  }
};

/// Pass 2: momentum of soil particles from the stress, the artificial viscosity, the
/// artificial stress (option), the wall repulsion and user momentum options; mu_max for dt.
/// Track (the energy budget on): each term's acceleration into `split` as well. A template
/// argument, not a run-time flag, so the sweep without the budget carries none of its work.
template <class Real, int Dim, class Records, bool ArtStress, bool Track, class... Options>
struct MomentumPass {
  using Point = Vec<Real, Dim>;
  using Tensor = Mat<Real, Dim>;
  const Point* x;
  Records records;
  const int* kind;
  const Tensor* art;
  Point* accel;
  Real* mu_max;
  Point g;
  typename sph::terms::MonaghanViscosity::Params<Real> visc;
  typename sph::terms::ArtificialStress::Params<Real> art_params;
  typename sph::terms::WallRepulsion::Params<Real> repulsion;
  MomentumSplit<Real, Dim>* split = nullptr;  ///< Track: each term's acceleration
  const Point* tw = nullptr;  ///< SoilParams::consistent_walls: the walls' traction (RecordPass)

  template <class Pairs>
  SPHDEM_INLINE void operator()(Index i, const Pairs& pairs) const {
    using namespace sph::terms;
    if (kind[i] != kSoil) {
      accel[i] = Point::Zero();
      mu_max[i] = Real(0);
      return;
    }
    const Record<Real, Dim> ri = records.get(i);
    Point acc = Point::Zero();
    Real mmax = 0;
    // The budget's copies: recomputed beside acc so acc's arithmetic is unchanged.
    Point av = Point::Zero(), ar = Point::Zero(), aa = Point::Zero(), ao = Point::Zero(), aw = Point::Zero();
    // W only where a term reads it (the built-in tags add no momentum term); WallStress's wall
    // pairs get it on their own (few pairs).
    constexpr bool with_w = ArtStress || (option::detail::is_momentum_term<Options>::value || ...);
    pairs.template for_each<with_w>(i, x[i], [&](const auto& g0) {
#if defined(__CUDA_ARCH__)
      constexpr bool wide = !walks_grid<Pairs>::value;  // the card with lists: 16-byte loads
#else
      constexpr bool wide = false;
#endif
      const auto& rj = records.template read<wide>(g0.j);  // a reference, or a kept temporary
      const bool wall_j = rj.kind != kSoil;
      // Consistent walls: their stress enters through WallStress, not the pair tensor.
      const bool adjoint = wall_j && tw != nullptr;
      auto g = g0;
      if constexpr (!with_w)
        if (adjoint) g.w = pairs.kernel_value(g.r);
      const MomentumPair<Real, Dim> p{ri, rj, g, (ri.v - rj.v).dot(g.xij)};
      Tensor T = adjoint ? Tensor(Tensor::Zero()) : StressMomentum::pair_tensor(p);
      const Real mu = MonaghanViscosity::mu(visc, p.vx, g.r2);
      // Pi_ij once, for the tensor and (Track) the viscous split: the same bits as add_to_pair_tensor.
      const bool approaching = p.vx < Real(0);
      const Real pi = approaching ? MonaghanViscosity::pi(visc, p.vx, mu, ri.rho, rj.rho) : Real(0);
      if (approaching) T.diagonal().array() -= pi;
      const Real amu = mu < Real(0) ? -mu : mu;
      mmax = amu > mmax ? amu : mmax;
      if constexpr (ArtStress) ArtificialStress::add_to_pair_tensor(art_params, art[i], art[g.j], g.w, T);
      StressMomentum::accelerate(p, T, acc);
      if (adjoint) WallStress::accelerate(p, tw[g.j], acc);
      WallRepulsion::accelerate(repulsion, p, wall_j, acc);
      (option::detail::add_momentum<Options>(p, acc), ...);
      if constexpr (Track) {
        // The viscous tensor is -Pi_ij on the diagonal: m_j (-Pi_ij) grad W, the same bits as
        // m_j (T_visc grad W) without the tensor.
        if (approaching) av.noalias() -= rj.m * (pi * g.gw);
        if constexpr (ArtStress) {
          Tensor Ta = Tensor::Zero();
          ArtificialStress::add_to_pair_tensor(art_params, art[i], art[g.j], g.w, Ta);
          aa.noalias() += rj.m * (Ta * g.gw);
        }
        WallRepulsion::accelerate(repulsion, p, wall_j, ar);
        (option::detail::add_momentum<Options>(p, ao), ...);
        if (adjoint) WallStress::accelerate(p, tw[g.j], aw);
        else if (wall_j) StressMomentum::accelerate(p, StressMomentum::pair_tensor(p), aw);
      }
    });
    accel[i] = acc + g;
    mu_max[i] = mmax;
    if constexpr (Track) split[i] = MomentumSplit<Real, Dim>{av, ar, aa, ao, aw};
  }
};

/// Ghost velocities of the wall particles from the soil's velocities (Shepard average):
/// no slip -v~, free slip v~ mirrored in the wall normal. Soil: its own velocity.
template <class Real, int Dim>
struct WallVelocityPass {
  using Point = Vec<Real, Dim>;
  const Point *v, *normal;
  Point* vg;
  const int* kind;
  const Point* x;

  template <class Pairs>
  SPHDEM_INLINE void operator()(Index i, const Pairs& pairs) const {
    if (kind[i] == kSoil) {
      vg[i] = v[i];
      return;
    }
    Real sw = 0;
    Point sv = Point::Zero();
    pairs.for_each(i, x[i], [&](const auto& p) {
      sw += p.w;
      sv += p.w * v[p.j];
    });
    const Point vt = sw > Real(0) ? Point(sv / sw) : Point(Point::Zero());
    if (kind[i] == kFreeSlipWall) {
      const Point nrm = normal[i];
      vg[i] = vt - Real(2) * vt.dot(nrm) * nrm;  // mirror: tangential kept, normal reversed
    } else {
      vg[i] = -vt;  // zero velocity at the wall
    }
  }
};

/// Pass 4: velocity gradient and continuity at the new state (plus an outside gradient term,
/// density diffusion, XSPH), then the constitutive update of stress (and kappa).
/// Track (the energy budget on): the update's stress work into `work` as well.
template <class Model, class Real, int Dim, class Records, class GradientTerm, bool Xsph, bool Diffusion,
          bool Correction, bool Track>
struct StressPass {
  using Point = Vec<Real, Dim>;
  using Tensor = Mat<Real, Dim>;
  const Point *x, *v, *vg;
  Records records;
  const int* kind;
  Real* rho;
  Stress<Real>* stress;
  Real* kappa;  ///< nullptr unless Model::needs_plastic_strain
  Point* xsph;
  typename Model::template Params<Real> material;
  GradientTerm term;
  sph::terms::DensityDiffusion::Params<Real> diffusion;
  Real xsph_eps, dx, rho0, dt;
  StressWork<Real>* work = nullptr;  ///< Track: this update's stress work

  template <class Pairs>
  SPHDEM_INLINE void operator()(Index i, const Pairs& pairs) const {
    using namespace sph::terms;
    if (kind[i] != kSoil) return;
    const Point xi = x[i];  // the drifted position
    const Point vi = v[i];
    const Real rhoi = records.rho(i);  // rho at t_n: neighbors read the records, not rho
    Tensor L = Tensor::Zero();
    Tensor M = Tensor::Zero();  // kernel-gradient moment (Correction)
    Tensor Lw = Tensor::Zero();  // the wall pairs' part of L (energy budget)
    Real drho = 0;
    Point xs = Point::Zero();
    pairs.template for_each<Xsph>(i, xi, [&](const auto& g) {
      const bool soil_j = records.kind(g.j) == kSoil;
      const Real mj = records.m(g.j), volj = records.vol(g.j);
      const Point vij = vi - vg[g.j];  // soil: v; walls: the ghost velocity
      // Continuity with the wall's own (zero) velocity; the gradient with the ghost velocity.
      Continuity::add(drho, mj, soil_j ? vij : vi, g.gw);
      VelocityGradient::add(L, volj, vij, g.gw);
      if constexpr (Track)
        if (!soil_j) VelocityGradient::add(Lw, volj, vij, g.gw);
      if constexpr (Correction) GradientCorrection::add_moment(M, volj, g.xij, g.gw);
      if constexpr (Diffusion)
        if (soil_j) DensityDiffusion::add(diffusion, drho, rhoi, records.rho(g.j), g.fw, volj);
      if constexpr (Xsph)
        if (soil_j) Xsph::add(xs, mj, rhoi, records.rho(g.j), g.w, vij);
    });
    // The bodies' part of L summed on its own, then added: the budget reads it without a second
    // sweep over the bodies, and L has the same arithmetic with the budget on or off.
    Tensor Lb = Tensor::Zero();
    Real drho_bodies = 0;
    term(i, xi, vi, Lb, drho_bodies);
    L += Lb;
    drho += drho_bodies;
    if constexpr (Xsph) xsph[i] = xsph_eps * xs;
    rho[i] = rhoi + dt * drho;
    if constexpr (Correction && Track) GradientCorrection::correct(Lw, M);
    if constexpr (Correction && Track) GradientCorrection::correct(Lb, M);
    if constexpr (Correction) GradientCorrection::correct(L, M);
    PointState<Real> st{stress[i], Real(0), rho0 / rho[i], dx};
    if constexpr (Model::needs_plastic_strain) st.kappa = kappa[i];
    const Stress<Real> L3 = embed3<Real, Dim>(L);
    Model::update(material, st, L3, dt);
    if constexpr (Model::needs_plastic_strain) kappa[i] = st.kappa;
    if constexpr (Track)
      work[i] = stress_work(stress[i], st.stress, L, Lw, Lb, records.vol(i), records.m(i) / rho[i]);
    stress[i] = st.stress;
  }

  /// Stress power over the step with the mid-step stress and volume (exact for the elastic
  /// part of a Hooke update, docs/theory/energy.md) and its part not stored elastically.
  /// The rates are in-plane (zero out of plane in 2D), so only the stress's Dim x Dim block
  /// works: in 2D that block is 4 of the 9 terms of each 3x3 sum.
  SPHDEM_INLINE StressWork<Real> stress_work(const Stress<Real>& s0, const Stress<Real>& s1, const Tensor& L,
                                             const Tensor& Lw, const Tensor& Lb, Real vol0, Real vol1) const {
    const Tensor s_sum = (s0 + s1).template topLeftCorner<Dim, Dim>();
    const Real scale = Real(0.25) * (vol0 + vol1);
    const auto power = [&](const Tensor& A) {
      const Tensor D = Real(0.5) * (A + A.transpose());
      return scale * s_sum.cwiseProduct(D).sum() * dt;
    };
    const Real p = power(L);
    const Real e0 = vol0 * elastic_energy_density<Model, Real>(material, s0);
    const Real e1 = vol1 * elastic_energy_density<Model, Real>(material, s1);
    StressWork<Real> w;
    w.stress = p;
    w.plastic = p - (e1 - e0);
    w.stress_walls = power(Lw);
    w.stress_bodies = power(Lb);
    return w;
  }
};

/// v += dt a (with the gravity-loading damping), x += dt (v + XSPH correction); soil only.
template <class Real, int Dim, bool Xsph>
struct KickDrift {
  using Point = Vec<Real, Dim>;
  Point *x, *v, *vg;
  const int* kind;
  const Point *accel, *xsph;
  Real dt, damp;
  SPHDEM_INLINE void operator()(Index i) const {
    if (kind[i] != kSoil) return;
    Point a = accel[i];
    if (damp > Real(0)) a -= damp * v[i];
    const Point vn = v[i] + dt * a;
    v[i] = vn;
    vg[i] = vn;
    if constexpr (Xsph) x[i] += dt * (vn + xsph[i]);
    else x[i] += dt * vn;
  }
};

/// Work of each momentum term over the coming kick, with the step's mid velocity
/// v + dt/2 a (the kick's own), so the sums add up to the kinetic energy change exactly.
template <class Exec, class Real, int Dim>
MomentumWorkSums momentum_work(Index n, const int* kind, const Real* mass, const Vec<Real, Dim>* v,
                               const Vec<Real, Dim>* accel, const Vec<Real, Dim>* accel_internal,
                               const MomentumSplit<Real, Dim>* split, const Vec<Real, Dim>* xsph, Vec<Real, Dim> g,
                               Real dt, Real damp) {
  using Point = Vec<Real, Dim>;
  return Exec::reduce(n, MomentumWorkSums{}, SPHDEM_LAMBDA(int i) {
    MomentumWorkSums s;
    if (kind[i] != kSoil) return s;
    Point a = accel[i];
    if (damp > Real(0)) a -= damp * v[i];
    const Point vm = v[i] + (Real(0.5) * dt) * a;
    const double mdt = double(mass[i]) * double(dt);
    const MomentumSplit<Real, Dim> sp = split[i];
    s.gravity = mdt * double(g.dot(vm));
    s.viscosity = -mdt * double(sp.viscosity.dot(vm));
    s.repulsion = -mdt * double(sp.repulsion.dot(vm));
    s.art_stress = -mdt * double(sp.art_stress.dot(vm));
    s.options = -mdt * double(sp.options.dot(vm));
    s.damping = damp > Real(0) ? mdt * double(damp * v[i].dot(vm)) : 0.0;
    s.external = mdt * double((accel[i] - accel_internal[i]).dot(vm));
    const Point as = accel_internal[i] - g - sp.viscosity - sp.repulsion - sp.art_stress - sp.options;
    s.stress = mdt * double(as.dot(vm));
    s.xsph = xsph ? mdt * double(g.dot(xsph[i])) : 0.0;
    s.stress_walls = mdt * double(sp.wall_stress.dot(vm));
    return s;
  }, exec::Plus{});
}

/// Sums of the last stress update's work over the soil particles.
template <class Exec, class Real>
StressWorkSums stress_work_sums(Index n, const int* kind, const StressWork<Real>* w) {
  return Exec::reduce(n, StressWorkSums{}, SPHDEM_LAMBDA(int i) {
    StressWorkSums s;
    if (kind[i] != kSoil) return s;
    s.stress = double(w[i].stress);
    s.plastic = double(w[i].plastic);
    s.walls = double(w[i].stress_walls);
    s.bodies = double(w[i].stress_bodies);
    return s;
  }, exec::Plus{});
}

/// Kinetic, potential (-m g . x) and elastic energy of the soil particles.
template <class Exec, class Model, class Real, int Dim>
Sum3 energy_state(Index n, const int* kind, const Real* mass, const Real* rho, const Vec<Real, Dim>* x,
                  const Vec<Real, Dim>* v, const Stress<Real>* stress, typename Model::template Params<Real> material,
                  Vec<Real, Dim> g) {
  return Exec::reduce(n, Sum3{}, SPHDEM_LAMBDA(int i) {
    Sum3 s;
    if (kind[i] != kSoil) return s;
    const double m = double(mass[i]);
    s.a = 0.5 * m * double(v[i].squaredNorm());
    s.b = -m * double(g.dot(x[i]));
    s.c = double(mass[i] / rho[i]) * double(elastic_energy_density<Model, Real>(material, stress[i]));
    return s;
  }, exec::Plus{});
}

/// Largest soil-particle speed.
template <class Exec, class Real, int Dim>
Real max_speed(Index n, const int* kind, const Vec<Real, Dim>* v) {
  if (n == 0) return Real(0);
  return Exec::reduce(n, Real(0), SPHDEM_LAMBDA(int i) { return kind[i] == kSoil ? v[i].norm() : Real(0); },
                      exec::Max{});
}

/// Smallest stable step over the soil particles (infinity without soil).
template <class Exec, class Real, int Dim>
Real min_stable_dt(Index n, const Vec<Real, Dim>* accel, const Real* mu_max, const int* kind, Real cfl, Real h,
                   Real c) {
  const Real inf = std::numeric_limits<Real>::max();
  return Exec::reduce(n, inf, SPHDEM_LAMBDA(int i) {
    if (kind[i] != kSoil) return inf;
    return stable_time_step(cfl, h, accel[i].norm(), c, mu_max[i]);
  }, exec::Min{});
}

/// Largest squared displacement since the last neighbor build.
template <class Exec, class Real, int Dim>
Real max_moved2(Index n, const Vec<Real, Dim>* x, const Vec<Real, Dim>* x_build) {
  if (n == 0) return Real(0);
  return Exec::reduce(n, Real(0), SPHDEM_LAMBDA(int i) { return (x[i] - x_build[i]).squaredNorm(); }, exec::Max{});
}

/// Neighbor-list filter: soil particles list everyone, walls only soil.
struct SoilListFilter {
  const int* kind;
  SPHDEM_INLINE bool operator()(Index i, Index j) const { return kind[i] == kSoil || kind[j] == kSoil; }
};

}  // namespace sphdem::soil::detail
