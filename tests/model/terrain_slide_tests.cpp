// Terrain landslide model building (model/terrain_slide.hpp, model/foundation.hpp) on
// planar rasters, where lens volume, downslope direction and footing plane are known.
#include <doctest/doctest.h>

#include <cmath>

#include "sphdem/model/foundation.hpp"
#include "sphdem/model/terrain_slide.hpp"

using namespace sphdem;

namespace {
/// z = a x + b y on a 200 x 200 m grid of 2 m cells.
geometry::Raster plane(double a, double b) {
  geometry::Raster r;
  r.ncols = r.nrows = 101;
  r.cell = 2.0;
  r.z.resize(101 * 101);
  for (int j = 0; j < r.nrows; ++j)
    for (int i = 0; i < r.ncols; ++i) r.at(i, j) = a * i * r.cell + b * j * r.cell + 50;
  return r;
}
model::ReleaseLens lens() {
  model::ReleaseLens l;
  l.center = {100, 100};
  l.azimuth_deg = 30;
  l.half_length = 40;
  l.half_width = 25;
  l.depth = 10;
  l.exponent = 4;
  return l;
}
}  // namespace

TEST_CASE("release lens: thickness T0 (1 - r^n), projection along the flow") {
  const auto l = lens();
  CHECK(l.depth_at(100, 100) == doctest::Approx(10.0));
  const Eigen::Vector2d tip = l.center + l.dir() * l.half_length;
  CHECK(l.depth_at(tip.x(), tip.y()) == doctest::Approx(0.0).scale(1));
  const Eigen::Vector2d half = l.center + l.lateral() * (0.5 * l.half_width);  // r = 1/2: 1 - 1/16
  CHECK(l.depth_at(half.x(), half.y()) == doctest::Approx(10.0 * 15 / 16));
  CHECK(l.along(Eigen::Vector3d(tip.x(), tip.y(), 0)) == doctest::Approx(40.0));
}

TEST_CASE("make_release on a plane: lens volume pi L W T0 n / (n + 2) and the downslope azimuth") {
  const double a = -0.3, b = 0.1;  // downhill towards +x, -y
  const auto r = model::make_release(plane(a, b), lens(), "plane");
  // Integral of T0 (1 - r^4) over the ellipse: T0 pi L W (1 - 2 / 6); 1 m quadrature within 1 %.
  CHECK(r.volume == doctest::Approx(10.0 * M_PI * 40 * 25 * 4.0 / 6.0).epsilon(0.01));
  CHECK(r.downslope_azimuth_deg == doctest::Approx(std::atan2(-b, -a) * 180 / M_PI).epsilon(1e-9));
  const auto mass = r.mass();
  CHECK(mass.contains(Eigen::Vector3d(100, 100, 50 + a * 100 + b * 100 + 5)));
  CHECK_FALSE(mass.contains(Eigen::Vector3d(100, 100, 50 + a * 100 + b * 100 + 11)));
  CHECK(mass.clearance(Eigen::Vector3d(100, 100, 50 + a * 100 + b * 100 + 5)) > 0);
  CHECK_THROWS_AS(model::make_release(plane(a, b), [] { auto l = lens(); l.center = {-500, -500}; return l; }(), "plane"),
                  std::invalid_argument);
}

TEST_CASE("fill_soil: every lattice site in the mass, none within 0.99 dx of a rock particle") {
  const auto r = model::make_release(plane(-0.3, 0.1), lens(), "plane");
  const auto mass = r.mass();
  const double dx = 4.0;
  const auto empty = model::fill_soil(mass, {}, dx);
  CHECK(empty.body_sites == static_cast<long>(empty.soil.size()));
  CHECK(static_cast<double>(empty.body_sites) * dx * dx * dx == doctest::Approx(r.volume).epsilon(0.1));
  // One cubic rock at the lens centre: the soil keeps clear of its particles (brute force).
  model::RockInstance rock;
  const Eigen::Vector3d c(100, 100, 50 - 30 + 10 + 5);
  rock.part.mesh = model::box_mesh(c - Eigen::Vector3d::Constant(4), c + Eigen::Vector3d::Constant(4));
  model::discretise(rock.part, dx);
  REQUIRE_FALSE(rock.part.fill.empty());
  const auto fill = model::fill_soil(mass, {rock}, dx);
  CHECK(fill.body_sites == empty.body_sites);
  CHECK(fill.rock_particles == static_cast<long>(rock.part.fill.size()));
  long expected = 0;
  for (const auto& p : empty.soil) {
    bool near = geometry::MeshInside(rock.part.mesh)(p);
    for (const auto& q : rock.part.fill) near = near || (q - p).norm() < 0.99 * dx;
    expected += near ? 0 : 1;
  }
  CHECK(static_cast<long>(fill.soil.size()) == expected);
  CHECK(fill.soil.size() < empty.soil.size());
}

TEST_CASE("footing on a plane: the least-squares slab is the plane; the building rests on it") {
  const double a = 0.2, b = -0.1;
  const auto bed = plane(a, b);
  const Eigen::Vector3d size(20, 10, 8);
  const auto f = model::fit_footing(bed, {100, 100}, 0.3, size, 1.0, "test");
  CHECK(f.slope_deg == doctest::Approx(std::atan(std::hypot(a, b)) * 180 / M_PI).epsilon(1e-9));
  CHECK(f.slab.origin.z() == doctest::Approx(50 + a * 100 + b * 100).epsilon(1e-9));
  CHECK(f.slab.normal.dot(Eigen::Vector3d(-a, -b, 1).normalized()) == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(f.slab.half_u == doctest::Approx(11.0));
  const auto body = model::building_on(f, size, 1e6, 9.81, 2.0, "house");
  CHECK(body.building);
  CHECK(body.mass == doctest::Approx(1e6 / 9.81).epsilon(1e-9));
  double dmin = 1e30;
  for (const auto& p : body.particles) dmin = std::min(dmin, (p - f.slab.origin).dot(f.slab.normal));
  CHECK(dmin == doctest::Approx(0.5 * 2.0 * (1 - 1e-3)).epsilon(1e-9));  // one radius above the slab
  CHECK_THROWS_AS(model::fit_footing(bed, {199, 100}, 0, size, 1.0, "edge"), std::invalid_argument);
  // Terrain particles under the slab (within `depth` of it) are left out.
  const auto all = model::terrain_particles(bed, 2.0, 2, {}, 2.0);
  const auto cut = model::terrain_particles(bed, 2.0, 2, {f}, 2.0);
  CHECK(cut.size() < all.size());
  long covered = 0;
  for (const auto& p : cut) covered += f.slab.covers(p, 2.0) ? 1 : 0;
  CHECK(covered == 0);
}
