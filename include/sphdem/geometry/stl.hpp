#pragma once
/// \file
/// \brief Minimal binary/ASCII STL reading and binary STL writing in plain C++ (no VTK), for
/// programs that run where VTK is absent (the GPU machine). Vertices come unwelded: call
/// `weld` (or use `read_mesh` of mesh_io.hpp, which checks and repairs) before use.
#include "sphdem/geometry/mesh.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace sphdem::geometry {

/// Reads an STL file (binary or ASCII) into a triangle soup (3 vertices per triangle).
inline TriangleMesh read_stl_soup(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("read_stl: cannot open '" + path + "'");
  std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  TriangleMesh m;
  auto add = [&m](const float* p) {
    const int base = static_cast<int>(m.vertices.size());
    for (int k = 0; k < 3; ++k) m.vertices.emplace_back(p[3 * k], p[3 * k + 1], p[3 * k + 2]);
    m.triangles.push_back({base, base + 1, base + 2});
  };
  if (bytes.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (bytes.size() == 84 + 50ull * n) {
      for (std::uint32_t t = 0; t < n; ++t) {
        float v[9];
        std::memcpy(v, bytes.data() + 84 + 50ull * t + 12, sizeof v);
        add(v);
      }
      return m;
    }
  }
  if (bytes.compare(0, 5, "solid") != 0)
    throw std::runtime_error("read_stl: '" + path + "' is neither binary STL (size mismatch) nor ASCII STL");
  std::istringstream in(bytes);
  std::string word;
  float v[9];
  int k = 0;
  while (in >> word)
    if (word == "vertex") {
      in >> v[3 * k] >> v[3 * k + 1] >> v[3 * k + 2];
      if (!in) throw std::runtime_error("read_stl: bad vertex line in '" + path + "'");
      if (++k == 3) {
        add(v);
        k = 0;
      }
    }
  if (m.triangles.empty()) throw std::runtime_error("read_stl: no triangles in '" + path + "'");
  return m;
}

/// Writes a binary STL (float precision) with facet normals.
inline void write_stl(const std::string& path, const TriangleMesh& m, const std::string& header = "sphdem") {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("write_stl: cannot create '" + path + "'");
  char head[80] = {};
  std::memcpy(head, header.data(), std::min<std::size_t>(header.size(), 79));
  f.write(head, 80);
  const auto n = static_cast<std::uint32_t>(m.triangles.size());
  f.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d& a = m.vertices[t[0]];
    const Eigen::Vector3d& b = m.vertices[t[1]];
    const Eigen::Vector3d& c = m.vertices[t[2]];
    Eigen::Vector3d nrm = (b - a).cross(c - a);
    if (nrm.norm() > 0) nrm.normalize();
    float rec[12];
    for (int k = 0; k < 3; ++k) {
      rec[k] = static_cast<float>(nrm[k]);
      rec[3 + k] = static_cast<float>(a[k]);
      rec[6 + k] = static_cast<float>(b[k]);
      rec[9 + k] = static_cast<float>(c[k]);
    }
    f.write(reinterpret_cast<const char*>(rec), sizeof rec);
    const std::uint16_t attr = 0;
    f.write(reinterpret_cast<const char*>(&attr), 2);
  }
  if (!f) throw std::runtime_error("write_stl: write failed for '" + path + "'");
}

}  // namespace sphdem::geometry
