// Six-direction polycube labelings: file reading, the validity checker on the shipped labelings.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Polycube_labeling.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/IO/OBJ.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include "labeling_test_util.h"
#include "test_support.h"

#include <fstream>
#include <sstream>

namespace pcp = CGAL::Polycube_cross_param;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

namespace {

// Reads a shared mesh through a polygon soup, keeping the face order of the file (the labeling
// files follow it). CGAL's OBJ reader rejects polyline ('l') records, which
// encrusted_cube_nop.obj has: they are dropped here (the file itself is never modified).
Mesh read_mesh(const std::string& name)
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  Mesh m;
  const std::string path = pcp_test::shared_mesh(name);
  if(path.size() > 4 && path.substr(path.size() - 4) == ".obj") {
    std::ifstream in(path);
    std::stringstream filtered;
    std::string line;
    while(std::getline(in, line))
      if(line.rfind("l ", 0) != 0)
        filtered << line << '\n';
    EXPECT_TRUE(CGAL::IO::read_OBJ(filtered, points, polygons)) << name;
  } else {
    EXPECT_TRUE(CGAL::IO::read_polygon_soup(path, points, polygons)) << name;
  }
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons))
    CGAL::Polygon_mesh_processing::orient_polygon_soup(points, polygons);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, m);
  return m;
}

// A cube [0,1]^3 split into 2 triangles per side, labelled by its normals: the trivial polycube.
Mesh cube()
{
  Mesh m;
  CGAL::make_hexahedron(Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), Point(0, 1, 1), Point(0, 0, 1),
                        Point(1, 0, 1), Point(1, 1, 1), m);
  CGAL::Polygon_mesh_processing::triangulate_faces(m);
  return m;
}

using pcp_test::normal_labels;

bool has(const pcp::Labeling_check& c, pcp::Labeling_violation_code code) { return c.count[std::size_t(code)] > 0; }

} // namespace

TEST(LabelingFile, ReadsAndReportsLineNumbers)
{
  std::istringstream good("1\n3\n\n# comment\n5\r\n0");
  EXPECT_EQ(pcp::read_labeling(good), (std::vector<int>{1, 3, 5, 0}));
  std::istringstream bad("1\n2\nx\n");
  try {
    pcp::read_labeling(bad, "f.txt");
    FAIL() << "no exception";
  } catch(const pcp::Labeling_error& e) {
    EXPECT_EQ(e.code(), pcp::Labeling_error_code::not_an_integer);
    EXPECT_EQ(e.line(), 3u);
    EXPECT_NE(std::string(e.what()).find("f.txt:3"), std::string::npos) << e.what();
  }
  std::istringstream two("1 2\n");
  EXPECT_THROW(pcp::read_labeling(two), pcp::Labeling_error);
  std::istringstream range("0\n1\n6\n");
  try {
    pcp::read_labeling(range);
    FAIL() << "no exception";
  } catch(const pcp::Labeling_error& e) {
    EXPECT_EQ(e.code(), pcp::Labeling_error_code::label_out_of_range);
    EXPECT_EQ(e.line(), 3u);
  }
  try {
    pcp::read_labeling(pcp_test::test_data("does_not_exist.txt"));
    FAIL() << "no exception";
  } catch(const pcp::Labeling_error& e) {
    EXPECT_EQ(e.code(), pcp::Labeling_error_code::cannot_open);
  }
  for(int c = 1; c <= 5; ++c)
    EXPECT_NE(pcp::labeling_error_message(static_cast<pcp::Labeling_error_code>(c)), "unknown labeling error");
  for(int c = 1; c <= 5; ++c)
    EXPECT_NE(pcp::labeling_violation_name(static_cast<pcp::Labeling_violation_code>(c)), "unknown");
}

TEST(LabelingCheck, CubeAndItsBrokenVariants)
{
  const Mesh m = cube();
  std::vector<int> labels = normal_labels(m);
  const pcp::Labeling_check ok = pcp::check_polycube_labeling(m, labels);
  EXPECT_TRUE(ok.valid()) << ok.summary();
  EXPECT_EQ(ok.charts, 6u);
  EXPECT_EQ(ok.corners, 8u);

  // The top side labelled -Z: no opposite neighbour, but seen from -Z its boundary turns the
  // other way (-4 quarter turns).
  std::vector<int> flipped_top = labels;
  for(auto f : faces(m))
    if(labels[f.idx()] == 4)
      flipped_top[f.idx()] = 5;
  const pcp::Labeling_check top = pcp::check_polycube_labeling(m, flipped_top);
  EXPECT_FALSE(top.valid());
  EXPECT_TRUE(has(top, pcp::Labeling_violation_code::wrong_turning_number)) << top.summary();

  // The +X side labelled -Y touches the +Y side: opposite adjacency, impossible corners.
  std::vector<int> bad = labels;
  for(auto f : faces(m))
    if(labels[f.idx()] == 0)
      bad[f.idx()] = 3;
  const pcp::Labeling_check b = pcp::check_polycube_labeling(m, bad);
  EXPECT_TRUE(has(b, pcp::Labeling_violation_code::opposite_charts_adjacent)) << b.summary();
  EXPECT_TRUE(has(b, pcp::Labeling_violation_code::impossible_corner)) << b.summary();

  // Everything one label: a chart that is a sphere, not a disk.
  const pcp::Labeling_check one = pcp::check_polycube_labeling(m, std::vector<int>(labels.size(), 2));
  EXPECT_TRUE(has(one, pcp::Labeling_violation_code::chart_not_a_disk)) << one.summary();
  EXPECT_EQ(one.charts, 1u);

  EXPECT_THROW(pcp::check_polycube_labeling(m, std::vector<int>(3, 0)), pcp::Labeling_error);
  std::vector<int> out_of_range = labels;
  out_of_range[0] = 7;
  EXPECT_THROW(pcp::check_polycube_labeling(m, out_of_range), pcp::Labeling_error);
}

TEST(LabelingCheck, OpenAndNonTriangleMeshes)
{
  // A cube without its top: the border is reported (and the automatic labeling says so too).
  Mesh open = cube();
  std::vector<Mesh::Face_index> top;
  for(auto f : faces(open))
    if(CGAL::Polygon_mesh_processing::compute_face_normal(f, open).z() > 0.5)
      top.push_back(f);
  for(auto f : top)
    CGAL::Euler::remove_face(halfedge(f, open), open);
  open.collect_garbage();
  const pcp::Labeling_check c = pcp::check_polycube_labeling(open, normal_labels(open));
  EXPECT_TRUE(has(c, pcp::Labeling_violation_code::mesh_border)) << c.summary();
  EXPECT_FALSE(pcp::compute_polycube_labeling(open).check.valid());
  // Quads: an error, not a labeling.
  Mesh quads;
  CGAL::make_hexahedron(Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), Point(0, 1, 1), Point(0, 0, 1),
                        Point(1, 0, 1), Point(1, 1, 1), quads);
  try {
    pcp::check_polycube_labeling(quads, std::vector<int>(6, 0));
    FAIL() << "no exception";
  } catch(const pcp::Labeling_error& e) {
    EXPECT_EQ(e.code(), pcp::Labeling_error_code::not_a_triangle_mesh);
  }
  EXPECT_THROW(pcp::compute_polycube_labeling(quads), pcp::Labeling_error);
}

TEST(LabelingCheck, ShippedValidLabelingsAreValid)
{
  PCP_REQUIRE_MESH_DIR();
  for(const auto& pair : {std::make_pair("B0_surface_mambo.obj", "B0_polycube_labeling.txt"),
                          std::make_pair("bone003_polycube_layout.obj", "bone003_polycube_layout.flag")}) {
    const Mesh m = read_mesh(pair.first);
    ASSERT_GT(num_faces(m), 0u);
    const std::vector<int> labels = pcp::read_labeling(pcp_test::shared_mesh(pair.second), num_faces(m));
    const pcp::Labeling_check c = pcp::check_polycube_labeling(m, labels);
    std::cout << pair.second << ": " << c.summary() << "\n";
    for(std::size_t k = 0; k < c.violations.size() && k < 10; ++k)
      std::cout << "  " << c.violations[k].message << "\n";
    EXPECT_TRUE(c.valid()) << pair.second << ": " << c.summary();
    EXPECT_GE(c.charts, 6u);
    EXPECT_GE(c.corners, 8u);
  }
}

TEST(LabelingCheck, EncrustedCubeLabelingIsInvalid)
{
  PCP_REQUIRE_MESH_DIR();
  const Mesh m = read_mesh("encrusted_cube_nop.obj");
  const std::vector<int> labels = pcp::read_labeling(pcp_test::shared_mesh("encrusted_cube_nop_labeling.txt"), num_faces(m));
  const pcp::Labeling_check c = pcp::check_polycube_labeling(m, labels);
  std::cout << "encrusted_cube_nop_labeling.txt: " << c.summary() << "\n";
  for(std::size_t k = 0; k < c.violations.size() && k < 10; ++k)
    std::cout << "  " << c.violations[k].message << "\n";
  EXPECT_FALSE(c.valid());
  EXPECT_TRUE(has(c, pcp::Labeling_violation_code::impossible_corner));
  // Every violation names an example element.
  for(const pcp::Labeling_violation& v : c.violations) {
    EXPECT_TRUE(v.face != pcp::Labeling_violation::npos || v.vertex != pcp::Labeling_violation::npos);
    EXPECT_FALSE(v.message.empty());
  }
  // Wrong face count is an error naming the counts.
  EXPECT_THROW(pcp::read_labeling(pcp_test::shared_mesh("encrusted_cube_nop_labeling.txt"), num_faces(m) + 1),
               pcp::Labeling_error);
}

namespace {
Mesh read_any(const std::string& path)
{
  Mesh m;
  EXPECT_TRUE(CGAL::IO::read_polygon_mesh(path, m)) << path;
  return m;
}
} // namespace

TEST(LabelingAutomatic, CubeGetsItsSixSides)
{
  const Mesh m = cube();
  const pcp::Labeling_result r = pcp::compute_polycube_labeling(m);
  EXPECT_TRUE(r.check.valid()) << r.check.summary();
  EXPECT_EQ(r.charts, 6u);
  EXPECT_EQ(r.labels, normal_labels(m));
}

TEST(LabelingAutomatic, GeneratedShapesAndRealMeshesBecomeValid)
{
  std::vector<std::string> files;
  for(const char* g : {"blob.off", "torus.off", "genus2.off", "animal_a.off", "animal_b.off"})
    files.push_back(pcp_test::generated_mesh(g));
  if(pcp_test::has_mesh_dir())
    for(const char* s : {"torus_cinolib.obj", "spot.obj", "horse_closed_vhacd.off", "camel_closed_cgal.off",
                         "cow_libigl.off"})
      files.push_back(pcp_test::shared_mesh(s));
  for(const std::string& file : files) {
    if(!std::filesystem::exists(file)) {
      ADD_FAILURE() << file << " is missing";
      continue;
    }
    const Mesh m = read_any(file);
    const pcp::Labeling_result r = pcp::compute_polycube_labeling(m);
    std::cout << file << ": charts " << r.charts_by_normals << " -> " << r.charts_after_graph_cut << " -> "
              << r.charts << ", " << r.check.summary() << ", compactness " << r.compactness << "\n";
    EXPECT_TRUE(r.check.valid()) << file << ": " << r.check.summary();
    EXPECT_LT(r.charts_after_graph_cut, r.charts_by_normals + 1);
    // The result's check is the independent checker's verdict.
    const pcp::Labeling_check again = pcp::check_polycube_labeling(m, r.labels);
    EXPECT_EQ(again.valid(), r.check.valid());
    EXPECT_EQ(again.charts, r.charts);
  }
}

TEST(LabelingAutomatic, HardMeshesAreReportedHonestly)
{
  // bunny_libigl.off keeps one turning-number violation with the greedy repair (see the manual):
  // whatever the outcome, the reported check must be the independent checker's.
  std::vector<std::string> files;
  if(pcp_test::has_mesh_dir())
    files.push_back(pcp_test::shared_mesh("bunny_libigl.off"));
  for(const std::string& file : files) {
    if(!std::filesystem::exists(file))
      continue;
    const Mesh m = read_any(file);
    const pcp::Labeling_result r = pcp::compute_polycube_labeling(m);
    std::cout << file << ": " << r.check.summary() << "\n";
    const pcp::Labeling_check again = pcp::check_polycube_labeling(m, r.labels);
    EXPECT_EQ(again.violations.size(), r.check.violations.size());
    EXPECT_LT(r.check.violations.size(), 5u) << file;
  }
}

TEST(LabelingAutomatic, ScaleInvariance)
{
  const std::string file = pcp_test::generated_mesh("animal_a.off");
  if(!std::filesystem::exists(file))
    GTEST_SKIP() << file << " is missing";
  const Mesh m = read_any(file);
  const pcp::Labeling_result r = pcp::compute_polycube_labeling(m);
  for(double s : {1e-8, 1e8}) {
    Mesh t = m;
    for(auto v : vertices(t))
      t.point(v) = CGAL::ORIGIN + s * (t.point(v) - CGAL::ORIGIN);
    const pcp::Labeling_result rs = pcp::compute_polycube_labeling(t);
    EXPECT_EQ(rs.labels, r.labels) << s;
    EXPECT_EQ(rs.check.valid(), r.check.valid()) << s;
  }
}
