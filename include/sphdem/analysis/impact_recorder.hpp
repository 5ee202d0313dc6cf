#pragma once
/// \file
/// \brief Force histories of every body marked `building`: the load the slide puts on it
/// (soil + contacts with free bodies, the impact force) and its two parts, the support of the
/// ground (contacts with fixed bodies and walls) and the net force sum_k m_k dv_k/dt.
/// An observer: it computes and keeps the histories; writing them is the driver's (io/).
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstddef>
#include <deque>
#include <stdexcept>
#include <string>
#include <vector>

namespace sphdem::analysis {

/// Which force of a building (RigidBodySystem's split, docs/theory/dem.md "Impact force").
enum class Force {
  net = 0,      ///< M dV/dt: everything, gravity included (a fixed building: load + support = load)
  load = 1,     ///< soil coupling + contacts with free bodies (rocks): the impact force
  support = 2,  ///< contacts with fixed bodies and walls (the ground)
  soil = 3,     ///< the soil's coupling force: load = soil + rock
  rock = 4,     ///< contacts with free bodies (rocks)
};
inline constexpr int kForces = 5;

/// The prefix of a force's columns in the drivers' CSVs (fx, fy, fz, f follow it): the net
/// force's carry none, the names they had before the split.
inline std::string column_prefix(Force c) {
  static const char* const prefix[kForces] = {"", "load_", "support_", "load_soil_", "load_rock_"};
  return prefix[static_cast<int>(c)];
}

/// \brief Samples the forces on building bodies every `interval` seconds.
///
/// The value kept is the mean force over the interval, impulse / interval, where the
/// impulse is accumulated from the integrator's own kicks: for a free body the net impulse
/// equals M (V(t) - V(t - interval)) exactly, i.e. sum_k m_k dv_k/dt averaged, gravity
/// included; for a fixed building it is the contact + soil force that holds it. The load, its
/// soil and rock parts and the support are accumulated over the same kicks, so net = load +
/// support + M g and load = soil + rock to round-off. One history row per sample and
/// building: t, body, then fx, fy, fz, |f| of the net force (columns 2-5), the load (6-9), the
/// support (10-13), the soil part (14-17) and the rock part (18-21).
///
/// Beside the interval means it keeps, at every call of sample() (after each step), the mean
/// force over that step, (impulse now - impulse at the previous call) / dt: its peak and its
/// largest value within each output interval do not depend on the output interval. With
/// `mean_window` > 0 also the peak of the force's running mean over that window (from the
/// accumulated per-step impulse, exact at the step ends where it is evaluated). Peaks are
/// kept for each Force; the accessors without one give the net force's (as before the split).
template <class System>
class ImpactRecorder {
 public:
  struct Peak {
    double force = 0;  ///< |F| (N)
    double time = 0;   ///< end of the interval where it occurred (s)
    Eigen::Vector3d vector = Eigen::Vector3d::Zero();
  };
  /// First column of each force in a history row (then fx, fy, fz, |f|).
  static constexpr int column(Force c) { return 2 + 4 * static_cast<int>(c); }
  static constexpr std::size_t kRow = 2 + 4 * kForces;

  ImpactRecorder(System& system, double interval, double mean_window = 0)
      : system_(&system), interval_(interval), window_(mean_window) {
    if (!(interval > 0)) throw std::invalid_argument("ImpactRecorder: interval must be > 0 s, got " + std::to_string(interval));
    if (!(mean_window >= 0))
      throw std::invalid_argument("ImpactRecorder: mean window must be >= 0 s, got " + std::to_string(mean_window));
    const auto bodies = system.bodies_host();
    for (std::size_t b = 0; b < bodies.size(); ++b)
      if (bodies[b].building) ids_.push_back(static_cast<int>(b));
    for (auto& tr : tracks_) {
      tr.peaks.resize(ids_.size());
      tr.step_peaks.resize(ids_.size());
      tr.mean_peaks.resize(ids_.size());
      tr.read.assign(ids_.size(), Eigen::Vector3d::Zero());
      tr.total.assign(ids_.size(), Eigen::Vector3d::Zero());
      tr.step_max.assign(ids_.size(), 0.0);
    }
    last_ = static_cast<double>(system.time());
    t_read_ = t_start_ = last_;
    system.reset_impulses();
  }

  /// Step and running-mean peaks only from `after` seconds past the recorder's start (the
  /// interval peaks are kept from the start): a body released from being held jolts for a
  /// few steps, which is no impact. Relative, so a restarted run (checkpoint) keeps it.
  void peaks_after(double after) { peaks_after_ = after; }

  /// Call after each step with the current time: records the step's forces, and samples the
  /// interval means when an interval has elapsed.
  void sample(double t) {
    const auto bodies = system_->bodies_host();
    if (t > t_read_) record_step(bodies, t);
    if (t - last_ < interval_ * (1 - 1e-9)) return;
    const double span = t - last_;
    for (std::size_t k = 0; k < ids_.size(); ++k) {
      std::vector<double> row(kRow, 0.0);
      row[0] = t;
      row[1] = static_cast<double>(ids_[k]);
      for (int c = 0; c < kForces; ++c) {
        Track& tr = tracks_[c];
        const Eigen::Vector3d f = impulse(bodies[ids_[k]], Force(c)) / span;
        const double mag = f.norm();
        if (mag > tr.peaks[k].force) tr.peaks[k] = {mag, t, f};
        const int col = column(Force(c));
        row[col] = f.x();
        row[col + 1] = f.y();
        row[col + 2] = f.z();
        row[col + 3] = mag;
        tr.step_history.push_back(tr.step_max[k]);
        tr.step_max[k] = 0;
        tr.read[k].setZero();
      }
      history_.push_back(row);
    }
    system_->reset_impulses();
    last_ = t;
  }

  const std::vector<int>& buildings() const { return ids_; }
  /// Peak of the interval means, per building and over all buildings.
  const std::vector<Peak>& peaks(Force c = Force::net) const { return tracks_[int(c)].peaks; }
  Peak peak(Force c = Force::net) const { return largest(peaks(c)); }
  /// Peak of the per-step force, per building and over all buildings.
  const std::vector<Peak>& step_peaks(Force c = Force::net) const { return tracks_[int(c)].step_peaks; }
  Peak step_peak(Force c = Force::net) const { return largest(step_peaks(c)); }
  /// Peak of the running mean over `mean_window` (time: the window's end); zero without a window
  /// or before one window has passed.
  const std::vector<Peak>& mean_peaks(Force c = Force::net) const { return tracks_[int(c)].mean_peaks; }
  Peak mean_peak(Force c = Force::net) const { return largest(mean_peaks(c)); }
  double mean_window() const { return window_; }
  /// Rows sampled so far (t, body, then fx, fy, fz, |f| of net, load, support, soil, rock: column()).
  const std::vector<std::vector<double>>& history() const { return history_; }
  /// The names of a history row's columns: t, body, then fx, fy, fz, f with each force's prefix.
  static std::vector<std::string> history_columns() {
    std::vector<std::string> c = {"t", "body"};
    for (int k = 0; k < kForces; ++k)
      for (const char* q : {"fx", "fy", "fz", "f"}) c.push_back(column_prefix(Force(k)) + q);
    return c;
  }
  /// The largest per-step |F| within the interval of each history row (same index).
  const std::vector<double>& step_history(Force c = Force::net) const { return tracks_[int(c)].step_history; }

  /// Saves or restores the peaks, the force history and the last sample time (io/checkpoint.hpp).
  template <class Ar>
  void checkpoint(Ar& ar, const std::string& p = "impact") {
    const std::size_t n = ids_.size();
    std::vector<double> peaks, hist, steps, window;
    std::array<std::vector<double>, kForces> step_hist;
    if constexpr (Ar::saving) {
      for (const Track& tr : tracks_) {
        for (const auto* v : {&tr.peaks, &tr.step_peaks, &tr.mean_peaks})
          for (const auto& q : *v) peaks.insert(peaks.end(), {q.force, q.time, q.vector.x(), q.vector.y(), q.vector.z()});
        for (std::size_t k = 0; k < n; ++k)
          steps.insert(steps.end(), {tr.read[k].x(), tr.read[k].y(), tr.read[k].z(), tr.total[k].x(), tr.total[k].y(),
                                     tr.total[k].z(), tr.step_max[k]});
      }
      for (const auto& h : history_) hist.insert(hist.end(), h.begin(), h.end());
      for (int c = 0; c < kForces; ++c) step_hist[c] = tracks_[c].step_history;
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
    for (int c = 0; c < kForces; ++c) {  // .step_history, then _load, _support, _load_soil, _load_rock
      std::string name = column_prefix(Force(c));
      if (!name.empty()) name = "_" + name.substr(0, name.size() - 1);
      ar.host(p + ".step_history" + name, step_hist[c]);
    }
    ar.host(p + ".steps", steps);
    ar.host(p + ".window", window);
    if constexpr (!Ar::saving) {
      const std::size_t w = 1 + 3 * kForces * n, rows = hist.size() / kRow;
      bool ok = peaks.size() == 15 * kForces * n && hist.size() % kRow == 0 && steps.size() == 7 * kForces * n &&
                window.size() % w == 0;
      for (const auto& s : step_hist) ok = ok && s.size() == rows;
      if (!ok) throw std::runtime_error("checkpoint: impact history does not match this run's buildings (or is from before the soil / rock split of the load)");
      std::size_t i = 0, j = 0;
      for (Track& tr : tracks_) {
        for (auto* v : {&tr.peaks, &tr.step_peaks, &tr.mean_peaks})
          for (auto& q : *v) {
            q = {peaks[i], peaks[i + 1], Eigen::Vector3d(peaks[i + 2], peaks[i + 3], peaks[i + 4])};
            i += 5;
          }
        for (std::size_t k = 0; k < n; ++k, j += 7) {
          tr.read[k] = Eigen::Vector3d(steps[j], steps[j + 1], steps[j + 2]);
          tr.total[k] = Eigen::Vector3d(steps[j + 3], steps[j + 4], steps[j + 5]);
          tr.step_max[k] = steps[j + 6];
        }
      }
      for (int c = 0; c < kForces; ++c) tracks_[c].step_history = step_hist[c];
      history_.clear();
      for (std::size_t r = 0; r < hist.size(); r += kRow) history_.emplace_back(hist.begin() + r, hist.begin() + r + kRow);
      past_.clear();
      for (std::size_t r = 0; r < window.size(); r += w) {
        std::vector<Eigen::Vector3d> v;
        for (std::size_t m = 0; m < kForces * n; ++m) v.emplace_back(window[r + 1 + 3 * m], window[r + 2 + 3 * m], window[r + 3 + 3 * m]);
        past_.emplace_back(window[r], v);
      }
    }
  }

  /// Passes the rows added since `cursor` to `row` and moves the cursor past them.
  template <class Row>
  void for_each_new(std::size_t& cursor, Row&& row) const {
    for (; cursor < history_.size(); ++cursor) row(history_[cursor]);
  }
  /// for_each_new, with the row's largest per-step |F| of the net force as the second argument.
  template <class Row>
  void for_each_new_with_step(std::size_t& cursor, Row&& row) const {
    for (; cursor < history_.size(); ++cursor) row(history_[cursor], tracks_[0].step_history[cursor]);
  }
  /// for_each_new, with the row's largest per-step |F| of each Force: row(h, steps[kForces]).
  template <class Row>
  void for_each_new_with_steps(std::size_t& cursor, Row&& row) const {
    for (; cursor < history_.size(); ++cursor) {
      std::array<double, kForces> s;
      for (int c = 0; c < kForces; ++c) s[c] = tracks_[c].step_history[cursor];
      row(history_[cursor], s);
    }
  }

  /// The (t, |F|) history of one body.
  std::vector<std::pair<double, double>> series(int body, double t_offset = 0, Force c = Force::net) const {
    std::vector<std::pair<double, double>> s;
    for (const auto& h : history_)
      if (static_cast<int>(h[1]) == body) s.emplace_back(h[0] - t_offset, h[column(c) + 3]);
    return s;
  }

  /// A building's accumulated impulse of one force (RigidBodySystem's split).
  template <class Body>
  static Eigen::Vector3d impulse(const Body& b, Force c) {
    switch (c) {
      case Force::load: return (b.impulse_soil + b.impulse_free).template cast<double>();
      case Force::support: return b.impulse_support.template cast<double>();
      case Force::soil: return b.impulse_soil.template cast<double>();
      case Force::rock: return b.impulse_free.template cast<double>();
      default: return b.impulse.template cast<double>();
    }
  }

 private:
  /// What is kept of one force: peaks and per-step bookkeeping per building.
  struct Track {
    std::vector<Peak> peaks, step_peaks, mean_peaks;
    std::vector<Eigen::Vector3d> read, total;  ///< impulse at the previous call; accumulated since the start
    std::vector<double> step_max, step_history;
  };

  static Peak largest(const std::vector<Peak>& v) {
    Peak p;
    for (const auto& q : v)
      if (q.force > p.force) p = q;
    return p;
  }

  /// The step since the previous call: its mean forces from the impulses added meanwhile (the
  /// accumulators are only zeroed at interval samples), and the running means over the window.
  template <class Bodies>
  void record_step(const Bodies& bodies, double t) {
    const double dt = t - t_read_;
    const std::size_t n = ids_.size();
    const bool peaks_on = t - t_start_ >= peaks_after_;
    std::vector<Eigen::Vector3d> now(kForces * n);  // total_ of force c, building k at [c n + k]
    for (int c = 0; c < kForces; ++c) {
      Track& tr = tracks_[c];
      for (std::size_t k = 0; k < n; ++k) {
        const Eigen::Vector3d imp = impulse(bodies[ids_[k]], Force(c));
        const Eigen::Vector3d f = (imp - tr.read[k]) / dt;
        const double mag = f.norm();
        if (peaks_on && mag > tr.step_peaks[k].force) tr.step_peaks[k] = {mag, t, f};
        tr.step_max[k] = std::max(tr.step_max[k], mag);
        tr.total[k] += imp - tr.read[k];
        tr.read[k] = imp;
        now[c * n + k] = tr.total[k];
      }
    }
    t_read_ = t;
    if (!(window_ > 0)) return;
    past_.emplace_back(t, now);
    if (t - t_start_ < window_ * (1 - 1e-9)) return;
    // Accumulated impulse at t - window: linear between the bracketing step ends (the force
    // is constant within a step); the initial state (t_start_, 0) brackets the first window.
    const double t0 = t - window_;
    while (past_.size() > 1 && past_[1].first <= t0) past_.pop_front();
    for (std::size_t m = 0; m < kForces * n; ++m) {
      double ta = t_start_, tb = past_.front().first;
      Eigen::Vector3d ia = Eigen::Vector3d::Zero(), ib = past_.front().second[m];
      if (past_.front().first <= t0 && past_.size() > 1) {
        ta = tb;
        ia = ib;
        tb = past_[1].first;
        ib = past_[1].second[m];
      }
      const Eigen::Vector3d i0 = tb > ta ? Eigen::Vector3d(ia + (ib - ia) * ((t0 - ta) / (tb - ta))) : ib;
      const Eigen::Vector3d f = (now[m] - i0) / window_;
      const double mag = f.norm();
      Peak& pk = tracks_[m / n].mean_peaks[m % n];
      if (peaks_on && mag > pk.force) pk = {mag, t, f};
    }
  }

  System* system_;
  double interval_, window_;
  double last_ = 0, t_read_ = 0, t_start_ = 0, peaks_after_ = 0;
  std::vector<int> ids_;
  std::array<Track, kForces> tracks_;
  std::vector<std::vector<double>> history_;
  std::deque<std::pair<double, std::vector<Eigen::Vector3d>>> past_;  ///< (t, totals of every force) over the last window
};

}  // namespace sphdem::analysis
