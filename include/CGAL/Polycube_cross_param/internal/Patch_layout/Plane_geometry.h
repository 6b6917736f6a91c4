// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Exact geometry of the planes of a polycube surface for the patch layouts: which closed plane
// region holds a point or a segment, 2D plane coordinates, the quadrants around a grid vertex
// (for cyclic orders with the cone angle) and exact angular order of directions.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PATCH_LAYOUT_PLANE_GEOMETRY_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PATCH_LAYOUT_PLANE_GEOMETRY_H

#include <CGAL/Polycube_cross_param/Polycube_surface.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {
namespace Patch_layout_impl {

using EK = Exact_predicates_exact_constructions_kernel;
using EFT = EK::FT;
using EPoint2 = EK::Point_2;
using EVector2 = EK::Vector_2;
using P3 = std::array<double, 3>;

inline constexpr std::size_t npos = static_cast<std::size_t>(-1);

// One quadrant (squarelet corner) around a grid vertex, in counterclockwise order seen from
// outside.
struct Quadrant
{
  std::size_t plane = 0;
  P3 start{{0, 0, 0}}; // unit axis direction of the first side
  P3 end{{0, 0, 0}};   // unit axis direction of the second side
};

// Where a point lies on the surface.
struct Point_class
{
  enum Kind { off_surface, plane_interior, grid_vertex, plane_edge } kind = off_surface;
  std::size_t plane = npos;  // for plane_interior
  std::size_t vertex = npos; // surface vertex index for grid_vertex
  std::vector<std::size_t> planes; // the planes holding a point on a polycube edge (plane_edge)
};

template <class Surface> class Plane_geometry
{
public:
  using Mesh = typename Surface::Mesh;
  using vertex_descriptor = typename Surface::vertex_descriptor;
  using face_descriptor = typename Surface::face_descriptor;
  using halfedge_descriptor = typename Surface::halfedge_descriptor;

  explicit Plane_geometry(const Surface& s) : s_(&s), lines_(s.polycube().all_grid_lines())
  {
    const Mesh& m = s.mesh();
    cells_.resize(s.planes().size());
    for(std::size_t p = 0; p < s.planes().size(); ++p) {
      const auto& pl = s.planes()[p];
      const int a = pl.axis, u = (a + 1) % 3, v = (a + 2) % 3;
      for(face_descriptor f : pl.squarelets) {
        const Cell g = s.lower_grid_vertex(f);
        cells_[p].insert({g[u], g[v]});
      }
    }
    for(vertex_descriptor v : m.vertices())
      vertex_of_[s.grid_vertex_map()[v]] = static_cast<std::size_t>(v);
    quadrants_.resize(m.number_of_vertices());
    for(vertex_descriptor v : m.vertices()) {
      std::vector<Quadrant>& qs = quadrants_[static_cast<std::size_t>(v)];
      const halfedge_descriptor h0 = m.halfedge(v); // target is v
      halfedge_descriptor h = h0;
      const P3 pv = pos(v);
      do {
        const face_descriptor f = m.face(h);
        Quadrant q;
        q.plane = s.plane_map()[f];
        const P3 pn = pos(m.target(m.next(h))), pp = pos(m.source(h));
        for(int k = 0; k < 3; ++k) {
          // Only the direction matters: one unit axis vector, exact.
          q.start[k] = pn[k] > pv[k] ? 1.0 : (pn[k] < pv[k] ? -1.0 : 0.0);
          q.end[k] = pp[k] > pv[k] ? 1.0 : (pp[k] < pv[k] ? -1.0 : 0.0);
        }
        qs.push_back(q);
        h = m.prev(m.opposite(h));
      } while(h != h0);
      std::set<std::size_t> planes;
      for(const Quadrant& q : qs)
        planes.insert(q.plane);
      vertex_planes_.push_back(std::vector<std::size_t>(planes.begin(), planes.end()));
    }
  }

  const Surface& surface() const { return *s_; }
  const std::vector<Quadrant>& quadrants(std::size_t v) const { return quadrants_[v]; }
  const std::vector<std::size_t>& vertex_planes(std::size_t v) const { return vertex_planes_[v]; }

  P3 pos(vertex_descriptor v) const
  {
    const Cell g = s_->grid_vertex_map()[v];
    return {{lines_[0][g[0]], lines_[1][g[1]], lines_[2][g[2]]}};
  }
  P3 vertex_position(std::size_t v) const
  {
    return pos(vertex_descriptor(static_cast<typename Mesh::size_type>(v)));
  }

  int axis(std::size_t plane) const { return s_->planes()[plane].axis; }
  int sign(std::size_t plane) const { return s_->planes()[plane].sign; }
  double level(std::size_t plane) const { return lines_[axis(plane)][s_->planes()[plane].level]; }

  // 2D coordinates of a 3D vector in a plane, counterclockwise seen from outside.
  std::array<double, 2> to2(std::size_t plane, const P3& d) const
  {
    const int a = axis(plane), u = (a + 1) % 3, v = (a + 2) % 3;
    if(sign(plane) > 0)
      return {{d[u], d[v]}};
    return {{d[v], d[u]}};
  }
  EPoint2 epoint(std::size_t plane, const P3& p) const
  {
    const std::array<double, 2> q = to2(plane, p);
    return EPoint2(q[0], q[1]);
  }

  // Whether the point (on the plane's level) lies in the closed region of the plane.
  bool plane_contains(std::size_t plane, const P3& p) const
  {
    if(p[axis(plane)] != level(plane))
      return false;
    return contains_2(plane, EFT(p[(axis(plane) + 1) % 3]), EFT(p[(axis(plane) + 2) % 3]));
  }

  // Whether the closed segment [a, b] lies in the closed region of the plane (exact).
  bool plane_contains_segment(std::size_t plane, const P3& a3, const P3& b3) const
  {
    const int a = axis(plane), u = (a + 1) % 3, v = (a + 2) % 3;
    const double lv = level(plane);
    if(a3[a] != lv || b3[a] != lv)
      return false;
    const EFT au(a3[u]), av(a3[v]), du = EFT(b3[u]) - au, dv = EFT(b3[v]) - av;
    std::vector<EFT> ts{EFT(0), EFT(1)};
    auto cuts = [&](int axis_id, const EFT& start, const EFT& delta, double x0, double x1) {
      if(delta == 0)
        return;
      const double lo = (std::min)(x0, x1), hi = (std::max)(x0, x1);
      const std::vector<double>& l = lines_[axis_id];
      for(auto it = std::upper_bound(l.begin(), l.end(), lo); it != l.end() && *it < hi; ++it)
        ts.push_back((EFT(*it) - start) / delta);
    };
    cuts(u, au, du, a3[u], b3[u]);
    cuts(v, av, dv, a3[v], b3[v]);
    std::sort(ts.begin(), ts.end());
    ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
    if(ts.size() == 1) // a point
      return contains_2(plane, au, av);
    for(std::size_t k = 0; k + 1 < ts.size(); ++k) {
      const EFT t = (ts[k] + ts[k + 1]) / 2;
      if(!contains_2(plane, au + t * du, av + t * dv))
        return false;
    }
    return contains_2(plane, au, av) && contains_2(plane, au + du, av + dv);
  }

  // Classifies a point given in 3D (exact tests on its doubles).
  Point_class classify(const P3& p) const
  {
    Point_class c;
    // A grid vertex of the surface?
    Cell g;
    bool on_lines = true;
    for(int a = 0; a < 3 && on_lines; ++a) {
      auto it = std::lower_bound(lines_[a].begin(), lines_[a].end(), p[a]);
      if(it == lines_[a].end() || *it != p[a])
        on_lines = false;
      else
        g[a] = static_cast<int>(it - lines_[a].begin());
    }
    if(on_lines) {
      auto it = vertex_of_.find(g);
      if(it != vertex_of_.end()) {
        c.kind = Point_class::grid_vertex;
        c.vertex = it->second;
        const std::vector<std::size_t>& pl = vertex_planes_[c.vertex];
        if(pl.size() == 1) {
          c.kind = Point_class::plane_interior;
          c.plane = pl.front();
        }
        return c;
      }
    }
    std::vector<std::size_t> holding;
    for(std::size_t q = 0; q < s_->planes().size(); ++q)
      if(plane_contains(q, p))
        holding.push_back(q);
    if(holding.empty())
      return c;
    if(holding.size() == 1) {
      c.kind = Point_class::plane_interior;
      c.plane = holding.front();
      // On the plane's own boundary towards nothing (impossible on a closed surface), or inside.
      return c;
    }
    c.kind = Point_class::plane_edge;
    c.planes = holding;
    return c;
  }

  // The two half-planes around a point inside a polycube edge (between two grid vertices), as
  // quadrants in counterclockwise order seen from outside: each goes from one direction along
  // the edge, through its plane, to the opposite direction. Empty when the point is not inside
  // an edge of exactly two planes each on one side of it.
  std::vector<Quadrant> edge_quadrants(const P3& p) const
  {
    const Point_class c = classify(p);
    if(c.kind != Point_class::plane_edge || c.planes.size() != 2)
      return {};
    std::vector<Quadrant> out;
    for(int i = 0; i < 2; ++i) {
      const std::size_t P = c.planes[std::size_t(i)], Q = c.planes[std::size_t(1 - i)];
      const int aP = axis(P), aQ = axis(Q);
      if(aP == aQ)
        return {};
      const int l = 3 - aP - aQ;
      // The side of the edge (along Q's axis) where P's cells touching p lie.
      const int jl = line_index(aQ, level(Q));
      if(jl < 0)
        return {};
      bool plus = false, minus = false;
      const int uP = (aP + 1) % 3;
      for(int cl : cells_holding(l, EFT(p[l]))) {
        const int cu_plus = uP == aQ ? jl : cl, cv_plus = uP == aQ ? cl : jl;
        const int cu_minus = uP == aQ ? jl - 1 : cl, cv_minus = uP == aQ ? cl : jl - 1;
        plus = plus || has_cell(P, cu_plus, cv_plus);
        minus = minus || has_cell(P, cu_minus, cv_minus);
      }
      if(plus == minus)
        return {};
      P3 n{{0, 0, 0}}, e{{0, 0, 0}};
      n[aQ] = plus ? 1.0 : -1.0;
      e[l] = 1.0;
      const std::array<double, 2> n2 = to2(P, n), e2 = to2(P, e);
      // Counterclockwise in P from `start` through n to -start.
      const bool e_first = e2[0] * n2[1] - e2[1] * n2[0] > 0;
      Quadrant q;
      q.plane = P;
      for(int a = 0; a < 3; ++a) {
        q.start[a] = e_first ? e[a] : -e[a];
        q.end[a] = -q.start[a];
      }
      out.push_back(q);
    }
    // The second half-plane starts where the first one ends (an oriented surface).
    if(out[1].start != out[0].end)
      return {};
    return out;
  }

  bool has_cell(std::size_t plane, int cu, int cv) const
  {
    return cells_[plane].count({cu, cv}) != 0;
  }

  // The index of the grid line of an axis at coordinate x, or -1.
  int line_index(int axis_id, double x) const
  {
    const std::vector<double>& l = lines_[axis_id];
    auto it = std::lower_bound(l.begin(), l.end(), x);
    return (it != l.end() && *it == x) ? static_cast<int>(it - l.begin()) : -1;
  }

  // Along a squarelet edge from grid point a towards b (axis-aligned, in the plane): +1 when the
  // plane is on the left in raw (u, v) coordinates, -1 on the right, 0 on neither or both sides.
  int side_of_boundary(std::size_t plane, const P3& a, const P3& b) const
  {
    return side_of_boundary(plane, cells_[plane], a, b);
  }
  // The same for the part of the plane made of some of its cells.
  int side_of_boundary(std::size_t plane, const std::set<std::pair<int, int>>& cells, const P3& a,
                       const P3& b) const
  {
    auto has_cell = [&cells](std::size_t, int cu, int cv) { return cells.count({cu, cv}) != 0; };
    const int ax = axis(plane), u = (ax + 1) % 3, v = (ax + 2) % 3;
    const int s_ax = a[u] != b[u] ? u : v, n_ax = s_ax == u ? v : u;
    const int ds = b[s_ax] > a[s_ax] ? 1 : -1;
    const int nsign = s_ax == u ? ds : -ds; // left normal (-dv, du)
    const int ia = line_index(s_ax, a[s_ax]), ja = line_index(n_ax, a[n_ax]);
    if(ia < 0 || ja < 0)
      return 0;
    const int i = ds > 0 ? ia : ia - 1;
    const bool left = s_ax == u ? has_cell(plane, i, nsign > 0 ? ja : ja - 1)
                                : has_cell(plane, nsign > 0 ? ja : ja - 1, i);
    const bool right = s_ax == u ? has_cell(plane, i, nsign > 0 ? ja - 1 : ja)
                                 : has_cell(plane, nsign > 0 ? ja - 1 : ja, i);
    if(left == right)
      return 0;
    return left ? 1 : -1;
  }

  const Polycube::Grid_lines& lines() const { return lines_; }
  const std::set<std::pair<int, int>>& cells(std::size_t plane) const { return cells_[plane]; }

  // Whether the point (raw (u, v) coordinates of the plane, exact) lies in its closed region.
  bool contains_2(std::size_t plane, const EFT& x, const EFT& y) const
  {
    const int a = axis(plane), u = (a + 1) % 3, v = (a + 2) % 3;
    const std::vector<int> iu = cells_holding(u, x), iv = cells_holding(v, y);
    for(int i : iu)
      for(int j : iv)
        if(cells_[plane].count({i, j}))
          return true;
    return false;
  }

  // The cells [l[i], l[i+1]] whose closure holds x (at most two).
  std::vector<int> cells_holding(int axis_id, const EFT& x) const
  {
    const std::vector<double>& l = lines_[axis_id];
    std::vector<int> out;
    const double xd = CGAL::to_double(x);
    int i = static_cast<int>(std::lower_bound(l.begin(), l.end(), xd) - l.begin()) - 2;
    for(i = (std::max)(i, 0); i + 1 < static_cast<int>(l.size()) && i <= static_cast<int>(l.size());
        ++i) {
      if(EFT(l[i]) > x)
        break;
      if(x <= EFT(l[i + 1]))
        out.push_back(i);
    }
    return out;
  }

  const Surface* s_;
  Polycube::Grid_lines lines_;
  std::vector<std::set<std::pair<int, int>>> cells_;
  std::map<Cell, std::size_t> vertex_of_;
  std::vector<std::vector<Quadrant>> quadrants_;
  std::vector<std::vector<std::size_t>> vertex_planes_;
};

// Exact angular comparison of 2D directions from the +x axis, counterclockwise, in [0, 2 pi).
inline bool angle_less(const EVector2& a, const EVector2& b)
{
  auto half = [](const EVector2& d) { return (d.y() > 0 || (d.y() == 0 && d.x() > 0)) ? 0 : 1; };
  const int ha = half(a), hb = half(b);
  if(ha != hb)
    return ha < hb;
  return CGAL::orientation(a, b) == CGAL::LEFT_TURN;
}

// Winding number of a closed polygon around a point not on it (exact).
inline int winding_number(const std::vector<EPoint2>& poly, const EPoint2& r)
{
  int w = 0;
  const std::size_t n = poly.size();
  for(std::size_t k = 0; k < n; ++k) {
    const EPoint2& a = poly[k];
    const EPoint2& b = poly[(k + 1) % n];
    if(a.y() <= r.y()) {
      if(b.y() > r.y() && CGAL::orientation(a, b, r) == CGAL::LEFT_TURN)
        ++w;
    } else if(b.y() <= r.y() && CGAL::orientation(a, b, r) == CGAL::RIGHT_TURN)
      --w;
  }
  return w;
}

} // namespace Patch_layout_impl
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif
