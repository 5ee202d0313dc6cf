// CUDA grid build + density sweep at 1e6 and 1e7 particles, self-timing with
// cudaEvent (the GPU machine has no libbenchmark). Also measures the two
// ceilings the floor is computed from: device-to-device copy bandwidth and a
// 32-bit-key radix sort_by_key of n pairs. Compares with the foundation grid
// (legacy_cell_grid.hpp) and checks results against the Serial backend.
// Usage: sphdem_cuda_bench [n ...]   (default 1000000 10000000)
#include <cuda_runtime.h>
#include <thrust/device_vector.h>
#include <thrust/sequence.h>
#include <thrust/sort.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "legacy_cell_grid.hpp"
#include "sphdem/exec/cuda.hpp"
#include "sphdem/exec/serial.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/neighbor/cell_grid.hpp"
#include "sphdem/sph/density_summation.hpp"

namespace {

using sphdem::Index;
using Exec = sphdem::exec::Cuda;

void check(cudaError_t e, const char* what) {
  if (e != cudaSuccess) {
    std::fprintf(stderr, "CUDA error in %s: %s\n", what, cudaGetErrorString(e));
    std::exit(1);
  }
}

/// Median of `reps` timings (ms) of f, after two warm-up calls.
template <class F>
double time_ms(F&& f, int reps = 15) {
  f();
  f();
  check(cudaDeviceSynchronize(), "warm-up");
  cudaEvent_t a, b;
  check(cudaEventCreate(&a), "event");
  check(cudaEventCreate(&b), "event");
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    check(cudaEventRecord(a), "record");
    f();
    check(cudaEventRecord(b), "record");
    check(cudaEventSynchronize(b), "sync");
    check(cudaGetLastError(), "launch");
    float ms = 0;
    check(cudaEventElapsedTime(&ms, a, b), "elapsed");
    t.push_back(ms);
  }
  cudaEventDestroy(a);
  cudaEventDestroy(b);
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

/// The foundation's sweep: loop in id order, candidate positions gathered by id.
template <class Kernel, class Real>
void legacy_density(const thrust::device_vector<sphdem::Vec<Real, 3>>& x, const thrust::device_vector<Real>& m, Real h,
                    const legacy::CellGridView<Real, 3>& grid, thrust::device_vector<Real>& rho) {
  rho.resize(x.size());
  const auto* px = Exec::ptr(x);
  const Real* pm = Exec::ptr(m);
  Real* prho = Exec::ptr(rho);
  const Real support = Kernel::support * h;
  Exec::for_each(x.size(), SPHDEM_LAMBDA(int i) {
    const sphdem::Vec<Real, 3> xi = px[i];
    Real sum = 0;
    grid.for_each_candidate(xi, [&](Index j) {
      const Real r = (xi - px[j]).norm();
      if (r < support) sum += pm[j] * Kernel::value(r, h);
    });
    prho[i] = sum;
  });
}

double max_rel_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double w = 0;
  for (std::size_t i = 0; i < a.size(); ++i) w = std::max(w, std::abs(a[i] - b[i]) / std::abs(a[i]));
  return w;
}

template <class Real>
void run_size(long n_target, bool shuffled, bool check_serial) {
  using Kernel = sphdem::kernel::WendlandC2<3, Real>;
  using P = sphdem::Vec<Real, 3>;
  const Real h = Real(bench::h_over_dx * bench::dx);
  const Real cell = Kernel::support * h;
  const auto host = bench::lattice<Real>(n_target, shuffled);
  const long n = static_cast<long>(host.size());
  thrust::device_vector<P> x;
  Exec::from_host(x, host);
  thrust::device_vector<Real> m(n), rho, rho_legacy;
  Exec::fill(m, Real(1000 * bench::dx * bench::dx * bench::dx));

  sphdem::neighbor::CellGrid<Exec, Real, 3> grid;
  const double t_build = time_ms([&] { grid.build(x, cell); });
  const auto view = grid.view();
  const double t_sweep = time_ms([&] { sphdem::sph::density_summation<Kernel, Exec, Real, 3>(x, m, h, view, rho); });
  const double t_both = time_ms([&] {
    grid.build(x, cell);
    sphdem::sph::density_summation<Kernel, Exec, Real, 3>(x, m, h, grid.view(), rho);
  });

  legacy::CellGrid<Exec, Real, 3> old;
  const double t_old_build = time_ms([&] { old.build(x, cell); });
  const auto oview = old.view();
  const double t_old_sweep = time_ms([&] { legacy_density<Kernel, Real>(x, m, h, oview, rho_legacy); });

  // Mean neighbours inside 2h and agreement with the foundation sweep.
  const P* px = Exec::ptr(x);
  const Real r2 = cell * cell;
  const long pairs = Exec::reduce(n, 0L, SPHDEM_LAMBDA(int i) {
    long c = 0;
    view.for_each_candidate(px[i], [&](Index j, const P& xj) { c += (px[i] - xj).squaredNorm() < r2; });
    return c;
  }, sphdem::exec::Plus{});
  const auto hr = Exec::to_host(rho), hl = Exec::to_host(rho_legacy);
  std::vector<double> a(hr.begin(), hr.end()), b(hl.begin(), hl.end());
  const double diff_legacy = max_rel_diff(b, a);
  const Real centre = hr[0];
  (void)centre;
  std::printf("%-6s n=%-9ld %-8s nb=%5.1f | build %8.3f ms  sweep %8.3f ms  build+sweep %8.3f ms (%6.2f ns/particle)"
              " | foundation grid: build %8.3f  sweep %8.3f ms | max rel diff vs foundation %.1e\n",
              sizeof(Real) == 8 ? "double" : "float", n, shuffled ? "shuffled" : "ordered",
              static_cast<double>(pairs) / n, t_build, t_sweep, t_both, t_both * 1e6 / n, t_old_build, t_old_sweep,
              diff_legacy);
  if (check_serial) {
    std::vector<P> hx = host;
    std::vector<Real> hm(n, Real(1000 * bench::dx * bench::dx * bench::dx)), hrho;
    sphdem::neighbor::CellGrid<sphdem::exec::Serial, Real, 3> sgrid;
    sgrid.build(hx, cell);
    sphdem::sph::density_summation<Kernel, sphdem::exec::Serial, Real, 3>(hx, hm, h, sgrid.view(), hrho);
    std::vector<double> s(hrho.begin(), hrho.end());
    std::printf("       serial check n=%ld: max rel diff cuda vs serial = %.2e (%s)\n", n, max_rel_diff(s, a),
                max_rel_diff(s, a) <= (sizeof(Real) == 8 ? 1e-12 : 1e-4) ? "PASS" : "FAIL");
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<long> sizes;
  for (int k = 1; k < argc; ++k) sizes.push_back(std::atol(argv[k]));
  if (sizes.empty()) sizes = {1000000, 10000000};

  cudaDeviceProp prop{};
  check(cudaGetDeviceProperties(&prop, 0), "properties");
  std::printf("device: %s, %d SMs, L2 %.0f MB, %.1f GB memory\n", prop.name, prop.multiProcessorCount,
              prop.l2CacheSize / 1e6, prop.totalGlobalMem / 1e9);

  // Ceiling 1: device-to-device copy of 1 GiB (bytes read + written).
  {
    const std::size_t bytes = std::size_t(1) << 30;
    void *src = nullptr, *dst = nullptr;
    check(cudaMalloc(&src, bytes), "malloc");
    check(cudaMalloc(&dst, bytes), "malloc");
    check(cudaMemset(src, 1, bytes), "memset");
    const double ms = time_ms([&] { check(cudaMemcpy(dst, src, bytes, cudaMemcpyDeviceToDevice), "copy"); });
    std::printf("d2d copy: %.3f ms for 1 GiB -> %.0f GB/s (read + write)\n", ms, 2.0 * bytes / ms / 1e6);
    cudaFree(src);
    cudaFree(dst);
  }
  // Ceiling 2: radix sort_by_key of n (uint32 key in [0, n / 14), int32 value) pairs.
  for (long n : sizes) {
    std::mt19937 rng(5);
    std::vector<unsigned> hk(n);
    for (auto& k : hk) k = rng() % static_cast<unsigned>(n / 14 + 1);
    thrust::device_vector<unsigned> k0(hk.begin(), hk.end()), k(n);
    thrust::device_vector<int> v(n);
    const double ms = time_ms([&] {
      k = k0;
      thrust::sequence(v.begin(), v.end());
      thrust::sort_by_key(k.begin(), k.end(), v.begin());
    });
    const double copy_ms = time_ms([&] {
      k = k0;
      thrust::sequence(v.begin(), v.end());
    });
    std::printf("radix sort_by_key u32/i32 n=%ld: %.3f ms (sort alone, after subtracting %.3f ms of set-up)\n", n,
                ms - copy_ms, copy_ms);
  }
  for (long n : sizes) {
    const bool small = n <= 2000000;
    run_size<double>(n, true, small);
    run_size<double>(n, false, false);
    run_size<float>(n, true, small);
  }
  return 0;
}
