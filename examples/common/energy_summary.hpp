#pragma once
// summary.json keys of the energy budget (energy_report.hpp). A key the driver already wrote
// with its own meaning (slope_house's max_speed_mps) keeps it; every number is also under
// "energy".
#include <cmath>
#include <cstdio>
#include <string>

#include "energy_report.hpp"
#include "sphdem/io/summary.hpp"

namespace energy_report {

inline void write_keys(sphdem::io::Summary& sum, const Numbers& n) {
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  const auto& c = n.last.channels;
  nlohmann::json e = {{"energy_balance_error", num(n.balance_error)},
                      {"energy_scale_j", n.energy_scale_j},
                      {"max_residual_j", n.max_residual_j},
                      {"max_speed_mps", n.max_speed_mps},
                      {"speed_bound_mps", num(n.speed_bound_mps)},
                      {"leaked_particles", n.leaked_particles},
                      {"min_dissipation_channel_j", n.min_dissipation_channel_j},
                      {"final_residual_j", n.last.residual},
                      {"plastic_j", c.plastic},
                      {"viscosity_j", c.viscosity},
                      {"wall_repulsion_j", c.wall_repulsion},
                      {"damping_j", c.damping},
                      {"artificial_stress_j", c.artificial_stress},
                      {"xsph_j", c.xsph},
                      {"coupling_work_soil_j", n.last.coupling_work_soil},
                      {"coupling_work_bodies_j", n.last.coupling_work_bodies},
                      {"coupling_dissipated_j", n.last.coupling_dissipated},
                      {"contact_elastic_j", n.last.dem.elastic},
                      {"contact_damping_j", n.last.dem.damping_dissipated},
                      {"contact_friction_j", n.last.dem.friction_dissipated},
                      {"stress_work_momentum_j", c.stress_work_momentum},
                      {"stress_work_constitutive_j", c.stress_work_constitutive},
                      {"stress_work_momentum_walls_j", c.stress_work_momentum_walls},
                      {"stress_work_constitutive_walls_j", c.stress_work_constitutive_walls},
                      {"stress_work_constitutive_bodies_j", c.stress_work_constitutive_bodies},
                      {"gravity_work_j", c.gravity_work}};
  sum["energy"] = e;
  for (const char* k : {"energy_balance_error", "max_speed_mps", "speed_bound_mps", "leaked_particles"})
    if (!sum.data().contains(k)) sum[k] = e[k];
}

/// Writes summary["gates"] (value, limit, pass for each check, "passed") and returns the broken
/// checks in words, empty when the run passed. A NaN counts as broken.
inline std::string write_gates(sphdem::io::Summary& sum, const Numbers& n, const Gates& g) {
  std::string broken;
  auto check = [&](const char* name, double value, double limit, bool pass, const char* words) {
    sum["gates"][name] = {{"value", value}, {"limit", limit}, {"pass", pass}};
    if (pass) return;
    char line[200];
    std::snprintf(line, sizeof line, "%s%s %.4g > %.4g", broken.empty() ? "" : "; ", words, value, limit);
    broken += line;
  };
  const double vmax_limit = g.speed_factor * n.speed_bound_mps;
  check("max_speed_mps", n.max_speed_mps, vmax_limit, n.max_speed_mps <= vmax_limit, "max speed [m/s]");
  check("leaked_particles", double(n.leaked_particles), 0.0, n.leaked_particles == 0, "leaked particles");
  check("energy_balance_error", n.balance_error, g.max_balance_error, n.balance_error <= g.max_balance_error,
        "energy balance error");
  sum["gates"]["passed"] = broken.empty();
  sum["gates"]["enforced"] = g.enforce;
  return broken;
}

/// After the summary is written: a broken check is reported on stderr, and with `enforce` the
/// driver's exit status becomes kGateFailure.
inline int gate_status(const char* driver, const std::string& broken, const Gates& g) {
  if (broken.empty()) return 0;
  std::fprintf(stderr, "%s: physical check %s: %s\n", driver, g.enforce ? "failed" : "failed (not enforced)",
               broken.c_str());
  return g.enforce ? kGateFailure : 0;
}

}  // namespace energy_report
