// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Entry header of the package: the package overview and the one-call entry point
// CGAL::polycube_cross_parameterize() (issue 6 item 1).
#ifndef CGAL_POLYCUBE_CROSS_PARAMETERIZE_H
#define CGAL_POLYCUBE_CROSS_PARAMETERIZE_H

/*!
\file polycube_cross_parameterize.h
\brief Entry header of the Polycube_cross_param package: polycube-based cross-parameterization
of two closed triangle meshes (Fan, Jin, Feng and Sun 2005), and its one-call entry point
`CGAL::polycube_cross_parameterize()`.

The package is organised in stages (see the user manual); each stage has its own header under
<tt>CGAL/Polycube_cross_param/</tt> and can be used alone:

- <tt>Error.h</tt>: the exception type and exit-status conventions shared by all stages.
- <tt>check_mesh.h</tt>: reading and checking input meshes.
- <tt>Feature_pairs.h</tt>, <tt>Alignment.h</tt>: feature files and the alignment of the target
  onto the source.
- <tt>Polycube_labeling.h</tt>, <tt>Polycube_map.h</tt>, <tt>Pair_polycube.h</tt>,
  <tt>Cross_map.h</tt>: one polycube structure for both meshes, the two polycube maps and the
  cross map.
- <tt>Shape_interpolation.h</tt>, <tt>Morph_output.h</tt>, <tt>Morph_gltf.h</tt>: morphing.
- <tt>Implicit_shapes.h</tt>: the package's own test and default shapes (implicit functions)
  and their deterministic meshing with CGAL Mesh_3 (not included here: Mesh_3 is heavy).

This header includes the stages the entry point needs (alignment and cross map).
*/

#include <CGAL/Polycube_cross_param/Alignment.h>
#include <CGAL/Polycube_cross_param/Cross_map.h>
#include <CGAL/Polycube_cross_param/Cross_parameterization_error.h>
#include <CGAL/Polycube_cross_param/Error.h>
#include <CGAL/Polycube_cross_param/Feature_cross_map.h>
#include <CGAL/Polycube_cross_param/Feature_pairs.h>
#include <CGAL/Polycube_cross_param/User_polycube_map.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief Options of `CGAL::polycube_cross_parameterize()`, with their defaults.
*/
struct Cross_parameterization_options
{
  /// How the target is aligned onto the source: a user matrix wins, then the feature pairs (at
  /// least 3), then the automatic alignment (default) or the identity (see `align_meshes()`).
  Alignment_options alignment;
  /// Feature pairs (`read_feature_file()` or `parse_feature_pairs()`); empty by default. They are
  /// located on the meshes and used for the alignment; then the feature-constrained cross map
  /// (`compute_feature_cross_map()`: compatible patch layouts on the source polycube) replaces
  /// the vertex images, embedding qualities and distortions of the cross map when it can be
  /// built (else the plain cross map is kept and
  /// `Cross_parameterization_result::feature_layout_failure` says why), and the error on the
  /// features is measured (`Cross_parameterization_result::feature_max_error`). A compatible
  /// remeshing through the same map takes `feature_layout_warp()` of
  /// `Cross_parameterization_result::feature_map` as its `source_polycube_warp`.
  Feature_file features;
  /// Options of `compute_feature_cross_map()` when there are feature pairs.
  Feature_cross_map_options feature_map;
  /// Options of the paired labeling and of the two polycube maps.
  Cross_map_options cross_map;
  /// One user polycube for both meshes (e.g. `read_polycube()` of a file), with the source's
  /// orientation (its X, Y, Z are the source's; position and scale are free). Unset by default:
  /// the structure comes from the source's automatic labeling. When set, the source and the
  /// aligned target are each labelled with its structure (`label_mesh_from_polycube()`), and
  /// the cross map takes both labelings (`Cross_map_options::source_labels` and `target_labels`,
  /// which replace those of `cross_map`).
  std::optional<Polycube> polycube;
  /// Options of `label_mesh_from_polycube()` when `polycube` is set.
  User_polycube_options user_polycube;
};

/*!
\brief The size and genus of one input mesh.
*/
struct Cross_parameterization_mesh_summary
{
  std::size_t vertices = 0; ///< number of vertices
  std::size_t faces = 0;    ///< number of faces
  int genus = 0;            ///< genus, from the Euler characteristic of the closed connected mesh
  double diagonal = 0;      ///< length of the bounding-box diagonal
};

/*!
\brief What `CGAL::polycube_cross_parameterize()` computed and how long each stage took.

Indices: `cross_map.source_to_target[i]` is the image of the i-th vertex of `vertices(source)`,
its `face` the index of a face in the order of `faces(target)`; likewise for
`cross_map.target_to_source`. The cross map is computed on internal copies
(`CGAL::Surface_mesh`) whose i-th vertex and j-th face are the i-th vertex and j-th face of the
inputs, and its barycentric coordinates follow the corners of the copies' faces (from
`halfedge(f)` of the copy; the same order as the input for a `Surface_mesh` built from a file); the
property maps of `CGAL::polycube_cross_parameterize()` use the input's own corner order. The two
polycube maps of `cross_map` are defined on these copies (the target's moved by the alignment).
*/
struct Cross_parameterization_result
{
  Cross_parameterization_mesh_summary source; ///< the source mesh
  Cross_parameterization_mesh_summary target; ///< the target mesh
  Alignment alignment;                        ///< the alignment used (target to source)
  std::size_t feature_pairs = 0;              ///< number of feature pairs located on the meshes
  /// Largest distance between the image of a source feature point under the cross map (the
  /// barycentric combination of the images of its face's corners) and its target partner, over
  /// the target's bounding-box diagonal; empty without feature pairs or when the map was not
  /// computed. With the feature-constrained map it is that map's error
  /// (`Feature_cross_map_result::feature_max_error`, about 1e-9 when the layouts hold).
  std::optional<double> feature_max_error;
  /// The same error for the plain cross map (before the feature layouts); empty as `feature_max_error`.
  std::optional<double> feature_max_error_without_layout;
  /// Whether the vertex images of `cross_map` are those of the feature-constrained map.
  bool feature_layout = false;
  /// Why the feature-constrained map could not be built ("" when it was, or without feature pairs).
  std::string feature_layout_failure;
  /// The feature-constrained map when it was built (`feature_layout` true): its layouts, their
  /// optimisation reports and its own step times. Its vertex images and distortions are also
  /// copied into `cross_map`.
  std::optional<Feature_cross_map_result> feature_map;
  /// The cross map (labelings, polycube maps, vertex images, distortion, its own step times).
  /// With a feature layout (`feature_layout` true) its vertex images, embedding qualities and
  /// distortions are those of the feature-constrained map (`feature_map`).
  Cross_map_result cross_map;
  /// Both polycube maps certified bijective and the polycube correspondence one to one
  /// (`Cross_map_result::bijective`).
  bool bijective = false;
  /// The stage that stopped the computation (`"source_labeling"`, `"source_map"`,
  /// `"target_labeling"`, `"target_map"`; with a user polycube also
  /// `"source_polycube_labeling"`, `"target_polycube_labeling"`), "" when the cross map was computed.
  std::string failed_stage;
  /// Why it stopped, in words ("" when the cross map was computed).
  std::string failure;
  /// Wall-clock seconds per stage in order: `input`, `alignment`, with a user polycube
  /// `source_polycube_labeling` and `target_polycube_labeling`, then the steps of the cross map
  /// (`source_labeling`, `source_map`, `target_labeling`, `target_map`, `composition`, ...), then
  /// `features` and `feature_layout` when there are feature pairs.
  std::vector<std::pair<std::string, double>> seconds;
  /// Total wall-clock seconds.
  double total_seconds = 0;

  /// \return whether the vertex images were computed (they may still be uncertified: see `bijective`).
  bool computed() const { return failure.empty() && !cross_map.source_to_target.empty(); }
};

/// \cond SKIP_IN_MANUAL
namespace internal {
namespace cross_parameterize {

using Work_kernel = Exact_predicates_inexact_constructions_kernel;
using Work_mesh = Surface_mesh<Work_kernel::Point_3>;

// A copy of a face graph as a Surface_mesh: vertex i is the i-th of vertices(tm), face j the j-th
// of faces(tm) (polygon_soup_to_polygon_mesh adds vertices and faces in order), and for face j the
// position in the input face of each corner of the copy (from halfedge(f) on both).
struct Copy
{
  Work_mesh mesh;
  std::vector<std::array<int, 3>> corner_in_input; // copy corner k of face j is input corner [j][k]
};

template <class TriangleMesh, class VertexPointMap, class VertexIndexMap>
Copy copy_mesh(const TriangleMesh& tm, const VertexPointMap& vpm, const VertexIndexMap& vim, const char* which)
{
  using Code = Cross_parameterization_error_code;
  Copy c;
  const std::size_t nv = static_cast<std::size_t>(std::distance(vertices(tm).begin(), vertices(tm).end()));
  std::vector<std::size_t> order(nv, std::size_t(-1)); // vertex index map value -> rank in vertices(tm)
  std::vector<Work_kernel::Point_3> points;
  points.reserve(nv);
  std::size_t rank = 0;
  for(auto v : vertices(tm)) {
    const std::size_t id = static_cast<std::size_t>(get(vim, v));
    if(id >= nv)
      throw Cross_parameterization_error(Code::not_closed_triangle_mesh, std::string(which) + ": bad vertex index map");
    order[id] = rank++;
    const auto& p = get(vpm, v);
    points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  std::vector<std::vector<std::size_t>> polygons;
  for(auto f : faces(tm)) {
    std::vector<std::size_t> poly;
    for(auto v : vertices_around_face(halfedge(f, tm), tm))
      poly.push_back(order[static_cast<std::size_t>(get(vim, v))]);
    if(poly.size() != 3)
      throw Cross_parameterization_error(Code::not_closed_triangle_mesh,
                                         std::string(which) + ": face " + std::to_string(polygons.size()) + " has " +
                                             std::to_string(poly.size()) + " vertices");
    // vertices_around_face starts at target(halfedge(f)): rotate to source(h), target(h), target(next(h))
    std::rotate(poly.begin(), poly.begin() + 2, poly.end());
    polygons.push_back(poly);
  }
  if(polygons.empty() || !Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons))
    throw Cross_parameterization_error(Code::not_closed_triangle_mesh,
                                       std::string(which) + (polygons.empty() ? ": no face" : ": not an oriented manifold"));
  // Built twice at most: when the copy's halfedge(f) does not start at the input's first corner,
  // the polygons are rotated so that both corner orders agree (same barycentric coordinates).
  const std::vector<std::vector<std::size_t>> input = polygons;
  for(int round = 0; round < 2; ++round) {
    CGAL::clear(c.mesh);
    Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, c.mesh);
    if(num_faces(c.mesh) != polygons.size() || num_vertices(c.mesh) != nv || !CGAL::is_closed(c.mesh))
      throw Cross_parameterization_error(Code::not_closed_triangle_mesh,
                                         std::string(which) + (CGAL::is_closed(c.mesh) ? ": isolated vertices" : ": has a border"));
    c.corner_in_input.assign(polygons.size(), {{0, 1, 2}});
    bool same = true;
    std::size_t j = 0;
    for(auto f : faces(c.mesh)) {
      int k = 0;
      const auto h = halfedge(f, c.mesh);
      for(auto v : {source(h, c.mesh), target(h, c.mesh), target(next(h, c.mesh), c.mesh)}) {
        const auto& poly = input[j];
        const auto it = std::find(poly.begin(), poly.end(), static_cast<std::size_t>(v));
        c.corner_in_input[j][std::size_t(k)] = static_cast<int>(it - poly.begin());
        same = same && c.corner_in_input[j][std::size_t(k)] == k;
        ++k;
      }
      ++j;
    }
    if(same || round == 1)
      break;
    // Euler::add_face starts halfedge(f) at a fixed position c of the polygon: put input[0] there.
    for(std::size_t f = 0; f < polygons.size(); ++f) {
      polygons[f] = input[f];
      std::rotate(polygons[f].begin(), polygons[f].begin() + (3 - c.corner_in_input[f][0]) % 3, polygons[f].end());
    }
  }
  return c;
}

// Number of connected components (faces joined across edges) and genus of a closed mesh.
inline std::pair<std::size_t, int> components_and_genus(const Work_mesh& m)
{
  std::vector<std::size_t> parent(num_faces(m));
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&](std::size_t x) {
    while(parent[x] != x)
      x = parent[x] = parent[parent[x]];
    return x;
  };
  for(auto e : edges(m)) {
    const auto h = halfedge(e, m);
    const std::size_t a = find(std::size_t(face(h, m))), b = find(std::size_t(face(opposite(h, m), m)));
    if(a != b)
      parent[a] = b;
  }
  std::size_t n = 0;
  for(std::size_t f = 0; f < parent.size(); ++f)
    n += (find(f) == f);
  const long euler = long(num_vertices(m)) - long(num_edges(m)) + long(num_faces(m));
  return {n, int((2 - euler) / 2)};
}

inline double diagonal(const Work_mesh& m)
{
  const Bbox_3 b = bbox_3(m.points().begin(), m.points().end());
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

// A writable property map that drops what it is given (the overload without output maps).
template <class TriangleMesh>
struct Discard_map
{
  using key_type = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using value_type = Polygon_mesh_processing::Face_location<TriangleMesh, double>;
  using reference = value_type;
  using category = boost::writable_property_map_tag;
  friend void put(const Discard_map&, const key_type&, const value_type&) {}
};

// The stage of compute_cross_map() a failure message comes from.
inline std::string stage_of_failure(const std::string& failure)
{
  auto starts = [&](const char* p) { return failure.rfind(p, 0) == 0; };
  if(starts("source labeling"))
    return "source_labeling";
  if(starts("source map"))
    return "source_map";
  if(starts("no shared structure"))
    return "target_labeling";
  if(starts("target map"))
    return "target_map";
  return "cross_map";
}

} // namespace cross_parameterize
} // namespace internal
/// \endcond

} // namespace Polycube_cross_param

/*!
\brief computes a cross-parameterization of two closed triangle meshes of the same genus through
one polycube structure, and writes the image of every source vertex on the target and of every
target vertex on the source into property maps.

Stages (ALGORITHM.md sections 2-5): both meshes are copied and checked (one closed, connected,
manifold triangle mesh each, same genus); the feature pairs of the options are located on them;
the target is aligned onto the source (`Polycube_cross_param::align_meshes()`: user matrix, else
feature pairs, else automatic); then `Polycube_cross_param::compute_cross_map()` labels the source,
gives the aligned target a labeling with the same chart structure, computes and certifies both
polycube maps and composes \f$C = F_T^{-1} \circ \Phi \circ F_S\f$ and its inverse. With a user
polycube (`Cross_parameterization_options::polycube`), both labelings come from it instead
(`Polycube_cross_param::label_mesh_from_polycube()` on the source and on the aligned target) and
the cross map matches their chart structures.

A failure of the method (no valid labeling, no shared structure, a polycube that cannot be
realised) is not an exception: `failed_stage` and `failure` of the result say which stage stopped
and why, and the property maps are not written. A computed map that is not certified bijective
is written, with `bijective` false.

\tparam TriangleMesh a model of `FaceListGraph` (e.g. `CGAL::Surface_mesh`)
\tparam SourceImageMap a model of `WritablePropertyMap` with key
`boost::graph_traits<TriangleMesh>::vertex_descriptor` and value
`CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, double>` (a face of the target and
barycentric coordinates in the order `source(h)`, `target(h)`, `target(next(h))` of
`h = halfedge(f)`)
\tparam TargetImageMap the same for target vertices (faces of the source)
\tparam NamedParameters1 a sequence of named parameters for the source
\tparam NamedParameters2 a sequence of named parameters for the target
\param source_mesh the source mesh
\param target_mesh the target mesh, in its own frame
\param source_images receives, for every source vertex, its image on the target
\param target_images receives, for every target vertex, its image on the source
\param options alignment, feature pairs and the cross map's options
\param np1 an optional sequence of named parameters among: `vertex_point_map` (default
`get(CGAL::vertex_point, source_mesh)`), `vertex_index_map` (default an initialized vertex index map)
\param np2 the same for the target
\return what was computed, the alignment, the cross map with its certificates and distortion, and
the seconds per stage
\throws Polycube_cross_param::Cross_parameterization_error with code `not_closed_triangle_mesh` or
`genus_mismatch` (kind `bad_input`), or as `read_feature_file()`/`locate_feature_pairs()`
(`index_out_of_range` with `file:line`) and `align_meshes()`
\throws Polycube_cross_param::User_polycube_error or Polycube_cross_param::Polycube_error as
`label_mesh_from_polycube()` for a user polycube that does not fit (e.g. another genus)
*/
template <class TriangleMesh, class SourceImageMap, class TargetImageMap,
          class NamedParameters1 = parameters::Default_named_parameters,
          class NamedParameters2 = parameters::Default_named_parameters>
Polycube_cross_param::Cross_parameterization_result
polycube_cross_parameterize(const TriangleMesh& source_mesh, const TriangleMesh& target_mesh, SourceImageMap source_images,
                            TargetImageMap target_images,
                            const Polycube_cross_param::Cross_parameterization_options& options =
                                Polycube_cross_param::Cross_parameterization_options(),
                            const NamedParameters1& np1 = parameters::default_values(),
                            const NamedParameters2& np2 = parameters::default_values())
{
  namespace pcp = Polycube_cross_param;
  namespace icp = Polycube_cross_param::internal::cross_parameterize;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using Code = pcp::Cross_parameterization_error_code;
  using Clock = std::chrono::steady_clock;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;

  const auto start = Clock::now();
  auto t0 = start;
  pcp::Cross_parameterization_result r;
  auto lap = [&](const char* name) {
    const auto t1 = Clock::now();
    r.seconds.emplace_back(name, std::chrono::duration<double>(t1 - t0).count());
    t0 = t1;
  };

  const auto vpm1 = choose_parameter(get_parameter(np1, internal_np::vertex_point),
                                     get_const_property_map(vertex_point, source_mesh));
  const auto vpm2 = choose_parameter(get_parameter(np2, internal_np::vertex_point),
                                     get_const_property_map(vertex_point, target_mesh));
  const auto vim1 = CGAL::get_initialized_vertex_index_map(source_mesh, np1);
  const auto vim2 = CGAL::get_initialized_vertex_index_map(target_mesh, np2);
  const icp::Copy s = icp::copy_mesh(source_mesh, vpm1, vim1, "source");
  const icp::Copy t = icp::copy_mesh(target_mesh, vpm2, vim2, "target");
  auto summarize = [](const icp::Copy& c, const char* which) {
    pcp::Cross_parameterization_mesh_summary m;
    m.vertices = num_vertices(c.mesh);
    m.faces = num_faces(c.mesh);
    const auto cg = icp::components_and_genus(c.mesh);
    if(cg.first != 1)
      throw pcp::Cross_parameterization_error(Code::not_closed_triangle_mesh,
                                              std::string(which) + " has " + std::to_string(cg.first) + " components");
    m.genus = cg.second;
    m.diagonal = icp::diagonal(c.mesh);
    return m;
  };
  r.source = summarize(s, "source");
  r.target = summarize(t, "target");
  if(r.source.genus != r.target.genus)
    throw pcp::Cross_parameterization_error(Code::genus_mismatch, "source genus " + std::to_string(r.source.genus) +
                                                                      ", target genus " + std::to_string(r.target.genus));
  const auto pairs = pcp::locate_feature_pairs(options.features, s.mesh, t.mesh);
  r.feature_pairs = pairs.size();
  lap("input");

  r.alignment = pcp::align_meshes(s.mesh, t.mesh, pairs, options.alignment);
  lap("alignment");

  pcp::Cross_map_options cross_options = options.cross_map;
  if(options.polycube) {
    // Both meshes labelled with the user polycube's structure: the source as it is, the target
    // moved by the alignment (the polycube has the source's orientation).
    const pcp::User_polycube_labeling ls = pcp::label_mesh_from_polycube(s.mesh, *options.polycube, options.user_polycube);
    lap("source_polycube_labeling");
    icp::Work_mesh aligned = t.mesh;
    for(auto v : vertices(aligned)) {
      const auto& p = aligned.point(v);
      const std::array<double, 3> q = pcp::transform_point(r.alignment.matrix, {{p.x(), p.y(), p.z()}});
      aligned.point(v) = icp::Work_kernel::Point_3(q[0], q[1], q[2]);
    }
    const pcp::User_polycube_labeling lt = pcp::label_mesh_from_polycube(aligned, *options.polycube, options.user_polycube);
    lap("target_polycube_labeling");
    for(const auto* l : {&ls, &lt})
      if(!l->pairing.shared) {
        const bool src = (l == &ls);
        r.failed_stage = src ? "source_polycube_labeling" : "target_polycube_labeling";
        r.failure = std::string(src ? "source" : "target") +
                    " labeling from the user polycube does not have its structure: " + pcp::structure_problem(*l);
        r.total_seconds = std::chrono::duration<double>(Clock::now() - start).count();
        return r;
      }
    cross_options.source_labels = ls.labels;
    cross_options.target_labels = lt.labels;
  }
  r.cross_map = pcp::compute_cross_map(s.mesh, t.mesh, r.alignment.matrix, cross_options);
  for(const auto& st : r.cross_map.seconds)
    r.seconds.push_back(st);
  t0 = Clock::now();
  r.failure = r.cross_map.failure;
  if(!r.failure.empty() || r.cross_map.source_to_target.empty()) {
    if(r.failure.empty())
      r.failure = "the cross map has no vertex image";
    r.failed_stage = icp::stage_of_failure(r.failure);
    r.total_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return r;
  }
  r.bijective = r.cross_map.bijective;

  if(!pairs.empty()) {
    double worst = 0;
    for(const auto& p : pairs) {
      const auto h = halfedge(p.source.first, s.mesh);
      const std::size_t vs[3] = {std::size_t(source(h, s.mesh)), std::size_t(target(h, s.mesh)),
                                 std::size_t(target(next(h, s.mesh), s.mesh))};
      double q[3] = {0, 0, 0};
      for(int k = 0; k < 3; ++k) {
        const auto& image = r.cross_map.source_to_target[vs[k]].point;
        for(int a = 0; a < 3; ++a)
          q[a] += p.source.second[std::size_t(k)] * image[a];
      }
      const auto& g = p.target_point;
      worst = (std::max)(worst, std::sqrt(CGAL::square(q[0] - g.x()) + CGAL::square(q[1] - g.y()) +
                                          CGAL::square(q[2] - g.z())));
    }
    r.feature_max_error_without_layout = r.target.diagonal > 0 ? worst / r.target.diagonal : worst;
    r.feature_max_error = r.feature_max_error_without_layout;
    lap("features");
    // The feature-constrained map (patch layouts on the source polycube), when it can be built.
    try {
      pcp::Feature_cross_map_result f = pcp::compute_feature_cross_map(s.mesh, t.mesh, r.cross_map, pairs, options.feature_map);
      r.cross_map.source_to_target = f.source_to_target;
      r.cross_map.target_to_source = f.target_to_source;
      r.cross_map.distortion = f.distortion;
      r.cross_map.inverse_distortion = f.inverse_distortion;
      r.cross_map.source_on_target = f.source_on_target;
      r.cross_map.target_on_source = f.target_on_source;
      r.feature_max_error = f.feature_max_error;
      r.feature_layout = true;
      r.feature_map = std::move(f);
    } catch(const pcp::Error& e) {
      r.feature_layout_failure = e.what();
    }
    lap("feature_layout");
  }

  // The property maps, in the caller's descriptors and corner order.
  std::vector<face_descriptor> source_faces(faces(source_mesh).begin(), faces(source_mesh).end());
  std::vector<face_descriptor> target_faces(faces(target_mesh).begin(), faces(target_mesh).end());
  auto write = [](const std::vector<pcp::Surface_location>& images, const TriangleMesh& from,
                  const std::vector<face_descriptor>& to_faces, const icp::Copy& to, auto& out) {
    std::size_t i = 0;
    for(vertex_descriptor v : vertices(from)) {
      const pcp::Surface_location& l = images[i++];
      std::array<double, 3> b{{0, 0, 0}};
      for(std::size_t k = 0; k < 3; ++k)
        b[std::size_t(to.corner_in_input[l.face][k])] = l.barycentric[k];
      put(out, v, std::make_pair(to_faces[l.face], b));
    }
  };
  write(r.cross_map.source_to_target, source_mesh, target_faces, t, source_images);
  write(r.cross_map.target_to_source, target_mesh, source_faces, s, target_images);
  r.total_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

/*!
\brief computes a cross-parameterization of two closed triangle meshes of the same genus (as the
overload with property maps) and returns it; the vertex images are in
`Cross_parameterization_result::cross_map` (`source_to_target`, `target_to_source`, indexed by the
order of `vertices()`).
\tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
\param source_mesh the source mesh
\param target_mesh the target mesh, in its own frame
\param options alignment, feature pairs and the cross map's options
\return what was computed (see the other overload)
\throws Polycube_cross_param::Cross_parameterization_error as the other overload
*/
template <class TriangleMesh>
Polycube_cross_param::Cross_parameterization_result
polycube_cross_parameterize(const TriangleMesh& source_mesh, const TriangleMesh& target_mesh,
                            const Polycube_cross_param::Cross_parameterization_options& options =
                                Polycube_cross_param::Cross_parameterization_options())
{
  using Sink = Polycube_cross_param::internal::cross_parameterize::Discard_map<TriangleMesh>;
  return polycube_cross_parameterize(source_mesh, target_mesh, Sink(), Sink(), options);
}

} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAMETERIZE_H
