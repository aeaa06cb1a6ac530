// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_COMPUTE_LAPLACE_BELTRAMI_EIGENBASIS_H
#define CGAL_BOF_SPECTRAL_COMPUTE_LAPLACE_BELTRAMI_EIGENBASIS_H

/// \file compute_laplace_beltrami_eigenbasis.h
/// Stage 1 entry point: `compute_laplace_beltrami_eigenbasis()` (conventions in
/// `Laplace_beltrami_eigenbasis.h`).

#include <CGAL_bof/config.h>
#include <CGAL_bof/Spectral/Eigenbasis_cache.h>
#include <CGAL_bof/Spectral/Laplace_beltrami_eigenbasis.h>
#include <CGAL_bof/Spectral/Block_lanczos_traits.h>
#include <CGAL_bof/Spectral/Spectra_traits.h>
#include <CGAL_bof/Spectral/cotangent_laplacian.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <utility>

namespace CGAL_bof {

namespace internal {

// The checks of `solve_eigenbasis()` before the eigensolve (`n` vertices, `k` pairs, total
// `area`); with `normalize`, M becomes M/area (the unit-area problem).
CGAL_BOF_INLINE void prepare_eigenproblem(std::size_t n, std::size_t k, double area, bool normalize,
                                          Eigen::SparseMatrix<double>& M, const std::string& source);

// The checks of `solve_eigenbasis()` after the eigensolve (`solved` is what the solver returned),
// and the basis: the eigenpairs, the row sums of M, the length scale and the report.
CGAL_BOF_INLINE Laplace_beltrami_eigenbasis make_eigenbasis(bool solved, const Eigen::VectorXd& values,
                                                            const Eigen::MatrixXd& vectors,
                                                            const Eigen::SparseMatrix<double>& M, double area,
                                                            bool normalize, const Eigensolver_report& report,
                                                            const std::string& source);

// Solves for the basis from assembled matrices; `area` is the total area of the mesh.
template <class SpectralTraits>
Laplace_beltrami_eigenbasis solve_eigenbasis(const Eigen::SparseMatrix<double>& S, Eigen::SparseMatrix<double> M,
                                             double area, std::size_t k, bool normalize,
                                             const SpectralTraits& traits, const std::string& source)
{
  prepare_eigenproblem(static_cast<std::size_t>(S.rows()), k, area, normalize, M, source);
  typename SpectralTraits::Vector values;
  typename SpectralTraits::Matrix vectors;
  Eigensolver_report report;
  const bool solved = traits.solve_generalized_eigenproblem(S, M, k, values, vectors, &report);
  return make_eigenbasis(solved, values, vectors, M, area, normalize, report, source);
}

} // namespace internal

/// \ingroup PkgCGAL_bofSpectral
/// Computes the `k` smallest eigenpairs of the Laplace–Beltrami operator of `tm` (see the file
/// documentation for the conventions).
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles; it should be
///         connected (see `prepare_triangle_mesh()`)
/// \param tm the mesh (not modified)
/// \param np optional named parameters:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `number_of_eigenpairs` | `k` | `std::size_t` | `100` |
/// | `normalize_area` | compute the eigenpairs of the mesh rescaled to unit area | `bool` | `true` |
/// | `mass_matrix_type` | mass discretisation | `Mass_matrix_type` | `LUMPED_BARYCENTRIC` |
/// | `cotangent_epsilon` | margin of the intrinsic mollification | `double` | `1e-6` |
/// | `spectral_traits` | the eigensolver | a model of `SpectralTraits` | `Block_lanczos_traits()` |
/// | `vertex_point_map` | the point of each vertex | a model of `ReadablePropertyMap` | `get_const_property_map(CGAL::vertex_point, tm)` |
/// | `eigenbasis_cache` | read the basis from this cache when it holds a valid entry, else store it there | `Eigenbasis_cache*` | `nullptr` (no cache) |
/// | `vertex_index_map` | row of each vertex | a model of `ReadablePropertyMap` | `CGAL::get_initialized_vertex_index_map(tm, np)` |
/// \throws Invalid_input if the mesh has at most `k` vertices or zero area
/// \throws Numerical_error if the eigensolver fails after its retries, or the mesh is not connected
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Laplace_beltrami_eigenbasis compute_laplace_beltrami_eigenbasis(
    const TriangleMesh& tm, const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const std::size_t k = choose_parameter(get_parameter(np, internal_np::number_of_eigenpairs), std::size_t(100));
  const bool normalize = choose_parameter(get_parameter(np, internal_np::normalize_area), true);
  const auto traits = choose_parameter(get_parameter(np, internal_np::spectral_traits), Block_lanczos_traits());
  Eigenbasis_cache* cache = choose_parameter(get_parameter(np, internal_np::eigenbasis_cache),
                                             static_cast<Eigenbasis_cache*>(nullptr));
  std::uint64_t key = 0;
  if(cache != nullptr)
  {
    key = eigenbasis_fingerprint(tm, np);
    Laplace_beltrami_eigenbasis cached;
    if(cache->load(key, cached) == Eigenbasis_cache_status::LOADED && cached.size() == k &&
       cached.number_of_vertices() == vertices(tm).size())
      return cached;
  }
  Eigen::SparseMatrix<double> S, M;
  const double area = cotangent_laplacian(tm, S, M, np);
  Laplace_beltrami_eigenbasis basis = internal::solve_eigenbasis(S, std::move(M), area, k, normalize, traits, "mesh");
  if(cache != nullptr) cache->store(key, basis);
  return basis;
}

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Spectral/internal/compute_laplace_beltrami_eigenbasis_impl.h>
#endif

#endif // CGAL_BOF_SPECTRAL_COMPUTE_LAPLACE_BELTRAMI_EIGENBASIS_H
