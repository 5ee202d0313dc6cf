// The CUDA backend: the same suite, compiled by nvcc, run on the GPU machine.
#include "backend_suite.hpp"
#include "sphdem/exec/serial.hpp"
#include "sphdem/exec/cuda.hpp"

using namespace sphdem;

TEST_CASE_TEMPLATE("cuda cell grid equals brute force", Real, float, double) {
  suite::check_grid_equals_brute_force<exec::Cuda, Real, 2>();
  suite::check_grid_equals_brute_force<exec::Cuda, Real, 3>();
}

TEST_CASE("cuda and serial density summation agree to round-off") {
  const auto a = suite::sample_density<exec::Serial, kernel::WendlandC2<3, double>, double, 3>(20, 5);
  const auto b = suite::sample_density<exec::Cuda, kernel::WendlandC2<3, double>, double, 3>(20, 5);
  REQUIRE(a.size() == b.size());
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]) / a[i]);
  CHECK(worst <= 1e-14);
  CHECK(std::string(exec::Cuda::name).size() > 0);
}

// exec::CudaAsync: no wait after each launch, reductions' temporaries from the cache; the same
// kernels in the same order, so the same grid and the same density bits as exec::Cuda.
TEST_CASE_TEMPLATE("cuda-async cell grid equals brute force", Real, float, double) {
  suite::check_grid_equals_brute_force<exec::CudaAsync, Real, 2>();
  suite::check_grid_equals_brute_force<exec::CudaAsync, Real, 3>();
}

TEST_CASE("cuda-async density summation equals exec::Cuda's to the bit") {
  const auto a = suite::sample_density<exec::Cuda, kernel::WendlandC2<3, double>, double, 3>(20, 5);
  const auto b = suite::sample_density<exec::CudaAsync, kernel::WendlandC2<3, double>, double, 3>(20, 5);
  REQUIRE(a.size() == b.size());
  CHECK(a == b);
  CHECK(std::string(exec::CudaAsync::name) == "cuda-async");
}
