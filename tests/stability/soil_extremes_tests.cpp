// Soil material and time-step extremes on the small 2D column (issue 15 part 2): each runs to
// its end finite and within the free-fall bound with no particle behind the wall (x < 0) or
// below the floor (y < 0), or is refused at once with a one-line error naming the input.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>
#include <vector>
#include <sstream>
#include <string>

#include "stability_scene.hpp"

using namespace sphdem;
using stab::Column2;

namespace {
using Dp = Column2<>;

/// Column of the default sand with `edit` applied to its params, run to t_end.
template <class S = Dp, class Edit>
stab::Bounds column_case(Edit&& edit, double t_end, double floor = 0.5) {
  auto p = stab::default_sand<S>(0.01);
  edit(p);
  S s(p);
  stab::build_at_rest(s, stab::tiny_column(0.01, floor), static_cast<double>(p.material.poisson));
  return stab::run_checked(s, t_end);
}

void check_bounded(const stab::Bounds& b, const std::string& what) {
  const double bound = stab::free_fall_bound(b.ymax0);
  MESSAGE(what << ": " << b.steps << " steps, max speed " << b.vmax << " m/s (free-fall bound " << bound
               << "), min x " << b.xmin << " m, min y " << b.ymin << " m");
  CHECK(b.vmax <= bound);
  CHECK(b.xmin > 0.0);
  CHECK(b.ymin > 0.0);
}
}  // namespace

namespace {
/// Column of the default sand with `edit` applied, run to t_end; returns the solver.
template <class Edit>
std::unique_ptr<Dp> column_run(Edit&& edit, double t_end, stab::Bounds& b, double floor = 0.5) {
  auto p = stab::default_sand<Dp>(0.01);
  edit(p);
  auto s = std::make_unique<Dp>(p);
  stab::build_at_rest(*s, stab::tiny_column(0.01, floor), static_cast<double>(p.material.poisson));
  b = stab::run_checked(*s, t_end);
  return s;
}

/// Mean over soil particles of |x - x0| and of the volume growth rho0 / rho - 1.
std::pair<double, double> mean_displacement_and_dilation(const Dp& s, const std::vector<Dp::Point>& x0) {
  double d = 0, dil = 0;
  for (Index i = 0; i < s.soil_count(); ++i) {
    d += (s.x()[i] - x0[i]).norm();
    dil += s.params().density / s.rho()[i] - 1;
  }
  return {d / s.soil_count(), dil / s.soil_count()};
}
}  // namespace

TEST_CASE("friction angle 0.5 and 50 deg: bounded, and the column moves less the more friction it has") {
  std::vector<Dp::Point> x0;
  {
    Dp s(stab::default_sand<Dp>(0.01));
    x0 = soil::build_column(s, stab::tiny_column());
  }
  double mean[3];
  const double phis[3] = {0.5, 21.9, 50};
  for (int k = 0; k < 3; ++k) {
    stab::Bounds b;
    const auto s = column_run([&](auto& p) { p.material.friction_deg = phis[k]; }, 0.3, b, 1.0);
    check_bounded(b, "phi " + std::to_string(phis[k]));
    mean[k] = mean_displacement_and_dilation(*s, x0).first;
    MESSAGE("phi " << phis[k] << ": mean displacement " << mean[k] << " m");
  }
  // phi 50: only the unconfined top corner particle peels off (within its own free fall).
  CHECK(mean[0] > mean[1]);
  CHECK(mean[1] > mean[2]);
}

TEST_CASE("dilatancy equal to friction (psi = phi = 21.9 deg): bounded; the cut-off caps the extra dilation at max_dilation") {
  std::vector<Dp::Point> x0;
  {
    Dp s(stab::default_sand<Dp>(0.01));
    x0 = soil::build_column(s, stab::tiny_column());
  }
  stab::Bounds b0, b1;
  const auto s0 = column_run([](auto&) {}, 0.3, b0);
  const auto s1 = column_run([](auto& p) { p.material.dilatancy_deg = p.material.friction_deg; }, 0.3, b1);
  check_bounded(b1, "psi = phi");
  const double dil0 = mean_displacement_and_dilation(*s0, x0).second;
  const double dil1 = mean_displacement_and_dilation(*s1, x0).second;
  // Surface particles that separate lose density through continuity whatever psi is (mean
  // V/V0 - 1 with psi = 0 is the reference); plastic dilation adds at most max_dilation.
  MESSAGE("mean V/V0 - 1: psi = 0 " << dil0 << ", psi = phi " << dil1 << " (cut-off " << s1->params().material.max_dilation << ")");
  CHECK(dil1 <= dil0 + s1->params().material.max_dilation);
}

TEST_CASE("cohesion 0 and 10 MPa: bounded; 10 MPa stands as an elastic block") {
  check_bounded(column_case([](auto& p) { p.material.cohesion = 0; }, 0.3), "c 0");
  auto p = stab::default_sand<Dp>(0.01);
  p.material.cohesion = 10e6;
  Dp s(p);
  stab::build_at_rest(s, stab::tiny_column(), 0.3);
  const auto x0 = s.x();
  const auto b = stab::run_checked(s, 0.3);
  check_bounded(b, "c 10 MPa");
  // Elastic: no particle moves more than a small fraction of dx (rho g H / M of 0.05 m is ~1e-5).
  double moved = 0;
  for (std::size_t i = 0; i < x0.size(); ++i) moved = std::max(moved, (s.x()[i] - x0[i]).norm());
  MESSAGE("c 10 MPa: largest displacement " << moved << " m");
  CHECK(moved < 0.05 * 0.01);
}

TEST_CASE("Poisson ratio 0.0 and 0.499: bounded (0.499: P-wave 11x faster, dt 11x smaller)") {
  check_bounded(column_case([](auto& p) { p.material.poisson = 0.0; }, 0.3), "nu 0");
  check_bounded(column_case([](auto& p) { p.material.poisson = 0.499; }, 0.05), "nu 0.499");
}

TEST_CASE("Young's modulus x1000 and /1000 of the default: bounded") {
  check_bounded(column_case([](auto& p) { p.material.young *= 1000; }, 0.03), "E x1000");
  check_bounded(column_case([](auto& p) { p.material.young /= 1000; }, 0.3), "E /1000");
}

TEST_CASE("a time step above the stable one is refused with both numbers; the stable one x0.5 runs bounded") {
  auto p = stab::default_sand<Dp>(0.01);
  Dp s(p);
  stab::build_at_rest(s, stab::tiny_column(), 0.3);
  const double lim = s.stable_dt();
  const double dt = 1.5 * lim;
  std::string msg;
  try {
    s.step(dt);
  } catch (const std::invalid_argument& e) {
    msg = e.what();
  }
  MESSAGE("refusal: " << msg);
  std::ostringstream a, b;
  a.precision(6);
  b.precision(6);
  a << dt;
  b << lim;
  CHECK(msg.find("above the stable limit") != std::string::npos);
  CHECK(msg.find(a.str()) != std::string::npos);
  CHECK(msg.find(b.str()) != std::string::npos);
  CHECK(msg.find('\n') == std::string::npos);
  CHECK(s.steps() == 0);  // refused before anything moved
  check_bounded(stab::run_checked(s, 0.3, 0.5), "dt = 0.5 stable");
}

namespace {
/// Linear elastic column, E x1000, no artificial viscosity, at `cfl`, run until `guard` stops
/// it (or 0.2 s); returns the guard's message and checks what it names.
std::string run_unstable(double cfl, bool limit_is_wave_speed) {
  using Le = Column2<soil::LinearElastic>;
  auto p = stab::default_sand<Le>(0.01);
  p.material.young *= 1000;
  p.visc_alpha = 0;
  p.cfl = cfl;
  Le s(p);
  stab::build_at_rest(s, stab::tiny_column(), 0.3);
  double top = 0;  // highest initial soil particle
  for (Index i = 0; i < s.soil_count(); ++i) top = std::max(top, s.x()[i][1]);
  const double limit = limit_is_wave_speed ? s.wave_speed() : stab::free_fall_bound(top);
  analysis::FiniteGuard guard(limit);
  std::vector<Le::Point> last_good_x;
  std::string msg;
  long bad_step = -1;
  try {
    while (s.time() < 0.2) {
      s.step(s.stable_dt());
      guard.check(s);
      last_good_x = s.x();  // the "output" of a good step
    }
  } catch (const analysis::NonFiniteError& e) {
    msg = e.what();
    bad_step = e.where().step;
    CHECK(e.where().owner == "soil particle");
    CHECK(e.where().field == "speed");
    CHECK(e.where().value > limit);
    CHECK(e.where().time == doctest::Approx(s.time()));
  }
  MESSAGE("cfl " << cfl << ", guard: " << msg);
  REQUIRE(bad_step > 0);
  CHECK(guard.last_good_step() == bad_step - 1);  // stopped at the first bad step
  CHECK(msg.find("above the limit") != std::string::npos);
  CHECK(msg.find("t = ") != std::string::npos);
  CHECK(msg.find('\n') == std::string::npos);
  for (const auto& q : last_good_x) CHECK(q.allFinite());
  return msg;
}
}  // namespace

TEST_CASE("forced unstable (linear elastic, E x1000, no artificial viscosity): the guard stops it at the first bad step") {
  // At the default cfl 0.2 the column at rest rings up from 2e-5 m/s, x1.9 per 1000 steps, to
  // 37 m/s by t = 0.03 s (with visc_alpha 0.1 it stays below 1e-9 m/s). It stays finite (at
  // cfl 1 a particle is ejected at 1e8 m/s and still no NaN), so the guard also takes a speed
  // limit: the free-fall bound of the scene, or the P-wave speed that no soil may outrun.
  run_unstable(0.2, false);
  run_unstable(1.0, true);
}

TEST_CASE("the NaN guard names the particle, the field and the time of the first non-finite value") {
  Dp s(stab::default_sand<Dp>(0.01));
  stab::build_at_rest(s, stab::tiny_column(), 0.3);
  analysis::FiniteGuard guard;
  for (int k = 0; k < 5; ++k) {
    s.step(s.stable_dt());
    guard.check(s);
  }
  // A NaN as a broken user model would leave it: in particle 7's stress after step 6.
  s.step(s.stable_dt());
  s.stress()[7](0, 1) = std::numeric_limits<double>::quiet_NaN();
  std::string msg;
  try {
    guard.check(s);
  } catch (const analysis::NonFiniteError& e) {
    msg = e.what();
    CHECK(e.where().index == 7);
    CHECK(e.where().field == "stress");
    CHECK(e.where().component == 3);  // (0, 1) of a column-major 3x3
    CHECK(e.where().step == 6);
    CHECK(e.where().good_step == 5);
  }
  MESSAGE("guard: " << msg);
  CHECK(msg.find("non-finite stress[3] = nan at soil particle 7, t = ") != std::string::npos);
  // Left alone, the next step spreads it to the neighbours' accelerations: reported first,
  // since a step computes accelerations before anything else.
  try {
    s.step(s.stable_dt());
  } catch (const std::invalid_argument& e) {
    MESSAGE("the step after refuses to go on: " << e.what());  // the grid refuses NaN positions
  }
  const auto w = analysis::find_non_finite(s);
  CHECK(w.found);
  CHECK(w.field == "acceleration");
}
