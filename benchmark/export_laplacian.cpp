// Eigensolver driver in C++ (the one-process comparison with scipy is
// benchmark/compare_eigensolvers.py, through the Python module).
//
// Builds a procedural mesh (a jittered torus grid) or reads a mesh file, writes its cotangent
// stiffness S and lumped mass M (unit total area) in Matrix Market format, and solves
// S φ = λ M φ for the k smallest pairs with
//   (1) CGAL_bof::Block_lanczos_traits — the block method forced at any size, or with --auto the
//       library's default (single-vector below 2,000 vertices and 80 pairs); --block, --subspace-factor,
//       --margin, --tol set its parameters; it prints where the time went;
//   (2) with --spectra, CGAL_bof::Spectra_traits() (the previous default), and the ratio and the
//       differences of eigenvalues and eigenvectors between the two;
//   (3) unless --no-sparselu, the libigl igl::spectra::eigs setup: Spectra's stock SymShiftInvert
//       operator (SparseLU) with the generalised shift-invert solver, nev = k, ncv = 2k;
// and writes the eigenvalues and timings (seconds, wall clock) as JSON.
//
// Usage: export_laplacian OUT_DIR [--torus N] [--mesh FILE] [--k K] [--no-sparselu] [--spectra]
//        [--auto] [--block B] [--subspace-factor F] [--margin M] [--tol T] [--repeat R]
// (--repeat: the solve of (1) R times, the fastest reported — for profilers and noisy machines).
#include <CGAL_bof/Preparation/read_triangle_mesh.h>
#include <CGAL_bof/Spectral/Block_lanczos_traits.h>
#include <CGAL_bof/Spectral/Spectra_traits.h>
#include <CGAL_bof/Spectral/cotangent_laplacian.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/MatOp/SymShiftInvert.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <unsupported/Eigen/SparseExtra>

#include <algorithm>
#include <limits>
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
  int block = 4, margin = -1, repeat = 1;
  double tol = 1e-10;
  double factor = 4.0;
  bool spectra = false, automatic = false;
  std::string file;
  bool sparselu = true;
  for(int i = 2; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--torus" && i + 1 < argc) torus = std::stoul(argv[++i]);
    else if(a == "--mesh" && i + 1 < argc) file = argv[++i];
    else if(a == "--k" && i + 1 < argc) k = std::stoul(argv[++i]);
    else if(a == "--no-sparselu") sparselu = false;
    else if(a == "--block" && i + 1 < argc) block = std::stoi(argv[++i]);
    else if(a == "--subspace-factor" && i + 1 < argc) factor = std::stod(argv[++i]);
    else if(a == "--spectra") spectra = true;
    else if(a == "--auto") automatic = true;
    else if(a == "--margin" && i + 1 < argc) margin = std::stoi(argv[++i]);
    else if(a == "--tol" && i + 1 < argc) tol = std::stod(argv[++i]);
    else if(a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::stoi(argv[++i]));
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
  bool ok = true;
  double t_ours = std::numeric_limits<double>::infinity();
  for(int r = 0; r < repeat && ok; ++r)
  {
    CGAL_bof::Eigensolver_report rep;
    t0 = std::chrono::steady_clock::now();
    ok = CGAL_bof::Block_lanczos_traits(1e-3, margin, tol, 1000, block, factor, automatic ? 2000 : 0)
             .solve_generalized_eigenproblem(S, M, k, ours_values, vectors, &rep);
    const double t = seconds_since(t0);
    if(t < t_ours || !ok) { t_ours = t; report = rep; }
  }
  if(!ok) { std::cerr << "our solver failed: " << report.message << '\n'; return 1; }
  std::cout << report.method << " b=" << report.block_size << " m=" << report.subspace_dimension << ": " << t_ours
            << " s (factor " << report.factorization_seconds << ", solves " << report.solve_seconds << ", orth "
            << report.orthogonalization_seconds << ", RR " << report.rayleigh_ritz_seconds << "), " << report.operations
            << " vectors, " << report.iterations << " restarts, " << report.second_passes << "/" << report.expansions
            << " second passes, inertia " << report.inertia_count << " below " << report.inertia_threshold << " ("
            << report.inertia_seconds << " s)\n";
  if(spectra)
  {
    Eigen::VectorXd sv;
    Eigen::MatrixXd sV;
    CGAL_bof::Eigensolver_report sr;
    t0 = std::chrono::steady_clock::now();
    CGAL_bof::Spectra_traits().solve_generalized_eigenproblem(S, M, k, sv, sV, &sr);
    const double ts = seconds_since(t0);
    double rel = 0, vdiff = 0;
    for(Eigen::Index i = 1; i < sv.size(); ++i) rel = std::max(rel, std::abs(sv[i] - ours_values[i]) / std::abs(sv[i]));
    for(Eigen::Index i = 1; i + 12 < sv.size(); ++i)
      vdiff = std::max(vdiff, std::abs(std::abs((sV.col(i).cwiseProduct(M * vectors.col(i))).sum()) - 1.0));
    std::cout << "Spectra: " << ts << " s (" << sr.operations << " solves): ratio " << ts / t_ours
              << ", max rel eigenvalue diff " << rel << ", max |1 - |<phi_s, phi_b>_M|| (i < k-12) " << vdiff << "\n";
  }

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
