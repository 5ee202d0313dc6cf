#pragma once
/// \file
/// \brief Turns a triangle soup read from a file into a checked solid: weld, drop degenerate
/// triangles, require closed and manifold, fix the winding, check the units. Pure C++.
#include "sphdem/geometry/mass_properties.hpp"
#include "sphdem/geometry/mesh.hpp"

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sphdem::geometry {

/// \brief Options for reading a solid mesh.
struct MeshReadOptions {
  double unit_scale = 1.0;   ///< multiply coordinates (0.001 for a file in millimetres)
  double min_extent = 1e-4;  ///< largest box extent below this (m, after scaling): implausible units
  double max_extent = 1e3;   ///< largest box extent above this (m): implausible units
  bool recentre = false;     ///< move the centroid to the origin
  double weld_tol = -1.0;    ///< absolute weld distance; <= 0: 1e-9 of the box diagonal
  bool outer_shell_only = false;  ///< drop cavities and loose fragments, keep the largest shell
};

/// \brief What reading and repairing did to a mesh.
struct MeshReport {
  TriangleMesh mesh;
  MeshTopology topology;
  int input_triangles = 0;
  int dropped_degenerate = 0;
  int flipped = 0;
  int dropped_shells = 0;
  double volume = 0;
  std::vector<std::string> notes;  ///< human-readable notes (e.g. "winding flipped")
};

/// Checks and repairs a soup into a closed, manifold, outward-oriented solid; `name` (the file)
/// appears in every error.
inline MeshReport prepare_solid(const TriangleMesh& soup, const std::string& name,
                                const MeshReadOptions& opt = {}) {
  auto fail = [&name](const std::string& what) {
    throw std::runtime_error("mesh '" + name + "': " + what);
  };
  if (soup.triangles.empty()) fail("no triangles");
  if (!(opt.unit_scale > 0)) fail("unit_scale must be > 0");
  MeshReport r;
  r.input_triangles = static_cast<int>(soup.triangles.size());
  TriangleMesh scaled = soup;
  if (opt.unit_scale != 1.0)
    for (auto& v : scaled.vertices) v *= opt.unit_scale;
  for (const auto& v : scaled.vertices)
    if (!v.allFinite()) fail("non-finite vertex coordinate");
  const double extent = bounding_box(scaled).extent().maxCoeff();
  if (extent < opt.min_extent || extent > opt.max_extent) {
    std::ostringstream s;
    s << "largest extent " << extent << " m is outside the plausible range [" << opt.min_extent << ", "
      << opt.max_extent << "] m: wrong units? (set unit_scale, e.g. 0.001 for millimetres)";
    fail(s.str());
  }
  r.mesh = weld(scaled, opt.weld_tol, &r.dropped_degenerate);
  if (r.dropped_degenerate > 0)
    r.notes.push_back(std::to_string(r.dropped_degenerate) + " degenerate triangle(s) dropped");
  r.topology = check_topology(r.mesh);
  if (r.topology.nonmanifold_edges > 0)
    fail("not manifold: " + std::to_string(r.topology.nonmanifold_edges) +
         " edge(s) shared by more than two triangles");
  if (r.topology.boundary_edges > 0)
    fail("not closed: " + std::to_string(r.topology.boundary_edges) +
         " boundary edge(s) (holes); a solid needs a watertight surface");
  if (opt.outer_shell_only) {
    const double v_all = std::abs(signed_volume(r.mesh));
    r.dropped_shells = keep_largest_shell(r.mesh);
    if (r.dropped_shells > 0) {
      std::ostringstream s;
      s << r.dropped_shells << " inner/loose shell(s) dropped (outer shell only), |volume| before "
        << v_all;
      r.notes.push_back(s.str());
    }
  }
  r.flipped = orient_outward(r.mesh);
  if (r.flipped > 0) {
    const bool all = r.flipped == static_cast<int>(r.mesh.triangles.size());
    r.notes.push_back(all ? "inward normals: winding of all triangles flipped"
                          : std::to_string(r.flipped) + " triangle(s) re-oriented to a consistent outward winding");
  }
  r.topology = check_topology(r.mesh);
  r.volume = signed_volume(r.mesh);
  if (!(r.volume > 0)) fail("encloses no volume");
  if (r.topology.components > 1)
    r.notes.push_back(std::to_string(r.topology.components) +
                      " separate shells (nested ones count as cavities, volumes summed with sign)");
  if (opt.recentre) recentre(r.mesh);
  return r;
}

}  // namespace sphdem::geometry
