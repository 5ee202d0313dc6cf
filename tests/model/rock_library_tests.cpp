// The carried rock library (data/rocks/): closed solids, decimation volume change under 1 %.
#include <doctest/doctest.h>

#include "shared_library.hpp"

using namespace sphdem;

TEST_CASE("rock library: 20 closed scanned stones, decimation changed each volume by < 1 %") {
  const model::RockLibrary& lib = shared_rock_library();
  REQUIRE(lib.shapes.size() == 20);
  double worst = 0;
  for (const auto& s : lib.shapes) {
    CAPTURE(s.name);
    const auto topo = geometry::check_topology(s.mesh);
    CHECK(topo.closed());
    CHECK(topo.consistently_oriented());
    CHECK(topo.components == 1);
    CHECK(s.mesh.triangles.size() <= 2000);
    // Stored mesh vs the csv record of the same file (guards against a stale csv) ...
    CHECK(s.props.volume == doctest::Approx(s.recorded_volume).scale(0).epsilon(1e-5));
    // ... and vs the original scan's outer shell (issue 5: decimation changes volume < 1 %).
    const double change = std::abs(s.props.volume - s.original_volume) / s.original_volume;
    CHECK(change < 0.01);
    worst = std::max(worst, change);
    // Hand-sized stones in metres, recentred.
    CHECK(s.props.equivalent_diameter > 0.03);
    CHECK(s.props.equivalent_diameter < 0.3);
    CHECK(s.props.centroid.norm() < 1e-6);
  }
  MESSAGE("largest decimation volume change: " << 100 * worst << " %");
}
