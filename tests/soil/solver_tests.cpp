// SoilSolver mechanics: interface contract used by the coupled solver, time-step
// refusal, walls, options, storage, backend agreement. Fast (unit).
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "sphdem/exec/serial.hpp"
#if defined(SPHDEM_HAVE_TBB)
#include "sphdem/exec/tbb.hpp"
#endif
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/soil.hpp"

using namespace sphdem;

namespace {
template <class Exec, class Model = soil::DruckerPrager<>, class... Opt>
using Solver2 = soil::SoilSolver<kernel::WendlandC2<2, double>, Model, Exec, double, 2, Opt...>;

template <class S>
typename S::Params sand_params(double dx) {
  typename S::Params p;
  p.material.young = 0.84e6;
  p.material.poisson = 0.3;
  if constexpr (!std::is_same_v<typename S::constitutive_type, soil::LinearElastic>) {
    p.material.friction_deg = 19.8;
    p.material.cohesion = 0;
  }
  p.density = 2650;
  p.dx = dx;
  return p;
}

/// A small column (10 x 5 particles; kept tiny so the sanitizer build runs it in seconds).
soil::ColumnGeometry<double> tiny_column(double dx) {
  soil::ColumnGeometry<double> g;
  g.width = 0.1;
  g.height = 0.05;
  g.dx = dx;
  g.floor_length = 0.2;
  return g;
}

template <class S>
S small_collapse(int steps, double dx = 0.01, double wall_repulsion = 1, bool consistent_walls = false) {
  auto p = sand_params<S>(dx);
  p.wall_repulsion = wall_repulsion;
  p.consistent_walls = consistent_walls;
  S s(p);
  soil::build_column(s, tiny_column(dx));
  soil::set_geostatic_stress(s, [](const auto&) { return 0.05; }, soil::k0_elastic(0.3));
  for (int k = 0; k < steps; ++k) s.step(s.stable_dt());
  return s;
}

/// small_collapse's column, `steps` steps from rest, with the energy budget on from the start or off.
template <class S>
S collapse_steps(int steps, bool energy, bool consistent_walls) {
  S s = small_collapse<S>(0, 0.01, 1, consistent_walls);
  if (energy) s.enable_energy();
  for (int k = 0; k < steps; ++k) s.step(s.stable_dt());
  return s;
}
}  // namespace

TEST_CASE("step refuses a dt above the stable limit, naming both numbers") {
  using S = Solver2<exec::Serial>;
  S s(sand_params<S>(0.01));
  s.add_soil({S::Point(0.005, 0.005)});
  const double lim = s.stable_dt();
  // Initial limit: cfl * min(sqrt(h/|g|), h/c_p), c_p = sqrt((K + 4G/3)/rho) (docs/theory/soil.md).
  const double K = 0.84e6 / (3 * 0.4), G = 0.84e6 / 2.6;
  const double cp = std::sqrt((K + 4 * G / 3) / 2650);
  CHECK(s.wave_speed() == doctest::Approx(cp).epsilon(1e-12));
  CHECK(lim == doctest::Approx(0.2 * std::min(std::sqrt(0.015 / 9.81), 0.015 / cp)).epsilon(1e-12));
  try {
    s.step(2 * lim);
    FAIL("step accepted an unstable dt");
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    CHECK(msg.find("above the stable limit") != std::string::npos);
    std::ostringstream a, b;
    a.precision(6);
    b.precision(6);
    a << 2 * lim;
    b << lim;
    CHECK(msg.find(a.str()) != std::string::npos);
    CHECK(msg.find(b.str()) != std::string::npos);
  }
  CHECK_THROWS_AS(s.set_dt(1.5 * lim), std::invalid_argument);
  CHECK_THROWS_AS(s.step(-1.0), std::invalid_argument);
  s.set_dt(0.5 * lim);
  s.step();
  CHECK(s.steps() == 1);
}

TEST_CASE("add_external runs after the soil accelerations are in accel() and before they are used") {
  using S = Solver2<exec::Serial>;
  S s(sand_params<S>(0.01));
  s.add_soil({S::Point(0.0, 1.0)});  // one free particle: its own acceleration is gravity
  int calls = 0;
  const double dt = s.stable_dt();
  for (int k = 0; k < 10; ++k)
    s.step(dt, [&](S& self) {
      ++calls;
      auto& a = self.accel();
      CHECK(a[0][1] == doctest::Approx(-9.81));
      a[0][1] += 9.81;  // cancel gravity: the particle must stay put
    });
  CHECK(calls == 10);
  CHECK(std::abs(s.v()[0][1]) < 1e-14);
  CHECK(s.x()[0][1] == doctest::Approx(1.0).epsilon(1e-14));
  // Without the external force it falls: v = -g t after symplectic Euler steps.
  s.step(dt);
  CHECK(s.v()[0][1] == doctest::Approx(-9.81 * dt).epsilon(1e-12));
}

TEST_CASE("walls stay fixed; soil does not pass through them in a short collapse") {
  auto s = small_collapse<Solver2<exec::Serial>>(150);
  const auto x = s.x();
  const auto k = s.kind();
  Solver2<exec::Serial> ref(sand_params<Solver2<exec::Serial>>(0.01));
  soil::build_column(ref, tiny_column(0.01));
  int soil_n = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (k[i] == soil::kSoil) {
      ++soil_n;
      CHECK(x[i][1] > 0.0);
      CHECK(x[i][0] > 0.0);
    } else {
      CHECK((x[i] - ref.x()[i]).norm() == 0.0);
      CHECK(s.v()[i].norm() == 0.0);
    }
  }
  CHECK(soil_n == s.soil_count());
  CHECK(s.time() > 0);
}

namespace {
/// Lowest height over 0.05 s of a 3 x 3 soil block thrown at `speed` onto a no-slip floor
/// (wall surface at y = 0, three layers), with the wall repulsion `strength`.
double lowest_after_impact(double speed, double strength) {
  using S = Solver2<exec::Serial>;
  const double dx = 0.01;
  auto p = sand_params<S>(dx);
  p.wall_repulsion = strength;
  S s(p);
  std::vector<S::Point> block, floor;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) block.emplace_back((i + 9.5) * dx, (j + 1.5) * dx);
  for (int j = -3; j < 0; ++j)
    for (int i = 0; i < 22; ++i) floor.emplace_back((i + 0.5) * dx, (j + 0.5) * dx);
  s.add_soil(block);
  s.add_wall(floor, soil::kNoSlipWall, S::Point(0, 1));
  for (int i = 0; i < 9; ++i) s.v()[i] = S::Point(0, -speed);
  double lowest = 1;
  while (s.time() < 0.05) {
    s.step(s.stable_dt());
    for (int i = 0; i < 9; ++i) lowest = std::min(lowest, s.x()[i][1]);
  }
  return lowest;
}
}  // namespace

TEST_CASE("wall repulsion keeps soil thrown at a floor above its surface, and costs nothing at rest") {
  // Without it the pressure of the wall particles alone lets a 20 m/s block through.
  CHECK(lowest_after_impact(20, 0) < 0.0);
  const double on = lowest_after_impact(20, 1);
  MESSAGE("lowest soil particle after a 20 m/s impact: " << on << " m (wall surface at 0)");
  CHECK(on > 0.0);
  CHECK(lowest_after_impact(50, 1) > 0.0);
  CHECK(lowest_after_impact(100, 1) > 0.0);
  // A column on a lattice floor (nearest wall particle dx away) never comes within range.
  using S = Solver2<exec::Serial>;
  const auto a = small_collapse<S>(100);
  const auto b = small_collapse<S>(100, 0.01, 0);
  double diff = 0;
  for (std::size_t i = 0; i < a.x().size(); ++i) diff = std::max(diff, (a.x()[i] - b.x()[i]).norm());
  CHECK(diff == 0.0);
}

TEST_CASE("stabiliser options compile, run and change the result only when on") {
  using Plain = Solver2<exec::Serial>;
  using All = Solver2<exec::Serial, soil::DruckerPrager<>, soil::option::Xsph, soil::option::ArtificialStress,
                      soil::option::DensityDiffusion>;
  static_assert(All::has_xsph && All::has_artificial_stress && All::has_density_diffusion);
  static_assert(!Plain::has_xsph && !Plain::has_artificial_stress && !Plain::has_density_diffusion);
  // Options that are off cost no storage.
  static_assert(sizeof(Plain) < sizeof(All));
  auto a = small_collapse<Plain>(60);
  auto b = small_collapse<All>(60);
  double diff = 0;
  for (Index i = 0; i < a.size(); ++i) diff = std::max(diff, (a.x()[i] - b.x()[i]).norm());
  CHECK(diff > 1e-9);
  for (Index i = 0; i < b.size(); ++i) CHECK(std::isfinite(b.x()[i][0]));
}

TEST_CASE("softening state is stored only when the model needs it") {
  using P = Solver2<exec::Serial, soil::DruckerPrager<soil::softening::None>>;
  using E = Solver2<exec::Serial, soil::DruckerPrager<soil::softening::Exponential>>;
  static_assert(!P::needs_plastic_strain && E::needs_plastic_strain);
  static_assert(sizeof(P) < sizeof(E));
  E::Params p = sand_params<E>(0.01);
  p.material.cohesion = 50;
  p.material.softening = {10.0, 15.0, 20.0, 20.0};
  E s(p);
  soil::build_column(s, tiny_column(0.01));
  for (int k = 0; k < 100; ++k) s.step(s.stable_dt());
  double kmax = 0;
  for (double k : s.kappa_host()) kmax = std::max(kmax, k);
  CHECK(kmax > 0);
  CHECK(s.kappa().size() == static_cast<std::size_t>(s.size()));
}

TEST_CASE("bad solver input is refused naming the input") {
  using S = Solver2<exec::Serial>;
  auto p = sand_params<S>(0.01);
  p.density = 0;
  CHECK_THROWS_WITH_AS(S{p}, doctest::Contains("density"), std::invalid_argument);
  p = sand_params<S>(0.01);
  p.material.friction_deg = 95;
  CHECK_THROWS_WITH_AS(S{p}, doctest::Contains("friction_deg"), std::invalid_argument);
  p = sand_params<S>(0.01);
  p.wall_repulsion = -1;
  CHECK_THROWS_WITH_AS(S{p}, doctest::Contains("wall_repulsion"), std::invalid_argument);
  p = sand_params<S>(0.01);
  p.wall_repulsion_range = 1.5;
  CHECK_THROWS_WITH_AS(S{p}, doctest::Contains("wall_repulsion_range"), std::invalid_argument);
  p = sand_params<S>(0.01);
  S s(p);
  CHECK_THROWS_WITH_AS(s.add_wall({S::Point(0, 0)}, soil::kFreeSlipWall, S::Point(0, 0)),
                       doctest::Contains("normal"), std::invalid_argument);
}

namespace {
/// Records the stages a step enters, in order (-1: leave).
struct StageLog {
  std::vector<int> seen;
  void enter(soil::Stage s) { seen.push_back(static_cast<int>(s)); }
  void leave() { seen.push_back(-1); }
};
}  // namespace

TEST_CASE("a timed step gives the untimed step's bits and enters its stages in the step's order") {
  using S = Solver2<exec::Serial>;
  using soil::Stage;
  auto a = small_collapse<S>(0);
  auto b = small_collapse<S>(0);
  a.enable_energy();
  b.enable_energy();
  auto timer = soil::make_stage_timer([] {});
  StageLog log;
  const int steps = 40;
  for (int k = 0; k < steps; ++k) {
    a.step(a.stable_dt());
    log.seen.clear();
    b.step(b.stable_dt(), [](S&) {}, S::NoGradientTerm{}, log);
    if (k == 0) {
      // The first step builds the lists and the ghosts before the records.
      const std::vector<int> first = {int(Stage::neighbors),  int(Stage::wall_velocity), int(Stage::records),
                                      int(Stage::momentum),   int(Stage::energy),        int(Stage::external),
                                      int(Stage::time_step),  int(Stage::energy),        int(Stage::kick_drift),
                                      int(Stage::skin_check), int(Stage::wall_velocity), int(Stage::stress),
                                      int(Stage::energy),     -1};
      CHECK(log.seen == first);
    }
  }
  // A step without a list build: no neighbors stage.
  const std::vector<int> later = {int(Stage::records),    int(Stage::momentum),      int(Stage::energy),
                                  int(Stage::external),   int(Stage::time_step),     int(Stage::energy),
                                  int(Stage::kick_drift), int(Stage::skin_check),    int(Stage::wall_velocity),
                                  int(Stage::stress),     int(Stage::energy),        -1};
  const long builds = b.rebuilds();
  log.seen.clear();
  a.step(a.stable_dt());
  b.step(b.stable_dt(), [](S&) {}, S::NoGradientTerm{}, log);
  if (b.rebuilds() == builds) CHECK(log.seen == later);
  // The wall-clock timer: the same bits again, every stage that ran charged, the steps counted.
  for (int k = 0; k < steps; ++k) {
    a.step(a.stable_dt());
    b.step(b.stable_dt(), [](S&) {}, S::NoGradientTerm{}, timer);
  }
  CHECK(timer.steps() == steps);
  CHECK(timer.seconds(Stage::momentum) > 0);
  CHECK(timer.seconds(Stage::stress) > 0);
  CHECK(timer.total_seconds() >= timer.seconds(Stage::momentum) + timer.seconds(Stage::stress));
  bool same = a.steps() == b.steps();
  for (Index i = 0; i < a.size(); ++i)
    same = same && a.x()[i] == b.x()[i] && a.v()[i] == b.v()[i] && a.stress()[i] == b.stress()[i];
  CHECK(same);
  CHECK(a.energy_channels().plastic == b.energy_channels().plastic);
}

#if defined(SPHDEM_HAVE_TBB)
TEST_CASE("Tbb and Serial give the same collapse") {
  auto a = small_collapse<Solver2<exec::Serial>>(100);
  auto b = small_collapse<Solver2<exec::Tbb>>(100);
  double diff = 0;
  for (Index i = 0; i < a.size(); ++i) diff = std::max(diff, (a.x()[i] - b.x()[i]).norm());
  CHECK(diff <= 1e-12);
}
#endif

namespace {
/// Shear stress after one elastic step of the affine field v = A x on a free
/// 12 x 12 block (no walls, no gravity): exact value dt G (A01 + A10).
template <class S>
std::vector<double> affine_shear_error(std::vector<bool>& edge_mid) {
  auto p = sand_params<S>(0.01);
  p.gravity[1] = 0;
  p.visc_alpha = 0;
  S s(p);
  std::vector<typename S::Point> pts;
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 12; ++i) pts.emplace_back((i + 0.5) * 0.01, (j + 0.5) * 0.01);
  s.add_soil(pts);
  const double a01 = 0.1, a10 = 0.05;
  for (std::size_t k = 0; k < pts.size(); ++k) s.v()[k] = typename S::Point(a01 * pts[k][1], a10 * pts[k][0]);
  s.invalidate_grid();
  const double dt = 1e-7;
  s.step(dt);
  const double G = p.material.young / (2 * (1 + p.material.poisson));
  const double exact = dt * G * (a01 + a10);
  std::vector<double> err;
  edge_mid.clear();
  for (std::size_t k = 0; k < pts.size(); ++k) {
    err.push_back(std::abs(s.stress()[k](0, 1) - exact) / exact);
    const int i = static_cast<int>(k % 12), j = static_cast<int>(k / 12);
    const bool on_edge = i == 0 || i == 11 || j == 0 || j == 11;
    const bool near_corner = (i < 3 || i > 8) && (j < 3 || j > 8);
    edge_mid.push_back(on_edge && !near_corner);
  }
  return err;
}
}  // namespace

// Bonet & Lok 1999: the corrected gradient is exact for a linear field wherever the
// kernel moment is invertible, also at a free surface, where the plain SPH gradient
// of a half support is about half the true one.
TEST_CASE("option::GradientCorrection gives the exact gradient of a linear field at a free surface") {
  std::vector<bool> edge;
  const auto plain = affine_shear_error<Solver2<exec::Serial, soil::LinearElastic>>(edge);
  const auto corr = affine_shear_error<Solver2<exec::Serial, soil::LinearElastic, soil::option::GradientCorrection>>(edge);
  double plain_edge = 0, corr_edge = 0, corr_all_but_corners = 0;
  for (std::size_t k = 0; k < edge.size(); ++k) {
    if (edge[k]) {
      plain_edge = std::max(plain_edge, plain[k]);
      corr_edge = std::max(corr_edge, corr[k]);
    }
  }
  for (std::size_t k = 0; k < edge.size(); ++k) {
    const int i = static_cast<int>(k % 12), j = static_cast<int>(k / 12);
    if (!((i < 3 || i > 8) && (j < 3 || j > 8))) corr_all_but_corners = std::max(corr_all_but_corners, corr[k]);
  }
  MESSAGE("edge error: plain " << plain_edge << ", corrected " << corr_edge);
  CHECK(plain_edge > 0.1);
  CHECK(corr_edge < 1e-6);
  CHECK(corr_all_but_corners < 1e-6);
}

// A lattice wedge of known shape, h(x) = 0.1 (1 - x / 0.4): the front where it is 2 cm
// thick is at x = 0.32 m. A lattice column holds round(h / dx) particles, so its volume
// height is off by up to dx/2, i.e. the front by dx/2 over the slope 0.25, plus half a bin.
TEST_CASE("deposit_front finds the H0/5 front of a wedge independently of dx") {
  for (double dx : {0.01, 0.005, 0.0025}) {
    std::vector<Vec<double, 2>> x;
    for (double px = dx / 2; px < 0.4; px += dx)
      for (double py = dx / 2; py < 0.1 * (1 - px / 0.4); py += dx) x.emplace_back(px, py);
    const double front = soil::deposit_front<double, 2>(x, dx, 0.02, 0.01);
    MESSAGE("dx " << dx << ": front " << front);
    CHECK(std::abs(front - 0.32) <= 0.5 * dx / 0.25 + 0.005);
  }
  const std::vector<Vec<double, 2>> none;
  auto zero_thickness = [&] { return soil::deposit_front<double, 2>(none, 0.01, 0.0, 0.01); };
  CHECK_THROWS_AS(zero_thickness(), std::invalid_argument);
}

namespace {
/// Positions, velocities, densities and stresses equal to the bit.
template <class A, class B>
void check_same_bits(const A& a, const B& b) {
  REQUIRE(a.size() == b.size());
  int differ = 0;
  for (Index i = 0; i < a.size(); ++i)
    differ += !(a.x()[i] == b.x()[i] && a.v()[i] == b.v()[i] && a.rho()[i] == b.rho()[i] &&
                a.stress()[i] == b.stress()[i]);
  CHECK(differ == 0);
}

/// Positions, velocities, densities and stresses after `steps` steps with the energy budget
/// off and on must be the same bits: the budget's sweeps (Track) only add to its own arrays.
template <class S>
void check_budget_reads_only(bool consistent_walls) {
  const S off = collapse_steps<S>(80, false, consistent_walls);
  const S on = collapse_steps<S>(80, true, consistent_walls);
  check_same_bits(off, on);
  // And the budget did run: the soil fell, so gravity worked.
  CHECK(on.energy_channels().gravity_work > 0);
}
}  // namespace

TEST_CASE("the energy budget leaves the step's bits alone (momentum and stress sweeps, both wall kinds)") {
  using Plain = Solver2<exec::Serial>;
  using Art = Solver2<exec::Serial, soil::DruckerPrager<>, soil::option::ArtificialStress, soil::option::Xsph>;
  check_budget_reads_only<Plain>(false);
  check_budget_reads_only<Plain>(true);
  check_budget_reads_only<Art>(false);
  check_budget_reads_only<Art>(true);
}

namespace {
template <class Exec, class... Opt>
void check_cell_sweep(bool consistent_walls) {
  using Lists = Solver2<Exec, soil::DruckerPrager<>, Opt...>;
  using Cells = Solver2<Exec, soil::DruckerPrager<>, Opt..., soil::option::CellSweep>;
  static_assert(Cells::has_cell_sweep && !Lists::has_cell_sweep);
  const int steps = 400;
  auto a = small_collapse<Lists>(steps, 0.01, 1, consistent_walls);
  auto b = small_collapse<Cells>(steps, 0.01, 1, consistent_walls);
  // Several list builds, so the test covers sweeps on a grid that particles have left.
  CHECK(a.rebuilds() >= 3);
  CHECK(b.rebuilds() == a.rebuilds());
  check_same_bits(a, b);
  CHECK(a.neighbor_list().bytes() > 0);
  CHECK(b.neighbor_list().bytes() == 0);
}
}  // namespace

// The cell sweep keeps exactly the candidates a list build keeps, in the same order, so every
// sum is the list sweep's: equal bits after a collapse with several rebuilds, no list memory.
TEST_CASE("option::CellSweep gives the list sweep's bits and holds no lists") {
  check_cell_sweep<exec::Serial>(false);
  check_cell_sweep<exec::Serial>(true);
  check_cell_sweep<exec::Serial, soil::option::ArtificialStress, soil::option::Xsph, soil::option::DensityDiffusion,
                   soil::option::GradientCorrection>(false);
#if defined(SPHDEM_HAVE_TBB)
  check_cell_sweep<exec::Tbb>(false);
#endif
}

namespace {
/// The stored records against RecordOnTheFly with CellSweep (the smallest layout): the same
/// sums to the bit, with the energy budget on (its stress work reads the records too). (The
/// Thrust-on-TBB suite checks RecordOnTheFly with the lists; one type each keeps CI's build short.)
template <class Exec, class... Opt>
void check_records_on_the_fly(bool consistent_walls) {
  using Stored = Solver2<Exec, soil::DruckerPrager<>, Opt...>;
  using Lean = Solver2<Exec, soil::DruckerPrager<>, Opt..., soil::option::RecordOnTheFly, soil::option::CellSweep>;
  static_assert(Stored::stores_records && !Lean::stores_records);
  const auto a = collapse_steps<Stored>(300, true, consistent_walls);
  const auto b = collapse_steps<Lean>(300, true, consistent_walls);
  CHECK(a.rebuilds() >= 2);
  check_same_bits(a, b);
  const auto &ea = a.energy_channels(), &eb = b.energy_channels();
  CHECK(ea.plastic == eb.plastic);
  CHECK(ea.viscosity == eb.viscosity);
  CHECK(ea.stress_work_constitutive == eb.stress_work_constitutive);
  CHECK(ea.stress_work_constitutive_walls == eb.stress_work_constitutive_walls);
  CHECK(ea.plastic != 0.0);  // the budget ran and the soil yielded
}
}  // namespace

// Each pair rebuilds its neighbour's record with the record pass's own arithmetic, so nothing
// changes but the memory: equal bits after a collapse with rebuilds, plain and with every option.
TEST_CASE("option::RecordOnTheFly gives the stored records' bits") {
  check_records_on_the_fly<exec::Serial>(false);
  check_records_on_the_fly<exec::Serial>(true);
  check_records_on_the_fly<exec::Serial, soil::option::ArtificialStress, soil::option::Xsph,
                           soil::option::DensityDiffusion, soil::option::GradientCorrection>(false);
}
