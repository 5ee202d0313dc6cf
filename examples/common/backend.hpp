#pragma once
// The one thing of a study driver that differs between its TBB and CUDA builds.
#include <string>

namespace landslide {

/// The backend part a driver links (backend_tbb.cpp or backend_cuda.cu): the TBB thread
/// cap from SPHDEM_THREADS=n (several runs side by side; a no-op on CUDA) and the device
/// name for summary.json.
struct BackendScope {
  BackendScope();
  ~BackendScope();
  BackendScope(const BackendScope&) = delete;
  BackendScope& operator=(const BackendScope&) = delete;
  static std::string device_name();

 private:
  void* impl_ = nullptr;
};

}  // namespace landslide
