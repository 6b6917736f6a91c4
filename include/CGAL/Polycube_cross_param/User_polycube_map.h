// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Mapping a mesh onto a polycube given by the user (issue 5 item 1, issue 6 item 3): the polycube
// is placed in the mesh's frame, its surface is triangulated and labelled by its planes, the mesh
// is given a labeling with exactly the polycube's chart structure (the pairing of
// Pair_polycube.h, with the polycube as the source), the polycube map of that labeling is
// computed, and its images are moved onto the user's plane coordinates and certified again.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_USER_POLYCUBE_MAP_H
#define CGAL_POLYCUBE_CROSS_PARAM_USER_POLYCUBE_MAP_H

#include <CGAL/Polycube_cross_param/Distortion_metrics.h>
#include <CGAL/Polycube_cross_param/Error.h>
#include <CGAL/Polycube_cross_param/Pair_polycube.h>
#include <CGAL/Polycube_cross_param/Polycube.h>
#include <CGAL/Polycube_cross_param/Polycube_fitting.h>
#include <CGAL/Polycube_cross_param/Polycube_labeling.h>
#include <CGAL/Polycube_cross_param/Polycube_map.h>
#include <CGAL/Polycube_cross_param/Polycube_map_certificate.h>
#include <CGAL/Polycube_cross_param/Polycube_surface.h>
#include <CGAL/Polycube_cross_param/internal/Pair_polycube/chart_embedding.h>
#include <CGAL/Polycube_cross_param/internal/Pair_polycube/pairing.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief The error codes of mapping a mesh onto a user polycube.
*/
enum class User_polycube_error_code : int {
  genus_mismatch = 1,           ///< the polycube and the mesh have different genera (bad input)
  plane_not_a_disk = 2,         ///< a plane of the polycube is not a disk: no labeling can have it as a chart (bad input)
  invalid_polycube_labeling = 3, ///< the labeling of the polycube's planes fails the labeling check (bad input)
  structure_not_reached = 4,    ///< no labeling of the mesh with the polycube's chart structure was found (method failed)
  empty_mesh = 5                ///< the mesh has no face or is not a closed triangle mesh (bad input)
};

/*!
\brief returns the message of an error code of `map_onto_user_polycube()`.
\param code the code
\return a one-line description
*/
inline std::string user_polycube_error_message(User_polycube_error_code code)
{
  switch(code) {
  case User_polycube_error_code::genus_mismatch:
    return "the polycube and the mesh have different genera: no bijective map exists";
  case User_polycube_error_code::plane_not_a_disk:
    return "a plane of the polycube is not a disk, so it cannot be one chart of a labeling";
  case User_polycube_error_code::invalid_polycube_labeling:
    return "the labeling of the polycube by its planes is not a valid polycube labeling";
  case User_polycube_error_code::structure_not_reached:
    return "the mesh could not be given a labeling with the polycube's chart structure";
  case User_polycube_error_code::empty_mesh:
    return "the mesh is empty or not a closed triangle mesh";
  }
  return "unknown user polycube error";
}

/*!
\brief Exception thrown when a mesh cannot be mapped onto a user polycube.
*/
class User_polycube_error : public Error
{
public:
  /*!
  \brief constructs the exception.
  \param code what went wrong
  \param detail where, with counts and an example element
  */
  User_polycube_error(User_polycube_error_code code, const std::string& detail)
      : Error(code == User_polycube_error_code::structure_not_reached ? Failure_kind::method_failed
                                                                       : Failure_kind::bad_input,
              user_polycube_error_message(code) + ": " + detail),
        code_(code)
  {}

  /// \return the error code.
  User_polycube_error_code code() const noexcept { return code_; }

private:
  User_polycube_error_code code_;
};

/*!
\brief How a user polycube is placed in the mesh's frame before its geometry becomes the target of the map.
*/
enum class Polycube_placement : int {
  /// The grid lines are mapped affinely, axis by axis, from the voxels' extent onto the mesh's
  /// bounding box (the file's proportions between grid lines kept; default).
  bounding_box = 0,
  /// The voxels are fitted to the mesh by `fit_polycube()` (grid lines moved to hug the mesh).
  fitted = 1,
  /// The file's coordinates are used as they are (the polycube is already in the mesh's frame).
  as_given = 2
};

/*!
\brief returns the name of a placement ("bounding_box", "fitted", "as_given").
\param p the placement
\return its name
*/
inline const char* to_string(Polycube_placement p)
{
  switch(p) {
  case Polycube_placement::bounding_box:
    return "bounding_box";
  case Polycube_placement::fitted:
    return "fitted";
  case Polycube_placement::as_given:
    return "as_given";
  }
  return "?";
}

namespace internal {
namespace user_polycube {
inline Pair_polycube_options default_pairing()
{
  Pair_polycube_options o;
  o.distance_scale = 0.05;
  o.normal_weight = 1.0;
  o.neighbours = 64;
  // The triangulated polycube fits its normals exactly: the normal fit of the pairing would run
  // on every mesh; the shipped polycubes are measured without it.
  o.normal_fit_rounds = 0;
  return o;
}
} // namespace user_polycube
} // namespace internal

/*!
\brief Options of `label_mesh_from_polycube()` and `map_onto_user_polycube()`, with their defaults.

The polycube must have the mesh's orientation (its X, Y, Z are the mesh's); position and scale
are free (the labeling transfer maps the polycube's bounding box onto the mesh's).
*/
struct User_polycube_options
{
  /// How the polycube is placed in the mesh's frame (its placed grid lines are the target geometry).
  Polycube_placement placement = Polycube_placement::bounding_box;
  /// Options of `fit_polycube()` for `Polycube_placement::fitted`.
  Polycube_fitting_options fitting;
  /// Number of triangles the polycube surface is cut into for the labeling transfer, as a multiple
  /// of the mesh's face count (every grid cell is subdivided uniformly, so shared edges match);
  /// clamped to [`minimum_samples`, `maximum_samples`]. 0.5 with 64 `neighbours` halves the
  /// transfer's time against 1 and 200 (measured on camel_horse.polycube: camel 25 -> 8 s, horse
  /// 63 -> 34 s under load, both reaching the structure with the nearest-chart transfer).
  double samples_per_mesh_face = 0.5;
  std::size_t minimum_samples = 4000;   ///< lower bound of the number of polycube triangles
  std::size_t maximum_samples = 120000; ///< upper bound of the number of polycube triangles
  /// Options of the labeling transfer (those of `pair_target_labeling()`; `source_labeling` is not
  /// used), with other defaults than for a pair of meshes, since a polycube is far from the mesh:
  /// `distance_scale` 0.05, `normal_weight` 1, `neighbours` 64 (200 before the shrink-wrap, measured on the generated animal);
  /// the deformation options (`deformation_iterations` 10) shrink-wrap the subdivided polycube
  /// onto the mesh before the transfer.
  Pair_polycube_options pairing = internal::user_polycube::default_pairing();
  /// Options of the polycube map.
  Polycube_map_options map;
  /// Whether `map_onto_user_polycube()` computes the map directly on the placed polycube's plane
  /// coordinates (`Polycube_map_options::imposed_plane_coordinates` filled from the plane of every
  /// face, so that the embedding and the relaxation happen on the user's geometry). When that map
  /// cannot be built or is not certified, the map on the mesh's own coordinates is computed and
  /// moved afterwards (`impose_plane_coordinates()`). False: only the latter route.
  bool impose_in_map = true;
};

/*!
\brief A mesh labeling with the chart structure of a user polycube, as computed by `label_mesh_from_polycube()`.
*/
struct User_polycube_labeling
{
  /// The polycube placed in the mesh's frame (`User_polycube_options::placement`).
  Polycube placed_polycube;
  /// For every plane of `Polycube_surface(placed_polycube)` (index of `planes()`): its normal
  /// axis, sign and coordinate along the axis.
  std::vector<Polycube_chart_plane> planes;
  /// The labeling of the mesh (0..5 per face, face index order), valid and with the polycube's structure.
  std::vector<int> labels;
  /// For every mesh face, the polycube plane its chart corresponds to.
  std::vector<std::size_t> plane_of_face;
  /// The pairing of the triangulated polycube (source) with the mesh (target).
  Pair_labelings pairing;
  std::size_t polycube_triangles = 0; ///< triangles of the subdivided polycube surface used as source
  std::size_t polycube_corners = 0;   ///< corners of the polycube (its labeling's corners)
  double seconds_placement = 0;       ///< time of the placement (fitting)
  double seconds_labeling = 0;        ///< time of the triangulation, the checks and the pairing
};

namespace internal {
namespace user_polycube {

// The polycube surface cut into triangles: every grid cell along every axis subdivided into
// n[a][i] equal parts (so squarelets sharing an edge share its subdivision), every sub-square into
// two triangles, outward oriented; the plane of every triangle.
struct Triangulated_polycube
{
  Surface_mesh<Exact_predicates_inexact_constructions_kernel::Point_3> mesh;
  std::vector<int> labels;
  std::vector<std::size_t> plane_of_face;
};

inline Triangulated_polycube triangulate(const Polycube_surface<>& s, std::size_t target_triangles)
{
  using Point = Exact_predicates_inexact_constructions_kernel::Point_3;
  const Polycube& p = s.polycube();
  double area = 0;
  for(auto f : s.mesh().faces()) {
    const int a = s.normal_axis_map()[f];
    const Cell g = s.lower_grid_vertex(f);
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    area += (p.grid_line(u, g[u] + 1) - p.grid_line(u, g[u])) * (p.grid_line(v, g[v] + 1) - p.grid_line(v, g[v]));
  }
  const double h = std::sqrt(2.0 * area / double((std::max<std::size_t>)(target_triangles, 1)));
  std::array<std::vector<int>, 3> n;       // subdivisions of every cell
  std::array<std::vector<int>, 3> offset;  // index of the first sub-line of every grid line
  std::array<std::vector<double>, 3> sub;  // sub-line coordinates
  for(int a = 0; a < 3; ++a) {
    const std::vector<double>& L = p.grid_lines(a);
    offset[a].push_back(0);
    sub[a].push_back(L[0]);
    for(std::size_t i = 0; i + 1 < L.size(); ++i) {
      const double w = L[i + 1] - L[i];
      const int k = (std::max)(1, (std::min)(256, int(std::ceil(w / h))));
      n[a].push_back(k);
      for(int j = 1; j <= k; ++j)
        sub[a].push_back(j == k ? L[i + 1] : L[i] + w * double(j) / double(k));
      offset[a].push_back(offset[a].back() + k);
    }
  }
  Triangulated_polycube t;
  std::map<std::array<int, 3>, Surface_mesh<Point>::Vertex_index> vertex;
  auto vertex_at = [&](const std::array<int, 3>& key) {
    auto it = vertex.find(key);
    if(it != vertex.end())
      return it->second;
    const auto v = t.mesh.add_vertex(Point(sub[0][std::size_t(key[0])], sub[1][std::size_t(key[1])], sub[2][std::size_t(key[2])]));
    vertex.emplace(key, v);
    return v;
  };
  for(auto f : s.mesh().faces()) {
    const int a = s.normal_axis_map()[f], sign = s.normal_sign_map()[f];
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    const Cell g = s.lower_grid_vertex(f);
    const int label = 2 * a + (sign > 0 ? 0 : 1);
    const std::size_t plane = s.plane_map()[f];
    const int nu = n[u][std::size_t(g[u])], nv = n[v][std::size_t(g[v])];
    for(int i = 0; i < nu; ++i)
      for(int j = 0; j < nv; ++j) {
        std::array<std::array<int, 3>, 4> q;
        for(int c = 0; c < 4; ++c) {
          q[std::size_t(c)][std::size_t(a)] = offset[a][std::size_t(g[a])];
          q[std::size_t(c)][std::size_t(u)] = offset[u][std::size_t(g[u])] + i + ((c == 1 || c == 2) ? 1 : 0);
          q[std::size_t(c)][std::size_t(v)] = offset[v][std::size_t(g[v])] + j + ((c >= 2) ? 1 : 0);
        }
        // (u, v) is counterclockwise seen from +a (e_u x e_v = e_a).
        std::array<Surface_mesh<Point>::Vertex_index, 4> w;
        for(int c = 0; c < 4; ++c)
          w[std::size_t(c)] = vertex_at(q[std::size_t(c)]);
        if(sign < 0)
          std::swap(w[1], w[3]);
        t.mesh.add_face(w[0], w[1], w[2]);
        t.mesh.add_face(w[0], w[2], w[3]);
        for(int r = 0; r < 2; ++r) {
          t.labels.push_back(label);
          t.plane_of_face.push_back(plane);
        }
      }
  }
  return t;
}

// Places the polycube in the mesh's frame.
template <class TriangleMesh>
Polycube place(const Polycube& polycube, const TriangleMesh& tm, const User_polycube_options& options)
{
  if(options.placement == Polycube_placement::as_given)
    return polycube;
  if(options.placement == Polycube_placement::fitted)
    return fit_polycube(polycube, tm, options.fitting);
  std::array<double, 3> lo, hi;
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  for(auto v : vertices(tm)) {
    const auto& q = get(CGAL::vertex_point, tm, v);
    const std::array<double, 3> c{{CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())}};
    for(int a = 0; a < 3; ++a) {
      lo[std::size_t(a)] = (std::min)(lo[std::size_t(a)], c[std::size_t(a)]);
      hi[std::size_t(a)] = (std::max)(hi[std::size_t(a)], c[std::size_t(a)]);
    }
  }
  Polycube r = polycube;
  std::array<int, 3> vlo{{polycube.number_of_cells(0), polycube.number_of_cells(1), polycube.number_of_cells(2)}};
  std::array<int, 3> vhi{{0, 0, 0}};
  for(const Cell& c : polycube.voxels())
    for(int a = 0; a < 3; ++a) {
      vlo[std::size_t(a)] = (std::min)(vlo[std::size_t(a)], c[std::size_t(a)]);
      vhi[std::size_t(a)] = (std::max)(vhi[std::size_t(a)], c[std::size_t(a)] + 1);
    }
  for(int a = 0; a < 3; ++a) {
    const std::vector<double>& L = polycube.grid_lines(a);
    const double p0 = L[std::size_t(vlo[std::size_t(a)])], p1 = L[std::size_t(vhi[std::size_t(a)])];
    double m0 = lo[std::size_t(a)], m1 = hi[std::size_t(a)];
    if(!(m1 > m0)) { // a flat mesh along this axis: keep a positive extent
      m0 -= 0.5;
      m1 += 0.5;
    }
    const double s = (m1 - m0) / (p1 - p0);
    std::vector<double> M(L.size());
    for(std::size_t i = 0; i < L.size(); ++i)
      M[i] = m0 + (L[i] - p0) * s;
    for(std::size_t i = 1; i < M.size(); ++i) // rounding must not break the strict order
      if(!(M[i] > M[i - 1]))
        M[i] = std::nextafter(M[i - 1], std::numeric_limits<double>::infinity());
    r.set_grid_lines(a, M);
  }
  return r;
}

} // namespace user_polycube
} // namespace internal

/*!
\brief computes a labeling of a mesh with exactly the chart structure of a user polycube.

The polycube is placed in the mesh's frame (`User_polycube_options::placement`); its surface
(`Polycube_surface`) is cut into about `samples_per_mesh_face` times the mesh's face count of
triangles, each labelled with the direction of its squarelet's outward normal, so that its charts
are the polycube's planes. That labeling must be valid (every plane a disk: a plane with a hole,
e.g. the bottom of a box with a leg under its middle, cannot be a chart; make the part flush with
a side instead). The triangulated polycube is mapped onto the mesh's bounding box and
shrink-wrapped onto the mesh (the pairing's non-rigid deformation,
`Pair_polycube_options::deformation_iterations` of `User_polycube_options::pairing`; 0 keeps the
bounding-box map), so that thin parts (legs, a neck) lie on their boxes. `pair_target_labeling()`'s
machinery then labels the mesh by the polycube's chart ids (nearest chart, then Potts graph cuts,
with the chart-aware repair), and the result is accepted only when `compare_chart_structures()`
finds the same structure. A polycube grid vertex shared by more than three planes is a corner a
transferred labeling rarely reproduces (it splits into two corners of three charts): hand-made
polycubes should avoid them (see `data/polycubes/camel_horse.polycube`).
\tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
\param tm the closed triangle mesh
\param polycube a valid polycube, with the mesh's orientation
\param options the options
\return the labeling, the placed polycube and the plane of every mesh face; when no attempt
reaches the polycube's structure, `pairing.shared` is false and `labels` is the best attempt
(see `structure_problem()`)
\throws User_polycube_error `empty_mesh`, `genus_mismatch`, `plane_not_a_disk` or
`invalid_polycube_labeling` (bad input)
\throws Polycube_error when the polycube is not valid
*/
template <class TriangleMesh>
User_polycube_labeling label_mesh_from_polycube(const TriangleMesh& tm, const Polycube& polycube,
                                                const User_polycube_options& options = User_polycube_options())
{
  namespace il = internal::labeling;
  namespace ipp = internal::pair_polycube;
  using Clock = std::chrono::steady_clock;
  polycube.validate();
  if(num_faces(tm) == 0 || !CGAL::is_triangle_mesh(tm) || !CGAL::is_closed(tm))
    throw User_polycube_error(User_polycube_error_code::empty_mesh,
                              std::to_string(num_faces(tm)) + " faces" +
                                  (num_faces(tm) > 0 && !CGAL::is_closed(tm) ? ", with a border" : ""));
  const long euler = long(num_vertices(tm)) - long(num_edges(tm)) + long(num_faces(tm));
  const int mesh_genus = int((2 - euler) / 2);
  if(polycube.genus() != mesh_genus || euler % 2 != 0)
    throw User_polycube_error(User_polycube_error_code::genus_mismatch,
                              "the polycube has genus " + std::to_string(polycube.genus()) + ", the mesh " +
                                  std::to_string(mesh_genus) + " (Euler characteristic " + std::to_string(euler) + ")");
  User_polycube_labeling r;
  auto t0 = Clock::now();
  r.placed_polycube = internal::user_polycube::place(polycube, tm, options);
  r.seconds_placement = std::chrono::duration<double>(Clock::now() - t0).count();
  t0 = Clock::now();
  const Polycube_surface<> surface(r.placed_polycube);
  for(const auto& pl : surface.planes()) {
    Polycube_chart_plane c;
    c.axis = pl.axis;
    c.sign = pl.sign;
    c.coordinate = r.placed_polycube.grid_line(pl.axis, pl.level);
    r.planes.push_back(c);
  }
  const double wanted = options.samples_per_mesh_face * double(num_faces(tm));
  const std::size_t target = std::size_t(std::clamp(wanted, double(options.minimum_samples), double(options.maximum_samples)));
  const internal::user_polycube::Triangulated_polycube tp = internal::user_polycube::triangulate(surface, target);
  r.polycube_triangles = num_faces(tp.mesh);
  const il::Face_graph gs = il::make_face_graph(tp.mesh, parameters::default_values());
  const il::Chart_structure ss = il::analyse_charts(gs, tp.labels);
  const Labeling_check sc = il::check(gs, tp.labels);
  // Source chart -> plane (a chart is one plane: coplanar squarelets of one normal that share an edge).
  std::vector<std::size_t> chart_plane(ss.charts.size(), il::no_index);
  for(std::size_t f = 0; f < tp.plane_of_face.size(); ++f)
    chart_plane[ss.chart_of_face[f]] = tp.plane_of_face[f];
  auto describe_plane = [&](std::size_t pl) {
    const Polycube_chart_plane& c = r.planes[pl];
    return "plane " + std::to_string(pl) + " (" + label_name(2 * c.axis + (c.sign > 0 ? 0 : 1)) + " at " +
           Polycube::axis_name(c.axis) + " = " + std::to_string(c.coordinate) + ", " +
           std::to_string(surface.planes()[pl].squarelets.size()) + " squarelets)";
  };
  for(std::size_t c = 0; c < ss.charts.size(); ++c)
    if(!ss.charts[c].disk())
      throw User_polycube_error(User_polycube_error_code::plane_not_a_disk,
                                describe_plane(chart_plane[c]) + " has " + std::to_string(ss.charts[c].loops.size()) +
                                    " boundary loops");
  if(!sc.valid())
    throw User_polycube_error(User_polycube_error_code::invalid_polycube_labeling,
                              sc.summary() + "; first: " + sc.violations.front().message);
  r.polycube_corners = ss.corners.size();
  // The mesh labelled by the polycube's chart ids.
  const il::Face_graph gt = il::make_face_graph(tm, parameters::default_values());
  ipp::Pairing_parameters pp;
  pp.distance_scale = options.pairing.distance_scale;
  pp.normal_weight = options.pairing.normal_weight;
  pp.neighbours = options.pairing.neighbours;
  pp.smoothness = options.pairing.smoothness;
  pp.max_repair_rounds = options.pairing.max_repair_rounds;
  pp.nearest = options.pairing.nearest_first;
  // The polycube fits its own normals exactly (misfit 0), so every mesh fits worse: the first
  // attempt with the polycube's structure is taken, as before the misfit comparison of the
  // pairing (the shipped polycubes are measured that way).
  pp.nearest_with_normals = false;
  pp.structured_attempts = 1;
  pp.misfit_tolerance = std::numeric_limits<double>::infinity();
  // The subdivided polycube is shrink-wrapped onto the mesh (non-rigid ICP) before the chart ids
  // are carried: a box is far from a thin slanted leg, and raw nearest points then give a leg's
  // faces to the long walls of the body.
  pp.deformation.iterations = options.pairing.deformation_iterations;
  pp.deformation.stiffness_start = options.pairing.deformation_stiffness_start;
  pp.deformation.stiffness_end = options.pairing.deformation_stiffness_end;
  ipp::Pairing_result pr = ipp::pair_labeling(gs, ss, gt, pp);
  Pair_labelings& pl = r.pairing;
  pl.source_labels = tp.labels;
  pl.source_chart_of_face = ss.chart_of_face;
  pl.source_check = sc;
  pl.target_chart_of_face = std::move(pr.chart_id);
  pl.target_labels = std::move(pr.labels);
  pl.route = pr.route;
  pl.attempts = pr.attempts;
  pl.attempt_messages = pr.messages;
  if(pl.target_labels.size() != num_faces(tm))
    throw User_polycube_error(User_polycube_error_code::structure_not_reached, "no attempt was made");
  pl.target_check = il::check(gt, pl.target_labels);
  const il::Chart_structure st = il::analyse_charts(gt, pl.target_labels);
  const ipp::Comparison cmp = ipp::compare(ss, st, pl.target_chart_of_face);
  pl.structure.same = cmp.same;
  pl.structure.message = cmp.message;
  pl.structure.source_charts = ss.charts.size();
  pl.structure.target_charts = st.charts.size();
  pl.structure.source_corners = ss.corners.size();
  pl.structure.target_corners = st.corners.size();
  pl.structure.target_to_source_chart = cmp.target_to_source;
  pl.shared = cmp.same && sc.valid() && pl.target_check.valid();
  r.seconds_labeling = std::chrono::duration<double>(Clock::now() - t0).count();
  pl.seconds_target = r.seconds_labeling;
  r.labels = pl.target_labels;
  r.plane_of_face.resize(num_faces(tm));
  for(std::size_t f = 0; f < r.plane_of_face.size(); ++f)
    r.plane_of_face[f] = chart_plane[pl.target_chart_of_face[f]];
  return r;
}

/*!
\brief describes why a labeling from a polycube does not have the polycube's structure.
\param l the result of `label_mesh_from_polycube()`
\return "" when `l.pairing.shared`, else the planes, corners and the best attempt's problems
*/
inline std::string structure_problem(const User_polycube_labeling& l)
{
  if(l.pairing.shared)
    return "";
  return std::to_string(l.planes.size()) + " planes, " + std::to_string(l.polycube_corners) + " corners; best attempt (" +
         l.pairing.route + "): " + l.pairing.target_check.summary() +
         (l.pairing.structure.same ? "" : "; " + l.pairing.structure.message);
}

/*!
\brief The images of a polycube map moved onto other plane coordinates, as computed by `impose_plane_coordinates()`.
*/
struct Imposed_plane_coordinates
{
  /// Whether the coordinates could be imposed (the map's planes and the wanted ones are in the
  /// same order along every axis).
  bool imposed = false;
  /// Why not ("" when `imposed`).
  std::string problem;
  /// The map with the imposed coordinates (empty when not `imposed`).
  Polycube_map_image image;
  /// How: "per-axis remap" (one increasing piecewise-linear map per axis, `breakpoints`) or
  /// "per-chart embedding" (every chart re-embedded in its polygon with the imposed coordinates).
  std::string method;
  /// Per axis, the breakpoints (map coordinate, imposed coordinate) of the monotone remap (empty
  /// for the per-chart embedding).
  std::array<std::vector<std::pair<double, double>>, 3> breakpoints;
  /// The position in space of every vertex of the map (indices of `Polycube_map_image::triangles`).
  std::vector<std::array<double, 3>> vertex_points;

  /*!
  \brief applies the per-axis remap to a point of the map's polycube (the identity when `method`
  is not "per-axis remap").
  \param p a point (x, y, z) on the polycube of the original map
  \return the point on the polycube with the imposed coordinates
  */
  std::array<double, 3> remap(const std::array<double, 3>& p) const
  {
    std::array<double, 3> r{};
    for(int a = 0; a < 3; ++a)
      r[std::size_t(a)] = remap(a, p[std::size_t(a)]);
    return r;
  }

  /*!
  \brief applies the remap of one axis to a coordinate.
  \param axis 0, 1 or 2
  \param x a coordinate along `axis` on the map's polycube
  \return the imposed coordinate (exact at the breakpoints, linear between them, extended with
  the outer slopes)
  */
  double remap(int axis, double x) const
  {
    const auto& b = breakpoints[std::size_t(axis)];
    if(b.empty())
      return x;
    if(b.size() == 1)
      return x - b[0].first + b[0].second;
    std::size_t i = std::size_t(std::lower_bound(b.begin(), b.end(), std::make_pair(x, -std::numeric_limits<double>::infinity())) - b.begin());
    if(i < b.size() && b[i].first == x)
      return b[i].second;
    if(i == 0)
      i = 1;
    if(i >= b.size())
      i = b.size() - 1;
    const auto& p = b[i - 1];
    const auto& q = b[i];
    return p.second + (x - p.first) * (q.second - p.second) / (q.first - p.first);
  }
};

namespace internal {
namespace user_polycube {

inline Imposed_plane_coordinates impose_per_axis(const Polycube_map_image& image, const std::vector<double>& wanted)
{
  Imposed_plane_coordinates r;
  if(wanted.size() != image.charts.size()) {
    r.problem = std::to_string(wanted.size()) + " coordinates for " + std::to_string(image.charts.size()) + " charts";
    return r;
  }
  for(int a = 0; a < 3; ++a) {
    std::vector<std::pair<double, double>> b;
    for(std::size_t c = 0; c < image.charts.size(); ++c)
      if(image.charts[c].axis == a)
        b.emplace_back(image.charts[c].coordinate, wanted[c]);
    std::sort(b.begin(), b.end());
    std::vector<std::pair<double, double>> u;
    for(const auto& p : b) {
      if(!u.empty() && u.back().first == p.first) {
        if(u.back().second != p.second) {
          r.problem = "two charts on the plane " + Polycube::axis_name(a) + " = " + std::to_string(p.first) +
                      " of the map should go to " + std::to_string(u.back().second) + " and " + std::to_string(p.second);
          return r;
        }
        continue;
      }
      if(!u.empty() && !(p.second > u.back().second)) {
        r.problem = "along " + Polycube::axis_name(a) + " the map's planes " + std::to_string(u.back().first) + " < " +
                    std::to_string(p.first) + " should go to " + std::to_string(u.back().second) + " and " +
                    std::to_string(p.second) + " (another order)";
        return r;
      }
      u.push_back(p);
    }
    r.breakpoints[std::size_t(a)] = std::move(u);
  }
  r.image = image;
  for(std::size_t c = 0; c < r.image.charts.size(); ++c) {
    Polycube_chart_plane& ch = r.image.charts[c];
    const auto fa = chart_frame_axes(ch.axis, ch.sign);
    ch.coordinate = wanted[c];
    for(auto& q : ch.polygon)
      q = {{r.remap(fa[0], q[0]), r.remap(fa[1], q[1])}};
  }
  for(std::size_t t = 0; t < r.image.triangles.size(); ++t) {
    const Polycube_chart_plane& ch = r.image.charts[r.image.triangle_chart[t]];
    const auto fa = chart_frame_axes(ch.axis, ch.sign);
    for(auto& q : r.image.triangle_coordinates[t])
      q = {{r.remap(fa[0], q[0]), r.remap(fa[1], q[1])}};
  }
  std::size_t nv = 0;
  for(const auto& t : r.image.triangles)
    for(std::size_t v : t)
      nv = (std::max)(nv, v + 1);
  r.vertex_points.assign(nv, {{0, 0, 0}});
  for(std::size_t t = 0; t < r.image.triangles.size(); ++t) {
    const Polycube_chart_plane& ch = r.image.charts[r.image.triangle_chart[t]];
    const auto fa = chart_frame_axes(ch.axis, ch.sign);
    for(int k = 0; k < 3; ++k) {
      auto& p = r.vertex_points[r.image.triangles[t][std::size_t(k)]];
      p[std::size_t(ch.axis)] = ch.coordinate;
      p[std::size_t(fa[0])] = r.image.triangle_coordinates[t][std::size_t(k)][0];
      p[std::size_t(fa[1])] = r.image.triangle_coordinates[t][std::size_t(k)][1];
    }
  }
  r.method = "per-axis remap";
  r.imposed = true;
  return r;
}

// Moves the interior vertices of the triangles of a chart that are not exactly positive to the
// centroid of their neighbours, a move kept only when it lowers the number of such triangles
// around the vertex; returns the number left.
inline std::size_t untangle(const Polycube_map_image& image, std::size_t chart,
                            std::unordered_map<std::size_t, std::array<double, 2>>& uv)
{
  using K = Exact_predicates_inexact_constructions_kernel;
  std::vector<std::size_t> tris;
  std::map<std::pair<std::size_t, std::size_t>, int> edges;
  for(std::size_t t = 0; t < image.triangles.size(); ++t)
    if(image.triangle_chart[t] == chart) {
      tris.push_back(t);
      for(int k = 0; k < 3; ++k) {
        const std::size_t a = image.triangles[t][std::size_t(k)], b = image.triangles[t][std::size_t((k + 1) % 3)];
        ++edges[{(std::min)(a, b), (std::max)(a, b)}];
      }
    }
  std::map<std::size_t, bool> boundary;
  for(const auto& e : edges)
    if(e.second == 1)
      boundary[e.first.first] = boundary[e.first.second] = true;
  std::map<std::size_t, std::vector<std::size_t>> around; // vertex -> its triangles
  for(std::size_t t : tris)
    for(std::size_t v : image.triangles[t])
      around[v].push_back(t);
  auto positive = [&](std::size_t t) {
    const auto& T = image.triangles[t];
    const auto &a = uv[T[0]], &b = uv[T[1]], &c = uv[T[2]];
    return CGAL::orientation(K::Point_2(a[0], a[1]), K::Point_2(b[0], b[1]), K::Point_2(c[0], c[1])) == CGAL::LEFT_TURN;
  };
  auto bad_around = [&](std::size_t v) {
    std::size_t n = 0;
    for(std::size_t t : around[v])
      n += !positive(t);
    return n;
  };
  for(int round = 0; round < 100; ++round) {
    bool moved = false;
    for(std::size_t t : tris) {
      if(positive(t))
        continue;
      for(std::size_t v : image.triangles[t]) {
        if(boundary.count(v))
          continue;
        std::set<std::size_t> nb;
        for(std::size_t u : around[v])
          for(std::size_t w : image.triangles[u])
            if(w != v)
              nb.insert(w);
        std::array<double, 2> m{{0, 0}};
        for(std::size_t w : nb) {
          m[0] += uv[w][0] / double(nb.size());
          m[1] += uv[w][1] / double(nb.size());
        }
        const std::size_t before = bad_around(v);
        const std::array<double, 2> old = uv[v];
        uv[v] = m;
        if(bad_around(v) < before)
          moved = true;
        else
          uv[v] = old;
      }
    }
    if(!moved)
      break;
  }
  std::size_t left = 0;
  for(std::size_t t : tris)
    left += !positive(t);
  return left;
}

// Every chart re-embedded (mean-value weights of its image triangles, boundary by arc length on
// the sides; Cross_map.h's chart embedding) in its polygon with the wanted coordinates: a corner
// takes, per frame axis, the wanted coordinate of a chart of that axis around its vertex.
inline Imposed_plane_coordinates impose_per_chart(const Polycube_map_image& image, const std::vector<double>& wanted)
{
  namespace ipp = internal::pair_polycube;
  Imposed_plane_coordinates r;
  std::size_t nv = 0;
  for(const auto& t : image.triangles)
    for(std::size_t v : t)
      nv = (std::max)(nv, v + 1);
  std::vector<std::vector<std::size_t>> vertex_charts(nv);
  for(std::size_t t = 0; t < image.triangles.size(); ++t)
    for(std::size_t v : image.triangles[t]) {
      auto& vc = vertex_charts[v];
      if(std::find(vc.begin(), vc.end(), image.triangle_chart[t]) == vc.end())
        vc.push_back(image.triangle_chart[t]);
    }
  const std::size_t nc = image.charts.size();
  std::vector<std::map<std::array<double, 2>, std::size_t>> corner_vertex(nc);
  for(std::size_t t = 0; t < image.triangles.size(); ++t)
    for(int k = 0; k < 3; ++k)
      corner_vertex[image.triangle_chart[t]].emplace(image.triangle_coordinates[t][std::size_t(k)],
                                                     image.triangles[t][std::size_t(k)]);
  std::vector<bool> set(nv, false);
  r.vertex_points.assign(nv, {{0, 0, 0}});
  r.image = image;
  for(std::size_t c = 0; c < nc; ++c) {
    const Polycube_chart_plane& ch = image.charts[c];
    const auto fa = chart_frame_axes(ch.axis, ch.sign);
    std::vector<ipp::P2> to;
    for(const auto& q : ch.polygon) {
      const auto it = corner_vertex[c].find(q);
      if(it == corner_vertex[c].end()) {
        r.problem = "corner of chart " + std::to_string(c) + " is not the image of a vertex";
        return r;
      }
      ipp::P2 w{{0, 0}};
      for(int j = 0; j < 2; ++j) {
        bool found = false;
        for(std::size_t d : vertex_charts[it->second])
          if(image.charts[d].axis == fa[std::size_t(j)]) {
            if(found && wanted[d] != w[std::size_t(j)]) {
              r.problem = "two charts of one axis at a corner of chart " + std::to_string(c) + " have other coordinates";
              return r;
            }
            w[std::size_t(j)] = wanted[d];
            found = true;
          }
        if(!found) {
          r.problem = "a corner of chart " + std::to_string(c) + " has no chart of axis " + Polycube::axis_name(fa[std::size_t(j)]);
          return r;
        }
      }
      to.push_back(w);
    }
    // The same side directions (a side reversed or of zero length would turn the chart inside out
    // or merge two corners).
    for(std::size_t i = 0; i < to.size(); ++i) {
      const std::size_t j = (i + 1) % to.size();
      for(int k = 0; k < 2; ++k) {
        const double a = ch.polygon[j][std::size_t(k)] - ch.polygon[i][std::size_t(k)];
        const double b = to[j][std::size_t(k)] - to[i][std::size_t(k)];
        if((a > 0) != (b > 0) || (a < 0) != (b < 0)) {
          r.problem = "side " + std::to_string(i) + " of chart " + std::to_string(c) +
                      " would have another direction (or no length) with the imposed coordinates";
          return r;
        }
      }
    }
    ipp::Chart_embedding e = ipp::embed_chart(image, c, ch.polygon, to, 0, 0);
    if(e.solved && e.bad_boundary == 0 && e.flipped > 0)
      e.flipped = untangle(image, c, e.uv);
    if(!e.one_to_one()) {
      r.problem = "chart " + std::to_string(c) + " re-embedded in its polygon with the imposed coordinates is not one-to-one (" +
                  std::to_string(e.flipped) + " triangles not positive, " + std::to_string(e.bad_boundary) +
                  " bad boundary edges)";
      return r;
    }
    for(const auto& vu : e.uv) {
      if(set[vu.first])
        continue; // one position per vertex: the first chart's (the others agree on shared sides)
      std::array<double, 3>& p = r.vertex_points[vu.first];
      p[std::size_t(ch.axis)] = wanted[c];
      p[std::size_t(fa[0])] = vu.second[0];
      p[std::size_t(fa[1])] = vu.second[1];
      set[vu.first] = true;
    }
    r.image.charts[c].coordinate = wanted[c];
    r.image.charts[c].polygon = to;
  }
  for(std::size_t t = 0; t < r.image.triangles.size(); ++t) {
    const Polycube_chart_plane& ch = r.image.charts[r.image.triangle_chart[t]];
    const auto fa = chart_frame_axes(ch.axis, ch.sign);
    for(int k = 0; k < 3; ++k) {
      const auto& p = r.vertex_points[r.image.triangles[t][std::size_t(k)]];
      r.image.triangle_coordinates[t][std::size_t(k)] = {{p[std::size_t(fa[0])], p[std::size_t(fa[1])]}};
    }
  }
  r.method = "per-chart embedding";
  r.imposed = true;
  return r;
}

} // namespace user_polycube
} // namespace internal

/*!
\brief moves the images of a polycube map onto other plane coordinates (the same structure).

First, per axis, the increasing piecewise-linear map that sends every chart's coordinate to the
wanted one: a separable, increasing map of space sends every chart plane onto its wanted plane
and keeps the structure; each image triangle keeps its vertices' images, so it stays a straight
triangle, but its orientation is not guaranteed where it spans a breakpoint. This needs the
charts of each axis in the same order as the wanted coordinates. Otherwise (e.g. two charts that
the map puts apart must share a plane) every chart is re-embedded in its polygon with the wanted
coordinates: its boundary vertices by arc length along the matched sides, its interior by
mean-value weights of its image triangles (as `compute_cross_map()` does between two polycubes),
accepted only when every chart comes out one-to-one (exact orientations). Certify the result
(`certify_polycube_map()`).
\param image the map (e.g. `Polycube_map::image()`)
\param wanted for every chart of `image`, the wanted coordinate along its axis
\return the moved map and its vertex positions, or why the coordinates cannot be imposed
*/
inline Imposed_plane_coordinates impose_plane_coordinates(const Polycube_map_image& image, const std::vector<double>& wanted)
{
  Imposed_plane_coordinates r = internal::user_polycube::impose_per_axis(image, wanted);
  if(r.imposed || wanted.size() != image.charts.size())
    return r;
  Imposed_plane_coordinates e = internal::user_polycube::impose_per_chart(image, wanted);
  if(!e.imposed)
    e.problem = r.problem + "; " + e.problem;
  return e;
}

/*!
\brief A mesh mapped onto a user polycube, as computed by `map_onto_user_polycube()`.
*/
struct User_polycube_map
{
  /// The labeling with the polycube's structure and the placed polycube.
  User_polycube_labeling labeling;
  /// The polycube map of `labeling.labels`, on the mesh's own plane coordinates.
  std::optional<Polycube_map> map;
  /// For every chart of `map->image()`, the polycube plane it lies on (index of `labeling.planes`).
  std::vector<std::size_t> chart_plane;
  /// The map moved onto the placed polycube's plane coordinates (`imposed` false when the orders
  /// differ); when `map` was computed on them (`coordinates_in_map`), the same images, with
  /// `method` "imposed in the map".
  Imposed_plane_coordinates on_polycube;
  /// Whether `map` was computed on the placed polycube's plane coordinates
  /// (`User_polycube_options::impose_in_map`) and is certified there.
  bool coordinates_in_map = false;
  /// Why the map on the placed polycube's coordinates was not used ("" when `coordinates_in_map`
  /// or when it was not tried).
  std::string in_map_problem;
  /// The certificate of `on_polycube.image` (not bijective when not imposed).
  Polycube_map_certificate certificate;
  /// Largest relative difference between the area of a chart polygon of `on_polycube.image` and
  /// the area of its polycube plane (0 up to rounding when the map lands on the user's polycube).
  double plane_area_error = 0;
  /// Whether the map lands on the placed user polycube and is certified bijective there.
  bool on_user_polycube = false;
  /// The distortion of the map onto the placed polycube (of `map` when not imposed), with the
  /// values of every face of `map->refined_mesh()`.
  Distortion_result distortion;
  double seconds_map = 0;       ///< time of the polycube map
  double seconds_imposing = 0;  ///< time of the remap and its certificate
};

/*!
\brief maps a mesh with a labeling from a user polycube onto that polycube: `compute_polycube_map()`
on the labeling with the placed polycube's plane coordinates imposed
(`User_polycube_options::impose_in_map`), else on the mesh's own coordinates followed by
`impose_plane_coordinates()`; certified again (`certify_polycube_map()`), and the distortion
measured on the placed polycube.

When neither route reaches the polycube's coordinates (the map with imposed coordinates cannot be
built or is not certified, and the mesh's own plane order differs from the polycube's), the map
stays on the mesh's plane coordinates (a polycube with the user's structure): `on_user_polycube`
is false and `distortion` and the certificate are those of `map`.
\tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
\param tm the closed triangle mesh
\param labeling the result of `label_mesh_from_polycube()` on `tm`
\param options the options (`map` is used)
\return the map and how it lands on the polycube
\throws User_polycube_error `structure_not_reached` when `labeling.pairing.shared` is false
\throws Polycube_map_error as `compute_polycube_map()`
*/
template <class TriangleMesh>
User_polycube_map map_onto_user_polycube(const TriangleMesh& tm, const User_polycube_labeling& labeling,
                                         const User_polycube_options& options = User_polycube_options())
{
  using Clock = std::chrono::steady_clock;
  if(!labeling.pairing.shared)
    throw User_polycube_error(User_polycube_error_code::structure_not_reached, structure_problem(labeling));
  User_polycube_map r;
  r.labeling = labeling;
  auto t0 = Clock::now();
  if(options.impose_in_map && options.map.imposed_plane_coordinates.empty()) {
    Polycube_map_options o = options.map;
    o.imposed_plane_coordinates.reserve(r.labeling.plane_of_face.size());
    for(std::size_t pl : r.labeling.plane_of_face)
      o.imposed_plane_coordinates.push_back(r.labeling.planes[pl].coordinate);
    try {
      r.map.emplace(tm, r.labeling.labels, o);
      if(r.map->certificate().bijective)
        r.coordinates_in_map = true;
      else {
        r.in_map_problem = "not certified: " + r.map->certificate().message;
        r.map.reset();
      }
    } catch(const Polycube_map_error& e) {
      r.in_map_problem = e.what();
      r.map.reset();
    }
  }
  if(!r.map)
    r.map.emplace(tm, r.labeling.labels, options.map);
  const Polycube_map& m = *r.map;
  r.seconds_map = std::chrono::duration<double>(Clock::now() - t0).count();
  t0 = Clock::now();
  // Chart of the map -> plane: the plane of the largest area of its faces (boundary smoothing may
  // have moved a few faces across chart boundaries).
  const Polycube_map_image& im = m.image();
  const auto& rm = m.refined_mesh();
  std::vector<std::map<std::size_t, double>> votes(im.charts.size());
  for(auto f : faces(rm)) {
    const auto h = halfedge(f, rm);
    const double area = std::sqrt(CGAL::to_double(CGAL::squared_area(rm.point(source(h, rm)), rm.point(target(h, rm)),
                                                                      rm.point(target(next(h, rm), rm)))));
    votes[m.chart(f)][r.labeling.plane_of_face[m.original_face(f)]] += area + 1e-300;
  }
  r.chart_plane.assign(im.charts.size(), 0);
  std::vector<double> wanted(im.charts.size(), 0);
  for(std::size_t c = 0; c < im.charts.size(); ++c) {
    double best = -1;
    for(const auto& v : votes[c])
      if(v.second > best) {
        best = v.second;
        r.chart_plane[c] = v.first;
      }
    wanted[c] = r.labeling.planes[r.chart_plane[c]].coordinate;
  }
  r.on_polycube = impose_plane_coordinates(im, wanted);
  if(r.coordinates_in_map && r.on_polycube.imposed)
    r.on_polycube.method = "imposed in the map";
  const Polycube_map_image& used = r.on_polycube.imposed ? r.on_polycube.image : im;
  r.certificate = r.on_polycube.imposed ? certify_polycube_map(used) : m.certificate();
  // Plane areas of the placed polycube against the chart polygons.
  if(r.on_polycube.imposed) {
    const Polycube& P = r.labeling.placed_polycube;
    const Polycube_surface<> s(P);
    std::vector<double> plane_area(s.planes().size(), 0), chart_area(s.planes().size(), 0);
    for(auto f : s.mesh().faces()) {
      const int a = s.normal_axis_map()[f];
      const Cell g = s.lower_grid_vertex(f);
      const int u = (a + 1) % 3, v = (a + 2) % 3;
      plane_area[s.plane_map()[f]] +=
          (P.grid_line(u, g[u] + 1) - P.grid_line(u, g[u])) * (P.grid_line(v, g[v] + 1) - P.grid_line(v, g[v]));
    }
    for(std::size_t c = 0; c < used.charts.size(); ++c) {
      const auto& poly = used.charts[c].polygon;
      double A = 0;
      for(std::size_t i = 0; i < poly.size(); ++i) {
        const auto& p = poly[i];
        const auto& q = poly[(i + 1) % poly.size()];
        A += p[0] * q[1] - p[1] * q[0];
      }
      chart_area[r.chart_plane[c]] += 0.5 * A;
    }
    for(std::size_t p = 0; p < plane_area.size(); ++p)
      r.plane_area_error = (std::max)(r.plane_area_error, std::abs(chart_area[p] - plane_area[p]) / plane_area[p]);
  }
  r.on_user_polycube = r.on_polycube.imposed && r.certificate.bijective && r.plane_area_error < 1e-9 &&
                       im.charts.size() == r.labeling.planes.size();
  Distortion_options dopt;
  dopt.keep_per_face = true;
  if(r.on_polycube.imposed) {
    Distortion_accumulator acc(dopt);
    for(std::size_t f = 0; f < used.triangles.size(); ++f) {
      const auto& t = used.triangles[f];
      const auto& q = used.triangle_coordinates[f];
      auto P = [&](std::size_t v) { return rm.point(Polycube_map::Mesh::Vertex_index(static_cast<Polycube_map::Mesh::size_type>(v))); };
      using P2 = Polycube_map::Kernel::Point_2;
      acc.add_planar(P(t[0]), P(t[1]), P(t[2]), P2(q[0][0], q[0][1]), P2(q[1][0], q[1][1]), P2(q[2][0], q[2][1]));
    }
    r.distortion = acc.result();
  } else
    r.distortion = m.distortion(dopt);
  r.seconds_imposing = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

/*!
\brief maps a mesh onto a user polycube (one-shot form): `label_mesh_from_polycube()`, then
`map_onto_user_polycube(const TriangleMesh&, const User_polycube_labeling&, const User_polycube_options&)`.
\tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
\param tm the closed triangle mesh
\param polycube a valid polycube, with the mesh's orientation
\param options the options
\return the map and how it lands on the polycube
\throws User_polycube_error as both functions
\throws Polycube_map_error as `compute_polycube_map()`
*/
template <class TriangleMesh>
User_polycube_map map_onto_user_polycube(const TriangleMesh& tm, const Polycube& polycube,
                                         const User_polycube_options& options = User_polycube_options())
{
  return map_onto_user_polycube(tm, label_mesh_from_polycube(tm, polycube, options), options);
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_USER_POLYCUBE_MAP_H
