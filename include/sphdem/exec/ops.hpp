#pragma once
/// \file
/// \brief Small device-safe functors for backend reductions.
#include "sphdem/core/macros.hpp"

namespace sphdem::exec {
struct Plus {
  template <class T>
  SPHDEM_INLINE T operator()(const T& a, const T& b) const { return a + b; }
};
struct Max {
  template <class T>
  SPHDEM_INLINE T operator()(const T& a, const T& b) const { return a < b ? b : a; }
};
struct Min {
  template <class T>
  SPHDEM_INLINE T operator()(const T& a, const T& b) const { return b < a ? b : a; }
};
}  // namespace sphdem::exec
