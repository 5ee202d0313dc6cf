#pragma once
/// \file
/// \brief sphdem::Solver: the soil solver, the rigid-body system and their coupling as one type.
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "sphdem/coupling/stress_coupling.hpp"
#include "sphdem/dem/contact_input.hpp"
#include "sphdem/dem/contact_law_concept.hpp"
#include "sphdem/dem/no_contact.hpp"
#include "sphdem/dem/rigid_body_system.hpp"
#include "sphdem/exec/ops.hpp"
#include "sphdem/soil/solver.hpp"

namespace sphdem {

namespace detail {
/// Stands in for the DEM arrays and the coupling when the contact policy is NoContact.
struct NoDem {};
}  // namespace detail

/// \brief Soil (SPH) + rigid bodies (DEM) + stress coupling.
///
/// One step(dt): the soil step, inside which the coupling sets the DEM particles' soil forces
/// and adds their reaction to the soil; then `dem_substeps()` DEM sub-steps of dt / n with the
/// soil forces held (n = ceil(dt / dem_dt), 1 when dem_dt is unset).
/// With Contact = dem::NoContact there are no DEM arrays, no coupling and no DEM sweep: step()
/// is the soil step (see benchmarks/dem).
/// \tparam Contact dem::HertzMindlin<...>, dem::LinearSpringDashpot<...> or dem::NoContact.
template <class Kernel, class Constitutive, class Contact, class Exec, class Real, int Dim, class... SoilOptions>
class Solver {
  static_assert(dem::ContactLawCheck<Contact, Real>::value, "sphdem::Solver: Contact is not a contact law (see the requirement above)");
 public:
  using Soil = soil::SoilSolver<Kernel, Constitutive, Exec, Real, Dim, SoilOptions...>;
  static constexpr bool has_dem = Contact::enabled;
  static_assert(!has_dem || Dim == 3, "sphdem::Solver: rigid bodies are 3D; use Dim = 3 or dem::NoContact");
  using Dem = std::conditional_t<has_dem, dem::RigidBodySystem<Contact, Exec, Real>, detail::NoDem>;
  using Coupling = std::conditional_t<has_dem, coupling::StressCoupling<Kernel, Exec, Real>, detail::NoDem>;
  using real_type = Real;
  using exec_type = Exec;
  using contact_type = Contact;
  static constexpr int dim = Dim;

  using ContactParams = typename Contact::template Params<Real>;

  /// The contact law's default parameters (`Contact::make_params<Real>()`).
  explicit Solver(const typename Soil::Params& soil_params)
      : Solver(soil_params, Contact::template make_params<Real>()) {}
  Solver(const typename Soil::Params& soil_params, const ContactParams& contact)
      : soil_(soil_params), dem_(make_dem(contact)) {
    if constexpr (has_dem) {
      Eigen::Vector3d g;
      for (int d = 0; d < 3; ++d) g[d] = static_cast<double>(soil_params.gravity[d]);
      dem_.set_gravity(g);
    }
  }

  Soil& soil() { return soil_; }
  const Soil& soil() const { return soil_; }
  template <bool D = has_dem, std::enable_if_t<D, int> = 0>
  Dem& dem() { return dem_; }
  template <bool D = has_dem, std::enable_if_t<D, int> = 0>
  Coupling& coupling() { return coupling_; }

  /// DEM sub-step size; 0 (default) runs one DEM step per soil step.
  void set_dem_dt(Real dt) {
    if (!(dt >= Real(0))) throw std::invalid_argument("Solver::set_dem_dt: dt must be >= 0");
    dem_dt_ = dt;
  }
  Real dem_dt() const { return dem_dt_; }
  /// Number of DEM sub-steps a soil step of dt takes.
  int dem_substeps(Real dt) const {
    if (!(dem_dt_ > Real(0))) return 1;
    return static_cast<int>(std::ceil(static_cast<double>(dt / dem_dt_) * (1 - 1e-12)));
  }

  Real stable_dt() const { return soil_.stable_dt(); }
  Real time() const { return soil_.time(); }
  long steps() const { return soil_.steps(); }

  void step(Real dt) {
    step(dt, NoDemObserver{});
  }

  /// One step; `on_dem_step(dem())` runs after every DEM sub-step (e.g. an ImpactRecorder's
  /// sample, or a peak-force probe). Not called without DEM. Without an observer the sub-steps
  /// run speculatively (dem::RigidBodySystem::run_substeps: the host waits for the card once a
  /// step, not once a sub-step); an observer sees every sub-step as it happens, so with one they
  /// run one by one.
  template <class OnDemStep>
  void step(Real dt, OnDemStep&& on_dem_step) {
    soil::NoStageTimer none;
    step(dt, on_dem_step, none);
  }

  /// The same step observed by `timer` (soil/stage_timer.hpp): the soil's stages, then
  /// Stage::dem for the DEM sub-steps and Stage::energy for the coupling work's sum.
  template <class OnDemStep, class Timer>
  void step(Real dt, OnDemStep&& on_dem_step, Timer& timer) {
    if constexpr (has_dem) {
      auto& dem = dem_;
      auto& cpl = coupling_;
      SoilStages<Timer> soil_stages{timer};
      soil_.step(dt, [&dem, &cpl](Soil& s) { cpl.apply(s, dem); }, cpl.gradient_term(), soil_stages);
      timer.enter(soil::Stage::dem);
      const int n = dem_substeps(dt);
      // The coupling's work on the bodies over the step, the trapezoid of every sub-step with
      // the force held (docs/theory/energy.md): dt / n * sum_k F_k . (v_k^0 / 2 + v_k^1 + ...
      // + v_k^n / 2), the weighted velocities summed on the device as the sub-steps go.
      constexpr bool observed = !std::is_same_v<std::decay_t<OnDemStep>, NoDemObserver>;
      dem_.run_substeps(dt, n, [&](int k) {
        if (energy_on_) add_weighted_velocity(k == 0 || k == n ? 0.5 : 1.0, k == 0);
        if constexpr (observed)
          if (k > 0) on_dem_step(dem_);
      }, !observed);
      if (energy_on_) {
        timer.enter(soil::Stage::energy);
        coupling_work_bodies_ += held_force_dot_weighted_velocity() * double(dt) / n;
      }
      timer.leave();
    } else {
      (void)on_dem_step;
      soil_.step(dt, [](Soil&) {}, typename Soil::NoGradientTerm{}, timer);
    }
  }

  /// The observer of a step that has none.
  struct NoDemObserver {
    template <class D>
    void operator()(D&) const {}
  };

  /// Saves or restores the soil, the bodies and the DEM sub-step (io/checkpoint.hpp). The
  /// coupling carries nothing from one step to the next (its grid and stresses are rebuilt in
  /// every apply()).
  template <class Ar>
  void checkpoint(Ar& ar) {
    soil_.checkpoint(ar, "soil");
    if constexpr (has_dem) dem_.checkpoint(ar, "dem");
    ar.value("coupled.dem_dt", dem_dt_);
    ar.value("coupled.energy_on", energy_on_);
    ar.value("coupled.coupling_work_bodies", coupling_work_bodies_);
  }

  /// Starts the energy budget of the soil and of the coupling's work on the bodies.
  void enable_energy(bool on = true) {
    soil_.enable_energy(on);
    energy_on_ = on;
  }
  bool energy_enabled() const { return energy_on_; }
  /// Work of the coupling forces on the bodies since enable_energy() [J] (a plain member: a
  /// checkpoint may set it). The coupling's work on the soil is the soil's external_work.
  double coupling_work_on_bodies() const { return coupling_work_bodies_; }
  double& coupling_work_on_bodies() { return coupling_work_bodies_; }

  /// w_k = weight v_k (first) or w_k += weight v_k, on every DEM particle, in double.
  void add_weighted_velocity(double weight, bool first) {
    if constexpr (has_dem) {
      const Index n = dem_.n_particles();
      weighted_v_.resize(n);
      const auto* v = Exec::ptr(dem_.v());
      Vec<double, 3>* w = Exec::ptr(weighted_v_);
      Exec::for_each(n, SPHDEM_LAMBDA(int k) {
        const Vec<double, 3> vk = v[k].template cast<double>();
        w[k] = first ? Vec<double, 3>(weight * vk) : Vec<double, 3>(w[k] + weight * vk);
      });
    }
  }
  /// sum_k F_k . w_k with the held coupling forces F (one reduction).
  double held_force_dot_weighted_velocity() {
    if constexpr (has_dem) {
      const Index n = dem_.n_particles();
      if (n == 0) return 0.0;
      const auto* f = Exec::ptr(dem_.external_force());
      const Vec<double, 3>* w = Exec::ptr(weighted_v_);
      return Exec::reduce(n, 0.0, SPHDEM_LAMBDA(int k) { return f[k].template cast<double>().dot(w[k]); }, exec::Plus{});
    } else {
      return 0.0;
    }
  }

  /// Power of the held coupling forces on the DEM particles, sum F_k . v_k [W] (device reduction).
  double coupling_power_on_bodies() {
    if constexpr (has_dem) {
      const Index n = dem_.n_particles();
      if (n == 0) return 0.0;
      const auto* f = Exec::ptr(dem_.external_force());
      const auto* v = Exec::ptr(dem_.v());
      return Exec::reduce(n, 0.0, SPHDEM_LAMBDA(int k) { return double(f[k].dot(v[k])); }, exec::Plus{});
    } else {
      return 0.0;
    }
  }

  /// Total linear momentum of soil particles and free bodies (host reduction).
  Eigen::Vector3d momentum() const {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    const auto v = Exec::to_host(soil_.v());
    const auto m = Exec::to_host(soil_.mass());
    const auto k = Exec::to_host(soil_.kind());
    for (std::size_t i = 0; i < v.size(); ++i)
      if (k[i] == soil::kSoil)
        for (int d = 0; d < Dim; ++d) p[d] += static_cast<double>(m[i]) * static_cast<double>(v[i][d]);
    if constexpr (has_dem) p += const_cast<Dem&>(dem_).momentum();
    return p;
  }

 private:
  static Dem make_dem(const ContactParams& c) {
    if constexpr (has_dem) return Dem(c);
    else {
      (void)c;
      return Dem{};
    }
  }

  /// The soil's stages of a coupled step: its end is not the step's (the DEM sub-steps follow).
  template <class Timer>
  struct SoilStages {
    Timer& timer;
    void enter(soil::Stage s) { timer.enter(s); }
    void leave() {}
  };

  Soil soil_;
  Dem dem_;
  // Scratch of one step; a scene without rocks carries none.
  std::conditional_t<has_dem, typename Exec::template vector<Vec<double, 3>>, detail::NoDem> weighted_v_;
  Coupling coupling_{};
  Real dem_dt_ = 0;
  bool energy_on_ = false;
  double coupling_work_bodies_ = 0;
};

}  // namespace sphdem
