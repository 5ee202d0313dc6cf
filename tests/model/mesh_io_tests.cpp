// VTK mesh reading (STL/OBJ/PLY) of the carried rock library.
#include <doctest/doctest.h>

#include "sphdem/geometry/mesh_io.hpp"

#include <fstream>

using namespace sphdem::geometry;

TEST_CASE("read_mesh: OBJ and PLY round trip, errors name the file") {
  const auto dir = std::filesystem::temp_directory_path();
  const auto obj = dir / "sphdem_tet_test.obj";
  {
    std::ofstream f(obj);
    // Tetrahedron with inward winding: must be flipped, volume 1/6.
    f << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 2 3 4\nf 1 3 4\n";
  }
  const MeshReport r = read_mesh_report(obj);
  CHECK(r.volume == doctest::Approx(1.0 / 6.0));
  CHECK(r.topology.closed());
  const auto ply = dir / "sphdem_tet_test.ply";
  write_mesh(ply, r.mesh);
  const TriangleMesh back = read_mesh(ply);
  CHECK(back.triangles.size() == 4);
  CHECK(mass_properties(back).volume == doctest::Approx(1.0 / 6.0));
  {
    std::ofstream f(obj);
    f << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 2 3 4\n";  // open
  }
  CHECK_THROWS_WITH_AS(read_mesh(obj), doctest::Contains("sphdem_tet_test.obj"), std::runtime_error);
  CHECK_THROWS_WITH_AS(read_mesh(dir / "missing_rock.stl"), doctest::Contains("missing_rock.stl"),
                       std::runtime_error);
  std::filesystem::remove(obj);
  std::filesystem::remove(ply);
}

TEST_CASE("read_mesh through VTK agrees with the plain STL reader on a carried rock") {
  // eesd_scan_02: scan 01 folds through itself locally, which prepare_solid now refuses.
  const std::string path = std::string(SPHDEM_DATA_DIR) + "/rocks/eesd_scan_02.stl";
  const MeshReport vtk = read_mesh_report(path);
  const MeshReport plain = prepare_solid(read_stl_soup(path), path);
  CHECK(vtk.mesh.triangles.size() == plain.mesh.triangles.size());
  CHECK(vtk.topology.closed());
  CHECK(vtk.volume == doctest::Approx(plain.volume).scale(0).epsilon(1e-9));
  CHECK(vtk.flipped == 0);  // the carried copies are stored outward
}

TEST_CASE("decimate (VTK quadric, QEM fallback) keeps a closed solid and its volume within 1 %") {
  // A bumpy closed surface: a sphere with radial noise, ~20k triangles -> 2000.
  TriangleMesh m;
  const int nu = 100, nv = 100;
  m.vertices.emplace_back(0, 0, 1);
  for (int i = 1; i < nv; ++i)
    for (int j = 0; j < nu; ++j) {
      const double th = 3.14159265358979 * i / nv, ph = 2 * 3.14159265358979 * j / nu;
      const double r = 1.0 + 0.05 * std::sin(5 * ph) * std::sin(4 * th);
      m.vertices.emplace_back(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th));
    }
  m.vertices.emplace_back(0, 0, -1);
  auto id = [&](int i, int j) { return 1 + (i - 1) * nu + (j % nu); };
  const int south = static_cast<int>(m.vertices.size()) - 1;
  for (int j = 0; j < nu; ++j) m.triangles.push_back({0, id(1, j), id(1, j + 1)});
  for (int i = 1; i < nv - 1; ++i)
    for (int j = 0; j < nu; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  for (int j = 0; j < nu; ++j) m.triangles.push_back({south, id(nv - 1, j + 1), id(nv - 1, j)});
  const MeshReport in = prepare_solid(m, "bumpy sphere");
  std::string method;
  const TriangleMesh d = decimate(in.mesh, 2000, &method);
  const MeshReport out = prepare_solid(d, "decimated bumpy sphere");
  MESSAGE("decimated with " << method << ": " << out.mesh.triangles.size() << " triangles, volume change "
                            << 100 * (out.volume - in.volume) / in.volume << " %");
  CHECK(out.topology.closed());
  CHECK(out.mesh.triangles.size() <= 2200);
  CHECK(std::abs(out.volume - in.volume) / in.volume < 0.01);
}
