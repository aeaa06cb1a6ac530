// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_LAPLACE_BELTRAMI_EIGENBASIS_H
#define CGAL_BOF_SPECTRAL_LAPLACE_BELTRAMI_EIGENBASIS_H

/// \file Laplace_beltrami_eigenbasis.h
/// Stage 1 of the pipeline: the `k` smallest eigenpairs of the Laplace–Beltrami operator,
/// computed once per mesh and queried many times (heat kernels, spectral distances, signatures).
///
/// Conventions: `S φ_i = λ_i M φ_i` with the PSD cotangent stiffness `S` and the mass `M` of
/// `cotangent_laplacian()`; `0 ≈ λ_1 < λ_2 ≤ … ≤ λ_k` (ascending); `φ_iᵀ M φ_j = δ_ij`
/// (M-orthonormal, **not** Euclidean-orthonormal). Row `r` of the eigenvector matrix belongs to
/// the vertex whose index is `r` in the vertex index map used for the computation.
/// With `normalize_area(true)` (the default) the eigenpairs are those of the mesh scaled
/// uniformly to unit total area (λ ← λ·A, φ ← φ·√A, M ← M/A), whatever the size of the input:
/// eigenvalues are then in units of 1/area and diffusion times in units of area, and every
/// quantity derived from the basis is scale invariant. The mesh itself is not modified.

#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/parameters.h>
#include <CGAL_bof/Spectral/Eigensolver_report.h>

#include <Eigen/Core>

#include <cmath>
#include <string>
#include <utility>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofSpectral
/// The eigenpairs of the Laplace–Beltrami operator of one mesh (see the file documentation for
/// the conventions), with the heat kernel queries that only need the basis.
class Laplace_beltrami_eigenbasis
{
public:
  /// Number type.
  typedef double FT;
  /// Column vector type.
  typedef Eigen::VectorXd Vector;
  /// Matrix type; the eigenvectors are its columns.
  typedef Eigen::MatrixXd Matrix;

  /// An empty basis.
  Laplace_beltrami_eigenbasis() = default;

  /// Builds a basis from its parts: ascending eigenvalues, `M`-orthonormal eigenvectors
  /// (`n × k`), the diagonal of the (lumped) mass matrix (`n`), and the scale factor that was
  /// applied to the lengths of the mesh (1 if none).
  Laplace_beltrami_eigenbasis(Vector eigenvalues, Matrix eigenvectors, Vector mass, double length_scale = 1.0)
    : m_values(std::move(eigenvalues)), m_vectors(std::move(eigenvectors)), m_mass(std::move(mass)),
      m_length_scale(length_scale)
  {}

  /// Number of vertices (rows of the eigenvector matrix).
  std::size_t number_of_vertices() const { return static_cast<std::size_t>(m_vectors.rows()); }
  /// Number of eigenpairs `k`.
  std::size_t size() const { return static_cast<std::size_t>(m_values.size()); }
  /// `true` if the basis holds no eigenpair.
  bool empty() const { return m_values.size() == 0; }

  /// The eigenvalues, ascending.
  const Vector& eigenvalues() const { return m_values; }
  /// The `i`-th eigenvalue (0-based: `eigenvalue(0)` ≈ 0).
  double eigenvalue(std::size_t i) const { return m_values[static_cast<Eigen::Index>(i)]; }
  /// The eigenvectors, one per column, `M`-orthonormal.
  const Matrix& eigenvectors() const { return m_vectors; }
  /// The `i`-th eigenfunction as a column (one value per vertex row).
  Eigen::Ref<const Vector> eigenfunction(std::size_t i) const { return m_vectors.col(static_cast<Eigen::Index>(i)); }
  /// The diagonal of the mass matrix (the row sums for the full FEM mass), in the units of the basis.
  const Vector& mass() const { return m_mass; }
  /// Total area in the units of the basis (1 with `normalize_area`).
  double area() const { return m_mass.sum(); }
  /// The factor that was applied to the lengths of the mesh before the computation (`1/√A`
  /// with `normalize_area`, else 1).
  double length_scale() const { return m_length_scale; }

  /// Heat kernel `K(t, x, y) = Σ_i e^{−λ_i t} φ_i(x) φ_i(y)` (all pairs, including the constant
  /// one) between the vertex rows `x` and `y`. `t` in units of area.
  double heat_kernel(double t, std::size_t x, std::size_t y) const
  {
    double s = 0;
    for(Eigen::Index i = 0; i < m_values.size(); ++i)
      s += std::exp(-m_values[i] * t) * m_vectors(static_cast<Eigen::Index>(x), i) *
           m_vectors(static_cast<Eigen::Index>(y), i);
    return s;
  }
  /// Heat kernel signature `K(t, x, x)`.
  double heat_kernel_signature(double t, std::size_t x) const { return heat_kernel(t, x, x); }
  /// Heat trace `Σ_i e^{−λ_i t}` (truncated to the `k` pairs of the basis).
  double heat_trace(double t) const { return (-m_values.array() * t).exp().sum(); }

  /// The report of the eigensolver that produced the basis (empty for a loaded basis).
  const Eigensolver_report& solver_report() const { return m_report; }
  /// \cond SKIP_IN_MANUAL
  void set_solver_report(const Eigensolver_report& r) { m_report = r; }
  /// \endcond

private:
  Vector m_values;
  Matrix m_vectors;
  Vector m_mass;
  double m_length_scale = 1.0;
  Eigensolver_report m_report;
};


} // namespace CGAL_bof

#endif // CGAL_BOF_SPECTRAL_LAPLACE_BELTRAMI_EIGENBASIS_H
