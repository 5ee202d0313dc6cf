// Study 2 (terrain_landslide) on the GPU: the same driver source, built by nvcc with
// the coupled solver on exec::Cuda (examples/common/landslide.hpp).
#define SPHDEM_LANDSLIDE_CUDA 1
#include "terrain_landslide.cpp"
