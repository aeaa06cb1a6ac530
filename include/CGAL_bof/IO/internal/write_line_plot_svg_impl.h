// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_IO_INTERNAL_WRITE_LINE_PLOT_SVG_IMPL_H
#define CGAL_BOF_IO_INTERNAL_WRITE_LINE_PLOT_SVG_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/IO/write_line_plot_svg.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/IO/write_line_plot_svg.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE double nice_tick_step(double lo, double hi, int count)
{
  const double raw = (hi - lo) / count;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / p;
  return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * p;
}

CGAL_BOF_INLINE std::string tick_label(double v, double step)
{
  std::ostringstream s;
  const int digits = step >= 1 ? 0 : int(std::ceil(-std::log10(step) - 1e-9));
  s << std::fixed << std::setprecision(digits) << (std::abs(v) < 1e-12 * step ? 0.0 : v);
  return s.str();
}

} // namespace internal

CGAL_BOF_INLINE void write_line_plot_svg(const std::string& file, const std::vector<Svg_line_series>& series,
                                const Svg_line_plot_options& opt)
{
  using internal::fixed;
  double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
  for(const Svg_line_series& s : series)
  {
    if(s.x.size() != s.y.size()) throw Invalid_input(file, "a series has x and y of different sizes");
    for(std::size_t i = 0; i < s.x.size(); ++i)
      if(std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
      {
        xlo = std::min(xlo, s.x[i]), xhi = std::max(xhi, s.x[i]);
        ylo = std::min(ylo, s.y[i]), yhi = std::max(yhi, s.y[i]);
      }
  }
  if(xlo > xhi) throw Invalid_input(file, "no finite point to plot");
  if(opt.y_from_zero && ylo > 0) ylo = 0;
  if(!(xhi > xlo)) xhi = xlo + 1;
  if(!(yhi > ylo)) yhi = ylo + 1;
  const double xs = internal::nice_tick_step(xlo, xhi), ys = internal::nice_tick_step(ylo, yhi);
  ylo = ys * std::floor(ylo / ys), yhi = ys * std::ceil(yhi / ys);
  const double x_first_tick = xs * std::ceil(xlo / xs - 1e-9);

  const double W = opt.width, H = opt.height, left = 70, right = 20, top = opt.title.empty() ? 20 : 44, bottom = 56;
  const double pw = W - left - right, ph = H - top - bottom;
  auto X = [&](double v) { return left + pw * (v - xlo) / (xhi - xlo); };
  auto Y = [&](double v) { return top + ph * (1 - (v - ylo) / (yhi - ylo)); };

  std::ostringstream body;
  if(!opt.title.empty())
    body << "<text x=\"" << fixed(left + 0.5 * pw) << "\" y=\"26\" text-anchor=\"middle\" font-size=\"15\">"
         << internal::xml_escape(opt.title) << "</text>\n";
  body << "<g stroke=\"#dddddd\">\n";
  for(double v = x_first_tick; v <= xhi + 1e-9 * xs; v += xs)
    body << "<line x1=\"" << fixed(X(v)) << "\" y1=\"" << fixed(top) << "\" x2=\"" << fixed(X(v)) << "\" y2=\"" << fixed(top + ph) << "\"/>\n";
  for(double v = ylo; v <= yhi + 1e-9 * ys; v += ys)
    body << "<line x1=\"" << fixed(left) << "\" y1=\"" << fixed(Y(v)) << "\" x2=\"" << fixed(left + pw) << "\" y2=\"" << fixed(Y(v)) << "\"/>\n";
  body << "</g>\n<g font-size=\"11\">\n";
  for(double v = x_first_tick; v <= xhi + 1e-9 * xs; v += xs)
    body << "<text x=\"" << fixed(X(v)) << "\" y=\"" << fixed(top + ph + 16) << "\" text-anchor=\"middle\">"
         << internal::tick_label(v, xs) << "</text>\n";
  for(double v = ylo; v <= yhi + 1e-9 * ys; v += ys)
    body << "<text x=\"" << fixed(left - 6) << "\" y=\"" << fixed(Y(v) + 4) << "\" text-anchor=\"end\">"
         << internal::tick_label(v, ys) << "</text>\n";
  body << "</g>\n<rect x=\"" << fixed(left) << "\" y=\"" << fixed(top) << "\" width=\"" << fixed(pw) << "\" height=\"" << fixed(ph)
       << "\" fill=\"none\" stroke=\"black\"/>\n"
       << "<text x=\"" << fixed(left + 0.5 * pw) << "\" y=\"" << fixed(H - 14) << "\" text-anchor=\"middle\">"
       << internal::xml_escape(opt.x_label) << "</text>\n"
       << "<text x=\"18\" y=\"" << fixed(top + 0.5 * ph) << "\" text-anchor=\"middle\" transform=\"rotate(-90 18 "
       << fixed(top + 0.5 * ph) << ")\">" << internal::xml_escape(opt.y_label) << "</text>\n";

  body << "<g fill=\"none\" stroke-linejoin=\"round\">\n";
  std::vector<std::string> labels;
  std::vector<std::string> colours;
  for(const Svg_line_series& s : series)
  {
    const std::string colour = internal::svg_hex_color(s.color[0], s.color[1], s.color[2]);
    if(!s.label.empty() && std::find(labels.begin(), labels.end(), s.label) == labels.end())
    {
      labels.push_back(s.label);
      colours.push_back(colour);
    }
    std::string points;
    auto flush = [&]() {
      if(!points.empty())
        body << "<polyline stroke=\"" << colour << "\" stroke-width=\"" << s.width << "\" points=\"" << points << "\"/>\n";
      points.clear();
    };
    for(std::size_t i = 0; i < s.x.size(); ++i)
    {
      if(!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) { flush(); continue; }
      points += (points.empty() ? "" : " ") + fixed(X(s.x[i]), 1) + ',' + fixed(Y(s.y[i]), 1);
    }
    flush();
  }
  body << "</g>\n";
  if(!labels.empty())
  {
    std::size_t longest = 0;
    for(const auto& l : labels) longest = std::max(longest, l.size());
    const double row = 18, lx = left + 10, ly = top + 10, lw = 44 + 6.5 * double(longest), lh = 8 + row * double(labels.size());
    body << "<rect x=\"" << fixed(lx) << "\" y=\"" << fixed(ly) << "\" width=\"" << fixed(lw) << "\" height=\"" << fixed(lh)
         << "\" fill=\"white\" fill-opacity=\"0.9\" stroke=\"#888888\"/>\n";
    for(std::size_t k = 0; k < labels.size(); ++k)
    {
      const double y = ly + 4 + row * (double(k) + 0.5);
      body << "<line x1=\"" << fixed(lx + 8) << "\" y1=\"" << fixed(y) << "\" x2=\"" << fixed(lx + 32) << "\" y2=\"" << fixed(y)
           << "\" stroke=\"" << colours[k] << "\" stroke-width=\"2\"/>\n<text x=\"" << fixed(lx + 38) << "\" y=\"" << fixed(y + 4)
           << "\">" << internal::xml_escape(labels[k]) << "</text>\n";
    }
  }

  internal::write_svg_document(file, opt.width, opt.height, 13, body.str(), "the line plot");
}

} // namespace CGAL_bof

#endif // CGAL_BOF_IO_INTERNAL_WRITE_LINE_PLOT_SVG_IMPL_H
