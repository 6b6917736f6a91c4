// Tests of Compatible_remeshing.h: the semi-regular pair sampled on the source polycube (issue 6
// item 5): identity pairs, vertex and triangle counts against the polycube, orientation, closedness,
// Hausdorff distance to the originals, the generated animal pair, and the error codes.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Alignment.h>
#include <CGAL/Polycube_cross_param/Compatible_remeshing.h>
#include <CGAL/Polycube_cross_param/Cross_map.h>

#include <CGAL/Polygon_mesh_processing/orientation.h>

#include "cross_tools/cross_test_util.h"
#include "test_support.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace pcp = CGAL::Polycube_cross_param;
using pcp_cross_test::bbox_diagonal;
using pcp_cross_test::Mesh;
using pcp_cross_test::read_mesh;

namespace {

struct Pair_case
{
  Mesh source, target;
  pcp::Cross_map_result cross;
  double cross_seconds = 0;
};

// The cross maps are the expensive part: one per pair for the whole binary.
const Pair_case& pair_case(const std::string& source, const std::string& target)
{
  static std::map<std::string, std::unique_ptr<Pair_case>> cache;
  const std::string key = source + "|" + target;
  auto it = cache.find(key);
  if(it != cache.end())
    return *it->second;
  auto c = std::make_unique<Pair_case>();
  c->source = read_mesh(pcp_test::generated_mesh(source));
  c->target = read_mesh(pcp_test::generated_mesh(target));
  const auto t0 = std::chrono::steady_clock::now();
  pcp::Affine_matrix m{{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}};
  if(source != target)
    m = pcp::align_meshes(c->source, c->target, {}, pcp::Alignment_options()).matrix;
  c->cross = pcp::compute_cross_map(c->source, c->target, m);
  c->cross_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return *cache.emplace(key, std::move(c)).first->second;
}

// The counts of the polycube surface that the remesh must have: every squarelet cut into
// n_u x n_v quads (n_a = r.cell_parts[a][cell]), its vertices shared along squarelet edges: V
// corners, n_e - 1 per edge, (n_u - 1)(n_v - 1) inside every squarelet; 2 n_u n_v triangles per
// squarelet. With uniform sampling (`uniform` true) every n is `n`.
void expect_counts(const pcp::Compatible_meshes& r, const pcp::Polycube_map& fs, std::size_t n, bool uniform = true)
{
  const pcp::Polycube_surface<> surface(*fs.polycube());
  const std::size_t V = num_vertices(surface.mesh()), E = num_edges(surface.mesh()), F = num_faces(surface.mesh());
  EXPECT_EQ(r.squarelets, F);
  for(int a = 0; a < 3; ++a) {
    ASSERT_EQ(r.cell_parts[std::size_t(a)].size(), std::size_t(fs.polycube()->number_of_cells(a)));
    for(std::size_t k : r.cell_parts[std::size_t(a)]) {
      EXPECT_GE(k, 1u);
      if(uniform) {
        EXPECT_EQ(k, n);
      }
    }
  }
  std::size_t vertices = V, triangles = 0;
  for(auto f : faces(surface.mesh())) {
    const int a = surface.normal_axis_map()[f], u = (a + 1) % 3, v = (a + 2) % 3;
    const pcp::Cell lo = surface.lower_grid_vertex(f);
    const std::size_t nu = r.cell_parts[std::size_t(u)][std::size_t(lo[std::size_t(u)])];
    const std::size_t nv = r.cell_parts[std::size_t(v)][std::size_t(lo[std::size_t(v)])];
    triangles += 2 * nu * nv;
    vertices += (nu - 1) * (nv - 1);
    // Each squarelet edge seen from both of its squarelets: half of its inner samples per side.
    vertices += (nu - 1) + (nv - 1); // two edges of each direction, each counted twice: (2 (nu-1) + 2 (nv-1)) / 2
  }
  if(uniform) {
    EXPECT_EQ(vertices, V + (n - 1) * E + (n - 1) * (n - 1) * F);
    EXPECT_EQ(triangles, 2 * n * n * F);
  }
  EXPECT_EQ(r.source_points.size(), vertices);
  EXPECT_EQ(r.triangles.size(), triangles);
  EXPECT_EQ(r.target_points.size(), r.source_points.size());
  EXPECT_EQ(r.source_locations.size(), r.source_points.size());
  EXPECT_EQ(r.target_locations.size(), r.source_points.size());
  EXPECT_EQ(r.polycube_points.size(), r.source_points.size());
  EXPECT_EQ(r.triangle_squarelet.size(), r.triangles.size());
  // One closed, outward-oriented mesh with the polycube's Euler characteristic.
  const Mesh m = pcp::compatible_mesh<Mesh>(r, false);
  EXPECT_EQ(num_vertices(m), r.source_points.size());
  EXPECT_EQ(num_faces(m), r.triangles.size());
  EXPECT_TRUE(CGAL::is_closed(m));
  const long chi = long(num_vertices(m)) - long(num_edges(m)) + long(num_faces(m));
  EXPECT_EQ(chi, long(V) - long(E) + long(F));
}

// Every location is a valid face with barycentric coordinates in [0, 1] summing to 1, and its
// point is that combination of the face's corners.
void expect_locations(const std::vector<pcp::Surface_location>& locations, const std::vector<pcp_cross_test::Point>& points,
                      const Mesh& m)
{
  const double tol = 1e-9 * bbox_diagonal(m);
  ASSERT_EQ(locations.size(), points.size());
  std::size_t bad = 0;
  for(std::size_t i = 0; i < locations.size(); ++i) {
    const pcp::Surface_location& s = locations[i];
    ASSERT_LT(s.face, num_faces(m));
    const double sum = s.barycentric[0] + s.barycentric[1] + s.barycentric[2];
    if(std::abs(sum - 1) > 1e-9 || *std::min_element(s.barycentric.begin(), s.barycentric.end()) < 0)
      ++bad;
    const Mesh::Face_index f(static_cast<Mesh::size_type>(s.face));
    const auto h = m.halfedge(f);
    const pcp_cross_test::Point p[3] = {m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h)))};
    pcp_cross_test::K::Vector_3 q(0, 0, 0);
    for(int k = 0; k < 3; ++k)
      q = q + s.barycentric[std::size_t(k)] * (p[k] - CGAL::ORIGIN);
    if(std::sqrt(CGAL::squared_distance(CGAL::ORIGIN + q, points[i])) > tol)
      ++bad;
  }
  EXPECT_EQ(bad, 0u);
}

// Writes both sides and the flipped source triangles (one 0/1 per face, for render_mesh.py --colors)
// under build/test_output/remeshing, for a look at where flips remain.
void write_pair(const pcp::Compatible_meshes& r, const std::string& stem)
{
  const std::filesystem::path dir = std::filesystem::path(PCP_BINARY_DIR) / "test_output" / "remeshing";
  std::filesystem::create_directories(dir);
  for(bool target_side : {false, true}) {
    std::ofstream out(dir / (stem + (target_side ? "_target.off" : "_source.off")));
    const auto& P = target_side ? r.target_points : r.source_points;
    out << "OFF\n" << P.size() << ' ' << r.triangles.size() << " 0\n";
    out.precision(17);
    for(const auto& p : P)
      out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    for(const auto& t : r.triangles)
      out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    std::vector<int> flipped(r.triangles.size(), 0);
    for(std::size_t f : target_side ? r.target_flipped_triangles : r.source_flipped_triangles)
      flipped[f] = 1;
    std::ofstream colors(dir / (stem + (target_side ? "_target_flipped.txt" : "_source_flipped.txt")));
    for(int x : flipped)
      colors << x << '\n';
  }
}

void expect_identity(const std::string& name, double max_hausdorff_percent)
{
  const Pair_case& c = pair_case(name, name);
  ASSERT_TRUE(c.cross.failure.empty()) << name << ": " << c.cross.failure;
  ASSERT_TRUE(c.cross.bijective) << name;
  const double diag = bbox_diagonal(c.source);
  for(std::size_t n : {1u, 2u, 3u, 4u, 8u}) {
    pcp::Compatible_remeshing_options o;
    o.samples = n;
    const pcp::Compatible_meshes r = pcp::compatible_remeshing(c.source, c.target, c.cross, o);
    expect_counts(r, *c.cross.source_map, n, false);
    expect_locations(r.source_locations, r.source_points, c.source);
    expect_locations(r.target_locations, r.target_points, c.target);
    double worst = 0;
    for(std::size_t i = 0; i < r.source_points.size(); ++i)
      worst = std::max(worst, std::sqrt(CGAL::squared_distance(r.source_points[i], r.target_points[i])));
    EXPECT_LE(worst, 1e-6 * diag) << name << " samples " << n;
    EXPECT_LE(r.max_projection, 1e-9) << name;
    EXPECT_EQ(r.polycube_flipped, 0u) << name;
    // Flips (the straight triangle through three surface points opposing the normal) come from
    // the anisotropy of the polycube map; the repair lowers them but does not always reach 0 (see
    // NoFlippedTriangleOnAnimal): at most 1 % of the triangles, never more than before.
    EXPECT_LE(r.source_flipped, r.source_flipped_before_repair) << name;
    EXPECT_LE(100.0 * double(r.source_flipped), 1.0 * double(r.triangles.size())) << name << " samples " << n;
    // The identity: the same triangles flip on both sides (up to near-degenerate ones, whose
    // orientation the 1e-6 differences can decide either way).
    EXPECT_LE(100.0 * double(r.target_flipped), 1.0 * double(r.triangles.size())) << name << " samples " << n;
    EXPECT_LE(r.target_flipped, r.source_flipped + r.source_flipped / 4 + 1) << name << " samples " << n;
    if(n == 4)
      write_pair(r, name.substr(0, name.find('.')) + "_identity_s4");
    std::printf("[ remesh   ] %s identity samples %zu: flipped before repair %zu / %zu, %zu vertices moved, %.3f s\n",
                name.c_str(), n, r.source_flipped_before_repair, r.triangles.size(), r.repaired_vertices, r.seconds);
    if(n == 4) {
      const pcp::Remeshing_hausdorff h = pcp::remeshing_hausdorff(c.source, c.target, r);
      EXPECT_LT(h.source.percent, max_hausdorff_percent) << name;
      EXPECT_LT(h.target.percent, max_hausdorff_percent) << name;
      // Same surfaces up to 1e-6 (the flip repair moves a sample on both sides at once), sampled
      // alike (remeshing_hausdorff reseeds CGAL's default generator, from which CGAL 5.5 draws the
      // points inside the faces: that, not the cross map, was the run-to-run spread).
      EXPECT_NEAR(h.source.percent, h.target.percent, 0.05 * h.source.percent) << name;
      const pcp::Remeshing_hausdorff again = pcp::remeshing_hausdorff(c.source, c.target, r);
      EXPECT_EQ(again.source.percent, h.source.percent) << name << ": the distance is reproducible";
      EXPECT_EQ(again.target.percent, h.target.percent) << name;
      std::printf("[ remesh   ] %s identity samples 4: %zu vertices, %zu triangles, Hausdorff %.3f %% "
                  "(remesh->mesh %.3f %%, mesh->remesh %.3f %%)\n",
                  name.c_str(), r.source_points.size(), r.triangles.size(), h.source.percent,
                  100 * h.source.mesh_to_reference / h.source.diagonal, 100 * h.source.reference_to_mesh / h.source.diagonal);
    }
  }
}

} // namespace

TEST(CompatibleRemeshing, ErrorCodesHaveMessagesAndKinds)
{
  using C = pcp::Compatible_remeshing_error_code;
  for(C c : {C::invalid_options, C::no_cross_map, C::no_voxel_polycube, C::mesh_mismatch})
    EXPECT_STRNE(pcp::message(c), "unknown compatible remeshing error");
  EXPECT_EQ(pcp::Compatible_remeshing_error(C::invalid_options, "").exit_status(), 2);
  EXPECT_EQ(pcp::Compatible_remeshing_error(C::mesh_mismatch, "").exit_status(), 2);
  EXPECT_EQ(pcp::Compatible_remeshing_error(C::no_cross_map, "").exit_status(), 3);
  EXPECT_EQ(pcp::Compatible_remeshing_error(C::no_voxel_polycube, "").exit_status(), 3);
}

TEST(CompatibleRemeshing, RejectsZeroSamplesAndMissingCrossMap)
{
  const Mesh m = read_mesh(pcp_test::generated_mesh("blob.off"));
  pcp::Cross_map_result none;
  pcp::Compatible_remeshing_options o;
  o.samples = 0;
  try {
    pcp::compatible_remeshing(m, m, none, o);
    ADD_FAILURE() << "samples = 0 accepted";
  } catch(const pcp::Compatible_remeshing_error& e) {
    EXPECT_EQ(e.code(), pcp::Compatible_remeshing_error_code::invalid_options);
  }
  try {
    pcp::compatible_remeshing(m, m, none);
    ADD_FAILURE() << "empty cross map accepted";
  } catch(const pcp::Compatible_remeshing_error& e) {
    EXPECT_EQ(e.code(), pcp::Compatible_remeshing_error_code::no_cross_map);
  }
  none.failure = "source map: something";
  try {
    pcp::compatible_remeshing(m, m, none);
    ADD_FAILURE() << "failed cross map accepted";
  } catch(const pcp::Compatible_remeshing_error& e) {
    EXPECT_EQ(e.code(), pcp::Compatible_remeshing_error_code::no_cross_map);
    EXPECT_NE(std::string(e.what()).find("something"), std::string::npos);
  }
}

TEST(CompatibleRemeshing, OrientationPredicateSign)
{
  namespace icr = pcp::internal::compatible_remeshing;
  const icr::Point_3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_FALSE(icr::flipped(a, b, c, {{0, 0, 1}}));
  EXPECT_TRUE(icr::flipped(a, c, b, {{0, 0, 1}}));
  EXPECT_TRUE(icr::flipped(a, b, c, {{0, 0, -1}}));
  EXPECT_TRUE(icr::flipped(a, b, c, {{0, 0, 0}}));
  EXPECT_TRUE(icr::flipped(a, b, icr::Point_3(2, 0, 0), {{0, 0, 1}})); // degenerate
}

// Hausdorff bounds for samples = 4, measured 2.6 % (blob: 6 squarelets, so 98 vertices on a round
// shape: the chord error of a coarse grid) and 1.2 % (animal: 182 squarelets); the bounds leave
// ~50 % margin for changes of the polycube map, and fail when a part of the surface is lost.
TEST(CompatibleRemeshing, IdentityOnBlob) { expect_identity("blob.off", 4.0); }

// The animal: with the default sampling by length, 1.5-1.9 % at samples 4 (thin legs get 1 part per
// wall side, so fewer samples around them than the uniform grid's 1.0-1.2 %).
TEST(CompatibleRemeshing, IdentityOnAnimal) { expect_identity("animal_a.off", 2.5); }

// The generated animal mapped to itself, default options (sampling by length, edge flips and
// vertex moves): no flipped triangle on either side (uniform sampling leaves 1-4 at 3 and 4, 18-19
// at 8; before the edge flips and the sampling by length, 7, 13 and 42 were left of 21, 35 and
// 81; measured 2026-12-13 under load, RepairAndSamplingOnAnimal).
namespace {
void expect_no_flipped_triangle_on_animal(std::size_t n)
{
  const Pair_case& c = pair_case("animal_a.off", "animal_a.off");
  ASSERT_TRUE(c.cross.failure.empty()) << c.cross.failure;
  pcp::Compatible_remeshing_options o;
  o.samples = n;
  const pcp::Compatible_meshes r = pcp::compatible_remeshing(c.source, c.target, c.cross, o);
  EXPECT_EQ(r.polycube_flipped, 0u) << "samples " << n;
  EXPECT_EQ(r.source_flipped, 0u) << "samples " << n;
  EXPECT_EQ(r.target_flipped, 0u) << "samples " << n;
}
} // namespace

TEST(CompatibleRemeshing, NoFlippedTriangleOnAnimal)
{
  for(std::size_t n : {3u, 4u})
    expect_no_flipped_triangle_on_animal(n);
}

// At samples 8 the identity animal had 0 flipped triangles on both sides, then 2 on each side
// (51 before the repair, 14680 triangles) after the plane coordinates became unknowns of the
// polycube map (4c61e1e; with Polycube_map_options::optimize_plane_coordinates false the same
// code gives 30 -> 0 on 12936 triangles): another valid polycube, not a defect of the map. The two
// left were neighbours across one edge in the fold between the head and an ear (remesh triangles
// 9135 and 9732 around (0.08, 1.27, -0.69)), which neither the candidate steps nor the region moves
// undo; the untangling (Compatible_remeshing_options::untangling_sweeps, a descent of Garanzha et
// al.'s energy on P_S) removes them: 51 -> 0 on both sides (pair_cross_map_table --identity
// --remesh 8, 2026-12-14).
TEST(CompatibleRemeshing, NoFlippedTriangleOnAnimalAtSamples8) { expect_no_flipped_triangle_on_animal(8); }

// What removes the last flips at samples 8: without the untangling some are left, with it none,
// and it moved vertices.
TEST(CompatibleRemeshing, UntanglingRemovesTheFlipsTheRepairLeaves)
{
  const Pair_case& c = pair_case("animal_a.off", "animal_a.off");
  ASSERT_TRUE(c.cross.failure.empty()) << c.cross.failure;
  pcp::Compatible_remeshing_options o;
  o.samples = 8;
  const pcp::Compatible_meshes with = pcp::compatible_remeshing(c.source, c.target, c.cross, o);
  o.untangling_sweeps = 0;
  const pcp::Compatible_meshes without = pcp::compatible_remeshing(c.source, c.target, c.cross, o);
  std::printf("[ remesh   ] samples 8: flipped without the untangling %zu / %zu, with it %zu / %zu (%zu moves)\n",
              without.source_flipped, without.target_flipped, with.source_flipped, with.target_flipped,
              with.untangle_moves);
  EXPECT_EQ(without.untangle_moves, 0u);
  EXPECT_GT(without.source_flipped + without.target_flipped, 0u);
  EXPECT_GT(with.untangle_moves, 0u);
  EXPECT_EQ(with.source_flipped + with.target_flipped, 0u);
  EXPECT_EQ(with.polycube_flipped, 0u);
}

// The flip repair and the sampling on the identity animal: flipped triangles before and after
// the repair with every combination (uniform or by-length sampling, edge flips on or off), for
// samples 3, 4 and 8, printed with the Hausdorff distance; what holds whatever the numbers.
TEST(CompatibleRemeshing, RepairAndSamplingOnAnimal)
{
  const Pair_case& c = pair_case("animal_a.off", "animal_a.off");
  ASSERT_TRUE(c.cross.failure.empty()) << c.cross.failure;
  for(pcp::Remesh_sampling sampling : {pcp::Remesh_sampling::uniform, pcp::Remesh_sampling::by_length})
    for(bool flips : {false, true})
      for(std::size_t n : {3u, 4u, 8u}) {
        pcp::Compatible_remeshing_options o;
        o.samples = n;
        o.sampling = sampling;
        o.edge_flips = flips;
        const pcp::Compatible_meshes r = pcp::compatible_remeshing(c.source, c.target, c.cross, o);
        expect_counts(r, *c.cross.source_map, n, sampling == pcp::Remesh_sampling::uniform);
        EXPECT_EQ(r.polycube_flipped, 0u);
        EXPECT_LE(r.source_flipped, r.source_flipped_before_repair);
        if(!flips) {
          EXPECT_EQ(r.flipped_edges, 0u);
        }
        const pcp::Remeshing_hausdorff h = pcp::remeshing_hausdorff(c.source, c.target, r);
        std::printf("[ remesh   ] animal identity %s, edge flips %s, samples %zu: %zu triangles; flipped source "
                    "%zu -> %zu, target %zu -> %zu (%zu vertices moved, %zu edges flipped); Hausdorff %.3f %% / "
                    "%.3f %%; %.2f s\n",
                    sampling == pcp::Remesh_sampling::uniform ? "uniform" : "by length", flips ? "on" : "off", n,
                    r.triangles.size(), r.source_flipped_before_repair, r.source_flipped,
                    r.target_flipped_before_repair, r.target_flipped, r.repaired_vertices, r.flipped_edges,
                    h.source.percent, h.target.percent, r.seconds);
      }
}

TEST(CompatibleRemeshing, RejectsAnotherMesh)
{
  const Pair_case& c = pair_case("blob.off", "blob.off");
  ASSERT_TRUE(c.cross.failure.empty()) << c.cross.failure;
  const Mesh other = read_mesh(pcp_test::generated_mesh("animal_a.off"));
  try {
    pcp::compatible_remeshing(other, c.target, c.cross);
    ADD_FAILURE() << "another source accepted";
  } catch(const pcp::Compatible_remeshing_error& e) {
    EXPECT_EQ(e.code(), pcp::Compatible_remeshing_error_code::mesh_mismatch);
  }
}

// The generated pair through its cross map (the target map is not certified yet, see
// doc/open_problems.md): what holds whatever the quality of the maps. Numbers are printed.
TEST(CompatibleRemeshing, AnimalPair)
{
  const Pair_case& c = pair_case("animal_a.off", "animal_b.off");
  ASSERT_TRUE(c.cross.failure.empty()) << c.cross.failure;
  std::printf("[ remesh   ] animal pair cross map: %.2f s, source certified %d, target certified %d, charts not "
              "one-to-one %zu, max projection %.2e\n",
              c.cross_seconds, int(c.cross.source_certified), int(c.cross.target_certified),
              c.cross.charts_not_one_to_one, c.cross.max_projection);
  for(std::size_t n : {2u, 4u, 8u}) {
    pcp::Compatible_remeshing_options o;
    o.samples = n;
    const pcp::Compatible_meshes r = pcp::compatible_remeshing(c.source, c.target, c.cross, o);
    expect_counts(r, *c.cross.source_map, n, false);
    expect_locations(r.source_locations, r.source_points, c.source);
    expect_locations(r.target_locations, r.target_points, c.target);
    EXPECT_EQ(r.polycube_flipped, 0u);
    EXPECT_LE(r.source_flipped, r.source_flipped_before_repair);
    EXPECT_LE(r.target_flipped, r.target_flipped_before_repair);
    const pcp::Remeshing_hausdorff h = pcp::remeshing_hausdorff(c.source, c.target, r);
    std::printf("[ remesh   ] animal pair samples %zu: %zu vertices, %zu squarelets, %.3f s; flipped source %zu "
                "(before repair %zu, %zu moved) target %zu (before %zu) of %zu; max projection %.2e; Hausdorff "
                "source %.3f %% target %.3f %%\n",
                n, r.source_points.size(), r.squarelets, r.seconds, r.source_flipped, r.source_flipped_before_repair,
                r.repaired_vertices, r.target_flipped, r.target_flipped_before_repair, r.triangles.size(),
                r.max_projection, h.source.percent, h.target.percent);
    if(n == 4)
      write_pair(r, "animal_pair_s4");
  }
}

// Known failure: the quality the pair should reach. Measured 2026-12-13 16:37 (default options,
// sampling by length): both maps certified, no chart of Phi left not one-to-one, source side 0
// flipped at samples 2, 4 and 8, target side 0, 5 of 4044 and 30 of 12936 after the repair (10, 35
// and 118 before); Hausdorff 1.8 % / 2.4 % at samples 4. 19:10 (the best of all candidate moves
// kept, towards the incident triangles' centroids too): target side 4 of 4044 at samples 4
// (pair_cross_map_table --remesh 4). On the tree of 2026-12-13 22:05 (fifth-session maps and pairing):
// source 17 -> 0, target 24 -> 0 of 4144, Hausdorff 0.64 % / 0.81 %.
TEST(CompatibleRemeshing, AnimalPairQuality)
{
  const Pair_case& c = pair_case("animal_a.off", "animal_b.off");
  ASSERT_TRUE(c.cross.failure.empty()) << c.cross.failure;
  EXPECT_TRUE(c.cross.bijective);
  const pcp::Compatible_meshes r = pcp::compatible_remeshing(c.source, c.target, c.cross);
  EXPECT_EQ(r.source_flipped, 0u);
  EXPECT_EQ(r.target_flipped, 0u);
  EXPECT_LE(r.max_projection, 1e-9);
  const pcp::Remeshing_hausdorff h = pcp::remeshing_hausdorff(c.source, c.target, r);
  EXPECT_LT(h.source.percent, 2.0);
  EXPECT_LT(h.target.percent, 3.0);
}
