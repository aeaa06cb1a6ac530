// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CURVE_DISTANCE_INTERNAL_SYNTHETIC_CLOSED_CURVES_H
#define CGAL_BOF_CURVE_DISTANCE_INTERNAL_SYNTHETIC_CLOSED_CURVES_H

// Deterministic synthetic closed curves in R³ for the curve-distance example, tests and
// benchmark: smooth Fourier curves c(t) = Σ_k a_k cos 2πkt + b_k sin 2πkt, t ∈ [0, 1), in
// families that resemble the level curves of articulated shapes (near-circular, slightly
// non-planar limb sections; elongated and bent loops around a body), plus a trefoil knot, and
// random smooth circle diffeomorphisms. Random draws come from internal::Random, in a fixed order
// (never two draws in one argument list, whose evaluation order C++ leaves unspecified), so the
// curves are the same with every compiler and standard library.

#include <CGAL_bof/Closed_curve_3.h>
#include <CGAL_bof/Curve_distance/internal/resample_closed_polyline.h>
#include <CGAL_bof/internal/random.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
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

inline Eigen::Matrix3d random_rotation(Random& rng)
{
  const double w = rng.normal(), x = rng.normal(), y = rng.normal(), z = rng.normal();
  Eigen::Quaterniond q(w, x, y, z);
  q.normalize();
  return q.toRotationMatrix();
}

// A smooth random loop: ellipse (rx, ry) with harmonics 2..K of relative amplitude `wobble`,
// out-of-plane harmonics 1..3 of relative amplitude `lift`, and a saddle bend.
inline Fourier_closed_curve random_loop(Random& rng, double rx, double ry, double wobble, double lift,
                                        double bend, int K = 5)
{
  Fourier_closed_curve c = ellipse_curve(rx, ry);
  c.a.resize(std::size_t(K), Eigen::Vector3d::Zero());
  c.b.resize(std::size_t(K), Eigen::Vector3d::Zero());
  const double r = 0.5 * (rx + ry);
  for(int k = 2; k <= K; ++k)
  {
    const double s = wobble * r / double(k * k);
    const double a0 = rng.normal(), a1 = rng.normal(), b0 = rng.normal(), b1 = rng.normal();
    c.a[std::size_t(k - 1)] += s * Eigen::Vector3d(a0, a1, 0);
    c.b[std::size_t(k - 1)] += s * Eigen::Vector3d(b0, b1, 0);
  }
  for(int k = 1; k <= 3 && k <= K; ++k)
  {
    c.a[std::size_t(k - 1)][2] += lift * r * rng.normal() / double(k);
    c.b[std::size_t(k - 1)][2] += lift * r * rng.normal() / double(k);
  }
  if(K >= 2) c.a[1][2] += bend * r;
  return c;
}

// Level-curve-like families: 0 = limb section (near circular, slightly non-planar),
// 1 = elongated / bent body loop, 2 = generic smooth random curve.
inline Fourier_closed_curve random_level_curve(Random& rng, int family)
{
  const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform(), u4 = rng.uniform();
  switch(family)
  {
    case 0: return random_loop(rng, 1.0, 1.0 + 0.4 * u1, 0.15 * u2, 0.06 * u3, 0.05 * u4);
    case 1: return random_loop(rng, 1.0, 1.5 + 1.5 * u1, 0.25 * u2, 0.1 * u3, 0.4 * u4);
    default: return random_loop(rng, 1.0, 1.0 + u1, 0.6, 0.3, 0.3 * u2, 6);
  }
}

// A random orientation-preserving circle diffeomorphism γ(t) = t + offset +
// Σ_k α_k sin(2πk t + φ_k)/(2πk), γ(t+1) = γ(t) + 1, γ' = 1 + Σ α_k cos(·) ≥ 1 − strength > 0.
struct Random_circle_diffeomorphism
{
  std::vector<double> alpha, phase;
  double offset = 0;

  Random_circle_diffeomorphism(Random& rng, double strength, double offset_ = 0, int K = 3) : offset(offset_)
  {
    std::vector<double> w(static_cast<std::size_t>(K));
    double sum = 0;
    for(double& x : w) sum += (x = rng.uniform() + 0.1);
    for(int k = 0; k < K; ++k)
    {
      alpha.push_back(strength * w[std::size_t(k)] / sum);
      phase.push_back(2 * 3.14159265358979323846 * rng.uniform());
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
