// Automatic polycube construction on the shared meshes: one table row per mesh
// (faces, genus, voxels, grid lines per axis, polycube genus, symmetric difference, time).
// usage: polycube_construction_table [--verbose] [--out DIR] [MESH ...]   (names relative to PCP_MESH_DIR)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polycube_cross_param/Polycube_construction.h>
#include <CGAL/Polycube_cross_param/internal/Load_mesh.h>
#include <CGAL/Polycube_cross_param/internal/Squarelet_soup.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace pcp = CGAL::Polycube_cross_param;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

int main(int argc, char** argv)
{
  bool verbose = false;
  pcp::Polycube_construction_options options;
  std::string out_dir;
  std::vector<std::string> names;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--verbose") verbose = true;
    else if(a == "--out" && i + 1 < argc) out_dir = argv[++i];
    else if(a == "--lines" && i + 1 < argc) options.grid_lines = std::atoi(argv[++i]);
    else if(a == "--max-lines" && i + 1 < argc) options.max_grid_lines = std::atoi(argv[++i]);
    else if(a == "--line-cost" && i + 1 < argc) options.line_cost = std::atof(argv[++i]);
    else if(a == "--max-voxels" && i + 1 < argc) options.max_voxels = std::size_t(std::atol(argv[++i]));
    else if(a == "--thin" && i + 1 < argc) options.thin_reference = std::atof(argv[++i]);
    else if(a == "--max-weight" && i + 1 < argc) options.max_weight = std::atof(argv[++i]);
    else if(a == "--resolution" && i + 1 < argc) options.fine_resolution = std::atoi(argv[++i]);
    else names.push_back(a);
  }
  const char* env = std::getenv("PCP_MESH_DIR");
  const std::string dir = env && *env ? env : PCP_MESH_DIR_DEFAULT;
  if(names.empty())
    names = {"camel_closed_cgal.off", "horse_closed_vhacd.off", "venus_closed_50k_vhacd.off",
             "venus_closed_711v_vhacd.off", "maxplanck_closed_nf25k.off", "torus_cinolib.obj",
             "eight_cgal.off", "eight_766v_cfwen.off", "bunny_libigl.off", "armadillo_cgal.off",
             "elephant_libigl.obj", "cow_libigl.off", "spot.obj", "blub_cinolib.obj", "donut_jsb.obj",
             "bob_jsb.obj", "bob_small_gc.ply", "kitten_euclid.off", "rocker_arm.obj",
             "joint_genus2_cgal.off", "pretzel_genus3_jsb.obj", "three_hole_smooth_jsb.obj",
             "elephant_genus3_cgal.off", "fertility_genus4_libigl.off", "fandisk_libigl.off",
             "cube_meshed_cgal.off", "B0_surface_mambo.obj", "encrusted_cube_nop.obj",
             "cuboid_torus_with_step_nop.stl", "in_volume_twist_nop.stl",
             "bone003_polycube_layout.obj", "spot_textured.obj"};
  std::printf("| mesh | faces | genus | voxels | lines x,y,z | polycube genus | sym-diff %% | time s |\n");
  std::printf("|---|---:|---:|---:|---|---:|---:|---:|\n");
  int failures = 0;
  for(const std::string& name : names) {
    const std::string path = name.find('/') == std::string::npos ? dir + "/" + name : name;
    Mesh mesh;
    if(!pcp::internal::load_mesh(path, mesh)) {
      std::printf("| %s | - | - | cannot read | | | | |\n", name.c_str());
      ++failures;
      continue;
    }
    pcp::Polycube_construction_report rep;
    try {
      const pcp::Polycube p = pcp::construct_polycube(mesh, options, &rep);
      const auto& c = rep.chosen;
      std::printf("| %s | %zu | %d | %zu | %d,%d,%d | %d | %.1f | %.2f |\n", name.c_str(),
                  std::size_t(num_faces(mesh)), rep.mesh_genus, p.number_of_voxels(),
                  c.lines_per_axis[0], c.lines_per_axis[1], c.lines_per_axis[2], p.genus(),
                  100 * c.symmetric_difference, rep.seconds);
      if(!out_dir.empty()) {
        std::string stem = name.substr(name.rfind('/') + 1);
        stem = stem.substr(0, stem.rfind('.'));
        pcp::internal::write_squarelets_obj(p, out_dir + "/" + stem + "_polycube.obj");
      }
    } catch(const pcp::Error& e) {
      ++failures;
      std::printf("| %s | %zu | %d | FAILED | | | | | %s\n", name.c_str(), std::size_t(num_faces(mesh)),
                  rep.mesh_genus, e.what());
    }
    if(verbose)
      for(const auto& c : rep.candidates)
        std::printf("    lines %2d (%d,%d,%d) voxels %4zu manifold %d genus %2d symdiff %.3f weighted %.3f repaired %zu\n",
                    c.grid_lines, c.lines_per_axis[0], c.lines_per_axis[1], c.lines_per_axis[2], c.voxels,
                    int(c.manifold), c.genus, c.symmetric_difference, c.weighted_difference, c.repaired_cells);
    std::fflush(stdout);
  }
  return failures == 0 ? 0 : 1;
}
