// Times the texture components that do not need the polycube map: baking a 1024 x 1024 atlas
// (checkerboard and colour by position), filling its gutters, splitting a soup of small
// triangles along the squarelets, building the textured mesh and writing OBJ + MTL + PNG.
// usage: texture_timing [TRIANGLES] [OUT_DIR]   (default 40000 triangles, OUT_DIR = texture_timing_out)
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Polycube_texture_atlas.h>
#include <CGAL/Polycube_cross_param/Procedural_textures.h>
#include <CGAL/Polycube_cross_param/Squarelet_split.h>
#include <CGAL/Polycube_cross_param/Textured_obj_io.h>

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
  return 0;
}
