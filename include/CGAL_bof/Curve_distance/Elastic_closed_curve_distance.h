// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CURVE_DISTANCE_ELASTIC_CLOSED_CURVE_DISTANCE_H
#define CGAL_BOF_CURVE_DISTANCE_ELASTIC_CLOSED_CURVE_DISTANCE_H

/// \file Elastic_closed_curve_distance.h
/// The elastic shape distance between closed curves in R³ (square-root velocity framework), the
/// default model of the concept `CurveDistance`, and the alignment of one curve onto another.
///
/// **What is computed.** For unit-norm SRVs q1 (the target) and q2 (the moving curve) on C
/// (conventions in `Square_root_velocity.h`), the alignment maximises
/// `<q1, R · (q2 ∘ (start, γ))>` over rotations R ∈ SO(3) (O(3) with `allow_reflection`), start
/// points and increasing reparametrisations γ of the moving curve, and the distance is the angle
/// `d = arccos <q1, q2*>` ∈ [0, π] (radians, clamped, computed with atan2 for accuracy near 0)
/// with q2* the aligned SRV projected onto C: the extrinsic (pre-shape sphere) distance used by
/// fdasrsf's `elastic_distance_curve(closed=1)`, a lower bound of the geodesic length in C
/// (algorithms.md §2.6; no path straightening). Scale and translation are removed by the SRV
/// normalisation, so d is invariant to translation, scale, rotation, start point and orientation
/// preserving reparametrisation (not to a reversal of the orientation, nor to a mirror image
/// unless `allow_reflection`).
///
/// **Steps of one alignment** (q2 onto q1):
/// 1. Seed candidates.
///    - `Seed_search::FAST` (default): every circular shift k = 0..T−1 is scored by its best
///      rotation, `max_R <q1, R shift(q2, k)>`: the nine circular cross-correlations of the
///      coordinates (O(T²), vectorised dot products) and a closed-form 3 × 3 singular value
///      computation per shift (about 20 µs for T = 100). The best `number_of_seed_candidates`
///      local maxima of the score (circularly) are kept, plus the shifts ±⌊(T+16)/32⌋ (±3 for
///      T = 100) around the best one: for dissimilar curves the rotation-only score often puts
///      the right seed in a basin next to its maximum.
///    - `Seed_search::EXHAUSTIVE` (the reference, fdasrsf's `find_rotation_and_seed_unique` /
///      MATLAB `Find_Rotation_and_Seed_unique`): the shifts 0, 4, 8, … < T (⌈T/4⌉ candidates; the
///      reference's extra candidate T duplicates 0 for closed curves).
/// 2. For each candidate: best rotation (Kabsch, SVD); dynamic programming over monotone
///    coprime-step paths for γ (`internal/dp_grid.h`: exact integration of the piecewise-constant
///    SRVs, `dp_neighborhood` nb, optional band `dp_band_width`; skipped when ‖q1 − R q2‖ ≤ 1e-4);
///    optionally `alignment_refinements` rounds of (Kabsch on the warped curve, DP again); the
///    *rotated curve* is warped by γ and its SRV recomputed — following the MATLAB version, not
///    the Python one that warps the unrotated curve. The curve is interpolated between its
///    samples by `warp_interpolation`: Catmull–Rom cubic by default, linear (the polygon, as in
///    fdasrsf) as an option; linear interpolation cuts corners and limits the invariance to
///    reparametrisation to a few 1e-3 at T = 100 (`Square_root_velocity.h`).
/// 3. Continuous warp refinement (`warp_refinement_iterations` > 0): the T warp nodes, including
///    the start point, are moved off the DP grid by Levenberg–Marquardt on the SRV residual,
///    jointly with a rotation increment, then the rotation is re-solved exactly by Kabsch
///    (`internal/warp_refinement.h`; joint, because a rotation about the normal of a
///    near-circular loop and a shift of its start point are nearly the same motion, and
///    alternating between them crawls). This removes the half-sample quantisation of the DP and
///    the seed quantisation (the 4-sample step of the exhaustive search). FAST refines every
///    candidate (unless `polish_every_candidate` is false: then the best DP candidate only);
///    EXHAUSTIVE refines the reference winner only.
/// 4. Projection onto C (`use_closure_projection`), the angle. In FAST mode without the warp
///    refinement the rotation is re-solved after the warp; EXHAUSTIVE without it and with linear
///    interpolation (`Elastic_curve_distance_options::reference()`) is the literal reference
///    procedure (rotation, DP nb = 10, warp, projection, arccos per candidate).
///
/// With the periodic discretisation the SRV of a closed polygon is closed exactly, and rotating,
/// shifting and warping the curve keep it closed, so the closure projection only changes q for
/// inputs that are not on C (for example a mean that was not projected); it is an option so that
/// its effect can be measured, and costs nothing when the input is closed.
///
/// **Symmetry.** The DP maximum is exactly symmetric, but the seed candidates, the local warp
/// refinement (the moving curve is resampled), and the 4-sample seed grid of the exhaustive
/// search are not, so the directed value `align_to(q1, q2).distance` differs from
/// `align_to(q2, q1).distance`: measured on random level-curve-like pairs, by 2e-4 (median),
/// 8e-3 (90th percentile), 3e-2 (max, dissimilar curves whose two directions end in different
/// local optima). The distance functor symmetrises: `CANONICAL_ORDER` (default) always aligns the
/// curve that is greater in a fixed total order of the SRV coefficients (lexicographic) onto the
/// other, so `d(a, b) == d(b, a)` exactly, with one alignment; `MINIMUM` aligns both ways and
/// returns the smaller value (each directed value is achieved by an element of each orbit, so the
/// minimum is the better estimate of the orbit distance; twice the cost). The triangle
/// inequality holds up to the alignment accuracy.
///
/// **Approximations** (documented): the DP optimises γ on the T-grid only (hence step 3, whose
/// Levenberg–Marquardt iteration is local); two different samplings of one smooth curve are at a
/// small non-zero distance after the optimal warp (a few 1e-4 for T = 100 with the cubic warp, a
/// few 1e-3 with the linear one); the seed search of the FAST mode can miss the global optimum
/// when the rotation-only score ranks the right basin below the candidates kept (the benchmark
/// measures how often the result exceeds the exhaustive one by more than 1%).
///
/// **Threads.** All member functions are `const` and use no shared mutable state; one object
/// can be used from several threads at once. Per-call buffers live in an
/// `Elastic_alignment_workspace`, which callers aligning many curves keep (one per thread) to
/// avoid allocations.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Closed_curve_3.h>
#include <CGAL_bof/Curve_distance/Square_root_velocity.h>
#include <CGAL_bof/Curve_distance/internal/dp_grid.h>
#include <CGAL_bof/Curve_distance/internal/kabsch.h>
#include <CGAL_bof/Curve_distance/internal/periodic_polygon.h>
#include <CGAL_bof/Curve_distance/internal/warp_refinement.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/check_finite.h>
#include <CGAL_bof/parameters.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofCurveDistance
/// How the starting point (seed) of the moving curve is searched.
enum class Seed_search
{
  /// All T circular shifts scored by their best rotation, DP on the best few (default).
  FAST,
  /// Every 4th shift × rotation × DP with neighbourhood 10 (fdasrsf's reference procedure).
  EXHAUSTIVE
};

/// \ingroup PkgCGAL_bofCurveDistance
/// How `Elastic_closed_curve_distance::operator()` makes the directed alignment symmetric.
enum class Curve_distance_symmetrization
{
  /// Align the greater curve (lexicographic order of the SRV coefficients) onto the smaller one:
  /// exactly symmetric, one alignment (default).
  CANONICAL_ORDER,
  /// The minimum of both directed values: two alignments.
  MINIMUM
};

/// \ingroup PkgCGAL_bofCurveDistance
/// The options of `Elastic_closed_curve_distance` (the named parameters of its constructor have
/// the same names and meanings). Values ≤ 0 of `dp_neighborhood` and `dp_band_width` select the
/// default of the seed search mode.
struct Elastic_curve_distance_options
{
  /// Seed search mode.
  Seed_search seed_search = Seed_search::FAST;
  /// Allow improper rotations (mirror images are then at distance 0).
  bool allow_reflection = false;
  /// Optimise the reparametrisation (DP and warp refinement); otherwise rotation and seed only.
  bool use_reparametrization = true;
  /// DP neighbourhood nb (steps (a, b), 1 ≤ a, b ≤ nb, coprime); ≤ 0: 3 (FAST), 10 (EXHAUSTIVE).
  /// With the continuous warp refinement the DP only has to find the basin: nb = 3 (7 steps,
  /// slopes in [1/3, 3]) measured as accurate as 5, 7 or 10 on the benchmark pairs, at a third of
  /// the cost of nb = 5.
  int dp_neighborhood = 0;
  /// Half-width of the DP band |i − j| ≤ w·T as a fraction w of T (≥ 1: full grid);
  /// ≤ 0: 0.25 (FAST), 1 (EXHAUSTIVE).
  double dp_band_width = 0;
  /// Number of local maxima of the shift score that get a DP in FAST mode (the two neighbouring
  /// basins of the best one are added).
  int number_of_seed_candidates = 3;
  /// Extra rounds of (rotation on the warped curve, DP again) per candidate.
  int alignment_refinements = 0;
  /// FAST mode: refine the warp of every candidate and keep the best refined one (default), or
  /// keep the best DP candidate and refine it alone (as EXHAUSTIVE does): about half the cost of
  /// an alignment, the same optimum unless refining changes which candidate is best.
  bool polish_every_candidate = true;
  /// Maximal number of accepted Levenberg–Marquardt steps of the continuous warp refinement
  /// (0: none, the DP warp is used as is). It stops earlier when a step decreases the distance by
  /// less than 0.1% of itself: 3 to 6 steps for similar curves, more for dissimilar ones (large
  /// residual, linear convergence).
  int warp_refinement_iterations = 30;
  /// Interpolation of the moving curve between its samples when it is warped.
  Warp_interpolation warp_interpolation = Warp_interpolation::CUBIC;
  /// Project the inputs and the aligned SRV onto C.
  bool use_closure_projection = true;
  /// Tolerance of the closure projection (scale-free residual).
  double closure_tolerance = 1e-8;
  /// Newton iteration cap of the closure projection.
  int closure_max_iterations = 300;
  /// Symmetrisation of the distance.
  Curve_distance_symmetrization symmetrization = Curve_distance_symmetrization::CANONICAL_ORDER;

  /// The DP neighbourhood actually used.
  int effective_dp_neighborhood() const
  {
    return dp_neighborhood > 0 ? dp_neighborhood : (seed_search == Seed_search::FAST ? 3 : 10);
  }
  /// The DP band fraction actually used.
  double effective_dp_band_width() const
  {
    return dp_band_width > 0 ? dp_band_width : (seed_search == Seed_search::FAST ? 0.25 : 1.0);
  }
  /// The literal reference procedure (fdasrsf / MATLAB): exhaustive seeds, DP nb = 10 on the full
  /// grid, linear warp, no continuous refinement.
  static Elastic_curve_distance_options reference()
  {
    Elastic_curve_distance_options o;
    o.seed_search = Seed_search::EXHAUSTIVE;
    o.warp_refinement_iterations = 0;
    o.warp_interpolation = Warp_interpolation::LINEAR;
    return o;
  }
};

/// \ingroup PkgCGAL_bofCurveDistance
/// The result of aligning a moving curve (SRV q2, samples x2) onto a target (SRV q1): the aligned
/// moving curve is `x̃_j = R · x2(start + γ_j)` (x2 interpolated by `interpolation`, see
/// `apply_alignment()`), its unit-norm SRV is `aligned_srv`, and
/// `distance = arccos <q1, aligned_srv>`.
struct Curve_alignment
{
  /// The elastic distance (radians, in [0, π]).
  double distance = 0;
  /// `<q1, aligned_srv>` (cosine of the distance).
  double inner_product = 1;
  /// The rotation applied to the moving curve (det = −1 only with `allow_reflection`).
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  /// The circular shift (integer seed, sample index of the moving curve) chosen by the search.
  int shift = 0;
  /// The start point on the moving curve, as a curve parameter in [0, 1) (sample m at m/T);
  /// `shift/T` without the continuous warp refinement.
  double start = 0;
  /// The reparametrisation at the T+1 nodes j/T: γ_0 = 0, γ_T = 1, increasing.
  std::vector<double> gamma;
  /// The aligned moving SRV (unit norm, on C).
  Srv_matrix aligned_srv;
  /// The interpolation used to warp the moving curve.
  Warp_interpolation interpolation = Warp_interpolation::CUBIC;
  /// Whether `rotation` is a reflection.
  bool is_reflection() const { return rotation.determinant() < 0; }
};

/// \ingroup PkgCGAL_bofCurveDistance
/// Applies an alignment to the samples `x2` of the moving curve (3 × T): the aligned curve
/// `R · x2(start + γ_j)`, j < T, with its mean translated to the origin. Its SRV, normalised, is
/// `a.aligned_srv` (up to the closure projection).
CGAL_BOF_INLINE Srv_matrix apply_alignment(const Srv_matrix& x2, const Curve_alignment& a);

/// \ingroup PkgCGAL_bofCurveDistance
/// Reusable buffers of `Elastic_closed_curve_distance` (one per thread). Contents are
/// meaningless between calls.
class Elastic_alignment_workspace
{
public:
  /// \cond SKIP_IN_MANUAL
  internal::Shift_scan_buffers scan;
  std::vector<double> scores, P, gamma, g, best_g;
  std::vector<int> candidates;
  std::vector<std::pair<double, int>> maxima, others;
  Curve_alignment result;
  internal::Dp_buffers dp;
  internal::Warp_refinement_buffers refine;
  internal::Periodic_polygon polygon;
  Srv_matrix q1, q2, shifted, rotated, warped, aligned, best_aligned;
  Eigen::Matrix<double, 3, Eigen::Dynamic> y;
  /// \endcond
};

/// \ingroup PkgCGAL_bofCurveDistance
/// The elastic shape distance between closed curves (see the file documentation for the method,
/// the conventions and what symmetric means here).
///
/// \cgalModels `CurveDistance`
///
/// Construction from named parameters (`CGAL_bof::parameters::xxx(v)`, chained):
/// | name | description | type | default |
/// |---|---|---|---|
/// | `seed_search` | seed search mode | `Seed_search` | `Seed_search::FAST` |
/// | `allow_reflection` | allow improper rotations | `bool` | `false` |
/// | `use_reparametrization` | optimise γ (DP + refinement); otherwise rotation and seed only | `bool` | `true` |
/// | `dp_neighborhood` | DP step neighbourhood nb (1..20) | `int` | `3` (FAST), `10` (EXHAUSTIVE) |
/// | `dp_band_width` | DP band half-width as a fraction of T (≥ 1: full grid) | `double` | `0.25` (FAST), `1` (EXHAUSTIVE) |
/// | `number_of_seed_candidates` | local maxima of the shift score that get a DP in FAST mode (plus 2 neighbours of the best) | `int` | `3` |
/// | `polish_every_candidate` | FAST mode: refine the warp of every candidate (true) or of the best DP candidate only (false, about half the cost) | `bool` | `true` |
/// | `alignment_refinements` | extra (rotation, DP) rounds per candidate | `int` | `0` |
/// | `warp_refinement_iterations` | accepted steps of the continuous warp refinement (0: off) | `int` | `30` |
/// | `warp_interpolation` | interpolation of the moving curve when it is warped | `Warp_interpolation` | `CUBIC` |
/// | `use_closure_projection` | project inputs and result onto C | `bool` | `true` |
/// | `closure_tolerance` | closure projection tolerance | `double` | `1e-8` |
/// | `closure_max_iterations` | closure projection iteration cap | `int` | `300` |
/// | `curve_distance_symmetrization` | symmetrisation of `operator()` | `Curve_distance_symmetrization` | `CANONICAL_ORDER` |
class Elastic_closed_curve_distance
{
public:
  /// The type of the distance.
  typedef double FT;

  /// The distance with the given options.
  explicit Elastic_closed_curve_distance(const Elastic_curve_distance_options& options = Elastic_curve_distance_options())
    : m_options(options)
  {
    init();
  }

  /// The distance with options read from a named-parameter pack (see the class documentation).
  template <class T, class Tag, class Base>
  explicit Elastic_closed_curve_distance(const CGAL::Named_function_parameters<T, Tag, Base>& np)
    : m_options(read_options(np))
  {
    init();
  }

  /// The options in use.
  const Elastic_curve_distance_options& options() const { return m_options; }

  /// The options read from a named-parameter pack (defaults for the absent ones).
  template <class NamedParameters>
  static Elastic_curve_distance_options read_options(const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    Elastic_curve_distance_options o;
    o.seed_search = choose_parameter(get_parameter(np, internal_np::seed_search), o.seed_search);
    o.allow_reflection = choose_parameter(get_parameter(np, internal_np::allow_reflection), o.allow_reflection);
    o.use_reparametrization =
        choose_parameter(get_parameter(np, internal_np::use_reparametrization), o.use_reparametrization);
    o.dp_neighborhood = choose_parameter(get_parameter(np, internal_np::dp_neighborhood), o.dp_neighborhood);
    o.dp_band_width = choose_parameter(get_parameter(np, internal_np::dp_band_width), o.dp_band_width);
    o.number_of_seed_candidates =
        choose_parameter(get_parameter(np, internal_np::number_of_seed_candidates), o.number_of_seed_candidates);
    o.alignment_refinements =
        choose_parameter(get_parameter(np, internal_np::alignment_refinements), o.alignment_refinements);
    o.warp_refinement_iterations =
        choose_parameter(get_parameter(np, internal_np::warp_refinement_iterations), o.warp_refinement_iterations);
    o.polish_every_candidate =
        choose_parameter(get_parameter(np, internal_np::polish_every_candidate), o.polish_every_candidate);
    o.warp_interpolation = choose_parameter(get_parameter(np, internal_np::warp_interpolation), o.warp_interpolation);
    o.use_closure_projection =
        choose_parameter(get_parameter(np, internal_np::use_closure_projection), o.use_closure_projection);
    o.closure_tolerance = choose_parameter(get_parameter(np, internal_np::closure_tolerance), o.closure_tolerance);
    o.closure_max_iterations =
        choose_parameter(get_parameter(np, internal_np::closure_max_iterations), o.closure_max_iterations);
    o.symmetrization = choose_parameter(get_parameter(np, internal_np::curve_distance_symmetrization), o.symmetrization);
    return o;
  }

  /// The symmetric elastic distance between two closed curves (radians, in [0, π]).
  /// \throws Invalid_input if a curve has fewer than 4 samples, non-finite coordinates, zero
  ///         length or repeated consecutive samples, or if the two curves do not have the same
  ///         number of samples
  double operator()(const Closed_curve_3& a, const Closed_curve_3& b) const;

  /// The symmetric elastic distance between two curves given by their SRVs (3 × T each; any
  /// norm, normalised here).
  /// \throws Invalid_input if the SRVs have fewer than 4 columns, different sizes, non-finite
  ///         entries or are zero
  double operator()(const Srv_matrix& qa, const Srv_matrix& qb) const;

  /// The symmetric distance with caller-provided buffers.
  double distance(const Srv_matrix& qa, const Srv_matrix& qb, Elastic_alignment_workspace& ws) const;

  /// Aligns the curve `moving` onto the curve `target` (directed; see `Curve_alignment`).
  /// \throws Invalid_input as `operator()`
  Curve_alignment align(const Closed_curve_3& target, const Closed_curve_3& moving) const;

  /// Aligns the SRV `q` onto the SRV `target_q` (directed), both 3 × T, any norm. This is the
  /// call to use to align many curves to a mean: no curve conversion, and with the workspace
  /// overload no allocation beyond the first call.
  /// \throws Invalid_input if the SRVs have fewer than 4 columns, different sizes, non-finite
  ///         entries or are zero
  Curve_alignment align_to(const Srv_matrix& target_q, const Srv_matrix& q) const;

  /// `align_to()` writing into `out`, with caller-provided buffers.
  void align_to(const Srv_matrix& target_q, const Srv_matrix& q, Curve_alignment& out,
                Elastic_alignment_workspace& ws) const;

private:
  void init();

  static void check_same_size(const Srv_matrix& a, const Srv_matrix& b, const std::string& source);

  static void check_srv_pair(const Srv_matrix& a, const Srv_matrix& b);

  // Unit norm, and on C if requested.
  void prepare(const Srv_matrix& in, Srv_matrix& out) const;

  // Final projection of an aligned SRV (normalised already).
  void finish(Srv_matrix& q) const;

  void fast_candidates(Elastic_alignment_workspace& ws) const;

  // Rotation, DP, warp (and refinement) for the seed k. Leaves the nodes in ws.g and the aligned,
  // unit-norm SRV in ws.aligned; returns <q1, aligned>.
  double evaluate_candidate(int k, bool polish, Eigen::Matrix3d& R, Elastic_alignment_workspace& ws) const;

  Elastic_curve_distance_options m_options;
  internal::Dp_steps m_steps;
};

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Curve_distance/internal/Elastic_closed_curve_distance_impl.h>
#endif

#endif // CGAL_BOF_CURVE_DISTANCE_ELASTIC_CLOSED_CURVE_DISTANCE_H
