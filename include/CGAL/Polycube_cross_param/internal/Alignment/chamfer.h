// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Symmetric Chamfer-like distance of two surfaces under a candidate transform: the area-weighted
// mean distance of face centroids of each surface to the other surface (exact point-triangle
// distances in an AABB tree), the two directions averaged. A second opinion beside the volume
// overlap of overlap.h; it needs no inside test at all.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_ALIGNMENT_CHAMFER_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_ALIGNMENT_CHAMFER_H

#include <CGAL/Polycube_cross_param/internal/Indexed_triangles.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {

class Chamfer_surface
{
  using K = CGAL::Simple_cartesian<double>;
  using Triangle = K::Triangle_3;
  using Iterator = std::vector<Triangle>::const_iterator;
  using Primitive = CGAL::AABB_triangle_primitive<K, Iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

public:
  // At most `max_samples` face centroids (every k-th face) are kept as samples, with their areas.
  Chamfer_surface(const Indexed_triangles& m, std::size_t max_samples)
  {
    for(const auto& t : m.triangles) {
      const Point3d& a = m.points[t[0]];
      const Point3d& b = m.points[t[1]];
      const Point3d& c = m.points[t[2]];
      triangles_.emplace_back(K::Point_3(a[0], a[1], a[2]), K::Point_3(b[0], b[1], b[2]),
                              K::Point_3(c[0], c[1], c[2]));
    }
    tree_.insert(triangles_.begin(), triangles_.end());
    tree_.accelerate_distance_queries();
    const std::size_t stride = std::max<std::size_t>(1, (triangles_.size() + max_samples - 1) /
                                                            std::max<std::size_t>(1, max_samples));
    for(std::size_t f = 0; f < triangles_.size(); f += stride) {
      const Triangle& t = triangles_[f];
      samples_.push_back(
          {{(t[0].x() + t[1].x() + t[2].x()) / 3, (t[0].y() + t[1].y() + t[2].y()) / 3,
            (t[0].z() + t[1].z() + t[2].z()) / 3}});
      weights_.push_back(std::sqrt(t.squared_area()));
    }
  }

  // Area-weighted mean distance of this surface's samples, mapped by the affine matrix m
  // (row-major 4x4), to the other surface.
  double mean_distance_to(const Chamfer_surface& other, const std::array<double, 16>& m) const
  {
    double sum = 0, wsum = 0;
    for(std::size_t i = 0; i < samples_.size(); ++i) {
      const Point3d& p = samples_[i];
      const K::Point_3 q(m[0] * p[0] + m[1] * p[1] + m[2] * p[2] + m[3],
                         m[4] * p[0] + m[5] * p[1] + m[6] * p[2] + m[7],
                         m[8] * p[0] + m[9] * p[1] + m[10] * p[2] + m[11]);
      sum += weights_[i] * std::sqrt(other.tree_.squared_distance(q));
      wsum += weights_[i];
    }
    return wsum > 0 ? sum / wsum : 0.0;
  }

private:
  std::vector<Triangle> triangles_;
  Tree tree_;
  std::vector<Point3d> samples_;
  std::vector<double> weights_;
};

} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif
