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

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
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

// The surface of a set of unit voxels, two triangles per boundary squarelet, oriented outward.
Mesh voxel_surface(const std::vector<std::array<int, 3>>& voxels)
{
  std::set<std::array<int, 3>> in(voxels.begin(), voxels.end());
  std::map<std::array<int, 3>, Mesh::Vertex_index> vertex;
  Mesh m;
  auto at = [&](const std::array<int, 3>& p) {
    auto it = vertex.find(p);
    if(it == vertex.end())
      it = vertex.emplace(p, m.add_vertex(Point(p[0], p[1], p[2]))).first;
    return it->second;
  };
  for(const auto& v : voxels)
    for(int a = 0; a < 3; ++a)
      for(int s : {1, -1}) {
        std::array<int, 3> n = v;
        n[std::size_t(a)] += s;
        if(in.count(n))
          continue;
        // Corners counterclockwise seen from outside: e_u x e_v = e_a for u = a+1, v = a+2.
        const std::size_t u = std::size_t((a + 1) % 3), w = std::size_t((a + 2) % 3);
        std::array<int, 3> p0 = v;
        p0[std::size_t(a)] += s > 0 ? 1 : 0;
        std::array<int, 3> p1 = p0, p2 = p0, p3 = p0;
        p1[u] += 1;
        p2[u] += 1;
        p2[w] += 1;
        p3[w] += 1;
        std::array<Mesh::Vertex_index, 4> q{{at(p0), at(p1), at(p2), at(p3)}};
        if(s < 0)
          std::swap(q[1], q[3]);
        m.add_face(q[0], q[1], q[2]);
        m.add_face(q[0], q[2], q[3]);
      }
  return m;
}

// A ring of 12 voxels in [0,5]x[0,3]x[0,1] around the hole [1,4]x[1,2] (genus 1), 96 triangles.
Mesh voxel_ring()
{
  std::vector<std::array<int, 3>> voxels;
  for(int i = 0; i < 5; ++i)
    for(int j = 0; j < 3; ++j)
      if(j != 1 || i == 0 || i == 4)
        voxels.push_back({{i, j, 0}});
  return voxel_surface(voxels);
}

// Relabels the faces whose centroid lies in the top (z = 1) or bottom (z = 0) squarelet of the
// voxel column (i, j).
void relabel_squarelet(const Mesh& m, std::vector<int>& labels, int i, int j, bool top, int label)
{
  for(auto f : faces(m)) {
    double c[3] = {0, 0, 0};
    for(auto v : vertices_around_face(halfedge(f, m), m))
      for(int k = 0; k < 3; ++k)
        c[k] += CGAL::to_double(m.point(v)[k]) / 3;
    if(c[0] > i && c[0] < i + 1 && c[1] > j && c[1] < j + 1 && std::abs(c[2] - (top ? 1.0 : 0.0)) < 1e-9)
      labels[f.idx()] = label;
  }
}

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
  for(int c = 1; c <= 6; ++c)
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

TEST(LabelingCheck, CubeEdgesHaveDirections)
{
  const Mesh m = cube();
  const pcp::Labeling_check c = pcp::check_polycube_labeling(m, normal_labels(m));
  ASSERT_TRUE(c.valid()) << c.summary();
  EXPECT_EQ(c.edges.size(), 12u);
  for(const pcp::Labeling_edge& e : c.edges) {
    EXPECT_LT(e.chart_a, e.chart_b);
    EXPECT_FALSE(e.free);
    // The direction is the displacement of the end corners along the edge's axis.
    const double d = CGAL::to_double(m.point(Mesh::Vertex_index(Mesh::size_type(e.last_vertex)))[e.axis] -
                                     m.point(Mesh::Vertex_index(Mesh::size_type(e.first_vertex)))[e.axis]);
    EXPECT_EQ(e.direction, d > 0 ? 1 : -1);
    EXPECT_NE(pcp::label_axis(c.chart_labels[e.chart_a]), e.axis);
    EXPECT_NE(pcp::label_axis(c.chart_labels[e.chart_b]), e.axis);
  }
}

TEST(LabelingCheck, DegenerateEdgeOfARingCutOnce)
{
  // The ring labelled by its normals: the top and bottom charts are annuli.
  const Mesh m = voxel_ring();
  ASSERT_EQ(num_faces(m), 96u);
  ASSERT_EQ(long(num_vertices(m)) - long(num_edges(m)) + long(num_faces(m)), 0);
  const std::vector<int> normals = normal_labels(m);
  const pcp::Labeling_check annuli = pcp::check_polycube_labeling(m, normals);
  EXPECT_EQ(annuli.count[std::size_t(pcp::Labeling_violation_code::chart_not_a_disk)], 2u) << annuli.summary();

  // One +X strip across the top and one across the bottom of the front side: every chart is a
  // disk with a possible boundary, and the checks before degenerate_edge pass, but the strips'
  // ends (the edges between a strip and the front or the hole's wall, along Z) start and end on
  // the one top (bottom) chart: a step of height zero, which no polycube has.
  std::vector<int> once = normals;
  relabel_squarelet(m, once, 2, 0, true, 0);
  relabel_squarelet(m, once, 2, 0, false, 0);
  const pcp::Labeling_check c = pcp::check_polycube_labeling(m, once);
  std::cout << "ring cut once: " << c.summary() << "\n";
  for(const pcp::Labeling_violation& v : c.violations)
    std::cout << "  " << v.message << "\n";
  EXPECT_FALSE(c.valid());
  for(auto code : {pcp::Labeling_violation_code::chart_not_a_disk, pcp::Labeling_violation_code::opposite_charts_adjacent,
                   pcp::Labeling_violation_code::impossible_corner, pcp::Labeling_violation_code::wrong_turning_number,
                   pcp::Labeling_violation_code::mesh_border})
    EXPECT_FALSE(has(c, code)) << pcp::labeling_violation_name(code);
  EXPECT_EQ(c.count[std::size_t(pcp::Labeling_violation_code::degenerate_edge)], 4u) << c.summary();
  for(const pcp::Labeling_violation& v : c.violations) {
    EXPECT_EQ(v.code, pcp::Labeling_violation_code::degenerate_edge);
    EXPECT_NE(v.vertex, pcp::Labeling_violation::npos);
    EXPECT_NE(v.message.find("has no length"), std::string::npos) << v.message;
  }
  EXPECT_EQ(pcp::labeling_violation_name(pcp::Labeling_violation_code::degenerate_edge), "degenerate_edge");

  // A second strip of each, on the back side, with the same direction: two top and two bottom
  // charts on different planes (the left half of the ring taller than the right): valid.
  std::vector<int> twice = once;
  relabel_squarelet(m, twice, 2, 2, true, 0);
  relabel_squarelet(m, twice, 2, 2, false, 0);
  const pcp::Labeling_check ok = pcp::check_polycube_labeling(m, twice);
  EXPECT_TRUE(ok.valid()) << ok.summary();
  EXPECT_EQ(ok.charts, 16u);
  std::size_t free_edges = 0;
  for(const pcp::Labeling_edge& e : ok.edges)
    free_edges += e.free;
  EXPECT_EQ(free_edges, 8u); // the strips' ends: the mesh gives them no height

  // The back strips facing -X instead: the front steps say the left half is taller, the back
  // steps the right half: the plane order has a cycle, so some edge has no length (a violation of
  // its own kind since the seventh session; it was reported as a degenerate edge before).
  std::vector<int> crossed = once;
  relabel_squarelet(m, crossed, 2, 2, true, 1);
  relabel_squarelet(m, crossed, 2, 2, false, 1);
  const pcp::Labeling_check cy = pcp::check_polycube_labeling(m, crossed);
  std::cout << "ring with crossed steps: " << cy.summary() << "\n";
  for(const pcp::Labeling_violation& v : cy.violations)
    std::cout << "  " << v.message << "\n";
  EXPECT_FALSE(cy.valid());
  EXPECT_EQ(cy.count[std::size_t(pcp::Labeling_violation_code::plane_order_cycle)], 1u) << cy.summary();
  EXPECT_EQ(pcp::labeling_violation_name(pcp::Labeling_violation_code::plane_order_cycle), "plane_order_cycle");
  for(const pcp::Labeling_violation& v : cy.violations)
    if(v.code == pcp::Labeling_violation_code::plane_order_cycle) {
      EXPECT_NE(v.message.find("order their planes in a cycle"), std::string::npos) << v.message;
      EXPECT_NE(v.vertex, pcp::Labeling_violation::npos);
    }
  // No edge of these labelings is decided by the mesh against its displacement.
  for(const pcp::Labeling_check* c : {&ok, &cy})
    for(const pcp::Labeling_edge& e : c->edges)
      EXPECT_FALSE(e.reversed);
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
  for(const char* g : {"blob.off", "torus.off", "animal_a.off", "animal_b.off"})
    files.push_back(pcp_test::generated_mesh(g));
  if(pcp_test::has_mesh_dir())
    for(const char* s : {"torus_cinolib.obj", "donut_jsb.obj", "kitten_euclid.off", "spot.obj", "horse_closed_vhacd.off",
                         "camel_closed_cgal.off", "cow_libigl.off", "bunny_libigl.off"})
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
    EXPECT_EQ(r.check.count[std::size_t(pcp::Labeling_violation_code::degenerate_edge)], 0u) << file;
    EXPECT_LT(r.charts_after_graph_cut, r.charts_by_normals + 1);
    // The result's check is the independent checker's verdict.
    const pcp::Labeling_check again = pcp::check_polycube_labeling(m, r.labels);
    EXPECT_EQ(again.valid(), r.check.valid());
    EXPECT_EQ(again.charts, r.charts);
  }
}

// The generated genus2.off: the rings around its handles are cut by ridges (the attempts with
// Labeling_options::ridge_cuts, after the plain ones stayed invalid with degenerate edges at the
// steps). The labeling is a function of the mesh and the options only (the budget counts trials,
// not seconds): genus2.off twice gives the same labels and trial count, and a small trial
// budget is honoured and repeatable too.
TEST(LabelingAutomatic, RingsCutByRidgesAndTrialBudgetIsDeterministic)
{
  const std::string genus2 = pcp_test::generated_mesh("genus2.off");
  ASSERT_TRUE(std::filesystem::exists(genus2)) << genus2;
  const Mesh m = read_any(genus2);
  const pcp::Labeling_result a = pcp::compute_polycube_labeling(m);
  const pcp::Labeling_result b = pcp::compute_polycube_labeling(m);
  std::cout << "genus2.off: " << a.check.summary() << ", " << a.attempts << " attempts, " << a.total_trials
            << " trials, ridge cuts " << a.ridge_cuts << "\n";
  EXPECT_TRUE(a.check.valid()) << a.check.summary();
  EXPECT_TRUE(a.ridge_cuts);
  EXPECT_EQ(a.check.count[std::size_t(pcp::Labeling_violation_code::degenerate_edge)], 0u);
  EXPECT_FALSE(a.budget_spent);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.total_trials, b.total_trials);
  // (Without ridge cuts genus2.off stays invalid: 4 degenerate_edge, 1 wrong_turning_number, the
  // first 8 of these attempts.)
  // A budget of 100 trials: the repair stops before its next round (at most one round of 200
  // trials and a look-ahead of 4 x 60 more), no further attempt starts, and the result repeats.
  pcp::Labeling_options small;
  small.max_trials = 100;
  small.last_pass = false;
  const pcp::Labeling_result c = pcp::compute_polycube_labeling(m, small);
  const pcp::Labeling_result d = pcp::compute_polycube_labeling(m, small);
  const std::size_t round = small.max_trials_per_round + small.lookahead_width * small.lookahead_trials;
  EXPECT_TRUE(c.budget_spent);
  EXPECT_GE(c.total_trials, 100u);
  EXPECT_LE(c.total_trials, 100u + round);
  EXPECT_EQ(c.attempts, 1u);
  EXPECT_EQ(c.labels, d.labels);
  EXPECT_EQ(c.total_trials, d.total_trials);
  // With the last pass (its own budget of max_trials / 4 = 25 trials): one more attempt, which
  // continues the repair of the best labeling for one round (its budget is checked before each
  // round), and the result repeats.
  small.last_pass = true;
  const pcp::Labeling_result e = pcp::compute_polycube_labeling(m, small);
  const pcp::Labeling_result f = pcp::compute_polycube_labeling(m, small);
  EXPECT_TRUE(e.budget_spent);
  EXPECT_EQ(e.attempts, 2u);
  EXPECT_GT(e.total_trials, c.total_trials);
  EXPECT_LE(e.total_trials, c.total_trials + 25u + round);
  EXPECT_EQ(e.labels, f.labels);
  EXPECT_EQ(e.total_trials, f.total_trials);
}

TEST(LabelingAutomatic, HardMeshesAreReportedHonestly)
{
  // joint_genus2_cgal.off keeps a chart pinched at a vertex; eight_cgal.off kept 2 degenerate edges
  // until rings could be cut by ridges (measured 22:37 UTC: valid, 23 charts, map certified):
  // whatever the outcome, the reported check must be the independent checker's. (bunny_libigl.off,
  // here until its three-face chart turning the wrong way round could be flipped, and the
  // generated genus2.off, until rings could be cut by ridges, are now valid.)
  std::vector<std::string> files;
  if(pcp_test::has_mesh_dir())
    for(const char* s : {"eight_cgal.off", "joint_genus2_cgal.off"})
      files.push_back(pcp_test::shared_mesh(s));
  for(const std::string& file : files) {
    if(!std::filesystem::exists(file))
      continue;
    const Mesh m = read_any(file);
    const pcp::Labeling_result r = pcp::compute_polycube_labeling(m);
    std::cout << file << ": " << r.check.summary() << "\n";
    const pcp::Labeling_check again = pcp::check_polycube_labeling(m, r.labels);
    EXPECT_EQ(again.violations.size(), r.check.violations.size());
    // Measured: bunny 1 wrong_turning_number, genus2 6 degenerate_edge (13:55 UTC, 2026-12-13);
    // genus2 4 degenerate_edge and 1 wrong_turning_number with the updated analysis (16:00 UTC);
    // eight_cgal 2 degenerate_edge, joint_genus2 1 chart_not_a_disk (19:20 UTC).
    EXPECT_LT(r.check.violations.size(), 8u) << file;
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

namespace {
// The chart structure as comparable values (everything the checks and the repair read), up to
// the order of the faces inside a chart and the start of its loops (the local update keeps the
// old order and appends; the full analysis floods from the smallest face); lengths and areas to
// 9 digits (sums in another order).
std::vector<std::string> structure_text(const pcp::internal::labeling::Chart_structure& s)
{
  std::vector<std::string> out;
  std::ostringstream cf;
  for(std::size_t c : s.chart_of_face)
    cf << c << ' ';
  out.push_back(cf.str());
  for(const auto& c : s.charts) {
    std::ostringstream o;
    o.precision(9);
    std::vector<std::size_t> faces = c.faces;
    std::sort(faces.begin(), faces.end());
    o << "chart " << c.label << " e" << c.euler << " a" << c.area << " first " << c.faces.front() << " f";
    for(std::size_t f : faces)
      o << ' ' << f;
    std::vector<std::size_t> halfedges, sizes;
    for(const auto& loop : c.loops) {
      sizes.push_back(loop.size());
      for(const auto& h : loop)
        halfedges.push_back(3 * h.f + std::size_t(h.i));
    }
    std::sort(halfedges.begin(), halfedges.end());
    std::sort(sizes.begin(), sizes.end());
    o << " loops";
    for(std::size_t n : sizes)
      o << ' ' << n;
    o << " halfedges";
    for(std::size_t h : halfedges)
      o << ' ' << h;
    // Arcs as a cyclic sequence, from the one with the smallest first vertex.
    std::size_t start = 0;
    for(std::size_t k = 0; k < c.arcs.size(); ++k)
      if(c.arcs[k].first_vertex < c.arcs[start].first_vertex)
        start = k;
    for(std::size_t k = 0; k < c.arcs.size(); ++k) {
      const auto& a = c.arcs[(start + k) % c.arcs.size()];
      o << " arc " << a.neighbor_chart << ' ' << a.halfedges << ' ' << a.length;
      if(c.arcs.size() > 1)
        o << ' ' << a.first_vertex << ' ' << a.last_vertex << ' ' << a.displacement;
    }
    o << " nb";
    for(std::size_t n : c.neighbors)
      o << ' ' << n;
    out.push_back(o.str());
  }
  for(const auto& cv : s.corners) {
    std::ostringstream o;
    o << "corner " << cv.vertex << ' ' << cv.opposite_contact << ' ' << cv.edges_per_axis[0] << cv.edges_per_axis[1]
      << cv.edges_per_axis[2];
    for(std::size_t k = 0; k < cv.sector_labels.size(); ++k)
      o << ' ' << cv.sector_labels[k] << '/' << cv.sector_charts[k];
    out.push_back(o.str());
  }
  std::ostringstream op;
  for(const auto& e : s.opposite_edges)
    op << e.first << ':' << e.second << ' ';
  out.push_back(op.str());
  return out;
}
} // namespace

// The repair analyses only the charts an edit touches (update_charts: big charts the edit trims
// or extends locally, the others flooded again); the result must be the full analysis's,
// numbering included, after any chain of edits: random face regions and whole charts relabelled,
// on a genus-2 mesh, each step compared with a fresh analysis.
TEST(LabelingIncremental, UpdateEqualsFullAnalysis)
{
  namespace il = pcp::internal::labeling;
  const std::string file = pcp_test::generated_mesh("genus2.off");
  if(!std::filesystem::exists(file))
    GTEST_SKIP() << file << " is missing";
  const Mesh m = read_any(file);
  const il::Face_graph g = il::make_face_graph(m, CGAL::parameters::default_values());
  std::vector<int> labels = il::normal_labeling(g);
  il::graph_cut(g, labels, 1.0, 0.2);
  il::Chart_structure s = il::analyse_charts(g, labels);
  unsigned seed = 12345;
  auto rnd = [&](std::size_t n) {
    seed = seed * 1103515245u + 12345u;
    return std::size_t((seed >> 8) % n);
  };
  std::size_t changed_counts = 0, big_touched = 0;
  for(int step = 0; step < 300; ++step) {
    std::vector<std::size_t> region;
    int label = int(rnd(6));
    if(step % 5 == 4) {
      // A whole chart takes a neighbour's label (merges charts).
      const auto& c = s.charts[rnd(s.charts.size())];
      region = c.faces;
      if(!c.neighbors.empty())
        label = s.charts[*c.neighbors.begin()].label;
    } else {
      // A breadth-first region of up to 30 faces (may split a chart or cut a ring; inside a big
      // chart, the local update).
      region.push_back(rnd(g.num_faces()));
      std::set<std::size_t> in(region.begin(), region.end());
      const std::size_t size = 1 + rnd(30);
      for(std::size_t k = 0; k < region.size() && region.size() < size; ++k)
        for(int i = 0; i < 3; ++i) {
          const std::size_t n = g.neighbor[region[k]][std::size_t(i)];
          if(n != il::no_index && in.insert(n).second)
            region.push_back(n);
        }
    }
    // Steps where a touched chart is big enough for the local update.
    for(std::size_t f : region)
      if(s.charts[s.chart_of_face[f]].faces.size() > 8 * region.size() + 256) {
        ++big_touched;
        break;
      }
    for(std::size_t f : region)
      labels[f] = label;
    const std::size_t charts_before = s.charts.size();
    s = il::update_charts(g, s, labels, region);
    const il::Chart_structure full = il::analyse_charts(g, labels);
    changed_counts += (full.charts.size() != charts_before);
    ASSERT_EQ(structure_text(s), structure_text(full)) << "step " << step;
  }
  // The edits did change the chart structure (merges and splits), not only labels inside charts.
  EXPECT_GT(changed_counts, 20u);
  EXPECT_GT(big_touched, 50u);
}
