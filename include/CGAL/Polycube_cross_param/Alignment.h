// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_ALIGNMENT_H
#define CGAL_POLYCUBE_CROSS_PARAM_ALIGNMENT_H

/*!
\file Alignment.h
\brief Rigid alignment with uniform scale of a target mesh onto a source mesh, before one
polycube is fitted to both: from feature pairs (least squares), automatic (the best of the 24
axis-aligned rotations by shape overlap), or given by the user.

The result is a 4x4 row-major matrix mapping target coordinates to source coordinates, as
`report.json` stores it. Every transform here is a similarity: `p_source = s R p_target + t`
with `R` a proper rotation (determinant +1) and `s > 0`, except a user matrix, which only has to
be a finite invertible affine matrix.
*/

#include <CGAL/Polycube_cross_param/Cross_parameterization_error.h>
#include <CGAL/Polycube_cross_param/Feature_pairs.h>
#include <CGAL/Polycube_cross_param/internal/Alignment/chamfer.h>
#include <CGAL/Polycube_cross_param/internal/Alignment/overlap.h>
#include <CGAL/Polycube_cross_param/internal/Indexed_triangles.h>

#include <CGAL/boost/graph/properties.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/// A 4x4 affine matrix, row-major: `(m[0] m[1] m[2])` is the first row of the linear part and
/// `m[3]` its translation.
using Affine_matrix = std::array<double, 16>;

/// An axis-aligned rotation: a signed permutation matrix of determinant +1, row-major.
using Axis_aligned_rotation = std::array<int, 9>;

/// How an alignment was obtained.
enum class Alignment_method {
  identity,      ///< no transform (the meshes are taken as they are)
  user,          ///< a matrix given by the user
  feature_pairs, ///< least-squares similarity from feature pairs (Umeyama)
  automatic      ///< the best of the 24 axis-aligned rotations by shape overlap
};

/*!
\brief returns the name of an alignment method, as written in `report.json`.
\param m the method
\return `"identity"`, `"user"`, `"features"` or `"automatic"`
*/
inline const char* to_string(Alignment_method m)
{
  switch(m) {
  case Alignment_method::identity:
    return "identity";
  case Alignment_method::user:
    return "user";
  case Alignment_method::feature_pairs:
    return "features";
  case Alignment_method::automatic:
    return "automatic";
  }
  return "unknown";
}

/// One candidate of the automatic alignment.
struct Alignment_candidate
{
  Axis_aligned_rotation rotation{
      {1, 0, 0, 0, 1, 0, 0, 0, 1}}; ///< the rotation tried (target to source axes)
  Affine_matrix matrix{};           ///< the full similarity, target to source
  double score = 0; ///< the shape overlap: volume of intersection over union in [0, 1]
  /// the symmetric Chamfer-like distance: the area-weighted mean distance of each surface to the
  /// other, the two directions averaged, divided by the source's bounding-box diagonal
  double chamfer = 0;
  /// the volume-profile distance: for each source axis, the earth mover's distance between the
  /// source's and the rotated target's distributions of enclosed volume along that axis (volume
  /// centroids on each other, lengths in units of the cube root of each mesh's volume), summed
  /// over the three axes; it tells a heavy end (a head) from a thin one (a tail)
  double profile = 0;
};

/// The result of an alignment.
struct Alignment
{
  Alignment_method method = Alignment_method::identity; ///< how it was obtained
  /// the transform, target to source, row-major
  Affine_matrix matrix{{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}};
  double scale =
      1; ///< the uniform scale `s` of the transform (cube root of |det| for a user matrix)
  /// `automatic`: the criterion value of the chosen candidate (its overlap, its Chamfer
  /// distance with `Alignment_criterion::chamfer`, its profile distance with
  /// `Alignment_criterion::chamfer_then_profile`); `feature_pairs`: the root mean square
  /// distance of the aligned pairs divided by the source's bounding-box diagonal; otherwise 0
  double score = 0;
  /// `automatic`: the 24 candidates, in the order of `axis_aligned_rotations()`; otherwise empty
  std::vector<Alignment_candidate> candidates;
  std::size_t chosen = 0; ///< `automatic`: the index of the chosen candidate
};

/// How the automatic alignment fits the scale and translation of each rotated target.
enum class Alignment_normalization {
  /// volume centroids onto each other, scale from the enclosed volumes `(V_s / V_t)^(1/3)`
  volume_centroid,
  /// bounding-box centres onto each other, scale from the bounding-box diagonals
  bounding_box
};

/// Which measure picks the automatic alignment's rotation (all are computed for every candidate).
enum class Alignment_criterion {
  overlap, ///< the largest volume of intersection over union
  chamfer, ///< the smallest symmetric Chamfer-like surface distance
  /// among the candidates whose Chamfer-like distance is at most
  /// `Automatic_alignment_options::profile_window` times the smallest, the smallest volume-profile
  /// distance (`Alignment_candidate::profile`); candidates within `profile_tie` of that smallest
  /// profile distance are decided by the Chamfer-like distance
  chamfer_then_profile
};

/// Options of the automatic alignment.
struct Automatic_alignment_options
{
  /// the measure that picks the rotation (default `Alignment_criterion::chamfer_then_profile`.
  /// The overlap and the Chamfer distance alone pick the right rotation on camel/horse,
  /// cow/horse, torus/donut and the generated animals, the Chamfer distance with a wider margin,
  /// e.g. 0.032 against 0.052 for the next candidate on camel/horse, where the overlap gives 0.50
  /// against 0.48; both put blub's tail onto spot's head (Chamfer 0.052 against 0.072 for the
  /// half turn that is right), where the volume profiles pick the half turn, 0.212 against 0.216;
  /// on venus/maxplanck they move the chosen rotation from one whose feature pairs lie a median
  /// 39 % of the diagonal apart to one at 24 % (the right one, 19 %, is third by profile))
  Alignment_criterion criterion = Alignment_criterion::chamfer_then_profile;
  /// `Alignment_criterion::chamfer_then_profile`: the candidates whose Chamfer-like distance is at
  /// most this factor times the smallest are compared by their volume profiles (default 1.5)
  double profile_window = 1.5;
  /// `Alignment_criterion::chamfer_then_profile`: relative margin within which two profile
  /// distances count as equal (then the smaller Chamfer-like distance wins; default 0.01)
  double profile_tie = 0.01;
  /// at most this many face centroids per surface are used for the Chamfer distance (default
  /// 1000; the distance queries dominate the running time, and 4000 samples change the camel/horse
  /// distances by less than 1 %)
  std::size_t chamfer_samples = 1000;
  /// how scale and translation are fitted (default `Alignment_normalization::volume_centroid`;
  /// bounding boxes are moved by one extreme limb, e.g. the horse's turned head, and without
  /// `refine_translation` pick a wrong rotation on camel/horse)
  Alignment_normalization normalization = Alignment_normalization::volume_centroid;
  /// cells per axis of the grid on which the overlap is measured (default 64; at least 8)
  int grid_resolution = 64;
  /// for each rotation, improve the centroid translation by whole grid cells to maximize the
  /// overlap (at most `grid_resolution / 8` cells per axis); default true
  bool refine_translation = true;
};

/*!
\brief returns the 24 proper rotations of the cube, identity first.
\return the rotation matrices, row-major, each a signed permutation of determinant +1
*/
inline std::vector<Axis_aligned_rotation> axis_aligned_rotations()
{
  std::vector<Axis_aligned_rotation> out;
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for(const auto& p : perms)
    for(int signs = 0; signs < 8; ++signs) {
      Axis_aligned_rotation R{};
      for(int r = 0; r < 3; ++r)
        R[3 * r + p[r]] = (signs >> r & 1) ? -1 : 1;
      const int det = R[0] * (R[4] * R[8] - R[5] * R[7]) - R[1] * (R[3] * R[8] - R[5] * R[6]) +
                      R[2] * (R[3] * R[7] - R[4] * R[6]);
      if(det == 1)
        out.push_back(R);
    }
  return out;
}

/*!
\brief describes a rotation by its angle and axis, e.g. `"180 deg about (0, 1, 0)"`.
\param R a rotation matrix, row-major
\return the description (`"identity"` for the identity)
*/
inline std::string describe_rotation(const std::array<double, 9>& R)
{
  const Eigen::Matrix3d M =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R.data());
  const Eigen::AngleAxisd aa(M);
  const double deg = aa.angle() * 180.0 / 3.14159265358979323846;
  if(std::abs(deg) < 1e-9)
    return "identity";
  std::ostringstream s;
  s.precision(4);
  auto clean = [](double x) { return std::abs(x) < 1e-12 ? 0.0 : x; };
  s << deg << " deg about (" << clean(aa.axis()[0]) << ", " << clean(aa.axis()[1]) << ", "
    << clean(aa.axis()[2]) << ")";
  return s.str();
}

/*!
\brief describes an axis-aligned rotation by its angle and axis.
\param R the rotation
\return the description, as `describe_rotation(const std::array<double, 9>&)`
*/
inline std::string describe_rotation(const Axis_aligned_rotation& R)
{
  std::array<double, 9> d;
  for(int i = 0; i < 9; ++i)
    d[i] = R[i];
  return describe_rotation(d);
}

/*!
\brief assembles the similarity `p -> s R p + t` as a 4x4 row-major matrix.
\param s the scale
\param R the linear part, row-major
\param t the translation
\return the matrix
*/
inline Affine_matrix similarity_matrix(double s, const std::array<double, 9>& R,
                                       const std::array<double, 3>& t)
{
  Affine_matrix m{};
  for(int r = 0; r < 3; ++r) {
    for(int c = 0; c < 3; ++c)
      m[4 * r + c] = s * R[3 * r + c];
    m[4 * r + 3] = t[r];
  }
  m[15] = 1;
  return m;
}

/*!
\brief applies an affine matrix to a point.
\param m the matrix, row-major
\param p the point
\return `m * (p, 1)` without its last coordinate
*/
inline std::array<double, 3> transform_point(const Affine_matrix& m, const std::array<double, 3>& p)
{
  std::array<double, 3> q;
  for(int r = 0; r < 3; ++r)
    q[r] = m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3];
  return q;
}

/*!
\brief returns the inverse of an invertible affine matrix.
\param m the matrix, row-major, with last row (0, 0, 0, 1)
\return the inverse (source to target for an alignment matrix)
\throws Cross_parameterization_error with code `invalid_transform` when `m` is not invertible
*/
inline Affine_matrix inverse_transform(const Affine_matrix& m)
{
  Eigen::Matrix4d M = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(m.data());
  const Eigen::Matrix3d A = M.topLeftCorner<3, 3>();
  const double scale = A.norm();
  if(!(std::abs(A.determinant()) > 1e-14 * scale * scale * scale))
    throw Cross_parameterization_error(Cross_parameterization_error_code::invalid_transform,
                                       "singular matrix");
  const Eigen::Matrix4d I = M.inverse();
  Affine_matrix out;
  for(int r = 0; r < 4; ++r)
    for(int c = 0; c < 4; ++c)
      out[4 * r + c] = I(r, c);
  out[12] = out[13] = out[14] = 0;
  out[15] = 1;
  return out;
}

/*!
\brief checks a user transform (target to source) and wraps it as an alignment.
\param m the matrix, row-major
\return the alignment with method `Alignment_method::user`
\throws Cross_parameterization_error with code `invalid_transform` when `m` has a non-finite
        entry, a last row other than (0, 0, 0, 1), or a (nearly) singular linear part
*/
inline Alignment user_alignment(const Affine_matrix& m)
{
  for(double x : m)
    if(!std::isfinite(x))
      throw Cross_parameterization_error(Cross_parameterization_error_code::invalid_transform,
                                         "non-finite entry");
  if(m[12] != 0 || m[13] != 0 || m[14] != 0 || m[15] != 1)
    throw Cross_parameterization_error(Cross_parameterization_error_code::invalid_transform,
                                       "the last row must be 0 0 0 1");
  inverse_transform(m); // throws when singular
  Alignment a;
  a.method = Alignment_method::user;
  a.matrix = m;
  const double det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
                     m[2] * (m[4] * m[9] - m[5] * m[8]);
  a.scale = std::cbrt(std::abs(det));
  return a;
}

/*!
\brief reads a user transform (target to source) from a text file and checks it.

The file holds the matrix row-major: 12 numbers (the first three rows; the last row is then
0 0 0 1) or 16. Values may be spread over lines in any way; blank lines, CRLF and `#` comments
(on their own line or after values) are allowed. For example, the horse turned to face +z
like the camel (a half turn about y):
\code
-1 0  0 0
 0 1  0 0
 0 0 -1 0
\endcode
\param path the file
\return the matrix (row-major, with its last row)
\throws Cross_parameterization_error with code `cannot_open_file`; `not_a_number` (message
        `file:line: `) for a token that is not a finite number; `invalid_transform` when the
        file holds neither 12 nor 16 values, or as `user_alignment()`
*/
inline Affine_matrix read_affine_matrix_file(const std::string& path)
{
  using Code = Cross_parameterization_error_code;
  std::ifstream in(path, std::ios::binary);
  if(!in)
    throw Cross_parameterization_error(Code::cannot_open_file, "", path);
  std::vector<double> values;
  std::string text;
  int line_number = 0;
  while(std::getline(in, text)) {
    ++line_number;
    const std::size_t hash = text.find('#');
    if(hash != std::string::npos)
      text.erase(hash);
    std::istringstream tokens(text); // splits on spaces, tabs and the '\r' of CRLF
    for(std::string t; tokens >> t;) {
      double x = 0;
      if(!internal::parse_finite_double(t, x))
        throw Cross_parameterization_error(Code::not_a_number, "'" + t + "' is not a finite number",
                                           path, line_number);
      values.push_back(x);
    }
  }
  if(values.size() != 12 && values.size() != 16)
    throw Cross_parameterization_error(Code::invalid_transform,
                                       "a transform file holds 12 or 16 values, this one " +
                                           std::to_string(values.size()),
                                       path);
  Affine_matrix m{};
  for(std::size_t k = 0; k < values.size(); ++k)
    m[k] = values[k];
  if(values.size() == 12)
    m[15] = 1;
  user_alignment(m); // throws when not affine or singular
  return m;
}

/*!
\brief computes the least-squares similarity (Umeyama 1991: rotation with determinant +1,
uniform scale, translation) that maps target points onto source points.
\tparam Point a point type with `x()`, `y()`, `z()` convertible by `CGAL::to_double()`
\param target_points the points on the target
\param source_points their partners on the source, in the same order
\return the alignment with method `Alignment_method::feature_pairs`; `score` is the root mean
        square distance of the aligned pairs divided by the bounding-box diagonal of the source
points \throws Cross_parameterization_error with code `incompatible_positions` when the sizes
differ, `too_few_pairs` for fewer than 3 pairs, `degenerate_pairs` when either point set is
        collinear or coincident (relative tolerance 1e-9, so the test does not depend on the scale)
*/
template <class Point>
Alignment align_point_pairs(const std::vector<Point>& target_points,
                            const std::vector<Point>& source_points)
{
  using Code = Cross_parameterization_error_code;
  if(target_points.size() != source_points.size())
    throw Cross_parameterization_error(Code::incompatible_positions,
                                       std::to_string(target_points.size()) + " target points, " +
                                           std::to_string(source_points.size()) + " source points");
  const Eigen::Index n = static_cast<Eigen::Index>(target_points.size());
  if(n < 3)
    throw Cross_parameterization_error(Code::too_few_pairs, "found " + std::to_string(n));
  Eigen::Matrix3Xd T(3, n), S(3, n);
  for(Eigen::Index i = 0; i < n; ++i) {
    const Point& p = target_points[static_cast<std::size_t>(i)];
    const Point& q = source_points[static_cast<std::size_t>(i)];
    T.col(i) << CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z());
    S.col(i) << CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z());
  }
  auto spread = [](const Eigen::Matrix3Xd& X, const char* which) {
    const Eigen::Matrix3Xd C = X.colwise() - X.rowwise().mean();
    const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(C);
    const Eigen::Vector3d sv = svd.singularValues();
    if(!(sv[0] > 0) || !(sv[1] > 1e-9 * sv[0]))
      throw Cross_parameterization_error(Code::degenerate_pairs,
                                         std::string("the ") + which + " points");
  };
  spread(T, "target");
  spread(S, "source");
  const Eigen::Matrix4d M = Eigen::umeyama(T, S, true);
  Alignment a;
  a.method = Alignment_method::feature_pairs;
  for(int r = 0; r < 4; ++r)
    for(int c = 0; c < 4; ++c)
      a.matrix[4 * r + c] = M(r, c);
  a.scale = std::cbrt(M.topLeftCorner<3, 3>().determinant());
  const Eigen::Matrix3Xd A = (M.topLeftCorner<3, 3>() * T).colwise() + M.topRightCorner<3, 1>();
  const double diag = (S.rowwise().maxCoeff() - S.rowwise().minCoeff()).norm();
  a.score = std::sqrt((A - S).colwise().squaredNorm().mean()) / diag;
  return a;
}

/*!
\brief computes the least-squares similarity that maps the target points of located feature
pairs onto their source points (`align_point_pairs()`).
\tparam TriangleMesh the mesh type of the pairs
\param pairs the pairs (from `locate_feature_pairs()`)
\return the alignment with method `Alignment_method::feature_pairs`
\throws Cross_parameterization_error as `align_point_pairs()`
*/
template <class TriangleMesh>
Alignment align_with_feature_pairs(const std::vector<Located_feature_pair<TriangleMesh>>& pairs)
{
  using Point = typename Located_feature_pair<TriangleMesh>::Point;
  std::vector<Point> t, s;
  for(const auto& p : pairs) {
    t.push_back(p.target_point);
    s.push_back(p.source_point);
  }
  return align_point_pairs(t, s);
}

/*!
\brief aligns a target mesh onto a source mesh automatically: the best of the 24 axis-aligned
rotations, scored by shape overlap and surface distance.

For every proper rotation `R` of the cube group the target is mapped by `p -> s R (p - c_t) + c_s`,
where `c_s`, `c_t` are the volume centroids and `s = (V_s / V_t)^(1/3)` the ratio of the
enclosed volumes (default; or the bounding-box centres and diagonals, see
`Automatic_alignment_options::normalization`). Both normalizations are invariant under the
axis-aligned rotations, so both solids are voxelized once, on one grid of `grid_resolution`^3
cells symmetric under the 24 rotations, and every candidate is scored on the same cells.
The score is the volume of the intersection over the volume of the union of the two solids,
after the translation of each candidate is improved by whole cells (`refine_translation`); the
inside test uses winding numbers (a vote over the three axis directions), so local
self-intersections do not matter. Principal axes are deliberately not used: they are unstable on
these shapes (the camel's lie at 45 degrees in its y-z plane). The scale and the inside tests are
relative to each mesh's own size: the result does not depend on the units (tested at 1e-8 and 1e8).
The symmetric Chamfer-like distance of the two surfaces (area-weighted mean distance of face
centroids to the other surface, both ways, each candidate with its refined translation) is
computed for every candidate too, and the distance of their volume profiles along the three
axes (`Alignment_candidate::profile`). By default (`Alignment_criterion::chamfer_then_profile`)
the candidates within `profile_window` of the smallest Chamfer-like distance are compared by their
profiles: the Chamfer-like distance does not tell a heavy end from a thin one (spot's head from
blub's tail), the profiles do. `Alignment_criterion::chamfer` picks the smallest Chamfer-like
distance, `Alignment_criterion::overlap` the largest overlap. The scores of all 24 candidates
are returned; ties keep the first candidate. \tparam TriangleMesh a model of `FaceListGraph` with an
internal vertex point map, closed \param source the source mesh \param target the target mesh \param
options the grid resolution \return the alignment with method `Alignment_method::automatic` \throws
Cross_parameterization_error with code `empty_mesh` when a mesh has no face or encloses no volume
*/
template <class TriangleMesh>
Alignment
align_automatically(const TriangleMesh& source, const TriangleMesh& target,
                    const Automatic_alignment_options& options = Automatic_alignment_options())
{
  using Code = Cross_parameterization_error_code;
  const internal::Indexed_triangles ms = internal::copy_triangles(source);
  const internal::Indexed_triangles mt = internal::copy_triangles(target);
  const internal::Volume_moments vs = internal::volume_moments(ms),
                                 vt = internal::volume_moments(mt);
  auto check = [](const internal::Indexed_triangles& m, const internal::Volume_moments& v,
                  const char* which) {
    const std::array<double, 6> b = m.bbox();
    const double d = std::max({b[3] - b[0], b[4] - b[1], b[5] - b[2]});
    if(m.triangles.empty() || !(std::abs(v.volume) > 1e-9 * d * d * d))
      throw Cross_parameterization_error(Code::empty_mesh, std::string("the ") + which + " mesh");
  };
  check(ms, vs, "source");
  check(mt, vt, "target");
  // centre and size of each mesh: both are invariant under the axis-aligned rotations (a rotated
  // bounding box is the rotated bounding box), so one grid serves all 24 candidates
  internal::Point3d cs = vs.centroid, ct = vt.centroid;
  double rs = std::cbrt(std::abs(vs.volume)), rt = std::cbrt(std::abs(vt.volume));
  if(options.normalization == Alignment_normalization::bounding_box) {
    auto centre_and_diagonal = [](const internal::Indexed_triangles& m, internal::Point3d& c,
                                  double& r) {
      const std::array<double, 6> b = m.bbox();
      r = 0;
      for(int k = 0; k < 3; ++k) {
        c[k] = 0.5 * (b[k] + b[k + 3]);
        r += (b[k + 3] - b[k]) * (b[k + 3] - b[k]);
      }
      r = std::sqrt(r);
    };
    centre_and_diagonal(ms, cs, rs);
    centre_and_diagonal(mt, ct, rt);
  }
  const internal::Triangle_soup ss = internal::normalized_soup(ms, cs, rs);
  const internal::Triangle_soup st = internal::normalized_soup(mt, ct, rt);
  const int N = std::max(8, options.grid_resolution);
  const double L =
      1.02 * std::max(internal::max_abs_coordinate(ss), internal::max_abs_coordinate(st));
  const std::vector<float> os = internal::symmetric_occupancy(ss, L, N, vs.volume > 0 ? 1 : -1);
  const std::vector<float> ot = internal::symmetric_occupancy(st, L, N, vt.volume > 0 ? 1 : -1);
  Alignment a;
  a.method = Alignment_method::automatic;
  a.scale = rs / rt;
  const double sum_s = internal::total(os), sum_t = internal::total(ot);
  const double cell = 2 * L / N * rs; // one grid cell in source units
  const internal::Chamfer_surface chs(ms, options.chamfer_samples),
      cht(mt, options.chamfer_samples);
  const std::array<double, 6> bs = ms.bbox();
  const double source_diagonal =
      std::sqrt((bs[3] - bs[0]) * (bs[3] - bs[0]) + (bs[4] - bs[1]) * (bs[4] - bs[1]) +
                (bs[5] - bs[2]) * (bs[5] - bs[2]));
  const bool by_overlap = options.criterion == Alignment_criterion::overlap;
  // Distributions of enclosed volume along the three grid axes (normalized to sum 1); a rotated
  // target's profile along source axis r is its profile along the axis R maps there, reversed
  // when the sign is negative (the grid is symmetric about the centroid).
  const std::array<std::vector<double>, 3> ps = internal::axis_profiles(os, N),
                                           pt = internal::axis_profiles(ot, N);
  const double profile_cell = 2 * L / N;
  double best = 0;
  for(const Axis_aligned_rotation& R : axis_aligned_rotations()) {
    Alignment_candidate c;
    c.rotation = R;
    std::array<int, 3> shift{{0, 0, 0}};
    c.score = options.refine_translation
                  ? internal::best_shift_overlap(os, sum_s, ot, sum_t, N, R, N / 8, shift)
                  : internal::rotated_overlap(os, sum_s, ot, sum_t, N, R);
    std::array<double, 9> Rd;
    for(int i = 0; i < 9; ++i)
      Rd[i] = R[i];
    std::array<double, 3> t;
    for(int r = 0; r < 3; ++r)
      t[r] = cs[r] + shift[r] * cell -
             a.scale * (Rd[3 * r] * ct[0] + Rd[3 * r + 1] * ct[1] + Rd[3 * r + 2] * ct[2]);
    c.matrix = similarity_matrix(a.scale, Rd, t);
    // target samples mapped into the source frame, source samples mapped into the target frame
    // (distances there scaled back to source units)
    c.chamfer = 0.5 *
                (cht.mean_distance_to(chs, c.matrix) +
                 a.scale * chs.mean_distance_to(cht, inverse_transform(c.matrix))) /
                source_diagonal;
    c.profile = internal::rotated_profile_distance(ps, pt, R) * profile_cell;
    const double value = by_overlap ? c.score : c.chamfer;
    if(a.candidates.empty() || (by_overlap ? value > best : value < best)) {
      best = value;
      a.chosen = a.candidates.size();
    }
    a.candidates.push_back(c);
  }
  if(options.criterion == Alignment_criterion::chamfer_then_profile) {
    // the Chamfer-like distance picks the candidates that fit the surfaces about as well (it
    // cannot tell a cow's head from a fish's tail, the profiles can), the profile decides
    const double window = a.candidates[a.chosen].chamfer * std::max(1.0, options.profile_window);
    double least = std::numeric_limits<double>::infinity();
    for(const Alignment_candidate& c : a.candidates)
      if(c.chamfer <= window)
        least = std::min(least, c.profile);
    std::size_t pick = a.chosen;
    bool found = false;
    for(std::size_t k = 0; k < a.candidates.size(); ++k) {
      const Alignment_candidate& c = a.candidates[k];
      if(c.chamfer <= window && c.profile <= least * (1 + std::max(0.0, options.profile_tie)) &&
         (!found || c.chamfer < a.candidates[pick].chamfer)) {
        pick = k;
        found = true;
      }
    }
    a.chosen = pick;
    best = a.candidates[pick].profile;
  }
  a.matrix = a.candidates[a.chosen].matrix;
  a.score = best;
  return a;
}

/// Options of `align_meshes()`: which alignment to use, and the automatic alignment's options.
struct Alignment_options
{
  /// a user transform, target to source; when set it wins over feature pairs and the automatic
  /// route
  std::optional<Affine_matrix> user_matrix;
  /// when false and there are no feature pairs and no user matrix, the identity is used
  bool automatic = true;
  Automatic_alignment_options automatic_options; ///< options of `align_automatically()`
};

/*!
\brief aligns a target mesh onto a source mesh by the first route that applies: the user
matrix, else the feature pairs (at least 3), else the automatic alignment (or the identity when
`options.automatic` is false).
\tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map, closed
\param source the source mesh
\param target the target mesh
\param pairs located feature pairs (may be empty)
\param options the route and its options
\return the alignment
\throws Cross_parameterization_error as `user_alignment()`, `align_with_feature_pairs()` (also
        for 1 or 2 pairs: too few for a similarity) or `align_automatically()`
*/
template <class TriangleMesh>
Alignment align_meshes(const TriangleMesh& source, const TriangleMesh& target,
                       const std::vector<Located_feature_pair<TriangleMesh>>& pairs,
                       const Alignment_options& options = Alignment_options())
{
  if(options.user_matrix)
    return user_alignment(*options.user_matrix);
  if(!pairs.empty())
    return align_with_feature_pairs(pairs);
  if(options.automatic)
    return align_automatically(source, target, options.automatic_options);
  return Alignment();
}

/*!
\brief applies an affine matrix to every vertex of a mesh (e.g. the target, with an alignment
matrix, to bring it into the source's frame).
\tparam PolygonMesh a model of `VertexListGraph` with an internal, writable vertex point map
\param mesh the mesh, changed in place
\param m the matrix, row-major
*/
template <class PolygonMesh> void transform_mesh(PolygonMesh& mesh, const Affine_matrix& m)
{
  auto vpm = get(CGAL::vertex_point, mesh);
  using Point = typename boost::property_traits<decltype(vpm)>::value_type;
  for(auto v : vertices(mesh)) {
    const Point& p = get(vpm, v);
    const std::array<double, 3> q = transform_point(
        m, {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}});
    put(vpm, v, Point(q[0], q[1], q[2]));
  }
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_ALIGNMENT_H
