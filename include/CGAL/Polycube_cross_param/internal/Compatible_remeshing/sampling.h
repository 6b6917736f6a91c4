// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Machinery of Compatible_remeshing.h: the semi-regular grid on the squarelets of a polycube
// (welded along squarelet edges and at corners).
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_COMPATIBLE_REMESHING_SAMPLING_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_COMPATIBLE_REMESHING_SAMPLING_H

#include <CGAL/Polycube_cross_param/Polycube_surface.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <cstddef>
#include <map>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {
namespace compatible_remeshing {

using Point_3 = Exact_predicates_inexact_constructions_kernel::Point_3;

// The samples of a polycube surface: every squarelet is cut into n_u x n_v quads, two triangles
// each, counterclockwise seen from outside, where n_a = counts[a][i] is the number of parts of the
// grid cell i along axis a (the same for every squarelet edge of that slab, so squarelets sharing an
// edge share its samples). A sample is welded with every other at the same point of the refined
// integer lattice (the index of the sub-line along every axis), so samples on squarelet edges and
// corners are shared exactly.
struct Squarelet_grid
{
  std::vector<Point_3> points;                    // positions on the polycube
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<std::size_t> triangle_squarelet;    // the squarelet of every triangle
  std::vector<std::array<double, 3>> triangle_normal; // the outward normal of that squarelet
};

// Cell counts with `n` parts in every cell of every axis.
inline std::array<std::vector<std::size_t>, 3> uniform_counts(const Polycube& p, std::size_t n)
{
  std::array<std::vector<std::size_t>, 3> c;
  for(int a = 0; a < 3; ++a)
    c[std::size_t(a)].assign(std::size_t(p.number_of_cells(a)), n);
  return c;
}

inline Squarelet_grid sample_squarelets(const Polycube_surface<>& surface,
                                        const std::array<std::vector<std::size_t>, 3>& counts)
{
  using Surface = Polycube_surface<>;
  Squarelet_grid g;
  std::map<std::array<long long, 3>, std::size_t> index;
  const auto axis = surface.normal_axis_map();
  const auto sign = surface.normal_sign_map();
  // The first sub-line of every grid line, per axis.
  std::array<std::vector<long long>, 3> offset;
  for(std::size_t a = 0; a < 3; ++a) {
    offset[a].push_back(0);
    for(std::size_t c : counts[a])
      offset[a].push_back(offset[a].back() + static_cast<long long>(c));
  }
  std::vector<std::size_t> local;
  for(typename Surface::face_descriptor f : faces(surface.mesh())) {
    const int a = axis[f], s = sign[f], u = (a + 1) % 3, v = (a + 2) % 3;
    const Cell lo = surface.lower_grid_vertex(f);
    const std::size_t nu = counts[std::size_t(u)][std::size_t(lo[std::size_t(u)])];
    const std::size_t nv = counts[std::size_t(v)][std::size_t(lo[std::size_t(v)])];
    local.assign((nu + 1) * (nv + 1), 0);
    for(std::size_t j = 0; j <= nv; ++j)
      for(std::size_t i = 0; i <= nu; ++i) {
        std::array<long long, 3> key;
        key[std::size_t(a)] = offset[std::size_t(a)][std::size_t(lo[std::size_t(a)])];
        key[std::size_t(u)] = offset[std::size_t(u)][std::size_t(lo[std::size_t(u)])] + static_cast<long long>(i);
        key[std::size_t(v)] = offset[std::size_t(v)][std::size_t(lo[std::size_t(v)])] + static_cast<long long>(j);
        const auto ins = index.emplace(key, g.points.size());
        if(ins.second) {
          // Exact at the ends of a squarelet edge, so welded samples have one position.
          const double ps = i == nu ? 1.0 : static_cast<double>(i) / static_cast<double>(nu);
          const double pt = j == nv ? 1.0 : static_cast<double>(j) / static_cast<double>(nv);
          g.points.push_back(surface.point(Polycube_point{f, ps, pt}));
        }
        local[j * (nu + 1) + i] = ins.first->second;
      }
    std::array<double, 3> normal{{0, 0, 0}};
    normal[std::size_t(a)] = s;
    // (u, v, a) is right-handed: increasing s then t is counterclockwise seen from +a.
    for(std::size_t j = 0; j < nv; ++j)
      for(std::size_t i = 0; i < nu; ++i) {
        const std::size_t p00 = local[j * (nu + 1) + i], p10 = local[j * (nu + 1) + i + 1];
        const std::size_t p01 = local[(j + 1) * (nu + 1) + i], p11 = local[(j + 1) * (nu + 1) + i + 1];
        if(s > 0) {
          g.triangles.push_back({{p00, p10, p11}});
          g.triangles.push_back({{p00, p11, p01}});
        } else {
          g.triangles.push_back({{p00, p11, p10}});
          g.triangles.push_back({{p00, p01, p11}});
        }
        for(int k = 0; k < 2; ++k) {
          g.triangle_squarelet.push_back(std::size_t(f));
          g.triangle_normal.push_back(normal);
        }
      }
  }
  return g;
}

// The uniform grid: `n` x `n` quads per squarelet.
inline Squarelet_grid sample_squarelets(const Polycube_surface<>& surface, std::size_t n)
{
  return sample_squarelets(surface, uniform_counts(surface.polycube(), n));
}

} // namespace compatible_remeshing
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_COMPATIBLE_REMESHING_SAMPLING_H
