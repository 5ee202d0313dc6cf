// The observers of include/sphdem/analysis against cases with a known answer.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "sphdem/analysis/body_motion.hpp"
#include "sphdem/analysis/impact_recorder.hpp"
#include "sphdem/analysis/peaks.hpp"
#include "sphdem/analysis/soil_observables.hpp"
#include "sphdem/analysis/speed_peaks.hpp"
#include "sphdem/dem/hertz_mindlin.hpp"
#include "sphdem/dem/primitives.hpp"
#include "sphdem/dem/rigid_body_system.hpp"
#include "sphdem/exec/serial.hpp"

using namespace sphdem;

TEST_CASE("impact recorder: a free-falling building body records M g (impulse / interval, docs/theory/dem.md)") {
  dem::RigidBodySystem<dem::HertzMindlin<>, exec::Serial, double> sys;
  sys.set_gravity(Eigen::Vector3d(0, 0, -9.81));
  auto b = dem::single_sphere(Eigen::Vector3d(0, 0, 10), 0.1, 2650.0);
  b.building = true;
  sys.add_body(b);
  auto free = dem::single_sphere(Eigen::Vector3d(5, 0, 10), 0.1, 2650.0);  // not recorded
  sys.add_body(free);
  analysis::ImpactRecorder<decltype(sys)> rec(sys, 0.01);
  REQUIRE(rec.buildings() == std::vector<int>{0});
  for (int i = 0; i < 50; ++i) {
    sys.step(1e-3);
    rec.sample(sys.time());
  }
  REQUIRE(rec.history().size() == 5);
  for (const auto& h : rec.history()) {
    CHECK(h[1] == 0);
    CHECK(h[4] == doctest::Approx(-9.81 * b.mass).epsilon(1e-9));  // exact up to round-off
    CHECK(h[5] == doctest::Approx(9.81 * b.mass).epsilon(1e-9));
    for (int c = 6; c < 22; ++c) CHECK(h[c] == 0.0);  // no soil, no contact: load, support, parts 0
  }
  CHECK(rec.peak(analysis::Force::load).force == 0.0);
  CHECK(rec.peak().force == doctest::Approx(9.81 * b.mass).epsilon(1e-9));
  std::size_t cursor = 3, seen = 0;
  rec.for_each_new(cursor, [&](const std::vector<double>&) { ++seen; });
  CHECK(seen == 2);
  CHECK(cursor == 5);
  CHECK(rec.series(0, 0.01).front().first == doctest::Approx(0.0).scale(1));
}

TEST_CASE("impact recorder: the per-step peak and the running mean do not depend on the output interval") {
  // A sphere dropped onto a plane: the bounce lasts a few hundred 1e-5 s steps. The per-step
  // force is M dV/dt over each step (impulse theorem, docs/theory/dem.md) and its running mean
  // over w is M (V(t) - V(t - w)) / w; both follow from the velocity history, to round-off,
  // whatever the output interval. The interval mean is lower the longer the interval.
  auto run = [](double interval) {
    dem::RigidBodySystem<dem::HertzMindlin<>, exec::Serial, double> sys;
    sys.set_gravity(Eigen::Vector3d(0, 0, -9.81));
    auto b = dem::single_sphere(Eigen::Vector3d(0, 0, 0.105), 0.1, 2650.0);
    b.building = true;
    b.young = 1e8;
    b.poisson = 0.25;
    sys.add_body(b);
    sys.add_wall(dem::PlanarWall<double>::make(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()));
    const double dt = 1e-5, w = 2e-3;
    analysis::ImpactRecorder<decltype(sys)> rec(sys, interval, w);
    rec.peaks_after(1e-4);  // leaves out the first ten steps (free fall, M g)
    std::vector<double> t = {0}, vz = {0};
    double step_peak = 0, mean_peak = 0;
    const int n_w = static_cast<int>(std::lround(w / dt));
    for (int i = 0; i < 5000; ++i) {
      sys.step(dt);
      rec.sample(sys.time());
      t.push_back(sys.time());
      vz.push_back(sys.bodies_host()[0].v.z());
      const std::size_t k = t.size() - 1;
      if (t[k] < 1e-4) continue;
      step_peak = std::max(step_peak, b.mass * std::abs(vz[k] - vz[k - 1]) / dt);
      if (static_cast<int>(k) >= n_w) mean_peak = std::max(mean_peak, b.mass * std::abs(vz[k] - vz[k - n_w]) / w);
    }
    CHECK(rec.step_peak().force == doctest::Approx(step_peak).epsilon(1e-9));
    CHECK(rec.mean_peak().force == doctest::Approx(mean_peak).epsilon(1e-9));
    CHECK(step_peak > 5 * b.mass * 9.81);  // the bounce, not the free fall, sets it
    for (std::size_t k = 0; k < rec.history().size(); ++k) CHECK(rec.step_history()[k] >= rec.history()[k][5] * (1 - 1e-12));
    return std::make_pair(rec.step_peak().force, rec.peak().force);
  };
  const auto fine = run(1e-4), coarse = run(5e-3);
  CHECK(fine.first == doctest::Approx(coarse.first).epsilon(1e-12));
  CHECK(coarse.second < 0.8 * fine.second);  // the 5 ms interval mean smears the bounce (0.63x)
}

TEST_CASE("impact recorder: a sphere bouncing on a wall: load 0, net = support + M g in every row and step") {
  // The wall is the ground: its push is support, not load (docs/theory/dem.md "Impact force");
  // the recorder's three forces come from the same kicks, so they add up to round-off.
  dem::RigidBodySystem<dem::HertzMindlin<>, exec::Serial, double> sys;
  const Eigen::Vector3d g(0, 0, -9.81);
  sys.set_gravity(g);
  auto b = dem::single_sphere(Eigen::Vector3d(0, 0, 0.105), 0.1, 2650.0);
  b.building = true;
  b.young = 1e8;
  sys.add_body(b);
  sys.add_wall(dem::PlanarWall<double>::make(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()));
  using Rec = analysis::ImpactRecorder<decltype(sys)>;
  Rec rec(sys, 1e-3, 2e-3);  // it lands after 32 ms, the bounce lasts a few ms
  for (int i = 0; i < 6000; ++i) {
    sys.step(1e-5);
    rec.sample(sys.time());
  }
  REQUIRE(rec.history().size() == 60);
  const int n = Rec::column(analysis::Force::net), l = Rec::column(analysis::Force::load),
            s = Rec::column(analysis::Force::support);
  for (const auto& h : rec.history()) {
    for (int d = 0; d < 4; ++d) CHECK(h[l + d] == 0.0);
    for (int d = 0; d < 3; ++d) CHECK(h[n + d] == doctest::Approx(h[s + d] + b.mass * g[d]).scale(b.mass * 9.81).epsilon(1e-9));
  }
  CHECK(rec.step_peak(analysis::Force::load).force == 0.0);
  CHECK(rec.mean_peak(analysis::Force::load).force == 0.0);
  // The bounce: the support's per-step peak exceeds the net's by M g at the same step, within round-off.
  const auto sp = rec.step_peak(analysis::Force::support), np = rec.step_peak();
  CHECK(sp.force > 5 * b.mass * 9.81);
  CHECK(sp.time == np.time);
  CHECK(sp.force - np.force == doctest::Approx(b.mass * 9.81).epsilon(1e-6));
  std::size_t cursor = 0, rows = 0;
  rec.for_each_new_with_steps(cursor, [&](const std::vector<double>& h, const auto& st) {
    CHECK(st[2] >= h[s + 3] * (1 - 1e-12));
    CHECK(st[1] == 0.0);
    ++rows;
  });
  CHECK(rows == 60);
  CHECK(rec.series(0, 0, analysis::Force::support).size() == 60);
}

TEST_CASE("impact recorder: the load's soil and rock parts; the rock part is the rock's lost momentum") {
  // A fixed building under a held external (soil) force, struck by a free rock in free space:
  // load = soil + rock in every row, the soil part is the held force, and the rock part's
  // impulse is the momentum the rock lost (Newton's third law; docs/theory/dem.md "Impact force").
  dem::RigidBodySystem<dem::HertzMindlin<>, exec::Serial, double> sys;
  auto house = dem::single_sphere(Eigen::Vector3d(0, 0, 0), 0.5, 2400.0);
  house.building = true;
  house.fixed = true;
  house.young = 1e8;
  sys.add_body(house);
  auto rock = dem::single_sphere(Eigen::Vector3d(-0.7, 0, 0), 0.1, 2650.0);
  rock.velocity = Eigen::Vector3d(2, 0, 0);
  rock.young = 1e8;
  sys.add_body(rock);
  const Eigen::Vector3d soil_force(300, -40, 25);
  auto& ext = sys.external_force();
  for (std::size_t i = 0; i < ext.size(); ++i) ext[i] = sys.body_of()[i] == 0 ? soil_force : Eigen::Vector3d::Zero();
  using Rec = analysis::ImpactRecorder<decltype(sys)>;
  const double interval = 1e-3, dt = 1e-5;
  Rec rec(sys, interval, 2e-3);
  const Eigen::Vector3d p0 = rock.mass * rock.velocity;
  for (int i = 0; i < 20000; ++i) {
    sys.step(dt);
    rec.sample(sys.time());
  }
  const Eigen::Vector3d p1 = rock.mass * sys.bodies_host()[1].v;
  REQUIRE(p1.x() < 0);  // it bounced
  const int l = Rec::column(analysis::Force::load), so = Rec::column(analysis::Force::soil),
            r = Rec::column(analysis::Force::rock);
  Eigen::Vector3d rock_impulse = Eigen::Vector3d::Zero();
  int struck = 0;
  for (const auto& h : rec.history()) {
    for (int d = 0; d < 3; ++d) {
      CHECK(h[l + d] == doctest::Approx(h[so + d] + h[r + d]).scale(soil_force.norm()).epsilon(1e-12));
      CHECK(h[so + d] == doctest::Approx(soil_force[d]).epsilon(1e-12));
      rock_impulse[d] += h[r + d] * interval;
    }
    if (h[r + 3] > 0) ++struck;
  }
  // The rows the strike spans: Hertz's contact time (Johnson 1985, eq. 11.24) of an elastic
  // sphere on a fixed one, 2.87 (m^2 / (R* E*^2 v))^(1/5) = 8.7 ms, plus at most one partial
  // row at each end (the contact law's damping lengthens it a little).
  const double r_star = 0.1 * 0.5 / 0.6, e_star = 1e8 / (2 * (1 - 0.25 * 0.25));
  const double t_contact = 2.87 * std::pow(rock.mass * rock.mass / (r_star * e_star * e_star * rock.velocity.norm()), 0.2);
  CHECK(struck * interval >= 0.95 * t_contact);
  CHECK(struck * interval <= 1.1 * t_contact + 2 * interval);
  for (int d = 0; d < 3; ++d) CHECK(rock_impulse[d] == doctest::Approx(p0[d] - p1[d]).scale(p0.norm()).epsilon(1e-9));
  CHECK(rec.peak(analysis::Force::soil).force == doctest::Approx(soil_force.norm()).epsilon(1e-12));
  CHECK(rec.step_peak(analysis::Force::rock).force > rec.peak(analysis::Force::rock).force);  // the step resolves the strike
  CHECK(rec.step_peak(analysis::Force::rock).force > 10 * soil_force.norm());
}

TEST_CASE("largest maxima: two peaks at least the separation apart, largest first") {
  // Peaks at t = 1 (5), 1.5 (4: too close to t = 1), 4 (3); plateau ends count once.
  const std::vector<std::pair<double, double>> h = {{0, 0}, {1, 5}, {1.25, 1}, {1.5, 4}, {2, 0}, {4, 3}, {5, 0}};
  const auto p = analysis::largest_maxima(h, 2, 2.0);
  REQUIRE(p.t.size() == 2);
  CHECK(p.t[0] == 1.0);
  CHECK(p.value[0] == 5.0);
  CHECK(p.t[1] == 4.0);
  CHECK(p.value[1] == 3.0);
  CHECK(analysis::largest_maxima({{0, 1}, {1, 2}}, 2, 1.0).t.empty());  // no interior sample
}

TEST_CASE("kth largest and the front ignore a few stray values") {
  CHECK(analysis::kth_largest({1, 9, 3, 7, 5, 2}, 5) == 2);
  CHECK(analysis::kth_largest({4, 8}, 5) == 4);  // fewer than k: the smallest
  CHECK(analysis::kth_largest({}, 5) == 0);
  using P = Eigen::Vector3d;
  std::vector<P> x;
  std::vector<int> kind;
  for (int i = 0; i < 10; ++i) x.emplace_back(i, 0, 0), kind.push_back(soil::kSoil);
  x.emplace_back(100, 0, 0), kind.push_back(soil::kNoSlipWall);  // boundary: never counts
  x.emplace_back(50, 0, -5), kind.push_back(soil::kSoil);        // fell through: not kept
  const auto keep = [](const P& p) { return p.z() >= 0; };
  const auto along_x = [](const P& p) { return p.x(); };
  CHECK(analysis::front(x, kind, keep, along_x, 5) == 5.0);  // 9, 8, 7, 6, 5
  CHECK(analysis::front(x, kind, keep, along_x, 1) == 9.0);
}

TEST_CASE("speed peaks keep each particle's maximum and count the lost ones") {
  using P = Eigen::Vector3d;
  analysis::SpeedPeaks sp;
  const std::vector<int> kind = {soil::kSoil, soil::kSoil, soil::kNoSlipWall};
  const std::vector<P> x = {P(0, 0, 1), P(0, 0, -1), P(0, 0, 1)};
  const auto keep = [](const P& p) { return p.z() > 0; };
  sp.sample(x, std::vector<P>{P(3, 4, 0), P(10, 0, 0), P(7, 0, 0)}, kind, keep);
  sp.sample(x, std::vector<P>{P(1, 0, 0), P(20, 0, 0), P(9, 0, 0)}, kind, keep);
  CHECK(sp.per_particle[0] == 5.0);
  CHECK(sp.per_particle[1] == 0.0);  // lost both times
  CHECK(sp.per_particle[2] == 0.0);  // boundary
  CHECK(sp.max == 5.0);
  CHECK(sp.lost == 1);
  sp.include(6.0);
  CHECK(sp.max == 6.0);
}

TEST_CASE("body force peaks: peaks every step, rows every interval") {
  analysis::BodyForcePeaks fp({2, 7}, 0.1);
  int rows = 0;
  for (int i = 0; i <= 10; ++i) {
    const double t = 0.025 * i;  // rows due at 0, 0.1, 0.2
    fp.sample(t, [&](int id) { return Eigen::Vector3d(id == 2 ? t : 1.0 - t, 0, 0); }, [&](std::size_t, const Eigen::Vector3d&) { ++rows; });
  }
  CHECK(rows == 2 * 3);
  CHECK(fp.peak()[0] == doctest::Approx(0.25));
  CHECK(fp.peak_time()[0] == doctest::Approx(0.25));
  CHECK(fp.peak()[1] == doctest::Approx(1.0));
  CHECK(fp.peak_time()[1] == 0.0);
}

TEST_CASE("body motion: tilt about a horizontal axis and displacement") {
  dem::BodyState<double> a, b;
  a.x = Eigen::Vector3d(1, 2, 3);
  b.x = Eigen::Vector3d(4, 6, 3);
  const double ang = 30 * M_PI / 180;
  b.q = dem::Quat<double>{std::cos(ang / 2), std::sin(ang / 2), 0, 0};  // 30 deg about x
  CHECK(analysis::displacement(b, a) == doctest::Approx(5.0));
  CHECK(analysis::tilt_deg(b, a) == doctest::Approx(30.0));
  CHECK(analysis::tilt_from_vertical_deg(b) == doctest::Approx(30.0));
  CHECK(analysis::tilt_from_vertical_deg(a) == doctest::Approx(0.0).scale(1));
}
