// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CURVE_DISTANCE_INTERNAL_DP_GRID_IMPL_H
#define CGAL_BOF_CURVE_DISTANCE_INTERNAL_DP_GRID_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Curve_distance/internal/dp_grid.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Curve_distance/internal/dp_grid.h>

namespace CGAL_bof {
namespace internal {

// The candidates of one step for the nodes j0..jhi of a row: v_j = E_k[j] + Σ_p w_p rows_p[j] (the
// step value summed in piece order from 0, as a cell-by-cell loop would), kept in (Ei, arg) where
// strictly greater. Written so that it compiles to packed adds, compares and blends: Ei and arg
// are the current row and its step buffer, which no other pointer reaches.
constexpr int dp_fused_pieces = 6;
template <int NP>
inline void dp_relax(const double* const* rows, const double* w, const double* Ek, double* __restrict Ei,
                     double* __restrict arg, double sd, int j0, int jhi)
{
  const double* r[NP];
  double wp[NP];
  for(int p = 0; p < NP; ++p)
  {
    r[p] = rows[p];
    wp[p] = w[p];
  }
  for(int j = j0; j <= jhi; ++j)
  {
    double c = 0;
    for(int p = 0; p < NP; ++p) c += wp[p] * r[p][j];
    const double v = Ek[j] + c, current = Ei[j], a = arg[j];
    const double best = v > current ? v : current;
    const double best_arg = v > current ? sd : a;
    Ei[j] = best;
    arg[j] = best_arg;
  }
}

CGAL_BOF_INLINE double dp_reparametrization(const double* P, int T, const Dp_steps& steps, int band, Dp_buffers& buf,
                                   std::vector<double>& gamma)
{
  const int n = T + 1;
  const double none = -std::numeric_limits<double>::infinity();
  if(band < 1) band = 1;
  buf.value.assign(std::size_t(n) * std::size_t(n), none);
  buf.step.assign(std::size_t(n) * std::size_t(n), std::int16_t(-1));
  double* E = buf.value.data();
  std::int16_t* S = buf.step.data();
  E[0] = 0;
  const auto& st = steps.steps();
  const Dp_steps::Piece* pc = steps.pieces().data();
  const int ns = int(st.size());
  // Row by row: every step has a ≥ 1, so the nodes of row i depend only on earlier rows and a
  // row is computed for all its j at once, step by step (contiguous, branch-free loops over j).
  // Same sums in the same order and the same strict-> tie-breaking in step order as a cell-by-cell
  // loop, so the result is bit-identical to it (test `DpRowByRowEqualsCellByCell`).
  buf.cross.resize(std::size_t(n));
  buf.arg.resize(std::size_t(n)); // reset row by row
  double* cross = buf.cross.data();
  double* arg = buf.arg.data();
  for(int i = 1; i <= T; ++i)
  {
    const int jlo = std::max(1, i - band), jhi = std::min(T, i + band);
    double* Ei = E + std::size_t(i) * std::size_t(n);
    std::int16_t* Si = S + std::size_t(i) * std::size_t(n);
    for(int j = jlo; j <= jhi; ++j) arg[j] = -1;
    for(int s = 0; s < ns; ++s)
    {
      const Dp_steps::Step& step = st[std::size_t(s)];
      const int k = i - step.a;
      if(k < 0) continue;
      const int j0 = std::max(jlo, step.b);
      if(j0 > jhi) continue;
      const int b = step.b;
      const int np = step.last - step.first;
      const double* Ek = E + std::ptrdiff_t(k) * n - b; // row k < i: no overlap with row i
      const double sd = double(s);
      const double* rows[dp_fused_pieces];
      double w[dp_fused_pieces];
      if(np <= dp_fused_pieces)
      {
        for(int p = 0; p < np; ++p)
        {
          rows[p] = P + std::ptrdiff_t(k + pc[step.first + p].dx) * T + pc[step.first + p].dy - b;
          w[p] = pc[step.first + p].weight;
        }
        switch(np)
        {
        case 1: dp_relax<1>(rows, w, Ek, Ei, arg, sd, j0, jhi); break;
        case 2: dp_relax<2>(rows, w, Ek, Ei, arg, sd, j0, jhi); break;
        case 3: dp_relax<3>(rows, w, Ek, Ei, arg, sd, j0, jhi); break;
        case 4: dp_relax<4>(rows, w, Ek, Ei, arg, sd, j0, jhi); break;
        case 5: dp_relax<5>(rows, w, Ek, Ei, arg, sd, j0, jhi); break;
        default: dp_relax<6>(rows, w, Ek, Ei, arg, sd, j0, jhi); break;
        }
        continue;
      }
      // Steps of many pieces (large neighbourhoods): the step values through a buffer.
      for(int j = j0; j <= jhi; ++j) cross[j] = 0;
      for(int p = step.first; p < step.last; ++p)
      {
        const double wp = pc[p].weight;
        const double* row = P + std::ptrdiff_t(k + pc[p].dx) * T + pc[p].dy - b;
        for(int j = j0; j <= jhi; ++j) cross[j] += wp * row[j];
      }
      const double* summed[1] = {cross};
      const double one[1] = {1.0}; // 0 + 1·x = x: the same values
      dp_relax<1>(summed, one, Ek, Ei, arg, sd, j0, jhi);
    }
    for(int j = jlo; j <= jhi; ++j) Si[j] = std::int16_t(arg[j]);
  }
  // Back-tracking: γ at the path vertices, linear inside each step.
  gamma.assign(std::size_t(n), 0.0);
  int i = T, j = T;
  while(i > 0 && j > 0)
  {
    const int s = S[i * n + j];
    if(s < 0) break; // cannot happen: the diagonal is always feasible
    const int a = st[std::size_t(s)].a, b = st[std::size_t(s)].b;
    for(int x = 0; x <= a; ++x) gamma[std::size_t(i - a + x)] = (double(j - b) + double(x * b) / double(a)) / double(T);
    i -= a;
    j -= b;
  }
  // Normalisation γ ← (γ − γ_0)/(γ_T − γ_0) (exact already: γ_0 = 0, γ_T = 1).
  const double g0 = gamma.front(), g1 = gamma.back();
  for(double& g : gamma) g = (g - g0) / (g1 - g0);
  return E[T * n + T] / double(T);
}

CGAL_BOF_INLINE void Dp_steps::add_step(int a, int b)
{
  // Breakpoints of [0, a] (t in units of 1/T) in units of 1/b: integers x·b and y·a.
  std::vector<int> br;
  for(int x = 0; x <= a; ++x) br.push_back(x * b);
  for(int y = 1; y < b; ++y) br.push_back(y * a);
  std::sort(br.begin(), br.end());
  br.erase(std::unique(br.begin(), br.end()), br.end());
  Step st{a, b, int(m_pieces.size()), 0};
  const double slope = std::sqrt(double(b) / double(a));
  for(std::size_t p = 0; p + 1 < br.size(); ++p)
  {
    const int t0 = br[p], t1 = br[p + 1];
    const int dx = (t0 + t1) / (2 * b); // floor of the midpoint, in cells of q1
    const int dy = (t0 + t1) / (2 * a); // in cells of q2: u = t·b/a
    m_pieces.push_back({dx, dy, slope * double(t1 - t0) / double(b)});
  }
  st.last = int(m_pieces.size());
  m_steps.push_back(st);
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_CURVE_DISTANCE_INTERNAL_DP_GRID_IMPL_H
