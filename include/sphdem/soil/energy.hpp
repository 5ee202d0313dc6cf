#pragma once
/// \file
/// \brief The soil's energy budget: what SoilSolver accumulates once `enable_energy()` is on.
/// Equations and signs: docs/theory/energy.md.
#include <initializer_list>

#include "sphdem/core/macros.hpp"
#include "sphdem/core/types.hpp"

namespace sphdem::soil {

/// \brief Energy channels of the soil, each integrated over the steps since enable_energy() [J].
/// Dissipation channels are energy removed (>= 0 for a dissipative term); work channels are
/// energy put into the soil. Plain doubles so a checkpoint can store and restore them.
struct SoilEnergyChannels {
  double plastic = 0;            ///< constitutive stress work not stored as elastic energy
  double viscosity = 0;          ///< artificial viscosity (soil-soil and soil-wall pairs)
  double wall_repulsion = 0;     ///< short-range wall repulsion
  double damping = 0;            ///< gravity-loading velocity damping (0 in dynamic runs)
  double artificial_stress = 0;  ///< option::ArtificialStress
  double momentum_options = 0;   ///< user momentum terms (option with momentum_term)
  double xsph = 0;               ///< potential energy lost to the XSPH position correction
  double external_work = 0;      ///< work of `add_external` on the soil (the coupling)
  /// Diagnostics, not part of the balance: the stress forces' work on the soil's kinetic
  /// energy (momentum side) and the stress power the constitutive update receives,
  /// integral of V sigma : D dt (constitutive side). Their sum is zero for a discretisation
  /// whose stress work is consistent.
  double stress_work_momentum = 0;
  double stress_work_constitutive = 0;
  /// The parts of the two above from the pairs with wall particles (the momentum from the
  /// walls' extrapolated stress; the velocity gradient from their ghost velocities).
  double stress_work_momentum_walls = 0;
  double stress_work_constitutive_walls = 0;
  /// The part of stress_work_constitutive from the bodies in the velocity gradient (the
  /// coupling's soil_gradient): work the coupling forces did on the soil and the bodies that the
  /// constitutive update stores or dissipates, so the interface did not dissipate it (issue 13).
  double stress_work_constitutive_bodies = 0;
  double gravity_work = 0;  ///< work of gravity on the kinetic energy (integrator check)

  /// Sum of the dissipation channels.
  double dissipated() const {
    return plastic + viscosity + wall_repulsion + damping + artificial_stress + momentum_options + xsph;
  }

  /// Calls f(m) with the pointer to member m of every channel, in declaration order: the one
  /// list for code that treats all channels alike (the ledger's differences).
  template <class F>
  static void for_each_field(F&& f) {
    using C = SoilEnergyChannels;
    for (double C::*m : {&C::plastic, &C::viscosity, &C::wall_repulsion, &C::damping, &C::artificial_stress,
                         &C::momentum_options, &C::xsph, &C::external_work, &C::stress_work_momentum,
                         &C::stress_work_constitutive, &C::stress_work_momentum_walls,
                         &C::stress_work_constitutive_walls, &C::stress_work_constitutive_bodies,
                         &C::gravity_work})
      f(m);
  }
};
static_assert(sizeof(SoilEnergyChannels) == 14 * sizeof(double),
              "SoilEnergyChannels: a channel was added; list it in for_each_field");

/// \brief The soil's energy at one instant [J]: kinetic, gravitational potential (-m g . x, zero
/// at the origin) and stored elastic energy (the model's elastic_energy, 0 if it has none).
struct SoilEnergyState {
  double kinetic = 0, potential = 0, elastic = 0;
};

namespace detail {
/// Per-particle accelerations of the momentum terms that do not store energy, written by the
/// momentum sweep when the budget is on.
template <class Real, int Dim>
struct MomentumSplit {
  Vec<Real, Dim> viscosity, repulsion, art_stress, options;
  Vec<Real, Dim> wall_stress;  ///< the stress term of the pairs with wall particles
};
/// Per-particle work of the last stress update: stress power V sigma : D dt and the part of
/// it not stored as elastic energy.
template <class Real>
struct StressWork {
  Real stress = 0, plastic = 0;
  Real stress_walls = 0;  ///< the part of `stress` from the wall pairs of the velocity gradient
  Real stress_bodies = 0;  ///< the part of `stress` from the bodies' term of the velocity gradient
};
/// Sums of a step's momentum work, reduced over the soil particles.
struct MomentumWorkSums {
  double gravity = 0, viscosity = 0, repulsion = 0, art_stress = 0, options = 0, damping = 0, external = 0,
         stress = 0, xsph = 0, stress_walls = 0;
  SPHDEM_INLINE MomentumWorkSums operator+(const MomentumWorkSums& o) const {
    MomentumWorkSums r;
    r.gravity = gravity + o.gravity;
    r.viscosity = viscosity + o.viscosity;
    r.repulsion = repulsion + o.repulsion;
    r.art_stress = art_stress + o.art_stress;
    r.options = options + o.options;
    r.damping = damping + o.damping;
    r.external = external + o.external;
    r.stress = stress + o.stress;
    r.xsph = xsph + o.xsph;
    r.stress_walls = stress_walls + o.stress_walls;
    return r;
  }
};
/// Three sums in one reduction.
struct Sum3 {
  double a = 0, b = 0, c = 0;
  SPHDEM_INLINE Sum3 operator+(const Sum3& o) const {
    Sum3 r;
    r.a = a + o.a;
    r.b = b + o.b;
    r.c = c + o.c;
    return r;
  }
};
/// Sums of a stress update's work (StressWork over the soil particles).
struct StressWorkSums {
  double stress = 0, plastic = 0, walls = 0, bodies = 0;
  SPHDEM_INLINE StressWorkSums operator+(const StressWorkSums& o) const {
    StressWorkSums r;
    r.stress = stress + o.stress;
    r.plastic = plastic + o.plastic;
    r.walls = walls + o.walls;
    r.bodies = bodies + o.bodies;
    return r;
  }
};
}  // namespace detail

}  // namespace sphdem::soil
