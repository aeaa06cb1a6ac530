// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_PREPARATION_PREPARE_TRIANGLE_MESH_H
#define CGAL_BOF_PREPARATION_PREPARE_TRIANGLE_MESH_H

/// \file prepare_triangle_mesh.h
/// Stage 0 of the pipeline: turns a triangle mesh into the canonical input of the spectral stage.
///
/// Outcome of each kind of input (the same rules apply to `read_triangle_mesh()`, which calls
/// this function after reading and repairing the file):
/// | input | outcome |
/// |---|---|
/// | no face, fewer than 3 vertices after cleaning, total area 0 | `Invalid_input` |
/// | a degenerate sliver: longest edge more than 1e30 times the square root of the total area (double precision overflows at unit area) | `Invalid_input` |
/// | a non-finite (NaN, inf) coordinate | `Invalid_input` naming the vertex |
/// | a face that is not a triangle | `Invalid_input` (`read_triangle_mesh()` triangulates polygons of a file instead) |
/// | isolated vertices | removed, counted in the report |
/// | several connected components | the component of largest area is kept, the others are dropped and counted |
/// | non-manifold (pinched) vertices | split with `CGAL::Polygon_mesh_processing::duplicate_non_manifold_vertices()`, counted |
/// | closed component oriented inwards | face orientations reversed, so that normals point outwards |
/// | zero-area (degenerate) faces | kept and counted; the Laplacian handles them by intrinsic mollification (see `cotangent_laplacian()`) |
/// | boundary (holes, partial models) | kept; counted in the report (the level-curve stage drops the loops that reach it) |
///
/// Then, by default, the mesh is translated so that its area-weighted centroid is the origin and
/// scaled uniformly to unit total area; the scale factor is recorded in the report. After this
/// stage every parameter of the later stages is scale free.

#include <CGAL_bof/config.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
template <class P>
class Surface_mesh;
} // namespace CGAL

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofPreparation
/// What stage 0 found and changed in a mesh. Filled by `prepare_triangle_mesh()` and
/// `read_triangle_mesh()`.
struct Mesh_preparation_report
{
  /// The file name (or `"mesh"` for a mesh given in memory).
  std::string source = "mesh";
  /// Vertices and faces as read (before any repair).
  std::size_t input_vertices = 0, input_faces = 0;
  /** \var input_faces
      Faces as read (before any repair). */
  /// Polygons with more than 3 vertices that were triangulated (files only).
  std::size_t polygons_triangulated = 0;
  /// Polygons removed because they had fewer than 3 distinct vertices or were duplicates (files only).
  std::size_t invalid_polygons_removed = 0;
  /// Polygons whose orientation disagreed with their neighbours and was reversed (files only).
  std::size_t polygons_reoriented = 0;
  /// Points merged because they had the same coordinates as another point (files only).
  std::size_t duplicate_points_merged = 0;
  /// Points duplicated to resolve non-manifold edges / vertices or incompatible orientations of
  /// the polygon soup (files only), plus pinched vertices split on the mesh.
  std::size_t non_manifold_points_duplicated = 0;
  /// Vertices not incident to any face, removed.
  std::size_t isolated_vertices_removed = 0;
  /// Connected components found, and the number dropped with their faces.
  std::size_t components = 0, components_dropped = 0, faces_dropped = 0;
  /** \var components_dropped
      Connected components dropped (all but the largest one). */
  /** \var faces_dropped
      Faces of the dropped components. */
  /// `true` if the face orientations were reversed so that a closed mesh is outward oriented.
  bool orientation_reversed = false;
  /// Faces of (numerically) zero area kept in the mesh.
  std::size_t degenerate_faces = 0;
  /// Border edges of the kept mesh (0 for a closed mesh).
  std::size_t boundary_edges = 0;
  /// Vertices and faces of the prepared mesh.
  std::size_t vertices = 0, faces = 0;
  /// Vertices before `simplify_triangle_mesh()` reduced them (0: not simplified).
  std::size_t vertices_before_simplification = 0;
  /** \var faces
      Faces of the prepared mesh. */
  /// Total area before rescaling, and the uniform scale factor applied (1 if not rescaled), so
  /// that `prepared = scale_factor * (original - translation)`.
  double original_area = 0, scale_factor = 1;
  /** \var scale_factor
      The uniform scale factor applied (1 if not rescaled): `prepared = scale_factor * (original - translation)`. */
  /// The translation applied before scaling (the area-weighted centroid, or 0).
  double translation[3] = {0, 0, 0};

  /// One line per non-trivial item, for logs ("" when nothing was changed).
  std::string summary() const;
};

namespace internal {

// Removal in CGAL::Surface_mesh only marks elements as removed; the vertex indices stay those of
// the full capacity until collect_garbage(). The library numbers vertices 0..n-1, so prepared
// Surface_mesh objects are garbage-collected. Other FaceGraph models remove elements for real.
template <class TriangleMesh>
void collect_garbage_if_any(TriangleMesh&) {}

template <class P>
void collect_garbage_if_any(CGAL::Surface_mesh<P>& sm)
{
  if(sm.has_garbage()) sm.collect_garbage();
}

// Removes the vertices without incident halfedge and returns their number: what
// CGAL::Polygon_mesh_processing::remove_isolated_vertices() does (same test, same order), whose
// header (Polygon_mesh_processing/repair.h, with the repair of self-intersections) is one of the
// most expensive of CGAL to compile.
template <class TriangleMesh>
std::size_t remove_isolated_vertices(TriangleMesh& tm)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  std::vector<vertex_descriptor> to_be_removed;
  for(vertex_descriptor v : vertices(tm))
    if(CGAL::halfedges_around_target(v, tm).first == CGAL::halfedges_around_target(v, tm).second)
      to_be_removed.push_back(v);
  for(vertex_descriptor v : to_be_removed) remove_vertex(v, tm);
  return to_be_removed.size();
}

template <class Point>
bool point_is_finite(const Point& p)
{
  return std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y())) &&
         std::isfinite(CGAL::to_double(p.z()));
}

template <class Point>
double triangle_area(const Point& a, const Point& b, const Point& c)
{
  const double ux = CGAL::to_double(b.x()) - CGAL::to_double(a.x());
  const double uy = CGAL::to_double(b.y()) - CGAL::to_double(a.y());
  const double uz = CGAL::to_double(b.z()) - CGAL::to_double(a.z());
  const double vx = CGAL::to_double(c.x()) - CGAL::to_double(a.x());
  const double vy = CGAL::to_double(c.y()) - CGAL::to_double(a.y());
  const double vz = CGAL::to_double(c.z()) - CGAL::to_double(a.z());
  const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
  return 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
}

template <class TriangleMesh, class VPM>
double face_area(typename boost::graph_traits<TriangleMesh>::face_descriptor f, const TriangleMesh& tm,
                 const VPM& vpm)
{
  auto h = halfedge(f, tm);
  return triangle_area(get(vpm, source(h, tm)), get(vpm, target(h, tm)), get(vpm, target(next(h, tm), tm)));
}

// Six times the volume enclosed by a closed triangle mesh, positive when its faces are oriented
// outwards (divergence theorem), with the origin at a vertex of the mesh.
template <class TriangleMesh, class VPM>
double signed_volume(const TriangleMesh& tm, const VPM& vpm)
{
  double ox = 0, oy = 0, oz = 0, volume = 0;
  bool first = true;
  for(auto f : faces(tm))
  {
    auto h = halfedge(f, tm);
    const auto& p = get(vpm, source(h, tm));
    const auto& q = get(vpm, target(h, tm));
    const auto& r = get(vpm, target(next(h, tm), tm));
    if(first)
    {
      ox = CGAL::to_double(p.x()), oy = CGAL::to_double(p.y()), oz = CGAL::to_double(p.z());
      first = false;
    }
    const double ax = CGAL::to_double(p.x()) - ox, ay = CGAL::to_double(p.y()) - oy, az = CGAL::to_double(p.z()) - oz;
    const double bx = CGAL::to_double(q.x()) - ox, by = CGAL::to_double(q.y()) - oy, bz = CGAL::to_double(q.z()) - oz;
    const double cx = CGAL::to_double(r.x()) - ox, cy = CGAL::to_double(r.y()) - oy, cz = CGAL::to_double(r.z()) - oz;
    volume += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
  }
  return volume;
}

// Bound on (longest edge) / sqrt(total area): at unit area, squared lengths and the products of
// Heron's formula stay far from the overflow of double (1e308).
constexpr double max_edge_to_sqrt_area = 1e30;

// Throws Invalid_input naming `input_name` when longest / sqrt(area) is not at most
// max_edge_to_sqrt_area (a degenerate sliver).
CGAL_BOF_INLINE void check_edge_to_area_ratio(const std::string& input_name, double longest, double area);

template <class TriangleMesh, class NamedParameters>
Mesh_preparation_report prepare_triangle_mesh_impl(TriangleMesh& tm, const std::string& input_name,
                                                   Mesh_preparation_report report, const NamedParameters& np)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::type VPM;
  typedef typename boost::property_traits<VPM>::value_type Point;

  VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                             get_property_map(CGAL::vertex_point, tm));
  const bool normalize = choose_parameter(get_parameter(np, internal_np::normalize_area), true);
  const bool center = choose_parameter(get_parameter(np, internal_np::center_mesh), true);
  const bool largest_only = choose_parameter(get_parameter(np, internal_np::keep_largest_component), true);

  report.source = input_name;
  if(report.input_vertices == 0 && report.input_faces == 0)
  {
    report.input_vertices = vertices(tm).size();
    report.input_faces = faces(tm).size();
  }
  if(faces(tm).empty())
    throw Invalid_input(input_name, "the mesh has no faces");
  for(face_descriptor f : faces(tm))
  {
    std::size_t d = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) { (void)h; ++d; }
    if(d != 3)
      throw Invalid_input(input_name, "the mesh has a face with " + std::to_string(d) +
                                      " vertices; CGAL_bof needs a triangle mesh (triangulate it first, e.g. "
                                      "with CGAL::Polygon_mesh_processing::triangulate_faces(), or read the "
                                      "file with CGAL_bof::read_triangle_mesh(), which triangulates polygons)");
  }
  {
    std::size_t i = 0;
    for(vertex_descriptor v : vertices(tm))
    {
      if(!point_is_finite(get(vpm, v)))
        throw Invalid_input(input_name, "vertex " + std::to_string(i) + " has a non-finite coordinate");
      ++i;
    }
  }

  report.isolated_vertices_removed += internal::remove_isolated_vertices(tm);
  report.non_manifold_points_duplicated += PMP::duplicate_non_manifold_vertices(tm, CGAL::parameters::vertex_point_map(vpm));

  // Connected components; keep the one of largest area.
  {
    auto fcc = get(CGAL::dynamic_face_property_t<std::size_t>(), tm);
    report.components = PMP::connected_components(tm, fcc);
    if(report.components > 1 && largest_only)
    {
      auto farea = get(CGAL::dynamic_face_property_t<double>(), tm);
      for(face_descriptor f : faces(tm))
        put(farea, f, face_area(f, tm, vpm));
      const std::size_t before = faces(tm).size();
      const std::size_t removed_cc =
          PMP::keep_largest_connected_components(tm, 1, CGAL::parameters::face_size_map(farea));
      report.components_dropped = removed_cc;
      report.faces_dropped = before - faces(tm).size();
      report.isolated_vertices_removed += internal::remove_isolated_vertices(tm);
    }
  }

  if(vertices(tm).size() < 3 || faces(tm).empty())
    throw Invalid_input(input_name, "fewer than 3 vertices remain after cleaning");

  // Orientation of closed meshes: outward normals, i.e. a positive enclosed (signed) volume.
  // PMP::is_outward_oriented() is not used: it requires a mesh without self-intersections and
  // asserts on degenerate ones (a fuzzed OBJ file: test_fuzz_regressions.cpp).
  if(CGAL::is_closed(tm) && (report.components <= 1 || largest_only))
  {
    if(signed_volume(tm, vpm) < 0)
    {
      PMP::reverse_face_orientations(tm);
      report.orientation_reversed = true;
    }
  }

  // Area, centroid, degenerate faces, border.
  double area = 0, cx = 0, cy = 0, cz = 0, max_face = 0;
  std::vector<double> areas;
  areas.reserve(faces(tm).size());
  for(face_descriptor f : faces(tm))
  {
    const double a = face_area(f, tm, vpm);
    areas.push_back(a);
    max_face = (std::max)(max_face, a);
    area += a;
  }
  if(!(area > 0) || !std::isfinite(area))
    throw Invalid_input(input_name, "the total area of the mesh is zero or not finite");
  {
    // Weights a / area and thirds of the coordinates: the centroid cannot overflow.
    std::size_t i = 0;
    for(face_descriptor f : faces(tm))
    {
      const double w = areas[i++] / area;
      auto h = halfedge(f, tm);
      const Point& p = get(vpm, source(h, tm));
      const Point& q = get(vpm, target(h, tm));
      const Point& r = get(vpm, target(next(h, tm), tm));
      cx += w * (CGAL::to_double(p.x()) / 3 + CGAL::to_double(q.x()) / 3 + CGAL::to_double(r.x()) / 3);
      cy += w * (CGAL::to_double(p.y()) / 3 + CGAL::to_double(q.y()) / 3 + CGAL::to_double(r.y()) / 3);
      cz += w * (CGAL::to_double(p.z()) / 3 + CGAL::to_double(q.z()) / 3 + CGAL::to_double(r.z()) / 3);
    }
  }
  // A mesh whose longest edge is enormous compared with the square root of its area is a
  // degenerate sliver (e.g. a triangle 1e200 long and 1e-200 wide): once scaled to unit area, the
  // squared edge lengths of the Laplacian overflow double precision.
  {
    double longest = 0;
    for(auto e : edges(tm))
    {
      const Point& p = get(vpm, source(halfedge(e, tm), tm));
      const Point& q = get(vpm, target(halfedge(e, tm), tm));
      longest = (std::max)(longest, std::hypot(CGAL::to_double(p.x()) - CGAL::to_double(q.x()),
                                               CGAL::to_double(p.y()) - CGAL::to_double(q.y()),
                                               CGAL::to_double(p.z()) - CGAL::to_double(q.z())));
    }
    check_edge_to_area_ratio(input_name, longest, area);
  }
  for(double a : areas)
    if(a <= 1e-12 * max_face) ++report.degenerate_faces;
  report.boundary_edges = 0;
  for(auto h : halfedges(tm))
    if(is_border(h, tm)) ++report.boundary_edges;

  report.original_area = area;
  report.scale_factor = normalize ? 1.0 / std::sqrt(area) : 1.0;
  if(center)
  {
    report.translation[0] = cx;
    report.translation[1] = cy;
    report.translation[2] = cz;
  }
  if(normalize || center)
  {
    const double s = report.scale_factor;
    for(vertex_descriptor v : vertices(tm))
    {
      const Point& p = get(vpm, v);
      const double x = s * (CGAL::to_double(p.x()) - report.translation[0]);
      const double y = s * (CGAL::to_double(p.y()) - report.translation[1]);
      const double z = s * (CGAL::to_double(p.z()) - report.translation[2]);
      if(!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
        throw Invalid_input(input_name, "the coordinates are too large for double precision once centered and scaled "
                                        "(a coordinate beyond 1e307 in magnitude?)");
      put(vpm, v, Point(x, y, z));
    }
  }
  collect_garbage_if_any(tm);
  report.vertices = vertices(tm).size();
  report.faces = faces(tm).size();
  return report;
}

} // namespace internal

/// \ingroup PkgCGAL_bofPreparation
/// Prepares a triangle mesh in place for the pipeline (see the file documentation for the
/// outcome of each kind of input) and returns what was found and changed.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` and `FaceListGraph`
/// \param tm the mesh, modified in place
/// \param np optional named parameters:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `vertex_point_map` | the point of each vertex | a model of `ReadWritePropertyMap` | `get(CGAL::vertex_point, tm)` |
/// | `normalize_area` | scale the mesh uniformly to unit total area | `bool` | `true` |
/// | `center_mesh` | translate the area-weighted centroid to the origin | `bool` | `true` |
/// | `keep_largest_component` | drop every connected component but the one of largest area | `bool` | `true` |
/// \throws Invalid_input when the mesh cannot be used (see the table of the file documentation)
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Mesh_preparation_report prepare_triangle_mesh(TriangleMesh& tm,
                                              const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::prepare_triangle_mesh_impl(tm, "mesh", Mesh_preparation_report(), np);
}

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Preparation/internal/prepare_triangle_mesh_impl.h>
#endif

#endif // CGAL_BOF_PREPARATION_PREPARE_TRIANGLE_MESH_H
