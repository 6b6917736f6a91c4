// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Compatible triangulation of one region (one plane, or two adjacent planes developed together,
// see Unfolding.h) of two polycubes with the same voxels (Kraevoy & Sheffer 2004, greedy
// shortest-first insertion in the region's developed coordinates): the region's boundary paths
// are fixed; candidate paths between its layout vertices, shortest first (sum of the lengths on
// both polycubes), are accepted when on both polycubes they stay in the plane, cross no accepted
// path, pass through no vertex, enter both end vertices between the same two paths, and split
// their face so that every other component of the plane graph falls on the same side on both
// polycubes (no blocking). When no candidate is left and a face is not a triangle, a pair of
// soft constraints is placed in the two matching faces (kernel centroid, else an ear centroid)
// and insertion continues; a soft pair is kept only when it lowers the number of missing paths.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PATCH_LAYOUT_PLANE_BUILDER_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PATCH_LAYOUT_PLANE_BUILDER_H

#include <CGAL/Polycube_cross_param/internal/Patch_layout/Plane_geometry.h>
#include <CGAL/Polycube_cross_param/internal/Patch_layout/Unfolding.h>

#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {
namespace Patch_layout_impl {

// One plane's local problem.
template <class Surface> class Plane_builder
{
public:
  struct Local_vertex
  {
    std::size_t global = npos;  // npos for a soft constraint created here
    std::array<P3, 2> position; // 3D positions on the two polycubes
    std::array<EPoint2, 2> p;   // raw (u, v) plane coordinates, exact
  };
  struct Local_edge
  {
    std::size_t a = 0, b = 0;  // local vertices
    std::size_t global = npos; // global path id (boundary paths), npos for new ones
    int boundary_left = 0;     // +1: the plane is left of a->b, -1: right, 0: inside path
  };

  // margin > 0: also reject (in floating point) paths passing closer than margin * length to
  // another vertex or leaving a vertex at an angle below margin (radians) to another path.
  // The region is one plane or two adjacent planes developed together (on each polycube).
  Plane_builder(const std::array<const Plane_geometry<Surface>*, 2>& g,
                const std::array<Unfolding<Surface>, 2>& region, double margin = 0)
      : g_(g), region_(region), margin_(margin)
  {
  }

  std::size_t add_vertex(std::size_t global, const std::array<P3, 2>& pos)
  {
    Local_vertex lv;
    lv.global = global;
    lv.position = pos;
    for(int k = 0; k < 2; ++k)
      lv.p[k] = region_[k].point_exact(pos[k]);
    V_.push_back(lv);
    for(int k = 0; k < 2; ++k)
      rot_[k].emplace_back();
    return V_.size() - 1;
  }

  void add_boundary_edge(std::size_t a, std::size_t b, std::size_t global, int left)
  {
    Local_edge e;
    e.a = a;
    e.b = b;
    e.global = global;
    e.boundary_left = left;
    insert_edge(e);
  }

  const std::vector<Local_vertex>& vertices() const { return V_; }
  const std::vector<Local_edge>& edges() const { return E_; }

  // Greedy insertion, then soft constraints. Returns whether the plane is triangulated.
  bool run(std::size_t max_soft)
  {
    greedy();
    std::size_t d = deficit();
    std::size_t attempts = 0;
    while(d > 0 && soft_added_ < max_soft && attempts < 4 * max_soft + 8) {
      bool improved = false;
      const std::vector<std::array<P3, 2>> cands = soft_candidates();
      for(const std::array<P3, 2>& c : cands) {
        ++attempts;
        Plane_builder trial = *this;
        trial.add_vertex(npos, c);
        trial.greedy();
        const std::size_t td = trial.deficit();
        if(td < d) {
          *this = std::move(trial);
          ++soft_added_;
          d = td;
          improved = true;
          break;
        }
      }
      if(!improved)
        break;
    }
    return d == 0;
  }

  std::size_t soft_constraints() const { return soft_added_; }
  const Unfolding<Surface>& region(int k) const { return region_[k]; }

  // The sounder start: vertices added with their canonical images on polycube 1 were triangulated
  // there; move each to its target on polycube 1 along a straight line, keeping its star positive,
  // flipping the link edge it would cross when the flip is valid on both polycubes. Returns
  // whether every vertex reached its target.
  bool move_to_targets(const std::vector<std::pair<std::size_t, P3>>& targets)
  {
    for(const auto& tv : targets)
      if(!move_one(tv.first, tv.second))
        return false;
    return true;
  }

  // Inside faces as local vertex triples (counterclockwise in raw coordinates) with their edges.
  std::vector<std::pair<std::array<std::size_t, 3>, std::array<std::size_t, 3>>> triangles() const
  {
    std::vector<std::pair<std::array<std::size_t, 3>, std::array<std::size_t, 3>>> out;
    for(const Cycle& c : cycles())
      if(c.inside && c.v.size() == 3)
        out.push_back({{{c.v[0], c.v[1], c.v[2]}}, {{c.e[0], c.e[1], c.e[2]}}});
    return out;
  }

private:
  struct Cycle
  {
    std::vector<std::size_t> v, e;
    bool inside = true;
  };

  EVector2 dir(int k, std::size_t from, std::size_t to) const
  {
    return V_[to].p[k] - V_[from].p[k];
  }

  std::size_t other(std::size_t e, std::size_t v) const { return E_[e].a == v ? E_[e].b : E_[e].a; }

  // Index in rot_[k][v] before which a direction d would be inserted (sorted by angle).
  std::size_t position(int k, std::size_t v, const EVector2& d) const
  {
    const std::vector<std::size_t>& R = rot_[k][v];
    std::size_t i = 0;
    while(i < R.size() && angle_less(dir(k, v, other(R[i], v)), d))
      ++i;
    return i;
  }

  void insert_edge(const Local_edge& e)
  {
    const std::size_t id = E_.size();
    E_.push_back(e);
    for(int k = 0; k < 2; ++k) {
      const std::size_t pa = position(k, e.a, dir(k, e.a, e.b));
      rot_[k][e.a].insert(rot_[k][e.a].begin() + static_cast<std::ptrdiff_t>(pa), id);
      const std::size_t pb = position(k, e.b, dir(k, e.b, e.a));
      rot_[k][e.b].insert(rot_[k][e.b].begin() + static_cast<std::ptrdiff_t>(pb), id);
    }
  }

  void remove_last_edge()
  {
    const std::size_t id = E_.size() - 1;
    for(int k = 0; k < 2; ++k)
      for(std::size_t v : {E_[id].a, E_[id].b}) {
        std::vector<std::size_t>& R = rot_[k][v];
        R.erase(std::find(R.begin(), R.end(), id));
      }
    E_.pop_back();
  }

  void resort(int k, std::size_t v)
  {
    std::vector<std::size_t>& R = rot_[k][v];
    std::sort(R.begin(), R.end(), [&](std::size_t x, std::size_t y) {
      return angle_less(dir(k, v, other(x, v)), dir(k, v, other(y, v)));
    });
  }

  void set_position(int k, std::size_t v, const P3& x)
  {
    V_[v].position[k] = x;
    V_[v].p[k] = region_[k].point_exact(x);
    resort(k, v);
    for(std::size_t e : rot_[k][v])
      resort(k, other(e, v));
  }

  // The star of v on polycube 1: consecutive neighbours (a, b) with (v, a, b) counterclockwise.
  bool star_positive(int k, std::size_t v) const
  {
    const std::vector<std::size_t>& R = rot_[k][v];
    if(R.size() < 3)
      return false;
    for(std::size_t i = 0; i < R.size(); ++i) {
      const std::size_t a = other(R[i], v), b = other(R[(i + 1) % R.size()], v);
      if(CGAL::orientation(V_[v].p[k], V_[a].p[k], V_[b].p[k]) != CGAL::LEFT_TURN)
        return false;
    }
    return true;
  }

  std::size_t edge_between(std::size_t a, std::size_t b) const
  {
    for(std::size_t e : rot_[0][a])
      if(other(e, a) == b)
        return e;
    return npos;
  }

  bool move_one(std::size_t f, const P3& target)
  {
    const int k = 1;
    for(int iter = 0; iter < 64; ++iter) {
      const P3 cur = V_[f].position[k];
      if(cur == target)
        return star_positive(k, f);
      if(!star_positive(k, f))
        return false;
      // The first link edge the straight motion would reach.
      const std::vector<std::size_t> R = rot_[k][f];
      double tmin = 2;
      std::size_t ea = npos, eb = npos;
      const std::array<double, 2> c2 = region_[k].raw(cur), t2 = region_[k].raw(target);
      for(std::size_t i = 0; i < R.size(); ++i) {
        const std::size_t a = other(R[i], f), b = other(R[(i + 1) % R.size()], f);
        const std::array<double, 2> pa = raw(k, a), pb = raw(k, b);
        auto orient = [&](const std::array<double, 2>& q) {
          return (pb[0] - pa[0]) * (q[1] - pa[1]) - (pb[1] - pa[1]) * (q[0] - pa[0]);
        };
        const double o0 = orient(c2), o1 = orient(t2);
        if(o1 > 0)
          continue;
        const double t = o0 / (o0 - o1);
        if(t < tmin) {
          tmin = t;
          ea = a;
          eb = b;
        }
      }
      if(tmin > 1) {
        set_position(k, f, target);
        if(star_positive(k, f))
          return true;
        set_position(k, f, cur);
        tmin = 1; // exact and floating point disagree: approach, then flip
        const std::vector<std::size_t> R2 = rot_[k][f];
        for(std::size_t i = 0; i < R2.size() && ea == npos; ++i) {
          const std::size_t a = other(R2[i], f), b = other(R2[(i + 1) % R2.size()], f);
          if(CGAL::orientation(region_[k].point_exact(target), V_[a].p[k], V_[b].p[k]) !=
             CGAL::LEFT_TURN) {
            ea = a;
            eb = b;
          }
        }
        if(ea == npos)
          return false;
      }
      // Move half way to the blocking edge, then flip it.
      const P3 mid = region_[k].lift(
          {{c2[0] + 0.5 * tmin * (t2[0] - c2[0]), c2[1] + 0.5 * tmin * (t2[1] - c2[1])}});
      if(g_[k]->classify(mid).kind != Point_class::plane_interior || !region_[k].contains(mid))
        return false;
      if(mid != cur) {
        set_position(k, f, mid);
        if(!star_positive(k, f)) {
          set_position(k, f, cur);
          return false;
        }
      }
      const std::size_t e = edge_between(ea, eb);
      if(e == npos || E_[e].boundary_left != 0 || E_[e].global != npos)
        return false; // a fixed path: the target is beyond it
      // The vertex across (ea, eb): the common neighbour other than f.
      std::size_t c = npos;
      for(std::size_t x : rot_[0][ea]) {
        const std::size_t w = other(x, ea);
        if(w != f && w != eb && edge_between(w, eb) != npos) {
          bool right_side = true;
          for(int kk = 0; kk < 2; ++kk)
            right_side = right_side && CGAL::orientation(V_[eb].p[kk], V_[ea].p[kk], V_[w].p[kk]) ==
                                           CGAL::LEFT_TURN;
          if(right_side)
            c = w;
        }
      }
      if(c == npos)
        return false;
      for(int kk = 0; kk < 2; ++kk)
        if(CGAL::orientation(V_[f].p[kk], V_[ea].p[kk], V_[c].p[kk]) != CGAL::LEFT_TURN ||
           CGAL::orientation(V_[f].p[kk], V_[c].p[kk], V_[eb].p[kk]) != CGAL::LEFT_TURN)
          return false; // not flippable on one polycube
      for(int kk = 0; kk < 2; ++kk)
        for(std::size_t w : {ea, eb}) {
          std::vector<std::size_t>& RR = rot_[kk][w];
          RR.erase(std::find(RR.begin(), RR.end(), e));
        }
      E_[e].a = f;
      E_[e].b = c;
      for(int kk = 0; kk < 2; ++kk)
        for(std::size_t w : {f, c}) {
          rot_[kk][w].push_back(e);
          resort(kk, w);
        }
    }
    return false;
  }

  // The predecessor edge (cyclically) of a new direction at v, or npos below two edges.
  std::size_t predecessor(int k, std::size_t v, const EVector2& d) const
  {
    const std::vector<std::size_t>& R = rot_[k][v];
    if(R.size() < 2)
      return npos;
    const std::size_t i = position(k, v, d);
    return R[(i + R.size() - 1) % R.size()];
  }

  bool clear(int k, std::size_t a, std::size_t b) const
  {
    const std::array<double, 2> pa = raw(k, a), pb = raw(k, b);
    const double dx = pb[0] - pa[0], dy = pb[1] - pa[1], len = std::hypot(dx, dy);
    for(std::size_t w = 0; w < V_.size(); ++w) {
      if(w == a || w == b)
        continue;
      const std::array<double, 2> q = raw(k, w);
      const double t = ((q[0] - pa[0]) * dx + (q[1] - pa[1]) * dy) / (len * len);
      const double cx = pa[0] + (std::min)(1.0, (std::max)(0.0, t)) * dx,
                   cy = pa[1] + (std::min)(1.0, (std::max)(0.0, t)) * dy;
      if(std::hypot(q[0] - cx, q[1] - cy) < margin_ * len)
        return false;
    }
    for(std::size_t end : {a, b}) {
      const std::size_t o = end == a ? b : a;
      const std::array<double, 2> p = raw(k, end), d = {{raw(k, o)[0] - p[0], raw(k, o)[1] - p[1]}};
      for(std::size_t e : rot_[k][end]) {
        const std::array<double, 2> r = raw(k, other(e, end)), f = {{r[0] - p[0], r[1] - p[1]}};
        const double c = d[0] * f[1] - d[1] * f[0], dot = d[0] * f[0] + d[1] * f[1];
        if(std::abs(std::atan2(c, dot)) < margin_)
          return false;
      }
    }
    return true;
  }

  bool segment_ok(int k, std::size_t a, std::size_t b) const
  {
    using ESeg = EK::Segment_2;
    if(margin_ > 0 && !clear(k, a, b))
      return false;
    if(!region_[k].segment(V_[a].position[k], V_[b].position[k]))
      return false;
    const ESeg s(V_[a].p[k], V_[b].p[k]);
    for(std::size_t w = 0; w < V_.size(); ++w)
      if(w != a && w != b && s.has_on(V_[w].p[k]))
        return false;
    for(const Local_edge& e : E_) {
      const ESeg t(V_[e.a].p[k], V_[e.b].p[k]);
      if(!CGAL::do_intersect(s, t))
        continue;
      std::size_t shared = npos;
      if(e.a == a || e.a == b)
        shared = e.a;
      if(e.b == a || e.b == b)
        shared = shared == npos ? e.b : npos - 1;
      if(shared == npos || shared == npos - 1)
        return false; // a proper crossing, or the same pair again
      const auto x = CGAL::intersection(s, t);
      const EPoint2* p = boost::get<EPoint2>(&*x);
      if(p == nullptr || *p != V_[shared].p[k])
        return false;
    }
    return true;
  }

  std::vector<std::size_t> components() const
  {
    std::vector<std::size_t> c(V_.size());
    std::iota(c.begin(), c.end(), 0);
    std::function<std::size_t(std::size_t)> find = [&](std::size_t x) {
      return c[x] == x ? x : c[x] = find(c[x]);
    };
    for(const Local_edge& e : E_)
      c[find(e.a)] = find(e.b);
    for(std::size_t i = 0; i < c.size(); ++i)
      c[i] = find(i);
    return c;
  }

  // The face to the left of the directed edge e from vertex `from`, in side k's rotation.
  Cycle trace(int k, std::size_t e, std::size_t from) const
  {
    Cycle c;
    std::size_t ce = e, cf = from;
    do {
      c.v.push_back(cf);
      c.e.push_back(ce);
      if(E_[ce].boundary_left != 0) {
        const int left = (E_[ce].a == cf) ? E_[ce].boundary_left : -E_[ce].boundary_left;
        if(left < 0)
          c.inside = false;
      }
      const std::size_t to = other(ce, cf);
      const std::vector<std::size_t>& R = rot_[k][to];
      const std::size_t i = static_cast<std::size_t>(std::find(R.begin(), R.end(), ce) - R.begin());
      ce = R[(i + R.size() - 1) % R.size()];
      cf = to;
    } while(!(ce == e && cf == from) && c.v.size() <= 4 * E_.size() + 4);
    return c;
  }

  static int area_sign(const std::vector<EPoint2>& poly)
  {
    EFT area(0);
    for(std::size_t i = 0; i < poly.size(); ++i) {
      const EPoint2& p = poly[i];
      const EPoint2& q = poly[(i + 1) % poly.size()];
      area += p.x() * q.y() - q.x() * p.y();
    }
    return CGAL::sign(area);
  }

  bool try_insert(std::size_t a, std::size_t b)
  {
    for(int k = 0; k < 2; ++k)
      if(!segment_ok(k, a, b))
        return false;
    if(predecessor(0, a, dir(0, a, b)) != predecessor(1, a, dir(1, a, b)) ||
       predecessor(0, b, dir(0, b, a)) != predecessor(1, b, dir(1, b, a)))
      return false;
    const std::vector<std::size_t> comp = components();
    Local_edge e;
    e.a = a;
    e.b = b;
    insert_edge(e);
    if(comp[a] == comp[b]) {
      // The two new faces must lie on the same side of their cycles on both polycubes (same
      // orientation), and every other component on the same side of the split (no blocking).
      std::array<std::array<std::vector<EPoint2>, 2>, 2> poly;
      for(int side = 0; side < 2; ++side)
        for(int k = 0; k < 2; ++k)
          for(std::size_t w : trace(k, E_.size() - 1, side == 0 ? a : b).v)
            poly[side][k].push_back(V_[w].p[k]);
      bool ok = true;
      for(int side = 0; side < 2 && ok; ++side)
        ok = area_sign(poly[side][0]) == area_sign(poly[side][1]);
      std::vector<char> done(V_.size(), 0);
      for(std::size_t w = 0; w < V_.size() && ok; ++w) {
        if(comp[w] == comp[a] || done[comp[w]])
          continue;
        done[comp[w]] = 1;
        if((winding_number(poly[0][0], V_[w].p[0]) != 0) !=
           (winding_number(poly[0][1], V_[w].p[1]) != 0))
          ok = false;
      }
      if(!ok) {
        remove_last_edge();
        return false;
      }
    }
    return true;
  }

  void greedy()
  {
    struct Cand
    {
      double len;
      std::size_t a, b;
    };
    std::vector<Cand> cands;
    for(std::size_t a = 0; a < V_.size(); ++a)
      for(std::size_t b = a + 1; b < V_.size(); ++b) {
        double len = 0;
        for(int k = 0; k < 2; ++k) {
          const std::array<double, 2> pa = raw(k, a), pb = raw(k, b);
          const double dx = pb[0] - pa[0], dy = pb[1] - pa[1];
          len += std::sqrt(dx * dx + dy * dy);
        }
        cands.push_back({len, a, b});
      }
    std::sort(cands.begin(), cands.end(), [](const Cand& x, const Cand& y) {
      return x.len < y.len || (x.len == y.len && (x.a < y.a || (x.a == y.a && x.b < y.b)));
    });
    std::vector<char> taken(cands.size(), 0);
    for(std::size_t i = 0; i < cands.size(); ++i)
      for(const Local_edge& e : E_)
        if((e.a == cands[i].a && e.b == cands[i].b) || (e.a == cands[i].b && e.b == cands[i].a))
          taken[i] = 1;
    bool changed = true;
    while(changed) {
      changed = false;
      for(std::size_t i = 0; i < cands.size(); ++i)
        if(!taken[i] && try_insert(cands[i].a, cands[i].b)) {
          taken[i] = 1;
          changed = true;
        }
    }
  }

  std::vector<Cycle> cycles() const
  {
    std::vector<Cycle> out;
    std::vector<std::array<char, 2>> used(E_.size(), {{0, 0}});
    for(std::size_t e = 0; e < E_.size(); ++e)
      for(int end = 0; end < 2; ++end) {
        if(used[e][end])
          continue;
        Cycle c = trace(0, e, end == 0 ? E_[e].a : E_[e].b);
        for(std::size_t q = 0; q < c.e.size(); ++q)
          used[c.e[q]][E_[c.e[q]].a == c.v[q] ? 0 : 1] = 1;
        out.push_back(std::move(c));
      }
    return out;
  }

  // How far the plane is from a triangulation: missing sides of the inside faces, plus three
  // per extra component and per isolated vertex.
  std::size_t deficit() const
  {
    std::size_t d = 0;
    for(const Cycle& c : cycles())
      if(c.inside && c.v.size() > 3)
        d += c.v.size() - 3;
    const std::vector<std::size_t> comp = components();
    std::vector<char> seen(V_.size(), 0);
    std::size_t n = 0;
    for(std::size_t w = 0; w < V_.size(); ++w)
      if(!seen[comp[w]]) {
        seen[comp[w]] = 1;
        ++n;
      }
    return d + 3 * (n - 1);
  }

  // Strictly inside a plane, away from grid vertices with several planes: keep only such points.
  bool good_soft(const std::array<P3, 2>& c) const
  {
    for(int k = 0; k < 2; ++k) {
      const Point_class pc = g_[k]->classify(c[k]);
      if(pc.kind != Point_class::plane_interior || !region_[k].has_plane(pc.plane) ||
         !region_[k].contains(c[k]))
        return false;
      for(const Local_vertex& w : V_)
        if(w.position[k] == c[k])
          return false;
    }
    return true;
  }

  std::array<double, 2> raw(int k, std::size_t w) const
  {
    return region_[k].raw(V_[w].position[k]);
  }

  P3 lift(int k, const std::array<double, 2>& q) const
  {
    return region_[k].lift(q);
  }

  // Kernel of a counterclockwise polygon (half-plane clipping, floating point), or empty.
  static std::vector<std::array<double, 2>> kernel(const std::vector<std::array<double, 2>>& poly)
  {
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for(const auto& q : poly)
      for(int i = 0; i < 2; ++i) {
        lo[i] = (std::min)(lo[i], q[i]);
        hi[i] = (std::max)(hi[i], q[i]);
      }
    std::vector<std::array<double, 2>> k{
        {{lo[0], lo[1]}}, {{hi[0], lo[1]}}, {{hi[0], hi[1]}}, {{lo[0], hi[1]}}};
    for(std::size_t i = 0; i < poly.size() && !k.empty(); ++i) {
      const auto& a = poly[i];
      const auto& b = poly[(i + 1) % poly.size()];
      auto side = [&](const std::array<double, 2>& q) {
        return (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]);
      };
      std::vector<std::array<double, 2>> out;
      for(std::size_t j = 0; j < k.size(); ++j) {
        const auto& p = k[j];
        const auto& q = k[(j + 1) % k.size()];
        const double sp = side(p), sq = side(q);
        if(sp >= 0)
          out.push_back(p);
        if((sp >= 0) != (sq >= 0)) {
          const double t = sp / (sp - sq);
          out.push_back({{p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])}});
        }
      }
      k.swap(out);
    }
    return k;
  }

  static std::array<double, 2> centroid(const std::vector<std::array<double, 2>>& poly)
  {
    double a = 0, cx = 0, cy = 0;
    for(std::size_t i = 0; i < poly.size(); ++i) {
      const auto& p = poly[i];
      const auto& q = poly[(i + 1) % poly.size()];
      const double w = p[0] * q[1] - q[0] * p[1];
      a += w;
      cx += (p[0] + q[0]) * w;
      cy += (p[1] + q[1]) * w;
    }
    if(std::abs(a) < 1e-300) {
      std::array<double, 2> m{{0, 0}};
      for(const auto& p : poly) {
        m[0] += p[0] / static_cast<double>(poly.size());
        m[1] += p[1] / static_cast<double>(poly.size());
      }
      return m;
    }
    return {{cx / (3 * a), cy / (3 * a)}};
  }

  // Mean value coordinates of a point strictly inside a polygon (Floater 2003), floating point.
  static std::vector<double> mean_value(const std::vector<std::array<double, 2>>& poly,
                                        const std::array<double, 2>& x)
  {
    const std::size_t n = poly.size();
    std::vector<double> r(n), tanh(n), w(n, 0.0);
    for(std::size_t i = 0; i < n; ++i)
      r[i] = std::hypot(poly[i][0] - x[0], poly[i][1] - x[1]);
    for(std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1) % n;
      const double ax = poly[i][0] - x[0], ay = poly[i][1] - x[1], bx = poly[j][0] - x[0],
                   by = poly[j][1] - x[1];
      const double ang = std::atan2(ax * by - ay * bx, ax * bx + ay * by);
      tanh[i] = std::tan(0.5 * ang);
    }
    double sum = 0;
    for(std::size_t i = 0; i < n; ++i) {
      if(r[i] <= 0)
        return {};
      w[i] = (tanh[(i + n - 1) % n] + tanh[i]) / r[i];
      sum += w[i];
    }
    if(!(std::abs(sum) > 0))
      return {};
    for(double& x_i : w)
      x_i /= sum;
    return w;
  }

  // Centroids of an ear-clipping triangulation of a counterclockwise polygon (floating point).
  static std::vector<std::array<double, 2>> ear_centroids(std::vector<std::array<double, 2>> poly)
  {
    std::vector<std::array<double, 2>> out;
    auto cross = [](const std::array<double, 2>& a, const std::array<double, 2>& b,
                    const std::array<double, 2>& c) {
      return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    };
    std::size_t guard = 0;
    while(poly.size() > 3 && guard++ < 4 * poly.size() * poly.size()) {
      const std::size_t n = poly.size();
      bool cut = false;
      for(std::size_t i = 0; i < n && !cut; ++i) {
        const auto& a = poly[(i + n - 1) % n];
        const auto& b = poly[i];
        const auto& c = poly[(i + 1) % n];
        if(cross(a, b, c) <= 0)
          continue;
        bool empty = true;
        for(std::size_t j = 0; j < n && empty; ++j) {
          if(j == i || j == (i + 1) % n || j == (i + n - 1) % n)
            continue;
          const auto& q = poly[j];
          if(cross(a, b, q) >= 0 && cross(b, c, q) >= 0 && cross(c, a, q) >= 0)
            empty = false;
        }
        if(!empty)
          continue;
        out.push_back({{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3}});
        poly.erase(poly.begin() + static_cast<std::ptrdiff_t>(i));
        cut = true;
      }
      if(!cut)
        break;
    }
    if(poly.size() == 3)
      out.push_back({{(poly[0][0] + poly[1][0] + poly[2][0]) / 3,
                      (poly[0][1] + poly[1][1] + poly[2][1]) / 3}});
    return out;
  }

  // Candidate soft-constraint pairs inside the faces that are not triangles: the kernel
  // centroids when both faces are star-shaped; points near convex corners; and sample points
  // of one face (ear centroids) with their mean-value images in the other.
  std::vector<std::array<P3, 2>> soft_candidates() const
  {
    std::vector<std::array<P3, 2>> out;
    for(const Cycle& c : cycles()) {
      if(!c.inside || c.v.size() <= 3)
        continue;
      std::array<std::vector<std::array<double, 2>>, 2> poly;
      for(int k = 0; k < 2; ++k)
        for(std::size_t w : c.v)
          poly[k].push_back(raw(k, w));
      // The raw (u, v) frame is counterclockwise for the face tracing on both polycubes alike.
      std::array<std::vector<std::array<double, 2>>, 2> ker{{kernel(poly[0]), kernel(poly[1])}};
      if(ker[0].size() >= 3 && ker[1].size() >= 3) {
        const std::array<P3, 2> s{{lift(0, centroid(ker[0])), lift(1, centroid(ker[1]))}};
        if(good_soft(s))
          out.push_back(s);
      }
      for(int k = 0; k < 2; ++k)
        for(const std::array<double, 2>& x : ear_centroids(poly[k])) {
          const std::vector<double> w = mean_value(poly[k], x);
          if(w.empty())
            continue;
          std::array<double, 2> y{{0, 0}};
          for(std::size_t i = 0; i < w.size(); ++i) {
            y[0] += w[i] * poly[1 - k][i][0];
            y[1] += w[i] * poly[1 - k][i][1];
          }
          std::array<P3, 2> s;
          s[k] = lift(k, x);
          s[1 - k] = lift(1 - k, y);
          if(good_soft(s))
            out.push_back(s);
        }
      const std::size_t n = c.v.size();
      for(std::size_t i = 0; i < n; ++i) {
        std::array<P3, 2> s;
        bool convex = true;
        for(int k = 0; k < 2; ++k) {
          const auto& p = poly[k][(i + n - 1) % n];
          const auto& q = poly[k][i];
          const auto& r = poly[k][(i + 1) % n];
          if((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]) <= 0)
            convex = false;
          // Close to the corner q, inside the ear, so that it sees q and its two neighbours.
          s[k] = lift(k, {{0.6 * q[0] + 0.2 * (p[0] + r[0]), 0.6 * q[1] + 0.2 * (p[1] + r[1])}});
        }
        if(convex && good_soft(s))
          out.push_back(s);
      }
    }
    return out;
  }

  std::array<const Plane_geometry<Surface>*, 2> g_;
  std::array<Unfolding<Surface>, 2> region_;
  double margin_ = 0;
  std::vector<Local_vertex> V_;
  std::vector<Local_edge> E_;
  std::array<std::vector<std::vector<std::size_t>>, 2> rot_;
  std::size_t soft_added_ = 0;
};

} // namespace Patch_layout_impl
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif
