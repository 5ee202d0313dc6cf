#pragma once
/// \file
/// \brief Where the sweeps find a particle's momentum record: stored by the record pass (the
/// default), or rebuilt for each pair from the particle arrays (option::RecordOnTheFly). Both
/// build it with make_record, so the sums have the same bits either way.
#include <cstring>
#include <type_traits>

#include "sphdem/core/macros.hpp"
#include "sphdem/core/types.hpp"
#include "sphdem/soil/boundary.hpp"
#include "sphdem/soil/stress.hpp"
#include "sphdem/sph/terms/record.hpp"

namespace sphdem::soil::detail {

/// a * b rounded on its own: on the card nvcc would fuse a product that feeds a sum into one
/// FMA, so a record built inside the sweep would round differently from a stored one.
template <class Real>
SPHDEM_INLINE Real product_rounded(Real a, Real b) {
#if defined(__CUDA_ARCH__)
  if constexpr (std::is_same_v<Real, float>) return __fmul_rn(a, b);
  else return __dmul_rn(a, b);
#else
  return a * b;
#endif
}

/// A particle's record from its stress (walls: the extrapolated one), the velocity its
/// neighbours see (walls: the ghost velocity), its mass and its density at t_n.
template <class Real, int Dim>
SPHDEM_INLINE sph::terms::Record<Real, Dim> make_record(const Stress<Real>& s, const Vec<Real, Dim>& v, Real m,
                                                        Real rho, int kind) {
  sph::terms::Record<Real, Dim> r;
  const Real inv2 = Real(1) / (rho * rho);
  for (int c = 0; c < Dim; ++c)
    for (int k = 0; k < Dim; ++k) r.s(k, c) = product_rounded(s(k, c), inv2);
  r.v = v;
  r.m = m;
  r.rho = rho;
  r.vol = m / rho;
  r.kind = kind;
  return r;
}

/// `*p` on the host; on the card read in 16-byte loads through the read-only cache: the
/// momentum sweep is bound by the L1's gathers (ncu, docs/performance.md), and one 16-byte load
/// serves four fields. Only for data no thread writes during the kernel.
template <class T>
SPHDEM_INLINE T load_wide(const T* p) {
#if defined(__CUDA_ARCH__)
  static_assert(sizeof(T) % 16 == 0 && alignof(T) % 16 == 0, "load_wide: T must be 16-byte sized and aligned");
  constexpr int n = static_cast<int>(sizeof(T) / 16);
  uint4 raw[n];
  const uint4* src = reinterpret_cast<const uint4*>(p);
#pragma unroll
  for (int k = 0; k < n; ++k) raw[k] = __ldg(src + k);
  T out;
  std::memcpy(static_cast<void*>(&out), raw, sizeof(T));
  return out;
#else
  return *p;
#endif
}

template <class Real, int Dim, bool Stored>
struct RecordSource;

/// Whether a pair source walks the cell grid (neighbor::CellPairs) rather than lists.
template <class Pairs, class = void>
struct walks_grid : std::false_type {};
template <class Pairs>
struct walks_grid<Pairs, std::void_t<decltype(Pairs::walks_grid)>> : std::bool_constant<Pairs::walks_grid> {};

/// The records the record pass stores: one read of 16 words a pair.
template <class Real, int Dim>
struct RecordSource<Real, Dim, true> {
  using Record = sph::terms::Record<Real, Dim>;
  Record* rec;
  SPHDEM_INLINE void store(Index i, const Stress<Real>& s, const Vec<Real, Dim>& v, Real m, Real rho, int kind) const {
    rec[i] = make_record<Real, Dim>(s, v, m, rho, kind);
  }
  SPHDEM_INLINE Record get(Index j) const { return load_wide(rec + j); }
  /// A pair's read: a copy in 16-byte loads (Wide), else a reference (the host: a copy a pair
  /// cost the 2D TBB step 3-4 %; the card's cell sweep: a whole record in registers across its
  /// longer loop cost more than the loads save).
  template <bool Wide>
  SPHDEM_INLINE decltype(auto) read(Index j) const {
    if constexpr (Wide) return get(j);
    else return static_cast<const Record&>(rec[j]);
  }
  SPHDEM_INLINE Real rho(Index j) const { return rec[j].rho; }
  SPHDEM_INLINE Real m(Index j) const { return rec[j].m; }
  SPHDEM_INLINE Real vol(Index j) const { return rec[j].vol; }
  SPHDEM_INLINE int kind(Index j) const { return rec[j].kind; }
};

/// No stored records: the record pass keeps only the density at t_n (the stress sweep overwrites
/// rho while its neighbours read it; walls have no density of their own), and each pair rebuilds
/// its record from the arrays. Valid while stress, v, vg, mass and kind stay as the record pass
/// read them: through the momentum sweep (stress, v) and the stress sweep (mass, kind, rho_n).
template <class Real, int Dim>
struct RecordSource<Real, Dim, false> {
  using Record = sph::terms::Record<Real, Dim>;
  using Point = Vec<Real, Dim>;
  const Stress<Real>* stress;
  const Point *v, *vg;  ///< soil records carry v, walls the ghost velocity vg
  const Real* mass;
  const int* kinds;
  Real* rho_n;
  SPHDEM_INLINE void store(Index i, const Stress<Real>&, const Point&, Real, Real rho, int) const { rho_n[i] = rho; }
  SPHDEM_INLINE Record get(Index j) const {
    const int k = kinds[j];
    return make_record<Real, Dim>(stress[j], k == kSoil ? v[j] : vg[j], mass[j], rho_n[j], k);
  }
  template <bool>
  SPHDEM_INLINE Record read(Index j) const {
    return get(j);
  }
  SPHDEM_INLINE Real rho(Index j) const { return rho_n[j]; }
  SPHDEM_INLINE Real m(Index j) const { return mass[j]; }
  SPHDEM_INLINE Real vol(Index j) const { return mass[j] / rho_n[j]; }
  SPHDEM_INLINE int kind(Index j) const { return kinds[j]; }
};

}  // namespace sphdem::soil::detail
