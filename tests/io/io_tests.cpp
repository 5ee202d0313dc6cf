// Scene parsing, overrides and unknown keys; summary, CSV and VTU output.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sphdem/io/csv.hpp"
#include "sphdem/io/scene.hpp"
#include "sphdem/io/summary.hpp"
#include "sphdem/io/vtk_series.hpp"

#if defined(SPHDEM_HAVE_VTK)
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>
#endif

using sphdem::io::Scene;
using sphdem::io::SceneError;

namespace {
const char* kDefault = R"(
dim = 2
[material]
density = 2650.0
friction_deg = 19.8
[column]
width = 0.2
[[slope.layer]]
cohesion = 3000
bottom = [[0.0, 0.0], [10.0, 0.0]]
)";

Scene parse(std::vector<std::string> args) {
  args.insert(args.begin(), "driver");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return Scene::from_args(static_cast<int>(argv.size()), argv.data(), "driver", kDefault);
}
std::string tmpdir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("sphdem_io_" + name);
  std::filesystem::remove_all(p);
  return p.string();
}
}  // namespace

TEST_CASE("scene reads defaults, --set overrides, and records every value used") {
  auto s = parse({"--set", "material.friction_deg=25", "--set", "column.width=1", "--out", tmpdir("a")});
  CHECK(s.get<double>("material.friction_deg", 0.0) == 25.0);
  CHECK(s.get<double>("column.width", 0.0) == 1.0);  // integer accepted as real
  CHECK(s.get<double>("material.density", 0.0) == 2650.0);
  CHECK(s.get<int>("dim", 3) == 2);
  CHECK(s.get<double>("time.end", 0.5) == 0.5);  // absent: the fallback, recorded
  const auto layers = s.tables("slope.layer");
  REQUIRE(layers.size() == 1);
  CHECK(layers[0].get<double>("cohesion", 0.0) == 3000.0);
  CHECK(layers[0].get_points("bottom", {})[1][0] == 10.0);
  CHECK_NOTHROW(s.reject_unknown());
  CHECK(s.inputs().at("time.end") == 0.5);
  CHECK(s.inputs().at("slope.layer[0].cohesion") == 3000.0);
}

TEST_CASE("scene rejects unknown keys, bad types, missing files and bad arguments") {
  auto s = parse({"--set", "material.frction_deg=25"});
  s.get<double>("material.friction_deg", 0.0);
  s.get<double>("material.density", 0.0);
  s.get<double>("column.width", 0.0);
  s.get<int>("dim", 3);
  for (auto& l : s.tables("slope.layer")) {
    l.get<double>("cohesion", 0);
    l.get_points("bottom", {});
  }
  CHECK_THROWS_WITH_AS(s.reject_unknown(), doctest::Contains("material.frction_deg"), SceneError);
  auto t = parse({"--set", "material.density=dense"});
  CHECK_THROWS_WITH_AS(t.get<double>("material.density", 0.0), doctest::Contains("must be a number"), SceneError);
  CHECK_THROWS_WITH_AS(parse({"--scene", "/nonexistent/scene.toml"}), doctest::Contains("not found"), SceneError);
  CHECK_THROWS_WITH_AS(parse({"--bogus"}), doctest::Contains("unknown argument"), SceneError);
  CHECK_THROWS_WITH_AS(parse({"--set", "novalue"}), doctest::Contains("key=value"), SceneError);
}

TEST_CASE("scene file overrides the built-in scene key by key") {
  const auto dir = tmpdir("b");
  std::filesystem::create_directories(dir);
  const auto file = dir + "/s.toml";
  std::ofstream(file) << "[material]\nfriction_deg = 30.0\n";
  auto s = parse({"--scene", file, "--set", "material.density=2000"});
  CHECK(s.get<double>("material.friction_deg", 0.0) == 30.0);
  CHECK(s.get<double>("material.density", 0.0) == 2000.0);
  CHECK(s.get<double>("column.width", 0.0) == doctest::Approx(0.2));
  std::ofstream(file) << "[material\n";
  CHECK_THROWS_WITH_AS(parse({"--scene", file}), doctest::Contains("cannot parse"), SceneError);
}

TEST_CASE("summary, csv and vtu series are written") {
  const auto dir = tmpdir("c");
  auto s = parse({"--out", dir});
  s.get<double>("material.density", 0.0);
  sphdem::io::Summary sum(s);
  sum["runout_m"] = 0.31;
  sum.write();
  std::ifstream in(dir + "/summary.json");
  const auto j = nlohmann::json::parse(in);
  CHECK(j.at("runout_m") == 0.31);
  CHECK(j.at("inputs").at("material.density") == 2650.0);
  {
    sphdem::io::CsvWriter csv(dir + "/f.csv", {"t", "f"});
    csv.row({0.0, 1.5});
    CHECK_THROWS(csv.row({1.0}));
  }
  std::ifstream c(dir + "/f.csv");
  std::string header, row;
  std::getline(c, header);
  std::getline(c, row);
  CHECK(header == "t,f");
  CHECK(row == "0,1.5");

  sphdem::io::VtuSeries series(dir, "soil");
  std::vector<std::array<double, 3>> pts = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}};
  sphdem::io::PointFields fields;
  fields.scalars["density"] = {1, 2, 3};
  fields.vectors["velocity"] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  fields.integers["body"] = {-1, 0, 1};
  const auto path = series.write(0.0, pts, fields);
  series.write(0.1, pts, fields);
  CHECK(std::filesystem::exists(series.pvd_path()));
  fields.scalars["density"] = {1, 2};
  CHECK_THROWS_WITH(series.write(0.2, pts, fields), doctest::Contains("density"));
#if defined(SPHDEM_HAVE_VTK)
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  auto* grid = reader->GetOutput();
  REQUIRE(grid->GetNumberOfPoints() == 3);
  CHECK(grid->GetPoint(2)[1] == 2.0);
  CHECK(grid->GetPointData()->GetArray("density")->GetTuple1(2) == 3.0);
  CHECK(grid->GetPointData()->GetArray("velocity")->GetComponent(1, 1) == 1.0);
  CHECK(grid->GetPointData()->GetArray("body")->GetTuple1(0) == -1.0);
#endif
}
