// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INDEX_DESCRIPTION_OPTIONS_H
#define CGAL_BOF_INDEX_DESCRIPTION_OPTIONS_H

/// \file Description_options.h
/// How the meshes of an index are described, beyond the defaults of `describe_shape_file()`. An
/// index records them (`Shape_index::description_options()`) so that the meshes added to it and
/// the meshes it is asked about are described the same way as its models; the description cache
/// keys entries by them (`key()`).

#include <cstddef>
#include <string>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIndex
/// The describing options of an index (see the file documentation).
struct Description_options
{
  /// Simplify each prepared mesh to about this many vertices before its eigenbasis
  /// (`simplify_triangle_mesh()`); 0 (the default): as read.
  std::size_t target_vertices = 0;

  /// The options as text, empty for the defaults (`target_vertices=500`): the cache key's part.
  std::string key() const { return target_vertices ? "target_vertices=" + std::to_string(target_vertices) : std::string(); }

  friend bool operator==(const Description_options& a, const Description_options& b) { return a.target_vertices == b.target_vertices; }
  friend bool operator!=(const Description_options& a, const Description_options& b) { return !(a == b); }
};

} // namespace CGAL_bof

#endif // CGAL_BOF_INDEX_DESCRIPTION_OPTIONS_H
