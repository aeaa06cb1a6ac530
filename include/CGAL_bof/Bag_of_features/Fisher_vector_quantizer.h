// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_BAG_OF_FEATURES_FISHER_VECTOR_QUANTIZER_H
#define CGAL_BOF_BAG_OF_FEATURES_FISHER_VECTOR_QUANTIZER_H

/// \file Fisher_vector_quantizer.h
/// Fisher vectors of a model's curves (Perronnin, Sánchez & Mensink, "Improving the Fisher kernel
/// for large-scale image classification", ECCV 2010).
///
/// **Training.** A Gaussian mixture of K components with diagonal covariances, p(x) =
/// Σ_k w_k N(x; μ_k, diag σ_k²), fitted to the word-space coordinates of the training curves by
/// EM (`em_iterations`, default 30; stopped earlier when the mean log-likelihood gains less than
/// 1e-8 relative), started from k-means (the restarts, iterations and seed of the method). Each
/// variance is floored at 1e-3 times the mean variance of the coordinates (a component on a few
/// identical curves would otherwise collapse). The E-step runs on fixed blocks of rows, reduced in
/// block order: the mixture does not depend on the number of threads.
///
/// **Vector.** With γ_ik the posterior of component k for curve i, u_ik = (x_i − μ_k)/σ_k and N the
/// number of curves of the model:
///
///     G_μk = 1/(N √w_k) Σ_i γ_ik u_ik,   G_σk = 1/(N √(2 w_k)) Σ_i γ_ik (u_ik² − 1)
///
/// (the gradients of the log-likelihood for the means and standard deviations, whitened by the
/// diagonal Fisher information), 2 K d values, per level band when `number_of_level_bands` B > 1
/// (the sums restricted to the band's curves, N still all curves), then the signed power
/// `sign(v)|v|^α` (α = `power`, 0.5) and division by the L2 norm of the whole vector. A Fisher
/// vector describes how a model's curves are spread around each component (first and second
/// order); the number of curves is normalised away.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Bag_of_features/Curve_quantizer.h>
#include <CGAL_bof/internal/kmeans.h>

#include <Eigen/Core>

#include <iosfwd>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofBagOfFeatures
/// Fisher vectors of the curves (see the file documentation).
///
/// \cgalModels `CurveQuantizer`
class Fisher_vector_quantizer
{
public:
  /// K components (`number_of_components`, default 16), B level bands (default 1), power α
  /// (default 0.5), EM iterations (default 30).
  /// \throws Invalid_input for K, B or the iterations below 1 or α outside (0, 1]
  CGAL_BOF_INLINE explicit Fisher_vector_quantizer(int number_of_components = 16, std::size_t number_of_level_bands = 1,
                                                   double power = 0.5, int em_iterations = 30);
  /// Fits the mixture to the training rows (see the file documentation).
  /// \throws Invalid_input for fewer rows than components or a level per row missing
  CGAL_BOF_INLINE void train(const Curve_coordinates& training, const std::vector<int>& levels, const Quantizer_training& how);
  /// B × 2 × K × d.
  std::size_t dimension() const { return m_bands.number_of_level_bands * 2 * std::size_t(m_means.size()); }
  /// The Fisher vector of a model's curves.
  CGAL_BOF_INLINE Eigen::VectorXd histogram(const Curve_coordinates& curves, const std::vector<int>& levels) const;
  /// Writes the options and the mixture.
  CGAL_BOF_INLINE void write(std::ostream& out) const;
  /// Reads what `write()` wrote.
  /// \throws Invalid_input on truncated or inconsistent data
  CGAL_BOF_INLINE void read(std::istream& in);

  /// The mixture weights w_k (K; empty before training).
  const Eigen::VectorXd& weights() const { return m_weights; }
  /// The means μ_k (K × d).
  const internal::Row_matrix& means() const { return m_means; }
  /// The variances σ_k² (K × d).
  const internal::Row_matrix& variances() const { return m_variances; }
  /// The mean log-likelihood of the training rows under the fitted mixture.
  double log_likelihood() const { return m_log_likelihood; }

private:
  // The posteriors of the components for row x (K values) and its log-likelihood.
  double posteriors(const double* x, double* gamma) const;
  // m_log_norm and m_inverse_sd from the weights and variances.
  void prepare();

  int m_number_of_components, m_em_iterations;
  double m_power, m_log_likelihood = 0;
  Bag_of_features_options m_bands;
  Eigen::VectorXd m_weights, m_log_norm; // log w_k − ½ Σ_d log(2π σ_kd²)
  internal::Row_matrix m_means, m_variances, m_inverse_sd;
};

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Bag_of_features/internal/Fisher_vector_quantizer_impl.h>
#endif

#endif // CGAL_BOF_BAG_OF_FEATURES_FISHER_VECTOR_QUANTIZER_H
