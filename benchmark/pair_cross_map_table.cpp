// Measures the shared polycube structure and the cross map on pairs of meshes (issue 6 item 3):
// one table row per pair (charts, corners, certificates, cross-map distortion, seconds per step).
// usage: pair_cross_map_table [--out DIR] [--repair-rounds N] [--smoothing-sweeps N] [--remesh N]
//                             [--region-rings N] [--passes N] [--untangle N] [--untangle-cap E] [--relax N]
//                             [--remesh-rings N] [--remesh-untangle N]
//                             [--identity] [--fixed-planes]
//                             [--polycube FILE] [SOURCE TARGET ...]
//   With no pair, runs the generated pairs and the real pairs of PCP_MESH_DIR. With --out, writes
//   per pair DIR/<name>_source_charts.txt, DIR/<name>_target_aligned.off and
//   DIR/<name>_target_charts.txt (one colour value per face, equal for corresponding charts), and
//   DIR/<name>_source_on_target.off (the source connectivity at its images on the target) with
//   DIR/<name>_source_on_target_flipped.txt (1 per flipped face, else 0).
//   --repair-rounds and --smoothing-sweeps set Cross_map_options::embedding_repair_rounds and
//   embedding_smoothing_sweeps (0 0 shows the embedding before its repair), --region-rings
//   Cross_map_options::embedding_region_rings (0: no region relaxation), --passes N
//   Cross_map_options::embedding_repair_passes, --untangle N, --untangle-cap E and --relax N
//   Cross_map_options::embedding_untangling_sweeps, embedding_untangling_cap and
//   embedding_relaxation_sweeps. --remesh N adds the
//   compatible remeshing at samples N (flipped triangles on each side before and after its repair,
//   Hausdorff distances), --remesh-rings N its Compatible_remeshing_options::region_rings,
//   --remesh-untangle N its untangling_sweeps.
//   --identity maps with the identity matrix instead of align_meshes().
//   --fixed-planes sets Polycube_map_options::optimize_plane_coordinates to false. --polycube FILE
//   labels both meshes (the target aligned) with that polycube's structure
//   (label_mesh_from_polycube()), as polycube_morph --polycube does.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Alignment.h>
#include <CGAL/Polycube_cross_param/Compatible_remeshing.h>
#include <CGAL/Polycube_cross_param/Cross_map.h>
#include <CGAL/Polycube_cross_param/Polycube_io.h>
#include <CGAL/Polycube_cross_param/User_polycube_map.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace pcp = CGAL::Polycube_cross_param;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

namespace {

// FNV-1a over the bytes of the vertex images (faces and barycentric coordinates): equal in two
// processes when the cross map is reproducible.
std::uint64_t fingerprint(const std::vector<pcp::Surface_location>& image)
{
  std::uint64_t h = 1469598103934665603ull;
  auto add = [&](const void* p, std::size_t n) {
    const unsigned char* c = static_cast<const unsigned char*>(p);
    for(std::size_t i = 0; i < n; ++i) {
      h ^= c[i];
      h *= 1099511628211ull;
    }
  };
  for(const pcp::Surface_location& l : image) {
    add(&l.face, sizeof(l.face));
    add(l.barycentric.data(), sizeof(double) * 3);
  }
  return h;
}

// A colour value per chart id that separates neighbouring ids (a fixed permutation).
double colour(std::size_t id, std::size_t n) { return double((id * 7919u) % (n > 0 ? n : 1)); }

void write_colours(const std::string& file, const std::vector<std::size_t>& id, std::size_t n)
{
  std::ofstream out(file);
  for(std::size_t c : id)
    out << colour(c, n) << '\n';
}

} // namespace

int main(int argc, char** argv)
{
  std::string out_dir;
  std::vector<std::pair<std::string, std::string>> pairs;
  std::vector<std::string> files;
  pcp::Cross_map_options options;
  std::size_t remesh_samples = 0;
  std::size_t remesh_rings = pcp::Compatible_remeshing_options().region_rings;
  std::size_t remesh_untangle = pcp::Compatible_remeshing_options().untangling_sweeps;
  bool identity = false;
  std::string polycube_file;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--out" && i + 1 < argc)
      out_dir = argv[++i];
    else if(a == "--repair-rounds" && i + 1 < argc)
      options.embedding_repair_rounds = std::size_t(std::stoul(argv[++i]));
    else if(a == "--remesh" && i + 1 < argc)
      remesh_samples = std::size_t(std::stoul(argv[++i]));
    else if(a == "--identity")
      identity = true;
    else if(a == "--region-rings" && i + 1 < argc)
      options.embedding_region_rings = std::size_t(std::stoul(argv[++i]));
    else if(a == "--passes" && i + 1 < argc)
      options.embedding_repair_passes = std::size_t(std::stoul(argv[++i]));
    else if(a == "--untangle" && i + 1 < argc)
      options.embedding_untangling_sweeps = std::size_t(std::stoul(argv[++i]));
    else if(a == "--untangle-cap" && i + 1 < argc)
      options.embedding_untangling_cap = std::stod(argv[++i]);
    else if(a == "--relax" && i + 1 < argc)
      options.embedding_relaxation_sweeps = std::size_t(std::stoul(argv[++i]));
    else if(a == "--remesh-rings" && i + 1 < argc)
      remesh_rings = std::size_t(std::stoul(argv[++i]));
    else if(a == "--remesh-untangle" && i + 1 < argc)
      remesh_untangle = std::size_t(std::stoul(argv[++i]));
    else if(a == "--polycube" && i + 1 < argc)
      polycube_file = argv[++i];
    else if(a == "--fixed-planes")
      options.map.optimize_plane_coordinates = false;
    else if(a == "--smoothing-sweeps" && i + 1 < argc)
      options.embedding_smoothing_sweeps = std::size_t(std::stoul(argv[++i]));
    else
      files.push_back(a);
  }
  for(std::size_t i = 0; i + 1 < files.size(); i += 2)
    pairs.emplace_back(files[i], files[i + 1]);
  if(pairs.empty()) {
    const std::string g = PCP_GENERATED_DIR;
    const char* env = std::getenv("PCP_MESH_DIR");
    const std::string m = (env && *env) ? env : PCP_MESH_DIR_DEFAULT;
    pairs = {{g + "/animal_a.off", g + "/animal_b.off"},
             {g + "/torus.off", m + "/torus_cinolib.obj"},
             {m + "/camel_closed_cgal.off", m + "/horse_closed_vhacd.off"},
             {m + "/torus_cinolib.obj", m + "/donut_jsb.obj"},
             {m + "/eight_cgal.off", m + "/eight_766v_cfwen.off"},
             {m + "/spot.obj", m + "/blub_cinolib.obj"}};
  }
  std::printf("%-44s %7s %7s %6s %6s %5s %5s %5s %8s %8s %6s  %s\n", "pair", "charts", "corners", "shared", "route",
              "F_S", "F_T", "phi", "E_angle", "E_area", "proj", "seconds (align, source label, source map, target label, target map, other leader, compose)");
  for(const auto& p : pairs) {
    Mesh s, t;
    const std::string name = std::filesystem::path(p.first).stem().string() + "__" +
                             std::filesystem::path(p.second).stem().string();
    if(!CGAL::IO::read_polygon_mesh(p.first, s) || !CGAL::IO::read_polygon_mesh(p.second, t)) {
      std::printf("%-44s cannot read\n", name.c_str());
      continue;
    }
    const auto t0 = std::chrono::steady_clock::now();
    pcp::Alignment al;
    try {
      if(identity)
        al.matrix = pcp::Affine_matrix{{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}};
      else
        al = pcp::align_meshes(s, t, {}, pcp::Alignment_options());
    } catch(const std::exception& e) {
      std::printf("%-44s alignment failed: %s\n", name.c_str(), e.what());
      continue;
    }
    const double t_align = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    pcp::Cross_map_result r;
    try {
      pcp::Cross_map_options o = options;
      if(!polycube_file.empty()) {
        const pcp::Polycube polycube = pcp::read_polycube(polycube_file);
        Mesh aligned = t;
        pcp::transform_mesh(aligned, al.matrix);
        const pcp::User_polycube_labeling ls = pcp::label_mesh_from_polycube(s, polycube);
        const pcp::User_polycube_labeling lt = pcp::label_mesh_from_polycube(aligned, polycube);
        if(!ls.pairing.shared || !lt.pairing.shared) {
          std::printf("%-44s the polycube's structure: source %s, target %s\n", name.c_str(),
                      pcp::structure_problem(ls).c_str(), pcp::structure_problem(lt).c_str());
          continue;
        }
        o.source_labels = ls.labels;
        o.target_labels = lt.labels;
      }
      r = pcp::compute_cross_map(s, t, al.matrix, o);
    } catch(const std::exception& e) {
      std::printf("%-44s failed: %s\n", name.c_str(), e.what());
      continue;
    }
    std::string secs = std::to_string(t_align).substr(0, 5);
    for(const auto& st : r.seconds)
      secs += " " + std::to_string(st.second).substr(0, 5);
    const bool composed = r.failure.empty();
    std::printf("%-44s %7zu %7zu %6s %6s %5s %5s %5s %8.3f %8.3f %6.1e  %s\n", name.c_str(), r.charts, r.corners,
                r.pairing.shared ? (r.leader == "source" ? "yes" : "yes/T") : "no", r.pairing.route.substr(0, 6).c_str(),
                r.source_map ? (r.source_certified ? "ok" : "NO") : "-",
                r.target_map ? (r.target_certified ? "ok" : "NO") : "-",
                composed ? (r.charts_not_one_to_one == 0 ? "1-1" : std::to_string(r.charts_not_one_to_one).c_str()) : "-",
                composed ? r.distortion.e_angle : 0.0, composed ? r.distortion.e_area : 0.0, r.max_projection,
                secs.c_str());
    if(r.source_map && !r.source_certified)
      std::printf("    source certificate: %s\n", r.source_map->certificate().message.c_str());
    if(r.target_map && !r.target_certified)
      std::printf("    target certificate: %s\n", r.target_map->certificate().message.c_str());
    for(const std::string& m : r.pairing.attempt_messages)
      std::printf("    attempt %s\n", m.c_str());
    if(!composed)
      std::printf("    failure: %s\n", r.failure.c_str());
    else
    {
      std::printf("    inverse: E_angle %.3f E_area %.3f; source %s; target %s\n", r.inverse_distortion.e_angle,
                  r.inverse_distortion.e_area, r.pairing.source_check.summary().c_str(),
                  r.pairing.target_check.summary().c_str());
      // Phi chart by chart where it is not the direct mean-value map (or not one-to-one).
      for(const auto* list : {&r.phi_charts, &r.phi_inverse_charts})
        for(const pcp::Phi_chart_report& c : *list)
          if(!c.one_to_one || c.method != "mean value")
            std::printf("    %s chart %zu -> %zu (%zu corners): %s, %zu flipped, %zu bad boundary, %zu untangling moves%s\n",
                        list == &r.phi_charts ? "phi" : "phi^-1", c.chart, c.image_chart, c.corners, c.method.c_str(),
                        c.flipped, c.bad_boundary, c.untangle_moves, c.one_to_one ? "" : ", NOT one-to-one");
      const pcp::Embedding_quality& q = r.source_on_target;
      const pcp::Embedding_quality& b = r.target_on_source;
      std::printf("    embedding: source on target flipped %zu -> %zu, degenerate %zu -> %zu (%zu + %zu moves, %zu face "
                  "changes, %zu region moves); target on source flipped %zu -> %zu, degenerate %zu -> %zu (%zu region "
                  "moves); leader %s, %zu charts merged\n",
                  q.flipped_before, q.flipped, q.degenerate_before, q.degenerate, q.repair_moves, q.smoothing_moves,
                  q.face_changes, q.region_moves, b.flipped_before, b.flipped, b.degenerate_before, b.degenerate, b.region_moves, r.leader.c_str(),
                  r.chart_removals);
      std::printf("    embedding energy: source on target %.4f -> %.4f, target on source %.4f -> %.4f; untangling moves "
                  "%zu and %zu, relaxation moves %zu and %zu; flipped by the distortion %zu and %zu; fingerprints "
                  "%016llx %016llx\n", q.energy_before, q.energy, b.energy_before, b.energy, q.untangle_moves,
                  b.untangle_moves, q.relaxation_moves, b.relaxation_moves, r.distortion.flipped, r.inverse_distortion.flipped,
                  static_cast<unsigned long long>(fingerprint(r.source_to_target)),
                  static_cast<unsigned long long>(fingerprint(r.target_to_source)));
      std::string cpu;
      for(const auto& st : r.cpu_seconds)
        cpu += " " + st.first + " " + std::to_string(st.second).substr(0, 6);
      std::printf("    processor seconds:%s\n", cpu.c_str());
      if(remesh_samples > 0) {
        pcp::Compatible_remeshing_options ro;
        ro.samples = remesh_samples;
        ro.region_rings = remesh_rings;
        ro.untangling_sweeps = remesh_untangle;
        try {
          const pcp::Compatible_meshes m = pcp::compatible_remeshing(s, t, r, ro);
          const pcp::Remeshing_hausdorff h = pcp::remeshing_hausdorff(s, t, m);
          std::printf("    remesh samples %zu: %zu triangles; flipped source %zu -> %zu, target %zu -> %zu, polycube %zu; "
                      "%zu vertices moved, %zu edges flipped, %zu region moves, %zu untangling moves; Hausdorff source "
                      "%.9f %%, target %.9f %%; %.2f s\n",
                      remesh_samples, m.triangles.size(), m.source_flipped_before_repair, m.source_flipped,
                      m.target_flipped_before_repair, m.target_flipped, m.polycube_flipped, m.repaired_vertices,
                      m.flipped_edges, m.region_moves, m.untangle_moves, h.source.percent, h.target.percent, m.seconds);
        } catch(const std::exception& e) {
          std::printf("    remesh failed: %s\n", e.what());
        }
      }
    }
    std::fflush(stdout);
    if(!out_dir.empty() && !r.pairing.source_chart_of_face.empty()) {
      std::filesystem::create_directories(out_dir);
      Mesh aligned = t;
      pcp::transform_mesh(aligned, al.matrix);
      CGAL::IO::write_polygon_mesh(out_dir + "/" + name + "_target_aligned.off", aligned,
                                   CGAL::parameters::stream_precision(12));
      const std::size_t n = r.pairing.structure.source_charts;
      write_colours(out_dir + "/" + name + "_source_charts.txt", r.pairing.source_chart_of_face, n);
      write_colours(out_dir + "/" + name + "_target_charts.txt", r.pairing.target_chart_of_face, n);
      if(composed) {
        Mesh on_target = s;
        for(auto v : vertices(on_target)) {
          const auto& p = r.source_to_target[std::size_t(v)].point;
          on_target.point(v) = Kernel::Point_3(p.x(), p.y(), p.z());
        }
        CGAL::IO::write_polygon_mesh(out_dir + "/" + name + "_source_on_target.off", on_target,
                                     CGAL::parameters::stream_precision(17));
        // Flipped as the report counts it (against the sum of the target normals at the corners),
        // in double precision here (for the picture).
        const auto normals =
            pcp::internal::pair_polycube::reference_normal_vector(s, t, r.source_to_target);
        std::ofstream flips(out_dir + "/" + name + "_source_on_target_flipped.txt");
        for(auto f : faces(on_target)) {
          std::vector<Kernel::Point_3> q;
          for(auto v : vertices_around_face(halfedge(f, on_target), on_target))
            q.push_back(on_target.point(v));
          const double d = CGAL::cross_product(q[1] - q[0], q[2] - q[0]) * normals[std::size_t(f)];
          flips << (d < 0 ? 1 : 0) << '\n';
        }
      }
    }
  }
  return 0;
}
