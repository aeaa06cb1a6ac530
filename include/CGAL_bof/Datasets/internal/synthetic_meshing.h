// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_DATASETS_INTERNAL_SYNTHETIC_MESHING_H
#define CGAL_BOF_DATASETS_INTERNAL_SYNTHETIC_MESHING_H

// Meshing of a posed synthetic shape with CGAL's Surface_mesher (GPL-3.0-or-later), and the
// checks of the mesh (PMP): see make_synthetic_dataset.h for what is checked and why.

#include <CGAL_bof/Datasets/make_synthetic_dataset.h>
#include <CGAL_bof/Datasets/internal/synthetic_shape.h>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_with_circumcenter_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Implicit_surface_3.h>
#include <CGAL/Robust_circumcenter_traits_3.h>
#include <CGAL/Surface_mesh_cell_base_3.h>
#include <CGAL/Surface_mesh_complex_2_in_triangulation_3.h>
#include <CGAL/Surface_mesh_default_criteria_3.h>
#include <CGAL/Surface_mesh_vertex_base_3.h>
#include <CGAL/Surface_mesher_generator.h>
#include <CGAL/tags.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace CGAL_bof {
namespace internal {
namespace synthetic {

// ------------------------------------------------------------------ checks
struct Mesh_check
{
  bool valid = false;
  std::string reason;
  std::size_t boundary_edges = 0, components = 0;
  long euler = 0;
  double area = 0, volume = 0;
};

// Orients the soup consistently (PMP::orient_polygon_soup) and outwards (positive volume), and
// checks with PMP that it is a closed, 2-manifold, connected, genus-0 surface.
inline Mesh_check orient_and_check(Soup& soup)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef CGAL::Epick::Point_3 Point;
  typedef CGAL::Surface_mesh<Point> Mesh;
  Mesh_check r;
  if(soup.triangles.empty())
  {
    r.reason = "empty mesh";
    return r;
  }
  std::vector<Point> points;
  points.reserve(soup.points.size());
  for(const auto& p : soup.points) points.emplace_back(p[0], p[1], p[2]);
  std::vector<std::array<std::size_t, 3>> triangles = soup.triangles;
  // false: a vertex had to be duplicated (a non-manifold edge or vertex), or the surface is not orientable
  if(!PMP::orient_polygon_soup(points, triangles))
  {
    r.reason = "not an orientable 2-manifold (a non-manifold edge or vertex)";
    return r;
  }
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, triangles, mesh);
  for(auto h : halfedges(mesh))
    if(is_border(h, mesh)) ++r.boundary_edges;
  if(r.boundary_edges != 0)
  {
    r.reason = "boundary edges";
    return r;
  }
  for(auto v : vertices(mesh))
    if(halfedge(v, mesh) == boost::graph_traits<Mesh>::null_halfedge())
    {
      r.reason = "isolated vertex";
      return r;
    }
  auto component = get(CGAL::dynamic_face_property_t<std::size_t>(), mesh);
  r.components = PMP::connected_components(mesh, component);
  if(r.components != 1)
  {
    r.reason = std::to_string(r.components) + " connected components";
    return r;
  }
  r.euler = static_cast<long>(num_vertices(mesh)) - static_cast<long>(num_edges(mesh)) + static_cast<long>(num_faces(mesh));
  r.area = PMP::area(mesh);
  r.volume = PMP::volume(mesh);
  if(r.volume < 0)
  {
    for(auto& t : triangles) std::swap(t[1], t[2]);
    r.volume = -r.volume;
  }
  soup.triangles = triangles;
  if(r.euler != 2)
  {
    r.reason = "Euler characteristic " + std::to_string(r.euler) + " (genus " + std::to_string((2 - r.euler) / 2) + ")";
    return r;
  }
  r.valid = true;
  return r;
}

// ------------------------------------------------------------------ meshing
// Vertex and cell bases with time stamps. Surface_mesher keeps std::set<Vertex_handle> and
// std::set<Facet> containers; without time stamps, handles compare by memory address and the
// refinement order (hence the mesh) would depend on the state of the heap. With them, handles
// compare by creation order and the mesh depends only on the input.
template <class GT, class Vb = CGAL::Surface_mesh_vertex_base_3<GT>>
class Stamped_vertex_base : public Vb
{
public:
  typedef CGAL::Tag_true Has_timestamp;
  template <class TDS2>
  struct Rebind_TDS
  {
    typedef typename Vb::template Rebind_TDS<TDS2>::Other Vb2;
    typedef Stamped_vertex_base<GT, Vb2> Other;
  };
  using Vb::Vb;
  std::size_t time_stamp() const { return m_time_stamp; }
  void set_time_stamp(const std::size_t& ts) { m_time_stamp = ts; }

private:
  std::size_t m_time_stamp = std::size_t(-1);
};

template <class GT, class Cb>
class Stamped_cell_base : public Cb
{
public:
  typedef CGAL::Tag_true Has_timestamp;
  template <class TDS2>
  struct Rebind_TDS
  {
    typedef typename Cb::template Rebind_TDS<TDS2>::Other Cb2;
    typedef Stamped_cell_base<GT, Cb2> Other;
  };
  using Cb::Cb;
  std::size_t time_stamp() const { return m_time_stamp; }
  void set_time_stamp(const std::size_t& ts) { m_time_stamp = ts; }

private:
  std::size_t m_time_stamp = std::size_t(-1);
};

// The triangulation of CGAL::Surface_mesh_default_triangulation_3, with time stamps.
struct Mesher_triangulation
{
  typedef CGAL::Robust_circumcenter_traits_3<CGAL::Exact_predicates_inexact_constructions_kernel> GT;
  typedef Stamped_vertex_base<GT> Vb;
  typedef Stamped_cell_base<GT, CGAL::Delaunay_triangulation_cell_base_with_circumcenter_3<GT, CGAL::Surface_mesh_cell_base_3<GT>>> Cb;
  typedef CGAL::Triangulation_data_structure_3<Vb, Cb> Tds;
  typedef CGAL::Delaunay_triangulation_3<GT, Tds> type;
};

// Meshes the posed shape with CGAL's Surface_mesher.
inline Soup mesh_shape(const Posed_shape& shape, double radius_bound)
{
  typedef Mesher_triangulation::type Tr;
  typedef CGAL::Surface_mesh_complex_2_in_triangulation_3<Tr> C2t3;
  typedef Tr::Geom_traits GT;
  typedef GT::Point_3 Point;
  struct Function
  {
    const Posed_shape* shape;
    GT::FT operator()(const Point& p) const { return shape->value(Vec3(p.x(), p.y(), p.z())); }
  };
  typedef CGAL::Implicit_surface_3<GT, Function> Surface;
  typedef CGAL::Surface_mesh_traits_generator_3<Surface>::type Traits;
  typedef CGAL::Surface_mesh_default_criteria_3<Tr> Criteria;
  typedef CGAL::Surface_mesher_generator<C2t3, Traits, Criteria, CGAL::Manifold_tag>::type Mesher;

  double R = 0;
  for(const Posed_primitive& p : shape.prims)
    R = (std::max)(R, (p.ellipsoid ? p.a : p.centre).norm() + (p.ellipsoid ? p.bound : p.bound));
  R = 1.1 * R + 2 * shape.k;

  Tr tr;
  C2t3 c2t3(tr);
  // Initial points: surface points on rays from the axis of every primitive, and the limb tips.
  // Points closer than half the radius bound to an earlier one are skipped (near-duplicates make
  // tiny Delaunay balls whose surface centre cannot be told apart from a vertex).
  std::vector<Vec3> seeds;
  auto add_seed = [&](const Vec3& s) {
    for(const Vec3& q : seeds)
      if((q - s).norm() < 0.5 * radius_bound) return;
    seeds.push_back(s);
  };
  for(const Posed_primitive& p : shape.prims)
  {
    Vec3 o = Vec3::Zero(), ax = Vec3::Zero();
    double r;
    if(p.ellipsoid)
    {
      o = p.a;
      ax = Vec3(p.R(0, 0), p.R(1, 0), p.R(2, 0));
      r = p.rmin;
    }
    else
    {
      o = p.centre;
      ax = (p.b - p.a).norm() > 0 ? normalized(p.b - p.a) : Vec3(0, 0, 1);
      r = p.rmin;
    }
    const Vec3 u = any_orthogonal(ax), v = ax.cross(u);
    const Vec3 dirs[6] = {u, -u, v, -v, ax, -ax};
    for(const Vec3& d : dirs)
    {
      Vec3 s = Vec3::Zero();
      if(shape.ray_crossing(o, d, 0.25 * r, 2 * R, s)) add_seed(s);
    }
  }
  for(std::size_t i = 0; i < shape.tip_origin.size(); ++i)
  {
    Vec3 s = Vec3::Zero();
    if(shape.ray_crossing(shape.tip_origin[i], shape.tip_dir[i], 0.25 * shape.tip_radius[i], 2 * R, s)) add_seed(s);
  }
  for(const Vec3& s : seeds) tr.insert(Point(s.x(), s.y(), s.z()));

  Surface surface(Function{&shape}, GT::Sphere_3(Point(0, 0, 0), R * R), 1e-5);
  Criteria criteria(30.0, radius_bound, 0.25 * radius_bound);
  Mesher mesher(c2t3, surface, Traits(), criteria);
  mesher.refine_mesh();

  // Read the facets out in the order of the triangulation.
  Soup soup;
  std::map<Tr::Vertex_handle, std::size_t> index;
  for(auto fit = tr.finite_facets_begin(); fit != tr.finite_facets_end(); ++fit)
  {
    if(!fit->first->is_facet_on_surface(fit->second)) continue;
    std::array<std::size_t, 3> t;
    for(int j = 0; j < 3; ++j)
    {
      const Tr::Vertex_handle vh = fit->first->vertex(Tr::vertex_triple_index(fit->second, j));
      auto it = index.find(vh);
      if(it == index.end())
      {
        it = index.emplace(vh, soup.points.size()).first;
        const Point& p = vh->point();
        soup.points.push_back({{p.x(), p.y(), p.z()}});
      }
      t[j] = it->second;
    }
    soup.triangles.push_back(t);
  }
  return soup;
}


} // namespace synthetic
} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_DATASETS_INTERNAL_SYNTHETIC_MESHING_H
