// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Byte strings of plain values with a trailing FNV-1a checksum: the building blocks of the
// library's binary files (the index file) and of bof_benchmark's run cache. Values are written in
// the machine's byte order (little-endian on every platform Debian builds this for); readers
// check every size against the bytes that remain before they allocate, and never read past the end.
#ifndef CGAL_BOF_INTERNAL_BINARY_IO_H
#define CGAL_BOF_INTERNAL_BINARY_IO_H

#include <CGAL_bof/Spectral/Eigenbasis_cache.h> // internal::Fnv1a

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL_bof {
namespace internal {

// Appends plain values to a byte string.
class Byte_writer
{
public:
  template <class T>
  void put(const T& v)
  {
    static_assert(std::is_trivially_copyable<T>::value, "plain values only");
    m_bytes.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void put_bytes(const void* p, std::size_t n)
  {
    if(n != 0) m_bytes.append(static_cast<const char*>(p), n); // p may be null when n == 0
  }
  // A length (u64) and the characters.
  void put_string(const std::string& s)
  {
    put(std::uint64_t(s.size()));
    put_bytes(s.data(), s.size());
  }
  // A count (u64) and the values.
  template <class T>
  void put_vector(const std::vector<T>& v)
  {
    put(std::uint64_t(v.size()));
    put_bytes(v.data(), v.size() * sizeof(T));
  }
  const std::string& bytes() const { return m_bytes; }
  // The bytes followed by their FNV-1a checksum.
  std::string finish() const
  {
    Fnv1a h;
    h.add(m_bytes.data(), m_bytes.size());
    const std::uint64_t c = h.value();
    std::string out = m_bytes;
    out.append(reinterpret_cast<const char*>(&c), 8);
    return out;
  }

private:
  std::string m_bytes;
};

// Reads plain values from a byte string, never past its end (get() returns false instead).
class Byte_reader
{
public:
  Byte_reader() = default;
  Byte_reader(const char* data, std::size_t size) : m_p(data), m_end(data + size) {}
  template <class T>
  bool get(T& v)
  {
    static_assert(std::is_trivially_copyable<T>::value, "plain values only");
    if(remaining() < sizeof(T)) return false;
    std::memcpy(&v, m_p, sizeof(T));
    m_p += sizeof(T);
    return true;
  }
  bool get_bytes(void* out, std::size_t n)
  {
    if(n == 0) return true; // out may be null (an empty matrix or string)
    if(remaining() < n) return false;
    std::memcpy(out, m_p, n);
    m_p += n;
    return true;
  }
  // A length and the characters; false if the length exceeds what remains.
  bool get_string(std::string& s)
  {
    std::uint64_t n = 0;
    if(!get(n) || n > remaining()) return false;
    s.assign(m_p, static_cast<std::size_t>(n));
    m_p += n;
    return true;
  }
  // A count and the values; false if they would not fit in what remains (checked before allocating).
  template <class T>
  bool get_vector(std::vector<T>& v)
  {
    std::uint64_t n = 0;
    if(!get(n) || n > remaining() / sizeof(T)) return false;
    v.resize(static_cast<std::size_t>(n));
    return get_bytes(v.data(), v.size() * sizeof(T));
  }
  std::size_t remaining() const { return static_cast<std::size_t>(m_end - m_p); }
  // The next byte to read.
  const char* position() const { return m_p; }
  // Skips `n` bytes (at most what remains).
  void skip(std::size_t n) { m_p += std::min(n, remaining()); }

private:
  const char* m_p = nullptr;
  const char* m_end = nullptr;
};

// Checks the trailing checksum of `bytes`; on success `payload` is the size without it.
inline bool checksum_ok(const std::string& bytes, std::size_t& payload)
{
  if(bytes.size() < 8) return false;
  payload = bytes.size() - 8;
  Fnv1a h;
  h.add(bytes.data(), payload);
  std::uint64_t c;
  std::memcpy(&c, bytes.data() + payload, 8);
  return c == h.value();
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_INTERNAL_BINARY_IO_H
