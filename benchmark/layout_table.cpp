// Patch layout construction (issue 7) on generated polycube pairs: 40 feature pairs per pair of
// polycubes (random points, their canonical images perturbed), median of 3 runs.
// Usage: layout_table [number_of_polycube_pairs=10] [features=40]
// SPDX-License-Identifier: GPL-3.0-or-later
#include "../test/layout/layout_test_util.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

int main(int argc, char** argv)
{
  namespace PCP = CGAL::Polycube_cross_param;
  using namespace pcp_layout_test;
  const int pairs = argc > 1 ? std::atoi(argv[1]) : 10;
  const std::size_t n = argc > 2 ? static_cast<std::size_t>(std::atoi(argv[2])) : 40;
  std::mt19937 rng(40);
  std::printf("| pair | voxels | squarelets | planes | corners | features | layout vertices | soft | patches | "
              "build ms (median of 3, incl. check) | check ms | valid |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<double> all;
  for(int c = 0; c < pairs; ++c) {
    const Pair pr = random_pair(rng, 2 + 2 * c);
    const Features f = random_features(rng, pr.s0, n, 0.1, 0);
    std::vector<double> build_ms, check_ms;
    std::size_t verts = 0, soft = 0, patches = 0;
    bool valid = false;
    const char* error = nullptr;
    std::string what;
    for(int run = 0; run < 3; ++run) {
      try {
        const auto t0 = std::chrono::steady_clock::now();
        const PCP::Patch_layout<> L(pr.s0, pr.s1, f.p0, f.p1, f.pairs);
        const auto t1 = std::chrono::steady_clock::now();
        valid = L.is_valid();
        const auto t2 = std::chrono::steady_clock::now();
        build_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
        check_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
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
      std::printf("| %d | %zu | %zu | %zu | %zu | %zu | - | - | - | - | - | error: %s |\n", c,
                  pr.s0.polycube().voxels().size(), pr.s0.number_of_squarelets(), pr.s0.planes().size(),
                  pr.s0.corners().size(), n, error);
      continue;
    }
    std::sort(build_ms.begin(), build_ms.end());
    std::sort(check_ms.begin(), check_ms.end());
    all.push_back(build_ms[1]);
    std::printf("| %d | %zu | %zu | %zu | %zu | %zu | %zu | %zu | %zu | %.1f | %.1f | %s |\n", c,
                pr.s0.polycube().voxels().size(), pr.s0.number_of_squarelets(), pr.s0.planes().size(),
                pr.s0.corners().size(), n, verts, soft, patches, build_ms[1], check_ms[1], valid ? "yes" : "NO");
  }
  std::sort(all.begin(), all.end());
  if(!all.empty())
    std::printf("\nmedian build time over %zu pairs: %.1f ms, max %.1f ms\n", all.size(), all[all.size() / 2], all.back());
  return 0;
}
