// Writes the package's own meshes (implicit shapes meshed with CGAL Mesh_3) as OFF files:
// blob, torus, genus2, tanglecube, animal_a, animal_b. Run at build time into
// build/generated_meshes; the output is identical from run to run.
//
//   generate_meshes --out DIR [--only NAME]
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Implicit_shapes.h>

#include <CGAL/IO/OFF.h>
#include <CGAL/Surface_mesh.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace PCP = CGAL::Polycube_cross_param;
using Mesh = CGAL::Surface_mesh<PCP::Implicit_kernel::Point_3>;

int main(int argc, char** argv)
{
  CLI::App app{"Writes the package's generated meshes (implicit shapes meshed with CGAL Mesh_3) as OFF files"};
  std::string out_dir, only;
  app.add_option("--out", out_dir, "output folder (created if missing)")->required();
  app.add_option("--only", only, "write only this shape (blob, torus, genus2, tanglecube, animal_a, animal_b)");
  try {
    app.parse(argc, argv);
  } catch(const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2; // --help is not an error; a bad command line is bad input
  }

  try {
    const std::vector<PCP::Implicit_shape> shapes =
      only.empty() ? PCP::implicit_shapes() : std::vector<PCP::Implicit_shape>{PCP::implicit_shape(only)};
    std::filesystem::create_directories(out_dir);
    for(const PCP::Implicit_shape& shape : shapes) {
      const auto start = std::chrono::steady_clock::now();
      Mesh mesh;
      PCP::make_implicit_shape_mesh(shape, mesh);
      // Write to a temporary file first so that an interrupted build never leaves a partial mesh.
      const std::filesystem::path path = std::filesystem::path(out_dir) / (shape.name + ".off");
      const std::filesystem::path tmp = path.string() + ".tmp";
      {
        std::ofstream os(tmp);
        // 17 significant digits: reading the file back gives exactly the meshed coordinates.
        if(!os || !CGAL::IO::write_OFF(os, mesh, CGAL::parameters::stream_precision(17)) || !os.flush()) {
          std::cerr << "error: cannot write " << tmp << "\n";
          return 2;
        }
      }
      std::filesystem::rename(tmp, path);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::cout << path.string() << ": " << num_vertices(mesh) << " vertices, " << num_faces(mesh)
                << " faces, genus " << shape.genus << ", " << seconds << " s\n";
    }
  } catch(const PCP::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return e.exit_status();
  } catch(const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
