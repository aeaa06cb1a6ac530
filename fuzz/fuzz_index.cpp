// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// fuzz_index: the index file reader, Shape_index::load() (Index/Shape_index.h).
//
// Input: one mode byte, then the bytes of an index file. Mode bit 0: recompute the checksum of
// every section whose size fits before reading, so that the fuzzer gets past the checksums and
// reaches the size, value and trained-state checks behind them.
// Checks: load() either throws Invalid_input naming the file, or returns an index whose every
// method has size() × dimension() finite values, whose first model can be searched, and which,
// saved and loaded again, is saved to the same bytes; nothing else is thrown.
#include "fuzz_support.h"

#include <CGAL_bof/Index/Shape_index.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

namespace {

using bof_fuzz::check;
using bof_fuzz::fail;

void fix_section_checksums(std::string& b)
{
  std::size_t p = 16; // magic, version, zero word
  while(p + 12 <= b.size())
  {
    std::uint64_t n = 0;
    std::memcpy(&n, b.data() + p + 4, 8);
    if(n > b.size() - p - 12 || b.size() - p - 12 - n < 8) return;
    CGAL_bof::internal::Fnv1a h;
    h.add(b.data() + p + 12, static_cast<std::size_t>(n));
    const std::uint64_t c = h.value();
    std::memcpy(&b[p + 12 + n], &c, 8);
    p += 12 + n + 8;
  }
}

std::string read_all(const std::string& f)
{
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size < 1) return 0;
  std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  if(data[0] & 1) fix_section_checksums(bytes);
  const std::string file = bof_fuzz::scratch_file("index", "bofidx");
  bof_fuzz::write_file(file, reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  try
  {
    const CGAL_bof::Shape_index index = CGAL_bof::Shape_index::load(file);
    for(std::size_t m = 0; m < index.number_of_methods(); ++m)
    {
      const std::size_t D = index.encoder(m).dimension();
      for(std::size_t i = 0; i < index.size(); ++i)
        for(std::size_t j = 0; j < D; ++j) check(std::isfinite(index.vector(m, i)[j]), "a loaded value is not finite");
      if(index.size() > 0)
      {
        const std::vector<float> x(index.vector(m, 0), index.vector(m, 0) + D);
        const auto top = index.query_vector(x, 1, m);
        check(top.size() == 1 && top[0].distance == 0, "the first model is not at distance 0 from itself");
      }
    }
    const std::string again = bof_fuzz::scratch_file("index_again", "bofidx");
    index.save(again);
    const std::string first = read_all(again);
    CGAL_bof::Shape_index::load(again).save(again);
    check(read_all(again) == first, "an index loaded and saved again is not saved to the same bytes");
  }
  catch(const CGAL_bof::Invalid_input& e)
  {
    bof_fuzz::check_invalid_input(e, file);
  }
  catch(const std::bad_alloc&)
  {
    fail("std::bad_alloc: a size was not checked against the file before allocating");
  }
  return 0;
}
