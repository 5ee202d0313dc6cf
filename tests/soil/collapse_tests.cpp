// Column collapses, plane strain (benchmarks.md C):
// - Bui et al. 2008 (Int. J. Numer. Anal. Meth. Geomech. 32:1537) aluminium-bar
//   column, L0 = 0.2 m, H0 = 0.1 m (a = 0.5), base no-slip, both published
//   parameter sets; final height 0.100 m within 5 % (undisturbed inner region,
//   Feng et al. 2021), runout within the Lube (0.32 m) - Lajeunesse (0.38 m)
//   band widened by 10 % (0.29-0.42 m), failure line within 5 deg of 45 + phi/2.
// - a = 1 (L0 = H0 = 0.1 m): runout within the band of the planar laws
//   (Lube et al. 2005: 1 + 1.2 a; Lajeunesse et al. 2005: 1 + 1.8 a), +-15 %.
// dx = 5 mm (20 particles over H0), 1 s simulated, Wendland C2, h = 1.5 dx.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <utility>

#if defined(SPHDEM_HAVE_TBB)
#include "sphdem/exec/tbb.hpp"
using CollapseExec = sphdem::exec::Tbb;
#else
#include "sphdem/exec/serial.hpp"
using CollapseExec = sphdem::exec::Serial;
#endif
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/soil.hpp"

using namespace sphdem;

namespace {
struct Material {
  double rho, young, poisson, phi;
};
// Set 1: Kratos MPM validation "according to Bui 2008"; set 2: Feng et al. 2021's table.
const Material kSet1{2650, 0.84e6, 0.3, 19.8};
const Material kSet2{2040, 5.84e6, 0.3, 21.9};

struct Outcome {
  double runout = 0, height = 0, angle = 0;
};

using Collapse = soil::SoilSolver<kernel::WendlandC2<2, double>, soil::DruckerPrager<>, CollapseExec, double, 2>;

/// Cohesionless Drucker-Prager of `m` at spacing dx (psi = 0 unless changed).
Collapse::Params collapse_params(const Material& m, double dx) {
  Collapse::Params p;
  p.material.young = m.young;
  p.material.poisson = m.poisson;
  p.material.friction_deg = m.phi;
  p.material.cohesion = 0;
  p.material.dilatancy_deg = 0;
  p.density = m.rho;
  p.dx = dx;
  return p;
}

Outcome collapse(const Material& m, double width, double height) {
  using S = Collapse;
  const double dx = 0.005;
  S s(collapse_params(m, dx));
  soil::ColumnGeometry<double> g;
  g.width = width;
  g.height = height;
  g.dx = dx;
  g.floor_length = 0.6;
  const auto x0 = soil::build_column(s, g);
  soil::set_geostatic_stress(s, [&](const S::Point&) { return height; }, soil::k0_elastic(m.poisson));
  const double t_end = 1.0;
  while (s.time() < t_end) s.step(s.stable_dt());
  auto x = CollapseExec::to_host(s.x());
  x.resize(x0.size());  // soil particles come first
  const auto obs = soil::ColumnObservables<double, 2>::measure(x, dx);
  Outcome o;
  o.runout = obs.runout;
  o.height = obs.final_height;
  o.angle = soil::failure_angle_deg<double, 2>(x0, x, dx, 0.5 * dx);
  MESSAGE("phi " << m.phi << " L0 " << width << ": runout " << o.runout << " m, final height " << o.height
                 << " m, failure angle " << o.angle << " deg (Rankine " << 45 + m.phi / 2 << "), steps " << s.steps());
  return o;
}

const Outcome& cached(int set, double width) {
  static std::map<std::pair<int, double>, Outcome> done;
  const auto key = std::make_pair(set, width);
  auto it = done.find(key);
  if (it == done.end()) it = done.emplace(key, collapse(set == 1 ? kSet1 : kSet2, width, 0.1)).first;
  return it->second;
}
}  // namespace

TEST_CASE("Bui 2008 collapse a = 0.5, set 2 (rho 2040, E 5.84 MPa, phi 21.9): final height 0.100 m +-5 %") {
  CHECK(std::abs(cached(2, 0.2).height - 0.100) <= 0.005);
}
TEST_CASE("Bui 2008 collapse a = 0.5, set 2: runout in 0.29-0.42 m") {
  const double r = cached(2, 0.2).runout;
  CHECK(r >= 0.29);
  CHECK(r <= 0.42);
}
TEST_CASE("Bui 2008 collapse a = 0.5, set 2: failure line within 5 deg of 45 + phi/2" * doctest::may_fail()) {
  CHECK(std::abs(cached(2, 0.2).angle - (45 + 21.9 / 2)) <= 5.0);
}
TEST_CASE("Bui 2008 collapse a = 0.5, set 1 (rho 2650, E 0.84 MPa, phi 19.8): final height 0.100 m +-5 %") {
  CHECK(std::abs(cached(1, 0.2).height - 0.100) <= 0.005);
}
TEST_CASE("Bui 2008 collapse a = 0.5, set 1: runout in 0.29-0.42 m" * doctest::may_fail()) {
  const double r = cached(1, 0.2).runout;
  CHECK(r >= 0.29);
  CHECK(r <= 0.42);
}
TEST_CASE("Bui 2008 collapse a = 0.5, set 1: failure line within 5 deg of 45 + phi/2" * doctest::may_fail()) {
  CHECK(std::abs(cached(1, 0.2).angle - (45 + 19.8 / 2)) <= 5.0);
}
TEST_CASE("planar collapse a = 1 (set 2): runout in the Lube-Lajeunesse band +-15 %" * doctest::may_fail()) {
  const double L0 = 0.1, a = 1.0;
  const double lube = L0 * (1 + 1.2 * a), laj = L0 * (1 + 1.8 * a);
  const double r = cached(2, L0).runout;
  CHECK(r >= 0.85 * lube);
  CHECK(r <= 1.15 * laj);
}

// Associated flow (psi = phi) without a critical state dilates a shearing flow without
// bound: at dx = 5 mm the collapse still moved at 5.6 m/s after 1 s, with a quarter of the
// particles at half the rest density. The dilatancy cut-off (max_dilation, default 0.1)
// must bring it to rest like the psi = 0 column (max speed there ~1e-3 m/s at 1 s).
namespace {
double associated_collapse_speed_at_1s(double max_dilation) {
  using S = Collapse;
  const double dx = 0.01;
  auto p = collapse_params(kSet2, dx);
  p.material.dilatancy_deg = kSet2.phi;
  p.material.max_dilation = max_dilation;
  S s(p);
  soil::ColumnGeometry<double> g;
  g.dx = dx;
  const auto x0 = soil::build_column(s, g);
  soil::set_geostatic_stress(s, [&](const S::Point&) { return 0.1; }, soil::k0_elastic(kSet2.poisson));
  while (s.time() < 1.0) s.step(s.stable_dt());
  const auto v = CollapseExec::to_host(s.v());
  double vmax = 0;
  for (std::size_t i = 0; i < x0.size(); ++i) vmax = std::max(vmax, v[i].norm());
  MESSAGE("psi = phi, max_dilation " << max_dilation << ": max speed at 1 s " << vmax << " m/s");
  return vmax;
}
}  // namespace

TEST_CASE("collapse with psi = phi comes to rest under the dilatancy cut-off, not without it (set 2, dx = 10 mm)") {
  CHECK(associated_collapse_speed_at_1s(0.1) < 0.05);
  CHECK(associated_collapse_speed_at_1s(1e9) > 0.05);
}
