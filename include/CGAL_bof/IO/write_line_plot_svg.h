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

#include <CGAL_bof/config.h>
#include <CGAL_bof/IO/internal/svg_utilities.h>
#include <CGAL_bof/exceptions.h>

#include <Eigen/Core>

#include <cstddef>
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
CGAL_BOF_INLINE double nice_tick_step(double lo, double hi, int count = 6);

CGAL_BOF_INLINE std::string tick_label(double v, double step);

} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofIO
/// Writes `series` as a line plot to the SVG file `file` (see the file documentation).
/// \throws Invalid_input if no series has a finite point, a series has `x` and `y` of different
/// sizes, or the file cannot be written
CGAL_BOF_INLINE void write_line_plot_svg(const std::string& file, const std::vector<Svg_line_series>& series,
                                const Svg_line_plot_options& opt = Svg_line_plot_options());

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/IO/internal/write_line_plot_svg_impl.h>
#endif

#endif // CGAL_BOF_IO_WRITE_LINE_PLOT_SVG_H
