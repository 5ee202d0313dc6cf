// The TBB backend part of the study drivers (landslide_types.hpp, BackendScope).
#include <tbb/global_control.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "backend.hpp"

namespace landslide {

BackendScope::BackendScope() {
  const char* env = std::getenv("SPHDEM_THREADS");
  if (!env) return;
  const int n = std::atoi(env);
  if (n < 1) throw std::invalid_argument(std::string("SPHDEM_THREADS must be a positive integer, got '") + env + "'");
  impl_ = new tbb::global_control(tbb::global_control::max_allowed_parallelism, n);
}

BackendScope::~BackendScope() { delete static_cast<tbb::global_control*>(impl_); }

std::string BackendScope::device_name() {
  return "cpu, " + std::to_string(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)) +
         " threads";
}

}  // namespace landslide
