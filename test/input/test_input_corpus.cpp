// The defect table of every mesh file in PCP_MESH_DIR: each report must contain exactly the
// listed set of defect codes, the sizes SOURCES.md gives, the genus SOURCES.md gives, and the
// counts where our definitions and SOURCES.md's agree. Self-intersections: only presence or
// absence is asserted from SOURCES.md (its float test differs from CGAL's exact count on camel,
// cow, venus 50k), except where CGAL's exact count is known.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "input/input_test_util.h"

#include "test_support.h"

#include <CGAL/boost/graph/helpers.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

using namespace pcp_test;
using D = pcp::Mesh_defect;

namespace {

struct Corpus_row
{
  const char* file;
  std::size_t vertices; // as SOURCES.md counts them (STL after welding bit-identical corners)
  std::size_t faces;
  std::optional<int> genus; // nothing: n/a (non-manifold or non-orientable)
  Defects defects;
  std::map<D, std::size_t> counts; // exact counts asserted (a subset of `defects`)
};

const D SI = D::self_intersections;
const D BORDER = D::border_cycles;
const D DUPV = D::duplicate_points;
const D COMPS = D::several_components;

const std::vector<Corpus_row>& corpus()
{
  static const std::vector<Corpus_row> rows = {
    // Paper pairs
    {"camel_closed_cgal.off", 9770, 19536, 0, {SI}, {{SI, 20}}},
    {"horse_closed_vhacd.off", 19851, 39698, 0, {}, {}},
    {"venus_closed_50k_vhacd.off", 50002, 100000, 0, {SI}, {}},
    {"venus_closed_711v_vhacd.off", 711, 1418, 0, {}, {}},
    {"venus_open_711v.obj", 711, 1396, 0, {BORDER}, {{BORDER, 1}}},
    {"maxplanck_closed_nf25k.off", 12556, 25108, 0, {}, {}},
    {"torus_cinolib.obj", 768, 1536, 1, {}, {}},
    {"eight_cgal.off", 315, 634, 2, {}, {}},
    {"eight_766v_cfwen.off", 766, 1536, 2, {}, {}},
    // Other genus 0
    {"bunny_libigl.off", 3485, 6966, 0, {}, {}},
    {"armadillo_cgal.off", 26002, 52000, 0, {}, {}},
    {"elephant_libigl.obj", 6034, 12064, 0, {}, {}},
    {"cow_libigl.off", 2762, 5520, 0, {DUPV, SI}, {{DUPV, 1}}},
    {"spot.obj", 2930, 5856, 0, {}, {}},
    {"spot_textured.obj", 2930, 5856, 0, {}, {}},
    {"blub_cinolib.obj", 7106, 14208, 0, {}, {}},
    // Genus 1..9
    {"donut_jsb.obj", 1271, 2542, 1, {}, {}},
    {"bob_jsb.obj", 5344, 10688, 1, {}, {}},
    {"bob_small_gc.ply", 250, 500, 1, {}, {}},
    {"kitten_euclid.off", 2500, 5000, 1, {}, {}},
    {"rocker_arm.obj", 10044, 20088, 1, {}, {}},
    {"joint_genus2_cgal.off", 221, 446, 2, {}, {}},
    {"pretzel_genus3_jsb.obj", 1780, 3568, 3, {}, {}},
    {"three_hole_smooth_jsb.obj", 4348, 8704, 3, {}, {}},
    {"elephant_genus3_cgal.off", 2775, 5558, 3, {}, {}},
    {"fertility_genus4_libigl.off", 4494, 9000, 4, {}, {}},
    {"couplingdown_genus9_cgal.off", 1841, 3714, 9, {}, {}},
    // CAD and polycube-like
    {"fandisk_libigl.off", 7229, 14454, 0, {}, {}},
    {"cube_meshed_cgal.off", 866, 1728, 0, {}, {}},
    {"B0_surface_mambo.obj", 9984, 19964, 0, {}, {}},
    {"encrusted_cube_nop.obj", 24823, 49642, 0, {}, {}}, // has `l` lines, which CGAL 5.5's OBJ reader refuses
    {"cuboid_torus_with_step_nop.stl", 26, 52, 1, {}, {}},
    {"in_volume_twist_nop.stl", 874, 1752, 2, {}, {}},
    {"connected24_nonmanifold_nop.stl", 57, 96, std::nullopt, {D::non_manifold_vertices}, {{D::non_manifold_vertices, 1}}},
    {"bone003_polycube_layout.obj", 1758, 3512, 0, {}, {}},
    // With boundary. Coincident vertices along cuts touch their neighbours: CGAL counts those
    // touching face pairs as intersecting (SOURCES.md's float test skips them).
    {"eight_open_cfwen.off", 814, 1536, 0, {BORDER, DUPV, SI}, {{BORDER, 4}, {DUPV, 48}}},
    {"camelhead_libigl.off", 11381, 22704, 0, {BORDER, SI}, {{BORDER, 1}, {SI, 5}}},
    {"elephant_with_holes_cgal.off", 2798, 4463, 3, {BORDER, DUPV, SI}, {{BORDER, 106}, {DUPV, 65}}},
    // Deliberately nasty
    {"stanford_bunny_raw_scan.obj", 35947, 69451, 0, {BORDER, D::isolated_vertices},
     {{BORDER, 5}, {D::isolated_vertices, 1113}}},
    {"degenerated_sd_cgal.off", 7068, 13477, 8, {BORDER, COMPS, D::degenerate_faces, DUPV, SI},
     {{BORDER, 3}, {COMPS, 8}, {D::degenerate_faces, 4}, {DUPV, 3}}},
    {"cube_shuffled_cgal.off", 8, 12, 0, {D::inconsistent_orientation}, {{D::inconsistent_orientation, 9}}},
    {"overlapping_triangles_cgal_pmp.off", 4, 2, 0, {BORDER, SI}, {{BORDER, 1}, {SI, 1}}}, // the fold is found
    {"hourglass_ico_gc.obj", 23, 40, std::nullopt, {D::non_manifold_vertices}, {{D::non_manifold_vertices, 1}}},
    {"moebius_gc.obj", 280, 224, std::nullopt, {D::non_orientable, D::not_triangles, BORDER},
     {{D::not_triangles, 224}, {BORDER, 1}, {D::non_orientable, 1}}},
    {"spheres_intersecting_cgal.off", 324, 640, 0, {COMPS, SI}, {{COMPS, 2}, {SI, 88}}},
    {"pig_selfintersecting_cgal.off", 468, 891, 0, {BORDER, SI}, {{BORDER, 7}, {SI, 3}}},
    {"teapot_alec.obj", 3644, 6320, std::nullopt, {D::non_manifold_vertices, BORDER, COMPS, DUPV, SI},
     {{D::non_manifold_vertices, 38}, {COMPS, 4}, {DUPV, 403}}},
    {"truck_libigl.obj", 2956, 4770, std::nullopt,
     {D::non_manifold_edges, D::non_manifold_vertices, D::inconsistent_orientation, BORDER, COMPS, SI},
     {{D::non_manifold_edges, 54}, {COMPS, 50}, {SI, 424}}},
  };
  return rows;
}

bool is_mesh_file(const std::filesystem::path& p)
{
  const std::string e = p.extension().string();
  return e == ".off" || e == ".obj" || e == ".ply" || e == ".stl";
}

// The first vertex of an OFF or OBJ file, parsed independently of the package's readers.
std::optional<std::array<double, 3>> first_vertex(const std::string& path)
{
  std::ifstream in(path);
  std::string line;
  const bool off = path.size() > 4 && path.substr(path.size() - 4) == ".off";
  int stage = 0; // OFF: 0 header, 1 counts, 2 first vertex
  while(std::getline(in, line)) {
    const std::size_t h = line.find('#');
    if(h != std::string::npos) line.resize(h);
    std::istringstream ls(line);
    std::string tok;
    if(!(ls >> tok)) continue;
    if(!off) {
      if(tok != "v") continue;
      std::array<double, 3> p;
      if(ls >> p[0] >> p[1] >> p[2]) return p;
      return std::nullopt;
    }
    if(stage == 0) { stage = 1; std::string rest; if(ls >> rest) stage = 2; continue; }
    if(stage == 1) { stage = 2; continue; }
    std::array<double, 3> p;
    p[0] = std::stod(tok);
    if(ls >> p[1] >> p[2]) return p;
    return std::nullopt;
  }
  return std::nullopt;
}

std::string test_name(const std::string& file)
{
  std::string n;
  for(char c : file) n += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return n;
}

} // namespace

TEST(InputCorpus, TheTableListsEveryMeshFileOfTheFolder)
{
  PCP_REQUIRE_MESH_DIR();
  std::set<std::string> in_dir, in_table;
  for(const auto& e : std::filesystem::directory_iterator(mesh_dir()))
    if(e.is_regular_file() && is_mesh_file(e.path())) in_dir.insert(e.path().filename().string());
  for(const Corpus_row& r : corpus()) EXPECT_TRUE(in_table.insert(r.file).second) << r.file << " listed twice";
  EXPECT_EQ(in_dir, in_table);
  EXPECT_GE(in_dir.size(), 40u);
}

class InputCorpusFile : public ::testing::TestWithParam<Corpus_row> {};

TEST_P(InputCorpusFile, ReportHasExactlyTheExpectedDefects)
{
  PCP_REQUIRE_MESH_DIR();
  const Corpus_row& row = GetParam();
  const std::string path = shared_mesh(row.file);
  const std::string before = file_bytes(path);
  Input_mesh m;
  const auto t0 = std::chrono::steady_clock::now();
  const pcp::Mesh_check_report rep = pcp::read_and_check_mesh(path, m);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("seconds", std::to_string(seconds));

  EXPECT_EQ(rep.codes(), row.defects) << "got " << defect_names(rep.codes()) << "\n" << rep.text();
  EXPECT_EQ(rep.file_vertices, row.vertices);
  EXPECT_EQ(rep.file_faces, row.faces);
  EXPECT_EQ(rep.genus, row.genus) << rep.text();
  for(const auto& [code, count] : row.counts) {
    ASSERT_TRUE(rep.has(code)) << pcp::mesh_defect_name(code);
    EXPECT_EQ(rep.find(code)->count, count) << pcp::mesh_defect_name(code);
  }
  for(const pcp::Mesh_defect_entry& e : rep.defects) {
    EXPECT_GT(e.count, 0u) << pcp::mesh_defect_name(e.code);
    EXPECT_FALSE(e.example.empty()) << pcp::mesh_defect_name(e.code);
  }
  for(const std::string& n : rep.notes) EXPECT_EQ(n.find("internal"), std::string::npos) << n;
  EXPECT_TRUE(rep.geometry_checked);

  bool usable = true;
  for(D d : row.defects) usable = usable && !pcp::is_fatal(d);
  EXPECT_EQ(rep.is_usable_closed_manifold(), usable) << rep.text();
  EXPECT_EQ(rep.exit_status(), usable ? 0 : 2);
  if(usable) {
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m));
    EXPECT_TRUE(CGAL::is_triangle_mesh(m));
    EXPECT_TRUE(CGAL::is_closed(m));
    EXPECT_EQ(num_vertices(m), row.vertices);
    EXPECT_EQ(num_faces(m), row.faces);
    const long long chi = static_cast<long long>(num_vertices(m)) - static_cast<long long>(num_edges(m)) +
                          static_cast<long long>(num_faces(m));
    EXPECT_EQ(chi, 2 - 2 * *row.genus);
    // The file's vertex order is kept (feature files refer to it).
    const std::string f = row.file;
    if(f.size() > 4 && f.substr(f.size() - 4) != ".stl" && f.substr(f.size() - 4) != ".ply") {
      const auto p = first_vertex(path);
      ASSERT_TRUE(p.has_value());
      const auto& q = m.point(*vertices(m).begin());
      EXPECT_EQ(q.x(), (*p)[0]);
      EXPECT_EQ(q.y(), (*p)[1]);
      EXPECT_EQ(q.z(), (*p)[2]);
    }
  }
  if(row.faces >= 40000) {
#if !defined(__SANITIZE_ADDRESS__)
    EXPECT_LT(seconds, 10.0) << "reading and checking " << row.file;
#endif
    std::cout << "[ timing   ] " << row.file << ": " << seconds << " s\n";
  }
  EXPECT_EQ(file_bytes(path), before) << "the input file must never change";
}

INSTANTIATE_TEST_SUITE_P(Meshes, InputCorpusFile, ::testing::ValuesIn(corpus()),
                         [](const ::testing::TestParamInfo<Corpus_row>& i) { return test_name(i.param.file); });

// The soup's own self-intersection test (used for soups CGAL cannot turn into a mesh) agrees with
// CGAL::Polygon_mesh_processing::self_intersections on meshes.
TEST(InputCorpus, SoupSelfIntersectionsAgreeWithCgal)
{
  PCP_REQUIRE_MESH_DIR();
  for(const char* f : {"camel_closed_cgal.off", "cow_libigl.off", "spheres_intersecting_cgal.off",
                       "pig_selfintersecting_cgal.off", "eight_open_cfwen.off", "overlapping_triangles_cgal_pmp.off",
                       "bunny_libigl.off"}) {
    SCOPED_TRACE(f);
    Input_mesh m;
    const pcp::Mesh_check_report mesh_rep = pcp::read_and_check_mesh(shared_mesh(f), m);
    ASSERT_TRUE(mesh_rep.mesh_built);
    pcp::Polygon_soup soup;
    ASSERT_TRUE(pcp::read_polygon_soup_file(shared_mesh(f), soup).ok);
    const pcp::Mesh_check_report soup_rep = pcp::check_polygon_soup(soup, {}, f);
    const std::size_t a = mesh_rep.has(SI) ? mesh_rep.find(SI)->count : 0;
    const std::size_t b = soup_rep.has(SI) ? soup_rep.find(SI)->count : 0;
    EXPECT_EQ(a, b);
    EXPECT_EQ(mesh_rep.codes(), soup_rep.codes());
  }
}
