// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Machinery of Pair_polycube.h: labeling a target by the chart ids of a source labeling (nearest
// charts, Potts graph cut on chart ids), a chart-aware repair, and the structure comparison.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_PAIRING_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_PAIRING_H

#include <CGAL/Polycube_cross_param/Polycube_labeling.h>
#include <CGAL/Polycube_cross_param/internal/Polycube_labeling/charts.h>
#include <CGAL/Polycube_cross_param/internal/Polycube_labeling/face_graph.h>
#include <CGAL/Polycube_cross_param/internal/Pair_polycube/pairing_deformation.h>

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/alpha_expansion_graphcut.h>
#include <CGAL/boost/graph/Alpha_expansion_MaxFlow_tag.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {
namespace pair_polycube {

namespace il = ::CGAL::Polycube_cross_param::internal::labeling;
constexpr std::size_t none = il::no_index;

struct Comparison
{
  bool same = false;
  std::string message;
  std::vector<std::size_t> target_to_source;
};

// The cyclic sequence of neighbouring charts of a disk chart (runs merged), mapped by `map`.
inline std::vector<std::size_t> neighbour_cycle(const il::Chart& c, const std::vector<std::size_t>* map)
{
  std::vector<std::size_t> s;
  for(const il::Chart_arc& a : c.arcs) {
    const std::size_t n = map ? (a.neighbor_chart < map->size() ? (*map)[a.neighbor_chart] : none) : a.neighbor_chart;
    if(s.empty() || s.back() != n)
      s.push_back(n);
  }
  while(s.size() > 1 && s.front() == s.back())
    s.pop_back();
  return s;
}

inline bool cyclic_equal(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b)
{
  if(a.size() != b.size())
    return false;
  if(a.empty())
    return true;
  for(std::size_t r = 0; r < a.size(); ++r) {
    bool ok = true;
    for(std::size_t i = 0; i < a.size() && ok; ++i)
      ok = a[i] == b[(i + r) % b.size()];
    if(ok)
      return true;
  }
  return false;
}

inline Comparison compare(const il::Chart_structure& ss, const il::Chart_structure& st,
                          const std::vector<std::size_t>& chart_id)
{
  Comparison r;
  const std::size_t n = ss.charts.size();
  r.target_to_source.assign(st.charts.size(), none);
  auto fail = [&](const std::string& m) {
    if(r.message.empty())
      r.message = m;
  };
  if(st.charts.size() != n)
    fail(std::to_string(st.charts.size()) + " target charts for " + std::to_string(n) + " source charts");
  std::vector<std::size_t> hit(n, none);
  for(std::size_t k = 0; k < st.charts.size(); ++k) {
    const il::Chart& c = st.charts[k];
    const std::size_t id = chart_id[c.faces.front()];
    for(std::size_t f : c.faces)
      if(chart_id[f] != id) {
        fail("target chart " + std::to_string(k) + " joins the source charts " + std::to_string(id) + " and " +
             std::to_string(chart_id[f]));
        break;
      }
    r.target_to_source[k] = id;
    if(id >= n)
      continue;
    if(hit[id] != none)
      fail("source chart " + std::to_string(id) + " is split into target charts " + std::to_string(hit[id]) + " and " +
           std::to_string(k));
    hit[id] = k;
    if(ss.charts[id].label != c.label)
      fail("target chart " + std::to_string(k) + " has another direction than source chart " + std::to_string(id));
  }
  for(std::size_t id = 0; id < n; ++id)
    if(hit[id] == none)
      fail("source chart " + std::to_string(id) + " is missing on the target");
  if(r.message.empty())
    for(std::size_t k = 0; k < st.charts.size(); ++k) {
      const il::Chart& c = st.charts[k];
      const il::Chart& s = ss.charts[r.target_to_source[k]];
      if(!c.disk() || !s.disk()) {
        fail("chart " + std::to_string(r.target_to_source[k]) + " is not a disk on both meshes");
        break;
      }
      if(!cyclic_equal(neighbour_cycle(s, nullptr), neighbour_cycle(c, &r.target_to_source))) {
        auto text = [](const std::vector<std::size_t>& v) {
          std::string t;
          for(std::size_t x : v)
            t += (t.empty() ? "" : " ") + std::to_string(x);
          return t;
        };
        fail("the neighbours around chart " + std::to_string(r.target_to_source[k]) + " differ (source: " +
             text(neighbour_cycle(s, nullptr)) + "; target: " + text(neighbour_cycle(c, &r.target_to_source)) + ")");
        break;
      }
    }
  if(ss.corners.size() != st.corners.size())
    fail(std::to_string(st.corners.size()) + " target corners for " + std::to_string(ss.corners.size()) + " source corners");
  r.same = r.message.empty();
  return r;
}

// How far a target structure is from the source's: charts missing, split, joined or of another
// direction, charts whose cyclic sequence of neighbours differs, the difference of the corner
// counts, plus the violations of the target labeling (0 exactly when the labeling is valid and
// `compare()` finds the same structure).
inline std::size_t structure_distance(const il::Chart_structure& ss, const il::Chart_structure& st,
                                      const std::vector<std::size_t>& chart_id, std::size_t violations)
{
  const std::size_t n = ss.charts.size();
  std::size_t d = violations;
  std::vector<std::size_t> hit(n, none), map(st.charts.size(), none);
  for(std::size_t k = 0; k < st.charts.size(); ++k) {
    const il::Chart& c = st.charts[k];
    const std::size_t id = chart_id[c.faces.front()];
    map[k] = id;
    for(std::size_t f : c.faces)
      if(chart_id[f] != id) {
        ++d;
        break;
      }
    if(id >= n)
      continue;
    if(hit[id] != none)
      ++d;
    else
      hit[id] = k;
    if(ss.charts[id].label != c.label)
      ++d;
  }
  for(std::size_t id = 0; id < n; ++id)
    if(hit[id] == none)
      ++d;
  for(std::size_t id = 0; id < n; ++id) {
    if(hit[id] == none)
      continue;
    const il::Chart& c = st.charts[hit[id]];
    const il::Chart& s = ss.charts[id];
    if(!c.disk() || !s.disk() || !cyclic_equal(neighbour_cycle(s, nullptr), neighbour_cycle(c, &map)))
      ++d;
  }
  d += ss.corners.size() > st.corners.size() ? ss.corners.size() - st.corners.size()
                                             : st.corners.size() - ss.corners.size();
  return d;
}

// Charts under `min_fraction` of the mesh's area, smallest first, are given to a neighbouring
// chart: the neighbour whose direction the chart's face normals fit best (area-weighted mean of
// n . d), then the others by decreasing fit; a merge is kept only when the labeling stays valid
// (`il::check()`), so a valid labeling stays valid. A chart no merge keeps valid is left as it is.
// `merged` counts the merges kept. The labels of the faces of a merged chart become the
// neighbour's direction (the chart joins every neighbour of that direction).
inline std::vector<int> merge_small_chart_labels(const il::Face_graph& g, std::vector<int> labels, double min_fraction,
                                                 std::size_t& merged)
{
  merged = 0;
  if(!(min_fraction > 0) || !(g.total_area > 0))
    return labels;
  // Faces of charts that could not be merged (a chart is known by any of its faces).
  std::vector<bool> kept_face(labels.size(), false);
  for(;;) {
    const il::Chart_structure cs = il::analyse_charts(g, labels);
    std::size_t pick = none;
    for(std::size_t c = 0; c < cs.charts.size(); ++c) {
      const il::Chart& ch = cs.charts[c];
      if(ch.faces.empty() || kept_face[ch.faces.front()] || ch.area >= min_fraction * g.total_area)
        continue;
      if(pick == none || ch.area < cs.charts[pick].area)
        pick = c;
    }
    if(pick == none)
      return labels;
    const il::Chart& ch = cs.charts[pick];
    // Area-weighted fit of the chart's normals to each direction.
    std::array<double, 6> fit{{0, 0, 0, 0, 0, 0}};
    for(std::size_t f : ch.faces)
      for(int l = 0; l < 6; ++l)
        fit[std::size_t(l)] += g.areas[f] * g.normals[f][std::size_t(il::axis_of(l))] * il::sign_of(l);
    std::vector<int> directions;
    for(std::size_t n : ch.neighbors)
      if(n < cs.charts.size() &&
         std::find(directions.begin(), directions.end(), cs.charts[n].label) == directions.end())
        directions.push_back(cs.charts[n].label);
    std::stable_sort(directions.begin(), directions.end(),
                     [&](int a, int b) { return fit[std::size_t(a)] > fit[std::size_t(b)]; });
    bool done = false;
    for(int d : directions) {
      std::vector<int> trial = labels;
      for(std::size_t f : ch.faces)
        trial[f] = d;
      if(il::check(g, trial).valid()) {
        labels = std::move(trial);
        ++merged;
        done = true;
        break;
      }
    }
    if(!done)
      for(std::size_t f : ch.faces)
        kept_face[f] = true;
  }
}

struct Pairing_parameters
{
  double distance_scale = 0.02;
  double normal_weight = 0.5;
  std::size_t neighbours = 48;
  std::vector<double> smoothness;
  std::size_t max_repair_rounds = 60;
  bool nearest = true;
  std::size_t structure_rounds = 12;
  std::size_t structure_evaluations = 400; // candidate edits scored per attempt
  std::size_t normal_fit_rounds = 0;       // rounds of fit_normals() once the structure is reached
  bool grow_missing_charts = true;         // refine() grows a source chart the target lacks first
  // Whether "nearest with normals" (argmin of the whole data cost) is tried after "nearest".
  bool nearest_with_normals = false;
  // An attempt with the source's structure whose target misfit is at most the source's misfit
  // plus this is returned at once; the others are compared by misfit (see pair_labeling()).
  double misfit_tolerance = 0.02;
  // Attempts with the source's structure (but a larger misfit) gathered before the one of least
  // misfit is returned; 1 returns the first one that has the structure.
  std::size_t structured_attempts = 1;
  std::size_t max_work = 0;                // work units of the whole pairing; 0: no limit
  Deformation_parameters deformation;
};

// Thrown when the work of a pairing exceeds `Pairing_parameters::max_work` (the public function
// turns it into a `Pair_polycube_error`).
struct Work_limit_reached
{
  std::size_t work = 0;  // units counted when the limit was passed
  std::size_t limit = 0; // the limit
  std::string where;     // the step that passed it
};

struct Pairing_result
{
  std::vector<std::size_t> chart_id;
  std::vector<int> labels;
  std::string route;
  std::size_t attempts = 0;
  std::vector<std::string> messages;
  std::size_t work = 0;        // work units counted (all attempts)
  std::size_t evaluations = 0; // candidate edits of the local structure repair scored (all attempts)
};

class Pairing
{
public:
  Pairing(const il::Face_graph& gs, const il::Chart_structure& ss, const il::Face_graph& gt, const Pairing_parameters& p)
      : gs_(gs), ss_(ss), gt_(gt), p_(p)
  {
    nc_ = ss.charts.size();
    adjacent_.assign(nc_, std::vector<bool>(nc_, false));
    for(std::size_t c = 0; c < nc_; ++c)
      for(std::size_t n : ss.charts[c].neighbors)
        if(n < nc_)
          adjacent_[c][n] = adjacent_[n][c] = true;
    charge(gt.num_faces() * (p.neighbours + 8 * p.deformation.iterations) + gs.num_faces(), "nearest samples");
    candidates();
  }

  // Work units counted so far. A unit is about one face visit of the repair loops (a face and its
  // neighbours examined); every step charges its units before it runs, so the count, and where the
  // limit is passed, depend only on the input and the parameters, never on the machine or its load.
  std::size_t work() const { return work_; }

  // Candidate edits of the local structure repair scored so far (all calls of refine()).
  std::size_t evaluations() const { return evaluations_; }

  // Adds `units` of work; throws Work_limit_reached when the total passes the limit.
  void charge(std::size_t units, const char* where) const
  {
    work_ += units;
    if(p_.max_work > 0 && work_ > p_.max_work)
      throw Work_limit_reached{work_, p_.max_work, where};
  }

  // Nearest chart of every target face (by distance only).
  std::vector<std::size_t> nearest() const
  {
    std::vector<std::size_t> id(gt_.num_faces());
    for(std::size_t f = 0; f < id.size(); ++f)
      id[f] = cand_[f].front().first;
    return id;
  }

  // Chart of least data cost (distance and normal terms) of every target face, among its candidates.
  std::vector<std::size_t> nearest_with_normals() const
  {
    charge(gt_.num_faces() * 4, "nearest with normals");
    std::vector<std::size_t> id(gt_.num_faces());
    for(std::size_t f = 0; f < id.size(); ++f) {
      double best = std::numeric_limits<double>::infinity();
      for(const auto& cd : cand_[f]) {
        const double v = cost(f, cd.first);
        if(v < best) {
          best = v;
          id[f] = cd.first;
        }
      }
    }
    return id;
  }

  double cost(std::size_t f, std::size_t c) const
  {
    double d = far_[f];
    for(const auto& cd : cand_[f])
      if(cd.first == c) {
        d = cd.second;
        break;
      }
    const int l = ss_.charts[c].label;
    const double dot = gt_.normals[f][std::size_t(il::axis_of(l))] * il::sign_of(l);
    return d / (p_.distance_scale * diag_) + p_.normal_weight * (1.0 - dot);
  }

  std::vector<std::size_t> graph_cut(double smoothness) const
  {
    const std::size_t nf = gt_.num_faces();
    const double mean_area = gt_.total_area / double(std::max<std::size_t>(nf, 1));
    const double mean_len = gt_.mean_edge_length > 0 ? gt_.mean_edge_length : 1.0;
    std::vector<std::pair<std::size_t, std::size_t>> edges;
    std::vector<double> w;
    for(std::size_t f = 0; f < nf; ++f)
      for(int i = 0; i < 3; ++i) {
        const std::size_t n = gt_.neighbor[f][std::size_t(i)];
        if(n == none || n < f)
          continue;
        edges.emplace_back(f, n);
        w.push_back(smoothness * gt_.edge_length(f, i) / mean_len);
      }
    // alpha expansion: a few cycles of one max-flow per chart over the face graph
    charge(4 * nc_ * (nf + edges.size()), "graph cut");
    std::vector<std::vector<double>> cost_matrix(nc_, std::vector<double>(nf));
    for(std::size_t f = 0; f < nf; ++f) {
      const double a = mean_area > 0 ? gt_.areas[f] / mean_area : 1.0;
      for(std::size_t c = 0; c < nc_; ++c)
        cost_matrix[c][f] = a * cost(f, c);
    }
    std::vector<std::size_t> lab = nearest();
    CGAL::alpha_expansion_graphcut(edges, w, cost_matrix, lab, CGAL::Alpha_expansion_MaxFlow_tag());
    return lab;
  }

  // Chart-aware repair: one connected region per chart id, contacts only between source neighbours.
  void repair(std::vector<std::size_t>& id) const
  {
    seed_missing(id);
    repair_contacts(id, 4);
  }

  // Up to `passes` rounds of connecting every chart id and fixing its contacts (wrong ones
  // relabelled, missing ones created), until a round changes nothing; connected at the end.
  void repair_contacts(std::vector<std::size_t>& id, int passes) const
  {
    for(int pass = 0; pass < passes; ++pass) {
      connect(id);
      const bool a = fix_contacts(id);
      connect(id);
      const bool b = create_missing_contacts(id);
      if(!a && !b)
        break;
    }
    connect(id);
  }

  // Local repair of the structure: while the target differs from the source, the runs of faces
  // along the boundary arcs of a chart whose cyclic sequence of neighbours differs (an extra
  // contact, a neighbour touched twice) are relabelled, on either side of the arc and a few rings
  // deep, to the chart, to the arc's neighbour or to the neighbours before and after the arc; each
  // candidate is followed by the chart-aware repair and scored by `structure_distance()`; the first
  // candidate that lowers the distance is kept, and the search starts again. The arcs of a chart
  // with a violation of the direction labeling (e.g. a wrong turning number) are candidates too.
  // A source chart missing on the target is first grown (create_missing_charts()), kept when the
  // distance falls; while one is still missing nothing else is tried (the edits cannot create
  // one); the search stops after `structure_evaluations` candidates scored (per call). Returns the final
  // distance.
  std::size_t refine(std::vector<std::size_t>& id) const
  {
    std::size_t d = distance(id);
    // The candidates move boundaries; they cannot create a chart the target lacks: the missing
    // charts are grown first (kept when the distance falls), and nothing else is tried when one
    // is still missing.
    if(!all_present(id)) {
      std::vector<std::size_t> trial = id;
      if(p_.grow_missing_charts && create_missing_charts(trial)) {
        repair_after_edit(trial);
        const std::size_t t = distance(trial);
        if(t < d) {
          id = std::move(trial);
          d = t;
        }
      }
      if(!all_present(id))
        return d;
    }
    std::size_t scored = 0;
    auto exhausted = [&] { return scored >= p_.structure_evaluations; };
    for(std::size_t round = 0; round < p_.structure_rounds && d > 0 && !exhausted(); ++round) {
      const std::vector<std::vector<std::size_t>> regions = candidate_regions(id);
      std::size_t best_d = d;
      std::vector<std::size_t> best;
      for(std::size_t k = 0; k + 1 < regions.size() && !exhausted(); k += 2) {
        ++scored;
        ++evaluations_;
        // regions[k] is a list of faces, regions[k + 1] holds the chart id they take.
        std::vector<std::size_t> trial = id;
        for(std::size_t f : regions[k])
          trial[f] = regions[k + 1].front();
        repair_after_edit(trial);
        const std::size_t t = distance(trial);
        if(t < best_d) {
          // The first candidate that gets closer is kept (the candidates come shallow first).
          best_d = t;
          best = std::move(trial);
          break;
        }
      }
      if(best.empty())
        break;
      id = std::move(best);
      d = best_d;
    }
    return d;
  }

  // Mean misfit to the normals, sum of area (1 - n . d) over the total area, of chart ids `id` on
  // the target (`target` true) or of the source's own charts.
  double misfit(const std::vector<std::size_t>& id, bool target) const
  {
    const il::Face_graph& g = target ? gt_ : gs_;
    charge(g.num_faces(), "normal misfit");
    double m = 0;
    for(std::size_t f = 0; f < g.num_faces(); ++f) {
      const int l = ss_.charts[target ? id[f] : ss_.chart_of_face[f]].label;
      m += g.areas[f] * (1.0 - g.normals[f][std::size_t(il::axis_of(l))] * il::sign_of(l));
    }
    return g.total_area > 0 ? m / g.total_area : 0.0;
  }

  // Once the target has the source's structure (distance 0) but fits its normals worse than the
  // source fits its own (mean misfit()), the boundary faces whose normal fits a neighbouring
  // chart (a source neighbour) clearly better, by more than 0.3 in n . d, are given to it: all
  // such faces at once, then the better half, quarter, eighth (by gain) when the structure is
  // lost; each trial is followed by the chart-aware repair and kept only when the structure stays
  // the same and the misfit falls. At most `normal_fit_rounds` rounds; stops when the target fits
  // as well as the source. A mesh paired with itself is left as it is (equal misfits). Returns
  // the number of rounds kept.
  std::size_t fit_normals(std::vector<std::size_t>& id) const
  {
    if(p_.normal_fit_rounds == 0)
      return 0;
    const double source_misfit = misfit(id, false);
    std::size_t kept = 0;
    auto fit = [&](std::size_t f, std::size_t c) {
      const int l = ss_.charts[c].label;
      return gt_.normals[f][std::size_t(il::axis_of(l))] * il::sign_of(l);
    };
    for(std::size_t round = 0; round < p_.normal_fit_rounds; ++round) {
      const double m = misfit(id, true);
      if(m <= source_misfit)
        break;
      charge(4 * id.size(), "normal fit moves");
      std::vector<std::pair<double, std::pair<std::size_t, std::size_t>>> moves; // gain, face, chart
      for(std::size_t f = 0; f < id.size(); ++f) {
        const std::size_t a = id[f];
        const double fa = fit(f, a);
        double gain = 0.3;
        std::size_t to = none;
        for(std::size_t n : gt_.neighbor[f])
          if(n != none && id[n] != a && adjacent_[a][id[n]] && fit(f, id[n]) - fa > gain) {
            gain = fit(f, id[n]) - fa;
            to = id[n];
          }
        if(to != none)
          moves.push_back({gain, {f, to}});
      }
      if(moves.empty())
        break;
      std::stable_sort(moves.begin(), moves.end(),
                       [](const auto& x, const auto& y) { return x.first > y.first; });
      bool accepted = false;
      for(std::size_t size = moves.size(), tries = 0; size > 0 && tries < 4 && !accepted; size /= 2, ++tries) {
        std::vector<std::size_t> trial = id;
        for(std::size_t i = 0; i < size; ++i)
          trial[moves[i].second.first] = moves[i].second.second;
        repair_after_edit(trial);
        if(distance(trial) == 0 && misfit(trial, true) < m) {
          id = std::move(trial);
          accepted = true;
        }
      }
      if(!accepted)
        break;
      ++kept;
    }
    return kept;
  }

  // structure_distance() of the direction labeling of the chart ids `id`.
  std::size_t distance(const std::vector<std::size_t>& id) const
  {
    charge(16 * id.size(), "structure check");
    const std::vector<int> labels = directions(id);
    const Labeling_check chk = il::check(gt_, labels);
    const il::Chart_structure st = il::analyse_charts(gt_, labels);
    return structure_distance(ss_, st, id, chk.violations.size());
  }

  std::vector<int> directions(const std::vector<std::size_t>& id) const
  {
    std::vector<int> l(id.size());
    for(std::size_t f = 0; f < id.size(); ++f)
      l[f] = ss_.charts[id[f]].label;
    return l;
  }

private:
  void candidates()
  {
    using P = Index_point_search::P;
    using Pmap = Index_point_search::Pmap;
    using Traits = Index_point_search::Traits;
    using Search = Index_point_search::Search;
    using Tree = Index_point_search::Tree;
    std::array<double, 3> smin, smax, tmin, tmax;
    bbox(gs_, smin, smax);
    bbox(gt_, tmin, tmax);
    diag_ = 0;
    for(int a = 0; a < 3; ++a)
      diag_ += (tmax[a] - tmin[a]) * (tmax[a] - tmin[a]);
    diag_ = std::sqrt(diag_);
    if(!(diag_ > 0))
      diag_ = 1;
    // The source vertices mapped affinely, axis by axis, onto the target's bounding box, then
    // deformed onto the target (when asked); the samples are the centroids of the moved faces.
    std::vector<Point3> moved(gs_.num_vertices());
    for(std::size_t v = 0; v < moved.size(); ++v)
      for(std::size_t a = 0; a < 3; ++a) {
        const double se = smax[a] - smin[a];
        const double c = gs_.points[v][a];
        moved[v][a] = se > 0 ? tmin[a] + (c - smin[a]) * (tmax[a] - tmin[a]) / se : c;
      }
    moved = deform_onto(gs_, std::move(moved), gt_, p_.deformation);
    std::vector<P> pts(gs_.num_faces());
    for(std::size_t f = 0; f < pts.size(); ++f) {
      std::array<double, 3> q{{0, 0, 0}};
      for(std::size_t k : gs_.vertices[f])
        for(std::size_t a = 0; a < 3; ++a)
          q[a] += moved[k][a] / 3.0;
      pts[f] = P(q[0], q[1], q[2]);
    }
    std::vector<std::size_t> idx(pts.size());
    for(std::size_t i = 0; i < idx.size(); ++i)
      idx[i] = i;
    const Pmap pmap = CGAL::make_property_map(pts);
    Tree tree(idx.begin(), idx.end(), Tree::Splitter(), Traits(pmap));
    Search::Distance dist(pmap);
    cand_.assign(gt_.num_faces(), {});
    far_.assign(gt_.num_faces(), 0);
    const unsigned k = unsigned(std::max<std::size_t>(1, std::min(p_.neighbours, pts.size())));
    for(std::size_t f = 0; f < gt_.num_faces(); ++f) {
      const auto c = centroid(gt_, f);
      // The k nearest samples, unsorted (last argument) (sorting all k costs more than the rest of the loop);
      // the least distance per chart, then the charts by that distance (nearest first).
      Search search(tree, P(c[0], c[1], c[2]), k, 0, true, dist, false);
      double dmax = 0;
      std::vector<std::pair<std::size_t, double>>& list = cand_[f];
      for(const auto& it : search) {
        const std::size_t ch = ss_.chart_of_face[it.first];
        const double d = std::sqrt(it.second);
        dmax = std::max(dmax, d);
        bool found = false;
        for(auto& cd : list)
          if(cd.first == ch) {
            cd.second = std::min(cd.second, d);
            found = true;
            break;
          }
        if(!found)
          list.emplace_back(ch, d);
      }
      std::sort(list.begin(), list.end(), [](const std::pair<std::size_t, double>& a, const std::pair<std::size_t, double>& b) {
        return a.second < b.second || (a.second == b.second && a.first < b.first);
      });
      far_[f] = dmax + 2 * p_.distance_scale * diag_;
    }
  }

  static void bbox(const il::Face_graph& g, std::array<double, 3>& lo, std::array<double, 3>& hi)
  {
    lo.fill(std::numeric_limits<double>::infinity());
    hi.fill(-std::numeric_limits<double>::infinity());
    for(const auto& p : g.points)
      for(int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], p[a]);
        hi[a] = std::max(hi[a], p[a]);
      }
  }

  static std::array<double, 3> centroid(const il::Face_graph& g, std::size_t f)
  {
    std::array<double, 3> c{{0, 0, 0}};
    for(int k = 0; k < 3; ++k)
      for(int a = 0; a < 3; ++a)
        c[a] += g.points[g.vertices[f][std::size_t(k)]][a] / 3.0;
    return c;
  }

  bool bad(std::size_t a, std::size_t b) const { return a != b && !adjacent_[a][b]; }

  void repair_after_edit(std::vector<std::size_t>& id) const { repair_contacts(id, 2); }

  // Faces of target chart `chart` (of `st`) within `depth` rings of the seeds (the seeds in it
  // are ring 1).
  std::vector<std::size_t> rings(const il::Chart_structure& st, std::size_t chart, const std::vector<std::size_t>& seeds,
                                 std::size_t depth) const
  {
    std::vector<std::size_t> out;
    std::vector<std::size_t> level(st.chart_of_face.size(), none);
    for(std::size_t f : seeds)
      if(f != none && st.chart_of_face[f] == chart && level[f] == none) {
        level[f] = 1;
        out.push_back(f);
      }
    for(std::size_t i = 0; i < out.size(); ++i) {
      const std::size_t f = out[i];
      if(level[f] >= depth)
        continue;
      for(std::size_t n : gt_.neighbor[f])
        if(n != none && st.chart_of_face[n] == chart && level[n] == none) {
          level[n] = level[f] + 1;
          out.push_back(n);
        }
    }
    return out;
  }

  // Candidate edits (pairs of entries: faces, then {chart id}) for the charts whose cyclic
  // sequence of neighbours differs from the source's: for every arc whose removal from the
  // target sequence brings it to the source's (or whose neighbour is touched twice; every arc
  // of a chart with a violation of the direction labeling), the faces
  // along it on either side, 1, 2, 4 and 8 rings deep, given to the chart, the arc's neighbour
  // or the neighbours before and after the arc.
  std::vector<std::vector<std::size_t>> candidate_regions(const std::vector<std::size_t>& id) const
  {
    std::vector<std::vector<std::size_t>> out;
    charge(16 * id.size(), "structure candidates");
    const std::vector<int> labels = directions(id);
    il::Chart_structure st = il::analyse_charts(gt_, labels);
    std::vector<bool> violating(st.charts.size(), false);
    for(const Labeling_violation& v : il::check(gt_, labels).violations)
      if(v.chart < violating.size())
        violating[v.chart] = true;
    std::vector<std::size_t> map(st.charts.size(), none), hit(nc_, none);
    for(std::size_t k = 0; k < st.charts.size(); ++k) {
      map[k] = id[st.charts[k].faces.front()];
      if(map[k] < nc_ && hit[map[k]] == none)
        hit[map[k]] = k;
    }
    auto add = [&](std::vector<std::size_t> faces, std::size_t to) {
      if(faces.empty() || to >= nc_)
        return;
      out.push_back(std::move(faces));
      out.push_back({to});
    };
    for(std::size_t k = 0; k < st.charts.size(); ++k) {
      const il::Chart& c = st.charts[k];
      const std::size_t cid = map[k];
      if(cid >= nc_ || hit[cid] != k || !c.disk() || !ss_.charts[cid].disk())
        continue;
      const std::vector<std::size_t> source_cycle = neighbour_cycle(ss_.charts[cid], nullptr);
      const std::vector<std::size_t> target_cycle = neighbour_cycle(c, &map);
      const bool all_arcs = violating[k];
      if(!all_arcs && cyclic_equal(source_cycle, target_cycle))
        continue;
      // The halfedges of the loop, grouped into arcs as chart_arcs() does.
      const std::vector<il::Half>& loop = c.loops.front();
      const std::size_t start = il::loop_run_start(gt_, st, loop);
      std::vector<std::vector<il::Half>> arcs;
      std::vector<std::size_t> arc_chart;
      for(std::size_t i = 0; i < loop.size(); ++i) {
        const il::Half& h = loop[(start + i) % loop.size()];
        const std::size_t n = il::loop_neighbour(gt_, st, h);
        if(arcs.empty() || arc_chart.back() != n) {
          arcs.emplace_back();
          arc_chart.push_back(n);
        }
        arcs.back().push_back(h);
      }
      const std::size_t m = arcs.size();
      if(m < 2)
        continue;
      for(std::size_t j = 0; j < m; ++j) {
        const std::size_t n = arc_chart[j];
        if(n == none || n >= map.size())
          continue;
        std::size_t times = 0;
        for(std::size_t x : arc_chart)
          times += x == n ? 1 : 0;
        // The target sequence without this arc.
        std::vector<std::size_t> without;
        for(std::size_t i = 0; i < m; ++i)
          if(i != j) {
            const std::size_t x = arc_chart[i] < map.size() ? map[arc_chart[i]] : none;
            if(without.empty() || without.back() != x)
              without.push_back(x);
          }
        while(without.size() > 1 && without.front() == without.back())
          without.pop_back();
        if(!all_arcs && times < 2 && !cyclic_equal(without, source_cycle))
          continue;
        const std::size_t before = arc_chart[(j + m - 1) % m], after = arc_chart[(j + 1) % m];
        std::vector<std::size_t> inside, outside;
        for(const il::Half& h : arcs[j]) {
          inside.push_back(h.f);
          outside.push_back(gt_.neighbor[h.f][std::size_t(h.i)]);
        }
        for(std::size_t depth : {1, 2, 4, 8}) {
          const std::vector<std::size_t> in = rings(st, k, inside, depth);
          const std::vector<std::size_t> outer = rings(st, n, outside, depth);
          for(std::size_t to : {before, after})
            if(to < map.size()) {
              add(in, map[to]);
              add(outer, map[to]);
            }
          add(outer, cid);
          add(in, map[n]);
        }
      }
    }
    return out;
  }

  bool all_present(const std::vector<std::size_t>& id) const
  {
    std::vector<bool> present(nc_, false);
    for(std::size_t c : id)
      present[c] = true;
    return std::find(present.begin(), present.end(), false) == present.end();
  }

  // Every chart id the target lacks is grown as one region: from the face of least cost for it,
  // the neighbouring faces of least cost whose normal lies within about 66 degrees of the chart's
  // direction, until the region has the chart's share of the source's area; faces are taken only
  // from charts that keep at least half of their own faces. Returns true when a chart was grown.
  bool create_missing_charts(std::vector<std::size_t>& id) const
  {
    const std::size_t nf = id.size();
    std::vector<std::size_t> count(nc_, 0);
    std::vector<double> share(nc_, 0);
    for(std::size_t c : id)
      ++count[c];
    for(std::size_t f = 0; f < gs_.num_faces() && f < ss_.chart_of_face.size(); ++f)
      if(ss_.chart_of_face[f] < nc_ && gs_.total_area > 0)
        share[ss_.chart_of_face[f]] += gs_.areas[f] / gs_.total_area;
    const std::vector<std::size_t> initial = count;
    bool grown = false;
    for(std::size_t c = 0; c < nc_; ++c) {
      if(count[c] > 0)
        continue;
      charge(8 * nf, "growing a missing chart");
      const int l = ss_.charts[c].label;
      const std::size_t axis = std::size_t(il::axis_of(l));
      const double sign = il::sign_of(l);
      auto fits = [&](std::size_t f) { return gt_.normals[f][axis] * sign >= 0.4; };
      auto can_take = [&](std::size_t f) {
        return id[f] != c && count[id[f]] > 1 && 2 * (count[id[f]] - 1) >= initial[id[f]];
      };
      std::size_t seed = none;
      double best = std::numeric_limits<double>::infinity();
      for(std::size_t f = 0; f < nf; ++f)
        if(fits(f) && can_take(f)) {
          const double v = cost(f, c);
          if(v < best) {
            best = v;
            seed = f;
          }
        }
      if(seed == none)
        continue;
      const double want = share[c] * gt_.total_area;
      double area = 0;
      using Item = std::pair<double, std::size_t>;
      std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
      std::vector<bool> queued(nf, false);
      q.push({best, seed});
      queued[seed] = true;
      while(!q.empty() && area < want) {
        const std::size_t f = q.top().second;
        q.pop();
        if(!can_take(f))
          continue;
        --count[id[f]];
        id[f] = c;
        ++count[c];
        area += gt_.areas[f];
        for(std::size_t n : gt_.neighbor[f])
          if(n != none && !queued[n] && fits(n)) {
            queued[n] = true;
            q.push({cost(n, c), n});
          }
      }
      grown = true;
    }
    return grown;
  }

  // Every chart id gets at least one face: the face of least cost for it.
  void seed_missing(std::vector<std::size_t>& id) const
  {
    std::vector<std::size_t> count(nc_, 0);
    for(std::size_t c : id)
      ++count[c];
    for(std::size_t c = 0; c < nc_; ++c) {
      if(count[c] > 0)
        continue;
      charge(id.size(), "seeding a missing chart");
      std::size_t best = none;
      double bc = std::numeric_limits<double>::infinity();
      for(std::size_t f = 0; f < id.size(); ++f) {
        if(count[id[f]] <= 1)
          continue;
        const double v = cost(f, c);
        if(v < bc) {
          bc = v;
          best = f;
        }
      }
      if(best != none) {
        --count[id[best]];
        id[best] = c;
        ++count[c];
      }
    }
  }

  // Keep the largest connected region of every id; regrow the other faces from the kept regions
  // by increasing cost (a face joins a region across an edge, so every region stays connected).
  void connect(std::vector<std::size_t>& id) const
  {
    const std::size_t nf = id.size();
    // components, then the regrowth: a face popped from the queue per face, 3 pushes each
    charge(8 * nf, "connect");
    std::vector<std::size_t> comp(nf, none);
    std::vector<double> comp_area;
    std::vector<std::size_t> comp_id;
    for(std::size_t f = 0; f < nf; ++f) {
      if(comp[f] != none)
        continue;
      const std::size_t k = comp_area.size();
      comp_area.push_back(0);
      comp_id.push_back(id[f]);
      std::vector<std::size_t> stack{f};
      comp[f] = k;
      while(!stack.empty()) {
        const std::size_t g = stack.back();
        stack.pop_back();
        comp_area[k] += gt_.areas[g] + 1e-300;
        for(std::size_t n : gt_.neighbor[g])
          if(n != none && comp[n] == none && id[n] == id[g]) {
            comp[n] = k;
            stack.push_back(n);
          }
      }
    }
    std::vector<std::size_t> keep(nc_, none);
    for(std::size_t k = 0; k < comp_area.size(); ++k) {
      std::size_t& kk = keep[comp_id[k]];
      if(kk == none || comp_area[k] > comp_area[kk])
        kk = k;
    }
    std::vector<bool> assigned(nf, false);
    for(std::size_t f = 0; f < nf; ++f)
      assigned[f] = keep[id[f]] == comp[f];
    using Item = std::pair<double, std::pair<std::size_t, std::size_t>>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
    auto push_neighbours = [&](std::size_t f) {
      for(std::size_t n : gt_.neighbor[f])
        if(n != none && !assigned[n])
          q.push({cost(n, id[f]), {n, id[f]}});
    };
    for(std::size_t f = 0; f < nf; ++f)
      if(assigned[f])
        push_neighbours(f);
    while(!q.empty()) {
      const Item it = q.top();
      q.pop();
      const std::size_t f = it.second.first;
      if(assigned[f])
        continue;
      assigned[f] = true;
      id[f] = it.second.second;
      push_neighbours(f);
    }
  }

  // Relabel faces on contacts between charts that are not source neighbours, while it helps.
  bool fix_contacts(std::vector<std::size_t>& id) const
  {
    bool changed = false;
    for(std::size_t round = 0; round < p_.max_repair_rounds; ++round) {
      charge(id.size(), "contact repair");
      std::size_t edits = 0;
      for(std::size_t f = 0; f < id.size(); ++f) {
        int b0 = 0;
        for(std::size_t n : gt_.neighbor[f])
          if(n != none && bad(id[f], id[n]))
            ++b0;
        // Vertex contacts count too (a corner of the target that the source does not have).
        int v0 = vertex_bad(id, f, id[f]);
        if(b0 == 0 && v0 == 0)
          continue;
        std::size_t best = id[f];
        int best_score = 4 * b0 + v0;
        for(std::size_t n : gt_.neighbor[f]) {
          if(n == none || id[n] == id[f])
            continue;
          const std::size_t c = id[n];
          int b = 0;
          for(std::size_t m : gt_.neighbor[f])
            if(m != none && bad(c, id[m]))
              ++b;
          const int s = 4 * b + vertex_bad(id, f, c);
          if(s < best_score) {
            best_score = s;
            best = c;
          }
        }
        if(best != id[f]) {
          id[f] = best;
          ++edits;
        }
      }
      if(edits == 0)
        break;
      changed = true;
    }
    return changed;
  }

  // Source neighbours that touch on the target only at a vertex (e.g. four charts meeting where
  // the source has two corners joined by a short arc): the faces of the fan between them on the
  // shorter side take the first chart, which gives the two charts an edge in common.
  bool create_missing_contacts(std::vector<std::size_t>& id) const
  {
    charge(2 * id.size() + 8 * gt_.num_vertices() + nc_ * nc_, "missing contacts");
    std::vector<std::vector<bool>> touch(nc_, std::vector<bool>(nc_, false));
    for(std::size_t f = 0; f < id.size(); ++f)
      for(std::size_t n : gt_.neighbor[f])
        if(n != none)
          touch[id[f]][id[n]] = true;
    bool changed = false;
    std::vector<std::pair<std::size_t, int>> fan;
    for(std::size_t v = 0; v < gt_.num_vertices(); ++v) {
      if(!gt_.fan(v, fan))
        continue;
      const std::size_t m = fan.size();
      bool done = false;
      for(std::size_t i = 0; i < m && !done; ++i)
        for(std::size_t j = 0; j < m && !done; ++j) {
          const std::size_t a = id[fan[i].first], b = id[fan[j].first];
          if(a == b || !adjacent_[a][b] || touch[a][b])
            continue;
          // Faces strictly between i and j, both ways round; the shorter run takes a.
          const std::size_t forward = (j + m - i) % m - 1, backward = (i + m - j) % m - 1;
          const bool fw = forward <= backward;
          const std::size_t len = fw ? forward : backward;
          for(std::size_t k = 1; k <= len; ++k) {
            const std::size_t idx = fw ? (i + k) % m : (i + m - k) % m;
            id[fan[idx].first] = a;
          }
          touch[a][b] = touch[b][a] = true;
          changed = true;
          done = true;
        }
    }
    // Source neighbours that do not touch at all: the shortest face path from a to b (a few
    // rings at most) takes a.
    for(std::size_t a = 0; a < nc_; ++a)
      for(std::size_t b = a + 1; b < nc_; ++b) {
        if(!adjacent_[a][b] || touch[a][b])
          continue;
        if(connect_pair(id, a, b)) {
          touch[a][b] = touch[b][a] = true;
          changed = true;
        }
      }
    return changed;
  }

  bool connect_pair(std::vector<std::size_t>& id, std::size_t a, std::size_t b) const
  {
    const std::size_t nf = id.size();
    charge(2 * nf, "connecting two charts");
    std::vector<std::size_t> parent(nf, none), depth(nf, 0);
    std::vector<std::size_t> queue;
    for(std::size_t f = 0; f < nf; ++f)
      if(id[f] == a) {
        parent[f] = f;
        queue.push_back(f);
      }
    const std::size_t max_depth = 8;
    for(std::size_t qi = 0; qi < queue.size(); ++qi) {
      const std::size_t f = queue[qi];
      for(std::size_t n : gt_.neighbor[f]) {
        if(n == none || parent[n] != none)
          continue;
        if(id[n] == b) {
          for(std::size_t g = f; id[g] != a; g = parent[g])
            id[g] = a;
          return true;
        }
        if(depth[f] + 1 > max_depth)
          continue;
        parent[n] = f;
        depth[n] = depth[f] + 1;
        queue.push_back(n);
      }
    }
    return false;
  }

  // Number of faces around the vertices of f whose id is a non-neighbour of c.
  int vertex_bad(const std::vector<std::size_t>& id, std::size_t f, std::size_t c) const
  {
    charge(4, "contact repair");
    int b = 0;
    std::vector<std::pair<std::size_t, int>> fan;
    for(std::size_t v : gt_.vertices[f]) {
      if(!gt_.fan(v, fan))
        continue;
      for(const auto& fi : fan)
        if(fi.first != f && bad(c, id[fi.first]))
          ++b;
    }
    return b;
  }

  const il::Face_graph& gs_;
  const il::Chart_structure& ss_;
  const il::Face_graph& gt_;
  Pairing_parameters p_;
  std::size_t nc_ = 0;
  double diag_ = 1;
  std::vector<std::vector<bool>> adjacent_;
  std::vector<std::vector<std::pair<std::size_t, double>>> cand_;
  std::vector<double> far_;
  mutable std::size_t work_ = 0;
  mutable std::size_t evaluations_ = 0;
};

// The attempts in order: "nearest" (exact for a mesh paired with itself), "nearest with normals"
// (when asked), then one graph cut per smoothness weight; each is repaired and refined. An
// attempt that reaches the source's structure with a target misfit (Pairing::misfit()) at most
// the source's plus `misfit_tolerance` is returned at once; otherwise up to `structured_attempts`
// attempts with the structure are gathered and the one of least misfit is returned (the first
// attempts map the target by distance alone and may fit its normals poorly). Without any, the
// attempt with the fewest problems is returned.
inline Pairing_result pair_labeling(const il::Face_graph& gs, const il::Chart_structure& ss, const il::Face_graph& gt,
                                    const Pairing_parameters& p)
{
  Pairing_result best;
  std::size_t best_problems = std::numeric_limits<std::size_t>::max();
  double best_misfit = std::numeric_limits<double>::infinity();
  std::size_t structured = 0;
  if(ss.charts.empty() || gt.num_faces() == 0)
    return best;
  const Pairing pairing(gs, ss, gt, p);
  double source_misfit = 0;
  {
    const std::vector<std::size_t> any(gt.num_faces(), 0);
    source_misfit = pairing.misfit(any, false);
  }
  // Returns true when the search may stop.
  auto attempt = [&](std::vector<std::size_t> id, const std::string& route) {
    ++best.attempts;
    pairing.repair(id);
    if(pairing.refine(id) == 0)
      pairing.fit_normals(id);
    std::vector<int> labels = pairing.directions(id);
    const Labeling_check chk = il::check(gt, labels);
    const il::Chart_structure st = il::analyse_charts(gt, labels);
    const Comparison c = compare(ss, st, id);
    const std::size_t problems = chk.violations.size() + (c.same ? 0 : 1 + (st.charts.size() > ss.charts.size()
                                                                                 ? st.charts.size() - ss.charts.size()
                                                                                 : ss.charts.size() - st.charts.size()));
    const double m = problems == 0 ? pairing.misfit(id, true) : std::numeric_limits<double>::infinity();
    best.messages.push_back(route + ": " + chk.summary() + (c.same ? "; same structure" : "; " + c.message) +
                            (problems == 0 ? "; misfit " + std::to_string(m) + " (source " +
                                                 std::to_string(source_misfit) + ")"
                                           : std::string()));
    if(problems == 0)
      ++structured;
    if(problems < best_problems || (problems == 0 && m < best_misfit)) {
      const std::size_t attempts = best.attempts;
      best.chart_id = std::move(id);
      best.labels = std::move(labels);
      best.route = route;
      best.attempts = attempts;
      best_problems = problems;
      best_misfit = m;
    }
    return problems == 0 &&
           (m <= source_misfit + p.misfit_tolerance || structured >= std::max<std::size_t>(1, p.structured_attempts));
  };
  auto finish = [&]() -> Pairing_result {
    best.work = pairing.work();
    best.evaluations = pairing.evaluations();
    return std::move(best);
  };
  if(p.nearest && attempt(pairing.nearest(), "nearest"))
    return finish();
  if(p.nearest_with_normals && attempt(pairing.nearest_with_normals(), "nearest with normals"))
    return finish();
  for(double w : p.smoothness)
    if(w > 0 && attempt(pairing.graph_cut(w), "graph cut w=" + std::to_string(w)))
      return finish();
  return finish();
}

} // namespace pair_polycube
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_PAIRING_H
