#pragma once
/// \file
/// \brief Host LSD radix sort by unsigned integer key, shared by the Serial and
/// Tbb backends' sort_by_key (the cell grid's keys): O(n) per 8-bit digit
/// instead of O(n log n) comparisons, and stable like the GPU's radix sort.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace sphdem::exec::detail {

/// Stable sort of `values` by `keys` (both reordered). `for_blocks(nb, g)` must
/// call g(b) once for every block b in [0, nb), in any order or concurrently.
/// Only the digits below the largest key's top bit are sorted.
template <class K, class V, class ForBlocks>
void radix_sort_by_key(std::vector<K>& keys, std::vector<V>& values, std::size_t nblocks, ForBlocks&& for_blocks) {
  static_assert(std::is_unsigned_v<K>, "radix_sort_by_key needs an unsigned integer key");
  const std::size_t n = keys.size();
  if (n < 2) return;
  nblocks = std::max<std::size_t>(1, std::min(nblocks, n / 4096));
  const std::size_t chunk = (n + nblocks - 1) / nblocks;
  auto begin = [&](std::size_t b) { return std::min(n, b * chunk); };
  auto end = [&](std::size_t b) { return std::min(n, (b + 1) * chunk); };

  std::vector<K> block_max(nblocks, K(0));
  for_blocks(nblocks, [&](std::size_t b) {
    K m = 0;
    for (std::size_t i = begin(b); i < end(b); ++i) m = std::max(m, keys[i]);
    block_max[b] = m;
  });
  const K kmax = *std::max_element(block_max.begin(), block_max.end());
  int passes = 0;
  for (K k = kmax; k != 0; k = static_cast<K>(k >> 8)) ++passes;

  constexpr std::size_t radix = 256;
  std::vector<std::size_t> hist(nblocks * radix);
  std::vector<K> k2(n);
  std::vector<V> v2(n);
  for (int p = 0; p < passes; ++p) {
    const int shift = 8 * p;
    for_blocks(nblocks, [&](std::size_t b) {
      std::size_t* h = hist.data() + b * radix;
      std::fill(h, h + radix, std::size_t(0));
      for (std::size_t i = begin(b); i < end(b); ++i) ++h[(keys[i] >> shift) & 0xff];
    });
    // Digit-major, block-minor exclusive scan: block b's digit d goes after
    // every smaller digit and after blocks < b with digit d (stability).
    std::size_t sum = 0;
    for (std::size_t d = 0; d < radix; ++d)
      for (std::size_t b = 0; b < nblocks; ++b) {
        const std::size_t t = hist[b * radix + d];
        hist[b * radix + d] = sum;
        sum += t;
      }
    for_blocks(nblocks, [&](std::size_t b) {
      std::size_t* h = hist.data() + b * radix;
      for (std::size_t i = begin(b); i < end(b); ++i) {
        const std::size_t pos = h[(keys[i] >> shift) & 0xff]++;
        k2[pos] = keys[i];
        v2[pos] = values[i];
      }
    });
    keys.swap(k2);
    values.swap(v2);
  }
}

}  // namespace sphdem::exec::detail
