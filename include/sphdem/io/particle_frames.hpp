#pragma once
/// \file
/// \brief VTU frames of a coupled solver's soil and DEM particles, and CSV snapshots per
/// frame for picture scripts: the soil (t, x, y, z, speed, kappa) and the rocks and
/// buildings (t, x, y, z, speed, body, building).
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "sphdem/io/csv.hpp"
#include "sphdem/io/vtk_series.hpp"
#include "sphdem/soil/boundary.hpp"

namespace sphdem::io {

/// \brief soil.pvd and dem.pvd series plus snapshots/soil_NNNN.csv and dem_NNNN.csv in `dir`.
/// `Sim` is a sphdem::Solver with DEM bodies (any backend).
template <class Sim>
class ParticleFrames {
  using Exec = typename Sim::exec_type;

 public:
  explicit ParticleFrames(const std::string& dir) : soil_(dir, "soil"), dem_(dir, "dem"), dir_(dir) {
    std::filesystem::create_directories(std::filesystem::path(dir_) / "snapshots");
  }

  void write(Sim& sim, double t) {
    write_soil(sim, t);
    write_dem(sim, t);
  }
  /// The series so far, for a checkpoint (io/checkpoint.hpp); the snapshot CSVs are per frame.
  template <class Ar>
  void checkpoint(Ar& ar) {
    soil_.checkpoint(ar, "out.soil");
    dem_.checkpoint(ar, "out.dem");
  }

 private:
  template <class P>
  static std::array<double, 3> arr(const P& p) {
    return {p[0], p[1], p[2]};
  }

  void write_soil(Sim& sim, double t) {
    auto& s = sim.soil();
    const auto x = Exec::to_host(s.x());
    const auto v = Exec::to_host(s.v());
    const auto rho = Exec::to_host(s.rho());
    const auto sig = Exec::to_host(s.stress());
    const auto kind = Exec::to_host(s.kind());
    const auto kappa = s.kappa_host();
    std::vector<std::array<double, 3>> pts, vel;
    std::vector<double> speed, kap, dens, pressure, mises;
    char name[64];
    std::snprintf(name, sizeof name, "snapshots/soil_%04zu.csv", soil_.frames());
    CsvWriter snap((std::filesystem::path(dir_) / name).string(), {"t", "x", "y", "z", "speed", "kappa"});
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (kind[i] != soil::kSoil) continue;
      pts.push_back(arr(x[i]));
      vel.push_back(arr(v[i]));
      speed.push_back(v[i].norm());
      kap.push_back(kappa.empty() ? 0.0 : kappa[i]);
      dens.push_back(rho[i]);
      const double p = -(sig[i](0, 0) + sig[i](1, 1) + sig[i](2, 2)) / 3;
      pressure.push_back(p);
      Eigen::Matrix3d dev = sig[i].template cast<double>();
      dev.diagonal().array() += p;
      mises.push_back(std::sqrt(1.5 * dev.cwiseProduct(dev).sum()));
      snap.row({t, x[i][0], x[i][1], x[i][2], speed.back(), kap.back()});
    }
    PointFields f;
    f.vectors["velocity"] = vel;
    f.scalars["speed"] = speed;
    f.scalars["plastic_strain"] = kap;
    f.scalars["density"] = dens;
    f.scalars["pressure"] = pressure;
    f.scalars["von_mises"] = mises;
    soil_.write(t, pts, f);
  }

  void write_dem(Sim& sim, double t) {
    auto& d = sim.dem();
    const auto dx = Exec::to_host(d.x());
    const auto dv = Exec::to_host(d.v());
    const auto body = Exec::to_host(d.body_of());
    const auto bodies = d.bodies_host();
    std::vector<std::array<double, 3>> dp, dvel;
    std::vector<std::int32_t> ids;
    // The snapshot keeps the moving bodies and the buildings, for the 3D views; the fixed
    // ground (most of the particles) is in the VTU frames only.
    char name[64];
    std::snprintf(name, sizeof name, "snapshots/dem_%04zu.csv", dem_.frames());
    CsvWriter snap((std::filesystem::path(dir_) / name).string(), {"t", "x", "y", "z", "speed", "body", "building"});
    for (std::size_t i = 0; i < dx.size(); ++i) {
      dp.push_back(arr(dx[i]));
      dvel.push_back(arr(dv[i]));
      ids.push_back(body[i]);
      const auto& b = bodies[static_cast<std::size_t>(body[i])];
      if (b.fixed && !b.building) continue;
      snap.row({t, dx[i][0], dx[i][1], dx[i][2], dv[i].norm(), double(body[i]), double(b.building)});
    }
    PointFields g;
    g.vectors["velocity"] = dvel;
    g.integers["body"] = ids;
    dem_.write(t, dp, g);
  }

  VtuSeries soil_, dem_;
  std::string dir_;
};

}  // namespace sphdem::io
