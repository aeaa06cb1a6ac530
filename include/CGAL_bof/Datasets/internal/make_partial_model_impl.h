// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_DATASETS_INTERNAL_MAKE_PARTIAL_MODEL_IMPL_H
#define CGAL_BOF_DATASETS_INTERNAL_MAKE_PARTIAL_MODEL_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Datasets/make_partial_model.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Datasets/make_partial_model.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <sstream>

namespace CGAL_bof {

CGAL_BOF_INLINE const char* partial_mode_name(Partial_mode mode)
{
  switch(mode)
  {
    case Partial_mode::BALL: return "ball";
    case Partial_mode::PLANE: return "plane";
    default: return "grow";
  }
}

CGAL_BOF_INLINE Partial_mode partial_mode_from_name(const std::string& name)
{
  if(name == "ball") return Partial_mode::BALL;
  if(name == "plane") return Partial_mode::PLANE;
  if(name == "grow") return Partial_mode::GROW;
  throw Invalid_input("parameters", "unknown partial mode '" + name + "' (expected ball, plane or grow)");
}

CGAL_BOF_INLINE std::string Partial_model_report::summary() const
{
  std::ostringstream s;
  s << partial_mode_name(mode);
  if(mode == Partial_mode::BALL) s << (distance == Ball_distance::GEODESIC ? " (geodesic)" : " (diffusion)");
  s << ": removed " << removed_fraction << " of the area (requested " << requested_fraction << "), " << vertices
    << " vertices, " << faces << " faces, " << boundary_loops << " boundary loop" << (boundary_loops == 1 ? "" : "s")
    << ", seed " << seed << ", attempt " << attempts;
  if(faces_removed_by_cleaning != 0)
    s << "; cleaning removed " << faces_removed_by_cleaning << " faces (" << components_dropped << " pieces, "
      << pinched_vertices_fixed << " pinched vertices, " << ears_removed << " ears)";
  return s.str();
}

namespace internal {
namespace partial {

CGAL_BOF_INLINE Surface::Surface(Mesh_arrays m) : mesh(std::move(m)), topology(mesh)
{
  const std::size_t nf = mesh.triangles.size(), n = mesh.number_of_vertices();
  face_area.resize(nf);
  centroid.resize(nf);
  vf_start.assign(n + 1, 0);
  for(std::size_t f = 0; f < nf; ++f)
  {
    const auto& t = mesh.triangles[f];
    const auto &a = mesh.points[std::size_t(t[0])], &b = mesh.points[std::size_t(t[1])], &c = mesh.points[std::size_t(t[2])];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2], z = u[0] * v[1] - u[1] * v[0];
    face_area[f] = 0.5 * std::sqrt(x * x + y * y + z * z);
    area += face_area[f];
    for(int k = 0; k < 3; ++k)
    {
      centroid[f][std::size_t(k)] = (a[std::size_t(k)] + b[std::size_t(k)] + c[std::size_t(k)]) / 3.0;
      ++vf_start[std::size_t(t[k]) + 1];
    }
  }
  for(std::size_t v = 0; v < n; ++v) vf_start[v + 1] += vf_start[v];
  vf.assign(std::size_t(vf_start[n]), 0);
  std::vector<int> fill(vf_start.begin(), vf_start.end() - 1);
  for(std::size_t f = 0; f < nf; ++f)
    for(int k = 0; k < 3; ++k) vf[std::size_t(fill[std::size_t(mesh.triangles[f][k])]++)] = int(f);
}

CGAL_BOF_INLINE std::size_t fans_around(const Surface& s, std::size_t v, const std::vector<char>& keep, std::vector<int>& local,
                               std::vector<int>& fan)
{
  local.clear();
  for(int i = s.vf_start[v]; i < s.vf_start[v + 1]; ++i)
    if(keep[std::size_t(s.vf[std::size_t(i)])]) local.push_back(s.vf[std::size_t(i)]);
  const std::size_t m = local.size();
  fan.resize(m);
  std::iota(fan.begin(), fan.end(), 0);
  auto root = [&fan](int i) {
    while(fan[std::size_t(i)] != i) i = fan[std::size_t(i)] = fan[std::size_t(fan[std::size_t(i)])];
    return i;
  };
  for(std::size_t i = 0; i < m; ++i)
  {
    const int f = local[i];
    const auto& t = s.mesh.triangles[std::size_t(f)];
    const int c = t[0] == int(v) ? 0 : (t[1] == int(v) ? 1 : 2);
    for(int k : {c, (c + 2) % 3}) // the two edges of f at v
    {
      const int g = s.other_face(s.topology.face_edges(std::size_t(f))[std::size_t(k)], f);
      if(g == Mesh_topology::no_face || !keep[std::size_t(g)]) continue;
      for(std::size_t j = 0; j < m; ++j)
        if(local[j] == g)
        {
          const int a = root(int(i)), b = root(int(j));
          if(a != b) fan[std::size_t(std::max(a, b))] = std::min(a, b);
        }
    }
  }
  std::size_t count = 0;
  for(std::size_t i = 0; i < m; ++i)
  {
    fan[i] = root(int(i));
    if(fan[i] == int(i)) ++count;
  }
  return count;
}

CGAL_BOF_INLINE void clean_selection(const Surface& s, std::vector<char>& keep, Cleaning_counts& counts)
{
  const std::size_t nf = s.number_of_faces(), n = s.mesh.number_of_vertices();
  std::vector<int> comp(nf), stack, local, fan;
  std::vector<double> comp_area;
  for(;;)
  {
    bool changed = false;
    // 1. largest edge-connected component of kept faces
    std::fill(comp.begin(), comp.end(), -1);
    comp_area.clear();
    for(std::size_t f0 = 0; f0 < nf; ++f0)
    {
      if(!keep[f0] || comp[f0] >= 0) continue;
      const int label = int(comp_area.size());
      comp_area.push_back(0);
      comp[f0] = label;
      stack.assign(1, int(f0));
      while(!stack.empty())
      {
        const int f = stack.back();
        stack.pop_back();
        comp_area.back() += s.face_area[std::size_t(f)];
        for(int e : s.topology.face_edges(std::size_t(f)))
        {
          const int g = s.other_face(e, f);
          if(g != Mesh_topology::no_face && keep[std::size_t(g)] && comp[std::size_t(g)] < 0)
          {
            comp[std::size_t(g)] = label;
            stack.push_back(g);
          }
        }
      }
    }
    if(comp_area.size() > 1)
    {
      const int best = int(std::max_element(comp_area.begin(), comp_area.end()) - comp_area.begin());
      for(std::size_t f = 0; f < nf; ++f)
        if(keep[f] && comp[f] != best)
        {
          keep[f] = 0;
          ++counts.faces;
        }
      counts.components_dropped += comp_area.size() - 1;
      changed = true;
    }
    // 2. pinched vertices keep their largest fan
    for(std::size_t v = 0; v < n; ++v)
    {
      bool any_kept = false, any_removed = false;
      for(int i = s.vf_start[v]; i < s.vf_start[v + 1]; ++i)
        (keep[std::size_t(s.vf[std::size_t(i)])] ? any_kept : any_removed) = true;
      if(!any_kept || !any_removed) continue;
      if(fans_around(s, v, keep, local, fan) < 2) continue;
      std::vector<double> fan_area(local.size(), 0.0);
      for(std::size_t i = 0; i < local.size(); ++i) fan_area[std::size_t(fan[i])] += s.face_area[std::size_t(local[i])];
      const int best = int(std::max_element(fan_area.begin(), fan_area.end()) - fan_area.begin()); // first = lowest root on ties
      for(std::size_t i = 0; i < local.size(); ++i)
        if(fan[i] != best)
        {
          keep[std::size_t(local[i])] = 0;
          ++counts.faces;
        }
      ++counts.pinched_vertices;
      changed = true;
    }
    // 3. ears: kept faces with at least two edges on the rim of the removed part
    auto rim_edges = [&](int f) {
      int r = 0;
      for(int e : s.topology.face_edges(std::size_t(f)))
      {
        const int g = s.other_face(e, f);
        if(g != Mesh_topology::no_face && !keep[std::size_t(g)]) ++r;
      }
      return r;
    };
    stack.clear();
    for(std::size_t f = 0; f < nf; ++f)
      if(keep[f]) stack.push_back(int(f));
    while(!stack.empty())
    {
      const int f = stack.back();
      stack.pop_back();
      if(!keep[std::size_t(f)] || rim_edges(f) < 2) continue;
      keep[std::size_t(f)] = 0;
      ++counts.ears;
      ++counts.faces;
      changed = true;
      for(int e : s.topology.face_edges(std::size_t(f)))
      {
        const int g = s.other_face(e, f);
        if(g != Mesh_topology::no_face && keep[std::size_t(g)]) stack.push_back(g);
      }
    }
    if(!changed) break;
  }
}

CGAL_BOF_INLINE std::size_t count_boundary_loops(const Surface& s, const std::vector<char>& keep, long* euler)
{
  const std::size_t n = s.mesh.number_of_vertices();
  std::vector<int> next(n, -1);
  std::vector<char> used(n, 0);
  long V = 0, E = 0, F = 0;
  for(std::size_t f = 0; f < s.number_of_faces(); ++f)
  {
    if(!keep[f]) continue;
    ++F;
    const auto& t = s.mesh.triangles[f];
    for(int k = 0; k < 3; ++k)
    {
      used[std::size_t(t[k])] = 1;
      const int g = s.other_face(s.topology.face_edges(f)[std::size_t(k)], int(f));
      const bool border = g == Mesh_topology::no_face || !keep[std::size_t(g)];
      if(border)
      {
        next[std::size_t(t[(k + 1) % 3])] = t[k]; // the border runs opposite to the kept face
        E += 2;                                  // counted twice below
      }
      else
        E += 1;
    }
  }
  for(char u : used) V += u;
  E /= 2;
  if(euler) *euler = V - E + F;
  std::size_t loops = 0;
  std::vector<char> seen(n, 0);
  for(std::size_t v = 0; v < n; ++v)
  {
    if(next[v] < 0 || seen[v]) continue;
    ++loops;
    for(int w = int(v); w >= 0 && !seen[std::size_t(w)]; w = next[std::size_t(w)]) seen[std::size_t(w)] = 1;
  }
  return loops;
}

CGAL_BOF_INLINE std::vector<int> boundary_loop_from(const Surface& s, const std::vector<char>& keep, int start)
{
  std::vector<int> next(s.mesh.number_of_vertices(), -1);
  for(std::size_t f = 0; f < s.number_of_faces(); ++f)
  {
    if(!keep[f]) continue;
    const auto& t = s.mesh.triangles[f];
    for(int k = 0; k < 3; ++k)
    {
      const int g = s.other_face(s.topology.face_edges(f)[std::size_t(k)], int(f));
      if(g == Mesh_topology::no_face || !keep[std::size_t(g)]) next[std::size_t(t[(k + 1) % 3])] = t[k];
    }
  }
  std::vector<int> loop;
  if(start < 0 || next[std::size_t(start)] < 0) return loop;
  int v = start;
  do
  {
    loop.push_back(v);
    v = next[std::size_t(v)];
  } while(v >= 0 && v != start && loop.size() <= s.mesh.number_of_vertices());
  if(v != start) loop.clear();
  return loop;
}

CGAL_BOF_INLINE void check_input(const Surface& s, const std::string& source)
{
  if(s.number_of_faces() == 0) throw Invalid_input(source, "the mesh has no faces");
  if(!(s.area > 0) || !std::isfinite(s.area)) throw Invalid_input(source, "the total area of the mesh is zero or not finite");
  std::vector<char> keep(s.number_of_faces(), 1);
  std::vector<int> local, fan;
  for(std::size_t v = 0; v < s.mesh.number_of_vertices(); ++v)
    if(s.vf_start[v + 1] > s.vf_start[v] && fans_around(s, v, keep, local, fan) > 1)
      throw Invalid_input(source, "vertex " + std::to_string(v) +
                                      " is non-manifold (several fans of faces); prepare the mesh with "
                                      "prepare_triangle_mesh(), which splits such vertices");
  // connectivity through edges
  std::vector<char> seen(s.number_of_faces(), 0);
  std::vector<int> stack = {0};
  seen[0] = 1;
  std::size_t reached = 0;
  while(!stack.empty())
  {
    const int f = stack.back();
    stack.pop_back();
    ++reached;
    for(int e : s.topology.face_edges(std::size_t(f)))
    {
      const int g = s.other_face(e, f);
      if(g != Mesh_topology::no_face && !seen[std::size_t(g)])
      {
        seen[std::size_t(g)] = 1;
        stack.push_back(g);
      }
    }
  }
  if(reached != s.number_of_faces())
    throw Invalid_input(source, "the mesh is not connected; prepare it with prepare_triangle_mesh(), which keeps the "
                                "largest component");
}

CGAL_BOF_INLINE void geodesic_distances(const Surface& s, std::size_t source, std::vector<double>& d)
{
  const std::size_t n = s.mesh.number_of_vertices();
  const auto& P = s.mesh.points;
  d.assign(n, std::numeric_limits<double>::infinity());
  typedef std::pair<double, int> Item;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  d[source] = 0;
  queue.push({0.0, int(source)});
  auto relax = [&](int w, double value) {
    if(value < d[std::size_t(w)] * (1 - 1e-12))
    {
      d[std::size_t(w)] = value;
      queue.push({value, w});
    }
  };
  // z from x, y (both reached) in the triangle (x, y, z)
  auto unfold = [&](int x, int y, int z) {
    const double dx = d[std::size_t(x)], dy = d[std::size_t(y)];
    const double c = dist3(P[std::size_t(x)], P[std::size_t(y)]);
    const double b = dist3(P[std::size_t(x)], P[std::size_t(z)]), a = dist3(P[std::size_t(y)], P[std::size_t(z)]);
    if(!(c > 0) || std::abs(dx - dy) > c) return;
    const double cx = (b * b - a * a + c * c) / (2 * c), cy = std::sqrt(std::max(b * b - cx * cx, 0.0));
    if(!(cy > 1e-12 * c)) return;
    const double sx = (dx * dx - dy * dy + c * c) / (2 * c), sy = -std::sqrt(std::max(dx * dx - sx * sx, 0.0));
    const double tau = -sy / (cy - sy), xs = sx + tau * (cx - sx);
    if(xs < 0 || xs > c) return; // the characteristic does not cross the edge (x, y)
    relax(z, std::sqrt((cx - sx) * (cx - sx) + (cy - sy) * (cy - sy)));
  };
  std::size_t pops = 0;
  const std::size_t max_pops = 64 * n + 64;
  while(!queue.empty() && pops < max_pops)
  {
    const Item top = queue.top();
    queue.pop();
    const int v = top.second;
    if(top.first > d[std::size_t(v)]) continue;
    ++pops;
    auto ring = s.topology.ring(std::size_t(v));
    for(const int* u = ring.first; u != ring.second; ++u)
      relax(*u, top.first + dist3(P[std::size_t(v)], P[std::size_t(*u)]));
    for(int i = s.vf_start[std::size_t(v)]; i < s.vf_start[std::size_t(v) + 1]; ++i)
    {
      const auto& t = s.mesh.triangles[std::size_t(s.vf[std::size_t(i)])];
      const int c = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
      const int a = t[(c + 1) % 3], b = t[(c + 2) % 3];
      if(std::isfinite(d[std::size_t(a)])) unfold(v, a, b);
      if(std::isfinite(d[std::size_t(b)])) unfold(v, b, a);
    }
  }
}

CGAL_BOF_INLINE std::vector<int> order_by(const std::vector<double>& key)
{
  std::vector<int> order(key.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return key[std::size_t(a)] != key[std::size_t(b)] ? key[std::size_t(a)] < key[std::size_t(b)] : a < b;
  });
  return order;
}

CGAL_BOF_INLINE std::vector<double> ball_keys(const Surface& s, std::size_t center, const std::vector<double>& d)
{
  std::vector<double> key(s.number_of_faces());
  for(std::size_t f = 0; f < key.size(); ++f)
  {
    const auto& t = s.mesh.triangles[f];
    key[f] = (d[std::size_t(t[0])] + d[std::size_t(t[1])] + d[std::size_t(t[2])]) / 3.0;
    if(!std::isfinite(key[f])) key[f] = std::numeric_limits<double>::max();
    if(t[0] == int(center) || t[1] == int(center) || t[2] == int(center)) key[f] = -1.0;
  }
  return key;
}

CGAL_BOF_INLINE std::vector<double> grow_keys(const Surface& s, std::size_t seed_face, Random& random)
{
  const int waves = 8;
  const double pi = 3.14159265358979323846;
  const double k = 2 * pi / (0.5 * std::sqrt(s.area));
  std::array<std::array<double, 3>, 8> omega;
  std::array<double, 8> phase;
  for(int i = 0; i < waves; ++i)
  {
    const double z = random.uniform(-1, 1), a = random.uniform(0, 2 * pi), r = std::sqrt(std::max(0.0, 1 - z * z));
    omega[std::size_t(i)] = {{k * r * std::cos(a), k * r * std::sin(a), k * z}};
    phase[std::size_t(i)] = random.uniform(0, 2 * pi);
  }
  auto field = [&](const std::array<double, 3>& x) {
    double v = 0;
    for(int i = 0; i < waves; ++i) v += std::sin(dot3(omega[std::size_t(i)], x) + phase[std::size_t(i)]);
    return v / std::sqrt(0.5 * waves);
  };
  const std::size_t nf = s.number_of_faces();
  std::vector<double> t(nf, std::numeric_limits<double>::infinity());
  typedef std::pair<double, int> Item;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  t[seed_face] = 0;
  queue.push({0.0, int(seed_face)});
  while(!queue.empty())
  {
    const Item top = queue.top();
    queue.pop();
    const int f = top.second;
    if(top.first > t[std::size_t(f)]) continue;
    for(int e : s.topology.face_edges(std::size_t(f)))
    {
      const int g = s.other_face(e, f);
      if(g == Mesh_topology::no_face) continue;
      const auto& ed = s.topology.edges()[std::size_t(e)];
      const auto &p = s.mesh.points[std::size_t(ed.v[0])], &q = s.mesh.points[std::size_t(ed.v[1])];
      const std::array<double, 3> mid = {{(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2}};
      const double value = top.first + dist3(s.centroid[std::size_t(f)], s.centroid[std::size_t(g)]) * std::exp(field(mid));
      if(value < t[std::size_t(g)])
      {
        t[std::size_t(g)] = value;
        queue.push({value, g});
      }
    }
  }
  for(double& x : t)
    if(!std::isfinite(x)) x = std::numeric_limits<double>::max();
  return t;
}

CGAL_BOF_INLINE Selection evaluate_prefix(const Surface& s, const std::vector<int>& order, std::size_t k)
{
  Selection sel;
  sel.prefix = k;
  sel.keep.assign(s.number_of_faces(), 1);
  for(std::size_t i = 0; i < k; ++i) sel.keep[std::size_t(order[i])] = 0;
  clean_selection(s, sel.keep, sel.counts);
  double kept = 0;
  for(std::size_t f = 0; f < s.number_of_faces(); ++f)
    if(sel.keep[f]) kept += s.face_area[f];
  sel.removed_area = std::max(0.0, s.area - kept);
  return sel;
}

CGAL_BOF_INLINE Selection select_area(const Surface& s, const std::vector<int>& order, double target, std::size_t& evaluations)
{
  std::size_t k0 = 0;
  double acc = 0;
  while(k0 < order.size() && acc < target) acc += s.face_area[std::size_t(order[k0++])];
  Selection best = evaluate_prefix(s, order, k0);
  evaluations = 1;
  std::size_t lo = 0, hi = k0; // g(0) = 0: nothing to clean on a connected manifold input
  while(hi - lo > 1)
  {
    const std::size_t mid = lo + (hi - lo) / 2;
    Selection m = evaluate_prefix(s, order, mid);
    ++evaluations;
    if(std::abs(m.removed_area - target) < std::abs(best.removed_area - target)) best = m;
    if(m.removed_area >= target)
      hi = mid;
    else
      lo = mid;
  }
  return best;
}

// The part of make_partial_model() that does not depend on the mesh type: the attempts (the
// candidate centre rows `centers` in turn for BALL, with the embedding `diffusion` of the
// diffusion distance or, if null, the geodesic distance; new planes or seed faces drawn from
// `report.seed` for PLANE and GROW), the bisection of each, the checks of the accepted selection
// and the report. Returns the accepted selection; `kept_faces` receives its number of faces.
CGAL_BOF_INLINE Selection remove_part(const Surface& s, Partial_mode mode, double fraction, double tolerance,
                                      std::size_t attempts, std::size_t min_vertices, double min_area,
                                      const std::vector<std::size_t>& centers, const Spectral_embedding* diffusion,
                                      const std::string& source, Partial_model_report& report, std::size_t& kept_faces)
{
  const std::size_t n = s.mesh.number_of_vertices(), nf = s.number_of_faces();
  const double target = fraction * s.area;
  const std::size_t first_center = centers.empty() ? 0 : std::size_t(internal::Random(report.seed).below(centers.size()));
  const std::size_t max_attempts = mode == Partial_mode::BALL ? std::min(attempts, centers.size()) : attempts;
  double closest = -1;
  Selection accepted;
  bool found = false;
  std::vector<double> d;
  for(std::size_t attempt = 0; attempt < max_attempts && !found; ++attempt)
  {
    internal::Random random(internal::Random::derive(report.seed, attempt + 1));
    std::vector<double> key;
    Partial_model_report r = report;
    if(mode == Partial_mode::BALL)
    {
      const std::size_t c = centers[(first_center + attempt) % centers.size()];
      if(diffusion)
      {
        Eigen::VectorXd dd;
        diffusion->distances_from(c, dd);
        d.assign(dd.data(), dd.data() + dd.size());
      }
      else
        geodesic_distances(s, c, d);
      key = ball_keys(s, c, d);
      r.center_vertex = c;
      r.center = s.mesh.points[c];
    }
    else if(mode == Partial_mode::PLANE)
    {
      const double pi = 3.14159265358979323846;
      const double z = random.uniform(-1, 1), a = random.uniform(0, 2 * pi), rr = std::sqrt(std::max(0.0, 1 - z * z));
      r.normal = {{rr * std::cos(a), rr * std::sin(a), z}};
      key.resize(nf);
      for(std::size_t f = 0; f < nf; ++f) key[f] = -dot3(s.centroid[f], r.normal);
    }
    else
    {
      double u = random.uniform(0, s.area), acc = 0;
      std::size_t f0 = 0;
      while(f0 + 1 < nf && acc + s.face_area[f0] <= u) acc += s.face_area[f0++];
      r.seed_face = f0;
      r.center = s.centroid[f0];
      key = grow_keys(s, f0, random);
    }
    const std::vector<int> order = order_by(key);
    std::size_t evaluations = 0;
    Selection sel = select_area(s, order, target, evaluations);
    const double error = std::abs(sel.removed_area - target) / s.area;
    if(closest < 0 || error < std::abs(closest - fraction)) closest = sel.removed_area / s.area;
    if(error > tolerance) continue;
    found = true;
    accepted = std::move(sel);
    r.attempts = attempt + 1;
    r.evaluations = evaluations;
    if(accepted.prefix > 0)
    {
      const double last = key[std::size_t(order[accepted.prefix - 1])];
      r.radius = mode == Partial_mode::PLANE ? -last : std::max(0.0, last);
    }
    if(mode == Partial_mode::PLANE)
      for(int k = 0; k < 3; ++k) r.center[std::size_t(k)] = r.radius * r.normal[std::size_t(k)];
    report = r;
  }
  if(!found)
  {
    std::ostringstream why;
    why << "could not remove " << fraction << " +- " << tolerance << " of the area in " << partial_mode_name(mode)
        << " mode in " << max_attempts << " attempt" << (max_attempts == 1 ? "" : "s") << " (the closest was " << closest
        << "; removing one more face cuts off a large part of the mesh)";
    throw Invalid_input(source, why.str());
  }

  report.faces_selected = accepted.prefix;
  report.faces_removed_by_cleaning = accepted.counts.faces;
  report.components_dropped = accepted.counts.components_dropped;
  report.pinched_vertices_fixed = accepted.counts.pinched_vertices;
  report.ears_removed = accepted.counts.ears;
  report.removed_fraction = accepted.removed_area / s.area;
  report.remaining_area = s.area - accepted.removed_area;
  report.boundary_loops = count_boundary_loops(s, accepted.keep, &report.euler_characteristic);
  kept_faces = 0;
  std::vector<char> used(n, 0);
  for(std::size_t f = 0; f < nf; ++f)
    if(accepted.keep[f])
    {
      ++kept_faces;
      for(int v : s.mesh.triangles[f]) used[std::size_t(v)] = 1;
    }
  const std::size_t kept_vertices = std::size_t(std::count(used.begin(), used.end(), char(1)));
  if(kept_vertices < min_vertices)
    throw Invalid_input(source, "the remaining part is too small: " + std::to_string(kept_vertices) +
                                    " vertices (at least " + std::to_string(min_vertices) + " are required)");
  if(report.remaining_area < min_area * s.area)
    throw Invalid_input(source, "the remaining part is too small: " + std::to_string(report.remaining_area / s.area) +
                                    " of the area (at least " + std::to_string(min_area) + " is required)");
  return accepted;
}

} // namespace partial
} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_DATASETS_INTERNAL_MAKE_PARTIAL_MODEL_IMPL_H
