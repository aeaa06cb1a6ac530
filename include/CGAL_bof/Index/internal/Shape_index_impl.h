// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The definitions of Shape_index (Index/Shape_index.h).
#ifndef CGAL_BOF_INDEX_INTERNAL_SHAPE_INDEX_IMPL_H
#define CGAL_BOF_INDEX_INTERNAL_SHAPE_INDEX_IMPL_H

#include <CGAL_bof/Index/Shape_index.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/parallel_for.h>
#include <CGAL_bof/version.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace CGAL_bof {
namespace internal {

constexpr char index_magic[9] = "CGALBOFX";

// Appends a section: tag, payload length, payload, checksum of the payload.
inline void put_section(std::string& out, const char (&tag)[5], const std::string& payload)
{
  out.append(tag, 4);
  const std::uint64_t n = payload.size();
  out.append(reinterpret_cast<const char*>(&n), 8);
  out += payload;
  Fnv1a h;
  h.add(payload.data(), payload.size());
  const std::uint64_t c = h.value();
  out.append(reinterpret_cast<const char*>(&c), 8);
}

// Reads the next section, which must be `tag`, and returns a reader of its payload (a view into
// the bytes of `r`, which must outlive it). Throws naming the file.
inline Byte_reader get_section(const std::string& file, Byte_reader& r, const char (&tag)[5], const std::string& which)
{
  char t[4];
  std::uint64_t n = 0;
  const std::string name = "section " + std::string(tag, 4) + which;
  if(!r.get_bytes(t, 4) || !r.get(n)) throw Invalid_input(file, name + ": the file ends before it (truncated)");
  if(std::memcmp(t, tag, 4) != 0) throw Invalid_input(file, name + ": found '" + std::string(t, 4) + "' instead (damaged file)");
  if(n > r.remaining() || r.remaining() - n < 8)
    throw Invalid_input(file, name + ": announces " + std::to_string(n) + " bytes, more than the rest of the file holds (truncated)");
  const Byte_reader payload(r.position(), static_cast<std::size_t>(n));
  r.skip(static_cast<std::size_t>(n));
  std::uint64_t c = 0;
  r.get(c);
  Fnv1a h;
  h.add(payload.position(), payload.remaining());
  if(h.value() != c) throw Invalid_input(file, name + ": checksum mismatch (damaged file)");
  return payload;
}

inline void expect_end(const std::string& file, const Byte_reader& payload, const std::string& section)
{
  if(payload.remaining() != 0) throw Invalid_input(file, section + ": " + std::to_string(payload.remaining()) + " unexpected bytes at its end");
}

} // namespace internal

CGAL_BOF_INLINE Shape_index::Shape_index(std::vector<std::shared_ptr<const Shape_encoder>> encoders, std::vector<std::vector<float>> vectors,
                                        std::vector<std::string> names, std::vector<std::string> labels, const Description_options& description)
    : m_encoders(std::move(encoders)), m_vectors(std::move(vectors)), m_names(std::move(names)), m_labels(std::move(labels)),
      m_description(description)
{
  if(m_vectors.size() != m_encoders.size())
    throw Invalid_input("index", std::to_string(m_vectors.size()) + " vector sets for " + std::to_string(m_encoders.size()) + " methods");
  if(m_labels.empty()) m_labels.resize(m_names.size());
  if(m_labels.size() != m_names.size())
    throw Invalid_input("index", std::to_string(m_labels.size()) + " labels for " + std::to_string(m_names.size()) + " models");
  for(std::size_t m = 0; m < m_encoders.size(); ++m)
  {
    if(!m_encoders[m]) throw Invalid_input("index", "method " + std::to_string(m + 1) + " is null");
    const std::string& spec = m_encoders[m]->specification();
    for(std::size_t j = 0; j < m; ++j)
      if(m_encoders[j]->specification() == spec) throw Invalid_input(spec, "the method is given twice");
    if(m_vectors[m].size() != m_names.size() * m_encoders[m]->dimension())
      throw Invalid_input(spec, std::to_string(m_vectors[m].size()) + " values for " + std::to_string(m_names.size()) +
                                    " models of dimension " + std::to_string(m_encoders[m]->dimension()));
    for(float x : m_vectors[m])
      if(!std::isfinite(x)) throw Invalid_input(spec, "a vector value is not finite");
  }
  m_search_kind.assign(m_encoders.size(), std::string());
  m_search.assign(m_encoders.size(), std::string());
}

CGAL_BOF_INLINE Shape_index Shape_index::build(const std::vector<Shape_description>& descriptions, const std::vector<std::string>& methods,
                                               const std::vector<std::string>& labels, const Training_options& options)
{
  if(methods.empty()) throw Invalid_input("index", "no method given");
  if(descriptions.empty()) throw Invalid_input("index", "no model to index");
  if(!labels.empty() && labels.size() != descriptions.size())
    throw Invalid_input("index", std::to_string(labels.size()) + " labels for " + std::to_string(descriptions.size()) + " models");
  Shape_index index;
  std::vector<const Shape_description*> training;
  for(const Shape_description& d : descriptions)
  {
    training.push_back(&d);
    index.m_names.push_back(d.name);
  }
  index.m_labels = labels.empty() ? std::vector<std::string>(descriptions.size()) : labels;
  for(const std::string& spec : methods)
  {
    if(index.find_method(spec) != index.number_of_methods()) throw Invalid_input(spec, "the method is given twice");
    std::shared_ptr<const Shape_encoder> enc = Method_registry::instance().train(training, spec, options);
    if(enc->specification() != spec)
      throw Invalid_input(spec, "the method's training returned an encoder of another specification ('" + enc->specification() +
                                    "'): it could not be found again in the index");
    const std::size_t D = enc->dimension();
    std::vector<float> v(descriptions.size() * D);
    const std::vector<std::vector<float>>& trained = enc->training_vectors();
    if(trained.size() == descriptions.size())
    {
      for(std::size_t i = 0; i < trained.size(); ++i)
      {
        if(trained[i].size() != D) throw Invalid_input(spec, "the method's training vectors do not have its dimension");
        std::copy(trained[i].begin(), trained[i].end(), v.begin() + std::ptrdiff_t(i * D));
      }
    }
    else
      internal::parallel_for(descriptions.size(), options.number_of_threads, [&](std::size_t i) {
        const std::vector<float> x = enc->encode(descriptions[i]);
        if(x.size() != D) throw Invalid_input(descriptions[i].name, "the method's vector does not have its dimension");
        std::copy(x.begin(), x.end(), v.begin() + std::ptrdiff_t(i * D));
      });
    index.m_encoders.push_back(enc);
    index.m_vectors.push_back(std::move(v));
    index.m_search_kind.emplace_back();
    index.m_search.emplace_back();
  }
  return index;
}

CGAL_BOF_INLINE std::size_t Shape_index::find_method(const std::string& spec) const
{
  for(std::size_t m = 0; m < m_encoders.size(); ++m)
    if(m_encoders[m]->specification() == spec) return m;
  return m_encoders.size();
}

CGAL_BOF_INLINE void Shape_index::add(const Shape_description& d, const std::string& label)
{
  std::vector<std::vector<float>> x(m_encoders.size());
  for(std::size_t m = 0; m < m_encoders.size(); ++m)
  {
    x[m] = m_encoders[m]->encode(d);
    if(x[m].size() != m_encoders[m]->dimension()) throw Invalid_input(d.name, "the method's vector does not have its dimension");
  }
  for(std::size_t m = 0; m < m_encoders.size(); ++m) m_vectors[m].insert(m_vectors[m].end(), x[m].begin(), x[m].end());
  m_names.push_back(d.name);
  m_labels.push_back(label);
}

CGAL_BOF_INLINE std::vector<Index_match> Shape_index::query(const Shape_description& d, std::size_t k, std::size_t method,
                                                            std::size_t number_of_threads) const
{
  if(method >= m_encoders.size()) throw Invalid_input("index", "no method " + std::to_string(method));
  return query_vector(m_encoders[method]->encode(d), k, method, number_of_threads);
}

CGAL_BOF_INLINE std::vector<Index_match> Shape_index::query_vector(const std::vector<float>& x, std::size_t k, std::size_t method,
                                                                   std::size_t number_of_threads) const
{
  if(method >= m_encoders.size()) throw Invalid_input("index", "no method " + std::to_string(method));
  const Shape_encoder& e = *m_encoders[method];
  const std::size_t D = e.dimension(), N = size();
  if(x.size() != D)
    throw Invalid_input("query", "a vector of " + std::to_string(x.size()) + " values for a method of dimension " + std::to_string(D));
  std::vector<double> dist(N);
  internal::parallel_for(N, number_of_threads, [&](std::size_t i) { dist[i] = vector_distance(x.data(), vector(method, i), D, e.metric()); });
  std::vector<std::size_t> order(N);
  for(std::size_t i = 0; i < N; ++i) order[i] = i;
  k = std::min(k, N);
  auto closer = [&](std::size_t a, std::size_t b) { return dist[a] < dist[b] || (dist[a] == dist[b] && a < b); };
  std::partial_sort(order.begin(), order.begin() + std::ptrdiff_t(k), order.end(), closer);
  std::vector<Index_match> out(k);
  for(std::size_t j = 0; j < k; ++j)
  {
    const std::size_t i = order[j];
    out[j].index = i;
    out[j].name = m_names[i];
    out[j].label = m_labels[i];
    out[j].distance = dist[i];
  }
  return out;
}

CGAL_BOF_INLINE Eigen::MatrixXd vector_distance_matrix(const std::vector<const float*>& rows, std::size_t dimension,
                                                       Vector_metric metric, std::size_t number_of_threads)
{
  const std::size_t N = rows.size();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(Eigen::Index(N), Eigen::Index(N));
  internal::parallel_for(N, number_of_threads, [&](std::size_t i) {
    for(std::size_t j = 0; j < N; ++j)
      if(j != i) M(Eigen::Index(i), Eigen::Index(j)) = vector_distance(rows[i], rows[j], dimension, metric);
  });
  return M;
}

CGAL_BOF_INLINE Eigen::MatrixXd Shape_index::distance_matrix(std::size_t method, std::size_t number_of_threads) const
{
  if(method >= m_encoders.size()) throw Invalid_input("index", "no method " + std::to_string(method));
  std::vector<const float*> rows(size());
  for(std::size_t i = 0; i < rows.size(); ++i) rows[i] = vector(method, i);
  return vector_distance_matrix(rows, m_encoders[method]->dimension(), m_encoders[method]->metric(), number_of_threads);
}

CGAL_BOF_INLINE void Shape_index::save(const std::string& file) const
{
  std::string out(internal::index_magic, 8);
  const std::uint32_t version = format_version, zero = 0;
  out.append(reinterpret_cast<const char*>(&version), 4);
  out.append(reinterpret_cast<const char*>(&zero), 4);
  {
    internal::Byte_writer w;
    w.put_string(CGAL_BOF_VERSION_STRING);
    w.put(std::uint64_t(size()));
    w.put(std::uint64_t(number_of_methods()));
    internal::put_section(out, "INFO", w.bytes());
  }
  {
    internal::Byte_writer w;
    for(std::size_t i = 0; i < size(); ++i)
    {
      w.put_string(m_names[i]);
      w.put_string(m_labels[i]);
    }
    internal::put_section(out, "NAME", w.bytes());
  }
  {
    internal::Byte_writer w;
    w.put(std::uint64_t(m_description.target_vertices));
    internal::put_section(out, "DESC", w.bytes());
  }
  for(std::size_t m = 0; m < number_of_methods(); ++m)
  {
    const Shape_encoder& e = *m_encoders[m];
    internal::Byte_writer w;
    w.put_string(e.method());
    w.put_string(e.specification());
    w.put(std::uint32_t(e.metric()));
    w.put(std::uint64_t(e.dimension()));
    internal::Byte_writer state;
    e.write(state);
    w.put_string(state.bytes());
    internal::put_section(out, "METH", w.bytes());
    internal::Byte_writer v;
    v.put_vector(m_vectors[m]);
    internal::put_section(out, "VECS", v.bytes());
    internal::Byte_writer a;
    a.put_string(m_search_kind[m]);
    a.put_string(m_search[m]);
    internal::put_section(out, "SRCH", a.bytes());
  }
  internal::put_section(out, "END ", std::string());

  namespace fs = std::filesystem;
  const fs::path target(file);
  std::random_device rd;
  const fs::path tmp = target.parent_path() / (target.filename().string() + ".tmp-" + std::to_string(rd()));
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if(!f) throw Invalid_input(file, std::string("cannot be written (") + std::strerror(errno) + ")");
    f.write(out.data(), std::streamsize(out.size()));
    f.close();
    if(!f)
    {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw Invalid_input(file, "writing failed (disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if(ec)
  {
    fs::remove(tmp, ec);
    throw Invalid_input(file, "cannot be replaced (" + ec.message() + ")");
  }
}

CGAL_BOF_INLINE Shape_index Shape_index::load(const std::string& file)
{
  std::ifstream f(file, std::ios::binary);
  if(!f) throw Invalid_input(file, "cannot be opened");
  std::ostringstream ss;
  ss << f.rdbuf();
  const std::string bytes = ss.str();
  internal::Byte_reader r(bytes.data(), bytes.size());
  char magic[8];
  std::uint32_t version = 0, zero = 0;
  if(!r.get_bytes(magic, 8) || std::memcmp(magic, internal::index_magic, 8) != 0)
    throw Invalid_input(file, "not a CGAL_bof index (bad magic)");
  if(!r.get(version) || !r.get(zero)) throw Invalid_input(file, "truncated header");
  if(version != 1 && version != format_version)
    throw Invalid_input(file, "index format version " + std::to_string(version) + "; this program reads versions 1 to " +
                                  std::to_string(format_version) + " (rebuild the index with this version)");
  Shape_index index;
  internal::Byte_reader p = internal::get_section(file, r, "INFO", "");
  std::string writer;
  std::uint64_t n = 0, methods = 0;
  if(!p.get_string(writer) || !p.get(n) || !p.get(methods)) throw Invalid_input(file, "section INFO: truncated");
  internal::expect_end(file, p, "section INFO");
  // each model needs at least 16 bytes of names: n is bounded by the file's size before any allocation
  if(n > bytes.size() / 16 || methods > bytes.size() / 16) throw Invalid_input(file, "section INFO: impossible counts");

  p = internal::get_section(file, r, "NAME", "");
  for(std::uint64_t i = 0; i < n; ++i)
  {
    std::string name, label;
    if(!p.get_string(name) || !p.get_string(label)) throw Invalid_input(file, "section NAME: truncated at model " + std::to_string(i));
    index.m_names.push_back(std::move(name));
    index.m_labels.push_back(std::move(label));
  }
  internal::expect_end(file, p, "section NAME");
  if(version >= 2)
  {
    p = internal::get_section(file, r, "DESC", "");
    std::uint64_t target = 0;
    if(!p.get(target)) throw Invalid_input(file, "section DESC: truncated");
    internal::expect_end(file, p, "section DESC");
    index.m_description.target_vertices = static_cast<std::size_t>(target);
  }

  for(std::uint64_t m = 0; m < methods; ++m)
  {
    const std::string which = " (method " + std::to_string(m + 1) + ")";
    p = internal::get_section(file, r, "METH", which);
    std::string name, spec, state;
    std::uint32_t metric = 0;
    std::uint64_t dim = 0;
    if(!p.get_string(name) || !p.get_string(spec) || !p.get(metric) || !p.get(dim) || !p.get_string(state))
      throw Invalid_input(file, "section METH" + which + ": truncated");
    internal::expect_end(file, p, "section METH" + which);
    internal::Byte_reader sr(state.data(), state.size());
    std::string why;
    std::shared_ptr<const Shape_encoder> enc = Method_registry::instance().read(name, sr, why);
    if(!enc) throw Invalid_input(file, "section METH" + which + ", " + spec + ": " + why);
    if(sr.remaining() != 0) throw Invalid_input(file, "section METH" + which + ", " + spec + ": unexpected bytes after the trained state");
    if(enc->dimension() != dim || std::uint32_t(enc->metric()) != metric || enc->specification() != spec)
      throw Invalid_input(file, "section METH" + which + ", " + spec + ": the trained state disagrees with the method's header");
    p = internal::get_section(file, r, "VECS", which);
    std::vector<float> v;
    if(!p.get_vector(v)) throw Invalid_input(file, "section VECS" + which + ": truncated");
    internal::expect_end(file, p, "section VECS" + which);
    if(v.size() != n * dim)
      throw Invalid_input(file, "section VECS" + which + ": " + std::to_string(v.size()) + " values for " + std::to_string(n) +
                                    " models of dimension " + std::to_string(dim));
    for(float x : v)
      if(!std::isfinite(x)) throw Invalid_input(file, "section VECS" + which + ": a value is not finite");
    std::string kind, search;
    if(version >= 2)
    {
      p = internal::get_section(file, r, "SRCH", which);
      if(!p.get_string(kind) || !p.get_string(search)) throw Invalid_input(file, "section SRCH" + which + ": truncated");
      internal::expect_end(file, p, "section SRCH" + which);
    }
    index.m_encoders.push_back(enc);
    index.m_vectors.push_back(std::move(v));
    index.m_search_kind.push_back(std::move(kind));
    index.m_search.push_back(std::move(search));
  }
  internal::get_section(file, r, "END ", "");
  if(r.remaining() != 0) throw Invalid_input(file, std::to_string(r.remaining()) + " bytes after the end section");
  return index;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_INDEX_INTERNAL_SHAPE_INDEX_IMPL_H
