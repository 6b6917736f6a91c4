// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The independent validity checker of a pair of patch layouts (ALGORITHM.md section 4). It
// knows nothing of how the layouts were built: from the vertex positions and the path pieces on
// each polycube it decides, with exact predicates (Epeck, in each plane's 2D coordinates):
// pieces inside their planes and chained; paths meeting only at shared layout vertices; no
// vertex on a path it does not end; the same cyclic order of paths around every vertex on both
// polycubes (quadrants around grid vertices, so the cone angle at corners counts, and the two
// half-planes around a vertex inside a polycube edge, whose paths may leave into both); a connected
// graph whose faces, traced from that common rotation system, are triangles with
// V - E + F = 2 - 2 genus; every polycube corner a layout vertex; every patch a positively
// oriented triangle of one plane, or of two adjacent planes developed around their common line
// (the whole planes when that development is embedded, else only their cells near the patch).
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PATCH_LAYOUT_LAYOUT_CHECKER_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PATCH_LAYOUT_LAYOUT_CHECKER_H

#include <CGAL/Polycube_cross_param/internal/Patch_layout/Homology.h>
#include <CGAL/Polycube_cross_param/internal/Patch_layout/Plane_geometry.h>
#include <CGAL/Polycube_cross_param/internal/Patch_layout/Unfolding.h>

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

// The cyclic position of a direction leaving a vertex.
struct Rotation_key
{
  std::size_t quadrant = 0; // quadrant index (0 for a vertex inside a plane)
  bool at_start = false;    // along the first side of the quadrant
  EVector2 dir;             // the direction in the quadrant's plane coordinates
};

inline bool key_less(const Rotation_key& a, const Rotation_key& b, bool plain)
{
  if(plain)
    return angle_less(a.dir, b.dir);
  if(a.quadrant != b.quadrant)
    return a.quadrant < b.quadrant;
  if(a.at_start != b.at_start)
    return a.at_start;
  return CGAL::orientation(a.dir, b.dir) == CGAL::LEFT_TURN;
}

struct Check_result
{
  bool valid = true;
  std::string problem;
  std::size_t faces = 0;
  std::vector<std::array<std::size_t, 3>> triangles; // vertex triples of the traced faces
  std::vector<std::array<std::size_t, 3>> triangle_paths;
  void fail(const std::string& why)
  {
    if(valid) {
      valid = false;
      problem = why;
    }
  }
};

template <class Surface, class Vertex, class Path> class Layout_checker
{
public:
  Layout_checker(const std::array<const Plane_geometry<Surface>*, 2>& g,
                 const std::vector<Vertex>& vertices, const std::vector<Path>& paths)
      : g_(g), V_(vertices), E_(paths)
  {
  }

  Check_result run()
  {
    Check_result r;
    const std::size_t nv = V_.size(), ne = E_.size();
    if(nv == 0) {
      r.fail("no vertex");
      return r;
    }
    std::array<std::vector<Point_class>, 2> cls;
    for(int k = 0; k < 2; ++k) {
      for(std::size_t i = 0; i < nv; ++i) {
        cls[k].push_back(g_[k]->classify(V_[i].position[k]));
        if(cls[k].back().kind == Point_class::off_surface ||
           (cls[k].back().kind == Point_class::plane_edge &&
            g_[k]->edge_quadrants(V_[i].position[k]).empty())) {
          r.fail("vertex " + std::to_string(i) +
                 " is off the surface or on no edge of two planes (polycube " + std::to_string(k) +
                 ")");
          return r;
        }
      }
      // Every corner is a layout vertex.
      std::set<std::size_t> at;
      for(const Point_class& c : cls[k])
        if(c.kind == Point_class::grid_vertex)
          at.insert(c.vertex);
      const auto& mesh = g_[k]->surface().mesh();
      for(auto v : mesh.vertices())
        if(mesh.degree(v) != 4 && !at.count(static_cast<std::size_t>(v))) {
          r.fail("corner " + std::to_string(static_cast<std::size_t>(v)) +
                 " is not a layout vertex (polycube " + std::to_string(k) + ")");
          return r;
        }
    }
    // A vertex at a grid vertex where three or more planes meet (a corner, or a turn of a
    // plane's boundary) is the same grid vertex on both polycubes; a vertex on a polycube edge
    // (inside it or at a grid vertex of only two planes) may lie anywhere on the other polycube.
    for(std::size_t i = 0; i < nv; ++i) {
      auto meeting = [&](int k) {
        return cls[k][i].kind == Point_class::grid_vertex &&
               g_[k]->vertex_planes(cls[k][i].vertex).size() >= 3;
      };
      const bool g0 = meeting(0), g1 = meeting(1);
      if((g0 || g1) && !(g0 && g1 && cls[0][i].vertex == cls[1][i].vertex)) {
        r.fail("vertex " + std::to_string(i) +
               " is a grid vertex on one polycube only, or two different ones");
        return r;
      }
    }
    // Pieces: chained, inside their planes; registered in every plane holding them.
    std::array<std::vector<std::vector<std::pair<std::size_t, std::size_t>>>, 2>
        in_plane; // (path, piece)
    for(int k = 0; k < 2; ++k) {
      in_plane[k].resize(g_[k]->surface().planes().size());
      for(std::size_t e = 0; e < ne; ++e) {
        const Path& p = E_[e];
        if(p.source >= nv || p.target >= nv || p.source == p.target) {
          r.fail("path " + std::to_string(e) + " has bad end vertices");
          return r;
        }
        const auto& pc = p.pieces[k];
        if(pc.empty() || pc.size() > 2) {
          r.fail("path " + std::to_string(e) + " has " + std::to_string(pc.size()) + " pieces");
          return r;
        }
        if(pc.front().source != V_[p.source].position[k] ||
           pc.back().target != V_[p.target].position[k]) {
          r.fail("path " + std::to_string(e) + " does not start and end at its vertices");
          return r;
        }
        for(std::size_t q = 0; q < pc.size(); ++q) {
          if(q + 1 < pc.size() && pc[q].target != pc[q + 1].source) {
            r.fail("path " + std::to_string(e) + " pieces are not chained");
            return r;
          }
          if(pc[q].source == pc[q].target) {
            r.fail("path " + std::to_string(e) + " has an empty piece");
            return r;
          }
          if(pc[q].plane >= in_plane[k].size() ||
             !g_[k]->plane_contains_segment(pc[q].plane, pc[q].source, pc[q].target)) {
            r.fail("path " + std::to_string(e) + " leaves its plane (polycube " +
                   std::to_string(k) + ")");
            return r;
          }
          in_plane[k][pc[q].plane].push_back({e, q});
          for(std::size_t o : g_[k]->surface().adjacent_planes(pc[q].plane))
            if(g_[k]->plane_contains_segment(o, pc[q].source, pc[q].target))
              in_plane[k][o].push_back({e, q});
        }
        if(pc.size() == 2) {
          const std::vector<std::size_t> adj = g_[k]->surface().adjacent_planes(pc[0].plane);
          if(!std::binary_search(adj.begin(), adj.end(), pc[1].plane) ||
             !g_[k]->plane_contains(pc[1].plane, pc[0].target)) {
            r.fail("path " + std::to_string(e) + " bends outside the edge of two adjacent planes");
            return r;
          }
        }
      }
    }
    // Intersections and vertices on paths, per plane.
    for(int k = 0; k < 2 && r.valid; ++k)
      for(std::size_t pl = 0; pl < in_plane[k].size() && r.valid; ++pl)
        check_plane(k, pl, in_plane[k][pl], r);
    if(!r.valid)
      return r;
    // Rotations on both polycubes.
    std::array<std::vector<std::vector<std::pair<std::size_t, int>>>, 2> rot;
    for(int k = 0; k < 2; ++k) {
      rot[k].resize(nv);
      std::vector<std::vector<std::pair<Rotation_key, std::pair<std::size_t, int>>>> keyed(nv);
      for(std::size_t e = 0; e < ne; ++e)
        for(int end = 0; end < 2; ++end) {
          const std::size_t v = end == 0 ? E_[e].source : E_[e].target;
          const auto& pc = E_[e].pieces[k];
          const P3 from = V_[v].position[k];
          const P3 to = end == 0 ? pc.front().target : pc.back().source;
          const std::size_t plane = end == 0 ? pc.front().plane : pc.back().plane;
          Rotation_key key;
          if(!make_key(k, cls[k][v], plane, from, to, key)) {
            r.fail("path " + std::to_string(e) + " leaves vertex " + std::to_string(v) +
                   " outside the surface around it (polycube " + std::to_string(k) + ")");
            return r;
          }
          keyed[v].push_back({key, {e, end}});
        }
      for(std::size_t v = 0; v < nv; ++v) {
        const bool plain = cls[k][v].kind == Point_class::plane_interior;
        std::sort(keyed[v].begin(), keyed[v].end(),
                  [&](const auto& a, const auto& b) { return key_less(a.first, b.first, plain); });
        for(std::size_t q = 0; q < keyed[v].size(); ++q) {
          const auto& a = keyed[v][q].first;
          const auto& b = keyed[v][(q + 1) % keyed[v].size()].first;
          if(keyed[v].size() > 1 && !key_less(a, b, plain) && !key_less(b, a, plain)) {
            r.fail("two paths leave vertex " + std::to_string(v) + " in the same direction");
            return r;
          }
          rot[k][v].push_back(keyed[v][q].second);
        }
      }
    }
    for(std::size_t v = 0; v < nv; ++v)
      if(!same_cycle(rot[0][v], rot[1][v])) {
        r.fail("the cyclic order of paths around vertex " + std::to_string(v) + " differs");
        return r;
      }
    // Connectivity, faces, Euler characteristic.
    std::vector<std::size_t> comp(nv, npos);
    std::vector<std::size_t> stack{0};
    comp[0] = 0;
    std::size_t seen = 1;
    while(!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      for(const auto& he : rot[0][v]) {
        const std::size_t w = he.second == 0 ? E_[he.first].target : E_[he.first].source;
        if(comp[w] == npos) {
          comp[w] = 0;
          ++seen;
          stack.push_back(w);
        }
      }
    }
    if(seen != nv) {
      r.fail("the layout graph is not connected");
      return r;
    }
    std::vector<std::array<char, 2>> used(ne, {{0, 0}});
    for(std::size_t e = 0; e < ne; ++e)
      for(int end = 0; end < 2; ++end) {
        if(used[e][end])
          continue;
        std::vector<std::size_t> fv, fe;
        std::size_t ce = e;
        int cend = end;
        while(!used[ce][cend]) {
          used[ce][cend] = 1;
          const std::size_t from = cend == 0 ? E_[ce].source : E_[ce].target;
          const std::size_t to = cend == 0 ? E_[ce].target : E_[ce].source;
          fv.push_back(from);
          fe.push_back(ce);
          const auto& R = rot[0][to];
          std::size_t idx = 0;
          while(!(R[idx].first == ce && R[idx].second == 1 - cend))
            ++idx;
          const auto& nx = R[(idx + R.size() - 1) % R.size()];
          ce = nx.first;
          cend = nx.second;
        }
        ++r.faces;
        if(fv.size() != 3 || fv[0] == fv[1] || fv[1] == fv[2] || fv[0] == fv[2]) {
          r.fail("a face has " + std::to_string(fv.size()) + " sides or a repeated vertex");
          return r;
        }
        r.triangles.push_back({{fv[0], fv[1], fv[2]}});
        r.triangle_paths.push_back({{fe[0], fe[1], fe[2]}});
      }
    const long chi = static_cast<long>(nv) - static_cast<long>(ne) + static_cast<long>(r.faces);
    if(chi != 2 - 2 * static_cast<long>(g_[0]->surface().genus())) {
      r.fail("V - E + F = " + std::to_string(chi) + " does not match the genus");
      return r;
    }
    if(g_[0]->surface().genus() > 0) {
      check_homology(rot[0], r);
      if(!r.valid)
        return r;
    }
    // Every patch a positive triangle of one plane on both polycubes.
    for(std::size_t t = 0; t < r.triangles.size(); ++t)
      for(int k = 0; k < 2; ++k) {
        std::set<std::size_t> common;
        bool first = true;
        for(std::size_t e : r.triangle_paths[t]) {
          std::set<std::size_t> here;
          for(std::size_t pl = 0; pl < in_plane[k].size(); ++pl)
            for(const auto& pp : in_plane[k][pl])
              if(pp.first == e && E_[e].pieces[k].size() == 1)
                here.insert(pl);
          if(first)
            common = here;
          else {
            std::set<std::size_t> both;
            for(std::size_t x : here)
              if(common.count(x))
                both.insert(x);
            common.swap(both);
          }
          first = false;
        }
        bool ok = false;
        for(std::size_t pl : common) {
          const auto& tv = r.triangles[t];
          if(CGAL::orientation(g_[k]->epoint(pl, V_[tv[0]].position[k]),
                               g_[k]->epoint(pl, V_[tv[1]].position[k]),
                               g_[k]->epoint(pl, V_[tv[2]].position[k])) == CGAL::LEFT_TURN)
            ok = true;
        }
        if(!ok)
          ok = developed_positive(k, r.triangles[t], r.triangle_paths[t], in_plane[k]);
        if(!ok) {
          r.fail("patch " + std::to_string(t) +
                 " is not a positive triangle of one plane or of two adjacent planes developed "
                 "together (polycube " +
                 std::to_string(k) + ")");
          return r;
        }
      }
    return r;
  }

private:
  // Genus > 0: every fundamental cycle of the layout graph has the same intersection numbers
  // with a homology basis of dual loops on both polycubes (Homology.h).
  void check_homology(const std::vector<std::vector<std::pair<std::size_t, int>>>& rot,
                      Check_result& r) const
  {
    const Homology_basis<Surface> basis(g_[0]->surface());
    const std::size_t nb = basis.size(), nv = V_.size(), ne = E_.size();
    if(nb != 2 * static_cast<std::size_t>(g_[0]->surface().genus())) {
      r.fail("the homology basis has " + std::to_string(nb) + " loops");
      return;
    }
    std::array<std::vector<std::vector<long>>, 2> I;
    for(int k = 0; k < 2; ++k) {
      const Loop_intersector<Surface> x(*g_[k], basis);
      I[k].assign(ne, std::vector<long>(nb, 0));
      for(std::size_t e = 0; e < ne; ++e)
        for(const auto& pc : E_[e].pieces[k])
          if(!x.add(pc.plane, pc.source, pc.target, I[k][e])) {
            r.fail("path " + std::to_string(e) +
                   " touches a homology loop degenerately (polycube " + std::to_string(k) + ")");
            return;
          }
    }
    // Spanning tree from vertex 0: P_k(v) is the sum along the tree path from the root to v.
    std::array<std::vector<std::vector<long>>, 2> P;
    for(int k = 0; k < 2; ++k)
      P[k].assign(nv, std::vector<long>(nb, 0));
    std::vector<char> seen(nv, 0), tree(ne, 0);
    std::vector<std::size_t> queue{0};
    seen[0] = 1;
    for(std::size_t i = 0; i < queue.size(); ++i) {
      const std::size_t v = queue[i];
      for(const auto& he : rot[v]) {
        const std::size_t e = he.first;
        const std::size_t w = he.second == 0 ? E_[e].target : E_[e].source;
        if(seen[w])
          continue;
        seen[w] = 1;
        tree[e] = 1;
        const long sgn = he.second == 0 ? 1 : -1; // e runs v -> w when v is its source
        for(int k = 0; k < 2; ++k)
          for(std::size_t j = 0; j < nb; ++j)
            P[k][w][j] = P[k][v][j] + sgn * I[k][e][j];
        queue.push_back(w);
      }
    }
    for(std::size_t e = 0; e < ne; ++e) {
      if(tree[e])
        continue;
      for(std::size_t j = 0; j < nb; ++j) {
        const long c0 = P[0][E_[e].source][j] + I[0][e][j] - P[0][E_[e].target][j];
        const long c1 = P[1][E_[e].source][j] + I[1][e][j] - P[1][E_[e].target][j];
        if(c0 != c1) {
          r.fail("the layouts are not images of each other under the canonical map up to "
                 "homology: the cycle closed by path " +
                 std::to_string(e) + " meets loop " + std::to_string(j) + " " +
                 std::to_string(c0) + " and " + std::to_string(c1) + " times");
          return;
        }
      }
    }
  }

  // A face whose sides lie in exactly two adjacent planes: a positive triangle in their
  // development around their common line (which must be embedded), every corner on one of them.
  bool developed_positive(
      int k, const std::array<std::size_t, 3>& tv, const std::array<std::size_t, 3>& te,
      const std::vector<std::vector<std::pair<std::size_t, std::size_t>>>& in_plane)
  {
    // The planes holding every piece of the face's sides.
    std::map<std::pair<std::size_t, std::size_t>, std::set<std::size_t>> holders;
    std::set<std::size_t> candidates;
    for(std::size_t pl = 0; pl < in_plane.size(); ++pl)
      for(const auto& pp : in_plane[pl])
        if(pp.first == te[0] || pp.first == te[1] || pp.first == te[2]) {
          holders[pp].insert(pl);
          candidates.insert(pl);
        }
    for(std::size_t p : candidates)
      for(std::size_t q : candidates) {
        if(q <= p)
          continue;
        const std::vector<std::size_t> adj = g_[k]->surface().adjacent_planes(p);
        if(!std::binary_search(adj.begin(), adj.end(), q))
          continue;
        bool covered = true;
        for(std::size_t e : te)
          for(std::size_t i = 0; i < E_[e].pieces[k].size(); ++i) {
            const auto it = holders.find({e, i});
            covered = covered && it != holders.end() &&
                      (it->second.count(p) != 0 || it->second.count(q) != 0);
          }
        if(!covered)
          continue;
        const auto key = std::make_pair(p, q);
        auto it = unfoldings_[k].find(key);
        if(it == unfoldings_[k].end()) {
          Unfolding<Surface> u(*g_[k], p, q);
          const bool embedded = u.problem().empty();
          it = unfoldings_[k].emplace(key, std::make_pair(u, embedded)).first;
        }
        Unfolding<Surface> local;
        if(!it->second.second) {
          // The whole development overlaps itself: develop only the cells of the two planes
          // near the face (meeting the bounding box of its sides' pieces in each plane, on the
          // side of the other plane's level where those pieces lie).
          std::map<std::size_t, Cell_set> near;
          for(std::size_t pl : {p, q}) {
            const std::size_t other = pl == p ? q : p;
            const int a = g_[k]->axis(pl), u = (a + 1) % 3, v = (a + 2) % 3;
            const int ao = g_[k]->axis(other);
            const double lvo = g_[k]->level(other);
            double lo[2] = {0, 0}, hi[2] = {0, 0};
            bool any = false, above = false, below = false;
            for(std::size_t e : te)
              for(const auto& pc : E_[e].pieces[k]) {
                if(pc.plane != pl)
                  continue;
                for(const P3& x : {pc.source, pc.target}) {
                  const double c2[2] = {x[u], x[v]};
                  for(int d = 0; d < 2; ++d) {
                    lo[d] = any ? (std::min)(lo[d], c2[d]) : c2[d];
                    hi[d] = any ? (std::max)(hi[d], c2[d]) : c2[d];
                  }
                  any = true;
                  above = above || x[ao] > lvo;
                  below = below || x[ao] < lvo;
                }
              }
            Cell_set& cs = near[pl];
            const auto& L = g_[k]->lines();
            for(const auto& c : g_[k]->cells(pl)) {
              const int io = ao == u ? c.first : c.second;
              if(above && !below && L[ao][io] < lvo)
                continue;
              if(below && !above && L[ao][io + 1] > lvo)
                continue;
              if(any && L[u][c.first] <= hi[0] && L[u][c.first + 1] >= lo[0] &&
                 L[v][c.second] <= hi[1] && L[v][c.second + 1] >= lo[1])
                cs.insert(c);
            }
          }
          local = Unfolding<Surface>(*g_[k], p, std::vector<std::size_t>{q}, near);
          if(!local.problem().empty())
            continue;
        }
        const Unfolding<Surface>& U = it->second.second ? it->second.first : local;
        bool on = true;
        for(std::size_t v : tv)
          on = on && (g_[k]->plane_contains(p, V_[v].position[k]) ||
                      g_[k]->plane_contains(q, V_[v].position[k]));
        if(on && CGAL::orientation(U.point_exact(V_[tv[0]].position[k]),
                                   U.point_exact(V_[tv[1]].position[k]),
                                   U.point_exact(V_[tv[2]].position[k])) ==
                     (g_[k]->sign(p) > 0 ? CGAL::LEFT_TURN : CGAL::RIGHT_TURN))
          return true;
      }
    return false;
  }

  static bool same_cycle(const std::vector<std::pair<std::size_t, int>>& a,
                         const std::vector<std::pair<std::size_t, int>>& b)
  {
    if(a.size() != b.size())
      return false;
    if(a.empty())
      return true;
    for(std::size_t off = 0; off < b.size(); ++off) {
      if(b[off] != a[0])
        continue;
      bool same = true;
      for(std::size_t q = 0; q < a.size() && same; ++q)
        same = a[q] == b[(off + q) % b.size()];
      if(same)
        return true;
    }
    return false;
  }

  bool make_key(int k, const Point_class& c, std::size_t plane, const P3& from, const P3& to,
                Rotation_key& key) const
  {
    std::array<EFT, 3> d;
    for(int a = 0; a < 3; ++a)
      d[a] = EFT(to[a]) - EFT(from[a]);
    auto two = [&](std::size_t pl) {
      const int a = g_[k]->axis(pl), u = (a + 1) % 3, v = (a + 2) % 3;
      return g_[k]->sign(pl) > 0 ? EVector2(d[u], d[v]) : EVector2(d[v], d[u]);
    };
    if(c.kind == Point_class::plane_interior && c.vertex == npos) {
      if(plane != c.plane || d[g_[k]->axis(plane)] != 0)
        return false;
      key.dir = two(plane);
      return true;
    }
    // Around a grid vertex its squarelet corners; inside a polycube edge its two half-planes.
    const std::vector<Quadrant> qs = c.kind == Point_class::plane_edge
                                         ? g_[k]->edge_quadrants(from)
                                         : g_[k]->quadrants(c.vertex);
    const bool plain = c.kind == Point_class::plane_interior;
    for(std::size_t m = 0; m < qs.size(); ++m) {
      const std::size_t pl = qs[m].plane;
      if(d[g_[k]->axis(pl)] != 0)
        continue;
      const EVector2 dd = two(pl);
      const std::array<double, 2> s2 = g_[k]->to2(pl, qs[m].start), e2 = g_[k]->to2(pl, qs[m].end);
      const EVector2 s(s2[0], s2[1]), e(e2[0], e2[1]);
      const CGAL::Orientation o1 = CGAL::orientation(s, dd), o2 = CGAL::orientation(dd, e);
      const bool along_start = o1 == CGAL::COLLINEAR && s * dd > 0;
      // (Along the start of a half-plane around an edge point, o2 is collinear.)
      if(along_start || (o1 == CGAL::LEFT_TURN && o2 == CGAL::LEFT_TURN)) {
        key.quadrant = m;
        key.at_start = along_start;
        key.dir = dd;
        if(plain) // all quadrants in one plane: plain angles
          key.dir = dd;
        return true;
      }
    }
    return false;
  }

  void check_plane(int k, std::size_t pl,
                   const std::vector<std::pair<std::size_t, std::size_t>>& pieces,
                   Check_result& r) const
  {
    using ESeg = EK::Segment_2;
    std::vector<ESeg> seg;
    for(const auto& pp : pieces) {
      const auto& pc = E_[pp.first].pieces[k][pp.second];
      seg.emplace_back(g_[k]->epoint(pl, pc.source), g_[k]->epoint(pl, pc.target));
    }
    for(std::size_t a = 0; a < seg.size(); ++a)
      for(std::size_t b = a + 1; b < seg.size(); ++b) {
        const std::size_t ea = pieces[a].first, eb = pieces[b].first;
        if(ea == eb)
          continue;
        if(!CGAL::do_intersect(seg[a], seg[b]))
          continue;
        const auto x = CGAL::intersection(seg[a], seg[b]);
        const EPoint2* p = boost::get<EPoint2>(&*x);
        bool ok = false;
        if(p != nullptr) {
          for(std::size_t va : {E_[ea].source, E_[ea].target})
            for(std::size_t vb : {E_[eb].source, E_[eb].target})
              if(va == vb && g_[k]->epoint(pl, V_[va].position[k]) == *p)
                ok = true;
        }
        if(!ok) {
          r.fail("paths " + std::to_string(ea) + " and " + std::to_string(eb) + " cross in plane " +
                 std::to_string(pl) + " (polycube " + std::to_string(k) + ")");
          return;
        }
      }
    for(std::size_t v = 0; v < V_.size(); ++v) {
      if(!g_[k]->plane_contains(pl, V_[v].position[k]))
        continue;
      const EPoint2 pv = g_[k]->epoint(pl, V_[v].position[k]);
      for(std::size_t a = 0; a < seg.size(); ++a) {
        const std::size_t e = pieces[a].first;
        if(E_[e].source == v || E_[e].target == v)
          continue;
        if(seg[a].has_on(pv)) {
          r.fail("vertex " + std::to_string(v) + " lies on path " + std::to_string(e) +
                 " (polycube " + std::to_string(k) + ")");
          return;
        }
      }
    }
  }

  std::array<const Plane_geometry<Surface>*, 2> g_;
  const std::vector<Vertex>& V_;
  const std::vector<Path>& E_;
  std::array<std::map<std::pair<std::size_t, std::size_t>, std::pair<Unfolding<Surface>, bool>>, 2>
      unfoldings_;
};

} // namespace Patch_layout_impl
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif
