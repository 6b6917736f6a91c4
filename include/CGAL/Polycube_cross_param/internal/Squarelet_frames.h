// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The (s, t) frames of the squarelets of a Polycube_surface and how they fit together: for each
// side of each squarelet, the neighbour across it and the isometry between the squarelet's frame
// extended across that side and the neighbour's own frame (the unfolding of the two squarelets
// into one plane, whether they are coplanar or meet at a convex or concave polycube edge).
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_SQUARELET_FRAMES_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_SQUARELET_FRAMES_H

#include <CGAL/Polycube_cross_param/Polycube_surface.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {

using Vec2 = std::array<double, 2>;

inline double dot2(const Vec2& a, const Vec2& b) { return a[0] * b[0] + a[1] * b[1]; }

// Sides of the unit (s, t) square: 0: s = 0, 1: s = 1, 2: t = 0, 3: t = 1.
inline Vec2 outward_normal(int side)
{
  static const Vec2 n[4] = {{{-1, 0}}, {{1, 0}}, {{0, -1}}, {{0, 1}}};
  return n[side];
}

inline int side_of(const std::array<int, 2>& p, const std::array<int, 2>& q)
{
  if(p[0] == q[0])
    return p[0] == 0 ? 0 : 1;
  return p[1] == 0 ? 2 : 3;
}

// The isometry between squarelet A's frame extended across one side and neighbour B's frame.
struct Side_map
{
  SM_Face_index neighbour;
  int neighbour_side = 0;
  Vec2 a0{{0, 0}}, ea{{0, 0}}, na{{0, 0}}; // A: edge start, edge direction, outward normal
  Vec2 b0{{0, 0}}, eb{{0, 0}}, nb{{0, 0}}; // B: same start, same direction, inward normal

  Vec2 to_neighbour(const Vec2& q) const
  {
    const Vec2 d{{q[0] - a0[0], q[1] - a0[1]}};
    const double x = dot2(d, ea), y = dot2(d, na);
    return {{b0[0] + x * eb[0] + y * nb[0], b0[1] + x * eb[1] + y * nb[1]}};
  }
  Vec2 from_neighbour(const Vec2& p) const
  {
    const Vec2 d{{p[0] - b0[0], p[1] - b0[1]}};
    const double x = dot2(d, eb), y = dot2(d, nb);
    return {{a0[0] + x * ea[0] + y * na[0], a0[1] + x * ea[1] + y * na[1]}};
  }
};

template <class GeomTraits>
class Squarelet_frames
{
public:
  using Surface = Polycube_surface<GeomTraits>;
  using Mesh = typename Surface::Mesh;
  using face_descriptor = typename Surface::face_descriptor;
  using vertex_descriptor = typename Surface::vertex_descriptor;
  using halfedge_descriptor = typename Surface::halfedge_descriptor;

  explicit Squarelet_frames(const Surface& s) : surface_(&s)
  {
    const Mesh& m = s.mesh();
    sides_.resize(m.number_of_faces());
    origin_.resize(m.number_of_faces());
    du_.resize(m.number_of_faces());
    dv_.resize(m.number_of_faces());
    const Polycube& pc = s.polycube();
    for(face_descriptor f : m.faces()) {
      const int a = s.normal_axis_map()[f], u = (a + 1) % 3, v = (a + 2) % 3;
      const Cell g = s.lower_grid_vertex(f);
      std::array<double, 3> o{{0, 0, 0}}, eu{{0, 0, 0}}, ev{{0, 0, 0}};
      for(int k = 0; k < 3; ++k)
        o[k] = pc.grid_line(k, g[k]);
      eu[u] = pc.grid_line(u, g[u] + 1) - pc.grid_line(u, g[u]);
      ev[v] = pc.grid_line(v, g[v] + 1) - pc.grid_line(v, g[v]);
      origin_[f] = o;
      du_[f] = eu;
      dv_[f] = ev;
      for(halfedge_descriptor h : halfedges_around_face(m.halfedge(f), m)) {
        const std::array<int, 2> p = corner(f, m.source(h)), q = corner(f, m.target(h));
        const int side = side_of(p, q);
        const face_descriptor b = m.face(m.opposite(h));
        const std::array<int, 2> pb = corner(b, m.source(h)), qb = corner(b, m.target(h));
        Side_map& sm = sides_[f][static_cast<std::size_t>(side)];
        sm.neighbour = b;
        sm.neighbour_side = side_of(pb, qb);
        sm.a0 = {{double(p[0]), double(p[1])}};
        sm.ea = {{double(q[0] - p[0]), double(q[1] - p[1])}};
        sm.na = outward_normal(side);
        sm.b0 = {{double(pb[0]), double(pb[1])}};
        sm.eb = {{double(qb[0] - pb[0]), double(qb[1] - pb[1])}};
        const Vec2 nbo = outward_normal(sm.neighbour_side);
        sm.nb = {{-nbo[0], -nbo[1]}};
      }
    }
  }

  const Surface& surface() const { return *surface_; }

  // Local (s, t) corner coordinates (0 or 1 each) of a vertex of squarelet f.
  std::array<int, 2> corner(face_descriptor f, vertex_descriptor w) const
  {
    const int a = surface_->normal_axis_map()[f], u = (a + 1) % 3, v = (a + 2) % 3;
    const Cell g = surface_->lower_grid_vertex(f), gw = surface_->grid_vertex_map()[w];
    return {{gw[u] - g[u], gw[v] - g[v]}};
  }

  const Side_map& side(face_descriptor f, int side) const { return sides_[f][static_cast<std::size_t>(side)]; }

  // The vertex of f at local corner (cs, ct) and a halfedge of f pointing to it.
  halfedge_descriptor halfedge_to_corner(face_descriptor f, int cs, int ct) const
  {
    const Mesh& m = surface_->mesh();
    for(halfedge_descriptor h : halfedges_around_face(m.halfedge(f), m)) {
      const std::array<int, 2> c = corner(f, m.target(h));
      if(c[0] == cs && c[1] == ct)
        return h;
    }
    return halfedge_descriptor();
  }

  std::array<double, 3> position(face_descriptor f, double s, double t) const
  {
    const std::array<double, 3>& o = origin_[f];
    const std::array<double, 3>& a = du_[f];
    const std::array<double, 3>& b = dv_[f];
    return {{o[0] + s * a[0] + t * b[0], o[1] + s * a[1] + t * b[1], o[2] + s * a[2] + t * b[2]}};
  }

  // Follows a point given in f's frame, extended across its sides, into the squarelet it lies
  // in, crossing at most `max_steps` squarelet edges (through a side the point is beyond).
  // Returns the squarelet and the local coordinates, or nothing if more steps would be needed.
  std::optional<std::pair<face_descriptor, Vec2>> follow(face_descriptor f, Vec2 q, int max_steps = 2,
                                                         double tol = 1e-12) const
  {
    for(int step = 0;; ++step) {
      double worst = tol;
      int side = -1;
      const double over[4] = {-q[0], q[0] - 1, -q[1], q[1] - 1};
      for(int k = 0; k < 4; ++k)
        if(over[k] > worst) {
          worst = over[k];
          side = k;
        }
      if(side < 0)
        return std::make_pair(f, q);
      if(step == max_steps)
        return std::nullopt;
      const Side_map& sm = sides_[f][static_cast<std::size_t>(side)];
      q = sm.to_neighbour(q);
      f = sm.neighbour;
    }
  }

private:
  const Surface* surface_;
  std::vector<std::array<Side_map, 4>> sides_;
  std::vector<std::array<double, 3>> origin_, du_, dv_;
};

} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_SQUARELET_FRAMES_H
