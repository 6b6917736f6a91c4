// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Machinery of Cross_map.h: the chart correspondence of two given labelings (no pairing). The
// chart structures are matched as planar maps: a seed pair of charts and a rotation of their
// neighbour cycles fix the neighbours, whose cycles fix theirs, and so on; every seed is tried and
// the complete matches that compare() accepts are ranked by the distance of the chart centroids
// (each mesh's bounding box mapped onto the unit cube), so a symmetric structure takes the match
// that the geometry of the aligned meshes suggests.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_GIVEN_LABELINGS_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_GIVEN_LABELINGS_H

#include <CGAL/Polycube_cross_param/internal/Pair_polycube/pairing.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <deque>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {
namespace pair_polycube {

// Area-weighted centroid of every chart, in the coordinates where the mesh's bounding box is the unit cube.
inline std::vector<std::array<double, 3>> normalized_chart_centroids(const il::Face_graph& g, const il::Chart_structure& s)
{
  std::array<double, 3> lo{{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::infinity()}};
  std::array<double, 3> hi{{-lo[0], -lo[1], -lo[2]}};
  for(const auto& p : g.points)
    for(std::size_t a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  std::vector<std::array<double, 3>> c(s.charts.size(), std::array<double, 3>{{0, 0, 0}});
  for(std::size_t k = 0; k < s.charts.size(); ++k) {
    double w = 0;
    for(std::size_t f : s.charts[k].faces) {
      const double a = std::max(g.areas[f], 1e-300);
      for(std::size_t i = 0; i < 3; ++i)
        for(std::size_t d = 0; d < 3; ++d)
          c[k][d] += a * g.points[g.vertices[f][i]][d] / 3;
      w += a;
    }
    for(std::size_t d = 0; d < 3; ++d) {
      const double ext = hi[d] - lo[d];
      c[k][d] = w > 0 && ext > 0 ? (c[k][d] / w - lo[d]) / ext : 0.5;
    }
  }
  return c;
}

struct Chart_match
{
  std::vector<std::size_t> target_chart_id; // for every target face, its source chart (empty when no match)
  std::string message;                      // why no match was found
  std::size_t candidates = 0;               // complete matches that compare() accepted
};

// Propagates a match from the seed (target chart t0 <-> source chart s0, target cycle entry i <->
// source cycle entry i + rotation). Returns the target -> source chart map (none where unmatched;
// empty on a contradiction).
inline std::vector<std::size_t> propagate_match(const il::Chart_structure& ss, const il::Chart_structure& st,
                                                const std::vector<std::vector<std::size_t>>& cs,
                                                const std::vector<std::vector<std::size_t>>& ct, std::size_t s0,
                                                std::size_t t0, std::size_t rotation)
{
  std::vector<std::size_t> t2s(st.charts.size(), none), s2t(ss.charts.size(), none);
  auto assign = [&](std::size_t t, std::size_t s) {
    if(t >= t2s.size() || s >= s2t.size())
      return false;
    if(t2s[t] == none && s2t[s] == none) {
      if(st.charts[t].label != ss.charts[s].label)
        return false;
      t2s[t] = s;
      s2t[s] = t;
      return true;
    }
    return t2s[t] == s && s2t[s] == t;
  };
  if(!assign(t0, s0))
    return {};
  std::deque<std::pair<std::size_t, std::size_t>> queue;
  bool seed = true;
  queue.emplace_back(t0, s0);
  while(!queue.empty()) {
    const std::size_t t = queue.front().first, s = queue.front().second;
    queue.pop_front();
    const std::vector<std::size_t>& a = ct[t];
    const std::vector<std::size_t>& b = cs[s];
    if(a.size() != b.size())
      return {};
    const std::size_t m = a.size();
    if(m == 0)
      continue;
    // The rotation: the seed's, or the first one consistent with what is matched already.
    std::size_t rot = none;
    for(std::size_t r = (seed ? rotation : 0); r < (seed ? rotation + 1 : m) && rot == none; ++r) {
      bool ok = true;
      for(std::size_t i = 0; i < m && ok; ++i) {
        const std::size_t x = a[i], y = b[(i + r) % m];
        if(x >= t2s.size() || y >= s2t.size() || st.charts[x].label != ss.charts[y].label)
          ok = false;
        else if(t2s[x] != none || s2t[y] != none)
          ok = t2s[x] == y && s2t[y] == x;
      }
      if(ok)
        rot = r;
    }
    seed = false;
    if(rot == none)
      return {};
    for(std::size_t i = 0; i < m; ++i) {
      const std::size_t x = a[i], y = b[(i + rot) % m];
      const bool fresh = t2s[x] == none;
      if(!assign(x, y))
        return {};
      if(fresh)
        queue.emplace_back(x, y);
    }
  }
  return t2s;
}

// The chart correspondence of two labelings with one structure (see the file comment).
inline Chart_match match_given_charts(const il::Face_graph& gs, const il::Chart_structure& ss, const il::Face_graph& gt,
                                      const il::Chart_structure& st)
{
  Chart_match r;
  const std::size_t ns = ss.charts.size(), nt = st.charts.size();
  if(ns != nt || ns == 0) {
    r.message = std::to_string(ns) + " source charts and " + std::to_string(nt) + " target charts";
    return r;
  }
  std::vector<std::vector<std::size_t>> cs(ns), ct(nt);
  for(std::size_t k = 0; k < ns; ++k)
    cs[k] = neighbour_cycle(ss.charts[k], nullptr);
  for(std::size_t k = 0; k < nt; ++k)
    ct[k] = neighbour_cycle(st.charts[k], nullptr);
  const auto ps = normalized_chart_centroids(gs, ss), pt = normalized_chart_centroids(gt, st);
  // The seed on the source: the largest chart (ties: the lowest index).
  std::size_t s0 = 0;
  for(std::size_t k = 1; k < ns; ++k)
    if(ss.charts[k].faces.size() > ss.charts[s0].faces.size())
      s0 = k;
  double best = std::numeric_limits<double>::infinity();
  std::string first_failure;
  for(std::size_t t0 = 0; t0 < nt; ++t0) {
    if(st.charts[t0].label != ss.charts[s0].label || ct[t0].size() != cs[s0].size())
      continue;
    for(std::size_t rot = 0; rot < std::max<std::size_t>(1, cs[s0].size()); ++rot) {
      const std::vector<std::size_t> t2s = propagate_match(ss, st, cs, ct, s0, t0, rot);
      if(t2s.empty() || std::find(t2s.begin(), t2s.end(), none) != t2s.end())
        continue;
      std::vector<std::size_t> ids(st.chart_of_face.size(), none);
      for(std::size_t f = 0; f < ids.size(); ++f)
        ids[f] = t2s[st.chart_of_face[f]];
      const Comparison c = compare(ss, st, ids);
      if(!c.same) {
        if(first_failure.empty())
          first_failure = c.message;
        continue;
      }
      ++r.candidates;
      double cost = 0;
      for(std::size_t k = 0; k < nt; ++k)
        for(std::size_t d = 0; d < 3; ++d)
          cost += (pt[k][d] - ps[t2s[k]][d]) * (pt[k][d] - ps[t2s[k]][d]);
      if(cost < best) {
        best = cost;
        r.target_chart_id = std::move(ids);
      }
    }
  }
  if(r.target_chart_id.empty())
    r.message = first_failure.empty() ? "no chart correspondence keeps the neighbours around every chart"
                                      : "closest correspondence: " + first_failure;
  return r;
}

} // namespace pair_polycube
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_GIVEN_LABELINGS_H
