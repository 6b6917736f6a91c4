// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_PATCH_LAYOUT_H
#define CGAL_POLYCUBE_CROSS_PARAM_PATCH_LAYOUT_H

#include <CGAL/Polycube_cross_param/Distortion_metrics.h>
#include <CGAL/Polycube_cross_param/Error.h>
#include <CGAL/Polycube_cross_param/Polycube_surface.h>
#include <CGAL/Polycube_cross_param/internal/Patch_layout/Layout_checker.h>
#include <CGAL/Polycube_cross_param/internal/Patch_layout/Plane_builder.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <ostream>
#include <queue>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief The reasons why a pair of compatible patch layouts cannot be built.

Every code has its own message (`message(Patch_layout_error_code)`) and kind
(`kind(Patch_layout_error_code)`).
*/
enum class Patch_layout_error_code : int {
  different_polycubes = 1,    ///< the two polycubes do not have the same voxels
  feature_index_out_of_range, ///< a feature pair names a point index outside its point list
  same_vertex_twice,          ///< two feature pairs use the same point index on one polycube
  invalid_point,              ///< a point names no squarelet or has s, t outside [0, 1]
  coincident_features,        ///< two features lie at the same point of one polycube
  feature_on_corner, ///< a feature lies on a polycube corner and its partner not on the same one
  feature_on_edge,   ///< a feature on a polycube edge or where planes meet cannot be placed: its
                     ///< partner not at the same flat vertex where three planes meet, two features
                     ///< in different orders along one edge, or a pair on two different boundary
                     ///< paths
  feature_plane_mismatch,   ///< a feature pair lies in two planes that cannot be developed
                            ///< together (not adjacent, already in two different developed
                            ///< regions, or neither the development of the whole planes nor a
                            ///< local one is embedded)
  unmatchable_cyclic_order, ///< the cyclic orders cannot be matched without soft constraints, which
                            ///< are disabled
  construction_failed,      ///< the construction found no compatible triangulation within its
                            ///< soft-constraint budget
  invalid_result ///< internal: the result failed the independent validity check (never returned)
};

/*!
\brief returns the message of a patch layout error code.
\param code the error code
\return a short, human-readable sentence describing the code
*/
inline const char* message(Patch_layout_error_code code)
{
  using C = Patch_layout_error_code;
  switch(code) {
  case C::different_polycubes:
    return "the two polycubes do not have the same voxels";
  case C::feature_index_out_of_range:
    return "a feature index is out of range";
  case C::same_vertex_twice:
    return "the same point is used by two feature pairs";
  case C::invalid_point:
    return "a feature point is not a valid point on the polycube";
  case C::coincident_features:
    return "two features lie at the same point";
  case C::feature_on_corner:
    return "a feature lies on a polycube corner that its partner is not on";
  case C::feature_on_edge:
    return "a feature on a polycube edge cannot be placed";
  case C::feature_plane_mismatch:
    return "the two features of a pair lie in planes that cannot be developed together";
  case C::unmatchable_cyclic_order:
    return "the cyclic order of the features cannot be matched without soft constraints";
  case C::construction_failed:
    return "no compatible triangulation was found within the soft-constraint budget";
  case C::invalid_result:
    return "the constructed layouts failed the validity check";
  }
  return "unknown patch layout error";
}

/*!
\brief returns whether a patch layout error code is a wrong input or a failure of the method.
\param code the error code
\return `Failure_kind::bad_input` for the input errors, `Failure_kind::method_failed` otherwise
*/
inline Failure_kind kind(Patch_layout_error_code code)
{
  return static_cast<int>(code) <= static_cast<int>(Patch_layout_error_code::feature_on_edge)
             ? Failure_kind::bad_input
             : Failure_kind::method_failed;
}

/*!
\brief Exception thrown when a pair of patch layouts cannot be built.
*/
class Patch_layout_error : public Error
{
public:
  /*!
  \brief constructs an error.
  \param code the error code
  \param detail what exactly is wrong (appended to the code's message)
  \param feature the index of the feature pair concerned, or `std::size_t(-1)`
  */
  Patch_layout_error(Patch_layout_error_code code, const std::string& detail,
                     std::size_t feature = static_cast<std::size_t>(-1))
      : Error(Polycube_cross_param::kind(code), std::string(Polycube_cross_param::message(code)) +
                                                    (detail.empty() ? "" : ": " + detail)),
        code_(code), feature_(feature)
  {
  }
  /// \return the error code.
  Patch_layout_error_code code() const noexcept { return code_; }
  /// \return the index of the feature pair concerned, or `std::size_t(-1)`.
  std::size_t feature() const noexcept { return feature_; }

private:
  Patch_layout_error_code code_;
  std::size_t feature_;
};

/// What a layout vertex is.
enum class Layout_vertex_kind {
  hard_feature,    ///< a feature pair given by the user
  corner,          ///< a polycube corner (cone angle not 2 pi)
  plane_vertex,    ///< a flat surface vertex where three or more planes meet (a turn of a plane's
                   ///< boundary)
  soft_constraint, ///< a pair of points added by the construction so that both layouts become
                   ///< triangulations
  steiner          ///< a pair of points added by refinement
};

/// A vertex of the two layouts: one point on each polycube.
struct Layout_vertex
{
  Layout_vertex_kind kind = Layout_vertex_kind::hard_feature; ///< what it is
  std::array<std::array<double, 3>, 2>
      position{}; ///< its 3D position on polycube 0 and on polycube 1
  std::size_t feature = static_cast<std::size_t>(-1); ///< the feature pair index for a hard feature
};

/// A straight piece of a path inside one plane (3D end points on that plane).
struct Path_piece
{
  std::size_t plane = 0;          ///< the plane id (the same on both polycubes)
  std::array<double, 3> source{}; ///< first end point
  std::array<double, 3> target{}; ///< last end point
};

/*!
\brief A path of the layouts between two layout vertices, with its embedding on each polycube:
one piece (inside one plane) or two (inside two adjacent planes, bending on their shared edge).
*/
struct Layout_path
{
  std::size_t source = 0;                        ///< first vertex
  std::size_t target = 0;                        ///< last vertex
  std::array<std::vector<Path_piece>, 2> pieces; ///< its pieces on polycube 0 and polycube 1
};

/*!
\brief A patch: a triangle of both layouts, counterclockwise seen from outside, inside one plane
or inside a region of planes developed together (a plane and some planes adjacent to it, each
rotated around its common line with the first).
*/
struct Layout_patch
{
  std::array<std::size_t, 3> vertices{}; ///< its corners (layout vertices)
  std::array<std::size_t, 3> paths{};    ///< its sides: path `i` joins corner `i` to corner `i+1`
  /// The plane of its region whose frame the region is developed in (the plane holding it on
  /// both polycubes when the region is one plane).
  std::size_t plane = 0;
  /// The other planes of its region, each adjacent to `plane` and developed into its frame;
  /// empty when the region is one plane.
  std::vector<std::size_t> developed_planes;
};

/// The verdict of the independent validity check (`Patch_layout::validity()`).
struct Layout_validity
{
  bool valid = false;    ///< whether the two layouts are valid and compatible
  std::string problem;   ///< the first problem found, empty when valid
  std::size_t faces = 0; ///< the number of faces traced from the common rotation system
};

/// Where a point lies in a layout.
struct Layout_location
{
  std::size_t patch = 0; ///< the patch holding it
  std::array<double, 3> barycentric{
      {1, 0, 0}}; ///< its barycentric coordinates in the developed patch
};

/// Options of the patch layout construction.
struct Patch_layout_options
{
  /// The largest number of soft-constraint pairs added in one plane; 0 disables soft constraints
  /// (then a plane whose cyclic orders cannot be matched fails with `unmatchable_cyclic_order`).
  std::size_t max_soft_constraints_per_plane = 64;
  /// Run the independent validity check on the result and throw `invalid_result` when it fails.
  bool check_result = true;
  /// The construction strategies tried in turn on each plane, the first that succeeds is kept:
  /// each value is a clearance margin; a positive margin also rejects (in floating point) paths
  /// passing closer than margin times their length to another vertex or leaving a vertex at an
  /// angle below margin (radians) to another path; 0 relies on exact validity alone.
  std::vector<double> clearance_margins{{1e-2, 0.0}};
  /// After the greedy strategies, try the sounder start of ALGORITHM.md section 4 on a plane they
  /// failed on: the features of polycube 1 placed at the canonical images of those of polycube 0
  /// (same squarelet, same s, t), the plane triangulated, then each feature moved in a straight
  /// line to its place on polycube 1, flipping the path it would cross when the flip is valid on
  /// both polycubes.
  bool canonical_start = true;
  /// The orders in which the pairs of planes to develop together (feature pairs lying in two
  /// planes) are tried, which decides which planes end up in which developed region: the given
  /// order, the reverse, then shuffled orders (fixed seeds) up to this many in all; the first
  /// order's error is reported when all fail (24 orders measured no gain over 6 on the stress
  /// configurations and camel/horse).
  std::size_t join_orders = 6;
};

/// Options of the optimization of the layouts (soft-constraint relaxation and Steiner refinement).
struct Layout_optimization_options
{
  /// The weight of the area term in Degener's energy \f$e_{angle}\,e_{area}^{\theta}\f$.
  double theta = 1.0;
  /// Rounds over all movable vertices in the relaxation.
  std::size_t iterations = 10;
  /// Refinement: the largest number of Steiner pairs inserted.
  std::size_t steiner_budget = 20;
  /// Refinement: patches whose energy is below this value are not refined (the minimum is
  /// \f$2^{1+\theta}\f$, 4 for \f$\theta = 1\f$).
  double energy_threshold = 4.4;
  /// With metrics (`Patch_layout::set_metrics()`): each patch's developed triangle is cut into
  /// `metric_subdivisions`\f$^2\f$ equal triangles and its energy is their mean weighted by the
  /// metric area, each measured at its centroid (1: the patch's centroid alone). Used by
  /// `compute_feature_cross_map()`, which passes it to `set_metrics()`.
  std::size_t metric_subdivisions = 4;
};

/*!
\brief A metric on a polycube surface for the layouts' energy, e.g. a mesh's metric pulled back
through its polycube map: at a point of the surface, the Gram matrix
\f$(\langle J d_0, J d_0\rangle, \langle J d_0, J d_1\rangle, \langle J d_1, J d_1\rangle)\f$ of two
unit tangent directions \f$d_0, d_1\f$ (3D vectors) under the map's Jacobian \f$J\f$.
*/
using Layout_metric = std::function<std::array<double, 3>(
    const std::array<double, 3>& point, const std::array<std::array<double, 3>, 2>& directions)>;

/// What an optimization step did: the layouts' energy before and after (`Patch_layout::energy()`).
struct Layout_optimization_report
{
  double energy_before = 0; ///< the energy before
  double energy_after = 0;  ///< the energy after
  std::size_t changes =
      0; ///< accepted vertex moves (relaxation) or Steiner pairs kept (refinement)
};

/*!
\brief A pair of compatible patch layouts on two polycube surfaces with the same voxels: one
connectivity, two embeddings (ALGORITHM.md section 4, Kraevoy & Sheffer 2004).

Vertices are the hard feature pairs, every polycube corner and every flat vertex where three or
more planes meet (both correspond canonically), and soft constraints added by the construction.
Paths are straight segments inside one plane, or, for a feature pair whose two points lie in two
adjacent planes, straight in the development of those two planes around their common line (the
second plane rotated into the first one's plane): such a path is stored as two pieces bending on
the polycube edge between them. Patches are triangles inside one plane or inside such a region
of developed planes, so each develops isometrically into a planar triangle.

Construction, region by region (a region is one plane, or a centre plane with some adjacent
planes, pairwise not adjacent, developed into its frame when feature pairs lie in two of them;
the regions and their boundaries are the same on both polycubes): the region's boundary paths are
fixed, then greedy shortest-first path insertion valid in both layouts (exact predicates in the
region's developed coordinates: inside the region, crossing from the centre to a developed plane
at most once and only where they are glued, no crossing, no vertex on the path, the same cyclic
order at both ends, no blocking: every other component of the region's graph on the same side of
the new path on both polycubes), then soft-constraint pairs in matching faces that are not
triangles until both are triangulations. A region is kept only when its development is embedded
(checked exactly on both polycubes); a feature pair whose planes cannot join one region fails with
`feature_plane_mismatch`.

When the development of whole planes overlaps itself, a local development is tried: the centre
with only the cells of the other plane between their common line and the features lying in both
(the union of those features' columns of cells, their bounding rectangle, or the widest rectangle
of full columns, in that order), the rest of that plane a region of its own; the cut between the
two parts is made of boundary paths whose ends and turns are layout vertices at grid vertices
(the same on both polycubes). A local development needs the rest of the plane connected, both
developments embedded on both polycubes and no feature on the cut or split between the two parts.

Features on polycube edges and corners (issue 7 Deliver 5): a feature pair on the same polycube
corner, or on the same flat vertex where three planes meet, on both polycubes is that structure
vertex. A feature point inside a polycube edge (or at a grid vertex of only two planes) lies in
both planes of that edge, and its paths leave it into both: when the pair's two points lie on
one straight run of the same edge, the feature splits the boundary path along that run (the two
regions on either side both have it on their boundary, and features on one run must come in the
same order on both polycubes); otherwise the two planes of the edge are developed together (as
for a pair in two adjacent planes), so that the feature lies on the common line inside the
region, with a plane of its partner's joined too when the two points share no plane.

\tparam GeomTraits the kernel of the polycube surfaces
*/
template <class GeomTraits = Exact_predicates_inexact_constructions_kernel> class Patch_layout
{
public:
  /// The polycube surface type.
  using Surface = Polycube_surface<GeomTraits>;

  /*!
  \brief builds compatible patch layouts for feature pairs on two polycubes with the same voxels.
  \param surface0 the first polycube surface
  \param surface1 the second polycube surface (same voxels, any grid-line coordinates)
  \param points0 candidate feature points on the first polycube
  \param points1 candidate feature points on the second polycube
  \param features the feature pairs: (index into `points0`, index into `points1`)
  \param options the options
  \throws Patch_layout_error with the code saying what went wrong
  */
  Patch_layout(const Surface& surface0, const Surface& surface1,
               const std::vector<Polycube_point>& points0,
               const std::vector<Polycube_point>& points1,
               const std::vector<std::pair<std::size_t, std::size_t>>& features,
               const Patch_layout_options& options = Patch_layout_options())
  {
    surfaces_[0] = std::make_shared<const Surface>(surface0);
    surfaces_[1] = std::make_shared<const Surface>(surface1);
    for(int k = 0; k < 2; ++k)
      geometry_[k] = std::make_shared<const Geometry>(*surfaces_[k]);
    build(points0, points1, features, options);
  }

  /*!
  \brief returns one of the two polycube surfaces.
  \param k 0 or 1
  \return the surface
  */
  const Surface& surface(int k) const { return *surfaces_.at(k); }

  /// \return the layout vertices.
  const std::vector<Layout_vertex>& vertices() const { return vertices_; }
  /// \return the paths.
  const std::vector<Layout_path>& paths() const { return paths_; }
  /// \return the patches.
  const std::vector<Layout_patch>& patches() const { return patches_; }

  /*!
  \brief returns the layout vertex of a feature pair.
  \param feature the index of the pair in the constructor's `features`
  \return the vertex id
  */
  std::size_t feature_vertex(std::size_t feature) const { return feature_vertex_.at(feature); }

  /*!
  \brief returns how many planes each construction strategy triangulated.
  \return for strategy `i` (index into `Patch_layout_options::clearance_margins`, then the
          sounder start), the number of planes it succeeded on; strategies never used are absent
  */
  const std::map<std::size_t, std::size_t>& strategy_use() const { return strategy_use_; }

  /// \return the number of regions made of several planes developed together (for feature pairs
  /// lying in two different planes).
  std::size_t number_of_developed_regions() const { return developed_regions_; }

  /// \return the number of those regions that develop only the cells of a plane near its common
  /// line with the region's centre (the rest of that plane being a region of its own).
  std::size_t number_of_local_developments() const { return local_regions_; }

  /// \return the number of soft-constraint pairs added.
  std::size_t number_of_soft_constraints() const
  {
    return static_cast<std::size_t>(
        std::count_if(vertices_.begin(), vertices_.end(), [](const Layout_vertex& v) {
          return v.kind == Layout_vertex_kind::soft_constraint;
        }));
  }

  /*!
  \brief checks the two layouts independently of their construction, with exact predicates.

  Checked: every vertex on the surface (inside a plane, inside an edge of two planes, or at a
  grid vertex); every corner a layout vertex; a vertex at a grid vertex where three or more
  planes meet the same one on both polycubes; path pieces chained, inside their planes; paths meeting only at
  shared end vertices; no vertex on a path it does not end; the same cyclic order of paths around
  every vertex on both polycubes (quadrants around grid vertices, so the cone angle counts, and
  the two half-planes around a point inside a polycube edge); a
  connected graph whose faces, traced from the common rotation system, are triangles with
  V - E + F = 2 - 2 genus; each face a positive triangle of one plane on both polycubes; and the
  stored patches are exactly these faces.
  \return the verdict
  */
  Layout_validity validity() const
  {
    using namespace internal::Patch_layout_impl;
    Layout_checker<Surface, Layout_vertex, Layout_path> checker(
        {{geometry_[0].get(), geometry_[1].get()}}, vertices_, paths_);
    const Check_result r = checker.run();
    Layout_validity out;
    out.valid = r.valid;
    out.problem = r.problem;
    out.faces = r.faces;
    if(out.valid) {
      auto canon = [](std::array<std::size_t, 3> t) {
        std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
        return t;
      };
      std::set<std::array<std::size_t, 3>> traced, stored;
      for(const auto& t : r.triangles)
        traced.insert(canon(t));
      for(const Layout_patch& p : patches_)
        stored.insert(canon(p.vertices));
      if(traced != stored || stored.size() != patches_.size()) {
        out.valid = false;
        out.problem = "the stored patches are not the faces of the layouts";
      }
    }
    return out;
  }

  /// \return whether `validity()` finds the layouts valid.
  bool is_valid() const { return validity().valid; }

  /*!
  \brief finds the patch holding a point of one polycube and its barycentric coordinates.
  \param k the polycube (0 or 1)
  \param q a point on that polycube
  \return the patch and the barycentric coordinates in its developed triangle (clamped to be
          non-negative, summing to 1)
  */
  Layout_location locate(int k, const Polycube_point& q) const
  {
    const typename GeomTraits::Point_3 p = surface(k).point(q);
    const std::size_t plane = surface(k).plane_map()[q.squarelet];
    const internal::Patch_layout_impl::P3 p3{
        {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
    Layout_location best;
    double best_min = -std::numeric_limits<double>::infinity();
    for(std::size_t t : patches_of_plane_[plane]) {
      const auto& U = unfolding(k, t);
      if(U.restricted() && !U.contains(p3))
        continue; // the other part of a locally developed plane
      const std::array<double, 2> X = U.raw(p3);
      const double x = X[0], y = X[1];
      const std::array<std::size_t, 3>& tv = patches_[t].vertices;
      const std::array<double, 2> A = U.raw(vertices_[tv[0]].position[k]),
                                  B = U.raw(vertices_[tv[1]].position[k]),
                                  C = U.raw(vertices_[tv[2]].position[k]);
      const double det = (B[0] - A[0]) * (C[1] - A[1]) - (B[1] - A[1]) * (C[0] - A[0]);
      if(det == 0)
        continue;
      const double b1 = ((x - A[0]) * (C[1] - A[1]) - (y - A[1]) * (C[0] - A[0])) / det;
      const double b2 = ((B[0] - A[0]) * (y - A[1]) - (B[1] - A[1]) * (x - A[0])) / det;
      const double b0 = 1 - b1 - b2;
      const double m = (std::min)({b0, b1, b2});
      if(m > best_min) {
        best_min = m;
        best.patch = t;
        best.barycentric = {{b0, b1, b2}};
      }
    }
    double sum = 0;
    for(double& b : best.barycentric) {
      b = (std::max)(0.0, b);
      sum += b;
    }
    for(double& b : best.barycentric)
      b /= sum;
    return best;
  }

  /*!
  \brief develops the corners of a patch into the frame its region is developed in on one
  polycube.

  The frame is the raw (u, v) frame of the plane `Layout_patch::plane` (the two axes after its
  normal axis, in cyclic order); its other planes are rotated into it around their common line
  with that plane, and a plane of which the region keeps only some cells is developed as the
  region does (the side of the common line it is glued on). So, seen from outside, the corners
  turn counterclockwise when that plane's normal points along its axis and clockwise otherwise.
  \param k the polycube (0 or 1)
  \param t the patch index
  \return the developed (u, v) coordinates of its three corners, in the order of
          `Layout_patch::vertices`
  */
  std::array<std::array<double, 2>, 3> developed_corners(int k, std::size_t t) const
  {
    const auto& U = unfolding(k, t);
    std::array<std::array<double, 2>, 3> out{};
    for(int i = 0; i < 3; ++i)
      out[i] = U.raw(vertices_[patches_.at(t).vertices[i]].position[k]);
    return out;
  }

  /*!
  \brief maps a point of one polycube to the other through the layouts: same patch, same
  barycentric coordinates.
  \param k the polycube of `q` (0 or 1)
  \param q a point on that polycube
  \return its image on polycube `1 - k`
  */
  Polycube_point map(int k, const Polycube_point& q) const
  {
    const Layout_location l = locate(k, q);
    const auto& U = unfolding(1 - k, l.patch);
    std::array<double, 2> r{{0, 0}};
    for(int i = 0; i < 3; ++i) {
      const std::array<double, 2> c = U.raw(vertices_[patches_[l.patch].vertices[i]].position[1 - k]);
      r[0] += l.barycentric[i] * c[0];
      r[1] += l.barycentric[i] * c[1];
    }
    // Exactly on a plane of the patch's region (folded back from the development).
    const internal::Patch_layout_impl::P3 p = U.lift(r);
    return surface(1 - k).locate(typename GeomTraits::Point_3(p[0], p[1], p[2]));
  }

  /*!
  \brief writes one of the two layouts in OFF format: the layout vertices at their positions on
  that polycube and one triangle per patch (the same vertex and face order for both polycubes).
  \param out the stream
  \param k the polycube (0 or 1)
  \return `out`
  */
  std::ostream& write_off(std::ostream& out, int k) const
  {
    out.precision(17);
    out << "OFF\n" << vertices_.size() << ' ' << patches_.size() << " 0\n";
    for(const Layout_vertex& v : vertices_)
      out << v.position[k][0] << ' ' << v.position[k][1] << ' ' << v.position[k][2] << '\n';
    for(const Layout_patch& p : patches_)
      out << "3 " << p.vertices[0] << ' ' << p.vertices[1] << ' ' << p.vertices[2] << '\n';
    return out;
  }

  /*!
  \brief returns the energy of the map between the two layouts (each patch of polycube 0 onto
  its partner, affine in the developed triangles).

  It is the area-weighted mean of Degener's energy \f$e_{angle}\,e_{area}^{\theta}\f$ (not
  halved, at least \f$2^{1+\theta}\f$) after scaling polycube 1 to the area of polycube 0; the
  weight of a patch is the mean of its two areas. It is measured in the polycubes' own flat
  metric, or through the metrics given to `set_metrics()` (e.g. through the maps from meshes).
  \param theta the weight of the area term
  \return the energy; infinity when a patch is degenerate or flipped
  */
  double energy(double theta = 1.0) const
  {
    const double sc = scale();
    double num = 0, den = 0;
    for(std::size_t t = 0; t < patches_.size(); ++t) {
      const std::array<double, 2> ew = patch_energy(t, theta, sc);
      num += ew[0] * ew[1];
      den += ew[1];
    }
    return den > 0 ? num / den : 0.0;
  }

  /*!
  \brief measures `energy()`, `relax()` and `refine()` through two metrics instead of the
  polycubes' flat metric: each patch's map is then the mesh map
  \f$G_1^{1/2} A\, G_0^{-1/2}\f$ (\f$A\f$ the affine map between its developed triangles, \f$G_k\f$
  the metric of polycube `k` at corresponding points of the two triangles), integrated over the
  patch: its triangle is cut into `subdivisions`\f$^2\f$ equal triangles, each measured at its
  centroid (on both polycubes: the same barycentric point) and weighted by its metric area on
  polycube 0 (samples where a metric is degenerate are skipped). Polycube 1 is scaled to the
  total metric area of polycube 0, and the weight of a patch is its mean metric area.
  \param metric0 the metric on polycube 0
  \param metric1 the metric on polycube 1
  \param subdivisions the subdivisions of a patch side (at least 1; 1 measures the centroid)
  */
  void set_metrics(const Layout_metric& metric0, const Layout_metric& metric1,
                   std::size_t subdivisions = 4)
  {
    metrics_ = {{metric0, metric1}};
    metric_subdivisions_ = (std::max)(std::size_t(1), subdivisions);
    metric_scale_ = 1;
    double a[2] = {0, 0};
    for(std::size_t t = 0; t < patches_.size(); ++t)
      for(int k = 0; k < 2; ++k) {
        double density = 0;
        const std::vector<std::array<double, 3>> bs = metric_samples();
        for(const std::array<double, 3>& b : bs)
          density += std::sqrt((std::max)(0.0, det2(metric_at(t, k, b))));
        a[k] += density / static_cast<double>(bs.size()) * patch_area(t, k);
      }
    metric_scale_ = a[1] > 0 ? std::sqrt(a[0] / a[1]) : 1.0;
  }

  /// goes back to the polycubes' flat metric for `energy()`, `relax()` and `refine()`.
  void clear_metrics()
  {
    metrics_ = {{Layout_metric(), Layout_metric()}};
    metric_scale_ = 1;
  }

  /// \return whether metrics are set (`set_metrics()`).
  bool has_metrics() const { return static_cast<bool>(metrics_[0]); }

  /*!
  \brief moves the soft constraints and Steiner vertices on both polycubes (symmetrically: in
  turn on each) to lower the energy of their patches, keeping the layouts valid; hard features,
  corners and plane vertices stay.

  Each move is a step along the numerical gradient of the vertex's patch energies with
  backtracking, accepted when the energy drops and every incident patch stays a positive
  triangle (exact orientation) inside the plane; the whole relaxation is undone if the
  independent check fails at the end.
  \param options the options (`theta`, `iterations`)
  \return the energy before and after, and the number of accepted moves
  */
  Layout_optimization_report
  relax(const Layout_optimization_options& options = Layout_optimization_options())
  {
    Layout_optimization_report r;
    r.energy_before = energy(options.theta);
    const std::vector<Layout_vertex> vbak = vertices_;
    const std::vector<Layout_path> pbak = paths_;
    std::vector<std::size_t> movable;
    for(std::size_t v = 0; v < vertices_.size(); ++v)
      if(vertices_[v].kind == Layout_vertex_kind::soft_constraint ||
         vertices_[v].kind == Layout_vertex_kind::steiner)
        movable.push_back(v);
    for(std::size_t it = 0; it < options.iterations; ++it)
      for(std::size_t v : movable)
        for(int k = 0; k < 2; ++k)
          r.changes += move_vertex(v, k, options.theta) ? 1 : 0;
    if(!validity().valid) {
      vertices_ = vbak;
      paths_ = pbak;
      r.changes = 0;
    }
    r.energy_after = energy(options.theta);
    return r;
  }

  /*!
  \brief refines the layouts with Steiner vertices where the energy is highest.

  A priority queue holds the patches by energy; for the worst one above `energy_threshold`,
  its longest side inside a plane (length summed on both polycubes) is split at its midpoint on
  both polycubes (its two patches become four; the map is unchanged), the new vertex is relaxed,
  and the insertion is kept only when the energy of the layouts drops; up to `steiner_budget`
  insertions. Every kept insertion leaves the layouts valid (checked).
  \param options the options (`theta`, `steiner_budget`, `energy_threshold`, `iterations` for
         the new vertex)
  \return the energy before and after, and the number of Steiner pairs kept
  */
  Layout_optimization_report
  refine(const Layout_optimization_options& options = Layout_optimization_options())
  {
    Layout_optimization_report r;
    r.energy_before = energy(options.theta);
    double current = r.energy_before;
    const double sc = scale();
    std::priority_queue<std::pair<double, std::size_t>> queue;
    for(std::size_t t = 0; t < patches_.size(); ++t)
      queue.push({patch_energy(t, options.theta, sc)[0], t});
    std::size_t tries = 0;
    while(!queue.empty() && r.changes < options.steiner_budget &&
          tries < 4 * options.steiner_budget + 4) {
      const std::pair<double, std::size_t> top = queue.top();
      queue.pop();
      if(top.first < options.energy_threshold)
        break;
      if(top.second >= patches_.size() ||
         patch_energy(top.second, options.theta, sc)[0] != top.first)
        continue; // stale entry
      ++tries;
      const std::vector<Layout_vertex> vbak = vertices_;
      const std::vector<Layout_path> pbak = paths_;
      const std::vector<Layout_patch> tbak = patches_;
      const std::vector<std::vector<std::size_t>> qbak = patches_of_plane_;
      const std::size_t m = split_longest_side(top.second);
      if(m == internal::Patch_layout_impl::npos)
        continue;
      for(std::size_t it = 0; it < options.iterations; ++it)
        for(int k = 0; k < 2; ++k)
          move_vertex(m, k, options.theta);
      const double e = energy(options.theta);
      if(e < current && validity().valid) {
        current = e;
        ++r.changes;
        for(std::size_t t = 0; t < patches_.size(); ++t)
          for(std::size_t c : patches_[t].vertices)
            if(c == m)
              queue.push({patch_energy(t, options.theta, sc)[0], t});
      } else {
        vertices_ = vbak;
        paths_ = pbak;
        patches_ = tbak;
        patches_of_plane_ = qbak;
      }
    }
    r.energy_after = energy(options.theta);
    return r;
  }

private:
  using Geometry = internal::Patch_layout_impl::Plane_geometry<Surface>;

  // The development of the region holding patch t on polycube k.
  const internal::Patch_layout_impl::Unfolding<Surface>& unfolding(int k, std::size_t t) const
  {
    return unfoldings_[k].at(patches_[t].plane);
  }

  // The factor bringing the area of polycube 1 to that of polycube 0.
  double scale() const
  {
    if(has_metrics())
      return metric_scale_;
    double a[2] = {0, 0};
    for(int k = 0; k < 2; ++k)
      for(std::size_t t = 0; t < patches_.size(); ++t)
        a[k] += patch_area(t, k);
    return a[1] > 0 ? std::sqrt(a[0] / a[1]) : 1.0;
  }

  double patch_area(std::size_t t, int k) const
  {
    const Layout_patch& p = patches_[t];
    const auto& U = unfolding(k, t);
    const std::array<double, 2> A = U.raw(vertices_[p.vertices[0]].position[k]),
                                B = U.raw(vertices_[p.vertices[1]].position[k]),
                                C = U.raw(vertices_[p.vertices[2]].position[k]);
    const double det = (B[0] - A[0]) * (C[1] - A[1]) - (B[1] - A[1]) * (C[0] - A[0]);
    return 0.5 * std::abs(det);
  }

  bool patch_positive(std::size_t t, int k) const
  {
    const Layout_patch& p = patches_[t];
    const auto& U = unfolding(k, t);
    // Raw (u, v) frame of the region's first plane: clockwise seen from outside when its sign is
    // negative.
    return CGAL::orientation(U.point_exact(vertices_[p.vertices[0]].position[k]),
                             U.point_exact(vertices_[p.vertices[1]].position[k]),
                             U.point_exact(vertices_[p.vertices[2]].position[k])) ==
           (surface(k).planes()[p.plane].sign > 0 ? CGAL::LEFT_TURN : CGAL::RIGHT_TURN);
  }

  // {Degener energy, weight} of one patch.
  static double det2(const std::array<double, 3>& g) { return g[0] * g[2] - g[1] * g[1]; }

  // The barycentric centroids of the metric_subdivisions_^2 equal triangles of a patch.
  std::vector<std::array<double, 3>> metric_samples() const
  {
    const std::size_t m = metric_subdivisions_;
    const double h = 1.0 / static_cast<double>(m);
    std::vector<std::array<double, 3>> out;
    for(std::size_t i = 0; i < m; ++i)
      for(std::size_t j = 0; i + j < m; ++j) {
        const double x = (static_cast<double>(i) + 1.0 / 3) * h,
                     y = (static_cast<double>(j) + 1.0 / 3) * h;
        out.push_back({{1 - x - y, x, y}});
        if(i + j + 2 <= m) {
          const double xd = (static_cast<double>(i) + 2.0 / 3) * h,
                       yd = (static_cast<double>(j) + 2.0 / 3) * h;
          out.push_back({{1 - xd - yd, xd, yd}});
        }
      }
    return out;
  }

  // The metric of polycube k at the barycentric point b of patch t, in the developed frame of
  // its region.
  std::array<double, 3> metric_at(std::size_t t, int k, const std::array<double, 3>& b) const
  {
    const auto& U = unfolding(k, t);
    std::array<double, 2> c{{0, 0}};
    for(int i = 0; i < 3; ++i) {
      const std::array<double, 2> x = U.raw(vertices_[patches_[t].vertices[i]].position[k]);
      c[0] += b[i] * x[0];
      c[1] += b[i] * x[1];
    }
    const internal::Patch_layout_impl::P3 x = U.lift(c);
    return metrics_[k](x, U.tangent_axes(x));
  }

  // {Degener energy, weight} of the mesh map of patch t through the metrics, integrated over
  // the patch (metric_samples()).
  std::array<double, 2> metric_patch_energy(std::size_t t, double theta, double sc) const
  {
    const Layout_patch& p = patches_[t];
    std::array<std::array<double, 2>, 3> a, b;
    for(int i = 0; i < 3; ++i) {
      a[i] = unfolding(0, t).raw(vertices_[p.vertices[i]].position[0]);
      b[i] = unfolding(1, t).raw(vertices_[p.vertices[i]].position[1]);
    }
    const double inf = std::numeric_limits<double>::infinity();
    if(!patch_positive(t, 0) || !patch_positive(t, 1))
      return {{inf, 0.5 * (patch_area(t, 0) + sc * sc * patch_area(t, 1))}};
    // A = E1 E0^-1 with E the edge matrices (columns b1 - b0, b2 - b0).
    const double e00 = a[1][0] - a[0][0], e01 = a[2][0] - a[0][0], e10 = a[1][1] - a[0][1],
                 e11 = a[2][1] - a[0][1];
    const double f00 = b[1][0] - b[0][0], f01 = b[2][0] - b[0][0], f10 = b[1][1] - b[0][1],
                 f11 = b[2][1] - b[0][1];
    const double de = e00 * e11 - e01 * e10;
    if(de == 0)
      return {{inf, 0.5 * (patch_area(t, 0) + sc * sc * patch_area(t, 1))}};
    const double i00 = e11 / de, i01 = -e01 / de, i10 = -e10 / de, i11 = e00 / de;
    const double A00 = f00 * i00 + f01 * i10, A01 = f00 * i01 + f01 * i11,
                 A10 = f10 * i00 + f11 * i10, A11 = f10 * i01 + f11 * i11;
    const double s2 = sc * sc;
    double esum = 0, d0sum = 0, d1sum = 0;
    const std::vector<std::array<double, 3>> bs = metric_samples();
    for(const std::array<double, 3>& bc : bs) {
      const std::array<double, 3> g0 = metric_at(t, 0, bc), g1 = metric_at(t, 1, bc);
      const double d0 = det2(g0), d1 = det2(g1);
      if(!(d0 > 0) || !(d1 > 0))
        continue; // a degenerate sample
      // H = sc^2 A^T G1 A; the squared singular values are the eigenvalues of G0^-1 H.
      const double G00 = g1[0], G01 = g1[1], G11 = g1[2];
      const double GA00 = G00 * A00 + G01 * A10, GA01 = G00 * A01 + G01 * A11,
                   GA10 = G01 * A00 + G11 * A10, GA11 = G01 * A01 + G11 * A11;
      const double H00 = s2 * (A00 * GA00 + A10 * GA10), H01 = s2 * (A00 * GA01 + A10 * GA11),
                   H11 = s2 * (A01 * GA01 + A11 * GA11);
      const double N00 = (g0[2] * H00 - g0[1] * H01) / d0,
                   N11 = (-g0[1] * H01 + g0[0] * H11) / d0;
      const double tr = N00 + N11, dt = (H00 * H11 - H01 * H01) / d0;
      const double disc = std::sqrt((std::max)(0.0, 0.25 * tr * tr - dt));
      const double l1 = 0.5 * tr + disc, l2 = 0.5 * tr - disc;
      if(!(l2 > 0))
        return {{inf, 0.5 * (patch_area(t, 0) + s2 * patch_area(t, 1))}};
      const double w0 = std::sqrt(d0);
      esum += w0 * degener_energy(std::sqrt(l1), std::sqrt(l2), theta);
      d0sum += w0;
      d1sum += std::sqrt(d1);
    }
    const double n = static_cast<double>(bs.size());
    const double w = 0.5 * (d0sum / n * patch_area(t, 0) + s2 * d1sum / n * patch_area(t, 1));
    if(!(d0sum > 0))
      return {{inf, 0.5 * (patch_area(t, 0) + s2 * patch_area(t, 1))}};
    return {{esum / d0sum, w}};
  }

  std::array<double, 2> patch_energy(std::size_t t, double theta, double sc) const
  {
    if(has_metrics())
      return metric_patch_energy(t, theta, sc);
    using P = typename GeomTraits::Point_3;
    const Layout_patch& p = patches_[t];
    std::array<P, 3> a, b;
    for(int i = 0; i < 3; ++i) { // in the developed frames (the same mirror on both sides)
      const std::array<double, 2> x = unfolding(0, t).raw(vertices_[p.vertices[i]].position[0]);
      const std::array<double, 2> y = unfolding(1, t).raw(vertices_[p.vertices[i]].position[1]);
      a[i] = P(x[0], x[1], 0);
      b[i] = P(sc * y[0], sc * y[1], 0);
    }
    const double w = 0.5 * (patch_area(t, 0) + sc * sc * patch_area(t, 1));
    if(!patch_positive(t, 0) || !patch_positive(t, 1))
      return {{std::numeric_limits<double>::infinity(), w}};
    const std::array<double, 4> sv =
        triangle_map_singular_values(a[0], a[1], a[2], b[0], b[1], b[2]);
    return {{degener_energy(sv[0], sv[1], theta), w}};
  }

  std::vector<std::size_t> incident_patches(std::size_t v) const
  {
    std::vector<std::size_t> out;
    for(std::size_t t = 0; t < patches_.size(); ++t)
      if(patches_[t].vertices[0] == v || patches_[t].vertices[1] == v ||
         patches_[t].vertices[2] == v)
        out.push_back(t);
    return out;
  }

  void set_position(std::size_t v, int k, const std::array<double, 3>& x)
  {
    vertices_[v].position[k] = x;
    for(Layout_path& p : paths_) {
      if(p.source == v)
        p.pieces[k].front().source = x;
      if(p.target == v)
        p.pieces[k].back().target = x;
    }
  }

  // One gradient step with backtracking for vertex v on polycube k; returns whether it moved.
  bool move_vertex(std::size_t v, int k, double theta)
  {
    using namespace internal::Patch_layout_impl;
    const std::vector<std::size_t> star = incident_patches(v);
    if(star.empty())
      return false;
    const double sc = scale();
    const std::size_t plane = patches_[star.front()].plane;
    for(std::size_t t : star)
      if(patches_[t].plane != plane || !patches_[t].developed_planes.empty())
        return false; // only vertices inside one single-plane region move
    const int a = surface(k).planes()[plane].axis, u = (a + 1) % 3, w = (a + 2) % 3;
    auto local = [&]() {
      double e = 0;
      for(std::size_t t : star) {
        const std::array<double, 2> ew = patch_energy(t, theta, sc);
        e += ew[0] * ew[1];
      }
      return e;
    };
    const std::array<double, 3> x0 = vertices_[v].position[k];
    double len = std::numeric_limits<double>::infinity();
    for(std::size_t t : star)
      for(std::size_t c : patches_[t].vertices)
        if(c != v) {
          const auto& y = vertices_[c].position[k];
          len = (std::min)(len, std::hypot(y[u] - x0[u], y[w] - x0[w]));
        }
    const double e0 = local();
    if(!(e0 < std::numeric_limits<double>::infinity()))
      return false;
    const double h = 1e-6 * len;
    std::array<double, 2> grad{{0, 0}};
    for(int d = 0; d < 2; ++d) {
      std::array<double, 3> x = x0;
      x[d == 0 ? u : w] += h;
      set_position(v, k, x);
      const double ep = local();
      x[d == 0 ? u : w] -= 2 * h;
      set_position(v, k, x);
      const double em = local();
      grad[d] = (ep - em) / (2 * h);
    }
    set_position(v, k, x0);
    const double gn = std::hypot(grad[0], grad[1]);
    if(!(gn > 0) || !std::isfinite(gn))
      return false;
    double step = 0.25 * len;
    for(int tries = 0; tries < 12; ++tries, step *= 0.5) {
      std::array<double, 3> x = x0;
      x[u] -= step * grad[0] / gn;
      x[w] -= step * grad[1] / gn;
      const Point_class c = geometry_[k]->classify(x);
      if(c.kind != Point_class::plane_interior || c.plane != plane ||
         !unfolding(k, star.front()).contains(x))
        continue;
      set_position(v, k, x);
      bool ok = true;
      for(std::size_t t : star)
        ok = ok && patch_positive(t, k);
      if(ok && local() < e0)
        return true;
      set_position(v, k, x0);
    }
    return false;
  }

  // Splits the longest side inside a plane of patch t and of its neighbour at the midpoints.
  std::size_t split_longest_side(std::size_t t)
  {
    using namespace internal::Patch_layout_impl;
    std::size_t best = npos;
    double best_len = -1;
    for(int i = 0; i < 3; ++i) {
      const std::size_t e = patches_[t].paths[i];
      if(e < boundary_planes_.size())
        continue; // on a polycube edge
      double len = 0;
      for(int k = 0; k < 2; ++k) {
        const auto& a = vertices_[paths_[e].source].position[k];
        const auto& b = vertices_[paths_[e].target].position[k];
        len += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                         (a[2] - b[2]) * (a[2] - b[2]));
      }
      if(len > best_len) {
        best_len = len;
        best = static_cast<std::size_t>(i);
      }
    }
    if(best == npos)
      return npos;
    const std::size_t e = patches_[t].paths[best];
    std::size_t t2 = npos;
    for(std::size_t q = 0; q < patches_.size(); ++q)
      if(q != t &&
         (patches_[q].paths[0] == e || patches_[q].paths[1] == e || patches_[q].paths[2] == e))
        t2 = q;
    if(t2 == npos || !patches_[t].developed_planes.empty() ||
       !patches_[t2].developed_planes.empty())
      return npos; // developed regions are not refined
    const std::size_t a = paths_[e].source, b = paths_[e].target;
    Layout_vertex m;
    m.kind = Layout_vertex_kind::steiner;
    for(int k = 0; k < 2; ++k)
      for(int c = 0; c < 3; ++c)
        m.position[k][c] = 0.5 * (vertices_[a].position[k][c] + vertices_[b].position[k][c]);
    for(int k = 0; k < 2; ++k) {
      const Point_class c = geometry_[k]->classify(m.position[k]);
      if(c.kind != Point_class::plane_interior)
        return npos;
      for(const Layout_vertex& w : vertices_)
        if(w.position[k] == m.position[k])
          return npos;
    }
    const std::size_t mv = vertices_.size();
    vertices_.push_back(m);
    const std::size_t plane = patches_[t].plane;
    auto new_path = [&](std::size_t x, std::size_t y) {
      Layout_path p;
      p.source = x;
      p.target = y;
      for(int k = 0; k < 2; ++k) {
        Path_piece pc;
        pc.plane = plane;
        pc.source = vertices_[x].position[k];
        pc.target = vertices_[y].position[k];
        p.pieces[k].push_back(pc);
      }
      paths_.push_back(p);
      return paths_.size() - 1;
    };
    // The old path becomes a -> m; a new one m -> b.
    paths_[e].target = mv;
    for(int k = 0; k < 2; ++k)
      paths_[e].pieces[k].back().target = m.position[k];
    const std::size_t e_mb = new_path(mv, b);
    for(std::size_t q : {t, t2}) {
      const Layout_patch old = patches_[q];
      int i = 0;
      while(old.paths[i] != e)
        ++i;
      // Corners: x = vertices[i], y = vertices[i+1] (the split side), z = vertices[i+2].
      const std::size_t x = old.vertices[i], y = old.vertices[(i + 1) % 3],
                        z = old.vertices[(i + 2) % 3];
      const std::size_t e_mz = new_path(mv, z);
      const std::size_t e_xm = x == a ? e : e_mb, e_my = y == b ? e_mb : e;
      Layout_patch p1, p2;
      p1.plane = p2.plane = plane;
      p1.vertices = {{x, mv, z}};
      p1.paths = {{e_xm, e_mz, old.paths[(i + 2) % 3]}};
      p2.vertices = {{mv, y, z}};
      p2.paths = {{e_my, old.paths[(i + 1) % 3], e_mz}};
      patches_[q] = p1;
      patches_of_plane_[plane].push_back(patches_.size());
      patches_.push_back(p2);
    }
    return mv;
  }

  // Sets of cells of plane q (raw (u, v) cell indices of q) reaching from the common line of
  // planes c and q to the cells holding the points xs (points of q, each on its polycube),
  // smallest first (leaving room for other local developments): the union of the points'
  // columns, their bounding rectangle, the widest rectangle of full columns; never the whole
  // plane.
  std::vector<internal::Patch_layout_impl::Cell_set>
  strip_candidates(std::size_t c, std::size_t q,
                   const std::vector<std::pair<internal::Patch_layout_impl::P3, int>>& xs) const
  {
    using namespace internal::Patch_layout_impl;
    const Geometry& g0 = *geometry_[0];
    const int A = g0.axis(c), B = g0.axis(q), l = 3 - A - B, uq = (B + 1) % 3, vq = (B + 2) % 3;
    if(A == B || xs.empty())
      return {};
    const int iA = static_cast<int>(surface(0).planes()[c].level);
    const Cell_set& cells = g0.cells(q);
    auto cell = [&](int jl, int ja) {
      return uq == l ? std::make_pair(jl, ja) : std::make_pair(ja, jl);
    };
    // The (along L, across L) cell of every point.
    std::vector<std::pair<int, int>> at;
    for(const auto& xk : xs) {
      const Geometry& g = *geometry_[xk.second];
      std::pair<int, int> fc{-1, -1};
      for(int i : g.cells_holding(uq, EFT(xk.first[uq])))
        for(int j : g.cells_holding(vq, EFT(xk.first[vq])))
          if(cells.count({i, j}))
            fc = {i, j};
      if(fc.first < 0)
        return {};
      at.push_back(uq == l ? fc : std::make_pair(fc.second, fc.first));
    }
    const bool above = at.front().second >= iA;
    int lo = at.front().first, hi = lo, depth = at.front().second;
    for(const auto& x : at) {
      if((x.second >= iA) != above)
        return {};
      lo = (std::min)(lo, x.first);
      hi = (std::max)(hi, x.first);
      depth = above ? (std::max)(depth, x.second) : (std::min)(depth, x.second);
    }
    auto rows = [&](int d) { return above ? std::make_pair(iA, d) : std::make_pair(d, iA - 1); };
    auto column_in = [&](int j, int d) {
      const std::pair<int, int> r = rows(d);
      for(int x = r.first; x <= r.second; ++x)
        if(!cells.count(cell(j, x)))
          return false;
      return true;
    };
    auto add_column = [&](Cell_set& S, int j, int d) {
      const std::pair<int, int> r = rows(d);
      for(int x = r.first; x <= r.second; ++x)
        S.insert(cell(j, x));
    };
    std::vector<Cell_set> out;
    auto keep = [&](const Cell_set& S) {
      if(S.empty() || S.size() >= cells.size())
        return;
      for(const auto& c2 : S)
        if(!cells.count(c2))
          return;
      if(std::find(out.begin(), out.end(), S) == out.end())
        out.push_back(S);
    };
    Cell_set cols;
    for(const auto& x : at)
      if(column_in(x.first, x.second))
        add_column(cols, x.first, x.second);
    keep(cols);
    bool full = true;
    for(int j = lo; j <= hi; ++j)
      full = full && column_in(j, depth);
    if(full) {
      int j0 = lo, j1 = hi;
      while(column_in(j0 - 1, depth))
        --j0;
      while(column_in(j1 + 1, depth))
        ++j1;
      Cell_set wide, box;
      for(int j = j0; j <= j1; ++j)
        add_column(wide, j, depth);
      for(int j = lo; j <= hi; ++j)
        add_column(box, j, depth);
      keep(box);
      keep(wide);
    }
    // A candidate that cuts the rest of the plane into pieces also comes with all pieces but
    // the largest developed with the centre (the rest of a plane must be connected).
    const std::size_t n_first = out.size();
    for(std::size_t i = 0; i < n_first; ++i) {
      Cell_set rest;
      std::set_difference(cells.begin(), cells.end(), out[i].begin(), out[i].end(),
                          std::inserter(rest, rest.end()));
      std::vector<Cell_set> parts;
      while(!rest.empty()) {
        Cell_set part{*rest.begin()};
        std::vector<std::pair<int, int>> stack{*rest.begin()};
        rest.erase(rest.begin());
        while(!stack.empty()) {
          const std::pair<int, int> x = stack.back();
          stack.pop_back();
          for(const std::pair<int, int>& y :
              {std::make_pair(x.first + 1, x.second), std::make_pair(x.first - 1, x.second),
               std::make_pair(x.first, x.second + 1), std::make_pair(x.first, x.second - 1)}) {
            const auto it = rest.find(y);
            if(it != rest.end()) {
              rest.erase(it);
              part.insert(y);
              stack.push_back(y);
            }
          }
        }
        parts.push_back(std::move(part));
      }
      if(parts.size() < 2)
        continue;
      std::size_t largest = 0;
      for(std::size_t j = 1; j < parts.size(); ++j)
        if(parts[j].size() > parts[largest].size())
          largest = j;
      Cell_set grown = out[i];
      for(std::size_t j = 0; j < parts.size(); ++j)
        if(j != largest)
          grown.insert(parts[j].begin(), parts[j].end());
      keep(grown);
    }
    return out;
  }

  // The points in plane q of the feature pairs lying in planes c and q (a point on a polycube
  // edge lies in both of its planes), each with its polycube.
  static std::vector<std::pair<internal::Patch_layout_impl::P3, int>>
  points_in(std::size_t c, std::size_t q,
            const std::vector<std::array<internal::Patch_layout_impl::P3, 2>>& fpos,
            const std::vector<std::array<std::vector<std::size_t>, 2>>& fplanes)
  {
    std::vector<std::pair<internal::Patch_layout_impl::P3, int>> out;
    auto has = [](const std::vector<std::size_t>& v, std::size_t x) {
      return std::find(v.begin(), v.end(), x) != v.end();
    };
    for(std::size_t j = 0; j < fpos.size(); ++j)
      for(int k = 0; k < 2; ++k)
        if(has(fplanes[j][k], q) && (has(fplanes[j][1 - k], c) || has(fplanes[j][k], c)))
          out.push_back({fpos[j][k], k});
    return out;
  }

  // Whether two points (on polycubes 0 and 1), each on the polycube edge between the planes H,
  // lie on one straight run of it: every grid vertex between them (by grid indices, the same
  // on both polycubes) a flat vertex of only these two planes.
  bool same_edge_run(const std::array<internal::Patch_layout_impl::P3, 2>& x,
                     const std::vector<std::size_t>& H) const
  {
    using namespace internal::Patch_layout_impl;
    const Geometry& g0 = *geometry_[0];
    if(H.size() != 2 || g0.axis(H[0]) == g0.axis(H[1]))
      return false;
    const int a = g0.axis(H[0]), b = g0.axis(H[1]), l = 3 - a - b;
    std::array<int, 2> h{{0, 0}}; // twice the grid index along the edge (odd: inside a cell)
    for(int k = 0; k < 2; ++k) {
      const int j = geometry_[k]->line_index(l, x[k][l]);
      if(j >= 0)
        h[k] = 2 * j;
      else {
        const std::vector<int> c = geometry_[k]->cells_holding(l, EFT(x[k][l]));
        if(c.size() != 1)
          return false;
        h[k] = 2 * c.front() + 1;
      }
    }
    Cell gv;
    gv[a] = static_cast<int>(surface(0).planes()[H[0]].level);
    gv[b] = static_cast<int>(surface(0).planes()[H[1]].level);
    const int lo = (std::min)(h[0], h[1]), hi = (std::max)(h[0], h[1]);
    for(int j = (lo + 1) / 2; 2 * j <= hi; ++j) {
      gv[l] = j;
      const auto it = g0.vertex_of_.find(gv);
      if(it == g0.vertex_of_.end() || g0.vertex_planes(it->second) != H)
        return false;
    }
    return true;
  }

  // The first strip of plane q (strip_candidates(), smallest first) that the centre c with its
  // leaves `ls` (restricted by `rs`) can develop locally (local_development_problem() empty), in
  // `S`; false when none can, with the last candidate's problem in `why` (unchanged when plane q
  // offers no candidate). The rest of q is a region of its own, or (rest_centre not npos) stays
  // in the region of rest_centre with the leaves rest_leaves restricted by rest_rs. When every
  // candidate leaves some pair with a point in the strip and the other outside, the candidates
  // are made again reaching that pair's points in q too.
  bool first_embedded_strip(
      std::size_t c, const std::vector<std::size_t>& ls,
      const std::map<std::size_t, internal::Patch_layout_impl::Cell_set>& rs, std::size_t q,
      const std::vector<std::array<internal::Patch_layout_impl::P3, 2>>& fpos,
      const std::vector<std::array<std::vector<std::size_t>, 2>>& fplanes,
      internal::Patch_layout_impl::Cell_set& S, std::string& why, std::size_t rest_centre = internal::Patch_layout_impl::npos,
      const std::vector<std::size_t>& rest_leaves = {},
      const std::map<std::size_t, internal::Patch_layout_impl::Cell_set>& rest_rs = {}) const
  {
    std::vector<std::pair<internal::Patch_layout_impl::P3, int>> xs =
        points_in(c, q, fpos, fplanes);
    std::set<std::size_t> added;
    for(;;) {
      std::set<std::size_t> split;
      for(const internal::Patch_layout_impl::Cell_set& T : strip_candidates(c, q, xs)) {
        std::size_t j = internal::Patch_layout_impl::npos;
        std::string w = local_development_problem(c, ls, rs, q, T, fpos, rest_centre, rest_leaves,
                                                  rest_rs, &j);
        if(w.empty()) {
          S = T;
          return true;
        }
        why = w;
        if(j != internal::Patch_layout_impl::npos)
          split.insert(j);
      }
      // A pair with one point in the strip and the other in the rest of q: strips reaching its
      // points in q too (once per pair).
      bool more = false;
      for(std::size_t j : split)
        if(added.insert(j).second)
          for(int k = 0; k < 2; ++k)
            if(std::find(fplanes[j][k].begin(), fplanes[j][k].end(), q) != fplanes[j][k].end()) {
              xs.push_back({fpos[j][k], k});
              more = true;
            }
      if(!more)
        return false;
    }
  }

  // Why the cells Sc of plane c and Sq of plane q (adjacent) cannot be a region centred on c, the
  // rest of c staying in the region of cc (leaves lc restricted by rc) and the rest of q in the
  // region of cq (leaves lq, restricted by rq): a development not embedded on a polycube, a rest
  // empty or not connected, a feature pair on a cut or with its two points in two of the three
  // regions.
  std::string two_strip_problem(
      std::size_t c, const internal::Patch_layout_impl::Cell_set& Sc, std::size_t q,
      const internal::Patch_layout_impl::Cell_set& Sq, std::size_t cc,
      const std::vector<std::size_t>& lc,
      std::map<std::size_t, internal::Patch_layout_impl::Cell_set> rc, std::size_t cq,
      const std::vector<std::size_t>& lq,
      std::map<std::size_t, internal::Patch_layout_impl::Cell_set> rq,
      const std::vector<std::array<internal::Patch_layout_impl::P3, 2>>& fpos) const
  {
    using namespace internal::Patch_layout_impl;
    std::array<Cell_set, 2> rest;
    const std::array<std::size_t, 2> pl{{c, q}};
    const std::array<const Cell_set*, 2> S{{&Sc, &Sq}};
    for(int i = 0; i < 2; ++i) {
      const Cell_set& all = geometry_[0]->cells(pl[i]);
      std::set_difference(all.begin(), all.end(), S[i]->begin(), S[i]->end(),
                          std::inserter(rest[i], rest[i].end()));
      if(rest[i].empty())
        return "no cell of plane " + std::to_string(pl[i]) + " left outside the strip";
      if(!cells_connected(rest[i]))
        return "the rest of plane " + std::to_string(pl[i]) + " is not connected";
    }
    rc[c] = rest[0];
    rq[q] = rest[1];
    std::array<Unfolding<Surface>, 2> N, A, B, Rc, Rq;
    for(int k = 0; k < 2; ++k) {
      N[k] = Unfolding<Surface>(*geometry_[k], c, std::vector<std::size_t>{q},
                                std::map<std::size_t, Cell_set>{{c, Sc}, {q, Sq}});
      A[k] = Unfolding<Surface>(*geometry_[k], cc, lc, rc);
      B[k] = Unfolding<Surface>(*geometry_[k], cq, lq, rq);
      Rc[k] = Unfolding<Surface>(*geometry_[k], c, std::vector<std::size_t>(),
                                 std::map<std::size_t, Cell_set>{{c, rest[0]}});
      Rq[k] = Unfolding<Surface>(*geometry_[k], q, std::vector<std::size_t>(),
                                 std::map<std::size_t, Cell_set>{{q, rest[1]}});
      for(const Unfolding<Surface>* u : {&N[k], &A[k], &B[k]}) {
        const std::string w = u->problem();
        if(!w.empty())
          return "two strips: " + w;
      }
    }
    return feature_region_problem(
        fpos,
        [&](int k, const P3& x) {
          return N[k].contains(x) && (Rc[k].contains(x) || Rq[k].contains(x));
        },
        "a strip",
        [&](int k, const P3& x) {
          return N[k].contains(x) ? 1 : (A[k].contains(x) ? 2 : (B[k].contains(x) ? 3 : 0));
        },
        [](int r0, int r1) { return r0 == 1 || r1 == 1 || (r0 >= 2 && r1 >= 2); });
  }

  // Whether a non-empty set of cells (raw (u, v) cell indices of one plane) is connected through
  // shared cell sides.
  static bool cells_connected(const internal::Patch_layout_impl::Cell_set& cells)
  {
    internal::Patch_layout_impl::Cell_set seen{*cells.begin()};
    std::vector<std::pair<int, int>> stack{*cells.begin()};
    while(!stack.empty()) {
      const std::pair<int, int> x = stack.back();
      stack.pop_back();
      for(const std::pair<int, int>& y :
          {std::make_pair(x.first + 1, x.second), std::make_pair(x.first - 1, x.second),
           std::make_pair(x.first, x.second + 1), std::make_pair(x.first, x.second - 1)})
        if(cells.count(y) && seen.insert(y).second)
          stack.push_back(y);
    }
    return seen.size() == cells.size();
  }

  // The first feature pair with a point on the cut between two regions (on_cut(k, x) for its
  // point x on polycube k; `cut` names it) or with its two points in two regions that cannot
  // share a pair (apart(r0, r1) for the different regions region(k, x) of its two points): why
  // (the pair also in *split_pair for two regions); empty when there is none.
  template <class On_cut, class Region, class Apart>
  static std::string
  feature_region_problem(const std::vector<std::array<internal::Patch_layout_impl::P3, 2>>& fpos,
                         const On_cut& on_cut, const std::string& cut, const Region& region,
                         const Apart& apart, std::size_t* split_pair = nullptr)
  {
    for(std::size_t j = 0; j < fpos.size(); ++j) {
      std::array<int, 2> r{{0, 0}};
      for(int k = 0; k < 2; ++k) {
        if(on_cut(k, fpos[j][k]))
          return "feature pair " + std::to_string(j) + " lies on the cut of " + cut;
        r[k] = region(k, fpos[j][k]);
      }
      if(r[0] != r[1] && apart(r[0], r[1])) {
        if(split_pair != nullptr)
          *split_pair = j;
        return "feature pair " + std::to_string(j) + " would lie in two regions";
      }
    }
    return std::string();
  }

  // Why the centre c with its leaves `ls` (restricted by `rs`) and the cells S of plane q cannot
  // be a region (the rest of q another one): a development not embedded on a polycube, the rest
  // of q empty or not connected, or a feature pair with a point on the cut between S and the
  // rest or with its two points in that region and in the rest of q. With rest_centre not npos,
  // the rest of q stays in the region of rest_centre and leaves rest_leaves (restricted by
  // rest_rs; q among them or their centre), which must stay embedded too, and no feature pair may
  // then have its two points in that region and in the one of c. The pair with its points in
  // two regions goes to *split_pair when given.
  std::string local_development_problem(
      std::size_t c, const std::vector<std::size_t>& ls,
      const std::map<std::size_t, internal::Patch_layout_impl::Cell_set>& rs, std::size_t q,
      const internal::Patch_layout_impl::Cell_set& S,
      const std::vector<std::array<internal::Patch_layout_impl::P3, 2>>& fpos,
      std::size_t rest_centre = internal::Patch_layout_impl::npos, const std::vector<std::size_t>& rest_leaves = {},
      const std::map<std::size_t, internal::Patch_layout_impl::Cell_set>& rest_rs = {},
      std::size_t* split_pair = nullptr) const
  {
    using namespace internal::Patch_layout_impl;
    const Cell_set& all = geometry_[0]->cells(q);
    Cell_set rest;
    std::set_difference(all.begin(), all.end(), S.begin(), S.end(),
                        std::inserter(rest, rest.end()));
    if(rest.empty())
      return "no cell left outside the local development";
    if(!cells_connected(rest))
      return "the rest of plane " + std::to_string(q) + " is not connected";
    std::array<Unfolding<Surface>, 2> U, R, B;
    std::map<std::size_t, Cell_set> in_s = rs, in_rest, in_b = rest_rs;
    in_s[q] = S;
    in_rest[q] = rest;
    in_b[q] = rest;
    std::vector<std::size_t> all_leaves = ls;
    all_leaves.push_back(q);
    for(int k = 0; k < 2; ++k) {
      U[k] = Unfolding<Surface>(*geometry_[k], c, all_leaves, in_s);
      R[k] = Unfolding<Surface>(*geometry_[k], q, std::vector<std::size_t>(), in_rest);
      if(rest_centre != npos)
        B[k] = Unfolding<Surface>(*geometry_[k], rest_centre, rest_leaves, in_b);
      std::string w = U[k].problem();
      if(w.empty())
        w = (rest_centre != npos ? B[k] : R[k]).problem();
      if(!w.empty())
        return "local " + w;
    }
    return feature_region_problem(
        fpos, [&](int k, const P3& x) { return U[k].contains(x) && R[k].contains(x); },
        "plane " + std::to_string(q),
        [&](int k, const P3& x) {
          if(U[k].contains(x))
            return 1;
          return R[k].contains(x) || (rest_centre != npos && B[k].contains(x)) ? 2 : 0;
        },
        [](int r0, int r1) { return r0 == 2 || r1 == 2; }, split_pair);
  }

  void build(const std::vector<Polycube_point>& points0, const std::vector<Polycube_point>& points1,
             const std::vector<std::pair<std::size_t, std::size_t>>& features,
             const Patch_layout_options& options)
  {
    using namespace internal::Patch_layout_impl;
    using C = Patch_layout_error_code;
    const Surface& s0 = *surfaces_[0];
    const Surface& s1 = *surfaces_[1];
    {
      std::vector<Cell> a = s0.polycube().voxels(), b = s1.polycube().voxels();
      if(a != b)
        throw Patch_layout_error(C::different_polycubes, std::to_string(a.size()) + " and " +
                                                             std::to_string(b.size()) + " voxels");
    }
    // Features: indices, points, classification.
    const std::array<const std::vector<Polycube_point>*, 2> pts{{&points0, &points1}};
    std::array<std::set<std::size_t>, 2> used;
    std::vector<std::array<P3, 2>> fpos(features.size());
    // The planes holding each point: one, or the two of the polycube edge it lies on.
    std::vector<std::array<std::vector<std::size_t>, 2>> fplanes(features.size());
    // Developed regions: the centre of every plane in one (npos for a plane alone) and the
    // leaves of every centre.
    std::vector<std::size_t> centre(s0.planes().size(), npos);
    std::vector<std::vector<std::size_t>> leaves(s0.planes().size());
    // Local developments: the cells of a leaf developed with its centre (the rest of the leaf is
    // a region of its own), by leaf plane; and the centres of such regions.
    std::map<std::size_t, Cell_set> partial;
    std::set<std::size_t> partial_centres;
    // The centre of the region holding the cells `partial` of a plane. The rest of the plane is
    // a region of its own when that is its centre[] too, else it stays in the region of its
    // centre[] (a plane in two developed regions).
    std::map<std::size_t, std::size_t> partial_owner;
    auto in_partial = [&](std::size_t x) {
      return partial.count(x) != 0 || partial_centres.count(x) != 0;
    };
    auto rest_of = [&](std::size_t x) {
      const Cell_set& all = geometry_[0]->cells(x);
      Cell_set r;
      std::set_difference(all.begin(), all.end(), partial[x].begin(), partial[x].end(),
                          std::inserter(r, r.end()));
      return r;
    };
    // The cells kept by the planes of the region centred at c (its centre and leaves) that keep
    // only some of theirs.
    auto restrictions_of = [&](std::size_t c, const std::vector<std::size_t>& ls) {
      std::map<std::size_t, Cell_set> rs;
      std::vector<std::size_t> all = ls;
      all.push_back(c);
      for(std::size_t x : all)
        if(partial.count(x))
          rs[x] = partial_owner[x] == c ? partial[x] : rest_of(x);
      return rs;
    };
    std::vector<P3> canonical_image(features.size());
    // The structure vertex (surface vertex index) a pair lies on on both polycubes, or npos.
    std::vector<std::size_t> at_structure(features.size(), npos);
    for(std::size_t i = 0; i < features.size(); ++i) {
      const std::array<std::size_t, 2> idx{{features[i].first, features[i].second}};
      std::array<std::size_t, 2> grid{{npos, npos}};
      for(int k = 0; k < 2; ++k) {
        if(idx[k] >= pts[k]->size())
          throw Patch_layout_error(
              C::feature_index_out_of_range,
              "pair " + std::to_string(i) + " names point " + std::to_string(idx[k]) + " of " +
                  std::to_string(pts[k]->size()) + " on polycube " + std::to_string(k),
              i);
        if(!used[k].insert(idx[k]).second)
          throw Patch_layout_error(C::same_vertex_twice,
                                   "point " + std::to_string(idx[k]) + " of polycube " +
                                       std::to_string(k) + " in pair " + std::to_string(i),
                                   i);
        const Polycube_point& q = (*pts[k])[idx[k]];
        if(!(static_cast<std::size_t>(q.squarelet) < surface(k).number_of_squarelets()) ||
           !(q.s >= 0 && q.s <= 1) || !(q.t >= 0 && q.t <= 1))
          throw Patch_layout_error(
              C::invalid_point, "pair " + std::to_string(i) + " on polycube " + std::to_string(k),
              i);
        const auto p = surface(k).point(q);
        fpos[i][k] = {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
        const Point_class c = geometry_[k]->classify(fpos[i][k]);
        if(c.kind == Point_class::grid_vertex) {
          const std::vector<std::size_t>& vp = geometry_[k]->vertex_planes(c.vertex);
          if(vp.size() >= 3) {
            // A corner or a flat turn of plane boundaries: a structure vertex of the layouts,
            // which corresponds canonically, so the feature must be the same one on both.
            grid[k] = c.vertex;
            fplanes[i][k] = vp;
          } else
            fplanes[i][k] = vp; // on a polycube edge, at a grid vertex of two planes
        } else if(c.kind == Point_class::plane_edge) {
          if(geometry_[k]->edge_quadrants(fpos[i][k]).empty())
            throw Patch_layout_error(C::feature_on_edge,
                                     "pair " + std::to_string(i) + " on polycube " +
                                         std::to_string(k) + " lies where planes meet irregularly",
                                     i);
          fplanes[i][k] = c.planes;
        } else if(c.kind == Point_class::plane_interior)
          fplanes[i][k] = {c.plane};
        else
          throw Patch_layout_error(
              C::invalid_point,
              "pair " + std::to_string(i) + " on polycube " + std::to_string(k) + " off the surface",
              i);
        if(k == 0) {
          const auto ci = surface(1).point(q); // the same squarelet and s, t on polycube 1
          canonical_image[i] = {
              {CGAL::to_double(ci.x()), CGAL::to_double(ci.y()), CGAL::to_double(ci.z())}};
        }
      }
      if(grid[0] != npos || grid[1] != npos) {
        if(grid[0] != grid[1]) {
          const int k = grid[0] != npos ? 0 : 1;
          const auto vd = typename Surface::vertex_descriptor(
              static_cast<typename Surface::Mesh::size_type>(grid[k]));
          if(surface(k).mesh().degree(vd) != 4)
            throw Patch_layout_error(C::feature_on_corner,
                                     "pair " + std::to_string(i) + " on polycube " +
                                         std::to_string(k) +
                                         " (its partner is not the same corner)",
                                     i);
          throw Patch_layout_error(C::feature_on_edge,
                                   "pair " + std::to_string(i) + " on polycube " +
                                       std::to_string(k) +
                                       " lies where three planes meet (its partner elsewhere)",
                                   i);
        }
        at_structure[i] = grid[0];
      }
    }
    // The pairs of planes to develop together: the two planes of an edge holding a feature (its
    // paths leave it into both), and a plane of each point when the two points of a pair share
    // none. Two points on one straight run of the same polycube edge need nothing: the feature
    // then splits the boundary path along that run unless its planes are developed together.
    std::vector<std::array<std::size_t, 3>> joins; // (pair, plane, plane)
    for(std::size_t i = 0; i < features.size(); ++i) {
      if(at_structure[i] != npos)
        continue;
      const std::array<std::vector<std::size_t>, 2>& H = fplanes[i];
      if(H[0] == H[1] && H[0].size() == 2 && same_edge_run(fpos[i], H[0]))
        continue;
      for(int k = 0; k < 2; ++k)
        if(H[k].size() == 2 && (k == 0 || H[1] != H[0]))
          joins.push_back({{i, H[k][0], H[k][1]}});
      bool share = false;
      for(std::size_t x : H[0])
        share = share || std::find(H[1].begin(), H[1].end(), x) != H[1].end();
      if(!share) {
        std::array<std::size_t, 3> j{{i, H[0].front(), H[1].front()}};
        for(std::size_t x : H[0])
          for(std::size_t y : H[1]) {
            const std::vector<std::size_t> adj = s0.adjacent_planes(x);
            if(std::binary_search(adj.begin(), adj.end(), y))
              j = {{i, x, y}};
          }
        joins.push_back(j);
      }
    }
    // The joins in turn; when one fails, again in the reverse order, then in a few shuffled
    // orders (fixed seeds): which planes end up developed with which depends on the order. The
    // first error is kept when every order fails.
    std::unique_ptr<Patch_layout_error> first_error;
    for(int attempt = 0;; ++attempt) {
      std::fill(centre.begin(), centre.end(), npos);
      for(std::vector<std::size_t>& l : leaves)
        l.clear();
      partial.clear();
      partial_centres.clear();
      partial_owner.clear();
      try {
        for(const std::array<std::size_t, 3>& join : joins) {
          const std::size_t i = join[0];
          const std::array<std::size_t, 2> plane{{join[1], join[2]}};
          if(plane[0] != plane[1]) {
            // Develop the two planes together (paths straight in their unfolding around their
            // common line): a region is a centre plane and leaves adjacent to it (pairwise not
            // adjacent), and its development must be embedded on both polycubes.
            const std::size_t a = plane[0], b = plane[1];
            if(centre[a] != npos && centre[a] == centre[b])
              continue; // already developed together
            if((partial.count(a) != 0 && partial_owner[a] == centre[b]) ||
               (partial.count(b) != 0 && partial_owner[b] == centre[a]) ||
               (partial.count(a) != 0 && partial.count(b) != 0 &&
                partial_owner[a] == partial_owner[b]))
              continue; // the cells of one near the other developed with it (checked below)
            std::string why;
            std::vector<std::pair<std::size_t, std::vector<std::size_t>>> tries;
            const std::vector<std::size_t> adj = s0.adjacent_planes(a);
            if(!std::binary_search(adj.begin(), adj.end(), b))
              why = "not adjacent";
            else if(centre[a] != npos && centre[b] != npos) {
              why = "already in two developed regions";
              for(const std::size_t x : {a, b}) {
                why += std::string(x == a ? " (" : ", ") + std::to_string(x) + " in the region of " +
                       std::to_string(centre[x]) + " with";
                for(std::size_t y : leaves[centre[x]])
                  why += " " + std::to_string(y) + (partial.count(y) ? "*" : "");
                if(partial.count(x))
                  why += ", " + std::to_string(x) + " partly";
              }
              why += ")";
            }
            else {
              const std::size_t in = centre[a] != npos ? a : b, out = in == a ? b : a;
              if(centre[in] == npos) // two free planes
                tries = {{a, {b}}, {b, {a}}};
              else if(centre[in] == in) { // `in` is a centre: `out` becomes one of its leaves
                std::vector<std::size_t> l = leaves[in];
                l.push_back(out);
                tries.push_back({in, l});
              } else if(in_partial(centre[in]))
                why = "plane " + std::to_string(in) + " is in a local development";
              else if(leaves[centre[in]].size() == 1) // {c, in}: centred on `in` with c and `out`
                tries.push_back({in, {centre[in], out}});
              else
                why = "plane " + std::to_string(in) + " is a leaf of a region with several leaves";
            }
            bool done = false;
            for(const auto& t : tries) {
              std::string w;
              const std::map<std::size_t, Cell_set> rs = restrictions_of(t.first, t.second);
              for(const auto& x : rs)
                if(partial_owner[x.first] != t.first && centre[x.first] != t.first)
                  w = "plane " + std::to_string(x.first) + " is in a local development";
              for(int k = 0; k < 2 && w.empty(); ++k)
                w = Unfolding<Surface>(*geometry_[k], t.first, t.second, rs).problem();
              if(w.empty()) {
                // Install the region (dropping the old one it replaces).
                for(std::size_t x : t.second)
                  if(centre[x] != npos && centre[x] != t.first &&
                     !(partial.count(x) != 0 && partial_owner[x] == t.first)) {
                    const std::size_t c = centre[x];
                    for(std::size_t y : leaves[c])
                      centre[y] = npos;
                    leaves[c].clear();
                    centre[c] = npos;
                  }
                if(centre[t.first] != npos && centre[t.first] != t.first) {
                  const std::size_t c = centre[t.first];
                  for(std::size_t y : leaves[c])
                    centre[y] = npos;
                  leaves[c].clear();
                  centre[c] = npos;
                }
                centre[t.first] = t.first;
                leaves[t.first] = t.second;
                for(std::size_t x : t.second)
                  if(partial.count(x) == 0 || partial_owner[x] != t.first)
                    centre[x] = t.first; // (the rest of a plane in two regions stays in its own)
                done = true;
                break;
              }
              why = w;
            }
            if(!done && centre[a] == npos && centre[b] == npos) {
              // A local development: the centre plane with only the cells of the other plane near
              // their common line (a rectangle reaching the feature), the rest of that plane alone.
              for(int side = 0; side < 2 && !done; ++side) {
                const std::size_t c = side == 0 ? a : b, q = side == 0 ? b : a;
                Cell_set S;
                if(first_embedded_strip(c, {}, {}, q, fpos, fplanes, S, why)) {
                  centre[c] = c;
                  leaves[c] = {q};
                  centre[q] = c;
                  partial[q] = S;
                  partial_owner[q] = c;
                  partial_centres.insert(c);
                  done = true;
                }
              }
            }
            if(!done && ((centre[a] == a && centre[b] == npos) || (centre[b] == b && centre[a] == npos))) {
              // A local development of the free plane added to the region of the other.
              const std::size_t c = centre[a] == a ? a : b, q = c == a ? b : a;
              const std::map<std::size_t, Cell_set> rs = restrictions_of(c, leaves[c]);
              Cell_set S;
              if(first_embedded_strip(c, leaves[c], rs, q, fpos, fplanes, S, why)) {
                leaves[c].push_back(q);
                centre[q] = c;
                partial[q] = S;
                partial_owner[q] = c;
                partial_centres.insert(c);
                done = true;
              }
            }
            if(!done && (centre[a] != npos || centre[b] != npos) &&
               std::binary_search(adj.begin(), adj.end(), b)) {
              // A plane in two developed regions: the cells of a plane q of a developed region
              // near its common line with the other plane c (the centre of another region, or a
              // free plane becoming one) developed with c; the rest of q stays in its region.
              for(int side = 0; side < 2 && !done; ++side) {
                const std::size_t c = side == 0 ? a : b, q = side == 0 ? b : a, cq = centre[q];
                if(cq == npos || (centre[c] != c && centre[c] != npos) || centre[c] == cq ||
                   partial.count(q) != 0 || partial.count(c) != 0)
                  continue;
                const std::map<std::size_t, Cell_set> rs = restrictions_of(c, leaves[c]);
                const std::map<std::size_t, Cell_set> rq = restrictions_of(cq, leaves[cq]);
                Cell_set S;
                if(first_embedded_strip(c, leaves[c], rs, q, fpos, fplanes, S, why, cq, leaves[cq],
                                        rq)) {
                  centre[c] = c;
                  leaves[c].push_back(q);
                  partial[q] = S;
                  partial_owner[q] = c;
                  partial_centres.insert(c);
                  partial_centres.insert(cq);
                  done = true;
                }
              }
            }
            for(int side = 0; side < 2 && !done && centre[a] != npos && centre[b] != npos &&
                              partial.count(a) == 0 && partial.count(b) == 0 &&
                              std::binary_search(adj.begin(), adj.end(), b);
                ++side) {
              // Two planes of two developed regions, c a leaf of its region: a new region of the
              // cells of c and of q near their common line (centred on c), the rest of each plane
              // staying in its region.
              const std::size_t c = side == 0 ? a : b, q = side == 0 ? b : a;
              const std::size_t cc = centre[c], cq = centre[q];
              if(cc == c || cc == cq || !leaves[c].empty())
                continue;
              const std::vector<Cell_set> sq = strip_candidates(c, q, points_in(c, q, fpos, fplanes));
              const std::vector<Cell_set> sc = strip_candidates(q, c, points_in(q, c, fpos, fplanes));
              for(std::size_t x = 0; x < sc.size() && !done; ++x)
                for(std::size_t y = 0; y < sq.size() && !done; ++y) {
                  const std::string w = two_strip_problem(c, sc[x], q, sq[y], cc, leaves[cc],
                                                          restrictions_of(cc, leaves[cc]), cq,
                                                          leaves[cq], restrictions_of(cq, leaves[cq]),
                                                          fpos);
                  if(!w.empty()) {
                    why = w;
                    continue;
                  }
                  partial[c] = sc[x];
                  partial_owner[c] = c;
                  partial[q] = sq[y];
                  partial_owner[q] = c;
                  leaves[c] = {q};
                  partial_centres.insert(c);
                  partial_centres.insert(cc);
                  partial_centres.insert(cq);
                  done = true;
                }
            }
            if(!done)
              throw Patch_layout_error(C::feature_plane_mismatch,
                                       "pair " + std::to_string(i) + ": planes " + std::to_string(a) +
                                           " and " + std::to_string(b) + ": " + why,
                                       i);
          }
        }
        break;
      } catch(const Patch_layout_error& e) {
        if(joins.size() < 2)
          throw;
        if(attempt == 0)
          first_error = std::make_unique<Patch_layout_error>(e);
        if(attempt + 1 >= static_cast<int>((std::max)(std::size_t(1), options.join_orders)))
          throw *first_error;
        if(attempt == 0)
          std::reverse(joins.begin(), joins.end());
        else {
          std::mt19937 order(static_cast<unsigned>(attempt));
          std::shuffle(joins.begin(), joins.end(), order);
        }
      }
    }
    for(int k = 0; k < 2; ++k) {
      std::map<P3, std::size_t> at;
      for(std::size_t i = 0; i < features.size(); ++i) {
        auto ins = at.emplace(fpos[i][k], i);
        if(!ins.second)
          throw Patch_layout_error(C::coincident_features,
                                   "pairs " + std::to_string(ins.first->second) + " and " +
                                       std::to_string(i) + " on polycube " + std::to_string(k),
                                   i);
      }
    }
    // Zones: the planes, a plane with a local development split into the cells developed with
    // its centre (zone np + plane) and the others (zone plane); each zone is in one region,
    // named by its centre plane.
    const auto& mesh = s0.mesh();
    const auto plane_of = s0.plane_map();
    const std::size_t np = s0.planes().size();
    auto zone_of = [&](typename Surface::face_descriptor f) {
      const std::size_t pl = plane_of[f];
      const auto it = partial.find(pl);
      if(it == partial.end())
        return pl;
      const Cell c = s0.lower_grid_vertex(f);
      const int ax = s0.planes()[pl].axis;
      return it->second.count({c[(ax + 1) % 3], c[(ax + 2) % 3]}) ? np + pl : pl;
    };
    auto region_of_zone = [&](std::size_t z) {
      if(z >= np)
        return partial_owner[z - np];
      if(partial.count(z))
        return centre[z] == partial_owner[z] ? z : centre[z];
      return centre[z] != npos ? centre[z] : z;
    };
    auto plane_of_zone = [np](std::size_t z) { return z >= np ? z - np : z; };
    // Both points of every feature pair in one region (not on the cut of a local development),
    // or both on the boundary between the same two regions (a feature on a polycube edge whose
    // planes are not developed together: it splits the boundary path there).
    std::vector<char> on_boundary(features.size(), 0);
    for(std::size_t i = 0; i < features.size(); ++i) {
      if(at_structure[i] != npos)
        continue;
      std::array<std::set<std::size_t>, 2> reg;
      for(int k = 0; k < 2; ++k)
        for(const std::size_t z : fplanes[i][k]) {
          const auto it = partial.find(z);
          if(it == partial.end()) {
            reg[k].insert(region_of_zone(z));
            continue;
          }
          const int ax = s0.planes()[z].axis, u = (ax + 1) % 3, v = (ax + 2) % 3;
          bool in = false, out = false;
          for(int cu : geometry_[k]->cells_holding(u, EFT(fpos[i][k][u])))
            for(int cv : geometry_[k]->cells_holding(v, EFT(fpos[i][k][v])))
              if(geometry_[k]->has_cell(z, cu, cv))
                (it->second.count({cu, cv}) ? in : out) = true;
          if(in && out && fplanes[i][k].size() == 1)
            throw Patch_layout_error(C::feature_plane_mismatch,
                                     "pair " + std::to_string(i) + " lies on the cut of plane " +
                                         std::to_string(z) + " (polycube " + std::to_string(k) +
                                         ")",
                                     i);
          if(in)
            reg[k].insert(region_of_zone(np + z));
          if(out)
            reg[k].insert(region_of_zone(z));
        }
      if(reg[0].size() == 1 && reg[0] == reg[1])
        continue;
      if(reg[0].size() == 2 && reg[0] == reg[1] && fplanes[i][0].size() == 2 &&
         fplanes[i][1].size() == 2) {
        on_boundary[i] = 1;
        continue;
      }
      throw Patch_layout_error(C::feature_plane_mismatch,
                               "pair " + std::to_string(i) + " lies in two regions", i);
    }
    // Structure vertices: corners, and flat vertices where three or more zones meet or where
    // the boundary between two zones turns.
    std::vector<std::size_t> layout_of(mesh.number_of_vertices(), npos);
    for(auto v : mesh.vertices()) {
      const std::size_t vi = static_cast<std::size_t>(v);
      bool structure = geometry_[0]->vertex_planes(vi).size() >= 3;
      if(!structure && !partial.empty()) {
        std::set<std::size_t> zones;
        std::vector<Cell> ends;
        const Cell gv = s0.grid_vertex_map()[v];
        for(auto h : halfedges_around_target(v, mesh)) {
          zones.insert(zone_of(mesh.face(h)));
          if(zone_of(mesh.face(h)) != zone_of(mesh.face(mesh.opposite(h))))
            ends.push_back(s0.grid_vertex_map()[mesh.source(h)]);
        }
        structure = zones.size() >= 3;
        if(!structure && ends.size() == 2)
          for(int ax = 0; ax < 3; ++ax)
            structure = structure || ends[0][ax] - gv[ax] != gv[ax] - ends[1][ax];
      }
      if(!structure)
        continue;
      Layout_vertex lv;
      lv.kind = mesh.degree(v) != 4 ? Layout_vertex_kind::corner : Layout_vertex_kind::plane_vertex;
      for(int k = 0; k < 2; ++k)
        lv.position[k] = geometry_[k]->vertex_position(vi);
      layout_of[vi] = vertices_.size();
      vertices_.push_back(lv);
    }
    // Feature vertices; a pair on a structure vertex (the same grid vertex on both polycubes)
    // is that vertex.
    std::array<std::map<P3, std::size_t>, 2> structure_at;
    for(std::size_t v = 0; v < vertices_.size(); ++v)
      for(int k = 0; k < 2; ++k)
        structure_at[k][vertices_[v].position[k]] = v;
    for(std::size_t i = 0; i < features.size(); ++i) {
      std::array<std::size_t, 2> sv{{npos, npos}};
      for(int k = 0; k < 2; ++k) {
        const auto it = structure_at[k].find(fpos[i][k]);
        if(it != structure_at[k].end())
          sv[k] = it->second;
      }
      if(sv[0] != npos && sv[0] == sv[1]) {
        vertices_[sv[0]].kind = Layout_vertex_kind::hard_feature;
        vertices_[sv[0]].feature = i;
        feature_vertex_.push_back(sv[0]);
        continue;
      }
      if(sv[0] != npos || sv[1] != npos)
        throw Patch_layout_error(C::feature_on_edge,
                                 "pair " + std::to_string(i) + " lies on a vertex of the layouts' "
                                 "structure (where planes or developed parts meet) on polycube " +
                                     std::to_string(sv[0] != npos ? 0 : 1) + " only",
                                 i);
      Layout_vertex lv;
      lv.kind = Layout_vertex_kind::hard_feature;
      lv.position = fpos[i];
      lv.feature = i;
      feature_vertex_.push_back(vertices_.size());
      vertices_.push_back(lv);
    }
    std::vector<char> placed_on_boundary(features.size(), 0);
    // The parameter along its run on polycube 1 of a feature vertex splitting a boundary path.
    std::map<std::size_t, double> run_parameter;
    // Boundary paths: maximal straight chains of squarelet edges between two zones of different
    // regions.
    std::vector<char> seen(mesh.number_of_edges(), 0);
    std::vector<std::pair<std::size_t, std::size_t>> boundary_zones;
    auto between = [&](typename Surface::halfedge_descriptor h) {
      return std::make_pair(zone_of(mesh.face(h)), zone_of(mesh.face(mesh.opposite(h))));
    };
    for(auto e : mesh.edges()) {
      const auto h = mesh.halfedge(e);
      const auto pq = between(h);
      if(pq.first == pq.second || seen[static_cast<std::size_t>(e)] ||
         region_of_zone(pq.first) ==
             region_of_zone(pq.second)) // developed together: no path on their edge
        continue;
      seen[static_cast<std::size_t>(e)] = 1;
      // Walk forward from target(h) and backward from source(h) through flat two-plane vertices.
      auto walk = [&](typename Surface::halfedge_descriptor g) {
        // g points towards the vertex to continue from
        for(;;) {
          const auto w = mesh.target(g);
          if(layout_of[static_cast<std::size_t>(w)] != npos)
            return w;
          typename Surface::halfedge_descriptor nx = g;
          bool found = false;
          for(auto c : halfedges_around_source(w, mesh)) {
            if(mesh.edge(c) == mesh.edge(g))
              continue;
            const auto b = between(c);
            if((b.first == pq.first && b.second == pq.second) ||
               (b.first == pq.second && b.second == pq.first)) {
              nx = c;
              found = true;
              break;
            }
          }
          if(!found)
            throw Patch_layout_error(C::construction_failed,
                                     "internal: a polycube edge ends at a flat vertex");
          seen[static_cast<std::size_t>(mesh.edge(nx))] = 1;
          g = nx;
        }
      };
      const auto wt = walk(h);
      const auto ws = walk(mesh.opposite(h));
      const std::size_t vs = layout_of[static_cast<std::size_t>(ws)],
                        vt = layout_of[static_cast<std::size_t>(wt)];
      // Features on this run of the polycube edge split it, in the same order on both.
      std::vector<std::pair<double, std::size_t>> on_run; // (parameter on polycube 0, vertex)
      for(std::size_t i = 0; i < features.size(); ++i) {
        if(!on_boundary[i] || placed_on_boundary[i])
          continue;
        std::array<bool, 2> on{{false, false}};
        std::array<double, 2> par{{0, 0}};
        for(int k = 0; k < 2; ++k) {
          const P3& a = vertices_[vs].position[k];
          const P3& b = vertices_[vt].position[k];
          const P3& x = fpos[i][k];
          bool ok = true;
          int along = -1;
          for(int ax = 0; ax < 3; ++ax) {
            if(a[ax] != b[ax])
              along = ax;
            else
              ok = ok && x[ax] == a[ax];
          }
          if(ok && along >= 0 && (std::min)(a[along], b[along]) < x[along] &&
             x[along] < (std::max)(a[along], b[along])) {
            on[k] = true;
            par[k] = (x[along] - a[along]) / (b[along] - a[along]);
          }
        }
        if(on[0] != on[1])
          throw Patch_layout_error(C::feature_on_edge,
                                   "pair " + std::to_string(i) +
                                       " lies on two different boundary paths of the layouts "
                                       "(pieces of polycube edges between regions)",
                                   i);
        if(on[0]) {
          placed_on_boundary[i] = 1;
          on_run.push_back({par[0], feature_vertex_[i]});
          run_parameter[feature_vertex_[i]] = par[1];
        }
      }
      std::sort(on_run.begin(), on_run.end());
      for(std::size_t j = 0; j + 1 < on_run.size(); ++j)
        if(!(run_parameter[on_run[j].second] < run_parameter[on_run[j + 1].second]))
          throw Patch_layout_error(
              C::feature_on_edge,
              "pairs " + std::to_string(vertices_[on_run[j].second].feature) + " and " +
                  std::to_string(vertices_[on_run[j + 1].second].feature) +
                  " lie in different orders along a polycube edge on the two polycubes",
              vertices_[on_run[j].second].feature);
      std::vector<std::size_t> chain{vs};
      for(const auto& x : on_run)
        chain.push_back(x.second);
      chain.push_back(vt);
      for(std::size_t j = 0; j + 1 < chain.size(); ++j) {
        Layout_path path;
        path.source = chain[j];
        path.target = chain[j + 1];
        for(int k = 0; k < 2; ++k) {
          Path_piece pc;
          pc.plane = plane_of_zone(pq.first);
          pc.source = vertices_[path.source].position[k];
          pc.target = vertices_[path.target].position[k];
          path.pieces[k].push_back(pc);
        }
        boundary_planes_.push_back({plane_of_zone(pq.first), plane_of_zone(pq.second)});
        boundary_zones.push_back(pq);
        boundary_run_.push_back({vs, vt});
        paths_.push_back(path);
      }
    }
    for(std::size_t i = 0; i < features.size(); ++i)
      if(on_boundary[i] && !placed_on_boundary[i])
        throw Patch_layout_error(C::feature_on_edge,
                                 "pair " + std::to_string(i) +
                                     " lies on no boundary path between its two regions",
                                 i);
    // Region by region: one plane, or two adjacent planes developed together.
    const std::array<const Geometry*, 2> g{{geometry_[0].get(), geometry_[1].get()}};
    patches_of_plane_.assign(s0.planes().size(), {});
    for(std::size_t pl = 0; pl < s0.planes().size(); ++pl) {
      // The rest of a locally developed plane, a region of its own.
      const bool rest = partial.count(pl) != 0 && centre[pl] == partial_owner[pl];
      // The cells of a leaf near another plane, the centre of a region of its own.
      const bool strip_centre = partial.count(pl) != 0 && partial_owner[pl] == pl && centre[pl] != pl;
      if(centre[pl] != npos && centre[pl] != pl && !rest && !strip_centre)
        continue; // a leaf: done with its centre
      const std::vector<std::size_t> developed = rest ? std::vector<std::size_t>() : leaves[pl];
      std::map<std::size_t, Cell_set> restriction;
      if(rest)
        restriction[pl] = rest_of(pl);
      else
        restriction = restrictions_of(pl, developed);
      std::array<Unfolding<Surface>, 2> region;
      for(int k = 0; k < 2; ++k) {
        region[k] = Unfolding<Surface>(*g[k], pl, developed, restriction);
        unfoldings_[k][pl] = region[k];
      }
      std::string name = "plane " + std::to_string(pl);
      for(std::size_t x : developed)
        name += " + " + std::to_string(x);
      // Strategies in turn, the first that succeeds is kept: with a clearance margin (no path
      // grazing a vertex, no sliver angle), then exact validity alone.
      std::vector<Plane_builder<Surface>> tried;
      bool done = false;
      // Strategy index m < margins: greedy with that margin; m == margins: the sounder start
      // (features at their canonical images on polycube 1, triangulated, then moved into place).
      const std::size_t nm = options.clearance_margins.size();
      for(std::size_t m = 0; m <= nm && !done; ++m) {
        const bool canonical = m == nm;
        if(canonical && !options.canonical_start)
          break;
        Plane_builder<Surface> b(g, region, canonical ? 0.0 : options.clearance_margins[m]);
        std::map<std::size_t, std::size_t> local;
        std::vector<std::pair<std::size_t, P3>> targets;
        for(std::size_t v = 0; v < vertices_.size(); ++v) {
          // Features on a region's boundary (on a polycube edge or a structure vertex) stay.
          const bool feature = vertices_[v].kind == Layout_vertex_kind::hard_feature &&
                               !on_boundary[vertices_[v].feature] &&
                               at_structure[vertices_[v].feature] == npos;
          const bool in = region[0].contains(vertices_[v].position[0]);
          if(!in)
            continue;
          std::array<P3, 2> pos = vertices_[v].position;
          if(canonical && feature) {
            pos[1] = canonical_image[vertices_[v].feature];
            targets.push_back({0, vertices_[v].position[1]});
          }
          local[v] = b.add_vertex(v, pos);
          if(canonical && feature)
            targets.back().first = local[v];
        }
        for(std::size_t e = 0; e < boundary_zones.size(); ++e) {
          const std::pair<std::size_t, std::size_t>& bz = boundary_zones[e];
          const std::size_t zin = region_of_zone(bz.first) == pl
                                      ? bz.first
                                      : (region_of_zone(bz.second) == pl ? bz.second : npos);
          if(zin == npos)
            continue;
          const std::size_t inner = plane_of_zone(zin);
          const Layout_path& p = paths_[e];
          // The side of the whole run (grid vertices at its ends; a feature may split it).
          const int left = g[0]->side_of_boundary(inner, region[0].cells_of(inner),
                                                  vertices_[boundary_run_[e].first].position[0],
                                                  vertices_[boundary_run_[e].second].position[0]) *
                           region[0].orientation_of(inner);
          b.add_boundary_edge(local.at(p.source), local.at(p.target), e, left);
        }
        done = b.run(options.max_soft_constraints_per_plane);
        if(done && canonical)
          done = b.move_to_targets(targets);
        tried.push_back(std::move(b));
      }
      if(tried.empty())
        throw Patch_layout_error(C::construction_failed, "no strategy (empty clearance_margins)");
      if(!done) {
        if(options.max_soft_constraints_per_plane == 0)
          throw Patch_layout_error(C::unmatchable_cyclic_order, name);
        throw Patch_layout_error(C::construction_failed,
                                 name + " after " +
                                     std::to_string(tried.back().soft_constraints()) +
                                     " soft constraints");
      }
      const Plane_builder<Surface>& b = tried.back();
      ++strategy_use_[tried.size() - 1];
      if(!developed.empty())
        ++developed_regions_;
      // Commit: soft vertices, new paths, patches.
      std::vector<std::size_t> global(b.vertices().size());
      for(std::size_t i = 0; i < b.vertices().size(); ++i) {
        global[i] = b.vertices()[i].global;
        if(global[i] == npos) {
          Layout_vertex lv;
          lv.kind = Layout_vertex_kind::soft_constraint;
          lv.position = b.vertices()[i].position;
          global[i] = vertices_.size();
          vertices_.push_back(lv);
        }
      }
      std::vector<std::size_t> gedge(b.edges().size());
      for(std::size_t i = 0; i < b.edges().size(); ++i) {
        gedge[i] = b.edges()[i].global;
        if(gedge[i] == npos) {
          Layout_path p;
          p.source = global[b.edges()[i].a];
          p.target = global[b.edges()[i].b];
          for(int k = 0; k < 2; ++k) {
            std::vector<Region_piece> pieces;
            if(!region[k].segment(vertices_[p.source].position[k],
                                  vertices_[p.target].position[k], &pieces))
              throw Patch_layout_error(C::construction_failed,
                                       "internal: an accepted path leaves " + name);
            for(const Region_piece& rp : pieces) {
              Path_piece pc;
              pc.plane = rp.plane;
              pc.source = rp.source;
              pc.target = rp.target;
              p.pieces[k].push_back(pc);
            }
          }
          gedge[i] = paths_.size();
          paths_.push_back(p);
        }
      }
      const bool flip = s0.planes()[pl].sign < 0; // raw (u, v) is clockwise seen from outside
      for(const auto& t : b.triangles()) {
        Layout_patch patch;
        patch.plane = pl;
        patch.developed_planes = developed;
        for(int i = 0; i < 3; ++i) {
          patch.vertices[i] = global[t.first[i]];
          patch.paths[i] = gedge[t.second[i]];
        }
        if(flip) {
          patch.vertices = {{patch.vertices[0], patch.vertices[2], patch.vertices[1]}};
          patch.paths = {{patch.paths[2], patch.paths[1], patch.paths[0]}};
        }
        patches_of_plane_[pl].push_back(patches_.size());
        for(std::size_t x : developed)
          patches_of_plane_[x].push_back(patches_.size());
        patches_.push_back(patch);
      }
      if(!developed.empty() && !restriction.empty())
        ++local_regions_;
    }
    if(options.check_result) {
      const Layout_validity r = validity();
      if(!r.valid)
        throw Patch_layout_error(C::invalid_result, r.problem);
    }
  }

  std::array<std::shared_ptr<const Surface>, 2> surfaces_;
  std::array<std::shared_ptr<const Geometry>, 2> geometry_;
  std::vector<Layout_vertex> vertices_;
  std::vector<Layout_path> paths_;
  std::vector<Layout_patch> patches_;
  std::vector<std::size_t> feature_vertex_;
  std::vector<std::pair<std::size_t, std::size_t>> boundary_planes_;
  // The grid-vertex ends of the run of polycube edge each boundary path lies on.
  std::vector<std::pair<std::size_t, std::size_t>> boundary_run_;
  std::vector<std::vector<std::size_t>> patches_of_plane_;
  std::map<std::size_t, std::size_t> strategy_use_;
  std::size_t developed_regions_ = 0;
  std::size_t local_regions_ = 0;
  std::array<Layout_metric, 2> metrics_;
  double metric_scale_ = 1;
  std::size_t metric_subdivisions_ = 4;
  // The development of every region, by its centre plane.
  std::array<std::map<std::size_t, internal::Patch_layout_impl::Unfolding<Surface>>, 2> unfoldings_;
};

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_PATCH_LAYOUT_H
