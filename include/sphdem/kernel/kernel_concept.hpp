#pragma once
/// \file
/// \brief The kernel policy contract, checked at compile time with messages that say what
/// to provide (the solver's entry point instantiates `KernelCheck`).
///
/// A kernel policy (kernels.hpp shows three) is a stateless type with
/// \code
///   template <int Dim, class Real> struct MyKernel {
///     static constexpr Real support = 2;                       // > 0, in units of h
///     static constexpr const char* name = "my_kernel";
///     SPHDEM_INLINE static Real value(Real r, Real h);         // W(r, h)
///     SPHDEM_INLINE static Real grad_factor(Real r, Real h);   // (dW/dr) / r, finite at r = 0
///   };
/// \endcode
/// A kernel written as `template <int Dim, class Real>` must be instantiated with the
/// solver's Dim and Real (a 3D normalisation in a 2D solver is a silent factor of h).
#include <type_traits>
#include <utility>

#include "sphdem/core/detect.hpp"

namespace sphdem::kernel {

namespace detail {
template <class K>
using support_t = decltype(K::support);
/// Valid only when `support` is a constant expression; its value says whether it is > 0.
template <class K>
using support_positive_t = std::bool_constant<(K::support > 0)>;
template <class K>
using name_t = decltype(K::name);
template <class K, class Real>
using value_t = decltype(K::value(std::declval<Real>(), std::declval<Real>()));
template <class K, class Real>
using grad_factor_t = decltype(K::grad_factor(std::declval<Real>(), std::declval<Real>()));

/// Dim and Real of a kernel written as `template <int Dim, class Real>`; unknown otherwise.
template <class K>
struct kernel_shape {
  static constexpr bool known = false;
};
template <template <int, class> class KT, int D, class R>
struct kernel_shape<KT<D, R>> {
  static constexpr bool known = true;
  static constexpr int dim = D;
  using real = R;
};
template <class K, int Dim>
constexpr bool same_dim() {
  if constexpr (kernel_shape<K>::known) return kernel_shape<K>::dim == Dim;
  else return true;
}
template <class K, class Real>
constexpr bool same_real() {
  if constexpr (kernel_shape<K>::known) return std::is_same_v<typename kernel_shape<K>::real, Real>;
  else return true;
}
template <class K>
constexpr bool support_positive() {
  if constexpr (sphdem::detail::is_detected_v<support_positive_t, K>) return support_positive_t<K>::value;
  else return false;
}
}  // namespace detail

/// True when K satisfies the kernel contract for a solver of this Real and Dim (no errors).
template <class K, class Real, int Dim>
inline constexpr bool is_kernel_v = sphdem::detail::is_detected_convertible_v<Real, detail::support_t, K> &&
                                    detail::support_positive<K>() &&
                                    sphdem::detail::is_detected_convertible_v<const char*, detail::name_t, K> &&
                                    sphdem::detail::is_detected_convertible_v<Real, detail::value_t, K, Real> &&
                                    sphdem::detail::is_detected_convertible_v<Real, detail::grad_factor_t, K, Real> &&
                                    detail::same_dim<K, Dim>() && detail::same_real<K, Real>();

/// \brief Instantiating `KernelCheck<K, Real, Dim>::value` reports, one `static_assert` per
/// missing piece, what the kernel K lacks.
template <class K, class Real, int Dim>
struct KernelCheck {
  static_assert(sphdem::detail::is_detected_convertible_v<Real, detail::support_t, K>,
                "sphdem kernel policy: provide `static constexpr Real support` (the support radius in units of h, e.g. 2)");
  static_assert(!sphdem::detail::is_detected_v<detail::support_t, K> || detail::support_positive<K>(),
                "sphdem kernel policy: `support` must be a constant expression > 0 (declare it static constexpr)");
  static_assert(sphdem::detail::is_detected_convertible_v<const char*, detail::name_t, K>,
                "sphdem kernel policy: provide `static constexpr const char* name` (written to run summaries)");
  static_assert(sphdem::detail::is_detected_convertible_v<Real, detail::value_t, K, Real>,
                "sphdem kernel policy: provide `SPHDEM_INLINE static Real value(Real r, Real h)` returning W(r, h)");
  static_assert(sphdem::detail::is_detected_convertible_v<Real, detail::grad_factor_t, K, Real>,
                "sphdem kernel policy: provide `SPHDEM_INLINE static Real grad_factor(Real r, Real h)` returning "
                "(dW/dr) / r, finite at r = 0");
  static_assert(detail::same_dim<K, Dim>(),
                "sphdem kernel policy: the kernel's Dim differs from the solver's Dim (e.g. WendlandC2<3, double> in a 2D solver)");
  static_assert(detail::same_real<K, Real>(),
                "sphdem kernel policy: the kernel's Real differs from the solver's Real (e.g. WendlandC2<2, float> in a double solver)");
  static constexpr bool value = is_kernel_v<K, Real, Dim>;
};

}  // namespace sphdem::kernel
