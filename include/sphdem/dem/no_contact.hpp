#pragma once
/// \file
/// \brief The do-nothing contact policy: a scene without rigid bodies.
#include "sphdem/dem/contact_input.hpp"

namespace sphdem::dem {

/// \brief No DEM at all. The coupled solver holds no DEM arrays and runs no DEM sweep
/// (`if constexpr (Contact::enabled)`).
struct NoContact {
  static constexpr bool enabled = false;
  template <class Real>
  struct Params {};
  template <class Real>
  static Params<Real> make_params() { return {}; }
};

}  // namespace sphdem::dem
