#pragma once
/// \file
/// \brief The energy ledger of a run: soil + bodies + DEM contacts, its balance error, and the
/// scene bounds the budget is judged against (free-fall speed, leaked particles).
/// Equations: docs/theory/energy.md. Host code; the soil's sums come from device reductions.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "sphdem/soil/boundary.hpp"
#include "sphdem/soil/energy.hpp"

namespace sphdem::analysis {

/// \brief The DEM contact channels [J]: elastic energy stored in the contacts now, and the
/// energy the contact damping and friction have removed so far. Zero for scenes without
/// body-body or body-wall contacts. A DEM system with `contact_energy()` (returning these
/// three fields) is read by dem_contact_channels(); otherwise the caller passes them in.
struct DemContactChannels {
  double elastic = 0, damping_dissipated = 0, friction_dissipated = 0;
};

/// \brief The free bodies' energy [J]: translation + rotation, and -m g . x.
struct BodyEnergy {
  double kinetic = 0, potential = 0;
};

/// \brief One line of the ledger. Channels count from the first sample (the start of the run
/// the ledger judges, e.g. after settling).
struct EnergySample {
  double t = 0;
  soil::SoilEnergyState soil;
  soil::SoilEnergyChannels channels;  ///< since the first sample
  BodyEnergy bodies;
  DemContactChannels dem;             ///< dissipated parts since the first sample
  double coupling_work_soil = 0;      ///< work of the coupling forces on the soil
  double coupling_work_bodies = 0;    ///< ... and on the bodies
  /// -(coupling_work_soil + coupling_work_bodies) less the stress power of the bodies' term in
  /// the soil's velocity gradient (stored or dissipated by the constitutive update, counted
  /// there): what the soil-body interface itself removed (its viscosity, the bodies' share of
  /// the stress term, plus what its spring holds now). Negative: the coupling created energy.
  double coupling_dissipated = 0;
  double energy = 0;                  ///< E = soil (K + V + U_el) + bodies (K + V) + contact elastic
  double dissipated = 0;              ///< D = soil channels + coupling + contact damping + friction
  double external_work = 0;           ///< W_ext (0 unless the caller passes one)
  double residual = 0;                ///< E + D - E(0) - W_ext
};

/// \brief Keeps the time series and the run's maxima.
///
/// `record` every step (the maxima need every step); the series keeps one sample per
/// `keep_every` seconds (0: every sample) plus the first and the last.
class EnergyLedger {
 public:
  explicit EnergyLedger(double keep_every = 0) : keep_every_(keep_every) {}

  /// One sample. Cumulative inputs (soil channels, contact dissipation, coupling work on
  /// bodies, external work) are taken relative to the first sample.
  void record(double t, const soil::SoilEnergyState& soil, const soil::SoilEnergyChannels& channels,
              const BodyEnergy& bodies = {}, const DemContactChannels& dem = {}, double coupling_work_bodies = 0,
              double external_work = 0) {
    if (!started_) {
      ch0_ = channels;
      dem0_ = dem;
      cb0_ = coupling_work_bodies;
      w0_ = external_work;
    }
    EnergySample s;
    s.t = t;
    s.soil = soil;
    s.channels = minus(channels, ch0_);
    s.bodies = bodies;
    s.dem.elastic = dem.elastic;
    s.dem.damping_dissipated = dem.damping_dissipated - dem0_.damping_dissipated;
    s.dem.friction_dissipated = dem.friction_dissipated - dem0_.friction_dissipated;
    s.coupling_work_soil = s.channels.external_work;
    s.coupling_work_bodies = coupling_work_bodies - cb0_;
    s.coupling_dissipated =
        -(s.coupling_work_soil + s.coupling_work_bodies) - s.channels.stress_work_constitutive_bodies;
    s.energy = soil.kinetic + soil.potential + soil.elastic + bodies.kinetic + bodies.potential + dem.elastic;
    s.dissipated =
        s.channels.dissipated() + s.coupling_dissipated + s.dem.damping_dissipated + s.dem.friction_dissipated;
    s.external_work = external_work - w0_;
    if (!started_) {
      e0_ = s.energy;
      v0_ = soil.potential + bodies.potential;
      k0_ = soil.kinetic + bodies.kinetic;
      started_ = true;
    }
    s.residual = s.energy + s.dissipated - e0_ - s.external_work;
    max_residual_ = std::max(max_residual_, std::abs(s.residual));
    released_ = std::max(released_, v0_ - (soil.potential + bodies.potential));
    min_channel_ = std::min({min_channel_, s.channels.plastic, s.channels.viscosity, s.channels.wall_repulsion,
                             s.channels.damping, s.channels.artificial_stress, s.dem.damping_dissipated,
                             s.dem.friction_dissipated, s.coupling_dissipated});
    if (series_.empty() || keep_every_ <= 0 || t >= next_keep_ * (1 - 1e-12)) {
      series_.push_back(s);
      next_keep_ = t + keep_every_;
      last_kept_ = true;
    } else {
      last_kept_ = false;
      last_ = s;
    }
  }
  /// Appends the last sample to the series if it was not kept (call once at the end).
  void close() {
    if (!last_kept_ && started_) series_.push_back(last_);
    last_kept_ = true;
  }

  const std::vector<EnergySample>& series() const { return series_; }
  /// Largest potential energy released so far, V(0) - V(t) (soil and bodies) [J].
  double potential_released() const { return released_; }
  /// Largest |E + D - E(0) - W_ext| so far [J].
  double max_residual() const { return max_residual_; }
  /// The energy the balance is measured against: the largest potential energy released, or
  /// the initial kinetic energy where that is larger (a body thrown at a wall without gravity).
  double energy_scale() const { return std::max(released_, k0_); }
  /// max |E + D - E(0) - W_ext| / energy_scale(); NaN while the scale is 0.
  double balance_error() const {
    const double s = energy_scale();
    return s > 0 ? max_residual_ / s : std::numeric_limits<double>::quiet_NaN();
  }
  /// The most negative value any dissipation channel took (>= 0 when none went negative).
  double min_dissipation_channel() const { return min_channel_; }

  /// The csv columns of csv_row.
  static std::vector<std::string> csv_columns() {
    return {"t_s",
            "kinetic_soil_J", "potential_soil_J", "elastic_soil_J", "kinetic_bodies_J", "potential_bodies_J",
            "contact_elastic_J", "plastic_J", "viscosity_J", "wall_repulsion_J", "damping_J",
            "artificial_stress_J", "momentum_options_J", "xsph_J", "contact_damping_J", "contact_friction_J",
            "coupling_work_soil_J", "coupling_work_bodies_J", "coupling_dissipated_J", "stress_work_momentum_J",
            "stress_work_constitutive_J", "stress_work_momentum_walls_J", "stress_work_constitutive_walls_J",
            "stress_work_constitutive_bodies_J",
            "gravity_work_J", "energy_J", "dissipated_J", "external_work_J",
            "residual_J"};
  }
  static std::vector<double> csv_row(const EnergySample& s) {
    const auto& c = s.channels;
    return {s.t, s.soil.kinetic, s.soil.potential, s.soil.elastic, s.bodies.kinetic, s.bodies.potential,
            s.dem.elastic, c.plastic, c.viscosity, c.wall_repulsion, c.damping, c.artificial_stress,
            c.momentum_options, c.xsph, s.dem.damping_dissipated, s.dem.friction_dissipated, s.coupling_work_soil,
            s.coupling_work_bodies, s.coupling_dissipated, c.stress_work_momentum, c.stress_work_constitutive, c.stress_work_momentum_walls,
            c.stress_work_constitutive_walls, c.stress_work_constitutive_bodies, c.gravity_work, s.energy,
            s.dissipated, s.external_work, s.residual};
  }

  /// Saves or restores the whole ledger, series included (io/checkpoint.hpp).
  template <class Ar>
  void checkpoint(Ar& ar, const std::string& p) {
    ar.value(p + ".keep", keep_every_);
    ar.value(p + ".next_keep", next_keep_);
    ar.value(p + ".started", started_);
    ar.value(p + ".last_kept", last_kept_);
    ar.value(p + ".ch0", ch0_);
    ar.value(p + ".dem0", dem0_);
    double base[5] = {cb0_, w0_, e0_, v0_, k0_};
    double maxima[3] = {max_residual_, released_, min_channel_};
    ar.value(p + ".base", base);
    ar.value(p + ".maxima", maxima);
    cb0_ = base[0], w0_ = base[1], e0_ = base[2], v0_ = base[3], k0_ = base[4];
    max_residual_ = maxima[0], released_ = maxima[1], min_channel_ = maxima[2];
    ar.host(p + ".series", series_);
    ar.value(p + ".last", last_);
  }

 private:
  static soil::SoilEnergyChannels minus(soil::SoilEnergyChannels a, const soil::SoilEnergyChannels& b) {
    soil::SoilEnergyChannels::for_each_field([&](double soil::SoilEnergyChannels::*m) { a.*m -= b.*m; });
    return a;
  }

  double keep_every_ = 0, next_keep_ = 0;
  bool started_ = false, last_kept_ = true;
  soil::SoilEnergyChannels ch0_;
  DemContactChannels dem0_;
  double cb0_ = 0, w0_ = 0, e0_ = 0, v0_ = 0, k0_ = 0;
  double max_residual_ = 0, released_ = 0, min_channel_ = 0;
  std::vector<EnergySample> series_;
  EnergySample last_;
};

/// \brief The fixed walls of a scene seen as vertical columns (vertical = the last axis, along
/// gravity): judges leaks and gives the lowest ground point.
///
/// A point has leaked when a wall particle lies less than half a spacing from it horizontally
/// and above it (it is inside or under a wall: bedrock, terrain, a side wall), or when it is
/// outside the walls' horizontal extent (it went past the domain's edge or a side wall).
template <int Dim>
class WallColumns {
 public:
  using P = Eigen::Matrix<double, Dim, 1>;
  WallColumns() = default;
  WallColumns(const std::vector<P>& walls, double dx) : dx_(dx) {
    lo_.setConstant(std::numeric_limits<double>::max());
    hi_.setConstant(-std::numeric_limits<double>::max());
    for (const auto& w : walls) {
      cells_[key(w)].push_back(w);
      for (int d = 0; d + 1 < Dim; ++d) {
        lo_[d] = std::min(lo_[d], w[d]);
        hi_[d] = std::max(hi_[d], w[d]);
      }
    }
    // Lowest ground: the lowest column top (a column: the wall particles of one cell).
    ground_ = walls.empty() ? 0.0 : std::numeric_limits<double>::max();
    for (const auto& [k, ws] : cells_) {
      double top = -std::numeric_limits<double>::max();
      for (const auto& w : ws) top = std::max(top, w[Dim - 1]);
      ground_ = std::min(ground_, top);
    }
  }
  bool empty() const { return cells_.empty(); }
  /// Height of the lowest ground point (lowest top of a wall column).
  double lowest_ground() const { return ground_; }

  bool leaked(const P& x) const {
    if (cells_.empty()) return false;
    for (int d = 0; d + 1 < Dim; ++d)
      if (x[d] < lo_[d] - 0.5 * dx_ || x[d] > hi_[d] + 0.5 * dx_) return true;
    const auto c = cell(x);
    const double r2 = 0.25 * dx_ * dx_;
    for (int a = -1; a <= 1; ++a)
      for (int b = (Dim == 3 ? -1 : 0); b <= (Dim == 3 ? 1 : 0); ++b) {
        const auto it = cells_.find(pack(c.first + a, c.second + b));
        if (it == cells_.end()) continue;
        for (const auto& w : it->second) {
          double h2 = 0;
          for (int d = 0; d + 1 < Dim; ++d) h2 += (x[d] - w[d]) * (x[d] - w[d]);
          if (h2 < r2 && w[Dim - 1] > x[Dim - 1]) return true;
        }
      }
    return false;
  }

 private:
  std::pair<long, long> cell(const P& x) const {
    const long i = static_cast<long>(std::floor(x[0] / dx_));
    const long j = Dim == 3 ? static_cast<long>(std::floor(x[1] / dx_)) : 0;
    return {i, j};
  }
  static std::uint64_t pack(long i, long j) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) | static_cast<std::uint32_t>(j);
  }
  std::uint64_t key(const P& x) const {
    const auto c = cell(x);
    return pack(c.first, c.second);
  }
  double dx_ = 1, ground_ = 0;
  P lo_ = P::Zero(), hi_ = P::Zero();
  std::unordered_map<std::uint64_t, std::vector<P>> cells_;
};

/// Free-fall speed bound sqrt(2 g dz) [m/s], dz = top - ground (0 when dz <= 0).
inline double speed_bound(double g, double top, double ground) {
  const double dz = top - ground;
  return dz > 0 ? std::sqrt(2 * g * dz) : 0.0;
}

namespace detail {
template <class D, class = void>
struct has_contact_energy : std::false_type {};
template <class D>
struct has_contact_energy<D, std::void_t<decltype(std::declval<D&>().contact_energy().friction_dissipated)>>
    : std::true_type {};
}  // namespace detail

/// The DEM contact channels of a rigid-body system that reports them (`contact_energy()` with
/// fields elastic, damping_dissipated, friction_dissipated); zeros for one that does not.
template <class Dem>
DemContactChannels dem_contact_channels(Dem& dem) {
  if constexpr (detail::has_contact_energy<Dem>::value) {
    const auto c = dem.contact_energy();
    return {double(c.elastic), double(c.damping_dissipated), double(c.friction_dissipated)};
  } else {
    (void)dem;
    return {};
  }
}

/// Kinetic (translation + rotation) and potential energy of free bodies, from the public body
/// state (a host copy, e.g. RigidBodySystem::bodies_host(): bodies are few).
template <class Bodies>
BodyEnergy body_energy(const Bodies& bodies, const Eigen::Vector3d& g) {
  BodyEnergy e;
  for (const auto& b : bodies) {
    if (b.fixed) continue;
    const double m = double(b.mass);
    e.kinetic += 0.5 * (m * double(b.v.squaredNorm()) + double(b.l.dot(b.omega)));
    e.potential -= m * g.dot(b.x.template cast<double>());
  }
  return e;
}

namespace detail {
template <class S, class = void>
struct has_soil : std::false_type {};
template <class S>
struct has_soil<S, std::void_t<decltype(std::declval<S&>().soil())>> : std::true_type {};
template <class S>
auto& soil_of(S& sim) {
  if constexpr (has_soil<S>::value) return sim.soil();
  else return sim;
}
template <class S, class = void>
struct coupled_dem : std::false_type {};
template <class S>
struct coupled_dem<S, std::enable_if_t<S::has_dem>> : std::true_type {};
}  // namespace detail

/// \brief Watches one run's energy: a SoilSolver or a coupled sphdem::Solver. Construction
/// turns the budget on and takes the first sample (E(0)); `sample()` after every step.
/// Also keeps the run's fastest soil particle or body, the free-fall bound and the leak count.
template <class Sim>
class EnergyProbe {
 public:
  using Soil = std::remove_reference_t<decltype(detail::soil_of(std::declval<Sim&>()))>;
  using Exec = typename Soil::exec_type;
  static constexpr int Dim = Soil::dim;
  static constexpr bool coupled = detail::coupled_dem<Sim>::value;
  using P = typename WallColumns<Dim>::P;

  /// `keep_every`: seconds between kept samples of the series (0: all).
  explicit EnergyProbe(Sim& sim, double keep_every = 0) : sim_(sim), ledger_(keep_every) {
    auto& soil = detail::soil_of(sim_);
    soil.enable_energy(true);
    if constexpr (coupled) sim_.enable_energy(true);
    const auto& prm = soil.params();
    for (int d = 0; d < 3; ++d) g_[d] = d < Dim ? double(prm.gravity[d]) : 0.0;
    const auto x = Exec::to_host(soil.x());
    const auto k = Exec::to_host(soil.kind());
    std::vector<P> walls;
    top_ = -std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < x.size(); ++i) {
      const P p = x[i].template cast<double>();
      if (k[i] == soil::kSoil) top_ = std::max(top_, p[Dim - 1]);
      else walls.push_back(p);
    }
    if constexpr (coupled)
      for (const auto& b : sim_.dem().bodies_host())
        if (!b.fixed) top_ = std::max(top_, double(b.x[2]));
    walls_ = WallColumns<Dim>(walls, double(soil.dx()));
    t0_ = double(soil.time());
    sample();
    v0_ = max_speed_;
  }

  void sample() {
    auto& soil = detail::soil_of(sim_);
    const double t = double(soil.time()) - t0_;
    double vmax = double(soil.max_speed());
    if constexpr (coupled) {
      auto& dem = sim_.dem();
      const auto& bodies = dem.bodies_host();
      const BodyEnergy be = body_energy(bodies, g_);
      for (const auto& b : bodies)
        if (!b.fixed) vmax = std::max(vmax, double(b.v.norm()));
      ledger_.record(t, soil.energy_state(), soil.energy_channels(), be, dem_contact_channels(dem),
                     sim_.coupling_work_on_bodies());
    } else {
      ledger_.record(t, soil.energy_state(), soil.energy_channels());
    }
    max_speed_ = std::max(max_speed_, vmax);
  }

  const EnergyLedger& ledger() const { return ledger_; }
  EnergyLedger& ledger() { return ledger_; }
  /// Fastest soil particle or body centre over the samples [m/s].
  double max_speed() const { return max_speed_; }
  /// sqrt(v0^2 + 2 g dz): dz from the highest initial soil particle or body centre to the lowest
  /// ground, v0 the fastest initial speed (0 for a scene released from rest).
  double speed_bound() const {
    if (walls_.empty()) return std::numeric_limits<double>::quiet_NaN();
    const double vf = analysis::speed_bound(g_.norm(), top_, walls_.lowest_ground());
    return std::sqrt(v0_ * v0_ + vf * vf);
  }
  /// Soil particles and free bodies (centres) that are now inside, under or beyond the walls.
  long leaked() const {
    auto& soil = detail::soil_of(sim_);
    const auto x = Exec::to_host(soil.x());
    const auto k = Exec::to_host(soil.kind());
    long n = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (k[i] == soil::kSoil && walls_.leaked(x[i].template cast<double>())) ++n;
    if constexpr (coupled)
      for (const auto& b : sim_.dem().bodies_host())
        if (!b.fixed && walls_.leaked(P(b.x.template cast<double>()))) ++n;
    return n;
  }

  /// Saves or restores what the probe learnt from the start of the run and the ledger.
  template <class Ar>
  void checkpoint(Ar& ar, const std::string& p = "energy") {
    ledger_.checkpoint(ar, p + ".ledger");
    double start[4] = {top_, max_speed_, t0_, v0_};
    ar.value(p + ".start", start);
    top_ = start[0], max_speed_ = start[1], t0_ = start[2], v0_ = start[3];
  }

 private:
  Sim& sim_;
  EnergyLedger ledger_;
  Eigen::Vector3d g_ = Eigen::Vector3d::Zero();
  double top_ = 0, max_speed_ = 0, t0_ = 0, v0_ = 0;
  WallColumns<Dim> walls_;
};

}  // namespace sphdem::analysis
