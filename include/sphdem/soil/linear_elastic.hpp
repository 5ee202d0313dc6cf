#pragma once
/// \file
/// \brief Linear (Hookean) elasticity: the constitutive policy without plasticity.
#include <cmath>
#include <stdexcept>
#include <string>

#include "sphdem/core/macros.hpp"
#include "sphdem/soil/stress.hpp"

namespace sphdem::soil {

namespace detail {
/// Empty stand-in for per-particle storage a policy does not need.
struct Empty {};

template <class Real>
void check_elastic(Real young, Real poisson, const char* model) {
  if (!(young > Real(0)) || !std::isfinite(static_cast<double>(young)))
    throw std::invalid_argument(std::string(model) + ": young must be positive and finite, got " +
                                std::to_string(static_cast<double>(young)));
  if (!(poisson > Real(-1)) || !(poisson < Real(0.5)))
    throw std::invalid_argument(std::string(model) + ": poisson must be in (-1, 0.5), got " +
                                std::to_string(static_cast<double>(poisson)));
}
}  // namespace detail

/// \brief Linear elasticity (Hooke's law with the Jaumann rate applied by the
/// solver). No plastic state: `needs_plastic_strain == false`.
///
/// A constitutive policy provides (see docs/theory/soil.md):
/// \code
///   template <class Real> struct Params { Real young, poisson; ... };   // trivially copyable
///   static constexpr bool needs_plastic_strain;                         // store kappa per particle?
///   static constexpr const char* name;
///   template <class Real> static void validate(const Params<Real>&);    // host: throws naming the field
///   template <class Real> SPHDEM_INLINE static void return_map(const Params<Real>&, Stress<Real>& trial,
///                                                                Real& kappa, Real dx);
/// \endcode
/// `return_map` receives the elastic trial stress (tension positive) and
/// corrects it in place; kappa is the equivalent plastic shear strain (a dummy
/// when `needs_plastic_strain` is false), dx the particle spacing (used by
/// regularised softening).
struct LinearElastic {
  template <class Real>
  struct Params {
    Real young = Real(0);    ///< Young's modulus E [Pa]
    Real poisson = Real(0);  ///< Poisson's ratio nu
  };
  static constexpr bool needs_plastic_strain = false;
  static constexpr const char* name = "linear_elastic";

  template <class Real>
  static void validate(const Params<Real>& p) { detail::check_elastic(p.young, p.poisson, name); }

  template <class Real>
  SPHDEM_INLINE static void return_map(const Params<Real>&, Stress<Real>&, Real&, Real) {}
};

/// Bulk modulus K = E / (3 (1 - 2 nu)).
template <class P>
SPHDEM_INLINE auto bulk_modulus(const P& p) { return p.young / (3 * (1 - 2 * p.poisson)); }
/// Shear modulus G = E / (2 (1 + nu)).
template <class P>
SPHDEM_INLINE auto shear_modulus(const P& p) { return p.young / (2 * (1 + p.poisson)); }

}  // namespace sphdem::soil
