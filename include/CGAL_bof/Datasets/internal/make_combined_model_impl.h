// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_DATASETS_INTERNAL_MAKE_COMBINED_MODEL_IMPL_H
#define CGAL_BOF_DATASETS_INTERNAL_MAKE_COMBINED_MODEL_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Datasets/make_combined_model.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Datasets/make_combined_model.h>

#include <algorithm>
#include <limits>
#include <queue>
#include <sstream>

namespace CGAL_bof {

CGAL_BOF_INLINE std::string Combined_model_report::summary() const
{
  std::ostringstream s;
  s << "combined: " << vertices() << " vertices (" << vertices_from_a << " from a, " << vertices_from_b
    << " from b, " << bridge_vertices << " in the bridge), " << faces() << " faces, area " << combined_area
    << " (a " << area_a << " + b " << area_b << " - holes " << hole_area_a + hole_area_b << " + bridge "
    << bridge_area << "), bridge of " << bridge_rings << " rings between rims of " << rim_a_vertices << " and "
    << rim_b_vertices << " vertices (" << (angular_parametrization ? "angle" : "arc length") << "), gap " << gap << ", Euler characteristic " << euler_characteristic;
  if(b_reversed) s << ", b reversed";
  return s.str();
}

namespace internal {
namespace combined {

CGAL_BOF_INLINE double signed_volume(const Mesh_arrays& m)
{
  double v = 0;
  for(const auto& t : m.triangles)
  {
    const Vec &a = m.points[std::size_t(t[0])], &b = m.points[std::size_t(t[1])], &c = m.points[std::size_t(t[2])];
    v += partial::dot3(a, cross(b, c));
  }
  return v / 6.0;
}

CGAL_BOF_INLINE void check_part(const partial::Surface& s, const std::string& name)
{
  partial::check_input(s, name);
  for(const auto& e : s.topology.edges())
    if(e.faces[1] == Mesh_topology::no_face)
      throw Invalid_input(name, "the mesh is not closed (it has boundary edges); a combined model joins closed meshes");
  if(s.topology.number_of_non_manifold_edges() != 0) throw Invalid_input(name, "the mesh has non-manifold edges");
}

CGAL_BOF_INLINE std::vector<int> single_boundary_loop(const partial::Surface& s, const std::vector<char>& keep)
{
  for(std::size_t f = 0; f < s.number_of_faces(); ++f)
  {
    if(!keep[f]) continue;
    for(int k = 0; k < 3; ++k)
    {
      const int g = s.other_face(s.topology.face_edges(f)[std::size_t(k)], int(f));
      if(g == Mesh_topology::no_face || !keep[std::size_t(g)])
        return partial::boundary_loop_from(s, keep, s.mesh.triangles[f][std::size_t((k + 1) % 3)]);
    }
  }
  return {};
}

CGAL_BOF_INLINE std::vector<int> sweep_order(const partial::Surface& s, std::size_t center, const Vec& dir)
{
  const std::size_t nf = s.number_of_faces();
  typedef std::pair<double, int> Item;
  std::priority_queue<Item> queue; // largest key first; ties: largest index (deterministic)
  std::vector<char> queued(nf, 0);
  std::vector<int> order;
  order.reserve(nf);
  for(int i = s.vf_start[center]; i < s.vf_start[center + 1]; ++i)
  {
    const int f = s.vf[std::size_t(i)];
    queued[std::size_t(f)] = 1;
    queue.push({partial::dot3(s.centroid[std::size_t(f)], dir), f});
  }
  while(!queue.empty())
  {
    const int f = queue.top().second;
    queue.pop();
    order.push_back(f);
    for(int e : s.topology.face_edges(std::size_t(f)))
    {
      const int g = s.other_face(e, f);
      if(g == Mesh_topology::no_face || queued[std::size_t(g)]) continue;
      queued[std::size_t(g)] = 1;
      queue.push({partial::dot3(s.centroid[std::size_t(g)], dir), g});
    }
  }
  return order;
}

CGAL_BOF_INLINE Hole cut_hole(const partial::Surface& s, std::size_t center, const Vec& dir, double target, const std::string& name)
{
  long euler_input = 0;
  partial::count_boundary_loops(s, std::vector<char>(s.number_of_faces(), 1), &euler_input);
  const std::vector<int> order = sweep_order(s, center, dir);
  std::size_t k = 0;
  double acc = 0;
  while(k < order.size() && acc < target) acc += s.face_area[std::size_t(order[k++])];
  for(int tries = 0; tries < 64 && k < order.size(); ++tries, ++k)
  {
    partial::Selection sel = partial::evaluate_prefix(s, order, k);
    long euler = 0;
    const std::size_t loops = partial::count_boundary_loops(s, sel.keep, &euler);
    if(loops != 1 || euler != euler_input - 1) continue;
    Hole h;
    h.rim = single_boundary_loop(s, sel.keep);
    if(h.rim.size() < 3) continue;
    h.keep = std::move(sel.keep);
    h.area = sel.removed_area;
    return h;
  }
  throw Invalid_input(name, "could not cut a disk-shaped hole of area " + std::to_string(target) +
                                " around vertex " + std::to_string(center));
}

CGAL_BOF_INLINE Vec Rim::at(double t) const
{
  const std::vector<Vec>& x = points;
  const std::size_t n = points.size();
  if(t < param[0]) t += 1;
  const std::size_t i = std::size_t(std::upper_bound(param.begin(), param.end(), t) - param.begin()) - 1;
  const double t0 = param[i], t1 = i + 1 < n ? param[i + 1] : param[0] + 1;
  const double s = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
  return add(x[i], mul(s, sub(x[(i + 1) % n], x[i])));
}

CGAL_BOF_INLINE Vec polyline_centroid(const std::vector<Vec>& pts, double& length)
{
  const std::size_t n = pts.size();
  length = 0;
  Vec c = {{0, 0, 0}};
  for(std::size_t i = 0; i < n; ++i)
  {
    const Vec& a = pts[i];
    const Vec& b = pts[(i + 1) % n];
    const double l = partial::dist3(a, b);
    c = add(c, mul(0.5 * l, add(a, b)));
    length += l;
  }
  return length > 0 ? mul(1.0 / length, c) : pts[0];
}

CGAL_BOF_INLINE int angular_winding(const std::vector<Vec>& pts, const Vec& u, const Vec& w, std::vector<double>& angle)
{
  const double pi = 3.14159265358979323846;
  double length = 0;
  const Vec c = polyline_centroid(pts, length);
  const Vec v = cross(u, w);
  const std::size_t n = pts.size();
  angle.resize(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    const Vec d = sub(pts[i], c);
    angle[i] = std::atan2(partial::dot3(d, v), partial::dot3(d, w));
  }
  double total = 0, smallest = std::numeric_limits<double>::infinity(), largest = -smallest;
  for(std::size_t i = 0; i < n; ++i)
  {
    double delta = angle[(i + 1) % n] - angle[i];
    while(delta > pi) delta -= 2 * pi;
    while(delta <= -pi) delta += 2 * pi;
    total += delta;
    smallest = std::min(smallest, delta);
    largest = std::max(largest, delta);
  }
  if(std::abs(total - 2 * pi) < 1e-6 && smallest > -max_backward_step) return 1;
  if(std::abs(total + 2 * pi) < 1e-6 && largest < max_backward_step) return -1;
  return 0;
}

CGAL_BOF_INLINE Rim make_rim(std::vector<Vec> pts, const Vec& u, const Vec& w, int sign)
{
  const double pi = 3.14159265358979323846;
  Rim r;
  const std::size_t n = pts.size();
  r.centroid = polyline_centroid(pts, r.perimeter);
  std::vector<double> param(n, 0.0);
  if(sign != 0)
  {
    std::vector<double> angle;
    angular_winding(pts, u, w, angle);
    for(std::size_t i = 0; i < n; ++i)
    {
      double a = double(sign) * angle[i];
      if(a < 0) a += 2 * pi;
      param[i] = std::min(a / (2 * pi), std::nextafter(1.0, 0.0));
    }
    r.start = std::size_t(std::min_element(param.begin(), param.end()) - param.begin());
    // small backward steps: the parameter is the running maximum of the unwrapped angle
    std::rotate(param.begin(), param.begin() + std::ptrdiff_t(r.start), param.end());
    for(std::size_t i = 1; i < n; ++i)
    {
      if(param[i] < param[i - 1] && param[i - 1] - param[i] < 0.5) param[i] = param[i - 1];
    }
    std::rotate(param.begin(), param.begin() + std::ptrdiff_t(n - r.start), param.end());
  }
  else
  {
    double best = -std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i < n; ++i)
    {
      const double x = partial::dot3(sub(pts[i], r.centroid), w);
      if(x > best)
      {
        best = x;
        r.start = i;
      }
    }
  }
  std::rotate(pts.begin(), pts.begin() + std::ptrdiff_t(r.start), pts.end());
  std::rotate(param.begin(), param.begin() + std::ptrdiff_t(r.start), param.end());
  if(sign == 0)
  {
    double s = 0;
    for(std::size_t i = 1; i < n; ++i)
    {
      s += partial::dist3(pts[i - 1], pts[i]);
      param[i] = r.perimeter > 0 ? s / r.perimeter : double(i) / double(n);
    }
  }
  r.points = std::move(pts);
  r.param = std::move(param);
  return r;
}

CGAL_BOF_INLINE void zip_rings(const std::vector<int>& p, const std::vector<double>& sp, const std::vector<int>& q,
                      const std::vector<double>& sq, std::vector<std::array<int, 3>>& out)
{
  const std::size_t np = p.size(), nq = q.size();
  std::size_t i = 0, k = 0;
  while(i < np || k < nq)
  {
    const double next_p = i + 1 < np ? sp[i + 1] : sp[0] + 1, next_q = k + 1 < nq ? sq[k + 1] : sq[0] + 1;
    const bool advance_p = k == nq || (i < np && next_p <= next_q);
    if(advance_p)
    {
      out.push_back({{p[i % np], p[(i + 1) % np], q[k % nq]}});
      ++i;
    }
    else
    {
      out.push_back({{p[i % np], q[(k + 1) % nq], q[k % nq]}});
      ++k;
    }
  }
}

CGAL_BOF_INLINE Vec check_combination_parameters(const Vec& axis0, double length, double hole_fraction, double neck)
{
  const double axis_norm = std::sqrt(partial::dot3(axis0, axis0));
  if(!(axis_norm > 0) || !std::isfinite(axis_norm))
    throw Invalid_input("parameters", "combination_axis must be a non-zero finite vector");
  if(!(length > 0 && length <= 10)) throw Invalid_input("parameters", "bridge_length must be in (0, 10]");
  if(!(hole_fraction > 0 && hole_fraction <= 0.2)) throw Invalid_input("parameters", "bridge_hole_area must be in (0, 0.2]");
  if(!(neck > 0 && neck <= 4)) throw Invalid_input("parameters", "bridge_neck must be in (0, 4]");
  return mul(1.0 / axis_norm, axis0);
}

CGAL_BOF_INLINE void combine_parts(Mesh_arrays arrays_a, Mesh_arrays arrays_b, const Vec& u, double length,
                                   double hole_fraction, double neck, Combined_model_report& report,
                                   std::vector<Vec>& points, std::vector<std::array<int, 3>>& triangles)
{
  if(arrays_a.triangles.empty()) throw Invalid_input("mesh a", "the mesh has no faces");
  if(arrays_b.triangles.empty()) throw Invalid_input("mesh b", "the mesh has no faces");
  // 1. orientation
  const double vol_a = signed_volume(arrays_a), vol_b = signed_volume(arrays_b);
  if((vol_a < 0) != (vol_b < 0))
  {
    for(auto& t : arrays_b.triangles) std::swap(t[1], t[2]);
    report.b_reversed = true;
  }
  const partial::Surface sa(std::move(arrays_a));
  const partial::Surface sb(std::move(arrays_b));
  check_part(sa, "mesh a");
  check_part(sb, "mesh b");
  report.area_a = sa.area;
  report.area_b = sb.area;
  const double ell = std::sqrt((sa.area + sb.area) / 2);

  // 2. placement
  auto extreme = [&](const partial::Surface& s, double sign) {
    std::size_t best = 0;
    double value = -std::numeric_limits<double>::infinity();
    std::vector<char> used(s.mesh.number_of_vertices(), 0);
    for(const auto& t : s.mesh.triangles)
      for(int v : t) used[std::size_t(v)] = 1;
    for(std::size_t v = 0; v < s.mesh.number_of_vertices(); ++v)
    {
      const double x = sign * partial::dot3(s.mesh.points[v], u);
      if(used[v] && x > value)
      {
        value = x;
        best = v;
      }
    }
    return best;
  };
  report.center_a = extreme(sa, 1.0);
  report.center_b = extreme(sb, -1.0);
  report.gap = length * ell;
  const Vec t = add(sub(sa.mesh.points[report.center_a], sb.mesh.points[report.center_b]), mul(report.gap, u));
  report.translation = t;

  // 3. holes
  Hole ha = cut_hole(sa, report.center_a, u, hole_fraction * sa.area, "mesh a");
  Hole hb = cut_hole(sb, report.center_b, mul(-1.0, u), hole_fraction * sb.area, "mesh b");
  report.hole_area_a = ha.area;
  report.hole_area_b = hb.area;

  // output rows: kept vertices of a, then of b, then the bridge
  auto append_part = [&](const partial::Surface& s, const Hole& h, const Vec& shift, std::size_t& nv, std::size_t& nf) {
    const int offset = int(points.size());
    std::vector<int> row(s.mesh.number_of_vertices(), -1);
    for(std::size_t f = 0; f < s.number_of_faces(); ++f)
      if(h.keep[f])
        for(int v : s.mesh.triangles[f]) row[std::size_t(v)] = 0;
    for(std::size_t v = 0; v < row.size(); ++v)
      if(row[v] == 0)
      {
        row[v] = int(points.size());
        points.push_back(add(s.mesh.points[v], shift));
      }
    for(std::size_t f = 0; f < s.number_of_faces(); ++f)
      if(h.keep[f])
      {
        const auto& tr = s.mesh.triangles[f];
        triangles.push_back({{row[std::size_t(tr[0])], row[std::size_t(tr[1])], row[std::size_t(tr[2])]}});
        ++nf;
      }
    nv = points.size() - std::size_t(offset);
    return row;
  };
  const std::vector<int> row_a = append_part(sa, ha, Vec{{0, 0, 0}}, report.vertices_from_a, report.faces_from_a);
  const std::vector<int> row_b = append_part(sb, hb, t, report.vertices_from_b, report.faces_from_b);

  // 4. bridge. Rim a in its boundary direction, rim b reversed: both then turn the same way
  // around u (for parts oriented alike), and the strips use the rim edges in the direction of the
  // boundary, as the faces that close the holes must.
  Vec w = std::abs(u[0]) <= std::abs(u[1]) && std::abs(u[0]) <= std::abs(u[2]) ? Vec{{1, 0, 0}}
          : (std::abs(u[1]) <= std::abs(u[2]) ? Vec{{0, 1, 0}} : Vec{{0, 0, 1}});
  w = cross(u, w);
  w = mul(1.0 / std::sqrt(partial::dot3(w, w)), w);
  std::vector<int> loop_a = ha.rim, loop_b(hb.rim.rbegin(), hb.rim.rend());
  std::vector<Vec> pts_a, pts_b;
  for(int v : loop_a) pts_a.push_back(sa.mesh.points[std::size_t(v)]);
  for(int v : loop_b) pts_b.push_back(add(sb.mesh.points[std::size_t(v)], t));
  // angular parameters when both rims turn once, monotonically and alike, around u
  std::vector<double> angles;
  const int winding_a = angular_winding(pts_a, u, w, angles), winding_b = angular_winding(pts_b, u, w, angles);
  const int sign = winding_a == winding_b ? winding_a : 0;
  report.angular_parametrization = sign != 0;
  // the same rotation as make_rim applies, on the indices
  auto rotate_like = [&](std::vector<int>& idx, const std::vector<Vec>& pts) {
    const Rim r = make_rim(pts, u, w, sign);
    std::rotate(idx.begin(), idx.begin() + std::ptrdiff_t(r.start), idx.end());
    return r;
  };
  const Rim rim_a = rotate_like(loop_a, pts_a);
  const Rim rim_b = rotate_like(loop_b, pts_b);
  report.rim_a_vertices = loop_a.size();
  report.rim_b_vertices = loop_b.size();
  for(int& v : loop_a) v = row_a[std::size_t(v)];
  for(int& v : loop_b) v = row_b[std::size_t(v)];

  // the parameters of the interior rings: those of both rims (a ring vertex above every rim vertex)
  std::vector<double> ring_param(rim_a.param);
  ring_param.insert(ring_param.end(), rim_b.param.begin(), rim_b.param.end());
  std::sort(ring_param.begin(), ring_param.end());
  {
    std::vector<double> merged;
    for(double x : ring_param)
      if(merged.empty() || x - merged.back() > 1e-9) merged.push_back(x);
    ring_param.swap(merged);
  }
  const std::size_t N = ring_param.size();
  const double h = 0.5 * (rim_a.perimeter / double(loop_a.size()) + rim_b.perimeter / double(loop_b.size()));
  const double span = partial::dist3(rim_a.centroid, rim_b.centroid);
  const double rings = h > 0 ? std::round(span / h) - 1 : 1;
  const std::size_t m = std::size_t(std::min(200.0, std::max(1.0, rings)));
  report.bridge_rings = m;
  const double pi = 3.14159265358979323846;
  std::vector<std::vector<int>> ring(m);
  const std::size_t first_bridge_vertex = points.size();
  for(std::size_t j = 0; j < m; ++j)
  {
    const double tau = double(j + 1) / double(m + 1), r = 1 - (1 - neck) * std::sin(pi * tau);
    const Vec c = add(mul(1 - tau, rim_a.centroid), mul(tau, rim_b.centroid));
    for(std::size_t k = 0; k < N; ++k)
    {
      const Vec da = sub(rim_a.at(ring_param[k]), rim_a.centroid), db = sub(rim_b.at(ring_param[k]), rim_b.centroid);
      ring[j].push_back(int(points.size()));
      points.push_back(add(c, mul(r, add(mul(1 - tau, da), mul(tau, db)))));
    }
  }
  report.bridge_vertices = points.size() - first_bridge_vertex;
  const std::size_t first_bridge_face = triangles.size();
  // rim a -> ring 0 -> ... -> ring m-1 -> rim b; each strip's lower ring is traversed forwards.
  // Ring j's edges are used backwards by the strip below it and forwards by the strip above: the
  // strip above must see it as the lower ring, so the orientation is consistent along the tube.
  zip_rings(loop_a, rim_a.param, ring[0], ring_param, triangles);
  for(std::size_t j = 0; j + 1 < m; ++j) zip_rings(ring[j], ring_param, ring[j + 1], ring_param, triangles);
  zip_rings(ring[m - 1], ring_param, loop_b, rim_b.param, triangles);
  report.bridge_faces = triangles.size() - first_bridge_face;
  for(std::size_t f = first_bridge_face; f < triangles.size(); ++f)
  {
    const auto& tr = triangles[f];
    report.bridge_area += triangle_area(points[std::size_t(tr[0])], points[std::size_t(tr[1])], points[std::size_t(tr[2])]);
  }
  report.combined_area = sa.area - ha.area + sb.area - hb.area + report.bridge_area;

  // check the soup (closed, manifold, connected) before building the mesh
  {
    internal::Mesh_arrays soup;
    soup.points = points;
    soup.triangles = triangles;
    const partial::Surface s(std::move(soup));
    for(const auto& e : s.topology.edges())
      if(e.faces[1] == internal::Mesh_topology::no_face || s.topology.number_of_non_manifold_edges() != 0)
        throw Invalid_input("mesh", "the combined model is not closed (internal error of the bridge construction)");
    partial::check_input(s, "combined mesh");
    partial::count_boundary_loops(s, std::vector<char>(s.number_of_faces(), 1), &report.euler_characteristic);
  }
}

} // namespace combined
} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_DATASETS_INTERNAL_MAKE_COMBINED_MODEL_IMPL_H
