#pragma once
/// \file
/// \brief Density by kernel summation, rho_i = sum_j m_j W(r_ij, h): the sample
/// neighbour sweep used to compare backends and to benchmark the grid.
#include <cmath>
#include <stdexcept>
#include <string>

#include "sphdem/core/types.hpp"
#include "sphdem/neighbor/cell_grid.hpp"

namespace sphdem::sph {

/// \tparam Kernel a kernel policy (sphdem/kernel/kernels.hpp).
/// `grid` must have been built from `x`. The loop runs in the grid's cell order
/// (neighbouring threads share candidate cells) and reads candidate positions
/// from the grid's sorted copy; results land at the original particle ids.
template <class Kernel, class Exec, class Real, int Dim>
void density_summation(const typename Exec::template vector<Vec<Real, Dim>>& x,
                       const typename Exec::template vector<Real>& mass, Real h,
                       const neighbor::CellGridView<Real, Dim>& grid, typename Exec::template vector<Real>& rho) {
  if (static_cast<std::size_t>(grid.n) != x.size())
    throw std::invalid_argument("density_summation: the grid holds " + std::to_string(grid.n) +
                                " particles but x holds " + std::to_string(x.size()) + "; rebuild the grid from x");
  rho.resize(x.size());
  const Real* pm = Exec::ptr(mass);
  Real* prho = Exec::ptr(rho);
  const Real support2 = Kernel::support * h * Kernel::support * h;
  Exec::for_each(x.size(), SPHDEM_LAMBDA(int s) {
    const Index i = grid.sorted_ids[s];
    const Vec<Real, Dim> xi = grid.sorted_x[s];
    Real sum = 0;
    grid.for_each_candidate(xi, [&](Index j, const Vec<Real, Dim>& xj) {
      const Real r2 = (xi - xj).squaredNorm();
      if (r2 < support2) sum += pm[j] * Kernel::value(std::sqrt(r2), h);
    });
    prho[i] = sum;
  });
}

}  // namespace sphdem::sph
