// The device code path (Thrust backend) compiled by g++ on Thrust's TBB system.
#include "backend_suite.hpp"
#include "sphdem/exec/serial.hpp"
#include "sphdem/exec/thrust.hpp"

using namespace sphdem;

TEST_CASE_TEMPLATE("thrust cell grid equals brute force", Real, float, double) {
  suite::check_grid_equals_brute_force<exec::Thrust, Real, 2>();
  suite::check_grid_equals_brute_force<exec::Thrust, Real, 3>();
}

TEST_CASE("thrust and serial density summation agree to round-off") {
  const auto a = suite::sample_density<exec::Serial, kernel::WendlandC2<3, double>, double, 3>(20, 5);
  const auto b = suite::sample_density<exec::Thrust, kernel::WendlandC2<3, double>, double, 3>(20, 5);
  REQUIRE(a.size() == b.size());
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]) / a[i]);
  CHECK(worst <= 1e-14);
  CHECK(std::string(exec::Thrust::name).size() > 0);
}

// BasicThrust<true>: on the TBB system the same calls as exec::Thrust (the CUDA build times it).
TEST_CASE("thrust async cell grid equals brute force, density as exec::Thrust") {
  suite::check_grid_equals_brute_force<exec::ThrustAsync, double, 3>();
  const auto a = suite::sample_density<exec::Thrust, kernel::WendlandC2<3, double>, double, 3>(20, 5);
  const auto b = suite::sample_density<exec::ThrustAsync, kernel::WendlandC2<3, double>, double, 3>(20, 5);
  CHECK(a == b);
}
