// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CURVE_DISTANCE_INTERNAL_RESAMPLE_CLOSED_POLYLINE_H
#define CGAL_BOF_CURVE_DISTANCE_INTERNAL_RESAMPLE_CLOSED_POLYLINE_H

// Resampling of a closed polyline to T points uniformly spaced in arc length, centred and scaled
// to unit length (the Closed_curve_3 convention), for polylines given by a user (validated here).
// Used by the curve-distance example, benchmarks and tests; the arc-length resampling itself is
// the library's one resampler (internal/resample_closed_polygon.h, shared with the level curves).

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
inline Closed_curve_3 resample_closed_polyline(const std::vector<Eigen::Vector3d>& points, std::size_t T,
                                               const std::string& source = "polyline")
{
  if(T < 4) throw Invalid_input(source, "cannot resample to fewer than 4 samples");
  std::vector<Eigen::Vector3d> p;
  for(const Eigen::Vector3d& x : points)
  {
    if(!x.allFinite()) throw Invalid_input(source, "the polyline has a non-finite (NaN or infinite) coordinate");
    if(p.empty() || (x - p.back()).norm() > 0) p.push_back(x);
  }
  while(p.size() > 1 && (p.back() - p.front()).norm() == 0) p.pop_back();
  if(p.size() < 3) throw Invalid_input(source, "a closed polyline needs at least 3 distinct points");
  const std::size_t n = p.size();
  Eigen::Matrix<double, 3, Eigen::Dynamic> P(3, Eigen::Index(n));
  for(std::size_t i = 0; i < n; ++i) P.col(Eigen::Index(i)) = p[i];
  const double L = closed_polyline_length(P);
  if(!(L > 0)) throw Invalid_input(source, "the polyline has zero length");
  Closed_curve_3::Samples x = resample_closed_polyline(P, T);
  const Eigen::Vector3d centroid = x.rowwise().mean();
  x.colwise() -= centroid;
  x /= closed_polyline_length(x);
  check_finite(x, "curve resampling", "a sample (coordinate, sample)", source);
  Closed_curve_3 c(x);
  c.length = L;
  c.centroid = {{centroid[0], centroid[1], centroid[2]}};
  c.original_size = n;
  return c;
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_CURVE_DISTANCE_INTERNAL_RESAMPLE_CLOSED_POLYLINE_H
