// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INDEX_SHAPE_ENCODER_H
#define CGAL_BOF_INDEX_SHAPE_ENCODER_H

/// \file Shape_encoder.h
/// A retrieval method once trained (DESIGN §7, "train" and "encode"): an immutable object that
/// turns the description of any model, seen in training or not, into one fixed-length vector of
/// floats, such that the method's distance between two models is a standard metric on their
/// vectors (`Vector_metric`: L1 for the histograms, L2 for ShapeDNA).
///
/// The interface is abstract so that an index (`Shape_index`) holds methods chosen at run time
/// and read back from a file; the methods of the library (`Bof_encoder`, `Hks_bof_encoder`,
/// `Shapedna_encoder`) and those of a user are registered by name in a `Method_registry`.

#include <CGAL_bof/Index/Shape_description.h>
#include <CGAL_bof/internal/binary_io.h>

#include <cmath>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIndex
/// The metric on the vectors of a method.
enum class Vector_metric
{
  L1, ///< sum of absolute differences (the histograms)
  L2  ///< Euclidean distance (ShapeDNA)
};

/// \ingroup PkgCGAL_bofIndex
/// The distance of two vectors of the same length under `metric`, summed in double precision in
/// index order (the result does not depend on the number of threads of a search).
inline double vector_distance(const float* a, const float* b, std::size_t n, Vector_metric metric)
{
  double s = 0;
  if(metric == Vector_metric::L1)
  {
    for(std::size_t i = 0; i < n; ++i) s += std::abs(double(a[i]) - double(b[i]));
    return s;
  }
  for(std::size_t i = 0; i < n; ++i)
  {
    const double d = double(a[i]) - double(b[i]);
    s += d * d;
  }
  return std::sqrt(s);
}

/// \ingroup PkgCGAL_bofIndex
/// What training a method may use besides the descriptions.
struct Training_options
{
  /// Every random choice (vocabularies, samples).
  unsigned seed = 0;
  /// Threads (0: all cores); the trained state does not depend on it.
  std::size_t number_of_threads = 0;
  /// (done, total) from time to time during the longest step, if set.
  std::function<void(std::size_t, std::size_t)> progress;
};

/// \ingroup PkgCGAL_bofIndex
/// A trained retrieval method (see the file documentation).
class Shape_encoder
{
public:
  virtual ~Shape_encoder() = default;
  /// The registered name of the method (`bof`, `hks-bof`, ...), the key of `Method_registry`.
  virtual std::string method() const = 0;
  /// The options the method was trained with, in the form `method:key=value:...` accepted by
  /// `Method_registry::train()` (the name alone for the defaults).
  virtual std::string specification() const = 0;
  /// The metric on the vectors.
  virtual Vector_metric metric() const = 0;
  /// The length of the vectors.
  virtual std::size_t dimension() const = 0;
  /// Whether `encode()` needs the curves of the description (not only its eigenbasis).
  virtual bool needs_curves() const = 0;
  /// The vector of a model.
  /// \throws Invalid_input naming the model if its description cannot be encoded (e.g. no curve)
  virtual std::vector<float> encode(const Shape_description& d) const = 0;
  /// The vectors of the training models, in training order, when the method computed them while
  /// training (bit-identical to what the batch evaluation of the same method computes); empty
  /// otherwise (they are then `encode()`d).
  virtual const std::vector<std::vector<float>>& training_vectors() const { return m_no_vectors; }
  /// Writes the trained state (read back by the `read` function of the method's registry entry).
  virtual void write(internal::Byte_writer& out) const = 0;

private:
  std::vector<std::vector<float>> m_no_vectors;
};

} // namespace CGAL_bof

#endif // CGAL_BOF_INDEX_SHAPE_ENCODER_H
