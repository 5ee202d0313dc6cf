#pragma once
// Study 2's simulation, the same code on every backend: simulate<Exec>() builds the solver
// from the model, settles the soil, runs the time loop with the observers and writes the
// frames and time series. Instantiated in simulate_tbb.cpp and simulate_cuda.cu.
#include <algorithm>
#include <chrono>
#include <memory>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "../common/landslide_run.hpp"
#include "study.hpp"
#include "sphdem/analysis/body_motion.hpp"
#include "sphdem/analysis/impact_recorder.hpp"
#include "sphdem/analysis/peaks.hpp"
#include "sphdem/analysis/soil_observables.hpp"
#include "sphdem/analysis/speed_peaks.hpp"
#include "sphdem/io/csv.hpp"
#include "sphdem/soil/initial_stress.hpp"

namespace terrain_landslide {

/// Soil, bedrock, rocks, terrain body, foundation slabs and buildings, in this order.
template <class S>
void build(S& sim, const Model& m, const RunSettings& s) {
  sim.coupling().params().couple_fixed = false;  // the terrain body: soil side is SPH boundary
  s.coupling.apply(sim, -1.0);                     // spring default: the coupling's E_soil dx
  sim.soil().add_soil(m.soil);
  sim.soil().add_wall(m.wall.points, soil::kNoSlipWall, m.wall.normals);
  auto& dem = sim.dem();
  for (const auto& r : m.rocks) dem.add_body(r);
  dem.add_body(m.terrain);
  for (const auto& B : m.buildings) {
    const auto& sl = B.footing.slab;
    auto w = S::Dem::Wall::make(sl.origin, sl.normal, sl.half_u, sl.half_w, sl.u);
    w.young = static_cast<Real>(m.building_young);
    w.poisson = static_cast<Real>(m.building_poisson);
    dem.add_wall(w);
  }
  for (std::size_t k = 0; k < m.buildings.size(); ++k)
    if (dem.add_body(m.building_bodies[k]) != m.buildings[k].id) throw std::logic_error("building body ids out of order");
  if (m.dem_dt > 0) sim.set_dem_dt(m.dem_dt);
}

/// K0 stress, then damped settling with the rocks held and the buildings brought to rest
/// after every step. Returns the settling steps.
template <class S>
long initial_state(S& sim, const Model& m, const RunSettings& s, io::RunCheckpoint& ck) {
  const double k0 = soil::k0_jaky<double>(s.soil.material.friction_deg);
  const auto& top = m.release.top;
  soil::set_geostatic_stress(sim.soil(), [&](const Point& p) { return top.height(p.x(), p.y()); }, k0);
  auto& dem = sim.dem();
  const auto bodies0 = dem.bodies_host();
  return settle(sim, s.t_settle, s.settle_xi, [&] {
    auto b = dem.bodies_host();
    for (std::size_t k = 0; k < m.rocks.size(); ++k) b[k] = bodies0[k];  // rocks held in the settling soil
    for (const auto& B : m.buildings) dem::bring_to_rest(b[B.id]);      // buildings relax onto the terrain
    dem.set_bodies_host(b);
  }, &ck);
}

/// The observers of the time loop and the time series they write.
template <class S>
class Observers {
  using Exec = typename S::exec_type;
  using P = Point;

 public:
  Observers(S& sim, const Model& m, const RunSettings& s, io::RunCheckpoint& ck)
      : sim_(sim), m_(m), t0_(sim.soil().time()), recorder_(sim.dem(), s.force_interval, s.force_mean_window),
        force_csv_(ck.csv("impact_force", path(s, "impact_force.csv"), force_columns())),
        series_(ck.csv("time_series", path(s, "time_series.csv"), series_columns(m))),
        soil_force_csv_(ck.csv("soil_force", path(s, "soil_force.csv"), {"t", "body", "fx", "fy", "fz", "f", "f_over_weight"})),
        soil_load_(ids(m), s.force_interval) {
    recorder_.peaks_after(s.force_peaks_from);
    xs_ = Exec::to_host(sim.soil().x());
    kind_ = Exec::to_host(sim.soil().kind());
    front0_ = front();
    b_start_ = sim.dem().bodies_host();
  }

  /// What the observers carry from step to step, for a checkpoint (io/checkpoint.hpp).
  template <class Ar>
  void checkpoint(Ar& ar) {
    recorder_.checkpoint(ar);
    soil_load_.checkpoint(ar, "obs.soil_load");
    ar.value("obs.t0", t0_);
    ar.value("obs.written", written_);
    ar.value("obs.next_series", next_series_);
    ar.value("obs.building_max_speed", building_max_speed_);
    ar.value("obs.front0", front0_);
    ar.host("obs.xs", xs_, true);
    ar.host("obs.b_start", b_start_, true);
    ar.host("obs.speed_per_particle", speeds_.per_particle);
    ar.value("obs.speed_max", speeds_.max);
    ar.value("obs.speed_lost", speeds_.lost);
  }

  /// After each step; returns the peak speed so far (the loop stops where it is not finite).
  double on_step(double t, long step) {
    recorder_.sample(static_cast<double>(sim_.dem().time()));
    // Net force (fx .. f_step_max, the columns of old), then the load (the impact force) and the support.
    recorder_.for_each_new_with_steps(written_, [&](const std::vector<double>& h, const auto& steps) {
      const double w = weight_of(static_cast<int>(h[1]));
      std::vector<double> row = {h[0] - t0_, h[1], h[2], h[3], h[4], h[5], h[5] / w, steps[0]};
      append_load(row, h, steps, w);
      force_csv_->row(row);
    });
    record_soil_load(t);
    if (step % 5 == 0) sample_speeds();
    if (t >= next_series_) {
      sample_speeds();
      series_row(t);
      next_series_ += 0.25;
    }
    return speeds_.max;
  }

  /// The final sample, deposit.csv and the result.
  Result finish(const RunSettings& s) {
    sample_speeds();
    write_deposit(s);
    Result r;
    r.front0 = front0_;
    r.front1 = front();
    r.front_thick = runout_at_thickness(
        xs_, kind_, soil::kSoil, m_.dx * m_.dx * m_.dx, s.deposit, [&](const P& x) { return on_terrain(x); },
        [&](const P& x) { return m_.release.lens.along(x); });
    r.max_speed = speeds_.max;  // soil on the terrain and rocks
    r.building_max_speed = building_max_speed_;
    r.soil_speed_5th = analysis::kth_largest(speeds_.per_particle, 5);  // the front's robustness rule
    r.lost = speeds_.lost;
    const auto bodies = sim_.dem().bodies_host();
    for (std::size_t k = 0; k < m_.buildings.size(); ++k) r.buildings.push_back(building_result(k, bodies));
    return r;
  }

 private:
  static std::vector<std::string> force_columns() {
    std::vector<std::string> c = {"t", "body", "fx", "fy", "fz", "f", "f_over_weight", "f_step_max"};
    for (const auto& n : load_columns(true)) c.push_back(n);
    return c;
  }
  static std::string path(const RunSettings& s, const char* file) {
    return (std::filesystem::path(s.out_dir) / file).string();
  }
  static std::vector<int> ids(const Model& m) {
    std::vector<int> v;
    for (const auto& B : m.buildings) v.push_back(B.id);
    return v;
  }
  static std::vector<std::string> series_columns(const Model& m) {
    std::vector<std::string> c = {"t", "front", "runout", "max_speed", "lost_particles"};
    for (const auto& B : m.buildings)
      for (const char* q : {"_disp", "_x", "_y", "_z", "_tilt_deg"}) c.push_back(B.name + q);
    return c;
  }
  double weight_of(int id) const {
    for (const auto& B : m_.buildings)
      if (B.id == id) return B.weight;
    return 0;
  }
  /// Is soil particle x still on the terrain (not off the raster, not fallen below it)?
  bool on_terrain(const P& x) const {
    const double z = m_.release.bed.height(x[0], x[1]);
    return std::isfinite(z) && x[2] > z - 2 * m_.dx;
  }
  /// Front along the flow: the 5th-largest projection of the soil still on the terrain.
  double front() const {
    return analysis::front(xs_, kind_, [&](const P& x) { return on_terrain(x); },
                           [&](const P& x) { return m_.release.lens.along(x); });
  }

  /// Soil load on each building: the coupling force on its particles (f_ext), apart from
  /// the ground and rock contacts that the recorder's M dV/dt also contains.
  void record_soil_load(double t) {
    const auto bs = sim_.dem().bodies_host();
    soil_load_.sample(
        t, [&](int id) { return Eigen::Vector3d(bs[id].f_ext.template cast<double>()); },
        [&](std::size_t k, const Eigen::Vector3d& f) {
          const auto& B = m_.buildings[k];
          soil_force_csv_->row({t, static_cast<double>(B.id), f.x(), f.y(), f.z(), f.norm(), f.norm() / B.weight});
        });
  }

  /// Peak speeds of soil particles still on the terrain (a particle that left the raster
  /// falls freely and is counted as lost instead) and of the rocks; the buildings' apart.
  void sample_speeds() {
    xs_ = Exec::to_host(sim_.soil().x());
    const auto v = Exec::to_host(sim_.soil().v());
    speeds_.sample(xs_, v, kind_, [&](const P& x) { return on_terrain(x); });
    const auto bs = sim_.dem().bodies_host();
    for (std::size_t k = 0; k < m_.rocks.size(); ++k) speeds_.include(static_cast<double>(bs[k].v.norm()));
    for (const auto& B : m_.buildings)
      building_max_speed_ = std::max(building_max_speed_, static_cast<double>(bs[B.id].v.norm()));
  }

  void series_row(double t) {
    const double fr = front();
    std::vector<double> row = {t, fr, fr - front0_, speeds_.max, static_cast<double>(speeds_.lost)};
    const auto bs = sim_.dem().bodies_host();
    for (const auto& B : m_.buildings) {
      const auto& q = bs[B.id];
      row.push_back(analysis::displacement(q, b_start_[B.id]));
      for (int d = 0; d < 3; ++d) row.push_back(static_cast<double>(q.x[d]));
      row.push_back(analysis::tilt_deg(q, b_start_[B.id]));
    }
    series_->row(row);
  }

  void write_deposit(const RunSettings& s) {
    const auto v = Exec::to_host(sim_.soil().v());
    io::CsvWriter dep(path(s, "deposit.csv"), {"x", "y", "z", "speed", "vmax", "z_terrain"});
    const auto& bed = m_.release.bed;
    for (std::size_t i = 0; i < xs_.size(); ++i)
      if (kind_[i] == soil::kSoil)
        dep.row({xs_[i][0], xs_[i][1], xs_[i][2], v[i].norm(), speeds_.per_particle[i], bed.height(xs_[i][0], xs_[i][1])});
  }

  template <class Bodies>
  BuildingResult building_result(std::size_t k, const Bodies& bodies) const {
    const auto& B = m_.buildings[k];
    const auto& pk = recorder_.peaks()[k];
    BuildingResult b;
    b.peak_force = pk.force;
    b.peak_time = pk.force > 0 ? pk.time - t0_ : 0.0;
    const auto& st = recorder_.step_peaks()[k];
    const auto& mn = recorder_.mean_peaks()[k];
    b.step = {st.force, st.force > 0 ? st.time - t0_ : 0.0, mn.force, mn.force > 0 ? mn.time - t0_ : 0.0};
    b.load = force_peaks(recorder_, k, analysis::Force::load, t0_);
    b.support = force_peaks(recorder_, k, analysis::Force::support, t0_);
    b.load_soil = force_peaks(recorder_, k, analysis::Force::soil, t0_);
    b.load_rock = force_peaks(recorder_, k, analysis::Force::rock, t0_);
    b.displacement = analysis::displacement(bodies[B.id], b_start_[B.id]);
    b.peak_soil_force = soil_load_.peak()[k];
    b.peak_soil_force_time = soil_load_.peak_time()[k];
    // The load's two largest local maxima at least 2 s apart (the paper's two surges).
    const auto two = analysis::largest_maxima(recorder_.series(B.id, t0_, analysis::Force::load), 2, 2.0);
    b.two_peaks_t = two.t;
    b.two_peaks_f = two.value;
    return b;
  }

  S& sim_;
  const Model& m_;
  double t0_;
  analysis::ImpactRecorder<typename S::Dem> recorder_;
  std::unique_ptr<io::CsvWriter> force_csv_, series_, soil_force_csv_;
  analysis::BodyForcePeaks soil_load_;
  analysis::SpeedPeaks speeds_;
  double building_max_speed_ = 0, front0_ = 0, next_series_ = 0;
  std::vector<P> xs_;
  std::vector<int> kind_;
  std::vector<typename S::Dem::Body> b_start_;
  std::size_t written_ = 0;
};

template <class Exec>
Result simulate(const Model& m, const RunSettings& s, const Checkpoint& checkpoint) {
  using S = Sim<Exec>;
  S sim(s.soil, s.contact);
  build(sim, m, s);
  io::RunCheckpoint ck(s.checkpoint, io::coupled_meta(sim));
  // A run restarted in its time loop takes the settled state from its checkpoint; one
  // restarted while settling settles on.
  const auto t_settle = std::chrono::steady_clock::now();
  long settle_steps = ck.restarting() && !ck.settling() ? 0 : initial_state(sim, m, s, ck);
  const double settle_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_settle).count();
  auto& soil = sim.soil();
  if (!ck.restarting())
    std::fprintf(stderr,
               "[terrain_landslide] settled in %ld steps (%.1f s); %d soil + %d boundary particles, %d DEM particles "
               "(%zu terrain), %zu rocks, %zu buildings; dt %.3g s, DEM sub-step %.3g s\n",
               settle_steps, settle_wall, static_cast<int>(soil.soil_count()), static_cast<int>(soil.size() - soil.soil_count()),
               static_cast<int>(sim.dem().n_particles()), m.terrain.particles.size(), m.rocks.size(), m.buildings.size(),
               static_cast<double>(sim.stable_dt()), static_cast<double>(sim.dem_dt()));
  io::ParticleFrames<S> out(s.out_dir);
  if (!ck.restarting()) out.write(sim, 0.0);
  Observers<S> obs(sim, m, s, ck);
  energy_report::Watch<S> energy(sim, (std::filesystem::path(s.out_dir) / "energy.csv").string(), s.t_end);
  double wall = 0;
  StageSplit split;
  const long steps = run_loop(
      sim, out, "terrain_landslide", s.t_end, s.frames, [&](double t, long step) {
        energy.sample();
        return obs.on_step(t, step);
      },
      checkpoint, wall, &ck, [&](auto& ar) {
        obs.checkpoint(ar);
        energy.probe().checkpoint(ar);
        ar.value("settle_steps", settle_steps);
      }, s.stage_timing ? &split : nullptr);
  Result r = obs.finish(s);
  r.stats = run_stats(sim, steps, settle_steps, s.t_end, wall);
  r.stats.stages = split;
  r.stats.settle_wall_s = settle_wall;
  r.stats.energy = energy.finish();
  ck.finished();
  return r;
}

}  // namespace terrain_landslide
