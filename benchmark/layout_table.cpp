// Patch layout construction (issue 7) on generated polycube pairs: 40 feature pairs per pair of
// polycubes (random points, their canonical images perturbed), median of 3 runs.
// Usage: layout_table [number_of_polycube_pairs=10] [features=40]
//        layout_table --stress SEED   (200 random configurations as in test_layout, another seed)
//        layout_table --off DIR       (writes layout_0.off, layout_1.off, features.txt,
//        patch_colors.txt
//                                      for one L-shaped polycube pair with 12 features, relaxed and
//                                      refined)
//        layout_table --pair SOURCE TARGET POLYCUBE FEATURES [THETA]
//                                     (the feature-constrained cross map of a real pair through a
//                                      user polycube, e.g. camel/horse: the cross map once, then
//                                      compute_feature_cross_map() plain, relaxed, refined and
//                                      both, after the embedding repair: layout energy,
//                                      E_angle / E_area / flipped of the feature map both ways;
//                                      THETA the area weight of the layout energy, default 1)
// SPDX-License-Identifier: GPL-3.0-or-later
#include "../test/layout/layout_test_util.h"

#include <CGAL/Polycube_cross_param/Feature_cross_map.h>
#include <CGAL/Polycube_cross_param/Polycube_io.h>
#include <CGAL/Polycube_cross_param/check_mesh.h>
#include <CGAL/polycube_cross_parameterize.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace {

// The stress sweep of test_layout with another seed: counts of valid layouts and error codes.
int stress(unsigned seed)
{
  namespace PCP = CGAL::Polycube_cross_param;
  using namespace pcp_layout_test;
  std::mt19937 rng(seed);
  std::size_t valid = 0, invalid = 0, soft = 0;
  std::map<int, std::size_t> codes;
  for(int c = 0; c < 200; ++c) {
    const Pair pair = random_pair(rng, 2 + c % 6);
    const std::size_t n = 3 + static_cast<std::size_t>(c * 37 % 38);
    const Features f = random_features(rng, pair.s0, n, c % 4 == 3 ? 0.3 : 0.08, c % 4);
    try {
      PCP::Patch_layout_options o;
      o.check_result = false;
      const PCP::Patch_layout<> L(pair.s0, pair.s1, f.p0, f.p1, f.pairs, o);
      if(L.is_valid()) {
        ++valid;
        soft += L.number_of_soft_constraints();
      } else
        ++invalid;
    } catch(const PCP::Patch_layout_error& e) {
      ++codes[static_cast<int>(e.code())];
    }
  }
  std::printf("seed %u: %zu valid, %zu invalid, %zu soft constraints", seed, valid, invalid, soft);
  for(const auto& kv : codes)
    std::printf("; code %d (%s): %zu", kv.first,
                PCP::message(static_cast<PCP::Patch_layout_error_code>(kv.first)), kv.second);
  std::printf("\n");
  return invalid == 0 ? 0 : 1;
}

// The feature-constrained cross map of a real pair (see the usage above).
int real_pair(const std::string& source_file, const std::string& target_file,
              const std::string& polycube_file, const std::string& features_file, double theta)
{
  namespace PCP = CGAL::Polycube_cross_param;
  using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
  using Clock = std::chrono::steady_clock;
  Mesh source, target;
  PCP::read_closed_manifold_mesh(source_file, source);
  PCP::read_closed_manifold_mesh(target_file, target);
  PCP::Cross_parameterization_options options;
  options.features = PCP::read_feature_file(features_file);
  options.polycube = PCP::read_polycube(polycube_file);
  const auto t0 = Clock::now();
  const PCP::Cross_parameterization_result r =
      CGAL::polycube_cross_parameterize(source, target, options);
  std::printf("cross parameterization: %.1f s, bijective %d, feature layout %d%s%s\n",
              std::chrono::duration<double>(Clock::now() - t0).count(), r.bijective ? 1 : 0,
              r.feature_layout ? 1 : 0, r.feature_layout_failure.empty() ? "" : ": ",
              r.feature_layout_failure.c_str());
  std::printf("plain cross map (no layouts): E_angle %.4f, E_area %.4f, flipped %zu; inverse "
              "%.4f, %.4f, %zu\n",
              r.cross_map.distortion.e_angle, r.cross_map.distortion.e_area,
              r.cross_map.distortion.flipped, r.cross_map.inverse_distortion.e_angle,
              r.cross_map.inverse_distortion.e_area, r.cross_map.inverse_distortion.flipped);
  if(!r.computed())
    return 1;
  const auto pairs = PCP::locate_feature_pairs(options.features, source, target);
  std::printf("| relax | refine | layout energy: built -> relaxed -> refined (moves, "
              "Steiner) | features / diag | E_angle | E_area | flipped | inverse E_angle | "
              "inverse E_area | inverse flipped | s |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  // Only the maps after the embedding repair are compared: without it (measured once on
  // camel/horse with 12 pairs: E_angle ~1e11, 721 flipped) the vertex images are degenerate.
  for(int mode = 0; mode < 4; ++mode) {
    PCP::Feature_cross_map_options o = options.feature_map;
    o.optimization.theta = theta;
    o.relax = mode == 1 || mode == 3;
    o.refine = mode >= 2;
    const auto t1 = Clock::now();
    try {
      const PCP::Feature_cross_map_result f =
          PCP::compute_feature_cross_map(source, target, r.cross_map, pairs, o);
      const double e0 = o.relax ? f.relaxation.energy_before : f.refinement.energy_before;
      std::printf("| %d | %d | %.4f -> %.4f -> %.4f (%zu, %zu) | %.2e | %.4f | %.4f | %zu | "
                  "%.4f | %.4f | %zu | %.1f |\n",
                  o.relax ? 1 : 0, o.refine ? 1 : 0, e0,
                  o.relax ? f.relaxation.energy_after : e0,
                  o.refine ? f.refinement.energy_after
                           : (o.relax ? f.relaxation.energy_after : e0),
                  f.relaxation.changes, f.refinement.changes, f.feature_max_error,
                  f.distortion.e_angle, f.distortion.e_area, f.distortion.flipped,
                  f.inverse_distortion.e_angle, f.inverse_distortion.e_area,
                  f.inverse_distortion.flipped,
                  std::chrono::duration<double>(Clock::now() - t1).count());
    } catch(const PCP::Error& e) {
      std::printf("| %d | %d | error: %s |\n", o.relax ? 1 : 0, o.refine ? 1 : 0, e.what());
    }
    std::fflush(stdout);
  }
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  namespace PCP = CGAL::Polycube_cross_param;
  using namespace pcp_layout_test;
  if(argc > 2 && std::string(argv[1]) == "--off") {
    std::mt19937 rng(12);
    const std::vector<PCP::Cell> vox{{{0, 0, 0}}, {{1, 0, 0}}, {{2, 0, 0}},
                                     {{0, 1, 0}}, {{0, 2, 0}}, {{0, 0, 1}}};
    const Surface s0(with_random_lines(rng, vox, 0.8, 1.2)),
        s1(with_random_lines(rng, vox, 0.4, 2.0));
    const Features f = random_features(rng, s0, 12, 0.3, 0);
    PCP::Patch_layout<> L(s0, s1, f.p0, f.p1, f.pairs);
    const PCP::Layout_optimization_report r1 = L.relax(), r2 = L.refine();
    const std::string dir = argv[2];
    for(int k = 0; k < 2; ++k) {
      std::ofstream out(dir + "/layout_" + std::to_string(k) + ".off");
      L.write_off(out, k);
    }
    std::ofstream fp(dir + "/features.txt");
    for(std::size_t i = 0; i < f.pairs.size(); ++i)
      fp << L.feature_vertex(i) << '\n';
    std::ofstream col(dir + "/patch_colors.txt");
    for(std::size_t t = 0; t < L.patches().size(); ++t)
      col << (t * 7919) % 23 << '\n';
    std::printf("%zu vertices (%zu soft), %zu patches, valid %d; energy %.3f -> relaxed %.3f -> "
                "refined %.3f (%zu Steiner)\n",
                L.vertices().size(), L.number_of_soft_constraints(), L.patches().size(),
                L.is_valid() ? 1 : 0, r1.energy_before, r1.energy_after, r2.energy_after,
                r2.changes);
    return 0;
  }
  if(argc > 5 && std::string(argv[1]) == "--pair")
    return real_pair(argv[2], argv[3], argv[4], argv[5], argc > 6 ? std::atof(argv[6]) : 1.0);
  if(argc > 2 && std::string(argv[1]) == "--stress")
    return stress(static_cast<unsigned>(std::atoi(argv[2])));
  const int pairs = argc > 1 ? std::atoi(argv[1]) : 10;
  const std::size_t n = argc > 2 ? static_cast<std::size_t>(std::atoi(argv[2])) : 40;
  std::mt19937 rng(40);
  std::printf("| pair | voxels | squarelets | planes | corners | features | layout vertices | soft "
              "| patches | "
              "build ms (median of 3, incl. check) | check ms | relax + refine ms | energy: built, "
              "relaxed, refined (Steiner) | valid |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<double> all, total;
  for(int c = 0; c < pairs; ++c) {
    const Pair pr = random_pair(rng, 2 + 2 * c);
    const Features f = random_features(rng, pr.s0, n, 0.1, 0);
    std::vector<double> build_ms, check_ms, opt_ms;
    double e0 = 0, e1 = 0, e2 = 0;
    std::size_t steiner = 0;
    std::size_t verts = 0, soft = 0, patches = 0;
    bool valid = false;
    const char* error = nullptr;
    std::string what;
    for(int run = 0; run < 3; ++run) {
      try {
        const auto t0 = std::chrono::steady_clock::now();
        const PCP::Patch_layout<> L(pr.s0, pr.s1, f.p0, f.p1, f.pairs);
        const auto t1 = std::chrono::steady_clock::now();
        const auto t2 = std::chrono::steady_clock::now();
        PCP::Patch_layout<> M = L;
        const PCP::Layout_optimization_report r1 = M.relax();
        const PCP::Layout_optimization_report r2 = M.refine();
        const auto t3 = std::chrono::steady_clock::now();
        valid = L.is_valid() && M.is_valid();
        opt_ms.push_back(std::chrono::duration<double, std::milli>(t3 - t2).count());
        e0 = r1.energy_before;
        e1 = r1.energy_after;
        e2 = r2.energy_after;
        steiner = r2.changes;
        build_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
        const auto t4 = std::chrono::steady_clock::now();
        (void)L.validity();
        check_ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t4)
                .count());
        verts = L.vertices().size();
        soft = L.number_of_soft_constraints();
        patches = L.patches().size();
      } catch(const PCP::Patch_layout_error& e) {
        what = e.what();
        error = what.c_str();
        break;
      }
    }
    if(error != nullptr) {
      std::printf("| %d | %zu | %zu | %zu | %zu | %zu | - | - | - | - | - | - | - | error: %s |\n",
                  c, pr.s0.polycube().voxels().size(), pr.s0.number_of_squarelets(),
                  pr.s0.planes().size(), pr.s0.corners().size(), n, error);
      continue;
    }
    std::sort(build_ms.begin(), build_ms.end());
    std::sort(check_ms.begin(), check_ms.end());
    std::sort(opt_ms.begin(), opt_ms.end());
    all.push_back(build_ms[1]);
    total.push_back(build_ms[1] + opt_ms[1]);
    std::printf("| %d | %zu | %zu | %zu | %zu | %zu | %zu | %zu | %zu | %.1f | %.1f | %.1f | %.3f, "
                "%.3f, %.3f (%zu) | %s |\n",
                c, pr.s0.polycube().voxels().size(), pr.s0.number_of_squarelets(),
                pr.s0.planes().size(), pr.s0.corners().size(), n, verts, soft, patches, build_ms[1],
                check_ms[1], opt_ms[1], e0, e1, e2, steiner, valid ? "yes" : "NO");
  }
  std::sort(all.begin(), all.end());
  if(!all.empty()) {
    std::sort(total.begin(), total.end());
    std::printf("\nmedian build time over %zu pairs: %.1f ms, max %.1f ms; build + relax + refine: "
                "median %.1f ms, max %.1f ms\n",
                all.size(), all[all.size() / 2], all.back(), total[total.size() / 2], total.back());
  }
  return 0;
}
