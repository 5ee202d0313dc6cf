// Granular column collapse, plane strain or 3D, with the SPH soil solver.
// Default scene: column L0 = 0.2 m, H0 = 0.1 m with the SPHinXsys column-collapse material
// (rho 2040, E 5.84 MPa, phi 21.9: not Bui's experiment), dx = 5 mm, 1 s, on TBB.
// `--scene examples/column_collapse/bui2008_a05.toml`: Bui et al. 2008's aluminium-rod
// experiment (rho 2650, E 0.84 MPa, phi 19.8) against its digitized final surface and failure
// line (data/validation). `material.model = "mu_i"`: Jop et al. 2006's rate-dependent friction
// (soil/mu_i.hpp) instead of Drucker-Prager (2D, Wendland C2, double). Writes summary.json,
// time_series.csv, profile.csv, surface_vs_experiment.csv (with a reference), soil/wall VTU
// series and profile.png.
#include <tbb/global_control.h>

#include <array>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../common/energy_summary.hpp"
#include "sphdem/analysis/column_observables.hpp"
#include "sphdem/exec/tbb.hpp"
#include "sphdem/io/checkpoint.hpp"
#include "sphdem/io/csv.hpp"
#include "sphdem/io/driver.hpp"
#include "sphdem/io/plot.hpp"
#include "sphdem/io/progress.hpp"
#include "sphdem/io/scene.hpp"
#include "sphdem/io/summary.hpp"
#include "sphdem/io/vtk_series.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/soil.hpp"
#include "sphdem/soil/mu_i.hpp"

namespace {

const char* kDefaultScene = R"(# Column a = 0.5 with the SPHinXsys column-collapse material; NOT Bui et al. 2008's
# experiment (that is examples/column_collapse/bui2008_a05.toml)
dim = 2
[column]
width = 0.2        # L0 [m]
height = 0.1       # H0 [m]
depth = 0.05       # 3D only [m]
floor_length = 0.0 # [m]; 0: 1.5 x the longest runout of the planar laws
[material]
name = "SPHinXsys column-collapse set: rho 2040, E 5.84 MPa, phi 21.9, not Bui 2008"
model = "drucker_prager"   # drucker_prager | mu_i (2D, wendland_c2, double)
density = 2040.0
young = 5.84e6
poisson = 0.3
# drucker_prager keys (defaults): friction_deg = 21.9, cohesion = 0.0, dilatancy_deg = 0.0,
#   max_dilation = 0.1 (dilatancy cut-off: psi acts while V / V0 - 1 < this),
#   softening = "none" (none | exponential | regularised (2D, wendland_c2))
# mu_i keys (defaults: Jop et al. 2006 glass beads): mu_s = tan 20.9 deg, mu_2 = tan 32.8 deg,
#   i0 = 0.279, grain_diameter = 0.5e-3 [m], grain_density = 2450.0 [kg/m3]
[resolution]
dx = 0.005
h_over_dx = 1.5
kernel = "wendland_c2"   # wendland_c2 | cubic_spline | wendland_c4 (2D, drucker_prager without softening or gradient correction)
[time]
end = 1.0
frames = 20
[numerics]
cfl = 0.6                    # 0.2 gives the same deposit for 2.7x the steps (docs/accuracy.md)
visc_alpha = 0.1
wall_repulsion = 1.0         # short-range push off wall particles, units of c_p^2 (0: off)
wall_repulsion_range = 0.75  # acts below this many dx from a wall particle
gradient_correction = false   # option::GradientCorrection (2D, wendland_c2, double)
scalar = "double"   # double | float
threads = 0         # 0: all
skin = 0.2          # neighbour-list skin, fraction of the support radius, in [0, 1]; lists are rebuilt once a particle moved skin/2
energy_budget = true  # energy.csv and summary "energy" (docs/theory/energy.md); false: neither, and a faster step (docs/performance.md)
[reference]
experiment = "none"       # none | bui2008_a05 (data/validation/<name>_final_surface.csv, _failure_line.csv)
move_threshold = 0.0015   # undeformed region: accumulated displacement below this [m]
front_thickness = 0.0025  # front_thin_m: where the deposit is this thick (a few grains) [m]
)";

struct Inputs {
  int dim = 2;
  double width = 0.2, height = 0.1, depth = 0.05, floor_length = 0;
  double density = 2040, young = 5.84e6, poisson = 0.3, friction = 21.9, cohesion = 0, dilatancy = 0;
  double max_dilation = 0.1;
  std::string model = "drucker_prager";
  std::string softening = "none";
  sphdem::soil::MuI::Params<double> mu_i{};  // mu_s, mu_2, i0, grain_diameter, grain_density
  double c_res = 0, phi_res = 0, eta_c = 0, eta_phi = 0, softening_length = 0;
  bool gradient_correction = false;
  double dx = 0.005, h_over_dx = 1.5;
  std::string kernel = "wendland_c2";
  double t_end = 1.0;
  int frames = 20;
  double cfl = 0.6, visc_alpha = 0.1, skin = 0.2;
  bool energy_budget = true;
  double wall_repulsion = 1.0, wall_repulsion_range = 0.75;
  std::string scalar = "double";
  std::string material_name, experiment = "none";
  double move_threshold = 0.0015;
  double front_thickness = 0.0025;
};

template <class Real, int Dim>
std::array<double, 3> p3(const sphdem::Vec<Real, Dim>& p) {
  std::array<double, 3> out{double(p[0]), double(p[1]), 0.0};
  if constexpr (Dim == 3) out[2] = double(p[2]);
  return out;
}

template <class S, class Model>
typename S::Params solver_params(const Inputs& in) {
  using Real = typename S::real_type;
  typename S::Params p;
  p.material.young = Real(in.young);
  p.material.poisson = Real(in.poisson);
  if constexpr (std::is_same_v<Model, sphdem::soil::MuI>) {
    p.material.mu_s = Real(in.mu_i.mu_s);
    p.material.mu_2 = Real(in.mu_i.mu_2);
    p.material.i0 = Real(in.mu_i.i0);
    p.material.grain_diameter = Real(in.mu_i.grain_diameter);
    p.material.grain_density = Real(in.mu_i.grain_density);
  } else {
    p.material.friction_deg = Real(in.friction);
    p.material.cohesion = Real(in.cohesion);
    p.material.dilatancy_deg = Real(in.dilatancy);
    p.material.max_dilation = Real(in.max_dilation);
    if constexpr (Model::needs_plastic_strain)
      p.material.softening = {Real(in.c_res), Real(in.phi_res), Real(in.eta_c), Real(in.eta_phi)};
    if constexpr (std::is_same_v<typename Model::softening_type, sphdem::soil::softening::Regularised>)
      p.material.softening.length = Real(in.softening_length);
  }
  p.density = Real(in.density);
  p.dx = Real(in.dx);
  p.h_over_dx = Real(in.h_over_dx);
  p.cfl = Real(in.cfl);
  p.visc_alpha = Real(in.visc_alpha);
  p.skin = Real(in.skin);
  p.wall_repulsion = Real(in.wall_repulsion);
  p.wall_repulsion_range = Real(in.wall_repulsion_range);
  return p;
}

/// The column and its walls with the geostatic stress; returns the initial soil positions.
template <class Kernel, class S>
auto build(S& s, const Inputs& in) {
  using Real = typename S::real_type;
  sphdem::soil::ColumnGeometry<Real> g;
  g.width = Real(in.width);
  g.height = Real(in.height);
  g.depth = Real(in.depth);
  g.dx = Real(in.dx);
  // The floor reaches past the longest runout the planar laws allow, with margin (0: that default).
  g.floor_length = in.floor_length > 0
                       ? Real(in.floor_length)
                       : Real(std::max(2.0 * in.width, in.width * (1 + 2.3 * std::pow(in.height / in.width, 2.0 / 3.0)) * 1.5));
  g.wall_layers = static_cast<int>(std::ceil(Kernel::support * in.h_over_dx));
  const auto x0 = sphdem::soil::build_column(s, g);
  sphdem::soil::set_geostatic_stress(s, [&](const typename S::Point&) { return Real(in.height); },
                                     sphdem::soil::k0_elastic(Real(in.poisson)));
  return x0;
}

/// soil.pvd (velocity, displacement, stresses, density, kappa) and walls.pvd.
template <class S, class Model, int Dim>
class Frames {
  using Exec = typename S::exec_type;
  using Real = typename S::real_type;
  using Points = std::vector<sphdem::Vec<Real, Dim>>;

 public:
  Frames(const std::string& out, S& s, const Points& x0) : soil_(out, "soil"), s_(s), x0_(x0), ns_(x0.size()) {
    sphdem::io::VtuSeries walls(out, "walls");
    const auto x = Exec::to_host(s.x());
    const auto k = Exec::to_host(s.kind());
    std::vector<std::array<double, 3>> pts;
    sphdem::io::PointFields f;
    for (std::size_t i = ns_; i < x.size(); ++i) {
      pts.push_back(p3<Real, Dim>(x[i]));
      f.integers["kind"].push_back(k[i]);
    }
    walls.write(0.0, pts, f);
  }

  void write() {
    using namespace sphdem;
    const auto x = Exec::to_host(s_.x());
    const auto v = Exec::to_host(s_.v());
    const auto st = Exec::to_host(s_.stress());
    const auto rho = Exec::to_host(s_.rho());
    std::vector<std::array<double, 3>> pts(ns_);
    io::PointFields f;
    auto& vel = f.vectors["velocity"];
    auto& disp = f.vectors["displacement"];
    auto& syy = f.scalars["sigma_v"];
    auto& mean = f.scalars["mean_stress"];
    auto& q = f.scalars["sqrt_J2"];
    auto& dens = f.scalars["density"];
    for (std::size_t i = 0; i < ns_; ++i) {
      pts[i] = p3<Real, Dim>(x[i]);
      std::array<double, 3> vv{}, dd{};
      for (int d = 0; d < Dim; ++d) {
        vv[d] = v[i][d];
        dd[d] = x[i][d] - x0_[i][d];
      }
      vel.push_back(vv);
      disp.push_back(dd);
      syy.push_back(st[i](1, 1));
      mean.push_back(soil::first_invariant(st[i]) / 3);
      q.push_back(std::sqrt(soil::second_invariant_dev(st[i])));
      dens.push_back(rho[i]);
    }
    if constexpr (Model::needs_plastic_strain) {
      const auto kap = s_.kappa_host();
      f.scalars["kappa"].assign(kap.begin(), kap.begin() + ns_);
    }
    soil_.write(double(s_.time()), pts, f);
  }
  template <class Ar>
  void checkpoint(Ar& ar) { soil_.checkpoint(ar, "out.soil"); }

 private:
  sphdem::io::VtuSeries soil_;
  S& s_;
  const Points& x0_;
  std::size_t ns_;
};

/// One time_series.csv row: runout, height, kinetic energy, peak speed, dt and the failure
/// line (edge of the region that moved less than reference.move_threshold) as it develops: it
/// starts near the Rankine angle and rotates about its foot while the flow erodes the static
/// wedge (docs/validation.md).
template <class S, int Dim, class Points>
std::vector<double> series_row(S& s, const Inputs& in, const Points& x0) {
  using Exec = typename S::exec_type;
  using Real = typename S::real_type;
  const std::size_t ns = x0.size();
  auto x = Exec::to_host(s.x());
  x.resize(ns);
  const auto o = sphdem::soil::ColumnObservables<Real, Dim>::measure(x, Real(in.dx));
  std::vector<std::array<double, Dim>> a0(ns), a(ns);
  for (std::size_t i = 0; i < ns; ++i)
    for (int d = 0; d < Dim; ++d) {
      a0[i][d] = double(x0[i][d]);
      a[i][d] = double(x[i][d]);
    }
  const auto line_now = sphdem::analysis::failure_line(a0, a, in.dx, in.move_threshold);
  const auto v = Exec::to_host(s.v());
  const auto m = Exec::to_host(s.mass());
  double ke = 0, vmax = 0;
  for (std::size_t i = 0; i < ns; ++i) {
    const double v2 = double(v[i].squaredNorm());
    ke += 0.5 * double(m[i]) * v2;
    vmax = std::max(vmax, std::sqrt(v2));
  }
  return {double(s.time()), double(o.runout), double(o.final_height), ke, vmax, double(s.stable_dt()), line_now.angle_deg, line_now.foot_m};
}

/// The time loop: rows every t_end / 200, frames every t_end / frames, checkpoints when due;
/// returns its wall time.
template <class S, class F, class Points>
double time_loop(S& s, const Inputs& in, F& frames, sphdem::io::CsvWriter& csv, const Points& x0,
                 sphdem::io::RunCheckpoint& ck, energy_report::Watch<S>* energy) {
  constexpr int Dim = S::dim;
  sphdem::io::Progress progress(in.t_end, "column_collapse");
  const double frame_dt = in.t_end / std::max(1, in.frames);
  double next_frame = frame_dt, next_row = 0;
  auto state = [&](auto& ar) {
    s.checkpoint(ar);
    frames.checkpoint(ar);
    ar.value("loop.next_frame", next_frame);
    ar.value("loop.next_row", next_row);
    if (energy) energy->probe().checkpoint(ar);
  };
  if (ck.restarting()) ck.restore(state);
  else frames.write();
  const auto t_wall0 = std::chrono::steady_clock::now();
  while (double(s.time()) < in.t_end * (1 - 1e-9)) {
    s.step(s.stable_dt());
    if (energy) energy->sample();
    if (double(s.time()) >= next_row) {
      csv.row(series_row<S, Dim>(s, in, x0));
      next_row += in.t_end / 200;
    }
    if (double(s.time()) >= next_frame) {
      frames.write();
      next_frame += frame_dt;
    }
    progress.update(double(s.time()), s.steps());
    ck.step_boundary(state);
  }
  const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_wall0).count();
  progress.update(double(s.time()), s.steps(), true);
  return run_s;
}

/// The final deposit: profile.csv and the summary keys.
template <class Kernel, class S, class Points>
void report(sphdem::io::Summary& sum, const std::string& profile_csv, S& s, const Inputs& in, const Points& x0, double run_s,
            std::chrono::steady_clock::time_point t_start) {
  using namespace sphdem;
  using Exec = typename S::exec_type;
  using Real = typename S::real_type;
  constexpr int Dim = S::dim;
  const std::size_t ns = x0.size();
  auto xf = Exec::to_host(s.x());
  xf.resize(ns);
  const auto obs = soil::ColumnObservables<Real, Dim>::measure(xf, Real(in.dx));
  const double angle = double(soil::failure_angle_deg<Real, Dim>(x0, xf, Real(in.dx), Real(0.5 * in.dx)));
  {
    io::CsvWriter prof(profile_csv, {"x", "h"});
    for (std::size_t b = 0; b < obs.profile_x.size(); ++b) prof.row({double(obs.profile_x[b]), double(obs.profile_h[b])});
  }
  const double a = in.height / in.width;
  const double across = Dim == 3 ? in.depth : 1.0;
  // The deposit by particle volume (analysis/column_observables.hpp): fronts at a fixed
  // thickness, the failure line, and with an experiment the surface error.
  std::vector<std::array<double, Dim>> x0d(ns), xfd(ns);
  for (std::size_t i = 0; i < ns; ++i)
    for (int d = 0; d < Dim; ++d) {
      x0d[i][d] = double(x0[i][d]);
      xfd[i][d] = double(xf[i][d]);
    }
  analysis::DepositSettings set;
  set.move_threshold = in.move_threshold;
  analysis::ReferenceCurve surface, line;
  const bool has_ref = in.experiment != "none";
  if (has_ref) {
    const std::string base = std::string(SPHDEM_DATA_DIR) + "/validation/" + in.experiment;
    surface = analysis::ReferenceCurve::read_csv(base + "_final_surface.csv");
    line = analysis::ReferenceCurve::read_csv(base + "_failure_line.csv");
  } else {
    surface.x = {0.0, in.width};  // stations for the profile only; no error is reported
    surface.y = {in.height, in.height};
  }
  const auto dep = analysis::measure_deposit(x0d, xfd, in.dx, across, surface, set);
  auto num_or_null = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  sum["material_set"] = in.material_name;
  sum["material_model"] = in.model;
  sum["front_2cm_m"] = dep.front_2cm_m;
  sum["front_1cm_m"] = dep.front_1cm_m;
  // The thin front: where the deposit is reference.front_thickness thick (a few grains), same
  // volume measure as the 1 cm and 2 cm fronts.
  sum["front_thin_m"] = analysis::thickness_front(xfd, in.front_thickness, std::pow(in.dx, Dim) / across, set.half_width);
  sum["toe_m"] = dep.toe_m;
  sum["failure_line_angle_deg"] = num_or_null(dep.failure.angle_deg);
  sum["failure_line_foot_m"] = num_or_null(dep.failure.foot_m);
  sum["failure_line_points"] = dep.failure.x.size();
  {
    const auto v = Exec::to_host(s.v());
    const auto m = Exec::to_host(s.mass());
    double ke = 0, vmax = 0;
    for (std::size_t i = 0; i < ns; ++i) {
      ke += 0.5 * double(m[i]) * double(v[i].squaredNorm());
      vmax = std::max(vmax, double(v[i].norm()));
    }
    sum["final_kinetic_J"] = ke;  // at rest: the deposit is final
    sum["final_max_speed_mps"] = vmax;
  }
  {
    io::CsvWriter fl(std::filesystem::path(profile_csv).replace_filename("failure_line.csv").string(), {"x_m", "y_m"});
    for (std::size_t k = 0; k < dep.failure.x.size(); ++k) fl.row({dep.failure.x[k], dep.failure.y[k]});
  }
  if (has_ref) {
    sum["experiment"] = in.experiment;
    sum["surface_error_pd"] = dep.surface_error_pd;
    sum["max_surface_deviation_m"] = dep.max_dh_m;
    io::CsvWriter cmp(std::filesystem::path(profile_csv).replace_filename("surface_vs_experiment.csv").string(),
                      {"x_m", "h_experiment_m", "h_sph_m", "dh_m"});
    for (std::size_t k = 0; k < dep.stations.size(); ++k)
      cmp.row({dep.stations[k], dep.h_exp[k], dep.h_num[k], dep.h_num[k] - dep.h_exp[k]});
    // The sourced targets (Bui et al. 2008, data/validation/README.md), with pass flags.
    auto check = [&](const char* key, double v, double target, double tol) {
      sum["checks"][key] = {{"value", v}, {"target", target}, {"tolerance", tol},
                            {"pass", std::isfinite(v) && std::abs(v - target) <= tol}};
    };
    if (in.experiment == "bui2008_a05") {
      check("final_height_m", dep.final_height_m, 0.100, 0.002);
      check("front_2cm_m", dep.front_2cm_m, 0.31, 0.02);
      check("front_1cm_m", dep.front_1cm_m, 0.36, 0.03);
      check("max_surface_deviation_m", dep.max_dh_m, 0.0, 0.005);
      check("surface_error_pd", dep.surface_error_pd, 0.0, 0.08);
      check("failure_line_angle_deg", dep.failure.angle_deg, 33.0, 5.0);
      check("failure_line_foot_m", dep.failure.foot_m, 0.18, 0.02);
    }
    sum["experiment_failure_line"] = {{"x_m", line.x}, {"y_m", line.y}};
  }
  sum["runout_m"] = double(obs.runout);
  sum["final_height_m"] = double(obs.final_height);
  // Front where the deposit is H0/5 thick, by volume in 1 cm bins: resolution independent.
  sum["deposit_front_m"] = double(soil::deposit_front<Real, Dim>(xf, Real(in.dx), Real(in.height / 5), Real(0.01), Real(across)));
  sum["failure_angle_deg"] = std::isfinite(angle) ? nlohmann::json(angle) : nlohmann::json(nullptr);
  // Drucker-Prager only: mu(I) has no single friction angle.
  if (in.model == "drucker_prager") sum["rankine_angle_deg"] = 45 + in.friction / 2;
  // Lube et al. 2005: 1.2 a below a = 2.3 (not 1.8; docs/accuracy.md gives the sources).
  sum["reference_runout_lube_m"] = in.width * (1 + (a < 2.3 ? 1.2 * a : 1.9 * std::pow(a, 2.0 / 3.0)));
  sum["reference_runout_lajeunesse_m"] = in.width * (1 + (a < 3.0 ? 1.8 * a : 2.3 * std::pow(a, 2.0 / 3.0)));
  sum["particles"] = s.size();
  sum["soil_particles"] = s.soil_count();
  sum["steps"] = s.steps();
  sum["neighbour_rebuilds"] = s.rebuilds();
  sum["simulated_s"] = double(s.time());
  sum["run_s"] = run_s;
  sum["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  sum["soil_particle_steps_per_s"] = double(s.steps()) * double(ns) / run_s;
  sum["backend"] = Exec::name;
  sum["threads"] = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  sum["scalar"] = sizeof(Real) == 4 ? "float" : "double";
  sum["kernel"] = Kernel::name;
  sum["h_m"] = double(s.h());
  sum["wave_speed_m_s"] = double(s.wave_speed());
  if (has_ref)
    std::printf("column_collapse: %s: final height %.4f m, front 2 cm %.4f m, 1 cm %.4f m, Pd %.2f %%, max |dh| %.1f mm, failure line %.1f deg foot %.3f m, toe %.3f m\n",
                in.experiment.c_str(), dep.final_height_m, dep.front_2cm_m, dep.front_1cm_m, 100 * dep.surface_error_pd,
                1e3 * dep.max_dh_m, dep.failure.angle_deg, dep.failure.foot_m, dep.toe_m);
  std::printf("column_collapse: runout %.4f m, final height %.4f m, failure angle %.1f deg, %ld steps, %.1f s (%.3g soil particle-steps/s)\n",
              double(obs.runout), double(obs.final_height), angle, s.steps(), run_s, double(s.steps()) * double(ns) / run_s);
}

template <class Kernel, class Model, class Real, int Dim, class... Options>
int simulate(const Inputs& in, sphdem::io::Scene& scene, std::chrono::steady_clock::time_point t_start) {
  using namespace sphdem;
  using S = soil::SoilSolver<Kernel, Model, exec::Tbb, Real, Dim, Options...>;
  S s(solver_params<S, Model>(in));
  const auto x0 = build<Kernel>(s, in);
  const std::string out = scene.out_dir();
  Frames<S, Model, Dim> frames(out, s, x0);
  io::RunCheckpoint ck(scene.checkpoint(), io::soil_meta(s));
  const auto csv = ck.csv("time_series", scene.path("time_series.csv"),
                          {"t", "runout_m", "height_m", "kinetic_J", "vmax_m_s", "dt_s", "failure_angle_deg",
                           "failure_foot_m"});
  // The budget's sweeps and reductions cost about a sixth of a 2D step; a run that does not
  // need the balance leaves them out (the solver then runs its budget-free sweeps).
  std::optional<energy_report::Watch<S>> energy;
  if (in.energy_budget) energy.emplace(s, scene.path("energy.csv"), in.t_end);
  else std::filesystem::remove(scene.path("energy.csv"));  // an earlier run's would pass for this one's
  const double run_s = time_loop(s, in, frames, *csv, x0, ck, energy ? &*energy : nullptr);
  io::Summary sum(scene);
  report<Kernel>(sum, scene.path("profile.csv"), s, in, x0, run_s, t_start);
  if (energy) energy_report::write_keys(sum, energy->finish());
  sum.write();
  ck.finished();
  io::run_plot_script(std::string(SPHDEM_EXAMPLE_DIR) + "/plot_profile.py", scene.out_dir(), {out});
  return 0;
}

template <class Real, int Dim>
int pick_model(const Inputs& in, sphdem::io::Scene& scene, std::chrono::steady_clock::time_point t_start) {
  using namespace sphdem;
  const bool cubic = in.kernel == "cubic_spline";
  const bool c4 = in.kernel == "wendland_c4";
  // Wendland C4: 2D Drucker-Prager without softening or gradient correction only (build time).
  if (c4 && (Dim != 2 || in.model != "drucker_prager" || in.softening != "none" || in.gradient_correction))
    throw std::invalid_argument("resolution.kernel = \"wendland_c4\" is offered for dim = 2, material.model = \"drucker_prager\", "
                                "material.softening = \"none\", without numerics.gradient_correction only");
  if (in.model == "mu_i") {
    // One instantiation (2D, Wendland C2, double): keeps the build time small.
    if (Dim != 2) throw std::invalid_argument("material.model = \"mu_i\" is offered for dim = 2 only");
    if (cubic) throw std::invalid_argument("material.model = \"mu_i\" is offered with resolution.kernel = \"wendland_c2\" only");
    if (in.gradient_correction) throw std::invalid_argument("material.model = \"mu_i\" is offered without numerics.gradient_correction");
    if constexpr (Dim == 2 && std::is_same_v<Real, double>)
      return simulate<kernel::WendlandC2<Dim, Real>, soil::MuI, Real, Dim>(in, scene, t_start);
    throw std::invalid_argument("material.model = \"mu_i\" is offered with numerics.scalar = \"double\" only");
  }
  if constexpr (Dim == 3) {
    // 3D: Wendland C2 only (keeps the number of instantiations, hence build time, small).
    if (cubic) throw std::invalid_argument("resolution.kernel = \"cubic_spline\" is offered for dim = 2 only");
    if (in.softening == "regularised") throw std::invalid_argument("material.softening = \"regularised\" is offered for dim = 2 only");
    if (in.gradient_correction) throw std::invalid_argument("numerics.gradient_correction is offered for dim = 2 only");
    if (in.softening == "exponential")
      return simulate<kernel::WendlandC2<Dim, Real>, soil::DruckerPrager<soil::softening::Exponential>, Real, Dim>(in, scene, t_start);
    return simulate<kernel::WendlandC2<Dim, Real>, soil::DruckerPrager<>, Real, Dim>(in, scene, t_start);
  } else {
    using C2 = kernel::WendlandC2<Dim, Real>;
    using Exp = soil::DruckerPrager<soil::softening::Exponential>;
    if (in.softening == "regularised") {
      if (cubic || in.gradient_correction)
        throw std::invalid_argument("material.softening = \"regularised\" is offered with wendland_c2, without gradient correction");
      return simulate<C2, soil::DruckerPrager<soil::softening::Regularised>, Real, Dim>(in, scene, t_start);
    }
    if (in.gradient_correction) {
      // Double only: keeps the number of instantiations (build time) small.
      if constexpr (std::is_same_v<Real, double>) {
        if (cubic) throw std::invalid_argument("numerics.gradient_correction is offered with wendland_c2 only");
        if (in.softening == "exponential") return simulate<C2, Exp, Real, Dim, soil::option::GradientCorrection>(in, scene, t_start);
        return simulate<C2, soil::DruckerPrager<>, Real, Dim, soil::option::GradientCorrection>(in, scene, t_start);
      } else {
        throw std::invalid_argument("numerics.gradient_correction is offered with numerics.scalar = \"double\" only");
      }
    }
    if (in.softening == "exponential") {
      if (cubic) return simulate<kernel::CubicSpline<Dim, Real>, Exp, Real, Dim>(in, scene, t_start);
      return simulate<C2, Exp, Real, Dim>(in, scene, t_start);
    }
    if (cubic) return simulate<kernel::CubicSpline<Dim, Real>, soil::DruckerPrager<>, Real, Dim>(in, scene, t_start);
    if (c4) return simulate<kernel::WendlandC4<Dim, Real>, soil::DruckerPrager<>, Real, Dim>(in, scene, t_start);
    return simulate<C2, soil::DruckerPrager<>, Real, Dim>(in, scene, t_start);
  }
}

int run(int argc, char** argv) {
  const auto t_start = std::chrono::steady_clock::now();
  auto scene = sphdem::io::Scene::from_args(argc, argv, "column_collapse", kDefaultScene);
  Inputs in;
  in.dim = scene.get<int>("dim", 2);
  in.width = scene.get<double>("column.width", in.width);
  in.height = scene.get<double>("column.height", in.height);
  in.depth = scene.get<double>("column.depth", in.depth);  // used when dim = 3
  in.floor_length = scene.get<double>("column.floor_length", in.floor_length);
  if (!(in.floor_length >= 0)) throw std::invalid_argument("column.floor_length must be >= 0 [m] (0: from the runout laws)");
  in.density = scene.get<double>("material.density", in.density);
  in.young = scene.get<double>("material.young", in.young);
  in.poisson = scene.get<double>("material.poisson", in.poisson);
  in.model = scene.get<std::string>("material.model", in.model);
  if (in.model == "drucker_prager") {
    in.friction = scene.get<double>("material.friction_deg", in.friction);
    in.cohesion = scene.get<double>("material.cohesion", in.cohesion);
    in.dilatancy = scene.get<double>("material.dilatancy_deg", in.dilatancy);
    in.max_dilation = scene.get<double>("material.max_dilation", in.max_dilation);
    in.softening = scene.get<std::string>("material.softening", in.softening);
    if (in.softening == "exponential" || in.softening == "regularised") {
      in.c_res = scene.get<double>("material.cohesion_residual", 0.0);
      in.phi_res = scene.get<double>("material.friction_residual_deg", in.friction);
      in.eta_c = scene.get<double>("material.eta_c", 0.0);
      in.eta_phi = scene.get<double>("material.eta_phi", 0.0);
      if (in.softening == "regularised") in.softening_length = scene.get<double>("material.softening_length", 0.005);
    } else if (in.softening != "none") {
      throw std::invalid_argument("material.softening must be \"none\", \"exponential\" or \"regularised\", got \"" +
                                  in.softening + "\"");
    }
  } else if (in.model == "mu_i") {
    for (const char* k : {"friction_deg", "cohesion", "dilatancy_deg", "max_dilation", "softening", "cohesion_residual",
                          "friction_residual_deg", "eta_c", "eta_phi", "softening_length"})
      if (scene.has(std::string("material.") + k))
        throw std::invalid_argument(std::string("material.") + k + " is a drucker_prager key; material.model = \"mu_i\" reads " +
                                    "material.mu_s, mu_2, i0, grain_diameter and grain_density");
    in.mu_i.mu_s = scene.get<double>("material.mu_s", in.mu_i.mu_s);
    in.mu_i.mu_2 = scene.get<double>("material.mu_2", in.mu_i.mu_2);
    in.mu_i.i0 = scene.get<double>("material.i0", in.mu_i.i0);
    in.mu_i.grain_diameter = scene.get<double>("material.grain_diameter", in.mu_i.grain_diameter);
    in.mu_i.grain_density = scene.get<double>("material.grain_density", in.mu_i.grain_density);
  } else {
    throw std::invalid_argument("material.model must be \"drucker_prager\" or \"mu_i\", got \"" + in.model + "\"");
  }
  in.dx = scene.get<double>("resolution.dx", in.dx);
  in.h_over_dx = scene.get<double>("resolution.h_over_dx", in.h_over_dx);
  in.kernel = scene.get<std::string>("resolution.kernel", in.kernel);
  if (in.kernel != "wendland_c2" && in.kernel != "cubic_spline" && in.kernel != "wendland_c4")
    throw std::invalid_argument("resolution.kernel must be \"wendland_c2\", \"cubic_spline\" or \"wendland_c4\", got \"" + in.kernel +
                                "\"");
  in.t_end = scene.get<double>("time.end", in.t_end);
  in.frames = scene.get<int>("time.frames", in.frames);
  if (in.frames < 1) throw std::invalid_argument("time.frames must be >= 1, got " + std::to_string(in.frames));
  in.cfl = scene.get<double>("numerics.cfl", in.cfl);
  in.visc_alpha = scene.get<double>("numerics.visc_alpha", in.visc_alpha);
  in.skin = scene.get<double>("numerics.skin", in.skin);
  if (!(in.skin >= 0 && in.skin <= 1)) throw std::invalid_argument("numerics.skin must be in [0, 1], got " + std::to_string(in.skin));
  in.energy_budget = scene.get<bool>("numerics.energy_budget", in.energy_budget);
  in.wall_repulsion = scene.get<double>("numerics.wall_repulsion", in.wall_repulsion);
  in.wall_repulsion_range = scene.get<double>("numerics.wall_repulsion_range", in.wall_repulsion_range);
  in.gradient_correction = scene.get<bool>("numerics.gradient_correction", false);
  in.scalar = scene.get<std::string>("numerics.scalar", in.scalar);
  const int threads = scene.get<int>("numerics.threads", 0);
  in.material_name = scene.get<std::string>("material.name", "");
  in.experiment = scene.get<std::string>("reference.experiment", in.experiment);
  if (in.experiment != "none" && in.experiment != "bui2008_a05")
    throw std::invalid_argument("reference.experiment must be \"none\" or \"bui2008_a05\", got \"" + in.experiment + "\"");
  in.move_threshold = scene.get<double>("reference.move_threshold", in.move_threshold);
  if (!(in.move_threshold > 0)) throw std::invalid_argument("reference.move_threshold must be > 0 [m]");
  in.front_thickness = scene.get<double>("reference.front_thickness", in.front_thickness);
  if (!(in.front_thickness > 0)) throw std::invalid_argument("reference.front_thickness must be > 0 [m]");
  scene.checkpoint();  // checkpoint.interval_s: checked here, used in simulate()
  scene.reject_unknown();
  if (in.dim != 2 && in.dim != 3) throw std::invalid_argument("dim must be 2 or 3, got " + std::to_string(in.dim));
  if (in.scalar != "double" && in.scalar != "float")
    throw std::invalid_argument("numerics.scalar must be \"double\" or \"float\", got \"" + in.scalar + "\"");
  if (!(in.t_end > 0)) throw std::invalid_argument("time.end must be > 0");
  if (threads < 0) throw std::invalid_argument("numerics.threads must be >= 0");
  std::unique_ptr<tbb::global_control> gc;
  if (threads > 0) gc = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
  if (in.dim == 2) return in.scalar == "float" ? pick_model<float, 2>(in, scene, t_start) : pick_model<double, 2>(in, scene, t_start);
  if (in.scalar == "float") return pick_model<float, 3>(in, scene, t_start);
  return pick_model<double, 3>(in, scene, t_start);
}

}  // namespace

int main(int argc, char** argv) { return sphdem::io::run_driver("column_collapse", argc, argv, run); }
