// Test helper shared by the labeling and polycube-map suites: the label of every face by its
// normal, written independently of the library's own normal labeling so tests can compare.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PCP_LABELING_TEST_UTIL_H
#define PCP_LABELING_TEST_UTIL_H

#include <CGAL/Polygon_mesh_processing/compute_normal.h>

#include <vector>

namespace pcp_test {

// 0..5 = +X, -X, +Y, -Y, +Z, -Z: the direction closest to each face normal, in face order.
template <class Mesh>
std::vector<int> normal_labels(const Mesh& m)
{
  std::vector<int> labels;
  for(auto f : faces(m)) {
    const auto n = CGAL::Polygon_mesh_processing::compute_face_normal(f, m);
    const double c[3] = {n.x(), n.y(), n.z()};
    int best = 0;
    double best_v = -2;
    for(int l = 0; l < 6; ++l) {
      const double v = (l % 2 == 0 ? 1 : -1) * c[l / 2];
      if(v > best_v) {
        best_v = v;
        best = l;
      }
    }
    labels.push_back(best);
  }
  return labels;
}

} // namespace pcp_test

#endif // PCP_LABELING_TEST_UTIL_H
