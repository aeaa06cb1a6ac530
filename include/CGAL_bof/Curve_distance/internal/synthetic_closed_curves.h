// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CURVE_DISTANCE_INTERNAL_SYNTHETIC_CLOSED_CURVES_H
#define CGAL_BOF_CURVE_DISTANCE_INTERNAL_SYNTHETIC_CLOSED_CURVES_H

// Deterministic synthetic closed curves in R³ for the curve-distance example, tests and
// benchmark: smooth Fourier curves c(t) = Σ_k a_k cos 2πkt + b_k sin 2πkt, t ∈ [0, 1), in
// families that resemble the level curves of articulated shapes (near-circular, slightly
// non-planar limb sections; elongated and bent loops around a body), plus a trefoil knot, and
// random smooth circle diffeomorphisms.

#include <CGAL_bof/Closed_curve_3.h>
#include <CGAL_bof/Curve_distance/internal/resample_closed_polyline.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace CGAL_bof {
namespace internal {

struct Fourier_closed_curve
{
  std::vector<Eigen::Vector3d> a, b; // coefficients of cos / sin 2πkt, k = 1..K

  Eigen::Vector3d point(double t) const
  {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for(std::size_t k = 0; k < std::max(a.size(), b.size()); ++k)
    {
      const double w = 2 * 3.14159265358979323846 * double(k + 1) * t;
      if(k < a.size()) p += std::cos(w) * a[k];
      if(k < b.size()) p += std::sin(w) * b[k];
    }
    return p;
  }

  // T samples c(γ(j/T)), not normalised.
  template <class Gamma>
  Closed_curve_3::Samples sample(std::size_t T, const Gamma& gamma) const
  {
    Closed_curve_3::Samples x(3, Eigen::Index(T));
    for(std::size_t j = 0; j < T; ++j) x.col(Eigen::Index(j)) = point(gamma(double(j) / double(T)));
    return x;
  }
  Closed_curve_3::Samples sample(std::size_t T) const
  {
    return sample(T, [](double t) { return t; });
  }

  // The curve resampled uniformly in arc length (from 32 T points), centred, unit length.
  Closed_curve_3 closed_curve(std::size_t T) const
  {
    const std::size_t n = 32 * T;
    std::vector<Eigen::Vector3d> p(n);
    for(std::size_t i = 0; i < n; ++i) p[i] = point(double(i) / double(n));
    return resample_closed_polyline(p, T, "synthetic curve");
  }
};

inline Fourier_closed_curve ellipse_curve(double rx, double ry, double bend = 0)
{
  Fourier_closed_curve c;
  c.a = {Eigen::Vector3d(rx, 0, 0), Eigen::Vector3d(0, 0, bend)};
  c.b = {Eigen::Vector3d(0, ry, 0), Eigen::Vector3d::Zero()};
  return c;
}

// (2,3) torus knot, genuinely non-planar.
inline Fourier_closed_curve trefoil_curve()
{
  // x = sin t + 2 sin 2t, y = cos t − 2 cos 2t, z = −sin 3t
  Fourier_closed_curve c;
  c.a = {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, -2, 0), Eigen::Vector3d(0, 0, 0)};
  c.b = {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(0, 0, -1)};
  return c;
}

inline Eigen::Matrix3d random_rotation(std::mt19937& rng)
{
  std::normal_distribution<double> n(0, 1);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  return q.toRotationMatrix();
}

// A smooth random loop: ellipse (rx, ry) with harmonics 2..K of relative amplitude `wobble`,
// out-of-plane harmonics 1..3 of relative amplitude `lift`, and a saddle bend.
inline Fourier_closed_curve random_loop(std::mt19937& rng, double rx, double ry, double wobble, double lift,
                                        double bend, int K = 5)
{
  std::normal_distribution<double> n(0, 1);
  Fourier_closed_curve c = ellipse_curve(rx, ry);
  c.a.resize(std::size_t(K), Eigen::Vector3d::Zero());
  c.b.resize(std::size_t(K), Eigen::Vector3d::Zero());
  const double r = 0.5 * (rx + ry);
  for(int k = 2; k <= K; ++k)
  {
    const double s = wobble * r / double(k * k);
    c.a[std::size_t(k - 1)] += s * Eigen::Vector3d(n(rng), n(rng), 0);
    c.b[std::size_t(k - 1)] += s * Eigen::Vector3d(n(rng), n(rng), 0);
  }
  for(int k = 1; k <= 3 && k <= K; ++k)
  {
    c.a[std::size_t(k - 1)][2] += lift * r * n(rng) / double(k);
    c.b[std::size_t(k - 1)][2] += lift * r * n(rng) / double(k);
  }
  if(K >= 2) c.a[1][2] += bend * r;
  return c;
}

// Level-curve-like families: 0 = limb section (near circular, slightly non-planar),
// 1 = elongated / bent body loop, 2 = generic smooth random curve.
inline Fourier_closed_curve random_level_curve(std::mt19937& rng, int family)
{
  std::uniform_real_distribution<double> u(0, 1);
  switch(family)
  {
    case 0: return random_loop(rng, 1.0, 1.0 + 0.4 * u(rng), 0.15 * u(rng), 0.06 * u(rng), 0.05 * u(rng));
    case 1: return random_loop(rng, 1.0, 1.5 + 1.5 * u(rng), 0.25 * u(rng), 0.1 * u(rng), 0.4 * u(rng));
    default: return random_loop(rng, 1.0, 1.0 + u(rng), 0.6, 0.3, 0.3 * u(rng), 6);
  }
}

// A random orientation-preserving circle diffeomorphism γ(t) = t + offset +
// Σ_k α_k sin(2πk t + φ_k)/(2πk), γ(t+1) = γ(t) + 1, γ' = 1 + Σ α_k cos(·) ≥ 1 − strength > 0.
struct Random_circle_diffeomorphism
{
  std::vector<double> alpha, phase;
  double offset = 0;

  Random_circle_diffeomorphism(std::mt19937& rng, double strength, double offset_ = 0, int K = 3) : offset(offset_)
  {
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<double> w(static_cast<std::size_t>(K));
    double sum = 0;
    for(double& x : w) sum += (x = u(rng) + 0.1);
    for(int k = 0; k < K; ++k)
    {
      alpha.push_back(strength * w[std::size_t(k)] / sum);
      phase.push_back(2 * 3.14159265358979323846 * u(rng));
    }
  }
  double operator()(double t) const
  {
    double g = t + offset;
    for(std::size_t k = 0; k < alpha.size(); ++k)
    {
      const double w = 2 * 3.14159265358979323846 * double(k + 1);
      g += alpha[k] * (std::sin(w * t + phase[k]) - std::sin(phase[k])) / w;
    }
    return g;
  }
};

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_CURVE_DISTANCE_INTERNAL_SYNTHETIC_CLOSED_CURVES_H
