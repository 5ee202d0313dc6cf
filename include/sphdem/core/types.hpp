#pragma once
/// \file
/// \brief Fixed-size vector and matrix aliases used throughout sphdem.
#include <Eigen/Core>
#include <cstdint>

namespace sphdem {

/// Index type of particles, cells and bodies.
using Index = std::int32_t;

template <class Real, int Dim>
using Vec = Eigen::Matrix<Real, Dim, 1>;

template <class Real, int Dim>
using Mat = Eigen::Matrix<Real, Dim, Dim>;

}  // namespace sphdem
