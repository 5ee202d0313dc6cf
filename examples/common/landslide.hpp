#pragma once
// Shared by the landslide study drivers (slope_house, terrain_landslide): the
// coupled solver type, soil and contact settings from the scene, particle
// frames (VTU + CSV snapshots for the pictures) and the run loop with
// settling, progress, impact-force recording and flushed output.
//
// Backend: exec::Tbb by default (g++). A translation unit that defines
// SPHDEM_LANDSLIDE_CUDA before including this header, compiled by nvcc, runs
// the same driver on exec::Cuda (examples/slope_house/slope_house_cuda.cu).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#if defined(SPHDEM_LANDSLIDE_CUDA)
#include <cuda_runtime.h>

#include "sphdem/exec/cuda.hpp"
#else
#include <tbb/global_control.h>

#include "sphdem/exec/tbb.hpp"
#endif

#include "sphdem/coupling/solver.hpp"
#include "sphdem/dem/hertz_mindlin.hpp"
#include "sphdem/dem/impact_recorder.hpp"
#include "sphdem/io/csv.hpp"
#include "sphdem/io/progress.hpp"
#include "sphdem/io/vtk_series.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/soil/drucker_prager.hpp"
#include "sphdem/soil/initial_stress.hpp"
#include "sphdem/soil/softening.hpp"

#include "landslide_scene.hpp"

namespace landslide {

using namespace sphdem;
using Real = double;
#if defined(SPHDEM_LANDSLIDE_CUDA)
using Exec = exec::Cuda;
#else
using Exec = exec::Tbb;
#endif
using Kernel = kernel::WendlandC2<3, Real>;
using Material = soil::DruckerPrager<soil::softening::Exponential>;
using Contact = dem::HertzMindlin<dem::damping::Tsuji>;
using Sim = sphdem::Solver<Kernel, Material, Contact, Exec, Real, 3>;
using Point = Vec<Real, 3>;

/// Soil defaults of one study (the paper prints no Table 2; docs/results.md says why each).
struct SoilDefaults {
  double density, young, poisson, cohesion, friction_deg, dilatancy_deg;
  double cohesion_residual, friction_residual_deg, eta_c, eta_phi;
};

#if defined(SPHDEM_LANDSLIDE_CUDA)
/// The CUDA build has no TBB worker threads to cap.
struct ThreadLimit {};
inline ThreadLimit limit_threads_from_env() { return {}; }

/// The GPU the run used, for summary.json.
inline std::string device_name() {
  int dev = 0;
  cudaDeviceProp prop{};
  if (cudaGetDevice(&dev) != cudaSuccess || cudaGetDeviceProperties(&prop, dev) != cudaSuccess) return "unknown";
  return prop.name;
}
#else
/// The TBB worker-thread cap of a run; must stay alive for the run.
using ThreadLimit = std::unique_ptr<tbb::global_control>;

/// SPHDEM_THREADS=n caps the TBB worker threads (several runs side by side on one
/// machine).
inline ThreadLimit limit_threads_from_env() {
  const char* env = std::getenv("SPHDEM_THREADS");
  if (!env) return nullptr;
  const int n = std::atoi(env);
  if (n < 1) throw std::invalid_argument(std::string("SPHDEM_THREADS must be a positive integer, got '") + env + "'");
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, n);
}

/// The host's worker count, for summary.json.
inline std::string device_name() {
  return "cpu, " + std::to_string(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)) +
         " threads";
}
#endif

inline Sim::Soil::Params soil_params(const Scene& s, const SoilDefaults& d, double dx) {
  Sim::Soil::Params p;
  p.density = s.get<double>("material.density", d.density);
  p.dx = dx;
  p.material.young = s.get<double>("material.young", d.young);
  p.material.poisson = s.get<double>("material.poisson", d.poisson);
  p.material.cohesion = s.get<double>("material.cohesion", d.cohesion);
  p.material.friction_deg = s.get<double>("material.friction_deg", d.friction_deg);
  p.material.dilatancy_deg = s.get<double>("material.dilatancy_deg", d.dilatancy_deg);
  p.material.max_dilation = s.get<double>("material.max_dilation", p.material.max_dilation);
  p.material.softening.cohesion_residual = s.get<double>("material.cohesion_residual", d.cohesion_residual);
  p.material.softening.friction_residual_deg = s.get<double>("material.friction_residual_deg", d.friction_residual_deg);
  p.material.softening.eta_c = s.get<double>("material.softening_eta_c", d.eta_c);
  p.material.softening.eta_phi = s.get<double>("material.softening_eta_phi", d.eta_phi);
  p.visc_alpha = s.get<double>("numerics.visc_alpha", 0.1);
  p.wall_repulsion = s.get<double>("numerics.wall_repulsion", p.wall_repulsion);
  p.wall_repulsion_range = s.get<double>("numerics.wall_repulsion_range", p.wall_repulsion_range);
  p.cfl = s.get<double>("numerics.cfl", 0.2);
  p.h_over_dx = s.get<double>("numerics.h_over_dx", 1.5);
  return p;
}

inline dem::ContactSettings contact_settings(const Scene& s) {
  dem::ContactSettings c;
  c.restitution = s.get<double>("contact.restitution", 0.5);
  c.friction = s.get<double>("contact.friction", 0.35);
  c.validate();
  return c;
}

/// The soil-body interface (docs/theory/dem.md, section 5). Either the bodies enter the soil's
/// velocity gradient and continuity (`coupling.soil_gradient = true`) and no spring acts
/// (`coupling.interface_stiffness` defaults to 0): soil pushed against a body is compressed and
/// pushes back with its own stiffness, which the soil's time step already covers; or an
/// interface spring holds the soil off the bodies (`soil_gradient = false`). Each study picks
/// the default that gave it fewer ejected particles (docs/results.md).
struct CouplingChoice {
  bool soil_gradient = true;
  double interface_stiffness = 0;  // N/m; < 0: the driver's spring default

  void apply(Sim& sim, double spring_default) const {
    sim.coupling().params().soil_gradient = soil_gradient;
    sim.coupling().params().interface_stiffness = interface_stiffness >= 0 ? interface_stiffness : spring_default;
  }
};

inline CouplingChoice coupling_settings(const Scene& s, bool soil_gradient_default) {
  CouplingChoice c;
  c.soil_gradient = s.get<bool>("coupling.soil_gradient", soil_gradient_default);
  c.interface_stiffness = s.get<double>("coupling.interface_stiffness", c.soil_gradient ? 0.0 : -1.0);
  if (!std::isfinite(c.interface_stiffness)) throw std::invalid_argument("coupling.interface_stiffness must be finite");
  if (!c.soil_gradient && c.interface_stiffness == 0)
    throw std::invalid_argument(
        "coupling.interface_stiffness = 0 with coupling.soil_gradient = false leaves nothing to hold the soil "
        "off the bodies; set a stiffness (N/m) or soil_gradient = true");
  return c;
}

inline std::array<double, 3> arr(const Point& p) { return {p[0], p[1], p[2]}; }

/// Writes the soil and DEM particles of the current state as VTU frames, and a
/// CSV snapshot (x, y, z, speed, kappa) the picture scripts read.
class Frames {
 public:
  explicit Frames(const Scene& scene)
      : soil_(scene.out_dir(), "soil"), dem_(scene.out_dir(), "dem"), dir_(scene.out_dir()) {
    std::filesystem::create_directories(std::filesystem::path(dir_) / "snapshots");
  }

  void write(Sim& sim, double t) {
    auto& s = sim.soil();
    const auto x = Exec::to_host(s.x());
    const auto v = Exec::to_host(s.v());
    const auto rho = Exec::to_host(s.rho());
    const auto sig = Exec::to_host(s.stress());
    const auto kind = Exec::to_host(s.kind());
    const auto kappa = s.kappa_host();
    io::PointFields f;
    std::vector<std::array<double, 3>> pts;
    std::vector<double> speed, kap, dens, pressure, mises;
    std::vector<std::array<double, 3>> vel;
    char name[64];
    std::snprintf(name, sizeof name, "snapshots/soil_%04zu.csv", soil_.frames());
    io::CsvWriter snap((std::filesystem::path(dir_) / name).string(), {"t", "x", "y", "z", "speed", "kappa"});
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (kind[i] != soil::kSoil) continue;
      pts.push_back(arr(x[i]));
      vel.push_back(arr(v[i]));
      speed.push_back(v[i].norm());
      kap.push_back(kappa.empty() ? 0.0 : kappa[i]);
      dens.push_back(rho[i]);
      const double p = -(sig[i](0, 0) + sig[i](1, 1) + sig[i](2, 2)) / 3;
      pressure.push_back(p);
      Eigen::Matrix3d dev = sig[i].template cast<double>();
      dev.diagonal().array() += p;
      mises.push_back(std::sqrt(1.5 * dev.cwiseProduct(dev).sum()));
      snap.row({t, x[i][0], x[i][1], x[i][2], speed.back(), kap.back()});
    }
    f.vectors["velocity"] = vel;
    f.scalars["speed"] = speed;
    f.scalars["plastic_strain"] = kap;
    f.scalars["density"] = dens;
    f.scalars["pressure"] = pressure;
    f.scalars["von_mises"] = mises;
    soil_.write(t, pts, f);

    auto& d = sim.dem();
    const auto dx = Exec::to_host(d.x());
    const auto dv = Exec::to_host(d.v());
    const auto body = Exec::to_host(d.body_of());
    io::PointFields g;
    std::vector<std::array<double, 3>> dp, dvel;
    std::vector<std::int32_t> ids;
    for (std::size_t i = 0; i < dx.size(); ++i) {
      dp.push_back(arr(dx[i]));
      dvel.push_back(arr(dv[i]));
      ids.push_back(body[i]);
    }
    g.vectors["velocity"] = dvel;
    g.integers["body"] = ids;
    dem_.write(t, dp, g);
  }

 private:
  io::VtuSeries soil_, dem_;
  std::string dir_;
};

/// Soil particles below `z_floor` went through the bedrock (the SPH boundary
/// leaks at coarse resolution): they are counted, and left out of the speed
/// and runout so that a few falling particles do not set the observables.
inline int escaped_count(Sim& sim, double z_floor) {
  auto& s = sim.soil();
  const auto* x = Exec::ptr(s.x());
  const auto* k = Exec::ptr(s.kind());
  return Exec::reduce(s.size(), 0, SPHDEM_LAMBDA(int i) { return k[i] == soil::kSoil && x[i][2] < z_floor ? 1 : 0; },
                      exec::Plus{});
}

/// Largest speed of the free bodies now.
inline double body_max_speed(Sim& sim) {
  double body_max = 0;
  for (const auto& b : sim.dem().bodies_host())
    if (!b.fixed) body_max = std::max(body_max, static_cast<double>(b.v.norm()));
  return body_max;
}

/// Largest speed of the soil particles above `z_floor` and of the free bodies now.
inline double max_speed(Sim& sim, double z_floor = -1e300) {
  auto& s = sim.soil();
  const auto* v = Exec::ptr(s.v());
  const auto* x = Exec::ptr(s.x());
  const auto* k = Exec::ptr(s.kind());
  const double soil_max = Exec::reduce(
      s.size(), 0.0, SPHDEM_LAMBDA(int i) { return k[i] == soil::kSoil && x[i][2] >= z_floor ? v[i].norm() : 0.0; },
      exec::Max{});
  return std::max(soil_max, body_max_speed(sim));
}

/// Front of the soil along +x: the largest x reached by at least `min_count`
/// soil particles above `z_floor` (so one stray particle does not set the runout).
inline double soil_front(Sim& sim, double z_floor = -1e300, int min_count = 5) {
  auto& s = sim.soil();
  const auto x = Exec::to_host(s.x());
  const auto kind = Exec::to_host(s.kind());
  std::vector<double> xs;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (kind[i] == soil::kSoil && x[i][2] >= z_floor) xs.push_back(x[i][0]);
  if (xs.empty()) return 0;
  const std::size_t k = std::min<std::size_t>(xs.size() - 1, static_cast<std::size_t>(min_count - 1));
  std::nth_element(xs.begin(), xs.begin() + k, xs.end(), std::greater<double>());
  return xs[k];
}

/// The q-quantile (0..1) of the soil particles' speed above `z_floor`: a speed that a
/// few splashing particles do not set (max_speed does).
inline double soil_speed_quantile(Sim& sim, double q, double z_floor = -1e300) {
  auto& s = sim.soil();
  const auto x = Exec::to_host(s.x());
  const auto v = Exec::to_host(s.v());
  const auto kind = Exec::to_host(s.kind());
  std::vector<double> speeds;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (kind[i] == soil::kSoil && x[i][2] >= z_floor) speeds.push_back(v[i].norm());
  if (speeds.empty()) return 0;
  const auto k = static_cast<std::size_t>(std::min<double>(speeds.size() - 1, std::floor(q * speeds.size())));
  std::nth_element(speeds.begin(), speeds.begin() + k, speeds.end());
  return speeds[k];
}

/// Lowest z of the fixed boundary particles: soil below it has left the domain.
inline double bedrock_floor(Sim& sim) {
  auto& s = sim.soil();
  const auto* x = Exec::ptr(s.x());
  const auto* k = Exec::ptr(s.kind());
  return Exec::reduce(s.size(), 1e300, SPHDEM_LAMBDA(int i) { return k[i] != soil::kSoil ? x[i][2] : 1e300; }, exec::Min{});
}

/// Damped settling of the soil for `t_settle` s of simulated time with damping ratio `xi`;
/// `hold()` runs after each step (puts the bodies back, removes their kinetic energy).
/// Then the damping goes, the soil velocities are zeroed and the grid is rebuilt.
/// Returns the number of steps.
template <class Hold>
long settle(Sim& sim, double t_settle, double xi, Hold&& hold) {
  auto& soil = sim.soil();
  soil.params().damping = xi;
  long steps = 0;
  while (soil.time() < t_settle) {
    sim.step(sim.stable_dt());
    hold();
    ++steps;
  }
  soil.params().damping = 0;
  Exec::fill(soil.v(), Point(Point::Zero()));
  soil.invalidate_grid();
  return steps;
}

/// Passes the recorder's rows added since the last call (t, body, fx, fy, fz, f) to `row`.
template <class Recorder, class Row>
void flush_history(const Recorder& recorder, std::size_t& written, Row&& row) {
  for (; written < recorder.history().size(); ++written) row(recorder.history()[written]);
}

/// The time loop of a study: `t_end` s from now, steps of the stable dt (the last one cut to
/// end on t_end). After each step `on_step(t, steps)` records what the driver wants (t from
/// the start of the loop) and returns a speed that must stay finite (the run stops with an
/// error when it is not). `frames` VTU/CSV frames at equal intervals, and with each one
/// summary.json rewritten, so a killed run keeps what it wrote; progress and an estimate of
/// the time left on stderr. Returns the number of steps.
template <class OnStep>
long run_loop(Sim& sim, Frames& out, Summary& summary, const std::string& label, double t_end, int frames,
              OnStep&& on_step) {
  auto& soil = sim.soil();
  const double t0 = soil.time();
  io::Progress progress(t_end, label);
  double next_frame = t_end / frames;
  long steps = 0;
  while (soil.time() - t0 < t_end * (1 - 1e-9)) {
    const double dt = std::min<double>(sim.stable_dt(), t0 + t_end - soil.time());
    sim.step(dt);
    ++steps;
    const double t = soil.time() - t0;
    const double speed = on_step(t, steps);
    if (t >= next_frame * (1 - 1e-9)) {
      out.write(sim, t);
      next_frame += t_end / frames;
      summary["simulated_s"] = t;
      summary["steps"] = steps;
      summary.write();  // partial results survive a killed run
    }
    progress.update(t, steps);
    if (!std::isfinite(speed))
      throw std::runtime_error("the run became unstable (non-finite speed) at t = " + std::to_string(t));
  }
  progress.update(t_end, steps, true);
  return steps;
}

/// The keys every study's summary.json ends with: sizes, steps, backend, wall time and
/// the throughput (particle-steps per second of the time loop, settling left out).
inline void write_run_keys(Summary& summary, Sim& sim, long steps, long settle_steps, double t_end) {
  auto& soil = sim.soil();
  const double particles = soil.size() + sim.dem().n_particles();
  const double wall = summary.elapsed_s();
  summary["particles"] = soil.size() + sim.dem().n_particles();
  summary["soil_particles"] = soil.soil_count();
  summary["boundary_particles"] = soil.size() - soil.soil_count();
  summary["dem_particles"] = sim.dem().n_particles();
  summary["steps"] = steps;
  summary["settle_steps"] = settle_steps;
  summary["dem_substep_s"] = sim.dem_dt();
  summary["simulated_s"] = t_end;
  summary["backend"] = Exec::name;
  summary["device"] = device_name();
  summary["scalar"] = "double";
  summary["wall_s"] = wall;
  summary["particle_steps_per_s"] = wall > 0 ? particles * steps / wall : 0.0;
}

}  // namespace landslide
