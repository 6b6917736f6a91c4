// Polycubes the tests run every property check on: hand-made shapes and random voxel sets.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PCP_TEST_POLYCUBE_CORPUS_H
#define PCP_TEST_POLYCUBE_CORPUS_H

#include <CGAL/Polycube_cross_param/Polycube.h>

#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace pcp_test {

namespace pcp = CGAL::Polycube_cross_param;

struct Corpus_entry
{
  std::string name;
  pcp::Polycube polycube;
  int genus; // expected genus, -1 when not known in advance (random sets)
};

// Voxels of a box [0,nx) x [0,ny) x [0,nz) minus the cells for which `hole` is true.
template <class Hole>
std::vector<pcp::Cell> box_minus(int nx, int ny, int nz, Hole hole)
{
  std::vector<pcp::Cell> v;
  for(int i = 0; i < nx; ++i)
    for(int j = 0; j < ny; ++j)
      for(int k = 0; k < nz; ++k)
        if(!hole(i, j, k))
          v.push_back({{i, j, k}});
  return v;
}

// Grid lines 0 = x_0 < x_1 < ... with uneven gaps, as after fitting to a mesh.
inline pcp::Polycube::Grid_lines uneven_lines(const std::array<int, 3>& n)
{
  pcp::Polycube::Grid_lines g;
  for(int a = 0; a < 3; ++a) {
    double x = -1.5 + a;
    for(int i = 0; i <= n[a]; ++i) {
      g[a].push_back(x);
      x += 0.3 + 0.7 * std::fabs(std::sin(1.7 * i + a));
    }
  }
  return g;
}

// Grows a random face-connected voxel set in a small grid, rejecting every voxel that makes the
// polycube invalid (non-manifold contact, cavity).
inline pcp::Polycube random_polycube(unsigned seed, int size, int target)
{
  std::mt19937 rng(seed);
  pcp::Polycube p({{size, size, size}}, {{{size / 2, size / 2, size / 2}}});
  std::uniform_int_distribution<int> dir(0, 5);
  for(int attempt = 0; attempt < 40 * target && static_cast<int>(p.number_of_voxels()) < target; ++attempt) {
    std::uniform_int_distribution<std::size_t> pick(0, p.number_of_voxels() - 1);
    pcp::Cell c = p.voxels()[pick(rng)];
    const int d = dir(rng);
    c[d / 2] += (d % 2) ? 1 : -1;
    if(!p.insert_voxel(c))
      continue;
    if(!p.is_valid())
      p.erase_voxel(c);
  }
  return p;
}

inline std::vector<Corpus_entry> polycube_corpus()
{
  std::vector<Corpus_entry> out;
  out.push_back({"unit_cube", pcp::Polycube::unit({{{0, 0, 0}}}), 0});
  out.push_back({"two_by_one", pcp::Polycube::unit({{{0, 0, 0}}, {{1, 0, 0}}}), 0});
  out.push_back({"L_shape", pcp::Polycube::unit({{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}}), 0});
  out.push_back({"tripod", pcp::Polycube::unit({{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}}), 0});
  out.push_back({"plus_3d", pcp::Polycube::unit(box_minus(3, 3, 3, [](int i, int j, int k) {
                   return (i != 1) + (j != 1) + (k != 1) > 1; })), 0});
  out.push_back({"staircase", pcp::Polycube::unit(box_minus(3, 1, 3, [](int i, int, int k) { return k > i; })), 0});
  const auto ring = box_minus(3, 3, 1, [](int i, int j, int) { return i == 1 && j == 1; });
  out.push_back({"ring_8", pcp::Polycube::unit(ring), 1});
  out.push_back({"ring_8_fitted", pcp::Polycube(uneven_lines({{3, 3, 1}}), ring), 1});
  out.push_back({"genus_2", pcp::Polycube::unit(box_minus(5, 3, 1, [](int i, int j, int) {
                   return j == 1 && (i == 1 || i == 3); })), 2});
  const auto g3 = box_minus(7, 3, 2, [](int i, int j, int) { return j == 1 && (i == 1 || i == 3 || i == 5); });
  out.push_back({"genus_3_fitted", pcp::Polycube(uneven_lines({{7, 3, 2}}), g3), 3});
  out.push_back({"tunnel_3x3x3", pcp::Polycube::unit(box_minus(3, 3, 3, [](int i, int j, int) {
                   return i == 1 && j == 1; })), 1});
  // The twelve edges of a cube (3x3x3 minus the centre and the six face centres): genus 5,
  // the number of independent cycles of the cube's edge graph (12 - 8 + 1).
  out.push_back({"jack_frame", pcp::Polycube::unit(box_minus(3, 3, 3, [](int i, int j, int k) {
                   return (i == 1) + (j == 1) + (k == 1) >= 2; })), 5});
  // A square frame standing up (handle in the XZ plane) on a slab.
  out.push_back({"frame_on_slab", pcp::Polycube::unit(box_minus(4, 3, 4, [](int i, int j, int k) {
                   if(k == 0) return false;                 // slab
                   if(j != 1) return true;                  // the frame is one voxel thick
                   return i >= 1 && i <= 2 && k >= 1 && k <= 2; })), 1});
  for(unsigned seed = 1; seed <= 24; ++seed)
    out.push_back({"random_" + std::to_string(seed), random_polycube(seed, 5 + seed % 3, 6 + 3 * seed), -1});
  return out;
}

} // namespace pcp_test

#endif // PCP_TEST_POLYCUBE_CORPUS_H
