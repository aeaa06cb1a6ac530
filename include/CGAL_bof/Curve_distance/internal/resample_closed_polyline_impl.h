// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CURVE_DISTANCE_INTERNAL_RESAMPLE_CLOSED_POLYLINE_IMPL_H
#define CGAL_BOF_CURVE_DISTANCE_INTERNAL_RESAMPLE_CLOSED_POLYLINE_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Curve_distance/internal/resample_closed_polyline.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Curve_distance/internal/resample_closed_polyline.h>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE Closed_curve_3 resample_closed_polyline(const std::vector<Eigen::Vector3d>& points, std::size_t T,
                                               const std::string& source)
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

#endif // CGAL_BOF_CURVE_DISTANCE_INTERNAL_RESAMPLE_CLOSED_POLYLINE_IMPL_H
