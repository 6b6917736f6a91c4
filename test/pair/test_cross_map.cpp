// Tests of the map between the two polycubes (Phi) and of the cross map of Cross_map.h: Phi
// through a convex polygon on hand-made non-convex charts, the untangling with the boundary
// fixed, Phi certified one-to-one on the generated animal pair, determinism (two runs in one
// process give identical results), and given labelings (Cross_map_options::source_labels and
// target_labels).
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Alignment.h>
#include <CGAL/Polycube_cross_param/Cross_map.h>
#include <CGAL/Polycube_cross_param/Polycube_labeling.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include "test_support.h"
#include "../cross_tools/cross_test_util.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace pcp = CGAL::Polycube_cross_param;
namespace ipp = CGAL::Polycube_cross_param::internal::pair_polycube;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using P2 = ipp::P2;

namespace {

// An L-shaped chart triangulated on a grid: the unit cells (i, j) of [0,3) x [0,3) outside
// [1,3) x [1,3), each cut into k x k squares of two triangles; coordinates through the monotone
// breakpoint maps x(0..3) and y(0..3) (so the polygon is an L with other proportions). The
// polygon corners (counterclockwise): (0,0) (3,0) (3,1) (1,1) (1,3) (0,3).
struct L_chart
{
  pcp::Polycube_map_image image;
  std::vector<P2> polygon;
};

L_chart make_l_chart(std::size_t k, const std::array<double, 4>& xs, const std::array<double, 4>& ys, bool flip_diagonal)
{
  L_chart c;
  const std::size_t n = 3 * k + 1;
  auto coord = [&](std::size_t i, const std::array<double, 4>& b) {
    const std::size_t cell = std::min<std::size_t>(i / k, 2);
    const double t = double(i - cell * k) / double(k);
    return b[cell] + t * (b[cell + 1] - b[cell]);
  };
  auto inside = [&](std::size_t ci, std::size_t cj) { return ci < 3 && cj < 3 && (ci < 1 || cj < 1); };
  auto id = [&](std::size_t i, std::size_t j) { return i * n + j; };
  for(std::size_t i = 0; i + 1 < n; ++i)
    for(std::size_t j = 0; j + 1 < n; ++j) {
      if(!inside(i / k, j / k))
        continue;
      const std::size_t a = id(i, j), b = id(i + 1, j), d = id(i + 1, j + 1), e = id(i, j + 1);
      auto add = [&](std::size_t p, std::size_t q, std::size_t r) {
        c.image.triangles.push_back({{p, q, r}});
        c.image.triangle_chart.push_back(0);
        std::array<std::array<double, 2>, 3> uv;
        for(std::size_t m = 0; m < 3; ++m) {
          const std::size_t v = m == 0 ? p : (m == 1 ? q : r);
          uv[m] = {{coord(v / n, xs), coord(v % n, ys)}};
        }
        c.image.triangle_coordinates.push_back(uv);
      };
      if(flip_diagonal) {
        add(a, b, e);
        add(b, d, e);
      } else {
        add(a, b, d);
        add(a, d, e);
      }
    }
  c.polygon = {{{xs[0], ys[0]}}, {{xs[3], ys[0]}}, {{xs[3], ys[1]}}, {{xs[1], ys[1]}}, {{xs[1], ys[3]}}, {{xs[0], ys[3]}}};
  return c;
}

// Whether two cross-map results are bit-identical in everything the later stages use.
void expect_identical(const pcp::Cross_map_result& a, const pcp::Cross_map_result& b)
{
  ASSERT_EQ(a.failure, b.failure);
  EXPECT_EQ(a.pairing.source_labels, b.pairing.source_labels);
  EXPECT_EQ(a.pairing.target_labels, b.pairing.target_labels);
  EXPECT_EQ(a.charts_not_one_to_one, b.charts_not_one_to_one);
  ASSERT_EQ(a.source_to_target.size(), b.source_to_target.size());
  ASSERT_EQ(a.target_to_source.size(), b.target_to_source.size());
  std::size_t differ = 0, differ_back = 0;
  for(std::size_t v = 0; v < a.source_to_target.size(); ++v)
    differ += a.source_to_target[v].face != b.source_to_target[v].face ||
              a.source_to_target[v].barycentric != b.source_to_target[v].barycentric;
  for(std::size_t v = 0; v < a.target_to_source.size(); ++v)
    differ_back += a.target_to_source[v].face != b.target_to_source[v].face ||
                   a.target_to_source[v].barycentric != b.target_to_source[v].barycentric;
  EXPECT_EQ(differ, 0u) << "source vertices whose image differs between two runs";
  EXPECT_EQ(differ_back, 0u) << "target vertices whose image differs between two runs";
  ASSERT_EQ(a.phi_of_source_refined_vertex.size(), b.phi_of_source_refined_vertex.size());
  std::size_t differ_phi = 0;
  for(std::size_t v = 0; v < a.phi_of_source_refined_vertex.size(); ++v)
    differ_phi += a.phi_of_source_refined_vertex[v].point != b.phi_of_source_refined_vertex[v].point;
  EXPECT_EQ(differ_phi, 0u) << "refined vertices where Phi differs between two runs";
  EXPECT_EQ(a.source_on_target.flipped, b.source_on_target.flipped);
  EXPECT_EQ(a.distortion.e_angle, b.distortion.e_angle);
}

const pcp::Cross_map_result& animal_pair()
{
  static const pcp::Cross_map_result r = [] {
    const Mesh a = pcp_cross_test::read_mesh(pcp_test::generated_mesh("animal_a.off"));
    const Mesh b = pcp_cross_test::read_mesh(pcp_test::generated_mesh("animal_b.off"));
    const pcp::Alignment al = pcp::align_meshes(a, b, {}, pcp::Alignment_options());
    return pcp::compute_cross_map(a, b, al.matrix);
  }();
  return r;
}

} // namespace

// Two L-shaped charts with very different arm proportions and different triangulations: Phi
// through the regular hexagon is certified one-to-one, the corners go to the matched corners and
// every boundary vertex lies on the target polygon.
TEST(PhiThroughConvex, LShapesWithOtherProportions)
{
  const L_chart s = make_l_chart(6, {{0, 1, 2, 3}}, {{0, 1, 2, 3}}, false);
  const L_chart t = make_l_chart(5, {{0, 0.2, 4, 9}}, {{0, 3, 3.5, 4}}, true);
  ipp::Chart_embedding e = ipp::embed_chart_through_convex(s.image, 0, s.polygon, t.image, 0, t.polygon, 0);
  ASSERT_TRUE(e.solved);
  EXPECT_TRUE(e.through_convex);
  EXPECT_EQ(e.bad_boundary, 0u);
  // The composition may fold a few triangles of this extreme case (measured: 1 of 360); the
  // untangling with the boundary fixed, as in compose(), makes it one-to-one.
  EXPECT_LE(e.flipped, 5u);
  const ipp::Chart_triangles cs = ipp::chart_triangles(s.image, 0);
  ipp::untangle_and_relax(s.image, cs, t.polygon, e.uv, 50);
  ipp::certify_embedding(s.image, cs, t.polygon, e);
  EXPECT_EQ(e.flipped, 0u);
  EXPECT_TRUE(e.one_to_one());
  // Vertex ids of the corners on the source grid (n = 19): (0,0) (18,0) (18,6) (6,6) (6,18) (0,18).
  const std::size_t n = 19;
  const std::array<std::size_t, 6> corner{{0, 18 * n, 18 * n + 6, 6 * n + 6, 6 * n + 18, 18}};
  for(std::size_t i = 0; i < 6; ++i) {
    ASSERT_TRUE(e.uv.count(corner[i]));
    EXPECT_EQ(e.uv.at(corner[i])[0], t.polygon[i][0]) << "corner " << i;
    EXPECT_EQ(e.uv.at(corner[i])[1], t.polygon[i][1]) << "corner " << i;
  }
  // Every image point inside the target's bounding box.
  for(const auto& v : e.uv) {
    EXPECT_GE(v.second[0], 0.0);
    EXPECT_LE(v.second[0], 9.0);
    EXPECT_GE(v.second[1], 0.0);
    EXPECT_LE(v.second[1], 4.0);
  }
  // With a rotation of the corners that does not match the side directions the boundary check
  // fails (the test can fail: the check is not vacuous).
  const ipp::Chart_embedding wrong = ipp::embed_chart_through_convex(s.image, 0, s.polygon, t.image, 0, t.polygon, 2);
  EXPECT_FALSE(wrong.one_to_one());
}

// The untangling with the boundary fixed: one interior vertex of a regular grid thrown outside
// its link is brought back, and every triangle is positive again.
TEST(PhiThroughConvex, UntanglingMovesAFoldedVertexBack)
{
  const L_chart s = make_l_chart(4, {{0, 1, 2, 3}}, {{0, 1, 2, 3}}, false);
  const ipp::Chart_triangles c = ipp::chart_triangles(s.image, 0);
  ipp::Chart_embedding e = ipp::embed_chart(s.image, 0, s.polygon, s.polygon, 0, 0);
  ASSERT_TRUE(e.one_to_one());
  const std::size_t n = 13, v = 2 * n + 2; // an interior grid vertex
  ASSERT_FALSE(c.boundary.count(v));
  e.uv[v] = {{e.uv[v][0] + 0.6, e.uv[v][1] + 0.45}};
  ipp::certify_embedding(s.image, c, s.polygon, e);
  ASSERT_GT(e.flipped, 0u);
  EXPECT_GT(ipp::untangle_fixed_boundary(s.image, c, e.uv), 0u);
  ipp::certify_embedding(s.image, c, s.polygon, e);
  EXPECT_EQ(e.flipped, 0u);
  EXPECT_TRUE(e.one_to_one());
}

// Phi (and its inverse) certified one-to-one on every chart of the generated animal pair, so the
// cross map is bijective.
TEST(CrossMap, AnimalPairPhiCertified)
{
  const pcp::Cross_map_result& r = animal_pair();
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  ASSERT_EQ(r.phi_charts.size(), r.source_map->number_of_charts());
  ASSERT_EQ(r.phi_inverse_charts.size(), r.target_map->number_of_charts());
  std::size_t non_rectangular = 0;
  for(const auto* list : {&r.phi_charts, &r.phi_inverse_charts})
    for(const pcp::Phi_chart_report& c : *list) {
      EXPECT_TRUE(c.one_to_one) << "chart " << c.chart << " (" << c.corners << " corners, " << c.method << "): "
                                << c.flipped << " flipped, " << c.bad_boundary << " bad boundary";
      non_rectangular += c.corners > 4;
      if(c.method != "mean value")
        std::printf("chart %zu -> %zu (%zu corners): %s, %zu untangling moves\n", c.chart, c.image_chart, c.corners,
                    c.method.c_str(), c.untangle_moves);
    }
  EXPECT_GT(non_rectangular, 0u); // the pair has non-convex charts: the check is not vacuous
  EXPECT_EQ(r.charts_not_one_to_one, 0u);
  EXPECT_TRUE(r.source_certified);
  EXPECT_TRUE(r.target_certified);
  EXPECT_TRUE(r.bijective);
}

// The embedded connectivities of the animal pair after the repair (issue 6 item 4), counted by
// the repair and recounted from the vertex images by the distortion (exact signs against the sum
// of the other mesh's normals at the three corners): each way at most a tenth of the flipped
// triangles is left, and no (nearly) degenerate one (measured 2026-12-13 at db54450: source on
// target 245 -> 16, large stretched source triangles on the target's neck, 4-10 target edges long; target
// on source 200 -> 0; on the tree of 2026-12-13 22:05, pair_cross_map_table: 104 -> 0 and
// 171 -> 0, E_angle 1.269 / 1.211; the bar of 0 is AnimalPairEmbeddingHasNoFlippedTriangle); the
// energy falls, every image is a point of a face of the other mesh, and the certificate holds.
TEST(CrossMap, AnimalPairEmbeddingRepair)
{
  const pcp::Cross_map_result& r = animal_pair();
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_TRUE(r.bijective);
  EXPECT_EQ(r.charts_not_one_to_one, 0u);
  std::printf("source on target: flipped %zu -> %zu, degenerate %zu -> %zu, energy %.4f -> %.4f (%zu + %zu moves, "
              "%zu face changes); target on source: flipped %zu -> %zu, energy %.4f -> %.4f; E_angle %.4f, E_area "
              "%.4f, inverse %.4f, %.4f\n",
              r.source_on_target.flipped_before, r.source_on_target.flipped, r.source_on_target.degenerate_before,
              r.source_on_target.degenerate, r.source_on_target.energy_before, r.source_on_target.energy,
              r.source_on_target.repair_moves, r.source_on_target.smoothing_moves, r.source_on_target.face_changes,
              r.target_on_source.flipped_before, r.target_on_source.flipped, r.target_on_source.energy_before,
              r.target_on_source.energy, r.distortion.e_angle, r.distortion.e_area, r.inverse_distortion.e_angle,
              r.inverse_distortion.e_area);
  EXPECT_GT(r.source_on_target.flipped_before, 100u); // the repair has work to do
  EXPECT_GT(r.target_on_source.flipped_before, 100u);
  EXPECT_LE(10 * r.source_on_target.flipped, r.source_on_target.flipped_before);
  EXPECT_EQ(r.source_on_target.degenerate, 0u);
  EXPECT_LE(10 * r.target_on_source.flipped, r.target_on_source.flipped_before);
  EXPECT_EQ(r.target_on_source.degenerate, 0u);
  EXPECT_EQ(r.distortion.flipped, r.source_on_target.flipped);
  EXPECT_EQ(r.inverse_distortion.flipped, r.target_on_source.flipped);
  EXPECT_EQ(r.distortion.degenerate, 0u);
  EXPECT_EQ(r.inverse_distortion.degenerate, 0u);
  EXPECT_LT(r.source_on_target.energy, r.source_on_target.energy_before);
  EXPECT_LT(r.target_on_source.energy, r.target_on_source.energy_before);
  EXPECT_LT(r.distortion.e_angle, 2.0);
  EXPECT_LT(r.inverse_distortion.e_angle, 2.0);
  // Every image lies in a face of the other mesh, at its barycentric point.
  const Mesh a = pcp_cross_test::read_mesh(pcp_test::generated_mesh("animal_a.off"));
  const Mesh b = pcp_cross_test::read_mesh(pcp_test::generated_mesh("animal_b.off"));
  auto check = [](const std::vector<pcp::Surface_location>& image, const Mesh& on) {
    std::size_t bad = 0;
    for(const pcp::Surface_location& l : image) {
      if(l.face >= num_faces(on)) {
        ++bad;
        continue;
      }
      // The corners in the order of Surface_location::barycentric: from halfedge(f), its source
      // first.
      const auto f = Mesh::Face_index(static_cast<Mesh::size_type>(l.face));
      const auto h = halfedge(f, on);
      const std::array<Mesh::Vertex_index, 3> corner{{source(h, on), target(h, on), target(next(h, on), on)}};
      std::array<double, 3> x{{0, 0, 0}};
      double sum = 0;
      for(std::size_t k = 0; k < 3; ++k) {
        const double w = l.barycentric[k];
        bad += w < 0 ? 1 : 0;
        sum += w;
        for(int i = 0; i < 3; ++i)
          x[std::size_t(i)] += w * on.point(corner[k])[i];
      }
      const double d = std::sqrt(CGAL::square(x[0] - l.point.x()) + CGAL::square(x[1] - l.point.y()) +
                                 CGAL::square(x[2] - l.point.z()));
      bad += (std::abs(sum - 1) > 1e-9 || d > 1e-9) ? 1 : 0;
    }
    return bad;
  };
  ASSERT_EQ(r.source_to_target.size(), num_vertices(a));
  ASSERT_EQ(r.target_to_source.size(), num_vertices(b));
  EXPECT_EQ(check(r.source_to_target, b), 0u);
  EXPECT_EQ(check(r.target_to_source, a), 0u);
}

// The bar of issue 6: no flipped triangle either way on the animal pair (failed at db54450 with 16
// left on the target's neck; 0 both ways on the tree of 2026-12-13 22:05, see AnimalPairEmbeddingRepair).
TEST(CrossMap, AnimalPairEmbeddingHasNoFlippedTriangle)
{
  const pcp::Cross_map_result& r = animal_pair();
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_TRUE(r.bijective);
  EXPECT_EQ(r.source_on_target.flipped, 0u);
  EXPECT_EQ(r.target_on_source.flipped, 0u);
  EXPECT_EQ(r.distortion.flipped, 0u);
  EXPECT_EQ(r.inverse_distortion.flipped, 0u);
}

// The same cross map computed twice in one process gives bit-identical results.
TEST(CrossMap, AnimalPairDeterministic)
{
  const pcp::Cross_map_result& first = animal_pair();
  const Mesh a = pcp_cross_test::read_mesh(pcp_test::generated_mesh("animal_a.off"));
  const Mesh b = pcp_cross_test::read_mesh(pcp_test::generated_mesh("animal_b.off"));
  const pcp::Alignment al = pcp::align_meshes(a, b, {}, pcp::Alignment_options());
  const pcp::Cross_map_result second = pcp::compute_cross_map(a, b, al.matrix);
  expect_identical(first, second);
}

// Both labelings given (those the automatic pairing found): no labeling and no pairing, the
// chart correspondence from the structures, the same certified cross map.
TEST(CrossMap, GivenLabelingsOnAnimalPair)
{
  const pcp::Cross_map_result& first = animal_pair();
  ASSERT_TRUE(first.failure.empty()) << first.failure;
  const Mesh a = pcp_cross_test::read_mesh(pcp_test::generated_mesh("animal_a.off"));
  const Mesh b = pcp_cross_test::read_mesh(pcp_test::generated_mesh("animal_b.off"));
  const pcp::Alignment al = pcp::align_meshes(a, b, {}, pcp::Alignment_options());
  pcp::Cross_map_options o;
  o.source_labels = first.pairing.source_labels;
  o.target_labels = first.pairing.target_labels;
  const pcp::Cross_map_result r = pcp::compute_cross_map(a, b, al.matrix, o);
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_EQ(r.pairing.route, "given labelings");
  EXPECT_TRUE(r.pairing.shared) << r.pairing.structure.message;
  EXPECT_EQ(r.charts, first.charts);
  EXPECT_EQ(r.corners, first.corners);
  EXPECT_EQ(r.leader, "source");
  EXPECT_TRUE(r.source_certified);
  EXPECT_TRUE(r.target_certified);
  EXPECT_EQ(r.charts_not_one_to_one, first.charts_not_one_to_one);
  EXPECT_EQ(r.bijective, first.bijective);
  ASSERT_EQ(r.source_to_target_chart.size(), r.source_map->number_of_charts());
  for(std::size_t c = 0; c < r.source_to_target_chart.size(); ++c) {
    ASSERT_LT(r.source_to_target_chart[c], r.target_map->number_of_charts());
    EXPECT_EQ(r.source_map->image().charts[c].axis, r.target_map->image().charts[r.source_to_target_chart[c]].axis);
    EXPECT_EQ(r.source_map->image().charts[c].sign, r.target_map->image().charts[r.source_to_target_chart[c]].sign);
  }
}

// A mesh with the same labeling twice (identity alignment): the identity, exactly the given route.
TEST(CrossMap, GivenLabelingsIdentity)
{
  const Mesh m = pcp_cross_test::read_mesh(pcp_test::generated_mesh("blob.off"));
  const pcp::Labeling_result l = pcp::compute_polycube_labeling(m);
  ASSERT_TRUE(l.check.valid()) << l.check.summary();
  pcp::Cross_map_options o;
  o.source_labels = l.labels;
  o.target_labels = l.labels;
  const pcp::Affine_matrix id{{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}};
  const pcp::Cross_map_result r = pcp::compute_cross_map(m, m, id, o);
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_EQ(r.pairing.route, "given labelings");
  EXPECT_TRUE(r.bijective);
  const double tol = 1e-6 * pcp_cross_test::bbox_diagonal(m);
  double worst = 0;
  for(auto v : m.vertices())
    worst = std::max(worst, std::sqrt(CGAL::squared_distance(m.point(v), r.source_to_target[std::size_t(v)].point)));
  EXPECT_LE(worst, tol);
}

// Labelings without a shared structure, or of the wrong size: a clear failure, no cross map.
TEST(CrossMap, GivenLabelingsWithoutSharedStructure)
{
  const Mesh a = pcp_cross_test::read_mesh(pcp_test::generated_mesh("animal_a.off"));
  const pcp::Labeling_result l = pcp::compute_polycube_labeling(a);
  ASSERT_TRUE(l.check.valid());
  // The same mesh, labelled by its face normals' dominant direction after a quarter turn about z:
  // the chart count or the directions differ from the automatic labeling's.
  std::vector<int> other = l.labels;
  for(int& x : other)
    x = x < 2 ? x + 2 : (x < 4 ? x - 2 : x); // exchange the X and Y directions
  const pcp::Labeling_check oc = pcp::check_polycube_labeling(a, other);
  pcp::Cross_map_options o;
  o.source_labels = l.labels;
  o.target_labels = other;
  const pcp::Affine_matrix id{{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}};
  const pcp::Cross_map_result r = pcp::compute_cross_map(a, a, id, o);
  EXPECT_FALSE(r.failure.empty());
  EXPECT_TRUE(r.source_to_target.empty());
  EXPECT_FALSE(r.bijective);
  if(oc.valid())
    EXPECT_NE(r.failure.find("do not share a polycube structure"), std::string::npos) << r.failure;
  else
    EXPECT_NE(r.failure.find("is not valid"), std::string::npos) << r.failure;
  o.target_labels = std::vector<int>(3, 0);
  const pcp::Cross_map_result s = pcp::compute_cross_map(a, a, id, o);
  EXPECT_NE(s.failure.find("3 labels for"), std::string::npos) << s.failure;
}

// The embedding repair's chart-by-chart closest-point search (ipp::Chart_locator) finds what
// Polycube_map::locate() (a 3D tree of all image triangles) finds: on the animal pair's source
// map, for points on the polycube, points pushed off it along random directions (up to 5 % of
// the polycube's extent, so also past edges and corners, inside and outside) and the midpoints of
// far-apart image vertices, the same distance to the polycube (1e-9 of the extent), and the point
// of the input mesh that locate() gives for the locator's closest point (the same within 1e-7 of
// the extent: the refined face and its input face and coordinates are those of the map; a query
// equidistant from two parts of the polycube may get either part from either search).
TEST(CrossMap, ChartLocatorFindsWhatLocateFinds)
{
  const pcp::Cross_map_result& r = animal_pair();
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  const pcp::Polycube_map& map = *r.source_map;
  const Mesh a = pcp_cross_test::read_mesh(pcp_test::generated_mesh("animal_a.off"));
  // The input faces' corners in the order of the barycentric coordinates: from halfedge(f), its source first.
  std::vector<std::array<std::size_t, 3>> faces;
  for(auto f : a.faces()) {
    const auto h = a.halfedge(f);
    faces.push_back({{std::size_t(a.source(h)), std::size_t(a.target(h)), std::size_t(a.target(a.next(h)))}});
  }
  const ipp::Chart_locator locator(map, faces);
  const auto images = map.vertex_image_map();
  std::vector<Kernel::Point_3> pts;
  for(auto v : map.refined_mesh().vertices())
    pts.push_back(images[v].point);
  const CGAL::Bbox_3 box = CGAL::bbox_3(pts.begin(), pts.end());
  const double extent = std::max({box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin()});
  std::uint64_t seed = 12345;
  auto uniform = [&]() {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return double(seed >> 11) / double(1ull << 53);
  };
  auto on_mesh = [&](const pcp::Polycube_map_location& l) {
    std::array<double, 3> x{{0, 0, 0}};
    for(std::size_t k = 0; k < 3; ++k)
      for(int i = 0; i < 3; ++i)
        x[std::size_t(i)] += l.original_barycentric[k] * a.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(faces[l.original_face][k])))[i];
    return Kernel::Point_3(x[0], x[1], x[2]);
  };
  std::size_t queries = 0, off = 0, distance_differs = 0, point_differs = 0;
  for(std::size_t i = 0; i < 3000; ++i) {
    Kernel::Point_3 q;
    const std::size_t kind = i % 3;
    if(kind == 2) {
      const std::size_t u = std::size_t(uniform() * double(pts.size())) % pts.size();
      const std::size_t w = std::size_t(uniform() * double(pts.size())) % pts.size();
      q = CGAL::midpoint(pts[u], pts[w]);
    } else {
      const std::size_t f = std::size_t(uniform() * double(map.image().triangles.size())) % map.image().triangles.size();
      const auto& t = map.image().triangles[f];
      double b0 = uniform(), b1 = uniform();
      if(b0 + b1 > 1) {
        b0 = 1 - b0;
        b1 = 1 - b1;
      }
      auto P = [&](std::size_t k) { return images[Mesh::Vertex_index(static_cast<Mesh::size_type>(t[k]))].point; };
      q = Kernel::Point_3(P(0).x() + b0 * (P(1).x() - P(0).x()) + b1 * (P(2).x() - P(0).x()),
                          P(0).y() + b0 * (P(1).y() - P(0).y()) + b1 * (P(2).y() - P(0).y()),
                          P(0).z() + b0 * (P(1).z() - P(0).z()) + b1 * (P(2).z() - P(0).z()));
      if(kind == 1) {
        const double s = 0.05 * extent * uniform();
        q = q + Kernel::Vector_3(s * (2 * uniform() - 1), s * (2 * uniform() - 1), s * (2 * uniform() - 1));
      }
    }
    const pcp::Polycube_map_location expected = map.locate(q);
    Kernel::Point_3 closest;
    const pcp::Polycube_map_location got = locator.locate(q, closest);
    ++queries;
    off += expected.distance > 1e-6 * extent;
    ASSERT_LT(got.original_face, faces.size());
    if(std::abs(got.distance - expected.distance) > 1e-9 * extent)
      ++distance_differs;
    if(std::sqrt(CGAL::squared_distance(on_mesh(got), on_mesh(map.locate(closest)))) > 1e-7 * extent)
      ++point_differs;
    EXPECT_NEAR(std::sqrt(CGAL::squared_distance(closest, q)), got.distance, 1e-9 * extent);
  }
  EXPECT_GT(off, queries / 2); // most queries are off the polycube: the search is not only a lookup
  EXPECT_EQ(distance_differs, 0u);
  EXPECT_EQ(point_differs, 0u);
}

// A pairing that passes its work limit (Pair_polycube_options::max_work, here 1 unit) is the
// documented failure path of compute_cross_map(): no exception, a failure naming the stage and
// the limit, and no vertex images.
TEST(CrossMap, PairingWorkLimitIsAFailureNotAnException)
{
  const Mesh a = pcp_cross_test::read_mesh(pcp_test::generated_mesh("animal_a.off"));
  const Mesh b = pcp_cross_test::read_mesh(pcp_test::generated_mesh("animal_b.off"));
  const pcp::Alignment al = pcp::align_meshes(a, b, {}, pcp::Alignment_options());
  pcp::Cross_map_options o;
  o.pairing.max_work = 1;
  pcp::Cross_map_result r;
  ASSERT_NO_THROW(r = pcp::compute_cross_map(a, b, al.matrix, o));
  EXPECT_NE(r.failure.find("target labeling (pairing): "), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("max_work"), std::string::npos) << r.failure;
  EXPECT_TRUE(r.source_to_target.empty());
  EXPECT_TRUE(r.target_to_source.empty());
}

namespace {

// The animal pair's cross map with the embedding's quality steps chosen by `set`.
template <class Set>
pcp::Cross_map_result animal_pair_with(const Set& set)
{
  const Mesh a = pcp_cross_test::read_mesh(pcp_test::generated_mesh("animal_a.off"));
  const Mesh b = pcp_cross_test::read_mesh(pcp_test::generated_mesh("animal_b.off"));
  const pcp::Alignment al = pcp::align_meshes(a, b, {}, pcp::Alignment_options());
  pcp::Cross_map_options o;
  set(o);
  return pcp::compute_cross_map(a, b, al.matrix, o);
}

} // namespace

// The untangling alone (Cross_map_options::embedding_untangling_sweeps; no vertex repair, smoothing,
// region relaxation or injective relaxation) on the animal pair's raw embedding: it moves vertices
// and leaves at most a quarter of the bad (flipped or nearly degenerate) triangles each way,
// without breaking the map's certificate or the images' validity.
TEST(CrossMap, UntanglingAloneRemovesMostBadTriangles)
{
  const pcp::Cross_map_result r = animal_pair_with([](pcp::Cross_map_options& o) {
    o.embedding_repair_rounds = 0;
    o.embedding_smoothing_sweeps = 0;
    o.embedding_region_rings = 0;
    o.embedding_relaxation_sweeps = 0;
  });
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_TRUE(r.bijective);
  for(const pcp::Embedding_quality* q : {&r.source_on_target, &r.target_on_source}) {
    std::printf("untangling alone: flipped %zu -> %zu, degenerate %zu -> %zu, %zu moves, energy %.4f -> %.4f\n",
                q->flipped_before, q->flipped, q->degenerate_before, q->degenerate, q->untangle_moves,
                q->energy_before, q->energy);
    EXPECT_GT(q->flipped_before, 100u); // work to do
    EXPECT_GT(q->untangle_moves, 0u);
    EXPECT_EQ(q->repair_moves + q->smoothing_moves + q->region_moves + q->relaxation_moves, 0u);
    EXPECT_LE(4 * (q->flipped + q->degenerate), q->flipped_before + q->degenerate_before);
  }
  EXPECT_EQ(r.distortion.flipped, r.source_on_target.flipped);
  EXPECT_EQ(r.inverse_distortion.flipped, r.target_on_source.flipped);
}

// The injective relaxation (Cross_map_options::embedding_relaxation_sweeps) after the other steps:
// it moves vertices, lowers the embedding energy of both ways against the same steps without it,
// and makes no triangle bad (the flipped and degenerate counts do not grow).
TEST(CrossMap, InjectiveRelaxationLowersTheEnergyAndKeepsTrianglesGood)
{
  const pcp::Cross_map_result with = animal_pair_with([](pcp::Cross_map_options&) {});
  const pcp::Cross_map_result without =
      animal_pair_with([](pcp::Cross_map_options& o) { o.embedding_relaxation_sweeps = 0; });
  ASSERT_TRUE(with.failure.empty()) << with.failure;
  ASSERT_TRUE(without.failure.empty()) << without.failure;
  const std::array<const pcp::Embedding_quality*, 2> w{{&with.source_on_target, &with.target_on_source}};
  const std::array<const pcp::Embedding_quality*, 2> n{{&without.source_on_target, &without.target_on_source}};
  for(std::size_t k = 0; k < 2; ++k) {
    std::printf("injective relaxation: energy %.4f -> %.4f, flipped %zu -> %zu, degenerate %zu -> %zu, %zu moves\n",
                n[k]->energy, w[k]->energy, n[k]->flipped, w[k]->flipped, n[k]->degenerate, w[k]->degenerate,
                w[k]->relaxation_moves);
    EXPECT_GT(w[k]->relaxation_moves, 0u);
    EXPECT_EQ(n[k]->relaxation_moves, 0u);
    EXPECT_LT(w[k]->energy, n[k]->energy);
    EXPECT_LE(w[k]->flipped, n[k]->flipped);
    EXPECT_LE(w[k]->degenerate, n[k]->degenerate);
  }
  std::printf("E_angle %.4f / %.4f without, %.4f / %.4f with\n", without.distortion.e_angle,
              without.inverse_distortion.e_angle, with.distortion.e_angle, with.inverse_distortion.e_angle);
}
