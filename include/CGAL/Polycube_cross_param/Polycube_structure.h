// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_STRUCTURE_H
#define CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_STRUCTURE_H

#include <CGAL/Polycube_cross_param/Polycube.h>
#include <CGAL/Polycube_cross_param/Polycube_surface.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief The combinatorial view of a polycube: charts with a direction each, the vertices and
edges of their boundaries, adjacency and corners; without any coordinate.

A chart is a plane of the polycube surface (`Polycube_surface::Plane`), with a normal direction
(axis and sign). Its boundary is made of one or more closed loops (a chart with holes has
several), each a cyclic sequence of structure vertices, counterclockwise seen from outside the
polycube. Structure vertices are the surface vertices where three or more charts meet (every
turn of a chart boundary and every corner is one); structure edges are the maximal boundary
segments between two charts.

The geometry is one coordinate per chart (its plane `x_axis = coordinate`); a vertex lies at the
coordinates of its incident charts of each axis. Two meshes can share one structure and keep their
own coordinates. `to_polycube()` turns a structure and coordinates back into voxels when they
realise it.
*/
class Polycube_structure
{
public:
  /// A chart (plane) of the polycube surface.
  struct Chart
  {
    int axis = 0;                                ///< the normal axis (0, 1, 2)
    int sign = 1;                                ///< the normal sign (+1, -1)
    std::vector<std::vector<std::size_t>> loops; ///< boundary loops of vertex ids, counterclockwise from outside
  };

  /// A vertex of the structure: a point where three or more charts meet.
  struct Vertex
  {
    std::vector<std::size_t> charts;              ///< the incident charts, increasing
    std::array<std::size_t, 3> coordinate_chart{{0, 0, 0}}; ///< per axis, an incident chart of that axis giving the coordinate
    int squarelets = 4;                           ///< the number of squarelets around it (cone angle / (pi/2))
  };

  /// An edge of the structure: a maximal straight or bent boundary segment between two charts.
  struct Edge
  {
    std::size_t source = 0; ///< the first vertex
    std::size_t target = 0; ///< the last vertex
    std::size_t left = 0;   ///< the chart whose boundary loop runs from `source` to `target`
    std::size_t right = 0;  ///< the chart on the other side
  };

  /// constructs an empty structure.
  Polycube_structure() = default;

  /*!
  \brief extracts the structure of a polycube surface; chart `i` is plane `i` of the surface.
  \tparam GeomTraits the kernel of the surface
  \param surface the surface
  */
  template <class GeomTraits>
  explicit Polycube_structure(const Polycube_surface<GeomTraits>& surface)
  {
    build(surface);
  }

  /*!
  \brief extracts the structure of a polycube and its chart coordinates.
  \param polycube a valid polycube
  \param coordinates receives one coordinate per chart (the grid line of its plane)
  \return the structure
  \throws Polycube_error when the polycube is invalid
  */
  static Polycube_structure from_polycube(const Polycube& polycube, std::vector<double>& coordinates)
  {
    const Polycube_surface<> surface(polycube);
    coordinates = chart_coordinates(surface);
    return Polycube_structure(surface);
  }

  /*!
  \brief returns the coordinates of the charts of a surface (the grid line of each plane).
  \tparam GeomTraits the kernel of the surface
  \param surface the surface
  \return one coordinate per plane
  */
  template <class GeomTraits>
  static std::vector<double> chart_coordinates(const Polycube_surface<GeomTraits>& surface)
  {
    std::vector<double> out;
    for(const auto& p : surface.planes())
      out.push_back(surface.polycube().grid_line(p.axis, p.level));
    return out;
  }

  /// \return the charts.
  const std::vector<Chart>& charts() const { return charts_; }
  /// \return the vertices.
  const std::vector<Vertex>& vertices() const { return vertices_; }
  /// \return the edges.
  const std::vector<Edge>& edges() const { return edges_; }

  /// \return the pairs (p, q), p < q, of charts sharing an edge, sorted.
  std::vector<std::pair<std::size_t, std::size_t>> adjacency() const
  {
    std::set<std::pair<std::size_t, std::size_t>> s;
    for(const Edge& e : edges_)
      s.emplace((std::min)(e.left, e.right), (std::max)(e.left, e.right));
    return std::vector<std::pair<std::size_t, std::size_t>>(s.begin(), s.end());
  }

  /// \return the ids of the vertices whose cone angle is not 2 pi (the corners).
  std::vector<std::size_t> corners() const
  {
    std::vector<std::size_t> out;
    for(std::size_t v = 0; v < vertices_.size(); ++v)
      if(vertices_[v].squarelets != 4)
        out.push_back(v);
    return out;
  }

  /*!
  \brief returns the cone angle at a vertex.
  \param v a vertex id
  \return pi/2 times the number of squarelets around it
  */
  double cone_angle(std::size_t v) const { return 0.5 * CGAL_PI * vertices_.at(v).squarelets; }

  /*!
  \brief returns the position of a vertex for given chart coordinates.
  \param v a vertex id
  \param coordinates one coordinate per chart
  \return its position (x, y, z)
  */
  std::array<double, 3> position(std::size_t v, const std::vector<double>& coordinates) const
  {
    std::array<double, 3> p;
    for(int a = 0; a < 3; ++a)
      p[a] = coordinates.at(vertices_.at(v).coordinate_chart[a]);
    return p;
  }

  /*!
  \brief builds the voxel form realising the structure with given chart coordinates.

  The grid lines of each axis are the distinct coordinates of the charts of that axis; a cell is
  a voxel when its centre is inside the surface (even-odd count of the charts of axis X crossed
  by a ray towards +X). The result is accepted only when its own structure equals this one
  (up to the numbering), which fails when the coordinates change the order of the planes.
  Grid lines that carry no chart in a source polycube are not recovered.
  \param coordinates one coordinate per chart
  \return the polycube
  \throws Polycube_error `invalid_structure` when the coordinates have the wrong size, are not
          finite, disagree at a vertex (two incident charts of one axis with different
          coordinates) or do not realise the structure
  */
  Polycube to_polycube(const std::vector<double>& coordinates) const
  {
    using Code = Polycube_error_code;
    if(coordinates.size() != charts_.size())
      throw Polycube_error(Code::invalid_structure, std::to_string(coordinates.size()) + " coordinates for " +
                                                      std::to_string(charts_.size()) + " charts");
    for(double x : coordinates)
      if(!std::isfinite(x))
        throw Polycube_error(Code::invalid_structure, "a chart coordinate is not finite");
    for(std::size_t v = 0; v < vertices_.size(); ++v)
      for(std::size_t c : vertices_[v].charts) {
        const int a = charts_[c].axis;
        if(coordinates[c] != coordinates[vertices_[v].coordinate_chart[a]])
          throw Polycube_error(Code::invalid_structure, "charts " + std::to_string(c) + " and " +
                                                          std::to_string(vertices_[v].coordinate_chart[a]) +
                                                          " meet at vertex " + std::to_string(v) +
                                                          " with different coordinates");
      }
    Polycube::Grid_lines lines;
    for(std::size_t c = 0; c < charts_.size(); ++c)
      lines[charts_[c].axis].push_back(coordinates[c]);
    for(int a = 0; a < 3; ++a) {
      std::sort(lines[a].begin(), lines[a].end());
      lines[a].erase(std::unique(lines[a].begin(), lines[a].end()), lines[a].end());
      if(lines[a].size() < 2)
        throw Polycube_error(Code::invalid_structure, "fewer than two distinct chart coordinates along " +
                                                        Polycube::axis_name(a));
    }
    std::vector<Cell> voxels;
    const std::array<int, 3> n{{static_cast<int>(lines[0].size()) - 1, static_cast<int>(lines[1].size()) - 1,
                                static_cast<int>(lines[2].size()) - 1}};
    for(int j = 0; j < n[1]; ++j)
      for(int k = 0; k < n[2]; ++k) {
        const double y = 0.5 * (lines[1][j] + lines[1][j + 1]), z = 0.5 * (lines[2][k] + lines[2][k + 1]);
        // The X charts whose polygon contains (y, z): the ray along the cell row crosses them.
        std::vector<double> crossings;
        for(std::size_t c = 0; c < charts_.size(); ++c)
          if(charts_[c].axis == 0 && contains(c, coordinates, y, z))
            crossings.push_back(coordinates[c]);
        std::sort(crossings.begin(), crossings.end());
        for(int i = 0; i < n[0]; ++i) {
          const double x = 0.5 * (lines[0][i] + lines[0][i + 1]);
          const std::size_t right = static_cast<std::size_t>(
            crossings.end() - std::upper_bound(crossings.begin(), crossings.end(), x));
          if(right % 2 == 1)
            voxels.push_back(Cell{{i, j, k}});
        }
      }
    Polycube result(std::move(lines), std::move(voxels));
    if(std::optional<Polycube_error> e = result.diagnose())
      throw Polycube_error(Code::invalid_structure, std::string("the coordinates give an invalid polycube: ") + e->what());
    std::vector<double> rc;
    const Polycube_structure rs = from_polycube(result, rc);
    if(!rs.same_geometry(rc, *this, coordinates))
      throw Polycube_error(Code::invalid_structure, "the coordinates do not realise this structure");
    return result;
  }

  /*!
  \brief compares this structure with given coordinates to another one, up to the numbering.
  \param coordinates the coordinates of this structure's charts
  \param other the other structure
  \param other_coordinates the coordinates of the other structure's charts
  \return whether both have the same numbers of charts, vertices and edges and the same charts
          (direction, coordinate and the positions of their loops' vertices)
  */
  bool same_geometry(const std::vector<double>& coordinates, const Polycube_structure& other,
                     const std::vector<double>& other_coordinates) const
  {
    if(charts_.size() != other.charts_.size() || vertices_.size() != other.vertices_.size() ||
       edges_.size() != other.edges_.size())
      return false;
    std::multiset<std::vector<double>> a, b;
    for(std::size_t c = 0; c < charts_.size(); ++c)
      a.insert(chart_key(c, coordinates));
    for(std::size_t c = 0; c < other.charts_.size(); ++c)
      b.insert(other.chart_key(c, other_coordinates));
    return a == b;
  }

private:
  std::vector<double> chart_key(std::size_t c, const std::vector<double>& coordinates) const
  {
    std::vector<double> key{static_cast<double>(charts_[c].axis), static_cast<double>(charts_[c].sign), coordinates[c]};
    std::vector<std::array<double, 3>> pts;
    for(const std::vector<std::size_t>& loop : charts_[c].loops)
      for(std::size_t v : loop)
        pts.push_back(position(v, coordinates));
    std::sort(pts.begin(), pts.end());
    for(const std::array<double, 3>& p : pts)
      key.insert(key.end(), p.begin(), p.end());
    return key;
  }

  // Even-odd test of (y, z) against the loops of an X chart.
  bool contains(std::size_t c, const std::vector<double>& coordinates, double y, double z) const
  {
    bool inside = false;
    for(const std::vector<std::size_t>& loop : charts_[c].loops)
      for(std::size_t i = 0; i < loop.size(); ++i) {
        const std::array<double, 3> p = position(loop[i], coordinates);
        const std::array<double, 3> q = position(loop[(i + 1) % loop.size()], coordinates);
        if((p[2] > z) != (q[2] > z)) {
          const double yc = p[1] + (z - p[2]) * (q[1] - p[1]) / (q[2] - p[2]);
          if(yc > y)
            inside = !inside;
        }
      }
    return inside;
  }

  template <class GeomTraits>
  void build(const Polycube_surface<GeomTraits>& surface)
  {
    using Surface = Polycube_surface<GeomTraits>;
    using halfedge_descriptor = typename Surface::halfedge_descriptor;
    using vertex_descriptor = typename Surface::vertex_descriptor;
    const typename Surface::Mesh& m = surface.mesh();
    const auto plane = surface.plane_map();
    for(const auto& p : surface.planes()) {
      Chart c;
      c.axis = p.axis;
      c.sign = p.sign;
      charts_.push_back(c);
    }
    // Structure vertices: three or more incident charts.
    std::map<vertex_descriptor, std::size_t> id;
    for(vertex_descriptor v : m.vertices()) {
      std::set<std::size_t> cs;
      for(halfedge_descriptor h : halfedges_around_target(m.halfedge(v), m))
        cs.insert(plane[m.face(h)]);
      if(cs.size() < 3 && m.degree(v) == 4)
        continue;
      Vertex x;
      x.charts.assign(cs.begin(), cs.end());
      x.squarelets = static_cast<int>(m.degree(v));
      std::array<bool, 3> have{{false, false, false}};
      for(std::size_t c : x.charts)
        if(!have[charts_[c].axis]) {
          have[charts_[c].axis] = true;
          x.coordinate_chart[charts_[c].axis] = c;
        }
      if(!(have[0] && have[1] && have[2]))
        throw Polycube_error(Polycube_error_code::invalid_structure, "internal: a structure vertex misses an axis");
      id.emplace(v, vertices_.size());
      vertices_.push_back(x);
    }
    // Chart boundaries: walk the halfedges of each plane whose opposite face is in another plane.
    auto on_boundary = [&](halfedge_descriptor h) { return plane[m.face(h)] != plane[m.face(m.opposite(h))]; };
    std::set<halfedge_descriptor> seen;
    for(halfedge_descriptor h0 : m.halfedges()) {
      if(!on_boundary(h0) || seen.count(h0))
        continue;
      const std::size_t c = plane[m.face(h0)];
      std::vector<halfedge_descriptor> loop_h;
      halfedge_descriptor h = h0;
      do {
        loop_h.push_back(h);
        h = m.next(h);
        while(!on_boundary(h))
          h = m.next(m.opposite(h));
      } while(h != h0);
      for(halfedge_descriptor x : loop_h)
        seen.insert(x);
      std::size_t first = 0;
      while(first < loop_h.size() && !id.count(m.source(loop_h[first])))
        ++first;
      if(first == loop_h.size())
        throw Polycube_error(Polycube_error_code::invalid_structure, "internal: a chart boundary loop has no vertex");
      // Start the loop at a structure vertex (every boundary loop turns at least four times).
      std::rotate(loop_h.begin(), loop_h.begin() + first, loop_h.end());
      std::vector<std::size_t> loop;
      for(std::size_t i = 0; i < loop_h.size(); ++i) {
        const halfedge_descriptor x = loop_h[i];
        auto it = id.find(m.source(x));
        if(it == id.end())
          continue;
        loop.push_back(it->second);
        // The edge from this vertex to the next structure vertex, stored once (left < right).
        const std::size_t other = plane[m.face(m.opposite(x))];
        std::size_t j = i + 1;
        while(j < loop_h.size() && !id.count(m.source(loop_h[j])))
          ++j;
        const vertex_descriptor t = (j < loop_h.size()) ? m.source(loop_h[j]) : m.source(loop_h.front());
        if(c < other) {
          Edge e;
          e.source = it->second;
          e.target = id.at(t);
          e.left = c;
          e.right = other;
          edges_.push_back(e);
        }
      }
      charts_[c].loops.push_back(std::move(loop));
    }
  }

  std::vector<Chart> charts_;
  std::vector<Vertex> vertices_;
  std::vector<Edge> edges_;
};

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_STRUCTURE_H
