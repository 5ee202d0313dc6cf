#pragma once
/// \file
/// \brief Closed triangle surface meshes: welding, topology checks, winding repair, transforms
/// and the point-in-mesh test. Pure C++/Eigen (no VTK), usable on the GPU machine's host code.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace sphdem::geometry {

/// \brief Indexed triangle mesh; triangles wind counter-clockwise seen from outside
/// (outward normals) once the mesh is repaired by `orient_outward`.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// \brief Axis-aligned bounding box.
struct Aabb {
  Eigen::Vector3d lo{Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity())};
  Eigen::Vector3d hi{Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity())};
  void extend(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  Eigen::Vector3d extent() const { return hi - lo; }
  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  }
  bool overlaps(const Aabb& o) const {
    return (lo.array() <= o.hi.array()).all() && (o.lo.array() <= hi.array()).all();
  }
};

inline Aabb bounding_box(const TriangleMesh& m) {
  Aabb b;
  for (const auto& v : m.vertices) b.extend(v);
  return b;
}

/// \brief Result of the topology check of a welded mesh.
struct MeshTopology {
  int boundary_edges = 0;      ///< edges used by one triangle (holes)
  int nonmanifold_edges = 0;   ///< edges used by more than two triangles
  int inconsistent_edges = 0;  ///< edges whose two triangles traverse it in the same direction
  int components = 0;          ///< edge-connected components
  bool closed() const { return boundary_edges == 0 && nonmanifold_edges == 0; }
  bool manifold() const { return nonmanifold_edges == 0; }
  bool consistently_oriented() const { return inconsistent_edges == 0; }
};

namespace detail {
inline std::uint64_t edge_key(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (lo << 32) | hi;
}
}  // namespace detail

namespace detail {
struct WeldKeyHash {
  std::size_t operator()(const std::array<long long, 3>& k) const {
    return static_cast<std::size_t>(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
  }
};

/// Merges vertices closer than `tol` into `out.vertices`; returns each input vertex's index there.
inline std::vector<int> weld_vertices(const std::vector<Eigen::Vector3d>& vertices, const Eigen::Vector3d& lo,
                                      double tol, TriangleMesh& out) {
  // Snap to a grid of cell size tol: a point within tol of p lies in p's cell or in the
  // neighbour on the near side along each axis, so 8 cells are searched.
  const double inv = 1.0 / tol;
  std::unordered_map<std::array<long long, 3>, std::vector<int>, WeldKeyHash> grid;
  grid.reserve(vertices.size());
  std::vector<int> remap(vertices.size(), -1);
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const auto& p = vertices[i];
    std::array<long long, 3> c{};
    std::array<int, 3> side{};
    for (int a = 0; a < 3; ++a) {
      const double f = (p[a] - lo[a]) * inv;
      c[a] = static_cast<long long>(std::floor(f));
      side[a] = (f - std::floor(f)) < 0.5 ? -1 : 1;
    }
    int found = -1;
    for (int m = 0; m < 8 && found < 0; ++m) {
      const std::array<long long, 3> q{c[0] + ((m & 1) ? side[0] : 0), c[1] + ((m & 2) ? side[1] : 0),
                                       c[2] + ((m & 4) ? side[2] : 0)};
      auto it = grid.find(q);
      if (it == grid.end()) continue;
      for (int j : it->second)
        if ((out.vertices[j] - p).norm() <= tol) {
          found = j;
          break;
        }
    }
    if (found < 0) {
      found = static_cast<int>(out.vertices.size());
      out.vertices.push_back(p);
      grid[c].push_back(found);
    }
    remap[i] = found;
  }
  return remap;
}

/// Appends the remapped triangles to `out`, skipping those with a repeated index or area
/// (twice) <= area_tol; returns how many were skipped.
inline int weld_triangles(const std::vector<std::array<int, 3>>& triangles, const std::vector<int>& remap,
                          double area_tol, TriangleMesh& out) {
  int n_drop = 0;
  for (const auto& t : triangles) {
    const std::array<int, 3> r{remap.at(t[0]), remap.at(t[1]), remap.at(t[2])};
    if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) {
      ++n_drop;
      continue;
    }
    const double area2 = (out.vertices[r[1]] - out.vertices[r[0]])
                             .cross(out.vertices[r[2]] - out.vertices[r[0]])
                             .norm();
    if (area2 <= area_tol) {
      ++n_drop;
      continue;
    }
    out.triangles.push_back(r);
  }
  return n_drop;
}

/// Drops unused vertices, renumbering the rest in order of first use.
inline TriangleMesh drop_unused_vertices(TriangleMesh&& out) {
  std::vector<int> used(out.vertices.size(), -1);
  TriangleMesh packed;
  for (auto& t : out.triangles)
    for (int& v : t) {
      if (used[v] < 0) {
        used[v] = static_cast<int>(packed.vertices.size());
        packed.vertices.push_back(out.vertices[v]);
      }
      v = used[v];
    }
  packed.triangles = std::move(out.triangles);
  return packed;
}
}  // namespace detail

/// Merges vertices closer than `tol` (absolute length; <= 0 picks 1e-9 of the box diagonal),
/// drops triangles that become degenerate (repeated index or zero area) and unused vertices.
/// Returns the number of triangles dropped through `dropped` when given.
inline TriangleMesh weld(const TriangleMesh& in, double tol = -1.0, int* dropped = nullptr) {
  const Aabb box = bounding_box(in);
  const double diag = in.vertices.empty() ? 1.0 : box.extent().norm();
  if (tol <= 0) tol = 1e-9 * diag;
  TriangleMesh out;
  const std::vector<int> remap = detail::weld_vertices(in.vertices, box.lo, tol, out);
  const int n_drop = detail::weld_triangles(in.triangles, remap, 1e-14 * diag * diag, out);
  if (dropped) *dropped = n_drop;
  return detail::drop_unused_vertices(std::move(out));
}

/// Counts boundary, non-manifold and inconsistently oriented edges and the components.
inline MeshTopology check_topology(const TriangleMesh& m) {
  struct EdgeUse {
    int count = 0;
    int forward = 0;  // uses traversing min->max
  };
  std::unordered_map<std::uint64_t, EdgeUse> edges;
  edges.reserve(m.triangles.size() * 2);
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      auto& e = edges[detail::edge_key(a, b)];
      ++e.count;
      if (a < b) ++e.forward;
    }
  MeshTopology topo;
  for (const auto& [key, e] : edges) {
    (void)key;
    if (e.count == 1) ++topo.boundary_edges;
    if (e.count > 2) ++topo.nonmanifold_edges;
    if (e.count == 2 && e.forward != 1) ++topo.inconsistent_edges;
  }
  // Components through shared vertices (union-find).
  std::vector<int> parent(m.vertices.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& t : m.triangles) {
    const int r0 = find(t[0]);
    parent[find(t[1])] = r0;
    parent[find(t[2])] = r0;
  }
  std::vector<char> is_root(m.vertices.size(), 0);
  for (const auto& t : m.triangles) is_root[find(t[0])] = 1;
  topo.components = static_cast<int>(std::count(is_root.begin(), is_root.end(), 1));
  return topo;
}

/// Splits a mesh into its vertex-connected shells (each with its own packed vertices).
inline std::vector<TriangleMesh> split_components(const TriangleMesh& m) {
  std::vector<int> parent(m.vertices.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& t : m.triangles) {
    const int r0 = find(t[0]);
    parent[find(t[1])] = r0;
    parent[find(t[2])] = r0;
  }
  std::map<int, int> comp_of_root;
  std::vector<TriangleMesh> out;
  std::vector<std::map<int, int>> local;
  for (const auto& t : m.triangles) {
    const int root = find(t[0]);
    auto it = comp_of_root.find(root);
    if (it == comp_of_root.end()) {
      it = comp_of_root.emplace(root, static_cast<int>(out.size())).first;
      out.emplace_back();
      local.emplace_back();
    }
    TriangleMesh& c = out[it->second];
    auto& loc = local[it->second];
    std::array<int, 3> nt{};
    for (int k = 0; k < 3; ++k) {
      auto [lit, inserted] = loc.emplace(t[k], static_cast<int>(c.vertices.size()));
      if (inserted) c.vertices.push_back(m.vertices[t[k]]);
      nt[k] = lit->second;
    }
    c.triangles.push_back(nt);
  }
  return out;
}

/// Signed enclosed volume (divergence theorem); positive for outward normals.
inline double signed_volume(const TriangleMesh& m) {
  if (m.vertices.empty()) return 0.0;
  const Eigen::Vector3d o = m.vertices.front();  // reference point near the mesh: precision
  double six_v = 0;
  for (const auto& t : m.triangles)
    six_v += (m.vertices[t[0]] - o).dot((m.vertices[t[1]] - o).cross(m.vertices[t[2]] - o));
  return six_v / 6.0;
}

inline double surface_area(const TriangleMesh& m) {
  double a = 0;
  for (const auto& t : m.triangles)
    a += 0.5 * (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).norm();
  return a;
}

/// Makes the winding consistent across each shell (flood fill over shared edges), then orients
/// every shell by its nesting depth: outer shells get positive volume, a shell inside one other
/// shell (a cavity) negative, and so on. Returns the number of triangles whose winding changed.
/// Requires a manifold mesh.
inline int orient_outward(TriangleMesh& m);

namespace detail {
inline double winding_number_tris(const std::vector<Eigen::Vector3d>& v, const std::vector<std::array<int, 3>>& tris,
                                   const std::vector<int>& subset, const Eigen::Vector3d& p) {
  double omega = 0;
  for (int ti : subset) {
    const auto& t = tris[ti];
    const Eigen::Vector3d a = v[t[0]] - p, b = v[t[1]] - p, c = v[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    omega += 2.0 * std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb);
  }
  return omega / (4.0 * 3.14159265358979323846);
}
}  // namespace detail

namespace detail {
inline bool has_directed_edge(const std::array<int, 3>& t, int a, int b) {
  for (int k = 0; k < 3; ++k)
    if (t[k] == a && t[(k + 1) % 3] == b) return true;
  return false;
}

/// Flood fill over shared edges from each unvisited seed, flipping neighbours to agree with it.
/// Returns each triangle's shell; the shell count goes to `n_comp`.
inline std::vector<int> unify_winding(TriangleMesh& m, int& n_comp) {
  std::unordered_map<std::uint64_t, std::vector<int>> edge_tris;
  edge_tris.reserve(m.triangles.size() * 2);
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t)
    for (int k = 0; k < 3; ++k)
      edge_tris[edge_key(m.triangles[t][k], m.triangles[t][(k + 1) % 3])].push_back(t);
  std::vector<int> comp(m.triangles.size(), -1);
  n_comp = 0;
  std::vector<int> stack;
  for (int seed = 0; seed < static_cast<int>(m.triangles.size()); ++seed) {
    if (comp[seed] >= 0) continue;
    comp[seed] = n_comp;
    stack.push_back(seed);
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        const int a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
        for (int u : edge_tris[edge_key(a, b)]) {
          if (u == t || comp[u] >= 0) continue;
          // A consistent neighbour traverses the shared edge b->a.
          if (has_directed_edge(m.triangles[u], a, b)) std::swap(m.triangles[u][1], m.triangles[u][2]);
          comp[u] = n_comp;
          stack.push_back(u);
        }
      }
    }
    ++n_comp;
  }
  return comp;
}

/// Six times the signed volume of each shell, about the mesh's first vertex.
inline std::vector<double> shell_volumes6(const TriangleMesh& m, const std::vector<int>& comp, int n_comp) {
  std::vector<double> vol(n_comp, 0.0);
  const Eigen::Vector3d o = m.vertices.empty() ? Eigen::Vector3d::Zero() : m.vertices.front();
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tr = m.triangles[t];
    vol[comp[t]] += (m.vertices[tr[0]] - o).dot((m.vertices[tr[1]] - o).cross(m.vertices[tr[2]] - o));
  }
  return vol;
}

/// Nesting depth: how many other shells contain a vertex of this shell.
inline std::vector<int> shell_depths(const TriangleMesh& m, const std::vector<int>& comp, int n_comp) {
  std::vector<std::vector<int>> members(n_comp);
  for (std::size_t t = 0; t < m.triangles.size(); ++t) members[comp[t]].push_back(static_cast<int>(t));
  std::vector<int> depth(n_comp, 0);
  if (n_comp > 1)
    for (int c = 0; c < n_comp; ++c) {
      const Eigen::Vector3d p = m.vertices[m.triangles[members[c][0]][0]];
      for (int d = 0; d < n_comp; ++d)
        if (d != c && std::abs(winding_number_tris(m.vertices, m.triangles, members[d], p)) > 0.5) ++depth[c];
    }
  return depth;
}

/// Triangles whose winding differs between `original` and `now`.
inline int count_winding_changes(const std::vector<std::array<int, 3>>& original,
                                 const std::vector<std::array<int, 3>>& now) {
  int changed = 0;
  for (std::size_t t = 0; t < now.size(); ++t) {
    const auto& a = original[t];
    const auto& b = now[t];
    // Same cyclic order <=> unchanged winding.
    const bool same = (a == b) || (a[0] == b[1] && a[1] == b[2] && a[2] == b[0]) ||
                      (a[0] == b[2] && a[1] == b[0] && a[2] == b[1]);
    if (!same) ++changed;
  }
  return changed;
}
}  // namespace detail

inline int orient_outward(TriangleMesh& m) {
  const std::vector<std::array<int, 3>> original = m.triangles;
  int n_comp = 0;
  const std::vector<int> comp = detail::unify_winding(m, n_comp);
  const std::vector<double> vol = detail::shell_volumes6(m, comp, n_comp);
  const std::vector<int> depth = detail::shell_depths(m, comp, n_comp);
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const bool want_positive = depth[comp[t]] % 2 == 0;
    if ((vol[comp[t]] > 0) != want_positive) std::swap(m.triangles[t][1], m.triangles[t][2]);
  }
  return detail::count_winding_changes(original, m.triangles);
}

/// Keeps only the shell of largest |volume| (drops cavities and loose fragments of a scan).
/// Returns the number of shells dropped.
inline int keep_largest_shell(TriangleMesh& m) {
  std::vector<TriangleMesh> shells = split_components(m);
  if (shells.size() <= 1) return 0;
  std::size_t best = 0;
  double best_v = -1;
  for (std::size_t i = 0; i < shells.size(); ++i) {
    const double v = std::abs(signed_volume(shells[i]));
    if (v > best_v) {
      best_v = v;
      best = i;
    }
  }
  m = std::move(shells[best]);
  return static_cast<int>(shells.size()) - 1;
}

/// Applies x -> R x + shift to every vertex (R a rotation keeps the winding).
inline void transform(TriangleMesh& m, const Eigen::Matrix3d& R, const Eigen::Vector3d& shift) {
  for (auto& v : m.vertices) v = R * v + shift;
}
inline void translate(TriangleMesh& m, const Eigen::Vector3d& shift) {
  for (auto& v : m.vertices) v += shift;
}
/// Uniform scaling about the origin; a negative factor would turn the mesh inside out.
inline void scale(TriangleMesh& m, double factor) {
  if (!(factor > 0)) throw std::invalid_argument("geometry::scale: factor must be > 0");
  for (auto& v : m.vertices) v *= factor;
}

/// Generalized winding number of a closed, outward mesh about p (1 inside, 0 outside):
/// the sum of the triangles' signed solid angles over 4 pi (Van Oosterom & Strackee 1983).
/// Robust to small cracks and needs no ray direction.
inline double winding_number(const TriangleMesh& m, const Eigen::Vector3d& p) {
  double omega = 0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d a = m.vertices[t[0]] - p, b = m.vertices[t[1]] - p, c = m.vertices[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    omega += 2.0 * std::atan2(num, den);
  }
  return omega / (4.0 * 3.14159265358979323846);
}

/// \brief True when p lies inside the closed, outward-oriented mesh.
inline bool contains(const TriangleMesh& m, const Eigen::Vector3d& p) {
  return winding_number(m, p) > 0.5;
}

/// \brief Point-in-mesh queries with a bounding-box early exit, for many points per mesh.
class MeshInside {
 public:
  explicit MeshInside(const TriangleMesh& m) : mesh_(&m), box_(bounding_box(m)) {}
  bool operator()(const Eigen::Vector3d& p) const { return box_.contains(p) && contains(*mesh_, p); }
  const Aabb& box() const { return box_; }

 private:
  const TriangleMesh* mesh_;
  Aabb box_;
};

/// Distance from p to the closest point of triangle (a, b, c) (Ericson, Real-Time Collision
/// Detection, 5.1.5: region test on the barycentric coordinates).
inline double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                      const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  const double denom = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

/// Unsigned distance from p to the mesh surface (brute force over triangles).
inline double distance_to_surface(const TriangleMesh& m, const Eigen::Vector3d& p) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& t : m.triangles)
    d = std::min(d, point_triangle_distance(p, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]));
  return d;
}

}  // namespace sphdem::geometry
