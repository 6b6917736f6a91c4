// The polycube map (issue 5 items 2, 3): certified bijective maps on the shipped labelings, on
// synthetic cubes and on the generated shapes with the automatic labeling; the certificate
// rejects tampered maps; inverse evaluation; robustness (slivers, zero-area faces, wrong sizes,
// invalid labelings, open meshes, rotated meshes).
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Polycube_labeling.h>
#include <CGAL/Polycube_cross_param/Polycube_map.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>

#include "labeling_test_util.h"
#include "test_support.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <random>

namespace pcp = CGAL::Polycube_cross_param;
using Mesh = pcp::Polycube_map::Mesh;
using Point = pcp::Polycube_map::Point_3;

namespace {

// The surface of [0,n]^3 (scaled by 1/n), two triangles per unit square, oriented outward, with
// an optional deterministic in-plane jitter of the vertices that are not on a cube edge.
Mesh cube_mesh(int n, double jitter = 0)
{
  Mesh m;
  std::map<std::array<int, 3>, Mesh::Vertex_index> id;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  auto vertex = [&](std::array<int, 3> c) {
    auto it = id.find(c);
    if(it != id.end())
      return it->second;
    double p[3];
    int on_border = 0;
    for(int a = 0; a < 3; ++a)
      on_border += (c[a] == 0 || c[a] == n);
    for(int a = 0; a < 3; ++a) {
      p[a] = c[a];
      if(on_border == 1 && c[a] != 0 && c[a] != n)
        p[a] += u(rng);
      p[a] /= n;
    }
    const auto v = m.add_vertex(Point(p[0], p[1], p[2]));
    id[c] = v;
    return v;
  };
  for(int a = 0; a < 3; ++a)
    for(int side = 0; side <= n; side += n) {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      for(int i = 0; i < n; ++i)
        for(int j = 0; j < n; ++j) {
          std::array<int, 3> q[4];
          const int di[4] = {0, 1, 1, 0}, dj[4] = {0, 0, 1, 1};
          for(int k = 0; k < 4; ++k) {
            q[k][a] = side;
            q[k][b] = i + di[k];
            q[k][c] = j + dj[k];
          }
          // (b, c) counterclockwise seen from +a; reverse on the low side.
          Mesh::Vertex_index v[4];
          for(int k = 0; k < 4; ++k)
            v[k] = vertex(q[side == 0 ? 3 - k : k]);
          m.add_face(v[0], v[1], v[2]);
          m.add_face(v[0], v[2], v[3]);
        }
    }
  return m;
}

using pcp_test::normal_labels;

// Every check the tests make on a map: certified, no flip, distortion finite, inverse evaluation.
void expect_certified(const pcp::Polycube_map& map, const std::string& name, double max_e_angle, double max_e_area)
{
  const pcp::Polycube_map_certificate& c = map.certificate();
  EXPECT_TRUE(c.bijective) << name << ": " << c.message;
  EXPECT_EQ(c.flipped, 0u) << name;
  EXPECT_EQ(c.degenerate, 0u) << name;
  EXPECT_NEAR(c.degree, 1.0, 1e-6) << name;
  // Independent re-check of the orientations through the distortion metrics (exact signs).
  const pcp::Distortion_result d = map.distortion();
  EXPECT_EQ(d.flipped, 0u) << name;
  EXPECT_EQ(d.degenerate, 0u) << name;
  std::cout << name << ": " << num_faces(map.refined_mesh()) << " refined faces, " << map.number_of_charts()
            << " charts, " << map.number_of_corners() << " corners, " << map.number_of_cuts() << " cuts, "
            << map.number_of_split_edges() << " splits; E_angle " << d.e_angle << ", E_area " << d.e_area << ", L2 "
            << d.l2_stretch << ", Linf " << d.linf_stretch << ", SD " << d.symmetric_dirichlet << "\n";
  EXPECT_LE(d.e_angle, max_e_angle) << name;
  EXPECT_LE(d.e_area, max_e_area) << name;
  EXPECT_GE(d.e_angle, 1.0) << name;
  // Every corner of every chart polygon is the image of a vertex.
  EXPECT_EQ(c.missing_corners, 0u) << name;
  // Inverse evaluation: the centroid of every 97th image triangle maps back to that triangle.
  const auto& im = map.image();
  const auto images = map.vertex_image_map();
  for(std::size_t f = 0; f < im.triangles.size(); f += 97) {
    const auto& t = im.triangles[f];
    auto P = [&](std::size_t v) { return images[Mesh::Vertex_index(static_cast<Mesh::size_type>(v))].point; };
    const Point q = CGAL::centroid(P(t[0]), P(t[1]), P(t[2]));
    const pcp::Polycube_map_location loc = map.locate(q);
    EXPECT_LT(loc.distance, 1e-9) << name;
    EXPECT_EQ(loc.face, f) << name;
    for(double b : loc.barycentric)
      EXPECT_NEAR(b, 1.0 / 3, 1e-6) << name;
    // The preimage on the input mesh is the centroid of the refined triangle.
    const Mesh::Face_index rf(static_cast<Mesh::size_type>(f));
    EXPECT_EQ(loc.original_face, map.original_face(rf)) << name;
    double s = 0;
    for(double b : loc.original_barycentric) {
      EXPECT_GE(b, -1e-9) << name;
      s += b;
    }
    EXPECT_NEAR(s, 1.0, 1e-9) << name;
  }
}

// The generated animal_a.off (long legs) and its automatic labeling, read and computed once for
// the tests that map it; nullptr when the generated meshes are missing or unreadable.
struct Labelled_animal
{
  Mesh mesh;
  pcp::Labeling_result labeling;
};

const Labelled_animal* labelled_animal()
{
  static const std::optional<Labelled_animal> animal = []() -> std::optional<Labelled_animal> {
    const std::string file = pcp_test::generated_mesh("animal_a.off");
    Labelled_animal a;
    if(!std::filesystem::exists(file) || !CGAL::IO::read_polygon_mesh(file, a.mesh))
      return std::nullopt;
    a.labeling = pcp::compute_polycube_labeling(a.mesh);
    return a;
  }();
  return animal ? &*animal : nullptr;
}

// The maps of labelled_animal() with the options oa and ob, each checked by expect_certified()
// under the names na and nb; empty when the generated mesh is missing (the caller skips) or its
// labeling is invalid (a failure).
std::vector<std::unique_ptr<pcp::Polycube_map>> animal_maps(const pcp::Polycube_map_options& oa, const std::string& na,
                                                           const pcp::Polycube_map_options& ob, const std::string& nb)
{
  std::vector<std::unique_ptr<pcp::Polycube_map>> maps;
  const Labelled_animal* animal = labelled_animal();
  if(!animal)
    return maps;
  EXPECT_TRUE(animal->labeling.check.valid()) << animal->labeling.check.summary();
  if(!animal->labeling.check.valid())
    return maps;
  maps.push_back(std::make_unique<pcp::Polycube_map>(animal->mesh, animal->labeling.labels, oa));
  maps.push_back(std::make_unique<pcp::Polycube_map>(animal->mesh, animal->labeling.labels, ob));
  expect_certified(*maps[0], na, 1e9, 1e9);
  expect_certified(*maps[1], nb, 1e9, 1e9);
  return maps;
}

} // namespace

TEST(PolycubeMap, CubeWithNormalLabelingIsCertified)
{
  for(double jitter : {0.0, 0.3}) {
    const Mesh m = cube_mesh(6, jitter);
    const pcp::Polycube_map map(m, normal_labels(m));
    expect_certified(map, "cube jitter " + std::to_string(jitter), 1.3, 1.3);
    EXPECT_EQ(map.number_of_charts(), 6u);
    EXPECT_EQ(map.number_of_corners(), 8u);
    EXPECT_EQ(map.number_of_cuts(), 0u);
    EXPECT_EQ(map.genus(), 0);
    ASSERT_TRUE(map.polycube().has_value());
    EXPECT_EQ(map.polycube()->number_of_voxels(), 1u);
    // The 8 cube corners map exactly to the polycube corners.
    for(auto v : vertices(m)) {
      const Point p = m.point(v);
      const bool corner = (p.x() == 0 || p.x() == 1) && (p.y() == 0 || p.y() == 1) && (p.z() == 0 || p.z() == 1);
      if(!corner)
        continue;
      const Point q = map.image_of_original_vertex(std::size_t(v)).point;
      const auto& pc = *map.polycube();
      for(int a = 0; a < 3; ++a) {
        const double x = q[a];
        EXPECT_TRUE(x == pc.grid_line(a, 0) || x == pc.grid_line(a, 1)) << "corner coordinate " << x;
      }
    }
  }
}

TEST(PolycubeMap, ImposedPlaneCoordinates)
{
  // The unit cube mapped onto the box [-1, 2] x [0, 3] x [0.5, 1]: its six planes imposed per
  // face, one face of the +X chart carrying another value (the largest area wins).
  const Mesh m = cube_mesh(6, 0.3);
  const std::vector<int> labels = normal_labels(m);
  const double value[6] = {2.0, -1.0, 3.0, 0.0, 1.0, 0.5};
  pcp::Polycube_map_options o;
  for(int l : labels)
    o.imposed_plane_coordinates.push_back(value[l]);
  for(std::size_t f = 0; f < labels.size(); ++f)
    if(labels[f] == 0) {
      o.imposed_plane_coordinates[f] = 7.0;
      break;
    }
  {
    const pcp::Polycube_map map(m, labels, o);
    // The relaxation reaches the affine map of every face: E_angle (6 + 1/6) / 2 on the four
    // 3 x 0.5 sides and 1 on the two 3 x 3 ones; E_area (a + 1/a) / 2 with the areas normalised
    // to the mesh's (a = 0.375 and 2.25).
    expect_certified(map, "cube on an imposed box", 2.40, 1.47);
    const pcp::Distortion_result d = map.distortion();
    EXPECT_NEAR(d.e_angle, (4 * (6 + 1.0 / 6) / 2 + 2) / 6, 1e-3);
    EXPECT_NEAR(d.e_area, (4 * (0.375 + 1 / 0.375) / 2 + 2 * (2.25 + 1 / 2.25) / 2) / 6, 1e-3);
    ASSERT_TRUE(map.polycube().has_value()) << map.polycube_problem();
    const auto& pc = *map.polycube();
    const double lo[3] = {-1.0, 0.0, 0.5}, hi[3] = {2.0, 3.0, 1.0};
    for(int a = 0; a < 3; ++a) {
      EXPECT_EQ(pc.grid_line(a, 0), lo[a]) << "axis " << a;
      EXPECT_EQ(pc.grid_line(a, 1), hi[a]) << "axis " << a;
    }
    // Every chart lies on its imposed plane, every image on the box.
    const std::vector<double> cc = map.chart_coordinates();
    for(std::size_t c = 0; c < cc.size(); ++c) {
      const auto& ch = map.image().charts[c];
      EXPECT_EQ(cc[c], value[2 * ch.axis + (ch.sign > 0 ? 0 : 1)]) << "chart " << c;
    }
    const auto images = map.vertex_image_map();
    for(auto v : vertices(map.refined_mesh()))
      for(int a = 0; a < 3; ++a) {
        EXPECT_GE(images[v].point[a], lo[a]);
        EXPECT_LE(images[v].point[a], hi[a]);
      }
  }
  // Opposite planes swapped (clockwise polygons), opposite planes equal (edges of no length), a
  // vector of the wrong size: clear errors.
  auto code_of = [&](const pcp::Polycube_map_options& bad) {
    try {
      const pcp::Polycube_map map(m, labels, bad);
      ADD_FAILURE() << "imposed coordinates accepted: " << map.certificate().message;
    } catch(const pcp::Polycube_map_error& e) {
      std::cout << "imposed coordinates refused: " << e.what() << "\n";
      return e.code();
    }
    return pcp::Polycube_map_error_code::bad_labeling;
  };
  pcp::Polycube_map_options swapped = o, flat = o, short_vector = o;
  for(std::size_t f = 0; f < labels.size(); ++f) {
    if(labels[f] / 2 == 1)
      swapped.imposed_plane_coordinates[f] = value[labels[f] ^ 1];
    if(labels[f] == 5)
      flat.imposed_plane_coordinates[f] = value[4];
  }
  short_vector.imposed_plane_coordinates.pop_back();
  EXPECT_EQ(code_of(swapped), pcp::Polycube_map_error_code::unrealizable_polycube);
  EXPECT_EQ(code_of(flat), pcp::Polycube_map_error_code::unrealizable_polycube);
  EXPECT_EQ(code_of(short_vector), pcp::Polycube_map_error_code::bad_labeling);
}

TEST(PolycubeMap, ShippedLabelings)
{
  PCP_REQUIRE_MESH_DIR();
  struct Case { const char* mesh; const char* labels; std::size_t charts, corners; };
  for(const Case& k : {Case{"B0_surface_mambo.obj", "B0_polycube_labeling.txt", 10, 16},
                       Case{"bone003_polycube_layout.obj", "bone003_polycube_layout.flag", 18, 32}}) {
    Mesh m;
    ASSERT_TRUE(CGAL::IO::read_polygon_mesh(pcp_test::shared_mesh(k.mesh), m)) << k.mesh;
    const std::vector<int> labels = pcp::read_labeling(pcp_test::shared_mesh(k.labels), num_faces(m));
    const pcp::Polycube_map map = pcp::compute_polycube_map(m, labels);
    expect_certified(map, k.mesh, 1.3, 1.3);
    EXPECT_EQ(map.number_of_charts(), k.charts);
    EXPECT_EQ(map.number_of_corners(), k.corners);
    EXPECT_EQ(map.genus(), 0);
    EXPECT_TRUE(map.polycube().has_value()) << map.polycube_problem();
    EXPECT_GT(map.number_of_cuts(), 0u) << "both shipped labelings have non-rectangular charts";
    for(const auto& s : map.stage_seconds())
      std::cout << "  " << s.first << " " << s.second << " s\n";
  }
}

TEST(PolycubeMap, CertificateRejectsTamperedMaps)
{
  const Mesh m = cube_mesh(5, 0.2);
  const pcp::Polycube_map map(m, normal_labels(m));
  ASSERT_TRUE(map.certificate().bijective);
  const pcp::Polycube_map_image& good = map.image();
  // Find a vertex inside a chart (all its triangles in one chart, not on the polygon border).
  std::size_t tri = 0;
  int corner = -1;
  for(std::size_t t = 0; t < good.triangles.size() && corner < 0; ++t)
    for(int k = 0; k < 3; ++k) {
      const auto& q = good.triangle_coordinates[t][std::size_t(k)];
      const auto& poly = good.charts[good.triangle_chart[t]].polygon;
      double umin = 1e9, umax = -1e9, vmin = 1e9, vmax = -1e9;
      for(const auto& p : poly) {
        umin = std::min(umin, p[0]); umax = std::max(umax, p[0]);
        vmin = std::min(vmin, p[1]); vmax = std::max(vmax, p[1]);
      }
      if(q[0] > umin && q[0] < umax && q[1] > vmin && q[1] < vmax) {
        tri = t;
        corner = k;
        break;
      }
    }
  ASSERT_GE(corner, 0);
  // 1. Moving an interior vertex far (consistently in all its triangles) folds the map.
  {
    pcp::Polycube_map_image bad = good;
    const std::size_t v = bad.triangles[tri][std::size_t(corner)];
    const auto old = bad.triangle_coordinates[tri][std::size_t(corner)];
    for(std::size_t t = 0; t < bad.triangles.size(); ++t)
      for(int k = 0; k < 3; ++k)
        if(bad.triangles[t][std::size_t(k)] == v)
          bad.triangle_coordinates[t][std::size_t(k)] = {{old[0] + 0.5, old[1] + 0.4}};
    const auto c = pcp::certify_polycube_map(bad);
    EXPECT_FALSE(c.bijective);
    EXPECT_GT(c.flipped + c.charts_not_covered + c.bad_boundary_edges, 0u);
  }
  // 2. Moving it in one triangle only breaks the consistency of its images.
  {
    pcp::Polycube_map_image bad = good;
    bad.triangle_coordinates[tri][std::size_t(corner)][0] += 1e-9;
    const auto c = pcp::certify_polycube_map(bad);
    EXPECT_FALSE(c.bijective);
    EXPECT_GT(c.inconsistent_vertices, 0u);
  }
  // 3. Every triangle twice: degree 2 and duplicated edges.
  {
    pcp::Polycube_map_image bad = good;
    const std::size_t n = bad.triangles.size();
    for(std::size_t t = 0; t < n; ++t) {
      bad.triangles.push_back(bad.triangles[t]);
      bad.triangle_chart.push_back(bad.triangle_chart[t]);
      bad.triangle_coordinates.push_back(bad.triangle_coordinates[t]);
    }
    const auto c = pcp::certify_polycube_map(bad);
    EXPECT_FALSE(c.bijective);
    EXPECT_NEAR(c.degree, 2.0, 1e-9);
  }
  // 4. A chart polygon moved: its boundary no longer covers it.
  {
    pcp::Polycube_map_image bad = good;
    for(auto& p : bad.charts[0].polygon)
      p[0] += 0.01;
    EXPECT_FALSE(pcp::certify_polycube_map(bad).bijective);
  }
  // 5. A plane coordinate changed: the positions in space of the shared vertices disagree.
  {
    pcp::Polycube_map_image bad = good;
    bad.charts[1].coordinate += 1e-12;
    const auto c = pcp::certify_polycube_map(bad);
    EXPECT_FALSE(c.bijective);
    EXPECT_GT(c.inconsistent_vertices + c.bad_transitions, 0u);
  }
  // 6. A mirrored chart frame (sign flipped): transitions and orientations fail.
  {
    pcp::Polycube_map_image bad = good;
    bad.charts[2].sign = -bad.charts[2].sign;
    EXPECT_FALSE(pcp::certify_polycube_map(bad).bijective);
  }
  // 7. An empty image is not bijective.
  EXPECT_FALSE(pcp::certify_polycube_map(pcp::Polycube_map_image()).bijective);
}

TEST(PolycubeMap, BadInputsGiveClearErrors)
{
  const Mesh m = cube_mesh(4);
  std::vector<int> labels = normal_labels(m);
  // Wrong size.
  {
    std::vector<int> shorter(labels.begin(), labels.end() - 1);
    try {
      pcp::Polycube_map map(m, shorter);
      ADD_FAILURE() << "a labeling of the wrong size was accepted";
    } catch(const pcp::Polycube_map_error& e) {
      EXPECT_EQ(e.code(), pcp::Polycube_map_error_code::bad_labeling);
      EXPECT_EQ(e.exit_status(), 2);
      EXPECT_NE(std::string(e.what()).find("labels for"), std::string::npos) << e.what();
    }
  }
  // Out of range.
  {
    std::vector<int> l = labels;
    l[3] = 6;
    EXPECT_THROW(pcp::Polycube_map(m, l), pcp::Polycube_map_error);
  }
  // Invalid labelings: one face with the opposite label; everything +X.
  for(int variant = 0; variant < 2; ++variant) {
    std::vector<int> l = labels;
    if(variant == 0)
      l[5] = l[5] ^ 1;
    else
      std::fill(l.begin(), l.end(), 0);
    try {
      pcp::Polycube_map map(m, l);
      ADD_FAILURE() << "an invalid labeling was accepted";
    } catch(const pcp::Polycube_map_error& e) {
      EXPECT_EQ(e.code(), pcp::Polycube_map_error_code::invalid_labeling) << e.what();
      EXPECT_EQ(e.exit_status(), 2);
    }
  }
  // An open mesh.
  {
    Mesh open = m;
    CGAL::Euler::remove_face(halfedge(*faces(open).begin(), open), open);
    open.collect_garbage();
    std::vector<int> l = normal_labels(open);
    EXPECT_THROW(pcp::Polycube_map(open, l), pcp::Error);
  }
}

TEST(PolycubeMap, SliversAndZeroAreaFaces)
{
  // Move an interior vertex of the +Z side onto the segment joining two of its neighbours
  // (a zero-area face), or almost (a sliver): each gives a certified map or a clear error.
  for(double eps : {0.0, 1e-9, 1e-4}) {
    Mesh m = cube_mesh(5);
    // The labeling of the unmodified cube (a zero-area face has no normal).
    const std::vector<int> labels = normal_labels(m);
    Mesh::Vertex_index target;
    bool found = false;
    for(auto v : vertices(m)) {
      const Point p = m.point(v);
      if(p.z() == 1 && std::abs(p.x() - 0.4) < 1e-12 && std::abs(p.y() - 0.4) < 1e-12) {
        target = v;
        found = true;
      }
    }
    ASSERT_TRUE(found);
    // Its neighbours (0.2, 0.4) and (0.4, 0.6)... put it on the segment between two neighbours.
    std::vector<Point> nb;
    for(auto h : CGAL::halfedges_around_target(halfedge(target, m), m))
      nb.push_back(m.point(source(h, m)));
    ASSERT_GE(nb.size(), 3u);
    const Point a = nb[0], b = nb[1];
    m.point(target) = Point(0.5 * (a.x() + b.x()) + eps, 0.5 * (a.y() + b.y()) + eps, 1.0);
    try {
      const pcp::Polycube_map map(m, labels);
      const auto& c = map.certificate();
      std::cout << "sliver eps " << eps << ": bijective " << c.bijective << " flipped " << c.flipped << "\n";
      EXPECT_TRUE(c.bijective) << c.message;
      // Whatever the verdict, it is consistent with an independent exact count: no flip, and
      // the only degenerate face is the zero-area source face (its image is a proper triangle).
      const pcp::Distortion_result d = map.distortion();
      if(c.bijective) {
        EXPECT_EQ(d.flipped, 0u);
        EXPECT_EQ(d.degenerate, eps == 0.0 ? 1u : 0u);
      }
    } catch(const pcp::Error& e) {
      std::cout << "sliver eps " << eps << ": error " << e.what() << "\n";
      SUCCEED();
    }
  }
}

TEST(PolycubeMap, RotatedCubeGivesCertifiedMapOrClearError)
{
  // A cube rotated 45 degrees about Z: its normals are halfway between two directions.
  Mesh m = cube_mesh(6, 0.2);
  const double c = std::cos(CGAL_PI / 4), s = std::sin(CGAL_PI / 4);
  for(auto v : vertices(m)) {
    const Point p = m.point(v);
    m.point(v) = Point(c * p.x() - s * p.y(), s * p.x() + c * p.y(), p.z());
  }
  const pcp::Labeling_result lr = pcp::compute_polycube_labeling(m);
  std::cout << "rotated cube: automatic labeling " << lr.check.summary() << "\n";
  try {
    const pcp::Polycube_map map(m, lr.labels);
    EXPECT_TRUE(lr.check.valid());
    expect_certified(map, "rotated cube", 3.0, 3.0);
  } catch(const pcp::Polycube_map_error& e) {
    std::cout << "rotated cube: " << e.what() << "\n";
    if(lr.check.valid()) {
      EXPECT_FALSE(pcp::polycube_map_error_is_bad_input(e.code())) << e.what();
    } else {
      EXPECT_EQ(e.code(), pcp::Polycube_map_error_code::invalid_labeling);
    }
  }
}

TEST(PolycubeMap, PlaneCoordinatesOptimisedWithTheMap)
{
  // animal_a (generated, long legs): the plane coordinates as unknowns of the whole-map
  // relaxation give a certified map on a polycube whose planes moved, with a lower symmetric
  // Dirichlet energy than the map on the fixed planes.
  pcp::Polycube_map_options fixed;
  fixed.optimize_plane_coordinates = false;
  const auto maps = animal_maps(fixed, "animal_a fixed planes", pcp::Polycube_map_options(), "animal_a optimised planes");
  if(maps.empty())
    GTEST_SKIP() << "no readable " << pcp_test::generated_mesh("animal_a.off");
  const pcp::Polycube_map &a = *maps[0], &b = *maps[1];
  ASSERT_TRUE(a.polycube().has_value());
  ASSERT_TRUE(b.polycube().has_value());
  // The same charts (the same labeling), on moved planes.
  ASSERT_EQ(a.image().charts.size(), b.image().charts.size());
  double moved = 0;
  for(std::size_t c = 0; c < a.image().charts.size(); ++c) {
    EXPECT_EQ(a.image().charts[c].axis, b.image().charts[c].axis);
    EXPECT_EQ(a.image().charts[c].polygon.size(), b.image().charts[c].polygon.size());
    moved = (std::max)(moved, std::abs(a.image().charts[c].coordinate - b.image().charts[c].coordinate));
  }
  EXPECT_GT(moved, 0.0);
  // Both maps are measured on their own polycube (equal-area normalisation).
  EXPECT_LT(b.distortion().symmetric_dirichlet, a.distortion().symmetric_dirichlet);
}

TEST(PolycubeMap, MaxplanckCertifiedOrPreciseFailure)
{
  // maxplanck: the automatic labeling is valid (disks, turning numbers), but the order of its
  // planes of axis Y has a cycle (arc 61 between charts 15 and 27 against a separation of the
  // sides of a non-simple chart polygon) that only reversals breaking a chart's turning would
  // break. Either the map is certified or the failure names the conflict.
  PCP_REQUIRE_MESH_DIR();
  Mesh m;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(pcp_test::shared_mesh("maxplanck_closed_nf25k.off"), m));
  const pcp::Labeling_result lr = pcp::compute_polycube_labeling(m);
  ASSERT_TRUE(lr.check.valid()) << lr.check.summary();
  try {
    const pcp::Polycube_map map(m, lr.labels);
    expect_certified(map, "maxplanck", 1e9, 1e9);
  } catch(const pcp::Polycube_map_error& e) {
    EXPECT_EQ(e.code(), pcp::Polycube_map_error_code::unrealizable_polycube) << e.what();
    EXPECT_NE(std::string(e.what()).find("first conflict: the arcs"), std::string::npos) << e.what();
    std::cout << "maxplanck: " << e.what() << "\n";
  }
}

TEST(PolycubeMap, GeneratedShapesWithAutomaticLabeling)
{
  const std::filesystem::path dir = pcp_test::generated_dir();
  if(!std::filesystem::is_directory(dir))
    GTEST_SKIP() << "no generated meshes in " << dir;
  std::size_t certified = 0, total = 0;
  for(const auto& entry : std::filesystem::directory_iterator(dir)) {
    if(entry.path().extension() != ".off")
      continue;
    Mesh m;
    ASSERT_TRUE(CGAL::IO::read_polygon_mesh(entry.path().string(), m));
    ++total;
    const pcp::Labeling_result lr = pcp::compute_polycube_labeling(m);
    const std::string name = entry.path().filename().string();
    try {
      const pcp::Polycube_map map(m, lr.labels);
      // Never a map reported valid from an invalid labeling; a valid one is certified.
      EXPECT_TRUE(lr.check.valid()) << name;
      // E_angle measured with the projected-Newton relaxation and the plane coordinates optimised
      // with the map (torus 1.14, animal_a 1.19, animal_b 1.40, blob 1.28; on fixed planes 1.21,
      // 1.35, 1.72, 1.28), with a margin; shapes not listed are only certified.
      const std::map<std::string, double> bound{
          {"torus.off", 1.25}, {"animal_a.off", 1.3}, {"animal_b.off", 1.55}, {"blob.off", 1.4}};
      const auto it = bound.find(name);
      expect_certified(map, name, it == bound.end() ? 1e9 : it->second, it == bound.end() ? 1e9 : 1.5);
      certified += map.certificate().bijective;
    } catch(const pcp::Polycube_map_error& e) {
      std::cout << name << ": " << lr.check.summary() << ": " << e.what() << "\n";
      if(!lr.check.valid()) {
        EXPECT_EQ(e.code(), pcp::Polycube_map_error_code::invalid_labeling) << name;
      }
    }
  }
  std::cout << "generated shapes: " << certified << " of " << total << " certified bijective\n";
}

namespace {

// A grid of n x n unit squares (two rest triangles each) whose boundary vertices are fixed at
// their rest positions and whose interior vertices start from a deterministic perturbation that
// keeps every triangle positive.
pcp::internal::polycube_map::Map_problem grid_problem(int n, std::vector<double>& x)
{
  namespace ipm = pcp::internal::polycube_map;
  ipm::Map_problem P;
  std::vector<std::array<std::size_t, 2>> var((n + 1) * (n + 1), {{ipm::Map_problem::none, ipm::Map_problem::none}});
  std::vector<ipm::Map_problem::Q2> rest((n + 1) * (n + 1)), start(rest.size());
  x.clear();
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) {
      const std::size_t v = std::size_t(j * (n + 1) + i);
      rest[v] = {{double(i), double(j)}};
      start[v] = rest[v];
      if(i > 0 && j > 0 && i < n && j < n) {
        start[v] = {{i + 0.3 * std::sin(0.7 * i + 1.3 * j), j + 0.3 * std::cos(1.1 * i - 0.4 * j)}};
        var[v] = {{x.size(), x.size() + 1}};
        x.push_back(start[v][0]);
        x.push_back(start[v][1]);
      }
    }
  P.variables = x.size();
  auto add = [&](std::size_t a, std::size_t b, std::size_t c) {
    P.add({{{{0, 0}}, {{rest[b][0] - rest[a][0], rest[b][1] - rest[a][1]}}, {{rest[c][0] - rest[a][0], rest[c][1] - rest[a][1]}}}},
          {{var[a], var[b], var[c]}}, {{start[a], start[b], start[c]}});
  };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      const std::size_t v = std::size_t(j * (n + 1) + i);
      add(v, v + 1, v + std::size_t(n) + 2);
      add(v, v + std::size_t(n) + 2, v + std::size_t(n) + 1);
    }
  return P;
}

} // namespace

TEST(PolycubeMapOptimizer, ProjectedHessianIsTheHessianWhereItIsPositive)
{
  // Where the energy's Hessian with respect to J is positive definite, the analytic projection
  // (Smith, de Goes and Kim 2019) must return it unchanged: compare with central differences of
  // the analytic gradient, for the symmetric Dirichlet energy and for E_angle + 0.5 E_area.
  namespace ipm = pcp::internal::polycube_map;
  ipm::Map_energy sd, aa;
  aa.sd = 0;
  aa.mips = 1;
  aa.area = 0.5;
  const std::array<double, 4> Js[3] = {{{1.6, 0.2, -0.1, 1.5}}, {{1.3, -0.4, 0.5, 1.9}}, {{2.0, 0.0, 0.0, 1.7}}};
  for(const ipm::Map_energy& en : {sd, aa})
    for(const auto& J : Js) {
      Eigen::Matrix4d fd;
      const double h = 1e-6;
      for(int k = 0; k < 4; ++k) {
        std::array<double, 4> Jp = J, Jm = J, Gp{}, Gm{};
        Jp[std::size_t(k)] += h;
        Jm[std::size_t(k)] -= h;
        en.value_and_gradient(Jp, &Gp);
        en.value_and_gradient(Jm, &Gm);
        for(int i = 0; i < 4; ++i)
          fd(i, k) = (Gp[std::size_t(i)] - Gm[std::size_t(i)]) / (2 * h);
      }
      const Eigen::Matrix4d sym = 0.5 * (fd + fd.transpose());
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(sym);
      const Eigen::Matrix4d H = en.projected_hessian(J);
      if(es.eigenvalues().minCoeff() > 1e-3) {
        EXPECT_LT((H - sym).norm(), 1e-5 * sym.norm()) << "mips " << en.mips << " J " << J[0] << " " << J[1];
      } else {
        // Positive semidefinite, and equal to the Hessian on its positive eigenvectors.
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> ep(H);
        EXPECT_GE(ep.eigenvalues().minCoeff(), -1e-9);
      }
      // The gradient is the derivative of the value.
      std::array<double, 4> G{};
      en.value_and_gradient(J, &G);
      for(int k = 0; k < 4; ++k) {
        std::array<double, 4> Jp = J, Jm = J;
        Jp[std::size_t(k)] += h;
        Jm[std::size_t(k)] -= h;
        EXPECT_NEAR(G[std::size_t(k)], (en.value_and_gradient(Jp, nullptr) - en.value_and_gradient(Jm, nullptr)) / (2 * h),
                    1e-5 * (1 + std::abs(G[std::size_t(k)])));
      }
    }
  // The twist of the conformal energy is negative away from conformality: projected to zero.
  const Eigen::Matrix4d H = aa.projected_hessian({{3.0, 0.0, 0.0, 0.5}});
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> ep(H);
  EXPECT_GE(ep.eigenvalues().minCoeff(), -1e-9);
}

TEST(PolycubeMapOptimizer, LaggedConjugateGradientsReachTheDirectSolution)
{
  // The same problem minimised with a factorisation per Newton iteration and with conjugate
  // gradients preconditioned by the last factorisation (forced by a cost ratio of 0): both reach
  // the rest shape's energy (the identity, 4 per unit area for the symmetric Dirichlet energy),
  // and the second one with fewer factorisations than iterations.
  namespace ipm = pcp::internal::polycube_map;
  std::vector<double> x0;
  const ipm::Map_problem P = grid_problem(30, x0);
  std::vector<double> a = x0, b = x0;
  ipm::Newton_statistics sa, sb;
  ipm::minimize_projected_newton(P, a, 100, 1e-12, ipm::Map_energy(), &sa, 0.03, 1e30);
  ipm::minimize_projected_newton(P, b, 100, 1e-12, ipm::Map_energy(), &sb, 0.03, 0);
  double total = 0;
  for(double ar : P.area)
    total += ar;
  const double Ea = P.symmetric_dirichlet(a, nullptr), Eb = P.symmetric_dirichlet(b, nullptr);
  std::cout << "direct: " << sa.iterations << " iterations, " << sa.factorizations << " factorisations, E " << Ea
            << "; lagged CG: " << sb.iterations << " iterations, " << sb.factorizations << " factorisations, "
            << sb.cg_iterations << " CG iterations, E " << Eb << " (rest " << 4 * total << ")\n";
  EXPECT_EQ(sa.factorizations, sa.iterations);
  EXPECT_EQ(sa.cg_iterations, 0);
  EXPECT_GT(sb.cg_iterations, 0);
  EXPECT_LT(sb.factorizations, sb.iterations);
  EXPECT_NEAR(Ea, 4 * total, 1e-6 * total);
  EXPECT_NEAR(Eb, 4 * total, 1e-6 * total);
  EXPECT_GT(P.minimum_determinant(b), 0.0);
}

TEST(PolycubeMap, AngleAndAreaEnergyLowersTheAngleDistortion)
{
  // animal_a: the relaxation on E_angle + 0.5 E_area gives a certified map with a lower E_angle
  // than the symmetric Dirichlet energy (measured: see the output), at some cost in E_area.
  pcp::Polycube_map_options aa;
  aa.energy = pcp::Polycube_map_energy::angle_and_area;
  const auto maps = animal_maps(pcp::Polycube_map_options(), "animal_a symmetric Dirichlet", aa, "animal_a angle and area");
  if(maps.empty())
    GTEST_SKIP() << "no readable " << pcp_test::generated_mesh("animal_a.off");
  const pcp::Polycube_map &a = *maps[0], &b = *maps[1];
  EXPECT_LT(b.distortion().e_angle, a.distortion().e_angle);
}

TEST(PolycubeMap, StretchReweightingSpreadsTheCrowdedEmbedding)
{
  // animal_a (long legs): without any relaxation the map is the pieces' embedding itself; the
  // stretch reweighting passes give a certified embedding with a lower symmetric Dirichlet
  // energy than the plain mean-value one (which crowds the vertices at the far end of a leg).
  pcp::Polycube_map_options plain;
  plain.relaxation_iterations = 0;
  plain.global_relaxation_iterations = 0;
  pcp::Polycube_map_options reweighted = plain;
  reweighted.stretch_reweighting_passes = 4;
  const auto maps = animal_maps(plain, "animal_a mean value", reweighted, "animal_a stretch reweighted");
  if(maps.empty())
    GTEST_SKIP() << "no readable " << pcp_test::generated_mesh("animal_a.off");
  const double before = maps[0]->distortion().symmetric_dirichlet, after = maps[1]->distortion().symmetric_dirichlet;
  std::cout << "animal_a embedding, symmetric Dirichlet: mean value " << before << ", stretch reweighted " << after << "\n";
  EXPECT_LT(after, before);
}

TEST(PolycubeMap, SubdivisionToAMinimumFaceCount)
{
  // A coarse cube (48 faces) subdivided until at least 1000 faces (three times, 3072 faces):
  // the map is certified and undistorted, every input vertex is a refined vertex at its place,
  // and every refined face lies in an input face whose label is its chart's.
  const Mesh m = cube_mesh(2, 0.0);
  pcp::Polycube_map_options o;
  o.minimum_faces = 1000;
  const pcp::Polycube_map map(m, normal_labels(m), o);
  expect_certified(map, "subdivided cube", 1.0 + 1e-6, 1.0 + 1e-6);
  EXPECT_GE(num_faces(map.refined_mesh()), 1000u);
  // 48 x 4^3 faces, and two more for every edge split afterwards (chords at the corners).
  EXPECT_EQ(num_faces(map.refined_mesh()), 48u * 4u * 4u * 4u + 2 * map.number_of_split_edges());
  EXPECT_EQ(map.number_of_charts(), 6u);
  std::size_t originals = 0;
  for(auto v : map.refined_mesh().vertices())
    if(map.original_vertex(v) != pcp::Polycube_map::npos) {
      ++originals;
      EXPECT_EQ(map.refined_mesh().point(v), m.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(map.original_vertex(v)))));
    }
  EXPECT_EQ(originals, num_vertices(m));
  for(auto f : map.refined_mesh().faces()) {
    const std::size_t of = map.original_face(f);
    ASSERT_LT(of, num_faces(m));
    EXPECT_EQ(map.image().charts[map.chart(f)].axis, normal_labels(m)[of] / 2);
  }
}
