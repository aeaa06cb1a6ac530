// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_IO_INTERNAL_WRITE_HEATMAP_SVG_IMPL_H
#define CGAL_BOF_IO_INTERNAL_WRITE_HEATMAP_SVG_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/IO/write_heatmap_svg.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/IO/write_heatmap_svg.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE std::string heatmap_color(double t)
{
  if(!std::isfinite(t)) return "#999999";
  t = std::min(1.0, std::max(0.0, t));
  static const double stops[5][3] = {{1.0, 1.0, 1.0}, {0.78, 0.91, 0.71}, {0.25, 0.71, 0.77}, {0.13, 0.37, 0.66}, {0.03, 0.11, 0.35}};
  const double x = t * 4.0;
  const int i = std::min(3, static_cast<int>(x));
  const double f = x - i;
  double c[3];
  for(int k = 0; k < 3; ++k) c[k] = (1 - f) * stops[i][k] + f * stops[i + 1][k];
  return svg_hex_color(c[0], c[1], c[2]);
}

} // namespace internal

CGAL_BOF_INLINE void write_heatmaps_svg(const std::string& file, const std::vector<Svg_heatmap>& maps,
                               const Svg_heatmap_options& opt)
{
  using internal::fixed;
  if(maps.empty()) throw Invalid_input(file, "no heat map to draw");
  double hi = opt.max_value;
  if(!(hi > 0))
  {
    hi = 0;
    for(const Svg_heatmap& m : maps)
      for(Eigen::Index i = 0; i < m.values.size(); ++i)
        if(std::isfinite(m.values.data()[i])) hi = std::max(hi, m.values.data()[i]);
    if(!(hi > 0)) hi = 1;
  }
  const double cw = opt.cell_width, ch = opt.cell_height, gap = 28, left = opt.row_label.empty() ? 30 : 48;
  const double top = (opt.title.empty() ? 10 : 34) + 22, bar = 14;
  double x = left, height = 0;
  std::vector<double> x0;
  for(const Svg_heatmap& m : maps)
  {
    if(m.values.size() == 0) throw Invalid_input(file, "a heat map has no entry");
    x0.push_back(x);
    x += cw * double(m.values.cols()) + gap;
    height = std::max(height, ch * double(m.values.rows()));
  }
  const double bar_x = x, W = bar_x + bar + 60, H = top + height + (opt.column_label.empty() ? 26 : 44);

  std::ostringstream body;
  if(!opt.title.empty())
    body << "<text x=\"" << fixed(0.5 * W) << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">"
         << internal::xml_escape(opt.title) << "</text>\n";
  if(!opt.row_label.empty())
    body << "<text x=\"14\" y=\"" << fixed(top + 0.5 * height) << "\" text-anchor=\"middle\" transform=\"rotate(-90 14 "
         << fixed(top + 0.5 * height) << ")\">" << internal::xml_escape(opt.row_label) << "</text>\n";
  for(std::size_t k = 0; k < maps.size(); ++k)
  {
    const Eigen::MatrixXd& v = maps[k].values;
    const double mx = x0[k], mw = cw * double(v.cols()), mh = ch * double(v.rows());
    if(!maps[k].title.empty())
      body << "<text x=\"" << fixed(mx + 0.5 * mw) << "\" y=\"" << fixed(top - 8) << "\" text-anchor=\"middle\">"
           << internal::xml_escape(maps[k].title) << "</text>\n";
    body << "<g>\n";
    for(Eigen::Index r = 0; r < v.rows(); ++r)
      for(Eigen::Index c = 0; c < v.cols(); ++c)
      {
        const std::string colour = internal::heatmap_color(v(r, c) / hi);
        if(colour == "#ffffff") continue;
        body << "<path d=\"M" << fixed(mx + cw * double(c), 1) << ' ' << fixed(top + ch * double(r), 1) << 'h' << cw << 'v' << ch
             << 'h' << -cw << "z\" fill=\"" << colour << "\"/>\n";
      }
    body << "</g>\n<rect x=\"" << fixed(mx) << "\" y=\"" << fixed(top) << "\" width=\"" << fixed(mw) << "\" height=\"" << fixed(mh)
         << "\" fill=\"none\" stroke=\"#444444\" stroke-width=\"0.8\"/>\n<g font-size=\"9\" fill=\"#333333\">\n";
    if(opt.row_tick_step > 0)
      for(Eigen::Index r = 0; r < v.rows(); r += Eigen::Index(opt.row_tick_step))
        body << "<text x=\"" << fixed(mx - 3) << "\" y=\"" << fixed(top + ch * (double(r) + 0.5) + 3)
             << "\" text-anchor=\"end\">" << r + 1 << "</text>\n";
    if(opt.column_tick_step > 0)
      for(Eigen::Index c = 0; c < v.cols(); c += Eigen::Index(opt.column_tick_step))
        body << "<text x=\"" << fixed(mx + cw * (double(c) + 0.5)) << "\" y=\"" << fixed(top + mh + 11)
             << "\" text-anchor=\"middle\">" << c + 1 << "</text>\n";
    body << "</g>\n";
    if(!opt.column_label.empty())
      body << "<text x=\"" << fixed(mx + 0.5 * mw) << "\" y=\"" << fixed(top + mh + 28) << "\" text-anchor=\"middle\">"
           << internal::xml_escape(opt.column_label) << "</text>\n";
  }
  // colour bar: 40 steps from 0 (bottom) to hi (top)
  const int steps = 40;
  for(int i = 0; i < steps; ++i)
    body << "<rect x=\"" << fixed(bar_x) << "\" y=\"" << fixed(top + height * (1 - double(i + 1) / steps)) << "\" width=\"" << bar
         << "\" height=\"" << fixed(height / steps + 0.3) << "\" fill=\"" << internal::heatmap_color((i + 0.5) / steps) << "\"/>\n";
  body << "<rect x=\"" << fixed(bar_x) << "\" y=\"" << fixed(top) << "\" width=\"" << bar << "\" height=\"" << fixed(height)
       << "\" fill=\"none\" stroke=\"#444444\" stroke-width=\"0.8\"/>\n<g font-size=\"10\">\n";
  for(double t : {0.0, 0.5, 1.0})
  {
    std::ostringstream label;
    label << std::setprecision(3) << t * hi;
    body << "<text x=\"" << fixed(bar_x + bar + 4) << "\" y=\"" << fixed(top + height * (1 - t) + 3.5) << "\">" << label.str()
         << "</text>\n";
  }
  body << "</g>\n";
  if(!opt.value_label.empty())
    body << "<text x=\"" << fixed(bar_x + 0.5 * bar) << "\" y=\"" << fixed(top - 8) << "\" text-anchor=\"middle\" font-size=\"10\">"
         << internal::xml_escape(opt.value_label) << "</text>\n";

  internal::write_svg_document(file, W, H, 12, body.str(), "the heat maps");
}

} // namespace CGAL_bof

#endif // CGAL_BOF_IO_INTERNAL_WRITE_HEATMAP_SVG_IMPL_H
