// Texture transfer through the polycube map (issue 8 items 2-4): chart points on squarelets,
// forward evaluation of the map, baking a smooth function and an image texture (synthetic UVs)
// through the inverse map, the 2% transfer bound on the generated animal pair, seams of baked
// atlases, the layout of a mesh on the atlas, and the textured glTF morph.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Alignment.h>
#include <CGAL/Polycube_cross_param/Cross_map.h>
#include <CGAL/Polycube_cross_param/Polycube_io.h>
#include <CGAL/Polycube_cross_param/Polycube_labeling.h>
#include <CGAL/Polycube_cross_param/Procedural_textures.h>
#include <CGAL/Polycube_cross_param/Texture_transfer.h>
#include <CGAL/Polycube_cross_param/User_polycube_map.h>
#include <CGAL/polycube_cross_parameterize.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include "test_support.h"
#include "texture/texture_test_util.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <random>

#include <unistd.h>

namespace pcp = CGAL::Polycube_cross_param;
using pcp_test::Atlas;
using pcp_test::Surface;
using Texture_code = pcp::Texture_error_code;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Texturing = pcp::Polycube_map_texturing<>;

namespace {

// The generated blob with its certified polycube map, computed once for the suite.
struct Mapped_mesh
{
  Mesh mesh;
  std::unique_ptr<pcp::Polycube_map> map;
  std::unique_ptr<Surface> surface;
  double diagonal = 0;
};

double diagonal_of(const Mesh& m)
{
  const CGAL::Bbox_3 b = CGAL::Polygon_mesh_processing::bbox(m);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) + CGAL::square(b.zmax() - b.zmin()));
}

Kernel::Point_3 point_at(const std::vector<std::array<std::size_t, 3>>& tris, const std::vector<Kernel::Point_3>& pts,
                         std::size_t f, const std::array<double, 3>& b)
{
  const auto& t = tris[f];
  return Kernel::Point_3(b[0] * pts[t[0]].x() + b[1] * pts[t[1]].x() + b[2] * pts[t[2]].x(),
                         b[0] * pts[t[0]].y() + b[1] * pts[t[1]].y() + b[2] * pts[t[2]].y(),
                         b[0] * pts[t[0]].z() + b[1] * pts[t[1]].z() + b[2] * pts[t[2]].z());
}

// Colour by position over the bounding box of a mesh: a smooth function of range 1 per channel.
pcp::Position_color position_color_of(const Mesh& m)
{
  const CGAL::Bbox_3 b = CGAL::Polygon_mesh_processing::bbox(m);
  pcp::Position_color c;
  c.lo = {{b.xmin(), b.ymin(), b.zmin()}};
  c.hi = {{b.xmax(), b.ymax(), b.zmax()}};
  return c;
}

const Mapped_mesh& blob()
{
  static std::unique_ptr<Mapped_mesh> m;
  if(!m) {
    m = std::make_unique<Mapped_mesh>();
    EXPECT_TRUE(CGAL::IO::read_polygon_mesh(pcp_test::generated_mesh("blob.off"), m->mesh));
    const pcp::Labeling_result lr = pcp::compute_polycube_labeling(m->mesh);
    EXPECT_TRUE(lr.check.valid()) << lr.check.summary();
    m->map = std::make_unique<pcp::Polycube_map>(m->mesh, lr.labels);
    EXPECT_TRUE(m->map->polycube().has_value()) << m->map->polycube_problem();
    if(m->map->polycube())
      m->surface = std::make_unique<Surface>(*m->map->polycube());
    m->diagonal = diagonal_of(m->mesh);
  }
  return *m;
}

double distance(const Kernel::Point_3& a, const Kernel::Point_3& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

// Barycentric coordinates of a point drawn uniformly in a triangle.
std::array<double, 3> random_barycentric(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u01(0, 1);
  double x = u01(rng), y = u01(rng);
  if(x + y > 1) {
    x = 1 - x;
    y = 1 - y;
  }
  return {{1 - x - y, x, y}};
}

// The largest colour difference between an atlas seen through the map and a colour function of
// the surface, at `n` random points (a random face, uniform in it).
template <class SurfaceColor>
double worst_atlas_difference(const Texturing& tx, const Atlas& atlas, std::size_t faces, unsigned seed, int n,
                              const SurfaceColor& colour)
{
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> face(0, faces - 1);
  double worst = 0;
  for(int k = 0; k < n; ++k) {
    const std::size_t fi = face(rng);
    const std::array<double, 3> bary = random_barycentric(rng);
    worst = std::max(worst, pcp_test::color_diff(atlas.sample(tx.point_of_location(fi, bary)), colour(fi, bary)));
  }
  return worst;
}

} // namespace

TEST(TextureTransfer, PointsOfVerticesAndLocationsMatchTheMap)
{
  const Mapped_mesh& b = blob();
  ASSERT_TRUE(b.surface);
  ASSERT_TRUE(b.map->certificate().bijective) << b.map->certificate().message;
  const Texturing tx(*b.map, *b.surface, b.mesh);
  // Vertices: the located squarelet point is the map's image.
  for(std::size_t v = 0; v < num_vertices(b.mesh); ++v) {
    const pcp::Polycube_point q = tx.point_of_vertex(v);
    ASSERT_LT(distance(b.surface->point(q), b.map->image_of_original_vertex(v).point), 1e-9 * b.diagonal) << v;
  }
  // Locations: a corner gives its vertex; a centroid maps to a point whose inverse image (the
  // map's own AABB-tree inverse evaluation, independent of the forward one) is that centroid.
  const auto tris = pcp::index_triangles(b.mesh);
  std::mt19937 rng(7);
  double worst_corner = 0, worst_inverse = 0;
  for(std::size_t f = 0; f < tris.size(); f += 7) {
    for(std::size_t k = 0; k < 3; ++k) {
      std::array<double, 3> one{{0, 0, 0}};
      one[k] = 1;
      worst_corner = std::max(worst_corner, distance(b.surface->point(tx.point_of_location(f, one)),
                                                     b.surface->point(tx.point_of_vertex(tris[f][k]))));
    }
    const std::array<double, 3> bary = random_barycentric(rng);
    const pcp::Polycube_map_location loc = b.map->locate(b.surface->point(tx.point_of_location(f, bary)));
    const auto p0 = point_at(tris, pcp::vertex_points(b.mesh), f, bary);
    const auto p1 = point_at(tris, pcp::vertex_points(b.mesh), loc.original_face, loc.original_barycentric);
    worst_inverse = std::max(worst_inverse, distance(p0, p1));
  }
  EXPECT_LT(worst_corner, 1e-9 * b.diagonal);
  EXPECT_LT(worst_inverse, 1e-7 * b.diagonal);
  // A chart point far off its plane's squarelets is refused.
  EXPECT_EQ(pcp_test::code_of([&] { (void)tx.locator().locate(0, {{1e6, 1e6}}); }), Texture_code::polycube_mismatch);
  EXPECT_EQ(pcp_test::code_of([&] { (void)tx.point_of_location(num_faces(b.mesh), {{1, 0, 0}}); }), Texture_code::invalid_location);
}

void check_smooth_bake(const Mapped_mesh& b, const Surface& surface)
{
  const Texturing tx(*b.map, surface, b.mesh);
  Atlas atlas(surface); // default: about 1024 x 1024
  const auto tris = pcp::index_triangles(b.mesh);
  const auto pts = pcp::vertex_points(b.mesh);
  const pcp::Position_color f = position_color_of(b.mesh);
  const pcp::Atlas_preimages pre =
    tx.bake(atlas, [&](std::size_t face, const std::array<double, 3>& bary) { return f(point_at(tris, pts, face, bary)); });
  const std::size_t texels = surface.number_of_squarelets() * std::size_t(atlas.tile_size() * atlas.tile_size());
  EXPECT_EQ(pre.rasterized + pre.located, texels);
  EXPECT_LT(pre.located, texels / 1000 + 1) << "a certified map covers its polycube: gaps only at rounding";
  // The function through the atlas at random points of the surface.
  const double worst = worst_atlas_difference(tx, atlas, tris.size(), 3, 4000, [&](std::size_t fi, const std::array<double, 3>& bary) {
    return f(point_at(tris, pts, fi, bary));
  });
  EXPECT_LE(worst, 0.02);
  // Seamless across every squarelet edge.
  const pcp_test::Seam_report r = pcp_test::measure_seams(atlas);
  EXPECT_LE(r.gutter_vs_neighbour, 2.0 / 255 + 1e-12);
  EXPECT_LE(r.bilinear_on_edge, 2.0 / 255 + 1e-12);
  EXPECT_LE(r.across_edge, r.interior_step + 2.0 / 255 + 1e-12);
  EXPECT_EQ(atlas.clamped_corners(), 0u);
}

TEST(TextureTransfer, BakedSmoothFunctionIsSeamlessAndWithinTwoPercent)
{
  const Mapped_mesh& b = blob();
  ASSERT_TRUE(b.surface);
  check_smooth_bake(b, *b.surface);
  // The same through a subdivision of the voxel form (more, even squarelets).
  const pcp::Polycube fine = pcp::subdivide_polycube_to(*b.map->polycube(), 600);
  EXPECT_LE(fine.number_of_squarelets(), 600u);
  EXPECT_GT(fine.number_of_squarelets(), 300u);
  EXPECT_EQ(fine.euler_characteristic(), b.map->polycube()->euler_characteristic());
  check_smooth_bake(b, Surface(fine));
}

TEST(TextureTransfer, ImageTextureWithSyntheticUvsIsBakedThroughTheMap)
{
  const Mapped_mesh& b = blob();
  ASSERT_TRUE(b.surface);
  // A hand-made textured OBJ: the blob with per-corner UVs from a projection (x, y), a seam-free
  // smooth image, written and read back.
  const CGAL::Bbox_3 bb = CGAL::Polygon_mesh_processing::bbox(b.mesh);
  pcp::Textured_mesh tm;
  tm.texture = "synthetic.png";
  for(auto v : b.mesh.vertices()) {
    const auto& p = b.mesh.point(v);
    tm.positions.push_back({{p.x(), p.y(), p.z()}});
    tm.uvs.push_back({{0.1 + 0.8 * (p.x() - bb.xmin()) / (bb.xmax() - bb.xmin()),
                       0.1 + 0.8 * (p.y() - bb.ymin()) / (bb.ymax() - bb.ymin())}});
  }
  for(const auto& t : pcp::index_triangles(b.mesh)) {
    // Rotated corners: the reader must not rely on the halfedge order.
    tm.triangles.push_back({{t[1], t[2], t[0]}});
    tm.uv_triangles.push_back({{t[1], t[2], t[0]}});
  }
  pcp::Image img(128, 128, 3);
  for(int y = 0; y < 128; ++y)
    for(int x = 0; x < 128; ++x) {
      img(x, y, 0) = pcp::to_byte((x + 0.5) / 128);
      img(x, y, 1) = pcp::to_byte(1 - (y + 0.5) / 128);
      img(x, y, 2) = pcp::to_byte(0.5 + 0.4 * std::sin(6.0 * (x + y) / 128));
    }
  const std::filesystem::path dir = pcp_test::output_dir();
  pcp::write_png((dir / "synthetic.png").string(), img);
  pcp::write_textured_obj((dir / "synthetic_blob.obj").string(), tm);
  const pcp::Textured_mesh back = pcp::read_textured_obj((dir / "synthetic_blob.obj").string());
  ASSERT_EQ(back.texture, "synthetic.png");
  const Mesh reread = pcp::make_surface_mesh(back);
  ASSERT_EQ(num_faces(reread), num_faces(b.mesh));
  const pcp::Uv_image_color colour(reread, back, pcp::read_image((dir / back.texture).string()));

  // The map was computed on the blob: same vertices and faces in the same order.
  const Texturing tx(*b.map, *b.surface, reread);
  pcp::Texture_atlas_options opt;
  opt.target_size = 512;
  Atlas atlas(*b.surface, opt);
  (void)tx.bake(atlas, colour);
  const double worst = worst_atlas_difference(tx, atlas, num_faces(reread), 5, 3000, colour);
  EXPECT_LE(worst, 0.02);

  // A textured mesh that is not the mesh, or without UVs, is refused.
  pcp::Textured_mesh other = back;
  std::swap(other.triangles[0], other.triangles[1]);
  EXPECT_EQ(pcp_test::code_of([&] { pcp::Uv_image_color c(reread, other, img); }), Texture_code::invalid_location);
  pcp::Textured_mesh no_uv = back;
  no_uv.uv_triangles[3][1] = std::size_t(-1);
  EXPECT_EQ(pcp_test::code_of([&] { pcp::Uv_image_color c(reread, no_uv, img); }), Texture_code::invalid_location);
}

TEST(TextureTransfer, SourceLayoutSplitsAlmostEveryTriangle)
{
  const Mapped_mesh& b = blob();
  ASSERT_TRUE(b.surface);
  const Texturing tx(*b.map, *b.surface, b.mesh);
  const pcp::Squarelet_unfolder<> unfolder(*b.surface);
  std::vector<pcp::Polycube_point> points;
  for(std::size_t v = 0; v < num_vertices(b.mesh); ++v)
    points.push_back(tx.point_of_vertex(v));
  const auto tris = pcp::index_triangles(b.mesh);
  const pcp::Polycube_uv_layout layout = pcp::layout_on_polycube(unfolder, tris, points);
  // Every polycube corner is the image of a refined-mesh vertex, but an input triangle split by
  // the map can still have a straight image over a corner: those few are clamped.
  EXPECT_LT(layout.clamped.size(), tris.size() / 100 + 1) << layout.clamped.size();
  std::cout << "blob source layout: " << layout.clamped.size() << " of " << tris.size() << " triangles clamped, "
            << layout.far.size() << " unfolded far\n";
  ASSERT_EQ(layout.triangles.size(), tris.size());
  // The pieces cover each triangle: their areas in 3D add up to the triangle's.
  Atlas atlas(*b.surface);
  const pcp::Textured_mesh tm = pcp::make_textured_mesh(layout.split, layout.triangles, pcp::vertex_points(b.mesh), atlas, "t.png");
  auto area = [](const std::array<double, 3>& a, const std::array<double, 3>& p, const std::array<double, 3>& q) {
    const double u[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]}, w[3] = {q[0] - a[0], q[1] - a[1], q[2] - a[2]};
    const double c[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    return 0.5 * std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  };
  double pieces = 0, whole = 0;
  for(const auto& t : tm.triangles)
    pieces += area(tm.positions[t[0]], tm.positions[t[1]], tm.positions[t[2]]);
  const auto pts = pcp::vertex_points(b.mesh);
  for(const auto& t : tris)
    whole += area({{pts[t[0]].x(), pts[t[0]].y(), pts[t[0]].z()}}, {{pts[t[1]].x(), pts[t[1]].y(), pts[t[1]].z()}},
                  {{pts[t[2]].x(), pts[t[2]].y(), pts[t[2]].z()}});
  EXPECT_NEAR(pieces, whole, 1e-9 * whole);
  // Every corner's UV is inside its own tile.
  for(std::size_t k = 0; k < tm.uv_triangles.size(); ++k)
    for(std::size_t c = 0; c < 3; ++c) {
      const std::optional<pcp::Polycube_point> q = atlas.point_at_uv(tm.uvs[tm.uv_triangles[k][c]], 1e-6);
      ASSERT_TRUE(q.has_value());
      EXPECT_EQ(q->squarelet, layout.split.triangles[k].squarelet);
    }
}

namespace {

// A smooth function of the source's position (colour by position) baked into the atlas of the
// source polycube (`Polycube_texture_transfer`: its grid subdivided into at most `max_squarelets`
// even squarelets, the programs' default 760, or 0: the map's own squarelets) and carried to the
// target through the cross map: at every corner of the textured target that is a target vertex
// (outside clamped triangles), the texture there differs from the function at the corresponding
// source point by at most 2% of its range; the atlas's gutters are seamless (2/255). At most
// `max_clamped` target triangles are clamped. Returns the largest difference.
double expect_transfer_within_two_percent(const Mesh& a, const Mesh& t, const pcp::Cross_map_result& cm,
                                          const std::string& name, std::size_t max_clamped, std::size_t max_squarelets)
{
  EXPECT_TRUE(cm.failure.empty()) << name << ": " << cm.failure;
  EXPECT_TRUE(cm.source_map && cm.source_map->polycube()) << name;
  EXPECT_EQ(cm.target_to_source.size(), num_vertices(t)) << name;
  if(!cm.failure.empty() || !cm.source_map || !cm.source_map->polycube() || cm.target_to_source.size() != num_vertices(t))
    return 1;
  pcp::Texture_transfer_options options;
  options.max_squarelets = max_squarelets;
  pcp::Polycube_texture_transfer<> transfer(*cm.source_map, a, options);
  const Atlas& atlas = transfer.atlas();
  const auto stris = pcp::index_triangles(a);
  const auto spts = pcp::vertex_points(a);
  const pcp::Position_color f = position_color_of(a);
  const pcp::Atlas_preimages pre =
      transfer.bake([&](std::size_t face, const std::array<double, 3>& b) { return f(point_at(stris, spts, face, b)); });
  const pcp_test::Seam_report seams = pcp_test::measure_seams(atlas);
  EXPECT_LE(seams.gutter_vs_neighbour, 2.0 / 255 + 1e-12) << name;
  EXPECT_LE(seams.bilinear_on_edge, 2.0 / 255 + 1e-12) << name;
  // Target UVs from the target vertices' points on the source polycube.
  const auto ttris = pcp::index_triangles(t);
  const pcp::Polycube_uv_layout layout = transfer.layout_of_locations(ttris, cm.target_to_source);
  EXPECT_LE(layout.clamped.size(), max_clamped) << name;
  std::vector<bool> clamped(ttris.size(), false);
  for(std::size_t k : layout.clamped)
    clamped[k] = true;
  const pcp::Textured_mesh tm = pcp::make_textured_mesh(layout.split, layout.triangles, pcp::vertex_points(t), atlas, "t.png");
  // At every corner that is a target vertex: the texture there against the function at the
  // corresponding source point.
  // (Corners of clamped triangles have approximate UVs by design: they are counted above.)
  double worst = 0;
  std::size_t checked = 0;
  std::vector<double> vertex_error(num_vertices(t), 0.0); // per target vertex, over its checked corners
  std::vector<std::size_t> vertex_piece(num_vertices(t), 0);
  for(std::size_t k = 0; k < tm.triangles.size(); ++k)
    for(std::size_t c = 0; c < 3; ++c) {
      const pcp::Split_vertex& sv = layout.split.vertices[tm.triangles[k][c]];
      if(sv.source_vertex == std::size_t(-1) || clamped[layout.split.triangles[k].source])
        continue;
      const std::array<double, 2> uv = tm.uvs[tm.uv_triangles[k][c]];
      const std::array<double, 4> s = pcp::sample_uv(atlas.image(), uv[0], uv[1]);
      const double d = pcp_test::color_diff({{s[0], s[1], s[2]}}, f(cm.target_to_source[sv.source_vertex].point));
      worst = std::max(worst, d);
      if(d >= vertex_error[sv.source_vertex]) {
        vertex_error[sv.source_vertex] = d;
        vertex_piece[sv.source_vertex] = k;
      }
      ++checked;
    }
  // Where the largest differences sit: the five worst vertices, their point in the atlas's tile
  // (in texels from the tile's nearest side) and the source distance between the preimages of
  // its texel and the next one (over the source's bounding-box diagonal).
  {
    std::vector<std::size_t> order(vertex_error.size());
    for(std::size_t v = 0; v < order.size(); ++v)
      order[v] = v;
    const std::size_t n = std::min<std::size_t>(5, order.size());
    std::partial_sort(order.begin(), order.begin() + std::ptrdiff_t(n), order.end(),
                      [&](std::size_t x, std::size_t y) { return vertex_error[x] > vertex_error[y]; });
    const int S = atlas.tile_size();
    for(std::size_t i = 0; i < n; ++i) {
      const std::size_t v = order[i];
      const pcp::Split_triangle& st = layout.split.triangles[vertex_piece[v]];
      pcp::Polycube_point q = st.corners[0];
      for(std::size_t c = 0; c < 3; ++c)
        if(layout.split.vertices[st.vertices[c]].source_vertex == v)
          q = st.corners[c];
      const double to_side = std::min({q.s, 1 - q.s, q.t, 1 - q.t}) * S;
      const int i0 = std::clamp(int(q.s * S), 0, S - 2), j0 = std::clamp(int(q.t * S), 0, S - 2);
      auto preimage = [&](int i, int j) {
        const std::size_t id = (std::size_t(q.squarelet) * std::size_t(S) + std::size_t(j)) * std::size_t(S) + std::size_t(i);
        return point_at(stris, spts, pre.faces[id], pre.barycentric[id]);
      };
      const double stretch = distance(preimage(i0, j0), preimage(i0 + 1, j0)) / diagonal_of(a);
      std::cout << "  " << name << " vertex " << v << ": " << vertex_error[v] * 255 << "/255 at squarelet "
                << std::size_t(q.squarelet) << " (" << q.s << ", " << q.t << "), " << to_side
                << " texels from its tile's side, a texel step " << stretch << " of the source's diagonal there; source point ("
                << cm.target_to_source[v].point << ")\n";
    }
    std::ofstream(pcp_test::output_dir() / (name + "_vertex_error.txt")) << [&] {
      std::string out;
      for(double e : vertex_error)
        out += std::to_string(e * 255) + "\n";
      return out;
    }();
  }
  EXPECT_GT(checked, 3 * num_vertices(t) - 3 * max_clamped) << name;
  EXPECT_LE(worst, 0.02) << name;
  std::cout << name << " (atlas " << atlas.width() << " x " << atlas.height() << ", " << transfer.surface().number_of_squarelets()
            << " squarelets of " << atlas.tile_size() << "^2): " << layout.clamped.size() << " of " << ttris.size()
            << " target triangles clamped, "
            << layout.far.size() << " unfolded across more than two squarelet edges; largest difference at " << checked
            << " corners: " << worst * 255 << "/255; seams: gutter " << seams.gutter_vs_neighbour * 255
            << "/255, bilinear on edges " << seams.bilinear_on_edge * 255 << "/255 over " << seams.edges << " edges\n";
  pcp::write_textured_obj((pcp_test::output_dir() / (name + "_textured.obj")).string(), tm);
  const pcp::Textured_mesh back = pcp::read_textured_obj((pcp_test::output_dir() / (name + "_textured.obj")).string());
  EXPECT_EQ(back.triangles.size(), tm.triangles.size()) << name;
  EXPECT_EQ(back.texture, "t.png") << name;
  return worst;
}

// The cross map of a shared-mesh pair through a shipped pair polycube (data/polycubes/...): both
// meshes labelled with its structure, the target after the alignment.
pcp::Cross_map_result cross_map_through_polycube(const Mesh& a, const Mesh& t, const std::string& polycube_name)
{
  const pcp::Polycube user = pcp::read_polycube(std::string(PCP_TEST_DATA_DIR) + "/../../data/polycubes/" + polycube_name);
  const pcp::Alignment al = pcp::align_meshes(a, t, {});
  Mesh aligned = t;
  for(auto v : vertices(aligned)) {
    const Kernel::Point_3& p = aligned.point(v);
    const std::array<double, 3> q = pcp::transform_point(al.matrix, {{p.x(), p.y(), p.z()}});
    aligned.point(v) = Kernel::Point_3(q[0], q[1], q[2]);
  }
  const pcp::User_polycube_labeling ls = pcp::label_mesh_from_polycube(a, user);
  const pcp::User_polycube_labeling lt = pcp::label_mesh_from_polycube(aligned, user);
  EXPECT_TRUE(ls.pairing.shared) << polycube_name << ": " << pcp::structure_problem(ls);
  EXPECT_TRUE(lt.pairing.shared) << polycube_name << ": " << pcp::structure_problem(lt);
  pcp::Cross_map_options o;
  o.source_labels = ls.labels;
  o.target_labels = lt.labels;
  return pcp::compute_cross_map(a, t, al.matrix, o);
}

} // namespace

TEST(TextureTransfer, AnimalPairCarriesASmoothFunctionWithinTwoPercent)
{
  Mesh a, t;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(pcp_test::generated_mesh("animal_a.off"), a));
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(pcp_test::generated_mesh("animal_b.off"), t));
  const pcp::Alignment al = pcp::align_meshes(a, t, {});
  const pcp::Cross_map_result cm = pcp::compute_cross_map(a, t, al.matrix);
  // The map's own squarelets (measured: 47 of 8824 clamped, 3.37/255) and the programs' even
  // subdivision (51 clamped, 2.19/255).
  expect_transfer_within_two_percent(a, t, cm, "animal_b_own_squarelets", num_faces(t) / 50 + 1, 0);
  expect_transfer_within_two_percent(a, t, cm, "animal_b", num_faces(t) / 50 + 1, 760);
}

// The real pairs through their shipped polycubes (issue 8 acceptance on camel -> horse and
// spot -> blub): seamless atlas, the smooth function within 2% on the target.
TEST(TextureTransfer, RealPairsCarryASmoothFunctionWithinTwoPercent)
{
  PCP_REQUIRE_MESH_DIR();
  const std::array<std::array<const char*, 3>, 2> pairs{{{{"camel_closed_cgal.off", "horse_closed_vhacd.off", "camel_horse.polycube"}},
                                                         {{"spot.obj", "blub_cinolib.obj", "spot_blub.polycube"}}}};
  for(const auto& pr : pairs) {
    Mesh a, t;
    ASSERT_TRUE(CGAL::IO::read_polygon_mesh(pcp_test::shared_mesh(pr[0]), a)) << pr[0];
    ASSERT_TRUE(CGAL::IO::read_polygon_mesh(pcp_test::shared_mesh(pr[1]), t)) << pr[1];
    const pcp::Cross_map_result cm = cross_map_through_polycube(a, t, pr[2]);
    EXPECT_TRUE(cm.bijective) << pr[0] << " -> " << pr[1];
    const std::string name = std::filesystem::path(pr[1]).stem().string() + "_from_" + std::filesystem::path(pr[0]).stem().string();
    // The programs' atlas: the grid subdivided into at most 760 even squarelets. Measured: horse
    // 2.86/255 (61 of 39698 clamped), blub 0.51/255 (20 of 14208). On the map's own squarelets
    // (`max_squarelets` 0, not asserted) the horse was 5.08/255 and is 5.49/255 with this
    // session's maps, over the 5.1 of 2%: the largest differences sit at vertices on squarelet
    // edges between a fine and a coarse tile (a texel of squarelet 121 spans 1.3e-4 of the camel's
    // diagonal, one of its neighbour 119 7.8e-3), where the bilinear lookup mixes the last texel
    // with a gutter texel that stands for a point far across the edge.
    expect_transfer_within_two_percent(a, t, cm, name, num_faces(t) / 200 + 1, 760);
  }
}

// Issue 8 Deliver 3, "feature layouts included": with feature pairs the target's UVs come from
// the feature-constrained cross map of the entry function, so the textured target shows at each
// target feature the colour the source has at its partner. The animal pair with three features
// on the back and the flanks (they land: test_program's FeaturePairsLandExactlyThroughTheLayouts);
// colour by position, a smooth function of range 1 per channel.
TEST(TextureTransfer, FeaturePairsCarryTheTextureThroughTheLayouts)
{
  Mesh a, t;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(pcp_test::generated_mesh("animal_a.off"), a));
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(pcp_test::generated_mesh("animal_b.off"), t));
  pcp::Cross_parameterization_options o;
  o.features = pcp::read_feature_file(pcp_test::test_data("features/animal_pair_body_3.txt"));
  const pcp::Cross_parameterization_result r = CGAL::polycube_cross_parameterize(a, t, o);
  ASSERT_TRUE(r.computed()) << r.failure;
  ASSERT_TRUE(r.feature_layout) << r.feature_layout_failure;
  ASSERT_TRUE(r.feature_max_error && r.feature_max_error_without_layout);
  EXPECT_LE(*r.feature_max_error, 1e-9);
  EXPECT_GT(*r.feature_max_error_without_layout, *r.feature_max_error);
  const pcp::Cross_map_result& cm = r.cross_map;
  ASSERT_TRUE(cm.source_map && cm.source_map->polycube());
  ASSERT_EQ(cm.target_to_source.size(), num_vertices(t));
  pcp::Polycube_texture_transfer<> transfer(*cm.source_map, a);
  const pcp::Position_color f = position_color_of(a);
  transfer.bake(pcp::Surface_point_color<pcp::Position_color>(a, f));
  const pcp::Polycube_uv_layout target_layout = transfer.layout_of_locations(pcp::index_triangles(t), cm.target_to_source);
  const pcp::Polycube_uv_layout source_layout = transfer.layout_of_vertices(pcp::index_triangles(a));
  const auto pairs = pcp::locate_feature_pairs(o.features, a, t);
  ASSERT_EQ(pairs.size(), 3u);
  const pcp::Image& image = transfer.atlas().image();
  double worst_own = 0, worst_atlas = 0;
  for(const auto& p : pairs) {
    const std::optional<std::array<double, 2>> tuv =
        pcp::uv_at(target_layout, transfer.atlas(), std::size_t(p.target.first), p.target.second);
    const std::optional<std::array<double, 2>> suv =
        pcp::uv_at(source_layout, transfer.atlas(), std::size_t(p.source.first), p.source.second);
    ASSERT_TRUE(tuv && suv) << "feature of line " << p.line;
    const std::array<double, 4> tc = pcp::sample_uv(image, (*tuv)[0], (*tuv)[1]);
    const std::array<double, 4> sc = pcp::sample_uv(image, (*suv)[0], (*suv)[1]);
    const pcp::Color target_colour{{tc[0], tc[1], tc[2]}};
    worst_own = std::max(worst_own, pcp_test::color_diff(target_colour, f(p.source_point)));
    worst_atlas = std::max(worst_atlas, pcp_test::color_diff(target_colour, {{sc[0], sc[1], sc[2]}}));
  }
  std::cout << "[texture] features through the layouts (max error " << *r.feature_max_error << ", plain map "
            << *r.feature_max_error_without_layout << "): the textured target at its features against the source's "
            << "function at the partners " << worst_own * 255 << "/255, against the textured source " << worst_atlas * 255
            << "/255\n";
  EXPECT_LE(worst_own, 2.0 / 255);
  EXPECT_LE(worst_atlas, 2.0 / 255);
  // uv_at() at a corner of a laid-out triangle gives that vertex's UV (one of its copies), and
  // every point of a triangle that is not clamped is in one of its pieces.
  const auto ttris = pcp::index_triangles(t);
  std::vector<bool> clamped(ttris.size(), false);
  for(std::size_t k : target_layout.clamped)
    clamped[k] = true;
  std::size_t found = 0, tried = 0;
  for(std::size_t tri = 0; tri < ttris.size(); tri += 13) {
    if(clamped[tri])
      continue;
    ++tried;
    found += pcp::uv_at(target_layout, transfer.atlas(), tri, {{0.2, 0.3, 0.5}}).has_value();
    const std::optional<std::array<double, 2>> c0 = pcp::uv_at(target_layout, transfer.atlas(), tri, {{1, 0, 0}});
    ASSERT_TRUE(c0) << tri;
    const pcp::Polycube_point q = transfer.texturing().point_of_location(cm.target_to_source[ttris[tri][0]].face,
                                                                         cm.target_to_source[ttris[tri][0]].barycentric);
    const std::array<double, 4> at_uv = pcp::sample_uv(image, (*c0)[0], (*c0)[1]);
    EXPECT_LE(pcp_test::color_diff({{at_uv[0], at_uv[1], at_uv[2]}}, transfer.atlas().sample(q)), 1e-6) << tri;
  }
  EXPECT_EQ(found, tried);
  EXPECT_FALSE(pcp::uv_at(target_layout, transfer.atlas(), ttris.size(), {{1, 0, 0}}).has_value());
}

#ifdef PCP_HAVE_TINYGLTF
TEST(TextureTransfer, TexturedMorphGlbCarriesUvsAndTheImage)
{
  const Mapped_mesh& b = blob();
  ASSERT_TRUE(b.surface);
  const Texturing tx(*b.map, *b.surface, b.mesh);
  pcp::Texture_atlas_options opt;
  opt.target_size = 256;
  Atlas atlas(*b.surface, opt);
  const pcp::Position_color f = position_color_of(b.mesh);
  const auto tris = pcp::index_triangles(b.mesh);
  const auto pts = pcp::vertex_points(b.mesh);
  (void)tx.bake(atlas, [&](std::size_t face, const std::array<double, 3>& bary) { return f(point_at(tris, pts, face, bary)); });
  std::vector<pcp::Polycube_point> points;
  for(std::size_t v = 0; v < pts.size(); ++v)
    points.push_back(tx.point_of_vertex(v));
  const pcp::Polycube_uv_layout layout = pcp::layout_on_polycube(pcp::Squarelet_unfolder<>(*b.surface), tris, points);
  const pcp::Morph_texture texture = pcp::make_morph_texture(layout, atlas);
  std::vector<Kernel::Point_3> doubled;
  for(const auto& p : pts)
    doubled.emplace_back(2 * p.x(), 2 * p.y() + 1, 2 * p.z());
  const pcp::Linear_interpolation<Kernel::Point_3> morph(pts, doubled);
  const std::string path = (pcp_test::output_dir() / "textured_morph.glb").string();
  pcp::write_morph_glb(path, texture, morph, 3);

  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, path)) << err;
  ASSERT_EQ(model.images.size(), 1u);
  EXPECT_EQ(model.images[0].mimeType, "image/png");
  EXPECT_EQ(model.images[0].width, atlas.width());
  EXPECT_EQ(model.images[0].height, atlas.height());
  ASSERT_EQ(model.materials.size(), 1u);
  EXPECT_EQ(model.materials[0].pbrMetallicRoughness.baseColorTexture.index, 0);
  const tinygltf::Primitive& prim = model.meshes[0].primitives[0];
  EXPECT_EQ(prim.material, 0);
  ASSERT_EQ(prim.attributes.count("TEXCOORD_0"), 1u);
  EXPECT_EQ(prim.targets.size(), 2u);
  const tinygltf::Accessor& acc = model.accessors[std::size_t(prim.attributes.at("TEXCOORD_0"))];
  ASSERT_EQ(acc.count, texture.uvs.size());
  const tinygltf::BufferView& view = model.bufferViews[std::size_t(acc.bufferView)];
  const float* st = reinterpret_cast<const float*>(model.buffers[0].data.data() + view.byteOffset + acc.byteOffset);
  double worst = 0;
  for(std::size_t i = 0; i < texture.uvs.size(); ++i)
    worst = std::max({worst, std::fabs(st[2 * i] - texture.uvs[i][0]), std::fabs(st[2 * i + 1] - (1 - texture.uvs[i][1]))});
  EXPECT_LT(worst, 1e-6);
  // The embedded image decodes to the atlas, byte for byte.
  ASSERT_EQ(model.images[0].image.size(), std::size_t(atlas.width()) * std::size_t(atlas.height()) * std::size_t(model.images[0].component));
  bool same = model.images[0].component == 3 || model.images[0].component == 4;
  for(int y = 0; y < atlas.height() && same; y += 7)
    for(int x = 0; x < atlas.width() && same; x += 5)
      for(int c = 0; c < 3; ++c)
        same = same && model.images[0].image[(std::size_t(y) * std::size_t(atlas.width()) + std::size_t(x)) *
                                               std::size_t(model.images[0].component) + std::size_t(c)] == atlas.image()(x, y, c);
  EXPECT_TRUE(same);
  // A texture naming a missing morph vertex is refused.
  pcp::Morph_texture bad = texture;
  bad.vertex_sources[0][0] = pts.size();
  bad.vertex_weights[0] = {{1, 0, 0}};
  EXPECT_THROW(pcp::write_morph_glb(path, bad, morph, 3), pcp::Cross_parameterization_error);
}
#endif

// The transfer object of the programs: the checkerboard a source without texture gets is what
// the atlas shows at the source's points, and its layouts are those of layout_on_polycube().
TEST(TextureTransfer, TransferObjectBakesTheCheckerboardAndLaysOutMeshes)
{
  const Mapped_mesh& b = blob();
  ASSERT_TRUE(b.surface);
  pcp::Texture_transfer_options options;
  options.max_squarelets = 0; // the map's own polycube: the same surface as b.surface
  options.checker_cells = 6;
  pcp::Polycube_texture_transfer<> transfer(*b.map, b.mesh, options);
  EXPECT_EQ(transfer.surface().number_of_squarelets(), b.surface->number_of_squarelets());
  const pcp::Source_texture none; // no UVs, no image: procedural
  EXPECT_FALSE(none.has_image());
  const pcp::Atlas_preimages& pre = transfer.bake_source(b.mesh, none);
  EXPECT_EQ(pre.rasterized + pre.located, transfer.preimages().faces.size());
  const pcp::Checkerboard_3d checker = pcp::checkerboard_of(b.mesh, options.checker_cells);
  EXPECT_NEAR(checker.cell_size, b.diagonal / 6, 1e-12 * b.diagonal);
  const pcp::Surface_point_color<pcp::Checkerboard_3d> colour(b.mesh, checker);
  // At face centroids away from the cube boundaries the atlas shows the checker's colour.
  const auto tris = pcp::index_triangles(b.mesh);
  const auto pts = pcp::vertex_points(b.mesh);
  std::size_t tested = 0, matching = 0;
  const std::array<double, 3> centre{{1.0 / 3, 1.0 / 3, 1.0 / 3}};
  for(std::size_t f = 0; f < tris.size(); ++f) {
    const Kernel::Point_3 c = point_at(tris, pts, f, centre);
    EXPECT_EQ(colour(f, centre), checker(c));
    bool inside = true; // the centroid farther than a texel's worth from every cube face
    for(double x : {c.x() - checker.origin[0], c.y() - checker.origin[1], c.z() - checker.origin[2]}) {
      const double r = x / checker.cell_size - std::floor(x / checker.cell_size);
      inside = inside && r > 0.1 && r < 0.9;
    }
    if(!inside)
      continue;
    ++tested;
    matching += pcp_test::color_diff(transfer.atlas().sample(transfer.texturing().point_of_location(f, centre)),
                                     checker(c)) < 0.05;
  }
  std::cout << "[texture] checkerboard at " << tested << " centroids: " << matching << " match\n";
  ASSERT_GT(tested, tris.size() / 4);
  EXPECT_GE(matching, tested * 95 / 100);
  // Layouts: the source's own vertices, and the same through locations (each vertex as a corner
  // of one of its faces) give the triangles layout_on_polycube() gives.
  const pcp::Polycube_uv_layout by_vertices = transfer.layout_of_vertices(tris);
  std::vector<pcp::Polycube_point> points;
  for(std::size_t v = 0; v < pts.size(); ++v)
    points.push_back(transfer.texturing().point_of_vertex(v));
  const pcp::Polycube_uv_layout direct =
      pcp::layout_on_polycube(pcp::Squarelet_unfolder<>(transfer.surface()), tris, points);
  EXPECT_EQ(by_vertices.split.triangles.size(), direct.split.triangles.size());
  EXPECT_EQ(by_vertices.clamped, direct.clamped);
  struct Location
  {
    std::size_t face;
    std::array<double, 3> barycentric;
  };
  std::vector<Location> locations(pts.size(), Location{0, {{0, 0, 0}}});
  for(std::size_t f = 0; f < tris.size(); ++f)
    for(std::size_t k = 0; k < 3; ++k) {
      locations[tris[f][k]].face = f;
      locations[tris[f][k]].barycentric = {{0, 0, 0}};
      locations[tris[f][k]].barycentric[k] = 1;
    }
  const pcp::Polycube_uv_layout by_locations = transfer.layout_of_locations(tris, locations);
  EXPECT_EQ(by_locations.triangles.size(), tris.size());
  // A vertex on a squarelet edge may be located in the squarelet on the other side, so the split
  // (and which triangles are clamped, 0 here against 2 by vertices) may differ slightly.
  const double pieces = double(direct.split.triangles.size());
  EXPECT_NEAR(double(by_locations.split.triangles.size()), pieces, 0.01 * pieces);
  EXPECT_LE(by_locations.clamped.size(), tris.size() / 100);
}

TEST(TextureTransfer, SourceTextureOfObjMtlAndOtherFiles)
{
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("pcp_source_texture_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "sub");
  {
    std::ofstream obj(dir / "quad.obj");
    obj << "mtllib sub/quad.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl m\n"
           "f 1/1 2/2 3/3 4/4\n";
    std::ofstream mtl(dir / "sub" / "quad.mtl");
    mtl << "newmtl m\nmap_Kd skin.png\n";
    std::ofstream part(dir / "part.obj");
    part << "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nf 1/1 2/1 3\n";
  }
  // The OBJ's mtllib names an MTL in a sub-folder: the image is relative to the MTL's folder.
  pcp::Source_texture t = pcp::read_source_texture((dir / "quad.obj").string());
  EXPECT_TRUE(t.has_uvs);
  EXPECT_EQ(t.textured.triangles.size(), 2u);
  EXPECT_TRUE(t.has_image());
  EXPECT_EQ(std::filesystem::path(t.image_file), dir / "sub" / "skin.png");
  // An image given replaces the MTL's.
  t = pcp::read_source_texture((dir / "quad.obj").string(), "other.png");
  EXPECT_EQ(t.image_file, "other.png");
  // A corner without UVs: no image texture (procedural), and an image given is refused.
  t = pcp::read_source_texture((dir / "part.obj").string());
  EXPECT_FALSE(t.has_uvs);
  EXPECT_FALSE(t.has_image());
  EXPECT_EQ(pcp_test::code_of([&] { pcp::read_source_texture((dir / "part.obj").string(), "x.png"); }),
            Texture_code::invalid_location);
  // Not an OBJ: nothing read.
  t = pcp::read_source_texture(pcp_test::generated_mesh("blob.off"));
  EXPECT_TRUE(t.textured.triangles.empty());
  EXPECT_FALSE(t.has_image());
  std::filesystem::remove_all(dir);
}
