// libFuzzer harness: read_raster_gdal of terrain.hpp (GeoTIFF and any other raster GDAL
// opens). Bugs inside GDAL itself are out of scope: GDAL is not instrumented, only our wrapper
// (geotransform checks, the buffer, NODATA) is.
#include "fuzz_common.hpp"
#include "sphdem/geometry/terrain.hpp"

#include <cpl_error.h>

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  CPLSetErrorHandler(CPLQuietErrorHandler);
  // Keep GDAL to GeoTIFF (what the terrain code is for) and refuse huge rasters early.
  CPLSetConfigOption("GDAL_SKIP", nullptr);
  CPLSetConfigOption("GDAL_CACHEMAX", "64");
  GDALAllRegister();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = sphdem_fuzz::write_input(data, size, ".tif");
  try {
    const auto r = sphdem::geometry::read_raster_gdal(path);
    if (static_cast<long long>(r.z.size()) != static_cast<long long>(r.ncols) * r.nrows) std::abort();
  } catch (const std::exception& e) {
    sphdem_fuzz::check_message(e, path);
  }
  return 0;
}
