// expect: constitutive model: missing `template <class Real> static void update
// A constitutive model without `update` (the stress update the solver calls) is refused
// with the concept check's message, not with an error deep inside the solver.
#include "sphdem/exec/serial.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/soil/solver.hpp"

struct NoUpdate {
  template <class Real>
  struct Params {
    Real young = 1;
  };
  static constexpr bool needs_plastic_strain = false;
  static constexpr const char* name = "no_update";
  template <class Real>
  static void validate(const Params<Real>&) {}
  template <class Real>
  static Real wave_speed(const Params<Real>&, Real) { return 1; }
  template <class Real>
  static Real reference_modulus(const Params<Real>& p) { return p.young; }
};

int main() {
  using S = sphdem::soil::SoilSolver<sphdem::kernel::WendlandC2<2, double>, NoUpdate, sphdem::exec::Serial, double, 2>;
  S::Params p;
  S s(p);
  return static_cast<int>(s.size());
}
