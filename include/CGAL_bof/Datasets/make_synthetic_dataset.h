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
/// oriented consistently (`CGAL::Polygon_mesh_processing::orient_polygon_soup()`), and all flipped if
/// the signed volume is negative (outward normals).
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
/// checked with CGAL's Polygon_mesh_processing: orientable without duplicating a vertex (no
/// non-manifold edge or vertex), closed, one connected component, Euler characteristic 2 (genus
/// 0), every limb tip within two radius bounds of a vertex. A restricted-Delaunay surface mesh (a subcomplex of a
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
/// **Determinism.** All random choices come from the library's generator (`internal::Random`,
/// xoshiro256** seeded through splitmix64) with a stream per (seed, class, model) for the
/// proportions and per (seed, class, pose) for the pose; no standard-library distribution and no
/// `CGAL::get_default_random()` is used. Surface_mesher keeps `std::set`s of vertex and cell
/// handles; with the time-stamped bases their order is the order of creation instead of the memory
/// address, so a model does not depend on what was computed before it in the process. The same seed
/// gives the same files, byte for byte, for any number of threads and any order of the classes
/// (with the same compiler, flags, libm and CPU; with others, e.g. with or without FMA contraction,
/// the last digits, and then possibly the meshes, may differ).
///
/// Dataset layout written by `make_synthetic_dataset()` (the layout of DESIGN.md §3):
/// - `meshes/S<id>.off` — ids 0..N-1 numbered class by class; ASCII OFF written by CGAL's OFF writer
///   (`CGAL::IO::write_OFF()`), 9 significant digits;
/// - `synthetic.cla` — PSB format (`PSB 1`, `numClasses numModels`, a blank line, then per class
///   `name 0 count` followed by one id per line, classes separated by a blank line);
/// - `classes.csv` — `model,class` with the file stems (`S12,snake`);
/// - `stats.tsv` — per model: class, vertices, faces, boundary edges, components, Euler
///   characteristic, area, volume, number of meshings and of poses tried;
/// - `SOURCE.md` — how the folder was generated (seed, options, library version).
///
/// Licence note: the generator uses CGAL's Surface_mesher package (GPL-3.0-or-later or commercial);
/// the rest of the library does not need it. It is included by the implementation only
/// (`internal/synthetic_meshing.h`): with `CGAL_BOF_SEPARATE_COMPILATION` (config.h) a program that
/// includes this header does not compile it; header-only, including this header costs about 15 s
/// of compile time per translation unit.
///
/// Files: the skeletons of the classes are in `internal/synthetic_skeleton.h`, the posed shape and
/// its implicit function in `internal/synthetic_shape.h`, the meshing and the checks in
/// `internal/synthetic_meshing.h`, the file output in `internal/make_synthetic_dataset_impl.h`.


#include <CGAL_bof/config.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/parameters.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <cstdint>
#include <functional>
#include <string>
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
CGAL_BOF_INLINE std::vector<Synthetic_class> all_synthetic_classes();

/// \ingroup PkgCGAL_bofDatasets
/// The name of a class as written in the `.cla` file (`"quadruped"`, `"humanoid"`, ...).
CGAL_BOF_INLINE std::string synthetic_class_name(Synthetic_class c);

/// \ingroup PkgCGAL_bofDatasets
/// The class of a name given by `synthetic_class_name()`.
/// \throws Invalid_input for an unknown name
CGAL_BOF_INLINE Synthetic_class synthetic_class_from_name(const std::string& name);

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

// A triangle soup: the mesh of one model as generated.
struct Soup
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
};

// The whole generation of one model, as an oriented soup (make_synthetic_dataset_impl.h).
CGAL_BOF_INLINE Synthetic_model_info make_model_soup(Synthetic_class c, std::size_t model_index, std::size_t pose_index,
                                                     std::uint64_t seed, std::size_t target, Soup& out);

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
CGAL_BOF_INLINE Synthetic_dataset make_synthetic_dataset(const std::string& out_dir,
                                                const Synthetic_dataset_options& options = Synthetic_dataset_options());


} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Datasets/internal/make_synthetic_dataset_impl.h>
#endif

#endif // CGAL_BOF_DATASETS_MAKE_SYNTHETIC_DATASET_H
