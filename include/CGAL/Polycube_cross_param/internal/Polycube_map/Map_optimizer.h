// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Machinery of Polycube_map.h: the optimisation of a map onto a polycube. A set of triangles,
// each drawn in the frame of its chart, whose vertex coordinates in space are partly variables
// (two for a vertex inside a chart, one for a vertex on a polycube edge, which then slides along
// it, none for a corner); two energies on it (the symmetric Dirichlet energy, infinite on a
// non-positive triangle, and the untangling energy of Garanzha et al. 2021, finite everywhere);
// the largest step before a triangle's area reaches zero (Smith and Schaefer 2015); and an
// L-BFGS minimiser with a backtracking line search limited by that step.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_POLYCUBE_MAP_MAP_OPTIMIZER_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_POLYCUBE_MAP_MAP_OPTIMIZER_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <deque>
#include <limits>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {
namespace polycube_map {

// Triangles with rest shapes and variable corner coordinates.
struct Map_problem
{
  static constexpr std::size_t none = (std::numeric_limits<std::size_t>::max)();
  using Q2 = std::array<double, 2>;

  // Per triangle: the variable index of the two frame coordinates of each corner (or `none`),
  // the fixed values of the others, the inverse of the rest edge matrix and the rest area.
  std::vector<std::array<std::array<std::size_t, 2>, 3>> var;
  std::vector<std::array<Q2, 3>> fixed;
  std::vector<std::array<double, 4>> rinv;
  std::vector<double> area;
  std::size_t variables = 0;

  // Adds a triangle: rest corners r (counterclockwise, r[0] at the origin), corner variables and
  // fixed values.
  void add(const std::array<Q2, 3>& r, const std::array<std::array<std::size_t, 2>, 3>& v,
           const std::array<Q2, 3>& f)
  {
    const double a = r[1][0] - r[0][0], b = r[2][0] - r[0][0], c = r[1][1] - r[0][1], d = r[2][1] - r[0][1];
    const double det = a * d - b * c;
    var.push_back(v);
    fixed.push_back(f);
    if(std::abs(det) > 0) {
      rinv.push_back({{d / det, -b / det, -c / det, a / det}});
      area.push_back(0.5 * det);
    } else {
      rinv.push_back({{0, 0, 0, 0}});
      area.push_back(0);
    }
  }

  Q2 at(std::size_t t, int k, const std::vector<double>& x) const
  {
    const auto& v = var[t][std::size_t(k)];
    const auto& f = fixed[t][std::size_t(k)];
    return {{v[0] == none ? f[0] : x[v[0]], v[1] == none ? f[1] : x[v[1]]}};
  }

  static double area2(const Q2& a, const Q2& b, const Q2& c)
  {
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  }

  // Sum over the triangles of area * e(J), with e(J, dE/dJ) given by `per_face`; infinite when
  // `per_face` is; the gradient in g when given.
  template <class PerFace>
  double evaluate(const std::vector<double>& x, std::vector<double>* g, const PerFace& per_face) const
  {
    if(g)
      g->assign(variables, 0.0);
    double E = 0;
    for(std::size_t t = 0; t < var.size(); ++t) {
      if(!(area[t] > 0))
        continue;
      const Q2 q0 = at(t, 0, x), q1 = at(t, 1, x), q2 = at(t, 2, x);
      const auto& R = rinv[t];
      const double x1 = q1[0] - q0[0], x2 = q2[0] - q0[0], y1 = q1[1] - q0[1], y2 = q2[1] - q0[1];
      const std::array<double, 4> J{{x1 * R[0] + x2 * R[2], x1 * R[1] + x2 * R[3], y1 * R[0] + y2 * R[2],
                                     y1 * R[1] + y2 * R[3]}};
      std::array<double, 4> G;
      const double e = per_face(J, G);
      if(!std::isfinite(e))
        return std::numeric_limits<double>::infinity();
      E += area[t] * e;
      if(!g)
        continue;
      const double g1[2] = {R[0], R[1]}, g2[2] = {R[2], R[3]};
      const double gk[3][2] = {{-(g1[0] + g2[0]), -(g1[1] + g2[1])}, {g1[0], g1[1]}, {g2[0], g2[1]}};
      for(int k = 0; k < 3; ++k) {
        const auto& v = var[t][std::size_t(k)];
        if(v[0] != none)
          (*g)[v[0]] += area[t] * (G[0] * gk[k][0] + G[1] * gk[k][1]);
        if(v[1] != none)
          (*g)[v[1]] += area[t] * (G[2] * gk[k][0] + G[3] * gk[k][1]);
      }
    }
    return E;
  }

  // Symmetric Dirichlet energy |J|^2 (1 + det^-2); infinite for det <= 0.
  double symmetric_dirichlet(const std::vector<double>& x, std::vector<double>* g) const
  {
    return evaluate(x, g, [](const std::array<double, 4>& J, std::array<double, 4>& G) {
      const double D = J[0] * J[3] - J[1] * J[2];
      if(!(D > 0))
        return std::numeric_limits<double>::infinity();
      const double F = J[0] * J[0] + J[1] * J[1] + J[2] * J[2] + J[3] * J[3];
      const double id2 = 1 / (D * D);
      const double s1 = 2 * (1 + id2), s2 = -2 * F * id2 / D;
      G = {{s1 * J[0] + s2 * J[3], s1 * J[1] - s2 * J[2], s1 * J[2] - s2 * J[1], s1 * J[3] + s2 * J[0]}};
      return F * (1 + id2);
    });
  }

  // Untangling energy (1 - theta) |J|^2 / chi(det) + theta (det^2 + 1) / chi(det), with
  // chi(D) = (D + sqrt(eps^2 + D^2)) / 2 > 0 (Garanzha et al., "Foldover-free maps in 50 lines of
  // code", 2021): finite for every map, and as eps -> 0 infinite on non-positive triangles.
  double untangling(const std::vector<double>& x, std::vector<double>* g, double eps, double theta) const
  {
    return evaluate(x, g, [eps, theta](const std::array<double, 4>& J, std::array<double, 4>& G) {
      const double D = J[0] * J[3] - J[1] * J[2];
      const double F = J[0] * J[0] + J[1] * J[1] + J[2] * J[2] + J[3] * J[3];
      const double s = std::sqrt(eps * eps + D * D);
      const double chi = D >= 0 ? 0.5 * (D + s) : 0.5 * eps * eps / (s - D);
      const double dchi = chi / s; // d chi / d D
      const double e = ((1 - theta) * F + theta * (D * D + 1)) / chi;
      const double dD = (theta * 2 * D) / chi - e * dchi / chi; // d e / d D
      const double a = 2 * (1 - theta) / chi;
      G = {{a * J[0] + dD * J[3], a * J[1] - dD * J[2], a * J[2] - dD * J[1], a * J[3] + dD * J[0]}};
      return e;
    });
  }

  // Smallest determinant of the Jacobians (positive iff every triangle is positive in floating point).
  double minimum_determinant(const std::vector<double>& x) const
  {
    double r = std::numeric_limits<double>::infinity();
    for(std::size_t t = 0; t < var.size(); ++t) {
      if(!(area[t] > 0))
        continue;
      r = (std::min)(r, area2(at(t, 0, x), at(t, 1, x), at(t, 2, x)) / (2 * area[t]));
    }
    return r;
  }

  // Largest step s along d before a triangle's area reaches zero (infinity if none does).
  double maximum_step(const std::vector<double>& x, const std::vector<double>& d) const
  {
    double smax = std::numeric_limits<double>::infinity();
    for(std::size_t t = 0; t < var.size(); ++t) {
      Q2 q[3], dq[3];
      for(int k = 0; k < 3; ++k) {
        q[k] = at(t, k, x);
        const auto& v = var[t][std::size_t(k)];
        dq[k] = {{v[0] == none ? 0.0 : d[v[0]], v[1] == none ? 0.0 : d[v[1]]}};
      }
      const double ux = q[1][0] - q[0][0], uy = q[1][1] - q[0][1], wx = q[2][0] - q[0][0], wy = q[2][1] - q[0][1];
      const double dux = dq[1][0] - dq[0][0], duy = dq[1][1] - dq[0][1], dwx = dq[2][0] - dq[0][0],
                   dwy = dq[2][1] - dq[0][1];
      const double c = ux * wy - uy * wx;
      const double b = ux * dwy - uy * dwx + dux * wy - duy * wx;
      const double a = dux * dwy - duy * dwx;
      // Smallest positive root of a s^2 + b s + c (c > 0 for a positive triangle).
      double root = std::numeric_limits<double>::infinity();
      const double scale = std::abs(a) + std::abs(b) + std::abs(c);
      if(!(scale > 0))
        continue;
      if(std::abs(a) <= 1e-14 * scale) {
        if(b < 0)
          root = -c / b;
      } else {
        const double disc = b * b - 4 * a * c;
        if(disc >= 0) {
          const double sq = std::sqrt(disc);
          // Stable roots.
          const double qq = -0.5 * (b + (b >= 0 ? sq : -sq));
          const double r1 = qq / a, r2 = qq != 0 ? c / qq : std::numeric_limits<double>::infinity();
          for(double r : {r1, r2})
            if(r > 0)
              root = (std::min)(root, r);
        }
      }
      smax = (std::min)(smax, root);
    }
    return smax;
  }
};

// L-BFGS minimisation of f (f(x, &g) returns the value and the gradient; +infinity outside the
// domain) with a backtracking line search whose first trial is limited to 90% of max_step(x, d).
// `first_step` is the length of the first (gradient) step. Stops after `iterations` iterations or
// when `patience` consecutive iterations each lower f by less than `tolerance` relative.
// Returns the number of iterations done.
template <class F, class Step>
int minimize_lbfgs(std::vector<double>& x, const F& f, const Step& max_step, int iterations, double tolerance,
                   double first_step, int patience = 5)
{
  const std::size_t n = x.size();
  if(n == 0)
    return 0;
  const std::size_t history = 8;
  std::deque<std::vector<double>> S, Y;
  std::deque<double> rho;
  std::vector<double> g, gn, d(n), xn(n);
  double E = f(x, &g);
  if(!std::isfinite(E))
    return 0;
  int slow = 0, it = 0;
  for(; it < iterations; ++it) {
    // Two-loop recursion.
    d = g;
    std::vector<double> alpha(S.size());
    for(std::size_t i = S.size(); i-- > 0;) {
      double a = 0;
      for(std::size_t j = 0; j < n; ++j)
        a += S[i][j] * d[j];
      a *= rho[i];
      alpha[i] = a;
      for(std::size_t j = 0; j < n; ++j)
        d[j] -= a * Y[i][j];
    }
    if(!S.empty()) {
      double sy = 0, yy = 0;
      for(std::size_t j = 0; j < n; ++j) {
        sy += S.back()[j] * Y.back()[j];
        yy += Y.back()[j] * Y.back()[j];
      }
      const double gamma = sy / yy;
      for(double& v : d)
        v *= gamma;
    } else {
      double gn2 = 0;
      for(double v : g)
        gn2 += v * v;
      if(!(gn2 > 0))
        break;
      const double s = first_step / std::sqrt(gn2);
      for(double& v : d)
        v *= s;
    }
    for(std::size_t i = 0; i < S.size(); ++i) {
      double b = 0;
      for(std::size_t j = 0; j < n; ++j)
        b += Y[i][j] * d[j];
      b *= rho[i];
      for(std::size_t j = 0; j < n; ++j)
        d[j] += S[i][j] * (alpha[i] - b);
    }
    for(double& v : d)
      v = -v;
    double slope = 0;
    for(std::size_t j = 0; j < n; ++j)
      slope += d[j] * g[j];
    if(!(slope < 0)) {
      // Not a descent direction: restart from the gradient.
      S.clear();
      Y.clear();
      rho.clear();
      double gn2 = 0;
      for(double v : g)
        gn2 += v * v;
      if(!(gn2 > 0))
        break;
      const double s = first_step / std::sqrt(gn2);
      for(std::size_t j = 0; j < n; ++j)
        d[j] = -s * g[j];
      slope = -s * gn2;
    }
    double step = (std::min)(1.0, 0.9 * max_step(x, d));
    double En = std::numeric_limits<double>::infinity();
    bool accepted = false;
    for(int ls = 0; ls < 40; ++ls, step *= 0.5) {
      for(std::size_t j = 0; j < n; ++j)
        xn[j] = x[j] + step * d[j];
      En = f(xn, &gn);
      if(std::isfinite(En) && En <= E + 1e-4 * step * slope) {
        accepted = true;
        break;
      }
    }
    if(!accepted) {
      if(S.empty())
        break;
      S.clear();
      Y.clear();
      rho.clear();
      continue;
    }
    std::vector<double> s(n), y(n);
    double sy = 0;
    for(std::size_t j = 0; j < n; ++j) {
      s[j] = xn[j] - x[j];
      y[j] = gn[j] - g[j];
      sy += s[j] * y[j];
    }
    if(sy > 0) {
      S.push_back(std::move(s));
      Y.push_back(std::move(y));
      rho.push_back(1 / sy);
      if(S.size() > history) {
        S.pop_front();
        Y.pop_front();
        rho.pop_front();
      }
    }
    const double gain = E - En;
    x.swap(xn);
    g.swap(gn);
    E = En;
    slow = gain <= tolerance * std::abs(E) ? slow + 1 : 0;
    if(slow >= patience)
      break;
  }
  return it;
}

} // namespace polycube_map
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_POLYCUBE_MAP_MAP_OPTIMIZER_H
