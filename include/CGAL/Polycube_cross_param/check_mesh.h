// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_CHECK_MESH_H
#define CGAL_POLYCUBE_CROSS_PARAM_CHECK_MESH_H

/*!
\file check_mesh.h
\brief Checking an input mesh (ALGORITHM.md section 1): the polygon soup read from a file, then
the face graph built from it, into one `Mesh_check_report`; optional repairs; the one call other
stages use, `read_and_check_mesh()`, and its throwing variant `read_closed_manifold_mesh()`.
*/

#include <CGAL/Polycube_cross_param/Mesh_check_report.h>
#include <CGAL/Polycube_cross_param/Mesh_defect.h>
#include <CGAL/Polycube_cross_param/internal/Soup_check.h>
#include <CGAL/Polycube_cross_param/read_polygon_soup_file.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <algorithm>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief Options of the input stage. Every repair is off by default: a file is never repaired
silently, and a repair never touches the file, only the mesh in memory. Each repair that is
applied is listed in `Mesh_check_report::repairs`.

Repairs run in this order: weld, drop duplicate faces, keep the largest component, drop isolated
vertices, orient, triangulate. Only welding runs when the file has invalid faces or coordinates
(out-of-range indices, repeated corners, NaN): the other repairs would have to guess.
*/
struct Mesh_input_options
{
  /// Merge vertices with bit-identical coordinates into the first one (file order); faces that
  /// collapse are removed. Default: `false`.
  bool weld_duplicate_vertices = false;
  /// Remove the vertices used by no face (the others keep their relative order). Default: `false`.
  bool drop_isolated_vertices = false;
  /// Remove every face whose vertex set repeats an earlier face's. Default: `false`.
  bool drop_duplicate_faces = false;
  /// Split faces with more than three corners (ear clipping in the plane of the face). Default: `false`.
  bool triangulate = false;
  /// Reverse faces so that neighbours agree and every closed component encloses a positive
  /// volume; not applied to a non-orientable surface. Default: `false`.
  bool orient = false;
  /// Keep only the component with most faces, and the vertices it uses. Default: `false`.
  bool keep_largest_component = false;
  /// Look for self-intersecting face pairs (exact predicates, box intersection). Default: `true`.
  bool detect_self_intersections = true;
};

namespace internal {

struct Soup_check_outcome
{
  Mesh_check_report report;
  std::vector<char> valid;
  bool is_polygon_mesh = false;
  bool all_triangles = false;
};

inline std::string plural(std::size_t n, const std::string& word)
{
  if(word == "vertex") return std::to_string(n) + (n == 1 ? " vertex" : " vertices");
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

inline void apply_repairs(Polygon_soup& soup, const Mesh_input_options& opt, Mesh_check_report& rep)
{
  auto& pts = soup.points;
  auto& polys = soup.polygons;
  std::vector<char> valid;

  // Faces keep only their valid flags; every repair below keeps `valid` all ones.
  auto all_valid = [&]() { valid.assign(polys.size(), 1); };
  all_valid();

  if(opt.drop_duplicate_faces) {
    std::vector<std::pair<Soup_polygon, std::size_t>> keys;
    for(std::size_t f = 0; f < polys.size(); ++f) {
      Soup_polygon k = polys[f];
      std::sort(k.begin(), k.end());
      keys.emplace_back(std::move(k), f);
    }
    std::sort(keys.begin(), keys.end());
    std::vector<char> keep(polys.size(), 1);
    std::size_t removed = 0;
    for(std::size_t i = 1; i < keys.size(); ++i)
      if(keys[i].first == keys[i - 1].first) { keep[keys[i].second] = 0; ++removed; }
    if(removed > 0) keep_polygons(polys, keep);
    rep.repairs.push_back("drop duplicate faces: " + plural(removed, "face") + " removed");
    all_valid();
  }
  if(opt.keep_largest_component) {
    const Soup_topology t = analyse_topology(pts.size(), polys, valid);
    if(t.components > 1) {
      const std::size_t best = static_cast<std::size_t>(
        std::max_element(t.component_faces.begin(), t.component_faces.end()) - t.component_faces.begin());
      std::vector<char> keep_f(polys.size(), 0), used_kept(pts.size(), 0), used_other(pts.size(), 0);
      for(std::size_t f = 0; f < polys.size(); ++f) {
        keep_f[f] = (t.face_component[f] == best);
        for(std::size_t v : polys[f]) (keep_f[f] ? used_kept : used_other)[v] = 1;
      }
      std::vector<char> keep_v(pts.size(), 1);
      std::size_t removed_v = 0;
      for(std::size_t v = 0; v < pts.size(); ++v)
        if(used_other[v] && !used_kept[v]) { keep_v[v] = 0; ++removed_v; }
      const std::size_t removed_f = polys.size() - t.component_faces[best];
      keep_polygons(polys, keep_f);
      keep_points(pts, polys, keep_v);
      rep.repairs.push_back("keep largest component: " + plural(t.components - 1, "component") + " removed (" +
                            plural(removed_f, "face") + ", " + plural(removed_v, "vertex") + ")");
    } else {
      rep.repairs.push_back("keep largest component: nothing to remove (one component)");
    }
    all_valid();
  }
  if(opt.drop_isolated_vertices) {
    std::vector<char> used(pts.size(), 0);
    for(const Soup_polygon& p : polys)
      for(std::size_t v : p) used[v] = 1;
    const std::size_t removed = static_cast<std::size_t>(std::count(used.begin(), used.end(), 0));
    if(removed > 0) keep_points(pts, polys, used);
    rep.repairs.push_back("drop isolated vertices: " + plural(removed, "vertex") + " removed");
  }
  if(opt.orient) {
    const Soup_topology t = analyse_topology(pts.size(), polys, valid);
    if(!t.orientable()) {
      rep.notes.push_back("orient: not applied, the surface is not orientable");
    } else {
      std::size_t reversed = 0;
      for(std::size_t f = 0; f < polys.size(); ++f)
        if(t.flip[f]) std::reverse(polys[f].begin(), polys[f].end());
      std::vector<double> volume(t.components, 0.0);
      for(std::size_t f = 0; f < polys.size(); ++f) volume[t.face_component[f]] += signed_volume6(pts, polys[f]);
      for(std::size_t f = 0; f < polys.size(); ++f) {
        const std::size_t c = t.face_component[f];
        const bool outward_flip = t.component_closed[c] && volume[c] < 0;
        if(outward_flip) std::reverse(polys[f].begin(), polys[f].end());
        reversed += (t.flip[f] != 0) != outward_flip;
      }
      rep.repairs.push_back("orient consistently: " + plural(reversed, "face") + " reversed");
    }
  }
  if(opt.triangulate) {
    std::vector<Soup_polygon> out;
    out.reserve(polys.size());
    std::size_t split = 0, made = 0;
    for(const Soup_polygon& p : polys) {
      if(p.size() <= 3) { out.push_back(p); continue; }
      ++split;
      for(const auto& t : triangulate_polygon(pts, p)) { out.push_back({t[0], t[1], t[2]}); ++made; }
    }
    polys.swap(out);
    rep.repairs.push_back("triangulate: " + plural(split, "polygon") + " split into " + plural(made, "triangle"));
  }
}

inline Soup_check_outcome check_soup(Polygon_soup& soup, const Mesh_input_options& opt, const std::string& file,
                                     bool self_intersections_on_soup)
{
  Soup_check_outcome oc;
  Mesh_check_report& rep = oc.report;
  rep.file = file;
  rep.file_vertices = soup.points.size();
  rep.file_faces = soup.polygons.size();
  auto& pts = soup.points;
  auto& polys = soup.polygons;

  if(opt.weld_duplicate_vertices) {
    const auto [merged, dropped] = weld_points(pts, polys);
    std::string r = "weld duplicate vertices: " + plural(merged, "vertex") + " merged";
    if(dropped > 0) r += ", " + plural(dropped, "collapsed face") + " removed";
    rep.repairs.push_back(r);
  }
  Polygon_validity val = validate_polygons(pts, polys);
  const bool other_repairs = opt.drop_duplicate_faces || opt.keep_largest_component || opt.drop_isolated_vertices ||
                             opt.orient || opt.triangulate;
  if(other_repairs) {
    if(val.all_valid() && !polys.empty()) {
      apply_repairs(soup, opt, rep);
      val = validate_polygons(pts, polys);
    } else if(!val.all_valid()) {
      rep.notes.push_back("repairs other than welding not applied: the file has invalid vertices or faces");
    }
  }

  rep.vertices = pts.size();
  oc.valid = val.valid;
  const std::vector<char>& valid = oc.valid;
  for(char v : valid) rep.faces += (v != 0);
  std::vector<Mesh_defect_entry>& d = rep.defects;
  d = val.defects;
  if(polys.empty())
    d.push_back({Mesh_defect::empty_mesh, 0, plural(pts.size(), "vertex") + " and no face"});

  const Soup_topology t = analyse_topology(pts.size(), polys, valid);
  rep.edges = t.edges;
  rep.components = t.components;
  rep.border_cycles_count = t.border_cycles;
  const Mesh_defect_entry dup_faces = find_duplicate_faces(polys, valid);
  if(dup_faces.count > 0) d.push_back(dup_faces);
  if(t.non_manifold_edges > 0) d.push_back({Mesh_defect::non_manifold_edges, t.non_manifold_edges, t.example_nm_edge});
  if(t.non_manifold_vertices > 0)
    d.push_back({Mesh_defect::non_manifold_vertices, t.non_manifold_vertices, t.example_nm_vertex});
  if(!t.orientable())
    d.push_back({Mesh_defect::non_orientable, t.non_orientable_components, t.example_non_orientable});
  else if(t.inconsistent_edges > 0)
    d.push_back({Mesh_defect::inconsistent_orientation, t.inconsistent_edges, t.example_inconsistent});
  {
    Mesh_defect_entry e{Mesh_defect::not_triangles, 0, ""};
    for(std::size_t f = 0; f < polys.size(); ++f)
      if(valid[f] && polys[f].size() > 3 && e.count++ == 0)
        e.example = "face " + std::to_string(f) + " (" + std::to_string(polys[f].size()) + " corners)";
    if(e.count > 0) d.push_back(e);
    oc.all_triangles = (e.count == 0);
  }
  if(t.border_cycles > 0) d.push_back({Mesh_defect::border_cycles, t.border_cycles, t.example_border});
  if(t.components > 1) d.push_back({Mesh_defect::several_components, t.components, t.example_components});

  rep.geometry_checked = (val.invalid_points == 0);
  if(!rep.geometry_checked) {
    rep.notes.push_back("degenerate faces and self-intersections not checked: some coordinates are not finite");
  } else {
    const Mesh_defect_entry deg = find_degenerate_faces(pts, polys, valid);
    if(deg.count > 0) d.push_back(deg);
  }

  std::vector<char> used(pts.size(), 0);
  for(const Soup_polygon& p : polys)
    for(std::size_t v : p)
      if(v < pts.size()) used[v] = 1;
  {
    Mesh_defect_entry e{Mesh_defect::isolated_vertices, 0, ""};
    for(std::size_t v = 0; v < pts.size(); ++v)
      if(!used[v] && e.count++ == 0) e.example = "vertex " + std::to_string(v);
    if(e.count > 0) d.push_back(e);
  }
  {
    const auto groups = coincident_point_groups(pts, used);
    Mesh_defect_entry e{Mesh_defect::duplicate_points, 0, ""};
    for(const auto& g : groups) e.count += g.size() - 1;
    if(!groups.empty())
      e.example = "vertices " + std::to_string(groups[0][0]) + " and " + std::to_string(groups[0][1]) + " at " +
                  point_string(pts[groups[0][0]]);
    if(e.count > 0) d.push_back(e);
  }
  if(self_intersections_on_soup && opt.detect_self_intersections && rep.geometry_checked) {
    const auto pairs = soup_self_intersections(pts, polys, valid);
    if(!pairs.empty())
      d.push_back({Mesh_defect::self_intersections, pairs.size(),
                   "faces " + std::to_string(pairs[0].first) + " and " + std::to_string(pairs[0].second)});
  }

  if(rep.faces > 0) {
    const long long chi = static_cast<long long>(t.used_vertices) - static_cast<long long>(t.edges) +
                          static_cast<long long>(t.faces);
    rep.euler_characteristic = chi;
    if(val.all_valid() && t.manifold() && t.orientable() && dup_faces.count == 0) {
      const long long g2 = 2 * static_cast<long long>(t.components) - static_cast<long long>(t.border_cycles) - chi;
      if(g2 >= 0 && g2 % 2 == 0) rep.genus = static_cast<int>(g2 / 2);
    }
  }
  oc.is_polygon_mesh = val.all_valid() && !polys.empty() && dup_faces.count == 0 && t.manifold() && t.orientable() &&
                       t.inconsistent_edges == 0;
  std::stable_sort(d.begin(), d.end(), [](const Mesh_defect_entry& a, const Mesh_defect_entry& b) {
    return static_cast<int>(a.code) < static_cast<int>(b.code);
  });
  return oc;
}

inline void insert_defect(Mesh_check_report& rep, const Mesh_defect_entry& e)
{
  auto it = std::find_if(rep.defects.begin(), rep.defects.end(),
                         [&](const Mesh_defect_entry& x) { return static_cast<int>(x.code) > static_cast<int>(e.code); });
  rep.defects.insert(it, e);
}

} // namespace internal

/*!
\brief checks a polygon soup, after applying the repairs `options` asks for to it (in memory).

Finds invalid coordinates and faces, duplicate faces, non-manifold edges and vertices,
orientability and consistent orientation, faces that are not triangles, border cycles,
components, degenerate faces, isolated vertices, duplicate points, self-intersections (exact
predicates), and computes the Euler characteristic and the genus.
\param soup the soup; the repairs modify it
\param options the repairs to apply and the checks to run
\param file the file name the report names (may be empty)
\return the report
*/
inline Mesh_check_report check_polygon_soup(Polygon_soup& soup, const Mesh_input_options& options = {},
                                            const std::string& file = "")
{
  return internal::check_soup(soup, options, file, true).report;
}

namespace internal {

template <class PolygonMesh>
Mesh_check_report check_and_build(Polygon_soup& soup, const Soup_reading& rd, const std::string& path, PolygonMesh& out,
                                  const Mesh_input_options& options)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  CGAL::clear(out);
  if(!rd.ok) {
    Mesh_check_report rep;
    rep.file = path;
    rep.format = rd.format;
    rep.file_vertices = soup.points.size();
    rep.file_faces = soup.polygons.size();
    rep.notes = rd.notes;
    rep.defects.push_back(rd.error);
    return rep;
  }
  internal::Soup_check_outcome oc = internal::check_soup(soup, options, path, false);
  Mesh_check_report& rep = oc.report;
  rep.format = rd.format;
  if(rd.welded_points > 0)
    rep.notes.insert(rep.notes.begin(), "STL: " + internal::plural(rd.welded_points, "corner") +
                                          " welded onto bit-identical corners while reading");
  rep.notes.insert(rep.notes.begin(), rd.notes.begin(), rd.notes.end());

  bool mesh_si_done = false;
  if(oc.is_polygon_mesh && PMP::is_polygon_soup_a_polygon_mesh(soup.polygons)) {
    using VPM = typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type;
    using Point = typename boost::property_traits<VPM>::value_type;
    std::vector<Point> points;
    points.reserve(soup.points.size());
    for(const auto& p : soup.points) points.emplace_back(p[0], p[1], p[2]);
    PMP::polygon_soup_to_polygon_mesh(points, soup.polygons, out);
    rep.mesh_built = true;
    if(!rep.has(Mesh_defect::isolated_vertices) && !CGAL::is_valid_polygon_mesh(out)) // CGAL rejects isolated vertices
      rep.notes.push_back("internal: the built mesh is not a valid polygon mesh");

    using face_descriptor = typename boost::graph_traits<PolygonMesh>::face_descriptor;
    using halfedge_descriptor = typename boost::graph_traits<PolygonMesh>::halfedge_descriptor;
    std::vector<halfedge_descriptor> cycles;
    PMP::extract_boundary_cycles(out, std::back_inserter(cycles));
    using Cc_map = typename boost::property_map<PolygonMesh, CGAL::dynamic_face_property_t<std::size_t>>::type;
    Cc_map cc = get(CGAL::dynamic_face_property_t<std::size_t>(), out);
    const std::size_t n_cc = PMP::connected_components(out, cc);
    if(cycles.size() != rep.border_cycles_count || n_cc != rep.components)
      rep.notes.push_back("internal: the mesh has " + std::to_string(cycles.size()) + " border cycles and " +
                          std::to_string(n_cc) + " components, the soup analysis found " +
                          std::to_string(rep.border_cycles_count) + " and " + std::to_string(rep.components));

    if(options.detect_self_intersections && rep.geometry_checked && CGAL::is_triangle_mesh(out)) {
      std::vector<std::pair<face_descriptor, face_descriptor>> pairs, real;
      PMP::self_intersections(faces(out), out, std::back_inserter(pairs));
      for(const auto& p : pairs)
        if(p.first != p.second) real.push_back(p); // (f, f) marks a degenerate face, reported apart
      if(!real.empty()) {
        std::size_t i = 0, a = 0, b = 0;
        for(face_descriptor f : faces(out)) {
          if(f == real[0].first) a = i;
          if(f == real[0].second) b = i;
          ++i;
        }
        internal::insert_defect(rep, {Mesh_defect::self_intersections, real.size(),
                                      "faces " + std::to_string((std::min)(a, b)) + " and " + std::to_string((std::max)(a, b))});
      }
      mesh_si_done = true;
    }
  } else if(oc.is_polygon_mesh) {
    rep.notes.push_back("internal: CGAL does not accept the soup as a polygon mesh; no mesh built");
  }
  if(!mesh_si_done && options.detect_self_intersections && rep.geometry_checked) {
    const auto pairs = internal::soup_self_intersections(soup.points, soup.polygons, oc.valid);
    if(!pairs.empty())
      internal::insert_defect(rep, {Mesh_defect::self_intersections, pairs.size(),
                                    "faces " + std::to_string(pairs[0].first) + " and " + std::to_string(pairs[0].second)});
  }
  return rep;
}

} // namespace internal

/*!
\brief reads a mesh file, checks it, applies the requested repairs in memory, and fills a face graph.

This is the entry point of the pipeline's input stage. The file is read as a polygon soup in its
own vertex order (`read_polygon_soup_file()`), the soup is repaired and checked
(`check_polygon_soup()`), and when it is a valid, consistently oriented polygon mesh it is
converted into `out` with `CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh()`:
vertex `i` of `out` is point `i` of the soup and face `j` is polygon `j`. The built mesh is
then checked again: its self-intersections with
`CGAL::Polygon_mesh_processing::self_intersections()` (for a triangle mesh), and its border
cycles and components with CGAL's functions, which must agree with the soup's.

\tparam PolygonMesh a model of `MutableFaceGraph` with an internal vertex point map, e.g.
`CGAL::Surface_mesh<CGAL::Epick::Point_3>`
\param path the file (OFF, OBJ, PLY, STL); it is only read
\param out the mesh; cleared, then filled when `report.mesh_built` is `true` (it holds polygons
when the file has polygons and `options.triangulate` is `false`)
\param options the repairs and checks
\return the report; `report.is_usable_closed_manifold()` tells whether `out` can enter the pipeline
*/
template <class PolygonMesh>
Mesh_check_report read_and_check_mesh(const std::string& path, PolygonMesh& out, const Mesh_input_options& options = {})
{
  Polygon_soup soup;
  const Soup_reading rd = read_polygon_soup_file(path, soup);
  return internal::check_and_build(soup, rd, path, out, options);
}

/*!
\brief checks a mesh held in memory as the bytes of a file, as `read_and_check_mesh()` does for a file.
\tparam PolygonMesh as for `read_and_check_mesh()`
\param bytes the content of the file
\param format the format: `"off"`, `"obj"`, `"ply"` or `"stl"`
\param out the mesh
\param options the repairs and checks
\param name the name the report uses for the content
\return the report
*/
template <class PolygonMesh>
Mesh_check_report read_and_check_mesh_from_bytes(const std::string& bytes, const std::string& format, PolygonMesh& out,
                                                 const Mesh_input_options& options = {}, const std::string& name = "")
{
  Polygon_soup soup;
  const Soup_reading rd = read_polygon_soup_from_bytes(bytes, format, soup, name);
  return internal::check_and_build(soup, rd, name, out, options);
}

/*!
\brief reads a mesh file that must be a usable closed manifold triangle mesh, or throws.

Same as `read_and_check_mesh()`, for programs and stages that cannot go on with a defective mesh.
\tparam PolygonMesh as for `read_and_check_mesh()`
\param path the file
\param out the mesh
\param options the repairs and checks
\return the report (it may hold warnings: duplicate points, self-intersections)
\throws Mesh_input_error with the primary defect as code, when `is_usable_closed_manifold()` is false
*/
template <class PolygonMesh>
Mesh_check_report read_closed_manifold_mesh(const std::string& path, PolygonMesh& out,
                                            const Mesh_input_options& options = {})
{
  Mesh_check_report rep = read_and_check_mesh(path, out, options);
  if(!rep.is_usable_closed_manifold()) {
    const std::optional<Mesh_defect> p = rep.primary_defect();
    std::string msg = rep.primary_message();
    std::size_t others = 0;
    for(const Mesh_defect_entry& e : rep.defects)
      if(!p || e.code != *p) ++others;
    if(others > 0) msg += " (and " + internal::plural(others, "other defect") + ")";
    throw Mesh_input_error(p ? *p : Mesh_defect::empty_mesh, path, msg);
  }
  return rep;
}

/*!
\brief checks that two usable meshes have the same genus, as the same-genus pipeline requires.
\param source the report of the source mesh
\param target the report of the target mesh
\throws Mesh_input_error with code `Mesh_defect::genus_mismatch` when the genera differ or are unknown
*/
inline void check_same_genus(const Mesh_check_report& source, const Mesh_check_report& target)
{
  if(source.genus && target.genus && *source.genus == *target.genus) return;
  auto g = [](const Mesh_check_report& r) { return r.genus ? std::to_string(*r.genus) : std::string("unknown"); };
  throw Mesh_input_error(Mesh_defect::genus_mismatch, source.file,
                         source.file + " and " + target.file + ": " + mesh_defect_message(Mesh_defect::genus_mismatch) +
                           " (" + g(source) + " and " + g(target) + ")");
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_CHECK_MESH_H
