// Tests of Pair_polycube.h and Cross_map.h: shared structure, identity on a mesh paired with
// itself, the non-rigid deformation of the pairing, the generated animal pair, a shared-mesh pair
// (cow/horse), and the chart polygon map.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Alignment.h>
#include <CGAL/Polycube_cross_param/Cross_map.h>
#include <CGAL/Polycube_cross_param/Pair_polycube.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include "test_support.h"
#include "../cross_tools/cross_test_util.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace pcp = CGAL::Polycube_cross_param;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

namespace {

Mesh load(const std::string& file) { return pcp_cross_test::read_mesh(file); }

// Options for the tests that examine the shared structure and the two polycube maps only: the
// embedding repair and smoothing, which come after both maps and change neither, are skipped.
pcp::Cross_map_options structure_only()
{
  pcp::Cross_map_options o;
  o.embedding_repair_rounds = 0;
  o.embedding_smoothing_sweeps = 0;
  return o;
}

double diagonal(const Mesh& m) { return pcp_cross_test::bbox_diagonal(m); }

void expect_identity(const std::string& name)
{
  const Mesh m = load(pcp_test::generated_mesh(name));
  ASSERT_GT(num_faces(m), 0u);
  const pcp::Affine_matrix id{{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}};
  const pcp::Cross_map_result r = pcp::compute_cross_map(m, m, id);
  ASSERT_TRUE(r.failure.empty()) << name << ": " << r.failure;
  EXPECT_TRUE(r.pairing.shared) << r.pairing.structure.message;
  EXPECT_EQ(r.pairing.route, "nearest");
  EXPECT_EQ(r.pairing.source_labels, r.pairing.target_labels);
  EXPECT_EQ(r.charts_not_one_to_one, 0u);
  EXPECT_TRUE(r.source_certified);
  EXPECT_TRUE(r.target_certified);
  EXPECT_TRUE(r.bijective);
  const double tol = 1e-6 * diagonal(m);
  ASSERT_EQ(r.source_to_target.size(), num_vertices(m));
  ASSERT_EQ(r.target_to_source.size(), num_vertices(m));
  double worst = 0, worst_back = 0;
  for(auto v : m.vertices()) {
    worst = std::max(worst, std::sqrt(CGAL::squared_distance(m.point(v), r.source_to_target[std::size_t(v)].point)));
    worst_back =
        std::max(worst_back, std::sqrt(CGAL::squared_distance(m.point(v), r.target_to_source[std::size_t(v)].point)));
  }
  EXPECT_LE(worst, tol) << name;
  EXPECT_LE(worst_back, tol) << name;
  // Phi at the refined vertices: one value per vertex, the identity of the polycube, in the
  // frame of a chart whose plane contains it.
  ASSERT_EQ(r.phi_of_source_refined_vertex.size(), r.source_map->refined_mesh().number_of_vertices());
  ASSERT_EQ(r.phi_inverse_of_target_refined_vertex.size(), r.target_map->refined_mesh().number_of_vertices());
  const auto images = r.source_map->vertex_image_map();
  double worst_phi = 0;
  for(auto v : r.source_map->refined_mesh().vertices()) {
    const pcp::Polycube_map_point& p = r.phi_of_source_refined_vertex[std::size_t(v)];
    worst_phi = std::max(worst_phi, std::sqrt(CGAL::squared_distance(p.point, images[v].point)));
    ASSERT_LT(p.chart, r.target_map->number_of_charts());
    const auto& plane = r.target_map->image().charts[p.chart];
    const auto axes = pcp::chart_frame_axes(plane.axis, plane.sign);
    EXPECT_NEAR(p.point[plane.axis], plane.coordinate, tol);
    EXPECT_NEAR(p.point[axes[0]], p.chart_point.x(), tol);
    EXPECT_NEAR(p.point[axes[1]], p.chart_point.y(), tol);
  }
  EXPECT_LE(worst_phi, tol) << name;
  EXPECT_NEAR(r.distortion.e_angle, 1.0, 1e-6);
  EXPECT_NEAR(r.distortion.e_area, 1.0, 1e-6);
}

} // namespace

TEST(ChartPolygonMap, MonotoneOnMatchingLShapes)
{
  namespace ipp = pcp::internal::pair_polycube;
  // An L shape and the same L with other side lengths, listed from another start vertex.
  const std::vector<ipp::P2> a{{{0, 0}}, {{2, 0}}, {{2, 1}}, {{1, 1}}, {{1, 2}}, {{0, 2}}};
  const std::vector<ipp::P2> b{{{3, 0.5}}, {{3, 3}}, {{0, 3}}, {{0, 0}}, {{5, 0}}, {{5, 0.5}}};
  ipp::Chart_polygon_map phi;
  phi.build(a, b, 1e-12);
  EXPECT_TRUE(phi.matched);
  EXPECT_TRUE(phi.one_to_one);
  for(std::size_t i = 0; i < a.size(); ++i) {
    const ipp::P2 q = phi(a[i]);
    const ipp::P2 e = b[(i + 3) % b.size()];
    EXPECT_NEAR(q[0], e[0], 1e-12);
    EXPECT_NEAR(q[1], e[1], 1e-12);
  }
  // A point in the interior of a's rectangle [0,1]x[0,2] stays in b's matching rectangle [0,3]x[0,3].
  const ipp::P2 q = phi({{0.5, 1.5}});
  EXPECT_NEAR(q[0], 1.5, 1e-12);
  EXPECT_NEAR(q[1], 1.75, 1e-12);
}

TEST(ChartPolygonMap, OrderConflictIsNotOneToOne)
{
  namespace ipp = pcp::internal::pair_polycube;
  // A U shape whose two arms swap their height order on the other polygon: no monotone v map.
  const std::vector<ipp::P2> a{{{0, 0}}, {{3, 0}}, {{3, 2}}, {{2, 2}}, {{2, 1}}, {{1, 1}}, {{1, 3}}, {{0, 3}}};
  const std::vector<ipp::P2> b{{{0, 0}}, {{3, 0}}, {{3, 3}}, {{2, 3}}, {{2, 1}}, {{1, 1}}, {{1, 2}}, {{0, 2}}};
  ipp::Chart_polygon_map phi;
  phi.build(a, b, 1e-12);
  EXPECT_TRUE(phi.matched);
  EXPECT_FALSE(phi.one_to_one);
}

TEST(PairPolycube, IdentityOnAnimal) { expect_identity("animal_a.off"); }

// Known failure (issue 6, open): the polycube map stage cannot yet realise a polycube for the
// automatic labeling of the generated torus ("the polygon of chart 10 is clockwise"), so the
// identity of the torus cannot be built. Enable when the map stage handles it.
TEST(PairPolycube, DISABLED_IdentityOnTorus) { expect_identity("torus.off"); }

namespace {

// The generated animal pair and its cross map (automatic alignment), computed once for the tests
// that examine it.
struct Animal_pair_run
{
  Mesh a, b;
  pcp::Cross_map_result r;
};

const Animal_pair_run& pair_of_animals()
{
  static const Animal_pair_run p = [] {
    Animal_pair_run q;
    q.a = load(pcp_test::generated_mesh("animal_a.off"));
    q.b = load(pcp_test::generated_mesh("animal_b.off"));
    if(num_faces(q.a) > 0 && num_faces(q.b) > 0)
      q.r = pcp::compute_cross_map(q.a, q.b, pcp::align_meshes(q.a, q.b, {}, pcp::Alignment_options()).matrix);
    return q;
  }();
  return p;
}

} // namespace

TEST(PairPolycube, AnimalPairSharesOneStructure)
{
  const Mesh& a = pair_of_animals().a;
  const Mesh& b = pair_of_animals().b;
  ASSERT_GT(num_faces(a), 0u);
  ASSERT_GT(num_faces(b), 0u);
  const pcp::Cross_map_result& r = pair_of_animals().r;
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_TRUE(r.pairing.shared);
  EXPECT_TRUE(r.pairing.source_check.valid()) << r.pairing.source_check.summary();
  EXPECT_TRUE(r.pairing.target_check.valid()) << r.pairing.target_check.summary();
  EXPECT_EQ(r.pairing.structure.source_charts, r.pairing.structure.target_charts);
  EXPECT_EQ(r.pairing.structure.source_corners, r.pairing.structure.target_corners);
  EXPECT_TRUE(r.source_certified) << r.source_map->certificate().message;
  // r.target_certified is asserted in AnimalPairTargetMapCertified, r.bijective in AnimalPairBijective.
  // Every source vertex lands on the target: a valid face, barycentric coordinates in [0,1] summing
  // to 1, and the point is that combination of the face's corners.
  ASSERT_EQ(r.source_to_target.size(), num_vertices(a));
  const double tol = 1e-9 * diagonal(b);
  for(const pcp::Surface_location& s : r.source_to_target) {
    ASSERT_LT(s.face, num_faces(b));
    const double sum = s.barycentric[0] + s.barycentric[1] + s.barycentric[2];
    EXPECT_NEAR(sum, 1.0, 1e-9);
    for(double x : s.barycentric) {
      EXPECT_GE(x, -1e-9);
      EXPECT_LE(x, 1 + 1e-9);
    }
    const Mesh::Face_index f(static_cast<Mesh::size_type>(s.face));
    const auto h = b.halfedge(f);
    const Kernel::Point_3 p[3] = {b.point(b.source(h)), b.point(b.target(h)), b.point(b.target(b.next(h)))};
    Kernel::Vector_3 q(0, 0, 0);
    for(int k = 0; k < 3; ++k)
      q = q + s.barycentric[std::size_t(k)] * (p[k] - CGAL::ORIGIN);
    EXPECT_LE(std::sqrt(CGAL::squared_distance(CGAL::ORIGIN + q, s.point)), tol);
  }
  ASSERT_EQ(r.target_to_source.size(), num_vertices(b));
  EXPECT_GE(r.distortion.e_angle, 1.0);
  // The embedding repair never adds a bad triangle, and its count is the metric's flip count
  // (triangles facing against the target surface there).
  const pcp::Embedding_quality& q = r.source_on_target;
  EXPECT_LE(q.flipped + q.degenerate, q.flipped_before + q.degenerate_before);
  EXPECT_EQ(r.distortion.flipped, q.flipped);
  EXPECT_LE(q.energy, q.energy_before * (1 + 1e-12));
  EXPECT_GT(q.smoothing_moves, 0u);
  std::printf("animal pair: source on target flipped %zu -> %zu, degenerate %zu -> %zu, energy %.4f -> %.4f, "
              "moves %zu + %zu (%zu face changes); target on source flipped %zu -> %zu; leader %s\n",
              q.flipped_before, q.flipped, q.degenerate_before, q.degenerate, q.energy_before, q.energy, q.repair_moves,
              q.smoothing_moves, q.face_changes, r.target_on_source.flipped_before, r.target_on_source.flipped,
              r.leader.c_str());
}

TEST(PairPolycube, AnimalPairTargetMapCertified)
{
  ASSERT_GT(num_faces(pair_of_animals().b), 0u);
  const pcp::Cross_map_result& r = pair_of_animals().r;
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_TRUE(r.source_certified) << r.source_map->certificate().message;
  EXPECT_TRUE(r.target_certified) << r.target_map->certificate().message;
}

// Both polycube maps of the animal pair certified and Phi certified one-to-one on every chart
// (the 4 non-rectangular charts that folded go through the regular polygon and are untangled).
TEST(PairPolycube, AnimalPairBijective)
{
  ASSERT_GT(num_faces(pair_of_animals().b), 0u);
  const pcp::Cross_map_result& r = pair_of_animals().r;
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_EQ(r.charts_not_one_to_one, 0u);
  EXPECT_TRUE(r.bijective);
}

TEST(PairPolycube, DeformationKeepsAMeshOnItselfAndFollowsABentCopy)
{
  namespace ipp = pcp::internal::pair_polycube;
  namespace il = pcp::internal::labeling;
  const Mesh a = load(pcp_test::generated_mesh("animal_a.off"));
  ASSERT_GT(num_faces(a), 0u);
  const il::Face_graph g = il::make_face_graph(a, CGAL::parameters::default_values());
  const double diag = diagonal(a);
  ipp::Deformation_parameters p;
  p.iterations = 10;
  // Onto itself: every vertex is its own nearest point both ways, so nothing moves.
  const std::vector<ipp::Point3> same = ipp::deform_onto(g, g.points, g, p);
  ASSERT_EQ(same.size(), g.points.size());
  double worst = 0;
  for(std::size_t v = 0; v < same.size(); ++v)
    worst = std::max(worst, pcp_cross_test::distance(same[v], g.points[v]));
  EXPECT_LE(worst, 1e-12 * diag);
  // Onto a copy bent along x (x += 0.08 L t^2, t the height in [0, 1]): the mean distance from a
  // vertex to the nearest vertex of the copy must fall well below the distance before.
  Mesh bent = a;
  double ymin = 1e300, ymax = -1e300;
  for(auto v : bent.vertices()) {
    ymin = std::min(ymin, bent.point(v).y());
    ymax = std::max(ymax, bent.point(v).y());
  }
  for(auto v : bent.vertices()) {
    const auto q = bent.point(v);
    const double t = (q.y() - ymin) / (ymax - ymin);
    bent.point(v) = Kernel::Point_3(q.x() + 0.08 * diag * t * t, q.y(), q.z());
  }
  const il::Face_graph gb = il::make_face_graph(bent, CGAL::parameters::default_values());
  auto mean_gap = [&](const std::vector<ipp::Point3>& x) {
    double sum = 0;
    for(const ipp::Point3& q : x) {
      double best = 1e300;
      for(const ipp::Point3& r : gb.points)
        best = std::min(best, pcp_cross_test::distance(q, r));
      sum += best;
    }
    return sum / double(x.size());
  };
  const double before = mean_gap(g.points);
  const double after = mean_gap(ipp::deform_onto(g, g.points, gb, p));
  std::printf("deformation onto the bent copy: mean gap %.5f -> %.5f of the diagonal\n", before / diag, after / diag);
  EXPECT_GT(before, 0.01 * diag);
  EXPECT_LT(after, 0.25 * before);
}

// A pair of shared meshes whose structure is shared since the deformation of the pairing (with
// the bounding-box map alone the horse gets 8-10 charts for the cow's 13): both maps certified,
// and the structures of the two maps' own labelings compared independently.
TEST(PairPolycube, CowHorseShareOneStructure)
{
  PCP_REQUIRE_MESH_DIR();
  const Mesh s = load(pcp_test::shared_mesh("cow_libigl.off"));
  const Mesh t = load(pcp_test::shared_mesh("horse_closed_vhacd.off"));
  const pcp::Alignment al = pcp::align_meshes(s, t, {}, pcp::Alignment_options());
  const pcp::Cross_map_result r = pcp::compute_cross_map(s, t, al.matrix, structure_only());
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_TRUE(r.pairing.shared) << r.pairing.structure.message;
  EXPECT_TRUE(r.source_certified) << r.source_map->certificate().message;
  EXPECT_TRUE(r.target_certified) << r.target_map->certificate().message;
  std::printf("cow/horse: %zu charts, %zu corners, leader %s, route %s, %zu charts merged, %zu charts of Phi not "
              "one to one; pairing %zu work units, %zu structure evaluations\n",
              r.charts, r.corners, r.leader.c_str(), r.pairing.route.c_str(), r.chart_removals,
              r.charts_not_one_to_one, r.pairing.work, r.pairing.structure_evaluations);
  Mesh aligned = t;
  pcp::transform_mesh(aligned, al.matrix);
  const std::vector<std::size_t>& target_chart = r.target_map->labeling_check().chart_of_face;
  ASSERT_EQ(r.source_to_target_chart.size(), r.source_map->number_of_charts());
  std::vector<std::size_t> source_of(r.target_map->number_of_charts(), std::size_t(-1));
  for(std::size_t c = 0; c < r.source_to_target_chart.size(); ++c)
    if(r.source_to_target_chart[c] < source_of.size())
      source_of[r.source_to_target_chart[c]] = c;
  std::vector<std::size_t> ids(target_chart.size());
  for(std::size_t f = 0; f < ids.size(); ++f)
    ids[f] = source_of[target_chart[f]];
  const pcp::Chart_structure_comparison cmp =
      pcp::compare_chart_structures(s, r.source_map->labels(), aligned, r.target_map->labels(), ids);
  EXPECT_TRUE(cmp.same) << cmp.message;
  EXPECT_EQ(cmp.source_charts, r.charts);
}

// A genus-1 pair of different meshes (the donut's axis is y, the torus's z: the alignment turns
// it): one structure, both maps and Phi certified (measured through polycube_morph: 16 charts,
// 32 corners, cross map E_angle 1.41, 7 s under load).
TEST(PairPolycube, TorusDonutIsBijective)
{
  PCP_REQUIRE_MESH_DIR();
  const Mesh s = load(pcp_test::shared_mesh("torus_cinolib.obj"));
  const Mesh t = load(pcp_test::shared_mesh("donut_jsb.obj"));
  const pcp::Alignment al = pcp::align_meshes(s, t, {}, pcp::Alignment_options());
  const pcp::Cross_map_result r = pcp::compute_cross_map(s, t, al.matrix);
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_TRUE(r.pairing.shared) << r.pairing.structure.message;
  EXPECT_TRUE(r.source_certified);
  EXPECT_TRUE(r.target_certified);
  EXPECT_EQ(r.charts_not_one_to_one, 0u);
  EXPECT_TRUE(r.bijective);
  ASSERT_TRUE(r.source_map);
  EXPECT_EQ(r.source_map->genus(), 1);
  std::printf("torus/donut: %zu charts, %zu corners, %zu charts merged\n", r.charts, r.corners, r.chart_removals);
}

// The pairing's budgets are counts, not times: two runs count the same work and give the same
// labels; a limit of exactly that work lets the run finish, one unit less stops it with the
// pairing's own error (method failed, exit status 3), and a tiny limit stops it early.
TEST(PairPolycube, WorkLimitIsDeterministicAndHasItsOwnError)
{
  const Mesh a = load(pcp_test::generated_mesh("animal_a.off"));
  Mesh b = load(pcp_test::generated_mesh("animal_b.off"));
  ASSERT_GT(num_faces(a), 0u);
  ASSERT_GT(num_faces(b), 0u);
  pcp::transform_mesh(b, pcp::align_meshes(a, b, {}, pcp::Alignment_options()).matrix);
  const pcp::Labeling_result l = pcp::compute_polycube_labeling(a);
  ASSERT_TRUE(l.check.valid()) << l.check.summary();
  pcp::Pair_polycube_options o;
  o.max_work = 0; // no limit: the whole pairing is counted
  const pcp::Pair_labelings first = pcp::pair_target_labeling(a, l.labels, b, o);
  const pcp::Pair_labelings second = pcp::pair_target_labeling(a, l.labels, b, o);
  EXPECT_GT(first.work, 0u);
  EXPECT_EQ(first.work, second.work);
  EXPECT_EQ(first.structure_evaluations, second.structure_evaluations);
  EXPECT_EQ(first.target_labels, second.target_labels);
  EXPECT_EQ(first.target_chart_of_face, second.target_chart_of_face);
  EXPECT_LE(first.structure_evaluations, first.attempts * o.structure_repair_evaluations);
  std::printf("animal pair: pairing work %zu units, %zu structure evaluations, %zu attempts, route %s\n", first.work,
              first.structure_evaluations, first.attempts, first.route.c_str());
  o.max_work = first.work;
  const pcp::Pair_labelings exact = pcp::pair_target_labeling(a, l.labels, b, o);
  EXPECT_EQ(exact.target_labels, first.target_labels);
  for(std::size_t limit : {first.work - 1, std::size_t(1000)}) {
    o.max_work = limit;
    try {
      pcp::pair_target_labeling(a, l.labels, b, o);
      ADD_FAILURE() << "no error with a limit of " << limit << " units";
    } catch(const pcp::Pair_polycube_error& e) {
      EXPECT_EQ(e.code(), pcp::Pair_polycube_error_code::work_limit_exceeded);
      EXPECT_EQ(e.kind(), pcp::Failure_kind::method_failed);
      EXPECT_EQ(e.exit_status(), 3);
      EXPECT_EQ(e.limit(), limit);
      EXPECT_GT(e.work(), limit);
      EXPECT_LE(e.work(), first.work);
      EXPECT_FALSE(e.step().empty());
      EXPECT_NE(std::string(e.what()).find("max_work"), std::string::npos) << e.what();
    }
  }
}

TEST(PairPolycube, StructureComparisonDetectsAMissingChart)
{
  const Mesh a = load(pcp_test::generated_mesh("animal_a.off"));
  ASSERT_GT(num_faces(a), 0u);
  const pcp::Labeling_result l = pcp::compute_polycube_labeling(a);
  ASSERT_TRUE(l.check.valid());
  const pcp::Chart_structure_comparison same =
      pcp::compare_chart_structures(a, l.labels, a, l.labels, l.check.chart_of_face);
  EXPECT_TRUE(same.same) << same.message;
  // Claim that the faces of chart 0 belong to chart 1: chart 0 is missing, chart 1 split or joined.
  std::vector<std::size_t> ids = l.check.chart_of_face;
  for(std::size_t& c : ids)
    if(c == 0)
      c = 1;
  const pcp::Chart_structure_comparison other = pcp::compare_chart_structures(a, l.labels, a, l.labels, ids);
  EXPECT_FALSE(other.same);
  EXPECT_FALSE(other.message.empty());
}

// camel/horse: the camel's labeling carried to the horse needs the local structure repair (before
// it, even after 4 chart merges (31 charts) one chart touched the big side chart in two runs:
// neighbours 8 9 0 20 0 for 8 9 20 0, and the horse labeling had violations; with it, measured: 37
// charts, 70 corners after one merge). The camel's tail lies inside its big side chart. Parts only
// the camel has show as charts of the camel's labeling merged into neighbours (chart_removals)
// before the shared structure is reached, not as charts of that structure.
TEST(PairPolycube, CamelHorseShareOneStructure)
{
  PCP_REQUIRE_MESH_DIR();
  const Mesh s = load(pcp_test::shared_mesh("camel_closed_cgal.off"));
  const Mesh t = load(pcp_test::shared_mesh("horse_closed_vhacd.off"));
  const pcp::Alignment al = pcp::align_meshes(s, t, {}, pcp::Alignment_options());
  // The camel leads (what this test is about): the horse leading is not tried.
  pcp::Cross_map_options o = structure_only();
  o.try_both_leaders = false;
  const pcp::Cross_map_result r = pcp::compute_cross_map(s, t, al.matrix, o);
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_EQ(r.leader, "source");
  EXPECT_TRUE(r.pairing.shared) << r.pairing.structure.message;
  EXPECT_TRUE(r.pairing.source_check.valid()) << r.pairing.source_check.summary();
  EXPECT_TRUE(r.pairing.target_check.valid()) << r.pairing.target_check.summary();
  EXPECT_EQ(r.pairing.structure.source_charts, r.pairing.structure.target_charts);
  EXPECT_EQ(r.pairing.structure.source_corners, r.pairing.structure.target_corners);
  EXPECT_TRUE(r.source_certified) << r.source_map->certificate().message;
  // The local structure repair is what shares the structure here, within its budget of candidate
  // edits per attempt (measured: 259 evaluations, 8.5e8 work units in the last pairing).
  EXPECT_GT(r.pairing.structure_evaluations, 0u);
  EXPECT_LE(r.pairing.structure_evaluations, r.pairing.attempts * o.pairing.structure_repair_evaluations);
  EXPECT_LE(r.pairing.work, o.pairing.max_work);
  std::printf("camel/horse: %zu charts, %zu corners, leader %s, route %s, %zu charts merged, target map %s, %zu charts "
              "of Phi not one to one, bijective %d; last pairing %zu work units, %zu structure evaluations\n",
              r.charts, r.corners, r.leader.c_str(), r.pairing.route.c_str(), r.chart_removals,
              r.target_certified ? "certified" : "not certified", r.charts_not_one_to_one, int(r.bijective),
              r.pairing.work, r.pairing.structure_evaluations);
}

namespace {

namespace il = CGAL::Polycube_cross_param::internal::labeling;
namespace ipp = CGAL::Polycube_cross_param::internal::pair_polycube;

// The generated animal, its labeling and its face graph, for the tests of the pairing machinery
// on a mesh paired with itself (no deformation: the samples are the mesh's own face centroids).
struct Self_pairing
{
  Mesh mesh;
  pcp::Labeling_result labeling;
  il::Face_graph graph;
  il::Chart_structure structure;
};

Self_pairing self_pairing()
{
  Self_pairing s;
  s.mesh = load(pcp_test::generated_mesh("animal_a.off"));
  s.labeling = pcp::compute_polycube_labeling(s.mesh);
  s.graph = il::make_face_graph(s.mesh, CGAL::parameters::default_values());
  s.structure = il::analyse_charts(s.graph, s.labeling.labels);
  return s;
}

} // namespace

// A source chart missing on the target: the local structure repair grows it again (before, it
// returned at once when a chart was missing, e.g. spot/blub, 34 of 37 charts).
TEST(PairPolycube, StructureRepairGrowsAMissingChart)
{
  const Self_pairing s = self_pairing();
  ASSERT_GT(num_faces(s.mesh), 0u);
  ASSERT_TRUE(s.labeling.check.valid());
  ASSERT_GT(s.structure.charts.size(), 2u);
  ipp::Pairing_parameters p;
  p.normal_fit_rounds = 0;
  const ipp::Pairing pairing(s.graph, s.structure, s.graph, p);
  std::vector<std::size_t> id = s.structure.chart_of_face;
  ASSERT_EQ(pairing.distance(id), 0u);
  // The faces of chart 0 are given to its first neighbour: chart 0 is missing.
  const std::size_t lost = 0;
  ASSERT_FALSE(s.structure.charts[lost].neighbors.empty());
  const std::size_t into = *s.structure.charts[lost].neighbors.begin();
  for(std::size_t& c : id)
    if(c == lost)
      c = into;
  const std::size_t before = pairing.distance(id);
  EXPECT_GT(before, 0u);
  const std::size_t after = pairing.refine(id);
  EXPECT_LT(after, before);
  EXPECT_EQ(after, pairing.distance(id));
  EXPECT_NE(std::find(id.begin(), id.end(), lost), id.end()) << "chart " << lost << " is still missing";
  std::printf("missing chart %zu (given to %zu): structure distance %zu -> %zu\n", lost, into, before, after);
}

// The normal fit: a mesh paired with itself is left as it is; a target whose chart boundaries
// were pushed two rings into the neighbouring charts (same structure, worse fit to the normals)
// gets a lower misfit and keeps the structure.
TEST(PairPolycube, NormalFitLowersTheMisfitAndKeepsTheStructure)
{
  const Self_pairing s = self_pairing();
  ASSERT_GT(num_faces(s.mesh), 0u);
  ASSERT_TRUE(s.labeling.check.valid());
  ipp::Pairing_parameters p;
  p.normal_fit_rounds = 8;
  const ipp::Pairing pairing(s.graph, s.structure, s.graph, p);
  std::vector<std::size_t> id = s.structure.chart_of_face;
  EXPECT_EQ(pairing.fit_normals(id), 0u);
  EXPECT_EQ(id, s.structure.chart_of_face);
  // Every face next to a chart of higher index takes that chart, two rings deep (one ring when
  // two rings change the structure).
  bool same = false;
  for(int rings = 2; rings > 0 && !same; --rings) {
    id = s.structure.chart_of_face;
    for(int ring = 0; ring < rings; ++ring) {
      std::vector<std::size_t> next = id;
      for(std::size_t f = 0; f < id.size(); ++f)
        for(std::size_t n : s.graph.neighbor[f])
          if(n != il::no_index && id[n] > next[f] && id[n] > id[f])
            next[f] = id[n];
      id = next;
    }
    pairing.repair(id);
    same = pairing.distance(id) == 0;
  }
  ASSERT_TRUE(same) << "the pushed boundaries changed the structure";
  const double pushed = pairing.misfit(id, true), source = pairing.misfit(id, false);
  ASSERT_GT(pushed, source);
  const std::size_t rounds = pairing.fit_normals(id);
  EXPECT_GT(rounds, 0u);
  EXPECT_EQ(pairing.distance(id), 0u);
  const double fitted = pairing.misfit(id, true);
  EXPECT_LT(fitted, pushed);
  std::printf("normal fit: misfit %.4f (source %.4f) -> %.4f in %zu rounds\n", pushed, source, fitted, rounds);
}

// The small-chart merge: every chart under the threshold that a merge can take away is merged,
// only faces of such charts change, and the labeling stays valid; a threshold of 0 changes nothing.
TEST(PairPolycube, MergeSmallChartsKeepsTheLabelingValid)
{
  const Self_pairing s = self_pairing();
  ASSERT_GT(num_faces(s.mesh), 0u);
  ASSERT_TRUE(s.labeling.check.valid());
  const pcp::Chart_merge_result none = pcp::merge_small_charts(s.mesh, s.labeling.labels, 0.0);
  EXPECT_EQ(none.merged, 0u);
  EXPECT_EQ(none.labels, s.labeling.labels);
  // The threshold raised over the chart areas, smallest first, until a merge keeps the labeling
  // valid (the animal's two smallest charts cannot be merged: measured); within the smaller half.
  std::vector<double> areas;
  for(const il::Chart& c : s.structure.charts)
    areas.push_back(c.area / s.graph.total_area);
  std::sort(areas.begin(), areas.end());
  ASSERT_GE(areas.size(), 3u);
  double threshold = 0;
  pcp::Chart_merge_result m;
  for(std::size_t k = 0; k < areas.size() / 2 && m.merged == 0; ++k) {
    threshold = areas[k] * 1.001;
    m = pcp::merge_small_charts(s.mesh, s.labeling.labels, threshold);
    EXPECT_TRUE(m.check.valid()) << m.check.summary();
  }
  EXPECT_GE(m.merged, 1u) << "no chart of the smaller half could be merged";
  EXPECT_LT(m.check.charts, s.labeling.check.charts);
  for(std::size_t f = 0; f < m.labels.size(); ++f)
    if(m.labels[f] != s.labeling.labels[f]) {
      const il::Chart& c = s.structure.charts[s.structure.chart_of_face[f]];
      EXPECT_LT(c.area, threshold * s.graph.total_area) << "face " << f << " of a chart above the threshold changed";
    }
  std::printf("merge below %.4f of the area: %zu merged, %zu -> %zu charts\n", threshold, m.merged,
              s.labeling.check.charts, m.check.charts);
}

// The attempt choice by misfit: gathering more attempts with the source's structure never returns
// a target that fits its normals worse than the first such attempt, and a mesh paired with itself
// is still the exact "nearest" labeling (its misfit is the source's).
TEST(PairPolycube, PairingKeepsTheAttemptOfLeastMisfit)
{
  const Mesh& a = pair_of_animals().a;
  const Mesh& b = pair_of_animals().b;
  ASSERT_GT(num_faces(a), 0u);
  ASSERT_GT(num_faces(b), 0u);
  Mesh aligned = b;
  pcp::transform_mesh(aligned, pcp::align_meshes(a, b, {}, pcp::Alignment_options()).matrix);
  const pcp::Labeling_result la = pcp::compute_polycube_labeling(a);
  ASSERT_TRUE(la.check.valid());
  const il::Face_graph gs = il::make_face_graph(a, CGAL::parameters::default_values());
  const il::Face_graph gt = il::make_face_graph(aligned, CGAL::parameters::default_values());
  const il::Chart_structure ss = il::analyse_charts(gs, la.labels);
  auto run = [&](std::size_t structured, double tolerance) {
    ipp::Pairing_parameters p;
    p.smoothness = {1.0, 3.0, 0.3};
    p.structured_attempts = structured;
    p.misfit_tolerance = tolerance;
    return ipp::pair_labeling(gs, ss, gt, p);
  };
  const ipp::Pairing_result first = run(1, 0.0), best = run(5, 0.0);
  ASSERT_FALSE(first.chart_id.empty());
  ASSERT_FALSE(best.chart_id.empty());
  const ipp::Pairing pairing(gs, ss, gt, ipp::Pairing_parameters());
  ASSERT_EQ(pairing.distance(first.chart_id), 0u) << "no attempt gives the animal's structure";
  ASSERT_EQ(pairing.distance(best.chart_id), 0u);
  const double m_first = pairing.misfit(first.chart_id, true), m_best = pairing.misfit(best.chart_id, true);
  EXPECT_LE(m_best, m_first + 1e-12);
  EXPECT_GE(best.attempts, first.attempts);
  std::printf("animal pair misfit: first structured attempt (%s) %.4f, least of %zu attempts (%s) %.4f, source %.4f\n",
              first.route.c_str(), m_first, best.attempts, best.route.c_str(), m_best, pairing.misfit(first.chart_id, false));
  // A mesh paired with itself: the first attempt fits as well as the source, so it is returned.
  const ipp::Pairing_result self = ipp::pair_labeling(gs, ss, gs, ipp::Pairing_parameters());
  EXPECT_EQ(self.route, "nearest");
  EXPECT_EQ(self.chart_id, ss.chart_of_face);
}
