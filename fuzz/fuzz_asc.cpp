// libFuzzer harness: the ESRI ASCII grid reader of terrain.hpp, then what the terrain driver
// does with a raster (local frame, heights, boundary layers at a spacing of a few cells).
#include "fuzz_common.hpp"
#include "sphdem/geometry/terrain.hpp"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = sphdem_fuzz::write_input(data, size, ".asc");
  try {
    auto r = sphdem::geometry::read_esri_ascii(path);
    if (static_cast<long long>(r.z.size()) != static_cast<long long>(r.ncols) * r.nrows) std::abort();
    if (r.nodata_count() == static_cast<long long>(r.z.size())) return 0;
    sphdem::geometry::to_local(r);
    const auto zr = r.z_range();
    if (!std::isfinite(zr[0]) || !std::isfinite(zr[1])) std::abort();
    (void)r.height(r.x0 + 0.5 * r.cell, r.y0 + 0.5 * r.cell);
    // Boundary layers only for grids whose particle count stays small.
    const double dx = 2 * r.cell;
    const double span = (zr[1] - zr[0]) / dx + 4;
    if (span < 64 && static_cast<double>(r.ncols) * r.nrows < 4096) (void)sphdem::geometry::terrain_boundary_particles(r, dx, 2);
  } catch (const std::exception& e) {
    sphdem_fuzz::check_message(e, path);
  }
  return 0;
}
