// Study 1's simulation on exec::Cuda (simulate.hpp): the same code as simulate_tbb.cpp.
#include "simulate.hpp"
#include "sphdem/exec/cuda.hpp"

namespace slope_house {
Result simulate_study(const Model& m, const RunSettings& s, const Checkpoint& c) {
#if defined(SPHDEM_CUDA_ASYNC_DRIVERS)
  return simulate<sphdem::exec::CudaAsync>(m, s, c);  // CMake SPHDEM_CUDA_ASYNC_DRIVERS=ON
#else
  return simulate<sphdem::exec::Cuda>(m, s, c);
#endif
}
}  // namespace slope_house
