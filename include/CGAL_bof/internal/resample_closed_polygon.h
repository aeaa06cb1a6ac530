// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INTERNAL_RESAMPLE_CLOSED_POLYGON_H
#define CGAL_BOF_INTERNAL_RESAMPLE_CLOSED_POLYGON_H

// Uniform arc-length resampling of a closed polygon (periodic linear interpolation), starting at
// its first vertex, and its length: the one resampler of the library, used by the level-curve
// extractor (which also keeps where each sample lies) and by resample_closed_polyline() of
// Curve_distance/internal (which validates a user polyline and normalises the result).

#include <CGAL_bof/config.h>
#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace CGAL_bof {
namespace internal {

// Returns T samples of the closed polygon P (3 x m, m >= 2, closing segment implicit).
// For sample k, segment[k] is the index i of the segment [P_i, P_{i+1 mod m}] it lies on and
// fraction[k] its position in [0, 1) along that segment.
CGAL_BOF_INLINE Eigen::Matrix<double, 3, Eigen::Dynamic> resample_closed_polyline(
    const Eigen::Matrix<double, 3, Eigen::Dynamic>& P, std::size_t T, std::vector<std::size_t>* segment = nullptr,
    std::vector<double>* fraction = nullptr);

// Length of the closed polygon.
CGAL_BOF_INLINE double closed_polyline_length(const Eigen::Matrix<double, 3, Eigen::Dynamic>& P);

} // namespace internal
} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/internal/resample_closed_polygon_impl.h>
#endif

#endif // CGAL_BOF_INTERNAL_RESAMPLE_CLOSED_POLYGON_H
