// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INDEX_METHOD_REGISTRY_H
#define CGAL_BOF_INDEX_METHOD_REGISTRY_H

/// \file Method_registry.h
/// The retrieval methods an index can hold, by name. A method is a pair of functions: `train`
/// (descriptions of a training set and a specification `name[:key=value...]` → a trained
/// `Shape_encoder`) and `read` (the bytes its encoder's `write()` produced → the same encoder). The
/// library registers `bof`, `bof-paper` (`Bof_encoder`), `hks-bof` (`Hks_bof_encoder`) and
/// `shapedna` (`Shapedna_encoder`); a user adds a method of their own with `add()` before building
/// or loading an index that uses it (example `examples/custom_method.cpp`).

#include <CGAL_bof/config.h>
#include <CGAL_bof/Index/Shape_encoder.h>

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIndex
/// One registered method (see the file documentation).
struct Method_entry
{
  /// Trains the method: `(training descriptions, specification, options)` → encoder.
  std::function<std::shared_ptr<const Shape_encoder>(const std::vector<const Shape_description*>&, const std::string&,
                                                     const Training_options&)>
      train;
  /// Reads a trained state: `(bytes, reason)` → encoder, or null with the reason.
  std::function<std::shared_ptr<const Shape_encoder>(internal::Byte_reader&, std::string&)> read;
  /// One line for `--help` and `bof info`.
  std::string summary;
};

/// \ingroup PkgCGAL_bofIndex
/// The registry of methods (see the file documentation). Thread-safe.
class Method_registry
{
public:
  /// The process-wide registry, with the library's methods registered.
  CGAL_BOF_INLINE static Method_registry& instance();

  /// Registers `entry` under `name` (a name without ':'), replacing any method of that name.
  CGAL_BOF_INLINE void add(const std::string& name, const Method_entry& entry);

  /// The registered names, sorted.
  CGAL_BOF_INLINE std::vector<std::string> names() const;

  /// The summary of a method, empty if unknown.
  CGAL_BOF_INLINE std::string summary(const std::string& name) const;

  /// Trains the method named by `specification` (the part before the first ':').
  /// \throws Invalid_input naming the specification if no such method is registered, or what the
  ///         method's training throws
  CGAL_BOF_INLINE std::shared_ptr<const Shape_encoder> train(const std::vector<const Shape_description*>& training,
                                                             const std::string& specification,
                                                             const Training_options& options) const;

  /// Reads the trained state of method `name`; null and `why` if unknown or bad.
  CGAL_BOF_INLINE std::shared_ptr<const Shape_encoder> read(const std::string& name, internal::Byte_reader& in,
                                                            std::string& why) const;

private:
  CGAL_BOF_INLINE Method_registry();
  CGAL_BOF_INLINE Method_entry entry(const std::string& name) const;

  mutable std::mutex m_mutex;
  std::map<std::string, Method_entry> m_entries;
};

struct Bof_stages; // Index/Bof_encoder.h

/// \ingroup PkgCGAL_bofIndex
/// Registers a bag of closed curves with stages of one's own in `Method_registry` under
/// `stages.method` (which must be set, and not `bof` or `bof-paper`): its specification
/// `name[:key=value...]` trains the library's `bof[:key=value...]` with `stages`, and an index
/// file holding it is read back with the same stages.
/// \throws Invalid_input for an empty name, `bof`, `bof-paper`, or a name with ':'
CGAL_BOF_INLINE void register_bof_method(const Bof_stages& stages, const std::string& summary);

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Index/internal/Method_registry_impl.h>
#endif

#endif // CGAL_BOF_INDEX_METHOD_REGISTRY_H
