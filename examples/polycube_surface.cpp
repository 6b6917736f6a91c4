// Reads a polycube file, builds its surface and prints its planes, faces and corners; optionally
// writes the surface (two triangles per squarelet) and one colour value per triangle.
// usage: polycube_surface FILE.polycube [--off OUT.off] [--color-by plane|face OUT.txt]
// Exit status: 0 ok, 2 bad arguments or bad input, 3 the method failed.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Polycube_io.h>
#include <CGAL/Polycube_cross_param/Polycube_surface.h>

#include <CLI/CLI.hpp>

#include <cmath>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace pcp = CGAL::Polycube_cross_param;

int main(int argc, char** argv)
{
  std::string file, off;
  std::vector<std::string> color_by;
  CLI::App app{"Reads a polycube file and prints its planes, faces and corners"};
  app.add_option("polycube", file, "polycube file")->required();
  app.add_option("--off", off, "write the surface (two triangles per squarelet)");
  app.add_option("--color-by", color_by, "plane|face OUT.txt: one colour value per triangle")->expected(2);
  try {
    app.parse(argc, argv);
  } catch(const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if(!color_by.empty() && color_by[0] != "plane" && color_by[0] != "face") {
    std::cerr << "polycube_surface: --color-by takes plane or face, not '" << color_by[0] << "'\n";
    return 2;
  }
  try {
    const pcp::Polycube polycube = pcp::read_polycube(file);
    const pcp::Polycube_surface<> surface(polycube);
    std::cout << "voxels " << polycube.number_of_voxels() << ", squarelets " << surface.number_of_squarelets()
              << ", planes " << surface.planes().size() << ", faces " << surface.rectangles().size() << ", corners "
              << surface.corners().size() << ", genus " << surface.genus() << '\n';
    if(!off.empty()) {
      std::ofstream out(off);
      surface.write_off(out, true);
      if(!out) {
        std::cerr << "polycube_surface: cannot write " << off << "\n";
        return 2;
      }
    }
    if(!color_by.empty()) {
      // One value per triangle (two per squarelet); ids are spread over [0,1) so that
      // neighbouring ids get different colours.
      const auto ids = color_by[0] == "face" ? surface.face_map() : surface.plane_map();
      std::ofstream out(color_by[1]);
      for(auto f : surface.mesh().faces()) {
        const double x = std::fmod(0.618033988749895 * static_cast<double>(get(ids, f)), 1.0);
        out << x << '\n' << x << '\n';
      }
      if(!out) {
        std::cerr << "polycube_surface: cannot write " << color_by[1] << "\n";
        return 2;
      }
    }
  } catch(const pcp::Error& e) {
    std::cerr << "polycube_surface: " << e.what() << '\n';
    return e.exit_status();
  } catch(const std::exception& e) {
    std::cerr << "polycube_surface: " << e.what() << '\n';
    return 3;
  }
  return 0;
}
