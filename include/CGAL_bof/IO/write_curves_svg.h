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

#include <CGAL_bof/IO/internal/svg_utilities.h>
#include <CGAL_bof/exceptions.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cstddef>
#include <fstream>
#include <iomanip>
#include <sstream>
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

inline Svg_view_frame curves_view_frame(const std::vector<const Svg_curves_panel*>& panels, const Svg_curves_options& opt)
{
  Svg_view_frame f;
  std::size_t n = 0;
  for(const Svg_curves_panel* p : panels)
    for(const Svg_curve& c : p->curves)
    {
      f.mean += c.samples.rowwise().sum();
      n += static_cast<std::size_t>(c.samples.cols());
    }
  if(n == 0) return f;
  f.mean /= double(n);
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for(const Svg_curves_panel* p : panels)
    for(const Svg_curve& c : p->curves)
    {
      const Eigen::Matrix<double, 3, Eigen::Dynamic> d = c.samples.colwise() - f.mean;
      C += d * d.transpose();
    }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  const Eigen::Vector3d view = opt.view_direction.norm() > 0 ? Eigen::Vector3d(opt.view_direction.normalized())
                                                             : Eigen::Vector3d(es.eigenvectors().col(0));
  Eigen::Vector3d up = opt.up_direction.norm() > 0 ? opt.up_direction : Eigen::Vector3d(es.eigenvectors().col(1));
  up -= up.dot(view) * view;
  if(up.norm() < 1e-12) up = view.unitOrthogonal();
  f.up = up.normalized();
  f.right = f.up.cross(view).normalized();
  return f;
}

} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofIO
/// Writes `panels` (at least one) as an SVG figure, `opt.columns` panels per row (see the file
/// documentation for the view, the scale and the links).
/// \throws Invalid_input if `panels` is empty, if a curve has no sample, or if the file cannot be
/// written.
inline void write_curves_svg(const std::string& file, const std::vector<Svg_curves_panel>& panels,
                             const Svg_curves_options& opt = Svg_curves_options())
{
  if(panels.empty()) throw Invalid_input(file, "no panel to draw");
  for(const Svg_curves_panel& p : panels)
    for(const Svg_curve& c : p.curves)
      if(c.samples.cols() == 0) throw Invalid_input(file, "a curve has no sample");
  const std::size_t cols = opt.columns == 0 ? panels.size() : std::min(opt.columns, panels.size());
  const std::size_t rows = (panels.size() + cols - 1) / cols;
  const double title_height = opt.title.empty() ? 0.0 : 2.0 * opt.font_size;

  // Projected samples (offsets applied) and extents, per panel.
  std::vector<std::vector<Eigen::Matrix<double, 2, Eigen::Dynamic>>> projected(panels.size());
  std::vector<Eigen::Vector4d> box(panels.size()); // xmin, xmax, ymin, ymax
  std::vector<const Svg_curves_panel*> all;
  for(const Svg_curves_panel& p : panels) all.push_back(&p);
  const internal::Svg_view_frame shared = internal::curves_view_frame(all, opt);
  for(std::size_t i = 0; i < panels.size(); ++i)
  {
    const internal::Svg_view_frame f =
        opt.same_view ? shared : internal::curves_view_frame(std::vector<const Svg_curves_panel*>{&panels[i]}, opt);
    box[i] = Eigen::Vector4d(1e300, -1e300, 1e300, -1e300);
    for(const Svg_curve& c : panels[i].curves)
    {
      Eigen::Matrix<double, 2, Eigen::Dynamic> xy(2, c.samples.cols());
      for(Eigen::Index j = 0; j < c.samples.cols(); ++j)
      {
        const Eigen::Vector3d d = c.samples.col(j) - f.mean;
        xy.col(j) = Eigen::Vector2d(d.dot(f.right), d.dot(f.up)) + c.offset;
        box[i] = Eigen::Vector4d(std::min(box[i][0], xy(0, j)), std::max(box[i][1], xy(0, j)), std::min(box[i][2], xy(1, j)),
                                 std::max(box[i][3], xy(1, j)));
      }
      projected[i].push_back(xy);
    }
  }
  const double panel_title = 1.6 * opt.font_size;
  auto fit = [&](std::size_t i) {
    const double w = std::max(1e-12, box[i][1] - box[i][0]), h = std::max(1e-12, box[i][3] - box[i][2]);
    return 0.88 * std::min(opt.panel_width / w, (opt.panel_height - panel_title) / h);
  };
  double common = 1e300;
  for(std::size_t i = 0; i < panels.size(); ++i)
    if(!panels[i].curves.empty()) common = std::min(common, fit(i));

  std::ostringstream body;
  body << std::fixed << std::setprecision(1);
  for(std::size_t i = 0; i < panels.size(); ++i)
  {
    const double x0 = double(i % cols) * opt.panel_width, y0 = title_height + double(i / cols) * opt.panel_height;
    body << "<g transform=\"translate(" << x0 << ' ' << y0 << ")\">\n";
    if(!panels[i].title.empty())
      body << "<text x=\"" << 0.5 * opt.panel_width << "\" y=\"" << 1.2 * opt.font_size << "\" text-anchor=\"middle\">"
           << internal::xml_escape(panels[i].title) << "</text>\n";
    if(panels[i].curves.empty())
    {
      body << "</g>\n";
      continue;
    }
    const double s = opt.same_scale ? common : fit(i);
    const double cx = 0.5 * (box[i][0] + box[i][1]), cy = 0.5 * (box[i][2] + box[i][3]);
    auto X = [&](double x) { return 0.5 * opt.panel_width + s * (x - cx); };
    auto Y = [&](double y) { return panel_title + 0.5 * (opt.panel_height - panel_title) - s * (y - cy); };
    const auto& xy = projected[i];
    if(!panels[i].links.empty() && xy.size() > 1)
    {
      body << "<g stroke=\"#8c8c8c\" stroke-width=\"" << opt.link_width << "\">\n";
      for(std::size_t k = 0; k + 1 < xy.size(); ++k)
        for(std::size_t j : panels[i].links)
        {
          const Eigen::Index a = Eigen::Index(j % std::size_t(xy[k].cols())), b = Eigen::Index(j % std::size_t(xy[k + 1].cols()));
          body << "<line x1=\"" << X(xy[k](0, a)) << "\" y1=\"" << Y(xy[k](1, a)) << "\" x2=\"" << X(xy[k + 1](0, b))
               << "\" y2=\"" << Y(xy[k + 1](1, b)) << "\"/>\n";
        }
      body << "</g>\n";
    }
    for(std::size_t k = 0; k < xy.size(); ++k)
    {
      const Svg_curve& c = panels[i].curves[k];
      const std::string color = internal::svg_hex_color(c.color[0], c.color[1], c.color[2]);
      body << "<polygon fill=\"none\" stroke=\"" << color << "\" stroke-width=\"" << c.width
           << "\" stroke-linejoin=\"round\" points=\"";
      for(Eigen::Index j = 0; j < xy[k].cols(); ++j) body << (j ? " " : "") << X(xy[k](0, j)) << ',' << Y(xy[k](1, j));
      body << "\"/>\n";
      if(c.mark_start)
        body << "<circle cx=\"" << X(xy[k](0, 0)) << "\" cy=\"" << Y(xy[k](1, 0)) << "\" r=\"" << opt.point_radius << "\" fill=\""
             << color << "\" stroke=\"white\" stroke-width=\"0.8\"/>\n";
    }
    body << "</g>\n";
  }

  const std::size_t W = cols * std::size_t(opt.panel_width);
  const double H = title_height + double(rows) * opt.panel_height;
  std::ofstream out(file);
  if(!out) throw Invalid_input(file, "cannot open the file for writing");
  out << std::fixed << std::setprecision(1);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << ' ' << H
      << "\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"" << opt.font_size << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if(!opt.title.empty())
    out << "<text x=\"" << 0.5 * double(W) << "\" y=\"" << 1.4 * opt.font_size << "\" text-anchor=\"middle\" font-size=\""
        << 1.2 * opt.font_size << "\" font-weight=\"bold\">" << internal::xml_escape(opt.title) << "</text>\n";
  out << body.str() << "</svg>\n";
  if(!out) throw Invalid_input(file, "writing failed");
}

} // namespace CGAL_bof

#endif // CGAL_BOF_IO_WRITE_CURVES_SVG_H
