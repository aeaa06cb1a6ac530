// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_INTERNAL_COTANGENT_LAPLACIAN_IMPL_H
#define CGAL_BOF_SPECTRAL_INTERNAL_COTANGENT_LAPLACIAN_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Spectral/cotangent_laplacian.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Spectral/cotangent_laplacian.h>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE Laplacian_statistics assemble_cotangent_laplacian(const Mesh_arrays& mesh, Mass_matrix_type mass_type,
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
} // namespace CGAL_bof

#endif // CGAL_BOF_SPECTRAL_INTERNAL_COTANGENT_LAPLACIAN_IMPL_H
