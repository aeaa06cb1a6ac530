// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INDEX_BUILD_SHAPE_INDEX_H
#define CGAL_BOF_INDEX_BUILD_SHAPE_INDEX_H

/// \file build_shape_index.h
/// Builds an index of a collection of mesh files in bounded memory, on one process or on the
/// ranks of an MPI run (DESIGN §8). Where `Shape_index::build()` takes every description at once,
/// `build_shape_index()` streams:
///
/// 1. **Training sample.** At most `train_sample` models, drawn with the seed (a partial
///    Fisher–Yates shuffle of the positions, then sorted: the sample is in collection order), are
///    described (their share by each rank, each rank's share on its threads) and sent to rank 0,
///    which holds only them.
/// 2. **Training.** Rank 0 trains every method on the sample's descriptions (training does not
///    depend on the number of threads) and sends the trained states to every rank. The sample's
///    vectors are those training computed (`Shape_encoder::training_vectors()`) or else encoded on
///    rank 0; its descriptions are then released.
/// 3. **Encoding.** The other models are shared among the ranks (position modulo the number of
///    ranks); each is described, encoded by every method and dropped: a thread holds one mesh and
///    one description at a time. Rank 0 receives the vectors and assembles the index in
///    collection order.
///
/// Memory is then bounded by the sample's descriptions (about 1 MB each at 1,000 vertices and
/// k = 100) plus one description per thread plus the vectors, whatever the collection's size. The
/// index depends only on the files, their order, the options and the seed — not on the number of
/// ranks or threads: one rank and N ranks write byte-identical index files. With the whole
/// collection as sample (at most `train_sample` models) the index is the one
/// `Shape_index::build()` makes of the same descriptions.
///
/// A model that cannot be read, described or encoded is left out and named with its reason in
/// the report; the others are indexed. With `cache` set, every description read or computed goes
/// through a `Description_cache` (shared by the ranks: a common folder), so that a run that was
/// interrupted — a rank killed, a machine lost — is resumed by running it again.

#include <CGAL_bof/Index/Description_cache.h>
#include <CGAL_bof/Index/Description_options.h>
#include <CGAL_bof/Index/Shape_index.h>
#include <CGAL_bof/Index/Single_process_communicator.h>
#include <CGAL_bof/Index/describe_shape.h>
#include <CGAL_bof/internal/seconds_since.h>

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIndex
/// A model to index: its mesh file, the name the index gives it, its label (may be empty).
struct Index_source
{
  /// The mesh file (OFF, PLY, OBJ, STL).
  std::string file;
  /// The model's name in the index.
  std::string name;
  /// Its label (empty: none).
  std::string label;
};

/// \ingroup PkgCGAL_bofIndex
/// The options of `build_shape_index()`.
struct Index_build_options
{
  /// The methods, each a specification `name[:key=value...]` of `Method_registry`.
  std::vector<std::string> methods{"bof"};
  /// The most models training uses (a seeded sample, see the file documentation); 0: all.
  std::size_t train_sample = 500;
  /// The seed of the sample and of every random choice of training.
  unsigned seed = 0;
  /// Threads per process (0: all cores); the index does not depend on it.
  std::size_t number_of_threads = 0;
  /// Folder of the description cache, empty for none.
  std::string cache;
  /// How meshes are described (recorded in the index).
  Description_options description;
  /// Called as `(stage, done, total)` when one of this process's models of a stage (`describing
  /// the training sample`, `training`, `describing and encoding`) is done; calls are serialised.
  std::function<void(const std::string&, std::size_t, std::size_t)> progress;
};

/// \ingroup PkgCGAL_bofIndex
/// A model `build_shape_index()` left out.
struct Index_build_failure
{
  /// Its position among the sources.
  std::size_t source = 0;
  /// Its file.
  std::string file;
  /// Why (the reader's, the describing's or a method's message).
  std::string reason;
};

/// \ingroup PkgCGAL_bofIndex
/// What `build_shape_index()` did (complete on rank 0; on the other ranks only `ranks`).
struct Index_build_report
{
  /// Number of processes.
  std::size_t ranks = 1;
  /// Number of sources.
  std::size_t models = 0;
  /// Number of models in the index.
  std::size_t indexed = 0;
  /// Size of the drawn training sample.
  std::size_t sample = 0;
  /// How many models of the sample were described and trained on.
  std::size_t trained_on = 0;
  /// The positions of the sample among the sources, increasing.
  std::vector<std::size_t> sample_models;
  /// Descriptions read from the cache (all ranks).
  std::size_t cache_reads = 0;
  /// The models left out, in source order.
  std::vector<Index_build_failure> failures;
  /// Cache entries that were damaged or stale (described again) or could not be written.
  std::vector<std::string> warnings;
  /// Wall-clock seconds of step 1 (describing the sample) on rank 0.
  double sample_seconds = 0;
  /// Wall-clock seconds of step 2 (training) on rank 0.
  double training_seconds = 0;
  /// Wall-clock seconds of step 3 (describing and encoding the other models) on rank 0.
  double encoding_seconds = 0;
};

} // namespace CGAL_bof

#include <CGAL_bof/Index/internal/build_shape_index_steps.h>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIndex
/// Builds the index of `sources` (see the file documentation). Every process of `comm` calls it
/// with the same arguments; rank 0 returns the index, the others an empty one.
///
/// \tparam IndexCommunicator a model of `IndexCommunicator` (`Single_process_communicator.h`):
///         `Single_process_communicator` (default) or `Mpi_communicator`
/// \throws Invalid_input (on every rank) if no method is given, a method is unknown, given twice
///         or cannot be trained, or no model of the sample could be described
template <class IndexCommunicator = Single_process_communicator>
Shape_index build_shape_index(const std::vector<Index_source>& sources, const Index_build_options& options,
                              Index_build_report* report = nullptr, const IndexCommunicator& comm = IndexCommunicator())
{
  namespace bi = internal::build_index;
  using bi::Item;
  typedef std::chrono::steady_clock Clock;
  Index_build_report unused;
  Index_build_report& rep = report ? *report : unused;
  rep = Index_build_report();
  rep.ranks = comm.size();
  rep.models = sources.size();
  const bool root = comm.rank() == 0;
  if(options.methods.empty()) throw Invalid_input("index", "no method given");
  if(sources.empty()) throw Invalid_input("index", "no model to index");
  for(std::size_t m = 0; m < options.methods.size(); ++m)
    for(std::size_t j = 0; j < m; ++j)
      if(options.methods[j] == options.methods[m]) throw Invalid_input(options.methods[m], "the method is given twice");

  bi::Context<Index_build_options, Index_source, Index_build_report> ctx(sources, options, comm.rank(), comm.size());
  const std::vector<std::size_t> sample = bi::training_sample(sources.size(), options.train_sample, options.seed);
  rep.sample = sample.size();
  rep.sample_models = sample;
  std::vector<bool> in_sample(sources.size(), false);
  for(std::size_t i : sample) in_sample[i] = true;

  // 1. the training sample, described by every rank, held on rank 0
  auto t0 = Clock::now();
  std::vector<Item> sample_items;
  {
    std::vector<Item> local;
    std::string mine = ctx.describe_share(sample, "describing the training sample", root ? &local : nullptr);
    std::vector<std::string> all = comm.gather(mine);
    if(root) sample_items = bi::collect(std::move(local), all, options.methods.size(), true, rep);
  }
  rep.sample_seconds = internal::seconds_since(t0);

  // 2. training on rank 0, the trained states sent to every rank
  t0 = Clock::now();
  std::vector<std::shared_ptr<const Shape_encoder>> encoders;
  std::string states;
  if(root) states = ctx.train(sample_items, encoders, rep); // releases the sample's descriptions
  comm.broadcast(states);
  bi::check_states(states);
  if(!root) encoders = bi::read_states(states, options.methods);
  rep.training_seconds = internal::seconds_since(t0);

  // 3. the other models, described, encoded and dropped by every rank
  t0 = Clock::now();
  std::vector<std::size_t> rest;
  for(std::size_t i = 0; i < sources.size(); ++i)
    if(!in_sample[i]) rest.push_back(i);
  std::vector<Item> mine_kept;
  std::string mine = ctx.encode_share(rest, encoders, "describing and encoding", root ? &mine_kept : nullptr);
  std::vector<std::string> all = comm.gather(mine);
  if(!root) return Shape_index();
  std::vector<Item> encoded = bi::collect(std::move(mine_kept), all, options.methods.size(), false, rep);
  all.clear();
  Shape_index index = ctx.assemble(encoders, encoded, rep);
  rep.encoding_seconds = internal::seconds_since(t0);
  return index;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_INDEX_BUILD_SHAPE_INDEX_H
