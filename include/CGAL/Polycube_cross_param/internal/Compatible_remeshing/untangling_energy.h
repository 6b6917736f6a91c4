// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Machinery shared by the untangling of Compatible_remeshing.h and the untangling and injective
// relaxation of the embedding repair (internal/Pair_polycube/embedding_repair.h): the Jacobian of
// the affine map from a triangle's rest shape to its image on a surface seen along a reference
// normal (negative determinant for a flipped image) and the untangling energy of Garanzha et al.
// 2021 (finite on folded triangles).
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_COMPATIBLE_REMESHING_UNTANGLING_ENERGY_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_COMPATIBLE_REMESHING_UNTANGLING_ENERGY_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {

// The Jacobian {a, b, c, d} (rows) of the affine map from a triangle's rest edges `u` (the edge
// coordinates {x1, y1, x2, y2} of its corners 1 and 2 from corner 0, positively oriented, as
// `frame_coordinates()` gives them) to the image (q0, q1, q2) projected onto the plane orthogonal
// to `n` (any length), in a frame whose orientation is n's, times `scale`; zero when n or the rest
// shape is degenerate.
inline std::array<double, 4> projected_jacobian(const std::array<double, 4>& u,
                                                const Exact_predicates_inexact_constructions_kernel::Point_3& q0,
                                                const Exact_predicates_inexact_constructions_kernel::Point_3& q1,
                                                const Exact_predicates_inexact_constructions_kernel::Point_3& q2,
                                                const Exact_predicates_inexact_constructions_kernel::Vector_3& n,
                                                double scale)
{
  using Vector_3 = Exact_predicates_inexact_constructions_kernel::Vector_3;
  const double ln = std::sqrt(n.squared_length());
  const double det_u = u[0] * u[3] - u[2] * u[1];
  if(!(ln > 0) || !(det_u > 0))
    return {{0, 0, 0, 0}};
  const Vector_3 m = n / ln;
  const double ax = std::abs(m.x()), ay = std::abs(m.y()), az = std::abs(m.z());
  const Vector_3 helper = ax <= ay && ax <= az ? Vector_3(1, 0, 0) : (ay <= az ? Vector_3(0, 1, 0) : Vector_3(0, 0, 1));
  Vector_3 e1 = CGAL::cross_product(m, helper);
  e1 = e1 / std::sqrt(e1.squared_length());
  const Vector_3 e2 = CGAL::cross_product(m, e1); // e1 x e2 = m
  const Vector_3 d1 = q1 - q0, d2 = q2 - q0;
  const std::array<double, 4> w{{scale * (d1 * e1), scale * (d1 * e2), scale * (d2 * e1), scale * (d2 * e2)}};
  return {{(w[0] * u[3] - w[2] * u[1]) / det_u, (-w[0] * u[2] + w[2] * u[0]) / det_u,
           (w[1] * u[3] - w[3] * u[1]) / det_u, (-w[1] * u[2] + w[3] * u[0]) / det_u}};
}

inline double jacobian_determinant(const std::array<double, 4>& j) { return j[0] * j[3] - j[1] * j[2]; }

// Garanzha et al.'s untangling energy (|J|^2 + det^2 + 1) / (2 chi(det, eps)), chi(D, eps) =
// (D + sqrt(eps^2 + D^2)) / 2: finite for every J when eps > 0, large on folded triangles.
inline double untangling_energy(const std::array<double, 4>& j, double eps)
{
  const double det = jacobian_determinant(j);
  const double f = j[0] * j[0] + j[1] * j[1] + j[2] * j[2] + j[3] * j[3];
  const double chi = 0.5 * (det + std::sqrt(eps * eps + det * det));
  return chi > 0 ? 0.5 * (f + det * det + 1) / chi : std::numeric_limits<double>::infinity();
}

} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_COMPATIBLE_REMESHING_UNTANGLING_ENERGY_H
