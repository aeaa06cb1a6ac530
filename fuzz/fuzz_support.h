// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Helpers shared by the libFuzzer targets of fuzz/: per-process scratch files, the policy for
// unexpected outcomes (abort, so that libFuzzer records the input), and CGAL's failure handler.
#ifndef CGAL_BOF_FUZZ_SUPPORT_H
#define CGAL_BOF_FUZZ_SUPPORT_H

#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/Spectral/Eigenbasis_cache.h>

#include <CGAL/assertions_behaviour.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <unistd.h>

namespace bof_fuzz {

// Prints what went wrong and aborts: libFuzzer reports a "deadly signal" and writes the input as
// crash-<sha1> in the artifact folder.
[[noreturn]] inline void fail(const std::string& what)
{
  std::cerr << "\n*** CGAL_bof fuzz target: " << what << std::endl;
  std::abort();
}

inline void check(bool ok, const std::string& what)
{
  if(!ok) fail(what);
}

// A file name private to this process (libFuzzer's -jobs/-fork run several processes at once),
// with the extension `ext` because the readers choose the format by the extension.
inline std::string scratch_file(const std::string& tag, const std::string& ext)
{
  const char* tmp = std::getenv("TMPDIR");
  const std::string dir = tmp != nullptr && *tmp != '\0' ? tmp : "/tmp";
  return dir + "/cgal_bof_fuzz_" + std::to_string(static_cast<long>(getpid())) + "_" + tag +
         (ext.empty() ? std::string() : "." + ext);
}

inline std::string scratch_dir(const std::string& tag) { return scratch_file(tag, ""); }

inline void write_file(const std::string& file, const std::uint8_t* data, std::size_t size)
{
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if(!out) fail("cannot write the scratch file " + file);
}

// A documented error must name its input and give a reason.
inline void check_invalid_input(const CGAL_bof::Invalid_input& e, const std::string& file)
{
  check(e.source() == file, "Invalid_input does not name the file '" + file + "': " + e.what());
  check(!e.reason().empty(), "Invalid_input without a reason for " + file);
}

// FNV-1a of the input: a deterministic per-input choice of options without consuming bytes.
inline std::uint64_t hash_bytes(const std::uint8_t* data, std::size_t size)
{
  std::uint64_t h = 1469598103934665603ULL;
  for(std::size_t i = 0; i < size; ++i) { h ^= data[i]; h *= 1099511628211ULL; }
  return h;
}

// CGAL assertions stay on in the fuzz build. By default CGAL throws an exception on a failed
// assertion; the readers of CGAL_bof catch std::exception around CGAL's IO and would turn it into
// an Invalid_input, hiding it. Abort instead: an assertion is a bug (in CGAL_bof's pre-checks when
// it fires in a CGAL reader on bad input).
inline void cgal_failure_handler(const char* type, const char* expr, const char* file, int line, const char* msg)
{
  std::cerr << "\n*** CGAL " << (type ? type : "failure") << " violated: " << (expr ? expr : "") << "\n    at "
            << (file ? file : "?") << ":" << line << (msg && *msg ? std::string("\n    ") + msg : std::string()) << std::endl;
  std::abort();
}

inline void install_cgal_failure_handler()
{
  CGAL::set_error_handler(cgal_failure_handler);
  CGAL::set_error_behaviour(CGAL::ABORT);
}

// Rewrites the trailing 8 bytes of `bytes` as the FNV-1a checksum of the bytes before them (the
// layout of the eigenbasis cache entries and of bof_benchmark's run-cache entries), so that a
// target gets past the checksum to the checks behind it.
inline void fix_checksum(std::string& bytes)
{
  if(bytes.size() < 8) return;
  CGAL_bof::internal::Fnv1a h;
  h.add(bytes.data(), bytes.size() - 8);
  const std::uint64_t c = h.value();
  std::memcpy(&bytes[bytes.size() - 8], &c, 8);
}

} // namespace bof_fuzz

#endif // CGAL_BOF_FUZZ_SUPPORT_H
