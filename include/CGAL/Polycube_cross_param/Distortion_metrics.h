// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Distortion of a piecewise-linear map between two triangle meshes with one connectivity
// (ALGORITHM.md section 8; Degener et al. 2003; Sander et al. 2001; Fan et al. 2005 Table 1).
#ifndef CGAL_POLYCUBE_CROSS_PARAM_DISTORTION_METRICS_H
#define CGAL_POLYCUBE_CROSS_PARAM_DISTORTION_METRICS_H

#include <CGAL/Polycube_cross_param/Error.h>
#include <CGAL/Polycube_cross_param/internal/Distortion_metrics/exact_signs.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Dimension.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief The error codes of the distortion metrics.
*/
enum class Distortion_error_code : int {
  connectivity_mismatch = 1, ///< the two meshes do not have the same number of vertices and faces, or a face has other vertices
  not_a_triangle = 2         ///< a face of the source mesh is not a triangle
};

/*!
\brief returns the message of a distortion error code.
\param code the error code
\return a one-line description of `code`
*/
inline std::string distortion_error_message(Distortion_error_code code)
{
  switch(code) {
  case Distortion_error_code::connectivity_mismatch:
    return "the source and target meshes do not have the same connectivity";
  case Distortion_error_code::not_a_triangle:
    return "the source mesh has a face that is not a triangle";
  }
  return "unknown distortion error";
}

/*!
\brief Exception thrown by the distortion metrics on invalid input (always `Failure_kind::bad_input`).
*/
class Distortion_error : public Error
{
public:
  /*!
  \brief constructs the exception.
  \param code what is wrong
  \param detail where it is wrong (counts, an example element)
  */
  Distortion_error(Distortion_error_code code, const std::string& detail)
      : Error(Failure_kind::bad_input, distortion_error_message(code) + ": " + detail), code_(code)
  {}

  /// \return the error code.
  Distortion_error_code code() const noexcept { return code_; }

private:
  Distortion_error_code code_;
};

/*!
\brief Options of the distortion metrics, with their defaults.
*/
struct Distortion_options
{
  /// Scale the target so that both surfaces have the same total area before measuring
  /// (ALGORITHM.md section 8). With it, uniform scalings are not distortion.
  bool equal_area_normalization = true;
  /// Keep the values of every face in `Distortion_result::per_face`.
  bool keep_per_face = false;
};

/*!
\brief The singular values and orientation of one triangle map, and its per-face energies.

The energies are computed after the equal-area scaling when it is on. For a degenerate face
(`degenerate` is true) `sigma1`, `sigma2` and the energies are not meaningful (they are 0, or
infinity for the energies) and the face is left out of the area-weighted means.
*/
struct Face_distortion
{
  double source_area = 0;         ///< area of the source triangle
  double target_area = 0;         ///< (unsigned) area of the image triangle, before the equal-area scaling
  double sigma1 = 0;              ///< larger singular value of the Jacobian
  double sigma2 = 0;              ///< smaller singular value of the Jacobian (non-negative)
  double e_area = 0;              ///< \f$\frac12(\sigma_1\sigma_2 + 1/(\sigma_1\sigma_2))\f$
  double e_angle = 0;             ///< \f$\frac12(\sigma_1/\sigma_2 + \sigma_2/\sigma_1)\f$
  double l2_stretch_squared = 0;  ///< \f$(\sigma_1^{-2} + \sigma_2^{-2})/2\f$ (Sander's L2, squared)
  double symmetric_dirichlet = 0; ///< \f$(\sigma_1^2 + \sigma_2^2 + \sigma_1^{-2} + \sigma_2^{-2})/4\f$
  bool flipped = false;           ///< the image triangle has the opposite orientation (see `Distortion_result::flipped`)
  bool degenerate = false;        ///< the source or the image triangle has exactly zero area (collinear corners)
};

/*!
\brief The area-weighted distortion of a map (ALGORITHM.md section 8; 1 is ideal for every mean).

Conventions: \f$J\f$ is the 2x2 Jacobian of the affine map from each source triangle to its image,
written in orthonormal frames of the two triangles; \f$\sigma_1 \ge \sigma_2 \ge 0\f$ are its
singular values; the weights \f$A\f$ are the source areas; degenerate faces are counted and left
out of the means; flipped faces are counted and their (unsigned) singular values enter the means.
*/
struct Distortion_result
{
  /// \f$\sum A\,\frac12(\sigma_1\sigma_2 + 1/(\sigma_1\sigma_2)) / \sum A\f$ (Tarini 2004, Fan 2005 Table 1).
  double e_area = 0;
  /// \f$\sum A\,\frac12(\sigma_1/\sigma_2 + \sigma_2/\sigma_1) / \sum A\f$.
  double e_angle = 0;
  /// Sander's L2 stretch of the inverse map (parameter to surface):
  /// \f$\sqrt{\sum A (\sigma_1^{-2} + \sigma_2^{-2})/2 / \sum A}\f$; at least 1 with the equal-area scaling.
  double l2_stretch = 0;
  /// `1 / l2_stretch`: the "L2" values below 1 that Fan et al. print (optimal 1).
  double l2_efficiency = 0;
  /// Sander's L-infinity stretch of the inverse map: \f$\max 1/\sigma_2\f$ over the faces.
  double linf_stretch = 0;
  /// \f$\sum A\,(\sigma_1^2 + \sigma_2^2 + \sigma_1^{-2} + \sigma_2^{-2})/4 / \sum A\f$.
  double symmetric_dirichlet = 0;
  /// Number of faces whose image has the opposite orientation: a negative exact signed area for a
  /// planar image (source counterclockwise), or for an image in space a negative exact sign of
  /// \f$((q_1-q_0)\times(q_2-q_0))\cdot n\f$ against the reference normal \f$n\f$ of the face.
  std::size_t flipped = 0;
  /// Number of faces whose source or image triangle has exactly zero area (exact collinearity test).
  std::size_t degenerate = 0;
  /// Number of faces measured.
  std::size_t faces = 0;
  /// Total source area.
  double source_area = 0;
  /// Total (unsigned) image area, before the equal-area scaling.
  double target_area = 0;
  /// The factor the image was scaled by (\f$\sqrt{\text{source area}/\text{target area}}\f$, or 1).
  double scale = 1;
  /// Per-face values in the order of `faces(tm)` (or of `Distortion_accumulator::add()` calls),
  /// filled when `Distortion_options::keep_per_face` is true.
  std::vector<Face_distortion> per_face;
};

/*!
\brief computes the singular values of the 2x2 Jacobian of the affine map between two triangles.

The source triangle \f$(p_0,p_1,p_2)\f$ lies in space; the image \f$(q_0,q_1,q_2)\f$ is planar (a
`Point_2`, signed) or in space (a `Point_3`, in its own orthonormal frame). Orientation and
degeneracy are not decided here (see `Distortion_accumulator`).
\tparam Point_3 a 3D point type of a CGAL kernel
\tparam Image_point a 2D or 3D point type of a CGAL kernel
\param p0 first corner of the source triangle
\param p1 second corner of the source triangle
\param p2 third corner of the source triangle
\param q0 image of `p0`
\param q1 image of `p1`
\param q2 image of `p2`
\return \f$\{\sigma_1, \sigma_2, A, A'\}\f$: the singular values (\f$\sigma_1 \ge \sigma_2 \ge 0\f$),
the source area and the unsigned image area; all zero when the source triangle has no area in
floating point.
*/
template <class Point_3, class Image_point>
std::array<double, 4> triangle_map_singular_values(const Point_3& p0, const Point_3& p1, const Point_3& p2,
                                                   const Image_point& q0, const Image_point& q1,
                                                   const Image_point& q2)
{
  const auto src = internal::distortion::frame_coordinates(p0, p1, p2);
  const auto img = internal::distortion::frame_coordinates(q0, q1, q2);
  return internal::distortion::singular_values(src, img);
}

/*!
\brief computes Degener's energy of one triangle map, an optimization objective (not halved).

With \f$e_{angle} = \sigma_1/\sigma_2 + \sigma_2/\sigma_1\f$ and
\f$e_{area} = \sigma_1\sigma_2 + 1/(\sigma_1\sigma_2)\f$ (each at least 2), the energy is
\f$e_{angle}\,e_{area}^{\theta}\f$ (Degener, Meseth, Klein 2003; ALGORITHM.md section 4).
\param sigma1 larger singular value of the Jacobian
\param sigma2 smaller singular value of the Jacobian
\param theta weight of the area term (\f$\theta = 0\f$: conformal energy only; Degener et al.
suggest values around 1)
\return the energy, at least \f$2^{1+\theta}\f$; infinity when `sigma2` is not positive
*/
inline double degener_energy(double sigma1, double sigma2, double theta)
{
  if(!(sigma2 > 0) || !(sigma1 > 0))
    return std::numeric_limits<double>::infinity();
  const double e_angle = sigma1 / sigma2 + sigma2 / sigma1;
  const double det = sigma1 * sigma2;
  const double e_area = det + 1.0 / det;
  return e_angle * std::pow(e_area, theta);
}

/*!
\brief Accumulates the distortion of a map triangle by triangle, then computes the means.

This is the building block of the mesh functions, for callers that have each image triangle in
its own coordinates (e.g. a triangle of a polycube map in one unfolding). The equal-area scaling
needs the totals, so the means are computed by `result()`.
*/
class Distortion_accumulator
{
public:
  /*!
  \brief constructs an empty accumulator.
  \param options normalization and per-face output
  */
  explicit Distortion_accumulator(const Distortion_options& options = Distortion_options()) : options_(options) {}

  /*!
  \brief adds a triangle with a planar image; the image is flipped when its exact signed area is
  negative (the source triangle is taken as counterclockwise).
  \tparam Point_3 a 3D point type of a CGAL kernel with `double` coordinates
  \tparam Point_2 a 2D point type of a CGAL kernel with `double` coordinates
  \param p0 first corner of the source triangle
  \param p1 second corner of the source triangle
  \param p2 third corner of the source triangle
  \param q0 image of `p0`
  \param q1 image of `p1`
  \param q2 image of `p2`
  */
  template <class Point_3, class Point_2>
  void add_planar(const Point_3& p0, const Point_3& p1, const Point_3& p2, const Point_2& q0,
                  const Point_2& q1, const Point_2& q2)
  {
    const int sign = internal::distortion::orientation_2(q0, q1, q2);
    push(p0, p1, p2, q0, q1, q2, sign == 0, sign < 0);
  }

  /*!
  \brief adds a triangle with an image in space; the image is flipped when the exact sign of
  \f$((q_1-q_0)\times(q_2-q_0))\cdot n\f$ is negative.
  \tparam Point_3 a 3D point type of a CGAL kernel with `double` coordinates
  \tparam Vector_3 a 3D vector type with `double` coordinates `x()`, `y()`, `z()`
  \param p0 first corner of the source triangle
  \param p1 second corner of the source triangle
  \param p2 third corner of the source triangle
  \param q0 image of `p0`
  \param q1 image of `p1`
  \param q2 image of `p2`
  \param reference_normal the direction the image is expected to face (e.g. the outward normal of
  the polycube face it lies on, or the source triangle's normal for a deformation)
  */
  template <class Point_3, class Vector_3>
  void add(const Point_3& p0, const Point_3& p1, const Point_3& p2, const Point_3& q0, const Point_3& q1,
           const Point_3& q2, const Vector_3& reference_normal)
  {
    const bool degenerate = internal::distortion::collinear_3(q0, q1, q2);
    const bool flipped = !degenerate && internal::distortion::sign_against_normal(q0, q1, q2, reference_normal) < 0;
    push(p0, p1, p2, q0, q1, q2, degenerate, flipped);
  }

  /*!
  \brief adds a triangle with an image in space, taking the source triangle's normal as the
  reference: flipped when the exact sign of \f$n_{source}\cdot n_{image}\f$ is negative (meaningful
  when the target is a deformation of the source in the same frame).
  \tparam Point_3 a 3D point type of a CGAL kernel with `double` coordinates
  \param p0 first corner of the source triangle
  \param p1 second corner of the source triangle
  \param p2 third corner of the source triangle
  \param q0 image of `p0`
  \param q1 image of `p1`
  \param q2 image of `p2`
  */
  template <class Point_3>
  void add(const Point_3& p0, const Point_3& p1, const Point_3& p2, const Point_3& q0, const Point_3& q1,
           const Point_3& q2)
  {
    const bool degenerate = internal::distortion::collinear_3(q0, q1, q2);
    const bool flipped = !degenerate && internal::distortion::sign_of_normals_dot(p0, p1, p2, q0, q1, q2) < 0;
    push(p0, p1, p2, q0, q1, q2, degenerate, flipped);
  }

  /*!
  \brief computes the means over the triangles added so far.
  \return the metrics, with `per_face` filled when asked for
  */
  Distortion_result result() const
  {
    Distortion_result r;
    r.faces = faces_.size();
    for(const Face_distortion& f : faces_) {
      if(f.degenerate)
        ++r.degenerate;
      if(f.flipped)
        ++r.flipped;
      if(!f.degenerate) {
        r.source_area += f.source_area;
        r.target_area += f.target_area;
      }
    }
    r.scale = 1.0;
    if(options_.equal_area_normalization && r.target_area > 0 && r.source_area > 0)
      r.scale = std::sqrt(r.source_area / r.target_area);

    double sum_a = 0, s_area = 0, s_angle = 0, s_l2 = 0, s_sd = 0, linf = 0;
    if(options_.keep_per_face)
      r.per_face.reserve(faces_.size());
    for(Face_distortion f : faces_) {
      if(!f.degenerate) {
        f.sigma1 *= r.scale;
        f.sigma2 *= r.scale;
        internal::distortion::fill_energies(f);
        const double a = f.source_area;
        sum_a += a;
        s_area += a * f.e_area;
        s_angle += a * f.e_angle;
        s_l2 += a * f.l2_stretch_squared;
        s_sd += a * f.symmetric_dirichlet;
        linf = (std::max)(linf, 1.0 / f.sigma2);
      } else {
        const double inf = std::numeric_limits<double>::infinity();
        f.e_area = f.e_angle = f.l2_stretch_squared = f.symmetric_dirichlet = inf;
      }
      if(options_.keep_per_face)
        r.per_face.push_back(f);
    }
    if(sum_a > 0) {
      r.e_area = s_area / sum_a;
      r.e_angle = s_angle / sum_a;
      r.l2_stretch = std::sqrt(s_l2 / sum_a);
      r.l2_efficiency = 1.0 / r.l2_stretch;
      r.symmetric_dirichlet = s_sd / sum_a;
      r.linf_stretch = linf;
    }
    return r;
  }

private:
  template <class Point_3, class Image_point>
  void push(const Point_3& p0, const Point_3& p1, const Point_3& p2, const Image_point& q0,
            const Image_point& q1, const Image_point& q2, bool image_degenerate, bool flipped)
  {
    Face_distortion f;
    f.degenerate = image_degenerate || internal::distortion::collinear_3(p0, p1, p2);
    f.flipped = flipped && !f.degenerate;
    const std::array<double, 4> s = triangle_map_singular_values(p0, p1, p2, q0, q1, q2);
    f.source_area = s[2];
    f.target_area = s[3];
    // A triangle exactly non-degenerate but with an underflowing floating-point area is unusable.
    if(!f.degenerate && !(s[1] > 0))
      f.degenerate = true;
    if(!f.degenerate) {
      f.sigma1 = s[0];
      f.sigma2 = s[1];
    }
    faces_.push_back(f);
  }

  Distortion_options options_;
  std::vector<Face_distortion> faces_;
};

/*!
\brief computes the distortion of the piecewise-linear map that sends each vertex of a triangle
mesh to a target point, face by face.

Flips are decided against the source triangle's normal for 3D targets (a deformation in the same
frame), and by the exact signed area for 2D targets (a planar parameterization).
\tparam TriangleMesh a model of `FaceListGraph`
\tparam TargetPointMap a readable property map from vertex descriptors to `Point_3` or `Point_2`
(of a kernel with `double` coordinates)
\tparam NamedParameters a sequence of named parameters
\param tm the source mesh
\param target_points the image of every vertex
\param options normalization and per-face output
\param np an optional sequence of named parameters among: `vertex_point_map` (the source points;
default `get(CGAL::vertex_point, tm)`)
\return the metrics
\pre every face of `tm` is a triangle (else `Distortion_error` is thrown)
*/
template <class TriangleMesh, class TargetPointMap, class NamedParameters = parameters::Default_named_parameters>
Distortion_result distortion_of_map(const TriangleMesh& tm, const TargetPointMap& target_points,
                                    const Distortion_options& options = Distortion_options(),
                                    const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, tm));
  using Target_point = typename boost::property_traits<TargetPointMap>::value_type;
  constexpr int dim = Ambient_dimension<Target_point>::value;

  Distortion_accumulator acc(options);
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    if(next(next(next(h, tm), tm), tm) != h)
      throw Distortion_error(Distortion_error_code::not_a_triangle, "face of degree other than 3");
    const auto v0 = source(h, tm), v1 = target(h, tm), v2 = target(next(h, tm), tm);
    if constexpr(dim == 2)
      acc.add_planar(get(vpm, v0), get(vpm, v1), get(vpm, v2), get(target_points, v0), get(target_points, v1),
                     get(target_points, v2));
    else
      acc.add(get(vpm, v0), get(vpm, v1), get(vpm, v2), get(target_points, v0), get(target_points, v1),
              get(target_points, v2));
  }
  return acc.result();
}

/*!
\brief computes the distortion of the map that sends each vertex of a triangle mesh to a target
point, deciding flips against a reference normal per face.
\tparam TriangleMesh a model of `FaceListGraph`
\tparam TargetPointMap a readable property map from vertex descriptors to `Point_3`
\tparam FaceNormalMap a readable property map from face descriptors to `Vector_3`
\tparam NamedParameters a sequence of named parameters
\param tm the source mesh
\param target_points the image of every vertex
\param reference_normals the direction each image triangle is expected to face (e.g. the outward
normal of the polycube face it lies on)
\param options normalization and per-face output
\param np an optional sequence of named parameters among: `vertex_point_map` (the source points;
default `get(CGAL::vertex_point, tm)`)
\return the metrics
\pre every face of `tm` is a triangle (else `Distortion_error` is thrown)
*/
template <class TriangleMesh, class TargetPointMap, class FaceNormalMap,
          class NamedParameters = parameters::Default_named_parameters>
Distortion_result distortion_of_map_with_normals(const TriangleMesh& tm, const TargetPointMap& target_points,
                                                 const FaceNormalMap& reference_normals,
                                                 const Distortion_options& options = Distortion_options(),
                                                 const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, tm));
  Distortion_accumulator acc(options);
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    if(next(next(next(h, tm), tm), tm) != h)
      throw Distortion_error(Distortion_error_code::not_a_triangle, "face of degree other than 3");
    const auto v0 = source(h, tm), v1 = target(h, tm), v2 = target(next(h, tm), tm);
    acc.add(get(vpm, v0), get(vpm, v1), get(vpm, v2), get(target_points, v0), get(target_points, v1),
            get(target_points, v2), get(reference_normals, f));
  }
  return acc.result();
}

/*!
\brief computes the distortion of the map between two triangle meshes with the same
connectivity (the i-th vertex of `source_mesh` goes to the i-th vertex of `target_mesh`).

The connectivity is checked: same numbers of vertices and faces, and the i-th faces have the same
vertex indices in the same cyclic order. Flips are decided against the source triangle's normal.
\tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
\param source_mesh the source mesh
\param target_mesh the target mesh (same combinatorics)
\param options normalization and per-face output
\return the metrics
\throws Distortion_error when the connectivity differs or a face is not a triangle
*/
template <class TriangleMesh>
Distortion_result distortion_between_meshes(const TriangleMesh& source_mesh, const TriangleMesh& target_mesh,
                                            const Distortion_options& options = Distortion_options())
{
  if(num_vertices(source_mesh) != num_vertices(target_mesh) || num_faces(source_mesh) != num_faces(target_mesh))
    throw Distortion_error(Distortion_error_code::connectivity_mismatch,
                           std::to_string(num_vertices(source_mesh)) + " vs " + std::to_string(num_vertices(target_mesh)) +
                               " vertices, " + std::to_string(num_faces(source_mesh)) + " vs " +
                               std::to_string(num_faces(target_mesh)) + " faces");
  const auto svim = get_initialized_vertex_index_map(source_mesh);
  const auto tvim = get_initialized_vertex_index_map(target_mesh);
  const auto spm = get(vertex_point, source_mesh);
  const auto tpm = get(vertex_point, target_mesh);
  Distortion_accumulator acc(options);
  auto tf = faces(target_mesh).begin();
  std::size_t index = 0;
  for(auto f : faces(source_mesh)) {
    const auto hs = halfedge(f, source_mesh);
    const auto ht = halfedge(*tf, target_mesh);
    if(next(next(next(hs, source_mesh), source_mesh), source_mesh) != hs)
      throw Distortion_error(Distortion_error_code::not_a_triangle, "face #" + std::to_string(index));
    // Same vertex indices up to a rotation of the face's halfedge cycle.
    std::array<std::size_t, 3> is{}, it{};
    std::array<typename boost::graph_traits<TriangleMesh>::vertex_descriptor, 3> vs, vt;
    auto h = hs;
    for(int k = 0; k < 3; ++k, h = next(h, source_mesh)) {
      vs[k] = target(h, source_mesh);
      is[k] = get(svim, vs[k]);
    }
    h = ht;
    int shift = -1;
    for(int k = 0; k < 3; ++k, h = next(h, target_mesh)) {
      vt[k] = target(h, target_mesh);
      it[k] = get(tvim, vt[k]);
    }
    for(int s = 0; s < 3; ++s)
      if(it[s] == is[0] && it[(s + 1) % 3] == is[1] && it[(s + 2) % 3] == is[2])
        shift = s;
    if(shift < 0)
      throw Distortion_error(Distortion_error_code::connectivity_mismatch,
                             "face #" + std::to_string(index) + " has other vertices in the target mesh");
    acc.add(get(spm, vs[0]), get(spm, vs[1]), get(spm, vs[2]), get(tpm, vt[shift]), get(tpm, vt[(shift + 1) % 3]),
            get(tpm, vt[(shift + 2) % 3]));
    ++tf;
    ++index;
  }
  return acc.result();
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_DISTORTION_METRICS_H
