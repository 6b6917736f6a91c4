// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Dense voxel sets on a rectilinear grid: largest face-connected component, cavity filling,
// repair of non-manifold contacts, Euler characteristic / genus of the boundary surface.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_VOXEL_SET_REPAIR_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_VOXEL_SET_REPAIR_H

#include <algorithm>
#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {

struct Dense_voxels
{
  std::array<int, 3> m{{0, 0, 0}};
  std::vector<unsigned char> in; // index (i*m1 + j)*m2 + k

  Dense_voxels() = default;
  explicit Dense_voxels(const std::array<int, 3>& dims)
      : m(dims), in(static_cast<std::size_t>(dims[0]) * dims[1] * dims[2], 0) {}

  std::size_t index(int i, int j, int k) const
  {
    return (static_cast<std::size_t>(i) * m[1] + j) * m[2] + k;
  }
  bool inside_grid(int i, int j, int k) const
  {
    return i >= 0 && j >= 0 && k >= 0 && i < m[0] && j < m[1] && k < m[2];
  }
  bool get(int i, int j, int k) const { return inside_grid(i, j, k) && in[index(i, j, k)] != 0; }
  void set(int i, int j, int k, bool v) { in[index(i, j, k)] = v ? 1 : 0; }
  std::size_t count() const { return static_cast<std::size_t>(std::count(in.begin(), in.end(), 1)); }
  std::array<int, 3> cell(std::size_t id) const
  {
    const int k = static_cast<int>(id % m[2]);
    const int j = static_cast<int>((id / m[2]) % m[1]);
    const int i = static_cast<int>(id / (static_cast<std::size_t>(m[1]) * m[2]));
    return {{i, j, k}};
  }
};

// Whether the 2x2x2 block configuration `mask` (bit dx + 2dy + 4dz set = cell inside) around a
// grid vertex gives a manifold surface there: the inside cells and the outside cells of the
// block are each face-connected within the block (or the block is uniform). This also rejects
// every edge contact at the vertex's incident edges.
inline bool block_is_manifold(unsigned mask)
{
  static const std::array<bool, 256> table = [] {
    std::array<bool, 256> t{};
    auto connected = [](unsigned s) {
      if(s == 0) return true;
      unsigned first = 0;
      while(!(s >> first & 1u)) ++first;
      unsigned seen = 1u << first, frontier = seen;
      while(frontier) {
        unsigned next = 0;
        for(unsigned c = 0; c < 8; ++c)
          if(frontier >> c & 1u)
            for(unsigned d : {1u, 2u, 4u}) {
              const unsigned nb = c ^ d;
              if((s >> nb & 1u) && !(seen >> nb & 1u)) next |= 1u << nb;
            }
        seen |= next;
        frontier = next;
      }
      return seen == s;
    };
    for(unsigned s = 0; s < 256; ++s) t[s] = connected(s) && connected(~s & 255u);
    return t;
  }();
  return table[mask & 255u];
}

inline unsigned block_mask(const Dense_voxels& v, int i, int j, int k) // vertex (i,j,k)
{
  unsigned mask = 0;
  for(unsigned b = 0; b < 8; ++b)
    if(v.get(i - 1 + int(b & 1u), j - 1 + int(b >> 1 & 1u), k - 1 + int(b >> 2 & 1u)))
      mask |= 1u << b;
  return mask;
}

inline std::vector<std::array<int, 3>> non_manifold_vertices(const Dense_voxels& v)
{
  std::vector<std::array<int, 3>> out;
  for(int i = 0; i <= v.m[0]; ++i)
    for(int j = 0; j <= v.m[1]; ++j)
      for(int k = 0; k <= v.m[2]; ++k)
        if(!block_is_manifold(block_mask(v, i, j, k))) out.push_back({{i, j, k}});
  return out;
}

// Keeps only the largest face-connected component; returns the number of components before.
inline std::size_t keep_largest_component(Dense_voxels& v)
{
  std::vector<int> label(v.in.size(), -1);
  std::vector<std::size_t> sizes;
  std::vector<std::size_t> stack;
  for(std::size_t s = 0; s < v.in.size(); ++s) {
    if(!v.in[s] || label[s] >= 0) continue;
    const int l = static_cast<int>(sizes.size());
    sizes.push_back(0);
    stack.assign(1, s);
    label[s] = l;
    while(!stack.empty()) {
      const std::size_t id = stack.back();
      stack.pop_back();
      ++sizes[l];
      const auto c = v.cell(id);
      for(int d = 0; d < 6; ++d) {
        std::array<int, 3> q = c;
        q[d / 2] += (d % 2) ? 1 : -1;
        if(!v.get(q[0], q[1], q[2])) continue;
        const std::size_t qi = v.index(q[0], q[1], q[2]);
        if(label[qi] < 0) {
          label[qi] = l;
          stack.push_back(qi);
        }
      }
    }
  }
  if(sizes.size() <= 1) return sizes.size();
  const int best = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  for(std::size_t s = 0; s < v.in.size(); ++s)
    if(label[s] != best) v.in[s] = 0;
  return sizes.size();
}

// Fills every empty cell not face-connected to the outside of the grid; returns how many.
inline std::size_t fill_cavities(Dense_voxels& v)
{
  std::vector<unsigned char> outside(v.in.size(), 0);
  std::vector<std::size_t> stack;
  for(std::size_t s = 0; s < v.in.size(); ++s) {
    if(v.in[s]) continue;
    const auto c = v.cell(s);
    if(c[0] == 0 || c[1] == 0 || c[2] == 0 || c[0] == v.m[0] - 1 || c[1] == v.m[1] - 1 ||
       c[2] == v.m[2] - 1) {
      outside[s] = 1;
      stack.push_back(s);
    }
  }
  while(!stack.empty()) {
    const std::size_t id = stack.back();
    stack.pop_back();
    const auto c = v.cell(id);
    for(int d = 0; d < 6; ++d) {
      std::array<int, 3> q = c;
      q[d / 2] += (d % 2) ? 1 : -1;
      if(!v.inside_grid(q[0], q[1], q[2])) continue;
      const std::size_t qi = v.index(q[0], q[1], q[2]);
      if(!v.in[qi] && !outside[qi]) {
        outside[qi] = 1;
        stack.push_back(qi);
      }
    }
  }
  std::size_t filled = 0;
  for(std::size_t s = 0; s < v.in.size(); ++s)
    if(!v.in[s] && !outside[s]) {
      v.in[s] = 1;
      ++filled;
    }
  return filled;
}

// Euler characteristic V - E + F of the boundary surface (meaningful when it is manifold).
inline long euler_characteristic(const Dense_voxels& v)
{
  long F = 0, E = 0, V = 0;
  for(int i = 0; i <= v.m[0]; ++i)
    for(int j = 0; j <= v.m[1]; ++j)
      for(int k = 0; k <= v.m[2]; ++k) {
        const unsigned mask = block_mask(v, i, j, k);
        if(mask != 0 && mask != 255u) ++V;
        // the three grid edges leaving (i,j,k) in +x, +y, +z, each with its 4 cells
        for(int a = 0; a < 3; ++a) {
          const int b = (a + 1) % 3, c = (a + 2) % 3;
          int cnt = 0;
          for(int q = 0; q < 4; ++q) {
            std::array<int, 3> p{{i, j, k}};
            p[b] -= (q & 1) ? 0 : 1;
            p[c] -= (q & 2) ? 0 : 1;
            cnt += v.get(p[0], p[1], p[2]) ? 1 : 0;
          }
          if(cnt != 0 && cnt != 4) ++E;
          // face with normal a at (i,j,k): between cell (..a-1..) and (..a..)
          std::array<int, 3> p{{i, j, k}}, q{{i, j, k}};
          q[a] -= 1;
          if(v.get(p[0], p[1], p[2]) != v.get(q[0], q[1], q[2])) ++F;
        }
      }
  return V - E + F;
}

// Repairs the non-manifold vertices by flipping cells of their 2x2x2 blocks (adding or removing
// a voxel). Among the flips that make the vertex manifold, chooses the one leaving the fewest
// non-manifold vertices around the flipped cell, then the smallest cost `flip_cost(cell id)`.
// Cells in `frozen_out` (the grid border) are never added. Returns false if it did not
// converge within `max_passes`.
inline bool repair_contacts(Dense_voxels& v, const std::function<double(std::size_t)>& flip_cost,
                            int max_passes = 64)
{
  auto bad_around_cell = [&](int i, int j, int k) {
    int bad = 0;
    for(int b = 0; b < 8; ++b)
      if(!block_is_manifold(block_mask(v, i + (b & 1), j + (b >> 1 & 1), k + (b >> 2 & 1)))) ++bad;
    return bad;
  };
  for(int pass = 0; pass < max_passes; ++pass) {
    const auto bad = non_manifold_vertices(v);
    if(bad.empty()) return true;
    for(const auto& p : bad) {
      if(block_is_manifold(block_mask(v, p[0], p[1], p[2]))) continue; // fixed meanwhile
      int best_b = -1;
      int best_bad = std::numeric_limits<int>::max();
      double best_cost = std::numeric_limits<double>::max();
      for(int b = 0; b < 8; ++b) {
        const int i = p[0] - 1 + (b & 1), j = p[1] - 1 + (b >> 1 & 1), k = p[2] - 1 + (b >> 2 & 1);
        if(!v.inside_grid(i, j, k)) continue;
        const std::size_t id = v.index(i, j, k);
        v.in[id] ^= 1;
        if(block_is_manifold(block_mask(v, p[0], p[1], p[2]))) {
          const int nb = bad_around_cell(i, j, k);
          const double cost = flip_cost(id);
          if(nb < best_bad || (nb == best_bad && cost < best_cost)) {
            best_b = b;
            best_bad = nb;
            best_cost = cost;
          }
        }
        v.in[id] ^= 1;
      }
      if(best_b < 0) continue;
      v.in[v.index(p[0] - 1 + (best_b & 1), p[1] - 1 + (best_b >> 1 & 1),
                   p[2] - 1 + (best_b >> 2 & 1))] ^= 1;
    }
  }
  return non_manifold_vertices(v).empty();
}

} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif
