// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_BAG_OF_FEATURES_CURVE_QUANTIZER_H
#define CGAL_BOF_BAG_OF_FEATURES_CURVE_QUANTIZER_H

/// \file Curve_quantizer.h
/// The quantiser of a bag of closed curves chosen at run time: any model of the concept
/// `CurveQuantizer`, the stage that turns the curves of one model into its fixed-length
/// histogram, after the curves have been embedded and before the tf-idf weights, the scaling and
/// the fusion of `Bof_encoder`.
///
/// What a quantiser sees of a curve: its *word-space coordinates* (one row per curve,
/// `Keyshape_vocabulary::features()`: the tangent vector at the mean shape projected on the
/// `pca_dimension` principal axes of the training curves, then the size and level coordinates
/// when their weights are non-zero; unitless, the shape part of the training rows has RMS norm
/// `shape_spread`) and its level (1 … L, L = 25 by default, 1 at the centre of the shape). The
/// concept:
///
/// \code
/// // Learns from the rows of every curve of the training set (all models at once).
/// void train(const Curve_coordinates& training, const std::vector<int>& levels, const Quantizer_training& how);
/// // The length of the histogram, fixed once trained.
/// std::size_t dimension() const;
/// // The histogram of one model's curves (any number of rows ≥ 1): dimension() finite values.
/// Eigen::VectorXd histogram(const Curve_coordinates& curves, const std::vector<int>& levels) const;
/// // The trained state, in a form of the model's choosing; read() of what write() wrote
/// // restores an equal quantiser, and throws (any std::exception) on bad data.
/// void write(std::ostream& out) const;
/// void read(std::istream& in);
/// \endcode
///
/// The model must be copyable; `histogram()` is called from several threads at once. The index
/// compares histograms with the L1 distance (`Vector_metric::L1`), so a quantiser whose
/// histograms are meant for another metric should make L1 meaningful on them. `Keyshape_quantizer`
/// is the library's model of the K-means words and the soft or hard votes per level band that
/// `bof` and `bof-paper` use (`Bof_stages::quantizer` empty means exactly this, computed inside
/// the vocabulary). The library's other models: `Vlad_quantizer` and `Fisher_vector_quantizer`
/// (first- and second-order statistics of the coordinates instead of counts, `enc=vlad|fisher`
/// of `Bof_configuration`) and `Stacked_curve_quantizer` (several quantisers side by side,
/// `enc=words+fisher`). A user's quantiser is wrapped in a `Curve_quantizer` and given to
/// `Bof_stages`.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Bag_of_features/compute_bag_of_features.h>
#include <CGAL_bof/Vocabulary/Keyshape_vocabulary.h>

#include <Eigen/Core>

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofBagOfFeatures
/// Word-space coordinates of curves, one row each (see the file documentation).
typedef Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Curve_coordinates;

/// \ingroup PkgCGAL_bofBagOfFeatures
/// What `CurveQuantizer::train()` is told by the method it is part of (a model uses what it needs).
struct Quantizer_training
{
  /// The seed of every random choice.
  unsigned seed = 0;
  /// Threads (0: all cores); a model's result should not depend on it.
  std::size_t number_of_threads = 0;
  /// The number of words of the method's configuration (`k`).
  int number_of_words = 32;
  /// The k-means restarts of the configuration (`restarts`).
  int number_of_restarts = 10;
  /// The k-means iterations per restart.
  int number_of_iterations = 100;
  /// The histogram options of the configuration (soft votes, level bands, normalisation).
  Bag_of_features_options histogram;
  /// The model of each training row (its position in the training set, the rows of a model
  /// contiguous), when the method knows it; empty otherwise. `Stacked_curve_quantizer` balances
  /// its parts by the distances between the training models' vectors.
  std::vector<std::size_t> models;
};

/// \ingroup PkgCGAL_bofBagOfFeatures
/// The library's quantiser: K words by k-means(++) on the training rows (`number_of_restarts`
/// restarts, the lowest inertia kept), the soft-vote bandwidth the median distance of a training
/// row to its word, and the histogram of `bag_of_features_from_features()` (soft or hard votes,
/// per level band, raw or L1-normalised). Given to `Bof_stages`, it reproduces the library's
/// `bof` / `bof-paper` vectors bit for bit.
///
/// \cgalModels `CurveQuantizer`
class Keyshape_quantizer
{
public:
  /// Trains the words (see the class documentation).
  /// \throws Invalid_input for fewer rows than words or a non-finite coordinate
  CGAL_BOF_INLINE void train(const Curve_coordinates& training, const std::vector<int>& levels, const Quantizer_training& how);
  /// K × number of level bands.
  std::size_t dimension() const { return m_words.size() * m_histogram.number_of_level_bands; }
  /// The histogram of a model's curves.
  CGAL_BOF_INLINE Eigen::VectorXd histogram(const Curve_coordinates& curves, const std::vector<int>& levels) const;
  /// Writes the words, the bandwidth and the histogram options (binary, little-endian doubles).
  CGAL_BOF_INLINE void write(std::ostream& out) const;
  /// Reads what `write()` wrote.
  /// \throws Invalid_input on truncated or inconsistent data
  CGAL_BOF_INLINE void read(std::istream& in);

  /// The words (K × dimension of the coordinates) and the soft-vote bandwidth, as a vocabulary
  /// without embedding.
  const Keyshape_vocabulary& words() const { return m_words; }
  /// The histogram options (those of `how` at training, or read).
  const Bag_of_features_options& histogram_options() const { return m_histogram; }
  /// A copy with the same words and `bands` level bands (`Level_pyramid_quantizer`).
  Keyshape_quantizer with_level_bands(std::size_t bands) const
  {
    Keyshape_quantizer q = *this;
    q.m_histogram.number_of_level_bands = bands;
    return q;
  }

private:
  Keyshape_vocabulary m_words;
  Bag_of_features_options m_histogram;
};

/// \ingroup PkgCGAL_bofBagOfFeatures
/// A type-erased `CurveQuantizer` (see the file documentation); empty when default-constructed.
/// Copies share the held quantiser, which is immutable: `trained()` and `read()` return new ones.
class Curve_quantizer
{
public:
  /// An empty quantiser (`operator bool()` is false: the owner uses its default).
  Curve_quantizer() = default;

  /// Wraps a copy of `quantizer`, a model of `CurveQuantizer` (trained or not).
  template <class Quantizer, class = std::enable_if_t<!std::is_same<std::decay_t<Quantizer>, Curve_quantizer>::value>>
  explicit Curve_quantizer(Quantizer quantizer)
    : m_quantizer(std::make_shared<const Model<Quantizer>>(std::move(quantizer)))
  {}

  /// Whether a quantiser is held.
  explicit operator bool() const { return m_quantizer != nullptr; }

  /// A copy of the held quantiser, trained.
  Curve_quantizer trained(const Curve_coordinates& training, const std::vector<int>& levels, const Quantizer_training& how) const
  {
    Curve_quantizer q;
    q.m_quantizer = m_quantizer->trained(training, levels, how);
    return q;
  }
  /// A copy of the held quantiser with the state read from `in` (what `write()` wrote).
  Curve_quantizer read(std::istream& in) const
  {
    Curve_quantizer q;
    q.m_quantizer = m_quantizer->read(in);
    return q;
  }
  /// See `CurveQuantizer`.
  std::size_t dimension() const { return m_quantizer->dimension(); }
  /// See `CurveQuantizer`.
  Eigen::VectorXd histogram(const Curve_coordinates& curves, const std::vector<int>& levels) const
  {
    return m_quantizer->histogram(curves, levels);
  }
  /// See `CurveQuantizer`.
  void write(std::ostream& out) const { m_quantizer->write(out); }

private:
  struct Concept
  {
    virtual ~Concept() = default;
    virtual std::shared_ptr<const Concept> trained(const Curve_coordinates&, const std::vector<int>&, const Quantizer_training&) const = 0;
    virtual std::shared_ptr<const Concept> read(std::istream&) const = 0;
    virtual std::size_t dimension() const = 0;
    virtual Eigen::VectorXd histogram(const Curve_coordinates&, const std::vector<int>&) const = 0;
    virtual void write(std::ostream&) const = 0;
  };
  template <class Quantizer>
  struct Model : Concept
  {
    explicit Model(Quantizer q) : quantizer(std::move(q)) {}
    std::shared_ptr<const Concept> trained(const Curve_coordinates& x, const std::vector<int>& levels,
                                           const Quantizer_training& how) const override
    {
      auto m = std::make_shared<Model>(quantizer);
      m->quantizer.train(x, levels, how);
      return m;
    }
    std::shared_ptr<const Concept> read(std::istream& in) const override
    {
      auto m = std::make_shared<Model>(quantizer);
      m->quantizer.read(in);
      return m;
    }
    std::size_t dimension() const override { return quantizer.dimension(); }
    Eigen::VectorXd histogram(const Curve_coordinates& x, const std::vector<int>& levels) const override
    {
      return quantizer.histogram(x, levels);
    }
    void write(std::ostream& out) const override { quantizer.write(out); }
    Quantizer quantizer;
  };
  std::shared_ptr<const Concept> m_quantizer;
};

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Bag_of_features/internal/Curve_quantizer_impl.h>
#endif

#endif // CGAL_BOF_BAG_OF_FEATURES_CURVE_QUANTIZER_H
