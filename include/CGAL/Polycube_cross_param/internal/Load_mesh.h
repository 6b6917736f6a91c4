// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading a mesh file into a Surface_mesh for the polycube programs: the input stage's tolerant
// soup reader, then orienting if needed, and building the mesh.
// The input-checking stage (issue 3) is the full, reporting version of this.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_LOAD_MESH_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_LOAD_MESH_H

#include <CGAL/Polycube_cross_param/read_polygon_soup_file.h>

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <string>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {

// Returns false when the file cannot be read or gives no polygon mesh. The tolerant readers of
// read_polygon_soup_file.h weld bit-identical STL corners and keep the vertices of other formats.
template <class Mesh>
bool load_mesh(const std::string& path, Mesh& mesh)
{
  using Point = typename boost::property_traits<
      typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type;
  Polygon_soup soup;
  if(!read_polygon_soup_file(path, soup).ok || soup.polygons.empty()) return false;
  std::vector<Point> points;
  points.reserve(soup.points.size());
  for(const auto& p : soup.points) points.emplace_back(p[0], p[1], p[2]);
  for(const auto& poly : soup.polygons)
    for(std::size_t v : poly)
      if(v >= points.size()) return false;
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<std::vector<std::size_t>> polygons = soup.polygons;
  if(!PMP::is_polygon_soup_a_polygon_mesh(polygons)) PMP::orient_polygon_soup(points, polygons);
  if(!PMP::is_polygon_soup_a_polygon_mesh(polygons)) return false;
  mesh.clear();
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  return !faces(mesh).empty();
}

} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif
