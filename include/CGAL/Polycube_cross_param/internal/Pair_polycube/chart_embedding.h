// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Machinery of Cross_map.h: the piecewise-affine map between two chart polygons with the same
// combinatorics, on the triangulation of the source polygon by the source map's image triangles:
// boundary by arc length on every side between matched corners, interior either by mean-value
// weights directly in the target polygon (embed_chart(): one-to-one for a convex target), or
// through a convex polygon (embed_chart_through_convex(): both chart triangulations mapped onto
// one regular n-gon by mean-value weights with the same corners, one-to-one by Floater's theorem
// for both, and the source's composed with the inverse of the target's).
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_CHART_EMBEDDING_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_CHART_EMBEDDING_H

#include <CGAL/Polycube_cross_param/Polycube_map_certificate.h>
#include <CGAL/Polycube_cross_param/internal/Pair_polycube/chart_map.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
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
  bool through_convex = false;  // the interior came from the composition through a convex polygon
  std::size_t untangle_moves = 0; // interior vertices moved by untangle_fixed_boundary()
  bool one_to_one() const { return solved && flipped == 0 && bad_boundary == 0; }
};

// The triangles of one chart of a polycube map image, with the chart coordinates of their
// vertices (ordered containers: the result does not depend on hashing).
struct Chart_triangles
{
  std::vector<std::size_t> tris;                               // indices into image.triangles
  std::map<std::size_t, P2> q;                                 // vertex -> chart coordinates
  std::map<std::pair<std::size_t, std::size_t>, int> edge_count; // undirected edge -> triangles
  std::map<std::size_t, bool> boundary;                        // vertices on the chart boundary
};

inline Chart_triangles chart_triangles(const Polycube_map_image& image, std::size_t chart)
{
  Chart_triangles c;
  for(std::size_t t = 0; t < image.triangles.size(); ++t) {
    if(image.triangle_chart[t] != chart)
      continue;
    c.tris.push_back(t);
    for(int k = 0; k < 3; ++k) {
      const std::size_t a = image.triangles[t][std::size_t(k)], b = image.triangles[t][std::size_t((k + 1) % 3)];
      c.q[a] = image.triangle_coordinates[t][std::size_t(k)];
      ++c.edge_count[{std::min(a, b), std::max(a, b)}];
    }
  }
  for(const auto& e : c.edge_count)
    if(e.second == 1)
      c.boundary[e.first.first] = c.boundary[e.first.second] = true;
  return c;
}

// The side of `poly` nearest to p and the parameter of p's projection on it (0 at corner i, 1 at corner i+1).
inline std::pair<std::size_t, double> side_parameter(const P2& p, const std::vector<P2>& poly)
{
  const std::size_t n = poly.size();
  double best = std::numeric_limits<double>::infinity();
  std::pair<std::size_t, double> r{0, 0.0};
  for(std::size_t i = 0; i < n; ++i) {
    const P2& a = poly[i];
    const P2& b = poly[(i + 1) % n];
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const double l2 = dx * dx + dy * dy;
    double t = l2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2 : 0.0;
    t = std::min(1.0, std::max(0.0, t));
    const double ex = a[0] + t * dx - p[0], ey = a[1] + t * dy - p[1];
    const double d = ex * ex + ey * ey;
    if(d < best) {
      best = d;
      r = {i, t};
    }
  }
  return r;
}

// The point at parameter t of the side from A to B (the corners exactly, and the fixed coordinate
// of an axis-parallel side exactly: A + 0 * t).
inline P2 point_on_side(const P2& A, const P2& B, double t)
{
  return t <= 0 ? A : (t >= 1 ? B : P2{{A[0] + t * (B[0] - A[0]), A[1] + t * (B[1] - A[1])}});
}

// The interior vertices of `c` by mean-value weights (computed in the chart coordinates `c.q`)
// from the boundary positions already in `uv`; false when the solve fails.
inline bool solve_mean_value(const Polycube_map_image& image, const Chart_triangles& c,
                             std::unordered_map<std::size_t, P2>& uv)
{
  std::map<std::size_t, int> index;
  for(const auto& v : c.q)
    if(!c.boundary.count(v.first))
      index.emplace(v.first, int(index.size()));
  const int m = int(index.size());
  if(m == 0)
    return true;
  std::vector<std::map<std::size_t, double>> w(static_cast<std::size_t>(m));
  for(std::size_t t : c.tris)
    for(int k = 0; k < 3; ++k) {
      const std::size_t a = image.triangles[t][std::size_t(k)];
      const auto it = index.find(a);
      if(it == index.end())
        continue;
      const std::size_t b = image.triangles[t][std::size_t((k + 1) % 3)];
      const std::size_t d = image.triangles[t][std::size_t((k + 2) % 3)];
      const P2 &pa = c.q.at(a), &pb = c.q.at(b), &pc = c.q.at(d);
      const double ux = pb[0] - pa[0], uy = pb[1] - pa[1], vx = pc[0] - pa[0], vy = pc[1] - pa[1];
      const double lu = std::sqrt(ux * ux + uy * uy), lv = std::sqrt(vx * vx + vy * vy);
      if(!(lu > 0) || !(lv > 0))
        continue;
      const double cosang = std::max(-1.0, std::min(1.0, (ux * vx + uy * vy) / (lu * lv)));
      const double th = std::tan(0.5 * std::acos(cosang));
      w[std::size_t(it->second)][b] += th / lu;
      w[std::size_t(it->second)][d] += th / lv;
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
        const P2& u = uv[nw.first];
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
    return false;
  const Eigen::VectorXd x = solver.solve(bx), y = solver.solve(by);
  if(solver.info() != Eigen::Success)
    return false;
  for(const auto& iv : index)
    uv[iv.first] = {{x[iv.second], y[iv.second]}};
  return true;
}

// Exact check (filtered exact predicates on the double coordinates, as the polycube map
// certificate does): every image triangle strictly positive, and every boundary edge of the
// chart (directed as in its triangle) running forward along one side of the target polygon, the
// sides covered once in total. Positive triangles with the boundary once around the polygon
// make the piecewise-affine map one-to-one onto the polygon (argument principle).
inline void certify_embedding(const Polycube_map_image& image, const Chart_triangles& c, const std::vector<P2>& to,
                              Chart_embedding& r)
{
  using EK = Exact_predicates_inexact_constructions_kernel;
  const std::size_t n = to.size();
  auto pt = [&](std::size_t v) {
    const P2& a = r.uv.at(v);
    return EK::Point_2(a[0], a[1]);
  };
  r.flipped = 0;
  r.bad_boundary = 0;
  for(std::size_t t : c.tris)
    if(CGAL::orientation(pt(image.triangles[t][0]), pt(image.triangles[t][1]), pt(image.triangles[t][2])) !=
       CGAL::LEFT_TURN)
      ++r.flipped;
  double covered = 0, perimeter = 0;
  for(std::size_t i = 0; i < n; ++i)
    perimeter += std::abs(to[(i + 1) % n][0] - to[i][0]) + std::abs(to[(i + 1) % n][1] - to[i][1]);
  for(std::size_t t : c.tris)
    for(int k = 0; k < 3; ++k) {
      const std::size_t a = image.triangles[t][std::size_t(k)], b = image.triangles[t][std::size_t((k + 1) % 3)];
      if(c.edge_count.at({std::min(a, b), std::max(a, b)}) != 1)
        continue;
      const P2 &pa = r.uv.at(a), &pb = r.uv.at(b);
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
}

// The point deepest inside the kernel of a vertex's link: the maximum over (x, y, t) of t subject
// to n_i . (x, y) - t >= c_i (unit normals n_i of the link edges, pointing inwards), by enumeration
// of the triples of active constraints (a link has a dozen edges at most in practice). Returns the
// depth t (negative when the kernel is empty) and the point in `x`.
inline double deepest_kernel_point(const std::vector<std::array<double, 3>>& h, P2& x)
{
  double best = -std::numeric_limits<double>::infinity();
  const std::size_t k = h.size();
  for(std::size_t i = 0; i < k; ++i)
    for(std::size_t j = i + 1; j < k; ++j)
      for(std::size_t l = j + 1; l < k; ++l) {
        // Solve n . p - t = c for the three rows (Cramer's rule).
        const std::array<const std::array<double, 3>*, 3> r{{&h[i], &h[j], &h[l]}};
        auto det3 = [](double a, double b, double c, double d, double e, double f, double g, double hh, double ii) {
          return a * (e * ii - f * hh) - b * (d * ii - f * g) + c * (d * hh - e * g);
        };
        const double D = det3((*r[0])[0], (*r[0])[1], -1, (*r[1])[0], (*r[1])[1], -1, (*r[2])[0], (*r[2])[1], -1);
        if(!(std::abs(D) > 1e-14))
          continue;
        const double Dx = det3((*r[0])[2], (*r[0])[1], -1, (*r[1])[2], (*r[1])[1], -1, (*r[2])[2], (*r[2])[1], -1);
        const double Dy = det3((*r[0])[0], (*r[0])[2], -1, (*r[1])[0], (*r[1])[2], -1, (*r[2])[0], (*r[2])[2], -1);
        const double Dt = det3((*r[0])[0], (*r[0])[1], (*r[0])[2], (*r[1])[0], (*r[1])[1], (*r[1])[2], (*r[2])[0],
                               (*r[2])[1], (*r[2])[2]);
        const P2 p{{Dx / D, Dy / D}};
        const double t = Dt / D;
        if(!(t > best))
          continue;
        bool feasible = true;
        for(std::size_t m = 0; m < k && feasible; ++m)
          feasible = h[m][0] * p[0] + h[m][1] * p[1] - t >= h[m][2] - 1e-12 * (1 + std::abs(h[m][2]));
        if(feasible) {
          best = t;
          x = p;
        }
      }
  return best;
}

// Untangles the interior of a chart embedding with its boundary fixed: every interior vertex of a
// triangle that is not exactly positive is moved to the deepest point of the kernel of its link
// (then all its triangles are positive) when that kernel is not empty; rounds until nothing moves.
// Returns the number of moves.
inline std::size_t untangle_fixed_boundary(const Polycube_map_image& image, const Chart_triangles& c,
                                           std::unordered_map<std::size_t, P2>& uv, std::size_t max_rounds = 50)
{
  using EK = Exact_predicates_inexact_constructions_kernel;
  std::map<std::size_t, std::vector<std::size_t>> around;
  for(std::size_t t : c.tris)
    for(std::size_t v : image.triangles[t])
      around[v].push_back(t);
  auto positive = [&](std::size_t t) {
    const auto& T = image.triangles[t];
    const P2 &a = uv.at(T[0]), &b = uv.at(T[1]), &d = uv.at(T[2]);
    return CGAL::orientation(EK::Point_2(a[0], a[1]), EK::Point_2(b[0], b[1]), EK::Point_2(d[0], d[1])) ==
           CGAL::LEFT_TURN;
  };
  std::size_t moves = 0;
  for(std::size_t round = 0; round < max_rounds; ++round) {
    std::vector<std::size_t> candidates;
    for(std::size_t t : c.tris)
      if(!positive(t))
        for(std::size_t v : image.triangles[t])
          if(!c.boundary.count(v))
            candidates.push_back(v);
    if(candidates.empty())
      break;
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    // Also the interior neighbours (their move can open the kernel of a stuck vertex).
    if(round % 2 == 1) {
      std::vector<std::size_t> more = candidates;
      for(std::size_t v : candidates)
        for(std::size_t t : around[v])
          for(std::size_t w : image.triangles[t])
            if(!c.boundary.count(w))
              more.push_back(w);
      std::sort(more.begin(), more.end());
      more.erase(std::unique(more.begin(), more.end()), more.end());
      candidates.swap(more);
    }
    std::size_t moved = 0;
    for(std::size_t v : candidates) {
      bool all_positive = true;
      std::vector<std::array<double, 3>> h;
      for(std::size_t t : around[v]) {
        all_positive = all_positive && positive(t);
        const auto& T = image.triangles[t];
        const int k = T[0] == v ? 0 : (T[1] == v ? 1 : 2);
        const P2& a = uv.at(T[std::size_t((k + 1) % 3)]);
        const P2& b = uv.at(T[std::size_t((k + 2) % 3)]);
        const double nx = -(b[1] - a[1]), ny = b[0] - a[0];
        const double l = std::sqrt(nx * nx + ny * ny);
        if(!(l > 0))
          continue;
        h.push_back({{nx / l, ny / l, (nx * a[0] + ny * a[1]) / l}});
      }
      if(all_positive || h.size() < 3)
        continue;
      P2 x = uv.at(v);
      if(!(deepest_kernel_point(h, x) > 0))
        continue;
      const P2 old = uv.at(v);
      uv[v] = x;
      bool ok = true;
      for(std::size_t t : around[v])
        ok = ok && positive(t);
      if(!ok)
        uv[v] = old;
      else {
        ++moved;
        ++moves;
      }
    }
    if(moved == 0 && round % 2 == 1)
      break;
  }
  return moves;
}

// The boundary vertices of `c` (on `from`) onto `to` by arc length on the matched sides.
inline void boundary_by_arc_length(const Chart_triangles& c, const std::vector<P2>& from, const std::vector<P2>& to,
                                   std::size_t rotation, std::unordered_map<std::size_t, P2>& uv)
{
  const std::size_t n = from.size();
  for(const auto& bv : c.boundary) {
    const std::pair<std::size_t, double> st = side_parameter(c.q.at(bv.first), from);
    uv[bv.first] = point_on_side(to[(st.first + rotation) % n], to[(st.first + 1 + rotation) % n], st.second);
  }
}

// The source polygon `from` and the target polygon `to` with `rotation` (corner i -> i + rotation):
// mean-value weights directly in the target polygon.
inline Chart_embedding embed_chart(const Polycube_map_image& image, std::size_t chart, const std::vector<P2>& from,
                                   const std::vector<P2>& to, std::size_t rotation, double /* tolerance: the checks are exact */)
{
  Chart_embedding r;
  const std::size_t n = from.size();
  if(n < 3 || to.size() != n)
    return r;
  const Chart_triangles c = chart_triangles(image, chart);
  if(c.tris.empty())
    return r;
  boundary_by_arc_length(c, from, to, rotation, r.uv);
  if(!solve_mean_value(image, c, r.uv))
    return r;
  certify_embedding(image, c, to, r);
  r.solved = true;
  return r;
}

// Point location among the triangles of a planar triangulation (a uniform grid of buckets).
class Triangle_locator
{
public:
  Triangle_locator(const std::vector<std::array<P2, 3>>& tris) : tris_(tris)
  {
    lo_ = {{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()}};
    P2 hi{{-lo_[0], -lo_[1]}};
    for(const auto& t : tris_)
      for(const P2& p : t)
        for(std::size_t a = 0; a < 2; ++a) {
          lo_[a] = std::min(lo_[a], p[a]);
          hi[a] = std::max(hi[a], p[a]);
        }
    g_ = std::max<std::size_t>(1, std::size_t(std::sqrt(double(tris_.size()))));
    for(std::size_t a = 0; a < 2; ++a)
      cell_[a] = std::max(hi[a] - lo_[a], 1e-300) / double(g_);
    buckets_.assign(g_ * g_, {});
    for(std::size_t k = 0; k < tris_.size(); ++k) {
      std::array<std::size_t, 2> c0{{g_, g_}}, c1{{0, 0}};
      for(const P2& p : tris_[k])
        for(std::size_t a = 0; a < 2; ++a) {
          c0[a] = std::min(c0[a], cell(p[a], a));
          c1[a] = std::max(c1[a], cell(p[a], a));
        }
      for(std::size_t i = c0[0]; i <= c1[0]; ++i)
        for(std::size_t j = c0[1]; j <= c1[1]; ++j)
          buckets_[i * g_ + j].push_back(k);
    }
  }

  // The triangle containing p (the one whose smallest barycentric coordinate is largest), and
  // the barycentric coordinates there (clamped to the triangle).
  std::size_t locate(const P2& p, std::array<double, 3>& bary) const
  {
    std::size_t best = std::size_t(-1);
    double best_min = -std::numeric_limits<double>::infinity();
    auto test = [&](std::size_t k) {
      std::array<double, 3> b;
      if(!barycentric(tris_[k], p, b))
        return;
      const double mn = std::min(b[0], std::min(b[1], b[2]));
      if(mn > best_min) {
        best_min = mn;
        best = k;
        bary = b;
      }
    };
    for(std::size_t k : buckets_[cell(p[0], 0) * g_ + cell(p[1], 1)])
      test(k);
    if(best_min < -1e-9) // outside every triangle of the bucket (rounding at the border): all
      for(std::size_t k = 0; k < tris_.size(); ++k)
        test(k);
    if(best != std::size_t(-1)) {
      double s = 0;
      for(double& x : bary)
        s += (x = std::max(0.0, x));
      for(double& x : bary)
        x = s > 0 ? x / s : 1.0 / 3;
    }
    return best;
  }

private:
  std::size_t cell(double x, std::size_t a) const
  {
    const double c = (x - lo_[a]) / cell_[a];
    return c <= 0 ? 0 : std::min(g_ - 1, std::size_t(c));
  }

  static bool barycentric(const std::array<P2, 3>& t, const P2& p, std::array<double, 3>& b)
  {
    const double d = (t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[2][0] - t[0][0]) * (t[1][1] - t[0][1]);
    if(!(std::abs(d) > 0))
      return false;
    b[1] = ((p[0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[2][0] - t[0][0]) * (p[1] - t[0][1])) / d;
    b[2] = ((t[1][0] - t[0][0]) * (p[1] - t[0][1]) - (p[0] - t[0][0]) * (t[1][1] - t[0][1])) / d;
    b[0] = 1 - b[1] - b[2];
    return true;
  }

  const std::vector<std::array<P2, 3>>& tris_;
  P2 lo_;
  std::array<double, 2> cell_{{1, 1}};
  std::size_t g_ = 1;
  std::vector<std::vector<std::size_t>> buckets_;
};

// The corner k of the regular n-gon (counterclockwise, unit circumradius).
inline P2 regular_corner(std::size_t k, std::size_t n)
{
  const double a = 2 * 3.14159265358979323846 * double(k % n) / double(n);
  return {{std::cos(a), std::sin(a)}};
}

// The triangulation `c` (chart polygon `poly`) onto the regular n-gon: corner i of `poly` to
// n-gon corner i - offset, sides by arc length, interior by mean-value weights; false when the
// solve fails.
inline bool chart_onto_regular_polygon(const Polycube_map_image& image, const Chart_triangles& c,
                                       const std::vector<P2>& poly, std::size_t offset,
                                       std::unordered_map<std::size_t, P2>& uv)
{
  const std::size_t n = poly.size();
  for(const auto& bv : c.boundary) {
    const std::pair<std::size_t, double> st = side_parameter(c.q.at(bv.first), poly);
    const std::size_t k = (st.first + n - offset % n) % n;
    uv[bv.first] = point_on_side(regular_corner(k, n), regular_corner(k + 1, n), st.second);
  }
  return solve_mean_value(image, c, uv);
}

// Phi on the chart `chart` of `from_image` (polygon `from`) onto the chart `to_chart` of
// `to_image` (polygon `to`, corner i of `from` -> corner i + rotation of `to`), through the regular
// n-gon: the source triangulation S and the target triangulation T both mapped onto it (Floater:
// one-to-one for both, the n-gon being convex and every triangulation a valid one of its
// polygon), every interior source vertex located in the image of T and carried back by the
// barycentric coordinates of its T-triangle; the boundary by arc length (as embed_chart()).
inline Chart_embedding embed_chart_through_convex(const Polycube_map_image& from_image, std::size_t chart,
                                                  const std::vector<P2>& from, const Polycube_map_image& to_image,
                                                  std::size_t to_chart, const std::vector<P2>& to, std::size_t rotation)
{
  Chart_embedding r;
  r.through_convex = true;
  const std::size_t n = from.size();
  if(n < 3 || to.size() != n)
    return r;
  const Chart_triangles cs = chart_triangles(from_image, chart);
  const Chart_triangles ct = chart_triangles(to_image, to_chart);
  if(cs.tris.empty() || ct.tris.empty())
    return r;
  std::unordered_map<std::size_t, P2> s_on, t_on;
  if(!chart_onto_regular_polygon(from_image, cs, from, 0, s_on) ||
     !chart_onto_regular_polygon(to_image, ct, to, rotation, t_on))
    return r;
  std::vector<std::array<P2, 3>> t_tris;
  std::vector<std::array<std::size_t, 3>> t_ids;
  for(std::size_t t : ct.tris) {
    std::array<P2, 3> tri;
    for(std::size_t k = 0; k < 3; ++k)
      tri[k] = t_on.at(to_image.triangles[t][k]);
    t_tris.push_back(tri);
    t_ids.push_back(to_image.triangles[t]);
  }
  const Triangle_locator locator(t_tris);
  boundary_by_arc_length(cs, from, to, rotation, r.uv);
  for(const auto& v : cs.q) {
    if(cs.boundary.count(v.first))
      continue;
    std::array<double, 3> b{{1.0 / 3, 1.0 / 3, 1.0 / 3}};
    const std::size_t k = locator.locate(s_on.at(v.first), b);
    if(k == std::size_t(-1))
      return r;
    P2 p{{0, 0}};
    for(std::size_t i = 0; i < 3; ++i) {
      const P2& x = ct.q.at(t_ids[k][i]);
      p[0] += b[i] * x[0];
      p[1] += b[i] * x[1];
    }
    r.uv[v.first] = p;
  }
  certify_embedding(from_image, cs, to, r);
  if(r.flipped > 0 && r.bad_boundary == 0) {
    r.untangle_moves = untangle_fixed_boundary(from_image, cs, r.uv);
    certify_embedding(from_image, cs, to, r);
  }
  r.solved = true;
  return r;
}

} // namespace pair_polycube
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_CHART_EMBEDDING_H
