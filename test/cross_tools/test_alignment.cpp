// Alignment: Umeyama from point pairs, the 24 axis-aligned rotations, automatic alignment by
// shape overlap on real and generated pairs, recovery of a known transform, scale-freeness.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "cross_test_util.h"
#include "test_support.h"

#include <CGAL/Polycube_cross_param/Alignment.h>
#include <CGAL/Polycube_cross_param/Feature_pairs.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <set>

namespace PCP = CGAL::Polycube_cross_param;
using namespace pcp_cross_test;

namespace {

using Mat3 = std::array<double, 9>;

Mat3 rotation_from_quaternion(double w, double x, double y, double z)
{
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  w /= n, x /= n, y /= n, z /= n;
  return {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), 2 * (x * y + w * z),
           1 - 2 * (x * x + z * z), 2 * (y * z - w * x), 2 * (x * z - w * y), 2 * (y * z + w * x),
           1 - 2 * (x * x + y * y)}};
}

Mat3 to_double(const PCP::Axis_aligned_rotation& R)
{
  Mat3 d;
  for(int i = 0; i < 9; ++i)
    d[i] = R[i];
  return d;
}

// Applies p -> s R p + t to every vertex of a copy of m.
Mesh transformed_copy(const Mesh& m, double s, const Mat3& R, const std::array<double, 3>& t)
{
  Mesh c = m;
  PCP::transform_mesh(c, PCP::similarity_matrix(s, R, t));
  return c;
}

// Max |a - b| over the linear part relative to its scale, and over the translation relative to
// `length`.
void expect_matrix_near(const PCP::Affine_matrix& a, const PCP::Affine_matrix& b, double scale,
                        double length, double tol)
{
  for(int r = 0; r < 3; ++r) {
    for(int c = 0; c < 3; ++c)
      EXPECT_NEAR(a[4 * r + c] / scale, b[4 * r + c] / scale, tol) << r << "," << c;
    EXPECT_NEAR(a[4 * r + 3] / length, b[4 * r + 3] / length, tol) << "translation " << r;
  }
}

std::array<double, 3> map_point(const PCP::Affine_matrix& m, const Point& p)
{
  return PCP::transform_point(m, to_array(p));
}

std::array<double, 3> rotate(const PCP::Axis_aligned_rotation& R, const std::array<double, 3>& v)
{
  return {{R[0] * v[0] + R[1] * v[1] + R[2] * v[2], R[3] * v[0] + R[4] * v[1] + R[5] * v[2],
           R[6] * v[0] + R[7] * v[1] + R[8] * v[2]}};
}

const PCP::Alignment_candidate& chosen(const PCP::Alignment& a)
{
  return a.candidates[a.chosen];
}

double second_best(const PCP::Alignment& a)
{
  double s = 0;
  for(std::size_t i = 0; i < a.candidates.size(); ++i)
    if(i != a.chosen)
      s = std::max(s, a.candidates[i].score);
  return s;
}

void print_alignment(const std::string& name, const PCP::Alignment& a, double seconds)
{
  double next_chamfer = 1e300;
  for(std::size_t i = 0; i < a.candidates.size(); ++i)
    if(i != a.chosen)
      next_chamfer = std::min(next_chamfer, a.candidates[i].chamfer);
  std::cout << "[alignment] " << name << ": " << PCP::describe_rotation(chosen(a).rotation)
            << ", overlap " << chosen(a).score << " (next best " << second_best(a) << "), chamfer "
            << chosen(a).chamfer << " (next best " << next_chamfer << "), scale " << a.scale << ", "
            << seconds << " s\n";
}

template <class F> double seconds_of(F&& f)
{
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

TEST(AxisAlignedRotations, AreTheTwentyFourProperRotationsOfTheCube)
{
  const auto rs = PCP::axis_aligned_rotations();
  ASSERT_EQ(rs.size(), 24u);
  EXPECT_EQ(rs.front(), (PCP::Axis_aligned_rotation{{1, 0, 0, 0, 1, 0, 0, 0, 1}}));
  std::set<PCP::Axis_aligned_rotation> all(rs.begin(), rs.end());
  EXPECT_EQ(all.size(), 24u);
  for(const auto& A : rs)
    for(const auto& B : rs) { // closed under composition: a group
      PCP::Axis_aligned_rotation C{};
      for(int r = 0; r < 3; ++r)
        for(int c = 0; c < 3; ++c)
          for(int k = 0; k < 3; ++k)
            C[3 * r + c] += A[3 * r + k] * B[3 * k + c];
      EXPECT_EQ(all.count(C), 1u);
    }
  EXPECT_EQ(PCP::describe_rotation(PCP::Axis_aligned_rotation{{-1, 0, 0, 0, 1, 0, 0, 0, -1}}),
            "180 deg about (0, 1, 0)");
}

TEST(PointPairAlignment, RecoversASimilarityAtEveryScale)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for(double scale : {1e-8, 1.0, 1e8}) {
    const Mat3 R = rotation_from_quaternion(0.3, -0.5, 0.7, 0.2);
    const double s = 2.5;
    const std::array<double, 3> t{{3 * scale, -1 * scale, 0.5 * scale}};
    std::vector<Point> target, source;
    for(int i = 0; i < 7; ++i) {
      const Point p(scale * u(rng), scale * u(rng), scale * u(rng));
      target.push_back(p);
      const auto q = PCP::transform_point(PCP::similarity_matrix(s, R, t), to_array(p));
      source.emplace_back(q[0], q[1], q[2]);
    }
    const PCP::Alignment a = PCP::align_point_pairs(target, source);
    EXPECT_EQ(a.method, PCP::Alignment_method::feature_pairs);
    EXPECT_NEAR(a.scale, s, 1e-9 * s);
    EXPECT_LT(a.score, 1e-9);
    expect_matrix_near(a.matrix, PCP::similarity_matrix(s, R, t), s, scale, 1e-9);
  }
}

TEST(PointPairAlignment, RejectsTooFewCollinearAndMismatchedPairs)
{
  using Code = PCP::Cross_parameterization_error_code;
  auto code_of = [](const std::vector<Point>& t, const std::vector<Point>& s) {
    try {
      PCP::align_point_pairs(t, s);
    } catch(const PCP::Cross_parameterization_error& e) {
      EXPECT_EQ(e.kind(), PCP::Failure_kind::bad_input);
      return e.code();
    }
    ADD_FAILURE() << "no error";
    return Code::write_failed;
  };
  const std::vector<Point> two{Point(0, 0, 0), Point(1, 0, 0)};
  const std::vector<Point> tri{Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)};
  const std::vector<Point> line{Point(0, 0, 0), Point(1, 1, 1), Point(2, 2, 2), Point(-3, -3, -3)};
  const std::vector<Point> same{Point(1, 2, 3), Point(1, 2, 3), Point(1, 2, 3)};
  const std::vector<Point> quad{Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1)};
  EXPECT_EQ(code_of(two, two), Code::too_few_pairs);
  EXPECT_EQ(code_of(tri, two), Code::incompatible_positions);
  EXPECT_EQ(code_of(line, quad), Code::degenerate_pairs);
  EXPECT_EQ(code_of(quad, line), Code::degenerate_pairs);
  EXPECT_EQ(code_of(same, tri), Code::degenerate_pairs);
  // 1e-12-sized but not collinear: fine (scale-free tolerance)
  std::vector<Point> tiny;
  for(const Point& p : quad)
    tiny.emplace_back(1e-12 * p.x(), 1e-12 * p.y(), 1e-12 * p.z());
  EXPECT_NO_THROW(PCP::align_point_pairs(tiny, quad));
  // three non-collinear pairs are enough
  EXPECT_NO_THROW(PCP::align_point_pairs(tri, tri));
}

TEST(UserAlignment, ChecksTheMatrix)
{
  using Code = PCP::Cross_parameterization_error_code;
  PCP::Affine_matrix m = PCP::similarity_matrix(2, {{0, -1, 0, 1, 0, 0, 0, 0, 1}}, {{1, 2, 3}});
  const PCP::Alignment a = PCP::user_alignment(m);
  EXPECT_EQ(a.method, PCP::Alignment_method::user);
  EXPECT_NEAR(a.scale, 2, 1e-12);
  const PCP::Affine_matrix inv = PCP::inverse_transform(m);
  const auto p = PCP::transform_point(inv, PCP::transform_point(m, {{0.3, -0.7, 5}}));
  EXPECT_NEAR(p[0], 0.3, 1e-12);
  EXPECT_NEAR(p[1], -0.7, 1e-12);
  EXPECT_NEAR(p[2], 5, 1e-12);
  auto code_of = [](const PCP::Affine_matrix& x) {
    try {
      PCP::user_alignment(x);
    } catch(const PCP::Cross_parameterization_error& e) {
      return e.code();
    }
    ADD_FAILURE() << "no error";
    return Code::write_failed;
  };
  PCP::Affine_matrix bad = m;
  bad[5] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(code_of(bad), Code::invalid_transform);
  bad = m;
  bad[14] = 1;
  EXPECT_EQ(code_of(bad), Code::invalid_transform);
  bad = PCP::similarity_matrix(1, {{1, 0, 0, 0, 1, 0, 1, 0, 0}}, {{0, 0, 0}});
  EXPECT_EQ(code_of(bad), Code::invalid_transform);
}

// A mesh aligned with a rotated, scaled, translated copy of itself: the automatic alignment
// finds the rotation and recovers scale and translation (volumes and centroids are exact).
TEST(AutomaticAlignment, RecoversTheTransformOfACopy)
{
  const auto rotations = PCP::axis_aligned_rotations();
  auto check = [&](const Mesh& m, const std::vector<std::size_t>& which) {
    const double d = bbox_diagonal(m);
    for(double scale : {1e-8, 1.0, 1e8})
      for(std::size_t ri : which) {
        const PCP::Axis_aligned_rotation& R0 = rotations[ri];
        const std::array<double, 3> t0{{0.7 * scale * d, -2.0 * scale * d, 10.0 * scale * d}};
        const Mesh copy = transformed_copy(m, scale, to_double(R0), t0);
        // source = m, target = copy: the alignment maps the copy back onto m
        const PCP::Alignment a = PCP::align_automatically(m, copy);
        ASSERT_EQ(a.candidates.size(), 24u);
        const PCP::Affine_matrix expected =
            PCP::inverse_transform(PCP::similarity_matrix(scale, to_double(R0), t0));
        SCOPED_TRACE("scale " + std::to_string(scale) + ", rotation " + std::to_string(ri));
        EXPECT_NEAR(a.scale, 1 / scale, 1e-9 / scale);
        EXPECT_GT(chosen(a).score, 0.99);
        EXPECT_LT(chosen(a).chamfer, 1e-9);
        expect_matrix_near(a.matrix, expected, 1 / scale, d, 1e-9);
      }
  };
  const std::string path = pcp_test::generated_mesh("animal_a.off");
  if(std::filesystem::exists(path))
    check(read_mesh(path), {10, 23});
  if(pcp_test::has_mesh_dir())
    check(read_mesh(pcp_test::shared_mesh("camel_closed_cgal.off")), {13});
  if(!std::filesystem::exists(path) && !pcp_test::has_mesh_dir())
    GTEST_SKIP() << "no mesh";
}

TEST(AutomaticAlignment, RejectsAFlatMesh)
{
  Mesh flat;
  const auto a = flat.add_vertex(Point(0, 0, 0)), b = flat.add_vertex(Point(1, 0, 0)),
             c = flat.add_vertex(Point(0, 1, 0));
  flat.add_face(a, b, c);
  try {
    PCP::align_automatically(flat, flat);
    ADD_FAILURE() << "no error";
  } catch(const PCP::Cross_parameterization_error& e) {
    EXPECT_EQ(e.code(), PCP::Cross_parameterization_error_code::empty_mesh);
  }
}

// camel (+z) / horse (-z), both +y up: the horse must be turned around, nose and hooves near
// their partners (the hand-made feature file test/data/features/camel_horse_5.txt).
TEST(AutomaticAlignment, TurnsTheHorseAroundOntoTheCamel)
{
  PCP_REQUIRE_MESH_DIR();
  const Mesh camel = read_mesh(pcp_test::shared_mesh("camel_closed_cgal.off"));
  const Mesh horse = read_mesh(pcp_test::shared_mesh("horse_closed_vhacd.off"));
  PCP::Alignment a;
  const double sec = seconds_of([&] { a = PCP::align_automatically(camel, horse); });
  print_alignment("camel <- horse", a, sec);
  EXPECT_EQ(chosen(a).rotation, (PCP::Axis_aligned_rotation{{-1, 0, 0, 0, 1, 0, 0, 0, -1}}));
  const auto pairs =
      PCP::read_feature_pairs(pcp_test::test_data("features/camel_horse_5.txt"), camel, horse);
  ASSERT_EQ(pairs.size(), 5u);
  const double diag = a.scale * bbox_diagonal(horse); // the target's diagonal, in the source frame
  const char* names[5] = {"nose", "front left hoof", "front right hoof", "back left hoof",
                          "back right hoof"};
  double worst = 0;
  for(std::size_t i = 0; i < pairs.size(); ++i) {
    const double pct =
        100 *
        distance(map_point(a.matrix, pairs[i].target_point), to_array(pairs[i].source_point)) /
        diag;
    std::cout << "[alignment] camel <- horse " << names[i] << ": " << pct
              << " % of the target's bbox diagonal\n";
    worst = std::max(worst, pct);
  }
  // The 5 % bar of issue 6 is out of reach of ANY similarity: the horse walks (staggered legs)
  // and turns its head to its left; the least-squares similarity of these 5 pairs leaves 11 %
  // (asserted below) and the best minimax similarity 9.0 % (Nelder-Mead, 20 restarts, outside
  // this test). So we require the turned-around pose, every hoof within 15 % and the nose within
  // 25 % (measured: 11.2-14.8 % and 19.4 %); the unturned pose leaves the nose beyond 60 %.
  for(std::size_t i = 1; i < pairs.size(); ++i)
    EXPECT_LT(
        100 *
            distance(map_point(a.matrix, pairs[i].target_point), to_array(pairs[i].source_point)) /
            diag,
        15.0)
        << names[i];
  EXPECT_LT(worst, 25.0);
  const PCP::Alignment lsq = PCP::align_with_feature_pairs(pairs);
  double lsq_worst = 0;
  for(const auto& p : pairs)
    lsq_worst = std::max(
        lsq_worst, 100 * distance(map_point(lsq.matrix, p.target_point), to_array(p.source_point)) /
                       (lsq.scale * bbox_diagonal(horse)));
  std::cout << "[alignment] camel <- horse from the 5 feature pairs (least squares): worst "
            << lsq_worst << " %, rotation "
            << PCP::describe_rotation(std::array<double, 9>{
                   {lsq.matrix[0] / lsq.scale, lsq.matrix[1] / lsq.scale, lsq.matrix[2] / lsq.scale,
                    lsq.matrix[4] / lsq.scale, lsq.matrix[5] / lsq.scale, lsq.matrix[6] / lsq.scale,
                    lsq.matrix[8] / lsq.scale, lsq.matrix[9] / lsq.scale,
                    lsq.matrix[10] / lsq.scale}})
            << "\n";
  EXPECT_GT(lsq_worst, 5.0); // documents that the 5 % bar cannot be met by a similarity
  EXPECT_LT(lsq_worst, 12.0);
  const double identity_nose = 100 *
                               distance(map_point(a.candidates[0].matrix, pairs[0].target_point),
                                        to_array(pairs[0].source_point)) /
                               diag;
  std::cout << "[alignment] camel <- horse unturned (identity candidate) nose: " << identity_nose
            << " %\n";
  EXPECT_GT(identity_nose, 60.0);
}

TEST(AutomaticAlignment, TurnsTheHorseToFaceLikeTheCow)
{
  PCP_REQUIRE_MESH_DIR();
  const Mesh cow = read_mesh(pcp_test::shared_mesh("cow_libigl.off"));
  const Mesh horse = read_mesh(pcp_test::shared_mesh("horse_closed_vhacd.off"));
  PCP::Alignment a;
  const double sec = seconds_of([&] { a = PCP::align_automatically(cow, horse); });
  print_alignment("cow <- horse", a, sec);
  // the horse's forward -z must become the cow's forward +x, up stays up
  EXPECT_EQ(rotate(chosen(a).rotation, {{0, 0, -1}}), (std::array<double, 3>{{1, 0, 0}}));
  EXPECT_EQ(rotate(chosen(a).rotation, {{0, 1, 0}}), (std::array<double, 3>{{0, 1, 0}}));
}

// The shipped user alignment of blub onto spot (data/transforms/blub_onto_spot.txt, a half turn
// about y and a scale): blub's bounding box lands on spot's (same centre and diagonal), and blub's
// long tail (its far end at -z) on spot's back (+z).
TEST(UserAlignment, ShippedBlubOntoSpotFile)
{
  PCP_REQUIRE_MESH_DIR();
  const PCP::Affine_matrix m =
      PCP::read_affine_matrix_file(std::string(PCP_TEST_DATA_DIR) + "/../../data/transforms/blub_onto_spot.txt");
  EXPECT_EQ(PCP::user_alignment(m).method, PCP::Alignment_method::user);
  const Mesh spot = read_mesh(pcp_test::shared_mesh("spot.obj"));
  Mesh blub = read_mesh(pcp_test::shared_mesh("blub_cinolib.obj"));
  const CGAL::Bbox_3 before = CGAL::Polygon_mesh_processing::bbox(blub);
  PCP::transform_mesh(blub, m);
  const CGAL::Bbox_3 bs = CGAL::Polygon_mesh_processing::bbox(spot), bb = CGAL::Polygon_mesh_processing::bbox(blub);
  for(int i = 0; i < 3; ++i)
    EXPECT_NEAR(bs.min(i) + bs.max(i), bb.min(i) + bb.max(i), 1e-6) << "centre, axis " << i;
  EXPECT_NEAR(bbox_diagonal(spot), bbox_diagonal(blub), 1e-6);
  // blub's tail tip (its vertex of least z, at -1.91) becomes the vertex of greatest z, spot's back
  EXPECT_LT(before.zmin(), -1.9);
  const Mesh original = read_mesh(pcp_test::shared_mesh("blub_cinolib.obj"));
  auto tip = *vertices(original).begin();
  for(auto v : vertices(original))
    if(original.point(v).z() < original.point(tip).z())
      tip = v;
  EXPECT_NEAR(blub.point(tip).z(), bb.zmax(), 1e-9);
  EXPECT_GT(blub.point(tip).z(), bs.zmax() - 0.05 * bbox_diagonal(spot));
}

TEST(AutomaticAlignment, BringsTheDonutAxisOntoTheTorusAxis)
{
  PCP_REQUIRE_MESH_DIR();
  const Mesh torus = read_mesh(pcp_test::shared_mesh("torus_cinolib.obj"));
  const Mesh donut = read_mesh(pcp_test::shared_mesh("donut_jsb.obj"));
  PCP::Alignment a;
  const double sec = seconds_of([&] { a = PCP::align_automatically(torus, donut); });
  print_alignment("torus <- donut", a, sec);
  const auto axis = rotate(chosen(a).rotation, {{0, 1, 0}});
  EXPECT_EQ(std::abs(axis[2]), 1.0) << "the donut's axis y must map onto the torus's axis z";
}

TEST(AutomaticAlignment, KeepsTheGeneratedAnimalsAsTheyAre)
{
  const std::string pa = pcp_test::generated_mesh("animal_a.off"),
                    pb = pcp_test::generated_mesh("animal_b.off");
  if(!std::filesystem::exists(pa) || !std::filesystem::exists(pb))
    GTEST_SKIP() << "animals not generated";
  const Mesh A = read_mesh(pa), B = read_mesh(pb);
  PCP::Alignment a;
  const double sec = seconds_of([&] { a = PCP::align_automatically(A, B); });
  print_alignment("animal_a <- animal_b", a, sec);
  EXPECT_EQ(chosen(a).rotation, (PCP::Axis_aligned_rotation{{1, 0, 0, 0, 1, 0, 0, 0, 1}}));
}

TEST(AlignMeshes, PicksUserThenFeaturesThenAutomatic)
{
  PCP_REQUIRE_MESH_DIR();
  const Mesh camel = read_mesh(pcp_test::shared_mesh("camel_closed_cgal.off"));
  const Mesh horse = read_mesh(pcp_test::shared_mesh("horse_closed_vhacd.off"));
  const auto pairs =
      PCP::read_feature_pairs(pcp_test::test_data("features/camel_horse_5.txt"), camel, horse);
  PCP::Alignment_options o;
  EXPECT_EQ(PCP::align_meshes(camel, horse, pairs, o).method, PCP::Alignment_method::feature_pairs);
  EXPECT_EQ(PCP::align_meshes(camel, horse, {}, o).method, PCP::Alignment_method::automatic);
  o.automatic = false;
  EXPECT_EQ(PCP::align_meshes(camel, horse, {}, o).method, PCP::Alignment_method::identity);
  o.user_matrix = PCP::similarity_matrix(1, {{1, 0, 0, 0, 1, 0, 0, 0, 1}}, {{0, 1, 0}});
  EXPECT_EQ(PCP::align_meshes(camel, horse, pairs, o).method, PCP::Alignment_method::user);
  EXPECT_STREQ(PCP::to_string(PCP::Alignment_method::feature_pairs), "features");
}

// The default route (volume normalization, translation refinement, Chamfer criterion) picks the
// right rotations at several grid sizes (measured with the overlap criterion: without the
// refinement a 32^3 grid turns the horse upside down; bounding-box normalization without it picks
// a wrong rotation at 32^3 and 64^3).
TEST(AutomaticAlignment, IsStableAcrossGridSizes)
{
  PCP_REQUIRE_MESH_DIR();
  const Mesh camel = read_mesh(pcp_test::shared_mesh("camel_closed_cgal.off"));
  const Mesh horse = read_mesh(pcp_test::shared_mesh("horse_closed_vhacd.off"));
  const Mesh cow = read_mesh(pcp_test::shared_mesh("cow_libigl.off"));
  for(int N : {32, 96}) {
    PCP::Automatic_alignment_options o;
    o.grid_resolution = N;
    const PCP::Alignment a = PCP::align_automatically(camel, horse, o);
    EXPECT_EQ(chosen(a).rotation, (PCP::Axis_aligned_rotation{{-1, 0, 0, 0, 1, 0, 0, 0, -1}})) << N;
    const PCP::Alignment b = PCP::align_automatically(cow, horse, o);
    EXPECT_EQ(rotate(chosen(b).rotation, {{0, 0, -1}}), (std::array<double, 3>{{1, 0, 0}})) << N;
    print_alignment("grid " + std::to_string(N) + ": camel <- horse", a, 0);
    print_alignment("grid " + std::to_string(N) + ": cow <- horse", b, 0);
  }
}

// The other criterion, the volume overlap, picks the same rotations (with narrower margins).
TEST(AutomaticAlignment, OverlapCriterionOnThePairs)
{
  PCP_REQUIRE_MESH_DIR();
  const Mesh camel = read_mesh(pcp_test::shared_mesh("camel_closed_cgal.off"));
  const Mesh horse = read_mesh(pcp_test::shared_mesh("horse_closed_vhacd.off"));
  const Mesh cow = read_mesh(pcp_test::shared_mesh("cow_libigl.off"));
  const Mesh torus = read_mesh(pcp_test::shared_mesh("torus_cinolib.obj"));
  const Mesh donut = read_mesh(pcp_test::shared_mesh("donut_jsb.obj"));
  PCP::Automatic_alignment_options o;
  o.criterion = PCP::Alignment_criterion::overlap;
  const PCP::Alignment a = PCP::align_automatically(camel, horse, o);
  print_alignment("overlap: camel <- horse", a, 0);
  EXPECT_EQ(chosen(a).rotation, (PCP::Axis_aligned_rotation{{-1, 0, 0, 0, 1, 0, 0, 0, -1}}));
  const PCP::Alignment b = PCP::align_automatically(cow, horse, o);
  print_alignment("overlap: cow <- horse", b, 0);
  EXPECT_EQ(rotate(chosen(b).rotation, {{0, 0, -1}}), (std::array<double, 3>{{1, 0, 0}}));
  EXPECT_EQ(rotate(chosen(b).rotation, {{0, 1, 0}}), (std::array<double, 3>{{0, 1, 0}}));
  const PCP::Alignment c = PCP::align_automatically(torus, donut, o);
  print_alignment("overlap: torus <- donut", c, 0);
  EXPECT_EQ(std::abs(rotate(chosen(c).rotation, {{0, 1, 0}})[2]), 1.0);
  const std::string pa = pcp_test::generated_mesh("animal_a.off"),
                    pb = pcp_test::generated_mesh("animal_b.off");
  if(std::filesystem::exists(pa) && std::filesystem::exists(pb)) {
    const PCP::Alignment d = PCP::align_automatically(read_mesh(pa), read_mesh(pb), o);
    print_alignment("overlap: animal_a <- animal_b", d, 0);
    EXPECT_EQ(chosen(d).rotation, (PCP::Axis_aligned_rotation{{1, 0, 0, 0, 1, 0, 0, 0, 1}}));
  }
}

// Spot faces -z and blub +z (both +y up): the Chamfer-like distance alone prefers the identity
// (blub's tail on spot's head, 0.052 against 0.072); the volume profiles along the axes (a heavy
// head against a thin tail) pick the half turn about y, the rotation of the shipped
// data/transforms/blub_onto_spot.txt. The Chamfer criterion alone still keeps the identity.
TEST(AutomaticAlignment, TurnsBlubToFaceLikeSpotByTheVolumeProfiles)
{
  PCP_REQUIRE_MESH_DIR();
  const Mesh spot = read_mesh(pcp_test::shared_mesh("spot.obj"));
  const Mesh blub = read_mesh(pcp_test::shared_mesh("blub_cinolib.obj"));
  PCP::Alignment a;
  const double sec = seconds_of([&] { a = PCP::align_automatically(spot, blub); });
  print_alignment("spot <- blub", a, sec);
  EXPECT_EQ(chosen(a).rotation, (PCP::Axis_aligned_rotation{{-1, 0, 0, 0, 1, 0, 0, 0, -1}}));
  EXPECT_GT(chosen(a).chamfer, a.candidates[0].chamfer) << "the identity fits the surfaces better";
  EXPECT_LT(chosen(a).profile, a.candidates[0].profile);
  PCP::Automatic_alignment_options o;
  o.criterion = PCP::Alignment_criterion::chamfer;
  EXPECT_EQ(chosen(PCP::align_automatically(spot, blub, o)).rotation,
            (PCP::Axis_aligned_rotation{{1, 0, 0, 0, 1, 0, 0, 0, 1}}));
}
