// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The region of a patch layout construction: one plane of a polycube surface (the centre), and
// possibly some planes adjacent to it (the leaves) developed into the centre's raw (u, v) frame,
// each rotated around its common line L with the centre (issue 7 item 1: paths straight in the
// unfolding of two planes around their common polycube edge). The development keeps the distance
// to L and the coordinate along L and puts the leaf on the side of L opposite the centre, so it
// preserves the surface's orientation. Points of the region map exactly (Epeck) to the developed
// frame; a developed segment is split into at most two pieces, each inside one plane, and may
// cross from the centre to a leaf only on its line L where the two are glued (a squarelet edge
// between them, not at a grid vertex). Leaves are pairwise not adjacent and lie on distinct
// planes of space, and the development must be embedded (`problem()`).
//
// A region may also hold only some cells of a plane (a local development): the cells of the
// leaf near its common line with the centre, so that planes whose whole development overlaps
// itself can still be developed together; the rest of that plane is then a region of its own
// restricted to its other cells. Restrictions are given per plane as sets of cells (indices of
// the plane's raw (u, v) grid lines, as in Plane_geometry::cells()).
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PATCH_LAYOUT_UNFOLDING_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PATCH_LAYOUT_UNFOLDING_H

#include <CGAL/Polycube_cross_param/internal/Patch_layout/Plane_geometry.h>

#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {
namespace Patch_layout_impl {

// A straight piece of a developed segment inside one plane (3D end points).
struct Region_piece
{
  std::size_t plane = 0;
  P3 source{{0, 0, 0}};
  P3 target{{0, 0, 0}};
};

// The cells of a plane kept in a region (raw (u, v) grid cell indices).
using Cell_set = std::set<std::pair<int, int>>;

template <class Surface> class Unfolding
{
  struct Leaf
  {
    std::size_t q = npos;
    int B = 0, l = 0; // the leaf's axis and the axis along L
    double cB = 0;    // the leaf's level (L is at x[B] = cB in the centre)
    int s0 = 0, s1 = 0; // the sides of L the centre (along B) and the leaf (along A) lie on
    std::vector<std::array<double, 2>> glued; // intervals of L (coordinate l) glued
  };

public:
  Unfolding() = default;

  // The region of plane p alone (q == npos) or of the adjacent planes p and q.
  Unfolding(const Plane_geometry<Surface>& g, std::size_t p, std::size_t q = npos)
      : Unfolding(g, p, q == npos ? std::vector<std::size_t>() : std::vector<std::size_t>{q})
  {
  }

  // The region of the centre p and the leaves qs, each adjacent to p; the planes named in
  // `restriction` keep only those of their cells.
  Unfolding(const Plane_geometry<Surface>& g, std::size_t p, const std::vector<std::size_t>& qs,
            const std::map<std::size_t, Cell_set>& restriction = std::map<std::size_t, Cell_set>())
      : g_(&g), p_(p), restriction_(restriction)
  {
    A_ = g.axis(p);
    u_ = (A_ + 1) % 3;
    v_ = (A_ + 2) % 3;
    cA_ = g.level(p);
    const auto& s = g.surface();
    const auto& m = s.mesh();
    const auto pm = s.plane_map();
    for(std::size_t q : qs) {
      Leaf f;
      f.q = q;
      f.B = g.axis(q);
      f.l = 3 - A_ - f.B;
      f.cB = g.level(q);
      for(auto e : m.edges()) {
        const auto h = m.halfedge(e);
        const std::size_t a = pm[m.face(h)], b = pm[m.face(m.opposite(h))];
        if(!((a == p && b == q) || (a == q && b == p)) || !cell_kept(m.face(h)) ||
           !cell_kept(m.face(m.opposite(h))))
          continue;
        const P3 x = g.pos(m.source(h)), y = g.pos(m.target(h));
        f.glued.push_back({{(std::min)(x[f.l], y[f.l]), (std::max)(x[f.l], y[f.l])}});
        if(f.s0 == 0) {
          const auto fp = a == p ? m.face(h) : m.face(m.opposite(h));
          const auto fq = a == p ? m.face(m.opposite(h)) : m.face(h);
          f.s0 = face_side(m, fp, f.B, f.cB);
          f.s1 = face_side(m, fq, A_, cA_);
        }
      }
      leaves_.push_back(f);
    }
  }

  bool single() const { return leaves_.empty(); }
  // Whether some plane of the region keeps only some of its cells.
  bool restricted() const { return !restriction_.empty(); }
  // The cells of a plane of the region.
  const Cell_set& cells_of(std::size_t plane) const
  {
    const auto it = restriction_.find(plane);
    return it != restriction_.end() ? it->second : g_->cells(plane);
  }
  // Whether a squarelet lies in the region.
  template <class Face> bool face_in(Face f) const
  {
    return has_plane(g_->surface().plane_map()[f]) && cell_kept(f);
  }
  // Whether a squarelet is not excluded by the restriction of its plane.
  template <class Face> bool cell_kept(Face f) const
  {
    const auto& s = g_->surface();
    const std::size_t pl = s.plane_map()[f];
    const auto it = restriction_.find(pl);
    if(it == restriction_.end())
      return true;
    const Cell c = s.lower_grid_vertex(f);
    const int a = g_->axis(pl);
    return it->second.count({c[(a + 1) % 3], c[(a + 2) % 3]}) != 0;
  }
  // Whether a point (raw (u, v) coordinates of a region plane, exact) lies in the closed part of
  // that plane kept in the region.
  bool in_2(std::size_t plane, const EFT& x, const EFT& y) const
  {
    const auto it = restriction_.find(plane);
    if(it == restriction_.end())
      return g_->contains_2(plane, x, y);
    const int a = g_->axis(plane), u = (a + 1) % 3, v = (a + 2) % 3;
    for(int i : g_->cells_holding(u, x))
      for(int j : g_->cells_holding(v, y))
        if(it->second.count({i, j}))
          return true;
    return false;
  }
  // Whether a 3D point lies in the closed region.
  bool contains(const P3& x) const
  {
    if(x[A_] == cA_ && in_2(p_, EFT(x[u_]), EFT(x[v_])))
      return true;
    for(const Leaf& f : leaves_) {
      const int uq = (f.B + 1) % 3, vq = (f.B + 2) % 3;
      if(x[f.B] == f.cB && in_2(f.q, EFT(x[uq]), EFT(x[vq])))
        return true;
    }
    return false;
  }
  std::size_t first() const { return p_; }
  std::vector<std::size_t> leaves() const
  {
    std::vector<std::size_t> out;
    for(const Leaf& f : leaves_)
      out.push_back(f.q);
    return out;
  }
  bool has_plane(std::size_t x) const
  {
    if(x == p_)
      return true;
    for(const Leaf& f : leaves_)
      if(f.q == x)
        return true;
    return false;
  }
  // Whether every leaf was found glued to the centre along at least one squarelet edge.
  bool glued() const
  {
    for(const Leaf& f : leaves_)
      if(f.glued.empty() || f.s0 == 0 || f.s1 == 0)
        return false;
    return true;
  }

  // The developed (raw (u, v) frame of the centre) coordinates of a point of the region.
  std::array<EFT, 2> raw_exact(const P3& x) const
  {
    const Leaf* f = leaf_of(x);
    if(f == nullptr)
      return {{EFT(x[u_]), EFT(x[v_])}};
    std::array<EFT, 3> y{{EFT(x[0]), EFT(x[1]), EFT(x[2])}};
    y[f->B] = EFT(f->cB) - EFT(f->s0 * f->s1) * (EFT(x[A_]) - EFT(cA_));
    return {{y[u_], y[v_]}};
  }
  EPoint2 point_exact(const P3& x) const
  {
    const std::array<EFT, 2> r = raw_exact(x);
    return EPoint2(r[0], r[1]);
  }
  std::array<double, 2> raw(const P3& x) const
  {
    const Leaf* f = leaf_of(x);
    if(f == nullptr)
      return {{x[u_], x[v_]}};
    P3 y = x;
    y[f->B] = f->cB - f->s0 * f->s1 * (x[A_] - cA_);
    return {{y[u_], y[v_]}};
  }

  // The 3D directions of the developed frame's two axes at a point of the region (unit axis
  // vectors; on a leaf the axis across L turns into the leaf's axis).
  std::array<P3, 2> tangent_axes(const P3& x) const
  {
    std::array<P3, 2> d{{P3{{0, 0, 0}}, P3{{0, 0, 0}}}};
    d[0][u_] = 1;
    d[1][v_] = 1;
    const Leaf* f = leaf_of(x);
    if(f == nullptr)
      return d;
    for(P3& e : d)
      if(e[f->B] != 0) {
        e[f->B] = 0;
        e[A_] = -f->s0 * f->s1;
      }
    return d;
  }

  // The 3D point of a developed point (floating point): on the centre when its region holds it,
  // else folded back onto the first leaf holding it; a point just outside the region (rounding
  // on its border) goes to the nearest point of the nearest plane part kept in the region, so
  // the result always lies on the surface.
  P3 lift(const std::array<double, 2>& r) const
  {
    P3 y{{0, 0, 0}};
    y[A_] = cA_;
    y[u_] = r[0];
    y[v_] = r[1];
    if((single() && !restricted()) || in_2(p_, EFT(r[0]), EFT(r[1])))
      return y;
    std::vector<std::pair<std::size_t, P3>> folded{{p_, y}};
    for(const Leaf& f : leaves_) {
      P3 x = y;
      x[f.B] = f.cB;
      x[A_] = cA_ + f.s1 * f.s0 * (f.cB - y[f.B]);
      const int uq = (f.B + 1) % 3, vq = (f.B + 2) % 3;
      if(in_2(f.q, EFT(x[uq]), EFT(x[vq])))
        return x;
      folded.push_back({f.q, x});
    }
    const auto& L = g_->lines();
    double best = -1;
    P3 out = y;
    for(const auto& px : folded) {
      const int a = g_->axis(px.first), u = (a + 1) % 3, v = (a + 2) % 3;
      for(const auto& c : cells_of(px.first)) {
        P3 x = px.second;
        x[u] = (std::min)((std::max)(x[u], L[u][c.first]), L[u][c.first + 1]);
        x[v] = (std::min)((std::max)(x[v], L[v][c.second]), L[v][c.second + 1]);
        const double d = (x[u] - px.second[u]) * (x[u] - px.second[u]) +
                         (x[v] - px.second[v]) * (x[v] - px.second[v]);
        if(best < 0 || d < best) {
          best = d;
          out = x;
        }
      }
    }
    return out;
  }

  // Whether the closed developed segment [a, b] lies in the region, crossing from the centre to
  // a leaf at most once and only where they are glued; its pieces (one or two) in `out`.
  bool segment(const P3& a3, const P3& b3, std::vector<Region_piece>* out = nullptr) const
  {
    if(single() && !restricted()) {
      if(!g_->plane_contains_segment(p_, a3, b3))
        return false;
      if(out != nullptr)
        out->push_back({p_, a3, b3});
      return true;
    }
    const std::array<EFT, 2> a = raw_exact(a3), b = raw_exact(b3);
    const std::array<EFT, 2> d{{b[0] - a[0], b[1] - a[1]}};
    if(d[0] == 0 && d[1] == 0)
      return false;
    std::vector<EFT> ts{EFT(0), EFT(1)};
    const int ax2[2] = {u_, v_};
    for(int i = 0; i < 2; ++i) {
      if(d[i] == 0)
        continue;
      const EFT lo = (std::min)(a[i], b[i]), hi = (std::max)(a[i], b[i]);
      for(double x : g_->lines()[ax2[i]])
        if(EFT(x) > lo && EFT(x) < hi)
          ts.push_back((EFT(x) - a[i]) / d[i]);
      for(const Leaf& f : leaves_) {
        if(ax2[i] != f.B)
          continue;
        for(double x : g_->lines()[A_]) { // the exact images of the leaf's lines across L
          const EFT y = EFT(f.cB) - EFT(f.s0 * f.s1) * (EFT(x) - EFT(cA_));
          if(y > lo && y < hi)
            ts.push_back((y - a[i]) / d[i]);
        }
      }
    }
    std::sort(ts.begin(), ts.end());
    ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
    auto at = [&](const EFT& t) { return std::array<EFT, 2>{{a[0] + t * d[0], a[1] + t * d[1]}}; };
    if(holder(a) < 0 || holder(b) < 0)
      return false;
    std::vector<int> plane_of;
    for(std::size_t k = 0; k + 1 < ts.size(); ++k) {
      const int h = holder(at((ts[k] + ts[k + 1]) / 2));
      if(h < 0)
        return false;
      plane_of.push_back(h);
    }
    std::size_t bend = npos;
    for(std::size_t k = 0; k + 1 < plane_of.size(); ++k)
      if(plane_of[k] != plane_of[k + 1]) {
        if(bend != npos)
          return false;
        bend = k + 1;
      }
    auto plane_id = [&](int h) { return h == 0 ? p_ : leaves_[std::size_t(h - 1)].q; };
    auto on_plane = [&](const P3& x, int h) {
      return h == 0 ? x[A_] == cA_
                    : x[leaves_[std::size_t(h - 1)].B] == leaves_[std::size_t(h - 1)].cB;
    };
    if(bend == npos) {
      if(!on_plane(a3, plane_of.front()) || !on_plane(b3, plane_of.front()))
        return false;
      if(out != nullptr)
        out->push_back({plane_id(plane_of.front()), a3, b3});
      return true;
    }
    const int h0 = plane_of.front(), h1 = plane_of.back();
    if((h0 != 0 && h1 != 0) || !on_plane(a3, h0) || !on_plane(b3, h1))
      return false; // from a leaf to another leaf, or an end off its plane
    const Leaf& f = leaves_[std::size_t((h0 == 0 ? h1 : h0) - 1)];
    const std::array<EFT, 2> x = at(ts[bend]);
    const EFT xb = f.B == u_ ? x[0] : x[1], xl = f.l == u_ ? x[0] : x[1];
    if(xb != EFT(f.cB))
      return false; // the planes change away from L: they only touch there
    bool glued = false;
    for(const auto& iv : f.glued)
      if(EFT(iv[0]) <= xl && xl <= EFT(iv[1]))
        glued = true;
    if(!glued)
      return false;
    const std::vector<double>& ll = g_->lines()[f.l];
    P3 xp{{0, 0, 0}};
    xp[A_] = cA_;
    xp[f.B] = f.cB;
    xp[f.l] = CGAL::to_double(xl);
    if(std::binary_search(ll.begin(), ll.end(), xp[f.l]))
      return false; // bending at a grid vertex: not supported
    if(xp == a3 || xp == b3)
      return false;
    if(out != nullptr) {
      out->push_back({plane_id(h0), a3, xp});
      out->push_back({plane_id(h1), xp, b3});
    }
    return true;
  }

  // Why these planes cannot be developed together on this surface (empty when they can): a
  // leaf not glued to the centre, two leaves adjacent or on one plane of space, interiors of
  // developed cells overlapping, or developed boundary squarelet edges of the region overlapping
  // or crossing.
  std::string problem() const
  {
    if(single())
      return cells_of(p_).empty() ? "an empty region" : std::string();
    const std::string name = "the development of plane " + std::to_string(p_) + " with " +
                             std::to_string(leaves_.size()) + " plane(s)";
    if(!glued())
      return name + ": a plane is not glued to plane " + std::to_string(p_);
    const auto& s = g_->surface();
    for(std::size_t i = 0; i < leaves_.size(); ++i)
      for(std::size_t j = i + 1; j < leaves_.size(); ++j) {
        const std::vector<std::size_t> adj = s.adjacent_planes(leaves_[i].q);
        if(std::binary_search(adj.begin(), adj.end(), leaves_[j].q) &&
           cells_adjacent(leaves_[i].q, leaves_[j].q))
          return name + ": planes " + std::to_string(leaves_[i].q) + " and " +
                 std::to_string(leaves_[j].q) + " are adjacent";
        if(leaves_[i].B == leaves_[j].B && leaves_[i].cB == leaves_[j].cB)
          return name + ": two planes on one plane of space";
      }
    const auto& L = g_->lines();
    // Developed rectangles of every plane's cells in the centre's raw frame.
    std::vector<std::vector<std::array<EFT, 4>>> rects(leaves_.size() + 1); // [u lo, u hi, v lo, v hi]
    for(const auto& c : cells_of(p_))
      rects[0].push_back({{EFT(L[u_][c.first]), EFT(L[u_][c.first + 1]), EFT(L[v_][c.second]),
                           EFT(L[v_][c.second + 1])}});
    for(std::size_t i = 0; i < leaves_.size(); ++i) {
      const Leaf& f = leaves_[i];
      const int uq = (f.B + 1) % 3, vq = (f.B + 2) % 3;
      for(const auto& c : cells_of(f.q)) {
        std::array<EFT, 2> lo{{0, 0}}, hi{{0, 0}};
        bool first = true;
        for(int a = 0; a < 2; ++a)
          for(int b = 0; b < 2; ++b) {
            std::array<EFT, 3> x{{EFT(0), EFT(0), EFT(0)}};
            x[uq] = EFT(L[uq][c.first + a]);
            x[vq] = EFT(L[vq][c.second + b]);
            x[f.B] = EFT(f.cB) - EFT(f.s0 * f.s1) * (x[A_] - EFT(cA_));
            const std::array<EFT, 2> r{{x[u_], x[v_]}};
            for(int k = 0; k < 2; ++k) {
              if(first || r[k] < lo[k])
                lo[k] = r[k];
              if(first || r[k] > hi[k])
                hi[k] = r[k];
            }
            first = false;
          }
        rects[i + 1].push_back({{lo[0], hi[0], lo[1], hi[1]}});
      }
    }
    for(std::size_t i = 0; i < rects.size(); ++i)
      for(std::size_t j = i + 1; j < rects.size(); ++j)
        for(const auto& r : rects[i])
          for(const auto& t : rects[j])
            if(r[0] < t[1] && t[0] < r[1] && r[2] < t[3] && t[2] < r[3])
              return name + " overlaps itself";
    // Boundary squarelet edges of the region, developed: they meet only at common end points.
    const auto& m = s.mesh();
    const auto pm = s.plane_map();
    std::vector<EK::Segment_2> segs;
    for(auto e : m.edges()) {
      const auto h = m.halfedge(e);
      const bool ia = face_in(m.face(h)), ib = face_in(m.face(m.opposite(h)));
      if(ia == ib)
        continue;
      const std::size_t in = ia ? pm[m.face(h)] : pm[m.face(m.opposite(h))];
      segs.emplace_back(point_in(in, g_->pos(m.source(h))), point_in(in, g_->pos(m.target(h))));
    }
    for(std::size_t i = 0; i < segs.size(); ++i)
      for(std::size_t j = i + 1; j < segs.size(); ++j) {
        if(!CGAL::do_intersect(segs[i], segs[j]))
          continue;
        const auto x = CGAL::intersection(segs[i], segs[j]);
        const EPoint2* pt = boost::get<EPoint2>(&*x);
        const bool at_end = pt != nullptr && (*pt == segs[i].source() || *pt == segs[i].target()) &&
                            (*pt == segs[j].source() || *pt == segs[j].target());
        if(!at_end)
          return name + ": its developed boundary touches itself";
      }
    return std::string();
  }

  // +1 or -1: the orientation of the development from a region plane's raw (u, v) frame to the
  // centre's raw frame.
  int orientation_of(std::size_t plane) const
  {
    for(const Leaf& f : leaves_) {
      if(f.q != plane)
        continue;
      const int uq = (f.B + 1) % 3, vq = (f.B + 2) % 3;
      P3 o{{0, 0, 0}};
      o[f.B] = f.cB;
      o[A_] = cA_ + f.s1;
      P3 eu = o, ev = o;
      eu[uq] += 1;
      ev[vq] += 1;
      const std::array<double, 2> a = raw_on(f, o), b = raw_on(f, eu), c = raw_on(f, ev);
      const double det = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
      return det > 0 ? 1 : -1;
    }
    return 1;
  }

private:
  // Whether the kept cells of two planes share a squarelet edge.
  bool cells_adjacent(std::size_t x, std::size_t y) const
  {
    const auto& m = g_->surface().mesh();
    const auto pm = g_->surface().plane_map();
    for(auto e : m.edges()) {
      const auto h = m.halfedge(e);
      const std::size_t a = pm[m.face(h)], b = pm[m.face(m.opposite(h))];
      if(((a == x && b == y) || (a == y && b == x)) && cell_kept(m.face(h)) &&
         cell_kept(m.face(m.opposite(h))))
        return true;
    }
    return false;
  }

  // The leaf whose plane holds x when the centre's does not (null when x is on the centre's
  // plane of space or on no leaf's).
  const Leaf* leaf_of(const P3& x) const
  {
    if(x[A_] == cA_)
      return nullptr;
    for(const Leaf& f : leaves_) {
      const int uq = (f.B + 1) % 3, vq = (f.B + 2) % 3;
      if(x[f.B] == f.cB && in_2(f.q, EFT(x[uq]), EFT(x[vq])))
        return &f;
    }
    return nullptr;
  }

  std::array<double, 2> raw_on(const Leaf& f, const P3& x) const
  {
    P3 y = x;
    y[f.B] = f.cB - f.s0 * f.s1 * (x[A_] - cA_);
    return {{y[u_], y[v_]}};
  }

  // A point of a given region plane, developed.
  EPoint2 point_in(std::size_t plane, const P3& x) const
  {
    if(plane == p_)
      return EPoint2(x[u_], x[v_]);
    for(const Leaf& f : leaves_)
      if(f.q == plane) {
        std::array<EFT, 3> y{{EFT(x[0]), EFT(x[1]), EFT(x[2])}};
        y[f.B] = EFT(f.cB) - EFT(f.s0 * f.s1) * (EFT(x[A_]) - EFT(cA_));
        return EPoint2(y[u_], y[v_]);
      }
    return EPoint2(x[u_], x[v_]);
  }

  // The region plane holding a developed point: 0 the centre, i + 1 leaf i, -1 none.
  int holder(const std::array<EFT, 2>& r) const
  {
    if(in_2(p_, r[0], r[1]))
      return 0;
    for(std::size_t i = 0; i < leaves_.size(); ++i) {
      const Leaf& f = leaves_[i];
      std::array<EFT, 3> y{{EFT(0), EFT(0), EFT(0)}};
      y[u_] = r[0];
      y[v_] = r[1];
      std::array<EFT, 3> x = y;
      x[A_] = EFT(cA_) + EFT(f.s1 * f.s0) * (EFT(f.cB) - y[f.B]);
      x[f.B] = EFT(f.cB);
      const int uq = (f.B + 1) % 3, vq = (f.B + 2) % 3;
      if(in_2(f.q, x[uq], x[vq]))
        return static_cast<int>(i) + 1;
    }
    return -1;
  }

  template <class Mesh, class Face>
  int face_side(const Mesh& m, Face f, int axis_id, double level) const
  {
    double c = 0;
    for(auto v : vertices_around_face(m.halfedge(f), m))
      c += g_->pos(v)[axis_id] - level;
    return c > 0 ? 1 : (c < 0 ? -1 : 0);
  }

  const Plane_geometry<Surface>* g_ = nullptr;
  std::size_t p_ = 0;
  int A_ = 0, u_ = 1, v_ = 2;
  double cA_ = 0;
  std::map<std::size_t, Cell_set> restriction_;
  std::vector<Leaf> leaves_;
};

} // namespace Patch_layout_impl
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif
