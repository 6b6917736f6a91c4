// The generated meshes (build/generated_meshes, written by examples/generate_meshes): each is a
// closed, oriented, manifold, connected triangle surface of the intended genus, without
// degenerate faces or self-intersections, lying on its implicit surface, and regenerating it
// in this process gives the same file byte for byte. Also the errors of Implicit_shapes.h.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "test_support.h"

#include <CGAL/Polycube_cross_param/Implicit_shapes.h>

#include <CGAL/IO/OFF.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace PCP = CGAL::Polycube_cross_param;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = PCP::Implicit_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

namespace {

struct Expected
{
  std::string name;
  int genus;
  std::size_t min_faces, max_faces;
};

// Raw contents of an OFF file, read without any repair.
struct Soup
{
  std::vector<K::Point_3> points;
  std::vector<std::array<std::size_t, 3>> faces;
};

::testing::AssertionResult read_triangle_soup(const std::string& path, Soup& soup)
{
  std::ifstream in(path);
  if(!in)
    return ::testing::AssertionFailure() << "cannot open " << path;
  std::string header;
  std::size_t nv = 0, nf = 0, ne = 0;
  if(!(in >> header >> nv >> nf >> ne) || header != "OFF")
    return ::testing::AssertionFailure() << path << ": not an OFF header";
  soup.points.resize(nv);
  for(K::Point_3& p : soup.points) {
    double x, y, z;
    if(!(in >> x >> y >> z))
      return ::testing::AssertionFailure() << path << ": truncated vertex list";
    p = K::Point_3(x, y, z);
  }
  soup.faces.resize(nf);
  for(auto& f : soup.faces) {
    int k = 0;
    if(!(in >> k >> f[0] >> f[1] >> f[2]) || k != 3)
      return ::testing::AssertionFailure() << path << ": truncated or non-triangle face";
  }
  return ::testing::AssertionSuccess();
}

std::string file_contents(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The same writer settings as examples/generate_meshes.cpp.
std::string off_string(const Mesh& mesh)
{
  std::ostringstream os;
  CGAL::IO::write_OFF(os, mesh, CGAL::parameters::stream_precision(17));
  return os.str();
}

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i)
{
  while(parent[i] != i)
    i = parent[i] = parent[parent[i]];
  return i;
}

class Generated_mesh : public ::testing::TestWithParam<Expected>
{};

// Defects of a triangle soup read from a file (no CGAL reader that could repair it), empty for a
// closed, oriented, manifold, connected surface of genus `genus`: every edge used once in each
// direction (closed, oriented, edge-manifold), each vertex umbrella one cycle (vertex-manifold),
// one component, Euler characteristic 2 - 2g, no two vertices at one point, no collinear face
// (exact predicate), positive volume (outward normals).
std::vector<std::string> surface_defects(const Soup& soup, int genus)
{
  std::vector<std::string> defects;
  const std::size_t nv = soup.points.size(), nf = soup.faces.size();
  std::map<std::pair<std::size_t, std::size_t>, int> directed;
  std::vector<std::map<std::size_t, std::size_t>> link(nv); // umbrella of v: b -> c per face (v, b, c)
  std::size_t collinear = 0;
  for(const auto& f : soup.faces) {
    if(f[0] >= nv || f[1] >= nv || f[2] >= nv || f[0] == f[1] || f[1] == f[2] || f[2] == f[0]) {
      defects.push_back("a face with a bad or repeated vertex index");
      return defects;
    }
    if(CGAL::collinear(soup.points[f[0]], soup.points[f[1]], soup.points[f[2]]))
      ++collinear;
    for(int i = 0; i < 3; ++i) {
      ++directed[{f[i], f[(i + 1) % 3]}];
      link[f[i]][f[(i + 1) % 3]] = f[(i + 2) % 3];
    }
  }
  if(collinear > 0)
    defects.push_back(std::to_string(collinear) + " degenerate (collinear) faces");

  std::size_t bad_edges = 0;
  for(const auto& [edge, count] : directed) {
    const auto opposite = directed.find({edge.second, edge.first});
    if(count != 1 || opposite == directed.end() || opposite->second != 1)
      ++bad_edges;
  }
  if(bad_edges > 0)
    defects.push_back(std::to_string(bad_edges) + " half-edges not matched by one opposite half-edge");

  std::size_t bad_umbrellas = 0;
  for(std::size_t v = 0; v < nv; ++v) {
    if(link[v].size() < 3) {
      ++bad_umbrellas;
      continue;
    }
    // Walk the link from one neighbour; a manifold vertex returns after visiting all its faces.
    const std::size_t start = link[v].begin()->first;
    std::size_t cur = start, steps = 0;
    do {
      auto it = link[v].find(cur);
      if(it == link[v].end())
        break;
      cur = it->second;
      ++steps;
    } while(cur != start && steps <= link[v].size());
    if(cur != start || steps != link[v].size())
      ++bad_umbrellas;
  }
  if(bad_umbrellas > 0)
    defects.push_back(std::to_string(bad_umbrellas) + " vertices whose faces do not form one disk");

  const std::set<K::Point_3> distinct(soup.points.begin(), soup.points.end());
  if(distinct.size() != nv)
    defects.push_back(std::to_string(nv - distinct.size()) + " vertices at the same point as another");

  std::vector<std::size_t> parent(nv);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  for(const auto& f : soup.faces)
    for(int i = 0; i < 3; ++i)
      parent[find_root(parent, f[i])] = find_root(parent, f[(i + 1) % 3]);
  std::size_t components = 0;
  for(std::size_t v = 0; v < nv; ++v)
    components += (find_root(parent, v) == v) ? 1 : 0;
  if(components != 1)
    defects.push_back(std::to_string(components) + " connected components (isolated vertices count)");

  const long long chi = static_cast<long long>(nv) - static_cast<long long>(directed.size() / 2) +
                        static_cast<long long>(nf);
  if(chi != 2 - 2 * genus)
    defects.push_back("Euler characteristic " + std::to_string(chi) + ", genus " + std::to_string(genus) +
                      " needs " + std::to_string(2 - 2 * genus));

  double six_volume = 0.;
  for(const auto& f : soup.faces)
    six_volume += CGAL::scalar_product(soup.points[f[0]] - CGAL::ORIGIN,
                                       CGAL::cross_product(soup.points[f[1]] - CGAL::ORIGIN,
                                                           soup.points[f[2]] - CGAL::ORIGIN));
  if(!(six_volume > 0.))
    defects.push_back("non-positive volume: faces not oriented outward");
  return defects;
}

std::string join(const std::vector<std::string>& v)
{
  std::string s;
  for(const std::string& x : v)
    s += x + "; ";
  return s;
}

} // namespace

TEST_P(Generated_mesh, IsClosedOrientedManifoldOfIntendedGenus)
{
  const Expected& e = GetParam();
  Soup soup;
  ASSERT_TRUE(read_triangle_soup(pcp_test::generated_mesh(e.name + ".off"), soup));
  EXPECT_GE(soup.faces.size(), e.min_faces);
  EXPECT_LE(soup.faces.size(), e.max_faces);
  const std::vector<std::string> defects = surface_defects(soup, e.genus);
  EXPECT_TRUE(defects.empty()) << e.name << ": " << join(defects);
}

// The checker itself finds each defect on small hand-made surfaces.
TEST(Surface_defects, FindsEachDefect)
{
  using P = K::Point_3;
  const Soup tet{{P(0, 0, 0), P(1, 0, 0), P(0, 1, 0), P(0, 0, 1)}, {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}};
  EXPECT_TRUE(surface_defects(tet, 0).empty()) << join(surface_defects(tet, 0));
  EXPECT_EQ(surface_defects(tet, 1).size(), 1u); // wrong genus

  Soup open = tet;
  open.faces.pop_back();
  EXPECT_FALSE(surface_defects(open, 0).empty());

  Soup flipped = tet;
  std::swap(flipped.faces[0][1], flipped.faces[0][2]);
  EXPECT_FALSE(surface_defects(flipped, 0).empty());

  Soup inverted = tet;
  for(auto& f : inverted.faces)
    std::swap(f[1], f[2]);
  EXPECT_EQ(join(surface_defects(inverted, 0)), "non-positive volume: faces not oriented outward; ");

  // Two tetrahedra sharing vertex 0: closed and edge-manifold, but vertex 0 is not a disk.
  Soup bowtie = tet;
  for(const P& p : {P(-1, 0, 0), P(0, -1, 0), P(0, 0, -1)})
    bowtie.points.push_back(p);
  for(std::array<std::size_t, 3> f : {std::array<std::size_t, 3>{0, 4, 5}, {0, 6, 4}, {4, 6, 5}, {0, 5, 6}})
    bowtie.faces.push_back(f);
  const std::string b = join(surface_defects(bowtie, 0));
  EXPECT_NE(b.find("1 vertices whose faces do not form one disk"), std::string::npos) << b;
  EXPECT_EQ(b.find("volume"), std::string::npos) << b;

  Soup twice = tet;
  twice.points.push_back(P(0, 0, 0));
  twice.faces[0][0] = 4;
  EXPECT_FALSE(surface_defects(twice, 0).empty());
}

// Checked with CGAL: a valid closed Surface_mesh without degenerate faces or self-intersections,
// triangles not far from Mesh_3's 30-degree bound, vertices on the implicit surface.
TEST_P(Generated_mesh, IsWellShapedAndOnTheSurface)
{
  const Expected& e = GetParam();
  Mesh mesh;
  ASSERT_TRUE(CGAL::IO::read_OFF(pcp_test::generated_mesh(e.name + ".off"), mesh));
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(mesh));
  EXPECT_TRUE(CGAL::is_closed(mesh));
  EXPECT_TRUE(CGAL::is_triangle_mesh(mesh));
  EXPECT_FALSE(PMP::does_self_intersect(mesh));
  std::size_t degenerate = 0;
  double min_angle = 180.;
  for(auto f : faces(mesh)) {
    if(PMP::is_degenerate_triangle_face(f, mesh))
      ++degenerate;
    auto h = halfedge(f, mesh);
    for(int i = 0; i < 3; ++i, h = next(h, mesh))
      min_angle = (std::min)(min_angle, CGAL::approximate_angle(mesh.point(source(h, mesh)),
                                                                mesh.point(target(h, mesh)),
                                                                mesh.point(target(next(h, mesh), mesh))));
  }
  EXPECT_EQ(degenerate, 0u);
  EXPECT_GT(min_angle, 25.); // Mesh_3 guarantees 30 degrees when it terminates

  const PCP::Implicit_shape shape = PCP::implicit_shape(e.name);
  double max_value = 0.;
  for(auto v : vertices(mesh)) {
    max_value = (std::max)(max_value, std::abs(shape.function(mesh.point(v))));
    EXPECT_LT(std::sqrt(CGAL::squared_distance(mesh.point(v), shape.center)), shape.radius);
  }
  EXPECT_LT(max_value, 1e-3) << "a vertex is off the implicit surface";
  std::cout << e.name << ": min angle " << min_angle << " deg, max |f(v)| " << max_value << "\n";
}

// Determinism: meshing again here (in another process than the build, after other shapes were
// meshed) writes the same bytes as the file.
TEST_P(Generated_mesh, RegeneratesIdentically)
{
  const Expected& e = GetParam();
  const std::string file = file_contents(pcp_test::generated_mesh(e.name + ".off"));
  ASSERT_FALSE(file.empty());
  Mesh mesh;
  PCP::make_implicit_shape_mesh(PCP::implicit_shape(e.name), mesh);
  const std::string again = off_string(mesh);
  EXPECT_EQ(again.size(), file.size());
  EXPECT_TRUE(again == file) << "regenerated " << e.name << " differs from the file";
}

INSTANTIATE_TEST_SUITE_P(Shapes, Generated_mesh,
                         ::testing::Values(Expected{"animal_b", 0, 4000, 15000},
                                           Expected{"animal_a", 0, 4000, 15000},
                                           Expected{"tanglecube", 5, 3000, 20000},
                                           Expected{"genus2", 2, 2000, 15000},
                                           Expected{"torus", 1, 1000, 10000},
                                           Expected{"blob", 0, 1000, 10000}),
                         [](const ::testing::TestParamInfo<Expected>& info) { return info.param.name; });

TEST(Implicit_shapes, NamesAndLookup)
{
  const std::vector<PCP::Implicit_shape> shapes = PCP::implicit_shapes();
  const std::vector<std::string> names{"blob", "torus", "genus2", "tanglecube", "animal_a", "animal_b"};
  const std::vector<int> genera{0, 1, 2, 5, 0, 0};
  ASSERT_EQ(shapes.size(), names.size());
  for(std::size_t i = 0; i < shapes.size(); ++i) {
    EXPECT_EQ(shapes[i].name, names[i]);
    EXPECT_EQ(shapes[i].genus, genera[i]);
    EXPECT_EQ(PCP::implicit_shape(names[i]).name, names[i]);
  }
  try {
    PCP::implicit_shape("cow");
    ADD_FAILURE() << "no exception for an unknown name";
  } catch(const PCP::Implicit_mesh_error& err) {
    EXPECT_EQ(err.code(), PCP::Implicit_mesh_error_code::unknown_shape);
    EXPECT_EQ(err.kind(), PCP::Failure_kind::bad_input);
    EXPECT_NE(std::string(err.what()).find("cow"), std::string::npos);
  }
}

TEST(Implicit_shapes, FunctionSigns)
{
  using P = K::Point_3;
  EXPECT_LT(PCP::Torus_function()(P(1, 0, 0)), 0.);
  EXPECT_GT(PCP::Torus_function()(P(0, 0, 0)), 0.);
  EXPECT_NEAR(PCP::Torus_function()(P(1.4, 0, 0)), 0., 1e-12);
  const PCP::Genus2_function g2;
  EXPECT_GT(g2(P(0.85, 0, 0)), 0.);  // the two holes
  EXPECT_GT(g2(P(-0.85, 0, 0)), 0.);
  EXPECT_LT(g2(P(0, 0, 0.6)), 0.);   // the merged middle
  EXPECT_LT(g2(P(1.85, 0, 0)), 0.);
  const PCP::Tanglecube_function t;
  EXPECT_GT(t(P(0, 0, 0)), 0.);       // central cavity, open to the outside
  EXPECT_LT(t(P(1.5, 1.5, 1.5)), 0.); // a corner lobe
  EXPECT_LT(PCP::Blob_function()(P(0, 0, 0)), 0.);
  EXPECT_GT(PCP::Blob_function()(P(1.3, 0, 0)), 0.);
  for(const char* name : {"animal_a", "animal_b"}) {
    const PCP::Implicit_shape s = PCP::implicit_shape(name);
    SCOPED_TRACE(name);
    const auto& f = *s.function.target<PCP::Smooth_union_function>();
    ASSERT_EQ(f.capsules().size(), 6u); // four legs, neck, head
    ASSERT_EQ(f.ellipsoids().size(), 1u);
    const P body = f.ellipsoids()[0].center;
    EXPECT_LT(s.function(body), 0.);
    EXPECT_GT(s.function(P(0, 0.2, 0)), 0.);               // under the belly, between the legs
    for(int i = 0; i < 4; ++i) {
      const PCP::Capsule& leg = f.capsules()[i];
      EXPECT_EQ(leg.a.x(), leg.b.x()); // vertical
      EXPECT_EQ(leg.a.z(), leg.b.z());
      EXPECT_LT(s.function(P(leg.b.x(), 0.3, leg.b.z())), 0.);
      EXPECT_GT(s.function(P(0, 0.3, leg.b.z())), 0.); // left and right legs apart
      EXPECT_GT(s.function(P(leg.b.x(), 0.3, 0)), 0.); // front and back legs apart
    }
    EXPECT_GT(f.capsules()[5].b.z(), body.z()); // the head is at the front (+z)
    EXPECT_GT(f.capsules()[5].b.y(), body.y()); // and above the body
  }
}

TEST(Implicit_shapes, ErrorsHaveDistinctMessagesAndKinds)
{
  using C = PCP::Implicit_mesh_error_code;
  const std::vector<C> codes{C::unknown_shape, C::invalid_options, C::surface_outside_bounding_sphere,
                             C::not_a_closed_manifold, C::wrong_topology};
  std::set<std::string> messages;
  for(C c : codes) {
    const std::string m = PCP::implicit_mesh_error_message(c);
    EXPECT_FALSE(m.empty());
    EXPECT_NE(m, "unknown implicit meshing error");
    messages.insert(m);
    const PCP::Implicit_mesh_error err(c, "detail");
    EXPECT_EQ(err.code(), c);
    const bool bad_input = c == C::unknown_shape || c == C::invalid_options || c == C::surface_outside_bounding_sphere;
    EXPECT_EQ(err.exit_status(), bad_input ? 2 : 3);
  }
  EXPECT_EQ(messages.size(), codes.size());
}

namespace {
PCP::Implicit_mesh_error_code meshing_error(const PCP::Implicit_shape& shape, const PCP::Implicit_mesh_options& o)
{
  Mesh mesh;
  try {
    PCP::make_implicit_shape_mesh(shape, mesh, o);
  } catch(const PCP::Implicit_mesh_error& err) {
    return err.code();
  }
  return PCP::Implicit_mesh_error_code(0);
}
} // namespace

TEST(Implicit_shapes, MeshingRejectsBadInput)
{
  using C = PCP::Implicit_mesh_error_code;
  PCP::Implicit_mesh_options o;
  o.facet_angle = 40.;
  EXPECT_EQ(meshing_error(PCP::torus_shape(), o), C::invalid_options);
  o = PCP::Implicit_mesh_options();
  o.facet_size = -1.;
  EXPECT_EQ(meshing_error(PCP::torus_shape(), o), C::invalid_options);
  PCP::Implicit_shape s = PCP::torus_shape();
  s.function = nullptr;
  EXPECT_EQ(meshing_error(s, PCP::Implicit_mesh_options()), C::invalid_options);

  s = PCP::torus_shape();
  s.radius = 1.2; // cuts the tube
  EXPECT_EQ(meshing_error(s, PCP::Implicit_mesh_options()), C::surface_outside_bounding_sphere);

  s = PCP::torus_shape();
  s.genus = 0; // claims the wrong genus
  EXPECT_EQ(meshing_error(s, PCP::Implicit_mesh_options()), C::wrong_topology);
  o = PCP::Implicit_mesh_options();
  o.check_topology = false;
  Mesh mesh;
  EXPECT_NO_THROW(PCP::make_implicit_shape_mesh(s, mesh, o));
  EXPECT_EQ(num_vertices(mesh) - num_edges(mesh) + num_faces(mesh), 0u);
}

TEST(Implicit_shapes, SeedAndSizeChangeTheMesh)
{
  // The options are really used: another size or seed gives another mesh, the same options the
  // same one.
  Mesh a, b, c;
  PCP::Implicit_mesh_options o;
  PCP::make_implicit_shape_mesh(PCP::blob_shape(), a, o);
  PCP::make_implicit_shape_mesh(PCP::blob_shape(), b, o);
  EXPECT_TRUE(off_string(a) == off_string(b));
  o.facet_size = 2. * PCP::blob_shape().facet_size;
  PCP::make_implicit_shape_mesh(PCP::blob_shape(), c, o);
  EXPECT_LT(num_faces(c), num_faces(a));
  EXPECT_TRUE(CGAL::is_closed(c));
  // Another seed draws other initial points: another mesh of the same surface.
  Mesh d;
  o = PCP::Implicit_mesh_options();
  o.seed = 7;
  PCP::make_implicit_shape_mesh(PCP::torus_shape(), d, o);
  Mesh t;
  PCP::make_implicit_shape_mesh(PCP::torus_shape(), t);
  EXPECT_FALSE(off_string(d) == off_string(t));
  EXPECT_EQ(num_vertices(d) - num_edges(d) + num_faces(d), 0u);
}
