// make_polycube MESH [--lines N] [--out FILE] [--obj FILE] [--fit] [--polycube FILE]
//
// Builds a polycube for a closed mesh automatically (grid lines where the shape's extent
// changes, limbs kept, genus of the mesh), or fits a given polycube file to the mesh
// (--polycube), and prints voxels, squarelets, planes, faces, corners, genus and fit.
// --out writes the polycube file, --obj its surface (quads; .off also works).
// Exit status: 0 ok, 1 usage, 2 bad input, 3 method failed.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polycube_cross_param/Polycube_construction.h>
#include <CGAL/Polycube_cross_param/Polycube_fitting.h>
#include <CGAL/Polycube_cross_param/Polycube_io.h>
#include <CGAL/Polycube_cross_param/Polycube_surface.h>
#include <CGAL/Polycube_cross_param/internal/Load_mesh.h>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

namespace pcp = CGAL::Polycube_cross_param;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

int main(int argc, char** argv)
{
  std::string mesh_path, out_path, obj_path, polycube_path;
  bool fit = false;
  pcp::Polycube_construction_options options;
  CLI::App app{"Builds a polycube for a closed mesh, or fits a polycube file to it"};
  app.add_option("mesh", mesh_path, "closed triangle mesh (OFF, OBJ, PLY, STL)")->required();
  app.add_option("--lines", options.grid_lines, "at most this many grid lines in total (0: chosen automatically)");
  app.add_option("--out", out_path, "write the polycube file");
  app.add_option("--obj", obj_path, "write the polycube's surface (quads; .off also works)");
  app.add_flag("--fit", fit, "fit the automatic polycube to the mesh");
  app.add_option("--polycube", polycube_path, "fit this polycube file to the mesh instead");
  try {
    app.parse(argc, argv);
  } catch(const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  if(options.grid_lines < 0) {
    std::cerr << "make_polycube: --lines takes a number >= 0\n";
    return 1;
  }
  try {
    Mesh mesh;
    if(!pcp::internal::load_mesh(mesh_path, mesh)) {
      std::cerr << "make_polycube: cannot read a polygon mesh from " << mesh_path << "\n";
      return 2;
    }
    pcp::Polycube polycube;
    pcp::Polycube_fit quality;
    if(!polycube_path.empty()) {
      polycube = pcp::fit_polycube(pcp::read_polycube(polycube_path), mesh, pcp::Polycube_fitting_options(), &quality);
      std::printf("fitted %s to %s in %d iterations\n", polycube_path.c_str(), mesh_path.c_str(), quality.iterations);
    } else {
      pcp::Polycube_construction_report report;
      polycube = pcp::construct_polycube(mesh, options, &report);
      std::printf("mesh: %zu faces, genus %d, volume %.6g; construction %.2f s (fine grid %dx%dx%d)\n",
                  std::size_t(num_faces(mesh)), report.mesh_genus, report.mesh_volume, report.seconds,
                  report.fine_cells[0], report.fine_cells[1], report.fine_cells[2]);
      if(fit) polycube = pcp::fit_polycube(polycube, mesh, pcp::Polycube_fitting_options(), &quality);
      else quality = pcp::measure_fit(polycube, mesh);
    }
    const pcp::Polycube_surface<> surface(polycube);
    std::printf("voxels: %zu\nsquarelets: %zu\nplanes: %zu\nfaces: %zu\ncorners: %zu\ngenus: %d\n",
                polycube.number_of_voxels(), surface.number_of_squarelets(), surface.planes().size(),
                surface.rectangles().size(), surface.corners().size(), surface.genus());
    std::printf("grid lines: %zu, %zu, %zu\n", polycube.grid_lines(0).size(), polycube.grid_lines(1).size(),
                polycube.grid_lines(2).size());
    std::printf("fit: symmetric difference %.2f%% of the mesh volume; mean distance mesh->polycube %.4g, "
                "polycube->mesh %.4g (%.2f%% / %.2f%% of the bbox diagonal)\n",
                100 * quality.relative_symmetric_difference, quality.mean_distance_mesh_to_polycube,
                quality.mean_distance_polycube_to_mesh,
                100 * quality.mean_distance_mesh_to_polycube / quality.bbox_diagonal,
                100 * quality.mean_distance_polycube_to_mesh / quality.bbox_diagonal);
    if(!out_path.empty()) pcp::write_polycube(out_path, polycube);
    if(!obj_path.empty() && !CGAL::IO::write_polygon_mesh(obj_path, surface.mesh(), CGAL::parameters::stream_precision(17))) {
      std::cerr << "make_polycube: cannot write " << obj_path << "\n";
      return 2;
    }
  } catch(const pcp::Error& e) {
    std::cerr << "make_polycube: " << e.what() << "\n";
    return e.exit_status();
  } catch(const std::exception& e) {
    std::cerr << "make_polycube: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
