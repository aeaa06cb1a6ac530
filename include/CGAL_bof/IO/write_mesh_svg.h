// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_IO_WRITE_MESH_SVG_H
#define CGAL_BOF_IO_WRITE_MESH_SVG_H

/// \file write_mesh_svg.h
/// A small offline renderer for figures: a triangle mesh, optionally coloured by a vertex
/// function, with closed curves and points drawn on it, projected orthographically and written as
/// SVG (no dependency; convert to PNG with any SVG tool, for example `rsvg-convert`).
///
/// Rendering: flat Lambert shading of the triangles (light from the viewer) drawn back to front
/// (painter's algorithm); curves and points are drawn on top where they are visible, which is
/// decided with a software depth buffer of the triangles at the resolution of the image. The default view looks along the axis of least
/// variance of the vertices (principal component analysis), which shows articulated shapes from
/// their "side"; the second principal axis is vertical.
///
/// Values: the colour ramp of `ramp_color()` spans [min, max] of the finite values, or
/// [−m, m] with m = max |value| when `Svg_rendering_options::symmetric_value_range` is set (0 is
/// then the middle, green, colour: for signed functions such as eigenfunctions).
///
/// Size: coordinates are written to 0.1 pixel and colours in hex; with
/// `Svg_rendering_options::drop_hidden_triangles` (default) a triangle is written only if it is
/// the nearest one at the centre of some pixel or one of its vertices passes the visibility test
/// of the curves, which leaves the image unchanged up to sub-pixel slivers and halves the file for
/// a closed surface (a mesh of 2000 triangles: about 100 kB per view).

#include <CGAL_bof/config.h>
#include <CGAL_bof/Closed_curve_3.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/IO/internal/svg_utilities.h>
#include <CGAL_bof/IO/write_visualization.h>

#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIO
/// Options of `write_mesh_svg()`.
struct Svg_rendering_options
{
  /// Image width and height in pixels.
  int width = 640, height = 640;
  /** \var height
      Image height in pixels. */
  /// View direction (from the eye towards the shape); zero means the axis of least variance.
  Eigen::Vector3d view_direction = Eigen::Vector3d::Zero();
  /// Up direction; zero means the second principal axis.
  Eigen::Vector3d up_direction = Eigen::Vector3d::Zero();
  /// Base colour of the mesh when no vertex function is given (RGB in [0, 1]).
  Eigen::Vector3d mesh_color = Eigen::Vector3d(0.82, 0.82, 0.85);
  /// Width of the curve strokes in pixels.
  double curve_width = 1.6;
  /// Radius of the points in pixels.
  double point_radius = 5;
  /// Optional title drawn at the top.
  std::string title;
  /// Colour ramp over [−m, m], m = max |value|, instead of [min, max] (see the file documentation).
  bool symmetric_value_range = false;
  /// Omit the triangles hidden by others (see the file documentation).
  bool drop_hidden_triangles = true;
};

/// \ingroup PkgCGAL_bofIO
/// One view of `write_mesh_svg_panels()`: what is drawn on the shared mesh, as for
/// `write_mesh_svg()`.
struct Svg_mesh_panel
{
  /// Per-vertex values, by row of the vertex index map (empty: plain colour).
  std::vector<double> values;
  /// Curves drawn on the mesh (mesh coordinates, `Closed_curve_3::position()`), coloured by level.
  std::vector<Closed_curve_3> curves;
  /// Points drawn as dots.
  std::vector<Eigen::Vector3d> marks;
  /// Title of the panel (replaces `Svg_rendering_options::title`).
  std::string title;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// Writes the elements of one rendering (opt.width x opt.height) inside a group translated by
// (offset_x, offset_y); the caller writes the <svg> element around it. Without values, a triangle
// has its colour of face_colors if given (one per triangle), else opt.mesh_color.
CGAL_BOF_INLINE void render_mesh_svg(std::ostream& out, double offset_x, double offset_y, const std::vector<Eigen::Vector3d>& points,
                            const std::vector<std::array<std::size_t, 3>>& triangles, const std::vector<double>& values,
                            const std::vector<Closed_curve_3>& curves, const std::vector<Eigen::Vector3d>& marks,
                            const Svg_rendering_options& opt, const std::string& file,
                            const std::vector<Eigen::Vector3d>& face_colors = {});

// Rows of the vertex index map: points and triangles of a FaceGraph.
template <class TriangleMesh>
void mesh_arrays(const TriangleMesh& tm, std::vector<Eigen::Vector3d>& pts, std::vector<std::array<std::size_t, 3>>& tris)
{
  auto vpm = get_const_property_map(CGAL::vertex_point, tm);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, CGAL::parameters::default_values());
  pts.assign(vertices(tm).size(), Eigen::Vector3d::Zero());
  for(auto v : vertices(tm))
  {
    const auto& p = get(vpm, v);
    pts[get(vim, v)] = Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  tris.clear();
  for(auto f : faces(tm))
  {
    std::array<std::size_t, 3> t;
    int k = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      if(k < 3) t[static_cast<std::size_t>(k++)] = get(vim, source(h, tm));
    tris.push_back(t);
  }
}

} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofIO
/// Renders a mesh (given as `points` and `triangles`, for example from a FaceGraph with
/// `write_mesh_svg(file, tm, ...)` below) with optional per-vertex `values` (empty: plain
/// colour), `curves` (drawn in mesh coordinates with `Closed_curve_3::position()`, coloured by
/// level) and `marks` (points drawn as dots) to an SVG file.
/// \throws Invalid_input if the mesh is empty or the file cannot be written.
CGAL_BOF_INLINE void write_mesh_svg(const std::string& file, const std::vector<Eigen::Vector3d>& points,
                           const std::vector<std::array<std::size_t, 3>>& triangles, const std::vector<double>& values,
                           const std::vector<Closed_curve_3>& curves, const std::vector<Eigen::Vector3d>& marks,
                           const Svg_rendering_options& opt = Svg_rendering_options());

/// \ingroup PkgCGAL_bofIO
/// Renders several views of one mesh (`points`, `triangles`) side by side in one SVG file:
/// `columns` panels per row (0: all in one row), each `opt.width` × `opt.height` pixels, with the
/// same view frame, drawn as by `write_mesh_svg()` with the panel's values, curves, marks and title.
/// \throws Invalid_input if the mesh or `panels` is empty or the file cannot be written.
CGAL_BOF_INLINE void write_mesh_svg_panels(const std::string& file, const std::vector<Eigen::Vector3d>& points,
                                  const std::vector<std::array<std::size_t, 3>>& triangles,
                                  const std::vector<Svg_mesh_panel>& panels, std::size_t columns = 0,
                                  const Svg_rendering_options& opt = Svg_rendering_options());

/// \ingroup PkgCGAL_bofIO
/// Same as above for a FaceGraph `tm`; `values_by_row` holds the values by row of the vertex
/// index map (empty: plain colour), `marked_vertices` is a range of vertex descriptors drawn as dots.
template <class TriangleMesh, class VertexRange>
void write_mesh_svg(const std::string& file, const TriangleMesh& tm, const std::vector<double>& values_by_row,
                    const std::vector<Closed_curve_3>& curves, const VertexRange& marked_vertices,
                    const Svg_rendering_options& opt = Svg_rendering_options())
{
  std::vector<Eigen::Vector3d> pts;
  std::vector<std::array<std::size_t, 3>> tris;
  internal::mesh_arrays(tm, pts, tris);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, CGAL::parameters::default_values());
  std::vector<Eigen::Vector3d> marks;
  for(auto v : marked_vertices) marks.push_back(pts[get(vim, v)]);
  write_mesh_svg(file, pts, tris, values_by_row, curves, marks, opt);
}

/// \ingroup PkgCGAL_bofIO
/// Same as `write_mesh_svg_panels()` above for a FaceGraph `tm` (panel values by row of the
/// vertex index map).
template <class TriangleMesh>
void write_mesh_svg_panels(const std::string& file, const TriangleMesh& tm, const std::vector<Svg_mesh_panel>& panels,
                           std::size_t columns = 0, const Svg_rendering_options& opt = Svg_rendering_options())
{
  std::vector<Eigen::Vector3d> pts;
  std::vector<std::array<std::size_t, 3>> tris;
  internal::mesh_arrays(tm, pts, tris);
  write_mesh_svg_panels(file, pts, tris, panels, columns, opt);
}

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/IO/internal/write_mesh_svg_impl.h>
#endif

#endif // CGAL_BOF_IO_WRITE_MESH_SVG_H
