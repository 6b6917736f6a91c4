// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_PATCH_LAYOUT_H
#define CGAL_POLYCUBE_CROSS_PARAM_PATCH_LAYOUT_H

#include <CGAL/Polycube_cross_param/Error.h>
#include <CGAL/Polycube_cross_param/Polycube_surface.h>
#include <CGAL/Polycube_cross_param/internal/Patch_layout/Layout_checker.h>
#include <CGAL/Polycube_cross_param/internal/Patch_layout/Plane_builder.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <map>
#include <memory>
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
  feature_on_corner,          ///< a feature lies on a polycube corner
  feature_on_edge,            ///< a feature lies on a polycube edge (between two planes) or where planes meet
  feature_plane_mismatch,     ///< a feature pair lies in two different planes (not supported by this construction)
  unmatchable_cyclic_order,   ///< the cyclic orders cannot be matched without soft constraints, which are disabled
  construction_failed,        ///< the construction found no compatible triangulation within its soft-constraint budget
  invalid_result              ///< internal: the result failed the independent validity check (never returned)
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
  case C::different_polycubes: return "the two polycubes do not have the same voxels";
  case C::feature_index_out_of_range: return "a feature index is out of range";
  case C::same_vertex_twice: return "the same point is used by two feature pairs";
  case C::invalid_point: return "a feature point is not a valid point on the polycube";
  case C::coincident_features: return "two features lie at the same point";
  case C::feature_on_corner: return "a feature lies on a polycube corner";
  case C::feature_on_edge: return "a feature lies on a polycube edge";
  case C::feature_plane_mismatch: return "the two features of a pair lie in different planes";
  case C::unmatchable_cyclic_order: return "the cyclic order of the features cannot be matched without soft constraints";
  case C::construction_failed: return "no compatible triangulation was found within the soft-constraint budget";
  case C::invalid_result: return "the constructed layouts failed the validity check";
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
  return static_cast<int>(code) <= static_cast<int>(Patch_layout_error_code::feature_on_edge) ? Failure_kind::bad_input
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
    : Error(Polycube_cross_param::kind(code), std::string(Polycube_cross_param::message(code)) + (detail.empty() ? "" : ": " + detail)), code_(code),
      feature_(feature)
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
  plane_vertex,    ///< a flat surface vertex where three or more planes meet (a turn of a plane's boundary)
  soft_constraint, ///< a pair of points added by the construction so that both layouts become triangulations
  steiner          ///< a pair of points added by refinement
};

/// A vertex of the two layouts: one point on each polycube.
struct Layout_vertex
{
  Layout_vertex_kind kind = Layout_vertex_kind::hard_feature;             ///< what it is
  std::array<std::array<double, 3>, 2> position{};                         ///< its 3D position on polycube 0 and on polycube 1
  std::size_t feature = static_cast<std::size_t>(-1);                      ///< the feature pair index for a hard feature
};

/// A straight piece of a path inside one plane (3D end points on that plane).
struct Path_piece
{
  std::size_t plane = 0;               ///< the plane id (the same on both polycubes)
  std::array<double, 3> source{};      ///< first end point
  std::array<double, 3> target{};      ///< last end point
};

/*!
\brief A path of the layouts between two layout vertices, with its embedding on each polycube:
one piece (inside one plane) or two (inside two adjacent planes, bending on their shared edge).
*/
struct Layout_path
{
  std::size_t source = 0;                              ///< first vertex
  std::size_t target = 0;                              ///< last vertex
  std::array<std::vector<Path_piece>, 2> pieces;       ///< its pieces on polycube 0 and polycube 1
};

/// A patch: a triangle of both layouts, counterclockwise seen from outside, inside one plane.
struct Layout_patch
{
  std::array<std::size_t, 3> vertices{};   ///< its corners (layout vertices)
  std::array<std::size_t, 3> paths{};      ///< its sides: path `i` joins corner `i` to corner `i+1`
  std::size_t plane = 0;                   ///< the plane holding it on both polycubes
};

/// The verdict of the independent validity check (`Patch_layout::validity()`).
struct Layout_validity
{
  bool valid = false;          ///< whether the two layouts are valid and compatible
  std::string problem;         ///< the first problem found, empty when valid
  std::size_t faces = 0;       ///< the number of faces traced from the common rotation system
};

/// Where a point lies in a layout.
struct Layout_location
{
  std::size_t patch = 0;                      ///< the patch holding it
  std::array<double, 3> barycentric{{1, 0, 0}}; ///< its barycentric coordinates in the developed patch
};

/// Options of the patch layout construction.
struct Patch_layout_options
{
  /// The largest number of soft-constraint pairs added in one plane; 0 disables soft constraints
  /// (then a plane whose cyclic orders cannot be matched fails with `unmatchable_cyclic_order`).
  std::size_t max_soft_constraints_per_plane = 64;
  /// Run the independent validity check on the result and throw `invalid_result` when it fails.
  bool check_result = true;
};

/*!
\brief A pair of compatible patch layouts on two polycube surfaces with the same voxels: one
connectivity, two embeddings (ALGORITHM.md section 4, Kraevoy & Sheffer 2004).

Vertices are the hard feature pairs, every polycube corner and every flat vertex where three or
more planes meet (both correspond canonically), and soft constraints added by the construction.
Paths are straight segments inside one plane (the data model and the checker also accept paths
over two adjacent planes; this construction makes only the former). Patches are triangles inside
one plane, so each develops isometrically into the plane's 2D coordinates.

Construction, plane by plane (the planes and their boundaries are the same on both polycubes):
the plane's boundary paths are fixed, then greedy shortest-first path insertion valid in both
layouts (exact predicates in the plane's coordinates: inside the plane, no crossing, no vertex on
the path, the same cyclic order at both ends, no blocking: every other component of the plane's
graph on the same side of the new path on both polycubes), then soft-constraint pairs in
matching faces that are not triangles until both are triangulations.

\tparam GeomTraits the kernel of the polycube surfaces
*/
template <class GeomTraits = Exact_predicates_inexact_constructions_kernel>
class Patch_layout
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
  Patch_layout(const Surface& surface0, const Surface& surface1, const std::vector<Polycube_point>& points0,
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

  /// \return the number of soft-constraint pairs added.
  std::size_t number_of_soft_constraints() const
  {
    return static_cast<std::size_t>(std::count_if(vertices_.begin(), vertices_.end(), [](const Layout_vertex& v) {
      return v.kind == Layout_vertex_kind::soft_constraint;
    }));
  }

  /*!
  \brief checks the two layouts independently of their construction, with exact predicates.

  Checked: every vertex on the surface and off polycube edges; every corner a layout vertex
  (the same on both polycubes); path pieces chained, inside their planes; paths meeting only at
  shared end vertices; no vertex on a path it does not end; the same cyclic order of paths around
  every vertex on both polycubes (quadrants around grid vertices, so the cone angle counts); a
  connected graph whose faces, traced from the common rotation system, are triangles with
  V - E + F = 2 - 2 genus; each face a positive triangle of one plane on both polycubes; and the
  stored patches are exactly these faces.
  \return the verdict
  */
  Layout_validity validity() const
  {
    using namespace internal::Patch_layout_impl;
    Layout_checker<Surface, Layout_vertex, Layout_path> checker({{geometry_[0].get(), geometry_[1].get()}}, vertices_,
                                                                paths_);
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
    const int a = surface(k).planes()[plane].axis, u = (a + 1) % 3, v = (a + 2) % 3;
    const double x = CGAL::to_double(p[u]), y = CGAL::to_double(p[v]);
    Layout_location best;
    double best_min = -std::numeric_limits<double>::infinity();
    for(std::size_t t : patches_of_plane_[plane]) {
      const std::array<std::size_t, 3>& tv = patches_[t].vertices;
      const auto& A = vertices_[tv[0]].position[k];
      const auto& B = vertices_[tv[1]].position[k];
      const auto& C = vertices_[tv[2]].position[k];
      const double det = (B[u] - A[u]) * (C[v] - A[v]) - (B[v] - A[v]) * (C[u] - A[u]);
      if(det == 0)
        continue;
      const double b1 = ((x - A[u]) * (C[v] - A[v]) - (y - A[v]) * (C[u] - A[u])) / det;
      const double b2 = ((B[u] - A[u]) * (y - A[v]) - (B[v] - A[v]) * (x - A[u])) / det;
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
  \brief maps a point of one polycube to the other through the layouts: same patch, same
  barycentric coordinates.
  \param k the polycube of `q` (0 or 1)
  \param q a point on that polycube
  \return its image on polycube `1 - k`
  */
  Polycube_point map(int k, const Polycube_point& q) const
  {
    const Layout_location l = locate(k, q);
    std::array<double, 3> p{{0, 0, 0}};
    for(int i = 0; i < 3; ++i)
      for(int c = 0; c < 3; ++c)
        p[c] += l.barycentric[i] * vertices_[patches_[l.patch].vertices[i]].position[1 - k][c];
    // Stay exactly on the plane of the patch.
    const std::size_t plane = patches_[l.patch].plane;
    const int a = surface(1 - k).planes()[plane].axis;
    p[a] = vertices_[patches_[l.patch].vertices[0]].position[1 - k][a];
    return surface(1 - k).locate(typename GeomTraits::Point_3(p[0], p[1], p[2]));
  }

private:
  using Geometry = internal::Patch_layout_impl::Plane_geometry<Surface>;

  void build(const std::vector<Polycube_point>& points0, const std::vector<Polycube_point>& points1,
             const std::vector<std::pair<std::size_t, std::size_t>>& features, const Patch_layout_options& options)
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
    std::vector<std::size_t> fplane(features.size());
    for(std::size_t i = 0; i < features.size(); ++i) {
      const std::array<std::size_t, 2> idx{{features[i].first, features[i].second}};
      std::array<std::size_t, 2> plane{};
      for(int k = 0; k < 2; ++k) {
        if(idx[k] >= pts[k]->size())
          throw Patch_layout_error(C::feature_index_out_of_range, "pair " + std::to_string(i) + " names point " +
                                                                    std::to_string(idx[k]) + " of " +
                                                                    std::to_string(pts[k]->size()) + " on polycube " +
                                                                    std::to_string(k), i);
        if(!used[k].insert(idx[k]).second)
          throw Patch_layout_error(C::same_vertex_twice, "point " + std::to_string(idx[k]) + " of polycube " +
                                                           std::to_string(k) + " in pair " + std::to_string(i), i);
        const Polycube_point& q = (*pts[k])[idx[k]];
        if(!(static_cast<std::size_t>(q.squarelet) < surface(k).number_of_squarelets()) || !(q.s >= 0 && q.s <= 1) ||
           !(q.t >= 0 && q.t <= 1))
          throw Patch_layout_error(C::invalid_point, "pair " + std::to_string(i) + " on polycube " + std::to_string(k), i);
        const auto p = surface(k).point(q);
        fpos[i][k] = {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
        const Point_class c = geometry_[k]->classify(fpos[i][k]);
        if(c.kind == Point_class::grid_vertex) {
          const auto vd = typename Surface::vertex_descriptor(static_cast<typename Surface::Mesh::size_type>(c.vertex));
          if(surface(k).mesh().degree(vd) != 4)
            throw Patch_layout_error(C::feature_on_corner, "pair " + std::to_string(i) + " on polycube " + std::to_string(k), i);
          throw Patch_layout_error(C::feature_on_edge, "pair " + std::to_string(i) + " on polycube " + std::to_string(k) +
                                                         " lies where three planes meet", i);
        }
        if(c.kind != Point_class::plane_interior)
          throw Patch_layout_error(C::feature_on_edge, "pair " + std::to_string(i) + " on polycube " + std::to_string(k), i);
        plane[k] = c.plane;
      }
      if(plane[0] != plane[1])
        throw Patch_layout_error(C::feature_plane_mismatch, "pair " + std::to_string(i) + ": planes " +
                                                              std::to_string(plane[0]) + " and " + std::to_string(plane[1]), i);
      fplane[i] = plane[0];
    }
    for(int k = 0; k < 2; ++k) {
      std::map<P3, std::size_t> at;
      for(std::size_t i = 0; i < features.size(); ++i) {
        auto ins = at.emplace(fpos[i][k], i);
        if(!ins.second)
          throw Patch_layout_error(C::coincident_features, "pairs " + std::to_string(ins.first->second) + " and " +
                                                             std::to_string(i) + " on polycube " + std::to_string(k), i);
      }
    }
    // Structure vertices (corners and flat vertices where three or more planes meet).
    const auto& mesh = s0.mesh();
    std::vector<std::size_t> layout_of(mesh.number_of_vertices(), npos);
    for(auto v : mesh.vertices()) {
      const std::size_t vi = static_cast<std::size_t>(v);
      if(geometry_[0]->vertex_planes(vi).size() < 3)
        continue;
      Layout_vertex lv;
      lv.kind = mesh.degree(v) != 4 ? Layout_vertex_kind::corner : Layout_vertex_kind::plane_vertex;
      for(int k = 0; k < 2; ++k)
        lv.position[k] = geometry_[k]->vertex_position(vi);
      layout_of[vi] = vertices_.size();
      vertices_.push_back(lv);
    }
    for(std::size_t i = 0; i < features.size(); ++i) {
      Layout_vertex lv;
      lv.kind = Layout_vertex_kind::hard_feature;
      lv.position = fpos[i];
      lv.feature = i;
      feature_vertex_.push_back(vertices_.size());
      vertices_.push_back(lv);
    }
    // Boundary paths: maximal straight chains of squarelet edges between two planes.
    const auto plane_of = s0.plane_map();
    std::vector<char> seen(mesh.number_of_edges(), 0);
    auto between = [&](typename Surface::halfedge_descriptor h) {
      return std::make_pair(plane_of[mesh.face(h)], plane_of[mesh.face(mesh.opposite(h))]);
    };
    for(auto e : mesh.edges()) {
      const auto h = mesh.halfedge(e);
      const auto pq = between(h);
      if(pq.first == pq.second || seen[static_cast<std::size_t>(e)])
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
            if((b.first == pq.first && b.second == pq.second) || (b.first == pq.second && b.second == pq.first)) {
              nx = c;
              found = true;
              break;
            }
          }
          if(!found)
            throw Patch_layout_error(C::construction_failed, "internal: a polycube edge ends at a flat vertex");
          seen[static_cast<std::size_t>(mesh.edge(nx))] = 1;
          g = nx;
        }
      };
      const auto wt = walk(h);
      const auto ws = walk(mesh.opposite(h));
      Layout_path path;
      path.source = layout_of[static_cast<std::size_t>(ws)];
      path.target = layout_of[static_cast<std::size_t>(wt)];
      for(int k = 0; k < 2; ++k) {
        Path_piece pc;
        pc.plane = pq.first;
        pc.source = vertices_[path.source].position[k];
        pc.target = vertices_[path.target].position[k];
        path.pieces[k].push_back(pc);
      }
      boundary_planes_.push_back(pq);
      paths_.push_back(path);
    }
    // Plane by plane.
    const std::array<const Geometry*, 2> g{{geometry_[0].get(), geometry_[1].get()}};
    patches_of_plane_.assign(s0.planes().size(), {});
    for(std::size_t pl = 0; pl < s0.planes().size(); ++pl) {
      Plane_builder<Surface> b(g, pl);
      std::map<std::size_t, std::size_t> local;
      for(std::size_t v = 0; v < vertices_.size(); ++v) {
        const bool in = vertices_[v].kind == Layout_vertex_kind::hard_feature
                          ? fplane[vertices_[v].feature] == pl
                          : g[0]->plane_contains(pl, vertices_[v].position[0]);
        if(in)
          local[v] = b.add_vertex(v, vertices_[v].position);
      }
      for(std::size_t e = 0; e < boundary_planes_.size(); ++e)
        if(boundary_planes_[e].first == pl || boundary_planes_[e].second == pl) {
          const Layout_path& p = paths_[e];
          const int left = g[0]->side_of_boundary(pl, vertices_[p.source].position[0], vertices_[p.target].position[0]);
          b.add_boundary_edge(local.at(p.source), local.at(p.target), e, left);
        }
      if(!b.run(options.max_soft_constraints_per_plane)) {
        if(options.max_soft_constraints_per_plane == 0)
          throw Patch_layout_error(C::unmatchable_cyclic_order, "plane " + std::to_string(pl));
        throw Patch_layout_error(C::construction_failed, "plane " + std::to_string(pl) + " after " +
                                                           std::to_string(b.soft_constraints()) + " soft constraints");
      }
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
            Path_piece pc;
            pc.plane = pl;
            pc.source = vertices_[p.source].position[k];
            pc.target = vertices_[p.target].position[k];
            p.pieces[k].push_back(pc);
          }
          gedge[i] = paths_.size();
          paths_.push_back(p);
        }
      }
      const bool flip = s0.planes()[pl].sign < 0; // raw (u, v) is clockwise seen from outside
      for(const auto& t : b.triangles()) {
        Layout_patch patch;
        patch.plane = pl;
        for(int i = 0; i < 3; ++i) {
          patch.vertices[i] = global[t.first[i]];
          patch.paths[i] = gedge[t.second[i]];
        }
        if(flip) {
          patch.vertices = {{patch.vertices[0], patch.vertices[2], patch.vertices[1]}};
          patch.paths = {{patch.paths[2], patch.paths[1], patch.paths[0]}};
        }
        patches_of_plane_[pl].push_back(patches_.size());
        patches_.push_back(patch);
      }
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
  std::vector<std::vector<std::size_t>> patches_of_plane_;
};

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_PATCH_LAYOUT_H
