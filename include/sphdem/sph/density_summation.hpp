#pragma once
/// \file
/// \brief Density by kernel summation, rho_i = sum_j m_j W(r_ij, h): the sample
/// neighbour sweep used to compare backends and to benchmark the grid.
#include "sphdem/core/types.hpp"
#include "sphdem/neighbor/cell_grid.hpp"

namespace sphdem::sph {

/// \tparam Kernel a kernel policy (sphdem/kernel/kernels.hpp).
template <class Kernel, class Exec, class Real, int Dim>
void density_summation(const typename Exec::template vector<Vec<Real, Dim>>& x,
                       const typename Exec::template vector<Real>& mass, Real h,
                       const neighbor::CellGridView<Real, Dim>& grid, typename Exec::template vector<Real>& rho) {
  rho.resize(x.size());
  const Vec<Real, Dim>* px = Exec::ptr(x);
  const Real* pm = Exec::ptr(mass);
  Real* prho = Exec::ptr(rho);
  const Real support = Kernel::support * h;
  Exec::for_each(x.size(), SPHDEM_LAMBDA(int i) {
    const Vec<Real, Dim> xi = px[i];
    Real sum = 0;
    grid.for_each_candidate(xi, [&](Index j) {
      const Real r = (xi - px[j]).norm();
      if (r < support) sum += pm[j] * Kernel::value(r, h);
    });
    prho[i] = sum;
  });
}

}  // namespace sphdem::sph
