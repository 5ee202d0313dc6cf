// Mesh topology, mass properties against closed forms, point-in-mesh, rotations.
#include <doctest/doctest.h>

#include "sphdem/geometry/mass_properties.hpp"
#include "sphdem/geometry/mesh.hpp"
#include "sphdem/geometry/solid_check.hpp"
#include "sphdem/geometry/stl.hpp"

#include <cstdio>
#include <filesystem>

using namespace sphdem::geometry;

namespace {
// Axis-aligned box [0,a]x[0,b]x[0,c], outward winding.
TriangleMesh box(double a, double b, double c) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back((i & 1) * a, ((i >> 1) & 1) * b, ((i >> 2) & 1) * c);
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

// Icosphere of radius r by subdividing an icosahedron n times.
TriangleMesh icosphere(double r, int n) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh m;
  for (auto v : {Eigen::Vector3d(-1, t, 0), Eigen::Vector3d(1, t, 0), Eigen::Vector3d(-1, -t, 0),
                 Eigen::Vector3d(1, -t, 0), Eigen::Vector3d(0, -1, t), Eigen::Vector3d(0, 1, t),
                 Eigen::Vector3d(0, -1, -t), Eigen::Vector3d(0, 1, -t), Eigen::Vector3d(t, 0, -1),
                 Eigen::Vector3d(t, 0, 1), Eigen::Vector3d(-t, 0, -1), Eigen::Vector3d(-t, 0, 1)})
    m.vertices.push_back(v.normalized());
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int s = 0; s < n; ++s) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized());
      return mid[key] = static_cast<int>(m.vertices.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (auto tr : m.triangles) {
      const int a = midpoint(tr[0], tr[1]), b = midpoint(tr[1], tr[2]), c = midpoint(tr[2], tr[0]);
      next.push_back({tr[0], a, c});
      next.push_back({tr[1], b, a});
      next.push_back({tr[2], c, b});
      next.push_back({a, b, c});
    }
    m.triangles = next;
  }
  for (auto& v : m.vertices) v *= r;
  return m;
}
}  // namespace

TEST_CASE("box: volume, centroid and inertia equal the closed forms") {
  // Solid cuboid: I_xx = m (b^2 + c^2) / 12 about the centroid.
  const double a = 2, b = 3, c = 5, rho = 2650;
  TriangleMesh m = box(a, b, c);
  translate(m, Eigen::Vector3d(1e3, -2e3, 50));  // far from the origin: checks conditioning
  const auto topo = check_topology(m);
  CHECK(topo.closed());
  CHECK(topo.consistently_oriented());
  CHECK(topo.components == 1);
  const MassProperties p = mass_properties(m, rho);
  CHECK(p.volume == doctest::Approx(a * b * c).scale(0).epsilon(1e-12));
  CHECK(p.mass == doctest::Approx(rho * a * b * c).scale(0).epsilon(1e-12));
  CHECK((p.centroid - Eigen::Vector3d(1e3 + 1, -2e3 + 1.5, 52.5)).norm() < 1e-9);
  const double mass = p.mass;
  CHECK(p.inertia(0, 0) == doctest::Approx(mass * (b * b + c * c) / 12).scale(0).epsilon(1e-9));
  CHECK(p.inertia(1, 1) == doctest::Approx(mass * (a * a + c * c) / 12).scale(0).epsilon(1e-9));
  CHECK(p.inertia(2, 2) == doctest::Approx(mass * (a * a + b * b) / 12).scale(0).epsilon(1e-9));
  CHECK(std::abs(p.inertia(0, 1)) < 1e-6 * mass);
  CHECK(p.equivalent_diameter == doctest::Approx(std::cbrt(6 * 30 / 3.14159265358979323846)).scale(0).epsilon(1e-12));
}

TEST_CASE("icosphere: volume and inertia converge to the sphere's") {
  const double r = 0.7;
  const TriangleMesh m = icosphere(r, 5);
  const MassProperties p = mass_properties(m, 1.0);
  const double v = 4.0 / 3.0 * 3.14159265358979323846 * r * r * r;
  // Inscribed polyhedron of 20480 faces: volume deficit ~ 1e-3 relative.
  CHECK(p.volume == doctest::Approx(v).scale(0).epsilon(2e-3));
  CHECK(p.volume < v);
  CHECK(p.inertia(0, 0) == doctest::Approx(0.4 * p.mass * r * r).scale(0).epsilon(4e-3));
  CHECK(p.principal_moments(2) / p.principal_moments(0) == doctest::Approx(1.0).scale(0).epsilon(1e-3));
}

TEST_CASE("rotated mesh: inertia transforms as R I R^T, volume invariant") {
  std::mt19937_64 rng(7);
  TriangleMesh m = box(1, 2, 3);
  const MassProperties p0 = mass_properties(m, 3.0);
  const Eigen::Matrix3d R = random_rotation(rng).toRotationMatrix();
  transform(m, R, Eigen::Vector3d(4, 5, 6));
  const MassProperties p1 = mass_properties(m, 3.0);
  CHECK(p1.volume == doctest::Approx(p0.volume).scale(0).epsilon(1e-12));
  CHECK((p1.inertia - R * p0.inertia * R.transpose()).norm() < 1e-10 * p0.inertia.norm());
  CHECK((p1.principal_moments - p0.principal_moments).norm() < 1e-10 * p0.inertia.norm());
}

TEST_CASE("weld, check and orient: soup, holes, inward and mixed winding") {
  TriangleMesh soup;
  const TriangleMesh b = box(1, 1, 1);
  for (auto t : b.triangles) {
    const int base = static_cast<int>(soup.vertices.size());
    for (int k = 0; k < 3; ++k) soup.vertices.push_back(b.vertices[t[k]]);
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  TriangleMesh w = weld(soup);
  CHECK(w.vertices.size() == 8);
  CHECK(check_topology(w).closed());

  // Inward: all flipped, fixed with a note.
  TriangleMesh inward = b;
  for (auto& t : inward.triangles) std::swap(t[1], t[2]);
  CHECK(signed_volume(inward) == doctest::Approx(-1.0));
  MeshReport r = prepare_solid(inward, "inward.stl");
  CHECK(r.flipped == 12);
  CHECK(r.volume == doctest::Approx(1.0));
  REQUIRE(r.notes.size() == 1);
  CHECK(r.notes[0].find("flipped") != std::string::npos);

  // Mixed: one triangle wrong; orient_outward makes it consistent.
  TriangleMesh mixed = b;
  std::swap(mixed.triangles[3][1], mixed.triangles[3][2]);
  CHECK(check_topology(mixed).inconsistent_edges == 3);
  CHECK(orient_outward(mixed) == 1);
  CHECK(check_topology(mixed).consistently_oriented());
  CHECK(signed_volume(mixed) == doctest::Approx(1.0));

  // Open: error names the file and says "not closed".
  TriangleMesh open = b;
  open.triangles.pop_back();
  CHECK_THROWS_WITH_AS(prepare_solid(open, "holey.stl"), doctest::Contains("holey.stl"), std::runtime_error);
  CHECK_THROWS_WITH_AS(prepare_solid(open, "holey.stl"), doctest::Contains("not closed"), std::runtime_error);

  // Non-manifold: an extra triangle on an existing edge.
  TriangleMesh nm = b;
  nm.vertices.emplace_back(0.5, -1, 0.5);
  nm.triangles.push_back({0, 1, 8});
  CHECK_THROWS_WITH_AS(prepare_solid(nm, "fin.obj"), doctest::Contains("not manifold"), std::runtime_error);

  // Units: a 300 m "rock" is implausible with max_extent 100 m.
  TriangleMesh big = b;
  scale(big, 300.0);
  MeshReadOptions opt;
  opt.max_extent = 100;
  CHECK_THROWS_WITH_AS(prepare_solid(big, "mm_rock.ply", opt), doctest::Contains("units"), std::runtime_error);
  opt.unit_scale = 1e-3;
  CHECK(prepare_solid(big, "mm_rock.ply", opt).volume == doctest::Approx(0.027));
}

TEST_CASE("contains: inside/outside of a sphere and a box") {
  const TriangleMesh s = icosphere(1.0, 3);
  std::mt19937_64 rng(3);
  int wrong = 0;
  for (int i = 0; i < 600; ++i) {
    const Eigen::Vector3d p(2.4 * uniform01(rng) - 1.2, 2.4 * uniform01(rng) - 1.2, 2.4 * uniform01(rng) - 1.2);
    const double rr = p.norm();
    if (rr > 0.99 && rr < 1.0) continue;  // between the inscribed polyhedron and the sphere
    if (contains(s, p) != (rr < 1.0)) ++wrong;
  }
  CHECK(wrong == 0);
  const TriangleMesh b = box(1, 2, 3);
  CHECK(contains(b, Eigen::Vector3d(0.5, 1, 1.5)));
  CHECK_FALSE(contains(b, Eigen::Vector3d(1.5, 1, 1.5)));
  CHECK(distance_to_surface(b, Eigen::Vector3d(0.5, 1, 1.5)) == doctest::Approx(0.5));
  CHECK(distance_to_surface(b, Eigen::Vector3d(2, 3, 4)) == doctest::Approx(std::sqrt(3.0)));
}

TEST_CASE("random_rotation is uniform on SO(3)") {
  // For Haar-uniform R the rotated z axis is uniform on the sphere: E[z_i] = 0, E[z_i^2] = 1/3;
  // the angle t has density (1 - cos t)/pi, so E[tr R] = E[1 + 2 cos t] = 0 and E[(tr R)^2] = 1.
  std::mt19937_64 rng(11);
  const int n = 20000;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(), sq = Eigen::Vector3d::Zero();
  double trace = 0, max_det_err = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Matrix3d R = random_rotation(rng).toRotationMatrix();
    max_det_err = std::max(max_det_err, std::abs(R.determinant() - 1));
    const Eigen::Vector3d z = R.col(2);
    mean += z;
    sq += z.cwiseProduct(z);
    trace += R.trace();
  }
  mean /= n;
  sq /= n;
  trace /= n;
  CHECK(max_det_err < 1e-12);
  // 4 standard errors: sd(z_i) = 1/sqrt(3), sd(tr R) = 1.
  for (int k = 0; k < 3; ++k) {
    CHECK(std::abs(mean[k]) < 4 * 0.577 / std::sqrt(n));
    CHECK(std::abs(sq[k] - 1.0 / 3.0) < 4 * 0.30 / std::sqrt(n));
  }
  CHECK(std::abs(trace) < 4 * 1.0 / std::sqrt(n));
  // Same seed, same sequence.
  std::mt19937_64 a(5), b(5);
  CHECK(random_rotation(a).coeffs() == random_rotation(b).coeffs());
}

TEST_CASE("scale_to_equivalent_diameter and STL round trip") {
  TriangleMesh m = box(1, 2, 3);
  const double f = scale_to_equivalent_diameter(m, 2.0);
  CHECK(f > 0);
  CHECK(mass_properties(m).equivalent_diameter == doctest::Approx(2.0).scale(0).epsilon(1e-12));
  CHECK(mass_properties(m).volume == doctest::Approx(sphere_volume(2.0)).scale(0).epsilon(1e-12));
  const auto path = (std::filesystem::temp_directory_path() / "sphdem_box_test.stl").string();
  write_stl(path, m);
  const MeshReport r = prepare_solid(read_stl_soup(path), path);
  CHECK(r.mesh.vertices.size() == 8);
  CHECK(r.volume == doctest::Approx(sphere_volume(2.0)).scale(0).epsilon(1e-6));  // float storage
  std::remove(path.c_str());
  CHECK_THROWS_WITH_AS(read_stl_soup("/nonexistent/rock.stl"), doctest::Contains("/nonexistent/rock.stl"),
                       std::runtime_error);
}

#include "sphdem/geometry/decimate.hpp"

TEST_CASE("decimate_qem keeps a closed manifold and the volume") {
  // An ellipsoid-like stretched sphere, 5120 -> 1000 triangles.
  TriangleMesh m = icosphere(1.0, 4);
  for (auto& v : m.vertices) v = Eigen::Vector3d(2.0 * v.x(), v.y(), 0.5 * v.z());
  const double v0 = signed_volume(m);
  const TriangleMesh d = decimate_qem(m, 1000);
  const auto topo = check_topology(d);
  CHECK(d.triangles.size() <= 1000);
  CHECK(d.triangles.size() >= 990);
  CHECK(topo.closed());
  CHECK(topo.consistently_oriented());
  CHECK(topo.components == 1);
  CHECK(std::abs(signed_volume(d) - v0) / v0 < 0.01);
}
