#pragma once
/// \file
/// \brief The one pair sweep of the particle methods: loop, cut-off, W and grad W, cell order.
///
/// A pass is a small functor `pass(i, pairs)` run for every particle i on a backend; it asks
/// `pairs.for_each(i, x_i, f)` for its neighbors and gets each pair inside the support as a
/// PairGeometry (x_ij, r, W, grad_i W); `pairs.template for_each<false>` leaves W out for a
/// pass that reads only grad W. Sources: a neighbor list (ListPairs), the grid the lists
/// come from without the lists (CellPairs), or a cell grid of another set (GridPairs). The
/// physics lives in the terms (sph/terms/), never in the loop.
#include <cmath>
#include <limits>
#include <type_traits>

#include "sphdem/core/macros.hpp"
#include "sphdem/core/types.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/neighbor/cell_grid.hpp"

namespace sphdem::neighbor {

/// One pair (i, j) inside the support: x_ij = x_i - x_j, grad_i W_ij = x_ij grad_factor.
template <class Real, int Dim>
struct PairGeometry {
  Index j;
  Vec<Real, Dim> xij;
  Real r2, r;
  Real w;              ///< W(r, h)
  Real fw;             ///< grad_factor (dW/dr) / r
  Vec<Real, Dim> gw;   ///< grad_i W_ij
};

namespace detail {
/// The pair geometry of x_ij with r2 = |x_ij|^2 < support^2. Without `WithValue` W is left
/// NaN, so a term that reads it anyway shows at once: g++ does not drop W's arithmetic from a
/// sweep that never reads it (callgrind: 12 % of the 2D soil step's instructions).
template <bool WithValue, class KernelAt, class Real, int Dim>
SPHDEM_INLINE PairGeometry<Real, Dim> pair_geometry(Index j, const Vec<Real, Dim>& xij, Real r2, const KernelAt& k) {
  PairGeometry<Real, Dim> p;
  p.j = j;
  p.xij = xij;
  p.r2 = r2;
  p.r = std::sqrt(r2);
  p.w = WithValue ? k.value(p.r) : std::numeric_limits<Real>::quiet_NaN();
  p.fw = k.grad_factor(p.r);
  p.gw = xij * p.fw;
  return p;
}

/// f(j) for every candidate j of particle i that a neighbour list of radius^2 r2max keeps:
/// j != i, `accept(i, j)`, and the grid's positions (those it was built on, xi among them)
/// closer than the radius. The one test of NeighborList::build and CellPairs, so both keep
/// the same pairs in the grid's order.
template <class Real, int Dim, class Accept, class F>
SPHDEM_INLINE void listed_candidates(const CellGridView<Real, Dim>& grid, Index i, const Vec<Real, Dim>& xi,
                                     Real r2max, const Accept& accept, F&& f) {
  grid.for_each_candidate(xi, [&](Index j, const Vec<Real, Dim>& xj) {
    if (j == i || !accept(i, j)) return;
    if ((xi - xj).squaredNorm() < r2max) f(j);
  });
}
}  // namespace detail

/// Compressed neighbor lists: particle i's neighbors are index[offset[i] .. offset[i + 1]).
struct NeighborListView {
  const Index* offset = nullptr;
  const Index* index = nullptr;
};

/// Pairs from a neighbor list (lists built with a skin: the sweep applies the exact cut-off).
template <class Kernel, class Real, int Dim>
struct ListPairs {
  NeighborListView list{};
  const Vec<Real, Dim>* x = nullptr;  ///< positions of the neighbors
  Real h = 0, support2 = 0;

  /// `WithValue = false`: the pairs carry grad W only (W is NaN; kernel_value gives it).
  template <bool WithValue = true, class F>
  SPHDEM_INLINE void for_each(Index i, const Vec<Real, Dim>& xi, F&& f) const {
    const kernel::At<Kernel, Real> kh(h);
    // Locals, not members: f writes through pointers, so members would be reloaded per entry.
    const Index* const index = list.index;
    const Vec<Real, Dim>* const xs = x;
    const Real cut2 = support2;
    const Index end = list.offset[i + 1];
    for (Index k = list.offset[i]; k < end; ++k) {
      const Index j = index[k];
      const Vec<Real, Dim> xij = xi - xs[j];
      const Real r2 = xij.squaredNorm();
      if (r2 >= cut2) continue;
      f(detail::pair_geometry<WithValue>(j, xij, r2, kh));
    }
  }
  SPHDEM_INLINE Real kernel_value(Real r) const { return Kernel::value(r, h); }
};

/// Pairs straight from the cell grid the lists are built from, without stored lists: i's
/// candidates around its build position, kept by NeighborList::build's own test
/// (detail::listed_candidates), in the grid's order, then cut at the support.
/// So the pairs and their order are ListPairs' over lists built on that grid: the same sums.
template <class Kernel, class Real, int Dim, class Accept>
struct CellPairs {
  static constexpr bool walks_grid = true;
  CellGridView<Real, Dim> grid{};
  const Vec<Real, Dim>* x = nullptr;        ///< positions now
  const Vec<Real, Dim>* x_build = nullptr;  ///< positions the grid was built on
  Real h = 0, support2 = 0, radius2 = 0;    ///< radius: the lists' (support (1 + skin))
  Accept accept{};

  template <bool WithValue = true, class F>
  SPHDEM_INLINE void for_each(Index i, const Vec<Real, Dim>& xi, F&& f) const {
    const kernel::At<Kernel, Real> kh(h);
    const Vec<Real, Dim>* const xs = x;
    const Real cut2 = support2;
    detail::listed_candidates(grid, i, x_build[i], radius2, accept, [&](Index j) {
      const Vec<Real, Dim> xij = xi - xs[j];
      const Real r2 = xij.squaredNorm();
      if (r2 >= cut2) return;
      f(detail::pair_geometry<WithValue>(j, xij, r2, kh));
    });
  }
  SPHDEM_INLINE Real kernel_value(Real r) const { return Kernel::value(r, h); }
};

/// Pairs from a cell grid of another particle set (e.g. DEM particles around a soil particle).
/// `Skip(j)` leaves candidates out; coincident points (r = 0) are pairs only when
/// skip_coincident is false (e.g. a Shepard sum, which needs no gradient).
template <class Kernel, class Real, int Dim, class Skip>
struct GridPairs {
  CellGridView<Real, Dim> grid{};
  const Vec<Real, Dim>* x = nullptr;
  Real h = 0, support2 = 0;
  Skip skip{};
  bool skip_coincident = true;

  template <bool WithValue = true, class F>
  SPHDEM_INLINE void for_each(Index, const Vec<Real, Dim>& xi, F&& f) const {
    const kernel::At<Kernel, Real> kh(h);
    grid.for_each_candidate(xi, [&](Index j) {
      if (skip(j)) return;
      const Vec<Real, Dim> xij = xi - x[j];
      const Real r2 = xij.squaredNorm();
      if (r2 >= support2 || (skip_coincident && r2 == Real(0))) return;
      f(detail::pair_geometry<WithValue>(j, xij, r2, kh));
    });
  }
  SPHDEM_INLINE Real kernel_value(Real r) const { return Kernel::value(r, h); }
};

/// Runs `pass(i, pairs)` for every particle on backend Exec, in cell order when `order` (a
/// permutation, e.g. CellGrid::sorted_ids()) is given: neighboring threads then share cells.
/// Each particle's sum runs in its own list order, so the order of particles changes no bit.
template <class Exec, class Pairs, class Pass>
void sweep(Index n, const Index* order, const Pairs& pairs, const Pass& pass) {
  if (n == 0) return;
  Exec::for_each(n, SPHDEM_LAMBDA(int s) {
    const Index i = order ? order[s] : static_cast<Index>(s);
    pass(i, pairs);
  });
}

/// Runs `body(i)` for every particle on backend Exec (a pass without pairs).
template <class Exec, class Body>
void for_each_particle(Index n, const Body& body) {
  if (n == 0) return;
  Exec::for_each(n, SPHDEM_LAMBDA(int i) { body(static_cast<Index>(i)); });
}

}  // namespace sphdem::neighbor
