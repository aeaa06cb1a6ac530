// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CURVE_DISTANCE_INTERNAL_L2_CURVE_DISTANCE_IMPL_H
#define CGAL_BOF_CURVE_DISTANCE_INTERNAL_L2_CURVE_DISTANCE_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Curve_distance/L2_curve_distance.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Curve_distance/L2_curve_distance.h>

namespace CGAL_bof {

CGAL_BOF_INLINE double L2_curve_distance::operator()(const Closed_curve_3& a, const Closed_curve_3& b) const
{
  Srv_matrix xa = normalized(a.samples(), "first curve"), xb = normalized(b.samples(), "second curve");
  if(std::lexicographical_compare(xb.data(), xb.data() + xb.size(), xa.data(), xa.data() + xa.size()))
    std::swap(xa, xb);
  return align_normalized(xa, xb).distance;
}

CGAL_BOF_INLINE Rigid_curve_alignment L2_curve_distance::align(const Closed_curve_3& target, const Closed_curve_3& moving) const
{
  return align_normalized(normalized(target.samples(), "target curve"), normalized(moving.samples(), "moving curve"));
}

CGAL_BOF_INLINE Srv_matrix L2_curve_distance::normalized(const Srv_matrix& x, const std::string& source)
{
  validate_closed_curve_samples(x, source);
  Srv_matrix y = x;
  const Eigen::Vector3d mean = y.rowwise().mean();
  y.colwise() -= mean;
  double length = 0;
  for(Eigen::Index j = 0; j < y.cols(); ++j) length += (y.col((j + 1) % y.cols()) - y.col(j)).norm();
  return y / length;
}

CGAL_BOF_INLINE Rigid_curve_alignment L2_curve_distance::align_normalized(const Srv_matrix& x1, const Srv_matrix& x2) const
{
  if(x1.cols() != x2.cols())
    throw Invalid_input("curves", "the two curves have different numbers of samples (" + std::to_string(x1.cols()) +
                                      " and " + std::to_string(x2.cols()) + "); resample them to the same T");
  const Eigen::Index T = x1.cols();
  internal::Shift_scan_buffers buf;
  std::vector<double> scores;
  internal::scan_circular_shifts(x1, x2, m_allow_reflection, buf, scores);
  const int k = int(std::max_element(scores.begin(), scores.end()) - scores.begin());
  Rigid_curve_alignment a;
  a.shift = k;
  a.rotation = internal::best_rotation(internal::shifted_correlation(buf, T, k), m_allow_reflection);
  const Srv_matrix aligned = a.rotation * circular_shift(x2, k);
  a.distance = std::sqrt((x1 - aligned).squaredNorm() / double(T));
  internal::check_finite(a.distance, "L2 curve distance", "the distance", "curves");
  return a;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_CURVE_DISTANCE_INTERNAL_L2_CURVE_DISTANCE_IMPL_H
