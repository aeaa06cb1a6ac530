// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// fuzz_run_cache: the readers of bof_benchmark's run cache (benchmark/bof_benchmark_cache.h): a
// curves entry (the closed curves of one mesh) and a method entry (a distance matrix).
//
// Input: one mode byte, then the bytes of an entry. Mode bits:
//   bit 0: recompute the trailing FNV-1a checksum before reading, so that the fuzzer gets past
//          the checksum and reaches the size and value checks behind it;
//   bit 1: a method entry (else a curves entry).
// The expected key (and, for a method, the matrix size) are taken from the entry itself when it
// is long enough, so that the key and size checks pass and the parsing behind them is reached.
// Checks: the parse never reads out of bounds, allocates only what the file holds, throws
// nothing; on success every value is finite, and writing the entry again gives the same bytes
// (but for the 4 reserved header bytes).
#include "fuzz_support.h"

#include "../benchmark/bof_benchmark_cache.h"

#include <cstdint>
#include <cstring>
#include <string>

namespace {

using bof_fuzz::check;
using bof_fuzz::fix_checksum;
using bof_benchmark::Run_cache;

template <class T>
T read_at(const std::string& bytes, std::size_t offset, T fallback)
{
  if(bytes.size() < offset + sizeof(T)) return fallback;
  T v;
  std::memcpy(&v, bytes.data() + offset, sizeof(T));
  return v;
}

bool same_but_reserved(const std::string& a, const std::string& b)
{
  if(a.size() != b.size() || a.size() < 16) return false;
  return std::memcmp(a.data(), b.data(), 12) == 0 && std::memcmp(a.data() + 16, b.data() + 16, a.size() - 24) == 0;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size < 1) return 0;
  const std::uint8_t mode = data[0];
  std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  if(mode & 1) fix_checksum(bytes);
  const std::uint64_t key = read_at<std::uint64_t>(bytes, 16, 1);
  std::string why;
  try
  {
    if(mode & 2)
    {
      const std::uint64_t rows = read_at<std::uint64_t>(bytes, 24, 0);
      bof_benchmark::Cached_method m;
      if(!Run_cache::parse_method(bytes, key, static_cast<std::size_t>(rows), m, why))
      {
        check(!why.empty(), "a rejected method entry has no reason");
        return 0;
      }
      check(m.distances.rows() == static_cast<Eigen::Index>(rows) && m.distances.cols() == m.distances.rows(),
            "a loaded matrix has the wrong size");
      check(m.distances.allFinite(), "a loaded matrix has a non-finite entry");
      // The checksum is recomputed by the writer: compare with the fixed bytes.
      std::string fixed = bytes;
      fix_checksum(fixed);
      check(same_but_reserved(Run_cache::serialize_method(key, m), fixed), "a method entry does not round-trip");
    }
    else
    {
      bof_benchmark::Cached_curves c;
      if(!Run_cache::parse_curves(bytes, key, c, why))
      {
        check(!why.empty(), "a rejected curves entry has no reason");
        return 0;
      }
      for(const auto& curve : c.curves)
      {
        check(curve.size() > 0 && curve.samples().allFinite(), "a loaded curve is empty or not finite");
        check(std::isfinite(curve.length) && std::isfinite(curve.relative_length) && std::isfinite(curve.level_value),
              "a loaded curve has a non-finite attribute");
      }
      std::string fixed = bytes;
      fix_checksum(fixed);
      check(same_but_reserved(Run_cache::serialize_curves(key, c), fixed), "a curves entry does not round-trip");
    }
  }
  catch(const std::exception& e)
  {
    bof_fuzz::fail(std::string("the run-cache reader threw: ") + e.what());
  }
  return 0;
}
