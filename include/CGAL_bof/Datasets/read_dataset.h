// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_DATASETS_READ_DATASET_H
#define CGAL_BOF_DATASETS_READ_DATASET_H

/// \file read_dataset.h
/// Reads a retrieval dataset folder (DESIGN.md §3): `meshes/` plus one classification file.
///
/// \code
/// DIR/meshes/*.off      (also .obj, .ply, .stl; extension case-insensitive)
/// DIR/*.cla             (PSB format, read_classification.h) or DIR/classes.csv (model,class)
/// \endcode
///
/// **Which classification file.** An explicit file is used when given (a path as is, or relative
/// to the dataset folder; `.csv` files are read as `classes.csv` tables, anything else as `.cla`).
/// Otherwise, in this order: `DIR/<folder name>.cla` if it exists; the only `.cla` file of DIR;
/// `DIR/classes.csv` when DIR has no `.cla` file. Several `.cla` files and none named after the
/// folder is an error that lists them (pass one explicitly, as `bof_benchmark --cla FILE` does).
///
/// **Model id → mesh file.** A model id maps to the mesh file of `meshes/` whose stem (file name
/// without extension) equals the id; if there is none, to the mesh whose stem is a non-empty
/// prefix without any digit followed by the id (`12` → `T12.off` or `b12.off`, never `T112.off`).
/// An id with no such file, an id matching several files (`T12.off` and `b12.off`, or `T12.off`
/// and `T12.ply`), and two ids mapping to the same file are errors. Meshes that no id names are
/// ignored (e.g. a `.cla` of a subset).
///
/// **Order.** `Dataset::models` is in the order of the classification file, class by class: the
/// order in which psbTable numbers the models, hence the order of the rows and columns of a
/// distance matrix written for the PSB tools (`write_psb_matrix()`).
///
/// Errors are `Invalid_input` naming the folder or file and the reason (with the line number for
/// a problem located in a classification file): missing folder, no `meshes/` subfolder, no mesh in
/// it, no classification file, an ambiguous choice, a malformed file, an empty class, a duplicated
/// id, an id without a mesh.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Datasets/read_classification.h>
#include <CGAL_bof/exceptions.h>

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofDatasets
/// One model of a `Dataset`.
struct Dataset_model
{
  std::string id;               ///< id in the classification file (`12` for `T12.off` in a `.cla`, `T12` in `classes.csv`)
  std::string name;             ///< stem of the mesh file (`T12`)
  std::string mesh_file;        ///< path of the mesh file
  std::size_t class_index = 0;  ///< index into `Dataset::class_names`
  std::size_t line = 0;         ///< line of the id in the classification file
};

/// \ingroup PkgCGAL_bofDatasets
/// A dataset: models with their mesh files and classes, in classification-file order.
struct Dataset
{
  std::string name;                      ///< the folder name (`shrec10_nonrigid`)
  std::string folder;                    ///< the folder as given
  std::string classification_file;       ///< the `.cla` or `classes.csv` file that was read
  std::vector<std::string> class_names;  ///< classes, in file order
  std::vector<Dataset_model> models;     ///< models, in file order (class by class)

  /// Number of models.
  std::size_t number_of_models() const { return models.size(); }
  /// Number of classes.
  std::size_t number_of_classes() const { return class_names.size(); }
  /// The class index of each model.
  std::vector<std::size_t> class_indices() const;
  /// The class name of each model: the labels for `evaluate_retrieval()`.
  std::vector<std::string> class_labels() const;
  /// The number of models of each class.
  std::vector<std::size_t> class_sizes() const;
  /// The indices (into `models`) of the models of class `c`.
  std::vector<std::size_t> models_of_class(std::size_t c) const;
  /// The index of the model with id (or mesh stem) `id`, or `models.size()` if there is none.
  std::size_t find_model(const std::string& id) const;
  /// The classification (ids grouped by class, in order), e.g. for `write_cla()`.
  Classification classification() const;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

CGAL_BOF_INLINE bool is_mesh_extension(const std::filesystem::path& p);

CGAL_BOF_INLINE bool path_is_directory(const std::filesystem::path& p);

CGAL_BOF_INLINE bool path_is_file(const std::filesystem::path& p);

CGAL_BOF_INLINE std::string folder_name(const std::filesystem::path& folder);

// Sorted list of the entries of `dir` accepted by `keep`.
template <class Keep>
std::vector<std::filesystem::path> list_files(const std::filesystem::path& dir, const Keep& keep)
{
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  std::filesystem::directory_iterator it(dir, ec), end;
  if(ec) throw Invalid_input(dir.string(), "cannot list the folder: " + ec.message());
  for(; it != end; it.increment(ec))
  {
    if(ec) throw Invalid_input(dir.string(), "cannot list the folder: " + ec.message());
    if(path_is_file(it->path()) && keep(it->path())) out.push_back(it->path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

CGAL_BOF_INLINE bool has_no_digit(const std::string& s);

CGAL_BOF_INLINE std::filesystem::path choose_classification_file(const std::filesystem::path& folder, const std::string& given);

} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofDatasets
/// Reads the dataset folder `folder` (see the file documentation for the layout, the choice of
/// the classification file and the id → mesh rule).
///
/// \param folder the dataset folder (holding `meshes/`)
/// \param classification_file an explicit `.cla` or `.csv` file (absolute, relative to the
///        current directory, or relative to `folder`); empty: chosen as documented
/// \throws Invalid_input naming the folder or file and the reason (with a line number for a
///         problem in the classification file)
CGAL_BOF_INLINE Dataset read_dataset(const std::string& folder, const std::string& classification_file = std::string());

/// \ingroup PkgCGAL_bofDatasets
/// The mesh files (`.off`, `.ply`, `.obj`, `.stl`, in any case) below `folder`, recursively,
/// sorted by path: a folder of meshes without any classification, as `bof index` takes it.
/// \throws Invalid_input naming the folder if it is not a folder, cannot be listed or holds no mesh
CGAL_BOF_INLINE std::vector<std::string> find_mesh_files(const std::string& folder);

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Datasets/internal/read_dataset_impl.h>
#endif

#endif // CGAL_BOF_DATASETS_READ_DATASET_H
