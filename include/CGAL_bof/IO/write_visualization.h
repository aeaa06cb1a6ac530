// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_IO_WRITE_VISUALIZATION_H
#define CGAL_BOF_IO_WRITE_VISUALIZATION_H

/// \file write_visualization.h
/// Files to look at the stages with any mesh viewer (MeshLab, ParaView, CGAL's demo):
/// - `write_colored_mesh_ply()`: the mesh with per-vertex colours from a scalar function (an
///   eigenfunction, the heat kernel signature, the mapping function), ASCII PLY;
/// - `write_curves_polylines()`: curves in CGAL's `.polylines.txt` format (one curve per line:
///   `n x1 y1 z1 ... xn yn zn`, the first point repeated at the end so that the loop closes), in
///   mesh coordinates (`Closed_curve_3::position()`);
/// - `write_curves_ply()`: the same curves as a PLY of vertices and edges, each edge coloured by
///   the level of its curve;
/// - `write_points_xyz()`: points (feature points, sources) as `x y z` lines.
/// Colour map: a perceptually ordered blue → cyan → yellow → red ramp over [min, max] of the values.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Closed_curve_3.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIO
/// The colour (8-bit RGB) of `t` in [0, 1] on the ramp of the file documentation.
CGAL_BOF_INLINE std::array<unsigned char, 3> ramp_color(double t);

/// \ingroup PkgCGAL_bofIO
/// Writes `tm` as an ASCII PLY whose vertices are coloured by `value_map` (a
/// `ReadablePropertyMap` vertex → number) and carry the value as a `quality` property.
/// `np`: `vertex_point_map`, `vertex_index_map`. \throws Invalid_input if the file cannot be written.
template <class TriangleMesh, class VertexValueMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
void write_colored_mesh_ply(const std::string& file, const TriangleMesh& tm, VertexValueMap value_map,
                            const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, tm));
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  std::ofstream out(file);
  if(!out) throw Invalid_input(file, "cannot open the file for writing");
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for(auto v : vertices(tm))
  {
    const double x = static_cast<double>(get(value_map, v));
    if(std::isfinite(x)) { lo = std::min(lo, x); hi = std::max(hi, x); }
  }
  if(!(hi > lo)) hi = lo + 1;
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> by_row(vertices(tm).size());
  for(auto v : vertices(tm)) by_row[static_cast<std::size_t>(get(vim, v))] = v;
  out << "ply\nformat ascii 1.0\nelement vertex " << by_row.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
         "property uchar blue\nproperty float quality\nelement face "
      << faces(tm).size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  out.precision(9);
  for(auto v : by_row)
  {
    const auto& p = get(vpm, v);
    const double x = static_cast<double>(get(value_map, v));
    const auto c = ramp_color((x - lo) / (hi - lo));
    out << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y()) << ' ' << CGAL::to_double(p.z()) << ' ' << int(c[0])
        << ' ' << int(c[1]) << ' ' << int(c[2]) << ' ' << x << '\n';
  }
  for(auto f : faces(tm))
  {
    out << "3";
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) out << ' ' << get(vim, source(h, tm));
    out << '\n';
  }
  if(!out) throw Invalid_input(file, "writing failed");
}

/// \ingroup PkgCGAL_bofIO
/// Writes the curves of the range `curves` (of `Closed_curve_3`) in CGAL's `.polylines.txt`
/// format, in mesh coordinates, each loop closed by repeating its first point.
template <class CurveRange>
void write_curves_polylines(const std::string& file, const CurveRange& curves)
{
  std::ofstream out(file);
  if(!out) throw Invalid_input(file, "cannot open the file for writing");
  out.precision(9);
  for(const Closed_curve_3& c : curves)
  {
    out << c.size() + 1;
    for(std::size_t i = 0; i <= c.size(); ++i)
    {
      const Eigen::Vector3d p = c.position(i % c.size());
      out << ' ' << p[0] << ' ' << p[1] << ' ' << p[2];
    }
    out << '\n';
  }
  if(!out) throw Invalid_input(file, "writing failed");
}

/// \ingroup PkgCGAL_bofIO
/// Writes the curves as an ASCII PLY of vertices and edges in mesh coordinates; every edge is
/// coloured by the level of its curve (ramp over the levels present).
template <class CurveRange>
void write_curves_ply(const std::string& file, const CurveRange& curves)
{
  std::ofstream out(file);
  if(!out) throw Invalid_input(file, "cannot open the file for writing");
  std::size_t nv = 0;
  int lo = 1 << 30, hi = -(1 << 30);
  for(const Closed_curve_3& c : curves)
  {
    nv += c.size();
    lo = std::min(lo, c.level);
    hi = std::max(hi, c.level);
  }
  out << "ply\nformat ascii 1.0\nelement vertex " << nv
      << "\nproperty float x\nproperty float y\nproperty float z\nelement edge " << nv
      << "\nproperty int vertex1\nproperty int vertex2\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  out.precision(9);
  for(const Closed_curve_3& c : curves)
    for(std::size_t i = 0; i < c.size(); ++i)
    {
      const Eigen::Vector3d p = c.position(i);
      out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    }
  std::size_t base = 0;
  for(const Closed_curve_3& c : curves)
  {
    const auto col = ramp_color(hi > lo ? double(c.level - lo) / double(hi - lo) : 0.0);
    for(std::size_t i = 0; i < c.size(); ++i)
      out << base + i << ' ' << base + (i + 1) % c.size() << ' ' << int(col[0]) << ' ' << int(col[1]) << ' ' << int(col[2]) << '\n';
    base += c.size();
  }
  if(!out) throw Invalid_input(file, "writing failed");
}

/// \ingroup PkgCGAL_bofIO
/// Writes the points of the vertices in `vertex_range` of `tm` as `x y z` lines.
template <class TriangleMesh, class VertexRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
void write_points_xyz(const std::string& file, const TriangleMesh& tm, const VertexRange& vertex_range,
                      const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, tm));
  std::ofstream out(file);
  if(!out) throw Invalid_input(file, "cannot open the file for writing");
  out.precision(9);
  for(auto v : vertex_range)
  {
    const auto& p = get(vpm, v);
    out << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y()) << ' ' << CGAL::to_double(p.z()) << '\n';
  }
}

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/IO/internal/write_visualization_impl.h>
#endif

#endif // CGAL_BOF_IO_WRITE_VISUALIZATION_H
