// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The Python module cgal_bof: the library on numpy arrays (vertices V: float64 n × 3, faces F:
// integer m × 3). Conventions are the library's (manual): the eigenpairs of S φ = λ M φ with S the
// positive semi-definite cotangent matrix and M the lumped (barycentric) mass, M-orthonormal
// eigenvectors, ascending eigenvalues; curves are T × 3 arrays (T = 100 samples, unit length,
// centred). Errors are Python exceptions: ValueError for bad input (naming the argument and the
// reason), RuntimeError otherwise; long work runs without the GIL.
#include <CGAL_bof/Curve_distance/Elastic_closed_curve_distance.h>
#include <CGAL_bof/Curve_distance/closed_curve_from_polyline.h>
#include <CGAL_bof/Feature_points/detect_feature_points.h>
#include <CGAL_bof/Index/Shape_index.h>
#include <CGAL_bof/Index/describe_shape.h>
#include <CGAL_bof/Level_curves/extract_shape_curves.h>
#include <CGAL_bof/Mapping_function/compute_mapping_function.h>
#include <CGAL_bof/Preparation/read_triangle_mesh.h>
#include <CGAL_bof/Retrieval/evaluate_retrieval.h>
#include <CGAL_bof/Spectral/Block_lanczos_traits.h>
#include <CGAL_bof/Spectral/Spectra_traits.h>
#include <CGAL_bof/Spectral/compute_laplace_beltrami_eigenbasis.h>
#include <CGAL_bof/Spectral/cotangent_laplacian.h>
#include <CGAL_bof/Spectral/spectral_distances.h>
#include <CGAL_bof/internal/parallel_for.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace py = pybind11;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> Vertex_array;
typedef Eigen::Matrix<long long, Eigen::Dynamic, 3, Eigen::RowMajor> Face_array;

namespace {

[[noreturn]] void bad(const std::string& argument, const std::string& reason) { throw py::value_error(argument + ": " + reason); }

// V as n × 3 float64 (no silent conversion from another dtype), finite: a view of the caller's
// buffer when it is C-contiguous (numpy's default), else a contiguous copy held by the result.
struct Vertex_view
{
  py::array_t<double, py::array::c_style | py::array::forcecast> array;
  Eigen::Map<const Vertex_array> rows{nullptr, 0, 3};
  Eigen::Index size() const { return rows.rows(); }
};
Vertex_view vertices_of(const py::array& V, const char* name = "V")
{
  if(V.ndim() != 2 || V.shape(1) != 3)
    bad(name, "must be an n x 3 array, got shape (" + [&] {
      std::string s;
      for(py::ssize_t i = 0; i < V.ndim(); ++i) s += (i ? ", " : "") + std::to_string(V.shape(i));
      return s;
    }() + ")");
  if(!py::dtype::of<double>().is(V.dtype())) bad(name, "must be float64, got " + std::string(py::str(V.dtype())));
  if(V.shape(0) < 3) bad(name, "needs at least 3 vertices");
  Vertex_view out;
  out.array = V.cast<py::array_t<double, py::array::c_style | py::array::forcecast>>();
  new(&out.rows) Eigen::Map<const Vertex_array>(out.array.data(), out.array.shape(0), 3);
  for(Eigen::Index i = 0; i < out.rows.rows(); ++i)
    if(!out.rows.row(i).allFinite()) bad(name, "vertex " + std::to_string(i) + " has a non-finite coordinate");
  return out;
}

// F as m × 3 integers in [0, n).
Face_array faces_of(const py::array& F, Eigen::Index n, const char* name = "F")
{
  if(F.ndim() != 2 || F.shape(1) != 3) bad(name, "must be an m x 3 array of vertex indices");
  if(py::dtype(F.dtype()).kind() != 'i' && py::dtype(F.dtype()).kind() != 'u')
    bad(name, "must be an integer array, got " + std::string(py::str(F.dtype())));
  if(F.shape(0) < 1) bad(name, "needs at least one face");
  const auto a = F.cast<py::array_t<long long, py::array::c_style | py::array::forcecast>>();
  Face_array out = Eigen::Map<const Face_array>(a.data(), a.shape(0), 3);
  for(Eigen::Index f = 0; f < out.rows(); ++f)
    for(int c = 0; c < 3; ++c)
      if(out(f, c) < 0 || out(f, c) >= n)
        bad(name, "face " + std::to_string(f) + " refers to vertex " + std::to_string(out(f, c)) + ", V has " +
                      std::to_string(n) + " vertices");
  return out;
}

// (V, F), checked, as a polygon soup.
struct Soup
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> faces;
};
Soup soup_of(const py::array& Va, const py::array& Fa)
{
  const Vertex_view view = vertices_of(Va);
  const auto& V = view.rows;
  const Face_array F = faces_of(Fa, V.rows());
  Soup s;
  for(Eigen::Index i = 0; i < V.rows(); ++i) s.points.emplace_back(V(i, 0), V(i, 1), V(i, 2));
  for(Eigen::Index f = 0; f < F.rows(); ++f) s.faces.push_back({std::size_t(F(f, 0)), std::size_t(F(f, 1)), std::size_t(F(f, 2))});
  return s;
}

// The mesh of (V, F) as given: vertex i of the mesh is row i of V (for per-vertex outputs).
Mesh mesh_as_given(const py::array& Va, const py::array& Fa)
{
  Soup soup = soup_of(Va, Fa);
  std::vector<Point>& points = soup.points;
  std::vector<std::vector<std::size_t>>& faces = soup.faces;
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(faces))
    bad("F", "is not an oriented manifold triangle mesh as given; call cgal_bof.prepare(V, F) first");
  Mesh tm;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, tm);
  return tm;
}

// The prepared mesh of (V, F) (repairs, largest components, unit area: the pipeline's input).
Mesh prepared_mesh(const py::array& Va, const py::array& Fa, CGAL_bof::Mesh_preparation_report* report = nullptr,
                   const std::string& name = "(V, F)")
{
  Soup soup = soup_of(Va, Fa);
  Mesh tm;
  CGAL_bof::Mesh_preparation_report r;
  {
    py::gil_scoped_release release;
    r = CGAL_bof::triangle_mesh_from_soup(std::move(soup.points), std::move(soup.faces), name, tm);
  }
  if(report) *report = r;
  return tm;
}

std::pair<Vertex_array, Face_array> arrays_of(const Mesh& tm)
{
  Vertex_array V(Eigen::Index(tm.number_of_vertices()), 3);
  std::vector<Eigen::Index> id(tm.num_vertices());
  Eigen::Index i = 0;
  for(Mesh::Vertex_index v : tm.vertices())
  {
    const Point& p = tm.point(v);
    V.row(i) << p.x(), p.y(), p.z();
    id[std::size_t(v)] = i++;
  }
  Face_array F(Eigen::Index(tm.number_of_faces()), 3);
  Eigen::Index f = 0;
  for(Mesh::Face_index fi : tm.faces())
  {
    int c = 0;
    for(Mesh::Vertex_index v : CGAL::vertices_around_face(tm.halfedge(fi), tm)) F(f, c++) = id[std::size_t(v)];
    ++f;
  }
  return {V, F};
}

py::dict report_dict(const CGAL_bof::Mesh_preparation_report& r)
{
  py::dict d;
  d["input_vertices"] = r.input_vertices;
  d["input_faces"] = r.input_faces;
  d["duplicate_points_merged"] = r.duplicate_points_merged;
  d["invalid_polygons_removed"] = r.invalid_polygons_removed;
  d["polygons_reoriented"] = r.polygons_reoriented;
  d["non_manifold_points_duplicated"] = r.non_manifold_points_duplicated;
  d["isolated_vertices_removed"] = r.isolated_vertices_removed;
  d["components"] = r.components;
  d["components_dropped"] = r.components_dropped;
  d["faces_dropped"] = r.faces_dropped;
  d["degenerate_faces"] = r.degenerate_faces;
  return d;
}

CGAL_bof::Closed_curve_3 curve_of(const py::array& c, const char* name)
{
  if(c.ndim() != 2 || c.shape(1) != 3) bad(name, "must be a T x 3 array (a closed polyline, the closing edge implicit)");
  if(!py::dtype::of<double>().is(c.dtype())) bad(name, "must be float64, got " + std::string(py::str(c.dtype())));
  const auto a = c.cast<py::array_t<double, py::array::c_style | py::array::forcecast>>();
  std::vector<Eigen::Vector3d> points;
  for(py::ssize_t i = 0; i < a.shape(0); ++i) points.emplace_back(a.at(i, 0), a.at(i, 1), a.at(i, 2));
  return CGAL_bof::closed_curve_from_polyline(points, 100, name);
}

// A basis from the arrays eigenbasis() returned.
CGAL_bof::Laplace_beltrami_eigenbasis basis_of(const Eigen::VectorXd& evals, const Eigen::MatrixXd& evecs, const Eigen::VectorXd& mass)
{
  if(evals.size() < 2) bad("evals", "needs at least 2 eigenvalues");
  if(evecs.cols() != evals.size()) bad("evecs", "must have one column per eigenvalue");
  if(mass.size() != evecs.rows()) bad("mass", "must have one entry per row of evecs");
  if(!evals.allFinite() || !evecs.allFinite() || !mass.allFinite()) bad("evals, evecs, mass", "have a non-finite entry");
  for(Eigen::Index i = 1; i < evals.size(); ++i)
    if(evals[i] < evals[i - 1]) bad("evals", "must be ascending (as eigenbasis() returns them)");
  if((mass.array() <= 0).any()) bad("mass", "must be positive");
  return CGAL_bof::Laplace_beltrami_eigenbasis(evals, evecs, mass);
}

// The basis of the mesh as given, on the library's defaults (k = 100, unit area).
CGAL_bof::Laplace_beltrami_eigenbasis default_basis(const Mesh& tm, std::size_t threads)
{
  py::gil_scoped_release release;
  return CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, CGAL_bof::parameters::number_of_threads(threads));
}

// Calls f with the eigensolver named by `solver`: "auto" (the library's default), "block" (the
// block method at any size), "spectra" (Spectra_traits with its defaults).
template <class F>
auto with_solver(const std::string& solver, F&& f)
{
  if(solver == "spectra") return f(CGAL_bof::Spectra_traits());
  if(solver == "block") return f(CGAL_bof::Block_lanczos_traits(1e-3, -1, 1e-10, 1000, 4, 4.0, 0));
  if(solver != "auto") bad("solver", "must be 'auto', 'block' or 'spectra' (got '" + solver + "')");
  return f(CGAL_bof::Block_lanczos_traits());
}

py::dict solver_report_dict(const CGAL_bof::Eigensolver_report& report)
{
  py::dict r;
  r["method"] = report.method;
  r["computed"] = report.computed;
  r["block_size"] = report.block_size;
  r["subspace_dimension"] = report.subspace_dimension;
  r["restarts"] = report.iterations;
  r["operations"] = report.operations;
  r["shift"] = report.shift;
  r["total_seconds"] = report.total_seconds;
  r["factorization_seconds"] = report.factorization_seconds;
  r["solve_seconds"] = report.solve_seconds;
  r["orthogonalization_seconds"] = report.orthogonalization_seconds;
  r["rayleigh_ritz_seconds"] = report.rayleigh_ritz_seconds;
  r["inertia_count"] = report.inertia_count;
  r["inertia_threshold"] = report.inertia_threshold;
  r["inertia_seconds"] = report.inertia_seconds;
  return r;
}

struct Index
{
  CGAL_bof::Shape_index index;
};

} // namespace

PYBIND11_MODULE(cgal_bof, m)
{
  m.doc() = "3D-model retrieval by bags of closed curves (CGAL_bof) on numpy arrays: V float64 n x 3, F integer m x 3";
  py::register_exception<CGAL_bof::Invalid_input>(m, "InvalidInput", PyExc_ValueError);

  m.def(
      "prepare",
      [](const py::array& V, const py::array& F) {
        CGAL_bof::Mesh_preparation_report r;
        const Mesh tm = prepared_mesh(V, F, &r);
        const auto a = arrays_of(tm);
        return py::make_tuple(a.first, a.second, report_dict(r));
      },
      py::arg("V"), py::arg("F"),
      "The pipeline's input mesh of (V, F): the soup repaired (duplicates merged, degenerate faces removed, "
      "orientations made consistent, non-manifold vertices split), small components dropped, scaled to unit area. "
      "Returns (V, F, report).");

  m.def(
      "read_mesh",
      [](const std::string& file) {
        Mesh tm;
        CGAL_bof::Mesh_preparation_report r;
        {
          py::gil_scoped_release release;
          r = CGAL_bof::read_triangle_mesh(file, tm);
        }
        const auto a = arrays_of(tm);
        return py::make_tuple(a.first, a.second, report_dict(r));
      },
      py::arg("file"),
      "Reads an OFF, PLY, OBJ or STL file and prepares it like prepare(): (V, F, report). ValueError naming the file "
      "and the reason when it cannot give a usable mesh.");

  m.def(
      "eigenbasis",
      [](const py::array& V, const py::array& F, std::size_t k, bool normalize_area, std::size_t threads,
         const std::string& solver, bool return_report) -> py::tuple {
        const Mesh tm = mesh_as_given(V, F);
        if(k < 1 || k >= tm.number_of_vertices())
          bad("k", std::to_string(k) + " eigenpairs of a mesh of " + std::to_string(tm.number_of_vertices()) +
                       " vertices (need 1 <= k < n)");
        const auto np = CGAL_bof::parameters::number_of_eigenpairs(k).normalize_area(normalize_area).number_of_threads(threads);
        CGAL_bof::Laplace_beltrami_eigenbasis basis = with_solver(solver, [&](const auto& traits) {
          py::gil_scoped_release release;
          return CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, np.spectral_traits(traits));
        });
        const CGAL_bof::Eigensolver_report report = basis.solver_report();
        // Zero-copy: the three arrays are views of the library's basis, which they keep alive.
        auto* b = new CGAL_bof::Laplace_beltrami_eigenbasis(std::move(basis));
        const py::capsule owner(b, [](void* p) { delete static_cast<CGAL_bof::Laplace_beltrami_eigenbasis*>(p); });
        const py::ssize_t n = py::ssize_t(b->number_of_vertices()), kk = py::ssize_t(b->size()), d = sizeof(double);
        const py::array values({kk}, {d}, b->eigenvalues().data(), owner);
        const py::array vectors({n, kk}, {d, d * n}, b->eigenvectors().data(), owner); // column-major (Fortran order)
        const py::array mass({n}, {d}, b->mass().data(), owner);
        if(!return_report) return py::make_tuple(values, vectors, mass);
        return py::make_tuple(values, vectors, mass, solver_report_dict(report));
      },
      py::arg("V"), py::arg("F"), py::arg("k") = 100, py::arg("normalize_area") = true, py::arg("threads") = 0,
      py::arg("solver") = "auto", py::arg("return_report") = false,
      "The k smallest eigenpairs of the cotangent Laplace-Beltrami operator of (V, F) as given (S phi = lambda M phi, "
      "S positive semi-definite, M the lumped mass): (eigenvalues (k,), eigenvectors (n, k) M-orthonormal, mass (n,)). "
      "With normalize_area (the library's default) the mesh is rescaled to unit area first: the eigenvalues are "
      "multiplied by the area and the mass sums to 1. The arrays are views of the library's result (no copy; "
      "evecs in Fortran order). solver: 'auto' (the library's default, Block_lanczos_traits: block Lanczos from "
      "2,000 vertices or 80 pairs, single-vector below both), 'block' (block Lanczos at any size), 'spectra' (Spectra_traits with its defaults). "
      "return_report adds a fourth element: the solver's report as a dict (method, restarts, operations, "
      "shift, and the seconds of the whole solve, the factorisation, the solves, the reorthogonalisation and the "
      "Rayleigh-Ritz steps; 0 where a method does not measure them; inertia_count, the number of eigenvalues below "
      "inertia_threshold by Sylvester's law of inertia, -1 when the method makes no such check).");

  m.def(
      "solve_eigenproblem",
      [](const Eigen::SparseMatrix<double>& S, const Eigen::SparseMatrix<double>& M, std::size_t k, const std::string& solver) {
        if(S.rows() != S.cols() || M.rows() != S.rows() || M.cols() != S.rows())
          bad("S, M", "must be square and of the same size");
        if(k < 1 || Eigen::Index(k) >= S.rows()) bad("k", "needs 1 <= k < n");
        Eigen::VectorXd values;
        Eigen::MatrixXd vectors;
        CGAL_bof::Eigensolver_report report;
        const bool ok = with_solver(solver, [&](const auto& traits) {
          py::gil_scoped_release release;
          return traits.solve_generalized_eigenproblem(S, M, k, values, vectors, &report);
        });
        if(!ok) throw std::runtime_error("the eigensolver failed: " + report.message);
        return py::make_tuple(values, vectors, solver_report_dict(report));
      },
      py::arg("S"), py::arg("M"), py::arg("k") = 100, py::arg("solver") = "auto",
      "The k smallest eigenpairs of S phi = lambda M phi for given scipy.sparse matrices (S symmetric positive "
      "semi-definite, M symmetric positive definite, both in full storage, e.g. from laplacian()), by the library's "
      "eigensolver (solver as in eigenbasis()): (eigenvalues (k,), eigenvectors (n, k) M-orthonormal, report dict). "
      "The shift is -1e-3 / trace(M).");

  m.def(
      "laplacian",
      [](const py::array& V, const py::array& F) {
        const Mesh tm = mesh_as_given(V, F);
        Eigen::SparseMatrix<double> S, M;
        CGAL_bof::cotangent_laplacian(tm, S, M);
        return py::make_tuple(S, M);
      },
      py::arg("V"), py::arg("F"),
      "The cotangent stiffness S (positive semi-definite) and the lumped mass M of (V, F) as given, as "
      "scipy.sparse matrices (needs scipy): the matrices eigenbasis() solves S phi = lambda M phi with "
      "(without normalize_area).");

  m.def(
      "heat_kernel_signature",
      [](const Eigen::VectorXd& evals, const Eigen::MatrixXd& evecs, const Eigen::VectorXd& mass, std::vector<double> times,
         std::size_t m, bool normalize) {
        const CGAL_bof::Laplace_beltrami_eigenbasis basis = basis_of(evals, evecs, mass);
        if(times.empty())
        {
          if(m < 2) bad("m", "needs at least 2 times");
          const auto range = CGAL_bof::heat_kernel_signature_time_range(basis);
          times = CGAL_bof::logarithmic_times(range.first, range.second, m);
        }
        for(double t : times)
          if(!(t > 0) || !std::isfinite(t)) bad("times", "must be positive and finite");
        return py::make_tuple(CGAL_bof::heat_kernel_signatures(basis, times, normalize), times);
      },
      py::arg("evals"), py::arg("evecs"), py::arg("mass"), py::arg("times") = std::vector<double>{}, py::arg("m") = 16,
      py::arg("normalize") = true,
      "Heat kernel signatures K(t, x, x) of every vertex (Sun, Ovsjanikov & Guibas 2009) from the arrays of eigenbasis(): "
      "(n x len(times) array, times). Without times: m times spaced logarithmically over [4 ln 10 / lambda_k, "
      "4 ln 10 / lambda_2]. normalize divides by the heat trace (the scale-normalised HKS).");

  m.def(
      "commute_time",
      [](const Eigen::VectorXd& evals, const Eigen::MatrixXd& evecs, const Eigen::VectorXd& mass, const std::vector<long long>& sources) {
        const CGAL_bof::Laplace_beltrami_eigenbasis basis = basis_of(evals, evecs, mass);
        std::vector<std::size_t> s;
        for(long long v : sources)
        {
          if(v < 0 || v >= evecs.rows()) bad("sources", "vertex " + std::to_string(v) + " is not a row of evecs");
          s.push_back(std::size_t(v));
        }
        return CGAL_bof::distances_from_sources(basis, CGAL_bof::Commute_time_distance(), s);
      },
      py::arg("evals"), py::arg("evecs"), py::arg("mass"), py::arg("sources"),
      "Commute-time distances (the paper's eq. 2, sqrt of sum (phi_i(x) - phi_i(y))^2 / lambda_i over the non-zero "
      "eigenvalues) from each source vertex to every vertex: an n x len(sources) array.");

  m.def(
      "feature_points",
      [](const py::array& V, const py::array& F, std::size_t threads) {
        const Mesh tm = mesh_as_given(V, F);
        const CGAL_bof::Laplace_beltrami_eigenbasis basis = default_basis(tm, threads);
        std::vector<Mesh::Vertex_index> fp;
        CGAL_bof::detect_feature_points(tm, basis, std::back_inserter(fp));
        std::vector<long long> out;
        for(Mesh::Vertex_index v : fp) out.push_back((long long)(std::size_t(v)));
        return out;
      },
      py::arg("V"), py::arg("F"), py::arg("threads") = 0,
      "The feature points of (V, F) as given (extremities by diffusion distance, the two farthest first): vertex "
      "indices into V.");

  m.def(
      "mapping_function",
      [](const py::array& V, const py::array& F, std::size_t threads) {
        Mesh tm = mesh_as_given(V, F);
        const CGAL_bof::Laplace_beltrami_eigenbasis basis = default_basis(tm, threads);
        std::vector<Mesh::Vertex_index> fp;
        CGAL_bof::detect_feature_points(tm, basis, std::back_inserter(fp));
        auto values = tm.add_property_map<Mesh::Vertex_index, double>("v:bof_mapping", 0.0).first;
        const Mesh::Vertex_index source = CGAL_bof::compute_mapping_function(tm, basis, fp, values);
        Eigen::VectorXd f(Eigen::Index(tm.number_of_vertices()));
        for(Mesh::Vertex_index v : tm.vertices()) f[Eigen::Index(std::size_t(v))] = values[v];
        return py::make_tuple(std::move(f), (long long)(std::size_t(source)));
      },
      py::arg("V"), py::arg("F"), py::arg("threads") = 0,
      "The mapping function of (V, F) as given: the commute-time distance to the nearest feature point divided by "
      "its maximum, in [0, 1], 0 at the feature points and 1 at the source (the vertex farthest from all of them, "
      "the centre of the shape): (values (n,), source vertex index).");

  m.def(
      "closed_curves",
      [](const py::array& V, const py::array& F, std::size_t levels, std::size_t threads) {
        if(levels < 1 || levels > 1000) bad("levels", "must be in 1..1000, got " + std::to_string(levels));
        const Mesh tm = prepared_mesh(V, F);
        std::vector<CGAL_bof::Closed_curve_3> curves;
        {
          py::gil_scoped_release release;
          const CGAL_bof::Laplace_beltrami_eigenbasis basis =
              CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, CGAL_bof::parameters::number_of_threads(threads));
          CGAL_bof::extract_shape_curves(tm, basis, std::back_inserter(curves), CGAL_bof::parameters::number_of_levels(levels));
        }
        py::list out;
        for(const CGAL_bof::Closed_curve_3& c : curves)
        {
          const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> x = c.samples().transpose();
          out.append(py::make_tuple(c.level, x));
        }
        return out;
      },
      py::arg("V"), py::arg("F"), py::arg("levels") = 25, py::arg("threads") = 0,
      "The closed level curves of the prepared (V, F) (`levels` levels of the commute-time mapping function): a list of "
      "(level, T x 3 array), T = 100 samples, unit length, centred.");

  m.def(
      "elastic_distance",
      [](const py::array& c1, const py::array& c2) {
        const CGAL_bof::Closed_curve_3 a = curve_of(c1, "c1"), b = curve_of(c2, "c2");
        py::gil_scoped_release release;
        return CGAL_bof::Elastic_closed_curve_distance()(a, b);
      },
      py::arg("c1"), py::arg("c2"),
      "The elastic shape distance (radians, in [0, pi]) of two closed polylines (T x 3 arrays, resampled to 100 "
      "points by arc length): invariant to translation, scale, rotation, start point and reparametrisation.");

  m.def(
      "evaluate",
      [](const Eigen::MatrixXd& D, const std::vector<std::string>& labels) {
        if(D.rows() != D.cols()) bad("D", "must be a square distance matrix");
        if(std::size_t(D.rows()) != labels.size())
          bad("labels", "has " + std::to_string(labels.size()) + " entries for a " + std::to_string(D.rows()) + " x " +
                            std::to_string(D.rows()) + " matrix");
        if(!D.allFinite()) bad("D", "has a non-finite entry");
        const CGAL_bof::Retrieval_scores s = CGAL_bof::evaluate_retrieval(D, labels);
        py::dict d;
        d["nn"] = s.nn;
        d["ft"] = s.ft;
        d["st"] = s.st;
        d["e"] = s.e;
        d["dcg"] = s.dcg;
        return d;
      },
      py::arg("D"), py::arg("labels"),
      "The PSB scores (psbTable convention: the query excluded, E over the first 32) of a distance matrix and the "
      "class of each model: a dict with nn, ft, st, e, dcg.");

  py::class_<Index>(m, "Index",
                    "A retrieval index (CGAL_bof::Shape_index): trained methods, the names, optional labels and vectors "
                    "of its models; saved to and loaded from one checksummed file.")
      .def_static(
          "build",
          [](const py::sequence& models, const std::vector<std::string>& methods,
             const std::optional<std::vector<std::string>>& given_labels, const std::vector<std::string>& names, std::size_t threads) {
            const std::vector<std::string> labels = given_labels ? *given_labels : std::vector<std::string>();
            const std::size_t n = std::size_t(py::len(models));
            if(n == 0) bad("models", "is empty");
            if(!labels.empty() && labels.size() != n)
              bad("labels", "has " + std::to_string(labels.size()) + " entries for " + std::to_string(n) + " models");
            if(!names.empty() && names.size() != n)
              bad("names", "has " + std::to_string(names.size()) + " entries for " + std::to_string(n) + " models");
            // Mesh files are described in parallel without the GIL; (V, F) pairs are prepared here.
            std::vector<CGAL_bof::Shape_description> d(n);
            std::vector<std::string> paths(n);
            std::vector<Mesh> meshes(n);
            std::vector<std::string> model_names(n);
            for(std::size_t i = 0; i < n; ++i)
            {
              const py::handle item = models[i];
              if(py::isinstance<py::str>(item))
                paths[i] = item.cast<std::string>();
              else if(py::isinstance<py::sequence>(item) && py::len(item) == 2)
              {
                model_names[i] = names.empty() ? "model " + std::to_string(i) : names[i];
                const py::sequence vf = item.cast<py::sequence>();
                meshes[i] = prepared_mesh(vf[0].cast<py::array>(), vf[1].cast<py::array>(), nullptr, model_names[i]);
              }
              else
                bad("models", "entry " + std::to_string(i) + " is neither a mesh file path nor a (V, F) pair");
            }
            Index out;
            py::gil_scoped_release release;
            CGAL_bof::internal::parallel_for(n, threads, [&](std::size_t i) {
              d[i] = paths[i].empty() ? CGAL_bof::describe_shape(meshes[i], model_names[i]) : CGAL_bof::describe_shape_file(paths[i]);
              if(!names.empty()) d[i].name = names[i];
            });
            CGAL_bof::Training_options o;
            o.number_of_threads = threads;
            out.index = CGAL_bof::Shape_index::build(d, methods, labels, o);
            return out;
          },
          py::arg("models"), py::arg("methods") = std::vector<std::string>{"bof"}, py::arg("labels") = py::none(),
          py::arg("names") = std::vector<std::string>{}, py::arg("threads") = 0,
          "Describes the models (mesh file paths, or (V, F) pairs), trains the methods on them, encodes them. A model "
          "is named by names[i], else by its file's stem, else 'model i'.")
      .def_static("load", [](const std::string& file) { return Index{CGAL_bof::Shape_index::load(file)}; }, py::arg("file"))
      .def("save", [](const Index& i, const std::string& file) { i.index.save(file); }, py::arg("file"))
      .def(
          "add",
          [](Index& i, const py::object& model, const std::string& name, const std::string& label) {
            CGAL_bof::Shape_description d;
            if(py::isinstance<py::str>(model))
            {
              const std::string path = model.cast<std::string>();
              py::gil_scoped_release release;
              d = CGAL_bof::describe_shape_file(path, i.index.description_options());
            }
            else if(py::isinstance<py::sequence>(model) && py::len(model) == 2)
            {
              if(name.empty()) bad("name", "is needed for a (V, F) model");
              const py::sequence vf = model.cast<py::sequence>();
              Mesh tm = prepared_mesh(vf[0].cast<py::array>(), vf[1].cast<py::array>(), nullptr, name);
              py::gil_scoped_release release;
              CGAL_bof::simplify_triangle_mesh(tm, i.index.description_options().target_vertices);
              d = CGAL_bof::describe_shape(tm, name);
            }
            else
              bad("model", "is neither a mesh file path nor a (V, F) pair");
            if(!name.empty()) d.name = name;
            for(const std::string& n : i.index.names())
              if(n == d.name) bad("name", "'" + d.name + "' is already in the index");
            i.index.add(d, label);
          },
          py::arg("model"), py::arg("name") = std::string(), py::arg("label") = std::string(),
          "Encodes a model (a mesh file path or a (V, F) pair) with the trained methods and appends it (the "
          "trained state is unchanged). A name already in the index is refused.")
      .def(
          "distance_matrix",
          [](const Index& i, std::size_t method, std::size_t threads) {
            if(method >= i.index.number_of_methods())
              bad("method", std::to_string(method) + " but the index has " + std::to_string(i.index.number_of_methods()) + " methods");
            py::gil_scoped_release release;
            return i.index.distance_matrix(method, threads);
          },
          py::arg("method") = 0, py::arg("threads") = 0,
          "The N x N distances of the index's models under a method (for evaluate()).")
      .def_property_readonly("target_vertices", [](const Index& i) { return i.index.description_options().target_vertices; },
                             "The vertex count the index's meshes were simplified to (0: as read); added and queried meshes are too.")
      .def_property_readonly("names", [](const Index& i) { return i.index.names(); })
      .def_property_readonly("labels", [](const Index& i) { return i.index.labels(); })
      .def("__len__", [](const Index& i) { return i.index.size(); })
      .def_property_readonly("methods",
                             [](const Index& i) {
                               std::vector<std::string> s;
                               for(std::size_t m = 0; m < i.index.number_of_methods(); ++m) s.push_back(i.index.encoder(m).specification());
                               return s;
                             })
      .def(
          "query",
          [](const Index& i, const py::array& V, const py::array& F, std::size_t k, std::size_t method, std::size_t threads) {
            if(method >= i.index.number_of_methods())
              bad("method", std::to_string(method) + " but the index has " + std::to_string(i.index.number_of_methods()) + " methods");
            Mesh tm = prepared_mesh(V, F);
            std::vector<CGAL_bof::Index_match> r;
            {
              py::gil_scoped_release release;
              CGAL_bof::simplify_triangle_mesh(tm, i.index.description_options().target_vertices);
              r = i.index.query(CGAL_bof::describe_shape(tm, "(V, F)"), k, method, threads);
            }
            py::list out;
            for(const CGAL_bof::Index_match& a : r) out.append(py::make_tuple(a.name, a.distance));
            return out;
          },
          py::arg("V"), py::arg("F"), py::arg("k") = 10, py::arg("method") = 0, py::arg("threads") = 0,
          "The k nearest models of the mesh (V, F), nearest first: a list of (name, distance).");
}
