// Distortion metrics (ALGORITHM.md section 8) on analytic maps and on real meshes.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Distortion_metrics.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include "test_support.h"

#include <cmath>
#include <functional>
#include <random>

namespace pcp = CGAL::Polycube_cross_param;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Point_2 = K::Point_2;
using Mesh = CGAL::Surface_mesh<Point>;
using Vertex = Mesh::Vertex_index;

namespace {

// A planar n x n grid of the unit square (z = 0), two triangles per cell, counterclockwise seen from +z.
Mesh planar_grid(int n)
{
  Mesh m;
  std::vector<Vertex> v;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i)
      v.push_back(m.add_vertex(Point(double(i) / n, double(j) / n + 0.01 * ((i * 7 + j * 3) % 5), 0)));
  auto id = [n](int i, int j) { return std::size_t(j * (n + 1) + i); };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      m.add_face(v[id(i, j)], v[id(i + 1, j)], v[id(i + 1, j + 1)]);
      m.add_face(v[id(i, j)], v[id(i + 1, j + 1)], v[id(i, j + 1)]);
    }
  return m;
}

Mesh closed_mesh()
{
  Mesh m;
  CGAL::make_icosahedron(m, Point(0.3, -0.2, 0.1), 2.0);
  return m;
}

// The image of every vertex under f, as a property map.
template <class F>
auto mapped_points(const Mesh& m, F f)
{
  using Img = decltype(f(Point()));
  std::vector<Img> img(num_vertices(m));
  for(Vertex v : vertices(m))
    img[v.idx()] = f(m.point(v));
  return img;
}

template <class Img>
struct Index_map
{
  using key_type = Vertex;
  using value_type = Img;
  using reference = const Img&;
  using category = boost::readable_property_map_tag;
  const std::vector<Img>* v;
  friend reference get(const Index_map& m, Vertex k) { return (*m.v)[k.idx()]; }
};
template <class Img>
Index_map<Img> as_map(const std::vector<Img>& v) { return Index_map<Img>{&v}; }

struct Face_map
{
  using key_type = Mesh::Face_index;
  using value_type = K::Vector_3;
  using reference = const K::Vector_3&;
  using category = boost::readable_property_map_tag;
  const std::vector<K::Vector_3>* v;
  friend reference get(const Face_map& fm, key_type f) { return (*fm.v)[f.idx()]; }
};

pcp::Distortion_options no_normalization()
{
  pcp::Distortion_options o;
  o.equal_area_normalization = false;
  return o;
}

void expect_all(const pcp::Distortion_result& r, double area, double angle, double l2, double sd, double tol = 1e-12)
{
  EXPECT_NEAR(r.e_area, area, tol);
  EXPECT_NEAR(r.e_angle, angle, tol);
  EXPECT_NEAR(r.l2_stretch, l2, tol);
  EXPECT_NEAR(r.l2_efficiency, 1.0 / l2, tol);
  EXPECT_NEAR(r.symmetric_dirichlet, sd, tol);
}

} // namespace

TEST(Distortion, IdentityIsOneEverywhere)
{
  for(const Mesh& m : {closed_mesh(), planar_grid(6)}) {
    const auto img = mapped_points(m, [](const Point& p) { return p; });
    pcp::Distortion_options o;
    o.keep_per_face = true;
    const pcp::Distortion_result r = pcp::distortion_of_map(m, as_map(img), o);
    expect_all(r, 1, 1, 1, 1);
    EXPECT_NEAR(r.linf_stretch, 1, 1e-12);
    EXPECT_EQ(r.flipped, 0u);
    EXPECT_EQ(r.degenerate, 0u);
    EXPECT_EQ(r.faces, num_faces(m));
    ASSERT_EQ(r.per_face.size(), num_faces(m));
    for(const pcp::Face_distortion& f : r.per_face) {
      EXPECT_NEAR(f.sigma1, 1, 1e-12);
      EXPECT_NEAR(f.sigma2, 1, 1e-12);
      EXPECT_NEAR(f.e_angle, 1, 1e-12);
      EXPECT_NEAR(f.e_area, 1, 1e-12);
    }
  }
}

TEST(Distortion, UniformScalingWithoutNormalization)
{
  const Mesh m = closed_mesh();
  const double s2 = std::sqrt(2.0);
  const auto by_sqrt2 = mapped_points(m, [&](const Point& p) { return Point(s2 * p.x(), s2 * p.y(), s2 * p.z()); });
  const pcp::Distortion_result r = pcp::distortion_of_map(m, as_map(by_sqrt2), no_normalization());
  // sigma1 = sigma2 = sqrt(2): e_area = (2 + 1/2)/2, e_angle = 1, L2 = 1/sqrt(2), SD = (2+2+1/2+1/2)/4.
  expect_all(r, 1.25, 1, 1 / s2, 1.25);
  EXPECT_NEAR(r.linf_stretch, 1 / s2, 1e-12);
  EXPECT_NEAR(r.scale, 1, 0);

  const auto by_2 = mapped_points(m, [](const Point& p) { return Point(2 * p.x(), 2 * p.y(), 2 * p.z()); });
  const pcp::Distortion_result r2 = pcp::distortion_of_map(m, as_map(by_2), no_normalization());
  expect_all(r2, 2.125, 1, 0.5, (4 + 4 + 0.25 + 0.25) / 4);
}

TEST(Distortion, UniformScalingWithNormalizationIsIdeal)
{
  const Mesh m = closed_mesh();
  for(double s : {1e-8, 0.5, std::sqrt(2.0), 2.0, 1e8}) {
    const auto img = mapped_points(m, [&](const Point& p) { return Point(s * p.x(), s * p.y() + 3, s * p.z()); });
    const pcp::Distortion_result r = pcp::distortion_of_map(m, as_map(img));
    expect_all(r, 1, 1, 1, 1, 1e-9);
    EXPECT_NEAR(r.scale * s, 1, 1e-9);
  }
}

TEST(Distortion, ShearHasClosedFormValues)
{
  const Mesh m = planar_grid(5);
  for(double k : {0.5, 1.0, 3.0}) {
    // J = [[1, k], [0, 1]]: J^T J has trace 2 + k^2 and determinant 1, so
    // sigma1 = (k + sqrt(k^2 + 4)) / 2 and sigma2 = 1 / sigma1 (derived by hand).
    const double s1 = (k + std::sqrt(k * k + 4)) / 2, s2 = 1 / s1;
    const double e_area = 0.5 * (s1 * s2 + 1 / (s1 * s2));
    const double e_angle = 0.5 * (s1 / s2 + s2 / s1);
    const double l2 = std::sqrt(0.5 * (1 / (s1 * s1) + 1 / (s2 * s2)));
    const double sd = 0.25 * (s1 * s1 + s2 * s2 + 1 / (s1 * s1) + 1 / (s2 * s2));
    EXPECT_NEAR(e_angle, (2 + k * k) / 2, 1e-12); // the hand derivation, checked once more
    const auto planar = mapped_points(m, [&](const Point& p) { return Point_2(p.x() + k * p.y(), p.y()); });
    for(bool normalize : {true, false}) {
      pcp::Distortion_options o;
      o.equal_area_normalization = normalize;
      o.keep_per_face = true;
      const pcp::Distortion_result r = pcp::distortion_of_map(m, as_map(planar), o);
      expect_all(r, e_area, e_angle, l2, sd, 1e-9);
      EXPECT_NEAR(r.linf_stretch, 1 / s2, 1e-9);
      EXPECT_EQ(r.flipped, 0u);
      for(const pcp::Face_distortion& f : r.per_face) {
        EXPECT_NEAR(f.sigma1, s1, 1e-9);
        EXPECT_NEAR(f.sigma2, s2, 1e-9);
      }
    }
    // The same shear in space (the grid stays in the plane z = 0, the image in a tilted plane).
    const auto spatial = mapped_points(m, [&](const Point& p) {
      const double x = p.x() + k * p.y(), y = p.y();
      return Point(x, 0.6 * y, 0.8 * y); // an isometric embedding of the plane
    });
    const pcp::Distortion_result r3 = pcp::distortion_of_map(m, as_map(spatial), no_normalization());
    expect_all(r3, e_area, e_angle, l2, sd, 1e-9);
    // Degener's energy of the shear (not halved, theta = 1): 4 e_angle e_area.
    EXPECT_NEAR(pcp::degener_energy(s1, s2, 1.0), 4 * e_angle * e_area, 1e-12);
  }
  EXPECT_NEAR(pcp::degener_energy(1, 1, 0.5), 2 * std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(pcp::degener_energy(2, 1, 0), 2.5, 1e-15);
  EXPECT_TRUE(std::isinf(pcp::degener_energy(1, 0, 1)));
}

TEST(Distortion, FlippedAndDegenerateTrianglesAreCounted)
{
  // Unit square, triangles (0,1,2) and (0,2,3).
  Mesh m;
  const Vertex a = m.add_vertex(Point(0, 0, 0)), b = m.add_vertex(Point(1, 0, 0)), c = m.add_vertex(Point(1, 1, 0)),
               d = m.add_vertex(Point(0, 1, 0));
  m.add_face(a, b, c);
  m.add_face(a, c, d);
  auto moved = [&](Point where) {
    Mesh t = m;
    t.point(d) = where;
    return t;
  };
  // (0,0), (1,1), (2,1) is clockwise: the second triangle is flipped.
  const pcp::Distortion_result flipped = pcp::distortion_between_meshes(m, moved(Point(2, 1, 0)));
  EXPECT_EQ(flipped.flipped, 1u);
  EXPECT_EQ(flipped.degenerate, 0u);
  // (0,0), (1,1), (2,2) are collinear: degenerate, left out of the means.
  pcp::Distortion_options keep;
  keep.keep_per_face = true;
  const pcp::Distortion_result degenerate = pcp::distortion_between_meshes(m, moved(Point(2, 2, 0)), keep);
  EXPECT_EQ(degenerate.degenerate, 1u);
  EXPECT_EQ(degenerate.flipped, 0u);
  ASSERT_EQ(degenerate.per_face.size(), 2u);
  EXPECT_FALSE(degenerate.per_face[0].degenerate);
  EXPECT_TRUE(degenerate.per_face[1].degenerate);
  EXPECT_NEAR(degenerate.e_angle, 1, 1e-12); // the remaining triangle is mapped isometrically (after scaling)
  // Nearly but not exactly collinear: not degenerate (the decision is exact).
  const pcp::Distortion_result almost = pcp::distortion_between_meshes(m, moved(Point(2, 2 + 1e-15 * 2, 0)));
  EXPECT_EQ(almost.degenerate, 0u);
  EXPECT_EQ(almost.flipped, 0u);

  // Planar images: flipped by exact signed area.
  std::vector<Point_2> img = {Point_2(0, 0), Point_2(1, 0), Point_2(1, 1), Point_2(2, 1)};
  const pcp::Distortion_result p = pcp::distortion_of_map(m, as_map(img));
  EXPECT_EQ(p.flipped, 1u);
  img[3] = Point_2(0.5, 0.5);
  EXPECT_EQ(pcp::distortion_of_map(m, as_map(img)).degenerate, 1u);

  // Against a supplied reference normal: the whole image faces -z, both triangles are flipped.
  std::vector<Point> mirror = {Point(0, 0, 0), Point(1, 0, 0), Point(1, -1, 0), Point(0, -1, 0)};
  std::vector<K::Vector_3> up(2, K::Vector_3(0, 0, 1)), down(2, K::Vector_3(0, 0, -1));
  EXPECT_EQ(pcp::distortion_of_map_with_normals(m, as_map(mirror), Face_map{&up}).flipped, 2u);
  EXPECT_EQ(pcp::distortion_of_map_with_normals(m, as_map(mirror), Face_map{&down}).flipped, 0u);
}

TEST(Distortion, ConnectivityMismatchIsAnError)
{
  const Mesh a = closed_mesh();
  Mesh b = planar_grid(2);
  try {
    pcp::distortion_between_meshes(a, b);
    FAIL() << "no exception";
  } catch(const pcp::Distortion_error& e) {
    EXPECT_EQ(e.code(), pcp::Distortion_error_code::connectivity_mismatch);
    EXPECT_EQ(e.exit_status(), 2);
  }
  EXPECT_NE(pcp::distortion_error_message(pcp::Distortion_error_code::connectivity_mismatch),
            pcp::distortion_error_message(pcp::Distortion_error_code::not_a_triangle));
}

namespace {
Mesh perturbed(const Mesh& m, double amount, unsigned seed)
{
  double mean = 0;
  for(auto e : edges(m))
    mean += std::sqrt(CGAL::squared_distance(m.point(source(e, m)), m.point(target(e, m))));
  mean /= double(num_edges(m));
  Mesh t = m;
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for(Vertex v : vertices(t))
    t.point(v) = t.point(v) + amount * mean * K::Vector_3(u(gen), u(gen), u(gen));
  return t;
}
Mesh scaled(const Mesh& m, double s)
{
  Mesh t = m;
  for(Vertex v : vertices(t))
    t.point(v) = CGAL::ORIGIN + s * (t.point(v) - CGAL::ORIGIN);
  return t;
}
} // namespace

TEST(Distortion, RealMeshesAgainstPerturbedCopiesAndScaleInvariance)
{
  PCP_REQUIRE_MESH_DIR();
  for(const char* name : {"camel_closed_cgal.off", "bunny_libigl.off", "spot.obj"}) {
    Mesh m;
    ASSERT_TRUE(CGAL::IO::read_polygon_mesh(pcp_test::shared_mesh(name), m)) << name;
    const Mesh t = perturbed(m, 0.05, 7);
    const pcp::Distortion_result r = pcp::distortion_between_meshes(m, t);
    std::cout << name << ": E_area " << r.e_area << " E_angle " << r.e_angle << " L2 " << r.l2_stretch
              << " Linf " << r.linf_stretch << " SD " << r.symmetric_dirichlet << " flipped " << r.flipped
              << " degenerate " << r.degenerate << " (" << r.faces << " faces)\n";
    // A small perturbation: close to, and never below, the ideal values.
    EXPECT_GE(r.e_area, 1.0);
    EXPECT_GE(r.e_angle, 1.0);
    EXPECT_GE(r.l2_stretch, 1.0);
    EXPECT_GE(r.symmetric_dirichlet, 1.0);
    EXPECT_LT(r.e_angle, 1.3);
    EXPECT_LT(r.e_area, 1.3);
    EXPECT_GE(r.e_angle, pcp::distortion_between_meshes(m, perturbed(m, 0.01, 7)).e_angle);
    EXPECT_EQ(r.faces, num_faces(m));
    // Mapping a mesh to itself is the identity.
    const pcp::Distortion_result id = pcp::distortion_between_meshes(m, m);
    EXPECT_NEAR(id.e_angle, 1, 1e-9);
    EXPECT_NEAR(id.e_area, 1, 1e-9);
    // Scale invariance: both meshes scaled together (normalization on and off), or the target alone.
    for(double s : {1e-8, 1e8}) {
      const pcp::Distortion_result rs = pcp::distortion_between_meshes(scaled(m, s), scaled(t, s));
      EXPECT_NEAR(rs.e_area / r.e_area, 1, 1e-9) << s;
      EXPECT_NEAR(rs.e_angle / r.e_angle, 1, 1e-9) << s;
      EXPECT_NEAR(rs.l2_stretch / r.l2_stretch, 1, 1e-9) << s;
      EXPECT_NEAR(rs.linf_stretch / r.linf_stretch, 1, 1e-9) << s;
      EXPECT_NEAR(rs.symmetric_dirichlet / r.symmetric_dirichlet, 1, 1e-9) << s;
      EXPECT_EQ(rs.flipped, r.flipped);
      EXPECT_EQ(rs.degenerate, r.degenerate);
      const pcp::Distortion_result raw = pcp::distortion_between_meshes(m, t, no_normalization());
      const pcp::Distortion_result raws = pcp::distortion_between_meshes(scaled(m, s), scaled(t, s), no_normalization());
      EXPECT_NEAR(raws.e_area / raw.e_area, 1, 1e-9) << s;
      const pcp::Distortion_result only_target = pcp::distortion_between_meshes(m, scaled(t, s));
      EXPECT_NEAR(only_target.e_area / r.e_area, 1, 1e-9) << s;
      EXPECT_NEAR(only_target.e_angle / r.e_angle, 1, 1e-9) << s;
    }
  }
}
