// The readers' refusals, called directly (the driver cases of cases.cmake go through the CLI).
#include <doctest/doctest.h>

#include "sphdem/geometry/solid_check.hpp"
#include "sphdem/geometry/stl.hpp"
#include "sphdem/geometry/terrain.hpp"
#include "sphdem/io/scene.hpp"

#include <string>

#ifndef SPHDEM_BAD_INPUT_DIR
#define SPHDEM_BAD_INPUT_DIR "tests/bad_input/inputs"
#endif

namespace {
std::string input(const std::string& name) { return std::string(SPHDEM_BAD_INPUT_DIR) + "/" + name; }

template <class Fn>
std::string error_of(Fn&& fn) {
  try {
    fn();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

sphdem::geometry::TriangleMesh cube(double s, const Eigen::Vector3d& off) {
  using V = Eigen::Vector3d;
  sphdem::geometry::TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.push_back(off + s * V(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  // Outward faces of the unit cube with vertex i = (x, y, z) bits.
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q) {
    m.triangles.push_back({f[0], f[1], f[2]});
    m.triangles.push_back({f[0], f[2], f[3]});
  }
  return m;
}
}  // namespace

TEST_CASE("solid check: a cube passes, two crossing cubes are self-intersecting") {
  using namespace sphdem::geometry;
  const auto one = prepare_solid(cube(0.1, Eigen::Vector3d::Zero()), "cube");
  CHECK(one.volume == doctest::Approx(1e-3).epsilon(1e-12));
  CHECK(find_self_intersection(one.mesh)[0] == -1);
  // Two disjoint cubes: two shells, no crossing.
  TriangleMesh apart = cube(0.1, Eigen::Vector3d::Zero());
  TriangleMesh far = cube(0.1, Eigen::Vector3d(0.3, 0, 0));
  for (auto t : far.triangles) apart.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
  apart.vertices.insert(apart.vertices.end(), far.vertices.begin(), far.vertices.end());
  CHECK(find_self_intersection(apart)[0] == -1);
  // The same cubes overlapping (offsets off the face diagonals: a crossing exactly through
  // triangle edges is not detected).
  TriangleMesh both = cube(0.1, Eigen::Vector3d::Zero());
  TriangleMesh shifted = cube(0.1, Eigen::Vector3d(0.05, 0.04, 0.03));
  for (auto t : shifted.triangles) both.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
  both.vertices.insert(both.vertices.end(), shifted.vertices.begin(), shifted.vertices.end());
  CHECK(find_self_intersection(both)[0] >= 0);
  CHECK(error_of([&] { prepare_solid(both, "two_cubes"); }).find("mesh 'two_cubes': self-intersecting") == 0);
  MeshReadOptions lenient;
  lenient.allow_self_intersection = true;
  // Lenient: the crossing is no longer what stops it (two crossing shells may still enclose
  // nothing consistent).
  CHECK(error_of([&] { prepare_solid(both, "two_cubes", lenient); }).find("self-intersecting") == std::string::npos);
}

TEST_CASE("terrain: NODATA-only, oversized and non-integer headers are refused before allocating") {
  using sphdem::geometry::read_esri_ascii;
  CHECK(error_of([] { read_esri_ascii(input("terrain_nodata.asc")); }).find("every cell is NODATA") !=
        std::string::npos);
  CHECK(error_of([] { read_esri_ascii(input("terrain_huge_header.asc")); }).find("more than the file holds") !=
        std::string::npos);
  // Fuzz finding: "ncols 8.3e96" was cast to int (undefined behaviour).
  CHECK(error_of([] { read_esri_ascii(std::string(SPHDEM_FUZZ_DIR) + "/regressions/asc/ncols_huge_float_to_int_ub.asc"); })
            .find("must be a whole number") != std::string::npos);
}

TEST_CASE("scene: non-finite numbers, out-of-range integers and non-UTF-8 --set text are refused") {
  using sphdem::io::Scene;
  CHECK(error_of([] { Scene::from_string("a = nan").get<double>("a", 0.0); }) ==
        "scene key 'a' must be a finite number, got nan");
  CHECK(error_of([] { Scene::from_string("a = [1.0, inf]").get_array("a", {}); }) ==
        "scene key 'a' must hold finite numbers, got inf");
  CHECK(error_of([] { Scene::from_string("n = 4294967296").get<int>("n", 0); }) ==
        "scene key 'n' = 4294967296 is out of range");
  CHECK(Scene::from_string("n = -5").get<int>("n", 0) == -5);
  CHECK(error_of([] { Scene::from_texts("t", "", "", {"k=\xff"}); }) == "--set 'k': not valid UTF-8 text");
}
