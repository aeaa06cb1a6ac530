// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_IO_INTERNAL_WRITE_CURVES_SVG_IMPL_H
#define CGAL_BOF_IO_INTERNAL_WRITE_CURVES_SVG_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/IO/write_curves_svg.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/IO/write_curves_svg.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE Svg_view_frame curves_view_frame(const std::vector<const Svg_curves_panel*>& panels, const Svg_curves_options& opt)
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

CGAL_BOF_INLINE void write_curves_svg(const std::string& file, const std::vector<Svg_curves_panel>& panels,
                             const Svg_curves_options& opt)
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

#endif // CGAL_BOF_IO_INTERNAL_WRITE_CURVES_SVG_IMPL_H
