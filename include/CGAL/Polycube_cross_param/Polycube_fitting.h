// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_FITTING_H
#define CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_FITTING_H

#include <CGAL/Polycube_cross_param/Error.h>
#include <CGAL/Polycube_cross_param/Polycube.h>
#include <CGAL/Polycube_cross_param/internal/Grid_line_optimizer.h>
#include <CGAL/Polycube_cross_param/internal/Indexed_triangles.h>
#include <CGAL/Polycube_cross_param/internal/Squarelet_soup.h>
#include <CGAL/Polycube_cross_param/internal/Winding_occupancy.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief The reasons why fitting a polycube to a mesh fails.
*/
enum class Polycube_fitting_error_code : int {
  empty_mesh = 1,   ///< the mesh has no face
  mesh_not_closed,  ///< the mesh has border edges (its volume is undefined)
  invalid_polycube, ///< the polycube given does not pass `Polycube::validate()`
  invalid_options   ///< an option is out of range (e.g. a transform that is not axis-aligned)
};

/*!
\brief returns the message of a fitting error code.
\param code the error code
\return a short sentence describing the code
*/
inline const char* message(Polycube_fitting_error_code code)
{
  switch(code) {
  case Polycube_fitting_error_code::empty_mesh: return "the mesh has no face";
  case Polycube_fitting_error_code::mesh_not_closed: return "the mesh is not closed";
  case Polycube_fitting_error_code::invalid_polycube: return "the polycube is not valid";
  case Polycube_fitting_error_code::invalid_options: return "invalid fitting option";
  }
  return "unknown fitting error";
}

/*!
\brief Exception thrown by `fit_polycube()` and `measure_fit()`; always of kind `Failure_kind::bad_input`.
*/
class Polycube_fitting_error : public Error
{
public:
  /*!
  \brief constructs an error.
  \param code what went wrong
  \param detail what and where, appended to the code's message (may be empty)
  */
  explicit Polycube_fitting_error(Polycube_fitting_error_code code, const std::string& detail = std::string())
    : Error(Failure_kind::bad_input,
            std::string("polycube fitting: ") + message(code) + (detail.empty() ? "" : ": " + detail)),
      code_(code)
  {}

  /// \return the error code.
  Polycube_fitting_error_code code() const noexcept { return code_; }

private:
  Polycube_fitting_error_code code_;
};

/*!
\brief How well a polycube fits a mesh, as measured by `measure_fit()`.

Volumes are computed with winding numbers along axis-parallel lines (exact along each line, one
line per sampling cell and axis, averaged over the three axes), distances from area-weighted
samples to the other surface (AABB trees).
*/
struct Polycube_fit
{
  double mesh_volume = 0;                    ///< volume enclosed by the mesh
  double polycube_volume = 0;                ///< volume of the voxels
  double symmetric_difference_volume = 0;    ///< volume of (mesh \ polycube) union (polycube \ mesh)
  double relative_symmetric_difference = 0;  ///< `symmetric_difference_volume / mesh_volume`
  double mean_distance_mesh_to_polycube = 0; ///< mean distance from the mesh surface to the polycube surface
  double mean_distance_polycube_to_mesh = 0; ///< mean distance from the polycube surface to the mesh surface
  double bbox_diagonal = 0;                  ///< diagonal of the mesh's bounding box (the unit of relative distances)
  int iterations = 0;                        ///< assignment iterations done (0 for `measure_fit()`)
};

/*!
\brief Options of `fit_polycube()` and `measure_fit()`, with their defaults.
*/
struct Polycube_fitting_options
{
  /// Largest number of assignment / update iterations.
  int iterations = 30;
  /// Smallest gap between consecutive grid lines, relative to the mesh's bounding-box diagonal;
  /// it keeps the order of the lines (the voxel set never changes).
  double min_gap = 0.005;
  /// A mesh face may pull on a squarelet whose outward normal makes an angle of at most
  /// acos(`normal_cosine`) with the face's normal.
  double normal_cosine = 0.5;
  /// Largest number of mesh faces sampled (evenly, by index) for the fitting and the distances.
  std::size_t max_samples = 20000;
  /// Sampling cells along the longest side for the volume measurements and the volume descent.
  int measure_resolution = 128;
  /// Whether the assignment iterations are followed by a coordinate descent that moves every
  /// grid line, among the lines of the sampling grid, to minimise the symmetric-difference
  /// volume with the voxels fixed.
  bool volume_descent = true;
  /// The fitted grid is the best of several starts (iterations from the initial placement,
  /// descent first, both followed by a descent) by the score `relative symmetric difference +
  /// distance_weight * (sum of the two mean distances) / bbox diagonal`.
  double distance_weight = 10;
  /// Whether `initial_scale` / `initial_offset` give the initial placement; otherwise the unit
  /// grid of the voxels' bounding box is stretched onto the mesh's bounding box.
  bool use_initial_transform = false;
  /// Initial placement (axis-aligned affine map, a 4x4 transform without rotation): grid line
  /// `i` of axis `a` starts at `initial_scale[a] * i + initial_offset[a]`; scales must be positive.
  std::array<double, 3> initial_scale{{1, 1, 1}};
  /// See `initial_scale`.
  std::array<double, 3> initial_offset{{0, 0, 0}};
};

namespace internal {

struct Face_sample
{
  Point3d p;
  Point3d n;
  double w;
};

inline std::vector<Face_sample> face_samples(const Indexed_triangles& m, std::size_t max_samples)
{
  std::vector<Face_sample> out;
  const std::size_t step = std::max<std::size_t>(1, (m.triangles.size() + max_samples - 1) / std::max<std::size_t>(1, max_samples));
  for(std::size_t t = 0; t < m.triangles.size(); t += step) {
    const Point3d& a = m.points[m.triangles[t][0]];
    const Point3d& b = m.points[m.triangles[t][1]];
    const Point3d& c = m.points[m.triangles[t][2]];
    const Point3d u{{b[0] - a[0], b[1] - a[1], b[2] - a[2]}}, v{{c[0] - a[0], c[1] - a[1], c[2] - a[2]}};
    Point3d n{{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]}};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if(!(len > 0)) continue;
    for(double& x : n) x /= len;
    out.push_back({{{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3}}, n, 0.5 * len});
  }
  return out;
}

// squared distance from p to the axis-aligned rectangle of squarelet geometry
struct Squarelet_rect
{
  int axis, line;
  double x;             // plane coordinate
  double lo[2], hi[2];  // extents along (axis+1)%3, (axis+2)%3
  double dist2(const Point3d& p) const
  {
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    const double dx = p[axis] - x;
    const double db = std::max({lo[0] - p[b], 0.0, p[b] - hi[0]});
    const double dc = std::max({lo[1] - p[c], 0.0, p[c] - hi[1]});
    return dx * dx + db * db + dc * dc;
  }
};

inline std::array<std::vector<Squarelet_rect>, 6> squarelet_rects(const Polycube& p)
{
  std::array<std::vector<Squarelet_rect>, 6> out; // index 2*axis + (sign > 0)
  for(const Squarelet& s : squarelets(p)) {
    const int b = (s.axis + 1) % 3, c = (s.axis + 2) % 3;
    Squarelet_rect r;
    r.axis = s.axis;
    r.line = s.line;
    r.x = p.grid_line(s.axis, s.line);
    r.lo[0] = p.grid_line(b, s.voxel[b]);
    r.hi[0] = p.grid_line(b, s.voxel[b] + 1);
    r.lo[1] = p.grid_line(c, s.voxel[c]);
    r.hi[1] = p.grid_line(c, s.voxel[c] + 1);
    out[2 * s.axis + (s.sign > 0 ? 1 : 0)].push_back(r);
  }
  return out;
}

// Weighted least squares projection onto {x_{l+1} - x_l >= gap} (pool adjacent violators on
// y_l = x_l - l*gap).
inline std::vector<double> monotone_projection(const std::vector<double>& target,
                                               const std::vector<double>& weight, double gap)
{
  struct Block { double sum_wy, sum_w; std::size_t first, last; };
  std::vector<Block> blocks;
  for(std::size_t l = 0; l < target.size(); ++l) {
    const double y = target[l] - double(l) * gap;
    blocks.push_back({weight[l] * y, weight[l], l, l});
    while(blocks.size() > 1) {
      Block& b = blocks[blocks.size() - 2];
      const Block& c = blocks.back();
      if(b.sum_wy / b.sum_w <= c.sum_wy / c.sum_w) break;
      b.sum_wy += c.sum_wy;
      b.sum_w += c.sum_w;
      b.last = c.last;
      blocks.pop_back();
    }
  }
  std::vector<double> out(target.size());
  for(const Block& b : blocks)
    for(std::size_t l = b.first; l <= b.last; ++l) out[l] = b.sum_wy / b.sum_w + double(l) * gap;
  return out;
}

// inside intervals of the polycube along the line parallel to `axis` through (pb, pc)
inline std::vector<Interval> polycube_intervals(const Polycube& p, int axis, double pb, double pc)
{
  const int b = (axis + 1) % 3, c = (axis + 2) % 3;
  std::vector<Interval> out;
  const auto& Lb = p.grid_lines(b);
  const auto& Lc = p.grid_lines(c);
  const auto ib = std::upper_bound(Lb.begin(), Lb.end(), pb) - Lb.begin() - 1;
  const auto ic = std::upper_bound(Lc.begin(), Lc.end(), pc) - Lc.begin() - 1;
  if(ib < 0 || ic < 0 || ib >= p.number_of_cells(b) || ic >= p.number_of_cells(c)) return out;
  Cell q;
  q[b] = int(ib);
  q[c] = int(ic);
  const auto& La = p.grid_lines(axis);
  for(int i = 0; i < p.number_of_cells(axis); ++i) {
    q[axis] = i;
    if(!p.is_voxel(q)) continue;
    if(!out.empty() && out.back().second == La[i]) out.back().second = La[i + 1];
    else out.emplace_back(La[i], La[i + 1]);
  }
  return out;
}

inline double length(const std::vector<Interval>& v)
{
  double s = 0;
  for(const Interval& i : v) s += i.second - i.first;
  return s;
}

inline double intersection_length(const std::vector<Interval>& A, const std::vector<Interval>& B)
{
  double s = 0;
  std::size_t i = 0, j = 0;
  while(i < A.size() && j < B.size()) {
    const double lo = std::max(A[i].first, B[j].first), hi = std::min(A[i].second, B[j].second);
    if(hi > lo) s += hi - lo;
    if(A[i].second < B[j].second) ++i;
    else ++j;
  }
  return s;
}

inline Polycube_fit measure(const Polycube& p, const Indexed_triangles& mesh, const Polycube_fitting_options& o)
{
  using K = Exact_predicates_inexact_constructions_kernel;
  using Triangle = K::Triangle_3;
  using Tree = AABB_tree<AABB_traits<K, AABB_triangle_primitive<K, std::vector<Triangle>::const_iterator>>>;
  Polycube_fit fit;
  const Triangle_soup soup = mesh.soup();
  const double sv = soup.signed_volume();
  fit.mesh_volume = std::abs(sv);
  const int orientation = sv >= 0 ? 1 : -1;
  std::array<double, 6> bb = mesh.bbox();
  fit.bbox_diagonal = std::sqrt((bb[3] - bb[0]) * (bb[3] - bb[0]) + (bb[4] - bb[1]) * (bb[4] - bb[1]) +
                                (bb[5] - bb[2]) * (bb[5] - bb[2]));
  for(const Cell& c : p.voxels()) {
    const auto box = p.cell_box(c);
    fit.polycube_volume += (box[3] - box[0]) * (box[4] - box[1]) * (box[5] - box[2]);
  }
  for(int a = 0; a < 3; ++a) {
    bb[a] = std::min(bb[a], p.grid_lines(a).front());
    bb[a + 3] = std::max(bb[a + 3], p.grid_lines(a).back());
  }
  const double ext = std::max({bb[3] - bb[0], bb[4] - bb[1], bb[5] - bb[2]});
  const double h = ext / o.measure_resolution;
  std::array<int, 3> n;
  for(int a = 0; a < 3; ++a) n[a] = std::max(1, int(std::ceil((bb[a + 3] - bb[a]) / h)));
  double sd = 0;
  for(int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    const auto hits = cast_rays(soup, a, bb[b], h, n[b], bb[c], h, n[c], orientation);
    for(int u = 0; u < n[b]; ++u)
      for(int v = 0; v < n[c]; ++v) {
        const std::vector<Interval> M = inside_intervals(hits[std::size_t(u) * n[c] + v]);
        const std::vector<Interval> P = polycube_intervals(p, a, bb[b] + h * (u + 0.5 + ray_jitter(a, 0)),
                                                           bb[c] + h * (v + 0.5 + ray_jitter(a, 1)));
        sd += (length(M) + length(P) - 2 * intersection_length(M, P)) * h * h;
      }
  }
  fit.symmetric_difference_volume = sd / 3;
  fit.relative_symmetric_difference = fit.mesh_volume > 0 ? fit.symmetric_difference_volume / fit.mesh_volume : 0;

  // distances
  std::vector<Triangle> mesh_tris, cube_tris;
  for(const auto& t : mesh.triangles) {
    const Point3d &a = mesh.points[t[0]], &b = mesh.points[t[1]], &c = mesh.points[t[2]];
    mesh_tris.emplace_back(K::Point_3(a[0], a[1], a[2]), K::Point_3(b[0], b[1], b[2]), K::Point_3(c[0], c[1], c[2]));
  }
  std::vector<Face_sample> cube_samples;
  for(const Squarelet& s : squarelets(p)) {
    std::array<Point3d, 4> q;
    for(int k = 0; k < 4; ++k) q[k] = grid_point(p, s.corners[k]);
    auto P3 = [](const Point3d& x) { return K::Point_3(x[0], x[1], x[2]); };
    cube_tris.emplace_back(P3(q[0]), P3(q[1]), P3(q[2]));
    cube_tris.emplace_back(P3(q[0]), P3(q[2]), P3(q[3]));
    const int b = (s.axis + 1) % 3, c = (s.axis + 2) % 3;
    const double area = std::abs((q[2][b] - q[0][b]) * (q[2][c] - q[0][c]));
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j) {
        const double x = (i + 0.5) / 3, y = (j + 0.5) / 3;
        Point3d r;
        for(int d = 0; d < 3; ++d)
          r[d] = (1 - x) * (1 - y) * q[0][d] + x * (1 - y) * q[1][d] + x * y * q[2][d] + (1 - x) * y * q[3][d];
        cube_samples.push_back({r, {{0, 0, 0}}, area / 9});
      }
  }
  const Tree mesh_tree(mesh_tris.begin(), mesh_tris.end());
  const Tree cube_tree(cube_tris.begin(), cube_tris.end());
  auto mean_distance = [](const std::vector<Face_sample>& samples, const Tree& tree) {
    double sw = 0, sd = 0;
    for(const Face_sample& s : samples) {
      const double d = std::sqrt(CGAL::to_double(tree.squared_distance(K::Point_3(s.p[0], s.p[1], s.p[2]))));
      sd += s.w * d;
      sw += s.w;
    }
    return sw > 0 ? sd / sw : 0.0;
  };
  fit.mean_distance_mesh_to_polycube = mean_distance(face_samples(mesh, o.max_samples), cube_tree);
  fit.mean_distance_polycube_to_mesh = mean_distance(cube_samples, mesh_tree);
  return fit;
}

// Moves the grid lines, among the lines of a fine grid over the mesh, to minimise the volume of
// the symmetric difference with the voxels fixed (coordinate descent, order and gap kept).
// Returns false (and leaves p) when an axis has more lines than the fine grid.
inline bool descend_symmetric_difference(Polycube& p, const Indexed_triangles& mesh, int resolution,
                                         double min_gap)
{
  const Triangle_soup soup = mesh.soup();
  const std::array<double, 6> bb = mesh.bbox();
  const double extent = std::max({bb[3] - bb[0], bb[4] - bb[1], bb[5] - bb[2]});
  const double h = extent / resolution;
  std::array<int, 3> n;
  Point3d origin;
  for(int a = 0; a < 3; ++a) {
    n[a] = std::max(3, int(std::ceil((bb[a + 3] - bb[a]) / h)) + 2);
    origin[a] = 0.5 * (bb[a] + bb[a + 3]) - 0.5 * n[a] * h;
  }
  const int g = std::max(1, int(std::ceil(min_gap / h)));
  Fine_lines L;
  for(int a = 0; a < 3; ++a) {
    const int m = int(p.grid_lines(a).size());
    if((m - 1) * g > n[a]) return false;
    for(double x : p.grid_lines(a)) L[a].push_back(int(std::lround((x - origin[a]) / h)));
    for(int i = 0; i < m; ++i) L[a][i] = std::max(std::max(L[a][i], 0), i > 0 ? L[a][i - 1] + g : 0);
    for(int i = m - 1; i >= 0; --i) L[a][i] = std::min(L[a][i], i + 1 < m ? L[a][i + 1] - g : n[a]);
  }
  const double sv = soup.signed_volume();
  const Fine_occupancy occ = compute_occupancy(soup, origin, h, n, sv >= 0 ? 1 : -1);
  const std::vector<float> ones(occ.cells(), 1.f);
  const Grid_line_optimizer opt(occ, ones, ones);
  auto slab_cost = [&](int a, int slab, int x0, int x1) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    double cost = 0;
    Cell q;
    q[a] = slab;
    for(int u = 0; u + 1 < int(L[b].size()); ++u)
      for(int v = 0; v + 1 < int(L[c].size()); ++v) {
        std::array<int, 3> lo, hi;
        lo[a] = x0;
        hi[a] = x1;
        lo[b] = L[b][u];
        hi[b] = L[b][u + 1];
        lo[c] = L[c][v];
        hi[c] = L[c][v + 1];
        q[b] = u;
        q[c] = v;
        const double in = opt.inside(lo, hi);
        cost += p.is_voxel(q) ? double(x1 - x0) * (hi[b] - lo[b]) * (hi[c] - lo[c]) - in : in;
      }
    return cost;
  };
  for(int sweep = 0; sweep < 20; ++sweep) {
    bool changed = false;
    for(int a = 0; a < 3; ++a)
      for(int l = 0; l < int(L[a].size()); ++l) {
        const int lo = l > 0 ? L[a][l - 1] + g : 0;
        const int hi = l + 1 < int(L[a].size()) ? L[a][l + 1] - g : n[a];
        auto cost_at = [&](int x) {
          double c = 0;
          if(l > 0) c += slab_cost(a, l - 1, L[a][l - 1], x);
          if(l + 1 < int(L[a].size())) c += slab_cost(a, l, x, L[a][l + 1]);
          return c;
        };
        double best = cost_at(L[a][l]);
        int best_x = L[a][l];
        for(int x = lo; x <= hi; ++x) {
          const double c = cost_at(x);
          if(c < best - 1e-9) {
            best = c;
            best_x = x;
          }
        }
        if(best_x != L[a][l]) {
          L[a][l] = best_x;
          changed = true;
        }
      }
    if(!changed) break;
  }
  for(int a = 0; a < 3; ++a) {
    std::vector<double> x;
    for(int i : L[a]) x.push_back(origin[a] + i * h);
    p.set_grid_lines(a, x);
  }
  return true;
}

inline Indexed_triangles checked_mesh_copy_impl(const Indexed_triangles& m)
{
  if(m.triangles.empty()) throw Polycube_fitting_error(Polycube_fitting_error_code::empty_mesh);
  if(!m.closed) throw Polycube_fitting_error(Polycube_fitting_error_code::mesh_not_closed);
  return m;
}

inline void check_polycube_for_fit(const Polycube& p)
{
  if(const auto e = p.diagnose())
    throw Polycube_fitting_error(Polycube_fitting_error_code::invalid_polycube, e->what());
}

inline void check_fit_options(const Polycube_fitting_options& o)
{
  if(o.iterations < 0 || !(o.min_gap > 0) || !(o.normal_cosine > -1 && o.normal_cosine <= 1) ||
     o.max_samples == 0 || o.measure_resolution < 4)
    throw Polycube_fitting_error(Polycube_fitting_error_code::invalid_options,
                                 "need iterations >= 0, min_gap > 0, -1 < normal_cosine <= 1, max_samples > 0, "
                                 "measure_resolution >= 4");
  if(o.use_initial_transform)
    for(int a = 0; a < 3; ++a)
      if(!(o.initial_scale[a] > 0) || !std::isfinite(o.initial_offset[a]))
        throw Polycube_fitting_error(Polycube_fitting_error_code::invalid_options,
                                     "initial_scale must be positive and initial_offset finite");
}

} // namespace internal

/*!
\brief measures how well a polycube fits a closed mesh (see `Polycube_fit`).
\tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
\param polycube a valid polycube, in the mesh's coordinates
\param tm a closed mesh
\param options only `max_samples` and `measure_resolution` are used
\return the volumes and mean distances; `iterations` is 0
\throws Polycube_fitting_error if the mesh is empty or not closed, or the polycube invalid
*/
template <class TriangleMesh>
Polycube_fit measure_fit(const Polycube& polycube, const TriangleMesh& tm,
                         const Polycube_fitting_options& options = Polycube_fitting_options())
{
  internal::check_fit_options(options);
  internal::check_polycube_for_fit(polycube);
  const internal::Indexed_triangles mesh = internal::checked_mesh_copy_impl(internal::copy_triangles(tm));
  return internal::measure(polycube, mesh, options);
}

/*!
\brief fits a polycube to a closed mesh by moving its grid lines; the voxels stay the same.

The initial grid stretches the voxels' grid onto the mesh's bounding box (or follows
`Polycube_fitting_options::initial_scale` / `initial_offset`). Then, alternately (ALGORITHM.md
section 2): every sampled mesh face is assigned to the nearest squarelet whose outward normal is
compatible with the face's normal, and every grid line moves to the area-weighted mean of the
coordinates (along its axis) of the faces assigned to its squarelets; lines keep their order
with a gap of at least `min_gap` (weighted least-squares projection). Finally a coordinate
descent moves each grid line to the position of the sampling grid that minimises the
symmetric-difference volume between voxels and mesh (`volume_descent`). Both are also tried in
the other order, and the grid with the best score (`distance_weight`) is returned. The same voxel set can so
be fitted to several meshes, each with its own grid lines.

\tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
\param polycube a valid polycube (its grid lines are only used for the number of cells)
\param tm a closed mesh
\param options see `Polycube_fitting_options`
\param fit if not null, receives the measured fit of the result (`measure_fit()`) and the
number of iterations done
\return the polycube with the same voxels and the fitted grid lines, in the mesh's coordinates
\throws Polycube_fitting_error if the mesh is empty or not closed, the polycube invalid or an
option out of range
*/
template <class TriangleMesh>
Polycube fit_polycube(const Polycube& polycube, const TriangleMesh& tm,
                      const Polycube_fitting_options& options = Polycube_fitting_options(),
                      Polycube_fit* fit = nullptr)
{
  internal::check_fit_options(options);
  internal::check_polycube_for_fit(polycube);
  const internal::Indexed_triangles mesh = internal::checked_mesh_copy_impl(internal::copy_triangles(tm));
  const std::array<double, 6> bb = mesh.bbox();
  const double diag = std::sqrt((bb[3] - bb[0]) * (bb[3] - bb[0]) + (bb[4] - bb[1]) * (bb[4] - bb[1]) +
                                (bb[5] - bb[2]) * (bb[5] - bb[2]));
  const double gap = options.min_gap * diag;
  // voxels' index bounding box
  std::array<int, 3> lo{{polycube.number_of_cells(0), polycube.number_of_cells(1), polycube.number_of_cells(2)}};
  std::array<int, 3> hi{{0, 0, 0}};
  for(const Cell& c : polycube.voxels())
    for(int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], c[a]);
      hi[a] = std::max(hi[a], c[a] + 1);
    }
  Polycube p = polycube;
  for(int a = 0; a < 3; ++a) {
    std::vector<double> L(polycube.number_of_cells(a) + 1);
    for(std::size_t i = 0; i < L.size(); ++i) {
      if(options.use_initial_transform) L[i] = options.initial_scale[a] * double(i) + options.initial_offset[a];
      else {
        const double step = std::max((bb[a + 3] - bb[a]) / (hi[a] - lo[a]), gap);
        L[i] = bb[a] + (double(i) - lo[a]) * step;
      }
    }
    p.set_grid_lines(a, L);
  }
  const std::vector<internal::Face_sample> samples = internal::face_samples(mesh, options.max_samples);
  // assignment / mean iterations from the current grid of q; returns the iterations done
  auto assign = [&](Polycube& p) {
    int it = 0;
    for(; it < options.iterations; ++it) {
      const auto rects = internal::squarelet_rects(p);
      std::array<std::vector<double>, 3> sw, swx;
      for(int a = 0; a < 3; ++a) {
        sw[a].assign(p.grid_lines(a).size(), 0.0);
        swx[a].assign(p.grid_lines(a).size(), 0.0);
      }
      for(const internal::Face_sample& s : samples) {
        double best = std::numeric_limits<double>::max();
        const internal::Squarelet_rect* chosen = nullptr;
        for(int d = 0; d < 6; ++d) {
          const double cosine = (d % 2 ? 1.0 : -1.0) * s.n[d / 2];
          if(cosine < options.normal_cosine) continue;
          for(const internal::Squarelet_rect& r : rects[d]) {
            const double d2 = r.dist2(s.p);
            if(d2 < best) {
              best = d2;
              chosen = &r;
            }
          }
        }
        if(!chosen) continue;
        sw[chosen->axis][chosen->line] += s.w;
        swx[chosen->axis][chosen->line] += s.w * s.p[chosen->axis];
      }
      double moved = 0;
      for(int a = 0; a < 3; ++a) {
        const std::vector<double>& old = p.grid_lines(a);
        double total = 0;
        for(double w : sw[a]) total += w;
        std::vector<double> target(old.size()), weight(old.size());
        for(std::size_t l = 0; l < old.size(); ++l) {
          target[l] = sw[a][l] > 0 ? swx[a][l] / sw[a][l] : old[l];
          weight[l] = sw[a][l] + 1e-6 * (total > 0 ? total : 1.0); // unassigned lines follow their neighbours
        }
        std::vector<double> next = internal::monotone_projection(target, weight, gap);
        for(std::size_t l = 0; l < old.size(); ++l) moved = std::max(moved, std::abs(next[l] - old[l]));
        p.set_grid_lines(a, next);
      }
      if(moved < 1e-9 * diag) {
        ++it;
        break;
      }
    }
    return it;
  };
  auto descend = [&](Polycube& q) {
    return options.volume_descent && internal::descend_symmetric_difference(q, mesh, options.measure_resolution, gap);
  };
  // Several starts (the iterations alone can drift from a poor placement, the descent alone can
  // collapse a limb it does not overlap): keep the grid with the best score.
  struct Trial { Polycube p; int iterations; };
  std::vector<Trial> trials;
  {
    Polycube a = p;
    const int ia = assign(a);
    trials.push_back({a, ia});
    if(descend(a)) trials.push_back({a, ia});
    Polycube d = p;
    if(descend(d)) {
      trials.push_back({d, 0});
      const int id = assign(d);
      trials.push_back({d, id});
      if(descend(d)) trials.push_back({d, id});
    }
  }
  double best_score = std::numeric_limits<double>::max();
  Polycube_fit result;
  int it = 0;
  for(const Trial& t : trials) {
    const Polycube_fit f = internal::measure(t.p, mesh, options);
    const double score = f.relative_symmetric_difference +
                         options.distance_weight *
                             (f.mean_distance_mesh_to_polycube + f.mean_distance_polycube_to_mesh) / f.bbox_diagonal;
    if(score < best_score) {
      best_score = score;
      result = f;
      p = t.p;
      it = t.iterations;
    }
  }
  result.iterations = it;
  if(fit) *fit = result;
  return p;
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_FITTING_H
