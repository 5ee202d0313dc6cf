// GPU benchmark of the soil step (issue 14, part 3): the 3D Bui column collapse (set 1
// material, free-slip side walls) on exec::Cuda at given soil particle counts. Per size:
// soil particle-steps/s, ms per step and bytes per particle (device memory in use after the
// warm-up, from cudaMemGetInfo, less what was in use before the solver was made); then as many
// steps again with soil::StageTimer (the card synchronised at each stage boundary): ms per
// step of each stage, and that timed run's total (a little above the untimed ms/step). And the
// solver's arrays by name (analysis::soil_storage: capacity x element size), bytes per soil
// particle, against the device memory in use (the rest: Thrust's temporaries, the context).
//   SWEEP=lists|cells|lean|both|all BACKEND=cuda|cuda-async|both sphdem_gpu_collapse [steps=50] [millions ...=0.1 1 4 16]
// SWEEP (default lists): stored neighbour lists, soil::option::CellSweep (no lists: the sweeps
// walk the cell grid; same pairs, same order), lean (CellSweep and soil::option::RecordOnTheFly:
// no lists, no stored records), both (lists and cells) or all three, one after the other per size.
// BACKEND (default cuda): exec::Cuda (the host waits after each launch), exec::CudaAsync (no
// wait; reductions' temporaries reused), or both; it picks the lists' runs (cells: exec::Cuda).
// Built as sphdem_gpu_collapse (double) and sphdem_gpu_collapse_float (SPHDEM_BENCH_FLOAT).
#include <cuda_runtime.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "sphdem/analysis/memory.hpp"
#include "sphdem/exec/cuda.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/soil.hpp"

using namespace sphdem;
#if defined(SPHDEM_BENCH_FLOAT)
using Real = float;
static const char* kScalar = "float";
#else
using Real = double;
static const char* kScalar = "double";
#endif

static double used_bytes() {
  std::size_t free_b = 0, total_b = 0;
  cudaDeviceSynchronize();
  cudaMemGetInfo(&free_b, &total_b);
  return static_cast<double>(total_b - free_b);
}

template <class Exec, class... Opt>
static void run(double millions, int steps) {
  using S = soil::SoilSolver<kernel::WendlandC2<3, Real>, soil::DruckerPrager<>, Exec, Real, 3, Opt...>;
  static const std::string label =
      std::string(!S::stores_records ? "lean" : S::has_cell_sweep ? "cells" : "lists") + "/" + Exec::name;
  const char* kSweep = label.c_str();
  // Soil count = (0.2 / dx)(0.1 / dx)(0.05 / dx) = 1e-3 / dx^3.
  const double dx = std::cbrt(1e-3 / (millions * 1e6));
  const double mem0 = used_bytes();
  const auto t_build = std::chrono::steady_clock::now();
  typename S::Params p;
  p.material.young = Real(0.84e6);
  p.material.poisson = Real(0.3);
  p.material.friction_deg = Real(19.8);
  p.material.cohesion = 0;
  p.density = 2650;
  p.dx = static_cast<Real>(dx);
  S s(p);
  soil::ColumnGeometry<Real> g;
  g.dx = static_cast<Real>(dx);
  g.depth = Real(0.05);
  g.floor_length = Real(0.6);
  const auto x0 = soil::build_column(s, g);
  soil::set_geostatic_stress(s, [](const typename S::Point&) { return Real(0.1); }, soil::k0_elastic(Real(0.3)));
  for (int k = 0; k < 3; ++k) s.step(s.stable_dt());  // warm-up: lists built, every buffer allocated
  const double mem = used_bytes() - mem0;
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_build).count();
  const auto t0 = std::chrono::steady_clock::now();
  // The stable step shrinks as the column starts to move: take it afresh, as the drivers do.
  for (int k = 0; k < steps; ++k) s.step(s.stable_dt());
  cudaDeviceSynchronize();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double ns = static_cast<double>(x0.size()), na = static_cast<double>(s.size());
  const long rebuilds0 = s.rebuilds();
  std::printf("%-6s %s soil %9.0f  all %9.0f  dx %.3g mm  %5.2f ms/step  %.3g soil particle-steps/s  %.3g all  "
              "%.0f bytes/particle (%.0f per soil)  setup %.1f s\n",
              kScalar, kSweep, ns, na, dx * 1e3, 1e3 * wall / steps, steps * ns / wall, steps * na / wall, mem / na, mem / ns,
              build_s);
  const auto st = analysis::soil_storage(s);
  std::printf("%-6s %s soil %9.0f  arrays, B per soil particle:", kScalar, kSweep, ns);
  for (const auto& f : st.fields)
    if (f.bytes > 0) std::printf("  %s %.1f", f.name.c_str() + 5, double(f.bytes) / ns);  // less "soil."
  std::printf("  | counted %.0f of %.0f in use; %.1f list entries per particle\n", double(st.total()) / ns, mem / ns,
              double(s.neighbor_list().total()) / na);
  // The split by stage: the same number of steps again, each stage waited for.
  auto timer = soil::make_stage_timer([] { cudaDeviceSynchronize(); });
  for (int k = 0; k < steps; ++k) s.step(s.stable_dt(), [](S&) {}, typename S::NoGradientTerm{}, timer);
  const double per = 1e3 / static_cast<double>(timer.steps());
  std::printf("%-6s %s soil %9.0f  by stage, ms/step over %ld timed steps (%ld list builds):", kScalar, kSweep, ns,
              timer.steps(), s.rebuilds() - rebuilds0);
  for (int st = 0; st < soil::kStageCount; ++st) {
    const auto stage = static_cast<soil::Stage>(st);
    if (timer.seconds(stage) > 0) std::printf("  %s %.3f", soil::stage_name(stage), per * timer.seconds(stage));
  }
  std::printf("  | total %.2f\n", per * timer.total_seconds());
  std::fflush(stdout);
}

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 50;
  std::vector<double> sizes;
  for (int a = 2; a < argc; ++a) sizes.push_back(std::atof(argv[a]));
  if (sizes.empty()) sizes = {0.1, 1, 4, 16};
  cudaDeviceProp prop{};
  cudaGetDeviceProperties(&prop, 0);
  std::printf("device %s, %.1f GiB; %d timed steps per size\n", prop.name, prop.totalGlobalMem / 1073741824.0, steps);
  const char* env = std::getenv("SWEEP");
  const std::string sweep = env ? env : "lists";
  if (sweep != "lists" && sweep != "cells" && sweep != "lean" && sweep != "both" && sweep != "all") {
    std::fprintf(stderr, "SWEEP must be lists, cells, lean, both or all, got '%s'\n", sweep.c_str());
    return 2;
  }
  const char* benv = std::getenv("BACKEND");
  const std::string backend = benv ? benv : "cuda";
  if (backend != "cuda" && backend != "cuda-async" && backend != "both") {
    std::fprintf(stderr, "BACKEND must be cuda, cuda-async or both, got '%s'\n", backend.c_str());
    return 2;
  }
  const bool sync = backend != "cuda-async", async = backend != "cuda";
  int failed = 0;
  // A size that fails one way (16 M overflows the lists' 32-bit offsets) still runs the other.
  auto attempt = [&](const char* name, double m, auto&& fn) {
    try {
      fn();
    } catch (const std::exception& e) {
      std::printf("%s %s: %.3g M soil particles failed: %s\n", kScalar, name, m, e.what());
      std::fflush(stdout);
      ++failed;
    }
  };
  for (double m : sizes) {
    const bool lists = sweep == "lists" || sweep == "both" || sweep == "all";
    const bool cells = sweep == "cells" || sweep == "both" || sweep == "all";
    const bool lean = sweep == "lean" || sweep == "all";
    if (lists && sync) attempt("lists/cuda", m, [&] { run<exec::Cuda>(m, steps); });
    if (lists && async) attempt("lists/cuda-async", m, [&] { run<exec::CudaAsync>(m, steps); });
    // The cell sweep and the lean layout on exec::Cuda only: four solver types, not six, keep
    // CI's nvcc time down.
    if (cells) attempt("cells/cuda", m, [&] { run<exec::Cuda, soil::option::CellSweep>(m, steps); });
    if (lean)
      attempt("lean/cuda", m,
              [&] { run<exec::Cuda, soil::option::CellSweep, soil::option::RecordOnTheFly>(m, steps); });
  }
  return failed > 0 ? 1 : 0;
}
