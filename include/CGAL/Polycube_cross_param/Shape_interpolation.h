// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_SHAPE_INTERPOLATION_H
#define CGAL_POLYCUBE_CROSS_PARAM_SHAPE_INTERPOLATION_H

/*!
\file Shape_interpolation.h
\brief The interpolation interface of the morph: vertex positions at a time `t` in [0, 1] between
two compatible meshes (one connectivity, two position sets), and the baseline
`Linear_interpolation`. A better scheme (as-rigid-as-possible, Alexa et al. 2000, Xu et al.
2005) derives from the same base class and plugs into the same writers (`Morph_output.h`,
`Morph_gltf.h`).
*/

#include <CGAL/Polycube_cross_param/Cross_parameterization_error.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/// A triangle of a compatible mesh pair: three vertex indices, counter-clockwise seen from outside.
using Index_triangle = std::array<std::size_t, 3>;

/*!
\brief returns the triangles of a triangle mesh as vertex indices, one per face in the order of
`faces(mesh)`, its corners in the order `source(h)`, `target(h)`, `target(next(h))` of
`h = halfedge(f)` (the corner order of the barycentric coordinates of `Surface_location`).
\tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
\param mesh the mesh
\return the triangles; vertex `i` is the i-th of `vertices(mesh)` (its initialized vertex index)
*/
template <class TriangleMesh>
std::vector<Index_triangle> index_triangles(const TriangleMesh& mesh)
{
  const auto vim = CGAL::get_initialized_vertex_index_map(mesh);
  std::vector<Index_triangle> out;
  out.reserve(static_cast<std::size_t>(num_faces(mesh)));
  for(auto f : faces(mesh)) {
    const auto h = halfedge(f, mesh);
    out.push_back({{static_cast<std::size_t>(get(vim, source(h, mesh))), static_cast<std::size_t>(get(vim, target(h, mesh))),
                    static_cast<std::size_t>(get(vim, target(next(h, mesh), mesh)))}});
  }
  return out;
}

/*!
\brief returns the positions of the vertices of a mesh, in the order of `vertices(mesh)` (the
vertex indices of `index_triangles()`).
\tparam Mesh a model of `VertexListGraph` with an internal vertex point map
\param mesh the mesh
\return the positions
*/
template <class Mesh>
std::vector<typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::const_type>::value_type>
vertex_points(const Mesh& mesh)
{
  const auto vpm = get(CGAL::vertex_point, mesh);
  std::vector<typename boost::property_traits<decltype(vpm)>::value_type> out;
  out.reserve(static_cast<std::size_t>(num_vertices(mesh)));
  for(auto v : vertices(mesh))
    out.push_back(get(vpm, v));
  return out;
}

/*!
\brief Base class of the shape interpolations: the vertex positions of one connectivity at any
time `t` in [0, 1], `t = 0` giving the source positions and `t = 1` the target positions.
\tparam Point_3 the point type (constructible from three `double`, with `x()`, `y()`, `z()`)
*/
template <class Point_3> class Shape_interpolator
{
public:
  virtual ~Shape_interpolator() = default;

  /// \return the number of vertices of every frame.
  virtual std::size_t number_of_vertices() const = 0;

  /*!
  \brief computes the vertex positions at time `t`.
  \param t the time, in [0, 1] (values outside are clamped)
  \param out the positions, resized to `number_of_vertices()`
  */
  virtual void positions(double t, std::vector<Point_3>& out) const = 0;

  /*!
  \brief returns the vertex positions at time `t`.
  \param t the time, in [0, 1] (values outside are clamped)
  \return the positions
  */
  std::vector<Point_3> positions(double t) const
  {
    std::vector<Point_3> out;
    positions(t, out);
    return out;
  }
};

/*!
\brief The baseline morph: each vertex moves on the straight segment from its source position to
its target position, `p(t) = (1 - t) p_source + t p_target`.
\tparam Point_3 the point type
*/
template <class Point_3> class Linear_interpolation : public Shape_interpolator<Point_3>
{
public:
  /*!
  \brief constructs the interpolation between two compatible position sets.
  \param source the positions at `t = 0`
  \param target the positions at `t = 1`, same size and vertex order
  \throws Cross_parameterization_error with code `incompatible_positions` when the sizes differ
          or are zero
  */
  Linear_interpolation(std::vector<Point_3> source, std::vector<Point_3> target)
      : source_(std::move(source)), target_(std::move(target))
  {
    if(source_.size() != target_.size() || source_.empty())
      throw Cross_parameterization_error(Cross_parameterization_error_code::incompatible_positions,
                                         std::to_string(source_.size()) + " source and " +
                                             std::to_string(target_.size()) + " target positions");
  }

  /// \return the number of vertices.
  std::size_t number_of_vertices() const override { return source_.size(); }

  /*!
  \brief computes `(1 - t) p_source + t p_target` for every vertex.
  \param t the time, clamped to [0, 1]
  \param out the positions
  */
  void positions(double t, std::vector<Point_3>& out) const override
  {
    t = t < 0 ? 0.0 : (t > 1 ? 1.0 : t);
    out.clear();
    out.reserve(source_.size());
    for(std::size_t i = 0; i < source_.size(); ++i) {
      const Point_3& a = source_[i];
      const Point_3& b = target_[i];
      if(t == 0)
        out.push_back(a); // the end frames are exactly the inputs
      else if(t == 1)
        out.push_back(b);
      else
        out.emplace_back((1 - t) * CGAL::to_double(a.x()) + t * CGAL::to_double(b.x()),
                         (1 - t) * CGAL::to_double(a.y()) + t * CGAL::to_double(b.y()),
                         (1 - t) * CGAL::to_double(a.z()) + t * CGAL::to_double(b.z()));
    }
  }
  using Shape_interpolator<Point_3>::positions;

private:
  std::vector<Point_3> source_;
  std::vector<Point_3> target_;
};

/*!
\brief returns the times of `count` evenly spaced frames, `k / (count - 1)` for k = 0 .. count-1.
\param count the number of frames
\return the times, from 0 to 1
\throws Cross_parameterization_error with code `invalid_frame_count` when `count < 2`
*/
inline std::vector<double> frame_times(std::size_t count)
{
  if(count < 2)
    throw Cross_parameterization_error(Cross_parameterization_error_code::invalid_frame_count,
                                       "requested " + std::to_string(count));
  std::vector<double> t(count);
  for(std::size_t k = 0; k < count; ++k)
    t[k] = static_cast<double>(k) / static_cast<double>(count - 1);
  t.back() = 1.0;
  return t;
}

/*!
\brief checks that triangles only name vertices below `vertex_count`.
\param triangles the connectivity
\param vertex_count the number of vertices
\throws Cross_parameterization_error with code `incompatible_positions` otherwise
*/
inline void check_triangles(const std::vector<Index_triangle>& triangles, std::size_t vertex_count)
{
  for(std::size_t f = 0; f < triangles.size(); ++f)
    for(std::size_t v : triangles[f])
      if(v >= vertex_count)
        throw Cross_parameterization_error(
            Cross_parameterization_error_code::incompatible_positions,
            "triangle " + std::to_string(f) + " names vertex " + std::to_string(v) + " of " +
                std::to_string(vertex_count));
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_SHAPE_INTERPOLATION_H
