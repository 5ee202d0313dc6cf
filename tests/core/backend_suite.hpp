#pragma once
// Backend-generic checks, instantiated once per backend (Serial, Tbb,
// Thrust-on-TBB, Cuda) so every backend runs the same assertions.
#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "sphdem/kernel/kernels.hpp"
#include "sphdem/neighbor/cell_grid.hpp"
#include "sphdem/sph/density_summation.hpp"

namespace suite {

using sphdem::Index;
template <class Real, int Dim>
using Point = sphdem::Vec<Real, Dim>;

template <class Real, int Dim>
std::vector<Point<Real, Dim>> random_cloud(int n, Real extent, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, static_cast<double>(extent));
  std::vector<Point<Real, Dim>> pts(n);
  for (auto& p : pts)
    for (int d = 0; d < Dim; ++d) p[d] = static_cast<Real>(u(rng));
  return pts;
}

/// Neighbor sets from the grid, as sorted id lists per particle, on the host.
template <class Exec, class Real, int Dim>
std::vector<std::vector<Index>> grid_neighbors(const std::vector<Point<Real, Dim>>& host, Real radius) {
  using Grid = sphdem::neighbor::CellGrid<Exec, Real, Dim>;
  typename Exec::template vector<Point<Real, Dim>> x;
  Exec::from_host(x, host);
  Grid grid;
  grid.build(x, radius);
  const auto view = grid.view();
  const int n = static_cast<int>(host.size());
  // Count, then fill, so the device writes into flat arrays.
  typename Exec::template vector<Index> count(n);
  Index* pc = Exec::ptr(count);
  const Point<Real, Dim>* px = Exec::ptr(x);
  const Real r2 = radius * radius;
  Exec::for_each(n, SPHDEM_LAMBDA(int i) {
    Index c = 0;
    view.for_each_candidate(px[i], [&](Index j) {
      if ((px[i] - px[j]).squaredNorm() <= r2) ++c;
    });
    pc[i] = c;
  });
  typename Exec::template vector<Index> offset;
  Exec::exclusive_scan(count, offset, Index(0));
  const auto hoff = Exec::to_host(offset);
  const auto hcount = Exec::to_host(count);
  const Index total = n ? hoff.back() + hcount.back() : 0;
  typename Exec::template vector<Index> flat(total);
  Index* pf = Exec::ptr(flat);
  const Index* po = Exec::ptr(offset);
  Exec::for_each(n, SPHDEM_LAMBDA(int i) {
    Index k = po[i];
    view.for_each_candidate(px[i], [&](Index j) {
      if ((px[i] - px[j]).squaredNorm() <= r2) pf[k++] = j;
    });
  });
  const auto hflat = Exec::to_host(flat);
  std::vector<std::vector<Index>> out(n);
  for (int i = 0; i < n; ++i) {
    out[i].assign(hflat.begin() + hoff[i], hflat.begin() + hoff[i] + hcount[i]);
    std::sort(out[i].begin(), out[i].end());
  }
  return out;
}

template <class Real, int Dim>
std::vector<std::vector<Index>> brute_neighbors(const std::vector<Point<Real, Dim>>& pts, Real radius) {
  const int n = static_cast<int>(pts.size());
  std::vector<std::vector<Index>> out(n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if ((pts[i] - pts[j]).squaredNorm() <= radius * radius) out[i].push_back(j);
  return out;
}

template <class Exec, class Real, int Dim>
void check_grid_equals_brute_force() {
  const Real radius = Real(0.1);
  SUBCASE("random cloud") {
    const auto pts = random_cloud<Real, Dim>(Dim == 2 ? 2000 : 3000, Real(1), 7);
    CHECK(grid_neighbors<Exec, Real, Dim>(pts, radius) == brute_neighbors<Real, Dim>(pts, radius));
  }
  SUBCASE("empty and single") {
    CHECK(grid_neighbors<Exec, Real, Dim>({}, radius).empty());
    const std::vector<Point<Real, Dim>> one(1, Point<Real, Dim>::Constant(Real(0.3)));
    const auto nb = grid_neighbors<Exec, Real, Dim>(one, radius);
    REQUIRE(nb.size() == 1);
    CHECK(nb[0] == std::vector<Index>{0});
  }
  SUBCASE("particles on cell faces and coincident") {
    // A lattice at exactly the cell size puts every particle on a cell face
    // and every neighbor pair at exactly the radius.
    std::vector<Point<Real, Dim>> pts;
    const int m = Dim == 2 ? 12 : 6;
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < m; ++b)
        for (int c = 0; c < (Dim == 3 ? m : 1); ++c) {
          Point<Real, Dim> p;
          p[0] = Real(a) * Real(0.125);
          p[1] = Real(b) * Real(0.125);
          if constexpr (Dim == 3) p[2] = Real(c) * Real(0.125);
          pts.push_back(p);
          if ((a + b + c) % 5 == 0) pts.push_back(p);  // coincident twin
        }
    const Real r = Real(0.125);
    CHECK(grid_neighbors<Exec, Real, Dim>(pts, r) == brute_neighbors<Real, Dim>(pts, r));
  }
  SUBCASE("domain spanning 1e5 support radii") {
    auto pts = random_cloud<Real, Dim>(1500, Real(1e5) * radius, 11);
    // Clusters so that some pairs are neighbors despite the huge domain.
    const auto near = random_cloud<Real, Dim>(500, radius * Real(3), 12);
    for (std::size_t k = 0; k < near.size(); ++k) pts.push_back(pts[k % 10] + near[k]);
    CHECK(grid_neighbors<Exec, Real, Dim>(pts, radius) == brute_neighbors<Real, Dim>(pts, radius));
  }
}

/// Density summation on a jittered lattice, returned on the host.
template <class Exec, class Kernel, class Real, int Dim>
std::vector<Real> sample_density(int per_side, unsigned seed, double h_over_dx = 1.3, double jitter_fraction = 0.1) {
  const Real dx = Real(0.01), h = Real(h_over_dx) * dx;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-jitter_fraction, jitter_fraction);
  std::vector<Point<Real, Dim>> host;
  const int nz = Dim == 3 ? per_side : 1;
  for (int a = 0; a < per_side; ++a)
    for (int b = 0; b < per_side; ++b)
      for (int c = 0; c < nz; ++c) {
        Point<Real, Dim> p;
        p[0] = (Real(a) + Real(jitter(rng))) * dx;
        p[1] = (Real(b) + Real(jitter(rng))) * dx;
        if constexpr (Dim == 3) p[2] = (Real(c) + Real(jitter(rng))) * dx;
        host.push_back(p);
      }
  const Real vol = Dim == 2 ? dx * dx : dx * dx * dx;
  typename Exec::template vector<Point<Real, Dim>> x;
  Exec::from_host(x, host);
  typename Exec::template vector<Real> m(host.size());
  Exec::fill(m, Real(1000) * vol);
  typename Exec::template vector<Real> rho;
  sphdem::neighbor::CellGrid<Exec, Real, Dim> grid;
  grid.build(x, Kernel::support * h);
  sphdem::sph::density_summation<Kernel, Exec, Real, Dim>(x, m, h, grid.view(), rho);
  return Exec::to_host(rho);
}

}  // namespace suite
