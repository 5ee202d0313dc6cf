#pragma once
/// \file
/// \brief Optional wall time per stage of SoilSolver::step: an observer the caller passes to
/// `step(dt, add_external, term, timer)`. The solver calls `timer.enter(stage)` where a stage
/// begins and `timer.leave()` where the step ends; the plain step passes NoStageTimer, whose
/// empty inline members compile to nothing.
#include <array>
#include <chrono>
#include <cstddef>

namespace sphdem::soil {

/// The stages of one soil step, in the order they run (docs/theory/soil.md, "Time integration").
enum class Stage : int {
  neighbors,      ///< cell grid and neighbour lists, rebuilt when due (at the step's start or after the drift)
  wall_velocity,  ///< the walls' ghost velocities (Shepard average of the soil's)
  records,        ///< each particle's record; the walls' extrapolated stress and density
  momentum,       ///< the momentum sweep: stress, viscosity, wall repulsion, options -> accel
  external,       ///< the caller's add_external (the coupling's soil-body forces)
  time_step,      ///< the stable time step (a reduction)
  kick_drift,     ///< v += dt a, x += dt v
  skin_check,     ///< the largest displacement since the last list build (a reduction)
  stress,         ///< the stress sweep: continuity, velocity gradient, constitutive update
  energy,         ///< the energy budget's reductions (only while it is on)
  dem,            ///< the coupled solver's DEM sub-steps (coupling::Solver; the coupling itself is `external`)
  observers,      ///< the caller's work between steps (recorders, energy probes, output), where it enters this
};
inline constexpr int kStageCount = 12;

inline const char* stage_name(Stage s) {
  constexpr const char* names[kStageCount] = {"neighbors", "wall_velocity", "records",    "momentum", "external",
                                              "time_step", "kick_drift",    "skin_check", "stress",   "energy",
                                              "dem",       "observers"};
  return names[static_cast<int>(s)];
}

/// The timer of a step that is not timed.
struct NoStageTimer {
  void enter(Stage) {}
  void leave() {}
  void stop() {}
};

/// Host wall time per stage, summed over the steps it observes. `sync()` runs before each clock
/// reading: on a device backend it waits for the card (e.g. cudaDeviceSynchronize), so a stage
/// is charged for its own kernels; a timed step is therefore slower than an untimed one.
template <class Sync>
class StageTimer {
 public:
  explicit StageTimer(Sync sync) : sync_(sync) {}

  void enter(Stage s) {
    mark();
    current_ = static_cast<int>(s);
  }
  void leave() {
    stop();
    ++steps_;
  }
  /// Ends the current stage without counting a step (e.g. after the last step's observers).
  void stop() {
    mark();
    current_ = -1;
  }
  /// Seconds charged to `s` so far, and the steps observed.
  double seconds(Stage s) const { return seconds_[static_cast<std::size_t>(s)]; }
  long steps() const { return steps_; }
  double total_seconds() const {
    double t = 0;
    for (double v : seconds_) t += v;
    return t;
  }
  void reset() {
    seconds_.fill(0.0);
    steps_ = 0;
    current_ = -1;
  }

 private:
  using Clock = std::chrono::steady_clock;
  void mark() {
    sync_();
    const Clock::time_point now = Clock::now();
    if (current_ >= 0) seconds_[static_cast<std::size_t>(current_)] += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }
  Sync sync_;
  std::array<double, kStageCount> seconds_{};
  Clock::time_point last_{};
  int current_ = -1;
  long steps_ = 0;
};

/// A host timer (no device to wait for): make_stage_timer([] {}).
template <class Sync>
StageTimer<Sync> make_stage_timer(Sync sync) {
  return StageTimer<Sync>(sync);
}

}  // namespace sphdem::soil
