// Exports the closed curves of a dataset in the tangent space at their mean shape, for studies of
// curve encodings outside C++ (the ablation of the curve encodings in the README was prepared
// with it; every candidate kept was then written as a library quantiser and measured by
// bof_benchmark).
//
// For every model of the dataset (classification-file order): describe it (the library's
// defaults, or read the description from --cache), then embed all curves of all models at the
// global mean shape exactly as `bof` does (`compute_curve_tangent_embedding()`, DP
// reparametrisation, seed --seed). Writes into OUT_DIR:
//   models.tsv   one line per model: index, name, class name
//   curves.f32   float32, row-major, one row per curve: model index, level, loop, level value,
//                relative length, elastic distance to the mean, the 3T tangent coordinates, the
//                centroid, then the T sample positions (x, y, z each; in units of √(mesh area))
//   shape.txt    "rows cols T"
//
// Usage: export_curve_features DATASET OUT_DIR [--cla FILE] [--cache DIR] [--threads N] [--seed S]
#include <CGAL_bof/Datasets/read_dataset.h>
#include <CGAL_bof/Index/Description_cache.h>
#include <CGAL_bof/Index/internal/build_shape_index_steps.h>
#include <CGAL_bof/Vocabulary/Curve_tangent_embedding.h>
#include <CGAL_bof/internal/parallel_for.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
  if(argc < 3)
  {
    std::cerr << "usage: export_curve_features DATASET OUT_DIR [--cla FILE] [--cache DIR] [--threads N] [--seed S]\n";
    return 2;
  }
  std::string cla, cache_dir;
  std::size_t threads = 0;
  unsigned seed = 1;
  for(int i = 3; i + 1 < argc; i += 2)
  {
    const std::string a = argv[i], v = argv[i + 1];
    if(a == "--cla") cla = v;
    else if(a == "--cache") cache_dir = v;
    else if(a == "--threads") threads = std::stoul(v);
    else if(a == "--seed") seed = unsigned(std::stoul(v));
    else
    {
      std::cerr << "export_curve_features: unknown option " << a << '\n';
      return 2;
    }
  }
  try
  {
    const CGAL_bof::Dataset ds = CGAL_bof::read_dataset(argv[1], cla);
    const std::size_t n = ds.models.size();
    std::vector<CGAL_bof::Shape_description> d(n);
    std::unique_ptr<CGAL_bof::Description_cache> cache;
    if(!cache_dir.empty())
    {
      std::filesystem::create_directories(cache_dir);
      cache = std::make_unique<CGAL_bof::Description_cache>(cache_dir);
    }
    std::atomic<std::size_t> done(0);
    CGAL_bof::internal::parallel_for(n, threads, [&](std::size_t m) {
      bool from_cache = false;
      d[m] = CGAL_bof::internal::build_index::describe_file_with_cache(
          ds.models[m].mesh_file, CGAL_bof::Description_options(), cache.get(), from_cache,
          [](const std::string& warning) { std::cerr << "export_curve_features: " << warning << '\n'; });
      const std::size_t k = ++done;
      if(k % 20 == 0 || k == n) std::cerr << "described " << k << " / " << n << '\n';
    });
    std::vector<const CGAL_bof::Closed_curve_3*> all;
    std::vector<std::size_t> owner;
    for(std::size_t m = 0; m < n; ++m)
      for(const auto& c : d[m].curves)
      {
        all.push_back(&c);
        owner.push_back(m);
      }
    const CGAL_bof::Curve_tangent_embedding e = CGAL_bof::compute_curve_tangent_embedding(
        all, CGAL_bof::parameters::number_of_threads(threads).random_seed(seed));
    const Eigen::Index T = e.number_of_samples(), cols = 9 + 6 * T;
    std::filesystem::create_directories(argv[2]);
    const std::filesystem::path out(argv[2]);
    std::ofstream models(out / "models.tsv");
    for(std::size_t m = 0; m < n; ++m)
      models << m << '\t' << ds.models[m].name << '\t' << ds.class_names[ds.models[m].class_index] << '\n';
    std::ofstream f(out / "curves.f32", std::ios::binary);
    std::vector<float> row(static_cast<std::size_t>(cols));
    for(std::size_t i = 0; i < all.size(); ++i)
    {
      const CGAL_bof::Closed_curve_3& c = *all[i];
      row[0] = float(owner[i]);
      row[1] = float(c.level);
      row[2] = float(c.loop);
      row[3] = float(c.level_value);
      row[4] = float(c.relative_length);
      row[5] = float(e.distances_to_mean[i]);
      for(Eigen::Index j = 0; j < 3 * T; ++j) row[std::size_t(6 + j)] = float(e.vectors(Eigen::Index(i), j));
      const double unit = c.relative_length > 0 ? c.length / c.relative_length : 1; // √(area of the mesh)
      for(int j = 0; j < 3; ++j) row[std::size_t(6 + 3 * T + j)] = float(c.centroid[std::size_t(j)] / unit);
      for(Eigen::Index s = 0; s < T; ++s)
        for(int j = 0; j < 3; ++j) row[std::size_t(9 + 3 * T + 3 * s + j)] = float(c.position(std::size_t(s))(j) / unit);
      f.write(reinterpret_cast<const char*>(row.data()), std::streamsize(row.size() * sizeof(float)));
    }
    std::ofstream(out / "shape.txt") << all.size() << ' ' << cols << ' ' << T << '\n';
    std::cerr << "wrote " << all.size() << " curves of " << n << " models to " << out << '\n';
  }
  catch(const std::exception& e)
  {
    std::cerr << "export_curve_features: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
