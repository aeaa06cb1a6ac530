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
inline void write_mesh_svg_grid(const std::string& file, const std::vector<Svg_grid_panel>& panels, std::size_t columns = 0,
                                const std::string& title = std::string(),
                                const Svg_rendering_options& opt = Svg_rendering_options())
{
  if(panels.empty()) throw Invalid_input(file, "no panel to render");
  const std::size_t cols = columns == 0 ? panels.size() : std::min(columns, panels.size());
  const std::size_t rows = (panels.size() + cols - 1) / cols;
  const double line = 15, band = title.empty() ? 0 : 30;
  std::ostringstream body;
  for(std::size_t i = 0; i < panels.size(); ++i)
  {
    const Svg_grid_panel& p = panels[i];
    const double x = double((i % cols) * std::size_t(opt.width)), y = band + double((i / cols) * std::size_t(opt.height));
    const double text_height = line * double(p.labels.size()) + (p.labels.empty() ? 0 : 6);
    if(p.framed)
      body << "<rect x=\"" << x + 1 << "\" y=\"" << y + 1 << "\" width=\"" << opt.width - 2 << "\" height=\"" << opt.height - 2
           << "\" fill=\"none\" stroke=\"#888888\"/>\n";
    if(!p.points.empty())
    {
      for(const auto& t : p.triangles)
        for(std::size_t v : t)
          if(v >= p.points.size()) throw Invalid_input(file, "panel " + std::to_string(i) + ": a triangle refers to no point");
      Svg_rendering_options o = opt;
      o.title.clear();
      o.height = std::max(1, int(opt.height - text_height));
      if(p.mesh_color) o.mesh_color = *p.mesh_color;
      if(p.view_direction) o.view_direction = *p.view_direction;
      if(p.up_direction) o.up_direction = *p.up_direction;
      internal::render_mesh_svg(body, x, y, p.points, p.triangles, {}, {}, p.marks, o, file, p.face_colors);
    }
    for(std::size_t k = 0; k < p.labels.size(); ++k)
      body << "<text x=\"" << x + 0.5 * opt.width << "\" y=\"" << y + opt.height - text_height + line * double(k + 1)
           << "\" text-anchor=\"middle\" fill=\"" << internal::xml_escape(p.label_color) << "\">"
           << internal::xml_escape(p.labels[k]) << "</text>\n";
  }
  const std::size_t W = cols * std::size_t(opt.width);
  const double H = band + double(rows * std::size_t(opt.height));
  std::ofstream out(file);
  if(!out) throw Invalid_input(file, "cannot open the file for writing");
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << ' ' << H
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if(!title.empty())
    out << "<text x=\"" << 0.5 * double(W) << "\" y=\"20\" text-anchor=\"middle\" font-size=\"15\">" << internal::xml_escape(title)
        << "</text>\n";
  out << body.str() << "</svg>\n";
  if(!out) throw Invalid_input(file, "writing failed");
}

} // namespace CGAL_bof

#endif // CGAL_BOF_IO_WRITE_MESH_SVG_GRID_H
