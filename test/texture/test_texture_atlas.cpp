// Polycube texture atlas: layout, UV round trips, baking, seamless gutters (texels and bilinear
// lookups across every squarelet edge, on the whole polycube corpus), PNG I/O, error codes.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Image_io.h>
#include <CGAL/Polycube_cross_param/Polycube_construction.h>
#include <CGAL/Polycube_cross_param/Polycube_texture_atlas.h>
#include <CGAL/Polycube_cross_param/Procedural_textures.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include "polycube/polycube_corpus.h"
#include "test_support.h"
#include "texture/texture_test_util.h"

#include <chrono>
#include <random>
#include <set>

namespace pcp = CGAL::Polycube_cross_param;
using pcp_test::Atlas;
using pcp_test::face_descriptor;
using pcp_test::Point_3;
using pcp_test::Surface;
using Texture_code = pcp::Texture_error_code;

namespace {

const double tolerance = 2.0 / 255.0 + 1e-12;

pcp::Polycube L_shape() { return pcp::Polycube::unit({{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}}); }

pcp::Polycube ring_8()
{
  return pcp::Polycube::unit(pcp_test::box_minus(3, 3, 1, [](int i, int j, int) { return i == 1 && j == 1; }));
}

using pcp_test::code_of;

// Every seam check on one polycube, for a smooth function and for a checkerboard.
void check_seamless(const std::string& name, const pcp::Polycube& p, const pcp::Texture_atlas_options& opt)
{
  SCOPED_TRACE(name);
  const Surface s(p);
  Atlas smooth(s, opt);
  smooth.bake_from_position(pcp::position_color(p));
  const pcp_test::Seam_report r = pcp_test::measure_seams(smooth);
  EXPECT_EQ(r.edges, s.mesh().number_of_edges());
  EXPECT_LE(r.gutter_vs_neighbour, tolerance);
  // Adjacent texels across an edge differ by the function's variation over one texel: within
  // 2/255 wherever adjacent texels inside a tile do (the default ~1024 x 1024 atlas on the small
  // polycubes); always within the steps inside a tile (below).
  if(r.interior_step <= tolerance) {
    EXPECT_LE(r.across_edge, tolerance);
  }
  if(opt.tile_size == 0 && p.is_unit()) {
    EXPECT_LE(r.interior_step, tolerance);
  }
  EXPECT_LE(r.bilinear_on_edge, tolerance);
  EXPECT_EQ(smooth.clamped_corners(), 0u);
  EXPECT_LE(r.bilinear_both_sides, tolerance);
  // No seam means the step across an edge is no larger than steps inside a tile (+ rounding).
  EXPECT_LE(r.across_edge, r.interior_step + 1.0 / 255 + 1e-12);

  // A discontinuous pattern crossing the edges: the gutters still copy exactly, and lookups on
  // an edge still agree from both sides.
  // (Contrast 0.25: the corner blocks at saddles never need clamping, see clamped_corners().)
  pcp::Checkerboard_3d cb;
  cb.cell_size = 0.37 * (p.grid_lines(0).back() - p.grid_lines(0).front()) / p.number_of_cells(0);
  cb.origin = {{0.11, -0.05, 0.07}};
  cb.first = {{0.375, 0.5, 0.625}};
  cb.second = {{0.625, 0.25, 0.375}};
  Atlas checker(s, opt);
  checker.bake_from_position(cb);
  const pcp_test::Seam_report c = pcp_test::measure_seams(checker);
  EXPECT_LE(c.gutter_vs_neighbour, tolerance);
  EXPECT_LE(c.bilinear_on_edge, tolerance);
  EXPECT_LE(c.bilinear_both_sides, tolerance);
  EXPECT_EQ(checker.clamped_corners(), 0u);
  if(name == "ring_8" || name == "unit_cube" || name == "L_shape" || name == "torus_polycube_default")
    std::cout << "[ seams    ] " << name << ": S = " << smooth.tile_size() << ", atlas " << smooth.width() << " x "
              << smooth.height() << ", " << r.edges << " edges; smooth: gutter " << r.gutter_vs_neighbour * 255
              << "/255, across " << r.across_edge * 255 << "/255 (interior step " << r.interior_step * 255
              << "/255), bilinear on edge " << r.bilinear_on_edge * 255 << "/255, both sides "
              << r.bilinear_both_sides * 255 << "/255; checkerboard: gutter " << c.gutter_vs_neighbour * 255
              << "/255, bilinear on edge " << c.bilinear_on_edge * 255 << "/255\n";
}

} // namespace

TEST(TextureAtlas, ErrorCodesHaveDistinctMessages)
{
  std::set<std::string> seen;
  for(int c = 1; c <= static_cast<int>(Texture_code::invalid_location); ++c) {
    const std::string m = pcp::message(static_cast<Texture_code>(c));
    EXPECT_NE(m, "unknown texture error");
    EXPECT_TRUE(seen.insert(m).second) << m;
  }
  EXPECT_EQ(pcp::Texture_error(Texture_code::not_unfoldable, "").kind(), pcp::Failure_kind::method_failed);
  EXPECT_EQ(pcp::Texture_error(Texture_code::invalid_point, "x").kind(), pcp::Failure_kind::bad_input);
}

TEST(TextureAtlas, LayoutDefaultsAndOptions)
{
  for(const pcp_test::Corpus_entry& c : pcp_test::polycube_corpus()) {
    SCOPED_TRACE(c.name);
    const Surface s(c.polycube);
    const Atlas at(s);
    const int S = at.tile_size();
    EXPECT_EQ(S & (S - 1), 0);
    EXPECT_GE(S, at.gutter());
    EXPECT_EQ(at.gutter(), 2);
    EXPECT_LE(at.width(), 1024);
    EXPECT_LE(at.height(), 1024);
    // "About 1024": doubling S would not fit.
    const int P2 = 2 * S + 2 * at.gutter();
    const int n = static_cast<int>(s.number_of_squarelets());
    const int cols2 = std::min(n, 1024 / P2);
    EXPECT_TRUE(cols2 < 1 || ((n + cols2 - 1) / cols2) * P2 > 1024);
    EXPECT_GE(at.columns() * at.rows(), n);
    EXPECT_EQ(at.width(), at.columns() * at.pitch());
    EXPECT_EQ(at.height(), at.rows() * at.pitch());
  }
  const Surface cube(pcp::Polycube::unit({{{0, 0, 0}}}));
  pcp::Texture_atlas_options o;
  o.tile_size = 16;
  o.gutter = 1;
  const Atlas small(cube, o);
  EXPECT_EQ(small.tile_size(), 16);
  EXPECT_EQ(small.pitch(), 18);
  EXPECT_EQ(small.columns(), 3);
  EXPECT_EQ(small.rows(), 2);
  EXPECT_EQ(small.width(), 54);
  for(int bad : {3, 12, -1})
    EXPECT_EQ(code_of([&] { pcp::Texture_atlas_options b; b.tile_size = bad; Atlas a(cube, b); }),
              Texture_code::invalid_atlas_options) << bad;
  EXPECT_EQ(code_of([&] { pcp::Texture_atlas_options b; b.gutter = 0; Atlas a(cube, b); }), Texture_code::invalid_atlas_options);
  EXPECT_EQ(code_of([&] { pcp::Texture_atlas_options b; b.tile_size = 2; b.gutter = 4; Atlas a(cube, b); }),
            Texture_code::invalid_atlas_options);
  EXPECT_EQ(code_of([&] { pcp::Texture_atlas_options b; b.target_size = 0; Atlas a(cube, b); }),
            Texture_code::invalid_atlas_options);
  // Many squarelets: the smallest tile that keeps a gutter, even if it does not fit.
  pcp::Texture_atlas_options tiny;
  tiny.target_size = 8;
  const Atlas t(cube, tiny);
  EXPECT_EQ(t.tile_size(), 2);
}

TEST(TextureAtlas, UvRoundTripsAndTilesAreDisjoint)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u01(0, 1);
  for(const pcp_test::Corpus_entry& c : pcp_test::polycube_corpus()) {
    SCOPED_TRACE(c.name);
    const Surface s(c.polycube);
    const Atlas at(s);
    const double texel_u = 1.0 / at.width(), texel_v = 1.0 / at.height();
    for(face_descriptor f : s.mesh().faces()) {
      std::array<pcp::Polycube_point, 6> qs{{{f, u01(rng), u01(rng)}, {f, 0, 0}, {f, 1, 1}, {f, 0, 1}, {f, 1, 0},
                                             {f, 0.5, u01(rng)}}};
      for(const pcp::Polycube_point& q : qs) {
        const std::array<double, 2> uv = at.uv(q);
        EXPECT_GT(uv[0], 0);
        EXPECT_LT(uv[0], 1);
        EXPECT_GT(uv[1], 0);
        EXPECT_LT(uv[1], 1);
        const std::optional<pcp::Polycube_point> back = at.point_at_uv(uv);
        ASSERT_TRUE(back.has_value());
        EXPECT_EQ(back->squarelet, f);
        EXPECT_NEAR(back->s, q.s, 1e-9);
        EXPECT_NEAR(back->t, q.t, 1e-9);
      }
      // Texel-centre convention: texel (i, j) centre is at s = (i + 1/2)/S, t = (j + 1/2)/S.
      const int S = at.tile_size();
      const std::array<int, 2> px = at.texel_pixel(f, 3 % S, 5 % S);
      const std::array<double, 2> uv = at.uv({f, (3 % S + 0.5) / S, (5 % S + 0.5) / S});
      EXPECT_NEAR(uv[0], (px[0] + 0.5) * texel_u, 1e-12);
      EXPECT_NEAR(uv[1], 1 - (px[1] + 0.5) * texel_v, 1e-12);
      // Gutter texels belong to no squarelet.
      const std::array<int, 2> g = at.texel_pixel(f, -1, S / 2);
      EXPECT_FALSE(at.point_at_uv({{(g[0] + 0.5) * texel_u, 1 - (g[1] + 0.5) * texel_v}}).has_value());
    }
  }
  const Surface cube(pcp::Polycube::unit({{{0, 0, 0}}}));
  const Atlas at(cube);
  EXPECT_EQ(code_of([&] { at.uv({face_descriptor(6), 0.5, 0.5}); }), Texture_code::invalid_point);
  EXPECT_EQ(code_of([&] { at.uv({face_descriptor(0), 1.5, 0.5}); }), Texture_code::invalid_point);
  EXPECT_FALSE(at.point_at_uv({{1.5, 0.5}}).has_value());
  // Unused tiles: 10 squarelets in a 4 x 3 grid; the last tile (column 3, row 2) is empty.
  const Surface bar(pcp::Polycube::unit({{{0, 0, 0}}, {{1, 0, 0}}}));
  pcp::Texture_atlas_options o;
  o.tile_size = 8;
  const Atlas grid(bar, o);
  EXPECT_EQ(grid.columns(), 4);
  EXPECT_EQ(grid.rows(), 3);
  EXPECT_FALSE(grid.point_at_uv({{3.5 / 4, 1 - 2.5 / 3}}).has_value());
  EXPECT_TRUE(grid.point_at_uv({{1.5 / 4, 1 - 2.5 / 3}}).has_value());
}

TEST(TextureAtlas, BakedSmoothFunctionIsReproducedByLookups)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u01(0, 1);
  for(const pcp::Polycube& p : {L_shape(), ring_8()}) {
    const Surface s(p);
    Atlas at(s);
    const pcp::Position_color fn = pcp::position_color(p);
    at.bake_from_position(fn);
    double worst = 0;
    for(int k = 0; k < 4000; ++k) {
      const face_descriptor f(static_cast<unsigned>(rng() % s.number_of_squarelets()));
      const pcp::Polycube_point q{f, u01(rng), u01(rng)};
      worst = std::max(worst, pcp_test::color_diff(at.sample(q), fn(s.point(q))));
    }
    // Quantisation (0.5/255) plus the kink of the function across polycube edges within half a texel.
    EXPECT_LE(worst, tolerance);
  }
}

TEST(TextureAtlas, GuttersAreSeamlessOnTheCorpus)
{
  check_seamless("unit_cube", pcp::Polycube::unit({{{0, 0, 0}}}), pcp::Texture_atlas_options());
  check_seamless("L_shape", L_shape(), pcp::Texture_atlas_options());
  check_seamless("ring_8", ring_8(), pcp::Texture_atlas_options());
  // Small tiles keep the measurement quick on the whole corpus; gutters of 1 and 3 as well.
  for(const pcp_test::Corpus_entry& c : pcp_test::polycube_corpus()) {
    pcp::Texture_atlas_options o;
    o.tile_size = 16;
    check_seamless(c.name, c.polycube, o);
  }
  for(int g : {1, 3}) {
    pcp::Texture_atlas_options o;
    o.gutter = g;
    o.tile_size = 32;
    check_seamless("ring_8_gutter_" + std::to_string(g), ring_8(), o);
  }
}

TEST(TextureAtlas, GuttersAreSeamlessOnAGeneratedMeshPolycube)
{
  const std::string path = pcp_test::generated_mesh("torus.off");
  if(!std::filesystem::exists(path))
    GTEST_SKIP() << path << " was not generated";
  CGAL::Surface_mesh<Point_3> mesh;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(path, mesh));
  pcp::Polycube_construction_options o;
  o.fine_resolution = 48;
  const pcp::Polycube p = pcp::construct_polycube(mesh, o);
  ASSERT_EQ(p.genus(), 1);
  pcp::Texture_atlas_options ao;
  ao.tile_size = 16;
  check_seamless("torus_polycube", p, ao);
  check_seamless("torus_polycube_default", p, pcp::Texture_atlas_options());
  const Surface s(p);
  std::cout << "[ torus    ] polycube of torus.off: " << p.number_of_voxels() << " voxels, " << s.number_of_squarelets()
            << " squarelets\n";
}

TEST(TextureAtlas, FillGuttersAfterPaintingAndCornerRule)
{
  // At every vertex, lookups along both edges agree from both sides even for random texels:
  // this exercises the corner-block rule at convex corners (3 squarelets) and saddles (5, 6).
  std::mt19937 rng(3);
  for(const char* name : {"L_shape", "tripod", "plus_3d", "ring_8", "jack_frame", "genus_2"}) {
    SCOPED_TRACE(name);
    pcp::Polycube p = pcp::Polycube::unit({{{0, 0, 0}}});
    for(const pcp_test::Corpus_entry& c : pcp_test::polycube_corpus())
      if(c.name == name)
        p = c.polycube;
    const Surface s(p);
    pcp::Texture_atlas_options o;
    o.tile_size = 4;
    Atlas at(s, o);
    // Noise in 100..155 so no corner value is clamped.
    for(std::uint8_t& b : at.image().pixels)
      b = static_cast<std::uint8_t>(100 + rng() % 56);
    at.fill_gutters();
    const pcp_test::Seam_report r = pcp_test::measure_seams(at);
    EXPECT_LE(r.gutter_vs_neighbour, 1e-12);
    EXPECT_LE(r.bilinear_on_edge, 1.0 / 255);
    std::set<std::size_t> valences;
    for(auto v : s.mesh().vertices())
      valences.insert(s.mesh().degree(v));
    if(std::string(name) == "plus_3d") {
      EXPECT_TRUE(valences.count(5) || valences.count(6));
    }
    EXPECT_EQ(at.clamped_corners(), 0u);
  }
}

TEST(TextureAtlas, PngWriteAndReadBack)
{
  const Surface s(ring_8());
  Atlas at(s);
  at.bake_from_position(pcp::position_color(s.polycube()));
  const std::string path = (pcp_test::output_dir() / "ring_8_atlas.png").string();
  at.write_png(path);
  const pcp::Image im = pcp::read_image(path);
  EXPECT_EQ(im.width, at.width());
  EXPECT_EQ(im.height, at.height());
  EXPECT_EQ(im.channels, 3);
  EXPECT_TRUE(im.pixels == at.image().pixels);
  const pcp::Image rgba = pcp::read_image(path, 4);
  EXPECT_EQ(rgba.channels, 4);
  EXPECT_EQ(rgba(5, 7, 3), 255);
  EXPECT_EQ(rgba(5, 7, 1), at.image()(5, 7, 1));
  EXPECT_EQ(code_of([] { pcp::read_image("/nonexistent/file.png"); }), Texture_code::cannot_read_image);
  EXPECT_EQ(code_of([&] { pcp::write_png("/nonexistent/dir/file.png", at.image()); }), Texture_code::cannot_write_image);
  EXPECT_EQ(code_of([] { pcp::write_png("x.png", pcp::Image()); }), Texture_code::invalid_image);
  EXPECT_EQ(code_of([] { pcp::Image(2, 2, 5); }), Texture_code::invalid_image);
  // Bilinear sampling convention: pixel centres at half-integers, clamped borders.
  pcp::Image two(2, 1, 1);
  two(0, 0, 0) = 0;
  two(1, 0, 0) = 255;
  EXPECT_NEAR(pcp::sample_bilinear(two, 0.5, 0.5)[0], 0, 1e-12);
  EXPECT_NEAR(pcp::sample_bilinear(two, 1.0, 0.5)[0], 0.5, 1e-12);
  EXPECT_NEAR(pcp::sample_bilinear(two, 2.0, 0.5)[0], 1, 1e-12);
  EXPECT_NEAR(pcp::sample_uv(two, 0.75, 0.5)[0], 1, 1e-12);
}

TEST(TextureAtlas, BakingTime1024)
{
  // 64 squarelets of 128 x 128 texels: 1024 x 1024 interior texels (atlas 8 x 8 tiles).
  const pcp::Polycube p = pcp::Polycube::unit(pcp_test::box_minus(2, 2, 7, [](int, int, int) { return false; }));
  const Surface s(p);
  pcp::Texture_atlas_options o;
  o.tile_size = 128;
  ASSERT_EQ(s.number_of_squarelets(), 64u);
  Atlas at(s, o);
  const pcp::Checkerboard_3d cb{0.3, {{0, 0, 0}}, {{0.9, 0.9, 0.9}}, {{0.1, 0.2, 0.5}}};
  const auto t0 = std::chrono::steady_clock::now();
  at.bake_from_position(cb);
  const auto t1 = std::chrono::steady_clock::now();
  at.fill_gutters();
  const auto t2 = std::chrono::steady_clock::now();
  const double texels = static_cast<double>(s.number_of_squarelets()) * 128 * 128;
  std::cout << "[ bake     ] " << texels / (1 << 20) << " Mtexels, atlas " << at.width() << " x " << at.height()
            << ": bake (checkerboard, gutters included) "
            << std::chrono::duration<double, std::milli>(t1 - t0).count() << " ms, gutters alone "
            << std::chrono::duration<double, std::milli>(t2 - t1).count() << " ms\n";
  EXPECT_GT(texels, 1e6);
}
