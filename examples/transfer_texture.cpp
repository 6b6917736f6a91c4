// transfer_texture SOURCE TARGET [--polycube FILE] [--features FILE] [--texture IMAGE] [--out DIR]
// Transfers a texture from SOURCE to TARGET through the polycube (issue 8): the cross map
// (compute_cross_map, target aligned by the feature pairs or automatically; with --polycube FILE
// both meshes labelled with that polycube's structure by label_mesh_from_polycube, the target
// after the alignment, and those labelings given to compute_cross_map), the texture of the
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
#include <CGAL/Polycube_cross_param/Shape_interpolation.h>
#include <CGAL/Polycube_cross_param/Texture_transfer.h>
#include <CGAL/Polycube_cross_param/User_polycube_map.h>
#include <CGAL/Polycube_cross_param/check_mesh.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <array>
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

} // namespace

int main(int argc, char** argv)
{
  CLI::App app{"Transfer a texture from a source mesh to a target mesh through the polycube"};
  std::string source_file, target_file, polycube_file, features_file, transform_file, texture_file,
      out_dir = "transfer_texture_out";
  pcp::Texture_transfer_options transfer_options;
  std::size_t frames = 9;
  app.add_option("source", source_file, "closed triangle mesh (OFF, OBJ, PLY, STL); an OBJ with vt and an MTL is textured")->required();
  app.add_option("target", target_file, "closed triangle mesh of the same genus")->required();
  app.add_option("--polycube", polycube_file, "a polycube file for both meshes, with the source's orientation (default: the automatic structure)");
  app.add_option("--features", features_file, "feature pairs (README: feature files) for the alignment");
  app.add_option("--transform", transform_file,
                 "alignment given by the user: a 4x4 (or 3x4) matrix, row-major, target to source (README: transform files)");
  app.add_option("--texture", texture_file, "image of the source's per-corner UVs (default: the MTL's map_Kd)");
  app.add_option("--out", out_dir, "output folder");
  app.add_option("--tile", transfer_options.atlas.tile_size, "texels per squarelet side (power of two; 0: automatic)");
  app.add_option("--size", transfer_options.atlas.target_size, "atlas side the automatic tile size aims at");
  app.add_option("--checker", transfer_options.checker_cells, "procedural texture: checker cells along the bounding-box diagonal");
  app.add_option("--squarelets", transfer_options.max_squarelets,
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
    // An OBJ with UVs is used in its own vertex and face order (the order of its UV triangles).
    const pcp::Source_texture texture = pcp::read_source_texture(source_file, texture_file);
    if(texture.has_uvs && texture.textured.triangles.size() == num_faces(source))
      source = pcp::make_surface_mesh(texture.textured);
    else if(texture.has_uvs) {
      std::cerr << "error: " << source_file << ": its textured triangles are not the faces of the checked mesh\n";
      return 2;
    }
    const bool image_texture = texture.has_image();
    const std::string image_file = texture.image_file;
    // Never write over an input: every output name is checked against the input files.
    for(const char* name : {"target.obj", "target.mtl", "source.obj", "source.mtl", "polycube_texture.png", "morph.glb",
                            "report.json"})
      for(const std::string& in :
          {source_file, target_file, polycube_file, features_file, transform_file, texture_file, image_file,
           texture.textured.material_file}) {
        std::error_code ec;
        if(!in.empty() && fs::equivalent(fs::path(out_dir) / name, in, ec)) {
          std::cerr << "error: bad input: the output " << (fs::path(out_dir) / name).string()
                    << " would overwrite the input " << in << '\n';
          return 2;
        }
      }
    report["texture"] = image_texture ? image_file : std::string("procedural 3D checkerboard");
    // Cross map.
    auto t0 = Clock::now();
    std::vector<pcp::Located_feature_pair<Mesh>> pairs;
    if(!features_file.empty())
      pairs = pcp::read_feature_pairs(features_file, source, target);
    pcp::Alignment_options alignment_options;
    if(!transform_file.empty())
      alignment_options.user_matrix = pcp::read_affine_matrix_file(transform_file);
    const pcp::Alignment alignment = pcp::align_meshes(source, target, pairs, alignment_options);
    report["seconds"]["alignment"] = since(t0);
    t0 = Clock::now();
    pcp::Cross_map_options cross_options;
    if(!polycube_file.empty()) {
      // Both meshes labelled with the user polycube's structure (it has the source's
      // orientation): the source as it is, the target moved by the alignment.
      const pcp::Polycube user = pcp::read_polycube(polycube_file); // bad files: exit 2
      const pcp::User_polycube_labeling ls = pcp::label_mesh_from_polycube(source, user);
      Mesh aligned = target;
      for(auto v : vertices(aligned)) {
        const Kernel::Point_3& p = aligned.point(v);
        const std::array<double, 3> q = pcp::transform_point(alignment.matrix, {{p.x(), p.y(), p.z()}});
        aligned.point(v) = Kernel::Point_3(q[0], q[1], q[2]);
      }
      const pcp::User_polycube_labeling lt = pcp::label_mesh_from_polycube(aligned, user);
      report["seconds"]["polycube_labeling"] = since(t0);
      report["polycube"] = {{"file", polycube_file},
                            {"planes", ls.planes.size()},
                            {"corners", ls.polycube_corners},
                            {"source_structure", ls.pairing.shared},
                            {"target_structure", lt.pairing.shared}};
      for(const pcp::User_polycube_labeling* l : {&ls, &lt})
        if(!l->pairing.shared) {
          std::cerr << "error: the " << (l == &ls ? "source" : "aligned target")
                    << " labeling from the polycube does not have its structure: " << pcp::structure_problem(*l) << '\n';
          fs::create_directories(out_dir);
          std::ofstream(fs::path(out_dir) / "report.json") << report.dump(2) << '\n';
          return 3;
        }
      std::cerr << "polycube " << polycube_file << ": " << ls.planes.size() << " planes, both meshes labelled with its structure ("
                << since(t0) << " s)\n";
      cross_options.source_labels = ls.labels;
      cross_options.target_labels = lt.labels;
      t0 = Clock::now();
    }
    const pcp::Cross_map_result cm = pcp::compute_cross_map(source, target, alignment.matrix, cross_options);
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

    // Bake, then apply: source and target UVs from their points on the source polycube.
    t0 = Clock::now();
    pcp::Polycube_texture_transfer<> transfer(*cm.source_map, source, transfer_options);
    const pcp::Atlas_preimages& pre = transfer.bake_source(source, texture);
    const pcp::Polycube_texture_atlas<>& atlas = transfer.atlas();
    const double t_bake = since(t0);
    t0 = Clock::now();
    const pcp::Polycube_uv_layout source_layout = transfer.layout_of_vertices(pcp::index_triangles(source));
    const pcp::Polycube_uv_layout target_layout =
        transfer.layout_of_locations(pcp::index_triangles(target), cm.target_to_source);
    const std::string png = "polycube_texture.png";
    const pcp::Textured_mesh source_out =
      pcp::make_textured_mesh(source_layout.split, source_layout.triangles, pcp::vertex_points(source), atlas, png);
    const pcp::Textured_mesh target_out =
      pcp::make_textured_mesh(target_layout.split, target_layout.triangles, pcp::vertex_points(target), atlas, png);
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
      const pcp::Linear_interpolation<Kernel::Point_3> morph(pcp::vertex_points(source), to);
      pcp::write_morph_glb((dir / "morph.glb").string(), pcp::make_morph_texture(source_layout, atlas), morph, frames);
    }
    const double t_write = since(t0);

    report["atlas"] = {{"width", atlas.width()},
                       {"height", atlas.height()},
                       {"tile_size", atlas.tile_size()},
                       {"squarelets", transfer.surface().number_of_squarelets()},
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
    std::cout << "atlas " << atlas.width() << " x " << atlas.height() << " (" << transfer.surface().number_of_squarelets()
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
