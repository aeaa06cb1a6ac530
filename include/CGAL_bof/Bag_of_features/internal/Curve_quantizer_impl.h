// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_BAG_OF_FEATURES_INTERNAL_CURVE_QUANTIZER_IMPL_H
#define CGAL_BOF_BAG_OF_FEATURES_INTERNAL_CURVE_QUANTIZER_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Bag_of_features/Curve_quantizer.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Bag_of_features/Curve_quantizer.h>
#include <CGAL_bof/Bag_of_features/internal/quantizer_state_io.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/check_finite.h>
#include <CGAL_bof/internal/kmeans.h>

#include <algorithm>
#include <istream>
#include <ostream>

namespace CGAL_bof {

CGAL_BOF_INLINE void Keyshape_quantizer::train(const Curve_coordinates& training, const std::vector<int>& levels,
                                               const Quantizer_training& how)
{
  const internal::Row_matrix X = training;
  if(how.number_of_words < 1) throw Invalid_input("keyshape quantiser", "the number of words must be at least 1");
  if(X.rows() < how.number_of_words)
    throw Invalid_input("keyshape quantiser", std::to_string(X.rows()) + " training curves for " +
                                                  std::to_string(how.number_of_words) + " words");
  if(levels.size() != std::size_t(X.rows()))
    throw Invalid_input("keyshape quantiser", "one level per training curve is needed");
  internal::check_finite(X, "keyshape quantiser", "a word-space coordinate of the training curves (curve, coordinate)");
  // What build_keyshape_vocabulary() does after the embedding (the same k-means, seed and median).
  internal::Kmeans_result km = internal::kmeans(X, how.number_of_words, how.number_of_restarts, how.number_of_iterations,
                                                how.seed, how.number_of_threads);
  m_words = Keyshape_vocabulary();
  m_words.centers = std::move(km.centers);
  m_words.dispersion = km.inertia;
  std::vector<double> nearest(std::size_t(X.rows()));
  for(Eigen::Index i = 0; i < X.rows(); ++i)
    nearest[std::size_t(i)] = std::sqrt((X.row(i) - m_words.centers.row(km.labels[std::size_t(i)])).squaredNorm());
  std::nth_element(nearest.begin(), nearest.begin() + std::ptrdiff_t(nearest.size() / 2), nearest.end());
  m_words.soft_bandwidth = std::max(1e-9, nearest[nearest.size() / 2]);
  m_histogram = how.histogram;
}

CGAL_BOF_INLINE Eigen::VectorXd Keyshape_quantizer::histogram(const Curve_coordinates& curves, const std::vector<int>& levels) const
{
  if(levels.size() != std::size_t(curves.rows())) throw Invalid_input("keyshape quantiser", "one level per curve is needed");
  if(curves.cols() != m_words.dimension())
    throw Invalid_input("keyshape quantiser", "curves of " + std::to_string(curves.cols()) + " coordinates for words of " +
                                                  std::to_string(m_words.dimension()));
  std::vector<Eigen::VectorXd> d(std::size_t(curves.rows()));
  for(Eigen::Index i = 0; i < curves.rows(); ++i) d[std::size_t(i)] = m_words.squared_word_distances(curves.row(i));
  return bag_of_features_from_word_distances(d, levels, m_words, m_histogram);
}


CGAL_BOF_INLINE void Keyshape_quantizer::write(std::ostream& out) const
{
  internal::put_raw(out, std::uint64_t(m_words.centers.rows()));
  internal::put_raw(out, std::uint64_t(m_words.centers.cols()));
  out.write(reinterpret_cast<const char*>(m_words.centers.data()), std::streamsize(m_words.centers.size() * sizeof(double)));
  internal::put_raw(out, m_words.soft_bandwidth);
  internal::put_raw(out, m_words.dispersion);
  internal::put_raw(out, std::uint8_t(m_histogram.soft_assignment));
  internal::put_raw(out, std::uint64_t(m_histogram.number_of_level_bands));
  internal::put_raw(out, std::uint64_t(m_histogram.number_of_levels));
  internal::put_raw(out, std::uint8_t(m_histogram.normalization == Histogram_normalization::L1));
}

CGAL_BOF_INLINE void Keyshape_quantizer::read(std::istream& in)
{
  const char* what = "keyshape quantiser";
  std::uint64_t k = 0, d = 0, bands = 0, levels = 0;
  std::uint8_t soft = 0, l1 = 0;
  internal::get_raw(in, k, what);
  internal::get_raw(in, d, what);
  if(k < 1 || d < 1 || k > (std::uint64_t(1) << 20) || d > (std::uint64_t(1) << 20) || k * d > (std::uint64_t(1) << 26))
    throw Invalid_input("keyshape quantiser", "implausible word count or dimension (" + std::to_string(k) + " x " + std::to_string(d) + ")");
  Keyshape_vocabulary w;
  w.centers.resize(Eigen::Index(k), Eigen::Index(d));
  if(!in.read(reinterpret_cast<char*>(w.centers.data()), std::streamsize(k * d * sizeof(double))))
    throw Invalid_input("keyshape quantiser", "truncated state");
  internal::get_raw(in, w.soft_bandwidth, what);
  internal::get_raw(in, w.dispersion, what);
  internal::get_raw(in, soft, what);
  internal::get_raw(in, bands, what);
  internal::get_raw(in, levels, what);
  internal::get_raw(in, l1, what);
  if(!w.centers.allFinite() || !(w.soft_bandwidth > 0) || !std::isfinite(w.soft_bandwidth) || soft > 1 || l1 > 1 || bands < 1 ||
     levels < 1 || bands > 4096 || levels > 4096)
    throw Invalid_input("keyshape quantiser", "inconsistent state (words, bandwidth or histogram options)");
  m_words = std::move(w);
  m_histogram = Bag_of_features_options();
  m_histogram.soft_assignment = soft != 0;
  m_histogram.number_of_level_bands = std::size_t(bands);
  m_histogram.number_of_levels = std::size_t(levels);
  m_histogram.normalization = l1 ? Histogram_normalization::L1 : Histogram_normalization::NONE;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_BAG_OF_FEATURES_INTERNAL_CURVE_QUANTIZER_IMPL_H
