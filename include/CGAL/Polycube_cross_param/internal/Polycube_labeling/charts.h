// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Machinery of Polycube_labeling.h: charts of a six-direction labeling, their boundary loops and
// arcs, and the corner vertices where three or more charts meet.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_LABELING_CHARTS_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_LABELING_CHARTS_H

#include <CGAL/Polycube_cross_param/internal/Polycube_labeling/face_graph.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <cstddef>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {
namespace labeling {

inline int axis_of(int label) { return label / 2; }
inline int sign_of(int label) { return (label % 2 == 0) ? 1 : -1; }
inline int opposite_of(int label) { return label ^ 1; }
inline int third_axis(int a, int b) { return 3 - a - b; }

// A halfedge (face, edge index in the face).
struct Half
{
  std::size_t f;
  int i;
};

struct Chart_arc
{
  std::size_t neighbor_chart;
  std::size_t first_vertex, last_vertex;
  std::size_t halfedges = 0;
  double displacement = 0; // net displacement along the arc's axis (signed)
  double length = 0;
};

struct Chart
{
  int label = -1;
  std::vector<std::size_t> faces;
  double area = 0;
  long euler = 0;
  std::vector<std::vector<Half>> loops;
  std::vector<Chart_arc> arcs; // of the first loop, in order (disk charts only)
  std::set<std::size_t> neighbors;
  bool disk() const { return euler == 1 && loops.size() == 1; }
};

struct Corner_vertex
{
  std::size_t vertex;
  std::vector<int> sector_labels;      // labels of the sectors around the vertex, cyclic
  std::vector<std::size_t> sector_charts;
  std::array<int, 3> edges_per_axis{{0, 0, 0}};
  bool opposite_contact = false;
};

struct Chart_structure
{
  std::vector<std::size_t> chart_of_face;
  std::vector<Chart> charts;
  std::vector<Corner_vertex> corners; // vertices with three or more sectors
  std::vector<std::pair<std::size_t, std::size_t>> opposite_edges; // (face, edge index)
};

inline Chart_structure analyse_charts(const Face_graph& g, const std::vector<int>& labels)
{
  Chart_structure s;
  const std::size_t nf = g.num_faces();
  s.chart_of_face.assign(nf, no_index);
  // Charts: connected components of equally labelled faces across edges.
  std::vector<std::size_t> stack;
  for(std::size_t f0 = 0; f0 < nf; ++f0) {
    if(s.chart_of_face[f0] != no_index)
      continue;
    const std::size_t c = s.charts.size();
    s.charts.emplace_back();
    Chart& chart = s.charts.back();
    chart.label = labels[f0];
    s.chart_of_face[f0] = c;
    stack.assign(1, f0);
    while(!stack.empty()) {
      const std::size_t f = stack.back();
      stack.pop_back();
      chart.faces.push_back(f);
      chart.area += g.areas[f];
      for(int i = 0; i < 3; ++i) {
        const std::size_t n = g.neighbor[f][i];
        if(n != no_index && s.chart_of_face[n] == no_index && labels[n] == chart.label) {
          s.chart_of_face[n] = c;
          stack.push_back(n);
        }
      }
    }
  }
  auto in_chart = [&](std::size_t f, std::size_t c) { return f != no_index && s.chart_of_face[f] == c; };

  // Euler characteristic V - E + F of each chart, and its boundary loops (flags per halfedge and
  // a vertex stamp instead of sets: this runs once per repair trial).
  std::vector<char> done(3 * nf, 0);
  std::vector<std::size_t> vertex_stamp(g.num_vertices(), no_index);
  for(std::size_t c = 0; c < s.charts.size(); ++c) {
    Chart& chart = s.charts[c];
    long nverts = 0, interior_edges2 = 0, boundary_edges = 0;
    std::vector<std::size_t> boundary;
    for(std::size_t f : chart.faces)
      for(int i = 0; i < 3; ++i) {
        const std::size_t v = g.vertices[f][i];
        if(vertex_stamp[v] != c) {
          vertex_stamp[v] = c;
          ++nverts;
        }
        if(in_chart(g.neighbor[f][i], c))
          ++interior_edges2;
        else {
          ++boundary_edges;
          boundary.push_back(3 * f + std::size_t(i));
          if(g.neighbor[f][i] != no_index)
            chart.neighbors.insert(s.chart_of_face[g.neighbor[f][i]]);
        }
      }
    chart.euler = nverts - (interior_edges2 / 2 + boundary_edges) + long(chart.faces.size());
    // Chain boundary halfedges into loops: after (f,i) comes the next boundary halfedge of the chart
    // leaving the end vertex, found by turning around it inside the chart.
    for(std::size_t start : boundary) {
      if(done[start])
        continue;
      std::vector<Half> loop;
      std::size_t h = start;
      std::size_t guard = 0;
      do {
        done[h] = 1;
        std::size_t f = h / 3;
        loop.push_back(Half{f, int(h % 3)});
        int e = (int(h % 3) + 1) % 3;
        while(in_chart(g.neighbor[f][e], c)) {
          const int t = g.twin[f][e];
          f = g.neighbor[f][e];
          e = (t + 1) % 3;
        }
        h = 3 * f + std::size_t(e);
      } while(h != start && ++guard <= boundary.size());
      chart.loops.push_back(std::move(loop));
    }
  }

  // Arcs of the boundary of each disk chart: maximal runs with one neighbouring chart.
  for(std::size_t c = 0; c < s.charts.size(); ++c) {
    Chart& chart = s.charts[c];
    if(!chart.disk())
      continue;
    const std::vector<Half>& loop = chart.loops.front();
    auto nb = [&](const Half& h) {
      const std::size_t n = g.neighbor[h.f][h.i];
      return n == no_index ? no_index : s.chart_of_face[n];
    };
    // Start at a change of neighbour if there is one.
    std::size_t start = 0;
    for(std::size_t k = 0; k < loop.size(); ++k)
      if(nb(loop[k]) != nb(loop[(k + loop.size() - 1) % loop.size()])) {
        start = k;
        break;
      }
    for(std::size_t k = 0; k < loop.size(); ++k) {
      const Half& h = loop[(start + k) % loop.size()];
      const std::size_t n = nb(h);
      const std::size_t a = g.vertices[h.f][h.i], b = g.vertices[h.f][(h.i + 1) % 3];
      if(chart.arcs.empty() || chart.arcs.back().neighbor_chart != n) {
        Chart_arc arc;
        arc.neighbor_chart = n;
        arc.first_vertex = a;
        chart.arcs.push_back(arc);
      }
      Chart_arc& arc = chart.arcs.back();
      arc.last_vertex = b;
      ++arc.halfedges;
      arc.length += g.edge_length(h.f, h.i);
    }
    for(Chart_arc& arc : chart.arcs) {
      if(arc.neighbor_chart == no_index)
        continue;
      const int na = s.charts[arc.neighbor_chart].label;
      if(axis_of(na) == axis_of(chart.label))
        continue; // opposite labels: no axis (reported elsewhere)
      const int ax = third_axis(axis_of(na), axis_of(chart.label));
      arc.displacement = g.points[arc.last_vertex][ax] - g.points[arc.first_vertex][ax];
    }
  }

  // Opposite labels across an edge.
  for(std::size_t f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      const std::size_t n = g.neighbor[f][i];
      if(n != no_index && f < n && labels[n] == opposite_of(labels[f]))
        s.opposite_edges.emplace_back(f, i);
    }

  // Corner vertices: three or more sectors (runs of equally labelled faces) around the vertex.
  for(std::size_t v = 0; v < g.num_vertices(); ++v) {
    const std::size_t* fan = g.fan_faces.data() + g.fan_offsets[v];
    const std::size_t fs = g.fan_offsets[v + 1] - g.fan_offsets[v];
    if(fs < 3)
      continue;
    std::size_t changes = 0;
    for(std::size_t k = 0; k < fs; ++k)
      if(labels[fan[k]] != labels[fan[(k + 1) % fs]])
        ++changes;
    if(changes < 3)
      continue;
    Corner_vertex cv;
    cv.vertex = v;
    std::size_t first = 0;
    while(labels[fan[first]] == labels[fan[(first + fs - 1) % fs]])
      ++first;
    for(std::size_t k = 0; k < fs; ++k) {
      const std::size_t f = fan[(first + k) % fs];
      if(cv.sector_labels.empty() || cv.sector_labels.back() != labels[f]) {
        cv.sector_labels.push_back(labels[f]);
        cv.sector_charts.push_back(s.chart_of_face[f]);
      }
    }
    for(std::size_t k = 0; k < cv.sector_labels.size(); ++k) {
      const int a = cv.sector_labels[k], b = cv.sector_labels[(k + 1) % cv.sector_labels.size()];
      if(axis_of(a) == axis_of(b))
        cv.opposite_contact = true;
      else
        ++cv.edges_per_axis[third_axis(axis_of(a), axis_of(b))];
    }
    s.corners.push_back(std::move(cv));
  }
  return s;
}

// A polycube vertex can have this cyclic sequence of boundary edges: the edge axes pair up two by
// two, leaving nothing or one edge of each axis, and use at least two axes (Mestrallet et al. 2025).
inline bool corner_is_possible(const Corner_vertex& cv)
{
  if(cv.opposite_contact)
    return false;
  const auto& c = cv.edges_per_axis;
  const int used = (c[0] > 0) + (c[1] > 0) + (c[2] > 0);
  if(used < 2)
    return false;
  return (c[0] % 2 == c[1] % 2) && (c[1] % 2 == c[2] % 2);
}

// Turning number of a disk chart's boundary, in quarter turns (4 for a polygon of a polycube face).
// Each arc runs along the axis orthogonal to its two charts. Its direction is the sign of the net
// displacement of its end points along that axis when that displacement is at least
// `free_ratio` times the arc's length; otherwise (an arc the mesh does not extend along its axis,
// e.g. the end of a thin step) both directions are tried. Returns true if some choice of the free
// directions gives 4 quarter turns without a reversal; `quarter_turns`, `left`, `right` and
// `reversals` describe the geometric choice (or the successful one).
inline bool chart_turning(const Chart& chart, const std::vector<Chart>& charts, int& quarter_turns, int& left, int& right,
                          int& reversals, double free_ratio = 0.2)
{
  quarter_turns = left = right = reversals = 0;
  if(chart.arcs.size() < 2)
    return false; // one arc (or none): no corner at all
  const int n = chart.label;
  std::vector<std::array<int, 3>> t;
  std::vector<std::size_t> free_arcs;
  for(const Chart_arc& arc : chart.arcs) {
    if(arc.neighbor_chart == no_index)
      return false;
    const int na = charts[arc.neighbor_chart].label;
    if(axis_of(na) == axis_of(n))
      return false;
    std::array<int, 3> d{{0, 0, 0}};
    d[std::size_t(third_axis(axis_of(na), axis_of(n)))] = arc.displacement >= 0 ? 1 : -1;
    if(std::abs(arc.displacement) < free_ratio * arc.length && free_arcs.size() < 12)
      free_arcs.push_back(t.size());
    t.push_back(d);
  }
  std::array<int, 3> nv{{0, 0, 0}};
  nv[std::size_t(axis_of(n))] = sign_of(n);
  auto evaluate = [&](int& q, int& l, int& r, int& rev) {
    q = l = r = rev = 0;
    for(std::size_t k = 0; k < t.size(); ++k) {
      const auto& a = t[k];
      const auto& b = t[(k + 1) % t.size()];
      const int cross[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
      const int turn = cross[0] * nv[0] + cross[1] * nv[1] + cross[2] * nv[2];
      if(turn > 0)
        ++l;
      else if(turn < 0)
        ++r;
      else if(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] < 0)
        ++rev;
    }
    q = l - r;
    return rev == 0 && q == 4;
  };
  if(evaluate(quarter_turns, left, right, reversals))
    return true;
  const std::vector<std::array<int, 3>> geometric = t;
  for(std::size_t mask = 1; mask < (std::size_t(1) << free_arcs.size()); ++mask) {
    t = geometric;
    for(std::size_t k = 0; k < free_arcs.size(); ++k)
      if(mask & (std::size_t(1) << k))
        for(int& c : t[free_arcs[k]])
          c = -c;
    int q, l, r, rev;
    if(evaluate(q, l, r, rev)) {
      quarter_turns = q;
      left = l;
      right = r;
      reversals = rev;
      return true;
    }
  }
  return false;
}

} // namespace labeling
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif
