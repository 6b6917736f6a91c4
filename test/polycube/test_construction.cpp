// Automatic polycube construction, fitting and fit measurement: every produced polycube is
// checked (valid, closed 2-manifold surface, genus and Euler characteristic equal to the mesh's,
// Gauss-Bonnet on the cone angles, file round trip, points on the polycube), on meshes built
// here, on the generated meshes, and on a few real meshes (PCP_MESH_DIR).
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polycube_cross_param/Polycube_construction.h>
#include <CGAL/Polycube_cross_param/Polycube_fitting.h>
#include <CGAL/Polycube_cross_param/Polycube_io.h>
#include <CGAL/Polycube_cross_param/Polycube_surface.h>
#include <CGAL/Polycube_cross_param/internal/Load_mesh.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>

#include "test_support.h"

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

namespace pcp = CGAL::Polycube_cross_param;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Surface = pcp::Polycube_surface<>;

namespace {

// Axis-aligned box [lo, hi] as 6 outward quads.
Mesh box_mesh(const std::array<double, 3>& lo, const std::array<double, 3>& hi)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  for(int i = 0; i < 8; ++i)
    v.push_back(m.add_vertex(K::Point_3(i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2])));
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for(const auto& q : quads) m.add_face(v[q[0]], v[q[1]], v[q[2]], v[q[3]]);
  return m;
}

// Torus of radii R > r around the y axis, as a quad grid.
Mesh torus_mesh(double R, double r, int nu, int nv)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * CGAL_PI * i / nu, w = 2 * CGAL_PI * j / nv;
      v.push_back(m.add_vertex(K::Point_3((R + r * std::cos(w)) * std::cos(u), r * std::sin(w),
                                          (R + r * std::cos(w)) * std::sin(u))));
    }
  auto id = [&](int i, int j) { return v[((i + nu) % nu) * nv + (j + nv) % nv]; };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) m.add_face(id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j));
  return m;
}

Mesh transformed(const Mesh& in, double scale, const std::array<double, 3>& shift)
{
  Mesh m = in;
  for(auto vd : m.vertices()) {
    const K::Point_3& p = m.point(vd);
    m.point(vd) = K::Point_3(scale * p.x() + shift[0], scale * p.y() + shift[1], scale * p.z() + shift[2]);
  }
  return m;
}

int mesh_genus(const Mesh& m) { return pcp::internal::copy_triangles(m).genus(); }

// Every property a produced polycube must have.
void check_polycube(const pcp::Polycube& p, int genus)
{
  ASSERT_NO_THROW(p.validate());
  EXPECT_EQ(p.genus(), genus);
  const Surface s(p);
  EXPECT_TRUE(CGAL::is_closed(s.mesh()));
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(s.mesh()));
  EXPECT_EQ(s.genus(), genus);
  EXPECT_EQ(s.euler_characteristic(), 2 - 2 * genus);
  const long chi = long(s.mesh().number_of_vertices()) - long(s.mesh().number_of_edges()) +
                   long(s.mesh().number_of_faces());
  EXPECT_EQ(chi, 2 - 2 * genus);
  double defect = 0;
  for(const Surface::Corner& k : s.corners()) defect += 2 * CGAL_PI - k.cone_angle;
  EXPECT_NEAR(defect, 2 * CGAL_PI * (2 - 2 * genus), 1e-9);
  // file round trip
  std::stringstream io;
  pcp::write_polycube(io, p);
  const pcp::Polycube back = pcp::read_polycube(io, "round trip");
  EXPECT_EQ(back.voxels(), p.voxels());
  for(int a = 0; a < 3; ++a) EXPECT_EQ(back.grid_lines(a), p.grid_lines(a));
  // points on the polycube: (squarelet, s, t) -> 3D -> back
  int checked = 0;
  for(auto f : s.mesh().faces()) {
    if(++checked > 50) break;
    const pcp::Polycube_point q{f, 0.3, 0.6};
    const pcp::Polycube_point r = s.locate(s.point(q));
    EXPECT_EQ(r.squarelet, f);
    EXPECT_NEAR(r.s, 0.3, 1e-9);
    EXPECT_NEAR(r.t, 0.6, 1e-9);
  }
}

// Number of face-connected groups of voxels in the lowest layer along `axis` (e.g. the feet).
int components_in_layer(const pcp::Polycube& p, int axis, int layer)
{
  std::set<pcp::Cell> cells;
  for(const pcp::Cell& c : p.voxels())
    if(c[axis] == layer) cells.insert(c);
  int components = 0;
  while(!cells.empty()) {
    ++components;
    std::vector<pcp::Cell> stack{*cells.begin()};
    cells.erase(cells.begin());
    while(!stack.empty()) {
      const pcp::Cell c = stack.back();
      stack.pop_back();
      for(int d = 0; d < 6; ++d) {
        pcp::Cell q = c;
        q[d / 2] += d % 2 ? 1 : -1;
        auto it = cells.find(q);
        if(it != cells.end()) {
          stack.push_back(q);
          cells.erase(it);
        }
      }
    }
  }
  return components;
}

bool load(const std::string& path, Mesh& m) { return pcp::internal::load_mesh(path, m); }

} // namespace

TEST(PolycubeConstruction, BoxGivesOneVoxelAndAnExactFit)
{
  const Mesh box = box_mesh({{-1, 0, 2}}, {{3, 0.5, 4}});
  pcp::Polycube_construction_report rep;
  const pcp::Polycube p = pcp::construct_polycube(box, pcp::Polycube_construction_options(), &rep);
  check_polycube(p, 0);
  EXPECT_EQ(p.number_of_voxels(), 1u);
  EXPECT_NEAR(rep.mesh_volume, 4.0, 1e-12);
  // the grid lines lie within one fine cell of the faces
  const double h = 4.0 / rep.fine_resolution;
  EXPECT_NEAR(p.grid_line(0, 0), -1, h);
  EXPECT_NEAR(p.grid_line(0, 1), 3, h);
  EXPECT_NEAR(p.grid_line(1, 1), 0.5, h);
  const pcp::Polycube_fit before = pcp::measure_fit(p, box);
  EXPECT_LT(before.relative_symmetric_difference, 0.05);
  // fitting moves the planes onto the faces exactly
  pcp::Polycube_fit fit;
  const pcp::Polycube f = pcp::fit_polycube(p, box, pcp::Polycube_fitting_options(), &fit);
  EXPECT_EQ(f.voxels(), p.voxels());
  EXPECT_NEAR(f.grid_line(0, 0), -1, 1e-9);
  EXPECT_NEAR(f.grid_line(0, 1), 3, 1e-9);
  EXPECT_NEAR(f.grid_line(1, 0), 0, 1e-9);
  EXPECT_NEAR(f.grid_line(1, 1), 0.5, 1e-9);
  EXPECT_NEAR(f.grid_line(2, 0), 2, 1e-9);
  EXPECT_NEAR(f.grid_line(2, 1), 4, 1e-9);
  EXPECT_LT(fit.relative_symmetric_difference, 1e-6);
  EXPECT_LT(fit.mean_distance_mesh_to_polycube, 1e-9);
  EXPECT_LT(fit.mean_distance_polycube_to_mesh, 1e-9);
  EXPECT_NEAR(fit.polycube_volume, 4.0, 1e-9);
}

TEST(PolycubeConstruction, TorusKeepsItsHandle)
{
  const Mesh torus = torus_mesh(2, 0.7, 64, 24);
  ASSERT_EQ(mesh_genus(torus), 1);
  pcp::Polycube_construction_report rep;
  const pcp::Polycube p = pcp::construct_polycube(torus, pcp::Polycube_construction_options(), &rep);
  check_polycube(p, 1);
  EXPECT_LE(p.number_of_voxels(), 250u);
  EXPECT_LT(rep.chosen.symmetric_difference, 0.3);
  EXPECT_EQ(rep.mesh_genus, 1);
}

TEST(PolycubeConstruction, ScaleAndPositionDoNotChangeTheVoxels)
{
  const Mesh torus = torus_mesh(2, 0.6, 48, 16);
  const pcp::Polycube ref = pcp::construct_polycube(torus);
  for(double scale : {1e-8, 1e8}) {
    SCOPED_TRACE(scale);
    const Mesh m = transformed(torus, scale, {{3 * scale, -5 * scale, 0.25 * scale}});
    const pcp::Polycube p = pcp::construct_polycube(m);
    EXPECT_EQ(p.voxels(), ref.voxels());
    for(int a = 0; a < 3; ++a) {
      ASSERT_EQ(p.grid_lines(a).size(), ref.grid_lines(a).size());
      const double shift = a == 0 ? 3 : a == 1 ? -5 : 0.25;
      for(std::size_t i = 0; i < p.grid_lines(a).size(); ++i)
        EXPECT_NEAR(p.grid_line(a, int(i)) / scale - shift, ref.grid_line(a, int(i)), 1e-6);
    }
    const pcp::Polycube_fit fr = pcp::measure_fit(ref, torus), fp = pcp::measure_fit(p, m);
    EXPECT_NEAR(fp.relative_symmetric_difference, fr.relative_symmetric_difference, 1e-6);
    EXPECT_NEAR(fp.mean_distance_mesh_to_polycube / fp.bbox_diagonal,
                fr.mean_distance_mesh_to_polycube / fr.bbox_diagonal, 1e-6);
  }
}

TEST(PolycubeConstruction, WindingNumberCountsOverlapsOnce)
{
  // Two interpenetrating boxes as ONE self-intersecting closed soup: winding 2 in the overlap,
  // which is still inside once: the occupancy gives the union's volume 8 + 8 - 1.
  Mesh a = box_mesh({{0, 0, 0}}, {{2, 2, 2}});
  const Mesh b = box_mesh({{1, 1, 1}}, {{3, 3, 3}});
  CGAL::copy_face_graph(b, a);
  ASSERT_TRUE(CGAL::is_closed(a));
  const auto tri = pcp::internal::copy_triangles(a);
  const auto soup = tri.soup();
  EXPECT_NEAR(soup.signed_volume(), 16, 1e-12); // the signed volume counts the overlap twice
  const double h = 3.0 / 60;
  const pcp::internal::Fine_occupancy occ =
      pcp::internal::compute_occupancy(soup, {{-h, -h, -h}}, h, {{62, 62, 62}}, 1);
  double inside = 0;
  for(float f : occ.frac) inside += f;
  EXPECT_NEAR(inside * h * h * h, 15, 1e-9); // 8 + 8 - 1
  // the inverted mesh, with its orientation given, gives the same occupancy
  pcp::internal::Triangle_soup reversed = soup;
  for(std::size_t t = 0; t < reversed.size(); ++t) std::swap(reversed.corners[3 * t + 1], reversed.corners[3 * t + 2]);
  EXPECT_NEAR(reversed.signed_volume(), -16, 1e-12);
  const pcp::internal::Fine_occupancy inv =
      pcp::internal::compute_occupancy(reversed, {{-h, -h, -h}}, h, {{62, 62, 62}}, -1);
  EXPECT_EQ(inv.frac, occ.frac);
}

TEST(PolycubeConstruction, ErrorsHaveTheirCodeAndKind)
{
  Mesh open = box_mesh({{0, 0, 0}}, {{1, 1, 1}});
  CGAL::Euler::remove_face(open.halfedge(*open.faces().begin()), open);
  open.collect_garbage();
  ASSERT_FALSE(CGAL::is_closed(open));
  try {
    pcp::construct_polycube(open);
    ADD_FAILURE() << "an open mesh was accepted";
  } catch(const pcp::Polycube_construction_error& e) {
    EXPECT_EQ(e.code(), pcp::Polycube_construction_error_code::mesh_not_closed);
    EXPECT_EQ(e.kind(), pcp::Failure_kind::bad_input);
  }
  try {
    pcp::construct_polycube(Mesh());
    ADD_FAILURE() << "an empty mesh was accepted";
  } catch(const pcp::Polycube_construction_error& e) {
    EXPECT_EQ(e.code(), pcp::Polycube_construction_error_code::empty_mesh);
  }
  pcp::Polycube_construction_options bad;
  bad.fine_resolution = 2;
  EXPECT_THROW(pcp::construct_polycube(box_mesh({{0, 0, 0}}, {{1, 1, 1}}), bad), pcp::Polycube_construction_error);
  // genus 3 asked of a box: no polycube within the limits, reported as a method failure
  pcp::Polycube_construction_options impossible;
  impossible.target_genus = 3;
  impossible.retries = 0;
  impossible.fine_resolution = 24;
  try {
    pcp::construct_polycube(box_mesh({{0, 0, 0}}, {{1, 1, 1}}), impossible);
    ADD_FAILURE() << "a genus-3 polycube of a box was reported";
  } catch(const pcp::Polycube_construction_error& e) {
    EXPECT_EQ(e.code(), pcp::Polycube_construction_error_code::no_valid_polycube);
    EXPECT_EQ(e.kind(), pcp::Failure_kind::method_failed);
    EXPECT_EQ(e.exit_status(), 3);
  }
  for(auto c : {pcp::Polycube_construction_error_code::empty_mesh, pcp::Polycube_construction_error_code::mesh_not_closed,
                pcp::Polycube_construction_error_code::degenerate_mesh, pcp::Polycube_construction_error_code::invalid_options,
                pcp::Polycube_construction_error_code::no_valid_polycube})
    EXPECT_NE(std::string(pcp::message(c)), "unknown construction error");
  for(auto c : {pcp::Polycube_fitting_error_code::empty_mesh, pcp::Polycube_fitting_error_code::mesh_not_closed,
                pcp::Polycube_fitting_error_code::invalid_polycube, pcp::Polycube_fitting_error_code::invalid_options})
    EXPECT_NE(std::string(pcp::message(c)), "unknown fitting error");
}

TEST(PolycubeFitting, KeepsOrderAndGapAndAcceptsATransform)
{
  const Mesh torus = torus_mesh(2, 0.7, 48, 16);
  const pcp::Polycube p = pcp::construct_polycube(torus);
  // the same voxels on a unit grid, placed by an axis-aligned transform, then fitted
  const pcp::Polycube unit({{p.number_of_cells(0), p.number_of_cells(1), p.number_of_cells(2)}}, p.voxels());
  pcp::Polycube_fitting_options o;
  o.use_initial_transform = true;
  for(int a = 0; a < 3; ++a) {
    o.initial_scale[a] = (p.grid_lines(a).back() - p.grid_lines(a).front()) / p.number_of_cells(a);
    o.initial_offset[a] = p.grid_lines(a).front();
  }
  pcp::Polycube_fit fit;
  const pcp::Polycube f = pcp::fit_polycube(unit, torus, o, &fit);
  check_polycube(f, 1);
  EXPECT_EQ(f.voxels(), p.voxels());
  const double gap = o.min_gap * fit.bbox_diagonal;
  for(int a = 0; a < 3; ++a)
    for(std::size_t i = 1; i < f.grid_lines(a).size(); ++i)
      EXPECT_GE(f.grid_line(a, int(i)) - f.grid_line(a, int(i - 1)), gap * (1 - 1e-9));
  EXPECT_LT(fit.relative_symmetric_difference, 0.4);
  EXPECT_GT(fit.iterations, 0);
  o.initial_scale[1] = -1;
  EXPECT_THROW(pcp::fit_polycube(unit, torus, o), pcp::Polycube_fitting_error);
}

TEST(PolycubeConstruction, GeneratedMeshes)
{
  for(const std::string name : {"animal_a.off", "torus.off", "genus2.off"}) {
    SCOPED_TRACE(name);
    const std::string path = pcp_test::generated_mesh(name);
    if(!std::filesystem::exists(path)) GTEST_SKIP() << path << " not generated";
    Mesh m;
    ASSERT_TRUE(load(path, m));
    const int g = mesh_genus(m);
    pcp::Polycube_construction_report rep;
    const pcp::Polycube p = pcp::construct_polycube(m, pcp::Polycube_construction_options(), &rep);
    check_polycube(p, g);
    EXPECT_LE(p.number_of_voxels(), 200u + 50u * unsigned(g)); // the default limits
    if(name == "animal_a.off") {
      EXPECT_EQ(components_in_layer(p, 1, 0), 4); // four separate feet
    }
  }
}

TEST(PolycubeFitting, SameVoxelsOnTwoGeneratedAnimals)
{
  const std::string a = pcp_test::generated_mesh("animal_a.off"), b = pcp_test::generated_mesh("animal_b.off");
  if(!std::filesystem::exists(a) || !std::filesystem::exists(b)) GTEST_SKIP() << "animals not generated";
  Mesh ma, mb;
  ASSERT_TRUE(load(a, ma));
  ASSERT_TRUE(load(b, mb));
  const pcp::Polycube pa = pcp::construct_polycube(ma);
  pcp::Polycube_fit fa, fb;
  const pcp::Polycube qa = pcp::fit_polycube(pa, ma, pcp::Polycube_fitting_options(), &fa);
  const pcp::Polycube qb = pcp::fit_polycube(pa, mb, pcp::Polycube_fitting_options(), &fb);
  check_polycube(qb, 0);
  EXPECT_EQ(qa.voxels(), pa.voxels());
  EXPECT_EQ(qb.voxels(), pa.voxels());
  EXPECT_LT(fa.relative_symmetric_difference, 0.5);
  EXPECT_LT(fb.relative_symmetric_difference, 0.7);
  EXPECT_LT(fb.mean_distance_mesh_to_polycube, 0.03 * fb.bbox_diagonal);
}

TEST(PolycubeConstruction, RealMeshesKeepGenus)
{
  PCP_REQUIRE_MESH_DIR();
  for(const std::string name : {"torus_cinolib.obj", "eight_cgal.off", "bob_small_gc.ply",
                                "cuboid_torus_with_step_nop.stl"}) {
    SCOPED_TRACE(name);
    Mesh m;
    ASSERT_TRUE(load(pcp_test::shared_mesh(name), m));
    const pcp::Polycube p = pcp::construct_polycube(m);
    check_polycube(p, mesh_genus(m));
  }
}

TEST(PolycubeConstruction, CamelAndHorseKeepLegsNeckAndHead)
{
  PCP_REQUIRE_MESH_DIR();
  for(const std::string name : {"camel_closed_cgal.off", "horse_closed_vhacd.off"}) {
    SCOPED_TRACE(name);
    Mesh m;
    ASSERT_TRUE(load(pcp_test::shared_mesh(name), m));
    const pcp::Polycube p = pcp::construct_polycube(m);
    check_polycube(p, 0);
    EXPECT_LE(p.number_of_voxels(), 200u);
    // +y up: some horizontal layer cuts four separate legs
    int legs = 0;
    for(int layer = 0; layer < p.number_of_cells(1); ++layer) legs = std::max(legs, components_in_layer(p, 1, layer));
    EXPECT_GE(legs, 4);
  }
}
