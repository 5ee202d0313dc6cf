#pragma once
/// \file
/// \brief SoilSolver's per-particle storage: the fields a step carries to the next, the work
/// arrays of the sweeps, the optional fields a model or option needs, their growth when
/// particles are added, and their checkpoint.
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "sphdem/core/types.hpp"
#include "sphdem/soil/boundary.hpp"
#include "sphdem/soil/constitutive.hpp"
#include "sphdem/soil/records.hpp"
#include "sphdem/soil/stress.hpp"
#include "sphdem/sph/terms/record.hpp"

namespace sphdem::soil::detail {

/// Whether an archive counts bytes (analysis/memory.hpp) rather than saving or restoring.
template <class Ar, class = void>
struct counts_scratch : std::false_type {};
template <class Ar>
struct counts_scratch<Ar, std::void_t<decltype(Ar::counts_scratch)>> : std::bool_constant<Ar::counts_scratch> {};

/// \brief The backend vectors of SoilSolver's particles (soil and walls), one entry a particle.
/// `Kappa`, `Xsph`, `ArtStress`: whether the model keeps plastic strain, and the XSPH and
/// artificial-stress options are on; `StoredRecord`: records stored (else only their density,
/// option::RecordOnTheFly). A field nobody needs is an Empty.
template <class Exec, class Real, int Dim, bool Kappa, bool Xsph, bool ArtStress, bool StoredRecord = true>
struct SoilParticles {
  using Point = Vec<Real, Dim>;
  using Tensor = Mat<Real, Dim>;
  using StressT = Stress<Real>;
  using Record = sph::terms::Record<Real, Dim>;
  template <class T>
  using vector = typename Exec::template vector<T>;

  // State a step carries to the next.
  vector<Point> x, v, normal;
  vector<Real> rho, mass;
  vector<StressT> stress;
  vector<int> kind;
  std::conditional_t<Kappa, vector<Real>, Empty> kappa;
  // Work of the sweeps (a checkpoint keeps them too, the next step starts from them; not the
  // records, which each step rebuilds before reading).
  vector<Point> accel, x_build;
  vector<Point> vg;  ///< velocity seen by the gradient: soil v, walls the ghost velocity
  vector<Real> mu_max;
  std::conditional_t<StoredRecord, vector<Record>, Empty> rec;
  std::conditional_t<StoredRecord, Empty, vector<Real>> rho_n;  ///< RecordOnTheFly: rho at t_n (walls: extrapolated)
  /// The consistent walls' traction (passes.hpp's RecordPass); empty while they are off, so a
  /// scene without them neither stores nor reads it (keep_wall_traction).
  vector<Point> tw;
  std::conditional_t<Xsph, vector<Point>, Empty> xsph;
  std::conditional_t<ArtStress, vector<Tensor>, Empty> art;

  std::size_t size() const { return x.size(); }
  /// kappa on the host (zeros while the model keeps none).
  std::vector<Real> kappa_host() const {
    if constexpr (Kappa) return Exec::to_host(kappa);
    else return std::vector<Real>(x.size(), Real(0));
  }
  /// The optional fields for a pass: null while the model or option is off.
  Real* kappa_ptr() {
    if constexpr (Kappa) return Exec::ptr(kappa);
    else return nullptr;
  }
  Point* xsph_ptr() {
    if constexpr (Xsph) return Exec::ptr(xsph);
    else return nullptr;
  }
  Tensor* art_ptr() {
    if constexpr (ArtStress) return Exec::ptr(art);
    else return nullptr;
  }
  Point* tw_ptr() { return tw.empty() ? nullptr : Exec::ptr(tw); }
  /// Where the sweeps read the records (soil/records.hpp).
  RecordSource<Real, Dim, StoredRecord> records() {
    if constexpr (StoredRecord) return {Exec::ptr(rec)};
    else return {Exec::ptr(stress), Exec::ptr(v), Exec::ptr(vg), Exec::ptr(mass), Exec::ptr(kind), Exec::ptr(rho_n)};
  }

  /// Allocates tw (zeroed, one entry a particle) when `on`, frees it when not.
  void keep_wall_traction(bool on) {
    const std::size_t n = on ? x.size() : 0;
    if (tw.size() == n && (on || tw.capacity() == 0)) return;
    tw = vector<Point>();
    if (n == 0) return;
    tw.resize(n);
    Exec::fill(tw, Point(Point::Zero()));
  }

  /// Appends particles of one kind at rest: density rho0, mass m, zero stress (and kappa),
  /// unit `normals`; the work arrays grow to the new size, zeroed.
  void append(const std::vector<Point>& pts, ParticleKind k, const std::vector<Point>& normals, Real rho0, Real m) {
    for (std::size_t i = 0; i < pts.size(); ++i)
      for (int d = 0; d < Dim; ++d)
        if (!std::isfinite(static_cast<double>(pts[i][d])))
          throw std::invalid_argument("SoilSolver: particle position " + std::to_string(i) + " is not finite");
    auto hx = Exec::to_host(x);
    auto hv = Exec::to_host(v);
    auto hrho = Exec::to_host(rho);
    auto hm = Exec::to_host(mass);
    auto hs = Exec::to_host(stress);
    auto hk = Exec::to_host(kind);
    auto hn = Exec::to_host(normal);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      hx.push_back(pts[i]);
      hv.push_back(Point::Zero());
      hrho.push_back(rho0);
      hm.push_back(m);
      hs.push_back(StressT::Zero());
      hk.push_back(k);
      hn.push_back(normals[i]);
    }
    Exec::from_host(x, hx);
    Exec::from_host(v, hv);
    Exec::from_host(rho, hrho);
    Exec::from_host(mass, hm);
    Exec::from_host(stress, hs);
    Exec::from_host(kind, hk);
    Exec::from_host(normal, hn);
    if constexpr (Kappa) {
      auto hkap = Exec::to_host(kappa);
      hkap.resize(hx.size(), Real(0));
      Exec::from_host(kappa, hkap);
    }
    resize_work(hx.size());
  }

  /// Saves or restores every field (io/checkpoint.hpp); `true`: a size mismatch is an error.
  template <class Ar>
  void checkpoint(Ar& ar, const std::string& p) {
    ar.template vec<Exec>(p + ".x", x, true);
    ar.template vec<Exec>(p + ".v", v, true);
    ar.template vec<Exec>(p + ".rho", rho, true);
    ar.template vec<Exec>(p + ".mass", mass, true);
    ar.template vec<Exec>(p + ".stress", stress, true);
    ar.template vec<Exec>(p + ".kind", kind, true);
    ar.template vec<Exec>(p + ".normal", normal, true);
    ar.template vec<Exec>(p + ".x_build", x_build);  // the last build's: fewer after an append
    ar.template vec<Exec>(p + ".vg", vg, true);
    ar.template vec<Exec>(p + ".accel", accel, true);
    ar.template vec<Exec>(p + ".mu_max", mu_max, true);
    // Every step's record pass rebuilds the records (or their density) before anything reads
    // them, so a checkpoint leaves them out, and their padding bytes with them; a byte count
    // (analysis/memory.hpp) keeps them.
    if constexpr (counts_scratch<Ar>::value) {
      if constexpr (StoredRecord) ar.template vec<Exec>(p + ".rec", rec, true);
      else ar.template vec<Exec>(p + ".rho_n", rho_n, true);
    }
    ar.template vec<Exec>(p + ".tw", tw);  // empty while consistent walls are off
    if constexpr (Kappa) ar.template vec<Exec>(p + ".kappa", kappa, true);
    if constexpr (Xsph) ar.template vec<Exec>(p + ".xsph", xsph, true);
    if constexpr (ArtStress) ar.template vec<Exec>(p + ".art", art, true);
    if constexpr (!Ar::saving) check_restored("checkpoint " + ar.path() + ": '" + p);
  }

 private:
  /// A checkpoint whose checksum holds may still have been edited or written by another build:
  /// refuses non-finite values, densities and masses <= 0 and unknown kinds, naming the section.
  void check_restored(const std::string& where) const {
    auto fail = [&where](const char* field, std::size_t i, const char* what) {
      throw std::invalid_argument(where + "." + field + "' value " + std::to_string(i) + " " + what);
    };
    auto all_finite = [&](const char* field, const auto& host) {
      for (std::size_t i = 0; i < host.size(); ++i)
        if (!host[i].allFinite()) fail(field, i, "is not finite");
    };
    all_finite("x", Exec::to_host(x));
    all_finite("v", Exec::to_host(v));
    all_finite("normal", Exec::to_host(normal));
    all_finite("stress", Exec::to_host(stress));
    all_finite("x_build", Exec::to_host(x_build));
    all_finite("tw", Exec::to_host(tw));
    if (!tw.empty() && tw.size() != x.size())
      throw std::invalid_argument(where + ".tw' holds " + std::to_string(tw.size()) + " values, not 0 or one a particle (" +
                                  std::to_string(x.size()) + ")");
    const auto hrho = Exec::to_host(rho), hm = Exec::to_host(mass);
    for (std::size_t i = 0; i < hrho.size(); ++i) {
      if (!(hrho[i] > Real(0)) || !std::isfinite(static_cast<double>(hrho[i]))) fail("rho", i, "is not a positive number");
      if (!(hm[i] > Real(0)) || !std::isfinite(static_cast<double>(hm[i]))) fail("mass", i, "is not a positive number");
    }
    const auto hk = Exec::to_host(kind);
    for (std::size_t i = 0; i < hk.size(); ++i)
      if (hk[i] != kSoil && hk[i] != kNoSlipWall && hk[i] != kFreeSlipWall) fail("kind", i, "is not a particle kind");
    if constexpr (Kappa) {
      const auto hkap = Exec::to_host(kappa);
      for (std::size_t i = 0; i < hkap.size(); ++i)
        if (!(hkap[i] >= Real(0)) || !std::isfinite(static_cast<double>(hkap[i]))) fail("kappa", i, "is not a finite plastic strain >= 0");
    }
  }

  /// Work arrays of n particles, zeroed and allocated to n exactly (a growing resize() keeps
  /// up to as much again as slack).
  void resize_work(std::size_t n) {
    const auto exact = [n](auto& w) {
      w = std::decay_t<decltype(w)>();
      w.resize(n);
    };
    exact(accel);
    exact(vg);
    exact(mu_max);
    if constexpr (StoredRecord) exact(rec);
    else {
      exact(rho_n);
      Exec::fill(rho_n, Real(0));
    }
    if constexpr (Xsph) {
      exact(xsph);
      Exec::fill(xsph, Point(Point::Zero()));
    }
    if constexpr (ArtStress) exact(art);
    Exec::fill(accel, Point(Point::Zero()));
    Exec::fill(vg, Point(Point::Zero()));
    Exec::fill(mu_max, Real(0));
  }
};

/// Unit wall normals, `normal_of(i)` for point i (zero stays zero: a no-slip wall needs none).
/// Refuses a kind that is not a wall and a free-slip wall point without a normal.
template <class Point, class NormalOf>
std::vector<Point> wall_normals(std::size_t n, ParticleKind kind, NormalOf&& normal_of) {
  using Real = typename Point::Scalar;
  if (kind != kNoSlipWall && kind != kFreeSlipWall)
    throw std::invalid_argument("SoilSolver::add_wall: kind must be kNoSlipWall or kFreeSlipWall, got " +
                                std::to_string(static_cast<int>(kind)));
  std::vector<Point> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Point ni = normal_of(i);
    const Real len = ni.norm();
    if (kind == kFreeSlipWall && !(len > Real(0)))
      throw std::invalid_argument("SoilSolver::add_wall: a free-slip wall needs a nonzero normal (point " +
                                  std::to_string(i) + ")");
    out[i] = len > Real(0) ? Point(ni / len) : Point(Point::Zero());
  }
  return out;
}

}  // namespace sphdem::soil::detail
