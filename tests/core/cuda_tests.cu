// The CUDA backend: the same suite, compiled by nvcc, run on the GPU machine.
#include "backend_suite.hpp"
#include "sphdem/exec/serial.hpp"
#include "sphdem/exec/cuda.hpp"
#include "sphdem/soil/records.hpp"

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

// The card reads a momentum record in 16-byte loads (soil/records.hpp): the same bytes as a
// plain copy, for every record layout the solver instantiates.
template <class Real, int Dim>
void check_wide_record_load() {
  using R = sph::terms::Record<Real, Dim>;
  static_assert(sizeof(R) % 16 == 0 && alignof(R) == 16);
  const int n = 257;
  std::vector<R> host(n);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < Dim * Dim; ++k) host[i].s.data()[k] = Real(0.1) * i + Real(k) / Real(3);
    for (int k = 0; k < Dim; ++k) host[i].v[k] = -Real(i) / Real(7 + k);
    host[i].m = Real(i) + Real(0.5);
    host[i].rho = Real(2650) - Real(i);
    host[i].vol = host[i].m / host[i].rho;
    host[i].kind = i % 3;
  }
  exec::Cuda::vector<R> in;
  exec::Cuda::from_host(in, host);
  exec::Cuda::vector<R> out(n);
  const R* src = exec::Cuda::ptr(in);
  R* dst = exec::Cuda::ptr(out);
  exec::Cuda::for_each(n, SPHDEM_LAMBDA(int i) { dst[i] = soil::detail::load_wide(src + i); });
  const auto back = exec::Cuda::to_host(out);
  int differ = 0;
  for (int i = 0; i < n; ++i)
    differ += !(back[i].s == host[i].s && back[i].v == host[i].v && back[i].m == host[i].m &&
                back[i].rho == host[i].rho && back[i].vol == host[i].vol && back[i].kind == host[i].kind);
  CHECK(differ == 0);
}

TEST_CASE("the card's 16-byte record loads give the stored records' bits") {
  check_wide_record_load<float, 2>();
  check_wide_record_load<float, 3>();
  check_wide_record_load<double, 2>();
  check_wide_record_load<double, 3>();
}
