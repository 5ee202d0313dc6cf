// A soil mass with rocks slides down a ramp and hits a free house-like block (Su et al. 2026
// sections 4 and 5.1, at laboratory scale). Soil: Drucker-Prager SPH; rocks and house: rigid
// DEM clumps with Hertz-Mindlin contact; soil-rock coupling by stress interpolation.
// Writes summary.json (peak_impact_force_n, peak_impact_time_s, ...), impact_force.csv,
// impact_force.png, and VTU series soil / dem_particles / bodies / boundary.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "../common/energy_summary.hpp"
#include "sphdem/analysis/impact_recorder.hpp"
#include "sphdem/coupling/solver.hpp"
#include "sphdem/dem/hertz_mindlin.hpp"
#include "sphdem/dem/mesh_body.hpp"
#include "sphdem/dem/primitives.hpp"
#include "sphdem/io/checkpoint.hpp"
#include "sphdem/io/csv.hpp"
#include "sphdem/io/driver.hpp"
#include "sphdem/io/plot.hpp"
#include "sphdem/io/progress.hpp"
#include "sphdem/io/scene.hpp"
#include "sphdem/io/summary.hpp"
#include "sphdem/io/vtk_series.hpp"
#include "sphdem/kernel/kernels.hpp"
#include "sphdem/model/rock_library.hpp"
#include "sphdem/soil/drucker_prager.hpp"
#include "sphdem/soil/initial_stress.hpp"
#if defined(SPHDEM_HAVE_TBB)
#include <tbb/global_control.h>
#include <tbb/info.h>

#include "sphdem/exec/tbb.hpp"
using Exec = sphdem::exec::Tbb;
#else
#include "sphdem/exec/serial.hpp"
using Exec = sphdem::exec::Serial;
#endif

namespace {

const char* kDefaultScene = R"(# Soil and rocks slide down a 35 deg ramp onto a floor and hit a free block (the "house")
[ramp]
angle_deg = 35.0
length = 1.8          # m along the slope, foot at x = 0
floor_length = 1.6    # m
width = 0.5           # m, the channel between free-slip side walls
side_height = 0.5     # m, height of the side walls
[soil]
length = 1.0          # m along the slope
height = 0.3          # m normal to the slope
start = 0.1           # m from the top of the ramp
density = 2000.0
young = 2.0e6
poisson = 0.3
friction_deg = 25.0
cohesion = 0.0
[rocks]
count = 3
shape = "scan"        # scan: scanned stones of data/rocks (scaled, randomly rotated) | sphere
library = ""          # directory of the rock library; "" = the repository's data/rocks
radius = 0.08         # m, equivalent-sphere radius
density = 2700.0
young = 1.0e9         # Pa (softer than granite, for the DEM step; contact forces scale as E^(2/5))
poisson = 0.25
seed = 3
[house]
distance = 0.35       # m from the ramp foot to its upslope face
size = [0.3, 0.4, 0.3]
density = 2000.0
young = 1.0e9
poisson = 0.25
[contact]
restitution = 0.5     # rock-house, Chau et al. 2002 (Su et al. 2026, section 5.1)
friction = 0.35
damping = "tsuji"     # tsuji | kuwabara_kono
[resolution]
dx = 0.05
[time]
end = 1.5
frames = 15
force_interval = 0.01
dem_steps_per_contact = 40
[coupling]
interface_stiffness = -1.0   # soil-rock spring k [N/m]; < 0: E_soil dx; 0: off
soil_gradient = false        # rocks in the soil's velocity gradient and continuity
[numerics]
threads = 0
consistent_walls = true      # wall stress force as the adjoint of the walls' velocity-gradient term: the walls do no net work
[checks]                     # the physical checks of every run (docs/validation.md)
enforce = true               # a broken check ends the run with exit status 3, after every output
speed_factor = 1.05          # max speed <= this x the free-fall bound
max_balance_error = 0.05     # energy budget residual / released potential energy
)";

using Real = double;
using Kernel = sphdem::kernel::WendlandC2<3, Real>;
using V3 = Eigen::Vector3d;

struct Inputs {
  double angle = 35, ramp_len = 1.8, floor_len = 1.6, width = 0.5, side_height = 0.5;
  double soil_len = 1.0, soil_h = 0.3, soil_start = 0.1, rho = 2000, young = 2e6, nu = 0.3, phi = 25, coh = 0;
  int rocks = 3;
  std::string rock_shape = "scan", rock_lib;
  double rock_r = 0.08, rock_rho = 2700, rock_e = 1e9, rock_nu = 0.25;
  int seed = 3;
  double house_dist = 0.35;
  std::vector<double> house_size{0.3, 0.4, 0.3};
  double house_rho = 2000, house_e = 1e9, house_nu = 0.25;
  double restitution = 0.5, friction = 0.35;
  std::string damping = "tsuji";
  double dx = 0.05, t_end = 1.5, force_interval = 0.01, dem_spc = 40;
  double interface_stiffness = -1;  // < 0: E_soil dx (StressCouplingParams)
  bool soil_gradient = false;
  bool consistent_walls = true;
  energy_report::Gates gates;
  int frames = 15, threads = 0;
};

std::array<double, 3> arr(const V3& v) { return {v.x(), v.y(), v.z()}; }

/// The ramp frame: `down` the slope, `nrm` out of it, `across` the channel; the foot is the
/// origin and `top` the ramp's upper end.
struct Ramp {
  double th;
  V3 down, nrm, across, top;
  explicit Ramp(const Inputs& in)
      : th(in.angle * M_PI / 180.0), down(std::cos(th), 0, -std::sin(th)), nrm(std::sin(th), 0, std::cos(th)),
        across(0, 1, 0), top(-in.ramp_len * down) {}
  V3 point(double a, double b, double c) const { return V3(top + a * down + b * across + c * nrm); }
};

/// Rocks: scanned stones (scaled to the equivalent radius, randomly rotated) or spheres (no
/// meshes), placed at random without overlap inside the soil block; `bound` is each rock's
/// bounding radius about its centroid, `body` its DEM body.
struct Rocks {
  std::vector<sphdem::geometry::TriangleMesh> mesh;
  std::vector<double> bound;
  std::vector<V3> center;
  std::vector<sphdem::dem::BodySpec> body;
  /// Is p inside a rock, within dx / 2 of one, or closer than the coupling's rest distance d0
  /// to one of its DEM particles? A soil particle closer than d0 starts with the interface
  /// spring compressed, energy that is in no budget and throws the soil off (issue 13).
  bool near(const V3& p, double dx, double d0) const {
    for (std::size_t r = 0; r < center.size(); ++r) {
      if ((p - center[r]).norm() > bound[r] + std::max(0.5 * dx, d0)) continue;
      if (mesh.empty()) return true;
      if (sphdem::geometry::contains(mesh[r], p) || sphdem::geometry::distance_to_surface(mesh[r], p) < 0.5 * dx) return true;
      for (const auto& q : body[r].particles)
        if ((p - q).squaredNorm() < d0 * d0) return true;
    }
    return false;
  }
};

Rocks rock_shapes(const Inputs& in, std::mt19937_64& rng64) {
  using namespace sphdem;
  Rocks k;
  if (in.rock_shape == "scan" && in.rocks > 0) {
    const auto lib = in.rock_lib.empty() ? model::load_rock_library() : model::load_rock_library(in.rock_lib);
    for (int r = 0; r < in.rocks; ++r) {
      geometry::TriangleMesh m = lib.shapes[(static_cast<std::size_t>(in.seed) + r) % lib.shapes.size()].mesh;
      geometry::scale_to_equivalent_diameter(m, 2 * in.rock_r);
      geometry::recentre(m);
      geometry::transform(m, geometry::random_rotation(rng64).toRotationMatrix(), V3::Zero());
      double b = 0;
      for (const auto& v : m.vertices) b = std::max(b, v.norm());
      k.mesh.push_back(std::move(m));
      k.bound.push_back(b);
    }
  } else {
    k.bound.assign(in.rocks, in.rock_r);
  }
  return k;
}

Rocks place_rocks(const Inputs& in, const Ramp& ramp) {
  std::mt19937 rng(static_cast<unsigned>(in.seed));
  std::mt19937_64 rng64(static_cast<unsigned>(in.seed));
  Rocks k = rock_shapes(in, rng64);
  const double dx = in.dx;
  auto& c = k.center;
  for (int tries = 0; static_cast<int>(c.size()) < in.rocks && tries < 10000; ++tries) {
    const double margin = k.bound[c.size()] + 0.5 * dx;
    std::uniform_real_distribution<double> ua(in.soil_start + margin, in.soil_start + in.soil_len - margin);
    std::uniform_real_distribution<double> ub(margin, in.width - margin);
    std::uniform_real_distribution<double> uc(margin, std::max(margin, in.soil_h - margin));
    const V3 p = ramp.point(ua(rng), ub(rng), uc(rng));
    bool ok = true;
    for (std::size_t o = 0; o < c.size(); ++o) ok = ok && (c[o] - p).norm() > k.bound[o] + k.bound[c.size()] + dx;
    if (ok) c.push_back(p);
  }
  if (static_cast<int>(c.size()) < in.rocks)
    throw std::invalid_argument("rocks.count = " + std::to_string(in.rocks) + " rocks of radius " +
                                std::to_string(in.rock_r) + " m do not fit in the soil block");
  for (std::size_t r = 0; r < k.mesh.size(); ++r) sphdem::geometry::translate(k.mesh[r], c[r]);
  for (std::size_t r = 0; r < c.size(); ++r) {
    const std::string name = "rock" + std::to_string(r);
    auto b = k.mesh.empty() ? sphdem::dem::sphere_body(c[r], in.rock_r, dx, in.rock_rho, name)
                            : sphdem::dem::mesh_body(k.mesh[r], in.rock_rho, dx, sphdem::dem::MeshFill::solid, name);
    b.young = in.rock_e;
    b.poisson = in.rock_nu;
    k.body.push_back(std::move(b));
  }
  return k;
}

/// Soil particles on the ramp-frame lattice, minus those inside rocks or closer than the
/// coupling's rest distance d0 to a rock's DEM particle.
std::vector<V3> soil_points(const Inputs& in, const Ramp& ramp, const Rocks& rocks, double d0) {
  const double dx = in.dx;
  std::vector<V3> pts;
  const int na = static_cast<int>(std::lround(in.soil_len / dx)), nb = static_cast<int>(std::lround(in.width / dx));
  const int nc = static_cast<int>(std::lround(in.soil_h / dx));
  for (int k = 0; k < nc; ++k)
    for (int j = 0; j < nb; ++j)
      for (int i = 0; i < na; ++i) {
        const V3 p = ramp.point(in.soil_start + (i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx);
        if (!rocks.near(p, dx, d0)) pts.push_back(p);
      }
  return pts;
}

/// Soil boundary particles: 3 layers under the ramp and the floor (overlapping at the foot so
/// the kink has no hole), and free-slip side walls: the flow runs in a channel of `width`.
struct Walls {
  std::vector<V3> ramp, floor, side_lo, side_hi;
};

Walls soil_walls(const Inputs& in, const Ramp& ramp) {
  const double dx = in.dx;
  Walls w;
  const int layers = 3;
  const int nb = static_cast<int>(std::lround(in.width / dx));
  const int nr = static_cast<int>(std::lround(in.ramp_len / dx)), nf = static_cast<int>(std::lround(in.floor_len / dx));
  const int nside = static_cast<int>(std::lround(in.side_height / dx));
  for (int l = 0; l < layers; ++l) {
    for (int j = -layers; j < nb + layers; ++j) {
      for (int i = -layers; i < nr + layers; ++i) w.ramp.push_back(ramp.point((i + 0.5) * dx, (j + 0.5) * dx, -(l + 0.5) * dx));
      for (int i = -layers; i < nf; ++i) w.floor.push_back(V3((i + 0.5) * dx, (j + 0.5) * dx, -(l + 0.5) * dx));
    }
    for (int k = 0; k < nside; ++k) {
      for (int i = -layers; i < nr; ++i) {
        w.side_lo.push_back(ramp.point((i + 0.5) * dx, -(l + 0.5) * dx, (k + 0.5) * dx));
        w.side_hi.push_back(ramp.point((i + 0.5) * dx, in.width + (l + 0.5) * dx, (k + 0.5) * dx));
      }
      for (int i = 0; i < nf; ++i) {
        w.side_lo.push_back(V3((i + 0.5) * dx, -(l + 0.5) * dx, (k + 0.5) * dx));
        w.side_hi.push_back(V3((i + 0.5) * dx, in.width + (l + 0.5) * dx, (k + 0.5) * dx));
      }
    }
  }
  return w;
}

/// Geostatic start on the slope: depth measured along the ramp normal, normal stress along
/// it: sigma = k0 sv I + (1 - k0) sv n n^T.
template <class S>
void ramp_stress(S& s, const Inputs& in, const Ramp& ramp) {
  using namespace sphdem;
  auto st = Exec::to_host(s.soil().stress());
  const auto x = Exec::to_host(s.soil().x());
  const auto kind = Exec::to_host(s.soil().kind());
  const double k0 = 1 - std::sin(in.phi * M_PI / 180);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (kind[i] != soil::kSoil) continue;
    const double depth = in.soil_h - (x[i] - ramp.top).dot(ramp.nrm);
    const double sv = -in.rho * 9.81 * std::cos(ramp.th) * std::max(depth, 0.0);
    st[i] = soil::Stress<Real>::Identity() * (k0 * sv);
    st[i] += (1 - k0) * sv * ramp.nrm * ramp.nrm.transpose();
  }
  Exec::from_host(s.soil().stress(), st);
}

/// DEM: ramp and floor as rigid planar walls, rocks, the house; the DEM step is the Hertz
/// time of one particle's share of the lightest body at 2 m/s over the steps per contact.
/// Returns the house's body index.
template <class S>
int add_bodies(S& s, const Inputs& in, const Ramp& ramp, const Rocks& rocks) {
  using namespace sphdem;
  const double dx = in.dx;
  auto& dem = s.dem();
  dem.add_wall(dem::PlanarWall<Real>::make(ramp.point(0.5 * in.ramp_len, 0, 0), ramp.nrm, 0.5 * in.ramp_len, 50.0, ramp.down));
  dem.add_wall(dem::PlanarWall<Real>::make(V3(0.5 * in.floor_len, 0, 0), V3(0, 0, 1), 0.5 * in.floor_len, 50.0, V3(1, 0, 0)));
  dem.add_wall(dem::PlanarWall<Real>::make(V3(0, 0, 0), V3(0, 1, 0)));
  dem.add_wall(dem::PlanarWall<Real>::make(V3(0, in.width, 0), V3(0, -1, 0)));
  double min_share = 1e300;
  for (const auto& b : rocks.body) {
    min_share = std::min(min_share, b.mass / b.particles.size());
    dem.add_body(b);
  }
  const V3 hs(in.house_size[0], in.house_size[1], in.house_size[2]);
  auto house = dem::box_body(V3(in.house_dist + 0.5 * hs.x(), 0.5 * in.width, 0.5 * hs.z() + 1e-4), 0.5 * hs, dx,
                             in.house_rho, Eigen::Matrix3d::Identity(), "house");
  house.young = in.house_e;
  house.poisson = in.house_nu;
  house.building = true;
  min_share = std::min(min_share, house.mass / house.particles.size());
  const int house_id = dem.add_body(house);
  const double e_star = 1.0 / ((1 - in.rock_nu * in.rock_nu) / in.rock_e + (1 - in.house_nu * in.house_nu) / in.house_e);
  const double tc = dem::HertzMindlin<>::contact_time(e_star, 0.25 * dx, 0.5 * min_share, 2.0);
  s.set_dem_dt(tc / in.dem_spc);
  return house_id;
}

/// soil.pvd, dem_particles.pvd and bodies.pvd frames; boundary.pvd once.
template <class S>
class Frames {
 public:
  Frames(const std::string& out, S& s, const Walls& w) : soil_(out, "soil"), dem_(out, "dem_particles"), bodies_(out, "bodies"), s_(s) {
    sphdem::io::VtuSeries bnd(out, "boundary");
    std::vector<std::array<double, 3>> pts;
    for (const auto* part : {&w.ramp, &w.floor, &w.side_lo, &w.side_hi})
      for (const auto& p : *part) pts.push_back(arr(p));
    bnd.write(0.0, pts);
  }
  void write() {
    write_soil();
    write_dem();
    write_bodies();
  }

 private:
  void write_soil() {
    const auto x = Exec::to_host(s_.soil().x());
    const auto v = Exec::to_host(s_.soil().v());
    const auto kind = Exec::to_host(s_.soil().kind());
    const auto st = Exec::to_host(s_.soil().stress());
    const auto kap = s_.soil().kappa_host();
    sphdem::io::PointFields f;
    std::vector<std::array<double, 3>> pts;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (kind[i] != sphdem::soil::kSoil) continue;
      pts.push_back(arr(x[i]));
      f.vectors["velocity"].push_back(arr(v[i]));
      f.scalars["pressure"].push_back(-st[i].trace() / 3);
      f.scalars["plastic_strain"].push_back(kap[i]);
    }
    soil_.write(s_.time(), pts, f);
  }
  void write_dem() {
    auto& dem = s_.dem();
    const auto xd = Exec::to_host(dem.x());
    const auto vd = Exec::to_host(dem.v());
    const auto bo = Exec::to_host(dem.body_of());
    sphdem::io::PointFields fd;
    std::vector<std::array<double, 3>> pd;
    for (std::size_t k = 0; k < xd.size(); ++k) {
      pd.push_back(arr(xd[k]));
      fd.vectors["velocity"].push_back(arr(vd[k]));
      fd.integers["body"].push_back(bo[k]);
    }
    dem_.write(s_.time(), pd, fd);
  }
  void write_bodies() {
    const auto bodies = s_.dem().bodies_host();
    sphdem::io::PointFields fb;
    std::vector<std::array<double, 3>> pb;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      pb.push_back(arr(bodies[b].x));
      fb.vectors["velocity"].push_back(arr(bodies[b].v));
      fb.vectors["angular_velocity"].push_back(arr(bodies[b].omega));
      fb.vectors["contact_force"].push_back(arr(bodies[b].f_contact));
      fb.vectors["soil_force"].push_back(arr(bodies[b].f_ext));
      fb.integers["building"].push_back(bodies[b].building);
    }
    bodies_.write(s_.time(), pb, fb);
  }

 public:
  template <class Ar>
  void checkpoint(Ar& ar) {
    soil_.checkpoint(ar, "out.soil");
    dem_.checkpoint(ar, "out.dem_particles");
    bodies_.checkpoint(ar, "out.bodies");
  }

 private:
  sphdem::io::VtuSeries soil_, dem_, bodies_;
  S& s_;
};

/// The time loop: frames every t_end / frames, the impact force sampled every DEM sub-step
/// into impact_force.csv, checkpoints when due. Returns (DEM steps, peak soil speed).
template <class S, class Recorder>
std::pair<long, double> time_loop(S& s, const Inputs& in, Frames<S>& frames, Recorder& recorder,
                                  sphdem::io::CsvWriter& force_csv, sphdem::io::RunCheckpoint& ck,
                                  energy_report::Watch<S>& energy) {
  sphdem::io::Progress progress(in.t_end, "rock_impact");
  const double frame_dt = in.t_end / std::max(1, in.frames);
  double next_frame = 0, vmax_soil = 0;
  long dem_steps = 0;
  std::size_t force_rows = 0;
  auto state = [&](auto& ar) {
    s.checkpoint(ar);
    frames.checkpoint(ar);
    recorder.checkpoint(ar);
    ar.value("loop.next_frame", next_frame);
    ar.value("loop.vmax_soil", vmax_soil);
    ar.value("loop.dem_steps", dem_steps);
    ar.value("loop.force_rows", force_rows);
    energy.probe().checkpoint(ar);
  };
  if (ck.restarting()) ck.restore(state);
  while (s.time() < in.t_end) {
    if (s.time() >= next_frame - 1e-12) {
      frames.write();
      next_frame += frame_dt;
    }
    const double dt = std::min<double>(s.stable_dt(), in.t_end - s.time() + 1e-9);
    s.step(dt, [&](auto& d) {
      ++dem_steps;
      recorder.sample(d.time());
      recorder.for_each_new(force_rows, [&](const std::vector<double>& h) { force_csv.row(h); });
    });
    energy.sample();
    const auto v = Exec::to_host(s.soil().v());
    for (const auto& vi : v) vmax_soil = std::max(vmax_soil, vi.norm());
    if (!std::isfinite(vmax_soil)) throw std::runtime_error("soil velocity is not finite at t = " + std::to_string(s.time()));
    progress.update(s.time(), s.steps());
    ck.step_boundary(state);
  }
  frames.write();
  return {dem_steps, vmax_soil};
}

template <class S, class Recorder>
void report(sphdem::io::Summary& sum, S& s, const Recorder& recorder, int house_id, const V3& house0, std::size_t rocks,
            long dem_steps, double vmax_soil) {
  auto& dem = s.dem();
  const auto peak = recorder.peak();
  const auto hb = dem.bodies_host()[house_id];
  sum["peak_impact_force_n"] = peak.force;
  sum["peak_impact_time_s"] = peak.time;
  sum["peak_impact_force_vector_n"] = {peak.vector.x(), peak.vector.y(), peak.vector.z()};
  sum["house_displacement_m"] = (hb.x.template cast<double>() - house0).norm();
  sum["house_tilt_rad"] = 2 * std::acos(std::min(1.0, std::abs(static_cast<double>(hb.q.w))));
  sum["house_mass_kg"] = static_cast<double>(hb.mass);
  sum["rocks"] = static_cast<int>(rocks);
  sum["soil_particles"] = s.soil().soil_count();
  sum["dem_particles"] = dem.n_particles();
  sum["particles"] = s.soil().size() + dem.n_particles();
  sum["steps"] = s.steps();
  sum["dem_steps"] = dem_steps;
  sum["dem_dt_s"] = static_cast<double>(s.dem_dt());
  sum["max_soil_speed_m_s"] = vmax_soil;
  sum["slot_overflows"] = dem.slot_overflows();
  sum["simulated_s"] = static_cast<double>(s.time());
  sum["backend"] = Exec::name;
  sum["scalar"] = "double";
  sum["wall_s"] = sum.elapsed_s();
  std::printf("rock_impact: peak impact force %.4g N at t = %.3f s; house moved %.3f m; %ld soil steps, %ld DEM steps, %.1f s\n",
              peak.force, peak.time, sum["house_displacement_m"].template get<double>(), s.steps(), dem_steps,
              sum.elapsed_s());
}

template <class Contact>
int simulate(const Inputs& in, sphdem::io::Scene& scene) {
  using namespace sphdem;
  using Coupled = Solver<Kernel, soil::DruckerPrager<>, Contact, Exec, Real, 3>;
  typename Coupled::Soil::Params sp;
  sp.material.young = in.young;
  sp.material.poisson = in.nu;
  sp.material.friction_deg = in.phi;
  sp.material.cohesion = in.coh;
  sp.density = in.rho;
  sp.dx = in.dx;
  sp.consistent_walls = in.consistent_walls;
  using Friction = typename Contact::friction_type;
  Coupled s(sp, Contact::template make_params<Real>(in.restitution, Friction::template make_params<Real>(in.friction)));
  const Ramp ramp(in);
  const Rocks rocks = place_rocks(in, ramp);
  s.coupling().params().interface_stiffness = in.interface_stiffness;
  s.coupling().params().soil_gradient = in.soil_gradient;
  s.soil().add_soil(soil_points(in, ramp, rocks, s.coupling().params().rest_distance(in.dx)));
  const Walls w = soil_walls(in, ramp);
  s.soil().add_wall(w.ramp, soil::kNoSlipWall, ramp.nrm);
  s.soil().add_wall(w.floor, soil::kNoSlipWall, V3(0, 0, 1));
  s.soil().add_wall(w.side_lo, soil::kFreeSlipWall, V3(0, 1, 0));
  s.soil().add_wall(w.side_hi, soil::kFreeSlipWall, V3(0, -1, 0));
  ramp_stress(s, in, ramp);
  const int house_id = add_bodies(s, in, ramp, rocks);

  const std::string out = scene.out_dir();
  Frames<Coupled> frames(out, s, w);
  analysis::ImpactRecorder<typename Coupled::Dem> recorder(s.dem(), in.force_interval);
  io::RunCheckpoint ck(scene.checkpoint(), io::coupled_meta(s));
  // The recorder's rows as they are: net force M dV/dt, load (soil + rock contacts on the
  // house), the ground's support, the load's soil and rock parts.
  const auto force_csv = ck.csv("impact_force", scene.path("impact_force.csv"), decltype(recorder)::history_columns());
  io::Summary sum(scene);
  const V3 house0 = s.dem().bodies_host()[house_id].x.template cast<double>();
  energy_report::Watch<Coupled> energy(s, scene.path("energy.csv"), in.t_end);
  const auto [dem_steps, vmax_soil] = time_loop(s, in, frames, recorder, *force_csv, ck, energy);
  report(sum, s, recorder, house_id, house0, rocks.center.size(), dem_steps, vmax_soil);
  const energy_report::Numbers numbers = energy.finish();
  energy_report::write_keys(sum, numbers);
  const std::string broken = energy_report::write_gates(sum, numbers, in.gates);
  sum.write();
  ck.finished();
  io::run_plot_script(std::string(SPHDEM_EXAMPLE_DIR) + "/plot_impact_force.py", scene.out_dir(), {out});
  return energy_report::gate_status("rock_impact", broken, in.gates);
}

Inputs read_inputs(const sphdem::io::Scene& scene) {
  Inputs in;
  in.angle = scene.get<double>("ramp.angle_deg", in.angle);
  in.ramp_len = scene.get<double>("ramp.length", in.ramp_len);
  in.floor_len = scene.get<double>("ramp.floor_length", in.floor_len);
  in.width = scene.get<double>("ramp.width", in.width);
  in.side_height = scene.get<double>("ramp.side_height", in.side_height);
  in.soil_len = scene.get<double>("soil.length", in.soil_len);
  in.soil_h = scene.get<double>("soil.height", in.soil_h);
  in.soil_start = scene.get<double>("soil.start", in.soil_start);
  in.rho = scene.get<double>("soil.density", in.rho);
  in.young = scene.get<double>("soil.young", in.young);
  in.nu = scene.get<double>("soil.poisson", in.nu);
  in.phi = scene.get<double>("soil.friction_deg", in.phi);
  in.coh = scene.get<double>("soil.cohesion", in.coh);
  in.rocks = scene.get<int>("rocks.count", in.rocks);
  in.rock_r = scene.get<double>("rocks.radius", in.rock_r);
  in.rock_shape = scene.get<std::string>("rocks.shape", in.rock_shape);
  in.rock_lib = scene.get<std::string>("rocks.library", in.rock_lib);
  in.rock_rho = scene.get<double>("rocks.density", in.rock_rho);
  in.rock_e = scene.get<double>("rocks.young", in.rock_e);
  in.rock_nu = scene.get<double>("rocks.poisson", in.rock_nu);
  in.seed = scene.get<int>("rocks.seed", in.seed);
  in.house_dist = scene.get<double>("house.distance", in.house_dist);
  in.house_size = scene.get_array("house.size", in.house_size);
  in.house_rho = scene.get<double>("house.density", in.house_rho);
  in.house_e = scene.get<double>("house.young", in.house_e);
  in.house_nu = scene.get<double>("house.poisson", in.house_nu);
  in.restitution = scene.get<double>("contact.restitution", in.restitution);
  in.friction = scene.get<double>("contact.friction", in.friction);
  in.damping = scene.get<std::string>("contact.damping", in.damping);
  in.dx = scene.get<double>("resolution.dx", in.dx);
  in.t_end = scene.get<double>("time.end", in.t_end);
  in.frames = scene.get<int>("time.frames", in.frames);
  if (in.frames < 1) throw std::invalid_argument("time.frames must be >= 1, got " + std::to_string(in.frames));
  in.force_interval = scene.get<double>("time.force_interval", in.force_interval);
  in.dem_spc = scene.get<double>("time.dem_steps_per_contact", in.dem_spc);
  in.interface_stiffness = scene.get<double>("coupling.interface_stiffness", in.interface_stiffness);
  in.soil_gradient = scene.get<bool>("coupling.soil_gradient", in.soil_gradient);
  in.threads = scene.get<int>("numerics.threads", in.threads);
  in.consistent_walls = scene.get<bool>("numerics.consistent_walls", in.consistent_walls);
  in.gates.enforce = scene.get<bool>("checks.enforce", in.gates.enforce);
  in.gates.speed_factor = scene.get<double>("checks.speed_factor", in.gates.speed_factor);
  in.gates.max_balance_error = scene.get<double>("checks.max_balance_error", in.gates.max_balance_error);
  scene.checkpoint();  // checkpoint.interval_s: checked here, used in simulate()
  scene.reject_unknown();
  return in;
}

void validate(const Inputs& in) {
  auto positive = [](const char* key, double v) {
    if (!(v > 0) || !std::isfinite(v)) throw std::invalid_argument(std::string(key) + " must be > 0, got " + std::to_string(v));
  };
  positive("ramp.length", in.ramp_len);
  positive("ramp.floor_length", in.floor_len);
  positive("ramp.width", in.width);
  positive("ramp.side_height", in.side_height);
  positive("soil.length", in.soil_len);
  positive("soil.height", in.soil_h);
  positive("rocks.radius", in.rock_r);
  positive("resolution.dx", in.dx);
  positive("time.end", in.t_end);
  positive("time.force_interval", in.force_interval);
  positive("time.dem_steps_per_contact", in.dem_spc);
  positive("checks.max_balance_error", in.gates.max_balance_error);
  if (!(in.gates.speed_factor >= 1)) throw std::invalid_argument("checks.speed_factor must be >= 1, got " + std::to_string(in.gates.speed_factor));
  if (!(in.angle > 0 && in.angle < 90)) throw std::invalid_argument("ramp.angle_deg must be in (0, 90), got " + std::to_string(in.angle));
  if (in.rocks < 0) throw std::invalid_argument("rocks.count must be >= 0");
  if (in.rock_shape != "scan" && in.rock_shape != "sphere")
    throw std::invalid_argument("rocks.shape must be \"scan\" or \"sphere\", got \"" + in.rock_shape + "\"");
  if (in.house_size.size() != 3) throw std::invalid_argument("house.size must be an array of 3 lengths (m)");
  for (double v : in.house_size) positive("house.size", v);
  if (in.soil_start + in.soil_len > in.ramp_len)
    throw std::invalid_argument("soil.start + soil.length must not exceed ramp.length");
}

int run(int argc, char** argv) {
  auto scene = sphdem::io::Scene::from_args(argc, argv, "rock_impact", kDefaultScene);
  const Inputs in = read_inputs(scene);
  validate(in);
#if defined(SPHDEM_HAVE_TBB)
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism,
                         in.threads > 0 ? static_cast<std::size_t>(in.threads) : tbb::info::default_concurrency());
#endif
  if (in.damping == "tsuji") return simulate<sphdem::dem::HertzMindlin<sphdem::dem::damping::Tsuji>>(in, scene);
  if (in.damping == "kuwabara_kono") return simulate<sphdem::dem::HertzMindlin<sphdem::dem::damping::KuwabaraKono>>(in, scene);
  throw std::invalid_argument("contact.damping must be \"tsuji\" or \"kuwabara_kono\", got \"" + in.damping + "\"");
}

}  // namespace

int main(int argc, char** argv) { return sphdem::io::run_driver("rock_impact", argc, argv, run); }
