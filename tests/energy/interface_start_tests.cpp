// The soil-body interface spring at t = 0 (issue 13, rock_impact above free fall): a soil
// particle placed closer than the spring's rest distance d0 to a DEM particle starts with
// k (d0 - r)^2 / 2 stored, which no energy budget's E(0) holds; the spring hands it to the
// soil in the first steps. Small version of rock_impact's start: a 6 x 6 x 6 soil block
// (dx 0.05 m, E 2 MPa, no gravity, no stress, no walls) with one DEM particle in the site of
// the block's centre, shifted 0.3 dx towards a neighbour (r = 0.7 dx; rock_impact's closest
// pair was 0.71 dx). Nothing else acts, so any motion is energy from nowhere.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sphdem/analysis/energy.hpp"
#include "sphdem/coupling/solver.hpp"
#include "sphdem/dem/hertz_mindlin.hpp"
#include "sphdem/exec/serial.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/soil/drucker_prager.hpp"

using namespace sphdem;

namespace {
using SerialCoupled =
    Solver<kernel::WendlandC2<3, double>, soil::DruckerPrager<>, dem::HertzMindlin<>, exec::Serial, double, 3>;

struct Start {
  double spring0 = 0;       ///< k (d0 - r)^2 / 2 over the pairs closer than d0 at t = 0 [J]
  double created = 0;       ///< -coupling_dissipated: net work of the coupling forces [J]
  double max_speed = 0;     ///< m/s
};

/// carve: drop the soil particles closer than the coupling's rest distance to the DEM particle
/// (rock_impact's fix); otherwise only the site the DEM particle stands in.
Start run(bool carve) {
  const double dx = 0.05, young = 2e6;
  SerialCoupled::Soil::Params p;
  p.material.young = young;
  p.material.poisson = 0.3;
  p.material.friction_deg = 25;
  p.material.cohesion = 0;
  p.density = 2000;
  p.dx = dx;
  for (double& g : p.gravity) g = 0;
  SerialCoupled s(p);
  const double k = young * dx;  // the default spring, E_soil dx
  const double d0 = s.coupling().params().rest_distance(dx);
  const Eigen::Vector3d c = Eigen::Vector3d::Constant(3.5 * dx) + Eigen::Vector3d(0.3 * dx, 0, 0);
  std::vector<SerialCoupled::Soil::Point> soil;
  Start out;
  for (int kk = 0; kk < 6; ++kk)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i) {
        const Eigen::Vector3d x((i + 0.5) * dx, (j + 0.5) * dx, (kk + 0.5) * dx);
        if (i == 3 && j == 3 && kk == 3) continue;  // the DEM particle's site
        const double r = (x - c).norm();
        if (carve && r < d0) continue;
        if (r < d0) out.spring0 += 0.5 * k * (d0 - r) * (d0 - r);
        soil.push_back(x);
      }
  s.soil().add_soil(soil);
  dem::BodySpec b;
  b.name = "grain";
  b.particles = {c};
  b.particle_radius = 0.5 * dx;
  b.particle_volume = dx * dx * dx;
  b.mass = 2700 * dx * dx * dx;
  b.com = c;
  b.inertia = Eigen::Matrix3d::Identity() * (0.1 * b.mass * dx * dx);
  b.young = 1e9;
  s.dem().add_body(b);
  analysis::EnergyProbe<SerialCoupled> probe(s);
  while (s.time() < 0.02) {
    s.step(s.stable_dt());
    probe.sample();
  }
  const auto& e = probe.ledger().series().back();
  out.created = -e.coupling_dissipated;
  out.max_speed = probe.max_speed();
  MESSAGE(std::string(carve ? "carved by d0" : "overlapping") << ": spring energy at t = 0 " << out.spring0
                                                   << " J, net coupling work " << out.created << " J, max speed "
                                                   << out.max_speed << " m/s, soil kinetic " << e.soil.kinetic
                                                   << " J, elastic " << e.soil.elastic << " J");
  return out;
}
}  // namespace

TEST_CASE("soil closer than the spring's rest distance to a DEM particle: energy from nowhere") {
  const Start a = run(false);
  // One pair at 0.7 dx: k (0.3 dx)^2 / 2 = 1e5 x 2.25e-4 / 2 = 11.25 J.
  CHECK(a.spring0 == doctest::Approx(11.25).epsilon(1e-9));
  // The spring's stored energy comes out as net coupling work (less what the pair viscosity
  // takes and the spring still holds): energy created, no source.
  CHECK(a.created > 0.3 * a.spring0);
  CHECK(a.max_speed > 1.0);
}

TEST_CASE("soil carved by the coupling's rest distance: the interface starts at rest") {
  const Start b = run(true);
  CHECK(b.spring0 == 0.0);
  CHECK(std::abs(b.created) < 1e-9);
  CHECK(b.max_speed < 1e-9);
}
