// Repairs behind explicit options (each listed in the report, never touching the file), the
// throwing entry point, the genus comparison, the JSON report.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "input/input_test_util.h"

#include "test_support.h"

#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

using namespace pcp_test;
using D = pcp::Mesh_defect;

namespace {

struct Repair_case
{
  const char* file;
  pcp::Mesh_input_options options;
  Defects before; // without the repair
  Defects after;  // with it
  const char* repair_text; // a substring of the repair line
  std::size_t vertices_after, faces_after;
};

pcp::Mesh_input_options with(bool pcp::Mesh_input_options::*member)
{
  pcp::Mesh_input_options o;
  o.*member = true;
  return o;
}

} // namespace

TEST(InputRepairs, EachRepairFixesItsDefectAndIsListed)
{
  using O = pcp::Mesh_input_options;
  pcp::Mesh_input_options largest_and_isolated;
  largest_and_isolated.keep_largest_component = largest_and_isolated.drop_isolated_vertices = true;
  const std::vector<Repair_case> cases = {
    {"input/cube_quads.obj", with(&O::triangulate), {D::not_triangles}, {}, "6 polygons split into 12 triangles", 8, 12},
    {"input/l_prism_polygons.obj", with(&O::triangulate), {D::not_triangles}, {}, "8 polygons split into 20 triangles", 12, 20},
    {"input/tetra_duplicate_face.off", with(&O::drop_duplicate_faces), {D::duplicate_faces, D::non_manifold_edges}, {},
     "1 face removed", 4, 4},
    {"input/tetra_flipped_face.off", with(&O::orient), {D::inconsistent_orientation}, {}, "1 face reversed", 4, 4},
    {"input/tetra_inward.off", with(&O::orient), {}, {}, "4 faces reversed", 4, 4},
    {"input/tetra_isolated_vertex.off", with(&O::drop_isolated_vertices), {D::isolated_vertices}, {}, "1 vertex removed", 4, 4},
    {"input/tetra_split_apex.off", with(&O::weld_duplicate_vertices), {D::border_cycles, D::duplicate_points, D::self_intersections},
     {}, "1 vertex merged", 4, 4},
    {"input/two_tetras.off", with(&O::keep_largest_component), {D::several_components, D::isolated_vertices},
     {D::isolated_vertices}, "2 components removed (8 faces, 8 vertices)", 5, 4},
    {"input/two_tetras.off", largest_and_isolated, {D::several_components, D::isolated_vertices}, {},
     "1 vertex removed", 4, 4}};
  for(const Repair_case& c : cases) {
    SCOPED_TRACE(c.file);
    const std::string path = test_data(c.file);
    const std::string bytes = file_bytes(path);
    Input_mesh m;
    const pcp::Mesh_check_report plain = pcp::read_and_check_mesh(path, m);
    EXPECT_EQ(plain.codes(), c.before) << defect_names(plain.codes());
    EXPECT_TRUE(plain.repairs.empty());
    const pcp::Mesh_check_report rep = pcp::read_and_check_mesh(path, m, c.options);
    EXPECT_EQ(rep.codes(), c.after) << defect_names(rep.codes()) << "\n" << rep.text();
    std::string all;
    for(const std::string& r : rep.repairs) all += r + "\n";
    EXPECT_NE(all.find(c.repair_text), std::string::npos) << all;
    EXPECT_NE(rep.text().find(c.repair_text), std::string::npos);
    EXPECT_EQ(rep.vertices, c.vertices_after);
    EXPECT_EQ(rep.faces, c.faces_after);
    if(c.after.empty()) {
      ASSERT_TRUE(rep.is_usable_closed_manifold()) << rep.text();
      EXPECT_EQ(num_vertices(m), c.vertices_after);
      EXPECT_EQ(num_faces(m), c.faces_after);
      EXPECT_TRUE(CGAL::Polygon_mesh_processing::is_outward_oriented(m));
      EXPECT_GT(CGAL::Polygon_mesh_processing::volume(m), 0.0);
    }
    EXPECT_EQ(file_bytes(path), bytes) << "a repair must never touch the file";
  }
}

TEST(InputRepairs, OrientIsNotAppliedToANonOrientableSurface)
{
  PCP_REQUIRE_MESH_DIR();
  pcp::Mesh_input_options o;
  o.orient = o.triangulate = true;
  Input_mesh m;
  const pcp::Mesh_check_report rep = pcp::read_and_check_mesh(shared_mesh("moebius_gc.obj"), m, o);
  EXPECT_EQ(rep.codes(), (Defects{D::non_orientable, D::border_cycles})) << rep.text();
  bool noted = false;
  for(const std::string& n : rep.notes) noted = noted || n.find("not orientable") != std::string::npos;
  EXPECT_TRUE(noted);
  EXPECT_EQ(rep.faces, 448u);
}

TEST(InputRepairs, OrientRepairsTheShuffledCube)
{
  PCP_REQUIRE_MESH_DIR();
  Input_mesh m;
  const pcp::Mesh_check_report rep =
    pcp::read_and_check_mesh(shared_mesh("cube_shuffled_cgal.off"), m, with(&pcp::Mesh_input_options::orient));
  EXPECT_TRUE(rep.is_usable_closed_manifold()) << rep.text();
  EXPECT_TRUE(CGAL::Polygon_mesh_processing::is_outward_oriented(m));
  EXPECT_EQ(*rep.genus, 0);
}

TEST(InputRepairs, AllRepairsOnTheNastyMeshes)
{
  PCP_REQUIRE_MESH_DIR();
  pcp::Mesh_input_options all;
  all.weld_duplicate_vertices = all.drop_isolated_vertices = all.drop_duplicate_faces = all.triangulate = all.orient =
    all.keep_largest_component = true;
  Input_mesh m;
  pcp::Mesh_check_report rep = pcp::read_and_check_mesh(shared_mesh("stanford_bunny_raw_scan.obj"), m, all);
  EXPECT_EQ(rep.codes(), (Defects{D::border_cycles})) << rep.text();
  EXPECT_EQ(rep.vertices, 35947u - 1113u);
  rep = pcp::read_and_check_mesh(shared_mesh("cow_libigl.off"), m, all);
  EXPECT_FALSE(rep.has(D::duplicate_points));
  rep = pcp::read_and_check_mesh(shared_mesh("degenerated_sd_cgal.off"), m, all);
  EXPECT_FALSE(rep.has(D::several_components)) << rep.text();
  EXPECT_FALSE(rep.has(D::duplicate_points)) << rep.text();
  rep = pcp::read_and_check_mesh(shared_mesh("truck_libigl.obj"), m, all);
  EXPECT_FALSE(rep.has(D::several_components)) << rep.text();
  EXPECT_EQ(rep.repairs.size(), 6u);
}

TEST(InputRepairs, OnlyWeldingRunsOnAFileWithInvalidFaces)
{
  pcp::Mesh_input_options o;
  o.weld_duplicate_vertices = o.orient = o.drop_isolated_vertices = true;
  Input_mesh m;
  const pcp::Mesh_check_report rep = pcp::read_and_check_mesh(test_data("broken/index_out_of_range.off"), m, o);
  EXPECT_TRUE(rep.has(D::index_out_of_range));
  ASSERT_EQ(rep.repairs.size(), 1u);
  EXPECT_NE(rep.repairs[0].find("weld"), std::string::npos);
  bool noted = false;
  for(const std::string& n : rep.notes) noted = noted || n.find("not applied") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(InputEntryPoint, ThrowingVariantCarriesThePrimaryDefect)
{
  Input_mesh m;
  try {
    pcp::read_closed_manifold_mesh(test_data("broken/one_triangle.off"), m);
    ADD_FAILURE() << "no exception";
  } catch(const pcp::Mesh_input_error& e) {
    EXPECT_EQ(e.code(), D::border_cycles);
    EXPECT_EQ(e.kind(), pcp::Failure_kind::bad_input);
    EXPECT_EQ(e.exit_status(), 2);
    EXPECT_NE(std::string(e.what()).find("one_triangle.off"), std::string::npos) << e.what();
  }
  try {
    pcp::read_closed_manifold_mesh(test_data("input/tetra_duplicate_face.off"), m);
    ADD_FAILURE() << "no exception";
  } catch(const pcp::Mesh_input_error& e) {
    EXPECT_EQ(e.code(), D::duplicate_faces); // it precedes the non-manifold edges it causes
    EXPECT_NE(std::string(e.what()).find("1 other defect"), std::string::npos) << e.what();
  }
  try {
    pcp::read_closed_manifold_mesh(test_data("broken/does_not_exist.obj"), m);
    ADD_FAILURE() << "no exception";
  } catch(const pcp::Error& e) {
    EXPECT_EQ(e.exit_status(), 2);
  }
  const pcp::Mesh_check_report rep = pcp::read_closed_manifold_mesh(test_data("input/tetra.off"), m);
  EXPECT_EQ(num_faces(m), 4u);
  EXPECT_TRUE(rep.defects.empty());
}

TEST(InputEntryPoint, SelfIntersectionsAloneAreNotFatal)
{
  PCP_REQUIRE_MESH_DIR();
  Input_mesh m;
  const pcp::Mesh_check_report rep = pcp::read_closed_manifold_mesh(shared_mesh("camel_closed_cgal.off"), m);
  EXPECT_TRUE(rep.has(D::self_intersections));
  EXPECT_EQ(num_faces(m), 19536u);
}

TEST(InputEntryPoint, GenusComparison)
{
  Input_mesh a, b;
  const pcp::Mesh_check_report ra = pcp::read_and_check_mesh(test_data("input/tetra.off"), a);
  const pcp::Mesh_check_report rb = pcp::read_and_check_mesh(test_data("input/cube_quads.obj"), b);
  EXPECT_NO_THROW(pcp::check_same_genus(ra, rb));
  pcp::Mesh_check_report torus = ra;
  torus.genus = 1;
  torus.file = "torus.off";
  try {
    pcp::check_same_genus(ra, torus);
    ADD_FAILURE() << "no exception";
  } catch(const pcp::Mesh_input_error& e) {
    EXPECT_EQ(e.code(), D::genus_mismatch);
    EXPECT_NE(std::string(e.what()).find("(0 and 1)"), std::string::npos) << e.what();
  }
}

TEST(InputReport, JsonIsValidAndComplete)
{
  Input_mesh m;
  const pcp::Mesh_check_report rep = pcp::read_and_check_mesh(test_data("input/two_tetras.off"), m);
  const nlohmann::json j = nlohmann::json::parse(rep.json());
  EXPECT_EQ(j.at("faces").get<std::size_t>(), 12u);
  EXPECT_EQ(j.at("components").get<std::size_t>(), 3u);
  EXPECT_EQ(j.at("genus").get<int>(), 0);
  EXPECT_EQ(j.at("usable").get<bool>(), false);
  EXPECT_EQ(j.at("exit_status").get<int>(), 2);
  EXPECT_EQ(j.at("primary_defect").get<std::string>(), "several_components");
  ASSERT_EQ(j.at("defects").size(), 2u);
  EXPECT_EQ(j.at("defects")[1].at("name").get<std::string>(), "isolated_vertices");
  EXPECT_EQ(j.at("defects")[1].at("count").get<std::size_t>(), 1u);
  EXPECT_EQ(j.at("defects")[1].at("example").get<std::string>(), "vertex 12");

  // Control characters and quotes in names are escaped.
  pcp::Mesh_check_report odd;
  odd.file = "a \"b\"\t\x01.off";
  odd.defects = {{D::malformed_file, 0, "line 1: 'x\\y'"}};
  const nlohmann::json k = nlohmann::json::parse(odd.json());
  EXPECT_EQ(k.at("file").get<std::string>(), odd.file);
  EXPECT_EQ(k.at("genus"), nullptr);
  EXPECT_EQ(k.at("defects")[0].at("example").get<std::string>(), "line 1: 'x\\y'");
}
