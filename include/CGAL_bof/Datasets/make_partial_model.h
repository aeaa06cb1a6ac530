// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_DATASETS_MAKE_PARTIAL_MODEL_H
#define CGAL_BOF_DATASETS_MAKE_PARTIAL_MODEL_H

/// \file make_partial_model.h
/// Partial queries (the seed paper's §7): a copy of a closed triangle mesh with a part of its
/// surface removed, the removed fraction of the **area** being a parameter.
///
/// **Modes** (`Partial_mode`). Each mode defines an order of the faces; the removed part is a
/// prefix of that order (whole faces: faces are never split):
/// | mode | removed part | order of the faces |
/// |---|---|---|
/// | `BALL` | a ball around an extremity | distance from the centre vertex to the face (mean of its three vertex distances); the faces of the centre's 1-ring come first |
/// | `PLANE` | the half-space beyond a plane | decreasing `n · centroid` for a random unit normal `n` |
/// | `GROW` | a random region grown from a face | arrival time of a front grown across the edges from a random seed face with a random, smoothly varying speed |
/// - `BALL`: the distance is the geodesic distance (`Ball_distance::GEODESIC`, default: Dijkstra on
///   the edges improved by the planar unfolding update of fast marching inside each triangle, so
///   that balls are round and not polygons of the edge graph) or the diffusion distance
///   (`Ball_distance::DIFFUSION`, from the eigenbasis, at the time `ball_diffusion_time`). The centre
///   is the vertex `ball_center` if given; else one of `ball_center_candidates` (e.g. the feature
///   points of the model); else one of the feature points `detect_feature_points()` finds with the
///   eigenbasis (`eigenbasis`, or computed). The candidate is chosen from the seed (uniformly).
/// - `PLANE`: `n` is uniform on the sphere (from the seed); the faces whose centroid is farthest
///   along `n` are removed first, so the removed part is `{n · x > offset}`.
/// - `GROW`: first-passage growth on the dual graph: the seed face is drawn with a probability
///   proportional to its area; crossing from a face to a neighbour costs the distance between their
///   centroids times `exp(ξ(x))`, where ξ is a random smooth field (the sum of 8 plane waves of
///   random directions and phases, of wavelength `0.5 √area`, normalised to unit variance) evaluated
///   at the middle of the shared edge; faces are removed in the order of arrival. The region is
///   connected, irregular (lobes where ξ is low) and different for every seed.
///
/// **Cleaning and area accounting.** Removing a set of whole faces can leave a surface that is not
/// a 2-manifold with boundary, or pieces that are not worth keeping. After the selection, the kept
/// faces are cleaned until none of these rules applies (each rule only removes faces):
/// 1. only the edge-connected component of kept faces of largest area is kept (so the result is one
///    component; the pieces cut off are counted as removed);
/// 2. a *pinched* vertex — whose kept faces form several fans, e.g. where two removed regions, or
///    two parts of the rim of one region, touch at a vertex — keeps its fan of largest area; the
///    faces of its other fans are removed (the vertex is not duplicated: no two boundary loops of
///    the result touch);
/// 3. an *ear* — a kept face with two or three edges on the rim of the removed part — is removed
///    (spikes of the jagged rim of a ball or a plane cut).
/// The removed fraction is measured **after** cleaning: `1 − kept area / area of the input`. The
/// length of the prefix is found by bisection so that this cleaned fraction is the closest to the
/// requested one (cleaning only adds to the prefix, so the prefix is shortened to compensate); the
/// result is accepted when it is within `area_tolerance` (default ±0.02 of the total area). When the
/// removal cannot reach the target — removing one more face cuts off a large piece, e.g. a plane
/// that separates two limbs — the next attempt uses the next candidate centre, a new plane or a new
/// seed face (`number_of_attempts`, default 8), all derived from `random_seed`.
///
/// **Output.** A new mesh (the input is not modified): the kept faces with their vertices (same
/// coordinates; isolated vertices are not copied), numbered in the order of the input, with the
/// orientation of the input. It is a connected 2-manifold triangle mesh with boundary (every vertex
/// is a single fan), ready for the pipeline: the level-curve stage drops the loops that reach the
/// boundary, and the source point moves as the project notes (algorithms.md §1.3) explain. The
/// result is not rescaled (its area is `1 − removed_fraction` times the input's); every later stage
/// is scale free. The same input and seed give the same output, for every `FaceGraph` model with the
/// same vertex and face order (e.g. `CGAL::Surface_mesh` and `CGAL::Polyhedron_3` read from the same
/// file).
///
/// **Errors** (`Invalid_input`): a fraction outside (0, 0.9]; an input that is empty, not a
/// triangle mesh, not connected, with a non-manifold vertex or without area; a remaining part with
/// fewer than `minimum_remaining_vertices` vertices (default 100) or less than
/// `minimum_remaining_area` of the area (default 0.05); a target that no attempt reaches.

#include <CGAL_bof/config.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/Feature_points/detect_feature_points.h>
#include <CGAL_bof/internal/mesh_topology.h>
#include <CGAL_bof/internal/random.h>
#include <CGAL_bof/parameters.h>
#include <CGAL_bof/Spectral/compute_laplace_beltrami_eigenbasis.h>
#include <CGAL_bof/Spectral/internal/mesh_arrays.h>
#include <CGAL_bof/Spectral/spectral_distances.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofDatasets
/// Which part of a model `make_partial_model()` removes (see the file documentation).
enum class Partial_mode
{
  BALL,  ///< a geodesic or diffusion-distance ball around an extremity
  PLANE, ///< the half-space beyond a random plane
  GROW   ///< a random region grown from a random face
};

/// \ingroup PkgCGAL_bofDatasets
/// The distance that defines the ball of `Partial_mode::BALL`.
enum class Ball_distance
{
  GEODESIC, ///< geodesic distance (edge Dijkstra with the fast-marching triangle update; default)
  DIFFUSION ///< diffusion distance of the eigenbasis at the time `ball_diffusion_time`
};

/// \ingroup PkgCGAL_bofDatasets
/// The name of a mode: `"ball"`, `"plane"`, `"grow"`.
CGAL_BOF_INLINE const char* partial_mode_name(Partial_mode mode);

/// \ingroup PkgCGAL_bofDatasets
/// The mode named `name` (`"ball"`, `"plane"` or `"grow"`).
/// \throws Invalid_input for any other name
CGAL_BOF_INLINE Partial_mode partial_mode_from_name(const std::string& name);

/// \ingroup PkgCGAL_bofDatasets
/// What `make_partial_model()` removed and produced.
struct Partial_model_report
{
  /// "Not applicable" value of the vertex / face rows below.
  static constexpr std::size_t none = static_cast<std::size_t>(-1);

  /// The mode.
  Partial_mode mode = Partial_mode::BALL;
  /// The distance of a ball (meaningful for `BALL` only).
  Ball_distance distance = Ball_distance::GEODESIC;
  /// The seed (`random_seed`).
  std::uint64_t seed = 0;
  /// The requested and the actual removed fractions of the area of the input (after cleaning).
  double requested_fraction = 0;
  double removed_fraction = 0; ///< the removed fraction of the input area, after cleaning
  /// Total area of the input and of the result.
  double input_area = 0;
  double remaining_area = 0; ///< area of the result
  /// Vertices and faces of the input and of the result.
  std::size_t input_vertices = 0;
  std::size_t input_faces = 0; ///< faces of the input
  std::size_t vertices = 0; ///< vertices of the result
  std::size_t faces = 0; ///< faces of the result
  /// Boundary loops of the result (the boundary components).
  std::size_t boundary_loops = 0;
  /// Euler characteristic V − E + F of the result.
  long euler_characteristic = 0;
  /// Attempts made (1 when the first centre / plane / seed face reached the target).
  std::size_t attempts = 0;
  /// Cleanings evaluated by the bisection of the accepted attempt.
  std::size_t evaluations = 0;
  /// Faces removed by the selection (the prefix of the order), and by the cleaning rules:
  /// components cut off, fans of pinched vertices, ears.
  std::size_t faces_selected = 0;
  std::size_t faces_removed_by_cleaning = 0; ///< faces removed by the cleaning rules
  /// Number of components cut off, of pinched vertices fixed and of ears removed.
  std::size_t components_dropped = 0;
  std::size_t pinched_vertices_fixed = 0; ///< pinched vertices fixed
  std::size_t ears_removed = 0; ///< ears removed
  /// `BALL`: input row of the centre vertex; `GROW`: none.
  std::size_t center_vertex = none;
  /// `GROW`: input index of the seed face (in the order of `faces(tm)`); else none.
  std::size_t seed_face = none;
  /// `BALL`: the centre point; `GROW`: the centroid of the seed face; `PLANE`: a point of the plane.
  std::array<double, 3> center = {{0, 0, 0}};
  /// `BALL`: the radius (distance of the last face removed by the selection); `GROW`: the
  /// arrival time of that face; `PLANE`: the offset (the plane is `normal · x = offset`).
  double radius = 0;
  /// `PLANE`: the unit normal, pointing into the removed half-space.
  std::array<double, 3> normal = {{0, 0, 0}};

  /// One line for logs.
  std::string summary() const;
};

/// \cond SKIP_IN_MANUAL
namespace internal {
namespace partial {

inline double dot3(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline double dist3(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  const double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
  return std::sqrt(x * x + y * y + z * z);
}

// Index-level view of a triangle mesh: arrays, edge topology, vertex -> incident faces, areas.
struct Surface
{
  Mesh_arrays mesh;
  Mesh_topology topology;
  std::vector<double> face_area;
  std::vector<std::array<double, 3>> centroid;
  std::vector<int> vf_start, vf; // faces around vertex v: vf[vf_start[v] .. vf_start[v+1])
  double area = 0;

  explicit Surface(Mesh_arrays m);

  std::size_t number_of_faces() const { return mesh.triangles.size(); }
  int other_face(int e, int f) const
  {
    const auto& ed = topology.edges()[std::size_t(e)];
    return ed.faces[0] == f ? ed.faces[1] : ed.faces[0];
  }
};

// Groups the kept faces around v into fans (connected through kept edges incident to v). Writes
// the faces in `local` and the fan of each in `fan`; returns the number of fans.
CGAL_BOF_INLINE std::size_t fans_around(const Surface& s, std::size_t v, const std::vector<char>& keep, std::vector<int>& local,
                               std::vector<int>& fan);

struct Cleaning_counts
{
  std::size_t components_dropped = 0, pinched_vertices = 0, ears = 0, faces = 0;
};

// Applies the cleaning rules of the file documentation to `keep` until none applies.
CGAL_BOF_INLINE void clean_selection(const Surface& s, std::vector<char>& keep, Cleaning_counts& counts);

// Boundary loops and Euler characteristic of the kept faces (a manifold selection).
CGAL_BOF_INLINE std::size_t count_boundary_loops(const Surface& s, const std::vector<char>& keep, long* euler = nullptr);

// The boundary loop through vertex `start` (vertex rows, in the direction not used by kept faces).
CGAL_BOF_INLINE std::vector<int> boundary_loop_from(const Surface& s, const std::vector<char>& keep, int start);

// Checks the input: faces, area, one component, manifold vertices.
CGAL_BOF_INLINE void check_input(const Surface& s, const std::string& source);

// Geodesic distances from `source`: label-correcting Dijkstra on the edges, with the planar
// unfolding update of fast marching (Kimmel & Sethian 1998) in every triangle with two reached
// vertices, accepted when the straight characteristic from the virtual source crosses the opposite
// edge. Never larger than the edge-graph distance.
CGAL_BOF_INLINE void geodesic_distances(const Surface& s, std::size_t source, std::vector<double>& d);

// Faces sorted by increasing key (ties by index).
CGAL_BOF_INLINE std::vector<int> order_by(const std::vector<double>& key);

// Ball order: mean vertex distance, the faces of the centre's 1-ring first.
CGAL_BOF_INLINE std::vector<double> ball_keys(const Surface& s, std::size_t center, const std::vector<double>& d);

// Grow order: arrival times of a random-speed front on the dual graph (see the file documentation).
CGAL_BOF_INLINE std::vector<double> grow_keys(const Surface& s, std::size_t seed_face, Random& random);

// The removal of a prefix of `order`, cleaned.
struct Selection
{
  std::vector<char> keep;
  std::size_t prefix = 0;
  double removed_area = 0;
  Cleaning_counts counts;
};

CGAL_BOF_INLINE Selection evaluate_prefix(const Surface& s, const std::vector<int>& order, std::size_t k);

// The prefix whose cleaned removed area is the closest to `target` (bisection on the prefix length
// for the first one whose cleaned removed area reaches the target; `evaluations` counts cleanings).
CGAL_BOF_INLINE Selection select_area(const Surface& s, const std::vector<int>& order, double target, std::size_t& evaluations);

// The part of make_partial_model() that does not depend on the mesh type: the attempts (the
// candidate centre rows `centers` in turn for BALL, with the embedding `diffusion` of the
// diffusion distance or, if null, the geodesic distance; new planes or seed faces drawn from
// `report.seed` for PLANE and GROW), the bisection of each, the checks of the accepted selection
// and the report. Returns the accepted selection; `kept_faces` receives its number of faces.
CGAL_BOF_INLINE Selection remove_part(const Surface& s, Partial_mode mode, double fraction, double tolerance,
                                      std::size_t attempts, std::size_t min_vertices, double min_area,
                                      const std::vector<std::size_t>& centers, const Spectral_embedding* diffusion,
                                      const std::string& source, Partial_model_report& report, std::size_t& kept_faces);

template <class P_out, class P_in>
P_out convert_point(const P_in& p)
{
  if constexpr(std::is_same<P_out, P_in>::value)
    return p;
  else
    return P_out(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

// Builds `out` from points and index triangles (a manifold soup); faces are added in breadth-first
// order over their edge adjacency so that every face after the first of a component is glued to
// the faces already there.
template <class OutputMesh, class PointOfRow>
void build_mesh(OutputMesh& out, std::size_t number_of_points, const std::vector<std::array<int, 3>>& triangles,
                const PointOfRow& point_of_row, const std::string& source)
{
  typedef typename boost::graph_traits<OutputMesh>::vertex_descriptor vertex_descriptor;
  CGAL::clear(out);
  auto vpm = get(CGAL::vertex_point, out);
  std::vector<vertex_descriptor> vs(number_of_points);
  for(std::size_t i = 0; i < number_of_points; ++i)
  {
    vs[i] = add_vertex(out);
    put(vpm, vs[i], point_of_row(i));
  }
  // breadth-first order of the faces
  std::vector<std::vector<std::pair<std::pair<int, int>, int>>> by_vertex(number_of_points);
  for(std::size_t f = 0; f < triangles.size(); ++f)
    for(int k = 0; k < 3; ++k)
      by_vertex[std::size_t(triangles[f][std::size_t(k)])].push_back({{triangles[f][std::size_t(k)], triangles[f][std::size_t((k + 1) % 3)]}, int(f)});
  std::vector<char> done(triangles.size(), 0);
  std::vector<int> queue;
  queue.reserve(triangles.size());
  for(std::size_t f0 = 0; f0 < triangles.size(); ++f0)
  {
    if(done[f0]) continue;
    done[f0] = 1;
    queue.push_back(int(f0));
    for(std::size_t head = queue.size() - 1; head < queue.size(); ++head)
    {
      const auto& t = triangles[std::size_t(queue[head])];
      for(int k = 0; k < 3; ++k)
      {
        const int a = t[std::size_t(k)], b = t[std::size_t((k + 1) % 3)];
        for(const auto& rec : by_vertex[std::size_t(b)]) // the face with the opposite edge b -> a
          if(rec.first.second == a && !done[std::size_t(rec.second)])
          {
            done[std::size_t(rec.second)] = 1;
            queue.push_back(rec.second);
          }
      }
    }
  }
  std::vector<vertex_descriptor> face(3);
  for(int f : queue)
  {
    for(int k = 0; k < 3; ++k) face[std::size_t(k)] = vs[std::size_t(triangles[std::size_t(f)][std::size_t(k)])];
    if(CGAL::Euler::add_face(face, out) == boost::graph_traits<OutputMesh>::null_face())
      throw Invalid_input(source, "could not build the output mesh (a face could not be added: the selection is not "
                                  "a manifold surface)");
  }
}

// The selection of the kept faces, as a new mesh (vertices in input row order); returns the input
// rows of the output vertices.
template <class OutputMesh, class PointOfInputRow>
std::vector<std::size_t> build_kept_mesh(const Surface& s, const std::vector<char>& keep, OutputMesh& out,
                                         const PointOfInputRow& point_of_input_row, const std::string& source)
{
  const std::size_t n = s.mesh.number_of_vertices();
  std::vector<int> new_index(n, -1);
  for(std::size_t f = 0; f < s.number_of_faces(); ++f)
    if(keep[f])
      for(int v : s.mesh.triangles[f]) new_index[std::size_t(v)] = 0;
  std::vector<std::size_t> origin;
  for(std::size_t v = 0; v < n; ++v)
    if(new_index[v] == 0)
    {
      new_index[v] = int(origin.size());
      origin.push_back(v);
    }
  std::vector<std::array<int, 3>> tris;
  for(std::size_t f = 0; f < s.number_of_faces(); ++f)
    if(keep[f])
    {
      const auto& t = s.mesh.triangles[f];
      tris.push_back({{new_index[std::size_t(t[0])], new_index[std::size_t(t[1])], new_index[std::size_t(t[2])]}});
    }
  build_mesh(out, origin.size(), tris, [&](std::size_t i) { return point_of_input_row(origin[i]); }, source);
  return origin;
}

} // namespace partial
} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofDatasets
/// Makes a partial model: a copy of `tm` with a part of its surface removed, `fraction` of its area
/// (see the file documentation for the modes, the cleaning, the area accounting and the errors).
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles (a prepared, closed,
///         connected mesh is the intended input; a mesh with boundary is accepted)
/// \tparam OutputMesh a model of `MutableFaceGraph` (e.g. the same type as `TriangleMesh`)
/// \param tm the complete model (not modified)
/// \param mode which part is removed
/// \param fraction the fraction of the area to remove, in (0, 0.9]
/// \param partial receives the partial model (cleared first)
/// \param np optional named parameters:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `random_seed` (CGAL's) | every random choice (centre, plane, seed face, the next attempts) | `unsigned int` | `0` |
/// | `area_tolerance` | accepted deviation of the removed fraction from `fraction` (fraction of the total area) | `double` | `0.02` |
/// | `number_of_attempts` | centres / planes / seed faces tried before giving up | `std::size_t` | `8` |
/// | `minimum_remaining_vertices` | fewer remaining vertices is an error | `std::size_t` | `100` |
/// | `minimum_remaining_area` | a smaller remaining fraction of the area is an error | `double` | `0.05` |
/// | `ball_distance` | `BALL`: geodesic or diffusion distance | `Ball_distance` | `GEODESIC` |
/// | `ball_center` | `BALL`: the centre vertex (then only one attempt) | `vertex_descriptor` | none |
/// | `ball_center_candidates` | `BALL`: the extremities to choose from (e.g. the feature points) | a range of `vertex_descriptor` | the feature points of `detect_feature_points()` |
/// | `ball_diffusion_time` | `DIFFUSION`: the time t (unit-area basis); ≤ 0 means `1 / λ_2` | `double` | `0` |
/// | `eigenbasis` | the eigenbasis of `tm` (same vertex index map), for the feature points and the diffusion distance | `const Laplace_beltrami_eigenbasis*` | `nullptr`: computed with `compute_laplace_beltrami_eigenbasis(tm, np)` when needed |
/// | `vertex_origin_output` | receives, for every vertex row of `partial`, the row of the same vertex in `tm` | `std::vector<std::size_t>*` | `nullptr` |
/// | `vertex_point_map` | the point of each vertex of `tm` | a model of `ReadablePropertyMap` | `get_const_property_map(CGAL::vertex_point, tm)` |
/// | `vertex_index_map` | row of each vertex of `tm` | a model of `ReadablePropertyMap` | `CGAL::get_initialized_vertex_index_map(tm, np)` |
/// Other named parameters are forwarded to `detect_feature_points()` and
/// `compute_laplace_beltrami_eigenbasis()` when they are called.
/// \returns the report (mode, requested and removed fractions, boundary loops, sizes, seed, ...)
/// \throws Invalid_input as listed in the file documentation
template <class TriangleMesh, class OutputMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Partial_model_report make_partial_model(const TriangleMesh& tm, Partial_mode mode, double fraction, OutputMesh& partial,
                                        const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::get_parameter_reference;
  using CGAL::parameters::is_default_parameter;
  namespace P = internal::partial;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::property_traits<typename boost::property_map<OutputMesh, CGAL::vertex_point_t>::type>::value_type Point_out;
  const std::string source = "mesh";

  Partial_model_report report;
  report.mode = mode;
  report.requested_fraction = fraction;
  report.seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
  report.distance = choose_parameter(get_parameter(np, internal_np::ball_distance), Ball_distance::GEODESIC);
  const double tolerance = choose_parameter(get_parameter(np, internal_np::area_tolerance), 0.02);
  const std::size_t attempts = choose_parameter(get_parameter(np, internal_np::number_of_attempts), std::size_t(8));
  const std::size_t min_vertices = choose_parameter(get_parameter(np, internal_np::minimum_remaining_vertices), std::size_t(100));
  const double min_area = choose_parameter(get_parameter(np, internal_np::minimum_remaining_area), 0.05);
  const Laplace_beltrami_eigenbasis* given_basis =
      choose_parameter(get_parameter(np, internal_np::eigenbasis), static_cast<const Laplace_beltrami_eigenbasis*>(nullptr));
  std::vector<std::size_t>* origin_out = internal::get_output_pointer(np, internal_np::vertex_origin_output,
                                                                      static_cast<std::vector<std::size_t>*>(nullptr));

  if(!(fraction > 0 && fraction <= 0.9))
    throw Invalid_input("parameters", "the fraction of the area to remove must be in (0, 0.9], not " + std::to_string(fraction));
  if(!(tolerance > 0 && tolerance < 1)) throw Invalid_input("parameters", "area_tolerance must be in (0, 1)");
  if(attempts == 0) throw Invalid_input("parameters", "number_of_attempts must be at least 1");

  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, tm));
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const P::Surface s(internal::make_mesh_arrays(tm, vpm, vim));
  P::check_input(s, source);
  const std::size_t n = s.mesh.number_of_vertices(), nf = s.number_of_faces();
  report.input_vertices = n;
  report.input_faces = nf;
  report.input_area = s.area;
  if(n < min_vertices)
    throw Invalid_input(source, "the remaining part is too small: the mesh has only " + std::to_string(n) +
                                    " vertices (at least " + std::to_string(min_vertices) + " must remain)");

  std::vector<vertex_descriptor> by_row(n);
  for(vertex_descriptor v : vertices(tm)) by_row[std::size_t(get(vim, v))] = v;

  // The eigenbasis, only when it is needed.
  Laplace_beltrami_eigenbasis computed_basis;
  auto basis = [&]() -> const Laplace_beltrami_eigenbasis& {
    if(given_basis != nullptr)
    {
      if(given_basis->number_of_vertices() != n)
        throw Invalid_input(source, "the eigenbasis does not belong to this mesh (" +
                                        std::to_string(given_basis->number_of_vertices()) + " rows for " +
                                        std::to_string(n) + " vertices)");
      return *given_basis;
    }
    if(computed_basis.empty()) computed_basis = compute_laplace_beltrami_eigenbasis(tm, np);
    return computed_basis;
  };

  // Candidate centres of a ball.
  std::vector<std::size_t> centers;
  if(mode == Partial_mode::BALL)
  {
    if constexpr(!is_default_parameter<NamedParameters, internal_np::ball_center_t>::value)
      centers.push_back(std::size_t(get(vim, get_parameter(np, internal_np::ball_center))));
    else if constexpr(!is_default_parameter<NamedParameters, internal_np::ball_center_candidates_t>::value)
    {
      for(const auto& v : get_parameter_reference(np, internal_np::ball_center_candidates))
        centers.push_back(std::size_t(get(vim, v)));
      if(centers.empty()) throw Invalid_input("parameters", "ball_center_candidates is empty");
    }
    else
    {
      std::vector<vertex_descriptor> fp;
      detect_feature_points(tm, basis(), std::back_inserter(fp), np);
      for(vertex_descriptor v : fp) centers.push_back(std::size_t(get(vim, v)));
    }
    if(centers.empty())
      throw Invalid_input(source, "no feature point was found to centre the ball on; give ball_center or "
                                  "ball_center_candidates");
    for(std::size_t c : centers)
      if(c >= n) throw Invalid_input("parameters", "a ball centre is not a vertex of the mesh");
  }
  std::unique_ptr<Spectral_embedding> diffusion;
  if(mode == Partial_mode::BALL && report.distance == Ball_distance::DIFFUSION)
  {
    const Laplace_beltrami_eigenbasis& b = basis();
    if(b.size() < 2) throw Invalid_input(source, "the diffusion distance needs an eigenbasis of at least 2 eigenpairs");
    const double t0 = choose_parameter(get_parameter(np, internal_np::ball_diffusion_time), 0.0);
    diffusion.reset(new Spectral_embedding(b, Diffusion_distance(t0 > 0 ? t0 : 1.0 / b.eigenvalue(1))));
  }

  std::size_t kept_faces = 0;
  const P::Selection accepted = P::remove_part(s, mode, fraction, tolerance, attempts, min_vertices, min_area, centers,
                                               diffusion.get(), source, report, kept_faces);

  std::vector<std::size_t> origin = P::build_kept_mesh(
      s, accepted.keep, partial,
      [&](std::size_t row) { return P::convert_point<Point_out>(get(vpm, by_row[row])); }, source);
  report.vertices = origin.size();
  report.faces = kept_faces;
  if(origin_out != nullptr) *origin_out = std::move(origin);
  return report;
}

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Datasets/internal/make_partial_model_impl.h>
#endif

#endif // CGAL_BOF_DATASETS_MAKE_PARTIAL_MODEL_H
