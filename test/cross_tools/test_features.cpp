// Feature file: format (comments, blank lines, CRLF, BOM), every error with file:line, location
// of index pairs and point pairs (snapped to the surface, not to the nearest vertex).
// SPDX-License-Identifier: GPL-3.0-or-later
#include "cross_test_util.h"
#include "test_support.h"

#include <CGAL/Polycube_cross_param/Feature_pairs.h>

#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/generators.h>

#include <set>
#include <sstream>

namespace PCP = CGAL::Polycube_cross_param;
using Cp_code = PCP::Cross_parameterization_error_code;
using namespace pcp_cross_test;

namespace {

PCP::Feature_file parse(const std::string& text) // NOLINT
{
  std::istringstream in(text);
  return PCP::parse_feature_pairs(in, "f.txt");
}

// The error of parsing `text`; fails the test when there is none.
PCP::Cross_parameterization_error parse_error(const std::string& text)
{
  try {
    parse(text);
  } catch(const PCP::Cross_parameterization_error& e) {
    return e;
  }
  ADD_FAILURE() << "no error for: " << text;
  return PCP::Cross_parameterization_error(Cp_code::write_failed);
}

// The unit cube [0,1]^3 as a triangle mesh (12 faces, 8 vertices).
Mesh unit_cube()
{
  Mesh m;
  CGAL::make_hexahedron(Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0),
                        Point(0, 1, 1), Point(0, 0, 1), Point(1, 0, 1), Point(1, 1, 1), m);
  CGAL::Polygon_mesh_processing::triangulate_faces(m);
  return m;
}

} // namespace

TEST(FeatureFile, ParsesIndexPairsWithCommentsAndBlankLines)
{
  const PCP::Feature_file f =
      parse("# header\n\n0 5\n  12\t7   # trailing comment\r\n#only a comment\n3 3\n");
  EXPECT_EQ(f.form, PCP::Feature_form::vertex_indices);
  ASSERT_EQ(f.pairs.size(), 3u);
  EXPECT_EQ(f.pairs[0].source_index, 0u);
  EXPECT_EQ(f.pairs[0].target_index, 5u);
  EXPECT_EQ(f.pairs[1].source_index, 12u);
  EXPECT_EQ(f.pairs[1].target_index, 7u);
  EXPECT_EQ(f.pairs[1].line, 4);
  EXPECT_EQ(f.pairs[2].line, 6);
}

TEST(FeatureFile, ParsesPointPairsAndAnEmptyFile)
{
  const PCP::Feature_file f = parse("1 2 3 -4e-3 5.5 +6\n");
  EXPECT_EQ(f.form, PCP::Feature_form::points);
  ASSERT_EQ(f.pairs.size(), 1u);
  EXPECT_DOUBLE_EQ(f.pairs[0].source_point[2], 3);
  EXPECT_DOUBLE_EQ(f.pairs[0].target_point[0], -4e-3);
  EXPECT_DOUBLE_EQ(f.pairs[0].target_point[2], 6);
  const PCP::Feature_file e = parse("# nothing\n\n");
  EXPECT_EQ(e.form, PCP::Feature_form::none);
  EXPECT_TRUE(e.pairs.empty());
}

TEST(FeatureFile, ReportsEveryErrorWithFileAndLine)
{
  struct Case
  {
    const char* text;
    Cp_code code;
    int line;
  };
  const Case cases[] = {
      {"0 1\n2\n", Cp_code::bad_token_count, 2},
      {"0 1 2\n", Cp_code::bad_token_count, 1},
      {"1 2 3 4 5 6 7\n", Cp_code::bad_token_count, 1},
      {"\n\n0 x\n", Cp_code::not_a_number, 3},
      {"0 -1\n", Cp_code::not_a_number, 1},
      {"0 1.5\n", Cp_code::not_a_number, 1},
      {"0 1e2\n", Cp_code::not_a_number, 1},
      {"1 2 3 4 5 nan\n", Cp_code::not_a_number, 1},
      {"1 2 3 4 5 inf\n", Cp_code::not_a_number, 1},
      {"1 2 3 4 5 1e999\n", Cp_code::not_a_number, 1},
      {"1 2 3 4 5 6abc\n", Cp_code::not_a_number, 1},
      {"0 1\n1 2 3 4 5 6\n", Cp_code::mixed_forms, 2},
      {"1 2 3 4 5 6\n# c\n0 1\n", Cp_code::mixed_forms, 3},
  };
  for(const Case& c : cases) {
    const PCP::Cross_parameterization_error e = parse_error(c.text);
    EXPECT_EQ(e.code(), c.code) << c.text;
    EXPECT_EQ(e.line(), c.line) << c.text;
    EXPECT_EQ(e.file(), "f.txt");
    EXPECT_EQ(e.kind(), PCP::Failure_kind::bad_input);
    EXPECT_EQ(std::string(e.what()).rfind("f.txt:" + std::to_string(c.line) + ": ", 0), 0u)
        << e.what();
  }
  try {
    PCP::read_feature_file(pcp_test::test_data("features/no_such_file.txt"));
    ADD_FAILURE() << "no error";
  } catch(const PCP::Cross_parameterization_error& e) {
    EXPECT_EQ(e.code(), Cp_code::cannot_open_file);
    EXPECT_EQ(e.exit_status(), 2);
  }
}

TEST(FeatureFile, EveryCodeHasItsOwnMessage)
{
  std::set<std::string> seen;
  for(int c = static_cast<int>(Cp_code::cannot_open_file); c <= static_cast<int>(Cp_code::write_failed);
      ++c) {
    const std::string m = PCP::message(static_cast<Cp_code>(c));
    EXPECT_NE(m, "unknown cross-parameterization error");
    EXPECT_TRUE(seen.insert(m).second) << m;
  }
  EXPECT_EQ(PCP::kind(Cp_code::write_failed), PCP::Failure_kind::method_failed);
}

TEST(FeatureFile, LocatesIndexPairsAndRejectsOutOfRangeIndices)
{
  const Mesh cube = unit_cube();
  const PCP::Feature_file f = parse("0 7\n6 1\n");
  const auto pairs = PCP::locate_feature_pairs(f, cube, cube);
  ASSERT_EQ(pairs.size(), 2u);
  const auto vs = std::vector<Mesh::Vertex_index>(vertices(cube).begin(), vertices(cube).end());
  EXPECT_EQ(pairs[0].source_point, cube.point(vs[0]));
  EXPECT_EQ(pairs[0].target_point, cube.point(vs[7]));
  EXPECT_EQ(CGAL::Polygon_mesh_processing::construct_point(pairs[1].source, cube),
            cube.point(vs[6]));
  for(const char* text : {"0 0\n8 0\n", "0 0\n0 8\n"}) {
    try {
      PCP::locate_feature_pairs(parse(text), cube, cube);
      ADD_FAILURE() << "no error";
    } catch(const PCP::Cross_parameterization_error& e) {
      EXPECT_EQ(e.code(), Cp_code::index_out_of_range);
      EXPECT_EQ(e.line(), 2);
      EXPECT_EQ(std::string(e.what()).rfind("f.txt:2: ", 0), 0u) << e.what();
    }
  }
}

TEST(FeatureFile, SnapsPointsToTheNearestSurfacePointNotVertex)
{
  const Mesh cube = unit_cube();
  // the file has a BOM, CRLF line ends, blank and comment lines
  const auto pairs =
      PCP::read_feature_pairs(pcp_test::test_data("features/points_crlf.txt"), cube, cube);
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_EQ(pairs[0].line, 3);
  EXPECT_EQ(pairs[2].line, 6);
  auto near = [](const Point& p, double x, double y, double z) {
    return std::abs(p.x() - x) < 1e-12 && std::abs(p.y() - y) < 1e-12 &&
           std::abs(p.z() - z) < 1e-12;
  };
  EXPECT_TRUE(near(pairs[0].source_point, 0.5, 0.5, 1.0))
      << pairs[0].source_point; // centre of the top face
  EXPECT_TRUE(near(pairs[0].target_point, 0.25, 0.5, 0.0)) << pairs[0].target_point; // not a vertex
  EXPECT_TRUE(near(pairs[1].source_point, 1, 1, 1)); // a corner stays a corner
  EXPECT_TRUE(near(pairs[1].target_point, 0, 0, 0));
  EXPECT_TRUE(near(pairs[2].source_point, 0, 0.5, 0.5));
  EXPECT_TRUE(near(pairs[2].target_point, 1, 0.5, 0.5));
  // the location is a face and barycentric coordinates that rebuild the point
  const Point q = CGAL::Polygon_mesh_processing::construct_point(pairs[0].target, cube);
  EXPECT_TRUE(near(q, 0.25, 0.5, 0.0));
}

TEST(FeatureFile, TheCamelHorseFileNamesRealVertices)
{
  PCP_REQUIRE_MESH_DIR();
  const Mesh camel = read_mesh(pcp_test::shared_mesh("camel_closed_cgal.off"));
  const Mesh horse = read_mesh(pcp_test::shared_mesh("horse_closed_vhacd.off"));
  const auto pairs =
      PCP::read_feature_pairs(pcp_test::test_data("features/camel_horse_5.txt"), camel, horse);
  ASSERT_EQ(pairs.size(), 5u);
  // the hooves are at the bottom of each animal, the nose at its front
  const CGAL::Bbox_3 bc = CGAL::Polygon_mesh_processing::bbox(camel),
                     bh = CGAL::Polygon_mesh_processing::bbox(horse);
  for(std::size_t i = 1; i < 5; ++i) {
    EXPECT_LT(pairs[i].source_point.y(), bc.ymin() + 0.01 * (bc.ymax() - bc.ymin()));
    EXPECT_LT(pairs[i].target_point.y(), bh.ymin() + 0.02 * (bh.ymax() - bh.ymin()));
  }
  EXPECT_EQ(pairs[0].source_point.z(), bc.zmax()); // the camel faces +z
  EXPECT_EQ(pairs[0].target_point.z(), bh.zmin()); // the horse faces -z
}
