// One sphere hitting a rigid planar wall: the Hertz contact of benchmarks.md A with Tsuji
// (delta^1/4) or Kuwabara-Kono (delta^1/2) damping. Writes summary.json (contact_time_s,
// max_overlap_m, max_force_n, restitution and the elastic Hertz values), contact.csv and
// contact.png.
#include <cmath>
#include <cstdio>
#include <string>

#include "sphdem/dem/hertz_mindlin.hpp"
#include "sphdem/dem/primitives.hpp"
#include "sphdem/dem/rigid_body_system.hpp"
#include "sphdem/exec/serial.hpp"
#include "sphdem/io/csv.hpp"
#include "sphdem/io/driver.hpp"
#include "sphdem/io/plot.hpp"
#include "sphdem/io/scene.hpp"
#include "sphdem/io/summary.hpp"

namespace {

const char* kDefaultScene = R"(# Granite sphere on a rigid wall at 1 m/s: the worked case of benchmarks.md A
[sphere]
radius = 0.05       # m
density = 2650.0    # kg/m3
young = 50e9        # Pa
poisson = 0.25
[impact]
speed = 1.0         # m/s, normal to the wall
[contact]
restitution = 0.5
damping = "tsuji"   # tsuji (delta^1/4, e independent of speed) | kuwabara_kono (delta^1/2)
reference_speed = 1.0  # m/s: kuwabara_kono hits `restitution` at this speed
[time]
steps_per_contact = 50  # dt = elastic Hertz contact time / this
)";

const char* kPlot = R"PY(import csv, json, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
out = sys.argv[1]
s = json.load(open(out + "/summary.json"))
t, d, f = [], [], []
for r in csv.DictReader(open(out + "/contact.csv")):
    if float(r["overlap_m"]) > 0 or float(r["force_n"]) != 0:
        t.append(float(r["t_s"]) * 1e6); d.append(float(r["overlap_m"]) * 1e6); f.append(float(r["force_n"]) / 1e3)
fig, ax = plt.subplots(figsize=(7, 4))
ax.plot(t, f, "b.-", ms=3, label="contact force (kN)")
ax.axhline(s["max_force_hertz_n"] / 1e3, color="b", ls=":", lw=0.8, label="elastic Hertz F_max")
ax2 = ax.twinx()
ax2.plot(t, d, "r.-", ms=3, label="overlap (um)")
ax2.axhline(s["max_overlap_hertz_m"] * 1e6, color="r", ls=":", lw=0.8)
ax.set_xlabel("t (us)"); ax.set_ylabel("force (kN)"); ax2.set_ylabel("overlap (um)")
ax.set_title("%s damping, e target %.2f -> %.4f; t_c %.4g s (Hertz %.4g s)" % (
    s["inputs"]["contact.damping"], s["inputs"]["contact.restitution"], s["restitution"], s["contact_time_s"],
    s["contact_time_hertz_s"]), fontsize=9)
h1, l1 = ax.get_legend_handles_labels(); h2, l2 = ax2.get_legend_handles_labels()
ax.legend(h1 + h2, l1 + l2, fontsize=8, loc="upper right")
fig.tight_layout(); fig.savefig(out + "/contact.png", dpi=120)
)PY";

struct Observed {
  double contact_time = 0, max_overlap = 0, max_force = 0, restitution = 0, dt = 0;
  long steps = 0;
  double t = 0;
};

template <class Law>
Observed simulate(const sphdem::dem::BodySpec& spec, const sphdem::dem::ContactSettings& cs, double v0, double dt,
                  sphdem::io::CsvWriter& csv) {
  using namespace sphdem;
  dem::RigidBodySystem<Law, exec::Serial, double> sys(cs);
  sys.add_body(spec);
  sys.add_wall(dem::PlanarWall<double>::make(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()));
  const double r = spec.particle_radius;
  Observed o;
  o.dt = dt;
  double d_prev = r - spec.com.z(), t_prev = 0, t_in = -1, t_out = -1;
  csv.row({0.0, d_prev, 0.0, -v0});
  const long max_steps = 1000000;
  while (t_out < 0 && o.steps < max_steps) {
    sys.step(dt);
    ++o.steps;
    const auto b = sys.bodies_host()[0];
    const double d = r - b.x.z(), t = sys.time();
    csv.row({t, d, b.f_contact.z(), b.v.z()});
    // Contact start and end by linear interpolation of the overlap's zero crossings.
    if (d > 0 && d_prev <= 0 && t_in < 0) t_in = t_prev + (t - t_prev) * d_prev / (d_prev - d);
    if (d <= 0 && d_prev > 0 && t_in >= 0) {
      t_out = t_prev + (t - t_prev) * d_prev / (d_prev - d);
      o.restitution = b.v.z() / v0;
    }
    o.max_overlap = std::max(o.max_overlap, d);
    o.max_force = std::max(o.max_force, b.f_contact.norm());
    d_prev = d;
    t_prev = t;
  }
  if (t_out < 0) throw std::runtime_error("the sphere did not leave the wall within " + std::to_string(max_steps) + " steps");
  o.contact_time = t_out - t_in;
  o.t = sys.time();
  return o;
}

int run(int argc, char** argv) {
  using namespace sphdem;
  auto scene = io::Scene::from_args(argc, argv, "hertz_impact", kDefaultScene);
  const double radius = scene.get<double>("sphere.radius", 0.05);
  const double density = scene.get<double>("sphere.density", 2650.0);
  const double young = scene.get<double>("sphere.young", 50e9);
  const double poisson = scene.get<double>("sphere.poisson", 0.25);
  const double v0 = scene.get<double>("impact.speed", 1.0);
  dem::ContactSettings cs;
  cs.restitution = scene.get<double>("contact.restitution", 0.5);
  cs.reference_speed = scene.get<double>("contact.reference_speed", 1.0);
  cs.friction = 0.0;
  const std::string damping = scene.get<std::string>("contact.damping", "tsuji");
  const double spc = scene.get<double>("time.steps_per_contact", 50.0);
  scene.reject_unknown();
  if (!(v0 > 0)) throw std::invalid_argument("impact.speed must be > 0 m/s, got " + std::to_string(v0));
  if (!(spc >= 5)) throw std::invalid_argument("time.steps_per_contact must be >= 5, got " + std::to_string(spc));
  if (damping != "tsuji" && damping != "kuwabara_kono")
    throw std::invalid_argument("contact.damping must be \"tsuji\" or \"kuwabara_kono\", got \"" + damping + "\"");
  auto spec = dem::single_sphere(Eigen::Vector3d(0, 0, radius + 1e-3 * radius), radius, density);
  spec.young = young;
  spec.poisson = poisson;
  spec.velocity = Eigen::Vector3d(0, 0, -v0);
  spec.validate();

  // Elastic Hertz on a rigid wall: R* = R, m* = m, E* = E / (1 - nu^2) (benchmarks.md A).
  const double e_star = young / (1 - poisson * poisson);
  const double tc = 2.87 * std::pow(spec.mass * spec.mass / (radius * e_star * e_star * v0), 0.2);
  const double dmax = std::pow(15.0 * spec.mass * v0 * v0 / (16.0 * e_star * std::sqrt(radius)), 0.4);
  const double fmax = 4.0 / 3.0 * e_star * std::sqrt(radius) * std::pow(dmax, 1.5);
  const double dt = tc / spc;

  io::Summary sum(scene);
  io::CsvWriter csv(scene.path("contact.csv"), {"t_s", "overlap_m", "force_n", "vz_m_s"});
  Observed o;
  double coefficient = 0;
  if (damping == "tsuji") {
    using Law = dem::HertzMindlin<dem::damping::Tsuji>;
    coefficient = Law::make_params<double>(cs).coefficient;
    o = simulate<Law>(spec, cs, v0, dt, csv);
  } else {
    using Law = dem::HertzMindlin<dem::damping::KuwabaraKono>;
    coefficient = Law::make_params<double>(cs).coefficient;
    o = simulate<Law>(spec, cs, v0, dt, csv);
  }
  sum["contact_time_s"] = o.contact_time;
  sum["max_overlap_m"] = o.max_overlap;
  sum["max_force_n"] = o.max_force;
  sum["restitution"] = o.restitution;
  sum["contact_time_hertz_s"] = tc;
  sum["max_overlap_hertz_m"] = dmax;
  sum["max_force_hertz_n"] = fmax;
  sum["mass_kg"] = spec.mass;
  sum["damping_coefficient"] = coefficient;
  sum["dt_s"] = o.dt;
  sum["particles"] = 1;
  sum["steps"] = o.steps;
  sum["simulated_s"] = o.t;
  sum["backend"] = exec::Serial::name;
  sum["scalar"] = "double";
  sum.write();
  std::printf("hertz_impact (%s): t_c %.5g s (elastic Hertz %.5g), delta_max %.5g m (%.5g), F_max %.5g N (%.5g), e %.5f\n",
              damping.c_str(), o.contact_time, tc, o.max_overlap, dmax, o.max_force, fmax, o.restitution);
  io::run_python_code(kPlot, scene.path("plot_contact.py"), {scene.out_dir()});
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sphdem::io::run_driver("hertz_impact", argc, argv, run); }
