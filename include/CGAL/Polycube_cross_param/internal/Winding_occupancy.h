// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Robust inside test for closed, possibly self-intersecting triangle meshes, by winding numbers
// along axis-parallel rays.
//
// For a closed oriented surface the winding number at a point p equals the signed number of
// crossings of ANY ray from p with the surface (entering +1, leaving -1). Along an
// axis-parallel line we therefore get the exact winding number of every point of the line from
// one sorted list of signed crossings, for the cost of a 2D point-in-triangle test per triangle
// whose projection covers the line. Self-intersections (overlaps give winding 2, local folds 0
// or -1) are handled by the definition "inside = winding number > 0". The only failure mode is
// a line through a mesh edge or vertex (a crossing counted twice or not at all): lines are
// jittered by an irrational fraction of a cell, and callers vote over the three axis
// directions (median), so a single bad line never decides.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_WINDING_OCCUPANCY_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_WINDING_OCCUPANCY_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {

using Point3d = std::array<double, 3>;

// Triangles as a flat list of corner points (3 per triangle), already in the caller's frame.
struct Triangle_soup
{
  std::vector<Point3d> corners;
  std::size_t size() const { return corners.size() / 3; }

  // Signed volume (divergence theorem): positive for an outward-oriented closed mesh.
  double signed_volume() const
  {
    double v = 0;
    for(std::size_t t = 0; t < size(); ++t) {
      const Point3d& a = corners[3 * t];
      const Point3d& b = corners[3 * t + 1];
      const Point3d& c = corners[3 * t + 2];
      v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
           a[2] * (b[0] * c[1] - b[1] * c[0]);
    }
    return v / 6.0;
  }
};

// One crossing of a ray: its coordinate along the ray and the change of winding number.
using Crossing = std::pair<double, int>;
using Interval = std::pair<double, double>;

// Jitter of the ray positions, in cell units: irrational-looking, far from 0 and 1/2, so rays
// avoid mesh vertices that sit on regular lattices (CAD meshes, scaled unit cubes).
inline double ray_jitter(int axis, int which)
{
  static const double j[3][2] = {{0.0123456789, -0.0098765431},
                                 {-0.0113579135, 0.0135791357},
                                 {0.0141421356, -0.0173205081}};
  return j[axis][which];
}

// Casts the rays parallel to `axis` through the points (b, c) = (ob + sb*(u + 0.5 + jb),
// oc + sc*(v + 0.5 + jc)), u < nb, v < nc, with b = axis+1, c = axis+2 (mod 3), and returns
// for every ray (index u*nc + v) its sorted signed crossings. `orientation` is +1 for outward
// oriented meshes and -1 for inward oriented ones.
inline std::vector<std::vector<Crossing>> cast_rays(const Triangle_soup& soup, int axis,
                                                    double ob, double sb, int nb,
                                                    double oc, double sc, int nc,
                                                    int orientation)
{
  const int b = (axis + 1) % 3, c = (axis + 2) % 3;
  const double jb = ray_jitter(axis, 0), jc = ray_jitter(axis, 1);
  std::vector<std::vector<Crossing>> hits(static_cast<std::size_t>(nb) * nc);
  for(std::size_t t = 0; t < soup.size(); ++t) {
    const Point3d& A = soup.corners[3 * t];
    const Point3d& B = soup.corners[3 * t + 1];
    const Point3d& C = soup.corners[3 * t + 2];
    // triangle in ray-index units
    const double ab = (A[b] - ob) / sb - 0.5 - jb, ac = (A[c] - oc) / sc - 0.5 - jc;
    const double bb = (B[b] - ob) / sb - 0.5 - jb, bc = (B[c] - oc) / sc - 0.5 - jc;
    const double cb = (C[b] - ob) / sb - 0.5 - jb, cc = (C[c] - oc) / sc - 0.5 - jc;
    const double D = (bb - ab) * (cc - ac) - (bc - ac) * (cb - ab);
    if(!(D != 0)) continue; // parallel to the rays (or NaN)
    const int u0 = std::max(0, static_cast<int>(std::ceil(std::min({ab, bb, cb}))));
    const int u1 = std::min(nb - 1, static_cast<int>(std::floor(std::max({ab, bb, cb}))));
    const int v0 = std::max(0, static_cast<int>(std::ceil(std::min({ac, bc, cc}))));
    const int v1 = std::min(nc - 1, static_cast<int>(std::floor(std::max({ac, bc, cc}))));
    // The normal's axis component has the sign of D; an outward normal along +axis means the
    // ray leaves the solid there.
    const int delta = (D > 0 ? -1 : 1) * orientation;
    for(int u = u0; u <= u1; ++u)
      for(int v = v0; v <= v1; ++v) {
        const double pu = u, pv = v;
        const double w0 = (bb - pu) * (cc - pv) - (bc - pv) * (cb - pu);
        const double w1 = (cb - pu) * (ac - pv) - (cc - pv) * (ab - pu);
        const double w2 = (ab - pu) * (bc - pv) - (ac - pv) * (bb - pu);
        const bool pos = w0 > 0 && w1 > 0 && w2 > 0;
        const bool neg = w0 < 0 && w1 < 0 && w2 < 0;
        if(!pos && !neg) continue;
        const double s = w0 + w1 + w2;
        const double x = (w0 * A[axis] + w1 * B[axis] + w2 * C[axis]) / s;
        hits[static_cast<std::size_t>(u) * nc + v].emplace_back(x, delta);
      }
  }
  for(auto& h : hits) std::sort(h.begin(), h.end());
  return hits;
}

// The parts of a ray where the winding number is positive.
inline std::vector<Interval> inside_intervals(const std::vector<Crossing>& crossings)
{
  std::vector<Interval> out;
  int w = 0;
  double start = 0;
  for(const Crossing& x : crossings) {
    const int before = w;
    w += x.second;
    if(before <= 0 && w > 0) start = x.first;
    else if(before > 0 && w <= 0) {
      if(x.first > start) out.emplace_back(start, x.first);
    }
  }
  return out;
}

// A uniform fine grid of cubic cells with, per cell, the fraction of its volume inside the mesh
// and the local thickness of the solid and of the empty space there: the median over the three
// axes of the length of the inside (resp. outside) run of the axis line through the cell, in
// cell units (outside runs reaching infinity count as infinite). A leg has a small inside
// thickness (two short chords, one long), the body a large one.
struct Fine_occupancy
{
  Point3d origin{{0, 0, 0}};
  double h = 1;
  std::array<int, 3> n{{0, 0, 0}};
  std::vector<float> frac;            // index (i*n1 + j)*n2 + k
  std::vector<float> inside_thickness;
  std::vector<float> outside_thickness;

  std::size_t index(int i, int j, int k) const
  {
    return (static_cast<std::size_t>(i) * n[1] + j) * n[2] + k;
  }
  double at(int i, int j, int k) const { return frac[index(i, j, k)]; }
  std::size_t cells() const { return static_cast<std::size_t>(n[0]) * n[1] * n[2]; }
};

// Adds the lengths of `iv` (ray coordinates) falling in each cell [o + m*s, o + (m+1)*s) to
// acc[m] (in cell units), and raises run[m] to the interval's length where it overlaps cell m.
inline void accumulate_intervals(const std::vector<Interval>& iv, double o, double s, int n,
                                 std::vector<double>& acc, std::vector<float>* run = nullptr)
{
  for(const Interval& I : iv) {
    double a = (I.first - o) / s, b = (I.second - o) / s;
    const float len = static_cast<float>(b - a);
    a = std::max(a, 0.0);
    b = std::min(b, static_cast<double>(n));
    if(!(b > a)) continue;
    int m = static_cast<int>(std::floor(a));
    while(m < n && m < b) {
      const double lo = std::max(a, static_cast<double>(m));
      const double hi = std::min(b, static_cast<double>(m + 1));
      if(hi > lo) {
        acc[m] += hi - lo;
        if(run) (*run)[m] = std::max((*run)[m], len);
      }
      ++m;
    }
  }
}

inline float median3(float x, float y, float z)
{
  return std::max(std::min(x, y), std::min(std::max(x, y), z));
}

// Fraction of each fine cell inside the mesh: exact along each ray, one ray per cell and axis
// through (near) the cell centre, median of the three axis estimates; and the thicknesses.
inline Fine_occupancy compute_occupancy(const Triangle_soup& soup, const Point3d& origin, double h,
                                        const std::array<int, 3>& n, int orientation)
{
  const float infinite = 1e9f;
  Fine_occupancy occ;
  occ.origin = origin;
  occ.h = h;
  occ.n = n;
  std::array<std::vector<float>, 3> per_axis, thick_in, thick_out;
  for(int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    per_axis[a].assign(occ.cells(), 0.f);
    thick_in[a].assign(occ.cells(), 0.f);
    thick_out[a].assign(occ.cells(), infinite);
    const auto hits = cast_rays(soup, a, origin[b], h, n[b], origin[c], h, n[c], orientation);
    std::vector<double> acc(n[a]), gap_acc(n[a]);
    std::vector<float> run(n[a]), gap_run(n[a]);
    for(int u = 0; u < n[b]; ++u)
      for(int v = 0; v < n[c]; ++v) {
        const auto& hv = hits[static_cast<std::size_t>(u) * n[c] + v];
        if(hv.empty()) continue;
        std::fill(acc.begin(), acc.end(), 0.0);
        std::fill(run.begin(), run.end(), 0.f);
        const std::vector<Interval> iv = inside_intervals(hv);
        accumulate_intervals(iv, origin[a], h, n[a], acc, &run);
        // bounded gaps between inside runs
        std::vector<Interval> gaps;
        for(std::size_t g = 1; g < iv.size(); ++g) gaps.emplace_back(iv[g - 1].second, iv[g].first);
        std::fill(gap_acc.begin(), gap_acc.end(), 0.0);
        std::fill(gap_run.begin(), gap_run.end(), 0.f);
        accumulate_intervals(gaps, origin[a], h, n[a], gap_acc, &gap_run);
        for(int m = 0; m < n[a]; ++m) {
          std::array<int, 3> ijk;
          ijk[a] = m;
          ijk[b] = u;
          ijk[c] = v;
          const std::size_t id = occ.index(ijk[0], ijk[1], ijk[2]);
          per_axis[a][id] = static_cast<float>(acc[m]);
          thick_in[a][id] = run[m];
          if(gap_run[m] > 0) thick_out[a][id] = gap_run[m];
        }
      }
  }
  occ.frac.resize(occ.cells());
  occ.inside_thickness.resize(occ.cells());
  occ.outside_thickness.resize(occ.cells());
  for(std::size_t i = 0; i < occ.cells(); ++i) {
    occ.frac[i] = median3(per_axis[0][i], per_axis[1][i], per_axis[2][i]);
    occ.inside_thickness[i] = median3(thick_in[0][i], thick_in[1][i], thick_in[2][i]);
    occ.outside_thickness[i] = median3(thick_out[0][i], thick_out[1][i], thick_out[2][i]);
  }
  return occ;
}

} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif
