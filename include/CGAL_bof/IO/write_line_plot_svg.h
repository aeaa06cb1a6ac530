// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_IO_WRITE_LINE_PLOT_SVG_H
#define CGAL_BOF_IO_WRITE_LINE_PLOT_SVG_H

/// \file write_line_plot_svg.h
/// Several series y(x) drawn as polylines in one self-contained SVG plot, for figures of
/// descriptors (a ShapeDNA spectrum: the i-th normalised eigenvalue against i). No dependency.
///
/// - **Axes.** The horizontal axis spans the range of the abscissae of the finite points of all the
///   series, the vertical one that of their ordinates (from 0 when every y is positive,
///   `Svg_line_plot_options::y_from_zero`) rounded outwards to a tick; ticks are "nice" (1, 2 or 5
///   times a power of 10, about 6 per axis), with grid lines and the axis titles `x_label` and
///   `y_label`.
/// - **Series.** A series is drawn in its own colour and width; a point with a non-finite
///   coordinate breaks its polyline. Several series may share a legend label (the models of a
///   class): the legend, in the upper left corner of the plot, shows every distinct non-empty
///   label once, with the colour of the first series that has it.

#include <CGAL_bof/IO/internal/svg_utilities.h>
#include <CGAL_bof/exceptions.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIO
/// One series of `write_line_plot_svg()`.
struct Svg_line_series
{
  /// Abscissae and ordinates, of the same size.
  std::vector<double> x, y;
  /** \var y
      Ordinates, one per abscissa. */
  /// Legend label (series with the same label share one legend entry; empty: not in the legend).
  std::string label;
  /// Stroke colour (RGB in [0, 1]).
  Eigen::Vector3d color = Eigen::Vector3d(0.0, 0.45, 0.70);
  /// Stroke width in pixels.
  double width = 1.5;
};

/// \ingroup PkgCGAL_bofIO
/// Options of `write_line_plot_svg()`.
struct Svg_line_plot_options
{
  /// Image width in pixels.
  int width = 640;
  /// Image height in pixels.
  int height = 420;
  /// Title above the plot (may be empty).
  std::string title;
  /// Title of the horizontal axis.
  std::string x_label;
  /// Title of the vertical axis.
  std::string y_label;
  /// Start the vertical axis at 0 when every ordinate is positive.
  bool y_from_zero = true;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// Tick spacing of about `count` ticks over [lo, hi]: 1, 2 or 5 times a power of 10.
inline double nice_tick_step(double lo, double hi, int count = 6)
{
  const double raw = (hi - lo) / count;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / p;
  return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * p;
}

inline std::string tick_label(double v, double step)
{
  std::ostringstream s;
  const int digits = step >= 1 ? 0 : int(std::ceil(-std::log10(step) - 1e-9));
  s << std::fixed << std::setprecision(digits) << (std::abs(v) < 1e-12 * step ? 0.0 : v);
  return s.str();
}

} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofIO
/// Writes `series` as a line plot to the SVG file `file` (see the file documentation).
/// \throws Invalid_input if no series has a finite point, a series has `x` and `y` of different
/// sizes, or the file cannot be written
inline void write_line_plot_svg(const std::string& file, const std::vector<Svg_line_series>& series,
                                const Svg_line_plot_options& opt = Svg_line_plot_options())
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

#endif // CGAL_BOF_IO_WRITE_LINE_PLOT_SVG_H
