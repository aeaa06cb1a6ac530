// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_IO_INTERNAL_WRITE_MESH_SVG_GRID_IMPL_H
#define CGAL_BOF_IO_INTERNAL_WRITE_MESH_SVG_GRID_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/IO/write_mesh_svg_grid.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/IO/write_mesh_svg_grid.h>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace CGAL_bof {

CGAL_BOF_INLINE void write_mesh_svg_grid(const std::string& file, const std::vector<Svg_grid_panel>& panels, std::size_t columns,
                                const std::string& title,
                                const Svg_rendering_options& opt)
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

#endif // CGAL_BOF_IO_INTERNAL_WRITE_MESH_SVG_GRID_IMPL_H
