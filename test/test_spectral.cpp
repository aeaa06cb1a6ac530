// Stage 1: cotangent Laplacian, eigenbasis, spectral distances, eigenbasis cache.
#include <CGAL_bof/Preparation/read_triangle_mesh.h>
#include <CGAL_bof/Spectral/Block_lanczos_traits.h>
#include <CGAL_bof/Spectral/Dense_eigen_traits.h>
#include <CGAL_bof/Spectral/Spectra_traits.h>
#include <CGAL_bof/Spectral/internal/band_tridiagonalization.h>
#include <CGAL_bof/Spectral/internal/block_kernels.h>
#include <CGAL_bof/Spectral/internal/block_lanczos.h>
#include <CGAL_bof/Spectral/internal/projected_eigensolver.h>
#include <CGAL_bof/Spectral/internal/tridiagonal_eigen.h>
#include <CGAL_bof/internal/random.h>
#include <CGAL_bof/Spectral/compute_laplace_beltrami_eigenbasis.h>
#include <CGAL_bof/Spectral/spectral_distances.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>

#include <gtest/gtest.h>

#include "test_errors.h"
#include "test_meshes.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

namespace bp = CGAL_bof::parameters;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

namespace {

double max_rel_diff(const Eigen::VectorXd& a, const Eigen::VectorXd& b, Eigen::Index from = 0)
{
  double m = 0;
  for(Eigen::Index i = from; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]) / std::max(1e-300, std::abs(b[i])));
  return m;
}

// The block method at any size (below its thresholds of 2,000 vertices and 80 pairs). With a
// basis of 2 k it is restarted on these spectra, so the restart is exercised; 4 is the default
// (convergence checks, no restart).
CGAL_bof::Block_lanczos_traits forced_block(int block_size = 4, double subspace_factor = 2.0)
{
  return CGAL_bof::Block_lanczos_traits(1e-3, -1, 1e-10, 1000, block_size, subspace_factor, 0);
}

} // namespace

TEST(CotangentLaplacian, RegularTetrahedronHasExactEntries)
{
  const Mesh tm = bof_test::to_mesh<Mesh>(bof_test::tetrahedron());
  Eigen::SparseMatrix<double> S, M;
  const double area = CGAL_bof::cotangent_laplacian(tm, S, M);
  // All angles are 60 degrees: S_ij = -(2 cot 60)/2 = -1/sqrt(3), S_ii = 3/sqrt(3).
  for(int i = 0; i < 4; ++i)
    for(int j = 0; j < 4; ++j)
      EXPECT_NEAR(S.coeff(i, j), i == j ? std::sqrt(3.0) : -1.0 / std::sqrt(3.0), 1e-12);
  // Edge 2*sqrt(2): face area = sqrt(3)/4 * 8 = 2 sqrt(3); each vertex gets 3 * area/3.
  EXPECT_NEAR(area, 8 * std::sqrt(3.0), 1e-12);
  for(int i = 0; i < 4; ++i) EXPECT_NEAR(M.coeff(i, i), 2 * std::sqrt(3.0), 1e-12);
}

TEST(CotangentLaplacian, CubeHasExactEntries)
{
  const Mesh tm = bof_test::to_mesh<Mesh>(bof_test::cube());
  Eigen::SparseMatrix<double> S, M;
  const double area = CGAL_bof::cotangent_laplacian(tm, S, M);
  EXPECT_NEAR(area, 6.0, 1e-12);
  // Cube edges are legs of right isosceles triangles on both sides: -(cot 45 + cot 45)/2 = -1.
  // Face diagonals are opposite right angles on both sides: 0. Diagonal: 3 cube edges per vertex.
  const Eigen::MatrixXd D(S);
  for(int i = 0; i < 8; ++i)
    for(int j = 0; j < 8; ++j)
    {
      const int differing = __builtin_popcount(unsigned(i ^ j));
      const double expected = i == j ? 3.0 : (differing == 1 ? -1.0 : 0.0);
      EXPECT_NEAR(D(i, j), expected, 1e-12) << i << ' ' << j;
    }
}

TEST(CotangentLaplacian, IsSymmetricWithConstantKernelAndPositiveMass)
{
  const Mesh tm = bof_test::to_mesh<Mesh>(bof_test::perturbed(bof_test::icosphere(3), 0.05, 7));
  for(auto type : {CGAL_bof::Mass_matrix_type::LUMPED_BARYCENTRIC, CGAL_bof::Mass_matrix_type::LUMPED_MIXED_VORONOI,
                   CGAL_bof::Mass_matrix_type::FULL_FEM})
  {
    Eigen::SparseMatrix<double> S, M;
    const double area = CGAL_bof::cotangent_laplacian(tm, S, M, bp::mass_matrix_type(type));
    const Eigen::MatrixXd D(S);
    EXPECT_LT((D - D.transpose()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((D * Eigen::VectorXd::Ones(D.rows())).cwiseAbs().maxCoeff(), 1e-10);
    const Eigen::MatrixXd Md(M);
    EXPECT_NEAR(Md.sum(), area, 1e-10 * area);
    EXPECT_GT(Md.diagonal().minCoeff(), 0.0);
    EXPECT_LT((Md - Md.transpose()).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(CotangentLaplacian, DegenerateTrianglesKeepTheStiffnessPositiveSemiDefinite)
{
  // A grid with one vertex moved onto the segment of two neighbours (zero-area triangles).
  bof_test::Soup s = bof_test::grid(6);
  // vertex 8 = (1,1) moved onto the edge (7, 15) of its triangle (7, 8, 15): zero area.
  s.points[8] = {0.5 * (s.points[7][0] + s.points[15][0]), 0.5 * (s.points[7][1] + s.points[15][1]), 0};
  const Mesh tm = bof_test::to_mesh<Mesh>(s);
  Eigen::SparseMatrix<double> S, M;
  CGAL_bof::cotangent_laplacian(tm, S, M);
  const Eigen::MatrixXd D(S);
  ASSERT_TRUE(D.allFinite());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(D);
  EXPECT_GT(es.eigenvalues().minCoeff(), -1e-9);
  EXPECT_LT(es.eigenvalues()[1], 1e3); // connected: a single zero eigenvalue
  EXPECT_GT(es.eigenvalues()[1], 1e-6);
  EXPECT_GT(Eigen::VectorXd(Eigen::MatrixXd(M).diagonal()).minCoeff(), 0.0);
}

TEST(Eigenbasis, PerturbedUnitSphereSpectrumIsLTimesLPlusOne)
{
  const Mesh tm = bof_test::to_mesh<Mesh>(bof_test::perturbed(bof_test::icosphere(4), 1e-3, 3));
  const auto basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, bp::number_of_eigenpairs(25).normalize_area(false));
  ASSERT_EQ(basis.size(), 25u);
  EXPECT_NEAR(basis.eigenvalue(0), 0.0, 1e-8);
  std::size_t i = 1;
  for(int l = 1; i < 25; ++l)
    for(int m = 0; m < 2 * l + 1 && i < 25; ++m, ++i)
      EXPECT_NEAR(basis.eigenvalue(i), l * (l + 1), 0.01 * l * (l + 1)) << "eigenvalue " << i << " (l = " << l << ")";
}

TEST(Eigenbasis, AgreesWithDenseSolverOnSmallPerturbedMeshes)
{
  for(int level : {2, 3})
  {
    const Mesh tm = bof_test::to_mesh<Mesh>(bof_test::perturbed(bof_test::icosphere(level), 0.03, 11 + level));
    const std::size_t k = level == 2 ? 40 : 100;
    for(auto type : {CGAL_bof::Mass_matrix_type::LUMPED_BARYCENTRIC, CGAL_bof::Mass_matrix_type::FULL_FEM})
    {
      const auto sparse = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, bp::number_of_eigenpairs(k).mass_matrix_type(type));
      const auto dense = CGAL_bof::compute_laplace_beltrami_eigenbasis(
          tm, bp::number_of_eigenpairs(k).mass_matrix_type(type).spectral_traits(CGAL_bof::Dense_eigen_traits()));
      ASSERT_EQ(sparse.size(), k);
      EXPECT_LT(max_rel_diff(sparse.eigenvalues(), dense.eigenvalues(), 1), 1e-8) << "level " << level;
      EXPECT_NEAR(sparse.eigenvalue(0), 0.0, 1e-8);
    }
  }
}

TEST(Eigenbasis, EigenvectorsAreMassOrthonormal)
{
  const Mesh tm = bof_test::to_mesh<Mesh>(bof_test::perturbed(bof_test::icosphere(4), 0.02, 5));
  for(auto type : {CGAL_bof::Mass_matrix_type::LUMPED_BARYCENTRIC, CGAL_bof::Mass_matrix_type::FULL_FEM})
  {
    const auto basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, bp::number_of_eigenpairs(60).mass_matrix_type(type));
    Eigen::SparseMatrix<double> S, M;
    const double area = CGAL_bof::cotangent_laplacian(tm, S, M, bp::mass_matrix_type(type));
    M /= area; // the basis is that of the unit-area mesh
    const Eigen::MatrixXd& U = basis.eigenvectors();
    const Eigen::MatrixXd G = U.transpose() * (M * U);
    EXPECT_LT((G - Eigen::MatrixXd::Identity(60, 60)).cwiseAbs().maxCoeff(), 1e-10);
    // residual of S u = λ M u, in the unit-area scaling (S is scale invariant)
    const Eigen::MatrixXd R = S * U - M * U * basis.eigenvalues().asDiagonal();
    EXPECT_LT(R.cwiseAbs().maxCoeff() / basis.eigenvalues().maxCoeff(), 1e-7);
  }
}

TEST(Eigenbasis, RepeatedEigenvaluesOfASymmetricSphereAreAllFound)
{
  // The exact icosphere has 3-fold, 5-fold and 7-fold (split 4+3 by icosahedral symmetry) clusters.
  const Mesh tm = bof_test::to_mesh<Mesh>(bof_test::icosphere(3));
  const std::size_t k = 30;
  const auto sparse = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, bp::number_of_eigenpairs(k));
  const auto dense = CGAL_bof::compute_laplace_beltrami_eigenbasis(
      tm, bp::number_of_eigenpairs(k).spectral_traits(CGAL_bof::Dense_eigen_traits()));
  EXPECT_LT(max_rel_diff(sparse.eigenvalues(), dense.eigenvalues(), 1), 1e-8);
}

TEST(SpectralDistances, CommuteTimeIsInvariantToRigidMotionAndScale)
{
  const bof_test::Soup s = bof_test::perturbed(bof_test::icosphere(3), 0.1, 21);
  const Mesh a = bof_test::to_mesh<Mesh>(s);
  const Mesh b = bof_test::to_mesh<Mesh>(bof_test::transformed(s, 1.1, {1, 2, 3}, 37.5, {5, -2, 100}));
  const Mesh c = bof_test::to_mesh<Mesh>(bof_test::transformed(s, -0.4, {0, 1, 0}, 1e-3, {0, 0, 0}));
  const auto ba = CGAL_bof::compute_laplace_beltrami_eigenbasis(a, bp::number_of_eigenpairs(50));
  const auto bb = CGAL_bof::compute_laplace_beltrami_eigenbasis(b, bp::number_of_eigenpairs(50));
  const auto bc = CGAL_bof::compute_laplace_beltrami_eigenbasis(c, bp::number_of_eigenpairs(50));
  const std::vector<std::size_t> src = {0, 17, 400};
  for(int which = 0; which < 2; ++which)
  {
    Eigen::MatrixXd da, db, dc;
    if(which == 0)
    {
      da = CGAL_bof::distances_from_sources(ba, CGAL_bof::Commute_time_distance(), src);
      db = CGAL_bof::distances_from_sources(bb, CGAL_bof::Commute_time_distance(), src);
      dc = CGAL_bof::distances_from_sources(bc, CGAL_bof::Commute_time_distance(), src);
    }
    else
    {
      const CGAL_bof::Diffusion_distance dd(0.01);
      da = CGAL_bof::distances_from_sources(ba, dd, src);
      db = CGAL_bof::distances_from_sources(bb, dd, src);
      dc = CGAL_bof::distances_from_sources(bc, dd, src);
    }
    const double scale = da.cwiseAbs().maxCoeff();
    EXPECT_LT((da - db).cwiseAbs().maxCoeff() / scale, 1e-9) << (which == 0 ? "commute time" : "diffusion");
    EXPECT_LT((da - dc).cwiseAbs().maxCoeff() / scale, 1e-9) << (which == 0 ? "commute time" : "diffusion");
  }
}

TEST(SpectralDistances, CommuteTimeWithoutAreaNormalizationIsStillScaleInvariant)
{
  // d_CT^2 = sum phi^2/lambda with M-orthonormal phi is scale invariant in 2-D (algorithms.md 4.4).
  const bof_test::Soup s = bof_test::perturbed(bof_test::icosphere(3), 0.1, 4);
  const Mesh a = bof_test::to_mesh<Mesh>(s);
  const Mesh b = bof_test::to_mesh<Mesh>(bof_test::transformed(s, 0.0, {0, 0, 1}, 20.0, {0, 0, 0}));
  const auto np = bp::number_of_eigenpairs(40).normalize_area(false);
  const auto da = CGAL_bof::distances_from_sources(CGAL_bof::compute_laplace_beltrami_eigenbasis(a, np),
                                                   CGAL_bof::Commute_time_distance(), {3});
  const auto db = CGAL_bof::distances_from_sources(CGAL_bof::compute_laplace_beltrami_eigenbasis(b, np),
                                                   CGAL_bof::Commute_time_distance(), {3});
  EXPECT_LT((da - db).cwiseAbs().maxCoeff() / da.maxCoeff(), 1e-9);
}

TEST(SpectralDistances, HeatKernelSignatureMatchesTheBasisQueries)
{
  const Mesh tm = bof_test::to_mesh<Mesh>(bof_test::perturbed(bof_test::icosphere(3), 0.1, 8));
  const auto basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, bp::number_of_eigenpairs(50));
  const auto range = CGAL_bof::heat_kernel_signature_time_range(basis);
  const auto times = CGAL_bof::logarithmic_times(range.first, range.second, 5);
  EXPECT_NEAR(times.front(), range.first, 1e-15 * range.first);
  EXPECT_NEAR(times.back(), range.second, 1e-12 * range.second);
  const Eigen::MatrixXd hks = CGAL_bof::heat_kernel_signatures(basis, times, false);
  const Eigen::MatrixXd hksn = CGAL_bof::heat_kernel_signatures(basis, times, true);
  for(std::size_t v : {0u, 100u, 500u})
    for(std::size_t j = 0; j < times.size(); ++j)
    {
      EXPECT_NEAR(hks(v, j), basis.heat_kernel_signature(times[j], v), 1e-12 * hks(v, j));
      EXPECT_NEAR(hksn(v, j), hks(v, j) / basis.heat_trace(times[j]), 1e-12 * hksn(v, j));
    }
  // Diffusion distance^2 = K(x,x) + K(y,y) - 2 K(x,y) at time 2t (skipping the constant term,
  // which cancels).
  const double t = 0.02;
  const CGAL_bof::Spectral_embedding e(basis, CGAL_bof::Diffusion_distance(t));
  const double d2 = std::pow(e.distance(3, 300), 2);
  const double k2 = basis.heat_kernel(2 * t, 3, 3) + basis.heat_kernel(2 * t, 300, 300) - 2 * basis.heat_kernel(2 * t, 3, 300);
  EXPECT_NEAR(d2, k2, 1e-10 * k2);
}

TEST(EigenbasisCache, RoundTripsAndRejectsCorruptOrStaleEntries)
{
  const std::string dir = bof_test::scratch_dir() + "/cache_test";
  ASSERT_EQ(std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str()), 0);
  CGAL_bof::Eigenbasis_cache cache(dir);
  const Mesh tm = bof_test::to_mesh<Mesh>(bof_test::perturbed(bof_test::icosphere(2), 0.05, 2));
  const auto np = bp::number_of_eigenpairs(20).eigenbasis_cache(&cache);
  const std::uint64_t key = CGAL_bof::eigenbasis_fingerprint(tm, np);
  EXPECT_NE(key, CGAL_bof::eigenbasis_fingerprint(tm, bp::number_of_eigenpairs(21)));
  const auto computed = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, np);
  CGAL_bof::Laplace_beltrami_eigenbasis loaded;
  ASSERT_EQ(cache.load(key, loaded), CGAL_bof::Eigenbasis_cache_status::LOADED);
  EXPECT_EQ(loaded.eigenvalues(), computed.eigenvalues());
  EXPECT_EQ(loaded.eigenvectors(), computed.eigenvectors());
  EXPECT_EQ(loaded.mass(), computed.mass());

  // Flip one byte in the payload: corrupt; the next computation rewrites a valid entry.
  {
    std::fstream f(cache.path(key), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(200);
    char c = 0;
    f.read(&c, 1);
    f.seekp(200);
    c = static_cast<char>(c ^ 0x40);
    f.write(&c, 1);
  }
  std::string why;
  EXPECT_EQ(cache.load(key, loaded, &why), CGAL_bof::Eigenbasis_cache_status::CORRUPT) << why;
  const auto recomputed = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, np);
  EXPECT_EQ(recomputed.eigenvalues(), computed.eigenvalues());
  EXPECT_EQ(cache.load(key, loaded), CGAL_bof::Eigenbasis_cache_status::LOADED);

  // Truncated file.
  {
    std::ifstream in(cache.path(key), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    bof_test::write_text(cache.path(key), bytes.substr(0, bytes.size() / 2));
  }
  EXPECT_EQ(cache.load(key, loaded), CGAL_bof::Eigenbasis_cache_status::CORRUPT);
  // A header claiming a huge size is rejected before allocating.
  {
    std::string bytes(64, '\0');
    bytes.replace(0, 8, "CGALBOFE");
    bytes[8] = 1;
    const std::uint64_t huge = 1ULL << 40;
    std::memcpy(&bytes[16], &key, 8);
    std::memcpy(&bytes[24], &huge, 8);
    std::memcpy(&bytes[32], &huge, 8);
    bof_test::write_text(cache.path(key), bytes);
  }
  EXPECT_EQ(cache.load(key, loaded), CGAL_bof::Eigenbasis_cache_status::CORRUPT);
  EXPECT_EQ(cache.load(key ^ 1, loaded), CGAL_bof::Eigenbasis_cache_status::MISSING);
  // Stale: an entry of another key stored under this key's name.
  ASSERT_TRUE(cache.store(key ^ 1, computed));
  ASSERT_EQ(std::rename(cache.path(key ^ 1).c_str(), cache.path(key).c_str()), 0);
  EXPECT_EQ(cache.load(key, loaded), CGAL_bof::Eigenbasis_cache_status::STALE);
}

TEST(Eigenbasis, TooFewVerticesIsAClearError)
{
  const Mesh tm = bof_test::to_mesh<Mesh>(bof_test::tetrahedron());
  try
  {
    CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, bp::number_of_eigenpairs(10));
    FAIL() << "expected Invalid_input";
  }
  catch(const CGAL_bof::Invalid_input& e)
  {
    EXPECT_NE(std::string(e.what()).find("eigenpairs"), std::string::npos) << e.what();
  }
}

TEST(Eigenbasis, AgreesWithScipyOnRealMeshes)
{
  const std::string csv = bof_test::reference_dir() + "/eigenvalues_shrec10_subset25.csv";
  const std::string meshes = bof_test::data_dir() + "/shrec10_subset25/meshes";
  if(!bof_test::file_exists(csv) || !bof_test::file_exists(meshes + "/T8.off"))
    GTEST_SKIP() << "reference data not found (" << csv << ")";
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  int checked = 0;
  double worst = 0, worst_block = 0;
  while(std::getline(in, line))
  {
    std::stringstream ls(line);
    std::string model, cell;
    std::getline(ls, model, ',');
    std::vector<double> ref;
    while(std::getline(ls, cell, ',')) ref.push_back(std::stod(cell));
    Mesh tm;
    CGAL_bof::read_triangle_mesh(meshes + "/" + model + ".off", tm);
    const auto basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, bp::number_of_eigenpairs(ref.size()));
    // The block method, forced below its size threshold.
    const auto block = CGAL_bof::compute_laplace_beltrami_eigenbasis(
        tm, bp::number_of_eigenpairs(ref.size()).spectral_traits(forced_block(4, 4.0)));
    EXPECT_EQ(block.solver_report().method, "block Lanczos");
    for(std::size_t i = 1; i < ref.size(); ++i)
    {
      worst = std::max(worst, std::abs(basis.eigenvalue(i) - ref[i]) / ref[i]);
      worst_block = std::max(worst_block, std::abs(block.eigenvalue(i) - ref[i]) / ref[i]);
    }
    ++checked;
  }
  EXPECT_EQ(checked, 25);
  EXPECT_LT(worst, 1e-8);
  EXPECT_LT(worst_block, 1e-8);
  std::cout << "largest relative difference to scipy over 25 meshes x 49 eigenvalues: " << worst << " (block Lanczos "
            << worst_block << ")" << std::endl;
}

// ------------------------------------------------------------------ block Lanczos (issue 19)

TEST(BlockLanczos, BlockSolveEqualsOneLdltSolvePerColumn)
{
  const Mesh tm = bof_test::to_mesh<Mesh>(bof_test::perturbed(bof_test::icosphere(3), 0.03, 7));
  Eigen::SparseMatrix<double> S, M;
  CGAL_bof::cotangent_laplacian(tm, S, M);
  const Eigen::VectorXd mass = M.diagonal();
  const double sigma = -0.1;
  CGAL_bof::internal::Ldlt_block_shift_invert op;
  ASSERT_TRUE(op.factorize(S, mass, sigma));
  Eigen::SparseMatrix<double> A = S - sigma * M;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
  const Eigen::VectorXd r = mass.cwiseSqrt();
  for(int b : {1, 3, 4, 7, 8, 13, 16, 21})
  {
    const Eigen::MatrixXd X = Eigen::MatrixXd::Random(S.rows(), b);
    Eigen::MatrixXd Y;
    op.apply(X, Y);
    ASSERT_EQ(Y.cols(), b);
    for(int c = 0; c < b; ++c)
    {
      const Eigen::VectorXd y = r.asDiagonal() * ldlt.solve(Eigen::VectorXd(r.asDiagonal() * X.col(c)));
      EXPECT_LT((Y.col(c) - y).norm(), 1e-12 * y.norm()) << "block of " << b << ", column " << c;
    }
  }
  // Not positive definite: refused.
  EXPECT_FALSE(op.factorize(S, mass, 50.0));
}

TEST(BlockLanczos, KernelsGiveTheSameBitsOnEveryInstructionSet)
{
#if CGAL_BOF_DISPATCH_AVX2
  if(!CGAL_bof::internal::block_kernels::cpu_has_avx2()) GTEST_SKIP() << "the CPU has no AVX2";
  namespace bk = CGAL_bof::internal::block_kernels;
  const Eigen::Index n = 1000, c = 37;
  const Eigen::MatrixXd V = Eigen::MatrixXd::Random(n, c);
  const Eigen::MatrixXd W0 = Eigen::MatrixXd::Random(8, n); // row-major n × 8
  Eigen::MatrixXd C1(8, c), C2(8, c), W1 = W0, W2 = W0;
  bk::project_body<8>(V.data(), n, n, c, W0.data(), C1.data());
  bk::project_avx2<8>(V.data(), n, n, c, W0.data(), C2.data());
  EXPECT_EQ(std::memcmp(C1.data(), C2.data(), sizeof(double) * std::size_t(C1.size())), 0);
  bk::accumulate_body<8, -1>(V.data(), n, n, c, C1.data(), W1.data());
  bk::accumulate_avx2<8, -1>(V.data(), n, n, c, C1.data(), W2.data());
  EXPECT_EQ(std::memcmp(W1.data(), W2.data(), sizeof(double) * std::size_t(W1.size())), 0);
  EXPECT_GT((W1 - W0).norm(), 0.0);
  // The triangular solves, on a random unit lower triangular factor.
  std::vector<int> Lp{0}, Li;
  std::vector<double> Lx, inv_d;
  CGAL_bof::internal::Random rng(3);
  for(int j = 0; j < int(n); ++j)
  {
    for(int i = j + 1; i < std::min(int(n), j + 6); ++i)
    {
      Li.push_back(i);
      Lx.push_back(rng.uniform(-0.3, 0.3));
    }
    Lp.push_back(int(Li.size()));
    inv_d.push_back(1.0 / rng.uniform(1, 2));
  }
  Eigen::MatrixXd Z1 = W0, Z2 = W0;
  bk::ldlt_solve_body<8>(int(n), Lp.data(), Li.data(), Lx.data(), inv_d.data(), Z1.data());
  bk::ldlt_solve_avx2<8>(int(n), Lp.data(), Li.data(), Lx.data(), inv_d.data(), Z2.data());
  EXPECT_EQ(std::memcmp(Z1.data(), Z2.data(), sizeof(double) * std::size_t(Z1.size())), 0);
#else
  GTEST_SKIP() << "no run-time dispatch in this build (not x86-64 GCC/Clang, or built for AVX2 already)";
#endif
}

TEST(BlockLanczos, AgreesWithTheDenseSolverAndIsMassOrthonormal)
{
  const Mesh tm = bof_test::to_mesh<Mesh>(bof_test::perturbed(bof_test::icosphere(3), 0.03, 21));
  const std::size_t k = 60;
  const auto dense = CGAL_bof::compute_laplace_beltrami_eigenbasis(
      tm, bp::number_of_eigenpairs(k).spectral_traits(CGAL_bof::Dense_eigen_traits()));
  Eigen::SparseMatrix<double> S, M;
  const double area = CGAL_bof::cotangent_laplacian(tm, S, M);
  M /= area;
  for(int b : {1, 4, 8})
  {
    const auto basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, bp::number_of_eigenpairs(k).spectral_traits(forced_block(b)));
    ASSERT_EQ(basis.solver_report().method, "block Lanczos") << "block " << b;
    EXPECT_LT(max_rel_diff(basis.eigenvalues(), dense.eigenvalues(), 1), 1e-9) << "block " << b;
    EXPECT_NEAR(basis.eigenvalue(0), 0.0, 1e-8);
    const Eigen::MatrixXd& U = basis.eigenvectors();
    const Eigen::MatrixXd G = U.transpose() * (M * U);
    EXPECT_LT((G - Eigen::MatrixXd::Identity(Eigen::Index(k), Eigen::Index(k))).cwiseAbs().maxCoeff(), 1e-10) << "block " << b;
    const Eigen::MatrixXd R = S * U - M * U * basis.eigenvalues().asDiagonal();
    EXPECT_LT(R.cwiseAbs().maxCoeff() / basis.eigenvalues().maxCoeff(), 1e-7) << "block " << b;
  }
}

TEST(BlockLanczos, FindsEveryCopyOfTheRepeatedEigenvaluesOfASymmetricSphere)
{
  const Mesh tm = bof_test::to_mesh<Mesh>(bof_test::icosphere(3));
  const std::size_t k = 30;
  const auto dense = CGAL_bof::compute_laplace_beltrami_eigenbasis(
      tm, bp::number_of_eigenpairs(k).spectral_traits(CGAL_bof::Dense_eigen_traits()));
  for(int b : {1, 2, 4})
  {
    const auto block = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, bp::number_of_eigenpairs(k).spectral_traits(forced_block(b)));
    EXPECT_LT(max_rel_diff(block.eigenvalues(), dense.eigenvalues(), 1), 1e-8) << "block " << b;
    // Certified: as many eigenvalues of the pencil below the threshold as the result has there.
    // With blocks of 2 the first solve (30 pairs) lacks a copy of a repeated eigenvalue: the
    // inertia check finds it and the solve is repeated with 40 pairs.
    const CGAL_bof::Eigensolver_report& r = block.solver_report();
    ASSERT_EQ(r.method, "block Lanczos") << "block " << b;
    if(b == 2) EXPECT_GT(r.computed, k);
    std::ptrdiff_t below = 0;
    for(Eigen::Index i = 0; i < dense.eigenvalues().size(); ++i) below += dense.eigenvalue(std::size_t(i)) < r.inertia_threshold;
    EXPECT_EQ(r.inertia_count, below) << "block " << b;
    EXPECT_GT(r.inertia_count, 0) << "block " << b;
    std::cout << "block " << b << ": " << r.computed << " pairs computed, " << r.inertia_count << " eigenvalues below "
              << r.inertia_threshold << std::endl;
  }
}

TEST(BlockLanczos, TheInertiaCountIsTheNumberOfEigenvaluesBelowTheThreshold)
{
  const Mesh tm = bof_test::to_mesh<Mesh>(bof_test::perturbed(bof_test::icosphere(2), 0.05, 3));
  Eigen::SparseMatrix<double> S, M;
  const double area = CGAL_bof::cotangent_laplacian(tm, S, M);
  M /= area;
  const auto dense = CGAL_bof::compute_laplace_beltrami_eigenbasis(
      tm, bp::number_of_eigenpairs(100).spectral_traits(CGAL_bof::Dense_eigen_traits()));
  const Eigen::VectorXd mass = M.diagonal();
  CGAL_bof::internal::Ldlt_block_shift_invert op;
  ASSERT_TRUE(op.factorize(S, mass, -1e-3));
  Eigen::MatrixXd R = Eigen::MatrixXd::Random(S.rows(), 4), before, after;
  op.apply(R, before);
  for(Eigen::Index j : {1, 2, 17, 60, 99})
  {
    const double tau = 0.5 * (dense.eigenvalue(std::size_t(j - 1)) + dense.eigenvalue(std::size_t(j)));
    EXPECT_EQ(op.count_eigenvalues_below(S, mass, tau), j) << "tau = " << tau;
  }
  EXPECT_EQ(op.count_eigenvalues_below(S, mass, -1.0), 0);
  // The operator of factorize() is the same after the counts, bit for bit, and the constant mode
  // ψ = M^{1/2} 1 has θ = 1/(0 − σ) = 1000.
  op.apply(R, after);
  EXPECT_EQ(before, after);
  Eigen::MatrixXd X = mass.cwiseSqrt(), Y;
  op.apply(X, Y);
  EXPECT_LT((Y.col(0).cwiseQuotient(X.col(0)).array() - 1e3).abs().maxCoeff(), 1e-6);
}

TEST(TridiagonalEigen, QrGivesTheEigenvaluesAndTheLastRowsOfTheEigenvectors)
{
  CGAL_bof::internal::Random rng(5);
  const Eigen::Index m = 80;
  Eigen::VectorXd d(m), e(m - 1);
  for(Eigen::Index i = 0; i < m; ++i) d[i] = rng.uniform(-1, 1);
  for(Eigen::Index i = 0; i + 1 < m; ++i) e[i] = rng.uniform(-1, 1);
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(m, m);
  T.diagonal() = d;
  T.diagonal(1) = e;
  T.diagonal(-1) = e;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(T);
  Eigen::VectorXd ev = d;
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(3, m);
  E.rightCols(3).setIdentity();
  ASSERT_TRUE(CGAL_bof::internal::tridiagonal_qr(ev, e, E));
  std::vector<Eigen::Index> order(static_cast<std::size_t>(m));
  for(Eigen::Index i = 0; i < m; ++i) order[std::size_t(i)] = i;
  std::sort(order.begin(), order.end(), [&ev](Eigen::Index a, Eigen::Index b) { return ev[a] < ev[b]; });
  for(Eigen::Index i = 0; i < m; ++i)
  {
    const Eigen::Index j = order[std::size_t(i)];
    EXPECT_NEAR(ev[j], es.eigenvalues()[i], 1e-13);
    // The last three rows of eigenvector i, up to its sign.
    const Eigen::Vector3d ours = E.col(j), ref = es.eigenvectors().col(i).tail(3);
    EXPECT_LT(std::min((ours - ref).norm(), (ours + ref).norm()), 1e-10) << "eigenvalue " << i;
  }
  // Already diagonal: nothing to do, E unchanged.
  Eigen::VectorXd dd = d, zero = Eigen::VectorXd::Zero(m - 1);
  Eigen::MatrixXd E2 = E;
  ASSERT_TRUE(CGAL_bof::internal::tridiagonal_qr(dd, zero, E2));
  EXPECT_EQ(dd, d);
  EXPECT_EQ(E2, E);
}

TEST(TridiagonalEigen, InverseIterationGivesOrthonormalEigenvectorsEvenForRepeatedEigenvalues)
{
  // Wilkinson's W21+ (pairs of eigenvalues equal to 14 digits) and two copies of a random
  // block side by side (every eigenvalue exactly double).
  std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> cases;
  {
    Eigen::VectorXd d(21), e = Eigen::VectorXd::Ones(20);
    for(int i = 0; i < 21; ++i) d[i] = std::abs(10 - i);
    cases.emplace_back(d, e);
  }
  {
    CGAL_bof::internal::Random rng(9);
    Eigen::VectorXd d(40), e(39);
    for(int i = 0; i < 20; ++i) d[i] = d[i + 20] = rng.uniform(0, 1);
    for(int i = 0; i < 19; ++i) e[i] = e[i + 20] = rng.uniform(0.1, 1);
    e[19] = 0;
    cases.emplace_back(d, e);
  }
  for(std::size_t c = 0; c < cases.size(); ++c)
  {
    const Eigen::VectorXd& d = cases[c].first;
    const Eigen::VectorXd& e = cases[c].second;
    const Eigen::Index m = d.size();
    Eigen::VectorXd ev = d;
    Eigen::MatrixXd none(0, m);
    ASSERT_TRUE(CGAL_bof::internal::tridiagonal_qr(ev, e, none));
    std::sort(ev.data(), ev.data() + m, std::greater<double>());
    const Eigen::Index p = m - 3;
    Eigen::MatrixXd Z;
    CGAL_bof::internal::tridiagonal_eigenvectors(d, e, ev.head(p), Z);
    EXPECT_LT((Z.transpose() * Z - Eigen::MatrixXd::Identity(p, p)).cwiseAbs().maxCoeff(), 1e-13) << "case " << c;
    EXPECT_LT(CGAL_bof::internal::tridiagonal_residuals(d, e, ev.head(p), Z).maxCoeff(), 1e-12 * ev.cwiseAbs().maxCoeff())
        << "case " << c;
  }
}

TEST(TridiagonalEigen, TheProjectedEigensolverMatchesTheDenseOneAndFallsBackToItWhenACheckFails)
{
  // A block-tridiagonal projected matrix as block Lanczos builds it (blocks of 3, one eigenvalue
  // 10⁵ times the others, as the constant mode of shift-invert Lanczos), and its coupling B.
  CGAL_bof::internal::Random rng(17);
  const Eigen::Index m = 60, b = 3, p = 20;
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(m, m);
  for(Eigen::Index i = 0; i < m; ++i)
    for(Eigen::Index j = 0; j < m; ++j) Q(i, j) = rng.uniform(-1, 1);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(Q);
  Q = qr.householderQ();
  Eigen::VectorXd lambda(m);
  lambda[0] = 1000;
  for(Eigen::Index i = 1; i < m; ++i) lambda[i] = 0.01 / double(i);
  const Eigen::MatrixXd H = Q * lambda.asDiagonal() * Q.transpose();
  Eigen::MatrixXd Bl(b, b);
  for(Eigen::Index i = 0; i < b; ++i)
    for(Eigen::Index j = 0; j < b; ++j) Bl(i, j) = rng.uniform(-1e-3, 1e-3);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(H);
  for(double tolerance : {1e-10, 1e-300}) // the second: no inverse-iteration vector passes, the dense solver takes over
  {
    CGAL_bof::internal::block_lanczos::Projected_eigensolver pe(tolerance);
    ASSERT_TRUE(pe.compute(H, Bl));
    Eigen::MatrixXd Y;
    ASSERT_TRUE(pe.vectors(H, Bl, p, Y));
    for(Eigen::Index i = 0; i < p; ++i)
    {
      const Eigen::Index col = m - 1 - i;
      EXPECT_NEAR(pe.values[i], es.eigenvalues()[col], 1e-12 * 1000) << "tolerance " << tolerance << ", pair " << i;
      // Residual coordinates B yₗ and the eigenvector, up to its sign.
      const Eigen::VectorXd y = es.eigenvectors().col(col);
      const double sign = y.dot(Y.col(i)) < 0 ? -1.0 : 1.0;
      EXPECT_LT((Y.col(i) - sign * y).norm(), 1e-9) << "tolerance " << tolerance << ", pair " << i;
      EXPECT_LT((pe.S.col(i) - sign * Bl * y.tail(b)).norm(), 1e-12) << "tolerance " << tolerance << ", pair " << i;
    }
    EXPECT_LT((Y.transpose() * Y - Eigen::MatrixXd::Identity(p, p)).cwiseAbs().maxCoeff(), 1e-13);
  }
}

// A random symmetric matrix of half-bandwidth b, and the same with entries of size `noise`
// outside the band (what the band reduction must ignore).
static std::pair<Eigen::MatrixXd, Eigen::MatrixXd> random_band(Eigen::Index m, Eigen::Index b, double noise, unsigned seed)
{
  CGAL_bof::internal::Random rng(seed);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, m), N = Eigen::MatrixXd::Zero(m, m);
  for(Eigen::Index j = 0; j < m; ++j)
    for(Eigen::Index i = j; i < m; ++i)
    {
      if(i - j <= b) A(i, j) = A(j, i) = rng.uniform(-1, 1);
      else N(i, j) = N(j, i) = noise * rng.uniform(-1, 1);
    }
  return {A, A + N};
}

TEST(TridiagonalEigen, TheBandReductionIsAnOrthogonalSimilarityToATridiagonalMatrix)
{
  const std::pair<Eigen::Index, Eigen::Index> cases[] = {{1, 1}, {2, 1}, {3, 2}, {40, 1}, {40, 3}, {61, 4}, {30, 29}, {30, 40}};
  for(const auto& [m, b] : cases)
  {
    const auto [A, noisy] = random_band(m, b, 1e-3, unsigned(m * 100 + b));
    CGAL_bof::internal::Band_tridiagonalization band;
    const Eigen::Index r = std::min<Eigen::Index>(3, m);
    band.compute(noisy, b, r);
    Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(m, m);
    band.apply_q(Q);
    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(m, m);
    T.diagonal() = band.diagonal();
    if(m > 1)
    {
      T.diagonal(-1) = band.sub_diagonal();
      T.diagonal(1) = band.sub_diagonal();
    }
    const double scale = A.norm();
    EXPECT_LT((Q.transpose() * Q - Eigen::MatrixXd::Identity(m, m)).norm(), 1e-13) << m << ", " << b;
    // Qᵀ A Q = T for the band part of the input: the entries outside it are not read
    EXPECT_LT((Q.transpose() * A * Q - T).norm(), 1e-13 * scale) << m << ", " << b;
    EXPECT_LT((band.last_rows_of_q() - Q.bottomRows(r)).norm(), 1e-14) << m << ", " << b;
    if(b >= 2 && b < m - 1) EXPECT_GT(band.number_of_rotations(), std::size_t(m)) << m << ", " << b;
  }
}

TEST(TridiagonalEigen, TheBandedPathOfTheProjectedEigensolverMatchesTheDenseSolver)
{
  // A banded projected matrix (half-bandwidth 4, as block Lanczos with blocks of 4 builds it
  // before any restart) with rounding-level entries outside the band, one eigenvalue 10⁴ times
  // the others.
  const Eigen::Index m = 80, b = 4, p = 25;
  auto [H, noisy] = random_band(m, b, 1e-15, 5);
  H(0, 0) += 1e4;
  noisy(0, 0) += 1e4;
  CGAL_bof::internal::Random rng(6);
  Eigen::MatrixXd Bl(b, b);
  for(Eigen::Index i = 0; i < b; ++i)
    for(Eigen::Index j = 0; j < b; ++j) Bl(i, j) = rng.uniform(-1e-3, 1e-3);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(H);
  CGAL_bof::internal::block_lanczos::Projected_eigensolver pe(1e-10);
  ASSERT_TRUE(pe.compute(noisy, Bl, b));
  for(Eigen::Index i = 0; i < m; ++i) EXPECT_NEAR(pe.values[i], es.eigenvalues()[m - 1 - i], 1e-12 * 1e4) << i;
  Eigen::MatrixXd Y;
  ASSERT_TRUE(pe.vectors(noisy, Bl, p, Y));
  for(Eigen::Index i = 0; i < p; ++i)
  {
    const Eigen::VectorXd y = es.eigenvectors().col(m - 1 - i);
    const double sign = y.dot(Y.col(i)) < 0 ? -1.0 : 1.0;
    EXPECT_LT((Y.col(i) - sign * y).norm(), 1e-9) << i;
    EXPECT_LT((pe.S.col(i) - sign * Bl * y.tail(b)).norm(), 1e-12) << i;
  }
  EXPECT_LT((Y.transpose() * Y - Eigen::MatrixXd::Identity(p, p)).cwiseAbs().maxCoeff(), 1e-13);
}

TEST(BlockLanczos, IsDeterministicAndFallsBackToSpectraWhereItDoesNotPay)
{
  Mesh tm;
  const std::string file = bof_test::data_dir() + "/shrec10_subset25/meshes/T8.off";
  if(!bof_test::file_exists(file)) GTEST_SKIP() << "data not found (" << file << ")";
  CGAL_bof::read_triangle_mesh(file, tm);
  // Below both size thresholds (2,000 vertices, 80 pairs) the default is Spectra_traits (the
  // previous default), bit for bit.
  const auto few = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, bp::number_of_eigenpairs(50));
  const auto few_spectra = CGAL_bof::compute_laplace_beltrami_eigenbasis(
      tm, bp::number_of_eigenpairs(50).spectral_traits(CGAL_bof::Spectra_traits()));
  EXPECT_EQ(few.eigenvalues(), few_spectra.eigenvalues());
  EXPECT_EQ(few.eigenvectors(), few_spectra.eigenvectors());
  EXPECT_NE(few.solver_report().method.find("Spectra"), std::string::npos) << few.solver_report().method;
  // The default 100 pairs: the block method, certified, equal to Spectra's to 1e-10.
  const auto by_default = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm);
  const auto spectra = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, bp::spectral_traits(CGAL_bof::Spectra_traits()));
  EXPECT_EQ(by_default.solver_report().method, "block Lanczos");
  EXPECT_LT(max_rel_diff(by_default.eigenvalues(), spectra.eigenvalues(), 1), 1e-10);
  EXPECT_EQ(by_default.solver_report().computed, 100u);
  EXPECT_EQ(by_default.solver_report().inertia_count, 100);
  EXPECT_GT(by_default.solver_report().inertia_threshold, by_default.eigenvalue(99));
  // The block method twice: the same bits (seeded start block).
  const auto a = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, bp::spectral_traits(forced_block()));
  const auto b = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, bp::spectral_traits(forced_block()));
  EXPECT_EQ(a.eigenvalues(), b.eigenvalues());
  EXPECT_EQ(a.eigenvectors(), b.eigenvectors());
  EXPECT_LT(max_rel_diff(a.eigenvalues(), spectra.eigenvalues(), 1), 1e-10);
  const CGAL_bof::Eigensolver_report& r = a.solver_report();
  EXPECT_EQ(r.block_size, 4u);
  EXPECT_EQ(r.computed, 100u);
  EXPECT_GE(r.operations, 200u);
  EXPECT_GE(r.iterations, 1u); // the test's basis (2 k) is restarted
  EXPECT_GT(r.solve_seconds, 0.0);
  EXPECT_GT(r.orthogonalization_seconds, 0.0);
  EXPECT_GE(r.total_seconds, r.factorization_seconds + r.solve_seconds + r.orthogonalization_seconds);
  // A margin given: k + margin pairs, certified too.
  const auto margin = CGAL_bof::compute_laplace_beltrami_eigenbasis(
      tm, bp::spectral_traits(CGAL_bof::Block_lanczos_traits(1e-3, 20, 1e-10, 1000, 4, 4.0, 0)));
  EXPECT_EQ(margin.solver_report().computed, 120u);
  EXPECT_EQ(margin.solver_report().inertia_count, 100);
  EXPECT_LT(max_rel_diff(margin.eigenvalues(), spectra.eigenvalues(), 1), 1e-10);
  // A full (non-diagonal) mass matrix: Spectra's generalised mode.
  const auto full = CGAL_bof::compute_laplace_beltrami_eigenbasis(
      tm, bp::number_of_eigenpairs(20).mass_matrix_type(CGAL_bof::Mass_matrix_type::FULL_FEM).spectral_traits(forced_block()));
  EXPECT_NE(full.solver_report().method.find("non-diagonal"), std::string::npos) << full.solver_report().method;
}

TEST(BlockLanczos, ABasisTooSmallOrABadOperatorIsAReportedFailure)
{
  CGAL_bof::internal::Block_lanczos_options o;
  o.wanted = 10;
  o.block_size = 4;
  o.subspace = 30;
  Eigen::VectorXd theta;
  Eigen::MatrixXd X;
  CGAL_bof::internal::Block_lanczos_outcome out;
  const auto identity = [](const Eigen::Ref<const Eigen::MatrixXd>& in, Eigen::MatrixXd& res) { res = in; };
  EXPECT_FALSE(CGAL_bof::internal::block_lanczos_largest(identity, 20, o, theta, X, out)); // 30 + 8 > 20
  EXPECT_NE(out.message.find("inconsistent sizes"), std::string::npos) << out.message;
  // A diagonal operator with known eigenvalues 1..200: the 10 largest, exactly.
  const auto diagonal = [](const Eigen::Ref<const Eigen::MatrixXd>& in, Eigen::MatrixXd& res) {
    res = Eigen::VectorXd::LinSpaced(in.rows(), 1, double(in.rows())).asDiagonal() * in;
  };
  ASSERT_TRUE(CGAL_bof::internal::block_lanczos_largest(diagonal, 200, o, theta, X, out)) << out.message;
  for(int i = 0; i < 10; ++i) EXPECT_NEAR(theta[i], 200.0 - i, 1e-9 * 200);
  // No restart allowed and a slowly converging spectrum: the failure says why.
  o.max_restarts = 0;
  o.subspace = 24;
  const auto clustered = [](const Eigen::Ref<const Eigen::MatrixXd>& in, Eigen::MatrixXd& res) {
    Eigen::VectorXd d(in.rows());
    for(Eigen::Index i = 0; i < d.size(); ++i) d[i] = 1.0 + 1e-3 * double(i);
    res = d.asDiagonal() * in;
  };
  EXPECT_FALSE(CGAL_bof::internal::block_lanczos_largest(clustered, 2000, o, theta, X, out));
  EXPECT_NE(out.message.find("did not converge"), std::string::npos) << out.message;
}

// ------------------------------------------------------------------ non-finite values (issue 8)

namespace {

// The basis `b` with eigenvalue `i` replaced by `lambda` (i >= 0), or else the eigenvector entry
// (r, c) replaced by `x`.
CGAL_bof::Laplace_beltrami_eigenbasis edited(const CGAL_bof::Laplace_beltrami_eigenbasis& b, Eigen::Index i, double lambda,
                                             Eigen::Index r = 0, Eigen::Index c = 0, double x = 0)
{
  Eigen::VectorXd values = b.eigenvalues();
  Eigen::MatrixXd vectors = b.eigenvectors();
  if(i >= 0) values[i] = lambda;
  else vectors(r, c) = x;
  return CGAL_bof::Laplace_beltrami_eigenbasis(values, vectors, b.mass(), b.length_scale());
}

} // namespace

TEST(SpectralDistances, NonFiniteWeightIsAnErrorNamingTheEigenpair)
{
  const Mesh tm = bof_test::to_mesh<Mesh>(bof_test::perturbed(bof_test::icosphere(2), 0.05, 3));
  const auto basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, bp::number_of_eigenpairs(10));
  // A negative eigenvalue: 1/sqrt(lambda) is NaN.
  const auto bad = edited(basis, 3, -1e-3);
  bof_test::expect_numerical_error([&] { CGAL_bof::Spectral_embedding e(bad, CGAL_bof::Commute_time_distance()); },
                                   {"spectral embedding", "weight of eigenpair 3", "NaN"});
  // A zero eigenvalue beyond the first: 1/lambda is infinite.
  bof_test::expect_numerical_error(
      [&] { CGAL_bof::distances_from_sources(edited(basis, 2, 0.0), CGAL_bof::Biharmonic_distance(), {0, 1}); },
      {"weight of eigenpair 2", "+inf"});
}

TEST(SpectralDistances, NanEigenvectorEntryIsAnErrorInSignaturesAndDistances)
{
  const Mesh tm = bof_test::to_mesh<Mesh>(bof_test::perturbed(bof_test::icosphere(2), 0.05, 3));
  const auto basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, bp::number_of_eigenpairs(10));
  const auto bad = edited(basis, -1, 0, 7, 4, std::numeric_limits<double>::quiet_NaN());
  const std::vector<double> times = {0.01, 0.1};
  bof_test::expect_numerical_error([&] { CGAL_bof::heat_kernel_signatures(bad, times); },
                                   {"heat kernel signatures", "signature", "NaN at (7, 0)"});
  // (In builds without NDEBUG the embedding itself reports the coordinate first.)
  bof_test::expect_numerical_error(
      [&] { CGAL_bof::distances_from_sources(bad, CGAL_bof::Commute_time_distance(), {0, 1}); }, {"spectral", "NaN"});
  const auto inf = edited(basis, -1, 0, 7, 4, std::numeric_limits<double>::infinity());
  bof_test::expect_numerical_error([&] { CGAL_bof::heat_kernel_signatures(inf, times, false); }, {"+inf at (7, 0)"});
}
