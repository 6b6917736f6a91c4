// transfer_texture SOURCE TARGET [--polycube FILE] [--features FILE] [--transform FILE] [--texture IMAGE]
//                  [--out DIR] [--strict-features]
// Transfers a texture from SOURCE to TARGET through the polycube (issue 8). The cross map comes
// from the entry function CGAL::polycube_cross_parameterize(): the target aligned by --transform,
// else by the feature pairs, else automatically; with --polycube FILE both meshes labelled with
// that polycube's structure; with --features FILE the feature-constrained cross map (compatible
// patch layouts on the source polycube, compute_feature_cross_map) gives the target's points on
// the source, so the texture at every target feature is the source's at its partner. When the
// layouts are refused (e.g. feature_on_edge: a feature on a polycube edge) the plain cross map is
// kept: a warning says why, report.json has features.layout = false and the reason, and
// --strict-features makes that exit 3 (after writing the files).
// The texture of the source is baked into a seamless polycube atlas through the inverse of the
// source's polycube map (the source's own image texture with its per-corner UVs: an OBJ with vt
// and an MTL naming the image, or --texture; else a procedural texture of the source's position:
// --procedural checker, a 3D checkerboard (default), or position, a smooth colour by position),
// and every target vertex gets texture coordinates from its point on the source
// polycube (the cross map composed with the source map), triangles split along the squarelets.
// Writes DIR/target.obj, DIR/target.mtl, DIR/source.obj, DIR/source.mtl (the source textured
// through the same atlas), the atlas DIR/polycube_texture.png they name, DIR/morph.glb (the source
// morphing linearly onto the aligned target, textured, the PNG embedded) and DIR/report.json
// (with features: the pairs, whether the layouts were used, the features' max error over the
// target's diagonal, and the colour the textured target shows at each target feature against the
// source's texture at its partner, in 1/255).
// Exit status: 0 success (cross map certified bijective), 1 usage, 2 bad input, 3 the method
// cannot succeed (no cross map, or one that is not certified bijective, or --strict-features and
// the layouts refused: the files are still written then, and the report says what failed).
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Polycube_io.h>
#include <CGAL/Polycube_cross_param/Shape_interpolation.h>
#include <CGAL/Polycube_cross_param/Texture_transfer.h>
#include <CGAL/Polycube_cross_param/check_mesh.h>
#include <CGAL/polycube_cross_parameterize.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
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
  bool strict_features = false;
  app.add_option("source", source_file, "closed triangle mesh (OFF, OBJ, PLY, STL); an OBJ with vt and an MTL is textured")->required();
  app.add_option("target", target_file, "closed triangle mesh of the same genus")->required();
  app.add_option("--polycube", polycube_file, "a polycube file for both meshes, with the source's orientation (default: the automatic structure)");
  app.add_option("--features", features_file,
                 "feature pairs (README: feature files): the alignment, and the target's UVs through the feature-constrained cross map");
  app.add_flag("--strict-features", strict_features,
               "exit 3 when the feature layouts are refused (default: the plain cross map is kept, with a warning)");
  app.add_option("--transform", transform_file,
                 "alignment given by the user: a 4x4 (or 3x4) matrix, row-major, target to source (README: transform files)");
  app.add_option("--texture", texture_file, "image of the source's per-corner UVs (default: the MTL's map_Kd)");
  app.add_option("--out", out_dir, "output folder");
  app.add_option("--tile", transfer_options.atlas.tile_size, "texels per squarelet side (power of two; 0: automatic)");
  app.add_option("--size", transfer_options.atlas.target_size, "atlas side the automatic tile size aims at");
  app.add_option("--checker", transfer_options.checker_cells, "procedural texture: checker cells along the bounding-box diagonal");
  std::string procedural = "checker";
  app.add_option("--procedural", procedural,
                 "procedural texture of a source without one: checker (3D checkerboard) or position (colour by position, smooth)")
      ->check(CLI::IsMember({"checker", "position"}));
  app.add_option("--squarelets", transfer_options.max_squarelets,
                 "subdivide the polycube's grid for the atlas into at most this many squarelets (even texel density; 0: the map's own polycube)");
  app.add_option("--frames", frames, "frames of the textured morph DIR/morph.glb (source connectivity, linear; 0: none)");
  try {
    app.parse(argc, argv);
  } catch(const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  if(procedural == "position")
    transfer_options.procedural = pcp::Procedural_texture::position;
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
    report["texture"] = image_texture ? image_file
                                      : std::string(procedural == "position" ? "procedural colour by position"
                                                                             : "procedural 3D checkerboard");
    // Cross map: the entry function (alignment by --transform, else the feature pairs, else
    // automatic; with --polycube both meshes labelled with its structure; with --features the
    // feature-constrained cross map through compatible patch layouts when they can be built).
    pcp::Cross_parameterization_options options;
    if(!features_file.empty())
      options.features = pcp::read_feature_file(features_file);
    if(!transform_file.empty())
      options.alignment.user_matrix = pcp::read_affine_matrix_file(transform_file);
    if(!polycube_file.empty())
      options.polycube = pcp::read_polycube(polycube_file); // bad files: exit 2
    const pcp::Cross_parameterization_result r = CGAL::polycube_cross_parameterize(source, target, options);
    for(const auto& st : r.seconds)
      report["seconds"][st.first] = st.second;
    const pcp::Cross_map_result& cm = r.cross_map;
    report["alignment"] = {{"method", pcp::to_string(r.alignment.method)}, {"matrix", r.alignment.matrix}};
    if(options.polycube)
      report["polycube"] = {{"file", polycube_file}};
    report["cross_map"] = {{"charts", cm.charts},
                           {"corners", cm.corners},
                           {"source_certified", cm.source_certified},
                           {"target_certified", cm.target_certified},
                           {"charts_not_one_to_one", cm.charts_not_one_to_one},
                           {"bijective", cm.bijective},
                           {"failed_stage", r.failed_stage},
                           {"failure", r.failure}};
    auto write_report = [&] {
      fs::create_directories(out_dir);
      std::ofstream(fs::path(out_dir) / "report.json") << report.dump(2) << '\n';
    };
    if(!r.computed() || !cm.source_map || cm.target_to_source.size() != num_vertices(target)) {
      std::cerr << "error: no cross map (stage " << r.failed_stage << "): " << r.failure << '\n';
      write_report();
      return 3;
    }
    std::cerr << "cross map: " << cm.charts << " charts, " << cm.corners << " corners, source map "
              << (cm.source_certified ? "certified" : "NOT certified") << ", target map "
              << (cm.target_certified ? "certified" : "NOT certified") << " (" << since(t_start) << " s)\n";
    // The features: the target's UVs come through the feature-constrained map when its layouts
    // were built; else (e.g. a feature on a polycube edge) the plain cross map is kept, said here
    // and in the report, and --strict-features makes that exit 3.
    bool features_refused = false;
    if(r.feature_pairs > 0) {
      report["features"] = {{"file", features_file},
                            {"pairs", r.feature_pairs},
                            {"layout", r.feature_layout},
                            {"layout_failure", r.feature_layout_failure.empty() ? nlohmann::json(nullptr)
                                                                                 : nlohmann::json(r.feature_layout_failure)},
                            {"max_error", r.feature_max_error ? nlohmann::json(*r.feature_max_error) : nlohmann::json(nullptr)},
                            {"max_error_without_layout", r.feature_max_error_without_layout
                                                             ? nlohmann::json(*r.feature_max_error_without_layout)
                                                             : nlohmann::json(nullptr)}};
      if(r.feature_layout)
        std::cerr << "features: " << r.feature_pairs << " pairs through the feature layouts, max error "
                  << (r.feature_max_error ? *r.feature_max_error : -1.0) << " of the target's diagonal (plain map "
                  << (r.feature_max_error_without_layout ? *r.feature_max_error_without_layout : -1.0) << ")\n";
      else {
        features_refused = true;
        std::cerr << "warning: the feature layouts were refused (" << r.feature_layout_failure
                  << "): the target's UVs come from the plain cross map, the " << r.feature_pairs
                  << " feature pairs only aligned the meshes; max error on the features "
                  << (r.feature_max_error ? *r.feature_max_error : -1.0) << " of the target's diagonal\n";
      }
    }
    if(!cm.source_map->polycube()) {
      std::cerr << "error: the source's polycube map has no voxel form: " << cm.source_map->polycube_problem() << '\n';
      write_report();
      return 3;
    }

    // Bake, then apply: source and target UVs from their points on the source polycube.
    auto t0 = Clock::now();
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

    // The colour the textured target shows at every target feature point, against the source's
    // own texture at its partner and against the textured source there (through the atlas).
    double feature_colour = 0, feature_colour_atlas = 0;
    if(r.feature_pairs > 0) {
      const std::vector<pcp::Located_feature_pair<Mesh>> pairs = pcp::locate_feature_pairs(options.features, source, target);
      std::optional<pcp::Uv_image_color> image_colour;
      if(image_texture)
        image_colour.emplace(source, texture.textured, pcp::read_image(image_file));
      const pcp::Surface_point_color<pcp::Checkerboard_3d> checker(source, pcp::checkerboard_of(source, transfer_options.checker_cells));
      const pcp::Surface_point_color<pcp::Position_color> by_position(source, pcp::position_color_of_mesh(source));
      nlohmann::json per_pair = nlohmann::json::array();
      for(const auto& p : pairs) {
        const std::size_t sf = static_cast<std::size_t>(p.source.first), tf = static_cast<std::size_t>(p.target.first);
        const pcp::Color own = image_colour ? (*image_colour)(sf, p.source.second)
                               : transfer_options.procedural == pcp::Procedural_texture::position ? by_position(sf, p.source.second)
                                                                                                   : checker(sf, p.source.second);
        const std::optional<std::array<double, 2>> tuv = pcp::uv_at(target_layout, atlas, tf, p.target.second);
        const std::optional<std::array<double, 2>> suv = pcp::uv_at(source_layout, atlas, sf, p.source.second);
        nlohmann::json j = {{"line", p.line}};
        if(tuv && suv) {
          const std::array<double, 4> tc = pcp::sample_uv(atlas.image(), (*tuv)[0], (*tuv)[1]);
          const std::array<double, 4> sc = pcp::sample_uv(atlas.image(), (*suv)[0], (*suv)[1]);
          double d_own = 0, d_atlas = 0;
          for(std::size_t a = 0; a < 3; ++a) {
            d_own = (std::max)(d_own, std::fabs(tc[a] - own[a]));
            d_atlas = (std::max)(d_atlas, std::fabs(tc[a] - sc[a]));
          }
          feature_colour = (std::max)(feature_colour, d_own);
          feature_colour_atlas = (std::max)(feature_colour_atlas, d_atlas);
          j["colour_difference"] = d_own * 255;
          j["colour_difference_atlas"] = d_atlas * 255;
        } else
          j["colour_difference"] = nullptr;
        per_pair.push_back(j);
      }
      report["features"]["per_pair"] = per_pair;
      report["features"]["colour_difference_max"] = feature_colour * 255;
      report["features"]["colour_difference_atlas_max"] = feature_colour_atlas * 255;
      std::cerr << "features: the textured target at its feature points against the source's texture at the partners: "
                << "largest difference " << feature_colour * 255 << "/255 (against the textured source "
                << feature_colour_atlas * 255 << "/255)\n";
    }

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
        const std::array<double, 3> q = pcp::transform_point(r.alignment.matrix, {{l.point.x(), l.point.y(), l.point.z()}});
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
              << (image_texture ? image_file : std::string(procedural == "position" ? "the colour by position" : "a procedural checkerboard")) << "\n"
              << "target: " << num_faces(target) << " triangles -> " << target_layout.split.triangles.size()
              << " pieces, " << target_layout.far.size() << " unfolded far, " << target_layout.clamped.size() << " clamped; source: " << num_faces(source)
              << " -> " << source_layout.split.triangles.size() << " pieces, " << source_layout.clamped.size()
              << " clamped; applied in " << t_apply << " s, written in " << t_write << " s\n"
              << "wrote " << (dir / "target.obj").string() << ", target.mtl, source.obj, source.mtl, " << png
              << (frames >= 2 ? ", morph.glb" : "") << ", report.json\n";
    if(features_refused && strict_features) {
      std::cerr << "error: --strict-features: the feature layouts were refused: " << r.feature_layout_failure << '\n';
      return 3;
    }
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
