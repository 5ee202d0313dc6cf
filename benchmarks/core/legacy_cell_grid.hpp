#pragma once
// The foundation's cell grid as of commit eaa09bd (64-bit keys, no reordering),
// kept only so that cuda_bench.cu measures the rewrite against it on one card.

/// \file
/// \brief Uniform cell grid built by sorting particles by cell key (the GPU path).
///
/// Build: bounding box (reductions), one 64-bit linear cell key per particle,
/// sort of particle ids by key, then cell ranges. When the box holds few enough
/// cells the ranges live in dense start/end arrays (one lookup per cell);
/// otherwise, e.g. a domain spanning 1e5 support radii, each neighbour cell's
/// range is found by binary search in the sorted keys, so memory stays O(N).
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "sphdem/core/macros.hpp"
#include "sphdem/core/types.hpp"
#include "sphdem/exec/ops.hpp"

namespace legacy {
using sphdem::Index;
using sphdem::Vec;
namespace exec = sphdem::exec;

/// \brief Trivially copyable view of a built grid, captured by value into loops.
template <class Real, int Dim>
struct CellGridView {
  const Index* sorted_ids = nullptr;       ///< particle ids ordered by cell key
  const std::uint64_t* sorted_keys = nullptr;
  const Index* cell_offset = nullptr;      ///< dense mode: first sorted slot of each cell, ncell + 1 entries
  Real origin[Dim] = {};
  Real inv_cell = 1;
  std::int64_t dims[Dim] = {};
  Index n = 0;
  bool dense = true;

  SPHDEM_INLINE std::int64_t coord(Real x, int d) const {
    const Real c = (x - origin[d]) * inv_cell;
    if (!(c >= Real(0))) return 0;  // also catches NaN
    const std::int64_t i = static_cast<std::int64_t>(c);
    return i >= dims[d] ? dims[d] - 1 : i;
  }

  SPHDEM_INLINE std::uint64_t key_of(const std::int64_t* c) const {
    std::uint64_t k = 0;
    for (int d = Dim - 1; d >= 0; --d) k = k * static_cast<std::uint64_t>(dims[d]) + static_cast<std::uint64_t>(c[d]);
    return k;
  }

  /// Range [begin, end) in sorted order of the particles in cell `key`.
  SPHDEM_INLINE void cell_range(std::uint64_t key, Index& begin, Index& end) const {
    if (dense) {
      begin = cell_offset[key];
      end = cell_offset[key + 1];
      return;
    }
    begin = lower_bound(key);
    end = lower_bound(key + 1);
  }

  /// First slot in sorted order whose key is >= key.
  SPHDEM_INLINE Index lower_bound(std::uint64_t key) const {
    Index lo = 0, hi = n;
    while (lo < hi) {
      const Index mid = lo + (hi - lo) / 2;
      if (sorted_keys[mid] < key) lo = mid + 1; else hi = mid;
    }
    return lo;
  }

  /// Calls f(j) for every particle j in the 3^Dim cells around point x
  /// (candidates: the caller checks the distance).
  template <class Point, class F>
  SPHDEM_INLINE void for_each_candidate(const Point& x, F&& f) const {
    if (n == 0) return;
    std::int64_t c[Dim];
    for (int d = 0; d < Dim; ++d) c[d] = coord(x[d], d);
    std::int64_t lo[Dim], hi[Dim];
    for (int d = 0; d < Dim; ++d) {
      lo[d] = c[d] > 0 ? c[d] - 1 : 0;
      hi[d] = c[d] + 1 < dims[d] ? c[d] + 1 : dims[d] - 1;
    }
    std::int64_t cc[Dim];
    if constexpr (Dim == 2) {
      for (cc[1] = lo[1]; cc[1] <= hi[1]; ++cc[1]) {
        // Cells adjacent in x are adjacent in key: one range per row.
        cc[0] = lo[0];
        Index b0, e0, b1, e1;
        cell_range(key_of(cc), b0, e0);
        cc[0] = hi[0];
        cell_range(key_of(cc), b1, e1);
        for (Index k = b0; k < e1; ++k) f(sorted_ids[k]);
      }
    } else {
      for (cc[2] = lo[2]; cc[2] <= hi[2]; ++cc[2])
        for (cc[1] = lo[1]; cc[1] <= hi[1]; ++cc[1]) {
          cc[0] = lo[0];
          Index b0, e0, b1, e1;
          cell_range(key_of(cc), b0, e0);
          cc[0] = hi[0];
          cell_range(key_of(cc), b1, e1);
          for (Index k = b0; k < e1; ++k) f(sorted_ids[k]);
        }
    }
  }
};

/// \brief Cell grid on backend Exec. Cell size is the interaction radius.
/// \tparam Exec an execution backend (sphdem::exec::Serial, Tbb, Cuda).
template <class Exec, class Real, int Dim>
class CellGrid {
 public:
  using Point = Vec<Real, Dim>;
  template <class T>
  using vector = typename Exec::template vector<T>;

  /// Rebuild for positions x[0..n) with cells of edge `cell_size` (> 0).
  void build(const vector<Point>& x, Real cell_size) {
    if (!(cell_size > Real(0)) || !std::isfinite(static_cast<double>(cell_size)))
      throw std::invalid_argument("CellGrid::build: cell_size must be positive and finite, got " +
                                  std::to_string(static_cast<double>(cell_size)));
    const Index n = static_cast<Index>(x.size());
    view_ = CellGridView<Real, Dim>{};
    view_.n = n;
    view_.inv_cell = Real(1) / cell_size;
    if (n == 0) return;
    const Point* px = Exec::ptr(x);
    // x - x is 0 only for finite x; a NaN or Inf coordinate would corrupt the keys.
    const int non_finite = Exec::reduce(n, 0, SPHDEM_LAMBDA(int i) {
      int bad = 0;
      for (int d = 0; d < Dim; ++d) bad |= !(px[i][d] - px[i][d] == Real(0));
      return bad;
    }, exec::Plus{});
    if (non_finite > 0)
      throw std::invalid_argument("CellGrid::build: " + std::to_string(non_finite) +
                                  " particle positions are not finite (NaN or Inf)");
    double cells = 1;
    for (int d = 0; d < Dim; ++d) {
      const Real lo = Exec::reduce(n, std::numeric_limits<Real>::max(), SPHDEM_LAMBDA(int i) { return px[i][d]; }, exec::Min{});
      const Real hi = Exec::reduce(n, std::numeric_limits<Real>::lowest(), SPHDEM_LAMBDA(int i) { return px[i][d]; }, exec::Max{});
      view_.origin[d] = lo;
      view_.dims[d] = static_cast<std::int64_t>(std::floor((static_cast<double>(hi) - lo) / cell_size)) + 1;
      cells *= static_cast<double>(view_.dims[d]);
    }
    if (cells > 1.8e19) throw std::invalid_argument("CellGrid::build: domain has too many cells for a 64-bit key");
    view_.dense = cells <= 8.0 * n + 4096.0;

    keys_.resize(n);
    ids_.resize(n);
    std::uint64_t* keys = Exec::ptr(keys_);
    Index* ids = Exec::ptr(ids_);
    const auto v = view_;
    Exec::for_each(n, SPHDEM_LAMBDA(int i) {
      std::int64_t c[Dim];
      for (int d = 0; d < Dim; ++d) c[d] = v.coord(px[i][d], d);
      keys[i] = v.key_of(c);
      ids[i] = i;
    });
    Exec::sort_by_key(keys_, ids_);
    keys = Exec::ptr(keys_);  // a backend may sort into new storage
    ids = Exec::ptr(ids_);
    if (view_.dense) {
      // Offsets of every cell, empty ones included, so that a row of
      // adjacent cells is one contiguous range.
      const auto ncell = static_cast<std::size_t>(cells);
      offset_.resize(ncell + 1);
      Index* offset = Exec::ptr(offset_);
      auto search = view_;
      search.sorted_keys = keys;
      Exec::for_each(ncell + 1, SPHDEM_LAMBDA(int c) { offset[c] = search.lower_bound(static_cast<std::uint64_t>(c)); });
      view_.cell_offset = offset;
    } else {
      offset_ = vector<Index>();
    }
    view_.sorted_ids = ids;
    view_.sorted_keys = keys;
  }

  const CellGridView<Real, Dim>& view() const { return view_; }
  bool dense() const { return view_.dense; }
  const vector<Index>& sorted_ids() const { return ids_; }

 private:
  vector<std::uint64_t> keys_;
  vector<Index> ids_;
  vector<Index> offset_;
  CellGridView<Real, Dim> view_;
};

}  // namespace legacy
