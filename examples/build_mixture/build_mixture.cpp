// Builds the soil-rock mixture model of the paper's default slope: rocks at a target volume
// content in the sliding body, soil particles around them, boundary and wall particles, the
// house. Writes VTK (particles and rock meshes), model.json (the rock list), summary.json and a
// PNG. See docs/model.md.
#include "sphdem/io/driver.hpp"
#include "sphdem/io/plot.hpp"
#include "sphdem/io/scene.hpp"
#include "sphdem/io/summary.hpp"
#include "sphdem/io/vtk_series.hpp"
#include "sphdem/model/mixture.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>

namespace {

const char* kDefaultScene = R"(# The paper's default slope body (334.84 m3) with rocks of [1.5 m, 2.5 m] at 10 %.
[rocks]
content = 0.10     # volume fraction of the sliding body
seed = 1
size_min = 1.5     # m, see size_definition
size_definition = "equivalent"  # size = volume-equivalent sphere diameter; "longest": longest principal extent
size_max = 2.5
density = 2731.7   # kg/m3 (paper, Table 2)

[slope]
end_length = 0.0   # ellipsoidal end zones of the body (m); 0: full-width extrusion

[particles]
dx = 0.3           # lattice spacing = particle diameter (paper: radius 0.15 m)
boundary_layers = 3
side_walls = true
wall_height = 3.0
)";

const char* kPlot = R"PY(import csv, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
rows = list(csv.DictReader(open(sys.argv[1])))
def pick(kind):
    r = [q for q in rows if q["kind"] == kind]
    return ([float(q["x"]) for q in r], [float(q["y"]) for q in r], [float(q["z"]) for q in r], [int(q["id"]) for q in r])
fig, axs = plt.subplots(2, 1, figsize=(10, 7.5), gridspec_kw={"height_ratios": [1.4, 1]})
soil, bnd, rock, house = pick("soil"), pick("boundary"), pick("rock"), pick("house")
ax = axs[0]
ax.scatter(bnd[0], bnd[2], s=0.5, c="0.3", label="boundary")
ax.scatter(soil[0], soil[2], s=1.0, c="#d9b36c", label="soil (SPH)")
ax.scatter(rock[0], rock[2], s=2.0, c=rock[3], cmap="tab20", label="rocks (DEM)")
ax.scatter(house[0], house[2], s=1.5, c="tab:red", label="house (DEM)")
ax.set_aspect("equal"); ax.set_xlabel("x (m)"); ax.set_ylabel("z (m)")
ax.set_title(sys.argv[3])
ax.legend(loc="upper right", fontsize=7, markerscale=4)
ax = axs[1]
ax.scatter(soil[0], soil[1], s=1.0, c="#d9b36c")
ax.scatter(rock[0], rock[1], s=2.0, c=rock[3], cmap="tab20")
ax.scatter(house[0], house[1], s=1.5, c="tab:red")
ax.set_aspect("equal"); ax.set_xlabel("x (m)"); ax.set_ylabel("y (m)")
ax.set_title("plan view (rock particles drawn over the soil)")
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=130)
)PY";

// 3D render of the rock meshes and the house in the sliding body (mplot3d).
const char* kPlot3d = R"PY(import json, sys, re
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from mpl_toolkits.mplot3d.art3d import Poly3DCollection
txt = open(sys.argv[1]).read()
def block(name):
    m = re.search(r'Name="%s"[^>]*>(.*?)</DataArray>' % name, txt, re.S)
    return np.array(m.group(1).split(), dtype=float)
pts = re.search(r'<Points>\s*<DataArray[^>]*>(.*?)</DataArray>', txt, re.S).group(1)
P = np.array(pts.split(), dtype=float).reshape(-1, 3)
T = block("connectivity").astype(int).reshape(-1, 3)
rid = block("rock_id").astype(int)
mj = json.load(open(sys.argv[2]))
fig = plt.figure(figsize=(10, 6))
ax = fig.add_subplot(111, projection="3d")
cmap = plt.cm.tab20
colors = [cmap(i % 20) if i >= 0 else (0.8, 0.2, 0.2, 1.0) for i in rid]
light = np.array([0.3, -0.5, 0.8]); light /= np.linalg.norm(light)
tri = P[T]
n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)
shade = 0.45 + 0.55 * np.clip(n @ light, 0, 1)
fc = np.array(colors)[:, :3] * shade[:, None]
ax.add_collection3d(Poly3DCollection(tri, facecolors=fc, edgecolors="none"))
b = mj["body"]; xc, zc, r = b["circle"]; W = mj["width"]
xs = np.linspace(b["x_entry"], b["x_exit"], 60)
zs = zc - np.sqrt(np.maximum(r * r - (xs - xc) ** 2, 0))
for y in (0.0, W):
    ax.plot(xs, [y] * len(xs), zs, "k-", lw=0.8)
x_hi = mj.get("house", {}).get("hi", [b["x_exit"] + 8])[0] + 1
sx0 = np.array(mj["surface"])[:, 0]; sz0 = np.array(mj["surface"])[:, 1]
sx = np.linspace(b["x_entry"] - 1, x_hi, 200); sz = np.interp(sx, sx0, sz0)
for y in (0.0, W):
    ax.plot(sx, [y] * len(sx), sz, color="0.4", lw=0.8)
for x in (b["x_entry"], b["x_exit"]):
    ax.plot([x, x], [0, W], [np.interp(x, sx0, sz0)] * 2, color="0.4", lw=0.8)
ax.set_xlim(b["x_entry"] - 1, x_hi)
ax.set_ylim(-1, W + 1); ax.set_zlim(min(zs) - 1, max(sz) + 1)
ax.set_box_aspect((ax.get_xlim()[1] - ax.get_xlim()[0], W + 2, ax.get_zlim()[1] - ax.get_zlim()[0]))
ax.view_init(elev=28, azim=-62)
ax.set_xlabel("x (m)"); ax.set_ylabel("y (m)"); ax.set_zlabel("z (m)")
ax.set_title(sys.argv[4])
fig.tight_layout()
fig.savefig(sys.argv[3], dpi=130)
)PY";

std::vector<std::array<double, 3>> arr(const std::vector<Eigen::Vector3d>& v) {
  std::vector<std::array<double, 3>> o;
  o.reserve(v.size());
  for (const auto& p : v) o.push_back({p.x(), p.y(), p.z()});
  return o;
}

// Rock meshes as one VTK XML PolyData file with a rock_id cell field.
void write_meshes_vtp(const std::string& path, const std::vector<sphdem::model::RockInstance>& rocks,
                      const sphdem::model::RigidPart* house) {
  std::vector<const sphdem::geometry::TriangleMesh*> meshes;
  for (const auto& r : rocks) meshes.push_back(&r.part.mesh);
  if (house) meshes.push_back(&house->mesh);
  std::size_t nv = 0, nt = 0;
  for (auto* m : meshes) nv += m->vertices.size(), nt += m->triangles.size();
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
    << "<PolyData>\n<Piece NumberOfPoints=\"" << nv << "\" NumberOfPolys=\"" << nt << "\">\n"
    << "<CellData Scalars=\"rock_id\">\n<DataArray type=\"Int32\" Name=\"rock_id\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < meshes.size(); ++k)
    for (std::size_t t = 0; t < meshes[k]->triangles.size(); ++t)
      f << (k < rocks.size() ? static_cast<long>(k) : -1L) << "\n";
  f << "</DataArray>\n</CellData>\n<Points>\n<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (auto* m : meshes)
    for (const auto& v : m->vertices) f << v.x() << " " << v.y() << " " << v.z() << "\n";
  f << "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
  std::size_t base = 0;
  for (auto* m : meshes) {
    for (const auto& t : m->triangles) f << base + t[0] << " " << base + t[1] << " " << base + t[2] << "\n";
    base += m->vertices.size();
  }
  f << "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 1; i <= nt; ++i) f << 3 * i << "\n";
  f << "</DataArray>\n</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

int run(int argc, char** argv) {
  using namespace sphdem;
  auto scene = io::Scene::from_args(argc, argv, "build_mixture", kDefaultScene);
  model::RockOptions ro;
  ro.content = scene.get<double>("rocks.content", 0.10);
  ro.seed = static_cast<std::uint64_t>(scene.get<int>("rocks.seed", 1));
  ro.size_min = scene.get<double>("rocks.size_min", 1.5);
  ro.size_max = scene.get<double>("rocks.size_max", 2.5);
  ro.density = scene.get<double>("rocks.density", 2731.7);
  const std::string size_def = scene.get<std::string>("rocks.size_definition", "equivalent");
  if (size_def == "equivalent") ro.size_definition = model::SizeDefinition::Equivalent;
  else if (size_def == "longest") ro.size_definition = model::SizeDefinition::Longest;
  else throw std::invalid_argument("rocks.size_definition must be \"equivalent\" or \"longest\", not \"" + size_def + "\"");
  const std::string lib_dir = scene.get<std::string>("rocks.library", model::default_rock_dir().string());
  model::ParticleOptions po;
  po.dx = scene.get<double>("particles.dx", 0.3);
  po.boundary_layers = scene.get<int>("particles.boundary_layers", 3);
  po.side_walls = scene.get<bool>("particles.side_walls", true);
  po.wall_height = scene.get<double>("particles.wall_height", 3.0);
  const double end_length = scene.get<double>("slope.end_length", 0.0);
  const bool render3d = scene.get<bool>("output.render_3d", true);
  scene.reject_unknown();
  if (scene.get<int>("rocks.seed", 1) < 0) throw std::invalid_argument("rocks.seed must be >= 0");

  io::Summary sum(scene);  // its clock gives wall_s: start it before the work
  const model::RockLibrary lib = model::load_rock_library(lib_dir);
  const model::Slope3D slope = model::default_paper_slope(end_length);
  const auto t0 = std::chrono::steady_clock::now();
  const model::MixtureModel M = model::build_mixture(slope, lib, ro, po);
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Particles: VTK series with one frame each.
  const std::string out = scene.out_dir();
  io::VtuSeries("" + out, "soil").write(0.0, arr(M.soil));
  io::VtuSeries(out, "boundary").write(0.0, arr(M.boundary));
  if (!M.walls.empty()) io::VtuSeries(out, "walls").write(0.0, arr(M.walls));
  std::vector<Eigen::Vector3d> rp;
  io::PointFields rf;
  for (std::size_t k = 0; k < M.rocks.size(); ++k) {
    const auto& part = M.rocks[k].part;
    std::vector<std::int32_t> surf(part.fill.size(), 0);
    for (int i : part.surface) surf[static_cast<std::size_t>(i)] = 1;
    for (std::size_t i = 0; i < part.fill.size(); ++i) {
      rp.push_back(part.fill[i]);
      rf.integers["rock_id"].push_back(static_cast<std::int32_t>(k));
      rf.integers["surface"].push_back(surf[i]);
    }
  }
  io::VtuSeries(out, "rocks").write(0.0, arr(rp), rf);
  if (M.house) io::VtuSeries(out, "house").write(0.0, arr(M.house->fill));
  write_meshes_vtp(scene.path("rock_meshes.vtp"), M.rocks, M.house ? &*M.house : nullptr);

  // model.json: what a solver driver needs besides the particle files.
  nlohmann::json mj;
  mj["dx"] = M.dx;
  mj["width"] = M.width;
  mj["body"] = {{"volume", M.body_volume},
                {"circle", {M.body.circle().xc, M.body.circle().yc, M.body.circle().r}},
                {"x_entry", M.body.x_entry()},
                {"x_exit", M.body.x_exit()}};
  mj["surface"] = nlohmann::json::array();
  for (const auto& q : slope.section.surface.points()) mj["surface"].push_back({q.x(), q.y()});
  mj["rocks"] = nlohmann::json::array();
  for (const auto& r : M.rocks) {
    const auto& p = r.part.props;
    mj["rocks"].push_back({{"shape", r.shape_name},
                           {"diameter", r.diameter},
                           {"size", r.size},
                           {"scale", r.scale},
                           {"rotation_wxyz", {r.rotation.w(), r.rotation.x(), r.rotation.y(), r.rotation.z()}},
                           {"position", {r.position.x(), r.position.y(), r.position.z()}},
                           {"volume", p.volume},
                           {"mass", p.mass},
                           {"inertia", {p.inertia(0, 0), p.inertia(1, 1), p.inertia(2, 2), p.inertia(0, 1),
                                        p.inertia(0, 2), p.inertia(1, 2)}},
                           {"particles", r.part.fill.size()},
                           {"surface_particles", r.part.surface.size()}});
  }
  if (M.house) {
    const auto hb = slope.house_box();
    mj["house"] = {{"lo", {hb.lo.x(), hb.lo.y(), hb.lo.z()}},
                   {"hi", {hb.hi.x(), hb.hi.y(), hb.hi.z()}},
                   {"mass", M.house->props.mass},
                   {"particles", M.house->fill.size()}};
  }
  std::ofstream(scene.path("model.json")) << mj.dump(1) << "\n";

  std::size_t n_rock = rp.size();
  sum["rock_content_target"] = M.content_target;
  sum["rock_content_achieved"] = M.content_mesh;
  sum["rock_content_particles"] = M.content_particles;
  sum["rock_content_error"] = std::abs(M.content_mesh - M.content_target) / std::max(M.content_target, 1e-300);
  sum["rock_content_particles_error"] =
      std::abs(M.content_particles - M.content_target) / std::max(M.content_target, 1e-300);
  sum["rocks"] = M.rocks.size();
  sum["rock_particles"] = n_rock;
  sum["soil_particles"] = M.soil.size();
  sum["boundary_particles"] = M.boundary.size();
  sum["wall_particles"] = M.walls.size();
  sum["house_particles"] = M.house ? M.house->fill.size() : 0;
  sum["body_volume"] = M.body_volume;
  sum["body_volume_particles"] = M.body_volume_particles;
  sum["slope_fs"] = slope.factor_of_safety();
  sum["slope_width"] = slope.width;
  sum["build_s"] = build_s;
  sum["particles"] = M.soil.size() + n_rock + M.boundary.size() + M.walls.size() + (M.house ? M.house->fill.size() : 0);
  sum["steps"] = 0;
  sum["simulated_s"] = 0.0;
  sum["backend"] = "serial";
  sum["scalar"] = "double";
  sum.write();
  std::printf("build_mixture: %zu rocks, content %.5f (mesh) / %.5f (particles) for target %.5f; %zu soil, %zu rock, "
              "%zu boundary, %zu wall particles; %.2f s\n",
              M.rocks.size(), M.content_mesh, M.content_particles, M.content_target, M.soil.size(), n_rock,
              M.boundary.size(), M.walls.size(), build_s);

  // Picture: side and plan views (the study's slice through the mid-width is not needed).
  {
    std::ofstream csv(scene.path("particles.csv"));
    csv << "x,y,z,kind,id\n";
    for (const auto& p : M.soil) csv << p.x() << "," << p.y() << "," << p.z() << ",soil,-1\n";
    for (const auto& p : M.boundary)
      if (std::abs(p.y() - 0.5 * M.width) < 0.5 * M.dx + 1e-9 || p.y() < M.dx) csv << p.x() << "," << p.y() << "," << p.z() << ",boundary,-1\n";
    for (std::size_t i = 0; i < rp.size(); ++i)
      csv << rp[i].x() << "," << rp[i].y() << "," << rp[i].z() << ",rock," << rf.integers["rock_id"][i] << "\n";
    if (M.house)
      for (const auto& p : M.house->fill) csv << p.x() << "," << p.y() << "," << p.z() << ",house,-1\n";
  }
  char title[200];
  std::snprintf(title, sizeof title, "soil-rock mixture: %zu rocks, content %.2f %% (target %.2f %%), seed %llu",
                M.rocks.size(), 100 * M.content_mesh, 100 * M.content_target,
                static_cast<unsigned long long>(M.seed));
  io::run_python_code(kPlot, scene.path("plot_model.py"),
                      {scene.path("particles.csv"), scene.path("build_mixture.png"), title});
  if (render3d)
    io::run_python_code(kPlot3d, scene.path("plot_model_3d.py"),
                        {scene.path("rock_meshes.vtp"), scene.path("model.json"), scene.path("model_3d.png"), title});
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sphdem::io::run_driver("build_mixture", argc, argv, run); }
