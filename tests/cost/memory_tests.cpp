// What a scene pays for (issue 15 part 4): the bytes of each policy, counted by
// analysis::soil_storage and checked against the heap the solver really holds (Serial), and
// a soil-only scene through the coupled solver with no body: the same arrays, the same heap
// (to a few bytes per scene) and the same positions and stresses, bit for bit.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "measure.hpp"  // heap_counter.hpp: the one translation unit of this binary

#include <type_traits>
#include <utility>

#include "sphdem/coupling/solver.hpp"
#include "sphdem/dem/hertz_mindlin.hpp"
#include "sphdem/dem/no_contact.hpp"
#include "sphdem/exec/serial.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/soil/energy.hpp"
#include "sphdem/soil/solver.hpp"
#if defined(SPHDEM_HAVE_TBB)
#include "sphdem/exec/tbb.hpp"
#endif

namespace {
using namespace sphdem;
using exec::Serial;

template <class Model, class Real, int Dim, class Exec = Serial>
using Soil = soil::SoilSolver<kernel::WendlandC2<Dim, Real>, Model, Exec, Real, Dim>;
template <class Contact, class Real, int Dim, class Exec = Serial>
using Coupled = Solver<kernel::WendlandC2<Dim, Real>, cost::DP, Contact, Exec, Real, Dim>;


template <class Model, class Real, int Dim>
void check_counted_exactly(bool energy) {
  const cost::Measured m = cost::measure<Soil<Model, Real, Dim>>(energy);
  REQUIRE(m.storage.particles > 1000);
  CHECK(m.heap == static_cast<long long>(m.storage.total()));
}

template <class Real, int Dim>
void check_softening_pays_kappa() {
  const cost::Measured plain = cost::measure<Soil<cost::DP, Real, Dim>>(false);
  const cost::Measured soft = cost::measure<Soil<cost::DPSoft, Real, Dim>>(false);
  const cost::Measured mui = cost::measure<Soil<cost::MuI, Real, Dim>>(false);
  const std::size_t n = plain.storage.particles;
  CHECK_FALSE(plain.storage.has("soil.kappa"));
  CHECK_FALSE(mui.storage.has("soil.kappa"));
  CHECK(soft.storage.bytes("soil.kappa") >= n * sizeof(Real));
  // Without softening the solver holds at least kappa's bytes less, and nothing else differs.
  CHECK(soft.storage.total() >= plain.storage.total() + n * sizeof(Real));
  CHECK(soft.storage.total() - soft.storage.bytes("soil.kappa") == plain.storage.total());
  CHECK(mui.storage.total() == plain.storage.total());
}

template <class Real, int Dim>
void check_energy_pays_only_while_on() {
  using P = Vec<Real, Dim>;
  const cost::Measured off = cost::measure<Soil<cost::DP, Real, Dim>>(false);
  const cost::Measured on = cost::measure<Soil<cost::DP, Real, Dim>>(true);
  const std::size_t n = off.storage.particles;
  // On: each term's acceleration, the stress work and the soil's own acceleration per particle.
  const std::size_t need = n * (sizeof(soil::detail::MomentumSplit<Real, Dim>) + sizeof(soil::detail::StressWork<Real>) + sizeof(P));
  CHECK(off.storage.bytes("soil.energy_work") == 0);
  CHECK(on.storage.total() >= off.storage.total() + need);
  CHECK(on.storage.total() - on.storage.bytes("soil.energy_work") == off.storage.total());
}
}  // namespace

template <class Real, int Dim>
void check_consistent_walls_pay_only_while_on() {
  using P = Vec<Real, Dim>;
  using S = Soil<cost::DP, Real, Dim>;
  const cost::Measured off = cost::measure<S>(false);
  const cost::Measured on = cost::measure<S>(false, 3, true);
  const std::size_t n = off.storage.particles;
  CHECK(off.storage.bytes("soil.tw") == 0);
  CHECK(on.storage.bytes("soil.tw") == n * sizeof(P));
  CHECK(on.storage.total() - on.storage.bytes("soil.tw") == off.storage.total());
  CHECK(on.heap == static_cast<long long>(on.storage.total()));
  // Switched off at run time: the array goes at the next step.
  auto p = cost::params<typename S::Params>(cost::scene_dx<Dim>());
  p.consistent_walls = true;
  const long long before = cost::live_heap_bytes().load();
  {
    S s(p);
    cost::build(s);
    s.step(s.stable_dt());
    CHECK(analysis::soil_storage(s).bytes("soil.tw") == n * sizeof(P));
    s.params().consistent_walls = false;
    s.step(s.stable_dt());
    const long long held = cost::live_heap_bytes().load() - before;
    const analysis::Storage st = analysis::soil_storage(s);
    CHECK(st.bytes("soil.tw") == 0);
    CHECK(held == static_cast<long long>(st.total()));
  }
}

TEST_CASE("soil_storage counts every heap byte the soil solver holds") {
  check_counted_exactly<cost::DP, double, 2>(true);
  check_counted_exactly<cost::DPSoft, float, 2>(false);
  check_counted_exactly<cost::DPSoft, float, 3>(true);
  check_counted_exactly<cost::MuI, double, 3>(false);
}

TEST_CASE("a model without softening holds no kappa") {
  check_softening_pays_kappa<double, 2>();
  check_softening_pays_kappa<float, 3>();
}

TEST_CASE("the energy budget's arrays exist only while it is on") {
  check_energy_pays_only_while_on<double, 2>();
  check_energy_pays_only_while_on<float, 3>();
}

TEST_CASE("the consistent walls' traction array exists only while they are on") {
  check_consistent_walls_pay_only_while_on<double, 2>();
  check_consistent_walls_pay_only_while_on<float, 3>();
}

TEST_CASE("a 2D solver stores 2-component vectors") {
  const cost::Measured m2 = cost::measure<Soil<cost::DP, double, 2>>(false);
  const cost::Measured m3 = cost::measure<Soil<cost::DP, double, 3>>(false);
  CHECK(m2.storage.bytes("soil.x") == m2.storage.particles * 2 * sizeof(double));
  CHECK(m2.storage.bytes("soil.v") == m2.storage.particles * 2 * sizeof(double));
  CHECK(m3.storage.bytes("soil.x") == m3.storage.particles * 3 * sizeof(double));
}

TEST_CASE("the work arrays hold no growth slack after the scene is built in several adds") {
  // build_column adds soil, then walls in several calls: each add must size the arrays to n.
  const cost::Measured m = cost::measure<Soil<cost::DP, double, 2>>(false);
  const std::size_t n = m.storage.particles;
  CHECK(m.storage.bytes("soil.accel") == n * sizeof(Vec<double, 2>));
  CHECK(m.storage.bytes("soil.vg") == n * sizeof(Vec<double, 2>));
  CHECK(m.storage.bytes("soil.mu_max") == n * sizeof(double));
  CHECK(m.storage.bytes("soil.rec") == n * sizeof(sph::terms::Record<double, 2>));
}

TEST_CASE("the coupled solver with no body holds the soil solver's arrays and no more") {
  SUBCASE("NoContact: the same heap to the byte") {
    const cost::Measured a2 = cost::measure<Soil<cost::DP, double, 2>>(false);
    const cost::Measured b2 = cost::measure<Coupled<dem::NoContact, double, 2>>(false);
    CHECK(b2.heap == a2.heap);
    CHECK(b2.storage.total() == a2.storage.total());
    const cost::Measured a3 = cost::measure<Soil<cost::DP, float, 3>>(true);
    const cost::Measured b3 = cost::measure<Coupled<dem::NoContact, float, 3>>(true);
    CHECK(b3.heap == a3.heap);
    CHECK(b3.storage.total() == a3.storage.total());
  }
  SUBCASE("HertzMindlin with no body added: the same soil arrays, a few bytes per scene") {
    const cost::Measured a = cost::measure<Soil<cost::DP, double, 3>>(false, 5);
    const cost::Measured b = cost::measure<Coupled<dem::HertzMindlin<>, double, 3>>(false, 5);
    REQUIRE(a.storage.fields.size() == b.storage.fields.size());
    for (std::size_t i = 0; i < a.storage.fields.size(); ++i) {
      CAPTURE(a.storage.fields[i].name);
      CHECK(b.storage.fields[i].bytes == a.storage.fields[i].bytes);
    }
    // The empty DEM's bookkeeping (one body-chunk offset) but nothing per particle.
    CHECK(b.heap >= a.heap);
    CHECK(b.heap - a.heap <= 64);
  }
}

namespace {
template <class A, class B>
void check_same_steps(int steps) {
  using Sp = std::remove_reference_t<decltype(cost::soil_part(std::declval<A&>()))>;
  const auto p = cost::params<typename Sp::Params>(cost::scene_dx<Sp::dim>());
  A a(p);
  B b(p);
  cost::build(cost::soil_part(a));
  cost::build(cost::soil_part(b));
  for (int k = 0; k < steps; ++k) {
    a.step(a.stable_dt());
    b.step(b.stable_dt());
  }
  CHECK(cost::soil_part(a).steps() == steps);
  CHECK(cost::soil_part(b).time() == cost::soil_part(a).time());
  CHECK(cost::same_bits(cost::soil_part(a), cost::soil_part(b)));
}
}  // namespace

TEST_CASE("a soil-only scene steps to the same bits through the coupled solver with no body") {
  check_same_steps<Soil<cost::DP, double, 2>, Coupled<dem::NoContact, double, 2>>(40);
  check_same_steps<Soil<cost::DP, double, 3>, Coupled<dem::NoContact, double, 3>>(15);
  check_same_steps<Soil<cost::DP, double, 3>, Coupled<dem::HertzMindlin<>, double, 3>>(15);
#if defined(SPHDEM_HAVE_TBB)
  check_same_steps<Soil<cost::DP, double, 3, exec::Tbb>, Coupled<dem::HertzMindlin<>, double, 3, exec::Tbb>>(15);
#endif
}
