// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_VOCABULARY_INTERNAL_KEYSHAPE_VOCABULARY_IMPL_H
#define CGAL_BOF_VOCABULARY_INTERNAL_KEYSHAPE_VOCABULARY_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Vocabulary/Keyshape_vocabulary.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Vocabulary/Keyshape_vocabulary.h>

#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/check_finite.h>

#include <string>

namespace CGAL_bof {

CGAL_BOF_INLINE Eigen::RowVectorXd Keyshape_vocabulary::features(const Closed_curve_3& c, Elastic_alignment_workspace& ws) const
{
  if(method == Clustering_method::ELASTIC_KMEDOIDS)
    throw Invalid_input("vocabulary", "an elastic k-medoids vocabulary has no word-space coordinates");
  Eigen::VectorXd v;
  raw_vector(c, v, ws);
  return project(v, c);
}

CGAL_BOF_INLINE internal::Row_matrix Keyshape_vocabulary::features_of_pointers(const std::vector<const Closed_curve_3*>& cs,
                                                                               std::size_t threads,
                                                                               const internal::Progress_function& progress) const
{
  internal::Row_matrix raw;
  if(method == Clustering_method::TANGENT_KMEANS)
    raw = embedding.embed_all(cs, threads, progress);
  else
  {
    raw.resize(static_cast<Eigen::Index>(cs.size()), 3 * static_cast<Eigen::Index>(cs.empty() ? 0 : cs[0]->size()));
    for(std::size_t i = 0; i < cs.size(); ++i) raw.row(static_cast<Eigen::Index>(i)) = literal_vector(*cs[i]).transpose();
  }
  internal::Row_matrix y = project_rows(raw, cs);
  internal::check_finite(y, "vocabulary", "a word-space coordinate (curve, coordinate)");
  return y;
}

CGAL_BOF_INLINE Eigen::VectorXd Keyshape_vocabulary::squared_word_distances(const Closed_curve_3& c,
                                                                            Elastic_alignment_workspace& ws) const
{
  if(method == Clustering_method::ELASTIC_KMEDOIDS)
  {
    const Srv_matrix q = srv_of_closed_curve(c);
    Eigen::VectorXd d(static_cast<Eigen::Index>(medoids.size()));
    for(std::size_t k = 0; k < medoids.size(); ++k)
    {
      const double x = embedding.distance.distance(medoids[k], q, ws);
      d[static_cast<Eigen::Index>(k)] = x * x;
    }
    internal::check_finite(d, "vocabulary", "the squared distance of a curve to a word", "curve");
    return d;
  }
  return squared_word_distances(features(c, ws));
}

CGAL_BOF_INLINE Eigen::VectorXd Keyshape_vocabulary::squared_word_distances(const Eigen::RowVectorXd& y) const
{
  Eigen::VectorXd d = (centers.rowwise() - y).rowwise().squaredNorm();
  internal::check_finite(d, "vocabulary", "the squared distance of a curve to a word", "curve");
  return d;
}

CGAL_BOF_INLINE std::size_t Keyshape_vocabulary::nearest(const Closed_curve_3& c) const
{
  Elastic_alignment_workspace ws;
  Eigen::Index k = 0;
  squared_word_distances(c, ws).minCoeff(&k);
  return static_cast<std::size_t>(k);
}

CGAL_BOF_INLINE Eigen::VectorXd Keyshape_vocabulary::soft_weights(const Eigen::VectorXd& squared_distances) const
{
  const double m = squared_distances.minCoeff();
  Eigen::VectorXd w = (-(squared_distances.array() - m) / (2 * soft_bandwidth * soft_bandwidth)).exp().matrix();
  return w / w.sum();
}

CGAL_BOF_INLINE void Keyshape_vocabulary::weights(const Closed_curve_3& c, Eigen::VectorXd& out) const
{
  Elastic_alignment_workspace ws;
  out = soft_weights(squared_word_distances(c, ws));
}

CGAL_BOF_INLINE void Keyshape_vocabulary::raw_vector(const Closed_curve_3& c, Eigen::VectorXd& v,
                                                     Elastic_alignment_workspace& ws) const
{
  if(method == Clustering_method::TANGENT_KMEANS)
  {
    v.resize(3 * embedding.number_of_samples());
    embedding.embed(c, v.data(), ws);
  }
  else
    v = literal_vector(c);
}

CGAL_BOF_INLINE Eigen::VectorXd Keyshape_vocabulary::literal_vector(const Closed_curve_3& c)
{
  Eigen::VectorXd v(3 * static_cast<Eigen::Index>(c.size()));
  for(std::size_t j = 0; j < c.size(); ++j)
    for(int k = 0; k < 3; ++k) v[3 * static_cast<Eigen::Index>(j) + k] = c.samples()(k, static_cast<Eigen::Index>(j));
  return v;
}

CGAL_BOF_INLINE Eigen::RowVectorXd Keyshape_vocabulary::project(const Eigen::VectorXd& v, const Closed_curve_3& c) const
{
  const Eigen::Index d = pca_axes.cols() > 0 ? pca_axes.cols() : v.size();
  const Eigen::Index extra = (size_weight != 0 ? 1 : 0) + (level_weight != 0 ? 1 : 0);
  Eigen::RowVectorXd y(d + extra);
  if(pca_axes.cols() > 0) y.head(d) = (pca_axes.transpose() * (v - pca_mean)).transpose();
  else y.head(d) = v.transpose();
  Eigen::Index e = d;
  if(size_weight != 0) y[e++] = size_weight * shape_spread * (log_size(c) - size_mean) / size_std;
  if(level_weight != 0) y[e++] = level_weight * shape_spread * (double(c.level) - level_mean) / level_std;
  return y;
}

CGAL_BOF_INLINE internal::Row_matrix Keyshape_vocabulary::project_rows(const internal::Row_matrix& raw,
                                                                       const std::vector<const Closed_curve_3*>& cs) const
{
  const Eigen::Index d = pca_axes.cols() > 0 ? pca_axes.cols() : raw.cols();
  const Eigen::Index extra = (size_weight != 0 ? 1 : 0) + (level_weight != 0 ? 1 : 0);
  internal::Row_matrix Y(raw.rows(), d + extra);
  if(pca_axes.cols() > 0) Y.leftCols(d) = (raw.rowwise() - pca_mean.transpose()) * pca_axes;
  else Y.leftCols(d) = raw;
  for(Eigen::Index i = 0; i < raw.rows(); ++i)
  {
    Eigen::Index e = d;
    const Closed_curve_3& c = *cs[static_cast<std::size_t>(i)];
    if(size_weight != 0) Y(i, e++) = size_weight * shape_spread * (log_size(c) - size_mean) / size_std;
    if(level_weight != 0) Y(i, e++) = level_weight * shape_spread * (double(c.level) - level_mean) / level_std;
  }
  return Y;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_VOCABULARY_INTERNAL_KEYSHAPE_VOCABULARY_IMPL_H
