// Shared helpers of the test_input suite.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PCP_TEST_INPUT_UTIL_H
#define PCP_TEST_INPUT_UTIL_H

#include <CGAL/Polycube_cross_param/check_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <fstream>
#include <initializer_list>
#include <iterator>
#include <set>
#include <sstream>
#include <string>

namespace pcp_test {

namespace pcp = CGAL::Polycube_cross_param;
using Input_mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
using Defects = std::set<pcp::Mesh_defect>;

inline std::string defect_names(const Defects& s)
{
  std::string out = "{";
  for(pcp::Mesh_defect d : s) out += std::string(out.size() > 1 ? ", " : "") + pcp::mesh_defect_name(d);
  return out + "}";
}

inline std::string file_bytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

} // namespace pcp_test

#endif // PCP_TEST_INPUT_UTIL_H
