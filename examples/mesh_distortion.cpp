// mesh_distortion SOURCE TARGET [--no-normalization]
// Distortion of the map between two triangle meshes with the same connectivity (the i-th vertex
// of SOURCE goes to the i-th vertex of TARGET), with the conventions of ALGORITHM.md section 8.
// Exit status: 0 on success, 2 for bad input.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Distortion_metrics.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

namespace pcp = CGAL::Polycube_cross_param;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

int main(int argc, char** argv)
{
  std::string source_file, target_file;
  bool no_normalization = false;
  CLI::App app{"Distortion of the map between two triangle meshes with the same connectivity"};
  app.add_option("source", source_file, "source mesh")->required();
  app.add_option("target", target_file, "target mesh, same connectivity and vertex order")->required();
  app.add_flag("--no-normalization", no_normalization, "do not scale the target to the source's area first");
  try {
    app.parse(argc, argv);
  } catch(const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  pcp::Distortion_options options;
  options.equal_area_normalization = !no_normalization;
  Mesh source, target;
  if(!CGAL::IO::read_polygon_mesh(source_file, source) || !CGAL::IO::read_polygon_mesh(target_file, target)) {
    std::cerr << "mesh_distortion: cannot read " << source_file << " or " << target_file << " as a polygon mesh\n";
    return 2;
  }
  try {
    const pcp::Distortion_result r = pcp::distortion_between_meshes(source, target, options);
    std::cout << "faces " << r.faces << "\nE_area " << r.e_area << "\nE_angle " << r.e_angle
              << "\nL2_stretch " << r.l2_stretch << "\nL2_efficiency " << r.l2_efficiency
              << "\nLinf_stretch " << r.linf_stretch << "\nsymmetric_dirichlet " << r.symmetric_dirichlet
              << "\nflipped " << r.flipped << "\ndegenerate " << r.degenerate << "\nscale " << r.scale << "\n";
  } catch(const pcp::Error& e) {
    std::cerr << "mesh_distortion: " << e.what() << "\n";
    return e.exit_status();
  } catch(const std::exception& e) {
    std::cerr << "mesh_distortion: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
