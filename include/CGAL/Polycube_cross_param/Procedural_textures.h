// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_PROCEDURAL_TEXTURES_H
#define CGAL_POLYCUBE_CROSS_PARAM_PROCEDURAL_TEXTURES_H

#include <CGAL/Polycube_cross_param/Polycube.h>
#include <CGAL/Polycube_cross_param/Polycube_texture_atlas.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief A 3D checkerboard: space is cut into cubes of side `cell_size` from `origin`, coloured
`first` and `second` alternately (by the parity of the sum of the three cube indices).

Use it with `Polycube_texture_atlas::bake_from_position()` when the source has no texture.
*/
struct Checkerboard_3d
{
  double cell_size = 1;                         ///< side of the cubes, > 0
  std::array<double, 3> origin{{0, 0, 0}};      ///< a corner of a cube
  Color first{{0.92, 0.92, 0.92}};              ///< colour of the cube at `origin` (index sum even)
  Color second{{0.12, 0.20, 0.45}};             ///< colour of the other cubes (index sum odd)

  /*!
  \brief returns the colour at a point.
  \tparam Point a point type with `x()`, `y()`, `z()`
  \param p the point
  \return `first` or `second`
  */
  template <class Point>
  Color operator()(const Point& p) const
  {
    const double x[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    long sum = 0;
    for(int a = 0; a < 3; ++a)
      sum += static_cast<long>(std::floor((x[a] - origin[static_cast<std::size_t>(a)]) / cell_size));
    return (sum % 2 == 0) ? first : second;
  }
};

/*!
\brief A smooth colour by position: each of R, G, B is the corresponding coordinate mapped
linearly from `[lo, hi]` to `[0, 1]` (clamped).
*/
struct Position_color
{
  std::array<double, 3> lo{{0, 0, 0}}; ///< the coordinates that map to 0
  std::array<double, 3> hi{{1, 1, 1}}; ///< the coordinates that map to 1 (each > the `lo` one)

  /*!
  \brief returns the colour at a point.
  \tparam Point a point type with `x()`, `y()`, `z()`
  \param p the point
  \return `(p - lo) / (hi - lo)`, clamped to [0, 1]
  */
  template <class Point>
  Color operator()(const Point& p) const
  {
    const double x[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    Color c;
    for(std::size_t a = 0; a < 3; ++a)
      c[a] = std::clamp((x[a] - lo[a]) / (hi[a] - lo[a]), 0.0, 1.0);
    return c;
  }
};

/*!
\brief returns the colour by position spanning the bounding box of a polycube's grid.
\param polycube the polycube
\return a `Position_color` with `lo`, `hi` the first and last grid lines of each axis
*/
inline Position_color position_color(const Polycube& polycube)
{
  Position_color c;
  for(int a = 0; a < 3; ++a) {
    c.lo[static_cast<std::size_t>(a)] = polycube.grid_lines(a).front();
    c.hi[static_cast<std::size_t>(a)] = polycube.grid_lines(a).back();
  }
  return c;
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_PROCEDURAL_TEXTURES_H
