// transfer_texture SOURCE TARGET [--polycube FILE] [--features FILE] [--texture IMAGE] [--out DIR]
// Transfers a texture from SOURCE to TARGET through the polycube (issue 8): the cross map
// (compute_cross_map, target aligned by the feature pairs or automatically), the texture of the
// source baked into a seamless polycube atlas through the inverse of the source's polycube map
// (the source's own image texture with its per-corner UVs: an OBJ with vt and an MTL naming the
// image, or --texture; else a procedural 3D checkerboard of the source's position), and texture
// coordinates for every target vertex from its point on the source polycube (target_to_source
// composed with the source map), triangles split along the squarelets.
// Writes DIR/target.obj, DIR/target.mtl, DIR/source.obj, DIR/source.mtl (the source textured
// through the same atlas), the atlas DIR/polycube_texture.png they name, DIR/morph.glb (the source
// morphing linearly onto the aligned target, textured, the PNG embedded) and DIR/report.json.
// Exit status: 0 success (cross map certified bijective), 1 usage, 2 bad input, 3 the method
// cannot succeed (no cross map, or one that is not certified bijective: the files are still
// written then, and the report says what failed).
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Alignment.h>
#include <CGAL/Polycube_cross_param/Cross_map.h>
#include <CGAL/Polycube_cross_param/Feature_pairs.h>
#include <CGAL/Polycube_cross_param/Polycube_io.h>
#include <CGAL/Polycube_cross_param/Procedural_textures.h>
#include <CGAL/Polycube_cross_param/Shape_interpolation.h>
#include <CGAL/Polycube_cross_param/Texture_transfer.h>
#include <CGAL/Polycube_cross_param/check_mesh.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/boost/graph/helpers.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace pcp = CGAL::Polycube_cross_param;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

namespace {

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::vector<std::array<std::size_t, 3>> triangles_of(const Mesh& m)
{
  std::vector<std::array<std::size_t, 3>> t;
  for(auto f : m.faces()) {
    const auto h = m.halfedge(f);
    t.push_back({{std::size_t(m.source(h)), std::size_t(m.target(h)), std::size_t(m.target(m.next(h)))}});
  }
  return t;
}

std::vector<Kernel::Point_3> points_of(const Mesh& m)
{
  std::vector<Kernel::Point_3> p;
  for(auto v : m.vertices())
    p.push_back(m.point(v));
  return p;
}

} // namespace

int main(int argc, char** argv)
{
  CLI::App app{"Transfer a texture from a source mesh to a target mesh through the polycube"};
  std::string source_file, target_file, polycube_file, features_file, texture_file, out_dir = "transfer_texture_out";
  pcp::Texture_atlas_options atlas_options;
  int checker_cells = 12;
  std::size_t frames = 9;
  std::size_t squarelets = 760;
  app.add_option("source", source_file, "closed triangle mesh (OFF, OBJ, PLY, STL); an OBJ with vt and an MTL is textured")->required();
  app.add_option("target", target_file, "closed triangle mesh of the same genus")->required();
  app.add_option("--polycube", polycube_file, "a polycube file for both meshes (not available yet: exit 3)");
  app.add_option("--features", features_file, "feature pairs (README: feature files) for the alignment");
  app.add_option("--texture", texture_file, "image of the source's per-corner UVs (default: the MTL's map_Kd)");
  app.add_option("--out", out_dir, "output folder");
  app.add_option("--tile", atlas_options.tile_size, "texels per squarelet side (power of two; 0: automatic)");
  app.add_option("--size", atlas_options.target_size, "atlas side the automatic tile size aims at");
  app.add_option("--checker", checker_cells, "procedural texture: checker cells along the bounding-box diagonal");
  app.add_option("--squarelets", squarelets,
                 "subdivide the polycube's grid for the atlas into at most this many squarelets (even texel density; 0: the map's own polycube)");
  app.add_option("--frames", frames, "frames of the textured morph DIR/morph.glb (source connectivity, linear; 0: none)");
  try {
    app.parse(argc, argv);
  } catch(const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  nlohmann::json report;
  report["source"] = source_file;
  report["target"] = target_file;
  try {
    const auto t_start = Clock::now();
    // Inputs.
    Mesh source, target;
    pcp::read_closed_manifold_mesh(source_file, source);
    pcp::read_closed_manifold_mesh(target_file, target);
    pcp::Textured_mesh textured;
    bool has_uvs = false;
    std::string image_file = texture_file;
    if(fs::path(source_file).extension() == ".obj" || fs::path(source_file).extension() == ".OBJ") {
      // An OBJ without mtllib: the MTL of the same stem next to it, if any.
      fs::path mtl = fs::path(source_file).replace_extension(".mtl");
      textured = pcp::read_textured_obj(source_file, fs::exists(mtl) ? mtl.string() : std::string());
      has_uvs = !textured.uvs.empty() && textured.triangles.size() == num_faces(source);
      for(const auto& t : textured.uv_triangles)
        for(std::size_t i : t)
          if(i >= textured.uvs.size())
            has_uvs = false;
      if(has_uvs && image_file.empty() && !textured.texture.empty()) {
        const fs::path base = fs::exists(mtl) ? mtl.parent_path() : fs::path(source_file).parent_path();
        image_file = (base / textured.texture).string();
      }
      if(has_uvs)
        source = pcp::make_surface_mesh(textured); // the OBJ's own vertex and face order
    }
    if(!texture_file.empty() && !has_uvs) {
      std::cerr << "error: --texture needs a source OBJ with texture coordinates (vt) on every corner\n";
      return 2;
    }
    const bool image_texture = has_uvs && !image_file.empty();
    report["texture"] = image_texture ? image_file : std::string("procedural 3D checkerboard");
    if(!polycube_file.empty()) {
      const pcp::Polycube user = pcp::read_polycube(polycube_file); // bad files: exit 2
      std::cerr << "error: the cross map through a user polycube (" << polycube_file << ", "
                << user.number_of_squarelets()
                << " squarelets) is not available yet: compute_cross_map builds the polycube from the source's labeling\n";
      return 3;
    }

    // Cross map.
    auto t0 = Clock::now();
    std::vector<pcp::Located_feature_pair<Mesh>> pairs;
    if(!features_file.empty())
      pairs = pcp::read_feature_pairs(features_file, source, target);
    const pcp::Alignment alignment = pcp::align_meshes(source, target, pairs);
    report["seconds"]["alignment"] = since(t0);
    t0 = Clock::now();
    const pcp::Cross_map_result cm = pcp::compute_cross_map(source, target, alignment.matrix);
    report["seconds"]["cross_map"] = since(t0);
    report["cross_map"] = {{"charts", cm.charts},
                           {"corners", cm.corners},
                           {"source_certified", cm.source_certified},
                           {"target_certified", cm.target_certified},
                           {"charts_not_one_to_one", cm.charts_not_one_to_one},
                           {"bijective", cm.bijective},
                           {"failure", cm.failure}};
    std::cerr << "cross map: " << cm.charts << " charts, " << cm.corners << " corners, source map "
              << (cm.source_certified ? "certified" : "NOT certified") << ", target map "
              << (cm.target_certified ? "certified" : "NOT certified") << " (" << since(t_start) << " s)\n";
    if(!cm.failure.empty() || !cm.source_map || cm.target_to_source.size() != num_vertices(target)) {
      std::cerr << "error: no cross map: " << cm.failure << '\n';
      fs::create_directories(out_dir);
      std::ofstream(fs::path(out_dir) / "report.json") << report.dump(2) << '\n';
      return 3;
    }
    if(!cm.source_map->polycube()) {
      std::cerr << "error: the source's polycube map has no voxel form: " << cm.source_map->polycube_problem() << '\n';
      return 3;
    }

    // Bake.
    t0 = Clock::now();
    const pcp::Polycube_surface<> surface(squarelets > 0 ? pcp::subdivide_polycube_to(*cm.source_map->polycube(), squarelets)
                                                         : *cm.source_map->polycube());
    pcp::Polycube_texture_atlas<> atlas(surface, atlas_options);
    const pcp::Polycube_map_texturing<> texturing(*cm.source_map, surface, source);
    pcp::Atlas_preimages pre;
    if(image_texture) {
      const pcp::Uv_image_color colour(source, textured, pcp::read_image(image_file));
      pre = texturing.bake(atlas, colour);
    } else {
      const CGAL::Bbox_3 bb = CGAL::Polygon_mesh_processing::bbox(source);
      const double diag = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) +
                                    CGAL::square(bb.zmax() - bb.zmin()));
      pcp::Checkerboard_3d checker;
      checker.cell_size = diag / checker_cells;
      checker.origin = {{bb.xmin(), bb.ymin(), bb.zmin()}};
      const std::vector<std::array<std::size_t, 3>> tris = triangles_of(source);
      const std::vector<Kernel::Point_3> pts = points_of(source);
      pre = texturing.bake(atlas, [&](std::size_t f, const std::array<double, 3>& b) {
        const auto& t = tris[f];
        return checker(Kernel::Point_3(b[0] * pts[t[0]].x() + b[1] * pts[t[1]].x() + b[2] * pts[t[2]].x(),
                                       b[0] * pts[t[0]].y() + b[1] * pts[t[1]].y() + b[2] * pts[t[2]].y(),
                                       b[0] * pts[t[0]].z() + b[1] * pts[t[1]].z() + b[2] * pts[t[2]].z()));
      });
    }
    const double t_bake = since(t0);

    // Apply: source and target UVs from their points on the source polycube.
    t0 = Clock::now();
    const pcp::Squarelet_unfolder<> unfolder(surface);
    std::vector<pcp::Polycube_point> source_points, target_points;
    for(std::size_t v = 0; v < num_vertices(source); ++v)
      source_points.push_back(texturing.point_of_vertex(v));
    for(const pcp::Surface_location& l : cm.target_to_source)
      target_points.push_back(texturing.point_of_location(l.face, l.barycentric));
    const pcp::Polycube_uv_layout source_layout = pcp::layout_on_polycube(unfolder, triangles_of(source), source_points);
    const pcp::Polycube_uv_layout target_layout = pcp::layout_on_polycube(unfolder, triangles_of(target), target_points);
    const std::string png = "polycube_texture.png";
    const pcp::Textured_mesh source_out =
      pcp::make_textured_mesh(source_layout.split, source_layout.triangles, points_of(source), atlas, png);
    const pcp::Textured_mesh target_out =
      pcp::make_textured_mesh(target_layout.split, target_layout.triangles, points_of(target), atlas, png);
    const double t_apply = since(t0);

    t0 = Clock::now();
    fs::create_directories(out_dir);
    const fs::path dir(out_dir);
    atlas.write_png((dir / png).string());
    pcp::write_textured_obj((dir / "target.obj").string(), target_out);
    pcp::write_textured_obj((dir / "source.obj").string(), source_out);
    if(frames >= 2) {
      // The morph of the source connectivity onto the aligned target, carrying the texture.
      std::vector<Kernel::Point_3> to;
      for(const pcp::Surface_location& l : cm.source_to_target) {
        const std::array<double, 3> q = pcp::transform_point(alignment.matrix, {{l.point.x(), l.point.y(), l.point.z()}});
        to.emplace_back(q[0], q[1], q[2]);
      }
      const pcp::Linear_interpolation<Kernel::Point_3> morph(points_of(source), to);
      pcp::write_morph_glb((dir / "morph.glb").string(), pcp::make_morph_texture(source_layout, atlas), morph, frames);
    }
    const double t_write = since(t0);

    report["atlas"] = {{"width", atlas.width()},
                       {"height", atlas.height()},
                       {"tile_size", atlas.tile_size()},
                       {"squarelets", surface.number_of_squarelets()},
                       {"texels_rasterized", pre.rasterized},
                       {"texels_located", pre.located},
                       {"clamped_corner_blocks", atlas.clamped_corners()}};
    report["target_layout"] = {{"triangles", num_faces(target)},
                               {"pieces", target_layout.split.triangles.size()},
                               {"far_triangles", target_layout.far.size()},
                               {"clamped_triangles", target_layout.clamped.size()}};
    report["source_layout"] = {{"triangles", num_faces(source)},
                               {"pieces", source_layout.split.triangles.size()},
                               {"far_triangles", source_layout.far.size()},
                               {"clamped_triangles", source_layout.clamped.size()}};
    report["seconds"]["bake"] = t_bake;
    report["seconds"]["apply"] = t_apply;
    report["seconds"]["write"] = t_write;
    report["seconds"]["total"] = since(t_start);
    std::ofstream(dir / "report.json") << report.dump(2) << '\n';
    std::cout << "atlas " << atlas.width() << " x " << atlas.height() << " (" << surface.number_of_squarelets()
              << " squarelets of " << atlas.tile_size() << "^2 texels; " << pre.rasterized << " texels rasterized, "
              << pre.located << " located), baked in " << t_bake << " s from "
              << (image_texture ? image_file : std::string("a procedural checkerboard")) << "\n"
              << "target: " << num_faces(target) << " triangles -> " << target_layout.split.triangles.size()
              << " pieces, " << target_layout.far.size() << " unfolded far, " << target_layout.clamped.size() << " clamped; source: " << num_faces(source)
              << " -> " << source_layout.split.triangles.size() << " pieces, " << source_layout.clamped.size()
              << " clamped; applied in " << t_apply << " s, written in " << t_write << " s\n"
              << "wrote " << (dir / "target.obj").string() << ", target.mtl, source.obj, source.mtl, " << png
              << (frames >= 2 ? ", morph.glb" : "") << ", report.json\n";
    if(!cm.bijective) {
      std::cerr << "warning: the cross map is not certified bijective (source map "
                << (cm.source_certified ? "certified" : "not certified") << ", target map "
                << (cm.target_certified ? "certified" : "not certified") << ", " << cm.charts_not_one_to_one
                << " charts not one-to-one): the texture follows it where it folds\n";
      return 3;
    }
    return 0;
  } catch(const pcp::Error& e) {
    std::cerr << "error: " << e.what() << '\n';
    return e.exit_status();
  } catch(const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 3;
  }
}
