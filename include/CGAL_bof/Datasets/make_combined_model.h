// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_DATASETS_MAKE_COMBINED_MODEL_H
#define CGAL_BOF_DATASETS_MAKE_COMBINED_MODEL_H

/// \file make_combined_model.h
/// Combined queries (the seed paper's §7, its figure 6): two models, typically of different
/// classes, joined into **one connected closed 2-manifold triangle mesh** by a thin tubular bridge.
///
/// **Construction** (`make_combined_model(a, b, combined, np_a, np_b)`), with `u` the unit
/// `combination_axis` (default +x) and `ℓ = √((area(a) + area(b)) / 2)`:
/// 1. *Orientation.* If the signed volumes of `a` and `b` have opposite signs, the faces of `b` are
///    reversed, so that both parts (and the bridge) are oriented alike.
/// 2. *Placement.* `p_a` is the vertex of `a` farthest along `u` (largest `u · x`, smallest row on
///    ties), `p_b` the vertex of `b` farthest along `−u`. `b` is translated (not rotated, not
///    scaled) by `t = p_a − p_b + bridge_length · ℓ · u`: the two extreme points face each other
///    across a gap of `bridge_length · ℓ`, and the parts lie on either side of the slab
///    `u · p_a < u · x < u · p_a + bridge_length · ℓ`, so they never intersect each other.
/// 3. *Holes.* Around `p_a`, the faces are removed in the order of a sweep along `u` restricted to
///    the faces connected to `p_a`: starting from the faces around `p_a`, the next face is always
///    the one of largest `u · centroid` among the neighbours of the faces already removed (a
///    flooding from the extreme point, so the rim is close to a cross-section of the model by a
///    plane ⊥ `u`). The removal stops when the removed area reaches `bridge_hole_area` times the
///    area of `a`, and the cleaning rules of `make_partial_model()` are applied. The hole must be a
///    disk: one boundary loop and an Euler characteristic lowered by exactly one; otherwise one more
///    face is removed and the test repeated (at most 64 times). The same around `p_b`, along `−u`.
/// 4. *Bridge.* Both rims are parametrised by σ ∈ [0, 1), turning the same way around `u`:
///    - by the *angle* around the line through the rim's centroid along `u` (σ = angle / 2π,
///      measured from a fixed direction `w ⊥ u`), when both rims turn exactly once around that
///      line in the same direction with no backward step of the angle larger than 0.15 rad (σ
///      follows the running maximum of the angle over the small backward steps). Points of equal
///      σ on the two rims then face each other, and the tube is a ruled surface between two
///      cross-sections;
///    - else by normalised *arc length*, starting at the rim vertex farthest along `w`.
///
///    Let `c_a`, `c_b` be the centroids of the rims, `a(σ)`, `b(σ)` their points, and `m` the number
///    of interior rings (the distance between `c_a` and `c_b` divided by the mean rim edge length,
///    minus one; at least 1, at most 200). Every interior ring has one vertex per parameter of a
///    vertex of either rim (the two sets merged), so that each rim edge rises straight to the first
///    ring; ring `j` (`τ = j / (m + 1)`) places the vertex of parameter σ at
///    `c(τ) + r(τ) ((1 − τ)(a(σ) − c_a) + τ (b(σ) − c_b))`, with `c(τ) = (1 − τ) c_a + τ c_b` and the
///    neck profile `r(τ) = 1 − (1 − bridge_neck) sin(π τ)` (`bridge_neck = 1`: the tube interpolates
///    the two rims linearly; `< 1`: it narrows in the middle). Consecutive rings, and each rim with
///    its neighbour ring, are joined by a strip of triangles that advances along the ring whose next
///    parameter is smaller (`n + n'` triangles for rings of `n` and `n'` vertices), oriented like
///    the two parts.
///
/// **Output.** The vertices of `a` that remain (in the order of its rows), then those of `b`
/// (translated, in the order of its rows), then the interior ring vertices of the bridge, ring by
/// ring (`Combined_model_report` gives the three counts, so that a vertex row tells its part). The
/// faces of the parts keep their orientation (those of `b` reversed in case 1). For closed inputs of
/// Euler characteristics χ_a, χ_b the result is closed with χ = χ_a + χ_b − 2 (two spheres give a
/// sphere). Its area is the sum of the areas minus the holes plus the bridge (about
/// `perimeter · gap`; with the defaults, on the 200 pairs of prepared SHREC'10 models below, the
/// total is 1.8% above the sum on average, 4% at most). The construction is deterministic (no random choice).
///
/// **Geometry.** The parts never intersect each other (step 2), but the bridge is not checked for
/// intersections. Measured on the 200 pairs (T_i, T_(7i+3 mod 200)) of the prepared SHREC'10
/// non-rigid models with the defaults: 175 used the angular parametrisation; in 195 the bridge
/// intersects neither itself nor the parts; in the 5 others 3 to 7 triangles next to a rim touch
/// a neighbour (a rim far from a planar cross-section). The spectral pipeline is intrinsic and does
/// not see such contacts.
///
/// **Errors** (`Invalid_input`): an input that is empty, not a triangle mesh, not closed, not
/// connected or with a non-manifold vertex; a zero or non-finite axis; `bridge_length` not in
/// (0, 10]; `bridge_hole_area` not in (0, 0.2]; `bridge_neck` not in (0, 4]; a hole that cannot be
/// made a disk.

#include <CGAL_bof/Datasets/make_partial_model.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofDatasets
/// What `make_combined_model()` built.
struct Combined_model_report
{
  /// The unit axis `u` along which `b` was placed beside `a`.
  std::array<double, 3> axis = {{1, 0, 0}};
  /// The translation applied to `b`.
  std::array<double, 3> translation = {{0, 0, 0}};
  /// Input rows of the extreme vertices `p_a` (in `a`) and `p_b` (in `b`), the hole centres.
  std::size_t center_a = 0;
  std::size_t center_b = 0; ///< the vertex of `b` at the centre of its hole
  /// Whether the faces of `b` were reversed to match the orientation of `a`.
  bool b_reversed = false;
  /// Whether the rims were parametrised by their angle around the axis (else by arc length).
  bool angular_parametrization = false;
  /// Areas of `a` and `b`, of the holes cut in them, of the bridge, and of the result.
  double area_a = 0;
  double area_b = 0; ///< area of `b`
  double hole_area_a = 0; ///< area removed from `a` by its hole
  double hole_area_b = 0; ///< area removed from `b` by its hole
  double bridge_area = 0; ///< area of the tube
  double combined_area = 0; ///< area of the result
  /// The gap between `p_a` and the translated `p_b` (mesh units): `bridge_length · ℓ`.
  double gap = 0;
  /// Vertex rows of the result: `[0, vertices_from_a)` come from `a`, the next `vertices_from_b`
  /// from `b`, the last `bridge_vertices` are the interior ring vertices of the bridge.
  std::size_t vertices_from_a = 0;
  std::size_t vertices_from_b = 0; ///< vertices of the result that come from `b` (they follow those of `a`)
  std::size_t bridge_vertices = 0; ///< vertices of the tube (they come last)
  /// Faces of the result that come from `a`, from `b`, and the faces of the bridge.
  std::size_t faces_from_a = 0;
  std::size_t faces_from_b = 0; ///< faces of the result that come from `b`
  std::size_t bridge_faces = 0; ///< faces of the tube
  /// Vertices of the two rims, and interior rings of the bridge.
  std::size_t rim_a_vertices = 0;
  std::size_t rim_b_vertices = 0; ///< vertices on the rim of the hole of `b`
  std::size_t bridge_rings = 0; ///< rings of vertices inside the tube
  /// Euler characteristic V − E + F of the result.
  long euler_characteristic = 0;

  /// Number of vertices of the result.
  std::size_t vertices() const { return vertices_from_a + vertices_from_b + bridge_vertices; }
  /// Number of faces of the result.
  std::size_t faces() const { return faces_from_a + faces_from_b + bridge_faces; }

  /// One line for logs.
  std::string summary() const
  {
    std::ostringstream s;
    s << "combined: " << vertices() << " vertices (" << vertices_from_a << " from a, " << vertices_from_b
      << " from b, " << bridge_vertices << " in the bridge), " << faces() << " faces, area " << combined_area
      << " (a " << area_a << " + b " << area_b << " - holes " << hole_area_a + hole_area_b << " + bridge "
      << bridge_area << "), bridge of " << bridge_rings << " rings between rims of " << rim_a_vertices << " and "
      << rim_b_vertices << " vertices (" << (angular_parametrization ? "angle" : "arc length") << "), gap " << gap << ", Euler characteristic " << euler_characteristic;
    if(b_reversed) s << ", b reversed";
    return s.str();
  }
};

/// \cond SKIP_IN_MANUAL
namespace internal {
namespace combined {

typedef std::array<double, 3> Vec;

inline Vec sub(const Vec& a, const Vec& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
inline Vec add(const Vec& a, const Vec& b) { return {{a[0] + b[0], a[1] + b[1], a[2] + b[2]}}; }
inline Vec mul(double s, const Vec& a) { return {{s * a[0], s * a[1], s * a[2]}}; }
inline Vec cross(const Vec& a, const Vec& b)
{
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

inline Vec to_vec(const std::array<double, 3>& v) { return v; }
template <class Vector>
Vec to_vec(const Vector& v)
{
  return {{CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z())}};
}

// Signed volume of a closed triangle soup (positive for outward faces).
inline double signed_volume(const Mesh_arrays& m)
{
  double v = 0;
  for(const auto& t : m.triangles)
  {
    const Vec &a = m.points[std::size_t(t[0])], &b = m.points[std::size_t(t[1])], &c = m.points[std::size_t(t[2])];
    v += partial::dot3(a, cross(b, c));
  }
  return v / 6.0;
}

// Checks a part: the checks of make_partial_model() plus closedness.
inline void check_part(const partial::Surface& s, const std::string& name)
{
  partial::check_input(s, name);
  for(const auto& e : s.topology.edges())
    if(e.faces[1] == Mesh_topology::no_face)
      throw Invalid_input(name, "the mesh is not closed (it has boundary edges); a combined model joins closed meshes");
  if(s.topology.number_of_non_manifold_edges() != 0) throw Invalid_input(name, "the mesh has non-manifold edges");
}

struct Hole
{
  std::vector<char> keep;
  std::vector<int> rim; // vertex rows, in the direction of the boundary (opposite to the kept faces)
  double area = 0;
};

// The boundary loop of a selection with exactly one loop (rows, boundary direction).
inline std::vector<int> single_boundary_loop(const partial::Surface& s, const std::vector<char>& keep)
{
  for(std::size_t f = 0; f < s.number_of_faces(); ++f)
  {
    if(!keep[f]) continue;
    for(int k = 0; k < 3; ++k)
    {
      const int g = s.other_face(s.topology.face_edges(f)[std::size_t(k)], int(f));
      if(g == Mesh_topology::no_face || !keep[std::size_t(g)])
        return partial::boundary_loop_from(s, keep, s.mesh.triangles[f][std::size_t((k + 1) % 3)]);
    }
  }
  return {};
}

// Faces in the order of a sweep along `dir` restricted to the faces connected to `center`: starting
// from the faces around `center`, the next face is always the one of largest `dir · centroid`
// among the neighbours of the faces already taken (a flooding from the extreme point).
inline std::vector<int> sweep_order(const partial::Surface& s, std::size_t center, const Vec& dir)
{
  const std::size_t nf = s.number_of_faces();
  typedef std::pair<double, int> Item;
  std::priority_queue<Item> queue; // largest key first; ties: largest index (deterministic)
  std::vector<char> queued(nf, 0);
  std::vector<int> order;
  order.reserve(nf);
  for(int i = s.vf_start[center]; i < s.vf_start[center + 1]; ++i)
  {
    const int f = s.vf[std::size_t(i)];
    queued[std::size_t(f)] = 1;
    queue.push({partial::dot3(s.centroid[std::size_t(f)], dir), f});
  }
  while(!queue.empty())
  {
    const int f = queue.top().second;
    queue.pop();
    order.push_back(f);
    for(int e : s.topology.face_edges(std::size_t(f)))
    {
      const int g = s.other_face(e, f);
      if(g == Mesh_topology::no_face || queued[std::size_t(g)]) continue;
      queued[std::size_t(g)] = 1;
      queue.push({partial::dot3(s.centroid[std::size_t(g)], dir), g});
    }
  }
  return order;
}

// A disk-shaped hole of about `target` area around the vertex row `center`, cut by the sweep
// along `dir` (see step 3).
inline Hole cut_hole(const partial::Surface& s, std::size_t center, const Vec& dir, double target, const std::string& name)
{
  long euler_input = 0;
  partial::count_boundary_loops(s, std::vector<char>(s.number_of_faces(), 1), &euler_input);
  const std::vector<int> order = sweep_order(s, center, dir);
  std::size_t k = 0;
  double acc = 0;
  while(k < order.size() && acc < target) acc += s.face_area[std::size_t(order[k++])];
  for(int tries = 0; tries < 64 && k < order.size(); ++tries, ++k)
  {
    partial::Selection sel = partial::evaluate_prefix(s, order, k);
    long euler = 0;
    const std::size_t loops = partial::count_boundary_loops(s, sel.keep, &euler);
    if(loops != 1 || euler != euler_input - 1) continue;
    Hole h;
    h.rim = single_boundary_loop(s, sel.keep);
    if(h.rim.size() < 3) continue;
    h.keep = std::move(sel.keep);
    h.area = sel.removed_area;
    return h;
  }
  throw Invalid_input(name, "could not cut a disk-shaped hole of area " + std::to_string(target) +
                                " around vertex " + std::to_string(center));
}

// A closed polyline with parameters in [0, 1) (normalised arc length or angle, see step 4).
struct Rim
{
  std::vector<Vec> points;
  std::vector<double> param; // increasing, in [0, 1); param[0] = 0 for the arc length
  Vec centroid = {{0, 0, 0}};
  double perimeter = 0;
  std::size_t start = 0; // index, in the input loop, of points[0]

  // The point at the parameter t in [0, 1), linearly interpolated.
  Vec at(double t) const
  {
    const std::vector<Vec>& x = points;
    const std::size_t n = points.size();
    if(t < param[0]) t += 1;
    const std::size_t i = std::size_t(std::upper_bound(param.begin(), param.end(), t) - param.begin()) - 1;
    const double t0 = param[i], t1 = i + 1 < n ? param[i + 1] : param[0] + 1;
    const double s = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
    return add(x[i], mul(s, sub(x[(i + 1) % n], x[i])));
  }
};

// Centroid of a closed polygon as a curve (length-weighted midpoints of the edges), and its length.
inline Vec polyline_centroid(const std::vector<Vec>& pts, double& length)
{
  const std::size_t n = pts.size();
  length = 0;
  Vec c = {{0, 0, 0}};
  for(std::size_t i = 0; i < n; ++i)
  {
    const Vec& a = pts[i];
    const Vec& b = pts[(i + 1) % n];
    const double l = partial::dist3(a, b);
    c = add(c, mul(0.5 * l, add(a, b)));
    length += l;
  }
  return length > 0 ? mul(1.0 / length, c) : pts[0];
}

// Largest backward step of the angle along a rim that the angular parametrisation tolerates
// (radians); the parameter follows the running maximum of the angle over such steps.
constexpr double max_backward_step = 0.15;

// The angle of each point around the axis u through the centroid, measured from w in the plane
// (w, u × w); returns +1 or -1 when the loop turns exactly once around the axis (in that
// direction) with no backward step larger than max_backward_step, 0 otherwise.
inline int angular_winding(const std::vector<Vec>& pts, const Vec& u, const Vec& w, std::vector<double>& angle)
{
  const double pi = 3.14159265358979323846;
  double length = 0;
  const Vec c = polyline_centroid(pts, length);
  const Vec v = cross(u, w);
  const std::size_t n = pts.size();
  angle.resize(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    const Vec d = sub(pts[i], c);
    angle[i] = std::atan2(partial::dot3(d, v), partial::dot3(d, w));
  }
  double total = 0, smallest = std::numeric_limits<double>::infinity(), largest = -smallest;
  for(std::size_t i = 0; i < n; ++i)
  {
    double delta = angle[(i + 1) % n] - angle[i];
    while(delta > pi) delta -= 2 * pi;
    while(delta <= -pi) delta += 2 * pi;
    total += delta;
    smallest = std::min(smallest, delta);
    largest = std::max(largest, delta);
  }
  if(std::abs(total - 2 * pi) < 1e-6 && smallest > -max_backward_step) return 1;
  if(std::abs(total + 2 * pi) < 1e-6 && largest < max_backward_step) return -1;
  return 0;
}

// The rim of the loop `pts`: parametrised by the angle around u (sign = the winding of
// angular_winding(), both rims alike), starting at the smallest angle; or, with sign = 0, by the
// normalised arc length, starting at the point farthest along w.
inline Rim make_rim(std::vector<Vec> pts, const Vec& u, const Vec& w, int sign)
{
  const double pi = 3.14159265358979323846;
  Rim r;
  const std::size_t n = pts.size();
  r.centroid = polyline_centroid(pts, r.perimeter);
  std::vector<double> param(n, 0.0);
  if(sign != 0)
  {
    std::vector<double> angle;
    angular_winding(pts, u, w, angle);
    for(std::size_t i = 0; i < n; ++i)
    {
      double a = double(sign) * angle[i];
      if(a < 0) a += 2 * pi;
      param[i] = std::min(a / (2 * pi), std::nextafter(1.0, 0.0));
    }
    r.start = std::size_t(std::min_element(param.begin(), param.end()) - param.begin());
    // small backward steps: the parameter is the running maximum of the unwrapped angle
    std::rotate(param.begin(), param.begin() + std::ptrdiff_t(r.start), param.end());
    for(std::size_t i = 1; i < n; ++i)
    {
      if(param[i] < param[i - 1] && param[i - 1] - param[i] < 0.5) param[i] = param[i - 1];
    }
    std::rotate(param.begin(), param.begin() + std::ptrdiff_t(n - r.start), param.end());
  }
  else
  {
    double best = -std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i < n; ++i)
    {
      const double x = partial::dot3(sub(pts[i], r.centroid), w);
      if(x > best)
      {
        best = x;
        r.start = i;
      }
    }
  }
  std::rotate(pts.begin(), pts.begin() + std::ptrdiff_t(r.start), pts.end());
  std::rotate(param.begin(), param.begin() + std::ptrdiff_t(r.start), param.end());
  if(sign == 0)
  {
    double s = 0;
    for(std::size_t i = 1; i < n; ++i)
    {
      s += partial::dist3(pts[i - 1], pts[i]);
      param[i] = r.perimeter > 0 ? s / r.perimeter : double(i) / double(n);
    }
  }
  r.points = std::move(pts);
  r.param = std::move(param);
  return r;
}

// Joins ring P (indices p, parameters sp, edges used as p[i] -> p[i+1]) and ring Q (indices q,
// parameters sq, edges used as q[k+1] -> q[k]) by a strip of |P| + |Q| triangles.
inline void zip_rings(const std::vector<int>& p, const std::vector<double>& sp, const std::vector<int>& q,
                      const std::vector<double>& sq, std::vector<std::array<int, 3>>& out)
{
  const std::size_t np = p.size(), nq = q.size();
  std::size_t i = 0, k = 0;
  while(i < np || k < nq)
  {
    const double next_p = i + 1 < np ? sp[i + 1] : sp[0] + 1, next_q = k + 1 < nq ? sq[k + 1] : sq[0] + 1;
    const bool advance_p = k == nq || (i < np && next_p <= next_q);
    if(advance_p)
    {
      out.push_back({{p[i % np], p[(i + 1) % np], q[k % nq]}});
      ++i;
    }
    else
    {
      out.push_back({{p[i % np], q[(k + 1) % nq], q[k % nq]}});
      ++k;
    }
  }
}

inline double triangle_area(const Vec& a, const Vec& b, const Vec& c)
{
  const Vec n = cross(sub(b, a), sub(c, a));
  return 0.5 * std::sqrt(partial::dot3(n, n));
}

} // namespace combined
} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofDatasets
/// Makes a combined model: `a` and `b` joined into one connected closed manifold triangle mesh by
/// a thin tubular bridge between a hole cut in each (see the file documentation for the
/// construction, the order of the output vertices and the errors).
///
/// \tparam TriangleMeshA, TriangleMeshB models of `FaceListGraph` whose faces are triangles
///         (closed, connected, 2-manifold: e.g. prepared meshes)
/// \tparam OutputMesh a model of `MutableFaceGraph`
/// \param a the first model (not modified, not moved)
/// \param b the second model (not modified; its copy in the result is translated)
/// \param combined receives the combined model (cleared first)
/// \param np_a optional named parameters of the construction and of `a`:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `combination_axis` | the direction `u` in which `b` is placed beside `a` (normalised) | `std::array<double, 3>` or a vector type with `x()`, `y()`, `z()` | `{1, 0, 0}` |
/// | `bridge_length` | the gap between the two extreme points, in units of `ℓ = √((area(a) + area(b)) / 2)`, in (0, 10] | `double` | `0.1` |
/// | `bridge_hole_area` | the area of the hole cut in each model, as a fraction of the area of that model, in (0, 0.2] | `double` | `0.01` |
/// | `bridge_neck` | radius of the middle of the bridge relative to its ends, in (0, 4] | `double` | `1` |
/// | `vertex_point_map` | the point of each vertex of `a` | a model of `ReadablePropertyMap` | `get_const_property_map(CGAL::vertex_point, a)` |
/// | `vertex_index_map` | row of each vertex of `a` | a model of `ReadablePropertyMap` | `CGAL::get_initialized_vertex_index_map(a, np_a)` |
/// \param np_b optional named parameters of `b`:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `vertex_point_map` | the point of each vertex of `b` | a model of `ReadablePropertyMap` | `get_const_property_map(CGAL::vertex_point, b)` |
/// | `vertex_index_map` | row of each vertex of `b` | a model of `ReadablePropertyMap` | `CGAL::get_initialized_vertex_index_map(b, np_b)` |
/// \returns the report (areas, vertex ranges of the parts, bridge, Euler characteristic)
/// \throws Invalid_input as listed in the file documentation
template <class TriangleMeshA, class TriangleMeshB, class OutputMesh,
          class NamedParametersA = CGAL::parameters::Default_named_parameters,
          class NamedParametersB = CGAL::parameters::Default_named_parameters>
Combined_model_report make_combined_model(const TriangleMeshA& a, const TriangleMeshB& b, OutputMesh& combined,
                                          const NamedParametersA& np_a = CGAL::parameters::default_values(),
                                          const NamedParametersB& np_b = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  namespace P = internal::partial;
  namespace C = internal::combined;
  typedef typename boost::property_traits<typename boost::property_map<OutputMesh, CGAL::vertex_point_t>::type>::value_type Point_out;
  typedef C::Vec Vec;

  Combined_model_report report;
  const Vec axis0 = C::to_vec(choose_parameter(get_parameter(np_a, internal_np::combination_axis), Vec{{1.0, 0.0, 0.0}}));
  const double length = choose_parameter(get_parameter(np_a, internal_np::bridge_length), 0.1);
  const double hole_fraction = choose_parameter(get_parameter(np_a, internal_np::bridge_hole_area), 0.01);
  const double neck = choose_parameter(get_parameter(np_a, internal_np::bridge_neck), 1.0);
  const double axis_norm = std::sqrt(P::dot3(axis0, axis0));
  if(!(axis_norm > 0) || !std::isfinite(axis_norm))
    throw Invalid_input("parameters", "combination_axis must be a non-zero finite vector");
  if(!(length > 0 && length <= 10)) throw Invalid_input("parameters", "bridge_length must be in (0, 10]");
  if(!(hole_fraction > 0 && hole_fraction <= 0.2)) throw Invalid_input("parameters", "bridge_hole_area must be in (0, 0.2]");
  if(!(neck > 0 && neck <= 4)) throw Invalid_input("parameters", "bridge_neck must be in (0, 4]");
  const Vec u = C::mul(1.0 / axis_norm, axis0);
  report.axis = u;

  // the parts as index arrays
  internal::Mesh_arrays arrays_a = internal::make_mesh_arrays(
      a, choose_parameter(get_parameter(np_a, CGAL::internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, a)),
      CGAL::get_initialized_vertex_index_map(a, np_a));
  internal::Mesh_arrays arrays_b = internal::make_mesh_arrays(
      b, choose_parameter(get_parameter(np_b, CGAL::internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, b)),
      CGAL::get_initialized_vertex_index_map(b, np_b));
  if(arrays_a.triangles.empty()) throw Invalid_input("mesh a", "the mesh has no faces");
  if(arrays_b.triangles.empty()) throw Invalid_input("mesh b", "the mesh has no faces");
  // 1. orientation
  const double vol_a = C::signed_volume(arrays_a), vol_b = C::signed_volume(arrays_b);
  if((vol_a < 0) != (vol_b < 0))
  {
    for(auto& t : arrays_b.triangles) std::swap(t[1], t[2]);
    report.b_reversed = true;
  }
  const P::Surface sa(std::move(arrays_a));
  const P::Surface sb(std::move(arrays_b));
  C::check_part(sa, "mesh a");
  C::check_part(sb, "mesh b");
  report.area_a = sa.area;
  report.area_b = sb.area;
  const double ell = std::sqrt((sa.area + sb.area) / 2);

  // 2. placement
  auto extreme = [&](const P::Surface& s, double sign) {
    std::size_t best = 0;
    double value = -std::numeric_limits<double>::infinity();
    std::vector<char> used(s.mesh.number_of_vertices(), 0);
    for(const auto& t : s.mesh.triangles)
      for(int v : t) used[std::size_t(v)] = 1;
    for(std::size_t v = 0; v < s.mesh.number_of_vertices(); ++v)
    {
      const double x = sign * P::dot3(s.mesh.points[v], u);
      if(used[v] && x > value)
      {
        value = x;
        best = v;
      }
    }
    return best;
  };
  report.center_a = extreme(sa, 1.0);
  report.center_b = extreme(sb, -1.0);
  report.gap = length * ell;
  const Vec t = C::add(C::sub(sa.mesh.points[report.center_a], sb.mesh.points[report.center_b]), C::mul(report.gap, u));
  report.translation = t;

  // 3. holes
  C::Hole ha = C::cut_hole(sa, report.center_a, u, hole_fraction * sa.area, "mesh a");
  C::Hole hb = C::cut_hole(sb, report.center_b, C::mul(-1.0, u), hole_fraction * sb.area, "mesh b");
  report.hole_area_a = ha.area;
  report.hole_area_b = hb.area;

  // output rows: kept vertices of a, then of b, then the bridge
  std::vector<Vec> points;
  std::vector<std::array<int, 3>> triangles;
  auto append_part = [&](const P::Surface& s, const C::Hole& h, const Vec& shift, std::size_t& nv, std::size_t& nf) {
    const int offset = int(points.size());
    std::vector<int> row(s.mesh.number_of_vertices(), -1);
    for(std::size_t f = 0; f < s.number_of_faces(); ++f)
      if(h.keep[f])
        for(int v : s.mesh.triangles[f]) row[std::size_t(v)] = 0;
    for(std::size_t v = 0; v < row.size(); ++v)
      if(row[v] == 0)
      {
        row[v] = int(points.size());
        points.push_back(C::add(s.mesh.points[v], shift));
      }
    for(std::size_t f = 0; f < s.number_of_faces(); ++f)
      if(h.keep[f])
      {
        const auto& tr = s.mesh.triangles[f];
        triangles.push_back({{row[std::size_t(tr[0])], row[std::size_t(tr[1])], row[std::size_t(tr[2])]}});
        ++nf;
      }
    nv = points.size() - std::size_t(offset);
    return row;
  };
  const std::vector<int> row_a = append_part(sa, ha, Vec{{0, 0, 0}}, report.vertices_from_a, report.faces_from_a);
  const std::vector<int> row_b = append_part(sb, hb, t, report.vertices_from_b, report.faces_from_b);

  // 4. bridge. Rim a in its boundary direction, rim b reversed: both then turn the same way
  // around u (for parts oriented alike), and the strips use the rim edges in the direction of the
  // boundary, as the faces that close the holes must.
  Vec w = std::abs(u[0]) <= std::abs(u[1]) && std::abs(u[0]) <= std::abs(u[2]) ? Vec{{1, 0, 0}}
          : (std::abs(u[1]) <= std::abs(u[2]) ? Vec{{0, 1, 0}} : Vec{{0, 0, 1}});
  w = C::cross(u, w);
  w = C::mul(1.0 / std::sqrt(P::dot3(w, w)), w);
  std::vector<int> loop_a = ha.rim, loop_b(hb.rim.rbegin(), hb.rim.rend());
  std::vector<Vec> pts_a, pts_b;
  for(int v : loop_a) pts_a.push_back(sa.mesh.points[std::size_t(v)]);
  for(int v : loop_b) pts_b.push_back(C::add(sb.mesh.points[std::size_t(v)], t));
  // angular parameters when both rims turn once, monotonically and alike, around u
  std::vector<double> angles;
  const int winding_a = C::angular_winding(pts_a, u, w, angles), winding_b = C::angular_winding(pts_b, u, w, angles);
  const int sign = winding_a == winding_b ? winding_a : 0;
  report.angular_parametrization = sign != 0;
  // the same rotation as make_rim applies, on the indices
  auto rotate_like = [&](std::vector<int>& idx, const std::vector<Vec>& pts) {
    const C::Rim r = C::make_rim(pts, u, w, sign);
    std::rotate(idx.begin(), idx.begin() + std::ptrdiff_t(r.start), idx.end());
    return r;
  };
  const C::Rim rim_a = rotate_like(loop_a, pts_a);
  const C::Rim rim_b = rotate_like(loop_b, pts_b);
  report.rim_a_vertices = loop_a.size();
  report.rim_b_vertices = loop_b.size();
  for(int& v : loop_a) v = row_a[std::size_t(v)];
  for(int& v : loop_b) v = row_b[std::size_t(v)];

  // the parameters of the interior rings: those of both rims (a ring vertex above every rim vertex)
  std::vector<double> ring_param(rim_a.param);
  ring_param.insert(ring_param.end(), rim_b.param.begin(), rim_b.param.end());
  std::sort(ring_param.begin(), ring_param.end());
  {
    std::vector<double> merged;
    for(double x : ring_param)
      if(merged.empty() || x - merged.back() > 1e-9) merged.push_back(x);
    ring_param.swap(merged);
  }
  const std::size_t N = ring_param.size();
  const double h = 0.5 * (rim_a.perimeter / double(loop_a.size()) + rim_b.perimeter / double(loop_b.size()));
  const double span = P::dist3(rim_a.centroid, rim_b.centroid);
  const double rings = h > 0 ? std::round(span / h) - 1 : 1;
  const std::size_t m = std::size_t(std::min(200.0, std::max(1.0, rings)));
  report.bridge_rings = m;
  const double pi = 3.14159265358979323846;
  std::vector<std::vector<int>> ring(m);
  const std::size_t first_bridge_vertex = points.size();
  for(std::size_t j = 0; j < m; ++j)
  {
    const double tau = double(j + 1) / double(m + 1), r = 1 - (1 - neck) * std::sin(pi * tau);
    const Vec c = C::add(C::mul(1 - tau, rim_a.centroid), C::mul(tau, rim_b.centroid));
    for(std::size_t k = 0; k < N; ++k)
    {
      const Vec da = C::sub(rim_a.at(ring_param[k]), rim_a.centroid), db = C::sub(rim_b.at(ring_param[k]), rim_b.centroid);
      ring[j].push_back(int(points.size()));
      points.push_back(C::add(c, C::mul(r, C::add(C::mul(1 - tau, da), C::mul(tau, db)))));
    }
  }
  report.bridge_vertices = points.size() - first_bridge_vertex;
  const std::size_t first_bridge_face = triangles.size();
  // rim a -> ring 0 -> ... -> ring m-1 -> rim b; each strip's lower ring is traversed forwards.
  // Ring j's edges are used backwards by the strip below it and forwards by the strip above: the
  // strip above must see it as the lower ring, so the orientation is consistent along the tube.
  C::zip_rings(loop_a, rim_a.param, ring[0], ring_param, triangles);
  for(std::size_t j = 0; j + 1 < m; ++j) C::zip_rings(ring[j], ring_param, ring[j + 1], ring_param, triangles);
  C::zip_rings(ring[m - 1], ring_param, loop_b, rim_b.param, triangles);
  report.bridge_faces = triangles.size() - first_bridge_face;
  for(std::size_t f = first_bridge_face; f < triangles.size(); ++f)
  {
    const auto& tr = triangles[f];
    report.bridge_area += C::triangle_area(points[std::size_t(tr[0])], points[std::size_t(tr[1])], points[std::size_t(tr[2])]);
  }
  report.combined_area = sa.area - ha.area + sb.area - hb.area + report.bridge_area;

  // check the soup (closed, manifold, connected) before building the mesh
  {
    internal::Mesh_arrays soup;
    soup.points = points;
    soup.triangles = triangles;
    const P::Surface s(std::move(soup));
    for(const auto& e : s.topology.edges())
      if(e.faces[1] == internal::Mesh_topology::no_face || s.topology.number_of_non_manifold_edges() != 0)
        throw Invalid_input("mesh", "the combined model is not closed (internal error of the bridge construction)");
    P::check_input(s, "combined mesh");
    P::count_boundary_loops(s, std::vector<char>(s.number_of_faces(), 1), &report.euler_characteristic);
  }
  P::build_mesh(combined, points.size(), triangles,
                [&](std::size_t i) { return Point_out(points[i][0], points[i][1], points[i][2]); }, "combined mesh");
  return report;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_DATASETS_MAKE_COMBINED_MODEL_H
