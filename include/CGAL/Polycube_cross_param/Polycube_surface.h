// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_SURFACE_H
#define CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_SURFACE_H

#include <CGAL/Polycube_cross_param/Polycube.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <ostream>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief A point on the polycube surface: a squarelet and local coordinates in it.

With `a` the normal axis of the squarelet, `u = (a+1) % 3` and `v = (a+2) % 3`, `s` runs along
axis `u` and `t` along axis `v`, both from 0 at the lower grid line to 1 at the upper one,
whatever the sign of the normal.
*/
struct Polycube_point
{
  SM_Face_index squarelet; ///< the squarelet (a face of `Polycube_surface::mesh()`)
  double s = 0;            ///< the coordinate along axis `(a+1) % 3`, in [0,1]
  double t = 0;            ///< the coordinate along axis `(a+2) % 3`, in [0,1]
};

/*!
\brief The geodesic unfolding of two adjacent planes about a shared edge.

It maps each of the two planes isometrically into one 2D plane: the shared edge lies on the
line `y = 0`, with `x` the coordinate along the edge axis (up to sign); the squarelets of the
first plane next to the edge land at `y < 0`, those of the second plane at `y > 0`, as when the
second plane is turned about the edge into the first one. Both planes keep the orientation given
by their outward normals. A straight segment of the unfolding that crosses the edge is the
shortest path between its ends over the two planes (when it stays inside their images).
*/
struct Plane_unfolding
{
  std::size_t first_plane = 0;  ///< the plane mapped to `y <= 0` next to the edge
  std::size_t second_plane = 0; ///< the plane mapped to `y >= 0` next to the edge
  int edge_axis = 0;            ///< the axis of the shared edge
  int first_axis = 0;           ///< the normal axis of the first plane
  int second_axis = 0;          ///< the normal axis of the second plane
  double first_level = 0;       ///< the coordinate of the first plane along `first_axis`
  double second_level = 0;      ///< the coordinate of the second plane along `second_axis`
  int first_side = 1;           ///< +1 or -1: direction along `second_axis` from the edge into the first plane
  int second_side = 1;          ///< +1 or -1: direction along `first_axis` from the edge into the second plane
  int x_sign = 1;               ///< +1 or -1: sign of the 2D `x` axis relative to `edge_axis`

  /*!
  \brief unfolds a 3D point of one of the two planes.
  \param p a point on the first or second plane (its coordinates in 3D)
  \param on_second_plane whether `p` is taken on the second plane
  \return its 2D position `(x, y)`
  */
  std::array<double, 2> to_2d(const std::array<double, 3>& p, bool on_second_plane) const
  {
    const double x = x_sign * p[edge_axis];
    if(on_second_plane)
      return {{x, second_side * (p[first_axis] - first_level)}};
    return {{x, -first_side * (p[second_axis] - second_level)}};
  }
};

/*!
\brief The surface of a valid polycube: its squarelets as a quad `CGAL::Surface_mesh`, with its
planes, their partition into rectangles (the paper's polycube faces), its corners, points on it
and the unfolding of adjacent planes.

Each squarelet is one quad face, oriented with its outward normal (counterclockwise seen from
outside); `write_off()` can export two triangles per squarelet. Vertices are the grid vertices on
the surface, placed with the polycube's grid lines. Face property maps: `"f:voxel"` (the voxel of
the squarelet, `Cell`), `"f:normal_axis"` (0, 1, 2), `"f:normal_sign"` (+1, -1), `"f:plane"`
(plane id), `"f:face"` (rectangle id); vertex property map `"v:grid_vertex"` (`Cell`).

<b>Planes</b> are the maximal sets of coplanar squarelets with the same normal that are connected
through squarelet edges within the plane. <b>Rectangles</b> partition each plane by a greedy
scan of its cells: the first uncovered cell in (t, s) order starts a run extended along `s` as
far as uncovered cells of the plane go, then along `t` while the whole run is available; the
same scan with `s` and `t` exchanged is run too, and the partition with fewer rectangles is
kept (the first on a tie). Every plane (with holes or not) is covered exactly, but the partition
is not always minimal.
<b>Corners</b> are the surface vertices whose cone angle (pi/2 times the number of incident
squarelets) is not 2 pi: 3 pi/2 at a convex corner, 5 pi/2 or more at a saddle.

\tparam GeomTraits a CGAL kernel; its `Point_3` is the mesh's point type
*/
template <class GeomTraits = Exact_predicates_inexact_constructions_kernel>
class Polycube_surface
{
public:
  /// The kernel.
  using Geom_traits = GeomTraits;
  /// The point type.
  using Point_3 = typename GeomTraits::Point_3;
  /// The squarelet mesh type (quads).
  using Mesh = Surface_mesh<Point_3>;
  /// A squarelet.
  using face_descriptor = typename Mesh::Face_index;
  /// A surface vertex.
  using vertex_descriptor = typename Mesh::Vertex_index;
  /// A surface edge.
  using edge_descriptor = typename Mesh::Edge_index;
  /// A halfedge of the surface.
  using halfedge_descriptor = typename Mesh::Halfedge_index;

  /// A maximal connected set of coplanar squarelets with the same outward normal.
  struct Plane
  {
    int axis = 0;                               ///< the normal axis (0, 1, 2)
    int sign = 1;                               ///< the normal sign (+1 or -1)
    int level = 0;                              ///< the index of the grid line along `axis` it lies on
    std::vector<face_descriptor> squarelets;    ///< its squarelets
    std::vector<std::size_t> rectangles;        ///< its rectangles (indices into `rectangles()`)
  };

  /// A rectangle of the partition of a plane: the paper's polycube face.
  struct Rectangle
  {
    std::size_t plane = 0;                      ///< the plane it partitions
    std::array<int, 2> lo{{0, 0}};              ///< lowest grid-line indices along axes `(a+1)%3`, `(a+2)%3`
    std::array<int, 2> hi{{0, 0}};              ///< highest grid-line indices along the same axes
    std::vector<face_descriptor> squarelets;    ///< its squarelets
  };

  /// A surface vertex where the surface is not flat.
  struct Corner
  {
    vertex_descriptor vertex;                   ///< the surface vertex
    Cell grid_vertex{{0, 0, 0}};                ///< its grid vertex
    int squarelets = 0;                         ///< the number of incident squarelets
    double cone_angle = 0;                      ///< pi/2 times `squarelets`
  };

  /*!
  \brief builds the surface of a polycube.
  \param polycube the polycube
  \throws Polycube_error when the polycube is invalid (`Polycube::validate()`), or
          `grid_too_large` with more than `Polycube::max_cells_per_axis` cells along an axis
  */
  explicit Polycube_surface(const Polycube& polycube) : polycube_(polycube)
  {
    polycube_.validate();
    for(int a = 0; a < 3; ++a)
      if(polycube_.number_of_cells(a) > Polycube::max_cells_per_axis)
        throw Polycube_error(Polycube_error_code::grid_too_large,
                             std::to_string(polycube_.number_of_cells(a)) + " cells along " + Polycube::axis_name(a), 0, a);
    build_mesh();
    build_planes();
    build_rectangles();
    build_corners();
  }

  /*!
  \brief copies a surface.
  \param other the surface to copy
  */
  Polycube_surface(const Polycube_surface& other)
    : polycube_(other.polycube_), mesh_(other.mesh_), squarelet_of_(other.squarelet_of_), planes_(other.planes_),
      rectangles_(other.rectangles_), corners_(other.corners_), plane_adjacency_(other.plane_adjacency_)
  {
    fetch_maps();
  }

  /*!
  \brief copies a surface.
  \param other the surface to copy
  \return this surface
  */
  Polycube_surface& operator=(const Polycube_surface& other)
  {
    if(this != &other) {
      Polycube_surface copy(other);
      *this = std::move(copy);
    }
    return *this;
  }

  /*!
  \brief moves a surface.
  \param other the surface to move from
  */
  Polycube_surface(Polycube_surface&& other) = default;

  /*!
  \brief moves a surface.
  \param other the surface to move from
  \return this surface
  */
  Polycube_surface& operator=(Polycube_surface&& other) = default;

  /// \return the polycube.
  const Polycube& polycube() const { return polycube_; }

  /// \return the quad mesh of squarelets.
  const Mesh& mesh() const { return mesh_; }

  /// \return the number of squarelets.
  std::size_t number_of_squarelets() const { return mesh_.number_of_faces(); }

  /// \name Property maps
  /// @{

  /// \return the map from a squarelet to its voxel.
  typename Mesh::template Property_map<face_descriptor, Cell> voxel_map() const { return voxel_; }
  /// \return the map from a squarelet to its normal axis (0, 1, 2).
  typename Mesh::template Property_map<face_descriptor, int> normal_axis_map() const { return axis_; }
  /// \return the map from a squarelet to its normal sign (+1, -1).
  typename Mesh::template Property_map<face_descriptor, int> normal_sign_map() const { return sign_; }
  /// \return the map from a squarelet to its plane id.
  typename Mesh::template Property_map<face_descriptor, std::size_t> plane_map() const { return plane_; }
  /// \return the map from a squarelet to its rectangle (face) id.
  typename Mesh::template Property_map<face_descriptor, std::size_t> face_map() const { return face_; }
  /// \return the map from a surface vertex to its grid vertex.
  typename Mesh::template Property_map<vertex_descriptor, Cell> grid_vertex_map() const { return gvertex_; }
  /// @}

  /// \name Planes, rectangles, corners
  /// @{

  /// \return the planes.
  const std::vector<Plane>& planes() const { return planes_; }
  /// \return the rectangles partitioning the planes (the paper's polycube faces).
  const std::vector<Rectangle>& rectangles() const { return rectangles_; }
  /// \return the corners, in vertex order.
  const std::vector<Corner>& corners() const { return corners_; }

  /*!
  \brief returns the cone angle at a surface vertex.
  \param v a vertex of `mesh()`
  \return pi/2 times the number of squarelets around `v`
  */
  double cone_angle(vertex_descriptor v) const
  {
    return 0.5 * CGAL_PI * static_cast<double>(mesh_.degree(v));
  }

  /*!
  \brief returns the planes adjacent to a plane.
  \param plane a plane id
  \return the ids of the planes sharing at least one squarelet edge with it, increasing
  */
  std::vector<std::size_t> adjacent_planes(std::size_t plane) const
  {
    std::vector<std::size_t> out;
    for(const std::pair<std::size_t, std::size_t>& pq : plane_adjacency_)
      if(pq.first == plane)
        out.push_back(pq.second);
      else if(pq.second == plane)
        out.push_back(pq.first);
    std::sort(out.begin(), out.end());
    return out;
  }

  /// \return the pairs (p, q), p < q, of adjacent planes, sorted.
  const std::vector<std::pair<std::size_t, std::size_t>>& plane_adjacency() const { return plane_adjacency_; }
  /// @}

  /// \name Topology
  /// @{

  /// \return V - E + F of `mesh()`.
  long euler_characteristic() const
  {
    return static_cast<long>(mesh_.number_of_vertices()) - static_cast<long>(mesh_.number_of_edges()) +
           static_cast<long>(mesh_.number_of_faces());
  }
  /// \return the genus, (2 - V + E - F) / 2.
  int genus() const { return static_cast<int>((2 - euler_characteristic()) / 2); }
  /// @}

  /// \name Points on the polycube
  /// @{

  /*!
  \brief returns the 3D position of a point on the polycube, with the polycube's grid lines.
  \param q the point on the polycube
  \return its position
  \throws Polycube_error `invalid_point` when `q` names no squarelet or s, t are outside [0,1]
  */
  Point_3 point(const Polycube_point& q) const { return point(q, polycube_.all_grid_lines()); }

  /*!
  \brief returns the 3D position of a point on the polycube with other grid-line coordinates
  (e.g. the same voxels fitted to a mesh).
  \param q the point on the polycube
  \param lines grid lines with as many lines per axis as the polycube's
  \return its position
  \throws Polycube_error `invalid_point` for an invalid `q`, `grid_line_count_mismatch` for
          `lines` of the wrong size
  */
  Point_3 point(const Polycube_point& q, const Polycube::Grid_lines& lines) const
  {
    check_point(q);
    for(int a = 0; a < 3; ++a)
      if(lines[a].size() != polycube_.grid_lines(a).size())
        throw Polycube_error(Polycube_error_code::grid_line_count_mismatch, "grid lines of axis " +
                             Polycube::axis_name(a), 0, a);
    const std::array<double, 3> p = position(q, lines);
    return Point_3(p[0], p[1], p[2]);
  }

  /*!
  \brief finds a point on the polycube at a 3D position.
  \param p the position, on the surface up to `tolerance`
  \param tolerance the largest distance to the surface accepted; a negative value means
         1e-9 times the largest extent of the grid
  \return the point on the polycube; on an edge or vertex shared by several squarelets, that of
          the squarelet with the smallest index
  \throws Polycube_error `point_not_on_surface`
  */
  Polycube_point locate(const Point_3& p, double tolerance = -1) const
  {
    return locate(p, polycube_.all_grid_lines(), tolerance);
  }

  /*!
  \brief finds a point on the polycube at a 3D position, with other grid-line coordinates (the
  same voxels fitted elsewhere); the inverse of `point(const Polycube_point&, const Polycube::Grid_lines&) const`.
  \param p the position, on the surface placed with `lines` up to `tolerance`
  \param lines grid lines with as many strictly increasing lines per axis as the polycube's
  \param tolerance the largest distance to the surface accepted; a negative value means
         1e-9 times the largest extent of `lines`
  \return the point on the polycube (the squarelet with the smallest index when several hold it)
  \throws Polycube_error `point_not_on_surface`, or `grid_line_count_mismatch` for `lines` of
          the wrong size
  */
  Polycube_point locate(const Point_3& p, const Polycube::Grid_lines& lines, double tolerance = -1) const
  {
    for(int a = 0; a < 3; ++a)
      if(lines[a].size() != polycube_.grid_lines(a).size())
        throw Polycube_error(Polycube_error_code::grid_line_count_mismatch, "grid lines of axis " +
                             Polycube::axis_name(a), 0, a);
    const std::array<double, 3> x{{to_double(p.x()), to_double(p.y()), to_double(p.z())}};
    if(tolerance < 0) {
      double ext = 0;
      for(int a = 0; a < 3; ++a)
        ext = (std::max)(ext, lines[a].back() - lines[a].front());
      tolerance = 1e-9 * ext;
    }
    bool found = false;
    Polycube_point best;
    for(int a = 0; a < 3; ++a) {
      const int u = (a + 1) % 3, v = (a + 2) % 3;
      for(int level : near_lines(lines[a], x[a], tolerance))
        for(int cu : near_cells(lines[u], x[u], tolerance))
          for(int cv : near_cells(lines[v], x[v], tolerance))
            for(int s = -1; s <= 1; s += 2) {
              auto it = squarelet_of_.find(key(a, s, level, cu, cv));
              if(it == squarelet_of_.end() || (found && !(it->second < best.squarelet)))
                continue;
              found = true;
              best.squarelet = it->second;
              best.s = local(lines[u], cu, x[u]);
              best.t = local(lines[v], cv, x[v]);
            }
    }
    if(!found)
      throw Polycube_error(Polycube_error_code::point_not_on_surface,
                           "(" + std::to_string(x[0]) + ", " + std::to_string(x[1]) + ", " + std::to_string(x[2]) + ")");
    return best;
  }

  /*!
  \brief returns the grid-line indices of the lower corner of a squarelet.
  \param f a squarelet
  \return the grid vertex whose coordinates are the lowest of `f` along each axis
  */
  Cell lower_grid_vertex(face_descriptor f) const
  {
    Cell c = voxel_[f];
    if(sign_[f] > 0)
      ++c[axis_[f]];
    return c;
  }
  /// @}

  /// \name Unfolding
  /// @{

  /*!
  \brief returns the unfolding of the two planes on both sides of a squarelet edge.
  \param e an edge of `mesh()` between squarelets of two different planes
  \return the unfolding; its first plane is that of the face of `halfedge(e)`
  \throws Polycube_error `invalid_structure` when both sides are in the same plane
  */
  Plane_unfolding unfolding(edge_descriptor e) const
  {
    const halfedge_descriptor h = mesh_.halfedge(e);
    const face_descriptor f1 = mesh_.face(h), f2 = mesh_.face(mesh_.opposite(h));
    if(plane_[f1] == plane_[f2])
      throw Polycube_error(Polycube_error_code::invalid_structure, "the edge is inside one plane");
    Plane_unfolding u;
    u.first_plane = plane_[f1];
    u.second_plane = plane_[f2];
    u.first_axis = axis_[f1];
    u.second_axis = axis_[f2];
    u.edge_axis = 3 - u.first_axis - u.second_axis;
    const Cell g1 = lower_grid_vertex(f1), g2 = lower_grid_vertex(f2);
    const int level1 = g1[u.first_axis], level2 = g2[u.second_axis];
    u.first_level = polycube_.grid_line(u.first_axis, level1);
    u.second_level = polycube_.grid_line(u.second_axis, level2);
    // The squarelet f1 spans [g1, g1 + 1] along the second axis; the edge is at level2.
    u.first_side = (g1[u.second_axis] == level2) ? 1 : -1;
    u.second_side = (g2[u.first_axis] == level1) ? 1 : -1;
    // Orientation: (x_sign e_w) x (-first_side e_{a2}) must be the outward normal of plane 1.
    const int c = (u.second_axis == (u.edge_axis + 1) % 3) ? 1 : -1;
    u.x_sign = -sign_[f1] * u.first_side * c;
    return u;
  }

  /*!
  \brief returns the unfolding of two adjacent planes about their first shared squarelet edge.
  \param first_plane the plane mapped next to the edge at `y < 0`
  \param second_plane the other plane
  \return the unfolding
  \throws Polycube_error `invalid_structure` when the planes share no edge
  */
  Plane_unfolding unfolding(std::size_t first_plane, std::size_t second_plane) const
  {
    for(edge_descriptor e : mesh_.edges()) {
      const halfedge_descriptor h = mesh_.halfedge(e);
      const std::size_t p = plane_[mesh_.face(h)], q = plane_[mesh_.face(mesh_.opposite(h))];
      if(p == first_plane && q == second_plane)
        return unfolding(e);
      if(q == first_plane && p == second_plane) {
        Plane_unfolding u = unfolding(e);
        return swap_sides(u);
      }
    }
    throw Polycube_error(Polycube_error_code::invalid_structure,
                         "planes " + std::to_string(first_plane) + " and " + std::to_string(second_plane) +
                           " share no edge");
  }

  /*!
  \brief unfolds a point of one of the two planes of an unfolding.
  \param u the unfolding
  \param q a point on the polycube whose squarelet lies in one of the two planes
  \return its 2D position
  \throws Polycube_error `invalid_point` when `q` is invalid or in another plane
  */
  std::array<double, 2> unfold(const Plane_unfolding& u, const Polycube_point& q) const
  {
    check_point(q);
    const std::size_t p = plane_[q.squarelet];
    if(p != u.first_plane && p != u.second_plane)
      throw Polycube_error(Polycube_error_code::invalid_point, "the squarelet is in neither plane of the unfolding");
    return u.to_2d(position(q, polycube_.all_grid_lines()), p == u.second_plane);
  }
  /// @}

  /*!
  \brief writes the surface in OFF format.
  \param out the stream
  \param triangulated write two triangles per squarelet (diagonal from its first vertex) instead of one quad
  \return `out`
  */
  std::ostream& write_off(std::ostream& out, bool triangulated = true) const
  {
    out.precision(17);
    const std::size_t nf = mesh_.number_of_faces() * (triangulated ? 2 : 1);
    out << "OFF\n" << mesh_.number_of_vertices() << ' ' << nf << " 0\n";
    for(vertex_descriptor v : mesh_.vertices())
      out << mesh_.point(v) << '\n';
    for(face_descriptor f : mesh_.faces()) {
      std::vector<std::size_t> ids;
      for(vertex_descriptor v : vertices_around_face(mesh_.halfedge(f), mesh_))
        ids.push_back(static_cast<std::size_t>(v));
      if(triangulated)
        out << "3 " << ids[0] << ' ' << ids[1] << ' ' << ids[2] << "\n3 " << ids[0] << ' ' << ids[2] << ' ' << ids[3]
            << '\n';
      else
        out << "4 " << ids[0] << ' ' << ids[1] << ' ' << ids[2] << ' ' << ids[3] << '\n';
    }
    return out;
  }

  /*!
  \brief writes the surface in OBJ format.
  \param out the stream
  \param triangulated write two triangles per squarelet (diagonal from its first vertex) instead of one quad
  \return `out`
  */
  std::ostream& write_obj(std::ostream& out, bool triangulated = true) const
  {
    out.precision(17);
    for(vertex_descriptor v : mesh_.vertices())
      out << "v " << mesh_.point(v) << '\n';
    for(face_descriptor f : mesh_.faces()) {
      std::vector<std::size_t> ids;
      for(vertex_descriptor v : vertices_around_face(mesh_.halfedge(f), mesh_))
        ids.push_back(static_cast<std::size_t>(v) + 1);
      if(triangulated)
        out << "f " << ids[0] << ' ' << ids[1] << ' ' << ids[2] << "\nf " << ids[0] << ' ' << ids[2] << ' ' << ids[3]
            << '\n';
      else
        out << "f " << ids[0] << ' ' << ids[1] << ' ' << ids[2] << ' ' << ids[3] << '\n';
    }
    return out;
  }

private:
  static std::int64_t key(int a, int s, int level, int cu, int cv)
  {
    // level, cu, cv < 2^19 on any grid this class can hold in memory.
    return ((((static_cast<std::int64_t>(a) * 2 + (s > 0 ? 1 : 0)) << 19 | level) << 19 | cu) << 19) | cv;
  }

  void check_point(const Polycube_point& q) const
  {
    if(!(static_cast<std::size_t>(q.squarelet) < mesh_.number_of_faces()) || !(q.s >= 0 && q.s <= 1) ||
       !(q.t >= 0 && q.t <= 1))
      throw Polycube_error(Polycube_error_code::invalid_point,
                           "squarelet " + std::to_string(static_cast<std::size_t>(q.squarelet)) + ", s = " +
                             std::to_string(q.s) + ", t = " + std::to_string(q.t));
  }

  std::array<double, 3> position(const Polycube_point& q, const Polycube::Grid_lines& L) const
  {
    const int a = axis_[q.squarelet], u = (a + 1) % 3, v = (a + 2) % 3;
    const Cell g = lower_grid_vertex(q.squarelet);
    std::array<double, 3> p;
    p[a] = L[a][g[a]];
    p[u] = L[u][g[u]] + q.s * (L[u][g[u] + 1] - L[u][g[u]]);
    p[v] = L[v][g[v]] + q.t * (L[v][g[v] + 1] - L[v][g[v]]);
    return p;
  }

  static std::vector<int> near_lines(const std::vector<double>& l, double x, double tol)
  {
    std::vector<int> out;
    auto it = std::lower_bound(l.begin(), l.end(), x - tol);
    for(; it != l.end() && *it <= x + tol; ++it)
      out.push_back(static_cast<int>(it - l.begin()));
    return out;
  }

  // The cells [l[i], l[i+1]] that hold x up to tol.
  static std::vector<int> near_cells(const std::vector<double>& l, double x, double tol)
  {
    std::vector<int> out;
    const int n = static_cast<int>(l.size()) - 1;
    int i = static_cast<int>(std::lower_bound(l.begin(), l.end(), x - tol) - l.begin()) - 1;
    for(i = (std::max)(i, 0); i < n && l[i] - tol <= x; ++i)
      if(x <= l[i + 1] + tol)
        out.push_back(i);
    return out;
  }

  static double local(const std::vector<double>& l, int cell, double x)
  {
    return (std::min)(1.0, (std::max)(0.0, (x - l[cell]) / (l[cell + 1] - l[cell])));
  }

  static Plane_unfolding swap_sides(Plane_unfolding u)
  {
    Plane_unfolding w = u;
    w.first_plane = u.second_plane;
    w.second_plane = u.first_plane;
    w.first_axis = u.second_axis;
    w.second_axis = u.first_axis;
    w.first_level = u.second_level;
    w.second_level = u.first_level;
    w.first_side = u.second_side;
    w.second_side = u.first_side;
    // The old second plane now lies at y < 0: mirror y, and mirror x to keep orientation.
    w.x_sign = -u.x_sign;
    return w;
  }

  // The property maps are handles into mesh_: a copied mesh needs its own handles.
  void fetch_maps()
  {
    voxel_ = mesh_.template property_map<face_descriptor, Cell>("f:voxel").first;
    axis_ = mesh_.template property_map<face_descriptor, int>("f:normal_axis").first;
    sign_ = mesh_.template property_map<face_descriptor, int>("f:normal_sign").first;
    plane_ = mesh_.template property_map<face_descriptor, std::size_t>("f:plane").first;
    face_ = mesh_.template property_map<face_descriptor, std::size_t>("f:face").first;
    gvertex_ = mesh_.template property_map<vertex_descriptor, Cell>("v:grid_vertex").first;
  }

  void build_mesh()
  {
    mesh_.template add_property_map<face_descriptor, Cell>("f:voxel", Cell{{0, 0, 0}});
    mesh_.template add_property_map<face_descriptor, int>("f:normal_axis", 0);
    mesh_.template add_property_map<face_descriptor, int>("f:normal_sign", 1);
    mesh_.template add_property_map<face_descriptor, std::size_t>("f:plane", 0);
    mesh_.template add_property_map<face_descriptor, std::size_t>("f:face", 0);
    mesh_.template add_property_map<vertex_descriptor, Cell>("v:grid_vertex", Cell{{0, 0, 0}});
    fetch_maps();
    std::map<Cell, vertex_descriptor> vertex_of;
    auto vertex = [&](const Cell& g) {
      auto it = vertex_of.find(g);
      if(it != vertex_of.end())
        return it->second;
      const vertex_descriptor v = mesh_.add_vertex(Point_3(polycube_.grid_line(0, g[0]), polycube_.grid_line(1, g[1]),
                                                           polycube_.grid_line(2, g[2])));
      gvertex_[v] = g;
      vertex_of.emplace(g, v);
      return v;
    };
    for(const Cell& c : polycube_.voxels())
      for(int a = 0; a < 3; ++a)
        for(int s = -1; s <= 1; s += 2) {
          Cell d = c;
          d[a] += s;
          if(polycube_.is_voxel(d))
            continue;
          const int u = (a + 1) % 3, v = (a + 2) % 3;
          Cell g = c;
          if(s > 0)
            ++g[a];
          // (u, v, a) is right-handed: counterclockwise from +a is (0,0) (1,0) (1,1) (0,1).
          static const int du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};
          std::array<vertex_descriptor, 4> q;
          for(int k = 0; k < 4; ++k) {
            const int kk = s > 0 ? k : (4 - k) % 4;
            Cell w = g;
            w[u] += du[kk];
            w[v] += dv[kk];
            q[k] = vertex(w);
          }
          const face_descriptor f = mesh_.add_face(q[0], q[1], q[2], q[3]);
          if(f == Mesh::null_face())
            throw Polycube_error(Polycube_error_code::invalid_structure,
                                 "internal: squarelet of voxel (" + std::to_string(c[0]) + ", " + std::to_string(c[1]) +
                                   ", " + std::to_string(c[2]) + ") could not be added");
          voxel_[f] = c;
          axis_[f] = a;
          sign_[f] = s;
          squarelet_of_.emplace(key(a, s, g[a], g[u], g[v]), f);
        }
  }

  void build_planes()
  {
    std::vector<char> done(mesh_.number_of_faces(), 0);
    for(face_descriptor f0 : mesh_.faces()) {
      if(done[f0])
        continue;
      Plane pl;
      pl.axis = axis_[f0];
      pl.sign = sign_[f0];
      pl.level = lower_grid_vertex(f0)[pl.axis];
      const std::size_t id = planes_.size();
      std::vector<face_descriptor> stack{f0};
      done[f0] = 1;
      while(!stack.empty()) {
        const face_descriptor f = stack.back();
        stack.pop_back();
        plane_[f] = id;
        pl.squarelets.push_back(f);
        for(halfedge_descriptor h : halfedges_around_face(mesh_.halfedge(f), mesh_)) {
          const face_descriptor g = mesh_.face(mesh_.opposite(h));
          if(!done[g] && axis_[g] == pl.axis && sign_[g] == pl.sign && lower_grid_vertex(g)[pl.axis] == pl.level) {
            done[g] = 1;
            stack.push_back(g);
          }
        }
      }
      std::sort(pl.squarelets.begin(), pl.squarelets.end());
      planes_.push_back(std::move(pl));
    }
    std::set<std::pair<std::size_t, std::size_t>> adj;
    for(edge_descriptor e : mesh_.edges()) {
      const halfedge_descriptor h = mesh_.halfedge(e);
      const std::size_t p = plane_[mesh_.face(h)], q = plane_[mesh_.face(mesh_.opposite(h))];
      if(p != q)
        adj.emplace((std::min)(p, q), (std::max)(p, q));
    }
    plane_adjacency_.assign(adj.begin(), adj.end());
  }

  // Greedy partition of the cells of a w x h bitmap into rectangles {i0, j0, i1, j1} (inclusive):
  // the first free cell in scan order starts a run along the fast axis, extended along the slow
  // axis while the whole run is free. `transposed` makes s the slow axis instead of t.
  static std::vector<std::array<int, 4>> greedy_rectangles(const std::vector<char>& in, int w, int h, bool transposed)
  {
    std::vector<char> covered(in.size(), 0);
    auto free_cell = [&](int i, int j) {
      const std::size_t k = static_cast<std::size_t>(j) * w + i;
      return in[k] && !covered[k];
    };
    const int nf = transposed ? h : w, ns = transposed ? w : h; // fast and slow extents
    auto free_fs = [&](int f, int sl) { return transposed ? free_cell(sl, f) : free_cell(f, sl); };
    std::vector<std::array<int, 4>> out;
    for(int sl = 0; sl < ns; ++sl)
      for(int f = 0; f < nf; ++f) {
        if(!free_fs(f, sl))
          continue;
        int f1 = f;
        while(f1 + 1 < nf && free_fs(f1 + 1, sl))
          ++f1;
        int s1 = sl;
        for(;;) {
          if(s1 + 1 >= ns)
            break;
          bool full = true;
          for(int x = f; x <= f1 && full; ++x)
            full = free_fs(x, s1 + 1);
          if(!full)
            break;
          ++s1;
        }
        const std::array<int, 4> r = transposed ? std::array<int, 4>{{sl, f, s1, f1}} : std::array<int, 4>{{f, sl, f1, s1}};
        for(int j = r[1]; j <= r[3]; ++j)
          for(int i = r[0]; i <= r[2]; ++i)
            covered[static_cast<std::size_t>(j) * w + i] = 1;
        out.push_back(r);
      }
    return out;
  }

  void build_rectangles()
  {
    for(std::size_t id = 0; id < planes_.size(); ++id) {
      Plane& pl = planes_[id];
      const int u = (pl.axis + 1) % 3, v = (pl.axis + 2) % 3;
      std::array<int, 2> lo{{1 << 30, 1 << 30}}, hi{{-1, -1}};
      for(face_descriptor f : pl.squarelets) {
        const Cell g = lower_grid_vertex(f);
        lo = {{(std::min)(lo[0], g[u]), (std::min)(lo[1], g[v])}};
        hi = {{(std::max)(hi[0], g[u]), (std::max)(hi[1], g[v])}};
      }
      const int w = hi[0] - lo[0] + 1, h = hi[1] - lo[1] + 1;
      std::vector<face_descriptor> cell(static_cast<std::size_t>(w) * h, Mesh::null_face());
      std::vector<char> in(cell.size(), 0);
      for(face_descriptor f : pl.squarelets) {
        const Cell g = lower_grid_vertex(f);
        const std::size_t k = static_cast<std::size_t>(g[v] - lo[1]) * w + (g[u] - lo[0]);
        cell[k] = f;
        in[k] = 1;
      }
      // Both scan orders; keep the one with fewer rectangles (rows first on a tie).
      std::vector<std::array<int, 4>> rects = greedy_rectangles(in, w, h, false);
      std::vector<std::array<int, 4>> other = greedy_rectangles(in, w, h, true);
      if(other.size() < rects.size())
        rects.swap(other);
      for(const std::array<int, 4>& q : rects) {
        Rectangle r;
        r.plane = id;
        r.lo = {{lo[0] + q[0], lo[1] + q[1]}};
        r.hi = {{lo[0] + q[2] + 1, lo[1] + q[3] + 1}};
        const std::size_t rid = rectangles_.size();
        for(int y = q[1]; y <= q[3]; ++y)
          for(int x = q[0]; x <= q[2]; ++x) {
            const std::size_t k = static_cast<std::size_t>(y) * w + x;
            face_[cell[k]] = rid;
            r.squarelets.push_back(cell[k]);
          }
        std::sort(r.squarelets.begin(), r.squarelets.end());
        pl.rectangles.push_back(rid);
        rectangles_.push_back(std::move(r));
      }
    }
  }

  void build_corners()
  {
    for(vertex_descriptor v : mesh_.vertices()) {
      const int k = static_cast<int>(mesh_.degree(v));
      if(k == 4)
        continue;
      Corner c;
      c.vertex = v;
      c.grid_vertex = gvertex_[v];
      c.squarelets = k;
      c.cone_angle = cone_angle(v);
      corners_.push_back(c);
    }
  }

  Polycube polycube_;
  Mesh mesh_;
  typename Mesh::template Property_map<face_descriptor, Cell> voxel_;
  typename Mesh::template Property_map<face_descriptor, int> axis_;
  typename Mesh::template Property_map<face_descriptor, int> sign_;
  typename Mesh::template Property_map<face_descriptor, std::size_t> plane_;
  typename Mesh::template Property_map<face_descriptor, std::size_t> face_;
  typename Mesh::template Property_map<vertex_descriptor, Cell> gvertex_;
  std::map<std::int64_t, face_descriptor> squarelet_of_;
  std::vector<Plane> planes_;
  std::vector<Rectangle> rectangles_;
  std::vector<Corner> corners_;
  std::vector<std::pair<std::size_t, std::size_t>> plane_adjacency_;
};

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_SURFACE_H
