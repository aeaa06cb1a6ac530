// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The bytes of a Shape_description: the body of a Description_cache entry, and what
// build_shape_index() sends between processes. Every value read is checked.
#ifndef CGAL_BOF_INDEX_INTERNAL_DESCRIPTION_IO_H
#define CGAL_BOF_INDEX_INTERNAL_DESCRIPTION_IO_H

#include <CGAL_bof/Index/Shape_description.h>
#include <CGAL_bof/Index/internal/curves_io.h>
#include <CGAL_bof/Spectral/Eigenbasis_cache.h>
#include <CGAL_bof/internal/binary_io.h>

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

namespace CGAL_bof {
namespace internal {

inline void put_report(Byte_writer& w, const Mesh_preparation_report& r)
{
  w.put_string(r.source);
  for(std::size_t v : {r.input_vertices, r.input_faces, r.polygons_triangulated, r.invalid_polygons_removed, r.polygons_reoriented,
                       r.duplicate_points_merged, r.non_manifold_points_duplicated, r.isolated_vertices_removed, r.components,
                       r.components_dropped, r.faces_dropped, r.degenerate_faces, r.boundary_edges, r.vertices, r.faces})
    w.put(std::uint64_t(v));
  w.put(std::uint8_t(r.orientation_reversed));
  for(double x : {r.original_area, r.scale_factor, r.translation[0], r.translation[1], r.translation[2]}) w.put(x);
}

inline bool get_report(Byte_reader& r, Mesh_preparation_report& p, std::string& why)
{
  if(!r.get_string(p.source)) return (why = "truncated preparation report"), false;
  std::size_t* sizes[] = {&p.input_vertices, &p.input_faces, &p.polygons_triangulated, &p.invalid_polygons_removed,
                          &p.polygons_reoriented, &p.duplicate_points_merged, &p.non_manifold_points_duplicated,
                          &p.isolated_vertices_removed, &p.components, &p.components_dropped, &p.faces_dropped,
                          &p.degenerate_faces, &p.boundary_edges, &p.vertices, &p.faces};
  for(std::size_t* s : sizes)
  {
    std::uint64_t v = 0;
    if(!r.get(v)) return (why = "truncated preparation report"), false;
    *s = static_cast<std::size_t>(v);
  }
  std::uint8_t reversed = 0;
  if(!r.get(reversed) || reversed > 1) return (why = "bad preparation report"), false;
  p.orientation_reversed = reversed != 0;
  double* values[] = {&p.original_area, &p.scale_factor, &p.translation[0], &p.translation[1], &p.translation[2]};
  for(double* x : values)
    if(!r.get(*x) || !std::isfinite(*x)) return (why = "truncated or non-finite preparation report"), false;
  return true;
}

// An eigenbasis as one length-prefixed string of write_eigenbasis()'s bytes.
inline void put_basis(Byte_writer& w, const Laplace_beltrami_eigenbasis& b, std::uint64_t key)
{
  std::ostringstream s(std::ios::binary);
  write_eigenbasis(s, b, key);
  w.put_string(s.str());
}

inline bool get_basis(Byte_reader& r, std::uint64_t key, Laplace_beltrami_eigenbasis& b, const char* what, std::string& why)
{
  std::string bytes;
  if(!r.get_string(bytes)) return (why = std::string("truncated ") + what), false;
  std::istringstream s(bytes, std::ios::binary);
  std::string reason;
  if(read_eigenbasis(s, key, b, &reason) != Eigenbasis_cache_status::LOADED) return (why = std::string(what) + ": " + reason), false;
  return true;
}

// A description without header or checksum: name, preparation report, eigenbasis, curves, a word
// 0|1 and if 1 the spectral basis (the entry's body; also the bytes `build_shape_index()` sends
// between processes, with key 0).
inline void put_description(Byte_writer& w, const Shape_description& d, std::uint64_t key)
{
  w.put_string(d.name);
  put_report(w, d.preparation);
  put_basis(w, d.basis, key);
  put_curves(w, d.number_of_feature_points, d.curve_statistics, d.curves);
  const bool spectral = d.spectral_basis.number_of_vertices() > 0;
  w.put(std::uint32_t(spectral ? 1 : 0));
  if(spectral) put_basis(w, d.spectral_basis, key);
}

inline bool get_description(Byte_reader& r, std::uint64_t key, Shape_description& d, std::string& why)
{
  if(!r.get_string(d.name)) return (why = "truncated name"), false;
  if(!get_report(r, d.preparation, why)) return false;
  if(!get_basis(r, key, d.basis, "eigenbasis", why)) return false;
  if(!get_curves(r, d.number_of_feature_points, d.curve_statistics, d.curves, why)) return false;
  std::uint32_t spectral = 0;
  if(!r.get(spectral) || spectral > 1) return (why = "truncated or bad spectral-basis flag"), false;
  if(spectral && !get_basis(r, key, d.spectral_basis, "spectral eigenbasis", why)) return false;
  return true;
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_INDEX_INTERNAL_DESCRIPTION_IO_H
