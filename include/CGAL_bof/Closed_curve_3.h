// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CLOSED_CURVE_3_H
#define CGAL_BOF_CLOSED_CURVE_3_H

/// \file Closed_curve_3.h
/// The closed curve type exchanged by the curve stages (level curves → curve distance →
/// vocabulary → bag of features).
///
/// Conventions: `samples()` holds T **distinct** points (the closing segment from the last sample
/// back to the first is implicit; no duplicated end point), uniformly spaced in arc length,
/// translated so that their mean is the origin and scaled so that the closed polygon has unit
/// length. The orientation is the one given by the extractor (for level curves: the side where
/// the mapping function is higher is on the left when looking along the surface normal). The
/// original length and centroid are kept, in the units of the (prepared) mesh.

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofLevelCurves
/// A point on a triangle mesh as a convex combination of three vertices (given by their rows in
/// the vertex index map): `Σ weights[i] · point(vertices[i])`. A point on an edge has one weight
/// equal to 0.
struct Surface_location
{
  /// Rows of the three vertices.
  std::array<std::size_t, 3> vertices = {{0, 0, 0}};
  /// Barycentric weights, non-negative, summing to 1.
  std::array<double, 3> weights = {{1, 0, 0}};
};

/// \ingroup PkgCGAL_bofLevelCurves
/// A closed curve sampled by T points in R³ (see the file documentation for the conventions),
/// with where it comes from on its mesh.
class Closed_curve_3
{
public:
  /// The samples, one per column (3 × T).
  typedef Eigen::Matrix<double, 3, Eigen::Dynamic> Samples;

  /// An empty curve.
  Closed_curve_3() = default;
  /// A curve with the given normalised samples.
  explicit Closed_curve_3(Samples samples) : m_samples(std::move(samples)) {}

  /// Number of samples T.
  std::size_t size() const { return static_cast<std::size_t>(m_samples.cols()); }
  /// The normalised samples (3 × T).
  const Samples& samples() const { return m_samples; }
  /// Mutable access to the samples.
  Samples& samples() { return m_samples; }
  /// The `i`-th sample.
  Eigen::Vector3d sample(std::size_t i) const { return m_samples.col(static_cast<Eigen::Index>(i)); }

  /// Level index ℓ (1 = the level closest to the source point), 0 if not a level curve.
  int level = 0;
  /// Index of the loop among the loops of its level (in extraction order).
  int loop = 0;
  /// The iso-value of the mapping function on the curve.
  double level_value = 0;
  /// Length of the curve before normalisation (units of the mesh).
  double length = 0;
  /// `length / √(area of the mesh)`: the size of the curve relative to its shape, scale free.
  double relative_length = 0;
  /// Centroid of the curve before normalisation (units of the mesh).
  std::array<double, 3> centroid = {{0, 0, 0}};
  /// Number of crossing points of the original polyline (before resampling).
  std::size_t original_size = 0;
  /// The normalisation that was applied: the position of sample `i` on the mesh is
  /// `normalization_offset + normalization_scale * sample(i)` (see `position()`).
  double normalization_scale = 1;
  /// See `normalization_scale`.
  std::array<double, 3> normalization_offset = {{0, 0, 0}};
  /// The position of sample `i` in the coordinates of the mesh (before normalisation).
  Eigen::Vector3d position(std::size_t i) const
  {
    return Eigen::Vector3d(normalization_offset[0], normalization_offset[1], normalization_offset[2]) +
           normalization_scale * sample(i);
  }
  /// Optional: the surface location of each sample (empty unless requested).
  std::vector<Surface_location> locations;

private:
  Samples m_samples;
};

} // namespace CGAL_bof

#endif // CGAL_BOF_CLOSED_CURVE_3_H
