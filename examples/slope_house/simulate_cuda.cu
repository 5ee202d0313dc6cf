// Study 1's simulation on exec::Cuda (simulate.hpp): the same code as simulate_tbb.cpp.
#include "simulate.hpp"
#include "sphdem/exec/cuda.hpp"

namespace slope_house {
Result simulate_study(const Model& m, const RunSettings& s, const Checkpoint& c) {
  return simulate<sphdem::exec::Cuda>(m, s, c);
}
}  // namespace slope_house
