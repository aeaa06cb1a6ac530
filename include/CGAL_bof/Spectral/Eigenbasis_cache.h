// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_EIGENBASIS_CACHE_H
#define CGAL_BOF_SPECTRAL_EIGENBASIS_CACHE_H

/// \file Eigenbasis_cache.h
/// An on-disk cache of eigenbases, and the versioned binary format of one basis.
///
/// A cache entry is keyed by a 64-bit fingerprint (FNV-1a) of everything the basis depends on:
/// the vertex coordinates in index order, the triangles, `k`, the mass type, the area
/// normalisation, the mollification margin and the format version. A file is used only if its
/// magic, version, fingerprint, sizes (checked against the file size before any allocation),
/// checksum and values (all finite) are right; anything else is reported as stale or corrupt and
/// the basis is recomputed and rewritten. Files are written to a temporary name and renamed, so an
/// interrupted run never leaves a half-written entry under the final name.
///
/// Layout (little-endian): `"CGALBOFE"`, u32 version (1), u32 0, u64 fingerprint, u64 n, u64 k,
/// f64 length scale, f64 λ[k], f64 φ[n·k] (column-major), f64 mass[n], u64 FNV-1a checksum of all
/// the preceding bytes.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Spectral/Laplace_beltrami_eigenbasis.h>
#include <CGAL_bof/Spectral/cotangent_laplacian.h>
#include <CGAL_bof/Spectral/internal/mesh_arrays.h>

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofSpectral
/// Outcome of reading a cached eigenbasis.
enum class Eigenbasis_cache_status
{
  LOADED,  ///< the entry was valid and has been loaded
  MISSING, ///< no entry for the key
  STALE,   ///< an entry exists but for another fingerprint or format version
  CORRUPT  ///< an entry exists but is truncated, has a wrong checksum or non-finite values
};

namespace internal {

class Fnv1a
{
public:
  void add(const void* data, std::size_t size)
  {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for(std::size_t i = 0; i < size; ++i)
    {
      m_hash ^= p[i];
      m_hash *= 1099511628211ULL;
    }
  }
  template <class T>
  void add_value(const T& v) { add(&v, sizeof(T)); }
  std::uint64_t value() const { return m_hash; }

private:
  std::uint64_t m_hash = 1469598103934665603ULL;
};

constexpr std::uint32_t eigenbasis_format_version = 1;

// The key of `eigenbasis_fingerprint()` from the flat arrays of the mesh and the parameter values
// (k, the mass type and the area normalisation as integers, the mollification margin ε).
CGAL_BOF_INLINE std::uint64_t mesh_arrays_fingerprint(const Mesh_arrays& a, std::uint64_t k, int mass_type,
                                                      int normalize, double epsilon);

} // namespace internal

/// \ingroup PkgCGAL_bofSpectral
/// Writes `basis` with its `fingerprint` to `out` in the format of the file documentation.
/// Returns `false` if the stream failed.
CGAL_BOF_INLINE bool write_eigenbasis(std::ostream& out, const Laplace_beltrami_eigenbasis& basis,
                                      std::uint64_t fingerprint);

/// \ingroup PkgCGAL_bofSpectral
/// Reads a basis written by `write_eigenbasis()` from the whole content of `in` (`size` bytes).
/// Returns `LOADED` only if everything checks (see the file documentation); `basis` is left
/// unchanged otherwise. `expected_fingerprint == 0` accepts any fingerprint.
CGAL_BOF_INLINE Eigenbasis_cache_status read_eigenbasis(std::istream& in, std::uint64_t expected_fingerprint,
                                                        Laplace_beltrami_eigenbasis& basis,
                                                        std::string* reason = nullptr);

/// \ingroup PkgCGAL_bofSpectral
/// A folder of cached eigenbases (see the file documentation). Pass a pointer to it with the
/// named parameter `eigenbasis_cache` to `compute_laplace_beltrami_eigenbasis()`. Safe to use
/// from several threads for different meshes.
class Eigenbasis_cache
{
public:
  /// A cache in `directory` (which must exist and be writable for stores to succeed).
  explicit Eigenbasis_cache(std::string directory) : m_directory(std::move(directory)) {}

  /// The file of the entry with fingerprint `key`.
  std::string path(std::uint64_t key) const;

  /// Loads the entry `key` into `basis`; see `read_eigenbasis()`.
  Eigenbasis_cache_status load(std::uint64_t key, Laplace_beltrami_eigenbasis& basis, std::string* reason = nullptr) const;

  /// Stores `basis` as the entry `key` (write to a temporary file, then rename). Returns `false`
  /// when the folder is not writable.
  bool store(std::uint64_t key, const Laplace_beltrami_eigenbasis& basis) const;

  /// The folder of the cache.
  const std::string& directory() const { return m_directory; }

private:
  std::string m_directory;
};

/// \ingroup PkgCGAL_bofSpectral
/// The cache key of the eigenbasis of `tm` computed with the named parameters `np` (the same
/// parameters as `compute_laplace_beltrami_eigenbasis()`).
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
std::uint64_t eigenbasis_fingerprint(const TriangleMesh& tm, const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const internal::Mesh_arrays a = internal::make_mesh_arrays(tm, np);
  return internal::mesh_arrays_fingerprint(
      a, static_cast<std::uint64_t>(choose_parameter(get_parameter(np, internal_np::number_of_eigenpairs), std::size_t(100))),
      static_cast<int>(choose_parameter(get_parameter(np, internal_np::mass_matrix_type), Mass_matrix_type::LUMPED_BARYCENTRIC)),
      static_cast<int>(choose_parameter(get_parameter(np, internal_np::normalize_area), true)),
      static_cast<double>(choose_parameter(get_parameter(np, internal_np::cotangent_epsilon), 1e-6)));
}

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Spectral/internal/Eigenbasis_cache_impl.h>
#endif

#endif // CGAL_BOF_SPECTRAL_EIGENBASIS_CACHE_H
