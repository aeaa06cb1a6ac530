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

#include <CGAL_bof/config.h>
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
  void add_step(int a, int b);

  int m_nb = 0;
  std::vector<Step> m_steps;
  std::vector<Piece> m_pieces;
};

struct Dp_buffers
{
  std::vector<double> value;        // (T+1)^2
  std::vector<std::int16_t> step;   // (T+1)^2, index of the best incoming step, −1 if none
  std::vector<double> cross, arg;   // T+1, the step values and the best step (as a double) of one row
};

// Maximises <q1, (q2, γ)> over the paths of `steps` within the band |i − j| ≤ band, given the
// table P (T x T, row-major, P[x*T + y] = q1_x · q2_y). Writes γ at the T+1 nodes i/T
// (γ_0 = 0, γ_T = 1, linear inside each step) and returns the maximal inner product.
CGAL_BOF_INLINE double dp_reparametrization(const double* P, int T, const Dp_steps& steps, int band, Dp_buffers& buf,
                                   std::vector<double>& gamma);

} // namespace internal
} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Curve_distance/internal/dp_grid_impl.h>
#endif

#endif // CGAL_BOF_CURVE_DISTANCE_INTERNAL_DP_GRID_H
