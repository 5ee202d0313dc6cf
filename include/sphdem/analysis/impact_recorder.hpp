#pragma once
/// \file
/// \brief Impact force history F(t) = sum_k m_k dv_k/dt of every body marked `building`.
/// An observer: it computes and keeps the history; writing it is the driver's (io/).
#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <deque>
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
///
/// Beside the interval means it keeps, at every call of sample() (after each step), the mean
/// force over that step, (impulse now - impulse at the previous call) / dt: its peak and its
/// largest value within each output interval do not depend on the output interval. With
/// `mean_window` > 0 also the peak of the force's running mean over that window (from the
/// accumulated per-step impulse, exact at the step ends where it is evaluated).
template <class System>
class ImpactRecorder {
 public:
  struct Peak {
    double force = 0;  ///< |F| (N)
    double time = 0;   ///< end of the interval where it occurred (s)
    Eigen::Vector3d vector = Eigen::Vector3d::Zero();
  };

  ImpactRecorder(System& system, double interval, double mean_window = 0)
      : system_(&system), interval_(interval), window_(mean_window) {
    if (!(interval > 0)) throw std::invalid_argument("ImpactRecorder: interval must be > 0 s, got " + std::to_string(interval));
    if (!(mean_window >= 0))
      throw std::invalid_argument("ImpactRecorder: mean window must be >= 0 s, got " + std::to_string(mean_window));
    const auto bodies = system.bodies_host();
    for (std::size_t b = 0; b < bodies.size(); ++b)
      if (bodies[b].building) ids_.push_back(static_cast<int>(b));
    peaks_.resize(ids_.size());
    step_peaks_.resize(ids_.size());
    mean_peaks_.resize(ids_.size());
    read_.assign(ids_.size(), Eigen::Vector3d::Zero());
    total_.assign(ids_.size(), Eigen::Vector3d::Zero());
    step_max_.assign(ids_.size(), 0.0);
    last_ = static_cast<double>(system.time());
    t_read_ = t_start_ = last_;
    system.reset_impulses();
  }

  /// Step and running-mean peaks only from `after` seconds past the recorder's start (the
  /// interval peaks are kept from the start): a body released from being held jolts for a
  /// few steps, which is no impact. Relative, so a restarted run (checkpoint) keeps it.
  void peaks_after(double after) { peaks_after_ = after; }

  /// Call after each step with the current time: records the step's force, and samples the
  /// interval mean when an interval has elapsed.
  void sample(double t) {
    const auto bodies = system_->bodies_host();
    if (t > t_read_) record_step(bodies, t);
    if (t - last_ < interval_ * (1 - 1e-9)) return;
    const double span = t - last_;
    for (std::size_t k = 0; k < ids_.size(); ++k) {
      const Eigen::Vector3d f = bodies[ids_[k]].impulse.template cast<double>() / span;
      const double mag = f.norm();
      if (mag > peaks_[k].force) peaks_[k] = {mag, t, f};
      history_.push_back({t, static_cast<double>(ids_[k]), f.x(), f.y(), f.z(), mag});
      step_history_.push_back(step_max_[k]);
      step_max_[k] = 0;
      read_[k].setZero();
    }
    system_->reset_impulses();
    last_ = t;
  }

  const std::vector<int>& buildings() const { return ids_; }
  const std::vector<Peak>& peaks() const { return peaks_; }
  /// The largest peak over all buildings.
  Peak peak() const { return largest(peaks_); }
  /// Peak of the per-step force, per building and over all buildings.
  const std::vector<Peak>& step_peaks() const { return step_peaks_; }
  Peak step_peak() const { return largest(step_peaks_); }
  /// Peak of the running mean over `mean_window` (time: the window's end); zero without a window
  /// or before one window has passed.
  const std::vector<Peak>& mean_peaks() const { return mean_peaks_; }
  Peak mean_peak() const { return largest(mean_peaks_); }
  double mean_window() const { return window_; }
  /// Rows sampled so far (t, body, fx, fy, fz, f).
  const std::vector<std::vector<double>>& history() const { return history_; }
  /// The largest per-step |F| within the interval of each history row (same index).
  const std::vector<double>& step_history() const { return step_history_; }

  /// Passes the rows added since `cursor` to `row` and moves the cursor past them.
  /// Saves or restores the peaks, the force history and the last sample time (io/checkpoint.hpp).
  template <class Ar>
  void checkpoint(Ar& ar, const std::string& p = "impact") {
    std::vector<double> peaks, hist, steps, window;
    if constexpr (Ar::saving) {
      for (const auto* v : {&peaks_, &step_peaks_, &mean_peaks_})
        for (const auto& q : *v) peaks.insert(peaks.end(), {q.force, q.time, q.vector.x(), q.vector.y(), q.vector.z()});
      for (const auto& h : history_) hist.insert(hist.end(), h.begin(), h.end());
      for (std::size_t k = 0; k < ids_.size(); ++k)
        steps.insert(steps.end(), {read_[k].x(), read_[k].y(), read_[k].z(), total_[k].x(), total_[k].y(), total_[k].z(), step_max_[k]});
      for (const auto& w : past_) {
        window.push_back(w.first);
        for (const auto& v : w.second) window.insert(window.end(), {v.x(), v.y(), v.z()});
      }
    }
    ar.value(p + ".last", last_);
    ar.value(p + ".t_read", t_read_);
    ar.value(p + ".t_start", t_start_);
    ar.host(p + ".peaks", peaks);
    ar.host(p + ".history", hist);
    ar.host(p + ".step_history", step_history_);
    ar.host(p + ".steps", steps);
    ar.host(p + ".window", window);
    if constexpr (!Ar::saving) {
      const std::size_t n = ids_.size(), w = 1 + 3 * n;
      if (peaks.size() != 15 * n || hist.size() % 6 != 0 || step_history_.size() != hist.size() / 6 ||
          steps.size() != 7 * n || window.size() % w != 0)
        throw std::runtime_error("checkpoint: impact history does not match this run's buildings");
      std::size_t i = 0;
      for (auto* v : {&peaks_, &step_peaks_, &mean_peaks_})
        for (auto& q : *v) {
          q = {peaks[i], peaks[i + 1], Eigen::Vector3d(peaks[i + 2], peaks[i + 3], peaks[i + 4])};
          i += 5;
        }
      history_.clear();
      for (std::size_t j = 0; j < hist.size(); j += 6) history_.emplace_back(hist.begin() + j, hist.begin() + j + 6);
      for (std::size_t k = 0; k < n; ++k) {
        read_[k] = Eigen::Vector3d(steps[7 * k], steps[7 * k + 1], steps[7 * k + 2]);
        total_[k] = Eigen::Vector3d(steps[7 * k + 3], steps[7 * k + 4], steps[7 * k + 5]);
        step_max_[k] = steps[7 * k + 6];
      }
      past_.clear();
      for (std::size_t j = 0; j < window.size(); j += w) {
        std::vector<Eigen::Vector3d> v;
        for (std::size_t k = 0; k < n; ++k) v.emplace_back(window[j + 1 + 3 * k], window[j + 2 + 3 * k], window[j + 3 + 3 * k]);
        past_.emplace_back(window[j], v);
      }
    }
  }

  template <class Row>
  void for_each_new(std::size_t& cursor, Row&& row) const {
    for (; cursor < history_.size(); ++cursor) row(history_[cursor]);
  }
  /// for_each_new, with the row's largest per-step |F| as the second argument.
  template <class Row>
  void for_each_new_with_step(std::size_t& cursor, Row&& row) const {
    for (; cursor < history_.size(); ++cursor) row(history_[cursor], step_history_[cursor]);
  }

  /// The (t, |F|) history of one body.
  std::vector<std::pair<double, double>> series(int body, double t_offset = 0) const {
    std::vector<std::pair<double, double>> s;
    for (const auto& h : history_)
      if (static_cast<int>(h[1]) == body) s.emplace_back(h[0] - t_offset, h[5]);
    return s;
  }

 private:
  static Peak largest(const std::vector<Peak>& v) {
    Peak p;
    for (const auto& q : v)
      if (q.force > p.force) p = q;
    return p;
  }

  /// The step since the previous call: its mean force from the impulse added meanwhile (the
  /// accumulator is only zeroed at interval samples), and the running mean over the window.
  template <class Bodies>
  void record_step(const Bodies& bodies, double t) {
    const double dt = t - t_read_;
    std::vector<Eigen::Vector3d> now(ids_.size());
    for (std::size_t k = 0; k < ids_.size(); ++k) {
      const Eigen::Vector3d impulse = bodies[ids_[k]].impulse.template cast<double>();
      const Eigen::Vector3d f = (impulse - read_[k]) / dt;
      const double mag = f.norm();
      if (t - t_start_ >= peaks_after_ && mag > step_peaks_[k].force) step_peaks_[k] = {mag, t, f};
      step_max_[k] = std::max(step_max_[k], mag);
      total_[k] += impulse - read_[k];
      read_[k] = impulse;
      now[k] = total_[k];
    }
    t_read_ = t;
    if (!(window_ > 0)) return;
    past_.emplace_back(t, now);
    if (t - t_start_ < window_ * (1 - 1e-9)) return;
    // Accumulated impulse at t - window: linear between the bracketing step ends (the force
    // is constant within a step); the initial state (t_start_, 0) brackets the first window.
    const double t0 = t - window_;
    while (past_.size() > 1 && past_[1].first <= t0) past_.pop_front();
    for (std::size_t k = 0; k < ids_.size(); ++k) {
      double ta = t_start_, tb = past_.front().first;
      Eigen::Vector3d ia = Eigen::Vector3d::Zero(), ib = past_.front().second[k];
      if (past_.front().first <= t0 && past_.size() > 1) {
        ta = tb;
        ia = ib;
        tb = past_[1].first;
        ib = past_[1].second[k];
      }
      const Eigen::Vector3d i0 = tb > ta ? Eigen::Vector3d(ia + (ib - ia) * ((t0 - ta) / (tb - ta))) : ib;
      const Eigen::Vector3d f = (now[k] - i0) / window_;
      const double mag = f.norm();
      if (t - t_start_ >= peaks_after_ && mag > mean_peaks_[k].force) mean_peaks_[k] = {mag, t, f};
    }
  }

  System* system_;
  double interval_, window_;
  double last_ = 0, t_read_ = 0, t_start_ = 0, peaks_after_ = 0;
  std::vector<int> ids_;
  std::vector<Peak> peaks_, step_peaks_, mean_peaks_;
  std::vector<std::vector<double>> history_;
  std::vector<double> step_history_, step_max_;
  std::vector<Eigen::Vector3d> read_, total_;  ///< impulse at the previous call; accumulated since the start
  std::deque<std::pair<double, std::vector<Eigen::Vector3d>>> past_;  ///< (t, total_) over the last window
};

}  // namespace sphdem::analysis
