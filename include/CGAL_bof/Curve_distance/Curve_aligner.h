// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CURVE_DISTANCE_CURVE_ALIGNER_H
#define CGAL_BOF_CURVE_DISTANCE_CURVE_ALIGNER_H

/// \file Curve_aligner.h
/// A curve aligner chosen at run time: any model of the concept `CurveAligner`, the part of
/// `CurveDistance` that the tangent embedding of the vocabulary (`Curve_tangent_embedding`), the
/// Karcher mean and `Bof_encoder` use:
///
/// \code
/// void align_to(const Srv_matrix& target, const Srv_matrix& q, Curve_alignment& out,
///               Elastic_alignment_workspace& ws) const;
/// \endcode
///
/// which aligns the moving SRV `q` (3 × T, unit norm, on C) onto `target` and writes at least
/// `out.aligned_srv` (the aligned moving SRV, unit norm, on C: `srv_log_map()` is taken from
/// `target` to it) and `out.distance` (radians, in [0, π]). `ws` is a per-thread scratch space the
/// aligner may use or ignore. It is called from several threads at once (with different `ws`).
/// `Elastic_closed_curve_distance` is the library's model (rotation, start point,
/// reparametrisation); a user's aligner (e.g. rotation and start point only) is wrapped in a
/// `Curve_aligner` to be stored in an embedding or passed to `Bof_stages`.

#include <CGAL_bof/Curve_distance/Elastic_closed_curve_distance.h>

#include <functional>
#include <memory>
#include <utility>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofCurveDistance
/// A type-erased `CurveAligner` (see the file documentation); empty when default-constructed.
class Curve_aligner
{
public:
  /// An empty aligner (`operator bool()` is false: the owner uses its default).
  Curve_aligner() = default;

  /// Wraps a copy of `aligner`, a model of `CurveAligner`.
  template <class Aligner, class = std::enable_if_t<!std::is_same<std::decay_t<Aligner>, Curve_aligner>::value>>
  explicit Curve_aligner(Aligner aligner)
    : m_aligner(std::make_shared<const Model<Aligner>>(std::move(aligner)))
  {}

  /// Whether an aligner is held.
  explicit operator bool() const { return m_aligner != nullptr; }

  /// Aligns `q` onto `target` with the held aligner (which must exist).
  void align_to(const Srv_matrix& target, const Srv_matrix& q, Curve_alignment& out, Elastic_alignment_workspace& ws) const
  {
    m_aligner->align_to(target, q, out, ws);
  }

private:
  struct Concept
  {
    virtual ~Concept() = default;
    virtual void align_to(const Srv_matrix&, const Srv_matrix&, Curve_alignment&, Elastic_alignment_workspace&) const = 0;
  };
  template <class Aligner>
  struct Model : Concept
  {
    explicit Model(Aligner a) : aligner(std::move(a)) {}
    void align_to(const Srv_matrix& t, const Srv_matrix& q, Curve_alignment& out, Elastic_alignment_workspace& ws) const override
    {
      aligner.align_to(t, q, out, ws);
    }
    Aligner aligner;
  };
  std::shared_ptr<const Concept> m_aligner;
};

} // namespace CGAL_bof

#endif // CGAL_BOF_CURVE_DISTANCE_CURVE_ALIGNER_H
