// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_BAG_OF_FEATURES_HISTOGRAM_DISTANCES_H
#define CGAL_BOF_BAG_OF_FEATURES_HISTOGRAM_DISTANCES_H

/// \file histogram_distances.h
/// Distances between two bag-of-features histograms: models of the concept `HistogramDistance`
/// (stage 8 of the pipeline, used by `compute_distance_matrix()`).
///
/// A `HistogramDistance` is a copyable function object
/// `double operator()(const Histogram& a, const Histogram& b) const`, symmetric, ≥ 0 and 0 for
/// `a == b`. `Histogram` is any random-access range of numbers with `size()` and `operator[]`:
/// `std::vector<double>`, `std::vector<float>`, `Eigen::VectorXd`, `std::array<double, n>`, ...
/// Both histograms must have the same size (`Invalid_input` otherwise). A NaN or infinite bin
/// makes the distance a `Numerical_error` instead of a non-finite (or, for the intersection, a
/// silently wrong) value.
///
/// With a = (a_1..a_K), b = (b_1..b_K):
/// | model | d(a, b) | on L1-normalised histograms |
/// |---|---|---|
/// | `L1_histogram_distance` (default) | Σ_i \|a_i − b_i\| | in [0, 2] |
/// | `L2_histogram_distance` | √(Σ_i (a_i − b_i)²) | in [0, √2] |
/// | `Chi_squared_histogram_distance` | ½ Σ_i (a_i − b_i)² / (a_i + b_i); a term with a_i + b_i = 0 (0/0: the bin is empty in both) counts 0 | in [0, 1] |
/// | `Histogram_intersection_distance` | 1 − Σ_i min(a_i, b_i) / max(Σ_i a_i, Σ_i b_i); 0 when both histograms are empty | 1 − Σ_i min(a_i, b_i) = ½ L1, in [0, 1] |
///
/// The χ² and intersection distances assume non-negative entries (counts or frequencies). Note
/// that on L1-normalised histograms the intersection distance is exactly half the L1 distance:
/// it ranks the models identically. The normalisation by max(Σa, Σb) makes it a dissimilarity in
/// [0, 1] on raw counts too (`histogram_normalization` off), where it differs from L1.

#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/check_finite.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

namespace CGAL_bof {

/// \cond SKIP_IN_MANUAL
namespace internal {

template <class Histogram>
std::size_t histogram_size(const Histogram& h)
{
  return static_cast<std::size_t>(h.size());
}

template <class H1, class H2>
std::size_t common_histogram_size(const H1& a, const H2& b, const char* distance_name)
{
  const std::size_t n = histogram_size(a);
  if(histogram_size(b) != n)
    throw Invalid_input(distance_name, "the two histograms have different sizes (" + std::to_string(n) + " and " +
                                           std::to_string(histogram_size(b)) + " bins)");
  return n;
}

// Every bin enters the sum of these distances, so a non-finite bin makes the sum non-finite.
constexpr const char* non_finite_histogram_distance = "the distance (a histogram has a NaN or infinite bin)";

template <class Histogram>
double histogram_bin(const Histogram& h, std::size_t i)
{
  return static_cast<double>(h[static_cast<decltype(h.size())>(i)]);
}

} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofBagOfFeatures
/// L1 (Manhattan) distance Σ_i |a_i − b_i|: the default histogram distance.
///
/// \cgalModels `HistogramDistance`
struct L1_histogram_distance
{
  /// The distance between `a` and `b`.
  template <class H1, class H2>
  double operator()(const H1& a, const H2& b) const
  {
    const std::size_t n = internal::common_histogram_size(a, b, "L1 histogram distance");
    double s = 0;
    for(std::size_t i = 0; i < n; ++i) s += std::abs(internal::histogram_bin(a, i) - internal::histogram_bin(b, i));
    internal::check_finite(s, "L1 histogram distance", internal::non_finite_histogram_distance);
    return s;
  }
};

/// \ingroup PkgCGAL_bofBagOfFeatures
/// Euclidean distance √(Σ_i (a_i − b_i)²).
///
/// \cgalModels `HistogramDistance`
struct L2_histogram_distance
{
  /// The distance between `a` and `b`.
  template <class H1, class H2>
  double operator()(const H1& a, const H2& b) const
  {
    const std::size_t n = internal::common_histogram_size(a, b, "L2 histogram distance");
    double s = 0;
    for(std::size_t i = 0; i < n; ++i)
    {
      const double d = internal::histogram_bin(a, i) - internal::histogram_bin(b, i);
      s += d * d;
    }
    internal::check_finite(s, "L2 histogram distance", internal::non_finite_histogram_distance);
    return std::sqrt(s);
  }
};

/// \ingroup PkgCGAL_bofBagOfFeatures
/// χ² distance ½ Σ_i (a_i − b_i)² / (a_i + b_i), where a bin that is empty in both histograms
/// (a_i + b_i = 0, the 0/0 case) contributes 0. Entries must be non-negative. On L1-normalised
/// histograms the value lies in [0, 1] (1 for disjoint supports).
///
/// \cgalModels `HistogramDistance`
struct Chi_squared_histogram_distance
{
  /// The distance between `a` and `b`.
  template <class H1, class H2>
  double operator()(const H1& a, const H2& b) const
  {
    const std::size_t n = internal::common_histogram_size(a, b, "chi-squared histogram distance");
    double s = 0;
    for(std::size_t i = 0; i < n; ++i)
    {
      const double x = internal::histogram_bin(a, i), y = internal::histogram_bin(b, i);
      const double den = x + y;
      if(den != 0) s += (x - y) * (x - y) / den;
    }
    internal::check_finite(s, "chi-squared histogram distance", internal::non_finite_histogram_distance);
    return 0.5 * s;
  }
};

/// \ingroup PkgCGAL_bofBagOfFeatures
/// One minus the histogram intersection: 1 − Σ_i min(a_i, b_i) / max(Σ_i a_i, Σ_i b_i), and 0
/// when both histograms are empty. Entries must be non-negative. On L1-normalised histograms it
/// is 1 − Σ_i min(a_i, b_i), which equals half the L1 distance.
///
/// \cgalModels `HistogramDistance`
struct Histogram_intersection_distance
{
  /// The distance between `a` and `b`.
  template <class H1, class H2>
  double operator()(const H1& a, const H2& b) const
  {
    const std::size_t n = internal::common_histogram_size(a, b, "histogram intersection distance");
    double inter = 0, sa = 0, sb = 0;
    for(std::size_t i = 0; i < n; ++i)
    {
      const double x = internal::histogram_bin(a, i), y = internal::histogram_bin(b, i);
      inter += std::min(x, y);
      sa += x;
      sb += y;
    }
    // An infinite bin would give a finite value here.
    internal::check_finite(sa, "histogram intersection distance", "the sum of the bins of the first histogram");
    internal::check_finite(sb, "histogram intersection distance", "the sum of the bins of the second histogram");
    const double mass = std::max(sa, sb);
    if(mass == 0) return 0;
    return std::max(0.0, 1.0 - inter / mass);
  }
};

} // namespace CGAL_bof

#endif // CGAL_BOF_BAG_OF_FEATURES_HISTOGRAM_DISTANCES_H
