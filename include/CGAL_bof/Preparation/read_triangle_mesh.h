// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_PREPARATION_READ_TRIANGLE_MESH_H
#define CGAL_BOF_PREPARATION_READ_TRIANGLE_MESH_H

/// \file read_triangle_mesh.h
/// Reads a mesh file (OFF, OBJ, PLY, STL; chosen by the extension, case-insensitive) into any
/// `MutableFaceGraph`, repairs what can be repaired at the level of the polygon soup, and runs
/// stage 0 (`prepare_triangle_mesh()`).
///
/// OFF files are read by CGAL_bof's own reader (ASCII and binary `[ST][C][N][4][n]OFF`, `#`
/// comments, one vertex and one face per line in ASCII; the normals, colors and texture
/// coordinates are ignored; binary OFF with normals, colors or textures and `nOFF` of a dimension
/// other than 3 are refused). The other formats are read by `CGAL::IO::read_polygon_soup()`.
///
/// Soup-level outcomes, in order:
/// | input | outcome |
/// |---|---|
/// | missing or unreadable file, empty file, unknown extension, parse error | `Invalid_input` naming the file and the reason |
/// | OFF header announcing more elements than the file can hold, a face announcing more indices than its line (or the rest of a binary file) holds | `Invalid_input` (no allocation is attempted) |
/// | PLY header or body that CGAL's reader cannot read safely: no `end_header`, a property before any element or of an unknown type, an element with a count but no property, vertex coordinates of an integer type, a list length beyond the rest of the file, a value that does not parse as its declared type | `Invalid_input` with the line, element or item (checked before CGAL reads the file) |
/// | a face index out of range | `Invalid_input` naming the face |
/// | a non-finite coordinate in a vertex used by a face | `Invalid_input` naming the vertex |
/// | polygons with fewer than 3 distinct vertices, duplicated polygons | removed, counted |
/// | points with identical coordinates | merged (this closes cracks of "duplicated vertices"), counted |
/// | polygons with more than 3 vertices | triangulated by ear clipping in the plane of their Newell normal, counted |
/// | non-manifold edges or vertices, inconsistent orientations | `CGAL::Polygon_mesh_processing::orient_polygon_soup()` orients the soup consistently (the polygons whose orientation disagreed are counted) and duplicates the points where no manifold orientation exists (counted) |
/// Then the rules of `prepare_triangle_mesh()` apply.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Preparation/internal/mesh_file_checks.h>
#include <CGAL_bof/Preparation/prepare_triangle_mesh.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE std::string lowercase_extension(const std::string& file);

// After a parse failure: does the (text) file contain a "nan" or "inf" token, which CGAL's text
// readers do not parse? Used only to give a precise reason.
CGAL_BOF_INLINE bool text_has_non_finite_number(const std::string& file);

// The checks of `file` before it is read: a supported extension (returned, lowercase), a file
// that opens and is not empty, and for PLY the structure that CGAL's reader trusts
// (check_ply_structure()). Throws Invalid_input with the reason.
CGAL_BOF_INLINE std::string check_mesh_file(const std::string& file);

// Ear clipping of one simple polygon projected on the plane orthogonal to its Newell normal, the
// coordinates of its vertices given in order (xyz[i] for poly[i]); appends triangles of indices of
// `poly` to `out`. Falls back to a fan when no ear is found (self-intersecting polygon).
CGAL_BOF_INLINE void triangulate_polygon_coordinates(const std::vector<std::size_t>& poly,
                                                     const std::vector<std::array<double, 3>>& xyz,
                                                     std::vector<std::vector<std::size_t>>& out);

// Ear clipping of one simple polygon (indices into `pts`) projected on the plane orthogonal to
// its Newell normal. Falls back to a fan when no ear is found (self-intersecting polygon).
template <class Point>
void triangulate_polygon(const std::vector<std::size_t>& poly, const std::vector<Point>& pts,
                         std::vector<std::vector<std::size_t>>& out)
{
  std::vector<std::array<double, 3>> xyz(poly.size());
  for(std::size_t i = 0; i < poly.size(); ++i)
  {
    const Point& p = pts[poly[i]];
    xyz[i] = {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
  }
  triangulate_polygon_coordinates(poly, xyz, out);
}

// Counts the polygons whose orientation orient_polygon_soup() reverses.
struct Orientation_counter : CGAL::Polygon_mesh_processing::Default_orientation_visitor
{
  std::size_t* reversed;
  explicit Orientation_counter(std::size_t* r) : reversed(r) {}
  void polygon_orientation_reversed(std::size_t) { ++*reversed; }
};

} // namespace internal

/// \ingroup PkgCGAL_bofPreparation
/// Builds `tm` (cleared first) from a polygon soup — `points` and `polygons` (indices into
/// `points`, any number ≥ 3 of them per polygon) — with the checks and repairs of
/// `read_triangle_mesh()` (an index out of range or a non-finite used point is an error; unused
/// points are dropped; duplicate points merged, degenerate polygons removed, polygons
/// triangulated, orientations made consistent, non-manifold points duplicated), then prepares it
/// with `prepare_triangle_mesh()` (same named parameters). `name` names the input in errors and
/// in the report. This is `read_triangle_mesh()` without the reading, for meshes held in memory
/// (e.g. numpy arrays).
/// \throws Invalid_input naming `name` and the reason when the soup cannot give a usable mesh
template <class Point, class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Mesh_preparation_report triangle_mesh_from_soup(std::vector<Point> points, std::vector<std::vector<std::size_t>> polygons,
                                                const std::string& name, TriangleMesh& tm,
                                                const NamedParameters& np = CGAL::parameters::default_values())
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  const std::string& file = name;
  if(points.empty()) throw Invalid_input(file, "no vertices");
  if(polygons.empty()) throw Invalid_input(file, "no faces");

  Mesh_preparation_report report;
  report.input_vertices = points.size();
  report.input_faces = polygons.size();

  std::vector<char> used(points.size(), 0);
  for(std::size_t f = 0; f < polygons.size(); ++f)
    for(std::size_t i : polygons[f])
    {
      if(i >= points.size())
        throw Invalid_input(file, "face " + std::to_string(f) + " refers to vertex " + std::to_string(i) +
                                      " but there are only " + std::to_string(points.size()) + " vertices");
      used[i] = 1;
    }
  for(std::size_t i = 0; i < points.size(); ++i)
    if(used[i] && !internal::point_is_finite(points[i]))
      throw Invalid_input(file, "vertex " + std::to_string(i) + " has a non-finite coordinate");
  // Unused non-finite points are harmless: repair_polygon_soup removes isolated points, but it
  // compares coordinates first, so drop them now.
  {
    std::vector<std::size_t> remap(points.size(), 0);
    std::vector<Point> kept;
    kept.reserve(points.size());
    for(std::size_t i = 0; i < points.size(); ++i)
      if(used[i]) { remap[i] = kept.size(); kept.push_back(points[i]); }
    report.isolated_vertices_removed = points.size() - kept.size();
    for(auto& poly : polygons)
      for(std::size_t& i : poly) i = remap[i];
    points.swap(kept);
  }

  const std::size_t n_points = points.size(), n_polygons = polygons.size();
  PMP::repair_polygon_soup(points, polygons);
  report.duplicate_points_merged = n_points - points.size();
  report.invalid_polygons_removed = n_polygons - polygons.size();
  if(polygons.empty()) throw Invalid_input(file, "no valid face remains (every face is degenerate)");

  {
    std::vector<std::vector<std::size_t>> triangles;
    triangles.reserve(polygons.size());
    for(const auto& poly : polygons)
    {
      if(poly.size() == 3) { triangles.push_back(poly); continue; }
      ++report.polygons_triangulated;
      internal::triangulate_polygon(poly, points, triangles);
    }
    polygons.swap(triangles);
  }

  const std::size_t before_orient = points.size();
  std::size_t reversed = 0;
  PMP::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(internal::Orientation_counter{&reversed}));
  report.non_manifold_points_duplicated = points.size() - before_orient;
  // The orienter may flip a whole component; what disagreed with the neighbours is the minority.
  report.polygons_reoriented = std::min(reversed, polygons.size() - reversed);

  clear(tm);
  PMP::polygon_soup_to_polygon_mesh(points, polygons, tm);
  if(faces(tm).empty()) throw Invalid_input(file, "no face could be built");
  return internal::prepare_triangle_mesh_impl(tm, file, report, np);
}

/// \ingroup PkgCGAL_bofPreparation
/// Reads `file` into `tm` (cleared first), repairs the polygon soup, and prepares the mesh with
/// `prepare_triangle_mesh()` (same named parameters; `vertex_point_map` is not used for reading:
/// the mesh's internal point map receives the points). See the file documentation for the outcome
/// of every kind of bad input.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` and `FaceListGraph` with an internal
///         `CGAL::vertex_point_t` property map
/// \returns what was found and changed
/// \throws Invalid_input with the file name and the reason when the file cannot give a usable mesh
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Mesh_preparation_report read_triangle_mesh(const std::string& file, TriangleMesh& tm,
                                           const NamedParameters& np = CGAL::parameters::default_values())
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef typename boost::property_traits<
      typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type Point;

  const std::string ext = internal::check_mesh_file(file);

  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  bool ok = false;
  if(ext == "off")
  {
    internal::read_off_polygon_soup(file, points, polygons); // throws Invalid_input with the reason
    ok = true;
  }
  else
  {
    try
    {
      ok = CGAL::IO::read_polygon_soup(file, points, polygons);
    }
    catch(const std::exception& e)
    {
      throw Invalid_input(file, std::string("the reader failed: ") + e.what());
    }
  }
  if(!ok)
  {
    if(internal::text_has_non_finite_number(file))
      throw Invalid_input(file, "a vertex has a non-finite coordinate (nan or inf in the file)");
    throw Invalid_input(file, "cannot be parsed as a ." + ext + " file (malformed or truncated)");
  }
  if(points.empty()) throw Invalid_input(file, "the file has no vertices");
  if(polygons.empty()) throw Invalid_input(file, "the file has no faces");
  return triangle_mesh_from_soup(std::move(points), std::move(polygons), file, tm, np);
}

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Preparation/internal/read_triangle_mesh_impl.h>
#endif

#endif // CGAL_BOF_PREPARATION_READ_TRIANGLE_MESH_H
