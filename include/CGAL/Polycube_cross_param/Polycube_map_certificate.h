// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The bijectivity certificate of a piecewise-linear map from a closed triangle mesh onto a
// polycube surface (ALGORITHM.md section 3, step 5): exact orientation of every image triangle in
// the plane of its chart, exact unfolding transitions across polycube edges, the boundary of every
// chart mapped once around its polygon, and the covering degree by area.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_MAP_CERTIFICATE_H
#define CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_MAP_CERTIFICATE_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief returns the two coordinate axes of the plane frame of a chart with a given normal.

The frame of a chart of normal \f$s\,e_a\f$ is \f$(u, v) = (x_{a+1}, x_{a+2})\f$ (indices mod 3)
for \f$s = +1\f$ and \f$(x_{a+2}, x_{a+1})\f$ for \f$s = -1\f$, so that counterclockwise in the frame
is counterclockwise seen from outside the polycube (from the side the normal points to).
\param axis the normal axis (0, 1, 2)
\param sign the normal sign (+1 or -1)
\return the axes of \f$u\f$ and \f$v\f$
*/
inline std::array<int, 2> chart_frame_axes(int axis, int sign)
{
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  return sign > 0 ? std::array<int, 2>{{a1, a2}} : std::array<int, 2>{{a2, a1}};
}

/*!
\brief One chart of a polycube in the certificate's input: the plane it lies in and its polygon.
*/
struct Polycube_chart_plane
{
  int axis = 0;            ///< the normal axis (0 = X, 1 = Y, 2 = Z)
  int sign = 1;            ///< the normal sign (+1 or -1, outward)
  double coordinate = 0;   ///< the plane is \f$x_{axis} = coordinate\f$
  /// The polygon of the chart in its frame (`chart_frame_axes()`), counterclockwise: its corners
  /// (every point where the boundary meets another chart change, flat ones included).
  std::vector<std::array<double, 2>> polygon;
};

/*!
\brief A piecewise-linear map from a triangle mesh onto a polycube surface, as the certificate reads it.

Every triangle lies in the plane of one chart and gives the coordinates of its three vertices in
that chart's frame. A vertex shared by triangles of several charts (a vertex on a polycube edge or
corner) must have the same position in space in all of them.
*/
struct Polycube_map_image
{
  /// The charts of the polycube.
  std::vector<Polycube_chart_plane> charts;
  /// The vertices of every triangle (counterclockwise seen from outside the source mesh).
  std::vector<std::array<std::size_t, 3>> triangles;
  /// The chart of every triangle.
  std::vector<std::size_t> triangle_chart;
  /// The images of the vertices of every triangle, in the frame of its chart.
  std::vector<std::array<std::array<double, 2>, 3>> triangle_coordinates;
};

/*!
\brief The verdict of the bijectivity certificate, with a count per kind of defect.

The map is certified bijective when every count is zero and the covering degree is within 0.5 of
1. The argument: inside a chart, every image triangle is exactly positively oriented and the chart
(a disk) has its boundary mapped monotonically once around the chart polygon, so the chart is
mapped one-to-one onto its polygon (argument principle); the charts are glued along their
polygon sides with exactly equal positions in space, and the unfolding across every polycube edge
(a quarter-turn about the edge, composed in exact rational arithmetic) puts the two triangles of
every edge on opposite sides of it.
*/
struct Polycube_map_certificate
{
  bool bijective = false;               ///< whether the map is certified one-to-one and onto
  std::size_t triangles = 0;            ///< number of triangles checked
  std::size_t flipped = 0;              ///< triangles with exactly negative orientation in their chart
  std::size_t degenerate = 0;           ///< triangles with exactly zero area in their chart
  std::size_t open_edges = 0;           ///< directed edges without an opposite edge (mesh not closed or not manifold)
  std::size_t inconsistent_vertices = 0; ///< vertices with different positions in space in different triangles
  std::size_t bad_transitions = 0;      ///< edges whose two triangles, unfolded exactly into one plane, are not on opposite sides
  std::size_t bad_boundary_edges = 0;   ///< chart boundary edges not on a polygon side, or running against it
  std::size_t charts_not_covered = 0;   ///< charts not a disk, or whose boundary does not cover their polygon exactly once
  std::size_t missing_corners = 0;      ///< polygon corners that are not the image of a mesh vertex
  /// Total image area over total polygon area (1 for a map of degree 1).
  double degree = 0;
  /// The first problem found, in words ("" when bijective).
  std::string message;
};

/// \cond SKIP_IN_MANUAL
namespace internal {
namespace polycube_map {

inline std::uint64_t edge_key(std::size_t a, std::size_t b) { return (std::uint64_t(a) << 32) | std::uint64_t(b); }

inline std::array<double, 3> to_space(const Polycube_chart_plane& c, const std::array<double, 2>& q)
{
  std::array<double, 3> p{{0, 0, 0}};
  const std::array<int, 2> f = chart_frame_axes(c.axis, c.sign);
  p[std::size_t(c.axis)] = c.coordinate;
  p[std::size_t(f[0])] = q[0];
  p[std::size_t(f[1])] = q[1];
  return p;
}

// Exact orientation of three points given with rational coordinates.
inline int orientation_q(const std::array<Exact_rational, 2>& a, const std::array<Exact_rational, 2>& b,
                         const std::array<Exact_rational, 2>& c)
{
  const Exact_rational d = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  return d > 0 ? 1 : (d < 0 ? -1 : 0);
}

// The image of a point of chart B (in space) unfolded into the frame of chart A about their common
// edge: the quarter turn about the edge line that takes B's normal to A's, in exact arithmetic.
inline std::array<Exact_rational, 2> unfold_into(const Polycube_chart_plane& A, const Polycube_chart_plane& B,
                                                  const std::array<double, 3>& p)
{
  const std::size_t aA = std::size_t(A.axis), aB = std::size_t(B.axis);
  const std::size_t c = 3 - aA - aB;
  std::array<Exact_rational, 3> q;
  q[aA] = Exact_rational(A.coordinate);
  // p'_aB = X_B - s_B s_A (p_aA - X_A)
  q[aB] = Exact_rational(B.coordinate) -
          Exact_rational(B.sign * A.sign) * (Exact_rational(p[aA]) - Exact_rational(A.coordinate));
  q[c] = Exact_rational(p[c]);
  const std::array<int, 2> f = chart_frame_axes(A.axis, A.sign);
  return {{q[std::size_t(f[0])], q[std::size_t(f[1])]}};
}

} // namespace polycube_map
} // namespace internal
/// \endcond

/*!
\brief certifies that a piecewise-linear map from a closed triangle mesh onto a polycube surface
is one-to-one and onto, with exact predicates.

Checks (each counted in the result): every triangle exactly positively oriented in its chart
(`CGAL::orientation` on the double coordinates, exact with the filtered predicates of
`Exact_predicates_inexact_constructions_kernel`); every directed edge has its opposite; every vertex
has one position in space; inside a chart, the two triangles of an edge give its ends the same
coordinates; across charts, the triangle of the other chart unfolded exactly into this chart's
plane (quarter turn about the polycube edge, in `CGAL::Exact_rational`) lies on the other side of
the edge; every chart's triangles form a disk whose boundary edges tile each side of the chart
polygon exactly once, in the counterclockwise direction; every polygon corner is the image of a
mesh vertex; and the covering degree (image area over polygon area) is within 0.5 of 1. It never
relies on `CGAL::Surface_mesh_parameterization::is_one_to_one_mapping()`.
\param image the map
\return the verdict and the counts
*/
inline Polycube_map_certificate certify_polycube_map(const Polycube_map_image& image)
{
  using namespace internal::polycube_map;
  using K = Exact_predicates_inexact_constructions_kernel;
  using P2 = K::Point_2;
  Polycube_map_certificate r;
  const std::size_t nt = image.triangles.size();
  r.triangles = nt;
  auto note = [&](const std::string& m) {
    if(r.message.empty())
      r.message = m;
  };
  if(image.triangle_chart.size() != nt || image.triangle_coordinates.size() != nt) {
    r.message = "the image has " + std::to_string(nt) + " triangles but " + std::to_string(image.triangle_chart.size()) +
                " charts and " + std::to_string(image.triangle_coordinates.size()) + " coordinate triples";
    return r;
  }
  for(std::size_t t = 0; t < nt; ++t)
    if(image.triangle_chart[t] >= image.charts.size()) {
      r.message = "triangle " + std::to_string(t) + " has no valid chart";
      return r;
    }

  // 1. Orientation of every triangle, exactly.
  double image_area = 0;
  for(std::size_t t = 0; t < nt; ++t) {
    const auto& q = image.triangle_coordinates[t];
    const CGAL::Orientation o = CGAL::orientation(P2(q[0][0], q[0][1]), P2(q[1][0], q[1][1]), P2(q[2][0], q[2][1]));
    if(o == CGAL::NEGATIVE) {
      ++r.flipped;
      note("triangle " + std::to_string(t) + " is flipped in chart " + std::to_string(image.triangle_chart[t]));
    } else if(o == CGAL::COLLINEAR) {
      ++r.degenerate;
      note("triangle " + std::to_string(t) + " is degenerate (zero area) in chart " +
           std::to_string(image.triangle_chart[t]));
    }
    image_area += 0.5 * ((q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[1][1] - q[0][1]) * (q[2][0] - q[0][0]));
  }

  // 2. One position in space per vertex.
  std::unordered_map<std::size_t, std::array<double, 3>> position;
  for(std::size_t t = 0; t < nt; ++t)
    for(int k = 0; k < 3; ++k) {
      const std::array<double, 3> p = to_space(image.charts[image.triangle_chart[t]], image.triangle_coordinates[t][k]);
      auto it = position.emplace(image.triangles[t][k], p);
      if(!it.second && it.first->second != p) {
        ++r.inconsistent_vertices;
        note("vertex " + std::to_string(image.triangles[t][k]) + " has two different images");
      }
    }

  // 3. Edges: opposite edge present; same coordinates inside a chart; exact unfolding across charts.
  std::unordered_map<std::uint64_t, std::pair<std::size_t, int>> directed;
  directed.reserve(3 * nt);
  for(std::size_t t = 0; t < nt; ++t)
    for(int k = 0; k < 3; ++k) {
      const std::uint64_t key = edge_key(image.triangles[t][k], image.triangles[t][(k + 1) % 3]);
      if(!directed.emplace(key, std::make_pair(t, k)).second) {
        ++r.open_edges;
        note("directed edge " + std::to_string(image.triangles[t][k]) + "-" +
             std::to_string(image.triangles[t][(k + 1) % 3]) + " is used twice (non-manifold or badly oriented)");
      }
    }
  // Per chart: its boundary directed edges (the opposite edge is in another chart).
  std::vector<std::vector<std::pair<std::size_t, int>>> chart_boundary(image.charts.size());
  for(const auto& e : directed) {
    const std::size_t t = e.second.first;
    const int k = e.second.second;
    const std::size_t a = image.triangles[t][k], b = image.triangles[t][(k + 1) % 3];
    auto o = directed.find(edge_key(b, a));
    if(o == directed.end()) {
      ++r.open_edges;
      note("edge " + std::to_string(a) + "-" + std::to_string(b) + " has no opposite edge");
      continue;
    }
    const std::size_t u = o->second.first;
    const int l = o->second.second;
    const std::size_t ct = image.triangle_chart[t], cu = image.triangle_chart[u];
    const auto& qt = image.triangle_coordinates[t];
    const auto& qu = image.triangle_coordinates[u];
    if(ct == cu) {
      if(qt[k] != qu[(l + 1) % 3] || qt[(k + 1) % 3] != qu[l]) {
        ++r.bad_transitions;
        note("edge " + std::to_string(a) + "-" + std::to_string(b) + " has different coordinates in its two triangles");
      }
      continue;
    }
    chart_boundary[ct].push_back(e.second);
    if(a > b)
      continue; // the transition of each edge once
    const Polycube_chart_plane& A = image.charts[ct];
    const Polycube_chart_plane& B = image.charts[cu];
    if(A.axis == B.axis) {
      ++r.bad_transitions;
      note("edge " + std::to_string(a) + "-" + std::to_string(b) + " joins two charts of the same axis");
      continue;
    }
    auto exact = [](const std::array<double, 2>& q) { return std::array<Exact_rational, 2>{{Exact_rational(q[0]), Exact_rational(q[1])}}; };
    const auto ea = exact(qt[k]), eb = exact(qt[(k + 1) % 3]), ec = exact(qt[(k + 2) % 3]);
    const auto ua = unfold_into(A, B, to_space(B, qu[(l + 1) % 3]));
    const auto ub = unfold_into(A, B, to_space(B, qu[l]));
    const auto ud = unfold_into(A, B, to_space(B, qu[(l + 2) % 3]));
    if(ua != ea || ub != eb || orientation_q(ea, eb, ec) <= 0 || orientation_q(ea, eb, ud) >= 0) {
      ++r.bad_transitions;
      note("across the polycube edge at " + std::to_string(a) + "-" + std::to_string(b) +
           " the two triangles do not unfold to opposite sides");
    }
  }

  // 4. Every chart: a disk whose boundary tiles its polygon once, counterclockwise.
  double polycube_area = 0;
  std::vector<std::size_t> chart_triangles(image.charts.size(), 0);
  for(std::size_t t = 0; t < nt; ++t)
    ++chart_triangles[image.triangle_chart[t]];
  for(std::size_t c = 0; c < image.charts.size(); ++c) {
    const auto& poly = image.charts[c].polygon;
    const std::size_t n = poly.size();
    double area = 0;
    for(std::size_t i = 0; i < n; ++i)
      area += 0.5 * (poly[i][0] * poly[(i + 1) % n][1] - poly[(i + 1) % n][0] * poly[i][1]);
    polycube_area += area;
    if(n < 4 || chart_triangles[c] == 0) {
      ++r.charts_not_covered;
      note("chart " + std::to_string(c) + " has " + std::to_string(n) + " polygon corners and " +
           std::to_string(chart_triangles[c]) + " triangles");
      continue;
    }
    // Sides must be axis-aligned in the frame and of positive length.
    bool sides_ok = true;
    for(std::size_t i = 0; i < n; ++i) {
      const auto& p = poly[i];
      const auto& q = poly[(i + 1) % n];
      if(!((p[0] == q[0]) != (p[1] == q[1])))
        sides_ok = false;
    }
    if(!sides_ok) {
      ++r.charts_not_covered;
      note("chart " + std::to_string(c) + " has a polygon side that is not axis-aligned or has no length");
      continue;
    }
    // Tile each side with the boundary edges lying on it.
    std::vector<std::vector<std::pair<double, double>>> on_side(n);
    for(const auto& he : chart_boundary[c]) {
      const auto& q = image.triangle_coordinates[he.first];
      const auto& pa = q[he.second];
      const auto& pb = q[(he.second + 1) % 3];
      bool placed = false;
      for(std::size_t i = 0; i < n && !placed; ++i) {
        const auto& s0 = poly[i];
        const auto& s1 = poly[(i + 1) % n];
        const int along = (s0[0] == s1[0]) ? 1 : 0; // the varying coordinate
        const int fixed = 1 - along;
        if(pa[fixed] != s0[fixed] || pb[fixed] != s0[fixed])
          continue;
        const double lo = (std::min)(s0[along], s1[along]), hi = (std::max)(s0[along], s1[along]);
        if(pa[along] < lo || pa[along] > hi || pb[along] < lo || pb[along] > hi)
          continue;
        const double dir = (s1[along] > s0[along]) ? 1.0 : -1.0;
        const double ta = dir * (pa[along] - s0[along]), tb = dir * (pb[along] - s0[along]);
        if(!(tb > ta))
          continue;
        on_side[i].emplace_back(ta, tb);
        placed = true;
      }
      if(!placed) {
        ++r.bad_boundary_edges;
        note("a boundary edge of chart " + std::to_string(c) + " is not on a side of its polygon");
      }
    }
    bool tiled = true;
    for(std::size_t i = 0; i < n; ++i) {
      const auto& s0 = poly[i];
      const auto& s1 = poly[(i + 1) % n];
      const int along = (s0[0] == s1[0]) ? 1 : 0;
      const double length = std::abs(s1[along] - s0[along]);
      auto& iv = on_side[i];
      std::sort(iv.begin(), iv.end());
      double at = 0;
      for(const auto& x : iv) {
        if(x.first != at)
          tiled = false;
        at = x.second;
      }
      // The end is compared in the side's own coordinate to avoid rounding of the length.
      const double dir = (s1[along] > s0[along]) ? 1.0 : -1.0;
      if(iv.empty() || at != dir * (s1[along] - s0[along]) || !(length > 0))
        tiled = false;
    }
    // The chart is a disk: V - E + F = 1 over its triangles, and one boundary loop.
    std::map<std::size_t, int> verts;
    std::size_t edges2 = 0;
    for(std::size_t t = 0; t < nt; ++t)
      if(image.triangle_chart[t] == c)
        for(int k = 0; k < 3; ++k)
          verts[image.triangles[t][k]] = 1;
    for(std::size_t t = 0; t < nt; ++t)
      if(image.triangle_chart[t] == c)
        edges2 += 3;
    const std::size_t boundary_edges = chart_boundary[c].size();
    const long E = long((edges2 - boundary_edges) / 2 + boundary_edges);
    const long euler = long(verts.size()) - E + long(chart_triangles[c]);
    std::map<std::size_t, std::size_t> next;
    bool simple = true;
    for(const auto& he : chart_boundary[c]) {
      const auto& tri = image.triangles[he.first];
      if(!next.emplace(tri[he.second], tri[(he.second + 1) % 3]).second)
        simple = false;
    }
    std::size_t loop = 0;
    if(simple && !next.empty()) {
      std::size_t v = next.begin()->first;
      do {
        auto it = next.find(v);
        if(it == next.end()) {
          simple = false;
          break;
        }
        v = it->second;
        ++loop;
      } while(v != next.begin()->first && loop <= next.size());
      if(loop != next.size())
        simple = false;
    }
    if(!tiled || !simple || euler != 1) {
      ++r.charts_not_covered;
      note("chart " + std::to_string(c) + (euler != 1 ? " is not a disk" : "") +
           (!simple ? " has a boundary that is not one simple loop" : "") +
           (!tiled ? " does not have its polygon boundary covered exactly once" : ""));
    }
    // Every polygon corner is the image of a vertex.
    for(const auto& p : poly) {
      bool found = false;
      for(std::size_t t = 0; t < nt && !found; ++t)
        if(image.triangle_chart[t] == c)
          for(int k = 0; k < 3; ++k)
            if(image.triangle_coordinates[t][k] == p)
              found = true;
      if(!found) {
        ++r.missing_corners;
        note("a corner of chart " + std::to_string(c) + " is not the image of a mesh vertex");
      }
    }
  }
  r.degree = polycube_area > 0 ? image_area / polycube_area : 0;
  if(!(std::abs(r.degree - 1) < 0.5))
    note("covering degree " + std::to_string(r.degree) + " is not 1");
  r.bijective = r.flipped == 0 && r.degenerate == 0 && r.open_edges == 0 && r.inconsistent_vertices == 0 &&
                r.bad_transitions == 0 && r.bad_boundary_edges == 0 && r.charts_not_covered == 0 &&
                r.missing_corners == 0 && std::abs(r.degree - 1) < 0.5 && nt > 0;
  return r;
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_MAP_CERTIFICATE_H
