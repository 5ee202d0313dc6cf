// What a soil-only scene pays for the coupled solver: the same column (2D and 3D) stepped
// through soil::SoilSolver alone and through sphdem::Solver with no rigid body, same
// particles, same steps (a fixed number per repetition, each from the same start), on the
// Serial and Tbb backends. The coupled solver comes twice in 3D: with dem::NoContact (no DEM
// at compile time) and with dem::HertzMindlin<> but no body added (an empty DEM at run time).
// Each benchmark steps both solvers side by side (pair()): the ratio coupled / soil-only.
// The "energy" pairs step the soil solver with its energy budget off and on: what the budget,
// which every driver turns on, costs. The "cells" pairs step it with neighbour lists and with
// option::CellSweep (no lists): what the lists' memory saves in time.
// Run: nice -n 5 sphdem_cost_bench --benchmark_repetitions=3 [--threads=2]; see
// docs/performance.md and ratios.py.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>

#include <time.h>

#include "cost_scenes.hpp"
#include "sphdem/coupling/solver.hpp"
#include "sphdem/dem/hertz_mindlin.hpp"
#include "sphdem/dem/no_contact.hpp"
#include "sphdem/exec/serial.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/soil/solver.hpp"
#if defined(SPHDEM_HAVE_TBB)
#include <tbb/global_control.h>

#include "sphdem/exec/tbb.hpp"
#endif

namespace {
using namespace sphdem;

template <class Exec, int Dim>
using Soil = soil::SoilSolver<kernel::WendlandC2<Dim, double>, cost::DP, Exec, double, Dim>;
/// The same soil without stored neighbour lists (each sweep walks the cell grid).
template <class Exec, int Dim>
using Cells = soil::SoilSolver<kernel::WendlandC2<Dim, double>, cost::DP, Exec, double, Dim, soil::option::CellSweep>;
template <class Exec, int Dim>
using NoDem = Solver<kernel::WendlandC2<Dim, double>, cost::DP, dem::NoContact, Exec, double, Dim>;
template <class Exec>
using EmptyDem = Solver<kernel::WendlandC2<3, double>, cost::DP, dem::HertzMindlin<>, Exec, double, 3>;


template <class S>
std::unique_ptr<S> make() {
  using Sp = std::remove_reference_t<decltype(cost::soil_part(std::declval<S&>()))>;
  auto s = std::make_unique<S>(cost::params<typename Sp::Params>(cost::scene_dx<Sp::dim>()));
  cost::build(cost::soil_part(*s));
  return s;
}

// Steps per repetition: the same for both solvers of a pair, each from the same start.
constexpr int kSteps2 = 300, kSteps3 = 100;

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);  // all threads of the process (Tbb's workers too)
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// `dem_substeps` > 1 sets the coupled solver's DEM step to the first soil step / dem_substeps.
template <class B>
void set_substeps(B& b, int dem_substeps) {
  if constexpr (B::has_dem) {
    if (dem_substeps > 1) b.set_dem_dt(b.stable_dt() / dem_substeps);
  } else {
    (void)b;
    (void)dem_substeps;
  }
}
/// The second solver of a pair with the soil's energy budget on (what every driver runs).
struct EnergyOn {
  template <class B>
  void operator()(B& b) const {
    b.enable_energy(true);
  }
};

/// One step of solver A and one of solver B (`setup_b` applied) in each iteration, in
/// alternating order, each timed (process CPU and wall): on a shared machine both see the same
/// load, so their ratio holds where the absolute times drift.
template <class A, class B, class SetupB>
void pair(benchmark::State& st, const SetupB& setup_b) {
  auto a = make<A>();
  auto b = make<B>();
  setup_b(*b);
  double ca = 0, cb = 0, wa = 0, wb = 0;
  auto timed = [](auto& s, double& c, double& w) {
    const double c0 = cpu_seconds(), w0 = wall_seconds();
    s.step(s.stable_dt());
    c += cpu_seconds() - c0;
    w += wall_seconds() - w0;
  };
  long k = 0;
  for (auto _ : st) {
    if (k++ % 2 == 0) {
      timed(*a, ca, wa);
      timed(*b, cb, wb);
    } else {
      timed(*b, cb, wb);
      timed(*a, ca, wa);
    }
  }
  if (!cost::same_bits(cost::soil_part(*a), cost::soil_part(*b))) st.SkipWithError("the pair's soils differ in the bits");
  const double n = double(k);
  st.counters["soil_cpu_ms"] = 1e3 * ca / n;
  st.counters["coupled_cpu_ms"] = 1e3 * cb / n;
  st.counters["ratio_cpu"] = cb / ca;
  st.counters["soil_wall_ms"] = 1e3 * wa / n;
  st.counters["coupled_wall_ms"] = 1e3 * wb / n;
  st.counters["ratio_wall"] = wb / wa;
  st.counters["particles"] = double(cost::soil_part(*a).size());
}

// One bit-identity check before timing: n steps through each path, positions and stresses.
template <class A, class B, class SetupB = void (*)(B&)>
bool identical(int n, SetupB setup_b = [](B&) {}) {
  auto a = make<A>();
  auto b = make<B>();
  setup_b(*b);
  for (int k = 0; k < n; ++k) {
    a->step(a->stable_dt());
    b->step(b->stable_dt());
  }
  return cost::same_bits(cost::soil_part(*a), cost::soil_part(*b));
}

template <class Exec>
bool check_identical(const char* name) {
  const bool ok = identical<Soil<Exec, 2>, NoDem<Exec, 2>>(50) && identical<Soil<Exec, 3>, NoDem<Exec, 3>>(20) &&
                  identical<Soil<Exec, 3>, EmptyDem<Exec>>(20);
  std::printf("bit-identical soil-only vs coupled (%s): %s\n", name, ok ? "yes" : "NO");
  // The budget reads the step; it must not change it.
  const bool same = identical<Soil<Exec, 2>, Soil<Exec, 2>>(50, EnergyOn{}) &&
                    identical<Soil<Exec, 3>, Soil<Exec, 3>>(20, EnergyOn{});
  std::printf("bit-identical energy budget off vs on (%s): %s\n", name, same ? "yes" : "NO");
  const bool cells = identical<Soil<Exec, 2>, Cells<Exec, 2>>(50) && identical<Soil<Exec, 3>, Cells<Exec, 3>>(20);
  std::printf("bit-identical neighbour lists vs cell sweep (%s): %s\n", name, cells ? "yes" : "NO");
  return ok && same && cells;
}

/// One DEM step of a system with no body (what the coupled solver runs per sub-step).
template <class Exec>
void empty_dem_step(benchmark::State& st) {
  dem::RigidBodySystem<dem::HertzMindlin<>, Exec, double> d;
  for (auto _ : st) d.step(1e-5);
  benchmark::DoNotOptimize(d.time());
}

template <class Exec>
void register_all(const std::string& b) {
  benchmark::RegisterBenchmark(("empty_dem_step/" + b).c_str(), empty_dem_step<Exec>)->MeasureProcessCPUTime()->Unit(benchmark::kMicrosecond);
  auto reg = [&](const std::string& name, auto fn, int steps) {
    benchmark::RegisterBenchmark(name.c_str(), fn)->Iterations(steps)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
  };
  const auto substeps = [](int n) { return [n](auto& s) { set_substeps(s, n); }; };
  reg("column2d/" + b + "/nocontact", [=](benchmark::State& st) { pair<Soil<Exec, 2>, NoDem<Exec, 2>>(st, substeps(1)); },
      kSteps2);
  reg("column3d/" + b + "/nocontact", [=](benchmark::State& st) { pair<Soil<Exec, 3>, NoDem<Exec, 3>>(st, substeps(1)); },
      kSteps3);
  reg("column3d/" + b + "/hertz_nobody",
      [=](benchmark::State& st) { pair<Soil<Exec, 3>, EmptyDem<Exec>>(st, substeps(1)); }, kSteps3);
  reg("column3d/" + b + "/hertz_nobody_sub20",
      [=](benchmark::State& st) { pair<Soil<Exec, 3>, EmptyDem<Exec>>(st, substeps(20)); }, kSteps3);
  // Soil alone, the energy budget off (ratio 1 = free) against on.
  reg("column2d/" + b + "/energy", [](benchmark::State& st) { pair<Soil<Exec, 2>, Soil<Exec, 2>>(st, EnergyOn{}); },
      kSteps2);
  reg("column3d/" + b + "/energy", [](benchmark::State& st) { pair<Soil<Exec, 3>, Soil<Exec, 3>>(st, EnergyOn{}); },
      kSteps3);
  // Neighbour lists (ratio 1) against the cell sweep without them.
  const auto none = [](auto&) {};
  reg("column2d/" + b + "/cells", [=](benchmark::State& st) { pair<Soil<Exec, 2>, Cells<Exec, 2>>(st, none); }, kSteps2);
  reg("column3d/" + b + "/cells", [=](benchmark::State& st) { pair<Soil<Exec, 3>, Cells<Exec, 3>>(st, none); }, kSteps3);
}
}  // namespace

int main(int argc, char** argv) {
  int threads = 2;
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], "--threads=", 10) == 0) {
      threads = std::atoi(argv[i] + 10);
      for (int j = i; j + 1 < argc; ++j) argv[j] = argv[j + 1];
      --argc;
      break;
    }
  if (threads < 1) {
    std::fprintf(stderr, "sphdem_cost_bench: --threads must be >= 1, got %d\n", threads);
    return 1;
  }
  bool ok = check_identical<exec::Serial>("Serial");
  register_all<exec::Serial>("serial");
#if defined(SPHDEM_HAVE_TBB)
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  ok = check_identical<exec::Tbb>("Tbb") && ok;
  register_all<exec::Tbb>("tbb" + std::to_string(threads));
#endif
  if (!ok) return 2;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
