// Reads a polycube file, builds its surface and prints its planes, faces and corners; optionally
// writes the surface (two triangles per squarelet) and one colour value per triangle.
// usage: polycube_surface FILE.polycube [--off OUT.off] [--color-by plane|face OUT.txt]
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Polycube_io.h>
#include <CGAL/Polycube_cross_param/Polycube_surface.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <string>

namespace pcp = CGAL::Polycube_cross_param;

int main(int argc, char** argv)
{
  if(argc < 2) {
    std::cerr << "usage: " << argv[0] << " FILE.polycube [--off OUT.off] [--color-by plane|face OUT.txt]\n";
    return 2;
  }
  std::string off, color_by, colors;
  for(int i = 2; i + 1 < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--off")
      off = argv[++i];
    else if(a == "--color-by" && i + 2 < argc) {
      color_by = argv[++i];
      colors = argv[++i];
    }
  }
  try {
    const pcp::Polycube polycube = pcp::read_polycube(argv[1]);
    const pcp::Polycube_surface<> surface(polycube);
    std::cout << "voxels " << polycube.number_of_voxels() << ", squarelets " << surface.number_of_squarelets()
              << ", planes " << surface.planes().size() << ", faces " << surface.rectangles().size() << ", corners "
              << surface.corners().size() << ", genus " << surface.genus() << '\n';
    if(!off.empty()) {
      std::ofstream out(off);
      surface.write_off(out, true);
    }
    if(!colors.empty()) {
      // One value per triangle (two per squarelet); ids are spread over [0,1) so that
      // neighbouring ids get different colours.
      const auto ids = color_by == "face" ? surface.face_map() : surface.plane_map();
      std::ofstream out(colors);
      for(auto f : surface.mesh().faces()) {
        const double x = std::fmod(0.618033988749895 * static_cast<double>(get(ids, f)), 1.0);
        out << x << '\n' << x << '\n';
      }
    }
  } catch(const pcp::Error& e) {
    std::cerr << e.what() << '\n';
    return e.exit_status();
  }
  return 0;
}
