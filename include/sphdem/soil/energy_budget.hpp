#pragma once
// The soil's energy budget (docs/theory/energy.md): the channels accumulated over the run and
// the work arrays the sweeps fill while it is on. A member of SoilSolver; while off it holds
// no memory and the sweeps get null pointers (no work done).
#include <cstddef>
#include <string>

#include "sphdem/core/types.hpp"
#include "sphdem/soil/energy.hpp"
#include "sphdem/soil/passes.hpp"

namespace sphdem::soil::detail {

template <class Exec, class Real, int Dim>
class EnergyBudget {
 public:
  using Point = Vec<Real, Dim>;
  template <class T>
  using vector = typename Exec::template vector<T>;

  bool on() const { return on_; }
  /// Starts or stops it for n particles (the channels keep their values).
  void enable(bool on, std::size_t n) {
    on_ = on;
    resize(on ? n : 0);
  }
  /// After particles were added: the work arrays follow while on.
  void follow_size(std::size_t n) {
    if (on_) resize(n);
  }
  const SoilEnergyChannels& channels() const { return channels_; }
  SoilEnergyChannels& channels() { return channels_; }
  /// Bytes of the work arrays (capacity x element size; analysis/memory.hpp).
  std::size_t bytes() const {
    return split_.capacity() * sizeof(MomentumSplit<Real, Dim>) + work_.capacity() * sizeof(StressWork<Real>) +
           accel_internal_.capacity() * sizeof(Point);
  }
  /// Where the momentum sweep puts each term's acceleration (null while off).
  MomentumSplit<Real, Dim>* split() { return on_ ? Exec::ptr(split_) : nullptr; }
  /// Where the stress update puts its work (null while off).
  StressWork<Real>* work() { return on_ ? Exec::ptr(work_) : nullptr; }
  /// The soil's own accelerations, kept before add_external adds the coupling's.
  void keep_internal(const vector<Point>& accel) {
    if (on_) accel_internal_ = accel;
  }

  /// Each momentum term's work over the coming kick (the kick's mid velocity).
  void add_momentum_work(Index n, const int* kind, const Real* mass, const Point* v, const Point* accel,
                         const Point* xsph, const Point& g, Real dt, Real damp) {
    if (!on_) return;
    const auto w = momentum_work<Exec, Real, Dim>(n, kind, mass, v, accel, Exec::ptr(accel_internal_),
                                                  Exec::ptr(split_), xsph, g, dt, damp);
    SoilEnergyChannels& e = channels_;
    e.gravity_work += w.gravity;
    e.viscosity += w.viscosity;
    e.wall_repulsion += w.repulsion;
    e.artificial_stress += w.art_stress;
    e.momentum_options += w.options;
    e.damping += w.damping;
    e.external_work += w.external;
    e.stress_work_momentum += w.stress;
    e.xsph += w.xsph;
    e.stress_work_momentum_walls += w.stress_walls;
  }
  /// The constitutive update's stress work and its dissipated part.
  void add_stress_work(Index n, const int* kind) {
    if (!on_) return;
    const auto w = stress_work_sums<Exec, Real>(n, kind, Exec::ptr(work_));
    channels_.stress_work_constitutive += w.stress;
    channels_.plastic += w.plastic;
    channels_.stress_work_constitutive_walls += w.walls;
    channels_.stress_work_constitutive_bodies += w.bodies;
  }

  /// Saves or restores the switch and the channels; the work arrays are one step's scratch.
  template <class Ar>
  void checkpoint(Ar& ar, const std::string& p, std::size_t n) {
    ar.value(p + ".energy_on", on_);
    ar.value(p + ".energy", channels_);
    if constexpr (!Ar::saving) resize(on_ ? n : 0);
  }

 private:
  void resize(std::size_t n) {
    split_.resize(n);
    work_.resize(n);
    accel_internal_.resize(n);
    if (n == 0) return;
    const Point z = Point::Zero();
    Exec::fill(split_, MomentumSplit<Real, Dim>{z, z, z, z, z});
    Exec::fill(work_, StressWork<Real>{});
    Exec::fill(accel_internal_, z);
  }

  bool on_ = false;
  SoilEnergyChannels channels_;
  vector<MomentumSplit<Real, Dim>> split_;
  vector<StressWork<Real>> work_;
  vector<Point> accel_internal_;
};

}  // namespace sphdem::soil::detail
