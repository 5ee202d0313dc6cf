// Study 1's simulation on exec::Tbb (simulate.hpp).
#include "simulate.hpp"
#include "sphdem/exec/tbb.hpp"

namespace slope_house {
Result simulate_study(const Model& m, const RunSettings& s, const Checkpoint& c) {
  return simulate<sphdem::exec::Tbb>(m, s, c);
}
}  // namespace slope_house
