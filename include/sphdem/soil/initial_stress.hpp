#pragma once
/// \file
/// \brief Initial stress: geostatic K0 state and a damped gravity-loading phase.
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "sphdem/soil/boundary.hpp"
#include "sphdem/soil/stress.hpp"

namespace sphdem::soil {

/// Elastic earth pressure at rest for a laterally confined column, K0 = nu / (1 - nu).
template <class Real>
Real k0_elastic(Real poisson) { return poisson / (Real(1) - poisson); }

/// Jaky's K0 = 1 - sin(phi) (normally consolidated soil), phi in degrees.
template <class Real>
Real k0_jaky(Real friction_deg) { return Real(1) - std::sin(friction_deg * Real(3.14159265358979323846) / Real(180)); }

/// \brief Sets the geostatic stress of every soil particle: vertical (last axis)
/// sigma_v = -rho0 |g| (surface(x) - z), horizontal k0 sigma_v, no shear
/// (tension positive). `surface(x)` is the ground height above the particle's
/// horizontal position (host callable taking the particle position).
template <class Solver, class Surface>
void set_geostatic_stress(Solver& s, Surface&& surface, typename Solver::real_type k0) {
  using Real = typename Solver::real_type;
  using Exec = typename Solver::exec_type;
  constexpr int Dim = Solver::dim;
  if (!(k0 >= Real(0))) throw std::invalid_argument("set_geostatic_stress: k0 must be >= 0, got " + std::to_string(k0));
  Real g2 = 0;
  for (int d = 0; d < Dim; ++d) g2 += s.params().gravity[d] * s.params().gravity[d];
  const Real gm = std::sqrt(g2);
  const auto x = Exec::to_host(s.x());
  const auto kind = Exec::to_host(s.kind());
  auto st = Exec::to_host(s.stress());
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (kind[i] != kSoil) continue;
    const Real depth = static_cast<Real>(surface(x[i])) - x[i][Dim - 1];
    const Real sv = -s.params().density * gm * (depth > Real(0) ? depth : Real(0));
    st[i] = Stress<Real>::Zero();
    for (int d = 0; d < 3; ++d) st[i](d, d) = k0 * sv;
    st[i](Dim - 1, Dim - 1) = sv;
  }
  Exec::from_host(s.stress(), st);
}

/// \brief Damped gravity loading (Feng et al. 2021): runs the solver for
/// `duration` seconds of pseudo-time at its stable step with velocity damping
/// xi sqrt(E / (rho0 h^2)), then zeroes velocities, restores the damping and
/// resets the clock, so a dynamic run starts from equilibrium. Returns the steps taken.
template <class Solver>
long gravity_load(Solver& s, typename Solver::real_type duration, typename Solver::real_type xi) {
  using Real = typename Solver::real_type;
  using Exec = typename Solver::exec_type;
  if (!(duration >= Real(0))) throw std::invalid_argument("gravity_load: duration must be >= 0");
  if (!(xi > Real(0))) throw std::invalid_argument("gravity_load: damping xi must be > 0, got " + std::to_string(xi));
  const Real keep = s.params().damping;
  const Real t0 = s.time();
  s.params().damping = xi;
  long n = 0;
  while (s.time() - t0 < duration) {
    s.step(s.stable_dt());
    ++n;
  }
  s.params().damping = keep;
  Exec::fill(s.v(), typename Solver::Point(Solver::Point::Zero()));
  s.invalidate_grid();  // ghost velocities of the walls follow the zeroed soil
  s.set_time(Real(0));
  return n;
}

}  // namespace sphdem::soil
