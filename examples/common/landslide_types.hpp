#pragma once
// The solver of the landslide studies (slope_house, terrain_landslide) and the settings
// that pass from a driver's host part (scene, model) to its simulate<Exec> part. No
// toml++ here: nvcc compiles this for the CUDA drivers.
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "deposit.hpp"
#include "energy_report.hpp"
#include "sphdem/coupling/solver.hpp"
#include "sphdem/dem/hertz_mindlin.hpp"
#include "sphdem/io/checkpoint.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/soil/drucker_prager.hpp"
#include "sphdem/soil/softening.hpp"

namespace landslide {

using namespace sphdem;
using Real = double;
using Kernel = kernel::WendlandC2<3, Real>;
using Material = soil::DruckerPrager<soil::softening::Exponential>;
// The paper's contact law: Hertz with delta^(1/2) damping (Kuwabara & Kono; the paper's F_n),
// e fixed at the study's contact.reference_speed (docs/theory/dem.md, section 3). Compile with
// -DSPHDEM_LANDSLIDE_TSUJI_DAMPING for the earlier delta^(1/4) law (e at every speed).
#ifdef SPHDEM_LANDSLIDE_TSUJI_DAMPING
using Contact = dem::HertzMindlin<dem::damping::Tsuji>;
inline constexpr const char* kContactDamping = "tsuji";
#else
using Contact = dem::HertzMindlin<dem::damping::KuwabaraKono>;
inline constexpr const char* kContactDamping = "kuwabara_kono";
#endif
template <class Exec>
using Sim = sphdem::Solver<Kernel, Material, Contact, Exec, Real, 3>;
using SoilParams = soil::SoilParams<Real, 3, Material>;
using Point = Vec<Real, 3>;

/// Soil defaults of one study (the paper prints no Table 2; docs/results.md says why each).
struct SoilDefaults {
  double density, young, poisson, cohesion, friction_deg, dilatancy_deg;
  double cohesion_residual, friction_residual_deg, eta_c, eta_phi;
};

/// The soil-body interface (docs/theory/dem.md, section 5). Either the bodies enter the soil's
/// velocity gradient and continuity (`coupling.soil_gradient = true`) and no spring acts
/// (`coupling.interface_stiffness` defaults to 0): soil pushed against a body is compressed and
/// pushes back with its own stiffness, which the soil's time step already covers; or an
/// interface spring holds the soil off the bodies (`soil_gradient = false`). Both studies
/// default to the first (landslide_inputs.hpp, kSoilGradientDefault; docs/results.md).
struct CouplingChoice {
  bool soil_gradient = true;
  double interface_stiffness = 0;  // N/m; < 0: the driver's spring default

  template <class S>
  void apply(S& sim, double spring_default) const {
    sim.coupling().params().soil_gradient = soil_gradient;
    sim.coupling().params().interface_stiffness = interface_stiffness >= 0 ? interface_stiffness : spring_default;
  }
};

/// The run settings every study shares.
struct RunSettings {
  SoilParams soil;
  Contact::Params<Real> contact = Contact::make_params<Real>();
  CouplingChoice coupling;
  double t_end = 0, t_settle = 0, settle_xi = 0;
  int frames = 1;
  double force_interval = 0;
  double force_mean_window = 0.2;  ///< output.force_mean_window: running mean of the per-step force (s)
  double force_peaks_from = 0.5;   ///< output.force_peaks_from: per-step / mean peaks after the release (s)
  DepositRule deposit;             ///< output.deposit_radius / deposit_thickness: runout at a fixed depth
  std::string out_dir;
  io::CheckpointSettings checkpoint;  ///< checkpoint.interval_s, --restart (io/checkpoint.hpp)
  energy_report::Gates gates;         ///< checks.*: the physical checks of every run
  bool stage_timing = false;          ///< output.stage_timing (StageSplit)
};

/// The net-force (M dV/dt) peaks of one building beside the output interval's mean: the
/// per-step force's and the running mean's (ImpactRecorder), times from the start of the time
/// loop. The load's (the impact force) are ForcePeaks (impact_output.hpp).
struct StepPeaks {
  double step_force = 0, step_time = 0;  ///< largest force over one SPH step (N, s)
  double mean_force = 0, mean_time = 0;  ///< largest running mean (N; s, the window's end)
};

/// Sizes, steps and backend of a run, for summary.json.
/// output.stage_timing: the time loop's wall time per step by stage (soil/stage_timer.hpp),
/// the card waited for at each stage's end (so a timed loop runs slower than an untimed one).
struct StageSplit {
  bool on = false;
  long steps = 0;
  std::vector<std::pair<std::string, double>> ms_per_step;  ///< stages that took time, in step order
};

struct RunStats {
  long particles = 0, soil_particles = 0, boundary_particles = 0, dem_particles = 0;
  long steps = 0, settle_steps = 0;
  double dem_substep_s = 0, simulated_s = 0;
  double loop_wall_s = 0;  ///< wall time of the time loop (settling left out)
  double settle_wall_s = 0;  ///< wall time of the settling
  std::string backend;
  energy_report::Numbers energy;  ///< the time loop's energy budget
  StageSplit stages;              ///< output.stage_timing
  long dem_grid_builds = 0, dem_substep_redos = 0;  ///< the free bodies' contact grid; passes run twice
};

}  // namespace landslide
