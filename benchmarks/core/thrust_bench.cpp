// Grid build and density sweep through the device code path (Thrust backend),
// compiled by g++ on Thrust's TBB device system.
#include "bench_sweeps.hpp"
#include "sphdem/exec/thrust.hpp"

namespace bench {
void register_thrust_sweeps() { register_sweeps<sphdem::exec::Thrust>(); }
}  // namespace bench
