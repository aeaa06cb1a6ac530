// A project that uses the installed package: the cotangent Laplacian of a regular tetrahedron.
#include <CGAL_bof/version.h>
#include <CGAL_bof/Spectral/cotangent_laplacian.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <cmath>
#include <iostream>

int main()
{
  typedef CGAL::Simple_cartesian<double> K;
  CGAL::Surface_mesh<K::Point_3> tm;
  CGAL::make_tetrahedron(K::Point_3(1, 1, 1), K::Point_3(1, -1, -1), K::Point_3(-1, 1, -1), K::Point_3(-1, -1, 1), tm);
  Eigen::SparseMatrix<double> S, M;
  const double area = CGAL_bof::cotangent_laplacian(tm, S, M);
  // edge length 2*sqrt(2): S_ii = sqrt(3), total area = 4 * sqrt(3)/4 * 8
  const bool ok = std::abs(S.coeff(0, 0) - std::sqrt(3.0)) < 1e-12 && std::abs(area - 8 * std::sqrt(3.0)) < 1e-12;
  std::cout << "CGAL_bof " << CGAL_BOF_VERSION_STRING << (ok ? ": ok" : ": WRONG") << std::endl;
  return ok ? 0 : 1;
}
