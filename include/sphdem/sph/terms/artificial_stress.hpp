#pragma once
/// \file
/// \brief Artificial stress against the tensile instability (Gray, Monaghan & Swift 2001;
/// Bui et al. 2008): the pair tensor gains (R_i + R_j) (W_ij / W(dx))^n.
#include <cmath>

#include "sphdem/core/macros.hpp"
#include "sphdem/core/types.hpp"

namespace sphdem::sph::terms {

struct ArtificialStress {
  template <class Real>
  struct Params {
    Real eps = Real(0.5);   ///< epsilon
    Real n = Real(2.55);    ///< exponent n
    Real inv_wdx = Real(0); ///< 1 / W(dx, h)
  };

  /// The particle's R = Q diag(r_a) Q^T, r_a = -eps s_a / rho^2 for tensile principal s_a > 0.
  template <class Real, int Dim>
  SPHDEM_INLINE static Mat<Real, Dim> particle_tensor(const Mat<Real, Dim>& sig, Real eps, Real inv_rho2) {
    // Cyclic Jacobi on the symmetric Dim x Dim block (exact after one rotation in 2D).
    Mat<Real, Dim> a = sig;
    Mat<Real, Dim> q = Mat<Real, Dim>::Identity();
    for (int sweep = 0; sweep < (Dim == 2 ? 1 : 8); ++sweep)
      for (int p = 0; p < Dim - 1; ++p)
        for (int r = p + 1; r < Dim; ++r) rotate(a, q, p, r);
    Mat<Real, Dim> d = Mat<Real, Dim>::Zero();
    for (int k = 0; k < Dim; ++k) d(k, k) = a(k, k) > Real(0) ? -eps * a(k, k) * inv_rho2 : Real(0);
    return q * d * q.transpose();
  }

  /// T += (R_i + R_j) (W_ij / W(dx))^n.
  template <class Real, int Dim>
  SPHDEM_INLINE static void add_to_pair_tensor(const Params<Real>& p, const Mat<Real, Dim>& Ri,
                                               const Mat<Real, Dim>& Rj, Real w, Mat<Real, Dim>& T) {
    const Real f = w * p.inv_wdx;
    T += (Ri + Rj) * std::pow(f, p.n);
  }

 private:
  /// One Jacobi rotation zeroing a(p, r).
  template <class Real, int Dim>
  SPHDEM_INLINE static void rotate(Mat<Real, Dim>& a, Mat<Real, Dim>& q, int p, int r) {
    const Real apr = a(p, r);
    if (apr == Real(0)) return;
    const Real theta = (a(r, r) - a(p, p)) / (Real(2) * apr);
    const Real t = (theta >= Real(0) ? Real(1) : Real(-1)) / (std::abs(theta) + std::sqrt(theta * theta + Real(1)));
    const Real c = Real(1) / std::sqrt(t * t + Real(1));
    const Real s = t * c;
    Mat<Real, Dim> g = Mat<Real, Dim>::Identity();
    g(p, p) = c;
    g(r, r) = c;
    g(p, r) = s;
    g(r, p) = -s;
    a = g.transpose() * a * g;
    q = q * g;
  }
};

}  // namespace sphdem::sph::terms
