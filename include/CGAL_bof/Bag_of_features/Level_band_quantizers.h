// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_BAG_OF_FEATURES_LEVEL_BAND_QUANTIZERS_H
#define CGAL_BOF_BAG_OF_FEATURES_LEVEL_BAND_QUANTIZERS_H

/// \file Level_band_quantizers.h
/// Four quantisers that use a curve's *level* — its position along the mapping function, 1 … L
/// (L = `Bag_of_features_options::number_of_levels`, 25), 1 at the centre of the shape — other
/// than through the fixed level bands of `Keyshape_quantizer` (a curve of level ℓ votes in band
/// b = ⌊(ℓ − 1) B / L⌋ only):
///
/// - `Level_pyramid_quantizer`: one vocabulary, the words' histograms at several band resolutions
///   (1, 5 and 25 bands by default) side by side, each scaled by its median training distance —
///   the spatial pyramid of Lazebnik, Schmid & Ponce (CVPR 2006) over the levels instead of the
///   image plane (`enc=pyramid` of `Bof_configuration`);
/// - `Per_level_band_quantizer`: a vocabulary per band of levels, each trained on the curves of
///   its band only, so that the words of the extremities are not those of the centre
///   (`enc=bandwords`);
/// - `Level_spread_quantizer`: the vote of a curve of level ℓ spread over the bands by a Gaussian
///   of σ levels around ℓ instead of falling in one band — a soft position along the mapping
///   function (`lsigma` of `Bof_configuration`);
/// - `Level_pair_quantizer`: pairs of curves of neighbouring levels — the co-occurrences of the
///   words of level ℓ with those of level ℓ + 1 (a bag of word bigrams along the mapping function,
///   which says which shape follows which from the centre outwards; `enc=pairs`, `words+pairs`).
///
/// They were candidates of the curve-encoding study (README, "What the curves carry"); none was
/// made the default (the words with pairs gain less than 0.01 FT fused, the others nothing).

#include <CGAL_bof/config.h>
#include <CGAL_bof/Bag_of_features/Curve_quantizer.h>
#include <CGAL_bof/Bag_of_features/Stacked_curve_quantizer.h>

#include <Eigen/Core>

#include <iosfwd>
#include <utility>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofBagOfFeatures
/// The words' histograms at several level-band resolutions (see the file documentation). The
/// vocabulary is that of `Keyshape_quantizer` trained once with the options of `how`; the
/// histogram at resolution B_r uses those words with B_r bands (the soft or hard votes and the
/// normalisation of `how.histogram`) and is scaled as a part of `Stacked_curve_quantizer` (weight
/// 1 divided by its median training distance), so that each resolution weighs alike.
///
/// \cgalModels `CurveQuantizer`
class Level_pyramid_quantizer
{
public:
  /// The band counts of the resolutions (default 1, 5, 25).
  /// \throws Invalid_input for no resolution or a band count of 0
  CGAL_BOF_INLINE explicit Level_pyramid_quantizer(std::vector<std::size_t> band_counts = {1, 5, 25});
  /// Trains the words once, then sets the scales of the resolutions.
  /// \throws Invalid_input as `Keyshape_quantizer::train()`
  CGAL_BOF_INLINE void train(const Curve_coordinates& training, const std::vector<int>& levels, const Quantizer_training& how);
  /// K × (B_1 + B_2 + …).
  std::size_t dimension() const { return m_stack.dimension(); }
  /// The scaled histograms, coarsest resolution first.
  Eigen::VectorXd histogram(const Curve_coordinates& curves, const std::vector<int>& levels) const
  {
    return m_stack.histogram(curves, levels);
  }
  /// Writes the resolutions' words, options and scales.
  CGAL_BOF_INLINE void write(std::ostream& out) const;
  /// Reads what `write()` wrote.
  /// \throws Invalid_input on truncated or inconsistent data (e.g. other band counts)
  CGAL_BOF_INLINE void read(std::istream& in);
  /// The band counts of the resolutions.
  const std::vector<std::size_t>& band_counts() const { return m_band_counts; }

private:
  std::vector<std::size_t> m_band_counts;
  Stacked_curve_quantizer m_stack;
};

/// \ingroup PkgCGAL_bofBagOfFeatures
/// A vocabulary per band of levels (see the file documentation): the levels 1 … L are cut into V
/// bands as the histograms cut them (band v holds the levels ℓ with ⌊(ℓ − 1) V / L⌋ = v); band v
/// has its own copy of the prototype quantiser, trained on the training curves of that band only,
/// with their levels renumbered from 1 inside the band (L_v levels) and min(L_v, max(1, B / V))
/// level bands of its own (B the bands of `how.histogram`), so that V = 1 is the prototype itself. A model's
/// vector is the parts' vectors side by side, the zero vector for a band where it has no curve.
///
/// \cgalModels `CurveQuantizer`
class Per_level_band_quantizer
{
public:
  /// V bands (`number_of_bands`) of the prototype `part`, each with `number_of_words` words (0:
  /// the method's `Quantizer_training::number_of_words`).
  /// \throws Invalid_input for an empty prototype, V = 0 or a negative number of words
  CGAL_BOF_INLINE Per_level_band_quantizer(const Curve_quantizer& part, std::size_t number_of_bands, int number_of_words = 0);
  /// Trains a copy of the prototype per band.
  /// \throws Invalid_input for more bands than levels, or what a part throws (the band named)
  CGAL_BOF_INLINE void train(const Curve_coordinates& training, const std::vector<int>& levels, const Quantizer_training& how);
  /// The sum of the parts' dimensions.
  CGAL_BOF_INLINE std::size_t dimension() const;
  /// The parts' vectors side by side.
  CGAL_BOF_INLINE Eigen::VectorXd histogram(const Curve_coordinates& curves, const std::vector<int>& levels) const;
  /// Writes V, L and each part's state.
  CGAL_BOF_INLINE void write(std::ostream& out) const;
  /// Reads what `write()` wrote (the same V).
  /// \throws Invalid_input on truncated or inconsistent data
  CGAL_BOF_INLINE void read(std::istream& in);

private:
  // The first and last level (1-based) of band v of L levels.
  std::pair<int, int> level_range(std::size_t v, std::size_t levels) const;

  Curve_quantizer m_prototype;
  std::size_t m_bands;
  int m_number_of_words;
  std::size_t m_levels = 25;
  std::vector<Curve_quantizer> m_parts;
};

/// \ingroup PkgCGAL_bofBagOfFeatures
/// The votes of a banded quantiser spread along the levels (see the file documentation). The
/// inner quantiser's vector must be B blocks of equal length, block b the votes of the curves of
/// band b (as `Keyshape_quantizer`'s, B the bands of `how.histogram`); block b' of the result is
/// Σ_b w(b, b') h_b with w(b, b') ∝ exp(−(c_b − c_b')² / 2σ²), c_b = (b + ½) L / B the centre of band b
/// in levels and σ in levels, each row w(b, ·) summing to 1 — so every curve still casts one vote
/// in all, and σ → 0 is the inner quantiser.
///
/// \cgalModels `CurveQuantizer`
class Level_spread_quantizer
{
public:
  /// Spreads the votes of `inner` by a Gaussian of `sigma` levels (> 0).
  /// \throws Invalid_input for an empty quantiser or σ not positive and finite
  CGAL_BOF_INLINE Level_spread_quantizer(const Curve_quantizer& inner, double sigma);
  /// Trains the inner quantiser and builds the weights.
  /// \throws Invalid_input when the inner dimension is not a multiple of B, or what it throws
  CGAL_BOF_INLINE void train(const Curve_coordinates& training, const std::vector<int>& levels, const Quantizer_training& how);
  /// The inner quantiser's dimension.
  std::size_t dimension() const { return m_inner.dimension(); }
  /// The spread vector.
  CGAL_BOF_INLINE Eigen::VectorXd histogram(const Curve_coordinates& curves, const std::vector<int>& levels) const;
  /// Writes σ, B, L and the inner state.
  CGAL_BOF_INLINE void write(std::ostream& out) const;
  /// Reads what `write()` wrote (with the same σ).
  /// \throws Invalid_input on truncated or inconsistent data, or another σ
  CGAL_BOF_INLINE void read(std::istream& in);
  /// The weights w (B × B, rows summing to 1; empty before training).
  const Eigen::MatrixXd& weights() const { return m_weights; }

private:
  void build_weights(std::size_t bands, std::size_t levels);

  Curve_quantizer m_inner;
  double m_sigma;
  std::size_t m_levels = 0;
  Eigen::MatrixXd m_weights;
};

/// \ingroup PkgCGAL_bofBagOfFeatures
/// Co-occurrences of the words of neighbouring levels (see the file documentation). K words by
/// the k-means of `Keyshape_quantizer` (`number_of_words`, or the method's); for a model, v_ℓ is the
/// sum of the votes (soft or hard, as `how.histogram` says) of its curves of level ℓ, and its
/// vector is Σ_ℓ v_ℓ v_{ℓ+1}ᵀ (K × K, row: the word of the inner level, column: that of the outer
/// one, flattened row by row), per band of the inner level when B > 1 (B K² values): with hard
/// votes, entry (a, b) counts the pairs of a curve of word a and a curve of word b one level
/// further out. Raw counts, like the words' histogram of `bof` (divided by the number of pairs
/// Σ_ℓ n_ℓ n_{ℓ+1} when `how.histogram` is L1-normalised, as `bof-paper`'s); stacked with it by medians
/// (`Stacked_curve_quantizer`, `enc=words+pairs`). Every pair of curves of neighbouring levels of
/// a model counts, not only those that touch (a quantiser sees the curves' coordinates and levels,
/// not where they lie on the mesh).
///
/// \cgalModels `CurveQuantizer`
class Level_pair_quantizer
{
public:
  /// K = `number_of_words` (0: `Quantizer_training::number_of_words`), B = `number_of_level_bands`.
  /// \throws Invalid_input for B = 0 or a negative number of words
  CGAL_BOF_INLINE explicit Level_pair_quantizer(int number_of_words = 0, std::size_t number_of_level_bands = 1);
  /// Trains the words.
  /// \throws Invalid_input as `Keyshape_quantizer::train()`
  CGAL_BOF_INLINE void train(const Curve_coordinates& training, const std::vector<int>& levels, const Quantizer_training& how);
  /// B × K².
  std::size_t dimension() const { return m_bands * m_words.words().size() * m_words.words().size(); }
  /// The co-occurrence vector of a model's curves.
  CGAL_BOF_INLINE Eigen::VectorXd histogram(const Curve_coordinates& curves, const std::vector<int>& levels) const;
  /// Writes B and the words' state.
  CGAL_BOF_INLINE void write(std::ostream& out) const;
  /// Reads what `write()` wrote.
  /// \throws Invalid_input on truncated or inconsistent data
  CGAL_BOF_INLINE void read(std::istream& in);
  /// The words (trained or read).
  const Keyshape_quantizer& words() const { return m_words; }

private:
  int m_number_of_words;
  std::size_t m_bands;
  Keyshape_quantizer m_words;
};

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Bag_of_features/internal/Level_band_quantizers_impl.h>
#endif

#endif // CGAL_BOF_BAG_OF_FEATURES_LEVEL_BAND_QUANTIZERS_H
