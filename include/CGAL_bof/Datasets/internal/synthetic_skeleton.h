// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_DATASETS_INTERNAL_SYNTHETIC_SKELETON_H
#define CGAL_BOF_DATASETS_INTERNAL_SYNTHETIC_SKELETON_H

// The skeletons of the synthetic classes (make_synthetic_dataset.h): a tree of rigid nodes, one
// joint per node with its axes and angle ranges, carrying capsules and ellipsoids, and the limb
// tips; rest pose x forward, y left, z up. Proportions are drawn per model from internal::Random.
// Included only by the implementation of make_synthetic_dataset().

#include <CGAL_bof/Datasets/make_synthetic_dataset.h>
#include <CGAL_bof/internal/random.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL_bof {
namespace internal {
namespace synthetic {

typedef Eigen::Vector3d Vec3;
typedef Eigen::Matrix3d Mat3;

constexpr double pi = 3.14159265358979323846;
inline double deg(double d) { return d * pi / 180.0; }

// The unit vector of a (the x axis for a = 0).
inline Vec3 normalized(const Vec3& a)
{
  const double n = a.norm();
  return n > 0 ? Vec3(a * (1.0 / n)) : Vec3(1, 0, 0);
}

// A unit vector orthogonal to the unit vector u.
inline Vec3 any_orthogonal(const Vec3& u)
{
  const Vec3 t = std::abs(u.x()) < 0.8 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  return normalized(u.cross(t));
}

// Rotation of `angle` radians around the unit axis `u` (Rodrigues).
inline Mat3 rotation(const Vec3& u, double angle)
{
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  Mat3 r;
  r << c + u.x() * u.x() * t, u.x() * u.y() * t - u.z() * s, u.x() * u.z() * t + u.y() * s,
       u.y() * u.x() * t + u.z() * s, c + u.y() * u.y() * t, u.y() * u.z() * t - u.x() * s,
       u.z() * u.x() * t - u.y() * s, u.z() * u.y() * t + u.x() * s, c + u.z() * u.z() * t;
  return r;
}

// ------------------------------------------------------------------ skeleton
// How the sign of a sampled joint angle is chosen.
enum Sign_mode
{
  FIXED_SIGN = 0, // the range is used as given
  RANDOM_SIGN,    // the magnitude is drawn in the range, the sign per joint
  LIMB_SIGN       // the magnitude is drawn in the range, one sign per limb (and axis slot)
};

struct Joint_axis
{
  Vec3 axis = Vec3::Zero();          // unit axis, in the rest frame
  double lo = 0, hi = 0; // range of the angle (radians)
  Sign_mode mode = FIXED_SIGN;
  bool wave = false;  // snake: angle = amplitude(limb) * sin(omega(limb) * index + phase(limb))
  bool stratified = false; // the fraction of the range is frac(0.618 pose + 0.15 u): poses spread over the range
};

struct Node
{
  int parent = -1;
  Vec3 pivot = Vec3::Zero();                   // rest position of the joint
  std::vector<Joint_axis> axes; // the joint rotation is the product of the axis rotations
  int limb = 0;                 // limb 0: the root body (rotated as a whole)
  int chain_index = 0;          // index along a wave chain
};

struct Primitive
{
  int node = 0;
  bool ellipsoid = false;
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();        // capsule: segment; ellipsoid: a = centre
  double ra = 0, rb = 0; // capsule radii at a and b
  Vec3 semi = Vec3::Zero();        // ellipsoid semi-axes along the rest-frame x, y, z axes
  double k = -1;    // blending radius with the union of the earlier primitives (< 0: the skeleton's)
};

struct Tip
{
  int node = 0;
  Vec3 origin = Vec3::Zero(), direction = Vec3::Zero(); // rest frame: a point inside, and the outward direction
  double radius = 0;      // local radius (step of the search)
};

struct Skeleton
{
  std::vector<Node> nodes;
  std::vector<Primitive> prims;
  std::vector<Tip> tips;
  double blend = 0.05; // smooth-union radius k
  int limbs = 1;

  int add_node(int parent, const Vec3& pivot, std::vector<Joint_axis> axes, int limb, int chain_index = 0)
  {
    Node n;
    n.parent = parent;
    n.pivot = pivot;
    n.axes = std::move(axes);
    n.limb = limb;
    n.chain_index = chain_index;
    nodes.push_back(n);
    limbs = (std::max)(limbs, limb + 1);
    return static_cast<int>(nodes.size()) - 1;
  }
  void capsule(int node, const Vec3& a, const Vec3& b, double ra, double rb, double k = -1)
  {
    Primitive p;
    p.node = node;
    p.k = k;
    p.a = a;
    p.b = b;
    p.ra = ra;
    p.rb = rb;
    prims.push_back(p);
  }
  void sphere(int node, const Vec3& c, double r, double k = -1) { capsule(node, c, c, r, r, k); }
  void ellipsoid(int node, const Vec3& c, const Vec3& semi, double k = -1)
  {
    Primitive p;
    p.node = node;
    p.k = k;
    p.ellipsoid = true;
    p.a = c;
    p.semi = semi;
    prims.push_back(p);
  }
  void tip(int node, const Vec3& origin, const Vec3& direction, double radius)
  {
    tips.push_back({node, origin, normalized(direction), radius});
  }
  // A chain of capsules from `start` along the unit directions `dirs`, one node per segment; the
  // joint of segment i is `joints[i]`. The last segment's end is a tip. The first segment blends
  // with the skeleton's radius, the next ones with 0.3 times their radius (a larger radius would
  // bulge the joints). Returns the last node.
  int chain(int parent, int limb, Vec3 start, const std::vector<Vec3>& dirs, const std::vector<double>& lengths,
            const std::vector<double>& radii, const std::vector<std::vector<Joint_axis>>& joints, bool tip_at_end = true)
  {
    int node = parent;
    for(std::size_t i = 0; i < dirs.size(); ++i)
    {
      node = add_node(node, start, joints[i], limb, static_cast<int>(i));
      const Vec3 end = start + normalized(dirs[i]) * lengths[i];
      capsule(node, start, end, radii[i], radii[i + 1], i == 0 ? -1.0 : 0.3 * (std::min)(radii[i], radii[i + 1]));
      start = end;
    }
    if(tip_at_end) tip(node, start, dirs.back(), radii.back());
    return node;
  }
};

inline Joint_axis axis(const Vec3& a, double lo_deg, double hi_deg, Sign_mode mode = FIXED_SIGN)
{
  Joint_axis j;
  j.axis = normalized(a);
  j.lo = deg(lo_deg);
  j.hi = deg(hi_deg);
  j.mode = mode;
  return j;
}
inline Joint_axis wave_axis(const Vec3& a)
{
  Joint_axis j;
  j.axis = normalized(a);
  j.wave = true;
  return j;
}

// Per-model proportion factors, in [0.9, 1.1].
struct Proportions
{
  Random& rng;
  double operator()() { return rng.uniform(0.9, 1.1); }
};

// ------------------------------------------------------------------ the classes (rest pose: x forward, y left, z up)
inline void build_quadruped(Skeleton& sk, Random& shape)
{
  Proportions f{shape};
  const double bl = f(), br = f(), ll = f(), lr = f(), nl = f(), tl = f(), hs = f(), tr = f();
  sk.blend = 0.05;
  const int root = sk.add_node(-1, Vec3(0, 0, 0), {}, 0);
  const double L = 0.55 * bl;
  sk.capsule(root, Vec3(-L, 0, 0), Vec3(L, 0, 0.02), 0.19 * br, 0.21 * br);
  sk.ellipsoid(root, Vec3(0.5 * L, 0, 0.02), Vec3(0.36 * bl, 0.2 * br, 0.23 * br));
  // legs: thigh, shin, paw
  int limb = 1;
  for(int side = -1; side <= 1; side += 2)
    for(int front = 0; front < 2; ++front)
    {
      const double x = front ? 0.85 * L : -0.85 * L;
      const double knee = front ? 1.0 : -1.0; // front knees bend backwards, hind ones forwards (about +y: backwards)
      const Vec3 hip(x, side * 0.11 * br, -0.06 * br);
      sk.chain(root, limb++, hip, {Vec3(0, 0, -1), Vec3(0, 0, -1), Vec3(1, 0, -0.3)},
               {0.42 * ll, 0.4 * ll, 0.12 * ll}, {0.09 * lr, 0.07 * lr, 0.052 * lr, 0.046 * lr},
               {{axis(Vec3(0, 1, 0), 10, 45, RANDOM_SIGN), axis(Vec3(1, 0, 0), 0, 15, RANDOM_SIGN)},
                {axis(Vec3(0, knee, 0), 20, 70)},
                {axis(Vec3(0, 1, 0), 0, 30, RANDOM_SIGN)}});
    }
  // neck and head
  const Vec3 neck0(0.8 * L, 0, 0.1 * br);
  const Vec3 ndir = normalized(Vec3(0.55, 0, 0.83));
  const int neck = sk.add_node(root, neck0, {axis(Vec3(0, 1, 0), 10, 45, RANDOM_SIGN), axis(Vec3(0, 0, 1), 20, 60, RANDOM_SIGN)}, limb);
  const Vec3 neck1 = neck0 + ndir * (0.42 * nl);
  sk.capsule(neck, neck0, neck1, 0.1 * br, 0.08 * br);
  const int head = sk.add_node(neck, neck1, {axis(Vec3(0, 1, 0), 0, 40, RANDOM_SIGN), axis(Vec3(0, 0, 1), 0, 40, RANDOM_SIGN)}, limb++, 1);
  const Vec3 skull = neck1 + Vec3(0.07 * hs, 0, 0.03 * hs);
  sk.ellipsoid(head, skull, Vec3(0.16 * hs, 0.12 * hs, 0.12 * hs));
  const Vec3 snout_end = skull + Vec3(0.24 * hs, 0, -0.04 * hs);
  sk.capsule(head, skull, snout_end, 0.07 * hs, 0.05 * hs);
  sk.tip(head, snout_end, snout_end - skull, 0.05 * hs);
  for(int side = -1; side <= 1; side += 2) // ears
  {
    const Vec3 e0 = skull + Vec3(-0.04 * hs, side * 0.06 * hs, 0.06 * hs);
    const Vec3 e1 = e0 + normalized(Vec3(-0.2, side * 0.35, 1)) * (0.13 * hs);
    sk.capsule(head, e0, e1, 0.04 * hs, 0.028 * hs, 0.02);
    sk.tip(head, e1, e1 - e0, 0.028 * hs);
  }
  // tail
  const Vec3 tail0(-0.85 * L, 0, 0.1 * br);
  sk.chain(root, limb++, tail0, {Vec3(-0.7, 0, 0.7), Vec3(-1, 0, 0.3), Vec3(-1, 0, 0)},
           {0.24 * tl, 0.18 * tl, 0.16 * tl}, {0.05 * tr, 0.042 * tr, 0.034 * tr, 0.028 * tr},
           {{axis(Vec3(0, 1, 0), 10, 50, RANDOM_SIGN), axis(Vec3(0, 0, 1), 10, 50, RANDOM_SIGN)},
            {axis(Vec3(0, 1, 0), 20, 50, LIMB_SIGN), axis(Vec3(0, 0, 1), 0, 30, LIMB_SIGN)},
            {axis(Vec3(0, 1, 0), 20, 50, LIMB_SIGN), axis(Vec3(0, 0, 1), 0, 30, LIMB_SIGN)}});
}

inline void build_humanoid(Skeleton& sk, Random& shape)
{
  Proportions f{shape};
  const double tl = f(), tr = f(), al = f(), ar = f(), ll = f(), lr = f(), hs = f();
  sk.blend = 0.04;
  const int pelvis = sk.add_node(-1, Vec3(0, 0, 0), {}, 0);
  sk.ellipsoid(pelvis, Vec3(0, 0, 0), Vec3(0.12 * tr, 0.17 * tr, 0.12 * tr));
  // legs
  int limb = 1;
  for(int side = -1; side <= 1; side += 2)
  {
    const Vec3 hip(0, side * 0.1 * tr, -0.04);
    sk.chain(pelvis, limb++, hip, {Vec3(0, 0, -1), Vec3(0, 0, -1), Vec3(1, 0, -0.25)},
             {0.45 * ll, 0.42 * ll, 0.15 * ll}, {0.085 * lr, 0.065 * lr, 0.05 * lr, 0.042 * lr, 0.04 * lr},
             {{axis(Vec3(0, 1, 0), 20, 70, RANDOM_SIGN), axis(Vec3(side, 0, 0), 0, 20)},
              {axis(Vec3(0, 1, 0), 20, 70)}, // the shin goes backwards
              {axis(Vec3(0, 1, 0), 0, 20, RANDOM_SIGN)}});
  }
  // torso (bends at the waist), head, arms
  const int torso = sk.add_node(pelvis, Vec3(0, 0, 0.08), {axis(Vec3(0, 1, 0), 0, 35, RANDOM_SIGN), axis(Vec3(0, 0, 1), 0, 40, RANDOM_SIGN)}, limb++);
  const double H = 0.5 * tl;
  sk.ellipsoid(torso, Vec3(0, 0, 0.1 + 0.5 * H), Vec3(0.12 * tr, 0.19 * tr, 0.32 * tl));
  sk.capsule(torso, Vec3(0, 0, 0.1), Vec3(0, 0, 0.1 + H), 0.12 * tr, 0.13 * tr);
  const Vec3 neck0(0, 0, 0.1 + H);
  const int head = sk.add_node(torso, neck0, {axis(Vec3(0, 1, 0), 0, 30, RANDOM_SIGN), axis(Vec3(0, 0, 1), 20, 60, RANDOM_SIGN)}, limb++);
  sk.capsule(head, neck0, neck0 + Vec3(0, 0, 0.12), 0.055 * tr, 0.05 * tr);
  const Vec3 skull = neck0 + Vec3(0.01, 0, 0.2 * hs);
  sk.ellipsoid(head, skull, Vec3(0.095 * hs, 0.085 * hs, 0.115 * hs));
  sk.tip(head, skull, Vec3(0, 0, 1), 0.1 * hs);
  for(int side = -1; side <= 1; side += 2)
  {
    const Vec3 shoulder(0, side * 0.2 * tr, 0.1 + 0.9 * H);
    const Vec3 d = normalized(Vec3(0, side * 0.5, -0.866));
    const Vec3 bend = normalized(d.cross(Vec3(1, 0, 0))); // a positive angle brings the forearm forward
    sk.chain(torso, limb++, shoulder, {d, d, d}, {0.3 * al, 0.27 * al, 0.1 * al},
             {0.055 * ar, 0.045 * ar, 0.036 * ar, 0.034 * ar, 0.032 * ar},
             {{axis(Vec3(0, 1, 0), 20, 70, RANDOM_SIGN), axis(Vec3(side, 0, 0), 0, 40)},
              {axis(bend, 20, 70)},
              {axis(bend, 0, 30, RANDOM_SIGN)}});
  }
}

inline void build_snake(Skeleton& sk, Random& shape)
{
  Proportions f{shape};
  const double len = f(), rad = f(), hs = f();
  sk.blend = 0.04;
  const double r = 0.095 * rad, seg = 0.15 * len;
  const int front = 7, back = 11;
  const int root = sk.add_node(-1, Vec3(0, 0, 0), {}, 0);
  sk.capsule(root, Vec3(-0.5 * seg, 0, 0), Vec3(0.5 * seg, 0, 0), r, r);
  const std::vector<Joint_axis> wave = {wave_axis(Vec3(0, 0, 1)), wave_axis(Vec3(0, 1, 0))};
  {
    std::vector<Vec3> dirs(front, Vec3(1, 0, 0));
    std::vector<double> lengths(front, seg), radii(front + 1, r);
    std::vector<std::vector<Joint_axis>> joints(front, wave);
    const int last = sk.chain(root, 1, Vec3(0.5 * seg, 0, 0), dirs, lengths, radii, joints, false);
    const Vec3 neck((0.5 + front) * seg, 0, 0);
    const int head = sk.add_node(last, neck, wave, 1, front);
    const Vec3 c = neck + Vec3(0.1 * hs, 0, 0);
    sk.ellipsoid(head, c, Vec3(0.16 * hs, 0.11 * hs, 0.08 * hs), 0.03);
    sk.tip(head, c, Vec3(1, 0, 0), 0.08 * hs);
  }
  {
    std::vector<Vec3> dirs(back, Vec3(-1, 0, 0));
    std::vector<double> lengths(back, seg), radii;
    for(int i = 0; i <= back; ++i) radii.push_back(r * (1.0 - 0.7 * i / double(back)));
    std::vector<std::vector<Joint_axis>> joints(back, wave);
    sk.chain(root, 2, Vec3(-0.5 * seg, 0, 0), dirs, lengths, radii, joints, true);
  }
}

inline void build_pliers(Skeleton& sk, Random& shape)
{
  Proportions f{shape};
  const double jl = f(), hl = f(), th = f(), jt = f();
  sk.blend = 0.03;
  // rest: the bars cross at 40 degrees; the joint adds -15..+25 (crossing angle 25..65 degrees)
  const double half = deg(20);
  const int root = sk.add_node(-1, Vec3(0, 0, 0), {}, 0);
  sk.ellipsoid(root, Vec3(0, 0, 0), Vec3(0.13 * th, 0.13 * th, 0.06 * th));
  Joint_axis opening = axis(Vec3(0, 0, 1), -15, 25);
  opening.stratified = true; // the only degree of freedom: successive poses spread over the range
  const int other = sk.add_node(root, Vec3(0, 0, 0), {opening}, 1);
  for(int bar = 0; bar < 2; ++bar)
  {
    const int node = bar == 0 ? root : other;
    const double s = bar == 0 ? 1.0 : -1.0;
    const Vec3 jaw_dir(std::cos(half), s * std::sin(half), 0);
    const Vec3 jaw_end = jaw_dir * (0.36 * jl);
    sk.capsule(node, Vec3(0, 0, 0), jaw_end, 0.07 * jt, 0.032 * jt);
    sk.tip(node, jaw_end, jaw_dir, 0.032 * jt);
    // the handle leaves the pivot on the other side and curves outwards
    Vec3 p(0, 0, 0), d = -jaw_dir;
    const Vec3 out(0, -s, 0);
    const double len[3] = {0.3 * hl, 0.36 * hl, 0.36 * hl};
    const double rad[4] = {0.07 * th, 0.058 * th, 0.052 * th, 0.05 * th};
    for(int i = 0; i < 3; ++i)
    {
      const Vec3 q = p + d * len[i];
      sk.capsule(node, p, q, rad[i], rad[i + 1], i == 0 ? -1.0 : 0.3 * rad[i + 1]);
      p = q;
      d = normalized(d + out * 0.14);
    }
    sk.tip(node, p, normalized(d - out * 0.14), rad[3]);
  }
}

inline void build_octopus(Skeleton& sk, Random& shape)
{
  Proportions f{shape};
  const double ms = f(), al = f(), ar = f();
  sk.blend = 0.05;
  const int root = sk.add_node(-1, Vec3(0, 0, 0), {}, 0);
  sk.sphere(root, Vec3(0, 0, 0), 0.24 * ms);
  sk.ellipsoid(root, Vec3(-0.08 * ms, 0, 0.38 * ms), Vec3(0.3 * ms, 0.27 * ms, 0.36 * ms));
  sk.tip(root, Vec3(-0.08 * ms, 0, 0.38 * ms), Vec3(-0.3, 0, 1), 0.3 * ms);
  for(int k = 0; k < 8; ++k)
  {
    const double phi = deg(22.5 + 45.0 * k);
    const Vec3 radial(std::cos(phi), std::sin(phi), 0);
    const Vec3 tangent(-std::sin(phi), std::cos(phi), 0);
    const Vec3 start = radial * (0.14 * ms) + Vec3(0, 0, -0.1 * ms);
    const Vec3 d = normalized(radial * 0.8 + Vec3(0, 0, -0.6));
    const Vec3 side = normalized(d.cross(tangent)); // in the (radial, z) plane, orthogonal to d
    sk.chain(root, 1 + k, start, {d, d, d, d}, {0.3 * al, 0.27 * al, 0.24 * al, 0.21 * al},
             {0.08 * ar, 0.065 * ar, 0.052 * ar, 0.04 * ar, 0.028 * ar},
             {{axis(tangent, 0, 40, RANDOM_SIGN), axis(side, 0, 20, RANDOM_SIGN)},
              {axis(tangent, 20, 50, LIMB_SIGN), axis(side, 0, 25, RANDOM_SIGN)},
              {axis(tangent, 20, 50, LIMB_SIGN), axis(side, 0, 25, RANDOM_SIGN)},
              {axis(tangent, 20, 50, LIMB_SIGN), axis(side, 0, 25, RANDOM_SIGN)}});
  }
}

inline void build_hand(Skeleton& sk, Random& shape)
{
  Proportions f{shape};
  const double pl = f(), pw = f(), fl = f(), fr = f(), tl = f();
  sk.blend = 0.03;
  const int root = sk.add_node(-1, Vec3(0, 0, 0), {}, 0);
  sk.ellipsoid(root, Vec3(0, 0, 0), Vec3(0.4 * pl, 0.36 * pw, 0.12 * pw));
  sk.capsule(root, Vec3(-0.3 * pl, 0, 0), Vec3(-0.8 * pl, 0, 0), 0.15 * pw, 0.14 * pw);
  sk.tip(root, Vec3(-0.8 * pl, 0, 0), Vec3(-1, 0, 0), 0.14 * pw);
  const double scale[4] = {0.93, 1.0, 0.95, 0.78};
  const double fan[4] = {10, 3, -4, -12};
  for(int i = 0; i < 4; ++i)
  {
    const double y = (0.29 - 0.195 * i) * pw;
    const Vec3 knuckle(0.34 * pl, y, 0.0);
    // metacarpal: squares the palm off
    sk.capsule(root, Vec3(-0.22 * pl, 0.8 * y, 0), knuckle, 0.1 * pw, 0.085 * pw);
    const Vec3 d(std::cos(deg(fan[i])), std::sin(deg(fan[i])), 0);
    const Vec3 flex = normalized((Vec3(0, 0, 1)).cross(d)); // a positive angle bends towards -z (palm side)
    const double s = scale[i] * fl, r = (i == 3 ? 0.88 : 1.0) * fr;
    sk.chain(root, 1 + i, knuckle, {d, d, d}, {0.4 * s, 0.26 * s, 0.19 * s},
             {0.07 * r, 0.064 * r, 0.059 * r, 0.054 * r},
             {{axis(flex, 10, 60), axis(Vec3(0, 0, 1), 0, 8, RANDOM_SIGN)},
              {axis(flex, 20, 70)},
              {axis(flex, 10, 45)}});
  }
  // thumb on the -y side, pointing forward-outward and slightly to the palm side
  const Vec3 base(-0.12 * pl, -0.28 * pw, -0.02);
  const Vec3 d = normalized(Vec3(0.55, -0.75, -0.2));
  const Vec3 flex = normalized((Vec3(0, 0, 1)).cross(d));
  sk.chain(root, 5, base, {d, d, d}, {0.3 * tl, 0.24 * tl, 0.19 * tl}, {0.09 * fr, 0.078 * fr, 0.07 * fr, 0.063 * fr},
           {{axis(Vec3(0, 0, 1), 10, 40, RANDOM_SIGN), axis(flex, 0, 30)},
            {axis(flex, 20, 60)},
            {axis(flex, 10, 50)}});
}

inline void build_bird(Skeleton& sk, Random& shape)
{
  Proportions f{shape};
  const double bs = f(), wl = f(), wr = f(), nl = f(), ll = f(), ts = f();
  sk.blend = 0.04;
  const int root = sk.add_node(-1, Vec3(0, 0, 0), {}, 0);
  sk.ellipsoid(root, Vec3(0, 0, 0), Vec3(0.42 * bs, 0.22 * bs, 0.23 * bs));
  int limb = 1;
  // neck and head with beak
  const Vec3 n0(0.3 * bs, 0, 0.1 * bs);
  const Vec3 n1 = n0 + normalized(Vec3(0.5, 0, 1)) * (0.25 * nl);
  const int neck = sk.add_node(root, n0, {axis(Vec3(0, 1, 0), 20, 50, RANDOM_SIGN), axis(Vec3(0, 0, 1), 0, 40, RANDOM_SIGN)}, limb);
  sk.capsule(neck, n0, n1, 0.09 * bs, 0.075 * bs);
  const int head = sk.add_node(neck, n1, {axis(Vec3(0, 1, 0), 0, 30, RANDOM_SIGN), axis(Vec3(0, 0, 1), 20, 60, RANDOM_SIGN)}, limb++, 1);
  const Vec3 hc = n1 + Vec3(0.04, 0, 0.03);
  sk.sphere(head, hc, 0.11 * bs);
  const Vec3 beak = hc + Vec3(0.25 * bs, 0, -0.03);
  sk.capsule(head, hc + Vec3(0.06, 0, 0), beak, 0.055 * bs, 0.02 * bs);
  sk.tip(head, beak, Vec3(1, 0, -0.1), 0.02 * bs);
  // wings: three segments, each with a flat feather blade behind it
  for(int side = -1; side <= 1; side += 2)
  {
    const Vec3 shoulder(0.08 * bs, side * 0.16 * bs, 0.1 * bs);
    const Vec3 d(0, side, 0);
    const double len[3] = {0.32 * wl, 0.3 * wl, 0.26 * wl};
    const double rad[4] = {0.055 * wr, 0.045 * wr, 0.035 * wr, 0.025 * wr};
    int node = root;
    Vec3 p = shoulder;
    for(int s = 0; s < 3; ++s)
    {
      std::vector<Joint_axis> j;
      if(s == 0) j = {axis(Vec3(1, 0, 0), 20, 70, RANDOM_SIGN), axis(Vec3(0, 0, 1), 0, 20, RANDOM_SIGN)};
      else j = {axis(Vec3(0, 0, -side), 20, 60), axis(Vec3(1, 0, 0), 0, 20, RANDOM_SIGN)};
      node = sk.add_node(node, p, j, limb, s);
      const Vec3 q = p + d * len[s];
      sk.capsule(node, p, q, rad[s], rad[s + 1]);
      const double chord = (0.16 - 0.03 * s) * wl;
      sk.ellipsoid(node, p + d * (0.5 * len[s]) + Vec3(-0.7 * chord, 0, 0),
                   Vec3(chord, 0.62 * len[s], 0.028 * wr), 0.02);
      p = q;
    }
    sk.tip(node, p, d, rad[3]);
    ++limb;
  }
  // forked tail: two flat feathers
  const Vec3 t0(-0.35 * bs, 0, 0.03);
  const int tail = sk.add_node(root, t0, {axis(Vec3(0, 1, 0), 0, 35, RANDOM_SIGN), axis(Vec3(0, 0, 1), 0, 25, RANDOM_SIGN)}, limb++);
  sk.ellipsoid(tail, t0 + Vec3(-0.08 * ts, 0, 0), Vec3(0.12 * ts, 0.1 * ts, 0.04 * ts));
  for(int side = -1; side <= 1; side += 2)
  {
    const Vec3 d = normalized(Vec3(-1, side * 0.3, 0));
    const Vec3 q0 = t0 + Vec3(-0.1 * ts, 0, 0), q1 = q0 + d * (0.3 * ts);
    sk.capsule(tail, q0, q1, 0.04 * ts, 0.022 * ts, 0.02);
    sk.tip(tail, q1, d, 0.022 * ts);
  }
  // legs
  for(int side = -1; side <= 1; side += 2)
  {
    const Vec3 hip(0.02, side * 0.1 * bs, -0.12 * bs);
    sk.chain(root, limb++, hip, {Vec3(0, 0, -1), Vec3(0, 0, -1), Vec3(1, 0, 0)}, {0.2 * ll, 0.2 * ll, 0.12 * ll},
             {0.055 * bs, 0.035, 0.028, 0.026, 0.024},
             {{axis(Vec3(0, 1, 0), 20, 60, RANDOM_SIGN)}, {axis(Vec3(0, 1, 0), 20, 70)}, {axis(Vec3(0, 1, 0), 0, 30, RANDOM_SIGN)}});
  }
}

inline Skeleton build_skeleton(Synthetic_class c, Random& shape)
{
  Skeleton sk;
  switch(c)
  {
  case Synthetic_class::QUADRUPED: build_quadruped(sk, shape); break;
  case Synthetic_class::HUMANOID: build_humanoid(sk, shape); break;
  case Synthetic_class::SNAKE: build_snake(sk, shape); break;
  case Synthetic_class::PLIERS: build_pliers(sk, shape); break;
  case Synthetic_class::OCTOPUS: build_octopus(sk, shape); break;
  case Synthetic_class::HAND: build_hand(sk, shape); break;
  case Synthetic_class::BIRD: build_bird(sk, shape); break;
  }
  return sk;
}


} // namespace synthetic
} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_DATASETS_INTERNAL_SYNTHETIC_SKELETON_H
