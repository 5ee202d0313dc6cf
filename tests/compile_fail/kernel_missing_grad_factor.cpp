// expect: sphdem kernel policy: provide .SPHDEM_INLINE static Real grad_factor\(Real r, Real h\).
// A user kernel without grad_factor given to the soil solver: the contract names the missing
// function instead of an error deep inside the momentum sweep.
#include "sphdem/core/macros.hpp"
#include "sphdem/exec/serial.hpp"
#include "sphdem/soil/linear_elastic.hpp"
#include "sphdem/soil/solver.hpp"

template <int Dim, class Real>
struct NoGradient {
  static constexpr Real support = 2;
  static constexpr const char* name = "no_gradient";
  SPHDEM_INLINE static Real value(Real r, Real h) { return r < 2 * h ? Real(1) : Real(0); }
};

using S = sphdem::soil::SoilSolver<NoGradient<2, double>, sphdem::soil::LinearElastic, sphdem::exec::Serial, double, 2>;
int main() { return static_cast<int>(sizeof(S)); }
