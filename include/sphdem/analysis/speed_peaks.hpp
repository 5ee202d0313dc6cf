#pragma once
/// \file
/// \brief Peak speeds over a run: per soil particle and overall, with the particles that
/// left the domain counted instead.
#include <algorithm>
#include <cstddef>
#include <utility>
#include <string>
#include <vector>

#include "sphdem/soil/boundary.hpp"

namespace sphdem::analysis {

/// \brief Peak speed of each soil particle and of all of them, over the samples so far.
struct SpeedPeaks {
  std::vector<double> per_particle;  ///< by particle index; 0 for boundary particles
  double max = 0;                    ///< over the kept soil particles and include()d speeds
  long lost = 0;                     ///< soil particles not kept at the last sample

  /// One sample: soil particles where `keep(x)` count, the others are `lost`.
  template <class P, class Keep>
  void sample(const std::vector<P>& x, const std::vector<P>& v, const std::vector<int>& kind, Keep&& keep) {
    if (per_particle.size() != x.size()) per_particle.assign(x.size(), 0.0);
    lost = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (kind[i] != soil::kSoil) continue;
      if (!keep(x[i])) {
        ++lost;
        continue;
      }
      const double s = v[i].norm();
      per_particle[i] = std::max(per_particle[i], s);
      max = std::max(max, s);
    }
  }
  /// Adds a speed that belongs to the same material (a rock's).
  void include(double s) { max = std::max(max, s); }
};

/// \brief Peaks of a per-body force (e.g. the soil's coupling force on a building), with
/// the samples due every `interval` passed on for a time series.
class BodyForcePeaks {
 public:
  BodyForcePeaks(std::vector<int> ids, double interval)
      : ids_(std::move(ids)), interval_(interval), peak_(ids_.size(), 0.0), peak_t_(ids_.size(), 0.0) {}

  /// `force(body)` is the body's force now; `row(k, f)` gets it when a sample is due.
  template <class Force, class Row>
  void sample(double t, Force&& force, Row&& row) {
    const bool due = t >= next_;
    for (std::size_t k = 0; k < ids_.size(); ++k) {
      const auto f = force(ids_[k]);
      if (f.norm() > peak_[k]) peak_[k] = f.norm(), peak_t_[k] = t;
      if (due) row(k, f);
    }
    if (due) next_ += interval_;
  }
  const std::vector<double>& peak() const { return peak_; }
  const std::vector<double>& peak_time() const { return peak_t_; }
  /// Saves or restores the peaks and the next sample time (io/checkpoint.hpp).
  template <class Ar>
  void checkpoint(Ar& ar, const std::string& p) {
    ar.value(p + ".next", next_);
    ar.host(p + ".peak", peak_, true);
    ar.host(p + ".peak_t", peak_t_, true);
  }

 private:
  std::vector<int> ids_;
  double interval_, next_ = 0;
  std::vector<double> peak_, peak_t_;
};

}  // namespace sphdem::analysis
