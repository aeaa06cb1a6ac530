// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INDEX_BOF_ENCODER_H
#define CGAL_BOF_INDEX_BOF_ENCODER_H

/// \file Bof_encoder.h
/// The bag of closed curves (`bof`, `bof-paper` and their `key=value` variants, see
/// `Bof_configuration`) as a trained method of an index.
///
/// Training on N descriptions computes what `compute_bof_distance_matrix()` computes on the same
/// collection, with the same seed: the keyshape vocabulary (tangent embedding at the mean shape,
/// PCA, k-means), the tf-idf weights, and for the fusion the HKS vocabulary and the two medians
/// m_c, m_h of the off-diagonal distances of the training set. The vector of a model is then
///
///     x = [ (t ⊙ h) / m_c ; (w / m_h) · g ]
///
/// with h the histogram of its curves, t the tf-idf weights (1 without tf-idf), g its HKS
/// histogram and w the fusion weight (`hks`), so that the L1 distance of two vectors is the fused
/// distance `D_c / m_c + w · D_h / m_h` of the batch method (without the fusion, x = t ⊙ h and
/// m_c = 1). The vectors of the training models are those of the batch computation (their curves
/// are not embedded a second time); a model outside the training set has its curves aligned to the
/// trained mean shape and projected on the trained PCA basis.
///
/// The alignment of a model's curves to the mean shape is that of the configuration
/// (`Bof_configuration::embedding_aligner()`), recorded in the trained state; a state written
/// before the `polish` option existed (2026-12-22) is read with the alignment it was trained
/// with, every seed candidate refined, whatever the specification's default is today.
///
/// Not representable as a vector metric, hence refused with a clear error: `dist=chi2`, and the
/// HKS scale search of the fusion (`hscale` > 1, `htol` > 0), which are pairwise distances.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Curve_distance/Curve_aligner.h>
#include <CGAL_bof/Index/Shape_encoder.h>
#include <CGAL_bof/Retrieval/bag_of_closed_curves.h>

#include <memory>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIndex
/// The stages of a bag of closed curves that a method of one's own replaces; the defaults (empty)
/// are the library's `bof` / `bof-paper`.
struct Bof_stages
{
  /// The name of the method in an index and in `Method_registry` (empty: the specification's
  /// preset, `bof` or `bof-paper`). A method with a stage of its own needs a name of its own,
  /// registered with a read function that gives `Bof_encoder::read()` the same stages (with an
  /// aligner and no name, or the name `bof` / `bof-paper`, training throws `Invalid_input`); its
  /// specification is then this name followed by the options (`name:key=value...`).
  std::string method;
  /// The curve aligner of the tangent embedding: the mean shape, every training curve and every
  /// curve encoded later are aligned with it (empty: `Elastic_closed_curve_distance` with the
  /// configuration's `rep` option, which a user's aligner makes irrelevant).
  Curve_aligner aligner;
  /// The quantiser: the word-space coordinates of a model's curves → its curve histogram, trained
  /// on those of the training curves (empty: the k-means words and votes of the configuration,
  /// i.e. `Keyshape_quantizer`). A prototype: training trains a copy, reading reads a copy; its
  /// trained state is stored in the index file (`CurveQuantizer::write()`).
  Curve_quantizer quantizer;
};

/// \ingroup PkgCGAL_bofIndex
/// The bag of closed curves, trained (see the file documentation).
class Bof_encoder : public Shape_encoder
{
public:
  /// Trains `specification` (`bof`, `bof-paper`, optionally followed by `:key=value` overrides of
  /// `Bof_configuration::apply_overrides()`) on `training`.
  /// `shared`, if given, holds the tangent embedding of the training curves across calls on the
  /// same training set (see `Bof_shared_work`): variants that align the curves alike (the same
  /// `rep` option) then embed them once.
  /// \throws Invalid_input for a bad specification, a model without curves, or an option that has
  ///         no vector form
  /// `stages` replaces stages of the method (see `Bof_stages`; a user's aligner is not shared
  /// through `shared`).
  CGAL_BOF_INLINE static std::shared_ptr<const Bof_encoder> train(const std::vector<const Shape_description*>& training,
                                                                  const std::string& specification,
                                                                  const Training_options& options,
                                                                  Bof_shared_work* shared = nullptr,
                                                                  const Bof_stages& stages = Bof_stages());
  /// Reads the trained state written by `write()`, with the stages it was trained with; returns
  /// null and says why on bad data.
  CGAL_BOF_INLINE static std::shared_ptr<const Bof_encoder> read(internal::Byte_reader& in, std::string& why,
                                                                 const Bof_stages& stages = Bof_stages());

  /// The configuration of a specification (`bof`, `bof-paper`, with overrides).
  /// \throws Invalid_input naming the specification and what is wrong
  CGAL_BOF_INLINE static Bof_configuration configuration(const std::string& specification);

  std::string method() const override { return m_method; }
  std::string specification() const override { return m_specification; }
  Vector_metric metric() const override { return Vector_metric::L1; }
  std::size_t dimension() const override
  {
    return curve_dimension() + (fused() ? m_hks.size() : 0);
  }
  bool needs_curves() const override { return true; }
  CGAL_BOF_INLINE std::vector<float> encode(const Shape_description& d) const override;
  const std::vector<std::vector<float>>& training_vectors() const override { return m_training_vectors; }
  CGAL_BOF_INLINE void write(internal::Byte_writer& out) const override;

  /// The configuration in use.
  const Bof_configuration& configuration() const { return m_configuration; }
  /// The keyshape vocabulary (without its training data; without words when a quantiser of one's
  /// own is used).
  const Keyshape_vocabulary& vocabulary() const { return m_vocabulary; }
  /// The trained quantiser: a method's own or that of `enc=` (empty with the library's words).
  const Curve_quantizer& quantizer() const { return m_quantizer; }
  /// The scale 1/m_c of the curve half and w/m_h of the HKS half (see the file documentation).
  double curve_scale() const { return m_curve_scale; }
  /// See `curve_scale()`.
  double hks_scale() const { return m_hks_scale; }

private:
  bool fused() const { return m_configuration.hks_fusion > 0; }
  std::size_t curve_dimension() const
  {
    return m_quantizer ? m_quantizer.dimension() : m_vocabulary.size() * m_configuration.histogram.number_of_level_bands;
  }
  // The vector from the curve histogram (before tf-idf) and the model's basis.
  std::vector<float> assemble(const Eigen::VectorXd& histogram, const Laplace_beltrami_eigenbasis* basis) const;

  // Sets the method's name and public specification from the library specification and the stages.
  void name(const Bof_stages& stages);

  std::string m_method, m_specification, m_library_specification; // the last: bof[-paper][:options]
  Bof_configuration m_configuration;
  Keyshape_vocabulary m_vocabulary;
  Curve_quantizer m_quantizer;
  Eigen::VectorXd m_tf_idf;
  Hks_vocabulary m_hks;
  double m_curve_scale = 1, m_hks_scale = 0;
  std::vector<std::vector<float>> m_training_vectors;
};

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Index/internal/Bof_encoder_impl.h>
#endif

#endif // CGAL_BOF_INDEX_BOF_ENCODER_H
