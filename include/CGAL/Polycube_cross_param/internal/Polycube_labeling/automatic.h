// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Machinery of Polycube_labeling.h: the automatic labeling (normal directions, Potts graph cut)
// and the validity repair loop (greedy: candidate edits of the labels around each violation, the
// first one that lowers a weighted violation count is kept).
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_LABELING_AUTOMATIC_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_LABELING_AUTOMATIC_H

#include <CGAL/Polycube_cross_param/internal/Polycube_labeling/charts.h>
#include <CGAL/Polycube_cross_param/internal/Polycube_labeling/face_graph.h>

#include <CGAL/boost/graph/alpha_expansion_graphcut.h>
#include <CGAL/boost/graph/Alpha_expansion_MaxFlow_tag.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <deque>
#include <limits>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {
namespace labeling {

inline double alignment(const Face_graph& g, std::size_t f, int label)
{
  return sign_of(label) * g.normals[f][std::size_t(axis_of(label))];
}

inline int best_label(const Face_graph& g, std::size_t f)
{
  int best = 0;
  double v = -2;
  for(int l = 0; l < 6; ++l)
    if(alignment(g, f, l) > v) {
      v = alignment(g, f, l);
      best = l;
    }
  return best;
}

inline std::vector<int> normal_labeling(const Face_graph& g)
{
  std::vector<int> labels(g.num_faces());
  for(std::size_t f = 0; f < g.num_faces(); ++f)
    labels[f] = best_label(g, f);
  return labels;
}

// Fidelity cost of a label (PolyCut-style Gaussian of the angle to the direction), in [0, 1).
inline double fidelity_cost(double alignment_value, double sigma)
{
  const double t = (alignment_value - 1.0) / sigma;
  return 1.0 - std::exp(-0.5 * t * t);
}

// Potts graph cut: data term area/mean area * fidelity, smoothness compactness * edge length /
// mean edge length, lowered across sharp edges. All terms are scale-free.
inline void graph_cut(const Face_graph& g, std::vector<int>& labels, double compactness, double sigma)
{
  const std::size_t nf = g.num_faces();
  if(nf == 0)
    return;
  const double mean_area = g.total_area / double(nf);
  const double mean_len = g.mean_edge_length > 0 ? g.mean_edge_length : 1.0;
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  std::vector<double> edge_costs;
  for(std::size_t f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      const std::size_t n = g.neighbor[f][i];
      if(n == no_index || n < f)
        continue;
      const double dot = g.normals[f][0] * g.normals[n][0] + g.normals[f][1] * g.normals[n][1] +
                         g.normals[f][2] * g.normals[n][2];
      const double t = (dot - 1.0) / 0.5;
      edges.emplace_back(f, n);
      edge_costs.push_back(compactness * (g.edge_length(f, i) / mean_len) * std::exp(-0.5 * t * t));
    }
  std::vector<std::vector<double>> cost(6, std::vector<double>(nf));
  for(std::size_t f = 0; f < nf; ++f) {
    const double w = mean_area > 0 ? g.areas[f] / mean_area : 1.0;
    for(int l = 0; l < 6; ++l)
      cost[std::size_t(l)][f] = w * fidelity_cost(alignment(g, f, l), sigma);
  }
  std::vector<std::size_t> lab(labels.begin(), labels.end());
  CGAL::alpha_expansion_graphcut(edges, edge_costs, cost, lab, CGAL::Alpha_expansion_MaxFlow_tag());
  for(std::size_t f = 0; f < nf; ++f)
    labels[f] = int(lab[f]);
}

// Weighted count of violations (the repair loop's objective) and the structure it came from.
struct Scored
{
  Chart_structure s;
  std::vector<Degenerate_arc> degenerate;
  std::vector<std::size_t> inconsistent; // disk charts whose free arc directions clash with the neighbours'
  std::vector<std::size_t> cycle_charts; // the charts of the edges of a cycle of the plane order
  std::vector<std::size_t> cycle_groups; // the plane groups at the ends of those edges (Edge_directions::cycle_groups)
  double score = 0;
  double fidelity = 0; // the fidelity part of `score`
  double misfit_sum = 0; // area-weighted sum of 1 - n.d over the faces
  std::size_t violations = 0;
};

// The score of `labels` whose chart structure is `s`, with `misfit_sum` the area-weighted sum of
// 1 - n.d over the faces. `strict_order`: a cycle of the plane order among the directions the
// mesh decides counts as a violation too (the ridge attempts: walls on a slope decide opposite
// orders of their two planes).
inline Scored score_structure(const Face_graph& g, Chart_structure&& s, double misfit_sum, double fidelity_weight,
                              bool strict_order = false, bool resolve_cycles = false)
{
  Scored r;
  r.s = std::move(s);
  r.misfit_sum = misfit_sum;
  std::size_t opposite_pairs = 0;
  {
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for(const auto& e : r.s.opposite_edges) {
      std::size_t a = r.s.chart_of_face[e.first], b = r.s.chart_of_face[g.neighbor[e.first][e.second]];
      if(a > b)
        std::swap(a, b);
      pairs.emplace_back(a, b);
    }
    std::sort(pairs.begin(), pairs.end());
    opposite_pairs = std::size_t(std::unique(pairs.begin(), pairs.end()) - pairs.begin());
  }
  std::size_t non_disk = 0, bad_corner = 0, bad_turn = 0;
  double non_disk_defect = 0; // how far from a disk: |1 - Euler| + |1 - loops|, so one cut of two counts
  for(const Chart& c : r.s.charts) {
    if(!c.disk()) {
      ++non_disk;
      non_disk_defect += std::abs(1.0 - double(c.euler)) + std::abs(1.0 - double(c.loops.size()));
      continue;
    }
    int t, l, rr, rev;
    if(!chart_turning(c, r.s.charts, t, l, rr, rev))
      ++bad_turn;
  }
  for(const Corner_vertex& cv : r.s.corners)
    if(!corner_is_possible(cv))
      ++bad_corner;
  {
    // The objective keeps the mesh's own cyclic orders of the planes out of the plain attempts
    // (edge_directions without resolve_mesh_cycles: the labelings they find valid stay those of
    // the sixth session); the ridge attempts count every such cycle (strict_order), and the check
    // of each attempt's result reports the cycles that no reversal breaks.
    // `resolve_cycles` (the last pass): the check's own rule instead.
    const Edge_directions dirs = edge_directions(r.s, 0.2, 20000, resolve_cycles);
    r.inconsistent = dirs.inconsistent_charts;
    r.cycle_groups = dirs.cycle_groups;
    bad_turn += r.inconsistent.size();
    for(std::size_t e : dirs.cycle) {
      r.cycle_charts.push_back(dirs.edges[e].chart_a);
      r.cycle_charts.push_back(dirs.edges[e].chart_b);
    }
    if(strict_order)
      for(std::size_t e : dirs.mesh_cycle) {
        r.cycle_charts.push_back(dirs.edges[e].chart_a);
        r.cycle_charts.push_back(dirs.edges[e].chart_b);
      }
    std::sort(r.cycle_charts.begin(), r.cycle_charts.end());
    r.cycle_charts.erase(std::unique(r.cycle_charts.begin(), r.cycle_charts.end()), r.cycle_charts.end());
  }
  r.degenerate = degenerate_arcs(r.s, g.num_vertices());
  const std::size_t cyclic = r.cycle_charts.empty() ? 0 : 1;
  r.violations = opposite_pairs + non_disk + bad_corner + bad_turn + r.degenerate.size() + cyclic;
  // Opposite contacts weigh per edge too, so that shrinking a bad boundary counts as progress.
  r.score = 4.0 * double(opposite_pairs) + 0.05 * double(r.s.opposite_edges.size()) + 2.0 * non_disk_defect +
            1.0 * double(bad_corner) + 2.0 * double(bad_turn) + 1.0 * double(r.degenerate.size() + cyclic) +
            0.001 * double(r.s.charts.size());
  // Fidelity: the area fraction of misaligned normals, so that edits repair locally instead of
  // merging large parts of the surface into one chart.
  if(g.total_area > 0)
    r.fidelity = fidelity_weight * misfit_sum / g.total_area;
  r.score += r.fidelity;
  return r;
}

inline double misfit_sum(const Face_graph& g, const std::vector<int>& labels)
{
  double m = 0;
  for(std::size_t f = 0; f < g.num_faces(); ++f)
    m += g.areas[f] * (1.0 - alignment(g, f, labels[f]));
  return m;
}

// The score of `labels`, analysed from scratch.
inline Scored score(const Face_graph& g, const std::vector<int>& labels, double fidelity_weight,
                    bool strict_order = false, bool resolve_cycles = false)
{
  return score_structure(g, analyse_charts(g, labels), misfit_sum(g, labels), fidelity_weight, strict_order,
                         resolve_cycles);
}

// A candidate edit: new labels for some faces.
using Edit = std::vector<std::pair<std::size_t, int>>;

// The score of `trial` = `labels` with the edit `e` applied, from the score `cur` of `labels`:
// only the charts the edit touches are analysed again (`update_charts`), and the misfit sum
// changes by the edited faces' terms.
inline Scored score_edit(const Face_graph& g, const std::vector<int>& labels, const Scored& cur,
                         const std::vector<int>& trial, const Edit& e, double fidelity_weight,
                         bool strict_order = false, bool resolve_cycles = false)
{
  std::vector<std::size_t> edited;
  edited.reserve(e.size());
  double m = cur.misfit_sum;
  std::vector<char> seen(g.num_faces(), 0);
  for(const auto& fl : e) {
    if(seen[fl.first])
      continue;
    seen[fl.first] = 1;
    if(labels[fl.first] == trial[fl.first])
      continue;
    edited.push_back(fl.first);
    m += g.areas[fl.first] * (alignment(g, fl.first, labels[fl.first]) - alignment(g, fl.first, trial[fl.first]));
  }
  return score_structure(g, update_charts(g, cur.s, trial, edited), m, fidelity_weight, strict_order, resolve_cycles);
}

inline void apply(std::vector<int>& labels, const Edit& e)
{
  for(const auto& fl : e)
    labels[fl.first] = fl.second;
}

// A lower bound of the score of `labels` after the edit, from the current scored labels: the
// violation terms are at least 0 and there is at least one chart, the fidelity term changes only
// on the edited faces. An edit whose bound is not below the current score cannot be accepted, and
// is rejected without analysing the mesh (the repair's main cost).
inline double score_lower_bound(const Face_graph& g, const std::vector<int>& labels, const Scored& cur, const Edit& e,
                                double fidelity_weight)
{
  if(!(g.total_area > 0))
    return 0;
  double delta = 0;
  for(const auto& fl : e)
    delta += g.areas[fl.first] * (alignment(g, fl.first, labels[fl.first]) - alignment(g, fl.first, fl.second));
  return cur.fidelity + fidelity_weight * delta / g.total_area + 0.001;
}

// Cost of giving a label to a set of faces (area-weighted misalignment).
inline double misfit(const Face_graph& g, const std::vector<std::size_t>& faces, int label)
{
  double c = 0;
  for(std::size_t f : faces)
    c += g.areas[f] * (1.0 - alignment(g, f, label));
  return c;
}

// Relabel a whole chart with the label of a neighbouring chart (one edit per distinct label).
inline void absorb_edits(const Face_graph& g, const Chart_structure& s, std::size_t c, std::vector<Edit>& out)
{
  std::vector<int> cand;
  for(std::size_t n : s.charts[c].neighbors)
    if(std::find(cand.begin(), cand.end(), s.charts[n].label) == cand.end())
      cand.push_back(s.charts[n].label);
  std::sort(cand.begin(), cand.end(), [&](int a, int b) {
    return misfit(g, s.charts[c].faces, a) < misfit(g, s.charts[c].faces, b);
  });
  for(int l : cand) {
    Edit e;
    for(std::size_t f : s.charts[c].faces)
      e.emplace_back(f, l);
    out.push_back(std::move(e));
  }
}

// Split a chart among its neighbours: each face takes the label of the neighbouring chart reached
// first by a breadth-first flood from the chart's boundary.
inline void dissolve_edit(const Face_graph& g, const Chart_structure& s, std::size_t c, std::vector<Edit>& out)
{
  const Chart& chart = s.charts[c];
  std::vector<int> label_of(g.num_faces(), -1);
  std::deque<std::size_t> queue;
  for(std::size_t f : chart.faces)
    for(int i = 0; i < 3; ++i) {
      const std::size_t n = g.neighbor[f][std::size_t(i)];
      if(n != no_index && s.chart_of_face[n] != c && label_of[f] < 0) {
        label_of[f] = s.charts[s.chart_of_face[n]].label;
        queue.push_back(f);
      }
    }
  while(!queue.empty()) {
    const std::size_t f = queue.front();
    queue.pop_front();
    for(int i = 0; i < 3; ++i) {
      const std::size_t n = g.neighbor[f][std::size_t(i)];
      if(n != no_index && s.chart_of_face[n] == c && label_of[n] < 0) {
        label_of[n] = label_of[f];
        queue.push_back(n);
      }
    }
  }
  Edit e;
  for(std::size_t f : chart.faces)
    if(label_of[f] >= 0)
      e.emplace_back(f, label_of[f]);
  out.push_back(std::move(e));
}

// Move the boundary between chart c and each neighbour: the band of c's faces along the
// neighbour takes the neighbour's label (shrink), or the band of the neighbour's faces along c
// takes c's label (grow).
inline void boundary_move_edits(const Face_graph& g, const Chart_structure& s, std::size_t c, std::vector<Edit>& out);

// Faces of chart c within `rings` face-rings of the given seed faces (seeds included).
inline std::vector<std::size_t> grow(const Face_graph& g, const Chart_structure& s, std::size_t c,
                                     const std::vector<std::size_t>& seeds, int rings)
{
  std::vector<std::size_t> out;
  std::vector<std::size_t> frontier;
  std::vector<char> seen;
  seen.assign(g.num_faces(), 0);
  for(std::size_t f : seeds)
    if(!seen[f] && s.chart_of_face[f] == c) {
      seen[f] = 1;
      out.push_back(f);
      frontier.push_back(f);
    }
  for(int r = 0; r < rings; ++r) {
    std::vector<std::size_t> next;
    for(std::size_t f : frontier)
      for(int i = 0; i < 3; ++i) {
        const std::size_t n = g.neighbor[f][i];
        if(n != no_index && !seen[n] && s.chart_of_face[n] == c) {
          seen[n] = 1;
          out.push_back(n);
          next.push_back(n);
        }
      }
    frontier.swap(next);
  }
  return out;
}

inline void boundary_move_edits(const Face_graph& g, const Chart_structure& s, std::size_t c, std::vector<Edit>& out)
{
  const Chart& chart = s.charts[c];
  for(std::size_t n : chart.neighbors) {
    std::vector<std::size_t> inner, outer;
    for(std::size_t f : chart.faces)
      for(int i = 0; i < 3; ++i) {
        const std::size_t x = g.neighbor[f][std::size_t(i)];
        if(x != no_index && s.chart_of_face[x] == n) {
          inner.push_back(f);
          outer.push_back(x);
        }
      }
    for(int rings : {0, 1}) {
      Edit shrink, grow_edit;
      for(std::size_t f : grow(g, s, c, inner, rings))
        shrink.emplace_back(f, s.charts[n].label);
      for(std::size_t f : grow(g, s, n, outer, rings))
        grow_edit.emplace_back(f, chart.label);
      out.push_back(std::move(shrink));
      out.push_back(std::move(grow_edit));
    }
  }
}

// Labels orthogonal to `label`, best aligned with the faces first.
inline std::vector<int> orthogonal_labels(const Face_graph& g, const std::vector<std::size_t>& faces, int label)
{
  std::vector<int> out;
  for(int l = 0; l < 6; ++l)
    if(axis_of(l) != axis_of(label))
      out.push_back(l);
  std::sort(out.begin(), out.end(), [&](int a, int b) { return misfit(g, faces, a) < misfit(g, faces, b); });
  return out;
}

// A path a cut of a chart with several boundary loops follows (strip_edits, ridge_edits): its
// faces, and the neighbour chart where it starts (`wall`).
struct Chart_cut_path
{
  std::size_t wall;
  std::vector<std::size_t> faces;
};

// The cut paths of chart c: for each of the `max_runs` longest runs of equal neighbour chart along
// the chart's first boundary loop, the shortest path of faces inside the chart (breadth first in the
// face adjacency) from the run's middle face to a face of another loop; runs whose middle face
// reaches no other loop give none. Empty when the chart has a single loop, unless
// `split_pinches`: a single loop passing twice through a vertex (a ring whose inner and outer
// boundaries touch there) is then taken as the two loops it joins at that vertex, and the faces
// around the vertex are not targets (a cut there would end at the pinch).
inline std::vector<Chart_cut_path> chart_cut_paths(const Face_graph& g, const Chart_structure& s, std::size_t c,
                                                   std::size_t max_runs, bool split_pinches = false)
{
  std::vector<Chart_cut_path> paths;
  const Chart& chart = s.charts[c];
  std::vector<std::vector<Half>> split;
  std::size_t pinch = no_index;
  if(chart.loops.size() == 1 && split_pinches) {
    const std::vector<Half>& l = chart.loops.front();
    std::map<std::size_t, std::size_t> first_visit;
    for(std::size_t k = 0; k < l.size() && pinch == no_index; ++k) {
      const std::size_t v = g.vertices[l[k].f][std::size_t(l[k].i)];
      const auto it = first_visit.emplace(v, k).first;
      if(it->second != k) {
        pinch = v;
        split.assign(2, std::vector<Half>());
        for(std::size_t j = 0; j < l.size(); ++j)
          split[(j >= it->second && j < k) ? 0 : 1].push_back(l[j]);
      }
    }
  }
  const std::vector<std::vector<Half>>& loops = split.empty() ? chart.loops : split;
  if(loops.size() < 2)
    return paths;
  std::vector<char> target(g.num_faces(), 0);
  for(std::size_t k = 1; k < loops.size(); ++k)
    for(const Half& h : loops[k])
      target[h.f] = 1;
  if(pinch != no_index)
    for(std::size_t k = g.fan_offsets[pinch]; k < g.fan_offsets[pinch + 1]; ++k)
      target[g.fan_faces[k]] = 0;
  const std::vector<Half>& loop = loops[0];
  auto nb = [&](const Half& h) { return loop_neighbour(g, s, h); };
  // Runs of equal neighbour chart along loop 0: (first index, length).
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  const std::size_t start = loop_run_start(g, s, loop);
  for(std::size_t k = 0; k < loop.size(); ++k) {
    const std::size_t idx = (start + k) % loop.size();
    if(runs.empty() || nb(loop[idx]) != nb(loop[(idx + loop.size() - 1) % loop.size()]))
      runs.emplace_back(idx, 0);
    ++runs.back().second;
  }
  std::sort(runs.begin(), runs.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  if(runs.size() > max_runs)
    runs.resize(max_runs);
  std::vector<std::size_t> parent(g.num_faces());
  for(const auto& run : runs) {
    const Half& mid = loop[(run.first + run.second / 2) % loop.size()];
    std::fill(parent.begin(), parent.end(), no_index);
    std::deque<std::size_t> queue(1, mid.f);
    parent[mid.f] = mid.f;
    std::size_t hit = no_index;
    while(!queue.empty()) {
      const std::size_t f = queue.front();
      queue.pop_front();
      if(target[f]) {
        hit = f;
        break;
      }
      for(int i = 0; i < 3; ++i) {
        const std::size_t n = g.neighbor[f][std::size_t(i)];
        if(n != no_index && s.chart_of_face[n] == c && parent[n] == no_index) {
          parent[n] = f;
          queue.push_back(n);
        }
      }
    }
    if(hit == no_index)
      continue;
    Chart_cut_path p{nb(mid), {}};
    for(std::size_t f = hit;; f = parent[f]) {
      p.faces.push_back(f);
      if(parent[f] == f)
        break;
    }
    paths.push_back(std::move(p));
  }
  return paths;
}

// Cut a chart with several boundary loops by a strip of faces joining two loops (shortest path in
// the chart's face adjacency), relabelled with the direction orthogonal to the chart and to the
// neighbour where the strip starts. One candidate per run of neighbours along the first loop,
// starting at the middle of the run, so that the strip ends away from corners.
inline void strip_edits(const Face_graph& g, const Chart_structure& s, std::size_t c, std::vector<Edit>& out,
                        bool split_pinches = false)
{
  const Chart& chart = s.charts[c];
  for(const Chart_cut_path& cut : chart_cut_paths(g, s, c, 6, split_pinches)) {
    const std::size_t wall = cut.wall;
    const std::vector<std::size_t>& path = cut.faces;
    for(int rings : {1, 2, 0}) {
      const std::vector<std::size_t> strip = grow(g, s, c, path, rings);
      std::vector<int> labels = orthogonal_labels(g, strip, chart.label);
      if(wall != no_index) {
        const int ax = third_axis(axis_of(chart.label), axis_of(s.charts[wall].label));
        if(axis_of(s.charts[wall].label) != axis_of(chart.label))
          std::stable_partition(labels.begin(), labels.end(), [&](int l) { return axis_of(l) == ax; });
      }
      for(int l : labels) {
        Edit e;
        for(std::size_t f : strip)
          e.emplace_back(f, l);
        out.push_back(std::move(e));
      }
    }
  }
}

// Cut a chart with several boundary loops once by a ridge (or a groove) along a path of faces
// joining two loops (found as in strip_edits): the faces around the path (`core`, 1, 2 or 0 rings)
// keep the chart's label but become a chart of their own, raised (or lowered) by the faces
// sharing a vertex with them, which take the direction of their side across the path along the
// axis orthogonal to the chart and to the neighbour where the path starts. One cut makes a ring a
// disk and both walls join two different charts of the chart's axis, whereas a step (one wall,
// strip_edits) has the same chart on both sides until a second cut splits it.
inline void ridge_edits(const Face_graph& g, const Chart_structure& s, std::size_t c, std::vector<Edit>& out,
                        bool split_pinches = false)
{
  const Chart& chart = s.charts[c];
  const std::vector<Chart_cut_path> cuts = chart_cut_paths(g, s, c, 4, split_pinches);
  if(cuts.empty())
    return;
  auto centroid = [&](std::size_t f, int ax) {
    return (g.points[g.vertices[f][0]][std::size_t(ax)] + g.points[g.vertices[f][1]][std::size_t(ax)] +
            g.points[g.vertices[f][2]][std::size_t(ax)]) /
           3.0;
  };
  std::vector<char> in_core(g.num_faces(), 0);
  for(const Chart_cut_path& cut : cuts) {
    const std::size_t wall = cut.wall;
    const std::vector<std::size_t>& path = cut.faces;
    std::vector<int> axes;
    if(wall != no_index && axis_of(s.charts[wall].label) != axis_of(chart.label))
      axes.push_back(third_axis(axis_of(chart.label), axis_of(s.charts[wall].label)));
    for(int ax = 0; ax < 3; ++ax)
      if(ax != axis_of(chart.label) && std::find(axes.begin(), axes.end(), ax) == axes.end())
        axes.push_back(ax);
    for(int rings : {1, 2, 0}) {
      const std::vector<std::size_t> core = grow(g, s, c, path, rings);
      for(std::size_t f : core)
        in_core[f] = 1;
      // The walls: the chart's faces sharing a vertex with the core, each with the mean position
      // of the core faces around it.
      std::vector<std::size_t> flank;
      std::vector<char> in_flank(g.num_faces(), 0);
      for(std::size_t f : core)
        for(int i = 0; i < 3; ++i) {
          const std::size_t v = g.vertices[f][std::size_t(i)];
          for(std::size_t k = g.fan_offsets[v]; k < g.fan_offsets[v + 1]; ++k) {
            const std::size_t x = g.fan_faces[k];
            if(s.chart_of_face[x] == c && !in_core[x] && !in_flank[x]) {
              in_flank[x] = 1;
              flank.push_back(x);
            }
          }
        }
      for(int ax : axes)
        for(int raised : {1, -1}) {
          Edit e;
          for(std::size_t x : flank) {
            double sum = 0;
            std::size_t count = 0;
            for(int i = 0; i < 3; ++i) {
              const std::size_t v = g.vertices[x][std::size_t(i)];
              for(std::size_t k = g.fan_offsets[v]; k < g.fan_offsets[v + 1]; ++k)
                if(in_core[g.fan_faces[k]]) {
                  sum += centroid(g.fan_faces[k], ax);
                  ++count;
                }
            }
            const double side = centroid(x, ax) - (count > 0 ? sum / double(count) : centroid(x, ax));
            e.emplace_back(x, 2 * ax + ((side >= 0) == (raised > 0) ? 0 : 1));
          }
          if(!e.empty())
            out.push_back(std::move(e));
        }
      for(std::size_t f : core)
        in_core[f] = 0;
    }
  }
}

// A chart pinched at a vertex (its faces around the vertex form several sectors, so the vertex
// joins two parts of its boundary): each sector, alone or grown by one ring inside the chart,
// takes the label of the sector before or after it around the vertex. At most two such vertices.
inline void pinch_edits(const Face_graph& g, const Chart_structure& s, std::size_t c, std::vector<Edit>& out)
{
  const Chart& chart = s.charts[c];
  std::vector<std::size_t> verts;
  for(std::size_t f : chart.faces)
    for(int i = 0; i < 3; ++i)
      verts.push_back(g.vertices[f][std::size_t(i)]);
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  std::size_t pinches = 0;
  for(std::size_t v : verts) {
    const std::size_t* fan = g.fan_faces.data() + g.fan_offsets[v];
    const std::size_t n = g.fan_offsets[v + 1] - g.fan_offsets[v];
    if(n < 3)
      continue;
    auto in = [&](std::size_t k) { return s.chart_of_face[fan[k % n]] == c; };
    // Runs of the chart's faces around v, from a position where the run starts.
    std::size_t first = n;
    for(std::size_t k = 0; k < n; ++k)
      if(in(k) && !in(k + n - 1)) {
        first = k;
        break;
      }
    if(first == n)
      continue;
    std::vector<std::vector<std::size_t>> runs;
    std::vector<std::array<std::size_t, 2>> around; // the faces before and after each run
    for(std::size_t k = 0; k < n; ++k) {
      const std::size_t idx = first + k;
      if(!in(idx))
        continue;
      if(k == 0 || !in(idx + n - 1)) {
        runs.emplace_back();
        around.push_back({{fan[(idx + n - 1) % n], no_index}});
      }
      runs.back().push_back(fan[idx % n]);
      if(!in(idx + 1))
        around.back()[1] = fan[(idx + 1) % n];
    }
    if(runs.size() < 2)
      continue;
    for(std::size_t r = 0; r < runs.size(); ++r)
      for(int rings : {0, 1}) {
        const std::vector<std::size_t> region = grow(g, s, c, runs[r], rings);
        std::vector<int> labels;
        for(std::size_t f : around[r])
          if(f != no_index && s.chart_of_face[f] != c &&
             std::find(labels.begin(), labels.end(), s.charts[s.chart_of_face[f]].label) == labels.end())
            labels.push_back(s.charts[s.chart_of_face[f]].label);
        for(int l : labels) {
          Edit e;
          for(std::size_t f : region)
            e.emplace_back(f, l);
          out.push_back(std::move(e));
        }
      }
    if(++pinches == 2)
      break;
  }
}

// Cut a disk chart in two by a strip of faces joining the middles of the two parts of its
// boundary between vertices p and q, so that p and q end on different pieces: a degenerate arc
// whose end corners both touch this chart then joins two charts that can lie on two planes (the
// cut of a ring's top that makes a step needs a second cut on the other side).
inline void split_edits(const Face_graph& g, const Chart_structure& s, std::size_t t, std::size_t p, std::size_t q,
                        std::vector<Edit>& out)
{
  const Chart& chart = s.charts[t];
  if(!chart.disk() || p == q)
    return;
  const std::vector<Half>& loop = chart.loops.front();
  const std::size_t n = loop.size();
  std::size_t ip = no_index, iq = no_index;
  for(std::size_t k = 0; k < n; ++k) {
    const std::size_t v = g.vertices[loop[k].f][std::size_t(loop[k].i)];
    if(v == p)
      ip = k;
    if(v == q)
      iq = k;
  }
  if(ip == no_index || iq == no_index)
    return;
  // The halfedge at half the length of the boundary from `from` to `to` (cyclic, `to` excluded).
  auto middle = [&](std::size_t from, std::size_t to) {
    double total = 0;
    for(std::size_t k = from; k != to; k = (k + 1) % n)
      total += g.edge_length(loop[k].f, loop[k].i);
    double run = 0;
    for(std::size_t k = from; k != to; k = (k + 1) % n) {
      run += g.edge_length(loop[k].f, loop[k].i);
      if(run >= 0.5 * total)
        return k;
    }
    return from;
  };
  const Half& a = loop[middle(ip, iq)];
  const Half& b = loop[middle(iq, ip)];
  std::vector<std::size_t> parent(g.num_faces(), no_index);
  std::deque<std::size_t> queue(1, a.f);
  parent[a.f] = a.f;
  while(!queue.empty() && parent[b.f] == no_index) {
    const std::size_t f = queue.front();
    queue.pop_front();
    for(int i = 0; i < 3; ++i) {
      const std::size_t x = g.neighbor[f][std::size_t(i)];
      if(x != no_index && s.chart_of_face[x] == t && parent[x] == no_index) {
        parent[x] = f;
        queue.push_back(x);
      }
    }
  }
  if(parent[b.f] == no_index)
    return;
  std::vector<std::size_t> path;
  for(std::size_t f = b.f;; f = parent[f]) {
    path.push_back(f);
    if(parent[f] == f)
      break;
  }
  const std::size_t wall_face = g.neighbor[a.f][std::size_t(a.i)];
  const std::size_t wall = wall_face == no_index ? no_index : s.chart_of_face[wall_face];
  for(int rings : {1, 0, 2}) {
    const std::vector<std::size_t> strip = grow(g, s, t, path, rings);
    std::vector<int> labels = orthogonal_labels(g, strip, chart.label);
    if(wall != no_index && axis_of(s.charts[wall].label) != axis_of(chart.label)) {
      const int ax = third_axis(axis_of(chart.label), axis_of(s.charts[wall].label));
      std::stable_partition(labels.begin(), labels.end(), [&](int l) { return axis_of(l) == ax; });
    }
    for(int l : labels) {
      Edit e;
      for(std::size_t f : strip)
        e.emplace_back(f, l);
      out.push_back(std::move(e));
    }
  }
}

// Relabel the faces of the smaller side of an opposite contact with orthogonal directions.
inline void opposite_edits(const Face_graph& g, const Chart_structure& s, std::size_t f, int i, std::vector<Edit>& out)
{
  const std::size_t n = g.neighbor[f][std::size_t(i)];
  const std::size_t a = s.chart_of_face[f], b = s.chart_of_face[n];
  const std::size_t small = s.charts[a].area <= s.charts[b].area ? a : b;
  const std::size_t big = small == a ? b : a;
  for(std::size_t side : {small, big}) {
    // Faces of `side` along its whole contact with the other chart.
    const std::size_t other = side == a ? b : a;
    std::vector<std::size_t> seeds;
    for(std::size_t x : s.charts[side].faces)
      for(int k = 0; k < 3; ++k) {
        const std::size_t y = g.neighbor[x][std::size_t(k)];
        if(y != no_index && s.chart_of_face[y] == other) {
          seeds.push_back(x);
          break;
        }
      }
    for(int rings : {0, 1, 3}) {
      const std::vector<std::size_t> band = grow(g, s, side, seeds, rings);
      // Per-face best orthogonal direction, and one common direction.
      Edit each;
      for(std::size_t x : band) {
        std::vector<std::size_t> one(1, x);
        each.emplace_back(x, orthogonal_labels(g, one, s.charts[side].label).front());
      }
      out.push_back(std::move(each));
      for(int l : orthogonal_labels(g, band, s.charts[side].label)) {
        Edit e;
        for(std::size_t x : band)
          e.emplace_back(x, l);
        out.push_back(std::move(e));
      }
    }
    if(side == small)
      absorb_edits(g, s, side, out);
  }
}

// Relabel the faces around an impossible corner with one of the labels met there.
inline void corner_edits(const Face_graph& g, const Chart_structure& s, const Corner_vertex& cv, std::vector<Edit>& out)
{
  std::vector<std::pair<std::size_t, int>> fan;
  g.fan(cv.vertex, fan);
  std::vector<std::size_t> ring;
  for(const auto& fi : fan)
    ring.push_back(fi.first);
  for(int rings : {0, 1, 2}) {
    std::vector<std::size_t> region = ring;
    for(int r = 0; r < rings; ++r) {
      std::vector<std::size_t> grown = region;
      for(std::size_t f : region)
        for(int i = 0; i < 3; ++i)
          if(g.neighbor[f][std::size_t(i)] != no_index)
            grown.push_back(g.neighbor[f][std::size_t(i)]);
      std::sort(grown.begin(), grown.end());
      grown.erase(std::unique(grown.begin(), grown.end()), grown.end());
      region.swap(grown);
    }
    std::vector<int> cand = cv.sector_labels;
    std::sort(cand.begin(), cand.end());
    cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
    std::sort(cand.begin(), cand.end(), [&](int a, int b) { return misfit(g, region, a) < misfit(g, region, b); });
    for(int l : cand) {
      Edit e;
      for(std::size_t f : region)
        e.emplace_back(f, l);
      out.push_back(std::move(e));
    }
  }
  // Absorbing the smallest chart met at the corner.
  std::size_t smallest = cv.sector_charts.front();
  for(std::size_t c : cv.sector_charts)
    if(s.charts[c].area < s.charts[smallest].area)
      smallest = c;
  absorb_edits(g, s, smallest, out);
}

// Split the plane groups of a cycle of the plane order: at every corner where two charts of one
// axis meet (which puts them on one plane), with their plane group among `groups`, the faces of
// either chart around the corner (alone, or grown by one or two rings inside the chart) take the
// label of a chart of another axis met there, so that the two charts no longer touch and may lie
// on two planes (a -X and a +X chart touching at a corner, each decided by the mesh to lie on
// another side of a third plane).
inline void plane_split_edits(const Face_graph& g, const Chart_structure& s, const std::vector<std::size_t>& groups,
                              std::vector<Edit>& out)
{
  if(groups.empty())
    return;
  const std::vector<std::size_t> group = plane_groups(s);
  for(const Corner_vertex& cv : s.corners) {
    std::vector<std::size_t> joined;
    for(std::size_t i = 0; i < cv.sector_charts.size(); ++i)
      for(std::size_t j = 0; j < cv.sector_charts.size(); ++j) {
        const std::size_t a = cv.sector_charts[i], b = cv.sector_charts[j];
        if(a != b && axis_of(s.charts[a].label) == axis_of(s.charts[b].label) &&
           std::binary_search(groups.begin(), groups.end(), group[a]) &&
           std::find(joined.begin(), joined.end(), a) == joined.end())
          joined.push_back(a);
      }
    for(std::size_t c : joined) {
      std::vector<std::size_t> seeds;
      for(std::size_t k = g.fan_offsets[cv.vertex]; k < g.fan_offsets[cv.vertex + 1]; ++k)
        if(s.chart_of_face[g.fan_faces[k]] == c)
          seeds.push_back(g.fan_faces[k]);
      std::vector<int> labels;
      for(int l : cv.sector_labels)
        if(axis_of(l) != axis_of(s.charts[c].label) && std::find(labels.begin(), labels.end(), l) == labels.end())
          labels.push_back(l);
      for(int rings : {0, 1, 2}) {
        const std::vector<std::size_t> region = grow(g, s, c, seeds, rings);
        for(int l : labels) {
          Edit e;
          for(std::size_t f : region)
            e.emplace_back(f, l);
          out.push_back(std::move(e));
        }
      }
    }
  }
}

// Candidate edits around every violation of a scored labeling, grouped per violation, the groups
// of the smallest charts first.
// With `ridges`, a chart pinched at a vertex first tries pinch_edits, and a chart with several
// boundary loops is first cut by ridges and grooves (ridge_edits), then by steps (strip_edits).
inline std::vector<std::pair<double, std::vector<Edit>>> candidate_edits(const Face_graph& g, const Scored& cur,
                                                                       double max_absorbed_ratio, bool ridges = false,
                                                                       bool split_planes = false)
{
  std::vector<std::pair<double, std::vector<Edit>>> groups;
  const Chart_structure& s = cur.s;
  {
    std::vector<std::pair<std::size_t, std::size_t>> seen_pairs;
    for(const auto& e : s.opposite_edges) {
      std::size_t a = s.chart_of_face[e.first], b = s.chart_of_face[g.neighbor[e.first][std::size_t(e.second)]];
      if(a > b)
        std::swap(a, b);
      if(std::find(seen_pairs.begin(), seen_pairs.end(), std::make_pair(a, b)) != seen_pairs.end())
        continue;
      seen_pairs.emplace_back(a, b);
      std::vector<Edit> edits;
      opposite_edits(g, s, e.first, e.second, edits);
      groups.emplace_back((std::min)(s.charts[a].area, s.charts[b].area), std::move(edits));
    }
  }
  for(std::size_t c = 0; c < s.charts.size(); ++c) {
    const Chart& chart = s.charts[c];
    std::vector<Edit> edits;
    if(!chart.disk()) {
      // Islands: neighbours whose only neighbour is this chart are absorbed into it.
      for(std::size_t n : chart.neighbors)
        if(s.charts[n].neighbors.size() == 1) {
          Edit e;
          for(std::size_t f : s.charts[n].faces)
            e.emplace_back(f, chart.label);
          edits.push_back(std::move(e));
        }
      if(ridges) {
        pinch_edits(g, s, c, edits);
        ridge_edits(g, s, c, edits, split_planes);
      }
      strip_edits(g, s, c, edits, split_planes);
      absorb_edits(g, s, c, edits);
    } else {
      int t, l, r, rev;
      if(chart_turning(chart, s.charts, t, l, r, rev) &&
         std::find(cur.inconsistent.begin(), cur.inconsistent.end(), c) == cur.inconsistent.end())
        continue;
      absorb_edits(g, s, c, edits);
      dissolve_edit(g, s, c, edits);
      boundary_move_edits(g, s, c, edits);
      // Or absorb a neighbour that is not much larger (large merges wreck the fidelity).
      for(std::size_t n : chart.neighbors) {
        if(s.charts[n].area > max_absorbed_ratio * chart.area)
          continue;
        Edit e;
        for(std::size_t f : s.charts[n].faces)
          e.emplace_back(f, chart.label);
        edits.push_back(std::move(e));
      }
      // A boundary that turns once the wrong way round (every corner concave: a chart facing
      // away from the arrangement of its neighbours): the chart takes the opposite direction.
      if(t == -4 && r == int(chart.arcs.size())) {
        Edit e;
        for(std::size_t f : chart.faces)
          e.emplace_back(f, opposite_of(chart.label));
        edits.push_back(std::move(e));
      }
    }
    if(!edits.empty())
      groups.emplace_back(chart.area, std::move(edits));
  }
  for(const Degenerate_arc& d : cur.degenerate) {
    std::vector<Edit> edits;
    if(d.end_chart_first == d.end_chart_last)
      split_edits(g, s, d.end_chart_first, d.first, d.last, edits);
    // The end chart grows over a short arc: the faces of the arc's two charts around its end
    // corners take its label (the arc disappears into the end chart).
    if(d.end_chart_first == d.end_chart_last) {
      const int label = s.charts[d.end_chart_first].label;
      std::vector<std::size_t> seeds;
      for(std::size_t v : {d.first, d.last})
        for(std::size_t k = g.fan_offsets[v]; k < g.fan_offsets[v + 1]; ++k) {
          const std::size_t f = g.fan_faces[k];
          if(s.chart_of_face[f] == d.chart_a || s.chart_of_face[f] == d.chart_b)
            seeds.push_back(f);
        }
      for(int rings : {0, 1, 2}) {
        Edit e;
        for(std::size_t c : {d.chart_a, d.chart_b})
          for(std::size_t f : grow(g, s, c, seeds, rings))
            e.emplace_back(f, label);
        if(!e.empty())
          edits.push_back(std::move(e));
      }
    }
    // Relabelling around an end corner moves it off the plane it shares with the other end.
    for(const Corner_vertex& cv : s.corners)
      if(cv.vertex == d.first || cv.vertex == d.last)
        corner_edits(g, s, cv, edits);
    for(std::size_t c : {d.chart_a, d.chart_b}) {
      absorb_edits(g, s, c, edits);
      dissolve_edit(g, s, c, edits);
      boundary_move_edits(g, s, c, edits);
    }
    groups.emplace_back((std::min)(s.charts[d.chart_a].area, s.charts[d.chart_b].area), std::move(edits));
  }
  if(!cur.cycle_charts.empty()) {
    // A cycle of the plane order: a step the wrong way round (flip a chart to the opposite
    // direction, typically one of the strips cutting a ring), or a chart to remove.
    std::vector<Edit> edits;
    double a = std::numeric_limits<double>::max();
    for(std::size_t c : cur.cycle_charts) {
      Edit e;
      for(std::size_t f : s.charts[c].faces)
        e.emplace_back(f, opposite_of(s.charts[c].label));
      edits.push_back(std::move(e));
      a = (std::min)(a, s.charts[c].area);
    }
    for(std::size_t c : cur.cycle_charts)
      absorb_edits(g, s, c, edits);
    if(split_planes)
      plane_split_edits(g, s, cur.cycle_groups, edits);
    groups.emplace_back(a, std::move(edits));
  }
  for(const Corner_vertex& cv : s.corners) {
    if(corner_is_possible(cv))
      continue;
    std::vector<Edit> edits;
    corner_edits(g, s, cv, edits);
    double a = std::numeric_limits<double>::max();
    for(std::size_t c : cv.sector_charts)
      a = (std::min)(a, s.charts[c].area);
    groups.emplace_back(a, std::move(edits));
  }
  std::stable_sort(groups.begin(), groups.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  return groups;
}

struct Repair_statistics
{
  std::size_t iterations = 0;
  std::size_t edits = 0;
  std::size_t trials = 0;
  std::size_t bounded = 0; // candidate edits rejected by the score bound, without analysis
  bool timed_out = false;  // stopped at the deadline
  bool budget_spent = false; // stopped because `trial_budget` candidate edits were evaluated
};

// Greedy repair: each round, candidate edits around the violations (smallest charts first); the
// first edit that lowers the score is kept. Stops when valid, when no edit helps, after
// max_rounds, or (checked before each round and each look-ahead branch) once `trial_budget`
// candidate edits were evaluated (deterministic) or the wall-clock `deadline` passed. `ridges`:
// see candidate_edits; the score is then strict about the plane order (score_structure).
// `split_planes` (the last pass): the edits of candidate_edits with that flag, and the check's
// rule for the plane order in the score (resolve_cycles) besides the strict one.
inline Repair_statistics repair(const Face_graph& g, std::vector<int>& labels, std::size_t max_rounds,
                                double min_chart_fraction, std::size_t max_trials_per_round, double fidelity_weight,
                                double max_absorbed_ratio, std::size_t lookahead_width, std::size_t lookahead_trials,
                                std::chrono::steady_clock::time_point deadline,
                                std::size_t trial_budget = std::numeric_limits<std::size_t>::max(), bool ridges = false,
                                bool split_planes = false)
{
  Repair_statistics st;
  auto out_of_time = [&]() {
    if(st.trials >= trial_budget) {
      st.budget_spent = true;
      return true;
    }
    if(std::chrono::steady_clock::now() < deadline)
      return false;
    st.timed_out = true;
    return true;
  };
  // Edits that failed recently are not tried again for a few rounds (most of them keep failing,
  // and each trial costs a full analysis).
  std::map<std::array<std::size_t, 4>, std::size_t> failed;
  auto signature = [](const Edit& e) {
    std::size_t h = 0;
    for(const auto& fl : e)
      h = h * 1000003u + fl.first * 7u + std::size_t(fl.second);
    return std::array<std::size_t, 4>{{e.empty() ? 0 : e.front().first, e.size(), h,
                                       e.empty() ? 0 : std::size_t(e.front().second)}};
  };
  const std::size_t tabu_rounds = 8;
  // Two-edit look-ahead when no single edit helps: the best few rejected trials within this much
  // score of the current one, each followed by up to this many second edits.
  const double lookahead_margin = 3.0;
  // The ridge attempts count the mesh's own cyclic plane orders; the last pass (`split_planes`)
  // also takes the check's rule for the other cycles (searching the reversals of the directions
  // the mesh decides where every chart still turns right).
  const bool strict = ridges;
  Scored cur = score(g, labels, fidelity_weight, strict, split_planes);
  // Tiny charts first: absorbed into a neighbour whenever that does not make things worse.
  {
    bool changed = true;
    while(changed) {
      changed = false;
      std::vector<std::size_t> order(cur.s.charts.size());
      for(std::size_t c = 0; c < order.size(); ++c)
        order[c] = c;
      std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return cur.s.charts[a].area < cur.s.charts[b].area;
      });
      for(std::size_t c : order) {
        if(cur.s.charts[c].area >= min_chart_fraction * g.total_area)
          break;
        std::vector<Edit> edits;
        absorb_edits(g, cur.s, c, edits);
        for(const Edit& e : edits) {
          std::vector<int> trial = labels;
          apply(trial, e);
          Scored sc = score_edit(g, labels, cur, trial, e, fidelity_weight, strict, split_planes);
          ++st.trials;
          if(sc.score <= cur.score) {
            labels.swap(trial);
            cur = std::move(sc);
            ++st.edits;
            changed = true;
            break;
          }
        }
        if(changed)
          break;
      }
    }
  }
  for(; st.iterations < max_rounds && cur.violations > 0 && !out_of_time(); ++st.iterations) {
    const std::vector<std::pair<double, std::vector<Edit>>> groups = candidate_edits(g, cur, max_absorbed_ratio, ridges, split_planes);
    bool improved = false;
    // The rejected trials closest to an improvement, for a second edit when no single one helps.
    struct Near
    {
      std::vector<int> labels;
      Scored mid;
    };
    std::vector<Near> near;
    std::size_t trials = 0;
    for(const auto& grp : groups) {
      for(const Edit& e : grp.second) {
        const auto sig = signature(e);
        const auto it = failed.find(sig);
        if(it != failed.end() && st.iterations < it->second + tabu_rounds)
          continue;
        // (Bounded by the look-ahead margin: an edit within it may still be kept for a second edit.)
        if(score_lower_bound(g, labels, cur, e, fidelity_weight) >= cur.score + lookahead_margin) {
          failed[sig] = st.iterations;
          ++st.bounded;
          if(++trials >= max_trials_per_round)
            break;
          continue;
        }
        std::vector<int> trial = labels;
        apply(trial, e);
        Scored sc = score_edit(g, labels, cur, trial, e, fidelity_weight, strict, split_planes);
        ++st.trials;
        ++trials;
        if(sc.score < cur.score - 1e-9) {
          labels.swap(trial);
          cur = std::move(sc);
          ++st.edits;
          improved = true;
          break;
        }
        failed[sig] = st.iterations;
        if(sc.violations <= cur.violations + 1 && sc.score < cur.score + lookahead_margin &&
           (near.size() < lookahead_width || sc.score < near.back().mid.score)) {
          near.push_back(Near{std::move(trial), std::move(sc)});
          std::sort(near.begin(), near.end(), [](const Near& x, const Near& y) { return x.mid.score < y.mid.score; });
          if(near.size() > lookahead_width)
            near.pop_back();
        }
        if(trials >= max_trials_per_round)
          break;
      }
      if(improved || trials >= max_trials_per_round)
        break;
    }
    // Look two edits ahead: from the best rejected trials, the first second edit (around the
    // violations of the trial) that ends below the current score.
    for(std::size_t k = 0; k < near.size() && !improved && !out_of_time(); ++k) {
      const Scored& mid = near[k].mid;
      std::size_t second_trials = 0;
      for(const auto& grp : candidate_edits(g, mid, max_absorbed_ratio, ridges, split_planes)) {
        for(const Edit& e : grp.second) {
          if(score_lower_bound(g, near[k].labels, mid, e, fidelity_weight) >= cur.score - 1e-9) {
            ++st.bounded;
            if(++second_trials >= lookahead_trials)
              break;
            continue;
          }
          std::vector<int> trial = near[k].labels;
          apply(trial, e);
          Scored sc = score_edit(g, near[k].labels, mid, trial, e, fidelity_weight, strict, split_planes);
          ++st.trials;
          if(sc.score < cur.score - 1e-9) {
            labels.swap(trial);
            cur = std::move(sc);
            st.edits += 2;
            improved = true;
            break;
          }
          if(++second_trials >= lookahead_trials)
            break;
        }
        if(improved || second_trials >= lookahead_trials)
          break;
      }
    }
    if(!improved)
      break;
  }
  return st;
}

} // namespace labeling
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif
