// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Machinery of Cross_map.h: a chart embedding of Phi (chart_embedding.h) untangled and relaxed
// with its boundary fixed, with the optimiser of the map stage (Map_optimizer.h, used as is): the
// rest shape of every triangle is its source chart triangle scaled to the target polygon's area;
// the untangling energy of Garanzha et al. 2021 with their epsilon update until every triangle is
// positive, then the symmetric Dirichlet energy with the flip-preventing step (Smith and Schaefer
// 2015), which never makes a positive triangle non-positive.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_CHART_UNTANGLING_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_CHART_UNTANGLING_H

#include <CGAL/Polycube_cross_param/internal/Pair_polycube/chart_embedding.h>
#include <CGAL/Polycube_cross_param/internal/Polycube_map/Map_optimizer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {
namespace pair_polycube {

inline double polygon_area_2(const std::vector<P2>& p)
{
  double a = 0;
  for(std::size_t i = 0; i < p.size(); ++i) {
    const P2& u = p[i];
    const P2& v = p[(i + 1) % p.size()];
    a += u[0] * v[1] - u[1] * v[0];
  }
  return 0.5 * a;
}

// The optimisation problem of a chart embedding: two variables per interior vertex (in the
// ascending order of the vertex ids), the boundary fixed.
struct Chart_problem
{
  internal::polycube_map::Map_problem problem;
  std::vector<std::size_t> vertex; // vertex of every variable pair
  std::vector<double> x;           // the current values
};

inline Chart_problem make_chart_problem(const Polycube_map_image& image, const Chart_triangles& c,
                                        const std::vector<P2>& to, const std::unordered_map<std::size_t, P2>& uv)
{
  using MP = internal::polycube_map::Map_problem;
  Chart_problem r;
  std::map<std::size_t, std::size_t> var;
  for(const auto& v : c.q)
    if(!c.boundary.count(v.first)) {
      var[v.first] = 2 * r.vertex.size();
      r.vertex.push_back(v.first);
      r.x.push_back(uv.at(v.first)[0]);
      r.x.push_back(uv.at(v.first)[1]);
    }
  double from_area = 0;
  for(std::size_t t : c.tris) {
    const auto& T = image.triangles[t];
    from_area += 0.5 * MP::area2(c.q.at(T[0]), c.q.at(T[1]), c.q.at(T[2]));
  }
  const double to_area = std::abs(polygon_area_2(to));
  const double scale = from_area > 0 && to_area > 0 ? std::sqrt(to_area / from_area) : 1.0;
  for(std::size_t t : c.tris) {
    const auto& T = image.triangles[t];
    std::array<MP::Q2, 3> rest, fixed;
    std::array<std::array<std::size_t, 2>, 3> vv;
    for(std::size_t k = 0; k < 3; ++k) {
      const P2& p = c.q.at(T[k]);
      const P2& p0 = c.q.at(T[0]);
      rest[k] = {{scale * (p[0] - p0[0]), scale * (p[1] - p0[1])}};
      const auto it = var.find(T[k]);
      if(it == var.end()) {
        vv[k] = {{MP::none, MP::none}};
        fixed[k] = uv.at(T[k]);
      } else {
        vv[k] = {{it->second, it->second + 1}};
        fixed[k] = {{0, 0}};
      }
    }
    r.problem.add(rest, vv, fixed);
  }
  return r;
}

// Untangles the embedding (boundary fixed) when some triangle is not positive, then relaxes the
// symmetric Dirichlet energy for `relax_iterations` L-BFGS iterations; returns whether every
// triangle ends positive in floating point (the exact check is the caller's). The first step of
// the minimiser is 1% of the square root of the target polygon's area.
inline bool untangle_and_relax(const Polycube_map_image& image, const Chart_triangles& c, const std::vector<P2>& to,
                               std::unordered_map<std::size_t, P2>& uv, int relax_iterations)
{
  namespace ipm = internal::polycube_map;
  Chart_problem cp = make_chart_problem(image, c, to, uv);
  if(cp.vertex.empty())
    return cp.problem.variables == 0 && cp.problem.minimum_determinant(cp.x) > 0;
  cp.problem.variables = cp.x.size();
  const ipm::Map_problem& P = cp.problem;
  std::vector<double>& x = cp.x;
  const double step = 1e-2 * std::sqrt(std::abs(polygon_area_2(to)));
  auto no_limit = [](const std::vector<double>&, const std::vector<double>&) {
    return std::numeric_limits<double>::infinity();
  };
  if(!(P.minimum_determinant(x) > 0)) {
    const double theta = 1.0 / 128;
    // The Jacobians are near 1 (rest shapes scaled to the target's area).
    double eps = std::max(0.1, 2 * std::abs(std::min(0.0, P.minimum_determinant(x))));
    for(int outer = 0; outer < 300 && !(P.minimum_determinant(x) > 0); ++outer) {
      auto f = [&](const std::vector<double>& y, std::vector<double>* g) { return P.untangling(y, g, eps, theta); };
      const double Eb = f(x, nullptr);
      ipm::minimize_lbfgs(x, f, no_limit, 20, 1e-8, step, 5);
      const double Ea = f(x, nullptr);
      const double dmin = P.minimum_determinant(x);
      // The update of Garanzha et al.: the regularised determinant of the worst triangle shrinks
      // by (1 - sigma) per round.
      const double sigma = std::max(1 - Ea / Eb, 0.1);
      const double sq = std::sqrt(eps * eps + dmin * dmin);
      const double chi = dmin >= 0 ? 0.5 * (dmin + sq) : 0.5 * eps * eps / (sq - dmin);
      const double mu = (1 - sigma) * chi;
      eps = dmin < mu ? 2 * std::sqrt(mu * (mu - dmin)) : 1e-12;
    }
  }
  const bool positive = P.minimum_determinant(x) > 0;
  if(positive && relax_iterations > 0) {
    auto f = [&](const std::vector<double>& y, std::vector<double>* g) { return P.symmetric_dirichlet(y, g); };
    auto limit = [&](const std::vector<double>& y, const std::vector<double>& d) { return P.maximum_step(y, d); };
    ipm::minimize_lbfgs(x, f, limit, relax_iterations, 1e-9, step, 5);
  }
  for(std::size_t i = 0; i < cp.vertex.size(); ++i)
    uv[cp.vertex[i]] = {{x[2 * i], x[2 * i + 1]}};
  return positive;
}

} // namespace pair_polycube
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_CHART_UNTANGLING_H
