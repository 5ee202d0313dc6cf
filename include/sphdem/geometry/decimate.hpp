#pragma once
/// \file
/// \brief Quadric-error edge-collapse decimation (Garland & Heckbert 1997) that keeps a closed
/// manifold closed and manifold: each collapse must pass the link condition (Dey et al. 1999)
/// and must not flip a face. Pure C++/Eigen.
#include "sphdem/geometry/mesh.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <queue>
#include <stdexcept>
#include <vector>

namespace sphdem::geometry {

namespace detail {

/// Area-weighted plane quadric of every vertex (Garland & Heckbert 1997).
inline std::vector<Eigen::Matrix4d> qem_vertex_quadrics(const std::vector<Eigen::Vector3d>& V,
                                                        const std::vector<std::array<int, 3>>& F) {
  std::vector<Eigen::Matrix4d> Q(V.size(), Eigen::Matrix4d::Zero());
  for (std::size_t f = 0; f < F.size(); ++f) {
    const Eigen::Vector3d n2 = (V[F[f][1]] - V[F[f][0]]).cross(V[F[f][2]] - V[F[f][0]]);
    const double a2 = n2.norm();
    if (a2 <= 0) continue;
    const Eigen::Vector3d n = n2 / a2;
    Eigen::Vector4d p(n.x(), n.y(), n.z(), -n.dot(V[F[f][0]]));
    const Eigen::Matrix4d K = 0.5 * a2 * p * p.transpose();
    for (int v : F[f]) Q[v] += K;
  }
  return Q;
}

inline double qem_quad_cost(const Eigen::Matrix4d& q, const Eigen::Vector3d& x) {
  const Eigen::Vector4d h(x.x(), x.y(), x.z(), 1.0);
  return h.dot(q * h);
}

/// Edge u-v with its collapse cost and target point, stamped with the vertices' versions.
struct QemCandidate {
  double cost;
  int u, v, vu, vv;
  Eigen::Vector3d p;
  bool operator<(const QemCandidate& o) const { return cost > o.cost; }  // min-heap
};

/// Working state of one decimation: the mesh being collapsed and the candidate heap.
struct QemDecimator {
  std::vector<Eigen::Vector3d> V;
  std::vector<std::array<int, 3>> F;
  std::vector<char> face_alive, vert_alive;
  std::vector<std::vector<int>> vf;  // faces around each vertex
  std::vector<Eigen::Matrix4d> Q;
  std::vector<int> version;
  std::priority_queue<QemCandidate> heap;
  int alive = 0;

  explicit QemDecimator(const TriangleMesh& in) : V(in.vertices), F(in.triangles) {
    const int nv = static_cast<int>(V.size()), nf = static_cast<int>(F.size());
    face_alive.assign(nf, 1);
    vert_alive.assign(nv, 1);
    vf.resize(nv);
    for (int f = 0; f < nf; ++f)
      for (int v : F[f]) vf[v].push_back(f);
    Q = qem_vertex_quadrics(V, F);
    version.assign(nv, 0);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = F[f][k], b = F[f][(k + 1) % 3];
        if (a < b) heap.push(make(a, b));
      }
    alive = nf;
  }

  /// Cheapest of the quadric optimum (when near the edge), the midpoint and the two ends.
  QemCandidate make(int u, int v) const {
    const Eigen::Matrix4d q = Q[u] + Q[v];
    Eigen::Vector3d best = 0.5 * (V[u] + V[v]);
    double cost = qem_quad_cost(q, best);
    const Eigen::Matrix3d A = q.topLeftCorner<3, 3>();
    const Eigen::Vector3d b = q.topRightCorner<3, 1>();
    Eigen::FullPivLU<Eigen::Matrix3d> lu(A);
    lu.setThreshold(1e-10);
    if (lu.isInvertible()) {
      const Eigen::Vector3d x = lu.solve(-b);
      // Accept the optimum only near the edge: guards against far-off solutions.
      if ((x - best).norm() < 2.0 * (V[u] - V[v]).norm()) {
        const double c = qem_quad_cost(q, x);
        if (c < cost) {
          cost = c;
          best = x;
        }
      }
    }
    for (const Eigen::Vector3d& x : {V[u], V[v]}) {
      const double c = qem_quad_cost(q, x);
      if (c < cost) {
        cost = c;
        best = x;
      }
    }
    return QemCandidate{std::max(cost, 0.0), u, v, version[u], version[v], best};
  }

  std::vector<int> neighbours(int u) const {
    std::vector<int> n;
    for (int f : vf[u])
      for (int w : F[f])
        if (w != u) n.push_back(w);
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
    return n;
  }

  /// Faces on the edge and the link condition: common neighbours must be exactly the two
  /// apexes of the edge's faces, else the collapse pinches the surface. Fills `shared`.
  bool link_ok(int u, int v, std::vector<int>& shared) const {
    for (int f : vf[u])
      if (std::find(F[f].begin(), F[f].end(), v) != F[f].end()) shared.push_back(f);
    if (shared.size() != 2) return false;
    const auto nu = neighbours(u), nvv = neighbours(v);
    std::vector<int> common;
    std::set_intersection(nu.begin(), nu.end(), nvv.begin(), nvv.end(), std::back_inserter(common));
    if (common.size() != 2) return false;
    if (nu.size() <= 3 || nvv.size() <= 3) return false;  // would degenerate a tetrahedral corner
    return true;
  }

  /// No face around u or v other than the `shared` ones may flip or collapse when moved to p.
  bool no_flip(int u, int v, const std::vector<int>& shared, const Eigen::Vector3d& p) const {
    for (int w : {u, v}) {
      for (int f : vf[w]) {
        if (f == shared[0] || f == shared[1]) continue;
        std::array<Eigen::Vector3d, 3> pts;
        for (int k = 0; k < 3; ++k) pts[k] = V[F[f][k]];
        const Eigen::Vector3d n0 = (pts[1] - pts[0]).cross(pts[2] - pts[0]);
        for (int k = 0; k < 3; ++k)
          if (F[f][k] == w) pts[k] = p;
        const Eigen::Vector3d n1 = (pts[1] - pts[0]).cross(pts[2] - pts[0]);
        if (n1.norm() <= 1e-12 * n0.norm() || n0.normalized().dot(n1.normalized()) < 0.3) return false;
      }
    }
    return true;
  }

  /// Collapses v into u at p and re-pushes the edges around u's neighbours.
  void collapse(int u, int v, const std::vector<int>& shared, const Eigen::Vector3d& p) {
    for (int f : shared) {
      face_alive[f] = 0;
      --alive;
      for (int w : F[f]) {
        auto& l = vf[w];
        l.erase(std::remove(l.begin(), l.end(), f), l.end());
      }
    }
    for (int f : vf[v]) {
      for (int& w : F[f])
        if (w == v) w = u;
      vf[u].push_back(f);
    }
    vf[v].clear();
    vert_alive[v] = 0;
    V[u] = p;
    Q[u] += Q[v];
    ++version[u];
    for (int w : neighbours(u)) {
      ++version[w];  // w's other edges keep valid costs but stamps must match: re-push them too
    }
    for (int w : neighbours(u)) {
      for (int x : neighbours(w)) heap.push(make(std::min(w, x), std::max(w, x)));
    }
  }

  void run(int target_triangles) {
    while (alive > target_triangles && !heap.empty()) {
      const QemCandidate c = heap.top();
      heap.pop();
      const int u = c.u, v = c.v;
      if (!vert_alive[u] || !vert_alive[v] || version[u] != c.vu || version[v] != c.vv) continue;
      std::vector<int> shared;
      if (!link_ok(u, v, shared)) continue;
      if (!no_flip(u, v, shared, c.p)) continue;
      collapse(u, v, shared, c.p);
    }
  }

  /// The surviving faces with their vertices renumbered in order of first use.
  TriangleMesh result() const {
    TriangleMesh out;
    std::vector<int> remap(V.size(), -1);
    for (std::size_t f = 0; f < F.size(); ++f) {
      if (!face_alive[f]) continue;
      std::array<int, 3> t{};
      for (int k = 0; k < 3; ++k) {
        int& r = remap[F[f][k]];
        if (r < 0) {
          r = static_cast<int>(out.vertices.size());
          out.vertices.push_back(V[F[f][k]]);
        }
        t[k] = r;
      }
      out.triangles.push_back(t);
    }
    return out;
  }
};

}  // namespace detail

/// Reduces a closed, manifold, outward mesh to about `target_triangles` triangles.
inline TriangleMesh decimate_qem(const TriangleMesh& in, int target_triangles) {
  if (target_triangles < 4) throw std::invalid_argument("decimate_qem: target_triangles must be >= 4");
  detail::QemDecimator d(in);
  d.run(target_triangles);
  return d.result();
}

}  // namespace sphdem::geometry
