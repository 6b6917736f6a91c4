// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Machinery of Polycube_map.h: from a valid six-direction labeling, the polycube it defines (charts,
// corners, arcs, one plane coordinate per chart), the cut of every chart into rectangles along mesh
// paths, the refinement that Floater's injectivity theorem needs, and the mean-value embedding of
// every rectangle. Works on a flat indexed copy of the mesh that it refines by edge splits.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_POLYCUBE_MAP_MAP_BUILDER_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_POLYCUBE_MAP_MAP_BUILDER_H

#include <CGAL/Polycube_cross_param/Polycube.h>
#include <CGAL/Polycube_cross_param/Polycube_map_certificate.h>
#include <CGAL/Polycube_cross_param/Polycube_map_error.h>
#include <CGAL/Polycube_cross_param/internal/Polycube_map/Map_optimizer.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <queue>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {
namespace polycube_map {

constexpr std::size_t npos = (std::numeric_limits<std::size_t>::max)();
using P3 = std::array<double, 3>;
using P2 = std::array<double, 2>;

inline P3 sub(const P3& a, const P3& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
inline double dot(const P3& a, const P3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline P3 cross(const P3& a, const P3& b)
{
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
inline double norm(const P3& a) { return std::sqrt(dot(a, a)); }
inline double dist(const P3& a, const P3& b) { return norm(sub(a, b)); }

// A triangle mesh by indices, refinable by edge splits, with the original face of every face and
// the location of every vertex on the original mesh.
struct Work_mesh
{
  std::vector<P3> points;
  std::vector<std::array<std::size_t, 3>> faces;
  std::vector<std::size_t> face_chart;
  std::vector<std::size_t> face_parent;
  std::vector<std::size_t> vertex_original;                       // npos for an inserted vertex
  std::vector<std::pair<std::size_t, P3>> vertex_location;       // original face, barycentric coordinates
  std::vector<std::array<P3, 3>> original_face_points;
  std::unordered_map<std::uint64_t, std::size_t> halfedge_face;   // directed edge -> face

  std::size_t face_of(std::size_t a, std::size_t b) const
  {
    auto it = halfedge_face.find(edge_key(a, b));
    return it == halfedge_face.end() ? npos : it->second;
  }
  std::size_t third(std::size_t f, std::size_t a, std::size_t b) const
  {
    for(std::size_t v : faces[f])
      if(v != a && v != b)
        return v;
    return npos;
  }
  void link(std::size_t f)
  {
    for(int k = 0; k < 3; ++k)
      halfedge_face[edge_key(faces[f][k], faces[f][(k + 1) % 3])] = f;
  }
  void unlink(std::size_t f)
  {
    for(int k = 0; k < 3; ++k)
      halfedge_face.erase(edge_key(faces[f][k], faces[f][(k + 1) % 3]));
  }
  // Barycentric coordinates of a point of an original face.
  P3 barycentric(std::size_t of, const P3& p) const
  {
    const auto& t = original_face_points[of];
    const P3 n = cross(sub(t[1], t[0]), sub(t[2], t[0]));
    const double nn = dot(n, n);
    if(!(nn > 0))
      return {{1.0 / 3, 1.0 / 3, 1.0 / 3}};
    P3 b{{dot(cross(sub(t[1], p), sub(t[2], p)), n) / nn, dot(cross(sub(t[2], p), sub(t[0], p)), n) / nn, 0}};
    b[2] = 1 - b[0] - b[1];
    double s = 0;
    for(double& x : b) {
      x = (std::max)(0.0, x);
      s += x;
    }
    for(double& x : b)
      x /= s;
    return b;
  }
  // Splits the edge a-b at its midpoint (both of its faces into two); returns the new vertex.
  std::size_t split(std::size_t a, std::size_t b)
  {
    const std::size_t f1 = face_of(a, b), f2 = face_of(b, a);
    const std::size_t c = third(f1, a, b), d = third(f2, a, b);
    const std::size_t m = points.size();
    P3 p;
    for(int i = 0; i < 3; ++i)
      p[std::size_t(i)] = 0.5 * (points[a][std::size_t(i)] + points[b][std::size_t(i)]);
    points.push_back(p);
    vertex_original.push_back(npos);
    vertex_location.emplace_back(face_parent[f1], barycentric(face_parent[f1], p));
    unlink(f1);
    unlink(f2);
    faces[f1] = {{a, m, c}};
    faces[f2] = {{b, m, d}};
    const std::size_t f3 = faces.size();
    faces.push_back({{m, b, c}});
    faces.push_back({{m, a, d}});
    for(std::size_t f : {f1, f3}) {
      (void)f;
      face_chart.push_back(0);
      face_parent.push_back(0);
    }
    face_chart[f3] = face_chart[f1];
    face_parent[f3] = face_parent[f1];
    face_chart[f3 + 1] = face_chart[f2];
    face_parent[f3 + 1] = face_parent[f2];
    link(f1);
    link(f2);
    link(f3);
    link(f3 + 1);
    return m;
  }
};

// Boundary smoothing of a labeling: in each pass, every face with at least two neighbours of one
// other label takes that label (decided on the labels of the previous pass).
inline std::vector<int> smooth_labels(const std::vector<std::array<std::size_t, 3>>& faces, std::vector<int> labels,
                                      int passes)
{
  std::unordered_map<std::uint64_t, std::size_t> he;
  he.reserve(faces.size() * 3);
  for(std::size_t f = 0; f < faces.size(); ++f)
    for(int k = 0; k < 3; ++k)
      he[edge_key(faces[f][std::size_t(k)], faces[f][std::size_t((k + 1) % 3)])] = f;
  for(int pass = 0; pass < passes; ++pass) {
    std::vector<int> next = labels;
    bool changed = false;
    for(std::size_t f = 0; f < faces.size(); ++f) {
      int nl[3];
      for(int k = 0; k < 3; ++k) {
        auto it = he.find(edge_key(faces[f][std::size_t((k + 1) % 3)], faces[f][std::size_t(k)]));
        nl[k] = it == he.end() ? labels[f] : labels[it->second];
      }
      for(int k = 0; k < 3; ++k)
        if(nl[k] != labels[f] && (nl[k] == nl[(k + 1) % 3] || nl[k] == nl[(k + 2) % 3])) {
          next[f] = nl[k];
          changed = true;
          break;
        }
    }
    labels.swap(next);
    if(!changed)
      break;
  }
  return labels;
}

// A chain of mesh vertices mapped onto a straight segment: a polycube edge (arc) or a cut. Pinned
// vertices have exact positions; the others are placed by arc length between pins.
struct Chain
{
  std::vector<std::size_t> vertices;
  std::map<std::size_t, P3> pins; // index in `vertices` -> position
  int axis = 0;                   // the coordinate that varies along the chain
};

// Arc of a chart boundary between two corners.
struct Chart_arc
{
  std::size_t chain;     // index into chains
  bool reversed;         // the chain runs against this chart's boundary direction
  std::size_t neighbor;  // the other chart
  std::size_t first, last;
};

struct Builder_output
{
  std::vector<Polycube_chart_plane> charts;
  std::vector<double> group_coordinate;
  std::vector<std::size_t> chart_group;
  std::size_t corners = 0, arcs = 0, cuts = 0, split_edges = 0, pieces = 0;
  std::size_t repaired_charts = 0;   // charts whose embedding had a non-positive triangle
  std::size_t unrepaired_charts = 0; // those of them still not positive after the untangling
  long euler = 0;
  std::optional<Polycube> polycube;
  std::string polycube_problem;
};

class Builder
{
public:
  Work_mesh m;
  Builder_output out;
  std::vector<P3> image;          // image of every vertex in space
  std::vector<bool> placed;
  std::vector<std::size_t> vertex_chart; // one chart containing the vertex
  // The labeling's polycube edges (first corner, last corner, axis, direction, free, the two
  // charts): the direction the labeling check chose for each edge (so that every chart turns by
  // four quarter turns), used where the mesh leaves it open.
  std::vector<std::tuple<std::size_t, std::size_t, int, int, bool, std::size_t, std::size_t>> labeling_edges;
  // Imposed plane coordinates, one per input face (empty: the mesh's own coordinates). Read by
  // build_polycube(): every chart takes the value carried by the largest area of its faces.
  std::vector<double> imposed_face_coordinates;
  // The energies of the relaxation: of every chart on its own, and of the whole map.
  Map_energy chart_energy, energy;
  // The relative energy gains below which the relaxation of a chart and of the whole map stop.
  double chart_tolerance = 1e-4, tolerance = 1e-4;
  // Passes of the stretch reweighting of every piece's mean-value embedding (reweight_by_stretch()).
  int stretch_passes = 0;

  Builder(std::vector<P3> points, std::vector<std::array<std::size_t, 3>> faces, std::vector<std::size_t> chart_of_face,
          std::vector<int> chart_labels)
      : labels_(std::move(chart_labels))
  {
    m.points = std::move(points);
    m.faces = std::move(faces);
    m.face_chart = std::move(chart_of_face);
    const std::size_t nf = m.faces.size(), nv = m.points.size();
    m.face_parent.resize(nf);
    std::iota(m.face_parent.begin(), m.face_parent.end(), std::size_t(0));
    m.vertex_original.resize(nv);
    std::iota(m.vertex_original.begin(), m.vertex_original.end(), std::size_t(0));
    m.vertex_location.assign(nv, {npos, P3{{0, 0, 0}}});
    m.original_face_points.resize(nf);
    for(std::size_t f = 0; f < nf; ++f)
      for(int k = 0; k < 3; ++k) {
        const std::size_t v = m.faces[f][std::size_t(k)];
        m.original_face_points[f][std::size_t(k)] = m.points[v];
        if(m.vertex_location[v].first == npos) {
          P3 b{{0, 0, 0}};
          b[std::size_t(k)] = 1;
          m.vertex_location[v] = {f, b};
        }
      }
    m.halfedge_face.reserve(3 * nf * 2);
    for(std::size_t f = 0; f < nf; ++f)
      for(int k = 0; k < 3; ++k) {
        const std::uint64_t key = edge_key(m.faces[f][std::size_t(k)], m.faces[f][std::size_t((k + 1) % 3)]);
        if(!m.halfedge_face.emplace(key, f).second)
          throw Polycube_map_error(Polycube_map_error_code::not_closed_manifold,
                                   "directed edge " + std::to_string(m.faces[f][std::size_t(k)]) + "-" +
                                       std::to_string(m.faces[f][std::size_t((k + 1) % 3)]) +
                                       " is used by two faces (face " + std::to_string(f) + ")");
      }
    for(std::size_t f = 0; f < nf; ++f)
      for(int k = 0; k < 3; ++k)
        if(m.face_of(m.faces[f][std::size_t((k + 1) % 3)], m.faces[f][std::size_t(k)]) == npos)
          throw Polycube_map_error(Polycube_map_error_code::not_closed_manifold,
                                   "edge " + std::to_string(m.faces[f][std::size_t(k)]) + "-" +
                                       std::to_string(m.faces[f][std::size_t((k + 1) % 3)]) + " of face " +
                                       std::to_string(f) + " has no opposite face");
    P3 lo = m.points.empty() ? P3{{0, 0, 0}} : m.points[0], hi = lo;
    for(const P3& p : m.points)
      for(std::size_t a = 0; a < 3; ++a) {
        lo[a] = (std::min)(lo[a], p[a]);
        hi[a] = (std::max)(hi[a], p[a]);
      }
    diagonal_ = dist(lo, hi);
  }

  // Step 0 (optional): midpoint subdivision, every face into four (the new vertices at the
  // midpoints of the edges, located on the input faces; the children keep their parent's chart),
  // repeated until the mesh has at least `minimum_faces` faces.
  void subdivide(std::size_t minimum_faces)
  {
    while(!m.faces.empty() && m.faces.size() < minimum_faces) {
      std::unordered_map<std::uint64_t, std::size_t> midpoint;
      midpoint.reserve(m.faces.size() * 2);
      const std::size_t nf = m.faces.size();
      std::vector<std::array<std::size_t, 3>> faces;
      std::vector<std::size_t> chart, parent;
      faces.reserve(4 * nf);
      chart.reserve(4 * nf);
      parent.reserve(4 * nf);
      for(std::size_t f = 0; f < nf; ++f) {
        const auto t = m.faces[f];
        std::array<std::size_t, 3> mid;
        for(int k = 0; k < 3; ++k) {
          const std::size_t a = t[std::size_t(k)], b = t[std::size_t((k + 1) % 3)];
          const std::uint64_t key = edge_key((std::min)(a, b), (std::max)(a, b));
          auto it = midpoint.find(key);
          if(it == midpoint.end()) {
            P3 p;
            for(std::size_t i = 0; i < 3; ++i)
              p[i] = 0.5 * (m.points[a][i] + m.points[b][i]);
            it = midpoint.emplace(key, m.points.size()).first;
            m.points.push_back(p);
            m.vertex_original.push_back(npos);
            m.vertex_location.emplace_back(m.face_parent[f], m.barycentric(m.face_parent[f], p));
          }
          mid[std::size_t(k)] = it->second;
        }
        faces.push_back({{t[0], mid[0], mid[2]}});
        faces.push_back({{mid[0], t[1], mid[1]}});
        faces.push_back({{mid[2], mid[1], t[2]}});
        faces.push_back({{mid[0], mid[1], mid[2]}});
        for(int k = 0; k < 4; ++k) {
          chart.push_back(m.face_chart[f]);
          parent.push_back(m.face_parent[f]);
        }
      }
      m.faces = std::move(faces);
      m.face_chart = std::move(chart);
      m.face_parent = std::move(parent);
      m.halfedge_face.clear();
      m.halfedge_face.reserve(3 * m.faces.size() * 2);
      for(std::size_t f = 0; f < m.faces.size(); ++f)
        m.link(f);
    }
  }

  // Step 1: charts, corners, arcs, plane coordinates, polygons, voxel form.
  void build_polycube(double minimum_gap_ratio, double snap_ratio, bool require_embedded)
  {
    const std::size_t nc = labels_.size();
    out.charts.resize(nc);
    for(std::size_t c = 0; c < nc; ++c) {
      out.charts[c].axis = labels_[c] / 2;
      out.charts[c].sign = (labels_[c] % 2 == 0) ? 1 : -1;
    }
    const std::size_t nv = m.points.size();
    // Charts around every vertex.
    vertex_charts_.assign(nv, {});
    for(std::size_t f = 0; f < m.faces.size(); ++f)
      for(std::size_t v : m.faces[f]) {
        auto& vc = vertex_charts_[v];
        if(std::find(vc.begin(), vc.end(), m.face_chart[f]) == vc.end())
          vc.push_back(m.face_chart[f]);
      }
    is_corner_.assign(nv, false);
    for(std::size_t v = 0; v < nv; ++v)
      if(vertex_charts_[v].size() >= 3) {
        is_corner_[v] = true;
        ++out.corners;
      }
    // Boundary loop of every chart, split into arcs at corners.
    std::vector<std::map<std::size_t, std::size_t>> next(nc);
    for(std::size_t f = 0; f < m.faces.size(); ++f)
      for(int k = 0; k < 3; ++k) {
        const std::size_t a = m.faces[f][std::size_t(k)], b = m.faces[f][std::size_t((k + 1) % 3)];
        const std::size_t g = m.face_of(b, a);
        const std::size_t c = m.face_chart[f];
        if(m.face_chart[g] != c && !next[c].emplace(a, b).second)
          throw Polycube_map_error(Polycube_map_error_code::unrealizable_polycube,
                                   "the boundary of chart " + std::to_string(c) + " touches itself at vertex " +
                                       std::to_string(a));
      }
    chart_arcs_.assign(nc, {});
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> chain_of_first_edge;
    for(std::size_t c = 0; c < nc; ++c) {
      if(next[c].empty())
        throw Polycube_map_error(Polycube_map_error_code::unrealizable_polycube,
                                 "chart " + std::to_string(c) + " has no boundary");
      std::size_t start = npos;
      for(const auto& e : next[c])
        if(is_corner_[e.first]) {
          start = e.first;
          break;
        }
      if(start == npos)
        throw Polycube_map_error(Polycube_map_error_code::unrealizable_polycube,
                                 "chart " + std::to_string(c) + " has no corner on its boundary");
      std::vector<std::size_t> loop;
      std::size_t v = start;
      do {
        loop.push_back(v);
        v = next[c].at(v);
      } while(v != start && loop.size() <= next[c].size());
      if(loop.size() != next[c].size())
        throw Polycube_map_error(Polycube_map_error_code::unrealizable_polycube,
                                 "chart " + std::to_string(c) + " has more than one boundary loop");
      loop.push_back(start);
      std::vector<std::size_t> run{start};
      for(std::size_t i = 1; i < loop.size(); ++i) {
        run.push_back(loop[i]);
        if(!is_corner_[loop[i]])
          continue;
        const std::size_t f = m.face_of(run[1], run[0]);
        const std::size_t nb = m.face_chart[f];
        Chart_arc arc{npos, false, nb, run.front(), run.back()};
        auto it = chain_of_first_edge.find({run[run.size() - 1], run[run.size() - 2]});
        if(it != chain_of_first_edge.end()) {
          arc.chain = it->second;
          arc.reversed = true;
        } else {
          Chain ch;
          ch.vertices = run;
          const int ax = 3 - out.charts[c].axis - out.charts[nb].axis;
          if(out.charts[c].axis == out.charts[nb].axis)
            throw Polycube_map_error(Polycube_map_error_code::invalid_labeling,
                                     "charts " + std::to_string(c) + " and " + std::to_string(nb) +
                                         " of the same axis are adjacent");
          ch.axis = ax;
          arc.chain = chains_.size();
          chains_.push_back(ch);
          chain_charts_.push_back({{c, nb}});
          chain_of_first_edge[{run[0], run[1]}] = arc.chain;
        }
        chart_arcs_[c].push_back(arc);
        run.assign(1, loop[i]);
      }
    }
    out.arcs = chains_.size();
    out.euler = long(out.corners) - long(out.arcs) + long(nc);

    // Plane coordinate groups: charts of one axis meeting at a corner share their plane.
    std::vector<std::size_t> parent(nc);
    std::iota(parent.begin(), parent.end(), std::size_t(0));
    std::function<std::size_t(std::size_t)> find = [&](std::size_t x) {
      return parent[x] == x ? x : parent[x] = find(parent[x]);
    };
    for(std::size_t v = 0; v < nv; ++v)
      if(is_corner_[v])
        for(std::size_t a : vertex_charts_[v])
          for(std::size_t b : vertex_charts_[v])
            if(a < b && out.charts[a].axis == out.charts[b].axis)
              parent[find(a)] = find(b);
    std::map<std::size_t, std::size_t> group_id;
    out.chart_group.resize(nc);
    for(std::size_t c = 0; c < nc; ++c) {
      auto it = group_id.emplace(find(c), group_id.size()).first;
      out.chart_group[c] = it->second;
    }
    const std::size_t ng = group_id.size();
    std::vector<int> group_axis(ng);
    std::vector<double> sum(ng, 0), weight(ng, 0);
    for(std::size_t c = 0; c < nc; ++c)
      group_axis[out.chart_group[c]] = out.charts[c].axis;
    for(std::size_t f = 0; f < m.faces.size(); ++f) {
      const std::size_t c = m.face_chart[f], g = out.chart_group[c];
      const auto& t = m.faces[f];
      const double area = 0.5 * norm(cross(sub(m.points[t[1]], m.points[t[0]]), sub(m.points[t[2]], m.points[t[0]])));
      const std::size_t a = std::size_t(out.charts[c].axis);
      const double w = area + 1e-300;
      sum[g] += w * (m.points[t[0]][a] + m.points[t[1]][a] + m.points[t[2]][a]) / 3;
      weight[g] += w;
    }
    std::vector<double>& X = out.group_coordinate;
    X.resize(ng);
    for(std::size_t g = 0; g < ng; ++g)
      X[g] = sum[g] / weight[g];
    // Planes of one axis closer than the snap tolerance get one coordinate (fewer grid lines).
    for(int a = 0; a < 3; ++a) {
      std::vector<std::size_t> order;
      for(std::size_t g = 0; g < ng; ++g)
        if(group_axis[g] == a)
          order.push_back(g);
      std::sort(order.begin(), order.end(), [&](std::size_t p, std::size_t q) { return X[p] < X[q]; });
      for(std::size_t i = 0; i < order.size();) {
        std::size_t j = i + 1;
        while(j < order.size() && X[order[j]] - X[order[j - 1]] <= snap_ratio * diagonal_)
          ++j;
        double s = 0, w = 0;
        for(std::size_t k = i; k < j; ++k) {
          s += weight[order[k]] * X[order[k]];
          w += weight[order[k]];
        }
        for(std::size_t k = i; k < j; ++k)
          X[order[k]] = s / w;
        i = j;
      }
    }
    if(!imposed_face_coordinates.empty()) {
      impose_coordinates(group_axis, require_embedded);
      return;
    }
    // Order constraints: every arc runs, from its first to its last corner, in the direction of the
    // mesh's displacement along its axis, with a minimum length.
    std::vector<Constraint> cons;
    std::size_t unmatched = 0;
    for(std::size_t k = 0; k < chains_.size(); ++k) {
      const Chain& ch = chains_[k];
      const std::size_t p = ch.vertices.front(), q = ch.vertices.back();
      const std::size_t ca = chain_charts_[k][0], cb = chain_charts_[k][1];
      const auto [gp, gq] = chain_end_groups(ch);
      const double d = m.points[q][std::size_t(ch.axis)] - m.points[p][std::size_t(ch.axis)];
      int dir = 0;
      bool open = false;
      // The labeling's edge between the same two charts and the same two corners (two charts can
      // meet along several arcs with the same ends).
      bool matched = false;
      for(const auto& e : labeling_edges)
        if(std::get<2>(e) == ch.axis && ((std::get<0>(e) == p && std::get<1>(e) == q) ||
                                         (std::get<0>(e) == q && std::get<1>(e) == p)) &&
           ((std::get<5>(e) == ca && std::get<6>(e) == cb) || (std::get<5>(e) == cb && std::get<6>(e) == ca))) {
          matched = true;
          dir = std::get<0>(e) == p ? std::get<3>(e) : -std::get<3>(e);
          open = std::get<4>(e);
        }
      if(gp == gq || (d == 0 && dir == 0))
        throw Polycube_map_error(Polycube_map_error_code::unrealizable_polycube,
                                 "the polycube edge from vertex " + std::to_string(p) + " to vertex " +
                                     std::to_string(q) + " has no length along its axis");
      // An edge whose direction the mesh leaves open takes the labeling's choice with no weight
      // (the cycle breaking then only reverses edges the mesh decides).
      const double w = open ? 0.0 : std::abs(d);
      const int sg = dir != 0 ? dir : (d > 0 ? 1 : -1);
      unmatched += !matched;
      cons.push_back(sg > 0 ? Constraint{gp, gq, w, true} : Constraint{gq, gp, w, true});
    }
    if(std::getenv("PCP_MAP_DEBUG"))
      std::cerr << chains_.size() << " arcs, " << unmatched << " without an edge of the labeling\n";
    const double gap = minimum_gap_ratio * diagonal_;
    const std::vector<double> X0 = X;
    image.assign(nv, P3{{0, 0, 0}});
    placed.assign(nv, false);
    std::set<std::pair<std::size_t, std::size_t>> added;
    std::set<std::size_t> turn_reversed; // arcs reversed for the turning of a chart
    std::string conflict;                // the first cycle whose breaking broke a chart
    std::size_t reversals = 0;
    // Backtracking over the separations of chart sides: the first attempt takes, at every
    // separation, the order with the largest margin on the mesh; when an attempt fails, the last
    // separation that has another order left takes its next one (by margin) and the later ones
    // start again from their best, depth first, up to `max_attempts` attempts.
    const std::vector<Constraint> cons0 = cons;
    const std::size_t max_attempts = 64;
    std::vector<std::size_t> choice;     // rank of the order taken at every separation
    std::string first_failure;
    std::size_t attempts = 0;
    for(;;) {
      ++attempts;
      cons = cons0;
      added.clear();
      turn_reversed.clear();
      conflict.clear();
      reversals = 0;
      std::vector<std::size_t> orders_at; // the orders there were at every separation of this attempt
      try {
    for(int round = 0;; ++round) {
      // A cycle of constraints cannot be satisfied: reverse the arc of the cycle with the
      // smallest displacement on the mesh (an edge the labeling got backwards), and check the
      // polygons afterwards as always.
      for(int guard = 0; guard < 1000; ++guard) {
        std::vector<std::vector<std::size_t>> out_edges(ng);
        for(std::size_t k = 0; k < cons.size(); ++k)
          out_edges[cons[k].lo].push_back(k);
        std::vector<int> state(ng, 0);
        std::vector<std::size_t> via(ng, npos), cycle;
        std::function<bool(std::size_t)> dfs = [&](std::size_t g) {
          state[g] = 1;
          for(std::size_t k : out_edges[g]) {
            const std::size_t h = cons[k].hi;
            if(state[h] == 1) {
              cycle.push_back(k);
              for(std::size_t x = g; x != h; x = cons[via[x]].lo)
                cycle.push_back(via[x]);
              return true;
            }
            if(state[h] == 0) {
              via[h] = k;
              if(dfs(h))
                return true;
            }
          }
          state[g] = 2;
          return false;
        };
        bool found = false;
        for(std::size_t g = 0; g < ng && !found; ++g)
          if(state[g] == 0)
            found = dfs(g);
        if(!found)
          break;
        // The arc to reverse: first the one whose reversal keeps its two charts' total turns
        // closest to +360 degrees (reversing a side whose two turns are opposite changes nothing;
        // the others break the chart), then the one of the smallest displacement on the mesh.
        std::vector<int> turns(nc, 0);
        for(std::size_t c = 0; c < nc; ++c)
          for(std::size_t i = 0; i < chart_arcs_[c].size(); ++i)
            turns[c] += order_turn(c, i, cons);
        std::size_t weakest = npos;
        std::array<double, 2> weakest_key{{0, 0}};
        for(std::size_t k : cycle) {
          if(!cons[k].arc || cons[k].reversed)
            continue;
          int damage = 0;
          for(std::size_t c : chain_charts_[k])
            for(std::size_t i = 0, n = chart_arcs_[c].size(); i < n; ++i)
              if(chart_arcs_[c][i].chain == k) {
                const int dc = -2 * (order_turn(c, i, cons) + order_turn(c, (i + 1) % n, cons));
                damage += std::abs(4 - turns[c] - dc) - std::abs(4 - turns[c]);
              }
          const std::array<double, 2> key{{double(damage), cons[k].weight}};
          if(weakest == npos || key < weakest_key) {
            weakest = k;
            weakest_key = key;
          }
        }
        if((weakest == npos || weakest_key[0] > 0) && conflict.empty()) {
          // Remembered for the failure message: every way out of this cycle breaks a chart.
          conflict = "; first conflict: the arcs";
          int axis = -1;
          std::size_t separations = 0;
          for(std::size_t k : cycle) {
            if(!cons[k].arc) {
              ++separations;
              continue;
            }
            axis = chains_[k].axis;
            conflict += " " + std::to_string(k) + " (charts " + std::to_string(chain_charts_[k][0]) + "/" +
                        std::to_string(chain_charts_[k][1]) + ")";
          }
          if(separations > 0)
            conflict += " and " + std::to_string(separations) + " separation(s) of the sides of a chart";
          conflict += " of axis " + std::to_string(axis) +
                      " order the planes in a cycle, and reversing any of the arcs makes one of its charts turn by"
                      " another angle than 360 degrees";
          conflict += separations > 0 ? " (with the separations of this attempt)" : " (the labeling has no polycube)";
        }
        if(weakest == npos)
          throw Polycube_map_error(Polycube_map_error_code::unrealizable_polycube,
                                   "the order constraints of the plane coordinates have a cycle of " +
                                       std::to_string(cycle.size()) + " that no edge reversal breaks" + conflict);
        if(std::getenv("PCP_MAP_DEBUG"))
          std::cerr << "cycle of " << cycle.size() << " order constraints: reversing arc " << weakest
                    << " (turning damage " << weakest_key[0] << ", mesh displacement " << cons[weakest].weight << ")\n";
        std::swap(cons[weakest].lo, cons[weakest].hi);
        cons[weakest].reversed = true;
        ++reversals;
      }
      X = X0;
      bool ok = false;
      for(int it = 0; it < 10000 && !ok; ++it) {
        ok = true;
        for(const Constraint& k : cons)
          if(X[k.hi] - X[k.lo] < gap) {
            ok = false;
            const double mid = 0.5 * (X[k.hi] + X[k.lo]);
            X[k.lo] = mid - 0.5000001 * gap;
            X[k.hi] = mid + 0.5000001 * gap;
          }
      }
      if(!ok)
        throw Polycube_map_error(Polycube_map_error_code::unrealizable_polycube,
                                 "the order constraints of the plane coordinates have a cycle (" +
                                     std::to_string(cons.size()) + " constraints, " + std::to_string(added.size()) +
                                     " of them separating chart sides)");
      for(std::size_t c = 0; c < nc; ++c)
        out.charts[c].coordinate = X[out.chart_group[c]];
      // Corners in space and chart polygons.
      place_corners(X);
      // The turns of a rectilinear polygon depend only on the directions of its sides, so a chart
      // whose sides turn in total by another angle than +360 degrees is never a counterclockwise
      // simple polygon, whatever the coordinates: the arc directions are wrong, not the distances.
      // Reverse one of its arcs (the one whose reversal turns this chart by 360 degrees towards
      // +360 and its neighbour least away from +360, then of the smallest displacement on the
      // mesh) and start again.
      std::vector<int> turning(nc, 0);
      for(std::size_t c = 0; c < nc; ++c) {
        for(std::size_t i = 0, n = chart_arcs_[c].size(); i < n; ++i)
          turning[c] += polygon_turn(c, i);
      }
      std::size_t wrong = npos;
      for(std::size_t c = 0; c < nc && wrong == npos; ++c)
        if(turning[c] != 4)
          wrong = c;
      if(wrong != npos) {
        const std::size_t c = wrong, n = chart_arcs_[c].size();
        const int need = 4 - turning[c];
        std::size_t best = npos;
        std::array<double, 2> best_key{{0, 0}};
        for(std::size_t i = 0; i < n; ++i) {
          const std::size_t k = chart_arcs_[c][i].chain;
          if(turn_reversed.count(k))
            continue;
          const int dc = -2 * (polygon_turn(c, i) + polygon_turn(c, (i + 1) % n));
          if(dc == 0 || (dc > 0) != (need > 0))
            continue;
          const std::size_t nb = chart_arcs_[c][i].neighbor;
          std::size_t j = 0;
          const std::size_t m_nb = chart_arcs_[nb].size();
          while(j < m_nb && chart_arcs_[nb][j].chain != k)
            ++j;
          int dn = 0;
          if(j < m_nb)
            dn = -2 * (polygon_turn(nb, j) + polygon_turn(nb, (j + 1) % m_nb));
          // Distance of the neighbour from +360 degrees after the reversal, then the weight.
          const std::array<double, 2> key{{double(std::abs(4 - turning[nb] - dn)), cons[k].weight}};
          if(std::getenv("PCP_MAP_DEBUG"))
            std::cerr << "  side " << i << ": arc " << k << " neighbour " << nb << " (turns " << 90 * turning[nb]
                      << ") axis " << chains_[k].axis << " weight " << cons[k].weight << (cons[k].reversed ? " reversed" : "")
                      << " dc " << dc << " dn " << dn << "\n";
          if(best == npos || key < best_key) {
            best = k;
            best_key = key;
          }
        }
        if(best == npos || round > 200)
          throw Polycube_map_error(Polycube_map_error_code::unrealizable_polycube,
                                   "the sides of the polygon of chart " + std::to_string(c) + " turn by " +
                                       std::to_string(90 * turning[c]) +
                                       " degrees in total (not 360) and no arc reversal corrects it" + conflict);
        if(std::getenv("PCP_MAP_DEBUG"))
          std::cerr << "chart " << c << " turns " << 90 * turning[c] << " degrees: reversing arc " << best
                    << " (neighbour then " << best_key[0] << " quarter turns from 360, mesh displacement "
                    << best_key[1] << ")\n";
        turn_reversed.insert(best);
        std::swap(cons[best].lo, cons[best].hi);
        cons[best].reversed = true;
        ++reversals;
        continue;
      }
      std::optional<std::array<std::size_t, 3>> meet; // chart, side i, side j
      for(std::size_t c = 0; c < nc; ++c) {
        const auto sides = place_chart_polygon(c);
        if(sides && !meet)
          meet = std::array<std::size_t, 3>{{c, sides->first, sides->second}};
      }
      if(!meet)
        break;
      // Two sides of a chart meet: separate them along one frame axis, in the order the mesh
      // (the initial plane coordinates) shows with the largest margin.
      const std::size_t c = meet->at(0), n = chart_arcs_[c].size();
      const auto fa = chart_frame_axes(out.charts[c].axis, out.charts[c].sign);
      auto side_groups = [&](std::size_t i, int k) { // groups of the two ends' coordinate k
        return std::array<std::size_t, 2>{{corner_group(chart_arcs_[c][i].first, fa[std::size_t(k)]),
                                            corner_group(chart_arcs_[c][(i + 1) % n].first, fa[std::size_t(k)])}};
      };
      // The orders that separate them (side p entirely below side q along frame axis k: max over
      // p's ends < min over q's ends), by decreasing margin on the mesh.
      std::vector<std::pair<double, Constraint>> orders;
      for(int k = 0; k < 2; ++k)
        for(int order = 0; order < 2; ++order) {
          const std::size_t p = order == 0 ? meet->at(1) : meet->at(2), q = order == 0 ? meet->at(2) : meet->at(1);
          const auto gp = side_groups(p, k), gq = side_groups(q, k);
          const std::size_t hi_p = X0[gp[0]] >= X0[gp[1]] ? gp[0] : gp[1];
          const std::size_t lo_q = X0[gq[0]] <= X0[gq[1]] ? gq[0] : gq[1];
          if(hi_p != lo_q && !added.count({hi_p, lo_q}))
            orders.emplace_back(X0[lo_q] - X0[hi_p], Constraint{hi_p, lo_q});
        }
      std::stable_sort(orders.begin(), orders.end(),
                       [](const auto& a, const auto& b) { return a.first > b.first; });
      const std::size_t rank = orders_at.size() < choice.size() ? choice[orders_at.size()] : 0;
      if(orders.empty() || rank >= orders.size() || round > 200)
        throw Polycube_map_error(Polycube_map_error_code::unrealizable_polycube,
                                 "the polygon of chart " + std::to_string(c) + " is not simple (sides " +
                                     std::to_string(meet->at(1)) + " and " + std::to_string(meet->at(2)) +
                                     " meet) and no order constraint separates them" + conflict);
      orders_at.push_back(orders.size());
      Constraint best = orders[rank].second;
      added.insert({best.lo, best.hi});
      best.weight = orders[rank].first;
      cons.push_back(best);
      if(std::getenv("PCP_MAP_DEBUG"))
        std::cerr << "separation " << orders_at.size() << " (chart " << c << ", sides " << meet->at(1) << " and "
                  << meet->at(2) << "): order " << rank + 1 << " of " << orders.size() << ", g" << best.lo << " < g"
                  << best.hi << " (margin " << best.weight << ")\n";
    }
        break;
      } catch(const Polycube_map_error& e) {
        if(e.code() != Polycube_map_error_code::unrealizable_polycube)
          throw;
        const std::string prefix = polycube_map_error_message(e.code()) + ": ";
        std::string detail = e.what();
        if(detail.compare(0, prefix.size(), prefix) == 0)
          detail = detail.substr(prefix.size());
        if(first_failure.empty())
          first_failure = detail;
        if(std::getenv("PCP_MAP_DEBUG"))
          std::cerr << "attempt " << attempts << " with " << orders_at.size() << " separation(s) failed: " << detail << "\n";
        // The next order: the deepest separation with an order left.
        choice.resize(orders_at.size(), 0);
        std::size_t k = choice.size();
        while(k > 0 && choice[k - 1] + 1 >= orders_at[k - 1])
          --k;
        if(k == 0 || attempts >= max_attempts)
          throw Polycube_map_error(Polycube_map_error_code::unrealizable_polycube,
                                   first_failure + (attempts > 1 ? " (the first of " + std::to_string(attempts) +
                                                                       " attempts with other orders of the separations, all failed)"
                                                                 : ""));
        ++choice[k - 1];
        choice.resize(k);
      }
    }
    if(std::getenv("PCP_MAP_DEBUG") && attempts > 1)
      std::cerr << "plane coordinates realised at attempt " << attempts << " of the separation orders\n";
    if(std::getenv("PCP_MAP_DEBUG")) {
      std::cerr << "plane coordinates (" << reversals << " reversals, " << added.size() << " separations):";
      for(std::size_t g = 0; g < ng; ++g)
        std::cerr << " g" << g << "/" << group_axis[g] << ":" << X0[g] << "->" << X[g];
      std::cerr << "\n";
      for(const Constraint& k : cons)
        if(k.reversed)
          std::cerr << "  reversed arc g" << k.lo << "<g" << k.hi << " mesh displacement " << k.weight << "\n";
    }
    for(Chain& ch : chains_) {
      ch.pins[0] = image[ch.vertices.front()];
      ch.pins[ch.vertices.size() - 1] = image[ch.vertices.back()];
    }
    // The voxel form.
    to_voxels(require_embedded);
  }

  // Step 2: split chords, cut every chart into rectangles, place the chains.
  void cut_charts()
  {
    // Chords: interior edges of a chart joining two of its boundary vertices.
    std::vector<std::pair<std::size_t, std::size_t>> chords;
    for(std::size_t f = 0; f < m.faces.size(); ++f)
      for(int k = 0; k < 3; ++k) {
        const std::size_t a = m.faces[f][std::size_t(k)], b = m.faces[f][std::size_t((k + 1) % 3)];
        if(a < b && m.face_chart[m.face_of(b, a)] == m.face_chart[f] && vertex_charts_[a].size() > 1 &&
           vertex_charts_[b].size() > 1)
          chords.emplace_back(a, b);
      }
    for(const auto& e : chords)
      split_edge(e.first, e.second);
    // Vertex adjacency for the paths.
    neighbors_.assign(m.points.size(), {});
    for(const auto& t : m.faces)
      for(int k = 0; k < 3; ++k)
        neighbors_[t[std::size_t(k)]].push_back(t[std::size_t((k + 1) % 3)]);
    on_cut_.assign(m.points.size(), false);
    for(std::size_t c = 0; c < out.charts.size(); ++c)
      cut_chart(c);
    for(Chain& ch : chains_)
      place(ch);
  }

  // Step 3: pieces, Floater refinement, mean-value embedding of every piece.
  void embed_pieces()
  {
    // Cut edges separate pieces.
    std::set<std::uint64_t> cut_edges;
    for(std::size_t i = out.arcs; i < chains_.size(); ++i) {
      const auto& vs = chains_[i].vertices;
      for(std::size_t k = 0; k + 1 < vs.size(); ++k) {
        cut_edges.insert(edge_key(vs[k], vs[k + 1]));
        cut_edges.insert(edge_key(vs[k + 1], vs[k]));
      }
    }
    face_piece_.assign(m.faces.size(), npos);
    std::size_t np = 0;
    for(std::size_t f0 = 0; f0 < m.faces.size(); ++f0) {
      if(face_piece_[f0] != npos)
        continue;
      std::vector<std::size_t> stack{f0};
      face_piece_[f0] = np;
      while(!stack.empty()) {
        const std::size_t f = stack.back();
        stack.pop_back();
        for(int k = 0; k < 3; ++k) {
          const std::size_t a = m.faces[f][std::size_t(k)], b = m.faces[f][std::size_t((k + 1) % 3)];
          const std::size_t g = m.face_of(b, a);
          if(face_piece_[g] == npos && m.face_chart[g] == m.face_chart[f] && !cut_edges.count(edge_key(a, b))) {
            face_piece_[g] = np;
            stack.push_back(g);
          }
        }
      }
      ++np;
    }
    out.pieces = np;
    std::vector<std::vector<std::size_t>> piece_faces(np);
    for(std::size_t f = 0; f < m.faces.size(); ++f)
      piece_faces[face_piece_[f]].push_back(f);
    for(std::size_t p = 0; p < np; ++p)
      embed_piece(p, piece_faces[p]);
  }

  std::size_t chart_of_vertex(std::size_t v) const { return vertex_chart_.at(v); }

  P2 frame(std::size_t c, const P3& p) const
  {
    const auto f = chart_frame_axes(out.charts[c].axis, out.charts[c].sign);
    return {{p[std::size_t(f[0])], p[std::size_t(f[1])]}};
  }

  // Step 3b: a chart with a triangle that is not exactly positive (the mean-value map of a patch
  // crowds its vertices below the floating-point resolution when the patch is long and thin) is
  // untangled with its polycube edges fixed: L-BFGS on the untangling energy of Garanzha et al.
  // 2021 with a decreasing regularisation, until every triangle is exactly positive.
  void repair_flips()
  {
    std::vector<std::vector<std::size_t>> chart_faces(out.charts.size());
    for(std::size_t f = 0; f < m.faces.size(); ++f)
      chart_faces[m.face_chart[f]].push_back(f);
    for(std::size_t c = 0; c < out.charts.size(); ++c) {
      const std::size_t bad = non_positive(chart_faces[c]);
      if(bad == 0)
        continue;
      ++out.repaired_charts;
      const std::size_t left = untangle_chart(c, chart_faces[c]);
      if(std::getenv("PCP_MAP_DEBUG")) {
        std::cerr << "untangle chart " << c << ": " << bad << " -> " << left << " non-positive triangles\n";
        for(std::size_t f : chart_faces[c]) {
          const auto& t = m.faces[f];
          if(orient(frame(c, image[t[0]]), frame(c, image[t[1]]), frame(c, image[t[2]])) > 0)
            continue;
          std::cerr << "  face " << f << " orient " << orient(frame(c, image[t[0]]), frame(c, image[t[1]]), frame(c, image[t[2]])) << ":";
          for(std::size_t v : t)
            std::cerr << " v" << v << "/" << vertex_charts_[v].size() << "(" << frame(c, image[v])[0] << "," << frame(c, image[v])[1] << ")";
          std::cerr << "\n";
        }
      }
      if(left > 0)
        ++out.unrepaired_charts;
    }
  }

  // Step 4: lower the symmetric Dirichlet energy of the whole map (rest shapes scaled to the
  // polycube's area): first per chart with its polycube edges fixed, then for the whole map, each
  // by projected Newton (`minimize_projected_newton`), with a line search that stops before a
  // triangle's area reaches zero (Smith and Schaefer 2015). The variables of the whole-map solve: the two frame coordinates of every vertex
  // inside a chart (cut vertices included) and, when `slide` is set, the coordinate along its
  // polycube edge of every vertex on one (a vertex can only slide between its neighbours on the
  // edge, since passing one would flip a triangle); corners are fixed. Charts that are not
  // positive everywhere are left out. Triangles that the exact orientation test finds not
  // positive after the optimisation get their vertices back (repeatedly), so the result is never
  // worse than the input.
  void relax(int sweeps, int iterations, bool slide, bool planes = false)
  {
    if(sweeps <= 0 && iterations <= 0)
      return;
    double mesh_area = 0, poly_area = 0;
    for(const auto& t : m.faces)
      mesh_area += 0.5 * norm(cross(sub(m.points[t[1]], m.points[t[0]]), sub(m.points[t[2]], m.points[t[0]])));
    for(const auto& c : out.charts)
      poly_area += polygon_area(c.polygon);
    const double scale = (mesh_area > 0 && poly_area > 0) ? std::sqrt(poly_area / mesh_area) : 1.0;
    std::vector<std::vector<std::size_t>> chart_faces(out.charts.size());
    for(std::size_t f = 0; f < m.faces.size(); ++f)
      chart_faces[m.face_chart[f]].push_back(f);
    // Local pass: every chart with its polycube edges fixed (small systems; they take the nearly
    // degenerate triangles an untangled or crowded chart starts with out of the way).
    if(sweeps > 0)
      for(std::size_t c = 0; c < out.charts.size(); ++c)
        if(non_positive(chart_faces[c]) == 0)
          relax_chart(c, chart_faces[c], scale, sweeps);
    if(iterations <= 0)
      return;
    if(planes && slide && imposed_face_coordinates.empty() && relax_whole(chart_faces, scale, iterations, true, true))
      return;
    relax_whole(chart_faces, scale, iterations, slide, false);
  }

  // The whole-map solve of relax(). With `planes`, the plane coordinates are unknowns too: the
  // coordinate of a vertex along the axis of a chart containing it is its plane group's
  // coordinate, one unknown per group shared by all those vertices (corners included), so the
  // polycube's geometry moves with the map while its structure stays (a polycube edge cannot
  // shrink to zero length without flattening the triangles along it); one group per axis stays
  // fixed (the energy does not change under translations), and so do the groups of the vertices
  // of charts left out. The result is kept only if every triangle is exactly positive, every
  // chart polygon is still simple and counterclockwise and the voxel form is still valid;
  // otherwise everything is put back and false is returned. Without `planes`, triangles found
  // not positive get their vertices back (repeatedly), and true is returned.
  bool relax_whole(const std::vector<std::vector<std::size_t>>& chart_faces, double scale, int iterations, bool slide,
                   bool planes)
  {
    std::vector<bool> frozen(m.points.size(), false);
    std::vector<std::size_t> faces;
    for(std::size_t c = 0; c < out.charts.size(); ++c) {
      if(non_positive(chart_faces[c]) > 0) {
        for(std::size_t f : chart_faces[c])
          for(std::size_t v : m.faces[f])
            frozen[v] = true;
      } else
        faces.insert(faces.end(), chart_faces[c].begin(), chart_faces[c].end());
    }
    std::vector<std::array<std::size_t, 3>> var(m.points.size(), {{none_, none_, none_}});
    std::vector<std::pair<std::size_t, int>> coords;
    for(std::size_t v = 0; v < m.points.size(); ++v) {
      if(frozen[v] || is_corner_[v])
        continue;
      const auto& vc = vertex_charts_[v];
      if(vc.size() == 1) {
        const auto fa = chart_frame_axes(out.charts[vc[0]].axis, out.charts[vc[0]].sign);
        for(int a : fa) {
          var[v][std::size_t(a)] = coords.size();
          coords.emplace_back(v, a);
        }
      } else if(vc.size() == 2 && slide) {
        const int a = 3 - out.charts[vc[0]].axis - out.charts[vc[1]].axis;
        var[v][std::size_t(a)] = coords.size();
        coords.emplace_back(v, a);
      }
    }
    const std::size_t ng = out.group_coordinate.size();
    std::vector<std::size_t> group_var(ng, none_);
    std::size_t nvar = coords.size();
    if(planes) {
      std::vector<bool> fixed_group(ng, false);
      std::vector<double> group_area(ng, 0);
      std::vector<int> group_axis(ng, -1);
      for(std::size_t c = 0; c < out.charts.size(); ++c) {
        group_axis[out.chart_group[c]] = out.charts[c].axis;
        group_area[out.chart_group[c]] += std::abs(polygon_area(out.charts[c].polygon));
      }
      for(int a = 0; a < 3; ++a) {
        std::size_t anchor = npos;
        for(std::size_t g = 0; g < ng; ++g)
          if(group_axis[g] == a && (anchor == npos || group_area[g] > group_area[anchor]))
            anchor = g;
        if(anchor != npos)
          fixed_group[anchor] = true;
      }
      for(std::size_t v = 0; v < m.points.size(); ++v)
        if(frozen[v])
          for(std::size_t c : vertex_charts_[v])
            fixed_group[out.chart_group[c]] = true;
      for(std::size_t g = 0; g < ng; ++g)
        if(!fixed_group[g])
          group_var[g] = nvar++;
      if(nvar == coords.size())
        return false;
      for(std::size_t v = 0; v < m.points.size(); ++v)
        if(!frozen[v])
          for(std::size_t c : vertex_charts_[v])
            var[v][std::size_t(out.charts[c].axis)] = group_var[out.chart_group[c]];
    }
    if(nvar == 0)
      return true;
    Map_problem P = make_problem(faces, [scale](std::size_t) { return scale; }, var);
    P.variables = nvar;
    std::vector<double> x(nvar);
    for(std::size_t i = 0; i < coords.size(); ++i)
      x[i] = image[coords[i].first][std::size_t(coords[i].second)];
    for(std::size_t g = 0; g < ng; ++g)
      if(group_var[g] != none_)
        x[group_var[g]] = out.group_coordinate[g];
    const std::vector<P3> saved = image;
    const double E0 = P.symmetric_dirichlet(x, nullptr);
    if(const char* dump = std::getenv("PCP_MAP_DUMP"))
      P.save(dump, x);
    const int done = minimize_projected_newton(P, x, iterations, tolerance, energy);
    for(std::size_t v = 0; v < m.points.size(); ++v)
      for(std::size_t a = 0; a < 3; ++a)
        if(var[v][a] != none_)
          image[v][a] = x[var[v][a]];
    if(planes) {
      const bool kept = accept_planes(faces, group_var, x);
      if(!kept)
        image = saved;
      if(std::getenv("PCP_MAP_DEBUG"))
        std::cerr << "relax with planes: " << nvar << " variables (" << nvar - coords.size() << " planes), energy " << E0
                  << " -> " << P.symmetric_dirichlet(x, nullptr) << " in " << done << " Newton iterations, "
                  << (kept ? "kept" : "put back") << "\n";
      return kept;
    }
    // Exact check; vertices of triangles that are not positive go back to their input positions.
    std::size_t restored = 0;
    for(int round = 0; round < 100; ++round) {
      std::vector<std::size_t> back;
      for(std::size_t f : faces) {
        const auto& t = m.faces[f];
        const std::size_t c = m.face_chart[f];
        if(orient(frame(c, image[t[0]]), frame(c, image[t[1]]), frame(c, image[t[2]])) <= 0)
          back.insert(back.end(), t.begin(), t.end());
      }
      if(back.empty())
        break;
      if(round == 99)
        image = saved;
      for(std::size_t v : back)
        if(image[v] != saved[v]) {
          image[v] = saved[v];
          ++restored;
        }
    }
    if(std::getenv("PCP_MAP_DEBUG"))
      std::cerr << "relax: " << coords.size() << " variables, energy " << E0 << " -> " << P.symmetric_dirichlet(x, nullptr)
                << " in " << done << " Newton iterations, " << restored << " vertices restored\n";
    return true;
  }

  // Takes the plane coordinates of relax_whole(planes) (group g at x[group_var[g]] unless
  // none_) if every triangle of `faces` is exactly positive, every chart polygon simple and
  // counterclockwise and the voxel form valid; otherwise leaves the polycube as it was and
  // returns false (the caller puts the images back).
  bool accept_planes(const std::vector<std::size_t>& faces, const std::vector<std::size_t>& group_var,
                     const std::vector<double>& x)
  {
    for(std::size_t f : faces) {
      const auto& t = m.faces[f];
      const std::size_t c = m.face_chart[f];
      if(orient(frame(c, image[t[0]]), frame(c, image[t[1]]), frame(c, image[t[2]])) <= 0)
        return false;
    }
    Builder_output saved = out;
    const std::vector<Chain> saved_chains = chains_;
    for(std::size_t g = 0; g < group_var.size(); ++g)
      if(group_var[g] != none_)
        out.group_coordinate[g] = x[group_var[g]];
    bool ok = true;
    try {
      for(std::size_t c = 0; c < out.charts.size() && ok; ++c) {
        out.charts[c].coordinate = out.group_coordinate[out.chart_group[c]];
        if(place_chart_polygon(c))
          ok = false;
      }
      if(ok) {
        for(Chain& ch : chains_) {
          ch.pins[0] = image[ch.vertices.front()];
          ch.pins[ch.vertices.size() - 1] = image[ch.vertices.back()];
        }
        out.polycube.reset();
        to_voxels(false);
        ok = bool(out.polycube);
      }
    } catch(const Polycube_map_error&) {
      ok = false;
    }
    if(!ok) {
      out = std::move(saved);
      chains_ = saved_chains;
    }
    return ok;
  }

  void finish()
  {
    vertex_chart.assign(m.points.size(), npos);
    for(std::size_t f = 0; f < m.faces.size(); ++f)
      for(std::size_t v : m.faces[f])
        if(vertex_chart[v] == npos)
          vertex_chart[v] = m.face_chart[f];
  }

  Polycube_map_image make_image() const
  {
    Polycube_map_image im;
    im.charts = out.charts;
    im.triangles = m.faces;
    im.triangle_chart = m.face_chart;
    im.triangle_coordinates.resize(m.faces.size());
    for(std::size_t f = 0; f < m.faces.size(); ++f)
      for(int k = 0; k < 3; ++k)
        im.triangle_coordinates[f][std::size_t(k)] = frame(m.face_chart[f], image[m.faces[f][std::size_t(k)]]);
    return im;
  }

private:
  std::vector<int> labels_;
  double diagonal_ = 1;
  std::vector<std::vector<std::size_t>> vertex_charts_;
  std::vector<bool> is_corner_;
  std::vector<std::vector<Chart_arc>> chart_arcs_;
  std::vector<Chain> chains_; // arcs first (out.arcs of them), then cuts
  std::vector<std::array<std::size_t, 2>> chain_charts_; // the two charts of every arc
  std::vector<std::vector<std::size_t>> neighbors_;
  std::vector<bool> on_cut_;
  std::set<std::uint64_t> cut_edge_set_;
  std::vector<std::size_t> face_piece_;
  std::vector<std::size_t> vertex_chart_;

  static constexpr std::size_t none_ = Map_problem::none;

  static double polygon_area(const std::vector<std::array<double, 2>>& poly)
  {
    double a = 0;
    for(std::size_t i = 0, n = poly.size(); i < n; ++i)
      a += 0.5 * (poly[i][0] * poly[(i + 1) % n][1] - poly[(i + 1) % n][0] * poly[i][1]);
    return a;
  }

  // Number of faces among `faces` whose image is not exactly positively oriented in its chart.
  std::size_t non_positive(const std::vector<std::size_t>& faces) const
  {
    std::size_t r = 0;
    for(std::size_t f : faces) {
      const auto& t = m.faces[f];
      const std::size_t c = m.face_chart[f];
      if(orient(frame(c, image[t[0]]), frame(c, image[t[1]]), frame(c, image[t[2]])) <= 0)
        ++r;
    }
    return r;
  }

  // The optimisation problem over `faces`: rest shapes from the mesh scaled by scale_of(face),
  // variable index of coordinate a of vertex v in var[v][a] (none_ for a fixed coordinate).
  template <class Scale>
  Map_problem make_problem(const std::vector<std::size_t>& faces, const Scale& scale_of,
                           const std::vector<std::array<std::size_t, 3>>& var) const
  {
    Map_problem P;
    std::size_t nvar = 0;
    for(const auto& v : var)
      for(std::size_t i : v)
        if(i != none_)
          nvar = (std::max)(nvar, i + 1);
    P.variables = nvar;
    P.var.reserve(faces.size());
    for(std::size_t f : faces) {
      const auto& t = m.faces[f];
      const double s = scale_of(f);
      const P3 e1 = sub(m.points[t[1]], m.points[t[0]]), e2 = sub(m.points[t[2]], m.points[t[0]]);
      const double l1 = norm(e1);
      const double x2 = l1 > 0 ? dot(e1, e2) / l1 : 0;
      const double y2 = l1 > 0 ? norm(cross(e1, e2)) / l1 : 0;
      const std::array<Map_problem::Q2, 3> rest{{{{0, 0}}, {{s * l1, 0}}, {{s * x2, s * y2}}}};
      const std::size_t c = m.face_chart[f];
      const auto fa = chart_frame_axes(out.charts[c].axis, out.charts[c].sign);
      std::array<std::array<std::size_t, 2>, 3> vv;
      std::array<Map_problem::Q2, 3> fx;
      for(int k = 0; k < 3; ++k) {
        const std::size_t v = t[std::size_t(k)];
        for(int j = 0; j < 2; ++j) {
          vv[std::size_t(k)][std::size_t(j)] = var[v][std::size_t(fa[std::size_t(j)])];
          fx[std::size_t(k)][std::size_t(j)] = image[v][std::size_t(fa[std::size_t(j)])];
        }
      }
      P.add(rest, vv, fx);
    }
    return P;
  }

  // Untangles chart c (its boundary fixed); returns the number of triangles still not positive
  // (the positions with the fewest of them are kept).
  std::size_t untangle_chart(std::size_t c, const std::vector<std::size_t>& faces)
  {
    double mesh_area = 0;
    for(std::size_t f : faces) {
      const auto& t = m.faces[f];
      mesh_area += 0.5 * norm(cross(sub(m.points[t[1]], m.points[t[0]]), sub(m.points[t[2]], m.points[t[0]])));
    }
    const double poly_area = polygon_area(out.charts[c].polygon);
    const double scale = (mesh_area > 0 && poly_area > 0) ? std::sqrt(poly_area / mesh_area) : 1.0;
    std::vector<std::array<std::size_t, 3>> var;
    std::vector<std::pair<std::size_t, int>> coords;
    chart_interior_variables(c, faces, var, coords);
    std::size_t best = non_positive(faces);
    if(coords.empty())
      return best;
    const Map_problem P = make_problem(faces, [scale](std::size_t) { return scale; }, var);
    std::vector<double> x(coords.size());
    for(std::size_t i = 0; i < coords.size(); ++i)
      x[i] = image[coords[i].first][std::size_t(coords[i].second)];
    std::vector<double> best_x = x;
    auto write = [&](const std::vector<double>& y) {
      for(std::size_t i = 0; i < coords.size(); ++i)
        image[coords[i].first][std::size_t(coords[i].second)] = y[i];
    };
    const double theta = 1.0 / 128;
    const double step = 1e-2 * std::sqrt(poly_area);
    double eps = (std::max)(0.1, 2 * std::abs((std::min)(0.0, P.minimum_determinant(x))));
    for(int outer = 0; outer < 300 && best > 0; ++outer) {
      auto f = [&](const std::vector<double>& y, std::vector<double>* g) { return P.untangling(y, g, eps, theta); };
      const double Eb = f(x, nullptr);
      const int its = minimize_lbfgs(
          x, f, [](const std::vector<double>&, const std::vector<double>&) { return std::numeric_limits<double>::infinity(); },
          20, 1e-8, step, 5);
      const double Ea = f(x, nullptr);
      write(x);
      const std::size_t bad = non_positive(faces);
      if(bad < best) {
        best = bad;
        best_x = x;
      }
      const double dmin = P.minimum_determinant(x);
      if(std::getenv("PCP_MAP_DEBUG"))
        std::cerr << "  untangle " << outer << ": eps " << eps << " E " << Eb << " -> " << Ea << " in " << its
                  << ", min det " << dmin << ", " << bad << " bad\n";
      // The update of Garanzha et al.: the regularised determinant of the worst triangle,
      // chi(dmin), shrinks by (1 - sigma) per round.
      const double sigma = (std::max)(1 - Ea / Eb, 0.1);
      const double sq = std::sqrt(eps * eps + dmin * dmin);
      const double chi = dmin >= 0 ? 0.5 * (dmin + sq) : 0.5 * eps * eps / (sq - dmin);
      const double mu = (1 - sigma) * chi;
      eps = dmin < mu ? 2 * std::sqrt(mu * (mu - dmin)) : 1e-12;
    }
    write(best_x);
    return best;
  }

  // build_polycube() with imposed plane coordinates: every chart takes the value carried by the
  // largest area of its faces, the charts of a group must agree, no snapping, no gap, no arc
  // reversal; an arc of no length or a chart polygon that is not simple or not counterclockwise
  // makes the polycube unrealizable.
  void impose_coordinates(const std::vector<int>& group_axis, bool require_embedded)
  {
    const std::size_t nc = labels_.size(), ng = group_axis.size(), nv = m.points.size();
    if(imposed_face_coordinates.size() != m.faces.size())
      throw Polycube_map_error(Polycube_map_error_code::bad_labeling,
                               std::to_string(imposed_face_coordinates.size()) + " imposed plane coordinates for " +
                                   std::to_string(m.faces.size()) + " faces");
    std::vector<std::map<double, double>> carried(nc); // value -> area, per chart
    for(std::size_t f = 0; f < m.faces.size(); ++f) {
      const auto& t = m.faces[f];
      const double area = 0.5 * norm(cross(sub(m.points[t[1]], m.points[t[0]]), sub(m.points[t[2]], m.points[t[0]])));
      if(!std::isfinite(imposed_face_coordinates[f]))
        throw Polycube_map_error(Polycube_map_error_code::bad_labeling,
                                 "the imposed plane coordinate of face " + std::to_string(f) + " is not finite");
      carried[m.face_chart[f]][imposed_face_coordinates[f]] += area + 1e-300;
    }
    std::vector<double>& X = out.group_coordinate;
    std::vector<bool> set(ng, false);
    for(std::size_t c = 0; c < nc; ++c) {
      double best = 0, best_area = -1;
      for(const auto& [value, area] : carried[c])
        if(area > best_area) {
          best = value;
          best_area = area;
        }
      const std::size_t g = out.chart_group[c];
      if(set[g] && X[g] != best)
        throw Polycube_map_error(Polycube_map_error_code::unrealizable_polycube,
                                 "imposed coordinates differ in one plane group (chart " + std::to_string(c) + ": " +
                                     std::to_string(best) + ", its group: " + std::to_string(X[g]) + ")");
      X[g] = best;
      set[g] = true;
    }
    for(const Chain& ch : chains_) {
      const std::size_t p = ch.vertices.front(), q = ch.vertices.back();
      const auto [gp, gq] = chain_end_groups(ch);
      if(gp == gq || X[gp] == X[gq])
        throw Polycube_map_error(Polycube_map_error_code::unrealizable_polycube,
                                 "the polycube edge from vertex " + std::to_string(p) + " to vertex " +
                                     std::to_string(q) + " has no length along its axis with the imposed coordinates");
    }
    for(std::size_t c = 0; c < nc; ++c)
      out.charts[c].coordinate = X[out.chart_group[c]];
    image.assign(nv, P3{{0, 0, 0}});
    placed.assign(nv, false);
    place_corners(X);
    for(std::size_t c = 0; c < nc; ++c) {
      const auto sides = place_chart_polygon(c);
      if(sides)
        throw Polycube_map_error(Polycube_map_error_code::unrealizable_polycube,
                                 "the polygon of chart " + std::to_string(c) + " is not simple with the imposed coordinates (sides " +
                                     std::to_string(sides->first) + " and " + std::to_string(sides->second) + " meet)");
    }
    for(Chain& ch : chains_) {
      ch.pins[0] = image[ch.vertices.front()];
      ch.pins[ch.vertices.size() - 1] = image[ch.vertices.back()];
    }
    to_voxels(require_embedded);
  }

  void split_edge(std::size_t a, std::size_t b)
  {
    const std::size_t f1 = m.face_of(a, b), f0 = m.face_of(b, a);
    const std::size_t v = m.split(a, b);
    if(m.face_chart[f1] == m.face_chart[f0])
      vertex_charts_.push_back({m.face_chart[f1]});
    else
      vertex_charts_.push_back({m.face_chart[f1], m.face_chart[f0]});
    if(!on_cut_.empty())
      on_cut_.push_back(false);
    is_corner_.push_back(false);
    image.push_back(P3{{0, 0, 0}});
    placed.push_back(false);
    if(!face_piece_.empty()) {
      const std::size_t f2 = m.face_of(b, v); // the face (b, m, d) keeps f2's index
      face_piece_.push_back(face_piece_[f1]);
      face_piece_.push_back(face_piece_[f2]);
    }
    ++out.split_edges;
  }

  static int orient(const P2& a, const P2& b, const P2& c)
  {
    using K = Exact_predicates_inexact_constructions_kernel;
    return int(CGAL::orientation(K::Point_2(a[0], a[1]), K::Point_2(b[0], b[1]), K::Point_2(c[0], c[1])));
  }

  // The plane group of the chart of `axis` at corner vertex v (npos when v has none).
  std::size_t corner_group(std::size_t v, int axis) const
  {
    for(std::size_t c : vertex_charts_[v])
      if(out.charts[c].axis == axis)
        return out.chart_group[c];
    return npos;
  }

  // The plane groups, along the chain's axis, of its two end corners (throws when one has none).
  std::array<std::size_t, 2> chain_end_groups(const Chain& ch) const
  {
    const std::size_t p = ch.vertices.front(), q = ch.vertices.back();
    const std::size_t gp = corner_group(p, ch.axis), gq = corner_group(q, ch.axis);
    if(gp == npos || gq == npos)
      throw Polycube_map_error(Polycube_map_error_code::unrealizable_polycube,
                               "corner " + std::to_string(gp == npos ? p : q) + " has no chart of axis " +
                                   std::to_string(ch.axis));
    return {{gp, gq}};
  }

  // Every corner vertex placed in space at the coordinates X of its three plane groups.
  void place_corners(const std::vector<double>& X)
  {
    for(std::size_t v = 0; v < m.points.size(); ++v)
      if(is_corner_[v]) {
        for(int ax = 0; ax < 3; ++ax) {
          const std::size_t g = corner_group(v, ax);
          if(g == npos)
            throw Polycube_map_error(Polycube_map_error_code::unrealizable_polycube,
                                     "corner vertex " + std::to_string(v) + " has no chart of axis " + std::to_string(ax));
          image[v][std::size_t(ax)] = X[g];
        }
        placed[v] = true;
      }
  }

  // The polygon of chart c from its placed corners; the two sides that meet when it is not simple.
  std::optional<std::pair<std::size_t, std::size_t>> place_chart_polygon(std::size_t c)
  {
    auto& poly = out.charts[c].polygon;
    poly.clear();
    for(const Chart_arc& arc : chart_arcs_[c])
      poly.push_back(frame(c, image[arc.first]));
    return check_polygon(c);
  }

  // An order constraint of build_polycube(): X[lo] + gap <= X[hi].
  struct Constraint { std::size_t lo, hi; double weight = 0; bool arc = false; bool reversed = false; };

  // The turn (+1 left, -1 right, 0 straight) of the polygon of chart c at its corner i (between
  // sides i - 1 and i) that the order constraints cons (one per arc, in arc order, first) give,
  // before any coordinate is computed: side i runs along its arc's axis in the direction from the
  // lower plane to the higher one.
  int order_turn(std::size_t c, std::size_t i, const std::vector<Constraint>& cons) const
  {
    const std::size_t n = chart_arcs_[c].size();
    const auto fa = chart_frame_axes(out.charts[c].axis, out.charts[c].sign);
    auto side = [&](std::size_t j, int& frame_index) {
      const Chart_arc& a = chart_arcs_[c][j];
      const int ax = chains_[a.chain].axis;
      frame_index = fa[0] == ax ? 0 : 1;
      const std::size_t g0 = corner_group(a.first, ax), g1 = corner_group(chart_arcs_[c][(j + 1) % n].first, ax);
      const Constraint& k = cons[a.chain];
      return (k.lo == g0 && k.hi == g1) ? 1 : ((k.lo == g1 && k.hi == g0) ? -1 : 0);
    };
    int jp = 0, j = 0;
    const int sp = side((i + n - 1) % n, jp), s = side(i, j);
    if(jp == j)
      return 0;
    return sp * s * (jp == 0 ? 1 : -1);
  }

  // The turn (+1 left, -1 right, 0 straight) of the polygon of chart c at its corner i (between
  // sides i - 1 and i), from the placed corners.
  int polygon_turn(std::size_t c, std::size_t i) const
  {
    const std::size_t n = chart_arcs_[c].size();
    const P2 a = frame(c, image[chart_arcs_[c][(i + n - 1) % n].first]), b = frame(c, image[chart_arcs_[c][i].first]),
             d = frame(c, image[chart_arcs_[c][(i + 1) % n].first]);
    const double z = (b[0] - a[0]) * (d[1] - b[1]) - (b[1] - a[1]) * (d[0] - b[0]);
    return z > 0 ? 1 : (z < 0 ? -1 : 0);
  }

  // The unknowns of a chart solve: the two in-plane coordinates of every vertex inside chart c
  // (on no other chart), var[v][axis] the index into coords of (v, axis), none_ elsewhere.
  void chart_interior_variables(std::size_t c, const std::vector<std::size_t>& faces,
                                std::vector<std::array<std::size_t, 3>>& var,
                                std::vector<std::pair<std::size_t, int>>& coords) const
  {
    var.assign(m.points.size(), {{none_, none_, none_}});
    coords.clear();
    const auto fa = chart_frame_axes(out.charts[c].axis, out.charts[c].sign);
    for(std::size_t f : faces)
      for(std::size_t v : m.faces[f])
        if(vertex_charts_[v].size() == 1 && var[v][std::size_t(fa[0])] == none_)
          for(int a : fa) {
            var[v][std::size_t(a)] = coords.size();
            coords.emplace_back(v, a);
          }
  }

  // Checks a chart polygon (axis-aligned sides of positive length, counterclockwise); returns two
  // non-adjacent sides that meet, if any.
  std::optional<std::pair<std::size_t, std::size_t>> check_polygon(std::size_t c)
  {
    const auto& poly = out.charts[c].polygon;
    const std::size_t n = poly.size();
    double area = 0;
    for(std::size_t i = 0; i < n; ++i) {
      const P2& p = poly[i];
      const P2& q = poly[(i + 1) % n];
      area += p[0] * q[1] - q[0] * p[1];
      if(!((p[0] == q[0]) != (p[1] == q[1])))
        throw Polycube_map_error(Polycube_map_error_code::unrealizable_polycube,
                                 "side " + std::to_string(i) + " of chart " + std::to_string(c) +
                                     " is not a segment of positive length along one axis");
    }
    // Simplicity: non-adjacent sides do not meet (axis-aligned segments, exact comparisons).
    for(std::size_t i = 0; i < n; ++i)
      for(std::size_t j = i + 2; j < n; ++j) {
        if(i == 0 && j == n - 1)
          continue;
        const P2 &a = poly[i], &b = poly[(i + 1) % n], &p = poly[j], &q = poly[(j + 1) % n];
        const bool meet = (std::min)(a[0], b[0]) <= (std::max)(p[0], q[0]) &&
                          (std::min)(p[0], q[0]) <= (std::max)(a[0], b[0]) &&
                          (std::min)(a[1], b[1]) <= (std::max)(p[1], q[1]) &&
                          (std::min)(p[1], q[1]) <= (std::max)(a[1], b[1]);
        if(meet)
          return std::make_pair(i, j);
      }
    if(!(area > 0))
      throw Polycube_map_error(Polycube_map_error_code::unrealizable_polycube,
                               "the polygon of chart " + std::to_string(c) + " is clockwise (area " +
                                   std::to_string(0.5 * area) + ")");
    return std::nullopt;
  }

  void to_voxels(bool require_embedded)
  {
    Polycube::Grid_lines lines;
    for(std::size_t c = 0; c < out.charts.size(); ++c)
      lines[std::size_t(out.charts[c].axis)].push_back(out.charts[c].coordinate);
    for(auto& l : lines) {
      std::sort(l.begin(), l.end());
      l.erase(std::unique(l.begin(), l.end()), l.end());
    }
    std::vector<Cell> voxels;
    for(std::size_t j = 0; j + 1 < lines[1].size(); ++j)
      for(std::size_t k = 0; k + 1 < lines[2].size(); ++k) {
        const double y = 0.5 * (lines[1][j] + lines[1][j + 1]), z = 0.5 * (lines[2][k] + lines[2][k + 1]);
        std::vector<double> crossings;
        for(std::size_t c = 0; c < out.charts.size(); ++c) {
          if(out.charts[c].axis != 0)
            continue;
          P3 p{{0, y, z}};
          const P2 q = frame(c, p);
          const auto& poly = out.charts[c].polygon;
          bool inside = false;
          for(std::size_t i = 0, n = poly.size(); i < n; ++i) {
            const P2& a = poly[i];
            const P2& b = poly[(i + 1) % n];
            if((a[1] > q[1]) != (b[1] > q[1]) && q[0] < a[0] + (q[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]))
              inside = !inside;
          }
          if(inside)
            crossings.push_back(out.charts[c].coordinate);
        }
        std::sort(crossings.begin(), crossings.end());
        for(std::size_t i = 0; i + 1 < lines[0].size(); ++i) {
          const double x = 0.5 * (lines[0][i] + lines[0][i + 1]);
          const std::size_t right = std::size_t(crossings.end() - std::upper_bound(crossings.begin(), crossings.end(), x));
          if(right % 2 == 1)
            voxels.push_back(Cell{{int(i), int(j), int(k)}});
        }
      }
    bool grid_ok = true;
    for(const auto& l : lines)
      if(l.size() < 2)
        grid_ok = false;
    if(!grid_ok) {
      out.polycube_problem = "fewer than two planes along an axis";
    } else {
      Polycube p(lines, voxels);
      if(std::optional<Polycube_error> e = p.diagnose())
        out.polycube_problem = e->what();
      else if(p.number_of_squarelets() == 0)
        out.polycube_problem = "no voxel";
      else {
        const long chi = p.euler_characteristic();
        if(chi != out.euler)
          out.polycube_problem = "the voxel form has Euler characteristic " + std::to_string(chi) + ", the labeling " +
                                 std::to_string(out.euler);
        else
          out.polycube = std::move(p);
      }
    }
    if(require_embedded && !out.polycube)
      throw Polycube_map_error(Polycube_map_error_code::unrealizable_polycube,
                               "the plane coordinates do not give an embedded polycube: " + out.polycube_problem);
  }

  bool free_in(std::size_t v, std::size_t c) const
  {
    return vertex_charts_[v].size() == 1 && vertex_charts_[v][0] == c && !on_cut_[v];
  }

  // Positions of the vertices of a chain: pins exact, the others by arc length between pins.
  void place(Chain& ch)
  {
    const auto& vs = ch.vertices;
    std::vector<double> len(vs.size(), 0);
    for(std::size_t k = 1; k < vs.size(); ++k)
      len[k] = len[k - 1] + dist(m.points[vs[k - 1]], m.points[vs[k]]);
    for(auto it = ch.pins.begin(); std::next(it) != ch.pins.end(); ++it) {
      auto jt = std::next(it);
      const std::size_t i = it->first, j = jt->first;
      const P3 &A = it->second, &B = jt->second;
      for(std::size_t k = i; k <= j; ++k) {
        const std::size_t v = vs[k];
        P3 p = A;
        if(k == j)
          p = B;
        else if(k > i) {
          const double L = len[j] - len[i];
          const double t = L > 0 ? (len[k] - len[i]) / L : double(k - i) / double(j - i);
          for(std::size_t a = 0; a < 3; ++a)
            if(A[a] != B[a])
              p[a] = A[a] + t * (B[a] - A[a]);
        }
        image[v] = p;
        placed[v] = true;
      }
    }
  }

  // Current position along the chain's axis of every vertex (pins and arc-length placement).
  std::vector<double> along(const Chain& ch)
  {
    Chain copy = ch;
    std::vector<P3> saved;
    for(std::size_t v : ch.vertices)
      saved.push_back(image[v]);
    std::vector<bool> saved_placed;
    for(std::size_t v : ch.vertices)
      saved_placed.push_back(placed[v]);
    place(copy);
    std::vector<double> r;
    for(std::size_t k = 0; k < ch.vertices.size(); ++k) {
      r.push_back(image[ch.vertices[k]][std::size_t(ch.axis)]);
      image[ch.vertices[k]] = saved[k];
      placed[ch.vertices[k]] = saved_placed[k];
    }
    return r;
  }

  struct Element
  {
    P2 a, b;           // segment in the chart frame
    std::size_t chain; // npos for none
    std::size_t corner_a, corner_b; // polygon corner indices of the ends, or npos
  };

  void cut_chart(std::size_t c)
  {
    const auto& poly = out.charts[c].polygon;
    const std::size_t n = poly.size();
    std::vector<Element> elems;
    for(std::size_t i = 0; i < n; ++i)
      elems.push_back(Element{poly[i], poly[(i + 1) % n], chart_arcs_[c][i].chain, i, (i + 1) % n});
    std::vector<bool> concave(n, false), resolved(n, false);
    for(std::size_t i = 0; i < n; ++i)
      concave[i] = orient(poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]) < 0;
    const P3 frame_axis_dummy{{0, 0, 0}};
    (void)frame_axis_dummy;
    const auto fa = chart_frame_axes(out.charts[c].axis, out.charts[c].sign);
    for(std::size_t i = 0; i < n; ++i) {
      if(!concave[i] || resolved[i])
        continue;
      const P2 O = poly[i];
      struct Hit { double t; std::size_t elem; P2 point; std::size_t corner; bool ok; };
      std::optional<Hit> best;
      for(const P2& prev : {poly[(i + n - 1) % n], poly[(i + 1) % n]}) {
        // The ray from O away from `prev` (continuing the side from prev to O).
        const int k = (prev[0] != O[0]) ? 0 : 1; // varying coordinate
        const double s = (O[std::size_t(k)] > prev[std::size_t(k)]) ? 1.0 : -1.0;
        const std::size_t f = std::size_t(1 - k);
        std::optional<Hit> h;
        for(std::size_t e = 0; e < elems.size(); ++e) {
          const Element& E = elems[e];
          std::optional<Hit> cand;
          if(E.a[std::size_t(k)] == E.b[std::size_t(k)]) {
            const double lo = (std::min)(E.a[f], E.b[f]), hi = (std::max)(E.a[f], E.b[f]);
            const double t = s * (E.a[std::size_t(k)] - O[std::size_t(k)]);
            if(t > 0 && lo <= O[f] && O[f] <= hi) {
              P2 H = O;
              H[std::size_t(k)] = E.a[std::size_t(k)];
              const bool at_end = (O[f] == lo || O[f] == hi);
              std::size_t corner = npos;
              if(at_end)
                corner = (H == E.a) ? E.corner_a : E.corner_b;
              cand = Hit{t, e, H, corner, !at_end};
            }
          } else if(E.a[f] == O[f]) {
            for(const P2& P : {E.a, E.b}) {
              const double t = s * (P[std::size_t(k)] - O[std::size_t(k)]);
              if(t > 0 && (!cand || t < cand->t))
                cand = Hit{t, e, P, P == E.a ? E.corner_a : E.corner_b, false};
            }
          }
          if(cand && (!h || cand->t < h->t || (cand->t == h->t && !cand->ok)))
            h = cand;
        }
        if(!h)
          continue;
        if(!h->ok && h->corner != npos && concave[h->corner] && !resolved[h->corner]) {
          // A segment between two concave corners resolves both when it continues a side of each.
          const std::size_t j = h->corner;
          for(const P2& pj : {poly[(j + n - 1) % n], poly[(j + 1) % n]}) {
            const double dj = (pj[std::size_t(k)] != poly[j][std::size_t(k)] && pj[f] == poly[j][f])
                                  ? ((poly[j][std::size_t(k)] > pj[std::size_t(k)]) ? 1.0 : -1.0)
                                  : 0.0;
            if(dj == -s)
              h->ok = true;
          }
        }
        if(h->ok && (!best || h->t < best->t))
          best = h;
      }
      if(!best)
        throw Polycube_map_error(Polycube_map_error_code::cut_failed,
                                 "no straight cut from the concave corner at vertex " +
                                     std::to_string(chart_arcs_[c][i].first) + " of chart " + std::to_string(c) +
                                     " reaches a side away from a corner");
      // The target vertex.
      std::size_t target = npos;
      P3 H3{{0, 0, 0}};
      H3[std::size_t(out.charts[c].axis)] = out.charts[c].coordinate;
      H3[std::size_t(fa[0])] = best->point[0];
      H3[std::size_t(fa[1])] = best->point[1];
      const Element& E = elems[best->elem];
      if(best->corner != npos) {
        target = chart_arcs_[c][best->corner].first;
        resolved[best->corner] = true;
      } else {
        Chain& ch = chains_[E.chain];
        std::vector<double> pos = along(ch);
        const double h = H3[std::size_t(ch.axis)];
        std::size_t lo = npos, hi = npos;
        for(auto it = ch.pins.begin(); std::next(it) != ch.pins.end(); ++it) {
          const double x0 = it->second[std::size_t(ch.axis)], x1 = std::next(it)->second[std::size_t(ch.axis)];
          if((std::min)(x0, x1) < h && h < (std::max)(x0, x1)) {
            lo = it->first;
            hi = std::next(it)->first;
          }
        }
        auto has_free_neighbor = [&](std::size_t v) {
          for(std::size_t w : neighbors_[v])
            if(free_in(w, c))
              return true;
          return false;
        };
        auto rebuild_neighbors = [&]() {
          neighbors_.assign(m.points.size(), {});
          for(const auto& t : m.faces)
            for(int q = 0; q < 3; ++q)
              neighbors_[t[std::size_t(q)]].push_back(t[std::size_t((q + 1) % 3)]);
        };
        std::size_t pinned = npos;
        for(const auto& pin : ch.pins)
          if(pin.second == H3)
            pinned = pin.first;
        if(pinned != npos) {
          // The cut ends where a cut of the other side ends: reuse that vertex.
          const std::size_t v = ch.vertices[pinned];
          if(!has_free_neighbor(v)) {
            for(std::size_t w : std::vector<std::size_t>(neighbors_[v]))
              if(m.face_chart[m.face_of(v, w)] == c && m.face_chart[m.face_of(w, v)] == c &&
                 !cut_edge_set_.count(edge_key(v, w))) {
                split_edge(v, w);
                break;
              }
            rebuild_neighbors();
          }
          lo = pinned - 1;
          hi = pinned + 1;
        }
        if(lo == npos)
          throw Polycube_map_error(Polycube_map_error_code::cut_failed,
                                   "the cut from vertex " + std::to_string(chart_arcs_[c][i].first) + " in chart " +
                                       std::to_string(c) + " ends at a pinned point");
        bool any = false;
        for(std::size_t k = lo + 1; k < hi && !any; ++k)
          any = has_free_neighbor(ch.vertices[k]);
        if(!any) {
          // No vertex can end the cut: split the chain edge at the cut's end, and the edge from
          // the new vertex into the chart if needed, so that the new vertex has a free neighbour.
          std::size_t k = lo;
          while(k + 1 < hi && !((pos[k] - h) * (pos[k + 1] - h) <= 0))
            ++k;
          const std::size_t a = ch.vertices[k], b = ch.vertices[k + 1];
          const std::size_t side = m.face_chart[m.face_of(a, b)] == c ? m.face_of(a, b) : m.face_of(b, a);
          const std::size_t opposite = m.third(side, a, b);
          split_edge(a, b);
          const std::size_t nvx = m.points.size() - 1;
          const bool cut_chain = E.chain >= out.arcs;
          if(cut_chain) {
            on_cut_[nvx] = true;
            cut_edge_set_.erase(edge_key(a, b));
            cut_edge_set_.erase(edge_key(b, a));
            for(auto e : {edge_key(a, nvx), edge_key(nvx, a), edge_key(nvx, b), edge_key(b, nvx)})
              cut_edge_set_.insert(e);
          }
          ch.vertices.insert(ch.vertices.begin() + std::ptrdiff_t(k + 1), nvx);
          std::map<std::size_t, P3> shifted;
          for(const auto& pin : ch.pins)
            shifted[pin.first > k ? pin.first + 1 : pin.first] = pin.second;
          ch.pins = shifted;
          ++hi;
          if(!free_in(opposite, c))
            split_edge(nvx, opposite);
          rebuild_neighbors();
          pos.insert(pos.begin() + std::ptrdiff_t(k + 1), h);
        }
        double best_d = std::numeric_limits<double>::infinity();
        {
          for(std::size_t k = lo + 1; k < hi; ++k) {
            const std::size_t v = ch.vertices[k];
            bool has_free = false;
            for(std::size_t w : neighbors_[v])
              if(free_in(w, c))
                has_free = true;
            if(has_free && std::abs(pos[k] - h) < best_d) {
              best_d = std::abs(pos[k] - h);
              target = k;
            }
          }
        }
        if(target == npos)
          throw Polycube_map_error(Polycube_map_error_code::cut_failed,
                                   "no mesh vertex can end the cut from vertex " +
                                       std::to_string(chart_arcs_[c][i].first) + " in chart " + std::to_string(c));
        ch.pins[target] = H3;
        target = ch.vertices[target];
      }
      // Shortest path through free vertices of the chart; when there is none, the edges joining
      // two vertices that are not free are split (their midpoints are free) and the search is
      // repeated.
      const std::size_t src = chart_arcs_[c][i].first;
      std::unordered_map<std::size_t, std::size_t> from;
      bool found = false;
      for(int attempt = 0; attempt < 4 && !found; ++attempt) {
        if(attempt > 0)
          split_blocking_edges(c);
        std::unordered_map<std::size_t, double> d;
        from.clear();
        using Q = std::pair<double, std::size_t>;
        std::priority_queue<Q, std::vector<Q>, std::greater<Q>> pq;
        d[src] = 0;
        pq.push({0, src});
        while(!pq.empty()) {
          const auto [dv, v] = pq.top();
          pq.pop();
          if(dv > d[v])
            continue;
          if(v == target) {
            found = true;
            break;
          }
          if(v != src && !free_in(v, c))
            continue;
          for(std::size_t w : neighbors_[v]) {
            if(w != target && !free_in(w, c))
              continue;
            if(v == src && w == target && !on_cut_[target] && vertex_charts_[target].size() > 1)
              continue; // a chord along the boundary
            // The edge must lie in the chart.
            const std::size_t f = m.face_of(v, w), g = m.face_of(w, v);
            if(m.face_chart[f] != c || m.face_chart[g] != c)
              continue;
            const double nd = dv + dist(m.points[v], m.points[w]);
            auto it = d.find(w);
            if(it == d.end() || nd < it->second) {
              d[w] = nd;
              from[w] = v;
              pq.push({nd, w});
            }
          }
        }
      }
      if(!found)
        throw Polycube_map_error(Polycube_map_error_code::cut_failed,
                                 "no mesh path inside chart " + std::to_string(c) + " from vertex " +
                                     std::to_string(src) + " to vertex " + std::to_string(target));
      Chain cut;
      for(std::size_t v = target; v != src; v = from[v])
        cut.vertices.push_back(v);
      cut.vertices.push_back(src);
      std::reverse(cut.vertices.begin(), cut.vertices.end());
      for(std::size_t k = 1; k + 1 < cut.vertices.size(); ++k)
        on_cut_[cut.vertices[k]] = true;
      for(std::size_t k = 0; k + 1 < cut.vertices.size(); ++k) {
        cut_edge_set_.insert(edge_key(cut.vertices[k], cut.vertices[k + 1]));
        cut_edge_set_.insert(edge_key(cut.vertices[k + 1], cut.vertices[k]));
      }
      cut.axis = (poly[i][0] != best->point[0]) ? fa[0] : fa[1];
      cut.pins[0] = image[src];
      cut.pins[cut.vertices.size() - 1] = H3;
      const std::size_t id = chains_.size();
      chains_.push_back(cut);
      elems.push_back(Element{poly[i], best->point, id, npos, npos});
      resolved[i] = true;
      ++out.cuts;
    }
  }

  // Splits every edge inside chart c joining two vertices that are not free (and not a cut edge).
  void split_blocking_edges(std::size_t c)
  {
    std::vector<std::pair<std::size_t, std::size_t>> edges;
    for(std::size_t f = 0; f < m.faces.size(); ++f) {
      if(m.face_chart[f] != c)
        continue;
      for(int k = 0; k < 3; ++k) {
        const std::size_t a = m.faces[f][std::size_t(k)], b = m.faces[f][std::size_t((k + 1) % 3)];
        if(a < b && !free_in(a, c) && !free_in(b, c) && m.face_chart[m.face_of(b, a)] == c &&
           !cut_edge_set_.count(edge_key(a, b)))
          edges.emplace_back(a, b);
      }
    }
    for(const auto& e : edges)
      split_edge(e.first, e.second);
    neighbors_.assign(m.points.size(), {});
    for(const auto& t : m.faces)
      for(int k = 0; k < 3; ++k)
        neighbors_[t[std::size_t(k)]].push_back(t[std::size_t((k + 1) % 3)]);
    on_cut_.resize(m.points.size(), false);
  }

  // Projected-Newton solve of the symmetric Dirichlet energy of chart c with its polycube edges
  // fixed (the vertices inside the chart free, cut vertices included); kept only if every
  // triangle of the chart is exactly positive afterwards.
  void relax_chart(std::size_t c, const std::vector<std::size_t>& faces, double scale, int iterations)
  {
    std::vector<std::array<std::size_t, 3>> var;
    std::vector<std::pair<std::size_t, int>> coords;
    chart_interior_variables(c, faces, var, coords);
    if(coords.empty())
      return;
    const Map_problem P = make_problem(faces, [scale](std::size_t) { return scale; }, var);
    std::vector<double> x(coords.size());
    for(std::size_t i = 0; i < coords.size(); ++i)
      x[i] = image[coords[i].first][std::size_t(coords[i].second)];
    const std::vector<double> x0 = x;
    const double E0 = P.symmetric_dirichlet(x, nullptr);
    const int done = minimize_projected_newton(P, x, iterations, chart_tolerance, chart_energy);
    for(std::size_t i = 0; i < coords.size(); ++i)
      image[coords[i].first][std::size_t(coords[i].second)] = x[i];
    const bool reverted = non_positive(faces) > 0;
    if(reverted)
      for(std::size_t i = 0; i < coords.size(); ++i)
        image[coords[i].first][std::size_t(coords[i].second)] = x0[i];
    if(std::getenv("PCP_MAP_DEBUG"))
      std::cerr << "relax chart " << c << ": " << coords.size() / 2 << " free, energy " << E0 << " -> "
                << P.symmetric_dirichlet(x, nullptr) << " in " << done << " Newton iterations"
                << (reverted ? " (reverted)" : "") << "\n";
  }

  // Stretch reweighting of the mean-value embedding of piece p of chart c (Yoshizawa, Belyaev and
  // Seidel 2004): the mean-value embedding of a long patch crowds its far end exponentially;
  // dividing the weight of every edge toward a vertex by that vertex's L2 stretch (of the map
  // from the chart's plane back to the mesh, relative to the patch's mean) and solving again
  // (`solve(false)`, weights times `factor`) spreads the crowded vertices out. The weights stay
  // positive, so the embedding stays injective on the convex piece (Floater). Up to
  // `stretch_passes` passes; a pass is kept while every triangle stays exactly positive and the
  // largest vertex stretch falls (otherwise the images of the last kept pass are put back).
  template <class Solve, class Positive>
  void reweight_by_stretch(std::size_t c, std::size_t p, const std::vector<std::size_t>& faces,
                           const std::vector<std::size_t>& interior, std::unordered_map<std::size_t, double>& factor,
                           Solve& solve, Positive& positive_patch)
  {
    const int passes = stretch_passes;
    if(passes <= 0)
      return;
    // Per vertex, the area-weighted root mean square of the L2 stretch of its triangles; the
    // patch's own root mean square in `mean`.
    auto vertex_stretch = [&](double& mean) {
      std::unordered_map<std::size_t, std::array<double, 2>> acc;
      double num = 0, den = 0;
      for(std::size_t f : faces) {
        const auto& t = m.faces[f];
        const P2 q0 = frame(c, image[t[0]]), q1 = frame(c, image[t[1]]), q2 = frame(c, image[t[2]]);
        const double a2 = 0.5 * ((q1[0] - q0[0]) * (q2[1] - q0[1]) - (q1[1] - q0[1]) * (q2[0] - q0[0]));
        if(!(a2 > 0))
          continue;
        const P3 &p0 = m.points[t[0]], &p1 = m.points[t[1]], &p2 = m.points[t[2]];
        P3 ss, st;
        for(std::size_t i = 0; i < 3; ++i) {
          ss[i] = (p0[i] * (q1[1] - q2[1]) + p1[i] * (q2[1] - q0[1]) + p2[i] * (q0[1] - q1[1])) / (2 * a2);
          st[i] = (p0[i] * (q2[0] - q1[0]) + p1[i] * (q0[0] - q2[0]) + p2[i] * (q1[0] - q0[0])) / (2 * a2);
        }
        const double sigma2 = 0.5 * (dot(ss, ss) + dot(st, st));
        const double a3 = 0.5 * norm(cross(sub(p1, p0), sub(p2, p0)));
        for(std::size_t v : t) {
          auto& e = acc[v];
          e[0] += a3 * sigma2;
          e[1] += a3;
        }
        num += a3 * sigma2;
        den += a3;
      }
      mean = den > 0 ? std::sqrt(num / den) : 0;
      std::unordered_map<std::size_t, double> sigma;
      for(const auto& [v, e] : acc)
        sigma.emplace(v, e[1] > 0 ? std::sqrt(e[0] / e[1]) : mean);
      return sigma;
    };
    auto worst_of = [](const std::unordered_map<std::size_t, double>& sigma) {
      double w = 0;
      for(const auto& e : sigma)
        w = (std::max)(w, e.second);
      return w;
    };
    double mean = 0;
    auto sigma = vertex_stretch(mean);
    double worst = worst_of(sigma);
    std::vector<P3> kept(interior.size());
    for(std::size_t i = 0; i < interior.size(); ++i)
      kept[i] = image[interior[i]];
    int done = 0;
    const double worst0 = worst;
    for(int pass = 0; pass < passes && mean > 0 && worst > 1.5 * mean; ++pass) {
      for(const auto& [v, sg] : sigma) {
        const double r = (std::min)(1e3, (std::max)(1e-3, sg / mean));
        auto it = factor.emplace(v, 1.0).first;
        it->second /= r;
      }
      solve(false);
      double mean2 = 0;
      auto sigma2 = positive_patch() ? vertex_stretch(mean2) : std::unordered_map<std::size_t, double>();
      const double worst2 = sigma2.empty() ? worst : worst_of(sigma2);
      if(!(worst2 < worst)) {
        for(std::size_t i = 0; i < interior.size(); ++i)
          image[interior[i]] = kept[i];
        break;
      }
      for(std::size_t i = 0; i < interior.size(); ++i)
        kept[i] = image[interior[i]];
      sigma.swap(sigma2);
      worst = worst2;
      mean = mean2;
      ++done;
    }
    if(std::getenv("PCP_MAP_DEBUG"))
      std::cerr << "patch " << p << " of chart " << c << ": " << done << " stretch reweighting pass(es), largest vertex stretch "
                << worst0 << " -> " << worst << " (patch mean " << mean << ")\n";
  }

  void embed_piece(std::size_t p, std::vector<std::size_t> faces)
  {
    // Boundary of the piece: directed edges whose opposite face is in another piece.
    auto boundary_of = [&](const std::vector<std::size_t>& fs, std::map<std::size_t, std::size_t>& next) {
      next.clear();
      for(std::size_t f : fs)
        for(int k = 0; k < 3; ++k) {
          const std::size_t a = m.faces[f][std::size_t(k)], b = m.faces[f][std::size_t((k + 1) % 3)];
          if(face_piece_[m.face_of(b, a)] != p && !next.emplace(a, b).second)
            throw Polycube_map_error(Polycube_map_error_code::cut_failed,
                                     "the boundary of a patch of chart " + std::to_string(m.face_chart[f]) +
                                         " touches itself at vertex " + std::to_string(a));
        }
    };
    std::map<std::size_t, std::size_t> next;
    boundary_of(faces, next);
    const std::size_t c = m.face_chart[faces.front()];
    double umin = std::numeric_limits<double>::infinity(), umax = -umin, vmin = umin, vmax = -umin;
    for(const auto& e : next) {
      if(!placed[e.first])
        throw Polycube_map_error(Polycube_map_error_code::cut_failed,
                                 "boundary vertex " + std::to_string(e.first) + " of a patch of chart " +
                                     std::to_string(c) + " has no position");
      const P2 q = frame(c, image[e.first]);
      umin = (std::min)(umin, q[0]);
      umax = (std::max)(umax, q[0]);
      vmin = (std::min)(vmin, q[1]);
      vmax = (std::max)(vmax, q[1]);
    }
    auto on_side = [&](const P2& q) {
      int s = 0;
      if(q[0] == umin) s |= 1;
      if(q[0] == umax) s |= 2;
      if(q[1] == vmin) s |= 4;
      if(q[1] == vmax) s |= 8;
      return s;
    };
    // The piece must be a rectangle: every boundary vertex on its sides, its 4 corners present.
    int corners = 0;
    for(const auto& e : next) {
      const int s = on_side(frame(c, image[e.first]));
      if(s == 0)
        throw Polycube_map_error(Polycube_map_error_code::cut_failed,
                                 "a patch of chart " + std::to_string(c) + " is not a rectangle (vertex " +
                                     std::to_string(e.first) + ")");
      if(s == 5 || s == 6 || s == 9 || s == 10)
        ++corners;
    }
    if(corners != 4 || !(umax > umin) || !(vmax > vmin))
      throw Polycube_map_error(Polycube_map_error_code::cut_failed,
                               "a patch of chart " + std::to_string(c) + " has " + std::to_string(corners) +
                                   " rectangle corners");
    {
      // The boundary loop must go once counterclockwise around the rectangle: every step moves
      // forward along the side it is on (perimeter parameter increasing), with one wrap-around.
      auto perimeter = [&](const P2& q) {
        const double W = umax - umin, Hh = vmax - vmin;
        if(q[1] == vmin && q[0] < umax) return q[0] - umin;
        if(q[0] == umax && q[1] < vmax) return W + (q[1] - vmin);
        if(q[1] == vmax && q[0] > umin) return W + Hh + (umax - q[0]);
        return 2 * W + Hh + (vmax - q[1]);
      };
      std::size_t wraps = 0, back = 0;
      for(const auto& e : next) {
        const double s0 = perimeter(frame(c, image[e.first])), s1 = perimeter(frame(c, image[e.second]));
        if(s1 < s0)
          ++wraps;
        if(s1 == s0)
          ++back;
      }
      if(wraps != 1 || back != 0) {
        if(std::getenv("PCP_MAP_DEBUG"))
          std::cerr << "patch " << p << " of chart " << c << ": boundary of " << next.size() << " edges wraps " << wraps
                    << " times, " << back << " zero steps\n";
        throw Polycube_map_error(Polycube_map_error_code::cut_failed,
                                 "the boundary of a patch of chart " + std::to_string(c) +
                                     " does not go once around its rectangle (" + std::to_string(wraps) +
                                     " turns, " + std::to_string(back) + " zero-length edges)");
      }
    }
    // Floater's condition: no interior edge joins two vertices of one side.
    for(bool again = true; again;) {
      again = false;
      std::vector<std::pair<std::size_t, std::size_t>> bad;
      for(std::size_t f : faces)
        for(int k = 0; k < 3; ++k) {
          const std::size_t a = m.faces[f][std::size_t(k)], b = m.faces[f][std::size_t((k + 1) % 3)];
          if(a > b || !next.count(a) || !next.count(b) || face_piece_[m.face_of(b, a)] != p)
            continue;
          if(next.at(a) == b || next.at(b) == a)
            continue; // a boundary edge
          if(on_side(frame(c, image[a])) & on_side(frame(c, image[b])))
            bad.emplace_back(a, b);
        }
      for(const auto& e : bad) {
        const std::size_t before = m.faces.size();
        split_edge(e.first, e.second);
        faces.push_back(before);
        faces.push_back(before + 1);
        again = true;
      }
    }
    // Interior vertices.
    std::unordered_map<std::size_t, std::size_t> index;
    std::vector<std::size_t> interior;
    for(std::size_t f : faces)
      for(std::size_t v : m.faces[f])
        if(!next.count(v) && index.emplace(v, interior.size()).second)
          interior.push_back(v);
    if(interior.empty())
      return;
    const std::size_t ni = interior.size();
    // Factors of the edge weights toward a vertex (1 when absent), set by the stretch reweighting.
    std::unordered_map<std::size_t, double> factor;
    // Solves for the interior vertices with mean-value (times `factor`) or uniform weights.
    auto solve = [&](bool uniform) {
    std::vector<Eigen::Triplet<double>> trip;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(Eigen::Index(ni), 2);
    const double tiny = 1e-12 * diagonal_;
    for(std::size_t f : faces)
      for(int k = 0; k < 3; ++k) {
        const std::size_t x = m.faces[f][std::size_t(k)];
        auto ix = index.find(x);
        if(ix == index.end())
          continue;
        const std::size_t y = m.faces[f][std::size_t((k + 1) % 3)], z = m.faces[f][std::size_t((k + 2) % 3)];
        const P3 a = sub(m.points[y], m.points[x]), b = sub(m.points[z], m.points[x]);
        const double la = norm(a), lb = norm(b);
        const double den = la * lb + dot(a, b);
        double th = den > 0 ? norm(cross(a, b)) / den : 1e6;
        th = (std::min)(1e6, (std::max)(1e-6, th));
        for(const auto& [w, l] : {std::make_pair(y, la), std::make_pair(z, lb)}) {
          // Uniform (Tutte) weights: each edge twice over its two faces, 0.5 per face.
          double wt = uniform ? 0.5 : th / (std::max)(l, tiny);
          if(!uniform && !factor.empty()) {
            const auto iw = factor.find(w);
            if(iw != factor.end())
              wt *= iw->second;
          }
          const Eigen::Index r = Eigen::Index(ix->second);
          trip.emplace_back(r, r, wt);
          auto iw = index.find(w);
          if(iw != index.end())
            trip.emplace_back(r, Eigen::Index(iw->second), -wt);
          else {
            const P2 q = frame(c, image[w]);
            rhs(r, 0) += wt * q[0];
            rhs(r, 1) += wt * q[1];
          }
        }
      }
    const Eigen::Index size = static_cast<Eigen::Index>(ni);
    Eigen::SparseMatrix<double> A(size, size);
    A.setFromTriplets(trip.begin(), trip.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> solver;
    solver.analyzePattern(A);
    solver.factorize(A);
    if(solver.info() != Eigen::Success)
      throw Polycube_map_error(Polycube_map_error_code::embedding_failed,
                               "the factorization of a patch of chart " + std::to_string(c) + " failed (" +
                                   std::to_string(ni) + " vertices)");
    const Eigen::MatrixXd X = solver.solve(rhs);
    if(solver.info() != Eigen::Success || !X.allFinite())
      throw Polycube_map_error(Polycube_map_error_code::embedding_failed,
                               "the solve of a patch of chart " + std::to_string(c) + " failed");
    const auto fa = chart_frame_axes(out.charts[c].axis, out.charts[c].sign);
    for(std::size_t i = 0; i < ni; ++i) {
      P3 q{{0, 0, 0}};
      q[std::size_t(out.charts[c].axis)] = out.charts[c].coordinate;
      q[std::size_t(fa[0])] = X(Eigen::Index(i), 0);
      q[std::size_t(fa[1])] = X(Eigen::Index(i), 1);
      image[interior[i]] = q;
      placed[interior[i]] = true;
    }
    };
    auto positive_patch = [&]() {
      for(std::size_t f : faces) {
        const auto& t = m.faces[f];
        if(orient(frame(c, image[t[0]]), frame(c, image[t[1]]), frame(c, image[t[2]])) <= 0)
          return false;
      }
      return true;
    };
    // Mean-value weights of nearly degenerate source triangles can make the solve inaccurate:
    // if a triangle of the patch is not exactly positive, solve again with uniform weights.
    for(int attempt = 0; attempt < 2; ++attempt) {
    const bool uniform = attempt == 1;
    solve(uniform);
    if(positive_patch()) {
      if(!uniform)
        reweight_by_stretch(c, p, faces, interior, factor, solve, positive_patch);
      break;
    }
    if(std::getenv("PCP_MAP_DEBUG")) {
      std::set<std::size_t> vs;
      std::size_t bad = 0, interior_edges2 = 0;
      for(std::size_t f : faces) {
        for(std::size_t v : m.faces[f])
          vs.insert(v);
        const auto& t = m.faces[f];
        if(orient(frame(c, image[t[0]]), frame(c, image[t[1]]), frame(c, image[t[2]])) <= 0)
          ++bad;
        for(int k = 0; k < 3; ++k)
          if(face_piece_[m.face_of(t[std::size_t((k + 1) % 3)], t[std::size_t(k)])] == p)
            ++interior_edges2;
      }
      const long E = long(interior_edges2 / 2 + next.size());
      std::cerr << "patch " << p << " of chart " << c << " [" << umin << "," << umax << "]x[" << vmin << "," << vmax << "] ("
                << (uniform ? "uniform" : "mean value") << "): " << faces.size()
                << " faces, " << bad << " not positive, euler " << long(vs.size()) - E + long(faces.size())
                << ", boundary " << next.size() << ", interior " << ni << "\n";
      int shown = 0;
      for(std::size_t f : faces) {
        const auto& t = m.faces[f];
        if(orient(frame(c, image[t[0]]), frame(c, image[t[1]]), frame(c, image[t[2]])) > 0 || ++shown > 3)
          continue;
        std::cerr << "  face " << f << ":";
        for(std::size_t v : t) {
          const P2 q = frame(c, image[v]);
          std::cerr << " v" << v << (next.count(v) ? "[B" + std::to_string(on_side(q)) + "]" : "[I]") << "(" << q[0] << ","
                    << q[1] << ") nb:";
          if(v < neighbors_.size())
            for(std::size_t w : neighbors_[v])
              std::cerr << (next.count(w) ? "B" : "I");
        }
        std::cerr << "\n";
      }
    }
    }
  }
};

} // namespace polycube_map
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_POLYCUBE_MAP_MAP_BUILDER_H
