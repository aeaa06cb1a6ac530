// Eigensolver comparison driver (used by benchmark/compare_eigensolvers.py).
//
// Builds a procedural mesh (a jittered torus grid, as in the project's notes) or reads a mesh
// file, writes its cotangent stiffness S and lumped mass M (unit total area) in Matrix Market
// format, and solves S φ = λ M φ for the k smallest pairs with
//   (1) CGAL_bof::Spectra_traits (LDLT shift-invert, standard form, margin of extra pairs), and
//   (2) the libigl igl::spectra::eigs setup: Spectra's stock SymShiftInvert operator (SparseLU)
//       with the generalised shift-invert solver, nev = k, ncv = 2k;
// and writes the eigenvalues and timings (seconds, wall clock) as JSON.
//
// Usage: export_laplacian OUT_DIR [--torus N] [--mesh FILE] [--k K] [--no-sparselu]
#include <CGAL_bof/Preparation/read_triangle_mesh.h>
#include <CGAL_bof/Spectral/Spectra_traits.h>
#include <CGAL_bof/Spectral/cotangent_laplacian.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/MatOp/SymShiftInvert.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <unsupported/Eigen/SparseExtra>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <random>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

namespace {

Mesh jittered_torus(std::size_t nu, std::size_t nv)
{
  Mesh tm;
  std::mt19937 gen(12345);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  const double pi = 3.14159265358979323846, R = 1.0, r = 0.4;
  std::vector<Mesh::Vertex_index> id(nu * nv);
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j)
    {
      const double u = 2 * pi * (double(i) + jitter(gen)) / double(nu), v = 2 * pi * (double(j) + jitter(gen)) / double(nv);
      id[i * nv + j] = tm.add_vertex(K::Point_3((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)));
    }
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j)
    {
      auto a = id[i * nv + j], b = id[((i + 1) % nu) * nv + j], c = id[((i + 1) % nu) * nv + (j + 1) % nv],
           d = id[i * nv + (j + 1) % nv];
      tm.add_face(a, b, c);
      tm.add_face(a, c, d);
    }
  return tm;
}

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void write_values(std::ostream& out, const Eigen::VectorXd& v)
{
  out << '[';
  for(Eigen::Index i = 0; i < v.size(); ++i) out << (i ? "," : "") << v[i];
  out << ']';
}

} // namespace

int main(int argc, char** argv)
{
  if(argc < 2)
  {
    std::cerr << "usage: export_laplacian OUT_DIR [--torus N] [--mesh FILE] [--k K] [--no-sparselu]\n";
    return 2;
  }
  const std::string out_dir = argv[1];
  std::size_t torus = 100, k = 100;
  std::string file;
  bool sparselu = true;
  for(int i = 2; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--torus" && i + 1 < argc) torus = std::stoul(argv[++i]);
    else if(a == "--mesh" && i + 1 < argc) file = argv[++i];
    else if(a == "--k" && i + 1 < argc) k = std::stoul(argv[++i]);
    else if(a == "--no-sparselu") sparselu = false;
    else { std::cerr << "export_laplacian: unknown argument '" << a << "'\n"; return 2; }
  }
  Mesh tm;
  try
  {
    if(file.empty()) tm = jittered_torus(torus, torus);
    else CGAL_bof::read_triangle_mesh(file, tm);
  }
  catch(const std::exception& e)
  {
    std::cerr << e.what() << '\n';
    return 1;
  }
  Eigen::SparseMatrix<double> S, M;
  auto t0 = std::chrono::steady_clock::now();
  const double area = CGAL_bof::cotangent_laplacian(tm, S, M);
  const double t_assembly = seconds_since(t0);
  M /= area; // unit total area
  {
    // Matrix Market "symmetric" files hold one triangle only.
    const Eigen::SparseMatrix<double> SL = S.triangularView<Eigen::Lower>(), ML = M.triangularView<Eigen::Lower>();
    Eigen::saveMarket(SL, out_dir + "/S.mtx", Eigen::Symmetric);
    Eigen::saveMarket(ML, out_dir + "/M.mtx", Eigen::Symmetric);
  }

  Eigen::VectorXd ours_values, lu_values;
  Eigen::MatrixXd vectors;
  CGAL_bof::Eigensolver_report report;
  t0 = std::chrono::steady_clock::now();
  const bool ok = CGAL_bof::Spectra_traits().solve_generalized_eigenproblem(S, M, k, ours_values, vectors, &report);
  const double t_ours = seconds_since(t0);
  if(!ok) { std::cerr << "our solver failed: " << report.message << '\n'; return 1; }

  double t_lu = -1;
  if(sparselu)
  {
    // libigl's igl::spectra::eigs: SymShiftInvert (SparseLU of A - sigma B), nev = k, ncv = 2k.
    typedef Spectra::SymShiftInvert<double, Eigen::Sparse, Eigen::Sparse> OpType;
    typedef Spectra::SparseSymMatProd<double> BOpType;
    t0 = std::chrono::steady_clock::now();
    OpType op(S, M);
    BOpType bop(M);
    Spectra::SymGEigsShiftSolver<OpType, BOpType, Spectra::GEigsMode::ShiftInvert> es(
        op, bop, static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(2 * k), -1e-3);
    es.init();
    es.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10, Spectra::SortRule::SmallestAlge);
    t_lu = seconds_since(t0);
    if(es.info() != Spectra::CompInfo::Successful) { std::cerr << "SparseLU setup did not converge\n"; t_lu = -1; }
    else lu_values = es.eigenvalues();
  }
  std::ofstream js(out_dir + "/ours.json");
  js.precision(17);
  js << "{\"n\": " << S.rows() << ", \"k\": " << k << ", \"assembly_seconds\": " << t_assembly
     << ", \"ours_seconds\": " << t_ours << ", \"ours_operations\": " << report.operations
     << ", \"ours_computed\": " << report.computed << ", \"sparselu_seconds\": " << t_lu << ", \"ours\": ";
  write_values(js, ours_values);
  js << ", \"sparselu\": ";
  write_values(js, lu_values);
  js << "}\n";
  std::cout << "n = " << S.rows() << ", k = " << k << ": assembly " << t_assembly << " s, ours " << t_ours
            << " s (" << report.operations << " solves, " << report.computed << " pairs computed), SparseLU setup "
            << t_lu << " s\n";
  return 0;
}
