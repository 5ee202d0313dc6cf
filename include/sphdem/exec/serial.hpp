#pragma once
/// \file
/// \brief The Serial execution backend: one thread, std::vector memory.
#include <algorithm>
#include <cstddef>
#include <numeric>
#include <type_traits>
#include <vector>

#include "sphdem/core/macros.hpp"
#include "sphdem/exec/radix_sort.hpp"

namespace sphdem::exec {

namespace detail {
/// \brief Host memory of the host backends: std::vector, so Serial and Tbb share data.
struct HostMemory {
  template <class T>
  using vector = std::vector<T>;
  static constexpr bool on_device = false;
  /// Segmented sums (e.g. per rigid body) run one thread per segment, elements in order.
  static constexpr int segment_chunk = 0;

  template <class T>
  static T* ptr(vector<T>& v) { return v.data(); }
  template <class T>
  static const T* ptr(const vector<T>& v) { return v.data(); }

  template <class T>
  static std::vector<T> to_host(const vector<T>& v) { return v; }
  template <class T>
  static void from_host(vector<T>& dst, const std::vector<T>& src) { dst = src; }
};
}  // namespace detail

/// \brief Runs every loop on the calling thread. The reference backend.
///
/// Every backend provides the same members (see docs/design.md, "Backend"):
/// `vector<T>`, `ptr`, `to_host`, `from_host`, `for_each`, `reduce`,
/// `exclusive_scan`, `sort_by_key`, `fill`, `name`, `on_device`; optionally `segment_chunk`
/// (the chunk length of segmented sums, 0 for one thread per segment; see dem::RigidBodySystem).
struct Serial : detail::HostMemory {
  static constexpr const char* name = "serial";

  template <class T>
  static void fill(vector<T>& v, const T& value) { std::fill(v.begin(), v.end(), value); }

  template <class F>
  static void for_each(std::size_t n, F f) {
    for (std::size_t i = 0; i < n; ++i) f(static_cast<int>(i));
  }

  /// op(init, f(i)) over i in [0, n); op must be associative and commutative.
  template <class T, class F, class Op>
  static T reduce(std::size_t n, T init, F f, Op op) {
    for (std::size_t i = 0; i < n; ++i) init = op(init, f(static_cast<int>(i)));
    return init;
  }

  template <class T>
  static void exclusive_scan(const vector<T>& in, vector<T>& out, T init) {
    out.resize(in.size());
    std::exclusive_scan(in.begin(), in.end(), out.begin(), init);
  }

  /// Stable sort of values by keys, in place (radix sort for unsigned integer keys).
  template <class K, class V>
  static void sort_by_key(vector<K>& keys, vector<V>& values) {
    if constexpr (std::is_unsigned_v<K>) {
      detail::radix_sort_by_key(keys, values, 1, [](std::size_t nb, auto&& g) {
        for (std::size_t b = 0; b < nb; ++b) g(b);
      });
      return;
    }
    std::vector<std::size_t> perm(keys.size());
    std::iota(perm.begin(), perm.end(), std::size_t{0});
    std::stable_sort(perm.begin(), perm.end(), [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
    vector<K> k(keys.size());
    vector<V> v(values.size());
    for (std::size_t i = 0; i < perm.size(); ++i) {
      k[i] = keys[perm[i]];
      v[i] = values[perm[i]];
    }
    keys.swap(k);
    values.swap(v);
  }
};

}  // namespace sphdem::exec
