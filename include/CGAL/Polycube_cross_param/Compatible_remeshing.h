// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_COMPATIBLE_REMESHING_H
#define CGAL_POLYCUBE_CROSS_PARAM_COMPATIBLE_REMESHING_H

/*!
\file Compatible_remeshing.h
\brief The compatible remeshing of a pair (ALGORITHM.md section 6, issue 6 item 5): a
semi-regular mesh sampled on the source polycube, with one position on the source and one on the
target for every sample (two meshes with one connectivity), and the two-sided Hausdorff distance
of each to its original.
*/

#include <CGAL/Polycube_cross_param/Cross_map.h>
#include <CGAL/Polycube_cross_param/Error.h>
#include <CGAL/Polycube_cross_param/Hausdorff_distance.h>
#include <CGAL/Polycube_cross_param/Polycube_map.h>
#include <CGAL/Polycube_cross_param/Polycube_surface.h>
#include <CGAL/Polycube_cross_param/Shape_interpolation.h>
#include <CGAL/Polycube_cross_param/internal/Compatible_remeshing/k_ring.h>
#include <CGAL/Polycube_cross_param/internal/Compatible_remeshing/projected_barycentric.h>
#include <CGAL/Polycube_cross_param/internal/Compatible_remeshing/sampling.h>
#include <CGAL/Polycube_cross_param/internal/Compatible_remeshing/untangling_energy.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief The reasons why a compatible remeshing cannot be computed.

Every code has its own message, given by `message(Compatible_remeshing_error_code)`.
*/
enum class Compatible_remeshing_error_code : int {
  invalid_options = 1, ///< `Compatible_remeshing_options::samples` is 0
  no_cross_map,        ///< the cross map failed or lacks a polycube map or the chart correspondence
  no_voxel_polycube,   ///< the source polycube map has no voxel form to sample (`Polycube_map::polycube()`)
  mesh_mismatch        ///< a mesh is not the one the cross map was computed on (face or vertex count)
};

/*!
\brief returns the message of a compatible remeshing error code.
\param code the error code
\return a short, human-readable sentence describing the code
*/
inline const char* message(Compatible_remeshing_error_code code)
{
  switch(code) {
  case Compatible_remeshing_error_code::invalid_options: return "invalid compatible remeshing options";
  case Compatible_remeshing_error_code::no_cross_map: return "no cross map to remesh with";
  case Compatible_remeshing_error_code::no_voxel_polycube: return "the source polycube has no voxel form";
  case Compatible_remeshing_error_code::mesh_mismatch: return "the mesh is not the one of the cross map";
  }
  return "unknown compatible remeshing error";
}

/*!
\brief Exception thrown by `compatible_remeshing()`.

Its kind is `Failure_kind::bad_input` for `invalid_options` and `mesh_mismatch`, and
`Failure_kind::method_failed` for the others (an earlier stage did not deliver what the
remeshing needs).
*/
class Compatible_remeshing_error : public Error
{
public:
  /*!
  \brief constructs a compatible remeshing error.
  \param code the error code
  \param detail what and where, appended to the code's message
  */
  Compatible_remeshing_error(Compatible_remeshing_error_code code, const std::string& detail)
      : Error(code == Compatible_remeshing_error_code::invalid_options ||
                      code == Compatible_remeshing_error_code::mesh_mismatch
                  ? Failure_kind::bad_input
                  : Failure_kind::method_failed,
              std::string(message(code)) + (detail.empty() ? "" : ": " + detail)),
        code_(code)
  {
  }

  /// \return the error code.
  Compatible_remeshing_error_code code() const noexcept { return code_; }

private:
  Compatible_remeshing_error_code code_;
};

/*!
\brief How the squarelet edges of the source polycube are subdivided by `compatible_remeshing()`.
*/
enum class Remesh_sampling : int {
  /// `Compatible_remeshing_options::samples` parts on every squarelet edge (Fan et al.'s regular grid).
  uniform = 0,
  /// Per grid slab (the squarelet edges along one axis between two consecutive grid lines), a
  /// number of parts proportional to the mean length of its squarelet edges on the source mesh
  /// (their preimages by \f$F_S\f$), `samples` for the mean over all squarelet edges, between
  /// `Compatible_remeshing_options::min_parts_fraction` and `Compatible_remeshing_options::max_parts_factor`
  /// times `samples`: squarelets thin on the mesh get fewer rows (no slivers), and every squarelet
  /// edge keeps one subdivision on both of its squarelets.
  by_length = 1
};

/*!
\brief Options of the compatible remeshing, with their defaults.
*/
struct Compatible_remeshing_options
{
  /// Samples per squarelet edge (at least 1): with `Remesh_sampling::uniform` every squarelet
  /// becomes `samples` x `samples` quads, each split into two triangles; with
  /// `Remesh_sampling::by_length` it is the number of parts of a squarelet edge of mean length.
  std::size_t samples = 4;
  /// How the squarelet edges are subdivided.
  Remesh_sampling sampling = Remesh_sampling::by_length;
  /// With `Remesh_sampling::by_length`, the most parts of a slab, as a multiple of `samples`.
  std::size_t max_parts_factor = 3;
  /// With `Remesh_sampling::by_length`, the fewest parts of a slab, as a fraction of `samples`
  /// (rounded up, at least 1): thin parts of the shape (legs, ears) keep enough samples around
  /// them for the chord error, at the cost of thinner triangles there (measured on the generated
  /// animal mapped to itself, samples 4: 0 leaves 1.8 % Hausdorff distance and no flipped triangle,
  /// 1/2 leaves 0.75 % and none; at samples 8, 0 gives 0.62 % and none, 1/2 0.33 % and 4-6 flipped).
  double min_parts_fraction = 0;
  /// Rounds of flip repair (0 disables it). A round is: edge flips, then vertex moves on the source
  /// side, then on the target side; the repair stops when a round changes nothing.
  /// Edge flips: an edge of a triangle flipped on either side, between two triangles of one plane of
  /// the source polycube, is flipped when both new triangles are positive on the polycube and the
  /// flipped triangles do not increase on either side and decrease in total (the connectivity is
  /// shared, so a flip changes both sides alike). Vertex moves, source side: every vertex of a
  /// triangle whose normal opposes the source's normal is moved towards the centroid of its
  /// neighbours' source positions (full step, half, quarter), towards one neighbour or the centroid
  /// of an incident triangle, projected onto the source and carried to both polycubes and the
  /// target, or along the polycube towards or away from a neighbour of the same chart (half,
  /// quarter, minus a quarter); the best candidate is kept when it lowers the flipped triangles around
  /// the vertex on both sides together and flips none more on the polycube. Then the target side
  /// likewise, in the target's metric (through \f$F_T\f$ and \f$\Phi^{-1}\f$,
  /// `Cross_map_result::phi_inverse_of_target_refined_vertex`), a move being kept on the same rule.
  /// Then the region moves (`region_rings`). Every kept change lowers the flips of both sides
  /// together, so the repair ends.
  std::size_t repair_passes = 20;
  /// Whether the repair flips edges (the vertex moves alone when false).
  bool edge_flips = true;
  /// Region moves of the flip repair, after the vertex moves of each side: around every triangle
  /// still flipped on that side, the vertices within 0, 1, ... rings of its corners (up to this
  /// many rings minus one) move together, the next ring fixed, each to the mean of its neighbours
  /// on that mesh (Gauss-Seidel sweeps: a Tutte embedding of the region), projected onto the mesh
  /// and carried to \f$P_S\f$, full and half way; kept on the rule of the vertex moves, counted
  /// over the triangles around the region. 0 disables them.
  std::size_t region_rings = 3;
  /// Sweeps of the untangling that ends the flip repair: the vertices within 2 rings of a triangle
  /// still flipped on either side descend, one at a time, the untangling energy of Garanzha et al.
  /// 2021 (finite on folded triangles, its epsilon from the most negative Jacobian determinant
  /// around the vertex) of the maps from the triangles on the regular grid of the polycube to
  /// their images on both meshes, each seen along its reference normal (the one of the flip
  /// test). A vertex moves on \f$P_S\f$ in the frame of its chart (gradient by forward
  /// differences, steps of 1/2, 1/4, ... of its mean edge length on the polycube with sufficient
  /// decrease), a step leaving the chart continuing on the next chart (turned about the polycube
  /// edge); a move is kept only when it flips no more triangles on the polycube and on the two
  /// sides together. Until no triangle is flipped or a sweep moves nothing; 0 disables it.
  std::size_t untangling_sweeps = 30;
  /// A map of the source polycube onto itself applied to every sample before \f$\Phi\f$ (the
  /// feature layouts' map, see Feature_cross_map.h): the source side of a sample at \f$p\f$ is
  /// \f$F_S^{-1}(p)\f$ and its target side \f$F_T^{-1}(\Phi(w(p)))\f$; the identity when empty.
  /// The repair's target-side candidates are carried back to \f$P_S\f$ by \f$\Phi^{-1}\f$ without
  /// the inverse of the warp (they stay valid samples, placed less well).
  std::function<Exact_predicates_inexact_constructions_kernel::Point_3(const Exact_predicates_inexact_constructions_kernel::Point_3&)>
      source_polycube_warp;
};

/*!
\brief Two compatible meshes (one connectivity, a position on the source and one on the target
for every vertex), with where each vertex lies on both originals and on the source polycube.

Vertex `i` is a point of the source polycube, `polycube_points[i]` (a sample of the regular grid,
or where the flip repair moved it); `source_locations[i]` is its
preimage by \f$F_S\f$ and `target_locations[i]` its image by the cross map
\f$F_T^{-1} \circ \Phi\f$. Orientation counts compare every triangle's normal (its vertices in
the order of `triangles`) with the surface normal there: the sum of the unit normals of the
original faces holding its three vertices (on the polycube: the squarelet's outward normal),
decided with the exact orientation predicate; a degenerate triangle counts as flipped.
*/
struct Compatible_meshes
{
  /// The connectivity: counterclockwise seen from outside (outward normals), shared by both meshes.
  std::vector<Index_triangle> triangles;
  /// The positions on the source (its own coordinates).
  std::vector<Exact_predicates_inexact_constructions_kernel::Point_3> source_points;
  /// The positions on the target (its own coordinates, not those of the aligned copy).
  std::vector<Exact_predicates_inexact_constructions_kernel::Point_3> target_points;
  /// Where each vertex lies on the source: face (order of `faces(source)`) and barycentric coordinates.
  std::vector<Surface_location> source_locations;
  /// Where each vertex lies on the target: face (order of `faces(target)`) and barycentric coordinates.
  std::vector<Surface_location> target_locations;
  /// Where each vertex lies on the source polycube (the chart of the source map's triangle holding it).
  std::vector<Polycube_map_point> polycube_points;
  /// For every triangle, the squarelet of the source polycube it samples (a face index of
  /// `Polycube_surface::mesh()` built on `Polycube_map::polycube()`).
  std::vector<std::size_t> triangle_squarelet;
  std::size_t squarelets = 0;       ///< squarelets of the source polycube
  std::size_t samples = 0;          ///< `Compatible_remeshing_options::samples` used
  /// Parts of every grid cell of the source polycube along each axis (`cell_parts[a][i]` for the
  /// cell between grid lines `i` and `i + 1` of axis `a`): every squarelet is cut into
  /// `cell_parts[u][i] x cell_parts[v][j]` quads (u, v its two tangent axes, i, j its cells).
  std::array<std::vector<std::size_t>, 3> cell_parts;
  std::size_t polycube_flipped = 0; ///< triangles not positively oriented on the polycube (0 by construction)
  std::size_t source_flipped = 0;   ///< source-side triangles whose normal opposes the source's normal there
  std::size_t target_flipped = 0;   ///< target-side triangles whose normal opposes the target's normal there
  std::size_t source_flipped_before_repair = 0; ///< `source_flipped` of the regular grid, before the flip repair
  std::size_t target_flipped_before_repair = 0; ///< `target_flipped` of the regular grid, before the flip repair
  std::size_t repaired_vertices = 0; ///< vertices moved off the regular grid by the flip repair
  std::size_t flipped_edges = 0;     ///< edges flipped by the flip repair
  std::size_t region_moves = 0;      ///< accepted region moves of the flip repair (`Compatible_remeshing_options::region_rings`)
  std::size_t untangle_moves = 0;    ///< accepted moves of the untangling (`Compatible_remeshing_options::untangling_sweeps`)
  std::vector<std::size_t> source_flipped_triangles; ///< the triangles counted in `source_flipped`
  std::vector<std::size_t> target_flipped_triangles; ///< the triangles counted in `target_flipped`
  /// Largest distance from a sample's image \f$\Phi(p)\f$ to the target polycube, over the
  /// target's refined bounding-box diagonal (0 up to rounding when \f$\Phi\f$ lands on \f$P_T\f$).
  double max_projection = 0;
  double seconds = 0; ///< wall-clock seconds of `compatible_remeshing()`
};

/// \cond SKIP_IN_MANUAL
namespace internal {
namespace compatible_remeshing {

// The three corners of every face, in the order of faces(tm) and halfedge(f).
template <class TriangleMesh>
std::vector<std::array<Point_3, 3>> face_corners(const TriangleMesh& tm)
{
  std::vector<std::array<Point_3, 3>> r;
  const auto vpm = get(CGAL::vertex_point, tm);
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    std::array<Point_3, 3> t;
    const auto& a = get(vpm, source(h, tm));
    const auto& b = get(vpm, target(h, tm));
    const auto& c = get(vpm, target(next(h, tm), tm));
    t[0] = Point_3(to_double(a.x()), to_double(a.y()), to_double(a.z()));
    t[1] = Point_3(to_double(b.x()), to_double(b.y()), to_double(b.z()));
    t[2] = Point_3(to_double(c.x()), to_double(c.y()), to_double(c.z()));
    r.push_back(t);
  }
  return r;
}

// A location of the input mesh from a map location: barycentric coordinates clamped into the
// face (rounding, or a flipped image triangle of an uncertified map), the point from the corners.
inline Surface_location to_surface_location(const Polycube_map_location& loc,
                                            const std::vector<std::array<Point_3, 3>>& corners)
{
  Surface_location s;
  s.face = loc.original_face;
  double sum = 0;
  for(std::size_t k = 0; k < 3; ++k) {
    s.barycentric[k] = std::max(0.0, loc.original_barycentric[k]);
    sum += s.barycentric[k];
  }
  for(std::size_t k = 0; k < 3; ++k)
    s.barycentric[k] = sum > 0 ? s.barycentric[k] / sum : 1.0 / 3;
  const auto& t = corners[s.face];
  const auto& b = s.barycentric;
  s.point = Point_3(b[0] * t[0].x() + b[1] * t[1].x() + b[2] * t[2].x(),
                    b[0] * t[0].y() + b[1] * t[1].y() + b[2] * t[2].y(),
                    b[0] * t[0].z() + b[1] * t[1].z() + b[2] * t[2].z());
  return s;
}

inline std::array<double, 3> unit_normal(const std::array<Point_3, 3>& t)
{
  const auto n = CGAL::cross_product(t[1] - t[0], t[2] - t[0]);
  const double l = std::sqrt(n.squared_length());
  if(!(l > 0))
    return {{0, 0, 0}};
  return {{n.x() / l, n.y() / l, n.z() / l}};
}

// Triangles whose orientation opposes the normal `n` (exact predicate on the rounded points
// a, b, c, a + n; a zero normal or a degenerate triangle counts).
inline bool flipped(const Point_3& a, const Point_3& b, const Point_3& c, const std::array<double, 3>& n)
{
  if(n[0] == 0 && n[1] == 0 && n[2] == 0)
    return true;
  const double scale = std::sqrt(std::max({(b - a).squared_length(), (c - a).squared_length(), 1e-300}));
  const Point_3 d(a.x() + scale * n[0], a.y() + scale * n[1], a.z() + scale * n[2]);
  return CGAL::orientation(a, b, c, d) != CGAL::POSITIVE;
}

// The order of the remesh repair's candidate moves over their flipped counts {on the polycube,
// on the source, on the target}: fewest on the polycube, then on the two sides together, then on
// side `key` (1 source, 2 target).
inline bool fewer_flips(const std::array<std::size_t, 3>& a, const std::array<std::size_t, 3>& b, std::size_t key)
{
  if(a[0] != b[0])
    return a[0] < b[0];
  if(a[1] + a[2] != b[1] + b[2])
    return a[1] + a[2] < b[1] + b[2];
  return a[key] < b[key];
}

} // namespace compatible_remeshing
} // namespace internal
/// \endcond

/*!
\brief computes two compatible meshes of a pair: the semi-regular mesh sampled on the source
polycube, placed on the source and, through the cross map, on the target.

Every squarelet of the source polycube (the voxel form of the source map, `Polycube_map::polycube()`,
whose surface is the image of \f$F_S\f$) is split into \f$n_u \times n_v\f$ quads, each into two
triangles (counterclockwise seen from outside), \f$n_a\f$ being the parts of its grid cell along
its tangent axis \f$a\f$ (`Compatible_meshes::cell_parts`): `samples` everywhere with
`Remesh_sampling::uniform`, else from the lengths of the squarelet edges on the source
(`Remesh_sampling::by_length`, the default). Samples on squarelet edges and corners are shared,
so the result is a closed mesh with the polycube's genus; with uniform sampling it has
\f$V_P + (n-1) E_P + (n-1)^2 F_P\f$ vertices and \f$2 n^2 F_P\f$ triangles (\f$V_P, E_P, F_P\f$ the
vertices, edges and squarelets of the polycube surface, \f$n\f$ = `samples`). Each sample \f$p\f$
is located on the source by the inverse evaluation of \f$F_S\f$ (`Polycube_map::locate()`: a
triangle of the refined mesh, then the input face and barycentric coordinates). \f$\Phi\f$ is
affine on that image triangle (`Cross_map_result`), so \f$\Phi(p)\f$ is the barycentric
combination of \f$\Phi\f$ at its three vertices (the same chart maps as `compute_cross_map()`);
\f$\Phi(p)\f$ is then located on the target by the inverse evaluation of \f$F_T\f$ (built on the
aligned target; the face and barycentric coordinates give the point in the target's own
coordinates).

Where the polycube map is strongly anisotropic, the straight triangle through three surface
points can oppose the surface normal although the map itself is one-to-one (the image of a small
grid triangle bends across an edge of the map's triangulation). Such flips are repaired
(`Compatible_remeshing_options::repair_passes`) by edge flips inside the polycube's planes (one
connectivity for both sides) and by moving vertices off the grid: every vertex stays a point of
\f$P_S\f$ with its images on both meshes, every triangle stays positive on \f$P_S\f$, and the
counts before and after are reported.
\tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map (e.g. `Surface_mesh`)
\param source the source mesh of `cross`
\param target the target mesh of `cross`, in its own frame (as given to `compute_cross_map()`)
\param cross the cross map of the pair (`compute_cross_map()`)
\param options the options
\return the compatible meshes, with orientation counts and the time taken
\throws Compatible_remeshing_error when `samples` is 0, when `cross` has no computed cross map or
its source map no voxel form, or when the meshes are not those of `cross`
*/
template <class TriangleMesh>
Compatible_meshes compatible_remeshing(const TriangleMesh& source, const TriangleMesh& target,
                                       const Cross_map_result& cross,
                                       const Compatible_remeshing_options& options = Compatible_remeshing_options())
{
  namespace icr = internal::compatible_remeshing;
  using Point_3 = Exact_predicates_inexact_constructions_kernel::Point_3;
  using Code = Compatible_remeshing_error_code;
  const auto t0 = std::chrono::steady_clock::now();
  if(options.samples < 1)
    throw Compatible_remeshing_error(Code::invalid_options, "samples = 0 (at least 1 per squarelet edge)");
  if(!cross.failure.empty())
    throw Compatible_remeshing_error(Code::no_cross_map, cross.failure);
  if(!cross.source_map || !cross.target_map)
    throw Compatible_remeshing_error(Code::no_cross_map, "a polycube map is missing");
  const Polycube_map& fs = *cross.source_map;
  const Polycube_map& ft = *cross.target_map;
  if(cross.source_to_target_chart.size() != fs.number_of_charts())
    throw Compatible_remeshing_error(Code::no_cross_map, "no chart correspondence");
  if(!fs.polycube())
    throw Compatible_remeshing_error(Code::no_voxel_polycube, fs.polycube_problem());
  const std::size_t source_faces = std::size_t(std::distance(faces(source).begin(), faces(source).end()));
  const std::size_t target_faces = std::size_t(std::distance(faces(target).begin(), faces(target).end()));
  if(cross.source_to_target.size() != num_vertices(source) || cross.target_to_source.size() != num_vertices(target) ||
     fs.labels().size() != source_faces || ft.labels().size() != target_faces)
    throw Compatible_remeshing_error(Code::mesh_mismatch,
                                     "source " + std::to_string(num_vertices(source)) + " vertices / " +
                                         std::to_string(source_faces) + " faces, target " +
                                         std::to_string(num_vertices(target)) + " vertices / " +
                                         std::to_string(target_faces) + " faces");

  if(cross.phi_of_source_refined_vertex.size() != fs.refined_mesh().number_of_vertices())
    throw Compatible_remeshing_error(Code::no_cross_map, "Phi is not stored at the source map's refined vertices");

  const Polycube_surface<> surface(*fs.polycube());
  const auto source_corners = icr::face_corners(source);
  const auto target_corners = icr::face_corners(target);
  const Polycube_map_image& image = fs.image();
  const std::vector<Polycube_map_point>& phi = cross.phi_of_source_refined_vertex;
  double diag = 0;
  {
    const auto bb = CGAL::bbox_3(ft.refined_mesh().points().begin(), ft.refined_mesh().points().end());
    diag = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) +
                     CGAL::square(bb.zmax() - bb.zmin()));
  }

  // One point of P_S: its preimage on the source, and on the target through Phi, which is affine on
  // the image triangle holding it (the same barycentric combination of its vertex images).
  struct Sample
  {
    Polycube_map_point polycube;
    Surface_location source, target;
    Point_3 aligned;  // the target point on the target map's refined mesh (aligned frame)
    double projection = 0;
  };
  auto evaluate = [&](const Point_3& p) {
    Sample x;
    const Polycube_map_location ls = fs.locate(p);
    const std::size_t tri = ls.face;
    const std::size_t c = image.triangle_chart[tri];
    const auto fa = chart_frame_axes(image.charts[c].axis, image.charts[c].sign);
    x.polycube = Polycube_map_point{p, c, Exact_predicates_inexact_constructions_kernel::Point_2(
                                             p.cartesian(fa[0]), p.cartesian(fa[1]))};
    x.source = icr::to_surface_location(ls, source_corners);
    // Phi at p, or at the warped point (`Compatible_remeshing_options::source_polycube_warp`).
    const Polycube_map_location lw = options.source_polycube_warp ? fs.locate(options.source_polycube_warp(p)) : ls;
    std::array<double, 3> q{{0, 0, 0}};
    for(std::size_t k = 0; k < 3; ++k) {
      const Point_3& v = phi[image.triangles[lw.face][k]].point;
      for(int i = 0; i < 3; ++i)
        q[std::size_t(i)] += lw.barycentric[k] * v.cartesian(i);
    }
    const Polycube_map_location lt = ft.locate(Point_3(q[0], q[1], q[2]));
    x.projection = diag > 0 ? lt.distance / diag : lt.distance;
    x.target = icr::to_surface_location(lt, target_corners);
    std::array<double, 3> al{{0, 0, 0}};
    for(std::size_t k = 0; k < 3; ++k) {
      const Point_3 v = ft.refined_mesh().point(
          Polycube_map::Mesh::Vertex_index(static_cast<Polycube_map::Mesh::size_type>(ft.image().triangles[lt.face][k])));
      for(int i = 0; i < 3; ++i)
        al[std::size_t(i)] += lt.barycentric[k] * v.cartesian(i);
    }
    x.aligned = Point_3(al[0], al[1], al[2]);
    return x;
  };

  Compatible_meshes r;
  r.squarelets = surface.number_of_squarelets();
  r.samples = options.samples;
  r.cell_parts = icr::uniform_counts(surface.polycube(), options.samples);
  if(options.sampling == Remesh_sampling::by_length) {
    // Mean source length of the squarelet edges of every slab (each edge seen from both of its
    // squarelets), from 8 straight pieces between preimages of points along it.
    std::array<std::vector<double>, 3> length, count;
    for(std::size_t a = 0; a < 3; ++a) {
      length[a].assign(r.cell_parts[a].size(), 0);
      count[a].assign(r.cell_parts[a].size(), 0);
    }
    double total = 0, edges = 0;
    for(auto f : faces(surface.mesh())) {
      const int a = surface.normal_axis_map()[f];
      const Cell lo = surface.lower_grid_vertex(f);
      for(int k = 1; k <= 2; ++k) {
        const std::size_t along = std::size_t((a + k) % 3);
        for(int side = 0; side < 2; ++side) {
          const int pieces = 8;
          double l = 0;
          Point_3 prev;
          for(int i = 0; i <= pieces; ++i) {
            const double x = double(i) / pieces;
            const Polycube_point q = k == 1 ? Polycube_point{f, x, double(side)} : Polycube_point{f, double(side), x};
            const Point_3 p = icr::to_surface_location(fs.locate(surface.point(q)), source_corners).point;
            if(i > 0)
              l += std::sqrt(CGAL::squared_distance(prev, p));
            prev = p;
          }
          length[along][std::size_t(lo[along])] += l;
          count[along][std::size_t(lo[along])] += 1;
          total += l;
          edges += 1;
        }
      }
    }
    const double mean = edges > 0 ? total / edges : 0;
    const double most = double(std::max<std::size_t>(1, options.max_parts_factor) * options.samples);
    const double least = std::max(1.0, std::ceil(options.min_parts_fraction * double(options.samples) - 1e-9));
    for(std::size_t a = 0; a < 3; ++a)
      for(std::size_t i = 0; i < r.cell_parts[a].size(); ++i)
        if(count[a][i] > 0 && mean > 0)
          r.cell_parts[a][i] = std::size_t(
              std::clamp(std::round(double(options.samples) * length[a][i] / count[a][i] / mean), least, most));
  }
  const icr::Squarelet_grid grid = icr::sample_squarelets(surface, r.cell_parts);
  const std::size_t n = grid.points.size();
  std::vector<Sample> samples;
  samples.reserve(n);
  for(const Point_3& p : grid.points)
    samples.push_back(evaluate(p));
  r.triangles.reserve(grid.triangles.size());
  for(const auto& t : grid.triangles)
    r.triangles.push_back(Index_triangle{{t[0], t[1], t[2]}});
  r.triangle_squarelet = grid.triangle_squarelet;
  // The outward normal of the polycube plane of every triangle (edge flips keep each in its plane).
  std::vector<std::array<double, 3>> plane_normal = grid.triangle_normal;

  std::vector<std::array<double, 3>> source_normals, target_normals;
  for(const auto& t : source_corners)
    source_normals.push_back(icr::unit_normal(t));
  for(const auto& t : target_corners)
    target_normals.push_back(icr::unit_normal(t));
  // The sum of the unit normals of the faces the three vertices of a triangle lie in, on one side.
  auto summed_normal = [&](const Index_triangle& t, bool target_side) {
    std::array<double, 3> nn{{0, 0, 0}};
    for(std::size_t v : t) {
      const Surface_location& l = target_side ? samples[v].target : samples[v].source;
      const auto& fn = (target_side ? target_normals : source_normals)[l.face];
      for(std::size_t k = 0; k < 3; ++k)
        nn[k] += fn[k];
    }
    return nn;
  };
  auto side_point = [&](std::size_t v, bool target_side) {
    return target_side ? samples[v].target.point : samples[v].source.point;
  };
  // Orientation of one triangle on each side, against the normals of the faces its vertices lie in.
  auto triangle_flipped = [&](const Index_triangle& t, bool target_side) {
    return icr::flipped(side_point(t[0], target_side), side_point(t[1], target_side), side_point(t[2], target_side),
                        summed_normal(t, target_side));
  };
  auto side_flipped = [&](std::size_t f, bool target_side) { return triangle_flipped(r.triangles[f], target_side); };
  auto triangle_polycube_flipped = [&](const Index_triangle& t, const std::array<double, 3>& normal) {
    return icr::flipped(samples[t[0]].polycube.point, samples[t[1]].polycube.point, samples[t[2]].polycube.point, normal);
  };
  auto polycube_flipped = [&](std::size_t f) { return triangle_polycube_flipped(r.triangles[f], plane_normal[f]); };
  for(std::size_t f = 0; f < r.triangles.size(); ++f) {
    r.source_flipped_before_repair += side_flipped(f, false) ? 1 : 0;
    r.target_flipped_before_repair += side_flipped(f, true) ? 1 : 0;
  }

  // Edge flips. The triangles on both sides of every edge (the mesh is closed and manifold).
  const std::size_t none = std::size_t(-1);
  auto edge_key = [](std::size_t a, std::size_t b) { return a < b ? std::make_pair(a, b) : std::make_pair(b, a); };
  std::map<std::pair<std::size_t, std::size_t>, std::array<std::size_t, 2>> edge_triangles;
  auto build_edges = [&]() {
    edge_triangles.clear();
    for(std::size_t f = 0; f < r.triangles.size(); ++f)
      for(std::size_t k = 0; k < 3; ++k) {
        auto ins = edge_triangles.emplace(edge_key(r.triangles[f][k], r.triangles[f][(k + 1) % 3]),
                                          std::array<std::size_t, 2>{{f, none}});
        if(!ins.second)
          ins.first->second[1] = f;
      }
  };
  auto replace_triangle = [&](std::size_t a, std::size_t b, std::size_t from, std::size_t to) {
    auto& e = edge_triangles.at(edge_key(a, b));
    for(std::size_t& x : e)
      if(x == from) {
        x = to;
        return;
      }
  };
  // The squarelet holding the centroid of a triangle on the polycube, among two.
  auto squarelet_of = [&](const Index_triangle& t, std::size_t s0, std::size_t s1) {
    if(s0 == s1)
      return s0;
    std::array<double, 3> c{{0, 0, 0}};
    for(std::size_t v : t)
      for(int i = 0; i < 3; ++i)
        c[std::size_t(i)] += samples[v].polycube.point.cartesian(i) / 3;
    try {
      const Polycube_point q = surface.locate(Point_3(c[0], c[1], c[2]));
      if(std::size_t(q.squarelet) == s1)
        return s1;
    } catch(const Polycube_error&) {
    }
    return s0;
  };
  // One pass of flips over the triangles flipped on either side; the number of flips made.
  auto flip_edges = [&]() {
    build_edges();
    std::size_t flips = 0;
    for(bool progress = true; progress;) {
      progress = false;
      for(std::size_t f = 0; f < r.triangles.size(); ++f) {
        if(!side_flipped(f, false) && !side_flipped(f, true))
          continue;
        for(std::size_t k = 0; k < 3; ++k) {
          const Index_triangle t = r.triangles[f];
          const std::size_t a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
          const auto& e = edge_triangles.at(edge_key(a, b));
          const std::size_t g = e[0] == f ? e[1] : e[0];
          if(g == none || plane_normal[g] != plane_normal[f])
            continue;
          std::size_t d = none;
          for(std::size_t w : r.triangles[g])
            if(w != a && w != b)
              d = w;
          if(d == none || d == c || edge_triangles.count(edge_key(c, d)) > 0)
            continue;
          const Index_triangle t1{{c, a, d}}, t2{{d, b, c}};
          if(triangle_polycube_flipped(t1, plane_normal[f]) || triangle_polycube_flipped(t2, plane_normal[f]))
            continue;
          const int s0 = int(side_flipped(f, false)) + int(side_flipped(g, false));
          const int g0 = int(side_flipped(f, true)) + int(side_flipped(g, true));
          const int s1 = int(triangle_flipped(t1, false)) + int(triangle_flipped(t2, false));
          const int g1 = int(triangle_flipped(t1, true)) + int(triangle_flipped(t2, true));
          if(!(s1 <= s0 && g1 <= g0 && s1 + g1 < s0 + g0))
            continue;
          // (a, d) moves from g to t1 (kept at f), (b, c) from f to t2 (kept at g).
          edge_triangles.erase(edge_key(a, b));
          edge_triangles.emplace(edge_key(c, d), std::array<std::size_t, 2>{{f, g}});
          replace_triangle(a, d, g, f);
          replace_triangle(b, c, f, g);
          const std::size_t q0 = r.triangle_squarelet[f], q1 = r.triangle_squarelet[g];
          r.triangles[f] = t1;
          r.triangles[g] = t2;
          r.triangle_squarelet[f] = squarelet_of(t1, q0, q1);
          r.triangle_squarelet[g] = squarelet_of(t2, q1, q0);
          ++flips;
          progress = true;
          if(!side_flipped(f, false) && !side_flipped(f, true))
            break;
        }
      }
    }
    return flips;
  };

  // Vertex moves, source side then target side: the vertices of flipped triangles move towards the
  // centroid of their neighbours on that mesh, projected onto its polycube map's refined mesh and
  // carried to P_S (by F_S, or by F_T and Phi^-1 on the target side, which is affine on the target
  // map's image triangles), then evaluated again on both meshes.
  const std::vector<Polycube_map_point>& phi_inverse = cross.phi_inverse_of_target_refined_vertex;
  const bool target_repair = phi_inverse.size() == ft.refined_mesh().number_of_vertices();
  if(options.repair_passes > 0 &&
     (r.source_flipped_before_repair > 0 || (target_repair && r.target_flipped_before_repair > 0))) {
    using Refined = Polycube_map::Mesh;
    using Primitive = AABB_face_graph_triangle_primitive<Refined>;
    using Tree = AABB_tree<AABB_traits<Exact_predicates_inexact_constructions_kernel, Primitive>>;
    std::vector<std::unique_ptr<Tree>> trees(2);
    std::vector<std::vector<std::size_t>> incident(n);
    std::vector<std::set<std::size_t>> neighbours(n);
    std::vector<char> moved(n, 0);
    auto count_around = [&](std::size_t v, std::array<std::size_t, 3>& c) {
      c = {{0, 0, 0}};
      for(std::size_t f : incident[v]) {
        c[0] += polycube_flipped(f) ? 1 : 0;
        c[1] += side_flipped(f, false) ? 1 : 0;
        c[2] += side_flipped(f, true) ? 1 : 0;
      }
    };
    // Tries `trial` at the vertices `vs` (their samples now `old`): counts the flipped triangles
    // with `count` ({polycube, source, target}), puts the old samples back, and keeps the trial in
    // `best` / `best_samples` when `acceptable` holds for its counts and it beats `best`
    // (`icr::fewer_flips()` on `key`); true when it kept it.
    auto try_samples = [&](const std::vector<std::size_t>& vs, const std::vector<Sample>& trial,
                           const std::vector<Sample>& old, const auto& count, const auto& acceptable,
                           std::size_t key, std::array<std::size_t, 3>& best, std::vector<Sample>& best_samples) {
      for(std::size_t i = 0; i < vs.size(); ++i)
        samples[vs[i]] = trial[i];
      const std::array<std::size_t, 3> after = count();
      const bool keep = acceptable(after) && icr::fewer_flips(after, best, key);
      if(keep) {
        best = after;
        best_samples = trial;
      }
      for(std::size_t i = 0; i < vs.size(); ++i)
        samples[vs[i]] = old[i];
      return keep;
    };
    // The triangles around every vertex and its neighbours (the edge flips change them).
    auto build_adjacency = [&]() {
      for(std::size_t v = 0; v < n; ++v) {
        incident[v].clear();
        neighbours[v].clear();
      }
      for(std::size_t f = 0; f < r.triangles.size(); ++f)
        for(std::size_t k = 0; k < 3; ++k) {
          incident[r.triangles[f][k]].push_back(f);
          neighbours[r.triangles[f][k]].insert(r.triangles[f][(k + 1) % 3]);
          neighbours[r.triangles[f][k]].insert(r.triangles[f][(k + 2) % 3]);
        }
    };
    // One pass of moves on one side; whether a vertex moved.
    auto move_vertices = [&](bool on_target) {
      build_adjacency();
      const Polycube_map& map = on_target ? ft : fs;
      const Refined& rm = map.refined_mesh();
      const Polycube_map_image& im = map.image();
      std::unique_ptr<Tree>& tree = trees[on_target ? 1 : 0];
      if(!tree) {
        tree = std::make_unique<Tree>(faces(rm).first, faces(rm).second, rm);
        tree->accelerate_distance_queries();
      }
      // The point of P_S of a point of the refined mesh of `map` (face f, barycentric bc).
      auto to_source_polycube = [&](std::size_t f, const std::array<double, 3>& bc) {
        std::array<double, 3> x{{0, 0, 0}};
        if(on_target) {
          for(std::size_t k = 0; k < 3; ++k)
            for(int i = 0; i < 3; ++i)
              x[std::size_t(i)] += bc[k] * phi_inverse[im.triangles[f][k]].point.cartesian(i);
        } else {
          std::array<double, 2> uv{{0, 0}};
          for(std::size_t k = 0; k < 3; ++k)
            for(std::size_t i = 0; i < 2; ++i)
              uv[i] += bc[k] * im.triangle_coordinates[f][k][i];
          x = internal::polycube_map::to_space(im.charts[im.triangle_chart[f]], uv);
        }
        return Point_3(x[0], x[1], x[2]);
      };
      auto position = [&](std::size_t v) { return on_target ? samples[v].aligned : samples[v].source.point; };
      const std::size_t key = on_target ? 2 : 1;
      std::set<std::size_t> todo;
      for(std::size_t f = 0; f < r.triangles.size(); ++f)
        if(side_flipped(f, on_target))
          todo.insert(r.triangles[f].begin(), r.triangles[f].end());
      bool any = false;
      for(std::size_t v : todo) {
        std::array<std::size_t, 3> before, after;
        count_around(v, before);
        if(before[key] == 0)
          continue;
        std::array<double, 3> c{{0, 0, 0}};
        for(std::size_t w : neighbours[v])
          for(int i = 0; i < 3; ++i)
            c[std::size_t(i)] += position(w).cartesian(i) / double(neighbours[v].size());
        const Sample old = samples[v];
        const Point_3 o = position(v);
        // The centroid, points between the vertex and it, points towards one neighbour (half and
        // a quarter of the way) and towards the centroids of the incident triangles, projected
        // onto the mesh; the best of them is kept (fewest flipped on the polycube, then on both
        // sides together, then on this side).
        std::vector<std::array<double, 3>> candidates;
        for(double step : {1.0, 0.5, 0.25}) {
          std::array<double, 3> x;
          for(int i = 0; i < 3; ++i)
            x[std::size_t(i)] = (1 - step) * o.cartesian(i) + step * c[std::size_t(i)];
          candidates.push_back(x);
        }
        for(double step : {0.5, 0.25})
          for(std::size_t w : neighbours[v]) {
            std::array<double, 3> x;
            for(int i = 0; i < 3; ++i)
              x[std::size_t(i)] = (1 - step) * o.cartesian(i) + step * position(w).cartesian(i);
            candidates.push_back(x);
          }
        for(std::size_t f : incident[v])
          for(double step : {0.5, 1.0}) {
            std::array<double, 3> x;
            for(int i = 0; i < 3; ++i) {
              double m = 0;
              for(std::size_t w : r.triangles[f])
                m += position(w).cartesian(i) / 3;
              x[std::size_t(i)] = (1 - step) * o.cartesian(i) + step * m;
            }
            candidates.push_back(x);
          }
        // Kept when it flips nothing more on the polycube and fewer triangles on the two sides
        // together (so the total decreases from move to move); among those the best.
        const std::vector<std::size_t> vs{v};
        const std::vector<Sample> olds{old};
        auto count = [&]() {
          count_around(v, after);
          return after;
        };
        auto acceptable = [&](const std::array<std::size_t, 3>& a) { return a[0] <= before[0]; };
        std::array<std::size_t, 3> best = before;
        std::vector<Sample> best_sample{old};
        bool found = false;
        for(const std::array<double, 3>& x : candidates) {
          const auto hit = tree->closest_point_and_primitive(Point_3(x[0], x[1], x[2]));
          const std::size_t f = std::size_t(hit.second);
          const auto& tv = im.triangles[f];
          auto P = [&](std::size_t k) { return rm.point(Refined::Vertex_index(static_cast<Refined::size_type>(tv[k]))); };
          const std::vector<Sample> trial{
              evaluate(to_source_polycube(f, internal::projected_barycentric(P(0), P(1), P(2), hit.first)))};
          found = try_samples(vs, trial, olds, count, acceptable, key, best, best_sample) || found;
        }
        // Steps on the polycube itself, towards and away from each neighbour of the same chart
        // (so the point stays in the chart's plane; kept only when it lies on P_S): the image on
        // the mesh then moves along F_S's own directions, which the projected steps above miss
        // where the map is strongly anisotropic.
        for(std::size_t w : neighbours[v]) {
          if(samples[w].polycube.chart != old.polycube.chart)
            continue;
          for(double step : {0.5, 0.25, -0.25}) {
            const Point_3& a = old.polycube.point;
            const Point_3& b = samples[w].polycube.point;
            const Point_3 q(a.x() + step * (b.x() - a.x()), a.y() + step * (b.y() - a.y()), a.z() + step * (b.z() - a.z()));
            if(!(fs.locate(q).distance <= 1e-9 * diag))
              continue;
            found = try_samples(vs, {evaluate(q)}, olds, count, acceptable, key, best, best_sample) || found;
          }
        }
        if(found && best[1] + best[2] < before[1] + before[2]) {
          samples[v] = best_sample[0];
          moved[v] = 1;
          any = true;
        }
      }
      // Region moves: a flipped triangle whose vertices cannot move one at a time (each held by
      // its neighbours) is relaxed with the vertices within k - 1 rings of its corners (k = 1, 2,
      // 3, up to `Compatible_remeshing_options::region_rings`) moved together, the next ring
      // fixed: Gauss-Seidel sweeps of the uniform Laplacian on this mesh's side (a Tutte embedding
      // of the region), each point projected onto the polycube map's refined mesh and carried to
      // P_S, full and half way; kept on the same rule as a vertex move, counted over the triangles
      // around the region.
      if(options.region_rings > 0) {
        std::vector<char> in_region(n, 0);
        for(std::size_t f0 = 0; f0 < r.triangles.size(); ++f0) {
          if(!side_flipped(f0, on_target))
            continue;
          for(std::size_t k = 1; k <= options.region_rings; ++k) {
            const std::vector<std::size_t> region = internal::k_ring_region(r.triangles[f0], k - 1, neighbours, in_region);
            std::set<std::size_t> region_tris;
            for(std::size_t v : region)
              region_tris.insert(incident[v].begin(), incident[v].end());
            auto count_region = [&]() {
              std::array<std::size_t, 3> c{{0, 0, 0}};
              for(std::size_t f : region_tris) {
                c[0] += polycube_flipped(f) ? 1 : 0;
                c[1] += side_flipped(f, false) ? 1 : 0;
                c[2] += side_flipped(f, true) ? 1 : 0;
              }
              return c;
            };
            const std::array<std::size_t, 3> before = count_region();
            std::vector<std::array<double, 3>> x(region.size());
            std::vector<Sample> old(region.size());
            std::map<std::size_t, std::size_t> slot;
            for(std::size_t i = 0; i < region.size(); ++i) {
              const Point_3 p = position(region[i]);
              x[i] = {{p.x(), p.y(), p.z()}};
              old[i] = samples[region[i]];
              slot[region[i]] = i;
            }
            for(int sweep = 0; sweep < 300; ++sweep) {
              double change = 0;
              for(std::size_t i = 0; i < region.size(); ++i) {
                std::array<double, 3> y{{0, 0, 0}};
                for(std::size_t w : neighbours[region[i]]) {
                  const auto it = slot.find(w);
                  const Point_3 q = it == slot.end() ? position(w) : Point_3(x[it->second][0], x[it->second][1], x[it->second][2]);
                  for(int c = 0; c < 3; ++c)
                    y[std::size_t(c)] += q.cartesian(c) / double(neighbours[region[i]].size());
                }
                for(int c = 0; c < 3; ++c)
                  change = std::max(change, std::abs(y[std::size_t(c)] - x[i][std::size_t(c)]));
                x[i] = y;
              }
              if(change <= 1e-12 * diag)
                break;
            }
            auto acceptable = [&](const std::array<std::size_t, 3>& a) {
              return a[0] <= before[0] && a[1] + a[2] < before[1] + before[2];
            };
            std::array<std::size_t, 3> best = before;
            std::vector<Sample> best_samples;
            for(double step : {1.0, 0.5}) {
              std::vector<Sample> trial(region.size());
              for(std::size_t i = 0; i < region.size(); ++i) {
                const Point_3 o = old[i].source.point;
                const Point_3 p = on_target ? old[i].aligned : o;
                const Point_3 y(p.x() + step * (x[i][0] - p.x()), p.y() + step * (x[i][1] - p.y()),
                                p.z() + step * (x[i][2] - p.z()));
                const auto hit = tree->closest_point_and_primitive(y);
                const std::size_t f = std::size_t(hit.second);
                const auto& tv = im.triangles[f];
                auto P = [&](std::size_t c) { return rm.point(Refined::Vertex_index(static_cast<Refined::size_type>(tv[c]))); };
                trial[i] = evaluate(to_source_polycube(f, internal::projected_barycentric(P(0), P(1), P(2), hit.first)));
              }
              try_samples(region, trial, old, count_region, acceptable, key, best, best_samples);
            }
            for(std::size_t v : region)
              in_region[v] = 0;
            if(!best_samples.empty()) {
              for(std::size_t i = 0; i < region.size(); ++i) {
                samples[region[i]] = best_samples[i];
                moved[region[i]] = 1;
              }
              any = true;
              ++r.region_moves;
              break;
            }
          }
        }
      }
      return any;
    };
    for(std::size_t round = 0; round < options.repair_passes; ++round) {
      bool changed = false;
      if(options.edge_flips) {
        const std::size_t flips = flip_edges();
        r.flipped_edges += flips;
        changed = flips > 0;
      }
      changed = move_vertices(false) || changed;
      if(target_repair)
        changed = move_vertices(true) || changed;
      if(!changed)
        break;
    }
    // The untangling (`Compatible_remeshing_options::untangling_sweeps`).
    if(options.untangling_sweeps > 0) {
      build_adjacency();
      using Vector_3 = Exact_predicates_inexact_constructions_kernel::Vector_3;
      // Rest shapes: the triangles on the regular grid of the polycube; every side's image scaled
      // to the polycube's area.
      std::vector<std::array<double, 4>> rest(r.triangles.size());
      std::vector<double> rest_area(r.triangles.size(), 0.0);
      double polycube_area = 0;
      std::array<double, 2> side_area{{0, 0}};
      for(std::size_t f = 0; f < r.triangles.size(); ++f) {
        const Index_triangle& t = r.triangles[f];
        rest[f] = internal::distortion::frame_coordinates(grid.points[t[0]], grid.points[t[1]], grid.points[t[2]]);
        const double det = rest[f][0] * rest[f][3] - rest[f][2] * rest[f][1];
        rest_area[f] = det > 0 ? 0.5 * det : 0.0;
        polycube_area += rest_area[f];
        side_area[0] += std::sqrt(CGAL::squared_area(samples[t[0]].source.point, samples[t[1]].source.point,
                                                     samples[t[2]].source.point));
        side_area[1] += std::sqrt(CGAL::squared_area(samples[t[0]].target.point, samples[t[1]].target.point,
                                                     samples[t[2]].target.point));
      }
      std::array<double, 2> scale{{1, 1}};
      for(std::size_t k = 0; k < 2; ++k)
        if(side_area[k] > 0)
          scale[k] = std::sqrt(polycube_area / side_area[k]);
      auto jacobian = [&](std::size_t f, bool target_side) {
        const Index_triangle& t = r.triangles[f];
        const std::array<double, 3> nn = summed_normal(t, target_side);
        return internal::projected_jacobian(rest[f], side_point(t[0], target_side), side_point(t[1], target_side),
                                            side_point(t[2], target_side), Vector_3(nn[0], nn[1], nn[2]),
                                            scale[target_side ? 1 : 0]);
      };
      auto energy_around = [&](std::size_t v, double eps, std::array<std::size_t, 3>& c) {
        double e = 0;
        for(std::size_t f : incident[v])
          for(bool side : {false, true})
            e += rest_area[f] * internal::untangling_energy(jacobian(f, side), eps);
        count_around(v, c);
        return e;
      };
      // A point of P_S for q, a point of the plane of `chart` near it: q itself when it lies on
      // P_S; else, beyond the chart's edge, its part beyond the edge turned about the edge onto
      // the next chart (whichever turn lands on P_S), else the closest point of P_S.
      auto onto_polycube = [&](const Point_3& q, std::size_t chart) {
        const Polycube_map_location l = fs.locate(q);
        if(l.distance <= 1e-9 * diag)
          return q;
        std::array<double, 2> uv{{0, 0}};
        for(std::size_t k = 0; k < 3; ++k)
          for(std::size_t i = 0; i < 2; ++i)
            uv[i] += l.barycentric[k] * image.triangle_coordinates[l.face][k][i];
        const auto x = internal::polycube_map::to_space(image.charts[image.triangle_chart[l.face]], uv);
        const Point_3 closest(x[0], x[1], x[2]);
        double c[3] = {0, 0, 0};
        c[image.charts[chart].axis] = image.charts[chart].sign > 0 ? 1.0 : -1.0;
        for(double side : {-1.0, 1.0}) {
          const Point_3 y(closest.x() + side * l.distance * c[0], closest.y() + side * l.distance * c[1],
                          closest.z() + side * l.distance * c[2]);
          if(fs.locate(y).distance <= 1e-9 * diag)
            return y;
        }
        return closest;
      };
      // One descent step of vertex v (see the option); true when it moved.
      auto descend = [&](std::size_t v) {
        const Sample old = samples[v];
        const std::size_t chart = old.polycube.chart;
        if(chart >= image.charts.size() || neighbours[v].empty())
          return false;
        const auto fa = chart_frame_axes(image.charts[chart].axis, image.charts[chart].sign);
        double c1[3] = {0, 0, 0}, c2[3] = {0, 0, 0};
        c1[fa[0]] = 1;
        c2[fa[1]] = 1;
        const Vector_3 e1(c1[0], c1[1], c1[2]), e2(c2[0], c2[1], c2[2]);
        double least = 0;
        for(std::size_t f : incident[v])
          for(bool side : {false, true})
            least = std::min(least, internal::jacobian_determinant(jacobian(f, side)));
        const double eps = std::max(1e-3, -least);
        std::array<std::size_t, 3> before, after;
        const double e0 = energy_around(v, eps, before);
        double length = 0;
        for(std::size_t w : neighbours[v])
          length += std::sqrt(CGAL::squared_distance(old.polycube.point, samples[w].polycube.point));
        length /= double(neighbours[v].size());
        if(!std::isfinite(e0) || !(length > 0))
          return false;
        Sample moved_to;
        auto trial = [&](const Vector_3& step) {
          moved_to = evaluate(onto_polycube(old.polycube.point + step, chart));
          samples[v] = moved_to;
          const double x = energy_around(v, eps, after);
          samples[v] = old;
          return x;
        };
        const double h = 1e-4 * length;
        const double g1 = (trial(h * e1) - e0) / h, g2 = (trial(h * e2) - e0) / h;
        const double gn = std::sqrt(g1 * g1 + g2 * g2);
        if(!std::isfinite(gn) || !(gn > 0))
          return false;
        const Vector_3 direction = (-g1 / gn) * e1 + (-g2 / gn) * e2;
        double step = 0.5 * length;
        for(int k = 0; k < 10; ++k, step *= 0.5) {
          const double x = trial(step * direction);
          if(x < e0 - 1e-4 * step * gn && e0 - x > 1e-10 * e0 && after[0] <= before[0] && after[1] + after[2] <= before[1] + before[2]) {
            samples[v] = moved_to;
            moved[v] = 1;
            return true;
          }
        }
        return false;
      };
      std::vector<char> in_region(n, 0);
      for(std::size_t sweep = 0; sweep < options.untangling_sweeps; ++sweep) {
        std::vector<std::size_t> seeds;
        for(std::size_t f = 0; f < r.triangles.size(); ++f)
          if(side_flipped(f, false) || side_flipped(f, true))
            seeds.insert(seeds.end(), r.triangles[f].begin(), r.triangles[f].end());
        if(seeds.empty())
          break;
        const std::vector<std::size_t> active = internal::k_ring_region(seeds, 2, neighbours, in_region);
        for(std::size_t v : active)
          in_region[v] = 0;
        std::size_t moves = 0;
        for(std::size_t v : active)
          moves += descend(v) ? 1 : 0;
        r.untangle_moves += moves;
        if(moves == 0)
          break;
      }
    }
    r.repaired_vertices = std::size_t(std::count(moved.begin(), moved.end(), char(1)));
  }
  r.source_points.reserve(n);
  r.target_points.reserve(n);
  r.source_locations.reserve(n);
  r.target_locations.reserve(n);
  r.polycube_points.reserve(n);
  for(const Sample& x : samples) {
    r.polycube_points.push_back(x.polycube);
    r.source_locations.push_back(x.source);
    r.target_locations.push_back(x.target);
    r.source_points.push_back(x.source.point);
    r.target_points.push_back(x.target.point);
    r.max_projection = std::max(r.max_projection, x.projection);
  }
  for(std::size_t f = 0; f < r.triangles.size(); ++f) {
    r.polycube_flipped += polycube_flipped(f) ? 1 : 0;
    if(side_flipped(f, false))
      r.source_flipped_triangles.push_back(f);
    if(side_flipped(f, true))
      r.target_flipped_triangles.push_back(f);
  }
  r.source_flipped = r.source_flipped_triangles.size();
  r.target_flipped = r.target_flipped_triangles.size();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

/*!
\brief builds one side of a compatible pair as a mesh.
\tparam TriangleMesh a model of `MutableFaceGraph` with an internal vertex point map whose points
are constructible from three `double` (e.g. `Surface_mesh`)
\param meshes the compatible meshes
\param target_side `false` for the positions on the source, `true` for those on the target
\return the mesh, with the vertices in the order of `meshes` and the faces of `meshes.triangles`
*/
template <class TriangleMesh>
TriangleMesh compatible_mesh(const Compatible_meshes& meshes, bool target_side)
{
  using Point = typename boost::property_traits<
      typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type;
  const auto& src = target_side ? meshes.target_points : meshes.source_points;
  std::vector<Point> points;
  points.reserve(src.size());
  for(const auto& p : src)
    points.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(meshes.triangles.size());
  for(const Index_triangle& t : meshes.triangles)
    polygons.push_back({t[0], t[1], t[2]});
  TriangleMesh tm;
  Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, tm);
  return tm;
}

/*!
\brief The two-sided Hausdorff distances of the two compatible meshes to their originals.
*/
struct Remeshing_hausdorff
{
  Hausdorff_distance source; ///< the source-side mesh against the source (percent of the source's diagonal)
  Hausdorff_distance target; ///< the target-side mesh against the target (percent of the target's diagonal)
};

/*!
\brief measures the two-sided Hausdorff distance of each compatible mesh to its original, in
percent of the original's bounding-box diagonal (`two_sided_Hausdorff_distance()`).
\tparam TriangleMesh a model of `MutableFaceGraph` and `FaceListGraph` with an internal vertex
point map (e.g. `Surface_mesh`)
\param source the source mesh
\param target the target mesh, in its own frame
\param meshes the compatible meshes of the pair (`compatible_remeshing()`)
\param samples_per_face the average number of random samples per face on each side
\return the distances of both sides
\throws Cross_parameterization_error as `two_sided_Hausdorff_distance()`
*/
template <class TriangleMesh>
Remeshing_hausdorff remeshing_hausdorff(const TriangleMesh& source, const TriangleMesh& target,
                                        const Compatible_meshes& meshes, double samples_per_face = 4)
{
  Remeshing_hausdorff h;
  h.source = two_sided_Hausdorff_distance(compatible_mesh<TriangleMesh>(meshes, false), source, samples_per_face);
  h.target = two_sided_Hausdorff_distance(compatible_mesh<TriangleMesh>(meshes, true), target, samples_per_face);
  return h;
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_COMPATIBLE_REMESHING_H
