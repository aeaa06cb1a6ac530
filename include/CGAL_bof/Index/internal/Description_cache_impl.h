// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The definitions of Description_cache (Index/Description_cache.h).
#ifndef CGAL_BOF_INDEX_INTERNAL_DESCRIPTION_CACHE_IMPL_H
#define CGAL_BOF_INDEX_INTERNAL_DESCRIPTION_CACHE_IMPL_H

#include <CGAL_bof/Index/Description_cache.h>
#include <CGAL_bof/Index/internal/curves_io.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/binary_io.h>
#include <CGAL_bof/version.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <random>
#include <sstream>

namespace CGAL_bof {
namespace internal {

inline void put_report(Byte_writer& w, const Mesh_preparation_report& r)
{
  w.put_string(r.source);
  for(std::size_t v : {r.input_vertices, r.input_faces, r.polygons_triangulated, r.invalid_polygons_removed, r.polygons_reoriented,
                       r.duplicate_points_merged, r.non_manifold_points_duplicated, r.isolated_vertices_removed, r.components,
                       r.components_dropped, r.faces_dropped, r.degenerate_faces, r.boundary_edges, r.vertices, r.faces})
    w.put(std::uint64_t(v));
  w.put(std::uint8_t(r.orientation_reversed));
  for(double x : {r.original_area, r.scale_factor, r.translation[0], r.translation[1], r.translation[2]}) w.put(x);
}

inline bool get_report(Byte_reader& r, Mesh_preparation_report& p, std::string& why)
{
  if(!r.get_string(p.source)) return (why = "truncated preparation report"), false;
  std::size_t* sizes[] = {&p.input_vertices, &p.input_faces, &p.polygons_triangulated, &p.invalid_polygons_removed,
                          &p.polygons_reoriented, &p.duplicate_points_merged, &p.non_manifold_points_duplicated,
                          &p.isolated_vertices_removed, &p.components, &p.components_dropped, &p.faces_dropped,
                          &p.degenerate_faces, &p.boundary_edges, &p.vertices, &p.faces};
  for(std::size_t* s : sizes)
  {
    std::uint64_t v = 0;
    if(!r.get(v)) return (why = "truncated preparation report"), false;
    *s = static_cast<std::size_t>(v);
  }
  std::uint8_t reversed = 0;
  if(!r.get(reversed) || reversed > 1) return (why = "bad preparation report"), false;
  p.orientation_reversed = reversed != 0;
  double* values[] = {&p.original_area, &p.scale_factor, &p.translation[0], &p.translation[1], &p.translation[2]};
  for(double* x : values)
    if(!r.get(*x) || !std::isfinite(*x)) return (why = "truncated or non-finite preparation report"), false;
  return true;
}

// An eigenbasis as one length-prefixed string of write_eigenbasis()'s bytes.
inline void put_basis(Byte_writer& w, const Laplace_beltrami_eigenbasis& b, std::uint64_t key)
{
  std::ostringstream s(std::ios::binary);
  write_eigenbasis(s, b, key);
  w.put_string(s.str());
}

inline bool get_basis(Byte_reader& r, std::uint64_t key, Laplace_beltrami_eigenbasis& b, const char* what, std::string& why)
{
  std::string bytes;
  if(!r.get_string(bytes)) return (why = std::string("truncated ") + what), false;
  std::istringstream s(bytes, std::ios::binary);
  std::string reason;
  if(read_eigenbasis(s, key, b, &reason) != Eigenbasis_cache_status::LOADED) return (why = std::string(what) + ": " + reason), false;
  return true;
}

} // namespace internal

CGAL_BOF_INLINE std::uint64_t Description_cache::key_of_file(const std::string& file, const std::string& name)
{
  std::ifstream in(file, std::ios::binary);
  if(!in) throw Invalid_input(file, "cannot be opened");
  internal::Fnv1a h;
  h.add_value(format_version);
  h.add(CGAL_BOF_VERSION_STRING, std::strlen(CGAL_BOF_VERSION_STRING));
  h.add_value(std::uint64_t(name.size()));
  h.add(name.data(), name.size());
  char buffer[1 << 16];
  while(in)
  {
    in.read(buffer, sizeof(buffer));
    h.add(buffer, static_cast<std::size_t>(in.gcount()));
  }
  if(in.bad()) throw Invalid_input(file, "cannot be read");
  return h.value();
}

CGAL_BOF_INLINE std::string Description_cache::path(std::uint64_t key) const
{
  std::ostringstream s;
  s << "description_" << std::hex << std::setw(16) << std::setfill('0') << key << ".bin";
  return (std::filesystem::path(m_folder) / s.str()).string();
}

CGAL_BOF_INLINE void Description_cache::store(std::uint64_t key, const Shape_description& d) const
{
  namespace fs = std::filesystem;
  internal::Byte_writer w;
  w.put_bytes("CGALBOFD", 8);
  w.put(format_version);
  w.put(std::uint32_t(0));
  w.put(key);
  w.put_string(d.name);
  internal::put_report(w, d.preparation);
  internal::put_basis(w, d.basis, key);
  internal::put_curves(w, d.number_of_feature_points, d.curve_statistics, d.curves);
  const bool spectral = d.spectral_basis.number_of_vertices() > 0;
  w.put(std::uint32_t(spectral ? 1 : 0));
  if(spectral) internal::put_basis(w, d.spectral_basis, key);
  const std::string bytes = w.finish();

  const std::string target = path(key);
  std::error_code ec;
  fs::create_directories(m_folder, ec);
  std::random_device rd;
  const std::string tmp = target + ".tmp-" + std::to_string(rd());
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f.write(bytes.data(), std::streamsize(bytes.size()));
    f.close();
    if(!f)
    {
      fs::remove(tmp, ec);
      throw Invalid_input(target, "cannot be written");
    }
  }
  fs::rename(tmp, target, ec);
  if(ec)
  {
    fs::remove(tmp, ec);
    throw Invalid_input(target, "cannot be written (" + ec.message() + ")");
  }
}

CGAL_BOF_INLINE Eigenbasis_cache_status Description_cache::load(std::uint64_t key, Shape_description& out, std::string* reason) const
{
  std::string why;
  auto result = [&](Eigenbasis_cache_status s) {
    if(reason) *reason = why;
    return s;
  };
  std::ifstream f(path(key), std::ios::binary);
  if(!f) return (why = "no entry"), result(Eigenbasis_cache_status::MISSING);
  std::ostringstream ss;
  ss << f.rdbuf();
  const std::string bytes = ss.str();
  std::size_t payload = 0;
  if(bytes.size() < 24 + 8 || std::memcmp(bytes.data(), "CGALBOFD", 8) != 0)
    return (why = "not a description entry"), result(Eigenbasis_cache_status::CORRUPT);
  internal::Byte_reader r(bytes.data() + 8, bytes.size() - 8);
  std::uint32_t version = 0, zero = 0;
  std::uint64_t k = 0;
  r.get(version);
  r.get(zero);
  r.get(k);
  if(version != format_version || k != key) return (why = "other format version or key"), result(Eigenbasis_cache_status::STALE);
  if(!internal::checksum_ok(bytes, payload)) return (why = "checksum mismatch (truncated or damaged)"), result(Eigenbasis_cache_status::CORRUPT);
  r = internal::Byte_reader(bytes.data() + 24, payload - 24);
  Shape_description d;
  if(!r.get_string(d.name)) return (why = "truncated name"), result(Eigenbasis_cache_status::CORRUPT);
  if(!internal::get_report(r, d.preparation, why)) return result(Eigenbasis_cache_status::CORRUPT);
  if(!internal::get_basis(r, key, d.basis, "eigenbasis", why)) return result(Eigenbasis_cache_status::CORRUPT);
  if(!internal::get_curves(r, d.number_of_feature_points, d.curve_statistics, d.curves, why))
    return result(Eigenbasis_cache_status::CORRUPT);
  std::uint32_t spectral = 0;
  if(!r.get(spectral) || spectral > 1) return (why = "truncated or bad spectral-basis flag"), result(Eigenbasis_cache_status::CORRUPT);
  if(spectral && !internal::get_basis(r, key, d.spectral_basis, "spectral eigenbasis", why))
    return result(Eigenbasis_cache_status::CORRUPT);
  if(r.remaining() != 0) return (why = "trailing bytes"), result(Eigenbasis_cache_status::CORRUPT);
  out = std::move(d);
  return result(Eigenbasis_cache_status::LOADED);
}

} // namespace CGAL_bof

#endif // CGAL_BOF_INDEX_INTERNAL_DESCRIPTION_CACHE_IMPL_H
