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
#if THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_CUDA
#include <cuda_runtime.h>
#include <thrust/system/cuda/error.h>
#include <thrust/system/cuda/execution_policy.h>
#include <thrust/system_error.h>
#endif

#include <algorithm>
#include <cstddef>
#include <map>
#include <mutex>
#include <new>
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
#if THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_CUDA
/// One thread per index: the launch the loops need and no more (Thrust's for_each queries the
/// device before each launch, host time a step of many small loops pays hundreds of times).
template <class F>
__global__ void for_each_index(int n, F f) {
  const int i = static_cast<int>(blockIdx.x) * static_cast<int>(blockDim.x) + static_cast<int>(threadIdx.x);
  if (i < n) f(i);
}
inline constexpr int kForEachBlock = 256;

/// Temporary storage for Thrust's algorithms, kept for reuse. Without it every reduction and
/// scan pays a cudaMalloc and a cudaFree, and cudaFree waits for the whole device.
class CachedTemporaries {
 public:
  using value_type = char;
  char* allocate(std::ptrdiff_t bytes) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto hit = free_.lower_bound(static_cast<std::size_t>(bytes));
    if (hit != free_.end() && hit->first <= 2 * static_cast<std::size_t>(bytes) + 4096) {
      char* p = hit->second;
      used_[p] = hit->first;
      free_.erase(hit);
      return p;
    }
    void* p = nullptr;
    if (cudaMalloc(&p, static_cast<std::size_t>(bytes)) != cudaSuccess) {
      (void)cudaGetLastError();
      throw std::bad_alloc();
    }
    used_[static_cast<char*>(p)] = static_cast<std::size_t>(bytes);
    return static_cast<char*>(p);
  }
  void deallocate(char* p, std::size_t) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = used_.find(p);
    if (it == used_.end()) return;
    free_.emplace(it->second, p);
    used_.erase(it);
  }

 private:
  std::mutex mutex_;
  std::multimap<std::size_t, char*> free_;
  std::map<char*, std::size_t> used_;
};
/// One cache per process, never destroyed: its blocks must not be freed after the CUDA
/// context is gone at exit.
inline CachedTemporaries& cached_temporaries() {
  static CachedTemporaries* cache = new CachedTemporaries;
  return *cache;
}
#endif
}  // namespace detail

/// \brief Loops and memory on Thrust's device system (CUDA under nvcc).
///
/// On the TBB system, copies go through raw pointers and algorithms take raw
/// pointers with the `thrust::device` policy rather than device_vector
/// iterators, which keeps our calls off Thrust's device_reference path (it binds
/// a null reference: undefined behaviour that UBSan stops on).
///
/// `Async` (CUDA only; on the TBB system it changes nothing): loops are queued without
/// waiting for the card after each one (thrust::cuda::par_nosync), and reductions and scans
/// reuse their temporary storage. Thrust's default policy waits after every algorithm, so a
/// step of many small launches pays a round trip each. The kernels and their order are the
/// same: only the host's waiting changes (a reduction still waits, for its value; copies to
/// the host wait for what was queued before them).
template <bool Async>
struct BasicThrust {
  template <class T>
  using vector = thrust::device_vector<T>;
#if THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_CUDA
  static constexpr const char* name = Async ? "cuda-async" : "cuda";
  static constexpr bool on_device = true;
#else
  static constexpr const char* name = "thrust-tbb";
  static constexpr bool on_device = false;
#endif
  /// Segmented sums (e.g. per rigid body) split each segment into chunks of this many
  /// elements, one thread per chunk, then sum the chunks: a 1e5-particle body is not
  /// summed by one GPU thread.
  static constexpr int segment_chunk = 128;

  /// The execution policy of the algorithms below.
  static auto policy() {
#if THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_CUDA
    if constexpr (Async) return thrust::cuda::par_nosync(detail::cached_temporaries());
    else return thrust::device;
#else
    return thrust::device;
#endif
  }
  /// The sort's: not cached, so its O(n) temporaries (one list build in many steps) are given
  /// back at once and the memory in use stays the solver's.
  static auto sort_policy() {
#if THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_CUDA
    if constexpr (Async) return thrust::cuda::par_nosync;
    else return thrust::device;
#else
    return thrust::device;
#endif
  }

  /// Returns once everything queued on the card has run (exec::wait_for).
  static void wait() {
#if THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_CUDA
    cudaDeviceSynchronize();
#endif
  }

  template <class T>
  static T* ptr(vector<T>& v) { return thrust::raw_pointer_cast(v.data()); }
  template <class T>
  static const T* ptr(const vector<T>& v) { return thrust::raw_pointer_cast(v.data()); }
  template <class T>
  static std::vector<T> to_host(const vector<T>& v) {
    std::vector<T> h(v.size());
#if THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_CUDA
    thrust::copy(v.begin(), v.end(), h.begin());
#else
    // Host memory: copy through raw pointers. Thrust's element-wise
    // device_reference copy of non-trivial types (Eigen) binds a null
    // execution-policy reference, which UBSan rejects.
    std::copy(ptr(v), ptr(v) + v.size(), h.begin());
#endif
    return h;
  }
  template <class T>
  static void from_host(vector<T>& dst, const std::vector<T>& src) {
    // Growing, allocate exactly: resize() would keep up to as much again as slack (the solvers'
    // appends come one kind of particle at a time: a third of x, v, stress... was slack).
    if (src.size() > dst.capacity()) dst = vector<T>(src.size());
    else dst.resize(src.size());
#if THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_CUDA
    thrust::copy(src.begin(), src.end(), dst.begin());
#else
    std::copy(src.begin(), src.end(), ptr(dst));
#endif
  }

  template <class T>
  static void fill(vector<T>& v, const T& value) {
#if THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_CUDA
    thrust::fill(policy(), v.begin(), v.end(), value);
#else
    thrust::fill(thrust::device, ptr(v), ptr(v) + v.size(), value);
#endif
  }

  template <class F>
  static void for_each(std::size_t n, F f) {
    if (n == 0) return;
#if THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_CUDA
    const int count = static_cast<int>(n);
    detail::for_each_index<<<(count + detail::kForEachBlock - 1) / detail::kForEachBlock, detail::kForEachBlock>>>(
        count, detail::IndexInvoker<F>{f});
    cudaError_t err = cudaGetLastError();
    if (err == cudaSuccess && !Async) err = cudaStreamSynchronize(0);  // exec::Cuda waits, as Thrust's policy does
    if (err != cudaSuccess) throw thrust::system_error(err, thrust::cuda_category(), "sphdem exec::for_each");
#else
    thrust::for_each(policy(), thrust::counting_iterator<int>(0),
                     thrust::counting_iterator<int>(static_cast<int>(n)), detail::IndexInvoker<F>{f});
#endif
  }

  template <class T, class F, class Op>
  static T reduce(std::size_t n, T init, F f, Op op) {
    if (n == 0) return init;
    return thrust::transform_reduce(policy(), thrust::counting_iterator<int>(0),
                                    thrust::counting_iterator<int>(static_cast<int>(n)),
                                    detail::IndexTransform<F, T>{f}, init, op);
  }

  template <class T>
  static void exclusive_scan(const vector<T>& in, vector<T>& out, T init) {
    out.resize(in.size());
#if THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_CUDA
    thrust::exclusive_scan(policy(), in.begin(), in.end(), out.begin(), init);
#else
    thrust::exclusive_scan(thrust::device, ptr(in), ptr(in) + in.size(), ptr(out), init);
#endif
  }

  template <class K, class V>
  static void sort_by_key(vector<K>& keys, vector<V>& values) {
#if THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_CUDA
    thrust::stable_sort_by_key(sort_policy(), keys.begin(), keys.end(), values.begin());
#else
    thrust::stable_sort_by_key(thrust::device, ptr(keys), ptr(keys) + keys.size(), ptr(values));
#endif
  }
};


/// The backend as it always was: the host waits for the card after every algorithm.
using Thrust = BasicThrust<false>;
/// Loops queued without a wait after each, temporaries reused (CUDA; same as Thrust on TBB).
using ThrustAsync = BasicThrust<true>;

}  // namespace sphdem::exec
