// Elastic shape distance between two closed curves, and their alignment. Usage:
//   elastic_curve_distance [a.polylines.txt b.polylines.txt [aligned.polylines.txt]]
// Reads the first polyline of each file (CGAL format "n x1 y1 z1 ... xn yn zn"; two made-up curves
// without arguments), resamples both to 100 points uniformly in arc length (centred, unit length),
// prints the distances (fast, exhaustive), writes the first curve and the second aligned onto it.
#include <CGAL_bof/Curve_distance/Elastic_closed_curve_distance.h>
#include <CGAL_bof/Curve_distance/internal/resample_closed_polyline.h>
#include <CGAL_bof/Curve_distance/internal/synthetic_closed_curves.h>

#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace bof = CGAL_bof;

std::vector<Eigen::Vector3d> read_first_polyline(const std::string& file)
{
  std::ifstream in(file);
  std::size_t n = 0;
  if(!(in >> n)) throw bof::Invalid_input(file, "cannot read a polyline");
  std::vector<Eigen::Vector3d> p(n);
  for(Eigen::Vector3d& x : p)
    if(!(in >> x[0] >> x[1] >> x[2])) throw bof::Invalid_input(file, "truncated polyline");
  return p;
}

void write_closed_polyline(std::ostream& out, const bof::Srv_matrix& x)
{
  out << x.cols() + 1; // the first point again at the end: a closed polyline
  for(Eigen::Index j = 0; j <= x.cols(); ++j)
    out << ' ' << x(0, j % x.cols()) << ' ' << x(1, j % x.cols()) << ' ' << x(2, j % x.cols());
  out << '\n';
}

int main(int argc, char** argv)
{
  try
  {
    const std::size_t T = 100;
    bof::Closed_curve_3 a, b;
    if(argc >= 3)
    {
      a = bof::internal::resample_closed_polyline(read_first_polyline(argv[1]), T, argv[1]);
      b = bof::internal::resample_closed_polyline(read_first_polyline(argv[2]), T, argv[2]);
    }
    else // a bent ellipse, and a wobbly, rotated, unevenly sampled version of it
    {
      std::mt19937 rng(7);
      bof::internal::Fourier_closed_curve c = bof::internal::ellipse_curve(1.0, 0.6, 0.3), d = c;
      d.a.push_back(Eigen::Vector3d(0.08, 0.0, 0.05)); // a third harmonic
      d.b.push_back(Eigen::Vector3d(0.0, 0.06, 0.0));
      a = c.closed_curve(T); // uniform in arc length, centred, unit length
      b = bof::Closed_curve_3(bof::internal::random_rotation(rng) *
                              d.sample(T, bof::internal::Random_circle_diffeomorphism(rng, 0.5, 0.3)));
    }
    const bof::Elastic_closed_curve_distance fast; // default: fast seed search
    const bof::Elastic_closed_curve_distance exhaustive(bof::parameters::seed_search(bof::Seed_search::EXHAUSTIVE));
    std::cout << "elastic distance (fast):       " << fast(a, b) << " rad\n";
    std::cout << "elastic distance (exhaustive): " << exhaustive(a, b) << " rad\n";

    const bof::Curve_alignment al = fast.align(a, b); // b onto a
    std::cout << "rotation angle " << Eigen::AngleAxisd(al.rotation).angle() << " rad, start point "
              << al.start << " (seed sample " << al.shift << ")\n";
    const std::string out_name = argc >= 4 ? argv[3] : "aligned.polylines.txt";
    std::ofstream out(out_name);
    write_closed_polyline(out, a.samples()); // the target
    bof::Srv_matrix y = bof::apply_alignment(b.samples(), al); // b aligned onto it
    const bof::Srv_matrix q = bof::curve_to_srv(y);
    write_closed_polyline(out, y / bof::srv_inner_product(q, q)); // at unit length (‖q‖² = length)
    std::cout << "wrote " << out_name << '\n';
    return 0;
  }
  catch(const bof::Invalid_input& e)
  {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
}
