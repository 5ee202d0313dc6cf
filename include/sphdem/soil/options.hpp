#pragma once
/// \file
/// \brief Optional stabilisers of the soil solver, as order-free option tags.
///
/// `SoilSolver<..., option::Xsph, option::ArtificialStress>`: each tag switches
/// on a term with `if constexpr`; without the tag the term, its pre-pass and
/// its storage do not exist. Their coefficients live in SoilParams.
#include <type_traits>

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
/// is ill-conditioned (det M <= 0.2, a thin neighbourhood) keep the plain gradient.
struct GradientCorrection {};

namespace detail {
template <class T, class... Ts>
inline constexpr bool contains = (std::is_same_v<T, Ts> || ...);

template <class T>
inline constexpr bool is_option =
    std::is_same_v<T, ArtificialStress> || std::is_same_v<T, Xsph> || std::is_same_v<T, DensityDiffusion> ||
    std::is_same_v<T, GradientCorrection>;

template <class... Ts>
struct Unique : std::true_type {};
template <class T, class... Ts>
struct Unique<T, Ts...> : std::bool_constant<!contains<T, Ts...> && Unique<Ts...>::value> {};
}  // namespace detail

}  // namespace sphdem::soil::option
