#pragma once
// Exit statuses the drivers share beyond io::run_driver's (0 done, 2 error, 128 + signal).

namespace energy_report {

/// A run that finished, wrote every output, but broke a physical check (summary's "gates").
inline constexpr int kGateFailure = 3;

}  // namespace energy_report
