// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_IMPLICIT_SHAPES_H
#define CGAL_POLYCUBE_CROSS_PARAM_IMPLICIT_SHAPES_H

/*!
\file Implicit_shapes.h
\brief The package's own test and default shapes, given as implicit functions, and their
meshing with CGAL Mesh_3.

Six shapes are defined: a sphere-like blob (genus 0), a torus (genus 1), a genus-2 surface, the
tanglecube (genus 5) and two four-legged animals of different proportions (genus 0, +y up,
facing +z). `make_implicit_shape_mesh()` meshes one of them deterministically.
*/

#include <CGAL/Polycube_cross_param/Error.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Random.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/property_map.h>
#include <CGAL/facets_in_complex_3_to_triangle_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/// The kernel in which the implicit shapes are defined and meshed.
using Implicit_kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// ------------------------------------------------------------------------------------------
// Implicit functions. Each is negative inside the solid, positive outside, zero on the surface.
// ------------------------------------------------------------------------------------------

/*!
\brief A sphere-like blob: the star-shaped surface <tt>|p| = 1 + b(p/|p|)</tt> with a small
smooth bump function <tt>b</tt>, so its genus is 0. It lies in the ball of radius 1.3.
*/
struct Blob_function
{
  /*!
  \brief evaluates the function.
  \param p the query point
  \return a negative value inside the blob, a positive one outside
  */
  double operator()(const Implicit_kernel::Point_3& p) const
  {
    const double x = p.x(), y = p.y(), z = p.z();
    const double r = std::sqrt(x * x + y * y + z * z);
    if(r < 1e-12)
      return -1.;
    const double u = x / r, v = y / r, w = z / r;
    // |bump| <= 0.15 + 0.1: the radius stays in [0.75, 1.25].
    const double bump = 0.15 * std::sin(3. * u + 0.5) * std::sin(2. * v + 1.) + 0.1 * std::cos(4. * w + 0.3 * u);
    return r - (1. + bump);
  }
};

/*!
\brief A ring torus around the y axis, the signed distance
<tt>sqrt((sqrt(x^2 + z^2) - R)^2 + y^2) - r</tt> (genus 1).
*/
struct Torus_function
{
  double major_radius = 1.;  ///< distance from the y axis to the centre of the tube
  double minor_radius = 0.4; ///< radius of the tube

  /*!
  \brief evaluates the function.
  \param p the query point
  \return the signed distance from `p` to the torus (negative inside)
  */
  double operator()(const Implicit_kernel::Point_3& p) const
  {
    const double q = std::sqrt(p.x() * p.x() + p.z() * p.z()) - major_radius;
    return std::sqrt(q * q + p.y() * p.y()) - minor_radius;
  }
};

/*!
\brief returns the polynomial smooth minimum of two values, which equals `std::min(a, b)` when
they differ by more than `k` (Quilez's quadratic smooth-min).
\param a first value
\param b second value
\param k blending width (> 0)
\return a value not larger than `std::min(a, b)`, smooth in `a` and `b`
*/
inline double smooth_min(double a, double b, double k)
{
  const double h = std::max(k - std::abs(a - b), 0.) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

/*!
\brief A genus-2 surface: the smooth union of two tori around the y axis whose centres are
`separation` apart on the x axis, so that their tubes merge in the middle.
*/
struct Genus2_function
{
  Torus_function torus; ///< the two tori, equal
  double separation = 1.7; ///< distance between the two torus centres (along x)
  double blend = 0.1;  ///< smooth-union width

  /*!
  \brief evaluates the function.
  \param p the query point
  \return a negative value inside the solid, a positive one outside
  */
  double operator()(const Implicit_kernel::Point_3& p) const
  {
    const double h = 0.5 * separation;
    const double a = torus(Implicit_kernel::Point_3(p.x() - h, p.y(), p.z()));
    const double b = torus(Implicit_kernel::Point_3(p.x() + h, p.y(), p.z()));
    return smooth_min(a, b, blend);
  }
};

/*!
\brief The tanglecube <tt>x^4 - 5x^2 + y^4 - 5y^2 + z^4 - 5z^2 + 11.8</tt> (genus 5), which lies in the ball
of radius 3.5.
*/
struct Tanglecube_function
{
  /*!
  \brief evaluates the polynomial.
  \param p the query point
  \return the polynomial's value at `p` (negative inside)
  */
  double operator()(const Implicit_kernel::Point_3& p) const
  {
    const double x2 = p.x() * p.x(), y2 = p.y() * p.y(), z2 = p.z() * p.z();
    return x2 * x2 - 5. * x2 + y2 * y2 - 5. * y2 + z2 * z2 - 5. * z2 + 11.8;
  }
};

/*!
\brief A round cone: the segment from `a` to `b` thickened by a radius varying linearly from
`radius_a` to `radius_b` (a capsule when both are equal).
*/
struct Capsule
{
  Implicit_kernel::Point_3 a; ///< first end of the axis
  Implicit_kernel::Point_3 b; ///< second end of the axis
  double radius_a;            ///< radius at `a`
  double radius_b;            ///< radius at `b`
};

/// \brief An axis-aligned ellipsoid.
struct Ellipsoid
{
  Implicit_kernel::Point_3 center; ///< centre
  Implicit_kernel::Vector_3 radii; ///< semi-axes along x, y and z (all > 0)
};

/*!
\brief The smooth union of capsules and ellipsoids, each given by an approximate signed
distance, blended with `smooth_min()`. Used for the animal shapes.
*/
class Smooth_union_function
{
public:
  /*!
  \brief constructs the union.
  \param capsules the round cones
  \param ellipsoids the ellipsoids
  \param blend the smooth-union width: parts closer than this are blended, farther ones stay apart
  */
  Smooth_union_function(std::vector<Capsule> capsules, std::vector<Ellipsoid> ellipsoids, double blend)
    : capsules_(std::move(capsules)), ellipsoids_(std::move(ellipsoids)), blend_(blend)
  {}

  /*!
  \brief evaluates the function.
  \param p the query point
  \return a negative value inside the union, a positive one outside
  */
  double operator()(const Implicit_kernel::Point_3& p) const
  {
    double d = 1e30;
    bool first = true;
    auto add = [&](double di) {
      d = first ? di : smooth_min(d, di, blend_);
      first = false;
    };
    for(const Ellipsoid& e : ellipsoids_)
      add(ellipsoid_distance(e, p));
    for(const Capsule& c : capsules_)
      add(capsule_distance(c, p));
    return d;
  }

  /// \return the round cones of the union.
  const std::vector<Capsule>& capsules() const { return capsules_; }
  /// \return the ellipsoids of the union.
  const std::vector<Ellipsoid>& ellipsoids() const { return ellipsoids_; }

private:
  static double capsule_distance(const Capsule& c, const Implicit_kernel::Point_3& p)
  {
    const Implicit_kernel::Vector_3 ab = c.b - c.a, ap = p - c.a;
    const double l2 = ab.squared_length();
    const double t = l2 > 0. ? std::clamp((ap * ab) / l2, 0., 1.) : 0.;
    const Implicit_kernel::Vector_3 q = ap - t * ab;
    return std::sqrt(q.squared_length()) - (c.radius_a + t * (c.radius_b - c.radius_a));
  }

  // Quilez's bound for the ellipsoid distance: k0 (k0 - 1) / k1.
  static double ellipsoid_distance(const Ellipsoid& e, const Implicit_kernel::Point_3& p)
  {
    const Implicit_kernel::Vector_3 q = p - e.center, r = e.radii;
    const double k0 = std::sqrt(square(q.x() / r.x()) + square(q.y() / r.y()) + square(q.z() / r.z()));
    const double k1 = std::sqrt(square(q.x() / (r.x() * r.x())) + square(q.y() / (r.y() * r.y())) +
                                square(q.z() / (r.z() * r.z())));
    if(k1 < 1e-12)
      return -(std::min)({r.x(), r.y(), r.z()});
    return k0 * (k0 - 1.) / k1;
  }

  std::vector<Capsule> capsules_;
  std::vector<Ellipsoid> ellipsoids_;
  double blend_;
};

// ------------------------------------------------------------------------------------------
// Shapes: a function with the data needed to mesh it.
// ------------------------------------------------------------------------------------------

/*!
\brief An implicit shape ready to be meshed: its function, a bounding sphere, the genus its
surface must have, and the mesh sizing used for it by default.
*/
struct Implicit_shape
{
  std::string name; ///< short name, also the file stem of the generated mesh (e.g. "torus")
  std::function<double(const Implicit_kernel::Point_3&)> function; ///< negative inside, positive outside
  Implicit_kernel::Point_3 center; ///< centre of a sphere enclosing the surface
  double radius = 0.; ///< radius of that sphere; the function must be positive on it
  int genus = 0;      ///< genus of the surface, checked after meshing
  double facet_size = 0.;     ///< default bound on the radius of the surface Delaunay balls
  double facet_distance = 0.; ///< default bound on the distance between facets and the surface
};

/// \return the sphere-like blob (genus 0), about 3.5k faces with the default options.
inline Implicit_shape blob_shape()
{
  return {"blob", Blob_function(), Implicit_kernel::Point_3(0, 0, 0), 1.5, 0, 0.07, 0.004};
}

/// \return the torus of radii 1 and 0.4 around the y axis (genus 1), about 4.7k faces.
inline Implicit_shape torus_shape()
{
  return {"torus", Torus_function(), Implicit_kernel::Point_3(0, 0, 0), 1.8, 1, 0.07, 0.004};
}

/// \return the genus-2 surface (two merged tori along x), about 8k faces.
inline Implicit_shape genus2_shape()
{
  return {"genus2", Genus2_function(), Implicit_kernel::Point_3(0, 0, 0), 2.6, 2, 0.07, 0.004};
}

/// \return the tanglecube (genus 5), in the ball of radius 4, about 11k faces.
inline Implicit_shape tanglecube_shape()
{
  return {"tanglecube", Tanglecube_function(), Implicit_kernel::Point_3(0, 0, 0), 4., 5, 0.14, 0.008};
}

namespace internal {

// A four-legged animal: a body ellipsoid, four vertical legs down to y = 0, a neck rising to the
// front (+z) and a head pointing forward.
struct Animal_proportions
{
  double body_height, body_rx, body_ry, body_rz;
  double leg_x, leg_z, leg_top_radius, leg_foot_radius;
  Implicit_kernel::Point_3 neck_base, neck_top;
  double neck_base_radius, neck_top_radius;
  Implicit_kernel::Point_3 head_back, head_front;
  double head_back_radius, head_front_radius;
};

inline Smooth_union_function make_animal(const Animal_proportions& a)
{
  using P = Implicit_kernel::Point_3;
  std::vector<Capsule> caps;
  for(double sx : {-1., 1.})
    for(double sz : {-1., 1.})
      caps.push_back({P(sx * a.leg_x, a.body_height, sz * a.leg_z),
                      P(sx * a.leg_x, a.leg_foot_radius, sz * a.leg_z), a.leg_top_radius,
                      a.leg_foot_radius});
  caps.push_back({a.neck_base, a.neck_top, a.neck_base_radius, a.neck_top_radius});
  caps.push_back({a.head_back, a.head_front, a.head_back_radius, a.head_front_radius});
  std::vector<Ellipsoid> ell{{P(0, a.body_height, 0), Implicit_kernel::Vector_3(a.body_rx, a.body_ry, a.body_rz)}};
  return Smooth_union_function(std::move(caps), std::move(ell), 0.1);
}

} // namespace internal

/*!
\return the first animal (genus 0): long legs and a long raised neck, horse- or camel-like;
+y up, feet on y = 0, facing +z.
*/
inline Implicit_shape animal_a_shape()
{
  using P = Implicit_kernel::Point_3;
  internal::Animal_proportions a{1.55, 0.36, 0.36, 0.95,
                                 0.22, 0.66, 0.13, 0.09,
                                 P(0, 1.7, 0.72), P(0, 2.5, 1.15), 0.18, 0.12,
                                 P(0, 2.58, 1.12), P(0, 2.42, 1.6), 0.15, 0.09};
  return {"animal_a", internal::make_animal(a), P(0, 1.3, 0.25), 2.1, 0, 0.045, 0.0025};
}

/*!
\return the second animal (genus 0): short legs, a long thick body and a short neck, cow- or
dog-like; +y up, feet on y = 0, facing +z.
*/
inline Implicit_shape animal_b_shape()
{
  using P = Implicit_kernel::Point_3;
  internal::Animal_proportions a{0.95, 0.42, 0.4, 1.15,
                                 0.26, 0.78, 0.16, 0.13,
                                 P(0, 1.05, 0.95), P(0, 1.38, 1.35), 0.24, 0.19,
                                 P(0, 1.45, 1.38), P(0, 1.3, 1.85), 0.21, 0.15};
  return {"animal_b", internal::make_animal(a), P(0, 0.8, 0.3), 2.0, 0, 0.045, 0.0025};
}

/// \return the six shapes, in the order blob, torus, genus2, tanglecube, animal_a, animal_b.
inline std::vector<Implicit_shape> implicit_shapes()
{
  return {blob_shape(), torus_shape(), genus2_shape(), tanglecube_shape(), animal_a_shape(),
          animal_b_shape()};
}

// ------------------------------------------------------------------------------------------
// Errors and options
// ------------------------------------------------------------------------------------------

/// \brief The reasons why an implicit shape cannot be meshed.
enum class Implicit_mesh_error_code : int {
  unknown_shape = 1,   ///< no shape has the requested name (bad input)
  invalid_options,     ///< an option or a shape parameter is out of range (bad input)
  surface_outside_bounding_sphere, ///< the function is not positive on the bounding sphere (bad input)
  not_a_closed_manifold, ///< Mesh_3 returned an empty, open or non-manifold surface (method failed)
  wrong_topology       ///< the surface is not one component of the intended genus (method failed)
};

/*!
\brief returns the fixed message of an error code.
\param code the error code
\return a one-line description of the failure
*/
inline const char* implicit_mesh_error_message(Implicit_mesh_error_code code)
{
  switch(code) {
  case Implicit_mesh_error_code::unknown_shape: return "unknown implicit shape name";
  case Implicit_mesh_error_code::invalid_options: return "invalid meshing option or shape parameter";
  case Implicit_mesh_error_code::surface_outside_bounding_sphere:
    return "the implicit function is not positive on the bounding sphere";
  case Implicit_mesh_error_code::not_a_closed_manifold:
    return "the meshed surface is empty, open or not manifold";
  case Implicit_mesh_error_code::wrong_topology:
    return "the meshed surface is not one component of the intended genus";
  }
  return "unknown implicit meshing error";
}

/*!
\brief The exception thrown by `make_implicit_shape_mesh()` and `implicit_shape()`.
*/
class Implicit_mesh_error : public Error
{
public:
  /*!
  \brief constructs the error; its message is the code's message followed by `detail`.
  \param code what went wrong
  \param detail which shape and which values
  */
  Implicit_mesh_error(Implicit_mesh_error_code code, const std::string& detail)
    : Error(code <= Implicit_mesh_error_code::surface_outside_bounding_sphere ? Failure_kind::bad_input
                                                                          : Failure_kind::method_failed,
            std::string(implicit_mesh_error_message(code)) + ": " + detail),
      code_(code)
  {}

  /// \return the error code.
  Implicit_mesh_error_code code() const noexcept { return code_; }

private:
  Implicit_mesh_error_code code_;
};

/*!
\brief returns the shape of a given name.
\param name one of "blob", "torus", "genus2", "tanglecube", "animal_a", "animal_b"
\return the shape
\throws Implicit_mesh_error with code `unknown_shape` for any other name
*/
inline Implicit_shape implicit_shape(const std::string& name)
{
  for(Implicit_shape& s : implicit_shapes())
    if(s.name == name)
      return s;
  throw Implicit_mesh_error(Implicit_mesh_error_code::unknown_shape, "'" + name + "'");
}

/*!
\brief Options of `make_implicit_shape_mesh()`; the defaults give the meshes the package uses.
*/
struct Implicit_mesh_options
{
  double facet_angle = 30.;   ///< lower bound on the facet angles, in degrees, in (0, 30]
  double facet_size = 0.;     ///< bound on the surface Delaunay ball radii; 0: the shape's own
  double facet_distance = 0.; ///< bound on the facet-to-surface distance; 0: the shape's own
  double relative_error_bound = 1e-6; ///< precision of the surface intersections, relative to the bounding radius
  unsigned int seed = 0;      ///< seed of the random generators (the result depends only on it)
  bool check_topology = true; ///< check one component and the intended genus
};

/*!
\brief meshes the surface of an implicit shape with CGAL Mesh_3 (surface criteria only, manifold
output) into a closed, outward-oriented triangle mesh.

The result depends only on the shape and the options: the random generators used by Mesh_3 are
seeded with `options.seed`, so two calls give identical meshes (the same vertices in the same
order, the same faces).

\note It reseeds `CGAL::get_default_random()` with `options.seed` (Mesh_3 draws from it).

\tparam TriangleMesh a model of `MutableFaceGraph` and `FaceListGraph` whose internal point type
is constructible from `Implicit_kernel::Point_3` (e.g. `CGAL::Surface_mesh<Implicit_kernel::Point_3>`)
\param shape the shape
\param tm the output mesh; it is cleared first
\param options the meshing options
\throws Implicit_mesh_error with code `invalid_options` or `surface_outside_bounding_sphere` for
bad input, `not_a_closed_manifold` or `wrong_topology` if Mesh_3 fails
*/
template <class TriangleMesh>
void make_implicit_shape_mesh(const Implicit_shape& shape, TriangleMesh& tm,
                              const Implicit_mesh_options& options = Implicit_mesh_options())
{
  using K = Implicit_kernel;
  using Mesh_domain = CGAL::Labeled_mesh_domain_3<K>;
  using Tr = typename CGAL::Mesh_triangulation_3<Mesh_domain, CGAL::Default, CGAL::Sequential_tag>::type;
  using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr>;
  using Mesh_criteria = CGAL::Mesh_criteria_3<Tr>;
  namespace params = CGAL::parameters;
  namespace PMP = CGAL::Polygon_mesh_processing;

  const std::string who = "shape '" + shape.name + "'";
  const double size = options.facet_size > 0. ? options.facet_size : shape.facet_size;
  const double distance = options.facet_distance > 0. ? options.facet_distance : shape.facet_distance;
  if(!shape.function || !(shape.radius > 0.) || !(size > 0.) || !(distance > 0.) ||
     !(options.facet_angle > 0. && options.facet_angle <= 30.) ||
     !(options.relative_error_bound > 0. && options.relative_error_bound < 1.) ||
     options.facet_size < 0. || options.facet_distance < 0.)
    throw Implicit_mesh_error(Implicit_mesh_error_code::invalid_options,
                              who + " (facet_angle " + std::to_string(options.facet_angle) +
                                ", facet_size " + std::to_string(size) + ", facet_distance " +
                                std::to_string(distance) + ", radius " + std::to_string(shape.radius) + ")");

  // The surface must lie strictly inside the bounding sphere: check on a Fibonacci sphere.
  {
    const int n = 2000;
    const double golden = CGAL_PI * (3. - std::sqrt(5.));
    for(int i = 0; i < n; ++i) {
      const double y = 1. - 2. * (i + 0.5) / n, rr = std::sqrt(1. - y * y), t = golden * i;
      const K::Point_3 q = shape.center + shape.radius * K::Vector_3(rr * std::cos(t), y, rr * std::sin(t));
      if(!(shape.function(q) > 0.))
        throw Implicit_mesh_error(Implicit_mesh_error_code::surface_outside_bounding_sphere,
                                  who + " at (" + std::to_string(q.x()) + ", " + std::to_string(q.y()) +
                                    ", " + std::to_string(q.z()) + ")");
    }
  }

  // Mesh_3 draws its initial points from the domain's generator and, in places, from CGAL's
  // default one: seed both.
  CGAL::get_default_random() = CGAL::Random(options.seed);
  CGAL::Random rng(options.seed);
  // CGAL 5.5 takes Boost.Parameter keywords here (CGAL 6 takes named function parameters).
  Mesh_domain domain = Mesh_domain::create_implicit_mesh_domain(
    shape.function, K::Sphere_3(shape.center, shape.radius * shape.radius),
    params::relative_error_bound = options.relative_error_bound, params::p_rng = &rng);
  // Surface criteria only: the tetrahedra are not refined (we keep the boundary).
  Mesh_criteria criteria(params::facet_angle = options.facet_angle, params::facet_size = size,
                         params::facet_distance = distance);
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb(), params::no_exude(),
                                            params::manifold());

  CGAL::clear(tm);
  CGAL::facets_in_complex_3_to_triangle_mesh(c3t3, tm);

  // Closed and manifold: orient_polygon_soup (inside the conversion) duplicates non-manifold
  // vertices, so two vertices at the same point reveal one.
  bool manifold = !CGAL::is_empty(tm) && CGAL::is_valid_polygon_mesh(tm) && CGAL::is_closed(tm) &&
                  CGAL::is_triangle_mesh(tm);
  if(manifold) {
    std::map<K::Point_3, int> seen;
    for(auto v : vertices(tm))
      if(!seen.emplace(get(CGAL::vertex_point, tm, v), 0).second)
        manifold = false;
  }
  if(!manifold)
    throw Implicit_mesh_error(Implicit_mesh_error_code::not_a_closed_manifold,
                              who + " (" + std::to_string(num_faces(tm)) + " faces)");

  if(PMP::volume(tm) < 0.)
    PMP::reverse_face_orientations(tm);

  if(options.check_topology) {
    const long long chi = static_cast<long long>(num_vertices(tm)) - static_cast<long long>(num_edges(tm)) +
                          static_cast<long long>(num_faces(tm));
    using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
    std::map<face_descriptor, std::size_t> component_of;
    const std::size_t components = PMP::connected_components(tm, boost::make_assoc_property_map(component_of));
    if(components != 1)
      throw Implicit_mesh_error(Implicit_mesh_error_code::wrong_topology,
                                who + ": " + std::to_string(components) + " connected components");
    if(chi != 2 - 2 * shape.genus)
      throw Implicit_mesh_error(Implicit_mesh_error_code::wrong_topology,
                                who + ": Euler characteristic " + std::to_string(chi) + ", expected " +
                                  std::to_string(2 - 2 * shape.genus));
  }
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_IMPLICIT_SHAPES_H
