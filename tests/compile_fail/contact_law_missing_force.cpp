// expect: sphdem contact law: provide .template <class Real> SPHDEM_INLINE static Vec<Real, 3> force\(const Params<Real>&
// A user contact law whose force has the wrong arguments (no tangential spring) given to the
// rigid-body system: the contact law contract names the signature it must have.
#include "sphdem/core/macros.hpp"
#include "sphdem/dem/contact_input.hpp"
#include "sphdem/dem/rigid_body_system.hpp"
#include "sphdem/exec/serial.hpp"

struct SpringOnly {
  static constexpr bool enabled = true;
  template <class Real>
  struct Params {
    Real k = 0;
  };
  template <class Real>
  static Params<Real> make_params() { return {Real(1e6)}; }
  template <class Real>
  SPHDEM_INLINE static sphdem::Vec<Real, 3> force(const Params<Real>& p, const sphdem::dem::ContactInput<Real>& c) {
    return c.normal * (p.k * c.overlap);
  }
};

using Sys = sphdem::dem::RigidBodySystem<SpringOnly, sphdem::exec::Serial, double>;
int main() { return static_cast<int>(sizeof(Sys)); }
