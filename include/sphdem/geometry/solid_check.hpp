#pragma once
/// \file
/// \brief Turns a triangle soup read from a file into a checked solid: weld, drop degenerate
/// triangles, require closed and manifold, fix the winding, check the units. Pure C++.
#include "sphdem/geometry/mass_properties.hpp"
#include "sphdem/geometry/mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <unordered_map>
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
  /// Accept a surface that crosses itself, with a note (volume and inertia are then only
  /// approximate). Off: such a mesh is an error.
  bool allow_self_intersection = false;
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

namespace detail {
/// Whether segment pq crosses the interior of triangle abc (Moller-Trumbore; touching at an
/// edge or vertex within a relative margin does not count).
inline bool segment_crosses_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& a,
                                     const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  constexpr double eps = 1e-9;
  const Eigen::Vector3d d = q - p, e1 = b - a, e2 = c - a;
  const Eigen::Vector3d h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) <= 1e-14 * d.norm() * e1.norm() * e2.norm()) return false;  // parallel or coplanar
  const Eigen::Vector3d s = p - a;
  const double u = s.dot(h) / det;
  if (u <= eps || u >= 1 - eps) return false;
  const Eigen::Vector3d qv = s.cross(e1);
  const double v = d.dot(qv) / det;
  if (v <= eps || u + v >= 1 - eps) return false;
  const double t = e2.dot(qv) / det;
  return t > eps && t < 1 - eps;
}
}  // namespace detail

/// First pair of triangles that share no vertex and cross each other, or {-1, -1}. A uniform
/// grid keeps it near linear; coplanar overlaps are not detected.
inline std::array<int, 2> find_self_intersection(const TriangleMesh& m) {
  const int n = static_cast<int>(m.triangles.size());
  if (n < 4) return {-1, -1};
  const Aabb box = bounding_box(m);
  const Eigen::Vector3d ext = box.extent().cwiseMax(1e-300);
  // About one triangle per cell along the surface: side ~ extent / n^(1/2).
  const int res = std::max(1, std::min(256, static_cast<int>(std::sqrt(static_cast<double>(n)))));
  const Eigen::Vector3d cell = ext / res;
  auto cell_of = [&](double x, int d) {
    const double c = (x - box.lo[d]) / cell[d];
    return c >= res ? res - 1 : (c > 0 ? static_cast<int>(c) : 0);  // also NaN-safe
  };
  std::unordered_map<std::int64_t, std::vector<int>> grid;
  for (int t = 0; t < n; ++t) {
    const auto& tri = m.triangles[static_cast<std::size_t>(t)];
    int lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
      const double a = m.vertices[tri[0]][d], b = m.vertices[tri[1]][d], c = m.vertices[tri[2]][d];
      lo[d] = cell_of(std::min({a, b, c}), d);
      hi[d] = cell_of(std::max({a, b, c}), d);
    }
    for (int i = lo[0]; i <= hi[0]; ++i)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int k = lo[2]; k <= hi[2]; ++k) grid[(static_cast<std::int64_t>(i) * 256 + j) * 256 + k].push_back(t);
  }
  for (const auto& [key, tris] : grid) {
    for (std::size_t x = 0; x < tris.size(); ++x)
      for (std::size_t y = x + 1; y < tris.size(); ++y) {
        const auto& A = m.triangles[static_cast<std::size_t>(tris[x])];
        const auto& B = m.triangles[static_cast<std::size_t>(tris[y])];
        bool shared = false;
        for (int a : A)
          for (int b : B) shared = shared || a == b;
        if (shared) continue;
        const auto& V = m.vertices;
        for (int e = 0; e < 3; ++e) {
          if (detail::segment_crosses_triangle(V[A[e]], V[A[(e + 1) % 3]], V[B[0]], V[B[1]], V[B[2]]) ||
              detail::segment_crosses_triangle(V[B[e]], V[B[(e + 1) % 3]], V[A[0]], V[A[1]], V[A[2]]))
            return {tris[x], tris[y]};
        }
      }
  }
  return {-1, -1};
}

namespace detail {
[[noreturn]] inline void mesh_fail(const std::string& name, const std::string& what) {
  throw std::runtime_error("mesh '" + name + "': " + what);
}

/// The soup with its indices and coordinates checked, scaled by unit_scale, and its extent in
/// the plausible range.
inline TriangleMesh checked_scaled(const TriangleMesh& soup, const std::string& name, const MeshReadOptions& opt) {
  if (soup.triangles.empty()) mesh_fail(name, "no triangles");
  // A face that names a vertex the file does not have (OBJ "f 1 2 0" reaches us as index -1).
  const auto nv = static_cast<long long>(soup.vertices.size());
  for (std::size_t t = 0; t < soup.triangles.size(); ++t)
    for (int k : soup.triangles[t])
      if (k < 0 || k >= nv)
        mesh_fail(name, "face " + std::to_string(t) + " refers to vertex " + std::to_string(k) + ", outside the " +
                            std::to_string(nv) + " vertices (0-based)");
  if (!(opt.unit_scale > 0)) mesh_fail(name, "unit_scale must be > 0");
  TriangleMesh scaled = soup;
  if (opt.unit_scale != 1.0)
    for (auto& v : scaled.vertices) v *= opt.unit_scale;
  for (const auto& v : scaled.vertices)
    if (!v.allFinite()) mesh_fail(name, "non-finite vertex coordinate");
  const double extent = bounding_box(scaled).extent().maxCoeff();
  if (extent < opt.min_extent || extent > opt.max_extent) {
    std::ostringstream s;
    s << "largest extent " << extent << " m is outside the plausible range [" << opt.min_extent << ", "
      << opt.max_extent << "] m: wrong units? (set unit_scale, e.g. 0.001 for millimetres)";
    mesh_fail(name, s.str());
  }
  return scaled;
}

/// Welds into r.mesh and refuses a surface that is not manifold or not closed.
inline void weld_closed(const TriangleMesh& scaled, const std::string& name, const MeshReadOptions& opt, MeshReport& r) {
  r.mesh = weld(scaled, opt.weld_tol, &r.dropped_degenerate);
  if (r.dropped_degenerate > 0)
    r.notes.push_back(std::to_string(r.dropped_degenerate) + " degenerate triangle(s) dropped");
  r.topology = check_topology(r.mesh);
  if (r.topology.nonmanifold_edges > 0)
    mesh_fail(name, "not manifold: " + std::to_string(r.topology.nonmanifold_edges) +
                        " edge(s) shared by more than two triangles");
  if (r.topology.boundary_edges > 0)
    mesh_fail(name, "not closed: " + std::to_string(r.topology.boundary_edges) +
                        " boundary edge(s) (holes); a solid needs a watertight surface");
}

/// Outer shell only (when asked) and the self-intersection check.
inline void shells_and_crossings(const std::string& name, const MeshReadOptions& opt, MeshReport& r) {
  if (opt.outer_shell_only) {
    const double v_all = std::abs(signed_volume(r.mesh));
    r.dropped_shells = keep_largest_shell(r.mesh);
    if (r.dropped_shells > 0) {
      std::ostringstream s;
      s << r.dropped_shells << " inner/loose shell(s) dropped (outer shell only), |volume| before " << v_all;
      r.notes.push_back(s.str());
    }
  }
  if (const auto hit = find_self_intersection(r.mesh); hit[0] >= 0) {
    const std::string what = "self-intersecting: triangles " + std::to_string(hit[0]) + " and " +
                             std::to_string(hit[1]) + " cross each other";
    if (!opt.allow_self_intersection) mesh_fail(name, what);
    r.notes.push_back(what + " (accepted: allow_self_intersection)");
  }
}

/// Outward winding, then the enclosed volume (must be positive).
inline void orient_and_measure(const std::string& name, MeshReport& r) {
  r.flipped = orient_outward(r.mesh);
  if (r.flipped > 0) {
    const bool all = r.flipped == static_cast<int>(r.mesh.triangles.size());
    r.notes.push_back(all ? "inward normals: winding of all triangles flipped"
                          : std::to_string(r.flipped) + " triangle(s) re-oriented to a consistent outward winding");
  }
  r.topology = check_topology(r.mesh);
  r.volume = signed_volume(r.mesh);
  if (!(r.volume > 0)) mesh_fail(name, "encloses no volume");
  if (r.topology.components > 1)
    r.notes.push_back(std::to_string(r.topology.components) +
                      " separate shells (nested ones count as cavities, volumes summed with sign)");
}
}  // namespace detail

/// Checks and repairs a soup into a closed, manifold, outward-oriented solid; `name` (the file)
/// appears in every error.
inline MeshReport prepare_solid(const TriangleMesh& soup, const std::string& name, const MeshReadOptions& opt = {}) {
  const TriangleMesh scaled = detail::checked_scaled(soup, name, opt);
  MeshReport r;
  r.input_triangles = static_cast<int>(soup.triangles.size());
  detail::weld_closed(scaled, name, opt, r);
  detail::shells_and_crossings(name, opt, r);
  detail::orient_and_measure(name, r);
  if (opt.recentre) recentre(r.mesh);
  return r;
}

}  // namespace sphdem::geometry
