#pragma once
// Google Benchmark bodies for the cell-grid build and one density-summation
// sweep, generic over the execution backend; each backend's translation unit
// registers them (Thrust-on-TBB needs its own compile definitions).
#include <benchmark/benchmark.h>

#include "bench_common.hpp"
#include "sphdem/exec/ops.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/neighbor/cell_grid.hpp"
#include "sphdem/sph/density_summation.hpp"

namespace bench {

using Kernel3 = sphdem::kernel::WendlandC2<3, double>;

/// A counter of seconds per item (time / (n * iterations)), printed with an SI prefix ("12.3ns").
inline benchmark::Counter time_per(double n) {
  return benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <class Exec>
struct Scene {
  typename Exec::template vector<sphdem::Vec<double, 3>> x;
  typename Exec::template vector<double> m, rho;
  double h = h_over_dx * dx;
  explicit Scene(const benchmark::State& st) {
    Exec::from_host(x, lattice<double>(st.range(0), st.range(1) != 0));
    m.resize(x.size());
    Exec::fill(m, 1000.0 * dx * dx * dx);
  }
};

template <class Exec>
void grid_build(benchmark::State& st) {
  Scene<Exec> s(st);
  sphdem::neighbor::CellGrid<Exec, double, 3> grid;
  for (auto _ : st) {
    grid.build(s.x, Kernel3::support * s.h);
    benchmark::ClobberMemory();
  }
  st.counters["per_particle"] = time_per(static_cast<double>(s.x.size()));
  st.counters["n"] = static_cast<double>(s.x.size());
}

template <class Exec>
void density_sweep(benchmark::State& st) {
  Scene<Exec> s(st);
  sphdem::neighbor::CellGrid<Exec, double, 3> grid;
  grid.build(s.x, Kernel3::support * s.h);
  const auto view = grid.view();
  for (auto _ : st) {
    sphdem::sph::density_summation<Kernel3, Exec, double, 3>(s.x, s.m, s.h, view, s.rho);
    benchmark::ClobberMemory();
  }
  // Mean neighbours inside 2h (self included), counted once after timing.
  const auto* px = Exec::ptr(s.x);
  const double r2 = 4 * s.h * s.h;
  const long pairs = Exec::reduce(s.x.size(), 0L, SPHDEM_LAMBDA(int i) {
    long c = 0;
    view.for_each_candidate(px[i], [&](sphdem::Index j) { c += (px[i] - px[j]).squaredNorm() < r2; });
    return c;
  }, sphdem::exec::Plus{});
  st.counters["per_particle"] = time_per(static_cast<double>(s.x.size()));
  st.counters["neighbours"] = static_cast<double>(pairs) / static_cast<double>(s.x.size());
}

/// Registers grid build and sweep of backend Exec at 1e5 and 1e6 particles,
/// ids in lattice order and shuffled.
template <class Exec>
void register_sweeps() {
  const std::string b = Exec::name;
  for (auto* bm : {benchmark::RegisterBenchmark(("grid_build/" + b).c_str(), grid_build<Exec>),
                   benchmark::RegisterBenchmark(("density_sweep/" + b).c_str(), density_sweep<Exec>)})
    bm->ArgNames({"n", "shuffled"})
        ->ArgsProduct({{100000, 1000000}, {0, 1}})
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MeasureProcessCPUTime();
}

}  // namespace bench
