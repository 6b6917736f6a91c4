// polycube_map MESH [--labeling FILE | --polycube FILE [--placement P]] [--out DIR]
// Maps a closed triangle mesh onto the polycube of a six-direction labeling (the given one, or
// the automatic one), or onto a user polycube file (User_polycube_map.h: the mesh is labelled with
// the polycube's chart structure, mapped, and the map is moved onto the polycube's plane
// coordinates, the polycube placed in the mesh's frame), certifies the map, and writes
// DIR/mesh_on_polycube.off (the refined mesh drawn on its polycube), DIR/refined_mesh.off (the mesh
// the map is defined on), DIR/charts.txt (the chart of every face of it), DIR/face_e_angle.txt (its
// E_angle per face), DIR/polycube.polycube (the voxel form; with --polycube the placed user
// polycube), DIR/labels.txt (the automatic labeling, or with --polycube the mesh labeling found) and DIR/report.json.
// Progress per stage on stderr.
// Exit status: 0 success (certified bijective; with --polycube and --strict-geometry also on the
// file's plane coordinates), 1 usage, 2 bad input, 3 the method cannot succeed.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Polycube_io.h>
#include <CGAL/Polycube_cross_param/Polycube_labeling.h>
#include <CGAL/Polycube_cross_param/Polycube_map.h>
#include <CGAL/Polycube_cross_param/User_polycube_map.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace pcp = CGAL::Polycube_cross_param;
using Mesh = pcp::Polycube_map::Mesh;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv)
{
  CLI::App app{"Map a closed triangle mesh bijectively onto its polycube"};
  std::string mesh_file, labeling_file, polycube_file, placement = "bounding_box", out_dir = "polycube_map_out";
  pcp::Polycube_map_options options;
  app.add_option("mesh", mesh_file, "closed triangle mesh (OFF, OBJ, PLY, STL)")->required();
  auto* lab = app.add_option("--labeling", labeling_file, "one label 0..5 (+X,-X,+Y,-Y,+Z,-Z) per face; default: automatic");
  app.add_option("--polycube", polycube_file, "map onto this polycube file (same axes as the mesh)")->excludes(lab);
  app.add_option("--placement", placement, "with --polycube: bounding_box (default), fitted or as_given")
      ->check(CLI::IsMember({"bounding_box", "fitted", "as_given"}));
  pcp::User_polycube_options uo;
  app.add_option("--pair-distance", uo.pairing.distance_scale, "with --polycube: distance scale of the labeling transfer / bbox diagonal");
  app.add_option("--pair-normal", uo.pairing.normal_weight, "with --polycube: weight of the normal term of the labeling transfer");
  app.add_option("--pair-neighbours", uo.pairing.neighbours, "with --polycube: polycube samples examined per mesh face");
  app.add_option("--pair-smoothness", uo.pairing.smoothness, "with --polycube: Potts weights of the graph cuts tried in order");
  app.add_option("--pair-nearest", uo.pairing.nearest_first, "with --polycube: try the nearest-chart transfer first (0/1)");
  app.add_option("--samples", uo.samples_per_mesh_face, "with --polycube: polycube triangles per mesh face for the transfer");
  bool strict_geometry = false;
  app.add_flag("--strict-geometry", strict_geometry,
               "with --polycube: exit 3 unless the map lands on the file's plane coordinates");
  app.add_option("--out", out_dir, "output folder");
  app.add_option("--min-edge", options.minimum_edge_length, "minimum polycube edge length / bbox diagonal");
  app.add_option("--smooth", options.boundary_smoothing_passes, "boundary smoothing passes of the labeling (0: none)");
  app.add_option("--relax", options.relaxation_iterations, "Newton iterations of the relaxation per chart (0: none)");
  app.add_option("--global-relax", options.global_relaxation_iterations,
                 "Newton iterations of the relaxation of the whole map (0: none)");
  app.add_option("--relax-tolerance", options.relaxation_tolerance,
                 "relative energy gain below which the relaxation of a chart stops");
  app.add_option("--global-relax-tolerance", options.global_relaxation_tolerance,
                 "relative energy gain below which the relaxation of the whole map stops (default 1e-3)");
  app.add_option("--stretch-passes", options.stretch_reweighting_passes,
                 "stretch reweighting passes of the mean-value embedding of every chart piece (default 4; 0: none)");
  app.add_option("--optimize-planes", options.optimize_plane_coordinates,
                 "plane coordinates as unknowns of the relaxation of the whole map (0/1, default 1)");
  // The program's defaults differ from the library's: the angle-and-area energy and a subdivision
  // of coarse meshes to 10000 faces (median E_angle over the certified shared meshes 1.222 instead
  // of 1.326 with the library's symmetric Dirichlet energy on the input faces), and the whole-map
  // relaxation stopped below 1e-3 relative gain instead of 1e-4 (spot remeshed to 181k faces:
  // its whole-map solve 27.1 -> 19.0 s CPU, E_angle 1.1416 -> 1.1427), and 4 stretch reweighting
  // passes of the pieces' mean-value embeddings (horse: relaxation 1.75 -> 1.37 s CPU, embedding
  // 0.11 -> 0.29 s, E_angle 1.72676 -> 1.72685).
  std::string energy = "angle_and_area";
  options.minimum_faces = 10000;
  options.global_relaxation_tolerance = 1e-3;
  options.stretch_reweighting_passes = 4;
  app.add_option("--energy", energy, "energy of the relaxation of the whole map: angle_and_area (default) or symmetric_dirichlet")
      ->check(CLI::IsMember({"symmetric_dirichlet", "angle_and_area"}));
  app.add_option("--area-weight", options.area_weight, "weight of E_area against E_angle in the angle_and_area energy");
  app.add_option("--min-faces", options.minimum_faces,
                 "subdivide the mesh (each face into four) until it has at least this many faces (default 10000; 0: never)");
  try {
    app.parse(argc, argv);
  } catch(const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  if(energy == "angle_and_area")
    options.energy = pcp::Polycube_map_energy::angle_and_area;
  const auto t_start = Clock::now();
  nlohmann::json report, seconds;
  auto stage = [&](const std::string& name, Clock::time_point t0) {
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    seconds[name] = s;
    std::cerr << "[polycube_map] " << name << ": " << s << " s\n";
  };
  try {
    auto t0 = Clock::now();
    Mesh mesh;
    if(!CGAL::IO::read_polygon_mesh(mesh_file, mesh) || num_faces(mesh) == 0)
      throw pcp::Polycube_map_error(pcp::Polycube_map_error_code::not_closed_manifold,
                                    mesh_file + ": cannot be read as a polygon mesh");
    if(!CGAL::is_triangle_mesh(mesh))
      throw pcp::Polycube_map_error(pcp::Polycube_map_error_code::not_a_triangle_mesh, mesh_file);
    if(!CGAL::is_closed(mesh))
      throw pcp::Polycube_map_error(pcp::Polycube_map_error_code::not_closed_manifold, mesh_file + " has a border");
    const long euler = long(num_vertices(mesh)) - long(num_edges(mesh)) + long(num_faces(mesh));
    stage("read", t0);
    std::cerr << "[polycube_map] " << mesh_file << ": " << num_vertices(mesh) << " vertices, " << num_faces(mesh)
              << " faces, genus " << (2 - euler) / 2 << "\n";
    std::vector<int> labels;
    std::optional<pcp::User_polycube_map> user;
    if(!polycube_file.empty()) {
      t0 = Clock::now();
      const pcp::Polycube p = pcp::read_polycube(polycube_file);
      stage("read_polycube", t0);
      uo.placement = placement == "fitted"     ? pcp::Polycube_placement::fitted
                     : placement == "as_given" ? pcp::Polycube_placement::as_given
                                               : pcp::Polycube_placement::bounding_box;
      uo.map = options;
      const pcp::User_polycube_labeling ul = pcp::label_mesh_from_polycube(mesh, p, uo);
      labels = ul.labels;
      for(const std::string& m : ul.pairing.attempt_messages)
        std::cerr << "[polycube_map]   transfer attempt " << m << "\n";
      std::filesystem::create_directories(out_dir);
      {
        std::ofstream lf(out_dir + "/labels.txt");
        for(int l : labels)
          lf << l << '\n';
      }
      if(!ul.pairing.shared)
        std::cerr << "[polycube_map] " << out_dir << "/labels.txt: the best attempt of the labeling transfer\n";
      user.emplace(pcp::map_onto_user_polycube(mesh, ul, uo));
      seconds["placement"] = ul.seconds_placement;
      seconds["labeling"] = ul.seconds_labeling;
      std::cerr << "[polycube_map] placement (" << placement << "): " << ul.seconds_placement << " s\n"
                << "[polycube_map] labeling from the polycube (" << ul.planes.size() << " planes, "
                << ul.polycube_corners << " corners, route " << ul.pairing.route << "): " << ul.seconds_labeling << " s\n";
      report["labeling"] = {{"automatic", false}, {"from_polycube", polycube_file}, {"route", ul.pairing.route},
                            {"attempts", ul.pairing.attempts}, {"charts", ul.planes.size()},
                            {"polycube_triangles", ul.polycube_triangles}};
      report["user_polycube"] = {{"file", polycube_file},
                                 {"placement", placement},
                                 {"planes", ul.planes.size()},
                                 {"on_user_polycube", user->on_user_polycube},
                                 {"geometry", user->on_user_polycube ? "user" : "mesh"},
                                 {"coordinates_imposed", user->on_polycube.imposed},
                                 {"imposing_method", user->on_polycube.method},
                                 {"imposing_problem", user->on_polycube.problem},
                                 {"plane_area_error", user->plane_area_error},
                                 {"mesh_coordinates_bijective", user->map->certificate().bijective}};
    } else {
      t0 = Clock::now();
      bool automatic = labeling_file.empty();
      if(automatic) {
        const pcp::Labeling_result lr = pcp::compute_polycube_labeling(mesh);
        labels = lr.labels;
        report["labeling"] = {{"automatic", true}, {"charts", lr.charts}, {"valid", lr.check.valid()},
                              {"summary", lr.check.summary()}};
        stage("labeling", t0);
        // The automatic labeling, for rerunning the map stage alone (--labeling).
        std::filesystem::create_directories(out_dir);
        {
          std::ofstream lf(out_dir + "/labels.txt");
          for(int l : labels)
            lf << l << '\n';
        }
        if(!lr.check.valid()) {
          std::cerr << "polycube_map: the automatic labeling is not valid (" << lr.check.summary() << ")\n";
          return 3;
        }
      } else {
        labels = pcp::read_labeling(labeling_file, num_faces(mesh));
        report["labeling"] = {{"automatic", false}, {"file", labeling_file}};
        stage("labeling", t0);
      }
    }
    std::optional<pcp::Polycube_map> own;
    if(!user)
      own.emplace(mesh, labels, options);
    const pcp::Polycube_map& map = user ? *user->map : *own;
    for(const auto& s : map.stage_seconds()) {
      seconds[s.first] = s.second;
      std::cerr << "[polycube_map] " << s.first << ": " << s.second << " s\n";
    }
    if(user) {
      seconds["imposing"] = user->seconds_imposing;
      std::cerr << "[polycube_map] plane coordinates of the polycube imposed and certified: " << user->seconds_imposing
                << " s\n";
    }
    t0 = Clock::now();
    pcp::Distortion_options dopt;
    dopt.keep_per_face = true;
    const pcp::Distortion_result d = user ? user->distortion : map.distortion(dopt);
    stage("metrics", t0);
    const pcp::Polycube_map_certificate& c = user ? user->certificate : map.certificate();
    t0 = Clock::now();
    std::filesystem::create_directories(out_dir);
    Mesh on = map.mesh_on_polycube();
    if(user && user->on_polycube.imposed)
      for(auto v : on.vertices()) {
        const auto& q = user->on_polycube.vertex_points.at(std::size_t(v));
        on.point(v) = Mesh::Point(q[0], q[1], q[2]);
      }
    CGAL::IO::write_polygon_mesh(out_dir + "/mesh_on_polycube.off", on, CGAL::parameters::stream_precision(17));
    CGAL::IO::write_polygon_mesh(out_dir + "/refined_mesh.off", map.refined_mesh(), CGAL::parameters::stream_precision(17));
    {
      std::ofstream charts(out_dir + "/charts.txt");
      for(auto f : faces(map.refined_mesh()))
        charts << map.chart(f) << '\n';
    }
    {
      std::ofstream fe(out_dir + "/face_e_angle.txt");
      for(const auto& f : d.per_face)
        fe << (f.degenerate ? 1e3 : f.e_angle) << '\n';
    }
    if(user)
      pcp::write_polycube(out_dir + "/polycube.polycube", user->labeling.placed_polycube, true);
    else if(map.polycube())
      pcp::write_polycube(out_dir + "/polycube.polycube", *map.polycube(), true);
    stage("write", t0);
    seconds["total"] = std::chrono::duration<double>(Clock::now() - t_start).count();
    report["mesh"] = {{"file", mesh_file}, {"vertices", num_vertices(mesh)}, {"faces", num_faces(mesh)},
                      {"refined_vertices", num_vertices(map.refined_mesh())},
                      {"refined_faces", num_faces(map.refined_mesh())}};
    std::size_t changed = 0;
    for(std::size_t f = 0; f < labels.size(); ++f)
      changed += (map.labels()[f] != labels[f]);
    report["labeling"]["faces_changed_by_boundary_smoothing"] = changed;
    report["bijective"] = c.bijective;
    report["flipped"] = c.flipped;
    report["degenerate"] = c.degenerate;
    report["certificate"] = {{"bijective", c.bijective}, {"flipped", c.flipped}, {"degenerate", c.degenerate},
                             {"open_edges", c.open_edges}, {"inconsistent_vertices", c.inconsistent_vertices},
                             {"bad_transitions", c.bad_transitions}, {"bad_boundary_edges", c.bad_boundary_edges},
                             {"charts_not_covered", c.charts_not_covered}, {"missing_corners", c.missing_corners},
                             {"degree", c.degree}, {"message", c.message}};
    report["e_angle"] = d.e_angle;
    report["e_area"] = d.e_area;
    report["l2_stretch"] = d.l2_stretch;
    report["l2_efficiency"] = d.l2_efficiency;
    report["linf_stretch"] = d.linf_stretch;
    report["symmetric_dirichlet"] = d.symmetric_dirichlet;
    report["metrics_convention"] = "equal-area normalization; per refined triangle, Jacobian from mesh to chart plane";
    const pcp::Polycube* voxels = user ? &user->labeling.placed_polycube : (map.polycube() ? &*map.polycube() : nullptr);
    report["polycube"] = {{"voxels", voxels ? long(voxels->number_of_voxels()) : -1},
                          {"corners", map.number_of_corners()}, {"edges", map.number_of_edges()},
                          {"charts", map.number_of_charts()}, {"genus", map.genus()},
                          {"cuts", map.number_of_cuts()}, {"patches", map.number_of_patches()},
                          {"split_edges", map.number_of_split_edges()}, {"problem", map.polycube_problem()}};
    report["seconds"] = seconds;
    {
      nlohmann::json cpu;
      for(const auto& st : map.stage_cpu_seconds())
        cpu[st.first] = st.second;
      cpu["process"] = double(std::clock()) / CLOCKS_PER_SEC;
      report["cpu_seconds"] = cpu;
    }
    report["options"] = {{"energy", energy}, {"area_weight", options.area_weight},
                         {"minimum_faces", options.minimum_faces},
                         {"relaxation_tolerance", options.relaxation_tolerance},
                         {"global_relaxation_tolerance", options.global_relaxation_tolerance},
                         {"stretch_reweighting_passes", options.stretch_reweighting_passes},
                         {"optimize_plane_coordinates", options.optimize_plane_coordinates}};
    std::ofstream(out_dir + "/report.json") << report.dump(2) << '\n';
    std::cerr << "[polycube_map] bijective " << (c.bijective ? "yes" : "NO") << ", flipped " << c.flipped
              << ", E_angle " << d.e_angle << ", E_area " << d.e_area << ", report " << out_dir << "/report.json\n";
    if(!c.bijective) {
      std::cerr << "polycube_map: the map is not certified bijective: " << c.message << "\n";
      return 3;
    }
    if(user && !user->on_user_polycube) {
      std::cerr << "polycube_map: the map is certified onto a polycube with the structure of " << polycube_file
                << " and the mesh's own plane coordinates, not onto the file's ("
                << (user->on_polycube.imposed ? user->certificate.message : user->on_polycube.problem) << ")\n";
      if(strict_geometry)
        return 3;
    }
    return 0;
  } catch(const pcp::Error& e) {
    std::cerr << "polycube_map: " << e.what() << "\n";
    return e.exit_status();
  } catch(const std::exception& e) {
    std::cerr << "polycube_map: " << e.what() << "\n";
    return 3;
  }
}
