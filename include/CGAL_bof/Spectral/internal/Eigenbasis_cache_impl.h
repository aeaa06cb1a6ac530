// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_INTERNAL_EIGENBASIS_CACHE_IMPL_H
#define CGAL_BOF_SPECTRAL_INTERNAL_EIGENBASIS_CACHE_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Spectral/Eigenbasis_cache.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Spectral/Eigenbasis_cache.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE std::uint64_t mesh_arrays_fingerprint(const Mesh_arrays& a, std::uint64_t k, int mass_type,
                                                      int normalize, double epsilon)
{
  internal::Fnv1a h;
  h.add_value(internal::eigenbasis_format_version);
  h.add_value(k);
  h.add_value(mass_type);
  h.add_value(normalize);
  h.add_value(epsilon);
  h.add_value(static_cast<std::uint64_t>(a.points.size()));
  for(const auto& p : a.points) h.add(p.data(), sizeof(double) * 3);
  for(const auto& t : a.triangles) h.add(t.data(), sizeof(int) * 3);
  const std::uint64_t v = h.value();
  return v == 0 ? 1 : v;
}

} // namespace internal

CGAL_BOF_INLINE bool write_eigenbasis(std::ostream& out, const Laplace_beltrami_eigenbasis& basis,
                                      std::uint64_t fingerprint)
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

CGAL_BOF_INLINE Eigenbasis_cache_status read_eigenbasis(std::istream& in, std::uint64_t expected_fingerprint,
                                                        Laplace_beltrami_eigenbasis& basis, std::string* reason)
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

CGAL_BOF_INLINE std::string Eigenbasis_cache::path(std::uint64_t key) const
{
  std::ostringstream s;
  s << m_directory << "/eigenbasis_" << std::hex << std::setw(16) << std::setfill('0') << key << ".bin";
  return s.str();
}

CGAL_BOF_INLINE Eigenbasis_cache_status Eigenbasis_cache::load(std::uint64_t key, Laplace_beltrami_eigenbasis& basis,
                                                               std::string* reason) const
{
  std::ifstream in(path(key), std::ios::binary);
  if(!in) return Eigenbasis_cache_status::MISSING;
  return read_eigenbasis(in, key, basis, reason);
}

CGAL_BOF_INLINE bool Eigenbasis_cache::store(std::uint64_t key, const Laplace_beltrami_eigenbasis& basis) const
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

} // namespace CGAL_bof

#endif // CGAL_BOF_SPECTRAL_INTERNAL_EIGENBASIS_CACHE_IMPL_H
