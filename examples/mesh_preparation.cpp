// Stage 0: reading and preparing meshes. Usage:
//   mesh_preparation [mesh1.off mesh2.off ...] [--svg PREFIX]
// Without a file: a synthetic hand written as an OFF polygon soup with the defects of real files
// (every face with its own copies of its corners, one face in ten reversed, a small second
// component), then read back. Prints the Mesh_preparation_report of every mesh. With --svg, also
// PREFIX_preparation.svg: every mesh as read (top row) and as prepared (bottom row), in one frame
// per mesh. Top: in red the faces at a non-manifold edge of the file, in magenta the faces that the
// preparation removed, in orange those that it reoriented (the minority orientation). Bottom: in
// blue the faces at a border edge. Dots mark the highlighted faces when they are few.
#include <CGAL_bof/Datasets/make_synthetic_dataset.h>
#include <CGAL_bof/IO/write_mesh_svg_grid.h>
#include <CGAL_bof/Preparation/read_triangle_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/bounding_box.h>

#include <Eigen/Eigenvalues>

#include <array>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace bp = CGAL_bof::parameters;
typedef std::array<double, 9> Face_key; // the corners of a face, sorted, with the first one ahead

// Key of face f and whether its corners are in cyclic order (ignores the start corner).
std::pair<Face_key, bool> face_key(const CGAL_bof::Svg_grid_panel& p, std::size_t f)
{
  std::array<std::array<double, 3>, 3> c;
  for(int i = 0; i < 3; ++i) c[i] = {p.points[p.triangles[f][i]].x(), p.points[p.triangles[f][i]].y(), p.points[p.triangles[f][i]].z()};
  const int m = int(std::min_element(c.begin(), c.end()) - c.begin());
  const bool forward = c[(m + 1) % 3] < c[(m + 2) % 3];
  std::sort(c.begin(), c.end());
  return {{c[0][0], c[0][1], c[0][2], c[1][0], c[1][1], c[1][2], c[2][0], c[2][1], c[2][2]}, forward};
}

// Colours the faces of `p` whose index is in `highlighted` (by colour); dots on them when few.
void highlight(CGAL_bof::Svg_grid_panel& p, const std::map<std::size_t, Eigen::Vector3d>& highlighted)
{
  p.face_colors.assign(p.triangles.size(), Eigen::Vector3d(0.82, 0.82, 0.85));
  for(const auto& [f, colour] : highlighted)
  {
    p.face_colors[f] = colour;
    if(highlighted.size() <= 40)
      p.marks.push_back((p.points[p.triangles[f][0]] + p.points[p.triangles[f][1]] + p.points[p.triangles[f][2]]) / 3);
  }
}

// Faces of a panel at an edge with `count` incident faces (border: 1, non-manifold: 3).
std::vector<std::size_t> faces_at_edges(const CGAL_bof::Svg_grid_panel& p, bool border)
{
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> edges;
  for(std::size_t f = 0; f < p.triangles.size(); ++f)
    for(int i = 0; i < 3; ++i)
      edges[std::minmax(p.triangles[f][i], p.triangles[f][(i + 1) % 3])].push_back(f);
  std::vector<std::size_t> out;
  for(const auto& e : edges)
    if(border ? e.second.size() == 1 : e.second.size() > 2) out.insert(out.end(), e.second.begin(), e.second.end());
  return out;
}

int main(int argc, char** argv)
{
  std::vector<std::string> files;
  std::string svg_prefix;
  for(int i = 1; i < argc; ++i)
    if(std::string(argv[i]) == "--svg" && i + 1 < argc) svg_prefix = argv[++i];
    else files.push_back(argv[i]);
  try
  {
    if(files.empty()) // the synthetic soup
    {
      Mesh hand;
      CGAL_bof::make_synthetic_model(CGAL_bof::Synthetic_class::HAND, 0, 1, hand, bp::target_number_of_vertices(1000));
      files.push_back((std::filesystem::temp_directory_path() / "CGAL_bof_soup.off").string());
      std::ofstream off(files.back());
      off << "OFF\n" << 3 * num_faces(hand) + 4 << ' ' << num_faces(hand) + 4 << " 0\n";
      for(auto f : faces(hand))
        for(auto v : vertices_around_face(hand.halfedge(f), hand)) off << hand.point(v) << '\n';
      const K::Iso_cuboid_3 box = CGAL::bounding_box(hand.points().begin(), hand.points().end());
      for(const K::Vector_3 d : {K::Vector_3(0, 0, 0), K::Vector_3(0.1, 0, 0), K::Vector_3(0, 0.1, 0), K::Vector_3(0, 0, 0.1)})
        off << box.max() + K::Vector_3(0.1, 0, 0) + d << '\n'; // a small tetrahedron beside the hand
      for(std::size_t f = 0; f < num_faces(hand); ++f)
        off << "3 " << 3 * f << ' ' << 3 * f + (f % 10 ? 1 : 2) << ' ' << 3 * f + (f % 10 ? 2 : 1) << '\n'; // 1 in 10 reversed
      const std::size_t t = 3 * num_faces(hand);
      off << "3 " << t << ' ' << t + 2 << ' ' << t + 1 << "\n3 " << t << ' ' << t + 1 << ' ' << t + 3 << "\n3 " << t << ' '
          << t + 3 << ' ' << t + 2 << "\n3 " << t + 1 << ' ' << t + 2 << ' ' << t + 3 << '\n';
    }
    std::vector<CGAL_bof::Svg_grid_panel> before, after;
    for(const std::string& file : files)
    {
      Mesh mesh;
      const CGAL_bof::Mesh_preparation_report r = CGAL_bof::read_triangle_mesh(file, mesh);
      std::cout << file << ": " << r.input_vertices << " vertices, " << r.input_faces << " faces read; " << r.vertices
                << " vertices, " << r.faces << " faces prepared; area " << r.original_area << " -> 1\n  " << r.summary() << '\n';
      // The soup as read (CGAL's reader, no repair), moved like the prepared mesh: s (p - c).
      std::vector<K::Point_3> points;
      std::vector<std::vector<std::size_t>> polygons;
      CGAL::IO::read_polygon_soup(file, points, polygons);
      CGAL_bof::Svg_grid_panel in, out;
      const Eigen::Vector3d c(r.translation[0], r.translation[1], r.translation[2]);
      for(const K::Point_3& q : points) in.points.push_back(r.scale_factor * (Eigen::Vector3d(q.x(), q.y(), q.z()) - c));
      for(const auto& poly : polygons)
        for(std::size_t i = 1; i + 1 < poly.size(); ++i) in.triangles.push_back({poly[0], poly[i], poly[i + 1]});
      for(auto v : vertices(mesh)) out.points.push_back(Eigen::Vector3d(mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()));
      for(auto f : faces(mesh))
      {
        std::array<std::size_t, 3> t;
        int k = 0;
        for(auto v : vertices_around_face(mesh.halfedge(f), mesh)) t[k++] = v.idx();
        out.triangles.push_back(t);
      }
      // What changed: the faces of the file missing from the prepared mesh, or reversed in it.
      std::map<Face_key, bool> prepared;
      for(std::size_t f = 0; f < out.triangles.size(); ++f) prepared.insert(face_key(out, f));
      std::map<std::size_t, Eigen::Vector3d> changed, border;
      std::vector<std::size_t> same, reversed;
      for(std::size_t f = 0; f < in.triangles.size(); ++f)
      {
        const auto [key, forward] = face_key(in, f);
        const auto it = prepared.find(key);
        if(it == prepared.end()) changed[f] = Eigen::Vector3d(0.8, 0.1, 0.8);
        else (it->second == forward ? same : reversed).push_back(f);
      }
      const std::size_t removed = changed.size();
      for(std::size_t f : reversed.size() <= same.size() ? reversed : same) changed[f] = Eigen::Vector3d(1.0, 0.6, 0.0);
      const std::vector<std::size_t> non_manifold = faces_at_edges(in, false);
      for(std::size_t f : non_manifold) changed[f] = Eigen::Vector3d(0.85, 0.1, 0.1);
      for(std::size_t f : faces_at_edges(out, true)) border[f] = Eigen::Vector3d(0.15, 0.4, 0.9);
      highlight(in, changed);
      highlight(out, border);
      // One frame for both: the axis of least variance of the file, tilted by 35 degrees.
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for(const auto& q : in.points) mean += q / double(in.points.size());
      Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
      for(const auto& q : in.points) C += (q - mean) * (q - mean).transpose();
      const Eigen::Matrix3d axes = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(C).eigenvectors();
      in.view_direction = out.view_direction = Eigen::Vector3d(0.82 * axes.col(0) + 0.57 * axes.col(1));
      in.up_direction = out.up_direction = Eigen::Vector3d(axes.col(1));

      const std::string name = std::filesystem::path(file).stem().string();
      std::ostringstream area;
      area << "area " << std::setprecision(4) << r.original_area;
      in.labels = {name + " as read: " + std::to_string(r.input_vertices) + " V, " + std::to_string(r.input_faces) + " F",
                   area.str(), std::to_string(non_manifold.size()) + " faces at non-manifold edges",
                   std::to_string(removed) + " removed, " + std::to_string(std::min(same.size(), reversed.size())) + " reoriented"};
      out.labels = {"prepared: area 1, " + std::to_string(r.vertices) + " V, " + std::to_string(r.faces) + " F"};
      std::stringstream summary(r.summary());
      for(std::string item; std::getline(summary, item, ';');) out.labels.push_back(item.substr(item[0] == ' '));
      before.push_back(in);
      after.push_back(out);
    }
    if(!svg_prefix.empty())
    {
      before.insert(before.end(), after.begin(), after.end());
      CGAL_bof::Svg_rendering_options view;
      view.width = 300;
      view.height = 340;
      view.point_radius = 3;
      CGAL_bof::write_mesh_svg_grid(svg_prefix + "_preparation.svg", before, files.size(), "", view);
      std::cout << "wrote " << svg_prefix << "_preparation.svg\n";
    }
  }
  catch(const std::exception& e)
  {
    std::cerr << e.what() << '\n';
    return 1;
  }
  return 0;
}
