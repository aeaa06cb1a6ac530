// Documentation only: this file is read by Doxygen, never compiled.

/*!
\ingroup PkgCGAL_bofConcepts
\brief The generalised symmetric eigensolver of stage 1: the `k` smallest eigenpairs of `S φ = λ M φ`.

\cgalConcept

The concept `SpectralTraits` describes the generalised symmetric eigensolver of stage 1: it
computes the `k` smallest eigenpairs of \f$ S\varphi = \lambda M\varphi \f$, where `S` is the
positive semi-definite cotangent stiffness matrix and `M` the symmetric positive definite mass
matrix assembled by `CGAL_bof::cotangent_laplacian()`.

A model is passed to `CGAL_bof::compute_laplace_beltrami_eigenbasis()` (and to every function
that forwards its named parameters, such as `CGAL_bof::extract_shape_curves()`) with the named
parameter `spectral_traits`. It is copied; its solve function is `const`.

What the caller guarantees:
- `S` and `M` are `n × n` `Eigen::SparseMatrix<double>` in full (not triangular) symmetric
  storage; `S·1 = 0`; `M` is diagonal for the lumped mass matrices (the default) and has the
  pattern of `S` for `FULL_FEM`;
- with `normalize_area(true)` (the default) `M` is already divided by the total area, so the
  eigenvalues are those of the unit-area mesh, whatever the units of the input (\f$\lambda_2\f$ lies
  between 0.39 and 10.5 on the 25 SHREC'10 models of the paper, from the reference eigenvalues of
  `../shared/reference`);
- `1 ≤ k < n`.

What the model guarantees on success (`true` returned):
- `values` holds `k` eigenvalues in **ascending** order, the first one ≈ 0;
- `vectors` is `n × k` and its columns are **M-orthonormal**: \f$\varphi_i^T M \varphi_j = \delta_{ij}\f$
  (not Euclidean-orthonormal);
- `report`, when not null, is filled (`CGAL_bof::Eigensolver_report`).

On failure it returns `false` and explains why in `report->message`; the caller then throws
`CGAL_bof::Numerical_error` with that message. It must not throw for a matrix it cannot handle.
`compute_laplace_beltrami_eigenbasis()` further checks that the values are finite and that
\f$\lambda_2 > 10^{-10}\,|\lambda_k|\f$ (a connected mesh).

\cgalHasModelsBegin
\cgalHasModels{CGAL_bof::Block_lanczos_traits (default: shift-invert block Lanczos certified by inertia, from 2,000 vertices or 80 pairs; Spectra_traits below both)}
\cgalHasModels{CGAL_bof::Spectra_traits (shift-invert Lanczos with a sparse Cholesky factorisation, one vector at a time)}
\cgalHasModels{CGAL_bof::Dense_eigen_traits (all eigenpairs of the dense problem; tests and very small meshes)}
\cgalHasModelsEnd

\sa \ref bof_spectral
*/
class SpectralTraits
{
public:
  /// \name Types
  /// @{

  /// Dense column vector of the eigenvalues; it must convert to `Eigen::VectorXd`
  /// (`Eigen::VectorXd` in both models).
  typedef unspecified_type Vector;

  /// Dense matrix of the eigenvectors, one per column; it must convert to `Eigen::MatrixXd`
  /// (`Eigen::MatrixXd` in both models).
  typedef unspecified_type Matrix;

  /// @}

  /// \name Operations
  /// @{

  /// Computes the `k` smallest eigenpairs of `S φ = λ M φ` (see the concept documentation for
  /// what is guaranteed on input and output).
  /// \param S the stiffness matrix (`n × n`, symmetric positive semi-definite, full storage)
  /// \param M the mass matrix (`n × n`, symmetric positive definite, full storage)
  /// \param k the number of eigenpairs wanted
  /// \param values output: the `k` eigenvalues, ascending
  /// \param vectors output: the `n × k` M-orthonormal eigenvectors, column `i` for `values[i]`
  /// \param report output, may be `nullptr`: what the solver did, and why it failed
  /// \returns `true` on success
  bool solve_generalized_eigenproblem(const Eigen::SparseMatrix<double>& S,
                                      const Eigen::SparseMatrix<double>& M,
                                      std::size_t k, Vector& values, Matrix& vectors,
                                      CGAL_bof::Eigensolver_report* report) const;

  /// @}
};
