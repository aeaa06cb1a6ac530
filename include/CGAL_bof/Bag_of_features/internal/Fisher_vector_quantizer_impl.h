// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_BAG_OF_FEATURES_INTERNAL_FISHER_VECTOR_QUANTIZER_IMPL_H
#define CGAL_BOF_BAG_OF_FEATURES_INTERNAL_FISHER_VECTOR_QUANTIZER_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Bag_of_features/Fisher_vector_quantizer.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Bag_of_features/Fisher_vector_quantizer.h>
#include <CGAL_bof/Bag_of_features/internal/curve_encoding_helpers.h>
#include <CGAL_bof/Bag_of_features/internal/quantizer_state_io.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <istream>
#include <limits>
#include <ostream>

namespace CGAL_bof {

CGAL_BOF_INLINE Fisher_vector_quantizer::Fisher_vector_quantizer(int number_of_components, std::size_t number_of_level_bands,
                                                                 double power, int em_iterations)
  : m_number_of_components(number_of_components),
    m_em_iterations(em_iterations),
    m_power(power),
    m_bands(internal::level_bands(number_of_level_bands, 25))
{
  if(number_of_components < 1 || number_of_level_bands < 1 || em_iterations < 1)
    throw Invalid_input("Fisher-vector quantiser", "the number of components, of level bands and of EM iterations must be at least 1");
  if(!(power > 0 && power <= 1)) throw Invalid_input("Fisher-vector quantiser", "the power must be in (0, 1]");
}

CGAL_BOF_INLINE void Fisher_vector_quantizer::prepare()
{
  const Eigen::Index K = m_means.rows(), d = m_means.cols();
  m_log_norm.resize(K);
  m_inverse_sd.resize(K, d);
  for(Eigen::Index k = 0; k < K; ++k)
  {
    double s = std::log(m_weights[k]);
    for(Eigen::Index j = 0; j < d; ++j)
    {
      s -= 0.5 * std::log(6.283185307179586 * m_variances(k, j));
      m_inverse_sd(k, j) = 1 / std::sqrt(m_variances(k, j));
    }
    m_log_norm[k] = s;
  }
}

CGAL_BOF_INLINE double Fisher_vector_quantizer::posteriors(const double* x, double* gamma) const
{
  const Eigen::Index K = m_means.rows(), d = m_means.cols();
  double top = -std::numeric_limits<double>::infinity();
  for(Eigen::Index k = 0; k < K; ++k)
  {
    const double* mu = m_means.data() + k * d;
    const double* is = m_inverse_sd.data() + k * d;
    double q = 0;
    for(Eigen::Index j = 0; j < d; ++j)
    {
      const double u = (x[j] - mu[j]) * is[j];
      q += u * u;
    }
    gamma[k] = m_log_norm[k] - 0.5 * q;
    top = std::max(top, gamma[k]);
  }
  double sum = 0;
  for(Eigen::Index k = 0; k < K; ++k) sum += (gamma[k] = std::exp(gamma[k] - top));
  for(Eigen::Index k = 0; k < K; ++k) gamma[k] /= sum;
  return top + std::log(sum);
}

CGAL_BOF_INLINE void Fisher_vector_quantizer::train(const Curve_coordinates& training, const std::vector<int>& levels,
                                                    const Quantizer_training& how)
{
  const char* what = "Fisher-vector quantiser";
  internal::check_curve_rows(training, levels, -1, what);
  const internal::Row_matrix X = training;
  const Eigen::Index n = X.rows(), d = X.cols(), K = m_number_of_components;
  if(n < K) throw Invalid_input(what, std::to_string(n) + " training curves for " + std::to_string(K) + " components");
  m_bands.number_of_levels = how.histogram.number_of_levels;

  const internal::Kmeans_result km = internal::kmeans(X, int(K), how.number_of_restarts, how.number_of_iterations, how.seed,
                                                      how.number_of_threads);
  const Eigen::RowVectorXd mean = X.colwise().mean();
  const Eigen::RowVectorXd variance = (X.rowwise() - mean).colwise().squaredNorm() / double(n);
  const double floor = std::max(1e-12, 1e-3 * variance.mean());
  m_weights = Eigen::VectorXd::Zero(K);
  m_means = km.centers;
  m_variances = internal::Row_matrix::Zero(K, d);
  for(Eigen::Index i = 0; i < n; ++i)
  {
    const int k = km.labels[std::size_t(i)];
    m_weights[k] += 1;
    m_variances.row(k) += (X.row(i) - m_means.row(k)).array().square().matrix();
  }
  for(Eigen::Index k = 0; k < K; ++k)
  {
    if(m_weights[k] >= 2) m_variances.row(k) /= m_weights[k];
    else m_variances.row(k) = variance;
    m_variances.row(k) = m_variances.row(k).cwiseMax(floor);
    m_weights[k] = std::max(m_weights[k], 1.0) / double(n);
  }
  m_weights /= m_weights.sum();

  // EM on fixed blocks of rows, reduced in block order (independent of the number of threads).
  const std::size_t blocks = std::size_t(std::min<Eigen::Index>(64, n));
  struct Statistics
  {
    Eigen::VectorXd s0;
    internal::Row_matrix s1, s2;
    double log_likelihood = 0;
  };
  std::vector<Statistics> stats(blocks);
  double previous = -std::numeric_limits<double>::infinity();
  for(int iteration = 0; iteration < m_em_iterations; ++iteration)
  {
    prepare();
    internal::parallel_for(blocks, how.number_of_threads, [&](std::size_t b) {
      Statistics& s = stats[b];
      s.s0 = Eigen::VectorXd::Zero(K);
      s.s1 = internal::Row_matrix::Zero(K, d);
      s.s2 = internal::Row_matrix::Zero(K, d);
      s.log_likelihood = 0;
      Eigen::VectorXd gamma(K);
      for(Eigen::Index i = Eigen::Index(b) * n / Eigen::Index(blocks); i < Eigen::Index(b + 1) * n / Eigen::Index(blocks); ++i)
      {
        s.log_likelihood += posteriors(X.row(i).data(), gamma.data());
        for(Eigen::Index k = 0; k < K; ++k)
        {
          if(gamma[k] < 1e-12) continue;
          s.s0[k] += gamma[k];
          s.s1.row(k) += gamma[k] * X.row(i);
          s.s2.row(k) += gamma[k] * X.row(i).array().square().matrix();
        }
      }
    });
    Statistics total{Eigen::VectorXd::Zero(K), internal::Row_matrix::Zero(K, d), internal::Row_matrix::Zero(K, d), 0};
    for(const Statistics& s : stats)
    {
      total.s0 += s.s0;
      total.s1 += s.s1;
      total.s2 += s.s2;
      total.log_likelihood += s.log_likelihood;
    }
    m_log_likelihood = total.log_likelihood / double(n);
    if(!std::isfinite(m_log_likelihood)) throw Numerical_error(std::string(what) + ": the EM log-likelihood is not finite");
    for(Eigen::Index k = 0; k < K; ++k)
    {
      if(total.s0[k] < 1e-9) continue; // an empty component keeps its parameters (and a tiny weight)
      m_means.row(k) = total.s1.row(k) / total.s0[k];
      m_variances.row(k) =
          (total.s2.row(k) / total.s0[k] - m_means.row(k).array().square().matrix()).cwiseMax(floor);
    }
    m_weights = (total.s0 / double(n)).cwiseMax(1e-12);
    m_weights /= m_weights.sum();
    if(m_log_likelihood - previous < 1e-8 * std::abs(m_log_likelihood)) break;
    previous = m_log_likelihood;
  }
  prepare();
}

CGAL_BOF_INLINE Eigen::VectorXd Fisher_vector_quantizer::histogram(const Curve_coordinates& curves, const std::vector<int>& levels) const
{
  const Eigen::Index d = m_means.cols(), K = m_means.rows();
  internal::check_curve_rows(curves, levels, d, "Fisher-vector quantiser");
  Eigen::VectorXd v = Eigen::VectorXd::Zero(Eigen::Index(dimension()));
  Eigen::VectorXd gamma(K);
  for(Eigen::Index i = 0; i < curves.rows(); ++i)
  {
    const double* x = curves.row(i).data();
    posteriors(x, gamma.data());
    double* block = v.data() + Eigen::Index(m_bands.band(levels[std::size_t(i)])) * 2 * K * d;
    for(Eigen::Index k = 0; k < K; ++k)
    {
      if(gamma[k] < 1e-12) continue;
      double* gm = block + k * d;
      double* gs = block + (K + k) * d;
      for(Eigen::Index j = 0; j < d; ++j)
      {
        const double u = (x[j] - m_means(k, j)) * m_inverse_sd(k, j);
        gm[j] += gamma[k] * u;
        gs[j] += gamma[k] * (u * u - 1);
      }
    }
  }
  const double n = double(std::max<Eigen::Index>(1, curves.rows()));
  for(std::size_t b = 0; b < m_bands.number_of_level_bands; ++b)
  {
    auto block = v.segment(Eigen::Index(b) * 2 * K * d, 2 * K * d);
    for(Eigen::Index k = 0; k < K; ++k)
    {
      block.segment(k * d, d) /= n * std::sqrt(m_weights[k]);
      block.segment((K + k) * d, d) /= n * std::sqrt(2 * m_weights[k]);
    }
  }
  internal::power_l2_normalize(v, m_power);
  return v;
}

CGAL_BOF_INLINE void Fisher_vector_quantizer::write(std::ostream& out) const
{
  internal::put_raw(out, std::uint64_t(m_number_of_components));
  internal::put_raw(out, std::uint64_t(m_em_iterations));
  internal::put_raw(out, std::uint64_t(m_bands.number_of_level_bands));
  internal::put_raw(out, std::uint64_t(m_bands.number_of_levels));
  internal::put_raw(out, m_power);
  internal::put_raw(out, m_log_likelihood);
  internal::put_raw_matrix(out, m_weights);
  internal::put_raw_matrix(out, m_means);
  internal::put_raw_matrix(out, m_variances);
}

CGAL_BOF_INLINE void Fisher_vector_quantizer::read(std::istream& in)
{
  const char* what = "Fisher-vector quantiser";
  std::uint64_t k = 0, iterations = 0, bands = 0, levels = 0;
  double power = 0, log_likelihood = 0;
  internal::get_raw(in, k, what);
  internal::get_raw(in, iterations, what);
  internal::get_raw(in, bands, what);
  internal::get_raw(in, levels, what);
  internal::get_raw(in, power, what);
  internal::get_raw(in, log_likelihood, what);
  Eigen::VectorXd weights;
  internal::Row_matrix means, variances;
  internal::get_raw_matrix(in, weights, what);
  internal::get_raw_matrix(in, means, what);
  internal::get_raw_matrix(in, variances, what);
  if(k < 1 || k > (1u << 20) || iterations < 1 || iterations > (1u << 20) || bands < 1 || bands > 4096 || levels < 1 ||
     levels > 4096 || !(power > 0 && power <= 1) || weights.size() != Eigen::Index(k) || means.rows() != Eigen::Index(k) ||
     means.cols() < 1 || variances.rows() != means.rows() || variances.cols() != means.cols() || !(weights.minCoeff() > 0) ||
     !(variances.minCoeff() > 0))
    throw Invalid_input(what, "inconsistent state (mixture, bands or power)");
  m_number_of_components = int(k);
  m_em_iterations = int(iterations);
  m_bands = internal::level_bands(std::size_t(bands), std::size_t(levels));
  m_power = power;
  m_log_likelihood = log_likelihood;
  m_weights = std::move(weights);
  m_means = std::move(means);
  m_variances = std::move(variances);
  prepare();
}

} // namespace CGAL_bof

#endif // CGAL_BOF_BAG_OF_FEATURES_INTERNAL_FISHER_VECTOR_QUANTIZER_IMPL_H
