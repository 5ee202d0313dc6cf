#pragma once
/// \file
/// \brief Options of the soil solver, as order-free types.
///
/// `SoilSolver<..., option::Xsph, option::ArtificialStress>`: each built-in tag switches on a
/// term of sph/terms/ with `if constexpr`; without the tag the term, its pre-pass and its
/// storage do not exist. Their coefficients live in SoilParams.
///
/// Options are open: a user's type is an option when it declares a momentum term,
/// \code
///   struct MyDrag {
///     static constexpr bool momentum_term = true;
///     template <class Real, int Dim>   // called for every pair of a soil particle i, after the built-in terms
///     SPHDEM_INLINE static void momentum(const sph::terms::MomentumPair<Real, Dim>& p, Vec<Real, Dim>& accel_i);
///   };
/// \endcode
#include <type_traits>

#include "sphdem/core/macros.hpp"

namespace sphdem::soil::option {

/// \brief Artificial stress against the tensile instability (Gray, Monaghan &
/// Swift 2001; Bui et al. 2008): adds (R_i + R_j) (W_ij / W(dx))^n to the pair
/// stress term, R from the tensile principal stresses. For cohesive soils.
struct ArtificialStress {};

/// \brief XSPH velocity smoothing of the position update (Monaghan 1989):
/// dx_i/dt = v_i + eps sum_j m_j / rho_ij (v_j - v_i) W_ij.
struct Xsph {};

/// \brief Density diffusion (Molteni & Colagrossi 2009 delta-SPH term) in the
/// continuity equation; damps density/stress noise.
struct DensityDiffusion {};

/// \brief Kernel gradient correction of the velocity gradient (Bonet & Lok 1999):
/// L_i <- L_i M_i^-1, M_i = sum_j V_j (x_j - x_i) (grad W_ij)^T, so a linear velocity
/// field gives its exact gradient also near free surfaces. Particles whose moment
/// is ill-conditioned (det M <= 0.2, a thin neighborhood) keep the plain gradient.
struct GradientCorrection {};

/// \brief No stored neighbour lists: every sweep walks the cell grid the lists would be built
/// from, keeping the candidates a list build keeps (the same pairs, in the same order, so the
/// same sums to the bit). Saves the lists' memory (about 740 B per soil particle in 3D) for
/// about 6x more distance tests per pair (27 cells of edge (1 + skin) 2h around the ball of
/// radius (1 + skin) 2h). docs/performance.md measures the trade.
struct CellSweep {};

/// \brief No stored momentum records: each pair rebuilds its neighbour's record (sigma / rho^2,
/// velocity, mass, density, volume, kind) from the particle arrays, with the record pass's own
/// arithmetic, so every sum keeps its bits. Saves the records (16 words a particle: 64 B in 3D
/// float, 128 B in double) for one word (the density at t_n), at the price of rebuilding a
/// record for every pair (a division and Dim^2 products) from five arrays instead of one.
/// With CellSweep it is the smallest layout (docs/performance.md measures both).
struct RecordOnTheFly {};

namespace detail {
template <class T, class... Ts>
inline constexpr bool contains = (std::is_same_v<T, Ts> || ...);

template <class T, class = void>
struct is_momentum_term : std::false_type {};
template <class T>
struct is_momentum_term<T, std::enable_if_t<T::momentum_term>> : std::true_type {};

template <class T>
inline constexpr bool is_builtin =
    std::is_same_v<T, ArtificialStress> || std::is_same_v<T, Xsph> || std::is_same_v<T, DensityDiffusion> ||
    std::is_same_v<T, GradientCorrection> || std::is_same_v<T, CellSweep> || std::is_same_v<T, RecordOnTheFly>;

template <class T>
inline constexpr bool is_option = is_builtin<T> || is_momentum_term<T>::value;

/// A user momentum option's pair contribution (built-in tags: nothing here).
template <class T, class Pair, class Acc>
SPHDEM_INLINE void add_momentum(const Pair& p, Acc& acc) {
  if constexpr (is_momentum_term<T>::value) T::momentum(p, acc);
  else {
    (void)p;
    (void)acc;
  }
}

template <class... Ts>
struct Unique : std::true_type {};
template <class T, class... Ts>
struct Unique<T, Ts...> : std::bool_constant<!contains<T, Ts...> && Unique<Ts...>::value> {};
}  // namespace detail

}  // namespace sphdem::soil::option
