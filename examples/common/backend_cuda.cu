// The CUDA backend part of the study drivers (landslide_types.hpp, BackendScope): no
// worker threads to cap; the device name from the runtime.
#include <cuda_runtime.h>

#include <string>

#include "backend.hpp"

namespace landslide {

BackendScope::BackendScope() = default;
BackendScope::~BackendScope() = default;

std::string BackendScope::device_name() {
  int dev = 0;
  cudaDeviceProp prop{};
  if (cudaGetDevice(&dev) != cudaSuccess || cudaGetDeviceProperties(&prop, dev) != cudaSuccess) return "unknown";
  return prop.name;
}

}  // namespace landslide
