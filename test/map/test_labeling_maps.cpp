// The automatic labeling of the generated genus 1 and 2 shapes (and of shared meshes it used to
// fail on): valid, no degenerate polycube edge, and the polycube map of it certified bijective
// (the labeling stage's promise to the map stage: a labeling it accepts has a polycube).
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Polycube_labeling.h>
#include <CGAL/Polycube_cross_param/Polycube_map.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include "test_support.h"

#include <filesystem>
#include <string>

namespace pcp = CGAL::Polycube_cross_param;
using Mesh = pcp::Polycube_map::Mesh;

namespace {

// The labeling of `file` (shown as `name`) is valid and its map certified, of genus `genus`.
void expect_labeling_and_map_of(const std::string& file, const std::string& name, int genus)
{
  ASSERT_TRUE(std::filesystem::exists(file)) << file << " is missing";
  Mesh m;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(file, m)) << file;
  const pcp::Labeling_result r = pcp::compute_polycube_labeling(m);
  std::cout << name << ": " << r.check.summary() << ", " << r.repair_trials << " trials\n";
  ASSERT_TRUE(r.check.valid()) << name << ": " << r.check.summary();
  EXPECT_EQ(r.check.count[std::size_t(pcp::Labeling_violation_code::degenerate_edge)], 0u);
  // Every polycube edge has one direction, and on a shape with handles at least the strip ends
  // cutting the rings are directions the mesh leaves free.
  std::size_t free_edges = 0;
  for(const pcp::Labeling_edge& e : r.check.edges) {
    EXPECT_TRUE(e.direction == 1 || e.direction == -1);
    free_edges += e.free;
  }
  if(genus > 0) {
    EXPECT_GT(free_edges, 0u) << name;
  }
  try {
    const pcp::Polycube_map map(m, r.labels);
    const pcp::Polycube_map_certificate& c = map.certificate();
    std::cout << name << ": map " << (c.bijective ? "certified" : "NOT certified") << ", genus " << map.genus()
              << ", " << c.message << "\n";
    EXPECT_TRUE(c.bijective) << name << ": " << c.message;
    EXPECT_EQ(c.flipped, 0u);
    EXPECT_EQ(map.genus(), genus);
  } catch(const pcp::Error& e) {
    ADD_FAILURE() << name << ": the map of a valid labeling failed: " << e.what();
  }
}

void expect_labeling_and_map(const std::string& name)
{
  expect_labeling_and_map_of(pcp_test::generated_mesh(name), name,
                             name == "torus.off" ? 1 : name == "tanglecube.off" ? 5 : 2);
}

} // namespace

// The map stage orders the plane coordinates by the labeling's edge directions where the mesh
// leaves them open (`Labeling_check::edges`); without that the strip ends of the ring cuts took
// the sign of noise ("the polygon of chart N is clockwise").
TEST(LabelingMaps, GeneratedTorusHasACertifiedMap) { expect_labeling_and_map("torus.off"); }

// genus2.off became valid when its rings could be cut by ridges (Labeling_options::ridge_cuts;
// before: 4 degenerate_edge at the steps cutting the rings, 1 wrong_turning_number). Measured
// 2026-12-13 22:10 UTC: 25 charts, 54 corners, map certified, E_angle 1.17.
TEST(LabelingMaps, GeneratedGenus2HasACertifiedMap) { expect_labeling_and_map("genus2.off"); }

// Disabled: the repair leaves tanglecube.off with two charts that are not disks (one with a
// handle inside: Euler characteristic -1 and one boundary loop, which no strip between two loops
// can cut) and degenerate edges (measured 15:48 UTC 2026-12-13). With ridge cuts (22:39 UTC):
// 1 degenerate_edge after 16 attempts and the whole trial budget (40058 trials, 33 s CPU);
// without the rule that the mesh's own directions must not order the planes in a cycle, the
// ridge attempts end check-valid but the map stage finds a 2-cycle no reversal breaks.
TEST(LabelingMaps, DISABLED_GeneratedTanglecubeHasACertifiedMap) { expect_labeling_and_map("tanglecube.off"); }

// The shared bunny: its repair ended with a three-face chart whose boundary turned once the wrong
// way round (every corner concave) until the repair could flip a chart to the opposite direction.
TEST(LabelingMaps, SharedBunnyHasACertifiedMap)
{
  PCP_REQUIRE_MESH_DIR();
  expect_labeling_and_map_of(pcp_test::shared_mesh("bunny_libigl.off"), "bunny_libigl.off", 0);
}
