// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Machinery shared by the region moves of Compatible_remeshing.h and the region relaxation of the
// embedding repair (internal/Pair_polycube/embedding_repair.h): the vertices within k rings of a
// few seed vertices, in breadth-first order.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_COMPATIBLE_REMESHING_K_RING_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_COMPATIBLE_REMESHING_K_RING_H

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {

// The seed vertices, then the vertices within `rings` rings of them (breadth-first, ring after
// ring; `neighbours[v]` lists the neighbours of vertex v, any range of indices), each flagged in
// `inside` (one entry per vertex, all 0 on entry for the vertices reached; the caller clears them).
template <class Seeds, class Neighbours>
std::vector<std::size_t> k_ring_region(const Seeds& seeds, std::size_t rings, const Neighbours& neighbours,
                                       std::vector<char>& inside)
{
  std::vector<std::size_t> region;
  for(std::size_t v : seeds)
    if(!inside[v]) {
      inside[v] = 1;
      region.push_back(v);
    }
  for(std::size_t r = 0, begin = 0; r < rings; ++r) {
    const std::size_t end = region.size();
    for(std::size_t i = begin; i < end; ++i)
      for(std::size_t w : neighbours[region[i]])
        if(!inside[w]) {
          inside[w] = 1;
          region.push_back(w);
        }
    begin = end;
  }
  return region;
}

} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_COMPATIBLE_REMESHING_K_RING_H
