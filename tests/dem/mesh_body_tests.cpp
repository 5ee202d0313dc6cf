// Bodies from meshes: mass properties come from the mesh (divergence theorem), not from the
// particles. The box and icosphere checks of geometry::mass_properties are in
// tests/model/mesh_tests.cpp; here a sphere-like polyhedron with a closed form (the regular
// icosahedron) and the body builder.
#include <doctest/doctest.h>

#include <cmath>

#include "sphdem/dem/mesh_body.hpp"
#include "sphdem/dem/primitives.hpp"
#include "sphdem/geometry/mesh.hpp"

using namespace sphdem;

namespace {
/// Regular icosahedron of edge 2: vertices (0, +-1, +-phi) and cyclic permutations; faces are
/// the vertex triples at mutual distance 2, then oriented outward.
geometry::TriangleMesh icosahedron() {
  const double p = (1 + std::sqrt(5.0)) / 2;
  geometry::TriangleMesh m;
  for (double s1 : {-1.0, 1.0})
    for (double s2 : {-p, p}) {
      m.vertices.emplace_back(0, s1, s2);
      m.vertices.emplace_back(s1, s2, 0);
      m.vertices.emplace_back(s2, 0, s1);
    }
  const int n = static_cast<int>(m.vertices.size());
  auto edge = [&](int a, int b) { return std::abs((m.vertices[a] - m.vertices[b]).norm() - 2.0) < 1e-12; };
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      for (int c = b + 1; c < n; ++c)
        if (edge(a, b) && edge(b, c) && edge(a, c)) m.triangles.push_back({a, b, c});
  geometry::orient_outward(m);
  return m;
}
}  // namespace

TEST_CASE("icosahedron (sphere-like): volume and inertia equal the closed form to 1e-9") {
  auto m = icosahedron();
  REQUIRE(m.triangles.size() == 20);
  const double a = 2.0, phi = (1 + std::sqrt(5.0)) / 2, rho = 2650.0;
  geometry::translate(m, Eigen::Vector3d(100, -50, 7));
  const auto mp = geometry::mass_properties(m, rho);
  // V = 5 (3 + sqrt 5) a^3 / 12; solid regular icosahedron I = m a^2 phi^2 / 10 (isotropic).
  const double v = 5.0 * (3.0 + std::sqrt(5.0)) * a * a * a / 12.0;
  CHECK(mp.volume == doctest::Approx(v).epsilon(1e-9));
  CHECK((mp.centroid - Eigen::Vector3d(100, -50, 7)).norm() < 1e-9);
  const double i_ref = mp.mass * a * a * phi * phi / 10.0;
  CHECK((mp.inertia - Eigen::Matrix3d::Identity() * i_ref).norm() < 1e-9 * i_ref);
}

TEST_CASE("mesh_body: particles inside the mesh, mass properties from the mesh") {
  auto m = icosahedron();
  const auto mp = geometry::mass_properties(m, 2000.0);
  const auto solid = dem::mesh_body(m, 2000.0, 0.2, dem::MeshFill::solid, "ico");
  const auto shell = dem::mesh_body(m, 2000.0, 0.2, dem::MeshFill::surface, "ico_shell");
  CHECK(solid.mass == doctest::Approx(mp.mass).epsilon(1e-12));
  CHECK((solid.inertia - mp.inertia).norm() < 1e-12 * mp.inertia.norm());
  CHECK(shell.mass == doctest::Approx(mp.mass).epsilon(1e-12));
  CHECK(shell.particles.size() < solid.particles.size());
  CHECK(solid.particle_radius == doctest::Approx(0.1));
  // Lattice points fill the solid: count ~ volume / spacing^3.
  const double expected = mp.volume / (0.2 * 0.2 * 0.2);
  CHECK(std::abs(static_cast<double>(solid.particles.size()) - expected) / expected < 0.1);
  geometry::MeshInside inside(m);
  for (const auto& p : solid.particles) CHECK(inside(p));
  solid.validate();
}

TEST_CASE("box_body and sphere_body: closed-form mass, lattice fill") {
  const auto b = dem::box_body(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0.3, 0.2, 0.1), 0.1, 1000.0);
  CHECK(b.particles.size() == 6 * 4 * 2);
  CHECK(b.mass == doctest::Approx(1000.0 * 0.6 * 0.4 * 0.2));
  CHECK(b.inertia(0, 0) == doctest::Approx(b.mass * (0.04 + 0.01) / 3));
  const auto s = dem::sphere_body(Eigen::Vector3d::Zero(), 0.5, 0.1, 1000.0);
  CHECK(s.mass == doctest::Approx(1000.0 * 4.0 / 3.0 * M_PI * 0.125));
  for (const auto& p : s.particles) CHECK(p.norm() <= 0.45 + 1e-12);
}
