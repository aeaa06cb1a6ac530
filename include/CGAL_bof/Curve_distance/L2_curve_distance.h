// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CURVE_DISTANCE_L2_CURVE_DISTANCE_H
#define CGAL_BOF_CURVE_DISTANCE_L2_CURVE_DISTANCE_H

/// \file L2_curve_distance.h
/// A rigid-aligned L² distance between closed curves (baseline model of `CurveDistance`).
///
/// Both curves are translated to zero mean and scaled to unit length (polygon length), then
/// `d(x1, x2) = min_{R, k} ( (1/T) Σ_j |x1_j − R x2_{(j+k) mod T}|² )^{1/2}` over rotations R
/// (orthogonal matrices with `allow_reflection`) and the T circular shifts k of the start point:
/// an exact minimisation (all T shifts scored in O(T²) by their best rotation, Kabsch for the
/// winner). No reparametrisation: the distance depends on how the curves are sampled (use
/// curves resampled uniformly in arc length, the Closed_curve_3 convention). Units: lengths
/// relative to the curve length. Symmetric: d(a, b) = d(b, a), since shifting and rotating the
/// second curve is the same as shifting and rotating the first back (computed in a canonical
/// order so that the equality is exact in floating point). The elastic analogue without
/// reparametrisation (rotation and seed on the SRVs) is `Elastic_closed_curve_distance` with
/// `use_reparametrization(false)`.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Closed_curve_3.h>
#include <CGAL_bof/Curve_distance/Square_root_velocity.h>
#include <CGAL_bof/Curve_distance/internal/kabsch.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/check_finite.h>
#include <CGAL_bof/parameters.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofCurveDistance
/// The rigid alignment found by `L2_curve_distance::align()`: the aligned moving curve is
/// `R · shift(x2, shift)` (both curves centred and of unit length).
struct Rigid_curve_alignment
{
  /// The L² distance (relative to the curve length).
  double distance = 0;
  /// The rotation applied to the moving curve.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  /// The circular shift: sample `shift` of the moving curve becomes sample 0.
  int shift = 0;
};

/// \ingroup PkgCGAL_bofCurveDistance
/// Rigid-aligned L² distance (see the file documentation).
///
/// \cgalModels `CurveDistance`
///
/// Named parameters of the constructor:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `allow_reflection` | allow improper rotations | `bool` | `false` |
class L2_curve_distance
{
public:
  /// The type of the distance.
  typedef double FT;

  /// The distance, with or without reflections.
  explicit L2_curve_distance(bool allow_reflection = false) : m_allow_reflection(allow_reflection) {}

  /// The distance with options from a named-parameter pack.
  template <class T, class Tag, class Base>
  explicit L2_curve_distance(const CGAL::Named_function_parameters<T, Tag, Base>& np)
    : m_allow_reflection(CGAL::parameters::choose_parameter(
          CGAL::parameters::get_parameter(np, internal_np::allow_reflection), false))
  {}

  /// Whether reflections are allowed.
  bool allow_reflection() const { return m_allow_reflection; }

  /// The distance between two closed curves.
  /// \throws Invalid_input for bad samples (fewer than 4, non-finite, zero length, repeated
  ///         consecutive samples) or different numbers of samples
  double operator()(const Closed_curve_3& a, const Closed_curve_3& b) const;

  /// The rigid alignment of `moving` onto `target` (directed).
  /// \throws Invalid_input as `operator()`
  Rigid_curve_alignment align(const Closed_curve_3& target, const Closed_curve_3& moving) const;

private:
  static Srv_matrix normalized(const Srv_matrix& x, const std::string& source);

  Rigid_curve_alignment align_normalized(const Srv_matrix& x1, const Srv_matrix& x2) const;

  bool m_allow_reflection;
};

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Curve_distance/internal/L2_curve_distance_impl.h>
#endif

#endif // CGAL_BOF_CURVE_DISTANCE_L2_CURVE_DISTANCE_H
