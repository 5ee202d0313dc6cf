#pragma once
/// \file
/// \brief SPH smoothing kernels: Wendland C2, Wendland C4, cubic B-spline.
///
/// A kernel policy is a stateless type with
/// \code
///   template <int Dim, class Real> struct MyKernel {
///     static constexpr Real support = 2;          // support radius in units of h
///     SPHDEM_INLINE static Real value(Real r, Real h);        // W(r, h)
///     SPHDEM_INLINE static Real grad_factor(Real r, Real h);  // (dW/dr) / r
///   };
/// \endcode
/// so that grad_i W_ij = x_ij * grad_factor(r_ij, h), finite at r = 0.
/// The kernels here also give norm(h), value_n and grad_factor_n (the same arithmetic with the
/// normalisation and h^2 passed in), which kernel::At uses to compute those once per particle.
/// Normalisations and derivations: docs/theory/kernels.md.
#include <cmath>
#include <type_traits>

#include "sphdem/core/macros.hpp"

namespace sphdem::kernel {

namespace detail {
template <int Dim, class Real>
SPHDEM_INLINE Real pi_h_power(Real h) {
  const Real pi = Real(3.14159265358979323846);
  return Dim == 2 ? pi * h * h : (Dim == 3 ? pi * h * h * h : h);
}
}  // namespace detail

/// \brief Wendland C2 (Wendland 1995), the kernel of Su et al. 2026. Support 2h.
/// \tparam Dim 2 or 3. \tparam Real float or double.
template <int Dim, class Real>
struct WendlandC2 {
  static_assert(Dim == 2 || Dim == 3, "WendlandC2 is defined for Dim = 2 or 3");
  static constexpr Real support = Real(2);
  static constexpr const char* name = "wendland_c2";
  SPHDEM_INLINE static Real alpha(Real h) {
    return (Dim == 2 ? Real(7) / Real(4) : Real(21) / Real(16)) / detail::pi_h_power<Dim>(h);
  }
  SPHDEM_INLINE static Real norm(Real h) { return alpha(h); }
  SPHDEM_INLINE static Real value(Real r, Real h) { return value_n(r, h, alpha(h)); }
  SPHDEM_INLINE static Real grad_factor(Real r, Real h) { return grad_factor_n(r, h, h * h, alpha(h)); }
  /// With a = norm(h) and h2 = h * h given (kernel::At: once per particle, not per pair).
  SPHDEM_INLINE static Real value_n(Real r, Real h, Real a) {
    const Real q = r / h;
    if (q >= Real(2)) return Real(0);
    const Real t = Real(1) - Real(0.5) * q;
    const Real t2 = t * t;
    return a * t2 * t2 * (Real(2) * q + Real(1));
  }
  SPHDEM_INLINE static Real grad_factor_n(Real r, Real h, Real h2, Real a) {
    const Real q = r / h;
    if (q >= Real(2)) return Real(0);
    const Real t = Real(1) - Real(0.5) * q;
    return Real(-5) * a * t * t * t / h2;
  }
};

/// \brief Wendland C4 (Wendland 1995). Support 2h; smoother, wider effective support.
template <int Dim, class Real>
struct WendlandC4 {
  static_assert(Dim == 2 || Dim == 3, "WendlandC4 is defined for Dim = 2 or 3");
  static constexpr Real support = Real(2);
  static constexpr const char* name = "wendland_c4";
  SPHDEM_INLINE static Real alpha(Real h) {
    return (Dim == 2 ? Real(9) / Real(4) : Real(495) / Real(256)) / detail::pi_h_power<Dim>(h);
  }
  SPHDEM_INLINE static Real norm(Real h) { return alpha(h); }
  SPHDEM_INLINE static Real value(Real r, Real h) { return value_n(r, h, alpha(h)); }
  SPHDEM_INLINE static Real grad_factor(Real r, Real h) { return grad_factor_n(r, h, h * h, alpha(h)); }
  SPHDEM_INLINE static Real value_n(Real r, Real h, Real a) {
    const Real q = r / h;
    if (q >= Real(2)) return Real(0);
    const Real t = Real(1) - Real(0.5) * q;
    const Real t3 = t * t * t;
    return a * t3 * t3 * (Real(35) / Real(12) * q * q + Real(3) * q + Real(1));
  }
  SPHDEM_INLINE static Real grad_factor_n(Real r, Real h, Real h2, Real a) {
    const Real q = r / h;
    if (q >= Real(2)) return Real(0);
    const Real t = Real(1) - Real(0.5) * q;
    const Real t5 = t * t * t * t * t;
    return Real(-14) / Real(3) * a * t5 * (Real(1) + Real(2.5) * q) / h2;
  }
};

/// \brief Cubic B-spline (Monaghan & Lattanzio 1985). Support 2h.
template <int Dim, class Real>
struct CubicSpline {
  static_assert(Dim == 2 || Dim == 3, "CubicSpline is defined for Dim = 2 or 3");
  static constexpr Real support = Real(2);
  static constexpr const char* name = "cubic_spline";
  SPHDEM_INLINE static Real sigma(Real h) {
    return (Dim == 2 ? Real(10) / Real(7) : Real(1)) / detail::pi_h_power<Dim>(h);
  }
  SPHDEM_INLINE static Real norm(Real h) { return sigma(h); }
  SPHDEM_INLINE static Real value(Real r, Real h) { return value_n(r, h, sigma(h)); }
  SPHDEM_INLINE static Real grad_factor(Real r, Real h) { return grad_factor_n(r, h, h * h, sigma(h)); }
  SPHDEM_INLINE static Real value_n(Real r, Real h, Real a) {
    const Real q = r / h;
    if (q >= Real(2)) return Real(0);
    if (q < Real(1)) return a * (Real(1) - Real(1.5) * q * q + Real(0.75) * q * q * q);
    const Real t = Real(2) - q;
    return a * Real(0.25) * t * t * t;
  }
  SPHDEM_INLINE static Real grad_factor_n(Real r, Real h, Real h2, Real a) {
    const Real q = r / h;
    if (q >= Real(2)) return Real(0);
    if (q < Real(1)) return a * (Real(-3) + Real(2.25) * q) / h2;
    const Real t = Real(2) - q;
    return Real(-0.75) * a * t * t / (q * h * h);
  }
};

/// \brief Kernel K at one smoothing length: value(r) and grad_factor(r) with the normalisation
/// and h^2 computed once (the same bits as K::value(r, h), K::grad_factor(r, h)). A kernel
/// without norm / value_n / grad_factor_n (a user's) is called as it is.
template <class K, class Real, class = void>
struct At {
  Real h;
  SPHDEM_INLINE explicit At(Real h_) : h(h_) {}
  SPHDEM_INLINE Real value(Real r) const { return K::value(r, h); }
  SPHDEM_INLINE Real grad_factor(Real r) const { return K::grad_factor(r, h); }
};
template <class K, class Real>
struct At<K, Real, std::void_t<decltype(K::norm(Real(1))), decltype(K::value_n(Real(1), Real(1), Real(1))),
                               decltype(K::grad_factor_n(Real(1), Real(1), Real(1), Real(1)))>> {
  Real h, h2, a;
  SPHDEM_INLINE explicit At(Real h_) : h(h_), h2(h_ * h_), a(K::norm(h_)) {}
  SPHDEM_INLINE Real value(Real r) const { return K::value_n(r, h, a); }
  SPHDEM_INLINE Real grad_factor(Real r) const { return K::grad_factor_n(r, h, h2, a); }
};

}  // namespace sphdem::kernel
