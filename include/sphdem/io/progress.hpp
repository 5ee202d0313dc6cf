#pragma once
/// \file
/// \brief Terminal progress for long runs: simulated time, rate, elapsed, ETA.
#include <chrono>
#include <cstdio>
#include <string>

namespace sphdem::io {

/// \brief Prints a progress line to stderr at most every `interval_s` seconds.
class Progress {
 public:
  explicit Progress(double t_end, std::string label = "run", double interval_s = 2.0)
      : t_end_(t_end), label_(std::move(label)), interval_(interval_s), start_(clock::now()), last_(start_) {}

  void update(double t, long steps, bool force = false) {
    const auto now = clock::now();
    if (!force && std::chrono::duration<double>(now - last_).count() < interval_) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double frac = t_end_ > 0 ? t / t_end_ : 1.0;
    const double eta = frac > 1e-9 ? elapsed * (1.0 - frac) / frac : 0.0;
    std::fprintf(stderr, "[%s] t = %.4g / %.4g s (%5.1f %%), %ld steps, elapsed %s, left ~%s\n", label_.c_str(), t,
                 t_end_, 100.0 * frac, steps, hms(elapsed).c_str(), hms(eta).c_str());
    std::fflush(stderr);
  }
  double elapsed_s() const { return std::chrono::duration<double>(clock::now() - start_).count(); }

 private:
  using clock = std::chrono::steady_clock;
  static std::string hms(double s) {
    const long t = static_cast<long>(s + 0.5);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
    return buf;
  }
  double t_end_;
  std::string label_;
  double interval_;
  clock::time_point start_, last_;
};

}  // namespace sphdem::io
