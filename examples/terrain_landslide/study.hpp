#pragma once
// Study 2 (terrain_landslide): what passes between the host part of the driver (scene,
// model; terrain_landslide.cpp) and its simulation (simulate.hpp, instantiated once per
// backend in simulate_tbb.cpp and simulate_cuda.cu). nvcc-safe: no toml++ here.
#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "../common/impact_output.hpp"
#include "../common/landslide_types.hpp"
#include "sphdem/dem/body.hpp"
#include "sphdem/geometry/terrain.hpp"
#include "sphdem/model/foundation.hpp"
#include "sphdem/model/terrain_slide.hpp"

namespace terrain_landslide {

using namespace landslide;

/// A building: a free rigid box.
struct Building {
  std::string name;
  double distance = 0, offset = 0;  ///< from the initial front along the flow / to its left (m)
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< along flow, across, height (m)
  double weight = 0;                 ///< N
  double yaw_deg = 0;                ///< extra rotation about z relative to the flow
  // placed by the model
  model::Footing footing;
  int id = -1;  ///< DEM body index
};

/// The model the simulation consumes (host-built, see terrain_landslide.cpp).
struct Model {
  model::TerrainRelease release;
  double dx = 0;                                     ///< soil lattice = DEM particle spacing
  std::vector<Eigen::Vector3d> soil;
  model::TerrainWall wall;                           ///< soil side of the bedrock
  std::vector<dem::BodySpec> rocks;                  ///< bodies 0 .. n-1
  dem::BodySpec terrain;                             ///< body n: fixed, left out of the soil coupling
  std::vector<Building> buildings;                   ///< bodies n + 1 ...
  std::vector<dem::BodySpec> building_bodies;
  double building_young = 0, building_poisson = 0;   ///< also the slabs'
  double dem_dt = 0;                                 ///< 0: the solver's default
  // reported
  double rock_volume = 0;
  long body_sites = 0, rock_particles = 0;
  double build_wall_s = 0;  ///< wall time of the model building
};

/// What the run measured for one building.
struct BuildingResult {
  double peak_force = 0, peak_time = 0;  ///< net force M dV/dt (N) and its time (s)
  StepPeaks step;                        ///< per-step and running-mean peaks (of the net force)
  ForcePeaks load, support;              ///< the slide's load (the impact force), the ground's support
  ForcePeaks load_soil, load_rock;       ///< the load's parts: soil coupling, rock contacts
  double displacement = 0;
  double peak_soil_force = 0, peak_soil_force_time = 0;
  std::vector<double> two_peaks_t, two_peaks_f;
};

/// What the run measured.
struct Result {
  double front0 = 0, front1 = 0;         ///< along the flow (m)
  double front_thick = 0;                ///< farthest point of a deposit RunSettings::deposit deep
  double max_speed = 0, building_max_speed = 0, soil_speed_5th = 0;
  long lost = 0;
  std::vector<BuildingResult> buildings;
  RunStats stats;
};

/// Called after each frame with (t, steps): the driver rewrites summary.json.
using Checkpoint = std::function<void(double, long)>;

/// Runs the study on the backend this program links (simulate_tbb.cpp or simulate_cuda.cu);
/// writes the frames and time series under settings.out_dir.
Result simulate_study(const Model& m, const RunSettings& settings, const Checkpoint& checkpoint);

}  // namespace terrain_landslide
