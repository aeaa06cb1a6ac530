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

#include <CGAL_bof/Spectral/Laplace_beltrami_eigenbasis.h>
#include <CGAL_bof/Spectral/cotangent_laplacian.h>
#include <CGAL_bof/Spectral/internal/mesh_arrays.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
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

} // namespace internal

/// \ingroup PkgCGAL_bofSpectral
/// Writes `basis` with its `fingerprint` to `out` in the format of the file documentation.
/// Returns `false` if the stream failed.
inline bool write_eigenbasis(std::ostream& out, const Laplace_beltrami_eigenbasis& basis, std::uint64_t fingerprint)
{
  std::ostringstream buf(std::ios::binary);
  auto put = [&buf](const void* p, std::size_t s) { buf.write(static_cast<const char*>(p), static_cast<std::streamsize>(s)); };
  const std::uint32_t version = internal::eigenbasis_format_version, zero = 0;
  const std::uint64_t n = basis.number_of_vertices(), k = basis.size();
  const double scale = basis.length_scale();
  put("CGALBOFE", 8);
  put(&version, 4);
  put(&zero, 4);
  put(&fingerprint, 8);
  put(&n, 8);
  put(&k, 8);
  put(&scale, 8);
  put(basis.eigenvalues().data(), 8 * k);
  put(basis.eigenvectors().data(), 8 * n * k);
  put(basis.mass().data(), 8 * n);
  const std::string bytes = buf.str();
  internal::Fnv1a h;
  h.add(bytes.data(), bytes.size());
  const std::uint64_t checksum = h.value();
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.write(reinterpret_cast<const char*>(&checksum), 8);
  return static_cast<bool>(out);
}

/// \ingroup PkgCGAL_bofSpectral
/// Reads a basis written by `write_eigenbasis()` from the whole content of `in` (`size` bytes).
/// Returns `LOADED` only if everything checks (see the file documentation); `basis` is left
/// unchanged otherwise. `expected_fingerprint == 0` accepts any fingerprint.
inline Eigenbasis_cache_status read_eigenbasis(std::istream& in, std::uint64_t expected_fingerprint,
                                               Laplace_beltrami_eigenbasis& basis, std::string* reason = nullptr)
{
  auto fail = [reason](Eigenbasis_cache_status s, const char* why) {
    if(reason) *reason = why;
    return s;
  };
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t header = 8 + 4 + 4 + 8 + 8 + 8 + 8;
  if(bytes.size() < header + 8) return fail(Eigenbasis_cache_status::CORRUPT, "file too short for the header");
  if(std::memcmp(bytes.data(), "CGALBOFE", 8) != 0) return fail(Eigenbasis_cache_status::CORRUPT, "bad magic");
  std::uint32_t version;
  std::uint64_t fingerprint, n, k;
  double scale;
  std::memcpy(&version, bytes.data() + 8, 4);
  std::memcpy(&fingerprint, bytes.data() + 16, 8);
  std::memcpy(&n, bytes.data() + 24, 8);
  std::memcpy(&k, bytes.data() + 32, 8);
  std::memcpy(&scale, bytes.data() + 40, 8);
  if(version != internal::eigenbasis_format_version)
    return fail(Eigenbasis_cache_status::STALE, "other format version");
  if(expected_fingerprint != 0 && fingerprint != expected_fingerprint)
    return fail(Eigenbasis_cache_status::STALE, "fingerprint differs (mesh or parameters changed)");
  // Size check before any allocation: n, k are bounded by the actual number of bytes.
  const std::uint64_t payload = bytes.size() - header - 8;
  if(n == 0 || k == 0 || n > payload / 8 || k > payload / 8 || k > n ||
     (k + n * k + n) != payload / 8 || payload % 8 != 0)
    return fail(Eigenbasis_cache_status::CORRUPT, "sizes do not match the file length");
  internal::Fnv1a h;
  h.add(bytes.data(), bytes.size() - 8);
  std::uint64_t checksum;
  std::memcpy(&checksum, bytes.data() + bytes.size() - 8, 8);
  if(checksum != h.value()) return fail(Eigenbasis_cache_status::CORRUPT, "checksum mismatch");
  Eigen::VectorXd values(static_cast<Eigen::Index>(k)), mass(static_cast<Eigen::Index>(n));
  Eigen::MatrixXd vectors(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(k));
  const char* p = bytes.data() + header;
  std::memcpy(values.data(), p, 8 * k);
  p += 8 * k;
  std::memcpy(vectors.data(), p, 8 * n * k);
  p += 8 * n * k;
  std::memcpy(mass.data(), p, 8 * n);
  if(!values.allFinite() || !vectors.allFinite() || !mass.allFinite() || !std::isfinite(scale) || !(scale > 0))
    return fail(Eigenbasis_cache_status::CORRUPT, "non-finite values");
  basis = Laplace_beltrami_eigenbasis(std::move(values), std::move(vectors), std::move(mass), scale);
  return Eigenbasis_cache_status::LOADED;
}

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
  std::string path(std::uint64_t key) const
  {
    std::ostringstream s;
    s << m_directory << "/eigenbasis_" << std::hex << std::setw(16) << std::setfill('0') << key << ".bin";
    return s.str();
  }

  /// Loads the entry `key` into `basis`; see `read_eigenbasis()`.
  Eigenbasis_cache_status load(std::uint64_t key, Laplace_beltrami_eigenbasis& basis, std::string* reason = nullptr) const
  {
    std::ifstream in(path(key), std::ios::binary);
    if(!in) return Eigenbasis_cache_status::MISSING;
    return read_eigenbasis(in, key, basis, reason);
  }

  /// Stores `basis` as the entry `key` (write to a temporary file, then rename). Returns `false`
  /// when the folder is not writable.
  bool store(std::uint64_t key, const Laplace_beltrami_eigenbasis& basis) const
  {
    const std::string final_path = path(key);
    std::ostringstream tmp_name;
    tmp_name << final_path << ".tmp" << std::hex << reinterpret_cast<std::uintptr_t>(&basis);
    {
      std::ofstream out(tmp_name.str(), std::ios::binary | std::ios::trunc);
      if(!out || !write_eigenbasis(out, basis, key)) { std::remove(tmp_name.str().c_str()); return false; }
    }
    return std::rename(tmp_name.str().c_str(), final_path.c_str()) == 0;
  }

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
  internal::Fnv1a h;
  h.add_value(internal::eigenbasis_format_version);
  h.add_value(static_cast<std::uint64_t>(choose_parameter(get_parameter(np, internal_np::number_of_eigenpairs), std::size_t(100))));
  h.add_value(static_cast<int>(choose_parameter(get_parameter(np, internal_np::mass_matrix_type), Mass_matrix_type::LUMPED_BARYCENTRIC)));
  h.add_value(static_cast<int>(choose_parameter(get_parameter(np, internal_np::normalize_area), true)));
  h.add_value(static_cast<double>(choose_parameter(get_parameter(np, internal_np::cotangent_epsilon), 1e-6)));
  h.add_value(static_cast<std::uint64_t>(a.points.size()));
  for(const auto& p : a.points) h.add(p.data(), sizeof(double) * 3);
  for(const auto& t : a.triangles) h.add(t.data(), sizeof(int) * 3);
  const std::uint64_t v = h.value();
  return v == 0 ? 1 : v;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_SPECTRAL_EIGENBASIS_CACHE_H
