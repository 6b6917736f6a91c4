// mesh_distortion SOURCE TARGET [--no-normalization]
// Distortion of the map between two triangle meshes with the same connectivity (the i-th vertex
// of SOURCE goes to the i-th vertex of TARGET), with the conventions of ALGORITHM.md section 8.
// Exit status: 0 on success, 2 for bad input.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Distortion_metrics.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <iostream>
#include <string>

namespace pcp = CGAL::Polycube_cross_param;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

int main(int argc, char** argv)
{
  if(argc < 3) {
    std::cerr << "usage: mesh_distortion SOURCE TARGET [--no-normalization]\n";
    return 2;
  }
  pcp::Distortion_options options;
  if(argc > 3 && std::string(argv[3]) == "--no-normalization")
    options.equal_area_normalization = false;
  Mesh source, target;
  if(!CGAL::IO::read_polygon_mesh(argv[1], source) || !CGAL::IO::read_polygon_mesh(argv[2], target)) {
    std::cerr << "cannot read " << argv[1] << " or " << argv[2] << " as a polygon mesh\n";
    return 2;
  }
  try {
    const pcp::Distortion_result r = pcp::distortion_between_meshes(source, target, options);
    std::cout << "faces " << r.faces << "\nE_area " << r.e_area << "\nE_angle " << r.e_angle
              << "\nL2_stretch " << r.l2_stretch << "\nL2_efficiency " << r.l2_efficiency
              << "\nLinf_stretch " << r.linf_stretch << "\nsymmetric_dirichlet " << r.symmetric_dirichlet
              << "\nflipped " << r.flipped << "\ndegenerate " << r.degenerate << "\nscale " << r.scale << "\n";
  } catch(const pcp::Error& e) {
    std::cerr << e.what() << "\n";
    return e.exit_status();
  }
  return 0;
}
