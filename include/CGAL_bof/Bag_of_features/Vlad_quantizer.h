// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_BAG_OF_FEATURES_VLAD_QUANTIZER_H
#define CGAL_BOF_BAG_OF_FEATURES_VLAD_QUANTIZER_H

/// \file Vlad_quantizer.h
/// VLAD vectors of a model's curves (Jégou, Douze, Schmid & Pérez, "Aggregating local descriptors
/// into a compact image representation", CVPR 2010): K words c_k by k-means on the word-space
/// coordinates of the training curves; a model's vector is, for each word, the sum of the
/// residuals x − c_k of its curves whose nearest word is c_k (K × d values, d the dimension of the
/// coordinates), per level band when `number_of_level_bands` B > 1 (the bands concatenated: B K d
/// values), then the signed power `sign(v)|v|^α` (α = `power`, 0.5: Jégou et al., PAMI 2012) and
/// division by the L2 norm over the whole vector. Where the counts of `Keyshape_quantizer` say
/// *how many* curves fall near each word, VLAD says *where* they fall around it; the L2
/// normalisation removes the number of curves (a model without curves has the zero vector).
/// The index compares these vectors with L1, as every curve encoding of `Bof_encoder`: on
/// `shrec10_nonrigid` the L1 and L2 rankings of power-normalised VLAD vectors are within 0.003 FT.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Bag_of_features/Curve_quantizer.h>
#include <CGAL_bof/internal/kmeans.h>

#include <Eigen/Core>

#include <iosfwd>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofBagOfFeatures
/// VLAD vectors of the curves (see the file documentation).
///
/// \cgalModels `CurveQuantizer`
class Vlad_quantizer
{
public:
  /// K words (`number_of_words`, default 16), B level bands (default 1), power α (default 0.5).
  /// \throws Invalid_input for K or B below 1 or α outside (0, 1]
  CGAL_BOF_INLINE explicit Vlad_quantizer(int number_of_words = 16, std::size_t number_of_level_bands = 1, double power = 0.5);
  /// k-means on the training rows (the restarts, iterations, seed and threads of `how`; the number
  /// of levels of `how.histogram` maps levels to bands).
  /// \throws Invalid_input for fewer rows than words or a level per row missing
  CGAL_BOF_INLINE void train(const Curve_coordinates& training, const std::vector<int>& levels, const Quantizer_training& how);
  /// B × K × d.
  std::size_t dimension() const { return m_bands.number_of_level_bands * std::size_t(m_words.size()); }
  /// The VLAD vector of a model's curves.
  CGAL_BOF_INLINE Eigen::VectorXd histogram(const Curve_coordinates& curves, const std::vector<int>& levels) const;
  /// Writes the options and the words.
  CGAL_BOF_INLINE void write(std::ostream& out) const;
  /// Reads what `write()` wrote.
  /// \throws Invalid_input on truncated or inconsistent data
  CGAL_BOF_INLINE void read(std::istream& in);
  /// The words (K × d; empty before training).
  const internal::Row_matrix& words() const { return m_words; }

private:
  int m_number_of_words;
  double m_power;
  Bag_of_features_options m_bands;
  internal::Row_matrix m_words;
};

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Bag_of_features/internal/Vlad_quantizer_impl.h>
#endif

#endif // CGAL_BOF_BAG_OF_FEATURES_VLAD_QUANTIZER_H
