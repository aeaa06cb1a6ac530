// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The definitions of Description_cache (Index/Description_cache.h).
#ifndef CGAL_BOF_INDEX_INTERNAL_DESCRIPTION_CACHE_IMPL_H
#define CGAL_BOF_INDEX_INTERNAL_DESCRIPTION_CACHE_IMPL_H

#include <CGAL_bof/Index/Description_cache.h>
#include <CGAL_bof/Index/internal/description_io.h>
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

CGAL_BOF_INLINE std::uint64_t Description_cache::key_of_file(const std::string& file, const std::string& name, const std::string& parameters)
{
  std::ifstream in(file, std::ios::binary);
  if(!in) throw Invalid_input(file, "cannot be opened");
  internal::Fnv1a h;
  h.add_value(format_version);
  h.add(CGAL_BOF_VERSION_STRING, std::strlen(CGAL_BOF_VERSION_STRING));
  h.add_value(std::uint64_t(name.size()));
  h.add(name.data(), name.size());
  if(!parameters.empty())
  {
    h.add_value(std::uint64_t(parameters.size()));
    h.add(parameters.data(), parameters.size());
  }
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
  internal::put_description(w, d, key);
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
  if(!internal::get_description(r, key, d, why)) return result(Eigenbasis_cache_status::CORRUPT);
  if(r.remaining() != 0) return (why = "trailing bytes"), result(Eigenbasis_cache_status::CORRUPT);
  out = std::move(d);
  return result(Eigenbasis_cache_status::LOADED);
}

} // namespace CGAL_bof

#endif // CGAL_BOF_INDEX_INTERNAL_DESCRIPTION_CACHE_IMPL_H
