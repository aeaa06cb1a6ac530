// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_IO_INTERNAL_SVG_UTILITIES_IMPL_H
#define CGAL_BOF_IO_INTERNAL_SVG_UTILITIES_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/IO/internal/svg_utilities.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/IO/internal/svg_utilities.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE std::string xml_escape(const std::string& s)
{
  std::string out;
  for(char c : s)
  {
    switch(c)
    {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

CGAL_BOF_INLINE std::string svg_hex_color(double r, double g, double b)
{
  static const char digits[] = "0123456789abcdef";
  std::string s = "#";
  for(double x : {r, g, b})
  {
    const int v = int(std::lround(255 * std::min(1.0, std::max(0.0, std::isfinite(x) ? x : 0.0))));
    s += digits[v / 16];
    s += digits[v % 16];
  }
  return s;
}

CGAL_BOF_INLINE std::string fixed(double v, int digits)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

CGAL_BOF_INLINE void write_svg_document(const std::string& file, double width, double height, int font_size, const std::string& body,
                               const std::string& what)
{
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if(!out) throw Invalid_input(file, "cannot open the file for writing");
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fixed(width, 0) << "\" height=\"" << fixed(height, 0)
      << "\" viewBox=\"0 0 " << fixed(width, 0) << ' ' << fixed(height, 0) << "\" font-family=\"sans-serif\" font-size=\""
      << font_size << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << body << "</svg>\n";
  out.flush();
  if(!out) throw Invalid_input(file, "writing " + what + " failed");
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_IO_INTERNAL_SVG_UTILITIES_IMPL_H
