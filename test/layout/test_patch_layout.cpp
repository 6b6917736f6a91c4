// Patch layouts (issue 7): validity after construction, exact feature landing, point location
// and mapping, the specific error codes, and a stress test of random configurations.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "layout_test_util.h"
#include "test_support.h"

#include <CGAL/Polycube_cross_param/Polycube_io.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>

namespace {

namespace PCP = CGAL::Polycube_cross_param;
using namespace pcp_layout_test;
using Layout = PCP::Patch_layout<>;

PCP::Polycube box(int a, int b, int c, double sx, double sy, double sz)
{
  std::vector<PCP::Cell> v;
  for(int i = 0; i < a; ++i)
    for(int j = 0; j < b; ++j)
      for(int k = 0; k < c; ++k)
        v.push_back({{i, j, k}});
  PCP::Polycube::Grid_lines L;
  const int n[3] = {a, b, c};
  const double s[3] = {sx, sy, sz};
  for(int ax = 0; ax < 3; ++ax)
    for(int i = 0; i <= n[ax]; ++i)
      L[ax].push_back(s[ax] * i * i + i); // non-uniform lines
  return PCP::Polycube(L, v);
}

// L.map(k, q), or a test failure naming the point, the patch located and its region when the
// image is not on the other polycube (false then).
bool map_checked(const Layout& L, int k, const PCP::Polycube_point& q, PCP::Polycube_point& image)
{
  try {
    image = L.map(k, q);
    return true;
  } catch(const PCP::Error& e) {
    const PCP::Layout_location l = L.locate(k, q);
    const PCP::Layout_patch& t = L.patches()[l.patch];
    std::string region = std::to_string(t.plane);
    for(std::size_t x : t.developed_planes)
      region += " + " + std::to_string(x);
    ADD_FAILURE() << "map(" << k << ") of squarelet " << static_cast<std::size_t>(q.squarelet)
                  << " (" << q.s << ", " << q.t << ") in plane "
                  << L.surface(k).plane_map()[q.squarelet] << ": patch " << l.patch
                  << " of region " << region << ", barycentric (" << l.barycentric[0] << ", "
                  << l.barycentric[1] << ", " << l.barycentric[2] << "): " << e.what();
    return false;
  }
}

// The number of patches whose corners the whole, unrestricted planes of their region develop
// elsewhere than the layout's own development does (see independent_checks()).
std::size_t development_differs = 0;

// Checks that do not use the layout's own checker: every plane (or group of planes developed
// together) is covered exactly by its patches on both polycubes (sum of positive areas, in the
// layout's own development of each region, equals the planes' area), that development is
// isometric along every patch side (a side as long as its path's pieces on the polycube),
// features sit at their input positions, and mapping a point there and back returns it.

void independent_checks(const Layout& L, const Features& f, std::mt19937& rng)
{
  for(int k = 0; k < 2; ++k) {
    const Surface& s = L.surface(k);
    std::vector<double> plane_area(s.planes().size(), 0.0), patch_area(s.planes().size(), 0.0);
    for(std::size_t p = 0; p < s.planes().size(); ++p)
      for(auto fd : s.planes()[p].squarelets) {
        const auto g = s.lower_grid_vertex(fd);
        const int a = s.planes()[p].axis, u = (a + 1) % 3, v = (a + 2) % 3;
        const auto& Lu = s.polycube().grid_lines(u);
        const auto& Lv = s.polycube().grid_lines(v);
        plane_area[p] += (Lu[g[u] + 1] - Lu[g[u]]) * (Lv[g[v] + 1] - Lv[g[v]]);
      }
    const PCP::internal::Patch_layout_impl::Plane_geometry<Surface> geometry(s);
    // Planes developed together (a patch's plane with its developed planes) form one group; a
    // plane split between two regions joins their groups.
    std::vector<std::size_t> group(s.planes().size());
    for(std::size_t p = 0; p < group.size(); ++p)
      group[p] = p;
    auto root = [&group](std::size_t p) {
      while(group[p] != p)
        p = group[p] = group[group[p]];
      return p;
    };
    std::vector<std::pair<std::size_t, double>> own_area;
    for(std::size_t ti = 0; ti < L.patches().size(); ++ti) {
      const PCP::Layout_patch& t = L.patches()[ti];
      // The corners in the layout's own development of the patch's region.
      const auto D = L.developed_corners(k, ti);
      double det = (D[1][0] - D[0][0]) * (D[2][1] - D[0][1]) -
                   (D[1][1] - D[0][1]) * (D[2][0] - D[0][0]);
      if(s.planes()[t.plane].sign < 0)
        det = -det;
      EXPECT_GT(det, 0.0) << "patch " << ti << " polycube " << k;
      own_area.push_back({t.plane, 0.5 * det});
      // That development is isometric along the patch's sides: each side is as long as its
      // path on the polycube (the lengths of its pieces in 3D, summed).
      for(int i = 0; i < 3; ++i) {
        const PCP::Layout_path& e = L.paths()[t.paths[i]];
        double length = 0;
        for(const PCP::Path_piece& pc : e.pieces[k])
          length += std::sqrt((pc.target[0] - pc.source[0]) * (pc.target[0] - pc.source[0]) +
                              (pc.target[1] - pc.source[1]) * (pc.target[1] - pc.source[1]) +
                              (pc.target[2] - pc.source[2]) * (pc.target[2] - pc.source[2]));
        const auto& a = D[i];
        const auto& b = D[(i + 1) % 3];
        const double side = std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]));
        EXPECT_NEAR(side, length, 1e-9 * (length + 1))
            << "side " << i << " of patch " << ti << " polycube " << k;
      }
      // The whole planes developed without restriction (this test's own development) agree
      // with the layout's, except on a plane of which the region keeps only the cells on one
      // side of its common line with the centre: counted.
      const PCP::internal::Patch_layout_impl::Unfolding<Surface> U(geometry, t.plane,
                                                                   t.developed_planes);
      bool same = true;
      for(int i = 0; i < 3; ++i) {
        const auto r = U.raw(L.vertices()[t.vertices[i]].position[k]);
        same = same && r[0] == D[i][0] && r[1] == D[i][1];
      }
      if(!same)
        ++development_differs;
      for(std::size_t q : t.developed_planes)
        group[root(q)] = root(t.plane);
    }
    for(const auto& pa : own_area)
      patch_area[root(pa.first)] += pa.second;
    std::vector<double> group_area(s.planes().size(), 0.0);
    for(std::size_t p = 0; p < s.planes().size(); ++p)
      group_area[root(p)] += plane_area[p];
    for(std::size_t p = 0; p < s.planes().size(); ++p)
      EXPECT_NEAR(patch_area[p], group_area[p], 1e-9 * (group_area[p] + 1))
          << "plane group " << p << " polycube " << k;
  }
  for(std::size_t i = 0; i < f.pairs.size(); ++i) {
    const PCP::Layout_vertex& v = L.vertices()[L.feature_vertex(i)];
    const auto p0 = L.surface(0).point(f.p0[f.pairs[i].first]);
    const auto p1 = L.surface(1).point(f.p1[f.pairs[i].second]);
    EXPECT_EQ(v.position[0][0], p0.x());
    EXPECT_EQ(v.position[0][2], p0.z());
    EXPECT_EQ(v.position[1][1], p1.y());
    // The feature maps onto its partner.
    PCP::Polycube_point m;
    if(!map_checked(L, 0, f.p0[f.pairs[i].first], m))
      continue;
    const auto q = L.surface(1).point(m);
    EXPECT_LT(std::sqrt(CGAL::squared_distance(q, p1)), 1e-9) << "feature " << i;
  }
  std::uniform_int_distribution<std::size_t> sq(0, L.surface(0).number_of_squarelets() - 1);
  std::uniform_real_distribution<double> st(0, 1);
  for(int r = 0; r < 20; ++r) {
    PCP::Polycube_point q;
    q.squarelet = Surface::face_descriptor(static_cast<Surface::Mesh::size_type>(sq(rng)));
    q.s = st(rng);
    q.t = st(rng);
    PCP::Polycube_point there, back;
    if(!map_checked(L, 0, q, there) || !map_checked(L, 1, there, back))
      continue;
    EXPECT_LT(std::sqrt(CGAL::squared_distance(L.surface(0).point(back), L.surface(0).point(q))),
              1e-8);
  }
}

TEST(PatchLayout, CubeWithoutFeaturesIsValid)
{
  const Surface s0(box(1, 1, 1, 0, 0, 0)), s1(box(1, 1, 1, 0.5, 0.2, 0.1));
  const Layout L(s0, s1, {}, {}, {});
  const PCP::Layout_validity v = L.validity();
  EXPECT_TRUE(v.valid) << v.problem;
  EXPECT_EQ(L.vertices().size(), 8u);
  EXPECT_EQ(L.patches().size(), 12u);
  EXPECT_EQ(L.paths().size(), 18u);
}

TEST(PatchLayout, BoxWithFeaturesLandsExactly)
{
  std::mt19937 rng(7);
  const Surface s0(box(2, 3, 1, 0.1, 0.3, 0.0)), s1(box(2, 3, 1, 0.7, 0.0, 0.4));
  const Features f = random_features(rng, s0, 12, 0.2, 0);
  const Layout L(s0, s1, f.p0, f.p1, f.pairs);
  const PCP::Layout_validity v = L.validity();
  EXPECT_TRUE(v.valid) << v.problem;
  independent_checks(L, f, rng);
}

// A ring of 8 voxels (genus 1; its top and bottom planes are annuli): the plane graphs start
// with two components each, and V - E + F must be 0.
TEST(PatchLayout, RingGenusOne)
{
  std::vector<PCP::Cell> v;
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j)
      if(i != 1 || j != 1)
        v.push_back({{i, j, 0}});
  std::mt19937 rng(8);
  const Surface s0(with_random_lines(rng, v, 0.5, 1.5)), s1(with_random_lines(rng, v, 0.4, 2.0));
  ASSERT_EQ(s0.genus(), 1);
  for(std::size_t n : {0u, 5u, 20u}) {
    const Features f = random_features(rng, s0, n, 0.2, 0);
    const Layout L(s0, s1, f.p0, f.p1, f.pairs);
    const PCP::Layout_validity val = L.validity();
    EXPECT_TRUE(val.valid) << val.problem;
    EXPECT_EQ(static_cast<long>(L.vertices().size()) - static_cast<long>(L.paths().size()) +
                  static_cast<long>(L.patches().size()),
              0);
    independent_checks(L, f, rng);
  }
}

// The homology basis of the ring (genus 1): 2 dual loops; a closed curve around the hole on the
// top plane meets them a non-zero number of times, a small triangle inside the plane none.
TEST(PatchLayout, HomologyLoopsOnTheRing)
{
  std::vector<PCP::Cell> v;
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j)
      if(i != 1 || j != 1)
        v.push_back({{i, j, 0}});
  std::mt19937 rng(21);
  const Surface s(with_random_lines(rng, v, 0.5, 1.5));
  ASSERT_EQ(s.genus(), 1);
  using Basis = PCP::internal::Patch_layout_impl::Homology_basis<Surface>;
  using Intersector = PCP::internal::Patch_layout_impl::Loop_intersector<Surface>;
  const PCP::internal::Patch_layout_impl::Plane_geometry<Surface> g(s);
  const Basis basis(s);
  ASSERT_EQ(basis.size(), 2u);
  const Intersector x(g, basis);
  std::size_t top = s.planes().size();
  for(std::size_t p = 0; p < s.planes().size(); ++p)
    if(s.planes()[p].axis == 2 && s.planes()[p].sign > 0)
      top = p;
  ASSERT_LT(top, s.planes().size());
  const auto& L = s.polycube().all_grid_lines();
  const double z = L[2][1];
  // A point at fraction f of cell c along axis a.
  auto at = [&](int a, int c, double f) { return L[a][c] + f * (L[a][c + 1] - L[a][c]); };
  // Around the hole, through the outer ring of squarelets (away from centres and midpoints).
  const std::array<std::array<double, 3>, 4> around{{{{at(0, 0, 0.37), at(1, 0, 0.33), z}},
                                                      {{at(0, 2, 0.61), at(1, 0, 0.33), z}},
                                                      {{at(0, 2, 0.61), at(1, 2, 0.64), z}},
                                                      {{at(0, 0, 0.37), at(1, 2, 0.64), z}}}};
  std::vector<long> n(2, 0);
  for(int i = 0; i < 4; ++i)
    ASSERT_TRUE(x.add(top, around[i], around[(i + 1) % 4], n));
  EXPECT_TRUE(n[0] != 0 || n[1] != 0) << n[0] << " " << n[1];
  // A small triangle in one squarelet: contractible.
  const std::array<std::array<double, 3>, 3> small{{{{at(0, 0, 0.15), at(1, 0, 0.12), z}},
                                                     {{at(0, 0, 0.9), at(1, 0, 0.21), z}},
                                                     {{at(0, 0, 0.3), at(1, 0, 0.85), z}}}};
  std::vector<long> m(2, 0);
  for(int i = 0; i < 3; ++i)
    ASSERT_TRUE(x.add(top, small[i], small[(i + 1) % 3], m));
  EXPECT_EQ(m[0], 0);
  EXPECT_EQ(m[1], 0);
}

// The checker is not a rubber stamp: breaking a valid layout is detected.
TEST(PatchLayout, CheckerRejectsBrokenLayouts)
{
  std::mt19937 rng(3);
  const Surface s0(box(2, 2, 2, 0.1, 0.2, 0.0)), s1(box(2, 2, 2, 0.0, 0.5, 0.3));
  const Features f = random_features(rng, s0, 6, 0.1, 0);
  const Layout L(s0, s1, f.p0, f.p1, f.pairs);
  ASSERT_TRUE(L.is_valid());
  using Checker = PCP::internal::Patch_layout_impl::Layout_checker<Surface, PCP::Layout_vertex,
                                                                   PCP::Layout_path>;
  using Geometry = PCP::internal::Patch_layout_impl::Plane_geometry<Surface>;
  const Geometry g0(L.surface(0)), g1(L.surface(1));
  {
    std::vector<PCP::Layout_path> paths = L.paths();
    paths.pop_back(); // a face becomes a quadrilateral
    EXPECT_FALSE(Checker({{&g0, &g1}}, L.vertices(), paths).run().valid);
  }
  {
    // Swap the positions of two features on polycube 1 only: cyclic orders or crossings break.
    std::vector<PCP::Layout_vertex> v = L.vertices();
    std::swap(v[L.feature_vertex(0)].position[1], v[L.feature_vertex(1)].position[1]);
    std::vector<PCP::Layout_path> paths = L.paths();
    for(PCP::Layout_path& p : paths)
      for(PCP::Path_piece& pc : p.pieces[1]) {
        pc.source = v[p.source].position[1];
        pc.target = v[p.target].position[1];
      }
    const auto r = Checker({{&g0, &g1}}, v, paths).run();
    // Either the paths leave their planes, cross, or the rotations differ.
    EXPECT_FALSE(r.valid);
  }
  {
    // A corner that is not a layout vertex.
    std::vector<PCP::Layout_vertex> v = L.vertices();
    v[0].position[1][0] += 1e-3;
    EXPECT_FALSE(Checker({{&g0, &g1}}, v, L.paths()).run().valid);
  }
}

// Feature pairs in two adjacent planes: the planes are developed together around their common
// edge, paths cross it in two pieces, the layouts are valid, features land exactly, and the
// checker rejects a broken bend.
TEST(PatchLayout, CrossPlaneFeatures)
{
  std::mt19937 rng(17);
  std::size_t built = 0, two_piece = 0, developed = 0;
  for(int c = 0; c < 6; ++c) {
    const Surface s0(box(2, 2, 1, 0.1 * c, 0.2, 0.0)), s1(box(2, 2, 1, 0.0, 0.3, 0.05 * c));
    Features f = random_features(rng, s0, 4 + static_cast<std::size_t>(c), 0.1, 0);
    add_cross_plane_features(rng, s0, s1, 1 + static_cast<std::size_t>(c % 2), f);
    try {
      const Layout L(s0, s1, f.p0, f.p1, f.pairs);
      ++built;
      const PCP::Layout_validity v = L.validity();
      ASSERT_TRUE(v.valid) << v.problem;
      developed += L.number_of_developed_regions();
      EXPECT_GT(L.number_of_developed_regions(), 0u);
      independent_checks(L, f, rng);
      // The checker covers the bend: moving one bend point along the edge past the other
      // paths, or off the edge, is rejected.
      using Checker = PCP::internal::Patch_layout_impl::Layout_checker<
          Surface, PCP::Layout_vertex, PCP::Layout_path>;
      using Geometry = PCP::internal::Patch_layout_impl::Plane_geometry<Surface>;
      const Geometry g0(L.surface(0)), g1(L.surface(1));
      for(std::size_t e = 0; e < L.paths().size(); ++e)
        for(int k = 0; k < 2; ++k) {
          if(L.paths()[e].pieces[k].size() != 2)
            continue;
          ++two_piece;
          std::vector<PCP::Layout_path> paths = L.paths();
          const int axis = L.surface(k).planes()[paths[e].pieces[k][0].plane].axis;
          paths[e].pieces[k][0].target[axis] += 0.25; // off the common edge
          paths[e].pieces[k][1].source = paths[e].pieces[k][0].target;
          EXPECT_FALSE(
              Checker({{&g0, &g1}}, L.vertices(), paths).run().valid);
        }
    } catch(const PCP::Patch_layout_error& e) {
      EXPECT_NE(e.code(), PCP::Patch_layout_error_code::invalid_result) << e.what();
      std::cout << "[ layout  ] cross-plane case " << c << ": " << e.what() << '\n';
    }
  }
  std::cout << "[ layout  ] cross-plane boxes: " << built << " of 6 built, " << developed
            << " developed regions, " << two_piece << " two-piece paths\n";
  EXPECT_GE(built, 5u);
  EXPECT_GT(two_piece, 0u);
}

// A halfedge of a squarelet side whose two squarelets lie in different planes (a polycube edge).
Surface::halfedge_descriptor edge_halfedge(const Surface& s)
{
  for(auto h : s.mesh().halfedges())
    if(s.plane_map()[s.mesh().face(h)] != s.plane_map()[s.mesh().face(s.mesh().opposite(h))])
      return h;
  return Surface::halfedge_descriptor();
}

// The point at `lambda` along the squarelet side of h, exactly on it.
PCP::Polycube_point on_edge(const Surface& s, Surface::halfedge_descriptor h, double lambda)
{
  return point_on_side(s, h, lambda);
}

PCP::Patch_layout_error_code code_of(const Surface& s0, const Surface& s1, const Features& f)
{
  try {
    const Layout L(s0, s1, f.p0, f.p1, f.pairs);
  } catch(const PCP::Patch_layout_error& e) {
    return e.code();
  }
  return PCP::Patch_layout_error_code::invalid_result; // not thrown: marks "no error"
}

TEST(PatchLayout, ErrorCodes)
{
  using C = PCP::Patch_layout_error_code;
  std::mt19937 rng(11);
  const Surface s0(box(2, 2, 1, 0.1, 0.0, 0.0)), s1(box(2, 2, 1, 0.0, 0.3, 0.0));
  const Features base = random_features(rng, s0, 4, 0.0, 0);
  {
    Features f = base;
    f.pairs.push_back({9, 0});
    EXPECT_EQ(code_of(s0, s1, f), C::feature_index_out_of_range);
  }
  {
    Features f = base;
    f.pairs[1].first = f.pairs[0].first;
    EXPECT_EQ(code_of(s0, s1, f), C::same_vertex_twice);
  }
  {
    Features f = base;
    f.p0.push_back(f.p0[0]); // another index, the same point
    f.p1.push_back(f.p1[0]);
    f.p1.back().s = 0.5 * (f.p1[0].s + 0.5);
    f.pairs.push_back({f.p0.size() - 1, f.p1.size() - 1});
    EXPECT_EQ(code_of(s0, s1, f), C::coincident_features);
  }
  {
    Features f = base;
    f.p0[0].s = 0;
    f.p0[0].t = 0; // the lower corner of a squarelet: a grid vertex
    const C c = code_of(s0, s1, f);
    EXPECT_TRUE(c == C::feature_on_corner || c == C::feature_on_edge || c == C::invalid_result);
  }
  {
    // Exactly on a polycube corner.
    Features f = base;
    const PCP::Polycube_point q = s0.locate(s0.mesh().point(s0.corners().front().vertex));
    f.p0[0] = q;
    EXPECT_EQ(code_of(s0, s1, f), C::feature_on_corner);
  }
  {
    // Two features on one run of a polycube edge, in opposite orders on the two polycubes.
    Features f = base;
    const auto h = edge_halfedge(s0);
    f.p0[0] = on_edge(s0, h, 0.3);
    f.p1[0] = on_edge(s1, h, 0.7);
    f.p0[1] = on_edge(s0, h, 0.6);
    f.p1[1] = on_edge(s1, h, 0.4);
    EXPECT_EQ(code_of(s0, s1, f), C::feature_on_edge);
  }
  {
    Features f = base;
    f.p1[0].squarelet = Surface::face_descriptor(100000);
    EXPECT_EQ(code_of(s0, s1, f), C::invalid_point);
  }
  {
    // A feature in a plane on polycube 1 not adjacent to its plane on polycube 0 (the opposite
    // side of the box): the two planes cannot be developed together.
    Features f = base;
    const std::size_t p0 = s1.plane_map()[f.p1[0].squarelet];
    const std::vector<std::size_t> adj = s1.adjacent_planes(p0);
    for(auto fd : s1.mesh().faces()) {
      const std::size_t q = s1.plane_map()[fd];
      if(q != p0 && !std::binary_search(adj.begin(), adj.end(), q)) {
        f.p1[0].squarelet = fd;
        break;
      }
    }
    EXPECT_EQ(code_of(s0, s1, f), C::feature_plane_mismatch);
  }
  {
    const Surface other(box(3, 1, 1, 0, 0, 0));
    EXPECT_EQ(code_of(s0, other, base), C::different_polycubes);
  }
  // Every code has its own message and a kind.
  std::set<std::string> messages;
  for(int c = 1; c <= static_cast<int>(C::invalid_result); ++c)
    messages.insert(PCP::message(static_cast<C>(c)));
  EXPECT_EQ(messages.size(), static_cast<std::size_t>(C::invalid_result));
  EXPECT_EQ(PCP::kind(C::feature_on_edge), PCP::Failure_kind::bad_input);
  EXPECT_EQ(PCP::kind(C::construction_failed), PCP::Failure_kind::method_failed);
}

// Issue 7 Deliver 5: features exactly on a polycube edge (on both polycubes, or on one only) or
// on a polycube corner (the same on both) give valid layouts whose feature vertex lies there.
TEST(PatchLayout, FeaturesOnEdgesAndCorners)
{
  namespace I = PCP::internal::Patch_layout_impl;
  std::mt19937 rng(11);
  const Surface s0(box(2, 2, 1, 0.1, 0.0, 0.0)), s1(box(2, 2, 1, 0.0, 0.3, 0.0));
  const Features base = random_features(rng, s0, 4, 0.0, 0);
  const auto h = edge_halfedge(s0);
  const I::Plane_geometry<Surface> g0(s0), g1(s1);
  auto check = [&](const Features& f, const std::string& what, I::Point_class::Kind k0,
                   I::Point_class::Kind k1) {
    SCOPED_TRACE(what);
    try {
      const Layout L(s0, s1, f.p0, f.p1, f.pairs);
      EXPECT_TRUE(L.is_valid()) << L.validity().problem;
      std::mt19937 local(3);
      independent_checks(L, f, local);
      const PCP::Layout_vertex& v = L.vertices()[L.feature_vertex(0)];
      EXPECT_EQ(g0.classify(v.position[0]).kind, k0);
      EXPECT_EQ(g1.classify(v.position[1]).kind, k1);
      // Paths leave it into both planes of the edge (or all planes of the corner) on the side
      // where it lies on an edge.
      const int k = k0 != I::Point_class::plane_interior ? 0 : 1;
      std::set<std::size_t> planes;
      for(const PCP::Layout_path& p : L.paths()) {
        if(p.source == L.feature_vertex(0))
          planes.insert(p.pieces[k].front().plane);
        if(p.target == L.feature_vertex(0))
          planes.insert(p.pieces[k].back().plane);
      }
      EXPECT_GE(planes.size(), 2u);
      std::cout << "[ layout  ] " << what << ": " << L.patches().size() << " patches, "
                << L.number_of_developed_regions() << " developed regions\n";
    } catch(const PCP::Patch_layout_error& e) {
      ADD_FAILURE() << e.what();
    }
  };
  {
    Features f = base;
    f.p0[0] = on_edge(s0, h, 0.5);
    f.p1[0] = on_edge(s1, h, 0.4);
    check(f, "on one polycube edge on both", I::Point_class::plane_edge,
          I::Point_class::plane_edge);
  }
  {
    Features f = base;
    f.p0[0] = on_edge(s0, h, 0.5);
    f.p1[0].squarelet = s1.mesh().face(s1.mesh().opposite(h));
    f.p1[0].s = f.p1[0].t = 0.5;
    check(f, "on the edge on polycube 0, inside a squarelet next to it on polycube 1",
          I::Point_class::plane_edge, I::Point_class::plane_interior);
  }
  {
    Features f = base;
    f.p0[0].squarelet = s0.mesh().face(h);
    f.p0[0].s = 0.3;
    f.p0[0].t = 0.6;
    f.p1[0] = on_edge(s1, h, 0.5);
    check(f, "inside a squarelet on polycube 0, on its edge on polycube 1",
          I::Point_class::plane_interior, I::Point_class::plane_edge);
  }
  {
    // A corner whose located points are exactly the corner on both polycubes (s, t = 1 can
    // round the position off the grid line).
    Features f = base;
    bool found = false;
    for(const auto& c : s0.corners()) {
      f.p0[0] = s0.locate(s0.mesh().point(c.vertex));
      f.p1[0] = s1.locate(s1.mesh().point(c.vertex));
      if(s0.point(f.p0[0]) == s0.mesh().point(c.vertex) &&
         s1.point(f.p1[0]) == s1.mesh().point(c.vertex)) {
        found = true;
        break;
      }
    }
    ASSERT_TRUE(found);
    check(f, "on one polycube corner on both", I::Point_class::grid_vertex,
          I::Point_class::grid_vertex);
  }
}

// Features in an order that differs on the two polycubes: needs soft constraints; without them
// the construction says so.
TEST(PatchLayout, SwappedOrderNeedsSoftConstraints)
{
  const Surface s0(box(1, 1, 1, 0, 0, 0)), s1(box(1, 1, 1, 0, 0, 0));
  Features f;
  PCP::Polycube_point q;
  // The top face (+z) of the unit cube: find a squarelet with normal +z.
  for(auto fd : s0.mesh().faces())
    if(s0.normal_axis_map()[fd] == 2 && s0.normal_sign_map()[fd] > 0)
      q.squarelet = fd;
  // On polycube 1 the first two features are exchanged: the triangle of the three features has
  // the opposite orientation, so no triangulation without extra vertices fits both.
  const double a[3][2] = {{0.3, 0.3}, {0.7, 0.35}, {0.45, 0.7}};
  const int image[3] = {1, 0, 2};
  for(int i = 0; i < 3; ++i) {
    PCP::Polycube_point x = q, y = q;
    x.s = a[i][0];
    x.t = a[i][1];
    y.s = a[image[i]][0];
    y.t = a[image[i]][1];
    f.p0.push_back(x);
    f.p1.push_back(y);
    f.pairs.push_back({static_cast<std::size_t>(i), static_cast<std::size_t>(i)});
  }
  PCP::Patch_layout_options no_soft;
  no_soft.max_soft_constraints_per_plane = 0;
  EXPECT_EQ(code_of(s0, s1, f),
            PCP::Patch_layout_error_code::invalid_result); // builds with soft constraints
  const Layout L(s0, s1, f.p0, f.p1, f.pairs);
  EXPECT_TRUE(L.is_valid());
  EXPECT_GT(L.number_of_soft_constraints(), 0u);
  std::mt19937 rng(1);
  independent_checks(L, f, rng);
  try {
    const Layout M(s0, s1, f.p0, f.p1, f.pairs, no_soft);
    ADD_FAILURE() << "built without soft constraints";
  } catch(const PCP::Patch_layout_error& e) {
    EXPECT_EQ(e.code(), PCP::Patch_layout_error_code::unmatchable_cyclic_order);
  }
}

// Relaxation and refinement lower the energy, keep the layouts valid and the features in place.
TEST(PatchLayout, OptimizationLowersEnergy)
{
  std::mt19937 rng(5);
  std::size_t soft_cases = 0, refined = 0;
  for(int c = 0; c < 6; ++c) {
    const Pair pair = random_pair(rng, 3 + c);
    const Features f = random_features(rng, pair.s0, 12, 0.3, 0);
    Layout L(pair.s0, pair.s1, f.p0, f.p1, f.pairs);
    const double e0 = L.energy();
    EXPECT_GE(e0, 4.0);
    const PCP::Layout_optimization_report r1 = L.relax();
    EXPECT_DOUBLE_EQ(r1.energy_before, e0);
    EXPECT_LE(r1.energy_after, r1.energy_before);
    if(L.number_of_soft_constraints() > 0)
      ++soft_cases;
    EXPECT_TRUE(L.is_valid()) << L.validity().problem;
    const PCP::Layout_optimization_report r2 = L.refine();
    EXPECT_LE(r2.energy_after, r2.energy_before);
    if(r2.changes > 0) {
      ++refined;
      EXPECT_LT(r2.energy_after, r2.energy_before);
    }
    EXPECT_TRUE(L.is_valid()) << L.validity().problem;
    independent_checks(L, f, rng);
    std::cout << "[ layout  ] pair " << c << ": energy " << e0 << " -> relaxed " << r1.energy_after
              << " (" << r1.changes << " moves, " << L.number_of_soft_constraints()
              << " soft) -> refined " << r2.energy_after << " (" << r2.changes << " Steiner)\n";
  }
  EXPECT_GT(refined, 0u);
}

// Issue 7's stress test: 200 random configurations (3 to 40 pairs) on generated polycube pairs,
// with the default options (all strategies, first success kept) and with each strategy alone.
struct Stress_result
{
  std::size_t valid = 0, specific = 0, invalid = 0, soft = 0, local = 0;
  std::size_t unexpected = 0; // errors other than Patch_layout_error (test failures)
  std::size_t on_edges = 0; // feature points on a polycube edge or corner in the valid layouts
  std::map<int, std::size_t> codes;
  std::map<std::size_t, std::size_t> strategies;
};

Stress_result stress(const PCP::Patch_layout_options& base, bool independent,
                     std::size_t cross_plane = 0, bool edges = false)
{
  std::mt19937 rng(2026);
  Stress_result r;
  for(int c = 0; c < 200; ++c) {
    const Pair pair = random_pair(rng, 2 + c % 6);
    const std::size_t n = 3 + static_cast<std::size_t>(c * 37 % 38);
    Features f = random_features(rng, pair.s0, n, c % 4 == 3 ? 0.3 : 0.08, c % 4);
    if(cross_plane > 0)
      add_cross_plane_features(rng, pair.s0, pair.s1, 1 + c % cross_plane, f);
    if(edges)
      add_edge_features(rng, pair.s0, pair.s1, 1 + c % 2, c % 4, f);
    SCOPED_TRACE("configuration " + std::to_string(c));
    try {
      PCP::Patch_layout_options o = base;
      o.check_result = false; // the test checks
      const Layout L(pair.s0, pair.s1, f.p0, f.p1, f.pairs, o);
      const PCP::Layout_validity v = L.validity();
      if(v.valid) {
        ++r.valid;
        r.soft += L.number_of_soft_constraints();
        r.local += L.number_of_local_developments();
        if(edges) {
          namespace I = PCP::internal::Patch_layout_impl;
          const I::Plane_geometry<Surface> g0(L.surface(0)), g1(L.surface(1));
          for(const PCP::Layout_vertex& v : L.vertices())
            if(v.kind == PCP::Layout_vertex_kind::hard_feature)
              r.on_edges += (g0.classify(v.position[0]).kind != I::Point_class::plane_interior) +
                            (g1.classify(v.position[1]).kind != I::Point_class::plane_interior);
        }
        for(const auto& kv : L.strategy_use())
          r.strategies[kv.first] += kv.second;
        if(independent) {
          std::mt19937 local(
              static_cast<unsigned>(c)); // keeps the configurations the same with or without
          independent_checks(L, f, local);
        }
      } else {
        ++r.invalid;
        ADD_FAILURE() << "configuration " << c << ": invalid layout returned: " << v.problem;
      }
    } catch(const PCP::Patch_layout_error& e) {
      ++r.specific;
      ++r.codes[static_cast<int>(e.code())];
      if(cross_plane > 0)
        std::cout << "[ layout  ]   configuration " << c << ": " << e.what() << '\n';
      EXPECT_NE(e.code(), PCP::Patch_layout_error_code::invalid_result);
    } catch(const PCP::Error& e) { // not a layout error: a failure of the construction itself
      ++r.unexpected;
      ADD_FAILURE() << "configuration " << c << ": " << e.what();
    }
  }
  return r;
}

void print(const std::string& name, const Stress_result& r)
{
  std::cout << "[ layout  ] " << name << ": 200 configurations: " << r.valid << " valid, "
            << r.specific << " specific errors, " << r.invalid << " invalid; " << r.soft
            << " soft constraints, " << r.local << " local developments and " << r.on_edges
            << " feature points on polycube edges or corners in the valid ones\n";
  for(const auto& kv : r.codes)
    std::cout << "[ layout  ]   code " << kv.first << " ("
              << PCP::message(static_cast<PCP::Patch_layout_error_code>(kv.first))
              << "): " << kv.second << '\n';
  for(const auto& kv : r.strategies)
    std::cout << "[ layout  ]   planes triangulated by strategy " << kv.first << ": " << kv.second
              << '\n';
}

TEST(PatchLayout, StressRandomConfigurations)
{
  const Stress_result r = stress(PCP::Patch_layout_options(), true);
  print("default (margin 1e-2, exact, sounder start)", r);
  EXPECT_GE(r.valid, 190u);
  EXPECT_EQ(r.invalid, 0u);
}

// The same configurations plus 1 or 2 feature pairs lying in two adjacent planes each: accepted
// (the planes developed together, whole or locally near their common line) unless no such
// development is embedded, which has its own code; never an invalid layout.
TEST(PatchLayout, StressCrossPlaneConfigurations)
{
  development_differs = 0;
  const Stress_result r = stress(PCP::Patch_layout_options(), true, 2);
  print("with 1-2 cross-plane pairs", r);
  std::cout << "[ layout  ]   patches developed elsewhere by whole unrestricted planes: "
            << development_differs << '\n';
  std::size_t refused = 0;
  for(const auto& kv : r.codes)
    if(kv.first == static_cast<int>(PCP::Patch_layout_error_code::feature_plane_mismatch))
      refused = kv.second;
  EXPECT_EQ(r.invalid, 0u);
  std::cout << "[ layout  ]   refused (feature_plane_mismatch): " << refused << '\n';
  // Measured 187 (178 before a plane of a developed region could give its cells near another
  // plane to that plane's region, 174 before the rest of a plane cut into pieces was developed
  // with the centre and the pairs of planes were tried in other orders; 121 with whole planes
  // only, 0 before developments).
  EXPECT_GE(r.valid, 187u);
  EXPECT_GT(r.local, 0u); // some of them only through a local development
}

// The cross-plane configurations plus 1 or 2 feature pairs exactly on polycube edges (on one run
// of an edge on both polycubes; on an edge on one, inside a squarelet next to it on the other)
// or, one configuration in four, at the same polycube corner on both (issue 7 Deliver 5): a
// feature on an edge splits the boundary path there or lies on the common line of its two
// planes developed together; its paths leave it into both planes. Never an invalid layout.
// History: the sixth session's Polycube_error point_not_on_surface came from
// Patch_layout::map() (a developed point on a region's border rounded just outside it was
// lifted off the surface; Unfolding::lift() now takes the nearest point of the region). In the
// seventh session the area check failed (negative patch areas) in configurations 57, 61, 110
// and 146: it developed every patch with the whole, unrestricted planes of its region, while
// the layout develops a locally developed plane restricted to its kept cells (which decide where
// the plane is glued to the centre and on which side of their common line). Measured in the
// eighth session: 22 patches of the sweep have corners that the unrestricted development puts
// elsewhere, none in the cross-plane sweep without edge features; in the layout's own
// development (Patch_layout::developed_corners()) every patch is positive, the patches of every
// plane group add up to its area, and every patch side is exactly as long as its path on the
// polycube (so that development is an isometric unfolding along the paths). 163 of 200 valid
// (34 feature_plane_mismatch, 3 construction_failed), 0 invalid.
TEST(PatchLayout, StressEdgeAndCornerConfigurations)
{
  development_differs = 0;
  const Stress_result r = stress(PCP::Patch_layout_options(), true, 2, true);
  std::cout << "[ layout  ]   patches developed elsewhere by whole unrestricted planes: "
            << development_differs << '\n';
  print("with 1-2 cross-plane pairs and 1-2 pairs on polycube edges or a corner", r);
  EXPECT_EQ(r.invalid, 0u);
  EXPECT_EQ(r.unexpected, 0u);
  EXPECT_GE(r.valid, 163u); // measured 163
  EXPECT_GT(r.on_edges, 100u); // many valid layouts hold features on edges (282 measured)
}

// The layout inputs of the real camel/horse pair (written from `compute_feature_cross_map()`
// on camel_closed_cgal.off -> horse_closed_vhacd.off through data/polycubes/camel_horse.polycube
// with test/data/features/camel_horse_N.txt): the source polycube with its fitted grid lines
// and, per pair, the source feature's image and the preimage of the target feature's image
// (squarelet, s, t), at commit dcc73ed's cross map. 6 and 12 pairs: valid, exact, and every map
// lands on the surface. 24 pairs: still refused (pair 13, planes 11 and 18 already in two
// developed regions), which must stay that specific code until it is built.
TEST(PatchLayout, CamelHorseLayoutInputs)
{
  for(int n : {6, 12, 24}) {
    SCOPED_TRACE(n);
    std::ifstream in(pcp_test::test_data("features/camel_horse_" + std::to_string(n) +
                                         "_layout_input.txt"));
    ASSERT_TRUE(in.good());
    std::stringstream head;
    std::string line;
    while(std::getline(in, line) && line.rfind("points", 0) != 0)
      head << line << '\n';
    const Surface s(PCP::read_polycube(head, "camel_horse layout input"));
    std::size_t m = 0;
    std::istringstream(line.substr(6)) >> m;
    Features f;
    for(std::size_t i = 0; i < m; ++i) {
      std::size_t a = 0, b = 0;
      PCP::Polycube_point x, y;
      in >> a >> x.s >> x.t >> b >> y.s >> y.t;
      x.squarelet = Surface::face_descriptor(static_cast<Surface::Mesh::size_type>(a));
      y.squarelet = Surface::face_descriptor(static_cast<Surface::Mesh::size_type>(b));
      f.pairs.push_back({i, i});
      f.p0.push_back(x);
      f.p1.push_back(y);
    }
    ASSERT_TRUE(in.good());
    ASSERT_EQ(m, static_cast<std::size_t>(n));
    try {
      const Layout L(s, s, f.p0, f.p1, f.pairs);
      const PCP::Layout_validity v = L.validity();
      EXPECT_TRUE(v.valid) << v.problem;
      std::mt19937 rng(5);
      independent_checks(L, f, rng);
      std::cout << "[ layout  ] camel/horse " << n << " pairs: " << L.patches().size()
                << " patches, " << L.number_of_developed_regions() << " developed regions ("
                << L.number_of_local_developments() << " local), "
                << L.number_of_soft_constraints() << " soft constraints\n";
    } catch(const PCP::Patch_layout_error& e) {
      if(n == 24 && e.code() == PCP::Patch_layout_error_code::feature_plane_mismatch)
        std::cout << "[ layout  ] camel/horse 24 pairs refused: " << e.what() << '\n';
      else
        ADD_FAILURE() << e.what();
    }
  }
}

// Each strategy alone: how many configurations it solves (none may return an invalid layout).
TEST(PatchLayout, StressEachStrategyAlone)
{
  PCP::Patch_layout_options exact, margin, canonical;
  exact.clearance_margins = {0.0};
  exact.canonical_start = false;
  margin.clearance_margins = {1e-2};
  margin.canonical_start = false;
  canonical.clearance_margins = {};
  const Stress_result a = stress(exact, false), b = stress(margin, false),
                      c = stress(canonical, false);
  print("greedy, exact validity only", a);
  print("greedy with clearance margin 1e-2", b);
  print("sounder start only", c);
  EXPECT_EQ(a.invalid + b.invalid + c.invalid, 0u);
}

} // namespace
