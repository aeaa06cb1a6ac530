// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CURVE_DISTANCE_INTERNAL_RESAMPLE_CLOSED_POLYLINE_H
#define CGAL_BOF_CURVE_DISTANCE_INTERNAL_RESAMPLE_CLOSED_POLYLINE_H

// Resampling of a closed polyline to T points uniformly spaced in arc length, centred and scaled
// to unit length (the Closed_curve_3 convention), for polylines given by a user (validated here).
// Used by the curve-distance example, benchmarks and tests; the arc-length resampling itself is
// the library's one resampler (internal/resample_closed_polygon.h, shared with the level curves).

#include <CGAL_bof/config.h>
#include <CGAL_bof/Closed_curve_3.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/check_finite.h>
#include <CGAL_bof/internal/resample_closed_polygon.h>

#include <Eigen/Core>

#include <cmath>
#include <string>
#include <vector>

namespace CGAL_bof {
namespace internal {

// `points` is a closed polyline (the closing edge back to the first point is implicit; a last
// point equal to the first is dropped, as are zero-length edges). The samples are at arc-length
// positions j·L/T, j = 0..T−1, from the first point, in the order of the polyline, then
// translated to zero mean and scaled so that the resampled polygon has unit length.
CGAL_BOF_INLINE Closed_curve_3 resample_closed_polyline(const std::vector<Eigen::Vector3d>& points, std::size_t T,
                                               const std::string& source = "polyline");

} // namespace internal
} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Curve_distance/internal/resample_closed_polyline_impl.h>
#endif

#endif // CGAL_BOF_CURVE_DISTANCE_INTERNAL_RESAMPLE_CLOSED_POLYLINE_H
