// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_BAG_OF_FEATURES_INTERNAL_CURVE_ENCODING_HELPERS_H
#define CGAL_BOF_BAG_OF_FEATURES_INTERNAL_CURVE_ENCODING_HELPERS_H

// What the VLAD and Fisher-vector quantisers share: the checks of their input rows, the level
// band of a curve and the power-and-L2 normalisation of their vectors.

#include <CGAL_bof/Bag_of_features/compute_bag_of_features.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/check_finite.h>

#include <Eigen/Core>

#include <cmath>
#include <string>
#include <vector>

namespace CGAL_bof {
namespace internal {

// Throws Invalid_input naming `what` unless there is one level per row, `dimension` columns
// (any when `dimension` < 0) and only finite values.
template <class Rows>
void check_curve_rows(const Rows& x, const std::vector<int>& levels, Eigen::Index dimension, const char* what)
{
  if(levels.size() != std::size_t(x.rows())) throw Invalid_input(what, "one level per curve is needed");
  if(dimension >= 0 && x.cols() != dimension)
    throw Invalid_input(what, "curves of " + std::to_string(x.cols()) + " coordinates for a quantiser trained on " +
                                  std::to_string(dimension));
  check_finite(x, what, "a word-space coordinate of the curves (curve, coordinate)");
}

// The options that map a level to its band (1 band: all curves in band 0).
inline Bag_of_features_options level_bands(std::size_t bands, std::size_t levels)
{
  Bag_of_features_options o;
  o.number_of_level_bands = bands;
  o.number_of_levels = levels;
  return o;
}

// v ← sign(v) |v|^power, then v / ‖v‖₂ (a zero vector stays zero): the "improved" normalisation
// of Perronnin, Sánchez & Mensink (ECCV 2010) that VLAD borrowed (Jégou et al., PAMI 2012).
inline void power_l2_normalize(Eigen::VectorXd& v, double power)
{
  if(power != 1)
    for(Eigen::Index i = 0; i < v.size(); ++i) v[i] = std::copysign(std::pow(std::abs(v[i]), power), v[i]);
  const double n = v.norm();
  if(n > 0) v /= n;
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_BAG_OF_FEATURES_INTERNAL_CURVE_ENCODING_HELPERS_H
