#pragma once
/// \file
/// \brief SoilSolver: total-stress SPH for elastoplastic soil (Bui et al. 2008 form).
///
/// Equations, signs, boundary treatment and the time integrator:
/// docs/theory/soil.md. Stress is tension positive.
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "sphdem/core/macros.hpp"
#include "sphdem/core/types.hpp"
#include "sphdem/exec/backend_concept.hpp"
#include "sphdem/exec/ops.hpp"
#include "sphdem/kernel/kernel_concept.hpp"
#include "sphdem/neighbor/cell_grid.hpp"
#include "sphdem/soil/boundary.hpp"
#include "sphdem/soil/drucker_prager.hpp"
#include "sphdem/soil/linear_elastic.hpp"
#include "sphdem/soil/options.hpp"
#include "sphdem/soil/stress.hpp"
#include "sphdem/soil/time_step.hpp"

namespace sphdem::soil {

/// \brief Run-time parameters of SoilSolver (trivially copyable).
/// \tparam Constitutive the constitutive policy; its Params are `material`.
template <class Real, int Dim, class Constitutive>
struct SoilParams {
  typename Constitutive::template Params<Real> material{};
  Real density = Real(0);     ///< rest density rho0 [kg/m3]
  Real dx = Real(0);          ///< initial particle spacing [m]
  Real h_over_dx = Real(1.5); ///< h = h_over_dx * dx (support 2h); 1.5 makes the lattice gradient sum exact to 0.3 % for Wendland C2
  /// Gravity [m/s2]; the first Dim entries are used. Default: -9.81 along the last axis.
  Real gravity[3] = {Real(0), Real(Dim == 2 ? -9.81 : 0), Real(Dim == 3 ? -9.81 : 0)};
  Real cfl = Real(0.2);         ///< Courant number of stable_dt()
  Real visc_alpha = Real(0.1);  ///< Monaghan artificial viscosity, linear term
  Real visc_beta = Real(0);     ///< Monaghan artificial viscosity, quadratic term
  /// Velocity damping xi of the gravity-loading phase (Feng et al. 2021):
  /// a -= xi sqrt(E / (rho0 h^2)) v. 0 (default) in dynamic runs.
  Real damping = Real(0);
  Real art_stress_eps = Real(0.5);   ///< option::ArtificialStress: epsilon
  Real art_stress_n = Real(2.55);    ///< option::ArtificialStress: exponent n
  Real xsph_eps = Real(0.5);         ///< option::Xsph: epsilon
  Real diffusion_delta = Real(0.1);  ///< option::DensityDiffusion: delta
  Real skin = Real(0.2);             ///< neighbour-grid skin, fraction of the support radius
  /// Short-range repulsion of fixed wall particles (0: off). A soil particle closer than
  /// r0 = wall_repulsion_range dx to a wall particle is pushed off it with the acceleration
  /// wall_repulsion (c_p^2 + 4 u^2) ((r0/r)^4 - (r0/r)^2) / r along the pair, u its approach
  /// speed to the wall particle's ghost velocity (docs/theory/soil.md, "Boundary"). With
  /// range < 1 soil resting on a lattice wall (nearest wall particle dx away) never feels it.
  Real wall_repulsion = Real(1);
  Real wall_repulsion_range = Real(0.75);
};

namespace detail {
/// True when Model::return_map also takes the volume ratio rho0 / rho (DruckerPrager's
/// dilatancy cut-off); user models with the four-argument form keep working.
template <class Model, class Real, class = void>
struct takes_volume_ratio : std::false_type {};
template <class Model, class Real>
struct takes_volume_ratio<Model, Real,
                          std::void_t<decltype(Model::return_map(std::declval<const typename Model::template Params<Real>&>(),
                                                                 std::declval<Stress<Real>&>(), std::declval<Real&>(),
                                                                 Real(0), Real(0)))>> : std::true_type {};

/// The model's return mapping, with the volume ratio when it takes one (outside the sweep's
/// lambda: nvcc refuses a first capture inside `if constexpr`).
template <class Model, class Real>
SPHDEM_INLINE void return_map(const typename Model::template Params<Real>& mat, Stress<Real>& trial, Real& kappa,
                              Real dx, Real volume_ratio) {
  if constexpr (takes_volume_ratio<Model, Real>::value) Model::return_map(mat, trial, kappa, dx, volume_ratio);
  else Model::return_map(mat, trial, kappa, dx);
}

/// What a neighbour contributes, packed so one pair reads one record.
template <class Real, int Dim>
struct NeighbourRecord {
  Mat<Real, Dim> s;    ///< sigma / rho^2 (in-plane block), walls: extrapolated
  Vec<Real, Dim> x;    ///< position
  Vec<Real, Dim> v;    ///< velocity; walls: the ghost velocity of the slip condition
  Real m;              ///< mass
  Real rho;            ///< density
  Real vol;            ///< m / rho
  int kind;            ///< ParticleKind
};

/// L <- L M^-1 when M (the kernel-gradient moment) is well conditioned.
template <class Real, int Dim>
SPHDEM_INLINE void correct_gradient(Mat<Real, Dim>& L, const Mat<Real, Dim>& M) {
  Mat<Real, Dim> inv;
  Real det;
  if constexpr (Dim == 2) {
    det = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
    inv(0, 0) = M(1, 1);
    inv(1, 1) = M(0, 0);
    inv(0, 1) = -M(0, 1);
    inv(1, 0) = -M(1, 0);
  } else {
    inv(0, 0) = M(1, 1) * M(2, 2) - M(1, 2) * M(2, 1);
    inv(0, 1) = M(0, 2) * M(2, 1) - M(0, 1) * M(2, 2);
    inv(0, 2) = M(0, 1) * M(1, 2) - M(0, 2) * M(1, 1);
    inv(1, 0) = M(1, 2) * M(2, 0) - M(1, 0) * M(2, 2);
    inv(1, 1) = M(0, 0) * M(2, 2) - M(0, 2) * M(2, 0);
    inv(1, 2) = M(0, 2) * M(1, 0) - M(0, 0) * M(1, 2);
    inv(2, 0) = M(1, 0) * M(2, 1) - M(1, 1) * M(2, 0);
    inv(2, 1) = M(0, 1) * M(2, 0) - M(0, 0) * M(2, 1);
    inv(2, 2) = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
    det = M(0, 0) * inv(0, 0) + M(0, 1) * inv(1, 0) + M(0, 2) * inv(2, 0);
  }
  // Surface particles with a thin neighbourhood keep the plain gradient.
  if (!(det > Real(0.2))) return;
  L = L * (inv / det);
}

/// Tensile part of the artificial stress: R = Q diag(r_a) Q^T, r_a = -eps s_a / rho^2 for s_a > 0.
template <class Real, int Dim>
SPHDEM_INLINE Mat<Real, Dim> artificial_stress(const Mat<Real, Dim>& sig, Real eps, Real inv_rho2) {
  // Cyclic Jacobi on the symmetric Dim x Dim block (exact after one rotation in 2D).
  Mat<Real, Dim> a = sig;
  Mat<Real, Dim> q = Mat<Real, Dim>::Identity();
  for (int sweep = 0; sweep < (Dim == 2 ? 1 : 8); ++sweep) {
    for (int p = 0; p < Dim - 1; ++p)
      for (int r = p + 1; r < Dim; ++r) {
        const Real apr = a(p, r);
        if (apr == Real(0)) continue;
        const Real theta = (a(r, r) - a(p, p)) / (Real(2) * apr);
        const Real t = (theta >= Real(0) ? Real(1) : Real(-1)) / (std::abs(theta) + std::sqrt(theta * theta + Real(1)));
        const Real c = Real(1) / std::sqrt(t * t + Real(1));
        const Real s = t * c;
        Mat<Real, Dim> g = Mat<Real, Dim>::Identity();
        g(p, p) = c;
        g(r, r) = c;
        g(p, r) = s;
        g(r, p) = -s;
        a = g.transpose() * a * g;
        q = q * g;
      }
  }
  Mat<Real, Dim> d = Mat<Real, Dim>::Zero();
  for (int k = 0; k < Dim; ++k) d(k, k) = a(k, k) > Real(0) ? -eps * a(k, k) * inv_rho2 : Real(0);
  return q * d * q.transpose();
}
}  // namespace detail

/// \brief Elastoplastic soil by SPH: continuity, momentum with the full stress
/// tensor, Jaumann stress rate and a constitutive return mapping.
///
/// \tparam Kernel a kernel policy, e.g. kernel::WendlandC2<Dim, Real>.
/// \tparam Constitutive a constitutive policy: LinearElastic, DruckerPrager<softening::...>.
/// \tparam Exec a backend: exec::Serial, exec::Tbb, exec::Thrust, exec::Cuda.
/// \tparam Dim 2 (plane strain, sigma_zz tracked) or 3.
/// \tparam Options any of option::ArtificialStress, option::Xsph, option::DensityDiffusion,
///         option::GradientCorrection.
///
/// Particles are soil (integrated) or fixed walls (ParticleKind). One step is two
/// neighbour sweeps (symplectic Euler, docs/theory/soil.md): momentum at t_n ->
/// accel(), then `add_external(*this)` may add to accel(), then v += dt a,
/// x += dt v, and the velocity gradient at the new state gives rho and
/// sigma = return_map(sigma + dt sigma_dot).
template <class Kernel, class Constitutive, class Exec, class Real, int Dim, class... Options>
class SoilSolver {
  static_assert(Dim == 2 || Dim == 3, "SoilSolver: Dim must be 2 (plane strain) or 3");
  static_assert(std::is_floating_point_v<Real>, "SoilSolver: Real must be float or double");
  static_assert(kernel::KernelCheck<Kernel, Real, Dim>::value, "SoilSolver: Kernel is not a kernel policy (see the requirement above)");
  static_assert(exec::BackendCheck<Exec>::value, "SoilSolver: Exec is not a backend (see the requirement above)");
  static_assert((option::detail::is_option<Options> && ...),
                "SoilSolver: every Option must be soil::option::ArtificialStress, Xsph, DensityDiffusion or GradientCorrection");
  static_assert(option::detail::Unique<Options...>::value, "SoilSolver: an option is given twice");

 public:
  using real_type = Real;
  using exec_type = Exec;
  using kernel_type = Kernel;
  using constitutive_type = Constitutive;
  static constexpr int dim = Dim;
  using Point = Vec<Real, Dim>;
  using Tensor = Mat<Real, Dim>;
  using StressT = Stress<Real>;
  using Params = SoilParams<Real, Dim, Constitutive>;
  using Grid = neighbor::CellGrid<Exec, Real, Dim>;
  template <class T>
  using vector = typename Exec::template vector<T>;
  using Record = detail::NeighbourRecord<Real, Dim>;

  static constexpr bool has_artificial_stress = option::detail::contains<option::ArtificialStress, Options...>;
  static constexpr bool has_xsph = option::detail::contains<option::Xsph, Options...>;
  static constexpr bool has_density_diffusion = option::detail::contains<option::DensityDiffusion, Options...>;
  static constexpr bool has_gradient_correction = option::detail::contains<option::GradientCorrection, Options...>;
  static constexpr bool needs_plastic_strain = Constitutive::needs_plastic_strain;

  explicit SoilSolver(const Params& p) : params_(p) {
    Constitutive::validate(params_.material);
    if (!(p.density > Real(0))) throw std::invalid_argument("SoilSolver: density must be > 0, got " + num(p.density));
    if (!(p.dx > Real(0))) throw std::invalid_argument("SoilSolver: dx must be > 0, got " + num(p.dx));
    if (!(p.h_over_dx >= Real(0.8) && p.h_over_dx <= Real(3)))
      throw std::invalid_argument("SoilSolver: h_over_dx must be in [0.8, 3], got " + num(p.h_over_dx));
    if (!(p.cfl > Real(0) && p.cfl <= Real(1)))
      throw std::invalid_argument("SoilSolver: cfl must be in (0, 1], got " + num(p.cfl));
    if (!(p.skin >= Real(0) && p.skin <= Real(1)))
      throw std::invalid_argument("SoilSolver: skin must be in [0, 1], got " + num(p.skin));
    if (!(p.wall_repulsion_range > Real(0) && p.wall_repulsion_range <= Real(1)))
      throw std::invalid_argument("SoilSolver: wall_repulsion_range must be in (0, 1], got " + num(p.wall_repulsion_range));
    if (!(p.wall_repulsion >= Real(0)))
      throw std::invalid_argument("SoilSolver: wall_repulsion must be >= 0, got " + num(p.wall_repulsion));
    if (!(p.damping >= Real(0))) throw std::invalid_argument("SoilSolver: damping must be >= 0, got " + num(p.damping));
    h_ = p.h_over_dx * p.dx;
    support_ = Kernel::support * h_;
    c_ = p_wave_speed(bulk_modulus(p.material), shear_modulus(p.material), p.density);
    stable_dt_ = initial_stable_dt();
  }

  // ---- particles -------------------------------------------------------
  /// Adds soil particles at rest, mass rho0 dx^Dim, zero stress.
  void add_soil(const std::vector<Point>& pts) {
    std::vector<Point> n(pts.size());
    for (auto& ni : n) ni.setZero();
    append(pts, kSoil, n);
  }

  /// Adds fixed wall particles of one kind; `normal` points from the wall into the soil.
  void add_wall(const std::vector<Point>& pts, ParticleKind kind, const Point& normal) {
    add_wall_impl(pts, kind, [&](std::size_t) { return normal; });
  }
  void add_wall(const std::vector<Point>& pts, ParticleKind kind, const std::vector<Point>& normals) {
    if (normals.size() != pts.size()) throw std::invalid_argument("SoilSolver::add_wall: one normal per point needed");
    add_wall_impl(pts, kind, [&](std::size_t i) { return normals[i]; });
  }

  // ---- state (backend vectors, mutable: the coupled solver works on them) --
  vector<Point>& x() { return x_; }
  vector<Point>& v() { return v_; }
  vector<Real>& rho() { return rho_; }
  vector<Real>& mass() { return mass_; }
  vector<StressT>& stress() { return stress_; }
  vector<Point>& accel() { return accel_; }
  vector<int>& kind() { return kind_; }
  vector<Point>& normal() { return normal_; }
  const vector<Point>& x() const { return x_; }
  const vector<Point>& v() const { return v_; }
  const vector<Real>& rho() const { return rho_; }
  const vector<Real>& mass() const { return mass_; }
  const vector<StressT>& stress() const { return stress_; }
  const vector<Point>& accel() const { return accel_; }
  const vector<int>& kind() const { return kind_; }
  /// Equivalent plastic shear strain kappa; exists only when the model needs it.
  template <class C = Constitutive, std::enable_if_t<C::needs_plastic_strain, int> = 0>
  vector<Real>& kappa() { return kappa_; }
  template <class C = Constitutive, std::enable_if_t<C::needs_plastic_strain, int> = 0>
  const vector<Real>& kappa() const { return kappa_; }
  /// kappa on the host (zeros for a model without plastic strain).
  std::vector<Real> kappa_host() const {
    if constexpr (needs_plastic_strain) return Exec::to_host(kappa_);
    else return std::vector<Real>(x_.size(), Real(0));
  }

  Index size() const { return static_cast<Index>(x_.size()); }
  Index soil_count() const { return n_soil_; }
  Real h() const { return h_; }
  Real dx() const { return params_.dx; }
  Real support() const { return support_; }
  /// P-wave speed sqrt((K + 4G/3) / rho0) used by the time step and the viscosity.
  Real wave_speed() const { return c_; }
  Real time() const { return time_; }
  long steps() const { return steps_; }
  /// Neighbour-list rebuilds so far (one per skin/2 of motion).
  long rebuilds() const { return rebuilds_; }
  void set_time(Real t) { time_ = t; }
  Params& params() { return params_; }
  const Params& params() const { return params_; }
  /// The cell grid of the last rate evaluation: cell edge = support (1 + skin),
  /// built on positions that have since moved by less than skin * support / 2, so
  /// a query of radius <= support from a current position finds every neighbour.
  const Grid& grid() const { return grid_; }
  Grid& grid() { return grid_; }
  /// Rebuilds the grid now (e.g. after moving particles from outside).
  void invalidate_grid() {
    rebuild_ = true;
    ghost_dirty_ = true;
  }

  // ---- time stepping ----------------------------------------------------
  /// Stable time step from the last rate evaluation (initially from gravity and
  /// the P-wave speed): cfl * min(sqrt(h/|a|), h / (c_p + mu_max)).
  Real stable_dt() const { return stable_dt_; }

  /// Sets the time step of step(); refused above stable_dt().
  void set_dt(Real dt) {
    check_dt(dt, "set_dt");
    dt_ = dt;
  }
  Real dt() const { return dt_; }

  void step() { step(dt_); }
  void step(Real dt) {
    step(dt, [](SoilSolver&) {});
  }

  /// One step (docs/theory/soil.md, "Time integration"):
  /// 1. wall stress from the soil, momentum -> accel() (gravity included);
  /// 2. `add_external(*this)` may add to accel();
  /// 3. v += dt a, x += dt v (soil particles);
  /// 4. wall ghost velocities, then velocity gradient at the new state ->
  ///    rho and sigma (Jaumann rate + return mapping).
  template <class AddExternal>
  void step(Real dt, AddExternal&& add_external) {
    step(dt, add_external, NoGradientTerm{});
  }

  /// A velocity-gradient term from outside the soil (e.g. rigid bodies seen as moving
  /// boundary particles): `term(i, x_i, v_i, L, drho_dt)` adds to soil particle i's velocity
  /// gradient L and density rate in the stress sweep. It is copied into the sweep when that
  /// runs (after add_external), so add_external may update it. Device-callable, trivially copyable.
  struct NoGradientTerm {
    SPHDEM_HOST_DEVICE void operator()(Index, const Point&, const Point&, Tensor&, Real&) const {}
  };

  template <class AddExternal, class GradientTerm>
  void step(Real dt, AddExternal&& add_external, const GradientTerm& term) {
    check_dt(dt, "step");
    compute_rates();
    add_external(*this);
    update_stable_dt();
    kick_drift(dt);
    if (moved_beyond_skin()) rebuild_ = true;
    prepare_neighbours();
    wall_velocity();
    update_stress(dt, term);
    time_ += dt;
    ++steps_;
  }

  // ---- the passes of one step (public: CUDA extended lambdas need public members)
  /// Walls' stress and density from the soil, neighbour records, momentum sweep -> accel().
  void compute_rates() {
    prepare_neighbours();
    if (ghost_dirty_) wall_velocity();
    const Index n = size();
    if (n == 0) return;
    const Point* px = Exec::ptr(x_);
    const Point* pv = Exec::ptr(v_);
    const Point* pvg = Exec::ptr(vg_);
    const Real* prho = Exec::ptr(rho_);
    const Real* pm = Exec::ptr(mass_);
    const int* pk = Exec::ptr(kind_);
    const Point* pn = Exec::ptr(normal_);
    const Index* off = Exec::ptr(nbr_offset_);
    const Index* nb = Exec::ptr(nbr_);
    StressT* ps = Exec::ptr(stress_);
    Record* rec = Exec::ptr(rec_);
    const Real h = h_;
    const Real supp2 = support_ * support_;
    const Real rho0 = params_.density;
    Point g;
    for (int d = 0; d < Dim; ++d) g[d] = params_.gravity[d];
    const Real as_eps = params_.art_stress_eps;
    Tensor* pR = nullptr;
    if constexpr (has_artificial_stress) pR = Exec::ptr(art_);

    // Pass 1: neighbour records; walls get Shepard-extrapolated soil stress and density.
    Exec::for_each(n, SPHDEM_LAMBDA(int i) {
      // nvcc: a capture must not happen first inside `if constexpr`.
      (void)pR;
      (void)as_eps;
      Record r;
      if (pk[i] == kSoil) {
        const Real inv2 = Real(1) / (prho[i] * prho[i]);
        r.s = ps[i].template topLeftCorner<Dim, Dim>() * inv2;
        r.x = px[i];
        r.v = pv[i];
        r.m = pm[i];
        r.rho = prho[i];
        r.vol = pm[i] / prho[i];
        r.kind = kSoil;
        if constexpr (has_artificial_stress)
          pR[i] = detail::artificial_stress<Real, Dim>(ps[i].template topLeftCorner<Dim, Dim>(), as_eps, inv2);
        rec[i] = r;
        return;
      }
      const Point xb = px[i];
      Real sw = 0, srho = 0, sg = 0;
      StressT ss = StressT::Zero();
      for (Index k = off[i]; k < off[i + 1]; ++k) {
        const Index j = nb[k];  // soil only
        const Point d = xb - px[j];
        const Real r2 = d.squaredNorm();
        if (r2 >= supp2) continue;
        const Real w = Kernel::value(std::sqrt(r2), h);
        sw += w;
        ss += w * ps[j];
        srho += w * prho[j];
        sg += w * prho[j] * g.dot(d);
      }
      StressT sb = StressT::Zero();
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
      if (pk[i] == kFreeSlipWall) {
        const Point nrm = pn[i];
        StressT refl = StressT::Identity();
        refl.template topLeftCorner<Dim, Dim>() -= Real(2) * nrm * nrm.transpose();
        sb = refl * sb * refl;
      }
      ps[i] = sb;
      const Real inv2 = Real(1) / (rb * rb);
      r.s = sb.template topLeftCorner<Dim, Dim>() * inv2;
      r.x = xb;
      r.v = pvg[i];
      r.m = pm[i];
      r.rho = rb;
      r.vol = pm[i] / rb;
      r.kind = pk[i];
      if constexpr (has_artificial_stress)
        pR[i] = detail::artificial_stress<Real, Dim>(sb.template topLeftCorner<Dim, Dim>(), as_eps, inv2);
      rec[i] = r;
    });

    // Pass 2: momentum of soil particles.
    Point* pa = Exec::ptr(accel_);
    Real* pmu = Exec::ptr(mu_max_);
    const Real alpha = params_.visc_alpha;
    const Real beta = params_.visc_beta;
    const Real c = c_;
    const Real eta2 = Real(0.01) * h * h;
    const Real as_n = params_.art_stress_n;
    const Real inv_wdx = Real(1) / Kernel::value(params_.dx, h);
    const Real rep = params_.wall_repulsion;
    const Real r0 = params_.wall_repulsion_range * params_.dx, r0sq = r0 * r0;
    Exec::for_each(n, SPHDEM_LAMBDA(int i) {
      (void)pR;
      (void)as_n;
      (void)inv_wdx;
      if (pk[i] != kSoil) {
        pa[i] = Point::Zero();
        pmu[i] = Real(0);
        return;
      }
      const Record ri = rec[i];
      const Point xi = ri.x;
      Point acc = Point::Zero();
      Real mu_max = 0;
      Tensor Ri = Tensor::Zero();
      if constexpr (has_artificial_stress) Ri = pR[i];
      for (Index k = off[i]; k < off[i + 1]; ++k) {
        const Record& rj = rec[nb[k]];
        const Point xij = xi - rj.x;
        const Real r2 = xij.squaredNorm();
        if (r2 >= supp2) continue;
        const Real r = std::sqrt(r2);
        const Point gw = xij * Kernel::grad_factor(r, h);
        Tensor T = ri.s + rj.s;
        const Real vx = (ri.v - rj.v).dot(xij);
        const Real mu = h * vx / (r2 + eta2);
        if (vx < Real(0)) {
          const Real pi_ij = (-alpha * c * mu + beta * mu * mu) / (Real(0.5) * (ri.rho + rj.rho));
          T.diagonal().array() -= pi_ij;
        }
        const Real amu = mu < Real(0) ? -mu : mu;
        mu_max = amu > mu_max ? amu : mu_max;
        if constexpr (has_artificial_stress) {
          const Real f = Kernel::value(r, h) * inv_wdx;
          T += (Ri + pR[nb[k]]) * std::pow(f, as_n);
        }
        acc.noalias() += rj.m * (T * gw);
        // Walls stop what the pressure pushes through them (squeezed or dilating soil).
        if (rj.kind != kSoil && r2 < r0sq && rep > Real(0)) {
          // Stiffened by the approach speed, so a fast particle stops as close as a slow one.
          const Real q2 = r0sq / r2;
          const Real approach = vx < Real(0) ? vx * vx / r2 : Real(0);
          acc += (rep * (c * c + Real(4) * approach) * (q2 * q2 - q2) / r2) * xij;
        }
      }
      pa[i] = acc + g;
      pmu[i] = mu_max;
    });
  }

  /// Stable step of the state just evaluated (after add_external).
  void update_stable_dt() {
    const Index n = size();
    const Point* pa = Exec::ptr(accel_);
    const Real* pmu = Exec::ptr(mu_max_);
    const int* pk = Exec::ptr(kind_);
    const Real cfl = params_.cfl, h = h_, c = c_;
    const Real inf = std::numeric_limits<Real>::max();
    const Real dt = Exec::reduce(n, inf, SPHDEM_LAMBDA(int i) {
      if (pk[i] != kSoil) return inf;
      return stable_time_step(cfl, h, pa[i].norm(), c, pmu[i]);
    }, exec::Min{});
    stable_dt_ = n_soil_ > 0 ? dt : initial_stable_dt();
  }

  /// v += dt a (with the gravity-loading damping), x += dt (v + XSPH correction).
  void kick_drift(Real dt) {
    const Index n = size();
    Point* px = Exec::ptr(x_);
    Point* pv = Exec::ptr(v_);
    Point* pvg = Exec::ptr(vg_);
    const int* pk = Exec::ptr(kind_);
    const Point* pa = Exec::ptr(accel_);
    const Point* pxs = nullptr;
    if constexpr (has_xsph) pxs = Exec::ptr(xsph_);
    const Real damp = params_.damping * std::sqrt(params_.material.young / (params_.density * h_ * h_));
    Exec::for_each(n, SPHDEM_LAMBDA(int i) {
      (void)pxs;
      (void)px;
      if (pk[i] != kSoil) return;
      Point a = pa[i];
      if (damp > Real(0)) a -= damp * pv[i];
      const Point vn = pv[i] + dt * a;
      pv[i] = vn;
      pvg[i] = vn;
      if constexpr (has_xsph) px[i] += dt * (vn + pxs[i]);
      else px[i] += dt * vn;
    });
  }

  /// Ghost velocities of the wall particles from the soil's current velocities.
  void wall_velocity() {
    ghost_dirty_ = false;
    const Index n = size();
    if (n == 0) return;
    const Point* px = Exec::ptr(x_);
    const Point* pv = Exec::ptr(v_);
    Point* pvg = Exec::ptr(vg_);
    const int* pk = Exec::ptr(kind_);
    const Point* pn = Exec::ptr(normal_);
    const Index* off = Exec::ptr(nbr_offset_);
    const Index* nb = Exec::ptr(nbr_);
    const Real h = h_, supp2 = support_ * support_;
    Exec::for_each(n, SPHDEM_LAMBDA(int i) {
      if (pk[i] == kSoil) {
        pvg[i] = pv[i];
        return;
      }
      const Point xb = px[i];
      Real sw = 0;
      Point sv = Point::Zero();
      for (Index k = off[i]; k < off[i + 1]; ++k) {
        const Index j = nb[k];
        const Real r2 = (xb - px[j]).squaredNorm();
        if (r2 >= supp2) continue;
        const Real w = Kernel::value(std::sqrt(r2), h);
        sw += w;
        sv += w * pv[j];
      }
      const Point vt = sw > Real(0) ? Point(sv / sw) : Point(Point::Zero());
      if (pk[i] == kFreeSlipWall) {
        const Point nrm = pn[i];
        pvg[i] = vt - Real(2) * vt.dot(nrm) * nrm;  // mirror: tangential kept, normal reversed
      } else {
        pvg[i] = -vt;  // zero velocity at the wall
      }
    });
  }

  /// Velocity gradient and continuity at the new state; Jaumann stress update
  /// and return mapping; XSPH correction for the next drift.
  void update_stress(Real dt) { update_stress(dt, NoGradientTerm{}); }
  template <class GradientTerm>
  void update_stress(Real dt, const GradientTerm& term_ref) {
    const GradientTerm term = term_ref;
    const Index n = size();
    if (n == 0) return;
    const Point* px = Exec::ptr(x_);
    const Point* pv = Exec::ptr(v_);
    const Point* pvg = Exec::ptr(vg_);
    Real* prho = Exec::ptr(rho_);
    StressT* ps = Exec::ptr(stress_);
    const int* pk = Exec::ptr(kind_);
    const Record* rec = Exec::ptr(rec_);
    const Index* off = Exec::ptr(nbr_offset_);
    const Index* nb = Exec::ptr(nbr_);
    Point* pxs = nullptr;
    if constexpr (has_xsph) pxs = Exec::ptr(xsph_);
    Real* pkap = nullptr;
    if constexpr (needs_plastic_strain) pkap = Exec::ptr(kappa_);
    const auto mat = params_.material;
    const Real K = bulk_modulus(mat), G = shear_modulus(mat);
    const Real dx = params_.dx;
    const Real rho0 = params_.density;
    const Real h = h_, supp2 = support_ * support_;
    const Real xsph_eps = params_.xsph_eps;
    const Real diff = Real(2) * params_.diffusion_delta * h_ * c_;
    Exec::for_each(n, SPHDEM_LAMBDA(int i) {
      (void)pxs;
      (void)pkap;
      (void)xsph_eps;
      (void)diff;
      if (pk[i] != kSoil) return;
      const Point xi = px[i];
      const Point vi = pv[i];
      const Real rhoi = rec[i].rho;  // rho at t_n: neighbours read rec, not rho
      Tensor L = Tensor::Zero();
      Tensor M = Tensor::Zero();  // kernel-gradient moment, option::GradientCorrection
      (void)M;
      Real drho = 0;
      Point xs = Point::Zero();
      for (Index k = off[i]; k < off[i + 1]; ++k) {
        const Index j = nb[k];
        const Point xij = xi - px[j];
        const Real r2 = xij.squaredNorm();
        if (r2 >= supp2) continue;
        const Real r = std::sqrt(r2);
        const Real fw = Kernel::grad_factor(r, h);
        const Point gw = xij * fw;
        const Record& rj = rec[j];
        const bool soil_j = rj.kind == kSoil;
        const Point vij = vi - pvg[j];  // soil: v; walls: the ghost velocity
        // Continuity with the wall's own (zero) velocity; the gradient with the ghost velocity.
        drho += rj.m * (soil_j ? vij : vi).dot(gw);
        L.noalias() -= rj.vol * vij * gw.transpose();
        if constexpr (has_gradient_correction) M.noalias() -= rj.vol * xij * gw.transpose();
        if constexpr (has_density_diffusion) {
          if (soil_j) drho += diff * (rj.rho - rhoi) * (-fw) * rj.vol;
        }
        if constexpr (has_xsph) {
          if (soil_j) xs -= (rj.m / (Real(0.5) * (rhoi + rj.rho)) * Kernel::value(r, h)) * vij;
        }
      }
      term(static_cast<Index>(i), xi, vi, L, drho);
      if constexpr (has_xsph) pxs[i] = xsph_eps * xs;
      prho[i] = rhoi + dt * drho;
      if constexpr (has_gradient_correction) detail::correct_gradient<Real, Dim>(L, M);
      // Jaumann rate: sigma_dot = W sigma - sigma W + 2 G D + (K - 2G/3) tr(D) I.
      const StressT L3 = embed3<Real, Dim>(L);
      const StressT D = Real(0.5) * (L3 + L3.transpose());
      const StressT W = Real(0.5) * (L3 - L3.transpose());
      const StressT s = ps[i];
      StressT rate = W * s - s * W + Real(2) * G * D;
      const Real vol = (K - Real(2) / Real(3) * G) * D.trace();
      rate(0, 0) += vol;
      rate(1, 1) += vol;
      rate(2, 2) += vol;
      StressT trial = s + dt * rate;
      Real kap = Real(0);
      if constexpr (needs_plastic_strain) kap = pkap[i];
      detail::return_map<Constitutive>(mat, trial, kap, dx, rho0 / prho[i]);
      if constexpr (needs_plastic_strain) pkap[i] = kap;
      ps[i] = trial;
    });
  }

  /// True once any particle has moved half the skin since the last neighbour build.
  bool moved_beyond_skin() const {
    const Index n = size();
    if (n == 0) return false;
    const Point* px = Exec::ptr(x_);
    const Point* pxb = Exec::ptr(x_build_);
    const Real moved = Exec::reduce(n, Real(0), SPHDEM_LAMBDA(int i) { return (px[i] - pxb[i]).squaredNorm(); },
                                    exec::Max{});
    const Real half_skin = Real(0.5) * params_.skin * support_;
    return moved >= half_skin * half_skin;
  }

  /// Rebuilds the grid and the neighbour lists (radius support (1 + skin)) when due.
  /// Soil particles list every particle in range, walls only soil particles.
  void prepare_neighbours() {
    if (!rebuild_) return;
    rebuild_ = false;
    ++rebuilds_;
    const Index n = size();
    const Real radius = support_ * (Real(1) + params_.skin);
    grid_.build(x_, radius);
    x_build_ = x_;
    nbr_count_.resize(n);
    if (n == 0) {
      nbr_offset_.assign(1, 0);
      return;
    }
    const auto grid = grid_.view();
    const Point* px = Exec::ptr(x_);
    const int* pk = Exec::ptr(kind_);
    Index* cnt = Exec::ptr(nbr_count_);
    const Real r2max = radius * radius;
    Exec::for_each(n, SPHDEM_LAMBDA(int i) {
      const Point xi = px[i];
      const bool wall = pk[i] != kSoil;
      Index c = 0;
      grid.for_each_candidate(xi, [&](Index j) {
        if (j == i || (wall && pk[j] != kSoil)) return;
        if ((xi - px[j]).squaredNorm() < r2max) ++c;
      });
      cnt[i] = c;
    });
    nbr_offset_.resize(n + 1);
    Exec::exclusive_scan(nbr_count_, nbr_offset_, Index(0));
    // exclusive_scan sizes the output to n: append the total.
    const Index total = Exec::reduce(n, Index(0), SPHDEM_LAMBDA(int i) { return cnt[i]; }, exec::Plus{});
    nbr_offset_.resize(n + 1);
    {
      Index* po = Exec::ptr(nbr_offset_);
      const Index last = total;
      const Index at = n;
      Exec::for_each(1, SPHDEM_LAMBDA(int) { po[at] = last; });
    }
    nbr_.resize(total);
    Index* nbp = Exec::ptr(nbr_);
    const Index* po = Exec::ptr(nbr_offset_);
    Exec::for_each(n, SPHDEM_LAMBDA(int i) {
      const Point xi = px[i];
      const bool wall = pk[i] != kSoil;
      Index k = po[i];
      grid.for_each_candidate(xi, [&](Index j) {
        if (j == i || (wall && pk[j] != kSoil)) return;
        if ((xi - px[j]).squaredNorm() < r2max) nbp[k++] = j;
      });
    });
  }

 private:
  template <class NormalOf>
  void add_wall_impl(const std::vector<Point>& pts, ParticleKind kind, NormalOf&& normal_of) {
    if (kind != kNoSlipWall && kind != kFreeSlipWall)
      throw std::invalid_argument("SoilSolver::add_wall: kind must be kNoSlipWall or kFreeSlipWall, got " +
                                  std::to_string(static_cast<int>(kind)));
    std::vector<Point> n(pts.size());
    for (std::size_t i = 0; i < n.size(); ++i) {
      const Point ni = normal_of(i);
      const Real len = ni.norm();
      if (kind == kFreeSlipWall && !(len > Real(0)))
        throw std::invalid_argument("SoilSolver::add_wall: a free-slip wall needs a nonzero normal (point " +
                                    std::to_string(i) + ")");
      n[i] = len > Real(0) ? Point(ni / len) : Point(Point::Zero());
    }
    append(pts, kind, n);
  }

  static std::string num(double v) {
    std::ostringstream os;
    os.precision(6);
    os << v;
    return os.str();
  }

  Real initial_stable_dt() const {
    Real gm = 0;
    for (int d = 0; d < Dim; ++d) gm += params_.gravity[d] * params_.gravity[d];
    return stable_time_step(params_.cfl, h_, std::sqrt(gm), c_, Real(0));
  }

  void check_dt(Real dt, const char* where) const {
    if (!(dt > Real(0)) || !std::isfinite(static_cast<double>(dt)))
      throw std::invalid_argument(std::string("SoilSolver::") + where + ": dt must be positive and finite, got " + num(dt));
    if (dt > stable_dt_ * (Real(1) + Real(1e-6)))
      throw std::invalid_argument(std::string("SoilSolver::") + where + ": dt = " + num(dt) +
                                  " s is above the stable limit " + num(stable_dt_) +
                                  " s (cfl " + num(params_.cfl) + ", P-wave speed " + num(c_) + " m/s, h " +
                                  num(h_) + " m)");
  }

  void append(const std::vector<Point>& pts, ParticleKind kind, const std::vector<Point>& normals) {
    for (std::size_t i = 0; i < pts.size(); ++i)
      for (int d = 0; d < Dim; ++d)
        if (!std::isfinite(static_cast<double>(pts[i][d])))
          throw std::invalid_argument("SoilSolver: particle position " + std::to_string(i) + " is not finite");
    auto hx = Exec::to_host(x_);
    auto hv = Exec::to_host(v_);
    auto hrho = Exec::to_host(rho_);
    auto hm = Exec::to_host(mass_);
    auto hs = Exec::to_host(stress_);
    auto hk = Exec::to_host(kind_);
    auto hn = Exec::to_host(normal_);
    const Real m = params_.density * std::pow(params_.dx, Real(Dim));
    for (std::size_t i = 0; i < pts.size(); ++i) {
      hx.push_back(pts[i]);
      hv.push_back(Point::Zero());
      hrho.push_back(params_.density);
      hm.push_back(m);
      hs.push_back(StressT::Zero());
      hk.push_back(kind);
      hn.push_back(normals[i]);
    }
    Exec::from_host(x_, hx);
    Exec::from_host(v_, hv);
    Exec::from_host(rho_, hrho);
    Exec::from_host(mass_, hm);
    Exec::from_host(stress_, hs);
    Exec::from_host(kind_, hk);
    Exec::from_host(normal_, hn);
    if constexpr (needs_plastic_strain) {
      auto hkap = Exec::to_host(kappa_);
      hkap.resize(hx.size(), Real(0));
      Exec::from_host(kappa_, hkap);
    }
    if (kind == kSoil) n_soil_ += static_cast<Index>(pts.size());
    const std::size_t n = hx.size();
    accel_.resize(n);
    vg_.resize(n);
    mu_max_.resize(n);
    rec_.resize(n);
    if constexpr (has_xsph) {
      xsph_.resize(n);
      Exec::fill(xsph_, Point(Point::Zero()));
    }
    if constexpr (has_artificial_stress) art_.resize(n);
    Exec::fill(accel_, Point(Point::Zero()));
    Exec::fill(vg_, Point(Point::Zero()));
    Exec::fill(mu_max_, Real(0));
    rebuild_ = true;
    ghost_dirty_ = true;
  }

  Params params_;
  Real h_ = 0, support_ = 0, c_ = 0;
  Real stable_dt_ = 0, dt_ = 0, time_ = 0;
  long steps_ = 0, rebuilds_ = 0;
  Index n_soil_ = 0;
  bool rebuild_ = true;
  bool ghost_dirty_ = true;

  vector<Point> x_, v_, accel_, normal_, x_build_;
  vector<Point> vg_;  ///< velocity seen by the gradient: soil v, walls the ghost velocity
  vector<Real> rho_, mass_, mu_max_;
  vector<StressT> stress_;
  vector<int> kind_;
  vector<Record> rec_;
  vector<Index> nbr_count_, nbr_offset_, nbr_;
  std::conditional_t<needs_plastic_strain, vector<Real>, detail::Empty> kappa_;
  std::conditional_t<has_xsph, vector<Point>, detail::Empty> xsph_;
  std::conditional_t<has_artificial_stress, vector<Tensor>, detail::Empty> art_;
  Grid grid_;
};

}  // namespace sphdem::soil
