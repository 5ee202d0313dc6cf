// The soil solver's device code path (exec::Thrust compiled by g++ on Thrust's
// TBB system) against exec::Tbb: a small plane-strain collapse and a 3D one.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "sphdem/exec/tbb.hpp"
#include "sphdem/exec/thrust.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/soil.hpp"

using namespace sphdem;

namespace {
template <class Exec, int Dim, class... Opt>
using Solver = soil::SoilSolver<kernel::WendlandC2<Dim, double>, soil::DruckerPrager<soil::softening::Exponential>,
                                Exec, double, Dim, soil::option::Xsph, Opt...>;

template <class S>
S make_solver(int dim) {
  typename S::Params p;
  p.material.young = 0.84e6;
  p.material.poisson = 0.3;
  p.material.friction_deg = 19.8;
  p.material.cohesion = 100;
  p.material.softening = {0.0, 15.0, 10.0, 10.0};
  p.density = 2650;
  p.dx = dim == 2 ? 0.01 : 0.02;
  return S(p);
}

soil::ColumnGeometry<double> small_column(int dim) {
  soil::ColumnGeometry<double> g;  // small, so the sanitizer build runs it in seconds
  g.dx = dim == 2 ? 0.01 : 0.02;
  g.width = 0.1;
  g.height = dim == 2 ? 0.05 : 0.06;
  g.depth = 0.04;
  g.floor_length = 0.2;
  return g;
}

template <class Exec, int Dim, class... Opt>
std::vector<Vec<double, Dim>> run(int steps, double& runout, double& moved) {
  auto s = make_solver<Solver<Exec, Dim, Opt...>>(Dim);
  const auto g = small_column(Dim);
  const auto x0 = soil::build_column(s, g);
  soil::set_geostatic_stress(s, [&](const auto&) { return g.height; }, 0.5);
  for (int k = 0; k < steps; ++k) s.step(s.stable_dt());
  auto x = Exec::to_host(s.x());
  x.resize(x0.size());
  runout = soil::ColumnObservables<double, Dim>::measure(x, g.dx).runout;
  moved = 0;
  for (std::size_t i = 0; i < x.size(); ++i) moved = std::max(moved, (x[i] - x0[i]).norm());
  return x;
}
}  // namespace

TEST_CASE("Thrust-on-TBB and Tbb soil solvers agree (2D and 3D collapse)") {
  double ra = 0, rb = 0, moved = 0;
  const auto a = run<exec::Tbb, 2>(150, ra, moved);
  const auto b = run<exec::Thrust, 2>(150, rb, moved);
  REQUIRE(a.size() == b.size());
  double diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff = std::max(diff, (a[i] - b[i]).norm());
  CHECK(diff <= 1e-10);
  CHECK(ra == doctest::Approx(rb).epsilon(1e-9));
  CHECK(moved > 2e-4);  // not a trivial comparison: the column has started to move
  double r3a = 0, r3b = 0;
  const auto c = run<exec::Tbb, 3>(50, r3a, moved);
  const auto d = run<exec::Thrust, 3>(50, r3b, moved);
  double diff3 = 0;
  for (std::size_t i = 0; i < c.size(); ++i) diff3 = std::max(diff3, (c[i] - d[i]).norm());
  CHECK(diff3 <= 1e-10);
  CHECK(r3a == doctest::Approx(r3b).epsilon(1e-9));
}

// The cell sweep's device path: the same pairs in the same order as the lists, so the same bits.
TEST_CASE("Thrust-on-TBB: option::CellSweep gives the lists' bits (2D and 3D collapse)") {
  double ra = 0, rb = 0, moved = 0;
  const auto a = run<exec::Thrust, 2>(150, ra, moved);
  const auto b = run<exec::Thrust, 2, soil::option::CellSweep>(150, rb, moved);
  REQUIRE(a.size() == b.size());
  CHECK(std::equal(a.begin(), a.end(), b.begin()));
  CHECK(moved > 2e-4);
  const auto c = run<exec::Thrust, 3>(50, ra, moved);
  const auto d = run<exec::Thrust, 3, soil::option::CellSweep>(50, rb, moved);
  REQUIRE(c.size() == d.size());
  CHECK(std::equal(c.begin(), c.end(), d.begin()));
}

// No stored records on the device path, alone and with the cell sweep (the smallest layout).
TEST_CASE("Thrust-on-TBB: option::RecordOnTheFly gives the stored records' bits (2D lists, 3D cells)") {
  double ra = 0, rb = 0, moved = 0;
  const auto a = run<exec::Thrust, 2>(150, ra, moved);
  const auto b = run<exec::Thrust, 2, soil::option::RecordOnTheFly>(150, rb, moved);
  REQUIRE(a.size() == b.size());
  CHECK(std::equal(a.begin(), a.end(), b.begin()));
  CHECK(moved > 2e-4);
  const auto d = run<exec::Thrust, 3>(50, ra, moved);
  const auto e = run<exec::Thrust, 3, soil::option::RecordOnTheFly, soil::option::CellSweep>(50, rb, moved);
  REQUIRE(d.size() == e.size());
  CHECK(std::equal(d.begin(), d.end(), e.begin()));
}

// The scene comes in several appends (soil, then each wall): the device arrays must end at their
// size, with no growth slack (it was a third of x, v, stress... on the card at 1 M soil particles).
TEST_CASE("Thrust-on-TBB: the particle arrays hold no growth slack after a column is built") {
  // The type run<exec::Thrust, 3> steps: no solver instantiated for this case alone.
  auto s = make_solver<Solver<exec::Thrust, 3>>(3);
  soil::build_column(s, small_column(3));
  const std::size_t n = s.size();
  REQUIRE(n > s.soil_count());  // walls were appended after the soil
  CHECK(s.x().capacity() == n);
  CHECK(s.v().capacity() == n);
  CHECK(s.stress().capacity() == n);
  CHECK(s.kind().capacity() == n);
  CHECK(s.mass().capacity() == n);
  CHECK(s.rho().capacity() == n);
  CHECK(s.normal().capacity() == n);
}
