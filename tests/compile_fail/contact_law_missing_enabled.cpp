// expect: sphdem contact law: provide .static constexpr bool enabled. \(true for a law. dem::NoContact has false\)
// A contact law without `enabled`, given to the coupled solver: named at sphdem::Solver's entry.
#include "sphdem/coupling/solver.hpp"
#include "sphdem/exec/serial.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/soil/linear_elastic.hpp"

struct Unflagged {
  template <class Real>
  struct Params {};
};

using S = sphdem::Solver<sphdem::kernel::WendlandC2<3, double>, sphdem::soil::LinearElastic, Unflagged,
                         sphdem::exec::Serial, double, 3>;
int main() { return static_cast<int>(sizeof(S)); }
