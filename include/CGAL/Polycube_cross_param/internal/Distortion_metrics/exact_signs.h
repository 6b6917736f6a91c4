// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Machinery of Distortion_metrics.h: triangle frames, 2x2 singular values, exact signs.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_DISTORTION_EXACT_SIGNS_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_DISTORTION_EXACT_SIGNS_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Dimension.h>

#include <array>
#include <cmath>

namespace CGAL {
namespace Polycube_cross_param {

struct Face_distortion;

namespace internal {
namespace distortion {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

// Triangle edges (p1-p0, p2-p0) in an orthonormal frame of its plane: {a.x, a.y, b.x, b.y}.
// 2D points keep their own (signed) coordinates; 3D points use the frame e1 = (p1-p0)/|p1-p0|,
// e2 = n x e1, which makes the triangle counterclockwise.
template <class P>
std::array<double, 4> frame_coordinates(const P& p0, const P& p1, const P& p2)
{
  if constexpr(Ambient_dimension<P>::value == 2) {
    return {double(p1.x()) - double(p0.x()), double(p1.y()) - double(p0.y()), double(p2.x()) - double(p0.x()),
            double(p2.y()) - double(p0.y())};
  } else {
    const double ux = double(p1.x()) - double(p0.x()), uy = double(p1.y()) - double(p0.y()),
                 uz = double(p1.z()) - double(p0.z());
    const double vx = double(p2.x()) - double(p0.x()), vy = double(p2.y()) - double(p0.y()),
                 vz = double(p2.z()) - double(p0.z());
    const double lu = std::sqrt(ux * ux + uy * uy + uz * uz);
    if(!(lu > 0))
      return {0, 0, 0, 0};
    const double x = (ux * vx + uy * vy + uz * vz) / lu;
    // |u x v| / |u| is the height of p2 over the line (p0, p1).
    const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
    const double y = std::sqrt(cx * cx + cy * cy + cz * cz) / lu;
    return {lu, 0, x, y};
  }
}

// {sigma1, sigma2, source area, image area} of J = V U^-1 (U, V: edge coordinates as columns).
inline std::array<double, 4> singular_values(const std::array<double, 4>& u, const std::array<double, 4>& v)
{
  const double det_u = u[0] * u[3] - u[2] * u[1];
  const double det_v = v[0] * v[3] - v[2] * v[1];
  const double area_s = std::abs(det_u) / 2, area_t = std::abs(det_v) / 2;
  if(!(area_s > 0))
    return {0, 0, 0, area_t};
  // U^-1 = [u3 -u2; -u1 u0] / det_u ; J = V U^-1 with V = [v0 v2; v1 v3].
  const double a = (v[0] * u[3] - v[2] * u[1]) / det_u;
  const double b = (-v[0] * u[2] + v[2] * u[0]) / det_u;
  const double c = (v[1] * u[3] - v[3] * u[1]) / det_u;
  const double d = (-v[1] * u[2] + v[3] * u[0]) / det_u;
  // Closed form of the 2x2 SVD: sigma1 = Q + R, sigma2 = |Q - R| = |det J| / sigma1.
  const double e = (a + d) / 2, f = (a - d) / 2, g = (c + b) / 2, h = (c - b) / 2;
  const double q = std::hypot(e, h), r = std::hypot(f, g);
  const double s1 = q + r;
  const double s2 = s1 > 0 ? std::abs(a * d - b * c) / s1 : 0.0;
  return {s1, s2, area_s, area_t};
}

template <class P>
int orientation_2(const P& q0, const P& q1, const P& q2)
{
  using Q = Epick::Point_2;
  return static_cast<int>(CGAL::orientation(Q(double(q0.x()), double(q0.y())), Q(double(q1.x()), double(q1.y())),
                                            Q(double(q2.x()), double(q2.y()))));
}

template <class P>
bool collinear_3(const P& q0, const P& q1, const P& q2)
{
  using Q = Epick::Point_3;
  return CGAL::collinear(Q(double(q0.x()), double(q0.y()), double(q0.z())), Q(double(q1.x()), double(q1.y()), double(q1.z())),
                         Q(double(q2.x()), double(q2.y()), double(q2.z())));
}

// Exact sign of det[q1-q0, q2-q0, n], filtered by interval arithmetic.
template <class NT, class P, class V>
NT det_with_normal(const P& q0, const P& q1, const P& q2, const V& n)
{
  const NT ux = NT(double(q1.x())) - NT(double(q0.x())), uy = NT(double(q1.y())) - NT(double(q0.y())),
           uz = NT(double(q1.z())) - NT(double(q0.z()));
  const NT vx = NT(double(q2.x())) - NT(double(q0.x())), vy = NT(double(q2.y())) - NT(double(q0.y())),
           vz = NT(double(q2.z())) - NT(double(q0.z()));
  return (uy * vz - uz * vy) * NT(double(n.x())) + (uz * vx - ux * vz) * NT(double(n.y())) +
         (ux * vy - uy * vx) * NT(double(n.z()));
}

template <class P, class V>
int sign_against_normal(const P& q0, const P& q1, const P& q2, const V& n)
{
  {
    Protect_FPU_rounding<true> protect;
    const Interval_nt<false> d = det_with_normal<Interval_nt<false>>(q0, q1, q2, n);
    if(d.inf() > 0)
      return 1;
    if(d.sup() < 0)
      return -1;
  }
  return static_cast<int>(CGAL::sign(det_with_normal<Exact_rational>(q0, q1, q2, n)));
}

template <class NT, class P>
NT normals_dot(const P& p0, const P& p1, const P& p2, const P& q0, const P& q1, const P& q2)
{
  auto cross = [](const P& a, const P& b, const P& c) {
    const NT ux = NT(double(b.x())) - NT(double(a.x())), uy = NT(double(b.y())) - NT(double(a.y())),
             uz = NT(double(b.z())) - NT(double(a.z()));
    const NT vx = NT(double(c.x())) - NT(double(a.x())), vy = NT(double(c.y())) - NT(double(a.y())),
             vz = NT(double(c.z())) - NT(double(a.z()));
    return std::array<NT, 3>{uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
  };
  const std::array<NT, 3> m = cross(p0, p1, p2), n = cross(q0, q1, q2);
  return m[0] * n[0] + m[1] * n[1] + m[2] * n[2];
}

template <class P>
int sign_of_normals_dot(const P& p0, const P& p1, const P& p2, const P& q0, const P& q1, const P& q2)
{
  {
    Protect_FPU_rounding<true> protect;
    const Interval_nt<false> d = normals_dot<Interval_nt<false>>(p0, p1, p2, q0, q1, q2);
    if(d.inf() > 0)
      return 1;
    if(d.sup() < 0)
      return -1;
  }
  return static_cast<int>(CGAL::sign(normals_dot<Exact_rational>(p0, p1, p2, q0, q1, q2)));
}

// Per-face energies of section 8 from (already scaled) singular values.
template <class F>
void fill_energies(F& f)
{
  const double s1 = f.sigma1, s2 = f.sigma2;
  const double det = s1 * s2;
  f.e_area = 0.5 * (det + 1.0 / det);
  f.e_angle = 0.5 * (s1 / s2 + s2 / s1);
  f.l2_stretch_squared = 0.5 * (1.0 / (s1 * s1) + 1.0 / (s2 * s2));
  f.symmetric_dirichlet = 0.25 * (s1 * s1 + s2 * s2 + 1.0 / (s1 * s1) + 1.0 / (s2 * s2));
}

} // namespace distortion
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif
