// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INDEX_HNSW_SEARCH_H
#define CGAL_BOF_INDEX_HNSW_SEARCH_H

/// \file Hnsw_search.h
/// Approximate k-nearest-model search in a `Shape_index` with FAISS's hierarchical navigable
/// small-world graph (`faiss::IndexHNSWFlat`, Malkov & Yashunin 2018) under the method's own
/// metric (L1 for the histograms, L2 for ShapeDNA) — DESIGN §8. Needs FAISS at build time (Debian
/// `libfaiss-dev`, the CMake target `CGAL_bof::FAISS_support` when `CGAL_BOF_HAS_FAISS`).
///
/// Conventions:
/// - The graph is kept with the index (`Shape_index::set_search_structure()`, kind
///   `faiss-hnsw`, the bytes of `faiss::write_index()`; it holds a float copy of the vectors) and
///   saved in its file. `from_index()` reads it back and inserts the models `add()`ed since.
/// - It is built and extended on one thread, so that the same vectors give the same graph, byte
///   for byte (FAISS's parallel insertion depends on the scheduling).
/// - A query asks the graph for `ef_search` candidates (at least k) and ranks them by the exact
///   distance of the index (`vector_distance()`, double precision, ties broken by position):
///   the answers and their distances are those of exact search whenever the true k nearest are
///   among the candidates; recall against exact search is measured in the benchmark.

#include <CGAL_bof/Index/Shape_index.h>
#include <CGAL_bof/exceptions.h>

#include <faiss/IndexHNSW.h>
#include <faiss/impl/io.h>
#include <faiss/index_io.h>
#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIndex
/// The construction parameters of an `Hnsw_search` graph.
struct Hnsw_parameters
{
  /// Links per node (FAISS's `M`; the bottom layer has twice as many).
  int links = 32;
  /// Candidate list while inserting (`efConstruction`).
  int ef_construction = 80;
};

/// \ingroup PkgCGAL_bofIndex
/// An HNSW graph over the vectors of one method of an index (see the file documentation).
class Hnsw_search
{
public:
  /// The kind under which the graph is kept with the index.
  static constexpr const char* kind = "faiss-hnsw";

  /// Builds the graph of method `m`'s vectors of `index`.
  static Hnsw_search build(const Shape_index& index, std::size_t m, const Hnsw_parameters& p = Hnsw_parameters())
  {
    check_method(index, m);
    const faiss::MetricType metric = index.encoder(m).metric() == Vector_metric::L1 ? faiss::METRIC_L1 : faiss::METRIC_L2;
    Hnsw_search h;
    h.m_graph = std::make_unique<faiss::IndexHNSWFlat>(int(index.encoder(m).dimension()), p.links, metric);
    h.m_graph->hnsw.efConstruction = p.ef_construction;
    h.extend(index, m);
    return h;
  }

  /// The graph kept with method `m` of `index`, with the models added since inserted.
  /// \throws Invalid_input if there is none, it is of another kind or its bytes cannot be read
  static Hnsw_search from_index(const Shape_index& index, std::size_t m)
  {
    check_method(index, m);
    if(index.search_structure_kind(m) != kind)
      throw Invalid_input("index", "method " + index.encoder(m).specification() + " has no " + kind + " search structure" +
                                       (index.search_structure_kind(m).empty() ? "" : " (it has " + index.search_structure_kind(m) + ")"));
    faiss::VectorIOReader r;
    const std::string& bytes = index.search_structure(m);
    r.data.assign(bytes.begin(), bytes.end());
    std::unique_ptr<faiss::Index> read;
    try
    {
      read.reset(faiss::read_index(&r));
    }
    catch(const std::exception& e)
    {
      throw Invalid_input("index", std::string("its HNSW graph cannot be read (") + e.what() + ")");
    }
    auto* graph = dynamic_cast<faiss::IndexHNSWFlat*>(read.get());
    if(!graph || std::size_t(graph->d) != index.encoder(m).dimension() || std::size_t(graph->ntotal) > index.size())
      throw Invalid_input("index", "its HNSW graph does not match the method's vectors");
    read.release();
    Hnsw_search h;
    h.m_graph.reset(graph);
    h.extend(index, m);
    return h;
  }

  /// The graph's bytes (for `Shape_index::set_search_structure(m, kind, bytes())`).
  std::string bytes() const
  {
    faiss::VectorIOWriter w;
    faiss::write_index(m_graph.get(), &w);
    return std::string(w.data.begin(), w.data.end());
  }

  /// Number of models in the graph.
  std::size_t size() const { return m_graph ? std::size_t(m_graph->ntotal) : 0; }

  /// The k nearest models of the encoded vector `x` under method `m` of `index` (the index the
  /// graph was built from), nearest first, among `ef_search` candidates (0: max(64, 2k)).
  std::vector<Index_match> query_vector(const Shape_index& index, std::size_t m, const std::vector<float>& x, std::size_t k,
                                        std::size_t ef_search = 0) const
  {
    check_method(index, m);
    const std::size_t D = index.encoder(m).dimension(), N = index.size();
    if(x.size() != D)
      throw Invalid_input("query", "a vector of " + std::to_string(x.size()) + " values for a method of dimension " + std::to_string(D));
    if(size() != N) throw Invalid_input("index", "the HNSW graph holds " + std::to_string(size()) + " of its " + std::to_string(N) + " models");
    if(ef_search == 0) ef_search = std::max<std::size_t>(64, 2 * k);
    const std::size_t c = std::min(N, std::max(k, ef_search));
    std::vector<float> d(c);
    std::vector<faiss::Index::idx_t> id(c, -1);
    faiss::SearchParametersHNSW sp;
    sp.efSearch = int(std::max(c, ef_search));
    m_graph->search(1, x.data(), faiss::Index::idx_t(c), d.data(), id.data(), &sp);
    std::vector<std::pair<double, std::size_t>> ranked;
    for(faiss::Index::idx_t i : id)
      if(i >= 0 && std::size_t(i) < N) ranked.emplace_back(vector_distance(x.data(), index.vector(m, std::size_t(i)), D, index.encoder(m).metric()), std::size_t(i));
    std::sort(ranked.begin(), ranked.end());
    ranked.erase(std::unique(ranked.begin(), ranked.end()), ranked.end());
    std::vector<Index_match> out;
    for(std::size_t j = 0; j < ranked.size() && j < k; ++j)
    {
      const std::size_t i = ranked[j].second;
      out.push_back({i, index.names()[i], index.labels()[i], ranked[j].first});
    }
    return out;
  }

private:
  static void check_method(const Shape_index& index, std::size_t m)
  {
    if(m >= index.number_of_methods()) throw Invalid_input("index", "no method " + std::to_string(m));
  }

  // Inserts the models of the index the graph does not hold yet, on one thread.
  void extend(const Shape_index& index, std::size_t m)
  {
    const std::size_t from = size(), N = index.size(), D = index.encoder(m).dimension();
    if(from >= N) return;
    std::vector<float> rows((N - from) * D);
    for(std::size_t i = from; i < N; ++i) std::copy(index.vector(m, i), index.vector(m, i) + D, rows.begin() + std::ptrdiff_t((i - from) * D));
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    try
    {
      m_graph->add(faiss::Index::idx_t(N - from), rows.data());
    }
    catch(...)
    {
      omp_set_num_threads(threads);
      throw;
    }
    omp_set_num_threads(threads);
  }

  std::unique_ptr<faiss::IndexHNSWFlat> m_graph;
};

} // namespace CGAL_bof

#endif // CGAL_BOF_INDEX_HNSW_SEARCH_H
