// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_BASELINES_SHAPEDNA_H
#define CGAL_BOF_BASELINES_SHAPEDNA_H

/// \file shapedna.h
/// ShapeDNA (Reuter, Wolter, Peinecke, CAD 2006): the beginning of the Laplace–Beltrami spectrum
/// as a global, isometry-invariant shape descriptor, compared with the Euclidean distance.
///
/// Descriptor: `(w_2 λ_2, …, w_{m+1} λ_{m+1})` — the first eigenvalue (0) is skipped — with m =
/// `number_of_eigenvalues` (default 50). Normalisation (`eigenvalue_normalization`):
/// `AREA` (default) makes the eigenvalues those of the mesh scaled to unit area (λ·A), so the
/// descriptor is scale invariant; `FIRST_NONZERO` divides by λ_2; `NONE` keeps them as computed.
/// Reweighting (`eigenvalue_reweighting`, default `true`, Reuter's "reweighted" variant):
/// λ_i is divided by its index i in the spectrum (λ_2/2, …, λ_{m+1}/(m+1)), which balances the
/// linear growth of λ (Weyl's law); else it is kept. With the defaults the descriptor is that of
/// `../shared/reference/shapedna_shrec10_nonrigid.matrix` (the project's external fixture).

#include <CGAL_bof/config.h>
#include <CGAL_bof/internal/check_finite.h>
#include <CGAL_bof/parameters.h>
#include <CGAL_bof/Spectral/Laplace_beltrami_eigenbasis.h>

#include <Eigen/Core>

#include <cstddef>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofBaselines
/// The normalisation of the ShapeDNA eigenvalues (see the file documentation).
enum class Eigenvalue_normalization
{
  AREA,          ///< λ·A: the spectrum of the unit-area mesh (default)
  FIRST_NONZERO, ///< λ/λ_2
  NONE           ///< as computed
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// The body of `compute_shapedna()`.
CGAL_BOF_INLINE Eigen::VectorXd shapedna_descriptor(const Laplace_beltrami_eigenbasis& basis, std::size_t m,
                                                    Eigenvalue_normalization norm, bool reweight);

} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofBaselines
/// The ShapeDNA descriptor of a mesh from its eigenbasis (see the file documentation).
///
/// \param basis the eigenbasis of the mesh (at least m + 1 eigenpairs)
/// \param np optional named parameters:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `number_of_eigenvalues` | m | `std::size_t` | `50` |
/// | `eigenvalue_normalization` | scale normalisation | `Eigenvalue_normalization` | `AREA` |
/// | `eigenvalue_reweighting` | divide λ_i by its index i | `bool` | `true` |
/// \throws Invalid_input if the basis has fewer than m + 1 eigenpairs
template <class NamedParameters = CGAL::parameters::Default_named_parameters>
Eigen::VectorXd compute_shapedna(const Laplace_beltrami_eigenbasis& basis,
                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const std::size_t m = choose_parameter(get_parameter(np, internal_np::number_of_eigenvalues), std::size_t(50));
  const Eigenvalue_normalization norm =
      choose_parameter(get_parameter(np, internal_np::eigenvalue_normalization), Eigenvalue_normalization::AREA);
  const bool reweight = choose_parameter(get_parameter(np, internal_np::eigenvalue_reweighting), true);
  return internal::shapedna_descriptor(basis, m, norm, reweight);
}

/// \ingroup PkgCGAL_bofBaselines
/// The distance between two ShapeDNA descriptors: Euclidean.
struct Shapedna_distance
{
  /// `‖a − b‖₂`.
  double operator()(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const
  {
    const double d = (a - b).norm();
    internal::check_finite(d, "ShapeDNA distance", "the distance (a descriptor has a NaN or infinite entry)");
    return d;
  }
};

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Baselines/internal/shapedna_impl.h>
#endif

#endif // CGAL_BOF_BASELINES_SHAPEDNA_H
