// Polycube voxel form: validation errors, Euler characteristic and genus, file format.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Polycube.h>
#include <CGAL/Polycube_cross_param/Polycube_io.h>

#include "polycube/polycube_corpus.h"
#include "test_support.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace pcp = CGAL::Polycube_cross_param;
using Code = pcp::Polycube_error_code;

namespace {

Code code_of(const pcp::Polycube& p)
{
  const std::optional<pcp::Polycube_error> e = p.diagnose();
  return e ? e->code() : static_cast<Code>(0);
}

} // namespace

TEST(PolycubeError, EveryCodeHasItsOwnMessage)
{
  std::set<std::string> seen;
  for(int c = static_cast<int>(Code::too_few_grid_lines); c <= static_cast<int>(Code::grid_too_large); ++c) {
    const std::string m = pcp::message(static_cast<Code>(c));
    EXPECT_NE(m, "unknown polycube error") << "code " << c;
    EXPECT_TRUE(seen.insert(m).second) << "message of code " << c << " repeats: " << m;
  }
  const pcp::Polycube_error e(Code::edge_contact, "here", 7, 2, {{1, 2, 3}});
  EXPECT_EQ(e.kind(), pcp::Failure_kind::bad_input);
  EXPECT_EQ(e.exit_status(), 2);
  EXPECT_EQ(e.line(), 7);
  EXPECT_NE(std::string(e.what()).find("line 7"), std::string::npos);
  EXPECT_EQ(e.detail(), "here");
}

TEST(Polycube, AccessorsOfAFittedGrid)
{
  pcp::Polycube p(pcp::Polycube::Grid_lines{{{0.0, 0.5, 2.0}, {-1.0, 1.0}, {3.0, 4.0, 4.5, 7.0}}},
                  {{{1, 0, 2}}, {{0, 0, 0}}, {{0, 0, 1}}, {{0, 0, 2}}});
  EXPECT_EQ(p.number_of_cells(0), 2);
  EXPECT_EQ(p.number_of_cells(1), 1);
  EXPECT_EQ(p.number_of_cells(2), 3);
  EXPECT_EQ(p.number_of_voxels(), 4u);
  EXPECT_TRUE(p.is_voxel(1, 0, 2));
  EXPECT_FALSE(p.is_voxel(1, 0, 1));
  EXPECT_FALSE(p.is_voxel(-1, 0, 0));
  EXPECT_FALSE(p.is_voxel(5, 0, 0));
  EXPECT_EQ(p.voxels().front(), (pcp::Cell{{0, 0, 0}})); // sorted
  EXPECT_FALSE(p.is_unit());
  const std::array<double, 6> box = p.cell_box({{1, 0, 2}});
  EXPECT_EQ(box, (std::array<double, 6>{{0.5, -1.0, 4.5, 2.0, 1.0, 7.0}}));
  EXPECT_TRUE(p.is_valid());
  EXPECT_EQ(p.genus(), 0);
  EXPECT_EQ(p.euler_characteristic(), 2);

  p.set_grid_lines(0, {-3.0, -2.0, 10.0});
  EXPECT_EQ(p.grid_line(0, 2), 10.0);
  try {
    p.set_grid_lines(0, {0.0, 1.0});
    ADD_FAILURE() << "no error for a wrong count";
  } catch(const pcp::Polycube_error& e) {
    EXPECT_EQ(e.code(), Code::grid_line_count_mismatch);
  }
  try {
    p.set_grid_lines(2, {0.0, 1.0, 1.0, 2.0});
    ADD_FAILURE() << "no error for equal lines";
  } catch(const pcp::Polycube_error& e) {
    EXPECT_EQ(e.code(), Code::unsorted_grid_lines);
    EXPECT_EQ(e.axis(), 2);
    EXPECT_EQ(e.grid_line_index(), 2);
  }
  EXPECT_EQ(p.grid_line(2, 3), 7.0); // unchanged after the failure

  EXPECT_TRUE(p.insert_voxel({{1, 0, 1}}));
  EXPECT_FALSE(p.insert_voxel({{1, 0, 1}}));
  EXPECT_FALSE(p.insert_voxel({{9, 0, 1}}));
  EXPECT_TRUE(p.erase_voxel({{1, 0, 1}}));
  EXPECT_FALSE(p.erase_voxel({{1, 0, 1}}));
  EXPECT_EQ(p.number_of_voxels(), 4u);
}

TEST(Polycube, EachDefectHasItsCodeAndElement)
{
  EXPECT_EQ(code_of(pcp::Polycube()), Code::too_few_grid_lines);
  EXPECT_EQ(code_of(pcp::Polycube({{1, 1, 1}}, {})), Code::empty);
  EXPECT_EQ(code_of(pcp::Polycube(pcp::Polycube::Grid_lines{{{0, 1}, {0, std::nan("")}, {0, 1}}}, {{{0, 0, 0}}})),
            Code::non_finite_grid_line);
  EXPECT_EQ(code_of(pcp::Polycube(pcp::Polycube::Grid_lines{{{0, 1}, {0, 1}, {1, 0}}}, {{{0, 0, 0}}})),
            Code::unsorted_grid_lines);
  EXPECT_EQ(code_of(pcp::Polycube({{1, 1, 1}}, {{{0, 0, 0}}, {{0, 1, 0}}})), Code::voxel_outside_grid);
  EXPECT_EQ(code_of(pcp::Polycube({{2, 1, 1}}, {{{0, 0, 0}}, {{1, 0, 0}}, {{0, 0, 0}}})), Code::duplicate_voxel);
  EXPECT_EQ(code_of(pcp::Polycube::unit({{{0, 0, 0}}, {{2, 0, 0}}})), Code::disconnected);

  // Two voxels along an edge: the grid edge from vertex (1,1,0) along Z.
  std::optional<pcp::Polycube_error> e = pcp::Polycube::unit({{{0, 0, 0}}, {{1, 1, 0}}}).diagnose();
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code(), Code::edge_contact);
  EXPECT_EQ(e->axis(), 2);
  EXPECT_EQ(e->element(), (pcp::Cell{{1, 1, 0}}));

  // Two voxels at a vertex only.
  e = pcp::Polycube::unit({{{0, 0, 0}}, {{1, 1, 1}}}).diagnose();
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code(), Code::vertex_contact);
  EXPECT_EQ(e->element(), (pcp::Cell{{1, 1, 1}}));

  // The complement configuration: six voxels around a vertex leaving two opposite cells empty.
  std::vector<pcp::Cell> six;
  for(int o = 1; o < 7; ++o)
    six.push_back({{o & 1, (o >> 1) & 1, (o >> 2) & 1}});
  e = pcp::Polycube::unit(six).diagnose();
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code(), Code::vertex_contact);
  EXPECT_EQ(e->element(), (pcp::Cell{{1, 1, 1}}));

  // An L of three voxels plus one touching its end voxel (1,0,0) at the vertex (2,1,1) only,
  // and, instead, one touching it along an edge.
  e = pcp::Polycube::unit({{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{2, 1, 1}}}).diagnose();
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code(), Code::vertex_contact);
  EXPECT_EQ(e->element(), (pcp::Cell{{2, 1, 1}}));
  e = pcp::Polycube::unit({{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{1, 1, 1}}}).diagnose();
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code(), Code::edge_contact);
  EXPECT_EQ(e->axis(), 0);
  EXPECT_EQ(e->element(), (pcp::Cell{{1, 1, 1}}));

  // A closed shell around an empty cell: two surface components, rejected.
  e = pcp::Polycube::unit(pcp_test::box_minus(3, 3, 3, [](int i, int j, int k) { return i == 1 && j == 1 && k == 1; }))
        .diagnose();
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code(), Code::cavity);
  EXPECT_EQ(e->element(), (pcp::Cell{{1, 1, 1}}));

  // non_manifold_elements lists every element: two diagonal columns of height 2 touch along two
  // grid edges (their end vertices are not reported again), a third voxel adds a vertex contact.
  const pcp::Polycube columns = pcp::Polycube::unit({{{0, 0, 0}}, {{1, 1, 0}}, {{0, 0, 1}}, {{1, 1, 1}}});
  const std::vector<pcp::Polycube_error> all = columns.non_manifold_elements();
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].code(), Code::edge_contact);
  EXPECT_EQ(all[1].element(), (pcp::Cell{{1, 1, 1}}));
  pcp::Polycube more({{3, 3, 3}}, columns.voxels());
  more.insert_voxel({{2, 2, 2}});
  const std::vector<pcp::Polycube_error> all3 = more.non_manifold_elements();
  ASSERT_EQ(all3.size(), 3u);
  EXPECT_EQ(all3[2].code(), Code::vertex_contact);
  EXPECT_EQ(all3[2].element(), (pcp::Cell{{2, 2, 2}}));
}

TEST(Polycube, GenusOfTheCorpus)
{
  for(const pcp_test::Corpus_entry& c : pcp_test::polycube_corpus()) {
    SCOPED_TRACE(c.name);
    ASSERT_TRUE(c.polycube.is_valid()) << c.polycube.diagnose()->what();
    EXPECT_EQ(c.polycube.euler_characteristic(), 2 - 2 * c.polycube.genus());
    if(c.genus >= 0) {
      EXPECT_EQ(c.polycube.genus(), c.genus);
    }
  }
}

TEST(PolycubeIo, RoundTripOfTheCorpus)
{
  for(const pcp_test::Corpus_entry& c : pcp_test::polycube_corpus()) {
    SCOPED_TRACE(c.name);
    for(bool grid : {false, true}) {
      std::stringstream s;
      pcp::write_polycube(s, c.polycube, grid);
      const pcp::Polycube back = pcp::read_polycube(s, c.name);
      EXPECT_TRUE(back == c.polycube);
      EXPECT_EQ(back.genus(), c.polycube.genus());
    }
  }
  // Through a file in the build tree.
  const std::filesystem::path dir = std::filesystem::path(PCP_BINARY_DIR) / "test_output";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "ring_fitted.polycube").string();
  const pcp::Polycube ring = pcp_test::polycube_corpus()[7].polycube;
  pcp::write_polycube(path, ring);
  EXPECT_TRUE(pcp::read_polycube(path) == ring);
}

TEST(PolycubeIo, GridLinesKeepEveryDigit)
{
  const pcp::Polycube q(pcp::Polycube::Grid_lines{{{0.1, 1.0 / 3.0, 0.7000000000000001}, {-1e300, 1e300}, {0.0, 5e-324}}},
                        {{{0, 0, 0}}, {{1, 0, 0}}});
  ASSERT_TRUE(q.is_valid());
  std::stringstream s;
  pcp::write_polycube(s, q);
  EXPECT_TRUE(pcp::read_polycube(s) == q);
}

TEST(PolycubeIo, CommentsBlankLinesAndImpliedGrid)
{
  std::istringstream in("\n# a ring\n  polycube 1   # header\n\n"
                        "voxels 8 # count\n"
                        "0 0 0\n1 0 0\n2 0 0\n\n0 1 0\n# the hole is (1,1,0)\n2 1 0\n0 2 0\n1 2 0\n2 2 0\n\n# end\n");
  const pcp::Polycube p = pcp::read_polycube(in, "ring");
  EXPECT_EQ(p.number_of_voxels(), 8u);
  EXPECT_EQ(p.number_of_cells(), (std::array<int, 3>{{3, 3, 1}}));
  EXPECT_TRUE(p.is_unit());
  EXPECT_EQ(p.genus(), 1);
}

// Every hand-written invalid file: its code and the line of the problem.
TEST(PolycubeIo, InvalidFilesGiveTheirCodeAndLine)
{
  struct Case { const char* file; Code code; int line; };
  const Case cases[] = {
    {"edge_contact.polycube", Code::edge_contact, 6},
    {"vertex_contact.polycube", Code::vertex_contact, 5},
    {"vertex_six_around.polycube", Code::vertex_contact, 10},
    {"unsorted_lines.polycube", Code::unsorted_grid_lines, 4},
    {"truncated.polycube", Code::truncated_file, 6},
    {"truncated_line.polycube", Code::truncated_file, 5},
    {"non_integer.polycube", Code::bad_token, 5},
    {"bad_grid_token.polycube", Code::bad_token, 2},
    {"non_finite.polycube", Code::non_finite_grid_line, 3},
    {"outside_grid.polycube", Code::voxel_outside_grid, 7},
    {"negative_index.polycube", Code::voxel_outside_grid, 4},
    {"bad_header.polycube", Code::bad_header, 2},
    {"bad_version.polycube", Code::bad_header, 1},
    {"empty_file.polycube", Code::bad_header, 1},
    {"no_voxels.polycube", Code::empty, 3},
    {"duplicate_voxel.polycube", Code::duplicate_voxel, 6},
    {"cavity.polycube", Code::cavity, 25},
    {"disconnected.polycube", Code::disconnected, 5},
    {"extra_tokens.polycube", Code::unexpected_content, 4},
    {"extra_voxel.polycube", Code::unexpected_content, 5},
    {"unknown_keyword.polycube", Code::unexpected_content, 2},
    {"one_grid_line.polycube", Code::too_few_grid_lines, 2},
    {"missing_voxels_line.polycube", Code::truncated_file, 3},
    {"huge_index.polycube", Code::grid_too_large, 4},
    {"huge_grid.polycube", Code::grid_too_large, 6},
  };
  for(const Case& c : cases) {
    SCOPED_TRACE(c.file);
    const std::string path = pcp_test::test_data(std::string("polycube/") + c.file);
    ASSERT_TRUE(std::filesystem::exists(path));
    try {
      pcp::read_polycube(path);
      ADD_FAILURE() << "read without error";
    } catch(const pcp::Polycube_error& e) {
      EXPECT_EQ(e.code(), c.code) << e.what();
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_NE(std::string(e.what()).find("line " + std::to_string(c.line)), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.file), std::string::npos) << e.what();
    }
  }
  try {
    pcp::read_polycube(pcp_test::test_data("polycube/does_not_exist.polycube"));
    ADD_FAILURE() << "read without error";
  } catch(const pcp::Polycube_error& e) {
    EXPECT_EQ(e.code(), Code::cannot_open_file);
  }
}

TEST(PolycubeIo, ValidFileInTheRepository)
{
  const pcp::Polycube p = pcp::read_polycube(pcp_test::test_data("polycube/genus_2_fitted.polycube"));
  EXPECT_EQ(p.genus(), 2);
  EXPECT_FALSE(p.is_unit());
  EXPECT_EQ(p.grid_line(0, 5), 9.5);
}

// All 254 non-trivial configurations of the eight cells around one grid vertex, against an
// independent classification: the link of the vertex is the graph on the six half-axes whose
// edges are the squarelets at the vertex. A half-axis of degree 4 is an edge contact; otherwise
// the surface is a disk at the vertex iff the link is one cycle.
TEST(Polycube, EveryConfigurationAroundAVertex)
{
  int edge_cases = 0, vertex_cases = 0;
  for(int mask = 1; mask < 255; ++mask) {
    std::vector<pcp::Cell> voxels;
    for(int o = 0; o < 8; ++o)
      if(mask >> o & 1)
        voxels.push_back({{o & 1, (o >> 1) & 1, (o >> 2) & 1}});
    const pcp::Polycube p({{2, 2, 2}}, voxels);
    // Independent link graph: node 2*axis + side.
    std::vector<std::vector<int>> adj(6);
    for(int o = 0; o < 8; ++o)
      for(int b = 0; b < 3; ++b) {
        const int q = o ^ (1 << b);
        if(q < o || ((mask >> o & 1) == (mask >> q & 1)))
          continue;
        const int c = (b + 1) % 3, d = (b + 2) % 3;
        const int n1 = 2 * c + (o >> c & 1), n2 = 2 * d + (o >> d & 1);
        adj[n1].push_back(n2);
        adj[n2].push_back(n1);
      }
    bool degree4 = false;
    for(const auto& a : adj)
      degree4 = degree4 || a.size() == 4;
    int cycles = 0;
    std::vector<bool> seen(6, false);
    for(int s = 0; s < 6; ++s) {
      if(seen[s] || adj[s].empty())
        continue;
      ++cycles;
      std::vector<int> stack{s};
      seen[s] = true;
      while(!stack.empty()) {
        const int x = stack.back();
        stack.pop_back();
        for(int y : adj[x])
          if(!seen[y]) {
            seen[y] = true;
            stack.push_back(y);
          }
      }
    }
    const std::vector<pcp::Polycube_error> bad = p.non_manifold_elements();
    bool edge_reported = false, centre_reported = false;
    for(const pcp::Polycube_error& e : bad) {
      if(e.code() == Code::edge_contact)
        edge_reported = true;
      else if(e.element() == pcp::Cell{{1, 1, 1}})
        centre_reported = true;
      else
        ADD_FAILURE() << "mask " << mask << ": unexpected " << e.what();
    }
    EXPECT_EQ(edge_reported, degree4) << "mask " << mask;
    EXPECT_EQ(centre_reported, !degree4 && cycles > 1) << "mask " << mask;
    edge_cases += degree4 ? 1 : 0;
    vertex_cases += (!degree4 && cycles > 1) ? 1 : 0;
    // A one-cycle link means the voxels and the empty cells of the block are each face-connected:
    // the polycube is valid.
    if(!degree4 && cycles == 1) {
      const std::optional<pcp::Polycube_error> e = p.diagnose();
      EXPECT_FALSE(e) << "mask " << mask << ": " << e->what();
    }
  }
  EXPECT_GT(edge_cases, 0);
  EXPECT_GT(vertex_cases, 0);
  std::cout << "around a vertex: " << edge_cases << " configurations with an edge contact, " << vertex_cases
            << " with only a vertex contact\n";
}

// Every prefix of a valid file and random one-token mutations: either a valid polycube or a
// Polycube_error whose line is in the file; never another exception.
TEST(PolycubeIo, TruncationAndMutationFuzzing)
{
  std::stringstream full;
  pcp::write_polycube(full, pcp_test::polycube_corpus()[7].polycube); // the fitted ring
  const std::string text = full.str();
  const int lines_in_text = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  auto check = [&](const std::string& t, const std::string& what) {
    std::istringstream in(t);
    try {
      const pcp::Polycube p = pcp::read_polycube(in, what);
      EXPECT_TRUE(p.is_valid()) << what;
    } catch(const pcp::Polycube_error& e) {
      EXPECT_GE(e.line(), 1) << what << ": " << e.what();
      EXPECT_LE(e.line(), lines_in_text + 1) << what << ": " << e.what();
    } catch(const std::exception& e) {
      ADD_FAILURE() << what << ": unexpected exception " << e.what();
    }
  };
  int errors = 0;
  for(std::size_t n = 0; n < text.size(); ++n) {
    std::istringstream in(text.substr(0, n));
    try {
      pcp::read_polycube(in);
    } catch(const pcp::Polycube_error&) {
      ++errors;
    }
    check(text.substr(0, n), "prefix " + std::to_string(n));
  }
  EXPECT_GT(errors, static_cast<int>(text.size()) / 2);
  std::mt19937 rng(3);
  const char* replacements[] = {"", "x", "-1", "0", "1e308", "nan", "2147483648", "1.5", "#", "voxels", "7"};
  for(int k = 0; k < 400; ++k) {
    std::string t = text;
    std::uniform_int_distribution<std::size_t> at(0, t.size() - 1);
    std::size_t b = at(rng);
    while(b > 0 && !std::isspace(static_cast<unsigned char>(t[b - 1])))
      --b;
    std::size_t e = b;
    while(e < t.size() && !std::isspace(static_cast<unsigned char>(t[e])))
      ++e;
    t.replace(b, e - b, replacements[rng() % (sizeof replacements / sizeof *replacements)]);
    check(t, "mutation " + std::to_string(k));
  }
}
