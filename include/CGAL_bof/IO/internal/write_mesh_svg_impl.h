// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_IO_INTERNAL_WRITE_MESH_SVG_IMPL_H
#define CGAL_BOF_IO_INTERNAL_WRITE_MESH_SVG_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/IO/write_mesh_svg.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/IO/write_mesh_svg.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE void render_mesh_svg(std::ostream& out, double offset_x, double offset_y, const std::vector<Eigen::Vector3d>& points,
                            const std::vector<std::array<std::size_t, 3>>& triangles, const std::vector<double>& values,
                            const std::vector<Closed_curve_3>& curves, const std::vector<Eigen::Vector3d>& marks,
                            const Svg_rendering_options& opt, const std::string& file,
                            const std::vector<Eigen::Vector3d>& face_colors)
{
  if(!face_colors.empty() && face_colors.size() != triangles.size())
    throw Invalid_input(file, "the face colours are not one per triangle");
  if(points.empty() || triangles.empty()) throw Invalid_input(file, "nothing to render (empty mesh)");
  // View frame.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for(const auto& p : points) mean += p;
  mean /= double(points.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for(const auto& p : points) C += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  Eigen::Vector3d view = opt.view_direction.norm() > 0 ? Eigen::Vector3d(opt.view_direction.normalized()) : Eigen::Vector3d(es.eigenvectors().col(0));
  Eigen::Vector3d up = opt.up_direction.norm() > 0 ? Eigen::Vector3d(opt.up_direction) : Eigen::Vector3d(es.eigenvectors().col(1));
  up = (up - up.dot(view) * view).normalized();
  const Eigen::Vector3d right = up.cross(view).normalized();
  auto project = [&](const Eigen::Vector3d& p) { return Eigen::Vector3d((p - mean).dot(right), (p - mean).dot(up), (p - mean).dot(view)); };
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  std::vector<Eigen::Vector3d> q(points.size());
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    q[i] = project(points[i]);
    xmin = std::min(xmin, q[i].x()); xmax = std::max(xmax, q[i].x());
    ymin = std::min(ymin, q[i].y()); ymax = std::max(ymax, q[i].y());
  }
  const double top = opt.title.empty() ? 0.0 : 28.0;
  const double scale = 0.92 * std::min(opt.width / std::max(1e-12, xmax - xmin), (opt.height - top) / std::max(1e-12, ymax - ymin));
  const double cx = 0.5 * (xmin + xmax), cy = 0.5 * (ymin + ymax);
  auto sx = [&](const Eigen::Vector3d& p) { return 0.5 * opt.width + scale * (p.x() - cx); };
  auto sy = [&](const Eigen::Vector3d& p) { return top + 0.5 * (opt.height - top) - scale * (p.y() - cy); };

  double vlo = 1e300, vhi = -1e300;
  for(double v : values) if(std::isfinite(v)) { vlo = std::min(vlo, v); vhi = std::max(vhi, v); }
  if(opt.symmetric_value_range && vhi >= vlo)
  {
    vhi = std::max(std::abs(vlo), std::abs(vhi));
    vlo = -vhi;
  }
  if(!(vhi > vlo)) vhi = vlo + 1;
  int lmin = 1 << 30, lmax = -(1 << 30);
  for(const auto& c : curves) { lmin = std::min(lmin, c.level); lmax = std::max(lmax, c.level); }

  struct Item
  {
    double depth;
    std::size_t triangle;
    std::string svg;
  };
  std::vector<Item> items;
  items.reserve(triangles.size());
  auto rgb = [](double r, double g, double b) { return svg_hex_color(r, g, b); };
  for(std::size_t ti = 0; ti < triangles.size(); ++ti)
  {
    const auto& t = triangles[ti];
    const Eigen::Vector3d &a = q[t[0]], &b = q[t[1]], &c = q[t[2]];
    const Eigen::Vector3d n = (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]);
    const double shade = n.norm() > 0 ? 0.35 + 0.65 * std::abs(n.normalized().dot(view)) : 0.35;
    Eigen::Vector3d base = face_colors.empty() ? opt.mesh_color : face_colors[ti];
    if(!values.empty())
    {
      const double v = (values[t[0]] + values[t[1]] + values[t[2]]) / 3.0;
      const auto col = ramp_color((v - vlo) / (vhi - vlo));
      base = Eigen::Vector3d(col[0], col[1], col[2]) / 255.0;
    }
    std::ostringstream s;
    s << std::fixed << std::setprecision(1);
    const std::string fill = rgb(shade * base[0], shade * base[1], shade * base[2]);
    s << "<path d=\"M" << sx(a) << ' ' << sy(a) << 'L' << sx(b) << ' ' << sy(b) << 'L' << sx(c) << ' ' << sy(c)
      << "Z\" fill=\"" << fill << "\" stroke=\"" << fill << "\"/>";
    items.push_back({(a.z() + b.z() + c.z()) / 3.0, ti, s.str()});
  }
  // Depth buffer of the triangles (depth = distance along the view direction; smaller = nearer).
  const int W = opt.width, H = opt.height;
  std::vector<float> zbuf(static_cast<std::size_t>(W) * static_cast<std::size_t>(H), std::numeric_limits<float>::infinity());
  std::vector<std::size_t> owner(zbuf.size(), triangles.size()); // the nearest triangle at each pixel centre
  for(std::size_t ti = 0; ti < triangles.size(); ++ti)
  {
    const auto& t = triangles[ti];
    const double x0 = sx(q[t[0]]), y0 = sy(q[t[0]]), x1 = sx(q[t[1]]), y1 = sy(q[t[1]]), x2 = sx(q[t[2]]), y2 = sy(q[t[2]]);
    const double det = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
    if(std::abs(det) < 1e-12) continue;
    const int bx0 = std::max(0, int(std::floor(std::min({x0, x1, x2})))), bx1 = std::min(W - 1, int(std::ceil(std::max({x0, x1, x2}))));
    const int by0 = std::max(0, int(std::floor(std::min({y0, y1, y2})))), by1 = std::min(H - 1, int(std::ceil(std::max({y0, y1, y2}))));
    for(int py = by0; py <= by1; ++py)
      for(int px = bx0; px <= bx1; ++px)
      {
        const double X = px + 0.5, Y = py + 0.5;
        const double l1 = ((X - x0) * (y2 - y0) - (x2 - x0) * (Y - y0)) / det;
        const double l2 = ((x1 - x0) * (Y - y0) - (X - x0) * (y1 - y0)) / det;
        const double l0 = 1 - l1 - l2;
        if(l0 < -1e-6 || l1 < -1e-6 || l2 < -1e-6) continue;
        const float z = float(l0 * q[t[0]].z() + l1 * q[t[1]].z() + l2 * q[t[2]].z());
        const std::size_t pixel = static_cast<std::size_t>(py) * static_cast<std::size_t>(W) + static_cast<std::size_t>(px);
        if(z < zbuf[pixel])
        {
          zbuf[pixel] = z;
          owner[pixel] = ti;
        }
      }
  }
  const double tolerance = 0.015 * (xmax - xmin);
  auto visible = [&](const Eigen::Vector3d& a) {
    const int px = int(std::floor(sx(a))), py = int(std::floor(sy(a)));
    if(px < 0 || py < 0 || px >= W || py >= H) return true;
    double best = std::numeric_limits<double>::infinity();
    for(int dy = -1; dy <= 1; ++dy)
      for(int dx = -1; dx <= 1; ++dx)
      {
        const int x = std::min(W - 1, std::max(0, px + dx)), y = std::min(H - 1, std::max(0, py + dy));
        best = std::min(best, double(zbuf[static_cast<std::size_t>(y) * static_cast<std::size_t>(W) + static_cast<std::size_t>(x)]));
      }
    return a.z() <= best + tolerance;
  };
  std::vector<char> keep(triangles.size(), opt.drop_hidden_triangles ? 0 : 1);
  for(std::size_t o : owner)
    if(o < triangles.size()) keep[o] = 1;
  for(std::size_t ti = 0; ti < triangles.size(); ++ti)
    for(std::size_t k = 0; k < 3 && !keep[ti]; ++k)
      if(visible(q[triangles[ti][k]])) keep[ti] = 1;
  std::vector<std::string> overlay;
  for(const auto& c : curves)
  {
    const auto col = ramp_color(lmax > lmin ? double(c.level - lmin) / double(lmax - lmin) : 0.0);
    const std::string stroke = rgb(col[0] / 255.0 * 0.85, col[1] / 255.0 * 0.85, col[2] / 255.0 * 0.85);
    for(std::size_t i = 0; i < c.size(); ++i)
    {
      const Eigen::Vector3d a = project(c.position(i)), b = project(c.position((i + 1) % c.size()));
      if(!visible(a) || !visible(b)) continue;
      std::ostringstream s;
      s << std::fixed << std::setprecision(1);
      s << "<line x1=\"" << sx(a) << "\" y1=\"" << sy(a) << "\" x2=\"" << sx(b) << "\" y2=\"" << sy(b) << "\" stroke=\""
        << stroke << "\"/>";
      overlay.push_back(s.str());
    }
  }
  for(const auto& m : marks)
  {
    const Eigen::Vector3d a = project(m);
    std::ostringstream s;
    s << std::fixed << std::setprecision(1);
    s << "<circle cx=\"" << sx(a) << "\" cy=\"" << sy(a) << "\" r=\"" << opt.point_radius
      << "\" fill=\"#c81414\" stroke=\"white\" stroke-width=\"1.2\"" << (visible(a) ? "" : " fill-opacity=\"0.35\"") << "/>";
    overlay.push_back(s.str());
  }
  // back to front: larger depth (farther along the view direction) first
  std::stable_sort(items.begin(), items.end(), [](const Item& x, const Item& y) { return x.depth > y.depth; });
  out << "<g transform=\"translate(" << offset_x << ' ' << offset_y << ")\">\n";
  if(!opt.title.empty())
    out << "<text x=\"" << opt.width / 2 << "\" y=\"20\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"16\">"
        << xml_escape(opt.title) << "</text>\n";
  out << "<g stroke-width=\"0.4\">\n";
  for(const auto& it : items)
    if(keep[it.triangle]) out << it.svg << '\n';
  out << "</g>\n<g stroke-width=\"" << opt.curve_width << "\" stroke-linecap=\"round\">\n";
  for(const auto& o : overlay) out << o << '\n';
  out << "</g>\n</g>\n";
}

} // namespace internal

CGAL_BOF_INLINE void write_mesh_svg(const std::string& file, const std::vector<Eigen::Vector3d>& points,
                           const std::vector<std::array<std::size_t, 3>>& triangles, const std::vector<double>& values,
                           const std::vector<Closed_curve_3>& curves, const std::vector<Eigen::Vector3d>& marks,
                           const Svg_rendering_options& opt)
{
  std::ostringstream body;
  internal::render_mesh_svg(body, 0, 0, points, triangles, values, curves, marks, opt, file);
  std::ofstream out(file);
  if(!out) throw Invalid_input(file, "cannot open the file for writing");
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << opt.width << "\" height=\"" << opt.height
      << "\" viewBox=\"0 0 " << opt.width << ' ' << opt.height << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << body.str() << "</svg>\n";
  if(!out) throw Invalid_input(file, "writing failed");
}

CGAL_BOF_INLINE void write_mesh_svg_panels(const std::string& file, const std::vector<Eigen::Vector3d>& points,
                                  const std::vector<std::array<std::size_t, 3>>& triangles,
                                  const std::vector<Svg_mesh_panel>& panels, std::size_t columns,
                                  const Svg_rendering_options& opt)
{
  if(panels.empty()) throw Invalid_input(file, "no panel to render");
  const std::size_t cols = columns == 0 ? panels.size() : std::min(columns, panels.size());
  const std::size_t rows = (panels.size() + cols - 1) / cols;
  std::ostringstream body;
  for(std::size_t i = 0; i < panels.size(); ++i)
  {
    Svg_rendering_options o = opt;
    o.title = panels[i].title;
    internal::render_mesh_svg(body, double((i % cols) * std::size_t(opt.width)), double((i / cols) * std::size_t(opt.height)),
                              points, triangles, panels[i].values, panels[i].curves, panels[i].marks, o, file);
  }
  const std::size_t W = cols * std::size_t(opt.width), H = rows * std::size_t(opt.height);
  std::ofstream out(file);
  if(!out) throw Invalid_input(file, "cannot open the file for writing");
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << ' ' << H
      << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n" << body.str() << "</svg>\n";
  if(!out) throw Invalid_input(file, "writing failed");
}

} // namespace CGAL_bof

#endif // CGAL_BOF_IO_INTERNAL_WRITE_MESH_SVG_IMPL_H
