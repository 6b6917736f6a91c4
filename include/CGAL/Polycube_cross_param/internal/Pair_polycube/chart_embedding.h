// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Machinery of Cross_map.h: the piecewise-affine map between two chart polygons with the same
// combinatorics, on the triangulation of the source polygon by the source map's image triangles:
// boundary by arc length on every side between matched corners, interior by mean-value weights.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_CHART_EMBEDDING_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_CHART_EMBEDDING_H

#include <CGAL/Polycube_cross_param/Polycube_map_certificate.h>
#include <CGAL/Polycube_cross_param/internal/Pair_polycube/chart_map.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <cmath>
#include <cstddef>
#include <map>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {
namespace pair_polycube {

struct Chart_embedding
{
  std::unordered_map<std::size_t, P2> uv; // vertex of the source map -> point of the target polygon
  bool solved = false;
  std::size_t flipped = 0;      // image triangles without exactly positive orientation
  std::size_t bad_boundary = 0; // boundary edges not running forward along a target side, +1 if not once around
  bool one_to_one() const { return solved && flipped == 0 && bad_boundary == 0; }
};

// The source polygon `from` and the target polygon `to` with `rotation` (corner i -> i + rotation).
inline Chart_embedding embed_chart(const Polycube_map_image& image, std::size_t chart, const std::vector<P2>& from,
                                   const std::vector<P2>& to, std::size_t rotation, double /* tolerance: the checks are exact */)
{
  Chart_embedding r;
  const std::size_t n = from.size();
  if(n < 3 || to.size() != n)
    return r;
  std::unordered_map<std::size_t, P2> q;
  std::map<std::pair<std::size_t, std::size_t>, int> edge_count;
  std::vector<std::size_t> tris;
  for(std::size_t t = 0; t < image.triangles.size(); ++t) {
    if(image.triangle_chart[t] != chart)
      continue;
    tris.push_back(t);
    for(int k = 0; k < 3; ++k) {
      const std::size_t a = image.triangles[t][std::size_t(k)], b = image.triangles[t][std::size_t((k + 1) % 3)];
      q[a] = image.triangle_coordinates[t][std::size_t(k)];
      ++edge_count[{std::min(a, b), std::max(a, b)}];
    }
  }
  if(tris.empty())
    return r;
  std::unordered_map<std::size_t, bool> boundary;
  for(const auto& e : edge_count)
    if(e.second == 1)
      boundary[e.first.first] = boundary[e.first.second] = true;
  // Boundary vertices: on the side of the source polygon nearest to them, by arc length.
  for(const auto& bv : boundary) {
    const P2& p = q[bv.first];
    double best = std::numeric_limits<double>::infinity();
    P2 image_point = p;
    for(std::size_t i = 0; i < n; ++i) {
      const P2& a = from[i];
      const P2& b = from[(i + 1) % n];
      const double dx = b[0] - a[0], dy = b[1] - a[1];
      const double l2 = dx * dx + dy * dy;
      double t = l2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2 : 0.0;
      t = std::min(1.0, std::max(0.0, t));
      const double ex = a[0] + t * dx - p[0], ey = a[1] + t * dy - p[1];
      const double d = ex * ex + ey * ey;
      if(d < best) {
        best = d;
        const P2& A = to[(i + rotation) % n];
        const P2& B = to[(i + 1 + rotation) % n];
        // The corners exactly (the exact side checks below compare coordinates).
        image_point = t <= 0 ? A : (t >= 1 ? B : P2{{A[0] + t * (B[0] - A[0]), A[1] + t * (B[1] - A[1])}});
      }
    }
    r.uv[bv.first] = image_point;
  }
  // Interior: mean-value weights in the source polygon's coordinates.
  std::unordered_map<std::size_t, int> index;
  for(const auto& v : q)
    if(!boundary.count(v.first))
      index.emplace(v.first, int(index.size()));
  const int m = int(index.size());
  if(m > 0) {
    std::vector<std::map<std::size_t, double>> w(static_cast<std::size_t>(m));
    for(std::size_t t : tris)
      for(int k = 0; k < 3; ++k) {
        const std::size_t a = image.triangles[t][std::size_t(k)];
        const auto it = index.find(a);
        if(it == index.end())
          continue;
        const std::size_t b = image.triangles[t][std::size_t((k + 1) % 3)];
        const std::size_t c = image.triangles[t][std::size_t((k + 2) % 3)];
        const P2 &pa = q[a], &pb = q[b], &pc = q[c];
        const double ux = pb[0] - pa[0], uy = pb[1] - pa[1], vx = pc[0] - pa[0], vy = pc[1] - pa[1];
        const double lu = std::sqrt(ux * ux + uy * uy), lv = std::sqrt(vx * vx + vy * vy);
        if(!(lu > 0) || !(lv > 0))
          continue;
        const double cosang = std::max(-1.0, std::min(1.0, (ux * vx + uy * vy) / (lu * lv)));
        const double th = std::tan(0.5 * std::acos(cosang));
        w[std::size_t(it->second)][b] += th / lu;
        w[std::size_t(it->second)][c] += th / lv;
      }
    Eigen::SparseMatrix<double> A(m, m);
    std::vector<Eigen::Triplet<double>> trip;
    Eigen::VectorXd bx = Eigen::VectorXd::Zero(m), by = Eigen::VectorXd::Zero(m);
    for(const auto& iv : index) {
      const int i = iv.second;
      double sum = 0;
      for(const auto& nw : w[std::size_t(i)]) {
        sum += nw.second;
        const auto jt = index.find(nw.first);
        if(jt != index.end())
          trip.emplace_back(i, jt->second, -nw.second);
        else {
          const P2& u = r.uv[nw.first];
          bx[i] += nw.second * u[0];
          by[i] += nw.second * u[1];
        }
      }
      trip.emplace_back(i, i, sum > 0 ? sum : 1.0);
    }
    A.setFromTriplets(trip.begin(), trip.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> solver;
    solver.compute(A);
    if(solver.info() != Eigen::Success)
      return r;
    const Eigen::VectorXd x = solver.solve(bx), y = solver.solve(by);
    if(solver.info() != Eigen::Success)
      return r;
    for(const auto& iv : index)
      r.uv[iv.first] = {{x[iv.second], y[iv.second]}};
  }
  // Exact check (filtered exact predicates on the double coordinates, as the polycube map
  // certificate does): every image triangle strictly positive, and every boundary edge of the
  // chart (directed as in its triangle) running forward along one side of the target polygon, the
  // sides covered once in total. Positive triangles with the boundary once around the polygon
  // make the piecewise-affine map one-to-one onto the polygon (argument principle).
  using EK = Exact_predicates_inexact_constructions_kernel;
  auto pt = [&](std::size_t v) {
    const P2& a = r.uv[v];
    return EK::Point_2(a[0], a[1]);
  };
  for(std::size_t t : tris)
    if(CGAL::orientation(pt(image.triangles[t][0]), pt(image.triangles[t][1]), pt(image.triangles[t][2])) !=
       CGAL::LEFT_TURN)
      ++r.flipped;
  double covered = 0, perimeter = 0;
  for(std::size_t i = 0; i < n; ++i)
    perimeter += std::abs(to[(i + 1) % n][0] - to[i][0]) + std::abs(to[(i + 1) % n][1] - to[i][1]);
  for(std::size_t t : tris)
    for(int k = 0; k < 3; ++k) {
      const std::size_t a = image.triangles[t][std::size_t(k)], b = image.triangles[t][std::size_t((k + 1) % 3)];
      if(edge_count[{std::min(a, b), std::max(a, b)}] != 1)
        continue;
      const P2 &pa = r.uv[a], &pb = r.uv[b];
      bool on_side = false;
      for(std::size_t i = 0; i < n && !on_side; ++i) {
        const P2& A = to[i];
        const P2& B = to[(i + 1) % n];
        const int axis = A[0] == B[0] ? 1 : 0; // the coordinate that varies along the side
        const int fixed = 1 - axis;
        if(A[std::size_t(fixed)] != B[std::size_t(fixed)] || pa[std::size_t(fixed)] != A[std::size_t(fixed)] ||
           pb[std::size_t(fixed)] != A[std::size_t(fixed)])
          continue;
        const double lo = std::min(A[std::size_t(axis)], B[std::size_t(axis)]);
        const double hi = std::max(A[std::size_t(axis)], B[std::size_t(axis)]);
        const double x = pa[std::size_t(axis)], y = pb[std::size_t(axis)];
        if(x < lo || x > hi || y < lo || y > hi)
          continue;
        const bool forward = B[std::size_t(axis)] > A[std::size_t(axis)] ? y > x : y < x;
        if(forward) {
          on_side = true;
          covered += std::abs(y - x);
        }
      }
      if(!on_side)
        ++r.bad_boundary;
    }
  if(!(std::abs(covered - perimeter) <= 1e-6 * perimeter))
    ++r.bad_boundary;
  r.solved = true;
  return r;
}

} // namespace pair_polycube
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_CHART_EMBEDDING_H
