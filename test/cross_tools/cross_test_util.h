// Helpers shared by the test_cross_tools sources: mesh reading and sizes.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PCP_TEST_CROSS_TEST_UTIL_H
#define PCP_TEST_CROSS_TEST_UTIL_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

namespace pcp_cross_test {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

// Reads a mesh file (the files' own vertex order is kept); fails the test when it cannot.
inline Mesh read_mesh(const std::string& path)
{
  Mesh m;
  EXPECT_TRUE(CGAL::IO::read_polygon_mesh(path, m)) << path;
  EXPECT_FALSE(faces(m).empty()) << path;
  return m;
}

inline double bbox_diagonal(const Mesh& m)
{
  const CGAL::Bbox_3 b = CGAL::Polygon_mesh_processing::bbox(m);
  return std::sqrt((b.xmax() - b.xmin()) * (b.xmax() - b.xmin()) +
                   (b.ymax() - b.ymin()) * (b.ymax() - b.ymin()) +
                   (b.zmax() - b.zmin()) * (b.zmax() - b.zmin()));
}

inline std::array<double, 3> to_array(const Point& p)
{
  return {{p.x(), p.y(), p.z()}};
}

inline double distance(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

} // namespace pcp_cross_test

#endif
