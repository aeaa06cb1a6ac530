// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_SPECTRAL_DISTANCES_H
#define CGAL_BOF_SPECTRAL_SPECTRAL_DISTANCES_H

/// \file spectral_distances.h
/// Spectral distances: models of the concept `SpectralDistance`, spectral embeddings, and
/// distances from a set of source vertices to all vertices in O(n·k) per source.
///
/// A `SpectralDistance` is defined by a weight w(λ): the embedding of a vertex x is
/// `E(x) = (w(λ_i) φ_i(x))_{i = 2..k}` and the distance is `d(x, y) = ‖E(x) − E(y)‖₂`.
/// The first eigenpair (λ_1 = 0, constant φ_1) is always skipped: its term vanishes for every
/// distance below. With the eigenbasis of a unit-area mesh (`normalize_area`, default) times are
/// in units of area and every distance is invariant to the scale of the input mesh.
/// | model | w(λ) | distance |
/// |---|---|---|
/// | `Commute_time_distance` | 1/√λ | commute time, seed eq. 2 (Qiu & Hancock's vol(G) factor dropped) |
/// | `Diffusion_distance(t)` | e^{−λt} | diffusion distance ‖K(t,x,·) − K(t,y,·)‖_{L²}, seed eq. 1 (the factor 2 of e^{−2λt} in d² is kept, not absorbed in t) |
/// | `Biharmonic_distance` | 1/λ | biharmonic distance (Lipman, Rustamov, Funkhouser 2010) |
/// Truncation: the commute-time distance of a smooth surface diverges logarithmically with k
/// (2-D Green's function); truncated to k pairs it is finite with a nearly constant offset, so
/// compare shapes only with the same k.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Spectral/Laplace_beltrami_eigenbasis.h>
#include <CGAL_bof/internal/check_finite.h>

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofSpectral
/// Commute-time distance: w(λ) = 1/√λ.
///
/// \cgalModels `SpectralDistance`
struct Commute_time_distance
{
  /// The weight of an eigenpair of eigenvalue `lambda`.
  double weight(double lambda) const { return 1.0 / std::sqrt(lambda); }
};

/// \ingroup PkgCGAL_bofSpectral
/// Diffusion distance at time t: w(λ) = e^{−λt}.
///
/// \cgalModels `SpectralDistance`
struct Diffusion_distance
{
  /// The diffusion time (in units of area for a unit-area basis).
  double time;
  /// Diffusion distance at time `t`.
  explicit Diffusion_distance(double t) : time(t) {}
  /// The weight of an eigenpair of eigenvalue `lambda`.
  double weight(double lambda) const { return std::exp(-lambda * time); }
};

/// \ingroup PkgCGAL_bofSpectral
/// Biharmonic distance: w(λ) = 1/λ.
///
/// \cgalModels `SpectralDistance`
struct Biharmonic_distance
{
  /// The weight of an eigenpair of eigenvalue `lambda`.
  double weight(double lambda) const { return 1.0 / lambda; }
};

/// \ingroup PkgCGAL_bofSpectral
/// The embedding of the vertices of a mesh by a `SpectralDistance`: row `r` is `E(vertex r)`.
class Spectral_embedding
{
public:
  /// Row-major storage, so that the coordinates of one vertex are contiguous.
  typedef Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Matrix;

  /// An empty embedding.
  Spectral_embedding() = default;

  /// The embedding of `basis` by `distance`, with the eigenpairs `2..k` (the first is skipped).
  template <class SpectralDistance>
  Spectral_embedding(const Laplace_beltrami_eigenbasis& basis, const SpectralDistance& distance)
  {
    const Eigen::Index n = static_cast<Eigen::Index>(basis.number_of_vertices());
    const Eigen::Index k = static_cast<Eigen::Index>(basis.size());
    m_coordinates.resize(n, k > 1 ? k - 1 : 0);
    for(Eigen::Index i = 1; i < k; ++i)
    {
      const double w = distance.weight(basis.eigenvalue(static_cast<std::size_t>(i)));
      if(!std::isfinite(w))
        internal::check_finite(w, "spectral embedding", "the weight of eigenpair " + std::to_string(i) + " (0-based;" +
                                                            " eigenvalue " + std::to_string(basis.eigenvalue(static_cast<std::size_t>(i))) + ")");
      m_coordinates.col(i - 1) = w * basis.eigenvectors().col(i);
    }
    internal::debug_check_finite(m_coordinates, "spectral embedding", "a coordinate (vertex row, eigenpair)");
  }

  /// Number of vertices.
  std::size_t number_of_vertices() const { return static_cast<std::size_t>(m_coordinates.rows()); }
  /// Dimension of the embedding (`k − 1`).
  std::size_t dimension() const { return static_cast<std::size_t>(m_coordinates.cols()); }
  /// The coordinates, one row per vertex.
  const Matrix& coordinates() const { return m_coordinates; }

  /// The distance between the vertex rows `x` and `y`.
  double distance(std::size_t x, std::size_t y) const
  {
    return (m_coordinates.row(static_cast<Eigen::Index>(x)) - m_coordinates.row(static_cast<Eigen::Index>(y))).norm();
  }

  /// The distances from the vertex row `source` to every vertex, in `out` (size n).
  void distances_from(std::size_t source, Eigen::VectorXd& out) const;

  /// The vertex row farthest from `source` (smallest row on ties).
  std::size_t farthest_from(std::size_t source) const;

private:
  Matrix m_coordinates;
};

/// \ingroup PkgCGAL_bofSpectral
/// Distances by `distance` from each vertex row of `sources` to every vertex: column `j` of the
/// result (n × |sources|) holds the distances from `sources[j]`. O(n·k) per source.
template <class SpectralDistance>
Eigen::MatrixXd distances_from_sources(const Laplace_beltrami_eigenbasis& basis, const SpectralDistance& distance,
                                       const std::vector<std::size_t>& sources)
{
  const Spectral_embedding e(basis, distance);
  Eigen::MatrixXd d(static_cast<Eigen::Index>(basis.number_of_vertices()), static_cast<Eigen::Index>(sources.size()));
  Eigen::VectorXd col;
  for(std::size_t j = 0; j < sources.size(); ++j)
  {
    e.distances_from(sources[j], col);
    d.col(static_cast<Eigen::Index>(j)) = col;
  }
  internal::check_finite(d, "spectral distances", "the distance (vertex row, source)");
  return d;
}

/// \ingroup PkgCGAL_bofSpectral
/// The time range of the heat kernel signature of Sun, Ovsjanikov & Guibas (2009) for a basis:
/// `[4 ln 10 / λ_k, 4 ln 10 / λ_2]`.
CGAL_BOF_INLINE std::pair<double, double> heat_kernel_signature_time_range(const Laplace_beltrami_eigenbasis& basis);

/// \ingroup PkgCGAL_bofSpectral
/// `m` times spaced logarithmically over `[t_min, t_max]` (both included; `m ≥ 2`).
CGAL_BOF_INLINE std::vector<double> logarithmic_times(double t_min, double t_max, std::size_t m);

/// \ingroup PkgCGAL_bofSpectral
/// Heat kernel signatures of every vertex at the given times: entry (r, j) is `K(t_j, r, r)`,
/// divided by the heat trace `Σ_i e^{−λ_i t_j}` when `normalize_by_trace` (the scale-normalised
/// HKS of Sun et al.). O(n·k) per time.
CGAL_BOF_INLINE Eigen::MatrixXd heat_kernel_signatures(const Laplace_beltrami_eigenbasis& basis,
                                                       const std::vector<double>& times,
                                                       bool normalize_by_trace = true);

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Spectral/internal/spectral_distances_impl.h>
#endif

#endif // CGAL_BOF_SPECTRAL_SPECTRAL_DISTANCES_H
