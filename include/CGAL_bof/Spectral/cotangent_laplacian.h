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

#include <CGAL_bof/Spectral/internal/mesh_arrays.h>
#include <CGAL_bof/parameters.h>

#include <Eigen/Sparse>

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

inline Laplacian_statistics assemble_cotangent_laplacian(const Mesh_arrays& mesh, Mass_matrix_type mass_type,
                                                         double epsilon, Eigen::SparseMatrix<double>& S,
                                                         Eigen::SparseMatrix<double>& M)
{
  const std::size_t n = mesh.number_of_vertices();
  const std::size_t nf = mesh.triangles.size();
  Laplacian_statistics stats;

  // Edge lengths per triangle corner: L[f][k] = length of the edge opposite corner k.
  std::vector<std::array<double, 3>> L(nf);
  double sum_len = 0;
  for(std::size_t f = 0; f < nf; ++f)
    for(int k = 0; k < 3; ++k)
    {
      const auto& p = mesh.points[mesh.triangles[f][(k + 1) % 3]];
      const auto& q = mesh.points[mesh.triangles[f][(k + 2) % 3]];
      const double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
      L[f][k] = std::sqrt(dx * dx + dy * dy + dz * dz);
      sum_len += L[f][k];
    }
  if(!std::isfinite(sum_len))
    throw Invalid_input("mesh", "the edge lengths overflow double precision (a squared length beyond 1e308): rescale "
                                "the mesh, e.g. with prepare_triangle_mesh(), which scales it to unit area");
  const double mean_len = nf > 0 ? sum_len / (3.0 * nf) : 1.0;
  const double margin = epsilon * mean_len;
  double delta = 0;
  for(std::size_t f = 0; f < nf; ++f)
    for(int k = 0; k < 3; ++k)
      delta = (std::max)(delta, margin - (L[f][(k + 1) % 3] + L[f][(k + 2) % 3] - L[f][k]));
  if(delta > 0)
    for(auto& t : L)
      for(double& l : t) l += delta;
  stats.mollification = delta;

  std::vector<Eigen::Triplet<double>> st, mt;
  st.reserve(12 * nf);
  mt.reserve(mass_type == Mass_matrix_type::FULL_FEM ? 9 * nf : 3 * nf);
  for(std::size_t f = 0; f < nf; ++f)
  {
    const auto& t = mesh.triangles[f];
    const double a = L[f][0], b = L[f][1], c = L[f][2];
    const double area = heron_area(a, b, c);
    stats.total_area += area;
    double cot[3] = {0, 0, 0};
    if(area > 0)
    {
      const double l2[3] = {a * a, b * b, c * c};
      for(int k = 0; k < 3; ++k)
        cot[k] = (l2[(k + 1) % 3] + l2[(k + 2) % 3] - l2[k]) / (4.0 * area);
    }
    for(int k = 0; k < 3; ++k)
    {
      // corner k is opposite edge (i, j)
      const int i = t[(k + 1) % 3], j = t[(k + 2) % 3];
      const double w = 0.5 * cot[k];
      st.emplace_back(i, j, -w);
      st.emplace_back(j, i, -w);
      st.emplace_back(i, i, w);
      st.emplace_back(j, j, w);
    }
    switch(mass_type)
    {
    case Mass_matrix_type::LUMPED_BARYCENTRIC:
      for(int k = 0; k < 3; ++k) mt.emplace_back(t[k], t[k], area / 3.0);
      break;
    case Mass_matrix_type::LUMPED_MIXED_VORONOI:
    {
      const double l2[3] = {a * a, b * b, c * c};
      int obtuse = -1;
      for(int k = 0; k < 3; ++k)
        if(cot[k] < 0) obtuse = k;
      double w[3];
      for(int k = 0; k < 3; ++k)
      {
        if(obtuse < 0)
          // Voronoi area at corner k: (|e_{k+1}|^2 cot_{k+1} + |e_{k+2}|^2 cot_{k+2}) / 8,
          // where e_m is the edge opposite corner m (both edges incident to corner k).
          w[k] = (l2[(k + 1) % 3] * cot[(k + 1) % 3] + l2[(k + 2) % 3] * cot[(k + 2) % 3]) / 8.0;
        else
          w[k] = (k == obtuse) ? area / 2.0 : area / 4.0;
      }
      // The three Voronoi areas sum to the area of the triangle, but the cotangents of a sliver
      // lose digits (cancellation in l2 sums): rescale so that M keeps summing to the area.
      const double sum = w[0] + w[1] + w[2];
      const double fix = obtuse < 0 && sum > 0 ? area / sum : 1.0;
      for(int k = 0; k < 3; ++k) mt.emplace_back(t[k], t[k], w[k] * fix);
      break;
    }
    case Mass_matrix_type::FULL_FEM:
      for(int k = 0; k < 3; ++k)
        for(int m = 0; m < 3; ++m) mt.emplace_back(t[k], t[m], k == m ? area / 6.0 : area / 12.0);
      break;
    }
  }
  S.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  M.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  S.setFromTriplets(st.begin(), st.end());
  M.setFromTriplets(mt.begin(), mt.end());
  S.makeCompressed();
  M.makeCompressed();
  // Squared edge lengths beyond 1e308 (a mesh far from unit scale, or a sliver) make inf and NaN
  // entries; report them instead of returning them.
  const auto finite = [](const Eigen::SparseMatrix<double>& A) {
    return Eigen::Map<const Eigen::VectorXd>(A.valuePtr(), A.nonZeros()).allFinite();
  };
  if(!std::isfinite(stats.total_area) || !finite(S) || !finite(M))
    throw Invalid_input("mesh", "the cotangent Laplacian has non-finite entries: the mesh is too far from unit scale for "
                                "double precision (rescale it, e.g. with prepare_triangle_mesh(), which scales it to unit area)");
  return stats;
}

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

#endif // CGAL_BOF_SPECTRAL_COTANGENT_LAPLACIAN_H
