// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_IO_INTERNAL_WRITE_VISUALIZATION_IMPL_H
#define CGAL_BOF_IO_INTERNAL_WRITE_VISUALIZATION_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/IO/write_visualization.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/IO/write_visualization.h>

#include <algorithm>
#include <cmath>

namespace CGAL_bof {

CGAL_BOF_INLINE std::array<unsigned char, 3> ramp_color(double t)
{
  t = std::min(1.0, std::max(0.0, std::isfinite(t) ? t : 0.0));
  static const double stops[5][3] = {{0.19, 0.27, 0.67}, {0.25, 0.68, 0.85}, {0.55, 0.85, 0.55}, {0.99, 0.80, 0.25}, {0.84, 0.19, 0.15}};
  const double x = t * 4.0;
  const int i = std::min(3, static_cast<int>(x));
  const double f = x - i;
  std::array<unsigned char, 3> c;
  for(int k = 0; k < 3; ++k)
    c[static_cast<std::size_t>(k)] = static_cast<unsigned char>(std::lround(255.0 * ((1 - f) * stops[i][k] + f * stops[i + 1][k])));
  return c;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_IO_INTERNAL_WRITE_VISUALIZATION_IMPL_H
