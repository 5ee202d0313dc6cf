#pragma once
/// \file
/// \brief The Cuda execution backend (Thrust on CUDA). Needs nvcc.
#if !defined(__CUDACC__)
#error "sphdem/exec/cuda.hpp needs nvcc: compile this translation unit as CUDA (a .cu file, or LANGUAGE CUDA), or use sphdem::exec::Tbb."
#endif
#include "sphdem/exec/thrust.hpp"

namespace sphdem::exec {
/// \brief The GPU backend: device_vector memory, loops as CUDA kernels.
using Cuda = Thrust;
/// \brief The same kernels with the host not waiting after each launch, and reductions'
/// temporaries reused (exec::BasicThrust<true>): for steps of many small launches.
using CudaAsync = ThrustAsync;
}  // namespace sphdem::exec
