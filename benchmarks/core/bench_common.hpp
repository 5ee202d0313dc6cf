#pragma once
// Shared set-up of the core micro-benchmarks (host code only, also used by the
// CUDA benchmark): a jittered cubic lattice with ~60 neighbours inside 2h.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "sphdem/core/types.hpp"

namespace bench {

/// h / dx for ~60 neighbours inside 2h = 2.4 dx, self included: 57 on the exact
/// lattice (shells up to sqrt(5) dx); the jitter moves some of the 24 at
/// sqrt(6) dx = 2.45 dx inside. The benchmarks print the measured mean.
constexpr double h_over_dx = 1.2;
constexpr double dx = 0.01;

/// Particles of a cubic lattice of side round(cbrt(n)), jittered by +-5 % dx.
/// With `shuffled`, particle ids are a random permutation of the lattice order:
/// the layout of a flow that has mixed since its ids were assigned (the worst
/// case for memory locality); without, ids follow the lattice (a fresh scene).
template <class Real>
std::vector<sphdem::Vec<Real, 3>> lattice(std::int64_t n_target, bool shuffled, unsigned seed = 1) {
  const int side = static_cast<int>(std::lround(std::cbrt(static_cast<double>(n_target))));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  std::vector<sphdem::Vec<Real, 3>> x;
  x.reserve(static_cast<std::size_t>(side) * side * side);
  for (int a = 0; a < side; ++a)
    for (int b = 0; b < side; ++b)
      for (int c = 0; c < side; ++c)
        x.emplace_back(static_cast<Real>((a + jitter(rng)) * dx), static_cast<Real>((b + jitter(rng)) * dx),
                       static_cast<Real>((c + jitter(rng)) * dx));
  if (shuffled) std::shuffle(x.begin(), x.end(), rng);
  return x;
}

}  // namespace bench
