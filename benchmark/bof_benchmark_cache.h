// The run cache of bof_benchmark (included by bof_benchmark_methods.h): what a run has computed,
// written as it goes, so that an interrupted run can be resumed with --resume.
//
// Layout of the cache folder (default OUT/cache):
//   eigenbasis_<key>.bin  one per mesh: the library's Eigenbasis_cache format; key = the
//                         library's eigenbasis_fingerprint() (mesh + spectral parameters), so
//                         these entries are reused by any build of the library;
//   curves_<key>.bin      one per mesh: the closed curves of stages 2-4, their statistics and the
//                         number of feature points; key = eigenbasis key + this build;
//   method_<key>.bin      one per method: its distance matrix (float64), times and notes; key =
//                         method spec + seed + number of eigenpairs + the eigenbasis keys of the
//                         evaluated models in order + this build (their curves are a function of
//                         these two).
// "This build" is a hash of the bof_benchmark executable itself: curves and method results
// written by another build (other code) are not trusted and are recomputed.
//
// Every entry is written to a temporary name and renamed, and ends with an FNV-1a checksum of its
// bytes; an entry is used only if its magic, version, key, sizes (checked against the file size
// before any allocation), checksum and values (all finite) are right. Anything else is reported
// (file and reason) and recomputed. Results read from the cache are bit-identical to recomputed
// ones: the per-model stages and the methods are deterministic for a seed, whatever the number of
// threads. Several runs may share a cache one after the other (--cache DIR --resume), not at the
// same time: a run removes the temporary files it finds when it starts.
#ifndef CGAL_BOF_BENCHMARK_CACHE_H
#define CGAL_BOF_BENCHMARK_CACHE_H

#include <CGAL_bof/Closed_curve_3.h>
#include <CGAL_bof/Level_curves/Marching_triangles_extractor.h>
#include <CGAL_bof/Spectral/Eigenbasis_cache.h>
#include <CGAL_bof/Index/internal/curves_io.h>
#include <CGAL_bof/internal/binary_io.h>

#include <Eigen/Core>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

namespace bof_benchmark {

namespace cache_format {

constexpr std::uint32_t curves_version = 1;
constexpr std::uint32_t method_version = 1;

// The byte strings of the library (internal/binary_io.h).
using Writer = CGAL_bof::internal::Byte_writer;
using Reader = CGAL_bof::internal::Byte_reader;
using CGAL_bof::internal::checksum_ok;

// The header of an entry: the magic (8 bytes), the format version, a zero word, the key.
inline void put_header(Writer& w, const char* magic, std::uint32_t version, std::uint64_t key)
{
  w.put_bytes(magic, 8);
  w.put(version);
  w.put(std::uint32_t(0));
  w.put(key);
}

// Checks the header and the checksum of an entry; on success `r` reads what follows the key.
// `key_differs` is the reason given when the key is not `key`.
inline bool open_entry(const std::string& bytes, const char* magic, std::uint32_t expected_version, std::uint64_t key,
                       const char* key_differs, Reader& r, std::string& why)
{
  std::size_t payload = 0;
  if(bytes.size() < 8 + 4 + 4 + 8 + 8) return (why = "file too short for the header"), false;
  if(std::memcmp(bytes.data(), magic, 8) != 0) return (why = "bad magic"), false;
  if(!checksum_ok(bytes, payload)) return (why = "checksum mismatch (truncated or damaged)"), false;
  r = Reader(bytes.data() + 8, payload - 8);
  std::uint32_t version = 0, zero = 0;
  std::uint64_t k = 0;
  if(!r.get(version) || !r.get(zero) || !r.get(k)) return (why = "truncated header"), false;
  if(version != expected_version) return (why = "other format version"), false;
  if(k != key) return (why = key_differs), false;
  return true;
}

} // namespace cache_format

// What one model's stages 2-4 produced.
struct Cached_curves
{
  std::vector<CGAL_bof::Closed_curve_3> curves;
  CGAL_bof::Level_curve_statistics statistics;
  std::size_t feature_points = 0;
};

// What one method produced.
struct Cached_method
{
  Eigen::MatrixXd distances;
  double seconds[3] = {0, 0, 0}; // descriptors, vocabulary, matching
  std::string notes;
};

class Run_cache
{
public:
  enum class Status { LOADED, MISSING, CORRUPT };

  // A disabled cache (nothing read or written).
  Run_cache() = default;

  // A cache in `directory` (created if needed); entries are read only when `resume`. After the
  // `interrupt_after`-th entry written (0: never), the process exits with status 3 at once, as
  // if it had been killed (--simulate-interrupt, for the tests of --resume).
  Run_cache(const std::string& directory, bool resume, std::size_t interrupt_after, const std::string& executable)
    : m_directory(directory), m_enabled(true), m_resume(resume), m_interrupt_after(interrupt_after),
      m_eigen(directory)
  {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(directory, ec);
    if(ec || !fs::is_directory(directory))
      throw std::runtime_error("cannot create the cache folder '" + directory + "'");
    // Temporary files of an interrupted run are never valid entries: remove them.
    for(const auto& e : fs::directory_iterator(directory, ec))
      if(e.path().filename().string().find(".tmp") != std::string::npos) fs::remove(e.path(), ec);
    m_build = hash_file(executable);
  }

  bool enabled() const { return m_enabled; }
  bool resuming() const { return m_enabled && m_resume; }
  const std::string& directory() const { return m_directory; }

  // ------------------------------------------------------------ eigenbases
  Status load_eigenbasis(std::uint64_t key, CGAL_bof::Laplace_beltrami_eigenbasis& basis)
  {
    if(!resuming()) return Status::MISSING;
    std::string why;
    const auto s = m_eigen.load(key, basis, &why);
    if(s == CGAL_bof::Eigenbasis_cache_status::LOADED) { ++eigenbases_loaded; return Status::LOADED; }
    if(s == CGAL_bof::Eigenbasis_cache_status::MISSING) return Status::MISSING;
    report_bad(m_eigen.path(key), why);
    return Status::CORRUPT;
  }
  void store_eigenbasis(std::uint64_t key, const CGAL_bof::Laplace_beltrami_eigenbasis& basis)
  {
    ++eigenbases_computed;
    if(!m_enabled) return;
    if(!m_eigen.store(key, basis)) report_unwritable(m_eigen.path(key));
    written();
  }

  // ------------------------------------------------------------ curves
  std::uint64_t curves_key(std::uint64_t eigenbasis_key) const
  {
    CGAL_bof::internal::Fnv1a h;
    h.add_value(cache_format::curves_version);
    h.add_value(eigenbasis_key);
    h.add_value(m_build);
    return h.value();
  }
  std::string curves_path(std::uint64_t key) const { return path("curves", key); }

  Status load_curves(std::uint64_t key, Cached_curves& out)
  {
    return load_entry(curves_path(key), curves_loaded,
                      [&](const std::string& bytes, std::string& why) { return parse_curves(bytes, key, out, why); });
  }
  void store_curves(std::uint64_t key, const Cached_curves& c)
  {
    store_entry(curves_path(key), curves_computed, [&] { return serialize_curves(key, c); });
  }

  // ------------------------------------------------------------ methods
  std::uint64_t method_key(const std::string& spec, std::uint64_t seed, std::size_t eigenpairs,
                           const std::vector<std::uint64_t>& model_keys) const
  {
    CGAL_bof::internal::Fnv1a h;
    h.add_value(cache_format::method_version);
    h.add(spec.data(), spec.size());
    h.add_value(seed);
    h.add_value(std::uint64_t(eigenpairs));
    h.add_value(std::uint64_t(model_keys.size()));
    for(std::uint64_t k : model_keys) h.add_value(k);
    h.add_value(m_build);
    return h.value();
  }
  std::string method_path(std::uint64_t key) const { return path("method", key); }

  Status load_method(std::uint64_t key, std::size_t n, Cached_method& out)
  {
    return load_entry(method_path(key), methods_loaded,
                      [&](const std::string& bytes, std::string& why) { return parse_method(bytes, key, n, out, why); });
  }
  void store_method(std::uint64_t key, const Cached_method& m)
  {
    store_entry(method_path(key), methods_computed, [&] { return serialize_method(key, m); });
  }

  // ------------------------------------------------------------ what happened
  std::atomic<std::size_t> eigenbases_loaded{0}, eigenbases_computed{0}, curves_loaded{0}, curves_computed{0},
      methods_loaded{0}, methods_computed{0};

  // The entries found corrupt or stale ("file: reason"), in the order they were found.
  std::vector<std::string> bad_entries() const
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_bad;
  }
  std::vector<std::string> unwritable_entries() const
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_unwritable;
  }

  // The bytes of a curves entry (see parse_curves()).
  static std::string serialize_curves(std::uint64_t key, const Cached_curves& c)
  {
    cache_format::Writer w;
    cache_format::put_header(w, "CGALBOFC", cache_format::curves_version, key);
    CGAL_bof::internal::put_curves(w, c.feature_points, c.statistics, c.curves);
    return w.finish();
  }

  // The bytes of a method entry (see parse_method()).
  static std::string serialize_method(std::uint64_t key, const Cached_method& m)
  {
    cache_format::Writer w;
    cache_format::put_header(w, "CGALBOFM", cache_format::method_version, key);
    w.put(std::uint64_t(m.distances.rows()));
    for(double s : m.seconds) w.put(s);
    w.put(std::uint64_t(m.notes.size()));
    w.put_bytes(m.notes.data(), m.notes.size());
    w.put_bytes(m.distances.data(), sizeof(double) * static_cast<std::size_t>(m.distances.size()));
    return w.finish();
  }

  // Parses a curves entry whose key must be `key` (also used by fuzz/fuzz_run_cache.cpp).
  static bool parse_curves(const std::string& bytes, std::uint64_t key, Cached_curves& out, std::string& why)
  {
    cache_format::Reader r(nullptr, 0);
    if(!cache_format::open_entry(bytes, "CGALBOFC", cache_format::curves_version, key,
                                 "key differs (mesh, parameters or build changed)", r, why))
      return false;
    Cached_curves c;
    if(!CGAL_bof::internal::get_curves(r, c.feature_points, c.statistics, c.curves, why)) return false;
    if(r.remaining() != 0) return (why = "trailing bytes"), false;
    out = std::move(c);
    return true;
  }

  // Parses a method entry of an n × n matrix whose key must be `key` (also used by the fuzzer).
  static bool parse_method(const std::string& bytes, std::uint64_t key, std::size_t n, Cached_method& out, std::string& why)
  {
    cache_format::Reader r(nullptr, 0);
    if(!cache_format::open_entry(bytes, "CGALBOFM", cache_format::method_version, key,
                                 "key differs (models, method, seed or build changed)", r, why))
      return false;
    std::uint64_t rows = 0, nnotes = 0;
    Cached_method m;
    if(!r.get(rows) || rows != n) return (why = "matrix size differs from the number of models"), false;
    for(double& s : m.seconds)
      if(!r.get(s)) return (why = "truncated header"), false;
    if(!r.get(nnotes) || nnotes > r.remaining()) return (why = "bad notes length"), false;
    m.notes.resize(static_cast<std::size_t>(nnotes));
    r.get_bytes(&m.notes[0], m.notes.size());
    if(n > r.remaining() / 8 || (n != 0 && n > r.remaining() / 8 / n) || r.remaining() != 8 * n * n)
      return (why = "matrix size does not match the file length"), false;
    m.distances.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    r.get_bytes(m.distances.data(), 8 * n * n);
    if(!m.distances.allFinite()) return (why = "non-finite distance"), false;
    out = std::move(m);
    return true;
  }

private:
  std::string path(const char* kind, std::uint64_t key) const
  {
    std::ostringstream s;
    s << m_directory << "/" << kind << "_" << std::hex << std::setw(16) << std::setfill('0') << key << ".bin";
    return s.str();
  }

  // Reads `file` when resuming and parses it with `parse(bytes, why)` (which leaves its output
  // untouched on failure); counts a load, reports a bad entry.
  template <class Parse>
  Status load_entry(const std::string& file, std::atomic<std::size_t>& loaded, const Parse& parse)
  {
    if(!resuming()) return Status::MISSING;
    std::string bytes, why;
    if(!read_file(file, bytes)) return Status::MISSING;
    if(parse(bytes, why)) { ++loaded; return Status::LOADED; }
    report_bad(file, why);
    return Status::CORRUPT;
  }

  // Counts a computed entry and writes the bytes `serialize()` gives (when the cache is enabled).
  template <class Serialize>
  void store_entry(const std::string& file, std::atomic<std::size_t>& computed, const Serialize& serialize)
  {
    ++computed;
    if(m_enabled) write_entry(file, serialize());
  }

  static bool read_file(const std::string& file, std::string& bytes)
  {
    std::ifstream in(file, std::ios::binary);
    if(!in) return false;
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return true;
  }

  // FNV-1a of a file's bytes (0 if unreadable).
  static std::uint64_t hash_file(const std::string& file)
  {
    std::string bytes;
    if(!read_file(file, bytes)) return 0;
    CGAL_bof::internal::Fnv1a h;
    h.add(bytes.data(), bytes.size());
    return h.value();
  }

  void write_entry(const std::string& file, const std::string& bytes)
  {
    std::ostringstream tmp;
    tmp << file << ".tmp" << std::hex << reinterpret_cast<std::uintptr_t>(&bytes);
    bool ok = false;
    {
      std::ofstream out(tmp.str(), std::ios::binary | std::ios::trunc);
      ok = out && out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    }
    ok = ok && std::rename(tmp.str().c_str(), file.c_str()) == 0;
    if(!ok)
    {
      std::remove(tmp.str().c_str());
      report_unwritable(file);
    }
    written();
  }

  void written()
  {
    const std::size_t n = ++m_written;
    if(m_interrupt_after != 0 && n >= m_interrupt_after)
    {
      std::cerr << "bof_benchmark: simulated interruption after " << n << " cache entries\n" << std::flush;
      std::_Exit(3);
    }
  }

  void report_bad(const std::string& file, const std::string& why)
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_bad.push_back(file + ": " + why);
  }
  void report_unwritable(const std::string& file)
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_unwritable.push_back(file);
  }

  std::string m_directory;
  bool m_enabled = false, m_resume = false;
  std::size_t m_interrupt_after = 0;
  std::atomic<std::size_t> m_written{0};
  std::uint64_t m_build = 0;
  CGAL_bof::Eigenbasis_cache m_eigen{""};
  mutable std::mutex m_mutex;
  std::vector<std::string> m_bad, m_unwritable;
};

} // namespace bof_benchmark

#endif // CGAL_BOF_BENCHMARK_CACHE_H
