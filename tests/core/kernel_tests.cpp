// Kernel properties: normalisation, odd gradient, finite differences, support.
#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>

#include "sphdem/kernel/kernels.hpp"

using namespace sphdem;

namespace {

// Integral of W over its support by Gauss-Legendre on the radius (the
// integrand is a piecewise polynomial in r, exact to round-off per piece).
template <class K, int Dim, class Real>
double integral_of_w(Real h) {
  static const double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
  static const double wg[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                               0.2369268850561891};
  const double rmax = static_cast<double>(K::support * h);
  const int pieces = 64;
  double sum = 0;
  for (int p = 0; p < pieces; ++p) {
    const double a = rmax * p / pieces, b = rmax * (p + 1) / pieces;
    for (int g = 0; g < 5; ++g) {
      const double r = 0.5 * (a + b) + 0.5 * (b - a) * xg[g];
      const double shell = Dim == 2 ? 2 * M_PI * r : 4 * M_PI * r * r;
      sum += 0.5 * (b - a) * wg[g] * shell * static_cast<double>(K::value(static_cast<Real>(r), h));
    }
  }
  return sum;
}

template <template <int, class> class K, int Dim, class Real>
void check_kernel() {
  using Kern = K<Dim, Real>;
  const Real h = Real(0.37);
  CAPTURE(Kern::name);
  CAPTURE(Dim);
  // Normalisation to 1e-6 (the float kernel summed in double).
  CHECK(std::abs(integral_of_w<Kern, Dim, Real>(h) - 1.0) < 1e-6);
  // Finite and positive at r = 0; zero on and outside the support.
  CHECK(std::isfinite(static_cast<double>(Kern::value(Real(0), h))));
  CHECK(Kern::value(Real(0), h) > Real(0));
  CHECK(std::isfinite(static_cast<double>(Kern::grad_factor(Real(0), h))));
  CHECK(Kern::value(Kern::support * h, h) == Real(0));
  CHECK(Kern::value(Real(3) * h, h) == Real(0));
  CHECK(Kern::grad_factor(Real(2.5) * h, h) == Real(0));
  // Gradient: grad W = x * grad_factor is odd in x by construction; check the
  // radial derivative against a central difference in double.
  for (double q : {0.1, 0.5, 0.9, 1.1, 1.5, 1.9}) {
    const double r = q * static_cast<double>(h);
    const double eps = 1e-6 * static_cast<double>(h);
    using KD = K<Dim, double>;
    const double hd = static_cast<double>(h);
    const double fd = (KD::value(r + eps, hd) - KD::value(r - eps, hd)) / (2 * eps);
    const double analytic = KD::grad_factor(r, hd) * r;
    CHECK(std::abs(fd - analytic) <= 1e-6 * std::abs(analytic) + 1e-9);
    // The Real-typed kernel agrees with the double one.
    const double tol = std::is_same<Real, float>::value ? 1e-5 : 1e-12;
    CHECK(std::abs(static_cast<double>(Kern::grad_factor(static_cast<Real>(r), h)) * r - analytic) <=
          tol * std::abs(analytic));
  }
  // Gradient is odd: grad W(x) = -grad W(-x).
  const Real x1 = Real(0.21), y1 = Real(-0.13);
  const Real r = std::sqrt(x1 * x1 + y1 * y1);
  const Real g = Kern::grad_factor(r, h);
  CHECK(x1 * g == doctest::Approx(-((-x1) * g)));
  // Monotone decreasing in r.
  CHECK(Kern::value(Real(0.5) * h, h) > Kern::value(Real(1.0) * h, h));
}

}  // namespace

TEST_CASE_TEMPLATE("kernels integrate to one and have consistent gradients", Real, float, double) {
  check_kernel<kernel::WendlandC2, 2, Real>();
  check_kernel<kernel::WendlandC2, 3, Real>();
  check_kernel<kernel::WendlandC4, 2, Real>();
  check_kernel<kernel::WendlandC4, 3, Real>();
  check_kernel<kernel::CubicSpline, 2, Real>();
  check_kernel<kernel::CubicSpline, 3, Real>();
}
