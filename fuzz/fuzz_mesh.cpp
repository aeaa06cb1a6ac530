// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The body of the mesh fuzz targets fuzz_mesh_off, fuzz_mesh_ply, fuzz_mesh_obj, fuzz_mesh_stl
// (one target per format, so that each has its own corpus and dictionary; the format is the
// extension of the scratch file, compiled into fuzz_mesh_format.cpp).
//
// What a run does, as the library does it (bof_benchmark, the examples):
//   1. CGAL_bof::read_triangle_mesh(file, Surface_mesh<Epick::Point_3>)   (stage 0)
//   2. CGAL_bof::cotangent_laplacian(tm, S, M, mass_matrix_type(t))      (t chosen by a hash of the input)
//   3. for meshes of at most 400 vertices, compute_laplace_beltrami_eigenbasis() with a few pairs
// Normal outcomes: a result, or CGAL_bof::Invalid_input naming the file with a reason, or
// CGAL_bof::Numerical_error from the eigensolver. Everything else aborts: another exception
// type, a CGAL or Eigen assertion, an invalid prepared mesh, NaN/inf in S, M, the eigenpairs.
#include "fuzz_support.h"

#include <CGAL_bof/Preparation/read_triangle_mesh.h>
#include <CGAL_bof/Spectral/compute_laplace_beltrami_eigenbasis.h>
#include <CGAL_bof/Spectral/cotangent_laplacian.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace bp = CGAL_bof::parameters;

const std::size_t max_vertices_for_eigenbasis = 400;

bool all_finite(const Eigen::SparseMatrix<double>& A)
{
  for(Eigen::Index i = 0; i < A.nonZeros(); ++i)
    if(!std::isfinite(A.valuePtr()[i])) return false;
  return true;
}

void check_prepared_mesh(Mesh& tm, const CGAL_bof::Mesh_preparation_report& r, const std::string& file)
{
  using bof_fuzz::check;
  check(!tm.has_garbage(), file + ": the prepared Surface_mesh has garbage (indices are not 0..n-1)");
  check(tm.is_valid(false), file + ": the prepared mesh is not a valid Surface_mesh");
  check(CGAL::is_valid_polygon_mesh(tm), file + ": the prepared mesh is not a valid polygon mesh");
  check(CGAL::is_triangle_mesh(tm), file + ": the prepared mesh is not a triangle mesh");
  check(num_vertices(tm) >= 3 && num_faces(tm) >= 1, file + ": the prepared mesh is too small");
  check(r.vertices == num_vertices(tm) && r.faces == num_faces(tm), file + ": the report does not count the mesh");
  check(r.source == file, file + ": the report does not name the file");
  check(std::isfinite(r.original_area) && r.original_area > 0, file + ": non-positive or non-finite original area");
  check(std::isfinite(r.scale_factor) && r.scale_factor > 0, file + ": non-positive or non-finite scale factor");
  for(double t : r.translation) check(std::isfinite(t), file + ": non-finite translation");
  for(Mesh::Vertex_index v : tm.vertices())
  {
    const K::Point_3& p = tm.point(v);
    check(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()),
          file + ": a prepared vertex has a non-finite coordinate");
  }
  for(Mesh::Vertex_index v : tm.vertices())
    check(!tm.is_isolated(v), file + ": the prepared mesh has an isolated vertex");
  auto fcc = tm.add_property_map<Mesh::Face_index, std::size_t>("f:fuzz_cc", 0).first;
  const std::size_t components = CGAL::Polygon_mesh_processing::connected_components(tm, fcc);
  tm.remove_property_map(fcc);
  check(components == 1, file + ": the prepared mesh has " + std::to_string(components) +
                             " connected components (the largest one only should be kept)");
}

void check_laplacian(const Eigen::SparseMatrix<double>& S, const Eigen::SparseMatrix<double>& M, double area,
                     std::size_t n, const std::string& file)
{
  using bof_fuzz::check;
  const Eigen::Index N = static_cast<Eigen::Index>(n);
  check(S.rows() == N && S.cols() == N && M.rows() == N && M.cols() == N, file + ": S or M has the wrong size");
  check(all_finite(S), file + ": NaN or inf in the stiffness matrix S");
  check(all_finite(M), file + ": NaN or inf in the mass matrix M");
  check(std::isfinite(area) && area > 0, file + ": the Laplacian returned a non-positive or non-finite area");
  double mass_sum = 0;
  for(Eigen::Index i = 0; i < M.nonZeros(); ++i) mass_sum += M.valuePtr()[i];
  check(std::abs(mass_sum - area) <= 1e-9 * area, file + ": the entries of M do not sum to the area");
  // S 1 = 0 and symmetry, with a tolerance relative to the magnitude of each row.
  Eigen::VectorXd row_sum = Eigen::VectorXd::Zero(N), row_abs = Eigen::VectorXd::Zero(N);
  for(Eigen::Index c = 0; c < S.outerSize(); ++c)
    for(Eigen::SparseMatrix<double>::InnerIterator it(S, c); it; ++it)
    {
      row_sum[it.row()] += it.value();
      row_abs[it.row()] += std::abs(it.value());
    }
  for(Eigen::Index i = 0; i < N; ++i)
    check(std::abs(row_sum[i]) <= 1e-9 * row_abs[i] + 1e-300, file + ": a row of S does not sum to 0");
  const Eigen::SparseMatrix<double> St = S.transpose();
  check((S - St).norm() <= 1e-12 * S.norm() + 1e-300, file + ": S is not symmetric");
}

} // namespace

void bof_fuzz_mesh_initialize() { bof_fuzz::install_cgal_failure_handler(); }

int bof_fuzz_mesh(const std::uint8_t* data, std::size_t size, const char* extension)
{
  const std::string file = bof_fuzz::scratch_file("mesh", extension);
  bof_fuzz::write_file(file, data, size);

  Mesh tm;
  CGAL_bof::Mesh_preparation_report report;
  try
  {
    report = CGAL_bof::read_triangle_mesh(file, tm);
  }
  catch(const CGAL_bof::Invalid_input& e)
  {
    bof_fuzz::check_invalid_input(e, file);
    return 0;
  }
  catch(const std::exception& e)
  {
    bof_fuzz::fail(std::string("read_triangle_mesh threw an undocumented exception: ") + e.what());
  }
  catch(...)
  {
    bof_fuzz::fail("read_triangle_mesh threw a non-std exception");
  }
  check_prepared_mesh(tm, report, file);

  const std::uint64_t h = bof_fuzz::hash_bytes(data, size);
  const CGAL_bof::Mass_matrix_type mass_type = static_cast<CGAL_bof::Mass_matrix_type>(h % 3);
  Eigen::SparseMatrix<double> S, M;
  double area = 0;
  try
  {
    area = CGAL_bof::cotangent_laplacian(tm, S, M, bp::mass_matrix_type(mass_type));
  }
  catch(const CGAL_bof::Numerical_error&)
  {
    return 0; // a reported numerical failure is a documented outcome
  }
  catch(const std::exception& e)
  {
    // Invalid_input included: stage 0 guarantees triangles with finite coordinates.
    bof_fuzz::fail(std::string("cotangent_laplacian failed on a prepared mesh: ") + e.what());
  }
  check_laplacian(S, M, area, num_vertices(tm), file);

  if(num_vertices(tm) > max_vertices_for_eigenbasis) return 0;
  const std::size_t k = std::min<std::size_t>(6, num_vertices(tm) - 1);
  try
  {
    const CGAL_bof::Laplace_beltrami_eigenbasis basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(
        tm, bp::number_of_eigenpairs(k).mass_matrix_type(mass_type));
    bof_fuzz::check(basis.size() == k && basis.number_of_vertices() == num_vertices(tm),
                    file + ": the eigenbasis has the wrong size");
    bof_fuzz::check(basis.eigenvalues().allFinite() && basis.eigenvectors().allFinite() && basis.mass().allFinite(),
                    file + ": NaN or inf in the eigenbasis");
    for(std::size_t i = 1; i < k; ++i)
      bof_fuzz::check(basis.eigenvalue(i) >= basis.eigenvalue(i - 1), file + ": eigenvalues not ascending");
  }
  catch(const CGAL_bof::Numerical_error&)
  {
    return 0;
  }
  catch(const std::exception& e)
  {
    bof_fuzz::fail(std::string("compute_laplace_beltrami_eigenbasis failed on a prepared mesh: ") + e.what());
  }
  return 0;
}
