// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Machinery of Polycube_map.h: the optimisation of a map onto a polycube. A set of triangles,
// each drawn in the frame of its chart, whose vertex coordinates in space are partly variables
// (two for a vertex inside a chart, one for a vertex on a polycube edge, which then slides along
// it, none for a corner); two energies on it (the symmetric Dirichlet energy, infinite on a
// non-positive triangle, and the untangling energy of Garanzha et al. 2021, finite everywhere);
// the largest step before a triangle's area reaches zero (Smith and Schaefer 2015); an L-BFGS
// minimiser with a backtracking line search limited by that step; and a projected-Newton
// minimiser of the symmetric Dirichlet energy (per-triangle Hessians made positive semidefinite,
// Teran et al. 2005, a sparse Cholesky factorisation per iteration or conjugate gradients
// preconditioned by the last one, the same line search), for the symmetric Dirichlet energy or a
// weighted sum of it and the conformal (MIPS) and area energies.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_POLYCUBE_MAP_MAP_OPTIMIZER_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_POLYCUBE_MAP_MAP_OPTIMIZER_H

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <iostream>
#include <string>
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

  // Writes the problem and a point (binary, this machine's layout), for studying the optimisers
  // outside the pipeline (PCP_MAP_DUMP); `load` reads it back.
  void save(const std::string& file, const std::vector<double>& x) const
  {
    std::ofstream o(file, std::ios::binary);
    const std::size_t nt = var.size();
    o.write(reinterpret_cast<const char*>(&nt), sizeof nt);
    o.write(reinterpret_cast<const char*>(&variables), sizeof variables);
    o.write(reinterpret_cast<const char*>(var.data()), std::streamsize(nt * sizeof var[0]));
    o.write(reinterpret_cast<const char*>(fixed.data()), std::streamsize(nt * sizeof fixed[0]));
    o.write(reinterpret_cast<const char*>(rinv.data()), std::streamsize(nt * sizeof rinv[0]));
    o.write(reinterpret_cast<const char*>(area.data()), std::streamsize(nt * sizeof area[0]));
    o.write(reinterpret_cast<const char*>(x.data()), std::streamsize(variables * sizeof(double)));
  }

  bool load(const std::string& file, std::vector<double>& x)
  {
    std::ifstream i(file, std::ios::binary);
    std::size_t nt = 0;
    if(!i.read(reinterpret_cast<char*>(&nt), sizeof nt) || !i.read(reinterpret_cast<char*>(&variables), sizeof variables))
      return false;
    var.resize(nt);
    fixed.resize(nt);
    rinv.resize(nt);
    area.resize(nt);
    x.resize(variables);
    i.read(reinterpret_cast<char*>(var.data()), std::streamsize(nt * sizeof var[0]));
    i.read(reinterpret_cast<char*>(fixed.data()), std::streamsize(nt * sizeof fixed[0]));
    i.read(reinterpret_cast<char*>(rinv.data()), std::streamsize(nt * sizeof rinv[0]));
    i.read(reinterpret_cast<char*>(area.data()), std::streamsize(nt * sizeof area[0]));
    i.read(reinterpret_cast<char*>(x.data()), std::streamsize(variables * sizeof(double)));
    return bool(i);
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

// An isotropic distortion energy per unit rest area, a weighted sum of three in the singular
// values s1 >= s2 > 0 of the Jacobian: the symmetric Dirichlet energy s1^2 + s2^2 + s1^-2 + s2^-2
// (`sd`), the conformal (MIPS) energy s1/s2 + s2/s1 = 2 E_angle (`mips`) and the area energy
// s1 s2 + 1/(s1 s2) = 2 E_area (`area`); infinite on a triangle that is not positive.
struct Map_energy
{
  double sd = 1, mips = 0, area = 0;

  // The energy and its gradient with respect to J (row-major 2 x 2).
  double value_and_gradient(const std::array<double, 4>& J, std::array<double, 4>* G) const
  {
    const double D = J[0] * J[3] - J[1] * J[2];
    if(!(D > 0))
      return std::numeric_limits<double>::infinity();
    const double F = J[0] * J[0] + J[1] * J[1] + J[2] * J[2] + J[3] * J[3];
    const double iD = 1 / D;
    if(G) {
      // d|J|^2/dJ = 2J, dD/dJ = cof(J) = (J3, -J2, -J1, J0).
      const double sJ = mips * 2 * iD + sd * 2 * (1 + iD * iD);
      const double sc = -mips * F * iD * iD + area * (1 - iD * iD) - sd * 2 * F * iD * iD * iD;
      *G = {{sJ * J[0] + sc * J[3], sJ * J[1] - sc * J[2], sJ * J[2] - sc * J[1], sJ * J[3] + sc * J[0]}};
    }
    return mips * F * iD + area * (D + iD) + sd * F * (1 + iD * iD);
  }

  // First and second derivatives in the singular values a = s1, b = s2.
  void derivatives(double a, double b, double& pa, double& pb, double& paa, double& pbb, double& pab) const
  {
    const double d = a * b;
    pa = mips * (1 / b - b / (a * a)) + area * (b - 1 / (a * a * b)) + sd * (2 * a - 2 / (a * a * a));
    pb = mips * (1 / a - a / (b * b)) + area * (a - 1 / (a * b * b)) + sd * (2 * b - 2 / (b * b * b));
    paa = mips * 2 * b / (a * a * a) + area * 2 / (a * a * a * b) + sd * (2 + 6 / (a * a * a * a));
    pbb = mips * 2 * a / (b * b * b) + area * 2 / (a * b * b * b) + sd * (2 + 6 / (b * b * b * b));
    pab = -mips * (1 / (a * a) + 1 / (b * b)) + area * (1 + 1 / (d * d));
  }

  // The Hessian with respect to J (row-major) made positive semidefinite, from the analytic
  // eigensystem of an isotropic energy (Smith, de Goes and Kim 2019): with J = U diag(s1, s2) V^T,
  // the twist U R90 V^T / sqrt(2) has the eigenvalue (pa + pb) / (s1 + s2), the flip
  // U [[0, 1], [1, 0]] V^T / sqrt(2) the eigenvalue (pa - pb) / (s1 - s2), and the two scalings
  // U diag(1, 0) V^T, U diag(0, 1) V^T span the 2 x 2 block of the second derivatives in the
  // singular values; negative eigenvalues are raised to zero.
  Eigen::Matrix4d projected_hessian(const std::array<double, 4>& J) const
  {
    // Closed-form SVD of a 2 x 2 matrix: J = R(phi) diag(s1, s2) R(theta).
    const double E = 0.5 * (J[0] + J[3]), F = 0.5 * (J[0] - J[3]), Gg = 0.5 * (J[2] + J[1]), H = 0.5 * (J[2] - J[1]);
    const double Q = std::sqrt(E * E + H * H), R = std::sqrt(F * F + Gg * Gg);
    const double a1 = std::atan2(Gg, F), a2 = std::atan2(H, E);
    const double th = 0.5 * (a2 - a1), ph = 0.5 * (a2 + a1);
    const double s1 = Q + R, s2 = Q - R;
    const double cp = std::cos(ph), sp = std::sin(ph), ct = std::cos(th), st = std::sin(th);
    const double u1[2] = {cp, sp}, u2[2] = {-sp, cp}, v1[2] = {ct, -st}, v2[2] = {st, ct};
    auto outer = [](const double* u, const double* v) {
      return Eigen::Vector4d(u[0] * v[0], u[0] * v[1], u[1] * v[0], u[1] * v[1]);
    };
    double pa, pb, paa, pbb, pab;
    derivatives(s1, s2, pa, pb, paa, pbb, pab);
    const double twist = (pa + pb) / (s1 + s2);
    const double flip = std::abs(s1 - s2) > 1e-6 * (s1 + s2) ? (pa - pb) / (s1 - s2) : paa - pab;
    const Eigen::Vector4d D1 = outer(u1, v1), D2 = outer(u2, v2);
    const Eigen::Vector4d T = (outer(u2, v1) - outer(u1, v2)) * std::sqrt(0.5);
    const Eigen::Vector4d L = (outer(u2, v1) + outer(u1, v2)) * std::sqrt(0.5);
    Eigen::Matrix4d Hm = Eigen::Matrix4d::Zero();
    if(flip > 0)
      Hm += flip * L * L.transpose();
    if(twist > 0)
      Hm += twist * T * T.transpose();
    const double tr = paa + pbb, det = paa * pbb - pab * pab;
    const double disc = std::sqrt((std::max)(0.0, 0.25 * tr * tr - det));
    const double l1 = 0.5 * tr + disc, l2 = 0.5 * tr - disc;
    double ex = 1, ey = 0;
    if(std::abs(pab) > 0) {
      ex = l1 - pbb;
      ey = pab;
    } else if(pbb > paa) {
      ex = 0;
      ey = 1;
    }
    const double nn = std::sqrt(ex * ex + ey * ey);
    ex /= nn;
    ey /= nn;
    const Eigen::Vector4d q1 = ex * D1 + ey * D2, q2 = -ey * D1 + ex * D2;
    if(l1 > 0)
      Hm += l1 * q1 * q1.transpose();
    if(l2 > 0)
      Hm += l2 * q2 * q2.transpose();
    return Hm;
  }
};

// Sum over the triangles of P of area * energy, the gradient in g when given.
inline double map_energy(const Map_problem& P, const Map_energy& en, const std::vector<double>& x,
                         std::vector<double>* g)
{
  return P.evaluate(x, g, [&en, g](const std::array<double, 4>& J, std::array<double, 4>& G) {
    return en.value_and_gradient(J, g ? &G : nullptr);
  });
}

// Counters of a projected-Newton run.
struct Newton_statistics
{
  int iterations = 0;      // Newton iterations done
  int factorizations = 0;  // sparse LDLT factorizations
  int cg_iterations = 0;   // preconditioned conjugate-gradient iterations (lagged factorization)
  int cg_failures = 0;     // CG runs that did not reach the tolerance (a factorization followed)
  int evaluations = 0;     // energy evaluations of the line search
};

// Projected-Newton minimisation of an isotropic energy (`Map_energy`, by default the symmetric
// Dirichlet energy) of P from x (every triangle positive): per iteration, the Hessian of every
// triangle's energy with respect to its Jacobian (4 x 4) is made positive semidefinite
// analytically (`Map_energy::projected_hessian`; Teran et al. 2005, Smith, de Goes and Kim 2019),
// pulled back to the triangle's variables and added into a sparsity pattern built once (the lower
// triangle, every triangle's slots precomputed). The Newton system is solved by a sparse LDLT
// factorisation (the pattern analysed once) or, when a factorisation costs more than `cg_cost_ratio` (60)
// triangular solves (estimated from the factor's column counts, so the choice does not depend on
// the machine), first by conjugate gradients preconditioned by the last factorisation, to a
// relative residual of `cg_tolerance` within the iterations a factorisation would cost (an
// inexact Newton step; a CG run that does not get there is replaced by a new factorisation).
// The step starts at min(1, 0.9 x the largest step before a triangle's area reaches zero) and is
// halved until the Armijo condition holds. Stops after `iterations` iterations, or when an
// iteration lowers the energy by less than `tolerance` relative. Returns the number of
// iterations done.
inline int minimize_projected_newton(const Map_problem& P, std::vector<double>& x, int iterations, double tolerance,
                                     const Map_energy& energy = Map_energy(), Newton_statistics* statistics = nullptr,
                                     double cg_tolerance = 0.03, double cg_cost_ratio = 60)
{
  const std::size_t n = P.variables;
  Newton_statistics local;
  Newton_statistics& st = statistics ? *statistics : local;
  st = Newton_statistics();
  if(n == 0 || iterations <= 0)
    return 0;
  std::vector<double> g;
  double E = map_energy(P, energy, x, &g);
  if(!std::isfinite(E))
    return 0;
  using SpMat = Eigen::SparseMatrix<double>;
  const Eigen::Index dim = static_cast<Eigen::Index>(n);
  // The pattern (lower triangle and the diagonal) and the slot of every triangle's entries.
  SpMat A(dim, dim);
  std::vector<int> slots(P.var.size() * 36, -1), diagonal_slot(n, -1);
  {
    // Calls visit(r, c, k) for every lower-triangle entry (r >= c) of the Newton matrix that a
    // triangle's variable pair (a, b) adds to, k = 36 t + 6 a + b its index among the slots.
    auto for_each_entry = [&P](auto&& visit) {
      for(std::size_t t = 0; t < P.var.size(); ++t) {
        if(!(P.area[t] > 0))
          continue;
        for(int a = 0; a < 6; ++a)
          for(int b = 0; b < 6; ++b) {
            const std::size_t r = P.var[t][std::size_t(a / 2)][std::size_t(a % 2)], c = P.var[t][std::size_t(b / 2)][std::size_t(b % 2)];
            if(r != Map_problem::none && c != Map_problem::none && r >= c)
              visit(r, c, 36 * t + std::size_t(6 * a + b));
          }
      }
    };
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(P.var.size() * 21 + n);
    for_each_entry([&trip](std::size_t r, std::size_t c, std::size_t) { trip.emplace_back(int(r), int(c), 0.0); });
    for(std::size_t i = 0; i < n; ++i)
      trip.emplace_back(int(i), int(i), 0.0);
    A.setFromTriplets(trip.begin(), trip.end());
    A.makeCompressed();
    auto slot = [&A](std::size_t r, std::size_t c) {
      const int* begin = A.innerIndexPtr() + A.outerIndexPtr()[c];
      const int* end = A.innerIndexPtr() + A.outerIndexPtr()[c + 1];
      return int(std::lower_bound(begin, end, int(r)) - A.innerIndexPtr());
    };
    for_each_entry([&slots, &slot](std::size_t r, std::size_t c, std::size_t k) { slots[k] = slot(r, c); });
    for(std::size_t i = 0; i < n; ++i)
      diagonal_slot[i] = slot(i, i);
  }
  Eigen::SimplicialLDLT<SpMat> solver;
  bool analysed = false, have_factor = false, use_cg = false;
  int max_cg = 0;
  std::vector<double> xn(n), d(n), gn, diag(n);
  Eigen::VectorXd rhs(dim), sol(dim);
  int it = 0;
  for(; it < iterations; ++it) {
    double* values = A.valuePtr();
    std::fill(values, values + A.nonZeros(), 0.0);
    diag.assign(n, 0.0);
    for(std::size_t t = 0; t < P.var.size(); ++t) {
      if(!(P.area[t] > 0))
        continue;
      const Map_problem::Q2 q0 = P.at(t, 0, x), q1 = P.at(t, 1, x), q2 = P.at(t, 2, x);
      const auto& R = P.rinv[t];
      const double x1 = q1[0] - q0[0], x2 = q2[0] - q0[0], y1 = q1[1] - q0[1], y2 = q2[1] - q0[1];
      const std::array<double, 4> J{{x1 * R[0] + x2 * R[2], x1 * R[1] + x2 * R[3], y1 * R[0] + y2 * R[2],
                                     y1 * R[1] + y2 * R[3]}};
      const Eigen::Matrix4d H = energy.projected_hessian(J);
      // J = B q with q = (x0, y0, x1, y1, x2, y2).
      const double gk[3][2] = {{-(R[0] + R[2]), -(R[1] + R[3])}, {R[0], R[1]}, {R[2], R[3]}};
      Eigen::Matrix<double, 4, 6> B = Eigen::Matrix<double, 4, 6>::Zero();
      for(int k = 0; k < 3; ++k) {
        B(0, 2 * k) = gk[k][0];
        B(1, 2 * k) = gk[k][1];
        B(2, 2 * k + 1) = gk[k][0];
        B(3, 2 * k + 1) = gk[k][1];
      }
      const Eigen::Matrix<double, 6, 6> K = P.area[t] * (B.transpose() * H * B);
      for(int a = 0; a < 6; ++a) {
        const std::size_t r = P.var[t][std::size_t(a / 2)][std::size_t(a % 2)];
        if(r == Map_problem::none)
          continue;
        diag[r] += K(a, a);
        for(int b = 0; b < 6; ++b) {
          const int s = slots[36 * t + std::size_t(6 * a + b)];
          if(s >= 0)
            values[s] += K(a, b);
        }
      }
    }
    // A tiny regularisation, relative to every variable's own diagonal (the entries span many
    // orders of magnitude near nearly flat triangles), keeps the system definite; the absolute
    // floor (the entries of a well-shaped triangle are of order 1) covers variables of degenerate
    // rest triangles only.
    for(std::size_t i = 0; i < n; ++i)
      values[diagonal_slot[i]] += 1e-9 * diag[i] + 1e-10;
    for(std::size_t i = 0; i < n; ++i)
      rhs[Eigen::Index(i)] = -g[i];
    bool solved = false;
    if(use_cg && have_factor) {
      // Conjugate gradients preconditioned by the last factorisation, from 0 (every iterate is
      // then a descent direction).
      Eigen::VectorXd r = rhs, z = solver.solve(r), p = z, Ap(dim);
      sol.setZero();
      double rz = r.dot(z);
      const double bound = cg_tolerance * rhs.norm();
      int k = 0;
      for(; k < max_cg && rz > 0; ++k) {
        Ap.noalias() = A.selfadjointView<Eigen::Lower>() * p;
        const double pAp = p.dot(Ap);
        if(!(pAp > 0))
          break;
        const double alpha = rz / pAp;
        sol += alpha * p;
        r -= alpha * Ap;
        if(r.norm() <= bound) {
          ++k;
          solved = true;
          break;
        }
        z = solver.solve(r);
        const double rz2 = r.dot(z);
        p = z + (rz2 / rz) * p;
        rz = rz2;
      }
      st.cg_iterations += k;
      if(!solved)
        ++st.cg_failures;
    }
    if(!solved) {
      if(!analysed) {
        solver.analyzePattern(A);
        analysed = true;
      }
      solver.factorize(A);
      if(solver.info() != Eigen::Success)
        break;
      ++st.factorizations;
      sol = solver.solve(rhs);
      if(solver.info() != Eigen::Success)
        break;
      if(!have_factor) {
        // Cost model: a factorisation takes about the sum of the squared column counts of L in
        // flops, a preconditioned CG iteration 4 nnz(L) + 2 nnz(A).
        const auto& Lm = solver.matrixL().nestedExpression();
        double factor_flops = 0;
        for(Eigen::Index j = 0; j < Lm.outerSize(); ++j) {
          const double c = double(Lm.outerIndexPtr()[j + 1] - Lm.outerIndexPtr()[j]);
          factor_flops += c * c;
        }
        const double cg_flops = 4.0 * double(Lm.nonZeros()) + 4.0 * double(A.nonZeros());
        const double ratio = factor_flops / cg_flops;
        use_cg = ratio >= cg_cost_ratio;
        if(std::getenv("PCP_MAP_DEBUG_NEWTON"))
          std::cerr << "  newton: " << n << " unknowns, nnz(L) " << Lm.nonZeros() << ", factorisation / CG iteration cost "
                    << ratio << (use_cg ? ": lagged CG" : ": a factorisation per iteration") << "\n";
        max_cg = int((std::min)(60.0, (std::max)(4.0, 0.5 * ratio)));
      }
      have_factor = true;
    }
    double slope = 0;
    for(std::size_t i = 0; i < n; ++i) {
      d[i] = sol[Eigen::Index(i)];
      slope += d[i] * g[i];
    }
    if(!(slope < 0)) {
      // Not a descent direction (round-off): use the gradient.
      for(std::size_t i = 0; i < n; ++i)
        d[i] = -g[i];
      slope = 0;
      for(std::size_t i = 0; i < n; ++i)
        slope -= g[i] * g[i];
      if(!(slope < 0))
        break;
    }
    const double limit = 0.9 * P.maximum_step(x, d);
    double step = (std::min)(1.0, limit);
    double En = std::numeric_limits<double>::infinity();
    bool accepted = false;
    for(int ls = 0; ls < 50 && step > 0; ++ls, step *= 0.5) {
      for(std::size_t i = 0; i < n; ++i)
        xn[i] = x[i] + step * d[i];
      En = map_energy(P, energy, xn, &gn);
      ++st.evaluations;
      if(std::isfinite(En) && En <= E + 1e-4 * step * slope) {
        accepted = true;
        break;
      }
    }
    if(accepted && step == 1.0 && limit > 2) {
      // Far from the minimum, the energy of a nearly flat triangle behaves as det^-2, on which a
      // full Newton step only gains a factor 16/9: try longer steps (doubling, below the
      // injectivity bound) while the energy keeps decreasing.
      double best = En, best_step = 1.0;
      for(double s = 2; s <= limit; s *= 2) {
        for(std::size_t i = 0; i < n; ++i)
          xn[i] = x[i] + s * d[i];
        const double Es = map_energy(P, energy, xn, nullptr);
        ++st.evaluations;
        if(!(Es < best))
          break;
        best = Es;
        best_step = s;
      }
      if(best_step > 1.0) {
        step = best_step;
        for(std::size_t i = 0; i < n; ++i)
          xn[i] = x[i] + step * d[i];
        En = map_energy(P, energy, xn, &gn);
      } else {
        for(std::size_t i = 0; i < n; ++i)
          xn[i] = x[i] + d[i];
      }
    }
    if(std::getenv("PCP_MAP_DEBUG_NEWTON"))
      std::cerr << "  newton " << it << ": E " << E << " -> " << En << " step " << step << (accepted ? "" : " (rejected)")
                << " (" << st.factorizations << " factorizations, " << st.cg_iterations << " CG iterations)\n";
    if(!accepted)
      break;
    const double gain = E - En;
    x.swap(xn);
    g.swap(gn);
    E = En;
    if(gain <= tolerance * std::abs(E)) {
      ++it;
      break;
    }
  }
  st.iterations = it;
  return it;
}

} // namespace polycube_map
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_POLYCUBE_MAP_MAP_OPTIMIZER_H
