// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Choice of rectilinear grid lines among the lines of a fine occupancy grid, minimising the
// volume of the symmetric difference between the mesh and the voxel set, weighted: leaving out
// inside volume costs weight_in per unit, covering outside volume weight_out. For a fixed grid
// the voxel set "coarse cell is a voxel when its weighted inside exceeds its weighted outside"
// is optimal cell by cell, so the cost of a grid is sum over coarse cells of min(both).
//
// Search: start from a dense grid (every `step` fine lines), then remove lines greedily, one
// at a time, the line whose removal increases the cost least (merging two slabs); once few lines
// are left, each removal is followed by a coordinate-descent sweep that moves every line to its
// best fine position between its neighbours. Removal keeps the lines that sit on limb and body
// boundaries, where a single inserted line would not pay off (a thin leg needs two lines).
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_GRID_LINE_OPTIMIZER_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_GRID_LINE_OPTIMIZER_H

#include <CGAL/Polycube_cross_param/internal/Winding_occupancy.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {

// Lines as fine-grid indices, per axis, strictly increasing; the first and last are the fine
// grid's bounds and never move.
using Fine_lines = std::array<std::vector<int>, 3>;

class Grid_line_optimizer
{
public:
  // `weight_in[i]` / `weight_out[i]`: cost per unit volume of leaving the inside part of fine
  // cell i out of the voxel set / of covering its outside part (1 gives the plain symmetric
  // difference).
  Grid_line_optimizer(const Fine_occupancy& occ, const std::vector<float>& weight_in,
                      const std::vector<float>& weight_out)
    : n_(occ.n)
  {
    const std::size_t total = std::size_t(n_[0] + 1) * (n_[1] + 1) * (n_[2] + 1);
    for(auto* t : {&F_, &A_, &B_}) t->assign(total, 0.0);
    for(int i = 1; i <= n_[0]; ++i)
      for(int j = 1; j <= n_[1]; ++j)
        for(int k = 1; k <= n_[2]; ++k) {
          const std::size_t id = occ.index(i - 1, j - 1, k - 1);
          const double f = occ.frac[id];
          accumulate(F_, i, j, k, f);
          accumulate(A_, i, j, k, f * weight_in[id]);
          accumulate(B_, i, j, k, (1 - f) * weight_out[id]);
        }
  }

  const std::array<int, 3>& fine_size() const { return n_; }

  // inside volume (fine-cell units) of the fine box [lo, hi), and its two weighted costs
  double inside(const std::array<int, 3>& lo, const std::array<int, 3>& hi) const { return box(F_, lo, hi); }
  double cost_excluded(const std::array<int, 3>& lo, const std::array<int, 3>& hi) const { return box(A_, lo, hi); }
  double cost_included(const std::array<int, 3>& lo, const std::array<int, 3>& hi) const { return box(B_, lo, hi); }

  struct Tables
  {
    std::vector<double> in, vol, excl, incl; // per coarse cell, index (a*m1 + b)*m2 + c
  };

  Tables coarse_tables(const Fine_lines& L) const
  {
    Tables t;
    const int m0 = int(L[0].size()) - 1, m1 = int(L[1].size()) - 1, m2 = int(L[2].size()) - 1;
    const std::size_t cells = std::size_t(m0) * m1 * m2;
    for(auto* v : {&t.in, &t.vol, &t.excl, &t.incl}) v->resize(cells);
    std::size_t id = 0;
    for(int a = 0; a < m0; ++a)
      for(int b = 0; b < m1; ++b)
        for(int c = 0; c < m2; ++c, ++id) {
          const std::array<int, 3> lo{{L[0][a], L[1][b], L[2][c]}}, hi{{L[0][a + 1], L[1][b + 1], L[2][c + 1]}};
          t.in[id] = inside(lo, hi);
          t.vol[id] = double(hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
          t.excl[id] = cost_excluded(lo, hi);
          t.incl[id] = cost_included(lo, hi);
        }
    return t;
  }

  double cost(const Fine_lines& L) const
  {
    const Tables t = coarse_tables(L);
    double c = 0;
    for(std::size_t i = 0; i < t.in.size(); ++i) c += std::min(t.excl[i], t.incl[i]);
    return c;
  }

  // Removes the interior line whose removal increases the cost least; false if none is left.
  bool remove_one(Fine_lines& L) const
  {
    const Tables t = coarse_tables(L);
    const std::vector<double>& in = t.excl;
    const std::vector<double>& vol = t.incl;
    const std::array<int, 3> m{{int(L[0].size()) - 1, int(L[1].size()) - 1, int(L[2].size()) - 1}};
    double best = std::numeric_limits<double>::max();
    int best_axis = -1, best_line = -1;
    for(int a = 0; a < 3; ++a) {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      for(int l = 1; l < m[a]; ++l) {
        double d = 0;
        for(int u = 0; u < m[b]; ++u)
          for(int v = 0; v < m[c]; ++v) {
            std::array<int, 3> p, q;
            p[a] = l - 1;
            q[a] = l;
            p[b] = q[b] = u;
            p[c] = q[c] = v;
            const std::size_t ip = (std::size_t(p[0]) * m[1] + p[1]) * m[2] + p[2];
            const std::size_t iq = (std::size_t(q[0]) * m[1] + q[1]) * m[2] + q[2];
            const double e1 = in[ip], e2 = in[iq], c1 = vol[ip], c2 = vol[iq];
            d += std::min(e1 + e2, c1 + c2) - std::min(e1, c1) - std::min(e2, c2);
          }
        if(d < best) {
          best = d;
          best_axis = a;
          best_line = l;
        }
      }
    }
    if(best_axis < 0) return false;
    L[best_axis].erase(L[best_axis].begin() + best_line);
    return true;
  }

  // One sweep of coordinate descent; returns the cost decrease.
  double descend(Fine_lines& L) const
  {
    double gain = 0;
    for(int a = 0; a < 3; ++a) {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      for(std::size_t l = 1; l + 1 < L[a].size(); ++l) {
        double cur = 0, best = std::numeric_limits<double>::max();
        int best_p = L[a][l];
        for(int p = L[a][l - 1] + 1; p < L[a][l + 1]; ++p) {
          const double cp = slab_pair_cost(L, a, b, c, l, p);
          if(p == L[a][l]) cur = cp;
          if(cp < best - 1e-12) {
            best = cp;
            best_p = p;
          }
        }
        if(best_p != L[a][l] && best < cur) {
          gain += cur - best;
          L[a][l] = best_p;
        }
      }
    }
    return gain;
  }

private:
  std::size_t at(int i, int j, int k) const
  {
    return (std::size_t(i) * (n_[1] + 1) + j) * (n_[2] + 1) + k;
  }
  void accumulate(std::vector<double>& P, int i, int j, int k, double value) const
  {
    P[at(i, j, k)] = value + P[at(i - 1, j, k)] + P[at(i, j - 1, k)] + P[at(i, j, k - 1)] -
                     P[at(i - 1, j - 1, k)] - P[at(i - 1, j, k - 1)] - P[at(i, j - 1, k - 1)] +
                     P[at(i - 1, j - 1, k - 1)];
  }
  double box(const std::vector<double>& P, const std::array<int, 3>& lo, const std::array<int, 3>& hi) const
  {
    return P[at(hi[0], hi[1], hi[2])] - P[at(lo[0], hi[1], hi[2])] - P[at(hi[0], lo[1], hi[2])] -
           P[at(hi[0], hi[1], lo[2])] + P[at(lo[0], lo[1], hi[2])] + P[at(lo[0], hi[1], lo[2])] +
           P[at(hi[0], lo[1], lo[2])] - P[at(lo[0], lo[1], lo[2])];
  }

  // cost of the two slabs [L[a][l-1], p) and [p, L[a][l+1]) along a
  double slab_pair_cost(const Fine_lines& L, int a, int b, int c, std::size_t l, int p) const
  {
    double total = 0;
    for(std::size_t u = 0; u + 1 < L[b].size(); ++u)
      for(std::size_t v = 0; v + 1 < L[c].size(); ++v) {
        std::array<int, 3> lo, hi;
        lo[b] = L[b][u];
        hi[b] = L[b][u + 1];
        lo[c] = L[c][v];
        hi[c] = L[c][v + 1];
        lo[a] = L[a][l - 1];
        hi[a] = p;
        total += std::min(box(A_, lo, hi), box(B_, lo, hi));
        lo[a] = p;
        hi[a] = L[a][l + 1];
        total += std::min(box(A_, lo, hi), box(B_, lo, hi));
      }
    return total;
  }

  std::array<int, 3> n_;
  std::vector<double> F_, A_, B_; // prefix sums: inside volume, weighted inside, weighted outside
};

} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif
