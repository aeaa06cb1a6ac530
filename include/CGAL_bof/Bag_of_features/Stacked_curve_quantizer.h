// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_BAG_OF_FEATURES_STACKED_CURVE_QUANTIZER_H
#define CGAL_BOF_BAG_OF_FEATURES_STACKED_CURVE_QUANTIZER_H

/// \file Stacked_curve_quantizer.h
/// Several curve quantisers side by side: the vector of a model is the concatenation
/// `[s_1 h_1 ; s_2 h_2 ; …]` of its parts' vectors, each scaled by s_p = w_p / m_p, with w_p the
/// part's weight and m_p the median L1 distance between the part's vectors of the training models
/// (`Quantizer_training::models`; m_p = 1 when the method does not say which rows belong to which
/// model). The L1 distance of two stacked vectors is then Σ_p w_p D_p / m_p — the late fusion
/// by medians that `bof` uses for its HKS half, inside the curve encoding, so that e.g. the
/// counts of `Keyshape_quantizer` and the Fisher vectors of `Fisher_vector_quantizer`
/// (`enc=words+fisher` of `Bof_configuration`) weigh alike whatever their scales.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Bag_of_features/Curve_quantizer.h>

#include <Eigen/Core>

#include <iosfwd>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofBagOfFeatures
/// Quantisers side by side (see the file documentation).
///
/// \cgalModels `CurveQuantizer`
class Stacked_curve_quantizer
{
public:
  /// Appends a part (a prototype, trained by `train()`) with weight `weight` (> 0).
  /// \throws Invalid_input for an empty quantiser or a weight that is not positive and finite
  CGAL_BOF_INLINE Stacked_curve_quantizer& add(const Curve_quantizer& part, double weight = 1);
  /// Trains every part on all the rows, then sets the scales (see the file documentation).
  /// \throws Invalid_input without parts, or what a part throws
  CGAL_BOF_INLINE void train(const Curve_coordinates& training, const std::vector<int>& levels, const Quantizer_training& how);
  /// Sets the scales of the parts as they are (trained already), without training them: what
  /// `train()` does after training the parts.
  /// \throws Invalid_input without parts, or for a model index per row missing
  CGAL_BOF_INLINE void calibrate(const Curve_coordinates& training, const std::vector<int>& levels, const Quantizer_training& how);
  /// The sum of the parts' dimensions.
  CGAL_BOF_INLINE std::size_t dimension() const;
  /// The concatenated, scaled vectors of the parts.
  CGAL_BOF_INLINE Eigen::VectorXd histogram(const Curve_coordinates& curves, const std::vector<int>& levels) const;
  /// Writes the number of parts, then each part's weight, scale and state.
  CGAL_BOF_INLINE void write(std::ostream& out) const;
  /// Reads what `write()` wrote into copies of the parts added (the same number, in the same
  /// order).
  /// \throws Invalid_input on truncated or inconsistent data
  CGAL_BOF_INLINE void read(std::istream& in);

  /// The number of parts.
  std::size_t size() const { return m_parts.size(); }
  /// Part `p` (trained after `train()` or `read()`).
  const Curve_quantizer& part(std::size_t p) const { return m_parts[p].quantizer; }
  /// The scale s_p = w_p / m_p of part `p` (its weight before training).
  double scale(std::size_t p) const { return m_parts[p].scale; }

private:
  struct Part
  {
    Curve_quantizer quantizer;
    double weight = 1, scale = 1;
  };
  std::vector<Part> m_parts;
};

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Bag_of_features/internal/Stacked_curve_quantizer_impl.h>
#endif

#endif // CGAL_BOF_BAG_OF_FEATURES_STACKED_CURVE_QUANTIZER_H
