#pragma once
// The drivers' energy output (issue 13): an analysis::EnergyProbe over the run, energy.csv
// beside the other outputs, and the numbers summary.json gets (energy_summary.hpp writes
// them). nvcc-safe: no json here.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "exit_codes.hpp"
#include "sphdem/analysis/energy.hpp"
#include "sphdem/io/csv.hpp"

namespace energy_report {

/// \brief The physical checks every landslide run must pass (docs/validation.md, issue 13):
/// nothing outruns free fall, nothing passes a fixed wall, the energy budget closes.
struct Gates {
  bool enforce = true;              ///< checks.enforce: a failed check ends the driver with exit 3
  double speed_factor = 1.05;       ///< checks.speed_factor: max speed <= factor x bound
  double max_balance_error = 0.05;  ///< checks.max_balance_error: budget residual / energy scale
};

/// What summary.json gets from the budget.
struct Numbers {
  double balance_error = std::nan("");  ///< max |E + D - E(0) - W_ext| / energy scale
  double energy_scale_j = 0;            ///< largest potential energy released (or initial kinetic energy)
  double max_residual_j = 0;
  double max_speed_mps = 0, speed_bound_mps = std::nan("");
  long leaked_particles = 0;
  double min_dissipation_channel_j = 0;
  sphdem::analysis::EnergySample last;  ///< the final channels
};

/// Numbers of a finished ledger.
inline Numbers numbers(const sphdem::analysis::EnergyLedger& L) {
  Numbers n;
  n.balance_error = L.balance_error();
  n.energy_scale_j = L.energy_scale();
  n.max_residual_j = L.max_residual();
  n.min_dissipation_channel_j = L.min_dissipation_channel();
  if (!L.series().empty()) n.last = L.series().back();
  return n;
}

/// Writes the ledger's series as csv.
inline void write_csv(const sphdem::analysis::EnergyLedger& L, const std::string& path) {
  sphdem::io::CsvWriter csv(path, sphdem::analysis::EnergyLedger::csv_columns());
  for (const auto& s : L.series()) csv.row(sphdem::analysis::EnergyLedger::csv_row(s));
}

/// Watches a run from construction (after any settling) to finish(): sample() after every step.
template <class Sim>
class Watch {
 public:
  /// `rows`: about how many rows energy.csv keeps over `t_end` seconds.
  Watch(Sim& sim, std::string csv_path, double t_end, int rows = 500)
      : probe_(sim, t_end > 0 ? t_end / rows : 0), path_(std::move(csv_path)) {}
  void sample() { probe_.sample(); }
  /// Writes energy.csv and returns the numbers.
  Numbers finish() {
    probe_.ledger().close();
    write_csv(probe_.ledger(), path_);
    Numbers n = numbers(probe_.ledger());
    n.max_speed_mps = probe_.max_speed();
    n.speed_bound_mps = probe_.speed_bound();
    n.leaked_particles = probe_.leaked();
    return n;
  }
  sphdem::analysis::EnergyProbe<Sim>& probe() { return probe_; }

 private:
  sphdem::analysis::EnergyProbe<Sim> probe_;
  std::string path_;
};

/// The same for a rigid-body system alone (no soil): bodies' energy and the contact channels;
/// the bound is sqrt(v0^2 + 2 g dz) from the fastest initial body and the highest centre down
/// to `ground_z`, and a body whose centre is below `ground_z` has leaked.
template <class Dem>
class BodyWatch {
 public:
  BodyWatch(Dem& dem, const Eigen::Vector3d& g, double ground_z, std::string csv_path)
      : dem_(dem), g_(g), ground_(ground_z), path_(std::move(csv_path)), t0_(double(dem.time())) {
    double v0 = 0, top = -1e300;
    for (const auto& b : dem_.bodies_host())
      if (!b.fixed) {
        v0 = std::max(v0, double(b.v.norm()));
        top = std::max(top, double(b.x.z()));
      }
    const double dz = std::max(0.0, top - ground_);
    bound_ = std::sqrt(v0 * v0 + 2 * g_.norm() * dz);
    sample();
  }
  void sample() {
    const auto bodies = dem_.bodies_host();
    for (const auto& b : bodies)
      if (!b.fixed) vmax_ = std::max(vmax_, double(b.v.norm()));
    ledger_.record(double(dem_.time()) - t0_, {}, {}, sphdem::analysis::body_energy(bodies, g_),
                   sphdem::analysis::dem_contact_channels(dem_));
  }
  /// Saves or restores the ledger and the run's start (io/checkpoint.hpp).
  template <class Ar>
  void checkpoint(Ar& ar, const std::string& p = "energy") {
    ledger_.checkpoint(ar, p + ".ledger");
    double start[3] = {t0_, bound_, vmax_};
    ar.value(p + ".start", start);
    t0_ = start[0], bound_ = start[1], vmax_ = start[2];
  }
  Numbers finish() {
    ledger_.close();
    write_csv(ledger_, path_);
    Numbers n = numbers(ledger_);
    n.max_speed_mps = vmax_;
    n.speed_bound_mps = bound_;
    for (const auto& b : dem_.bodies_host())
      if (!b.fixed && double(b.x.z()) < ground_) ++n.leaked_particles;
    return n;
  }

 private:
  Dem& dem_;
  Eigen::Vector3d g_;
  double ground_;
  std::string path_;
  double t0_, bound_ = 0, vmax_ = 0;
  sphdem::analysis::EnergyLedger ledger_;
};

}  // namespace energy_report
