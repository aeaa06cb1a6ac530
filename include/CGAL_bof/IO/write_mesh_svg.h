// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_IO_WRITE_MESH_SVG_H
#define CGAL_BOF_IO_WRITE_MESH_SVG_H

/// \file write_mesh_svg.h
/// A small offline renderer for figures: a triangle mesh, optionally coloured by a vertex
/// function, with closed curves and points drawn on it, projected orthographically and written as
/// SVG (no dependency; convert to PNG with any SVG tool, for example `rsvg-convert`).
///
/// Rendering: flat Lambert shading of the triangles (light from the viewer) drawn back to front
/// (painter's algorithm); curves and points are drawn on top where they are visible, which is
/// decided with a software depth buffer of the triangles at the resolution of the image. The default view looks along the axis of least
/// variance of the vertices (principal component analysis), which shows articulated shapes from
/// their "side"; the second principal axis is vertical.
///
/// Values: the colour ramp of `ramp_color()` spans [min, max] of the finite values, or
/// [−m, m] with m = max |value| when `Svg_rendering_options::symmetric_value_range` is set (0 is
/// then the middle, green, colour: for signed functions such as eigenfunctions).
///
/// Size: coordinates are written to 0.1 pixel and colours in hex; with
/// `Svg_rendering_options::drop_hidden_triangles` (default) a triangle is written only if it is
/// the nearest one at the centre of some pixel or one of its vertices passes the visibility test
/// of the curves, which leaves the image unchanged up to sub-pixel slivers and halves the file for
/// a closed surface (a mesh of 2000 triangles: about 100 kB per view).

#include <CGAL_bof/Closed_curve_3.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/IO/internal/svg_utilities.h>
#include <CGAL_bof/IO/write_visualization.h>

#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIO
/// Options of `write_mesh_svg()`.
struct Svg_rendering_options
{
  /// Image width and height in pixels.
  int width = 640, height = 640;
  /** \var height
      Image height in pixels. */
  /// View direction (from the eye towards the shape); zero means the axis of least variance.
  Eigen::Vector3d view_direction = Eigen::Vector3d::Zero();
  /// Up direction; zero means the second principal axis.
  Eigen::Vector3d up_direction = Eigen::Vector3d::Zero();
  /// Base colour of the mesh when no vertex function is given (RGB in [0, 1]).
  Eigen::Vector3d mesh_color = Eigen::Vector3d(0.82, 0.82, 0.85);
  /// Width of the curve strokes in pixels.
  double curve_width = 1.6;
  /// Radius of the points in pixels.
  double point_radius = 5;
  /// Optional title drawn at the top.
  std::string title;
  /// Colour ramp over [−m, m], m = max |value|, instead of [min, max] (see the file documentation).
  bool symmetric_value_range = false;
  /// Omit the triangles hidden by others (see the file documentation).
  bool drop_hidden_triangles = true;
};

/// \ingroup PkgCGAL_bofIO
/// One view of `write_mesh_svg_panels()`: what is drawn on the shared mesh, as for
/// `write_mesh_svg()`.
struct Svg_mesh_panel
{
  /// Per-vertex values, by row of the vertex index map (empty: plain colour).
  std::vector<double> values;
  /// Curves drawn on the mesh (mesh coordinates, `Closed_curve_3::position()`), coloured by level.
  std::vector<Closed_curve_3> curves;
  /// Points drawn as dots.
  std::vector<Eigen::Vector3d> marks;
  /// Title of the panel (replaces `Svg_rendering_options::title`).
  std::string title;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// Writes the elements of one rendering (opt.width x opt.height) inside a group translated by
// (offset_x, offset_y); the caller writes the <svg> element around it. Without values, a triangle
// has its colour of face_colors if given (one per triangle), else opt.mesh_color.
inline void render_mesh_svg(std::ostream& out, double offset_x, double offset_y, const std::vector<Eigen::Vector3d>& points,
                            const std::vector<std::array<std::size_t, 3>>& triangles, const std::vector<double>& values,
                            const std::vector<Closed_curve_3>& curves, const std::vector<Eigen::Vector3d>& marks,
                            const Svg_rendering_options& opt, const std::string& file,
                            const std::vector<Eigen::Vector3d>& face_colors = {})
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

// Rows of the vertex index map: points and triangles of a FaceGraph.
template <class TriangleMesh>
void mesh_arrays(const TriangleMesh& tm, std::vector<Eigen::Vector3d>& pts, std::vector<std::array<std::size_t, 3>>& tris)
{
  auto vpm = get_const_property_map(CGAL::vertex_point, tm);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, CGAL::parameters::default_values());
  pts.assign(vertices(tm).size(), Eigen::Vector3d::Zero());
  for(auto v : vertices(tm))
  {
    const auto& p = get(vpm, v);
    pts[get(vim, v)] = Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  tris.clear();
  for(auto f : faces(tm))
  {
    std::array<std::size_t, 3> t;
    int k = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      if(k < 3) t[static_cast<std::size_t>(k++)] = get(vim, source(h, tm));
    tris.push_back(t);
  }
}

} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofIO
/// Renders a mesh (given as `points` and `triangles`, for example from a FaceGraph with
/// `write_mesh_svg(file, tm, ...)` below) with optional per-vertex `values` (empty: plain
/// colour), `curves` (drawn in mesh coordinates with `Closed_curve_3::position()`, coloured by
/// level) and `marks` (points drawn as dots) to an SVG file.
/// \throws Invalid_input if the mesh is empty or the file cannot be written.
inline void write_mesh_svg(const std::string& file, const std::vector<Eigen::Vector3d>& points,
                           const std::vector<std::array<std::size_t, 3>>& triangles, const std::vector<double>& values,
                           const std::vector<Closed_curve_3>& curves, const std::vector<Eigen::Vector3d>& marks,
                           const Svg_rendering_options& opt = Svg_rendering_options())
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

/// \ingroup PkgCGAL_bofIO
/// Renders several views of one mesh (`points`, `triangles`) side by side in one SVG file:
/// `columns` panels per row (0: all in one row), each `opt.width` × `opt.height` pixels, with the
/// same view frame, drawn as by `write_mesh_svg()` with the panel's values, curves, marks and title.
/// \throws Invalid_input if the mesh or `panels` is empty or the file cannot be written.
inline void write_mesh_svg_panels(const std::string& file, const std::vector<Eigen::Vector3d>& points,
                                  const std::vector<std::array<std::size_t, 3>>& triangles,
                                  const std::vector<Svg_mesh_panel>& panels, std::size_t columns = 0,
                                  const Svg_rendering_options& opt = Svg_rendering_options())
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

/// \ingroup PkgCGAL_bofIO
/// Same as above for a FaceGraph `tm`; `values_by_row` holds the values by row of the vertex
/// index map (empty: plain colour), `marked_vertices` is a range of vertex descriptors drawn as dots.
template <class TriangleMesh, class VertexRange>
void write_mesh_svg(const std::string& file, const TriangleMesh& tm, const std::vector<double>& values_by_row,
                    const std::vector<Closed_curve_3>& curves, const VertexRange& marked_vertices,
                    const Svg_rendering_options& opt = Svg_rendering_options())
{
  std::vector<Eigen::Vector3d> pts;
  std::vector<std::array<std::size_t, 3>> tris;
  internal::mesh_arrays(tm, pts, tris);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, CGAL::parameters::default_values());
  std::vector<Eigen::Vector3d> marks;
  for(auto v : marked_vertices) marks.push_back(pts[get(vim, v)]);
  write_mesh_svg(file, pts, tris, values_by_row, curves, marks, opt);
}

/// \ingroup PkgCGAL_bofIO
/// Same as `write_mesh_svg_panels()` above for a FaceGraph `tm` (panel values by row of the
/// vertex index map).
template <class TriangleMesh>
void write_mesh_svg_panels(const std::string& file, const TriangleMesh& tm, const std::vector<Svg_mesh_panel>& panels,
                           std::size_t columns = 0, const Svg_rendering_options& opt = Svg_rendering_options())
{
  std::vector<Eigen::Vector3d> pts;
  std::vector<std::array<std::size_t, 3>> tris;
  internal::mesh_arrays(tm, pts, tris);
  write_mesh_svg_panels(file, pts, tris, panels, columns, opt);
}

} // namespace CGAL_bof

#endif // CGAL_BOF_IO_WRITE_MESH_SVG_H
