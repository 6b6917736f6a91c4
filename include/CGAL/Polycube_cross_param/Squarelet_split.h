// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_SQUARELET_SPLIT_H
#define CGAL_POLYCUBE_CROSS_PARAM_SQUARELET_SPLIT_H

#include <CGAL/Polycube_cross_param/Polycube_surface.h>
#include <CGAL/Polycube_cross_param/Polycube_texture_atlas.h>
#include <CGAL/Polycube_cross_param/Texture_error.h>
#include <CGAL/Polycube_cross_param/Textured_obj_io.h>
#include <CGAL/Polycube_cross_param/internal/Squarelet_frames.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief A triangle of a soup on the polycube, given straight in the unfolded frame of one
squarelet.

Its corners are in the `(s, t)` frame of squarelet `reference`, extended across the squarelet's
edges by unfolding: the unit square `[0,1]^2` is the reference squarelet, `[1,2] x [0,1]` the
neighbour across its side `s = 1` as unfolded about their shared edge, `[1,2] x [1,2]` the
squarelet diagonally across a flat (4-squarelet) vertex, and so on. The triangle is the straight
triangle between its corners in that plane: this is how the polycube map, which is linear on each
mesh triangle in a local unfolding, describes the image of a mesh triangle.
*/
struct Unfolded_triangle
{
  std::array<std::size_t, 3> vertices{{0, 0, 0}};             ///< ids of its vertices in the soup (shared between triangles)
  SM_Face_index reference;                                     ///< the squarelet whose frame `corners` are in
  std::array<std::array<double, 2>, 3> corners{};              ///< its corners in that extended `(s, t)` frame
};

/*!
\brief A vertex of the split soup: an original vertex or a new one on an original triangle.
*/
struct Split_vertex
{
  /// The soup vertex it is, or `std::size_t(-1)` for a new vertex (on a squarelet edge).
  std::size_t source_vertex = (std::numeric_limits<std::size_t>::max)();
  std::size_t triangle = 0;                       ///< an original triangle (index into the soup) it lies on
  std::array<double, 3> barycentric{{1, 0, 0}};   ///< its barycentric coordinates in that triangle
};

/*!
\brief A triangle of the split soup: inside one squarelet.
*/
struct Split_triangle
{
  std::size_t source = 0;                          ///< the original triangle it is part of
  std::array<std::size_t, 3> vertices{{0, 0, 0}};  ///< its vertices, indices into `Squarelet_split::vertices`
  SM_Face_index squarelet;                         ///< the squarelet it lies in
  std::array<Polycube_point, 3> corners{};         ///< its corners as points of that squarelet
};

/*!
\brief The result of `split_along_squarelets()`.
*/
struct Squarelet_split
{
  std::vector<Split_vertex> vertices;     ///< vertices, in order of first appearance
  std::vector<Split_triangle> triangles;  ///< triangles, grouped by original triangle
};

namespace internal {

// An isometry p -> R p + c of the plane.
struct Iso2
{
  double r[2][2] = {{1, 0}, {0, 1}};
  double c[2] = {0, 0};
  Vec2 operator()(const Vec2& p) const
  {
    return {{r[0][0] * p[0] + r[0][1] * p[1] + c[0], r[1][0] * p[0] + r[1][1] * p[1] + c[1]}};
  }
  Vec2 rotate(const Vec2& d) const { return {{r[0][0] * d[0] + r[0][1] * d[1], r[1][0] * d[0] + r[1][1] * d[1]}}; }
  bool same(const Iso2& o, double tol) const
  {
    for(int i = 0; i < 2; ++i) {
      if(std::fabs(c[i] - o.c[i]) > tol)
        return false;
      for(int j = 0; j < 2; ++j)
        if(std::fabs(r[i][j] - o.r[i][j]) > tol)
          return false;
    }
    return true;
  }
};

// The isometry of Side_map::to_neighbour composed after t.
inline Iso2 then_cross(const Iso2& t, const Side_map& sm)
{
  Iso2 s;
  for(int i = 0; i < 2; ++i)
    for(int j = 0; j < 2; ++j)
      s.r[i][j] = sm.eb[static_cast<std::size_t>(i)] * sm.ea[static_cast<std::size_t>(j)] +
                  sm.nb[static_cast<std::size_t>(i)] * sm.na[static_cast<std::size_t>(j)];
  for(int i = 0; i < 2; ++i)
    s.c[i] = sm.b0[static_cast<std::size_t>(i)] - s.r[i][0] * sm.a0[0] - s.r[i][1] * sm.a0[1];
  Iso2 out;
  for(int i = 0; i < 2; ++i) {
    for(int j = 0; j < 2; ++j)
      out.r[i][j] = s.r[i][0] * t.r[0][j] + s.r[i][1] * t.r[1][j];
    out.c[i] = s.r[i][0] * t.c[0] + s.r[i][1] * t.c[1] + s.c[i];
  }
  return out;
}

struct Clip_vertex
{
  Vec2 p;
  std::array<double, 3> w;
};

// Sutherland-Hodgman against the half-plane sign * (p[axis] - value) >= 0; the new vertices
// get exactly `value` as coordinate.
inline std::vector<Clip_vertex> clip(const std::vector<Clip_vertex>& poly, int axis, double value, double sign)
{
  std::vector<Clip_vertex> out;
  const std::size_t n = poly.size();
  for(std::size_t k = 0; k < n; ++k) {
    const Clip_vertex& a = poly[k];
    const Clip_vertex& b = poly[(k + 1) % n];
    const double fa = sign * (a.p[static_cast<std::size_t>(axis)] - value);
    const double fb = sign * (b.p[static_cast<std::size_t>(axis)] - value);
    if(fa >= 0)
      out.push_back(a);
    if((fa >= 0) != (fb >= 0)) {
      const double l = fa / (fa - fb);
      Clip_vertex x;
      for(int i = 0; i < 2; ++i)
        x.p[static_cast<std::size_t>(i)] = a.p[static_cast<std::size_t>(i)] + l * (b.p[static_cast<std::size_t>(i)] - a.p[static_cast<std::size_t>(i)]);
      x.p[static_cast<std::size_t>(axis)] = value;
      for(std::size_t i = 0; i < 3; ++i)
        x.w[i] = (a.w[i] == 0 && b.w[i] == 0) ? 0.0 : a.w[i] + l * (b.w[i] - a.w[i]);
      out.push_back(x);
    }
  }
  // Drop repeated vertices (a vertex on the line is kept and also produced as an intersection).
  std::vector<Clip_vertex> dedup;
  for(const Clip_vertex& v : out)
    if(dedup.empty() || std::fabs(v.p[0] - dedup.back().p[0]) > 1e-15 || std::fabs(v.p[1] - dedup.back().p[1]) > 1e-15)
      dedup.push_back(v);
  while(dedup.size() > 1 && std::fabs(dedup.front().p[0] - dedup.back().p[0]) <= 1e-15 &&
        std::fabs(dedup.front().p[1] - dedup.back().p[1]) <= 1e-15)
    dedup.pop_back();
  return dedup;
}

inline double signed_area(const std::vector<Clip_vertex>& poly)
{
  double a = 0;
  for(std::size_t k = 0; k < poly.size(); ++k) {
    const Vec2& p = poly[k].p;
    const Vec2& q = poly[(k + 1) % poly.size()].p;
    a += p[0] * q[1] - p[1] * q[0];
  }
  return 0.5 * a;
}

// Length of the part of the segment {p[axis] = value, other in [lo, hi]} inside the triangle.
inline double overlap_on_line(const std::array<Vec2, 3>& tri, int axis, double value, double lo, double hi)
{
  const int other = 1 - axis;
  double mn = std::numeric_limits<double>::infinity(), mx = -mn;
  for(int k = 0; k < 3; ++k) {
    const Vec2& a = tri[static_cast<std::size_t>(k)];
    const Vec2& b = tri[static_cast<std::size_t>((k + 1) % 3)];
    const double fa = a[static_cast<std::size_t>(axis)] - value, fb = b[static_cast<std::size_t>(axis)] - value;
    if(fa == 0) {
      mn = (std::min)(mn, a[static_cast<std::size_t>(other)]);
      mx = (std::max)(mx, a[static_cast<std::size_t>(other)]);
    }
    if((fa < 0 && fb > 0) || (fa > 0 && fb < 0)) {
      const double l = fa / (fa - fb);
      const double x = a[static_cast<std::size_t>(other)] + l * (b[static_cast<std::size_t>(other)] - a[static_cast<std::size_t>(other)]);
      mn = (std::min)(mn, x);
      mx = (std::max)(mx, x);
    }
  }
  return (std::min)(mx, hi) - (std::max)(mn, lo);
}

} // namespace internal

namespace internal {

template <class GeomTraits>
Squarelet_split split_with_frames(const Squarelet_frames<GeomTraits>& frames,
                                  const std::vector<Unfolded_triangle>& triangles)
{
  using face_descriptor = typename Polycube_surface<GeomTraits>::face_descriptor;
  const Polycube_surface<GeomTraits>& surface = frames.surface();
  Squarelet_split out;
  const std::size_t none = (std::numeric_limits<std::size_t>::max)();
  std::unordered_map<std::size_t, std::size_t> of_source;
  struct Pair_hash
  {
    std::size_t operator()(const std::pair<std::size_t, std::size_t>& p) const
    {
      return std::hash<std::size_t>()(p.first) ^ (std::hash<std::size_t>()(p.second) * 0x9E3779B97F4A7C15ull);
    }
  };
  std::unordered_map<std::pair<std::size_t, std::size_t>, std::vector<std::pair<double, std::size_t>>, Pair_hash> on_edge;

  for(std::size_t ti = 0; ti < triangles.size(); ++ti) {
    const Unfolded_triangle& T = triangles[ti];
    const std::string name = "triangle " + std::to_string(ti);
    if(!(static_cast<std::size_t>(T.reference) < surface.number_of_squarelets()))
      throw Texture_error(Texture_error_code::invalid_triangle, name + ": unknown reference squarelet");
    std::array<Vec2, 3> P;
    for(std::size_t k = 0; k < 3; ++k) {
      P[k] = T.corners[k];
      if(!std::isfinite(P[k][0]) || !std::isfinite(P[k][1]))
        throw Texture_error(Texture_error_code::invalid_triangle, name + ": non-finite corner");
    }
    const double tri_area =
      0.5 * ((P[1][0] - P[0][0]) * (P[2][1] - P[0][1]) - (P[1][1] - P[0][1]) * (P[2][0] - P[0][0]));

    // Pieces per grid cell.
    std::array<int, 2> lo, hi;
    for(std::size_t a = 0; a < 2; ++a) {
      const double mn = (std::min)({P[0][a], P[1][a], P[2][a]}), mx = (std::max)({P[0][a], P[1][a], P[2][a]});
      lo[a] = static_cast<int>(std::floor(mn));
      hi[a] = (std::max)(lo[a], static_cast<int>(std::ceil(mx)) - 1);
    }
    std::map<std::array<int, 2>, std::vector<Clip_vertex>> pieces;
    std::vector<Clip_vertex> tri(3);
    for(std::size_t k = 0; k < 3; ++k) {
      tri[k].p = P[k];
      tri[k].w = {{0, 0, 0}};
      tri[k].w[k] = 1;
    }
    if(std::fabs(tri_area) == 0) {
      // Degenerate: keep it whole, in the cell of its first corner.
      pieces[{{lo[0], lo[1]}}] = tri;
    } else {
      for(int m = lo[0]; m <= hi[0]; ++m)
        for(int n = lo[1]; n <= hi[1]; ++n) {
          std::vector<Clip_vertex> poly = clip(tri, 0, m, 1);
          if(poly.size() >= 3) poly = clip(poly, 0, m + 1, -1);
          if(poly.size() >= 3) poly = clip(poly, 1, n, 1);
          if(poly.size() >= 3) poly = clip(poly, 1, n + 1, -1);
          if(poly.size() >= 3 && std::fabs(signed_area(poly)) > 1e-12 * std::fabs(tri_area))
            pieces[{{m, n}}] = poly;
        }
    }

    // Squarelet and frame of each cell. First the covered cell nearest to the reference cell
    // (the reference itself if the triangle covers it; else at most two squarelet edges away,
    // breadth-first), then breadth-first over the covered cells, crossing only the squarelet
    // edges the triangle itself crosses: around a cone vertex the triangle does not contain,
    // this is the unfolding of the triangle, whichever way the reference lies.
    static const int dirs[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
    using Cell_frame = std::pair<face_descriptor, Iso2>;
    auto step = [&](const Cell_frame& here, int d) -> Cell_frame {
      // The side of the current squarelet the step leaves through, then across it.
      const Vec2 dir = here.second.rotate({{double(dirs[d][0]), double(dirs[d][1])}});
      int side = 0;
      for(int k = 0; k < 4; ++k) {
        const Vec2 nrm = outward_normal(k);
        if(std::fabs(nrm[0] - dir[0]) < 1e-9 && std::fabs(nrm[1] - dir[1]) < 1e-9)
          side = k;
      }
      const Side_map& sm = frames.side(here.first, side);
      return Cell_frame(sm.neighbour, then_cross(here.second, sm));
    };
    std::map<std::array<int, 2>, Cell_frame> cell_of;
    std::array<int, 2> seed{{0, 0}};
    Cell_frame seed_frame(T.reference, Iso2());
    if(pieces.count(seed) == 0) {
      std::map<std::array<int, 2>, std::pair<Cell_frame, int>> reach;
      std::deque<std::array<int, 2>> queue{seed};
      reach.emplace(seed, std::make_pair(seed_frame, 0));
      bool found = false;
      while(!queue.empty() && !found) {
        const std::array<int, 2> c = queue.front();
        queue.pop_front();
        const std::pair<Cell_frame, int> here = reach.at(c);
        if(here.second >= 2)
          continue;
        for(int d = 0; d < 4 && !found; ++d) {
          const std::array<int, 2> nc{{c[0] + dirs[d][0], c[1] + dirs[d][1]}};
          if(reach.count(nc))
            continue;
          reach.emplace(nc, std::make_pair(step(here.first, d), here.second + 1));
          if(pieces.count(nc)) {
            seed = nc;
            seed_frame = reach.at(nc).first;
            found = true;
          }
          queue.push_back(nc);
        }
      }
      if(!found)
        throw Texture_error(Texture_error_code::not_unfoldable, name + " lies too far from its reference squarelet");
    }
    cell_of[seed] = seed_frame;
    std::deque<std::array<int, 2>> queue{seed};
    while(!queue.empty()) {
      const std::array<int, 2> c = queue.front();
      queue.pop_front();
      const Cell_frame here = cell_of.at(c);
      for(int d = 0; d < 4; ++d) {
        const std::array<int, 2> nc{{c[0] + dirs[d][0], c[1] + dirs[d][1]}};
        if(pieces.count(nc) == 0)
          continue;
        // The segment shared by the two cells: on the line s = value (steps along s) or t = value.
        const int axis = dirs[d][0] != 0 ? 0 : 1;
        const double value = axis == 0 ? (std::max)(c[0], nc[0]) : (std::max)(c[1], nc[1]);
        const double lo_o = axis == 0 ? c[1] : c[0];
        if(overlap_on_line(P, axis, value, lo_o, lo_o + 1) <= 1e-12)
          continue;
        const Cell_frame there = step(here, d);
        auto it = cell_of.find(nc);
        if(it == cell_of.end()) {
          cell_of[nc] = there;
          queue.push_back(nc);
        } else if(it->second.first != there.first || !it->second.second.same(there.second, 1e-9)) {
          throw Texture_error(Texture_error_code::not_unfoldable,
                              name + " covers a polycube corner (cells around it disagree)");
        }
      }
    }

    // Vertices of the split soup.
    auto vertex_of = [&](const Clip_vertex& v) -> std::size_t {
      std::array<double, 3> w = v.w;
      for(double& x : w)
        if(std::fabs(x) < 1e-12)
          x = 0;
      const double sum = w[0] + w[1] + w[2];
      for(double& x : w)
        x /= sum;
      int zeros = 0, nonzero = -1;
      for(int k = 0; k < 3; ++k)
        if(w[static_cast<std::size_t>(k)] == 0)
          ++zeros;
        else
          nonzero = k;
      if(zeros == 2) {
        const std::size_t id = T.vertices[static_cast<std::size_t>(nonzero)];
        auto it = of_source.find(id);
        if(it != of_source.end())
          return it->second;
        Split_vertex sv;
        sv.source_vertex = id;
        sv.triangle = ti;
        sv.barycentric = {{0, 0, 0}};
        sv.barycentric[static_cast<std::size_t>(nonzero)] = 1;
        out.vertices.push_back(sv);
        of_source.emplace(id, out.vertices.size() - 1);
        return out.vertices.size() - 1;
      }
      Split_vertex sv;
      sv.source_vertex = none;
      sv.triangle = ti;
      sv.barycentric = w;
      if(zeros == 1) {
        int k1 = -1, k2 = -1;
        for(int k = 0; k < 3; ++k)
          if(w[static_cast<std::size_t>(k)] != 0)
            (k1 < 0 ? k1 : k2) = k;
        std::size_t a = T.vertices[static_cast<std::size_t>(k1)], b = T.vertices[static_cast<std::size_t>(k2)];
        double lambda = w[static_cast<std::size_t>(k2)] / (w[static_cast<std::size_t>(k1)] + w[static_cast<std::size_t>(k2)]);
        if(b < a) {
          std::swap(a, b);
          lambda = 1 - lambda;
        }
        std::vector<std::pair<double, std::size_t>>& list = on_edge[{a, b}];
        for(const std::pair<double, std::size_t>& e : list)
          if(std::fabs(e.first - lambda) < 1e-9)
            return e.second;
        out.vertices.push_back(sv);
        list.emplace_back(lambda, out.vertices.size() - 1);
        return out.vertices.size() - 1;
      }
      // Inside the triangle: shared only between the pieces of this triangle.
      for(std::size_t k = out.vertices.size(); k-- > 0;) {
        const Split_vertex& o = out.vertices[k];
        if(o.triangle != ti)
          break;
        if(o.source_vertex == none && std::fabs(o.barycentric[0] - w[0]) < 1e-12 &&
           std::fabs(o.barycentric[1] - w[1]) < 1e-12 && std::fabs(o.barycentric[2] - w[2]) < 1e-12)
          return k;
      }
      out.vertices.push_back(sv);
      return out.vertices.size() - 1;
    };

    for(const auto& [cell, poly] : pieces) {
      auto it = cell_of.find(cell);
      if(it == cell_of.end())
        throw Texture_error(Texture_error_code::not_unfoldable, name + ": a piece is not connected to the others");
      const face_descriptor f = it->second.first;
      const Iso2& iso = it->second.second;
      std::vector<std::size_t> ids;
      std::vector<Polycube_point> pts;
      for(const Clip_vertex& v : poly) {
        ids.push_back(vertex_of(v));
        const Vec2 local = iso({{v.p[0], v.p[1]}});
        Polycube_point q;
        q.squarelet = f;
        q.s = std::clamp(local[0], 0.0, 1.0);
        q.t = std::clamp(local[1], 0.0, 1.0);
        pts.push_back(q);
      }
      for(std::size_t k = 1; k + 1 < poly.size(); ++k) {
        Split_triangle st;
        st.source = ti;
        st.vertices = {{ids[0], ids[k], ids[k + 1]}};
        st.squarelet = f;
        st.corners = {{pts[0], pts[k], pts[k + 1]}};
        out.triangles.push_back(st);
      }
    }
  }
  return out;
}

template <class GeomTraits>
std::array<double, 2> unfold_point_with_frames(const Squarelet_frames<GeomTraits>& frames, SM_Face_index reference,
                                               const Polycube_point& q)
{
  if(q.squarelet == reference)
    return {{q.s, q.t}};
  const Vec2 p{{q.s, q.t}};
  for(int a = 0; a < 4; ++a)
    if(frames.side(reference, a).neighbour == q.squarelet)
      return frames.side(reference, a).from_neighbour(p);
  std::optional<Vec2> found;
  for(int a = 0; a < 4; ++a) {
    const Side_map& sa = frames.side(reference, a);
    for(int b = 0; b < 4; ++b) {
      if(b == sa.neighbour_side)
        continue;
      const Side_map& sb = frames.side(sa.neighbour, b);
      if(sb.neighbour != q.squarelet)
        continue;
      const Vec2 x = sa.from_neighbour(sb.from_neighbour(p));
      if(found && (std::fabs((*found)[0] - x[0]) > 1e-9 || std::fabs((*found)[1] - x[1]) > 1e-9))
        throw Texture_error(Texture_error_code::not_unfoldable,
                            "squarelet " + std::to_string(static_cast<std::size_t>(q.squarelet)) +
                              " is reached around a polycube corner from squarelet " +
                              std::to_string(static_cast<std::size_t>(reference)));
      found = x;
    }
  }
  if(!found)
    throw Texture_error(Texture_error_code::not_unfoldable,
                        "squarelet " + std::to_string(static_cast<std::size_t>(q.squarelet)) +
                          " is not within two edges of squarelet " + std::to_string(static_cast<std::size_t>(reference)));
  return *found;
}

template <class GeomTraits>
Unfolded_triangle unfold_triangle_with_frames(const Squarelet_frames<GeomTraits>& frames,
                                              const std::array<std::size_t, 3>& vertices,
                                              const std::array<Polycube_point, 3>& points)
{
  std::optional<Unfolded_triangle> best;
  double best_perimeter = std::numeric_limits<double>::infinity();
  for(std::size_t r = 0; r < 3; ++r) {
    Unfolded_triangle t;
    t.vertices = vertices;
    t.reference = points[r].squarelet;
    try {
      for(std::size_t k = 0; k < 3; ++k)
        t.corners[k] = unfold_point_with_frames(frames, t.reference, points[k]);
    } catch(const Texture_error&) {
      continue;
    }
    double per = 0;
    for(std::size_t k = 0; k < 3; ++k)
      per += std::hypot(t.corners[k][0] - t.corners[(k + 1) % 3][0], t.corners[k][1] - t.corners[(k + 1) % 3][1]);
    if(per < best_perimeter - 1e-12) {
      best_perimeter = per;
      best = t;
    }
  }
  if(!best)
    throw Texture_error(Texture_error_code::not_unfoldable, "the three points are not within two squarelet edges of one another");
  return *best;
}

} // namespace internal

/*!
\brief Unfolds points and triangles into squarelet frames and splits triangle soups along the
squarelet edges, with the squarelets' frames and adjacency computed once: use it when calling
`unfold_point()`, `unfold_triangle()` or `split_along_squarelets()` many times (the free
functions compute them at each call, in time linear in the number of squarelets).

It keeps a pointer to the surface, which must outlive it.
\tparam GeomTraits the kernel of the polycube surface
*/
template <class GeomTraits = Exact_predicates_inexact_constructions_kernel>
class Squarelet_unfolder
{
public:
  /// The polycube surface type.
  using Surface = Polycube_surface<GeomTraits>;

  /*!
  \brief precomputes the frames and adjacency of the squarelets of a surface.
  \param surface the polycube surface
  */
  explicit Squarelet_unfolder(const Surface& surface) : frames_(surface) {}

  /// \return the polycube surface.
  const Surface& surface() const { return frames_.surface(); }

  /*!
  \brief does what the free function `unfold_point()` does.
  \param reference the squarelet whose extended frame is wanted
  \param q a point on the polycube near `reference`
  \return its coordinates in the extended frame of `reference`
  \throws Texture_error `not_unfoldable`
  */
  std::array<double, 2> unfold_point(SM_Face_index reference, const Polycube_point& q) const
  {
    return internal::unfold_point_with_frames(frames_, reference, q);
  }

  /*!
  \brief does what the free function `unfold_triangle()` does.
  \param vertices the soup ids of the three vertices
  \param points their points on the polycube
  \return the triangle
  \throws Texture_error `not_unfoldable`
  */
  Unfolded_triangle unfold_triangle(const std::array<std::size_t, 3>& vertices,
                                    const std::array<Polycube_point, 3>& points) const
  {
    return internal::unfold_triangle_with_frames(frames_, vertices, points);
  }

  /*!
  \brief does what the free function `split_along_squarelets()` does.
  \param triangles the soup
  \return the split soup
  \throws Texture_error `invalid_triangle`, `not_unfoldable`
  */
  Squarelet_split split(const std::vector<Unfolded_triangle>& triangles) const
  {
    return internal::split_with_frames(frames_, triangles);
  }

private:
  internal::Squarelet_frames<GeomTraits> frames_;
};

/*!
\brief splits a triangle soup on the polycube along the squarelet edges, so that each resulting
triangle lies in one squarelet (and has its texture coordinates in one tile of a
`Polycube_texture_atlas`).

Each triangle is clipped against the unit grid of its unfolded frame; each piece (a convex
polygon in one grid cell, fan-triangulated) is assigned the squarelet reached from the reference
squarelet by crossing, cell by cell, the squarelet edges the triangle itself crosses, and its
corners are expressed in that squarelet's own frame. When the triangle does not cover the
reference squarelet, the walk starts from the covered cell nearest to it (at most two squarelet
edges away). Vertices are shared: original vertices by
their soup id, new vertices on an original edge by the edge (its two soup vertex ids) and their
position along it, so a soup without T-junctions gives a split soup without T-junctions; new
vertices inside a triangle (squarelet corners it covers) belong to that triangle only. Pieces
keep the orientation of their triangle, and pieces of area below 1e-12 times their triangle's
are dropped.

\tparam GeomTraits the kernel of the polycube surface
\param surface the polycube surface
\param triangles the soup (`Unfolded_triangle::reference` a squarelet of `surface`)
\return the split soup; the 3D position of a split vertex on the mesh the soup comes from is the
        barycentric combination of its triangle's vertices
\throws Texture_error `invalid_triangle` for an unknown squarelet or non-finite coordinates,
        `not_unfoldable` when the unfolded triangle covers a polycube corner (a cone vertex: the
        cells around it cannot be assigned consistently) or lies too far from its reference
*/
template <class GeomTraits>
Squarelet_split split_along_squarelets(const Polycube_surface<GeomTraits>& surface,
                                       const std::vector<Unfolded_triangle>& triangles)
{
  return internal::split_with_frames(internal::Squarelet_frames<GeomTraits>(surface), triangles);
}

/*!
\brief expresses a point on the polycube in the unfolded frame of a squarelet (see
`Unfolded_triangle`).
\tparam GeomTraits the kernel of the polycube surface
\param surface the polycube surface
\param reference the squarelet whose extended frame is wanted
\param q a point on the same squarelet, on a squarelet sharing an edge with it, or on one
       reached through two squarelet edges when all the ways to do so agree (a squarelet across a
       flat vertex, or two squarelets further in a straight line)
\return its `(s, t)` coordinates in the extended frame of `reference`
\throws Texture_error `not_unfoldable` when `q` is farther, or the ways disagree (around a
        polycube corner)
*/
template <class GeomTraits>
std::array<double, 2> unfold_point(const Polycube_surface<GeomTraits>& surface, SM_Face_index reference,
                                   const Polycube_point& q)
{
  return internal::unfold_point_with_frames(internal::Squarelet_frames<GeomTraits>(surface), reference, q);
}

/*!
\brief makes an `Unfolded_triangle` from three points on the polycube, in the frame of one of
their squarelets (the first for which `unfold_point()` succeeds for the other two, preferring
the smallest unfolded perimeter).
\tparam GeomTraits the kernel of the polycube surface
\param surface the polycube surface
\param vertices the soup ids of the three vertices
\param points their points on the polycube, in the triangle's orientation
\return the triangle
\throws Texture_error `not_unfoldable` if no squarelet of the three works
*/
template <class GeomTraits>
Unfolded_triangle unfold_triangle(const Polycube_surface<GeomTraits>& surface, const std::array<std::size_t, 3>& vertices,
                                  const std::array<Polycube_point, 3>& points)
{
  return internal::unfold_triangle_with_frames(internal::Squarelet_frames<GeomTraits>(surface), vertices, points);
}

/*!
\brief builds the textured mesh of a split soup: positions from the original mesh, texture
coordinates from the atlas (one per corner), ready for `write_textured_obj()`.
\tparam GeomTraits the kernel of the polycube surface
\tparam Point a point type with `x()`, `y()`, `z()` (the original mesh's vertices)
\param split the result of `split_along_squarelets()` on `triangles`
\param triangles the soup that was split
\param positions the positions of the soup's vertices on the original mesh, indexed by soup id
\param atlas the texture atlas of the polycube the soup is on
\param texture the image file name to put in the MTL file
\return the mesh; its vertices are those of `split`, its `uvs` one per triangle corner
\throws Texture_error `invalid_triangle` if a soup vertex id is not an index of `positions`
*/
template <class GeomTraits, class Point>
Textured_mesh make_textured_mesh(const Squarelet_split& split, const std::vector<Unfolded_triangle>& triangles,
                                 const std::vector<Point>& positions, const Polycube_texture_atlas<GeomTraits>& atlas,
                                 const std::string& texture)
{
  Textured_mesh m;
  m.texture = texture;
  m.positions.reserve(split.vertices.size());
  for(const Split_vertex& v : split.vertices) {
    std::array<double, 3> p{{0, 0, 0}};
    for(std::size_t k = 0; k < 3; ++k) {
      const std::size_t id = triangles.at(v.triangle).vertices[k];
      if(id >= positions.size())
        throw Texture_error(Texture_error_code::invalid_triangle, "vertex id " + std::to_string(id) + " has no position");
      const Point& x = positions[id];
      p[0] += v.barycentric[k] * CGAL::to_double(x.x());
      p[1] += v.barycentric[k] * CGAL::to_double(x.y());
      p[2] += v.barycentric[k] * CGAL::to_double(x.z());
    }
    m.positions.push_back(p);
  }
  for(const Split_triangle& t : split.triangles) {
    std::array<std::size_t, 3> uv;
    for(std::size_t k = 0; k < 3; ++k) {
      m.uvs.push_back(atlas.uv(t.corners[k]));
      uv[k] = m.uvs.size() - 1;
    }
    m.triangles.push_back(t.vertices);
    m.uv_triangles.push_back(uv);
  }
  return m;
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_SQUARELET_SPLIT_H
