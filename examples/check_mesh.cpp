// check_mesh FILE... [--json] [--repair weld,isolated,duplicates,triangulate,orient,largest|all]
//                    [--no-self-intersections] [--output FILE]
// Prints the input report of each mesh file (ALGORITHM.md section 1). Exit status: 0 when every
// file is a usable closed manifold triangle mesh (warnings allowed), 2 when one has a fatal
// defect, 1 on a usage error. Repairs apply to the mesh in memory; --output writes the repaired
// mesh of a single input to a NEW file, never over an input.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/check_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace pcp = CGAL::Polycube_cross_param;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

int main(int argc, char** argv)
{
  CLI::App app{"Check mesh files (OFF, OBJ, PLY, STL) and report every defect"};
  std::vector<std::string> files, repairs;
  std::string output;
  bool json = false, no_si = false;
  app.add_option("files", files, "mesh files to check")->required();
  app.add_flag("--json", json, "print the reports as JSON");
  app.add_option("--repair", repairs, "repairs: weld, isolated, duplicates, triangulate, orient, largest, all")
    ->delimiter(',')
    ->check(CLI::IsMember({"weld", "isolated", "duplicates", "triangulate", "orient", "largest", "all"}));
  app.add_flag("--no-self-intersections", no_si, "skip the self-intersection test");
  app.add_option("--output", output, "write the (repaired) mesh of the single input to this new file");
  try {
    app.parse(argc, argv);
  } catch(const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 1;
  }

  pcp::Mesh_input_options opt;
  for(const std::string& r : repairs) {
    const bool all = (r == "all");
    if(all || r == "weld") opt.weld_duplicate_vertices = true;
    if(all || r == "isolated") opt.drop_isolated_vertices = true;
    if(all || r == "duplicates") opt.drop_duplicate_faces = true;
    if(all || r == "triangulate") opt.triangulate = true;
    if(all || r == "orient") opt.orient = true;
    if(all || r == "largest") opt.keep_largest_component = true;
  }
  opt.detect_self_intersections = !no_si;
  if(!output.empty()) {
    if(files.size() != 1) { std::cerr << "--output needs exactly one input file\n"; return 1; }
    if(std::filesystem::exists(output)) {
      std::cerr << "--output " << output << ": the file exists; refusing to overwrite it\n";
      return 1;
    }
  }

  int status = 0;
  std::ostringstream js;
  js << "{\"files\":[";
  for(std::size_t i = 0; i < files.size(); ++i) {
    Mesh mesh;
    const pcp::Mesh_check_report rep = pcp::read_and_check_mesh(files[i], mesh, opt);
    status = std::max(status, rep.exit_status());
    if(json) js << (i ? "," : "") << rep.json();
    else std::cout << rep.text();
    if(!output.empty() && rep.mesh_built && !CGAL::IO::write_polygon_mesh(output, mesh, CGAL::parameters::stream_precision(17))) {
      std::cerr << "cannot write " << output << "\n";
      status = std::max(status, 1);
    }
  }
  js << "],\"exit_status\":" << status << "}";
  if(json) std::cout << js.str() << "\n";
  return status;
}
