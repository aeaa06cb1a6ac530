// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INDEX_SHAPE_DESCRIPTION_H
#define CGAL_BOF_INDEX_SHAPE_DESCRIPTION_H

/// \file Shape_description.h
/// The description of one model: everything the retrieval methods need from it that does not
/// depend on any other model (DESIGN §7, "describe"). It is computed once per model
/// (`describe_shape()`), then trained on (`train_shape_encoder()`) and encoded
/// (`Shape_encoder::encode()`) by every method of an index.
///
/// Conventions: the eigenbasis is that of the prepared mesh (unit area, `Spectral/`), its
/// eigenvectors mass-orthonormal; the curves are those of `extract_shape_curves()` (normalised
/// samples, levels 1..L). The description holds the whole eigenbasis (n × k doubles, 0.8 MB for
/// 1,000 vertices and k = 100) because the HKS times of a method are a collection constant: the
/// signatures can only be taken once the method is trained.

#include <CGAL_bof/Closed_curve_3.h>
#include <CGAL_bof/Level_curves/Marching_triangles_extractor.h>
#include <CGAL_bof/Preparation/prepare_triangle_mesh.h>
#include <CGAL_bof/Spectral/Laplace_beltrami_eigenbasis.h>

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIndex
/// The per-model description (see the file documentation).
struct Shape_description
{
  /// The name of the model (the file's stem when described from a file).
  std::string name;
  /// What the preparation found and changed (when described from a file).
  Mesh_preparation_report preparation;
  /// The Laplace–Beltrami eigenbasis of the prepared mesh.
  Laplace_beltrami_eigenbasis basis;
  /// The closed curves, level by level.
  std::vector<Closed_curve_3> curves;
  /// What the level-curve extraction kept and dropped.
  Level_curve_statistics curve_statistics;
  /// The number of feature points found.
  std::size_t number_of_feature_points = 0;
  /// Optional: the eigenbasis the spectral descriptors (ShapeDNA, heat kernel signatures) are
  /// taken from when it is not `basis`, e.g. that of a partial model with its holes closed by
  /// `fill_holes()` while its curves stay on the cut mesh. Empty (no vertex) otherwise.
  Laplace_beltrami_eigenbasis spectral_basis;

  /// The eigenbasis of the spectral descriptors: `spectral_basis` if it is set, else `basis`.
  const Laplace_beltrami_eigenbasis& spectral() const
  {
    return spectral_basis.number_of_vertices() > 0 ? spectral_basis : basis;
  }
};

} // namespace CGAL_bof

#endif // CGAL_BOF_INDEX_SHAPE_DESCRIPTION_H
