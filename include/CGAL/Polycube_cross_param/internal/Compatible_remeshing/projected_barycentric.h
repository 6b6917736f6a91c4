// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Machinery shared by Compatible_remeshing.h and the embedding repair of Cross_map.h (and meant
// for Polycube_map.h's location on an input face's border): the barycentric coordinates of a
// point projected onto a triangle's plane, and their clamping into the triangle.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_COMPATIBLE_REMESHING_PROJECTED_BARYCENTRIC_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_COMPATIBLE_REMESHING_PROJECTED_BARYCENTRIC_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {

// Barycentric coordinates (a, b, c order) of the projection of p onto the plane of the triangle
// (a, b, c), not clamped (negative outside the triangle); 1/3 each for a degenerate triangle.
inline std::array<double, 3> projected_barycentric(const Exact_predicates_inexact_constructions_kernel::Point_3& a,
                                                   const Exact_predicates_inexact_constructions_kernel::Point_3& b,
                                                   const Exact_predicates_inexact_constructions_kernel::Point_3& c,
                                                   const Exact_predicates_inexact_constructions_kernel::Point_3& p)
{
  const auto n = CGAL::cross_product(b - a, c - a);
  const double nn = n.squared_length();
  if(!(nn > 0))
    return {{1.0 / 3, 1.0 / 3, 1.0 / 3}};
  std::array<double, 3> r{{CGAL::cross_product(b - p, c - p) * n / nn, CGAL::cross_product(c - p, a - p) * n / nn, 0}};
  r[2] = 1 - r[0] - r[1];
  return r;
}

// The coordinates clamped into the triangle: negative ones set to 0, the rest scaled to sum 1
// (1/3 each when none is positive).
inline std::array<double, 3> clamped_barycentric(std::array<double, 3> b)
{
  double sum = 0;
  for(double& x : b) {
    x = std::max(0.0, x);
    sum += x;
  }
  for(double& x : b)
    x = sum > 0 ? x / sum : 1.0 / 3;
  return b;
}

} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_COMPATIBLE_REMESHING_PROJECTED_BARYCENTRIC_H
