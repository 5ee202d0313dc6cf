#pragma once
/// \file
/// \brief The constitutive-model policy, checked with readable messages.
///
/// A constitutive model is a stateless type with (Real = float or double):
/// \code
///   template <class Real> struct Params { ... };           // trivially copyable, captured into device code
///   static constexpr bool needs_plastic_strain;            // keep kappa per particle?
///   static constexpr const char* name;
///   template <class Real> static void validate(const Params<Real>&);        // host: throws naming the field
///   template <class Real> SPHDEM_INLINE static void update(const Params<Real>&, PointState<Real>& state,
///                                                          const Stress<Real>& velocity_gradient, Real dt);
///   template <class Real> static Real wave_speed(const Params<Real>&, Real rho0);   // sets the time step [m/s]
///   template <class Real> static Real reference_modulus(const Params<Real>&);      // stiffness scale [Pa]
///   // optional: stored elastic energy per unit volume [J/m3], for the energy budget
///   template <class Real> SPHDEM_INLINE static Real elastic_energy(const Params<Real>&, const Stress<Real>&);
/// \endcode
/// `update` advances the particle's stress (and kappa) over dt from the velocity gradient
/// (3x3, zeros out of plane in 2D); jaumann_elastic_trial and dp_apex_and_scale are helpers
/// for it. `reference_modulus` scales the gravity-loading damping and the coupling's
/// interface spring (Young's modulus for the elastic models).
#include <type_traits>
#include <utility>

#include "sphdem/soil/constitutive.hpp"
#include "sphdem/soil/stress.hpp"

namespace sphdem::soil {

namespace concept_detail {
template <class M, class R, class = void>
struct has_params : std::false_type {};
template <class M, class R>
struct has_params<M, R, std::void_t<typename M::template Params<R>>> : std::true_type {};

template <class M, class R, class = void>
struct has_update : std::false_type {};
template <class M, class R>
struct has_update<M, R,
                  std::void_t<decltype(M::update(std::declval<const typename M::template Params<R>&>(),
                                                 std::declval<PointState<R>&>(), std::declval<const Stress<R>&>(),
                                                 R(0)))>> : std::true_type {};

template <class M, class R, class = void>
struct has_wave_speed : std::false_type {};
template <class M, class R>
struct has_wave_speed<M, R,
                      std::enable_if_t<std::is_convertible_v<decltype(M::wave_speed(
                                                                 std::declval<const typename M::template Params<R>&>(), R(0))),
                                                             R>>> : std::true_type {};

template <class M, class R, class = void>
struct has_reference_modulus : std::false_type {};
template <class M, class R>
struct has_reference_modulus<
    M, R,
    std::enable_if_t<std::is_convertible_v<decltype(M::reference_modulus(std::declval<const typename M::template Params<R>&>())),
                                           R>>> : std::true_type {};

template <class M, class R, class = void>
struct has_validate : std::false_type {};
template <class M, class R>
struct has_validate<M, R, std::void_t<decltype(M::validate(std::declval<const typename M::template Params<R>&>()))>>
    : std::true_type {};

template <class M, class = void>
struct has_flags : std::false_type {};
template <class M>
struct has_flags<M, std::enable_if_t<std::is_same_v<std::remove_cv_t<decltype(M::needs_plastic_strain)>, bool> &&
                                     std::is_convertible_v<decltype(M::name), const char*>>> : std::true_type {};

template <class M, class R, bool = has_params<M, R>::value>
struct params_copyable : std::false_type {};
template <class M, class R>
struct params_copyable<M, R, true> : std::is_trivially_copyable<typename M::template Params<R>> {};

// Each check waits for the one before it, so the first failure is the only message.
template <class M, class R>
constexpr bool check() {
  static_assert(has_params<M, R>::value,
                "constitutive model: missing `template <class Real> struct Params` (its run-time parameters)");
  static_assert(params_copyable<M, R>::value,
                "constitutive model: Params<Real> must be trivially copyable (it is captured into device code)");
  static_assert(has_flags<M>::value,
                "constitutive model: missing `static constexpr bool needs_plastic_strain` or "
                "`static constexpr const char* name`");
  if constexpr (has_params<M, R>::value) {
    static_assert(has_validate<M, R>::value,
                  "constitutive model: missing `template <class Real> static void validate(const Params<Real>&)`");
    static_assert(has_update<M, R>::value,
                  "constitutive model: missing `template <class Real> static void update(const Params<Real>&, "
                  "PointState<Real>&, const Stress<Real>& velocity_gradient, Real dt)`");
    static_assert(has_wave_speed<M, R>::value,
                  "constitutive model: missing `template <class Real> static Real wave_speed(const Params<Real>&, "
                  "Real rho0)`");
    static_assert(has_reference_modulus<M, R>::value,
                  "constitutive model: missing `template <class Real> static Real reference_modulus(const "
                  "Params<Real>&)`");
    return has_validate<M, R>::value && has_update<M, R>::value && has_wave_speed<M, R>::value &&
           has_reference_modulus<M, R>::value && has_flags<M>::value && params_copyable<M, R>::value;
  }
  return false;
}

template <class M, class R, class = void>
struct has_elastic_energy : std::false_type {};
template <class M, class R>
struct has_elastic_energy<
    M, R,
    std::enable_if_t<std::is_convertible_v<decltype(M::elastic_energy(std::declval<const typename M::template Params<R>&>(),
                                                                      std::declval<const Stress<R>&>())),
                                           R>>> : std::true_type {};
}  // namespace concept_detail

/// True when Model reports its stored elastic energy (`elastic_energy(params, stress)`).
template <class Model, class Real>
inline constexpr bool has_elastic_energy = concept_detail::has_elastic_energy<Model, Real>::value;

/// Model's stored elastic energy per unit volume, 0 for a model that stores none (then the
/// energy budget counts all of its stress work as dissipated).
template <class Model, class Real>
SPHDEM_INLINE Real elastic_energy_density(const typename Model::template Params<Real>& p, const Stress<Real>& s) {
  if constexpr (concept_detail::has_elastic_energy<Model, Real>::value) return Model::elastic_energy(p, s);
  else return Real(0);
}

/// True when Model is a constitutive model for scalar Real; `static_assert`s name what is
/// missing. Use: `static_assert(is_constitutive_model<Model, Real>)`.
template <class Model, class Real>
inline constexpr bool is_constitutive_model = concept_detail::check<Model, Real>();

}  // namespace sphdem::soil
