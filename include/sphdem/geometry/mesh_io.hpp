#pragma once
/// \file
/// \brief Reading STL, OBJ and PLY solids through VTK (link sphdem::vtk), plain-xz compressed
/// copies included (`.stl.xz`, via the `xz` program), writing STL/PLY, and VTK quadric
/// decimation. Every read is checked and repaired by `prepare_solid`.
#include "sphdem/geometry/decimate.hpp"
#include "sphdem/geometry/solid_check.hpp"
#include "sphdem/geometry/stl.hpp"

#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPLYWriter.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkQuadricDecimation.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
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

/// Reads a mesh file as VTK gives it (no checks). `.xz` files are decompressed to a temporary.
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
  vtkSmartPointer<vtkPolyData> pd;
  if (ext == ".stl") {
    vtkNew<vtkSTLReader> r;
    r->SetFileName(path.string().c_str());
    r->MergingOn();
    r->Update();
    pd = r->GetOutput();
  } else if (ext == ".ply") {
    vtkNew<vtkPLYReader> r;
    r->SetFileName(path.string().c_str());
    r->Update();
    pd = r->GetOutput();
  } else if (ext == ".obj") {
    vtkNew<vtkOBJReader> r;
    r->SetFileName(path.string().c_str());
    r->Update();
    pd = r->GetOutput();
  } else {
    throw std::runtime_error("mesh '" + path.string() + "': unsupported extension '" + ext +
                             "' (use .stl, .obj, .ply, optionally .xz-compressed)");
  }
  if (!pd || pd->GetNumberOfPolys() == 0)
    throw std::runtime_error("mesh '" + path.string() + "': no surface triangles read (not a surface mesh?)");
  return from_polydata(pd);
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
