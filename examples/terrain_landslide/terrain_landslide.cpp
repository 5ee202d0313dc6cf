// Study 2 of Su et al. 2026 on a substitute terrain: a field-scale soil(-rock)
// landslide on a real LiDAR terrain (Tyrol, Land Tirol DGM via AvaFrame; the
// paper's Langjia terrain is not public) running into three free rigid
// buildings (gate house, construction camp, mixing plant).
//
// Model (docs/results.md, "Study 2"):
// - terrain: the carried ESRI ASCII crop, moved to a local frame (x east,
//   y north, z up, origin at the south-west cell centre and the lowest height);
// - sliding mass: a release lens on the terrain, T(u, v) = T0 (1 - r^n),
//   r^2 = u^2 + v^2 (u, v: plan coordinates along / across the flow scaled by
//   the half length and half width of the slide's ellipse); the terrain itself
//   is the slip surface (bedrock), as the paper's fixed wall on the terrain;
// - soil: SPH Drucker-Prager with exponential softening from peak to residual;
// - base: fixed SPH boundary particles following the bedrock (soil side) and
//   the same surface as one fixed DEM body of terrain particles (rock and
//   building side), left out of the soil coupling (couple_fixed = false) so
//   the soil does not see the terrain twice;
// - rocks: two size classes placed by model::place_rocks from the scanned
//   library; buildings: free rigid boxes of the paper's weights on foundation
//   slabs (bounded planar DEM walls fitted to the terrain under them).
// GCC 12 reports a false -Wfree-nonheap-object inside std::vector when it inlines
// SoilSolver::add_wall into run(); nothing here frees a non-heap pointer.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wfree-nonheap-object"
#endif
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "../common/landslide.hpp"
#include "sphdem/dem/primitives.hpp"
#include "sphdem/geometry/mass_properties.hpp"
#include "sphdem/geometry/mesh.hpp"
#include "sphdem/geometry/terrain.hpp"
#include "sphdem/io/driver.hpp"
#include "sphdem/io/plot.hpp"
#include "sphdem/model/mixture.hpp"
#include "sphdem/model/rock_library.hpp"

using namespace landslide;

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

/// Slide geometry in the local plan frame.
struct Slide {
  Eigen::Vector2d center{435, 333};
  double azimuth_deg = 120;  ///< flow direction, from +x (east) counter-clockwise
  double half_length = 110, half_width = 95, depth = 70, exponent = 4;
  Eigen::Vector2d dir() const {
    const double a = azimuth_deg * M_PI / 180;
    return {std::cos(a), std::sin(a)};
  }
  Eigen::Vector2d lateral() const { return {-dir().y(), dir().x()}; }
  /// Vertical thickness of the release mass above the terrain at plan point (x, y).
  double depth_at(double x, double y) const {
    const Eigen::Vector2d p = Eigen::Vector2d(x, y) - center;
    const double u = p.dot(dir()) / half_length, v = p.dot(lateral()) / half_width;
    const double r2 = u * u + v * v;
    return r2 < 1 ? depth * (1 - std::pow(r2, 0.5 * exponent)) : 0.0;
  }
};

/// The landslide mass for model::place_rocks: between the bedrock and the terrain.
struct TerrainBody {
  const geometry::Raster* top = nullptr;
  const geometry::Raster* bed = nullptr;
  const Slide* slide = nullptr;
  double volume_ = 0;
  geometry::Aabb box_;
  /// Obstacles (already placed rocks): their meshes, centres and bounding radii.
  struct Obstacle {
    const geometry::TriangleMesh* mesh;
    Eigen::Vector3d center;
    double radius;
  };
  std::vector<Obstacle> obstacles;

  static double cos_slope(const geometry::Raster& r, double x, double y) {
    const double e = 1.0;
    const double gx = (r.height(x + e, y) - r.height(x - e, y)) / (2 * e);
    const double gy = (r.height(x, y + e) - r.height(x, y - e)) / (2 * e);
    const double c = 1.0 / std::sqrt(1 + gx * gx + gy * gy);
    return std::isfinite(c) ? c : 1.0;
  }
  double volume() const { return volume_; }
  geometry::Aabb box() const { return box_; }
  /// Signed distance-like clearance (> 0 inside): vertical gaps to the bedrock and the
  /// terrain times the cosine of their slope, and the gaps to the obstacles.
  double clearance(const Eigen::Vector3d& p) const {
    const double zt = top->height(p.x(), p.y()), zb = bed->height(p.x(), p.y());
    if (!std::isfinite(zt) || !std::isfinite(zb) || slide->depth_at(p.x(), p.y()) <= 0) return -1e30;
    double c = std::min((p.z() - zb) * cos_slope(*bed, p.x(), p.y()), (zt - p.z()) * cos_slope(*top, p.x(), p.y()));
    for (const auto& o : obstacles) {
      if ((p - o.center).norm() - o.radius >= c) continue;  // cannot lower c
      c = std::min(c, geometry::MeshInside(*o.mesh)(p) ? -1.0 : geometry::distance_to_surface(*o.mesh, p));
    }
    return c;
  }
};

/// A building: a free rigid box.
struct Building {
  std::string name;
  double distance = 0, offset = 0;  ///< from the initial front along the flow / to its left (m)
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< along flow, across, height (m)
  double weight = 0;                 ///< N
  double yaw_deg = 0;                ///< extra rotation about z relative to the flow
  // derived
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double slope_deg = 0;
  int id = -1;
  std::array<std::array<double, 2>, 4> corners{};
};

double projected(const Point& x, const Slide& s) {
  return (x[0] - s.center.x()) * s.dir().x() + (x[1] - s.center.y()) * s.dir().y();
}

/// Is soil particle x still on the terrain (not off the raster, not fallen below it)?
bool on_terrain(const Point& x, const geometry::Raster& bed, double dx) {
  const double z = bed.height(x[0], x[1]);
  return std::isfinite(z) && x[2] > z - 2 * dx;
}

/// Front along the flow: the `min_count`-th largest projection on it of soil particles
/// still on the terrain.
double front_along(const std::vector<Point>& x, const std::vector<int>& kind, const Slide& s,
                   const geometry::Raster& bed, double dx, int min_count = 5) {
  std::vector<double> p;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (kind[i] == soil::kSoil && on_terrain(x[i], bed, dx)) p.push_back(projected(x[i], s));
  if (p.empty()) return 0;
  const std::size_t k = std::min<std::size_t>(p.size() - 1, static_cast<std::size_t>(min_count - 1));
  std::nth_element(p.begin(), p.begin() + k, p.end(), std::greater<double>());
  return p[k];
}

const char* kPlot = R"PY(
import csv, glob, json, os, sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.patches import Polygon
out = sys.argv[1]; dx = float(sys.argv[2])
S = json.load(open(os.path.join(out, "summary.json")))
def load(p):
    r = list(csv.DictReader(open(p)))
    return {k: np.array([float(x[k]) for x in r]) for k in (r[0].keys() if r else [])}
T = load(os.path.join(out, "terrain_grid.csv"))
xs = np.unique(T["x"]); ys = np.unique(T["y"])
Z = T["z"].reshape(len(ys), len(xs))
Z = np.where(Z < -9000, np.nan, Z)  # NODATA
B = list(csv.DictReader(open(os.path.join(out, "buildings.csv"))))
def background(ax):
    cs = ax.contour(xs, ys, Z, levels=np.arange(np.floor(np.nanmin(Z) / 10) * 10, np.nanmax(Z) + 10, 10),
                    colors="0.55", linewidths=0.4)
    ax.clabel(cs, fontsize=5, fmt="%d")
    for b in B:
        pts = [(float(b["x%d" % k]), float(b["y%d" % k])) for k in range(4)]
        ax.add_patch(Polygon(pts, closed=True, fill=False, ec="k", lw=1.2))
        ax.text(np.mean([p[0] for p in pts]), np.mean([p[1] for p in pts]), b["name"], fontsize=6, ha="center")
    ax.set_aspect("equal"); ax.set_xlabel("x east (m)"); ax.set_ylabel("y north (m)")
    ax.text(0.01, 0.01, "buildings: initial footprints", transform=ax.transAxes, fontsize=6)
def thickness(D):
    cell = max(2 * dx, 10.0)
    ex = np.arange(xs.min(), xs.max() + cell, cell); ey = np.arange(ys.min(), ys.max() + cell, cell)
    H, _, _ = np.histogram2d(D["x"], D["y"], bins=[ex, ey])
    H = H.T * dx ** 3 / cell ** 2
    return ex, ey, np.ma.masked_where(H <= 0, H)
snaps = sorted(glob.glob(os.path.join(out, "snapshots", "soil_*.csv")))
dep = os.path.join(out, "deposit.csv")
if snaps and os.path.exists(dep):
    D0 = load(snaps[0]); D1 = load(dep)
    fig, axes = plt.subplots(1, 3, figsize=(16, 7.5))
    ex, ey, H0 = thickness(D0); _, _, H1 = thickness(D1)
    vmax = max(H0.max(), H1.max())
    for ax, H, title in ((axes[0], H0, "initial mass: thickness"), (axes[1], H1, "deposit at t = %.1f s: thickness" % S.get("simulated_s", 0))):
        background(ax)
        pc = ax.pcolormesh(ex, ey, H, cmap="YlOrBr", vmin=0, vmax=vmax)
        ax.set_title(title, fontsize=9)
    fig.colorbar(pc, ax=axes[:2], label="deposit thickness (m, volume per area)", shrink=0.6)
    ax = axes[2]; background(ax)
    o = np.argsort(D1["vmax"])
    sc = ax.scatter(D1["x"][o], D1["y"][o], c=D1["vmax"][o], s=4, cmap="jet")
    ax.set_title("deposit coloured by each particle's peak speed", fontsize=9)
    fig.colorbar(sc, ax=ax, label="peak speed (m/s)", shrink=0.6)
    for a in axes:
        a.set_xlim(xs.min(), xs.max()); a.set_ylim(ys.min(), ys.max())
    fig.savefig(os.path.join(out, "deposit_map.png"), dpi=110, bbox_inches="tight")
f = os.path.join(out, "impact_force.csv"); g = os.path.join(out, "soil_force.csv")
if os.path.exists(f) and os.path.exists(g):
    F = load(f); G = load(g)
    if len(F) and len(G):
        fig, axes = plt.subplots(1, 2, figsize=(12, 4.2), sharey=True)
        for ax, H, title in ((axes[0], F, "impact force M dV/dt (method.md)"), (axes[1], G, "soil (coupling) force on the building")):
            for b in B:
                m = H["body"] == float(b["id"])
                ax.plot(H["t"][m], H["f_over_weight"][m], label=b["name"], lw=0.9)
            ax.axhspan(16, 20, color="gray", alpha=0.25, label="paper: gate house 16-20x")
            ax.axhspan(3, 4, color="tab:green", alpha=0.15, label="paper: camp 3-4x")
            ax.axvspan(10, 20, color="tab:red", alpha=0.05)
            ax.set_xlabel("t (s)"); ax.grid(alpha=0.3); ax.legend(fontsize=7); ax.set_title(title, fontsize=9)
        axes[0].set_ylabel("|F| / own weight")
        fig.tight_layout(); fig.savefig(os.path.join(out, "impact_force.png"), dpi=120)
ts = os.path.join(out, "time_series.csv")
if os.path.exists(ts):
    R = load(ts)
    if len(R):
        fig, ax = plt.subplots(figsize=(6, 3.4))
        ax.plot(R["t"], R["runout"], label="front runout (m)")
        ax.plot(R["t"], R["max_speed"], label="max speed (m/s)")
        ax.axhline(100, ls="--", color="gray", lw=0.8, label="paper runout ~100 m")
        ax.set_xlabel("t (s)"); ax.grid(alpha=0.3); ax.legend(fontsize=7)
        fig.tight_layout(); fig.savefig(os.path.join(out, "runout_speed.png"), dpi=120)
)PY";

int run(int argc, char** argv) {
  const auto t_start = std::chrono::steady_clock::now();
  auto scene = Scene::from_args(argc, argv, "terrain_landslide", kDefaultScene);
  [[maybe_unused]] const auto threads = limit_threads_from_env();  // SPHDEM_THREADS (TBB build)
  const std::string terrain_file = scene.get<std::string>(
      "terrain.file", (std::filesystem::path(kExampleDir) / "terrain" / "avaWog_landslide.asc").string());
  const double dx = scene.get<double>("resolution.dx", 8.0);
  const double sdem = dx;  // DEM particles share the soil lattice (paper: one radius, 1.75 m)
  const int layers = scene.get<int>("resolution.boundary_layers", 3);
  const double t_end = scene.get<double>("time.end", 30.0);
  const double t_settle = scene.get<double>("time.settle", 1.0);
  const double settle_xi = scene.get<double>("time.settle_damping", 0.05);
  const int frames = scene.get<int>("output.frames", 15);
  const double force_interval = scene.get<double>("output.force_interval", 0.05);
  Slide slide;
  {
    const auto c = scene.get_array("slide.center", {435.0, 333.0});
    if (c.size() != 2) throw std::invalid_argument("slide.center must be [x, y] (m, local frame)");
    slide.center = {c[0], c[1]};
  }
  slide.azimuth_deg = scene.get<double>("slide.azimuth_deg", 120.0);
  slide.half_length = 0.5 * scene.get<double>("slide.length", 220.0);
  slide.half_width = 0.5 * scene.get<double>("slide.width", 190.0);
  slide.depth = scene.get<double>("slide.thickness", 70.0);
  slide.exponent = scene.get<double>("slide.shape_exponent", 4.0);

  model::RockOptions ro;
  ro.content = scene.get<double>("rocks.content", 0.05);
  ro.seed = static_cast<std::uint64_t>(scene.get<int>("rocks.seed", 1));
  ro.size_min = scene.get<double>("rocks.size_min", 15.0);
  ro.size_max = scene.get<double>("rocks.size_max", 25.0);
  ro.density = scene.get<double>("rocks.density", 2731.7);  // paper Table 2 (as Study 1)
  const double large_min = scene.get<double>("rocks.large_size_min", 30.0);
  const double large_max = scene.get<double>("rocks.large_size_max", 50.0);
  const double large_fraction = scene.get<double>("rocks.large_fraction", 0.5);
  ro.max_position_tries = scene.get<int>("rocks.max_position_tries", 20000);
  const double rock_young = scene.get<double>("rocks.young", 10e9);
  const double rock_poisson = scene.get<double>("rocks.poisson", 0.25);
  const std::string library = scene.get<std::string>("rocks.library", model::default_rock_dir().string());
  const double building_young = scene.get<double>("buildings.young", 30e9);
  const double building_poisson = scene.get<double>("buildings.poisson", 0.2);
  std::vector<Building> buildings;
  // Paper: gate house weight 9.42e7 N, construction camp 1.28e9 N, mixing plant 117 m
  // from the front (weight not printed: ours). Sizes and positions are ours.
  const std::vector<Building> defaults = {
      {"gate_house", 15.0, -40.0, {20, 15, 12}, 9.42e7, 0},
      {"camp", 75.0, 60.0, {60, 40, 20}, 1.28e9, 0},
      {"mixing_plant", 117.0, -50.0, {30, 20, 15}, 2.1e8, 0}};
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
    if (scene.get<bool>(k + "enabled", true)) buildings.push_back(b);
  }
  auto soil_p = soil_params(scene, kSoil, dx);
  const auto contact = contact_settings(scene);
  // The spring: bodies in the soil's gradient threw the 12-particle gate house out at 126 m/s
  // (256x its weight against 42x with the spring; docs/results.md).
  const auto coupling = coupling_settings(scene, false);
  scene.reject_unknown();
  if (!(dx > 0)) throw std::invalid_argument("resolution.dx must be > 0, got " + std::to_string(dx));
  if (!(t_end > 0)) throw std::invalid_argument("time.end must be > 0");
  if (!(ro.content >= 0 && ro.content <= 0.3))
    throw std::invalid_argument("rocks.content must be in [0, 0.3] (a fraction), got " + std::to_string(ro.content));
  if (!(large_fraction >= 0 && large_fraction <= 1)) throw std::invalid_argument("rocks.large_fraction must be in [0, 1]");
  if (!(slide.half_length > 0 && slide.half_width > 0 && slide.depth > 0 && slide.exponent > 0))
    throw std::invalid_argument("slide.length, slide.width, slide.thickness and slide.shape_exponent must be > 0");
  if (frames < 1) throw std::invalid_argument("output.frames must be >= 1");

  // ---- terrain, bedrock, mass ---------------------------------------------------------------
  // bed: the terrain (slip surface, fixed); top: the terrain plus the release lens.
  geometry::Raster bed = geometry::read_raster(terrain_file);
  geometry::to_local(bed);
  geometry::Raster top = bed;
  double max_cut = 0;
  for (int j = 0; j < top.nrows; ++j)
    for (int i = 0; i < top.ncols; ++i) {
      const double d = slide.depth_at(top.x0 + i * top.cell, top.y0 + j * top.cell);
      if (d > 0 && !std::isnan(top.at(i, j))) top.at(i, j) += d, max_cut = std::max(max_cut, d);
    }
  if (max_cut <= 0) throw std::invalid_argument("slide: the ellipse lies outside the terrain '" + terrain_file + "'");
  geometry::Aabb plan;  // ellipse bounding box
  for (int k = 0; k < 64; ++k) {
    const double a = 2 * M_PI * k / 64;
    const Eigen::Vector2d p = slide.center + slide.dir() * (slide.half_length * std::cos(a)) +
                              slide.lateral() * (slide.half_width * std::sin(a));
    if (!std::isfinite(top.height(p.x(), p.y())))
      throw std::invalid_argument("slide: the ellipse leaves the valid terrain at (" + std::to_string(p.x()) + ", " +
                                  std::to_string(p.y()) + ") m; move slide.center or shrink it");
    plan.extend(Eigen::Vector3d(p.x(), p.y(), 0));
  }
  TerrainBody body{&top, &bed, &slide, 0, {}, {}};
  {
    double zlo = 1e30, zhi = -1e30, vol = 0;
    const double s = 1.0;
    for (double y = plan.lo.y(); y <= plan.hi.y(); y += s)
      for (double x = plan.lo.x(); x <= plan.hi.x(); x += s) {
        if (slide.depth_at(x, y) <= 0) continue;
        const double zt = top.height(x, y), zb = bed.height(x, y);
        vol += std::max(0.0, zt - zb) * s * s;
        zlo = std::min(zlo, zb), zhi = std::max(zhi, zt);
      }
    body.volume_ = vol;
    body.box_.extend(Eigen::Vector3d(plan.lo.x(), plan.lo.y(), zlo));
    body.box_.extend(Eigen::Vector3d(plan.hi.x(), plan.hi.y(), zhi));
  }
  // Mean downslope direction over the slide (reported, so that slide.azimuth_deg can be checked).
  Eigen::Vector2d downslope = Eigen::Vector2d::Zero();
  for (double y = plan.lo.y(); y <= plan.hi.y(); y += 5)
    for (double x = plan.lo.x(); x <= plan.hi.x(); x += 5)
      if (slide.depth_at(x, y) > 0)
        downslope -= Eigen::Vector2d(bed.height(x + 1, y) - bed.height(x - 1, y), bed.height(x, y + 1) - bed.height(x, y - 1));
  const double downslope_az = std::atan2(downslope.y(), downslope.x()) * 180 / M_PI;
  std::fprintf(stderr,
               "[terrain_landslide] terrain %s: %d x %d cells of %.3g m; slide %.0f x %.0f m, thickness %.0f m, volume %.4g m3; "
               "mean downslope azimuth %.1f deg (flow set to %.1f)\n",
               terrain_file.c_str(), top.ncols, top.nrows, top.cell, 2 * slide.half_length, 2 * slide.half_width,
               slide.depth, body.volume_, downslope_az, slide.azimuth_deg);

  // Rocks: the large class first, then the small one around them.
  std::vector<model::RockInstance> rocks;
  const double gap = 0.5 * dx;  // rock surface to bedrock, terrain and other rocks
  if (ro.content > 0) {
    const model::RockLibrary lib = model::load_rock_library(library);
    model::RockOptions big = ro, small = ro;
    big.content = ro.content * large_fraction;
    big.size_min = large_min;
    big.size_max = large_max;
    small.content = ro.content * (1 - large_fraction);
    small.seed = ro.seed + 7919;
    if (big.content > 0) rocks = model::place_rocks(body, lib, big, gap, sdem);
    TerrainBody rest = body;
    for (const auto& r : rocks)
      rest.obstacles.push_back({&r.part.mesh, r.position, model::detail::bounding_radius(r.part.mesh, r.position)});
    if (small.content > 0) {
      auto more = model::place_rocks(rest, lib, small, gap, sdem);
      for (auto& r : more) rocks.push_back(std::move(r));
    }
  }
  double v_rocks = 0;
  for (auto& r : rocks) {
    model::discretise(r.part, sdem);
    v_rocks += r.part.props.volume;
  }

  // Soil: lattice sites between bedrock and terrain, outside every rock.
  // A rock too small for any lattice site gets one particle at its centroid.
  for (auto& r : rocks)
    if (r.part.fill.empty()) r.part.fill.push_back(r.part.props.centroid);
  std::vector<Point> soil_pts;
  std::vector<geometry::MeshInside> inside;
  for (const auto& r : rocks) inside.emplace_back(r.part.mesh);
  std::map<std::array<long, 3>, std::vector<Eigen::Vector3d>> rock_cells;  // rock particles by lattice cell
  auto cell_of = [&](const Eigen::Vector3d& p) {
    return std::array<long, 3>{std::lround(std::floor(p.x() / dx)), std::lround(std::floor(p.y() / dx)),
                               std::lround(std::floor(p.z() / dx))};
  };
  long n_rock_particles = 0;
  for (const auto& r : rocks)
    for (const auto& p : r.part.fill) rock_cells[cell_of(p)].push_back(p), ++n_rock_particles;
  long n_body_sites = 0;
  geometry::for_each_lattice_point(body.box_, dx, [&](const Eigen::Vector3d& p) {
    if (slide.depth_at(p.x(), p.y()) <= 0) return;
    const double zt = top.height(p.x(), p.y()), zb = bed.height(p.x(), p.y());
    if (!(p.z() > zb && p.z() < zt)) return;
    ++n_body_sites;
    for (const auto& in : inside)
      if (in(p)) return;
    const auto c = cell_of(p);
    for (long a = -1; a <= 1; ++a)
      for (long b = -1; b <= 1; ++b)
        for (long e = -1; e <= 1; ++e) {
          const auto it = rock_cells.find({c[0] + a, c[1] + b, c[2] + e});
          if (it == rock_cells.end()) continue;
          for (const auto& q : it->second)
            if ((q - p).norm() < 0.99 * dx) return;  // keeps every soil-rock pair >= dx apart
        }
    soil_pts.push_back(p);
  });
  if (soil_pts.empty()) throw std::invalid_argument("slide: no soil particles at resolution.dx = " + std::to_string(dx));

  Sim sim(soil_p, contact);
  sim.coupling().params().couple_fixed = false;  // the terrain body: soil side is SPH boundary
  coupling.apply(sim, -1.0);  // spring default: the coupling's E_soil dx
  auto& soil = sim.soil();
  soil.add_soil(soil_pts);
  {
    const auto bpts = geometry::terrain_boundary_particles(bed, dx, layers);
    std::vector<Point> pts, normals;
    for (const auto& p : bpts) {
      const double gx = (bed.height(p.x() + 0.5, p.y()) - bed.height(p.x() - 0.5, p.y()));
      const double gy = (bed.height(p.x(), p.y() + 0.5) - bed.height(p.x(), p.y() - 0.5));
      Eigen::Vector3d n(-gx, -gy, 1);
      if (!n.allFinite()) n = Eigen::Vector3d::UnitZ();
      pts.push_back(p);
      normals.push_back(n.normalized());
    }
    soil.add_wall(pts, soil::kNoSlipWall, normals);
  }

  auto& dem = sim.dem();
  double m_light = 1e300;
  for (std::size_t k = 0; k < rocks.size(); ++k) {
    dem::BodySpec b;
    b.name = "rock_" + std::to_string(k);
    b.particles = rocks[k].part.fill;
    b.particle_radius = 0.5 * sdem;
    b.mass = rocks[k].part.props.mass;
    b.com = rocks[k].part.props.centroid;
    b.inertia = rocks[k].part.props.inertia;
    b.young = rock_young;
    b.poisson = rock_poisson;
    dem.add_body(b);
    m_light = std::min(m_light, b.mass);
  }
  // Buildings: boxes aligned with the flow, standing on a foundation slab: a bounded planar
  // DEM wall fitted (least squares) to the terrain under the footprint, 2 dx wider on each
  // side. The terrain particles under the slab are left out, so the building rests on a
  // plane instead of the lattice staircase of a coarse terrain.
  const Eigen::Vector2d d2 = slide.dir(), l2 = slide.lateral();
  const double front0_plan = slide.half_length;  // the ellipse's downslope tip
  struct Slab {
    Eigen::Vector3d origin, normal, u;
    double half_u, half_w;
  };
  std::vector<Slab> slabs;
  std::vector<Eigen::Matrix3d> rot;
  for (auto& B : buildings) {
    const double yaw = std::atan2(d2.y(), d2.x()) + B.yaw_deg * M_PI / 180;
    const Eigen::Matrix3d Ry = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector2d c = slide.center + d2 * (front0_plan + B.distance + 0.5 * B.size.x()) + l2 * B.offset;
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (int a = 0; a <= 8; ++a)
      for (int b = 0; b <= 8; ++b) {
        const Eigen::Vector3d q = Ry * Eigen::Vector3d((a / 8.0 - 0.5) * B.size.x(), (b / 8.0 - 0.5) * B.size.y(), 0);
        const double z = bed.height(c.x() + q.x(), c.y() + q.y());
        if (!std::isfinite(z))
          throw std::invalid_argument("buildings." + B.name + ": footprint leaves the terrain; change distance/offset");
        const Eigen::Vector3d row(c.x() + q.x(), c.y() + q.y(), 1);
        A += row * row.transpose();
        rhs += row * z;
      }
    const Eigen::Vector3d pl = A.ldlt().solve(rhs);  // z = pl.x x + pl.y y + pl.z
    B.slope_deg = std::atan(std::hypot(pl.x(), pl.y())) * 180 / M_PI;
    const Eigen::Vector3d n = Eigen::Vector3d(-pl.x(), -pl.y(), 1).normalized();
    const Eigen::Matrix3d R = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n).toRotationMatrix() * Ry;
    const Eigen::Vector3d o(c.x(), c.y(), pl.x() * c.x() + pl.y() * c.y() + pl.z());
    slabs.push_back({o, n, R * Eigen::Vector3d::UnitX(), 0.5 * B.size.x() + 2 * dx, 0.5 * B.size.y() + 2 * dx});
    rot.push_back(R);
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d q = R * Eigen::Vector3d((k == 1 || k == 2 ? 0.5 : -0.5) * B.size.x(), (k >= 2 ? 0.5 : -0.5) * B.size.y(), 0);
      B.corners[k] = {c.x() + q.x(), c.y() + q.y()};
    }
  }
  // The terrain as one fixed DEM body: the top two lattice layers of the bedrock surface,
  // less the particles under the slabs.
  std::vector<Eigen::Vector3d> terrain_dem;
  for (const auto& p : geometry::terrain_boundary_particles(bed, sdem, 2)) {
    bool under = false;
    for (const auto& sl : slabs) {
      const Eigen::Vector3d rel = p - sl.origin;
      const Eigen::Vector3d w = sl.normal.cross(sl.u);
      under = under || (std::abs(rel.dot(sl.u)) <= sl.half_u && std::abs(rel.dot(w)) <= sl.half_w && rel.dot(sl.normal) < dx);
    }
    if (!under) terrain_dem.push_back(p);
  }
  {
    dem::BodySpec t;
    t.name = "terrain";
    t.particles = terrain_dem;
    t.particle_radius = 0.5 * sdem;
    t.fixed = true;
    t.young = rock_young;
    t.poisson = rock_poisson;
    t.com = Eigen::Vector3d::Zero();
    dem.add_body(t);
  }
  for (const auto& sl : slabs) {
    auto w = Sim::Dem::Wall::make(sl.origin, sl.normal, sl.half_u, sl.half_w, sl.u);
    w.young = static_cast<Real>(building_young);
    w.poisson = static_cast<Real>(building_poisson);
    dem.add_wall(w);
  }
  for (std::size_t k = 0; k < buildings.size(); ++k) {
    auto& B = buildings[k];
    const auto& sl = slabs[k];
    // Particles on the box's own lattice (bottom layer parallel to the slab), closed-form
    // mass and inertia of the box with the density that gives the building's weight.
    dem::BodySpec b = dem::box_body(sl.origin + sl.normal * (0.5 * B.size.z()), 0.5 * B.size, sdem,
                                    B.weight / kG / B.size.prod(), rot[k], B.name);
    double dmin = 1e30;  // then lowered (or lifted) along the normal onto the slab
    for (const auto& p : b.particles) dmin = std::min(dmin, (p - sl.origin).dot(sl.normal));
    const Eigen::Vector3d shift = sl.normal * (0.5 * sdem * (1 - 1e-3) - dmin);
    for (auto& p : b.particles) p += shift;
    b.com += shift;
    b.particle_volume = 0;  // (2 r)^3, as the other DEM particles
    B.center = b.com;
    b.young = building_young;
    b.poisson = building_poisson;
    b.building = true;
    B.id = dem.add_body(b);
    m_light = std::min(m_light, b.mass);
    std::fprintf(stderr, "[terrain_landslide] %s: %zu particles, mass %.3g kg, ground slope %.1f deg at (%.0f, %.0f)\n",
                 B.name.c_str(), b.particles.size(), b.mass, B.slope_deg, sl.origin.x(), sl.origin.y());
  }
  // DEM sub-step: t_c / 50 of the stiffest likely contact (the lightest body on the
  // terrain at 40 m/s, particle against particle: R* = r / 2).
  const double e_star = 1.0 / ((1 - rock_poisson * rock_poisson) / rock_young +
                               (1 - building_poisson * building_poisson) / std::max(rock_young, building_young));
  if (m_light < 1e300) sim.set_dem_dt(Contact::contact_time(e_star, 0.25 * sdem, m_light, 40.0) / 50);

  // ---- initial state: K0 stress, damped settling with the rocks held ----------------------
  const double k0 = soil::k0_jaky<double>(soil_p.material.friction_deg);
  soil::set_geostatic_stress(soil, [&](const Point& p) { return top.height(p.x(), p.y()); }, k0);
  const auto bodies0 = dem.bodies_host();
  const long settle_steps = settle(sim, t_settle, settle_xi, [&] {
    auto b = dem.bodies_host();
    for (std::size_t k = 0; k < rocks.size(); ++k) b[k] = bodies0[k];  // rocks held in the settling soil
    for (const auto& B : buildings) {  // buildings relax onto the terrain: kinetic energy removed
      b[B.id].v.setZero();
      b[B.id].l.setZero();
      b[B.id].omega.setZero();
      b[B.id].v_sweep.setZero();
      b[B.id].omega_sweep.setZero();
    }
    dem.set_bodies_host(b);
  });
  const double t0 = soil.time();
  std::fprintf(stderr,
               "[terrain_landslide] settled in %ld steps; %d soil + %d boundary particles, %d DEM particles "
               "(%zu terrain), %zu rocks, %zu buildings; dt %.3g s, DEM sub-step %.3g s\n",
               settle_steps, soil.soil_count(), soil.size() - soil.soil_count(), dem.n_particles(), terrain_dem.size(),
               rocks.size(), buildings.size(), static_cast<double>(sim.stable_dt()), static_cast<double>(sim.dem_dt()));

  // ---- outputs that do not change ---------------------------------------------------------
  {
    io::CsvWriter g(scene.path("terrain_grid.csv"), {"x", "y", "z", "z_top"});
    const int step = std::max(1, static_cast<int>(std::lround(5.0 / top.cell)));
    for (int j = 0; j < top.nrows; j += step)
      for (int i = 0; i < top.ncols; i += step) {
        const double z = bed.at(i, j), zt = top.at(i, j);
        g.row({bed.x0 + i * bed.cell, bed.y0 + j * bed.cell, std::isnan(z) ? -9999.0 : z, std::isnan(zt) ? -9999.0 : zt});
      }
    std::FILE* f = std::fopen(scene.path("buildings.csv").c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + scene.path("buildings.csv"));
    std::fprintf(f, "name,id,x0,y0,x1,y1,x2,y2,x3,y3,weight_n\n");
    for (const auto& B : buildings) {
      std::fprintf(f, "%s,%d", B.name.c_str(), B.id);
      for (int k : {0, 1, 2, 3}) std::fprintf(f, ",%.3f,%.3f", B.corners[k][0], B.corners[k][1]);
      std::fprintf(f, ",%.6g\n", B.weight);
    }
    std::fclose(f);
  }

  // ---- run ----------------------------------------------------------------------------------
  Summary summary(scene);
  Frames out(scene);
  out.write(sim, 0.0);
  dem::ImpactRecorder<Sim::Dem> recorder(dem, force_interval);
  io::CsvWriter force_csv(scene.path("impact_force.csv"), {"t", "body", "fx", "fy", "fz", "f", "f_over_weight"});
  std::vector<std::string> series_cols = {"t", "front", "runout", "max_speed", "lost_particles"};
  for (const auto& B : buildings)
    for (const char* c : {"_disp", "_x", "_y", "_z", "_tilt_deg"}) series_cols.push_back(B.name + c);
  io::CsvWriter series(scene.path("time_series.csv"), series_cols);
  std::map<int, double> weight_of;
  for (const auto& B : buildings) weight_of[B.id] = B.weight;
  // Soil load on each building: the coupling force on its particles (f_ext), apart from
  // the ground and rock contacts that the M dV/dt of the recorder also contains.
  io::CsvWriter soil_force_csv(scene.path("soil_force.csv"), {"t", "body", "fx", "fy", "fz", "f", "f_over_weight"});
  std::vector<double> soil_peak(buildings.size(), 0.0), soil_peak_t(buildings.size(), 0.0);
  double next_soil_force = 0;

  auto xs = Exec::to_host(soil.x());
  const auto kind = Exec::to_host(soil.kind());
  const double front0 = front_along(xs, kind, slide, bed, dx);
  std::vector<double> vmax_p(xs.size(), 0.0);
  double vmax = 0, vmax_building = 0;
  long lost = 0;
  // Peak speeds of soil particles still on the terrain (a particle that left the raster
  // falls freely and is counted in lost_particles instead) and of the rocks; the
  // buildings' speeds apart.
  auto sample_speeds = [&]() {
    xs = Exec::to_host(soil.x());
    const auto v = Exec::to_host(soil.v());
    lost = 0;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      if (kind[i] != soil::kSoil) continue;
      if (!on_terrain(xs[i], bed, dx)) {
        ++lost;
        continue;
      }
      const double s = v[i].norm();
      vmax_p[i] = std::max(vmax_p[i], s);
      vmax = std::max(vmax, s);
    }
    // landslide material = soil + rocks; the buildings' own speeds are kept apart
    const auto bs = dem.bodies_host();
    for (std::size_t k = 0; k < rocks.size(); ++k) vmax = std::max(vmax, static_cast<double>(bs[k].v.norm()));
    for (const auto& B : buildings) vmax_building = std::max(vmax_building, static_cast<double>(bs[B.id].v.norm()));
  };
  std::size_t written = 0;
  double next_series = 0;
  const auto b_start = dem.bodies_host();
  const long steps = run_loop(sim, out, summary, "terrain_landslide", t_end, frames, [&](double t, long step) {
    recorder.sample(static_cast<double>(dem.time()));
    flush_history(recorder, written, [&](const std::vector<double>& h) {
      force_csv.row({h[0] - t0, h[1], h[2], h[3], h[4], h[5], h[5] / weight_of[static_cast<int>(h[1])]});
    });
    {
      const auto bs = dem.bodies_host();
      for (std::size_t k = 0; k < buildings.size(); ++k) {
        const Eigen::Vector3d f = bs[buildings[k].id].f_ext.template cast<double>();
        if (f.norm() > soil_peak[k]) soil_peak[k] = f.norm(), soil_peak_t[k] = t;
        if (t >= next_soil_force)
          soil_force_csv.row({t, static_cast<double>(buildings[k].id), f.x(), f.y(), f.z(), f.norm(), f.norm() / buildings[k].weight});
      }
      if (t >= next_soil_force) next_soil_force += force_interval;
    }
    if (step % 5 == 0) sample_speeds();
    if (t >= next_series) {
      sample_speeds();
      const double fr = front_along(xs, kind, slide, bed, dx);
      std::vector<double> row = {t, fr, fr - front0, vmax, static_cast<double>(lost)};
      const auto bs = dem.bodies_host();
      for (const auto& B : buildings) {
        const auto& q = bs[B.id];
        row.push_back(static_cast<double>((q.x - b_start[B.id].x).norm()));
        for (int d = 0; d < 3; ++d) row.push_back(static_cast<double>(q.x[d]));
        // tilt: angle between the body's z axis now and at the start
        const Eigen::Vector3d z1 = dem::to_matrix(q.q).template cast<double>().col(2);
        const Eigen::Vector3d z0 = dem::to_matrix(b_start[B.id].q).template cast<double>().col(2);
        row.push_back(std::acos(std::clamp(z1.dot(z0), -1.0, 1.0)) * 180 / M_PI);
      }
      series.row(row);
      next_series += 0.25;
    }
    return vmax;
  });
  sample_speeds();

  // ---- final outputs ------------------------------------------------------------------------
  {
    const auto v = Exec::to_host(soil.v());
    io::CsvWriter dep(scene.path("deposit.csv"), {"x", "y", "z", "speed", "vmax", "z_terrain"});
    for (std::size_t i = 0; i < xs.size(); ++i)
      if (kind[i] == soil::kSoil) dep.row({xs[i][0], xs[i][1], xs[i][2], v[i].norm(), vmax_p[i], bed.height(xs[i][0], xs[i][1])});
  }
  const double front1 = front_along(xs, kind, slide, bed, dx);
  const auto bodies = dem.bodies_host();
  summary["runout_m"] = front1 - front0;
  summary["front_initial_m"] = front0;
  summary["front_final_m"] = front1;
  summary["max_speed_mps"] = vmax;  // soil on the terrain and rocks
  summary["building_max_speed_mps"] = vmax_building;
  {
    // the 5th-largest per-particle peak speed: the same robustness rule as the front
    std::vector<double> vs(vmax_p.begin(), vmax_p.end());
    std::sort(vs.begin(), vs.end(), std::greater<double>());
    summary["soil_speed_5th_mps"] = vs.size() >= 5 ? vs[4] : (vs.empty() ? 0.0 : vs.back());
  }
  summary["lost_particles"] = lost;
  summary["slide_volume_m3"] = body.volume_;
  summary["slide_downslope_azimuth_deg"] = downslope_az;
  summary["rock_content_achieved"] = v_rocks / body.volume_;
  summary["rock_content_particles"] = n_body_sites ? static_cast<double>(n_rock_particles) / n_body_sites : 0.0;
  summary["rocks"] = rocks.size();
  double peak_all = 0;
  for (std::size_t k = 0; k < buildings.size(); ++k) {
    const auto& B = buildings[k];
    const auto& pk = recorder.peaks()[k];
    nlohmann::json j;
    j["peak_impact_force_n"] = pk.force;
    j["peak_impact_time_s"] = pk.force > 0 ? pk.time - t0 : 0.0;
    j["weight_n"] = B.weight;
    j["peak_over_weight"] = pk.force / B.weight;
    j["displacement_m"] = (bodies[B.id].x - b_start[B.id].x).template cast<double>().norm();
    j["peak_soil_force_n"] = soil_peak[k];
    j["peak_soil_force_time_s"] = soil_peak_t[k];
    j["peak_soil_force_over_weight"] = soil_peak[k] / B.weight;
    j["distance_from_front_m"] = B.distance;
    j["ground_slope_deg"] = B.slope_deg;
    // the two largest local maxima of the history at least 2 s apart
    std::vector<std::pair<double, double>> hist;
    for (const auto& h : recorder.history())
      if (static_cast<int>(h[1]) == B.id) hist.emplace_back(h[0] - t0, h[5]);
    std::vector<std::pair<double, double>> maxima;
    for (std::size_t i = 1; i + 1 < hist.size(); ++i)
      if (hist[i].second >= hist[i - 1].second && hist[i].second > hist[i + 1].second) maxima.push_back(hist[i]);
    std::sort(maxima.begin(), maxima.end(), [](auto& a, auto& b) { return a.second > b.second; });
    std::vector<double> pt, pf;
    for (const auto& m : maxima) {
      if (pt.size() == 2) break;
      if (pt.empty() || std::abs(m.first - pt[0]) >= 2.0) pt.push_back(m.first), pf.push_back(m.second);
    }
    j["two_peaks_t_s"] = pt;
    j["two_peaks_f_n"] = pf;
    summary["buildings"][B.name] = j;
    summary[B.name + "_peak_impact_force_n"] = pk.force;
    summary[B.name + "_peak_over_weight"] = pk.force / B.weight;
    summary[B.name + "_peak_soil_force_n"] = soil_peak[k];
    peak_all = std::max(peak_all, pk.force);
  }
  summary["peak_impact_force_n"] = peak_all;
  write_run_keys(summary, sim, steps, settle_steps, t_end);
  summary["terrain_dem_particles"] = terrain_dem.size();
  summary["terrain_origin_world"] = {top.origin.x(), top.origin.y(), top.origin.z()};
  summary["total_wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();  // + model building, settling
  summary.write();
  io::run_python_code(kPlot, scene.path("plot_terrain_landslide.py"), {scene.out_dir(), std::to_string(dx)});
  std::printf("terrain_landslide: runout %.4g m, max speed %.3g m/s", front1 - front0, vmax);
  for (std::size_t k = 0; k < buildings.size(); ++k)
    std::printf(", %s peak %.3g N (%.3g x weight)", buildings[k].name.c_str(), recorder.peaks()[k].force,
                recorder.peaks()[k].force / buildings[k].weight);
  std::printf("\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return io::run_driver("terrain_landslide", argc, argv, run); }
