// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// make_seed_corpus OUT: writes the seed corpora of the fuzz targets and their libFuzzer
// dictionaries, all generated here (nothing is copied from a data set):
//   OUT/corpus/fuzz_mesh_off/   OUT/corpus/fuzz_mesh_ply/   OUT/corpus/fuzz_mesh_obj/
//   OUT/corpus/fuzz_mesh_stl/   OUT/corpus/fuzz_classification/   OUT/corpus/fuzz_eigenbasis_cache/
//   OUT/dict/<target>.dict
// Seeds are named seed_<what>; existing files of a corpus folder (inputs the fuzzer added) are kept.
#include "../benchmark/bof_benchmark_cache.h"

#include <CGAL_bof/Index/Shape_index.h>
#include <CGAL_bof/Index/describe_shape.h>
#include <CGAL_bof/Spectral/Eigenbasis_cache.h>
#include <CGAL_bof/Spectral/compute_laplace_beltrami_eigenbasis.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace bp = CGAL_bof::parameters;

namespace {

// ------------------------------------------------------------------ small meshes
struct Soup
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::size_t>> faces;
};

Soup tetrahedron()
{
  return {{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}, {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}}};
}

Soup octahedron()
{
  return {{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
          {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}}};
}

Soup icosphere(int levels)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  Soup s;
  s.points = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
              {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  s.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
             {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
             {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for(int l = 0; l < levels; ++l)
  {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
    auto midpoint = [&](std::size_t a, std::size_t b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if(it != mid.end()) return it->second;
      const auto p = s.points[a], q = s.points[b];
      s.points.push_back({(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2});
      return mid[key] = s.points.size() - 1;
    };
    std::vector<std::vector<std::size_t>> next;
    for(const auto& f : s.faces)
    {
      const std::size_t a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      next.push_back({f[0], a, c});
      next.push_back({f[1], b, a});
      next.push_back({f[2], c, b});
      next.push_back({a, b, c});
    }
    s.faces.swap(next);
  }
  for(auto& p : s.points)
  {
    const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for(double& c : p) c /= n;
  }
  return s;
}

Soup cube_quads()
{
  Soup s;
  for(int i = 0; i < 8; ++i) s.points.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  s.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return s;
}

// An L-shaped hexagon (non-convex polygon) on a flat sheet.
Soup l_polygon()
{
  return {{{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}}, {{0, 1, 2, 3, 4, 5}}};
}

// Three triangles sharing the edge (0, 1).
Soup non_manifold_edge()
{
  return {{{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}}, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}};
}

// Two tetrahedra sharing vertex 0 (a pinched vertex).
Soup pinched_vertex()
{
  Soup s = tetrahedron();
  const std::size_t o = s.points.size();
  s.points.push_back({3, 3, 3});
  s.points.push_back({3, 1, 1});
  s.points.push_back({1, 3, 1});
  // second tetrahedron (1,1,1), o, o+1, o+2
  s.faces.push_back({0, o, o + 1});
  s.faces.push_back({0, o + 1, o + 2});
  s.faces.push_back({0, o + 2, o});
  s.faces.push_back({o, o + 2, o + 1});
  return s;
}

Soup two_components()
{
  Soup s = tetrahedron();
  Soup t = octahedron();
  const std::size_t o = s.points.size();
  for(auto p : t.points) s.points.push_back({p[0] + 5, p[1], p[2]});
  for(auto f : t.faces) s.faces.push_back({f[0] + o, f[1] + o, f[2] + o});
  return s;
}

// A strip of triangles (only boundary vertices).
Soup strip()
{
  Soup s;
  for(int i = 0; i < 6; ++i)
  {
    s.points.push_back({double(i), 0, 0});
    s.points.push_back({double(i), 1, 0});
  }
  for(std::size_t i = 0; i + 1 < 6; ++i)
  {
    s.faces.push_back({2 * i, 2 * i + 2, 2 * i + 1});
    s.faces.push_back({2 * i + 1, 2 * i + 2, 2 * i + 3});
  }
  return s;
}

Soup with_point(Soup s, std::size_t i, std::array<double, 3> p)
{
  s.points[i] = p;
  return s;
}

// Inward oriented tetrahedron.
Soup flipped(Soup s)
{
  for(auto& f : s.faces) std::reverse(f.begin(), f.end());
  return s;
}

// The tetrahedron with its vertices duplicated per face (cracks closed by merging).
Soup duplicated_vertices()
{
  const Soup t = tetrahedron();
  Soup s;
  for(const auto& f : t.faces)
  {
    std::vector<std::size_t> g;
    for(std::size_t i : f) { g.push_back(s.points.size()); s.points.push_back(t.points[i]); }
    s.faces.push_back(g);
  }
  return s;
}

Soup with_degenerate_faces()
{
  Soup s = octahedron();
  s.points.push_back({0.5, 0.5, 0}); // on the edge (0, 2)... used by a zero-area face
  s.faces.push_back({0, 2, 6});
  s.faces.push_back({0, 0, 1});   // repeated vertex
  s.faces.push_back({0, 2, 4});   // duplicate face
  return s;
}

Soup isolated_vertices()
{
  Soup s = tetrahedron();
  s.points.push_back({9, 9, 9});
  s.points.push_back({std::numeric_limits<double>::quiet_NaN(), 0, 0}); // unused NaN point
  return s;
}

// A sliver with extreme coordinates: finite area, but squared lengths overflow.
Soup extreme_sliver()
{
  return {{{0, 0, 0}, {1e200, 0, 0}, {0, 1e-200, 0}, {0, 0, 1e-200}}, {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}}};
}

Soup tiny_coordinates()
{
  Soup s = tetrahedron();
  for(auto& p : s.points)
    for(double& c : p) c *= 1e-160;
  return s;
}

Soup huge_coordinates()
{
  Soup s = tetrahedron();
  for(auto& p : s.points)
    for(double& c : p) c *= 1e160;
  return s;
}

// ------------------------------------------------------------------ writers
std::string num(double v)
{
  if(std::isnan(v)) return "nan";
  if(std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::string off(const Soup& s, const std::string& header = "OFF")
{
  std::ostringstream o;
  o << header << "\n" << s.points.size() << ' ' << s.faces.size() << " 0\n";
  for(const auto& p : s.points) o << num(p[0]) << ' ' << num(p[1]) << ' ' << num(p[2]) << '\n';
  for(const auto& f : s.faces)
  {
    o << f.size();
    for(std::size_t i : f) o << ' ' << i;
    o << '\n';
  }
  return o.str();
}

void put_be32(std::string& out, std::uint32_t v)
{
  for(int i = 3; i >= 0; --i) out += static_cast<char>((v >> (8 * i)) & 0xff);
}

void put_be_float(std::string& out, float f)
{
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  put_be32(out, u);
}

// OFF BINARY: big-endian int32 counts and indices, float32 coordinates.
std::string off_binary(const Soup& s, std::uint32_t nv_override = 0)
{
  std::string o = "OFF BINARY\n";
  put_be32(o, nv_override ? nv_override : static_cast<std::uint32_t>(s.points.size()));
  put_be32(o, static_cast<std::uint32_t>(s.faces.size()));
  put_be32(o, 0);
  for(const auto& p : s.points)
    for(double c : p) put_be_float(o, static_cast<float>(c));
  for(const auto& f : s.faces)
  {
    put_be32(o, static_cast<std::uint32_t>(f.size()));
    for(std::size_t i : f) put_be32(o, static_cast<std::uint32_t>(i));
    put_be32(o, 0); // no color
  }
  return o;
}

std::string obj(const Soup& s, bool negative = false, bool slashes = false)
{
  std::ostringstream o;
  o << "# generated by make_seed_corpus\no object\n";
  for(const auto& p : s.points) o << "v " << num(p[0]) << ' ' << num(p[1]) << ' ' << num(p[2]) << '\n';
  if(slashes) o << "vt 0 0\nvn 0 0 1\n";
  o << "g group\nusemtl none\n";
  for(const auto& f : s.faces)
  {
    o << 'f';
    for(std::size_t i : f)
    {
      const long idx = negative ? static_cast<long>(i) - static_cast<long>(s.points.size()) : static_cast<long>(i) + 1;
      o << ' ' << idx;
      if(slashes) o << "/1/1";
    }
    o << '\n';
  }
  return o.str();
}

std::string ply_ascii(const Soup& s, bool extra = false)
{
  std::ostringstream o;
  o << "ply\nformat ascii 1.0\ncomment generated\nelement vertex " << s.points.size()
    << "\nproperty float x\nproperty float y\nproperty float z\n";
  if(extra) o << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  o << "element face " << s.faces.size() << "\nproperty list uchar int vertex_indices\n";
  if(extra) o << "element edge 1\nproperty int vertex1\nproperty int vertex2\n";
  o << "end_header\n";
  for(const auto& p : s.points)
  {
    o << num(p[0]) << ' ' << num(p[1]) << ' ' << num(p[2]);
    if(extra) o << " 255 0 0";
    o << '\n';
  }
  for(const auto& f : s.faces)
  {
    o << f.size();
    for(std::size_t i : f) o << ' ' << i;
    o << '\n';
  }
  if(extra) o << "0 1\n";
  return o.str();
}

template <class T>
void put_le(std::string& out, T v, bool big_endian)
{
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if(big_endian)
    for(std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.append(b, sizeof(T));
}

// Binary PLY with double coordinates and uint32 list counts when `wide`, else float / uchar.
std::string ply_binary(const Soup& s, bool big_endian, bool wide = false, std::uint32_t list_count_override = 0)
{
  std::string o = std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex " + std::to_string(s.points.size()) + "\n";
  const char* ct = wide ? "double" : "float";
  o += std::string("property ") + ct + " x\nproperty " + ct + " y\nproperty " + ct + " z\n";
  o += "element face " + std::to_string(s.faces.size()) + "\n";
  o += wide ? "property list uint int vertex_indices\n" : "property list uchar int vertex_indices\n";
  o += "end_header\n";
  for(const auto& p : s.points)
    for(double c : p)
    {
      if(wide) put_le<double>(o, c, big_endian);
      else put_le<float>(o, static_cast<float>(c), big_endian);
    }
  for(const auto& f : s.faces)
  {
    if(wide) put_le<std::uint32_t>(o, list_count_override ? list_count_override : static_cast<std::uint32_t>(f.size()), big_endian);
    else put_le<std::uint8_t>(o, static_cast<std::uint8_t>(f.size()), big_endian);
    for(std::size_t i : f) put_le<std::int32_t>(o, static_cast<std::int32_t>(i), big_endian);
  }
  return o;
}

std::string stl_ascii(const Soup& s)
{
  std::ostringstream o;
  o << "solid seed\n";
  for(const auto& f : s.faces)
  {
    o << "  facet normal 0 0 0\n    outer loop\n";
    for(std::size_t i : f)
      o << "      vertex " << num(s.points[i][0]) << ' ' << num(s.points[i][1]) << ' ' << num(s.points[i][2]) << '\n';
    o << "    endloop\n  endfacet\n";
  }
  o << "endsolid seed\n";
  return o.str();
}

std::string stl_binary(const Soup& s, const std::string& header_text = "binary STL seed", std::uint32_t count_override = 0)
{
  std::string o = header_text;
  o.resize(80, ' ');
  put_le<std::uint32_t>(o, count_override ? count_override : static_cast<std::uint32_t>(s.faces.size()), false);
  for(const auto& f : s.faces)
  {
    for(int k = 0; k < 3; ++k) put_le<float>(o, 0.f, false);
    for(std::size_t j = 0; j < 3; ++j)
      for(int k = 0; k < 3; ++k) put_le<float>(o, static_cast<float>(s.points[f[j]][k]), false);
    put_le<std::uint16_t>(o, 0, false);
  }
  return o;
}

// ------------------------------------------------------------------ output
struct Writer
{
  fs::path root;
  std::size_t files = 0;

  void seed(const std::string& target, const std::string& name, const std::string& bytes)
  {
    const fs::path dir = root / "corpus" / target;
    fs::create_directories(dir);
    std::ofstream out(dir / ("seed_" + name), std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if(!out) throw std::runtime_error("cannot write " + (dir / name).string());
    ++files;
  }

  void dict(const std::string& target, const std::vector<std::string>& words)
  {
    fs::create_directories(root / "dict");
    std::ofstream out(root / "dict" / (target + ".dict"), std::ios::trunc);
    for(const std::string& w : words)
    {
      out << '"';
      for(unsigned char c : w)
      {
        if(c == '"' || c == '\\') out << '\\' << c;
        else if(c >= 32 && c < 127) out << c;
        else
        {
          static const char* hex = "0123456789ABCDEF";
          out << "\\x" << hex[c >> 4] << hex[c & 15];
        }
      }
      out << "\"\n";
    }
  }
};

std::string truncated(const std::string& s, double fraction)
{
  return s.substr(0, static_cast<std::size_t>(fraction * static_cast<double>(s.size())));
}

void mesh_seeds(Writer& w)
{
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const std::vector<std::pair<std::string, Soup>> soups = {
      {"tetrahedron", tetrahedron()},
      {"octahedron", octahedron()},
      {"icosphere1", icosphere(1)},
      {"cube_quads", cube_quads()},
      {"l_polygon", l_polygon()},
      {"non_manifold_edge", non_manifold_edge()},
      {"pinched_vertex", pinched_vertex()},
      {"two_components", two_components()},
      {"strip", strip()},
      {"inward", flipped(tetrahedron())},
      {"duplicated_vertices", duplicated_vertices()},
      {"degenerate_faces", with_degenerate_faces()},
      {"isolated_vertices", isolated_vertices()},
      {"nan_vertex", with_point(tetrahedron(), 2, {0, nan, 0})},
      {"inf_vertex", with_point(tetrahedron(), 1, {inf, 0, 0})},
      {"extreme_sliver", extreme_sliver()},
      {"tiny_coordinates", tiny_coordinates()},
      {"huge_coordinates", huge_coordinates()},
      {"flat", with_point(with_point(tetrahedron(), 0, {0, 0, 0}), 3, {1, 1, 0})},
  };
  // OFF
  for(const auto& [name, s] : soups) w.seed("fuzz_mesh_off", name + ".off", off(s));
  const std::string ico = off(icosphere(1));
  w.seed("fuzz_mesh_off", "truncated.off", truncated(ico, 0.6));
  w.seed("fuzz_mesh_off", "huge_counts.off", "OFF\n2000000000 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  w.seed("fuzz_mesh_off", "negative_counts.off", "OFF\n-3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  w.seed("fuzz_mesh_off", "index_out_of_range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  w.seed("fuzz_mesh_off", "negative_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n");
  w.seed("fuzz_mesh_off", "huge_degree.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000000 0 1 2\n");
  w.seed("fuzz_mesh_off", "real_degree.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3.5e20 0 1 2\n");
  w.seed("fuzz_mesh_off", "degree_2.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n3 0 1 2\n");
  w.seed("fuzz_mesh_off", "comments.off", "# comment\nOFF # after\n# counts\n4 4 6\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n"
                                          "3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n");
  w.seed("fuzz_mesh_off", "coff.off", "COFF\n4 4 0\n1 1 1 255 0 0 255\n1 -1 -1 0 255 0 255\n-1 1 -1 0 0 255 255\n"
                                      "-1 -1 1 9 9 9 255\n3 0 1 2 1 0 0\n3 0 3 1\n3 0 2 3\n3 1 3 2\n");
  w.seed("fuzz_mesh_off", "noff.off", "NOFF\n4 4 0\n1 1 1 1 0 0\n1 -1 -1 0 1 0\n-1 1 -1 0 0 1\n-1 -1 1 1 1 1\n"
                                      "3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n");
  w.seed("fuzz_mesh_off", "homogeneous.off", "4OFF\n4 4 0\n1 1 1 1\n1 -1 -1 2\n-1 1 -1 0\n-1 -1 1 1\n"
                                             "3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n");
  w.seed("fuzz_mesh_off", "stoff.off", "STOFF\n4 4 0\n1 1 1 0 0\n1 -1 -1 1 0\n-1 1 -1 0 1\n-1 -1 1 1 1\n"
                                       "3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n");
  w.seed("fuzz_mesh_off", "ndim.off", "nOFF\n3\n4 4 0\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n");
  w.seed("fuzz_mesh_off", "binary.off", off_binary(tetrahedron()));
  w.seed("fuzz_mesh_off", "binary_icosphere.off", off_binary(icosphere(1)));
  w.seed("fuzz_mesh_off", "binary_huge_counts.off", off_binary(tetrahedron(), 0x7fffffff));
  w.seed("fuzz_mesh_off", "binary_truncated.off", truncated(off_binary(octahedron()), 0.7));
  w.seed("fuzz_mesh_off", "header_only.off", "OFF\n");
  w.seed("fuzz_mesh_off", "no_faces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
  w.seed("fuzz_mesh_off", "not_off.off", "this is not a mesh\n");
  // PLY
  for(const auto& [name, s] : soups) w.seed("fuzz_mesh_ply", name + ".ply", ply_ascii(s));
  w.seed("fuzz_mesh_ply", "extra_properties.ply", ply_ascii(tetrahedron(), true));
  w.seed("fuzz_mesh_ply", "binary_le.ply", ply_binary(tetrahedron(), false));
  w.seed("fuzz_mesh_ply", "binary_be.ply", ply_binary(octahedron(), true));
  w.seed("fuzz_mesh_ply", "binary_le_wide.ply", ply_binary(icosphere(1), false, true));
  w.seed("fuzz_mesh_ply", "binary_be_quads.ply", ply_binary(cube_quads(), true, true));
  w.seed("fuzz_mesh_ply", "binary_truncated.ply", truncated(ply_binary(icosphere(1), false), 0.8));
  w.seed("fuzz_mesh_ply", "binary_huge_list.ply", ply_binary(tetrahedron(), false, true, 0xfffffff0u));
  w.seed("fuzz_mesh_ply", "huge_element_count.ply",
         "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  w.seed("fuzz_mesh_ply", "no_property_vertices.ply",
         "ply\nformat ascii 1.0\nelement vertex 3000000000\nelement face 1\nproperty list uchar int vertex_indices\n"
         "end_header\n3 0 1 2\n");
  w.seed("fuzz_mesh_ply", "negative_list.ply",
         "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list int int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n-1 0 1 2\n");
  w.seed("fuzz_mesh_ply", "header_only.ply", "ply\nformat ascii 1.0\nend_header\n");
  // OBJ
  for(const auto& [name, s] : soups) w.seed("fuzz_mesh_obj", name + ".obj", obj(s));
  w.seed("fuzz_mesh_obj", "negative_indices.obj", obj(icosphere(1), true));
  w.seed("fuzz_mesh_obj", "slashes.obj", obj(cube_quads(), false, true));
  w.seed("fuzz_mesh_obj", "index_zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  w.seed("fuzz_mesh_obj", "out_of_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  w.seed("fuzz_mesh_obj", "very_negative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -2147483648 1 2\n");
  w.seed("fuzz_mesh_obj", "truncated.obj", truncated(obj(icosphere(1)), 0.55));
  // STL
  for(const auto& [name, s] : soups)
  {
    Soup t = s;
    std::vector<std::vector<std::size_t>> tris;
    for(const auto& f : t.faces)
      for(std::size_t i = 1; i + 1 < f.size(); ++i) tris.push_back({f[0], f[i], f[i + 1]});
    t.faces = tris;
    w.seed("fuzz_mesh_stl", name + "_ascii.stl", stl_ascii(t));
    w.seed("fuzz_mesh_stl", name + "_binary.stl", stl_binary(t));
  }
  w.seed("fuzz_mesh_stl", "binary_header_solid.stl", stl_binary(octahedron(), "solid but binary"));
  w.seed("fuzz_mesh_stl", "binary_huge_count.stl", stl_binary(tetrahedron(), "huge", 0xffffffffu));
  w.seed("fuzz_mesh_stl", "binary_truncated.stl", truncated(stl_binary(icosphere(1)), 0.5));
  w.seed("fuzz_mesh_stl", "ascii_truncated.stl", truncated(stl_ascii(octahedron()), 0.5));
  w.seed("fuzz_mesh_stl", "ascii_quad.stl", "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                                            "vertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid q\n");

  w.dict("fuzz_mesh_off", {"OFF", "COFF", "NOFF", "STOFF", "4OFF", "nOFF", "CNOFF", "BINARY", "#", "\n", " 3 ", "nan",
                           "inf", "-1", "1e308", "1e-308", "2147483647", "4294967295", "0.5", std::string("\x00\x00\x00\x03", 4),
                           "\x7f\xff\xff\xff", "\xff\xff\xff\xff", std::string("\x7f\xc0\x00\x00", 4)});
  w.dict("fuzz_mesh_ply", {"ply\n", "format ascii 1.0\n", "format binary_little_endian 1.0\n",
                           "format binary_big_endian 1.0\n", "element vertex ", "element face ", "element edge ",
                           "property float x\n", "property double y\n", "property uchar red\n",
                           "property list uchar int vertex_indices\n", "property list uint uint vertex_index\n",
                           "property int ", "property char ", "property short ", "property ushort ", "property float32 ",
                           "comment ", "obj_info ", "end_header\n", "nan", "-1", "4294967295", "\xff\xff\xff\xff",
                           std::string("\x00\x00\xc0\x7f", 4), std::string("\x00\x00\x80\x7f", 4)});
  w.dict("fuzz_mesh_obj", {"v ", "vt ", "vn ", "f ", "o ", "g ", "s off", "usemtl ", "mtllib ", "#", "/", "//", "-1",
                           "nan", "inf", "2147483647", "-2147483648", "1e308", "\n"});
  w.dict("fuzz_mesh_stl", {"solid ", "endsolid", "facet normal ", "endfacet", "outer loop", "endloop", "vertex ", "nan",
                           "inf", "1e38", std::string("\x00\x00\xc0\x7f", 4), std::string("\x00\x00\x80\x7f", 4), "\xff\xff\xff\xff",
                           std::string("\x01\x00\x00\x00", 4), std::string("\x00\x00\x80\x3f", 4)});
}

void classification_seeds(Writer& w)
{
  const std::string t = "fuzz_classification";
  w.seed(t, "valid.cla", "PSB 1\n2 5\n\nanimal 0 3\n1\n2\n3\n\ndog animal 2\n4\n5\n");
  w.seed(t, "valid_crlf_bom.cla", "\xEF\xBB\xBFPSB 1\r\n1 2\r\nchair 0 2\r\n0\r\n7\r\n");
  w.seed(t, "valid_dataset.cla", "PSB 1\n2 4\nant 0 2\n0\n1\nbird 0 2\n2\n3\n");
  w.seed(t, "valid_dataset_meshes.cla", "PSB 1\n2 4\nant 0 2\nT0\n7\nbird 0 2\nx12\n3\n%%meshes\nT0.off\nT7.ply\nx12.obj\nA3.off\n");
  w.seed(t, "ambiguous_meshes.cla", "PSB 1\n1 1\nant 0 1\n3\n%%meshes\nT3.off\nm3.off\n");
  w.seed(t, "bad_header.cla", "PSB 2\n1 1\na 0 1\n1\n");
  w.seed(t, "too_few_ids.cla", "PSB 1\n1 3\na 0 3\n1\n2\n");
  w.seed(t, "too_many_models.cla", "PSB 1\n1 1\na 0 2\n1\n2\n");
  w.seed(t, "huge_counts.cla", "PSB 1\n999999999999999999 999999999999999999\na 0 999999999999999999\n1\n");
  w.seed(t, "empty_class.cla", "PSB 1\n2 1\na 0 0\nb 0 1\n1\n");
  w.seed(t, "duplicate.cla", "PSB 1\n2 2\na 0 1\n1\nb 0 1\n1\n");
  w.seed(t, "undefined_parent.cla", "PSB 1\n1 1\na zz 1\n1\n");
  w.seed(t, "empty", "");
  w.seed(t, "valid.csv", "model,class\nT0,ant\nT1,ant\nT2,bird\n");
  w.seed(t, "valid_quoted.csv", "\"group\" , Model , CLASS\n1,\"T0\",\"ant, big\"\n1, T1 ,\"a\"\"b\"\n2,T3,bird\n");
  w.seed(t, "valid_dataset_meshes.csv", "class,model\nant,T0\nbird,12\n%%meshes\nT0.off\nm12.stl\n");
  w.seed(t, "bad_quotes.csv", "model,class\n\"T0,ant\nT1\"x,ant\n");
  w.seed(t, "missing_column.csv", "model,kind\nT0,ant\n");
  w.seed(t, "wrong_field_count.csv", "model,class\nT0,ant,extra\n");
  w.seed(t, "duplicate.csv", "model,class\nT0,ant\nT0,bird\n");
  w.seed(t, "header_only.csv", "model,class\n");
  w.seed(t, "class_zero.csv", "model,class\nT0,0\n");
  w.dict(t, {"PSB 1\n", "PSB", " 0 ", "\n", "\r\n", "\xEF\xBB\xBF", "model,class\n", "class,model\n", "model", "class",
             ",", "\"", "\"\"", "%%meshes\n", ".off\n", ".ply\n", ".obj\n", ".stl\n", "T", "999999999999999999",
             "18446744073709551615"});
}

// The mesh of a soup of triangles.
Mesh mesh_of(const Soup& s)
{
  Mesh tm;
  std::vector<Mesh::Vertex_index> v;
  for(const auto& p : s.points) v.push_back(tm.add_vertex(K::Point_3(p[0], p[1], p[2])));
  for(const auto& f : s.faces) tm.add_face(v[f[0]], v[f[1]], v[f[2]]);
  return tm;
}

void eigenbasis_seeds(Writer& w)
{
  const std::string t = "fuzz_eigenbasis_cache";
  auto bytes_of = [](const CGAL_bof::Laplace_beltrami_eigenbasis& b, std::uint64_t fp) {
    std::ostringstream out(std::ios::binary);
    CGAL_bof::write_eigenbasis(out, b, fp);
    return out.str();
  };
  auto with_mode = [](std::uint8_t mode, const std::string& bytes) { return std::string(1, static_cast<char>(mode)) + bytes; };
  const std::uint64_t seed_fingerprint = 0x0123456789abcdefULL; // as in fuzz_eigenbasis_cache.cpp

  const Mesh oct = mesh_of(octahedron());
  const auto np = bp::number_of_eigenpairs(std::size_t(3));
  const std::uint64_t key = CGAL_bof::eigenbasis_fingerprint(oct, np);
  const CGAL_bof::Laplace_beltrami_eigenbasis b_oct = CGAL_bof::compute_laplace_beltrami_eigenbasis(oct, np);
  const Mesh ico = mesh_of(icosphere(1));
  const CGAL_bof::Laplace_beltrami_eigenbasis b_ico =
      CGAL_bof::compute_laplace_beltrami_eigenbasis(ico, bp::number_of_eigenpairs(std::size_t(5)));
  const CGAL_bof::Laplace_beltrami_eigenbasis b_small(Eigen::VectorXd::Constant(1, 0.0), Eigen::MatrixXd::Constant(1, 1, 1.0),
                                                      Eigen::VectorXd::Constant(1, 1.0), 1.0);

  const std::string oct_bytes = bytes_of(b_oct, key);
  w.seed(t, "valid_octahedron", with_mode(0, oct_bytes));
  w.seed(t, "valid_octahedron_fingerprint", with_mode(2, bytes_of(b_oct, seed_fingerprint)));
  w.seed(t, "valid_icosphere", with_mode(0, bytes_of(b_ico, 42)));
  w.seed(t, "valid_one_vertex", with_mode(0, bytes_of(b_small, 7)));
  w.seed(t, "cache_valid", with_mode(4, oct_bytes));
  w.seed(t, "cache_other_k", with_mode(4, bytes_of(b_ico, key)));
  w.seed(t, "cache_corrupt", with_mode(4, truncated(oct_bytes, 0.5)));
  w.seed(t, "wrong_fingerprint", with_mode(2, bytes_of(b_oct, 99)));
  w.seed(t, "truncated", with_mode(0, truncated(oct_bytes, 0.7)));
  w.seed(t, "header_only", with_mode(0, oct_bytes.substr(0, 56)));
  std::string flipped = oct_bytes;
  flipped[100] = static_cast<char>(flipped[100] ^ 0x40);
  w.seed(t, "flipped_byte", with_mode(0, flipped));
  std::string magic = oct_bytes;
  magic[0] = 'X';
  w.seed(t, "bad_magic", with_mode(0, magic));
  std::string version = oct_bytes;
  version[8] = 2;
  w.seed(t, "other_version", with_mode(1, version));
  std::string huge_n = oct_bytes;
  const std::uint64_t big = 0x2000000000000001ULL;
  std::memcpy(&huge_n[24], &big, 8);
  w.seed(t, "huge_n", with_mode(1, huge_n));
  std::string k_gt_n = oct_bytes;
  const std::uint64_t k7 = 7;
  std::memcpy(&k_gt_n[32], &k7, 8);
  w.seed(t, "k_greater_than_n", with_mode(1, k_gt_n));
  std::string nan_value = oct_bytes;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(&nan_value[56 + 8], &nan, 8);
  w.seed(t, "nan_value", with_mode(1, nan_value));
  std::string bad_scale = oct_bytes;
  const double neg = -1.0;
  std::memcpy(&bad_scale[40], &neg, 8);
  w.seed(t, "negative_scale", with_mode(1, bad_scale));
  w.seed(t, "empty", std::string(1, '\0'));
  w.dict(t, {"CGALBOFE", std::string("\x01\x00\x00\x00", 4), std::string("\x00\x00\x00\x00\x00\x00\xf8\x7f", 8),
             std::string("\x00\x00\x00\x00\x00\x00\xf0\x7f", 8), std::string("\x00\x00\x00\x00\x00\x00\xf0\x3f", 8),
             std::string("\xff\xff\xff\xff\xff\xff\xff\xff", 8), std::string("\x06\x00\x00\x00\x00\x00\x00\x00", 8),
             std::string("\x03\x00\x00\x00\x00\x00\x00\x00", 8), std::string("\xef\xcd\xab\x89\x67\x45\x23\x01", 8)});
}

void run_cache_seeds(Writer& w)
{
  const std::string t = "fuzz_run_cache";
  using bof_benchmark::Run_cache;
  auto with_mode = [](std::uint8_t mode, const std::string& bytes) { return std::string(1, static_cast<char>(mode)) + bytes; };
  bof_benchmark::Cached_curves c;
  c.feature_points = 3;
  c.statistics.levels = 2;
  c.statistics.curves = 2;
  c.statistics.curves_per_level = {1, 1};
  for(int level = 1; level <= 2; ++level)
  {
    CGAL_bof::Closed_curve_3::Samples x(3, 8);
    for(int j = 0; j < 8; ++j) x.col(j) = Eigen::Vector3d(std::cos(0.785 * j), std::sin(0.785 * j), 0.0) / 6.0;
    CGAL_bof::Closed_curve_3 curve(x);
    curve.level = level;
    curve.level_value = 0.04 * level;
    curve.length = 2.0 * level;
    curve.relative_length = 0.5 * level;
    curve.original_size = 12;
    c.curves.push_back(curve);
  }
  const std::string curves = Run_cache::serialize_curves(0x1234, c);
  w.seed(t, "curves_valid", with_mode(0, curves));
  w.seed(t, "curves_truncated", with_mode(1, truncated(curves, 0.6)));
  std::string many = curves;
  const std::uint64_t huge = 0x4000000000000001ULL;
  std::memcpy(&many[many.size() - 8 - 2 * (4 + 4 + 80 + 16 + 24 * 8) - 8], &huge, 8);
  w.seed(t, "curves_huge_count", with_mode(1, many));
  bof_benchmark::Cached_method m;
  m.distances = Eigen::MatrixXd::Zero(3, 3);
  m.distances(0, 1) = m.distances(1, 0) = 0.5;
  m.notes = "L1 distance";
  const std::string method = Run_cache::serialize_method(0x5678, m);
  w.seed(t, "method_valid", with_mode(2, method));
  std::string rows = method;
  std::memcpy(&rows[24], &huge, 8);
  w.seed(t, "method_huge_rows", with_mode(3, rows));
  w.seed(t, "empty", std::string(1, '\0'));
  w.dict(t, {"CGALBOFC", "CGALBOFM", std::string("\x01\x00\x00\x00", 4), std::string("\x00\x00\x00\x00\x00\x00\xf8\x7f", 8),
             std::string("\xff\xff\xff\xff\xff\xff\xff\xff", 8), std::string("\x08\x00\x00\x00\x00\x00\x00\x00", 8)});
}


void index_seeds(Writer& w)
{
  const std::string t = "fuzz_index";
  auto with_mode = [](std::uint8_t mode, const std::string& bytes) { return std::string(1, static_cast<char>(mode)) + bytes; };
  std::vector<CGAL_bof::Shape_description> d;
  for(int level : {2, 3})
  {
    Mesh tm = mesh_of(icosphere(level));
    CGAL_bof::prepare_triangle_mesh(tm);
    d.push_back(CGAL_bof::describe_shape(tm, "ico" + std::to_string(level), bp::number_of_eigenpairs(std::size_t(60))));
  }
  const std::string file = (w.root / "index_seed.bofidx").string();
  auto bytes_of = [&](const CGAL_bof::Shape_index& index) {
    index.save(file);
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  };
  const std::string small = bytes_of(CGAL_bof::Shape_index::build(d, {"hks-bof", "shapedna"}, {"a", "b"}));
  w.seed(t, "hks_shapedna", with_mode(0, small));
  w.seed(t, "hks_shapedna_fix", with_mode(1, small));
  w.seed(t, "truncated", with_mode(0, truncated(small, 0.6)));
  std::string version = small;
  version[8] = 2;
  w.seed(t, "other_version", with_mode(0, version));
  std::string count = small;
  const std::uint64_t huge = 0x4000000000000001ULL;
  std::memcpy(&count[16 + 12 + 8 + 5], &huge, 8); // INFO: after the version string "0.1.0"
  w.seed(t, "huge_count", with_mode(1, count));
  bool curves = true;
  for(const auto& x : d) curves = curves && !x.curves.empty();
  if(curves)
  {
    try
    {
      w.seed(t, "bof", with_mode(1, bytes_of(CGAL_bof::Shape_index::build(d, {"bof:dp=0", "bof-paper:clustering=literal"}))));
    }
    catch(const std::exception&)
    {
      // the spheres give too few curves for a vocabulary: the other seeds remain
    }
  }
  std::filesystem::remove(file);
  w.seed(t, "empty", std::string(1, '\0'));
  w.dict(t, {"CGALBOFX", "INFO", "NAME", "METH", "VECS", "END ", "bof", "bof-paper", "hks-bof", "shapedna",
             std::string("\x01\x00\x00\x00", 4), std::string("\x00\x00\xc0\x7f", 4),
             std::string("\xff\xff\xff\xff\xff\xff\xff\xff", 8)});
}

} // namespace

int main(int argc, char** argv)
{
  if(argc != 2)
  {
    std::cerr << "usage: make_seed_corpus OUT_DIR   (writes OUT_DIR/corpus/<target>/seed_* and OUT_DIR/dict/<target>.dict)\n";
    return 2;
  }
  try
  {
    Writer w{fs::path(argv[1])};
    mesh_seeds(w);
    classification_seeds(w);
    eigenbasis_seeds(w);
    run_cache_seeds(w);
    index_seeds(w);
    std::cout << "make_seed_corpus: " << w.files << " seeds in " << (w.root / "corpus").string() << "\n";
  }
  catch(const std::exception& e)
  {
    std::cerr << "make_seed_corpus: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
