// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Machinery of Cross_map.h: the quality of one mesh's connectivity embedded on the other mesh
// (issue 6 item 4). Flip check against the other surface's normal, repair of flipped triangles by
// 1-ring averaging (candidate positions: steps towards the neighbours' mean on the other mesh's
// polycube, towards the point of the other mesh nearest to the neighbours' mean there, towards
// the incident triangles' centroids; the best kept when it lowers the number of bad triangles
// around the vertex, then how deeply they are flipped, then the energy), a region relaxation for
// the bad triangles left (a Tutte embedding of the k-ring around each, the next ring fixed, with the
// mean-value weights of the connectivity's own geometry), then smoothing that lets
// vertices migrate across faces (of the polycube and of the mesh); a smoothing move is kept only
// when no incident triangle becomes bad and the symmetric Dirichlet energy of the incident
// triangles decreases. Every position is a point of the other polycube mapped down by the
// inverse of its polycube map (what `Polycube_map::locate()` gives, found chart by chart in the
// charts' flat frames by `Chart_locator`), so vertices stay on the other mesh. A vertex whose
// neighbourhood did not change since it last found no better position is not tried again (the
// same candidates would score the same). Last, the bad triangles left are untangled (a descent of
// the untangling energy of Garanzha et al. 2021, vertex by vertex, around them) and the whole
// embedding relaxed injectively (a descent of the symmetric Dirichlet energy, infinite on a bad
// triangle, so that its line search keeps every good triangle good), each vertex moving in the flat
// frame of its chart of the other polycube and across the chart's boundary onto the next chart.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_EMBEDDING_REPAIR_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_EMBEDDING_REPAIR_H

#include <CGAL/Polycube_cross_param/Polycube_map.h>
#include <CGAL/Polycube_cross_param/internal/Compatible_remeshing/k_ring.h>
#include <CGAL/Polycube_cross_param/internal/Compatible_remeshing/projected_barycentric.h>
#include <CGAL/Polycube_cross_param/internal/Compatible_remeshing/untangling_energy.h>
#include <CGAL/Polycube_cross_param/internal/Pair_polycube/chart_map.h>
#include <CGAL/Polycube_cross_param/internal/Distortion_metrics/exact_signs.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <memory>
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
  std::size_t chart = std::size_t(-1); // the chart of the other polycube holding on_polycube (-1: not known)
};

struct Embedding_counts
{
  std::size_t flipped = 0;    // triangles facing against the other surface
  std::size_t degenerate = 0; // triangles of zero or nearly zero area (height below 1e-4 of the longest edge)
  double energy = 0;          // area-weighted mean symmetric Dirichlet energy of the good triangles
};

struct Embedding_repair_stats
{
  Embedding_counts before, after;
  std::size_t repair_moves = 0;    // accepted 1-ring averaging moves of vertices of bad triangles
  std::size_t smoothing_moves = 0; // accepted smoothing moves
  std::size_t face_changes = 0;    // accepted moves that put a vertex in another face of the other mesh
  std::size_t region_moves = 0;    // accepted region relaxations (relax_regions())
  std::size_t untangle_moves = 0;  // accepted moves of the untangling (untangle())
  std::size_t relaxation_moves = 0; // accepted moves of the injective relaxation (relax_injective())
};

// The closest point of a polycube map's image to a query point, found chart by chart in the
// charts' own flat frames instead of by a 3D tree of all image triangles: every chart is a planar
// axis-aligned polygon, so the distance to it is the distance to its plane and, in the plane, to
// the chart's triangles (0 inside; else to its boundary edges). The charts are visited by a lower
// bound (distance to the plane and to the chart's bounding box) and the search stops when the
// bound reaches the best distance; inside a chart, a uniform grid finds the triangle under the
// point. The result is `Polycube_map::locate()`'s: the refined face, its chart-plane barycentric
// coordinates, the input face and the coordinates there (the same rule as the map's own: a
// refined vertex's location in its input face, else its projection onto the face), the distance.
class Chart_locator
{
public:
  // `map`: the polycube map; `input_faces`: the vertex indices of the map's input faces (input
  // face order).
  Chart_locator(const Polycube_map& map, const std::vector<std::array<std::size_t, 3>>& input_faces)
  {
    const Polycube_map_image& img = map.image();
    const auto& refined = map.refined_mesh();
    // The input vertices in the map's frame (they are vertices of the refined mesh).
    std::size_t max_input = 0;
    for(const auto& f : input_faces)
      for(std::size_t v : f)
        max_input = std::max(max_input, v + 1);
    std::vector<Epick_point> input_points(max_input, Epick_point(0, 0, 0));
    for(auto v : refined.vertices()) {
      const std::size_t o = map.original_vertex(v);
      if(o < max_input)
        input_points[o] = refined.point(v);
    }
    // Every refined face's corners in its input face.
    face_original_.resize(img.triangles.size());
    corner_barycentric_.resize(img.triangles.size());
    for(std::size_t f = 0; f < img.triangles.size(); ++f) {
      const std::size_t of = map.original_face(Polycube_map::Mesh::Face_index(static_cast<Polycube_map::Mesh::size_type>(f)));
      face_original_[f] = of;
      for(int k = 0; k < 3; ++k) {
        const auto v = Polycube_map::Mesh::Vertex_index(static_cast<Polycube_map::Mesh::size_type>(img.triangles[f][std::size_t(k)]));
        const auto loc = map.original_location(v);
        if(loc.first == of || of >= input_faces.size()) {
          corner_barycentric_[f][std::size_t(k)] = loc.second;
          continue;
        }
        const std::array<Epick_point, 3> t{{input_points[input_faces[of][0]], input_points[input_faces[of][1]],
                                            input_points[input_faces[of][2]]}};
        corner_barycentric_[f][std::size_t(k)] = projected_barycentric(t[0], t[1], t[2], refined.point(v));
      }
    }
    // The charts: plane, frame, triangles in a grid, boundary edges.
    charts_.resize(img.charts.size());
    for(std::size_t c = 0; c < img.charts.size(); ++c) {
      Chart& ch = charts_[c];
      ch.axis = img.charts[c].axis;
      ch.frame = chart_frame_axes(img.charts[c].axis, img.charts[c].sign);
      ch.coordinate = img.charts[c].coordinate;
    }
    std::vector<std::map<std::pair<std::size_t, std::size_t>, std::pair<int, std::size_t>>> edges(charts_.size());
    for(std::size_t f = 0; f < img.triangles.size(); ++f) {
      const std::size_t c = img.triangle_chart[f];
      if(c >= charts_.size())
        continue;
      Chart& ch = charts_[c];
      ch.triangles.push_back(f);
      for(int k = 0; k < 3; ++k) {
        const auto& q = img.triangle_coordinates[f][std::size_t(k)];
        for(int i = 0; i < 2; ++i) {
          ch.lo[std::size_t(i)] = std::min(ch.lo[std::size_t(i)], q[std::size_t(i)]);
          ch.hi[std::size_t(i)] = std::max(ch.hi[std::size_t(i)], q[std::size_t(i)]);
        }
        const std::size_t a = img.triangles[f][std::size_t(k)], b = img.triangles[f][std::size_t((k + 1) % 3)];
        auto& e = edges[c][{std::min(a, b), std::max(a, b)}];
        ++e.first;
        e.second = f * 3 + std::size_t(k);
      }
    }
    for(std::size_t c = 0; c < charts_.size(); ++c) {
      Chart& ch = charts_[c];
      for(const auto& e : edges[c])
        if(e.second.first == 1) {
          const std::size_t f = e.second.second / 3, k = e.second.second % 3;
          ch.boundary.push_back({{img.triangle_coordinates[f][k], img.triangle_coordinates[f][(k + 1) % 3]}});
          ch.boundary_face.push_back(f);
        }
      if(ch.triangles.empty())
        continue;
      const double w = std::max(ch.hi[0] - ch.lo[0], 1e-300), h = std::max(ch.hi[1] - ch.lo[1], 1e-300);
      const double n = double(ch.triangles.size());
      ch.nx = std::max<std::size_t>(1, std::min<std::size_t>(4096, std::size_t(std::ceil(std::sqrt(n * w / h)))));
      ch.ny = std::max<std::size_t>(1, std::min<std::size_t>(4096, std::size_t(std::ceil(n / double(ch.nx)))));
      ch.cell = {{w / double(ch.nx), h / double(ch.ny)}};
      std::vector<std::size_t> count(ch.nx * ch.ny + 1, 0);
      auto cell_range = [&](std::size_t f, std::array<std::size_t, 4>& r) {
        std::array<double, 2> lo{{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()}};
        std::array<double, 2> hi{{-lo[0], -lo[1]}};
        for(const auto& q : img.triangle_coordinates[f])
          for(int i = 0; i < 2; ++i) {
            lo[std::size_t(i)] = std::min(lo[std::size_t(i)], q[std::size_t(i)]);
            hi[std::size_t(i)] = std::max(hi[std::size_t(i)], q[std::size_t(i)]);
          }
        r = {{ch.index(0, lo[0]), ch.index(0, hi[0]), ch.index(1, lo[1]), ch.index(1, hi[1])}};
      };
      std::array<std::size_t, 4> r{{0, 0, 0, 0}};
      for(std::size_t f : ch.triangles) {
        cell_range(f, r);
        for(std::size_t y = r[2]; y <= r[3]; ++y)
          for(std::size_t x = r[0]; x <= r[1]; ++x)
            ++count[y * ch.nx + x + 1];
      }
      for(std::size_t i = 1; i < count.size(); ++i)
        count[i] += count[i - 1];
      ch.cell_start = count;
      ch.cell_items.resize(count.back());
      for(std::size_t f : ch.triangles) {
        cell_range(f, r);
        for(std::size_t y = r[2]; y <= r[3]; ++y)
          for(std::size_t x = r[0]; x <= r[1]; ++x)
            ch.cell_items[count[y * ch.nx + x]++] = f;
      }
    }
    coordinates_ = &img.triangle_coordinates;
  }

  // The location of the point of the image closest to q, as `Polycube_map::locate()`; `point`
  // receives that closest point.
  Polycube_map_location locate(const Epick_point& q, Epick_point& point) const
  {
    const double x[3] = {q.x(), q.y(), q.z()};
    order_.clear();
    for(std::size_t c = 0; c < charts_.size(); ++c) {
      const Chart& ch = charts_[c];
      if(ch.triangles.empty())
        continue;
      const double d = x[ch.axis] - ch.coordinate;
      double b = d * d;
      for(int i = 0; i < 2; ++i) {
        const double u = x[ch.frame[std::size_t(i)]];
        const double o = u < ch.lo[std::size_t(i)] ? ch.lo[std::size_t(i)] - u : (u > ch.hi[std::size_t(i)] ? u - ch.hi[std::size_t(i)] : 0.0);
        b += o * o;
      }
      order_.emplace_back(b, c);
    }
    std::sort(order_.begin(), order_.end());
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_face = 0, best_chart = 0;
    P2 best_uv{{0, 0}};
    for(const auto& bc : order_) {
      if(bc.first >= best)
        break;
      const Chart& ch = charts_[bc.second];
      const P2 u{{x[ch.frame[0]], x[ch.frame[1]]}};
      const double d = x[ch.axis] - ch.coordinate;
      std::size_t f = 0;
      P2 uv = u;
      double e2 = 0;
      if(!ch.find(u, *coordinates_, f)) {
        e2 = std::numeric_limits<double>::infinity();
        for(std::size_t i = 0; i < ch.boundary.size(); ++i) {
          const P2& a = ch.boundary[i][0];
          const P2& b = ch.boundary[i][1];
          const double dx = b[0] - a[0], dy = b[1] - a[1];
          const double l2 = dx * dx + dy * dy;
          const double t = l2 > 0 ? std::clamp(((u[0] - a[0]) * dx + (u[1] - a[1]) * dy) / l2, 0.0, 1.0) : 0.0;
          const P2 p{{a[0] + t * dx, a[1] + t * dy}};
          const double dd = (p[0] - u[0]) * (p[0] - u[0]) + (p[1] - u[1]) * (p[1] - u[1]);
          if(dd < e2) {
            e2 = dd;
            uv = p;
            f = ch.boundary_face[i];
          }
        }
      }
      const double total = d * d + e2;
      if(total < best) {
        best = total;
        best_face = f;
        best_chart = bc.second;
        best_uv = uv;
      }
    }
    Polycube_map_location r;
    if(!(best < std::numeric_limits<double>::infinity())) {
      r.original_face = std::size_t(-1);
      point = q;
      return r;
    }
    const Chart& ch = charts_[best_chart];
    double y[3] = {0, 0, 0};
    y[ch.axis] = ch.coordinate;
    y[ch.frame[0]] = best_uv[0];
    y[ch.frame[1]] = best_uv[1];
    point = Epick_point(y[0], y[1], y[2]);
    r.face = best_face;
    r.distance = std::sqrt(best);
    const auto& c = (*coordinates_)[best_face];
    const double det = (c[1][0] - c[0][0]) * (c[2][1] - c[0][1]) - (c[1][1] - c[0][1]) * (c[2][0] - c[0][0]);
    const double b1 = ((best_uv[0] - c[0][0]) * (c[2][1] - c[0][1]) - (best_uv[1] - c[0][1]) * (c[2][0] - c[0][0])) / det;
    const double b2 = ((c[1][0] - c[0][0]) * (best_uv[1] - c[0][1]) - (c[1][1] - c[0][1]) * (best_uv[0] - c[0][0])) / det;
    r.barycentric = {{1 - b1 - b2, b1, b2}};
    r.original_face = face_original_[best_face];
    std::array<double, 3> ob{{0, 0, 0}};
    for(int k = 0; k < 3; ++k)
      for(int i = 0; i < 3; ++i)
        ob[std::size_t(i)] += r.barycentric[std::size_t(k)] * corner_barycentric_[best_face][std::size_t(k)][std::size_t(i)];
    r.original_barycentric = ob;
    return r;
  }

private:
  struct Chart
  {
    int axis = 0;
    std::array<int, 2> frame{{1, 2}};
    double coordinate = 0;
    std::array<double, 2> lo{{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()}};
    std::array<double, 2> hi{{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}};
    std::vector<std::size_t> triangles;
    std::vector<std::array<P2, 2>> boundary;
    std::vector<std::size_t> boundary_face;
    std::size_t nx = 1, ny = 1;
    std::array<double, 2> cell{{1, 1}};
    std::vector<std::size_t> cell_start, cell_items;

    std::size_t index(int i, double u) const
    {
      const std::size_t n = i == 0 ? nx : ny;
      const double t = (u - lo[std::size_t(i)]) / cell[std::size_t(i)];
      if(!(t > 0))
        return 0;
      return std::min(n - 1, std::size_t(t));
    }

    // The triangle of the chart containing u (its barycentric coordinates at least -1e-12, the
    // least negative one when several are close); false when u is outside the chart.
    bool find(const P2& u, const std::vector<std::array<std::array<double, 2>, 3>>& coords, std::size_t& f) const
    {
      if(u[0] < lo[0] || u[0] > hi[0] || u[1] < lo[1] || u[1] > hi[1])
        return false;
      const std::size_t cell_id = index(1, u[1]) * nx + index(0, u[0]);
      double best = -1e-12;
      bool found = false;
      for(std::size_t i = cell_start[cell_id]; i < cell_start[cell_id + 1]; ++i) {
        const std::size_t t = cell_items[i];
        const auto& c = coords[t];
        const double det = (c[1][0] - c[0][0]) * (c[2][1] - c[0][1]) - (c[1][1] - c[0][1]) * (c[2][0] - c[0][0]);
        if(!(det != 0))
          continue;
        const double b1 = ((u[0] - c[0][0]) * (c[2][1] - c[0][1]) - (u[1] - c[0][1]) * (c[2][0] - c[0][0])) / det;
        const double b2 = ((c[1][0] - c[0][0]) * (u[1] - c[0][1]) - (c[1][1] - c[0][1]) * (u[0] - c[0][0])) / det;
        const double m = std::min({1 - b1 - b2, b1, b2});
        if(m >= best) {
          best = m;
          f = t;
          found = true;
          if(m >= 0)
            return true;
        }
      }
      return found;
    }
  };

  std::vector<Chart> charts_;
  std::vector<std::size_t> face_original_;
  std::vector<std::array<std::array<double, 3>, 3>> corner_barycentric_;
  const std::vector<std::array<std::array<double, 2>, 3>>* coordinates_ = nullptr;
  mutable std::vector<std::pair<double, std::size_t>> order_;
};

class Embedding_repair
{
public:
  // `triangles`: the connectivity (vertex indices); `points`: its own positions; `vertices`: the
  // embedding; `to`: the polycube map of the other mesh (built on its aligned copy);
  // `face_points` and `face_normals`: the other mesh's faces (own frame), input face order;
  // `face_vertices`: their vertex indices (the same order; empty: no candidates found on the
  // other mesh itself).
  Embedding_repair(const std::vector<std::array<std::size_t, 3>>& triangles, const std::vector<Epick_point>& points,
                   std::vector<Embedded_vertex>& vertices, const Polycube_map& to,
                   const std::vector<std::array<Epick_point, 3>>& face_points,
                   const std::vector<Epick_vector>& face_normals,
                   const std::vector<std::array<std::size_t, 3>>& face_vertices = {})
      : tris_(triangles), pts_(points), v_(vertices), to_(to), fp_(face_points), fn_(face_normals), fv_(face_vertices)
  {
    if(!fv_.empty() && fv_.size() == fp_.size()) {
      for(const auto& f : fp_)
        mesh_triangles_.emplace_back(f[0], f[1], f[2]);
      tree_ = std::make_unique<Tree>(mesh_triangles_.begin(), mesh_triangles_.end());
      tree_->accelerate_distance_queries();
      locator_ = std::make_unique<Chart_locator>(to_, fv_);
    }
    moved_at_.assign(v_.size(), 0);
    for(auto& f : failed_at_)
      f.assign(v_.size(), 0);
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

  // `passes`: how many times the second block (repair, region relaxation, repair, smoothing) may
  // run, again only while bad triangles are left and the previous pass removed some. Then the
  // untangling (`untangle_sweeps`, where bad triangles are left; then the repair and the
  // untangling once more where some are still left) and the injective relaxation
  // (`relaxation_sweeps`); `untangle_cap`: see `untangle()`.
  Embedding_repair_stats run(std::size_t repair_rounds, std::size_t smoothing_sweeps, std::size_t region_rings = 0,
                             std::size_t passes = 1, std::size_t untangle_sweeps = 0, std::size_t relaxation_sweeps = 0,
                             double untangle_cap = 0)
  {
    Embedding_repair_stats st;
    st.before = counts();
    auto bad = [&]() {
      const Embedding_counts c = counts();
      return c.flipped + c.degenerate;
    };
    // The repair, the region relaxation where bad triangles are left, the smoothing, then all
    // again where bad triangles are left (the smoothing moves vertices so that other candidates
    // open up).
    repair(repair_rounds, st);
    if(region_rings > 0 && bad() > 0) {
      relax_regions(region_rings, st);
      repair(repair_rounds, st);
    }
    smooth(smoothing_sweeps, st);
    std::size_t left = bad();
    for(std::size_t pass = 0; pass < passes && (smoothing_sweeps > 0 || region_rings > 0) && left > 0; ++pass) {
      repair(repair_rounds, st);
      if(region_rings > 0) {
        relax_regions(region_rings, st);
        repair(repair_rounds, st);
      }
      smooth(smoothing_sweeps, st);
      const std::size_t now = bad();
      if(now >= left)
        break;
      left = now;
    }
    // The untangling moves vertices so that the repair's candidates open up again: untangling,
    // repair, untangling.
    if(left > 0 && untangle_sweeps > 0) {
      untangle(untangle_sweeps, st, untangle_cap);
      if(bad() > 0) {
        repair(repair_rounds, st);
        untangle(untangle_sweeps, st, untangle_cap);
      }
    }
    relax_injective(relaxation_sweeps, st);
    st.after = counts();
    return st;
  }

  // Flags the vertices of every bad triangle (not positively oriented) in `active`, sized to the
  // vertices; returns whether there is any.
  bool mark_bad_triangle_vertices(std::vector<char>& active) const
  {
    active.assign(v_.size(), 0);
    bool any = false;
    for(std::size_t t = 0; t < tris_.size(); ++t)
      if(state(t, v_) <= 0) {
        any = true;
        for(std::size_t a : tris_[t])
          active[a] = 1;
      }
    return any;
  }

  // Repair: every vertex of a bad triangle (then one more ring per fruitless round) tries the
  // candidate positions of `candidates()` and takes the best one (fewest bad triangles around
  // it, then the least flip depth, then the least energy) when it is better than where it is.
  void repair(std::size_t repair_rounds, Embedding_repair_stats& st)
  {
    std::size_t rings = 0;
    for(std::size_t round = 0; round < repair_rounds; ++round) {
      std::vector<char> active;
      if(!mark_bad_triangle_vertices(active))
        break;
      grow_flags(active, rings);
      std::size_t moves = 0;
      for(std::size_t a = 0; a < v_.size(); ++a) {
        if(!active[a] || incident_[a].empty())
          continue;
        const Embedded_vertex old = v_[a];
        if(improve(a, true, false)) {
          ++moves;
          if(v_[a].face != old.face)
            ++st.face_changes;
        }
      }
      st.repair_moves += moves;
      rings = moves == 0 ? std::min<std::size_t>(rings + 1, 4) : (rings > 0 ? rings - 1 : 0);
    }
  }

  // Smoothing: every vertex tries steps towards the mean of its neighbours (on the polycube,
  // across polycube edges, and on the other mesh), kept when no incident triangle becomes bad
  // and the energy of the incident triangles decreases.
  void smooth(std::size_t smoothing_sweeps, Embedding_repair_stats& st)
  {
    for(std::size_t sweep = 0; sweep < smoothing_sweeps; ++sweep) {
      std::size_t moves = 0;
      for(std::size_t a = 0; a < v_.size(); ++a) {
        if(incident_[a].empty())
          continue;
        const Embedded_vertex old = v_[a];
        if(improve(a, false, true)) {
          ++moves;
          if(v_[a].face != old.face)
            ++st.face_changes;
        }
      }
      st.smoothing_moves += moves;
      if(moves == 0)
        break;
    }
  }

  // Region relaxation: one vertex at a time cannot shrink a triangle stretched over several faces
  // of the other mesh (its neighbours hold it). Around every bad triangle left, the vertices within
  // k - 1 rings of its corners (k = 1, 2, 3, 4, 6, up to `max_rings`) are placed together with the
  // next ring fixed: every inner vertex at the weighted mean of its neighbours (Gauss-Seidel
  // sweeps), the weights the mean-value weights of the connectivity's own geometry, so that the
  // region takes the shape of its own triangles and the stretch spreads over it (Tutte's
  // embedding, injective when the fixed ring is convex). The relaxation runs in the other
  // polycube's space and in the other mesh's (points projected back onto the mesh, on the side of
  // the vertex, and carried to the polycube), full and half way; the best result is kept when it
  // has fewer bad triangles than before (then less flip depth) and no good triangle above the
  // energy cap (or the worst one there before).
  void relax_regions(std::size_t max_rings, Embedding_repair_stats& st)
  {
    if(max_rings == 0)
      return;
    std::vector<std::size_t> ring_counts;
    for(std::size_t k : {1, 2, 3, 4, 6})
      if(k <= max_rings)
        ring_counts.push_back(k);
    std::vector<char> inner(v_.size(), 0), touched(tris_.size(), 0);
    for(std::size_t t0 = 0; t0 < tris_.size(); ++t0) {
      if(state(t0, v_) > 0)
        continue;
      for(std::size_t k : ring_counts) {
        // The inner vertices and the triangles around them.
        const std::vector<std::size_t> region = k_ring_region(tris_[t0], k - 1, ring_, inner);
        std::vector<std::size_t> region_tris;
        for(std::size_t a : region)
          for(std::size_t t : incident_[a])
            if(!touched[t]) {
              touched[t] = 1;
              region_tris.push_back(t);
            }
        for(std::size_t t : region_tris)
          touched[t] = 0;
        const bool moved = relax_region(region, inner, region_tris);
        for(std::size_t a : region)
          inner[a] = 0;
        if(moved) {
          ++st.region_moves;
          break;
        }
      }
    }
  }

  // The untangling of the bad triangles left: the vertices within `untangle_rings` rings of a
  // flipped or (nearly) degenerate triangle descend, one at a time (`descend()`), the untangling
  // energy of Garanzha et al. 2021 of their triangles (finite on folded ones, its epsilon from the
  // most negative Jacobian determinant around the vertex), kept only when no more triangles around
  // the vertex are bad and, when `energy_cap` > 0, no good one there has a symmetric Dirichlet
  // energy above it (or the worst one there before); until no triangle is bad, a sweep moves
  // nothing, or `sweeps` sweeps.
  void untangle(std::size_t sweeps, Embedding_repair_stats& st, double energy_cap = 0)
  {
    untangle_cap_ = energy_cap;
    if(!locator_ || sweeps == 0)
      return;
    prepare_rest_frames();
    for(std::size_t sweep = 0; sweep < sweeps; ++sweep) {
      std::vector<char> active;
      if(!mark_bad_triangle_vertices(active))
        break;
      grow_flags(active, untangle_rings);
      std::size_t moves = 0;
      for(std::size_t a = 0; a < v_.size(); ++a)
        if(active[a] && !incident_[a].empty() && descend(a, true))
          ++moves;
      st.untangle_moves += moves;
      if(moves == 0)
        break;
    }
  }

  // The injective relaxation: every vertex descends (`descend()`) the symmetric Dirichlet energy of
  // its triangles, infinite on a bad triangle, so that the line search keeps every good triangle
  // good; until a sweep lowers the total energy by less than `relaxation_tolerance` of it, moves
  // nothing, or `sweeps` sweeps.
  void relax_injective(std::size_t sweeps, Embedding_repair_stats& st)
  {
    if(!locator_ || sweeps == 0)
      return;
    prepare_rest_frames();
    double total = 0;
    for(std::size_t t = 0; t < tris_.size(); ++t) {
      const double e = triangle_energy(t, false, 0);
      if(std::isfinite(e))
        total += rest_area_[t] * e;
    }
    for(std::size_t sweep = 0; sweep < sweeps; ++sweep) {
      std::size_t moves = 0;
      double gain = 0;
      for(std::size_t a = 0; a < v_.size(); ++a) {
        double g = 0;
        if(!incident_[a].empty() && descend(a, false, &g)) {
          ++moves;
          gain += g;
        }
      }
      st.relaxation_moves += moves;
      if(moves == 0 || !(gain > relaxation_tolerance * total))
        break;
      total -= gain;
    }
  }

private:
  // The vertices flagged in `flags`, grown by `rings` rings.
  void grow_flags(std::vector<char>& flags, std::size_t rings) const
  {
    for(std::size_t r = 0; r < rings; ++r) {
      std::vector<char> grown = flags;
      for(std::size_t a = 0; a < v_.size(); ++a)
        if(flags[a])
          for(std::size_t b : ring_[a])
            grown[b] = 1;
      flags.swap(grown);
    }
  }

  // Every triangle's own edges in its own plane (`frame_coordinates()`) and its area, once.
  void prepare_rest_frames()
  {
    if(rest_.size() == tris_.size())
      return;
    rest_.resize(tris_.size());
    rest_area_.resize(tris_.size());
    for(std::size_t t = 0; t < tris_.size(); ++t) {
      rest_[t] = internal::distortion::frame_coordinates(pts_[tris_[t][0]], pts_[tris_[t][1]], pts_[tris_[t][2]]);
      const double det = rest_[t][0] * rest_[t][3] - rest_[t][2] * rest_[t][1];
      rest_area_[t] = det > 0 ? 0.5 * det : 0.0;
    }
  }

  // The Jacobian of the map from triangle t's own geometry to its image on the other mesh (scaled
  // to this mesh's area) seen along its reference normal (`projected_jacobian()`).
  std::array<double, 4> jacobian(std::size_t t) const
  {
    const auto& T = tris_[t];
    return projected_jacobian(rest_[t], v_[T[0]].point, v_[T[1]].point, v_[T[2]].point, reference(t, v_), scale_);
  }

  // The energy of triangle t: untangling, `untangling_energy()` with `eps` (the image seen along
  // the reference normal, so that a flipped one has a negative determinant); else the symmetric
  // Dirichlet energy in the image's own plane (`energy()`, 1 for an isometry, as the metrics
  // measure it), infinite on a bad triangle (`state()`).
  double triangle_energy(std::size_t t, bool untangling, double eps) const
  {
    if(!(rest_area_[t] > 0))
      return 0;
    if(untangling)
      return untangling_energy(jacobian(t), eps);
    return state(t, v_) > 0 ? energy(t, v_) : std::numeric_limits<double>::infinity();
  }

  // The energy of the triangles around vertex a (weighted by their own areas), how many of them
  // are bad and the largest symmetric Dirichlet energy of the good ones.
  double vertex_energy(std::size_t a, bool untangling, double eps, std::size_t& bad, double& worst) const
  {
    double e = 0;
    bad = 0;
    worst = 0;
    for(std::size_t t : incident_[a]) {
      e += rest_area_[t] * triangle_energy(t, untangling, eps);
      if(state(t, v_) <= 0)
        ++bad;
      else if(untangling)
        worst = std::max(worst, energy(t, v_));
    }
    return e;
  }

  // Vertex a moved by the step s from its point on the other polycube (in the plane of its chart):
  // where the step leaves the chart, the part beyond the polycube edge is turned about the edge onto
  // the neighbouring chart (whichever of the two turns lands on the polycube), then the point is
  // placed (`place()`); false when it cannot be.
  bool move_on_polycube(std::size_t a, const Epick_vector& s, Embedded_vertex& e) const
  {
    Epick_point q = v_[a].on_polycube + s;
    Epick_point closest = q;
    const Polycube_map_location loc = locator_->locate(q, closest);
    if(loc.original_face >= fp_.size())
      return false;
    const auto& charts = to_.image().charts;
    if(!(loc.distance > 0))
      return place_located(q, loc, closest, e);
    if(v_[a].chart < charts.size()) {
      Epick_vector n(0, 0, 0);
      double c[3] = {0, 0, 0};
      c[charts[v_[a].chart].axis] = charts[v_[a].chart].sign > 0 ? 1.0 : -1.0;
      n = Epick_vector(c[0], c[1], c[2]);
      double best = loc.distance;
      Epick_point turned = closest;
      for(double side : {-1.0, 1.0}) {
        const Epick_point y = closest + side * loc.distance * n;
        Epick_point yc = y;
        const Polycube_map_location l = locator_->locate(y, yc);
        if(l.original_face < fp_.size() && l.distance < best) {
          best = l.distance;
          turned = y;
        }
      }
      q = best < 0.5 * loc.distance ? turned : closest;
    }
    return place(q, e);
  }

  // One descent step of vertex a in the flat frame of its chart of the other polycube: the
  // gradient of its energy (`vertex_energy()`, untangling or symmetric Dirichlet) by forward
  // differences, then steps of 1/2, 1/4, ... (10 of them) of the mean length of its edges on the
  // polycube against it, the first with sufficient decrease (Armijo, 1e-4, and at least 1e-10 of
  // the energy, so that a vertex at its minimum does not drift by rounding) kept; in the untangling
  // also no more bad triangles around it and, with a cap (`untangle()`), none of its good ones above
  // that symmetric Dirichlet energy (or the worst there before). `gain` receives the decrease.
  // True when it moved.
  bool descend(std::size_t a, bool untangling, double* gain = nullptr)
  {
    std::vector<std::size_t>& failed = failed_at_[untangling ? 2 : 3];
    if(failed[a] != 0 && moved_at_[a] < failed[a] &&
       std::all_of(ring_[a].begin(), ring_[a].end(), [&](std::size_t b) { return moved_at_[b] < failed[a]; }))
      return false;
    const auto& charts = to_.image().charts;
    if(v_[a].chart >= charts.size()) {
      Embedded_vertex e;
      if(place(v_[a].on_polycube, e))
        v_[a].chart = e.chart;
    }
    if(v_[a].chart >= charts.size() || ring_[a].empty()) {
      failed[a] = ++stamp_;
      return false;
    }
    const auto frame = chart_frame_axes(charts[v_[a].chart].axis, charts[v_[a].chart].sign);
    double c1[3] = {0, 0, 0}, c2[3] = {0, 0, 0};
    c1[frame[0]] = 1;
    c2[frame[1]] = 1;
    const Epick_vector e1(c1[0], c1[1], c1[2]), e2(c2[0], c2[1], c2[2]);
    double eps = 0;
    if(untangling) {
      double least = 0;
      for(std::size_t t : incident_[a]) {
        least = std::min(least, jacobian_determinant(jacobian(t)));
      }
      eps = std::max(1e-3, -least);
    }
    std::size_t bad0 = 0;
    double worst0 = 0;
    const double e0 = vertex_energy(a, untangling, eps, bad0, worst0);
    double length = 0;
    for(std::size_t b : ring_[a])
      length += std::sqrt(CGAL::squared_distance(v_[a].on_polycube, v_[b].on_polycube));
    length /= double(ring_[a].size());
    if(!std::isfinite(e0) || !(length > 0)) {
      failed[a] = ++stamp_;
      return false;
    }
    const Embedded_vertex old = v_[a];
    double worst = 0;
    auto trial = [&](const Epick_vector& s, Embedded_vertex& e, std::size_t& bad) {
      if(!move_on_polycube(a, s, e))
        return std::numeric_limits<double>::infinity();
      v_[a] = e;
      const double x = vertex_energy(a, untangling, eps, bad, worst);
      v_[a] = old;
      return x;
    };
    const double h = 1e-4 * length;
    Embedded_vertex e;
    std::size_t bad = 0;
    const double g1 = (trial(h * e1, e, bad) - e0) / h, g2 = (trial(h * e2, e, bad) - e0) / h;
    const double gn = std::sqrt(g1 * g1 + g2 * g2);
    if(!std::isfinite(gn) || !(gn > 0)) {
      failed[a] = ++stamp_;
      return false;
    }
    const Epick_vector direction = (-g1 / gn) * e1 + (-g2 / gn) * e2;
    double step = 0.5 * length;
    for(int k = 0; k < 10; ++k, step *= 0.5) {
      const double x = trial(step * direction, e, bad);
      if(x < e0 - 1e-4 * step * gn && e0 - x > 1e-10 * e0 && (!untangling || (bad <= bad0 && (!(untangle_cap_ > 0) || worst <= std::max(worst0, untangle_cap_))))) {
        if(gain)
          *gain = e0 - x;
        set(a, e);
        return true;
      }
    }
    failed[a] = ++stamp_;
    return false;
  }

  // How good the triangles around a vertex are: bad ones first, then how deep the flipped ones
  // are (their signed area against the reference normal, over the source area), then the energy
  // of the good ones.
  struct Score
  {
    std::size_t bad = 0;
    double depth = 0;
    double energy = 0;
    double worst = 0; // the largest energy of a good triangle
    bool better_than(const Score& o) const
    {
      if(bad != o.bad)
        return bad < o.bad;
      if(depth != o.depth)
        return depth < o.depth;
      return energy < o.energy;
    }
  };

  Score score(std::size_t a) const { return score_of(incident_[a]); }

  // The score of a set of triangles (as `score()` for the triangles around one vertex).
  Score score_of(const std::vector<std::size_t>& triangles) const
  {
    Score s;
    for(std::size_t t : triangles)
      add_to_score(t, s);
    return s;
  }

  void add_to_score(std::size_t t, Score& s) const
  {
    const auto& T = tris_[t];
    const double area = std::sqrt(CGAL::squared_area(pts_[T[0]], pts_[T[1]], pts_[T[2]]));
    const int k = state(t, v_);
    if(k > 0) {
      const double e = energy(t, v_);
      s.energy += area * e;
      s.worst = std::max(s.worst, e);
      return;
    }
    ++s.bad;
    const Epick_vector n = reference(t, v_);
    const double ln = std::sqrt(n.squared_length());
    const Epick_vector c = CGAL::cross_product(v_[T[1]].point - v_[T[0]].point, v_[T[2]].point - v_[T[0]].point);
    const double d = ln > 0 ? -(c * n) / ln * scale_ * scale_ : 0.0;
    s.depth += std::max(0.0, d) / (area > 0 ? area : 1.0) + 1e-12;
  }

  // Mean-value weights of the edges from vertex a in the connectivity's own geometry
  // (tan(angle / 2) of the two angles at a beside the edge, over its length), neighbour order of `ring_`.
  std::vector<double> mean_value_weights(std::size_t a) const
  {
    std::vector<double> w(ring_[a].size(), 0.0);
    auto slot = [&](std::size_t b) {
      return std::size_t(std::find(ring_[a].begin(), ring_[a].end(), b) - ring_[a].begin());
    };
    for(std::size_t t : incident_[a]) {
      const auto& T = tris_[t];
      std::size_t i = 0;
      while(i < 3 && T[i] != a)
        ++i;
      if(i == 3)
        continue;
      const std::size_t b = T[(i + 1) % 3], c = T[(i + 2) % 3];
      const Epick_vector u = pts_[b] - pts_[a], v = pts_[c] - pts_[a];
      const double lu = std::sqrt(u.squared_length()), lv = std::sqrt(v.squared_length());
      if(!(lu > 0) || !(lv > 0))
        continue;
      const double cosine = std::clamp((u * v) / (lu * lv), -1.0, 1.0);
      const double half = std::tan(0.5 * std::acos(cosine));
      w[slot(b)] += half / lu;
      w[slot(c)] += half / lv;
    }
    // A degenerate corner gives no weight: fall back on uniform weights for that vertex.
    double sum = 0;
    for(double x : w)
      sum += x;
    if(!(sum > 0) || !std::isfinite(sum))
      std::fill(w.begin(), w.end(), 1.0);
    return w;
  }

  // The closest point of the other mesh to x and its face, the search started from the point
  // `near` of face `near_face` (the bound it gives prunes the tree; the result is the same).
  auto closest_on_mesh(const Epick_point& x, const Epick_point& near, std::size_t near_face) const
  {
    if(near_face < mesh_triangles_.size())
      return tree_->closest_point_and_primitive(x, std::make_pair(near, mesh_triangles_.cbegin() + std::ptrdiff_t(near_face)));
    return tree_->closest_point_and_primitive(x);
  }

  // The point of the other polycube for a point near the other mesh: its closest point on the
  // mesh, on the side of the vertex's face (normal test against `side_face`), carried to the
  // polycube through the face's corners; false when there is no tree or the side differs. `near`
  // (a point of face `side_face`) starts the search with a bound.
  bool mesh_point_to_polycube(const Epick_point& x, std::size_t side_face, const Epick_point& near, Epick_point& q) const
  {
    if(!tree_ || fv_.empty())
      return false;
    const auto hit = closest_on_mesh(x, near, side_face);
    const std::size_t f = std::size_t(hit.second - mesh_triangles_.begin());
    if(f >= fv_.size() || !(fn_[f] * fn_[side_face] > 0))
      return false;
    const auto b = barycentric(fp_[f], hit.first);
    std::array<double, 3> c{{0, 0, 0}};
    for(int k = 0; k < 3; ++k) {
      const Epick_point& p = to_.image_of_original_vertex(fv_[f][std::size_t(k)]).point;
      for(int i = 0; i < 3; ++i)
        c[std::size_t(i)] += b[std::size_t(k)] * p[i];
    }
    q = Epick_point(c[0], c[1], c[2]);
    return true;
  }

  // Relaxes the vertices `region` (flagged in `inner`) with the rest fixed (see
  // `relax_regions()`), keeps the best placement when it beats the current one on the
  // triangles `region_tris`; true when it moved them.
  bool relax_region(const std::vector<std::size_t>& region, const std::vector<char>& inner,
                    const std::vector<std::size_t>& region_tris)
  {
    const Score s0 = score_of(region_tris);
    if(s0.bad == 0)
      return false;
    std::vector<std::vector<double>> weights;
    weights.reserve(region.size());
    for(std::size_t a : region)
      weights.push_back(mean_value_weights(a));
    std::vector<Embedded_vertex> old;
    old.reserve(region.size());
    for(std::size_t a : region)
      old.push_back(v_[a]);
    Score best = s0;
    std::vector<Embedded_vertex> best_v;
    for(int space = 0; space < 2; ++space) {
      if(space == 1 && (!tree_ || fv_.empty()))
        break;
      // Positions in that space, every vertex of the region and its ring (by index).
      auto pos = [&](std::size_t b) { return space == 0 ? v_[b].on_polycube : v_[b].point; };
      std::vector<std::array<double, 3>> x(region.size());
      std::vector<std::array<double, 3>> fixed_sum(region.size(), {{0, 0, 0}});
      std::vector<double> wsum(region.size(), 0.0);
      // Index of inner vertices inside `region`.
      std::vector<std::pair<std::size_t, std::size_t>> index;
      index.reserve(region.size());
      for(std::size_t i = 0; i < region.size(); ++i)
        index.emplace_back(region[i], i);
      std::sort(index.begin(), index.end());
      auto find = [&](std::size_t b) {
        return std::lower_bound(index.begin(), index.end(), std::make_pair(b, std::size_t(0)))->second;
      };
      std::vector<std::vector<std::pair<std::size_t, double>>> inner_nb(region.size());
      for(std::size_t i = 0; i < region.size(); ++i) {
        const std::size_t a = region[i];
        const Epick_point p = pos(a);
        x[i] = {{p.x(), p.y(), p.z()}};
        for(std::size_t j = 0; j < ring_[a].size(); ++j) {
          const std::size_t b = ring_[a][j];
          const double w = weights[i][j];
          wsum[i] += w;
          if(inner[b])
            inner_nb[i].emplace_back(find(b), w);
          else {
            const Epick_point q = pos(b);
            fixed_sum[i][0] += w * q.x();
            fixed_sum[i][1] += w * q.y();
            fixed_sum[i][2] += w * q.z();
          }
        }
      }
      for(int sweep = 0; sweep < 400; ++sweep) {
        double change = 0, extent = 0;
        for(std::size_t i = 0; i < region.size(); ++i) {
          if(!(wsum[i] > 0))
            continue;
          std::array<double, 3> y = fixed_sum[i];
          for(const auto& nb : inner_nb[i])
            for(int c = 0; c < 3; ++c)
              y[std::size_t(c)] += nb.second * x[nb.first][std::size_t(c)];
          for(int c = 0; c < 3; ++c) {
            y[std::size_t(c)] /= wsum[i];
            change = std::max(change, std::abs(y[std::size_t(c)] - x[i][std::size_t(c)]));
            extent = std::max(extent, std::abs(y[std::size_t(c)]));
          }
          x[i] = y;
        }
        if(change <= 1e-12 * std::max(extent, 1.0))
          break;
      }
      for(double step : {1.0, 0.5}) {
        bool ok = true;
        for(std::size_t i = 0; i < region.size() && ok; ++i) {
          const std::size_t a = region[i];
          const Epick_point p = space == 0 ? old[i].on_polycube : old[i].point;
          const Epick_point y(p.x() + step * (x[i][0] - p.x()), p.y() + step * (x[i][1] - p.y()),
                              p.z() + step * (x[i][2] - p.z()));
          Epick_point q = y;
          if(space == 1 && !mesh_point_to_polycube(y, old[i].face, old[i].point, q))
            ok = false;
          Embedded_vertex e;
          if(ok && place(q, e))
            v_[a] = e;
          else
            ok = false;
        }
        if(ok) {
          const Score s = score_of(region_tris);
          if(s.worst <= std::max(s0.worst, max_repair_energy) &&
             (s.bad < best.bad || (s.bad == best.bad && s.bad < s0.bad && s.better_than(best)))) {
            best = s;
            best_v.clear();
            for(std::size_t a : region)
              best_v.push_back(v_[a]);
          }
        }
        for(std::size_t i = 0; i < region.size(); ++i)
          v_[region[i]] = old[i];
      }
    }
    if(best_v.empty())
      return false;
    for(std::size_t i = 0; i < region.size(); ++i)
      set(region[i], best_v[i]);
    return true;
  }

  // Vertex a tries its candidate positions and keeps the best when it improves its score (in
  // the smoothing: no more bad triangles and a lower energy). True when it moved.
  bool improve(std::size_t a, bool repairing, bool smoothing)
  {
    // Nothing around the vertex changed since it last found no better position in this mode:
    // the same candidates would be scored the same way.
    std::vector<std::size_t>& failed = failed_at_[smoothing ? 1 : 0];
    if(failed[a] != 0 && moved_at_[a] < failed[a] &&
       std::all_of(ring_[a].begin(), ring_[a].end(), [&](std::size_t b) { return moved_at_[b] < failed[a]; }))
      return false;
    const Embedded_vertex old = v_[a];
    const Score s0 = score(a);
    Score best = s0;
    Embedded_vertex best_v = old;
    bool found = false;
    for(const Epick_point& q : candidates(a, repairing)) {
      Embedded_vertex e;
      if(!place(q, e) || e.point == old.point)
        continue;
      v_[a] = e;
      const Score s = score(a);
      v_[a] = old;
      // In the repair, a candidate may not make a good triangle worse than `max_repair_energy`
      // (or than the worst one around the vertex already is): removing a flip by a sliver would
      // only move the problem into the distortion.
      const bool ok = smoothing ? (s.bad <= s0.bad && s.depth <= s0.depth && s.energy < best.energy &&
                                   (s.bad < best.bad || (s.bad == best.bad && s.depth <= best.depth)))
                                : (s.worst <= std::max(s0.worst, max_repair_energy) && s.better_than(best));
      if(ok) {
        best = s;
        best_v = e;
        found = true;
      }
    }
    if(found)
      set(a, best_v);
    else
      failed[a] = ++stamp_;
    return found;
  }

  // Candidate points (on or near the other polycube) for vertex a: steps towards the mean of its
  // neighbours on the polycube; the point of the other mesh closest to the mean of the
  // neighbours' positions there, carried onto the polycube (steps towards it as well); in the
  // repair also steps towards the centroids of the incident triangles on the polycube.
  std::vector<Epick_point> candidates(std::size_t a, bool repairing) const
  {
    std::vector<Epick_point> out;
    if(ring_[a].empty())
      return out;
    const Epick_point& p = v_[a].on_polycube;
    auto towards = [&](const std::array<double, 3>& m, double step) {
      return Epick_point(p.x() + step * (m[0] - p.x()), p.y() + step * (m[1] - p.y()), p.z() + step * (m[2] - p.z()));
    };
    std::array<double, 3> m{{0, 0, 0}}, mt{{0, 0, 0}};
    for(std::size_t b : ring_[a])
      for(int k = 0; k < 3; ++k) {
        m[std::size_t(k)] += v_[b].on_polycube[k] / double(ring_[a].size());
        mt[std::size_t(k)] += v_[b].point[k] / double(ring_[a].size());
      }
    const std::array<double, 3> steps_repair{{1.0, 0.5, 0.25}}, steps_smooth{{0.5, 0.25, 0.0}};
    for(double step : repairing ? steps_repair : steps_smooth)
      if(step > 0)
        out.push_back(towards(m, step));
    // On the other mesh: the closest point to the mean of the neighbours' positions, on the same
    // side of the surface as the vertex, carried to the polycube through its face's corners.
    Epick_point q;
    if(mesh_point_to_polycube(Epick_point(mt[0], mt[1], mt[2]), v_[a].face, v_[a].point, q))
      for(double step : repairing ? steps_repair : steps_smooth)
        if(step > 0)
          out.push_back(towards({{q.x(), q.y(), q.z()}}, step));
    if(repairing) {
      for(std::size_t t : incident_[a]) {
        std::array<double, 3> c{{0, 0, 0}};
        for(std::size_t b : tris_[t])
          for(int k = 0; k < 3; ++k)
            c[std::size_t(k)] += v_[b].on_polycube[k] / 3;
        out.push_back(towards(c, 0.5));
        out.push_back(towards(c, 1.0));
      }
      for(std::size_t b : ring_[a]) {
        const std::array<double, 3> c{{v_[b].on_polycube.x(), v_[b].on_polycube.y(), v_[b].on_polycube.z()}};
        out.push_back(towards(c, 0.3));
        out.push_back(towards(c, 0.6));
      }
    }
    return out;
  }

  // Barycentric coordinates of the projection of p in triangle t (clamped to the triangle).
  static std::array<double, 3> barycentric(const std::array<Epick_point, 3>& t, const Epick_point& p)
  {
    return clamped_barycentric(projected_barycentric(t[0], t[1], t[2], p));
  }

  // The reference normal of a triangle: the sum of the unit normals of the faces its vertices lie in.
  Epick_vector reference(std::size_t t, const std::vector<Embedded_vertex>& v) const
  {
    Epick_vector n(0, 0, 0);
    for(std::size_t a : tris_[t])
      n = n + fn_[v[a].face];
    return n;
  }

  // 1 good, 0 degenerate, -1 flipped (exact signs). A triangle whose image is nearly flat (its
  // height below `sliver_ratio` times its longest edge: corners on one polycube edge carried onto
  // one line of the other mesh) counts as degenerate too, so that the repair moves it apart (such
  // a triangle would dominate the angle distortion).
  int state(std::size_t t, const std::vector<Embedded_vertex>& v) const
  {
    const Epick_point& q0 = v[tris_[t][0]].point;
    const Epick_point& q1 = v[tris_[t][1]].point;
    const Epick_point& q2 = v[tris_[t][2]].point;
    if(internal::distortion::collinear_3(q0, q1, q2))
      return 0;
    if(internal::distortion::sign_against_normal(q0, q1, q2, reference(t, v)) <= 0)
      return -1;
    const double l = std::max({CGAL::squared_distance(q0, q1), CGAL::squared_distance(q1, q2),
                               CGAL::squared_distance(q2, q0)});
    const double twice_area = std::sqrt(CGAL::cross_product(q1 - q0, q2 - q0).squared_length());
    return twice_area > sliver_ratio * l ? 1 : 0;
  }

  static constexpr double sliver_ratio = 1e-4;
  static constexpr double max_repair_energy = 100.0;
  static constexpr std::size_t untangle_rings = 2;
  static constexpr double relaxation_tolerance = 1e-3;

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

  // Vertex a moved to e (its time stamp renewed).
  void set(std::size_t a, const Embedded_vertex& e)
  {
    v_[a] = e;
    moved_at_[a] = ++stamp_;
  }

  // The point q (near the polycube) located on the polycube and on the other mesh; false when
  // it cannot be placed.
  bool place(const Epick_point& q, Embedded_vertex& e) const
  {
    Epick_point closest = q;
    const Polycube_map_location loc = locator_ ? locator_->locate(q, closest) : to_.locate(q);
    return place_located(q, loc, closest, e);
  }

  // `place()` for a point q already located (`loc`, and `closest` its closest point of the polycube
  // when found by the chart locator).
  bool place_located(const Epick_point& q, const Polycube_map_location& loc, const Epick_point& closest,
                     Embedded_vertex& e) const
  {
    if(loc.original_face >= fp_.size())
      return false;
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
    e.on_polycube = locator_ ? (loc.distance > 0 ? closest : q) : closest_on_polycube(q, loc);
    const auto& tc = to_.image().triangle_chart;
    e.chart = loc.face < tc.size() ? tc[loc.face] : std::size_t(-1);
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
  std::vector<std::array<std::size_t, 3>> fv_;
  using Triangle = Exact_predicates_inexact_constructions_kernel::Triangle_3;
  using Tree = AABB_tree<AABB_traits<Exact_predicates_inexact_constructions_kernel,
                                     AABB_triangle_primitive<Exact_predicates_inexact_constructions_kernel,
                                                             std::vector<Triangle>::const_iterator>>>;
  std::vector<Triangle> mesh_triangles_;
  std::unique_ptr<Tree> tree_;
  std::unique_ptr<Chart_locator> locator_;
  // Time stamps: when each vertex last moved, and when it last found no better position (repair,
  // smoothing, untangling, injective relaxation); 0 for never.
  std::vector<std::size_t> moved_at_;
  std::array<std::vector<std::size_t>, 4> failed_at_;
  std::size_t stamp_ = 0;
  std::vector<std::vector<std::size_t>> incident_;
  std::vector<std::vector<std::size_t>> ring_;
  double scale_ = 1;
  // Every triangle's own edges in its own plane and its area (`prepare_rest_frames()`).
  std::vector<std::array<double, 4>> rest_;
  std::vector<double> rest_area_;
  double untangle_cap_ = 0; // the energy cap of the untangling in progress (0: none)
};

} // namespace pair_polycube
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_EMBEDDING_REPAIR_H
