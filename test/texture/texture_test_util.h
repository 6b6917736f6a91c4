// Helpers of the texture tests: local coordinates from 3D, seam measurement over every squarelet
// edge of an atlas.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PCP_TEST_TEXTURE_UTIL_H
#define PCP_TEST_TEXTURE_UTIL_H

#include <CGAL/Polycube_cross_param/Polycube_texture_atlas.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <string>

namespace pcp_test {

namespace pcp = CGAL::Polycube_cross_param;
using Surface = pcp::Polycube_surface<>;
using Atlas = pcp::Polycube_texture_atlas<>;
using face_descriptor = Surface::face_descriptor;
using Point_3 = Surface::Point_3;

// (s, t) of a 3D point of squarelet f, from the grid lines alone (independent of the atlas).
inline std::array<double, 2> local_coords(const Surface& s, face_descriptor f, const Point_3& p)
{
  const int a = s.normal_axis_map()[f], u = (a + 1) % 3, v = (a + 2) % 3;
  const pcp::Cell g = s.lower_grid_vertex(f);
  const pcp::Polycube& pc = s.polycube();
  const double x[3] = {p.x(), p.y(), p.z()};
  return {{(x[u] - pc.grid_line(u, g[u])) / (pc.grid_line(u, g[u] + 1) - pc.grid_line(u, g[u])),
           (x[v] - pc.grid_line(v, g[v])) / (pc.grid_line(v, g[v] + 1) - pc.grid_line(v, g[v]))}};
}

inline double color_diff(const pcp::Color& a, const pcp::Color& b)
{
  return std::max({std::fabs(a[0] - b[0]), std::fabs(a[1] - b[1]), std::fabs(a[2] - b[2])});
}

struct Seam_report
{
  double gutter_vs_neighbour = 0;   // gutter texel vs the neighbour's texel it stands for
  double across_edge = 0;           // the two interior texels on both sides of the edge
  double interior_step = 0;         // largest difference of two adjacent interior texels
  double bilinear_on_edge = 0;      // lookups at the same edge point from both squarelets
  double bilinear_both_sides = 0;   // lookups at 1e-4 texel on each side of the edge
  std::size_t edges = 0;
};

// Texel indices (i, j) of squarelet f nearest to the edge point with local coordinates c, at
// depth `depth` texels into f (depth < 0: into the gutter).
inline std::array<int, 2> texel_at_edge(const Atlas& at, const std::array<double, 2>& c, int depth)
{
  const int S = at.tile_size();
  std::array<int, 2> ij;
  const bool s_edge = std::fabs(c[0]) < 1e-9 || std::fabs(c[0] - 1) < 1e-9;
  const int along = s_edge ? 1 : 0, across = 1 - along;
  ij[along] = std::clamp(static_cast<int>(std::floor(c[along] * S)), 0, S - 1);
  const bool low = std::fabs(c[across]) < 1e-9;
  ij[across] = low ? depth : S - 1 - depth;
  return ij;
}

inline Seam_report measure_seams(const Atlas& at)
{
  const Surface& s = at.surface();
  const auto& m = s.mesh();
  const int S = at.tile_size();
  Seam_report r;
  for(auto e : m.edges()) {
    ++r.edges;
    const auto h = m.halfedge(e);
    const face_descriptor A = m.face(h), B = m.face(m.opposite(h));
    const Point_3 w0 = m.point(m.source(h)), w1 = m.point(m.target(h));
    for(int j = 0; j < S; ++j) {
      const double l = (j + 0.5) / S;
      const Point_3 X = w0 + l * (w1 - w0);
      const std::array<double, 2> ca = local_coords(s, A, X), cb = local_coords(s, B, X);
      const std::array<int, 2> ea = texel_at_edge(at, ca, 0), eb = texel_at_edge(at, cb, 0);
      const std::array<int, 2> ga = texel_at_edge(at, ca, -1), gb = texel_at_edge(at, cb, -1);
      r.gutter_vs_neighbour = std::max({r.gutter_vs_neighbour, color_diff(at.texel(A, ga[0], ga[1]), at.texel(B, eb[0], eb[1])),
                                        color_diff(at.texel(B, gb[0], gb[1]), at.texel(A, ea[0], ea[1]))});
      r.across_edge = std::max(r.across_edge, color_diff(at.texel(A, ea[0], ea[1]), at.texel(B, eb[0], eb[1])));
    }
    // Bilinear lookups, ends included.
    for(int k = 0; k <= 4 * S; ++k) {
      const double l = static_cast<double>(k) / (4 * S);
      const Point_3 X = w0 + l * (w1 - w0);
      std::array<double, 2> ca = local_coords(s, A, X), cb = local_coords(s, B, X);
      for(double& x : ca) x = std::clamp(x, 0.0, 1.0);
      for(double& x : cb) x = std::clamp(x, 0.0, 1.0);
      pcp::Polycube_point qa{A, ca[0], ca[1]}, qb{B, cb[0], cb[1]};
      r.bilinear_on_edge = std::max(r.bilinear_on_edge, color_diff(at.sample(qa), at.sample(qb)));
      // Move each 1e-4 texel into its own squarelet.
      const double d = 1e-4 / S;
      auto inward = [&](pcp::Polycube_point q) {
        if(q.s < 1e-9) q.s += d; else if(q.s > 1 - 1e-9) q.s -= d;
        else if(q.t < 1e-9) q.t += d; else q.t -= d;
        return q;
      };
      r.bilinear_both_sides = std::max(r.bilinear_both_sides, color_diff(at.sample(inward(qa)), at.sample(inward(qb))));
    }
  }
  for(face_descriptor f : m.faces())
    for(int j = 0; j < S; ++j)
      for(int i = 0; i + 1 < S; ++i) {
        r.interior_step = std::max(r.interior_step, color_diff(at.texel(f, i, j), at.texel(f, i + 1, j)));
        r.interior_step = std::max(r.interior_step, color_diff(at.texel(f, j, i), at.texel(f, j, i + 1)));
      }
  return r;
}

inline std::filesystem::path output_dir()
{
  const std::filesystem::path d = std::filesystem::path(PCP_BINARY_DIR) / "test_texture_output";
  std::filesystem::create_directories(d);
  return d;
}

// The code of the Texture_error that f() throws, or 0 when it throws none.
template <class F>
pcp::Texture_error_code code_of(F f)
{
  try {
    f();
  } catch(const pcp::Texture_error& e) {
    return e.code();
  }
  return pcp::Texture_error_code(0);
}

} // namespace pcp_test

#endif // PCP_TEST_TEXTURE_UTIL_H
