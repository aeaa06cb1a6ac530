// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_DATASETS_INTERNAL_SYNTHETIC_SHAPE_H
#define CGAL_BOF_DATASETS_INTERNAL_SYNTHETIC_SHAPE_H

// A posed synthetic shape (make_synthetic_dataset.h): the skeleton's joints bent (angles drawn
// limb by limb with rejection of colliding limbs) and rotated, and the implicit function
// f = smooth union of the approximate signed distances of its primitives (f < 0 inside).

#include <CGAL_bof/Datasets/internal/synthetic_skeleton.h>
#include <CGAL_bof/internal/random.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL_bof {
namespace internal {
namespace synthetic {

// Uniformly distributed rotation (Shoemake's quaternion from three uniforms).
inline Mat3 random_rotation(Random& rng)
{
  const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const double w = a * std::sin(2 * pi * u2), x = a * std::cos(2 * pi * u2);
  const double y = b * std::sin(2 * pi * u3), z = b * std::cos(2 * pi * u3);
  Mat3 r = Mat3::Identity();
  r(0, 0) = 1 - 2 * (y * y + z * z); r(0, 1) = 2 * (x * y - z * w);     r(0, 2) = 2 * (x * z + y * w);
  r(1, 0) = 2 * (x * y + z * w);     r(1, 1) = 1 - 2 * (x * x + z * z); r(1, 2) = 2 * (y * z - x * w);
  r(2, 0) = 2 * (x * z - y * w);     r(2, 1) = 2 * (y * z + x * w);     r(2, 2) = 1 - 2 * (x * x + y * y);
  return r;
}


// ------------------------------------------------------------------ posed shape and implicit function
struct Posed_primitive
{
  bool ellipsoid = false;
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();             // capsule segment / ellipsoid centre (a)
  double ra = 0, rb = 0; // capsule radii
  Mat3 R = Mat3::Identity();                // ellipsoid orientation (columns: its axes)
  Vec3 semi = Vec3::Zero();
  double k = 0.05; // blending radius
  // bounding sphere (capsules)
  Vec3 centre = Vec3::Zero();
  double bound = 0;
  // capsule: b - a and 1 / |b - a|^2 (0 for a sphere); ellipsoid: largest / smallest semi-axis
  Vec3 ab = Vec3::Zero();
  double inv_l2 = 0, ratio = 1;
  // capsule approximation (clearance tests)
  Vec3 ca = Vec3::Zero(), cb = Vec3::Zero();
  double cra = 0, crb = 0, rmin = 0;
};

inline void finish(Posed_primitive& p)
{
  if(!p.ellipsoid)
  {
    p.centre = (p.a + p.b) * 0.5;
    p.bound = 0.5 * (p.b - p.a).norm() + (std::max)(p.ra, p.rb);
    p.ca = p.a;
    p.cb = p.b;
    p.cra = p.ra;
    p.crb = p.rb;
    p.rmin = (std::min)(p.ra, p.rb);
    p.ab = p.b - p.a;
    const double l2 = p.ab.dot(p.ab);
    p.inv_l2 = l2 > 0 ? 1.0 / l2 : 0.0;
  }
  else
  {
    // capsule along the longest axis with the middle semi-axis as radius (conservative)
    const double s[3] = {p.semi.x(), p.semi.y(), p.semi.z()};
    int imax = 0;
    for(int i = 1; i < 3; ++i)
      if(s[i] > s[imax]) imax = i;
    const int o1 = (imax + 1) % 3, o2 = (imax + 2) % 3;
    const double mid = (std::max)(s[o1], s[o2]);
    const Vec3 ax(p.R(0, imax), p.R(1, imax), p.R(2, imax));
    p.ca = p.a - ax * (s[imax] - mid);
    p.cb = p.a + ax * (s[imax] - mid);
    p.cra = p.crb = mid;
    p.rmin = (std::min)({s[0], s[1], s[2]});
    p.centre = p.a;
    p.bound = s[imax];
    p.ratio = s[imax] / p.rmin;
  }
}

inline double smooth_min(double a, double b, double k)
{
  const double h = (std::max)(k - std::abs(a - b), 0.0) / k;
  return (std::min)(a, b) - h * h * k * 0.25;
}

struct Posed_shape
{
  std::vector<Posed_primitive> prims;
  std::vector<Vec3> tip_origin, tip_dir;
  std::vector<double> tip_radius;
  double k = 0.05;

  double primitive_value(const Posed_primitive& q, const Vec3& p) const
  {
    if(!q.ellipsoid)
    {
      double t = (p - q.a).dot(q.ab) * q.inv_l2;
      t = (std::min)(1.0, (std::max)(0.0, t));
      return (p - (q.a + q.ab * t)).norm() - (q.ra + t * (q.rb - q.ra));
    }
    const Vec3 l = q.R.transpose() * (p - q.a);
    const Vec3 u(l.x() / q.semi.x(), l.y() / q.semi.y(), l.z() / q.semi.z());
    const Vec3 v(u.x() / q.semi.x(), u.y() / q.semi.y(), u.z() / q.semi.z());
    const double k0 = u.norm(), k1 = v.norm();
    if(k1 <= 0) return -(std::min)({q.semi.x(), q.semi.y(), q.semi.z()});
    return k0 * (k0 - 1.0) / k1;
  }

  double value(const Vec3& p) const
  {
    // Primitives whose value is certainly at least f + k are skipped: smin would return f.
    // Lower bounds: |p - centre| - bound for a capsule; (|p - c| - s_max) s_min / s_max for an
    // ellipsoid (outside its bounding sphere).
    double f = primitive_value(prims.front(), p);
    for(std::size_t i = 1; i < prims.size(); ++i)
    {
      const Posed_primitive& q = prims[i];
      const Vec3 e = p - q.centre;
      const double d2 = e.dot(e);
      const double reach = q.ellipsoid ? (std::max)(q.bound, q.bound + (f + q.k) * q.ratio) : f + q.k + q.bound;
      if(reach <= 0 || d2 >= reach * reach) continue;
      f = smooth_min(f, primitive_value(q, p), q.k);
    }
    return f;
  }

  // First crossing of f = 0 on the ray o + t d, t in (0, tmax], by marching then bisection.
  bool ray_crossing(const Vec3& o, const Vec3& d, double step, double tmax, Vec3& out) const
  {
    double t0 = 0, t1 = step;
    if(value(o) >= 0) return false;
    while(value(o + d * t1) < 0)
    {
      t0 = t1;
      t1 += step;
      if(t1 > tmax) return false;
    }
    for(int i = 0; i < 60; ++i)
    {
      const double tm = 0.5 * (t0 + t1);
      if(value(o + d * tm) < 0) t0 = tm;
      else t1 = tm;
    }
    out = o + d * (0.5 * (t0 + t1));
    return true;
  }
};

// Closest points of segments [p1,q1], [p2,q2] (Ericson, Real-Time Collision Detection, 5.1.9):
// returns the squared distance and the parameters s, t.
inline double segment_segment(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2, double& s, double& t)
{
  const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.dot(d1), e = d2.dot(d2), f = d2.dot(r);
  const double eps = 1e-18;
  if(a <= eps && e <= eps)
  {
    s = t = 0;
    return r.dot(r);
  }
  if(a <= eps)
  {
    s = 0;
    t = (std::min)(1.0, (std::max)(0.0, f / e));
  }
  else
  {
    const double c = d1.dot(r);
    if(e <= eps)
    {
      t = 0;
      s = (std::min)(1.0, (std::max)(0.0, -c / a));
    }
    else
    {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 0 ? (std::min)(1.0, (std::max)(0.0, (b * f - c * e) / denom)) : 0.0;
      t = (b * s + f) / e;
      if(t < 0)
      {
        t = 0;
        s = (std::min)(1.0, (std::max)(0.0, -c / a));
      }
      else if(t > 1)
      {
        t = 1;
        s = (std::min)(1.0, (std::max)(0.0, (b - c) / a));
      }
    }
  }
  const Vec3 c1 = p1 + d1 * s, c2 = p2 + d2 * t;
  return (c1 - c2).dot(c1 - c2);
}

// Gap between the capsule approximations of two primitives (negative when they overlap).
inline double clearance(const Posed_primitive& u, const Posed_primitive& v)
{
  double s, t;
  const double d2 = segment_segment(u.ca, u.cb, v.ca, v.cb, s, t);
  return std::sqrt(d2) - (u.cra + s * (u.crb - u.cra)) - (v.cra + t * (v.crb - v.cra));
}

inline double clearance_threshold(const Posed_primitive& u, const Posed_primitive& v, double k)
{
  return 1.2 * k + 0.25 * (std::min)(u.rmin, v.rmin);
}

// Rigid transform of a node: x -> W x + t.
struct Transform
{
  Mat3 W = Mat3::Identity();
  Vec3 t = Vec3::Zero();
  Vec3 apply(const Vec3& x) const { return W * x + t; }
};

inline Posed_primitive pose_primitive(const Primitive& p, const Transform& T)
{
  Posed_primitive q;
  q.ellipsoid = p.ellipsoid;
  q.k = p.k;
  q.a = T.apply(p.a);
  if(p.ellipsoid)
  {
    q.R = T.W;
    q.semi = p.semi;
  }
  else
  {
    q.b = T.apply(p.b);
    q.ra = p.ra;
    q.rb = p.rb;
  }
  finish(q);
  return q;
}

// Samples a pose (joint angles limb by limb with rejection, then a global rotation) and returns
// the posed shape; the rest pose (all angles 0, no rotation) when `rest_pose`.
inline Posed_shape pose_skeleton(const Skeleton& sk, Random& rng, std::size_t pose_index, bool rest_pose = false)
{
  const std::size_t nn = sk.nodes.size(), np = sk.prims.size();
  // rest pose: which primitive pairs touch (they are allowed to touch in every pose)
  std::vector<Transform> rest(nn);
  std::vector<Posed_primitive> rest_prims(np);
  for(std::size_t i = 0; i < np; ++i) rest_prims[i] = pose_primitive(sk.prims[i], rest[sk.prims[i].node]);
  std::vector<char> touching(np * np, 0);
  for(std::size_t i = 0; i < np; ++i)
    for(std::size_t j = i + 1; j < np; ++j)
      if(clearance(rest_prims[i], rest_prims[j]) < clearance_threshold(rest_prims[i], rest_prims[j], sk.blend))
        touching[i * np + j] = touching[j * np + i] = 1;
  std::vector<std::vector<std::size_t>> prims_of_node(nn);
  for(std::size_t i = 0; i < np; ++i) prims_of_node[sk.prims[i].node].push_back(i);

  const Mat3 G = rest_pose ? Mat3::Identity() : random_rotation(rng);
  std::vector<Transform> T(nn);
  std::vector<Posed_primitive> posed(np);
  std::vector<char> placed(np, 0);
  auto place_node = [&](std::size_t n, const Mat3& J) {
    const Node& node = sk.nodes[n];
    if(node.parent < 0)
    {
      T[n].W = G * J;
      T[n].t = Vec3(0, 0, 0) - T[n].W * node.pivot;
    }
    else
    {
      const Transform& P = T[node.parent];
      T[n].W = P.W * J;
      T[n].t = P.apply(node.pivot) - T[n].W * node.pivot;
    }
    for(std::size_t i : prims_of_node[n]) posed[i] = pose_primitive(sk.prims[i], T[n]);
  };

  const int max_attempts = 60;
  for(int limb = 0; limb < sk.limbs; ++limb)
  {
    std::vector<std::size_t> limb_nodes;
    for(std::size_t n = 0; n < nn; ++n)
      if(sk.nodes[n].limb == limb) limb_nodes.push_back(n);
    std::vector<std::size_t> limb_prims;
    for(std::size_t n : limb_nodes)
      for(std::size_t i : prims_of_node[n]) limb_prims.push_back(i);
    for(int attempt = 0; attempt <= max_attempts; ++attempt)
    {
      // after half of the attempts, the angles shrink towards the rest pose (always valid)
      const double shrink = attempt == max_attempts || rest_pose ? 0.0
                            : attempt < max_attempts / 2 ? 1.0
                                                         : 1.0 - double(attempt - max_attempts / 2) / (max_attempts / 2);
      double limb_sign[4];
      for(double& s : limb_sign) s = rng.sign();
      double amp[2], omega[2], phase[2];
      for(int a = 0; a < 2; ++a)
      {
        amp[a] = a == 0 ? deg(rng.uniform(25, 45)) : deg(rng.uniform(5, 20));
        omega[a] = 2 * pi / (a == 0 ? rng.uniform(7, 12) : rng.uniform(6, 14));
        phase[a] = rng.uniform(0, 2 * pi);
      }
      for(std::size_t n : limb_nodes)
      {
        const Node& node = sk.nodes[n];
        Mat3 J = Mat3::Identity();
        for(std::size_t a = 0; a < node.axes.size(); ++a)
        {
          const Joint_axis& ax = node.axes[a];
          double angle;
          if(ax.wave)
            angle = amp[a % 2] * std::sin(omega[a % 2] * node.chain_index + phase[a % 2]);
          else
          {
            if(ax.stratified)
            {
              const double golden = 0.6180339887498949;
              const double t = golden * double(pose_index % 1000003) + 0.15 * rng.uniform();
              angle = ax.lo + (ax.hi - ax.lo) * (t - std::floor(t));
            }
            else
              angle = rng.uniform(ax.lo, ax.hi);
            if(ax.mode == RANDOM_SIGN) angle *= rng.sign();
            else if(ax.mode == LIMB_SIGN) angle *= limb_sign[a % 4];
          }
          J = J * rotation(ax.axis, shrink * angle);
        }
        place_node(n, J);
      }
      bool ok = true;
      for(std::size_t i : limb_prims)
      {
        for(std::size_t j = 0; j < np && ok; ++j)
        {
          if(j == i || touching[i * np + j]) continue;
          const bool in_limb = sk.nodes[sk.prims[j].node].limb == limb;
          if(!placed[j] && !in_limb) continue;
          if(clearance(posed[i], posed[j]) < clearance_threshold(posed[i], posed[j], sk.blend)) ok = false;
        }
        if(!ok) break;
      }
      if(ok) break;
    }
    for(std::size_t i : limb_prims) placed[i] = 1;
  }

  Posed_shape shape;
  shape.prims = posed;
  shape.k = sk.blend;
  for(Posed_primitive& q : shape.prims)
    if(q.k <= 0) q.k = sk.blend;
  for(const Tip& t : sk.tips)
  {
    shape.tip_origin.push_back(T[t.node].apply(t.origin));
    shape.tip_dir.push_back(normalized(T[t.node].W * t.direction));
    shape.tip_radius.push_back(t.radius);
  }
  return shape;
}


} // namespace synthetic
} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_DATASETS_INTERNAL_SYNTHETIC_SHAPE_H
