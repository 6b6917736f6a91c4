// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Machinery of Cross_map.h: the map between two chart polygons with the same combinatorics
// (separable, monotone piecewise-linear in each frame axis).
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_CHART_MAP_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_CHART_MAP_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {
namespace pair_polycube {

using P2 = std::array<double, 2>;

// A monotone piecewise-linear function of one variable through given breakpoints.
struct Monotone_1d
{
  std::vector<double> x, y;

  double operator()(double t) const
  {
    if(x.empty())
      return t;
    if(x.size() == 1)
      return y[0] + (t - x[0]);
    if(t <= x.front())
      return y.front() + (t - x.front()) * (y[1] - y[0]) / (x[1] - x[0]);
    if(t >= x.back()) {
      const std::size_t n = x.size();
      return y.back() + (t - x.back()) * (y[n - 1] - y[n - 2]) / (x[n - 1] - x[n - 2]);
    }
    const std::size_t i = std::size_t(std::upper_bound(x.begin(), x.end(), t) - x.begin());
    const double a = (t - x[i - 1]) / (x[i] - x[i - 1]);
    return y[i - 1] + a * (y[i] - y[i - 1]);
  }

  // The closest increasing function when the pairs are not the graph of one: values of equal x
  // averaged, then the least-squares non-decreasing fit (pool adjacent violators), then spread so
  // that it increases strictly (by 1e-3 of the range at least), keeping the first and last values.
  void build_tolerant(std::vector<std::pair<double, double>> pairs, double tol)
  {
    x.clear();
    y.clear();
    std::sort(pairs.begin(), pairs.end());
    std::vector<double> w;
    for(const auto& p : pairs) {
      if(!x.empty() && p.first - x.back() <= tol) {
        y.back() = (y.back() * w.back() + p.second) / (w.back() + 1);
        w.back() += 1;
        continue;
      }
      x.push_back(p.first);
      y.push_back(p.second);
      w.push_back(1);
    }
    // Pool adjacent violators.
    std::vector<double> bv, bw;
    std::vector<std::size_t> bn;
    for(std::size_t i = 0; i < y.size(); ++i) {
      bv.push_back(y[i]);
      bw.push_back(w[i]);
      bn.push_back(1);
      while(bv.size() > 1 && bv[bv.size() - 2] > bv.back()) {
        const std::size_t k = bv.size() - 1;
        bv[k - 1] = (bv[k - 1] * bw[k - 1] + bv[k] * bw[k]) / (bw[k - 1] + bw[k]);
        bw[k - 1] += bw[k];
        bn[k - 1] += bn[k];
        bv.pop_back();
        bw.pop_back();
        bn.pop_back();
      }
    }
    std::size_t i = 0;
    for(std::size_t b = 0; b < bv.size(); ++b)
      for(std::size_t k = 0; k < bn[b]; ++k)
        y[i++] = bv[b];
    if(y.size() < 2)
      return;
    const double lo = y.front(), hi = y.back();
    const double range = std::max(hi - lo, tol);
    const double eps = 1e-3 * range;
    for(std::size_t k = 1; k < y.size(); ++k)
      y[k] = std::max(y[k], y[k - 1] + eps);
    const double top = y.back();
    if(top > lo)
      for(double& v : y)
        v = lo + (v - lo) * (std::max(hi, lo + eps * double(y.size())) - lo) / (top - lo);
  }

  // Builds the function from pairs (x_i, y_i); false if the pairs are not the graph of a strictly
  // increasing function (equal x with different y, or the order of y not that of x).
  bool build(std::vector<std::pair<double, double>> pairs, double tol)
  {
    x.clear();
    y.clear();
    std::sort(pairs.begin(), pairs.end());
    bool ok = true;
    for(const auto& p : pairs) {
      if(!x.empty() && p.first - x.back() <= tol) {
        if(std::abs(p.second - y.back()) > tol)
          ok = false;
        continue;
      }
      if(!y.empty() && p.second - y.back() <= tol)
        ok = false;
      x.push_back(p.first);
      y.push_back(p.second);
    }
    return ok;
  }
};

inline int side_direction(const P2& a, const P2& b)
{
  const double du = b[0] - a[0], dv = b[1] - a[1];
  if(std::abs(du) >= std::abs(dv))
    return du > 0 ? 0 : 2;
  return dv > 0 ? 1 : 3;
}

// The map from one chart polygon to another: phi(u, v) = (fu(u), fv(v)).
struct Chart_polygon_map
{
  Monotone_1d fu, fv;
  bool one_to_one = false; // the polygons matched and both axis functions are strictly increasing
  bool matched = false;    // the polygons have the same sequence of side directions
  std::size_t rotation = 0; // corner i of the source polygon is corner i + rotation of the target

  P2 operator()(const P2& p) const { return {{fu(p[0]), fv(p[1])}}; }

  void build(const std::vector<P2>& from, const std::vector<P2>& to, double tol)
  {
    const std::size_t n = from.size();
    std::size_t best_r = 0;
    double best = std::numeric_limits<double>::infinity();
    if(n == to.size() && n >= 3) {
      std::vector<int> df(n), dt(n);
      for(std::size_t i = 0; i < n; ++i) {
        df[i] = side_direction(from[i], from[(i + 1) % n]);
        dt[i] = side_direction(to[i], to[(i + 1) % n]);
      }
      const auto nf = normalizer(from), nt = normalizer(to);
      for(std::size_t r = 0; r < n; ++r) {
        bool ok = true;
        for(std::size_t i = 0; i < n && ok; ++i)
          ok = df[i] == dt[(i + r) % n];
        if(!ok)
          continue;
        double e = 0;
        for(std::size_t i = 0; i < n; ++i)
          for(int a = 0; a < 2; ++a) {
            const double d = (from[i][a] - nf[a]) / nf[2 + a] - (to[(i + r) % n][a] - nt[a]) / nt[2 + a];
            e += d * d;
          }
        if(e < best) {
          best = e;
          best_r = r;
        }
      }
    }
    matched = best < std::numeric_limits<double>::infinity();
    rotation = best_r;
    if(matched) {
      std::vector<std::pair<double, double>> pu, pv;
      for(std::size_t i = 0; i < n; ++i) {
        pu.emplace_back(from[i][0], to[(i + best_r) % n][0]);
        pv.emplace_back(from[i][1], to[(i + best_r) % n][1]);
      }
      const bool ou = fu.build(pu, tol), ov = fv.build(pv, tol);
      one_to_one = ou && ov;
      if(!ou)
        fu.build_tolerant(pu, tol);
      if(!ov)
        fv.build_tolerant(pv, tol);
      return;
    }
    // Unmatched polygons: the affine map of the bounding boxes (not guaranteed to stay in the polygon).
    one_to_one = false;
    if(from.empty() || to.empty()) {
      fu.x.clear();
      fv.x.clear();
      return;
    }
    const auto nf = normalizer(from), nt = normalizer(to);
    fu.x = {nf[0], nf[0] + nf[2]};
    fu.y = {nt[0], nt[0] + nt[2]};
    fv.x = {nf[1], nf[1] + nf[3]};
    fv.y = {nt[1], nt[1] + nt[3]};
  }

  // {min u, min v, extent u, extent v} of a polygon (extents at least tiny).
  static std::array<double, 4> normalizer(const std::vector<P2>& poly)
  {
    std::array<double, 4> r{{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), 0, 0}};
    double mu = -std::numeric_limits<double>::infinity(), mv = mu;
    for(const auto& p : poly) {
      r[0] = std::min(r[0], p[0]);
      r[1] = std::min(r[1], p[1]);
      mu = std::max(mu, p[0]);
      mv = std::max(mv, p[1]);
    }
    r[2] = std::max(mu - r[0], 1e-300);
    r[3] = std::max(mv - r[1], 1e-300);
    return r;
  }
};

} // namespace pair_polycube
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_CHART_MAP_H
