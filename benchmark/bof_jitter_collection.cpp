// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// bof_jitter_collection: a synthetic collection of any size for the scaling run of the index
// (benchmark/scaling_run.sh): N copies of the meshes of a labelled folder (copy j is of mesh
// j mod M, in sorted file order), each moved by a random rotation (uniform on SO(3)), a scale in
// [0.5, 2], a translation of up to its bounding-box diagonal, and Gaussian noise on every vertex
// of `--noise` times its mean edge length (default 0.05), so that no two copies are the same
// mesh. Writes OUT/meshes/c<j>.off and OUT/collection.cla (each copy in its source's class).
// Seeded: the same arguments write the same files.
//
//   bof_jitter_collection SOURCE_DIR N OUT_DIR [--noise 0.05] [--seed 1]
//
// SOURCE_DIR holds meshes/ and a .cla file (as ../shared/data/shrec10_nonrigid). Exit code 0 on
// success, 1 on a file error, 2 on bad arguments.
#include <CGAL_bof/Datasets/read_classification.h>
#include <CGAL_bof/Datasets/read_dataset.h>
#include <CGAL_bof/exceptions.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Simple_cartesian.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
typedef CGAL::Simple_cartesian<double>::Point_3 Point;

namespace {

struct Soup
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> faces;
  double mean_edge = 0;
};

Soup read_soup(const std::string& file)
{
  Soup s;
  if(!CGAL::IO::read_polygon_soup(file, s.points, s.faces) || s.points.empty() || s.faces.empty())
    throw CGAL_bof::Invalid_input(file, "cannot be read as a polygon mesh");
  double sum = 0;
  std::size_t n = 0;
  for(const auto& f : s.faces)
    for(std::size_t k = 0; k < f.size(); ++k)
    {
      if(f[k] >= s.points.size()) throw CGAL_bof::Invalid_input(file, "a face refers to a missing vertex");
      sum += std::sqrt(CGAL::squared_distance(s.points[f[k]], s.points[f[(k + 1) % f.size()]]));
      ++n;
    }
  s.mean_edge = sum / double(n);
  return s;
}

// A rotation matrix uniform on SO(3) (a normalised Gaussian quaternion).
std::array<double, 9> random_rotation(std::mt19937_64& rng)
{
  std::normal_distribution<double> g;
  double q[4], n = 0;
  for(double& x : q) n += (x = g(rng)) * x;
  n = std::sqrt(n);
  const double w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
  return {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),     2 * (x * z + y * w),
          2 * (x * y + z * w),     1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
          2 * (x * z - y * w),     2 * (y * z + x * w),     1 - 2 * (x * x + y * y)};
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> pos;
  double noise = 0.05;
  unsigned long seed = 1;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if((a == "--noise" || a == "--seed") && i + 1 < argc)
    {
      (a == "--noise" ? noise = std::atof(argv[++i]) : seed = std::strtoul(argv[++i], nullptr, 10));
      continue;
    }
    if(!a.empty() && a[0] == '-')
    {
      std::cerr << "bof_jitter_collection: unknown option " << a << "\n";
      return 2;
    }
    pos.push_back(a);
  }
  if(pos.size() != 3 || std::atol(pos[1].c_str()) <= 0 || !(noise >= 0))
  {
    std::cerr << "usage: bof_jitter_collection SOURCE_DIR N OUT_DIR [--noise 0.05] [--seed 1]\n";
    return 2;
  }
  const std::size_t N = std::size_t(std::atol(pos[1].c_str()));
  try
  {
    const CGAL_bof::Dataset ds = CGAL_bof::read_dataset(pos[0]);
    const std::vector<std::string> labels = ds.class_labels();
    const std::size_t M = ds.number_of_models();
    std::vector<Soup> soups(M);
    for(std::size_t i = 0; i < M; ++i) soups[i] = read_soup(ds.models[i].mesh_file);
    const fs::path out(pos[2]);
    fs::create_directories(out / "meshes");
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::normal_distribution<double> g;
    std::map<std::string, std::vector<std::string>> classes;
    const int width = int(std::to_string(N - 1).size());
    for(std::size_t j = 0; j < N; ++j)
    {
      const Soup& s = soups[j % M];
      const std::array<double, 9> R = random_rotation(rng);
      const double scale = std::exp(std::log(0.5) + u(rng) * std::log(4.0));
      double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
      for(const Point& p : s.points)
        for(int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], p[c]), hi[c] = std::max(hi[c], p[c]);
      const double diag = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
      const double t[3] = {(2 * u(rng) - 1) * diag, (2 * u(rng) - 1) * diag, (2 * u(rng) - 1) * diag};
      const double sigma = noise * s.mean_edge;
      std::ostringstream name;
      name << "c" << std::setw(width) << std::setfill('0') << j;
      std::ofstream f(out / "meshes" / (name.str() + ".off"));
      f << "OFF\n" << s.points.size() << " " << s.faces.size() << " 0\n" << std::setprecision(9);
      for(const Point& p : s.points)
      {
        const double q[3] = {p.x() + sigma * g(rng), p.y() + sigma * g(rng), p.z() + sigma * g(rng)};
        for(int r = 0; r < 3; ++r) f << (r ? " " : "") << scale * (R[3 * r] * q[0] + R[3 * r + 1] * q[1] + R[3 * r + 2] * q[2]) + t[r];
        f << "\n";
      }
      for(const auto& face : s.faces)
      {
        f << face.size();
        for(std::size_t v : face) f << " " << v;
        f << "\n";
      }
      if(!f) throw CGAL_bof::Invalid_input((out / "meshes" / (name.str() + ".off")).string(), "cannot be written");
      classes[labels[j % M]].push_back(name.str());
    }
    std::ofstream cla(out / "collection.cla");
    cla << "PSB 1\n" << classes.size() << " " << N << "\n";
    for(const auto& c : classes)
    {
      cla << "\n" << c.first << " 0 " << c.second.size() << "\n";
      for(const auto& id : c.second) cla << id << "\n";
    }
    if(!cla) throw CGAL_bof::Invalid_input((out / "collection.cla").string(), "cannot be written");
    std::cout << "wrote " << N << " meshes (" << classes.size() << " classes, copies of " << M << ") to " << out.string() << "\n";
  }
  catch(const std::exception& e)
  {
    std::cerr << "bof_jitter_collection: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
