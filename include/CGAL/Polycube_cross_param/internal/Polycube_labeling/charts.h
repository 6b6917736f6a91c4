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
#include <deque>
#include <functional>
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

inline void chart_loops(const Face_graph& g, Chart_structure& s, std::size_t c, const std::vector<std::size_t>& boundary,
                        std::vector<char>& done);

// Euler characteristic V - E + F of chart c, its boundary loops and its neighbours (flags per
// halfedge and a vertex stamp instead of sets: this runs for every chart a repair trial touches).
// `done` (3 flags per face) and `vertex_stamp` (per vertex) are scratch arrays: the flags of the
// chart's boundary halfedges are set, and the stamps of its vertices become c.
inline void chart_topology(const Face_graph& g, Chart_structure& s, std::size_t c, std::vector<char>& done,
                           std::vector<std::size_t>& vertex_stamp)
{
  auto in_chart = [&](std::size_t f) { return f != no_index && s.chart_of_face[f] == c; };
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
      if(in_chart(g.neighbor[f][i]))
        ++interior_edges2;
      else {
        ++boundary_edges;
        boundary.push_back(3 * f + std::size_t(i));
      }
    }
  chart.euler = nverts - (interior_edges2 / 2 + boundary_edges) + long(chart.faces.size());
  chart_loops(g, s, c, boundary, done);
}

// The boundary loops of chart c from its boundary halfedges (3 f + i, every one of them, in any
// order; loops start at the first one not yet chained), and its neighbours.
inline void chart_loops(const Face_graph& g, Chart_structure& s, std::size_t c, const std::vector<std::size_t>& boundary,
                        std::vector<char>& done)
{
  auto in_chart = [&](std::size_t f) { return f != no_index && s.chart_of_face[f] == c; };
  Chart& chart = s.charts[c];
  chart.loops.clear();
  chart.neighbors.clear();
  for(std::size_t h : boundary)
    if(g.neighbor[h / 3][h % 3] != no_index)
      chart.neighbors.insert(s.chart_of_face[g.neighbor[h / 3][h % 3]]);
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
      while(in_chart(g.neighbor[f][e])) {
        const int t = g.twin[f][e];
        f = g.neighbor[f][e];
        e = (t + 1) % 3;
      }
      h = 3 * f + std::size_t(e);
    } while(h != start && ++guard <= boundary.size());
    chart.loops.push_back(std::move(loop));
  }
}

// The chart across the boundary half-edge h of a chart (no_index on a mesh border).
inline std::size_t loop_neighbour(const Face_graph& g, const Chart_structure& s, const Half& h)
{
  const std::size_t n = g.neighbor[h.f][std::size_t(h.i)];
  return n == no_index ? no_index : s.chart_of_face[n];
}

// The first position of a boundary loop where the neighbouring chart changes (0 if it never does).
inline std::size_t loop_run_start(const Face_graph& g, const Chart_structure& s, const std::vector<Half>& loop)
{
  for(std::size_t k = 0; k < loop.size(); ++k)
    if(loop_neighbour(g, s, loop[k]) != loop_neighbour(g, s, loop[(k + loop.size() - 1) % loop.size()]))
      return k;
  return 0;
}

// The arcs of the boundary of a disk chart: maximal runs with one neighbouring chart.
inline void chart_arcs(const Face_graph& g, Chart_structure& s, std::size_t c)
{
  Chart& chart = s.charts[c];
  chart.arcs.clear();
  if(!chart.disk())
    return;
  const std::vector<Half>& loop = chart.loops.front();
  auto nb = [&](const Half& h) { return loop_neighbour(g, s, h); };
  const std::size_t start = loop_run_start(g, s, loop);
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

// The corner at vertex v (three or more sectors, runs of equally labelled faces, around it), if
// there is one: returns false otherwise.
inline bool corner_at(const Face_graph& g, const Chart_structure& s, const std::vector<int>& labels, std::size_t v,
                      Corner_vertex& cv)
{
  const std::size_t* fan = g.fan_faces.data() + g.fan_offsets[v];
  const std::size_t fs = g.fan_offsets[v + 1] - g.fan_offsets[v];
  if(fs < 3)
    return false;
  std::size_t changes = 0;
  for(std::size_t k = 0; k < fs; ++k)
    if(labels[fan[k]] != labels[fan[(k + 1) % fs]])
      ++changes;
  if(changes < 3)
    return false;
  cv = Corner_vertex();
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
  return true;
}

// Flood fill of the chart containing face f0 (not yet in a chart), appended to s.charts; faces in
// depth-first order from f0, as the full analysis numbers them.
inline void flood_chart(const Face_graph& g, Chart_structure& s, const std::vector<int>& labels, std::size_t f0,
                        std::vector<std::size_t>& stack)
{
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

inline Chart_structure analyse_charts(const Face_graph& g, const std::vector<int>& labels)
{
  Chart_structure s;
  const std::size_t nf = g.num_faces();
  s.chart_of_face.assign(nf, no_index);
  // Charts: connected components of equally labelled faces across edges, numbered by their
  // smallest face.
  std::vector<std::size_t> stack;
  for(std::size_t f0 = 0; f0 < nf; ++f0)
    if(s.chart_of_face[f0] == no_index)
      flood_chart(g, s, labels, f0, stack);
  std::vector<char> done(3 * nf, 0);
  std::vector<std::size_t> vertex_stamp(g.num_vertices(), no_index);
  for(std::size_t c = 0; c < s.charts.size(); ++c)
    chart_topology(g, s, c, done, vertex_stamp);
  for(std::size_t c = 0; c < s.charts.size(); ++c)
    chart_arcs(g, s, c);

  // Opposite labels across an edge.
  for(std::size_t f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      const std::size_t n = g.neighbor[f][i];
      if(n != no_index && f < n && labels[n] == opposite_of(labels[f]))
        s.opposite_edges.emplace_back(f, i);
    }

  // Corner vertices: three or more sectors (runs of equally labelled faces) around the vertex.
  Corner_vertex cv;
  for(std::size_t v = 0; v < g.num_vertices(); ++v)
    if(corner_at(g, s, labels, v, cv))
      s.corners.push_back(std::move(cv));
  return s;
}

// The chart structure of `labels`, from the structure `old` of the labels before an edit that
// changed (at most) the faces `edited`: the charts the edit touches (those of the edited faces and
// of their edge neighbours) are flooded again, the others are kept; the result is the one of
// `analyse_charts(g, labels)`, with the same numbering (charts by their smallest face), face
// orders, loops, arcs, corners and opposite edges. The cost is linear in the touched charts, plus
// copies of the per-face chart indices and of the kept charts.
inline Chart_structure update_charts(const Face_graph& g, const Chart_structure& old, const std::vector<int>& labels,
                                     const std::vector<std::size_t>& edited)
{
  const std::size_t nf = g.num_faces();
  std::vector<char> touched(old.charts.size(), 0);
  std::vector<char> is_edited(nf, 0);
  for(std::size_t f : edited) {
    is_edited[f] = 1;
    touched[old.chart_of_face[f]] = 1;
    for(int i = 0; i < 3; ++i)
      if(g.neighbor[f][i] != no_index)
        touched[old.chart_of_face[g.neighbor[f][i]]] = 1;
  }
  // The new charts, in a temporary numbering: the kept charts first, then the flooded ones.
  Chart_structure t;
  t.chart_of_face.assign(nf, no_index);
  std::vector<std::size_t> kept_id(old.charts.size(), no_index);
  for(std::size_t c = 0; c < old.charts.size(); ++c) {
    if(touched[c])
      continue;
    kept_id[c] = t.charts.size();
    t.charts.push_back(old.charts[c]);
  }
  for(std::size_t f = 0; f < nf; ++f)
    if(!touched[old.chart_of_face[f]])
      t.chart_of_face[f] = kept_id[old.chart_of_face[f]];
  const std::size_t first_new = t.charts.size();
  // Big touched charts that the edit only trims or extends (the faces they keep stay connected,
  // and they merge with no other chart) are updated locally: their Euler characteristic from the
  // changes at the edited faces, their loops from the old ones and the halfedges near the edit.
  // The others are flooded again.
  std::vector<std::vector<std::size_t>> fast_boundary;
  {
    std::vector<std::size_t> owner;
    const std::size_t big = 8 * edited.size() + 256;
    for(std::size_t c = 0; c < old.charts.size(); ++c) {
      if(!touched[c] || old.charts[c].faces.size() <= big)
        continue;
      if(owner.empty())
        owner.assign(nf, no_index);
      const int label = old.charts[c].label;
      auto in_rem = [&](std::size_t f) { return f != no_index && old.chart_of_face[f] == c && !is_edited[f]; };
      // The kept faces stay connected: a breadth-first search from those along the edit, each
      // search merging with those it meets, until one is left (bounded; a split or an exhausted
      // budget falls back to the flood).
      std::vector<std::size_t> queue, parent;
      for(std::size_t f : edited)
        for(int i = 0; i < 3; ++i) {
          const std::size_t n = g.neighbor[f][i];
          if(in_rem(n) && owner[n] == no_index) {
            owner[n] = parent.size();
            parent.push_back(parent.size());
            queue.push_back(n);
          }
        }
      if(queue.empty())
        continue;
      const std::size_t seeds = queue.size();
      auto find = [&](std::size_t x) {
        while(parent[x] != x)
          x = parent[x] = parent[parent[x]];
        return x;
      };
      std::size_t sets = seeds;
      const std::size_t budget = 64 * edited.size() + 4096;
      for(std::size_t head = 0; sets > 1 && head < queue.size() && queue.size() <= budget; ++head) {
        const std::size_t f = queue[head];
        for(int i = 0; i < 3; ++i) {
          const std::size_t n = g.neighbor[f][i];
          if(!in_rem(n))
            continue;
          if(owner[n] == no_index) {
            owner[n] = owner[f];
            queue.push_back(n);
          } else {
            const std::size_t x = find(owner[f]), y = find(owner[n]);
            if(x != y) {
              parent[x] = y;
              --sets;
            }
          }
        }
      }
      if(sets > 1)
        continue;
      // The edited faces of the chart's label joined to it; another chart of that label met on
      // the way would merge: flood instead.
      const std::size_t id = t.charts.size();
      std::vector<std::size_t> added;
      bool merges = false;
      for(std::size_t k = 0; k < seeds; ++k) {
        const std::size_t x = queue[k];
        for(int i = 0; i < 3; ++i) {
          const std::size_t f = g.neighbor[x][i];
          if(f != no_index && is_edited[f] && labels[f] == label && t.chart_of_face[f] == no_index) {
            t.chart_of_face[f] = id;
            added.push_back(f);
          }
        }
      }
      for(std::size_t k = 0; k < added.size() && !merges; ++k)
        for(int i = 0; i < 3; ++i) {
          const std::size_t n = g.neighbor[added[k]][i];
          if(n == no_index || labels[n] != label)
            continue;
          if(is_edited[n]) {
            if(t.chart_of_face[n] == no_index) {
              t.chart_of_face[n] = id;
              added.push_back(n);
            }
          } else if(old.chart_of_face[n] != c) {
            merges = true;
            break;
          }
        }
      if(merges) {
        for(std::size_t f : added)
          t.chart_of_face[f] = no_index;
        continue;
      }
      t.charts.emplace_back();
      Chart& chart = t.charts.back();
      const Chart& before = old.charts[c];
      chart.label = label;
      chart.faces.reserve(before.faces.size() + added.size());
      chart.area = before.area;
      for(std::size_t f : before.faces)
        if(!is_edited[f]) {
          chart.faces.push_back(f);
          t.chart_of_face[f] = id;
        } else
          chart.area -= g.areas[f];
      for(std::size_t f : added) {
        chart.faces.push_back(f);
        chart.area += g.areas[f];
      }
      std::swap(chart.faces.front(), *std::min_element(chart.faces.begin(), chart.faces.end()));
      // Euler characteristic: the vertices, edges and faces that enter or leave the chart are
      // those of the edited faces.
      long dv = 0, de = 0;
      std::vector<std::size_t> verts;
      for(std::size_t f : edited)
        for(int i = 0; i < 3; ++i) {
          verts.push_back(g.vertices[f][i]);
          const std::size_t n = g.neighbor[f][i];
          if(n != no_index && is_edited[n] && n < f)
            continue; // counted from n
          const bool was = old.chart_of_face[f] == c || (n != no_index && old.chart_of_face[n] == c);
          const bool is = t.chart_of_face[f] == id || (n != no_index && t.chart_of_face[n] == id);
          de += long(is) - long(was);
        }
      std::sort(verts.begin(), verts.end());
      verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
      bool closed_fans = true;
      for(std::size_t v : verts)
        closed_fans = closed_fans && g.fan_offsets[v + 1] > g.fan_offsets[v];
      if(!closed_fans) {
        // A mesh border at the edit (no fan to count the vertices with): flood instead.
        for(std::size_t f : chart.faces)
          t.chart_of_face[f] = no_index;
        t.charts.pop_back();
        continue;
      }
      for(std::size_t v : verts) {
        bool was = false, is = false;
        for(std::size_t k = g.fan_offsets[v]; k < g.fan_offsets[v + 1]; ++k) {
          was = was || old.chart_of_face[g.fan_faces[k]] == c;
          is = is || t.chart_of_face[g.fan_faces[k]] == id;
        }
        dv += long(is) - long(was);
      }
      chart.euler = before.euler + dv - de + (long(chart.faces.size()) - long(before.faces.size()));
      // Boundary halfedges: the old ones still on the boundary, and those of the faces along
      // the edit (the seeds and the added faces).
      std::vector<std::size_t> boundary;
      auto consider = [&](std::size_t f, int i) {
        const std::size_t n = g.neighbor[f][i];
        if(t.chart_of_face[f] == id && (n == no_index || t.chart_of_face[n] != id))
          boundary.push_back(3 * f + std::size_t(i));
      };
      for(const std::vector<Half>& loop : before.loops)
        for(const Half& h : loop)
          consider(h.f, h.i);
      for(std::size_t k = 0; k < seeds; ++k)
        for(int i = 0; i < 3; ++i)
          consider(queue[k], i);
      for(std::size_t f : added)
        for(int i = 0; i < 3; ++i)
          consider(f, i);
      std::sort(boundary.begin(), boundary.end());
      boundary.erase(std::unique(boundary.begin(), boundary.end()), boundary.end());
      fast_boundary.push_back(std::move(boundary));
    }
  }
  const std::size_t first_flooded = t.charts.size();
  // The faces without a chart are those of the other touched charts: flooded from the smallest.
  std::vector<std::size_t> stack;
  for(std::size_t f = 0; f < nf; ++f)
    if(t.chart_of_face[f] == no_index)
      flood_chart(g, t, labels, f, stack);
  // Renumber by smallest face (the first face of each chart).
  std::vector<std::size_t> order(t.charts.size());
  for(std::size_t c = 0; c < order.size(); ++c)
    order[c] = c;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return t.charts[a].faces.front() < t.charts[b].faces.front(); });
  std::vector<std::size_t> new_id(t.charts.size());
  for(std::size_t k = 0; k < order.size(); ++k)
    new_id[order[k]] = k;
  Chart_structure s;
  s.chart_of_face.resize(nf);
  for(std::size_t f = 0; f < nf; ++f)
    s.chart_of_face[f] = new_id[t.chart_of_face[f]];
  s.charts.resize(t.charts.size());
  for(std::size_t c = 0; c < t.charts.size(); ++c)
    s.charts[new_id[c]] = std::move(t.charts[c]);
  // Topology of the flooded charts; neighbours (renumbered) of the kept ones; arcs of all.
  std::vector<char> done(3 * nf, 0);
  std::vector<std::size_t> vertex_stamp(g.num_vertices(), no_index);
  for(std::size_t c = first_new; c < first_flooded; ++c)
    chart_loops(g, s, new_id[c], fast_boundary[c - first_new], done);
  for(std::size_t c = first_flooded; c < order.size(); ++c)
    chart_topology(g, s, new_id[c], done, vertex_stamp);
  // A kept chart whose neighbours are all kept only has its neighbours renumbered; the others
  // get their neighbours and arcs again.
  std::vector<std::size_t> old_to_new(old.charts.size(), no_index);
  for(std::size_t c = 0; c < old.charts.size(); ++c)
    if(kept_id[c] != no_index)
      old_to_new[c] = new_id[kept_id[c]];
  std::vector<char> arcs_done(s.charts.size(), 0);
  for(std::size_t c = 0; c < old.charts.size(); ++c) {
    if(kept_id[c] == no_index)
      continue;
    Chart& chart = s.charts[old_to_new[c]];
    bool all_kept = true;
    for(std::size_t n : chart.neighbors)
      all_kept = all_kept && old_to_new[n] != no_index;
    if(all_kept) {
      std::set<std::size_t> renumbered;
      for(std::size_t n : chart.neighbors)
        renumbered.insert(renumbered.end(), old_to_new[n]);
      chart.neighbors.swap(renumbered);
      for(Chart_arc& arc : chart.arcs)
        if(arc.neighbor_chart != no_index)
          arc.neighbor_chart = old_to_new[arc.neighbor_chart];
      arcs_done[old_to_new[c]] = 1;
      continue;
    }
    chart.neighbors.clear();
    for(const std::vector<Half>& loop : chart.loops)
      for(const Half& h : loop)
        if(g.neighbor[h.f][h.i] != no_index)
          chart.neighbors.insert(s.chart_of_face[g.neighbor[h.f][h.i]]);
  }
  for(std::size_t c = 0; c < s.charts.size(); ++c)
    if(!arcs_done[c])
      chart_arcs(g, s, c);
  // Opposite edges: the old ones away from the edit, and those of the edited faces.
  for(const auto& e : old.opposite_edges)
    if(!is_edited[e.first] && !is_edited[g.neighbor[e.first][e.second]])
      s.opposite_edges.push_back(e);
  for(std::size_t f : edited)
    for(int i = 0; i < 3; ++i) {
      const std::size_t n = g.neighbor[f][i];
      if(n == no_index || labels[n] != opposite_of(labels[f]))
        continue;
      if(f < n)
        s.opposite_edges.emplace_back(f, i);
      else if(!is_edited[n])
        s.opposite_edges.emplace_back(n, g.twin[f][i]);
    }
  std::sort(s.opposite_edges.begin(), s.opposite_edges.end());
  s.opposite_edges.erase(std::unique(s.opposite_edges.begin(), s.opposite_edges.end()), s.opposite_edges.end());
  // Corners: at the old corners and at the vertices of the edited faces, in vertex order.
  std::vector<std::size_t> verts;
  verts.reserve(old.corners.size() + 3 * edited.size());
  for(const Corner_vertex& cv : old.corners)
    verts.push_back(cv.vertex);
  for(std::size_t f : edited)
    for(int i = 0; i < 3; ++i)
      verts.push_back(g.vertices[f][i]);
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  Corner_vertex cv;
  for(std::size_t v : verts)
    if(corner_at(g, s, labels, v, cv))
      s.corners.push_back(std::move(cv));
  return s;
}

// An arc whose polycube edge has no length: the charts of the arc's axis at its two end corners
// lie on one plane.
struct Degenerate_arc
{
  std::size_t chart_a, chart_b;   // the two charts of the arc (chart_a < chart_b)
  std::size_t first, last;        // its end corners
  int axis;                       // the axis the arc runs along
  std::size_t end_chart_first;    // the chart of that axis at `first`
  std::size_t end_chart_last;     // the chart of that axis at `last`
};

// Plane groups: charts of one axis meeting at a corner lie on one plane; the groups are the
// connected components of that relation over all corners (as the map stage builds them).
inline std::vector<std::size_t> plane_groups(const Chart_structure& s)
{
  std::vector<std::size_t> parent(s.charts.size());
  for(std::size_t c = 0; c < parent.size(); ++c)
    parent[c] = c;
  auto find = [&](std::size_t x) {
    while(parent[x] != x)
      x = parent[x] = parent[parent[x]];
    return x;
  };
  for(const Corner_vertex& cv : s.corners)
    for(std::size_t i = 0; i < cv.sector_charts.size(); ++i)
      for(std::size_t j = i + 1; j < cv.sector_charts.size(); ++j) {
        const std::size_t a = cv.sector_charts[i], b = cv.sector_charts[j];
        if(a != b && axis_of(s.charts[a].label) == axis_of(s.charts[b].label))
          parent[find(a)] = find(b);
      }
  for(std::size_t c = 0; c < parent.size(); ++c)
    parent[c] = find(c);
  return parent;
}

// Every arc between two disk charts of different axes whose end corners touch one plane group
// along the arc's axis (its polycube edge would have zero length), once per arc.
inline std::vector<Degenerate_arc> degenerate_arcs(const Chart_structure& s, std::size_t num_vertices)
{
  std::vector<Degenerate_arc> out;
  if(s.corners.empty())
    return out;
  const std::vector<std::size_t> group = plane_groups(s);
  std::vector<std::size_t> corner_of(num_vertices, no_index);
  for(std::size_t k = 0; k < s.corners.size(); ++k)
    corner_of[s.corners[k].vertex] = k;
  auto chart_of_axis = [&](std::size_t v, int axis) {
    if(corner_of[v] == no_index)
      return no_index;
    for(std::size_t c : s.corners[corner_of[v]].sector_charts)
      if(axis_of(s.charts[c].label) == axis)
        return c;
    return no_index;
  };
  std::set<std::array<std::size_t, 4>> seen;
  for(std::size_t c = 0; c < s.charts.size(); ++c) {
    const Chart& chart = s.charts[c];
    if(!chart.disk() || chart.arcs.size() < 2)
      continue;
    for(const Chart_arc& arc : chart.arcs) {
      const std::size_t n = arc.neighbor_chart;
      if(n == no_index || axis_of(s.charts[n].label) == axis_of(chart.label))
        continue;
      const int ax = third_axis(axis_of(s.charts[n].label), axis_of(chart.label));
      const std::size_t cp = chart_of_axis(arc.first_vertex, ax), cq = chart_of_axis(arc.last_vertex, ax);
      if(cp == no_index || cq == no_index || group[cp] != group[cq])
        continue;
      const std::array<std::size_t, 4> key{{(std::min)(c, n), (std::max)(c, n),
                                            (std::min)(arc.first_vertex, arc.last_vertex),
                                            (std::max)(arc.first_vertex, arc.last_vertex)}};
      if(!seen.insert(key).second)
        continue;
      out.push_back(Degenerate_arc{key[0], key[1], arc.first_vertex, arc.last_vertex, ax, cp, cq});
    }
  }
  return out;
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

// Directions of the polycube edges. Every arc between two disk charts is one polycube edge, walked
// forward by one chart and backward by the other; its direction along its axis is one value for
// both. The mesh decides it where the displacement of the arc's ends is at least `free_ratio`
// times its length; the other (free) directions are searched so that every disk chart turns by
// four quarter turns without reversal with the same values as its neighbours.
struct Edge_direction
{
  std::size_t chart_a, chart_b; // chart_a < chart_b
  std::size_t first, last;      // as walked along the boundary of chart_a (chart_a on the left)
  int axis = 0;
  int direction = 0;            // +1: from first to last along +axis; -1: along -axis
  bool free = false;            // the mesh leaves the direction open
  bool reversed = false;        // decided by the mesh, but reversed to break a cycle of the mesh's plane order
};

struct Edge_directions
{
  std::vector<Edge_direction> edges;
  // Disk charts whose boundary turns wrongly with the chosen directions although some choice of
  // their own free directions would be right (the choices of two charts disagree on an edge).
  std::vector<std::size_t> inconsistent_charts;
  bool complete = true; // false when the search ran out of budget (then no chart is blamed)
  // An edge on a cycle of the plane order the chosen directions imply (no plane coordinates can
  // give every edge a positive length), or no_index. When the directions the mesh decides have a
  // cycle on their own, the decided edges of that cycle's strongly connected component are
  // searched too (the map stage would have to reverse some of them); the cycle is then reported
  // only when that search was complete.
  std::size_t cycle_edge = no_index;
  std::vector<std::size_t> cycle; // the edges of that cycle
  // A cycle of the plane order among the directions the mesh decides on its own, or empty.
  std::vector<std::size_t> mesh_cycle;
  // The decided edges the search may reverse (both end groups in one strongly connected
  // component of the plane order the mesh decides).
  std::vector<std::size_t> contested;
  // The plane groups (`plane_groups()`) at the two ends of the edges of `mesh_cycle` and of
  // `cycle`, sorted, without repetition.
  std::vector<std::size_t> cycle_groups;
};

// `resolve_mesh_cycles`: when the directions the mesh decides have a cycle, search the decided
// edges of its strongly connected component too and report a cycle no choice breaks (the check);
// false: keep the mesh's directions and report no cycle then (the plain repair's objective, as
// before the seventh session, so that the labelings it finds valid stay the same).
inline Edge_directions edge_directions(const Chart_structure& s, double free_ratio = 0.2, std::size_t budget = 20000,
                                       bool resolve_mesh_cycles = true)
{
  Edge_directions r;
  const std::size_t nc = s.charts.size();
  // Per chart: (edge, +1 if the chart walks it from first to last) in boundary order; empty when
  // the chart is not a disk or has an arc that cannot be a polycube edge.
  std::vector<std::vector<std::pair<std::size_t, int>>> walk(nc);
  std::map<std::array<std::size_t, 4>, std::size_t> index;
  for(std::size_t c = 0; c < nc; ++c) {
    const Chart& chart = s.charts[c];
    if(!chart.disk() || chart.arcs.size() < 2)
      continue;
    bool ok = true;
    for(const Chart_arc& arc : chart.arcs)
      if(arc.neighbor_chart == no_index || axis_of(s.charts[arc.neighbor_chart].label) == axis_of(chart.label))
        ok = false;
    if(!ok)
      continue;
    for(const Chart_arc& arc : chart.arcs) {
      const std::size_t n = arc.neighbor_chart;
      const bool forward = c < n;
      const std::array<std::size_t, 4> key{{forward ? c : n, forward ? n : c, forward ? arc.first_vertex : arc.last_vertex,
                                            forward ? arc.last_vertex : arc.first_vertex}};
      auto it = index.find(key);
      if(it == index.end()) {
        Edge_direction e;
        e.chart_a = key[0];
        e.chart_b = key[1];
        e.first = key[2];
        e.last = key[3];
        e.axis = third_axis(axis_of(s.charts[n].label), axis_of(chart.label));
        const double d = forward ? arc.displacement : -arc.displacement;
        e.direction = d >= 0 ? 1 : -1;
        e.free = std::abs(arc.displacement) < free_ratio * arc.length;
        it = index.emplace(key, r.edges.size()).first;
        r.edges.push_back(e);
      }
      walk[c].emplace_back(it->second, forward ? 1 : -1);
    }
  }
  auto turns_right = [&](std::size_t c, const std::vector<int>& value) {
    const int n = s.charts[c].label;
    std::array<int, 3> nv{{0, 0, 0}};
    nv[std::size_t(axis_of(n))] = sign_of(n);
    int q = 0;
    const auto& w = walk[c];
    for(std::size_t k = 0; k < w.size(); ++k) {
      std::array<int, 3> a{{0, 0, 0}}, b{{0, 0, 0}};
      const std::size_t e = w[k].first, f = w[(k + 1) % w.size()].first;
      a[std::size_t(r.edges[e].axis)] = value[e] * w[k].second;
      b[std::size_t(r.edges[f].axis)] = value[f] * w[(k + 1) % w.size()].second;
      const int cross[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
      const int turn = cross[0] * nv[0] + cross[1] * nv[1] + cross[2] * nv[2];
      if(turn == 0 && a[0] * b[0] + a[1] * b[1] + a[2] * b[2] < 0)
        return false;
      q += turn;
    }
    return q == 4;
  };
  std::vector<int> value(r.edges.size());
  for(std::size_t e = 0; e < r.edges.size(); ++e)
    value[e] = r.edges[e].direction;
  // Plane groups at the two ends of every edge, along its axis.
  const std::vector<std::size_t> group = plane_groups(s);
  std::map<std::size_t, std::size_t> corner_index;
  for(std::size_t k = 0; k < s.corners.size(); ++k)
    corner_index.emplace(s.corners[k].vertex, k);
  auto end_group = [&](std::size_t v, int axis) {
    const auto it = corner_index.find(v);
    if(it != corner_index.end())
      for(std::size_t c : s.corners[it->second].sector_charts)
        if(axis_of(s.charts[c].label) == axis)
          return group[c];
    return no_index;
  };
  std::vector<std::size_t> group_first(r.edges.size()), group_last(r.edges.size());
  for(std::size_t e = 0; e < r.edges.size(); ++e) {
    group_first[e] = end_group(r.edges[e].first, r.edges[e].axis);
    group_last[e] = end_group(r.edges[e].last, r.edges[e].axis);
  }
  // A cycle of "lower plane -> higher plane" over the edges marked in `use`; its edges, or empty.
  auto find_cycle = [&](const std::vector<char>& use) {
    std::vector<std::vector<std::pair<std::size_t, std::size_t>>> out_edges(nc); // (to, edge)
    for(std::size_t e = 0; e < r.edges.size(); ++e) {
      if(!use[e] || group_first[e] == no_index || group_last[e] == no_index || group_first[e] == group_last[e])
        continue;
      if(value[e] > 0)
        out_edges[group_first[e]].emplace_back(group_last[e], e);
      else
        out_edges[group_last[e]].emplace_back(group_first[e], e);
    }
    std::vector<int> state(nc, 0);
    std::vector<std::size_t> via(nc, no_index), cycle;
    std::function<bool(std::size_t)> dfs = [&](std::size_t x) {
      state[x] = 1;
      for(const auto& te : out_edges[x]) {
        if(state[te.first] == 1) {
          cycle.push_back(te.second);
          for(std::size_t y = x; y != te.first && via[y] != no_index; ) {
            const std::size_t e = via[y];
            cycle.push_back(e);
            y = value[e] > 0 ? group_first[e] : group_last[e];
          }
          return true;
        }
        if(state[te.first] == 0) {
          via[te.first] = te.second;
          if(dfs(te.first))
            return true;
        }
      }
      state[x] = 2;
      return false;
    };
    for(std::size_t x = 0; x < nc; ++x)
      if(state[x] == 0 && dfs(x))
        break;
    return cycle;
  };
  std::vector<char> decided(r.edges.size());
  for(std::size_t e = 0; e < r.edges.size(); ++e)
    decided[e] = !r.edges[e].free;
  r.mesh_cycle = find_cycle(decided);
  const bool mesh_order_cyclic = !r.mesh_cycle.empty();
  // The edges the search chooses: the free ones and, when the mesh's own order has a cycle, the
  // decided edges inside a strongly connected component of that order (Tarjan's algorithm).
  std::vector<char> searchable(r.edges.size());
  for(std::size_t e = 0; e < r.edges.size(); ++e)
    searchable[e] = r.edges[e].free;
  if(mesh_order_cyclic && resolve_mesh_cycles) {
    std::vector<std::vector<std::size_t>> succ(nc);
    for(std::size_t e = 0; e < r.edges.size(); ++e)
      if(decided[e] && group_first[e] != no_index && group_last[e] != no_index && group_first[e] != group_last[e])
        succ[value[e] > 0 ? group_first[e] : group_last[e]].push_back(value[e] > 0 ? group_last[e] : group_first[e]);
    std::vector<std::size_t> index_of(nc, no_index), low(nc, 0), component(nc, no_index), stack;
    std::vector<char> on_stack(nc, 0);
    std::size_t counter = 0, components_found = 0;
    std::function<void(std::size_t)> strongconnect = [&](std::size_t x) {
      index_of[x] = low[x] = counter++;
      stack.push_back(x);
      on_stack[x] = 1;
      for(std::size_t y : succ[x]) {
        if(index_of[y] == no_index) {
          strongconnect(y);
          low[x] = (std::min)(low[x], low[y]);
        } else if(on_stack[y])
          low[x] = (std::min)(low[x], index_of[y]);
      }
      if(low[x] == index_of[x]) {
        std::size_t y;
        do {
          y = stack.back();
          stack.pop_back();
          on_stack[y] = 0;
          component[y] = components_found;
        } while(y != x);
        ++components_found;
      }
    };
    for(std::size_t x = 0; x < nc; ++x)
      if(index_of[x] == no_index && !succ[x].empty())
        strongconnect(x);
    for(std::size_t e = 0; e < r.edges.size(); ++e)
      if(decided[e] && group_first[e] != no_index && group_last[e] != no_index && group_first[e] != group_last[e] &&
         component[group_first[e]] != no_index && component[group_first[e]] == component[group_last[e]]) {
        searchable[e] = 1;
        r.contested.push_back(e);
      }
  }
  // Charts that can turn right on their own (the others are reported by the turning check).
  std::vector<char> solvable(nc, 0);
  std::vector<std::vector<std::size_t>> free_of(nc);
  for(std::size_t c = 0; c < nc; ++c) {
    if(walk[c].empty())
      continue;
    for(const auto& we : walk[c])
      if(searchable[we.first] && free_of[c].size() < 12)
        free_of[c].push_back(we.first);
    std::vector<int> v = value;
    for(std::size_t mask = 0; mask < (std::size_t(1) << free_of[c].size()) && !solvable[c]; ++mask) {
      for(std::size_t k = 0; k < free_of[c].size(); ++k)
        v[free_of[c][k]] = (mask >> k) & 1 ? -r.edges[free_of[c][k]].direction : r.edges[free_of[c][k]].direction;
      solvable[c] = turns_right(c, v);
    }
  }
  // Depth-first search over the solvable charts with free edges, one connected component of the
  // chart adjacency at a time, in breadth-first order (neighbours constrain each other early).
  std::vector<std::vector<std::size_t>> components;
  {
    std::vector<char> queued(nc, 0);
    for(std::size_t c0 = 0; c0 < nc; ++c0) {
      if(queued[c0] || !solvable[c0])
        continue;
      components.emplace_back();
      std::deque<std::size_t> queue(1, c0);
      queued[c0] = 1;
      while(!queue.empty()) {
        const std::size_t c = queue.front();
        queue.pop_front();
        components.back().push_back(c);
        for(std::size_t n : s.charts[c].neighbors)
          if(!queued[n] && solvable[n]) {
            queued[n] = 1;
            queue.push_back(n);
          }
      }
    }
  }
  std::vector<char> assigned(r.edges.size(), 0);
  for(std::size_t e = 0; e < r.edges.size(); ++e)
    assigned[e] = !searchable[e];
  auto sign_for = [&](std::size_t e, std::size_t mask, std::size_t bit) {
    return (mask >> bit) & 1 ? -r.edges[e].direction : r.edges[e].direction;
  };
  for(const std::vector<std::size_t>& order : components) {
    std::size_t nodes = 0;
    std::function<bool(std::size_t)> search = [&](std::size_t k) -> bool {
      if(k == order.size())
        return (mesh_order_cyclic && !resolve_mesh_cycles) || find_cycle(assigned).empty();
      if(++nodes > budget)
        return false;
      const std::size_t c = order[k];
      std::vector<std::size_t> open;
      for(std::size_t e : free_of[c])
        if(!assigned[e])
          open.push_back(e);
      for(std::size_t e : open)
        assigned[e] = 1;
      for(std::size_t mask = 0; mask < (std::size_t(1) << open.size()); ++mask) {
        for(std::size_t i = 0; i < open.size(); ++i)
          value[open[i]] = sign_for(open[i], mask, i);
        if(turns_right(c, value) && search(k + 1))
          return true;
        if(++nodes > budget) // every evaluation counts: a chart may have 2^12 choices
          break;
      }
      for(std::size_t e : open) {
        assigned[e] = 0;
        value[e] = r.edges[e].direction;
      }
      return false;
    };
    if(search(0))
      continue;
    const bool complete = nodes <= budget;
    r.complete = r.complete && complete;
    // No consistent choice: chart by chart in the same order, each keeping the choices already
    // made; the charts that then turn wrongly are the inconsistent ones.
    for(std::size_t c : order)
      for(std::size_t e : free_of[c])
        if(searchable[e]) {
          assigned[e] = 0;
          value[e] = r.edges[e].direction;
        }
    for(std::size_t c : order) {
      std::vector<std::size_t> open;
      for(std::size_t e : free_of[c])
        if(!assigned[e])
          open.push_back(e);
      bool ok = false;
      for(std::size_t mask = 0; mask < (std::size_t(1) << open.size()) && !ok; ++mask) {
        for(std::size_t i = 0; i < open.size(); ++i)
          value[open[i]] = sign_for(open[i], mask, i);
        ok = turns_right(c, value);
      }
      if(!ok) {
        for(std::size_t e : open)
          value[e] = r.edges[e].direction;
        if(complete)
          r.inconsistent_charts.push_back(c);
      }
      for(std::size_t e : open)
        assigned[e] = 1;
    }
  }
  if(!mesh_order_cyclic || (resolve_mesh_cycles && r.complete)) {
    std::vector<char> all(r.edges.size(), 1);
    r.cycle = find_cycle(all);
    if(!r.cycle.empty())
      r.cycle_edge = r.cycle.front();
  }
  for(const std::vector<std::size_t>* edges : {&r.mesh_cycle, &r.cycle})
    for(std::size_t e : *edges)
      for(std::size_t x : {group_first[e], group_last[e]})
        if(x != no_index)
          r.cycle_groups.push_back(x);
  std::sort(r.cycle_groups.begin(), r.cycle_groups.end());
  r.cycle_groups.erase(std::unique(r.cycle_groups.begin(), r.cycle_groups.end()), r.cycle_groups.end());
  for(std::size_t e = 0; e < r.edges.size(); ++e) {
    r.edges[e].reversed = !r.edges[e].free && value[e] != r.edges[e].direction;
    r.edges[e].direction = value[e];
  }
  return r;
}

} // namespace labeling
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif
