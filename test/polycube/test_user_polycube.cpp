// Mapping a mesh onto a user polycube (issue 5 items 1 and 5, issue 6 item 3): meshes made from a
// polycube's own surface map back onto it (certified, on the file's plane coordinates); a blob
// onto a box; the shipped hand-made polycube of the generated animal; robustness (wrong genus,
// non-manifold polycube, a plane with a hole, a mesh rotated 45 degrees, zero-area and sliver
// faces): a clear error or a certified map, never an invalid map reported as valid.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Polycube_io.h>
#include <CGAL/Polycube_cross_param/User_polycube_map.h>
#include <CGAL/polycube_cross_parameterize.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include "test_support.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

namespace pcp = CGAL::Polycube_cross_param;
using Mesh = pcp::Polycube_map::Mesh;
using Point = pcp::Polycube_map::Point_3;

namespace {

// The surface of a polycube cut into about `triangles` triangles (the transfer's own
// triangulation), as a mesh to map.
Mesh polycube_mesh(const pcp::Polycube& p, std::size_t triangles)
{
  const pcp::Polycube_surface<> s(p);
  return pcp::internal::user_polycube::triangulate(s, triangles).mesh;
}

pcp::Polycube l_shape(const pcp::Polycube::Grid_lines& lines)
{
  return pcp::Polycube(lines, {{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}});
}

Mesh read_mesh(const std::string& path)
{
  Mesh m;
  EXPECT_TRUE(CGAL::IO::read_polygon_mesh(path, m)) << path;
  return m;
}

// Whatever is claimed is true: when the map is said to land on the user's polycube, it is
// certified, no face is flipped (independent exact count of the distortion metrics), every
// image vertex lies on a plane of the placed polycube, and the covering degree is 1.
void expect_consistent(const pcp::User_polycube_map& r, const std::string& name)
{
  ASSERT_TRUE(r.map.has_value()) << name;
  if(!r.on_user_polycube) {
    std::cout << name << ": not on the user's coordinates (" << r.on_polycube.problem << r.certificate.message << ")\n";
    return;
  }
  EXPECT_TRUE(r.certificate.bijective) << name << ": " << r.certificate.message;
  EXPECT_EQ(r.certificate.flipped, 0u) << name;
  EXPECT_NEAR(r.certificate.degree, 1.0, 1e-6) << name;
  EXPECT_EQ(r.distortion.flipped, 0u) << name;
  EXPECT_LT(r.plane_area_error, 1e-9) << name;
  const pcp::Polycube_map_image& im = r.on_polycube.image;
  for(std::size_t t = 0; t < im.triangles.size(); ++t) {
    const pcp::Polycube_chart_plane& c = im.charts[im.triangle_chart[t]];
    EXPECT_EQ(c.coordinate, r.labeling.planes[r.chart_plane[im.triangle_chart[t]]].coordinate) << name;
  }
  // Every image vertex of the refined mesh is on the surface of the placed polycube.
  const pcp::Polycube_surface<> s(r.labeling.placed_polycube);
  ASSERT_EQ(r.on_polycube.vertex_points.size(), num_vertices(r.map->refined_mesh())) << name;
  std::size_t off = 0;
  for(const auto& p : r.on_polycube.vertex_points) {
    try {
      (void)s.locate(Point(p[0], p[1], p[2]));
    } catch(const pcp::Polycube_error&) {
      ++off;
    }
  }
  EXPECT_EQ(off, 0u) << name << ": image vertices off the placed polycube";
  std::cout << name << ": " << r.labeling.planes.size() << " planes, certified on the user's polycube ("
            << r.on_polycube.method << "), E_angle "
            << r.distortion.e_angle << ", E_area " << r.distortion.e_area << "\n";
}

} // namespace

TEST(UserPolycube, ErrorCodesHaveMessages)
{
  using C = pcp::User_polycube_error_code;
  for(C c : {C::genus_mismatch, C::plane_not_a_disk, C::invalid_polycube_labeling, C::structure_not_reached, C::empty_mesh})
    EXPECT_EQ(pcp::user_polycube_error_message(c).find("unknown"), std::string::npos);
  EXPECT_EQ(pcp::User_polycube_error(C::genus_mismatch, "x").exit_status(), 2);
  EXPECT_EQ(pcp::User_polycube_error(C::structure_not_reached, "x").exit_status(), 3);
}

TEST(UserPolycube, MeshOfAPolycubeMapsBackOntoIt)
{
  // An L-shaped polycube with unequal cells; the mesh is its own surface, so the transfer is
  // exact and the map lands on the file's coordinates.
  const pcp::Polycube p = l_shape({{{0, 1, 3}, {0, 2, 2.5}, {0, 1}}});
  const Mesh m = polycube_mesh(p, 3000);
  const pcp::User_polycube_map r = pcp::map_onto_user_polycube(m, p);
  EXPECT_TRUE(r.labeling.pairing.shared);
  EXPECT_EQ(r.labeling.planes.size(), 8u);
  EXPECT_TRUE(r.map->certificate().bijective) << r.map->certificate().message;
  EXPECT_TRUE(r.on_user_polycube) << r.on_polycube.problem << r.certificate.message;
  expect_consistent(r, "L onto itself");
  EXPECT_LT(r.distortion.e_angle, 1.2);
}

TEST(UserPolycube, PlaneCoordinatesOfTheFileAreImposed)
{
  // The same voxels with other grid lines: the map lands on the file's proportions (bounding-box
  // placement), not on the mesh's.
  const pcp::Polycube mesh_shape = l_shape({{{0, 1, 3}, {0, 2, 2.5}, {0, 1}}});
  const pcp::Polycube file = l_shape({{{0, 1, 2}, {0, 1, 2}, {0, 1}}});
  const Mesh m = polycube_mesh(mesh_shape, 3000);
  const pcp::User_polycube_map r = pcp::map_onto_user_polycube(m, file);
  ASSERT_TRUE(r.labeling.pairing.shared);
  EXPECT_TRUE(r.on_polycube.imposed) << r.on_polycube.problem;
  expect_consistent(r, "L onto the unit L");
  // The placed grid lines are the file's, stretched onto the mesh's bounding box.
  EXPECT_DOUBLE_EQ(r.labeling.placed_polycube.grid_line(0, 1), 1.5);
  EXPECT_DOUBLE_EQ(r.labeling.placed_polycube.grid_line(1, 1), 1.25);
}

TEST(UserPolycube, ImposingRefusesAnotherOrder)
{
  const pcp::Polycube p = pcp::Polycube::unit({{{0, 0, 0}}});
  const Mesh m = polycube_mesh(p, 2000);
  const pcp::User_polycube_map r = pcp::map_onto_user_polycube(m, p);
  ASSERT_TRUE(r.on_user_polycube);
  std::vector<double> wanted;
  for(const auto& c : r.map->image().charts)
    wanted.push_back(c.sign > 0 ? 0.0 : 1.0); // +X below -X: the box turned inside out
  const pcp::Imposed_plane_coordinates bad = pcp::impose_plane_coordinates(r.map->image(), wanted);
  EXPECT_FALSE(bad.imposed);
  EXPECT_NE(bad.problem.find("another order"), std::string::npos) << bad.problem;
  EXPECT_FALSE(pcp::impose_plane_coordinates(r.map->image(), {1.0}).imposed);
}

TEST(UserPolycube, BlobOntoABox)
{
  const Mesh m = read_mesh(pcp_test::generated_mesh("blob.off"));
  const pcp::User_polycube_map r = pcp::map_onto_user_polycube(m, pcp::Polycube::unit({{{0, 0, 0}}}));
  EXPECT_TRUE(r.on_user_polycube) << r.on_polycube.problem << r.certificate.message;
  expect_consistent(r, "blob onto a box");
  EXPECT_LT(r.distortion.e_angle, 1.3);
}

TEST(UserPolycube, WrongGenusIsBadInput)
{
  const Mesh torus = read_mesh(pcp_test::generated_mesh("torus.off"));
  try {
    pcp::label_mesh_from_polycube(torus, pcp::Polycube::unit({{{0, 0, 0}}}));
    ADD_FAILURE() << "no error";
  } catch(const pcp::User_polycube_error& e) {
    EXPECT_EQ(e.code(), pcp::User_polycube_error_code::genus_mismatch);
    EXPECT_EQ(e.exit_status(), 2);
    EXPECT_NE(std::string(e.what()).find("genus 0, the mesh 1"), std::string::npos) << e.what();
  }
  const Mesh blob = read_mesh(pcp_test::generated_mesh("blob.off"));
  const pcp::Polycube g2 = pcp::read_polycube(pcp_test::test_data("polycube/genus_2_fitted.polycube"));
  try {
    pcp::map_onto_user_polycube(blob, g2);
    ADD_FAILURE() << "no error";
  } catch(const pcp::User_polycube_error& e) {
    EXPECT_EQ(e.code(), pcp::User_polycube_error_code::genus_mismatch);
  }
}

TEST(UserPolycube, NonManifoldPolycubeIsRejected)
{
  EXPECT_THROW(pcp::read_polycube(pcp_test::test_data("polycube/edge_contact.polycube")), pcp::Polycube_error);
  const pcp::Polycube edge = pcp::Polycube::unit({{{0, 0, 0}}, {{1, 1, 0}}});
  const Mesh m = read_mesh(pcp_test::generated_mesh("blob.off"));
  try {
    pcp::label_mesh_from_polycube(m, edge);
    ADD_FAILURE() << "no error";
  } catch(const pcp::Polycube_error& e) {
    EXPECT_EQ(e.code(), pcp::Polycube_error_code::edge_contact);
    EXPECT_EQ(e.exit_status(), 2);
  }
}

TEST(UserPolycube, PlaneWithAHoleIsBadInput)
{
  // A 3x3 slab with a cube on its middle: the slab's top is an annulus, which no labeling chart can be.
  std::vector<pcp::Cell> v;
  for(int i = 0; i < 3; ++i)
    for(int k = 0; k < 3; ++k)
      v.push_back({{i, 0, k}});
  v.push_back({{1, 1, 1}});
  const pcp::Polycube p = pcp::Polycube::unit(v);
  const Mesh m = read_mesh(pcp_test::generated_mesh("blob.off"));
  try {
    pcp::label_mesh_from_polycube(m, p);
    ADD_FAILURE() << "no error";
  } catch(const pcp::User_polycube_error& e) {
    EXPECT_EQ(e.code(), pcp::User_polycube_error_code::plane_not_a_disk);
    EXPECT_NE(std::string(e.what()).find("+Y"), std::string::npos) << e.what();
    EXPECT_EQ(e.exit_status(), 2);
  }
}

TEST(UserPolycube, RotatedMeshGivesCertifiedMapOrClearError)
{
  // The L's own surface turned by 45 degrees about y: its normals are halfway between directions.
  const pcp::Polycube p = l_shape({{{0, 1, 2}, {0, 1, 2}, {0, 1}}});
  Mesh m = polycube_mesh(p, 4000);
  const double c = std::cos(CGAL_PI / 4), s = std::sin(CGAL_PI / 4);
  for(auto v : vertices(m)) {
    const Point q = m.point(v);
    m.point(v) = Point(c * q.x() + s * q.z(), q.y(), -s * q.x() + c * q.z());
  }
  try {
    const pcp::User_polycube_map r = pcp::map_onto_user_polycube(m, p);
    std::cout << "rotated L: mesh-coordinate map bijective " << r.map->certificate().bijective << "\n";
    expect_consistent(r, "rotated L");
  } catch(const pcp::Error& e) {
    std::cout << "rotated L: " << e.what() << "\n";
    SUCCEED();
  }
}

TEST(UserPolycube, ZeroAreaAndSliverFacesGiveCertifiedMapOrClearError)
{
  // A vertex inside the top of a box moved onto the segment of two of its neighbours (a zero-area
  // face), or almost (a sliver).
  const pcp::Polycube p = pcp::Polycube::unit({{{0, 0, 0}}});
  for(double eps : {0.0, 1e-9, 1e-4}) {
    Mesh m = polycube_mesh(p, 2000);
    Mesh::Vertex_index target;
    bool found = false;
    for(auto v : vertices(m)) {
      const Point q = m.point(v);
      if(q.y() == 1 && q.x() > 0.3 && q.x() < 0.7 && q.z() > 0.3 && q.z() < 0.7 && !found) {
        target = v;
        found = true;
      }
    }
    ASSERT_TRUE(found);
    std::vector<Point> nb;
    for(auto h : CGAL::halfedges_around_target(halfedge(target, m), m))
      nb.push_back(m.point(source(h, m)));
    const Point a = nb[0], b = nb[1];
    m.point(target) = Point(0.5 * (a.x() + b.x()) + eps, 1.0, 0.5 * (a.z() + b.z()) + eps);
    try {
      const pcp::User_polycube_map r = pcp::map_onto_user_polycube(m, p);
      std::ostringstream name;
      name << "box with a sliver, eps " << eps;
      expect_consistent(r, name.str());
    } catch(const pcp::Error& e) {
      std::cout << "sliver eps " << eps << ": " << e.what() << "\n";
      SUCCEED();
    }
  }
}

TEST(UserPolycube, ShippedPolycubeOfTheGeneratedAnimal)
{
  // data/polycubes/animal_a.polycube: body, four legs, neck and head (the voxels of the camel and
  // horse files). The labeling transfer must reach its structure and the map be certified.
  const std::string file = std::string(PCP_TEST_DATA_DIR) + "/../../data/polycubes/animal_a.polycube";
  const pcp::Polycube p = pcp::read_polycube(file);
  const Mesh m = read_mesh(pcp_test::generated_mesh("animal_a.off"));
  const pcp::User_polycube_map r = pcp::map_onto_user_polycube(m, p);
  EXPECT_TRUE(r.labeling.pairing.shared);
  EXPECT_EQ(r.labeling.planes.size(), 26u);
  EXPECT_EQ(r.map->number_of_charts(), 26u);
  EXPECT_TRUE(r.map->certificate().bijective) << r.map->certificate().message;
  // The map is computed on the file's plane coordinates (Polycube_map_options::
  // imposed_plane_coordinates) and lands there: certified, every chart on its plane, every image
  // vertex on the placed polycube (expect_consistent).
  EXPECT_TRUE(r.coordinates_in_map) << r.in_map_problem;
  EXPECT_TRUE(r.on_user_polycube) << r.on_polycube.problem << r.certificate.message;
  expect_consistent(r, "animal_a onto its polycube");
  for(std::size_t c = 0; c < r.map->image().charts.size(); ++c)
    EXPECT_EQ(r.map->image().charts[c].coordinate, r.labeling.planes[r.chart_plane[c]].coordinate) << "chart " << c;
  const pcp::Distortion_result d = r.map->distortion();
  std::cout << "animal_a on the file's plane coordinates (" << r.on_polycube.method << "): E_angle " << d.e_angle
            << ", E_area " << d.e_area << "; map " << r.seconds_map << " s\n";
  EXPECT_LT(d.e_angle, 2.5); // measured 1.96 (2.10-2.22 on the mesh's own coordinates, moved afterwards)
}

// What polycube_morph --polycube FILE does for a pair: one file labels both meshes. With
// animal_a.polycube both animal_a and animal_b reach the file's structure, and the two labelings
// have one structure under the plane correspondence (checked independently with
// compare_chart_structures(), the chart of animal_b's faces being the chart of animal_a on the
// same plane); animal_b's map onto the file is then checked for what it claims. With
// animal_b.polycube only animal_b reaches it (measured 2026-12-13: animal_a's best attempt has 25
// charts for 26): printed, not asserted.
TEST(UserPolycube, OneFileLabelsBothAnimals)
{
  const Mesh a = read_mesh(pcp_test::generated_mesh("animal_a.off"));
  const Mesh b = read_mesh(pcp_test::generated_mesh("animal_b.off"));
  for(const std::string name : {"animal_a.polycube", "animal_b.polycube"}) {
    const pcp::Polycube p = pcp::read_polycube(std::string(PCP_TEST_DATA_DIR) + "/../../data/polycubes/" + name);
    const pcp::User_polycube_labeling la = pcp::label_mesh_from_polycube(a, p);
    const pcp::User_polycube_labeling lb = pcp::label_mesh_from_polycube(b, p);
    std::cout << name << ": animal_a " << (la.pairing.shared ? "reaches" : "misses") << " the structure ("
              << la.pairing.route << ", " << la.seconds_labeling << " s), animal_b "
              << (lb.pairing.shared ? "reaches" : "misses") << " it (" << lb.pairing.route << ", "
              << lb.seconds_labeling << " s)\n";
    if(name != "animal_a.polycube")
      continue;
    ASSERT_TRUE(la.pairing.shared) << name << ": " << pcp::structure_problem(la);
    ASSERT_TRUE(lb.pairing.shared) << name << ": " << pcp::structure_problem(lb);
    ASSERT_EQ(la.planes.size(), lb.planes.size());
    const pcp::Labeling_check ca = pcp::check_polycube_labeling(a, la.labels);
    ASSERT_TRUE(ca.valid()) << ca.summary();
    std::vector<std::size_t> chart_of_plane(la.planes.size(), std::size_t(-1));
    for(std::size_t f = 0; f < la.plane_of_face.size(); ++f)
      chart_of_plane[la.plane_of_face[f]] = ca.chart_of_face[f];
    std::vector<std::size_t> id(lb.plane_of_face.size());
    for(std::size_t f = 0; f < id.size(); ++f)
      id[f] = chart_of_plane[lb.plane_of_face[f]];
    const pcp::Chart_structure_comparison cmp = pcp::compare_chart_structures(a, la.labels, b, lb.labels, id);
    EXPECT_TRUE(cmp.same) << name << ": " << cmp.message;
    EXPECT_EQ(cmp.source_charts, la.planes.size());
    EXPECT_EQ(cmp.source_corners, cmp.target_corners);
    const pcp::User_polycube_map mb = pcp::map_onto_user_polycube(b, lb);
    std::cout << name << " on animal_b: map certified " << mb.map->certificate().bijective << " ("
              << mb.map->certificate().message << "), on the file's coordinates " << mb.on_user_polycube << " ("
              << (mb.coordinates_in_map ? "imposed in the map" : mb.in_map_problem) << ")\n";
    expect_consistent(mb, "animal_b onto " + name);
  }
}

namespace {

// A shipped pair polycube (data/polycubes/NAME, in the source's frame) labels the source and the
// aligned target with its structure and CGAL::polycube_cross_parameterize() certifies the pair:
// both polycube maps certified, the structures equal, every chart map one to one. With
// `transform_name`, the alignment is the shipped data/transforms/ file (as the polycube's header
// prescribes), else the automatic one.
void expect_shipped_pair_certified(const std::string& source_name, const std::string& target_name,
                                   const std::string& polycube_name, std::size_t planes,
                                   const std::string& transform_name = "")
{
  const Mesh source = read_mesh(pcp_test::shared_mesh(source_name));
  const Mesh target = read_mesh(pcp_test::shared_mesh(target_name));
  pcp::Cross_parameterization_options o;
  const std::string data = std::string(PCP_TEST_DATA_DIR) + "/../../data/";
  o.polycube = pcp::read_polycube(data + "polycubes/" + polycube_name);
  if(!transform_name.empty())
    o.alignment.user_matrix = pcp::read_affine_matrix_file(data + "transforms/" + transform_name);
  const pcp::Polycube_surface<> s(*o.polycube);
  EXPECT_EQ(s.planes().size(), planes) << polycube_name;
  const pcp::Cross_parameterization_result r = CGAL::polycube_cross_parameterize(source, target, o);
  ASSERT_TRUE(r.computed()) << r.failed_stage << ": " << r.failure;
  for(const auto* charts : {&r.cross_map.phi_charts, &r.cross_map.phi_inverse_charts})
    for(const pcp::Phi_chart_report& c : *charts)
      if(!c.one_to_one)
        std::cout << (charts == &r.cross_map.phi_charts ? "Phi" : "Phi^-1") << " not one to one on chart " << c.chart
                  << " (image chart " << c.image_chart << ", " << c.corners << " corners): " << c.method << ", "
                  << c.flipped << " flipped, " << c.bad_boundary << " boundary edges off their side\n";
  EXPECT_TRUE(r.cross_map.source_certified);
  EXPECT_TRUE(r.cross_map.target_certified);
  EXPECT_EQ(r.cross_map.charts, planes);
  EXPECT_EQ(r.cross_map.charts_not_one_to_one, 0u);
  EXPECT_TRUE(r.bijective);
  EXPECT_EQ(r.cross_map.source_to_target.size(), num_vertices(source));
  EXPECT_EQ(r.cross_map.target_to_source.size(), num_vertices(target));
  std::cout << source_name << " -> " << target_name << " with " << polycube_name << ": bijective " << r.bijective
            << ", " << r.cross_map.charts << " charts, " << r.cross_map.corners << " corners, cross map E_angle "
            << r.cross_map.distortion.e_angle << ", E_area " << r.cross_map.distortion.e_area << ", flipped "
            << r.cross_map.distortion.flipped << "; " << r.total_seconds << " s\n";
}

} // namespace

// data/polycubes/camel_horse.polycube (hand-made, camel frame; the automatic pairing fails on
// this pair): the pair is certified through it.
TEST(UserPolycube, ShippedCamelHorsePolycubeCertifiesThePair)
{
  PCP_REQUIRE_MESH_DIR();
  expect_shipped_pair_certified("camel_closed_cgal.off", "horse_closed_vhacd.off", "camel_horse.polycube", 26);
}

// data/polycubes/spot_blub.polycube (hand-made, spot's frame; the automatic pairing reaches 34
// of 37 charts on this pair): the pair is certified through it, with the shipped alignment
// data/transforms/blub_onto_spot.txt that its header prescribes (blub turned to face spot's way).
TEST(UserPolycube, ShippedSpotBlubPolycubeCertifiesThePair)
{
  PCP_REQUIRE_MESH_DIR();
  expect_shipped_pair_certified("spot.obj", "blub_cinolib.obj", "spot_blub.polycube", 10, "blub_onto_spot.txt");
}

// data/polycubes/spot_blub_tail.polycube (hand-made, spot's frame: spot_blub.polycube with a tail
// box for blub's tail): the pair is certified through it with the shipped alignment.
TEST(UserPolycube, ShippedSpotBlubTailPolycubeCertifiesThePair)
{
  PCP_REQUIRE_MESH_DIR();
  expect_shipped_pair_certified("spot.obj", "blub_cinolib.obj", "spot_blub_tail.polycube", 14, "blub_onto_spot.txt");
}

// data/polycubes/eight_pair.polycube (hand-made, eight_cgal's frame; the automatic labeling of
// both eights is invalid): the genus-2 pair is certified through it, with the automatic alignment
// (eight_766v_cfwen lies along y, eight_cgal along z). 14 planes, about 3 s of CPU.
TEST(UserPolycube, ShippedEightPolycubeCertifiesTheGenus2Pair)
{
  PCP_REQUIRE_MESH_DIR();
  expect_shipped_pair_certified("eight_cgal.off", "eight_766v_cfwen.off", "eight_pair.polycube", 14);
}

// data/polycubes/venus_maxplanck.polycube (hand-made, Venus's frame: one box; the automatic labeling
// of maxplanck gives no polycube map): Max Planck, the side the automatic route fails on, is
// labelled with the box's structure and its map is certified (the whole pair with 8 features takes
// about a minute of CPU, too long for the suite; its numbers are in the file's header).
TEST(UserPolycube, ShippedVenusMaxPlanckPolycubeCertifiesMaxPlanck)
{
  PCP_REQUIRE_MESH_DIR();
  const Mesh m = read_mesh(pcp_test::shared_mesh("maxplanck_closed_nf25k.off"));
  const pcp::Polycube p =
      pcp::read_polycube(std::string(PCP_TEST_DATA_DIR) + "/../../data/polycubes/venus_maxplanck.polycube");
  const pcp::User_polycube_labeling l = pcp::label_mesh_from_polycube(m, p);
  ASSERT_TRUE(l.pairing.shared) << pcp::structure_problem(l);
  EXPECT_EQ(l.planes.size(), 6u);
  const pcp::User_polycube_map r = pcp::map_onto_user_polycube(m, l);
  ASSERT_TRUE(r.map.has_value());
  EXPECT_TRUE(r.map->certificate().bijective) << r.map->certificate().message;
  expect_consistent(r, "maxplanck onto venus_maxplanck.polycube");
}
