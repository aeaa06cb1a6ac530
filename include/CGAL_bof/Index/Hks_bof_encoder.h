// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INDEX_HKS_BOF_ENCODER_H
#define CGAL_BOF_INDEX_HKS_BOF_ENCODER_H

/// \file Hks_bof_encoder.h
/// The bag of heat kernel signatures (`hks-bof`, `Baselines/hks_bag_of_features.h`) as a
/// trained method of an index: training builds the HKS vocabulary (the common times from the
/// medians of λ2 and λmax over the training set, the words by k-means) exactly as
/// `build_hks_vocabulary()` does with the same seed; the vector of a model is its histogram
/// (64 floats, sum 1), compared with L1. The time-scale search (`hscale`, `htol`) is a pairwise
/// distance with no vector form and is refused.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Baselines/hks_bag_of_features.h>
#include <CGAL_bof/Index/Shape_encoder.h>

#include <memory>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIndex
/// The bag of heat kernel signatures, trained (see the file documentation).
class Hks_bof_encoder : public Shape_encoder
{
public:
  /// Trains `hks-bof` on `training`.
  /// \throws Invalid_input for another specification or a model without eigenbasis
  CGAL_BOF_INLINE static std::shared_ptr<const Hks_bof_encoder> train(const std::vector<const Shape_description*>& training,
                                                                      const std::string& specification,
                                                                      const Training_options& options);
  /// Reads the trained state written by `write()`; returns null and says why on bad data.
  CGAL_BOF_INLINE static std::shared_ptr<const Hks_bof_encoder> read(internal::Byte_reader& in, std::string& why);

  std::string method() const override { return "hks-bof"; }
  std::string specification() const override { return "hks-bof"; }
  Vector_metric metric() const override { return Vector_metric::L1; }
  std::size_t dimension() const override { return m_vocabulary.size(); }
  bool needs_curves() const override { return false; }
  CGAL_BOF_INLINE std::vector<float> encode(const Shape_description& d) const override;
  CGAL_BOF_INLINE void write(internal::Byte_writer& out) const override;

  /// The vocabulary.
  const Hks_vocabulary& vocabulary() const { return m_vocabulary; }

private:
  Hks_vocabulary m_vocabulary;
};

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Index/internal/Hks_bof_encoder_impl.h>
#endif

#endif // CGAL_BOF_INDEX_HKS_BOF_ENCODER_H
