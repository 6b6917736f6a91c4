// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Shape overlap of two closed meshes under the 24 axis-aligned rotations.
//
// Each mesh is normalized by its own volume centroid c and the cube root r of its volume (both
// rotation invariant, so the normalization of the target does not depend on the rotation tried,
// unlike bounding boxes). Both normalized solids are then voxelized on ONE grid of N^3 cubic cells
// centred on the origin: the grid is symmetric under the 24 rotations of the cube, which map cells
// to cells, so every candidate is scored exactly on the same samples without re-voxelizing. The
// per-cell inside fraction comes from exact winding numbers along axis-parallel rays with a vote
// over the three axes (internal/Winding_occupancy.h), which is robust to local self-intersections.
// Score: soft intersection over union, sum(min(a, b)) / sum(max(a, b)), in [0, 1], after the
// best translation of the rotated target by whole cells (greedy ascent from the centroids).
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_ALIGNMENT_OVERLAP_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_ALIGNMENT_OVERLAP_H

#include <CGAL/Polycube_cross_param/internal/Indexed_triangles.h>
#include <CGAL/Polycube_cross_param/internal/Winding_occupancy.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {

// Volume and volume centroid of a closed triangle soup (divergence theorem), computed relative
// to a reference point (the bounding-box centre) so that far-away meshes keep their precision.
struct Volume_moments
{
  double volume = 0; // signed: > 0 for an outward-oriented mesh
  Point3d centroid{{0, 0, 0}};
};

inline Volume_moments volume_moments(const Indexed_triangles& m)
{
  const std::array<double, 6> b = m.bbox();
  const Point3d o{{0.5 * (b[0] + b[3]), 0.5 * (b[1] + b[4]), 0.5 * (b[2] + b[5])}};
  double v = 0;
  Point3d s{{0, 0, 0}};
  for(const auto& t : m.triangles) {
    Point3d p[3];
    for(int k = 0; k < 3; ++k)
      for(int a = 0; a < 3; ++a)
        p[k][a] = m.points[t[k]][a] - o[a];
    const double det = p[0][0] * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) -
                       p[0][1] * (p[1][0] * p[2][2] - p[1][2] * p[2][0]) +
                       p[0][2] * (p[1][0] * p[2][1] - p[1][1] * p[2][0]);
    v += det;
    for(int a = 0; a < 3; ++a)
      s[a] += det * (p[0][a] + p[1][a] + p[2][a]);
  }
  Volume_moments out;
  out.volume = v / 6.0;
  for(int a = 0; a < 3; ++a)
    out.centroid[a] = (v != 0 ? s[a] / (4.0 * v) : 0.0) + o[a];
  return out;
}

// The soup of a mesh in normalized coordinates (p - c) / r.
inline Triangle_soup normalized_soup(const Indexed_triangles& m, const Point3d& c, double r)
{
  Triangle_soup s;
  s.corners.reserve(3 * m.triangles.size());
  for(const auto& t : m.triangles)
    for(std::size_t v : t)
      s.corners.push_back({{(m.points[v][0] - c[0]) / r, (m.points[v][1] - c[1]) / r,
                            (m.points[v][2] - c[2]) / r}});
  return s;
}

inline double max_abs_coordinate(const Triangle_soup& s)
{
  double L = 0;
  for(const Point3d& p : s.corners)
    for(int a = 0; a < 3; ++a)
      L = std::max(L, std::abs(p[a]));
  return L;
}

// Inside fractions of the N^3 cells of the cube [-L, L]^3.
inline std::vector<float> symmetric_occupancy(const Triangle_soup& s, double L, int N,
                                              int orientation)
{
  const double h = 2 * L / N;
  return compute_occupancy(s, Point3d{{-L, -L, -L}}, h, std::array<int, 3>{{N, N, N}}, orientation)
      .frac;
}

// Soft IoU of source occupancy a and target occupancy b rotated by the integer matrix R
// (row-major, maps target coordinates to source coordinates) and then shifted by `shift` cells:
// sum(min) / (sum(a) + sum(b) - sum(min)); target mass shifted out of the grid still counts in
// the union through sum(b).
inline double rotated_overlap(const std::vector<float>& a, double sum_a,
                              const std::vector<float>& b, double sum_b, int N,
                              const std::array<int, 9>& R,
                              const std::array<int, 3>& shift = {{0, 0, 0}})
{
  double inter = 0;
  const int M = N - 1;
  for(int i = 0; i < N; ++i)
    for(int j = 0; j < N; ++j)
      for(int k = 0; k < N; ++k) {
        const std::size_t ia = (static_cast<std::size_t>(i) * N + j) * N + k;
        if(a[ia] == 0)
          continue;
        // cell centre in doubled index units, centred (odd integers), minus the shift
        const int d[3] = {2 * (i - shift[0]) - M, 2 * (j - shift[1]) - M, 2 * (k - shift[2]) - M};
        int e[3];
        bool inside = true;
        for(int r = 0; r < 3; ++r) {
          e[r] = (R[0 * 3 + r] * d[0] + R[1 * 3 + r] * d[1] + R[2 * 3 + r] * d[2] + M) / 2; // R^T d
          inside = inside && e[r] >= 0 && e[r] < N;
        }
        if(!inside)
          continue;
        const std::size_t ib = (static_cast<std::size_t>(e[0]) * N + e[1]) * N + e[2];
        inter += std::min(a[ia], b[ib]);
      }
  const double uni = sum_a + sum_b - inter;
  return uni > 0 ? inter / uni : 0.0;
}

// Best integer shift (in cells) of the rotated target by greedy ascent over the 6 axis steps,
// starting at no shift, each coordinate within +-max_shift. Returns the score; `shift` is set.
inline double best_shift_overlap(const std::vector<float>& a, double sum_a,
                                 const std::vector<float>& b, double sum_b, int N,
                                 const std::array<int, 9>& R, int max_shift,
                                 std::array<int, 3>& shift)
{
  shift = {{0, 0, 0}};
  double best = rotated_overlap(a, sum_a, b, sum_b, N, R, shift);
  for(bool improved = true; improved;) {
    improved = false;
    std::array<int, 3> best_s = shift;
    for(int axis = 0; axis < 3; ++axis)
      for(int step : {-1, 1}) {
        std::array<int, 3> s = shift;
        s[axis] += step;
        if(std::abs(s[axis]) > max_shift)
          continue;
        const double v = rotated_overlap(a, sum_a, b, sum_b, N, R, s);
        if(v > best) {
          best = v;
          best_s = s;
          improved = true;
        }
      }
    shift = best_s;
  }
  return best;
}

// Distributions of the occupancy along the three axes of the N^3 grid, each summing to 1.
inline std::array<std::vector<double>, 3> axis_profiles(const std::vector<float>& o, int N)
{
  std::array<std::vector<double>, 3> p;
  for(auto& v : p)
    v.assign(static_cast<std::size_t>(N), 0.0);
  double sum = 0;
  for(int i = 0; i < N; ++i)
    for(int j = 0; j < N; ++j)
      for(int k = 0; k < N; ++k) {
        const double x = o[(static_cast<std::size_t>(i) * N + j) * N + k];
        p[0][static_cast<std::size_t>(i)] += x;
        p[1][static_cast<std::size_t>(j)] += x;
        p[2][static_cast<std::size_t>(k)] += x;
        sum += x;
      }
  if(sum > 0)
    for(auto& v : p)
      for(double& x : v)
        x /= sum;
  return p;
}

// Sum over the source axes of the earth mover's distance (in cells) between the source profile
// and the target profile that the rotation R (row-major, target to source) brings onto that
// axis, reversed for a negative entry.
inline double rotated_profile_distance(const std::array<std::vector<double>, 3>& ps,
                                       const std::array<std::vector<double>, 3>& pt,
                                       const std::array<int, 9>& R)
{
  double d = 0;
  for(int r = 0; r < 3; ++r) {
    int col = 0, sign = 1;
    for(int c = 0; c < 3; ++c)
      if(R[3 * r + c] != 0) {
        col = c;
        sign = R[3 * r + c];
      }
    const std::vector<double>& s = ps[static_cast<std::size_t>(r)];
    const std::vector<double>& t = pt[static_cast<std::size_t>(col)];
    const std::size_t n = s.size();
    double cs = 0, ct = 0;
    for(std::size_t i = 0; i < n; ++i) {
      cs += s[i];
      ct += t[sign > 0 ? i : n - 1 - i];
      d += std::abs(cs - ct);
    }
  }
  return d;
}

inline double total(const std::vector<float>& v)
{
  double s = 0;
  for(float x : v)
    s += x;
  return s;
}

} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif
