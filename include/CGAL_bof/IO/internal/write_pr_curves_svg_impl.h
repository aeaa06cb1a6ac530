// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_IO_INTERNAL_WRITE_PR_CURVES_SVG_IMPL_H
#define CGAL_BOF_IO_INTERNAL_WRITE_PR_CURVES_SVG_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/IO/write_pr_curves_svg.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/IO/write_pr_curves_svg.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE std::string csv_field(const std::string& s)
{
  if(s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for(char c : s)
  {
    if(c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

CGAL_BOF_INLINE bool pr_level_is_plotted(const Precision_recall_curve& c, std::size_t i)
{
  const bool defined = c.number_of_queries.size() != c.recall.size() || c.number_of_queries[i] > 0;
  return defined && i < c.precision.size();
}

CGAL_BOF_INLINE std::string shortest(double v)
{
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, r.ptr);
}

} // namespace internal

CGAL_BOF_INLINE void write_pr_curves_svg(std::ostream& out, const Named_precision_recall_curves& curves,
                                const std::string& title)
{
  using internal::fixed;
  // A colour-blind-friendly qualitative palette (Okabe & Ito), then more distinct colours.
  static const char* palette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00",
                                  "#56B4E9", "#000000", "#F0E442", "#882255", "#44AA99"};
  const std::size_t n_palette = sizeof(palette) / sizeof(palette[0]);
  const double W = 720, H = 540, left = 80, right = 30, top = 60, bottom = 70;
  const double pw = W - left - right, ph = H - top - bottom;
  auto X = [&](double r) { return left + pw * std::min(1.0, std::max(0.0, r)); };
  auto Y = [&](double p) { return top + ph * (1.0 - std::min(1.0, std::max(0.0, p))); };
  // Marker of method m at (x, y): circle, square, diamond, triangle in turn (filled by the group's colour).
  auto marker = [&](std::size_t m, double x, double y) {
    switch(m % 4)
    {
      case 0: out << "<circle cx=\"" << fixed(x) << "\" cy=\"" << fixed(y) << "\" r=\"3.5\"/>\n"; break;
      case 1:
        out << "<rect x=\"" << fixed(x - 3.2) << "\" y=\"" << fixed(y - 3.2) << "\" width=\"6.4\" height=\"6.4\"/>\n";
        break;
      case 2:
        out << "<polygon points=\"" << fixed(x) << ',' << fixed(y - 4.5) << ' ' << fixed(x + 4.5) << ',' << fixed(y) << ' '
            << fixed(x) << ',' << fixed(y + 4.5) << ' ' << fixed(x - 4.5) << ',' << fixed(y) << "\"/>\n";
        break;
      default:
        out << "<polygon points=\"" << fixed(x) << ',' << fixed(y - 4.5) << ' ' << fixed(x + 4.2) << ',' << fixed(y + 3.2)
            << ' ' << fixed(x - 4.2) << ',' << fixed(y + 3.2) << "\"/>\n";
    }
  };

  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << ' '
      << H << "\" font-family=\"Helvetica, Arial, sans-serif\">\n"
      << "<rect x=\"0\" y=\"0\" width=\"" << W << "\" height=\"" << H << "\" fill=\"white\"/>\n"
      << "<text x=\"" << left + pw / 2 << "\" y=\"" << top / 2 + 6
      << "\" text-anchor=\"middle\" font-size=\"18\" font-weight=\"bold\">" << internal::xml_escape(title) << "</text>\n";

  // grid, ticks and tick labels
  out << "<g stroke=\"#dddddd\" stroke-width=\"1\">\n";
  for(int i = 1; i < 10; ++i)
  {
    const double v = i / 10.0;
    out << "<line x1=\"" << fixed(X(v)) << "\" y1=\"" << fixed(Y(0)) << "\" x2=\"" << fixed(X(v)) << "\" y2=\"" << fixed(Y(1))
        << "\"/>\n"
        << "<line x1=\"" << fixed(X(0)) << "\" y1=\"" << fixed(Y(v)) << "\" x2=\"" << fixed(X(1)) << "\" y2=\"" << fixed(Y(v))
        << "\"/>\n";
  }
  out << "</g>\n<g stroke=\"black\" stroke-width=\"1\">\n";
  for(int i = 0; i <= 10; ++i)
  {
    const double v = i / 10.0;
    out << "<line x1=\"" << fixed(X(v)) << "\" y1=\"" << fixed(Y(0)) << "\" x2=\"" << fixed(X(v)) << "\" y2=\""
        << fixed(Y(0) + 6) << "\"/>\n"
        << "<line x1=\"" << fixed(X(0) - 6) << "\" y1=\"" << fixed(Y(v)) << "\" x2=\"" << fixed(X(0)) << "\" y2=\""
        << fixed(Y(v)) << "\"/>\n";
  }
  out << "</g>\n<g font-size=\"12\" fill=\"black\">\n";
  for(int i = 0; i <= 10; ++i)
  {
    const double v = i / 10.0;
    out << "<text x=\"" << fixed(X(v)) << "\" y=\"" << fixed(Y(0) + 20) << "\" text-anchor=\"middle\">" << fixed(v, 1)
        << "</text>\n"
        << "<text x=\"" << fixed(X(0) - 10) << "\" y=\"" << fixed(Y(v) + 4) << "\" text-anchor=\"end\">" << fixed(v, 1)
        << "</text>\n";
  }
  out << "</g>\n";
  // axes (the plot frame) and axis labels
  out << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph
      << "\" fill=\"none\" stroke=\"black\" stroke-width=\"1.5\"/>\n"
      << "<text x=\"" << left + pw / 2 << "\" y=\"" << H - 20 << "\" text-anchor=\"middle\" font-size=\"15\">Recall</text>\n"
      << "<text x=\"22\" y=\"" << top + ph / 2 << "\" text-anchor=\"middle\" font-size=\"15\" transform=\"rotate(-90 22 "
      << top + ph / 2 << ")\">Precision</text>\n";

  // curves
  std::vector<std::vector<std::pair<double, double>>> plotted; // SVG coordinates of each curve
  for(std::size_t m = 0; m < curves.size(); ++m)
  {
    const Precision_recall_curve& c = curves[m].second;
    const char* colour = palette[m % n_palette];
    std::vector<std::pair<double, double>> xy;
    for(std::size_t i = 0; i < c.recall.size(); ++i)
      if(internal::pr_level_is_plotted(c, i)) xy.emplace_back(X(c.recall[i]), Y(c.precision[i]));
    out << "<g fill=\"" << colour << "\" stroke=\"" << colour << "\">\n<title>" << internal::xml_escape(curves[m].first)
        << "</title>\n";
    if(xy.size() > 1)
    {
      out << "<polyline fill=\"none\" stroke-width=\"2\" points=\"";
      for(std::size_t i = 0; i < xy.size(); ++i) out << (i ? " " : "") << fixed(xy[i].first) << ',' << fixed(xy[i].second);
      out << "\"/>\n";
    }
    for(const auto& p : xy) marker(m, p.first, p.second);
    out << "</g>\n";
    plotted.push_back(xy);
  }

  // legend: in the corner of the plot area that the curves cross least (lower left first)
  if(!curves.empty())
  {
    std::size_t longest = 0;
    for(const auto& c : curves) longest = std::max(longest, c.first.size());
    const double row = 20, lw = 48 + 7.5 * static_cast<double>(longest), lh = 10 + row * static_cast<double>(curves.size());
    const double corners[4][2] = {{left + 12, top + ph - 12 - lh},
                                  {left + pw - 12 - lw, top + ph - 12 - lh},
                                  {left + pw - 12 - lw, top + 12},
                                  {left + 12, top + 12}};
    std::size_t best = 0, best_count = static_cast<std::size_t>(-1);
    for(std::size_t k = 0; k < 4; ++k)
    {
      std::size_t count = 0;
      for(const auto& xy : plotted)
        for(std::size_t i = 0; i + 1 < xy.size(); ++i)
          for(int t = 0; t <= 10; ++t) // samples of each segment
          {
            const double x = xy[i].first + (xy[i + 1].first - xy[i].first) * t / 10.0;
            const double y = xy[i].second + (xy[i + 1].second - xy[i].second) * t / 10.0;
            if(x >= corners[k][0] && x <= corners[k][0] + lw && y >= corners[k][1] && y <= corners[k][1] + lh) ++count;
          }
      if(count < best_count)
      {
        best = k;
        best_count = count;
      }
    }
    const double lx = corners[best][0], ly = corners[best][1];
    out << "<g font-size=\"13\">\n<rect x=\"" << fixed(lx) << "\" y=\"" << fixed(ly) << "\" width=\"" << fixed(lw)
        << "\" height=\"" << fixed(lh) << "\" fill=\"white\" fill-opacity=\"0.9\" stroke=\"#888888\"/>\n";
    for(std::size_t m = 0; m < curves.size(); ++m)
    {
      const char* colour = palette[m % n_palette];
      const double y = ly + 5 + row * (static_cast<double>(m) + 0.5);
      out << "<line x1=\"" << fixed(lx + 8) << "\" y1=\"" << fixed(y) << "\" x2=\"" << fixed(lx + 36) << "\" y2=\"" << fixed(y)
          << "\" stroke=\"" << colour << "\" stroke-width=\"2\"/>\n"
          << "<g fill=\"" << colour << "\" stroke=\"" << colour << "\">\n";
      marker(m, lx + 22, y);
      out << "</g>\n<text x=\"" << fixed(lx + 42) << "\" y=\"" << fixed(y + 4.5) << "\">" << internal::xml_escape(curves[m].first)
          << "</text>\n";
    }
    out << "</g>\n";
  }
  out << "</svg>\n";
}

CGAL_BOF_INLINE void write_pr_curves_svg(const std::string& file, const Named_precision_recall_curves& curves,
                                const std::string& title)
{
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if(!out) throw Invalid_input(file, "cannot open the file for writing");
  write_pr_curves_svg(out, curves, title);
  out.flush();
  if(!out) throw Invalid_input(file, "writing the precision-recall plot failed");
}

CGAL_BOF_INLINE void write_pr_curves_csv(std::ostream& out, const Named_precision_recall_curves& curves)
{
  out << "method,recall,precision\n";
  for(const auto& c : curves)
    for(std::size_t i = 0; i < c.second.recall.size(); ++i)
    {
      if(!internal::pr_level_is_plotted(c.second, i)) continue;
      out << internal::csv_field(c.first) << ',' << internal::shortest(c.second.recall[i]) << ','
          << internal::shortest(c.second.precision[i]) << '\n';
    }
}

CGAL_BOF_INLINE void write_pr_curves_csv(const std::string& file, const Named_precision_recall_curves& curves)
{
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if(!out) throw Invalid_input(file, "cannot open the file for writing");
  write_pr_curves_csv(out, curves);
  out.flush();
  if(!out) throw Invalid_input(file, "writing the precision-recall table failed");
}

} // namespace CGAL_bof

#endif // CGAL_BOF_IO_INTERNAL_WRITE_PR_CURVES_SVG_IMPL_H
