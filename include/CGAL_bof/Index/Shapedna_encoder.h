// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INDEX_SHAPEDNA_ENCODER_H
#define CGAL_BOF_INDEX_SHAPEDNA_ENCODER_H

/// \file Shapedna_encoder.h
/// ShapeDNA (`shapedna`, `Baselines/shapedna.h`) as a method of an index: nothing to train; the
/// vector of a model is its descriptor (the first 50 area-normalised, index-reweighted
/// eigenvalues), compared with L2.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Baselines/shapedna.h>
#include <CGAL_bof/Index/Shape_encoder.h>

#include <memory>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIndex
/// ShapeDNA as a method of an index (see the file documentation).
class Shapedna_encoder : public Shape_encoder
{
public:
  /// "Trains" `shapedna` (nothing to learn; the specification is checked).
  /// \throws Invalid_input for another specification
  CGAL_BOF_INLINE static std::shared_ptr<const Shapedna_encoder> train(const std::vector<const Shape_description*>& training,
                                                                       const std::string& specification,
                                                                       const Training_options& options);
  /// Reads the (empty) trained state.
  CGAL_BOF_INLINE static std::shared_ptr<const Shapedna_encoder> read(internal::Byte_reader& in, std::string& why);

  std::string method() const override { return "shapedna"; }
  std::string specification() const override { return "shapedna"; }
  Vector_metric metric() const override { return Vector_metric::L2; }
  std::size_t dimension() const override { return 50; }
  bool needs_curves() const override { return false; }
  CGAL_BOF_INLINE std::vector<float> encode(const Shape_description& d) const override;
  void write(internal::Byte_writer&) const override {}
};

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Index/internal/Shapedna_encoder_impl.h>
#endif

#endif // CGAL_BOF_INDEX_SHAPEDNA_ENCODER_H
