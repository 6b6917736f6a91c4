// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The boundary squarelets of a polycube as plain quads (outward oriented), for fitting, distance
// measurements and quick OBJ output. The full surface structure is Polycube_surface.h.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_SQUARELET_SOUP_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_SQUARELET_SOUP_H

#include <CGAL/Polycube_cross_param/Polycube.h>

#include <array>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {

struct Squarelet
{
  Cell voxel;     // the voxel it bounds
  int axis;       // normal axis
  int sign;       // +1 or -1: outward normal direction along axis
  int line;       // index of its grid line along axis
  // grid vertices (indices) of its corners, counter-clockwise seen from outside
  std::array<Cell, 4> corners;
};

inline std::vector<Squarelet> squarelets(const Polycube& p)
{
  std::vector<Squarelet> out;
  for(const Cell& c : p.voxels())
    for(int a = 0; a < 3; ++a)
      for(int s : {-1, 1}) {
        Cell q = c;
        q[a] += s;
        if(p.is_voxel(q)) continue;
        Squarelet sq;
        sq.voxel = c;
        sq.axis = a;
        sq.sign = s;
        sq.line = c[a] + (s > 0 ? 1 : 0);
        const int b = (a + 1) % 3, d = (a + 2) % 3;
        // (e_b, e_d, e_a) is right-handed: corners in order b,d counter-clockwise about +a
        std::array<std::array<int, 2>, 4> uv{{{{0, 0}}, {{1, 0}}, {{1, 1}}, {{0, 1}}}};
        for(int k = 0; k < 4; ++k) {
          const auto& t = uv[s > 0 ? k : 3 - k];
          Cell v;
          v[a] = sq.line;
          v[b] = c[b] + t[0];
          v[d] = c[d] + t[1];
          sq.corners[k] = v;
        }
        out.push_back(sq);
      }
  return out;
}

inline std::array<double, 3> grid_point(const Polycube& p, const Cell& v)
{
  return {{p.grid_line(0, v[0]), p.grid_line(1, v[1]), p.grid_line(2, v[2])}};
}

// Writes the squarelets as an OBJ (quads, shared grid vertices); false on I/O failure.
inline bool write_squarelets_obj(const Polycube& p, const std::string& path)
{
  std::ofstream out(path);
  if(!out) return false;
  out.precision(17);
  std::map<Cell, int> id;
  const auto sq = squarelets(p);
  out << "# polycube surface: " << sq.size() << " squarelets\n";
  for(const Squarelet& s : sq)
    for(const Cell& v : s.corners)
      if(id.emplace(v, int(id.size()) + 1).second) {
        const auto x = grid_point(p, v);
        out << "v " << x[0] << ' ' << x[1] << ' ' << x[2] << '\n';
      }
  for(const Squarelet& s : sq)
    out << "f " << id[s.corners[0]] << ' ' << id[s.corners[1]] << ' ' << id[s.corners[2]] << ' '
        << id[s.corners[3]] << '\n';
  return bool(out);
}

} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif
