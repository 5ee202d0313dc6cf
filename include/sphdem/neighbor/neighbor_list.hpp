#pragma once
/// \file
/// \brief Compressed neighbor lists built from a cell grid (count, scan, fill).
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "sphdem/core/macros.hpp"
#include "sphdem/core/types.hpp"
#include "sphdem/exec/ops.hpp"
#include "sphdem/neighbor/cell_grid.hpp"
#include "sphdem/neighbor/pair_sweep.hpp"

namespace sphdem::neighbor {

/// \brief Neighbor lists of every particle within `radius` (self excluded), on backend Exec.
template <class Exec, class Real, int Dim>
class NeighborList {
 public:
  template <class T>
  using vector = typename Exec::template vector<T>;
  using Point = Vec<Real, Dim>;

  /// Lists of x's particles from `grid` (built on x with cells >= radius); `accept(i, j)`
  /// (device-callable, by value) filters pairs, e.g. walls list only soil.
  template <class Accept>
  void build(const CellGridView<Real, Dim>& grid, const vector<Point>& x, Real radius, const Accept& accept) {
    const Index n = static_cast<Index>(x.size());
    count_.resize(n);
    if (n == 0) {
      offset_.assign(1, 0);
      index_.resize(0);
      return;
    }
    const Point* px = Exec::ptr(x);
    Index* cnt = Exec::ptr(count_);
    const Real r2max = radius * radius;
    Exec::for_each(n, SPHDEM_LAMBDA(int i) {
      Index c = 0;
      detail::listed_candidates(grid, Index(i), px[i], r2max, accept, [&](Index) { ++c; });
      cnt[i] = c;
    });
    offset_.resize(n + 1);
    Exec::exclusive_scan(count_, offset_, Index(0));
    // exclusive_scan sizes the output to n: append the total (summed in 64 bits: past 2^31 - 1
    // entries the 32-bit offsets would wrap, about 11 M particles at 195 neighbours each in 3D).
    const std::int64_t total64 =
        Exec::reduce(n, std::int64_t(0), SPHDEM_LAMBDA(int i) { return std::int64_t(cnt[i]); }, exec::Plus{});
    if (total64 > std::int64_t(std::numeric_limits<Index>::max()))
      throw std::length_error("NeighborList: " + std::to_string(total64) + " neighbour entries for " +
                              std::to_string(n) + " particles exceed the 32-bit index (" +
                              std::to_string(std::numeric_limits<Index>::max()) + ")");
    const Index total = static_cast<Index>(total64);
    offset_.resize(n + 1);
    Index* po = Exec::ptr(offset_);
    Exec::for_each(1, SPHDEM_LAMBDA(int) { po[n] = total; });
    index_.resize(total);
    Index* nbp = Exec::ptr(index_);
    Exec::for_each(n, SPHDEM_LAMBDA(int i) {
      Index k = po[i];
      detail::listed_candidates(grid, Index(i), px[i], r2max, accept, [&](Index j) { nbp[k++] = j; });
    });
  }

  NeighborListView view() const { return {Exec::ptr(offset_), Exec::ptr(index_)}; }
  Index total() const { return static_cast<Index>(index_.size()); }
  /// Bytes held (capacity x element size; analysis/memory.hpp).
  std::size_t bytes() const { return (count_.capacity() + offset_.capacity() + index_.capacity()) * sizeof(Index); }

 private:
  vector<Index> count_, offset_, index_;
};

}  // namespace sphdem::neighbor
