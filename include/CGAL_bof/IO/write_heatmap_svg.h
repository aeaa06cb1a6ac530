// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_IO_WRITE_HEATMAP_SVG_H
#define CGAL_BOF_IO_WRITE_HEATMAP_SVG_H

/// \file write_heatmap_svg.h
/// Matrices drawn as heat maps side by side in one self-contained SVG file, for figures of
/// histograms with two indices (a bag of features of K keyshapes × B level bands). No dependency.
///
/// - **Cells.** Entry (r, c) of a matrix is the cell of row r (from the top) and column c (from the
///   left), `Svg_heatmap_options::cell_width` × `cell_height` pixels.
/// - **Colours.** One sequential scale for all the maps, from white (0) through green and blue to
///   dark blue (`max_value`, by default the largest entry of all the maps), so that the maps
///   compare; entries below 0 get the colour of 0, entries above `max_value` that of `max_value`,
///   non-finite entries are grey. A colour bar at the right gives the scale.
/// - **Axes.** Every `row_tick_step`-th row and `column_tick_step`-th column is labelled by its
///   index counted from 1; the axis titles are `row_label` (left of the first map) and
///   `column_label` (under every map).
/// - **Size.** A cell is one short `<path>` (about 40 bytes); white cells are not written.

#include <CGAL_bof/config.h>
#include <CGAL_bof/IO/internal/svg_utilities.h>
#include <CGAL_bof/exceptions.h>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIO
/// One map of `write_heatmaps_svg()`.
struct Svg_heatmap
{
  /// Title drawn above the map (may be empty).
  std::string title;
  /// The entries: rows from the top, columns from the left.
  Eigen::MatrixXd values;
};

/// \ingroup PkgCGAL_bofIO
/// Options of `write_heatmaps_svg()`.
struct Svg_heatmap_options
{
  /// Width of a cell in pixels.
  double cell_width = 8;
  /// Height of a cell in pixels.
  double cell_height = 8;
  /// Title of the rows, drawn vertically left of the first map (may be empty).
  std::string row_label;
  /// Title of the columns, drawn under every map (may be empty).
  std::string column_label;
  /// Label every n-th row (1-based: rows 1, 1 + n, ...; 0: no label).
  std::size_t row_tick_step = 5;
  /// Label every n-th column (1-based; 0: no label).
  std::size_t column_tick_step = 8;
  /// Title of the figure, above the maps (may be empty).
  std::string title;
  /// Caption of the colour bar (may be empty).
  std::string value_label;
  /// Top of the colour scale; 0 or less: the largest finite entry of all the maps.
  double max_value = 0;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// White (0) → light green → blue → dark blue (1).
CGAL_BOF_INLINE std::string heatmap_color(double t);

} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofIO
/// Writes `maps` side by side, on one colour scale, to the SVG file `file` (see the file
/// documentation).
/// \throws Invalid_input if `maps` is empty, a map has no entry, or the file cannot be written
CGAL_BOF_INLINE void write_heatmaps_svg(const std::string& file, const std::vector<Svg_heatmap>& maps,
                               const Svg_heatmap_options& opt = Svg_heatmap_options());

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/IO/internal/write_heatmap_svg_impl.h>
#endif

#endif // CGAL_BOF_IO_WRITE_HEATMAP_SVG_H
