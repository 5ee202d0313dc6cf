#pragma once
/// \file
/// \brief Reading STL, OBJ and PLY solids (our own readers; link sphdem::vtk), plain-xz compressed
/// copies included (`.stl.xz`, via the `xz` program), writing STL/PLY, and VTK quadric
/// decimation. Every read is checked and repaired by `prepare_solid`.
#include "sphdem/geometry/decimate.hpp"
#include "sphdem/geometry/solid_check.hpp"
#include "sphdem/geometry/stl.hpp"

#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPLYWriter.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkQuadricDecimation.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>

namespace sphdem::geometry {

namespace detail {
inline std::string lower_extension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

inline TriangleMesh from_polydata(vtkPolyData* pd) {
  // vtkTriangleFilter reads out of bounds (SEGV, fuzz finding) on a cell naming a point the
  // file does not have, e.g. OBJ "f 1 2 99" with 8 vertices: check the ids first.
  const vtkIdType np = pd->GetNumberOfPoints();
  for (vtkCellArray* cells : {pd->GetVerts(), pd->GetLines(), pd->GetPolys(), pd->GetStrips()}) {
    if (!cells) continue;
    vtkNew<vtkIdList> ids;
    cells->InitTraversal();
    while (cells->GetNextCell(ids))
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
        if (ids->GetId(k) < 0 || ids->GetId(k) >= np)
          throw std::runtime_error("a face refers to vertex " + std::to_string(ids->GetId(k)) + ", outside the " +
                                   std::to_string(np) + " vertices (0-based)");
  }
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputData(pd);
  tri->PassVertsOff();
  tri->PassLinesOff();
  tri->Update();
  vtkPolyData* out = tri->GetOutput();
  TriangleMesh m;
  m.vertices.resize(static_cast<std::size_t>(out->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i) {
    double p[3];
    out->GetPoint(i, p);
    m.vertices[static_cast<std::size_t>(i)] = Eigen::Vector3d(p[0], p[1], p[2]);
  }
  vtkCellArray* polys = out->GetPolys();
  vtkNew<vtkIdList> ids;
  polys->InitTraversal();
  while (polys->GetNextCell(ids))
    if (ids->GetNumberOfIds() == 3)
      m.triangles.push_back({static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)),
                             static_cast<int>(ids->GetId(2))});
  return m;
}

inline vtkSmartPointer<vtkPolyData> to_polydata(const TriangleMesh& m) {
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (const auto& v : m.vertices) pts->InsertNextPoint(v.x(), v.y(), v.z());
  vtkNew<vtkCellArray> cells;
  for (const auto& t : m.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    cells->InsertNextCell(3, ids);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetPolys(cells);
  return pd;
}

namespace ply {
struct Prop {
  int size = 0, count_size = 0;  // count_size > 0: a list
  std::string type, count_type;
  std::string name;
};
struct Element {
  std::string name;
  long long count = 0;
  std::vector<Prop> props;
};
struct Header {
  std::string format;
  std::vector<Element> elements;
};

inline int type_size(const std::string& t, const std::string& name) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  throw std::runtime_error(name + "header: unknown property type '" + t + "'");
}

/// One `property` line (after the word): scalar or list.
inline Prop read_property(std::istringstream& in, const std::string& name) {
  Prop pr;
  in >> pr.type;
  if (pr.type == "list") {
    in >> pr.count_type >> pr.type;
    pr.count_size = type_size(pr.count_type, name);
  }
  pr.size = type_size(pr.type, name);
  in >> pr.name;
  return pr;
}

/// The header up to end_header; `bytes` bounds the element counts.
inline Header read_header(std::istream& f, const std::string& name, long long bytes) {
  Header h;
  std::string line;
  if (!std::getline(f, line) || line.rfind("ply", 0) != 0) throw std::runtime_error(name + "file does not start with 'ply'");
  for (;;) {
    if (!std::getline(f, line)) throw std::runtime_error(name + "header has no end_header");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream in(line);
    std::string word;
    in >> word;
    if (word == "end_header") break;
    if (word == "format") {
      in >> h.format;
    } else if (word == "element") {
      Element e;
      in >> e.name >> e.count;
      if (!in || e.count < 0 || e.count > bytes)
        throw std::runtime_error(name + "header: element '" + e.name + "' count is missing or more than the file holds");
      h.elements.push_back(e);
    } else if (word == "comment" || word == "obj_info" || word.empty()) {
    } else if (word != "property") {
      throw std::runtime_error(name + "header: unknown line '" + line.substr(0, 40) + "'");
    } else {
      if (h.elements.empty()) throw std::runtime_error(name + "header: property before any element");
      h.elements.back().props.push_back(read_property(in, name));
    }
  }
  return h;
}

/// Reads one value of a property (ASCII or binary of either byte order) as a double.
struct ValueReader {
  std::istream& f;
  const std::string& name;
  bool ascii = false, big = false;

  double operator()(const std::string& t, int size) const {
    if (ascii) {
      double v;
      if (!(f >> v)) throw std::runtime_error(name + "data ends early or holds a non-number");
      return v;
    }
    unsigned char b[8];
    if (!f.read(reinterpret_cast<char*>(b), size)) throw std::runtime_error(name + "data ends early");
    if (big) std::reverse(b, b + size);
    auto as = [&b](auto x) {
      std::memcpy(&x, b, sizeof x);
      return static_cast<double>(x);
    };
    if (t == "char" || t == "int8") return as(std::int8_t{});
    if (t == "uchar" || t == "uint8") return as(std::uint8_t{});
    if (t == "short" || t == "int16") return as(std::int16_t{});
    if (t == "ushort" || t == "uint16") return as(std::uint16_t{});
    if (t == "int" || t == "int32") return as(std::int32_t{});
    if (t == "uint" || t == "uint32") return as(std::uint32_t{});
    if (t == "float" || t == "float32") return as(float{});
    return as(double{});
  }
};

/// One list property of item i of element e: a face's vertex indices are checked against the
/// nv vertices and fanned into triangles; other lists may hold any value (not cast).
inline void read_list(const ValueReader& value, const Element& e, const Prop& pr, long long i, long long nv,
                      TriangleMesh& m) {
  const std::string& name = value.name;
  const double n = value(pr.count_type, pr.count_size);
  if (!(n >= 0 && n <= 1024)) throw std::runtime_error(name + "list of " + std::to_string(n) + " entries");
  const bool index = e.name == "face" && (pr.name == "vertex_indices" || pr.name == "vertex_index");
  std::vector<int> face;
  for (int k = 0; k < static_cast<int>(n); ++k) {
    const double v = value(pr.type, pr.size);
    if (index && !(v >= 0 && v < static_cast<double>(nv)))
      throw std::runtime_error(name + "face " + std::to_string(i) + " refers to vertex " + std::to_string(v) +
                               ", outside the " + std::to_string(nv) + " vertices");
    if (index) face.push_back(static_cast<int>(v));
  }
  if (index)
    for (std::size_t j = 1; j + 1 < face.size(); ++j) m.triangles.push_back({face[0], face[j], face[j + 1]});
}

/// Every item of element e: vertex x, y, z kept, faces through read_list, the rest skipped.
inline void read_element(const ValueReader& value, const Element& e, long long nv, TriangleMesh& m) {
  for (long long i = 0; i < e.count; ++i) {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (const auto& pr : e.props) {
      if (pr.count_size) {
        read_list(value, e, pr, i, nv, m);
        continue;
      }
      const double v = value(pr.type, pr.size);
      if (e.name == "vertex" && (pr.name == "x" || pr.name == "y" || pr.name == "z")) p[pr.name[0] - 'x'] = v;
    }
    if (e.name == "vertex") m.vertices.push_back(p);
  }
}
}  // namespace ply

/// Reads the vertices (x, y, z) and faces (vertex_indices) of a PLY file, ASCII or binary, every
/// other element and property skipped. Our own, not vtkPLYReader: that one crashes (SEGV, fuzz
/// findings) on a face index past the vertex count and on a misspelt header line.
inline TriangleMesh read_ply_soup(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  const std::string name = "mesh '" + path.string() + "': PLY ";
  if (!f) throw std::runtime_error("mesh '" + path.string() + "': cannot open");
  const auto bytes = static_cast<long long>(std::filesystem::file_size(path));
  const ply::Header h = ply::read_header(f, name, bytes);
  const bool ascii = h.format == "ascii", big = h.format == "binary_big_endian";
  if (!ascii && !big && h.format != "binary_little_endian")
    throw std::runtime_error(name + "unknown format '" + h.format + "'");
  long long nv = 0;
  for (const auto& e : h.elements)
    if (e.name == "vertex") nv = e.count;
  const ply::ValueReader value{f, name, ascii, big};
  TriangleMesh m;
  for (const auto& e : h.elements) ply::read_element(value, e, nv, m);
  if (m.triangles.empty()) throw std::runtime_error(name + "no faces");
  return m;
}

/// Reads the geometry of a Wavefront OBJ: `v x y z` and `f i j k ...` (1-based or negative
/// indices, `i/t/n` forms, polygons fanned into triangles); other lines are skipped. Our own,
/// not vtkOBJReader: that one crashes (SEGV, fuzz finding) on e.g. `f 1 2/ 8` without texture
/// coordinates.
inline TriangleMesh read_obj_soup(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot open");
  TriangleMesh m;
  std::string line;
  long long lineno = 0;
  while (std::getline(f, line)) {
    ++lineno;
    std::istringstream in(line);
    std::string word;
    if (!(in >> word)) continue;
    if (word == "v") {
      double x, y, z;
      if (!(in >> x >> y >> z)) throw std::runtime_error("line " + std::to_string(lineno) + ": bad vertex");
      m.vertices.emplace_back(x, y, z);
    } else if (word == "f") {
      std::vector<int> face;
      std::string item;
      while (in >> item) {
        char* end = nullptr;
        const long long i = std::strtoll(item.c_str(), &end, 10);
        const auto n = static_cast<long long>(m.vertices.size());
        const long long k = i > 0 ? i - 1 : n + i;  // negative: relative to the last vertex so far
        if (end == item.c_str() || (*end != '\0' && *end != '/') || i == 0 || k < 0 || k > INT32_MAX)
          throw std::runtime_error("line " + std::to_string(lineno) + ": bad face vertex '" + item + "'");
        face.push_back(static_cast<int>(k));
      }
      if (face.size() < 3) throw std::runtime_error("line " + std::to_string(lineno) + ": face with fewer than 3 vertices");
      for (std::size_t j = 1; j + 1 < face.size(); ++j) m.triangles.push_back({face[0], face[j], face[j + 1]});
    }
  }
  if (m.triangles.empty()) throw std::runtime_error("no faces");
  for (const auto& t : m.triangles)  // positive indices may name vertices defined later
    for (int k : t)
      if (k >= static_cast<int>(m.vertices.size()))
        throw std::runtime_error("a face refers to vertex " + std::to_string(k + 1) + " of " +
                                 std::to_string(m.vertices.size()));
  return m;
}

/// Reads a mesh file into a triangle soup (no solid checks). `.xz` files are decompressed to a temporary.
inline TriangleMesh read_raw(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error("mesh '" + path.string() + "': file not found");
  std::string ext = lower_extension(path);
  if (ext == ".xz") {
    const std::filesystem::path inner = path.stem();  // e.g. rock.stl
    const auto tmp = std::filesystem::temp_directory_path() /
                     ("sphdem_" + std::to_string(std::hash<std::string>{}(path.string())) + "_" +
                      inner.filename().string());
    const std::string cmd = "xz -dc '" + path.string() + "' > '" + tmp.string() + "'";
    if (std::system(cmd.c_str()) != 0)
      throw std::runtime_error("mesh '" + path.string() + "': decompression with xz failed");
    TriangleMesh m = read_raw(tmp);
    std::filesystem::remove(tmp);
    return m;
  }
  if (ext == ".stl") {
    // Our own reader, not vtkSTLReader: VTK trusts the triangle count of a binary header and
    // allocates for it (a 700-byte fuzz input asked for ~1e9 triangles and hung). prepare_solid welds.
    try {
      return read_stl_soup(path.string());
    } catch (const std::runtime_error& e) {
      throw std::runtime_error("mesh '" + path.string() + "': " + e.what());
    }
  } else if (ext == ".ply") {
    return read_ply_soup(path);
  } else if (ext == ".obj") {
    try {
      return read_obj_soup(path);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error("mesh '" + path.string() + "': " + e.what());
    }
  }
  throw std::runtime_error("mesh '" + path.string() + "': unsupported extension '" + ext +
                           "' (use .stl, .obj, .ply, optionally .xz-compressed)");
}
}  // namespace detail

/// Reads, welds, checks (closed, manifold) and orients a solid; notes go to the report.
inline MeshReport read_mesh_report(const std::filesystem::path& path, const MeshReadOptions& opt = {}) {
  return prepare_solid(detail::read_raw(path), path.string(), opt);
}

/// \brief Reads a closed solid mesh (STL/OBJ/PLY, optionally .xz); errors name the file; notes
/// (flipped winding, dropped degenerate triangles) are printed to std::clog.
inline TriangleMesh read_mesh(const std::filesystem::path& path, const MeshReadOptions& opt = {}) {
  MeshReport r = read_mesh_report(path, opt);
  for (const auto& n : r.notes) std::clog << "note: mesh '" << path.string() << "': " << n << "\n";
  return std::move(r.mesh);
}

/// Writes binary STL (.stl) or binary PLY (.ply).
inline void write_mesh(const std::filesystem::path& path, const TriangleMesh& m) {
  const std::string ext = detail::lower_extension(path);
  if (ext == ".stl") return write_stl(path.string(), m);
  if (ext != ".ply") throw std::runtime_error("write_mesh '" + path.string() + "': use .stl or .ply");
  vtkNew<vtkPLYWriter> w;
  w->SetFileName(path.string().c_str());
  w->SetInputData(detail::to_polydata(m));
  w->SetFileTypeToBinary();
  if (w->Write() != 1) throw std::runtime_error("write_mesh '" + path.string() + "': write failed");
}

/// Decimation to about `target_triangles`: VTK's quadric-error decimation (volume
/// preservation on) first. VTK's decimator does not check the link condition and can fold a
/// closed surface into non-manifold edges; the reduction is then retried with 3 % more
/// triangles (5 tries), and last the topology-safe `decimate_qem`. `method` (optional) tells
/// which one produced the result.
inline TriangleMesh decimate(const TriangleMesh& m, int target_triangles, std::string* method = nullptr) {
  if (target_triangles < 4) throw std::invalid_argument("decimate: target_triangles must be >= 4");
  const double n = static_cast<double>(m.triangles.size());
  if (n <= target_triangles) {
    if (method) *method = "none";
    return m;
  }
  double target = target_triangles;
  for (int attempt = 0; attempt < 5 && target < n; ++attempt, target *= 1.03) {
    vtkNew<vtkQuadricDecimation> d;
    d->SetInputData(detail::to_polydata(m));
    d->SetTargetReduction(1.0 - target / n);
    d->VolumePreservationOn();
    d->Update();
    TriangleMesh q = weld(detail::from_polydata(d->GetOutput()));
    if (check_topology(q).closed()) {
      if (method) *method = "vtkQuadricDecimation";
      return q;
    }
  }
  if (method) *method = "decimate_qem";
  return decimate_qem(m, target_triangles);
}

}  // namespace sphdem::geometry
