// Bishop's simplified method for a layered 2D slope: factor of safety of a fixed circle or of
// the critical circle found by a grid + pattern search. Default scene: the paper's default
// slope (docs/model.md). Scenes for the references: acads_1a.toml, fredlund_krahn.toml.
#include "sphdem/io/driver.hpp"
#include "sphdem/io/plot.hpp"
#include "sphdem/io/scene.hpp"
#include "sphdem/io/summary.hpp"
#include "sphdem/model/bishop.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace {

const char* kDefaultScene = R"(# The paper's default slope (include/sphdem/model/slope3d.hpp): H = 11.35 m at 40 deg,
# c = 10 kPa, phi = 21.3 deg, gamma = 20 kN/m3. Critical-circle search (no search keys).
title = "sphdem default paper slope"
[slope]
surface = [[0.0, 11.35], [22.7, 11.35], [36.22637, 0.0], [61.22637, 0.0]]

[[slope.layer]]
name = "soil"
bottom = [[0.0, -11.35], [61.22637, -11.35]]
cohesion = 10.0e3
friction_deg = 21.3
unit_weight = 20.0e3
)";

nlohmann::json points_json(const sphdem::model::Polyline& p) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& q : p.points()) j.push_back({q.x(), q.y()});
  return j;
}

using sphdem::io::Scene;

sphdem::model::SlopeSection read_section(const Scene& scene) {
  using namespace sphdem::model;
  SlopeSection s;
  s.surface = Polyline::from_pairs(scene.get_points("slope.surface", {}), "slope.surface");
  for (const auto& t : scene.tables("slope.layer")) {
    SoilLayer L;
    L.name = t.get<std::string>("name", "layer");
    L.bottom = Polyline::from_pairs(t.get_points("bottom", {}), "slope.layer.bottom");
    L.cohesion = t.get<double>("cohesion", 0.0);
    L.friction_deg = t.get<double>("friction_deg", 0.0);
    L.unit_weight = t.get<double>("unit_weight", 0.0);
    s.layers.push_back(L);
  }
  s.ru = scene.get<double>("water.ru", 0.0);
  if (scene.has("water.piezometric"))
    s.piezometric = Polyline::from_pairs(scene.get_points("water.piezometric", {}), "water.piezometric");
  s.unit_weight_water = scene.get<double>("water.unit_weight", 9.81e3);
  s.validate("scene");
  return s;
}

/// The slip circle analysed: the fixed one or the search's best.
struct Solution {
  sphdem::model::BishopResult best;
  int tried = 1;
  std::string mode;
};

sphdem::model::CircleSearch read_search(const Scene& scene, const sphdem::model::BishopOptions& bo) {
  sphdem::model::CircleSearch g;
  const auto xc = scene.get_array("search.xc", {0.0, 0.0});
  const auto yc = scene.get_array("search.yc", {0.0, 0.0});
  const auto rr = scene.get_array("search.r", {0.0, 0.0});
  if (xc.size() != 2 || yc.size() != 2 || rr.size() != 2)
    throw std::invalid_argument("search.xc, search.yc, search.r must be [min, max]");
  g.xc_min = xc[0], g.xc_max = xc[1], g.yc_min = yc[0], g.yc_max = yc[1], g.r_min = rr[0], g.r_max = rr[1];
  g.nx = scene.get<int>("search.nx", 21);
  g.ny = scene.get<int>("search.ny", 21);
  g.nr = scene.get<int>("search.nr", 21);
  g.refine = scene.get<bool>("search.refine", true);
  g.min_depth = scene.get<double>("search.min_depth", 0.0);
  g.bishop = bo;
  return g;
}

Solution solve(const Scene& scene, const sphdem::model::SlopeSection& s, const sphdem::model::BishopOptions& bo) {
  using namespace sphdem::model;
  Solution r;
  if (scene.has("search.circle")) {
    r.mode = "fixed circle";
    const Circle c{scene.get<double>("search.circle.xc", 0.0), scene.get<double>("search.circle.yc", 0.0),
                   scene.get<double>("search.circle.r", 0.0)};
    r.best = bishop_fs(s, c, bo);
    if (!r.best.valid) throw std::runtime_error("search.circle is not a valid slip circle: " + r.best.reason);
  } else {
    r.mode = "critical-circle search";
    const SearchResult q = search_critical_circle(s, read_search(scene, bo));
    if (!q.best.valid) throw std::runtime_error("the search found no valid slip circle (check search ranges)");
    r.best = q.best;
    r.tried = q.circles_tried;
  }
  return r;
}

void report(sphdem::io::Summary& sum, const Solution& r) {
  const auto& best = r.best;
  sum["mode"] = r.mode;
  sum["fs"] = best.fs;
  sum["fs_ordinary"] = best.fs_ordinary;
  sum["circle_xc"] = best.circle.xc;
  sum["circle_yc"] = best.circle.yc;
  sum["circle_r"] = best.circle.r;
  sum["x_entry"] = best.x_entry;
  sum["x_exit"] = best.x_exit;
  sum["slices"] = best.slices;
  sum["sliding_area"] = best.area;
  sum["circles_tried"] = r.tried;
  sum["direction"] = best.direction;
  sum["particles"] = 0;
  sum["steps"] = 0;
  sum["simulated_s"] = 0.0;
  sum["backend"] = "serial";
  sum["scalar"] = "double";
}

void write_slices(const std::string& path, const sphdem::model::BishopResult& best) {
  std::ofstream csv(path);
  csv << "x,width,y_base,y_top,weight,alpha_deg,u,layer\n";
  for (const auto& q : best.slice_data)
    csv << q.x << "," << q.width << "," << q.y_base << "," << q.y_top << "," << q.weight << ","
        << q.alpha * 180.0 / sphdem::model::kPi << "," << q.u << "," << q.layer << "\n";
}

/// section.json: the geometry and the circle, for the picture.
void write_section(const std::string& path, const std::string& title, const sphdem::model::SlopeSection& s,
                   const sphdem::model::BishopResult& best) {
  nlohmann::json geo;
  geo["title"] = title;
  geo["surface"] = points_json(s.surface);
  geo["layers"] = nlohmann::json::array();
  for (const auto& L : s.layers)
    geo["layers"].push_back({{"name", L.name}, {"bottom", points_json(L.bottom)}, {"cohesion", L.cohesion},
                             {"friction_deg", L.friction_deg}, {"unit_weight", L.unit_weight}});
  if (s.piezometric) geo["piezometric"] = points_json(*s.piezometric);
  geo["circle"] = {{"xc", best.circle.xc}, {"yc", best.circle.yc}, {"r", best.circle.r},
                   {"x_entry", best.x_entry}, {"x_exit", best.x_exit}, {"fs", best.fs}};
  std::ofstream(path) << geo.dump(1) << "\n";
}

int run(int argc, char** argv) {
  auto scene = Scene::from_args(argc, argv, "slope_stability", kDefaultScene);
  const auto s = read_section(scene);
  sphdem::model::BishopOptions bo;
  bo.slices = scene.get<int>("bishop.slices", 200);
  bo.keep_slices = true;
  const std::string title = scene.get<std::string>("title", "Bishop simplified method");
  const Solution r = solve(scene, s, bo);
  scene.reject_unknown();
  const auto& best = r.best;
  std::printf("slope_stability (%s): FS = %.4f (ordinary method %.4f), circle (%.3f, %.3f) R = %.3f, "
              "entry x = %.3f, exit x = %.3f, %d slices, %d circles\n",
              r.mode.c_str(), best.fs, best.fs_ordinary, best.circle.xc, best.circle.yc, best.circle.r, best.x_entry,
              best.x_exit, best.slices, r.tried);
  sphdem::io::Summary sum(scene);
  report(sum, r);
  write_slices(scene.path("slices.csv"), best);
  write_section(scene.path("section.json"), title, s, best);
  sum.write();
  sphdem::io::run_plot_script(std::string(SPHDEM_EXAMPLE_DIR) + "/plot_section.py", scene.out_dir(),
                              {scene.path("section.json"), scene.path("slope_stability.png")});
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sphdem::io::run_driver("slope_stability", argc, argv, run); }
