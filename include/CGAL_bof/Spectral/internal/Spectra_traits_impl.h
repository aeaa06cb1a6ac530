// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_INTERNAL_SPECTRA_TRAITS_IMPL_H
#define CGAL_BOF_SPECTRAL_INTERNAL_SPECTRA_TRAITS_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Spectral/Spectra_traits.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Spectral/Spectra_traits.h>
#include <CGAL_bof/internal/seconds_since.h>

#include <Eigen/SparseCholesky>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymEigsShiftSolver.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace CGAL_bof {
namespace internal {

// y = M^{1/2} (S - σM)^{-1} M^{1/2} x : shift-invert of the standard-form matrix M^{-1/2} S M^{-1/2}.
class Diagonal_mass_shift_invert_op
{
public:
  typedef double Scalar;

  Diagonal_mass_shift_invert_op(const Eigen::SparseMatrix<double>& S, const Eigen::VectorXd& mass)
    : m_S(S), m_sqrt_mass(mass.array().sqrt()), m_tmp(mass.size())
  {}
  Eigen::Index rows() const { return m_S.rows(); }
  Eigen::Index cols() const { return m_S.cols(); }
  void set_shift(double sigma)
  {
    Eigen::SparseMatrix<double> A = m_S;
    for(Eigen::Index i = 0; i < A.rows(); ++i)
      A.coeffRef(i, i) -= sigma * m_sqrt_mass[i] * m_sqrt_mass[i];
    m_ldlt.compute(A);
    if(m_ldlt.info() != Eigen::Success)
      throw std::runtime_error("the sparse LDLT factorisation of S - sigma*M failed (matrix not positive definite?)");
  }
  void perform_op(const double* x, double* y) const
  {
    Eigen::Map<const Eigen::VectorXd> xin(x, rows());
    Eigen::Map<Eigen::VectorXd> yout(y, rows());
    m_tmp = m_sqrt_mass.cwiseProduct(xin);
    m_tmp = m_ldlt.solve(m_tmp);
    yout = m_sqrt_mass.cwiseProduct(m_tmp);
  }

private:
  const Eigen::SparseMatrix<double>& m_S;
  Eigen::VectorXd m_sqrt_mass;
  mutable Eigen::VectorXd m_tmp;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> m_ldlt;
};

// y = (S - σM)^{-1} x, for Spectra's generalised shift-invert mode.
class General_shift_invert_op
{
public:
  typedef double Scalar;

  General_shift_invert_op(const Eigen::SparseMatrix<double>& S, const Eigen::SparseMatrix<double>& M)
    : m_S(S), m_M(M)
  {}
  Eigen::Index rows() const { return m_S.rows(); }
  Eigen::Index cols() const { return m_S.cols(); }
  void set_shift(double sigma)
  {
    Eigen::SparseMatrix<double> A = m_S - sigma * m_M;
    m_ldlt.compute(A);
    if(m_ldlt.info() != Eigen::Success)
      throw std::runtime_error("the sparse LDLT factorisation of S - sigma*M failed (matrix not positive definite?)");
  }
  void perform_op(const double* x, double* y) const
  {
    Eigen::Map<const Eigen::VectorXd> xin(x, rows());
    Eigen::Map<Eigen::VectorXd> yout(y, rows());
    yout = m_ldlt.solve(xin);
  }

private:
  const Eigen::SparseMatrix<double>& m_S;
  const Eigen::SparseMatrix<double>& m_M;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> m_ldlt;
};

CGAL_BOF_INLINE bool is_diagonal(const Eigen::SparseMatrix<double>& M)
{
  for(Eigen::Index c = 0; c < M.outerSize(); ++c)
    for(Eigen::SparseMatrix<double>::InnerIterator it(M, c); it; ++it)
      if(it.row() != it.col() && it.value() != 0) return false;
  return true;
}

} // namespace internal
} // namespace CGAL_bof

namespace CGAL_bof {

CGAL_BOF_INLINE bool Spectra_traits::solve_generalized_eigenproblem(const Sparse_matrix& S, const Sparse_matrix& M,
                                                                    std::size_t k, Vector& values, Matrix& vectors,
                                                                    Eigensolver_report* report) const
{
  const auto start = std::chrono::steady_clock::now();
  Eigensolver_report local;
  Eigensolver_report& r = report ? *report : local;
  r = Eigensolver_report();
  r.method = "Spectra shift-invert Lanczos";
  r.requested = k;
  const Eigen::Index n = S.rows();
  if(k == 0 || static_cast<Eigen::Index>(k) >= n)
  {
    r.message = "cannot compute " + std::to_string(k) + " eigenpairs of a mesh with " + std::to_string(n) +
                " vertices (need 1 <= k < n)";
    return false;
  }
  const std::size_t margin = m_margin >= 0 ? static_cast<std::size_t>(m_margin) : (std::max)(std::size_t(10), k / 5);
  const Eigen::Index nev = (std::min)(static_cast<Eigen::Index>(k + margin), n - 1);
  r.computed = static_cast<std::size_t>(nev);
  const double trace_m = M.diagonal().sum();
  double sigma = -m_shift_factor / (trace_m > 0 ? trace_m : 1.0);
  const bool diagonal = internal::is_diagonal(M);
  Eigen::VectorXd mass = M.diagonal();

  Eigen::Index ncv = (std::min)(
      n, (std::max)(static_cast<Eigen::Index>(std::floor((std::max)(1.0, m_subspace_factor) * double(nev))) + 1, nev + 20));
  for(int attempt = 0; attempt < 3; ++attempt)
  {
    if(attempt == 1) ncv = (std::min)(n, 2 * ncv);
    if(attempt == 2) sigma *= 10;
    r.attempts = static_cast<std::size_t>(attempt + 1);
    r.subspace_dimension = static_cast<std::size_t>(ncv);
    r.shift = sigma;
    if(ncv <= nev) { r.message = "the mesh is too small for the requested number of eigenpairs"; return false; }
    try
    {
      if(diagonal)
      {
        internal::Diagonal_mass_shift_invert_op op(S, mass);
        const auto t0 = std::chrono::steady_clock::now();
        Spectra::SymEigsShiftSolver<internal::Diagonal_mass_shift_invert_op> es(op, nev, ncv, sigma); // factorises
        r.factorization_seconds += internal::seconds_since(t0);
        es.init();
        es.compute(Spectra::SortRule::LargestMagn, m_max_restarts, m_tolerance, Spectra::SortRule::SmallestAlge);
        if(es.info() == Spectra::CompInfo::Successful)
        {
          r.iterations = static_cast<std::size_t>(es.num_iterations());
          r.operations = static_cast<std::size_t>(es.num_operations());
          const Eigen::VectorXd inv_sqrt = mass.array().sqrt().inverse();
          Eigen::VectorXd ev = es.eigenvalues();
          Eigen::MatrixXd U = es.eigenvectors();
          values = ev.head(static_cast<Eigen::Index>(k));
          vectors = inv_sqrt.asDiagonal() * U.leftCols(static_cast<Eigen::Index>(k));
          r.converged = true;
          r.message.clear();
          r.total_seconds = internal::seconds_since(start);
          return true;
        }
      }
      else
      {
        internal::General_shift_invert_op op(S, M);
        Spectra::SparseSymMatProd<double> bop(M);
        const auto t0 = std::chrono::steady_clock::now();
        Spectra::SymGEigsShiftSolver<internal::General_shift_invert_op, Spectra::SparseSymMatProd<double>,
                                     Spectra::GEigsMode::ShiftInvert>
            es(op, bop, nev, ncv, sigma); // factorises
        r.factorization_seconds += internal::seconds_since(t0);
        es.init();
        es.compute(Spectra::SortRule::LargestMagn, m_max_restarts, m_tolerance, Spectra::SortRule::SmallestAlge);
        if(es.info() == Spectra::CompInfo::Successful)
        {
          r.iterations = static_cast<std::size_t>(es.num_iterations());
          r.operations = static_cast<std::size_t>(es.num_operations());
          Eigen::VectorXd ev = es.eigenvalues();
          Eigen::MatrixXd U = es.eigenvectors();
          values = ev.head(static_cast<Eigen::Index>(k));
          vectors = U.leftCols(static_cast<Eigen::Index>(k));
          r.converged = true;
          r.message.clear();
          r.total_seconds = internal::seconds_since(start);
          return true;
        }
      }
      r.message = "Lanczos did not converge (" + std::to_string(m_max_restarts) + " restarts, ncv = " +
                  std::to_string(ncv) + ", shift = " + std::to_string(sigma) + ")";
    }
    catch(const std::exception& e)
    {
      r.message = e.what();
    }
  }
  r.total_seconds = internal::seconds_since(start);
  return false;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_SPECTRAL_INTERNAL_SPECTRA_TRAITS_IMPL_H
