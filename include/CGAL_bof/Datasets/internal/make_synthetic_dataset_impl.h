// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_DATASETS_INTERNAL_MAKE_SYNTHETIC_DATASET_IMPL_H
#define CGAL_BOF_DATASETS_INTERNAL_MAKE_SYNTHETIC_DATASET_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Datasets/make_synthetic_dataset.h>:
// included by it in header-only mode, compiled once into CGAL_bof::compiled with
// CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Datasets/make_synthetic_dataset.h>
#include <CGAL_bof/Datasets/internal/synthetic_meshing.h>
#include <CGAL_bof/internal/parallel_for.h>
#include <CGAL_bof/internal/random.h>
#include <CGAL_bof/version.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OFF.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL_bof {

CGAL_BOF_INLINE std::vector<Synthetic_class> all_synthetic_classes()
{
  return {Synthetic_class::QUADRUPED, Synthetic_class::HUMANOID, Synthetic_class::SNAKE,
          Synthetic_class::PLIERS,    Synthetic_class::OCTOPUS,  Synthetic_class::HAND,
          Synthetic_class::BIRD};
}

CGAL_BOF_INLINE std::string synthetic_class_name(Synthetic_class c)
{
  switch(c)
  {
  case Synthetic_class::QUADRUPED: return "quadruped";
  case Synthetic_class::HUMANOID: return "humanoid";
  case Synthetic_class::SNAKE: return "snake";
  case Synthetic_class::PLIERS: return "pliers";
  case Synthetic_class::OCTOPUS: return "octopus";
  case Synthetic_class::HAND: return "hand";
  case Synthetic_class::BIRD: return "bird";
  }
  return "unknown";
}

CGAL_BOF_INLINE Synthetic_class synthetic_class_from_name(const std::string& name)
{
  for(Synthetic_class c : all_synthetic_classes())
    if(synthetic_class_name(c) == name) return c;
  std::string known;
  for(Synthetic_class c : all_synthetic_classes()) known += (known.empty() ? "" : ", ") + synthetic_class_name(c);
  throw Invalid_input("synthetic dataset", "unknown class '" + name + "' (known: " + known + ")");
}

/// \cond SKIP_IN_MANUAL
namespace internal {
namespace synthetic {

inline std::size_t class_number(Synthetic_class c) { return static_cast<std::size_t>(c); }

// The whole generation of one model, as a soup.
CGAL_BOF_INLINE Synthetic_model_info make_model_soup(Synthetic_class c, std::size_t model_index, std::size_t pose_index,
                                                     std::uint64_t seed, std::size_t target, Soup& out)
{
  if(target < 100) throw Invalid_input("synthetic dataset", "target_number_of_vertices must be at least 100");
  Synthetic_model_info info;
  info.shape_class = c;
  info.model_index = model_index;
  info.pose_index = pose_index;
  info.seed = seed;
  Random shape_rng(Random::hash({seed, 0x5348415045ull /* "SHAPE" */, class_number(c), model_index}));
  const Skeleton sk = build_skeleton(c, shape_rng);
  Random pose_rng(Random::hash({seed, 0x504F5345ull /* "POSE" */, class_number(c), pose_index}));

  // Radius bound from an estimate of the area (sum of the primitive areas, with overlaps).
  double area_estimate = 0;
  for(const Primitive& p : sk.prims)
  {
    if(p.ellipsoid)
    {
      const double a = p.semi.x(), b = p.semi.y(), cc = p.semi.z(), e = 1.6075;
      area_estimate += 4 * pi * std::pow((std::pow(a * b, e) + std::pow(a * cc, e) + std::pow(b * cc, e)) / 3, 1 / e);
    }
    else
      area_estimate += pi * (p.ra + p.rb) * (p.b - p.a).norm() + 2 * pi * (p.ra * p.ra + p.rb * p.rb) * 0.5;
  }
  const double lo = 0.75 * double(target), hi = 1.35 * double(target);
  std::string last_reason;
  for(int pose_attempt = 0; pose_attempt < 4; ++pose_attempt)
  {
    ++info.pose_attempts;
    const Posed_shape shape = pose_skeleton(sk, pose_rng, pose_index, pose_index == synthetic_rest_pose);
    double rb = std::sqrt(0.5 * area_estimate / double(target));
    bool have_best = false;
    Soup best;
    Mesh_check best_check;
    double best_rb = 0, best_err = 0;
    int invalid = 0;
    for(int pass = 0; pass < 5; ++pass)
    {
      ++info.meshing_attempts;
      Soup soup = mesh_shape(shape, rb);
      Mesh_check check = orient_and_check(soup);
      if(check.valid)
      {
        // every limb tip must be near the mesh
        for(std::size_t i = 0; i < shape.tip_origin.size() && check.valid; ++i)
        {
          Vec3 s = Vec3::Zero();
          if(!shape.ray_crossing(shape.tip_origin[i], shape.tip_dir[i], 0.25 * shape.tip_radius[i], 1e9, s)) continue;
          double best_d = std::numeric_limits<double>::infinity();
          for(const auto& p : soup.points) best_d = (std::min)(best_d, (Vec3(p[0], p[1], p[2]) - s).norm());
          if(best_d > 2 * rb)
          {
            check.valid = false;
            check.reason = "a limb tip is missing from the mesh";
          }
        }
      }
      const double n = double(soup.points.size());
      if(!check.valid)
      {
        last_reason = check.reason;
        if(++invalid == 2) break; // twice with this pose: another pose
        rb *= 0.8;                // another (finer) mesh criterion
        continue;
      }
      const double err = std::abs(std::log(n / double(target)));
      if(!have_best || err < best_err)
      {
        have_best = true;
        best = soup;
        best_check = check;
        best_rb = rb;
        best_err = err;
      }
      if(n >= lo && n <= hi) break;
      rb *= (std::min)(2.0, (std::max)(0.5, std::sqrt(n / double(target))));
    }
    if(have_best)
    {
      out = std::move(best);
      info.vertices = out.points.size();
      info.faces = out.triangles.size();
      info.area = best_check.area;
      info.volume = best_check.volume;
      info.radius_bound = best_rb;
      for(std::size_t i = 0; i < shape.tip_origin.size(); ++i)
      {
        Vec3 s = shape.tip_origin[i];
        shape.ray_crossing(shape.tip_origin[i], shape.tip_dir[i], 0.25 * shape.tip_radius[i], 1e9, s);
        info.extremities.push_back({{s.x(), s.y(), s.z()}});
      }
      return info;
    }
  }
  throw Numerical_error("synthetic " + synthetic_class_name(c) + " model " + std::to_string(model_index) +
                        ": no valid mesh after " + std::to_string(info.meshing_attempts) + " meshings (" +
                        last_reason + ")");
}


inline void append_double(std::string& s, double x)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", x == 0 ? 0.0 : x); // no "-0"
  s += buf;
}

inline void write_file(const std::string& file, const std::string& text)
{
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if(!out) throw Invalid_input(file, "cannot open the file for writing");
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if(!out) throw Invalid_input(file, "cannot write the file (disk full?)");
}


// The soup as an ASCII OFF file, 9 significant digits, written by CGAL's OFF writer.
inline void write_off(const std::string& file, const Soup& soup)
{
  std::vector<CGAL::Epick::Point_3> points;
  points.reserve(soup.points.size());
  for(const auto& p : soup.points) points.emplace_back(p[0], p[1], p[2]);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if(!out) throw Invalid_input(file, "cannot open the file for writing");
  if(!CGAL::IO::write_OFF(out, points, soup.triangles, CGAL::parameters::stream_precision(9)) || !(out.close(), out))
    throw Invalid_input(file, "cannot write the file (disk full?)");
}

} // namespace synthetic
} // namespace internal
/// \endcond

CGAL_BOF_INLINE Synthetic_dataset make_synthetic_dataset(const std::string& out_dir,
                                                const Synthetic_dataset_options& options)
{
  namespace fs = std::filesystem;
  namespace syn = internal::synthetic;
  const auto t0 = std::chrono::steady_clock::now();
  if(options.classes.empty()) throw Invalid_input(out_dir, "no class to generate");
  if(options.models_per_class == 0) throw Invalid_input(out_dir, "models_per_class must be at least 1");
  for(std::size_t i = 0; i < options.classes.size(); ++i)
    for(std::size_t j = i + 1; j < options.classes.size(); ++j)
      if(options.classes[i] == options.classes[j])
        throw Invalid_input(out_dir, "class '" + synthetic_class_name(options.classes[i]) + "' is listed twice");
  if(options.target_number_of_vertices < 100)
    throw Invalid_input(out_dir, "target_number_of_vertices must be at least 100");

  Synthetic_dataset ds;
  ds.directory = out_dir;
  ds.mesh_directory = (fs::path(out_dir) / "meshes").string();
  ds.cla_file = (fs::path(out_dir) / options.cla_file_name).string();
  ds.csv_file = (fs::path(out_dir) / "classes.csv").string();
  {
    std::error_code ec;
    fs::create_directories(ds.mesh_directory, ec);
    if(ec || !fs::is_directory(ds.mesh_directory))
      throw Invalid_input(ds.mesh_directory, "cannot create the folder" + (ec ? ": " + ec.message() : std::string()));
  }
  const std::size_t n = options.classes.size() * options.models_per_class;
  for(Synthetic_class c : options.classes) ds.class_names.push_back(synthetic_class_name(c));
  ds.models.resize(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    Synthetic_dataset_entry& e = ds.models[i];
    e.id = std::to_string(i);
    e.stem = "S" + e.id;
    e.file = (fs::path(ds.mesh_directory) / (e.stem + ".off")).string();
    e.class_name = ds.class_names[i / options.models_per_class];
  }
  // Remove stale generated meshes.
  {
    std::error_code ec;
    for(const auto& de : fs::directory_iterator(ds.mesh_directory, ec))
    {
      const std::string name = de.path().filename().string();
      if(name.size() < 6 || name[0] != 'S' || name.substr(name.size() - 4) != ".off") continue;
      const std::string digits = name.substr(1, name.size() - 5);
      if(digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) continue;
      if(digits.size() > 1 && digits[0] == '0') continue;
      if(std::stoull(digits) >= n) fs::remove(de.path(), ec);
    }
  }

  std::size_t done = 0;
  std::mutex mutex;
  internal::parallel_for(n, options.number_of_threads, [&](std::size_t i) {
    Synthetic_dataset_entry& e = ds.models[i];
    const Synthetic_class c = options.classes[i / options.models_per_class];
    const std::size_t m = i % options.models_per_class;
    syn::Soup soup;
    e.info = syn::make_model_soup(c, m, m, options.seed, options.target_number_of_vertices, soup);
    syn::write_off(e.file, soup);
    std::lock_guard<std::mutex> lock(mutex);
    ++done;
    if(options.progress) options.progress(done, n, e.file);
  });

  // .cla, classes.csv, stats.tsv, SOURCE.md
  {
    std::string cla = "PSB 1\n" + std::to_string(ds.class_names.size()) + " " + std::to_string(n) + "\n";
    std::string csv = "model,class\n";
    for(std::size_t c = 0; c < ds.class_names.size(); ++c)
    {
      cla += "\n" + ds.class_names[c] + " 0 " + std::to_string(options.models_per_class) + "\n";
      for(std::size_t m = 0; m < options.models_per_class; ++m)
      {
        const Synthetic_dataset_entry& e = ds.models[c * options.models_per_class + m];
        cla += e.id + "\n";
        csv += e.stem + "," + e.class_name + "\n";
      }
    }
    syn::write_file(ds.cla_file, cla);
    syn::write_file(ds.csv_file, csv);
    std::string tsv = "model\tclass\tV\tF\tboundary_edges\tcomponents\teuler\tarea\tvolume\tmeshings\tposes\n";
    for(const Synthetic_dataset_entry& e : ds.models)
    {
      tsv += e.stem + "\t" + e.class_name + "\t" + std::to_string(e.info.vertices) + "\t" + std::to_string(e.info.faces) +
             "\t0\t1\t2\t";
      syn::append_double(tsv, e.info.area);
      tsv += "\t";
      syn::append_double(tsv, e.info.volume);
      tsv += "\t" + std::to_string(e.info.meshing_attempts) + "\t" + std::to_string(e.info.pose_attempts) + "\n";
    }
    syn::write_file((fs::path(out_dir) / "stats.tsv").string(), tsv);
    std::string md = "# Synthetic non-rigid dataset (generated)\n\n"
                     "Generated by CGAL_bof " CGAL_BOF_VERSION_STRING " (`CGAL_bof::make_synthetic_dataset()`, "
                     "include/CGAL_bof/Datasets/make_synthetic_dataset.h): implicit smooth unions of capsules and "
                     "ellipsoids on posed skeletons, meshed with CGAL's Surface_mesher. Regenerate with\n\n"
                     "    bof_make_dataset OUT_DIR --seed " + std::to_string(options.seed) +
                     " --models-per-class " + std::to_string(options.models_per_class);
    if(options.classes != all_synthetic_classes())
    {
      md += " --classes ";
      for(std::size_t c = 0; c < ds.class_names.size(); ++c) md += (c ? "," : "") + ds.class_names[c];
    }
    if(options.target_number_of_vertices != 2500)
      md += " --target-vertices " + std::to_string(options.target_number_of_vertices);
    md += "\n\n- seed: " + std::to_string(options.seed) + "\n- classes: " + std::to_string(ds.class_names.size()) + " (";
    for(std::size_t c = 0; c < ds.class_names.size(); ++c) md += (c ? ", " : "") + ds.class_names[c];
    md += ")\n- models per class: " + std::to_string(options.models_per_class) +
          "\n- target vertices per model: " + std::to_string(options.target_number_of_vertices) +
          "\n- licence: generated data, no restriction.\n";
    syn::write_file((fs::path(out_dir) / "SOURCE.md").string(), md);
  }
  ds.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return ds;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_DATASETS_INTERNAL_MAKE_SYNTHETIC_DATASET_IMPL_H
