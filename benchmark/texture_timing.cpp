// Times the texture components that do not need the polycube map: baking a 1024 x 1024 atlas
// (checkerboard and colour by position), filling its gutters, splitting a soup of small
// triangles along the squarelets, building the textured mesh and writing OBJ + MTL + PNG.
// Then, for a pair (default: the generated animal_a -> animal_b), the cross map (not timed: it is
// the cross-parameterization itself) and the texture transfer beyond it, median of 3 runs:
// baking a 1024 x 1024 atlas through the inverse source map (texel preimages + colour + gutters)
// and applying it to the target (points on the source polycube, layout split along squarelets,
// textured mesh) -- issue 8's "under 3 s" measure.
// usage: texture_timing [TRIANGLES] [OUT_DIR] [SOURCE TARGET]
//   (default 40000 triangles, OUT_DIR = texture_timing_out; SOURCE = "-" skips the pair)
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Polycube_texture_atlas.h>
#include <CGAL/Polycube_cross_param/Procedural_textures.h>
#include <CGAL/Polycube_cross_param/Squarelet_split.h>
#include <CGAL/Polycube_cross_param/Textured_obj_io.h>
#include <CGAL/Polycube_cross_param/Alignment.h>
#include <CGAL/Polycube_cross_param/Cross_map.h>
#include <CGAL/Polycube_cross_param/Texture_transfer.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>

namespace pcp = CGAL::Polycube_cross_param;
using Surface = pcp::Polycube_surface<>;
using Clock = std::chrono::steady_clock;

static double ms_since(Clock::time_point t0)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

int main(int argc, char** argv)
{
  const std::size_t n = argc > 1 ? std::stoul(argv[1]) : 40000;
  const std::filesystem::path dir = argc > 2 ? argv[2] : "texture_timing_out";
  std::filesystem::create_directories(dir);
  // A 2 x 2 x 7 box: 64 squarelets of 128 x 128 texels = 1024 x 1024 interior texels.
  std::vector<pcp::Cell> voxels;
  for(int i = 0; i < 2; ++i)
    for(int j = 0; j < 2; ++j)
      for(int k = 0; k < 7; ++k)
        voxels.push_back({{i, j, k}});
  const pcp::Polycube polycube = pcp::Polycube::unit(voxels);
  const Surface surface(polycube);
  pcp::Texture_atlas_options options;
  options.tile_size = 128;
  pcp::Polycube_texture_atlas<> atlas(surface, options);
  std::cout << surface.number_of_squarelets() << " squarelets, atlas " << atlas.width() << " x " << atlas.height()
            << " (" << surface.number_of_squarelets() * 128 * 128 / 1048576.0 << " M interior texels)\n";

  auto t = Clock::now();
  atlas.bake_from_position(pcp::position_color(polycube));
  std::cout << "bake colour by position (gutters included): " << ms_since(t) << " ms\n";
  t = Clock::now();
  atlas.bake_from_position(pcp::Checkerboard_3d{0.3, {{0.05, 0.05, 0.05}}, {{0.9, 0.9, 0.9}}, {{0.1, 0.2, 0.5}}});
  std::cout << "bake checkerboard (gutters included):       " << ms_since(t) << " ms\n";
  t = Clock::now();
  atlas.fill_gutters();
  std::cout << "fill gutters alone:                         " << ms_since(t) << " ms\n";

  // Small triangles (side about 0.15 squarelet) at random places, many across squarelet edges.
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u01(0, 1), angle(0, 6.283185307179586);
  std::vector<pcp::Unfolded_triangle> soup;
  std::vector<Surface::Point_3> positions;
  for(std::size_t k = 0; k < n; ++k) {
    pcp::Unfolded_triangle tri;
    tri.reference = Surface::face_descriptor(static_cast<unsigned>(rng() % surface.number_of_squarelets()));
    const double cx = u01(rng), cy = u01(rng), a = angle(rng);
    for(std::size_t c = 0; c < 3; ++c) {
      const double b = a + 2.0943951023931953 * static_cast<double>(c);
      tri.corners[c] = {{cx + 0.09 * std::cos(b), cy + 0.09 * std::sin(b)}};
      tri.vertices[c] = positions.size();
      positions.emplace_back(tri.corners[c][0], tri.corners[c][1], 0); // flat stand-in positions
    }
    soup.push_back(tri);
  }
  t = Clock::now();
  const pcp::Squarelet_unfolder<> unfolder(surface);
  std::vector<pcp::Unfolded_triangle> kept;
  std::size_t refused = 0;
  for(const pcp::Unfolded_triangle& tri : soup) {
    // Triangles over a polycube corner are refused; count them and keep the others.
    try {
      unfolder.split(std::vector<pcp::Unfolded_triangle>{tri});
      kept.push_back(tri);
    } catch(const pcp::Texture_error&) {
      ++refused;
    }
  }
  const double check_ms = ms_since(t);
  t = Clock::now();
  const pcp::Squarelet_split split = unfolder.split(kept);
  const double split_ms = ms_since(t);
  std::cout << "split " << kept.size() << " triangles (" << refused << " over a polycube corner refused) into "
            << split.triangles.size() << ": " << split_ms << " ms (one call; " << check_ms
            << " ms one call per triangle)\n";
  t = Clock::now();
  const pcp::Textured_mesh mesh = pcp::make_textured_mesh(split, kept, positions, atlas, "texture.png");
  std::cout << "textured mesh (positions, per-corner UVs):  " << ms_since(t) << " ms\n";
  t = Clock::now();
  pcp::write_textured_obj((dir / "mesh.obj").string(), mesh);
  std::cout << "write OBJ + MTL:                            " << ms_since(t) << " ms\n";
  t = Clock::now();
  atlas.write_png((dir / "texture.png").string());
  std::cout << "write PNG:                                  " << ms_since(t) << " ms\n";

  // Transfer through the cross map of a pair.
  const std::string src = argc > 4 ? argv[3] : std::string(PCP_GENERATED_DIR) + "/animal_a.off";
  const std::string tgt = argc > 4 ? argv[4] : std::string(PCP_GENERATED_DIR) + "/animal_b.off";
  if(argc > 3 && std::string(argv[3]) == "-")
    return 0;
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
  Mesh sm, tm;
  if(!CGAL::IO::read_polygon_mesh(src, sm) || !CGAL::IO::read_polygon_mesh(tgt, tm)) {
    std::cout << "cannot read " << src << " or " << tgt << "\n";
    return 2;
  }
  t = Clock::now();
  const pcp::Cross_map_result cm = pcp::compute_cross_map(sm, tm, pcp::align_meshes(sm, tm, {}).matrix);
  std::cout << "\npair " << src << " -> " << tgt << ": cross map (not part of the measure) " << ms_since(t) / 1000
            << " s, " << (cm.failure.empty() ? "computed" : "failed: " + cm.failure) << "\n";
  if(!cm.failure.empty() || !cm.source_map || !cm.source_map->polycube())
    return 3;
  auto triangles_of = [](const Mesh& m) {
    std::vector<std::array<std::size_t, 3>> r;
    for(auto f : m.faces()) {
      const auto h = m.halfedge(f);
      r.push_back({{std::size_t(m.source(h)), std::size_t(m.target(h)), std::size_t(m.target(m.next(h)))}});
    }
    return r;
  };
  const auto stris = triangles_of(sm), ttris = triangles_of(tm);
  std::vector<Kernel::Point_3> spts(sm.points().begin(), sm.points().end()), tpts(tm.points().begin(), tm.points().end());
  const CGAL::Bbox_3 bb = CGAL::Polygon_mesh_processing::bbox(sm);
  pcp::Position_color colour;
  colour.lo = {{bb.xmin(), bb.ymin(), bb.zmin()}};
  colour.hi = {{bb.xmax(), bb.ymax(), bb.zmax()}};
  std::vector<double> bake_s, apply_s;
  for(int run = 0; run < 3; ++run) {
    t = Clock::now();
    const Surface ps(*cm.source_map->polycube());
    pcp::Polycube_texture_atlas<> pa(ps); // default: about 1024 x 1024
    const pcp::Polycube_map_texturing<> tx(*cm.source_map, ps, sm);
    const pcp::Atlas_preimages pre = tx.bake(pa, [&](std::size_t f, const std::array<double, 3>& b) {
      const auto& tr = stris[f];
      return colour(Kernel::Point_3(b[0] * spts[tr[0]].x() + b[1] * spts[tr[1]].x() + b[2] * spts[tr[2]].x(),
                                    b[0] * spts[tr[0]].y() + b[1] * spts[tr[1]].y() + b[2] * spts[tr[2]].y(),
                                    b[0] * spts[tr[0]].z() + b[1] * spts[tr[1]].z() + b[2] * spts[tr[2]].z()));
    });
    bake_s.push_back(ms_since(t) / 1000);
    t = Clock::now();
    std::vector<pcp::Polycube_point> points;
    for(const pcp::Surface_location& l : cm.target_to_source)
      points.push_back(tx.point_of_location(l.face, l.barycentric));
    const pcp::Polycube_uv_layout layout = pcp::layout_on_polycube(pcp::Squarelet_unfolder<>(ps), ttris, points);
    const pcp::Textured_mesh out = pcp::make_textured_mesh(layout.split, layout.triangles, tpts, pa, "target.png");
    apply_s.push_back(ms_since(t) / 1000);
    std::cout << "run " << run + 1 << ": atlas " << pa.width() << " x " << pa.height() << " (" << pre.rasterized
              << " texels rasterized, " << pre.located << " located) baked in " << bake_s.back() << " s; target "
              << ttris.size() << " triangles -> " << out.triangles.size() << " pieces (" << layout.clamped.size()
              << " clamped) in " << apply_s.back() << " s\n";
  }
  std::vector<double> total(3);
  for(int k = 0; k < 3; ++k)
    total[static_cast<std::size_t>(k)] = bake_s[static_cast<std::size_t>(k)] + apply_s[static_cast<std::size_t>(k)];
  std::sort(bake_s.begin(), bake_s.end());
  std::sort(apply_s.begin(), apply_s.end());
  std::sort(total.begin(), total.end());
  std::cout << "median of 3: bake " << bake_s[1] << " s, apply " << apply_s[1] << " s, bake + apply " << total[1]
            << " s (target: under 3 s)\n";
  return 0;
}
