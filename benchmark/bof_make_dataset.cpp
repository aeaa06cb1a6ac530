// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// bof_make_dataset: writes the synthetic default dataset of CGAL_bof (meshes/S<id>.off, a PSB .cla
// file, classes.csv, stats.tsv, SOURCE.md) into a folder. See
// include/CGAL_bof/Datasets/make_synthetic_dataset.h for how the shapes are built.
//
//   bof_make_dataset OUT_DIR [--seed S] [--models-per-class N] [--classes a,b,...]
//                    [--target-vertices N] [--threads N] [--quiet]
//
// Progress goes to stderr (unless --quiet), the summary to stdout. Exit code 0 on success, 1 on a
// generation or file error, 2 on bad arguments.

#include <CGAL_bof/Datasets/make_synthetic_dataset.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace {

const char* usage_text =
    "usage: bof_make_dataset OUT_DIR [--seed S] [--models-per-class N] [--classes a,b,...]\n"
    "                        [--target-vertices N] [--threads N] [--quiet]\n"
    "\n"
    "Writes the synthetic non-rigid dataset of CGAL_bof into OUT_DIR: meshes/S<id>.off,\n"
    "synthetic.cla (PSB format), classes.csv, stats.tsv and SOURCE.md.\n"
    "\n"
    "  --seed S              seed of the generator (default 1); the same seed gives the same files\n"
    "  --models-per-class N  models (poses) per class (default 6)\n"
    "  --classes a,b,...     classes to generate, in this order (default: all of\n"
    "                        quadruped,humanoid,snake,pliers,octopus,hand,bird)\n"
    "  --target-vertices N   wanted vertices per mesh (default 2500; at least 100)\n"
    "  --threads N           worker threads, 0 = all cores (default 0); the files do not depend on it\n"
    "  --quiet               no progress on stderr\n"
    "  --help                this text\n";

int usage_error(const std::string& message)
{
  std::cerr << "bof_make_dataset: " << message << "\n\n" << usage_text;
  return 2;
}

// Parses a non-negative integer; false on anything else (sign, garbage, overflow).
bool parse_unsigned(const std::string& s, std::uint64_t& out)
{
  if(s.empty() || s.size() > 20 || s.find_first_not_of("0123456789") != std::string::npos) return false;
  try
  {
    std::size_t pos = 0;
    out = std::stoull(s, &pos);
    return pos == s.size();
  }
  catch(...)
  {
    return false;
  }
}

} // namespace

int main(int argc, char** argv)
{
  CGAL_bof::Synthetic_dataset_options options;
  options.number_of_threads = 0;
  std::string out_dir;
  bool quiet = false;

  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&](std::uint64_t& v, std::uint64_t minimum, std::uint64_t maximum) -> bool {
      if(i + 1 >= argc) return false;
      const std::string s = argv[++i];
      return parse_unsigned(s, v) && v >= minimum && v <= maximum;
    };
    if(a == "--help" || a == "-h")
    {
      std::cout << usage_text;
      return 0;
    }
    else if(a == "--quiet" || a == "-q")
      quiet = true;
    else if(a == "--seed")
    {
      std::uint64_t v = 0;
      if(!value(v, 0, UINT64_MAX)) return usage_error("--seed needs a non-negative integer");
      options.seed = v;
    }
    else if(a == "--models-per-class")
    {
      std::uint64_t v = 0;
      if(!value(v, 1, 100000)) return usage_error("--models-per-class needs an integer between 1 and 100000");
      options.models_per_class = static_cast<std::size_t>(v);
    }
    else if(a == "--target-vertices")
    {
      std::uint64_t v = 0;
      if(!value(v, 100, 10000000)) return usage_error("--target-vertices needs an integer between 100 and 10000000");
      options.target_number_of_vertices = static_cast<std::size_t>(v);
    }
    else if(a == "--threads")
    {
      std::uint64_t v = 0;
      if(!value(v, 0, 1024)) return usage_error("--threads needs an integer between 0 and 1024");
      options.number_of_threads = static_cast<unsigned>(v);
    }
    else if(a == "--classes")
    {
      if(i + 1 >= argc) return usage_error("--classes needs a comma-separated list of class names");
      const std::string list = argv[++i];
      options.classes.clear();
      std::size_t start = 0;
      while(start <= list.size())
      {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        const std::string name = list.substr(start, comma - start);
        try
        {
          const CGAL_bof::Synthetic_class c = CGAL_bof::synthetic_class_from_name(name);
          if(std::find(options.classes.begin(), options.classes.end(), c) != options.classes.end())
            return usage_error("class '" + name + "' is listed twice in --classes");
          options.classes.push_back(c);
        }
        catch(const CGAL_bof::Invalid_input& e)
        {
          return usage_error("--classes: " + e.reason());
        }
        start = comma + 1;
      }
    }
    else if(!a.empty() && a[0] == '-')
      return usage_error("unknown option '" + a + "'");
    else if(out_dir.empty())
      out_dir = a;
    else
      return usage_error("more than one output folder given ('" + out_dir + "' and '" + a + "')");
  }
  if(out_dir.empty()) return usage_error("missing OUT_DIR");

  if(!quiet)
    options.progress = [](std::size_t done, std::size_t total, const std::string& file) {
      std::cerr << "[" << done << "/" << total << "] " << file << "\n";
    };

  CGAL_bof::Synthetic_dataset ds;
  try
  {
    ds = CGAL_bof::make_synthetic_dataset(out_dir, options);
  }
  catch(const std::exception& e)
  {
    std::cerr << "bof_make_dataset: error: " << e.what() << "\n";
    return 1;
  }

  std::vector<std::size_t> nv;
  for(const auto& m : ds.models) nv.push_back(m.info.vertices);
  std::sort(nv.begin(), nv.end());
  const std::size_t median = nv.size() % 2 ? nv[nv.size() / 2] : (nv[nv.size() / 2 - 1] + nv[nv.size() / 2]) / 2;
  std::cout << "dataset: " << ds.directory << "\n"
            << "classes: " << ds.class_names.size() << " (";
  for(std::size_t c = 0; c < ds.class_names.size(); ++c) std::cout << (c ? ", " : "") << ds.class_names[c];
  std::cout << ")\n"
            << "models: " << ds.models.size() << " (" << options.models_per_class << " per class), seed "
            << options.seed << "\n"
            << "vertices per model: min " << nv.front() << ", median " << median << ", max " << nv.back() << "\n"
            << "files: " << ds.cla_file << ", " << ds.csv_file << ", " << ds.mesh_directory << "/S*.off\n"
            << "time: " << ds.seconds << " s\n";
  return 0;
}
