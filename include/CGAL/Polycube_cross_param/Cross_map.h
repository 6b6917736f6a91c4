// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The cross map C = F_T^-1 o Phi o F_S between two meshes with one polycube structure
// (ALGORITHM.md sections 2 and 5, issue 6 item 3): two polycube maps from paired labelings and the
// chart-by-chart map Phi between the two polycubes.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_CROSS_MAP_H
#define CGAL_POLYCUBE_CROSS_PARAM_CROSS_MAP_H

#include <CGAL/Polycube_cross_param/Alignment.h>
#include <CGAL/Polycube_cross_param/Distortion_metrics.h>
#include <CGAL/Polycube_cross_param/Pair_polycube.h>
#include <CGAL/Polycube_cross_param/Polycube_map.h>
#include <CGAL/Polycube_cross_param/internal/Pair_polycube/chart_embedding.h>
#include <CGAL/Polycube_cross_param/internal/Pair_polycube/chart_map.h>
#include <CGAL/Polycube_cross_param/internal/Pair_polycube/chart_untangling.h>
#include <CGAL/Polycube_cross_param/internal/Pair_polycube/embedding_repair.h>
#include <CGAL/Polycube_cross_param/internal/Pair_polycube/given_labelings.h>

#include <boost/property_map/function_property_map.hpp>

#include <array>
#include <chrono>
#include <ctime>
#include <cstddef>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief A point of a mesh given by a face and barycentric coordinates.
*/
struct Surface_location
{
  std::size_t face = 0; ///< the face index in the mesh as given (the order of `faces(tm)`)
  /// barycentric coordinates, in the order of the face's vertices from `halfedge(f)`
  std::array<double, 3> barycentric{{0, 0, 0}};
  /// the position (in the mesh's own coordinates, before any alignment)
  Exact_predicates_inexact_constructions_kernel::Point_3 point;
};

/*!
\brief Options of the cross map, with their defaults.
*/
struct Cross_map_options
{
  /// Options of the paired labeling (including the source's automatic labeling).
  Pair_polycube_options pairing;
  /// Options of both polycube maps.
  Polycube_map_options map;
  /// When the source leading (its labeling carried to the target) gives no cross map or an
  /// uncertified one, try the target leading and keep the better result.
  bool try_both_leaders = true;
  /// Rounds of the repair of the embedded connectivity (each vertex of a flipped or (nearly)
  /// degenerate triangle, then its rings, tries points of the other polycube: steps towards the
  /// mean of its neighbours there, towards the point of the other mesh nearest to their mean on
  /// it, towards its neighbours and the centroids of its triangles; it takes the best when that
  /// lowers the number of bad triangles around it, or how deeply they are flipped, without raising
  /// the symmetric Dirichlet energy of a triangle above 100 or the worst one around it); run again
  /// after the smoothing when bad triangles are left; 0 disables it.
  std::size_t embedding_repair_rounds = 30;
  /// Maximum number of charts of the leading labeling merged into a neighbour when the other mesh
  /// cannot be given its structure (the chart the pairing covers worst, merged into the
  /// neighbour of another axis with the longest common boundary that keeps the labeling valid; a
  /// part only one mesh has thus becomes part of a larger chart); 0 disables it.
  std::size_t max_chart_removals = 4;
  /// Sweeps of the smoothing of the embedded connectivity (every vertex a half or a quarter step
  /// towards the mean of its neighbours on the other polycube, or towards the point of the other
  /// mesh nearest to their mean there, so vertices migrate across polycube and mesh faces; kept
  /// when no incident triangle becomes bad and their symmetric Dirichlet energy decreases); 0
  /// disables it.
  std::size_t embedding_smoothing_sweeps = 5;
  /// Largest region of the region relaxation of the embedded connectivity, in rings: around every
  /// flipped or (nearly) degenerate triangle the vertex-by-vertex repair left, the vertices
  /// within 0, 1, 2, 3 and then 5 rings of its corners (up to this many rings minus one) are placed
  /// together, the next ring fixed, each at the mean of its neighbours weighted by the mean-value
  /// weights of its own mesh (a Tutte embedding of the region, on the other polycube and on the
  /// other mesh), so that a stretched triangle shrinks while its neighbours grow; kept when the
  /// region has fewer bad triangles and no good one above symmetric Dirichlet 100 (or the worst
  /// there before); the repair runs again after it. 0 disables it.
  std::size_t embedding_region_rings = 6;
  /// Passes of the second round of the embedding's quality steps (repair, region relaxation,
  /// repair, smoothing), which runs when the first left flipped or (nearly) degenerate triangles;
  /// a further pass runs only while bad triangles are left and the previous pass removed some.
  std::size_t embedding_repair_passes = 1;
  /// Sweeps of the untangling of the bad triangles the repair left: the vertices within 2 rings of
  /// a flipped or (nearly) degenerate triangle descend, one at a time, the untangling energy of
  /// Garanzha et al. 2021 (finite on folded triangles; its epsilon from the most negative Jacobian
  /// determinant around the vertex) of the maps from their triangles' own geometry to their images
  /// on the other mesh seen along the reference normal, each move kept only when no more triangles
  /// around the vertex are bad (and none of its good ones goes above `embedding_untangling_cap`). A vertex moves in the flat frame of its chart of the other polycube
  /// (gradient by forward differences, steps of 1/2, 1/4, ... of its mean edge length with
  /// sufficient decrease); a step that leaves the chart continues on the neighbouring chart, turned
  /// about the polycube edge. Until no triangle is bad or a sweep moves nothing; where bad
  /// triangles are still left, the repair (`embedding_repair_rounds`) and the untangling run once
  /// more. 0 disables it.
  std::size_t embedding_untangling_sweeps = 30;
  /// The largest symmetric Dirichlet energy an untangling move may give a good triangle around the
  /// vertex (or the largest there before the move); 0: no limit (the injective relaxation after
  /// it lowers the distortion again without letting a triangle fold).
  double embedding_untangling_cap = 0;
  /// Sweeps of the injective relaxation that ends the embedding's quality steps: every vertex
  /// descends, as in the untangling, the symmetric Dirichlet energy of its triangles, infinite on
  /// a flipped or (nearly) degenerate triangle, so that no good triangle becomes bad; until a
  /// sweep lowers the total energy by less than \f$10^{-3}\f$ of it; 0 disables it.
  std::size_t embedding_relaxation_sweeps = 5;
  /// A labeling of the source to use instead of the automatic one (0..5 per face, face index
  /// order; it must be valid, see `check_polycube_labeling()`). Unset by default.
  /// With `target_labels` also given, there is no automatic labeling and no pairing: the chart
  /// correspondence of the two labelings is found by matching their chart structures (a seed
  /// chart, then the cyclic order of neighbours around every matched chart; among several matches,
  /// the one whose chart centroids are closest in the meshes' bounding boxes), checked by
  /// `compare_chart_structures()`, and the cross map fails (`Cross_map_result::failure`) when the
  /// two labelings do not share a structure. Alone, it replaces the source's automatic labeling and
  /// the target is paired with it (`try_both_leaders` is then not used).
  std::optional<std::vector<int>> source_labels;
  /// A labeling of the ALIGNED target (the target after `target_to_source`; 0..5 per face of the
  /// target, face index order; it must be valid). Unset by default. With `source_labels`, see
  /// there; alone, the target leads: its labeling is carried to the source.
  std::optional<std::vector<int>> target_labels;
};

/*!
\brief The quality of one mesh's connectivity embedded on the other by the cross map, before and
after the repair (`compute_cross_map()`).
*/
struct Embedding_quality
{
  std::size_t flipped_before = 0;    ///< triangles facing against the other surface, before the repair
  /// triangles of zero or nearly zero area (height below \f$10^{-4}\f$ times the longest edge), before the repair
  std::size_t degenerate_before = 0;
  std::size_t flipped = 0;           ///< triangles facing against the other surface, after the repair and smoothing
  std::size_t degenerate = 0;        ///< triangles of zero or nearly zero area, after
  /// Area-weighted mean symmetric Dirichlet energy of the other triangles (other mesh scaled to
  /// this one's area), before the repair.
  double energy_before = 0;
  double energy = 0;                 ///< the same energy after the repair and smoothing
  std::size_t repair_moves = 0;      ///< accepted 1-ring averaging moves of vertices of bad triangles
  std::size_t smoothing_moves = 0;   ///< accepted smoothing moves
  std::size_t face_changes = 0;      ///< accepted moves that put a vertex into another face of the other mesh
  std::size_t region_moves = 0;      ///< accepted region relaxations (`Cross_map_options::embedding_region_rings`)
  std::size_t untangle_moves = 0;    ///< accepted moves of the untangling (`Cross_map_options::embedding_untangling_sweeps`)
  std::size_t relaxation_moves = 0;  ///< accepted moves of the injective relaxation (`Cross_map_options::embedding_relaxation_sweeps`)
};

/*!
\brief How the map between the polycubes, \f$\Phi\f$ (or its inverse), was built and certified on one chart
(`Cross_map_result::phi_charts`).
*/
struct Phi_chart_report
{
  std::size_t chart = 0;          ///< the chart of the map \f$\Phi\f$ starts from (its index in that map)
  std::size_t image_chart = 0;    ///< the corresponding chart of the other map
  std::size_t corners = 0;        ///< corners of the chart polygon (4 for a rectangle)
  /// How the interior was placed: "mean value" (directly in the target polygon) or "through the
  /// regular polygon" (both chart triangulations onto one convex polygon, composed), either followed
  /// by ", relaxed" (one-to-one, then its symmetric Dirichlet energy lowered), ", untangled" (folded,
  /// made one-to-one with the boundary fixed, then relaxed) or ", partly untangled"; or
  /// "separable" (the polygons did not match) or "none" (no corresponding chart).
  std::string method = "none";
  std::size_t flipped = 0;        ///< image triangles not exactly positively oriented
  std::size_t bad_boundary = 0;   ///< boundary edges off their side (+1 when the sides are not covered once)
  std::size_t untangle_moves = 0; ///< interior vertices moved by the untangling (boundary fixed)
  bool one_to_one = false;        ///< certified one-to-one onto the image chart's polygon
};

/*!
\brief The cross map between two meshes with one polycube structure, and what each step did.

The map between the polycubes, \f$\Phi: P_S \to P_T\f$, is defined chart by chart (same chart ids
on both) in the chart's plane frame (`chart_frame_axes()`). The two chart polygons (rectilinear,
with the same structure) have the same sequence of side directions; their corners are matched by
it (the rotation that matches the side directions, the closest in normalized coordinates when
several do). On the triangulation of the source polygon by the image triangles of \f$F_S\f$,
\f$\Phi\f$ is the piecewise-affine map that sends every side onto its matched side by arc length
(so it is continuous across polycube edges: both charts of an edge use the same end corners) and
every interior vertex to the mean-value combination of its neighbours (weights from the source
polygon, one sparse LU solve per chart). It is certified one-to-one on a chart when every image triangle is
exactly positively oriented (exact orientation predicate on the double coordinates, as in the
polycube map certificate) and every boundary edge of the chart runs forward along one side of the
target polygon with the sides covered once in total (exact coordinate comparisons; the corners are
placed exactly): then the chart is mapped one-to-one onto the target polygon (argument
principle). This always holds for a convex (rectangular) chart by Floater's theorem. On a chart
where it does not (a non-convex target polygon), both chart triangulations (the image triangles
of \f$F_S\f$ in the source polygon and of \f$F_T\f$ in the target polygon) are mapped onto the
regular polygon with as many corners (matched corners on the same corner, sides by arc length,
interior by mean-value weights: one-to-one for both by Floater's theorem, the regular polygon
being convex), and \f$\Phi\f$ at an interior source vertex is the first map composed with the
inverse of the second (point location in the second's image); where the piecewise-affine
interpolation of these values still folds a triangle, the chart is untangled with its boundary
fixed (the untangling energy of Garanzha et al. 2021) and its symmetric Dirichlet energy lowered
with flip-preventing steps; a one-to-one composed chart is relaxed likewise. The certificate is
the same exact check; `phi_charts` and `phi_inverse_charts` tell what each chart needed, and
charts that fail are counted in `charts_not_one_to_one`. For two equal polycubes it is the
identity. A chart whose polygons do not have the same side directions (impossible with equal
structures) falls back to the separable map \f$(\phi_u(u), \phi_v(v))\f$ through the corner
coordinates or the bounding boxes. Every image point is then located on the target by the inverse
evaluation of \f$F_T\f$ (`max_projection` is the largest distance to \f$P_T\f$ this met).
*/
struct Cross_map_result
{
  Pair_labelings pairing;                  ///< the two labelings with one structure
  std::shared_ptr<Polycube_map> source_map; ///< the polycube map of the source (null if not computed)
  std::shared_ptr<Polycube_map> target_map; ///< the polycube map of the aligned target (null if not computed)
  /// For every source vertex (vertex index order) its image on the target.
  std::vector<Surface_location> source_to_target;
  /// For every target vertex its image on the source.
  std::vector<Surface_location> target_to_source;
  /// \f$\Phi\f$ at every vertex of `source_map->refined_mesh()` (indexed by its vertex index): the
  /// point on the target polycube (of the aligned target), its target chart and the coordinates in
  /// that chart's frame. \f$\Phi\f$ is affine on every image triangle of the source map, so the
  /// image of a point of \f$P_S\f$ is the barycentric combination of the values at the three
  /// vertices of the image triangle containing it (`Polycube_map::locate()`).
  std::vector<Polycube_map_point> phi_of_source_refined_vertex;
  /// \f$\Phi^{-1}\f$ at every vertex of `target_map->refined_mesh()`: the point on the source
  /// polycube, its source chart and the coordinates in that chart's frame.
  std::vector<Polycube_map_point> phi_inverse_of_target_refined_vertex;
  /// For every chart of the source map, the corresponding chart of the target map.
  std::vector<std::size_t> source_to_target_chart;
  std::size_t charts = 0;               ///< charts of the shared structure
  std::size_t corners = 0;              ///< corners of the shared structure
  std::size_t charts_not_one_to_one = 0; ///< charts where \f$\Phi\f$ or its inverse is not certified one-to-one (see above)
  /// For every source chart, how \f$\Phi\f$ was built there and its certificate.
  std::vector<Phi_chart_report> phi_charts;
  /// For every target chart, how \f$\Phi^{-1}\f$ was built there and its certificate.
  std::vector<Phi_chart_report> phi_inverse_charts;
  bool source_certified = false;        ///< the source polycube map is certified bijective
  bool target_certified = false;        ///< the target polycube map is certified bijective
  /// Both maps certified, the structures equal and every chart map one-to-one.
  bool bijective = false;
  /// The source connectivity embedded on the target: flips (triangles facing against the target
  /// surface there) and energy before and after the repair.
  Embedding_quality source_on_target;
  /// The target connectivity embedded on the source.
  Embedding_quality target_on_source;
  /// The map of the source connectivity carried onto the target (target scaled to the source's
  /// area; after the embedding repair). Its `flipped` counts the triangles whose image faces
  /// against the target surface there (the sum of the unit normals of the target faces its three
  /// vertices lie in), exactly.
  Distortion_result distortion;
  /// The distortion of the inverse (target connectivity carried onto the source).
  Distortion_result inverse_distortion;
  /// Largest distance from an image point of \f$\Phi\f$ to the target polycube, over the diagonal.
  double max_projection = 0;
  /// Charts of the leading labeling merged into a neighbour because the other mesh could not carry them.
  std::size_t chart_removals = 0;
  /// The mesh whose automatic labeling was carried to the other ("source" or "target"; the
  /// chart ids of `pairing` are those of its labeling).
  std::string leader = "source";
  /// What stopped the computation ("" when the cross map was computed).
  std::string failure;
  /// Wall-clock seconds per step: source_labeling, source_map, target_labeling, target_map,
  /// other_leader (the attempt with the other mesh leading, when made and not kept; 0 otherwise),
  /// composition, embedding_repair, metrics.
  std::vector<std::pair<std::string, double>> seconds;
  /// Processor seconds of this process (`std::clock()`) for the last steps: composition,
  /// embedding_repair, metrics (the steps are single-threaded, so on a loaded machine these stay
  /// what the wall-clock seconds would be on an idle one).
  std::vector<std::pair<std::string, double>> cpu_seconds;
};

/// \cond SKIP_IN_MANUAL
namespace internal {
namespace pair_polycube {

// Phi from the polycube of `from` to the polycube of `to`, and the images of the vertices of
// `from` on the mesh `to_mesh` (original coordinates).
template <class TriangleMesh>
std::vector<Surface_location> compose(const Polycube_map& from, const Polycube_map& to,
                                      const std::vector<std::size_t>& chart_to, std::size_t n_vertices,
                                      const TriangleMesh& to_mesh, std::size_t& not_one_to_one, double& max_projection,
                                      std::vector<Polycube_map_point>& phi_of_refined,
                                      std::vector<Exact_predicates_inexact_constructions_kernel::Point_3>& on_polycube,
                                      std::vector<Phi_chart_report>& reports)
{
  using Point_3 = Exact_predicates_inexact_constructions_kernel::Point_3;
  const auto& cf = from.image().charts;
  const auto& ct = to.image().charts;
  double diag = 0;
  {
    const auto bb = CGAL::bbox_3(to.refined_mesh().points().begin(), to.refined_mesh().points().end());
    diag = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) +
                     CGAL::square(bb.zmax() - bb.zmin()));
  }
  std::vector<Chart_polygon_map> phi(cf.size());
  std::vector<Chart_embedding> embedding(cf.size());
  reports.assign(cf.size(), Phi_chart_report());
  not_one_to_one = 0;
  auto score = [](const Chart_embedding& e) {
    return e.solved ? e.flipped + e.bad_boundary : std::numeric_limits<std::size_t>::max();
  };
  for(std::size_t c = 0; c < cf.size(); ++c) {
    Phi_chart_report& rep = reports[c];
    rep.chart = c;
    rep.corners = cf[c].polygon.size();
    if(chart_to[c] >= ct.size()) {
      ++not_one_to_one;
      continue;
    }
    rep.image_chart = chart_to[c];
    phi[c].build(cf[c].polygon, ct[chart_to[c]].polygon, 1e-9 * diag);
    rep.method = "separable";
    if(phi[c].matched) {
      // Mean-value weights directly in the target polygon (one-to-one for a convex target); else
      // through the regular n-gon (untangled if needed); else the first one untangled.
      embedding[c] = embed_chart(from.image(), c, cf[c].polygon, ct[chart_to[c]].polygon, phi[c].rotation, 1e-9 * diag);
      rep.method = "mean value";
      if(!embedding[c].one_to_one()) {
        Chart_embedding e = embed_chart_through_convex(from.image(), c, cf[c].polygon, to.image(), chart_to[c],
                                                       ct[chart_to[c]].polygon, phi[c].rotation);
        if(score(e) < score(embedding[c])) {
          embedding[c] = std::move(e);
          rep.method = "through the regular polygon";
        }
        // Still folded: untangled with the boundary fixed (Garanzha et al.), then relaxed; a
        // one-to-one map through the regular polygon is relaxed (its distortion), keeping it
        // one-to-one.
        if(embedding[c].solved && embedding[c].bad_boundary == 0) {
          const bool was_one_to_one = embedding[c].one_to_one();
          Chart_embedding d = embedding[c];
          const Chart_triangles tris = chart_triangles(from.image(), c);
          untangle_and_relax(from.image(), tris, ct[chart_to[c]].polygon, d.uv, 200);
          certify_embedding(from.image(), tris, ct[chart_to[c]].polygon, d);
          if(d.one_to_one()) {
            embedding[c] = std::move(d);
            rep.method += was_one_to_one ? ", relaxed" : ", untangled";
          } else if(!was_one_to_one && score(d) < score(embedding[c])) {
            embedding[c] = std::move(d);
            rep.method += ", partly untangled";
          }
        }
      }
      rep.flipped = embedding[c].flipped;
      rep.bad_boundary = embedding[c].bad_boundary;
      rep.untangle_moves = embedding[c].untangle_moves;
    }
    rep.one_to_one = embedding[c].one_to_one();
    if(!rep.one_to_one)
      ++not_one_to_one;
  }
  // Phi at every refined vertex of `from`: its embedding in the chart of its image (the arc-length
  // sides give the same point from every chart of a boundary vertex), else the polygon map.
  const auto images = from.vertex_image_map();
  phi_of_refined.assign(from.refined_mesh().number_of_vertices(), Polycube_map_point());
  for(auto v : from.refined_mesh().vertices()) {
    const Polycube_map_point& p = images[v];
    Polycube_map_point& out = phi_of_refined[std::size_t(v)];
    out = p;
    const std::size_t c = p.chart;
    if(c >= cf.size() || chart_to[c] >= ct.size())
      continue;
    P2 uv = phi[c]({{p.chart_point.x(), p.chart_point.y()}});
    if(embedding[c].solved) {
      const auto it = embedding[c].uv.find(std::size_t(v));
      if(it != embedding[c].uv.end())
        uv = it->second;
    }
    const auto sp = internal::polycube_map::to_space(ct[chart_to[c]], uv);
    out.point = Point_3(sp[0], sp[1], sp[2]);
    out.chart = chart_to[c];
    out.chart_point = Exact_predicates_inexact_constructions_kernel::Point_2(uv[0], uv[1]);
  }
  std::vector<std::size_t> refined_of(n_vertices, std::size_t(-1));
  for(auto v : from.refined_mesh().vertices()) {
    const std::size_t o = from.original_vertex(v);
    if(o != Polycube_map::npos && o < n_vertices)
      refined_of[o] = std::size_t(v);
  }
  std::vector<std::array<Point_3, 3>> face_points;
  const auto vpm = get(CGAL::vertex_point, to_mesh);
  for(auto f : faces(to_mesh)) {
    const auto h = halfedge(f, to_mesh);
    const auto& a = get(vpm, source(h, to_mesh));
    const auto& b = get(vpm, target(h, to_mesh));
    const auto& d = get(vpm, target(next(h, to_mesh), to_mesh));
    face_points.push_back({{Point_3(to_double(a.x()), to_double(a.y()), to_double(a.z())),
                            Point_3(to_double(b.x()), to_double(b.y()), to_double(b.z())),
                            Point_3(to_double(d.x()), to_double(d.y()), to_double(d.z()))}});
  }
  std::vector<Surface_location> out(n_vertices);
  on_polycube.assign(n_vertices, Point_3(0, 0, 0));
  max_projection = 0;
  for(std::size_t v = 0; v < n_vertices; ++v) {
    Point_3 q = from.image_of_original_vertex(v).point;
    if(refined_of[v] < phi_of_refined.size())
      q = phi_of_refined[refined_of[v]].point;
    on_polycube[v] = q;
    const Polycube_map_location loc = to.locate(q);
    max_projection = std::max(max_projection, diag > 0 ? loc.distance / diag : loc.distance);
    Surface_location& s = out[v];
    s.face = loc.original_face;
    // The closest point lies in its triangle: clamp the rounding (or a flipped image triangle of
    // an uncertified map) back into the face.
    double sum = 0;
    for(int k = 0; k < 3; ++k) {
      s.barycentric[std::size_t(k)] = std::max(0.0, loc.original_barycentric[std::size_t(k)]);
      sum += s.barycentric[std::size_t(k)];
    }
    for(int k = 0; k < 3; ++k)
      s.barycentric[std::size_t(k)] = sum > 0 ? s.barycentric[std::size_t(k)] / sum : 1.0 / 3;
    const auto& t = face_points[loc.original_face];
    s.point = Point_3(s.barycentric[0] * t[0].x() + s.barycentric[1] * t[1].x() + s.barycentric[2] * t[2].x(),
                      s.barycentric[0] * t[0].y() + s.barycentric[1] * t[1].y() + s.barycentric[2] * t[2].y(),
                      s.barycentric[0] * t[0].z() + s.barycentric[1] * t[1].z() + s.barycentric[2] * t[2].z());
  }
  return out;
}

// Chart ids of a labeling that a map changed by boundary smoothing: each new chart takes the
// most frequent old id of its faces.
inline std::vector<std::size_t> carry_chart_ids(const std::vector<std::size_t>& chart_of_face,
                                                std::size_t charts, const std::vector<std::size_t>& old_id)
{
  std::vector<std::map<std::size_t, std::size_t>> votes(charts);
  for(std::size_t f = 0; f < chart_of_face.size(); ++f)
    ++votes[chart_of_face[f]][old_id[f]];
  std::vector<std::size_t> id(chart_of_face.size());
  std::vector<std::size_t> chart_id(charts, 0);
  for(std::size_t c = 0; c < charts; ++c) {
    std::size_t best = 0;
    for(const auto& kv : votes[c])
      if(kv.second > best) {
        best = kv.second;
        chart_id[c] = kv.first;
      }
  }
  for(std::size_t f = 0; f < id.size(); ++f)
    id[f] = chart_id[chart_of_face[f]];
  return id;
}


// The faces of a mesh as corner points and unit normals (input face order, own frame).
template <class TriangleMesh>
void face_geometry(const TriangleMesh& tm, std::vector<std::array<Epick_point, 3>>& points,
                   std::vector<Epick_vector>& normals)
{
  const auto vpm = get(CGAL::vertex_point, tm);
  auto conv = [](const auto& p) { return Epick_point(to_double(p.x()), to_double(p.y()), to_double(p.z())); };
  points.clear();
  normals.clear();
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    points.push_back({{conv(get(vpm, source(h, tm))), conv(get(vpm, target(h, tm))),
                       conv(get(vpm, target(next(h, tm), tm)))}});
    const auto& t = points.back();
    const Epick_vector n = CGAL::cross_product(t[1] - t[0], t[2] - t[0]);
    const double l = std::sqrt(n.squared_length());
    normals.push_back(l > 0 ? n / l : Epick_vector(0, 0, 0));
  }
}

// Per face of `from`, the direction its image on `to` must face: the sum of the unit normals of
// the faces of `to` its three vertices lie in (cross_map.flipped of issue 6 item 9).
template <class TriangleMesh>
std::vector<Epick_vector> reference_normal_vector(const TriangleMesh& from, const TriangleMesh& to,
                                                  const std::vector<Surface_location>& image)
{
  std::vector<std::array<Epick_point, 3>> fp;
  std::vector<Epick_vector> fn;
  face_geometry(to, fp, fn);
  const auto vim = get(CGAL::vertex_index, from);
  std::vector<Epick_vector> r;
  for(auto f : faces(from)) {
    Epick_vector n(0, 0, 0);
    for(auto v : vertices_around_face(halfedge(f, from), from))
      n = n + fn[image[std::size_t(get(vim, v))].face];
    r.push_back(n);
  }
  return r;
}

// The reference normals as a face property map (shared storage).
template <class TriangleMesh>
auto reference_normals(const TriangleMesh& from, const TriangleMesh& to, const std::vector<Surface_location>& image)
{
  using F = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  auto n = std::make_shared<std::vector<Epick_vector>>(reference_normal_vector(from, to, image));
  auto fim = get(CGAL::face_index, from);
  return boost::make_function_property_map<F, Epick_vector>([n, fim](F f) { return (*n)[std::size_t(get(fim, f))]; });
}

// The distortion of `from` embedded on `to` at the locations `image` (one per vertex of `from`, in
// vertex-index order), flips judged against the reference normals.
template <class TriangleMesh>
auto distortion_of_embedding(const TriangleMesh& from, const TriangleMesh& to, const std::vector<Surface_location>& image)
{
  using V = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using Point = std::decay_t<decltype(image.front().point)>;
  const auto vim = get(CGAL::vertex_index, from);
  auto points =
      boost::make_function_property_map<V, Point>([&](V v) { return image[std::size_t(get(vim, v))].point; });
  return distortion_of_map_with_normals(from, points, reference_normals(from, to, image));
}

// Flip check and repair of `from`'s connectivity embedded on `to` (embedding_repair.h); the
// locations are updated.
template <class TriangleMesh>
Embedding_quality repair_embedding(const TriangleMesh& from, const TriangleMesh& to, const Polycube_map& to_map,
                                   std::vector<Surface_location>& image, const std::vector<Epick_point>& on_polycube,
                                   std::size_t rounds, std::size_t sweeps, std::size_t region_rings = 0,
                                   std::size_t passes = 1, std::size_t untangle_sweeps = 0,
                                   std::size_t relaxation_sweeps = 0, double untangle_cap = 0)
{
  std::vector<std::array<Epick_point, 3>> fp;
  std::vector<Epick_vector> fn;
  face_geometry(to, fp, fn);
  const auto vim = get(CGAL::vertex_index, from);
  const auto vpm = get(CGAL::vertex_point, from);
  std::vector<Epick_point> pts(num_vertices(from));
  for(auto v : vertices(from)) {
    const auto& p = get(vpm, v);
    pts[std::size_t(get(vim, v))] = Epick_point(to_double(p.x()), to_double(p.y()), to_double(p.z()));
  }
  std::vector<std::array<std::size_t, 3>> tris;
  for(auto f : faces(from)) {
    std::array<std::size_t, 3> t{{0, 0, 0}};
    int k = 0;
    for(auto v : vertices_around_face(halfedge(f, from), from))
      if(k < 3)
        t[std::size_t(k++)] = std::size_t(get(vim, v));
    tris.push_back(t);
  }
  std::vector<Embedded_vertex> ev(image.size());
  for(std::size_t i = 0; i < image.size(); ++i) {
    ev[i].on_polycube = on_polycube[i];
    ev[i].face = image[i].face;
    ev[i].barycentric = image[i].barycentric;
    ev[i].point = image[i].point;
  }
  // The faces of `to` as vertex indices (input face order; corners in the order of `face_geometry()`
  // and of the barycentric coordinates: from halfedge(f), its source first), for candidates found
  // on `to` itself and for the repair's chart locator.
  std::vector<std::array<std::size_t, 3>> to_faces;
  {
    const auto tvim = get(CGAL::vertex_index, to);
    for(auto f : faces(to)) {
      const auto h = halfedge(f, to);
      to_faces.push_back({{std::size_t(get(tvim, source(h, to))), std::size_t(get(tvim, target(h, to))),
                           std::size_t(get(tvim, target(next(h, to), to)))}});
    }
  }
  Embedding_repair repair(tris, pts, ev, to_map, fp, fn, to_faces);
  const Embedding_repair_stats st = repair.run(rounds, sweeps, region_rings, passes, untangle_sweeps, relaxation_sweeps, untangle_cap);
  for(std::size_t i = 0; i < image.size(); ++i) {
    image[i].face = ev[i].face;
    image[i].barycentric = ev[i].barycentric;
    image[i].point = ev[i].point;
  }
  Embedding_quality q;
  q.flipped_before = st.before.flipped;
  q.degenerate_before = st.before.degenerate;
  q.energy_before = st.before.energy;
  q.flipped = st.after.flipped;
  q.degenerate = st.after.degenerate;
  q.energy = st.after.energy;
  q.repair_moves = st.repair_moves;
  q.smoothing_moves = st.smoothing_moves;
  q.face_changes = st.face_changes;
  q.region_moves = st.region_moves;
  q.untangle_moves = st.untangle_moves;
  q.relaxation_moves = st.relaxation_moves;
  return q;
}

// Merges into a neighbour the chart of the leading labeling that the pairing left with the fewest
// target faces per source face (first neighbour, by decreasing shared boundary, whose merged
// labeling is valid and has a map); false when no chart can be merged.
template <class TriangleMesh>
bool simplify_leading_labeling(const TriangleMesh& lead, const Polycube_map& lead_map, const Pair_labelings& pairing,
                               const Polycube_map_options& map_options, std::vector<int>& labels,
                               std::shared_ptr<Polycube_map>& map)
{
  namespace il = internal::labeling;
  const il::Face_graph g = il::make_face_graph(lead, parameters::default_values());
  const std::vector<int>& base = lead_map.labels();
  const il::Chart_structure cs = il::analyse_charts(g, base);
  const std::size_t nc = cs.charts.size();
  if(nc < 3 || pairing.target_chart_of_face.empty())
    return false;
  std::vector<double> carried(nc, 0);
  for(std::size_t id : pairing.target_chart_of_face)
    if(id < nc)
      carried[id] += 1;
  std::vector<std::size_t> order(nc);
  for(std::size_t c = 0; c < nc; ++c)
    order[c] = c;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return carried[a] / double(cs.charts[a].faces.size()) < carried[b] / double(cs.charts[b].faces.size());
  });
  // Only the charts the target carries worst (up to three tried).
  for(std::size_t k = 0; k < std::min<std::size_t>(3, nc); ++k) {
    const std::size_t c = order[k];
    std::map<std::size_t, std::size_t> shared;
    for(const auto& arc : cs.charts[c].arcs)
      shared[arc.neighbor_chart] += arc.halfedges;
    std::vector<std::pair<std::size_t, std::size_t>> by_length;
    for(const auto& sn : shared)
      by_length.emplace_back(sn.second, sn.first);
    std::sort(by_length.rbegin(), by_length.rend());
    for(const auto& ln : by_length) {
      const std::size_t n = ln.second;
      if(n >= nc || il::axis_of(cs.charts[n].label) == il::axis_of(cs.charts[c].label))
        continue;
      labels = base;
      for(std::size_t f : cs.charts[c].faces)
        labels[f] = cs.charts[n].label;
      if(!il::check(g, labels).valid())
        continue;
      try {
        map = std::make_shared<Polycube_map>(lead, labels, map_options);
        return true;
      } catch(const Error&) {
      }
    }
  }
  return false;
}

// Whether a given labeling has one label in 0..5 per face of `tm` (else the reason in `failure`).
template <class TriangleMesh>
bool given_labels_fit(const TriangleMesh& tm, const std::vector<int>& labels, const std::string& which,
                      std::string& failure)
{
  if(labels.size() != num_faces(tm)) {
    failure = "the given " + which + " labeling has " + std::to_string(labels.size()) + " labels for " +
              std::to_string(num_faces(tm)) + " faces";
    return false;
  }
  for(std::size_t f = 0; f < labels.size(); ++f)
    if(labels[f] < 0 || labels[f] > 5) {
      failure = "the given " + which + " labeling has label " + std::to_string(labels[f]) + " at face " +
                std::to_string(f) + " (labels are 0..5)";
      return false;
    }
  return true;
}

// Both labelings given (Cross_map_options::source_labels and target_labels): the two maps, and
// the chart correspondence of their labelings by structure matching (given_labelings.h). When a
// map's boundary smoothing breaks the shared structure, both maps are rebuilt without it.
template <class TriangleMesh>
Cross_map_result maps_of_given_labelings(const TriangleMesh& source, const TriangleMesh& aligned,
                                         const Cross_map_options& options)
{
  namespace il = internal::labeling;
  using Clock = std::chrono::steady_clock;
  Cross_map_result r;
  r.pairing.route = "given labelings";
  const std::vector<int>& ls = *options.source_labels;
  const std::vector<int>& lt = *options.target_labels;
  if(!given_labels_fit(source, ls, "source", r.failure) || !given_labels_fit(aligned, lt, "target", r.failure))
    return r;
  const il::Face_graph gs = il::make_face_graph(source, parameters::default_values());
  const il::Face_graph gt = il::make_face_graph(aligned, parameters::default_values());
  r.pairing.source_check = il::check(gs, ls);
  r.pairing.target_check = il::check(gt, lt);
  if(!r.pairing.source_check.valid() || !r.pairing.target_check.valid()) {
    r.failure = std::string("the given ") + (r.pairing.source_check.valid() ? "target" : "source") +
                " labeling is not valid: " +
                (r.pairing.source_check.valid() ? r.pairing.target_check : r.pairing.source_check).summary();
    return r;
  }
  {
    const Chart_match m = match_given_charts(gs, il::analyse_charts(gs, ls), gt, il::analyse_charts(gt, lt));
    if(m.target_chart_id.empty()) {
      r.failure = "the given labelings do not share a polycube structure (" + m.message + ")";
      return r;
    }
  }
  double seconds_source = 0, seconds_target = 0;
  for(int attempt = 0; attempt < 2; ++attempt) {
    Polycube_map_options mo = options.map;
    if(attempt == 1)
      mo.boundary_smoothing_passes = 0;
    try {
      auto t0 = Clock::now();
      r.source_map = std::make_shared<Polycube_map>(source, ls, mo);
      seconds_source += std::chrono::duration<double>(Clock::now() - t0).count();
      t0 = Clock::now();
      r.target_map = std::make_shared<Polycube_map>(aligned, lt, mo);
      seconds_target += std::chrono::duration<double>(Clock::now() - t0).count();
    } catch(const Error& e) {
      r.source_map.reset();
      r.target_map.reset();
      r.failure = std::string("map of a given labeling: ") + e.what();
      continue;
    }
    const il::Chart_structure ss = il::analyse_charts(gs, r.source_map->labels());
    const il::Chart_structure st = il::analyse_charts(gt, r.target_map->labels());
    const Chart_match m = match_given_charts(gs, ss, gt, st);
    if(m.target_chart_id.empty()) {
      r.failure = "the maps' boundary smoothing broke the shared structure (" + m.message + ")";
      r.source_map.reset();
      r.target_map.reset();
      continue;
    }
    r.failure.clear();
    r.pairing.source_labels = r.source_map->labels();
    r.pairing.target_labels = r.target_map->labels();
    r.pairing.source_check = il::check(gs, r.pairing.source_labels);
    r.pairing.target_check = il::check(gt, r.pairing.target_labels);
    r.pairing.source_chart_of_face = ss.chart_of_face;
    r.pairing.target_chart_of_face = m.target_chart_id;
    r.pairing.structure = compare_chart_structures(source, r.pairing.source_labels, aligned, r.pairing.target_labels,
                                                   m.target_chart_id);
    r.pairing.shared = r.pairing.structure.same;
    r.pairing.attempts = std::size_t(attempt + 1);
    r.pairing.attempt_messages.push_back("given labelings: " + std::to_string(m.candidates) +
                                         " structure match(es), the closest kept" +
                                         (attempt == 1 ? " (maps without boundary smoothing)" : ""));
    break;
  }
  r.seconds.emplace_back("source_labeling", 0.0);
  r.seconds.emplace_back("source_map", seconds_source);
  r.seconds.emplace_back("target_labeling", 0.0);
  r.seconds.emplace_back("target_map", seconds_target);
  if(!r.source_map || !r.target_map)
    return r;
  r.charts = r.pairing.structure.source_charts;
  r.corners = r.pairing.structure.source_corners;
  r.source_certified = r.source_map->certificate().bijective;
  r.target_certified = r.target_map->certificate().bijective;
  return r;
}

// The leading mesh `source` is labelled and mapped, the following mesh `aligned` (in the same
// frame) gets a labeling with the same structure and its map (compute_cross_map() steps up to
// the composition).
template <class TriangleMesh>
Cross_map_result lead_and_follow(const TriangleMesh& source, const TriangleMesh& aligned,
                                 const Cross_map_options& options, const std::vector<int>* leading_labels = nullptr)
{
  namespace ipp = internal::pair_polycube;
  using Clock = std::chrono::steady_clock;
  Cross_map_result r;
  auto t0 = Clock::now();
  auto lap = [&](const char* name) {
    const auto t1 = Clock::now();
    r.seconds.emplace_back(name, std::chrono::duration<double>(t1 - t0).count());
    t0 = t1;
  };
  // The source labeling: the automatic one; when its polycube cannot be realised, the attempts of
  // the compactness schedule one by one (the first valid labeling whose map can be built).
  // A given leading labeling replaces the automatic one.
  std::vector<std::vector<double>> schedules{options.pairing.source_labeling.compactness};
  if(!leading_labels)
    for(double c : options.pairing.source_labeling.compactness)
      schedules.push_back({c});
  double seconds_map = 0;
  for(const std::vector<double>& schedule : schedules) {
    Labeling_result ls;
    if(leading_labels) {
      ls.labels = *leading_labels;
      if(!ipp::given_labels_fit(source, ls.labels, "leading", r.failure))
        break;
      ls.check = check_polycube_labeling(source, ls.labels);
    } else {
      Labeling_options lo = options.pairing.source_labeling;
      lo.compactness = schedule;
      ls = compute_polycube_labeling(source, lo);
      if(options.pairing.min_chart_area > 0 && ls.check.valid()) {
        Chart_merge_result m = merge_small_charts(source, ls.labels, options.pairing.min_chart_area);
        if(m.merged > 0 && m.check.valid()) {
          ls.labels = std::move(m.labels);
          ls.check = m.check;
        }
      }
    }
    const auto tm = Clock::now();
    if(!ls.check.valid()) {
      r.failure = "source labeling: " + ls.check.summary();
      continue;
    }
    try {
      r.source_map = std::make_shared<Polycube_map>(source, ls.labels, options.map);
      r.failure.clear();
    } catch(const Error& e) {
      r.failure = std::string("source map: ") + e.what();
    }
    seconds_map += std::chrono::duration<double>(Clock::now() - tm).count();
    if(r.source_map)
      break;
  }
  {
    const double total = std::chrono::duration<double>(Clock::now() - t0).count();
    r.seconds.emplace_back("source_labeling", total - seconds_map);
    r.seconds.emplace_back("source_map", seconds_map);
    t0 = Clock::now();
  }
  if(!r.source_map)
    return r;
  r.source_certified = r.source_map->certificate().bijective;

  // A pairing that passes its work limit (Pair_polycube_error) ends the attempt with a failure
  // naming the step (the documented failure path: no exception out of compute_cross_map()).
  auto pairing_failed = [&](const Pair_polycube_error& e, const char* when) {
    r.failure = std::string("target labeling (pairing") + when + "): " + e.what();
    r.pairing.shared = false;
    lap("target_labeling");
  };
  try {
    r.pairing = pair_target_labeling(source, r.source_map->labels(), aligned, options.pairing);
  } catch(const Pair_polycube_error& e) {
    pairing_failed(e, "");
    return r;
  }
  // A chart the target cannot carry: the leading labeling is simplified (the chart with the
  // fewest target faces per source face merged into a neighbouring chart, the first neighbour
  // giving a valid labeling whose map can be built), its map rebuilt and the pairing redone.
  for(std::size_t removal = 0; removal < options.max_chart_removals && !r.pairing.shared; ++removal) {
    std::vector<int> merged;
    std::shared_ptr<Polycube_map> map;
    if(!ipp::simplify_leading_labeling(source, *r.source_map, r.pairing, options.map, merged, map))
      break;
    r.source_map = map;
    r.source_certified = map->certificate().bijective;
    Pair_labelings again;
    try {
      again = pair_target_labeling(source, map->labels(), aligned, options.pairing);
    } catch(const Pair_polycube_error& e) {
      pairing_failed(e, " after a chart merge");
      return r;
    }
    again.attempt_messages.insert(again.attempt_messages.begin(), "chart merged into a neighbour on the leading mesh (" +
                                                                       std::to_string(again.structure.source_charts) +
                                                                       " charts left)");
    again.attempt_messages.insert(again.attempt_messages.begin(), r.pairing.attempt_messages.begin(),
                                  r.pairing.attempt_messages.end());
    r.pairing = std::move(again);
    ++r.chart_removals;
  }
  r.pairing.seconds_source = r.seconds.front().second;
  lap("target_labeling");
  r.charts = r.pairing.structure.source_charts;
  r.corners = r.pairing.structure.source_corners;
  if(!r.pairing.shared) {
    r.failure = "no shared structure: " + (r.pairing.structure.message.empty() ? r.pairing.target_check.summary()
                                                                             : r.pairing.structure.message);
    return r;
  }
  std::vector<std::size_t> target_chart_id, kept_ids;
  std::shared_ptr<Polycube_map> kept;
  Chart_structure_comparison kept_structure;
  for(int attempt = 0; attempt < 2; ++attempt) {
    Polycube_map_options mo = options.map;
    if(attempt == 1)
      mo.boundary_smoothing_passes = 0;
    try {
      r.target_map = std::make_shared<Polycube_map>(aligned, r.pairing.target_labels, mo);
    } catch(const Error& e) {
      r.target_map.reset();
      r.failure = std::string("target map: ") + e.what();
      if(attempt == 0)
        continue;
      if(!kept)
        return r;
      r.target_map = kept;
      target_chart_id = kept_ids;
      r.pairing.structure = kept_structure;
      r.failure.clear();
      break;
    }
    const Labeling_check& tc = r.target_map->labeling_check();
    target_chart_id = ipp::carry_chart_ids(tc.chart_of_face, tc.charts, r.pairing.target_chart_of_face);
    const Chart_structure_comparison cmp =
        compare_chart_structures(source, r.source_map->labels(), aligned, r.target_map->labels(), target_chart_id);
    if(cmp.same) {
      r.pairing.structure = cmp;
      r.failure.clear();
      // An uncertified map with boundary smoothing is tried again without it.
      if(attempt == 0 && !r.target_map->certificate().bijective) {
        kept = r.target_map;
        kept_ids = target_chart_id;
        kept_structure = cmp;
        continue;
      }
      if(kept && !r.target_map->certificate().bijective) {
        r.target_map = kept;
        target_chart_id = kept_ids;
        r.pairing.structure = kept_structure;
      }
      break;
    }
    r.failure = "target map changed the structure: " + cmp.message;
    if(attempt == 1) {
      if(!kept)
        return r;
      r.target_map = kept;
      target_chart_id = kept_ids;
      r.pairing.structure = kept_structure;
      r.failure.clear();
    }
  }
  // A target map that is not certified on the nearest-chart labeling: the graph-cut labelings
  // (smoother boundaries) are tried, and kept if their map is certified with the same structure.
  if(!r.target_map->certificate().bijective && r.pairing.route == "nearest") {
    Pair_polycube_options po = options.pairing;
    po.nearest_first = false;
    Pair_labelings second = pair_target_labeling(source, r.source_map->labels(), aligned, po);
    if(second.shared) {
      try {
        auto map = std::make_shared<Polycube_map>(aligned, second.target_labels, options.map);
        const Labeling_check& tc = map->labeling_check();
        const std::vector<std::size_t> ids = ipp::carry_chart_ids(tc.chart_of_face, tc.charts, second.target_chart_of_face);
        const Chart_structure_comparison cmp =
            compare_chart_structures(source, r.source_map->labels(), aligned, map->labels(), ids);
        if(cmp.same && map->certificate().bijective) {
          second.structure = cmp;
          second.seconds_source = r.pairing.seconds_source;
          second.attempt_messages.insert(second.attempt_messages.begin(), r.pairing.attempt_messages.begin(),
                                         r.pairing.attempt_messages.end());
          r.pairing = std::move(second);
          r.target_map = map;
        }
      } catch(const Error&) {
      }
    }
  }
  lap("target_map");
  r.target_certified = r.target_map->certificate().bijective;
  return r;
}

// For every chart of one side, the chart of the other (inverse of a correspondence).
inline std::vector<std::size_t> invert_correspondence(const std::vector<std::size_t>& to, std::size_t n)
{
  std::vector<std::size_t> inv(n, std::size_t(-1));
  for(std::size_t k = 0; k < to.size(); ++k)
    if(to[k] < n)
      inv[to[k]] = k;
  return inv;
}

// A result computed with the target leading, rewritten with the source first.
inline void swap_roles(Cross_map_result& r)
{
  const std::size_t lead_charts = r.source_map ? r.source_map->number_of_charts() : 0;
  std::swap(r.source_map, r.target_map);
  std::swap(r.source_certified, r.target_certified);
  Pair_labelings& p = r.pairing;
  std::swap(p.source_labels, p.target_labels);
  std::swap(p.source_chart_of_face, p.target_chart_of_face);
  std::swap(p.source_check, p.target_check);
  std::swap(p.seconds_source, p.seconds_target);
  Chart_structure_comparison& c = p.structure;
  std::swap(c.source_charts, c.target_charts);
  std::swap(c.source_corners, c.target_corners);
  c.target_to_source_chart = invert_correspondence(c.target_to_source_chart, lead_charts);
  for(auto& s : r.seconds) {
    if(s.first.compare(0, 7, "source_") == 0)
      s.first = "target_" + s.first.substr(7);
    else if(s.first.compare(0, 7, "target_") == 0)
      s.first = "source_" + s.first.substr(7);
  }
  std::stable_sort(r.seconds.begin(), r.seconds.end(), [](const auto& a, const auto& b) {
    return a.first.compare(0, 7, "source_") == 0 && b.first.compare(0, 7, "source_") != 0;
  });
  r.leader = "target";
}
} // namespace pair_polycube
} // namespace internal
/// \endcond

/*!
\brief computes the cross map \f$C = F_T^{-1} \circ \Phi \circ F_S\f$ between two closed triangle
meshes of the same genus, and its inverse.

Steps: the target is copied and aligned with `target_to_source` (`transform_mesh()`); the source
is labelled automatically (when the polycube of the labeling cannot be realised, each value of
the compactness schedule is tried alone) and its polycube map \f$F_S\f$ computed (`compute_polycube_map()`, whose
boundary smoothing may change the labeling: the map's labeling is the one paired); the aligned
target gets a labeling with the same structure (`pair_target_labeling()`), its map \f$F_T\f$; when
the target map's smoothing changes the structure or the map is not certified, the target map is
recomputed without smoothing (the certified one of the two is kept); when it is still not certified
and the target labeling came from the nearest-chart transfer, the graph-cut routes are tried and
kept if their map is certified. When the target cannot be given the structure, charts of the
source labeling that the target does not carry are merged into neighbours
(`Cross_map_options::max_chart_removals`) and the pairing is redone. When this gives no cross map or an uncertified one and
`Cross_map_options::try_both_leaders` is set, the same steps are run with the roles exchanged (the
aligned target labelled automatically, the source labelled with its structure) and the result with
more certified maps is kept (`Cross_map_result::leader`). Given labelings
(`Cross_map_options::source_labels`, `Cross_map_options::target_labels`) replace the automatic
labeling (one given) or the labeling and the pairing (both given: the chart correspondence comes
from the two chart structures, see there).
\f$\Phi\f$ is the chart-by-chart map of `Cross_map_result`; every source vertex's image on
\f$P_T\f$ is located on the target by the inverse evaluation of \f$F_T\f$ (`Polycube_map::locate()`),
and likewise for the target vertices through \f$\Phi^{-1}\f$ and \f$F_S\f$.
\tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map (e.g.
`Surface_mesh`), copyable
\param source the source mesh
\param target the target mesh, in its own frame
\param target_to_source the alignment matrix (row-major, target to source), e.g. from `align_meshes()`
\param options the options
\return the cross map; `failure` tells which step stopped it (then the vertex images are empty),
e.g. "target labeling (pairing): ..." with the message of the `Pair_polycube_error` when the
pairing passes `Pair_polycube_options::max_work`
\throws Polycube_map_error only for invalid input meshes (a failing map or pairing is reported in `failure`)
*/
template <class TriangleMesh>
Cross_map_result compute_cross_map(const TriangleMesh& source, const TriangleMesh& target,
                                   const Affine_matrix& target_to_source,
                                   const Cross_map_options& options = Cross_map_options())
{
  namespace ipp = internal::pair_polycube;
  using Clock = std::chrono::steady_clock;
  auto t0 = Clock::now();
  TriangleMesh aligned = target;
  transform_mesh(aligned, target_to_source);
  // The source leads (its labeling is carried to the target); when that gives no cross map, or
  // an uncertified one, the aligned target leads and the better of the two is kept.
  auto score = [](const Cross_map_result& x) {
    if(!x.failure.empty() || !x.source_map || !x.target_map)
      return 0;
    return 1 + int(x.source_certified) + int(x.target_certified);
  };
  const bool given_source = bool(options.source_labels), given_target = bool(options.target_labels);
  Cross_map_result r;
  if(given_source && given_target)
    r = ipp::maps_of_given_labelings(source, aligned, options);
  else if(given_target) {
    r = ipp::lead_and_follow(aligned, source, options, &*options.target_labels);
    ipp::swap_roles(r);
  } else
    r = ipp::lead_and_follow(source, aligned, options, given_source ? &*options.source_labels : nullptr);
  double seconds_other = 0;
  if(options.try_both_leaders && !given_source && !given_target && score(r) < 3) {
    const auto ta = Clock::now();
    Cross_map_result b = ipp::lead_and_follow(aligned, source, options);
    seconds_other = std::chrono::duration<double>(Clock::now() - ta).count();
    if(score(b) > score(r)) {
      ipp::swap_roles(b);
      std::swap(r, b);
    } else if(score(r) == 0)
      r.failure += "; with the target leading: " + b.failure;
  }
  r.seconds.emplace_back("other_leader", seconds_other);
  if(score(r) == 0)
    return r;
  t0 = Clock::now();
  std::clock_t c0 = std::clock();
  auto lap = [&](const char* name) {
    const auto t1 = Clock::now();
    const std::clock_t c1 = std::clock();
    r.seconds.emplace_back(name, std::chrono::duration<double>(t1 - t0).count());
    r.cpu_seconds.emplace_back(name, double(c1 - c0) / CLOCKS_PER_SEC);
    t0 = t1;
    c0 = c1;
  };

  const std::vector<std::size_t>& t2s = r.pairing.structure.target_to_source_chart;
  r.source_to_target_chart.assign(r.source_map->number_of_charts(), std::size_t(-1));
  for(std::size_t k = 0; k < t2s.size(); ++k)
    if(t2s[k] < r.source_to_target_chart.size())
      r.source_to_target_chart[t2s[k]] = k;
  std::size_t bad_forward = 0, bad_backward = 0;
  double proj_forward = 0, proj_backward = 0;
  std::vector<Exact_predicates_inexact_constructions_kernel::Point_3> forward_on_polycube, backward_on_polycube;
  r.source_to_target = ipp::compose(*r.source_map, *r.target_map, r.source_to_target_chart, num_vertices(source),
                                    target, bad_forward, proj_forward, r.phi_of_source_refined_vertex,
                                    forward_on_polycube, r.phi_charts);
  r.target_to_source = ipp::compose(*r.target_map, *r.source_map, t2s, num_vertices(target), source, bad_backward,
                                    proj_backward, r.phi_inverse_of_target_refined_vertex, backward_on_polycube,
                                    r.phi_inverse_charts);
  lap("composition");
  r.source_on_target = ipp::repair_embedding(source, target, *r.target_map, r.source_to_target, forward_on_polycube,
                                             options.embedding_repair_rounds, options.embedding_smoothing_sweeps,
                                             options.embedding_region_rings, options.embedding_repair_passes,
                                             options.embedding_untangling_sweeps, options.embedding_relaxation_sweeps,
                                             options.embedding_untangling_cap);
  r.target_on_source = ipp::repair_embedding(target, source, *r.source_map, r.target_to_source, backward_on_polycube,
                                             options.embedding_repair_rounds, options.embedding_smoothing_sweeps,
                                             options.embedding_region_rings, options.embedding_repair_passes,
                                             options.embedding_untangling_sweeps, options.embedding_relaxation_sweeps,
                                             options.embedding_untangling_cap);
  lap("embedding_repair");
  r.charts_not_one_to_one = std::max(bad_forward, bad_backward);
  r.max_projection = std::max(proj_forward, proj_backward);
  r.bijective = r.source_certified && r.target_certified && r.charts_not_one_to_one == 0;

  r.distortion = ipp::distortion_of_embedding(source, target, r.source_to_target);
  r.inverse_distortion = ipp::distortion_of_embedding(target, source, r.target_to_source);
  lap("metrics");
  return r;
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_CROSS_MAP_H
