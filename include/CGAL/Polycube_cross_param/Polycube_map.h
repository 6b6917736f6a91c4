// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The polycube map F: M -> P of a closed triangle mesh with a valid six-direction labeling
// (ALGORITHM.md section 3): the polycube the labeling defines, every chart cut into rectangles
// along mesh paths, a mean-value embedding of every rectangle, the bijectivity certificate, the
// distortion, and the inverse evaluation.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_MAP_H
#define CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_MAP_H

#include <CGAL/Polycube_cross_param/Distortion_metrics.h>
#include <CGAL/Polycube_cross_param/Polycube.h>
#include <CGAL/Polycube_cross_param/Polycube_labeling.h>
#include <CGAL/Polycube_cross_param/Polycube_map_certificate.h>
#include <CGAL/Polycube_cross_param/Polycube_map_error.h>
#include <CGAL/Polycube_cross_param/internal/Compatible_remeshing/projected_barycentric.h>
#include <CGAL/Polycube_cross_param/internal/Polycube_map/Map_builder.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <chrono>
#include <cstddef>
#include <ctime>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief The distortion energy the relaxation of a polycube map minimises (per unit area of the mesh,
in the singular values \f$\sigma_1 \ge \sigma_2 > 0\f$ of the Jacobian of every triangle).
*/
enum class Polycube_map_energy
{
  /// The symmetric Dirichlet energy \f$\sigma_1^2 + \sigma_2^2 + \sigma_1^{-2} + \sigma_2^{-2}\f$,
  /// which weighs angle and area distortion alike.
  symmetric_dirichlet,
  /// \f$E_{angle} + w\,E_{area}\f$ per triangle, the two terms of the distortion metrics
  /// (\f$\frac12(\sigma_1/\sigma_2 + \sigma_2/\sigma_1)\f$, the conformal or MIPS energy, and
  /// \f$\frac12(\sigma_1\sigma_2 + 1/(\sigma_1\sigma_2))\f$), with
  /// \f$w\f$ = `Polycube_map_options::area_weight`: less angle distortion for more area distortion.
  angle_and_area
};

/*!
\brief Options of the polycube map, with their defaults.
*/
struct Polycube_map_options
{
  /// Minimum length of a polycube edge, as a fraction of the mesh's bounding-box diagonal: the
  /// plane coordinates (area-weighted means of the charts' coordinates) are moved apart until
  /// every polycube edge has at least this length in the direction the mesh gives it.
  double minimum_edge_length = 0.01;
  /// Fail (`unrealizable_polycube`) when the plane coordinates do not give an embedded polycube
  /// (its voxel form is invalid or has another Euler characteristic than the mesh).
  bool require_embedded_polycube = true;
  /// Planes of one axis whose initial coordinates differ by at most this fraction of the
  /// bounding-box diagonal get the same coordinate (their area-weighted mean), before the order
  /// constraints are enforced.
  double snap_tolerance = 1e-6;
  /// Maximum number of projected-Newton iterations of the relaxation of every chart on its own
  /// (the symmetric Dirichlet energy with the polycube edges fixed, per-triangle Hessians made
  /// positive semidefinite, a line search that no triangle flips in; a chart stops when an
  /// iteration lowers its energy by less than `relaxation_tolerance` relative); 0 skips it.
  int relaxation_iterations = 100;
  /// Maximum number of projected-Newton iterations of the relaxation of the whole map that
  /// follows (the same energy, the vertices on polycube edges sliding along them when
  /// `slide_boundary` is set; stops below `global_relaxation_tolerance` relative gain); 0 skips it.
  int global_relaxation_iterations = 60;
  /// The relaxation of a chart stops after the first Newton iteration that lowers its energy by
  /// less than this fraction.
  double relaxation_tolerance = 1e-4;
  /// The relaxation of the whole map stops after the first Newton iteration that lowers its
  /// energy by less than this fraction (its iterations cost a factorisation or conjugate-gradient
  /// solves of the whole system, the most expensive part of a large map).
  double global_relaxation_tolerance = 1e-4;
  /// Passes of the stretch reweighting of the mean-value embedding of every piece of a chart,
  /// before the relaxation (Yoshizawa, Belyaev and Seidel 2004: the weight of every edge toward a
  /// vertex divided by that vertex's L2 stretch relative to the piece's mean, then solved again;
  /// a pass is kept while every triangle stays exactly positive and the largest vertex stretch
  /// falls). It spreads out the vertices that the mean-value embedding crowds into the far end of
  /// a long piece, so the relaxation of its chart needs fewer iterations; 0 keeps the plain
  /// mean-value embedding.
  int stretch_reweighting_passes = 0;
  /// Let the vertices on polycube edges slide along them in the relaxation (each between its
  /// neighbours on the edge); false keeps their arc-length positions.
  bool slide_boundary = true;
  /// Make the plane coordinates unknowns of the relaxation of the whole map too (one per plane
  /// group, shared by the corners and the vertices on the polycube edges of its charts; one
  /// plane per axis fixed), so the polycube's geometry adapts to the mesh while its structure
  /// stays; the result is kept only if every triangle is exactly positive, every chart polygon
  /// simple and counterclockwise and the voxel form valid, else the relaxation runs again with
  /// the planes fixed. Needs `slide_boundary`; ignored with `imposed_plane_coordinates`.
  bool optimize_plane_coordinates = true;
  /// The energy of the relaxation of the whole map (the relaxation of every chart on its own
  /// keeps the symmetric Dirichlet energy, whose stronger barrier clears nearly flat triangles).
  Polycube_map_energy energy = Polycube_map_energy::symmetric_dirichlet;
  /// The weight \f$w\f$ of the area term of `Polycube_map_energy::angle_and_area`.
  double area_weight = 0.5;
  /// Before the map is built, subdivide the mesh (every face into four at the midpoints of its
  /// edges, the new vertices on the input faces, the children in their parent's chart) until it
  /// has at least this many faces; the map is then defined on the subdivided mesh
  /// (`Polycube_map::refined_mesh()`). A coarse mesh gains freedom where the labeling's jagged
  /// chart boundaries are straightened onto polycube edges, the main source of its distortion.
  /// 0 (the default) keeps the input faces.
  std::size_t minimum_faces = 0;
  /// Passes of boundary smoothing of the labeling: a face with two or three neighbours of one
  /// other label takes that label, pass after pass; the result is used only if it is still a
  /// valid labeling (else fewer passes are tried, down to the input labeling). Jagged chart
  /// boundaries are the main source of distortion (a "tooth" triangle has three vertices on one
  /// straight polycube edge). 0 keeps the input labeling.
  int boundary_smoothing_passes = 3;
  /// Imposed plane coordinates: empty (the default) to take the mesh's own (area-weighted means,
  /// snapped and moved apart as above), else one value per input face in face index order, the
  /// coordinate along its label's axis of the plane its chart must lie on. Every chart of the
  /// (boundary-smoothed) labeling takes the value carried by the largest area of its faces; the
  /// charts of one plane group must agree. No snapping, no minimum edge length, no edge reversal:
  /// a polycube edge of no length, a chart polygon that is not simple or clockwise, or a group
  /// with two values throws `Polycube_map_error_code::unrealizable_polycube`; a vector of
  /// another size throws `Polycube_map_error_code::bad_labeling`.
  std::vector<double> imposed_plane_coordinates;
};

/*!
\brief A point on the polycube: its position in space and the chart (plane) it lies on.
*/
struct Polycube_map_point
{
  Exact_predicates_inexact_constructions_kernel::Point_3 point; ///< the position in space
  std::size_t chart = 0;                                        ///< a chart containing it (one of several on a polycube edge)
  Exact_predicates_inexact_constructions_kernel::Point_2 chart_point; ///< its coordinates in the frame of `chart` (`chart_frame_axes()`)
};

/*!
\brief The preimage of a point of the polycube: a face of the mesh and barycentric coordinates.
*/
struct Polycube_map_location
{
  std::size_t face = 0;                     ///< the face of the refined mesh (`Polycube_map::refined_mesh()`)
  std::array<double, 3> barycentric{{0, 0, 0}}; ///< barycentric coordinates in that face (halfedge order from `halfedge(f)`)
  std::size_t original_face = 0;            ///< the face of the input mesh containing it
  std::array<double, 3> original_barycentric{{0, 0, 0}}; ///< barycentric coordinates in the input face
  double distance = 0;                      ///< distance from the query to the polycube (0 for a point on it)
};

/*!
\brief The polycube map \f$F: M \to P\f$ of a closed triangle mesh with a valid polycube labeling.

Construction (ALGORITHM.md section 3; the choices are explained in `doc/polycube_map.md`):
0. optionally, the mesh is subdivided first (`Polycube_map_options::minimum_faces`);
1. the charts of the labeling (checked with `check_polycube_labeling()`), the corners (vertices
   where three or more charts meet) and the arcs between them; one plane coordinate per chart (the
   area-weighted mean of its faces' coordinate along its axis; charts of one axis meeting at a
   corner share it), moved apart until every polycube edge runs in the direction of the mesh with
   at least `Polycube_map_options::minimum_edge_length` (an edge is reversed where the order
   of the planes has a cycle, preferring edges whose reversal keeps the total turn of both its
   charts at 360 degrees, and where a chart's sides turn in total by another angle; a failure
   names the first cycle that could only be broken by breaking a chart); the chart polygons are
   checked (axis-aligned, simple, counterclockwise) and the voxel form is built;
2. interior chart edges joining two boundary vertices are split, then every chart polygon is cut
   into rectangles by a straight segment from every concave corner to the first side or cut it
   meets, realised on the mesh by a shortest path through interior vertices;
3. the arcs and cuts are mapped onto their segments by arc length (corners and cut ends exact);
   in every rectangle, interior edges joining two vertices of one side are split (Floater's
   condition), and the interior vertices are placed by mean-value weights (positive), solved
   with a sparse LU factorisation;
4. a chart with a triangle that is not exactly positive (the mean-value map crowds the vertices
   of a long thin patch below the floating-point resolution) is untangled with its polycube edges
   fixed: L-BFGS on the regularised energy of Garanzha et al. 2021 ("Foldover-free maps in 50
   lines of code") with a decreasing regularisation, until every triangle is exactly positive;
5. every chart is relaxed with its polycube edges fixed and its interior free (cut vertices
   included), then the whole map with the vertices on polycube edges sliding along them: projected
   Newton on the symmetric Dirichlet energy (rest shapes scaled to the polycube's area; the 4 x 4
   Hessian of every triangle with respect to its Jacobian made positive semidefinite by clamping
   its eigenvalues, a sparse LDLT factorisation per iteration, a backtracking line search that
   starts below the largest step before a triangle's area reaches zero, Smith and Schaefer 2015)
   (`Polycube_map_options::relaxation_iterations`, `Polycube_map_options::global_relaxation_iterations`,
   `Polycube_map_options::slide_boundary`); in the whole-map pass the plane coordinates are
   unknowns too (`Polycube_map_options::optimize_plane_coordinates`), the result kept only if the
   polycube is still valid, and the energy can be `Polycube_map_energy::angle_and_area`
   (`Polycube_map_options::energy`); a large system is solved by conjugate gradients
   preconditioned by the last factorisation while they converge fast; triangles found not exactly
   positive afterwards get their vertices back;
6. the result is certified by `certify_polycube_map()`.

The map is defined on `refined_mesh()`, a copy of the input with extra vertices at the midpoints
of split edges (the same mesh when nothing is split); `original_vertex()` and `original_face()`
relate it to the input. Every refined triangle lies in one chart and maps to a straight triangle
of its plane.
*/
class Polycube_map
{
public:
  /// The kernel of the results.
  using Kernel = Exact_predicates_inexact_constructions_kernel;
  /// The point type of the meshes.
  using Point_3 = Kernel::Point_3;
  /// The refined mesh.
  using Mesh = Surface_mesh<Point_3>;
  /// The vertex property map of the images.
  using Vertex_image_map = Mesh::Property_map<Mesh::Vertex_index, Polycube_map_point>;
  /// Marks an inserted vertex in `original_vertex()`.
  static constexpr std::size_t npos = internal::polycube_map::npos;

  /*!
  \brief computes the map of a mesh with a labeling.
  \tparam TriangleMesh a model of `FaceListGraph` (closed, triangles, oriented outward)
  \tparam NamedParameters a sequence of named parameters
  \param tm the mesh
  \param labels one label in 0..5 (+X, -X, +Y, -Y, +Z, -Z) per face, in face index order
  \param options the options
  \param np an optional sequence of named parameters among: `vertex_point_map`, `vertex_index_map`,
  `face_index_map`
  \throws Polycube_map_error when the input is wrong (mesh, labeling size, invalid labeling) or the
  method cannot succeed (no realisation of the polycube, no cut into rectangles); a non-bijective
  result is not an exception: see `certificate()`
  */
  template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
  Polycube_map(const TriangleMesh& tm, const std::vector<int>& labels,
               const Polycube_map_options& options = Polycube_map_options(),
               const NamedParameters& np = parameters::default_values())
      : options_(options)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    namespace ip = internal::polycube_map;
    using Clock = std::chrono::steady_clock;
    auto t0 = Clock::now();
    std::clock_t c0 = std::clock();
    auto lap = [&](const char* name) {
      const auto t1 = Clock::now();
      const std::clock_t c1 = std::clock();
      seconds_.emplace_back(name, std::chrono::duration<double>(t1 - t0).count());
      cpu_seconds_.emplace_back(name, double(c1 - c0) / CLOCKS_PER_SEC);
      t0 = t1;
      c0 = c1;
    };
    const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, tm));
    const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
    std::vector<ip::P3> points(num_vertices(tm));
    for(auto v : vertices(tm)) {
      const auto& p = get(vpm, v);
      points[get(vim, v)] = {{to_double(p.x()), to_double(p.y()), to_double(p.z())}};
    }
    std::vector<std::array<std::size_t, 3>> faces;
    faces.reserve(num_faces(tm));
    for(auto f : CGAL::faces(tm)) {
      const auto h = halfedge(f, tm);
      if(next(next(next(h, tm), tm), tm) != h)
        throw Polycube_map_error(Polycube_map_error_code::not_a_triangle_mesh,
                                 "face #" + std::to_string(faces.size()) + " is not a triangle");
      faces.push_back({{get(vim, source(h, tm)), get(vim, target(h, tm)), get(vim, target(next(h, tm), tm))}});
    }
    if(labels.size() != faces.size())
      throw Polycube_map_error(Polycube_map_error_code::bad_labeling,
                               std::to_string(labels.size()) + " labels for " + std::to_string(faces.size()) + " faces");
    Labeling_check check;
    try {
      check = check_polycube_labeling(tm, labels, np);
    } catch(const Labeling_error& e) {
      throw Polycube_map_error(Polycube_map_error_code::bad_labeling, e.what());
    }
    labeling_check_ = check;
    if(!check.valid())
      throw Polycube_map_error(Polycube_map_error_code::invalid_labeling,
                               check.summary() + "; first: " + check.violations.front().message);
    labels_ = labels;
    if(options.boundary_smoothing_passes > 0) {
      // Straighten the chart boundaries: faces with two or three neighbours of one other label
      // take that label; the smoothed labeling is used only if it is still valid.
      for(int pass = options.boundary_smoothing_passes; pass > 0; --pass) {
        std::vector<int> smoothed = ip::smooth_labels(faces, labels, pass);
        if(smoothed == labels)
          break;
        const Labeling_check sc = check_polycube_labeling(tm, smoothed, np);
        if(sc.valid()) {
          labels_ = std::move(smoothed);
          check = sc;
          break;
        }
      }
    }
    labeling_check_ = check;
    lap("labeling_check");

    ip::Builder b(std::move(points), std::move(faces), check.chart_of_face, check.chart_labels);
    if(options.energy == Polycube_map_energy::angle_and_area) {
      // Map_energy's terms are twice E_angle and E_area.
      b.energy.sd = 0;
      b.energy.mips = 1;
      b.energy.area = options.area_weight;
    }
    b.chart_tolerance = options.relaxation_tolerance;
    b.tolerance = options.global_relaxation_tolerance;
    b.stretch_passes = options.stretch_reweighting_passes;
    b.subdivide(options.minimum_faces);
    for(const Labeling_edge& e : check.edges)
      b.labeling_edges.emplace_back(e.first_vertex, e.last_vertex, e.axis, e.direction, e.free, e.chart_a, e.chart_b);
    b.imposed_face_coordinates = options.imposed_plane_coordinates;
    b.build_polycube(options.minimum_edge_length, options.snap_tolerance, options.require_embedded_polycube);
    lap("polycube");
    b.cut_charts();
    lap("cuts");
    b.embed_pieces();
    lap("embedding");
    b.repair_flips();
    lap("repair");
    b.relax(options.relaxation_iterations, options.global_relaxation_iterations, options.slide_boundary,
            options.optimize_plane_coordinates);
    b.finish();
    lap("relaxation");

    // Results.
    const ip::Work_mesh& w = b.m;
    std::vector<Mesh::Vertex_index> vs;
    for(const auto& p : w.points)
      vs.push_back(refined_.add_vertex(Point_3(p[0], p[1], p[2])));
    for(const auto& t : w.faces)
      refined_.add_face(vs[t[0]], vs[t[1]], vs[t[2]]);
    vertex_original_ = w.vertex_original;
    vertex_location_ = w.vertex_location;
    face_original_ = w.face_parent;
    face_chart_ = w.face_chart;
    for(const auto& t : w.original_face_points)
      input_face_points_.push_back({{Point_3(t[0][0], t[0][1], t[0][2]), Point_3(t[1][0], t[1][1], t[1][2]),
                                     Point_3(t[2][0], t[2][1], t[2][2])}});
    images_ = refined_.add_property_map<Mesh::Vertex_index, Polycube_map_point>("v:polycube_image").first;
    for(std::size_t v = 0; v < w.points.size(); ++v) {
      const auto& q = b.image[v];
      const std::size_t c = b.vertex_chart[v];
      const auto uv = b.frame(c, q);
      images_[Mesh::Vertex_index(static_cast<Mesh::size_type>(v))] =
          Polycube_map_point{Point_3(q[0], q[1], q[2]), c, Kernel::Point_2(uv[0], uv[1])};
    }
    original_image_.resize(num_vertices(tm));
    for(std::size_t v = 0; v < w.points.size(); ++v)
      if(w.vertex_original[v] != npos)
        original_image_[w.vertex_original[v]] = images_[Mesh::Vertex_index(static_cast<Mesh::size_type>(v))];
    out_ = b.out;
    image_ = b.make_image();
    certificate_ = certify_polycube_map(image_);
    lap("certificate");
  }

  /// \return the mesh the map is defined on (the input with the split edges).
  const Mesh& refined_mesh() const { return refined_; }

  /// \return the image of every vertex of `refined_mesh()`, as a vertex property map.
  Vertex_image_map vertex_image_map() const { return images_; }

  /*!
  \brief returns the image of a vertex of the input mesh.
  \param original_vertex a vertex index of the input mesh
  \return its point on the polycube
  */
  const Polycube_map_point& image_of_original_vertex(std::size_t original_vertex) const
  {
    return original_image_.at(original_vertex);
  }

  /*!
  \brief returns the input vertex a refined vertex is, or `npos` for an inserted one.
  \param v a vertex of `refined_mesh()`
  \return the vertex index in the input mesh, or `npos`
  */
  std::size_t original_vertex(Mesh::Vertex_index v) const { return vertex_original_.at(std::size_t(v)); }

  /*!
  \brief returns where a refined vertex lies on the input mesh.
  \param v a vertex of `refined_mesh()`
  \return an input face index and barycentric coordinates in it (vertex order of that face)
  */
  std::pair<std::size_t, std::array<double, 3>> original_location(Mesh::Vertex_index v) const
  {
    return vertex_location_.at(std::size_t(v));
  }

  /*!
  \brief returns the input face a refined face lies in.
  \param f a face of `refined_mesh()`
  \return the face index in the input mesh
  */
  std::size_t original_face(Mesh::Face_index f) const { return face_original_.at(std::size_t(f)); }

  /*!
  \brief returns the chart of a refined face.
  \param f a face of `refined_mesh()`
  \return its chart (index into `image().charts`)
  */
  std::size_t chart(Mesh::Face_index f) const { return face_chart_.at(std::size_t(f)); }

  /// \return the map as the certificate reads it (charts with planes and polygons, triangles with coordinates).
  const Polycube_map_image& image() const { return image_; }

  /// \return the bijectivity certificate of the map.
  const Polycube_map_certificate& certificate() const { return certificate_; }

  /// \return the labeling the map uses (the input one, or its boundary-smoothed version).
  const std::vector<int>& labels() const { return labels_; }

  /// \return the result of the labeling check of `labels()`.
  const Labeling_check& labeling_check() const { return labeling_check_; }

  /// \return the number of charts of the polycube.
  std::size_t number_of_charts() const { return out_.charts.size(); }
  /// \return the number of polycube corners (vertices where three or more charts meet).
  std::size_t number_of_corners() const { return out_.corners; }
  /// \return the number of polycube edges (arcs between corners).
  std::size_t number_of_edges() const { return out_.arcs; }
  /// \return the number of cuts made to divide the charts into rectangles.
  std::size_t number_of_cuts() const { return out_.cuts; }
  /// \return the number of rectangular patches.
  std::size_t number_of_patches() const { return out_.pieces; }
  /// \return the number of charts whose mean-value map had a triangle not exactly positive (untangled).
  std::size_t number_of_repaired_charts() const { return out_.repaired_charts; }
  /// \return the number of those charts still not positive everywhere after the untangling.
  std::size_t number_of_unrepaired_charts() const { return out_.unrepaired_charts; }
  /// \return the number of edges split (chords and Floater's condition).
  std::size_t number_of_split_edges() const { return out_.split_edges; }
  /// \return the genus of the polycube (from its corners, edges and charts).
  int genus() const { return int((2 - out_.euler) / 2); }
  /// \return the plane coordinate of every chart.
  std::vector<double> chart_coordinates() const
  {
    std::vector<double> r;
    for(const auto& c : out_.charts)
      r.push_back(c.coordinate);
    return r;
  }
  /// \return the voxel form of the polycube, when the plane coordinates give an embedded one.
  const std::optional<Polycube>& polycube() const { return out_.polycube; }
  /// \return why there is no voxel form ("" when there is one).
  const std::string& polycube_problem() const { return out_.polycube_problem; }
  /// \return the wall-clock seconds of every stage, in order (labeling_check, polycube, cuts, embedding, repair, relaxation, certificate).
  const std::vector<std::pair<std::string, double>>& stage_seconds() const { return seconds_; }
  /// \return the processor seconds (`std::clock()`, all threads of the process) of every stage, in
  /// the order of `stage_seconds()`; unlike the wall-clock seconds, not inflated by a loaded machine.
  const std::vector<std::pair<std::string, double>>& stage_cpu_seconds() const { return cpu_seconds_; }

  /*!
  \brief computes the distortion of the map from `refined_mesh()` to the polycube (each triangle
  measured in the plane of its chart).
  \param options normalization and per-face output
  \return the metrics of `Distortion_accumulator`
  */
  Distortion_result distortion(const Distortion_options& options = Distortion_options()) const
  {
    Distortion_accumulator acc(options);
    for(std::size_t f = 0; f < image_.triangles.size(); ++f) {
      const auto& t = image_.triangles[f];
      const auto& q = image_.triangle_coordinates[f];
      auto P = [&](std::size_t v) { return refined_.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(v))); };
      acc.add_planar(P(t[0]), P(t[1]), P(t[2]), Kernel::Point_2(q[0][0], q[0][1]), Kernel::Point_2(q[1][0], q[1][1]),
                     Kernel::Point_2(q[2][0], q[2][1]));
    }
    return acc.result();
  }

  /// \return a copy of `refined_mesh()` with every vertex at its image: the mesh drawn on its polycube.
  Mesh mesh_on_polycube() const
  {
    Mesh r = refined_;
    for(auto v : r.vertices())
      r.point(v) = images_[v].point;
    return r;
  }

  /*!
  \brief finds the preimage of a point of the polycube (inverse evaluation), by an AABB tree of
  the image triangles (built on the first call).
  \param q a point on the polycube (a point off it is projected to the closest image point)
  \return the face of the refined and of the input mesh, and barycentric coordinates in both
  */
  Polycube_map_location locate(const Point_3& q) const
  {
    if(!tree_) {
      triangles_.clear();
      for(const auto& t : image_.triangles)
        triangles_.emplace_back(images_[vi(t[0])].point, images_[vi(t[1])].point, images_[vi(t[2])].point);
      tree_ = std::make_unique<Tree>(triangles_.begin(), triangles_.end());
      tree_->accelerate_distance_queries();
    }
    const auto hit = tree_->closest_point_and_primitive(q);
    const std::size_t f = std::size_t(hit.second - triangles_.begin());
    Polycube_map_location r;
    r.face = f;
    r.distance = std::sqrt(CGAL::to_double(CGAL::squared_distance(q, hit.first)));
    // Barycentric coordinates in the chart plane of the face.
    const auto& c = image_.triangle_coordinates[f];
    const auto fa = chart_frame_axes(image_.charts[image_.triangle_chart[f]].axis, image_.charts[image_.triangle_chart[f]].sign);
    const double x = hit.first[fa[0]], y = hit.first[fa[1]];
    const double d = (c[1][0] - c[0][0]) * (c[2][1] - c[0][1]) - (c[1][1] - c[0][1]) * (c[2][0] - c[0][0]);
    const double b1 = ((x - c[0][0]) * (c[2][1] - c[0][1]) - (y - c[0][1]) * (c[2][0] - c[0][0])) / d;
    const double b2 = ((c[1][0] - c[0][0]) * (y - c[0][1]) - (c[1][1] - c[0][1]) * (x - c[0][0])) / d;
    r.barycentric = {{1 - b1 - b2, b1, b2}};
    // Back to the input face: the refined face lies in it.
    const auto& t = image_.triangles[f];
    r.original_face = face_original_[f];
    std::array<double, 3> ob{{0, 0, 0}};
    for(int k = 0; k < 3; ++k) {
      const std::array<double, 3> bk = barycentric_in(r.original_face, t[std::size_t(k)]);
      for(int i = 0; i < 3; ++i)
        ob[std::size_t(i)] += r.barycentric[std::size_t(k)] * bk[std::size_t(i)];
    }
    r.original_barycentric = ob;
    return r;
  }

private:
  using Triangle = Kernel::Triangle_3;
  using Iterator = std::vector<Triangle>::const_iterator;
  using Primitive = AABB_triangle_primitive<Kernel, Iterator>;
  using Tree = AABB_tree<AABB_traits<Kernel, Primitive>>;

  static Mesh::Vertex_index vi(std::size_t v) { return Mesh::Vertex_index(static_cast<Mesh::size_type>(v)); }

  // Barycentric coordinates of a refined vertex in an input face containing it.
  std::array<double, 3> barycentric_in(std::size_t of, std::size_t v) const
  {
    if(vertex_location_[v].first == of)
      return vertex_location_[v].second;
    // The vertex is on the border of `of` too: project it.
    const auto& t = input_face_points_[of];
    return internal::projected_barycentric(t[0], t[1], t[2], refined_.point(vi(v)));
  }

  Polycube_map_options options_;
  Mesh refined_;
  Vertex_image_map images_;
  std::vector<Polycube_map_point> original_image_;
  std::vector<std::size_t> vertex_original_;
  std::vector<std::pair<std::size_t, std::array<double, 3>>> vertex_location_;
  std::vector<std::size_t> face_original_;
  std::vector<std::size_t> face_chart_;
  internal::polycube_map::Builder_output out_;
  Polycube_map_image image_;
  Polycube_map_certificate certificate_;
  Labeling_check labeling_check_;
  std::vector<int> labels_;
  std::vector<std::pair<std::string, double>> seconds_;
  std::vector<std::pair<std::string, double>> cpu_seconds_;
  mutable std::vector<Triangle> triangles_;
  mutable std::unique_ptr<Tree> tree_;
  std::vector<std::array<Point_3, 3>> input_face_points_;
};

/*!
\brief computes the polycube map of a mesh with a labeling (one-shot form of `Polycube_map`).
\tparam TriangleMesh a model of `FaceListGraph`
\tparam NamedParameters a sequence of named parameters
\param tm the closed triangle mesh, oriented outward
\param labels one label in 0..5 per face, in face index order
\param options the options
\param np an optional sequence of named parameters among: `vertex_point_map`, `vertex_index_map`,
`face_index_map`
\return the map, with its certificate
\throws Polycube_map_error as the constructor of `Polycube_map`
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Polycube_map compute_polycube_map(const TriangleMesh& tm, const std::vector<int>& labels,
                                  const Polycube_map_options& options = Polycube_map_options(),
                                  const NamedParameters& np = parameters::default_values())
{
  return Polycube_map(tm, labels, options, np);
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_MAP_H
