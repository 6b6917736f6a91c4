// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Texture transfer through a polycube map (ALGORITHM.md section 7, issue 8 items 2 and 3): baking
// a texture of a mesh (an image with per-corner UVs, or any function on the surface) into the
// polycube texture atlas through the inverse of its polycube map, and texture coordinates in that
// atlas for any mesh whose vertices have points on the polycube (the source itself, a target
// through the cross map, a compatible remesh, every morph frame).
#ifndef CGAL_POLYCUBE_CROSS_PARAM_TEXTURE_TRANSFER_H
#define CGAL_POLYCUBE_CROSS_PARAM_TEXTURE_TRANSFER_H

#include <CGAL/Polycube_cross_param/Image_io.h>
#include <CGAL/Polycube_cross_param/Morph_gltf.h>
#include <CGAL/Polycube_cross_param/Polycube_map.h>
#include <CGAL/Polycube_cross_param/Polycube_surface.h>
#include <CGAL/Polycube_cross_param/Polycube_texture_atlas.h>
#include <CGAL/Polycube_cross_param/Procedural_textures.h>
#include <CGAL/Polycube_cross_param/Shape_interpolation.h>
#include <CGAL/Polycube_cross_param/Squarelet_split.h>
#include <CGAL/Polycube_cross_param/Texture_error.h>
#include <CGAL/Polycube_cross_param/Textured_obj_io.h>
#include <CGAL/Polycube_cross_param/internal/Squarelet_soup.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <filesystem>
#include <memory>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief subdivides the grid of a polycube: every cell of length `l` along an axis is cut into
`ceil(l / cell_size)` equal cells, every grid line kept; the same solid with more, more evenly
sized squarelets, so that a texture atlas of tiles of one size gets a more even texel density.

A `Chart_squarelet_locator` (and so `Polycube_map_texturing`) accepts the subdivision of a
polycube map's voxel form in place of the voxel form itself, since every chart plane is still a
grid line.
\param polycube the polycube
\param cell_size the largest cell length wanted, > 0
\return the subdivided polycube
\throws Texture_error `invalid_atlas_options` for a cell size that is not positive or would make
        more than `Polycube::max_cells_per_axis` cells along an axis
*/
inline Polycube subdivide_polycube(const Polycube& polycube, double cell_size)
{
  if(!(cell_size > 0))
    throw Texture_error(Texture_error_code::invalid_atlas_options, "cell size " + std::to_string(cell_size));
  Polycube::Grid_lines lines;
  std::array<std::vector<int>, 3> first; // first refined index of every original cell, and the end
  for(int a = 0; a < 3; ++a) {
    const std::vector<double>& l = polycube.grid_lines(a);
    std::vector<double>& out = lines[static_cast<std::size_t>(a)];
    std::vector<int>& f = first[static_cast<std::size_t>(a)];
    for(std::size_t i = 0; i + 1 < l.size(); ++i) {
      const double len = l[i + 1] - l[i];
      const double n = std::ceil(len / cell_size);
      if(!(n < Polycube::max_cells_per_axis))
        throw Texture_error(Texture_error_code::invalid_atlas_options, "cell size " + std::to_string(cell_size) + " too small");
      const int k = (std::max)(1, static_cast<int>(n));
      f.push_back(static_cast<int>(out.size()));
      for(int j = 0; j < k; ++j)
        out.push_back(j == 0 ? l[i] : l[i] + len * j / k);
    }
    f.push_back(static_cast<int>(out.size()));
    out.push_back(l.back());
  }
  std::vector<Cell> voxels;
  for(const Cell& c : polycube.voxels()) {
    std::array<int, 3> lo, hi;
    for(std::size_t a = 0; a < 3; ++a) {
      lo[a] = first[a][static_cast<std::size_t>(c[a])];
      hi[a] = first[a][static_cast<std::size_t>(c[a]) + 1];
    }
    for(int i = lo[0]; i < hi[0]; ++i)
      for(int j = lo[1]; j < hi[1]; ++j)
        for(int k = lo[2]; k < hi[2]; ++k)
          voxels.push_back(Cell{{i, j, k}});
  }
  return Polycube(std::move(lines), std::move(voxels));
}

/*!
\brief subdivides a polycube (`subdivide_polycube()`) with the smallest cell size that gives at
most a number of squarelets.
\param polycube the polycube
\param max_squarelets the largest number of squarelets wanted
\return the subdivided polycube (the polycube itself when it already has `max_squarelets` or more)
*/
inline Polycube subdivide_polycube_to(const Polycube& polycube, std::size_t max_squarelets)
{
  if(polycube.number_of_squarelets() >= max_squarelets)
    return polycube;
  double extent = 0;
  for(int a = 0; a < 3; ++a)
    extent = (std::max)(extent, polycube.grid_lines(a).back() - polycube.grid_lines(a).front());
  // The squarelet count of a subdivision, from the squarelets of the polycube (each cut into
  // n_u x n_v), without building it.
  const std::vector<internal::Squarelet> squarelets = internal::squarelets(polycube);
  auto count = [&](double h) {
    std::size_t n = 0;
    for(const internal::Squarelet& q : squarelets) {
      std::size_t m = 1;
      for(int a : {(q.axis + 1) % 3, (q.axis + 2) % 3}) {
        const std::vector<double>& l = polycube.grid_lines(a);
        const std::size_t i = static_cast<std::size_t>(q.voxel[static_cast<std::size_t>(a)]);
        m *= static_cast<std::size_t>((std::max)(1.0, std::ceil((l[i + 1] - l[i]) / h)));
      }
      n += m;
    }
    return n;
  };
  // Bisection on the cell size: the squarelet count decreases as the cells grow.
  double lo = extent * 1e-6, hi = extent; // hi gives the polycube itself
  for(int it = 0; it < 50; ++it) {
    const double mid = 0.5 * (lo + hi);
    if(count(mid) <= max_squarelets)
      hi = mid;
    else
      lo = mid;
  }
  return subdivide_polycube(polycube, hi);
}

/*!
\brief Finds the squarelet of the voxel form of a polycube map under a point of one of the map's
charts.

The plane coordinates of a `Polycube_map`'s charts are exactly the grid lines of its voxel form
(`Polycube_map::polycube()`), so a chart point `(u, v)` in the chart's frame
(`chart_frame_axes()`) lies on the squarelet of the chart's normal, on the chart's grid line,
whose cell holds the point. Unlike `Polycube_surface::locate()`, which picks the squarelet of
smallest index on an edge, this keeps a point of a polycube edge on the squarelet of the chart
it was given in, so the three corners of a map triangle land in one plane.

It keeps a pointer to the surface, which must outlive it.
\tparam GeomTraits the kernel of the polycube surface
*/
template <class GeomTraits = Exact_predicates_inexact_constructions_kernel>
class Chart_squarelet_locator
{
public:
  /// The polycube surface type.
  using Surface = Polycube_surface<GeomTraits>;
  /// A squarelet.
  using face_descriptor = typename Surface::face_descriptor;

  /*!
  \brief indexes the squarelets of a surface by plane and cell, and the charts by grid line.
  \param surface the surface of the voxel form of the map
  \param charts the charts of the map (`Polycube_map::image().charts`)
  \throws Texture_error `polycube_mismatch` if a chart's coordinate is not a grid line of the
          surface's polycube along the chart's axis
  */
  Chart_squarelet_locator(const Surface& surface, const std::vector<Polycube_chart_plane>& charts)
    : surface_(&surface)
  {
    const Polycube& pc = surface.polycube();
    for(int a = 0; a < 3; ++a)
      lines_[static_cast<std::size_t>(a)] = pc.grid_lines(a);
    for(face_descriptor f : surface.mesh().faces()) {
      const int a = surface.normal_axis_map()[f], s = surface.normal_sign_map()[f];
      const Cell g = surface.lower_grid_vertex(f);
      squarelets_.emplace(key(a, s, g[a], g[(a + 1) % 3], g[(a + 2) % 3]), f);
    }
    double extent = 0;
    for(const std::vector<double>& l : lines_)
      extent = (std::max)(extent, l.back() - l.front());
    extent_ = extent;
    for(std::size_t c = 0; c < charts.size(); ++c) {
      const Polycube_chart_plane& ch = charts[c];
      const std::vector<double>& l = lines_[static_cast<std::size_t>(ch.axis)];
      std::size_t best = 0;
      for(std::size_t i = 1; i < l.size(); ++i)
        if(std::fabs(l[i] - ch.coordinate) < std::fabs(l[best] - ch.coordinate))
          best = i;
      if(!(std::fabs(l[best] - ch.coordinate) <= 1e-9 * extent))
        throw Texture_error(Texture_error_code::polycube_mismatch,
                            "chart " + std::to_string(c) + " at " + std::to_string(ch.coordinate) +
                              " is on no grid line of axis " + std::to_string(ch.axis));
      charts_.push_back({ch.axis, ch.sign, static_cast<int>(best)});
    }
  }

  /// \return the polycube surface.
  const Surface& surface() const { return *surface_; }

  /// \return the number of charts.
  std::size_t number_of_charts() const { return charts_.size(); }

  /*!
  \brief returns the squarelet of a plane and cell, if the surface has it.
  \param axis the normal axis
  \param sign the normal sign (+1 or -1)
  \param level the grid-line index along `axis`
  \param cu the cell index along axis `(axis + 1) % 3`
  \param cv the cell index along axis `(axis + 2) % 3`
  \return the squarelet, or nothing
  */
  std::optional<face_descriptor> squarelet(int axis, int sign, int level, int cu, int cv) const
  {
    if(cu < 0 || cv < 0)
      return std::nullopt;
    const auto it = squarelets_.find(key(axis, sign, level, cu, cv));
    if(it == squarelets_.end())
      return std::nullopt;
    return it->second;
  }

  /*!
  \brief returns the grid-line index of a chart's plane.
  \param chart a chart index
  \return the index along the chart's axis
  */
  int level(std::size_t chart) const { return charts_.at(chart).level; }

  /*!
  \brief returns the grid lines of one axis.
  \param axis 0, 1 or 2
  \return the coordinates, increasing
  */
  const std::vector<double>& grid_lines(int axis) const { return lines_.at(static_cast<std::size_t>(axis)); }

  /*!
  \brief returns the cell of a coordinate along an axis (clamped into the grid).
  \param axis 0, 1 or 2
  \param x the coordinate
  \return the index `i` with `x` in `[x_i, x_{i+1}]` (the lowest one on a grid line)
  */
  int cell(int axis, double x) const
  {
    const std::vector<double>& l = lines_[static_cast<std::size_t>(axis)];
    const int i = static_cast<int>(std::upper_bound(l.begin(), l.end(), x) - l.begin()) - 1;
    return std::clamp(i, 0, static_cast<int>(l.size()) - 2);
  }

  /*!
  \brief finds the point on a squarelet of a chart's plane at a chart point.
  \param chart a chart index
  \param q the point in the chart's frame (`chart_frame_axes()`)
  \return the point on the polycube: a squarelet of the chart's plane holding `q` (or, for a
          point outside the squarelets of that plane by rounding, the nearest squarelet of the
          neighbouring cells, with `s, t` clamped into [0,1])
  \throws Texture_error `polycube_mismatch` when no squarelet of the plane in the point's cell
          or a neighbouring one is within 1e-6 times the grid's largest extent
  */
  Polycube_point locate(std::size_t chart, const std::array<double, 2>& q) const
  {
    const Chart& c = charts_.at(chart);
    const std::array<int, 2> fa = chart_frame_axes(c.axis, c.sign);
    std::array<double, 3> x{{0, 0, 0}};
    x[static_cast<std::size_t>(fa[0])] = q[0];
    x[static_cast<std::size_t>(fa[1])] = q[1];
    const int u = (c.axis + 1) % 3, v = (c.axis + 2) % 3;
    const double xu = x[static_cast<std::size_t>(u)], xv = x[static_cast<std::size_t>(v)];
    const int cu = cell(u, xu), cv = cell(v, xv);
    std::optional<face_descriptor> best;
    double best_d = std::numeric_limits<double>::infinity();
    int bu = cu, bv = cv;
    for(int du = 0; du <= 2; ++du)
      for(int dv = 0; dv <= 2; ++dv) {
        // The own cell first, then its neighbours.
        const int iu = cu + (du == 0 ? 0 : (du == 1 ? -1 : 1)), iv = cv + (dv == 0 ? 0 : (dv == 1 ? -1 : 1));
        const std::optional<face_descriptor> f = squarelet(c.axis, c.sign, c.level, iu, iv);
        if(!f)
          continue;
        const double d = (std::max)(gap(u, iu, xu), gap(v, iv, xv));
        if(d < best_d) {
          best_d = d;
          best = f;
          bu = iu;
          bv = iv;
        }
      }
    if(!best || best_d > 1e-6 * extent_)
      throw Texture_error(Texture_error_code::polycube_mismatch,
                          "no squarelet of chart " + std::to_string(chart) + " near (" + std::to_string(q[0]) + ", " +
                            std::to_string(q[1]) + ")");
    Polycube_point p;
    p.squarelet = *best;
    p.s = std::clamp(local(u, bu, xu), 0.0, 1.0);
    p.t = std::clamp(local(v, bv, xv), 0.0, 1.0);
    return p;
  }

private:
  struct Chart
  {
    int axis;
    int sign;
    int level;
  };

  static std::uint64_t key(int axis, int sign, int level, int cu, int cv)
  {
    return (std::uint64_t(axis) << 62) | (std::uint64_t(sign > 0 ? 1 : 0) << 61) | (std::uint64_t(level) << 40) |
           (std::uint64_t(cu) << 20) | std::uint64_t(cv);
  }

  double local(int axis, int i, double x) const
  {
    const std::vector<double>& l = lines_[static_cast<std::size_t>(axis)];
    return (x - l[static_cast<std::size_t>(i)]) / (l[static_cast<std::size_t>(i) + 1] - l[static_cast<std::size_t>(i)]);
  }

  // How far x is outside cell i (0 inside).
  double gap(int axis, int i, double x) const
  {
    const std::vector<double>& l = lines_[static_cast<std::size_t>(axis)];
    if(i < 0 || i + 1 >= static_cast<int>(l.size()))
      return std::numeric_limits<double>::infinity();
    return (std::max)({0.0, l[static_cast<std::size_t>(i)] - x, x - l[static_cast<std::size_t>(i) + 1]});
  }

  const Surface* surface_;
  double extent_ = 0;
  std::array<std::vector<double>, 3> lines_;
  std::unordered_map<std::uint64_t, face_descriptor> squarelets_;
  std::vector<Chart> charts_;
};

/*!
\brief The preimage of every interior texel of an atlas on the mesh of a polycube map: the input
face and the barycentric coordinates of the point the texel centre comes from.
*/
struct Atlas_preimages
{
  int tile_size = 0;                              ///< S of the atlas
  std::vector<std::uint32_t> faces;               ///< per texel `(k S + j) S + i` of squarelet `k`: the input face
  std::vector<std::array<double, 3>> barycentric; ///< per texel: barycentric coordinates in that face (its vertex order)
  std::size_t rasterized = 0;   ///< texels whose centre lies in a map triangle (found by scanning the image triangles)
  std::size_t located = 0;      ///< texels covered by no image triangle within 1e-9 (gaps), found by the inverse evaluation
  double seconds = 0;           ///< wall-clock time of the computation
};

/// The number of squarelet edges `layout_on_polycube()` crosses at most to unfold a triangle.
constexpr int Polycube_uv_layout_far_steps = 8;

/*!
\brief Texture coordinates of a triangle mesh whose vertices have points on a polycube: its
triangles in the squarelets' unfolded frames and split along the squarelet edges.
*/
struct Polycube_uv_layout
{
  /// One triangle per mesh triangle, its vertex ids the mesh's vertex indices.
  std::vector<Unfolded_triangle> triangles;
  /// The pieces, each in one squarelet (`Split_triangle::source` is the mesh triangle).
  Squarelet_split split;
  /// Mesh triangles whose vertices' points are more than two squarelet edges apart (thin
  /// squarelets), unfolded through up to `Polycube_uv_layout_far_steps` edges and split.
  std::vector<std::size_t> far;
  /// Mesh triangles that could not be unfolded or split (the triangle covers a polycube corner,
  /// its points are farther apart, or it is too small for the clipping): each is kept whole in
  /// the squarelet of one of its corners, the other corners unfolded into it where possible and
  /// clamped onto it, so its texture there is only approximate.
  std::vector<std::size_t> clamped;
};

/*!
\brief Bakes textures of a mesh into a polycube texture atlas through the inverse of the mesh's
polycube map, and evaluates the map at points of the mesh.

<b>Baking</b> (`preimages()`, `bake()`): every image triangle of the map \f$F\f$ (a refined
triangle in the plane of its chart) is scanned over the texel centres of the squarelets of its
plane that its bounding box meets; a texel centre inside the triangle (barycentric coordinates
\f$\ge -10^{-9}\f$; when several claim it, the one it is deepest inside) gets the barycentric
coordinates, carried to the input face the refined triangle lies in. Texels no image triangle
covers (gaps of an uncertified map) are found by `Polycube_map::locate()`. The colour of a texel
is then a function of its point on the mesh: an image sampled at the interpolated per-corner UVs
(`Uv_image_color`), or any function of the surface. Then the gutters are filled.

<b>Points of the mesh on the polycube</b> (`point_of_vertex()`, `point_of_location()`): the map
is linear on each refined triangle, so a point of an input face is found in the refined triangle
of that face that holds it, and its image is the same barycentric combination of the triangle's
chart coordinates, located on a squarelet of that chart (`Chart_squarelet_locator`).

It keeps pointers to the map and the surface, which must outlive it.
\tparam GeomTraits the kernel of the polycube surface
*/
template <class GeomTraits = Exact_predicates_inexact_constructions_kernel>
class Polycube_map_texturing
{
public:
  /// The polycube surface type.
  using Surface = Polycube_surface<GeomTraits>;
  /// A squarelet.
  using face_descriptor = typename Surface::face_descriptor;

  /*!
  \brief prepares the evaluation of a polycube map.
  \tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map: the mesh the
          map was computed on (the same vertex and face order)
  \param map the polycube map, with a voxel form (`Polycube_map::polycube()`)
  \param surface the surface of `*map.polycube()` (the atlas's surface)
  \param mesh the input mesh of the map
  \throws Texture_error `polycube_mismatch` if the surface's grid lines are not the map's chart
          coordinates, `invalid_location` if the mesh does not have the map's face count
  */
  template <class TriangleMesh>
  Polycube_map_texturing(const Polycube_map& map, const Surface& surface, const TriangleMesh& mesh)
    : map_(&map), locator_(surface, map.image().charts)
  {
    using Point = Exact_predicates_inexact_constructions_kernel::Point_3;
    const auto vpm = get(CGAL::vertex_point, mesh);
    for(auto f : faces(mesh)) {
      const auto h = halfedge(f, mesh);
      std::array<std::array<double, 3>, 3> t;
      const auto a = get(vpm, source(h, mesh)), b = get(vpm, target(h, mesh)), c = get(vpm, target(next(h, mesh), mesh));
      t[0] = {{to_double(a.x()), to_double(a.y()), to_double(a.z())}};
      t[1] = {{to_double(b.x()), to_double(b.y()), to_double(b.z())}};
      t[2] = {{to_double(c.x()), to_double(c.y()), to_double(c.z())}};
      input_faces_.push_back(t);
    }
    const Polycube_map_image& im = map.image();
    refined_of_.assign(input_faces_.size(), {});
    corner_bary_.resize(im.triangles.size());
    for(std::size_t rf = 0; rf < im.triangles.size(); ++rf) {
      const std::size_t of = map.original_face(Polycube_map::Mesh::Face_index(static_cast<Polycube_map::Mesh::size_type>(rf)));
      if(of >= input_faces_.size())
        throw Texture_error(Texture_error_code::invalid_location,
                            "the mesh has " + std::to_string(input_faces_.size()) + " faces, the map names face " +
                              std::to_string(of));
      refined_of_[of].push_back(rf);
      for(std::size_t k = 0; k < 3; ++k) {
        const auto v = Polycube_map::Mesh::Vertex_index(static_cast<Polycube_map::Mesh::size_type>(im.triangles[rf][k]));
        const std::pair<std::size_t, std::array<double, 3>> loc = map.original_location(v);
        if(loc.first == of)
          corner_bary_[rf][k] = loc.second;
        else {
          const Point p = map.refined_mesh().point(v);
          corner_bary_[rf][k] = project({{p.x(), p.y(), p.z()}}, input_faces_[of]);
        }
      }
    }
  }

  /// \return the locator of chart points on the squarelets.
  const Chart_squarelet_locator<GeomTraits>& locator() const { return locator_; }

  /*!
  \brief returns the point on the polycube of a vertex of the input mesh.
  \param v a vertex index of the input mesh
  \return its image under the map
  */
  Polycube_point point_of_vertex(std::size_t v) const
  {
    const Polycube_map_point& p = map_->image_of_original_vertex(v);
    return locator_.locate(p.chart, {{p.chart_point.x(), p.chart_point.y()}});
  }

  /*!
  \brief returns the point on the polycube of a point of the input mesh.
  \param face an input face index
  \param barycentric barycentric coordinates in it (its vertex order from `halfedge(f)`)
  \return its image under the map
  \throws Texture_error `invalid_location` for a face out of range
  */
  Polycube_point point_of_location(std::size_t face, const std::array<double, 3>& barycentric) const
  {
    const std::pair<std::size_t, std::array<double, 2>> q = chart_point_of_location(face, barycentric);
    return locator_.locate(q.first, q.second);
  }

  /*!
  \brief returns the image of a point of the input mesh in the frame of its chart.
  \param face an input face index
  \param barycentric barycentric coordinates in it
  \return the chart and the point in its frame
  \throws Texture_error `invalid_location` for a face out of range
  */
  std::pair<std::size_t, std::array<double, 2>> chart_point_of_location(std::size_t face,
                                                                       const std::array<double, 3>& barycentric) const
  {
    if(face >= refined_of_.size() || refined_of_[face].empty())
      throw Texture_error(Texture_error_code::invalid_location, "face " + std::to_string(face));
    const Polycube_map_image& im = map_->image();
    std::size_t best = refined_of_[face].front();
    std::array<double, 3> best_r{{1.0 / 3, 1.0 / 3, 1.0 / 3}};
    double best_min = -std::numeric_limits<double>::infinity();
    for(std::size_t rf : refined_of_[face]) {
      std::array<double, 3> r;
      if(!solve(corner_bary_[rf], barycentric, r))
        continue;
      const double m = (std::min)({r[0], r[1], r[2]});
      if(m > best_min) {
        best_min = m;
        best = rf;
        best_r = r;
      }
    }
    double sum = 0;
    for(double& x : best_r) {
      x = (std::max)(0.0, x);
      sum += x;
    }
    for(double& x : best_r)
      x = sum > 0 ? x / sum : 1.0 / 3;
    const auto& tc = im.triangle_coordinates[best];
    std::array<double, 2> q{{0, 0}};
    for(std::size_t k = 0; k < 3; ++k)
      for(std::size_t d = 0; d < 2; ++d)
        q[d] += best_r[k] * tc[k][d];
    return {im.triangle_chart[best], q};
  }

  /*!
  \brief computes the preimage on the input mesh of every interior texel of an atlas (see the
  class description).
  \param atlas an atlas on the surface given to the constructor
  \return the preimages
  */
  Atlas_preimages preimages(const Polycube_texture_atlas<GeomTraits>& atlas) const
  {
    const auto t0 = std::chrono::steady_clock::now();
    const Polycube_map_image& im = map_->image();
    const int S = atlas.tile_size();
    const std::size_t per = static_cast<std::size_t>(S) * static_cast<std::size_t>(S);
    const std::size_t n = atlas.surface().number_of_squarelets() * per;
    const std::uint32_t none = (std::numeric_limits<std::uint32_t>::max)();
    std::vector<std::uint32_t> refined(n, none);
    std::vector<std::array<double, 3>> bary(n);
    std::vector<double> depth(n, -std::numeric_limits<double>::infinity());
    const double eps = 1e-9;
    for(std::size_t rf = 0; rf < im.triangles.size(); ++rf) {
      const std::size_t c = im.triangle_chart[rf];
      const Polycube_chart_plane& ch = im.charts[c];
      const int a = ch.axis, u = (a + 1) % 3, v = (a + 2) % 3;
      const std::array<int, 2> fa = chart_frame_axes(a, ch.sign);
      std::array<std::array<double, 2>, 3> P;
      for(std::size_t k = 0; k < 3; ++k) {
        std::array<double, 3> x{{0, 0, 0}};
        x[static_cast<std::size_t>(fa[0])] = im.triangle_coordinates[rf][k][0];
        x[static_cast<std::size_t>(fa[1])] = im.triangle_coordinates[rf][k][1];
        P[k] = {{x[static_cast<std::size_t>(u)], x[static_cast<std::size_t>(v)]}};
      }
      const double det = (P[1][0] - P[0][0]) * (P[2][1] - P[0][1]) - (P[1][1] - P[0][1]) * (P[2][0] - P[0][0]);
      if(!(std::fabs(det) > 0))
        continue;
      const double umin = (std::min)({P[0][0], P[1][0], P[2][0]}), umax = (std::max)({P[0][0], P[1][0], P[2][0]});
      const double vmin = (std::min)({P[0][1], P[1][1], P[2][1]}), vmax = (std::max)({P[0][1], P[1][1], P[2][1]});
      const std::vector<double>& Lu = locator_.grid_lines(u);
      const std::vector<double>& Lv = locator_.grid_lines(v);
      const int level = locator_.level(c);
      for(int cu = locator_.cell(u, umin), cu1 = locator_.cell(u, umax); cu <= cu1; ++cu)
        for(int cv = locator_.cell(v, vmin), cv1 = locator_.cell(v, vmax); cv <= cv1; ++cv) {
          const std::optional<face_descriptor> f = locator_.squarelet(a, ch.sign, level, cu, cv);
          if(!f)
            continue;
          const double u0 = Lu[static_cast<std::size_t>(cu)], wu = Lu[static_cast<std::size_t>(cu) + 1] - u0;
          const double v0 = Lv[static_cast<std::size_t>(cv)], wv = Lv[static_cast<std::size_t>(cv) + 1] - v0;
          const int i0 = (std::max)(0, static_cast<int>(std::ceil((umin - u0) / wu * S - 0.5)));
          const int i1 = (std::min)(S - 1, static_cast<int>(std::floor((umax - u0) / wu * S - 0.5)));
          const int j0 = (std::max)(0, static_cast<int>(std::ceil((vmin - v0) / wv * S - 0.5)));
          const int j1 = (std::min)(S - 1, static_cast<int>(std::floor((vmax - v0) / wv * S - 0.5)));
          const std::size_t base = static_cast<std::size_t>(*f) * per;
          for(int j = j0; j <= j1; ++j) {
            const double y = v0 + (j + 0.5) / S * wv;
            for(int i = i0; i <= i1; ++i) {
              const double x = u0 + (i + 0.5) / S * wu;
              const double b1 = ((x - P[0][0]) * (P[2][1] - P[0][1]) - (y - P[0][1]) * (P[2][0] - P[0][0])) / det;
              const double b2 = ((P[1][0] - P[0][0]) * (y - P[0][1]) - (P[1][1] - P[0][1]) * (x - P[0][0])) / det;
              const double b0 = 1 - b1 - b2;
              const double m = (std::min)({b0, b1, b2});
              const std::size_t idx = base + static_cast<std::size_t>(j) * static_cast<std::size_t>(S) + static_cast<std::size_t>(i);
              if(m >= -eps && m > depth[idx]) {
                depth[idx] = m;
                refined[idx] = static_cast<std::uint32_t>(rf);
                bary[idx] = {{b0, b1, b2}};
              }
            }
          }
        }
    }
    Atlas_preimages out;
    out.tile_size = S;
    out.faces.assign(n, 0);
    out.barycentric.assign(n, {{1.0 / 3, 1.0 / 3, 1.0 / 3}});
    for(face_descriptor f : atlas.surface().mesh().faces())
      for(int j = 0; j < S; ++j)
        for(int i = 0; i < S; ++i) {
          const std::size_t idx =
            static_cast<std::size_t>(f) * per + static_cast<std::size_t>(j) * static_cast<std::size_t>(S) + static_cast<std::size_t>(i);
          if(refined[idx] != none) {
            const std::size_t rf = refined[idx];
            const std::size_t of =
              map_->original_face(Polycube_map::Mesh::Face_index(static_cast<Polycube_map::Mesh::size_type>(rf)));
            std::array<double, 3> ob{{0, 0, 0}};
            for(std::size_t k = 0; k < 3; ++k)
              for(std::size_t d = 0; d < 3; ++d)
                ob[d] += bary[idx][k] * corner_bary_[rf][k][d];
            out.faces[idx] = static_cast<std::uint32_t>(of);
            out.barycentric[idx] = clamp_bary(ob);
            ++out.rasterized;
          } else {
            const auto p = atlas.position(f, (i + 0.5) / S, (j + 0.5) / S);
            const Polycube_map_location loc =
              map_->locate(Polycube_map::Point_3(to_double(p.x()), to_double(p.y()), to_double(p.z())));
            out.faces[idx] = static_cast<std::uint32_t>(loc.original_face);
            out.barycentric[idx] = clamp_bary(loc.original_barycentric);
            ++out.located;
          }
        }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  }

  /*!
  \brief bakes a function of the input surface into every interior texel of an atlas, then fills
  the gutters.
  \tparam SurfaceColor a callable `Color(std::size_t face, const std::array<double, 3>& barycentric)`
  \param atlas an atlas on the surface given to the constructor
  \param pre the preimages of its texels (`preimages(atlas)`)
  \param colour the colour at a point of the input mesh (face index, barycentric coordinates in
         its vertex order from `halfedge(f)`)
  \throws Texture_error `invalid_atlas_options` if `pre` was computed for another tile size
  */
  template <class SurfaceColor>
  void bake(Polycube_texture_atlas<GeomTraits>& atlas, const Atlas_preimages& pre, const SurfaceColor& colour) const
  {
    const int S = atlas.tile_size();
    const std::size_t per = static_cast<std::size_t>(S) * static_cast<std::size_t>(S);
    if(pre.tile_size != S || pre.faces.size() != atlas.surface().number_of_squarelets() * per)
      throw Texture_error(Texture_error_code::invalid_atlas_options,
                          "preimages of tiles of " + std::to_string(pre.tile_size) + " texels for tiles of " +
                            std::to_string(S));
    Image& image = atlas.image();
    for(face_descriptor f : atlas.surface().mesh().faces())
      for(int j = 0; j < S; ++j)
        for(int i = 0; i < S; ++i) {
          const std::size_t idx =
            static_cast<std::size_t>(f) * per + static_cast<std::size_t>(j) * static_cast<std::size_t>(S) + static_cast<std::size_t>(i);
          const Color c = colour(static_cast<std::size_t>(pre.faces[idx]), pre.barycentric[idx]);
          const std::array<int, 2> p = atlas.texel_pixel(f, i, j);
          for(int k = 0; k < 3; ++k)
            image(p[0], p[1], k) = to_byte(c[static_cast<std::size_t>(k)]);
        }
    atlas.fill_gutters();
  }

  /*!
  \brief bakes a function of the input surface into an atlas (`preimages()` then `bake()`).
  \tparam SurfaceColor a callable `Color(std::size_t face, const std::array<double, 3>& barycentric)`
  \param atlas an atlas on the surface given to the constructor
  \param colour the colour at a point of the input mesh
  \return the preimages used (to bake other functions into atlases of the same layout)
  */
  template <class SurfaceColor>
  Atlas_preimages bake(Polycube_texture_atlas<GeomTraits>& atlas, const SurfaceColor& colour) const
  {
    Atlas_preimages pre = preimages(atlas);
    bake(atlas, pre, colour);
    return pre;
  }

private:
  static std::array<double, 3> clamp_bary(std::array<double, 3> b)
  {
    double sum = 0;
    for(double& x : b) {
      x = (std::max)(0.0, x);
      sum += x;
    }
    for(double& x : b)
      x = sum > 0 ? x / sum : 1.0 / 3;
    return b;
  }

  // Barycentric coordinates of p projected onto the plane of triangle t.
  static std::array<double, 3> project(const std::array<double, 3>& p, const std::array<std::array<double, 3>, 3>& t)
  {
    auto sub = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
      return std::array<double, 3>{{a[0] - b[0], a[1] - b[1], a[2] - b[2]}};
    };
    auto cross = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
      return std::array<double, 3>{{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
    };
    auto dot = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
      return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    };
    const std::array<double, 3> n = cross(sub(t[1], t[0]), sub(t[2], t[0]));
    const double nn = dot(n, n);
    if(!(nn > 0))
      return {{1.0 / 3, 1.0 / 3, 1.0 / 3}};
    std::array<double, 3> b{{dot(cross(sub(t[1], p), sub(t[2], p)), n) / nn, dot(cross(sub(t[2], p), sub(t[0], p)), n) / nn, 0}};
    b[2] = 1 - b[0] - b[1];
    return b;
  }

  // Solves sum_k r_k M[k] = b (M[k] the input barycentric coordinates of corner k).
  static bool solve(const std::array<std::array<double, 3>, 3>& M, const std::array<double, 3>& b, std::array<double, 3>& r)
  {
    // Columns M[0], M[1], M[2]; Cramer's rule on the 3x3 system.
    auto det3 = [](const std::array<double, 3>& c0, const std::array<double, 3>& c1, const std::array<double, 3>& c2) {
      return c0[0] * (c1[1] * c2[2] - c1[2] * c2[1]) - c1[0] * (c0[1] * c2[2] - c0[2] * c2[1]) +
             c2[0] * (c0[1] * c1[2] - c0[2] * c1[1]);
    };
    const double d = det3(M[0], M[1], M[2]);
    if(!(std::fabs(d) > 1e-300))
      return false;
    r = {{det3(b, M[1], M[2]) / d, det3(M[0], b, M[2]) / d, det3(M[0], M[1], b) / d}};
    return true;
  }

  const Polycube_map* map_;
  Chart_squarelet_locator<GeomTraits> locator_;
  std::vector<std::array<std::array<double, 3>, 3>> input_faces_;
  std::vector<std::vector<std::size_t>> refined_of_;
  std::vector<std::array<std::array<double, 3>, 3>> corner_bary_;
};

/*!
\brief The colour of a mesh textured by an image with per-corner texture coordinates: the image
sampled bilinearly at the interpolated UVs (repeated outside [0,1], as OpenGL's `REPEAT`).

Use it as the colour of `Polycube_map_texturing::bake()` to bake a textured source (for example
`spot_textured.obj` with `spot_texture.png`) into the polycube atlas.
*/
class Uv_image_color
{
public:
  /*!
  \brief matches the faces of a mesh with those of a textured mesh read from the same file.
  \tparam TriangleMesh a model of `FaceListGraph`: the mesh the polycube map was computed on,
          with the textured mesh's vertex and face order (e.g. `make_surface_mesh(textured)`)
  \param mesh the mesh
  \param textured the same mesh with per-corner UVs
  \param image the texture image
  \throws Texture_error `invalid_location` if the two meshes differ (face count, or a face with
          other vertices) or a corner has no UV, `invalid_image` for an empty image
  */
  template <class TriangleMesh>
  Uv_image_color(const TriangleMesh& mesh, const Textured_mesh& textured, Image image) : image_(std::move(image))
  {
    if(!image_.is_valid() || image_.empty())
      throw Texture_error(Texture_error_code::invalid_image, "empty texture image");
    if(textured.triangles.size() != num_faces(mesh) || textured.uv_triangles.size() != textured.triangles.size())
      throw Texture_error(Texture_error_code::invalid_location,
                          std::to_string(num_faces(mesh)) + " faces and " + std::to_string(textured.triangles.size()) +
                            " textured triangles");
    const auto vim = get(CGAL::vertex_index, mesh);
    std::size_t k = 0;
    for(auto f : faces(mesh)) {
      const auto h = halfedge(f, mesh);
      const std::array<std::size_t, 3> w{{static_cast<std::size_t>(get(vim, source(h, mesh))),
                                          static_cast<std::size_t>(get(vim, target(h, mesh))),
                                          static_cast<std::size_t>(get(vim, target(next(h, mesh), mesh)))}};
      const std::array<std::size_t, 3>& t = textured.triangles[k];
      int shift = -1;
      for(int r = 0; r < 3 && shift < 0; ++r)
        if(t[static_cast<std::size_t>(r)] == w[0] && t[static_cast<std::size_t>((r + 1) % 3)] == w[1] &&
           t[static_cast<std::size_t>((r + 2) % 3)] == w[2])
          shift = r;
      if(shift < 0)
        throw Texture_error(Texture_error_code::invalid_location, "face " + std::to_string(k) + " has other vertices in the textured mesh");
      std::array<std::array<double, 2>, 3> uv;
      for(std::size_t c = 0; c < 3; ++c) {
        const std::size_t ti = textured.uv_triangles[k][(c + static_cast<std::size_t>(shift)) % 3];
        if(ti >= textured.uvs.size())
          throw Texture_error(Texture_error_code::invalid_location, "face " + std::to_string(k) + " has a corner without texture coordinates");
        uv[c] = textured.uvs[ti];
      }
      uvs_.push_back(uv);
      ++k;
    }
  }

  /// \return the texture image.
  const Image& image() const { return image_; }

  /*!
  \brief returns the texture coordinates at a point of the mesh.
  \param face a face index
  \param b barycentric coordinates in its vertex order from `halfedge(f)`
  \return the interpolated `(u, v)`
  */
  std::array<double, 2> uv(std::size_t face, const std::array<double, 3>& b) const
  {
    const auto& t = uvs_.at(face);
    return {{b[0] * t[0][0] + b[1] * t[1][0] + b[2] * t[2][0], b[0] * t[0][1] + b[1] * t[1][1] + b[2] * t[2][1]}};
  }

  /*!
  \brief returns the colour at a point of the mesh.
  \param face a face index
  \param b barycentric coordinates in its vertex order from `halfedge(f)`
  \return the image's colour at the interpolated UVs (grey images give three equal channels)
  */
  Color operator()(std::size_t face, const std::array<double, 3>& b) const
  {
    std::array<double, 2> t = uv(face, b);
    for(double& x : t)
      if(x < 0 || x > 1)
        x -= std::floor(x);
    const std::array<double, 4> c = sample_uv(image_, t[0], t[1]);
    if(image_.channels <= 2)
      return {{c[0], c[0], c[0]}};
    return {{c[0], c[1], c[2]}};
  }

private:
  Image image_;
  std::vector<std::array<std::array<double, 2>, 3>> uvs_;
};

/*!
\brief builds a `CGAL::Surface_mesh` with the vertices and triangles of a textured mesh, in their
order (so face `k` is triangle `k`, as `Uv_image_color` needs).
\param textured the textured mesh
\return the mesh
\throws Texture_error `cannot_read_mesh` if a triangle cannot be added (a non-manifold or
        inconsistently oriented triangle set)
*/
inline Surface_mesh<Exact_predicates_inexact_constructions_kernel::Point_3> make_surface_mesh(const Textured_mesh& textured)
{
  using Point = Exact_predicates_inexact_constructions_kernel::Point_3;
  Surface_mesh<Point> m;
  std::vector<Surface_mesh<Point>::Vertex_index> vs;
  for(const std::array<double, 3>& p : textured.positions)
    vs.push_back(m.add_vertex(Point(p[0], p[1], p[2])));
  for(std::size_t f = 0; f < textured.triangles.size(); ++f) {
    const auto& t = textured.triangles[f];
    for(std::size_t v : t)
      if(v >= vs.size())
        throw Texture_error(Texture_error_code::cannot_read_mesh, "triangle " + std::to_string(f) + " names a missing vertex");
    if(m.add_face(vs[t[0]], vs[t[1]], vs[t[2]]) == Surface_mesh<Point>::null_face())
      throw Texture_error(Texture_error_code::cannot_read_mesh, "triangle " + std::to_string(f) + " cannot be added (non-manifold)");
  }
  return m;
}

/// \cond SKIP_IN_MANUAL
namespace internal {

// Corners of a triangle in the extended frame of squarelet `ref`, reached breadth-first through
// at most `max_steps` squarelet edges (the first, shortest path to each squarelet); nothing when
// a corner's squarelet is not reached, or is reached by two shortest paths with different frames
// (around a polycube corner).
template <class GeomTraits>
std::optional<std::array<Vec2, 3>> unfold_far(const Squarelet_frames<GeomTraits>& frames, SM_Face_index ref,
                                              const std::array<Polycube_point, 3>& q, int max_steps)
{
  struct Reach
  {
    Iso2 frame;
    int depth;
    bool ambiguous;
  };
  std::unordered_map<std::size_t, Reach> reach;
  std::vector<std::size_t> queue{static_cast<std::size_t>(ref)};
  reach.emplace(static_cast<std::size_t>(ref), Reach{Iso2(), 0, false});
  // The largest depth of the corners' squarelets once all are reached, else -1.
  auto needed_depth = [&] {
    int d = 0;
    for(const Polycube_point& p : q) {
      auto it = reach.find(static_cast<std::size_t>(p.squarelet));
      if(it == reach.end())
        return -1;
      d = (std::max)(d, it->second.depth);
    }
    return d;
  };
  for(std::size_t head = 0; head < queue.size(); ++head) {
    const std::size_t f = queue[head];
    const Reach here = reach.at(f);
    if(here.depth >= max_steps)
      continue;
    // Once every corner is reached, the squarelets one step short of the deepest corner are the
    // last to expand (every shortest path to a corner is then seen, for the ambiguity test).
    const int needed = needed_depth();
    if(needed >= 0 && here.depth >= needed)
      break;
    for(int side = 0; side < 4; ++side) {
      const Side_map& sm = frames.side(SM_Face_index(static_cast<SM_Face_index::size_type>(f)), side);
      const std::size_t g = static_cast<std::size_t>(sm.neighbour);
      const Iso2 t = then_cross(here.frame, sm);
      auto it = reach.find(g);
      if(it == reach.end()) {
        reach.emplace(g, Reach{t, here.depth + 1, here.ambiguous});
        queue.push_back(g);
      } else if(it->second.depth == here.depth + 1 && !it->second.frame.same(t, 1e-9))
        it->second.ambiguous = true;
    }
  }
  std::array<Vec2, 3> out;
  for(std::size_t k = 0; k < 3; ++k) {
    auto it = reach.find(static_cast<std::size_t>(q[k].squarelet));
    if(it == reach.end() || it->second.ambiguous)
      return std::nullopt;
    // The inverse of the isometry: R^T (p - c).
    const Iso2& T = it->second.frame;
    const double x = q[k].s - T.c[0], y = q[k].t - T.c[1];
    out[k] = {{T.r[0][0] * x + T.r[1][0] * y, T.r[0][1] * x + T.r[1][1] * y}};
  }
  return out;
}

} // namespace internal
/// \endcond

/*!
\brief lays out a triangle mesh on the polycube atlas: every triangle between the points of its
vertices, unfolded (`Squarelet_unfolder::unfold_triangle()`, or breadth-first through up to
`Polycube_uv_layout_far_steps` squarelet edges when the points are farther apart, e.g. across
thin squarelets) and split along the squarelet edges; triangles for which that fails are clamped
into one squarelet (`Polycube_uv_layout::clamped`).
\tparam GeomTraits the kernel of the polycube surface
\param unfolder the unfolder of the polycube surface
\param triangles the mesh triangles (vertex indices, counterclockwise seen from outside)
\param points the point on the polycube of every vertex
\return the layout; with `make_textured_mesh()` (positions of the mesh's vertices) it gives the
        textured mesh
\throws Texture_error `invalid_triangle` for a vertex index without a point
*/
template <class GeomTraits>
Polycube_uv_layout layout_on_polycube(const Squarelet_unfolder<GeomTraits>& unfolder,
                                      const std::vector<std::array<std::size_t, 3>>& triangles,
                                      const std::vector<Polycube_point>& points)
{
  Polycube_uv_layout out;
  const internal::Squarelet_frames<GeomTraits> frames(unfolder.surface());
  double extent = 0;
  for(int a = 0; a < 3; ++a)
    extent = (std::max)(extent, unfolder.surface().polycube().grid_lines(a).back() -
                                  unfolder.surface().polycube().grid_lines(a).front());
  // Splits one triangle and checks that every piece corner at a mesh vertex is that vertex's
  // point (the walk over the cells found the squarelets the unfolding meant).
  auto splits_true = [&](const Unfolded_triangle& ut, const std::array<Polycube_point, 3>& q) {
    const Squarelet_split one = unfolder.split({ut});
    for(const Split_triangle& st : one.triangles)
      for(std::size_t k = 0; k < 3; ++k) {
        const Split_vertex& sv = one.vertices[st.vertices[k]];
        if(sv.source_vertex == (std::numeric_limits<std::size_t>::max)())
          continue;
        const std::array<double, 3> a = frames.position(st.corners[k].squarelet, st.corners[k].s, st.corners[k].t);
        bool near = false;
        for(std::size_t c = 0; c < 3 && !near; ++c) {
          if(ut.vertices[c] != sv.source_vertex)
            continue;
          const std::array<double, 3> b = frames.position(q[c].squarelet, q[c].s, q[c].t);
          near = std::fabs(a[0] - b[0]) + std::fabs(a[1] - b[1]) + std::fabs(a[2] - b[2]) <= 1e-7 * extent;
        }
        if(!near)
          return false;
      }
    return true;
  };
  std::vector<std::size_t> good;
  std::vector<Unfolded_triangle> good_soup;
  out.triangles.resize(triangles.size());
  for(std::size_t t = 0; t < triangles.size(); ++t) {
    std::array<Polycube_point, 3> q;
    for(std::size_t k = 0; k < 3; ++k) {
      if(triangles[t][k] >= points.size())
        throw Texture_error(Texture_error_code::invalid_triangle, "triangle " + std::to_string(t) + " names a vertex without a point");
      q[k] = points[triangles[t][k]];
    }
    bool ok = false;
    try {
      Unfolded_triangle ut = unfolder.unfold_triangle(triangles[t], q);
      out.triangles[t] = ut;
      ok = splits_true(ut, q);
    } catch(const Texture_error&) {
      ok = false;
    }
    if(!ok) {
      // Farther apart: unfold breadth-first, from the corner giving the smallest perimeter.
      double best_perimeter = std::numeric_limits<double>::infinity();
      for(std::size_t r = 0; r < 3; ++r) {
        const std::optional<std::array<internal::Vec2, 3>> c =
          internal::unfold_far(frames, q[r].squarelet, q, Polycube_uv_layout_far_steps);
        if(!c)
          continue;
        Unfolded_triangle ut;
        ut.vertices = triangles[t];
        ut.reference = q[r].squarelet;
        ut.corners = *c;
        double per = 0;
        for(std::size_t k = 0; k < 3; ++k)
          per += std::hypot(ut.corners[k][0] - ut.corners[(k + 1) % 3][0], ut.corners[k][1] - ut.corners[(k + 1) % 3][1]);
        if(per >= best_perimeter)
          continue;
        try {
          if(splits_true(ut, q)) {
            out.triangles[t] = ut;
            best_perimeter = per;
            ok = true;
          }
        } catch(const Texture_error&) {
        }
      }
      if(ok)
        out.far.push_back(t);
    }
    if(ok) {
      good.push_back(t);
      good_soup.push_back(out.triangles[t]);
    } else {
      // Clamped into the squarelet of the corner from which most others unfold.
      std::size_t ref = 0;
      int best = -1;
      std::array<std::array<double, 2>, 3> corners{};
      for(std::size_t r = 0; r < 3; ++r) {
        int n = 0;
        std::array<std::array<double, 2>, 3> c;
        for(std::size_t k = 0; k < 3; ++k) {
          try {
            c[k] = unfolder.unfold_point(q[r].squarelet, q[k]);
            ++n;
          } catch(const Texture_error&) {
            c[k] = {{q[r].s, q[r].t}};
          }
        }
        if(n > best) {
          best = n;
          ref = r;
          corners = c;
        }
      }
      Unfolded_triangle ut;
      ut.vertices = triangles[t];
      ut.reference = q[ref].squarelet;
      for(std::size_t k = 0; k < 3; ++k)
        ut.corners[k] = {{std::clamp(corners[k][0], 0.0, 1.0), std::clamp(corners[k][1], 0.0, 1.0)}};
      out.triangles[t] = ut;
      out.clamped.push_back(t);
    }
  }
  out.split = unfolder.split(good_soup);
  for(Split_vertex& v : out.split.vertices)
    v.triangle = good[v.triangle];
  for(Split_triangle& st : out.split.triangles)
    st.source = good[st.source];
  // The clamped triangles, whole, with their original vertices.
  std::unordered_map<std::size_t, std::size_t> of_source;
  for(std::size_t i = 0; i < out.split.vertices.size(); ++i)
    if(out.split.vertices[i].source_vertex != (std::numeric_limits<std::size_t>::max)())
      of_source.emplace(out.split.vertices[i].source_vertex, i);
  for(std::size_t t : out.clamped) {
    const Unfolded_triangle& ut = out.triangles[t];
    Split_triangle st;
    st.source = t;
    st.squarelet = ut.reference;
    for(std::size_t k = 0; k < 3; ++k) {
      auto it = of_source.find(ut.vertices[k]);
      if(it == of_source.end()) {
        Split_vertex sv;
        sv.source_vertex = ut.vertices[k];
        sv.triangle = t;
        sv.barycentric = {{0, 0, 0}};
        sv.barycentric[k] = 1;
        out.split.vertices.push_back(sv);
        it = of_source.emplace(ut.vertices[k], out.split.vertices.size() - 1).first;
      }
      st.vertices[k] = it->second;
      st.corners[k].squarelet = ut.reference;
      st.corners[k].s = ut.corners[k][0];
      st.corners[k].t = ut.corners[k][1];
    }
    out.split.triangles.push_back(st);
  }
  return out;
}

/*!
\brief finds the texture coordinates a laid-out mesh has at a point of one of its triangles:
the piece of that triangle containing the point, and the interpolation of the piece's corners'
texture coordinates there (what a renderer of the textured mesh shows at that point).
\tparam GeomTraits the kernel of the polycube surface
\param layout the layout of the mesh (`layout_on_polycube()`)
\param atlas the atlas the texture coordinates are in
\param triangle the mesh triangle (an index into `layout.triangles`)
\param barycentric the point's barycentric coordinates in that triangle, in the order of its
       vertices (`Unfolded_triangle::vertices`, e.g. the order of `index_triangles()`)
\return the texture coordinates; empty when no piece of the triangle contains the point within
        1e-9 in barycentric coordinates
*/
template <class GeomTraits>
std::optional<std::array<double, 2>> uv_at(const Polycube_uv_layout& layout, const Polycube_texture_atlas<GeomTraits>& atlas,
                                           std::size_t triangle, const std::array<double, 3>& barycentric)
{
  if(triangle >= layout.triangles.size())
    return std::nullopt;
  const std::array<std::size_t, 3>& ids = layout.triangles[triangle].vertices;
  // Barycentric coordinates of a split vertex in `triangle` (a shared vertex may be recorded on a
  // neighbouring triangle: its weights are moved to the same vertex ids here).
  auto in_triangle = [&](const Split_vertex& sv, std::array<double, 3>& b) {
    b = {{0, 0, 0}};
    if(sv.source_vertex != (std::numeric_limits<std::size_t>::max)()) {
      for(std::size_t k = 0; k < 3; ++k)
        if(ids[k] == sv.source_vertex) {
          b[k] = 1;
          return true;
        }
      return false;
    }
    if(sv.triangle >= layout.triangles.size())
      return false;
    const std::array<std::size_t, 3>& other = layout.triangles[sv.triangle].vertices;
    for(std::size_t j = 0; j < 3; ++j) {
      if(std::fabs(sv.barycentric[j]) <= 1e-12)
        continue;
      std::size_t k = 0;
      while(k < 3 && ids[k] != other[j])
        ++k;
      if(k == 3)
        return false;
      b[k] += sv.barycentric[j];
    }
    return true;
  };
  double best = -std::numeric_limits<double>::infinity();
  std::array<double, 2> uv{{0, 0}};
  for(const Split_triangle& st : layout.split.triangles) {
    if(st.source != triangle)
      continue;
    std::array<std::array<double, 3>, 3> c;
    bool known = true;
    for(std::size_t k = 0; k < 3 && known; ++k)
      known = in_triangle(layout.split.vertices.at(st.vertices[k]), c[k]);
    if(!known)
      continue;
    // The point's barycentric coordinates in the piece, in the plane of (b1, b2).
    const double x1 = c[1][1] - c[0][1], y1 = c[1][2] - c[0][2], x2 = c[2][1] - c[0][1], y2 = c[2][2] - c[0][2];
    const double px = barycentric[1] - c[0][1], py = barycentric[2] - c[0][2];
    const double det = x1 * y2 - x2 * y1;
    if(std::fabs(det) <= 1e-300)
      continue;
    const double l1 = (px * y2 - x2 * py) / det, l2 = (x1 * py - px * y1) / det, l0 = 1 - l1 - l2;
    const double worst = (std::min)({l0, l1, l2});
    if(worst <= best)
      continue;
    best = worst;
    const std::array<double, 2> a = atlas.uv(st.corners[0]), b = atlas.uv(st.corners[1]), d = atlas.uv(st.corners[2]);
    uv = {{l0 * a[0] + l1 * b[0] + l2 * d[0], l0 * a[1] + l1 * b[1] + l2 * d[1]}};
  }
  if(best < -1e-9)
    return std::nullopt;
  return uv;
}

/*!
\brief makes the texture of a textured morph (`write_morph_glb()` with a `Morph_texture`) from the
layout of the morph's mesh on the polycube atlas: one textured vertex per split vertex and
squarelet (a vertex on a squarelet edge gets one per tile), following the morph as the
barycentric combination of its mesh triangle's vertices.
\tparam GeomTraits the kernel of the polycube surface
\param layout the layout of the morph's mesh (`layout_on_polycube()`; its vertex ids the morph's vertex indices)
\param atlas the atlas (its image is copied into the texture)
\return the texture
*/
template <class GeomTraits>
Morph_texture make_morph_texture(const Polycube_uv_layout& layout, const Polycube_texture_atlas<GeomTraits>& atlas)
{
  Morph_texture out;
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> id;
  for(const Split_triangle& st : layout.split.triangles) {
    Index_triangle t;
    for(std::size_t k = 0; k < 3; ++k) {
      const std::size_t sv = st.vertices[k];
      const auto key = std::make_pair(sv, static_cast<std::size_t>(st.corners[k].squarelet));
      auto it = id.find(key);
      if(it == id.end()) {
        const Split_vertex& v = layout.split.vertices.at(sv);
        out.vertex_sources.push_back(layout.triangles.at(v.triangle).vertices);
        out.vertex_weights.push_back(v.barycentric);
        out.uvs.push_back(atlas.uv(st.corners[k]));
        it = id.emplace(key, out.uvs.size() - 1).first;
      }
      t[k] = it->second;
    }
    out.triangles.push_back(t);
  }
  out.image = atlas.image();
  return out;
}

/*!
\brief The texture a source mesh file brings: the OBJ's per-corner texture coordinates and the
image they index (`read_source_texture()`).
*/
struct Source_texture
{
  /// The OBJ's vertices, triangles and per-corner UVs (empty when the file is not an OBJ).
  Textured_mesh textured;
  /// Every triangle of `textured` has three valid texture coordinates.
  bool has_uvs = false;
  /// The image of the UVs: the one given, else the MTL's `map_Kd` (a path); "" when there is none.
  std::string image_file;

  /// \return whether the source has an image texture (UVs and an image).
  bool has_image() const { return has_uvs && !image_file.empty(); }
};

/*!
\brief reads the texture of a source mesh file: for an OBJ, its per-corner texture coordinates
(`read_textured_obj()`; the MTL named by `mtllib`, else the MTL of the same stem beside it) and
the image of its material; nothing for other formats.
\param mesh_file the source mesh file
\param image_file an image to use instead of the MTL's `map_Kd` ("" for the MTL's)
\return the texture; `has_image()` false when the file brings none
\throws Texture_error `cannot_read_mesh` for an OBJ line that cannot be read,
        `invalid_location` when `image_file` is given but the mesh has no UVs on every corner
*/
inline Source_texture read_source_texture(const std::string& mesh_file, const std::string& image_file = "")
{
  namespace fs = std::filesystem;
  Source_texture out;
  const std::string ext = fs::path(mesh_file).extension().string();
  if(ext == ".obj" || ext == ".OBJ") {
    const fs::path mtl = fs::path(mesh_file).replace_extension(".mtl");
    const bool beside = fs::exists(mtl);
    out.textured = read_textured_obj(mesh_file, beside ? mtl.string() : std::string());
    out.has_uvs = !out.textured.uvs.empty() && out.textured.uv_triangles.size() == out.textured.triangles.size();
    for(const auto& t : out.textured.uv_triangles)
      for(std::size_t i : t)
        out.has_uvs = out.has_uvs && i < out.textured.uvs.size();
    if(out.has_uvs && !out.textured.texture.empty())
      out.image_file = (fs::path(out.textured.material_file).parent_path() / out.textured.texture).string();
  }
  if(!image_file.empty()) {
    if(!out.has_uvs)
      throw Texture_error(Texture_error_code::invalid_location,
                          "the image " + image_file + " needs a source OBJ with texture coordinates (vt) on every corner; " +
                              mesh_file + " has none");
    out.image_file = image_file;
  }
  return out;
}

/*!
\brief The colour of a point of a mesh given by a function of its position: the adaptor of a
procedural texture of space (`Checkerboard_3d`, `Position_color`) to
`Polycube_map_texturing::bake()`, which asks for colours at a face and barycentric coordinates.
\tparam PointColor a callable `Color(const Point_3&)` (`Point_3` of
        `Exact_predicates_inexact_constructions_kernel`)
*/
template <class PointColor>
class Surface_point_color
{
public:
  /// The point type.
  using Point_3 = Exact_predicates_inexact_constructions_kernel::Point_3;

  /*!
  \brief records the triangles and vertex positions of a mesh.
  \tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
  \param mesh the mesh (its faces in the order of `faces(mesh)`, corners from `halfedge(f)`)
  \param colour the function of position
  */
  template <class TriangleMesh>
  Surface_point_color(const TriangleMesh& mesh, PointColor colour)
    : triangles_(index_triangles(mesh)), colour_(std::move(colour))
  {
    for(const auto& p : vertex_points(mesh))
      points_.emplace_back(to_double(p.x()), to_double(p.y()), to_double(p.z()));
  }

  /*!
  \brief returns the colour at a point of the mesh.
  \param face a face index
  \param b barycentric coordinates in it
  \return the colour of its position
  */
  Color operator()(std::size_t face, const std::array<double, 3>& b) const
  {
    const Index_triangle& t = triangles_.at(face);
    const Point_3 &p = points_[t[0]], &q = points_[t[1]], &r = points_[t[2]];
    return colour_(Point_3(b[0] * p.x() + b[1] * q.x() + b[2] * r.x(), b[0] * p.y() + b[1] * q.y() + b[2] * r.y(),
                           b[0] * p.z() + b[1] * q.z() + b[2] * r.z()));
  }

private:
  std::vector<Index_triangle> triangles_;
  std::vector<Point_3> points_;
  PointColor colour_;
};

/*!
\brief returns the procedural texture used when a source has none: a 3D checkerboard whose cubes
have side `diagonal / cells` (the mesh's bounding-box diagonal), aligned with its bounding box.
\tparam Mesh a model of `VertexListGraph` with an internal vertex point map
\param mesh the mesh
\param cells the number of cubes along the diagonal (at least 1)
\return the checkerboard
*/
template <class Mesh>
Checkerboard_3d checkerboard_of(const Mesh& mesh, int cells)
{
  double lo[3] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  double hi[3] = {-lo[0], -lo[0], -lo[0]};
  for(const auto& p : vertex_points(mesh)) {
    const double x[3] = {to_double(p.x()), to_double(p.y()), to_double(p.z())};
    for(int a = 0; a < 3; ++a) {
      lo[a] = (std::min)(lo[a], x[a]);
      hi[a] = (std::max)(hi[a], x[a]);
    }
  }
  const double diag = std::sqrt(CGAL::square(hi[0] - lo[0]) + CGAL::square(hi[1] - lo[1]) + CGAL::square(hi[2] - lo[2]));
  Checkerboard_3d checker;
  checker.cell_size = (diag > 0 ? diag : 1.0) / (std::max)(cells, 1);
  checker.origin = {{lo[0], lo[1], lo[2]}};
  return checker;
}

/*!
\brief returns the smooth procedural texture of a mesh: the colour by position spanning its
bounding box (R, G, B the x, y, z coordinates, each mapped from the box's extent to [0, 1]).
\tparam Mesh a model of `VertexListGraph` with an internal vertex point map
\param mesh the mesh
\return a `Position_color` with `lo`, `hi` the corners of the bounding box (a flat axis widened by 1e-12)
*/
template <class Mesh>
Position_color position_color_of_mesh(const Mesh& mesh)
{
  Position_color c;
  c.lo = {{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()}};
  c.hi = {{-c.lo[0], -c.lo[0], -c.lo[0]}};
  for(const auto& p : vertex_points(mesh)) {
    const double x[3] = {to_double(p.x()), to_double(p.y()), to_double(p.z())};
    for(std::size_t a = 0; a < 3; ++a) {
      c.lo[a] = (std::min)(c.lo[a], x[a]);
      c.hi[a] = (std::max)(c.hi[a], x[a]);
    }
  }
  for(std::size_t a = 0; a < 3; ++a)
    if(!(c.hi[a] > c.lo[a]))
      c.hi[a] = c.lo[a] + 1e-12;
  return c;
}

/// The procedural texture a source without one gets (`Texture_transfer_options::procedural`).
enum class Procedural_texture
{
  checkerboard, ///< `checkerboard_of()`: a 3D checkerboard of the position
  position      ///< `position_color_of_mesh()`: the colour by position, a smooth function
};

/// Options of `Polycube_texture_transfer`, with their defaults.
struct Texture_transfer_options
{
  /// Tile size and target size of the atlas (default: tiles chosen so the atlas is about 1024 x 1024).
  Texture_atlas_options atlas;
  /// The polycube's grid is subdivided for the atlas into at most this many squarelets
  /// (`subdivide_polycube_to()`: even texel density); 0 keeps the map's own polycube. Default 760.
  std::size_t max_squarelets = 760;
  /// Procedural texture (a source without one): checker cubes along the bounding-box diagonal. Default 12.
  int checker_cells = 12;
  /// Which procedural texture a source without one gets. Default the checkerboard.
  Procedural_texture procedural = Procedural_texture::checkerboard;
};

/*!
\brief Transfers a texture through the polycube map of a source mesh (ALGORITHM.md section 7):
owns the polycube surface of the map's voxel form (subdivided for an even texel density), the
atlas, the map's evaluation and the unfolder, bakes the source's texture into the atlas
(`bake_source()`: its image with per-corner UVs, else a procedural checkerboard) and lays out on
the atlas any mesh whose vertices are points of the source (`layout_of_vertices()`,
`layout_of_locations()`: the source itself, the target through the cross map, a compatible remesh).
\tparam GeomTraits the kernel of the polycube surface
*/
template <class GeomTraits = Exact_predicates_inexact_constructions_kernel>
class Polycube_texture_transfer
{
public:
  /// The polycube surface type.
  using Surface = Polycube_surface<GeomTraits>;
  /// The atlas type.
  using Atlas = Polycube_texture_atlas<GeomTraits>;

  /*!
  \brief prepares the atlas on the polycube of a source map (not yet baked).
  \tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
  \param map the source's polycube map, with a voxel form (kept by pointer: it must outlive this object)
  \param source the mesh the map was computed on (the same vertex and face order)
  \param options atlas, subdivision and procedural texture options
  \throws Texture_error `polycube_mismatch` when the map has no voxel form (with the map's
          `polycube_problem()`), or as `Polycube_map_texturing` and `Polycube_texture_atlas`
  */
  template <class TriangleMesh>
  Polycube_texture_transfer(const Polycube_map& map, const TriangleMesh& source,
                            const Texture_transfer_options& options = Texture_transfer_options())
    : options_(options)
  {
    if(!map.polycube())
      throw Texture_error(Texture_error_code::polycube_mismatch,
                          "the source's polycube map has no voxel form: " + map.polycube_problem());
    surface_ = std::make_unique<Surface>(options.max_squarelets > 0 ? subdivide_polycube_to(*map.polycube(), options.max_squarelets)
                                                                    : *map.polycube());
    atlas_ = std::make_unique<Atlas>(*surface_, options.atlas);
    texturing_ = std::make_unique<Polycube_map_texturing<GeomTraits>>(map, *surface_, source);
    unfolder_ = std::make_unique<Squarelet_unfolder<GeomTraits>>(*surface_);
  }

  /*!
  \brief bakes any function of the source surface into the atlas.
  \tparam SurfaceColor a callable `Color(std::size_t face, const std::array<double, 3>& barycentric)`
  \param colour the function
  \return the preimages of the texels
  */
  template <class SurfaceColor>
  const Atlas_preimages& bake(const SurfaceColor& colour)
  {
    preimages_ = texturing_->bake(*atlas_, colour);
    return preimages_;
  }

  /*!
  \brief bakes the source's own texture into the atlas: its image sampled at the per-corner UVs
  when `texture.has_image()` (the source mesh must then be `make_surface_mesh(texture.textured)`),
  else the procedural texture of the options: `checkerboard_of(source, checker_cells)` or
  `position_color_of_mesh(source)`.
  \tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
  \param source the source mesh (the one given to the constructor)
  \param texture the source's texture (`read_source_texture()`)
  \return the preimages of the texels
  \throws Texture_error `cannot_read_image` when the image cannot be read, or as `Uv_image_color`
  */
  template <class TriangleMesh>
  const Atlas_preimages& bake_source(const TriangleMesh& source, const Source_texture& texture)
  {
    if(texture.has_image())
      return bake(Uv_image_color(source, texture.textured, read_image(texture.image_file)));
    if(options_.procedural == Procedural_texture::position)
      return bake(Surface_point_color<Position_color>(source, position_color_of_mesh(source)));
    return bake(Surface_point_color<Checkerboard_3d>(source, checkerboard_of(source, options_.checker_cells)));
  }

  /*!
  \brief lays out triangles between vertices of the source on the atlas (`layout_on_polycube()`).
  \param triangles triangles of source vertex indices (e.g. `index_triangles(source)`)
  \return the layout
  */
  Polycube_uv_layout layout_of_vertices(const std::vector<Index_triangle>& triangles) const
  {
    std::vector<Polycube_point> points;
    std::size_t n = 0;
    for(const Index_triangle& t : triangles)
      for(std::size_t v : t)
        n = (std::max)(n, v + 1);
    points.reserve(n);
    for(std::size_t v = 0; v < n; ++v)
      points.push_back(texturing_->point_of_vertex(v));
    return layout_on_polycube(*unfolder_, triangles, points);
  }

  /*!
  \brief lays out a mesh whose vertices are points of the source on the atlas.
  \tparam Location a type with members `face` (a source face index) and `barycentric`
          (`std::array<double, 3>`), e.g. `Surface_location`
  \param triangles the mesh's triangles
  \param locations every vertex's point on the source
  \return the layout
  */
  template <class Location>
  Polycube_uv_layout layout_of_locations(const std::vector<Index_triangle>& triangles,
                                         const std::vector<Location>& locations) const
  {
    std::vector<Polycube_point> points;
    points.reserve(locations.size());
    for(const Location& l : locations)
      points.push_back(texturing_->point_of_location(l.face, l.barycentric));
    return layout_on_polycube(*unfolder_, triangles, points);
  }

  /// \return the polycube surface of the atlas.
  const Surface& surface() const { return *surface_; }
  /// \return the atlas.
  const Atlas& atlas() const { return *atlas_; }
  /// \return the evaluation of the source's map.
  const Polycube_map_texturing<GeomTraits>& texturing() const { return *texturing_; }
  /// \return the preimages of the last bake (empty before).
  const Atlas_preimages& preimages() const { return preimages_; }

private:
  Texture_transfer_options options_;
  std::unique_ptr<Surface> surface_;
  std::unique_ptr<Atlas> atlas_;
  std::unique_ptr<Polycube_map_texturing<GeomTraits>> texturing_;
  std::unique_ptr<Squarelet_unfolder<GeomTraits>> unfolder_;
  Atlas_preimages preimages_;
};

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_TEXTURE_TRANSFER_H
