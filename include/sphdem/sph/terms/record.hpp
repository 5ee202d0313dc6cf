#pragma once
/// \file
/// \brief What a particle offers its neighbors in the momentum sweep, packed so one pair reads
/// one record; and the pair context the momentum terms see.
#include "sphdem/core/types.hpp"
#include "sphdem/neighbor/pair_sweep.hpp"

namespace sphdem::sph::terms {

/// One particle's record (soil or wall; walls carry their extrapolated state): what a pair
/// reads of its neighbour j, and nothing more. Positions are not in it (the pair geometry has
/// x_ij), nor is the consistent walls' traction (SoilParticles::tw, allocated only while they are
/// on): in 3D double it is 128 bytes, one cache line of the card; in 3D float 64. Aligned to 16
/// bytes so the card reads it in 16-byte loads (soil/records.hpp), not field by field.
template <class Real, int Dim>
struct alignas(16) Record {
  Mat<Real, Dim> s;    ///< sigma / rho^2 (in-plane block)
  Vec<Real, Dim> v;    ///< velocity; walls: the ghost velocity of the slip condition
  Real m;              ///< mass
  Real rho;            ///< density
  Real vol;            ///< m / rho
  int kind;            ///< soil::ParticleKind
};

/// A pair (i, j) of the momentum sweep as the terms see it.
template <class Real, int Dim>
struct MomentumPair {
  const Record<Real, Dim>& i;
  const Record<Real, Dim>& j;
  const neighbor::PairGeometry<Real, Dim>& g;
  Real vx;  ///< v_ij . x_ij (< 0: approaching)
};

}  // namespace sphdem::sph::terms
