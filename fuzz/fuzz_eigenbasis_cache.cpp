// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// fuzz_eigenbasis_cache: the eigenbasis cache loader of Eigenbasis_cache.h.
//
// Input: one mode byte, then the bytes of a cache file. Mode bits:
//   bit 0: recompute the trailing FNV-1a checksum of the file bytes before reading, so that the
//          fuzzer gets past the checksum and reaches the size and value checks behind it;
//   bit 1: expect the fingerprint `seed_fingerprint` (below) instead of accepting any (0);
//   bit 2: go through the library path instead: the bytes are stored as the cache entry of a
//          fixed octahedron and compute_laplace_beltrami_eigenbasis(tm, eigenbasis_cache(&cache))
//          must return a valid basis of the requested size, loaded or recomputed.
// Checks: the status is one of the four; LOADED only with consistent sizes, finite values and a
// positive length scale, and writing the loaded basis again gives the same bytes (but for the
// 4 unused header bytes); `basis` is untouched unless LOADED; nothing else is thrown.
#include "fuzz_support.h"

#include <CGAL_bof/Spectral/Eigenbasis_cache.h>
#include <CGAL_bof/Spectral/compute_laplace_beltrami_eigenbasis.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <system_error>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace bp = CGAL_bof::parameters;
using bof_fuzz::check;
using bof_fuzz::fail;
using bof_fuzz::fix_checksum;

// The fingerprint make_seed_corpus writes into the seeds of bit 1.
const std::uint64_t seed_fingerprint = 0x0123456789abcdefULL;
// The octahedron of mode bit 2 and its number of eigenpairs (make_seed_corpus builds the same).
const std::size_t octahedron_k = 3;

Mesh octahedron()
{
  Mesh tm;
  const double p[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  Mesh::Vertex_index v[6];
  for(int i = 0; i < 6; ++i) v[i] = tm.add_vertex(K::Point_3(p[i][0], p[i][1], p[i][2]));
  const int f[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for(auto& t : f) tm.add_face(v[t[0]], v[t[1]], v[t[2]]);
  return tm;
}

void check_loaded(const CGAL_bof::Laplace_beltrami_eigenbasis& b, const std::string& bytes)
{
  check(b.size() > 0 && b.number_of_vertices() > 0 && b.size() <= b.number_of_vertices(),
        "LOADED a basis with inconsistent sizes");
  check(static_cast<std::size_t>(b.mass().size()) == b.number_of_vertices(), "LOADED a mass vector of the wrong size");
  check(b.eigenvalues().allFinite() && b.eigenvectors().allFinite() && b.mass().allFinite(), "LOADED non-finite values");
  check(std::isfinite(b.length_scale()) && b.length_scale() > 0, "LOADED a non-positive or non-finite length scale");
  std::uint64_t fingerprint;
  std::memcpy(&fingerprint, bytes.data() + 16, 8);
  std::ostringstream out(std::ios::binary);
  check(CGAL_bof::write_eigenbasis(out, b, fingerprint), "write_eigenbasis failed on a loaded basis");
  const std::string again = out.str();
  check(again.size() == bytes.size(), "a loaded basis writes to a file of another size");
  check(std::memcmp(again.data(), bytes.data(), 12) == 0 &&
            std::memcmp(again.data() + 16, bytes.data() + 16, bytes.size() - 24) == 0,
        "a loaded basis does not write back to the same bytes");
}

void run_reader(const std::string& bytes, std::uint64_t expected)
{
  CGAL_bof::Laplace_beltrami_eigenbasis basis(Eigen::VectorXd::Constant(1, 7.0), Eigen::MatrixXd::Constant(2, 1, 5.0),
                                              Eigen::VectorXd::Constant(2, 3.0), 2.0);
  std::istringstream in(bytes, std::ios::binary);
  std::string reason;
  CGAL_bof::Eigenbasis_cache_status status;
  try
  {
    status = CGAL_bof::read_eigenbasis(in, expected, basis, &reason);
  }
  catch(const std::exception& e)
  {
    fail(std::string("read_eigenbasis threw: ") + e.what());
  }
  switch(status)
  {
  case CGAL_bof::Eigenbasis_cache_status::LOADED:
    check(bytes.size() >= 64, "LOADED from a file shorter than header + checksum");
    if(expected != 0)
    {
      std::uint64_t f;
      std::memcpy(&f, bytes.data() + 16, 8);
      check(f == expected, "LOADED an entry of another fingerprint");
    }
    check_loaded(basis, bytes);
    break;
  case CGAL_bof::Eigenbasis_cache_status::STALE:
  case CGAL_bof::Eigenbasis_cache_status::CORRUPT:
    check(!reason.empty(), "STALE or CORRUPT without a reason");
    [[fallthrough]];
  case CGAL_bof::Eigenbasis_cache_status::MISSING:
    check(basis.size() == 1 && basis.number_of_vertices() == 2 && basis.eigenvalue(0) == 7.0 && basis.length_scale() == 2.0,
          "read_eigenbasis modified the basis without loading it");
    break;
  default:
    fail("read_eigenbasis returned an unknown status");
  }
}

void run_cache(const std::string& bytes)
{
  static const Mesh tm = octahedron();
  const std::string dir = bof_fuzz::scratch_dir("cache");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  CGAL_bof::Eigenbasis_cache cache(dir);
  const auto np = bp::number_of_eigenpairs(octahedron_k);
  const std::uint64_t key = CGAL_bof::eigenbasis_fingerprint(tm, np);
  bof_fuzz::write_file(cache.path(key), reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  try
  {
    const CGAL_bof::Laplace_beltrami_eigenbasis b =
        CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, bp::number_of_eigenpairs(octahedron_k).eigenbasis_cache(&cache));
    check(b.size() == octahedron_k && b.number_of_vertices() == num_vertices(tm),
          "compute_laplace_beltrami_eigenbasis with a cache returned a basis of the wrong size");
    check(b.eigenvalues().allFinite() && b.eigenvectors().allFinite() && b.mass().allFinite(),
          "compute_laplace_beltrami_eigenbasis with a cache returned non-finite values");
  }
  catch(const CGAL_bof::Numerical_error&)
  {
    fail("the eigensolver failed on the octahedron");
  }
  catch(const std::exception& e)
  {
    fail(std::string("compute_laplace_beltrami_eigenbasis with a cache threw: ") + e.what());
  }
  // The entry is now valid (loaded or rewritten).
  CGAL_bof::Laplace_beltrami_eigenbasis again;
  check(cache.load(key, again) == CGAL_bof::Eigenbasis_cache_status::LOADED,
        "the cache entry is not valid after compute_laplace_beltrami_eigenbasis");
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  bof_fuzz::install_cgal_failure_handler();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size == 0) return 0;
  const std::uint8_t mode = data[0];
  std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  if(mode & 1) fix_checksum(bytes);
  if(mode & 4) run_cache(bytes);
  else run_reader(bytes, (mode & 2) ? seed_fingerprint : 0);
  return 0;
}
