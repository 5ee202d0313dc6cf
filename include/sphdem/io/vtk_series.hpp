#pragma once
/// \file
/// \brief VTK XML time series (VTU frames + a PVD collection) written in plain
/// C++, so drivers need no VTK library and the GPU machine can write frames.
///
/// Points become vertex cells; fields are Float32 (Int32 for integer fields),
/// base64 binary inline. The PVD is rewritten after every frame, so a killed
/// run leaves a valid series of the frames it finished.
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sphdem::io {

namespace detail {
inline std::string base64(const std::uint8_t* data, std::size_t n) {
  static const char* tbl = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve(4 * ((n + 2) / 3));
  for (std::size_t i = 0; i < n; i += 3) {
    const std::uint32_t b0 = data[i], b1 = i + 1 < n ? data[i + 1] : 0, b2 = i + 2 < n ? data[i + 2] : 0;
    const std::uint32_t v = (b0 << 16) | (b1 << 8) | b2;
    out += tbl[(v >> 18) & 63];
    out += tbl[(v >> 12) & 63];
    out += i + 1 < n ? tbl[(v >> 6) & 63] : '=';
    out += i + 2 < n ? tbl[v & 63] : '=';
  }
  return out;
}

/// VTK's inline binary block: a UInt32 byte count, then the data, one base64 run.
template <class T>
std::string vtk_binary(const std::vector<T>& values) {
  const std::uint32_t bytes = static_cast<std::uint32_t>(values.size() * sizeof(T));
  std::vector<std::uint8_t> buf(sizeof(std::uint32_t) + bytes);
  std::memcpy(buf.data(), &bytes, sizeof bytes);
  if (bytes) std::memcpy(buf.data() + sizeof bytes, values.data(), bytes);
  return base64(buf.data(), buf.size());
}
}  // namespace detail

/// \brief One frame's particle fields by name.
struct PointFields {
  std::map<std::string, std::vector<double>> scalars;
  std::map<std::string, std::vector<std::array<double, 3>>> vectors;
  std::map<std::string, std::vector<std::int32_t>> integers;
};

/// \brief A named series `<dir>/<name>_NNNN.vtu` with `<dir>/<name>.pvd`.
class VtuSeries {
 public:
  VtuSeries(std::string dir, std::string name) : dir_(std::move(dir)), name_(std::move(name)) {
    std::filesystem::create_directories(dir_);
  }

  /// Writes one frame at simulated time `time`; returns the VTU path.
  std::string write(double time, const std::vector<std::array<double, 3>>& points, const PointFields& fields = {}) {
    const std::size_t n = points.size();
    auto check = [&](const std::string& field, std::size_t size) {
      if (size != n)
        throw std::invalid_argument("VtuSeries " + name_ + ": field '" + field + "' has " + std::to_string(size) +
                                    " values for " + std::to_string(n) + " points");
    };
    char file[64];
    std::snprintf(file, sizeof file, "_%04zu.vtu", frames_.size());
    const std::string rel = name_ + file;
    const std::string path = (std::filesystem::path(dir_) / rel).string();
    std::ofstream f(path);
    if (!f) throw std::runtime_error("cannot write " + path);
    f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt32\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\""
      << n << "\" NumberOfCells=\"" << n << "\">\n<PointData>\n";
    for (const auto& [k, v] : fields.scalars) {
      check(k, v.size());
      std::vector<float> data(v.begin(), v.end());
      f << "<DataArray type=\"Float32\" Name=\"" << k << "\" format=\"binary\">" << detail::vtk_binary(data)
        << "</DataArray>\n";
    }
    for (const auto& [k, v] : fields.integers) {
      check(k, v.size());
      f << "<DataArray type=\"Int32\" Name=\"" << k << "\" format=\"binary\">" << detail::vtk_binary(v)
        << "</DataArray>\n";
    }
    for (const auto& [k, v] : fields.vectors) {
      check(k, v.size());
      f << "<DataArray type=\"Float32\" Name=\"" << k << "\" NumberOfComponents=\"3\" format=\"binary\">"
        << detail::vtk_binary(flatten(v)) << "</DataArray>\n";
    }
    f << "</PointData>\n<Points>\n<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"binary\">"
      << detail::vtk_binary(flatten(points)) << "</DataArray>\n</Points>\n<Cells>\n";
    std::vector<std::int32_t> conn(n), offsets(n);
    std::vector<std::uint8_t> types(n, 1);  // VTK_VERTEX
    for (std::size_t i = 0; i < n; ++i) {
      conn[i] = static_cast<std::int32_t>(i);
      offsets[i] = static_cast<std::int32_t>(i + 1);
    }
    f << "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"binary\">" << detail::vtk_binary(conn)
      << "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"binary\">" << detail::vtk_binary(offsets)
      << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"binary\">" << detail::vtk_binary(types)
      << "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    f.close();
    if (!f) {  // disk full: drop the partial frame, keep the series as it was
      const int err = errno;
      std::filesystem::remove(path);
      throw std::runtime_error("cannot write " + path + ": " + std::strerror(err) + " (disk full?)");
    }
    frames_.emplace_back(time, rel);
    write_pvd();
    return path;
  }

  std::size_t frames() const { return frames_.size(); }
  /// The frames so far (time, file) and, for a restart, the series as a checkpoint had it.
  const std::vector<std::pair<double, std::string>>& entries() const { return frames_; }
  void restore(std::vector<std::pair<double, std::string>> frames) {
    frames_ = std::move(frames);
    write_pvd();
  }
  /// Checkpoint sections `prefix.t` and `prefix.files` (names joined by newlines).
  template <class Ar>
  void checkpoint(Ar& ar, const std::string& prefix) {
    std::vector<double> t;
    std::string files;
    if constexpr (Ar::saving) {
      for (const auto& [ti, f] : frames_) {
        t.push_back(ti);
        files += f + "\n";
      }
    }
    ar.host(prefix + ".t", t);
    ar.text(prefix + ".files", files);
    if constexpr (!Ar::saving) {
      std::vector<std::pair<double, std::string>> fr;
      std::size_t at = 0;
      for (double ti : t) {
        const std::size_t nl = files.find('\n', at);
        if (nl == std::string::npos) throw std::runtime_error("checkpoint: series " + prefix + " is damaged");
        fr.emplace_back(ti, files.substr(at, nl - at));
        at = nl + 1;
      }
      restore(std::move(fr));
    }
  }
  std::string pvd_path() const { return (std::filesystem::path(dir_) / (name_ + ".pvd")).string(); }

 private:
  static std::vector<float> flatten(const std::vector<std::array<double, 3>>& v) {
    std::vector<float> out(3 * v.size());
    for (std::size_t i = 0; i < v.size(); ++i)
      for (int d = 0; d < 3; ++d) out[3 * i + d] = static_cast<float>(v[i][d]);
    return out;
  }
  void write_pvd() const {
    const std::string path = pvd_path(), tmp = path + ".tmp";
    {
      std::ofstream f(tmp);
      f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
           "<Collection>\n";
      for (const auto& [t, file] : frames_)
        f << "<DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
      f << "</Collection>\n</VTKFile>\n";
      f.close();
      if (!f) {  // the earlier .pvd stays
        const int err = errno;
        std::filesystem::remove(tmp);
        throw std::runtime_error("cannot write " + path + ": " + std::strerror(err) + " (disk full?)");
      }
    }
    std::filesystem::rename(tmp, path);
  }
  std::string dir_, name_;
  std::vector<std::pair<double, std::string>> frames_;
};

}  // namespace sphdem::io
