#pragma once
/// \file
/// \brief Triangle meshes as one VTK XML PolyData file (ASCII) with an integer cell field.
#include <cstddef>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sphdem/geometry/mesh.hpp"

namespace sphdem::io {

/// Writes `meshes` to `path`; every triangle of mesh k carries the cell value `ids[k]` in
/// the field `field`.
inline void write_meshes_vtp(const std::string& path, const std::vector<const geometry::TriangleMesh*>& meshes,
                             const std::vector<long>& ids, const std::string& field) {
  if (ids.size() != meshes.size()) throw std::logic_error("write_meshes_vtp: one id per mesh");
  std::size_t nv = 0, nt = 0;
  for (auto* m : meshes) nv += m->vertices.size(), nt += m->triangles.size();
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
    << "<PolyData>\n<Piece NumberOfPoints=\"" << nv << "\" NumberOfPolys=\"" << nt << "\">\n"
    << "<CellData Scalars=\"" << field << "\">\n<DataArray type=\"Int32\" Name=\"" << field << "\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < meshes.size(); ++k)
    for (std::size_t t = 0; t < meshes[k]->triangles.size(); ++t) f << ids[k] << "\n";
  f << "</DataArray>\n</CellData>\n<Points>\n<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (auto* m : meshes)
    for (const auto& v : m->vertices) f << v.x() << " " << v.y() << " " << v.z() << "\n";
  f << "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
  std::size_t base = 0;
  for (auto* m : meshes) {
    for (const auto& t : m->triangles) f << base + t[0] << " " << base + t[1] << " " << base + t[2] << "\n";
    base += m->vertices.size();
  }
  f << "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 1; i <= nt; ++i) f << 3 * i << "\n";
  f << "</DataArray>\n</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

}  // namespace sphdem::io
