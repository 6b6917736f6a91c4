// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_CROSS_PARAMETERIZATION_REPORT_H
#define CGAL_POLYCUBE_CROSS_PARAM_CROSS_PARAMETERIZATION_REPORT_H

/*!
\file Cross_parameterization_report.h
\brief The quality figures of `report.json` (issue 6 item 9): for each polycube map and for the
cross map, whether it is bijective, its flipped triangles and its distortion; the cross map's are
measured on the semi-regular pair (the compatible remeshes), as in Fan et al.'s Table 1.
*/

#include <CGAL/Polycube_cross_param/Cross_map.h>
#include <CGAL/Polycube_cross_param/Distortion_metrics.h>
#include <CGAL/Polycube_cross_param/Polycube_map.h>
#include <CGAL/Polycube_cross_param/Shape_interpolation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/iterator.h>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief Bijectivity, flips and distortion of one map, the fields of `source_map`, `target_map` and
`cross_map` in `report.json`.
*/
struct Map_quality
{
  bool bijective = false;          ///< the map is certified bijective (see where it is filled)
  std::size_t flipped = 0;         ///< triangles whose image has the wrong orientation
  double e_angle = 0;              ///< `Distortion_result::e_angle`
  double e_area = 0;               ///< `Distortion_result::e_area`
  double l2_stretch = 0;           ///< `Distortion_result::l2_stretch`
  double l2_efficiency = 0;        ///< `Distortion_result::l2_efficiency`
  double linf_stretch = 0;         ///< `Distortion_result::linf_stretch`
  double symmetric_dirichlet = 0;  ///< `Distortion_result::symmetric_dirichlet`
};

/*!
\brief returns the quality figures of a distortion measurement.
\param bijective whether the map is certified bijective
\param d the distortion (its `flipped` count is copied)
\return the figures
*/
inline Map_quality make_map_quality(bool bijective, const Distortion_result& d)
{
  Map_quality q;
  q.bijective = bijective;
  q.flipped = d.flipped;
  q.e_angle = d.e_angle;
  q.e_area = d.e_area;
  q.l2_stretch = d.l2_stretch;
  q.l2_efficiency = d.l2_efficiency;
  q.linf_stretch = d.linf_stretch;
  q.symmetric_dirichlet = d.symmetric_dirichlet;
  return q;
}

/*!
\brief returns the quality figures of a polycube map: `bijective` and `flipped` from its exact
certificate, the distortion from `Polycube_map::distortion()` (mesh to polycube, equal-area
normalization).
\param map the polycube map
\return the figures
*/
inline Map_quality polycube_map_quality(const Polycube_map& map)
{
  Map_quality q = make_map_quality(map.certificate().bijective, map.distortion());
  q.flipped = map.certificate().flipped;
  return q;
}

/*!
\brief computes the distortion of the map between the two meshes of a semi-regular pair (one
connectivity, source and target positions), the target scaled to the source's area, with the flips
decided against the target surface.

A triangle is flipped when the exact sign of \f$((q_1-q_0)\times(q_2-q_0))\cdot n\f$ is negative,
\f$q_i\f$ its target positions and \f$n\f$ the sum of the unit normals of the target faces its
three vertices lie in (`target_locations`): its normal opposes the target surface's normal there.
\tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
\param triangles the connectivity of the pair
\param source_points the positions on the source
\param target_points the positions on the target (same order)
\param target_mesh the target mesh, whose face order `target_locations` uses
\param target_locations the face of the target every vertex lies in
\return the metrics (`Distortion_options` defaults: equal-area normalization)
\throws Cross_parameterization_error with code `incompatible_positions` when the sizes differ or
a triangle names a missing vertex
*/
template <class TriangleMesh>
Distortion_result semi_regular_distortion(const std::vector<Index_triangle>& triangles,
                                          const std::vector<Exact_predicates_inexact_constructions_kernel::Point_3>& source_points,
                                          const std::vector<Exact_predicates_inexact_constructions_kernel::Point_3>& target_points,
                                          const TriangleMesh& target_mesh,
                                          const std::vector<Surface_location>& target_locations)
{
  using K = Exact_predicates_inexact_constructions_kernel;
  if(source_points.size() != target_points.size() || target_locations.size() != target_points.size())
    throw Cross_parameterization_error(Cross_parameterization_error_code::incompatible_positions,
                                       std::to_string(source_points.size()) + " source, " +
                                           std::to_string(target_points.size()) + " target points, " +
                                           std::to_string(target_locations.size()) + " locations");
  check_triangles(triangles, source_points.size());
  const auto vpm = get(CGAL::vertex_point, target_mesh);
  auto point = [](const auto& p) { return K::Point_3(to_double(p.x()), to_double(p.y()), to_double(p.z())); };
  std::vector<K::Vector_3> normal;
  for(auto f : faces(target_mesh)) {
    const auto h = halfedge(f, target_mesh);
    const auto& a = get(vpm, source(h, target_mesh));
    const auto& b = get(vpm, target(h, target_mesh));
    const auto& c = get(vpm, target(next(h, target_mesh), target_mesh));
    const K::Vector_3 n = CGAL::cross_product(point(b) - point(a), point(c) - point(a));
    const double l = std::sqrt(n.squared_length());
    normal.push_back(l > 0 ? n / l : n);
  }
  Distortion_accumulator acc;
  for(const Index_triangle& t : triangles) {
    K::Vector_3 n = CGAL::NULL_VECTOR;
    for(std::size_t v : t)
      if(target_locations[v].face < normal.size())
        n = n + normal[target_locations[v].face];
    acc.add(source_points[t[0]], source_points[t[1]], source_points[t[2]], target_points[t[0]], target_points[t[1]],
            target_points[t[2]], n);
  }
  return acc.result();
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_CROSS_PARAMETERIZATION_REPORT_H
