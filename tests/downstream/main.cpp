// A user's program: a kernel, a backend, a grid and one SPH sum from the installed package.
#include <sphdem/exec/tbb.hpp>
#include <sphdem/sphdem.hpp>

#include <cstdio>

int main() {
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
