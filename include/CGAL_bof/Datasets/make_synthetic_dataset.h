// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_DATASETS_MAKE_SYNTHETIC_DATASET_H
#define CGAL_BOF_DATASETS_MAKE_SYNTHETIC_DATASET_H

/// \file make_synthetic_dataset.h
/// The embedded default dataset of CGAL_bof: a synthetic non-rigid benchmark that the library
/// generates itself (DESIGN.md §3), with no download and no data in the repository.
///
/// **Classes.** Seven classes of articulated shapes (`Synthetic_class`), told apart by the topology
/// of their limbs (the numbers of extremities are all different):
/// | class | shape | extremities |
/// |---|---|---|
/// | `quadruped` | body, neck + head with snout and two ears, four 3-segment legs, 3-segment tail | 8 |
/// | `humanoid` | pelvis, torso bending at the waist, head, two 3-segment arms, two 3-segment legs | 5 |
/// | `snake` | a chain of 19 segments, head, tapering tail | 2 |
/// | `pliers` | two bars crossing at a pivot: short jaws, long curved handles | 4 |
/// | `octopus` | mantle + head, eight 4-segment tapering arms | 9 |
/// | `hand` | palm, wrist stub, four 3-phalanx fingers and a 3-segment thumb | 6 |
/// | `bird` | body, neck + head + beak, two 3-segment feathered wings, forked tail, two legs | 7 |
/// `doc/fig/synthetic_dataset.png` shows one model of each class.
///
/// **How a model is built.** Each class is a tree of rigid nodes (a skeleton with one joint per
/// node) carrying primitives: tapered capsules (a segment with a linearly interpolated radius) and
/// ellipsoids. The shape is the implicit surface `f = 0` of the smooth union of their (approximate)
/// signed distance functions, `f = smin(...smin(smin(d_1, d_2), d_3)..., d_n)` with the polynomial
/// smooth minimum `smin_k(a, b) = min(a, b) - max(k - |a - b|, 0)² / (4k)`, `f < 0` inside; `k` is
/// a per-class blending radius where a limb meets the body, and 0.3 times the limb radius between
/// consecutive segments of a limb (so that joints do not bulge). The surface is meshed with CGAL's
/// Surface_mesher (`CGAL::Surface_mesher_generator` with `CGAL::Manifold_tag`,
/// `CGAL::Implicit_surface_3`, `CGAL::Surface_mesh_default_criteria_3` with a 30° angle bound, a
/// radius bound chosen for the target vertex count and a distance bound of a quarter of it), in a
/// Delaunay triangulation whose vertices and cells carry time stamps (see Determinism). The initial
/// points of the refinement are not random: they are the points of the surface found by bisection
/// on six rays from the axis of every primitive and on the limb tips, so that every limb is seen by
/// the mesher. The triangles are read out of the complex in the order of the triangulation,
/// oriented consistently by a breadth-first traversal, and all flipped if the signed volume is
/// negative (outward normals).
///
/// **What varies.** Per model (`model_index`): every group of limb lengths and every group of limb
/// thicknesses is scaled by an independent factor in [0.9, 1.1] (left and right limbs share their
/// factors). Per pose (`pose_index`, by default the model index): every joint is bent within its
/// range — the main joints of legs, arms, fingers, necks, wings and arm segments by 20° to 70°, with
/// smaller secondary rotations (abduction, twist); snake segments follow a serpentine wave (turning
/// angle per joint of amplitude 25°–45°, wavelength 7–12 segments, random phase, plus a vertical
/// wave of 5°–20°); the pliers open from 25° to 65° (pose `i` at the fraction frac(0.618 i + 0.15 u)
/// of the range, so that successive poses differ) — and the whole model is rotated by a uniformly
/// random rotation. Bones are rigid, so limb lengths are kept and the articulation is
/// near-isometric: only the blended regions around the joints stretch or shrink (the area of a
/// model changes by about 1% between poses, up to 5% for the folding wings of the bird).
/// `pose_index = synthetic_rest_pose` gives the unposed skeleton.
///
/// **Validity.** Poses are sampled limb by limb with rejection: primitives that are apart in the
/// rest pose must stay apart by more than 1.2 times the blending radius plus a quarter of their
/// radius, so that no limb fuses with another one (which would create a handle); after 30 rejected
/// draws the angles shrink towards the rest pose, which is valid by construction. Every mesh is then
/// checked: closed, every edge shared by exactly two consistently oriented triangles, every vertex a
/// single fan (2-manifold), one connected component, Euler characteristic 2 (genus 0), every limb
/// tip within two radius bounds of a vertex. A restricted-Delaunay surface mesh (a subcomplex of a
/// 3D Delaunay triangulation) has no self-intersection. A mesh failing a check is regenerated once
/// with a radius bound 0.8 times smaller, then with another pose drawn from the same stream (at most
/// 4 poses). With the default classes every model of seeds 1, 2 and 3 (and the 140 models of seed 1
/// with 20 models per class) passed at the first meshing; `stats.tsv` records the counts.
///
/// **Size and time.** About 2500 vertices per model by default (`target_number_of_vertices`):
/// after each meshing the radius bound is rescaled by √(n / target) until the vertex count is within
/// [0.75, 1.35] × target (at most 5 meshings; the closest valid mesh is kept). The default set
/// (7 classes × 6 models, seed 1, release preset) has 2233 / 2493 / 2983 vertices (min / median /
/// max) and takes 10.6 s of CPU on a 2-core x86-64 machine (about 0.25 s per model; 8 to 12 s
/// wall with 2 threads on that machine while it was busy with other builds), with a peak memory
/// of 14 MB.
///
/// **Determinism.** All random choices come from a xoshiro256** generator seeded through
/// splitmix64 from (seed, class, model) for the proportions and from (seed, class, pose) for the
/// pose; doubles are drawn as `(x >> 11) · 2⁻⁵³`; no standard-library distribution and no
/// `CGAL::get_default_random()` is used. Surface_mesher keeps `std::set`s of vertex and cell
/// handles; with the time-stamped bases their order is the order of creation instead of the memory
/// address, so a model does not depend on what was computed before it in the process. The same seed
/// gives the same files, byte for byte, for any number of threads and any order of the classes
/// (with the same compiler, flags, libm and CPU; with others, e.g. with or without FMA contraction,
/// the last digits, and then possibly the meshes, may differ).
///
/// Dataset layout written by `make_synthetic_dataset()` (the layout of DESIGN.md §3):
/// - `meshes/S<id>.off` — ids 0..N-1 numbered class by class; ASCII OFF, 9 significant digits;
/// - `synthetic.cla` — PSB format (`PSB 1`, `numClasses numModels`, a blank line, then per class
///   `name 0 count` followed by one id per line, classes separated by a blank line);
/// - `classes.csv` — `model,class` with the file stems (`S12,snake`);
/// - `stats.tsv` — per model: class, vertices, faces, boundary edges, components, Euler
///   characteristic, area, volume, number of meshings and of poses tried;
/// - `SOURCE.md` — how the folder was generated (seed, options, library version).
///
/// Licence note: this header uses CGAL's Surface_mesher package (GPL-3.0-or-later or commercial);
/// the rest of the library does not need it. Compile time: including it costs about 20 s per
/// translation unit; include it only where a dataset is generated.

#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/parameters.h>
#include <CGAL_bof/version.h>
#include <CGAL_bof/internal/parallel_for.h>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_with_circumcenter_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Implicit_surface_3.h>
#include <CGAL/Robust_circumcenter_traits_3.h>
#include <CGAL/Surface_mesh_cell_base_3.h>
#include <CGAL/Surface_mesh_complex_2_in_triangulation_3.h>
#include <CGAL/Surface_mesh_default_criteria_3.h>
#include <CGAL/Surface_mesh_vertex_base_3.h>
#include <CGAL/Surface_mesher_generator.h>
#include <CGAL/tags.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofDatasets
/// The classes of the synthetic dataset (see the file documentation for their shapes).
enum class Synthetic_class
{
  QUADRUPED = 0, ///< four-legged animal with head and tail
  HUMANOID,      ///< two-legged, two-armed figure with a head
  SNAKE,         ///< long tapering chain
  PLIERS,        ///< two crossing bars: jaws and handles
  OCTOPUS,       ///< body with eight curling arms
  HAND,          ///< palm with four fingers, a thumb and a wrist
  BIRD           ///< body with wings, legs, tail and a beaked head
};

/// \ingroup PkgCGAL_bofDatasets
/// All classes, in the order of the dataset.
inline std::vector<Synthetic_class> all_synthetic_classes()
{
  return {Synthetic_class::QUADRUPED, Synthetic_class::HUMANOID, Synthetic_class::SNAKE,
          Synthetic_class::PLIERS,    Synthetic_class::OCTOPUS,  Synthetic_class::HAND,
          Synthetic_class::BIRD};
}

/// \ingroup PkgCGAL_bofDatasets
/// The name of a class as written in the `.cla` file (`"quadruped"`, `"humanoid"`, ...).
inline std::string synthetic_class_name(Synthetic_class c)
{
  switch(c)
  {
  case Synthetic_class::QUADRUPED: return "quadruped";
  case Synthetic_class::HUMANOID: return "humanoid";
  case Synthetic_class::SNAKE: return "snake";
  case Synthetic_class::PLIERS: return "pliers";
  case Synthetic_class::OCTOPUS: return "octopus";
  case Synthetic_class::HAND: return "hand";
  case Synthetic_class::BIRD: return "bird";
  }
  return "unknown";
}

/// \ingroup PkgCGAL_bofDatasets
/// The class of a name given by `synthetic_class_name()`.
/// \throws Invalid_input for an unknown name
inline Synthetic_class synthetic_class_from_name(const std::string& name)
{
  for(Synthetic_class c : all_synthetic_classes())
    if(synthetic_class_name(c) == name) return c;
  std::string known;
  for(Synthetic_class c : all_synthetic_classes()) known += (known.empty() ? "" : ", ") + synthetic_class_name(c);
  throw Invalid_input("synthetic dataset", "unknown class '" + name + "' (known: " + known + ")");
}

/// \ingroup PkgCGAL_bofDatasets
/// What `make_synthetic_model()` built.
struct Synthetic_model_info
{
  Synthetic_class shape_class = Synthetic_class::QUADRUPED; ///< the class
  std::size_t model_index = 0;                             ///< selects the proportions
  std::size_t pose_index = 0;                              ///< selects the joint angles and rotation
  std::uint64_t seed = 0;                                  ///< the seed of the dataset
  std::size_t vertices = 0, faces = 0;                     ///< size of the mesh
  /** \var vertices
      Number of vertices of the mesh. */
  double area = 0;                                         ///< total area of the mesh
  double volume = 0;                                       ///< enclosed volume (positive: outward normals)
  /// The limb tips of the posed shape, points of the implicit surface at the end of every leaf
  /// limb (in the order of the class skeleton; for example the two tips of the snake are its head and
  /// tail; the hand's are the wrist, the four fingers and the thumb). Each is within two radius
  /// bounds of a vertex of the mesh.
  std::vector<std::array<double, 3>> extremities;
  double radius_bound = 0;         ///< the Surface_mesher radius bound of the kept mesh
  std::size_t meshing_attempts = 0; ///< number of meshings done (vertex-count or validity retries)
  std::size_t pose_attempts = 0;    ///< number of poses tried (1 unless a mesh failed its checks)
};

/// \ingroup PkgCGAL_bofDatasets
/// The `pose_index` of the rest pose: every joint angle 0 and no global rotation (the skeleton as
/// designed; not part of the dataset).
constexpr std::size_t synthetic_rest_pose = static_cast<std::size_t>(-1);

/// \cond SKIP_IN_MANUAL
namespace internal {
namespace synthetic {

// ------------------------------------------------------------------ small linear algebra
struct Vec3
{
  double x = 0, y = 0, z = 0;
  Vec3() = default;
  Vec3(double a, double b, double c) : x(a), y(b), z(c) {}
  Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
  Vec3 operator-() const { return {-x, -y, -z}; }
};
inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 normalized(const Vec3& a)
{
  const double n = norm(a);
  return n > 0 ? a * (1.0 / n) : Vec3(1, 0, 0);
}
// A unit vector orthogonal to the unit vector u.
inline Vec3 any_orthogonal(const Vec3& u)
{
  const Vec3 t = std::abs(u.x) < 0.8 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  return normalized(cross(u, t));
}

struct Mat3
{
  double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Vec3 operator*(const Vec3& v) const
  {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
  Mat3 operator*(const Mat3& o) const
  {
    Mat3 r;
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j) r.m[i][j] = m[i][0] * o.m[0][j] + m[i][1] * o.m[1][j] + m[i][2] * o.m[2][j];
    return r;
  }
  Vec3 transposed_times(const Vec3& v) const
  {
    return {m[0][0] * v.x + m[1][0] * v.y + m[2][0] * v.z, m[0][1] * v.x + m[1][1] * v.y + m[2][1] * v.z,
            m[0][2] * v.x + m[1][2] * v.y + m[2][2] * v.z};
  }
};

// Rotation of `angle` radians around the unit axis `u` (Rodrigues).
inline Mat3 rotation(const Vec3& u, double angle)
{
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  Mat3 r;
  r.m[0][0] = c + u.x * u.x * t;       r.m[0][1] = u.x * u.y * t - u.z * s; r.m[0][2] = u.x * u.z * t + u.y * s;
  r.m[1][0] = u.y * u.x * t + u.z * s; r.m[1][1] = c + u.y * u.y * t;       r.m[1][2] = u.y * u.z * t - u.x * s;
  r.m[2][0] = u.z * u.x * t - u.y * s; r.m[2][1] = u.z * u.y * t + u.x * s; r.m[2][2] = c + u.z * u.z * t;
  return r;
}

constexpr double pi = 3.14159265358979323846;
inline double deg(double d) { return d * pi / 180.0; }

// ------------------------------------------------------------------ random numbers
inline std::uint64_t splitmix64(std::uint64_t& state)
{
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// xoshiro256** (Blackman & Vigna), seeded with splitmix64 from a hash of the given words.
class Rng
{
public:
  Rng(std::uint64_t a, std::uint64_t b, std::uint64_t c, std::uint64_t d)
  {
    std::uint64_t h = 0x243F6A8885A308D3ull;
    for(std::uint64_t w : {a, b, c, d})
    {
      h ^= w;
      h = splitmix64(h);
    }
    std::uint64_t st = h;
    for(auto& x : s) x = splitmix64(st);
  }
  std::uint64_t next()
  {
    const std::uint64_t result = rotl(s[1] * 5, 7) * 9;
    const std::uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
  }
  double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); } // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double sign() { return (next() >> 63) ? 1.0 : -1.0; }

private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s[4];
};

// Uniformly distributed rotation (Shoemake's quaternion from three uniforms).
inline Mat3 random_rotation(Rng& rng)
{
  const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const double w = a * std::sin(2 * pi * u2), x = a * std::cos(2 * pi * u2);
  const double y = b * std::sin(2 * pi * u3), z = b * std::cos(2 * pi * u3);
  Mat3 r;
  r.m[0][0] = 1 - 2 * (y * y + z * z); r.m[0][1] = 2 * (x * y - z * w);     r.m[0][2] = 2 * (x * z + y * w);
  r.m[1][0] = 2 * (x * y + z * w);     r.m[1][1] = 1 - 2 * (x * x + z * z); r.m[1][2] = 2 * (y * z - x * w);
  r.m[2][0] = 2 * (x * z - y * w);     r.m[2][1] = 2 * (y * z + x * w);     r.m[2][2] = 1 - 2 * (x * x + y * y);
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
  Vec3 axis;          // unit axis, in the rest frame
  double lo = 0, hi = 0; // range of the angle (radians)
  Sign_mode mode = FIXED_SIGN;
  bool wave = false;  // snake: angle = amplitude(limb) * sin(omega(limb) * index + phase(limb))
  bool stratified = false; // the fraction of the range is frac(0.618 pose + 0.15 u): poses spread over the range
};

struct Node
{
  int parent = -1;
  Vec3 pivot;                   // rest position of the joint
  std::vector<Joint_axis> axes; // the joint rotation is the product of the axis rotations
  int limb = 0;                 // limb 0: the root body (rotated as a whole)
  int chain_index = 0;          // index along a wave chain
};

struct Primitive
{
  int node = 0;
  bool ellipsoid = false;
  Vec3 a, b;        // capsule: segment; ellipsoid: a = centre
  double ra = 0, rb = 0; // capsule radii at a and b
  Vec3 semi;        // ellipsoid semi-axes along the rest-frame x, y, z axes
  double k = -1;    // blending radius with the union of the earlier primitives (< 0: the skeleton's)
};

struct Tip
{
  int node = 0;
  Vec3 origin, direction; // rest frame: a point inside, and the outward direction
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
  Rng& rng;
  double operator()() { return rng.uniform(0.9, 1.1); }
};

// ------------------------------------------------------------------ the classes (rest pose: x forward, y left, z up)
inline void build_quadruped(Skeleton& sk, Rng& shape)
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

inline void build_humanoid(Skeleton& sk, Rng& shape)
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
    const Vec3 bend = normalized(cross(d, Vec3(1, 0, 0))); // a positive angle brings the forearm forward
    sk.chain(torso, limb++, shoulder, {d, d, d}, {0.3 * al, 0.27 * al, 0.1 * al},
             {0.055 * ar, 0.045 * ar, 0.036 * ar, 0.034 * ar, 0.032 * ar},
             {{axis(Vec3(0, 1, 0), 20, 70, RANDOM_SIGN), axis(Vec3(side, 0, 0), 0, 40)},
              {axis(bend, 20, 70)},
              {axis(bend, 0, 30, RANDOM_SIGN)}});
  }
}

inline void build_snake(Skeleton& sk, Rng& shape)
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

inline void build_pliers(Skeleton& sk, Rng& shape)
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

inline void build_octopus(Skeleton& sk, Rng& shape)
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
    const Vec3 side = normalized(cross(d, tangent)); // in the (radial, z) plane, orthogonal to d
    sk.chain(root, 1 + k, start, {d, d, d, d}, {0.3 * al, 0.27 * al, 0.24 * al, 0.21 * al},
             {0.08 * ar, 0.065 * ar, 0.052 * ar, 0.04 * ar, 0.028 * ar},
             {{axis(tangent, 0, 40, RANDOM_SIGN), axis(side, 0, 20, RANDOM_SIGN)},
              {axis(tangent, 20, 50, LIMB_SIGN), axis(side, 0, 25, RANDOM_SIGN)},
              {axis(tangent, 20, 50, LIMB_SIGN), axis(side, 0, 25, RANDOM_SIGN)},
              {axis(tangent, 20, 50, LIMB_SIGN), axis(side, 0, 25, RANDOM_SIGN)}});
  }
}

inline void build_hand(Skeleton& sk, Rng& shape)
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
    const Vec3 flex = normalized(cross(Vec3(0, 0, 1), d)); // a positive angle bends towards -z (palm side)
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
  const Vec3 flex = normalized(cross(Vec3(0, 0, 1), d));
  sk.chain(root, 5, base, {d, d, d}, {0.3 * tl, 0.24 * tl, 0.19 * tl}, {0.09 * fr, 0.078 * fr, 0.07 * fr, 0.063 * fr},
           {{axis(Vec3(0, 0, 1), 10, 40, RANDOM_SIGN), axis(flex, 0, 30)},
            {axis(flex, 20, 60)},
            {axis(flex, 10, 50)}});
}

inline void build_bird(Skeleton& sk, Rng& shape)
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

inline Skeleton build_skeleton(Synthetic_class c, Rng& shape)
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

// ------------------------------------------------------------------ posed shape and implicit function
struct Posed_primitive
{
  bool ellipsoid = false;
  Vec3 a, b;             // capsule segment / ellipsoid centre (a)
  double ra = 0, rb = 0; // capsule radii
  Mat3 R;                // ellipsoid orientation (columns: its axes)
  Vec3 semi;
  double k = 0.05; // blending radius
  // bounding sphere (capsules)
  Vec3 centre;
  double bound = 0;
  // capsule: b - a and 1 / |b - a|^2 (0 for a sphere); ellipsoid: largest / smallest semi-axis
  Vec3 ab;
  double inv_l2 = 0, ratio = 1;
  // capsule approximation (clearance tests)
  Vec3 ca, cb;
  double cra = 0, crb = 0, rmin = 0;
};

inline void finish(Posed_primitive& p)
{
  if(!p.ellipsoid)
  {
    p.centre = (p.a + p.b) * 0.5;
    p.bound = 0.5 * norm(p.b - p.a) + (std::max)(p.ra, p.rb);
    p.ca = p.a;
    p.cb = p.b;
    p.cra = p.ra;
    p.crb = p.rb;
    p.rmin = (std::min)(p.ra, p.rb);
    p.ab = p.b - p.a;
    const double l2 = dot(p.ab, p.ab);
    p.inv_l2 = l2 > 0 ? 1.0 / l2 : 0.0;
  }
  else
  {
    // capsule along the longest axis with the middle semi-axis as radius (conservative)
    const double s[3] = {p.semi.x, p.semi.y, p.semi.z};
    int imax = 0;
    for(int i = 1; i < 3; ++i)
      if(s[i] > s[imax]) imax = i;
    const int o1 = (imax + 1) % 3, o2 = (imax + 2) % 3;
    const double mid = (std::max)(s[o1], s[o2]);
    const Vec3 ax(p.R.m[0][imax], p.R.m[1][imax], p.R.m[2][imax]);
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
      double t = dot(p - q.a, q.ab) * q.inv_l2;
      t = (std::min)(1.0, (std::max)(0.0, t));
      return norm(p - (q.a + q.ab * t)) - (q.ra + t * (q.rb - q.ra));
    }
    const Vec3 l = q.R.transposed_times(p - q.a);
    const Vec3 u(l.x / q.semi.x, l.y / q.semi.y, l.z / q.semi.z);
    const Vec3 v(u.x / q.semi.x, u.y / q.semi.y, u.z / q.semi.z);
    const double k0 = norm(u), k1 = norm(v);
    if(k1 <= 0) return -(std::min)({q.semi.x, q.semi.y, q.semi.z});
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
      const double d2 = dot(e, e);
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
  const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  const double eps = 1e-18;
  if(a <= eps && e <= eps)
  {
    s = t = 0;
    return dot(r, r);
  }
  if(a <= eps)
  {
    s = 0;
    t = (std::min)(1.0, (std::max)(0.0, f / e));
  }
  else
  {
    const double c = dot(d1, r);
    if(e <= eps)
    {
      t = 0;
      s = (std::min)(1.0, (std::max)(0.0, -c / a));
    }
    else
    {
      const double b = dot(d1, d2), denom = a * e - b * b;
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
  return dot(c1 - c2, c1 - c2);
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
  Mat3 W;
  Vec3 t;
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
inline Posed_shape pose_skeleton(const Skeleton& sk, Rng& rng, std::size_t pose_index, bool rest_pose = false)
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

  const Mat3 G = rest_pose ? Mat3() : random_rotation(rng);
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
        Mat3 J;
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

// ------------------------------------------------------------------ meshing
struct Soup
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
};

struct Mesh_check
{
  bool valid = false;
  std::string reason;
  std::size_t boundary_edges = 0, components = 0;
  long euler = 0;
  double area = 0, volume = 0;
};

// Orients the soup consistently (breadth-first over shared edges), outwards (positive volume), and
// checks that it is a closed, 2-manifold, connected, genus-0 surface.
inline Mesh_check orient_and_check(Soup& soup)
{
  Mesh_check r;
  const std::size_t nf = soup.triangles.size(), nv = soup.points.size();
  if(nf == 0)
  {
    r.reason = "empty mesh";
    return r;
  }
  // undirected edges -> incident (face, corner)
  struct Rec
  {
    std::size_t a, b, f;
    int k;
  };
  std::vector<Rec> rec;
  rec.reserve(3 * nf);
  for(std::size_t f = 0; f < nf; ++f)
    for(int k = 0; k < 3; ++k)
    {
      const std::size_t u = soup.triangles[f][k], v = soup.triangles[f][(k + 1) % 3];
      rec.push_back({(std::min)(u, v), (std::max)(u, v), f, k});
    }
  std::sort(rec.begin(), rec.end(), [](const Rec& x, const Rec& y) {
    return x.a != y.a ? x.a < y.a : x.b != y.b ? x.b < y.b : x.f < y.f;
  });
  std::vector<std::array<std::size_t, 3>> nb(nf, {{nf, nf, nf}});
  std::size_t edges = 0;
  for(std::size_t i = 0; i < rec.size();)
  {
    std::size_t j = i;
    while(j < rec.size() && rec[j].a == rec[i].a && rec[j].b == rec[i].b) ++j;
    ++edges;
    if(j - i == 1) ++r.boundary_edges;
    else if(j - i > 2)
    {
      r.reason = "non-manifold edge";
      return r;
    }
    else
    {
      nb[rec[i].f][rec[i].k] = rec[i + 1].f;
      nb[rec[i + 1].f][rec[i + 1].k] = rec[i].f;
    }
    i = j;
  }
  if(r.boundary_edges != 0)
  {
    r.reason = "boundary edges";
    return r;
  }
  // consistent orientation, components
  std::vector<int> comp(nf, -1);
  auto has_directed = [&](std::size_t f, std::size_t u, std::size_t v) {
    for(int k = 0; k < 3; ++k)
      if(soup.triangles[f][k] == u && soup.triangles[f][(k + 1) % 3] == v) return true;
    return false;
  };
  for(std::size_t s = 0; s < nf; ++s)
  {
    if(comp[s] >= 0) continue;
    const int c = static_cast<int>(r.components++);
    std::vector<std::size_t> queue(1, s);
    comp[s] = c;
    for(std::size_t qi = 0; qi < queue.size(); ++qi)
    {
      const std::size_t f = queue[qi];
      for(int k = 0; k < 3; ++k)
      {
        const std::size_t g = nb[f][k];
        const std::size_t u = soup.triangles[f][k], v = soup.triangles[f][(k + 1) % 3];
        if(comp[g] < 0)
        {
          if(has_directed(g, u, v))
          {
            // reverse g; its edges 1 and 2 exchange their places
            std::swap(soup.triangles[g][0], soup.triangles[g][1]);
            std::swap(nb[g][1], nb[g][2]);
          }
          comp[g] = c;
          queue.push_back(g);
        }
        else if(has_directed(g, u, v))
        {
          r.reason = "non-orientable surface";
          return r;
        }
      }
    }
  }
  if(r.components != 1)
  {
    r.reason = std::to_string(r.components) + " connected components";
    return r;
  }
  // vertex manifoldness: the faces around each vertex form a single fan
  {
    std::vector<std::size_t> degree(nv, 0);
    for(const auto& t : soup.triangles)
      for(std::size_t v : t) ++degree[v];
    std::vector<std::size_t> start(nv + 1, 0);
    for(std::size_t v = 0; v < nv; ++v) start[v + 1] = start[v] + degree[v];
    std::vector<std::size_t> fill(start.begin(), start.end() - 1), fan(start[nv]);
    for(std::size_t f = 0; f < nf; ++f)
      for(std::size_t v : soup.triangles[f]) fan[fill[v]++] = f;
    for(std::size_t v = 0; v < nv; ++v)
    {
      if(degree[v] == 0)
      {
        r.reason = "isolated vertex";
        return r;
      }
      // walk around v from its first face
      const std::size_t f0 = fan[start[v]];
      std::size_t f = f0, count = 0;
      do
      {
        int k = 0;
        while(soup.triangles[f][k] != v) ++k;
        f = nb[f][k]; // across the edge (v, next): the next face around v
        ++count;
      } while(f != f0 && count <= degree[v]);
      if(count != degree[v])
      {
        r.reason = "non-manifold vertex";
        return r;
      }
    }
  }
  r.euler = static_cast<long>(nv) - static_cast<long>(edges) + static_cast<long>(nf);
  // area and signed volume
  for(const auto& t : soup.triangles)
  {
    const auto& p = soup.points[t[0]];
    const auto& q = soup.points[t[1]];
    const auto& s = soup.points[t[2]];
    const Vec3 a(p[0], p[1], p[2]), b(q[0], q[1], q[2]), c(s[0], s[1], s[2]);
    r.area += 0.5 * norm(cross(b - a, c - a));
    r.volume += dot(a, cross(b, c)) / 6.0;
  }
  if(r.volume < 0)
  {
    for(auto& t : soup.triangles) std::swap(t[1], t[2]);
    r.volume = -r.volume;
  }
  if(r.euler != 2)
  {
    r.reason = "Euler characteristic " + std::to_string(r.euler) + " (genus " + std::to_string((2 - r.euler) / 2) + ")";
    return r;
  }
  r.valid = true;
  return r;
}

// Vertex and cell bases with time stamps. Surface_mesher keeps std::set<Vertex_handle> and
// std::set<Facet> containers; without time stamps, handles compare by memory address and the
// refinement order (hence the mesh) would depend on the state of the heap. With them, handles
// compare by creation order and the mesh depends only on the input.
template <class GT, class Vb = CGAL::Surface_mesh_vertex_base_3<GT>>
class Stamped_vertex_base : public Vb
{
public:
  typedef CGAL::Tag_true Has_timestamp;
  template <class TDS2>
  struct Rebind_TDS
  {
    typedef typename Vb::template Rebind_TDS<TDS2>::Other Vb2;
    typedef Stamped_vertex_base<GT, Vb2> Other;
  };
  using Vb::Vb;
  std::size_t time_stamp() const { return m_time_stamp; }
  void set_time_stamp(const std::size_t& ts) { m_time_stamp = ts; }

private:
  std::size_t m_time_stamp = std::size_t(-1);
};

template <class GT, class Cb>
class Stamped_cell_base : public Cb
{
public:
  typedef CGAL::Tag_true Has_timestamp;
  template <class TDS2>
  struct Rebind_TDS
  {
    typedef typename Cb::template Rebind_TDS<TDS2>::Other Cb2;
    typedef Stamped_cell_base<GT, Cb2> Other;
  };
  using Cb::Cb;
  std::size_t time_stamp() const { return m_time_stamp; }
  void set_time_stamp(const std::size_t& ts) { m_time_stamp = ts; }

private:
  std::size_t m_time_stamp = std::size_t(-1);
};

// The triangulation of CGAL::Surface_mesh_default_triangulation_3, with time stamps.
struct Mesher_triangulation
{
  typedef CGAL::Robust_circumcenter_traits_3<CGAL::Exact_predicates_inexact_constructions_kernel> GT;
  typedef Stamped_vertex_base<GT> Vb;
  typedef Stamped_cell_base<GT, CGAL::Delaunay_triangulation_cell_base_with_circumcenter_3<GT, CGAL::Surface_mesh_cell_base_3<GT>>> Cb;
  typedef CGAL::Triangulation_data_structure_3<Vb, Cb> Tds;
  typedef CGAL::Delaunay_triangulation_3<GT, Tds> type;
};

// Meshes the posed shape with CGAL's Surface_mesher.
inline Soup mesh_shape(const Posed_shape& shape, double radius_bound)
{
  typedef Mesher_triangulation::type Tr;
  typedef CGAL::Surface_mesh_complex_2_in_triangulation_3<Tr> C2t3;
  typedef Tr::Geom_traits GT;
  typedef GT::Point_3 Point;
  struct Function
  {
    const Posed_shape* shape;
    GT::FT operator()(const Point& p) const { return shape->value(Vec3(p.x(), p.y(), p.z())); }
  };
  typedef CGAL::Implicit_surface_3<GT, Function> Surface;
  typedef CGAL::Surface_mesh_traits_generator_3<Surface>::type Traits;
  typedef CGAL::Surface_mesh_default_criteria_3<Tr> Criteria;
  typedef CGAL::Surface_mesher_generator<C2t3, Traits, Criteria, CGAL::Manifold_tag>::type Mesher;

  double R = 0;
  for(const Posed_primitive& p : shape.prims)
    R = (std::max)(R, norm(p.ellipsoid ? p.a : p.centre) + (p.ellipsoid ? p.bound : p.bound));
  R = 1.1 * R + 2 * shape.k;

  Tr tr;
  C2t3 c2t3(tr);
  // Initial points: surface points on rays from the axis of every primitive, and the limb tips.
  // Points closer than half the radius bound to an earlier one are skipped (near-duplicates make
  // tiny Delaunay balls whose surface centre cannot be told apart from a vertex).
  std::vector<Vec3> seeds;
  auto add_seed = [&](const Vec3& s) {
    for(const Vec3& q : seeds)
      if(norm(q - s) < 0.5 * radius_bound) return;
    seeds.push_back(s);
  };
  for(const Posed_primitive& p : shape.prims)
  {
    Vec3 o, ax;
    double r;
    if(p.ellipsoid)
    {
      o = p.a;
      ax = Vec3(p.R.m[0][0], p.R.m[1][0], p.R.m[2][0]);
      r = p.rmin;
    }
    else
    {
      o = p.centre;
      ax = norm(p.b - p.a) > 0 ? normalized(p.b - p.a) : Vec3(0, 0, 1);
      r = p.rmin;
    }
    const Vec3 u = any_orthogonal(ax), v = cross(ax, u);
    const Vec3 dirs[6] = {u, -u, v, -v, ax, -ax};
    for(const Vec3& d : dirs)
    {
      Vec3 s;
      if(shape.ray_crossing(o, d, 0.25 * r, 2 * R, s)) add_seed(s);
    }
  }
  for(std::size_t i = 0; i < shape.tip_origin.size(); ++i)
  {
    Vec3 s;
    if(shape.ray_crossing(shape.tip_origin[i], shape.tip_dir[i], 0.25 * shape.tip_radius[i], 2 * R, s)) add_seed(s);
  }
  for(const Vec3& s : seeds) tr.insert(Point(s.x, s.y, s.z));

  Surface surface(Function{&shape}, GT::Sphere_3(Point(0, 0, 0), R * R), 1e-5);
  Criteria criteria(30.0, radius_bound, 0.25 * radius_bound);
  Mesher mesher(c2t3, surface, Traits(), criteria);
  mesher.refine_mesh();

  // Read the facets out in the order of the triangulation.
  Soup soup;
  std::map<Tr::Vertex_handle, std::size_t> index;
  for(auto fit = tr.finite_facets_begin(); fit != tr.finite_facets_end(); ++fit)
  {
    if(!fit->first->is_facet_on_surface(fit->second)) continue;
    std::array<std::size_t, 3> t;
    for(int j = 0; j < 3; ++j)
    {
      const Tr::Vertex_handle vh = fit->first->vertex(Tr::vertex_triple_index(fit->second, j));
      auto it = index.find(vh);
      if(it == index.end())
      {
        it = index.emplace(vh, soup.points.size()).first;
        const Point& p = vh->point();
        soup.points.push_back({{p.x(), p.y(), p.z()}});
      }
      t[j] = it->second;
    }
    soup.triangles.push_back(t);
  }
  return soup;
}

inline std::size_t class_number(Synthetic_class c) { return static_cast<std::size_t>(c); }

// The whole generation of one model, as a soup.
inline Synthetic_model_info make_model_soup(Synthetic_class c, std::size_t model_index, std::size_t pose_index,
                                            std::uint64_t seed, std::size_t target, Soup& out)
{
  if(target < 100) throw Invalid_input("synthetic dataset", "target_number_of_vertices must be at least 100");
  Synthetic_model_info info;
  info.shape_class = c;
  info.model_index = model_index;
  info.pose_index = pose_index;
  info.seed = seed;
  Rng shape_rng(seed, 0x5348415045ull /* "SHAPE" */, class_number(c), model_index);
  const Skeleton sk = build_skeleton(c, shape_rng);
  Rng pose_rng(seed, 0x504F5345ull /* "POSE" */, class_number(c), pose_index);

  // Radius bound from an estimate of the area (sum of the primitive areas, with overlaps).
  double area_estimate = 0;
  for(const Primitive& p : sk.prims)
  {
    if(p.ellipsoid)
    {
      const double a = p.semi.x, b = p.semi.y, cc = p.semi.z, e = 1.6075;
      area_estimate += 4 * pi * std::pow((std::pow(a * b, e) + std::pow(a * cc, e) + std::pow(b * cc, e)) / 3, 1 / e);
    }
    else
      area_estimate += pi * (p.ra + p.rb) * norm(p.b - p.a) + 2 * pi * (p.ra * p.ra + p.rb * p.rb) * 0.5;
  }
  const double lo = 0.75 * double(target), hi = 1.35 * double(target);
  std::string last_reason;
  for(int pose_attempt = 0; pose_attempt < 4; ++pose_attempt)
  {
    ++info.pose_attempts;
    const Posed_shape shape = pose_skeleton(sk, pose_rng, pose_index, pose_index == synthetic_rest_pose);
    double rb = std::sqrt(0.5 * area_estimate / double(target));
    bool have_best = false;
    Soup best;
    Mesh_check best_check;
    double best_rb = 0, best_err = 0;
    int invalid = 0;
    for(int pass = 0; pass < 5; ++pass)
    {
      ++info.meshing_attempts;
      Soup soup = mesh_shape(shape, rb);
      Mesh_check check = orient_and_check(soup);
      if(check.valid)
      {
        // every limb tip must be near the mesh
        for(std::size_t i = 0; i < shape.tip_origin.size() && check.valid; ++i)
        {
          Vec3 s;
          if(!shape.ray_crossing(shape.tip_origin[i], shape.tip_dir[i], 0.25 * shape.tip_radius[i], 1e9, s)) continue;
          double best_d = std::numeric_limits<double>::infinity();
          for(const auto& p : soup.points) best_d = (std::min)(best_d, norm(Vec3(p[0], p[1], p[2]) - s));
          if(best_d > 2 * rb)
          {
            check.valid = false;
            check.reason = "a limb tip is missing from the mesh";
          }
        }
      }
      const double n = double(soup.points.size());
      if(!check.valid)
      {
        last_reason = check.reason;
        if(++invalid == 2) break; // twice with this pose: another pose
        rb *= 0.8;                // another (finer) mesh criterion
        continue;
      }
      const double err = std::abs(std::log(n / double(target)));
      if(!have_best || err < best_err)
      {
        have_best = true;
        best = soup;
        best_check = check;
        best_rb = rb;
        best_err = err;
      }
      if(n >= lo && n <= hi) break;
      rb *= (std::min)(2.0, (std::max)(0.5, std::sqrt(n / double(target))));
    }
    if(have_best)
    {
      out = std::move(best);
      info.vertices = out.points.size();
      info.faces = out.triangles.size();
      info.area = best_check.area;
      info.volume = best_check.volume;
      info.radius_bound = best_rb;
      for(std::size_t i = 0; i < shape.tip_origin.size(); ++i)
      {
        Vec3 s = shape.tip_origin[i];
        shape.ray_crossing(shape.tip_origin[i], shape.tip_dir[i], 0.25 * shape.tip_radius[i], 1e9, s);
        info.extremities.push_back({{s.x, s.y, s.z}});
      }
      return info;
    }
  }
  throw Numerical_error("synthetic " + synthetic_class_name(c) + " model " + std::to_string(model_index) +
                        ": no valid mesh after " + std::to_string(info.meshing_attempts) + " meshings (" +
                        last_reason + ")");
}

inline void append_double(std::string& s, double x)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", x == 0 ? 0.0 : x); // no "-0"
  s += buf;
}

inline std::string off_text(const Soup& soup)
{
  std::string s = "OFF\n" + std::to_string(soup.points.size()) + " " + std::to_string(soup.triangles.size()) + " 0\n";
  s.reserve(s.size() + soup.points.size() * 40 + soup.triangles.size() * 20);
  for(const auto& p : soup.points)
  {
    append_double(s, p[0]);
    s += ' ';
    append_double(s, p[1]);
    s += ' ';
    append_double(s, p[2]);
    s += '\n';
  }
  for(const auto& t : soup.triangles)
    s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  return s;
}

inline void write_file(const std::string& file, const std::string& text)
{
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if(!out) throw Invalid_input(file, "cannot open the file for writing");
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if(!out) throw Invalid_input(file, "cannot write the file (disk full?)");
}

} // namespace synthetic
} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofDatasets
/// Builds one model of the synthetic dataset into `tm` (which is cleared first). The model is the
/// same, vertex for vertex, as the file `S<id>.off` written by `make_synthetic_dataset()` for the
/// same seed (up to the 9 significant digits of the file).
///
/// \tparam MutableFaceGraph a model of `MutableFaceGraph`
/// \param shape_class the class
/// \param model_index the model within its class: selects the proportions (limb lengths and
///        thicknesses) and, by default, the pose
/// \param seed the seed of the dataset
/// \param tm the output mesh: closed, 2-manifold, one component, genus 0, outward oriented
/// \param np optional named parameters:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `pose_index` | selects the joint angles and the global rotation; the proportions stay those of `model_index`, so two pose indices give two poses of the same model | `std::size_t` | `model_index` |
/// | `target_number_of_vertices` | the wanted number of vertices (the mesh has within about [0.75, 1.35] times it) | `std::size_t` | `2500` |
/// | `vertex_point_map` | the point of each vertex of `tm` | a model of `WritablePropertyMap` | `get(CGAL::vertex_point, tm)` |
/// \returns what was built: size, area, volume, limb tips
/// \throws Invalid_input if `target_number_of_vertices` < 100
/// \throws Numerical_error if no valid mesh was found (not observed with the default classes)
template <class MutableFaceGraph, class NamedParameters = CGAL::parameters::Default_named_parameters>
Synthetic_model_info make_synthetic_model(Synthetic_class shape_class, std::size_t model_index, std::uint64_t seed,
                                          MutableFaceGraph& tm,
                                          const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename CGAL::GetVertexPointMap<MutableFaceGraph, NamedParameters>::type VPM;
  typedef typename boost::property_traits<VPM>::value_type Point;
  typedef typename boost::graph_traits<MutableFaceGraph>::vertex_descriptor vertex_descriptor;

  const std::size_t pose = choose_parameter(get_parameter(np, internal_np::pose_index), model_index);
  const std::size_t target = choose_parameter(get_parameter(np, internal_np::target_number_of_vertices), std::size_t(2500));
  VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_property_map(CGAL::vertex_point, tm));

  internal::synthetic::Soup soup;
  Synthetic_model_info info = internal::synthetic::make_model_soup(shape_class, model_index, pose, seed, target, soup);
  CGAL::clear(tm);
  std::vector<vertex_descriptor> vs;
  vs.reserve(soup.points.size());
  for(const auto& p : soup.points)
  {
    vertex_descriptor v = add_vertex(tm);
    put(vpm, v, Point(p[0], p[1], p[2]));
    vs.push_back(v);
  }
  std::vector<vertex_descriptor> face(3);
  for(const auto& t : soup.triangles)
  {
    for(int j = 0; j < 3; ++j) face[j] = vs[t[j]];
    if(CGAL::Euler::add_face(face, tm) == boost::graph_traits<MutableFaceGraph>::null_face())
      throw Numerical_error("synthetic model: a face could not be added to the mesh");
  }
  return info;
}

/// \ingroup PkgCGAL_bofDatasets
/// Options of `make_synthetic_dataset()`.
struct Synthetic_dataset_options
{
  /// The seed: the same seed gives the same files.
  std::uint64_t seed = 1;
  /// Models per class (model `i` of a class has proportions `i` and pose `i`).
  std::size_t models_per_class = 6;
  /// The classes, in the order of the `.cla` file.
  std::vector<Synthetic_class> classes = all_synthetic_classes();
  /// The wanted number of vertices of each mesh (see `make_synthetic_model()`).
  std::size_t target_number_of_vertices = 2500;
  /// Worker threads (0: all hardware threads). The files do not depend on it.
  unsigned number_of_threads = 1;
  /// The name of the `.cla` file written in the output folder.
  std::string cla_file_name = "synthetic.cla";
  /// Called after each model (from the calling thread or a worker, one call at a time) with the
  /// number of models done and the total.
  std::function<void(std::size_t done, std::size_t total, const std::string& file)> progress;
};

/// \ingroup PkgCGAL_bofDatasets
/// One model of a generated dataset.
struct Synthetic_dataset_entry
{
  std::string id;         ///< the `.cla` id (`"12"`)
  std::string stem;       ///< the file stem (`"S12"`), as in `classes.csv`
  std::string file;       ///< the path of the mesh file
  std::string class_name; ///< the class name
  Synthetic_model_info info; ///< what was built
};

/// \ingroup PkgCGAL_bofDatasets
/// What `make_synthetic_dataset()` wrote.
struct Synthetic_dataset
{
  std::string directory;       ///< the output folder
  std::string mesh_directory;  ///< `directory/meshes`
  std::string cla_file;        ///< the `.cla` file
  std::string csv_file;        ///< `classes.csv`
  std::vector<std::string> class_names;        ///< in `.cla` order
  std::vector<Synthetic_dataset_entry> models; ///< in `.cla` order (class by class)
  double seconds = 0;                          ///< wall-clock generation time
};

/// \ingroup PkgCGAL_bofDatasets
/// Generates the synthetic dataset into `out_dir` (created if needed): `meshes/S<id>.off`, the
/// `.cla` file, `classes.csv`, `stats.tsv` and `SOURCE.md` (see the file documentation). Ids run
/// from 0, class by class. Files `meshes/S<digits>.off` left by an earlier, larger run are removed,
/// so that the folder holds exactly the listed models; other files are left alone.
///
/// \param out_dir the output folder
/// \param options seed, models per class, classes, vertex target, threads, progress callback
/// \returns the list of the files and classes written
/// \throws Invalid_input if the folder cannot be created or written, if there is no class or no
///         model, or if a class is listed twice
/// \throws Numerical_error if a model could not be meshed
inline Synthetic_dataset make_synthetic_dataset(const std::string& out_dir,
                                                const Synthetic_dataset_options& options = Synthetic_dataset_options())
{
  namespace fs = std::filesystem;
  namespace syn = internal::synthetic;
  const auto t0 = std::chrono::steady_clock::now();
  if(options.classes.empty()) throw Invalid_input(out_dir, "no class to generate");
  if(options.models_per_class == 0) throw Invalid_input(out_dir, "models_per_class must be at least 1");
  for(std::size_t i = 0; i < options.classes.size(); ++i)
    for(std::size_t j = i + 1; j < options.classes.size(); ++j)
      if(options.classes[i] == options.classes[j])
        throw Invalid_input(out_dir, "class '" + synthetic_class_name(options.classes[i]) + "' is listed twice");
  if(options.target_number_of_vertices < 100)
    throw Invalid_input(out_dir, "target_number_of_vertices must be at least 100");

  Synthetic_dataset ds;
  ds.directory = out_dir;
  ds.mesh_directory = (fs::path(out_dir) / "meshes").string();
  ds.cla_file = (fs::path(out_dir) / options.cla_file_name).string();
  ds.csv_file = (fs::path(out_dir) / "classes.csv").string();
  {
    std::error_code ec;
    fs::create_directories(ds.mesh_directory, ec);
    if(ec || !fs::is_directory(ds.mesh_directory))
      throw Invalid_input(ds.mesh_directory, "cannot create the folder" + (ec ? ": " + ec.message() : std::string()));
  }
  const std::size_t n = options.classes.size() * options.models_per_class;
  for(Synthetic_class c : options.classes) ds.class_names.push_back(synthetic_class_name(c));
  ds.models.resize(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    Synthetic_dataset_entry& e = ds.models[i];
    e.id = std::to_string(i);
    e.stem = "S" + e.id;
    e.file = (fs::path(ds.mesh_directory) / (e.stem + ".off")).string();
    e.class_name = ds.class_names[i / options.models_per_class];
  }
  // Remove stale generated meshes.
  {
    std::error_code ec;
    for(const auto& de : fs::directory_iterator(ds.mesh_directory, ec))
    {
      const std::string name = de.path().filename().string();
      if(name.size() < 6 || name[0] != 'S' || name.substr(name.size() - 4) != ".off") continue;
      const std::string digits = name.substr(1, name.size() - 5);
      if(digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) continue;
      if(digits.size() > 1 && digits[0] == '0') continue;
      if(std::stoull(digits) >= n) fs::remove(de.path(), ec);
    }
  }

  std::size_t done = 0;
  std::mutex mutex;
  internal::parallel_for(n, options.number_of_threads, [&](std::size_t i) {
    Synthetic_dataset_entry& e = ds.models[i];
    const Synthetic_class c = options.classes[i / options.models_per_class];
    const std::size_t m = i % options.models_per_class;
    syn::Soup soup;
    e.info = syn::make_model_soup(c, m, m, options.seed, options.target_number_of_vertices, soup);
    syn::write_file(e.file, syn::off_text(soup));
    std::lock_guard<std::mutex> lock(mutex);
    ++done;
    if(options.progress) options.progress(done, n, e.file);
  });

  // .cla, classes.csv, stats.tsv, SOURCE.md
  {
    std::string cla = "PSB 1\n" + std::to_string(ds.class_names.size()) + " " + std::to_string(n) + "\n";
    std::string csv = "model,class\n";
    for(std::size_t c = 0; c < ds.class_names.size(); ++c)
    {
      cla += "\n" + ds.class_names[c] + " 0 " + std::to_string(options.models_per_class) + "\n";
      for(std::size_t m = 0; m < options.models_per_class; ++m)
      {
        const Synthetic_dataset_entry& e = ds.models[c * options.models_per_class + m];
        cla += e.id + "\n";
        csv += e.stem + "," + e.class_name + "\n";
      }
    }
    syn::write_file(ds.cla_file, cla);
    syn::write_file(ds.csv_file, csv);
    std::string tsv = "model\tclass\tV\tF\tboundary_edges\tcomponents\teuler\tarea\tvolume\tmeshings\tposes\n";
    for(const Synthetic_dataset_entry& e : ds.models)
    {
      tsv += e.stem + "\t" + e.class_name + "\t" + std::to_string(e.info.vertices) + "\t" + std::to_string(e.info.faces) +
             "\t0\t1\t2\t";
      syn::append_double(tsv, e.info.area);
      tsv += "\t";
      syn::append_double(tsv, e.info.volume);
      tsv += "\t" + std::to_string(e.info.meshing_attempts) + "\t" + std::to_string(e.info.pose_attempts) + "\n";
    }
    syn::write_file((fs::path(out_dir) / "stats.tsv").string(), tsv);
    std::string md = "# Synthetic non-rigid dataset (generated)\n\n"
                     "Generated by CGAL_bof " CGAL_BOF_VERSION_STRING " (`CGAL_bof::make_synthetic_dataset()`, "
                     "include/CGAL_bof/Datasets/make_synthetic_dataset.h): implicit smooth unions of capsules and "
                     "ellipsoids on posed skeletons, meshed with CGAL's Surface_mesher. Regenerate with\n\n"
                     "    bof_make_dataset OUT_DIR --seed " + std::to_string(options.seed) +
                     " --models-per-class " + std::to_string(options.models_per_class);
    if(options.classes != all_synthetic_classes())
    {
      md += " --classes ";
      for(std::size_t c = 0; c < ds.class_names.size(); ++c) md += (c ? "," : "") + ds.class_names[c];
    }
    if(options.target_number_of_vertices != 2500)
      md += " --target-vertices " + std::to_string(options.target_number_of_vertices);
    md += "\n\n- seed: " + std::to_string(options.seed) + "\n- classes: " + std::to_string(ds.class_names.size()) + " (";
    for(std::size_t c = 0; c < ds.class_names.size(); ++c) md += (c ? ", " : "") + ds.class_names[c];
    md += ")\n- models per class: " + std::to_string(options.models_per_class) +
          "\n- target vertices per model: " + std::to_string(options.target_number_of_vertices) +
          "\n- licence: generated data, no restriction.\n";
    syn::write_file((fs::path(out_dir) / "SOURCE.md").string(), md);
  }
  ds.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return ds;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_DATASETS_MAKE_SYNTHETIC_DATASET_H
