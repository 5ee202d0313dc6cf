#pragma once
// Study 1 (slope_house): what passes between the host part of the driver (scene, model;
// slope_house.cpp) and its simulation (simulate.hpp, instantiated once per backend in
// simulate_tbb.cpp and simulate_cuda.cu). nvcc-safe: no toml++ here.
#include <Eigen/Core>
#include <functional>
#include <limits>
#include <vector>

#include "../common/impact_output.hpp"
#include "../common/landslide_types.hpp"
#include "sphdem/dem/body.hpp"
#include "sphdem/model/slope3d.hpp"

namespace slope_house {

using namespace landslide;

/// A planar DEM wall: origin, normal, half extents along u and across (infinite: unbounded).
struct WallSpec {
  Eigen::Vector3d origin, normal;
  double half_u = std::numeric_limits<double>::infinity(), half_w = std::numeric_limits<double>::infinity();
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
};

/// The model the simulation consumes (host-built, see slope_house.cpp).
struct Model {
  model::Slope3D slope;                       ///< its ground is the geostatic surface
  std::vector<Eigen::Vector3d> soil;
  std::vector<Eigen::Vector3d> bedrock, bedrock_normals;  ///< no-slip boundary particles
  std::vector<Eigen::Vector3d> sides, side_normals;       ///< free-slip side walls
  std::vector<Eigen::Vector3d> end_wall;                  ///< free-slip, normal -x
  std::vector<dem::BodySpec> bodies;          ///< rocks, then the house
  int house_id = -1;
  std::vector<WallSpec> walls;                ///< bedrock segments, end and sides
  double spring_default = 0;                  ///< interface spring where coupling.soil_gradient = false
  double dem_dt = 0;
  double build_wall_s = 0;                    ///< wall time of the model building (reported)
};

/// What the run measured.
struct Result {
  double peak_force = 0, peak_time = 0;       ///< net force M dV/dt on the house (N) and its time (s)
  StepPeaks step;                             ///< per-step and running-mean peaks (of the net force)
  landslide::ForcePeaks load, support;        ///< the slide's load on the house (the impact force), the ground's support
  landslide::ForcePeaks load_soil, load_rock; ///< the load's parts: soil coupling, rock contacts
  double front = 0, max_speed = 0, speed_p99_max = 0;
  double front_thick = 0;                     ///< farthest x of a deposit RunSettings::deposit deep
  long escaped = 0;
  double house_displacement = 0, house_tilt_deg = 0;
  double z_floor = 0;                         ///< lowest bedrock particle
  RunStats stats;
};

/// Called after each frame with (t, steps): the driver rewrites summary.json.
using Checkpoint = std::function<void(double, long)>;

/// Runs the study on the backend this program links (simulate_tbb.cpp or simulate_cuda.cu);
/// writes the frames and time series under settings.out_dir.
Result simulate_study(const Model& m, const RunSettings& settings, const Checkpoint& checkpoint);

}  // namespace slope_house
