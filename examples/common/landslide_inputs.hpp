#pragma once
// The scene keys the landslide studies share, and the summary keys every study ends with.
// Host only (io::Scene parses with toml++, which nvcc does not compile).
#include <cmath>
#include <stdexcept>
#include <string>

#include "backend.hpp"
#include "energy_summary.hpp"
#include "landslide_types.hpp"
#include "sphdem/io/scene.hpp"
#include "sphdem/io/summary.hpp"

namespace landslide {

inline SoilParams soil_params(const io::Scene& s, const SoilDefaults& d, double dx) {
  SoilParams p;
  p.density = s.get<double>("material.density", d.density);
  p.dx = dx;
  p.material.young = s.get<double>("material.young", d.young);
  p.material.poisson = s.get<double>("material.poisson", d.poisson);
  p.material.cohesion = s.get<double>("material.cohesion", d.cohesion);
  p.material.friction_deg = s.get<double>("material.friction_deg", d.friction_deg);
  p.material.dilatancy_deg = s.get<double>("material.dilatancy_deg", d.dilatancy_deg);
  p.material.max_dilation = s.get<double>("material.max_dilation", p.material.max_dilation);
  p.material.softening.cohesion_residual = s.get<double>("material.cohesion_residual", d.cohesion_residual);
  p.material.softening.friction_residual_deg = s.get<double>("material.friction_residual_deg", d.friction_residual_deg);
  p.material.softening.eta_c = s.get<double>("material.softening_eta_c", d.eta_c);
  p.material.softening.eta_phi = s.get<double>("material.softening_eta_phi", d.eta_phi);
  p.visc_alpha = s.get<double>("numerics.visc_alpha", 0.1);
  p.wall_repulsion = s.get<double>("numerics.wall_repulsion", p.wall_repulsion);
  p.wall_repulsion_range = s.get<double>("numerics.wall_repulsion_range", p.wall_repulsion_range);
  // Energy-consistent fixed walls (docs/theory/soil.md, "Boundary"); on in both studies.
  p.consistent_walls = s.get<bool>("numerics.consistent_walls", true);
  p.cfl = s.get<double>("numerics.cfl", 0.2);
  p.h_over_dx = s.get<double>("numerics.h_over_dx", 1.5);
  return p;
}

/// The contact law's Params from contact.restitution, contact.friction and
/// contact.reference_speed (the impact speed at which e holds; the delta^(1/4) law ignores it).
inline Contact::Params<Real> contact_settings(const io::Scene& s, double reference_speed_default) {
  const double restitution = s.get<double>("contact.restitution", 0.5);
  const double friction = s.get<double>("contact.friction", 0.35);
  const double reference_speed = s.get<double>("contact.reference_speed", reference_speed_default);
  return Contact::make_params<Real>(restitution, Contact::friction_type::make_params<Real>(friction), reference_speed);
}

/// The soil-body interface of both studies (coupling.soil_gradient's default; docs/results.md
/// gives the measurements that chose it).
constexpr bool kSoilGradientDefault = true;

inline CouplingChoice coupling_settings(const io::Scene& s, bool soil_gradient_default) {
  CouplingChoice c;
  c.soil_gradient = s.get<bool>("coupling.soil_gradient", soil_gradient_default);
  c.interface_stiffness = s.get<double>("coupling.interface_stiffness", c.soil_gradient ? 0.0 : -1.0);
  if (!std::isfinite(c.interface_stiffness)) throw std::invalid_argument("coupling.interface_stiffness must be finite");
  if (!c.soil_gradient && c.interface_stiffness == 0)
    throw std::invalid_argument(
        "coupling.interface_stiffness = 0 with coupling.soil_gradient = false leaves nothing to hold the soil "
        "off the bodies; set a stiffness (N/m) or soil_gradient = true");
  return c;
}

/// time.*, output.* and the soil, contact and coupling keys; the soil's dx is `dx`.
inline RunSettings run_settings(const io::Scene& s, const SoilDefaults& d, double dx, double t_end, double t_settle,
                                int frames, double force_interval, bool soil_gradient_default,
                                double reference_speed_default) {
  RunSettings r;
  r.t_end = s.get<double>("time.end", t_end);
  r.t_settle = s.get<double>("time.settle", t_settle);
  r.settle_xi = s.get<double>("time.settle_damping", 0.05);
  r.frames = s.get<int>("output.frames", frames);
  r.force_interval = s.get<double>("output.force_interval", force_interval);
  r.force_mean_window = s.get<double>("output.force_mean_window", 0.2);
  // The bodies held while settling jolt for ~0.1 s when released: no impact, left out of the
  // per-step and running-mean peaks (the interval peak, peak_impact_force_n, keeps them).
  r.force_peaks_from = s.get<double>("output.force_peaks_from", 0.5);
  r.stage_timing = s.get<bool>("output.stage_timing", false);
  r.soil = soil_params(s, d, dx);
  r.contact = contact_settings(s, reference_speed_default);
  r.coupling = coupling_settings(s, soil_gradient_default);
  r.out_dir = s.out_dir();
  r.checkpoint = s.checkpoint();
  r.gates.enforce = s.get<bool>("checks.enforce", r.gates.enforce);
  r.gates.speed_factor = s.get<double>("checks.speed_factor", r.gates.speed_factor);
  r.gates.max_balance_error = s.get<double>("checks.max_balance_error", r.gates.max_balance_error);
  return r;
}

/// Checks run_settings' values (after Scene::reject_unknown, so a misspelt key is named first).
inline void validate(const RunSettings& r) {
  if (!(r.t_end > 0)) throw std::invalid_argument("time.end must be > 0");
  if (r.frames < 1) throw std::invalid_argument("output.frames must be >= 1");
  if (!(r.gates.speed_factor >= 1)) throw std::invalid_argument("checks.speed_factor must be >= 1");
  if (!(r.gates.max_balance_error > 0)) throw std::invalid_argument("checks.max_balance_error must be > 0");
  if (!(r.force_mean_window >= 0)) throw std::invalid_argument("output.force_mean_window must be >= 0 s");
  if (!(r.force_peaks_from >= 0)) throw std::invalid_argument("output.force_peaks_from must be >= 0 s");
  if (!(r.deposit.radius > 0)) throw std::invalid_argument("output.deposit_radius must be > 0 m");
  if (!(r.deposit.thickness > 0)) throw std::invalid_argument("output.deposit_thickness must be > 0 m");
}

/// The keys every study's summary.json ends with: sizes, steps, backend, wall time and
/// the throughput (particle-steps per second of the time loop, settling left out).
inline void write_run_keys(io::Summary& summary, const RunStats& r) {
  summary["particles"] = r.particles;
  summary["soil_particles"] = r.soil_particles;
  summary["boundary_particles"] = r.boundary_particles;
  summary["dem_particles"] = r.dem_particles;
  summary["steps"] = r.steps;
  summary["settle_steps"] = r.settle_steps;
  summary["dem_substep_s"] = r.dem_substep_s;
  summary["simulated_s"] = r.simulated_s;
  summary["backend"] = r.backend;
  summary["device"] = BackendScope::device_name();
  summary["scalar"] = "double";
  summary["contact_damping"] = kContactDamping;  // compile-time (landslide_types.hpp)
  summary["wall_s"] = r.loop_wall_s;
  summary["settle_wall_s"] = r.settle_wall_s;
  summary["particle_steps_per_s"] = r.loop_wall_s > 0 ? static_cast<double>(r.particles) * r.steps / r.loop_wall_s : 0.0;
  summary["dem_grid_builds"] = r.dem_grid_builds;
  summary["dem_substep_redos"] = r.dem_substep_redos;
  if (r.stages.on) {
    auto& split = summary["stage_ms_per_step"];
    split = nlohmann::json::object();
    for (const auto& [name, ms] : r.stages.ms_per_step) split[name] = ms;
  }
  energy_report::write_keys(summary, r.energy);
}

}  // namespace landslide
