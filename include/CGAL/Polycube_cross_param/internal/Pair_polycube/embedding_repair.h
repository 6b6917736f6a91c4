// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Machinery of Cross_map.h: the quality of one mesh's connectivity embedded on the other mesh
// (issue 6 item 4). Flip check against the other surface's normal, repair of flipped triangles by
// 1-ring averaging on the other mesh's polycube, then smoothing that lets vertices migrate across
// faces (of the polycube and of the mesh); a move is kept only when no incident triangle becomes
// flipped or degenerate and, in the smoothing, when the symmetric Dirichlet energy of the incident
// triangles decreases.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_EMBEDDING_REPAIR_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_EMBEDDING_REPAIR_H

#include <CGAL/Polycube_cross_param/Polycube_map.h>
#include <CGAL/Polycube_cross_param/internal/Distortion_metrics/exact_signs.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {
namespace pair_polycube {

using Epick_point = Exact_predicates_inexact_constructions_kernel::Point_3;
using Epick_vector = Exact_predicates_inexact_constructions_kernel::Vector_3;

// A vertex of the embedded connectivity: its point on the other polycube and where it lies on
// the other mesh.
struct Embedded_vertex
{
  Epick_point on_polycube;
  std::size_t face = 0;
  std::array<double, 3> barycentric{{0, 0, 0}};
  Epick_point point;
};

struct Embedding_counts
{
  std::size_t flipped = 0;    // triangles facing against the other surface
  std::size_t degenerate = 0; // triangles of zero area (collinear corners)
  double energy = 0;          // area-weighted mean symmetric Dirichlet energy of the good triangles
};

struct Embedding_repair_stats
{
  Embedding_counts before, after;
  std::size_t repair_moves = 0;    // accepted 1-ring averaging moves of vertices of bad triangles
  std::size_t smoothing_moves = 0; // accepted smoothing moves
  std::size_t face_changes = 0;    // accepted moves that put a vertex in another face of the other mesh
};

class Embedding_repair
{
public:
  // `triangles`: the connectivity (vertex indices); `points`: its own positions; `vertices`: the
  // embedding; `to`: the polycube map of the other mesh (built on its aligned copy);
  // `face_points` and `face_normals`: the other mesh's faces (own frame), input face order.
  Embedding_repair(const std::vector<std::array<std::size_t, 3>>& triangles, const std::vector<Epick_point>& points,
                   std::vector<Embedded_vertex>& vertices, const Polycube_map& to,
                   const std::vector<std::array<Epick_point, 3>>& face_points,
                   const std::vector<Epick_vector>& face_normals)
      : tris_(triangles), pts_(points), v_(vertices), to_(to), fp_(face_points), fn_(face_normals)
  {
    incident_.assign(v_.size(), {});
    ring_.assign(v_.size(), {});
    double area_s = 0, area_t = 0;
    for(std::size_t t = 0; t < tris_.size(); ++t)
      for(int k = 0; k < 3; ++k) {
        const std::size_t a = tris_[t][std::size_t(k)], b = tris_[t][std::size_t((k + 1) % 3)];
        incident_[a].push_back(t);
        if(std::find(ring_[a].begin(), ring_[a].end(), b) == ring_[a].end())
          ring_[a].push_back(b);
        if(std::find(ring_[b].begin(), ring_[b].end(), a) == ring_[b].end())
          ring_[b].push_back(a);
      }
    for(const auto& t : tris_)
      area_s += std::sqrt(CGAL::squared_area(pts_[t[0]], pts_[t[1]], pts_[t[2]]));
    for(const auto& f : fp_)
      area_t += std::sqrt(CGAL::squared_area(f[0], f[1], f[2]));
    scale_ = area_t > 0 ? std::sqrt(area_s / area_t) : 1.0;
  }

  Embedding_counts counts() const
  {
    Embedding_counts c;
    double wsum = 0;
    for(std::size_t t = 0; t < tris_.size(); ++t) {
      const int s = state(t, v_);
      if(s == 0)
        ++c.degenerate;
      else if(s < 0)
        ++c.flipped;
      else {
        const double a = std::sqrt(CGAL::squared_area(pts_[tris_[t][0]], pts_[tris_[t][1]], pts_[tris_[t][2]]));
        c.energy += a * energy(t, v_);
        wsum += a;
      }
    }
    if(wsum > 0)
      c.energy /= wsum;
    return c;
  }

  Embedding_repair_stats run(std::size_t repair_rounds, std::size_t smoothing_sweeps)
  {
    Embedding_repair_stats st;
    st.before = counts();
    // Repair: vertices of bad triangles (then one more ring per two fruitless rounds) move to the
    // point of the polycube closest to the mean of their neighbours, when that lowers the number
    // of bad triangles around them.
    std::size_t rings = 0;
    for(std::size_t round = 0; round < repair_rounds; ++round) {
      std::vector<char> active(v_.size(), 0);
      bool any = false;
      for(std::size_t t = 0; t < tris_.size(); ++t)
        if(state(t, v_) <= 0) {
          any = true;
          for(std::size_t a : tris_[t])
            active[a] = 1;
        }
      if(!any)
        break;
      for(std::size_t r = 0; r < rings; ++r) {
        std::vector<char> grown = active;
        for(std::size_t a = 0; a < v_.size(); ++a)
          if(active[a])
            for(std::size_t b : ring_[a])
              grown[b] = 1;
        active.swap(grown);
      }
      std::size_t moves = 0;
      for(std::size_t a = 0; a < v_.size(); ++a) {
        if(!active[a])
          continue;
        const std::size_t bad_before = bad_around(a);
        const Embedded_vertex old = v_[a];
        const double e_before = local_energy(a);
        if(!propose(a, 1.0))
          continue;
        const std::size_t bad_after = bad_around(a);
        if(bad_after < bad_before || (bad_after == bad_before && bad_after == 0 && local_energy(a) < e_before)) {
          ++moves;
          if(v_[a].face != old.face)
            ++st.face_changes;
        } else
          v_[a] = old;
      }
      st.repair_moves += moves;
      if(moves == 0 || round % 2 == 1)
        rings = std::min<std::size_t>(rings + (moves == 0 ? 1 : 0), 4);
    }
    // Smoothing: every vertex, a half step towards the mean of its neighbours on the polycube
    // (closest point: across polycube edges, into any face), kept when no incident triangle
    // becomes bad and the energy of the incident triangles decreases.
    for(std::size_t sweep = 0; sweep < smoothing_sweeps; ++sweep) {
      std::size_t moves = 0;
      for(std::size_t a = 0; a < v_.size(); ++a) {
        if(incident_[a].empty())
          continue;
        const std::size_t bad_before = bad_around(a);
        const double e_before = local_energy(a);
        const Embedded_vertex old = v_[a];
        if(!propose(a, 0.5))
          continue;
        if(bad_around(a) <= bad_before && local_energy(a) < e_before) {
          ++moves;
          if(v_[a].face != old.face)
            ++st.face_changes;
        } else
          v_[a] = old;
      }
      st.smoothing_moves += moves;
      if(moves == 0)
        break;
    }
    st.after = counts();
    return st;
  }

private:
  // The reference normal of a triangle: the sum of the unit normals of the faces its vertices lie in.
  Epick_vector reference(std::size_t t, const std::vector<Embedded_vertex>& v) const
  {
    Epick_vector n(0, 0, 0);
    for(std::size_t a : tris_[t])
      n = n + fn_[v[a].face];
    return n;
  }

  // 1 good, 0 degenerate, -1 flipped (exact signs).
  int state(std::size_t t, const std::vector<Embedded_vertex>& v) const
  {
    const Epick_point& q0 = v[tris_[t][0]].point;
    const Epick_point& q1 = v[tris_[t][1]].point;
    const Epick_point& q2 = v[tris_[t][2]].point;
    if(internal::distortion::collinear_3(q0, q1, q2))
      return 0;
    return internal::distortion::sign_against_normal(q0, q1, q2, reference(t, v)) > 0 ? 1 : -1;
  }

  double energy(std::size_t t, const std::vector<Embedded_vertex>& v) const
  {
    const auto& T = tris_[t];
    const auto u = internal::distortion::frame_coordinates(pts_[T[0]], pts_[T[1]], pts_[T[2]]);
    auto w = internal::distortion::frame_coordinates(v[T[0]].point, v[T[1]].point, v[T[2]].point);
    for(double& x : w)
      x *= scale_;
    const auto s = internal::distortion::singular_values(u, w);
    if(!(s[0] > 0) || !(s[1] > 0))
      return std::numeric_limits<double>::infinity();
    return 0.25 * (s[0] * s[0] + s[1] * s[1] + 1 / (s[0] * s[0]) + 1 / (s[1] * s[1]));
  }

  std::size_t bad_around(std::size_t a) const
  {
    std::size_t b = 0;
    for(std::size_t t : incident_[a])
      if(state(t, v_) <= 0)
        ++b;
    return b;
  }

  double local_energy(std::size_t a) const
  {
    double e = 0;
    for(std::size_t t : incident_[a]) {
      const double area = std::sqrt(CGAL::squared_area(pts_[tris_[t][0]], pts_[tris_[t][1]], pts_[tris_[t][2]]));
      e += area * (state(t, v_) > 0 ? energy(t, v_) : 1e30);
    }
    return e;
  }

  // Moves vertex a by `step` towards the mean of its neighbours on the polycube, then onto the
  // polycube and the other mesh; false when it does not move.
  bool propose(std::size_t a, double step)
  {
    if(ring_[a].empty())
      return false;
    double m[3] = {0, 0, 0};
    for(std::size_t b : ring_[a])
      for(int k = 0; k < 3; ++k)
        m[k] += v_[b].on_polycube[k] / double(ring_[a].size());
    const Epick_point& p = v_[a].on_polycube;
    const Epick_point q(p.x() + step * (m[0] - p.x()), p.y() + step * (m[1] - p.y()), p.z() + step * (m[2] - p.z()));
    const Polycube_map_location loc = to_.locate(q);
    Embedded_vertex e;
    e.face = loc.original_face;
    double sum = 0;
    for(int k = 0; k < 3; ++k) {
      e.barycentric[std::size_t(k)] = std::max(0.0, loc.original_barycentric[std::size_t(k)]);
      sum += e.barycentric[std::size_t(k)];
    }
    for(int k = 0; k < 3; ++k)
      e.barycentric[std::size_t(k)] = sum > 0 ? e.barycentric[std::size_t(k)] / sum : 1.0 / 3;
    const auto& t = fp_[e.face];
    e.point = Epick_point(e.barycentric[0] * t[0].x() + e.barycentric[1] * t[1].x() + e.barycentric[2] * t[2].x(),
                          e.barycentric[0] * t[0].y() + e.barycentric[1] * t[1].y() + e.barycentric[2] * t[2].y(),
                          e.barycentric[0] * t[0].z() + e.barycentric[1] * t[1].z() + e.barycentric[2] * t[2].z());
    e.on_polycube = closest_on_polycube(q, loc);
    if(e.point == v_[a].point)
      return false;
    v_[a] = e;
    return true;
  }

  // The point of the polycube that `locate` found (the query projected onto it).
  Epick_point closest_on_polycube(const Epick_point& q, const Polycube_map_location& loc) const
  {
    const auto& img = to_.image();
    const auto& tri = img.triangles[loc.face];
    const auto images = to_.vertex_image_map();
    double x[3] = {0, 0, 0};
    for(int k = 0; k < 3; ++k) {
      const Epick_point& p = images[Polycube_map::Mesh::Vertex_index(static_cast<Polycube_map::Mesh::size_type>(tri[std::size_t(k)]))].point;
      for(int c = 0; c < 3; ++c)
        x[c] += loc.barycentric[std::size_t(k)] * p[c];
    }
    return loc.distance > 0 ? Epick_point(x[0], x[1], x[2]) : q;
  }

  const std::vector<std::array<std::size_t, 3>>& tris_;
  const std::vector<Epick_point>& pts_;
  std::vector<Embedded_vertex>& v_;
  const Polycube_map& to_;
  const std::vector<std::array<Epick_point, 3>>& fp_;
  const std::vector<Epick_vector>& fn_;
  std::vector<std::vector<std::size_t>> incident_;
  std::vector<std::vector<std::size_t>> ring_;
  double scale_ = 1;
};

} // namespace pair_polycube
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_EMBEDDING_REPAIR_H
