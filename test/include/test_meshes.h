// Procedural test meshes with known answers, and helpers shared by the test executables.
#ifndef CGAL_BOF_TEST_MESHES_H
#define CGAL_BOF_TEST_MESHES_H

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace bof_test {

struct Soup
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
};

inline Soup tetrahedron()
{
  // regular, edge length 2*sqrt(2)
  return {{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}, {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}}};
}

inline Soup cube()
{
  Soup s;
  for(int i = 0; i < 8; ++i) s.points.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for(auto& f : q)
  {
    s.triangles.push_back({std::size_t(f[0]), std::size_t(f[1]), std::size_t(f[2])});
    s.triangles.push_back({std::size_t(f[0]), std::size_t(f[2]), std::size_t(f[3])});
  }
  return s;
}

// Icosahedron subdivided `levels` times, projected on the sphere of radius `radius`.
inline Soup icosphere(int levels, double radius = 1.0)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  Soup s;
  s.points = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
              {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  s.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for(int l = 0; l < levels; ++l)
  {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
    auto midpoint = [&](std::size_t a, std::size_t b) {
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if(it != mid.end()) return it->second;
      const auto& p = s.points[a];
      const auto& q = s.points[b];
      s.points.push_back({(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2});
      mid[key] = s.points.size() - 1;
      return s.points.size() - 1;
    };
    std::vector<std::array<std::size_t, 3>> next;
    for(const auto& f : s.triangles)
    {
      const std::size_t a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      next.push_back({f[0], a, c});
      next.push_back({f[1], b, a});
      next.push_back({f[2], c, b});
      next.push_back({a, b, c});
    }
    s.triangles.swap(next);
  }
  for(auto& p : s.points)
  {
    const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for(double& c : p) c *= radius / n;
  }
  return s;
}

// A sphere with six thin limbs of different lengths along +-x, +-y, +-z (2562 vertices): six
// extremities, the source at the centre.
inline Soup jack()
{
  Soup s = icosphere(4);
  const double dirs[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const double len[6] = {1.6, 1.2, 1.4, 1.0, 1.8, 1.3};
  for(auto& p : s.points)
  {
    double r = 1;
    for(int k = 0; k < 6; ++k)
    {
      const double c = p[0] * dirs[k][0] + p[1] * dirs[k][1] + p[2] * dirs[k][2];
      if(c > 0.94) r += 1.6 * len[k] * std::pow((c - 0.94) / 0.06, 0.5);
    }
    for(double& x : p) x *= r;
  }
  return s;
}

// Torus of radii R > r around the z axis, nu x nv quads split in triangles.
inline Soup torus(double R, double r, std::size_t nu, std::size_t nv)
{
  Soup s;
  const double pi = 3.14159265358979323846;
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j)
    {
      const double u = 2 * pi * double(i) / double(nu), v = 2 * pi * double(j) / double(nv);
      s.points.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  auto id = [&](std::size_t i, std::size_t j) { return (i % nu) * nv + (j % nv); };
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j)
    {
      s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return s;
}

// Flat grid [0,1]^2 in the z = 0 plane, n x n squares, normals along +z.
inline Soup grid(std::size_t n)
{
  Soup s;
  for(std::size_t j = 0; j <= n; ++j)
    for(std::size_t i = 0; i <= n; ++i) s.points.push_back({double(i) / double(n), double(j) / double(n), 0});
  auto id = [n](std::size_t i, std::size_t j) { return j * (n + 1) + i; };
  for(std::size_t j = 0; j < n; ++j)
    for(std::size_t i = 0; i < n; ++i)
    {
      s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return s;
}

// Moves every vertex radially by a relative random amount in [-amplitude, amplitude].
inline Soup perturbed(Soup s, double amplitude, unsigned seed = 1)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for(auto& p : s.points)
  {
    const double f = 1.0 + u(gen);
    for(double& c : p) c *= f;
  }
  return s;
}

// p -> scale * R p + t, with R the rotation of angle `angle` around the unit axis (ax, ay, az).
inline Soup transformed(Soup s, double angle, std::array<double, 3> axis, double scale, std::array<double, 3> t)
{
  const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  const double x = axis[0] / n, y = axis[1] / n, z = axis[2] / n, c = std::cos(angle), si = std::sin(angle);
  const double R[3][3] = {{c + x * x * (1 - c), x * y * (1 - c) - z * si, x * z * (1 - c) + y * si},
                          {y * x * (1 - c) + z * si, c + y * y * (1 - c), y * z * (1 - c) - x * si},
                          {z * x * (1 - c) - y * si, z * y * (1 - c) + x * si, c + z * z * (1 - c)}};
  for(auto& p : s.points)
  {
    std::array<double, 3> q;
    for(int i = 0; i < 3; ++i) q[i] = scale * (R[i][0] * p[0] + R[i][1] * p[1] + R[i][2] * p[2]) + t[i];
    p = q;
  }
  return s;
}

template <class TriangleMesh>
TriangleMesh to_mesh(const Soup& s)
{
  typedef typename boost::property_traits<typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type Point;
  std::vector<Point> pts;
  for(const auto& p : s.points) pts.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<std::size_t>> polys;
  for(const auto& t : s.triangles) polys.push_back({t[0], t[1], t[2]});
  TriangleMesh tm;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, polys, tm);
  return tm;
}

inline void write_off(const Soup& s, const std::string& file)
{
  std::ofstream out(file);
  out.precision(17);
  out << "OFF\n" << s.points.size() << ' ' << s.triangles.size() << " 0\n";
  for(const auto& p : s.points) out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for(const auto& t : s.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
}

inline void write_text(const std::string& file, const std::string& text)
{
  std::ofstream out(file, std::ios::binary);
  out << text;
}

// The folder of the real benchmark data (BOF_DATA_DIR, else ../shared/data beside the repository).
inline std::string data_dir()
{
  if(const char* d = std::getenv("BOF_DATA_DIR")) return d;
#ifdef BOF_DATA_DIR_DEFAULT
  return BOF_DATA_DIR_DEFAULT;
#else
  return "../shared/data";
#endif
}

inline std::string reference_dir()
{
  if(const char* d = std::getenv("BOF_REFERENCE_DIR")) return d;
#ifdef BOF_REFERENCE_DIR_DEFAULT
  return BOF_REFERENCE_DIR_DEFAULT;
#else
  return "../shared/reference";
#endif
}

inline bool file_exists(const std::string& f)
{
  std::ifstream in(f);
  return static_cast<bool>(in);
}

// A scratch folder for files written by a test.
inline std::string scratch_dir()
{
#ifdef BOF_BINARY_DIR
  const std::string d = std::string(BOF_BINARY_DIR) + "/test_scratch";
#else
  const std::string d = "test_scratch";
#endif
  std::string cmd = "mkdir -p '" + d + "'";
  if(std::system(cmd.c_str()) != 0) return ".";
  return d;
}

} // namespace bof_test

#endif // CGAL_BOF_TEST_MESHES_H
