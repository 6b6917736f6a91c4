// Defect codes and messages; the readers on small hand-made files, valid and broken; fuzzing by
// truncation and byte mutation (no crash, a defined report).
// SPDX-License-Identifier: GPL-3.0-or-later
#include "input/input_test_util.h"

#include "test_support.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

using namespace pcp_test;
using D = pcp::Mesh_defect;

TEST(InputDefects, EveryCodeHasANonEmptyDistinctMessageAndName)
{
  std::set<std::string> messages, names;
  for(int c = 1; c <= pcp::number_of_mesh_defects; ++c) {
    const D d = static_cast<D>(c);
    const std::string m = pcp::mesh_defect_message(d);
    const std::string n = pcp::mesh_defect_name(d);
    EXPECT_FALSE(m.empty()) << "code " << c;
    EXPECT_FALSE(n.empty()) << "code " << c;
    EXPECT_TRUE(messages.insert(m).second) << "code " << c << " repeats the message '" << m << "'";
    EXPECT_TRUE(names.insert(n).second) << "code " << c << " repeats the name '" << n << "'";
  }
  EXPECT_EQ(int(messages.size()), pcp::number_of_mesh_defects);
  // One past the last code has no message: the table cannot be shifted silently.
  EXPECT_STREQ(pcp::mesh_defect_message(static_cast<D>(pcp::number_of_mesh_defects + 1)), "");
  EXPECT_STREQ(pcp::mesh_defect_name(static_cast<D>(0)), "");
}

TEST(InputDefects, OnlyDuplicatePointsAndSelfIntersectionsAreWarnings)
{
  for(int c = 1; c <= pcp::number_of_mesh_defects; ++c) {
    const D d = static_cast<D>(c);
    EXPECT_EQ(pcp::is_fatal(d), d != D::duplicate_points && d != D::self_intersections) << pcp::mesh_defect_name(d);
  }
}

TEST(InputDefects, PrecedencePicksTheSmallestFatalCode)
{
  pcp::Mesh_check_report r;
  r.file = "x.off";
  r.mesh_built = true;
  EXPECT_FALSE(r.primary_defect().has_value());
  EXPECT_EQ(r.exit_status(), 0);
  r.defects = {{D::self_intersections, 3, "faces 1 and 2"}};
  EXPECT_EQ(*r.primary_defect(), D::self_intersections);
  EXPECT_TRUE(r.is_usable_closed_manifold());
  EXPECT_EQ(r.exit_status(), 0);
  r.defects = {{D::non_manifold_edges, 2, "e"}, {D::duplicate_faces, 1, "f"}, {D::border_cycles, 1, "b"},
               {D::self_intersections, 3, "s"}};
  EXPECT_EQ(*r.primary_defect(), D::duplicate_faces);
  EXPECT_FALSE(r.is_usable_closed_manifold());
  EXPECT_EQ(r.exit_status(), 2);
  const std::string m = r.primary_message();
  EXPECT_NE(m.find("x.off"), std::string::npos) << m;
  EXPECT_NE(m.find(pcp::mesh_defect_message(D::duplicate_faces)), std::string::npos) << m;
}

TEST(InputDefects, ErrorIsBadInput)
{
  const pcp::Mesh_input_error e(D::border_cycles, "a.off", "a.off: open");
  EXPECT_EQ(e.kind(), pcp::Failure_kind::bad_input);
  EXPECT_EQ(e.exit_status(), 2);
  EXPECT_EQ(e.code(), D::border_cycles);
  EXPECT_EQ(e.file(), "a.off");
  const pcp::Error& base = e;
  EXPECT_STREQ(base.what(), "a.off: open");
}

// ------------------------------------------------------------------ valid small files

namespace {
const std::vector<std::array<double, 3>> tetra_points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const std::vector<std::vector<std::size_t>> tetra_faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
} // namespace

TEST(InputReaders, EveryFormatReadsTheTetrahedronInFileOrder)
{
  const std::vector<std::pair<std::string, std::string>> files = {
    {"tetra.off", "OFF"},
    {"tetra_noff_comments.off", "NOFF"},
    {"tetra_crlf.off", "OFF"},
    {"tetra_4off.off", "4OFF"},
    {"tetra_negative.obj", "OBJ"},
    {"tetra_ascii.stl", "STL ascii"},
    {"tetra_binary.stl", "STL binary"}, // its header starts with "solid"
    {"tetra_ascii.ply", "PLY ascii"},
    {"tetra_binary_le.ply", "PLY binary_little_endian"},
    {"tetra_binary_be.ply", "PLY binary_big_endian"}};
  for(const auto& [name, format] : files) {
    SCOPED_TRACE(name);
    pcp::Polygon_soup soup;
    const pcp::Soup_reading rd = pcp::read_polygon_soup_file(test_data("input/" + name), soup);
    ASSERT_TRUE(rd.ok) << rd.error.example;
    EXPECT_EQ(rd.format, format);
    const bool stl = format.rfind("STL", 0) == 0;
    if(stl) {
      // STL has no shared vertices: they are welded in the order of their first occurrence.
      EXPECT_EQ(rd.welded_points, 8u);
      EXPECT_EQ(soup.points, (std::vector<std::array<double, 3>>{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}}));
    } else {
      EXPECT_EQ(soup.points, tetra_points);
      EXPECT_EQ(soup.polygons, tetra_faces);
    }
    ASSERT_EQ(soup.polygons.size(), 4u);
    for(std::size_t f = 0; f < 4; ++f)
      for(std::size_t k = 0; k < 3; ++k) EXPECT_EQ(soup.points[soup.polygons[f][k]], tetra_points[tetra_faces[f][k]]);

    Input_mesh m;
    const pcp::Mesh_check_report rep = pcp::read_and_check_mesh(test_data("input/" + name), m);
    EXPECT_TRUE(rep.defects.empty()) << rep.text();
    EXPECT_TRUE(rep.is_usable_closed_manifold());
    ASSERT_TRUE(rep.genus.has_value());
    EXPECT_EQ(*rep.genus, 0);
    ASSERT_EQ(num_vertices(m), 4u);
    ASSERT_EQ(num_faces(m), 4u);
    for(std::size_t i = 0; i < 4; ++i) {
      const auto& p = m.point(Input_mesh::Vertex_index(static_cast<Input_mesh::size_type>(i)));
      EXPECT_EQ(p.x(), soup.points[i][0]);
      EXPECT_EQ(p.y(), soup.points[i][1]);
      EXPECT_EQ(p.z(), soup.points[i][2]);
    }
  }
}

TEST(InputReaders, IgnoredContentIsNoted)
{
  pcp::Polygon_soup soup;
  pcp::Soup_reading rd = pcp::read_polygon_soup_file(test_data("input/tetra_negative.obj"), soup);
  ASSERT_EQ(rd.notes.size(), 1u);
  EXPECT_NE(rd.notes[0].find("(l) ignored"), std::string::npos);
  rd = pcp::read_polygon_soup_file(test_data("input/tetra_binary_be.ply"), soup);
  ASSERT_EQ(rd.notes.size(), 1u);
  EXPECT_NE(rd.notes[0].find("'edge'"), std::string::npos);
}

TEST(InputReaders, ObjCornersAndNumbers)
{
  pcp::Polygon_soup soup;
  // A continuation line, vertex colours, a face before the last vertex.
  const std::string obj = "v +1e0 -0 2.5E-1\nv 1 1 1 0.5 0.5 0.5\nv 0 1 \\\n 0\nf 1/2/3 2//3 -1\nv 0 0 1\nf 4 1 2 3\n";
  const pcp::Soup_reading rd = pcp::read_polygon_soup_from_bytes(obj, "OBJ", soup);
  ASSERT_TRUE(rd.ok) << rd.error.example;
  ASSERT_EQ(soup.points.size(), 4u);
  EXPECT_EQ(soup.points[0][0], 1.0);
  EXPECT_EQ(soup.points[0][2], 0.25);
  EXPECT_TRUE(std::signbit(soup.points[0][1]));
  ASSERT_EQ(soup.polygons.size(), 2u);
  // -1 in the first face refers to the last vertex defined before it (the third).
  EXPECT_EQ(soup.polygons[0], (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(soup.polygons[1], (std::vector<std::size_t>{3, 0, 1, 2}));
}

// ------------------------------------------------------------------ broken and defective small files

struct Small_case
{
  const char* file;
  Defects expected;
};

TEST(InputReaders, BrokenFilesGiveExactlyTheExpectedDefects)
{
  const std::vector<Small_case> cases = {
    {"broken/empty.off", {D::empty_file}},
    {"broken/empty.obj", {D::empty_file}},
    {"broken/empty.ply", {D::empty_file}},
    {"broken/empty.stl", {D::empty_file}},
    {"broken/header_only.off", {D::truncated_file}},
    {"broken/header_only.ply", {D::truncated_file}},
    {"broken/header_no_end.ply", {D::truncated_file}},
    {"broken/comments_only.off", {D::truncated_file}},
    {"broken/truncated.off", {D::truncated_file}},
    {"broken/truncated_vertices.off", {D::truncated_file}},
    {"broken/huge_counts.off", {D::truncated_file}},
    {"broken/truncated_binary.ply", {D::truncated_file}},
    {"broken/truncated_binary.stl", {D::truncated_file}},
    {"broken/truncated_ascii.stl", {D::truncated_file}},
    {"broken/ply_huge_list.ply", {D::truncated_file}},
    {"broken/garbage.off", {D::malformed_file}},
    {"broken/garbage.obj", {D::malformed_file}},
    {"broken/garbage.ply", {D::truncated_file}},
    {"broken/garbage.stl", {D::truncated_file}},
    {"broken/malformed_coordinate.off", {D::malformed_file}},
    {"broken/malformed_face.off", {D::malformed_file}},
    {"broken/binary.off", {D::unknown_format}},
    {"broken/ndim.off", {D::unknown_format}},
    {"broken/ply_bad_format.ply", {D::unknown_format}},
    {"broken/unknown_extension.xyz", {D::unknown_format}},
    {"broken/does_not_exist.off", {D::cannot_open_file}},
    {"broken/no_faces.off", {D::empty_mesh, D::isolated_vertices}},
    {"broken/nan_coordinates.off", {D::invalid_coordinates}},
    {"broken/inf_coordinates.obj", {D::invalid_coordinates}},
    {"broken/stl_nan.stl", {D::invalid_coordinates, D::inconsistent_orientation, D::border_cycles}},
    {"broken/index_out_of_range.off", {D::index_out_of_range, D::border_cycles}},
    {"broken/negative_index.off", {D::index_out_of_range, D::border_cycles}},
    {"broken/index_zero.obj", {D::index_out_of_range, D::border_cycles}},
    {"broken/negative_index_before_start.obj", {D::index_out_of_range}},
    {"broken/face_repeats_vertex.off", {D::face_repeats_vertex, D::border_cycles}},
    {"broken/polygon_too_small.obj", {D::polygon_too_small, D::border_cycles}},
    {"broken/one_triangle.off", {D::border_cycles}},
    {"broken/degenerate_triangle.off", {D::border_cycles, D::degenerate_faces}},
    {"broken/non_manifold_edge.off", {D::non_manifold_edges, D::border_cycles}},
    {"broken/crossing_triangles.off", {D::border_cycles, D::several_components, D::self_intersections}},
    {"input/cube_quads.obj", {D::not_triangles}},
    {"input/l_prism_polygons.obj", {D::not_triangles}},
    {"input/tetra_inward.off", {}},
    {"input/tetra_flipped_face.off", {D::inconsistent_orientation}},
    {"input/tetra_isolated_vertex.off", {D::isolated_vertices}},
    {"input/tetra_duplicate_face.off", {D::duplicate_faces, D::non_manifold_edges}},
    {"input/tetra_split_apex.off", {D::border_cycles, D::duplicate_points, D::self_intersections}},
    {"input/two_tetras.off", {D::several_components, D::isolated_vertices}}};
  for(const Small_case& c : cases) {
    SCOPED_TRACE(c.file);
    Input_mesh m;
    const pcp::Mesh_check_report rep = pcp::read_and_check_mesh(test_data(c.file), m);
    EXPECT_EQ(rep.codes(), c.expected) << "got " << defect_names(rep.codes()) << "\n" << rep.text();
    for(const pcp::Mesh_defect_entry& e : rep.defects) {
      EXPECT_FALSE(e.example.empty()) << pcp::mesh_defect_name(e.code);
      EXPECT_NE(rep.message(e).find(c.file), std::string::npos) << "the message names the file";
    }
    bool expect_usable = true;
    for(D d : c.expected) expect_usable = expect_usable && !pcp::is_fatal(d);
    EXPECT_EQ(rep.is_usable_closed_manifold(), expect_usable);
    EXPECT_EQ(rep.exit_status(), rep.is_usable_closed_manifold() ? 0 : 2);
    if(!rep.mesh_built) { EXPECT_EQ(num_faces(m), 0u); }
    EXPECT_FALSE(rep.text().empty());
    EXPECT_FALSE(rep.json().empty());
  }
}

TEST(InputReaders, CountsAndExamplesOfTheSmallFiles)
{
  Input_mesh m;
  pcp::Mesh_check_report rep = pcp::read_and_check_mesh(test_data("broken/index_out_of_range.off"), m);
  ASSERT_TRUE(rep.has(D::index_out_of_range));
  EXPECT_EQ(rep.find(D::index_out_of_range)->count, 1u);
  EXPECT_NE(rep.find(D::index_out_of_range)->example.find("face 2"), std::string::npos);
  rep = pcp::read_and_check_mesh(test_data("input/tetra_flipped_face.off"), m);
  EXPECT_EQ(rep.find(D::inconsistent_orientation)->count, 3u);
  EXPECT_TRUE(rep.genus.has_value()); // orientable, only the file's orientation is inconsistent
  rep = pcp::read_and_check_mesh(test_data("input/two_tetras.off"), m);
  EXPECT_EQ(rep.find(D::several_components)->count, 3u);
  EXPECT_EQ(*rep.genus, 0);
  rep = pcp::read_and_check_mesh(test_data("broken/non_manifold_edge.off"), m);
  EXPECT_EQ(rep.find(D::non_manifold_edges)->count, 1u);
  EXPECT_NE(rep.find(D::non_manifold_edges)->example.find("edge (0, 1) with 3 faces"), std::string::npos);
  EXPECT_FALSE(rep.genus.has_value());
  rep = pcp::read_and_check_mesh(test_data("broken/truncated_binary.stl"), m);
  EXPECT_NE(rep.find(D::truncated_file)->example.find("12 triangles"), std::string::npos);
}

// ------------------------------------------------------------------ fuzzing

namespace {
// Every report must be well-formed: codes valid, at most one entry per code, ordered by precedence.
void expect_sane(const pcp::Mesh_check_report& rep, const Input_mesh& m, const std::string& what)
{
  std::set<int> seen;
  int last = 0;
  for(const pcp::Mesh_defect_entry& e : rep.defects) {
    const int c = static_cast<int>(e.code);
    EXPECT_TRUE(c >= 1 && c <= pcp::number_of_mesh_defects) << what;
    EXPECT_TRUE(seen.insert(c).second) << what << ": code " << c << " twice";
    EXPECT_LT(last, c) << what;
    last = c;
  }
  if(rep.defects.empty()) { EXPECT_TRUE(rep.mesh_built) << what; }
  if(rep.is_usable_closed_manifold()) {
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m)) << what;
    EXPECT_TRUE(CGAL::is_triangle_mesh(m)) << what;
    EXPECT_TRUE(CGAL::is_closed(m)) << what;
    EXPECT_EQ(num_faces(m), rep.faces) << what;
  }
  if(!rep.mesh_built) { EXPECT_EQ(num_vertices(m), 0u) << what; }
}
} // namespace

TEST(InputFuzz, EveryTruncationOfTheSmallFilesIsHandled)
{
  const std::vector<std::string> files = {"tetra.off", "tetra_noff_comments.off", "tetra_4off.off", "tetra_negative.obj",
                                          "tetra_ascii.stl", "tetra_binary.stl", "tetra_ascii.ply",
                                          "tetra_binary_le.ply", "tetra_binary_be.ply", "cube_quads.obj"};
  std::size_t runs = 0;
  for(const std::string& f : files) {
    const std::string bytes = file_bytes(test_data("input/" + f));
    const std::string ext = f.substr(f.rfind('.') + 1);
    ASSERT_FALSE(bytes.empty()) << f;
    for(std::size_t n = 0; n <= bytes.size(); ++n) {
      Input_mesh m;
      pcp::Mesh_input_options opt;
      opt.weld_duplicate_vertices = opt.drop_isolated_vertices = opt.orient = opt.triangulate = (n % 2 == 1);
      const pcp::Mesh_check_report rep =
        pcp::read_and_check_mesh_from_bytes(bytes.substr(0, n), ext, m, opt, f + "[:" + std::to_string(n) + "]");
      expect_sane(rep, m, f + " cut at " + std::to_string(n));
      if(n == 0) { EXPECT_TRUE(rep.has(D::empty_file)); }
      ++runs;
    }
  }
  EXPECT_GT(runs, 1000u);
}

TEST(InputFuzz, RandomByteMutationsAreHandled)
{
  const std::vector<std::string> files = {"tetra.off", "tetra_negative.obj", "tetra_ascii.stl", "tetra_binary.stl",
                                          "tetra_ascii.ply", "tetra_binary_le.ply", "tetra_binary_be.ply",
                                          "l_prism_polygons.obj"};
  std::uint64_t state = 0x9e3779b97f4a7c15ull;
  auto next = [&]() {
    state ^= state << 13; state ^= state >> 7; state ^= state << 17;
    return state;
  };
  const char replacements[] = {'0', '9', '-', '.', 'e', 'n', ' ', '\n', '/', '#', '\0', '\xff', '7', 'f'};
  for(const std::string& f : files) {
    const std::string bytes = file_bytes(test_data("input/" + f));
    const std::string ext = f.substr(f.rfind('.') + 1);
    for(int trial = 0; trial < 300; ++trial) {
      std::string b = bytes;
      const int edits = 1 + int(next() % 4);
      for(int k = 0; k < edits; ++k) {
        const std::size_t pos = next() % b.size();
        if(next() % 2) b[pos] = replacements[next() % sizeof(replacements)];
        else b[pos] = static_cast<char>(next() & 0xff);
      }
      Input_mesh m;
      pcp::Mesh_input_options opt;
      opt.weld_duplicate_vertices = opt.drop_duplicate_faces = opt.keep_largest_component = opt.orient =
        opt.triangulate = (trial % 2 == 0);
      const pcp::Mesh_check_report rep = pcp::read_and_check_mesh_from_bytes(b, ext, m, opt, f);
      expect_sane(rep, m, f + " mutation " + std::to_string(trial));
    }
  }
}
