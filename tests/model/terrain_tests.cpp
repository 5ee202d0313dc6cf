// Terrain rasters: the carried LiDAR crop (data/terrain), NODATA, local origin, GDAL/GeoTIFF.
#include <doctest/doctest.h>

#include "sphdem/geometry/terrain.hpp"

#include <cstdio>
#include <filesystem>

using namespace sphdem::geometry;

namespace {
std::string crop_path() { return std::string(SPHDEM_DATA_DIR) + "/terrain/avaWog_crop64.asc"; }
}  // namespace

TEST_CASE("ESRI ASCII terrain: NODATA, heights, local origin keeps float precision") {
  Raster r = read_esri_ascii(crop_path());
  CHECK(r.ncols == 64);
  CHECK(r.nrows == 64);
  CHECK(r.nodata_count() == 1416);  // data/terrain/SOURCES.md
  CHECK(r.cell == doctest::Approx(4.997678230579).scale(0).epsilon(1e-12));
  CHECK(r.x0 == doctest::Approx(167655.25552061).scale(0).epsilon(1e-12));
  const auto zr = r.z_range();
  CHECK(zr[0] > 1361.0);
  CHECK(zr[1] < 1716.0);
  // Bilinear interpolation reproduces nodes and is NaN next to NODATA.
  int checked = 0;
  for (int j = 0; j < r.nrows; j += 7)
    for (int i = 0; i < r.ncols; i += 7) {
      const double h = r.height(r.x0 + i * r.cell, r.y0 + j * r.cell);
      if (r.valid(i, j) && r.valid(std::min(i + 1, 63), j) && r.valid(i, std::min(j + 1, 63)) &&
          r.valid(std::min(i + 1, 63), std::min(j + 1, 63))) {
        CHECK(h == doctest::Approx(r.at(i, j)).scale(0).epsilon(1e-12));
        ++checked;
      }
      if (!r.valid(i, j)) CHECK(std::isnan(h));
    }
  CHECK(checked > 20);
  // World coordinates ~1e5 m: float32 spacing there is ~0.016 m; local coordinates fix that.
  // A valid interior point (all four nodes valid).
  double fi = -1, fj = -1;
  for (int j = 10; j < 60 && fi < 0; ++j)
    for (int i = 10; i < 60 && fi < 0; ++i)
      if (r.valid(i, j) && r.valid(i + 1, j) && r.valid(i, j + 1) && r.valid(i + 1, j + 1)) fi = i + 0.3, fj = j + 0.1;
  REQUIRE(fi > 0);
  const double xw = r.x0 + fi * r.cell;
  CHECK(std::abs(static_cast<float>(xw) - xw) > 1e-4);
  const Raster w = r;
  to_local(r);
  CHECK(r.x0 == 0.0);
  CHECK(r.y0 == 0.0);
  CHECK(r.z_range()[0] == 0.0);
  CHECK(r.origin.x() == doctest::Approx(w.x0).scale(0).epsilon(1e-15));
  const double xl = fi * r.cell;
  CHECK(std::abs(static_cast<float>(xl) - xl) < 1e-5);
  const double hl = r.height(xl, fj * r.cell) + r.origin.z();
  CHECK(!std::isnan(hl));
  CHECK(hl == doctest::Approx(w.height(w.x0 + xl, w.y0 + fj * w.cell)).scale(0).epsilon(1e-12));
  // Round trip through the writer restores world coordinates and NODATA.
  const auto tmp = (std::filesystem::temp_directory_path() / "sphdem_terrain_rt.asc").string();
  write_esri_ascii(tmp, r);
  const Raster back = read_esri_ascii(tmp);
  CHECK(back.nodata_count() == 1416);
  CHECK(back.x0 == doctest::Approx(w.x0).scale(0).epsilon(1e-15));
  for (std::size_t k = 0; k < w.z.size(); k += 13)
    if (!std::isnan(w.z[k])) CHECK(back.z[k] == doctest::Approx(w.z[k]).scale(0).epsilon(1e-15));
  std::remove(tmp.c_str());
  CHECK_THROWS_WITH_AS(read_esri_ascii("/nonexistent/dem.asc"), doctest::Contains("/nonexistent/dem.asc"),
                       std::runtime_error);
}

TEST_CASE("terrain boundary particles follow the surface and skip NODATA") {
  Raster r = read_esri_ascii(crop_path());
  to_local(r);
  const double dx = 2.0;
  const int layers = 3;
  const auto pts = terrain_boundary_particles(r, dx, layers);
  REQUIRE(!pts.empty());
  std::size_t columns = 0;
  int bad = 0;
  for (const auto& p : pts) {
    const double h = r.height(p.x(), p.y());
    if (std::isnan(h) || !(p.z() < h) || !(p.z() >= h - layers * dx)) ++bad;
  }
  CHECK(bad == 0);
  // Exactly `layers` particles per valid column.
  const LatticeRange lr = lattice_range([&] {
    Aabb b;
    b.extend(Eigen::Vector3d(0, 0, 0));
    b.extend(Eigen::Vector3d(63 * r.cell, 63 * r.cell, 0));
    return b;
  }(), dx);
  for (int j = lr.lo.y(); j <= lr.hi.y(); ++j)
    for (int i = lr.lo.x(); i <= lr.hi.x(); ++i)
      if (!std::isnan(r.height(lattice_coord(i, dx), lattice_coord(j, dx)))) ++columns;
  CHECK(pts.size() == columns * layers);
}

#ifdef SPHDEM_HAVE_GDAL
TEST_CASE("GDAL: the same terrain as GeoTIFF and as ASCII grid reads identically") {
  const Raster a = read_esri_ascii(crop_path());
  const Raster g = read_raster(crop_path());  // GDAL's AAIGrid driver
  CHECK(g.ncols == a.ncols);
  CHECK(g.x0 == doctest::Approx(a.x0).scale(0).epsilon(1e-12));
  CHECK(g.y0 == doctest::Approx(a.y0).scale(0).epsilon(1e-12));
  CHECK(g.nodata_count() == a.nodata_count());
  // Write a GeoTIFF with GDAL, read it back through read_raster.
  GDALAllRegister();
  const auto tif = (std::filesystem::temp_directory_path() / "sphdem_terrain_test.tif").string();
  GDALDatasetH src = GDALOpen(crop_path().c_str(), GA_ReadOnly);
  REQUIRE(src != nullptr);
  GDALDatasetH dst = GDALCreateCopy(GDALGetDriverByName("GTiff"), tif.c_str(), src, FALSE, nullptr, nullptr, nullptr);
  REQUIRE(dst != nullptr);
  GDALClose(dst);
  GDALClose(src);
  const Raster t = read_raster(tif);
  CHECK(t.ncols == 64);
  CHECK(t.nodata_count() == 1416);
  CHECK(t.x0 == doctest::Approx(a.x0).scale(0).epsilon(1e-12));
  CHECK(t.y0 == doctest::Approx(a.y0).scale(0).epsilon(1e-12));
  for (std::size_t k = 0; k < a.z.size(); ++k)
    if (!std::isnan(a.z[k])) CHECK(t.z[k] == doctest::Approx(a.z[k]).scale(0).epsilon(1e-6));
  std::remove(tif.c_str());
}
#endif
