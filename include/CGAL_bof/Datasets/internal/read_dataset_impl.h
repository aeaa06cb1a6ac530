// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_DATASETS_INTERNAL_READ_DATASET_IMPL_H
#define CGAL_BOF_DATASETS_INTERNAL_READ_DATASET_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Datasets/read_dataset.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Datasets/read_dataset.h>

#include <map>

namespace CGAL_bof {

CGAL_BOF_INLINE std::vector<std::size_t> Dataset::class_indices() const
{
  std::vector<std::size_t> out;
  for(const Dataset_model& m : models) out.push_back(m.class_index);
  return out;
}

CGAL_BOF_INLINE std::vector<std::string> Dataset::class_labels() const
{
  std::vector<std::string> out;
  for(const Dataset_model& m : models) out.push_back(class_names[m.class_index]);
  return out;
}

CGAL_BOF_INLINE std::vector<std::size_t> Dataset::class_sizes() const
{
  std::vector<std::size_t> out(class_names.size(), 0);
  for(const Dataset_model& m : models) ++out[m.class_index];
  return out;
}

CGAL_BOF_INLINE std::vector<std::size_t> Dataset::models_of_class(std::size_t c) const
{
  std::vector<std::size_t> out;
  for(std::size_t i = 0; i < models.size(); ++i)
    if(models[i].class_index == c) out.push_back(i);
  return out;
}

CGAL_BOF_INLINE std::size_t Dataset::find_model(const std::string& id) const
{
  for(std::size_t i = 0; i < models.size(); ++i)
    if(models[i].id == id) return i;
  for(std::size_t i = 0; i < models.size(); ++i)
    if(models[i].name == id) return i;
  return models.size();
}

CGAL_BOF_INLINE Classification Dataset::classification() const
{
  Classification c;
  c.file = classification_file;
  for(const std::string& n : class_names) c.add_class(n, {});
  for(const Dataset_model& m : models) c.classes[m.class_index].models.push_back(m.id);
  return c;
}

namespace internal {

CGAL_BOF_INLINE bool is_mesh_extension(const std::filesystem::path& p)
{
  const std::string e = lowercase(p.extension().string());
  return e == ".off" || e == ".obj" || e == ".ply" || e == ".stl";
}

CGAL_BOF_INLINE bool path_is_directory(const std::filesystem::path& p)
{
  std::error_code ec;
  return std::filesystem::is_directory(p, ec);
}

CGAL_BOF_INLINE bool path_is_file(const std::filesystem::path& p)
{
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec);
}

CGAL_BOF_INLINE std::string folder_name(const std::filesystem::path& folder)
{
  std::filesystem::path p = folder.lexically_normal();
  if(p.filename().empty()) p = p.parent_path();
  std::string name = p.filename().string();
  if(name.empty() || name == "." || name == "..")
  {
    std::error_code ec;
    const std::filesystem::path c = std::filesystem::weakly_canonical(folder, ec);
    if(!ec && !c.filename().empty()) name = c.filename().string();
  }
  return name;
}

CGAL_BOF_INLINE bool has_no_digit(const std::string& s)
{
  for(char c : s)
    if(c >= '0' && c <= '9') return false;
  return true;
}

CGAL_BOF_INLINE std::filesystem::path choose_classification_file(const std::filesystem::path& folder, const std::string& given)
{
  namespace fs = std::filesystem;
  if(!given.empty())
  {
    const fs::path p(given);
    if(path_is_file(p)) return p;
    if(p.is_relative() && path_is_file(folder / p)) return folder / p;
    throw Invalid_input(given, p.is_relative() ? "the classification file does not exist (looked here and in " +
                                                     folder.string() + ")"
                                               : "the classification file does not exist");
  }
  const std::vector<fs::path> clas = list_files(folder, [](const fs::path& p) { return lowercase(p.extension().string()) == ".cla"; });
  const std::string name = folder_name(folder);
  for(const fs::path& c : clas)
    if(c.stem().string() == name) return c;
  if(clas.size() == 1) return clas.front();
  if(clas.size() > 1)
  {
    std::string list;
    for(const fs::path& c : clas) list += (list.empty() ? "" : ", ") + c.filename().string();
    throw Invalid_input(folder.string(), "holds several .cla files (" + list + ") and none is named " + name +
                                             ".cla: pass the one to use explicitly (bof_benchmark --cla FILE)");
  }
  if(path_is_file(folder / "classes.csv")) return folder / "classes.csv";
  throw Invalid_input(folder.string(), "holds no classification file: expected a PSB .cla file or classes.csv beside meshes/");
}

} // namespace internal

CGAL_BOF_INLINE Dataset read_dataset(const std::string& folder, const std::string& classification_file)
{
  namespace fs = std::filesystem;
  const fs::path dir(folder);
  {
    std::error_code ec;
    if(!fs::exists(dir, ec)) throw Invalid_input(folder, "the dataset folder does not exist");
  }
  if(!internal::path_is_directory(dir)) throw Invalid_input(folder, "is not a folder (a dataset is a folder holding meshes/)");
  const fs::path mesh_dir = dir / "meshes";
  if(!internal::path_is_directory(mesh_dir))
    throw Invalid_input(folder, "has no meshes/ subfolder (a dataset folder holds meshes/*.off and a .cla file or classes.csv)");

  const fs::path cla = internal::choose_classification_file(dir, classification_file);
  const Classification classification = read_classification(cla.string());

  const std::vector<fs::path> meshes = internal::list_files(mesh_dir, internal::is_mesh_extension);
  if(meshes.empty()) throw Invalid_input(mesh_dir.string(), "holds no mesh file (.off, .obj, .ply or .stl)");
  std::map<std::string, std::vector<std::size_t>> by_stem, by_suffix;
  for(std::size_t i = 0; i < meshes.size(); ++i)
  {
    const std::string stem = meshes[i].stem().string();
    by_stem[stem].push_back(i);
    // every id that `stem` = non-digit prefix + id maps here
    for(std::size_t k = 1; k < stem.size() && !(stem[k - 1] >= '0' && stem[k - 1] <= '9'); ++k)
      by_suffix[stem.substr(k)].push_back(i);
  }

  Dataset d;
  d.folder = folder;
  d.name = internal::folder_name(dir);
  d.classification_file = cla.string();
  std::vector<std::size_t> mesh_owner(meshes.size(), static_cast<std::size_t>(-1));
  std::vector<std::string> missing;
  std::string first_missing;
  for(std::size_t c = 0; c < classification.classes.size(); ++c)
  {
    const Classification::Class& k = classification.classes[c];
    d.class_names.push_back(k.name);
    for(std::size_t i = 0; i < k.models.size(); ++i)
    {
      const std::string& id = k.models[i];
      const std::size_t line = i < k.model_lines.size() ? k.model_lines[i] : 0;
      const std::string where = line > 0 ? "line " + std::to_string(line) + ": " : std::string();
      const std::vector<std::size_t>* found = nullptr;
      auto s = by_stem.find(id);
      if(s != by_stem.end()) found = &s->second;
      else
      {
        auto p = by_suffix.find(id);
        if(p != by_suffix.end()) found = &p->second;
      }
      if(found == nullptr)
      {
        if(missing.empty())
          first_missing = where + "model id '" + id + "' of class '" + k.name + "' has no mesh file in " + mesh_dir.string() +
                          " (expected " + id + ".off, or a prefix without digits followed by the id such as T" + id +
                          ".off; extensions .off, .obj, .ply, .stl)";
        missing.push_back(id);
        continue;
      }
      if(found->size() > 1)
      {
        std::string list;
        for(std::size_t m : *found) list += (list.empty() ? "" : ", ") + meshes[m].filename().string();
        throw Invalid_input(cla.string(), where + "model id '" + id + "' matches several mesh files (" + list +
                                              "): the mapping is ambiguous");
      }
      const std::size_t m = found->front();
      if(mesh_owner[m] != static_cast<std::size_t>(-1))
      {
        const Dataset_model& other = d.models[mesh_owner[m]];
        throw Invalid_input(cla.string(), where + "model ids '" + other.id + "'" +
                                              (other.line > 0 ? " (line " + std::to_string(other.line) + ")" : std::string()) +
                                              " and '" + id + "' both map to " + meshes[m].filename().string());
      }
      mesh_owner[m] = d.models.size();
      Dataset_model dm;
      dm.id = id;
      dm.name = meshes[m].stem().string();
      dm.mesh_file = meshes[m].string();
      dm.class_index = c;
      dm.line = line;
      d.models.push_back(dm);
    }
  }
  if(!missing.empty())
  {
    std::string reason = first_missing;
    if(missing.size() > 1)
    {
      reason += "; " + std::to_string(missing.size() - 1) + " more id(s) without a mesh:";
      for(std::size_t i = 1; i < missing.size() && i <= 10; ++i) reason += " " + missing[i];
      if(missing.size() > 11) reason += " ...";
    }
    throw Invalid_input(cla.string(), reason);
  }
  return d;
}

CGAL_BOF_INLINE std::vector<std::string> find_mesh_files(const std::string& folder)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  if(!fs::is_directory(folder, ec)) throw Invalid_input(folder, "is not a folder");
  std::vector<std::string> out;
  for(fs::recursive_directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end;
      it.increment(ec))
    if(it->is_regular_file(ec) && internal::is_mesh_extension(it->path())) out.push_back(it->path().string());
  if(ec) throw Invalid_input(folder, "cannot be listed (" + ec.message() + ")");
  std::sort(out.begin(), out.end());
  if(out.empty()) throw Invalid_input(folder, "holds no mesh file (.off, .ply, .obj, .stl)");
  return out;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_DATASETS_INTERNAL_READ_DATASET_IMPL_H
