// 3D column collapse (Bui 2008 geometry, set 1 material, free-slip side walls)
// on exec::Cuda and exec::Serial; prints both runouts and fails (exit 1) when
// they differ by more than 1 % (issue 3). Built with nvcc in CI, run on the GPU
// machine: sphdem_soil_cuda_collapse [dx=0.01] [t_end=0.5] [compare=1] [gradient_correction=0] [mode=0]
// mode 1: instead, the run on exec::Cuda with neighbour lists against the one with
// soil::option::CellSweep (same pairs, same order); mode 2: exec::Cuda against exec::CudaAsync
// (same kernels, no wait after each); mode 3: exec::Cuda against the lean layout
// (soil::option::RecordOnTheFly with CellSweep: no stored records, no lists; the same sums):
// fails when a position differs by more than 1e-12 m.
#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "sphdem/exec/cuda.hpp"
#include "sphdem/exec/serial.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/soil.hpp"

using namespace sphdem;

template <class Exec, class... Options>
double run(double dx, double t_end, long& steps, double& wall, int& n_soil, int& n_all,
           std::vector<Vec<double, 3>>* positions = nullptr) {
  using S = soil::SoilSolver<kernel::WendlandC2<3, double>, soil::DruckerPrager<>, Exec, double, 3, Options...>;
  typename S::Params p;
  p.material.young = 0.84e6;
  p.material.poisson = 0.3;
  p.material.friction_deg = 19.8;
  p.material.cohesion = 0;
  p.density = 2650;
  p.dx = dx;
  S s(p);
  soil::ColumnGeometry<double> g;
  g.dx = dx;
  g.depth = 0.05;
  g.floor_length = 0.6;
  const auto x0 = soil::build_column(s, g);
  soil::set_geostatic_stress(s, [](const typename S::Point&) { return 0.1; }, soil::k0_elastic(0.3));
  const auto t0 = std::chrono::steady_clock::now();
  while (s.time() < t_end) s.step(s.stable_dt());
  wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  auto x = Exec::to_host(s.x());
  if (positions) positions->assign(x.begin(), x.end());
  x.resize(x0.size());
  steps = s.steps();
  n_soil = static_cast<int>(x0.size());
  n_all = static_cast<int>(s.size());
  return soil::ColumnObservables<double, 3>::measure(x, dx).runout;
}

int main(int argc, char** argv) {
  const double dx = argc > 1 ? std::atof(argv[1]) : 0.01;
  const double t_end = argc > 2 ? std::atof(argv[2]) : 0.5;
  const bool compare = argc > 3 ? std::atoi(argv[3]) != 0 : true;
  const bool gc = argc > 4 && std::atoi(argv[4]) != 0;
  using GC = soil::option::GradientCorrection;
  long steps = 0;
  double wall = 0;
  int ns = 0, na = 0;
  const int mode = argc > 5 ? std::atoi(argv[5]) : 0;
  if (mode == 1 || mode == 2 || mode == 3) {
    // 1: lists against the cell sweep; 2: exec::Cuda against exec::CudaAsync (same kernels);
    // 3: stored records and lists against neither.
    std::vector<Vec<double, 3>> xa, xb;
    const double ra = run<exec::Cuda>(dx, t_end, steps, wall, ns, na, &xa);
    std::printf("cuda: runout %.5f m  steps %ld  wall %.2f s  %d particles\n", ra, steps, wall, na);
    using Cells = soil::option::CellSweep;
    using Fly = soil::option::RecordOnTheFly;
    const double rb = mode == 1   ? run<exec::Cuda, Cells>(dx, t_end, steps, wall, ns, na, &xb)
                      : mode == 2 ? run<exec::CudaAsync>(dx, t_end, steps, wall, ns, na, &xb)
                                  : run<exec::Cuda, Fly, Cells>(dx, t_end, steps, wall, ns, na, &xb);
    const char* what[] = {"", "cuda, cell sweep", "cuda-async", "cuda, records on the fly + cell sweep"};
    const char* pair[] = {"", "lists vs cell sweep", "cuda vs cuda-async", "stored vs on-the-fly records"};
    std::printf("%s: runout %.5f m  steps %ld  wall %.2f s\n", what[mode], rb, steps, wall);
    double worst = xa.size() == xb.size() ? 0 : 1e300;
    long differ = 0;
    for (std::size_t i = 0; i < xa.size() && i < xb.size(); ++i) {
      const double d = (xa[i] - xb[i]).norm();
      worst = std::max(worst, d);
      differ += d > 0;
    }
    std::printf("%s: %ld positions differ, largest %.3g m (target <= 1e-12): %s\n", pair[mode], differ, worst,
                worst <= 1e-12 ? "PASS" : "FAIL");
    return worst <= 1e-12 ? 0 : 1;
  }
  if (gc) std::printf("option::GradientCorrection on\n");
  const double rc = gc ? run<exec::Cuda, GC>(dx, t_end, steps, wall, ns, na) : run<exec::Cuda>(dx, t_end, steps, wall, ns, na);
  std::printf("cuda:   runout %.5f m  steps %ld  wall %.2f s  %d soil / %d particles  %.3g soil particle-steps/s\n", rc,
              steps, wall, ns, na, steps * double(ns) / wall);
  if (!compare) return 0;
  const double rs = gc ? run<exec::Serial, GC>(dx, t_end, steps, wall, ns, na) : run<exec::Serial>(dx, t_end, steps, wall, ns, na);
  std::printf("serial: runout %.5f m  steps %ld  wall %.2f s  %.3g soil particle-steps/s\n", rs, steps, wall,
              steps * double(ns) / wall);
  const double rel = std::abs(rc - rs) / rs;
  std::printf("relative runout difference %.3g (target <= 0.01): %s\n", rel, rel <= 0.01 ? "PASS" : "FAIL");
  return rel <= 0.01 ? 0 : 1;
}
