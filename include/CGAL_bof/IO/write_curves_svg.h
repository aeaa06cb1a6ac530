// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_IO_WRITE_CURVES_SVG_H
#define CGAL_BOF_IO_WRITE_CURVES_SVG_H

/// \file write_curves_svg.h
/// Figures of closed curves of R³ without their mesh (an aligned pair, the keyshapes of a
/// vocabulary) as a self-contained SVG file: panels side by side, each an orthographic projection
/// of a few closed polygons. No dependency.
///
/// - **Curves.** A curve is a 3 × T matrix of samples (a `Closed_curve_3::samples()`, an
///   `Srv_matrix` of points); the closing edge from the last sample back to the first is implicit,
///   as everywhere in the library. Its first sample can be marked by a dot (the start point, which
///   the elastic alignment chooses); the orientation is the order of the samples.
/// - **Links.** A panel may join sample j of each of its curves to sample j of the next one by a
///   thin grey segment, for the indices j it lists: with the curves of an alignment (the target,
///   and the moving curve resampled at the parameters matched to the target's samples) these are
///   the point correspondences.
/// - **View.** The projection looks along the axis of least variance of the samples (principal
///   component analysis) with the second principal axis vertical, unless
///   `Svg_curves_options::view_direction` is given; with `same_view` (default) one frame is
///   computed from the samples of all panels, otherwise one per panel. After the projection, a
///   curve is translated by its `offset` (in the units of the samples, along the horizontal and
///   vertical axes of the image), so that curves can be shown side by side in one frame.
/// - **Scale.** Each panel is fitted to its box, or all with the scale of the largest one
///   (`same_scale`, default), so that sizes compare across panels.

#include <CGAL_bof/config.h>
#include <CGAL_bof/IO/internal/svg_utilities.h>
#include <CGAL_bof/exceptions.h>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIO
/// A closed curve drawn by `write_curves_svg()`.
struct Svg_curve
{
  /// The samples, one per column (3 × T, closing edge implicit).
  Eigen::Matrix<double, 3, Eigen::Dynamic> samples;
  /// Stroke colour (RGB in [0, 1]).
  Eigen::Vector3d color = Eigen::Vector3d(0.12, 0.35, 0.70);
  /// Translation after the projection (horizontal, vertical; units of the samples, up positive).
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
  /// Stroke width in pixels.
  double width = 1.6;
  /// Whether the first sample is drawn as a dot.
  bool mark_start = true;
};

/// \ingroup PkgCGAL_bofIO
/// One panel of `write_curves_svg()`.
struct Svg_curves_panel
{
  /// Title drawn above the panel (may be empty).
  std::string title;
  /// The curves, drawn in this order (the last one on top).
  std::vector<Svg_curve> curves;
  /// Sample indices j: sample j of curve i is joined to sample j of curve i + 1 (indices taken
  /// modulo the number of samples of each curve).
  std::vector<std::size_t> links;
};

/// \ingroup PkgCGAL_bofIO
/// Options of `write_curves_svg()`.
struct Svg_curves_options
{
  /// Width of a panel in pixels.
  int panel_width = 260;
  /// Height of a panel in pixels (the title included).
  int panel_height = 260;
  /// Panels per row (0: all in one row).
  std::size_t columns = 0;
  /// View direction (from the eye towards the curves); zero: the axis of least variance.
  Eigen::Vector3d view_direction = Eigen::Vector3d::Zero();
  /// Up direction; zero: the second principal axis.
  Eigen::Vector3d up_direction = Eigen::Vector3d::Zero();
  /// One view frame for all panels (otherwise each panel's own principal axes).
  bool same_view = true;
  /// One scale for all panels (otherwise each panel fitted to its box).
  bool same_scale = true;
  /// Width of the link segments in pixels.
  double link_width = 0.8;
  /// Radius of the start dots in pixels.
  double point_radius = 3;
  /// Font size of the panel titles in pixels (the figure title is 1.2 times larger).
  double font_size = 13;
  /// Optional title of the figure, drawn above the panels.
  std::string title;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

struct Svg_view_frame
{
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(), right = Eigen::Vector3d::UnitX(), up = Eigen::Vector3d::UnitY();
};

CGAL_BOF_INLINE Svg_view_frame curves_view_frame(const std::vector<const Svg_curves_panel*>& panels, const Svg_curves_options& opt);

} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofIO
/// Writes `panels` (at least one) as an SVG figure, `opt.columns` panels per row (see the file
/// documentation for the view, the scale and the links).
/// \throws Invalid_input if `panels` is empty, if a curve has no sample, or if the file cannot be
/// written.
CGAL_BOF_INLINE void write_curves_svg(const std::string& file, const std::vector<Svg_curves_panel>& panels,
                             const Svg_curves_options& opt = Svg_curves_options());

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/IO/internal/write_curves_svg_impl.h>
#endif

#endif // CGAL_BOF_IO_WRITE_CURVES_SVG_H
