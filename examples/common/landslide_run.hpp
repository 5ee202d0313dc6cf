#pragma once
// The time control the landslide studies share: damped settling, then the time loop with
// frames, checkpoints and progress. Templated on the solver (any backend); nvcc-safe.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "landslide_types.hpp"
#include "sphdem/io/checkpoint.hpp"
#include "sphdem/io/particle_frames.hpp"
#include "sphdem/io/progress.hpp"

namespace landslide {

/// Damped settling of the soil for `t_settle` s of simulated time with damping ratio `xi`;
/// `hold()` runs after each step (puts the bodies back, removes their kinetic energy).
/// Then the damping goes, the soil velocities are zeroed and the grid is rebuilt.
/// With `ck`, checkpoints are written while settling too, and a run restarted from one
/// settles on from there (the solver's state and the step count). Returns the number of steps.
template <class S, class Hold>
long settle(S& sim, double t_settle, double xi, Hold&& hold, io::RunCheckpoint* ck = nullptr) {
  using Exec = typename S::exec_type;
  auto& soil = sim.soil();
  long steps = 0;
  int in_progress = 1;  // marks a settling checkpoint (io::RunCheckpoint::settling)
  auto state = [&](auto& ar) {
    sim.checkpoint(ar);
    ar.value("settle.steps", steps);
    ar.value("settle.in_progress", in_progress);
  };
  if (ck && ck->settling()) {
    ck->restore_settling(state);
    std::fprintf(stderr, "settling resumed from the checkpoint at t = %.4g s (%ld steps)\n", double(soil.time()), steps);
  }
  soil.params().damping = xi;
  while (soil.time() < t_settle) {
    sim.step(sim.stable_dt());
    hold();
    ++steps;
    if (ck) ck->step_boundary(state);
  }
  soil.params().damping = 0;
  Exec::fill(soil.v(), Point(Point::Zero()));
  soil.invalidate_grid();
  return steps;
}

/// The time loop of a study: `t_end` s from now, steps of the stable dt (the last one cut to
/// end on t_end). After each step `on_step(t, steps)` records what the driver wants (t from
/// the start of the loop) and returns a speed that must stay finite (the run stops with an
/// error when it is not). `frames` frames at equal intervals, each followed by
/// `checkpoint(t, steps)` (the driver rewrites summary.json, so a killed run keeps what it
/// wrote); progress and an estimate of the time left on stderr. Returns the number of steps
/// and sets `wall_s` to the loop's wall time.
///
/// With `ck`, a checkpoint is written at the step boundary when due (io/checkpoint.hpp): the
/// solver, the frames, the loop's counters and `state(ar)`, the driver's observers; when
/// restarting, all of these are restored first and the loop goes on from there.
///
/// With `split`, every step runs under a soil::StageTimer that waits for the card at each
/// stage's end; the loop's ms per step by stage land in *split (`observers`: on_step, frames,
/// checkpoints and progress).
template <class S, class OnStep, class Checkpoint, class State>
long run_loop(S& sim, io::ParticleFrames<S>& out, const std::string& label, double t_end, int frames,
              OnStep&& on_step, Checkpoint&& checkpoint, double& wall_s, io::RunCheckpoint* ck, State&& state,
              StageSplit* split = nullptr) {
  using Exec = typename S::exec_type;
  auto timer = soil::make_stage_timer([] { exec::wait_for<Exec>(); });
  const auto start = std::chrono::steady_clock::now();
  auto& soil = sim.soil();
  double t0 = soil.time();
  io::Progress progress(t_end, label);
  double next_frame = t_end / frames;
  long steps = 0;
  auto all = [&](auto& ar) {
    sim.checkpoint(ar);
    out.checkpoint(ar);
    ar.value("loop.t0", t0);
    ar.value("loop.next_frame", next_frame);
    ar.value("loop.steps", steps);
    state(ar);
  };
  if (ck && ck->restarting()) ck->restore(all);
  while (soil.time() - t0 < t_end * (1 - 1e-9)) {
    const double dt = std::min<double>(sim.stable_dt(), t0 + t_end - soil.time());
    if (split) {
      sim.step(dt, typename S::NoDemObserver{}, timer);
      timer.enter(soil::Stage::observers);
    } else {
      sim.step(dt);
    }
    ++steps;
    const double t = soil.time() - t0;
    const double speed = on_step(t, steps);
    if (t >= next_frame * (1 - 1e-9)) {
      out.write(sim, t);
      next_frame += t_end / frames;
      checkpoint(t, steps);
    }
    progress.update(t, steps);
    if (!std::isfinite(speed))
      throw std::runtime_error("the run became unstable (non-finite speed) at t = " + std::to_string(t));
    if (ck) ck->step_boundary(all);
  }
  progress.update(t_end, steps, true);
  timer.stop();
  wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (split) {
    split->on = true;
    split->steps = timer.steps();
    split->ms_per_step.clear();
    for (int k = 0; k < soil::kStageCount; ++k) {
      const auto stage = static_cast<soil::Stage>(k);
      if (timer.steps() > 0 && timer.seconds(stage) > 0)
        split->ms_per_step.emplace_back(soil::stage_name(stage), 1e3 * timer.seconds(stage) / double(timer.steps()));
    }
  }
  return steps;
}

/// run_loop without checkpoints.
template <class S, class OnStep, class Checkpoint>
long run_loop(S& sim, io::ParticleFrames<S>& out, const std::string& label, double t_end, int frames,
              OnStep&& on_step, Checkpoint&& checkpoint, double& wall_s) {
  return run_loop(sim, out, label, t_end, frames, on_step, checkpoint, wall_s, nullptr, [](auto&) {});
}

/// The sizes and backend of a run.
template <class S>
RunStats run_stats(S& sim, long steps, long settle_steps, double t_end, double loop_wall_s) {
  auto& soil = sim.soil();
  RunStats r;
  r.particles = soil.size() + sim.dem().n_particles();
  r.soil_particles = soil.soil_count();
  r.boundary_particles = soil.size() - soil.soil_count();
  r.dem_particles = sim.dem().n_particles();
  r.steps = steps;
  r.settle_steps = settle_steps;
  r.dem_substep_s = sim.dem_dt();
  r.simulated_s = t_end;
  r.loop_wall_s = loop_wall_s;
  r.backend = S::exec_type::name;
  r.dem_grid_builds = sim.dem().grid_builds();
  r.dem_substep_redos = sim.dem().substep_redos();
  return r;
}

}  // namespace landslide
