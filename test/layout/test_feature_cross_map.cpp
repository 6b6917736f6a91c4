// The feature-constrained cross map (issue 7, Feature_cross_map.h) on the generated animal pair:
// with 6, 12 and 24 feature pairs (directional extremes: feet, head, tail, back, ...) every
// source feature lands on its target feature within 1e-9 of the target's bounding-box diagonal,
// the layouts are valid, and the maps are well-formed locations; the distortion is printed next
// to the map without features.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Feature_cross_map.h>
#include <CGAL/Polycube_cross_param/Polycube_labeling.h>

#include "feature_test_util.h"
#include "layout_test_util.h"
#include "test_support.h"
#include "../cross_tools/cross_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

namespace {

namespace PCP = CGAL::Polycube_cross_param;
using pcp_feature_test::Mesh;

void expect_locations(const std::vector<PCP::Surface_location>& m, std::size_t faces)
{
  for(const PCP::Surface_location& l : m) {
    EXPECT_LT(l.face, faces);
    double sum = 0;
    for(double b : l.barycentric) {
      EXPECT_GE(b, 0.0);
      sum += b;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
}

TEST(FeatureCrossMap, AnimalPairFeaturesLandExactly)
{
  const Mesh a = pcp_cross_test::read_mesh(pcp_test::generated_mesh("animal_a.off"));
  const Mesh b = pcp_cross_test::read_mesh(pcp_test::generated_mesh("animal_b.off"));
  ASSERT_GT(num_faces(a), 0u);
  ASSERT_GT(num_faces(b), 0u);
  const PCP::Alignment al = PCP::align_meshes(a, b, {}, PCP::Alignment_options());
  const PCP::Cross_map_result cm = PCP::compute_cross_map(a, b, al.matrix);
  ASSERT_TRUE(cm.failure.empty()) << cm.failure;
  ASSERT_TRUE(cm.source_certified);
  ASSERT_TRUE(cm.target_certified);
  // No feature: the layout is the identity and the map is the input's composition.
  const PCP::Feature_cross_map_result plain = PCP::compute_feature_cross_map(a, b, cm, {});
  ASSERT_EQ(plain.source_to_target.size(), num_vertices(a));
  expect_locations(plain.source_to_target, num_faces(b));
  std::cout << "[ features] animal pair, input cross map (repaired embedding): E_angle "
            << cm.distortion.e_angle << " E_area " << cm.distortion.e_area
            << "; without features (no repair): E_angle " << plain.distortion.e_angle
            << " E_area " << plain.distortion.e_area << " flipped " << plain.distortion.flipped
            << '\n';
  for(std::size_t n : {6u, 12u, 24u}) {
    const auto features = pcp_feature_test::extreme_features(a, b, al.matrix, cm, n);
    ASSERT_GE(features.size(), n / 2) << "too few distinct extremes";
    const PCP::Feature_cross_map_result r = PCP::compute_feature_cross_map(a, b, cm, features);
    ASSERT_TRUE(r.layout);
    EXPECT_TRUE(r.layout->is_valid()) << r.layout->validity().problem;
    expect_locations(r.source_to_target, num_faces(b));
    expect_locations(r.target_to_source, num_faces(a));
    EXPECT_LE(r.feature_max_error, 1e-9) << n << " pairs";
    // feature_layout_warp() is L: it takes every feature's side-0 point to its side-1 point.
    {
      using P3 = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
      const auto warp = PCP::feature_layout_warp(r);
      ASSERT_TRUE(bool(warp));
      std::vector<P3> on_polycube;
      for(const PCP::Layout_vertex& v : r.layout->vertices())
        on_polycube.emplace_back(v.position[0][0], v.position[0][1], v.position[0][2]);
      const CGAL::Bbox_3 box = CGAL::bbox_3(on_polycube.begin(), on_polycube.end());
      const double extent = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                      CGAL::square(box.zmax() - box.zmin()));
      std::size_t hard = 0;
      for(const PCP::Layout_vertex& v : r.layout->vertices()) {
        if(v.kind != PCP::Layout_vertex_kind::hard_feature)
          continue;
        ++hard;
        const auto& x = v.position[0];
        const auto& y = v.position[1];
        const P3 w = warp(P3(x[0], x[1], x[2]));
        EXPECT_LE(std::sqrt(CGAL::squared_distance(w, P3(y[0], y[1], y[2]))), 1e-9 * extent)
            << "feature " << v.feature;
      }
      EXPECT_EQ(hard, features.size());
    }
    // The per-vertex map (after the embedding repair) carries every feature vertex exactly too.
    const double diag = pcp_cross_test::bbox_diagonal(b);
    for(const auto& fp : features) {
      const auto h = halfedge(fp.source.first, a);
      const std::array<Mesh::Vertex_index, 3> cv{{source(h, a), target(h, a), target(next(h, a), a)}};
      for(int k = 0; k < 3; ++k)
        if(fp.source.second[std::size_t(k)] == 1.0) {
          const auto& l = r.source_to_target[std::size_t(cv[std::size_t(k)])];
          EXPECT_LE(std::sqrt(CGAL::squared_distance(l.point, fp.target_point)), 1e-9 * diag);
        }
    }
    // The layouts do the work: without them the features are far off.
    EXPECT_GT(r.feature_max_error_without_layout, 1e-3) << n << " pairs";
    std::cout << "[ features] " << features.size() << " pairs: feature_max_error "
              << r.feature_max_error << " (without layouts " << r.feature_max_error_without_layout
              << ", inverse " << r.inverse_feature_max_error << "), E_angle "
              << r.distortion.e_angle << " E_area " << r.distortion.e_area << " flipped "
              << r.distortion.flipped << "; inverse E_angle " << r.inverse_distortion.e_angle
              << " E_area " << r.inverse_distortion.e_area << "; " << r.layout->patches().size()
              << " patches, " << r.layout->number_of_soft_constraints() << " soft, "
              << r.layout->number_of_developed_regions() << " developed regions\n";
    if(n != 12)
      continue;
    // Soft-constraint relaxation, then Steiner refinement, with the energy measured through the
    // mesh maps: the layouts stay valid, the features still land, the energy does not rise.
    for(int mode = 1; mode <= 2; ++mode) {
      PCP::Feature_cross_map_options o;
      o.relax = true;
      o.refine = mode == 2;
      const PCP::Feature_cross_map_result q = PCP::compute_feature_cross_map(a, b, cm, features, o);
      EXPECT_TRUE(q.layout->is_valid()) << q.layout->validity().problem;
      EXPECT_LE(q.feature_max_error, 1e-9);
      EXPECT_LE(q.relaxation.energy_after, q.relaxation.energy_before);
      if(mode == 2) {
        EXPECT_LE(q.refinement.energy_after, q.refinement.energy_before);
      }
      std::cout << "[ features] " << features.size() << " pairs, " << (mode == 1 ? "relaxed" : "relaxed + refined")
                << ": mesh-metric layout energy " << q.relaxation.energy_before << " -> "
                << q.relaxation.energy_after << " (" << q.relaxation.changes << " moves)";
      if(mode == 2)
        std::cout << " -> " << q.refinement.energy_after << " (" << q.refinement.changes << " Steiner)";
      std::cout << "; E_angle " << r.distortion.e_angle << " -> " << q.distortion.e_angle
                << ", E_area " << r.distortion.e_area << " -> " << q.distortion.e_area
                << ", flipped " << r.distortion.flipped << " -> " << q.distortion.flipped << '\n';
    }
  }
}

} // namespace

namespace {

// Genus 1: layouts on the polycube of the generated torus (its automatic labeling and certified
// map) are valid, including the homology check (every fundamental cycle of the layout graph
// meets the dual homology loops as often on both polycubes).
TEST(FeatureCrossMap, GeneratedTorusLayoutsPassTheHomologyCheck)
{
  const Mesh m = pcp_cross_test::read_mesh(pcp_test::generated_mesh("torus.off"));
  ASSERT_GT(num_faces(m), 0u);
  const PCP::Labeling_result lr = PCP::compute_polycube_labeling(m);
  ASSERT_TRUE(lr.check.valid()) << lr.check.summary();
  const PCP::Polycube_map map(m, lr.labels);
  ASSERT_TRUE(map.polycube()) << map.polycube_problem();
  const pcp_layout_test::Surface s0(*map.polycube());
  ASSERT_EQ(s0.genus(), 1);
  std::mt19937 rng(9);
  // The same voxels with other grid lines (random gaps, as many lines per axis).
  PCP::Polycube::Grid_lines lines = s0.polycube().all_grid_lines();
  std::uniform_real_distribution<double> gap(0.5, 1.5);
  for(auto& l : lines) {
    double x = l.front();
    for(double& y : l) {
      y = x;
      x += gap(rng);
    }
  }
  const pcp_layout_test::Surface s1(PCP::Polycube(lines, s0.polycube().voxels()));
  std::size_t valid = 0, refused = 0;
  for(int c = 0; c < 8; ++c) {
    const pcp_layout_test::Features f =
        pcp_layout_test::random_features(rng, s0, 4 + 3 * static_cast<std::size_t>(c), 0.2, 0);
    try {
      PCP::Patch_layout_options o;
      o.check_result = false;
      const PCP::Patch_layout<> L(s0, s1, f.p0, f.p1, f.pairs, o);
      const PCP::Layout_validity v = L.validity();
      EXPECT_TRUE(v.valid) << "configuration " << c << ": " << v.problem;
      valid += v.valid ? 1 : 0;
    } catch(const PCP::Patch_layout_error& e) {
      ++refused;
      EXPECT_NE(e.code(), PCP::Patch_layout_error_code::invalid_result) << e.what();
    }
  }
  std::cout << "[ features] torus polycube (" << s0.number_of_squarelets() << " squarelets): "
            << valid << " of 8 layouts valid, " << refused << " refused\n";
  EXPECT_GE(valid, 6u);
}

} // namespace
