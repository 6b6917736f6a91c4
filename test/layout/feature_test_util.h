// Feature pairs chosen on two meshes with a cross map, for the feature cross map tests and the
// layout_table benchmark: directional extremes (tips of feet, head, tail, ...).
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PCP_LAYOUT_FEATURE_TEST_UTIL_H
#define PCP_LAYOUT_FEATURE_TEST_UTIL_H

#include <CGAL/Polycube_cross_param/Alignment.h>
#include <CGAL/Polycube_cross_param/Cross_map.h>
#include <CGAL/Polycube_cross_param/Feature_pairs.h>

#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <set>
#include <vector>

namespace pcp_feature_test {

namespace PCP = CGAL::Polycube_cross_param;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

// The chart of every input face of a polycube map.
inline std::vector<std::size_t> chart_of_faces(const PCP::Polycube_map& m, std::size_t faces)
{
  std::vector<std::size_t> out(faces, std::size_t(-1));
  for(auto f : m.refined_mesh().faces()) {
    const std::size_t o = m.original_face(f);
    if(o < faces)
      out[o] = m.chart(f);
  }
  return out;
}

// The chart of a vertex when it and its one-ring lie inside one chart (else -1).
inline std::size_t inside_chart(const Mesh& m, const std::vector<std::size_t>& chart,
                                Mesh::Vertex_index v)
{
  std::size_t c = std::size_t(-1);
  for(auto w : CGAL::vertices_around_target(m.halfedge(v), m))
    for(auto f : CGAL::faces_around_target(m.halfedge(w), m)) {
      if(f == Mesh::null_face())
        return std::size_t(-1);
      const std::size_t x = chart.at(std::size_t(f));
      if(c != std::size_t(-1) && x != c)
        return std::size_t(-1);
      c = x;
    }
  return c;
}

// Up to n feature pairs on corresponding parts: for n directions spread on the sphere (a
// Fibonacci spiral), the source vertex farthest along it from the centroid, inside a chart with
// its one-ring, and the vertex of the aligned target farthest along it inside the corresponding
// chart of the shared structure (`Cross_map_result::source_to_target_chart`), so that the part
// (leg, head, tail...) is the same; directions without such a pair, or repeating a vertex, are
// skipped.
inline std::vector<PCP::Located_feature_pair<Mesh>>
extreme_features(const Mesh& source, const Mesh& target, const PCP::Affine_matrix& target_to_source,
                 const PCP::Cross_map_result& cm, std::size_t n)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<PCP::Located_feature_pair<Mesh>> out;
  std::array<std::vector<std::array<double, 3>>, 2> pts;
  for(auto v : source.vertices()) {
    const auto& p = source.point(v);
    pts[0].push_back({{p.x(), p.y(), p.z()}});
  }
  const auto& M = target_to_source;
  for(auto v : target.vertices()) {
    const auto& p = target.point(v);
    std::array<double, 3> q;
    for(int i = 0; i < 3; ++i)
      q[std::size_t(i)] = M[std::size_t(4 * i)] * p.x() + M[std::size_t(4 * i + 1)] * p.y() +
                          M[std::size_t(4 * i + 2)] * p.z() + M[std::size_t(4 * i + 3)];
    pts[1].push_back(q);
  }
  std::array<std::array<double, 3>, 2> centroid{};
  for(int k = 0; k < 2; ++k)
    for(const auto& p : pts[std::size_t(k)])
      for(int i = 0; i < 3; ++i)
        centroid[std::size_t(k)][std::size_t(i)] +=
            p[std::size_t(i)] / static_cast<double>(pts[std::size_t(k)].size());
  const std::array<std::vector<std::size_t>, 2> chart{
      {chart_of_faces(*cm.source_map, num_faces(source)),
       chart_of_faces(*cm.target_map, num_faces(target))}};
  std::array<std::vector<std::size_t>, 2> vchart;
  vchart[0].resize(num_vertices(source));
  vchart[1].resize(num_vertices(target));
  for(auto v : source.vertices())
    vchart[0][std::size_t(v)] = inside_chart(source, chart[0], v);
  for(auto v : target.vertices())
    vchart[1][std::size_t(v)] = inside_chart(target, chart[1], v);
  std::array<std::set<std::size_t>, 2> used;
  const double golden = 3.14159265358979323846 * (3 - std::sqrt(5.0));
  for(std::size_t j = 0; j < n; ++j) {
    const double z = 1 - (2 * static_cast<double>(j) + 1) / static_cast<double>(n);
    const double r = std::sqrt((std::max)(0.0, 1 - z * z));
    const double d[3] = {r * std::cos(golden * static_cast<double>(j)),
                         r * std::sin(golden * static_cast<double>(j)), z};
    auto along = [&](int k, std::size_t v) {
      double s = 0;
      for(int i = 0; i < 3; ++i)
        s += (pts[std::size_t(k)][v][std::size_t(i)] - centroid[std::size_t(k)][std::size_t(i)]) * d[i];
      return s;
    };
    std::size_t bs = std::size_t(-1), bt = std::size_t(-1);
    for(std::size_t v = 0; v < pts[0].size(); ++v)
      if(vchart[0][v] != std::size_t(-1) && (bs == std::size_t(-1) || along(0, v) > along(0, bs)))
        bs = v;
    if(bs == std::size_t(-1) || vchart[0][bs] >= cm.source_to_target_chart.size())
      continue;
    const std::size_t want = cm.source_to_target_chart[vchart[0][bs]];
    for(std::size_t v = 0; v < pts[1].size(); ++v)
      if(vchart[1][v] == want && (bt == std::size_t(-1) || along(1, v) > along(1, bt)))
        bt = v;
    if(bt == std::size_t(-1) || used[0].count(bs) || used[1].count(bt))
      continue;
    used[0].insert(bs);
    used[1].insert(bt);
    PCP::Located_feature_pair<Mesh> f;
    const auto vs = Mesh::Vertex_index(Mesh::size_type(bs));
    const auto vt = Mesh::Vertex_index(Mesh::size_type(bt));
    f.source = PMP::locate_vertex<double>(vs, source);
    f.target = PMP::locate_vertex<double>(vt, target);
    f.source_point = source.point(vs);
    f.target_point = target.point(vt);
    out.push_back(f);
  }
  return out;
}

} // namespace pcp_feature_test

#endif
