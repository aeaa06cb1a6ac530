// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CURVE_DISTANCE_SQUARE_ROOT_VELOCITY_H
#define CGAL_BOF_CURVE_DISTANCE_SQUARE_ROOT_VELOCITY_H

/// \file Square_root_velocity.h
/// Square-root velocity (SRV) representation of closed curves in R³ (Joshi, Klassen, Srivastava,
/// Jermyn 2007; Srivastava et al., TPAMI 2011), discretised periodically, and the geometry of the
/// closed-curve manifold C used by the elastic distance and the Karcher mean.
///
/// **Discretisation.** A closed curve is given by T ≥ 4 samples x_0..x_{T−1} (3 × T, no duplicated
/// end point; the closing edge x_{T−1} → x_0 is implicit), at parameters s_j = j/T of the circle
/// [0, 1). Its SRV is the 3 × T matrix
/// \f[ v_j = T\,(x_{j+1} - x_j)\ (\text{indices mod } T), \qquad q_j = v_j / \sqrt{|v_j|}\ (q_j = 0 \text{ if } v_j = 0), \f]
/// i.e. the *exact* SRV of the closed polygon through the samples: q is constant on each edge
/// [s_j, s_{j+1}) (equivalently, an O(h²) point sample of the SRV of a smooth curve at the edge
/// midpoints). The inner product is `<q1, q2> = (1/T) Σ_j q1_j · q2_j` (the exact L² product of
/// these piecewise-constant functions), so `‖q‖² = (1/T) Σ |v_j|` is the length of the polygon, and
/// the inverse map is exact: `x_j = x_0 + (1/T) Σ_{m<j} q_m |q_m|`. This is the periodic version
/// of algorithms.md §2.1 with *forward* differences instead of central ones: with central
/// differences the stated inverse is not an inverse (it shifts the curve by half a sample, and
/// for even T the central-difference operator is singular: the alternating sequence (−1)^j is in
/// its kernel), with forward differences curve → q → curve is the identity up to translation.
///
/// **Normalisation.** Translation is removed by the differences; scale by `q ← q/‖q‖` (unit
/// length, the pre-shape sphere). The closure defect is `G(q) = (1/T) Σ_j q_j |q_j| = x_T − x_0`;
/// C = { q : ‖q‖ = 1, G(q) = 0 }. The SRV of a closed polygon satisfies G = 0 exactly, and so
/// does every operation below that goes through a closed polygon (circular shift, rotation, warp):
/// projection onto C (`project_to_closed_srv()`) only changes SRVs that do not come from a
/// closed polygon — averages, exponential-map shootings, user-supplied matrices.
///
/// **Orientation.** The samples are traversed in the given order; reparametrisations are
/// orientation preserving (γ increasing), rotations proper unless a function says otherwise.
///
/// **Warps.** A warp of the moving curve is a start point `start` ∈ R (curve parameter, period 1)
/// and an increasing reparametrisation γ given at the T+1 nodes s_j (`gamma[0] = 0`,
/// `gamma[T] = 1`); the warped curve has the samples `x̃_j = x(start + γ_j)`, where x(·) is the
/// periodic interpolation of the samples (the curve is warped and q recomputed; no numerical
/// derivative of γ is taken): `Warp_interpolation::LINEAR`, the closed polygon (algorithms.md
/// §2.5, fdasrsf's `group_action_by_gamma_coord`), or `Warp_interpolation::CUBIC`, the uniform
/// Catmull–Rom cubic through the samples. Linear interpolation cuts the corners of the polygon:
/// the warped q is then only first-order accurate, and two samplings of one smooth curve stay at
/// an elastic distance of 4e-3 on average (up to 8e-3) for T = 100 after the optimal warp; with
/// the cubic, 2e-4 on average (up to 7e-4) (measured on random smooth curves and random warps
/// with γ' ∈ [0.5, 1.5]).
///
/// Units: samples in any length unit; SRVs in √(length); a unit-norm SRV is the SRV of a
/// unit-length curve; angles (distances, norms of tangent vectors) in radians.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Closed_curve_3.h>
#include <CGAL_bof/Curve_distance/internal/periodic_polygon.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/check_finite.h>
#include <CGAL_bof/parameters.h>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofCurveDistance
/// A 3 × T matrix: the samples of a closed curve, or an SRV (one column per sample).
typedef Eigen::Matrix<double, 3, Eigen::Dynamic> Srv_matrix;

/// \ingroup PkgCGAL_bofCurveDistance
/// How a curve is interpolated between its samples when it is warped (file documentation).
enum class Warp_interpolation
{
  /// Periodic piecewise-linear: the closed polygon through the samples.
  LINEAR,
  /// Periodic uniform Catmull–Rom cubic (C¹, interpolating, local, third-order accurate).
  CUBIC
};

/// \ingroup PkgCGAL_bofCurveDistance
/// Checks that the samples `x` (3 × T) describe a closed polygon that the SRV functions accept:
/// at least 4 samples, finite coordinates, non-zero length, and no repeated consecutive samples
/// (including the closing pair x_{T−1}, x_0): an edge shorter than 1e-12 × the polygon length
/// counts as repeated.
/// \throws Invalid_input (`source`: the given name) otherwise, with the reason.
CGAL_BOF_INLINE void validate_closed_curve_samples(const Srv_matrix& x, const std::string& source = "closed curve");

/// \ingroup PkgCGAL_bofCurveDistance
/// The SRV `q` (3 × T, not normalised: `‖q‖²` = length of the polygon) of the closed polygon
/// through the samples `x` (see the file documentation). No validation.
CGAL_BOF_INLINE void curve_to_srv(const Srv_matrix& x, Srv_matrix& q);

/// \ingroup PkgCGAL_bofCurveDistance
/// Returns the SRV of the samples `x` (not normalised).
CGAL_BOF_INLINE Srv_matrix curve_to_srv(const Srv_matrix& x);

/// \ingroup PkgCGAL_bofCurveDistance
/// `<q1, q2> = (1/T) Σ_j q1_j · q2_j`.
inline double srv_inner_product(const Srv_matrix& q1, const Srv_matrix& q2)
{
  return q1.cwiseProduct(q2).sum() / double(q1.cols());
}

/// \ingroup PkgCGAL_bofCurveDistance
/// `‖q‖ = √<q, q>` (the square root of the length of the curve of q).
inline double srv_norm(const Srv_matrix& q) { return std::sqrt(srv_inner_product(q, q)); }

/// \ingroup PkgCGAL_bofCurveDistance
/// Scales `q` to unit norm (the curve to unit length) and returns the former norm (0 and `q`
/// unchanged if `q = 0`).
inline double normalize_srv(Srv_matrix& q)
{
  const double n = srv_norm(q);
  if(n > 0) q /= n;
  return n;
}

/// \ingroup PkgCGAL_bofCurveDistance
/// The unit-norm SRV of a closed curve, after `validate_closed_curve_samples(c.samples(), source)`.
/// Works for any sampling of the curve (uniform in arc length or not).
/// \throws Invalid_input for bad samples (fewer than 4, non-finite, zero length, repeated).
CGAL_BOF_INLINE Srv_matrix srv_of_closed_curve(const Closed_curve_3& c, const std::string& source = "closed curve");

/// \ingroup PkgCGAL_bofCurveDistance
/// The curve of an SRV: `x_j = (1/T) Σ_{m<j} q_m |q_m|`, then translated so that the mean of the
/// T samples is the origin (the Closed_curve_3 convention). For a unit-norm q the curve has unit
/// length. If q does not close (G(q) ≠ 0) the closing edge x_{T−1} → x_0 is not q_{T−1}: project
/// q first (`project_to_closed_srv()`).
CGAL_BOF_INLINE void srv_to_curve(const Srv_matrix& q, Srv_matrix& x);

/// \ingroup PkgCGAL_bofCurveDistance
/// Returns the curve of `q` (see the other overload).
CGAL_BOF_INLINE Srv_matrix srv_to_curve(const Srv_matrix& q);

/// \ingroup PkgCGAL_bofCurveDistance
/// The closure defect `G(q) = (1/T) Σ_j q_j |q_j|` (end point minus start point of the curve).
CGAL_BOF_INLINE Eigen::Vector3d srv_closure(const Srv_matrix& q);

/// \ingroup PkgCGAL_bofCurveDistance
/// The scale-free closure residual `‖G(q)‖ / ‖q‖²` (gap between the ends over the curve length;
/// 0 for `q = 0`).
CGAL_BOF_INLINE double srv_closure_residual(const Srv_matrix& q);

/// \ingroup PkgCGAL_bofCurveDistance
/// What `project_to_closed_srv()` did.
struct Closure_projection_report
{
  /// Newton iterations performed (0 when the input was already closed).
  int iterations = 0;
  /// Final `srv_closure_residual()`.
  double residual = 0;
  /// `residual <= tolerance`.
  bool converged = true;
};

/// \ingroup PkgCGAL_bofCurveDistance
/// The three normal fields of the closure constraint at q, `b_a(j) = (q_a(j)/|q_j|) q_j + |q_j| e_a`
/// (a = x, y, z): the L²-gradients of the components of G (`dG_a(q)[w] = <w, b_a>`), and
/// `<b_a, b_b> = δ_ab ‖q‖² + 3 <q_a, q_b>`. At samples where q_j = 0 the fields are 0.
CGAL_BOF_INLINE void closure_normal_fields(const Srv_matrix& q, std::array<Srv_matrix, 3>& b);

/// \ingroup PkgCGAL_bofCurveDistance
/// Projects `q` onto C (unit norm, closed): `q ← q/‖q‖`, then damped Newton on `G(q) = 0` in the
/// normal directions, `q ← q + t Σ_a x_a b_a(q)` with `J x = −G`, `J_ab = <b_a, b_b> =
/// δ_ab ‖q‖² + 3 <q_a, q_b>` (the exact Jacobian of G along the normal fields), the step t
/// halved until the residual decreases (backtracking; full Newton steps near the solution, so a
/// few iterations instead of the tens of the fixed step dt = 0.2 of fdasrsf's `project_curve`),
/// and q renormalised after each step (G is homogeneous of degree 2, so this keeps the residual
/// comparable). The result is the point of C reached from q along the normal space, a
/// first-order approximation of the nearest point.
/// \param q the SRV (3 × T), replaced by its projection
/// \param tolerance stop when `srv_closure_residual(q) <= tolerance`
/// \param max_iterations Newton iteration cap; if it is reached the report says `converged = false`
///        and q is the last iterate (never worse than the input)
/// \throws Invalid_input if q is zero or not finite
CGAL_BOF_INLINE Closure_projection_report project_to_closed_srv(Srv_matrix& q, double tolerance = 1e-8, int max_iterations = 300);

/// \ingroup PkgCGAL_bofCurveDistance
/// `project_to_closed_srv()` with named parameters:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `closure_tolerance` | stop when the scale-free closure residual is below this value | `double` | `1e-8` |
/// | `closure_max_iterations` | Newton iteration cap | `int` | `300` |
template <class NamedParameters>
Closure_projection_report project_to_closed_srv(Srv_matrix& q, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  return project_to_closed_srv(q, choose_parameter(get_parameter(np, internal_np::closure_tolerance), 1e-8),
                               choose_parameter(get_parameter(np, internal_np::closure_max_iterations), 300));
}

/// \ingroup PkgCGAL_bofCurveDistance
/// Projects `w` (3 × T) onto the tangent space `T_mu C` = { w : <w, mu> = 0, <w, b_a(mu)> = 0,
/// a = 1..3 }: the four normal directions mu, b_1(mu), b_2(mu), b_3(mu) are orthonormalised
/// (modified Gram–Schmidt, twice; a direction that is numerically dependent on the previous ones
/// is dropped) and their components removed from w. This is the orthogonal projector in L²,
/// correct in 3-D, removing the mu component (not that of another curve) and all three normal
/// fields (algorithms.md §2.7 lists the errors of fdasrsf's 2-D-only basis and of the MATLAB loop
/// that removes only the last one). `mu` should be on C (at mu ∈ C, mu ⟂ b_a exactly).
CGAL_BOF_INLINE void project_to_tangent_space(const Srv_matrix& mu, Srv_matrix& w);

/// \ingroup PkgCGAL_bofCurveDistance
/// The angle between two SRVs, `arccos(<q1, q2> / (‖q1‖ ‖q2‖))` in [0, π], computed as
/// `atan2(‖q2/‖q2‖ − c q1/‖q1‖‖, c)` (same value, accurate near 0 where arccos is not).
CGAL_BOF_INLINE double srv_angle(const Srv_matrix& q1, const Srv_matrix& q2);

/// \ingroup PkgCGAL_bofCurveDistance
/// The logarithm map at `mu` of an SRV `q` already aligned to mu (both on C; they are
/// normalised here): the shooting vector of the great circle of the pre-shape sphere,
/// `v = θ u/‖u‖`, `u = q − <mu,q> mu`, `θ = angle(mu, q)` (0 when q = mu), then projected onto
/// T_mu C (`project_to_tangent_space()`). This is the log map of the sphere followed by the
/// tangent projection (the scheme of fdasrsf's Karcher mean): a first-order approximation of the
/// log map of C; after the projection `‖v‖` is slightly below θ when the sphere geodesic leaves C.
CGAL_BOF_INLINE Srv_matrix srv_log_map(const Srv_matrix& mu, const Srv_matrix& q);

/// \ingroup PkgCGAL_bofCurveDistance
/// The exponential map of the pre-shape sphere at `mu` (unit norm): `cos(‖v‖) mu + sin(‖v‖) v/‖v‖`
/// for a tangent vector v (its component along mu is removed first), then, if
/// `use_closure_projection`, projected onto C (`project_to_closed_srv()`): the sphere geodesic
/// leaves C, so on C this is a first-order approximation (a retraction) of the exponential map.
/// \param mu the base point (3 × T, unit norm)
/// \param v the tangent vector at `mu` (3 × T)
/// \param np optional named parameters:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `use_closure_projection` | project the result onto C | `bool` | `true` |
/// | `closure_tolerance` | tolerance of the projection | `double` | `1e-8` |
/// | `closure_max_iterations` | Newton iteration cap of the projection | `int` | `300` |
template <class NamedParameters = CGAL::parameters::Default_named_parameters>
Srv_matrix srv_exp_map(const Srv_matrix& mu, const Srv_matrix& v,
                       const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const Srv_matrix m = mu / srv_norm(mu);
  const Srv_matrix w = v - srv_inner_product(v, m) * m;
  const double t = srv_norm(w);
  Srv_matrix q = t > 0 ? Srv_matrix(std::cos(t) * m + (std::sin(t) / t) * w) : m;
  if(choose_parameter(get_parameter(np, internal_np::use_closure_projection), true))
    project_to_closed_srv(q, np);
  else
    normalize_srv(q);
  return q;
}

/// \ingroup PkgCGAL_bofCurveDistance
/// Circular shift of the start point: `out_j = q_{(j + k) mod T}` (sample k becomes sample 0;
/// any integer k). Works for samples and SRVs alike.
inline void circular_shift(const Srv_matrix& q, Eigen::Index k, Srv_matrix& out)
{
  const Eigen::Index T = q.cols();
  out.resize(3, T);
  k = ((k % T) + T) % T;
  out.leftCols(T - k) = q.rightCols(T - k);
  out.rightCols(k) = q.leftCols(k);
}

/// \ingroup PkgCGAL_bofCurveDistance
/// Returns `q` circularly shifted by `k` (see the other overload).
inline Srv_matrix circular_shift(const Srv_matrix& q, Eigen::Index k)
{
  Srv_matrix out;
  circular_shift(q, k, out);
  return out;
}

/// \ingroup PkgCGAL_bofCurveDistance
/// Applies a rotation (or any 3 × 3 orthogonal matrix) R to samples or to an SRV: the SRV of the
/// rotated curve R·x is R·q.
inline Srv_matrix apply_rotation(const Eigen::Matrix3d& R, const Srv_matrix& q) { return R * q; }

/// \cond SKIP_IN_MANUAL
namespace internal {

CGAL_BOF_INLINE void check_warp(Eigen::Index T, const std::vector<double>& gamma);

// Samples y_0..y_T of the polygon c at the nodes g_j = T (start + γ_j) (index units).
CGAL_BOF_INLINE void warp_polygon(const Periodic_polygon& c, double start, const std::vector<double>& gamma,
                         Eigen::Matrix<double, 3, Eigen::Dynamic>& y);

// The SRV of the open polygon y_0..y_T (forward differences), into q (3 x T).
CGAL_BOF_INLINE void open_polygon_to_srv(const Eigen::Matrix<double, 3, Eigen::Dynamic>& y, Srv_matrix& q);

} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofCurveDistance
/// Warps the closed curve of samples `x` (3 × T): `out_j = x(start + γ_j)`, j = 0..T−1, where
/// x(·) is the periodic interpolation (`interpolation`) of the samples over [0, 1) (sample m at
/// m/T). `gamma` has T+1 non-decreasing values (normally γ_0 = 0, γ_T = 1).
/// \throws Invalid_input if `gamma` has the wrong size or is not non-decreasing
CGAL_BOF_INLINE void warp_closed_curve(const Srv_matrix& x, double start, const std::vector<double>& gamma, Srv_matrix& out,
                              Warp_interpolation interpolation = Warp_interpolation::LINEAR);

/// \ingroup PkgCGAL_bofCurveDistance
/// Warps the curve of an SRV and recomputes the SRV: `out` is the SRV of the curve of q
/// (`srv_to_curve()`) warped by (start, γ) as in `warp_closed_curve()`. A closed q gives a closed
/// result; the closure defect of an open q is kept. Not renormalised (with linear interpolation
/// the warped polygon cuts corners, so its length is at most that of the curve of q).
/// \throws Invalid_input if `gamma` has the wrong size or is not non-decreasing
CGAL_BOF_INLINE void warp_srv(const Srv_matrix& q, double start, const std::vector<double>& gamma, Srv_matrix& out,
                     Warp_interpolation interpolation = Warp_interpolation::LINEAR);

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Curve_distance/internal/Square_root_velocity_impl.h>
#endif

#endif // CGAL_BOF_CURVE_DISTANCE_SQUARE_ROOT_VELOCITY_H
