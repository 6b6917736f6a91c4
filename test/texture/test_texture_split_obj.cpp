// Splitting a triangle soup on the polycube along squarelet edges, unfolding points, and the
// textured OBJ + MTL + PNG output (written and read back).
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Image_io.h>
#include <CGAL/Polycube_cross_param/Polycube_texture_atlas.h>
#include <CGAL/Polycube_cross_param/Procedural_textures.h>
#include <CGAL/Polycube_cross_param/Squarelet_split.h>
#include <CGAL/Polycube_cross_param/Textured_obj_io.h>

#include "polycube/polycube_corpus.h"
#include "test_support.h"
#include "texture/texture_test_util.h"

#include <fstream>
#include <map>
#include <random>

namespace pcp = CGAL::Polycube_cross_param;
using pcp_test::Atlas;
using pcp_test::face_descriptor;
using pcp_test::Point_3;
using pcp_test::Surface;
using Texture_code = pcp::Texture_error_code;

namespace {

using pcp_test::code_of;

double area2d(const std::array<pcp::Polycube_point, 3>& c)
{
  return 0.5 * ((c[1].s - c[0].s) * (c[2].t - c[0].t) - (c[1].t - c[0].t) * (c[2].s - c[0].s));
}

double dist(const Point_3& a, const Point_3& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

// A coarse triangulation of a unit-grid polycube surface: two triangles per rectangle (the
// paper's polycube faces), across the whole rectangle, oriented outwards.
struct Coarse
{
  std::vector<pcp::Unfolded_triangle> soup;
  std::vector<Point_3> positions;
};

Coarse coarse_triangulation(const Surface& s)
{
  Coarse out;
  std::map<pcp::Cell, std::size_t> id;
  auto vertex = [&](const pcp::Cell& g) {
    auto it = id.find(g);
    if(it != id.end())
      return it->second;
    out.positions.emplace_back(g[0], g[1], g[2]);
    id.emplace(g, out.positions.size() - 1);
    return out.positions.size() - 1;
  };
  for(const Surface::Rectangle& r : s.rectangles()) {
    const Surface::Plane& pl = s.planes()[r.plane];
    const int a = pl.axis, u = (a + 1) % 3, v = (a + 2) % 3;
    face_descriptor ref;
    for(face_descriptor f : r.squarelets) {
      const pcp::Cell g = s.lower_grid_vertex(f);
      if(g[u] == r.lo[0] && g[v] == r.lo[1])
        ref = f;
    }
    const double W = r.hi[0] - r.lo[0], H = r.hi[1] - r.lo[1];
    auto grid = [&](int du, int dv) {
      pcp::Cell g;
      g[a] = pl.level;
      g[u] = du ? r.hi[0] : r.lo[0];
      g[v] = dv ? r.hi[1] : r.lo[1];
      return vertex(g);
    };
    const std::array<std::array<double, 2>, 4> c{{{{0, 0}}, {{W, 0}}, {{W, H}}, {{0, H}}}};
    const std::array<std::size_t, 4> ids{{grid(0, 0), grid(1, 0), grid(1, 1), grid(0, 1)}};
    const std::array<std::array<int, 3>, 2> tris = pl.sign > 0 ? std::array<std::array<int, 3>, 2>{{{{0, 1, 2}}, {{0, 2, 3}}}}
                                                               : std::array<std::array<int, 3>, 2>{{{{0, 2, 1}}, {{0, 3, 2}}}};
    for(const std::array<int, 3>& t : tris) {
      pcp::Unfolded_triangle ut;
      ut.reference = ref;
      for(std::size_t k = 0; k < 3; ++k) {
        ut.vertices[k] = ids[static_cast<std::size_t>(t[k])];
        ut.corners[k] = c[static_cast<std::size_t>(t[k])];
      }
      out.soup.push_back(ut);
    }
  }
  return out;
}

// Invariants of a split soup: corners in their squarelet, each split vertex at one 3D point of
// the polycube; with `positions`, that point is the barycentric combination (planar soups).
void check_split_vertices(const Surface& s, const std::vector<pcp::Unfolded_triangle>& soup,
                          const pcp::Squarelet_split& split, const std::vector<Point_3>* positions)
{
  std::vector<std::optional<Point_3>> at(split.vertices.size());
  for(const pcp::Split_triangle& t : split.triangles)
    for(std::size_t k = 0; k < 3; ++k) {
      const pcp::Polycube_point& q = t.corners[k];
      EXPECT_EQ(q.squarelet, t.squarelet);
      EXPECT_GE(q.s, 0);
      EXPECT_LE(q.s, 1);
      EXPECT_GE(q.t, 0);
      EXPECT_LE(q.t, 1);
      const Point_3 p = s.point(q);
      std::optional<Point_3>& seen = at[t.vertices[k]];
      if(seen)
        EXPECT_LT(dist(*seen, p), 1e-9) << "split vertex " << t.vertices[k];
      else
        seen = p;
      if(positions) {
        const pcp::Split_vertex& sv = split.vertices[t.vertices[k]];
        double x[3] = {0, 0, 0};
        for(std::size_t c = 0; c < 3; ++c) {
          const Point_3& v = (*positions)[soup[sv.triangle].vertices[c]];
          x[0] += sv.barycentric[c] * v.x();
          x[1] += sv.barycentric[c] * v.y();
          x[2] += sv.barycentric[c] * v.z();
        }
        EXPECT_LT(dist(Point_3(x[0], x[1], x[2]), p), 1e-9);
      }
    }
}

// Closed 2-manifold: every directed edge once, with its reverse once.
std::size_t check_closed(const pcp::Squarelet_split& split)
{
  std::map<std::pair<std::size_t, std::size_t>, int> directed;
  for(const pcp::Split_triangle& t : split.triangles)
    for(std::size_t k = 0; k < 3; ++k)
      ++directed[{t.vertices[k], t.vertices[(k + 1) % 3]}];
  for(const auto& [e, n] : directed) {
    EXPECT_EQ(n, 1);
    EXPECT_EQ(directed.count({e.second, e.first}), 1u) << e.first << " " << e.second;
  }
  return directed.size() / 2;
}

} // namespace

TEST(SquareletSplit, CoarseTriangulationsOfUnitPolycubes)
{
  // Boxes give a conforming coarse triangulation (each plane one rectangle); the other shapes
  // have T-junctions where rectangles meet, so only the closedness check is left out for them.
  std::vector<std::pair<std::string, pcp::Polycube>> shapes{
    {"two_by_one", pcp::Polycube::unit({{{0, 0, 0}}, {{1, 0, 0}}})},
    {"unit_cube", pcp::Polycube::unit({{{0, 0, 0}}})},
    {"box_3x2x2", pcp::Polycube::unit(pcp_test::box_minus(3, 2, 2, [](int, int, int) { return false; }))}};
  for(const pcp_test::Corpus_entry& c : pcp_test::polycube_corpus())
    if(c.name == "L_shape" || c.name == "ring_8" || c.name == "staircase" || c.name == "genus_2")
      shapes.emplace_back(c.name, c.polycube);
  for(const auto& [name, p] : shapes) {
    SCOPED_TRACE(name);
    const bool box = name == "two_by_one" || name == "unit_cube" || name == "box_3x2x2";
    const Surface s(p);
    const Coarse coarse = coarse_triangulation(s);
    const pcp::Squarelet_split split = pcp::split_along_squarelets(s, coarse.soup);
    check_split_vertices(s, coarse.soup, split, &coarse.positions);
    // The class with precomputed frames gives the same split.
    const pcp::Squarelet_unfolder<> unfolder(s);
    const pcp::Squarelet_split again = unfolder.split(coarse.soup);
    ASSERT_EQ(again.triangles.size(), split.triangles.size());
    for(std::size_t k = 0; k < split.triangles.size(); ++k) {
      EXPECT_EQ(again.triangles[k].vertices, split.triangles[k].vertices);
      EXPECT_EQ(again.triangles[k].squarelet, split.triangles[k].squarelet);
    }
    // The pieces tile every squarelet exactly once, with the outward orientation.
    std::vector<double> area(s.number_of_squarelets(), 0);
    for(const pcp::Split_triangle& t : split.triangles) {
      const double a = area2d(t.corners) * s.normal_sign_map()[t.squarelet];
      EXPECT_GT(a, 0);
      area[t.squarelet] += a;
    }
    for(double a : area)
      EXPECT_NEAR(a, 1, 1e-9);
    if(box) {
      const std::size_t E = check_closed(split);
      const long euler = static_cast<long>(split.vertices.size()) - static_cast<long>(E) +
                         static_cast<long>(split.triangles.size());
      EXPECT_EQ(euler, 2 - 2 * p.genus());
    }
    if(name != "unit_cube") {
      EXPECT_GT(split.triangles.size(), coarse.soup.size());
    }
    std::set<std::size_t> sources;
    for(const pcp::Split_vertex& v : split.vertices)
      if(v.source_vertex != std::size_t(-1)) {
        EXPECT_TRUE(sources.insert(v.source_vertex).second);
      }
    EXPECT_EQ(sources.size(), coarse.positions.size());
    if(name == "two_by_one") {
      // 4 long sides, each two triangles spanning two squarelets (one triangle + one quad each
      // -> 3 triangles), plus 2 caps of 2 triangles.
      EXPECT_EQ(coarse.soup.size(), 12u);
      EXPECT_EQ(split.triangles.size(), 4u * 2 * 3 + 2 * 2);
      // 8 corners, the midpoints of the 4 long edges and of the 4 long sides' diagonals.
      EXPECT_EQ(split.vertices.size(), 8u + 4 + 4);
    }
  }
}

TEST(SquareletSplit, TriangleAcrossAPolycubeEdge)
{
  const Surface s(pcp::Polycube::unit({{{0, 0, 0}}}));
  for(face_descriptor ref : s.mesh().faces()) {
    pcp::Unfolded_triangle t;
    t.vertices = {{0, 1, 2}};
    t.reference = ref;
    t.corners = {{{{0.2, 0.3}}, {{0.8, 0.5}}, {{0.5, -0.4}}}};
    const std::vector<pcp::Unfolded_triangle> soup{t};
    const pcp::Squarelet_split split = pcp::split_along_squarelets(s, soup);
    check_split_vertices(s, soup, split, nullptr);
    std::set<face_descriptor> used;
    double area = 0;
    for(const pcp::Split_triangle& st : split.triangles) {
      used.insert(st.squarelet);
      area += std::fabs(area2d(st.corners));
      // Every corner, unfolded back into the reference frame, is where its barycentric
      // coordinates put it.
      for(std::size_t k = 0; k < 3; ++k) {
        const pcp::Split_vertex& v = split.vertices[st.vertices[k]];
        const std::array<double, 2> back = pcp::unfold_point(s, ref, st.corners[k]);
        double x = 0, y = 0;
        for(std::size_t c = 0; c < 3; ++c) {
          x += v.barycentric[c] * t.corners[c][0];
          y += v.barycentric[c] * t.corners[c][1];
        }
        EXPECT_NEAR(back[0], x, 1e-9);
        EXPECT_NEAR(back[1], y, 1e-9);
      }
    }
    EXPECT_EQ(used.size(), 2u);
    EXPECT_NEAR(area, 0.24, 1e-9); // |(0.6, 0.2) x (0.3, -0.7)| / 2
    // Two new vertices on the squarelet edge t = 0, shared by the two squarelets' pieces.
    EXPECT_EQ(split.vertices.size(), 5u);
  }
}

TEST(SquareletSplit, RandomTrianglesFailExactlyAroundPolycubeCorners)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coord(-0.45, 1.45);
  for(const char* name : {"ring_8", "plus_3d", "L_shape"}) {
    SCOPED_TRACE(name);
    pcp::Polycube p = pcp::Polycube::unit({{{0, 0, 0}}});
    for(const pcp_test::Corpus_entry& c : pcp_test::polycube_corpus())
      if(c.name == name)
        p = c.polycube;
    const Surface s(p);
    int ok = 0, refused = 0;
    for(int k = 0; k < 400; ++k) {
      pcp::Unfolded_triangle t;
      t.vertices = {{0, 1, 2}};
      t.reference = face_descriptor(static_cast<unsigned>(rng() % s.number_of_squarelets()));
      for(auto& c : t.corners)
        c = {{coord(rng), coord(rng)}};
      const double A = 0.5 * ((t.corners[1][0] - t.corners[0][0]) * (t.corners[2][1] - t.corners[0][1]) -
                              (t.corners[1][1] - t.corners[0][1]) * (t.corners[2][0] - t.corners[0][0]));
      if(std::fabs(A) < 1e-3)
        continue;
      // Does the triangle contain a cone vertex (a corner of the reference with valence != 4)?
      bool contains_cone = false;
      for(auto v : vertices_around_face(s.mesh().halfedge(t.reference), s.mesh())) {
        if(s.mesh().degree(v) == 4)
          continue;
        const std::array<double, 2> c = pcp_test::local_coords(s, t.reference, s.mesh().point(v));
        bool inside = true;
        for(std::size_t e = 0; e < 3; ++e) {
          const auto& a = t.corners[e];
          const auto& b = t.corners[(e + 1) % 3];
          const double side = ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) * (A > 0 ? 1 : -1);
          inside = inside && side > 0;
        }
        contains_cone = contains_cone || inside;
      }
      const std::vector<pcp::Unfolded_triangle> soup{t};
      try {
        const pcp::Squarelet_split split = pcp::split_along_squarelets(s, soup);
        EXPECT_FALSE(contains_cone);
        ++ok;
        check_split_vertices(s, soup, split, nullptr);
        double area = 0;
        for(const pcp::Split_triangle& st : split.triangles)
          area += std::fabs(area2d(st.corners));
        EXPECT_NEAR(area, std::fabs(A), 1e-9);
      } catch(const pcp::Texture_error& e) {
        EXPECT_EQ(e.code(), Texture_code::not_unfoldable);
        EXPECT_TRUE(contains_cone) << e.what();
        ++refused;
      }
    }
    EXPECT_GT(ok, 50);
    EXPECT_GT(refused, 5);
  }
}

TEST(SquareletSplit, UnfoldPointAndTriangle)
{
  const Surface s(pcp::Polycube::unit({{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}}));
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u01(0.01, 0.99);
  const auto& m = s.mesh();
  int checked = 0;
  for(face_descriptor ref : m.faces())
    for(auto h : halfedges_around_face(m.halfedge(ref), m)) {
      const face_descriptor nb = m.face(m.opposite(h));
      const pcp::Polycube_point q{nb, u01(rng), u01(rng)};
      const std::array<double, 2> x = pcp::unfold_point(s, ref, q);
      // Beyond the shared edge, at the distance q has from it in 3D (unit grid).
      const Point_3 a = m.point(m.source(h)), b = m.point(m.target(h)), p = s.point(q);
      const double d3 = std::sqrt(CGAL::squared_distance(p, Surface::Geom_traits::Line_3(a, b)));
      const std::array<double, 2> ca = pcp_test::local_coords(s, ref, a), cb = pcp_test::local_coords(s, ref, b);
      const double ex = cb[0] - ca[0], ey = cb[1] - ca[1];
      const double d2 = std::fabs(ex * (x[1] - ca[1]) - ey * (x[0] - ca[0]));
      EXPECT_NEAR(d2, d3, 1e-12);
      EXPECT_TRUE(x[0] < 0 || x[0] > 1 || x[1] < 0 || x[1] > 1);
      ++checked;
    }
  EXPECT_EQ(checked, 4 * static_cast<int>(s.number_of_squarelets()));
  // A triangle given by three points on the polycube, across two squarelets of one plane.
  face_descriptor f0, f1;
  for(face_descriptor f : m.faces())
    if(s.normal_axis_map()[f] == 2 && s.normal_sign_map()[f] > 0) {
      if(s.voxel_map()[f] == pcp::Cell{{0, 0, 0}}) f0 = f;
      if(s.voxel_map()[f] == pcp::Cell{{1, 0, 0}}) f1 = f;
    }
  const pcp::Unfolded_triangle t =
    pcp::unfold_triangle(s, {{0, 1, 2}}, {{{f0, 0.2, 0.2}, {f1, 0.7, 0.3}, {f0, 0.5, 0.9}}});
  const pcp::Squarelet_unfolder<> unfolder(s);
  const pcp::Unfolded_triangle t2 = unfolder.unfold_triangle({{0, 1, 2}}, {{{f0, 0.2, 0.2}, {f1, 0.7, 0.3}, {f0, 0.5, 0.9}}});
  EXPECT_EQ(t2.reference, t.reference);
  for(std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(t2.corners[k], t.corners[k]);
    EXPECT_EQ(unfolder.unfold_point(t.reference, {f1, 0.7, 0.3}), pcp::unfold_point(s, t.reference, {f1, 0.7, 0.3}));
  }
  const std::vector<pcp::Unfolded_triangle> soup{t};
  const pcp::Squarelet_split split = pcp::split_along_squarelets(s, soup);
  check_split_vertices(s, soup, split, nullptr);
  std::set<face_descriptor> used;
  for(const pcp::Split_triangle& st : split.triangles)
    used.insert(st.squarelet);
  EXPECT_EQ(used, (std::set<face_descriptor>{f0, f1}));
  // Far apart: refused.
  face_descriptor far;
  for(face_descriptor f : m.faces())
    if(s.normal_axis_map()[f] == 2 && s.normal_sign_map()[f] < 0 && s.voxel_map()[f] == pcp::Cell{{0, 1, 0}})
      far = f;
  EXPECT_EQ(code_of([&] { pcp::unfold_triangle(s, {{0, 1, 2}}, {{{f1, 0.5, 0.5}, {far, 0.5, 0.5}, {f1, 0.2, 0.2}}}); }),
            Texture_code::not_unfoldable);
  // Invalid input.
  pcp::Unfolded_triangle bad = t;
  bad.reference = face_descriptor(1000);
  EXPECT_EQ(code_of([&] { pcp::split_along_squarelets(s, std::vector<pcp::Unfolded_triangle>{bad}); }),
            Texture_code::invalid_triangle);
  bad = t;
  bad.corners[1][0] = std::nan("");
  EXPECT_EQ(code_of([&] { pcp::split_along_squarelets(s, std::vector<pcp::Unfolded_triangle>{bad}); }),
            Texture_code::invalid_triangle);
}

TEST(TexturedObj, WriteAndReadBackTwoByOne)
{
  const Surface s(pcp::Polycube::unit({{{0, 0, 0}}, {{1, 0, 0}}}));
  const Coarse coarse = coarse_triangulation(s);
  const pcp::Squarelet_split split = pcp::split_along_squarelets(s, coarse.soup);
  Atlas atlas(s);
  pcp::Checkerboard_3d cb;
  cb.cell_size = 0.25;
  cb.origin = {{0.1, 0.1, 0.1}};
  atlas.bake_from_position(cb);
  const std::filesystem::path dir = pcp_test::output_dir() / "two_by_one";
  std::filesystem::create_directories(dir);
  atlas.write_png((dir / "two_by_one.png").string());
  const pcp::Textured_mesh mesh = pcp::make_textured_mesh(split, coarse.soup, coarse.positions, atlas, "two_by_one.png");
  // UVs of each triangle lie in the interior of its squarelet's tile.
  for(std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for(std::size_t k = 0; k < 3; ++k) {
      const std::optional<pcp::Polycube_point> q = atlas.point_at_uv(mesh.uvs[mesh.uv_triangles[f][k]]);
      ASSERT_TRUE(q.has_value());
      EXPECT_EQ(q->squarelet, split.triangles[f].squarelet);
    }
  const std::string obj = (dir / "two_by_one.obj").string();
  pcp::write_textured_obj(obj, mesh);
  ASSERT_TRUE(std::filesystem::exists(dir / "two_by_one.mtl"));
  const pcp::Textured_mesh back = pcp::read_textured_obj(obj);
  EXPECT_EQ(back.texture, "two_by_one.png");
  EXPECT_EQ(back.material, mesh.material);
  ASSERT_EQ(back.positions.size(), mesh.positions.size());
  ASSERT_EQ(back.uvs.size(), mesh.uvs.size());
  ASSERT_EQ(back.triangles.size(), mesh.triangles.size());
  for(std::size_t v = 0; v < mesh.positions.size(); ++v)
    for(std::size_t c = 0; c < 3; ++c)
      EXPECT_DOUBLE_EQ(back.positions[v][c], mesh.positions[v][c]);
  for(std::size_t v = 0; v < mesh.uvs.size(); ++v)
    for(std::size_t c = 0; c < 2; ++c)
      EXPECT_DOUBLE_EQ(back.uvs[v][c], mesh.uvs[v][c]);
  EXPECT_EQ(back.triangles, mesh.triangles);
  EXPECT_EQ(back.uv_triangles, mesh.uv_triangles);
  // The PNG the MTL names, read with stb, gives at each triangle's centroid the checkerboard
  // colour of the 3D centroid (away from the checker boundaries).
  const pcp::Image im = pcp::read_image((dir / back.texture).string());
  EXPECT_EQ(im.width, atlas.width());
  int compared = 0;
  for(std::size_t f = 0; f < back.triangles.size(); ++f) {
    double u = 0, v = 0, x[3] = {0, 0, 0};
    for(std::size_t k = 0; k < 3; ++k) {
      u += back.uvs[back.uv_triangles[f][k]][0] / 3;
      v += back.uvs[back.uv_triangles[f][k]][1] / 3;
      for(std::size_t c = 0; c < 3; ++c)
        x[c] += back.positions[back.triangles[f][k]][c] / 3;
    }
    bool near_boundary = false;
    for(double c : x)
      near_boundary = near_boundary || std::fabs((c - 0.1) / 0.25 - std::round((c - 0.1) / 0.25)) < 0.05;
    if(near_boundary)
      continue;
    const std::array<double, 4> got = pcp::sample_uv(im, u, v);
    const pcp::Color want = cb(Point_3(x[0], x[1], x[2]));
    EXPECT_LE(pcp_test::color_diff({{got[0], got[1], got[2]}}, want), 1.0 / 255 + 1e-12);
    ++compared;
  }
  EXPECT_GT(compared, 5);
}

TEST(TexturedObj, ReadErrorsAndSharedTexturedMesh)
{
  const std::filesystem::path dir = pcp_test::output_dir();
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream((dir / name).string()) << text;
    return (dir / name).string();
  };
  EXPECT_EQ(code_of([] { pcp::read_textured_obj("/nonexistent.obj"); }), Texture_code::cannot_read_mesh);
  EXPECT_EQ(code_of([&] { pcp::read_textured_obj(write("bad1.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n")); }),
            Texture_code::cannot_read_mesh);
  EXPECT_EQ(code_of([&] { pcp::read_textured_obj(write("bad2.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/1 3/1\n")); }),
            Texture_code::cannot_read_mesh);
  EXPECT_EQ(code_of([&] { pcp::read_textured_obj(write("bad3.obj", "v 0 0\n")); }), Texture_code::cannot_read_mesh);
  EXPECT_EQ(code_of([&] { pcp::read_textured_obj(write("bad4.obj", "mtllib missing.mtl\nv 0 0 0\n")); }),
            Texture_code::cannot_read_mesh);
  // Quads, negative indices, v//vn corners without UVs.
  const pcp::Textured_mesh q = pcp::read_textured_obj(
    write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf -4/-4 -3/-3 -2/-2 -1/-1\nf 1//1 2//1 3//1\n"));
  ASSERT_EQ(q.triangles.size(), 3u);
  EXPECT_EQ(q.triangles[1], (std::array<std::size_t, 3>{{0, 2, 3}}));
  EXPECT_EQ(q.uv_triangles[1], (std::array<std::size_t, 3>{{0, 2, 3}}));
  EXPECT_EQ(q.uv_triangles[2][0], std::size_t(-1));
  pcp::Textured_mesh broken;
  broken.positions = {{{0, 0, 0}}};
  broken.triangles = {{{0, 0, 1}}};
  broken.uv_triangles = {{{0, 0, 0}}};
  EXPECT_EQ(code_of([&] { pcp::write_textured_obj((dir / "broken.obj").string(), broken); }), Texture_code::invalid_triangle);
  pcp::Textured_mesh one;
  one.positions = {{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}};
  one.uvs = {{{0, 0}}};
  one.triangles = {{{0, 1, 2}}};
  one.uv_triangles = {{{0, 0, 0}}};
  EXPECT_EQ(code_of([&] { pcp::write_textured_obj("/nonexistent/dir/x.obj", one); }), Texture_code::cannot_write_mesh);
}

TEST(TexturedObj, ReadsTheSharedTexturedSpot)
{
  PCP_REQUIRE_MESH_DIR();
  const std::string obj = pcp_test::shared_mesh("spot_textured.obj");
  const pcp::Textured_mesh m = pcp::read_textured_obj(obj, pcp_test::shared_mesh("spot_textured.mtl"));
  EXPECT_EQ(m.texture, "spot_texture.png");
  EXPECT_EQ(m.material, "spot");
  EXPECT_GT(m.triangles.size(), 1000u);
  for(const auto& t : m.uv_triangles)
    for(std::size_t i : t)
      ASSERT_LT(i, m.uvs.size());
  const pcp::Image im = pcp::read_image(pcp_test::shared_mesh(m.texture));
  EXPECT_GT(im.width, 0);
  EXPECT_GT(im.height, 0);
  std::cout << "[ spot     ] " << m.positions.size() << " vertices, " << m.triangles.size() << " triangles, "
            << m.uvs.size() << " uvs; texture " << im.width << " x " << im.height << " x " << im.channels << "\n";
}
