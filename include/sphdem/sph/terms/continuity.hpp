#pragma once
/// \file
/// \brief The rates of the stress sweep: continuity, velocity gradient, the kernel-gradient
/// moment of the gradient correction, density diffusion and XSPH. docs/theory/soil.md.
#include "sphdem/core/macros.hpp"
#include "sphdem/core/types.hpp"

namespace sphdem::sph::terms {

/// \brief Continuity drho_i/dt += m_j v_ij . grad_i W_ij and the velocity gradient
/// L_i -= V_j v_ij (grad_i W_ij)^T.
struct Continuity {
  template <class Real, int Dim>
  SPHDEM_INLINE static void add(Real& drho, Real m_j, const Vec<Real, Dim>& vij, const Vec<Real, Dim>& gw) {
    drho += m_j * vij.dot(gw);
  }
};
struct VelocityGradient {
  template <class Real, int Dim>
  SPHDEM_INLINE static void add(Mat<Real, Dim>& L, Real vol_j, const Vec<Real, Dim>& vij, const Vec<Real, Dim>& gw) {
    L.noalias() -= vol_j * vij * gw.transpose();
  }
};

/// \brief Kernel gradient correction (Bonet & Lok 1999): L <- L M^-1,
/// M = -sum_j V_j x_ij (grad_i W_ij)^T, where M is well conditioned (det M > 0.2).
struct GradientCorrection {
  template <class Real, int Dim>
  SPHDEM_INLINE static void add_moment(Mat<Real, Dim>& M, Real vol_j, const Vec<Real, Dim>& xij,
                                       const Vec<Real, Dim>& gw) {
    M.noalias() -= vol_j * xij * gw.transpose();
  }
  template <class Real, int Dim>
  SPHDEM_INLINE static void correct(Mat<Real, Dim>& L, const Mat<Real, Dim>& M) {
    Mat<Real, Dim> inv;
    const Real det = adjugate(M, inv);
    // Surface particles with a thin neighborhood keep the plain gradient.
    if (!(det > Real(0.2))) return;
    L = L * (inv / det);
  }

 private:
  /// inv <- adj(M); returns det M.
  template <class Real, int Dim>
  SPHDEM_INLINE static Real adjugate(const Mat<Real, Dim>& M, Mat<Real, Dim>& inv) {
    if constexpr (Dim == 2) {
      inv(0, 0) = M(1, 1);
      inv(1, 1) = M(0, 0);
      inv(0, 1) = -M(0, 1);
      inv(1, 0) = -M(1, 0);
      return M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
    } else {
      inv(0, 0) = M(1, 1) * M(2, 2) - M(1, 2) * M(2, 1);
      inv(0, 1) = M(0, 2) * M(2, 1) - M(0, 1) * M(2, 2);
      inv(0, 2) = M(0, 1) * M(1, 2) - M(0, 2) * M(1, 1);
      inv(1, 0) = M(1, 2) * M(2, 0) - M(1, 0) * M(2, 2);
      inv(1, 1) = M(0, 0) * M(2, 2) - M(0, 2) * M(2, 0);
      inv(1, 2) = M(0, 2) * M(1, 0) - M(0, 0) * M(1, 2);
      inv(2, 0) = M(1, 0) * M(2, 1) - M(1, 1) * M(2, 0);
      inv(2, 1) = M(0, 1) * M(2, 0) - M(0, 0) * M(2, 1);
      inv(2, 2) = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
      return M(0, 0) * inv(0, 0) + M(0, 1) * inv(1, 0) + M(0, 2) * inv(2, 0);
    }
  }
};

/// \brief Density diffusion (Molteni & Colagrossi 2009):
/// drho_i/dt += 2 delta h c (rho_j - rho_i) |grad W_ij| / r_ij V_j (soil pairs).
struct DensityDiffusion {
  template <class Real>
  struct Params {
    Real coefficient = Real(0);  ///< 2 delta h c
  };
  template <class Real>
  SPHDEM_INLINE static void add(const Params<Real>& p, Real& drho, Real rho_i, Real rho_j, Real fw, Real vol_j) {
    drho += p.coefficient * (rho_j - rho_i) * (-fw) * vol_j;
  }
};

/// \brief XSPH (Monaghan 1989): dx_i/dt = v_i + eps sum_j m_j / rho_ij (v_j - v_i) W_ij.
struct Xsph {
  template <class Real, int Dim>
  SPHDEM_INLINE static void add(Vec<Real, Dim>& xs, Real m_j, Real rho_i, Real rho_j, Real w,
                                const Vec<Real, Dim>& vij) {
    xs -= (m_j / (Real(0.5) * (rho_i + rho_j)) * w) * vij;
  }
};

}  // namespace sphdem::sph::terms
