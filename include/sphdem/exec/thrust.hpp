#pragma once
/// \file
/// \brief The Thrust execution backend, generic over Thrust's device system.
///
/// With nvcc this is the CUDA backend (see cuda.hpp). With g++ and
/// `THRUST_DEVICE_SYSTEM=THRUST_DEVICE_SYSTEM_TBB` the very same code runs on
/// host threads, which lets CI without a GPU exercise the device code path.
#include <thrust/device_vector.h>
#include <thrust/execution_policy.h>
#include <thrust/fill.h>
#include <thrust/for_each.h>
#include <thrust/iterator/counting_iterator.h>
#include <thrust/scan.h>
#include <thrust/sort.h>
#include <thrust/transform_reduce.h>

#include <vector>

#include "sphdem/core/macros.hpp"

namespace sphdem::exec {

namespace detail {
template <class F>
struct IndexInvoker {
  F f;
  SPHDEM_HOST_DEVICE void operator()(int i) const { f(i); }
};
template <class F, class T>
struct IndexTransform {
  F f;
  SPHDEM_HOST_DEVICE T operator()(int i) const { return f(i); }
};
}  // namespace detail

/// \brief Loops and memory on Thrust's device system (CUDA under nvcc).
struct Thrust {
  template <class T>
  using vector = thrust::device_vector<T>;
#if THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_CUDA
  static constexpr const char* name = "cuda";
  static constexpr bool on_device = true;
#else
  static constexpr const char* name = "thrust-tbb";
  static constexpr bool on_device = false;
#endif

  template <class T>
  static T* ptr(vector<T>& v) { return thrust::raw_pointer_cast(v.data()); }
  template <class T>
  static const T* ptr(const vector<T>& v) { return thrust::raw_pointer_cast(v.data()); }
  template <class T>
  static std::vector<T> to_host(const vector<T>& v) {
    std::vector<T> h(v.size());
    thrust::copy(v.begin(), v.end(), h.begin());
    return h;
  }
  template <class T>
  static void from_host(vector<T>& dst, const std::vector<T>& src) {
    dst.resize(src.size());
    thrust::copy(src.begin(), src.end(), dst.begin());
  }

  template <class T>
  static void fill(vector<T>& v, const T& value) { thrust::fill(thrust::device, v.begin(), v.end(), value); }

  template <class F>
  static void for_each(std::size_t n, F f) {
    if (n == 0) return;
    thrust::for_each(thrust::device, thrust::counting_iterator<int>(0),
                     thrust::counting_iterator<int>(static_cast<int>(n)), detail::IndexInvoker<F>{f});
  }

  template <class T, class F, class Op>
  static T reduce(std::size_t n, T init, F f, Op op) {
    if (n == 0) return init;
    return thrust::transform_reduce(thrust::device, thrust::counting_iterator<int>(0),
                                    thrust::counting_iterator<int>(static_cast<int>(n)),
                                    detail::IndexTransform<F, T>{f}, init, op);
  }

  template <class T>
  static void exclusive_scan(const vector<T>& in, vector<T>& out, T init) {
    out.resize(in.size());
    thrust::exclusive_scan(thrust::device, in.begin(), in.end(), out.begin(), init);
  }

  template <class K, class V>
  static void sort_by_key(vector<K>& keys, vector<V>& values) {
    thrust::stable_sort_by_key(thrust::device, keys.begin(), keys.end(), values.begin());
  }
};

}  // namespace sphdem::exec
