#pragma once
/// \file
/// \brief SoilSolver: total-stress SPH for elastoplastic soil (Bui et al. 2008 form).
///
/// Equations, signs, boundary treatment and the time integrator:
/// docs/theory/soil.md. Stress is tension positive. The solver composes the per-pair terms
/// of sph/terms/ in the passes of soil/passes.hpp, run by neighbor::sweep; the constitutive
/// model (soil/constitutive_concept.hpp) owns the stress update.
#include <cmath>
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
#include "sphdem/neighbor/neighbor_list.hpp"
#include "sphdem/neighbor/pair_sweep.hpp"
#include "sphdem/soil/boundary.hpp"
#include "sphdem/soil/constitutive_concept.hpp"
#include "sphdem/soil/energy_budget.hpp"
#include "sphdem/soil/options.hpp"
#include "sphdem/soil/params.hpp"
#include "sphdem/soil/particles.hpp"
#include "sphdem/soil/restore_check.hpp"
#include "sphdem/soil/passes.hpp"
#include "sphdem/soil/stage_timer.hpp"
#include "sphdem/soil/stress.hpp"
#include "sphdem/soil/time_step.hpp"
// The built-in models, for code that includes only the solver (it names none of them).
#include "sphdem/soil/drucker_prager.hpp"
#include "sphdem/soil/linear_elastic.hpp"

namespace sphdem::soil {

/// \brief Elastoplastic soil by SPH: continuity, momentum with the full stress
/// tensor, and the constitutive model's stress update.
///
/// \tparam Kernel a kernel policy, e.g. kernel::WendlandC2<Dim, Real>.
/// \tparam Constitutive a constitutive model (soil/constitutive_concept.hpp), e.g.
///         LinearElastic, DruckerPrager<softening::...>.
/// \tparam Exec a backend: exec::Serial, exec::Tbb, exec::Thrust, exec::Cuda.
/// \tparam Dim 2 (plane strain, sigma_zz tracked) or 3.
/// \tparam Options any of option::ArtificialStress, option::Xsph, option::DensityDiffusion,
///         option::GradientCorrection, option::CellSweep (no stored neighbour lists),
///         option::RecordOnTheFly (no stored momentum records), or a user momentum term
///         (soil/options.hpp).
///
/// Particles are soil (integrated) or fixed walls (ParticleKind). One step is two
/// neighbor sweeps (symplectic Euler, docs/theory/soil.md): momentum at t_n ->
/// accel(), then `add_external(*this)` may add to accel(), then v += dt a,
/// x += dt v, and the velocity gradient at the new state gives rho and, through
/// Constitutive::update, sigma (and kappa).
template <class Kernel, class Constitutive, class Exec, class Real, int Dim, class... Options>
class SoilSolver {
  static_assert(Dim == 2 || Dim == 3, "SoilSolver: Dim must be 2 (plane strain) or 3");
  static_assert(std::is_floating_point_v<Real>, "SoilSolver: Real must be float or double");
  static_assert(is_constitutive_model<Constitutive, Real>, "SoilSolver: Constitutive is not a constitutive model");
  static_assert(kernel::KernelCheck<Kernel, Real, Dim>::value, "SoilSolver: Kernel is not a kernel policy (see the requirement above)");
  static_assert(exec::BackendCheck<Exec>::value, "SoilSolver: Exec is not a backend (see the requirement above)");
  static_assert((option::detail::is_option<Options> && ...),
                "SoilSolver: every Option must be soil::option::ArtificialStress, Xsph, DensityDiffusion, "
                "GradientCorrection, CellSweep, RecordOnTheFly or a type with `static constexpr bool momentum_term = true`");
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
  using Record = sph::terms::Record<Real, Dim>;

  static constexpr bool has_artificial_stress = option::detail::contains<option::ArtificialStress, Options...>;
  static constexpr bool has_xsph = option::detail::contains<option::Xsph, Options...>;
  static constexpr bool has_density_diffusion = option::detail::contains<option::DensityDiffusion, Options...>;
  static constexpr bool has_gradient_correction = option::detail::contains<option::GradientCorrection, Options...>;
  static constexpr bool has_cell_sweep = option::detail::contains<option::CellSweep, Options...>;
  static constexpr bool stores_records = !option::detail::contains<option::RecordOnTheFly, Options...>;
  static constexpr bool needs_plastic_strain = Constitutive::needs_plastic_strain;

  explicit SoilSolver(const Params& p) : params_(p) {
    Constitutive::validate(params_.material);
    detail::validate_soil_params(p);
    derive_from_params();
    stable_dt_ = initial_stable_dt();
  }

  // ---- particles -------------------------------------------------------
  /// Adds soil particles at rest, mass rho0 dx^Dim, zero stress.
  void add_soil(const std::vector<Point>& pts) { append(pts, kSoil, std::vector<Point>(pts.size(), Point::Zero())); }

  /// Adds fixed wall particles of one kind; `normal` points from the wall into the soil.
  void add_wall(const std::vector<Point>& pts, ParticleKind kind, const Point& normal) {
    add_wall_impl(pts, kind, [&](std::size_t) { return normal; });
  }
  void add_wall(const std::vector<Point>& pts, ParticleKind kind, const std::vector<Point>& normals) {
    if (normals.size() != pts.size()) throw std::invalid_argument("SoilSolver::add_wall: one normal per point needed");
    add_wall_impl(pts, kind, [&](std::size_t i) { return normals[i]; });
  }

  // ---- state (backend vectors, mutable: the coupled solver works on them) --
  vector<Point>& x() { return pt_.x; }
  vector<Point>& v() { return pt_.v; }
  vector<Real>& rho() { return pt_.rho; }
  vector<Real>& mass() { return pt_.mass; }
  vector<StressT>& stress() { return pt_.stress; }
  vector<Point>& accel() { return pt_.accel; }
  vector<int>& kind() { return pt_.kind; }
  vector<Point>& normal() { return pt_.normal; }
  const vector<Point>& x() const { return pt_.x; }
  const vector<Point>& v() const { return pt_.v; }
  const vector<Real>& rho() const { return pt_.rho; }
  const vector<Real>& mass() const { return pt_.mass; }
  const vector<StressT>& stress() const { return pt_.stress; }
  const vector<Point>& accel() const { return pt_.accel; }
  const vector<int>& kind() const { return pt_.kind; }
  /// Equivalent plastic shear strain kappa; exists only when the model needs it.
  template <class C = Constitutive, std::enable_if_t<C::needs_plastic_strain, int> = 0>
  vector<Real>& kappa() { return pt_.kappa; }
  template <class C = Constitutive, std::enable_if_t<C::needs_plastic_strain, int> = 0>
  const vector<Real>& kappa() const { return pt_.kappa; }
  /// kappa on the host (zeros for a model without plastic strain).
  std::vector<Real> kappa_host() const { return pt_.kappa_host(); }

  Index size() const { return static_cast<Index>(pt_.x.size()); }
  Index soil_count() const { return n_soil_; }
  Real h() const { return h_; }
  Real dx() const { return params_.dx; }
  Real support() const { return support_; }
  /// Constitutive::wave_speed (the P-wave speed of the elastic models): time step, viscosity.
  Real wave_speed() const { return c_; }
  Real time() const { return time_; }
  long steps() const { return steps_; }
  /// Neighbor-list rebuilds so far (one per skin/2 of motion).
  long rebuilds() const { return rebuilds_; }
  void set_time(Real t) { time_ = t; }
  Params& params() { return params_; }
  const Params& params() const { return params_; }
  /// The cell grid of the last rate evaluation: cell edge = support (1 + skin),
  /// built on positions that have since moved by less than skin * support / 2, so
  /// a query of radius <= support from a current position finds every neighbor.
  const Grid& grid() const { return grid_; }
  Grid& grid() { return grid_; }
  /// Rebuilds the grid now (e.g. after moving particles from outside).
  void invalidate_grid() { rebuild_ = ghost_dirty_ = true; }
  /// The neighbour lists and the energy budget's work arrays (read by analysis/memory.hpp).
  const neighbor::NeighborList<Exec, Real, Dim>& neighbor_list() const { return neighbors_; }
  const detail::EnergyBudget<Exec, Real, Dim>& energy_budget() const { return energy_; }

  // ---- checkpoint ---------------------------------------------------------
  /// Saves (Ar::saving) or restores every field a step carries to the next (io/checkpoint.hpp's
  /// CheckpointWriter / CheckpointReader). Restore after building the same scene: sizes must
  /// match. The neighbour list is not saved: it is rebuilt from the positions of its last
  /// build, as the run built it, so the sweeps' order (and the sums) stay bit-identical.
  template <class Ar>
  void checkpoint(Ar& ar, const std::string& p = "soil") {
    pt_.checkpoint(ar, p);
    ar.value(p + ".params", params_);
    ar.value(p + ".stable_dt", stable_dt_);
    ar.value(p + ".dt", dt_);
    ar.value(p + ".time", time_);
    ar.value(p + ".steps", steps_);
    ar.value(p + ".rebuilds", rebuilds_);
    ar.value(p + ".n_soil", n_soil_);
    ar.value(p + ".rebuild", rebuild_);
    ar.value(p + ".ghost_dirty", ghost_dirty_);
    energy_.checkpoint(ar, p, pt_.x.size());
    if constexpr (!Ar::saving) {
      const std::string where = "checkpoint " + ar.path() + ": '" + p + ".";
      detail::check_restored_run<Constitutive>(where, params_, stable_dt_, dt_, time_, n_soil_, Exec::to_host(pt_.kind),
                                               rebuild_, pt_.x_build.size());
      derive_from_params();
      if (!rebuild_ && size() > 0) try {
          build_lists(pt_.x_build);
        } catch (const std::invalid_argument& e) {
          throw std::invalid_argument(where + "x_build' gives no neighbour list: " + e.what());
        }
    }
  }
  // ---- energy budget (docs/theory/energy.md) ----------------------------
  /// Starts (or stops) accumulating the energy channels; off by default, at no cost then.
  void enable_energy(bool on = true) { energy_.enable(on, pt_.x.size()); }
  bool energy_enabled() const { return energy_.on(); }
  /// The channels accumulated since enable_energy() (plain doubles: a checkpoint may set them).
  const SoilEnergyChannels& energy_channels() const { return energy_.channels(); }
  SoilEnergyChannels& energy_channels() { return energy_.channels(); }
  /// Kinetic, potential and elastic energy of the soil now (device reductions).
  SoilEnergyState energy_state() const {
    const auto s = detail::energy_state<Exec, Constitutive, Real, Dim>(
        size(), Exec::ptr(pt_.kind), Exec::ptr(pt_.mass), Exec::ptr(pt_.rho), Exec::ptr(pt_.x), Exec::ptr(pt_.v),
        Exec::ptr(pt_.stress), params_.material, gravity());
    return {s.a, s.b, s.c};
  }
  /// Fastest soil particle now [m/s].
  Real max_speed() const { return detail::max_speed<Exec, Real, Dim>(size(), Exec::ptr(pt_.kind), Exec::ptr(pt_.v)); }

  // ---- time stepping ----------------------------------------------------
  /// Stable time step from the last rate evaluation (initially from gravity and
  /// the P-wave speed): cfl * min(sqrt(h/|a|), h / (c_p + mu_max)).
  Real stable_dt() const { return stable_dt_; }

  /// Sets the time step of step(); refused above stable_dt().
  void set_dt(Real dt) { check_dt(dt, "set_dt"); dt_ = dt; }
  Real dt() const { return dt_; }

  void step() { step(dt_); }
  void step(Real dt) { step(dt, [](SoilSolver&) {}); }

  /// One step (docs/theory/soil.md, "Time integration"):
  /// 1. wall stress from the soil, momentum -> accel() (gravity included);
  /// 2. `add_external(*this)` may add to accel();
  /// 3. v += dt a, x += dt v (soil particles);
  /// 4. wall ghost velocities, then velocity gradient at the new state ->
  ///    rho and sigma (Constitutive::update).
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
    NoStageTimer none;
    step(dt, add_external, term, none);
  }

  /// The same step, observed by `timer` (soil/stage_timer.hpp): `timer.enter(stage)` where each
  /// stage begins, `timer.leave()` at the end. The sums and their order do not change.
  template <class AddExternal, class GradientTerm, class Timer>
  void step(Real dt, AddExternal&& add_external, const GradientTerm& term, Timer& timer) {
    check_dt(dt, "step");
    compute_rates(timer);
    const bool energy = energy_.on();
    if (energy) timer.enter(Stage::energy);
    energy_.keep_internal(pt_.accel);
    timer.enter(Stage::external);
    add_external(*this);
    timer.enter(Stage::time_step);
    update_stable_dt();
    if (energy) timer.enter(Stage::energy);
    add_momentum_work(dt);
    timer.enter(Stage::kick_drift);
    kick_drift(dt);
    timer.enter(Stage::skin_check);
    if (moved_beyond_skin()) rebuild_ = true;
    if (rebuild_) timer.enter(Stage::neighbors);
    prepare_neighbors();
    timer.enter(Stage::wall_velocity);
    wall_velocity();
    timer.enter(Stage::stress);
    update_stress(dt, term);
    if (energy) timer.enter(Stage::energy);
    energy_.add_stress_work(size(), Exec::ptr(pt_.kind));
    timer.leave();
    time_ += dt;
    ++steps_;
  }

 private:
  using Records = detail::RecordSource<Real, Dim, stores_records>;
  using ListPairs = neighbor::ListPairs<Kernel, Real, Dim>;
  using CellPairs = neighbor::CellPairs<Kernel, Real, Dim, detail::SoilListFilter>;
  Real list_radius() const { return support_ * (Real(1) + params_.skin); }
  auto pairs() const {
    if constexpr (has_cell_sweep) {
      const Real r = list_radius();
      return CellPairs{grid_.view(), Exec::ptr(pt_.x), Exec::ptr(pt_.x_build), h_, support_ * support_, r * r,
                       detail::SoilListFilter{Exec::ptr(pt_.kind)}};
    } else {
      return ListPairs{neighbors_.view(), Exec::ptr(pt_.x), h_, support_ * support_};
    }
  }
  /// Loop order of the sweeps: the grid's cell order.
  const Index* order() const { return Exec::ptr(grid_.sorted_ids()); }
  template <class Pass>
  void sweep(const Pass& pass) const {
    neighbor::sweep<Exec>(size(), order(), pairs(), pass);
  }

  /// Walls' stress and density from the soil, neighbor records, momentum sweep -> accel().
  template <class Timer>
  void compute_rates(Timer& timer) {
    if (rebuild_) timer.enter(Stage::neighbors);
    prepare_neighbors();
    if (ghost_dirty_) {
      timer.enter(Stage::wall_velocity);
      wall_velocity();
    }
    if (size() == 0) return;
    timer.enter(Stage::records);
    const Point g = gravity();
    Tensor* pR = pt_.art_ptr();
    pt_.keep_wall_traction(params_.consistent_walls);  // params() may have switched them
    Point* tw = pt_.tw_ptr();
    sweep(detail::RecordPass<Real, Dim, has_artificial_stress, Records>{
        Exec::ptr(pt_.x), Exec::ptr(pt_.v), Exec::ptr(pt_.vg), Exec::ptr(pt_.normal), Exec::ptr(pt_.rho),
        Exec::ptr(pt_.mass), Exec::ptr(pt_.kind), Exec::ptr(pt_.stress), pt_.records(), pR, tw, g,
        params_.density, params_.art_stress_eps});
    timer.enter(Stage::momentum);
    using Visc = sph::terms::MonaghanViscosity;
    const Real r0 = params_.wall_repulsion_range * params_.dx;
    with_budget([&](auto track) {
      sweep(detail::MomentumPass<Real, Dim, Records, has_artificial_stress, decltype(track)::value, Options...>{
          Exec::ptr(pt_.x), pt_.records(), Exec::ptr(pt_.kind), pR, Exec::ptr(pt_.accel), Exec::ptr(pt_.mu_max),
          g, Visc::make(params_.visc_alpha, params_.visc_beta, c_, h_),
          {params_.art_stress_eps, params_.art_stress_n, Real(1) / Kernel::value(params_.dx, h_)},
          {params_.wall_repulsion, r0 * r0, c_}, energy_.split(), tw});
    });
  }

  /// `run(track)` with track = std::true_type while the energy budget is on, else
  /// std::false_type: the sweeps' Track, chosen once per sweep.
  template <class Run>
  void with_budget(Run&& run) {
    if (energy_.on()) run(std::true_type{});
    else run(std::false_type{});
  }

  Point gravity() const {
    Point g;
    for (int d = 0; d < Dim; ++d) g[d] = params_.gravity[d];
    return g;
  }
  Real damping_rate() const {
    const Real modulus = Constitutive::reference_modulus(params_.material);
    return params_.damping * std::sqrt(modulus / (params_.density * h_ * h_));
  }

  /// Each momentum term's work over the coming kick (when the budget is on).
  void add_momentum_work(Real dt) {
    energy_.add_momentum_work(size(), Exec::ptr(pt_.kind), Exec::ptr(pt_.mass), Exec::ptr(pt_.v), Exec::ptr(pt_.accel),
                              pt_.xsph_ptr(), gravity(), dt, damping_rate());
  }

  /// Stable step of the state just evaluated (after add_external).
  void update_stable_dt() {
    const Real dt = detail::min_stable_dt<Exec, Real, Dim>(size(), Exec::ptr(pt_.accel), Exec::ptr(pt_.mu_max),
                                                           Exec::ptr(pt_.kind), params_.cfl, h_, c_);
    stable_dt_ = n_soil_ > 0 ? dt : initial_stable_dt();
  }

  /// v += dt a (with the gravity-loading damping), x += dt (v + XSPH correction).
  void kick_drift(Real dt) {
    const Point* pxs = pt_.xsph_ptr();
    neighbor::for_each_particle<Exec>(
        size(), detail::KickDrift<Real, Dim, has_xsph>{Exec::ptr(pt_.x), Exec::ptr(pt_.v), Exec::ptr(pt_.vg),
                                                       Exec::ptr(pt_.kind), Exec::ptr(pt_.accel), pxs, dt,
                                                       damping_rate()});
  }

  /// Ghost velocities of the wall particles from the soil's current velocities.
  void wall_velocity() {
    ghost_dirty_ = false;
    sweep(detail::WallVelocityPass<Real, Dim>{Exec::ptr(pt_.v), Exec::ptr(pt_.normal), Exec::ptr(pt_.vg),
                                              Exec::ptr(pt_.kind), Exec::ptr(pt_.x)});
  }

  /// Velocity gradient and continuity at the new state; constitutive update; XSPH for the next drift.
  template <class GradientTerm>
  void update_stress(Real dt, const GradientTerm& term) {
    with_budget([&](auto track) {
      using Pass = detail::StressPass<Constitutive, Real, Dim, Records, GradientTerm, has_xsph, has_density_diffusion,
                                      has_gradient_correction, decltype(track)::value>;
      sweep(Pass{Exec::ptr(pt_.x), Exec::ptr(pt_.v), Exec::ptr(pt_.vg), pt_.records(), Exec::ptr(pt_.kind),
                 Exec::ptr(pt_.rho), Exec::ptr(pt_.stress), pt_.kappa_ptr(), pt_.xsph_ptr(), params_.material, term,
                 {Real(2) * params_.diffusion_delta * h_ * c_}, params_.xsph_eps, params_.dx, params_.density, dt,
                 energy_.work()});
    });
  }

  /// True once any particle has moved half the skin since the last neighbor build.
  bool moved_beyond_skin() const {
    const Real moved = detail::max_moved2<Exec, Real, Dim>(size(), Exec::ptr(pt_.x), Exec::ptr(pt_.x_build));
    const Real half_skin = Real(0.5) * params_.skin * support_;
    return size() > 0 && moved >= half_skin * half_skin;
  }

  /// Rebuilds the grid and the neighbor lists (radius support (1 + skin)) when due.
  /// Soil particles list every particle in range, walls only soil particles (CellSweep: the
  /// sweeps apply the same filter on the grid).
  void prepare_neighbors() {
    if (!rebuild_) return;
    rebuild_ = false;
    ++rebuilds_;
    build_lists(pt_.x);
    pt_.x_build = pt_.x;
  }
  /// The grid, and the lists unless the sweeps walk the grid (option::CellSweep).
  void build_lists(const vector<Point>& at) {
    const Real radius = list_radius();
    grid_.build(at, radius);
    if constexpr (!has_cell_sweep)
      neighbors_.build(grid_.view(), at, radius, detail::SoilListFilter{Exec::ptr(pt_.kind)});
  }

  template <class NormalOf>
  void add_wall_impl(const std::vector<Point>& pts, ParticleKind kind, NormalOf&& normal_of) {
    append(pts, kind, detail::wall_normals<Point>(pts.size(), kind, normal_of));
  }

  /// What the parameters set (the constructor and a restore).
  void derive_from_params() {
    h_ = params_.h_over_dx * params_.dx;
    support_ = Kernel::support * h_;
    c_ = Constitutive::wave_speed(params_.material, params_.density);
  }

  Real initial_stable_dt() const {
    Real gm = 0;
    for (int d = 0; d < Dim; ++d) gm += params_.gravity[d] * params_.gravity[d];
    return stable_time_step(params_.cfl, h_, std::sqrt(gm), c_, Real(0));
  }

  void check_dt(Real dt, const char* where) const {
    detail::check_time_step(dt, stable_dt_, params_.cfl, c_, h_, where);
  }

  /// Adds particles (the storage checks the positions); the grid and ghosts are rebuilt.
  void append(const std::vector<Point>& pts, ParticleKind kind, const std::vector<Point>& normals) {
    pt_.append(pts, kind, normals, params_.density, params_.density * std::pow(params_.dx, Real(Dim)));
    pt_.keep_wall_traction(params_.consistent_walls);
    if (kind == kSoil) n_soil_ += static_cast<Index>(pts.size());
    energy_.follow_size(pt_.size());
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

  /// The particles' fields, work arrays and optional fields (soil/particles.hpp).
  detail::SoilParticles<Exec, Real, Dim, needs_plastic_strain, has_xsph, has_artificial_stress, stores_records> pt_;
  neighbor::NeighborList<Exec, Real, Dim> neighbors_;
  Grid grid_;
  detail::EnergyBudget<Exec, Real, Dim> energy_;
};

}  // namespace sphdem::soil
