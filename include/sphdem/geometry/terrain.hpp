#pragma once
/// \file
/// \brief Terrain rasters (digital elevation models): ESRI ASCII grid in plain C++, any GDAL
/// raster (GeoTIFF, ASCII grid, ...) when compiled with SPHDEM_HAVE_GDAL (link GDAL::GDAL),
/// NODATA cells as NaN, a local origin so that float particle coordinates keep their
/// precision, bilinear heights, and boundary particle layers that follow the terrain.
#include "sphdem/geometry/lattice.hpp"

#include <array>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#ifdef SPHDEM_HAVE_GDAL
#include <gdal.h>
#include <cpl_conv.h>
#endif

namespace sphdem::geometry {

/// \brief A regular elevation grid; node (i, j) (column i eastwards, row j northwards) sits at
/// (x0 + i cell, y0 + j cell). Heights NaN where the file has NODATA.
struct Raster {
  int ncols = 0, nrows = 0;
  double x0 = 0, y0 = 0;  ///< centre of the south-west cell, in the current (local) frame
  double cell = 0;
  std::vector<double> z;  ///< row-major, row 0 = southernmost
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< subtracted by to_local: world = local + origin
  std::string source;

  double at(int i, int j) const { return z[static_cast<std::size_t>(j) * ncols + i]; }
  double& at(int i, int j) { return z[static_cast<std::size_t>(j) * ncols + i]; }
  bool valid(int i, int j) const { return i >= 0 && j >= 0 && i < ncols && j < nrows && !std::isnan(at(i, j)); }
  long long nodata_count() const {
    long long n = 0;
    for (double v : z) n += std::isnan(v) ? 1 : 0;
    return n;
  }
  /// Bilinear height at (x, y); NaN outside the grid or next to a NODATA node.
  double height(double x, double y) const {
    double fx = (x - x0) / cell, fy = (y - y0) / cell;
    // Snap round-off onto nodes so that a node next to NODATA keeps its height.
    if (std::abs(fx - std::round(fx)) < 1e-9) fx = std::round(fx);
    if (std::abs(fy - std::round(fy)) < 1e-9) fy = std::round(fy);
    const int i = static_cast<int>(std::floor(fx)), j = static_cast<int>(std::floor(fy));
    if (i < 0 || j < 0 || i >= ncols || j >= nrows) return std::numeric_limits<double>::quiet_NaN();
    const int i1 = std::min(i + 1, ncols - 1), j1 = std::min(j + 1, nrows - 1);
    const double tx = fx - i, ty = fy - j;
    // Only nodes with a non-zero weight count: a point on a valid node or edge next to NODATA
    // still has a height.
    const double w[4] = {(1 - tx) * (1 - ty), tx * (1 - ty), (1 - tx) * ty, tx * ty};
    const double v[4] = {at(i, j), at(i1, j), at(i, j1), at(i1, j1)};
    double h = 0;
    for (int k = 0; k < 4; ++k)
      if (w[k] > 0) h += w[k] * v[k];  // NaN propagates
    return h;
  }
  /// Range of valid heights {min, max}.
  std::array<double, 2> z_range() const {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (double v : z)
      if (!std::isnan(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    return {lo, hi};
  }
  /// Sub-grid of ni x nj nodes from (i0, j0).
  Raster crop(int i0, int j0, int ni, int nj) const {
    if (i0 < 0 || j0 < 0 || ni < 1 || nj < 1 || i0 + ni > ncols || j0 + nj > nrows)
      throw std::invalid_argument("Raster::crop: window outside the grid of '" + source + "'");
    Raster r = *this;
    r.ncols = ni;
    r.nrows = nj;
    r.x0 = x0 + i0 * cell;
    r.y0 = y0 + j0 * cell;
    r.z.assign(static_cast<std::size_t>(ni) * nj, 0.0);
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) r.at(i, j) = at(i0 + i, j0 + j);
    return r;
  }
};

namespace detail {
inline constexpr double kMaxRasterSide = 1e6;        ///< columns or rows
inline constexpr long long kMaxRasterCells = 1LL << 26;  ///< 512 MB of doubles
/// A raster must hold at least one valid height, every one finite and of plausible size.
inline void check_raster(const Raster& r) {
  if (r.nodata_count() == static_cast<long long>(r.z.size()))
    throw std::runtime_error("terrain '" + r.source + "': every cell is NODATA");
  for (double v : r.z)
    if (!std::isnan(v) && !(std::abs(v) < 1e7))
      throw std::runtime_error("terrain '" + r.source + "': height " + std::to_string(v) +
                               " m is not plausible (NODATA value missing from the header?)");
  if (!std::isfinite(r.x0) || !std::isfinite(r.y0) || !(r.cell > 0) || !std::isfinite(r.cell))
    throw std::runtime_error("terrain '" + r.source + "': origin and cell size must be finite, cell size > 0");
}
}  // namespace detail

/// Moves the raster to a local frame: subtracts `o` (default: the south-west cell centre and
/// the lowest valid height), and adds it to `origin`, so world = local + origin.
inline void to_local(Raster& r, std::optional<Eigen::Vector3d> o = std::nullopt) {
  const Eigen::Vector3d shift = o ? *o : Eigen::Vector3d(r.x0, r.y0, r.z_range()[0]);
  r.x0 -= shift.x();
  r.y0 -= shift.y();
  for (double& v : r.z)
    if (!std::isnan(v)) v -= shift.z();
  r.origin += shift;
}

/// Reads an ESRI ASCII grid (xllcorner/xllcenter, yllcorner/yllcenter, cellsize, optional
/// NODATA_value); rows in the file run north to south.
inline Raster read_esri_ascii(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("terrain '" + path + "': cannot open");
  Raster r;
  r.source = path;
  double xll = 0, yll = 0, nodata = std::numeric_limits<double>::quiet_NaN();
  bool corner_x = false, corner_y = false, have_x = false, have_y = false;
  std::string key;
  std::streampos data_start = f.tellg();
  for (;;) {
    data_start = f.tellg();
    if (!(f >> key)) throw std::runtime_error("terrain '" + path + "': truncated header");
    std::string k = key;
    for (auto& ch : k) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (!k.empty() && (std::isdigit(static_cast<unsigned char>(k[0])) || k[0] == '-' || k[0] == '.')) break;
    double v = 0;
    if (!(f >> v) || !std::isfinite(v))
      throw std::runtime_error("terrain '" + path + "': bad header value for " + key);
    auto count = [&](const char* what) {
      if (!(v >= 1 && v <= detail::kMaxRasterSide) || v != std::floor(v))
        throw std::runtime_error("terrain '" + path + "': " + what + " must be a whole number in [1, " +
                                 std::to_string(static_cast<int>(detail::kMaxRasterSide)) + "]");
      return static_cast<int>(v);
    };
    if (k == "ncols") r.ncols = count("ncols");
    else if (k == "nrows") r.nrows = count("nrows");
    else if (k == "xllcorner") xll = v, corner_x = true, have_x = true;
    else if (k == "xllcenter") xll = v, have_x = true;
    else if (k == "yllcorner") yll = v, corner_y = true, have_y = true;
    else if (k == "yllcenter") yll = v, have_y = true;
    else if (k == "cellsize") r.cell = v;
    else if (k == "nodata_value") nodata = v;
    else throw std::runtime_error("terrain '" + path + "': unknown header key '" + key + "'");
  }
  if (r.ncols < 1 || r.nrows < 1 || !(r.cell > 0) || !have_x || !have_y)
    throw std::runtime_error("terrain '" + path + "': header needs ncols, nrows, cellsize > 0, xll*, yll*");
  const long long cells = static_cast<long long>(r.ncols) * r.nrows;
  // Each value takes at least two bytes (a digit and a separator): a header asking for more
  // cells than the file can hold is refused before the grid is allocated.
  f.seekg(0, std::ios::end);
  const long long bytes = static_cast<long long>(f.tellg());
  f.clear();
  if (cells > detail::kMaxRasterCells || cells > bytes / 2 + 1)
    throw std::runtime_error("terrain '" + path + "': header asks for " + std::to_string(r.ncols) + " x " +
                             std::to_string(r.nrows) + " cells, more than the file holds");
  r.x0 = corner_x ? xll + 0.5 * r.cell : xll;
  r.y0 = corner_y ? yll + 0.5 * r.cell : yll;
  f.seekg(data_start);
  r.z.assign(static_cast<std::size_t>(r.ncols) * r.nrows, 0.0);
  for (int row = 0; row < r.nrows; ++row)
    for (int i = 0; i < r.ncols; ++i) {
      double v;
      if (!(f >> v))
        throw std::runtime_error("terrain '" + path + "': expected " + std::to_string(cells) +
                                 " values, file ends or holds a non-number at row " + std::to_string(row));
      r.at(i, r.nrows - 1 - row) = (v == nodata) ? std::numeric_limits<double>::quiet_NaN() : v;
    }
  detail::check_raster(r);
  return r;
}

/// Writes an ESRI ASCII grid in world coordinates (local + origin), NODATA = -9999.
inline void write_esri_ascii(const std::string& path, const Raster& r) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("terrain '" + path + "': cannot create");
  f.precision(15);
  f << "ncols " << r.ncols << "\nnrows " << r.nrows << "\nxllcenter " << r.x0 + r.origin.x() << "\nyllcenter "
    << r.y0 + r.origin.y() << "\ncellsize " << r.cell << "\nNODATA_value -9999\n";
  f.precision(17);  // round-trips every double (the files hold float32 values)
  for (int row = r.nrows - 1; row >= 0; --row) {
    for (int i = 0; i < r.ncols; ++i) {
      const double v = r.at(i, row);
      f << (i ? " " : "") << (std::isnan(v) ? -9999.0 : v + r.origin.z());
    }
    f << "\n";
  }
}

#ifdef SPHDEM_HAVE_GDAL
/// Reads band 1 of any GDAL raster (GeoTIFF, ESRI ASCII, ...); north-up grids with square cells.
inline Raster read_raster_gdal(const std::string& path) {
  GDALAllRegister();
  GDALDatasetH ds = GDALOpen(path.c_str(), GA_ReadOnly);
  if (!ds) throw std::runtime_error("terrain '" + path + "': GDAL cannot open it");
  struct Closer {
    GDALDatasetH d;
    ~Closer() { GDALClose(d); }
  } closer{ds};
  double gt[6];
  if (GDALGetGeoTransform(ds, gt) != CE_None) throw std::runtime_error("terrain '" + path + "': no geotransform");
  for (double g : gt)
    if (!std::isfinite(g)) throw std::runtime_error("terrain '" + path + "': non-finite geotransform");
  if (!(gt[1] > 0)) throw std::runtime_error("terrain '" + path + "': cell width must be > 0");
  if (gt[2] != 0 || gt[4] != 0) throw std::runtime_error("terrain '" + path + "': rotated grids are not supported");
  if (std::abs(std::abs(gt[5]) - gt[1]) > 1e-9 * gt[1])
    throw std::runtime_error("terrain '" + path + "': cells must be square");
  Raster r;
  r.source = path;
  r.ncols = GDALGetRasterXSize(ds);
  r.nrows = GDALGetRasterYSize(ds);
  r.cell = gt[1];
  if (GDALGetRasterCount(ds) < 1) throw std::runtime_error("terrain '" + path + "': no raster band");
  if (r.ncols < 1 || r.nrows < 1 || static_cast<long long>(r.ncols) * r.nrows > detail::kMaxRasterCells)
    throw std::runtime_error("terrain '" + path + "': " + std::to_string(r.ncols) + " x " + std::to_string(r.nrows) +
                             " cells is empty or too large");
  GDALRasterBandH band = GDALGetRasterBand(ds, 1);
  int has_nodata = 0;
  const double nodata = GDALGetRasterNoDataValue(band, &has_nodata);
  std::vector<double> buf(static_cast<std::size_t>(r.ncols) * r.nrows);
  if (GDALRasterIO(band, GF_Read, 0, 0, r.ncols, r.nrows, buf.data(), r.ncols, r.nrows, GDT_Float64, 0, 0) != CE_None)
    throw std::runtime_error("terrain '" + path + "': GDAL read failed");
  // GDAL row 0 is the top edge (gt[5] < 0 for north-up).
  const bool north_up = gt[5] < 0;
  r.x0 = gt[0] + 0.5 * gt[1];
  r.y0 = north_up ? gt[3] + (r.nrows - 0.5) * gt[5] : gt[3] + 0.5 * gt[5];
  r.z.resize(buf.size());
  for (int row = 0; row < r.nrows; ++row)
    for (int i = 0; i < r.ncols; ++i) {
      const double v = buf[static_cast<std::size_t>(row) * r.ncols + i];
      r.at(i, north_up ? r.nrows - 1 - row : row) =
          (has_nodata && v == nodata) || std::isnan(v) ? std::numeric_limits<double>::quiet_NaN() : v;
    }
  detail::check_raster(r);
  return r;
}
#endif

/// Reads a terrain raster: through GDAL when available, else ESRI ASCII (.asc) only.
inline Raster read_raster(const std::string& path) {
#ifdef SPHDEM_HAVE_GDAL
  return read_raster_gdal(path);
#else
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  if (ext != ".asc" && ext != ".ASC")
    throw std::runtime_error("terrain '" + path + "': this build reads only ESRI ASCII (.asc); build with GDAL "
                             "(SPHDEM_HAVE_GDAL, link GDAL::GDAL) for GeoTIFF");
  return read_esri_ascii(path);
#endif
}

/// Boundary particles that follow the terrain: lattice points (spacing dx) at valid (x, y)
/// with height h(x, y) - layers dx <= z < h(x, y).
inline std::vector<Eigen::Vector3d> terrain_boundary_particles(const Raster& r, double dx, int layers) {
  if (!(dx > 0) || layers < 1) throw std::invalid_argument("terrain_boundary_particles: dx > 0, layers >= 1");
  const auto zr = r.z_range();
  Aabb box;
  box.extend(Eigen::Vector3d(r.x0, r.y0, zr[0] - layers * dx));
  box.extend(Eigen::Vector3d(r.x0 + (r.ncols - 1) * r.cell, r.y0 + (r.nrows - 1) * r.cell, zr[1]));
  std::vector<Eigen::Vector3d> pts;
  const LatticeRange lr = lattice_range(box, dx);
  for (int j = lr.lo.y(); j <= lr.hi.y(); ++j)
    for (int i = lr.lo.x(); i <= lr.hi.x(); ++i) {
      const double x = lattice_coord(i, dx), y = lattice_coord(j, dx);
      const double h = r.height(x, y);
      if (std::isnan(h)) continue;
      const int k0 = static_cast<int>(std::ceil((h - layers * dx) / dx - 0.5));
      for (int k = k0;; ++k) {
        const double z = lattice_coord(k, dx);
        if (z >= h) break;
        pts.emplace_back(x, y, z);
      }
    }
  return pts;
}

}  // namespace sphdem::geometry
