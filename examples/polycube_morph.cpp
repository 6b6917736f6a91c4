// polycube_morph [SOURCE TARGET] [--polycube FILE] [--features FILE] [--frames N] [--samples N] [--out DIR]
//                [--texture [IMAGE]]
// The main example: cross-parameterizes two closed triangle meshes of the same genus through one
// polycube structure (CGAL::polycube_cross_parameterize), builds the compatible semi-regular pair
// and morphs between them. Without SOURCE and TARGET it runs on the generated animal pair.
// Writes DIR/source_on_target.off, DIR/remesh_source.off, DIR/remesh_target.off,
// DIR/frame_KKK.off, DIR/morph.glb and DIR/report.json (fields in the README). Progress and the
// time of every stage on stderr. With --texture, the source's texture (its own image with
// per-corner UVs for an OBJ with vt and an MTL, or IMAGE for those UVs, else a procedural 3D
// checkerboard) is baked into a polycube atlas (DIR/polycube_texture.png) and transferred:
// DIR/target.obj + target.mtl, DIR/source.obj + source.mtl, and morph.glb is textured
// (TEXCOORD_0, the PNG embedded).
// Exit status: 0 success (the cross map is certified bijective), 1 usage, 2 bad input (what and
// where), 3 the method cannot succeed (which stage and why; also an uncertified map, whose files
// are written for inspection and labelled so in report.json and on stderr).
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Compatible_remeshing.h>
#include <CGAL/Polycube_cross_param/Cross_parameterization_report.h>
#include <CGAL/Polycube_cross_param/Morph_gltf.h>
#include <CGAL/Polycube_cross_param/Morph_output.h>
#include <CGAL/Polycube_cross_param/Polycube_io.h>
#include <CGAL/Polycube_cross_param/Texture_transfer.h>
#include <CGAL/Polycube_cross_param/check_mesh.h>
#include <CGAL/polycube_cross_parameterize.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Surface_mesh.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace pcp = CGAL::Polycube_cross_param;
namespace fs = std::filesystem;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Clock = std::chrono::steady_clock;
using json = nlohmann::json;

namespace {

json quality_json(const pcp::Map_quality& q)
{
  return {{"bijective", q.bijective},         {"flipped", q.flipped},
          {"e_angle", q.e_angle},             {"e_area", q.e_area},
          {"l2_stretch", q.l2_stretch},       {"l2_efficiency", q.l2_efficiency},
          {"linf_stretch", q.linf_stretch},   {"symmetric_dirichlet", q.symmetric_dirichlet}};
}

// Every report field, null until it is measured: a failed run still has every key.
json empty_report()
{
  const json mesh = {{"file", nullptr}, {"vertices", nullptr}, {"faces", nullptr}, {"genus", nullptr}};
  json q = quality_json(pcp::Map_quality());
  for(auto& v : q)
    v = nullptr;
  json cross = q;
  cross["feature_max_error"] = nullptr;
  cross["hausdorff_source_pct"] = nullptr;
  cross["hausdorff_target_pct"] = nullptr;
  return {{"source", mesh},
          {"target", mesh},
          {"alignment", {{"method", nullptr}, {"matrix", nullptr}}},
          {"polycube", {{"voxels", nullptr}, {"squarelets", nullptr}, {"faces", nullptr}, {"corners", nullptr}, {"genus", nullptr}}},
          {"source_map", q},
          {"target_map", q},
          {"cross_map", cross},
          {"remesh", {{"vertices", nullptr}, {"faces", nullptr}}},
          {"seconds", {{"total", nullptr}}},
          {"status", {{"exit_status", nullptr}, {"failed_stage", nullptr}, {"failure", nullptr}}}};
}

// Largest distance, over the target's bounding-box diagonal, between the semi-regular pair's image
// of a source feature point (its closest point on remesh_source, carried to remesh_target with the
// same barycentric coordinates) and its target partner; the remesh's own feature error.
double remesh_feature_error(const pcp::Compatible_meshes& m,
                            const std::vector<pcp::Located_feature_pair<Mesh>>& pairs, double target_diagonal)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  Mesh remesh;
  for(const Point& p : m.source_points)
    remesh.add_vertex(p);
  for(const auto& t : m.triangles)
    remesh.add_face(Mesh::Vertex_index(Mesh::size_type(t[0])), Mesh::Vertex_index(Mesh::size_type(t[1])),
                    Mesh::Vertex_index(Mesh::size_type(t[2])));
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
  Tree tree;
  PMP::build_AABB_tree(remesh, tree);
  double worst = 0;
  for(const auto& pair : pairs) {
    const auto l = PMP::locate_with_AABB_tree(pair.source_point, tree, remesh);
    const auto& t = m.triangles[std::size_t(l.first)];
    double q[3] = {0, 0, 0};
    for(std::size_t k = 0; k < 3; ++k)
      for(int a = 0; a < 3; ++a)
        q[a] += l.second[k] * m.target_points[std::size_t(t[k])].cartesian(a);
    worst = (std::max)(worst, std::sqrt(CGAL::squared_distance(Point(q[0], q[1], q[2]), pair.target_point)));
  }
  return target_diagonal > 0 ? worst / target_diagonal : worst;
}

} // namespace

int main(int argc, char** argv)
{
  CLI::App app{"Cross-parameterize two closed meshes through one polycube structure and morph between them"};
  std::string source_file, target_file, polycube_file, features_file, transform_file, out_dir = "polycube_morph_out";
  std::size_t frames = 11, samples = 4;
  std::string texture_image;
  app.add_option("source", source_file, "source mesh (OFF, OBJ, PLY, STL); default: the generated animal_a.off");
  app.add_option("target", target_file, "target mesh; default: the generated animal_b.off");
  app.add_option("--polycube", polycube_file,
                 "one polycube file for both meshes, with the source's orientation (default: automatic)");
  app.add_option("--features", features_file, "feature pairs (README: feature files): the alignment and the feature-constrained cross map");
  app.add_option("--transform", transform_file,
                 "alignment given by the user: a 4x4 (or 3x4) matrix, row-major, target to source (README: "
                 "transform files); it wins over --features and the automatic alignment");
  app.add_option("--frames", frames, "number of morph frames, at least 2 (default 11)");
  app.add_option("--samples", samples, "samples per squarelet edge of the semi-regular mesh (default 4)");
  app.add_option("--out", out_dir, "output folder (default polycube_morph_out)");
  CLI::Option* texture_option =
      app.add_option("--texture", texture_image,
                     "transfer the source's texture (its OBJ's own image, IMAGE for its UVs, else a procedural "
                     "checkerboard) to the target and onto morph.glb; put it after SOURCE TARGET or write --texture=IMAGE")
          ->expected(0, 1);
  try {
    app.parse(argc, argv);
  } catch(const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  if(source_file.empty() != target_file.empty()) {
    std::cerr << "polycube_morph: give both SOURCE and TARGET, or neither (the generated animal pair)\n";
    return 1;
  }
  if(source_file.empty()) {
    source_file = (fs::path(PCP_GENERATED_DIR) / "animal_a.off").string();
    target_file = (fs::path(PCP_GENERATED_DIR) / "animal_b.off").string();
  }

  const bool textured = texture_option->count() > 0;
  const auto t_start = Clock::now();
  json report = empty_report();
  json& seconds = report["seconds"];
  std::string stage_name = "read";
  auto t0 = Clock::now();
  auto stage = [&](const std::string& name, double s) {
    seconds[name] = s;
    std::cerr << "[polycube_morph] " << name << ": " << s << " s\n";
  };
  auto lap = [&](const std::string& name) {
    stage(name, std::chrono::duration<double>(Clock::now() - t0).count());
    t0 = Clock::now();
  };
  auto write_report = [&](int status, const std::string& failed_stage, const std::string& why) {
    seconds["total"] = std::chrono::duration<double>(Clock::now() - t_start).count();
    report["status"] = {{"exit_status", status},
                        {"failed_stage", failed_stage.empty() ? json(nullptr) : json(failed_stage)},
                        {"failure", why.empty() ? json(nullptr) : json(why)}};
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    std::ofstream out(fs::path(out_dir) / "report.json");
    out << report.dump(2) << '\n';
    if(!out)
      std::cerr << "polycube_morph: cannot write " << (fs::path(out_dir) / "report.json").string() << "\n";
    return status;
  };
  auto fail = [&](int status, const std::string& why) {
    std::cerr << "polycube_morph: " << (status == 2 ? "bad input" : "cannot succeed") << " (stage " << stage_name
              << "): " << why << "\n";
    return write_report(status, stage_name, why);
  };

  std::string uncertified; // why a computed cross map is not certified ("" when it is)
  try {
    // Never write over an input: every output name is checked against the input files.
    std::vector<std::string> inputs{source_file, target_file};
    if(!features_file.empty())
      inputs.push_back(features_file);
    if(!polycube_file.empty())
      inputs.push_back(polycube_file);
    if(!transform_file.empty())
      inputs.push_back(transform_file);
    if(!texture_image.empty())
      inputs.push_back(texture_image);
    std::vector<std::string> names{"source_on_target.off", "remesh_source.off", "remesh_target.off", "morph.glb",
                                   "report.json"};
    if(textured)
      names.insert(names.end(), {"target.obj", "target.mtl", "source.obj", "source.mtl", "polycube_texture.png"});
    if(frames >= 2)
      for(std::size_t k = 0; k < frames; ++k)
        names.push_back(pcp::frame_file_name(k, frames));
    for(const std::string& n : names)
      for(const std::string& in : inputs) {
        std::error_code ec;
        if(fs::equivalent(fs::path(out_dir) / n, in, ec)) {
          std::cerr << "polycube_morph: bad input: the output " << (fs::path(out_dir) / n).string()
                    << " would overwrite the input " << in << "\n";
          return 2;
        }
      }
    if(frames < 2)
      return fail(2, "--frames " + std::to_string(frames) + ": at least 2 frames are needed");
    if(samples < 1)
      return fail(2, "--samples 0: at least 1 sample per squarelet edge is needed");

    Mesh source, target;
    const pcp::Mesh_check_report rs = pcp::read_closed_manifold_mesh(source_file, source);
    const pcp::Mesh_check_report rt = pcp::read_closed_manifold_mesh(target_file, target);
    pcp::check_same_genus(rs, rt);
    // The texture of the source: an OBJ with UVs is used in its own vertex and face order (the
    // order of its UV triangles).
    pcp::Source_texture source_texture;
    if(textured) {
      source_texture = pcp::read_source_texture(source_file, texture_image);
      if(source_texture.has_uvs && source_texture.textured.triangles.size() == num_faces(source))
        source = pcp::make_surface_mesh(source_texture.textured);
      else if(source_texture.has_uvs)
        return fail(2, source_file + ": its " + std::to_string(source_texture.textured.triangles.size()) +
                           " textured triangles are not the " + std::to_string(num_faces(source)) +
                           " faces of the checked mesh (repaired on reading): the UVs cannot be used");
      report["texture"] = {{"source", source_texture.has_image() ? "image" : "procedural 3D checkerboard"},
                           {"image", source_texture.has_image() ? json(source_texture.image_file) : json(nullptr)}};
    }
    report["source"] = {{"file", source_file}, {"vertices", num_vertices(source)}, {"faces", num_faces(source)},
                        {"genus", *rs.genus}};
    report["target"] = {{"file", target_file}, {"vertices", num_vertices(target)}, {"faces", num_faces(target)},
                        {"genus", *rt.genus}};
    std::cerr << "[polycube_morph] source " << source_file << ": " << num_vertices(source) << " vertices, "
              << num_faces(source) << " faces, genus " << *rs.genus << "\n[polycube_morph] target " << target_file
              << ": " << num_vertices(target) << " vertices, " << num_faces(target) << " faces, genus " << *rt.genus
              << "\n";
    pcp::Cross_parameterization_options options;
    if(!features_file.empty())
      options.features = pcp::read_feature_file(features_file);
    if(!transform_file.empty())
      options.alignment.user_matrix = pcp::read_affine_matrix_file(transform_file);
    if(!polycube_file.empty()) {
      const pcp::Polycube p = pcp::read_polycube(polycube_file);
      if(p.genus() != *rs.genus)
        return fail(2, polycube_file + " has genus " + std::to_string(p.genus()) + ", the meshes " +
                           std::to_string(*rs.genus));
      options.polycube = p;
    }
    lap("read");

    stage_name = "cross_parameterization";
    const pcp::Cross_parameterization_result r = CGAL::polycube_cross_parameterize(source, target, options);
    for(const auto& s : r.seconds)
      stage(s.first, s.second);
    t0 = Clock::now();
    report["alignment"] = {{"method", pcp::to_string(r.alignment.method)}, {"matrix", r.alignment.matrix},
                           {"scale", r.alignment.scale}, {"score", r.alignment.score}};
    const pcp::Cross_map_result& cm = r.cross_map;
    if(cm.source_map) {
      const pcp::Polycube_map& m = *cm.source_map;
      report["polycube"] = {{"voxels", m.polycube() ? json(m.polycube()->number_of_voxels()) : json(nullptr)},
                            {"squarelets", m.polycube() ? json(m.polycube()->number_of_squarelets()) : json(nullptr)},
                            {"faces", m.number_of_charts()},
                            {"corners", m.number_of_corners()},
                            {"genus", m.genus()}};
      report["source_map"] = quality_json(pcp::polycube_map_quality(m));
    }
    if(cm.target_map)
      report["target_map"] = quality_json(pcp::polycube_map_quality(*cm.target_map));
    if(!r.computed()) {
      stage_name = r.failed_stage;
      return fail(3, r.failure);
    }

    fs::create_directories(out_dir);
    {
      std::vector<Point> on_target;
      for(const pcp::Surface_location& l : cm.source_to_target)
        on_target.push_back(l.point);
      pcp::write_triangle_off((fs::path(out_dir) / "source_on_target.off").string(), on_target,
                              pcp::index_triangles(source));
    }

    stage_name = "remeshing";
    pcp::Compatible_remeshing_options ro;
    ro.samples = samples;
    if(r.feature_map) // the remesh goes through the feature layouts' map of the source polycube too
      ro.source_polycube_warp = pcp::feature_layout_warp(*r.feature_map);
    const pcp::Compatible_meshes cmesh = pcp::compatible_remeshing(source, target, cm, ro);
    lap("remeshing");
    report["remesh"] = {{"vertices", cmesh.source_points.size()}, {"faces", cmesh.triangles.size()},
                        {"samples", samples}};
    pcp::write_triangle_off((fs::path(out_dir) / "remesh_source.off").string(), cmesh.source_points, cmesh.triangles);
    pcp::write_triangle_off((fs::path(out_dir) / "remesh_target.off").string(), cmesh.target_points, cmesh.triangles);

    stage_name = "metrics";
    const pcp::Distortion_result d =
        pcp::semi_regular_distortion(cmesh.triangles, cmesh.source_points, cmesh.target_points, target,
                                     cmesh.target_locations);
    const pcp::Remeshing_hausdorff hd = pcp::remeshing_hausdorff(source, target, cmesh);
    json cross = quality_json(pcp::make_map_quality(r.bijective, d));
    cross["feature_max_error"] = r.feature_max_error ? json(*r.feature_max_error) : json(nullptr);
    if(r.feature_pairs > 0) {
      cross["feature_max_error_without_layout"] =
          r.feature_max_error_without_layout ? json(*r.feature_max_error_without_layout) : json(nullptr);
      cross["feature_layout"] = r.feature_layout;
      cross["remesh_feature_max_error"] =
          remesh_feature_error(cmesh, pcp::locate_feature_pairs(options.features, source, target), r.target.diagonal);
      cross["feature_layout_failure"] = r.feature_layout_failure.empty() ? json(nullptr) : json(r.feature_layout_failure);
      if(!r.feature_layout)
        std::cerr << "[polycube_morph] feature layouts not built (the plain cross map is kept): "
                  << r.feature_layout_failure << "\n";
    }
    cross["hausdorff_source_pct"] = hd.source.percent;
    cross["hausdorff_target_pct"] = hd.target.percent;
    cross["charts_not_one_to_one"] = cm.charts_not_one_to_one;
    cross["vertex_map"] = {{"e_angle", cm.distortion.e_angle}, {"e_area", cm.distortion.e_area},
                           {"flipped", cm.distortion.flipped}};
    report["cross_map"] = cross;
    lap("remesh_metrics");

    // The morph runs in the source's frame: the target positions moved by the alignment.
    stage_name = "morph";
    std::vector<Point> aligned;
    for(const Point& p : cmesh.target_points) {
      const auto q = pcp::transform_point(r.alignment.matrix, {{p.x(), p.y(), p.z()}});
      aligned.emplace_back(q[0], q[1], q[2]);
    }
    const pcp::Linear_interpolation<Point> morph(cmesh.source_points, aligned);
    pcp::write_morph_frames_off(out_dir, cmesh.triangles, morph, frames);
    lap("frames");
    if(!textured) {
      pcp::write_morph_glb((fs::path(out_dir) / "morph.glb").string(), cmesh.triangles, morph, frames);
      lap("gltf");
    } else {
      // The texture lives on the source polycube: baked once through F_S^-1, then every mesh
      // with points on the source gets UVs from them (the target through the cross map, the
      // remesh through its source locations), triangles split along the squarelets.
      stage_name = "texture";
      if(!cm.source_map->polycube())
        return fail(3, "the source's polycube map has no voxel form for the atlas: " + cm.source_map->polycube_problem());
      pcp::Polycube_texture_transfer<> transfer(*cm.source_map, source);
      const pcp::Atlas_preimages& pre = transfer.bake_source(source, source_texture);
      const std::string png = "polycube_texture.png";
      const fs::path dir(out_dir);
      transfer.atlas().write_png((dir / png).string());
      const pcp::Polycube_uv_layout target_layout =
          transfer.layout_of_locations(pcp::index_triangles(target), cm.target_to_source);
      pcp::write_textured_obj((dir / "target.obj").string(),
                              pcp::make_textured_mesh(target_layout.split, target_layout.triangles,
                                                      pcp::vertex_points(target), transfer.atlas(), png));
      const pcp::Polycube_uv_layout source_layout = transfer.layout_of_vertices(pcp::index_triangles(source));
      pcp::write_textured_obj((dir / "source.obj").string(),
                              pcp::make_textured_mesh(source_layout.split, source_layout.triangles,
                                                      pcp::vertex_points(source), transfer.atlas(), png));
      const pcp::Polycube_uv_layout morph_layout = transfer.layout_of_locations(cmesh.triangles, cmesh.source_locations);
      lap("texture");
      pcp::write_morph_glb((dir / "morph.glb").string(), pcp::make_morph_texture(morph_layout, transfer.atlas()), morph,
                           frames);
      lap("gltf");
      auto layout_json = [](const pcp::Polycube_uv_layout& l) {
        return json{{"triangles", l.triangles.size()}, {"pieces", l.split.triangles.size()},
                    {"far_triangles", l.far.size()}, {"clamped_triangles", l.clamped.size()}};
      };
      json& tx = report["texture"];
      tx["atlas"] = {{"width", transfer.atlas().width()},
                     {"height", transfer.atlas().height()},
                     {"tile_size", transfer.atlas().tile_size()},
                     {"squarelets", transfer.surface().number_of_squarelets()},
                     {"texels_rasterized", pre.rasterized},
                     {"texels_located", pre.located}};
      tx["target_layout"] = layout_json(target_layout);
      tx["source_layout"] = layout_json(source_layout);
      tx["morph_layout"] = layout_json(morph_layout);
      std::cerr << "[polycube_morph] texture: " << (source_texture.has_image() ? source_texture.image_file
                                                                              : std::string("procedural checkerboard"))
                << " baked into a " << transfer.atlas().width() << " x " << transfer.atlas().height()
                << " atlas; clamped triangles: target " << target_layout.clamped.size() << " of "
                << target_layout.triangles.size() << ", morph " << morph_layout.clamped.size() << " of "
                << morph_layout.triangles.size() << "\n";
    }
    report["morph"] = {{"frames", frames}, {"interpolation", "linear"}, {"frame", "source"}, {"textured", textured}};
    if(!r.bijective) {
      auto map_state = [](const std::shared_ptr<pcp::Polycube_map>& m) {
        return m->certificate().bijective ? std::string("certified")
                                          : "not certified (" + m->certificate().message + ")";
      };
      uncertified = "the cross map is not certified bijective: source map " + map_state(cm.source_map) +
                    ", target map " + map_state(cm.target_map) + ", " + std::to_string(cm.charts_not_one_to_one) +
                    " charts where Phi is not certified one to one; outputs written for inspection only";
    }
  } catch(const pcp::Error& e) {
    return fail(e.exit_status(), e.what());
  } catch(const std::exception& e) {
    return fail(3, std::string("unexpected error: ") + e.what());
  }
  if(!uncertified.empty()) {
    std::cerr << "polycube_morph: NOT CERTIFIED: " << uncertified << " (" << out_dir << ")\n";
    write_report(3, "certificate", uncertified);
    std::cout << "Output (NOT CERTIFIED, for inspection only) written to " << fs::absolute(out_dir).string() << "\n";
    return 3;
  }
  write_report(0, "", "");
  std::cerr << "[polycube_morph] total: " << seconds["total"].get<double>() << " s\n";
  std::cout << "Output written to " << fs::absolute(out_dir).string()
            << " (source_on_target.off, remesh_source.off, remesh_target.off, frame_*.off, morph.glb, report.json"
            << (textured ? ", target.obj, source.obj, polycube_texture.png" : "") << ")\n";
  return 0;
}
