// Core micro-benchmarks: kernel evaluation, cell-grid build and one density
// sweep on the host backends (Serial, Tbb; Thrust-on-TBB in thrust_bench.cpp).
// Run: sphdem_core_bench [--benchmark_filter=REGEX]; see docs/performance.md.
#include <benchmark/benchmark.h>

#include <random>
#include <type_traits>
#include <vector>

#include "bench_sweeps.hpp"
#include "sphdem/exec/serial.hpp"
#if defined(SPHDEM_HAVE_TBB)
#include "sphdem/exec/tbb.hpp"
#endif

namespace {

using namespace sphdem::kernel;

/// Throughput of value() or grad_factor() over 4096 radii spread over [0, 1.1 support):
/// ~9 % of the radii fall outside the support, as in a neighbour sweep's candidates.
template <class K, bool Grad>
void kernel_eval(benchmark::State& st) {
  using Real = std::remove_cv_t<decltype(K::support)>;
  const Real h = Real(0.0122);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.1 * K::support * h);
  std::vector<Real> r(4096);
  for (auto& v : r) v = static_cast<Real>(u(rng));
  for (auto _ : st) {
    Real sum = 0;
    for (const Real ri : r) sum += Grad ? K::grad_factor(ri, h) : K::value(ri, h);
    benchmark::DoNotOptimize(sum);
  }
  st.counters["per_eval"] = bench::time_per(static_cast<double>(r.size()));
}

#define SPHDEM_KERNEL_BENCH(K)                                                           \
  BENCHMARK_TEMPLATE(kernel_eval, K, false)->Name("kernel_value/" #K);                   \
  BENCHMARK_TEMPLATE(kernel_eval, K, true)->Name("kernel_grad/" #K)

using C2d = WendlandC2<3, double>;
using C4d = WendlandC4<3, double>;
using CSd = CubicSpline<3, double>;
using C2f = WendlandC2<3, float>;
using C4f = WendlandC4<3, float>;
using CSf = CubicSpline<3, float>;
SPHDEM_KERNEL_BENCH(C2d);
SPHDEM_KERNEL_BENCH(C4d);
SPHDEM_KERNEL_BENCH(CSd);
SPHDEM_KERNEL_BENCH(C2f);
SPHDEM_KERNEL_BENCH(C4f);
SPHDEM_KERNEL_BENCH(CSf);

}  // namespace

#if defined(SPHDEM_BENCH_THRUST)
namespace bench {
void register_thrust_sweeps();
}
#endif

int main(int argc, char** argv) {
  bench::register_sweeps<sphdem::exec::Serial>();
#if defined(SPHDEM_HAVE_TBB)
  bench::register_sweeps<sphdem::exec::Tbb>();
#endif
#if defined(SPHDEM_BENCH_THRUST)
  bench::register_thrust_sweeps();
#endif
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
