// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CURVE_DISTANCE_INTERNAL_DP_GRID_H
#define CGAL_BOF_CURVE_DISTANCE_INTERNAL_DP_GRID_H

// Dynamic programming for the reparametrisation of an SRV (algorithms.md §2.5), on the grid of
// the piecewise-constant SRVs of two closed polygons with the same number of samples T.
//
// - Nodes (i, j), 0 ≤ i, j ≤ T: γ(i/T) = j/T. Paths from (0,0) to (T,T), steps
//   (a, b) with 1 ≤ a, b ≤ nb and gcd(a, b) = 1 (A018805(nb) steps: 19 for nb = 5, 35 for 7,
//   63 for 10); γ is linear on a step, slope b/a ∈ [1/nb, nb].
// - Step value: the *exact* integral ∫ q1(t) · √γ'(t) q2(γ(t)) dt over the step for the
//   piecewise-constant SRVs (q1 constant on [x/T, (x+1)/T), q2 on [y/T, (y+1)/T)): the step splits
//   into a + b − 1 pieces on which both are constant, with precomputed weights, so a step costs
//   a + b − 1 multiply-adds on the table P(x, y) = q1_x · q2_y (like fdasrsf's dp_grid.c, unlike
//   DP.c which reads q2 at the nearest sample).
// - Because the group action is an isometry, ‖q1 − (q2, γ)‖² = ‖q1‖² + ‖q2‖² − 2 <q1, (q2, γ)>
//   for every γ, so maximising the inner product (what is done here) *is* minimising the L²
//   cost, without the elasticity penalty (λ = 0, the reference default). The maximum is exactly
//   symmetric: the transposed path is optimal for (q2, q1) with the same value.
// - Optional band |i − j| ≤ w around the diagonal (the diagonal path is always feasible).

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

namespace CGAL_bof {
namespace internal {

class Dp_steps
{
public:
  struct Piece
  {
    int dx, dy;   // cell of q1 (row) and q2 (column), relative to the start node of the step
    double weight; // length of the piece in t (units of 1/T) times √(b/a)
  };
  struct Step
  {
    int a, b;
    int first, last; // pieces [first, last)
  };

  Dp_steps() = default;

  explicit Dp_steps(int nb) : m_nb(nb)
  {
    // (1,1) first: ties are broken in favour of the diagonal.
    for(int s = 2; s <= 2 * nb; ++s)
      for(int a = 1; a <= nb; ++a)
      {
        const int b = s - a;
        if(b < 1 || b > nb || std::gcd(a, b) != 1) continue;
        add_step(a, b);
      }
  }

  int neighborhood() const { return m_nb; }
  const std::vector<Step>& steps() const { return m_steps; }
  const std::vector<Piece>& pieces() const { return m_pieces; }

private:
  void add_step(int a, int b)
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

  int m_nb = 0;
  std::vector<Step> m_steps;
  std::vector<Piece> m_pieces;
};

struct Dp_buffers
{
  std::vector<double> value;        // (T+1)^2
  std::vector<std::int16_t> step;   // (T+1)^2, index of the best incoming step, −1 if none
};

// Maximises <q1, (q2, γ)> over the paths of `steps` within the band |i − j| ≤ band, given the
// table P (T x T, row-major, P[x*T + y] = q1_x · q2_y). Writes γ at the T+1 nodes i/T
// (γ_0 = 0, γ_T = 1, linear inside each step) and returns the maximal inner product.
inline double dp_reparametrization(const double* P, int T, const Dp_steps& steps, int band, Dp_buffers& buf,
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
  for(int i = 1; i <= T; ++i)
  {
    const int jlo = std::max(1, i - band), jhi = std::min(T, i + band);
    for(int j = jlo; j <= jhi; ++j)
    {
      double best = none;
      int arg = -1;
      for(int s = 0; s < ns; ++s)
      {
        const int k = i - st[std::size_t(s)].a, l = j - st[std::size_t(s)].b;
        if(k < 0 || l < 0) continue;
        const double e = E[k * n + l];
        if(e == none) continue;
        const double* base = P + std::size_t(k) * std::size_t(T) + std::size_t(l);
        double cross = 0;
        for(int p = st[std::size_t(s)].first; p < st[std::size_t(s)].last; ++p)
          cross += pc[p].weight * base[pc[p].dx * T + pc[p].dy];
        const double v = e + cross;
        if(v > best)
        {
          best = v;
          arg = s;
        }
      }
      E[i * n + j] = best;
      S[i * n + j] = std::int16_t(arg);
    }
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

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_CURVE_DISTANCE_INTERNAL_DP_GRID_H
