// Study 1 of Su et al. 2026: the slope_house run at rock contents 0-15 %, ten
// seeds each; impact-force histories per content (their Fig. 9) and a box plot
// of peak impact force per content (their Fig. 10).
//
// Each run goes to <out>/runs/c<content>_s<seed>/ and is skipped when its
// summary.json exists, so a killed study resumes where it stopped: run it again, or
// `slope_house_study --restart <out>`; a run killed midway continues from its checkpoint.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <csignal>
#include <sys/wait.h>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../common/exit_codes.hpp"
#include "sphdem/io/checkpoint.hpp"
#include "sphdem/io/csv.hpp"
#include "sphdem/io/driver.hpp"
#include "sphdem/io/plot.hpp"
#include "sphdem/io/progress.hpp"
#include "sphdem/io/scene.hpp"
#include "sphdem/io/summary.hpp"

namespace fs = std::filesystem;

namespace {

const char* kDefaultScene = R"(
# Coarse default: 31 runs (a content without rocks runs once: the seed only places
# rocks), 2-4 CPU-minutes each, within about an hour on a 2-core machine
# (SPHDEM_THREADS=1 and two studies side by side with study.first_seed apart).
# The paper's resolution (particle radius 0.15 m) on the GPU machine:
#   --set study.set='["resolution.dx=0.3"]'
# run_missing = false only collects finished runs (brought back from elsewhere).
[study]
contents = [0.0, 0.05, 0.10, 0.15]
seeds = 10
first_seed = 1
set = []
run_missing = true
)";

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

bool finished(const fs::path& summary) {
  if (!fs::exists(summary)) return false;
  std::ifstream in(summary);
  const auto j = nlohmann::json::parse(in, nullptr, false);
  return !j.is_discarded() && j.contains("peak_impact_force_n");
}

/// The q-quantile (0..1) of `v` by linear interpolation between order statistics.
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  const double f = pos - i;
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

/// What a run's impact_force.csv says beyond the peak: of the load (column load_f, the impact
/// force), or of the net force (f) in a run from before the load was recorded.
struct LoadHistory {
  double start = 0, end = 0;  ///< first and last time the force reaches a quarter of its peak
  double peak_smoothed = 0;   ///< peak of the force's running mean over `window` seconds
};

/// `window`: the running mean's width (s); 0.2 s spans several rock-house contacts, so its
/// peak is the sustained push of the flow rather than one contact's spike.
LoadHistory load_history(const fs::path& csv, double window = 0.2) {
  std::ifstream in(csv);
  std::string line;
  std::vector<std::pair<double, double>> tf;
  std::getline(in, line);  // header: the column of |load|, else of |net|
  std::size_t col = 4;
  {
    std::stringstream hs(line);
    std::size_t k = 0;
    for (std::string cell; std::getline(hs, cell, ','); ++k)
      if (cell == "load_f") col = k;
  }
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::strtod(cell.c_str(), nullptr));
    if (v.size() > col) tf.emplace_back(v[0], v[col]);
  }
  double peak = 0;
  for (const auto& p : tf) peak = std::max(peak, p.second);
  LoadHistory h;
  bool seen = false;
  for (const auto& p : tf)
    if (peak > 0 && p.second >= 0.25 * peak) {
      if (!seen) h.start = p.first, seen = true;
      h.end = p.first;
    }
  std::size_t lo = 0;
  double sum = 0;
  for (std::size_t i = 0; i < tf.size(); ++i) {
    sum += tf[i].second;
    while (tf[i].first - tf[lo].first > window * (1 + 1e-9)) sum -= tf[lo++].second;
    if (tf[i].first - tf[0].first >= window * (1 - 1e-9)) h.peak_smoothed = std::max(h.peak_smoothed, sum / (i - lo + 1));
  }
  return h;
}

fs::path default_driver(const char* argv0) {
  const fs::path self = fs::absolute(argv0).parent_path();
  for (const auto& candidate : {self / ".." / "slope_house" / "slope_house", self / "slope_house"})
    if (fs::exists(candidate)) return fs::canonical(candidate);
  return {};
}

/// The study's scene values.
struct Settings {
  std::vector<double> contents;
  int seeds = 10, first_seed = 1;
  std::string driver;
  std::vector<std::string> extra;  ///< "key=value" overrides passed to every run (resolution, time, ...)
  bool run_missing = true;         ///< false: only collect the runs already finished (e.g. from the GPU machine)
  std::string checkpoint_set;      ///< "--set checkpoint.interval_s=..." for each run, when the study sets it
};

Settings read_settings(const sphdem::io::Scene& scene, const char* argv0) {
  Settings st;
  st.contents = scene.get_array("study.contents", {0.0, 0.05, 0.10, 0.15});
  st.seeds = scene.get<int>("study.seeds", 10);
  st.first_seed = scene.get<int>("study.first_seed", 1);
  st.driver = scene.get<std::string>("study.driver", default_driver(argv0).string());
  st.extra = scene.get_strings("study.set", {});
  st.run_missing = scene.get<bool>("study.run_missing", true);
  // checkpoint.interval_s goes to every run (and only then: the runs' summaries stay as they were).
  const auto ck = scene.checkpoint();
  if (scene.has("checkpoint.interval_s")) {
    std::ostringstream o;
    o.precision(17);
    o << " --set checkpoint.interval_s=" << ck.interval_s;
    st.checkpoint_set = o.str();
  }
  scene.reject_unknown();
  if (st.driver.empty() || !fs::exists(st.driver))
    throw std::runtime_error("slope_house driver not found (set study.driver to its path): '" + st.driver + "'");
  if (st.seeds < 1) throw std::runtime_error("study.seeds must be at least 1, got " + std::to_string(st.seeds));
  for (double c : st.contents)
    if (!(c >= 0 && c <= 0.3)) throw std::runtime_error("study.contents: each content must be in [0, 0.3]");
  return st;
}

enum class RunState { done, failed, missing };

/// Runs content c, seed s into out/runs/<name>/ unless it finished before. A killed run
/// leaves a partial summary.json (rewritten at each frame) without the final observables:
/// it is run again.
RunState run_one(const Settings& st, const fs::path& out, const std::string& name, double c, int s) {
  const fs::path dir = out / "runs" / name;
  if (finished(dir / "summary.json")) return RunState::done;
  if (!st.run_missing) return RunState::missing;
  std::ostringstream cmd;
  const bool resume = fs::exists(dir / sphdem::io::kCheckpointFile);  // killed midway: continue it
  if (resume) {
    cmd << quote(st.driver) << " --restart " << quote(dir.string());
  } else {
    cmd << quote(st.driver) << " --out " << quote(dir.string()) << " --set rocks.content=" << c << " --set rocks.seed=" << s;
    for (const auto& e : st.extra) cmd << " --set " << quote(e);
    cmd << st.checkpoint_set;
  }
  cmd << (resume ? " >> " : " > ") << quote((out / "runs" / (name + ".log")).string()) << " 2>&1";
  fs::create_directories(out / "runs");
  const int rc = std::system(cmd.str().c_str());
  // A run that broke a physical check has written all its outputs: it is collected, and its
  // summary's "gates" say what broke (the study ends non-zero naming it).
  if (rc == 0 || (WIFEXITED(rc) && WEXITSTATUS(rc) == energy_report::kGateFailure)) return RunState::done;
  // The run stopped on SIGINT/SIGTERM (its checkpoint written): so does the study.
  if (WIFEXITED(rc) && (WEXITSTATUS(rc) == 128 + SIGINT || WEXITSTATUS(rc) == 128 + SIGTERM))
    throw sphdem::io::Interrupted("run " + name + " stopped with its checkpoint; continue the study with --restart " +
                                      out.string(),
                                  WEXITSTATUS(rc) - 128);
  std::fprintf(stderr, "run %s failed (exit %d); see %s.log\n", name.c_str(), rc, (out / "runs" / name).c_str());
  return RunState::failed;
}

/// The observables of the runs of one content.
struct ContentRuns {
  std::vector<double> values, starts, ends, smoothed, runouts;
};

double mean_of(const std::vector<double>& v) {
  double mean = 0;
  for (double x : v) mean += x / v.size();
  return mean;
}

/// The sample standard deviation (n - 1); 0 for fewer than two values.
double sample_sd(const std::vector<double>& v) {
  const double mean = mean_of(v);
  double var = 0;
  for (double x : v) var += (x - mean) * (x - mean) / std::max<std::size_t>(1, v.size() - 1);
  return std::sqrt(var);
}

nlohmann::json content_stats(const ContentRuns& r) {
  const auto& values = r.values;
  return {{"runs", values.size()},
          {"mean_peak_n", mean_of(values)},
          {"std_peak_n", sample_sd(values)},
          {"median_peak_n", quantile(values, 0.5)},
          {"q1_peak_n", quantile(values, 0.25)},
          {"q3_peak_n", quantile(values, 0.75)},
          {"min_peak_n", quantile(values, 0.0)},
          {"max_peak_n", quantile(values, 1.0)},
          {"median_load_start_s", quantile(r.starts, 0.5)},
          {"median_load_end_s", quantile(r.ends, 0.5)},
          {"median_peak_smoothed_n", quantile(r.smoothed, 0.5)},
          {"min_peak_smoothed_n", quantile(r.smoothed, 0.0)},
          {"max_peak_smoothed_n", quantile(r.smoothed, 1.0)},
          {"median_runout_m", quantile(r.runouts, 0.5)}};
}

/// Percentile bootstrap (seeds resampled with replacement within each content, fixed RNG
/// seed so the study's summary is reproducible) of the spread of the peak load: each
/// content's standard deviation and the least-squares slope of that deviation against the
/// rock content. The paper reports that the spread grows with rock content; the slope's
/// 95 % interval says whether our seeds can tell. Contents with fewer than 2 runs are left out.
nlohmann::json spread_trend(const std::vector<std::pair<double, std::vector<double>>>& per, int resamples = 4000) {
  std::vector<std::pair<double, std::vector<double>>> used;
  for (const auto& p : per)
    if (p.second.size() >= 2) used.push_back(p);
  nlohmann::json j = nlohmann::json::object();
  j["resamples"] = resamples;
  j["contents"] = nlohmann::json::array();
  if (used.size() < 2) {  // no slope to fit; no key rather than a null (a smoke check rejects nulls)
    j["note"] = "fewer than two contents with two or more runs: no spread trend";
    return j;
  }
  auto slope = [&](const std::vector<double>& sd) {
    double cm = 0, sm = 0;
    for (std::size_t k = 0; k < used.size(); ++k) cm += used[k].first / used.size(), sm += sd[k] / used.size();
    double num = 0, den = 0;
    for (std::size_t k = 0; k < used.size(); ++k)
      num += (used[k].first - cm) * (sd[k] - sm), den += (used[k].first - cm) * (used[k].first - cm);
    return num / den;
  };
  std::mt19937_64 rng(20260);
  std::vector<double> sd0, slopes;
  std::vector<std::vector<double>> sds(used.size());
  for (const auto& p : used) sd0.push_back(sample_sd(p.second));
  std::vector<double> draw, sd(used.size());
  for (int b = 0; b < resamples; ++b) {
    for (std::size_t k = 0; k < used.size(); ++k) {
      const auto& v = used[k].second;
      std::uniform_int_distribution<std::size_t> pick(0, v.size() - 1);
      draw.resize(v.size());
      for (auto& x : draw) x = v[pick(rng)];
      sd[k] = sample_sd(draw);
      sds[k].push_back(sd[k]);
    }
    slopes.push_back(slope(sd));
  }
  for (std::size_t k = 0; k < used.size(); ++k)
    j["contents"].push_back({{"content", used[k].first},
                             {"runs", used[k].second.size()},
                             {"std_peak_n", sd0[k]},
                             {"std_peak_ci95_n", {quantile(sds[k], 0.025), quantile(sds[k], 0.975)}}});
  j["slope_n_per_unit_content"] = slope(sd0);
  j["slope_ci95_n_per_unit_content"] = {quantile(slopes, 0.025), quantile(slopes, 0.975)};
  return j;
}

/// peaks_raw.csv and peaks.csv, one row per collected run.
class PeakTables {
 public:
  PeakTables(const sphdem::io::Scene& scene, const fs::path& out)
      : raw_(scene.path("peaks_raw.csv"),
             {"content", "seed", "peak_impact_load_n", "peak_impact_load_time_s", "rock_content_achieved"}),
        table_(out / "peaks.csv") {
    table_ << "content,seed,peak_impact_load_n,peak_impact_load_time_s,rock_content_achieved,load_start_s,load_end_s,"
              "peak_smoothed_n,runout_m,peak_load_soil_n,peak_load_rock_n,dir\n";
  }
  /// Reads a finished run and adds it to the tables and to `r`.
  void collect(const fs::path& dir, double c, int s, ContentRuns& r) {
    std::ifstream in(dir / "summary.json");
    const auto j = nlohmann::json::parse(in);
    // Each run's energy budget (slope_house writes it under "energy").
    const auto e = j.value("energy", nlohmann::json::object());
    const auto g = j.value("gates", nlohmann::json::object());
    if (!g.value("passed", true)) {
      std::string what;
      for (const auto& [k, v] : g.items())
        if (v.is_object() && !v.value("pass", true))
          what += (what.empty() ? "" : ", ") + k + " " + v["value"].dump() + " (limit " + v["limit"].dump() + ")";
      broken_.push_back(dir.filename().string() + ": " + what);
    }
    for (const char* k : {"energy_balance_error", "max_speed_mps", "speed_bound_mps", "leaked_particles"})
      energy_[dir.filename().string()][k] = e.value(k, nlohmann::json(nullptr));
    // The impact force is the load (peak_impact_load_n); a run from before it, the net force.
    const double peak = j.value("peak_impact_load_n", j.value("peak_impact_force_n", 0.0));
    const double t_peak = j.value("peak_impact_load_time_s", j.value("peak_impact_time_s", 0.0));
    r.values.push_back(peak);
    raw_.row({c, double(s), peak, t_peak, j.value("rock_content_achieved", 0.0)});
    const auto h = load_history(dir / "impact_force.csv");
    // The load's parts' peaks (a rock strike shows in the rock part); empty for a run from
    // before the split.
    auto part = [&](const char* which) {
      const std::string key = std::string("peak_impact_load_") + which + "_n";
      return j.contains(key) ? j[key].dump() : std::string();
    };
    r.starts.push_back(h.start);
    r.ends.push_back(h.end);
    r.smoothed.push_back(h.peak_smoothed);
    r.runouts.push_back(j.value("runout_m", 0.0));
    table_ << c << "," << s << "," << peak << "," << t_peak << ","
           << j.value("rock_content_achieved", 0.0) << "," << h.start << "," << h.end << "," << h.peak_smoothed << ","
           << r.runouts.back() << "," << part("soil") << "," << part("rock") << "," << dir.string() << "\n";
    table_.flush();
  }
  void close() { table_.close(); }
  const nlohmann::json& energy() const { return energy_; }
  /// The runs that broke a physical check, each with what broke.
  const std::vector<std::string>& broken() const { return broken_; }

 private:
  sphdem::io::CsvWriter raw_;
  std::ofstream table_;
  nlohmann::json energy_ = nlohmann::json::object();
  std::vector<std::string> broken_;
};

int run(int argc, char** argv) {
  auto scene = sphdem::io::Scene::from_args(argc, argv, "slope_house_study", kDefaultScene);
  const Settings st = read_settings(scene, argv[0]);
  const fs::path out = scene.out_dir();
  // The study's own checkpoint holds only its scene, for --restart; the runs keep their state.
  sphdem::io::RunCheckpoint ck(scene.checkpoint(), {});
  ck.save([](auto&) {});
  sphdem::io::Summary summary(scene);
  PeakTables tables(scene, out);
  int total = 0;
  for (double c : st.contents) total += c == 0 ? 1 : st.seeds;
  sphdem::io::Progress progress(total, "slope_house_study", 0.0);
  int done = 0, failed = 0, missing = 0;
  nlohmann::json per_content = nlohmann::json::object();
  std::vector<std::pair<double, std::vector<double>>> peaks_per_content;
  for (double c : st.contents) {
    ContentRuns runs;
    // No rocks: the seed only places rocks, so one run stands for all seeds.
    const int last_seed = c == 0 ? st.first_seed : st.first_seed + st.seeds - 1;
    for (int s = st.first_seed; s <= last_seed; ++s) {
      char name[64];
      std::snprintf(name, sizeof name, "c%02d_s%02d", static_cast<int>(std::lround(100 * c)), s);
      const RunState state = run_one(st, out, name, c, s);
      if (sphdem::io::detail::g_stop_signal)
        throw sphdem::io::Interrupted("the study stops after run " + std::string(name) + "; continue it with --restart " +
                                          out.string(),
                                      sphdem::io::detail::g_stop_signal);
      if (state != RunState::done) {
        ++(state == RunState::failed ? failed : missing);
        continue;
      }
      tables.collect(out / "runs" / name, c, s, runs);
      ++done;
      progress.update(done, done, true);
    }
    char key[32];
    std::snprintf(key, sizeof key, "%g", c);
    per_content[key] = content_stats(runs);
    peaks_per_content.emplace_back(c, runs.values);
  }
  tables.close();
  summary["per_content"] = per_content;
  summary["spread_trend"] = spread_trend(peaks_per_content);
  summary["energy_per_run"] = tables.energy();
  summary["runs"] = done;
  summary["failed_runs"] = failed;
  summary["missing_runs"] = missing;
  summary["runs_breaking_physical_checks"] = tables.broken();
  summary.write();
  ck.finished();
  sphdem::io::run_plot_script(std::string(SPHDEM_EXAMPLE_DIR) + "/plot_study.py", scene.out_dir(), {out.string()});
  for (const auto& b : tables.broken()) std::fprintf(stderr, "slope_house_study: run %s\n", b.c_str());
  if (!tables.broken().empty())
    std::fprintf(stderr, "slope_house_study: %zu run(s) broke a physical check\n", tables.broken().size());
  return failed ? 1 : (tables.broken().empty() ? 0 : energy_report::kGateFailure);
}

}  // namespace

int main(int argc, char** argv) { return sphdem::io::run_driver("slope_house_study", argc, argv, run); }
