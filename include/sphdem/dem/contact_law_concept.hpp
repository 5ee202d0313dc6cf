#pragma once
/// \file
/// \brief The contact-law contract, checked at compile time with messages that say what to
/// provide (RigidBodySystem and sphdem::Solver instantiate `ContactLawCheck`).
///
/// A contact law (hertz_mindlin.hpp, linear_spring_dashpot.hpp) is a stateless type with
/// \code
///   struct MyContact {
///     static constexpr bool enabled = true;                            // false: no DEM at all (NoContact)
///     template <class Real> struct Params { ... };                     // the law's own; trivially copyable
///     template <class Real> static Params<Real> make_params(...);     // host factory, arguments the law's own
///     template <class Real>
///     SPHDEM_INLINE static Vec<Real, 3> force(const Params<Real>&, const dem::ContactInput<Real>&,
///                                             Vec<Real, 3>& tangential_spring);            // on i, from j
///     // optional: the same force, plus the power it removes and the energy it stores
///     template <class Real>
///     SPHDEM_INLINE static Vec<Real, 3> force_and_power(const Params<Real>&, const dem::ContactInput<Real>&,
///                                                       Vec<Real, 3>& tangential_spring, dem::ContactPower<Real>&);
///   };
/// \endcode
/// A law with `enabled == false` needs nothing else: the coupled solver then holds no DEM.
/// RigidBodySystem and sphdem::Solver take the law's Params; `make_params` is not part of the
/// contract (its arguments are the law's own), but when it can be called without arguments the
/// systems' default constructors use it.
#include <type_traits>
#include <utility>

#include "sphdem/core/detect.hpp"
#include "sphdem/core/types.hpp"
#include "sphdem/dem/contact_input.hpp"
#include "sphdem/dem/energy.hpp"

namespace sphdem::dem {

namespace detail {
template <class C>
using enabled_t = decltype(C::enabled);
/// Valid only when `enabled` is a constant expression.
template <class C>
using enabled_constant_t = std::bool_constant<C::enabled>;
template <class C, class Real>
using params_t = typename C::template Params<Real>;
template <class C, class Real>
using force_t = decltype(C::force(std::declval<const params_t<C, Real>&>(), std::declval<const ContactInput<Real>&>(),
                                  std::declval<Vec<Real, 3>&>()));

template <class C, class Real>
using force_and_power_t =
    decltype(C::force_and_power(std::declval<const params_t<C, Real>&>(), std::declval<const ContactInput<Real>&>(),
                                std::declval<Vec<Real, 3>&>(), std::declval<ContactPower<Real>&>()));

template <class C>
constexpr bool enabled_constant() {
  return sphdem::detail::is_detected_v<enabled_constant_t, C> &&
         sphdem::detail::is_detected_convertible_v<bool, enabled_t, C>;
}
/// Only an enabled law needs Params and force.
template <class C>
constexpr bool needs_law() {
  if constexpr (enabled_constant<C>()) return enabled_constant_t<C>::value;
  else return false;
}
template <class C, class Real>
constexpr bool params_ok() {
  return !needs_law<C>() || sphdem::detail::is_detected_v<params_t, C, Real>;
}
template <class C, class Real>
constexpr bool params_trivial() {
  if constexpr (needs_law<C>() && sphdem::detail::is_detected_v<params_t, C, Real>)
    return std::is_trivially_copyable_v<params_t<C, Real>>;
  else return true;
}
template <class C, class Real>
constexpr bool force_ok() {
  if constexpr (needs_law<C>() && sphdem::detail::is_detected_v<params_t, C, Real>)
    return sphdem::detail::is_detected_convertible_v<Vec<Real, 3>, force_t, C, Real>;
  else return true;
}
}  // namespace detail

/// True when the law reports its power and stored energy (`force_and_power`); RigidBodySystem
/// then accounts them in contact_energy(), else that stays zero.
template <class C, class Real>
inline constexpr bool reports_power_v =
    sphdem::detail::is_detected_convertible_v<Vec<Real, 3>, detail::force_and_power_t, C, Real>;

/// True when C satisfies the contact-law contract (no errors).
template <class C, class Real>
inline constexpr bool is_contact_law_v = detail::enabled_constant<C>() && detail::params_ok<C, Real>() &&
                                         detail::params_trivial<C, Real>() &&
                                         detail::force_ok<C, Real>();

/// \brief Instantiating `ContactLawCheck<C, Real>::value` reports, one `static_assert` per
/// missing piece, what the contact law C lacks.
template <class C, class Real>
struct ContactLawCheck {
  static_assert(detail::enabled_constant<C>(),
                "sphdem contact law: provide `static constexpr bool enabled` (true for a law; dem::NoContact has false)");
  static_assert(detail::params_ok<C, Real>(),
                "sphdem contact law: provide `template <class Real> struct Params` (the law's own parameters, "
                "passed to RigidBodySystem and captured by value into device loops)");
  static_assert(detail::params_trivial<C, Real>(),
                "sphdem contact law: `Params<Real>` must be trivially copyable (it is copied by value into device loops)");
  static_assert(detail::force_ok<C, Real>(),
                "sphdem contact law: provide `template <class Real> SPHDEM_INLINE static Vec<Real, 3> force(const "
                "Params<Real>&, const dem::ContactInput<Real>&, Vec<Real, 3>& tangential_spring)` returning the force on i");
  static constexpr bool value = is_contact_law_v<C, Real>;
};

}  // namespace sphdem::dem
