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
