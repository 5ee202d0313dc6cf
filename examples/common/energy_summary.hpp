#pragma once
// summary.json keys of the energy budget (energy_report.hpp). A key the driver already wrote
// with its own meaning (slope_house's max_speed_mps) keeps it; every number is also under
// "energy".
#include <cmath>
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
                      {"gravity_work_j", c.gravity_work}};
  sum["energy"] = e;
  for (const char* k : {"energy_balance_error", "max_speed_mps", "speed_bound_mps", "leaked_particles"})
    if (!sum.data().contains(k)) sum[k] = e[k];
}

}  // namespace energy_report
