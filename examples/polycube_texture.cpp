// Bakes a procedural texture (3D checkerboard or colour by position) into a seamless polycube
// texture atlas and writes the polycube as a textured OBJ + MTL + PNG; optionally a finely
// subdivided copy with one value per triangle sampled from the atlas, to render a preview.
// usage: polycube_texture [FILE.polycube] [--out DIR] [--tile S] [--smooth] [--preview N]
// (without FILE: the ring of 8 voxels)
// Exit status: 0 ok, 2 bad arguments or bad input, 3 the method failed.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Polycube_io.h>
#include <CGAL/Polycube_cross_param/Polycube_texture_atlas.h>
#include <CGAL/Polycube_cross_param/Procedural_textures.h>
#include <CGAL/Polycube_cross_param/Squarelet_split.h>
#include <CGAL/Polycube_cross_param/Textured_obj_io.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>

namespace pcp = CGAL::Polycube_cross_param;
using Surface = pcp::Polycube_surface<>;

// Two triangles across each rectangle (polycube face), in the frame of its lowest squarelet.
std::vector<pcp::Unfolded_triangle> rectangle_triangles(const Surface& s)
{
  std::vector<pcp::Unfolded_triangle> soup;
  std::map<pcp::Cell, std::size_t> id; // soup vertex ids: the grid vertices
  for(const Surface::Rectangle& r : s.rectangles()) {
    const Surface::Plane& pl = s.planes()[r.plane];
    const int u = (pl.axis + 1) % 3, v = (pl.axis + 2) % 3;
    Surface::face_descriptor ref;
    for(Surface::face_descriptor f : r.squarelets) {
      const pcp::Cell g = s.lower_grid_vertex(f);
      if(g[u] == r.lo[0] && g[v] == r.lo[1])
        ref = f;
    }
    const double W = r.hi[0] - r.lo[0], H = r.hi[1] - r.lo[1];
    const std::array<std::array<double, 2>, 4> c{{{{0, 0}}, {{W, 0}}, {{W, H}}, {{0, H}}}};
    const int order[2][3] = {{0, 1, 2}, {0, 2, 3}};
    for(const auto& t : order) {
      pcp::Unfolded_triangle ut;
      ut.reference = ref;
      for(std::size_t k = 0; k < 3; ++k) {
        const std::size_t kk = static_cast<std::size_t>(pl.sign > 0 ? t[k] : t[2 - k]);
        ut.corners[k] = c[kk];
        pcp::Cell g;
        g[pl.axis] = pl.level;
        g[u] = (kk == 1 || kk == 2) ? r.hi[0] : r.lo[0];
        g[v] = (kk >= 2) ? r.hi[1] : r.lo[1];
        ut.vertices[k] = id.emplace(g, id.size()).first->second;
      }
      soup.push_back(ut);
    }
  }
  return soup;
}

int main(int argc, char** argv)
{
  std::string file, out_dir = "polycube_texture_out";
  int tile = 0, preview = 0;
  bool smooth = false;
  CLI::App app{"Bakes a procedural texture into a seamless texture atlas of a polycube and writes the polycube as a textured OBJ"};
  app.add_option("polycube", file, "polycube file (default: the ring of 8 voxels)");
  app.add_option("--out", out_dir, "output folder (default polycube_texture_out)");
  app.add_option("--tile", tile, "texels per squarelet edge (0: the atlas's default)");
  app.add_flag("--smooth", smooth, "colour by position instead of the 3D checkerboard");
  app.add_option("--preview", preview, "also write a preview mesh with N x N quads per squarelet (0: none)");
  try {
    app.parse(argc, argv);
  } catch(const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if(tile < 0 || preview < 0) {
    std::cerr << "polycube_texture: --tile and --preview take a number >= 0\n";
    return 2;
  }
  try {
    std::vector<pcp::Cell> ring;
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
        if(i != 1 || j != 1)
          ring.push_back({{i, j, 0}});
    const pcp::Polycube polycube = file.empty() ? pcp::Polycube::unit(ring) : pcp::read_polycube(file);
    const Surface surface(polycube);
    pcp::Texture_atlas_options options;
    options.tile_size = tile;
    pcp::Polycube_texture_atlas<> atlas(surface, options);

    // A checkerboard of cells half a squarelet wide, shifted by a quarter squarelet: every
    // squarelet edge runs through the middle of checker cells, so a seam would break them.
    pcp::Checkerboard_3d checker;
    const double cell = (polycube.grid_lines(0).back() - polycube.grid_lines(0).front()) / polycube.number_of_cells(0);
    checker.cell_size = 0.5 * cell;
    for(int a = 0; a < 3; ++a)
      checker.origin[static_cast<std::size_t>(a)] = polycube.grid_lines(a).front() + 0.25 * cell;
    const auto t0 = std::chrono::steady_clock::now();
    if(smooth)
      atlas.bake_from_position(pcp::position_color(polycube));
    else
      atlas.bake_from_position(checker);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::cout << surface.number_of_squarelets() << " squarelets, tiles of " << atlas.tile_size() << " x "
              << atlas.tile_size() << " texels, atlas " << atlas.width() << " x " << atlas.height() << ", baked in "
              << ms << " ms\n";

    std::filesystem::create_directories(out_dir);
    const std::filesystem::path dir(out_dir);
    atlas.write_png((dir / "polycube_texture.png").string());
    const std::vector<pcp::Unfolded_triangle> soup = rectangle_triangles(surface);
    const pcp::Squarelet_split split = pcp::split_along_squarelets(surface, soup);
    // The mesh is the polycube itself: take the positions from the corners' polycube points.
    pcp::Textured_mesh mesh;
    mesh.texture = "polycube_texture.png";
    mesh.positions.resize(split.vertices.size());
    for(const pcp::Split_triangle& t : split.triangles) {
      std::array<std::size_t, 3> uv;
      for(std::size_t k = 0; k < 3; ++k) {
        const Surface::Point_3 p = surface.point(t.corners[k]);
        mesh.positions[t.vertices[k]] = {{p.x(), p.y(), p.z()}};
        mesh.uvs.push_back(atlas.uv(t.corners[k]));
        uv[k] = mesh.uvs.size() - 1;
      }
      mesh.triangles.push_back(t.vertices);
      mesh.uv_triangles.push_back(uv);
    }
    pcp::write_textured_obj((dir / "polycube.obj").string(), mesh);
    std::cout << soup.size() << " triangles split into " << split.triangles.size() << " along squarelets; wrote "
              << (dir / "polycube.obj").string() << ", polycube.mtl, polycube_texture.png\n";

    if(preview > 0) {
      // N x N quads per squarelet, each triangle's value the luminance of the atlas at its centre.
      std::ofstream off(dir / "preview.off"), values(dir / "preview_values.txt");
      const std::size_t nf = surface.number_of_squarelets(), per = static_cast<std::size_t>((preview + 1) * (preview + 1));
      off.precision(12);
      off << "OFF\n" << nf * per << ' ' << nf * 2 * preview * preview << " 0\n";
      for(auto f : surface.mesh().faces())
        for(int j = 0; j <= preview; ++j)
          for(int i = 0; i <= preview; ++i)
            off << atlas.position(f, double(i) / preview, double(j) / preview) << '\n';
      for(auto f : surface.mesh().faces()) {
        const bool flip = surface.normal_sign_map()[f] < 0;
        for(int j = 0; j < preview; ++j)
          for(int i = 0; i < preview; ++i) {
            const std::size_t b = static_cast<std::size_t>(f) * per, a = b + static_cast<std::size_t>(j * (preview + 1) + i);
            const std::size_t q[4] = {a, a + 1, a + static_cast<std::size_t>(preview) + 2, a + static_cast<std::size_t>(preview) + 1};
            const double cs[2][2] = {{(i + 2.0 / 3) / preview, (j + 1.0 / 3) / preview}, {(i + 1.0 / 3) / preview, (j + 2.0 / 3) / preview}};
            for(int k = 0; k < 2; ++k) {
              if(k == 0)
                off << "3 " << q[0] << ' ' << (flip ? q[2] : q[1]) << ' ' << (flip ? q[1] : q[2]) << '\n';
              else
                off << "3 " << q[0] << ' ' << (flip ? q[3] : q[2]) << ' ' << (flip ? q[2] : q[3]) << '\n';
              const pcp::Color c = atlas.sample({f, cs[k][0], cs[k][1]});
              values << 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2] << '\n';
            }
          }
      }
      std::cout << "wrote " << (dir / "preview.off").string() << " and preview_values.txt\n";
    }
  } catch(const pcp::Error& e) {
    std::cerr << "polycube_texture: " << e.what() << '\n';
    return e.exit_status();
  } catch(const std::exception& e) {
    std::cerr << "polycube_texture: " << e.what() << '\n';
    return 3;
  }
  return 0;
}
