// Random polycube pairs and feature configurations for the patch layout tests and benchmark.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PCP_LAYOUT_TEST_UTIL_H
#define PCP_LAYOUT_TEST_UTIL_H

#include <CGAL/Polycube_cross_param/Patch_layout.h>
#include <CGAL/Polycube_cross_param/Polycube.h>
#include <CGAL/Polycube_cross_param/Polycube_surface.h>

#include <algorithm>
#include <array>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace pcp_layout_test {

namespace PCP = CGAL::Polycube_cross_param;
using Surface = PCP::Polycube_surface<>;

// A genus-0 voxel set: a box plus random face-adjacent voxels, valid as a polycube.
inline std::vector<PCP::Cell> random_voxels(std::mt19937& rng, int extra)
{
  std::uniform_int_distribution<int> dim(1, 3);
  for(;;) {
    const int a = dim(rng), b = dim(rng), c = dim(rng);
    std::set<PCP::Cell> vox;
    for(int i = 0; i < a; ++i)
      for(int j = 0; j < b; ++j)
        for(int k = 0; k < c; ++k)
          vox.insert({{i + 2, j + 2, k + 2}});
    for(int n = 0; n < extra; ++n) {
      std::vector<PCP::Cell> v(vox.begin(), vox.end());
      PCP::Cell x = v[std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng)];
      const int ax = std::uniform_int_distribution<int>(0, 2)(rng);
      x[ax] += std::uniform_int_distribution<int>(0, 1)(rng) ? 1 : -1;
      if(x[ax] < 0 || x[ax] > 7)
        continue;
      std::set<PCP::Cell> w = vox;
      w.insert(x);
      PCP::Polycube p({{8, 8, 8}}, std::vector<PCP::Cell>(w.begin(), w.end()));
      try {
        p.validate();
        if(Surface(p).genus() == 0)
          vox = w;
      } catch(const PCP::Error&) {
      }
    }
    PCP::Polycube p({{8, 8, 8}}, std::vector<PCP::Cell>(vox.begin(), vox.end()));
    try {
      p.validate();
      if(Surface(p).genus() == 0)
        return std::vector<PCP::Cell>(vox.begin(), vox.end());
    } catch(const PCP::Error&) {
    }
  }
}

// The same voxels with random strictly increasing grid lines.
inline PCP::Polycube with_random_lines(std::mt19937& rng, const std::vector<PCP::Cell>& vox,
                                       double lo, double hi)
{
  std::uniform_real_distribution<double> gap(lo, hi);
  PCP::Polycube::Grid_lines L;
  for(int a = 0; a < 3; ++a) {
    double x = gap(rng) - 3;
    for(int i = 0; i <= 8; ++i) {
      L[a].push_back(x);
      x += gap(rng);
    }
  }
  return PCP::Polycube(L, vox);
}

struct Pair
{
  Surface s0, s1;
};

inline Pair random_pair(std::mt19937& rng, int extra)
{
  const std::vector<PCP::Cell> vox = random_voxels(rng, extra);
  return {Surface(with_random_lines(rng, vox, 0.5, 1.5)),
          Surface(with_random_lines(rng, vox, 0.4, 2.0))};
}

struct Features
{
  std::vector<PCP::Polycube_point> p0, p1;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
};

// n feature pairs: random points of polycube 0, their canonical images on polycube 1 (same
// squarelet and s, t) perturbed by up to `perturb` in s and t (staying in the squarelet).
// Mode 1 adds a near-coincident pair, mode 2 a near-collinear triple, mode 3 an exactly
// collinear triple (all in one squarelet).
inline Features random_features(std::mt19937& rng, const Surface& s, std::size_t n, double perturb,
                                int mode)
{
  Features f;
  std::uniform_int_distribution<std::size_t> sq(0, s.number_of_squarelets() - 1);
  std::uniform_real_distribution<double> st(0.05, 0.95), d(-perturb, perturb);
  auto clamp = [](double x) { return (std::min)(0.97, (std::max)(0.03, x)); };
  auto add = [&](PCP::Polycube_point q) {
    PCP::Polycube_point r = q;
    r.s = clamp(q.s + d(rng));
    r.t = clamp(q.t + d(rng));
    f.pairs.push_back({f.p0.size(), f.p1.size()});
    f.p0.push_back(q);
    f.p1.push_back(r);
  };
  for(std::size_t i = 0; i < n; ++i) {
    PCP::Polycube_point q;
    q.squarelet = Surface::face_descriptor(static_cast<Surface::Mesh::size_type>(sq(rng)));
    q.s = st(rng);
    q.t = st(rng);
    if(mode == 1 && i == 1) {
      q = f.p0[0];
      q.s += 1e-7;
    } else if((mode == 2 || mode == 3) && i == 2) {
      q = f.p0[0];
      const PCP::Polycube_point& b = f.p0[1];
      if(b.squarelet == q.squarelet) {
        q.s = 0.5 * (q.s + b.s);
        q.t = 0.5 * (q.t + b.t) + (mode == 2 ? 1e-9 : 0.0);
      } else
        q.s = clamp(q.s + 0.25);
    } else if((mode == 2 || mode == 3) && i == 1) {
      q.squarelet = f.p0[0].squarelet;
    }
    add(q);
  }
  return f;
}

// Adds `m` feature pairs lying in two different planes: on polycube 0 inside a squarelet next to
// a polycube edge, on polycube 1 inside the squarelet across that edge (another plane), both
// at random distances from the edge.
inline void add_cross_plane_features(std::mt19937& rng, const Surface& s0, const Surface& s1,
                                     std::size_t m, Features& f)
{
  using P = Surface::Point_3;
  const auto& mesh = s0.mesh();
  std::vector<Surface::halfedge_descriptor> sides;
  for(auto h : mesh.halfedges())
    if(s0.plane_map()[mesh.face(h)] != s0.plane_map()[mesh.face(mesh.opposite(h))])
      sides.push_back(h);
  if(sides.empty())
    return;
  std::uniform_int_distribution<std::size_t> pick(0, sides.size() - 1);
  std::uniform_real_distribution<double> along(0.1, 0.9), depth(0.1, 0.8);
  auto point_in = [](const Surface& s, Surface::halfedge_descriptor h, double lambda, double mu) {
    const auto& m = s.mesh();
    const P a = m.point(m.source(h)), b = m.point(m.target(h));
    P c(0, 0, 0);
    double n = 0;
    for(auto v : CGAL::vertices_around_face(h, m)) {
      c = c + (m.point(v) - CGAL::ORIGIN);
      ++n;
    }
    c = CGAL::ORIGIN + (c - CGAL::ORIGIN) / n;
    const P e = CGAL::midpoint(a, b);
    const P x = a + lambda * (b - a);
    return s.locate(x + mu * (c - e));
  };
  for(std::size_t i = 0; i < m; ++i) {
    const auto h = sides[pick(rng)];
    const double lambda = along(rng);
    const PCP::Polycube_point q0 = point_in(s0, h, lambda, depth(rng));
    const PCP::Polycube_point q1 = point_in(s1, s1.mesh().opposite(h), 1 - lambda, depth(rng));
    f.pairs.push_back({f.p0.size(), f.p1.size()});
    f.p0.push_back(q0);
    f.p1.push_back(q1);
  }
}

// The point at `lambda` along the squarelet side of h (a polycube edge when its two squarelets
// lie in different planes), in whichever of the two squarelets gives it exactly on the side
// (s or t = 1 can round the position off the grid line).
inline PCP::Polycube_point point_on_side(const Surface& s, Surface::halfedge_descriptor h,
                                         double lambda)
{
  const auto& m = s.mesh();
  const auto a = m.point(m.source(h)), b = m.point(m.target(h));
  const auto x = a + lambda * (b - a);
  const double xa[3] = {x.x(), x.y(), x.z()}, aa[3] = {a.x(), a.y(), a.z()},
               ba[3] = {b.x(), b.y(), b.z()};
  PCP::Polycube_point best = s.locate(x);
  for(auto f : {m.face(h), m.face(m.opposite(h))}) {
    const int ax = s.planes()[s.plane_map()[f]].axis, u = (ax + 1) % 3, v = (ax + 2) % 3;
    const PCP::Cell g = s.lower_grid_vertex(f);
    const auto& Lu = s.polycube().grid_lines(u);
    const auto& Lv = s.polycube().grid_lines(v);
    PCP::Polycube_point q;
    q.squarelet = f;
    q.s = (std::min)(1.0, (std::max)(0.0, (xa[u] - Lu[g[u]]) / (Lu[g[u] + 1] - Lu[g[u]])));
    q.t = (std::min)(1.0, (std::max)(0.0, (xa[v] - Lv[g[v]]) / (Lv[g[v] + 1] - Lv[g[v]])));
    const auto p = s.point(q);
    const double pa[3] = {p.x(), p.y(), p.z()};
    bool exact = true;
    for(int c = 0; c < 3; ++c)
      if(aa[c] == ba[c])
        exact = exact && pa[c] == aa[c];
    if(exact)
      return q;
  }
  return best;
}

// Adds `m` feature pairs lying exactly on polycube edges or corners. Mode 0: on the same run of
// a polycube edge on both polycubes (at random, slightly different places along it); mode 1: on
// the edge on polycube 0, inside a squarelet next to it on polycube 1; mode 2: the same with the
// polycubes swapped; mode 3: at the same polycube corner on both (one pair).
inline void add_edge_features(std::mt19937& rng, const Surface& s0, const Surface& s1,
                              std::size_t m, int mode, Features& f)
{
  const auto& mesh = s0.mesh();
  if(mode == 3) {
    std::vector<Surface::vertex_descriptor> corners;
    for(auto v : mesh.vertices())
      if(mesh.degree(v) != 4)
        corners.push_back(v);
    if(corners.empty())
      return;
    const auto v = corners[std::uniform_int_distribution<std::size_t>(0, corners.size() - 1)(rng)];
    f.pairs.push_back({f.p0.size(), f.p1.size()});
    f.p0.push_back(s0.locate(s0.mesh().point(v)));
    f.p1.push_back(s1.locate(s1.mesh().point(v)));
    return;
  }
  std::vector<Surface::halfedge_descriptor> sides;
  for(auto h : mesh.halfedges())
    if(s0.plane_map()[mesh.face(h)] != s0.plane_map()[mesh.face(mesh.opposite(h))])
      sides.push_back(h);
  if(sides.empty())
    return;
  std::uniform_int_distribution<std::size_t> pick(0, sides.size() - 1);
  std::uniform_real_distribution<double> along(0.1, 0.9), shift(-0.05, 0.05), inside(0.1, 0.9);
  auto on_edge = [](const Surface& s, Surface::halfedge_descriptor h, double lambda) {
    return point_on_side(s, h, lambda);
  };
  for(std::size_t i = 0; i < m; ++i) {
    const auto h = sides[pick(rng)];
    const double lambda = along(rng);
    PCP::Polycube_point q0 = on_edge(s0, h, lambda), q1;
    if(mode == 0)
      q1 = on_edge(s1, h, lambda + shift(rng));
    else {
      q1.squarelet = s1.mesh().face(h);
      q1.s = inside(rng);
      q1.t = inside(rng);
      if(mode == 2)
        std::swap(q0, q1);
    }
    f.pairs.push_back({f.p0.size(), f.p1.size()});
    f.p0.push_back(q0);
    f.p1.push_back(q1);
  }
}

} // namespace pcp_layout_test

#endif
