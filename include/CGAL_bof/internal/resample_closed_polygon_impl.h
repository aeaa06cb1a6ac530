// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INTERNAL_RESAMPLE_CLOSED_POLYGON_IMPL_H
#define CGAL_BOF_INTERNAL_RESAMPLE_CLOSED_POLYGON_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/internal/resample_closed_polygon.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/internal/resample_closed_polygon.h>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE Eigen::Matrix<double, 3, Eigen::Dynamic> resample_closed_polyline(
    const Eigen::Matrix<double, 3, Eigen::Dynamic>& P, std::size_t T, std::vector<std::size_t>* segment,
    std::vector<double>* fraction)
{
  const Eigen::Index m = P.cols();
  std::vector<double> cum(static_cast<std::size_t>(m) + 1, 0.0);
  for(Eigen::Index i = 0; i < m; ++i)
    cum[static_cast<std::size_t>(i) + 1] = cum[static_cast<std::size_t>(i)] + (P.col((i + 1) % m) - P.col(i)).norm();
  const double total = cum.back();
  Eigen::Matrix<double, 3, Eigen::Dynamic> out(3, static_cast<Eigen::Index>(T));
  if(segment) segment->assign(T, 0);
  if(fraction) fraction->assign(T, 0.0);
  std::size_t i = 0;
  for(std::size_t k = 0; k < T; ++k)
  {
    const double target = total * double(k) / double(T);
    while(i + 1 < static_cast<std::size_t>(m) && cum[i + 1] <= target) ++i;
    const double len = cum[i + 1] - cum[i];
    const double s = len > 0 ? std::min(1.0, std::max(0.0, (target - cum[i]) / len)) : 0.0;
    const Eigen::Index a = static_cast<Eigen::Index>(i), b = (a + 1) % m;
    out.col(static_cast<Eigen::Index>(k)) = (1 - s) * P.col(a) + s * P.col(b);
    if(segment) (*segment)[k] = i;
    if(fraction) (*fraction)[k] = s;
  }
  return out;
}

CGAL_BOF_INLINE double closed_polyline_length(const Eigen::Matrix<double, 3, Eigen::Dynamic>& P)
{
  double l = 0;
  for(Eigen::Index i = 0; i < P.cols(); ++i) l += (P.col((i + 1) % P.cols()) - P.col(i)).norm();
  return l;
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_INTERNAL_RESAMPLE_CLOSED_POLYGON_IMPL_H
