#pragma once
// Study 1's simulation, the same code on every backend: simulate<Exec>() builds the solver
// from the model, settles the soil with the bodies held, runs the time loop with the
// observers and writes the frames and time series. Instantiated in simulate_tbb.cpp and
// simulate_cuda.cu.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "../common/landslide_run.hpp"
#include "study.hpp"
#include "sphdem/analysis/body_motion.hpp"
#include "sphdem/analysis/impact_recorder.hpp"
#include "sphdem/analysis/soil_observables.hpp"
#include "sphdem/io/csv.hpp"
#include "sphdem/soil/initial_stress.hpp"

namespace slope_house {

template <class S>
void build(S& sim, const Model& m, const RunSettings& s) {
  s.coupling.apply(sim, m.spring_default);
  auto& soil = sim.soil();
  soil.add_soil(m.soil);
  soil.add_wall(m.bedrock, soil::kNoSlipWall, m.bedrock_normals);
  if (!m.sides.empty()) soil.add_wall(m.sides, soil::kFreeSlipWall, m.side_normals);
  soil.add_wall(m.end_wall, soil::kFreeSlipWall, Point(-1, 0, 0));
  auto& dem = sim.dem();
  for (const auto& b : m.bodies) dem.add_body(b);
  for (const auto& w : m.walls) dem.add_wall(S::Dem::Wall::make(w.origin, w.normal, w.half_u, w.half_w, w.u));
  sim.set_dem_dt(m.dem_dt);
}

/// Time series of the run and the peaks they see.
template <class S>
class Observers {
 public:
  Observers(S& sim, const Model& m, const RunSettings& s, double z_floor, const Eigen::Vector3d& house_x0,
            io::RunCheckpoint& ck)
      : sim_(sim), m_(m), t0_(sim.soil().time()), z_floor_(z_floor), interval_(s.force_interval), house_x0_(house_x0),
        deposit_(s.deposit), recorder_(sim.dem(), s.force_interval, s.force_mean_window),
        force_csv_(ck.csv("impact_force", path(s, "impact_force.csv"), force_columns())),
        series_(ck.csv("time_series", path(s, "time_series.csv"),
                       {"t", "front_x", "max_speed", "house_x", "house_tilt_deg", "escaped", "body_max_speed",
                        "soil_speed_p99"})) {
    recorder_.peaks_after(s.force_peaks_from);
  }

  /// What the observers carry from step to step, for a checkpoint (io/checkpoint.hpp).
  template <class Ar>
  void checkpoint(Ar& ar) {
    recorder_.checkpoint(ar);
    ar.value("obs.t0", t0_);
    ar.value("obs.written", written_);
    ar.value("obs.vmax", vmax_);
    ar.value("obs.vmax_p99", vmax_p99_);
    ar.value("obs.next_series", next_series_);
  }

  double on_step(double t, long step) {
    recorder_.sample(static_cast<double>(sim_.dem().time()));
    // Net force (fx .. f_step_max, the columns of old), then the load (the impact force), the
    // support and the load's soil and rock parts.
    recorder_.for_each_new_with_steps(written_, [&](const std::vector<double>& h, const auto& steps) {
      std::vector<double> row = {h[0] - t0_, h[2], h[3], h[4], h[5], steps[0]};
      append_load(row, h, steps);
      force_csv_->row(row);
    });
    if (step % 10 == 0 || t >= next_series_) vmax_ = std::max(vmax_, analysis::max_speed(sim_, z_floor_));
    if (t >= next_series_) {
      const auto b = sim_.dem().bodies_host()[m_.house_id];
      const double p99 = analysis::soil_speed_quantile(sim_, 0.99, z_floor_);
      series_->row({t, analysis::soil_front_x(sim_, z_floor_), analysis::max_speed(sim_, z_floor_),
                   static_cast<double>(b.x.x()), analysis::tilt_from_vertical_deg(b),
                   static_cast<double>(analysis::escaped_count(sim_, z_floor_)), analysis::body_max_speed(sim_), p99});
      vmax_p99_ = std::max(vmax_p99_, p99);
      next_series_ += interval_ * 5;
    }
    return vmax_;
  }

  Result finish() {
    Result r;
    const auto bodies = sim_.dem().bodies_host();
    const auto peak = recorder_.peak();
    r.peak_force = peak.force;
    r.peak_time = peak.time - t0_;
    const auto step = recorder_.step_peak(), mean = recorder_.mean_peak();
    r.step = {step.force, step.force > 0 ? step.time - t0_ : 0.0, mean.force, mean.force > 0 ? mean.time - t0_ : 0.0};
    if (!recorder_.buildings().empty()) {
      r.load = force_peaks(recorder_, 0, analysis::Force::load, t0_);
      r.support = force_peaks(recorder_, 0, analysis::Force::support, t0_);
      r.load_soil = force_peaks(recorder_, 0, analysis::Force::soil, t0_);
      r.load_rock = force_peaks(recorder_, 0, analysis::Force::rock, t0_);
    }
    r.front = analysis::soil_front_x(sim_, z_floor_);
    {
      using Exec = typename S::exec_type;
      const auto x = Exec::to_host(sim_.soil().x());
      const double dx = static_cast<double>(sim_.soil().params().dx);
      r.front_thick = runout_at_thickness(
          x, Exec::to_host(sim_.soil().kind()), soil::kSoil, dx * dx * dx, deposit_,
          [&](const Point& p) { return p[2] >= z_floor_; }, [](const Point& p) { return static_cast<double>(p[0]); });
    }
    r.escaped = analysis::escaped_count(sim_, z_floor_);
    r.max_speed = vmax_;
    r.speed_p99_max = vmax_p99_;
    r.house_displacement = (bodies[m_.house_id].x.template cast<double>() - house_x0_).norm();
    r.house_tilt_deg = analysis::tilt_from_vertical_deg(bodies[m_.house_id]);
    r.z_floor = z_floor_;
    return r;
  }

 private:
  static std::vector<std::string> force_columns() {
    std::vector<std::string> c = {"t", "fx", "fy", "fz", "f", "f_step_max"};
    for (const auto& n : load_columns(false)) c.push_back(n);
    return c;
  }
  static std::string path(const RunSettings& s, const char* file) {
    return (std::filesystem::path(s.out_dir) / file).string();
  }

  S& sim_;
  const Model& m_;
  double t0_, z_floor_, interval_;
  Eigen::Vector3d house_x0_;
  DepositRule deposit_;
  analysis::ImpactRecorder<typename S::Dem> recorder_;
  std::unique_ptr<io::CsvWriter> force_csv_, series_;
  std::size_t written_ = 0;
  double vmax_ = 0, vmax_p99_ = 0, next_series_ = 0;
};

template <class Exec>
Result simulate(const Model& m, const RunSettings& s, const Checkpoint& checkpoint) {
  using S = Sim<Exec>;
  S sim(s.soil, s.contact);
  build(sim, m, s);
  // K0 stress, damped settling with the rocks and the house held in place.
  const double k0 = soil::k0_jaky<double>(s.soil.material.friction_deg);
  soil::set_geostatic_stress(sim.soil(), [&](const Point& p) { return m.slope.section.surface(p.x()); }, k0);
  const auto bodies0 = sim.dem().bodies_host();
  io::RunCheckpoint ck(s.checkpoint, io::coupled_meta(sim));
  // A run restarted in its time loop takes the settled state from its checkpoint; one
  // restarted while settling settles on.
  long settle_steps = 0;
  const auto t_settle = std::chrono::steady_clock::now();
  if (!ck.restarting() || ck.settling())
    settle_steps = settle(sim, s.t_settle, s.settle_xi, [&] { sim.dem().set_bodies_host(bodies0); }, &ck);
  const double settle_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_settle).count();
  const double z_floor = analysis::bedrock_floor(sim);
  auto& soil = sim.soil();
  if (!ck.restarting())
    std::fprintf(stderr, "[slope_house] settled in %ld steps (%.1f s); %d soil + %d boundary particles, %d bodies (%zu rocks)\n",
                 settle_steps, settle_wall, static_cast<int>(soil.soil_count()), static_cast<int>(soil.size() - soil.soil_count()),
                 static_cast<int>(sim.dem().n_bodies()), m.bodies.size() - 1);
  io::ParticleFrames<S> out(s.out_dir);
  if (!ck.restarting()) out.write(sim, 0.0);
  Observers<S> obs(sim, m, s, z_floor, bodies0[m.house_id].x.template cast<double>(), ck);
  energy_report::Watch<S> energy(sim, (std::filesystem::path(s.out_dir) / "energy.csv").string(), s.t_end);
  double wall = 0;
  StageSplit split;
  const long steps = run_loop(
      sim, out, "slope_house", s.t_end, s.frames, [&](double t, long step) {
        energy.sample();
        return obs.on_step(t, step);
      }, checkpoint,
      wall, &ck, [&](auto& ar) {
        obs.checkpoint(ar);
        energy.probe().checkpoint(ar);
        ar.value("settle_steps", settle_steps);
      }, s.stage_timing ? &split : nullptr);
  Result r = obs.finish();
  r.stats = run_stats(sim, steps, settle_steps, s.t_end, wall);
  r.stats.stages = split;
  r.stats.settle_wall_s = settle_wall;
  r.stats.energy = energy.finish();
  ck.finished();
  return r;
}

}  // namespace slope_house
