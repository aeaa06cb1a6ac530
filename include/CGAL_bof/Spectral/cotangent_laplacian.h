// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_COTANGENT_LAPLACIAN_H
#define CGAL_BOF_SPECTRAL_COTANGENT_LAPLACIAN_H

/// \file cotangent_laplacian.h
/// Discrete Laplace–Beltrami operator of a triangle mesh: cotangent stiffness and mass matrices.
///
/// Conventions:
/// - The stiffness `S` is **positive semi-definite**: for an edge (i,j) with opposite angles
///   α_ij, β_ij, `S_ij = -(cot α_ij + cot β_ij)/2`, and `S_ii = -Σ_{j≠i} S_ij`, so that `S·1 = 0`
///   (libigl's `cotmatrix` returns `-S`). It is the P1 finite-element stiffness `∫ ∇φ_i·∇φ_j`.
/// - The mass `M` is symmetric positive definite; its entries sum to the total area of the mesh.
///   `LUMPED_BARYCENTRIC` (default): `M_ii = Σ_{f∋i} A_f/3`. `LUMPED_MIXED_VORONOI`: the mixed
///   Voronoi areas of Meyer et al. 2003. `FULL_FEM`: `M_ij = Σ_{f∋ij} A_f/12`, `M_ii = Σ_{f∋i} A_f/6`.
/// - The eigenproblem of the library is `S φ = λ M φ` (λ ≥ 0, in units of 1/area).
///
/// Robustness: the entries are computed from edge lengths (intrinsically). Near-degenerate
/// triangles (a triangle inequality that holds with a margin below ε · mean edge length) are
/// handled by the *intrinsic mollification* of Sharp & Crane (SGP 2020, "A Laplacian for
/// nonmanifold triangle meshes", §4.5): every edge length is increased by the smallest δ ≥ 0 that
/// gives every triangle a margin of at least ε · mean edge length. Each triangle then has a valid
/// intrinsic geometry, so `S` stays positive semi-definite with only the constant vectors in its
/// kernel (on a connected mesh) and `M` positive definite. On meshes without near-degenerate
/// triangles δ = 0 and the result is the exact cotangent Laplacian. ε is the named parameter
/// `cotangent_epsilon` (default 1e-6).

#include <CGAL_bof/config.h>
#include <CGAL_bof/Spectral/internal/mesh_arrays.h>
#include <CGAL_bof/parameters.h>

#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofSpectral
/// The discretisation of the mass matrix (see the file documentation).
enum class Mass_matrix_type
{
  LUMPED_BARYCENTRIC,   ///< diagonal, a third of the area of each incident triangle (default)
  LUMPED_MIXED_VORONOI, ///< diagonal, mixed Voronoi areas (Meyer, Desbrun, Schröder, Barr 2003)
  FULL_FEM              ///< the consistent P1 finite-element mass matrix (not diagonal)
};

namespace internal {

struct Laplacian_statistics
{
  double total_area = 0;
  double mollification = 0; // δ added to every edge length (0 when no triangle needed it)
};

inline double heron_area(double a, double b, double c)
{
  // Kahan's stable form with a >= b >= c.
  if(a < b) std::swap(a, b);
  if(a < c) std::swap(a, c);
  if(b < c) std::swap(b, c);
  const double p = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return p > 0 ? 0.25 * std::sqrt(p) : 0.0;
}

// S and M of `cotangent_laplacian()` from the flat arrays (ε = `epsilon`), with the total area and
// the mollification δ. Throws Invalid_input on non-finite lengths or entries.
CGAL_BOF_INLINE Laplacian_statistics assemble_cotangent_laplacian(const Mesh_arrays& mesh, Mass_matrix_type mass_type,
                                                                  double epsilon, Eigen::SparseMatrix<double>& S,
                                                                  Eigen::SparseMatrix<double>& M);

} // namespace internal

/// \ingroup PkgCGAL_bofSpectral
/// Assembles the cotangent stiffness `S` (positive semi-definite) and the mass matrix `M` of a
/// triangle mesh; rows and columns follow the vertex index map. See the file documentation for
/// the conventions and the handling of degenerate triangles.
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
/// \param tm the mesh
/// \param S output: `n × n` stiffness, full symmetric storage
/// \param M output: `n × n` mass matrix (diagonal unless `FULL_FEM`)
/// \param np optional named parameters:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `vertex_point_map` | the point of each vertex | a model of `ReadablePropertyMap` | `get_const_property_map(CGAL::vertex_point, tm)` |
/// | `vertex_index_map` | row of each vertex | a model of `ReadablePropertyMap` with values in 0..n-1 | `CGAL::get_initialized_vertex_index_map(tm, np)` |
/// | `mass_matrix_type` | the mass discretisation | `Mass_matrix_type` | `Mass_matrix_type::LUMPED_BARYCENTRIC` |
/// | `cotangent_epsilon` | relative margin ε of the intrinsic mollification | `double` | `1e-6` |
/// \returns the total area of the mesh (the sum of the entries of `M`)
/// \throws Invalid_input on a non-triangle face, a non-finite coordinate, or edge lengths whose
///         squares overflow double precision (non-finite entries)
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
double cotangent_laplacian(const TriangleMesh& tm, Eigen::SparseMatrix<double>& S, Eigen::SparseMatrix<double>& M,
                           const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const Mass_matrix_type mass_type =
      choose_parameter(get_parameter(np, internal_np::mass_matrix_type), Mass_matrix_type::LUMPED_BARYCENTRIC);
  const double eps = choose_parameter(get_parameter(np, internal_np::cotangent_epsilon), 1e-6);
  const internal::Mesh_arrays arrays = internal::make_mesh_arrays(tm, np);
  return internal::assemble_cotangent_laplacian(arrays, mass_type, eps, S, M).total_area;
}

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Spectral/internal/cotangent_laplacian_impl.h>
#endif

#endif // CGAL_BOF_SPECTRAL_COTANGENT_LAPLACIAN_H
