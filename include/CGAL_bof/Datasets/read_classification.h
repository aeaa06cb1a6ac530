// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_DATASETS_READ_CLASSIFICATION_H
#define CGAL_BOF_DATASETS_READ_CLASSIFICATION_H

/// \file read_classification.h
/// Class files of a retrieval benchmark: the Princeton Shape Benchmark `.cla` format and a
/// `classes.csv` table; readers with precise errors, and writers.
///
/// <b>`.cla` (PSB format 1)</b>, whitespace-separated fields, one record per line, blank lines
/// allowed anywhere, `\n` or `\r\n` line ends:
/// \code
/// PSB 1
/// numClasses numModels
/// name parent count      (one line per class; parent is 0, or a class defined above)
/// id                     (count lines: the model ids of the class)
/// ...
/// \endcode
/// Rejected, with `Invalid_input(file, "line L: ...")`: a header other than `PSB 1`; counts that
/// are not non-negative integers; a class line without exactly 3 fields; fewer or more ids than a
/// class announces; more or fewer classes or models than the header announces; an empty class
/// (count 0: CGAL_bof does not support PSB's empty parent categories, DESIGN.md §5); a class
/// name defined twice; an undefined parent; a model id listed twice. Model ids are arbitrary
/// tokens (numeric in PSB files). The order of classes and of ids within a class is kept: it is
/// the order psbTable numbers the models in.
///
/// <b>`classes.csv`</b>: a header line naming (at least) the columns `model` and `class`, in any
/// order, other columns ignored (e.g. `model,class,group`), then one line per model. Fields are
/// separated by commas, surrounding spaces are trimmed, double-quoted fields are allowed. Classes
/// are numbered in order of first appearance, and the models are grouped class by class (in file
/// order within a class) — the order in which a `.cla` file would list them.

#include <CGAL_bof/config.h>
#include <CGAL_bof/exceptions.h>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofDatasets
/// A classification of models into classes, in file order.
struct Classification
{
  /// One class.
  struct Class
  {
    std::string name;                      ///< class name (no white space)
    std::string parent = "0";              ///< parent class in a `.cla` file, `0` for none
    std::vector<std::string> models;       ///< model ids, in file order
    std::size_t line = 0;                  ///< line of the class in its file (1-based; 0 if not read from a file)
    std::vector<std::size_t> model_lines;  ///< line of each model id (empty if not read from a file)
  };

  std::string file;            ///< the file it was read from (empty if built in memory)
  std::vector<Class> classes;  ///< the classes, in file order

  /// Number of classes.
  std::size_t number_of_classes() const { return classes.size(); }
  /// Total number of models.
  std::size_t number_of_models() const;
  /// Adds a class with the given models at the end; returns it.
  Class& add_class(const std::string& name, const std::vector<std::string>& models, const std::string& parent = "0");
};

/// \cond SKIP_IN_MANUAL
namespace internal {

struct Text_line
{
  std::size_t number = 0;           // 1-based
  std::string text;                 // without the line end
  std::vector<std::string> fields;  // white-space separated
};

CGAL_BOF_INLINE std::vector<std::string> split_whitespace(const std::string& s);

// The lines of a text file (a UTF-8 byte-order mark and '\r' line ends removed).
CGAL_BOF_INLINE std::vector<Text_line> read_text_lines(const std::string& file, const char* what);

// A non-negative decimal integer made of digits only (at most 18 of them).
CGAL_BOF_INLINE bool parse_count(const std::string& s, std::size_t& value);

CGAL_BOF_INLINE std::string at_line(std::size_t line);

CGAL_BOF_INLINE std::string quote_text(const std::string& s);

// "1 model", "3 models"
CGAL_BOF_INLINE std::string count_of(std::size_t n, const std::string& word);

// Splits one CSV line (double quotes allowed, "" inside quotes is a quote); trims spaces outside quotes.
CGAL_BOF_INLINE bool split_csv_line(const std::string& line, std::vector<std::string>& fields);

CGAL_BOF_INLINE std::string lowercase(std::string s);

CGAL_BOF_INLINE bool has_whitespace(const std::string& s);

// Checks that a classification can be written (names and ids are non-empty tokens, no class is
// empty, no duplicate class or model). `forbidden` lists extra forbidden characters.
CGAL_BOF_INLINE void check_writable_classification(const std::string& file, const Classification& c, const std::string& forbidden);

} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofDatasets
/// Reads a PSB `.cla` file (format in the file documentation).
/// \throws Invalid_input naming the file and, for a malformed file, the line number and the reason
CGAL_BOF_INLINE Classification read_cla(const std::string& file);

/// \ingroup PkgCGAL_bofDatasets
/// Reads a `classes.csv` file (`model,class` header; format in the file documentation).
/// \throws Invalid_input naming the file and, for a malformed file, the line number and the reason
CGAL_BOF_INLINE Classification read_classes_csv(const std::string& file);

/// \ingroup PkgCGAL_bofDatasets
/// Reads a classification: `read_classes_csv()` for a `.csv` file, `read_cla()` otherwise.
CGAL_BOF_INLINE Classification read_classification(const std::string& file);

/// \ingroup PkgCGAL_bofDatasets
/// Writes `c` as a PSB `.cla` file (`PSB 1`, the counts, then each class line followed by its
/// ids, a blank line between classes), in the order of `c`.
/// \throws Invalid_input if a name or id is empty or contains white space, a class is empty, a
///         class or id appears twice, a class is named `0`, a parent is not a class listed before
///         its child, or the file cannot be written
CGAL_BOF_INLINE void write_cla(const std::string& file, const Classification& c);

/// \ingroup PkgCGAL_bofDatasets
/// Writes `c` as a `classes.csv` file: the header `model,class`, then one line
/// `<model_prefix><id>,<class>` per model, class by class. `model_prefix` turns `.cla` ids into
/// mesh file stems (`"T"` for `T12.off`).
/// \throws Invalid_input as `write_cla()`, and if a name or id contains a comma or a quote
CGAL_BOF_INLINE void write_classes_csv(const std::string& file, const Classification& c, const std::string& model_prefix = std::string());

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Datasets/internal/read_classification_impl.h>
#endif

#endif // CGAL_BOF_DATASETS_READ_CLASSIFICATION_H
