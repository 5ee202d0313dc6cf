#pragma once
/// \file
/// \brief Impact force history F(t) = sum_k m_k dv_k/dt of every body marked `building`.
/// An observer: it computes and keeps the history; writing it is the driver's (io/).
#include <Eigen/Core>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace sphdem::analysis {

/// \brief Samples the impact force of building bodies every `interval` seconds.
///
/// The value kept is the mean force over the interval, impulse / interval, where the
/// impulse is accumulated from the integrator's own kicks: for a free body it equals
/// M (V(t) - V(t - interval)) exactly, i.e. sum_k m_k dv_k/dt averaged (docs/theory/dem.md),
/// gravity included; for a fixed building it is the contact + soil force that holds it.
/// One history row per sample and building: t, body, fx, fy, fz, f.
template <class System>
class ImpactRecorder {
 public:
  struct Peak {
    double force = 0;  ///< |F| (N)
    double time = 0;   ///< end of the interval where it occurred (s)
    Eigen::Vector3d vector = Eigen::Vector3d::Zero();
  };

  ImpactRecorder(System& system, double interval) : system_(&system), interval_(interval) {
    if (!(interval > 0)) throw std::invalid_argument("ImpactRecorder: interval must be > 0 s, got " + std::to_string(interval));
    const auto bodies = system.bodies_host();
    for (std::size_t b = 0; b < bodies.size(); ++b)
      if (bodies[b].building) ids_.push_back(static_cast<int>(b));
    peaks_.resize(ids_.size());
    last_ = static_cast<double>(system.time());
    system.reset_impulses();
  }

  /// Call after each step with the current time; samples when an interval has elapsed.
  void sample(double t) {
    if (t - last_ < interval_ * (1 - 1e-9)) return;
    const auto bodies = system_->bodies_host();
    const double span = t - last_;
    for (std::size_t k = 0; k < ids_.size(); ++k) {
      const Eigen::Vector3d f = bodies[ids_[k]].impulse.template cast<double>() / span;
      const double mag = f.norm();
      if (mag > peaks_[k].force) peaks_[k] = {mag, t, f};
      history_.push_back({t, static_cast<double>(ids_[k]), f.x(), f.y(), f.z(), mag});
    }
    system_->reset_impulses();
    last_ = t;
  }

  const std::vector<int>& buildings() const { return ids_; }
  const std::vector<Peak>& peaks() const { return peaks_; }
  /// The largest peak over all buildings.
  Peak peak() const {
    Peak p;
    for (const auto& q : peaks_)
      if (q.force > p.force) p = q;
    return p;
  }
  /// Rows sampled so far (t, body, fx, fy, fz, f).
  const std::vector<std::vector<double>>& history() const { return history_; }

  /// Passes the rows added since `cursor` to `row` and moves the cursor past them.
  /// Saves or restores the peaks, the force history and the last sample time (io/checkpoint.hpp).
  template <class Ar>
  void checkpoint(Ar& ar, const std::string& p = "impact") {
    std::vector<double> peaks, hist;
    if constexpr (Ar::saving) {
      for (const auto& q : peaks_) peaks.insert(peaks.end(), {q.force, q.time, q.vector.x(), q.vector.y(), q.vector.z()});
      for (const auto& h : history_) hist.insert(hist.end(), h.begin(), h.end());
    }
    ar.value(p + ".last", last_);
    ar.host(p + ".peaks", peaks);
    ar.host(p + ".history", hist);
    if constexpr (!Ar::saving) {
      if (peaks.size() != 5 * peaks_.size() || hist.size() % 6 != 0)
        throw std::runtime_error("checkpoint: impact history does not match this run's buildings");
      for (std::size_t k = 0; k < peaks_.size(); ++k)
        peaks_[k] = {peaks[5 * k], peaks[5 * k + 1], Eigen::Vector3d(peaks[5 * k + 2], peaks[5 * k + 3], peaks[5 * k + 4])};
      history_.clear();
      for (std::size_t i = 0; i < hist.size(); i += 6) history_.emplace_back(hist.begin() + i, hist.begin() + i + 6);
    }
  }

  template <class Row>
  void for_each_new(std::size_t& cursor, Row&& row) const {
    for (; cursor < history_.size(); ++cursor) row(history_[cursor]);
  }

  /// The (t, |F|) history of one body.
  std::vector<std::pair<double, double>> series(int body, double t_offset = 0) const {
    std::vector<std::pair<double, double>> s;
    for (const auto& h : history_)
      if (static_cast<int>(h[1]) == body) s.emplace_back(h[0] - t_offset, h[5]);
    return s;
  }

 private:
  System* system_;
  double interval_;
  double last_ = 0;
  std::vector<int> ids_;
  std::vector<Peak> peaks_;
  std::vector<std::vector<double>> history_;
};

}  // namespace sphdem::analysis
