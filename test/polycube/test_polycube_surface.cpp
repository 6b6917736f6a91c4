// Polycube surface (squarelets, planes, rectangles, corners, points, unfolding) and the
// combinatorial structure, checked on every polycube of the corpus.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Polycube_structure.h>
#include <CGAL/Polycube_cross_param/Polycube_surface.h>

#include <CGAL/boost/graph/helpers.h>

#include "polycube/polycube_corpus.h"
#include "test_support.h"

#include <cmath>
#include <map>
#include <random>
#include <set>
#include <sstream>

namespace pcp = CGAL::Polycube_cross_param;
using Surface = pcp::Polycube_surface<>;
using Point_3 = Surface::Point_3;
using face_descriptor = Surface::face_descriptor;
using Code = pcp::Polycube_error_code;

namespace {

double dist(const Point_3& p, const Point_3& q) { return std::sqrt(CGAL::squared_distance(p, q)); }

double dist2d(const std::array<double, 2>& p, const std::array<double, 2>& q)
{
  return std::hypot(p[0] - q[0], p[1] - q[1]);
}

double volume(const pcp::Polycube& p)
{
  double v = 0;
  for(const pcp::Cell& c : p.voxels()) {
    const std::array<double, 6> b = p.cell_box(c);
    v += (b[3] - b[0]) * (b[4] - b[1]) * (b[5] - b[2]);
  }
  return v;
}

double extent(const pcp::Polycube& p)
{
  double e = 0;
  for(int a = 0; a < 3; ++a)
    e = std::max(e, p.grid_lines(a).back() - p.grid_lines(a).front());
  return e;
}

} // namespace

TEST(PolycubeSurface, ClosedManifoldGenusAndConeAngles)
{
  for(const pcp_test::Corpus_entry& c : pcp_test::polycube_corpus()) {
    SCOPED_TRACE(c.name);
    const Surface s(c.polycube);
    const Surface::Mesh& m = s.mesh();
    EXPECT_TRUE(m.is_valid(false));
    EXPECT_TRUE(CGAL::is_closed(m));
    EXPECT_EQ(m.number_of_faces(), c.polycube.number_of_squarelets());
    EXPECT_EQ(m.number_of_vertices(), c.polycube.number_of_surface_vertices()); // no vertex duplicated
    EXPECT_EQ(m.number_of_edges(), 2 * m.number_of_faces());
    // Manifold at every vertex: the faces around it form one fan covering all its halfedges.
    std::map<Surface::vertex_descriptor, std::size_t> incident;
    for(face_descriptor f : m.faces())
      for(Surface::vertex_descriptor v : CGAL::vertices_around_face(m.halfedge(f), m))
        ++incident[v];
    for(Surface::vertex_descriptor v : m.vertices()) {
      EXPECT_EQ(incident[v], m.degree(v));
      EXPECT_GE(m.degree(v), 3u);
    }
    EXPECT_EQ(s.euler_characteristic(), c.polycube.euler_characteristic());
    EXPECT_EQ(s.euler_characteristic(), 2 - 2 * s.genus());
    EXPECT_EQ(s.genus(), c.polycube.genus());
    if(c.genus >= 0) {
      EXPECT_EQ(s.genus(), c.genus);
    }
    // Gauss-Bonnet for the flat cone metric: the defects sum to 2 pi chi.
    double defect = 0;
    for(const Surface::Corner& k : s.corners()) {
      EXPECT_NE(k.squarelets, 4);
      EXPECT_DOUBLE_EQ(k.cone_angle, 0.5 * CGAL_PI * k.squarelets);
      defect += 2 * CGAL_PI - k.cone_angle;
    }
    EXPECT_NEAR(defect, 2 * CGAL_PI * s.euler_characteristic(), 1e-9);
    std::size_t flat = 0;
    for(Surface::vertex_descriptor v : m.vertices())
      flat += (m.degree(v) == 4) ? 1 : 0;
    EXPECT_EQ(flat + s.corners().size(), m.number_of_vertices());
    // Outward orientation: the signed volume of the closed surface is the voxel volume.
    double vol6 = 0;
    for(face_descriptor f : m.faces()) {
      std::vector<Point_3> q;
      for(Surface::vertex_descriptor v : CGAL::vertices_around_face(m.halfedge(f), m))
        q.push_back(m.point(v));
      ASSERT_EQ(q.size(), 4u);
      const Point_3 o(0, 0, 0);
      vol6 += CGAL::volume(o, q[0], q[1], q[2]) + CGAL::volume(o, q[0], q[2], q[3]);
      // The normal map agrees with the geometry.
      const auto n = CGAL::cross_product(q[1] - q[0], q[2] - q[0]);
      const int a = get(s.normal_axis_map(), f), sg = get(s.normal_sign_map(), f);
      EXPECT_GT(sg * n[a], 0);
      EXPECT_EQ(n[(a + 1) % 3], 0);
      EXPECT_EQ(n[(a + 2) % 3], 0);
      // The squarelet is a face of its voxel's box.
      const std::array<double, 6> box = c.polycube.cell_box(get(s.voxel_map(), f));
      EXPECT_EQ(q[0][a], sg > 0 ? box[3 + a] : box[a]);
    }
    EXPECT_NEAR(vol6, volume(c.polycube), 1e-9 * std::max(1.0, volume(c.polycube)));
  }
}

TEST(PolycubeSurface, PlanesAreMaximalAndRectanglesPartitionThem)
{
  for(const pcp_test::Corpus_entry& c : pcp_test::polycube_corpus()) {
    SCOPED_TRACE(c.name);
    const Surface s(c.polycube);
    const Surface::Mesh& m = s.mesh();
    const auto plane = s.plane_map();
    const auto face = s.face_map();
    std::size_t total = 0;
    for(std::size_t id = 0; id < s.planes().size(); ++id) {
      const Surface::Plane& pl = s.planes()[id];
      total += pl.squarelets.size();
      for(face_descriptor f : pl.squarelets) {
        EXPECT_EQ(get(plane, f), id);
        EXPECT_EQ(get(s.normal_axis_map(), f), pl.axis);
        EXPECT_EQ(get(s.normal_sign_map(), f), pl.sign);
        EXPECT_EQ(s.lower_grid_vertex(f)[pl.axis], pl.level);
      }
      std::size_t in_rects = 0;
      for(std::size_t r : pl.rectangles) {
        EXPECT_EQ(s.rectangles()[r].plane, id);
        in_rects += s.rectangles()[r].squarelets.size();
      }
      EXPECT_EQ(in_rects, pl.squarelets.size());
    }
    EXPECT_EQ(total, m.number_of_faces());
    // Maximal and connected within the plane: squarelets sharing an edge with the same normal
    // and level are in one plane; different planes meet at a bend (different axes).
    for(Surface::edge_descriptor e : m.edges()) {
      const face_descriptor f = m.face(m.halfedge(e)), g = m.face(m.opposite(m.halfedge(e)));
      const bool same = get(s.normal_axis_map(), f) == get(s.normal_axis_map(), g) &&
                        get(s.normal_sign_map(), f) == get(s.normal_sign_map(), g);
      EXPECT_EQ(same, get(plane, f) == get(plane, g));
      if(same) {
        const int a = get(s.normal_axis_map(), f);
        EXPECT_EQ(s.lower_grid_vertex(f)[a], s.lower_grid_vertex(g)[a]);
      }
    }
    // Rectangles: exactly the squarelets of their grid rectangle, each squarelet in one.
    std::vector<int> count(m.number_of_faces(), 0);
    for(std::size_t r = 0; r < s.rectangles().size(); ++r) {
      const Surface::Rectangle& rc = s.rectangles()[r];
      const int a = s.planes()[rc.plane].axis, u = (a + 1) % 3, v = (a + 2) % 3;
      ASSERT_LT(rc.lo[0], rc.hi[0]);
      ASSERT_LT(rc.lo[1], rc.hi[1]);
      EXPECT_EQ(static_cast<int>(rc.squarelets.size()), (rc.hi[0] - rc.lo[0]) * (rc.hi[1] - rc.lo[1]));
      for(face_descriptor f : rc.squarelets) {
        ++count[f];
        EXPECT_EQ(get(face, f), r);
        EXPECT_EQ(get(plane, f), rc.plane);
        const pcp::Cell g = s.lower_grid_vertex(f);
        EXPECT_TRUE(g[u] >= rc.lo[0] && g[u] < rc.hi[0] && g[v] >= rc.lo[1] && g[v] < rc.hi[1]);
      }
    }
    for(face_descriptor f : m.faces())
      EXPECT_EQ(count[f], 1);
    // The plane adjacency is symmetric and matches the edges.
    for(const auto& pq : s.plane_adjacency()) {
      const std::vector<std::size_t> a = s.adjacent_planes(pq.first);
      EXPECT_TRUE(std::find(a.begin(), a.end(), pq.second) != a.end());
    }
  }
}

TEST(PolycubeSurface, KnownCounts)
{
  const auto corpus = pcp_test::polycube_corpus();
  auto find = [&](const std::string& n) -> const pcp::Polycube& {
    for(const auto& c : corpus)
      if(c.name == n)
        return c.polycube;
    throw std::runtime_error(n);
  };
  struct Expect { const char* name; std::size_t squarelets, planes, rectangles, corners; };
  // Cube: 8 convex corners. L: 8 planes (2 L-shaped, split into 2 rectangles each), 12 corners
  // (10 convex, 2 saddles of 5). Ring: top and bottom with a hole, 4 rectangles each (a full row,
  // two columns, one cell); 16 corners. Genus 2: top and bottom in 5 rectangles each (the
  // column-first scan: two full rows and three cells between the holes).
  const Expect ex[] = {{"unit_cube", 6, 6, 6, 8},
                       {"two_by_one", 10, 6, 6, 8},
                       {"L_shape", 14, 8, 10, 12},
                       {"ring_8", 32, 10, 16, 16},
                       {"ring_8_fitted", 32, 10, 16, 16},
                       {"genus_2", 50, 14, 22, 24}};
  for(const Expect& e : ex) {
    SCOPED_TRACE(e.name);
    const Surface s(find(e.name));
    EXPECT_EQ(s.number_of_squarelets(), e.squarelets);
    EXPECT_EQ(s.planes().size(), e.planes);
    EXPECT_EQ(s.rectangles().size(), e.rectangles);
    EXPECT_EQ(s.corners().size(), e.corners);
  }
  const Surface l(find("L_shape"));
  int saddles = 0;
  for(const Surface::Corner& k : l.corners())
    saddles += (k.squarelets == 5) ? 1 : 0;
  EXPECT_EQ(saddles, 2);
}

TEST(PolycubeSurface, PointsOnThePolycubeRoundTrip)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for(const pcp_test::Corpus_entry& c : pcp_test::polycube_corpus()) {
    SCOPED_TRACE(c.name);
    const Surface s(c.polycube);
    const double tol = 1e-12 * std::max(1.0, extent(c.polycube));
    for(face_descriptor f : s.mesh().faces()) {
      // Interior points: the same squarelet comes back.
      pcp::Polycube_point q{f, 0.05 + 0.9 * unit(rng), 0.05 + 0.9 * unit(rng)};
      const Point_3 p = s.point(q);
      const pcp::Polycube_point r = s.locate(p);
      EXPECT_EQ(r.squarelet, f);
      EXPECT_NEAR(r.s, q.s, 1e-9);
      EXPECT_NEAR(r.t, q.t, 1e-9);
      EXPECT_LE(dist(s.point(r), p), tol);
      // Points on squarelet corners and edges: some squarelet holds the same 3D point.
      for(const auto& st : {std::pair<double, double>{0, 0}, {1, 0.5}, {1, 1}, {0.25, 1}}) {
        const Point_3 b = s.point(pcp::Polycube_point{f, st.first, st.second});
        EXPECT_LE(dist(s.point(s.locate(b)), b), tol);
      }
    }
    // With other grid lines (the same voxels fitted elsewhere) the point moves with its cell.
    pcp::Polycube::Grid_lines moved = c.polycube.all_grid_lines();
    for(int a = 0; a < 3; ++a)
      for(double& x : moved[a])
        x = 3 * x + x * x * 0.1 + a;
    const face_descriptor f0 = *s.mesh().faces().begin();
    const Point_3 p0 = s.point(pcp::Polycube_point{f0, 0.5, 0.25}, moved);
    const pcp::Cell g = s.lower_grid_vertex(f0);
    const int a = get(s.normal_axis_map(), f0), u = (a + 1) % 3, v = (a + 2) % 3;
    EXPECT_DOUBLE_EQ(p0[a], moved[a][g[a]]);
    EXPECT_DOUBLE_EQ(p0[u], 0.5 * (moved[u][g[u]] + moved[u][g[u] + 1]));
    EXPECT_DOUBLE_EQ(p0[v], 0.75 * moved[v][g[v]] + 0.25 * moved[v][g[v] + 1]);
    const pcp::Polycube_point r0 = s.locate(p0, moved);
    EXPECT_EQ(r0.squarelet, f0);
    EXPECT_NEAR(r0.s, 0.5, 1e-9);
    EXPECT_NEAR(r0.t, 0.25, 1e-9);
    for(face_descriptor f : s.mesh().faces()) {
      const pcp::Polycube_point q{f, unit(rng), unit(rng)};
      const Point_3 x = s.point(q, moved);
      EXPECT_LE(dist(s.point(s.locate(x, moved), moved), x), 1e-9 * (moved[0].back() + moved[1].back() + moved[2].back()));
    }
  }
  // Errors.
  const Surface s(pcp::Polycube::unit({{{0, 0, 0}}}));
  EXPECT_THROW(s.point(pcp::Polycube_point{face_descriptor(0), 1.5, 0}), pcp::Polycube_error);
  EXPECT_THROW(s.point(pcp::Polycube_point{face_descriptor(99), 0.5, 0.5}), pcp::Polycube_error);
  try {
    s.locate(Point_3(0.5, 0.5, 0.5));
    ADD_FAILURE() << "the centre of the cube was located on its surface";
  } catch(const pcp::Polycube_error& e) {
    EXPECT_EQ(e.code(), Code::point_not_on_surface);
  }
}

TEST(PolycubeSurface, UnfoldingIsAnIsometryOfEachPlane)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for(const pcp_test::Corpus_entry& c : pcp_test::polycube_corpus()) {
    SCOPED_TRACE(c.name);
    const Surface s(c.polycube);
    const Surface::Mesh& m = s.mesh();
    const double tol = 1e-9 * std::max(1.0, extent(c.polycube));
    for(Surface::edge_descriptor e : m.edges()) {
      const Surface::halfedge_descriptor h = m.halfedge(e);
      const face_descriptor f1 = m.face(h), f2 = m.face(m.opposite(h));
      if(get(s.plane_map(), f1) == get(s.plane_map(), f2)) {
        EXPECT_THROW(s.unfolding(e), pcp::Polycube_error);
        continue;
      }
      const pcp::Plane_unfolding u = s.unfolding(e);
      ASSERT_EQ(u.first_plane, get(s.plane_map(), f1));
      // The shared edge maps to the same 2D segment from both planes, on y = 0.
      for(Surface::vertex_descriptor v : {m.source(h), m.target(h)}) {
        const Point_3 p = m.point(v);
        const std::array<double, 3> x{{p.x(), p.y(), p.z()}};
        const std::array<double, 2> a = u.to_2d(x, false), b = u.to_2d(x, true);
        EXPECT_NEAR(dist2d(a, b), 0, tol);
        EXPECT_NEAR(a[1], 0, tol);
      }
      // Squarelets next to the edge land on opposite sides, with their outward orientation.
      for(int side = 0; side < 2; ++side) {
        const face_descriptor f = side ? f2 : f1;
        std::vector<std::array<double, 2>> q;
        for(Surface::vertex_descriptor v : CGAL::vertices_around_face(m.halfedge(f), m)) {
          const Point_3 p = m.point(v);
          q.push_back(u.to_2d({{p.x(), p.y(), p.z()}}, side == 1));
        }
        double area2 = 0, cy = 0;
        for(std::size_t i = 0; i < 4; ++i) {
          area2 += q[i][0] * q[(i + 1) % 4][1] - q[(i + 1) % 4][0] * q[i][1];
          cy += q[i][1] / 4;
        }
        EXPECT_GT(area2, 0) << "orientation of side " << side;
        EXPECT_TRUE(side ? cy > 0 : cy < 0);
      }
      // Distances within each plane are kept (sample points on random squarelets of the plane),
      // and across the edge the unfolded distance is the length of the path through the edge.
      for(int side = 0; side < 2; ++side) {
        const Surface::Plane& pl = s.planes()[side ? u.second_plane : u.first_plane];
        std::vector<pcp::Polycube_point> pts;
        std::uniform_int_distribution<std::size_t> pick(0, pl.squarelets.size() - 1);
        for(int k = 0; k < 4; ++k)
          pts.push_back({pl.squarelets[pick(rng)], unit(rng), unit(rng)});
        for(const auto& p : pts)
          for(const auto& q : pts)
            EXPECT_NEAR(dist2d(s.unfold(u, p), s.unfold(u, q)), dist(s.point(p), s.point(q)), tol);
      }
      const Point_3 pa = m.point(m.source(h)), pb = m.point(m.target(h));
      const pcp::Polycube_point q1{f1, unit(rng), unit(rng)}, q2{f2, unit(rng), unit(rng)};
      const Point_3 x1 = s.point(q1), x2 = s.point(q2);
      // Shortest path through a point of the edge: minimize over the edge parameter (ternary search).
      double lo = 0, hi = 1;
      auto through = [&](double t) {
        const Point_3 e3 = pa + t * (pb - pa);
        return dist(x1, e3) + dist(e3, x2);
      };
      for(int it = 0; it < 200; ++it) {
        const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
        (through(m1) < through(m2) ? hi : lo) = (through(m1) < through(m2) ? m2 : m1);
      }
      EXPECT_NEAR(dist2d(s.unfold(u, q1), s.unfold(u, q2)), through(0.5 * (lo + hi)), 1e-6 * std::max(1.0, extent(c.polycube)));
    }
    // By plane ids, both orders.
    if(!s.plane_adjacency().empty()) {
      const auto pq = s.plane_adjacency().front();
      const pcp::Plane_unfolding a = s.unfolding(pq.first, pq.second), b = s.unfolding(pq.second, pq.first);
      EXPECT_EQ(a.first_plane, pq.first);
      EXPECT_EQ(b.first_plane, pq.second);
      const face_descriptor f = s.planes()[pq.first].squarelets.front();
      const pcp::Polycube_point q{f, 0.5, 0.5};
      EXPECT_NEAR(s.unfold(a, q)[1], -s.unfold(b, q)[1], tol);
    }
  }
}

TEST(PolycubeSurface, WritesTriangulatedAndQuadOff)
{
  const Surface s(pcp_test::polycube_corpus()[6].polycube);
  std::ostringstream tri, quad;
  s.write_off(tri, true);
  s.write_off(quad, false);
  std::istringstream in(tri.str());
  std::string off;
  std::size_t nv = 0, nf = 0, ne = 0;
  in >> off >> nv >> nf >> ne;
  EXPECT_EQ(off, "OFF");
  EXPECT_EQ(nv, s.mesh().number_of_vertices());
  EXPECT_EQ(nf, 2 * s.number_of_squarelets());
  EXPECT_NE(quad.str().find("\n4 "), std::string::npos);
  std::ostringstream obj;
  s.write_obj(obj, true);
  const std::string o = obj.str();
  EXPECT_EQ(static_cast<std::size_t>(std::count(o.begin(), o.end(), 'v')), s.mesh().number_of_vertices());
  EXPECT_EQ(static_cast<std::size_t>(std::count(o.begin(), o.end(), 'f')), 2 * s.number_of_squarelets());
}

TEST(PolycubeSurface, CopiesKeepTheirOwnPropertyMaps)
{
  const Surface a(pcp_test::polycube_corpus()[2].polycube);
  Surface b = a;
  const Surface c = std::move(b);
  Surface d(pcp::Polycube::unit({{{0, 0, 0}}}));
  d = c;
  for(face_descriptor f : a.mesh().faces()) {
    EXPECT_EQ(get(d.plane_map(), f), get(a.plane_map(), f));
    EXPECT_EQ(get(d.voxel_map(), f), get(a.voxel_map(), f));
  }
  EXPECT_EQ(d.mesh().number_of_faces(), a.mesh().number_of_faces());
}

TEST(PolycubeStructure, VoxelsToStructureAndBack)
{
  for(const pcp_test::Corpus_entry& c : pcp_test::polycube_corpus()) {
    SCOPED_TRACE(c.name);
    const Surface s(c.polycube);
    const pcp::Polycube_structure st(s);
    const std::vector<double> co = pcp::Polycube_structure::chart_coordinates(s);
    ASSERT_EQ(st.charts().size(), s.planes().size());
    ASSERT_EQ(co.size(), st.charts().size());
    // Every corner is a structure vertex; cone angles agree.
    EXPECT_EQ(st.corners().size(), s.corners().size());
    double defect = 0;
    for(std::size_t v = 0; v < st.vertices().size(); ++v)
      defect += 2 * CGAL_PI - st.cone_angle(v);
    EXPECT_NEAR(defect, 2 * CGAL_PI * s.euler_characteristic(), 1e-9);
    // Adjacency of charts is that of planes; each edge is seen from both sides.
    EXPECT_EQ(st.adjacency(), s.plane_adjacency());
    std::size_t loop_vertices = 0;
    for(const auto& ch : st.charts()) {
      EXPECT_FALSE(ch.loops.empty());
      for(const auto& l : ch.loops) {
        EXPECT_GE(l.size(), 4u);
        loop_vertices += l.size();
      }
    }
    EXPECT_EQ(loop_vertices, 2 * st.edges().size());
    // Euler on the chart complex: V - E + (charts + extra loops as bridges) ... planes with
    // holes are not disks, so check V - E + F - holes = chi.
    std::size_t holes = 0;
    for(const auto& ch : st.charts())
      holes += ch.loops.size() - 1;
    EXPECT_EQ(static_cast<long>(st.vertices().size()) - static_cast<long>(st.edges().size()) +
                static_cast<long>(st.charts().size()) - static_cast<long>(holes),
              s.euler_characteristic());
    // Vertex positions are their surface positions.
    for(std::size_t v = 0; v < st.vertices().size(); ++v) {
      const std::array<double, 3> p = st.position(v, co);
      EXPECT_NO_THROW(s.locate(Point_3(p[0], p[1], p[2])));
    }
    // Back to voxels: same volume, genus and structure.
    const pcp::Polycube back = st.to_polycube(co);
    EXPECT_TRUE(back.is_valid());
    EXPECT_EQ(back.genus(), c.polycube.genus());
    EXPECT_NEAR(volume(back), volume(c.polycube), 1e-9 * std::max(1.0, volume(c.polycube)));
    std::vector<double> co2;
    const pcp::Polycube_structure st2 = pcp::Polycube_structure::from_polycube(back, co2);
    EXPECT_TRUE(st.same_geometry(co, st2, co2));

    // A second mesh's coordinates: the same voxels on moved grid lines share the structure.
    pcp::Polycube fitted = c.polycube;
    for(int a = 0; a < 3; ++a) {
      std::vector<double> l = fitted.grid_lines(a);
      for(double& x : l)
        x = 0.5 * x * x + 2 * x + 10 * a; // increasing on the grid's range (x >= -2)
      fitted.set_grid_lines(a, l);
    }
    const Surface fs(fitted);
    const pcp::Polycube_structure fst(fs);
    const std::vector<double> fco = pcp::Polycube_structure::chart_coordinates(fs);
    ASSERT_EQ(fst.charts().size(), st.charts().size());
    for(std::size_t k = 0; k < st.charts().size(); ++k) {
      EXPECT_EQ(fst.charts()[k].axis, st.charts()[k].axis);
      EXPECT_EQ(fst.charts()[k].loops, st.charts()[k].loops);
    }
    const pcp::Polycube fback = st.to_polycube(fco); // the shared structure with the second coordinates
    EXPECT_NEAR(volume(fback), volume(fitted), 1e-9 * volume(fitted));
    EXPECT_EQ(fback.genus(), c.polycube.genus());
  }
}

TEST(PolycubeStructure, CoordinatesThatDoNotRealiseTheStructureAreRejected)
{
  const pcp::Polycube l = pcp::Polycube::unit({{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}});
  std::vector<double> co;
  const pcp::Polycube_structure st = pcp::Polycube_structure::from_polycube(l, co);
  auto code = [&](const std::vector<double>& x) {
    try {
      st.to_polycube(x);
    } catch(const pcp::Polycube_error& e) {
      return e.code();
    }
    return static_cast<Code>(0);
  };
  EXPECT_EQ(code(std::vector<double>(co.begin(), co.end() - 1)), Code::invalid_structure);
  // Swap the order of the two +X walls (x = 1 and x = 2): the notch turns inside out.
  std::vector<double> swapped = co;
  std::vector<std::size_t> plus_x;
  for(std::size_t c = 0; c < st.charts().size(); ++c)
    if(st.charts()[c].axis == 0 && st.charts()[c].sign > 0)
      plus_x.push_back(c);
  ASSERT_EQ(plus_x.size(), 2u);
  std::swap(swapped[plus_x[0]], swapped[plus_x[1]]);
  EXPECT_EQ(code(swapped), Code::invalid_structure);
  // Collapse the notch: the +X wall at x = 1 moved onto x = 0.
  std::vector<double> collapsed = co;
  const std::size_t inner = co[plus_x[0]] < co[plus_x[1]] ? plus_x[0] : plus_x[1];
  collapsed[inner] = 0;
  EXPECT_EQ(code(collapsed), Code::invalid_structure);
  std::vector<double> nan = co;
  nan[0] = std::nan("");
  EXPECT_EQ(code(nan), Code::invalid_structure);
  EXPECT_EQ(code(co), static_cast<Code>(0));
}

// Many more random voxel sets, with the cheaper checks: the surface builds, is closed, and its
// genus, cone-angle defects and structure agree with the voxel form.
TEST(PolycubeSurface, ManyRandomPolycubes)
{
  std::map<int, int> genus_count;
  for(unsigned seed = 100; seed < 300; ++seed) {
    const pcp::Polycube p = pcp_test::random_polycube(seed, 4 + seed % 4, 10 + static_cast<int>(seed % 70));
    SCOPED_TRACE("seed " + std::to_string(seed));
    ASSERT_TRUE(p.is_valid());
    const Surface s(p);
    EXPECT_TRUE(CGAL::is_closed(s.mesh()));
    EXPECT_EQ(s.genus(), p.genus());
    ++genus_count[s.genus()];
    double defect = 0;
    for(const Surface::Corner& k : s.corners())
      defect += 2 * CGAL_PI - k.cone_angle;
    EXPECT_NEAR(defect, 2 * CGAL_PI * s.euler_characteristic(), 1e-9);
    std::size_t in_rects = 0;
    for(const Surface::Rectangle& r : s.rectangles())
      in_rects += r.squarelets.size();
    EXPECT_EQ(in_rects, s.number_of_squarelets());
    std::vector<double> co;
    const pcp::Polycube_structure st = pcp::Polycube_structure::from_polycube(p, co);
    const pcp::Polycube back = st.to_polycube(co);
    EXPECT_NEAR(volume(back), volume(p), 1e-9 * volume(p));
    EXPECT_EQ(back.genus(), p.genus());
  }
  std::ostringstream summary;
  for(const auto& gc : genus_count)
    summary << " genus " << gc.first << ": " << gc.second;
  std::cout << "random polycubes by genus:" << summary.str() << '\n';
  EXPECT_GE(genus_count.size(), 2u); // the generator reaches beyond genus 0
}
