#pragma once
/// \file
/// \brief Rigid clumps of DEM particles, contact sweep through the cell grid, and the
/// velocity-Verlet / quaternion integrator (docs/theory/dem.md).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "sphdem/core/macros.hpp"
#include "sphdem/core/types.hpp"
#include "sphdem/dem/body.hpp"
#include "sphdem/dem/contact_law_concept.hpp"
#include "sphdem/dem/contact_sweep.hpp"
#include "sphdem/dem/energy.hpp"
#include "sphdem/dem/contact_input.hpp"
#include "sphdem/dem/quaternion.hpp"
#include "sphdem/dem/wall.hpp"
#include "sphdem/exec/backend_concept.hpp"
#include "sphdem/exec/ops.hpp"
#include "sphdem/neighbor/cell_grid.hpp"

namespace sphdem::dem {

namespace detail {
/// Exec::segment_chunk where the backend has it, else 0 (one thread per body).
template <class Exec, class = void>
struct SegmentChunk {
  static constexpr int value = 0;
};
template <class Exec>
struct SegmentChunk<Exec, std::void_t<decltype(Exec::segment_chunk)>> {
  static constexpr int value = Exec::segment_chunk;
};
}  // namespace detail

/// \brief A system of rigid bodies (3D) made of spherical DEM particles of one radius each.
///
/// Particles of body b are contiguous. Each step: half kick with the forces of the last step,
/// drift (positions, quaternion), contact sweep at the new positions with predicted
/// velocities, second half kick. External forces per particle (`external_force()`, e.g. the
/// soil's) are held over the step. Contacts are only between particles of different bodies,
/// and between particles and planar walls.
///
/// Cost per step scales with the moving bodies: the particles of fixed bodies sit in a cell
/// grid built once (again only when set_bodies_host moves a fixed body); the free bodies'
/// particles in a grid of cell 2 r_max + skin, rebuilt only when one of them has moved more
/// than the skin since the last build; the sweep runs over the particles of bodies whose load
/// is summed (`BodyState::record_load`), and the per-body sums are segmented
/// (`Exec::segment_chunk`). A fixed body's pose may change only through set_bodies_host.
///
/// A building (`BodyState::building`) also splits its force and accumulates each part as an
/// impulse beside the total: soil (f_ext), contacts with free bodies (f_free) and the support
/// of fixed bodies and walls (f_contact - f_free), so impulse = impulse_soil + impulse_free +
/// impulse_support + m g t (docs/theory/dem.md, "Impact force"). A scene without a building
/// keeps no per-particle split and runs no extra pass.
/// \tparam Contact a contact law (HertzMindlin, LinearSpringDashpot) with `force(params, input, spring)`.
template <class Contact, class Exec, class Real>
class RigidBodySystem {
  static_assert(ContactLawCheck<Contact, Real>::value, "RigidBodySystem: Contact is not a contact law (see the requirement above)");
  static_assert(exec::BackendCheck<Exec>::value, "RigidBodySystem: Exec is not a backend (see the requirement above)");
  static_assert(Contact::enabled, "RigidBodySystem needs a contact law; NoContact means no RigidBodySystem at all");

 public:
  using V3 = Vec<Real, 3>;
  using M3 = Mat<Real, 3>;
  using Body = BodyState<Real>;
  using Wall = PlanarWall<Real>;
  using Params = typename Contact::template Params<Real>;
  template <class T>
  using vector = typename Exec::template vector<T>;

  /// The contact law's parameters (e.g. `HertzMindlin<>::make_params<Real>(restitution, ...)`).
  explicit RigidBodySystem(const Params& params) : params_(params) {}
  /// The law's default parameters (`Contact::make_params<Real>()`, where the law has them).
  RigidBodySystem() : RigidBodySystem(Contact::template make_params<Real>()) {}

  // ---- building ---------------------------------------------------------------------------

  /// Adds a body; returns its index. Invalidates device arrays until the next step.
  Index add_body(const BodySpec& spec) {
    spec.validate();
    Body b;
    b.x = spec.com.cast<Real>();
    b.v = spec.fixed ? V3::Zero() : V3(spec.velocity.cast<Real>());
    b.mass = static_cast<Real>(spec.fixed ? 0.0 : spec.mass);
    b.inv_mass = spec.fixed ? Real(0) : Real(1.0 / spec.mass);
    if (!spec.fixed) {
      b.inv_inertia_body = spec.inertia.inverse().cast<Real>();
      b.l = (spec.inertia * spec.angular_velocity).cast<Real>();
      b.omega = spec.angular_velocity.cast<Real>();
    }
    b.young = static_cast<Real>(spec.young);
    b.poisson = static_cast<Real>(spec.poisson);
    b.fixed = spec.fixed ? 1 : 0;
    b.building = spec.building ? 1 : 0;
    b.record_load = (!spec.fixed || spec.building || spec.record_load) ? 1 : 0;
    b.first = static_cast<Index>(h_body_of_.size());
    b.count = static_cast<Index>(spec.particles.size());
    b.v_sweep = b.v;
    b.omega_sweep = b.omega;
    const Index id = static_cast<Index>(h_bodies_.size());
    const double vol = spec.particle_volume > 0 ? spec.particle_volume : std::pow(2.0 * spec.particle_radius, 3);
    for (const auto& p : spec.particles) {
      h_body_of_.push_back(id);
      h_offset_.push_back((p - spec.com).cast<Real>());
      h_radius_.push_back(static_cast<Real>(spec.particle_radius));
      h_volume_.push_back(static_cast<Real>(vol));
    }
    max_radius_ = std::max(max_radius_, static_cast<Real>(spec.particle_radius));
    h_bodies_.push_back(b);
    names_.push_back(spec.name);
    dirty_ = true;
    return id;
  }

  void add_wall(const Wall& w) {
    pull_bodies();
    h_walls_.push_back(w);
    dirty_ = true;
  }
  void set_gravity(const Eigen::Vector3d& g) { gravity_ = g.cast<Real>(); }
  /// Uploads host data and evaluates the initial forces. Called by step() when needed.
  void prepare() {
    if (dirty_) upload();
    if (!primed_) {
      moving_built_ = false;
      update_particles(false);
      compute_contacts(Real(0));
      reduce_contacts();
      primed_ = true;
    }
  }

  // ---- stepping ---------------------------------------------------------------------------

  /// One DEM step of length dt with the external forces held.
  void step(Real dt) {
    if (!(dt > Real(0))) throw std::invalid_argument("RigidBodySystem::step: dt must be > 0");
    prepare();
    // Seven loops: each body loop sums its chunks and kicks in one.
    external_then_kick_drift(dt);
    update_particles(true);
    compute_contacts(dt);
    contacts_then_kick(dt);
    update_particles(false);
    time_ += dt;
    ++steps_;
  }

  /// n sub-steps of dt / n (external forces held over all of them).
  void substeps(Real dt, int n) {
    run_substeps(dt, n, [](int) {});
  }

  /// n sub-steps of dt / n with the external forces held; `after(k)` runs on the host before the
  /// first (k = 0) and after each (k = 1..n). It may only queue device work: a pass may run twice.
  ///
  /// Speculative (the default, set_speculative_substeps; with n > 1 and the free bodies' grid
  /// built): each sub-step checks the grid's skin on the device and the host reads the checks
  /// once, at the end, instead of waiting for the card at every sub-step. When a sub-step found
  /// the grid stale, the state saved before the first is restored and the pass runs again with
  /// the host's check at each sub-step, as step() does: the results are those of plain steps.
  /// After a pass the grid is rebuilt early when the largest displacement since its build, grown
  /// again as much as in this pass (twice over), would pass the skin (fewer passes run twice).
  /// `may_speculate` false: one by one, whatever the setting (an observer that must see each).
  template <class After>
  void run_substeps(Real dt, int n, After&& after, bool may_speculate = true) {
    if (n < 1) throw std::invalid_argument("RigidBodySystem::substeps: n must be >= 1, got " + std::to_string(n));
    if (!(dt > Real(0))) throw std::invalid_argument("RigidBodySystem::substeps: dt must be > 0");
    prepare();
    const Real h = dt / static_cast<Real>(n);
    if (may_speculate && speculative_ && n > 1 && moving_built_ && !moving_ids_.empty() && !static_stale_) {
      save_state();
      Exec::fill(stale_flag_, 0);
      speculating_ = true;
      after(0);
      for (int k = 1; k <= n; ++k) {
        step(h);
        after(k);
      }
      speculating_ = false;
      const Real d2 = largest_displacement2(true);
      if (d2 <= skin() * skin()) {
        const Real d = std::sqrt(d2);
        if (early_rebuild_ && d + 2 * std::max(Real(0), d - pass_start_displacement_) > skin()) build_moving_grid();
        else pass_start_displacement_ = d;
        return;
      }
      restore_state();
      ++redos_;
    }
    after(0);
    for (int k = 1; k <= n; ++k) {
      step(h);
      after(k);
    }
    pass_start_displacement_ = 0;  // unknown after a plain pass: taken as just built (rebuilds sooner)
  }

  /// Speculative sub-steps (run_substeps); on by default. `early_rebuild`: rebuild the free
  /// bodies' grid after a pass whose displacement would pass the skin in the next (on by
  /// default; off, the passes give the bits of plain steps).
  void set_speculative_substeps(bool on, bool early_rebuild = true) {
    speculative_ = on;
    early_rebuild_ = early_rebuild;
  }
  bool speculative_substeps() const { return speculative_; }
  /// Speculative passes restored and run again so far (a sub-step found the grid stale).
  long substep_redos() const { return redos_; }

  // The device loops below are public because extended lambdas may not live in private members.

  /// The drift of a free body after its first half kick (forces f, torques t).
  SPHDEM_HOST_DEVICE static void drift(Body& s, const V3& f, const V3& t, Real dt) {
    s.x += s.v * dt;
    // Orientation: exp(omega_mid dt) q, omega_mid at the half-rotated orientation (2nd order).
    const V3 w0 = angular_velocity(s.q, s.inv_inertia_body, s.l);
    const Quat<Real> qh = normalized(rotation_from_vector<Real>(w0 * (dt / 2)) * s.q);
    const V3 wh = angular_velocity(qh, s.inv_inertia_body, s.l);
    s.q = normalized(rotation_from_vector<Real>(wh * dt) * s.q);
    // Predicted end-of-step velocities for the velocity-dependent contact forces.
    s.v_sweep = s.v + f * (s.inv_mass * dt / 2);
    s.omega_sweep = angular_velocity(s.q, s.inv_inertia_body, V3(s.l + t * (dt / 2)));
  }
  /// The end of a free body's second half kick.
  SPHDEM_HOST_DEVICE static void finish_kick(Body& s) {
    s.omega = angular_velocity(s.q, s.inv_inertia_body, s.l);
    s.v_sweep = s.v;
    s.omega_sweep = s.omega;
  }

  /// Half a kick of one body with its current forces f (gravity included) and torques t: the
  /// recorded impulse, momentum and angular momentum. A fixed body only records its impulse
  /// (the load on it) and returns false.
  SPHDEM_HOST_DEVICE static bool half_kick(Body& s, const V3& g, Real dt, V3& f, V3& t) {
    if (s.building) {  // the split, over the same trapezoid as the impulse
      s.impulse_soil += s.f_ext * (dt / 2);
      s.impulse_free += s.f_free * (dt / 2);
      s.impulse_support += (s.f_contact - s.f_free) * (dt / 2);
    }
    if (s.fixed) {
      s.impulse += (s.f_contact + s.f_ext) * (dt / 2);
      return false;
    }
    f = s.f_contact + s.f_ext + g * s.mass;
    t = s.t_contact + s.t_ext;
    s.impulse += f * (dt / 2);
    s.v += f * (s.inv_mass * dt / 2);
    s.l += t * (dt / 2);
    return true;
  }

  /// The external chunk sums, then in one loop over the bodies their sums (f_ext, t_ext) and
  /// the first half kick and drift.
  void external_then_kick_drift(Real dt) {
    const V3* pe = Exec::ptr(ext_);
    const V3* px = Exec::ptr(x_);
    sum_chunks(false, SPHDEM_LAMBDA(Index k, const Body& s, V3& f, V3& t, V3&) {
      f += pe[k];
      t += (px[k] - s.x).cross(pe[k]);
    });
    const V3 g = gravity_;
    sum_bodies(false, SPHDEM_LAMBDA(Body & s, bool summed, const V3& f, const V3& t, const V3&) {
      if (summed) {
        s.f_ext = f;
        s.t_ext = t;
      }
      V3 fk, tk;
      if (half_kick(s, g, dt, fk, tk)) drift(s, fk, tk, dt);
    });
  }

  /// The contact chunk sums, then in one loop over the bodies their sums and the second half kick.
  void contacts_then_kick(Real dt) {
    sum_contact_chunks();
    const V3 g = gravity_;
    sum_bodies(has_building_, SPHDEM_LAMBDA(Body & s, bool summed, const V3& f, const V3& t, const V3& f_free) {
      if (summed) store_contacts(s, f, t, f_free);
      V3 fk, tk;
      if (half_kick(s, g, dt, fk, tk)) finish_kick(s);
    });
  }

  /// Particle positions from the body pose; velocities from the sweep or the final state.
  /// Only the free bodies' particles move; all are updated when a fixed body was moved.
  void update_particles(bool sweep_velocity) {
    const Body* pb = Exec::ptr(bodies_);
    const Index* body_of = Exec::ptr(body_of_);
    const V3* off = Exec::ptr(offset_);
    V3* px = Exec::ptr(x_);
    V3* pv = Exec::ptr(v_);
    const bool all = static_stale_;
    const Index* mid = Exec::ptr(moving_ids_);
    // A speculative pass checks the skin here, at the positions the sweep then uses (the check
    // refresh_moving_grid makes on the host otherwise): moving_x_ is indexed like moving_ids_.
    const bool check = speculating_ && sweep_velocity && !all;
    const V3* px0 = Exec::ptr(moving_x_);
    int* flag = Exec::ptr(stale_flag_);
    const Real s2 = skin() * skin();
    Exec::for_each(all ? x_.size() : moving_ids_.size(), SPHDEM_LAMBDA(int m) {
      const Index k = all ? Index(m) : mid[m];
      const Body& s = pb[body_of[k]];
      const V3 r = to_matrix(s.q) * off[k];
      const V3 xk = s.x + r;
      px[k] = xk;
      pv[k] = (sweep_velocity ? s.v_sweep : s.v) + (sweep_velocity ? s.omega_sweep : s.omega).cross(r);
      if (check && !((xk - px0[m]).squaredNorm() <= s2)) raise_flag(flag);
    });
    if (all) {
      gather(static_ids_, static_x_);
      static_grid_.build(static_x_, contact_cell());
      static_stale_ = false;
    }
  }

  /// Contact grid cell: the largest contact distance, 2 r_max (1 m with no particle at all,
  /// where the grid is empty and any positive edge will do).
  Real contact_cell() const { return max_radius_ > Real(0) ? Real(2) * max_radius_ : Real(1); }

  /// out[m] = x[ids[m]].
  void gather(const vector<Index>& ids, vector<V3>& out) {
    out.resize(ids.size());
    const Index* pi = Exec::ptr(ids);
    const V3* px = Exec::ptr(x_);
    V3* po = Exec::ptr(out);
    Exec::for_each(ids.size(), SPHDEM_LAMBDA(int m) { po[m] = px[pi[m]]; });
  }
  /// Rebuilds the free bodies' grid when one of their particles has moved more than the skin
  /// since the last build (one reduction; the only host round trip of a step without rebuild).
  void refresh_moving_grid() {
    const Index nm = static_cast<Index>(moving_ids_.size());
    if (speculating_) return;  // checked by update_particles on the device, read at the pass's end
    if (moving_built_ && nm > 0 && largest_displacement2(false) <= skin() * skin()) return;
    build_moving_grid();
  }
  void build_moving_grid() {
    gather(moving_ids_, moving_x_);
    moving_grid_.build(moving_x_, contact_cell() + skin());
    moving_built_ = true;
    ++grid_builds_;
    pass_start_displacement_ = 0;
  }

  /// The largest squared displacement of a free body's particle since the grid's build, or
  /// with `or_stale` infinity when a speculative sub-step raised the stale flag (one reduction).
  Real largest_displacement2(bool or_stale) const {
    const V3* px = Exec::ptr(x_);
    const V3* px0 = Exec::ptr(moving_x_);
    const Index* mid = Exec::ptr(moving_ids_);
    const int* flag = or_stale ? Exec::ptr(stale_flag_) : nullptr;
    return Exec::reduce(moving_ids_.size(), Real(0), SPHDEM_LAMBDA(int m) {
      return flag != nullptr && flag[0] != 0 ? std::numeric_limits<Real>::infinity()
                                             : (px[mid[m]] - px0[m]).squaredNorm();
    }, exec::Max{});
  }
  /// Sets *flag to 1 (every writer writes the same value; atomic on the host's threads).
  SPHDEM_HOST_DEVICE static void raise_flag(int* flag) {
#if defined(__CUDA_ARCH__)
    *flag = 1;
#else
    __atomic_store_n(flag, 1, __ATOMIC_RELAXED);
#endif
  }
  /// to = from, as a device loop (no wait for the card).
  template <class T>
  static void copy_into(const vector<T>& from, vector<T>& to) {
    to.resize(from.size());
    const T* src = Exec::ptr(from);
    T* dst = Exec::ptr(to);
    Exec::for_each(from.size(), SPHDEM_LAMBDA(int i) { dst[i] = src[i]; });
  }
  /// The `per` entries of each swept particle (active_ids_) between a particle array and its
  /// packed copy: saving (particle -> packed) or restoring. Only swept particles' entries
  /// change in a sweep (a fixed terrain's 1e5 particles are not copied).
  template <class T>
  void copy_swept(vector<T>& particle, vector<T>& packed, int per, bool saving) {
    const std::size_t n = active_ids_.size() * static_cast<std::size_t>(per);
    if (saving) packed.resize(n);
    const Index* act = Exec::ptr(active_ids_);
    T* pa = Exec::ptr(particle);
    T* pk = Exec::ptr(packed);
    Exec::for_each(n, SPHDEM_LAMBDA(int e) {
      const Index k = act[e / per] * per + e % per;
      if (saving) pk[e] = pa[k];
      else pa[k] = pk[e];
    });
  }
  /// What a step reads that a pass of sub-steps changes (run_substeps): the bodies, the swept
  /// particles' springs read next, dissipation sums and overflow marks, the counters. Particle
  /// positions and velocities follow from the bodies; forces, the other springs and elastic
  /// energies are rewritten by the first sweep before anything reads them.
  void save_state() { swap_state(true); }
  void restore_state() {
    swap_state(false);
    update_particles(false);
  }
  void swap_state(bool saving) {
    if (saving) {
      copy_into(bodies_, saved_.bodies);
      saved_.cur = cur_;
      saved_.time = time_;
      saved_.steps = steps_;
    } else {
      copy_into(saved_.bodies, bodies_);
      cur_ = saved_.cur;
      time_ = saved_.time;
      steps_ = saved_.steps;
    }
    copy_swept(slot_id_[cur_], saved_.slot_id, kContactSlots, saving);
    copy_swept(slot_spring_[cur_], saved_.slot_spring, kContactSlots, saving);
    copy_swept(damping_power_, saved_.damping_power, 1, saving);
    copy_swept(damping_sum_, saved_.damping_sum, 1, saving);
    copy_swept(friction_sum_, saved_.friction_sum, 1, saving);
    copy_swept(overflow_, saved_.overflow, 1, saving);
  }

  /// Contact forces and torques (about the body's com) on every particle of a body whose
  /// load is summed (free, building, record_load); tangential springs carried over from the
  /// previous sweep. Candidates: the free bodies' grid, and for a free body's particle also
  /// the fixed bodies' grid and the walls (ContactSweep).
  void compute_contacts(Real dt) {
    const Index n = static_cast<Index>(active_ids_.size());
    if (n == 0) return;
    refresh_moving_grid();
    const ContactSweep<Contact, Real> sweep = make_sweep(dt);
    Exec::for_each(n, SPHDEM_LAMBDA(int ia) { sweep.run(ia); });
    cur_ = 1 - cur_;
  }

  /// The sweep's view of the arrays: springs read from slot set cur_, written to the other.
  ContactSweep<Contact, Real> make_sweep(Real dt) {
    ContactSweep<Contact, Real> w;
    w.moving = moving_grid_.view();
    w.fixed = static_grid_.view();
    w.moving_ids = Exec::ptr(moving_ids_);
    w.static_ids = Exec::ptr(static_ids_);
    w.active = Exec::ptr(active_ids_);
    w.bodies = Exec::ptr(bodies_);
    w.walls = Exec::ptr(walls_);
    w.n_walls = static_cast<int>(walls_.size());
    w.body_of = Exec::ptr(body_of_);
    w.x = Exec::ptr(x_);
    w.radius = Exec::ptr(radius_);
    w.force = Exec::ptr(force_);
    w.torque = Exec::ptr(torque_);
    w.free_force = has_building_ ? Exec::ptr(free_force_) : nullptr;
    w.old_id = Exec::ptr(slot_id_[cur_]);
    w.old_spring = Exec::ptr(slot_spring_[cur_]);
    w.new_id = Exec::ptr(slot_id_[1 - cur_]);
    w.new_spring = Exec::ptr(slot_spring_[1 - cur_]);
    w.overflow = Exec::ptr(overflow_);
    w.damping_power = Exec::ptr(damping_power_);
    w.damping_sum = Exec::ptr(damping_sum_);
    w.friction_sum = Exec::ptr(friction_sum_);
    w.elastic = Exec::ptr(elastic_);
    w.params = params_;
    w.dt = dt;
    return w;
  }

  /// Per-chunk partial sums (f, t, and with `free_part` a building's part from free bodies) of
  /// the particles [lo, hi) of each chunk of a summed body, in particle order;
  /// `term(k, body, f, t, f_free)` adds particle k's.
  template <class Term>
  void sum_chunks(bool free_part, Term term) {
    const Index* lo = Exec::ptr(chunk_lo_);
    const Index* hi = Exec::ptr(chunk_hi_);
    const Index* cb = Exec::ptr(chunk_body_);
    const Body* pb = Exec::ptr(bodies_);
    V3* cf = Exec::ptr(chunk_f_);
    V3* ct = Exec::ptr(chunk_t_);
    V3* cff = free_part ? Exec::ptr(chunk_free_) : nullptr;
    Exec::for_each(chunk_lo_.size(), SPHDEM_LAMBDA(int c) {
      const Body& s = pb[cb[c]];
      V3 f = V3::Zero(), t = V3::Zero(), ff = V3::Zero();
      for (Index k = lo[c]; k < hi[c]; ++k) term(k, s, f, t, ff);
      cf[c] = f;
      ct[c] = t;
      if (cff != nullptr) cff[c] = ff;
    });
  }

  /// For every body, `each(body, summed, f, t, f_free)`: the sums of its chunk sums in chunk
  /// order (zero, and summed false, for a body whose load is not summed; f_free zero unless
  /// `free_part`, as in sum_chunks).
  template <class Each>
  void sum_bodies(bool free_part, Each each) {
    Body* pb = Exec::ptr(bodies_);
    const Index* bc = Exec::ptr(body_chunk_);
    const V3* cf = Exec::ptr(chunk_f_);
    const V3* ct = Exec::ptr(chunk_t_);
    const V3* cff = free_part ? Exec::ptr(chunk_free_) : nullptr;
    Exec::for_each(bodies_.size(), SPHDEM_LAMBDA(int b) {
      V3 f = V3::Zero(), t = V3::Zero(), ff = V3::Zero();
      for (Index c = bc[b]; c < bc[b + 1]; ++c) {
        f += cf[c];
        t += ct[c];
        if (cff != nullptr) ff += cff[c];
      }
      each(pb[b], bc[b] != bc[b + 1], f, t, ff);
    });
  }

  /// Contact chunk sums: force and torque, and a building's part from free bodies (exactly
  /// zero with no free partner, exactly its contact force with only free ones).
  void sum_contact_chunks() {
    const V3* pf = Exec::ptr(force_);
    const V3* pt = Exec::ptr(torque_);
    const V3* pff = has_building_ ? Exec::ptr(free_force_) : nullptr;
    sum_chunks(has_building_, SPHDEM_LAMBDA(Index k, const Body& s, V3& f, V3& t, V3& ff) {
      f += pf[k];
      t += pt[k];
      if (pff != nullptr && s.building) ff += pff[k];
    });
  }
  SPHDEM_HOST_DEVICE static void store_contacts(Body& s, const V3& f, const V3& t, const V3& f_free) {
    s.f_contact = f;
    s.t_contact = t;
    if (s.building) s.f_free = f_free;
  }

  /// Body contact force and torque = sums over the body's particles (bodies whose load is
  /// summed; others keep zero), without a kick: the forces a step starts from.
  void reduce_contacts() {
    sum_contact_chunks();
    sum_bodies(has_building_, SPHDEM_LAMBDA(Body & s, bool summed, const V3& f, const V3& t, const V3& f_free) {
      if (summed) store_contacts(s, f, t, f_free);
    });
  }

  /// Zeros every body's impulse accumulators (the total and a building's split).
  void reset_impulses() {
    Body* pb = Exec::ptr(bodies_);
    Exec::for_each(bodies_.size(), SPHDEM_LAMBDA(int b) {
      Body& s = pb[b];
      s.impulse = s.impulse_soil = s.impulse_free = s.impulse_support = V3::Zero();
    });
  }

  // ---- access -----------------------------------------------------------------------------

  Index n_particles() const { return static_cast<Index>(h_body_of_.size()); }
  Index n_bodies() const { return static_cast<Index>(h_bodies_.size()); }
  Real time() const { return time_; }
  long steps() const { return steps_; }
  Real max_radius() const { return max_radius_; }
  const Params& params() const { return params_; }
  const std::string& name(Index b) const { return names_.at(b); }

  const vector<V3>& x() const { return x_; }
  const vector<V3>& v() const { return v_; }
  const vector<Real>& radius() const { return radius_; }
  const vector<Real>& volume() const { return volume_; }
  const vector<Index>& body_of() const { return body_of_; }
  const vector<V3>& contact_force() const { return force_; }
  /// Per-particle external force (N), held over the next step; zeroed by nobody but the caller.
  vector<V3>& external_force() {
    if (dirty_) upload();
    return ext_;
  }
  const vector<Body>& bodies() const { return bodies_; }
  vector<Body>& bodies() { return bodies_; }

  /// Host copy of every body's state.
  std::vector<Body> bodies_host() {
    if (dirty_) upload();
    return Exec::to_host(bodies_);
  }
  /// Writes host states back (e.g. to place or push a body between steps); forces are re-evaluated.
  void set_bodies_host(const std::vector<Body>& b) {
    if (dirty_) upload();
    if (b.size() != bodies_.size()) throw std::invalid_argument("set_bodies_host: wrong number of bodies");
    const auto old = Exec::to_host(bodies_);
    bool relist = false;
    for (std::size_t k = 0; k < b.size(); ++k) {
      const Body &o = old[k], &n = b[k];
      relist = relist || o.fixed != n.fixed || o.record_load != n.record_load || o.building != n.building;
      if (o.fixed && (o.x != n.x || o.q.w != n.q.w || o.q.x != n.q.x || o.q.y != n.q.y || o.q.z != n.q.z ||
                      o.v != n.v || o.omega != n.omega || o.v_sweep != n.v_sweep || o.omega_sweep != n.omega_sweep))
        static_stale_ = true;  // a fixed body moved: its particles and their grid follow
    }
    Exec::from_host(bodies_, b);
    primed_ = false;
    if (relist) dirty_ = true;  // fixed / record_load / building changed: index lists and chunks anew
  }
  /// Builds of the free bodies' contact grid so far (skin criterion; see refresh_moving_grid).
  long grid_builds() const { return grid_builds_; }
  /// Skin of the free bodies' grid (m): half the largest particle radius.
  Real skin() const { return max_radius_ / 2; }
  /// Number of particles whose contacts overflowed the history slots (lost springs) so far.
  int slot_overflows() const {
    const Index* p = Exec::ptr(overflow_);
    return Exec::reduce(overflow_.size(), 0, SPHDEM_LAMBDA(int i) { return static_cast<int>(p[i]); }, exec::Plus{});
  }

  /// Saves (Ar::saving) or restores the state a step carries to the next (io/checkpoint.hpp):
  /// bodies (pose, quaternion, momenta, loads, impulses), particle arrays, the tangential
  /// springs of both history buffers, counters. Restore after adding the same bodies and walls;
  /// the contact grids are rebuilt from the positions of their last build, as the run built them.
  template <class Ar>
  void checkpoint(Ar& ar, const std::string& p = "dem") {
    if (dirty_) upload();
    ar.template vec<Exec>(p + ".bodies", bodies_, true);
    ar.template vec<Exec>(p + ".x", x_, true);
    ar.template vec<Exec>(p + ".v", v_, true);
    ar.template vec<Exec>(p + ".force", force_, true);
    ar.template vec<Exec>(p + ".torque", torque_, true);
    ar.template vec<Exec>(p + ".free_force", free_force_, true);
    ar.template vec<Exec>(p + ".ext", ext_, true);
    ar.template vec<Exec>(p + ".overflow", overflow_, true);
    for (int c = 0; c < 2; ++c) {
      ar.template vec<Exec>(p + ".slot_id" + std::to_string(c), slot_id_[c], true);
      ar.template vec<Exec>(p + ".slot_spring" + std::to_string(c), slot_spring_[c], true);
    }
    ar.template vec<Exec>(p + ".moving_x", moving_x_);
    ar.template vec<Exec>(p + ".static_x", static_x_);
    ar.template vec<Exec>(p + ".chunk_f", chunk_f_, true);
    ar.template vec<Exec>(p + ".chunk_t", chunk_t_, true);
    ar.value(p + ".params", params_);
    ar.value(p + ".time", time_);
    ar.value(p + ".steps", steps_);
    ar.value(p + ".primed", primed_);
    ar.value(p + ".cur", cur_);
    ar.value(p + ".moving_built", moving_built_);
    ar.value(p + ".static_stale", static_stale_);
    ar.value(p + ".grid_builds", grid_builds_);
    ar.value(p + ".pass_start_displacement", pass_start_displacement_);
    ar.value(p + ".substep_redos", redos_);
    ar.template vec<Exec>(p + ".damping_power", damping_power_, true);
    ar.template vec<Exec>(p + ".damping_sum", damping_sum_, true);
    ar.template vec<Exec>(p + ".friction_sum", friction_sum_, true);
    ar.template vec<Exec>(p + ".elastic", elastic_, true);
    ar.value(p + ".damping_before", damping_before_);
    ar.value(p + ".friction_before", friction_before_);
    if constexpr (!Ar::saving) {
      h_bodies_ = Exec::to_host(bodies_);
      if (moving_built_) moving_grid_.build(moving_x_, contact_cell() + skin());
      if (!static_stale_) static_grid_.build(static_x_, contact_cell());
    }
  }

  // ---- energy (energy.hpp) ----------------------------------------------------------------

  /// Energy stored in the contacts now and dissipated by damping and friction since the start
  /// (zero for a law without `force_and_power`). Reductions on the backend; no host loop.
  ContactEnergy contact_energy() const {
    ContactEnergy e;
    e.elastic = sum_of(elastic_);
    e.damping_dissipated = damping_before_ + sum_of(damping_sum_);
    e.friction_dissipated = friction_before_ + sum_of(friction_sum_);
    return e;
  }
  /// Kinetic energy of the free bodies: m |v|^2 / 2 + L . omega / 2 (omega from the inertia
  /// tensor at the current orientation).
  double body_kinetic_energy() const {
    if (dirty_) {  // not on the device yet: the host copy (no device loop to run)
      double e = 0;
      for (const Body& b : merged_bodies()) e += body_kinetic(b);
      return e;
    }
    const Body* pb = Exec::ptr(bodies_);
    return Exec::reduce(bodies_.size(), 0.0, SPHDEM_LAMBDA(int b) { return body_kinetic(pb[b]); }, exec::Plus{});
  }
  /// Gravitational potential of the free bodies, -m g . x (zero at the origin).
  double body_potential_energy(const Eigen::Vector3d& gravity) const {
    const V3 g = gravity.cast<Real>();
    if (dirty_) {
      double e = 0;
      for (const Body& b : merged_bodies()) e += body_potential(b, g);
      return e;
    }
    const Body* pb = Exec::ptr(bodies_);
    return Exec::reduce(bodies_.size(), 0.0, SPHDEM_LAMBDA(int b) { return body_potential(pb[b], g); }, exec::Plus{});
  }
  SPHDEM_HOST_DEVICE static double body_kinetic(const Body& s) {
    if (s.fixed) return 0.0;
    const V3 w = angular_velocity(s.q, s.inv_inertia_body, s.l);
    return 0.5 * static_cast<double>(s.mass * s.v.squaredNorm() + s.l.dot(w));
  }
  SPHDEM_HOST_DEVICE static double body_potential(const Body& s, const V3& g) {
    return s.fixed ? 0.0 : -static_cast<double>(s.mass * g.dot(s.x));
  }
  /// Sum of a per-particle array, in double.
  double sum_of(const vector<Real>& a) const {
    const Real* p = Exec::ptr(a);
    return Exec::reduce(a.size(), 0.0, SPHDEM_LAMBDA(int i) { return static_cast<double>(p[i]); }, exec::Plus{});
  }

  /// Total linear momentum of the free bodies.
  Eigen::Vector3d momentum() {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (const auto& b : bodies_host())
      if (!b.fixed) p += (b.v * b.mass).template cast<double>();
    return p;
  }
  /// Translational + rotational kinetic energy of the free bodies (body_kinetic_energy).
  double kinetic_energy() const { return body_kinetic_energy(); }

 private:
  void pull_bodies() {
    if (!dirty_ && !bodies_.empty()) h_bodies_ = Exec::to_host(bodies_);
  }
  void upload() {
    const std::vector<Body> merged = merged_bodies();
    h_bodies_ = merged;
    Exec::from_host(bodies_, merged);
    Exec::from_host(walls_, h_walls_);
    upload_particles();
    build_index_lists(merged);
    dirty_ = false;
    primed_ = false;
    static_stale_ = true;
    moving_built_ = false;
    update_particles(false);
  }

  /// Host bodies with the device state of bodies that already moved; loads zeroed where they
  /// are not summed.
  std::vector<Body> merged_bodies() const {
    std::vector<Body> merged = h_bodies_;
    if (!bodies_.empty()) {
      const auto dev = Exec::to_host(bodies_);
      for (std::size_t b = 0; b < dev.size() && b < merged.size(); ++b) merged[b] = dev[b];
    }
    for (Body& s : merged) {
      s.record_load = (!s.fixed || s.building || s.record_load) ? 1 : 0;
      if (!s.record_load) s.f_contact = s.t_contact = s.f_ext = s.t_ext = V3::Zero();  // read zero load
      if (!s.building) s.f_free = s.impulse_soil = s.impulse_free = s.impulse_support = V3::Zero();
    }
    return merged;
  }

  /// Per-particle arrays: geometry from the host lists, state zeroed, external forces and
  /// springs (cleared) sized to the particles.
  void upload_particles() {
    // The dissipation so far survives the re-upload (the springs and their energy do not).
    damping_before_ += sum_of(damping_sum_);
    friction_before_ += sum_of(friction_sum_);
    Exec::from_host(body_of_, h_body_of_);
    Exec::from_host(offset_, h_offset_);
    Exec::from_host(radius_, h_radius_);
    Exec::from_host(volume_, h_volume_);
    const std::size_t n = h_body_of_.size();
    std::vector<V3> zero(n, V3::Zero());
    std::vector<V3> ext_keep = ext_.size() == 0 ? std::vector<V3>() : Exec::to_host(ext_);
    ext_keep.resize(n, V3::Zero());
    Exec::from_host(x_, zero);
    Exec::from_host(v_, zero);
    Exec::from_host(force_, zero);
    Exec::from_host(torque_, zero);
    has_building_ = std::any_of(h_bodies_.begin(), h_bodies_.end(), [](const Body& b) { return b.building != 0; });
    Exec::from_host(free_force_, has_building_ ? zero : std::vector<V3>());
    Exec::from_host(ext_, ext_keep);
    Exec::from_host(overflow_, std::vector<Index>(n, 0));
    const std::vector<Real> none(n, Real(0));
    for (vector<Real>* e : {&damping_power_, &damping_sum_, &friction_sum_, &elastic_}) Exec::from_host(*e, none);
    for (int c = 0; c < 2; ++c) {
      Exec::from_host(slot_id_[c], std::vector<Index>(n * kContactSlots, -1));
      Exec::from_host(slot_spring_[c], std::vector<V3>(n * kContactSlots, V3::Zero()));
    }
  }

  /// Index lists (free / fixed / summed particles) and the segmented-sum chunks;
  /// set_bodies_host comes back here when fixed or record_load change.
  void build_index_lists(const std::vector<Body>& merged) {
    std::vector<Index> moving, fixed, active, lo, hi, cbody, bchunk{0};
    const int chunk = detail::SegmentChunk<Exec>::value;
    for (std::size_t b = 0; b < merged.size(); ++b) {
      const Body& s = merged[b];
      for (Index k = s.first; k < s.first + s.count; ++k) {
        (s.fixed ? fixed : moving).push_back(k);
        if (s.record_load) active.push_back(k);
      }
      if (s.record_load)
        for (Index k = s.first; k < s.first + s.count; k += (chunk > 0 ? chunk : s.count)) {
          lo.push_back(k);
          hi.push_back(chunk > 0 ? std::min<Index>(k + chunk, s.first + s.count) : s.first + s.count);
          cbody.push_back(static_cast<Index>(b));
        }
      bchunk.push_back(static_cast<Index>(lo.size()));
    }
    Exec::from_host(moving_ids_, moving);
    Exec::from_host(static_ids_, fixed);
    Exec::from_host(active_ids_, active);
    Exec::from_host(chunk_lo_, lo);
    Exec::from_host(chunk_hi_, hi);
    Exec::from_host(chunk_body_, cbody);
    Exec::from_host(body_chunk_, bchunk);
    Exec::from_host(chunk_f_, std::vector<V3>(lo.size(), V3::Zero()));
    Exec::from_host(chunk_t_, std::vector<V3>(lo.size(), V3::Zero()));
    Exec::from_host(chunk_free_, has_building_ ? std::vector<V3>(lo.size(), V3::Zero()) : std::vector<V3>());
  }

  Params params_;
  V3 gravity_ = V3::Zero();
  Real max_radius_ = 0;
  Real time_ = 0;
  long steps_ = 0;
  bool dirty_ = true, primed_ = false;
  int cur_ = 0;

  std::vector<Body> h_bodies_;
  std::vector<std::string> names_;
  std::vector<Wall> h_walls_;
  std::vector<Index> h_body_of_;
  std::vector<V3> h_offset_;
  std::vector<Real> h_radius_, h_volume_;

  vector<Body> bodies_;
  vector<Wall> walls_;
  vector<Index> body_of_;
  vector<V3> offset_, x_, v_, force_, torque_, ext_;
  vector<V3> free_force_;     // per particle: contacts with free bodies (buildings' particles; empty without one)
  bool has_building_ = false;
  vector<Real> radius_, volume_;
  vector<Index> overflow_;
  vector<Real> damping_power_, damping_sum_, friction_sum_, elastic_;  // per particle (ContactSweep)
  double damping_before_ = 0, friction_before_ = 0;  // dissipated before the last upload
  vector<Index> slot_id_[2];
  vector<V3> slot_spring_[2];
  // Contact grids and the index lists that drive the loops (built in upload()).
  vector<Index> moving_ids_, static_ids_, active_ids_;  // free / fixed / load-summed bodies' particles
  vector<V3> moving_x_, static_x_;                      // positions at the last grid build
  neighbor::CellGrid<Exec, Real, 3> moving_grid_, static_grid_;
  bool moving_built_ = false, static_stale_ = true;
  long grid_builds_ = 0;
  // Segmented body sums: chunk c covers particles [lo, hi) of body chunk_body[c]; body b owns
  // chunks [body_chunk[b], body_chunk[b + 1]) (none when its load is not summed).
  vector<Index> chunk_lo_, chunk_hi_, chunk_body_, body_chunk_;
  vector<V3> chunk_f_, chunk_t_;
  vector<V3> chunk_free_;  // a building's chunk sums from free bodies (empty without one)
  // Speculative sub-steps (run_substeps): the state before a pass, the device's stale flag.
  struct Saved {
    vector<Body> bodies;
    vector<Index> slot_id, overflow;
    vector<V3> slot_spring;
    vector<Real> damping_power, damping_sum, friction_sum;
    int cur = 0;
    Real time = 0;
    long steps = 0;
  } saved_;
  vector<int> stale_flag_ = vector<int>(1, 0);
  bool speculative_ = true, early_rebuild_ = true, speculating_ = false;
  Real pass_start_displacement_ = 0;
  long redos_ = 0;
};

}  // namespace sphdem::dem
