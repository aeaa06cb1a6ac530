// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_VOCABULARY_INTERNAL_BUILD_KEYSHAPE_VOCABULARY_IMPL_H
#define CGAL_BOF_VOCABULARY_INTERNAL_BUILD_KEYSHAPE_VOCABULARY_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Vocabulary/build_keyshape_vocabulary.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Vocabulary/build_keyshape_vocabulary.h>

#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/check_finite.h>
#include <CGAL_bof/internal/parallel_for.h>
#include <CGAL_bof/internal/random.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE Closed_curve_3 normalized_curve(Srv_matrix x)
{
  const Eigen::Vector3d mean = x.rowwise().mean();
  x.colwise() -= mean;
  double l = 0;
  for(Eigen::Index j = 0; j < x.cols(); ++j) l += (x.col((j + 1) % x.cols()) - x.col(j)).norm();
  if(l > 0) x /= l;
  Closed_curve_3 c(std::move(x));
  c.length = l;
  return c;
}

CGAL_BOF_INLINE Srv_matrix unflatten(const Eigen::VectorXd& v)
{
  const Eigen::Index T = v.size() / 3;
  Srv_matrix q(3, T);
  for(Eigen::Index j = 0; j < T; ++j)
    for(int k = 0; k < 3; ++k) q(k, j) = v[3 * j + k];
  return q;
}

CGAL_BOF_INLINE void principal_axes(const Row_matrix& X, Eigen::Index d, Eigen::VectorXd& mean, Eigen::MatrixXd& axes)
{
  mean = X.colwise().mean().transpose();
  const Eigen::MatrixXd C = (X.rowwise() - mean.transpose()).transpose() * (X.rowwise() - mean.transpose()) / double(X.rows());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(C);
  d = std::min<Eigen::Index>(d, C.rows());
  axes.resize(C.rows(), d);
  for(Eigen::Index i = 0; i < d; ++i)
  {
    Eigen::VectorXd a = es.eigenvectors().col(C.rows() - 1 - i);
    Eigen::Index big = 0;
    a.cwiseAbs().maxCoeff(&big);
    if(a[big] < 0) a = -a;
    axes.col(i) = a;
  }
}

CGAL_BOF_INLINE double median_of(std::vector<double> v)
{
  if(v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

CGAL_BOF_INLINE Keyshape_vocabulary build_keyshape_vocabulary_of_pointers(const std::vector<const Closed_curve_3*>& cs,
                                                                          const Curve_tangent_embedding& embedding,
                                                                          const Keyshape_vocabulary_options& o)
{
  if(cs.empty()) throw Invalid_input("vocabulary", "no curve to build a vocabulary from");
  Keyshape_vocabulary voc;
  voc.method = o.method;
  const int K = o.number_of_keyshapes;
  const int restarts = o.number_of_restarts;
  const int iterations = o.number_of_iterations;
  const Eigen::Index pca = o.pca_dimension;
  const std::uint64_t seed = o.seed;
  const std::size_t threads = o.number_of_threads;
  voc.size_weight = o.size_weight;
  voc.level_weight = o.level_weight;
  if(K < 0 || (K == 0 && o.method == Clustering_method::ELASTIC_KMEDOIDS))
    throw Invalid_input("vocabulary", K < 0 ? "number_of_keyshapes must not be negative"
                                            : "number_of_keyshapes = 0 (no words) is for the k-means methods");
  voc.embedding.mean = embedding.mean;
  voc.embedding.distance = embedding.distance;
  voc.embedding.aligner = embedding.aligner;

  if(voc.method == Clustering_method::ELASTIC_KMEDOIDS && embedding.aligner)
    throw Invalid_input("vocabulary", "the elastic k-medoids take the distance of Elastic_closed_curve_distance; a curve aligner "
                                      "of one's own is for the tangent k-means");
  if(voc.method == Clustering_method::ELASTIC_KMEDOIDS)
  {
    // PAM-style alternating k-medoids on a sample of the curves.
    const std::size_t sample_size = o.karcher_sample_size;
    std::vector<std::size_t> idx(cs.size());
    for(std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    const std::size_t m = std::min(sample_size == 0 ? cs.size() : sample_size, cs.size());
    internal::Random rng(internal::Random::derive(seed, 0x6d65646fULL));
    for(std::size_t i = 0; i < m; ++i) std::swap(idx[i], idx[i + static_cast<std::size_t>(rng.below(cs.size() - i))]);
    idx.resize(m);
    std::sort(idx.begin(), idx.end());
    std::vector<Srv_matrix> q(m);
    for(std::size_t i = 0; i < m; ++i) q[i] = srv_of_closed_curve(*cs[idx[i]]);
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));
    internal::parallel_for(m, threads, [&](std::size_t i) {
      Elastic_alignment_workspace ws;
      for(std::size_t j = i + 1; j < m; ++j)
        D(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = embedding.distance.distance(q[i], q[j], ws);
    });
    D = D.triangularView<Eigen::StrictlyUpper>().toDenseMatrix() + D.triangularView<Eigen::StrictlyUpper>().transpose().toDenseMatrix();
    internal::check_finite(D, "vocabulary", "an elastic distance between sample curves (curve, curve)");
    const int k = std::min<int>(K, static_cast<int>(m));
    std::vector<int> best_medoids;
    double best_cost = std::numeric_limits<double>::infinity();
    for(int r = 0; r < std::max(1, restarts); ++r)
    {
      internal::Random rr(internal::Random::derive(seed, 1000 + static_cast<std::uint64_t>(r)));
      // k-means++ seeding on D
      std::vector<int> med = {static_cast<int>(rr.below(m))};
      std::vector<double> dist(m, std::numeric_limits<double>::infinity());
      while(static_cast<int>(med.size()) < k)
      {
        double total = 0;
        for(std::size_t i = 0; i < m; ++i)
        {
          dist[i] = std::min(dist[i], D(static_cast<Eigen::Index>(i), med.back()) * D(static_cast<Eigen::Index>(i), med.back()));
          total += dist[i];
        }
        double t = rr.uniform() * total, acc = 0;
        std::size_t pick = m - 1;
        for(std::size_t i = 0; i < m; ++i)
        {
          acc += dist[i];
          if(acc >= t && dist[i] > 0) { pick = i; break; }
        }
        med.push_back(static_cast<int>(pick));
      }
      std::vector<int> label(m, 0);
      double cost = 0;
      for(int it = 0; it < iterations; ++it)
      {
        cost = 0;
        for(std::size_t i = 0; i < m; ++i)
        {
          int bk = 0;
          for(int c = 1; c < k; ++c)
            if(D(static_cast<Eigen::Index>(i), med[c]) < D(static_cast<Eigen::Index>(i), med[bk])) bk = c;
          label[i] = bk;
          cost += D(static_cast<Eigen::Index>(i), med[bk]) * D(static_cast<Eigen::Index>(i), med[bk]);
        }
        bool changed = false;
        for(int c = 0; c < k; ++c)
        {
          int best = med[c];
          double bs = std::numeric_limits<double>::infinity();
          for(std::size_t i = 0; i < m; ++i)
          {
            if(label[i] != c) continue;
            double s = 0;
            for(std::size_t j = 0; j < m; ++j)
              if(label[j] == c) s += D(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) * D(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
            if(s < bs) { bs = s; best = static_cast<int>(i); }
          }
          if(best != med[c]) { med[c] = best; changed = true; }
        }
        if(!changed) break;
      }
      if(cost < best_cost) { best_cost = cost; best_medoids = med; }
    }
    std::vector<double> nearest;
    for(std::size_t i = 0; i < m; ++i)
    {
      double b = std::numeric_limits<double>::infinity();
      for(int c : best_medoids) b = std::min(b, D(static_cast<Eigen::Index>(i), c));
      nearest.push_back(b);
    }
    voc.soft_bandwidth = std::max(1e-9, internal::median_of(nearest));
    voc.dispersion = best_cost;
    for(int c : best_medoids)
    {
      voc.medoids.push_back(q[static_cast<std::size_t>(c)]);
      voc.keyshapes.push_back(*cs[idx[static_cast<std::size_t>(c)]]);
    }
    return voc;
  }

  // k-means methods: raw vectors, PCA, extra coordinates, k-means.
  internal::Row_matrix raw;
  if(voc.method == Clustering_method::TANGENT_KMEANS)
  {
    if(embedding.vectors.rows() != static_cast<Eigen::Index>(cs.size()))
      throw Invalid_input("vocabulary", "the tangent embedding does not belong to these curves");
    raw = embedding.vectors;
  }
  else
  {
    const Eigen::Index T = static_cast<Eigen::Index>(cs[0]->size());
    raw.resize(static_cast<Eigen::Index>(cs.size()), 3 * T);
    for(std::size_t i = 0; i < cs.size(); ++i)
    {
      if(static_cast<Eigen::Index>(cs[i]->size()) != T) throw Invalid_input("vocabulary", "curves with different numbers of samples");
      raw.row(static_cast<Eigen::Index>(i)) = Keyshape_vocabulary::literal_vector(*cs[i]).transpose();
    }
  }
  // Before the PCA, which would spread one NaN to every curve.
  internal::check_finite(raw, "vocabulary", "an entry of the vector of a training curve (curve, entry)");
  if(pca > 0 && pca < raw.cols()) internal::principal_axes(raw, pca, voc.pca_mean, voc.pca_axes);
  {
    internal::Row_matrix shape = voc.pca_axes.cols() > 0 ? internal::Row_matrix((raw.rowwise() - voc.pca_mean.transpose()) * voc.pca_axes)
                                                         : internal::Row_matrix(raw.rowwise() - raw.colwise().mean());
    voc.shape_spread = std::sqrt(shape.squaredNorm() / double(std::max<Eigen::Index>(1, shape.rows())));
    if(!(voc.shape_spread > 0)) voc.shape_spread = 1;
  }
  {
    double s = 0, s2 = 0, l = 0, l2 = 0;
    for(const Closed_curve_3* c : cs)
    {
      const double x = voc.log_size(*c);
      s += x;
      s2 += x * x;
      l += c->level;
      l2 += double(c->level) * c->level;
    }
    const double n = double(cs.size());
    voc.size_mean = s / n;
    voc.size_std = std::sqrt(std::max(1e-24, s2 / n - voc.size_mean * voc.size_mean));
    voc.level_mean = l / n;
    voc.level_std = std::sqrt(std::max(1e-24, l2 / n - voc.level_mean * voc.level_mean));
  }
  voc.training_features = voc.project_rows(raw, cs);
  // k-means assigns a NaN row to word 0 without a trace.
  internal::check_finite(voc.training_features, "vocabulary", "a word-space coordinate of the training curves (curve, coordinate)");
  if(K == 0) return voc; // the embedding and the coordinates only: a quantiser of one's own learns the words
  internal::Kmeans_result km = internal::kmeans(voc.training_features, K, restarts, iterations, seed, threads);
  voc.centers = std::move(km.centers);
  voc.training_words = std::move(km.labels);
  voc.dispersion = km.inertia;
  std::vector<double> nearest(static_cast<std::size_t>(voc.training_features.rows()));
  for(Eigen::Index i = 0; i < voc.training_features.rows(); ++i)
    nearest[static_cast<std::size_t>(i)] =
        std::sqrt((voc.training_features.row(i) - voc.centers.row(voc.training_words[static_cast<std::size_t>(i)])).squaredNorm());
  voc.soft_bandwidth = std::max(1e-9, internal::median_of(nearest));
  internal::check_finite(voc.centers, "vocabulary", "a coordinate of the word centres (word, coordinate)");
  internal::check_finite(voc.soft_bandwidth, "vocabulary", "the soft-assignment bandwidth");

  // Keyshapes as curves.
  const Eigen::Index d = voc.pca_axes.cols() > 0 ? voc.pca_axes.cols() : raw.cols();
  for(Eigen::Index k = 0; k < voc.centers.rows(); ++k)
  {
    const Eigen::VectorXd c = voc.centers.row(k).head(d).transpose();
    const Eigen::VectorXd v = voc.pca_axes.cols() > 0 ? Eigen::VectorXd(voc.pca_axes * c + voc.pca_mean) : c;
    if(voc.method == Clustering_method::TANGENT_KMEANS)
      voc.keyshapes.push_back(internal::normalized_curve(srv_to_curve(srv_exp_map(embedding.mean, internal::unflatten(v)))));
    else
      voc.keyshapes.push_back(internal::normalized_curve(internal::unflatten(v)));
    internal::check_finite(voc.keyshapes.back().samples(), "vocabulary", "a sample of a keyshape (coordinate, sample)");
  }
  return voc;
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_VOCABULARY_INTERNAL_BUILD_KEYSHAPE_VOCABULARY_IMPL_H
