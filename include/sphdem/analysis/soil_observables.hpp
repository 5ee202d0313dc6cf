#pragma once
/// \file
/// \brief Observables of the soil particles and bodies of a coupled solver: speeds, the
/// front (runout), particles lost through the boundary. They compute and return; nothing is
/// written. `Sim` is a sphdem::Solver (any backend).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <vector>

#include "sphdem/core/macros.hpp"
#include "sphdem/exec/ops.hpp"
#include "sphdem/soil/boundary.hpp"

namespace sphdem::analysis {

/// The `min_count`-th largest of `proj(x)` over the soil particles that `keep(x)`: a front
/// that one stray particle does not set; 0 when none is kept.
template <class P, class Keep, class Proj>
double front(const std::vector<P>& x, const std::vector<int>& kind, Keep&& keep, Proj&& proj, int min_count = 5) {
  std::vector<double> p;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (kind[i] == soil::kSoil && keep(x[i])) p.push_back(proj(x[i]));
  if (p.empty()) return 0;
  const std::size_t k = std::min<std::size_t>(p.size() - 1, static_cast<std::size_t>(min_count - 1));
  std::nth_element(p.begin(), p.begin() + k, p.end(), std::greater<double>());
  return p[k];
}

/// Soil particles below `z_floor` (went through the bedrock: the SPH boundary leaks at
/// coarse resolution).
template <class Sim>
int escaped_count(Sim& sim, double z_floor) {
  using Exec = typename Sim::exec_type;
  auto& s = sim.soil();
  const auto* x = Exec::ptr(s.x());
  const auto* k = Exec::ptr(s.kind());
  return Exec::reduce(s.size(), 0, SPHDEM_LAMBDA(int i) { return k[i] == soil::kSoil && x[i][2] < z_floor ? 1 : 0; },
                      exec::Plus{});
}

/// Largest speed of the free bodies now.
template <class Sim>
double body_max_speed(Sim& sim) {
  double body_max = 0;
  for (const auto& b : sim.dem().bodies_host())
    if (!b.fixed) body_max = std::max(body_max, static_cast<double>(b.v.norm()));
  return body_max;
}

/// Largest speed of the soil particles above `z_floor` and of the free bodies now.
template <class Sim>
double max_speed(Sim& sim, double z_floor = -1e300) {
  using Exec = typename Sim::exec_type;
  auto& s = sim.soil();
  const auto* v = Exec::ptr(s.v());
  const auto* x = Exec::ptr(s.x());
  const auto* k = Exec::ptr(s.kind());
  const double soil_max = Exec::reduce(
      s.size(), 0.0, SPHDEM_LAMBDA(int i) { return k[i] == soil::kSoil && x[i][2] >= z_floor ? v[i].norm() : 0.0; },
      exec::Max{});
  return std::max(soil_max, body_max_speed(sim));
}

/// Front of the soil along +x: the largest x reached by at least `min_count` soil
/// particles above `z_floor`.
template <class Sim>
double soil_front_x(Sim& sim, double z_floor = -1e300, int min_count = 5) {
  using Exec = typename Sim::exec_type;
  const auto x = Exec::to_host(sim.soil().x());
  const auto kind = Exec::to_host(sim.soil().kind());
  using P = typename decltype(x)::value_type;
  return front(x, kind, [&](const P& p) { return p[2] >= z_floor; }, [](const P& p) { return p[0]; }, min_count);
}

/// The q-quantile (0..1) of the soil particles' speed above `z_floor`: a speed that a
/// few splashing particles do not set (max_speed does).
template <class Sim>
double soil_speed_quantile(Sim& sim, double q, double z_floor = -1e300) {
  using Exec = typename Sim::exec_type;
  auto& s = sim.soil();
  const auto x = Exec::to_host(s.x());
  const auto v = Exec::to_host(s.v());
  const auto kind = Exec::to_host(s.kind());
  std::vector<double> speeds;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (kind[i] == soil::kSoil && x[i][2] >= z_floor) speeds.push_back(v[i].norm());
  if (speeds.empty()) return 0;
  const auto k = static_cast<std::size_t>(std::min<double>(speeds.size() - 1, std::floor(q * speeds.size())));
  std::nth_element(speeds.begin(), speeds.begin() + k, speeds.end());
  return speeds[k];
}

/// Lowest z of the fixed boundary particles: soil below it has left the domain.
template <class Sim>
double bedrock_floor(Sim& sim) {
  using Exec = typename Sim::exec_type;
  auto& s = sim.soil();
  const auto* x = Exec::ptr(s.x());
  const auto* k = Exec::ptr(s.kind());
  return Exec::reduce(s.size(), 1e300, SPHDEM_LAMBDA(int i) { return k[i] != soil::kSoil ? x[i][2] : 1e300; }, exec::Min{});
}

}  // namespace sphdem::analysis
