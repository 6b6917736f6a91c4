// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Combinatorial and geometric analysis of a polygon soup by indices (undocumented machinery of
// check_mesh.h): validity of polygons, edges and their incident faces, fans around vertices,
// orientability, border cycles, components, Euler characteristic; degenerate faces and
// self-intersections with exact predicates; the optional repairs.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_SOUP_CHECK_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_SOUP_CHECK_H

#include <CGAL/Polycube_cross_param/Mesh_defect.h>
#include <CGAL/Polycube_cross_param/internal/Soup_readers.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {

class Union_find
{
public:
  explicit Union_find(std::size_t n = 0) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t(0)); }
  std::size_t find(std::size_t x)
  {
    while(parent_[x] != x) { parent_[x] = parent_[parent_[x]]; x = parent_[x]; }
    return x;
  }
  bool unite(std::size_t a, std::size_t b)
  {
    a = find(a); b = find(b);
    if(a == b) return false;
    if(a < b) std::swap(a, b);
    parent_[a] = b;
    return true;
  }

private:
  std::vector<std::size_t> parent_;
};

inline std::string point_string(const Soup_point& p)
{
  std::ostringstream o;
  o.precision(17);
  o << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return o.str();
}

inline std::string polygon_string(const Soup_polygon& poly)
{
  std::string s;
  for(std::size_t k = 0; k < poly.size() && k < 8; ++k) {
    if(k) s += " ";
    s += poly[k] == soup_invalid_index ? std::string("?") : std::to_string(poly[k]);
  }
  if(poly.size() > 8) s += " ...";
  return s;
}

inline bool finite_point(const Soup_point& p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }

// ------------------------------------------------------------------- polygon validity

struct Polygon_validity
{
  std::vector<char> valid;          // per polygon
  std::size_t invalid_points = 0;   // non-finite coordinates
  std::vector<Mesh_defect_entry> defects;
  bool all_valid() const { return defects.empty(); }
};

inline Polygon_validity validate_polygons(const std::vector<Soup_point>& points, const std::vector<Soup_polygon>& polygons)
{
  Polygon_validity v;
  v.valid.assign(polygons.size(), 1);
  Mesh_defect_entry coords{Mesh_defect::invalid_coordinates, 0, ""}, range{Mesh_defect::index_out_of_range, 0, ""},
    small{Mesh_defect::polygon_too_small, 0, ""}, repeat{Mesh_defect::face_repeats_vertex, 0, ""};
  for(std::size_t i = 0; i < points.size(); ++i)
    if(!finite_point(points[i])) {
      if(coords.count++ == 0) coords.example = "vertex " + std::to_string(i) + " " + point_string(points[i]);
    }
  v.invalid_points = coords.count;
  std::vector<std::size_t> sorted;
  for(std::size_t f = 0; f < polygons.size(); ++f) {
    const Soup_polygon& poly = polygons[f];
    bool bad_index = false;
    for(std::size_t idx : poly)
      if(idx >= points.size()) { bad_index = true; break; }
    if(bad_index) {
      v.valid[f] = 0;
      if(range.count++ == 0)
        range.example = "face " + std::to_string(f) + " (vertices " + polygon_string(poly) + "; the file has " +
                        std::to_string(points.size()) + " vertices)";
      continue;
    }
    if(poly.size() < 3) {
      v.valid[f] = 0;
      if(small.count++ == 0) small.example = "face " + std::to_string(f) + " (" + std::to_string(poly.size()) + " corners)";
      continue;
    }
    sorted.assign(poly.begin(), poly.end());
    std::sort(sorted.begin(), sorted.end());
    if(std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
      v.valid[f] = 0;
      if(repeat.count++ == 0) repeat.example = "face " + std::to_string(f) + " (vertices " + polygon_string(poly) + ")";
    }
  }
  for(const Mesh_defect_entry& e : {coords, range, small, repeat})
    if(e.count > 0) v.defects.push_back(e);
  return v;
}

// ------------------------------------------------------------------- topology

struct Soup_topology
{
  std::size_t used_vertices = 0;
  std::size_t edges = 0;
  std::size_t faces = 0;
  std::size_t components = 0;
  std::size_t border_cycles = 0;
  std::size_t non_manifold_edges = 0;
  std::size_t non_manifold_vertices = 0;
  std::size_t inconsistent_edges = 0;
  std::size_t non_orientable_components = 0;
  std::string example_nm_edge, example_nm_vertex, example_inconsistent, example_non_orientable, example_border,
    example_components;
  std::vector<char> flip;                 // per polygon: reversing it makes the orientation consistent
  std::vector<std::size_t> face_component; // per polygon (invalid polygons: npos)
  std::vector<std::size_t> component_faces; // faces per component, indexed by component id
  std::vector<char> component_closed;       // no border edge in the component
  bool orientable() const { return non_orientable_components == 0; }
  bool manifold() const { return non_manifold_edges == 0 && non_manifold_vertices == 0; }
};

// Analyses the valid polygons (valid[f] != 0) of a soup whose indices are all in range.
inline Soup_topology analyse_topology(std::size_t n_points, const std::vector<Soup_polygon>& polygons,
                                      const std::vector<char>& valid)
{
  constexpr std::size_t npos = (std::numeric_limits<std::size_t>::max)();
  Soup_topology t;
  const std::size_t nf = polygons.size();
  // corners: one per (polygon, position)
  std::vector<std::size_t> first_corner(nf + 1, 0);
  for(std::size_t f = 0; f < nf; ++f)
    first_corner[f + 1] = first_corner[f] + (valid[f] ? polygons[f].size() : 0);
  const std::size_t n_corners = first_corner[nf];

  struct Half
  {
    std::size_t lo, hi, face, corner_lo, corner_hi;
    bool forward; // the polygon goes lo -> hi
  };
  std::vector<Half> halves;
  halves.reserve(n_corners);
  std::vector<char> used(n_points, 0);
  Union_find vertex_uf(n_points);
  for(std::size_t f = 0; f < nf; ++f) {
    if(!valid[f]) continue;
    ++t.faces;
    const Soup_polygon& p = polygons[f];
    const std::size_t n = p.size();
    for(std::size_t k = 0; k < n; ++k) {
      const std::size_t a = p[k], b = p[(k + 1) % n];
      used[a] = 1;
      vertex_uf.unite(a, b);
      const std::size_t ca = first_corner[f] + k, cb = first_corner[f] + (k + 1) % n;
      if(a < b) halves.push_back({a, b, f, ca, cb, true});
      else halves.push_back({b, a, f, cb, ca, false});
    }
  }
  for(char u : used) t.used_vertices += (u != 0);
  std::sort(halves.begin(), halves.end(), [](const Half& x, const Half& y) {
    return x.lo != y.lo ? x.lo < y.lo : (x.hi != y.hi ? x.hi < y.hi : x.face < y.face);
  });

  // Components (faces sharing a vertex are connected).
  std::unordered_map<std::size_t, std::size_t> comp_id;
  t.face_component.assign(nf, npos);
  for(std::size_t f = 0; f < nf; ++f) {
    if(!valid[f]) continue;
    const std::size_t root = vertex_uf.find(polygons[f][0]);
    auto it = comp_id.emplace(root, comp_id.size()).first;
    t.face_component[f] = it->second;
  }
  t.components = comp_id.size();
  t.component_faces.assign(t.components, 0);
  t.component_closed.assign(t.components, 1);
  for(std::size_t f = 0; f < nf; ++f)
    if(valid[f]) ++t.component_faces[t.face_component[f]];

  // Edges: groups of halves with the same (lo, hi).
  Union_find corner_uf(n_corners);
  std::vector<char> on_nm_edge(n_points, 0);
  struct Adjacent { std::size_t f, g; bool same; std::size_t lo, hi; };
  std::vector<Adjacent> adjacency;
  std::vector<std::size_t> border_halves;
  for(std::size_t i = 0; i < halves.size();) {
    std::size_t j = i;
    while(j < halves.size() && halves[j].lo == halves[i].lo && halves[j].hi == halves[i].hi) ++j;
    ++t.edges;
    const std::size_t k = j - i;
    if(k == 1) {
      border_halves.push_back(i);
      t.component_closed[t.face_component[halves[i].face]] = 0;
    } else if(k == 2) {
      const Half& x = halves[i];
      const Half& y = halves[i + 1];
      corner_uf.unite(x.corner_lo, y.corner_lo);
      corner_uf.unite(x.corner_hi, y.corner_hi);
      const bool consistent = (x.forward != y.forward);
      adjacency.push_back({x.face, y.face, consistent, x.lo, x.hi});
      if(!consistent && t.inconsistent_edges++ == 0)
        t.example_inconsistent = "edge (" + std::to_string(x.lo) + ", " + std::to_string(x.hi) + ") between faces " +
                                 std::to_string(x.face) + " and " + std::to_string(y.face);
    } else {
      on_nm_edge[halves[i].lo] = on_nm_edge[halves[i].hi] = 1;
      if(t.non_manifold_edges++ == 0)
        t.example_nm_edge = "edge (" + std::to_string(halves[i].lo) + ", " + std::to_string(halves[i].hi) + ") with " +
                            std::to_string(k) + " faces";
    }
    i = j;
  }

  // Fans around vertices: corners of a vertex joined through manifold edges.
  {
    std::vector<std::size_t> fans(n_points, 0);
    std::vector<char> seen(n_corners, 0);
    for(std::size_t f = 0; f < nf; ++f) {
      if(!valid[f]) continue;
      for(std::size_t k = 0; k < polygons[f].size(); ++k) {
        const std::size_t c = first_corner[f] + k;
        const std::size_t r = corner_uf.find(c);
        if(!seen[r]) { seen[r] = 1; ++fans[polygons[f][k]]; }
      }
    }
    for(std::size_t v = 0; v < n_points; ++v)
      if(fans[v] > 1 && !on_nm_edge[v] && t.non_manifold_vertices++ == 0)
        t.example_nm_vertex = "vertex " + std::to_string(v) + " (" + std::to_string(fans[v]) + " fans)";
  }

  // Border cycles: border edges joined at a vertex when they bound the same fan.
  {
    Union_find border_uf(border_halves.size());
    std::unordered_map<std::size_t, std::size_t> at_fan; // fan root corner -> first border edge
    at_fan.reserve(2 * border_halves.size());
    for(std::size_t b = 0; b < border_halves.size(); ++b) {
      const Half& h = halves[border_halves[b]];
      for(std::size_t c : {h.corner_lo, h.corner_hi}) {
        auto ins = at_fan.emplace(corner_uf.find(c), b);
        if(!ins.second) border_uf.unite(b, ins.first->second);
      }
    }
    std::unordered_map<std::size_t, std::size_t> cycle_len;
    for(std::size_t b = 0; b < border_halves.size(); ++b) ++cycle_len[border_uf.find(b)];
    t.border_cycles = cycle_len.size();
    if(!border_halves.empty()) {
      const Half& h = halves[border_halves[0]];
      t.example_border = "cycle of " + std::to_string(cycle_len[border_uf.find(0)]) + " edges through edge (" +
                         std::to_string(h.lo) + ", " + std::to_string(h.hi) + ") of face " + std::to_string(h.face);
    }
  }

  // Orientation: propagate over manifold edges; a conflict means non-orientable.
  {
    std::vector<std::vector<std::pair<std::size_t, bool>>> nb(nf);
    for(const Adjacent& a : adjacency) {
      nb[a.f].push_back({a.g, a.same});
      nb[a.g].push_back({a.f, a.same});
    }
    t.flip.assign(nf, 0);
    std::vector<char> visited(nf, 0);
    std::vector<char> comp_bad(t.components, 0);
    std::vector<std::size_t> stack;
    for(std::size_t s = 0; s < nf; ++s) {
      if(!valid[s] || visited[s]) continue;
      visited[s] = 1;
      stack.push_back(s);
      while(!stack.empty()) {
        const std::size_t f = stack.back();
        stack.pop_back();
        for(const auto& [g, same] : nb[f]) {
          const char want = same ? t.flip[f] : char(1 - t.flip[f]);
          if(!visited[g]) { visited[g] = 1; t.flip[g] = want; stack.push_back(g); }
          else if(t.flip[g] != want && !comp_bad[t.face_component[f]]) {
            comp_bad[t.face_component[f]] = 1;
            if(t.non_orientable_components++ == 0)
              t.example_non_orientable = "component of face " + std::to_string(f) + " (" +
                                         std::to_string(t.component_faces[t.face_component[f]]) + " faces)";
          }
        }
      }
    }
  }

  if(t.components > 1) {
    std::vector<std::size_t> sizes = t.component_faces;
    std::sort(sizes.begin(), sizes.end(), std::greater<std::size_t>());
    t.example_components = "faces per component: ";
    for(std::size_t i = 0; i < sizes.size() && i < 5; ++i) t.example_components += (i ? ", " : "") + std::to_string(sizes[i]);
    if(sizes.size() > 5) t.example_components += ", ...";
  }
  return t;
}

// ------------------------------------------------------------------- faces and points

inline Mesh_defect_entry find_duplicate_faces(const std::vector<Soup_polygon>& polygons, const std::vector<char>& valid)
{
  Mesh_defect_entry e{Mesh_defect::duplicate_faces, 0, ""};
  std::vector<std::pair<Soup_polygon, std::size_t>> keys;
  keys.reserve(polygons.size());
  for(std::size_t f = 0; f < polygons.size(); ++f) {
    if(!valid[f]) continue;
    Soup_polygon k = polygons[f];
    std::sort(k.begin(), k.end());
    keys.emplace_back(std::move(k), f);
  }
  std::sort(keys.begin(), keys.end());
  for(std::size_t i = 1; i < keys.size(); ++i)
    if(keys[i].first == keys[i - 1].first) {
      std::size_t j = i - 1;
      while(j > 0 && keys[j - 1].first == keys[i].first) --j;
      if(e.count++ == 0)
        e.example = "faces " + std::to_string(keys[j].second) + " and " + std::to_string(keys[i].second) +
                    " (vertices " + polygon_string(polygons[keys[j].second]) + ")";
    }
  return e;
}

// Groups of points with identical coordinates among `considered` points (NaN never equal).
inline std::vector<std::vector<std::size_t>> coincident_point_groups(const std::vector<Soup_point>& points,
                                                                     const std::vector<char>& considered)
{
  std::vector<std::size_t> idx;
  for(std::size_t i = 0; i < points.size(); ++i)
    if(considered[i] && !std::isnan(points[i][0]) && !std::isnan(points[i][1]) && !std::isnan(points[i][2]))
      idx.push_back(i);
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return points[a] < points[b]; });
  std::vector<std::vector<std::size_t>> groups;
  for(std::size_t i = 0; i < idx.size();) {
    std::size_t j = i + 1;
    while(j < idx.size() && points[idx[j]] == points[idx[i]]) ++j;
    if(j - i > 1) {
      groups.emplace_back(idx.begin() + i, idx.begin() + j);
      std::sort(groups.back().begin(), groups.back().end());
    }
    i = j;
  }
  return groups;
}

using Check_kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

inline Check_kernel::Point_3 to_point(const Soup_point& p) { return Check_kernel::Point_3(p[0], p[1], p[2]); }

// A polygon is degenerate when all its corners lie on one line (exact predicate).
inline bool is_degenerate_polygon(const std::vector<Soup_point>& points, const Soup_polygon& poly)
{
  const Check_kernel::Point_3 p0 = to_point(points[poly[0]]);
  std::size_t j = 1;
  while(j < poly.size() && to_point(points[poly[j]]) == p0) ++j;
  if(j == poly.size()) return true;
  const Check_kernel::Point_3 pj = to_point(points[poly[j]]);
  for(std::size_t k = 1; k < poly.size(); ++k)
    if(!CGAL::collinear(p0, pj, to_point(points[poly[k]]))) return false;
  return true;
}

inline Mesh_defect_entry find_degenerate_faces(const std::vector<Soup_point>& points,
                                               const std::vector<Soup_polygon>& polygons, const std::vector<char>& valid)
{
  Mesh_defect_entry e{Mesh_defect::degenerate_faces, 0, ""};
  for(std::size_t f = 0; f < polygons.size(); ++f)
    if(valid[f] && is_degenerate_polygon(points, polygons[f]) && e.count++ == 0)
      e.example = "face " + std::to_string(f) + " (vertices " + polygon_string(polygons[f]) + ")";
  return e;
}

// Ear clipping of one polygon in the plane of its Newell normal; fan when no ear is found.
inline std::vector<std::array<std::size_t, 3>> triangulate_polygon(const std::vector<Soup_point>& points, const Soup_polygon& poly)
{
  std::vector<std::array<std::size_t, 3>> out;
  const std::size_t n = poly.size();
  double nx = 0, ny = 0, nz = 0;
  for(std::size_t k = 0; k < n; ++k) {
    const Soup_point& a = points[poly[k]];
    const Soup_point& b = points[poly[(k + 1) % n]];
    nx += (a[1] - b[1]) * (a[2] + b[2]);
    ny += (a[2] - b[2]) * (a[0] + b[0]);
    nz += (a[0] - b[0]) * (a[1] + b[1]);
  }
  int drop = 2;
  if(std::fabs(nx) >= std::fabs(ny) && std::fabs(nx) >= std::fabs(nz)) drop = 0;
  else if(std::fabs(ny) >= std::fabs(nz)) drop = 1;
  const double sign = (drop == 0 ? nx : drop == 1 ? ny : nz) >= 0 ? 1.0 : -1.0;
  const int ax = (drop + 1) % 3, ay = (drop + 2) % 3;
  auto cross = [&](std::size_t a, std::size_t b, std::size_t c) {
    const Soup_point& A = points[a];
    const Soup_point& B = points[b];
    const Soup_point& C = points[c];
    return sign * ((B[ax] - A[ax]) * (C[ay] - A[ay]) - (B[ay] - A[ay]) * (C[ax] - A[ax]));
  };
  std::vector<std::size_t> ring(poly.begin(), poly.end());
  while(ring.size() > 3) {
    const std::size_t m = ring.size();
    bool clipped = false;
    for(std::size_t i = 0; i < m && !clipped; ++i) {
      const std::size_t a = ring[(i + m - 1) % m], b = ring[i], c = ring[(i + 1) % m];
      if(cross(a, b, c) <= 0) continue;
      bool inside = false;
      for(std::size_t j = 0; j < m && !inside; ++j) {
        const std::size_t q = ring[j];
        if(q == a || q == b || q == c) continue;
        inside = cross(a, b, q) >= 0 && cross(b, c, q) >= 0 && cross(c, a, q) >= 0;
      }
      if(inside) continue;
      out.push_back({a, b, c});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if(!clipped) break;
  }
  if(ring.size() == 3) {
    out.push_back({ring[0], ring[1], ring[2]});
  } else {
    for(std::size_t k = 1; k + 1 < ring.size(); ++k) out.push_back({ring[0], ring[k], ring[k + 1]});
  }
  return out;
}

// ------------------------------------------------------------------- self-intersections (soup)

// Pairs of valid, non-degenerate polygons that intersect other than in a shared vertex or edge
// (the same rule as CGAL::Polygon_mesh_processing::self_intersections, decided by indices so that
// it applies to non-manifold soups too). Polygons are triangulated by ear clipping.
inline std::vector<std::pair<std::size_t, std::size_t>>
soup_self_intersections(const std::vector<Soup_point>& points, const std::vector<Soup_polygon>& polygons,
                        const std::vector<char>& valid)
{
  using K = Check_kernel;
  struct Tri { std::size_t face; std::array<std::size_t, 3> v; };
  std::vector<Tri> tris;
  for(std::size_t f = 0; f < polygons.size(); ++f) {
    if(!valid[f]) continue;
    const Soup_polygon& p = polygons[f];
    std::vector<std::array<std::size_t, 3>> pieces;
    if(p.size() == 3) pieces.push_back({p[0], p[1], p[2]});
    else pieces = triangulate_polygon(points, p);
    for(const auto& piece : pieces) {
      const Tri t{f, piece};
      if(!CGAL::collinear(to_point(points[t.v[0]]), to_point(points[t.v[1]]), to_point(points[t.v[2]])))
        tris.push_back(t);
    }
  }
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t, CGAL::Box_intersection_d::ID_FROM_BOX_ADDRESS>;
  std::vector<Box> boxes;
  boxes.reserve(tris.size());
  for(std::size_t i = 0; i < tris.size(); ++i) {
    const Tri& t = tris[i];
    boxes.emplace_back(to_point(points[t.v[0]]).bbox() + to_point(points[t.v[1]]).bbox() + to_point(points[t.v[2]]).bbox(), i);
  }
  std::vector<const Box*> ptrs;
  ptrs.reserve(boxes.size());
  for(const Box& b : boxes) ptrs.push_back(&b);

  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  auto test = [&](const Box* a, const Box* b) {
    const Tri& t = tris[a->info()];
    const Tri& u = tris[b->info()];
    if(t.face == u.face) return;
    int shared = 0, ti = -1, ui = -1, ti2 = -1, ui2 = -1;
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
        if(t.v[i] == u.v[j]) {
          if(shared == 0) { ti = i; ui = j; } else { ti2 = i; ui2 = j; }
          ++shared;
        }
    const K::Point_3 tp[3] = {to_point(points[t.v[0]]), to_point(points[t.v[1]]), to_point(points[t.v[2]])};
    const K::Point_3 up[3] = {to_point(points[u.v[0]]), to_point(points[u.v[1]]), to_point(points[u.v[2]])};
    bool hit = false;
    if(shared >= 3) {
      return; // same vertex set: reported as a duplicate face
    } else if(shared == 2) {
      // Shared edge: an intersection only when the two triangles fold onto each other.
      const K::Point_3& p = tp[ti];
      const K::Point_3& q = tp[ti2];
      const K::Point_3& r = tp[3 - ti - ti2];
      const K::Point_3& s = up[3 - ui - ui2];
      hit = CGAL::coplanar(p, q, r, s) && CGAL::coplanar_orientation(p, q, r, s) == CGAL::POSITIVE;
    } else if(shared == 1) {
      // Shared vertex: the opposite edge of one triangle must meet the other triangle.
      const K::Triangle_3 T(tp[0], tp[1], tp[2]), U(up[0], up[1], up[2]);
      const K::Segment_3 st(tp[(ti + 1) % 3], tp[(ti + 2) % 3]), su(up[(ui + 1) % 3], up[(ui + 2) % 3]);
      hit = CGAL::do_intersect(T, su) || CGAL::do_intersect(U, st);
    } else {
      hit = CGAL::do_intersect(K::Triangle_3(tp[0], tp[1], tp[2]), K::Triangle_3(up[0], up[1], up[2]));
    }
    if(hit) pairs.emplace_back((std::min)(t.face, u.face), (std::max)(t.face, u.face));
  };
  CGAL::box_self_intersection_d<CGAL::Sequential_tag>(ptrs.begin(), ptrs.end(), test, std::ptrdiff_t(2000));
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

// ------------------------------------------------------------------- repairs

// Keeps the points with keep[i] != 0 (in order) and renumbers the polygons.
inline void keep_points(std::vector<Soup_point>& points, std::vector<Soup_polygon>& polygons, const std::vector<char>& keep)
{
  std::vector<std::size_t> new_index(points.size(), soup_invalid_index);
  std::size_t n = 0;
  for(std::size_t i = 0; i < points.size(); ++i)
    if(keep[i]) { new_index[i] = n; points[n++] = points[i]; }
  points.resize(n);
  for(Soup_polygon& p : polygons)
    for(std::size_t& v : p) v = (v < new_index.size()) ? new_index[v] : soup_invalid_index;
}

inline void keep_polygons(std::vector<Soup_polygon>& polygons, const std::vector<char>& keep)
{
  std::size_t n = 0;
  for(std::size_t f = 0; f < polygons.size(); ++f)
    if(keep[f]) { if(n != f) polygons[n] = std::move(polygons[f]); ++n; }
  polygons.resize(n);
}

// Welds points with identical coordinates onto the first of each group; returns
// {points merged, polygons dropped because the weld collapsed them}.
inline std::pair<std::size_t, std::size_t> weld_points(std::vector<Soup_point>& points, std::vector<Soup_polygon>& polygons)
{
  const std::vector<char> all(points.size(), 1);
  const auto groups = coincident_point_groups(points, all);
  if(groups.empty()) return {0, 0};
  std::vector<std::size_t> target(points.size());
  std::iota(target.begin(), target.end(), std::size_t(0));
  std::vector<char> keep(points.size(), 1);
  std::size_t merged = 0;
  for(const auto& g : groups)
    for(std::size_t k = 1; k < g.size(); ++k) { target[g[k]] = g[0]; keep[g[k]] = 0; ++merged; }
  std::vector<char> keep_poly(polygons.size(), 1);
  std::size_t dropped = 0;
  std::vector<std::size_t> sorted;
  for(std::size_t f = 0; f < polygons.size(); ++f) {
    bool changed = false;
    for(std::size_t& v : polygons[f])
      if(v < target.size() && target[v] != v) { v = target[v]; changed = true; }
    if(!changed) continue;
    sorted.assign(polygons[f].begin(), polygons[f].end());
    std::sort(sorted.begin(), sorted.end());
    if(std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) { keep_poly[f] = 0; ++dropped; }
  }
  keep_polygons(polygons, keep_poly);
  keep_points(points, polygons, keep);
  return {merged, dropped};
}

// Signed volume (times 6) of the closed surface made by `faces` (fan triangulation).
inline double signed_volume6(const std::vector<Soup_point>& points, const Soup_polygon& p)
{
  double v = 0;
  const Soup_point& a = points[p[0]];
  for(std::size_t k = 1; k + 1 < p.size(); ++k) {
    const Soup_point& b = points[p[k]];
    const Soup_point& c = points[p[k + 1]];
    v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return v;
}

} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_SOUP_CHECK_H
