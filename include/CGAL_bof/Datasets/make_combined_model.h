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

#include <CGAL_bof/config.h>
#include <CGAL_bof/Datasets/make_partial_model.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <cmath>
#include <utility>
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
  std::string summary() const;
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
CGAL_BOF_INLINE double signed_volume(const Mesh_arrays& m);

// Checks a part: the checks of make_partial_model() plus closedness.
CGAL_BOF_INLINE void check_part(const partial::Surface& s, const std::string& name);

struct Hole
{
  std::vector<char> keep;
  std::vector<int> rim; // vertex rows, in the direction of the boundary (opposite to the kept faces)
  double area = 0;
};

// The boundary loop of a selection with exactly one loop (rows, boundary direction).
CGAL_BOF_INLINE std::vector<int> single_boundary_loop(const partial::Surface& s, const std::vector<char>& keep);

// Faces in the order of a sweep along `dir` restricted to the faces connected to `center`: starting
// from the faces around `center`, the next face is always the one of largest `dir · centroid`
// among the neighbours of the faces already taken (a flooding from the extreme point).
CGAL_BOF_INLINE std::vector<int> sweep_order(const partial::Surface& s, std::size_t center, const Vec& dir);

// A disk-shaped hole of about `target` area around the vertex row `center`, cut by the sweep
// along `dir` (see step 3).
CGAL_BOF_INLINE Hole cut_hole(const partial::Surface& s, std::size_t center, const Vec& dir, double target, const std::string& name);

// A closed polyline with parameters in [0, 1) (normalised arc length or angle, see step 4).
struct Rim
{
  std::vector<Vec> points;
  std::vector<double> param; // increasing, in [0, 1); param[0] = 0 for the arc length
  Vec centroid = {{0, 0, 0}};
  double perimeter = 0;
  std::size_t start = 0; // index, in the input loop, of points[0]

  // The point at the parameter t in [0, 1), linearly interpolated.
  Vec at(double t) const;
};

// Centroid of a closed polygon as a curve (length-weighted midpoints of the edges), and its length.
CGAL_BOF_INLINE Vec polyline_centroid(const std::vector<Vec>& pts, double& length);

// Largest backward step of the angle along a rim that the angular parametrisation tolerates
// (radians); the parameter follows the running maximum of the angle over such steps.
constexpr double max_backward_step = 0.15;

// The angle of each point around the axis u through the centroid, measured from w in the plane
// (w, u × w); returns +1 or -1 when the loop turns exactly once around the axis (in that
// direction) with no backward step larger than max_backward_step, 0 otherwise.
CGAL_BOF_INLINE int angular_winding(const std::vector<Vec>& pts, const Vec& u, const Vec& w, std::vector<double>& angle);

// The rim of the loop `pts`: parametrised by the angle around u (sign = the winding of
// angular_winding(), both rims alike), starting at the smallest angle; or, with sign = 0, by the
// normalised arc length, starting at the point farthest along w.
CGAL_BOF_INLINE Rim make_rim(std::vector<Vec> pts, const Vec& u, const Vec& w, int sign);

// Joins ring P (indices p, parameters sp, edges used as p[i] -> p[i+1]) and ring Q (indices q,
// parameters sq, edges used as q[k+1] -> q[k]) by a strip of |P| + |Q| triangles.
CGAL_BOF_INLINE void zip_rings(const std::vector<int>& p, const std::vector<double>& sp, const std::vector<int>& q,
                      const std::vector<double>& sq, std::vector<std::array<int, 3>>& out);

inline double triangle_area(const Vec& a, const Vec& b, const Vec& c)
{
  const Vec n = cross(sub(b, a), sub(c, a));
  return 0.5 * std::sqrt(partial::dot3(n, n));
}

// The checks of the parameters of make_combined_model(); returns the unit axis u.
CGAL_BOF_INLINE Vec check_combination_parameters(const Vec& axis0, double length, double hole_fraction, double neck);

// The part of make_combined_model() that does not depend on the mesh types: steps 1 to 4 of the
// file documentation on the index arrays of the parts, and the check of the result. Fills the
// report (but its axis) and the points and triangles of the combined model.
CGAL_BOF_INLINE void combine_parts(Mesh_arrays arrays_a, Mesh_arrays arrays_b, const Vec& u, double length,
                                   double hole_fraction, double neck, Combined_model_report& report,
                                   std::vector<Vec>& points, std::vector<std::array<int, 3>>& triangles);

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
  const Vec u = C::check_combination_parameters(axis0, length, hole_fraction, neck);
  report.axis = u;

  // the parts as index arrays
  internal::Mesh_arrays arrays_a = internal::make_mesh_arrays(
      a, choose_parameter(get_parameter(np_a, CGAL::internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, a)),
      CGAL::get_initialized_vertex_index_map(a, np_a));
  internal::Mesh_arrays arrays_b = internal::make_mesh_arrays(
      b, choose_parameter(get_parameter(np_b, CGAL::internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, b)),
      CGAL::get_initialized_vertex_index_map(b, np_b));
  std::vector<Vec> points;
  std::vector<std::array<int, 3>> triangles;
  C::combine_parts(std::move(arrays_a), std::move(arrays_b), u, length, hole_fraction, neck, report, points, triangles);
  P::build_mesh(combined, points.size(), triangles,
                [&](std::size_t i) { return Point_out(points[i][0], points[i][1], points[i][2]); }, "combined mesh");
  return report;
}

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Datasets/internal/make_combined_model_impl.h>
#endif

#endif // CGAL_BOF_DATASETS_MAKE_COMBINED_MODEL_H
