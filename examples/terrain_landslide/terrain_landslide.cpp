// Study 2 of Su et al. 2026 on a substitute terrain: a field-scale soil(-rock)
// landslide on a real LiDAR terrain (Tyrol, Land Tirol DGM via AvaFrame; the
// paper's Langjia terrain is not public) running into three free rigid
// buildings (gate house, construction camp, mixing plant).
//
// Model (docs/results.md, "Study 2"): the carried ESRI ASCII crop in a local frame
// (x east, y north, z up); a release lens on it (model::make_release) whose bedrock
// is the terrain itself; SPH Drucker-Prager soil with exponential softening; fixed
// SPH boundary particles under the bedrock (soil side) and the same surface as one
// fixed DEM body (rock and building side, left out of the soil coupling); rocks in
// two size classes (model::place_rock_classes); buildings as free rigid boxes of the
// paper's weights on foundation slabs (model::fit_footing).
//
// This file: scene -> model (host) -> simulate_study (simulate.hpp, one backend per
// program) -> report.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "../common/landslide_inputs.hpp"
#include "study.hpp"
#include "sphdem/io/csv.hpp"
#include "sphdem/io/driver.hpp"
#include "sphdem/io/plot.hpp"
#include "sphdem/model/rock_library.hpp"

using namespace terrain_landslide;

namespace {

#ifdef SPHDEM_EXAMPLE_DIR
const char* kExampleDir = SPHDEM_EXAMPLE_DIR;
#else
const char* kExampleDir = "examples/terrain_landslide";
#endif

const char* kDefaultScene = R"(
# Coarse default (minutes on a 2-core machine): soil dx = 8 m, DEM spacing 3.5 m,
# 30 s. The paper's resolution (particle radius 1.75 m) is resolution.dx = 3.5:
# see paper_resolution.toml.
[resolution]
dx = 8.0
[time]
end = 30.0
[rocks]
content = 0.05
seed = 1
)";

// Soil of study 2: density, peak and residual c / phi from the paper; E, nu,
// psi and the softening rates are our documented choices (docs/results.md).
const SoilDefaults kSoil{2100.0, 100e6, 0.3, 15e3, 29.98, 0.0, 7.5e3, 16.09, 10.0, 10.0};
constexpr double kG = 9.81;

/// Every scene value of the study.
struct Inputs {
  std::string terrain_file;
  double dx = 8;
  int layers = 3;
  model::ReleaseLens lens;
  model::RockClasses rocks;
  double rock_young = 10e9, rock_poisson = 0.25;
  std::string library;
  double building_young = 30e9, building_poisson = 0.2;
  std::vector<Building> buildings;
  RunSettings run;
};

model::ReleaseLens read_lens(const io::Scene& scene) {
  model::ReleaseLens lens;
  const auto c = scene.get_array("slide.center", {435.0, 333.0});
  if (c.size() != 2) throw std::invalid_argument("slide.center must be [x, y] (m, local frame)");
  lens.center = {c[0], c[1]};
  lens.azimuth_deg = scene.get<double>("slide.azimuth_deg", 120.0);
  lens.half_length = 0.5 * scene.get<double>("slide.length", 220.0);
  lens.half_width = 0.5 * scene.get<double>("slide.width", 190.0);
  lens.depth = scene.get<double>("slide.thickness", 70.0);
  lens.exponent = scene.get<double>("slide.shape_exponent", 4.0);
  return lens;
}

void read_rocks(const io::Scene& scene, Inputs& in) {
  auto& ro = in.rocks.base;
  ro.content = scene.get<double>("rocks.content", 0.05);
  ro.seed = static_cast<std::uint64_t>(scene.get<int>("rocks.seed", 1));
  ro.size_min = scene.get<double>("rocks.size_min", 15.0);
  ro.size_max = scene.get<double>("rocks.size_max", 25.0);
  ro.size_definition = model::parse_size_definition(  // as Study 1 (docs/model.md)
      scene.get<std::string>("rocks.size_definition", model::to_string(model::SizeDefinition::AbMean)));
  ro.density = scene.get<double>("rocks.density", 2731.7);  // paper Table 2 (as Study 1)
  in.rocks.large_min = scene.get<double>("rocks.large_size_min", 30.0);
  in.rocks.large_max = scene.get<double>("rocks.large_size_max", 50.0);
  in.rocks.large_fraction = scene.get<double>("rocks.large_fraction", 0.5);
  ro.max_position_tries = scene.get<int>("rocks.max_position_tries", 20000);
  in.rock_young = scene.get<double>("rocks.young", 10e9);
  in.rock_poisson = scene.get<double>("rocks.poisson", 0.25);
  in.library = scene.get<std::string>("rocks.library", model::default_rock_dir().string());
}

/// Paper: gate house weight 9.42e7 N, construction camp 1.28e9 N, mixing plant 117 m
/// from the front (weight not printed: ours). Sizes and positions are ours.
std::vector<Building> read_buildings(const io::Scene& scene) {
  const std::vector<Building> defaults = {{"gate_house", 15.0, -40.0, {20, 15, 12}, 9.42e7, 0, {}, -1},
                                          {"camp", 75.0, 60.0, {60, 40, 20}, 1.28e9, 0, {}, -1},
                                          {"mixing_plant", 117.0, -50.0, {30, 20, 15}, 2.1e8, 0, {}, -1}};
  std::vector<Building> out;
  for (const auto& d : defaults) {
    Building b = d;
    const std::string k = "buildings." + d.name + ".";
    b.distance = scene.get<double>(k + "distance", d.distance);
    b.offset = scene.get<double>(k + "offset", d.offset);
    const auto sz = scene.get_array(k + "size", {d.size.x(), d.size.y(), d.size.z()});
    if (sz.size() != 3 || !(sz[0] > 0 && sz[1] > 0 && sz[2] > 0))
      throw std::invalid_argument(k + "size must be [along, across, height] > 0 (m)");
    b.size = {sz[0], sz[1], sz[2]};
    b.weight = scene.get<double>(k + "weight_n", d.weight);
    b.yaw_deg = scene.get<double>(k + "yaw_deg", d.yaw_deg);
    if (!(b.weight > 0)) throw std::invalid_argument(k + "weight_n must be > 0");
    if (scene.get<bool>(k + "enabled", true)) out.push_back(b);
  }
  return out;
}

Inputs read_inputs(const io::Scene& scene) {
  Inputs in;
  in.terrain_file = scene.get<std::string>(
      "terrain.file", (std::filesystem::path(kExampleDir) / "terrain" / "avaWog_landslide.asc").string());
  in.dx = scene.get<double>("resolution.dx", 8.0);
  in.layers = scene.get<int>("resolution.boundary_layers", 3);
  in.lens = read_lens(scene);
  read_rocks(scene, in);
  in.building_young = scene.get<double>("buildings.young", 30e9);
  in.building_poisson = scene.get<double>("buildings.poisson", 0.2);
  in.buildings = read_buildings(scene);
  // Contact e = 0.5 at 30 m/s: the flow's peak speed, ours and the paper's (docs/theory/dem.md).
  in.run = run_settings(scene, kSoil, in.dx, 30.0, 1.0, 15, 0.05, kSoilGradientDefault, 30.0);
  // Runout at a fixed depth: soil 5 m deep over a 20 m disk (above the coarsest spacing of the
  // convergence study, 14 m; the slide is 70 m thick).
  in.run.deposit.radius = scene.get<double>("output.deposit_radius", 20.0);
  in.run.deposit.thickness = scene.get<double>("output.deposit_thickness", 5.0);
  scene.reject_unknown();
  if (!(in.dx > 0)) throw std::invalid_argument("resolution.dx must be > 0, got " + std::to_string(in.dx));
  validate(in.run);
  const double content = in.rocks.base.content;
  if (!(content >= 0 && content <= 0.3))
    throw std::invalid_argument("rocks.content must be in [0, 0.3] (a fraction), got " + std::to_string(content));
  if (!(in.rocks.large_fraction >= 0 && in.rocks.large_fraction <= 1))
    throw std::invalid_argument("rocks.large_fraction must be in [0, 1]");
  const auto& l = in.lens;
  if (!(l.half_length > 0 && l.half_width > 0 && l.depth > 0 && l.exponent > 0))
    throw std::invalid_argument("slide.length, slide.width, slide.thickness and slide.shape_exponent must be > 0");
  return in;
}

/// Rocks as DEM bodies, and the soil lattice around them.
void add_rocks_and_soil(Model& m, const Inputs& in) {
  std::vector<model::RockInstance> rocks;
  const auto mass = m.release.mass();
  if (in.rocks.base.content > 0)  // rock surface 0.5 dx from bedrock, terrain and other rocks
    rocks = model::place_rock_classes(mass, model::load_rock_library(in.library), in.rocks, 0.5 * in.dx, m.dx);
  for (auto& r : rocks) m.rock_volume += r.part.props.volume;
  const auto fill = model::fill_soil(mass, rocks, in.dx);
  m.soil = fill.soil;
  m.body_sites = fill.body_sites;
  m.rock_particles = fill.rock_particles;
  for (std::size_t k = 0; k < rocks.size(); ++k) {
    dem::BodySpec b;
    b.name = "rock_" + std::to_string(k);
    b.particles = rocks[k].part.fill;
    b.particle_radius = 0.5 * m.dx;
    b.mass = rocks[k].part.props.mass;
    b.com = rocks[k].part.props.centroid;
    b.inertia = rocks[k].part.props.inertia;
    b.young = in.rock_young;
    b.poisson = in.rock_poisson;
    m.rocks.push_back(b);
  }
}

/// Buildings on their footings beyond the lens's downslope tip, and the terrain body
/// without the particles under the slabs.
void add_terrain_and_buildings(Model& m, const Inputs& in) {
  const auto& lens = m.release.lens;
  const Eigen::Vector2d d2 = lens.dir(), l2 = lens.lateral();
  std::vector<model::Footing> footings;
  m.buildings = in.buildings;
  for (auto& B : m.buildings) {
    const double yaw = std::atan2(d2.y(), d2.x()) + B.yaw_deg * M_PI / 180;
    const Eigen::Vector2d c = lens.center + d2 * (lens.half_length + B.distance + 0.5 * B.size.x()) + l2 * B.offset;
    B.footing = model::fit_footing(m.release.bed, c, yaw, B.size, 2 * m.dx, B.name);
    footings.push_back(B.footing);
  }
  m.terrain.name = "terrain";
  m.terrain.particles = model::terrain_particles(m.release.bed, m.dx, 2, footings, m.dx);
  m.terrain.particle_radius = 0.5 * m.dx;
  m.terrain.fixed = true;
  m.terrain.young = in.rock_young;
  m.terrain.poisson = in.rock_poisson;
  m.terrain.com = Eigen::Vector3d::Zero();
  m.building_young = in.building_young;
  m.building_poisson = in.building_poisson;
  for (std::size_t k = 0; k < m.buildings.size(); ++k) {
    auto& B = m.buildings[k];
    dem::BodySpec b = model::building_on(B.footing, B.size, B.weight, kG, m.dx, B.name);
    b.young = in.building_young;
    b.poisson = in.building_poisson;
    B.id = static_cast<int>(m.rocks.size() + 1 + k);
    const auto& o = B.footing.slab.origin;
    std::fprintf(stderr, "[terrain_landslide] %s: %zu particles, mass %.3g kg, ground slope %.1f deg at (%.0f, %.0f)\n",
                 B.name.c_str(), b.particles.size(), b.mass, B.footing.slope_deg, o.x(), o.y());
    m.building_bodies.push_back(b);
  }
}

/// DEM sub-step: t_c / 50 of the stiffest likely contact (the lightest body on the
/// terrain at 40 m/s, particle against particle: R* = r / 2).
double dem_substep(const Model& m, const Inputs& in) {
  double m_light = 1e300;
  for (const auto& b : m.rocks) m_light = std::min(m_light, b.mass);
  for (const auto& b : m.building_bodies) m_light = std::min(m_light, b.mass);
  const double e_star = 1.0 / ((1 - in.rock_poisson * in.rock_poisson) / in.rock_young +
                               (1 - in.building_poisson * in.building_poisson) / std::max(in.rock_young, in.building_young));
  return m_light < 1e300 ? Contact::contact_time(e_star, 0.25 * m.dx, m_light, 40.0) / 50 : 0.0;
}

Model build_model(const Inputs& in) {
  geometry::Raster bed = geometry::read_raster(in.terrain_file);
  geometry::to_local(bed);
  const auto t_build = std::chrono::steady_clock::now();
  Model m;
  m.dx = in.dx;  // DEM particles share the soil lattice (paper: one radius, 1.75 m)
  m.release = model::make_release(std::move(bed), in.lens, in.terrain_file);
  const auto& r = m.release;
  std::fprintf(stderr,
               "[terrain_landslide] terrain %s: %d x %d cells of %.3g m; slide %.0f x %.0f m, thickness %.0f m, volume %.4g m3; "
               "mean downslope azimuth %.1f deg (flow set to %.1f)\n",
               in.terrain_file.c_str(), r.top.ncols, r.top.nrows, r.top.cell, 2 * in.lens.half_length,
               2 * in.lens.half_width, in.lens.depth, r.volume, r.downslope_azimuth_deg, in.lens.azimuth_deg);
  add_rocks_and_soil(m, in);
  m.wall = model::terrain_wall(m.release.bed, in.dx, in.layers);
  add_terrain_and_buildings(m, in);
  m.dem_dt = dem_substep(m, in);
  m.build_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_build).count();
  std::fprintf(stderr, "[terrain_landslide] model built in %.2f s\n", m.build_wall_s);
  return m;
}

/// terrain_grid.csv (every ~5 m) and buildings.csv (footprints) for the pictures.
void write_layout(const io::Scene& scene, const Model& m) {
  const auto& bed = m.release.bed;
  const auto& top = m.release.top;
  io::CsvWriter g(scene.path("terrain_grid.csv"), {"x", "y", "z", "z_top"});
  const int step = std::max(1, static_cast<int>(std::lround(5.0 / top.cell)));
  for (int j = 0; j < top.nrows; j += step)
    for (int i = 0; i < top.ncols; i += step) {
      const double z = bed.at(i, j), zt = top.at(i, j);
      g.row({bed.x0 + i * bed.cell, bed.y0 + j * bed.cell, std::isnan(z) ? -9999.0 : z, std::isnan(zt) ? -9999.0 : zt});
    }
  io::CsvWriter b(scene.path("buildings.csv"), {"name", "id", "x0", "y0", "x1", "y1", "x2", "y2", "x3", "y3", "weight_n"});
  for (const auto& B : m.buildings) {
    std::vector<std::string> row = {B.name, std::to_string(B.id)};
    for (int k : {0, 1, 2, 3})
      for (int d : {0, 1}) row.push_back(io::format_number("%.3f", B.footing.corners[k][d]));
    row.push_back(io::format_number("%.6g", B.weight));
    b.row_text(row);
  }
}

void report_building(io::Summary& summary, const Building& B, const BuildingResult& r) {
  nlohmann::json j;
  j["peak_impact_force_n"] = r.peak_force;
  j["peak_impact_time_s"] = r.peak_time;
  j["peak_impact_force_step_n"] = r.step.step_force;
  j["peak_impact_force_step_time_s"] = r.step.step_time;
  j["peak_impact_force_mean02_n"] = r.step.mean_force;  // output.force_mean_window, default 0.2 s
  j["peak_impact_force_mean02_time_s"] = r.step.mean_time;
  // The impact force as the paper defines it: the slide's load on the building (soil + rock
  // contacts); peak_impact_force_* above are its net force M dV/dt.
  write_peaks(j, "peak_impact_load", r.load);
  j["impact_load_last1s_n"] = r.load.last_mean;
  j["peak_load_over_weight"] = r.load.force / B.weight;
  write_peaks(j, "peak_support", r.support);
  write_peaks(j, "peak_impact_load_soil", r.load_soil);  // the load's parts, each with its own peak
  write_peaks(j, "peak_impact_load_rock", r.load_rock);
  j["weight_n"] = B.weight;
  j["peak_over_weight"] = r.peak_force / B.weight;
  j["displacement_m"] = r.displacement;
  j["peak_soil_force_n"] = r.peak_soil_force;
  j["peak_soil_force_time_s"] = r.peak_soil_force_time;
  j["peak_soil_force_over_weight"] = r.peak_soil_force / B.weight;
  j["distance_from_front_m"] = B.distance;
  j["ground_slope_deg"] = B.footing.slope_deg;
  j["two_peaks_t_s"] = r.two_peaks_t;  // the two largest local maxima at least 2 s apart
  j["two_peaks_f_n"] = r.two_peaks_f;
  summary["buildings"][B.name] = j;
  summary[B.name + "_peak_impact_force_n"] = r.peak_force;
  summary[B.name + "_peak_impact_load_n"] = r.load.force;
  summary[B.name + "_peak_over_weight"] = r.peak_force / B.weight;
  summary[B.name + "_peak_soil_force_n"] = r.peak_soil_force;
}

void report(io::Summary& summary, const Model& m, const Inputs& in, const Result& r) {
  summary["runout_m"] = r.front1 - r.front0;
  summary["runout_at_thickness_m"] = r.front_thick - r.front0;
  summary["deposit_thickness_m"] = in.run.deposit.thickness;
  summary["deposit_radius_m"] = in.run.deposit.radius;
  summary["force_mean_window_s"] = in.run.force_mean_window;
  summary["force_peaks_from_s"] = in.run.force_peaks_from;
  summary["stage_timing"] = in.run.stage_timing;  // output.stage_timing: stage_ms_per_step below
  summary["front_initial_m"] = r.front0;
  summary["front_final_m"] = r.front1;
  summary["max_speed_mps"] = r.max_speed;  // soil on the terrain and rocks
  summary["building_max_speed_mps"] = r.building_max_speed;
  summary["soil_speed_5th_mps"] = r.soil_speed_5th;  // 5th-largest per-particle peak speed
  summary["lost_particles"] = r.lost;
  summary["slide_volume_m3"] = m.release.volume;
  summary["slide_downslope_azimuth_deg"] = m.release.downslope_azimuth_deg;
  summary["rock_content_achieved"] = m.rock_volume / m.release.volume;
  summary["rock_content_particles"] = m.body_sites ? static_cast<double>(m.rock_particles) / m.body_sites : 0.0;
  summary["rocks"] = m.rocks.size();
  double peak_all = 0, step_all = 0, load_all = 0, load_step_all = 0;
  for (std::size_t k = 0; k < m.buildings.size(); ++k) {
    report_building(summary, m.buildings[k], r.buildings[k]);
    peak_all = std::max(peak_all, r.buildings[k].peak_force);
    step_all = std::max(step_all, r.buildings[k].step.step_force);
    load_all = std::max(load_all, r.buildings[k].load.force);
    load_step_all = std::max(load_step_all, r.buildings[k].load.step_force);
  }
  summary["peak_impact_force_n"] = peak_all;
  summary["peak_impact_force_step_n"] = step_all;
  summary["peak_impact_load_n"] = load_all;
  summary["peak_impact_load_step_n"] = load_step_all;
  summary["model_wall_s"] = m.build_wall_s;
  write_run_keys(summary, r.stats);
  summary["terrain_dem_particles"] = m.terrain.particles.size();
  const auto& o = m.release.top.origin;
  summary["terrain_origin_world"] = {o.x(), o.y(), o.z()};
}

int run(int argc, char** argv) {
  const auto t_start = std::chrono::steady_clock::now();
  const auto scene = io::Scene::from_args(argc, argv, "terrain_landslide", kDefaultScene);
  const BackendScope backend;  // SPHDEM_THREADS (TBB build)
  const Inputs in = read_inputs(scene);
  const Model m = build_model(in);
  write_layout(scene, m);
  io::Summary summary(scene);
  const Result r = simulate_study(m, in.run, [&](double t, long steps) {
    summary["simulated_s"] = t;
    summary["steps"] = steps;
    summary.write();  // partial results survive a killed run
  });
  report(summary, m, in, r);
  const std::string broken = energy_report::write_gates(summary, r.stats.energy, in.run.gates);
  // + model building and settling
  summary["total_wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  summary.write();
  io::run_plot_script((std::filesystem::path(kExampleDir) / "plot_terrain_landslide.py").string(), scene.out_dir(),
                      {scene.out_dir(), std::to_string(in.dx)});
  std::printf("terrain_landslide: runout %.4g m, max speed %.3g m/s", r.front1 - r.front0, r.max_speed);
  for (std::size_t k = 0; k < m.buildings.size(); ++k)
    std::printf(", %s peak load %.3g N (%.3g x weight; net force %.3g N)", m.buildings[k].name.c_str(),
                r.buildings[k].load.force, r.buildings[k].load.force / m.buildings[k].weight, r.buildings[k].peak_force);
  std::printf("\n");
  return energy_report::gate_status("terrain_landslide", broken, in.run.gates);
}

}  // namespace

int main(int argc, char** argv) { return io::run_driver("terrain_landslide", argc, argv, run); }
