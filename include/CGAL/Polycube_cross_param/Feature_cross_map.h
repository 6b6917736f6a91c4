// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_FEATURE_CROSS_MAP_H
#define CGAL_POLYCUBE_CROSS_PARAM_FEATURE_CROSS_MAP_H

/*!
\file Feature_cross_map.h
\brief The feature-constrained cross map (ALGORITHM.md section 4, issue 7): the cross map of
`Cross_map.h` corrected on the source polycube by a pair of compatible patch layouts
(`Patch_layout`) so that every source feature lands exactly on its target feature.
*/

#include <CGAL/Polycube_cross_param/Cross_map.h>
#include <CGAL/Polycube_cross_param/Distortion_metrics.h>
#include <CGAL/Polycube_cross_param/Error.h>
#include <CGAL/Polycube_cross_param/Feature_pairs.h>
#include <CGAL/Polycube_cross_param/Patch_layout.h>
#include <CGAL/Polycube_cross_param/Polycube_map.h>
#include <CGAL/Polycube_cross_param/Polycube_surface.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief The reasons why the feature-constrained cross map cannot be built (the patch layouts have
their own `Patch_layout_error`).

Every code has its own message (`message(Feature_cross_map_error_code)`).
*/
enum class Feature_cross_map_error_code : int {
  no_cross_map = 1,     ///< the cross map result has no source or target polycube map
  no_voxel_form,        ///< the source polycube map has no voxel form (no `Polycube_map::polycube()`)
  feature_not_reached,  ///< a target feature is not the image under \f$\Phi\f$ of a source polycube point
  bad_feature_location  ///< a feature names a face outside its mesh
};

/*!
\brief returns the message of a feature cross map error code.
\param code the error code
\return a short, human-readable sentence describing the code
*/
inline const char* message(Feature_cross_map_error_code code)
{
  using C = Feature_cross_map_error_code;
  switch(code) {
  case C::no_cross_map:
    return "the cross map has no source or target polycube map";
  case C::no_voxel_form:
    return "the source polycube map has no voxel form";
  case C::feature_not_reached:
    return "a target feature is not reached by the map between the polycubes";
  case C::bad_feature_location:
    return "a feature names a face outside its mesh";
  }
  return "unknown feature cross map error";
}

/*!
\brief Exception thrown when the feature-constrained cross map cannot be built.
*/
class Feature_cross_map_error : public Error
{
public:
  /*!
  \brief constructs an error.
  \param code the error code
  \param detail what exactly is wrong (appended to the code's message)
  */
  Feature_cross_map_error(Feature_cross_map_error_code code, const std::string& detail)
      : Error(code == Feature_cross_map_error_code::bad_feature_location ? Failure_kind::bad_input
                                                                         : Failure_kind::method_failed,
              std::string(Polycube_cross_param::message(code)) +
                  (detail.empty() ? "" : ": " + detail)),
        code_(code)
  {
  }
  /// \return the error code.
  Feature_cross_map_error_code code() const noexcept { return code_; }

private:
  Feature_cross_map_error_code code_;
};

/// Options of the feature-constrained cross map.
struct Feature_cross_map_options
{
  /// Options of the patch layouts on the source polycube.
  Patch_layout_options layout;
  /// Relax the soft constraints of the layouts (`Patch_layout::relax()`) before mapping.
  bool relax = false;
  /// Refine the layouts with Steiner vertices (`Patch_layout::refine()`) before mapping.
  bool refine = false;
  /// Options of the relaxation and the refinement.
  Layout_optimization_options optimization;
  /// Measure the layouts' energy for the relaxation and the refinement through the mesh maps
  /// (`Patch_layout::set_metrics()`: side 0 the source mesh's metric through \f$F_S\f$, side 1
  /// the target mesh's metric through \f$F_T^{-1} \circ \Phi\f$), not the polycube's flat metric.
  bool mesh_metric = true;
  /// Rounds of the embedding repair of `Cross_map_options::embedding_repair_rounds`, applied to
  /// both maps as `compute_cross_map()` does; the feature vertices keep their exact images.
  std::size_t embedding_repair_rounds = 30;
  /// Sweeps of the embedding smoothing of `Cross_map_options::embedding_smoothing_sweeps`.
  std::size_t embedding_smoothing_sweeps = 5;
};

/*!
\brief The feature-constrained cross map, in the form of `Cross_map_result`'s maps, with the
measures of how exactly the features land.
*/
struct Feature_cross_map_result
{
  /// For every source vertex (vertex index order) its image on the target.
  std::vector<Surface_location> source_to_target;
  /// For every target vertex its image on the source.
  std::vector<Surface_location> target_to_source;
  /// The image of every source feature point on the target (pair order).
  std::vector<Surface_location> feature_images;
  /// The largest distance between the image of a source feature and its target feature, over the
  /// target's bounding-box diagonal.
  double feature_max_error = 0;
  /// The same for the features of the map without layouts (the input cross map's composition
  /// \f$F_T^{-1} \circ \Phi \circ F_S\f$ evaluated at the source features).
  double feature_max_error_without_layout = 0;
  /// The largest distance between the image of a target feature under the inverse map and its
  /// source feature, over the source's bounding-box diagonal.
  double inverse_feature_max_error = 0;
  /// The source connectivity embedded on the target: flips and energy before and after the
  /// repair.
  Embedding_quality source_on_target;
  /// The target connectivity embedded on the source.
  Embedding_quality target_on_source;
  /// The distortion of the map of the source connectivity carried onto the target (after the
  /// embedding repair).
  Distortion_result distortion;
  /// The distortion of the inverse map.
  Distortion_result inverse_distortion;
  /// The patch layouts on the source polycube (side 0: the source features' images under
  /// \f$F_S\f$; side 1: the preimages under \f$\Phi\f$ of the target features' images under
  /// \f$F_T\f$).
  std::shared_ptr<Patch_layout<>> layout;
  /// What the relaxation did (zeros when not run; energies through the mesh maps when
  /// `Feature_cross_map_options::mesh_metric` is set).
  Layout_optimization_report relaxation;
  /// What the refinement did (zeros when not run).
  Layout_optimization_report refinement;
  /// Wall-clock seconds per step: features, layout, optimization, maps, metrics.
  std::vector<std::pair<std::string, double>> seconds;
};

/// \cond SKIP_IN_MANUAL
namespace internal {
namespace feature_cross_map {

using K = Exact_predicates_inexact_constructions_kernel;
using Point_3 = K::Point_3;

// The refined faces of every input face of a polycube map.
inline std::vector<std::vector<std::size_t>> refined_faces_of(const Polycube_map& m,
                                                              std::size_t input_faces)
{
  std::vector<std::vector<std::size_t>> out(input_faces);
  for(auto f : m.refined_mesh().faces()) {
    const std::size_t o = m.original_face(f);
    if(o < input_faces)
      out[o].push_back(std::size_t(f));
  }
  return out;
}

// Barycentric coordinates of p in the triangle (a, b, c), in its plane.
inline std::array<double, 3> barycentric_3(const Point_3& p, const Point_3& a, const Point_3& b,
                                           const Point_3& c)
{
  const auto n = CGAL::cross_product(b - a, c - a);
  const double nn = n.squared_length();
  if(!(nn > 0))
    return {{1.0 / 3, 1.0 / 3, 1.0 / 3}};
  const double b0 = CGAL::cross_product(b - p, c - p) * n / nn;
  const double b1 = CGAL::cross_product(c - p, a - p) * n / nn;
  return {{b0, b1, 1 - b0 - b1}};
}

// The image under a polycube map of a point of its input mesh given by a face and barycentric
// coordinates (halfedge order of the input face), exactly on the plane of its chart; its refined
// face in `face`.
template <class TriangleMesh>
Point_3 image_of(const Polycube_map& m, const TriangleMesh& tm,
                 const std::vector<std::vector<std::size_t>>& refined, std::size_t face,
                 const std::array<double, 3>& bary, std::size_t& out_face)
{
  using Mesh = Polycube_map::Mesh;
  const auto& rm = m.refined_mesh();
  // The point in the refined mesh's coordinates: the input face's corners are input vertices,
  // found among the refined vertices.
  std::vector<std::size_t> corners;
  {
    std::size_t i = 0;
    for(auto f : faces(tm)) {
      if(i++ != face)
        continue;
      // The barycentric order of a face location: source(h), target(h), target(next(h)).
      const auto h = halfedge(f, tm);
      for(auto v : {source(h, tm), target(h, tm), target(next(h, tm), tm)})
        corners.push_back(std::size_t(get(CGAL::vertex_index, tm, v)));
      break;
    }
  }
  if(corners.size() != 3)
    throw Feature_cross_map_error(Feature_cross_map_error_code::bad_feature_location,
                                  "face " + std::to_string(face));
  std::array<Point_3, 3> c;
  for(int k = 0; k < 3; ++k) {
    bool found = false;
    for(auto rv : rm.vertices())
      if(m.original_vertex(rv) == corners[std::size_t(k)]) {
        c[std::size_t(k)] = rm.point(rv);
        found = true;
        break;
      }
    if(!found)
      throw Feature_cross_map_error(Feature_cross_map_error_code::bad_feature_location,
                                    "a corner of face " + std::to_string(face) +
                                        " is not in the refined mesh");
  }
  const Point_3 p(bary[0] * c[0].x() + bary[1] * c[1].x() + bary[2] * c[2].x(),
                  bary[0] * c[0].y() + bary[1] * c[1].y() + bary[2] * c[2].y(),
                  bary[0] * c[0].z() + bary[1] * c[1].z() + bary[2] * c[2].z());
  const auto images = m.vertex_image_map();
  double best_min = -std::numeric_limits<double>::infinity();
  std::array<double, 3> best_b{{1, 0, 0}};
  std::array<Mesh::Vertex_index, 3> best_v;
  out_face = std::size_t(-1);
  for(std::size_t rf : refined.at(face)) {
    std::array<Mesh::Vertex_index, 3> v;
    int k = 0;
    for(auto x : vertices_around_face(rm.halfedge(Mesh::Face_index(Mesh::size_type(rf))), rm))
      v[std::size_t(k++)] = x;
    const std::array<double, 3> b = barycentric_3(p, rm.point(v[0]), rm.point(v[1]), rm.point(v[2]));
    const double mn = (std::min)({b[0], b[1], b[2]});
    if(mn > best_min) {
      best_min = mn;
      best_b = b;
      best_v = v;
      out_face = rf;
    }
  }
  if(out_face == std::size_t(-1))
    throw Feature_cross_map_error(Feature_cross_map_error_code::bad_feature_location,
                                  "face " + std::to_string(face) + " has no refined face");
  std::array<double, 3> x{{0, 0, 0}};
  for(int k = 0; k < 3; ++k) {
    const Point_3& q = images[best_v[std::size_t(k)]].point;
    x[0] += best_b[std::size_t(k)] * q.x();
    x[1] += best_b[std::size_t(k)] * q.y();
    x[2] += best_b[std::size_t(k)] * q.z();
  }
  const auto& chart = m.image().charts.at(m.chart(Mesh::Face_index(Mesh::size_type(out_face))));
  x[std::size_t(chart.axis)] = chart.coordinate;
  return Point_3(x[0], x[1], x[2]);
}

// The Gram matrix of two 3D directions under the affine map of a triangle (p0, p1, p2) onto
// (q0, q1, q2); the directions lie in the first triangle's plane.
inline std::array<double, 3> gram(const std::array<Point_3, 3>& p, const std::array<Point_3, 3>& q,
                                  const std::array<std::array<double, 3>, 2>& d)
{
  const auto e1 = p[1] - p[0], e2 = p[2] - p[0];
  const double a11 = e1 * e1, a12 = e1 * e2, a22 = e2 * e2, det = a11 * a22 - a12 * a12;
  std::array<K::Vector_3, 2> j;
  for(int i = 0; i < 2; ++i) {
    const K::Vector_3 v(d[std::size_t(i)][0], d[std::size_t(i)][1], d[std::size_t(i)][2]);
    const double b1 = v * e1, b2 = v * e2;
    const double al = det != 0 ? (a22 * b1 - a12 * b2) / det : 0;
    const double be = det != 0 ? (a11 * b2 - a12 * b1) / det : 0;
    j[std::size_t(i)] = al * (q[1] - q[0]) + be * (q[2] - q[0]);
  }
  return {{j[0] * j[0], j[0] * j[1], j[1] * j[1]}};
}

// Phi at a point of the source polycube: the barycentric combination of its values at the
// vertices of the source image triangle holding the point.
inline Point_3 phi_at(const Polycube_map& s, const std::vector<Polycube_map_point>& phi,
                      const Point_3& p)
{
  using Mesh = Polycube_map::Mesh;
  const Polycube_map_location l = s.locate(p);
  const auto& rm = s.refined_mesh();
  std::array<double, 3> x{{0, 0, 0}};
  int k = 0;
  for(auto v : vertices_around_face(rm.halfedge(Mesh::Face_index(Mesh::size_type(l.face))), rm)) {
    const Point_3& q = phi.at(std::size_t(v)).point;
    x[0] += l.barycentric[std::size_t(k)] * q.x();
    x[1] += l.barycentric[std::size_t(k)] * q.y();
    x[2] += l.barycentric[std::size_t(k)] * q.z();
    ++k;
  }
  return Point_3(x[0], x[1], x[2]);
}

// The point y of the source polycube with Phi(y) = z (z in target chart `chart_t`), by solving
// the barycentric coordinates of z in the images under Phi of the source triangles of the
// charts mapped to `chart_t`; the smallest barycentric coordinate of the chosen triangle in
// `slack` (negative when z is outside all of them).
inline Point_3 phi_inverse_exact(const Polycube_map& s, const Polycube_map& t,
                                 const std::vector<Polycube_map_point>& phi,
                                 const std::vector<std::size_t>& source_to_target_chart,
                                 const Point_3& z, std::size_t chart_t, double& slack)
{
  const auto& img = s.image();
  const int axis = t.image().charts.at(chart_t).axis, u = (axis + 1) % 3, w = (axis + 2) % 3;
  const std::array<double, 3> zz{{z.x(), z.y(), z.z()}};
  slack = -std::numeric_limits<double>::infinity();
  std::size_t best = std::size_t(-1);
  std::array<double, 3> best_b{{1, 0, 0}};
  for(std::size_t f = 0; f < img.triangles.size(); ++f) {
    const std::size_t c = img.triangle_chart[f];
    if(c >= source_to_target_chart.size() || source_to_target_chart[c] != chart_t)
      continue;
    std::array<std::array<double, 2>, 3> q;
    for(int k = 0; k < 3; ++k) {
      const Point_3& x = phi.at(img.triangles[f][std::size_t(k)]).point;
      const std::array<double, 3> xx{{x.x(), x.y(), x.z()}};
      q[std::size_t(k)] = {{xx[std::size_t(u)], xx[std::size_t(w)]}};
    }
    const double det = (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) -
                       (q[1][1] - q[0][1]) * (q[2][0] - q[0][0]);
    if(det == 0)
      continue;
    const double x = zz[std::size_t(u)], y = zz[std::size_t(w)];
    const double b1 = ((x - q[0][0]) * (q[2][1] - q[0][1]) - (y - q[0][1]) * (q[2][0] - q[0][0])) / det;
    const double b2 = ((q[1][0] - q[0][0]) * (y - q[0][1]) - (q[1][1] - q[0][1]) * (x - q[0][0])) / det;
    const std::array<double, 3> b{{1 - b1 - b2, b1, b2}};
    const double mn = (std::min)({b[0], b[1], b[2]});
    if(mn > slack) {
      slack = mn;
      best = f;
      best_b = b;
    }
  }
  if(best == std::size_t(-1))
    return z;
  const auto images = s.vertex_image_map();
  using Mesh = Polycube_map::Mesh;
  std::array<double, 3> x{{0, 0, 0}};
  for(int k = 0; k < 3; ++k) {
    const Point_3& q = images[Mesh::Vertex_index(Mesh::size_type(img.triangles[best][std::size_t(k)]))].point;
    x[0] += best_b[std::size_t(k)] * q.x();
    x[1] += best_b[std::size_t(k)] * q.y();
    x[2] += best_b[std::size_t(k)] * q.z();
  }
  const auto& chart = img.charts[img.triangle_chart[best]];
  x[std::size_t(chart.axis)] = chart.coordinate;
  return Point_3(x[0], x[1], x[2]);
}

// A point of a polycube map's surface located on its input mesh (`mesh` in its own coordinates).
inline Surface_location to_mesh(const Polycube_map& m,
                                const std::vector<std::array<Point_3, 3>>& face_points,
                                const Point_3& q)
{
  const Polycube_map_location loc = m.locate(q);
  Surface_location s;
  s.face = loc.original_face;
  double sum = 0;
  for(int k = 0; k < 3; ++k) {
    s.barycentric[std::size_t(k)] = (std::max)(0.0, loc.original_barycentric[std::size_t(k)]);
    sum += s.barycentric[std::size_t(k)];
  }
  for(int k = 0; k < 3; ++k)
    s.barycentric[std::size_t(k)] = sum > 0 ? s.barycentric[std::size_t(k)] / sum : 1.0 / 3;
  const auto& t = face_points.at(s.face);
  s.point = Point_3(
      s.barycentric[0] * t[0].x() + s.barycentric[1] * t[1].x() + s.barycentric[2] * t[2].x(),
      s.barycentric[0] * t[0].y() + s.barycentric[1] * t[1].y() + s.barycentric[2] * t[2].y(),
      s.barycentric[0] * t[0].z() + s.barycentric[1] * t[1].z() + s.barycentric[2] * t[2].z());
  return s;
}

template <class TriangleMesh>
std::vector<std::array<Point_3, 3>> face_points_of(const TriangleMesh& tm)
{
  std::vector<std::array<Point_3, 3>> out;
  const auto vpm = get(CGAL::vertex_point, tm);
  for(auto f : faces(tm)) {
    std::array<Point_3, 3> t;
    int k = 0;
    const auto h = halfedge(f, tm);
    for(auto v : {source(h, tm), target(h, tm), target(next(h, tm), tm)}) {
      const auto& p = get(vpm, v);
      t[std::size_t(k++)] = Point_3(to_double(p.x()), to_double(p.y()), to_double(p.z()));
    }
    out.push_back(t);
  }
  return out;
}

template <class TriangleMesh> double diagonal_of(const TriangleMesh& tm)
{
  const auto bb = CGAL::Polygon_mesh_processing::bbox(tm);
  return std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) +
                   CGAL::square(bb.zmax() - bb.zmin()));
}

template <class Location>
std::pair<std::size_t, std::array<double, 3>> face_and_barycentric(const Location& l)
{
  return {std::size_t(l.first), {{l.second[0], l.second[1], l.second[2]}}};
}

} // namespace feature_cross_map
} // namespace internal
/// \endcond

/*!
\brief computes the feature-constrained cross map from a cross map and feature pairs.

With \f$F_S, F_T\f$ the certified polycube maps of `base` and \f$\Phi: P_S \to P_T\f$ its map
between the polycubes, a pair of compatible patch layouts `L` is built on the source polycube
\f$P_S\f$ (its voxel form): on side 0 the vertices are the source features' images
\f$F_S(s_i)\f$, on side 1 the points \f$y_i\f$ with \f$\Phi(y_i) = F_T(t_i)\f$ (found by solving
the barycentric coordinates of \f$F_T(t_i)\f$ in the images under \f$\Phi\f$ of the source
triangles, so exactly up to rounding). Both layouts are on one polycube, so they always have the
same voxels; a feature pair whose two points fall in two adjacent planes gets paths across their
common edge. The map is
\f$C = F_T^{-1} \circ \Phi \circ L \circ F_S\f$, where \f$L\f$ maps each patch of side 0 onto its
partner by barycentric coordinates: \f$C(s_i) = F_T^{-1}(\Phi(y_i)) = t_i\f$. The inverse is
\f$F_S^{-1} \circ L^{-1} \circ \Phi^{-1} \circ F_T\f$ with the input's \f$\Phi^{-1}\f$. Both maps then
get the embedding repair of `compute_cross_map()` (its options in `Feature_cross_map_options`),
after which the feature vertices get their exact images back. With no feature, \f$L\f$ is the
identity and the maps are the input's, recomputed.
\tparam TriangleMesh a model of `FaceListGraph` with internal vertex and face indices (the type
        of the meshes given to `compute_cross_map()`)
\param source the source mesh (as given to `compute_cross_map()`)
\param target the target mesh (as given to `compute_cross_map()`, before alignment)
\param base the cross map of the two meshes (its maps are used as they are; certified maps are
       needed for a one-to-one result)
\param features the feature pairs located on `source` and `target` (`locate_feature_pairs()`)
\param options the options
\return the maps, the feature errors and the distortions
\throws Feature_cross_map_error when `base` has no maps or no voxel form, or a target feature is
        not reached by \f$\Phi\f$
\throws Patch_layout_error when the layouts cannot be built (the code says why, e.g. a feature
        on a polycube edge)
*/
template <class TriangleMesh>
Feature_cross_map_result
compute_feature_cross_map(const TriangleMesh& source, const TriangleMesh& target,
                          const Cross_map_result& base,
                          const std::vector<Located_feature_pair<TriangleMesh>>& features,
                          const Feature_cross_map_options& options = Feature_cross_map_options())
{
  namespace ifc = internal::feature_cross_map;
  using Point_3 = ifc::Point_3;
  using C = Feature_cross_map_error_code;
  Feature_cross_map_result r;
  auto t0 = std::chrono::steady_clock::now();
  auto lap = [&](const char* name) {
    const auto t1 = std::chrono::steady_clock::now();
    r.seconds.push_back({name, std::chrono::duration<double>(t1 - t0).count()});
    t0 = t1;
  };
  if(!base.source_map || !base.target_map)
    throw Feature_cross_map_error(C::no_cross_map, base.failure);
  const Polycube_map& S = *base.source_map;
  const Polycube_map& T = *base.target_map;
  if(!S.polycube())
    throw Feature_cross_map_error(C::no_voxel_form, S.polycube_problem());
  const Polycube_surface<> PS(*S.polycube());
  const std::vector<Polycube_map_point>& phi = base.phi_of_source_refined_vertex;
  const std::size_t ns = static_cast<std::size_t>(num_faces(source));
  const std::size_t nt = static_cast<std::size_t>(num_faces(target));
  const auto s_refined = ifc::refined_faces_of(S, ns);
  const auto t_refined = ifc::refined_faces_of(T, nt);
  const auto s_points = ifc::face_points_of(source);
  const auto t_points = ifc::face_points_of(target);
  const double s_diag = ifc::diagonal_of(source), t_diag = ifc::diagonal_of(target);

  // Layout vertices: source features on side 0, preimages of the target features on side 1.
  std::vector<Polycube_point> p0, p1;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  using Mesh = Polycube_map::Mesh;
  for(std::size_t i = 0; i < features.size(); ++i) {
    const auto sl = ifc::face_and_barycentric(features[i].source);
    const auto tl = ifc::face_and_barycentric(features[i].target);
    if(sl.first >= ns || tl.first >= nt)
      throw Feature_cross_map_error(C::bad_feature_location, "pair " + std::to_string(i));
    std::size_t sf = 0, tf = 0;
    const Point_3 x = ifc::image_of(S, source, s_refined, sl.first, sl.second, sf);
    const Point_3 z = ifc::image_of(T, target, t_refined, tl.first, tl.second, tf);
    double slack = 0;
    const Point_3 y = ifc::phi_inverse_exact(S, T, phi, base.source_to_target_chart, z,
                                             T.chart(Mesh::Face_index(Mesh::size_type(tf))), slack);
    if(!(slack > -1e-9))
      throw Feature_cross_map_error(C::feature_not_reached,
                                    "pair " + std::to_string(i) + " (barycentric slack " +
                                        std::to_string(slack) + ")");
    p0.push_back(PS.locate(x));
    p1.push_back(PS.locate(y));
    pairs.push_back({i, i});
  }
  lap("features");
  r.layout = std::make_shared<Patch_layout<>>(PS, PS, p0, p1, pairs, options.layout);
  lap("layout");
  if(options.mesh_metric && (options.relax || options.refine)) {
    // Side 0: the source mesh through F_S; side 1: the target mesh through F_T^-1 o Phi, both on
    // the source image triangle holding the point.
    const auto& rm = S.refined_mesh();
    const auto images = S.vertex_image_map();
    auto composite = std::make_shared<std::vector<Point_3>>();
    for(auto v : rm.vertices())
      composite->push_back(ifc::to_mesh(T, t_points, phi.at(std::size_t(v)).point).point);
    auto triangle = [&S, &rm, images, composite](const std::array<double, 3>& x,
                                                 std::array<Point_3, 3>& poly,
                                                 std::array<Point_3, 3>& mesh,
                                                 std::array<Point_3, 3>& other) {
      const Polycube_map_location l = S.locate(Point_3(x[0], x[1], x[2]));
      int k = 0;
      for(auto v : vertices_around_face(rm.halfedge(Mesh::Face_index(Mesh::size_type(l.face))), rm)) {
        poly[std::size_t(k)] = images[v].point;
        mesh[std::size_t(k)] = rm.point(v);
        other[std::size_t(k)] = (*composite)[std::size_t(v)];
        ++k;
      }
    };
    r.layout->set_metrics(
        [triangle](const std::array<double, 3>& x, const std::array<std::array<double, 3>, 2>& d) {
          std::array<Point_3, 3> p, q, o;
          triangle(x, p, q, o);
          return ifc::gram(p, q, d);
        },
        [triangle](const std::array<double, 3>& x, const std::array<std::array<double, 3>, 2>& d) {
          std::array<Point_3, 3> p, q, o;
          triangle(x, p, q, o);
          return ifc::gram(p, o, d);
        },
        options.optimization.metric_subdivisions);
  }
  if(options.relax)
    r.relaxation = r.layout->relax(options.optimization);
  if(options.refine)
    r.refinement = r.layout->refine(options.optimization);
  r.layout->clear_metrics(); // the metrics refer to this call's data
  lap("optimization");
  const Patch_layout<>& L = *r.layout;

  // Forward: F_T^-1 o Phi o L o F_S at every source vertex.
  auto forward_on_polycube = [&](const Point_3& on_ps) {
    const Polycube_point a = L.map(0, PS.locate(on_ps));
    const auto b = PS.point(a);
    return ifc::phi_at(S, phi, Point_3(CGAL::to_double(b.x()), CGAL::to_double(b.y()),
                                       CGAL::to_double(b.z())));
  };
  auto forward_at = [&](const Point_3& on_ps) {
    return ifc::to_mesh(T, t_points, forward_on_polycube(on_ps));
  };
  const std::size_t nvs = static_cast<std::size_t>(num_vertices(source));
  const std::size_t nvt = static_cast<std::size_t>(num_vertices(target));
  r.source_to_target.resize(nvs);
  std::vector<Point_3> forward_points(nvs), backward_points(nvt);
  for(std::size_t v = 0; v < nvs; ++v) {
    forward_points[v] = forward_on_polycube(S.image_of_original_vertex(v).point);
    r.source_to_target[v] = ifc::to_mesh(T, t_points, forward_points[v]);
  }
  // Backward: F_S^-1 o L^-1 o Phi^-1 o F_T at every target vertex (Phi^-1 from the input).
  std::vector<std::size_t> t_refined_of(nvt, std::size_t(-1));
  for(auto v : T.refined_mesh().vertices()) {
    const std::size_t o = T.original_vertex(v);
    if(o != Polycube_map::npos && o < nvt)
      t_refined_of[o] = std::size_t(v);
  }
  r.target_to_source.resize(nvt);
  for(std::size_t v = 0; v < nvt; ++v) {
    Point_3 q = T.image_of_original_vertex(v).point;
    if(t_refined_of[v] < base.phi_inverse_of_target_refined_vertex.size())
      q = base.phi_inverse_of_target_refined_vertex[t_refined_of[v]].point;
    const Polycube_point a = L.map(1, PS.locate(q));
    const auto b = PS.point(a);
    backward_points[v] =
        Point_3(CGAL::to_double(b.x()), CGAL::to_double(b.y()), CGAL::to_double(b.z()));
    r.target_to_source[v] = ifc::to_mesh(S, s_points, backward_points[v]);
  }
  // The embedding repair of compute_cross_map(), the feature vertices restored afterwards.
  auto vertex_of = [](const auto& location, const auto& mesh) {
    // (qualified: the meshes of this function are called source and target)
    const auto h = CGAL::halfedge(location.first, mesh);
    const std::array<std::size_t, 3> v{
        {std::size_t(get(CGAL::vertex_index, mesh, CGAL::source(h, mesh))),
         std::size_t(get(CGAL::vertex_index, mesh, CGAL::target(h, mesh))),
         std::size_t(get(CGAL::vertex_index, mesh, CGAL::target(CGAL::next(h, mesh), mesh)))}};
    for(int k = 0; k < 3; ++k)
      if(location.second[std::size_t(k)] == 1.0)
        return v[std::size_t(k)];
    return std::size_t(-1);
  };
  std::vector<std::pair<std::size_t, Surface_location>> pinned_forward, pinned_backward;
  for(const auto& fp : features) {
    const std::size_t vs = vertex_of(fp.source, source), vt = vertex_of(fp.target, target);
    if(vs < nvs)
      pinned_forward.push_back({vs, r.source_to_target[vs]});
    if(vt < nvt)
      pinned_backward.push_back({vt, r.target_to_source[vt]});
  }
  namespace ipp = internal::pair_polycube;
  r.source_on_target = ipp::repair_embedding(source, target, T, r.source_to_target, forward_points,
                                             options.embedding_repair_rounds,
                                             options.embedding_smoothing_sweeps);
  r.target_on_source = ipp::repair_embedding(target, source, S, r.target_to_source, backward_points,
                                             options.embedding_repair_rounds,
                                             options.embedding_smoothing_sweeps);
  for(const auto& p : pinned_forward)
    r.source_to_target[p.first] = p.second;
  for(const auto& p : pinned_backward)
    r.target_to_source[p.first] = p.second;
  lap("maps");
  // Feature errors.
  for(std::size_t i = 0; i < features.size(); ++i) {
    const auto& fp = features[i];
    const Point_3 sp(to_double(fp.source_point.x()), to_double(fp.source_point.y()),
                     to_double(fp.source_point.z()));
    const Point_3 tp(to_double(fp.target_point.x()), to_double(fp.target_point.y()),
                     to_double(fp.target_point.z()));
    const auto sl = ifc::face_and_barycentric(fp.source);
    const auto tl = ifc::face_and_barycentric(fp.target);
    std::size_t sf = 0, tf = 0;
    const Point_3 x = ifc::image_of(S, source, s_refined, sl.first, sl.second, sf);
    const Surface_location img = forward_at(x);
    r.feature_images.push_back(img);
    r.feature_max_error =
        (std::max)(r.feature_max_error, std::sqrt(CGAL::squared_distance(img.point, tp)) / t_diag);
    const Surface_location plain = ifc::to_mesh(T, t_points, ifc::phi_at(S, phi, x));
    r.feature_max_error_without_layout =
        (std::max)(r.feature_max_error_without_layout,
                   std::sqrt(CGAL::squared_distance(plain.point, tp)) / t_diag);
    // Inverse at the target feature: its layout vertex on side 1 maps back onto side 0.
    const Point_3 z = ifc::image_of(T, target, t_refined, tl.first, tl.second, tf);
    double slack = 0;
    const Point_3 y = ifc::phi_inverse_exact(S, T, phi, base.source_to_target_chart, z,
                                             T.chart(Mesh::Face_index(Mesh::size_type(tf))), slack);
    const auto b = PS.point(L.map(1, PS.locate(y)));
    const Surface_location back = ifc::to_mesh(
        S, s_points,
        Point_3(CGAL::to_double(b.x()), CGAL::to_double(b.y()), CGAL::to_double(b.z())));
    r.inverse_feature_max_error = (std::max)(
        r.inverse_feature_max_error, std::sqrt(CGAL::squared_distance(back.point, sp)) / s_diag);
  }
  // Distortions (as in compute_cross_map()).
  r.distortion = ipp::distortion_of_embedding(source, target, r.source_to_target);
  r.inverse_distortion = ipp::distortion_of_embedding(target, source, r.target_to_source);
  lap("metrics");
  return r;
}

/*!
\brief returns the feature layouts' map \f$L\f$ of the source polycube onto itself (a point of a
patch of side 0 to the point of its partner patch with the same barycentric coordinates) as a
function of a point.

Given to `Compatible_remeshing_options::source_polycube_warp`, it makes a compatible remeshing
sample the feature-constrained map \f$F_T^{-1} \circ \Phi \circ L \circ F_S\f$ of `f` instead of
the plain \f$F_T^{-1} \circ \Phi \circ F_S\f$.
\param f a result of `compute_feature_cross_map()`
\return the map (it shares the layouts with `f`, so it stays usable after `f` is gone); an empty
        function when `f` has no layouts
*/
inline std::function<Exact_predicates_inexact_constructions_kernel::Point_3(
    const Exact_predicates_inexact_constructions_kernel::Point_3&)>
feature_layout_warp(const Feature_cross_map_result& f)
{
  using Point_3 = Exact_predicates_inexact_constructions_kernel::Point_3;
  if(!f.layout)
    return {};
  std::shared_ptr<const Patch_layout<>> layout = f.layout;
  return [layout](const Point_3& p) {
    const auto& ps = layout->surface(0);
    const auto b = ps.point(layout->map(0, ps.locate(p)));
    return Point_3(CGAL::to_double(b.x()), CGAL::to_double(b.y()), CGAL::to_double(b.z()));
  };
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_FEATURE_CROSS_MAP_H
