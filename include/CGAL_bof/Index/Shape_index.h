// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INDEX_SHAPE_INDEX_H
#define CGAL_BOF_INDEX_SHAPE_INDEX_H

/// \file Shape_index.h
/// An index of models: names, optional labels, and for each of its methods the trained encoder
/// and one vector per model (DESIGN §7). Built once from the descriptions of a training
/// collection (`build()`), grown with new models (`add()`), kept on disk (`save()`, `load()`),
/// asked for the k nearest models of any description (`query()`), exact search by brute force in
/// parallel: the distance to each model is summed in double precision in a fixed order, and ties
/// are broken by the model's position, so results do not depend on the number of threads.
///
/// The index file (format version 2) is a magic `CGALBOFX`, the format version, then sections,
/// each a 4-character tag, the length of its payload, the payload and the FNV-1a checksum of the
/// payload: `INFO` (the library version that wrote it, the numbers of models and methods),
/// `NAME` (names and labels), `DESC` (the description options), per method `METH` (name,
/// specification, metric, dimension, trained state), `VECS` (the vectors, float32) and `SRCH` (the
/// kind and bytes of its approximate search structure, both empty if it has none), and `END `.
/// Files of version 1 (no `DESC`, no `SRCH`: default description, exact search) are read too. Every size is checked against the file
/// before anything is allocated. `save()` writes to a temporary file in the same folder and
/// renames it, so a crash never leaves a half-written index under the file's name.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Index/Description_options.h>
#include <CGAL_bof/Index/Method_registry.h>
#include <CGAL_bof/Index/Shape_encoder.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIndex
/// One answer of `Shape_index::query()`.
struct Index_match
{
  /// Position of the model in the index.
  std::size_t index = 0;
  /// Its name.
  std::string name;
  /// Its label (empty if the index has none).
  std::string label;
  /// The method's distance from the query.
  double distance = 0;
};

/// \ingroup PkgCGAL_bofIndex
/// The matrix of the distances under `metric` between the vectors `rows[i]` (each of `dimension`
/// floats), computed in parallel on `number_of_threads` threads (0: all cores); zero diagonal,
/// symmetric, each entry `vector_distance()` (independent of the number of threads).
CGAL_BOF_INLINE Eigen::MatrixXd vector_distance_matrix(const std::vector<const float*>& rows, std::size_t dimension,
                                                       Vector_metric metric, std::size_t number_of_threads = 0);

/// \ingroup PkgCGAL_bofIndex
/// An index of models (see the file documentation).
class Shape_index
{
public:
  /// An empty index (no model, no method).
  Shape_index() = default;

  /// An index of trained methods and their vectors: `vectors[m]` holds `names.size()` rows of
  /// `encoders[m]->dimension()` floats (row-major), `labels` is empty or one per name (what
  /// `build_shape_index()` assembles).
  /// \throws Invalid_input if the sizes disagree, a value is not finite or a method is given twice
  CGAL_BOF_INLINE Shape_index(std::vector<std::shared_ptr<const Shape_encoder>> encoders, std::vector<std::vector<float>> vectors,
                              std::vector<std::string> names, std::vector<std::string> labels = std::vector<std::string>(),
                              const Description_options& description = Description_options());

  /// Trains every method of `methods` (specifications, see `Method_registry`) on `descriptions`
  /// and adds them to the index, in order. `labels` is empty or holds one label per description.
  /// \throws Invalid_input for an unknown or bad method, a model a method cannot encode (named)
  CGAL_BOF_INLINE static Shape_index build(const std::vector<Shape_description>& descriptions, const std::vector<std::string>& methods,
                                           const std::vector<std::string>& labels = std::vector<std::string>(),
                                           const Training_options& options = Training_options());

  /// Encodes `d` with every method and appends it (the trained state is not changed).
  /// \throws Invalid_input if a method cannot encode it (the index is then unchanged)
  CGAL_BOF_INLINE void add(const Shape_description& d, const std::string& label = std::string());

  /// The k nearest models of `d` under method `method` (position in `methods()`), nearest first.
  CGAL_BOF_INLINE std::vector<Index_match> query(const Shape_description& d, std::size_t k, std::size_t method = 0,
                                                 std::size_t number_of_threads = 0) const;
  /// The k nearest models of an encoded vector under method `method`.
  CGAL_BOF_INLINE std::vector<Index_match> query_vector(const std::vector<float>& x, std::size_t k, std::size_t method = 0,
                                                        std::size_t number_of_threads = 0) const;

  /// The N × N distances of the models of the index under method `method` (for evaluation).
  CGAL_BOF_INLINE Eigen::MatrixXd distance_matrix(std::size_t method = 0, std::size_t number_of_threads = 0) const;

  /// Writes the index to `file` (atomically, see the file documentation).
  /// \throws Invalid_input naming the file if it cannot be written
  CGAL_BOF_INLINE void save(const std::string& file) const;
  /// Reads an index written by `save()`.
  /// \throws Invalid_input naming the file and the section for another format version, a
  ///         truncated or damaged file, or a method not registered in this program
  CGAL_BOF_INLINE static Shape_index load(const std::string& file);

  /// Number of models.
  std::size_t size() const { return m_names.size(); }
  /// Number of methods.
  std::size_t number_of_methods() const { return m_encoders.size(); }
  /// The trained method `i`.
  const Shape_encoder& encoder(std::size_t i) const { return *m_encoders.at(i); }
  /// The position of the method of specification `spec`, or `number_of_methods()` if absent.
  CGAL_BOF_INLINE std::size_t find_method(const std::string& spec) const;
  /// The names of the models.
  const std::vector<std::string>& names() const { return m_names; }
  /// Their labels (empty strings if none were given).
  const std::vector<std::string>& labels() const { return m_labels; }
  /// The vector of model `i` under method `m` (`encoder(m).dimension()` floats).
  const float* vector(std::size_t m, std::size_t i) const { return m_vectors.at(m).data() + i * m_encoders[m]->dimension(); }

  /// How the models were described; describe the meshes added or queried the same way
  /// (`describe_shape_file(file, index.description_options())`).
  const Description_options& description_options() const { return m_description; }
  /// Sets them (for an index assembled by hand).
  void set_description_options(const Description_options& o) { m_description = o; }

  /// The kind of the approximate search structure kept with method `m` (e.g. `faiss-hnsw`,
  /// `Hnsw_search`), empty if none.
  const std::string& search_structure_kind(std::size_t m) const { return m_search_kind.at(m); }
  /// Its bytes, as its writer produced them; it may cover fewer models than the index holds when
  /// models were `add()`ed since (its reader then adds the others).
  const std::string& search_structure(std::size_t m) const { return m_search.at(m); }
  /// Keeps `bytes` of a structure of kind `kind` with method `m` (saved with the index; an empty
  /// kind removes it).
  void set_search_structure(std::size_t m, const std::string& kind, std::string bytes)
  {
    m_search_kind.at(m) = kind;
    m_search.at(m) = kind.empty() ? std::string() : std::move(bytes);
  }

  /// The format version this library writes (it reads versions 1 and 2).
  static constexpr std::uint32_t format_version = 2;

private:
  std::vector<std::shared_ptr<const Shape_encoder>> m_encoders;
  std::vector<std::vector<float>> m_vectors; // per method: size() × dimension, row-major
  std::vector<std::string> m_names, m_labels;
  Description_options m_description;
  std::vector<std::string> m_search_kind, m_search; // per method
};

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Index/internal/Shape_index_impl.h>
#endif

#endif // CGAL_BOF_INDEX_SHAPE_INDEX_H
