#pragma once
/// \file
/// \brief Umbrella header: the host-portable core of sphdem.
///
/// Backends that need more than a host compiler are included on their own:
/// `sphdem/exec/tbb.hpp` (oneTBB), `sphdem/exec/cuda.hpp` (nvcc),
/// `sphdem/exec/thrust.hpp` (Thrust on its configured device system).
#include "sphdem/core/macros.hpp"
#include "sphdem/core/types.hpp"
#include "sphdem/exec/ops.hpp"
#include "sphdem/exec/serial.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/neighbor/cell_grid.hpp"
#include "sphdem/sph/density_summation.hpp"
#if defined(SPHDEM_HAVE_NANOFLANN)
#include "sphdem/neighbor/kdtree.hpp"
#endif
