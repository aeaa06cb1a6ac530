// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_BAG_OF_FEATURES_INTERNAL_COMPUTE_BAG_OF_FEATURES_IMPL_H
#define CGAL_BOF_BAG_OF_FEATURES_INTERNAL_COMPUTE_BAG_OF_FEATURES_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Bag_of_features/compute_bag_of_features.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Bag_of_features/compute_bag_of_features.h>

#include <CGAL_bof/internal/check_finite.h>

#include <cmath>
#include <string>

namespace CGAL_bof {

CGAL_BOF_INLINE Eigen::VectorXd bag_of_features_from_word_distances(const std::vector<Eigen::VectorXd>& squared_distances,
                                                                    const std::vector<int>& levels,
                                                                    const Keyshape_vocabulary& vocabulary,
                                                                    const Bag_of_features_options& o)
{
  const Eigen::Index K = static_cast<Eigen::Index>(vocabulary.size());
  Eigen::VectorXd h = Eigen::VectorXd::Zero(K * static_cast<Eigen::Index>(o.number_of_level_bands));
  for(std::size_t i = 0; i < squared_distances.size(); ++i)
  {
    // The hard vote (an argmin) would hide a NaN.
    if(!squared_distances[i].allFinite())
      internal::check_finite(squared_distances[i], "bag of features",
                             "the squared distance of curve " + std::to_string(i) + " to a word");
    const Eigen::Index offset = static_cast<Eigen::Index>(o.band(levels[i])) * K;
    if(o.soft_assignment)
      h.segment(offset, K) += vocabulary.soft_weights(squared_distances[i]);
    else
    {
      Eigen::Index k = 0;
      squared_distances[i].minCoeff(&k);
      h[offset + k] += 1;
    }
  }
  if(o.normalization == Histogram_normalization::L1 && !squared_distances.empty()) h /= double(squared_distances.size());
  internal::check_finite(h, "bag of features", "a bin of the histogram");
  return h;
}

CGAL_BOF_INLINE Eigen::VectorXd bag_of_features_from_features(const internal::Row_matrix& features, const std::vector<int>& levels,
                                                              const Keyshape_vocabulary& vocabulary,
                                                              const Bag_of_features_options& o)
{
  std::vector<Eigen::VectorXd> d(static_cast<std::size_t>(features.rows()));
  for(Eigen::Index i = 0; i < features.rows(); ++i) d[static_cast<std::size_t>(i)] = vocabulary.squared_word_distances(features.row(i));
  return bag_of_features_from_word_distances(d, levels, vocabulary, o);
}

CGAL_BOF_INLINE Eigen::VectorXd apply_tf_idf(std::vector<Eigen::VectorXd>& histograms)
{
  if(histograms.empty()) return Eigen::VectorXd();
  const Eigen::Index n = histograms.front().size();
  for(std::size_t i = 0; i < histograms.size(); ++i)
  {
    if(histograms[i].size() != n)
      throw Invalid_input("tf-idf", "histogram " + std::to_string(i) + " has " + std::to_string(histograms[i].size()) +
                                        " bins, histogram 0 has " + std::to_string(n));
    if(!histograms[i].allFinite())
      throw Invalid_input("tf-idf", "histogram " + std::to_string(i) + " has a NaN or infinite bin");
  }
  Eigen::VectorXd df = Eigen::VectorXd::Zero(n);
  for(const auto& h : histograms)
  {
    const double threshold = 0.05 * h.mean();
    for(Eigen::Index k = 0; k < n; ++k)
      if(h[k] > threshold) df[k] += 1;
  }
  Eigen::VectorXd w(n);
  for(Eigen::Index k = 0; k < n; ++k) w[k] = df[k] > 0 ? std::log(double(histograms.size()) / df[k]) : 0.0;
  for(auto& h : histograms) h = h.cwiseProduct(w);
  return w;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_BAG_OF_FEATURES_INTERNAL_COMPUTE_BAG_OF_FEATURES_IMPL_H
