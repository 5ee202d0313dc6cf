// Study 1 of Su et al. 2026: a 3D soil(-rock) slope slides along its Bishop
// critical slip surface and hits a free concrete house 4 m beyond the toe.
//
// Model: model::default_paper_slope() (FS 1.00, sliding body 334.84 m3) filled
// by model::build_mixture (rocks at rocks.content); soil = SPH Drucker-Prager
// with exponential softening; rocks and house = rigid DEM clumps with Hertz
// contact (Tsuji damping, tanh friction); bedrock under the body and the
// ground = fixed SPH boundary particles for the soil and planar DEM walls for
// the bodies. Observables and their definitions: docs/results.md.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "../common/landslide.hpp"
#include "sphdem/io/driver.hpp"
#include "sphdem/io/plot.hpp"
#include "sphdem/model/mixture.hpp"
#include "sphdem/model/rock_library.hpp"
#include "sphdem/model/slope3d.hpp"

using namespace landslide;

namespace {

const char* kDefaultScene = R"(
# Coarse default: about ten minutes on a 2-core machine. The paper's
# resolution (particle radius 0.15 m) is resolution.dx = 0.3.
[resolution]
dx = 0.6
[time]
end = 10.0
settle = 0.5
[rocks]
content = 0.10
seed = 1
size_min = 1.5
size_max = 2.5
)";

// Soil of study 1: density, c and phi from the paper; E, nu, psi and the
// softening law are our documented choices (docs/results.md).
const SoilDefaults kSoil{2000.0, 20e6, 0.3, 10e3, 21.3, 0.0, 3e3, 16.0, 20.0, 20.0};

const char* kPlot = R"PY(
import csv, glob, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
out = sys.argv[1]
toe = float(sys.argv[2])
x_end = float(sys.argv[3]) if len(sys.argv) > 3 else None
z_floor = float(sys.argv[4]) if len(sys.argv) > 4 else -1e300
def load(path):
    rows = list(csv.DictReader(open(path)))
    return rows
def kept(rows):
    # Particles that fell through the bedrock are left out (counted in the title).
    return [r for r in rows if float(r["z"]) >= z_floor]
snaps = sorted(glob.glob(os.path.join(out, "snapshots", "soil_*.csv")))
if snaps:
    first = load(snaps[0])
    xlo = min(float(r["x"]) for r in first) - 2
    xhi = x_end + 1 if x_end else max(float(r["x"]) for r in first) + 20
    zlo, zhi = -2, max(float(r["z"]) for r in first) + 2
    pick = [snaps[int(round(k * (len(snaps) - 1) / 3.0))] for k in range(4)]
    fig, axes = plt.subplots(4, 1, figsize=(10, 9), sharex=True)
    vmax = max(max(float(r["speed"]) for r in kept(load(p))) for p in pick) or 1.0
    for ax, path in zip(axes, pick):
        rows = load(path)
        keep = kept(rows)
        x = [float(r["x"]) for r in keep]; z = [float(r["z"]) for r in keep]
        s = [float(r["speed"]) for r in keep]
        sc = ax.scatter(x, z, c=s, s=3, cmap="jet", vmin=0, vmax=vmax)
        lost = len(rows) - len(keep)
        ax.set_title("t = %.2f s%s" % (float(rows[0]["t"]), " (%d particles below the bedrock not shown)" % lost if lost else ""), fontsize=9)
        ax.set_xlim(xlo, xhi); ax.set_ylim(zlo, zhi)
        ax.set_aspect("equal"); ax.set_ylabel("z (m)")
        ax.axvline(toe, color="gray", lw=0.5)
    axes[-1].set_xlabel("x (m)")
    fig.colorbar(sc, ax=axes, label="speed (m/s)", shrink=0.6)
    fig.savefig(os.path.join(out, "velocity_field.png"), dpi=120)
    rows = kept(load(snaps[-1]))
    fig, ax = plt.subplots(figsize=(10, 3.2))
    sc = ax.scatter([float(r["x"]) for r in rows], [float(r["z"]) for r in rows],
                    c=[float(r["kappa"]) for r in rows], s=2, cmap="inferno_r")
    ax.set_aspect("equal"); ax.set_xlabel("x (m)"); ax.set_ylabel("z (m)")
    ax.set_xlim(xlo, xhi); ax.set_ylim(zlo, zhi)
    ax.set_title("accumulated plastic shear strain at the end")
    fig.colorbar(sc, ax=ax, label="kappa")
    fig.tight_layout(); fig.savefig(os.path.join(out, "plastic_strain.png"), dpi=120)
f = os.path.join(out, "impact_force.csv")
if os.path.exists(f):
    rows = load(f)
    fig, ax = plt.subplots(figsize=(6, 3.4))
    ax.plot([float(r["t"]) for r in rows], [float(r["f"]) / 1e3 for r in rows], label="|F|")
    ax.plot([float(r["t"]) for r in rows], [float(r["fx"]) / 1e3 for r in rows], lw=0.7, label="Fx")
    ax.axhline(3290, ls="--", color="gray", lw=1, label="paper, homogeneous peak")
    ax.set_xlabel("t (s)"); ax.set_ylabel("impact force on the house (kN)")
    ax.legend(fontsize=8); ax.grid(alpha=0.3)
    fig.tight_layout(); fig.savefig(os.path.join(out, "impact_force.png"), dpi=130)
)PY";

// The bedrock surface the bodies meet: ground, with the slip circle under the body.
std::vector<Eigen::Vector2d> base_polyline(const model::Slope3D& slope, const model::SlidingBody& body) {
  std::vector<Eigen::Vector2d> pts;
  const auto& ground = slope.section.surface.points();
  for (const auto& p : ground)
    if (p.x() < body.x_entry()) pts.push_back(p);
  const int n = 48;
  for (int i = 0; i <= n; ++i) {
    const double x = body.x_entry() + (body.x_exit() - body.x_entry()) * i / n;
    pts.emplace_back(x, i == 0 || i == n ? slope.section.surface(x) : body.arc(x));
  }
  for (const auto& p : ground)
    if (p.x() > body.x_exit()) pts.push_back(p);
  return pts;
}

// Unit normal (x-z plane, pointing up into the soil) of the base segment nearest to p.
Eigen::Vector3d base_normal(const std::vector<Eigen::Vector2d>& base, const Eigen::Vector3d& p) {
  double best = 1e300;
  Eigen::Vector3d n(0, 0, 1);
  const Eigen::Vector2d q(p.x(), p.z());
  for (std::size_t i = 0; i + 1 < base.size(); ++i) {
    const Eigen::Vector2d a = base[i], b = base[i + 1], t = (b - a).normalized();
    const double s = std::clamp((q - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    const double d = (q - (a + s * (b - a))).norm();
    if (d < best) {
      best = d;
      n = Eigen::Vector3d(-t.y(), 0, t.x());
    }
  }
  return n;
}

double tilt_deg(const Sim::Dem::Body& b) {
  const auto r = dem::to_matrix(b.q);
  const double c = std::clamp(static_cast<double>(r(2, 2)), -1.0, 1.0);
  return std::acos(c) * 180.0 / M_PI;
}

int run(int argc, char** argv) {
  auto scene = Scene::from_args(argc, argv, "slope_house", kDefaultScene);
  [[maybe_unused]] const auto threads = limit_threads_from_env();  // SPHDEM_THREADS (TBB build)
  const double dx = scene.get<double>("resolution.dx", 0.6);
  // Layers deep enough to cover the kernel support (2h = 3 dx) below the base.
  const int boundary_layers = scene.get<int>("resolution.boundary_layers", 4);
  const double side_wall_height = scene.get<double>("resolution.side_wall_height", 3.0);
  const double t_end = scene.get<double>("time.end", 10.0);
  const double t_settle = scene.get<double>("time.settle", 0.5);
  const double settle_xi = scene.get<double>("time.settle_damping", 0.05);
  const int frames = scene.get<int>("output.frames", 10);
  const double force_interval = scene.get<double>("output.force_interval", 0.02);
  model::RockOptions ro;
  ro.content = scene.get<double>("rocks.content", 0.10);
  ro.seed = static_cast<std::uint64_t>(scene.get<int>("rocks.seed", 1));
  ro.size_min = scene.get<double>("rocks.size_min", 1.5);
  ro.size_max = scene.get<double>("rocks.size_max", 2.5);
  ro.density = scene.get<double>("rocks.density", 2731.7);
  // Clearance between rocks and to the body's surfaces; < 0: half a particle spacing.
  // The default body is thin (about 3 m deep) for 1.5-2.5 m rocks: a clearance of half a
  // coarse spacing leaves no room for 15 %, so the default is 0.1 m.
  ro.gap = scene.get<double>("rocks.gap", 0.1);
  const double rock_young = scene.get<double>("rocks.young", 10e9);
  const double rock_poisson = scene.get<double>("rocks.poisson", 0.25);
  const std::string library = scene.get<std::string>("rocks.library", model::default_rock_dir().string());
  const double house_density = scene.get<double>("house.density", 2400.0);
  const double house_young = scene.get<double>("house.young", 30e9);
  const double house_poisson = scene.get<double>("house.poisson", 0.2);
  auto soil_p = soil_params(scene, kSoil, dx);
  // DEM sub-steps per Hertz contact time: 50 let rocks gain speed in rock-house impacts.
  const double dem_steps_per_contact = scene.get<double>("numerics.dem_steps_per_contact", 250.0);
  const auto contact = contact_settings(scene);
  // No spring: lower peaks and no spring-made ejections over the 31-run study (docs/results.md).
  const auto coupling = coupling_settings(scene, true);
  scene.reject_unknown();
  if (!(dx > 0)) throw std::invalid_argument("resolution.dx must be > 0, got " + std::to_string(dx));
  if (!(t_end > 0)) throw std::invalid_argument("time.end must be > 0");
  if (!(ro.content >= 0 && ro.content <= 0.3))
    throw std::invalid_argument("rocks.content must be in [0, 0.3] (a fraction), got " + std::to_string(ro.content));
  if (frames < 1) throw std::invalid_argument("output.frames must be >= 1");

  // ---- model ------------------------------------------------------------------------------
  model::Slope3D slope = model::default_paper_slope();
  slope.house->density = house_density;
  slope.soil_density = soil_p.density;
  model::ParticleOptions po;
  po.dx = dx;
  po.boundary_layers = boundary_layers;
  // Bedrock only where soil can go: from just behind the body to the end of the section.
  {
    const auto body = slope.body();
    po.x_min = std::max(slope.section.surface.x_min(), body.x_entry() - 4 * dx);
    po.x_max = slope.section.surface.x_max();
  }
  const model::RockLibrary lib = model::load_rock_library(library);
  std::fprintf(stderr, "[slope_house] building the model (dx = %g m, rock content %g)\n", dx, ro.content);
  const model::MixtureModel M = model::build_mixture(slope, lib, ro, po);
  const auto base = base_polyline(slope, M.body);

  Sim sim(soil_p, contact);
  // With the spring (coupling.soil_gradient = false) its default is 0.1 E_soil dx: the
  // coupling's own E_soil dx ejected soil between a rock and the house at 40-50 m/s.
  coupling.apply(sim, 0.1 * soil_p.material.young * dx);
  auto& soil = sim.soil();
  std::vector<Point> pts, normals;
  for (const auto& p : M.soil) pts.push_back(p);
  soil.add_soil(pts);
  pts.clear();
  for (const auto& p : M.boundary) {
    pts.push_back(p);
    normals.push_back(base_normal(base, p));
  }
  soil.add_wall(pts, soil::kNoSlipWall, normals);
  pts.clear();
  normals.clear();
  for (const auto& p : M.walls) {
    if (p.z() > slope.section.surface(p.x()) + side_wall_height) continue;  // soil never gets there
    pts.push_back(p);
    normals.push_back(Point(0, p.y() < 0 ? 1 : -1, 0));
  }
  if (!pts.empty()) soil.add_wall(pts, soil::kFreeSlipWall, normals);
  // The model ends 25 m beyond the toe: a free-slip end wall keeps soil and rocks that get
  // that far from falling off the bedrock (the real ground goes on).
  const double x_end = slope.section.surface.x_max();
  pts.clear();
  for (int i = 0; i < boundary_layers; ++i)
    for (double y = -(boundary_layers - 0.5) * dx; y < M.width + boundary_layers * dx; y += dx)
      for (double z = -(boundary_layers - 0.5) * dx; z < side_wall_height; z += dx)
        pts.emplace_back(x_end + (i + 0.5) * dx, y, z);
  soil.add_wall(pts, soil::kFreeSlipWall, Point(-1, 0, 0));

  auto& dem = sim.dem();
  const double r = 0.5 * dx;
  auto add_part = [&](const model::RigidPart& part, double young, double poisson, bool building, const std::string& name) {
    dem::BodySpec b;
    b.name = name;
    b.particles = part.fill;
    b.particle_radius = r;
    b.mass = part.props.mass;
    b.com = part.props.centroid;
    b.inertia = part.props.inertia;
    b.young = young;
    b.poisson = poisson;
    b.building = building;
    return dem.add_body(b);
  };
  double rock_mass_min = 1e300;
  for (std::size_t k = 0; k < M.rocks.size(); ++k) {
    add_part(M.rocks[k].part, rock_young, rock_poisson, false, "rock_" + std::to_string(k));
    rock_mass_min = std::min(rock_mass_min, M.rocks[k].part.props.mass);
  }
  const int house_id = add_part(*M.house, house_young, house_poisson, true, "house");
  for (std::size_t i = 0; i + 1 < base.size(); ++i) {
    const Eigen::Vector2d a = base[i], b = base[i + 1];
    const Eigen::Vector2d t = (b - a).normalized();
    const Eigen::Vector3d mid(0.5 * (a.x() + b.x()), 0.5 * M.width, 0.5 * (a.y() + b.y()));
    dem.add_wall(Sim::Dem::Wall::make(mid, Eigen::Vector3d(-t.y(), 0, t.x()), 0.5 * (b - a).norm() + r,
                                      0.5 * M.width + 4 * dx, Eigen::Vector3d(t.x(), 0, t.y())));
  }
  dem.add_wall(Sim::Dem::Wall::make(Eigen::Vector3d(x_end, 0, 0), Eigen::Vector3d(-1, 0, 0)));
  dem.add_wall(Sim::Dem::Wall::make(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 1, 0)));
  dem.add_wall(Sim::Dem::Wall::make(Eigen::Vector3d(0, M.width, 0), Eigen::Vector3d(0, -1, 0)));

  // DEM sub-step: t_c / numerics.dem_steps_per_contact (50) of the stiffest likely contact (a light rock on
  // the house at 10 m/s, particle against particle: R* = r / 2).
  const double e_house = 1.0 / ((1 - rock_poisson * rock_poisson) / rock_young +
                                (1 - house_poisson * house_poisson) / house_young);
  const double m_light = std::min(rock_mass_min, M.house->props.mass);
  const double tc = Contact::contact_time(e_house, 0.5 * r, 0.5 * m_light, 10.0);
  if (!(dem_steps_per_contact >= 10))
    throw std::invalid_argument("numerics.dem_steps_per_contact must be >= 10 (t_c / dt of the DEM sub-step)");
  sim.set_dem_dt(tc / dem_steps_per_contact);

  // ---- initial state: K0 stress, damped settling with the bodies held -----------------------
  const double k0 = soil::k0_jaky<double>(soil_p.material.friction_deg);
  soil::set_geostatic_stress(soil, [&](const Point& p) { return slope.section.surface(p.x()); }, k0);
  const auto bodies0 = dem.bodies_host();
  const long settle_steps =
      settle(sim, t_settle, settle_xi, [&] { dem.set_bodies_host(bodies0); });  // rocks and house held in place
  const double t0 = soil.time();
  const double z_floor = bedrock_floor(sim);
  std::fprintf(stderr, "[slope_house] settled in %ld steps; %d soil + %d boundary particles, %d bodies (%zu rocks)\n",
               settle_steps, soil.soil_count(), soil.size() - soil.soil_count(), dem.n_bodies(), M.rocks.size());

  // ---- run ----------------------------------------------------------------------------------
  Summary summary(scene);
  Frames out(scene);
  out.write(sim, 0.0);
  dem::ImpactRecorder<Sim::Dem> recorder(dem, force_interval);
  io::CsvWriter force_csv(scene.path("impact_force.csv"), {"t", "fx", "fy", "fz", "f"});
  io::CsvWriter series(scene.path("time_series.csv"), {"t", "front_x", "max_speed", "house_x", "house_tilt_deg", "escaped", "body_max_speed",
                                                            "soil_speed_p99"});
  std::size_t written = 0;
  double vmax = 0, vmax_p99 = 0, next_series = 0;
  const Eigen::Vector3d house_x0 = bodies0[house_id].x.template cast<double>();
  const long steps = run_loop(sim, out, summary, "slope_house", t_end, frames, [&](double t, long step) {
    recorder.sample(static_cast<double>(dem.time()));
    flush_history(recorder, written, [&](const std::vector<double>& h) { force_csv.row({h[0] - t0, h[2], h[3], h[4], h[5]}); });
    if (step % 10 == 0 || t >= next_series) vmax = std::max(vmax, max_speed(sim, z_floor));
    if (t >= next_series) {
      const auto b = dem.bodies_host()[house_id];
      const double p99 = soil_speed_quantile(sim, 0.99, z_floor);
      series.row({t, soil_front(sim, z_floor), max_speed(sim, z_floor), static_cast<double>(b.x.x()), tilt_deg(b),
                  static_cast<double>(escaped_count(sim, z_floor)), body_max_speed(sim), p99});
      vmax_p99 = std::max(vmax_p99, p99);
      next_series += force_interval * 5;
    }
    return vmax;
  });

  const auto bodies = dem.bodies_host();
  const auto peak = recorder.peak();
  summary["peak_impact_force_n"] = peak.force;
  summary["peak_impact_time_s"] = peak.time - t0;
  const double front = soil_front(sim, z_floor);
  summary["runout_m"] = front - slope.toe_x;
  summary["front_x_m"] = front;
  summary["escaped_particles"] = escaped_count(sim, z_floor);
  summary["toe_x_m"] = slope.toe_x;
  summary["max_speed_mps"] = vmax;
  summary["soil_speed_p99_max_mps"] = vmax_p99;
  summary["house_displacement_m"] = (bodies[house_id].x.template cast<double>() - house_x0).norm();
  summary["house_tilt_deg"] = tilt_deg(bodies[house_id]);
  summary["house_mass_kg"] = M.house->props.mass;
  summary["rock_content_target"] = ro.content;
  summary["rock_content_achieved"] = M.content_mesh;
  summary["rock_content_particles"] = M.content_particles;
  summary["rocks"] = M.rocks.size();
  summary["body_volume_m3"] = M.body_volume;
  summary["slope_width_m"] = M.width;
  summary["house_box_m"] = {slope.house_box().lo.x(), slope.house_box().lo.y(), slope.house_box().lo.z(),
                            slope.house_box().hi.x(), slope.house_box().hi.y(), slope.house_box().hi.z()};
  summary["factor_of_safety"] = slope.factor_of_safety();
  write_run_keys(summary, sim, steps, settle_steps, t_end);
  summary.write();
  io::run_python_code(kPlot, scene.path("plot_slope_house.py"), {scene.out_dir(), std::to_string(slope.toe_x), std::to_string(x_end), std::to_string(z_floor)});
  std::printf("slope_house: peak impact force %.4g kN at t = %.3g s, runout %.3g m beyond the toe, max speed %.3g m/s\n",
              peak.force / 1e3, peak.time - t0, front - slope.toe_x, vmax);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return io::run_driver("slope_house", argc, argv, run); }
