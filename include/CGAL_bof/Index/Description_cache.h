// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INDEX_DESCRIPTION_CACHE_H
#define CGAL_BOF_INDEX_DESCRIPTION_CACHE_H

/// \file Description_cache.h
/// A folder of `Shape_description`s, one file per mesh file, so that describing a collection again
/// (an interrupted `bof index`, the same meshes in another index) reads what was computed instead of
/// computing it (DESIGN §7, "describe … cacheable").
///
/// The key of a mesh file is the FNV-1a hash of the description format version, the library
/// version, the name the description will have, the describing parameters if they are not the
/// defaults (`Description_options::key()`, e.g. `target_vertices=500`) and the bytes of the file:
/// a changed file, another library version, other parameters or a file moved under another name
/// misses the cache.
///
/// An entry `description_<key>.bin` is: the magic `CGALBOFD`, the format version (2), a zero word,
/// the key, the name, the preparation report, the eigenbasis (`write_eigenbasis()`'s bytes), the
/// curves with their statistics, a word 0|1 and if 1 the `spectral_basis` (same form), and the FNV-1a checksum of all preceding bytes. It is written to a
/// temporary name and renamed. `load()` checks the magic, version, key, checksum, every size before
/// allocating and every value: a truncated or damaged entry is `CORRUPT`, an entry of another key or
/// version `STALE`, and the caller describes the mesh again.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Index/Shape_description.h>
#include <CGAL_bof/Spectral/Eigenbasis_cache.h>

#include <cstdint>
#include <string>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIndex
/// A folder of cached descriptions (see the file documentation). Safe to use from several threads
/// for different keys.
class Description_cache
{
public:
  /// The cache in `folder` (created by the first `store()`).
  explicit Description_cache(const std::string& folder) : m_folder(folder) {}

  /// The key of the description named `name` of the mesh `file` described with `parameters`
  /// (empty for the defaults; see the file documentation).
  /// \throws Invalid_input naming the file if it cannot be read
  CGAL_BOF_INLINE static std::uint64_t key_of_file(const std::string& file, const std::string& name,
                                                   const std::string& parameters = std::string());

  /// The path of the entry `key`.
  CGAL_BOF_INLINE std::string path(std::uint64_t key) const;

  /// Loads the entry `key` into `d` (left unchanged unless `LOADED`); `reason` receives why an
  /// entry was not loaded.
  CGAL_BOF_INLINE Eigenbasis_cache_status load(std::uint64_t key, Shape_description& d, std::string* reason = nullptr) const;

  /// Stores `d` as the entry `key`.
  /// \throws Invalid_input naming the entry if it cannot be written
  CGAL_BOF_INLINE void store(std::uint64_t key, const Shape_description& d) const;

  /// The format version.
  static constexpr std::uint32_t format_version = 2;

private:
  std::string m_folder;
};

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Index/internal/Description_cache_impl.h>
#endif

#endif // CGAL_BOF_INDEX_DESCRIPTION_CACHE_H
