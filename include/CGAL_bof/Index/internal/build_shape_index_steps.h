// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The steps of build_shape_index() (Index/build_shape_index.h) and the bytes its processes
// exchange. A message is: the number of items, the items — each the source position, ok, read
// from the cache, then if ok the description (step 1, internal/description_io.h with key 0) or
// one float vector per method (step 3), else the reason — then the number of warnings and the
// warnings. The trained states are: ok, then per method its name and `write()`'s bytes, or the
// reason training failed.
#ifndef CGAL_BOF_INDEX_INTERNAL_BUILD_SHAPE_INDEX_STEPS_H
#define CGAL_BOF_INDEX_INTERNAL_BUILD_SHAPE_INDEX_STEPS_H

#include <CGAL_bof/Index/Description_cache.h>
#include <CGAL_bof/Index/Method_registry.h>
#include <CGAL_bof/Index/Shape_index.h>
#include <CGAL_bof/Index/describe_shape.h>
#include <CGAL_bof/Index/internal/description_io.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/binary_io.h>
#include <CGAL_bof/internal/parallel_for.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_bof {
namespace internal {
namespace build_index {

// The outcome of one source at one step.
struct Item
{
  std::size_t source = 0;
  bool ok = false;
  bool from_cache = false;
  std::string reason;
  std::unique_ptr<Shape_description> description; // step 1 (a pointer: step 3's many items stay small)
  std::vector<std::vector<float>> vectors; // step 3 (and the sample's, after training), per method
};

// `count` positions of [0, n) drawn with `seed` (partial Fisher–Yates with mt19937_64, whose
// output is fixed by the standard), sorted; all of them if count is 0 or at least n.
inline std::vector<std::size_t> training_sample(std::size_t n, std::size_t count, unsigned seed)
{
  std::vector<std::size_t> p(n);
  for(std::size_t i = 0; i < n; ++i) p[i] = i;
  if(count == 0 || count >= n) return p;
  std::mt19937_64 rng(seed);
  for(std::size_t i = 0; i < count; ++i)
  {
    const std::size_t j = i + static_cast<std::size_t>(rng() % std::uint64_t(n - i));
    std::swap(p[i], p[j]);
  }
  p.resize(count);
  std::sort(p.begin(), p.end());
  return p;
}

// An item: source, ok, read from the cache, then its description (step 1) or its vectors (step 3)
// if ok, else the reason.
inline void put_item(Byte_writer& w, const Item& it)
{
  w.put(std::uint64_t(it.source));
  w.put(std::uint8_t(it.ok));
  w.put(std::uint8_t(it.from_cache));
  if(!it.ok)
    w.put_string(it.reason);
  else if(it.description)
    put_description(w, *it.description, 0);
  else
    for(const auto& v : it.vectors) w.put_vector(v);
}

[[noreturn]] inline void bad_message(const std::string& why)
{
  throw Invalid_input("index", "a message between the processes is damaged (" + why + ")");
}

// Rank 0's own items and every rank's message decoded (each message released once read), sorted
// by source position; adds the warnings and cache reads to the report.
template <class Report>
std::vector<Item> collect(std::vector<Item>&& local, std::vector<std::string>& all, std::size_t methods, bool descriptions, Report& rep)
{
  std::vector<Item> out = std::move(local);
  for(const Item& it : out) rep.cache_reads += it.from_cache ? 1 : 0;
  for(std::string& bytes : all)
  {
    Byte_reader r(bytes.data(), bytes.size());
    std::uint64_t n = 0;
    if(!r.get(n) || n > bytes.size()) bad_message("item count");
    for(std::uint64_t k = 0; k < n; ++k)
    {
      Item it;
      std::uint64_t source = 0;
      std::uint8_t ok = 0, cached = 0;
      if(!r.get(source) || !r.get(ok) || !r.get(cached)) bad_message("item header");
      it.source = static_cast<std::size_t>(source);
      it.ok = ok != 0;
      it.from_cache = cached != 0;
      if(it.from_cache) ++rep.cache_reads;
      std::string why;
      if(!it.ok)
      {
        if(!r.get_string(it.reason)) bad_message("reason");
      }
      else if(descriptions)
      {
        it.description = std::make_unique<Shape_description>();
        if(!get_description(r, 0, *it.description, why)) bad_message(why);
      }
      else
      {
        it.vectors.resize(methods);
        for(auto& v : it.vectors)
          if(!r.get_vector(v)) bad_message("vector");
      }
      out.push_back(std::move(it));
    }
    std::uint64_t w = 0;
    if(!r.get(w) || w > bytes.size()) bad_message("warning count");
    for(std::uint64_t k = 0; k < w; ++k)
    {
      std::string s;
      if(!r.get_string(s)) bad_message("warning");
      rep.warnings.push_back(std::move(s));
    }
    std::string().swap(bytes);
  }
  std::sort(out.begin(), out.end(), [](const Item& a, const Item& b) { return a.source < b.source; });
  return out;
}

inline void check_states(const std::string& states)
{
  if(states.empty() || states[0] == 1) return;
  throw Invalid_input("index", states.substr(1));
}

inline std::vector<std::shared_ptr<const Shape_encoder>> read_states(const std::string& states, const std::vector<std::string>& methods)
{
  std::vector<std::shared_ptr<const Shape_encoder>> out;
  Byte_reader r(states.data() + 1, states.size() - 1);
  for(const std::string& spec : methods)
  {
    std::string name, bytes, why;
    if(!r.get_string(name) || !r.get_string(bytes)) bad_message("trained state of " + spec);
    Byte_reader s(bytes.data(), bytes.size());
    std::shared_ptr<const Shape_encoder> e = Method_registry::instance().read(name, s, why);
    if(!e) throw Invalid_input(spec, "the trained state sent by rank 0 cannot be read: " + why);
    out.push_back(e);
  }
  return out;
}

// Describes `file` with `options` through `cache` (may be null): an entry is read if it is there
// and good (`from_cache`), else the mesh is described and stored; a damaged or stale entry and a
// failed store are passed to `warn` (the description is still returned). Throws what describing
// throws.
template <class Warn>
Shape_description describe_file_with_cache(const std::string& file, const Description_options& options, const Description_cache* cache,
                                           bool& from_cache, const Warn& warn)
{
  from_cache = false;
  std::uint64_t key = 0;
  if(cache)
  {
    key = Description_cache::key_of_file(file, std::filesystem::path(file).stem().string(), options.key());
    Shape_description d;
    std::string why;
    const Eigenbasis_cache_status status = cache->load(key, d, &why);
    if(status == Eigenbasis_cache_status::LOADED)
    {
      from_cache = true;
      return d;
    }
    if(status != Eigenbasis_cache_status::MISSING) warn(cache->path(key) + ": " + why + " (described again)");
  }
  Shape_description d = describe_shape_file(file, options);
  if(cache)
  {
    try
    {
      cache->store(key, d);
    }
    catch(const std::exception& e)
    {
      warn(std::string(e.what()) + " (the description is used, not cached)");
    }
  }
  return d;
}

// What one process does (see build_shape_index()).
template <class Options, class Source, class Report>
class Context
{
public:
  Context(const std::vector<Source>& sources, const Options& o, std::size_t rank, std::size_t ranks)
      : m_sources(sources), m_options(o), m_rank(rank), m_ranks(ranks)
  {
    if(!o.cache.empty()) m_cache = std::make_unique<Description_cache>(o.cache);
  }

  // Step 1: this rank's share of `positions` described: rank 0 keeps them in `local`, the
  // others return them as their message.
  std::string describe_share(const std::vector<std::size_t>& positions, const std::string& stage, std::vector<Item>* local)
  {
    return run_share(positions, stage, local, [&](Item& it) { it.description = std::make_unique<Shape_description>(describe(it.source, it.from_cache)); });
  }

  // Step 2 on rank 0: trains the methods on the described sample, keeps the sample's outcome
  // (vectors or failure) and releases its descriptions; the trained states' message.
  std::string train(std::vector<Item>& sample, std::vector<std::shared_ptr<const Shape_encoder>>& encoders, Report& rep)
  {
    try
    {
      std::vector<const Shape_description*> training;
      std::vector<Item*> trained;
      for(Item& it : sample)
        if(it.ok)
        {
          it.description->name = m_sources[it.source].name;
          training.push_back(it.description.get());
          trained.push_back(&it);
        }
      rep.trained_on = training.size();
      if(training.empty()) throw Invalid_input("index", "no model of the training sample could be described");
      Training_options to;
      to.seed = m_options.seed;
      to.number_of_threads = m_options.number_of_threads;
      Byte_writer w;
      w.put(std::uint8_t(1));
      for(std::size_t m = 0; m < m_options.methods.size(); ++m)
      {
        const std::string& spec = m_options.methods[m];
        Progress progress(m_options, "training " + spec, 1);
        std::shared_ptr<const Shape_encoder> enc = Method_registry::instance().train(training, spec, to);
        if(enc->specification() != spec)
          throw Invalid_input(spec, "the method's training returned an encoder of another specification ('" + enc->specification() + "')");
        progress.step();
        const std::size_t D = enc->dimension();
        const std::vector<std::vector<float>>& tv = enc->training_vectors();
        internal::parallel_for(trained.size(), tv.size() == trained.size() ? 1 : m_options.number_of_threads, [&](std::size_t j) {
          Item& it = *trained[j];
          it.vectors.resize(m_options.methods.size());
          if(!it.ok) return;
          try
          {
            it.vectors[m] = tv.size() == trained.size() ? tv[j] : enc->encode(*it.description);
            if(it.vectors[m].size() != D) throw Invalid_input(it.description->name, spec + ": a vector of another dimension");
          }
          catch(const std::exception& e)
          {
            it.ok = false;
            it.reason = spec + ": " + e.what();
          }
        });
        internal::Byte_writer state;
        enc->write(state);
        w.put_string(enc->method());
        w.put_string(state.bytes());
        encoders.push_back(enc);
      }
      for(Item& it : sample)
      {
        it.description.reset();
        m_sample.push_back(std::move(it));
      }
      sample.clear();
      return w.bytes();
    }
    catch(const std::exception& e)
    {
      sample.clear();
      return std::string(1, '\0') + e.what();
    }
  }

  // Step 3: this rank's share of `positions` described, encoded and dropped (the vectors kept in
  // `local` on rank 0, returned as the message by the others).
  std::string encode_share(const std::vector<std::size_t>& positions, const std::vector<std::shared_ptr<const Shape_encoder>>& encoders,
                           const std::string& stage, std::vector<Item>* local)
  {
    return run_share(positions, stage, local, [&](Item& it) {
      Shape_description d = describe(it.source, it.from_cache);
      d.name = m_sources[it.source].name;
      it.vectors.resize(encoders.size());
      for(std::size_t m = 0; m < encoders.size(); ++m)
      {
        try
        {
          it.vectors[m] = encoders[m]->encode(d);
        }
        catch(const std::exception& e)
        {
          throw Invalid_input(m_sources[it.source].file, encoders[m]->specification() + ": " + e.what());
        }
        if(it.vectors[m].size() != encoders[m]->dimension())
          throw Invalid_input(m_sources[it.source].file, encoders[m]->specification() + ": a vector of another dimension");
      }
    });
  }

  // On rank 0: the sample's and the others' outcomes merged in source order.
  Shape_index assemble(std::vector<std::shared_ptr<const Shape_encoder>>& encoders, std::vector<Item>& encoded, Report& rep)
  {
    std::vector<Item*> all;
    for(Item& it : m_sample) all.push_back(&it);
    for(Item& it : encoded) all.push_back(&it);
    std::sort(all.begin(), all.end(), [](const Item* a, const Item* b) { return a->source < b->source; });
    std::vector<std::vector<float>> vectors(encoders.size());
    std::vector<std::string> names, labels;
    bool any_label = false;
    for(Item* it : all)
    {
      const Source& s = m_sources[it->source];
      if(!it->ok)
      {
        rep.failures.push_back({it->source, s.file, it->reason});
        continue;
      }
      for(std::size_t m = 0; m < encoders.size(); ++m)
      {
        vectors[m].insert(vectors[m].end(), it->vectors[m].begin(), it->vectors[m].end());
        std::vector<float>().swap(it->vectors[m]);
      }
      names.push_back(s.name);
      labels.push_back(s.label);
      any_label = any_label || !s.label.empty();
    }
    if(!any_label) labels.clear();
    rep.indexed = names.size();
    return Shape_index(encoders, std::move(vectors), std::move(names), std::move(labels), m_options.description);
  }

private:
  // Runs `fill(item)` on this rank's share of `positions` on the threads (what it throws is the
  // item's failure). With `local` (rank 0) the items are kept there as they are; otherwise each is
  // appended to the message as it is done (the message's items are in completion order: the
  // receiver sorts them), so that a rank never holds its share twice.
  template <class Fill>
  std::string run_share(const std::vector<std::size_t>& positions, const std::string& stage, std::vector<Item>* local, const Fill& fill)
  {
    const std::vector<std::size_t> share = my_share(positions);
    if(local) local->resize(share.size());
    Byte_writer head;
    head.put(std::uint64_t(local ? 0 : share.size()));
    std::string out = head.bytes();
    std::mutex mutex;
    Progress progress(m_options, stage, share.size());
    internal::parallel_for(share.size(), m_options.number_of_threads, [&](std::size_t j) {
      Item it;
      it.source = share[j];
      try
      {
        fill(it);
        it.ok = true;
      }
      catch(const std::exception& e)
      {
        it.ok = false;
        it.reason = e.what();
        it.description.reset();
        it.vectors.clear();
      }
      if(local)
        (*local)[j] = std::move(it);
      else
      {
        Byte_writer w;
        put_item(w, it);
        std::lock_guard<std::mutex> lock(mutex);
        out += w.bytes();
      }
      progress.step();
    });
    Byte_writer tail;
    const std::vector<std::string> warnings = take_warnings();
    tail.put(std::uint64_t(warnings.size()));
    for(const std::string& x : warnings) tail.put_string(x);
    return out + tail.bytes();
  }

  // Serialised progress calls.
  class Progress
  {
  public:
    Progress(const Options& o, const std::string& stage, std::size_t total) : m_o(o), m_stage(stage), m_total(total) {}
    void step()
    {
      if(!m_o.progress) return;
      std::lock_guard<std::mutex> lock(m_mutex);
      m_o.progress(m_stage, ++m_done, m_total);
    }

  private:
    const Options& m_o;
    std::string m_stage;
    std::size_t m_total, m_done = 0;
    std::mutex m_mutex;
  };

  std::vector<std::size_t> my_share(const std::vector<std::size_t>& positions) const
  {
    std::vector<std::size_t> out;
    for(std::size_t j = m_rank; j < positions.size(); j += m_ranks) out.push_back(positions[j]);
    return out;
  }

  Shape_description describe(std::size_t i, bool& from_cache)
  {
    return describe_file_with_cache(m_sources[i].file, m_options.description, m_cache.get(), from_cache,
                                    [this](const std::string& w) { warn(w); });
  }

  void warn(const std::string& s)
  {
    std::lock_guard<std::mutex> lock(m_warn_mutex);
    m_warnings.push_back(s);
  }
  std::vector<std::string> take_warnings()
  {
    std::lock_guard<std::mutex> lock(m_warn_mutex);
    std::vector<std::string> out;
    out.swap(m_warnings);
    return out;
  }

  const std::vector<Source>& m_sources;
  const Options& m_options;
  std::size_t m_rank, m_ranks;
  std::unique_ptr<Description_cache> m_cache;
  std::vector<Item> m_sample; // rank 0: the sample's outcome after training
  std::mutex m_warn_mutex;
  std::vector<std::string> m_warnings;
};

} // namespace build_index
} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_INDEX_INTERNAL_BUILD_SHAPE_INDEX_STEPS_H
