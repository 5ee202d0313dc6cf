#pragma once
/// \file
/// \brief Density by kernel summation, rho_i = sum_j m_j W(r_ij, h): the sample
/// neighbor sweep used to compare backends and to benchmark the grid.
#include <cmath>
#include <stdexcept>
#include <string>

#include "sphdem/core/types.hpp"
#include "sphdem/neighbor/cell_grid.hpp"

namespace sphdem::sph {

/// \tparam Kernel a kernel policy (sphdem/kernel/kernels.hpp).
/// `grid` must have been built from `x`. The loop runs in the grid's cell order
/// (neighboring threads share candidate cells) and reads candidate positions
/// and masses in that order (contiguous); results land at the original ids.
template <class Kernel, class Exec, class Real, int Dim>
void density_summation(const typename Exec::template vector<Vec<Real, Dim>>& x,
                       const typename Exec::template vector<Real>& mass, Real h,
                       const neighbor::CellGridView<Real, Dim>& grid, typename Exec::template vector<Real>& rho) {
  if (static_cast<std::size_t>(grid.n) != x.size())
    throw std::invalid_argument("density_summation: the grid holds " + std::to_string(grid.n) +
                                " particles but x holds " + std::to_string(x.size()) + "; rebuild the grid from x");
  const std::size_t n = x.size();
  rho.resize(n);
  // Masses in cell order (one gather per particle instead of one per pair).
  typename Exec::template vector<Real> mass_sorted(n);
  const Real* pm = Exec::ptr(mass);
  Real* pms = Exec::ptr(mass_sorted);
  Real* prho = Exec::ptr(rho);
  Exec::for_each(n, SPHDEM_LAMBDA(int s) { pms[s] = pm[grid.sorted_ids[s]]; });
  const Real support2 = Kernel::support * h * Kernel::support * h;
  Exec::for_each(n, SPHDEM_LAMBDA(int s) {
    const Vec<Real, Dim> xi = grid.sorted_x[s];
    Real sum = 0;
    grid.for_each_candidate_slot(xi, [&](Index k) {
      const Real r2 = (xi - grid.sorted_x[k]).squaredNorm();
      if (r2 < support2) sum += pms[k] * Kernel::value(std::sqrt(r2), h);
    });
    prho[grid.sorted_ids[s]] = sum;
  });
}

}  // namespace sphdem::sph
