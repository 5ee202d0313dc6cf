// Study 1 of Su et al. 2026: a 3D soil(-rock) slope slides along its Bishop
// critical slip surface and hits a free concrete house 4 m beyond the toe.
//
// Model: model::default_paper_slope() (FS 1.00, sliding body 334.84 m3) filled
// by model::build_mixture (rocks at rocks.content); soil = SPH Drucker-Prager
// with exponential softening; rocks and house = rigid DEM clumps with Hertz
// contact (delta^(1/2) damping, tanh friction); bedrock under the body and the
// ground = fixed SPH boundary particles for the soil and planar DEM walls for
// the bodies. Observables and their definitions: docs/results.md.
//
// This file: scene -> model (host) -> simulate_study (simulate.hpp, one backend per
// program) -> report.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "../common/landslide_inputs.hpp"
#include "study.hpp"
#include "sphdem/io/driver.hpp"
#include "sphdem/io/plot.hpp"
#include "sphdem/model/mixture.hpp"
#include "sphdem/model/rock_library.hpp"
#include "sphdem/model/slope_layout.hpp"

using namespace slope_house;

namespace {

#ifdef SPHDEM_EXAMPLE_DIR
const char* kExampleDir = SPHDEM_EXAMPLE_DIR;
#else
const char* kExampleDir = "examples/slope_house";
#endif

const char* kDefaultScene = R"(
# Coarse default: about ten minutes on a 2-core machine. The paper's
# resolution (particle radius 0.15 m) is resolution.dx = 0.3.
[resolution]
dx = 0.6
[time]
end = 10.0
settle = 0.5
[slope]
# "channel": the section extruded between free-slip side walls; "open": the same slide
# cut into a slope that goes on beside it (slope.margin m of ground each side, default 8).
layout = "channel"
[rocks]
content = 0.10
seed = 1
size_min = 1.5
size_max = 2.5
)";

// Soil of study 1: density, c and phi from the paper; E, nu, psi and the
// softening law are our documented choices (docs/results.md).
const SoilDefaults kSoil{2000.0, 20e6, 0.3, 10e3, 21.3, 0.0, 3e3, 16.0, 20.0, 20.0};

/// Every scene value of the study.
struct Inputs {
  double dx = 0.6;
  int boundary_layers = 4;
  double side_wall_height = 3;
  model::SlopeLayout layout = model::SlopeLayout::Channel;
  double margin = 8;  ///< open layout: ground beyond each side of the slide (m)
  model::RockOptions rocks;
  double rock_young = 10e9, rock_poisson = 0.25;
  std::string library;
  double house_young = 30e9, house_poisson = 0.2;
  model::HouseSpec house;    ///< size, place and density (the paper gives none; our 3 x 4 x 3 m default)
  bool house_fixed = false;  ///< an anchored house: the load the slide can put on it, nothing moves
  double dem_steps_per_contact = 250;
  RunSettings run;
};

Inputs read_inputs(const io::Scene& scene) {
  Inputs in;
  in.dx = scene.get<double>("resolution.dx", 0.6);
  // Layers deep enough to cover the kernel support (2h = 3 dx) below the base.
  in.boundary_layers = scene.get<int>("resolution.boundary_layers", 4);
  in.side_wall_height = scene.get<double>("resolution.side_wall_height", 3.0);
  in.layout = model::parse_slope_layout(scene.get<std::string>("slope.layout", "channel"));
  if (in.layout == model::SlopeLayout::Channel && scene.has("slope.margin"))
    throw std::invalid_argument("slope.margin applies to slope.layout = \"open\" only");
  // 8 m each side: the coarse open runs spread less than that sideways (docs/model.md).
  in.margin = scene.get<double>("slope.margin", 8.0);
  auto& ro = in.rocks;
  ro.content = scene.get<double>("rocks.content", 0.10);
  ro.seed = static_cast<std::uint64_t>(scene.get<int>("rocks.seed", 1));
  ro.size_min = scene.get<double>("rocks.size_min", 1.5);
  ro.size_max = scene.get<double>("rocks.size_max", 2.5);
  // (a + b) / 2 of the principal extents: the paper's 18 rocks at 10 % (docs/model.md).
  ro.size_definition = model::parse_size_definition(
      scene.get<std::string>("rocks.size_definition", model::to_string(model::SizeDefinition::AbMean)));
  ro.density = scene.get<double>("rocks.density", 2731.7);
  // Clearance between rocks and to the body's surfaces; < 0: half a particle spacing.
  // The default body is thin (about 3 m deep) for 1.5-2.5 m rocks: a clearance of half a
  // coarse spacing leaves no room for 15 %, so the default is 0.1 m.
  ro.gap = scene.get<double>("rocks.gap", 0.1);
  in.rock_young = scene.get<double>("rocks.young", 10e9);
  in.rock_poisson = scene.get<double>("rocks.poisson", 0.25);
  in.library = scene.get<std::string>("rocks.library", model::default_rock_dir().string());
  in.house_young = scene.get<double>("house.young", 30e9);
  in.house_poisson = scene.get<double>("house.poisson", 0.2);
  const model::HouseSpec hs;
  in.house.length = scene.get<double>("house.length", hs.length);
  in.house.width = scene.get<double>("house.width", hs.width);
  in.house.height = scene.get<double>("house.height", hs.height);
  in.house.gap_from_toe = scene.get<double>("house.gap_from_toe", hs.gap_from_toe);
  in.house.density = scene.get<double>("house.density", hs.density);
  in.house_fixed = scene.get<bool>("house.fixed", false);
  // DEM sub-steps per Hertz contact time: 50 let rocks gain speed in rock-house impacts.
  in.dem_steps_per_contact = scene.get<double>("numerics.dem_steps_per_contact", 250.0);
  // Contact e = 0.5 at 3 m/s: the fastest rock of the coarse default (docs/theory/dem.md).
  in.run = run_settings(scene, kSoil, in.dx, 10.0, 0.5, 10, 0.02, kSoilGradientDefault, 3.0);
  // Runout at a fixed depth: soil 0.5 m deep over a 2 m disk (above the coarsest spacing of
  // the convergence study, 1.2 m, so a few particles set it there too).
  in.run.deposit.radius = scene.get<double>("output.deposit_radius", 2.0);
  in.run.deposit.thickness = scene.get<double>("output.deposit_thickness", 0.5);
  scene.reject_unknown();
  if (!(in.dx > 0)) throw std::invalid_argument("resolution.dx must be > 0, got " + std::to_string(in.dx));
  if (in.layout == model::SlopeLayout::Open && !(in.margin >= in.boundary_layers * in.dx))
    throw std::invalid_argument("slope.margin must be >= resolution.boundary_layers x resolution.dx (" +
                                std::to_string(in.boundary_layers * in.dx) + " m), got " + std::to_string(in.margin));
  validate(in.run);
  for (const auto& [key, v] : {std::pair<const char*, double>{"house.length", in.house.length},
                               {"house.width", in.house.width}, {"house.height", in.house.height},
                               {"house.density", in.house.density}})
    if (!(v > 0)) throw std::invalid_argument(std::string(key) + " must be > 0, got " + std::to_string(v));
  if (!(in.house.gap_from_toe >= 0))
    throw std::invalid_argument("house.gap_from_toe must be >= 0 m, got " + std::to_string(in.house.gap_from_toe));
  if (!(ro.content >= 0 && ro.content <= 0.3))
    throw std::invalid_argument("rocks.content must be in [0, 0.3] (a fraction), got " + std::to_string(ro.content));
  if (!(in.dem_steps_per_contact >= 10))
    throw std::invalid_argument("numerics.dem_steps_per_contact must be >= 10 (t_c / dt of the DEM sub-step)");
  return in;
}

/// Soil, bedrock and side-wall particles, and the free-slip end wall 25 m beyond the toe
/// that keeps soil and rocks getting that far on the bedrock (the real ground goes on). The
/// open layout has no side walls: the stable slope's ground and scarps beside the slide
/// (model/slope_layout.hpp), and the end wall across the whole ground.
void add_particles(Model& m, const model::MixtureModel& M, const std::vector<Eigen::Vector2d>& base, const Inputs& in,
                   double x_min) {
  m.soil = M.soil;
  for (const auto& p : M.boundary) {
    m.bedrock.push_back(p);
    m.bedrock_normals.push_back(model::nearest_segment_normal(base, p));
  }
  for (const auto& p : M.walls) {
    if (p.z() > m.slope.section.surface(p.x()) + in.side_wall_height) continue;  // soil never gets there
    m.sides.push_back(p);
    m.side_normals.push_back(Point(0, p.y() < 0 ? 1 : -1, 0));
  }
  const double x_end = m.slope.section.surface.x_max(), dx = in.dx;
  const int n = in.boundary_layers;
  double y0 = -(n - 0.5) * dx, y1 = M.width + n * dx;
  if (in.layout == model::SlopeLayout::Open) {
    const auto g = model::open_ground_particles(m.slope, M.body, dx, n, in.margin, x_min, x_end);
    m.bedrock.insert(m.bedrock.end(), g.ground.begin(), g.ground.end());
    m.bedrock_normals.insert(m.bedrock_normals.end(), g.ground_normals.begin(), g.ground_normals.end());
    m.sides = g.scarps;
    m.side_normals = g.scarp_normals;
    // Across the ground only: soil beyond it is outside every wall, which the leak gate counts.
    y0 = 1e300, y1 = -1e300;
    for (const auto& p : g.ground) y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y() + 0.5 * dx);
  }
  for (int i = 0; i < n; ++i)
    for (double y = y0; y < y1; y += dx)
      for (double z = -(n - 0.5) * dx; z < in.side_wall_height; z += dx) m.end_wall.emplace_back(x_end + (i + 0.5) * dx, y, z);
}

dem::BodySpec part_body(const model::RigidPart& part, double r, double young, double poisson, bool building,
                        const std::string& name, bool fixed = false) {
  dem::BodySpec b;
  b.fixed = fixed;
  b.name = name;
  b.particles = part.fill;
  b.particle_radius = r;
  b.mass = part.props.mass;
  b.com = part.props.centroid;
  b.inertia = part.props.inertia;
  b.young = young;
  b.poisson = poisson;
  b.building = building;
  return b;
}

/// Rocks and house as DEM bodies, the bedrock as DEM wall segments, end and side walls (open
/// layout: model::open_dem_walls and the end wall), and
/// the DEM sub-step: t_c / numerics.dem_steps_per_contact of the stiffest likely contact (a
/// light rock on the house at 10 m/s, particle against particle: R* = r / 2).
void add_bodies(Model& m, const model::MixtureModel& M, const std::vector<Eigen::Vector2d>& base, const Inputs& in,
                double x_min) {
  const double r = 0.5 * in.dx;
  double rock_mass_min = 1e300;
  for (std::size_t k = 0; k < M.rocks.size(); ++k) {
    m.bodies.push_back(part_body(M.rocks[k].part, r, in.rock_young, in.rock_poisson, false, "rock_" + std::to_string(k)));
    rock_mass_min = std::min(rock_mass_min, M.rocks[k].part.props.mass);
  }
  m.house_id = static_cast<int>(m.bodies.size());
  m.bodies.push_back(part_body(*M.house, r, in.house_young, in.house_poisson, true, "house", in.house_fixed));
  const double x_end = m.slope.section.surface.x_max();
  if (in.layout == model::SlopeLayout::Open) {
    for (const auto& w : model::open_dem_walls(m.slope, M.body, base, in.margin, x_min, x_end, r))
      m.walls.push_back({w.origin, w.normal, w.half_u, w.half_w, w.u});
    m.walls.push_back({Eigen::Vector3d(x_end, 0, 0), Eigen::Vector3d(-1, 0, 0)});
  } else {
    for (std::size_t i = 0; i + 1 < base.size(); ++i) {
      const Eigen::Vector2d a = base[i], b = base[i + 1];
      const Eigen::Vector2d t = (b - a).normalized();
      const Eigen::Vector3d mid(0.5 * (a.x() + b.x()), 0.5 * M.width, 0.5 * (a.y() + b.y()));
      m.walls.push_back({mid, Eigen::Vector3d(-t.y(), 0, t.x()), 0.5 * (b - a).norm(), 0.5 * M.width + 4 * in.dx,
                         Eigen::Vector3d(t.x(), 0, t.y())});
    }
    m.walls.push_back({Eigen::Vector3d(x_end, 0, 0), Eigen::Vector3d(-1, 0, 0)});
    m.walls.push_back({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 1, 0)});
    m.walls.push_back({Eigen::Vector3d(0, M.width, 0), Eigen::Vector3d(0, -1, 0)});
  }
  const double e_house = 1.0 / ((1 - in.rock_poisson * in.rock_poisson) / in.rock_young +
                                (1 - in.house_poisson * in.house_poisson) / in.house_young);
  const double m_light = std::min(rock_mass_min, M.house->props.mass);
  m.dem_dt = Contact::contact_time(e_house, 0.5 * r, 0.5 * m_light, 10.0) / in.dem_steps_per_contact;
}

/// The paper's slope filled with soil and rocks (model::build_mixture), bedrock only where
/// soil can go: from just behind the body to the end of the section.
Model build_model(const Inputs& in, model::MixtureModel& M) {
  const auto t_build = std::chrono::steady_clock::now();
  Model m;
  m.slope = model::default_paper_slope();
  *m.slope.house = in.house;
  // Between the side walls the house must fit the channel (it may fill it).
  if (in.layout == model::SlopeLayout::Channel && in.house.width > m.slope.width)
    throw std::invalid_argument("house.width (" + std::to_string(in.house.width) + " m) is wider than the channel (" +
                                std::to_string(m.slope.width) + " m); use slope.layout = \"open\" for a wider house");
  m.slope.soil_density = in.run.soil.density;
  model::ParticleOptions po;
  po.dx = in.dx;
  po.boundary_layers = in.boundary_layers;
  po.side_walls = in.layout == model::SlopeLayout::Channel;
  po.x_min = std::max(m.slope.section.surface.x_min(), m.slope.body().x_entry() - 4 * in.dx);
  po.x_max = m.slope.section.surface.x_max();
  const model::RockLibrary lib = model::load_rock_library(in.library);
  std::fprintf(stderr, "[slope_house] building the model (dx = %g m, rock content %g, %s layout)\n", in.dx,
               in.rocks.content, in.layout == model::SlopeLayout::Open ? "open" : "channel");
  M = model::build_mixture(m.slope, lib, in.rocks, po);
  const auto base = model::bedrock_polyline(m.slope, M.body);
  add_particles(m, M, base, in, po.x_min);
  add_bodies(m, M, base, in, po.x_min);
  // With the spring (coupling.soil_gradient = false) its default is 0.1 E_soil dx: the
  // coupling's own E_soil dx ejected soil between a rock and the house at 40-50 m/s.
  m.spring_default = 0.1 * in.run.soil.material.young * in.dx;
  m.build_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_build).count();
  std::fprintf(stderr, "[slope_house] model built in %.2f s\n", m.build_wall_s);
  return m;
}

void report(io::Summary& summary, const Model& m, const model::MixtureModel& M, const Inputs& in, const Result& r) {
  const auto& slope = m.slope;
  summary["peak_impact_force_n"] = r.peak_force;
  summary["peak_impact_time_s"] = r.peak_time;
  summary["peak_impact_force_step_n"] = r.step.step_force;
  summary["peak_impact_force_step_time_s"] = r.step.step_time;
  summary["peak_impact_force_mean02_n"] = r.step.mean_force;  // output.force_mean_window, default 0.2 s
  summary["peak_impact_force_mean02_time_s"] = r.step.mean_time;
  // The impact force as the paper defines it: the slide's load on the house (soil + rock
  // contacts); peak_impact_force_* above are the house's net force M dV/dt.
  write_peaks(summary, "peak_impact_load", r.load);
  summary["impact_load_last1s_n"] = r.load.last_mean;
  write_peaks(summary, "peak_support", r.support);
  // The load's parts, each with its own peak (they need not peak together): a rock strike
  // shows in the rock part.
  write_peaks(summary, "peak_impact_load_soil", r.load_soil);
  write_peaks(summary, "peak_impact_load_rock", r.load_rock);
  summary["force_mean_window_s"] = in.run.force_mean_window;
  summary["force_peaks_from_s"] = in.run.force_peaks_from;
  summary["stage_timing"] = in.run.stage_timing;  // output.stage_timing: stage_ms_per_step below
  summary["runout_at_thickness_m"] = r.front_thick - slope.toe_x;
  summary["deposit_thickness_m"] = in.run.deposit.thickness;
  summary["deposit_radius_m"] = in.run.deposit.radius;
  summary["runout_m"] = r.front - slope.toe_x;
  summary["front_x_m"] = r.front;
  summary["escaped_particles"] = r.escaped;
  summary["toe_x_m"] = slope.toe_x;
  summary["max_speed_mps"] = r.max_speed;
  summary["soil_speed_p99_max_mps"] = r.speed_p99_max;
  summary["house_displacement_m"] = r.house_displacement;
  summary["house_tilt_deg"] = r.house_tilt_deg;
  summary["house_mass_kg"] = M.house->props.mass;
  summary["house_fixed"] = in.house_fixed;
  summary["rock_content_target"] = in.rocks.content;
  summary["rock_content_achieved"] = M.content_mesh;
  summary["rock_content_particles"] = M.content_particles;
  summary["rocks"] = M.rocks.size();
  summary["body_volume_m3"] = M.body_volume;
  summary["slope_width_m"] = M.width;
  summary["slope_layout"] = in.layout == model::SlopeLayout::Open ? "open" : "channel";
  // Across y: the slide is [0, slope_width_m]; the ground the soil can spread on.
  summary["ground_y_m"] = in.layout == model::SlopeLayout::Open ? std::vector<double>{-in.margin, M.width + in.margin}
                                                                : std::vector<double>{0.0, M.width};
  summary["boundary_particles"] = m.bedrock.size() + m.sides.size() + m.end_wall.size();
  const auto hb = slope.house_box();
  summary["house_box_m"] = {hb.lo.x(), hb.lo.y(), hb.lo.z(), hb.hi.x(), hb.hi.y(), hb.hi.z()};
  summary["factor_of_safety"] = slope.factor_of_safety();
  summary["model_wall_s"] = m.build_wall_s;
  write_run_keys(summary, r.stats);
}

int run(int argc, char** argv) {
  const auto scene = io::Scene::from_args(argc, argv, "slope_house", kDefaultScene);
  const BackendScope backend;  // SPHDEM_THREADS (TBB build)
  const Inputs in = read_inputs(scene);
  model::MixtureModel M;
  const Model m = build_model(in, M);
  io::Summary summary(scene);
  const Result r = simulate_study(m, in.run, [&](double t, long steps) {
    summary["simulated_s"] = t;
    summary["steps"] = steps;
    summary.write();  // partial results survive a killed run
  });
  report(summary, m, M, in, r);
  const std::string broken = energy_report::write_gates(summary, r.stats.energy, in.run.gates);
  summary.write();
  const double x_end = m.slope.section.surface.x_max();
  io::run_plot_script((std::filesystem::path(kExampleDir) / "plot_slope_house.py").string(), scene.out_dir(),
                      {scene.out_dir(), std::to_string(m.slope.toe_x), std::to_string(x_end), std::to_string(r.z_floor)});
  // A run that ends before the slide reaches the house has no load and so no peak time.
  if (r.load.force > 0)
    std::printf("slope_house: peak impact load %.4g kN at t = %.3g s (held %.4g kN over the last second; ",
                r.load.force / 1e3, r.load.time, r.load.last_mean / 1e3);
  else
    std::printf("slope_house: no load on the house yet (");
  std::printf("net force peak %.4g kN at t = %.3g s), runout %.3g m beyond the toe, max speed %.3g m/s\n",
              r.peak_force / 1e3, r.peak_time, r.front - m.slope.toe_x, r.max_speed);
  return energy_report::gate_status("slope_house", broken, in.run.gates);
}

}  // namespace

int main(int argc, char** argv) { return io::run_driver("slope_house", argc, argv, run); }
