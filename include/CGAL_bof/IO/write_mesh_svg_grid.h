// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_IO_WRITE_MESH_SVG_GRID_H
#define CGAL_BOF_IO_WRITE_MESH_SVG_GRID_H

/// \file write_mesh_svg_grid.h
/// A grid of different meshes in one SVG file, for retrieval figures (a query followed by the
/// models it retrieves, one query per row). Each mesh is rendered as by `write_mesh_svg()` (flat
/// Lambert shading, default view along its own axis of least variance, hidden triangles dropped
/// when `Svg_rendering_options::drop_hidden_triangles` is set), in its own view frame and scale:
/// the sizes of different panels are not comparable.
///
/// Layout: every cell is `opt.width` × `opt.height` pixels, `columns` cells per row (0: all in one
/// row); the panels fill the cells row by row. The text lines of a panel (12 px sans-serif, 15 px
/// per line) are drawn at the bottom of its cell and the mesh fills the rest; an optional title
/// takes a band of 30 px above the grid. A panel with no mesh (empty `points`) shows its text only,
/// so that rows of different lengths can be padded with empty panels.
///
/// Size: about 80 bytes per drawn triangle (coordinates to 0.1 pixel); simplify large meshes
/// before rendering them when the file must stay small.

#include <CGAL_bof/config.h>
#include <CGAL_bof/IO/write_mesh_svg.h>

#include <optional>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIO
/// One cell of `write_mesh_svg_grid()`.
struct Svg_grid_panel
{
  /// Vertex positions of the mesh (empty: no mesh in this cell).
  std::vector<Eigen::Vector3d> points;
  /// Triangles, as rows of `points`.
  std::vector<std::array<std::size_t, 3>> triangles;
  /// Text lines drawn under the mesh.
  std::vector<std::string> labels;
  /// Colour of the text (an SVG colour).
  std::string label_color = "#000000";
  /// Colour of the mesh (RGB in [0, 1]); none: `Svg_rendering_options::mesh_color`.
  std::optional<Eigen::Vector3d> mesh_color;
  /// Colour of each triangle (RGB in [0, 1], one per triangle), to highlight faces; empty: the
  /// mesh colour for all.
  std::vector<Eigen::Vector3d> face_colors;
  /// Points drawn as dots (dimmed where hidden), as the marks of `write_mesh_svg()`.
  std::vector<Eigen::Vector3d> marks;
  /// View and up directions of this cell; none: those of the options (by default the principal
  /// axes of the panel's points), for example to show two meshes in one frame.
  std::optional<Eigen::Vector3d> view_direction, up_direction;
  /** \var up_direction
      Up direction of this cell; none: that of the options. */
  /// Draw a frame around the cell.
  bool framed = false;
};

/// \ingroup PkgCGAL_bofIO
/// Writes `panels` as a grid of cells (see the file documentation) to the SVG file `file`, with
/// `title` (if not empty) above the grid. Of `opt`, the cell size, view and up directions, mesh
/// colour, point radius and `drop_hidden_triangles` are used; no vertex values or curves are drawn.
/// \throws Invalid_input if `panels` is empty, a panel's triangles refer to no point, its face
/// colours are not one per triangle, or the file cannot be written.
CGAL_BOF_INLINE void write_mesh_svg_grid(const std::string& file, const std::vector<Svg_grid_panel>& panels, std::size_t columns = 0,
                                const std::string& title = std::string(),
                                const Svg_rendering_options& opt = Svg_rendering_options());

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/IO/internal/write_mesh_svg_grid_impl.h>
#endif

#endif // CGAL_BOF_IO_WRITE_MESH_SVG_GRID_H
