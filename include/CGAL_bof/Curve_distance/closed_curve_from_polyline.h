// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CURVE_DISTANCE_CLOSED_CURVE_FROM_POLYLINE_H
#define CGAL_BOF_CURVE_DISTANCE_CLOSED_CURVE_FROM_POLYLINE_H

/// \file closed_curve_from_polyline.h
/// A `Closed_curve_3` from any closed polyline (a curve drawn by hand, read from a file, another
/// library's level set), with the samples the curve distances expect: T points uniformly spaced
/// in arc length, centred, unit length (the conventions of `Closed_curve_3`).

#include <CGAL_bof/Closed_curve_3.h>
#include <CGAL_bof/Curve_distance/internal/resample_closed_polyline.h>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofCurveDistance
/// The closed curve through `points`, resampled.
///
/// \param points a closed polyline: the closing edge from the last point back to the first is
///        implicit (a last point equal to the first is dropped, as are zero-length edges)
/// \param number_of_samples T, the number of samples of the result (≥ 4; 100 is what the level
///        curves of the pipeline use)
/// \param source a name for the error messages (a file name, for example)
/// \return the curve sampled at arc-length positions j·L/T, j = 0..T−1, from the first point in
///         the order of the polyline, translated to zero mean and scaled to unit length;
///         `length` holds the length L of the polyline, `centroid` the mean of the resampled
///         points before centring, `original_size` the number of distinct points; the other
///         fields of `Closed_curve_3` are left at their defaults
/// \throws Invalid_input for fewer than 3 distinct points, non-finite coordinates or T < 4
inline Closed_curve_3 closed_curve_from_polyline(const std::vector<Eigen::Vector3d>& points,
                                                 std::size_t number_of_samples = 100,
                                                 const std::string& source = "polyline")
{
  return internal::resample_closed_polyline(points, number_of_samples, source);
}

} // namespace CGAL_bof

#endif // CGAL_BOF_CURVE_DISTANCE_CLOSED_CURVE_FROM_POLYLINE_H
