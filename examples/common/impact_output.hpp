#pragma once
// The studies' building forces as they go out (impact_force.csv, summary.json): the load the
// slide puts on a building (soil + rock contacts: the impact force as the paper defines it),
// the ground's support and the net force M dV/dt (analysis::ImpactRecorder, docs/theory/dem.md
// "Impact force").
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sphdem/analysis/impact_recorder.hpp"

namespace landslide {

/// The peaks of one force of one building: interval mean, per step, running mean (N), times
/// from the start of the time loop (s).
struct ForcePeaks {
  double force = 0, time = 0;            ///< largest output-interval mean
  double step_force = 0, step_time = 0;  ///< largest force over one SPH step
  double mean_force = 0, mean_time = 0;  ///< largest running mean (output.force_mean_window)
  double last_mean = 0;                  ///< |mean| over the last second of the run (the held value)
};

/// Building k's peaks of force c from the recorder; t0: start of the time loop.
template <class Recorder>
ForcePeaks force_peaks(const Recorder& r, std::size_t k, sphdem::analysis::Force c, double t0) {
  const auto& p = r.peaks(c)[k];
  const auto& s = r.step_peaks(c)[k];
  const auto& m = r.mean_peaks(c)[k];
  ForcePeaks f{p.force, p.force > 0 ? p.time - t0 : 0.0, s.force, s.force > 0 ? s.time - t0 : 0.0,
               m.force, m.force > 0 ? m.time - t0 : 0.0, 0.0};
  // The held value: the mean force vector over the rows of the last second.
  const auto& h = r.history();
  const int body = r.buildings()[k], col = Recorder::column(c);
  double t_last = -1e300;
  for (const auto& row : h)
    if (static_cast<int>(row[1]) == body) t_last = std::max(t_last, row[0]);
  double sx = 0, sy = 0, sz = 0;
  int n = 0;
  for (const auto& row : h)
    if (static_cast<int>(row[1]) == body && row[0] > t_last - 1.0 + 1e-9) {
      sx += row[col];
      sy += row[col + 1];
      sz += row[col + 2];
      ++n;
    }
  if (n > 0) f.last_mean = std::sqrt(sx * sx + sy * sy + sz * sz) / n;
  return f;
}

/// impact_force.csv's columns after the net force's (which keep their names: fx, fy, fz, f,
/// f_step_max): the load's, the support's, then the load's soil and rock parts, with
/// `per_weight` an f_over_weight for each.
inline std::vector<std::string> load_columns(bool per_weight) {
  using sphdem::analysis::Force;
  std::vector<std::string> c;
  for (int k = static_cast<int>(Force::load); k < sphdem::analysis::kForces; ++k) {
    const std::string p = sphdem::analysis::column_prefix(Force(k));
    for (const char* q : {"fx", "fy", "fz", "f"}) c.push_back(p + q);
    if (per_weight) c.push_back(p + "f_over_weight");
    c.push_back(p + "f_step_max");
  }
  return c;
}

/// The values of load_columns() for history row h with per-step maxima `steps` (ImpactRecorder
/// order); `weight` > 0 adds the f_over_weight values.
template <class Row, class Steps>
void append_load(std::vector<double>& out, const Row& h, const Steps& steps, double weight = 0) {
  for (int c = static_cast<int>(sphdem::analysis::Force::load); c < sphdem::analysis::kForces; ++c) {
    const int col = 2 + 4 * c;
    for (int d = 0; d < 4; ++d) out.push_back(h[col + d]);
    if (weight > 0) out.push_back(h[col + 3] / weight);
    out.push_back(steps[c]);
  }
}

/// summary.json keys of a force's peaks: <prefix>_n, _time_s, _step_n, _step_time_s,
/// _mean02_n, _mean02_time_s (the held value, last_mean, is the driver's to name).
template <class Json>
void write_peaks(Json& j, const std::string& prefix, const ForcePeaks& f) {
  j[prefix + "_n"] = f.force;
  j[prefix + "_time_s"] = f.time;
  j[prefix + "_step_n"] = f.step_force;
  j[prefix + "_step_time_s"] = f.step_time;
  j[prefix + "_mean02_n"] = f.mean_force;  // output.force_mean_window, default 0.2 s
  j[prefix + "_mean02_time_s"] = f.mean_time;
}

}  // namespace landslide
