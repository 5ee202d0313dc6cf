#pragma once
/// \file
/// \brief The Tbb execution backend: host threads through oneTBB.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_scan.h>
#include <tbb/parallel_sort.h>
#include <tbb/task_arena.h>

#include <numeric>
#include <type_traits>
#include <utility>

#include "sphdem/exec/serial.hpp"

namespace sphdem::exec {

/// \brief Parallel host backend on oneTBB; memory is std::vector, so data can be
/// shared with the Serial backend without copies.
struct Tbb : detail::HostMemory {
  static constexpr const char* name = "tbb";

  template <class T>
  static void fill(vector<T>& v, const T& value) {
    T* p = v.data();
    for_each(v.size(), [=](int i) { p[i] = value; });
  }

  template <class F>
  static void for_each(std::size_t n, F f) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) f(static_cast<int>(i));
    });
  }

  /// Deterministic: the range splits down to the grain whatever the threads do and the parts
  /// join in a fixed order, so a sum has the same bits in every run and with any thread count
  /// (a restart reproduces the run's energy ledger; parallel_reduce's splits follow stealing).
  template <class T, class F, class Op>
  static T reduce(std::size_t n, T init, F f, Op op) {
    return tbb::parallel_deterministic_reduce(
        tbb::blocked_range<std::size_t>(0, n, 1024), init,
        [&](const tbb::blocked_range<std::size_t>& r, T acc) {
          for (std::size_t i = r.begin(); i != r.end(); ++i) acc = op(acc, f(static_cast<int>(i)));
          return acc;
        },
        op);
  }

  template <class T>
  static void exclusive_scan(const vector<T>& in, vector<T>& out, T init) {
    out.resize(in.size());
    tbb::parallel_scan(
        tbb::blocked_range<std::size_t>(0, in.size()), init,
        [&](const tbb::blocked_range<std::size_t>& r, T sum, bool final_pass) {
          for (std::size_t i = r.begin(); i != r.end(); ++i) {
            if (final_pass) out[i] = sum;
            sum = sum + in[i];
          }
          return sum;
        },
        [](T a, T b) { return a + b; });
  }

  /// Sort of values by keys: stable parallel radix sort for unsigned integer keys
  /// (the cell grid's); otherwise a parallel comparison sort with ties ordered by
  /// value. Either way the result is deterministic.
  template <class K, class V>
  static void sort_by_key(vector<K>& keys, vector<V>& values) {
    if constexpr (std::is_unsigned_v<K>) {
      const auto nb = static_cast<std::size_t>(4 * tbb::this_task_arena::max_concurrency());
      detail::radix_sort_by_key(keys, values, nb, [](std::size_t nblocks, auto&& g) {
        tbb::parallel_for(std::size_t(0), nblocks, [&](std::size_t b) { g(b); });
      });
      return;
    }
    const std::size_t n = keys.size();
    std::vector<std::pair<K, V>> kv(n);
    for_each(n, [&](int i) { kv[i] = {keys[i], values[i]}; });
    tbb::parallel_sort(kv.begin(), kv.end());
    for_each(n, [&](int i) {
      keys[i] = kv[i].first;
      values[i] = kv[i].second;
    });
  }
};

}  // namespace sphdem::exec
