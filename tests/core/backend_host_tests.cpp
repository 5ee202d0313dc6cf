// Grid and density sweeps on the host backends, and Serial == Tbb.
#include <cmath>

#include "backend_suite.hpp"
#include "sphdem/exec/serial.hpp"
#if defined(SPHDEM_HAVE_TBB)
#include <tbb/task_arena.h>

#include "sphdem/exec/tbb.hpp"
#endif
#if defined(SPHDEM_HAVE_NANOFLANN)
#include "sphdem/neighbor/kdtree.hpp"
#endif

using namespace sphdem;

TEST_CASE_TEMPLATE("serial cell grid equals brute force", Real, float, double) {
  suite::check_grid_equals_brute_force<exec::Serial, Real, 2>();
  suite::check_grid_equals_brute_force<exec::Serial, Real, 3>();
}

TEST_CASE("cell grid refuses bad input") {
  neighbor::CellGrid<exec::Serial, double, 3> grid;
  std::vector<Vec<double, 3>> x(3, Vec<double, 3>::Zero());
  CHECK_THROWS_WITH_AS(grid.build(x, -1.0), doctest::Contains("cell_size must be positive"), std::invalid_argument);
  x[1][2] = std::nan("");
  CHECK_THROWS_WITH_AS(grid.build(x, 0.1), doctest::Contains("not finite"), std::invalid_argument);
}

TEST_CASE("density summation reproduces the lattice density in the interior") {
  // On a regular lattice with h = 2 dx, summation density is within 1 % of the
  // true density for all three kernels (partition of unity of a wide kernel).
  const int mid = (7 * 14 + 7) * 14 + 7;
  CHECK(suite::sample_density<exec::Serial, kernel::WendlandC2<3, double>, double, 3>(14, 3, 2.0, 0.0)[mid] ==
        doctest::Approx(1000.0).epsilon(0.01));
  CHECK(suite::sample_density<exec::Serial, kernel::WendlandC4<3, double>, double, 3>(14, 3, 2.0, 0.0)[mid] ==
        doctest::Approx(1000.0).epsilon(0.01));
  CHECK(suite::sample_density<exec::Serial, kernel::CubicSpline<3, double>, double, 3>(14, 3, 2.0, 0.0)[mid] ==
        doctest::Approx(1000.0).epsilon(0.01));
}

#if defined(SPHDEM_HAVE_TBB)
TEST_CASE_TEMPLATE("tbb cell grid equals brute force", Real, float, double) {
  suite::check_grid_equals_brute_force<exec::Tbb, Real, 2>();
  suite::check_grid_equals_brute_force<exec::Tbb, Real, 3>();
}

TEST_CASE("serial and tbb density summation agree to round-off") {
  const auto a = suite::sample_density<exec::Serial, kernel::WendlandC2<3, double>, double, 3>(20, 5);
  const auto b = suite::sample_density<exec::Tbb, kernel::WendlandC2<3, double>, double, 3>(20, 5);
  REQUIRE(a.size() == b.size());
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]) / a[i]);
  CHECK(worst <= 1e-14);
  const auto a2 = suite::sample_density<exec::Serial, kernel::CubicSpline<2, float>, float, 2>(60, 5);
  const auto b2 = suite::sample_density<exec::Tbb, kernel::CubicSpline<2, float>, float, 2>(60, 5);
  float worst2 = 0;
  for (std::size_t i = 0; i < a2.size(); ++i) worst2 = std::max(worst2, std::abs(a2[i] - b2[i]) / a2[i]);
  CHECK(worst2 <= 1e-6f);
}

TEST_CASE("tbb reductions and scans match serial") {
  const std::size_t n = 100003;
  const double s = exec::Tbb::reduce(n, 0.0, [](int i) { return 1.0 / (1.0 + i); }, exec::Plus{});
  const double t = exec::Serial::reduce(n, 0.0, [](int i) { return 1.0 / (1.0 + i); }, exec::Plus{});
  CHECK(s == doctest::Approx(t).epsilon(1e-12));
  std::vector<int> in(n, 1), out;
  exec::Tbb::exclusive_scan(in, out, 0);
  CHECK(out[n - 1] == static_cast<int>(n - 1));
}

// A restart is compared bit for bit with the run it continues (tests/restart), so a sum must
// not depend on how the threads happened to split the range.
TEST_CASE("tbb reduce gives the same bits in every run and with any thread count") {
  const std::size_t n = 250007;
  // Terms of mixed sign and size: their sum's last bits depend on the order of addition.
  const auto term = [](int i) { return std::sin(0.37 * i) * std::exp(1e-5 * (i % 977)) * (1.0 + 1e7 * (i % 5 == 0)); };
  const auto sum_with = [&](int threads) {
    tbb::task_arena arena(threads);
    double s = 0;
    arena.execute([&] { s = exec::Tbb::reduce(n, 0.0, term, exec::Plus{}); });
    return s;
  };
  const double first = sum_with(2);
  for (int k = 0; k < 20; ++k) REQUIRE(sum_with(2) == first);
  CHECK(sum_with(1) == first);
  CHECK(sum_with(4) == first);
  CHECK(first == doctest::Approx(exec::Serial::reduce(n, 0.0, term, exec::Plus{})).epsilon(1e-12));
}
#endif

#if defined(SPHDEM_HAVE_NANOFLANN)
TEST_CASE("kd-tree radius search equals brute force") {
  const auto pts = suite::random_cloud<double, 3>(2000, 1.0, 21);
  neighbor::KdTree<double, 3> tree(pts);
  const auto brute = suite::brute_neighbors<double, 3>(pts, 0.1);
  for (int i = 0; i < 2000; i += 37) CHECK(tree.within(pts[i], 0.1) == brute[i]);
  const std::vector<Vec<double, 3>> none;
  neighbor::KdTree<double, 3> empty(none);
  CHECK(empty.within(Vec<double, 3>::Zero(), 1.0).empty());
  CHECK(empty.nearest(Vec<double, 3>::Zero()).first == -1);
  CHECK(tree.nearest(pts[5]).first == 5);
}
#endif

namespace {
/// sort_by_key of backend Exec against std::stable_sort on pairs, for keys
/// with many ties and keys using the top byte (all radix passes).
template <class Exec, class K>
void check_sort_by_key_is_stable(std::size_t n, K key_range) {
  std::mt19937_64 rng(n);
  std::vector<K> keys(n);
  std::vector<Index> values(n);
  for (std::size_t i = 0; i < n; ++i) {
    keys[i] = static_cast<K>(rng() % key_range);
    values[i] = static_cast<Index>((i * 7919) % (n ? n : 1));  // not in key order, not monotone
  }
  std::vector<std::pair<K, Index>> ref(n);
  for (std::size_t i = 0; i < n; ++i) ref[i] = {keys[i], values[i]};
  std::stable_sort(ref.begin(), ref.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  Exec::sort_by_key(keys, values);
  bool same = keys.size() == n && values.size() == n;
  for (std::size_t i = 0; same && i < n; ++i) same = keys[i] == ref[i].first && values[i] == ref[i].second;
  CHECK(same);
}

template <class Exec>
void check_host_sorts() {
  check_sort_by_key_is_stable<Exec, std::uint32_t>(0, 10);
  check_sort_by_key_is_stable<Exec, std::uint32_t>(1, 10);
  check_sort_by_key_is_stable<Exec, std::uint32_t>(100000, 1000);
  check_sort_by_key_is_stable<Exec, std::uint32_t>(50000, 0xffffffffu);
  check_sort_by_key_is_stable<Exec, std::uint64_t>(70001, std::uint64_t(1) << 63);
  check_sort_by_key_is_stable<Exec, std::uint64_t>(30000, 3);
}
}  // namespace

TEST_CASE("serial sort_by_key is a stable sort") { check_host_sorts<exec::Serial>(); }
#if defined(SPHDEM_HAVE_TBB)
TEST_CASE("tbb sort_by_key is a stable sort") { check_host_sorts<exec::Tbb>(); }
#endif

TEST_CASE("cell grid visitors: f(j, xj) and slots see the same candidates as f(j)") {
  const auto pts = suite::random_cloud<double, 3>(3000, 1.0, 31);
  neighbor::CellGrid<exec::Serial, double, 3> grid;
  grid.build(pts, 0.1);
  const auto v = grid.view();
  bool same = true;
  for (int i = 0; i < 3000; i += 13) {
    std::vector<Index> a, b, c;
    v.for_each_candidate(pts[i], [&](Index j) { a.push_back(j); });
    v.for_each_candidate(pts[i], [&](Index j, const Vec<double, 3>& xj) {
      b.push_back(j);
      same = same && xj == pts[j];
    });
    v.for_each_candidate_slot(pts[i], [&](Index k) {
      c.push_back(v.sorted_ids[k]);
      same = same && v.sorted_x[k] == pts[v.sorted_ids[k]];
    });
    same = same && !a.empty() && a == b && a == c;
  }
  CHECK(same);
}
