// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Machinery of Polycube_labeling.h: a flat copy of a triangle mesh's adjacency (faces by index,
// the three neighbours of each face, cyclic face fans of the vertices) on which labelings are
// analysed and repaired without touching the user's mesh type again.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_LABELING_FACE_GRAPH_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_LABELING_FACE_GRAPH_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {
namespace labeling {

constexpr std::size_t no_index = (std::numeric_limits<std::size_t>::max)();

// Halfedge i of face f goes from vertices[f][i] to vertices[f][(i+1)%3]; neighbor[f][i] is the
// face across it (no_index on a mesh border) and twin[f][i] the index of that edge in the neighbour.
struct Face_graph
{
  std::vector<std::array<std::size_t, 3>> vertices;
  std::vector<std::array<std::size_t, 3>> neighbor;
  std::vector<std::array<int, 3>> twin;
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<double, 3>> normals; // unit face normals (0 for a degenerate face)
  std::vector<double> areas;
  std::vector<std::size_t> vertex_face;       // one face containing the vertex (no_index if isolated)
  double mean_edge_length = 0;
  double total_area = 0;
  bool triangles = true; // false if a face of the mesh is not a triangle (then nothing else is filled)
  // The closed fans of all vertices, computed once: faces of vertex v are
  // fan_faces[fan_offsets[v] .. fan_offsets[v+1]) (empty for an open or isolated fan).
  std::vector<std::size_t> fan_offsets;
  std::vector<std::size_t> fan_faces;

  std::size_t num_faces() const { return vertices.size(); }
  std::size_t num_vertices() const { return points.size(); }

  int index_in_face(std::size_t f, std::size_t v) const
  {
    for(int i = 0; i < 3; ++i)
      if(vertices[f][i] == v)
        return i;
    return -1;
  }

  double edge_length(std::size_t f, int i) const
  {
    const auto& a = points[vertices[f][i]];
    const auto& b = points[vertices[f][(i + 1) % 3]];
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
  }

  // The faces around vertex v in cyclic (counterclockwise) order, each with the index of v in it.
  // Returns false if the fan is open (a mesh border at v).
  bool fan(std::size_t v, std::vector<std::pair<std::size_t, int>>& out) const
  {
    out.clear();
    const std::size_t f0 = vertex_face[v];
    if(f0 == no_index)
      return false;
    std::size_t f = f0;
    int i = index_in_face(f, v);
    do {
      out.emplace_back(f, i);
      // The edge entering v in f is (i+2)%3; across it, the next face of the fan.
      const int e = (i + 2) % 3;
      const std::size_t g = neighbor[f][e];
      if(g == no_index)
        return false;
      i = twin[f][e];   // edge g:i goes from v to the other end
      f = g;
      if(out.size() > num_faces())
        return false;
    } while(f != f0);
    return true;
  }
};

template <class TriangleMesh, class NamedParameters>
Face_graph make_face_graph(const TriangleMesh& tm, const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, tm));
  const auto vim = get_initialized_vertex_index_map(tm, np);
  const auto fim = get_initialized_face_index_map(tm, np);

  Face_graph g;
  const std::size_t nf = static_cast<std::size_t>(std::distance(faces(tm).begin(), faces(tm).end()));
  const std::size_t nv = static_cast<std::size_t>(std::distance(vertices(tm).begin(), vertices(tm).end()));
  g.vertices.resize(nf);
  g.neighbor.assign(nf, {no_index, no_index, no_index});
  g.twin.assign(nf, {-1, -1, -1});
  g.points.resize(nv);
  g.vertex_face.assign(nv, no_index);
  for(auto v : vertices(tm)) {
    const auto& p = get(vpm, v);
    g.points[get(vim, v)] = {double(p.x()), double(p.y()), double(p.z())};
  }
  double length_sum = 0;
  std::size_t length_count = 0;
  for(auto f : faces(tm)) {
    const std::size_t fi = get(fim, f);
    auto h = halfedge(f, tm);
    if(next(next(next(h, tm), tm), tm) != h) {
      g.triangles = false;
      return g;
    }
    for(int i = 0; i < 3; ++i, h = next(h, tm)) {
      // Edge i goes from source(h) to target(h).
      g.vertices[fi][i] = get(vim, source(h, tm));
      const auto o = opposite(h, tm);
      if(!is_border(o, tm))
        g.neighbor[fi][i] = get(fim, face(o, tm));
    }
  }
  for(std::size_t f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      const std::size_t n = g.neighbor[f][i];
      if(n == no_index)
        continue;
      const std::size_t a = g.vertices[f][i], b = g.vertices[f][(i + 1) % 3];
      for(int j = 0; j < 3; ++j)
        if(g.vertices[n][j] == b && g.vertices[n][(j + 1) % 3] == a)
          g.twin[f][i] = j;
      g.vertex_face[g.vertices[f][i]] = f;
      if(f < n) {
        length_sum += g.edge_length(f, i);
        ++length_count;
      }
    }
  g.normals.resize(nf);
  g.areas.resize(nf);
  for(std::size_t f = 0; f < nf; ++f) {
    for(int i = 0; i < 3; ++i)
      if(g.vertex_face[g.vertices[f][i]] == no_index)
        g.vertex_face[g.vertices[f][i]] = f;
    const auto& a = g.points[g.vertices[f][0]];
    const auto& b = g.points[g.vertices[f][1]];
    const auto& c = g.points[g.vertices[f][2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    g.areas[f] = len / 2;
    g.total_area += len / 2;
    if(len > 0)
      g.normals[f] = {n[0] / len, n[1] / len, n[2] / len};
    else
      g.normals[f] = {0, 0, 0};
  }
  g.mean_edge_length = length_count > 0 ? length_sum / double(length_count) : 0.0;
  g.fan_offsets.assign(1, 0);
  std::vector<std::pair<std::size_t, int>> fan;
  for(std::size_t v = 0; v < nv; ++v) {
    if(g.fan(v, fan))
      for(const auto& fi : fan)
        g.fan_faces.push_back(fi.first);
    g.fan_offsets.push_back(g.fan_faces.size());
  }
  return g;
}

} // namespace labeling
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif
