// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_INTERNAL_BLOCK_KERNELS_H
#define CGAL_BOF_SPECTRAL_INTERNAL_BLOCK_KERNELS_H

// The dense and sparse kernels of block Lanczos, on blocks of B ∈ {4, 8, 16} vectors held
// row-major (the B values of a row contiguous):
//   project      C = Vᵀ W             (V tall, n × c, column-major; C is c × B)
//   accumulate   W ±= V C
//   ldlt_solve   z ← L⁻ᵀ D⁻¹ L⁻¹ z    (L unit lower triangular, compressed columns)
// Eigen's general product packs V into a buffer on every call, which for B ≤ 16 costs as much as
// the product itself; these read V once, in chunks of rows whose block of W stays in the L1
// cache, four columns of V at a time.
//
// Runtime dispatch: on x86-64 with GCC or Clang, when the translation unit is not already built
// for AVX2, each kernel has a second copy compiled for AVX2 (without FMA) and chosen at run time
// when the CPU has it. Both copies perform the same operations in the same order (the vector
// lanes are the B right-hand sides; no contraction into FMA), so the results are bit for bit the
// same on every CPU.

#include <Eigen/Core>

#include <algorithm>

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__AVX2__)
#define CGAL_BOF_DISPATCH_AVX2 1
#define CGAL_BOF_TARGET_AVX2 __attribute__((target("avx2")))
#else
#define CGAL_BOF_DISPATCH_AVX2 0
#define CGAL_BOF_TARGET_AVX2
#endif

#if defined(__GNUC__)
#define CGAL_BOF_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define CGAL_BOF_ALWAYS_INLINE inline
#endif
// The loops over the few vectors of a row are unrolled at any optimisation level (at -O2 GCC 12
// would keep the accumulators in memory).
#if defined(__clang__)
#define CGAL_BOF_UNROLL _Pragma("unroll")
#elif defined(__GNUC__)
#define CGAL_BOF_UNROLL _Pragma("GCC unroll 16")
#else
#define CGAL_BOF_UNROLL
#endif

namespace CGAL_bof {
namespace internal {
namespace block_kernels {

constexpr Eigen::Index row_chunk = 256;

inline bool cpu_has_avx2()
{
#if CGAL_BOF_DISPATCH_AVX2
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;
#endif
}

// Four doubles: a 256-bit register with AVX2, two 128-bit ones without. Loads, stores and
// broadcasts are macros: a function passing such a value by value would draw GCC's note that the
// ABI of 256-bit arguments differs without AVX.
#if defined(__GNUC__)
typedef double Pack __attribute__((vector_size(32), aligned(8), __may_alias__));
#define CGAL_BOF_LOAD(p) (*reinterpret_cast<const ::CGAL_bof::internal::block_kernels::Pack*>(p))
#define CGAL_BOF_STORE(p, v) (*reinterpret_cast<::CGAL_bof::internal::block_kernels::Pack*>(p) = (v))
#define CGAL_BOF_SPLAT(x) (::CGAL_bof::internal::block_kernels::Pack{(x), (x), (x), (x)})
#define CGAL_BOF_ZERO (::CGAL_bof::internal::block_kernels::Pack{0., 0., 0., 0.})
#else
struct Pack
{
  double v[4];
};
inline Pack load(const double* p) { return Pack{{p[0], p[1], p[2], p[3]}}; }
inline void store(double* p, const Pack& a) { std::copy(a.v, a.v + 4, p); }
inline Pack operator+(const Pack& a, const Pack& b) { return Pack{{a.v[0] + b.v[0], a.v[1] + b.v[1], a.v[2] + b.v[2], a.v[3] + b.v[3]}}; }
inline Pack operator-(const Pack& a, const Pack& b) { return Pack{{a.v[0] - b.v[0], a.v[1] - b.v[1], a.v[2] - b.v[2], a.v[3] - b.v[3]}}; }
inline Pack operator*(const Pack& a, const Pack& b) { return Pack{{a.v[0] * b.v[0], a.v[1] * b.v[1], a.v[2] * b.v[2], a.v[3] * b.v[3]}}; }
inline Pack& operator+=(Pack& a, const Pack& b) { return a = a + b; }
inline Pack& operator-=(Pack& a, const Pack& b) { return a = a - b; }
#define CGAL_BOF_LOAD(p) (::CGAL_bof::internal::block_kernels::load(p))
#define CGAL_BOF_STORE(p, v) (::CGAL_bof::internal::block_kernels::store((p), (v)))
#define CGAL_BOF_SPLAT(x) (::CGAL_bof::internal::block_kernels::Pack{{(x), (x), (x), (x)}})
#define CGAL_BOF_ZERO (::CGAL_bof::internal::block_kernels::Pack{{0., 0., 0., 0.}})
#endif

// Columns of V taken together: enough accumulators to hide the latency of the additions,
// few enough to stay in the 16 vector registers.
template <int B>
constexpr int columns_at_once() { return B >= 16 ? 2 : 4; }

template <int B>
CGAL_BOF_ALWAYS_INLINE void project_body(const double* V, Eigen::Index ldv, Eigen::Index n, Eigen::Index c,
                                         const double* Wr, double* C)
{
  constexpr int P = B / 4, J = columns_at_once<B>();
  std::fill(C, C + c * B, 0.0);
  for(Eigen::Index i0 = 0; i0 < n; i0 += row_chunk)
  {
    const Eigen::Index i1 = (std::min)(n, i0 + row_chunk);
    Eigen::Index j = 0;
    for(; j + J <= c; j += J)
    {
      const double* v[J];
      CGAL_BOF_UNROLL
      for(int q = 0; q < J; ++q) v[q] = V + (j + q) * ldv;
      Pack a[J][P];
      CGAL_BOF_UNROLL
      for(int q = 0; q < J; ++q)
        CGAL_BOF_UNROLL
        for(int p = 0; p < P; ++p) a[q][p] = CGAL_BOF_ZERO;
      for(Eigen::Index i = i0; i < i1; ++i)
      {
        Pack w[P];
        CGAL_BOF_UNROLL
        for(int p = 0; p < P; ++p) w[p] = CGAL_BOF_LOAD(Wr + i * B + 4 * p);
        CGAL_BOF_UNROLL
        for(int q = 0; q < J; ++q)
        {
          const Pack x = CGAL_BOF_SPLAT(v[q][i]);
          CGAL_BOF_UNROLL
          for(int p = 0; p < P; ++p) a[q][p] += x * w[p];
        }
      }
      CGAL_BOF_UNROLL
      for(int q = 0; q < J; ++q)
        CGAL_BOF_UNROLL
        for(int p = 0; p < P; ++p)
        {
          double* out = C + (j + q) * B + 4 * p;
          CGAL_BOF_STORE(out, CGAL_BOF_LOAD(out) + a[q][p]);
        }
    }
    for(; j < c; ++j)
    {
      const double* v0 = V + j * ldv;
      Pack a[P];
      CGAL_BOF_UNROLL
      for(int p = 0; p < P; ++p) a[p] = CGAL_BOF_ZERO;
      for(Eigen::Index i = i0; i < i1; ++i)
      {
        const Pack x = CGAL_BOF_SPLAT(v0[i]);
        CGAL_BOF_UNROLL
        for(int p = 0; p < P; ++p) a[p] += x * CGAL_BOF_LOAD(Wr + i * B + 4 * p);
      }
      CGAL_BOF_UNROLL
      for(int p = 0; p < P; ++p)
      {
        double* out = C + j * B + 4 * p;
        CGAL_BOF_STORE(out, CGAL_BOF_LOAD(out) + a[p]);
      }
    }
  }
}

// W += Sign · V C (Sign = ±1).
template <int B, int Sign>
CGAL_BOF_ALWAYS_INLINE void accumulate_body(const double* V, Eigen::Index ldv, Eigen::Index n, Eigen::Index c,
                                            const double* C, double* Wr)
{
  constexpr int P = B / 4, J = columns_at_once<B>();
  for(Eigen::Index i0 = 0; i0 < n; i0 += row_chunk)
  {
    const Eigen::Index i1 = (std::min)(n, i0 + row_chunk);
    Eigen::Index j = 0;
    for(; j + J <= c; j += J)
    {
      const double* v[J];
      Pack cc[J][P];
      CGAL_BOF_UNROLL
      for(int q = 0; q < J; ++q)
      {
        v[q] = V + (j + q) * ldv;
        CGAL_BOF_UNROLL
        for(int p = 0; p < P; ++p) cc[q][p] = CGAL_BOF_LOAD(C + (j + q) * B + 4 * p);
      }
      for(Eigen::Index i = i0; i < i1; ++i)
        CGAL_BOF_UNROLL
        for(int p = 0; p < P; ++p)
        {
          Pack s = CGAL_BOF_SPLAT(v[0][i]) * cc[0][p];
          CGAL_BOF_UNROLL
          for(int q = 1; q < J; ++q) s += CGAL_BOF_SPLAT(v[q][i]) * cc[q][p];
          double* w = Wr + i * B + 4 * p;
          if(Sign > 0) CGAL_BOF_STORE(w, CGAL_BOF_LOAD(w) + s);
          else CGAL_BOF_STORE(w, CGAL_BOF_LOAD(w) - s);
        }
    }
    for(; j < c; ++j)
    {
      const double* v0 = V + j * ldv;
      Pack c0[P];
      CGAL_BOF_UNROLL
      for(int p = 0; p < P; ++p) c0[p] = CGAL_BOF_LOAD(C + j * B + 4 * p);
      for(Eigen::Index i = i0; i < i1; ++i)
        CGAL_BOF_UNROLL
        for(int p = 0; p < P; ++p)
        {
          const Pack s = CGAL_BOF_SPLAT(v0[i]) * c0[p];
          double* w = Wr + i * B + 4 * p;
          if(Sign > 0) CGAL_BOF_STORE(w, CGAL_BOF_LOAD(w) + s);
          else CGAL_BOF_STORE(w, CGAL_BOF_LOAD(w) - s);
        }
    }
  }
}

template <int B>
CGAL_BOF_ALWAYS_INLINE void ldlt_solve_body(int n, const int* Lp, const int* Li, const double* Lx, const double* inv_d,
                                            double* z)
{
  constexpr int P = B / 4;
  for(int j = 0; j < n; ++j) // L y = z, column-oriented
  {
    Pack xj[P];
    CGAL_BOF_UNROLL
    for(int p = 0; p < P; ++p) xj[p] = CGAL_BOF_LOAD(z + std::size_t(j) * B + 4 * p);
    CGAL_BOF_UNROLL
    for(int k = Lp[j]; k < Lp[j + 1]; ++k)
    {
      double* zi = z + std::size_t(Li[k]) * B;
      const Pack l = CGAL_BOF_SPLAT(Lx[k]);
      CGAL_BOF_UNROLL
      for(int p = 0; p < P; ++p) CGAL_BOF_STORE(zi + 4 * p, CGAL_BOF_LOAD(zi + 4 * p) - l * xj[p]);
    }
  }
  for(int j = 0; j < n; ++j)
  {
    const Pack d = CGAL_BOF_SPLAT(inv_d[j]);
    CGAL_BOF_UNROLL
    for(int p = 0; p < P; ++p) CGAL_BOF_STORE(z + std::size_t(j) * B + 4 * p, CGAL_BOF_LOAD(z + std::size_t(j) * B + 4 * p) * d);
  }
  for(int j = n - 1; j >= 0; --j) // Lᵀ x = y, row-oriented
  {
    Pack acc[P];
    CGAL_BOF_UNROLL
    for(int p = 0; p < P; ++p) acc[p] = CGAL_BOF_LOAD(z + std::size_t(j) * B + 4 * p);
    CGAL_BOF_UNROLL
    for(int k = Lp[j]; k < Lp[j + 1]; ++k)
    {
      const double* zi = z + std::size_t(Li[k]) * B;
      const Pack l = CGAL_BOF_SPLAT(Lx[k]);
      CGAL_BOF_UNROLL
      for(int p = 0; p < P; ++p) acc[p] -= l * CGAL_BOF_LOAD(zi + 4 * p);
    }
    CGAL_BOF_UNROLL
    for(int p = 0; p < P; ++p) CGAL_BOF_STORE(z + std::size_t(j) * B + 4 * p, acc[p]);
  }
}

#if CGAL_BOF_DISPATCH_AVX2
template <int B>
CGAL_BOF_TARGET_AVX2 void project_avx2(const double* V, Eigen::Index ldv, Eigen::Index n, Eigen::Index c,
                                       const double* Wr, double* C)
{
  project_body<B>(V, ldv, n, c, Wr, C);
}
template <int B, int Sign>
CGAL_BOF_TARGET_AVX2 void accumulate_avx2(const double* V, Eigen::Index ldv, Eigen::Index n, Eigen::Index c,
                                          const double* C, double* Wr)
{
  accumulate_body<B, Sign>(V, ldv, n, c, C, Wr);
}
template <int B>
CGAL_BOF_TARGET_AVX2 void ldlt_solve_avx2(int n, const int* Lp, const int* Li, const double* Lx, const double* inv_d,
                                          double* z)
{
  ldlt_solve_body<B>(n, Lp, Li, Lx, inv_d, z);
}
#endif

template <int B>
void project(const double* V, Eigen::Index ldv, Eigen::Index n, Eigen::Index c, const double* Wr, double* C)
{
#if CGAL_BOF_DISPATCH_AVX2
  if(cpu_has_avx2()) return project_avx2<B>(V, ldv, n, c, Wr, C);
#endif
  project_body<B>(V, ldv, n, c, Wr, C);
}

template <int B, int Sign>
void accumulate(const double* V, Eigen::Index ldv, Eigen::Index n, Eigen::Index c, const double* C, double* Wr)
{
#if CGAL_BOF_DISPATCH_AVX2
  if(cpu_has_avx2()) return accumulate_avx2<B, Sign>(V, ldv, n, c, C, Wr);
#endif
  accumulate_body<B, Sign>(V, ldv, n, c, C, Wr);
}

template <int B>
void ldlt_solve(int n, const int* Lp, const int* Li, const double* Lx, const double* inv_d, double* z)
{
#if CGAL_BOF_DISPATCH_AVX2
  if(cpu_has_avx2()) return ldlt_solve_avx2<B>(n, Lp, Li, Lx, inv_d, z);
#endif
  ldlt_solve_body<B>(n, Lp, Li, Lx, inv_d, z);
}

// The padded width of a block of b ≤ 16 vectors.
inline int padded_width(Eigen::Index b) { return b <= 4 ? 4 : b <= 8 ? 8 : 16; }

} // namespace block_kernels
} // namespace internal
} // namespace CGAL_bof

#undef CGAL_BOF_LOAD
#undef CGAL_BOF_STORE
#undef CGAL_BOF_SPLAT
#undef CGAL_BOF_ZERO
#undef CGAL_BOF_UNROLL

#endif // CGAL_BOF_SPECTRAL_INTERNAL_BLOCK_KERNELS_H
