// A user's program: a kernel, a backend, a grid and one SPH sum from the installed package;
// then a soil solver with a constitutive model of its own (tresca_model.hpp).
#include <sphdem/exec/tbb.hpp>
#include <sphdem/soil.hpp>
#include <sphdem/sphdem.hpp>

#include <cmath>
#include <cstdio>

#include "tresca_model.hpp"

namespace {
int density_demo() {
  using Kernel = sphdem::kernel::WendlandC2<3, double>;
  using Exec = sphdem::exec::Tbb;
  const double dx = 0.01, h = 1.3 * dx;
  Exec::vector<sphdem::Vec<double, 3>> x;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k) x.emplace_back(i * dx, j * dx, k * dx);
  Exec::vector<double> m(x.size(), 1000.0 * dx * dx * dx), rho;
  sphdem::neighbor::CellGrid<Exec, double, 3> grid;
  grid.build(x, Kernel::support * h);
  sphdem::sph::density_summation<Kernel, Exec, double, 3>(x, m, h, grid.view(), rho);
  const double centre = rho[(5 * 10 + 5) * 10 + 5];
  std::printf("downstream: rho at the centre = %.2f kg/m3 (backend %s)\n", centre, Exec::name);
  return (centre > 950 && centre < 1050) ? 0 : 1;
}

/// A small clay column slumping for 50 steps with the user's model: finite, inside s_u.
int model_demo() {
  using namespace sphdem;
  static_assert(soil::is_constitutive_model<user::UndrainedClay, double>);
  using S = soil::SoilSolver<kernel::WendlandC2<2, double>, user::UndrainedClay, exec::Tbb, double, 2>;
  S::Params p;
  p.material.young = 2e6;
  p.material.poisson = 0.3;
  p.material.shear_strength = 500;
  p.density = 1800;
  p.dx = 0.01;
  S s(p);
  soil::ColumnGeometry<double> g;
  g.width = 0.1;
  g.height = 0.1;
  g.dx = 0.01;
  g.floor_length = 0.3;
  soil::build_column(s, g);
  for (int k = 0; k < 50; ++k) s.step(s.stable_dt());
  const auto sig = exec::Tbb::to_host(s.stress());
  const auto kind = exec::Tbb::to_host(s.kind());
  double qmax = 0;
  for (std::size_t i = 0; i < sig.size(); ++i)
    if (kind[i] == soil::kSoil) qmax = std::fmax(qmax, std::sqrt(soil::second_invariant_dev(sig[i])));
  std::printf("downstream: user model %s, %d soil particles, %ld steps, max sqrt(J2) = %.1f Pa (s_u 500)\n",
              user::UndrainedClay::name, static_cast<int>(s.soil_count()), s.steps(), qmax);
  return (std::isfinite(qmax) && qmax > 0 && qmax <= 500 * (1 + 1e-9)) ? 0 : 1;
}
}  // namespace

int main() { return density_demo() | model_demo(); }
