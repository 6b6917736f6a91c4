// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The homology part of the layout check for genus > 0 (issue 7 item 2): the two layouts of a
// pair must be images of each other under the canonical map (same squarelet, same s, t) up to
// homotopy. Checked here up to homology, which detects the Dehn twists that keep every cyclic
// order: 2g loops of the dual squarelet graph (tree-cotree: a spanning tree of the squarelet
// vertices, a spanning tree of the squarelets across the other edges, and the 2g edges left,
// each closing one dual loop) form a basis of the first homology group, realised on each polycube
// through one fixed off-centre point per squarelet and per edge (the same fractions on both, so
// the same combinatorial loops; off-centre so that diagonals between grid vertices miss them). For
// every fundamental cycle of the layout graph (a spanning tree of the layout vertices), the
// algebraic intersection numbers of its embedding with the 2g loops must be equal on both
// polycubes; the intersection pairing being non-degenerate, the two embeddings of every cycle are
// then homologous. Crossings are decided exactly (Epeck) in each plane's oriented 2D coordinates;
// a path piece running along a squarelet edge (the boundary paths) crosses a loop at that edge's
// point; any other contact with a loop vertex is reported as degenerate.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PATCH_LAYOUT_HOMOLOGY_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PATCH_LAYOUT_HOMOLOGY_H

#include <CGAL/Polycube_cross_param/internal/Patch_layout/Plane_geometry.h>

#include <CGAL/intersections.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {
namespace Patch_layout_impl {

// One segment of a dual loop inside one squarelet: from its centre to an edge midpoint, or back.
struct Loop_segment
{
  std::size_t plane = 0;
  std::size_t face = 0;
  std::size_t edge = 0;      // the squarelet edge whose midpoint is one end
  bool towards_edge = true;  // centre -> midpoint (else midpoint -> centre)
};

template <class Surface> class Homology_basis
{
public:
  using Mesh = typename Surface::Mesh;

  // The dual loops of a surface, from its squarelet mesh alone (the same on every polycube with
  // the same voxels).
  explicit Homology_basis(const Surface& s)
  {
    const Mesh& m = s.mesh();
    const std::size_t nv = m.number_of_vertices(), nf = m.number_of_faces(),
                      ne = m.number_of_edges();
    // Primal spanning tree (vertices), breadth first.
    std::vector<char> in_tree(ne, 0), seen(nv, 0);
    std::vector<std::size_t> queue{0};
    seen[0] = 1;
    for(std::size_t i = 0; i < queue.size(); ++i) {
      const auto v = typename Mesh::Vertex_index(static_cast<typename Mesh::size_type>(queue[i]));
      for(auto h : halfedges_around_source(v, m)) {
        const std::size_t w = static_cast<std::size_t>(m.target(h));
        if(!seen[w]) {
          seen[w] = 1;
          in_tree[static_cast<std::size_t>(m.edge(h))] = 1;
          queue.push_back(w);
        }
      }
    }
    // Dual spanning tree (faces) across the other edges, with parents.
    std::vector<std::size_t> parent(nf, npos), parent_edge(nf, npos), depth(nf, 0);
    std::vector<char> fseen(nf, 0), in_cotree(ne, 0);
    std::vector<std::size_t> fq{0};
    fseen[0] = 1;
    for(std::size_t i = 0; i < fq.size(); ++i) {
      const auto f = typename Mesh::Face_index(static_cast<typename Mesh::size_type>(fq[i]));
      for(auto h : halfedges_around_face(m.halfedge(f), m)) {
        const std::size_t e = static_cast<std::size_t>(m.edge(h));
        const std::size_t g = static_cast<std::size_t>(m.face(m.opposite(h)));
        if(in_tree[e] || fseen[g])
          continue;
        fseen[g] = 1;
        in_cotree[e] = 1;
        parent[g] = fq[i];
        parent_edge[g] = e;
        depth[g] = depth[fq[i]] + 1;
        fq.push_back(g);
      }
    }
    // Every edge left closes a loop: f1 -> (edge) -> f2, then up the dual tree back to f1.
    const auto pm = s.plane_map();
    auto face_of = [](std::size_t f) {
      return typename Mesh::Face_index(static_cast<typename Mesh::size_type>(f));
    };
    for(std::size_t e = 0; e < ne; ++e) {
      if(in_tree[e] || in_cotree[e])
        continue;
      const auto h = m.halfedge(typename Mesh::Edge_index(static_cast<typename Mesh::size_type>(e)));
      const std::size_t f1 = static_cast<std::size_t>(m.face(h)),
                        f2 = static_cast<std::size_t>(m.face(m.opposite(h)));
      // The dual path f2 -> ... -> f1 through the common ancestor.
      std::vector<std::pair<std::size_t, std::size_t>> up2, up1; // (face, edge to its parent)
      std::size_t a = f2, b = f1;
      while(depth[a] > depth[b]) {
        up2.push_back({a, parent_edge[a]});
        a = parent[a];
      }
      while(depth[b] > depth[a]) {
        up1.push_back({b, parent_edge[b]});
        b = parent[b];
      }
      while(a != b) {
        up2.push_back({a, parent_edge[a]});
        a = parent[a];
        up1.push_back({b, parent_edge[b]});
        b = parent[b];
      }
      // Loop: f1 -> e -> f2 -> up2 ... ancestor ... reverse(up1) -> f1.
      std::vector<std::pair<std::size_t, std::size_t>> steps; // (face, edge left through)
      steps.push_back({f1, e});
      for(const auto& x : up2)
        steps.push_back(x);
      for(auto it = up1.rbegin(); it != up1.rend(); ++it) {
        // from the parent of it->first down to it->first through it->second
        const std::size_t from = parent[it->first];
        steps.push_back({from, it->second});
      }
      std::vector<Loop_segment> loop;
      for(std::size_t i = 0; i < steps.size(); ++i) {
        const std::size_t f = steps[i].first, x = steps[i].second;
        const std::size_t g = i + 1 < steps.size() ? steps[i + 1].first : f1;
        loop.push_back({pm[face_of(f)], f, x, true});
        loop.push_back({pm[face_of(g)], g, x, false});
      }
      loops_.push_back(loop);
    }
  }

  std::size_t size() const { return loops_.size(); }
  const std::vector<std::vector<Loop_segment>>& loops() const { return loops_; }

private:
  std::vector<std::vector<Loop_segment>> loops_;
};

// Intersection numbers of path pieces with the loops of a basis on one polycube.
template <class Surface> class Loop_intersector
{
public:
  using Mesh = typename Surface::Mesh;

  Loop_intersector(const Plane_geometry<Surface>& g, const Homology_basis<Surface>& basis)
      : g_(&g), basis_(&basis)
  {
    const auto& s = g.surface();
    const Mesh& m = s.mesh();
    const auto& L = g.lines();
    for(auto f : m.faces()) {
      const Cell c = s.lower_grid_vertex(f);
      const std::size_t pl = s.plane_map()[f];
      const int a = g.axis(pl), u = (a + 1) % 3, v = (a + 2) % 3;
      std::array<EFT, 3> x;
      x[a] = EFT(L[a][c[a]]);
      // Off-centre on purpose (fractions 0.5731 and 0.5419 of the squarelet), so that straight
      // paths between grid vertices (diagonals) do not pass through it.
      x[u] = EFT(L[u][c[u]]) + EFT(0.5731) * (EFT(L[u][c[u] + 1]) - EFT(L[u][c[u]]));
      x[v] = EFT(L[v][c[v]]) + EFT(0.5419) * (EFT(L[v][c[v] + 1]) - EFT(L[v][c[v]]));
      centre_.push_back(x);
    }
    for(auto e : m.edges()) {
      const auto h = m.halfedge(e);
      const P3 p = g.pos(m.source(h)), q = g.pos(m.target(h));
      // Off the middle on purpose (fraction 0.5237 from the halfedge's source), for the same
      // reason; one point per edge, the same from both squarelets.
      const EFT f(0.5237);
      midpoint_.push_back({{EFT(p[0]) + f * (EFT(q[0]) - EFT(p[0])),
                            EFT(p[1]) + f * (EFT(q[1]) - EFT(p[1])),
                            EFT(p[2]) + f * (EFT(q[2]) - EFT(p[2]))}});
      ends_.push_back({{p, q}});
      polycube_edge_.push_back(s.plane_map()[m.face(h)] != s.plane_map()[m.face(m.opposite(h))]);
    }
  }

  // Adds the intersection numbers of the segment [a, b] inside `plane` with every loop to `out`;
  // false on a degenerate contact.
  bool add(std::size_t plane, const P3& a, const P3& b, std::vector<long>& out) const
  {
    const EPoint2 pa = to2(plane, a), pb = to2(plane, b);
    const EK::Segment_2 s(pa, pb);
    for(std::size_t j = 0; j < basis_->size(); ++j)
      for(const Loop_segment& ls : basis_->loops()[j]) {
        if(ls.plane != plane)
          continue; // each piece meets the loop segments of its own plane
        const EPoint2 c = to2e(plane, centre_[ls.face]), mpt = to2e(plane, midpoint_[ls.edge]);
        const EPoint2 from = ls.towards_edge ? c : mpt, to = ls.towards_edge ? mpt : c;
        const EK::Segment_2 t(from, to);
        if(!CGAL::do_intersect(s, t))
          continue;
        const auto x = CGAL::intersection(s, t);
        const EPoint2* p = boost::get<EPoint2>(&*x);
        if(p == nullptr)
          return false; // collinear overlap: a loop segment from a centre is never along a path
        if(*p == pa || *p == pb || *p == c)
          return false; // the piece ends on the loop, or passes through a squarelet centre
        if(*p == mpt) {
          // Through the edge midpoint: a crossing when the piece runs along the edge (counted
          // once: at the segment towards the edge, or, across a polycube edge, at the segment of
          // the piece's own plane), else a degenerate contact.
          const EPoint2 e0 = g_->epoint(plane, ends_[ls.edge][0]),
                        e1 = g_->epoint(plane, ends_[ls.edge][1]);
          if(CGAL::orientation(e0, e1, pa) != CGAL::COLLINEAR ||
             CGAL::orientation(e0, e1, pb) != CGAL::COLLINEAR)
            return false;
          if(!ls.towards_edge && !polycube_edge_[ls.edge])
            continue;
        }
        const CGAL::Orientation o = CGAL::orientation(to - from, pb - pa);
        if(o == CGAL::COLLINEAR)
          return false;
        out[j] += o == CGAL::LEFT_TURN ? 1 : -1;
      }
    return true;
  }

private:
  EPoint2 to2(std::size_t plane, const P3& x) const
  {
    return to2e(plane, {{EFT(x[0]), EFT(x[1]), EFT(x[2])}});
  }
  EPoint2 to2e(std::size_t plane, const std::array<EFT, 3>& x) const
  {
    const int a = g_->axis(plane), u = (a + 1) % 3, v = (a + 2) % 3;
    return g_->sign(plane) > 0 ? EPoint2(x[u], x[v]) : EPoint2(x[v], x[u]);
  }

  const Plane_geometry<Surface>* g_;
  const Homology_basis<Surface>* basis_;
  std::vector<std::array<EFT, 3>> centre_;
  std::vector<std::array<EFT, 3>> midpoint_;
  std::vector<std::array<P3, 2>> ends_;
  std::vector<char> polycube_edge_;
};

} // namespace Patch_layout_impl
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif
