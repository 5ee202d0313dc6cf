// Scene extremes (issue 15 part 2): one particle and none; coincident particles; a particle
// far outside the scene; UTM-scale coordinates in double and float.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sphdem/analysis/finite_guard.hpp"
#include "sphdem/analysis/scene_checks.hpp"
#include "sphdem/coupling/solver.hpp"
#include "sphdem/dem/hertz_mindlin.hpp"
#include "sphdem/dem/primitives.hpp"
#include "stability_scene.hpp"

using namespace sphdem;
using stab::Column2;

namespace {
using Dp = Column2<>;
using Coupled = Solver<kernel::WendlandC2<3, double>, soil::LinearElastic, dem::HertzMindlin<>, exec::Serial, double, 3>;

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("one particle: a lone soil particle falls freely, v = -g t to round-off; a lone body too") {
  Dp s(stab::default_sand<Dp>(0.01));
  s.add_soil({Dp::Point(0.3, 1.0)});
  const double dt = s.stable_dt();
  REQUIRE(std::isfinite(dt));
  REQUIRE(dt > 0);
  const auto b = stab::run_checked(s, 200 * dt * (1 - 1e-9));
  MESSAGE("one soil particle: " << b.steps << " steps, v_y " << s.v()[0][1] << " (-g t = " << -stab::kG * s.time() << ")");
  CHECK(s.v()[0][1] == doctest::Approx(-stab::kG * s.time()).epsilon(1e-12));
  CHECK(s.v()[0][0] == 0.0);
  CHECK(s.x()[0][0] == 0.3);

  dem::RigidBodySystem<dem::HertzMindlin<>, exec::Serial, double> sys;
  sys.set_gravity(Eigen::Vector3d(0, 0, -stab::kG));
  sys.add_body(dem::single_sphere(Eigen::Vector3d(0, 0, 1), 0.05, 2650, "lone"));
  analysis::FiniteGuard guard;
  for (int k = 0; k < 100; ++k) {
    sys.step(1e-4);
    guard.check(sys);
  }
  CHECK(sys.bodies_host()[0].v.z() == doctest::Approx(-stab::kG * 0.01).epsilon(1e-12));
}

TEST_CASE("no particle at all: the soil, rigid-body and coupled solvers step without error") {
  Dp s(stab::default_sand<Dp>(0.01));
  const double dt = s.stable_dt();
  CHECK(std::isfinite(dt));
  CHECK(dt > 0);
  for (int k = 0; k < 10; ++k) s.step(dt);
  CHECK(s.steps() == 10);
  CHECK(s.time() == doctest::Approx(10 * dt));
  analysis::check_finite(s);

  dem::RigidBodySystem<dem::HertzMindlin<>, exec::Serial, double> sys;
  for (int k = 0; k < 10; ++k) sys.step(1e-4);
  CHECK(sys.steps() == 10);
  analysis::check_particle_spacing(s);
  analysis::check_initial_overlaps(sys);

  Coupled::Soil::Params p;
  p.material.young = 1e7;
  p.material.poisson = 0.3;
  p.density = 2000;
  p.dx = 0.05;
  Coupled c(p);
  for (int k = 0; k < 10; ++k) c.step(c.stable_dt());
  CHECK(c.steps() == 10);
  CHECK(c.momentum().norm() == 0.0);
  analysis::check_finite(c);
}

TEST_CASE("coincident soil particles: refused before the first step naming both; a soil particle on a wall particle too") {
  Dp s(stab::default_sand<Dp>(0.01));
  const auto soil = soil::build_column(s, stab::tiny_column());
  s.add_soil({soil[12]});  // a duplicate of particle 12
  const std::string msg = refusal([&] { analysis::check_particle_spacing(s); });
  MESSAGE("refusal: " << msg);
  CHECK(msg.find("soil particle 12 and soil particle") != std::string::npos);
  CHECK(msg.find("0 m apart") != std::string::npos);
  CHECK(msg.find("closer than 0.1 dx = 0.001 m") != std::string::npos);

  Dp w(stab::default_sand<Dp>(0.01));
  soil::build_column(w, stab::tiny_column());
  const auto x = w.x();
  w.add_soil({x[60]});  // on the first wall particle after the 50 soil ones
  const std::string msg2 = refusal([&] { analysis::check_particle_spacing(w); });
  MESSAGE("refusal: " << msg2);
  CHECK(msg2.find("and wall particle 60") != std::string::npos);

  // The lattice column itself passes (neighbours dx apart, the first wall layer dx away).
  Dp ok(stab::default_sand<Dp>(0.01));
  soil::build_column(ok, stab::tiny_column());
  analysis::check_particle_spacing(ok);
}

TEST_CASE("coincident soil particles, run anyway: finite and within the free-fall bound") {
  Dp s(stab::default_sand<Dp>(0.01));
  const auto soil = soil::build_column(s, stab::tiny_column());
  s.add_soil({soil[12]});
  const auto b = stab::run_checked(s, 0.3);
  MESSAGE("duplicate particle run: max speed " << b.vmax << " m/s, min x " << b.xmin << ", min y " << b.ymin);
  CHECK(b.vmax <= stab::free_fall_bound(b.ymax0));
  CHECK(b.xmin > 0);
  CHECK(b.ymin > 0);
}

TEST_CASE("a soil particle 1000 km outside the scene: the grid goes sparse, the column is unchanged, it falls freely") {
  auto run = [](bool far) {
    auto s = std::make_unique<Dp>(stab::default_sand<Dp>(0.01));
    stab::build_at_rest(*s, stab::tiny_column(), 0.3);
    if (far) s->add_soil({Dp::Point(1e6, 0.5)});
    stab::run_checked(*s, 0.1);
    return s;
  };
  const auto ref = run(false);
  const auto s = run(true);
  CHECK_FALSE(s->grid().dense());
  CHECK(ref->grid().dense());
  double diff = 0;
  for (Index i = 0; i < ref->size(); ++i) diff = std::max(diff, (s->x()[i] - ref->x()[i]).norm());
  const auto& far = s->x()[ref->size()];
  const auto& vfar = s->v()[ref->size()];
  MESSAGE("far particle: column differs by " << diff << " m; it is at " << far.transpose() << " with v " << vfar.transpose());
  CHECK(diff == 0.0);
  CHECK(vfar[1] == doctest::Approx(-stab::kG * s->time()).epsilon(1e-12));
  CHECK(far[0] == 1e6);
}

namespace {
/// The column of 10 x 5 particles at spacing dx (0.1 m x 0.05 m at dx = 0.01, a 10 m x 5 m
/// slab at dx = 1) with every particle shifted by the origin in Real, as a user's scene would
/// be, run to t_end. Positions relative to the origin, in double; `amax` the largest |coordinate|.
template <class S>
void build_shifted(S& t, double ox, double oy, double dx) {
  using Real = typename S::real_type;
  soil::ColumnGeometry<Real> g;
  g.width = Real(10 * dx);
  g.height = Real(5 * dx);
  g.dx = Real(dx);
  g.floor_length = Real(50 * dx);
  soil::build_column(t, g);
  for (auto& p : t.x()) p += typename S::Point(Real(ox), Real(oy));
  t.invalidate_grid();
  const Real top = Real(oy) + g.height;
  soil::set_geostatic_stress(t, [top](const auto&) { return top; }, soil::k0_elastic(Real(0.3)));
}

template <class Real>
std::vector<Eigen::Vector2d> column_at(double ox, double oy, double dx, double t_end, double* amax = nullptr) {
  using S = Column2<soil::DruckerPrager<>, Real>;
  S t(stab::default_sand<S>(dx));
  build_shifted(t, ox, oy, dx);
  if (amax) {
    *amax = 0;
    for (const auto& p : t.x()) *amax = std::max(*amax, static_cast<double>(p.cwiseAbs().maxCoeff()));
  }
  stab::run_checked(t, t_end);
  std::vector<Eigen::Vector2d> out;
  for (Index i = 0; i < t.soil_count(); ++i)
    out.emplace_back(static_cast<double>(t.x()[i][0]) - ox, static_cast<double>(t.x()[i][1]) - oy);
  return out;
}

/// Largest position difference relative to the largest displacement of the reference.
double rel_diff(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& ref,
                const std::vector<Eigen::Vector2d>& ref0) {
  double d = 0, disp = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    d = std::max(d, (a[i] - ref[i]).norm());
    disp = std::max(disp, (ref[i] - ref0[i]).norm());
  }
  return d / disp;
}

/// The shifted column's initial positions (soil and walls), for the precision check.
template <class Real>
std::vector<Vec<Real, 2>> shifted_column(double ox, double oy, double dx) {
  using S = Column2<soil::DruckerPrager<>, Real>;
  S t(stab::default_sand<S>(dx));
  build_shifted(t, ox, oy, dx);
  return t.x();
}
}  // namespace

TEST_CASE("UTM-scale coordinates in double (origin 5e5, 5e6 m): matches the scene at the origin to 1e-6, or is refused") {
  // A field-scale slab (dx = 1 m, 2 s of collapse): the rounding step at 5e6 m, 9e-10 m, is
  // 1e-9 of dx, and the result matches the same slab at the origin to 1e-6 of its motion.
  {
    const auto ref0 = column_at<double>(0, 0, 1.0, 0);
    const auto ref = column_at<double>(0, 0, 1.0, 2.0);
    const auto utm = column_at<double>(5e5, 5e6, 1.0, 2.0);
    const double e = rel_diff(utm, ref, ref0);
    MESSAGE("double, dx 1 m at UTM: largest position difference / largest displacement = " << e);
    CHECK(e < 1e-6);
    analysis::check_coordinate_precision<double>(shifted_column<double>(5e5, 5e6, 1.0), 1.0, 1e-6);  // accepted
  }
  // The laboratory column (dx = 1 cm) placed at UTM coordinates: the rounding step is 1e-7 of
  // dx, the result differs by ~1.6e-6, and the check refuses it at 1e-6, saying to shift.
  const auto ref0 = column_at<double>(0, 0, 0.01, 0);
  const auto ref = column_at<double>(0, 0, 0.01, 0.2);
  const auto utm = column_at<double>(5e5, 5e6, 0.01, 0.2);
  const double e = rel_diff(utm, ref, ref0);
  const std::string msg = refusal([&] { analysis::check_coordinate_precision<double>(shifted_column<double>(5e5, 5e6, 0.01), 0.01, 1e-6); });
  MESSAGE("double, dx 1 cm at UTM: relative difference " << e << "; check at 1e-6: " << msg);
  CHECK((e < 1e-6 || msg.find("shift the origin (subtract (500000, 5000000))") != std::string::npos));
  CHECK(msg.find('\n') == std::string::npos);
}

TEST_CASE("UTM-scale coordinates in float: refused, saying to shift the origin; where the check accepts float, it matches to 1e-3") {
  for (double dx : {0.01, 1.0}) {
    const std::string msg = refusal([&] { analysis::check_coordinate_precision<float>(shifted_column<float>(5e5, 5e6, dx), dx); });
    MESSAGE("float refusal at dx " << dx << ": " << msg);
    CHECK(msg.find("where float resolves only 0.59") != std::string::npos);
    // The shift is the scene's centre (the 1 m slab's floor runs 50 m from the wall).
    CHECK(msg.find(dx < 0.1 ? "shift the origin (subtract (500000, 5000000)) or use double"
                            : "shift the origin (subtract (500024, 5000004)) or use double") != std::string::npos);
  }
  // The rule's calibration: float columns at growing offsets against float at the origin.
  const auto f0 = column_at<float>(0, 0, 0.01, 0);
  const auto fref = column_at<float>(0, 0, 0.01, 0.2);
  for (double off : {0.1, 0.3, 1.0, 3.0}) {
    double amax = 0;
    const auto fo = column_at<float>(off, off, 0.01, 0.2, &amax);
    const double e = rel_diff(fo, fref, f0);
    const bool accepted = refusal([&] { analysis::check_coordinate_precision<float>(shifted_column<float>(off, off, 0.01), 0.01); }).empty();
    MESSAGE("float at offset " << off << " m: eps |x|max / dx = " << 1.1920929e-7 * amax / 0.01 << ", relative difference "
                               << e << ", check at 1e-3 " << (accepted ? "accepts" : "refuses"));
    if (accepted) CHECK(e < 1e-3);
  }
}
