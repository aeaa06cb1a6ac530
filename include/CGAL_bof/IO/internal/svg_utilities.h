// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_IO_INTERNAL_SVG_UTILITIES_H
#define CGAL_BOF_IO_INTERNAL_SVG_UTILITIES_H

// Shared by the SVG writers of IO/: text escaping, colours and numbers. Colour channels are in
// [0, 1] (clamped) and written as 8-bit hex triplets.

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

namespace CGAL_bof {
namespace internal {

inline std::string xml_escape(const std::string& s)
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

inline std::string svg_hex_color(double r, double g, double b)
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

// A number with `digits` digits after the decimal point (SVG coordinates, tick labels).
inline std::string fixed(double v, int digits = 2)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_IO_INTERNAL_SVG_UTILITIES_H
