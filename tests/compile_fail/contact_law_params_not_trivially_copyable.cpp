// expect: sphdem contact law: .Params<Real>. must be trivially copyable
// Params holding a std::vector cannot be captured into a device loop: refused by name.
#include <vector>

#include "sphdem/core/macros.hpp"
#include "sphdem/dem/contact_input.hpp"
#include "sphdem/dem/rigid_body_system.hpp"
#include "sphdem/exec/serial.hpp"

struct TableLaw {
  static constexpr bool enabled = true;
  template <class Real>
  struct Params {
    std::vector<Real> table;
  };
  template <class Real>
  static Params<Real> make_params() { return {}; }
  template <class Real>
  static sphdem::Vec<Real, 3> force(const Params<Real>&, const sphdem::dem::ContactInput<Real>& c, sphdem::Vec<Real, 3>&) {
    return c.normal;
  }
};

using Sys = sphdem::dem::RigidBodySystem<TableLaw, sphdem::exec::Serial, double>;
int main() { return static_cast<int>(sizeof(Sys)); }
