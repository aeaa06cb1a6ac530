// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_PREPARATION_INTERNAL_READ_TRIANGLE_MESH_IMPL_H
#define CGAL_BOF_PREPARATION_INTERNAL_READ_TRIANGLE_MESH_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Preparation/read_triangle_mesh.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Preparation/read_triangle_mesh.h>

#include <cctype>
#include <cmath>
#include <cstddef>
#include <fstream>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE std::string lowercase_extension(const std::string& file)
{
  const std::size_t dot = file.find_last_of('.');
  const std::size_t slash = file.find_last_of("/\\");
  if(dot == std::string::npos || (slash != std::string::npos && dot < slash)) return std::string();
  std::string ext = file.substr(dot + 1);
  for(char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

CGAL_BOF_INLINE bool text_has_non_finite_number(const std::string& file)
{
  std::ifstream in(file);
  std::string token;
  std::size_t guard = 0;
  while(in >> token && ++guard < 50000000)
  {
    std::string t;
    for(char c : token) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if(!t.empty() && (t[0] == '-' || t[0] == '+')) t.erase(0, 1);
    if(t == "nan" || t == "inf" || t == "infinity" || t.rfind("nan(", 0) == 0) return true;
  }
  return false;
}

CGAL_BOF_INLINE std::string check_mesh_file(const std::string& file)
{
  const std::string ext = lowercase_extension(file);
  if(ext != "off" && ext != "obj" && ext != "ply" && ext != "stl")
    throw Invalid_input(file, "unsupported file extension '" + ext + "' (expected .off, .obj, .ply or .stl)");
  {
    std::ifstream probe(file, std::ios::binary | std::ios::ate);
    if(!probe) throw Invalid_input(file, "cannot open the file (missing or unreadable)");
    const std::streamoff end = probe.tellg();
    if(end <= 0) throw Invalid_input(file, "the file is empty");
  }
  if(ext == "ply")
  {
    // CGAL's PLY reader trusts the header and the list lengths: check them first.
    const std::string problem = check_ply_structure(file);
    if(!problem.empty()) throw Invalid_input(file, problem);
  }
  return ext;
}

CGAL_BOF_INLINE void triangulate_polygon_coordinates(const std::vector<std::size_t>& poly,
                                                     const std::vector<std::array<double, 3>>& xyz,
                                                     std::vector<std::vector<std::size_t>>& out)
{
  const std::size_t m = poly.size();
  double nx = 0, ny = 0, nz = 0;
  for(std::size_t i = 0; i < m; ++i)
  {
    const std::array<double, 3>& a = xyz[i];
    const std::array<double, 3>& b = xyz[(i + 1) % m];
    const double ax = a[0], ay = a[1], az = a[2];
    const double bx = b[0], by = b[1], bz = b[2];
    nx += (ay - by) * (az + bz);
    ny += (az - bz) * (ax + bx);
    nz += (ax - bx) * (ay + by);
  }
  // Drop the coordinate of largest normal component.
  int drop = 2;
  if(std::abs(nx) >= std::abs(ny) && std::abs(nx) >= std::abs(nz)) drop = 0;
  else if(std::abs(ny) >= std::abs(nz)) drop = 1;
  const double sign = (drop == 0 ? nx : drop == 1 ? ny : nz) >= 0 ? 1.0 : -1.0;
  std::vector<std::array<double, 2>> uv(m);
  for(std::size_t i = 0; i < m; ++i)
  {
    const double c[3] = {xyz[i][0], xyz[i][1], xyz[i][2]};
    uv[i] = {c[(drop + 1) % 3], c[(drop + 2) % 3]};
  }
  auto cross = [&](std::size_t a, std::size_t b, std::size_t c) {
    return sign * ((uv[b][0] - uv[a][0]) * (uv[c][1] - uv[a][1]) - (uv[b][1] - uv[a][1]) * (uv[c][0] - uv[a][0]));
  };
  std::vector<std::size_t> ring(m);
  for(std::size_t i = 0; i < m; ++i) ring[i] = i;
  std::size_t guard = 0;
  while(ring.size() > 3 && guard < 4 * m * m)
  {
    bool clipped = false;
    const std::size_t r = ring.size();
    for(std::size_t i = 0; i < r; ++i, ++guard)
    {
      const std::size_t a = ring[(i + r - 1) % r], b = ring[i], c = ring[(i + 1) % r];
      if(cross(a, b, c) <= 0) continue; // reflex or flat
      bool inside = false;
      for(std::size_t j = 0; j < r && !inside; ++j)
      {
        const std::size_t p = ring[j];
        if(p == a || p == b || p == c) continue;
        inside = cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
      }
      if(inside) continue;
      out.push_back({poly[a], poly[b], poly[c]});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
      break;
    }
    if(!clipped) break;
  }
  // Fan on what is left (a triangle, or a polygon without ears).
  for(std::size_t i = 1; i + 1 < ring.size(); ++i)
    out.push_back({poly[ring[0]], poly[ring[i]], poly[ring[i + 1]]});
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_PREPARATION_INTERNAL_READ_TRIANGLE_MESH_IMPL_H
