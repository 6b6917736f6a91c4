// labeling_table [MESH...] [--compactness C] [--fidelity W] [--lookahead WIDTH TRIALS] [--max-trials N]
//                [--max-seconds S] [--no-ridges] [--no-last-pass] [--out DIR]
// (--compactness C: only that value instead of the default schedule; --lookahead, --max-trials and
// --max-seconds set Labeling_options::lookahead_width / lookahead_trials, max_trials (0: no
// limit) and max_seconds). 'total trials' are the candidate edits of all attempts, 'cpu s' the
// process CPU time of the labeling. 'misfit' is the
// area-weighted mean of 1 - n.d (face normal against its label's direction).
// Automatic six-direction polycube labeling (normals, Potts graph cut, validity repair) of each
// mesh; prints a table: faces, charts after each step, repair rounds, validity (the violation
// counts per code, degenerate_edge included), times. With no
// mesh, runs the generated shapes (PCP_GENERATED_DIR) and a few real meshes (PCP_MESH_DIR).
// --out DIR writes DIR/<mesh>.labels (one label per face) for rendering.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Polycube_labeling.h>
#include <CGAL/Polycube_cross_param/check_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdio>
#include <ctime>
#include <limits>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace pcp = CGAL::Polycube_cross_param;
namespace fs = std::filesystem;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

int main(int argc, char** argv)
{
  std::vector<std::string> files;
  std::string out_dir;
  pcp::Labeling_options options;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--compactness" && i + 1 < argc)
      options.compactness = {std::atof(argv[++i])};
    else if(a == "--fidelity" && i + 1 < argc)
      options.repair_fidelity_weight = std::atof(argv[++i]);
    else if(a == "--lookahead" && i + 2 < argc) {
      options.lookahead_width = std::size_t(std::atoi(argv[++i]));
      options.lookahead_trials = std::size_t(std::atoi(argv[++i]));
    } else if(a == "--max-trials" && i + 1 < argc) {
      const long n = std::atol(argv[++i]);
      options.max_trials = n > 0 ? std::size_t(n) : std::numeric_limits<std::size_t>::max();
    } else if(a == "--max-seconds" && i + 1 < argc)
      options.max_seconds = std::atof(argv[++i]);
    else if(a == "--no-ridges")
      options.ridge_cuts = false;
    else if(a == "--no-last-pass")
      options.last_pass = false;
    else if(a == "--out" && i + 1 < argc)
      out_dir = argv[++i];
    else
      files.push_back(a);
  }
  if(files.empty()) {
    const char* env = std::getenv("PCP_MESH_DIR");
    const fs::path mesh_dir = (env && *env) ? fs::path(env) : fs::path(PCP_MESH_DIR_DEFAULT);
    for(const char* g : {"blob.off", "torus.off", "genus2.off", "tanglecube.off", "animal_a.off", "animal_b.off"})
      if(fs::exists(fs::path(PCP_GENERATED_DIR) / g))
        files.push_back((fs::path(PCP_GENERATED_DIR) / g).string());
    for(const char* m : {"camel_closed_cgal.off", "horse_closed_vhacd.off", "bunny_libigl.off", "spot.obj",
                         "cow_libigl.off", "torus_cinolib.obj", "donut_jsb.obj", "eight_cgal.off", "eight_766v_cfwen.off",
                         "kitten_euclid.off", "bob_small_gc.ply"})
      if(fs::exists(mesh_dir / m))
        files.push_back((mesh_dir / m).string());
  }
  if(!out_dir.empty())
    fs::create_directories(out_dir);
  std::printf("| mesh | faces | charts (normals) | charts (graph cut) | charts (final) | repair rounds / edits / trials "
              "| compactness, absorb ratio, fidelity weight (attempts) | misfit (normals -> final) | result | graph cut s | repair s | total trials | cpu s |\n|---|---:|---:|---:|---:|---|---|---|---|---:|---:|---:|---:|\n");
  int status = 0;
  for(const std::string& file : files) {
    Mesh m;
    try {
      pcp::read_closed_manifold_mesh(file, m);
    } catch(const pcp::Error& e) {
      std::fprintf(stderr, "%s: %s\n", file.c_str(), e.what());
      status = 2;
      continue;
    }
    const std::clock_t cpu0 = std::clock();
    const pcp::Labeling_result r = pcp::compute_polycube_labeling(m, options);
    const double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
    std::printf("| %s | %zu | %zu | %zu | %zu | %zu / %zu / %zu | %g, %g, %g (%zu) | %.3f -> %.3f | %s | %.2f | %.2f | %zu | %.2f |\n",
                fs::path(file).filename().string().c_str(), std::size_t(num_faces(m)), r.charts_by_normals,
                r.charts_after_graph_cut, r.charts, r.repair_rounds, r.repair_edits, r.repair_trials,
                r.compactness, r.absorb_ratio, r.fidelity_weight, r.attempts, r.misfit_by_normals, r.misfit, (r.check.summary() + (r.ridge_cuts ? " (ridge cuts)" : "") + (r.last_pass ? " (last pass)" : "") + (r.budget_spent ? " (trial budget spent)" : "") + (r.timed_out ? " (time budget spent)" : "")).c_str(), r.seconds_graph_cut,
                r.seconds_repair, r.total_trials, cpu);
    std::fflush(stdout);
    for(std::size_t k = 0; k < r.check.violations.size() && k < 5; ++k)
      std::fprintf(stderr, "  %s: %s\n", fs::path(file).filename().string().c_str(),
                   r.check.violations[k].message.c_str());
    if(!out_dir.empty())
      pcp::write_labeling((fs::path(out_dir) / (fs::path(file).stem().string() + ".labels")).string(), r.labels);
  }
  return status;
}
