// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A triangle mesh copied into plain arrays (points, index triples), with its topology numbers.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_INDEXED_TRIANGLES_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_INDEXED_TRIANGLES_H

#include <CGAL/Polycube_cross_param/internal/Winding_occupancy.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <numeric>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {

struct Indexed_triangles
{
  std::vector<Point3d> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  bool closed = true;

  Triangle_soup soup() const
  {
    Triangle_soup s;
    s.corners.reserve(3 * triangles.size());
    for(const auto& t : triangles)
      for(std::size_t v : t) s.corners.push_back(points[v]);
    return s;
  }

  std::array<double, 6> bbox() const
  {
    std::array<double, 6> b{{1e300, 1e300, 1e300, -1e300, -1e300, -1e300}};
    for(const auto& t : triangles)
      for(std::size_t v : t)
        for(int a = 0; a < 3; ++a) {
          b[a] = std::min(b[a], points[v][a]);
          b[a + 3] = std::max(b[a + 3], points[v][a]);
        }
    return b;
  }

  // Number of connected components of the faces, and Euler characteristic V - E + F over the
  // vertices used by faces; genus = sum over components (2 - chi_i)/2 = (2c - chi)/2.
  int genus(int* components = nullptr) const
  {
    std::vector<std::size_t> parent(points.size());
    std::iota(parent.begin(), parent.end(), std::size_t(0));
    auto find = [&](std::size_t x) {
      while(parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    std::vector<char> used(points.size(), 0);
    std::unordered_set<std::uint64_t> edges;
    for(const auto& t : triangles)
      for(int e = 0; e < 3; ++e) {
        std::size_t u = t[e], v = t[(e + 1) % 3];
        used[u] = 1;
        parent[find(u)] = find(v);
        if(u > v) std::swap(u, v);
        edges.insert(static_cast<std::uint64_t>(u) << 32 | static_cast<std::uint64_t>(v));
      }
    long V = 0, c = 0;
    for(std::size_t v = 0; v < points.size(); ++v)
      if(used[v]) {
        ++V;
        if(find(v) == v) ++c;
      }
    const long chi = V - static_cast<long>(edges.size()) + static_cast<long>(triangles.size());
    if(components) *components = static_cast<int>(c);
    return static_cast<int>((2 * c - chi) / 2);
  }
};

// Copies a face graph (polygons fan-triangulated) through its vertex point map.
template <class FaceGraph>
Indexed_triangles copy_triangles(const FaceGraph& g)
{
  using vertex_descriptor = typename boost::graph_traits<FaceGraph>::vertex_descriptor;
  Indexed_triangles out;
  std::map<vertex_descriptor, std::size_t> id;
  const auto vpm = get(CGAL::vertex_point, g);
  for(vertex_descriptor v : vertices(g)) {
    id.emplace(v, out.points.size());
    const auto& p = get(vpm, v);
    out.points.push_back({{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}});
  }
  for(auto f : faces(g)) {
    std::vector<std::size_t> poly;
    for(auto v : CGAL::vertices_around_face(halfedge(f, g), g)) poly.push_back(id[v]);
    for(std::size_t k = 1; k + 1 < poly.size(); ++k)
      out.triangles.push_back({{poly[0], poly[k], poly[k + 1]}});
  }
  out.closed = CGAL::is_closed(g);
  return out;
}

} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif
