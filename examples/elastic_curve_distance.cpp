// Elastic shape distance between two closed curves, and their alignment. Usage:
//   elastic_curve_distance [a.polylines.txt b.polylines.txt [aligned.polylines.txt]] [--svg PREFIX]
// Reads the first polyline of each file (CGAL format "n x1 y1 z1 ... xn yn zn"; two made-up curves
// without arguments: a bent ellipse, and the same ellipse with a third harmonic added, rotated and
// sampled unevenly), resamples both to 100 points uniformly in arc length (centred, unit length),
// prints the distances (fast, exhaustive), writes the first curve and the second aligned onto it.
// With --svg, also PREFIX_alignment.svg: the pair before and after the alignment, with the matched
// samples joined.
#include <CGAL_bof/Curve_distance/Elastic_closed_curve_distance.h>
#include <CGAL_bof/Curve_distance/closed_curve_from_polyline.h>
#include <CGAL_bof/IO/write_curves_svg.h>

#include <Eigen/Geometry>

#include <cmath>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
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

// The samples centred and scaled to unit length (the length of the closed polygon is ‖q‖²).
bof::Srv_matrix unit_length(bof::Srv_matrix x)
{
  x.colwise() -= x.rowwise().mean();
  const bof::Srv_matrix q = bof::curve_to_srv(x);
  return x / bof::srv_inner_product(q, q);
}

int main(int argc, char** argv)
{
  std::vector<std::string> files;
  std::string svg_prefix;
  for(int i = 1; i < argc; ++i)
  {
    if(std::string(argv[i]) == "--svg" && i + 1 < argc) svg_prefix = argv[++i];
    else files.push_back(argv[i]);
  }
  try
  {
    const std::size_t T = 100;
    bof::Closed_curve_3 a, b;
    if(files.size() >= 2)
    {
      a = bof::closed_curve_from_polyline(read_first_polyline(files[0]), T, files[0]);
      b = bof::closed_curve_from_polyline(read_first_polyline(files[1]), T, files[1]);
    }
    else
    {
      const double two_pi = 2 * 3.14159265358979323846;
      std::vector<Eigen::Vector3d> ellipse, wobbly;
      for(int i = 0; i < 2000; ++i) // finely sampled: resampled uniformly in arc length below
      {
        const double t = two_pi * i / 2000.0;
        ellipse.emplace_back(std::cos(t), 0.6 * std::sin(t), 0.3 * std::cos(2 * t)); // bent ellipse
      }
      const Eigen::Matrix3d R = Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
      bof::Closed_curve_3::Samples s(3, Eigen::Index(T));
      for(std::size_t j = 0; j < T; ++j)
      {
        // samples bunched unevenly along the curve: u = t + 0.25 sin(t) / 2π is increasing
        const double u = two_pi * (double(j) / double(T) + 0.3) + 0.25 * std::sin(two_pi * double(j) / double(T));
        const Eigen::Vector3d p(std::cos(u) + 0.08 * std::cos(3 * u), 0.6 * std::sin(u) + 0.06 * std::sin(3 * u),
                                0.3 * std::cos(2 * u) + 0.05 * std::cos(3 * u)); // + a third harmonic
        s.col(Eigen::Index(j)) = R * p;
      }
      a = bof::closed_curve_from_polyline(ellipse, T); // uniform in arc length, centred, unit length
      b = bof::Closed_curve_3(s); // as given: any sampling works for the distance
    }
    const bof::Elastic_closed_curve_distance fast; // default: fast seed search
    const bof::Elastic_closed_curve_distance exhaustive(bof::parameters::seed_search(bof::Seed_search::EXHAUSTIVE));
    std::cout << "elastic distance (fast):       " << fast(a, b) << " rad\n";
    std::cout << "elastic distance (exhaustive): " << exhaustive(a, b) << " rad\n";

    const bof::Curve_alignment al = fast.align(a, b); // b onto a
    std::cout << "rotation angle " << Eigen::AngleAxisd(al.rotation).angle() << " rad, start point "
              << al.start << " (seed sample " << al.shift << ")\n";
    const std::string out_name = files.size() >= 3 ? files[2] : "aligned.polylines.txt";
    std::ofstream out(out_name);
    write_closed_polyline(out, a.samples()); // the target
    const bof::Srv_matrix y = unit_length(bof::apply_alignment(b.samples(), al)); // b aligned onto it
    write_closed_polyline(out, y);
    std::cout << "wrote " << out_name << '\n';

    if(!svg_prefix.empty())
    {
      // Sample j of the aligned curve is R b(start + γ_j): before the rotation, b(start + γ_j) is
      // the point of b matched to sample j of a.
      bof::Srv_matrix matched;
      bof::warp_closed_curve(b.samples(), al.start, al.gamma, matched, al.interpolation);
      bof::Svg_curve target, before, after;
      target.samples = a.samples();
      before.samples = unit_length(matched);
      after.samples = y;
      before.color = after.color = Eigen::Vector3d(0.85, 0.37, 0.0);
      before.offset = Eigen::Vector2d(0.6, 0); // beside a; both curves have unit length
      bof::Svg_curve beside = after;
      beside.offset = before.offset;
      std::vector<std::size_t> every_10th, every_5th; // the samples joined in each panel
      for(std::size_t j = 0; j < T; j += 5)
      {
        every_5th.push_back(j);
        if(j % 10 == 0) every_10th.push_back(j);
      }
      const std::vector<bof::Svg_curves_panel> panels = {{"before: a (blue), b (orange)", {target, before}, every_10th},
                                                         {"after the alignment of b", {target, beside}, every_10th},
                                                         {"after, overlaid", {target, after}, every_5th}};
      bof::Svg_curves_options fig;
      fig.panel_width = 360;
      fig.panel_height = 160;
      std::ostringstream title;
      title << "elastic distance " << std::setprecision(3) << al.distance << " rad";
      fig.title = title.str();
      bof::write_curves_svg(svg_prefix + "_alignment.svg", panels, fig);
      std::cout << "wrote " << svg_prefix << "_alignment.svg\n";
    }
    return 0;
  }
  catch(const bof::Invalid_input& e)
  {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
}
