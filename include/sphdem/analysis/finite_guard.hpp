#pragma once
/// \file
/// \brief A NaN/Inf guard: a host-side check a driver or test calls after each step, which
/// stops a run at the first step that produced a non-finite value and names the particle
/// (or body), the field and the time.
///
/// Works on `soil::SoilSolver`, `dem::RigidBodySystem` and `sphdem::Solver` (both parts).
/// It copies the state to the host, so call it every step only in small runs; a driver can
/// call it every k steps and before each output, so no output ever holds a NaN.
/// `FiniteGuard` also keeps the time and step of the last state it found finite.
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "sphdem/core/detect.hpp"

namespace sphdem::analysis {

/// Where the first non-finite value sits; `found == false` when every value is finite.
struct NonFinite {
  bool found = false;
  std::string owner;   ///< "soil particle", "wall particle" or "body"
  long index = -1;     ///< particle or body index
  std::string name;    ///< body name (bodies only)
  std::string field;   ///< e.g. "velocity", "stress"
  int component = 0;   ///< component within the field (row-major for tensors)
  double value = 0;
  double time = 0;     ///< solver time after the step that produced it [s]
  long step = 0;       ///< solver step count after that step
  double limit = 0;     ///< > 0: not a NaN but a speed above this limit (FiniteGuard)
  long good_step = -1;  ///< FiniteGuard: the last step found finite (-1: not known)
  double good_time = 0;

  /// One line: "non-finite velocity[1] = nan at soil particle 12, t = 0.0123 s (step 45)", or
  /// "speed 2100 m/s above the limit 1963 m/s at soil particle 7, t = ...".
  std::string message() const {
    char buf[160];
    std::snprintf(buf, sizeof buf, "[%d] = %g at %s %ld", component, value, owner.c_str(), index);
    std::string m = "non-finite " + field + buf;
    if (limit > 0) {
      std::snprintf(buf, sizeof buf, "%s %g m/s above the limit %g m/s at %s %ld", field.c_str(), value, limit, owner.c_str(), index);
      m = buf;
    }
    if (!name.empty()) m += " '" + name + "'";
    std::snprintf(buf, sizeof buf, ", t = %.9g s (step %ld)", time, step);
    m += buf;
    if (good_step >= 0) {
      std::snprintf(buf, sizeof buf, "; last good state t = %.9g s (step %ld)", good_time, good_step);
      m += buf;
    }
    return m;
  }
};

/// Thrown by `check_finite` and `FiniteGuard::check`; `where()` says what went bad.
class NonFiniteError : public std::runtime_error {
 public:
  explicit NonFiniteError(NonFinite w) : std::runtime_error(w.message()), where_(std::move(w)) {}
  const NonFinite& where() const { return where_; }

 private:
  NonFinite where_;
};

namespace detail {
template <class S>
using soil_of_t = decltype(std::declval<S&>().soil());
template <class S>
using bodies_host_t = decltype(std::declval<S&>().bodies_host());
template <class S>
using stress_of_t = decltype(std::declval<const S&>().stress());

/// First non-finite coefficient of an Eigen fixed-size object, -1 if none.
template <class M>
int bad_component(const M& m) {
  for (int k = 0; k < static_cast<int>(m.size()); ++k)
    if (!std::isfinite(static_cast<double>(m.data()[k]))) return k;
  return -1;
}

template <class Vec, class Owner>
bool scan_vectors(const Vec& v, const char* field, Owner&& owner_of, NonFinite& out) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    const int k = bad_component(v[i]);
    if (k < 0) continue;
    out.found = true;
    out.index = static_cast<long>(i);
    out.owner = owner_of(i);
    out.field = field;
    out.component = k;
    out.value = static_cast<double>(v[i].data()[k]);
    return true;
  }
  return false;
}

template <class Vec, class Owner>
bool scan_scalars(const Vec& v, const char* field, Owner&& owner_of, NonFinite& out) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (std::isfinite(static_cast<double>(v[i]))) continue;
    out.found = true;
    out.index = static_cast<long>(i);
    out.owner = owner_of(i);
    out.field = field;
    out.component = 0;
    out.value = static_cast<double>(v[i]);
    return true;
  }
  return false;
}

template <class Soil>
NonFinite find_in_soil(const Soil& s) {
  using Exec = typename Soil::exec_type;
  NonFinite r;
  const auto kind = Exec::to_host(s.kind());
  auto owner = [&](std::size_t i) { return std::string(kind[i] == 0 ? "soil particle" : "wall particle"); };
  // In the order a step computes them (acceleration -> velocity -> position -> density and
  // stress), so the field named is the first one the bad step spoiled.
  if (scan_vectors(Exec::to_host(s.accel()), "acceleration", owner, r) || scan_vectors(Exec::to_host(s.v()), "velocity", owner, r) ||
      scan_vectors(Exec::to_host(s.x()), "position", owner, r) || scan_scalars(Exec::to_host(s.rho()), "density", owner, r) ||
      scan_vectors(Exec::to_host(s.stress()), "stress", owner, r) || scan_scalars(s.kappa_host(), "plastic strain", owner, r)) {
    r.time = static_cast<double>(s.time());
    r.step = s.steps();
  }
  return r;
}

template <class Dem>
NonFinite find_in_bodies(Dem& d) {
  NonFinite r;
  const auto b = d.bodies_host();
  auto check = [&](std::size_t i, const char* field, auto const& m) {
    if (r.found) return;
    const int k = bad_component(m);
    if (k < 0) return;
    r.found = true;
    r.owner = "body";
    r.index = static_cast<long>(i);
    r.name = d.name(static_cast<decltype(d.n_bodies())>(i));
    r.field = field;
    r.component = k;
    r.value = static_cast<double>(m.data()[k]);
  };
  for (std::size_t i = 0; i < b.size() && !r.found; ++i) {
    check(i, "contact force", b[i].f_contact);
    check(i, "velocity", b[i].v);
    check(i, "angular momentum", b[i].l);
    check(i, "position", b[i].x);
    check(i, "orientation", Eigen::Matrix<decltype(b[i].q.w), 4, 1>(b[i].q.w, b[i].q.x, b[i].q.y, b[i].q.z));
  }
  if (r.found) {
    r.time = static_cast<double>(d.time());
    r.step = d.steps();
  }
  return r;
}
}  // namespace detail

/// The first non-finite value of a soil solver, a rigid-body system or a coupled solver.
template <class S>
NonFinite find_non_finite(S& s) {
  if constexpr (sphdem::detail::is_detected_v<detail::soil_of_t, S>) {
    NonFinite r = detail::find_in_soil(s.soil());
    if constexpr (S::has_dem)
      if (!r.found) {
        r = detail::find_in_bodies(s.dem());
        if (r.found) {  // report the coupled solver's clock
          r.time = static_cast<double>(s.time());
          r.step = s.steps();
        }
      }
    return r;
  } else if constexpr (sphdem::detail::is_detected_v<detail::bodies_host_t, S>) {
    return detail::find_in_bodies(s);
  } else {
    static_assert(sphdem::detail::is_detected_v<detail::stress_of_t, S>,
                  "find_non_finite: S must be a SoilSolver, a RigidBodySystem or a sphdem::Solver");
    return detail::find_in_soil(s);
  }
}

/// Throws NonFiniteError naming the first non-finite value.
template <class S>
void check_finite(S& s) {
  NonFinite r = find_non_finite(s);
  if (r.found) throw NonFiniteError(std::move(r));
}

/// Fastest soil particle and fastest free body: (speed, index, owner, body name).
template <class S>
NonFinite fastest(S& s) {
  NonFinite r;
  r.field = "speed";
  r.value = -1;
  auto soil_part = [&](const auto& soil) {
    using Exec = typename std::decay_t<decltype(soil)>::exec_type;
    const auto v = Exec::to_host(soil.v());
    const auto k = Exec::to_host(soil.kind());
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double sp = static_cast<double>(v[i].norm());
      if (k[i] == 0 && sp > r.value) {
        r.value = sp;
        r.index = static_cast<long>(i);
        r.owner = "soil particle";
      }
    }
  };
  auto body_part = [&](auto& dem) {
    const auto b = dem.bodies_host();
    for (std::size_t i = 0; i < b.size(); ++i) {
      const double sp = static_cast<double>(b[i].v.norm());
      if (!b[i].fixed && sp > r.value) {
        r.value = sp;
        r.index = static_cast<long>(i);
        r.owner = "body";
        r.name = dem.name(static_cast<decltype(dem.n_bodies())>(i));
      }
    }
  };
  if constexpr (sphdem::detail::is_detected_v<detail::soil_of_t, S>) {
    soil_part(s.soil());
    if constexpr (S::has_dem) body_part(s.dem());
  } else if constexpr (sphdem::detail::is_detected_v<detail::bodies_host_t, S>) {
    body_part(s);
  } else {
    soil_part(s);
  }
  r.time = static_cast<double>(s.time());
  r.step = s.steps();
  return r;
}

/// \brief Call `check(solver)` after each step: throws NonFiniteError at the first step whose
/// state holds a NaN or Inf or, with a `max_speed`, a soil particle or free body faster than
/// it (a run-away that is still finite: an unstable run can reach 1e8 m/s before any NaN). The
/// message also names the last step found good, whose output a driver has written and keeps.
/// A limit a scene cannot physically exceed: its free-fall speed, or the P-wave speed
/// (SoilSolver::wave_speed(), beyond which the weakly compressible model does not hold).
class FiniteGuard {
 public:
  explicit FiniteGuard(double max_speed = std::numeric_limits<double>::infinity()) : max_speed_(max_speed) {}

  template <class S>
  void check(S& s) {
    NonFinite r = find_non_finite(s);
    if (!r.found && max_speed_ < std::numeric_limits<double>::infinity()) {
      NonFinite f = fastest(s);
      if (f.value > max_speed_) {
        r = std::move(f);
        r.found = true;
        r.limit = max_speed_;
      }
    }
    if (!r.found) {
      good_time_ = static_cast<double>(s.time());
      good_step_ = s.steps();
      return;
    }
    r.good_step = good_step_;
    r.good_time = good_time_;
    throw NonFiniteError(std::move(r));
  }
  double last_good_time() const { return good_time_; }
  long last_good_step() const { return good_step_; }
  double max_speed() const { return max_speed_; }

 private:
  double max_speed_;
  double good_time_ = 0;
  long good_step_ = -1;
};

}  // namespace sphdem::analysis
