// expect: sphdem kernel policy: the kernel's Dim differs from the solver's Dim
// A 3D kernel (3D normalisation) in a 2D solver: valid C++ but a silent factor of h; refused.
#include "sphdem/exec/serial.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/soil/linear_elastic.hpp"
#include "sphdem/soil/solver.hpp"

using S = sphdem::soil::SoilSolver<sphdem::kernel::WendlandC2<3, double>, sphdem::soil::LinearElastic,
                                   sphdem::exec::Serial, double, 2>;
int main() { return static_cast<int>(sizeof(S)); }
