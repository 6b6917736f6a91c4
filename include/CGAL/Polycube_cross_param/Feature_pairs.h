// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_FEATURE_PAIRS_H
#define CGAL_POLYCUBE_CROSS_PARAM_FEATURE_PAIRS_H

/*!
\file Feature_pairs.h
\brief The feature file (pairs of corresponding points on the source and target meshes): parsing
with `file:line` errors, and location of each pair on the two surfaces.

Format (UTF-8 text; a leading byte-order mark, blank lines and CRLF line ends are allowed):
- `#` starts a comment, on its own line or after the values;
- every other line is one pair, either `i j` (0-based vertex indices of the source and of the
  target, in the files' own vertex order) or `x0 y0 z0 x1 y1 z1` (a point near the source and a
  point near the target, each snapped to the nearest point of its surface, which is a face and
  barycentric coordinates, not the nearest vertex);
- one form per file. A line with another number of values, a value that is not a finite number
  (for indices: not an integer >= 0), a line of the other form, or an index not below the
  mesh's vertex count is an error of kind `Failure_kind::bad_input` naming `file:line`.
*/

#include <CGAL/Polycube_cross_param/Cross_parameterization_error.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/// The form of the lines of a feature file.
enum class Feature_form {
  none,           ///< the file has no pair
  vertex_indices, ///< `i j` lines: vertex indices
  points          ///< `x0 y0 z0 x1 y1 z1` lines: points to snap on the surfaces
};

/// One pair as written in a feature file, before it is located on the meshes.
struct Feature_record
{
  int line = 0;                 ///< the 1-based line of the file
  std::size_t source_index = 0; ///< the source vertex index (form `vertex_indices`)
  std::size_t target_index = 0; ///< the target vertex index (form `vertex_indices`)
  std::array<double, 3> source_point{{0, 0, 0}}; ///< the point near the source (form `points`)
  std::array<double, 3> target_point{{0, 0, 0}}; ///< the point near the target (form `points`)
};

/// The content of a feature file: its name (for messages), its form and its pairs in file order.
struct Feature_file
{
  std::string name;                       ///< the file name used in messages
  Feature_form form = Feature_form::none; ///< the form of every line
  std::vector<Feature_record> pairs;      ///< the pairs, in file order
};

namespace internal {

inline bool parse_finite_double(const std::string& token, double& value)
{
  const char* s = token.c_str();
  char* end = nullptr;
  errno = 0;
  value = std::strtod(s, &end);
  return end != s && *end == '\0' && errno != ERANGE && std::isfinite(value);
}

inline bool parse_index(const std::string& token, std::size_t& value)
{
  if(token.empty() || token.size() > 19)
    return false;
  for(char c : token)
    if(c < '0' || c > '9')
      return false;
  value = static_cast<std::size_t>(std::stoull(token));
  return true;
}

} // namespace internal

/*!
\brief parses a feature file from a stream (the format is described in `Feature_pairs.h`).
\param in the stream, read to its end
\param name the file name used in error messages
\return the pairs and their form (`Feature_form::none` when there is no pair)
\throws Cross_parameterization_error with code `bad_token_count`, `not_a_number` or `mixed_forms`,
        its message starting with `name:line: `
*/
inline Feature_file parse_feature_pairs(std::istream& in, const std::string& name)
{
  using Code = Cross_parameterization_error_code;
  Feature_file out;
  out.name = name;
  std::string text;
  int line_number = 0;
  while(std::getline(in, text)) {
    ++line_number;
    if(line_number == 1 && text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0)
      text.erase(0, 3);
    const std::size_t hash = text.find('#');
    if(hash != std::string::npos)
      text.erase(hash);
    std::istringstream tokens(text); // splits on spaces, tabs and the '\r' of CRLF
    std::vector<std::string> t;
    for(std::string s; tokens >> s;)
      t.push_back(s);
    if(t.empty())
      continue;
    Feature_form form;
    if(t.size() == 2)
      form = Feature_form::vertex_indices;
    else if(t.size() == 6)
      form = Feature_form::points;
    else
      throw Cross_parameterization_error(Code::bad_token_count,
                                         "found " + std::to_string(t.size()) + " values", name,
                                         line_number);
    if(out.form != Feature_form::none && form != out.form)
      throw Cross_parameterization_error(
          Code::mixed_forms,
          std::string("this line is a ") + (form == Feature_form::points ? "point" : "index") +
              " pair, the first pair (line " + std::to_string(out.pairs.front().line) + ") is not",
          name, line_number);
    out.form = form;
    Feature_record r;
    r.line = line_number;
    if(form == Feature_form::vertex_indices) {
      for(int k = 0; k < 2; ++k)
        if(!internal::parse_index(t[k], k == 0 ? r.source_index : r.target_index))
          throw Cross_parameterization_error(
              Code::not_a_number, "'" + t[k] + "' is not a vertex index (an integer >= 0)", name,
              line_number);
    } else {
      for(int k = 0; k < 6; ++k)
        if(!internal::parse_finite_double(t[k], k < 3 ? r.source_point[k] : r.target_point[k - 3]))
          throw Cross_parameterization_error(
              Code::not_a_number, "'" + t[k] + "' is not a finite number", name, line_number);
    }
    out.pairs.push_back(r);
  }
  return out;
}

/*!
\brief reads a feature file (the format is described in `Feature_pairs.h`).
\param path the file
\return the pairs and their form
\throws Cross_parameterization_error with code `cannot_open_file`, or as `parse_feature_pairs()`
*/
inline Feature_file read_feature_file(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if(!in)
    throw Cross_parameterization_error(Cross_parameterization_error_code::cannot_open_file, "",
                                       path);
  return parse_feature_pairs(in, path);
}

/*!
\brief A feature pair located on the two meshes: a face and barycentric coordinates on each.
\tparam TriangleMesh a model of `FaceListGraph`
*/
template <class TriangleMesh> struct Located_feature_pair
{
  /// the location type on a mesh (a face and its three barycentric coordinates)
  using Location = CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, double>;
  /// the point type of the meshes
  using Point = typename boost::property_traits<
      typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type;

  Location source;    ///< the location on the source mesh
  Location target;    ///< the location on the target mesh
  Point source_point; ///< the point on the source surface
  Point target_point; ///< the point on the target surface
  int line = 0;       ///< the 1-based line of the feature file it comes from (0 if none)
};

namespace internal {

template <class TriangleMesh>
std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>
vertices_in_order(const TriangleMesh& tm)
{
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> out;
  for(auto v : vertices(tm))
    out.push_back(v);
  return out;
}

template <class TriangleMesh>
typename Located_feature_pair<TriangleMesh>::Location locate_feature_vertex(
    std::size_t index,
    const std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& vs,
    const TriangleMesh& tm, const char* which, const Feature_file& file, int line)
{
  if(index >= vs.size())
    throw Cross_parameterization_error(Cross_parameterization_error_code::index_out_of_range,
                                       std::string(which) + " index " + std::to_string(index) +
                                           ", the " + which + " mesh has " +
                                           std::to_string(vs.size()) + " vertices",
                                       file.name, line);
  const auto v = vs[index];
  if(halfedge(v, tm) == boost::graph_traits<TriangleMesh>::null_halfedge() ||
     face(halfedge(v, tm), tm) == boost::graph_traits<TriangleMesh>::null_face()) {
    // locate_vertex needs an incident face: a border halfedge may be stored, look for a face
    for(auto h : CGAL::halfedges_around_target(v, tm))
      if(face(h, tm) != boost::graph_traits<TriangleMesh>::null_face())
        return CGAL::Polygon_mesh_processing::locate_vertex<double>(v, face(h, tm), tm);
    throw Cross_parameterization_error(Cross_parameterization_error_code::index_out_of_range,
                                       std::string(which) + " vertex " + std::to_string(index) +
                                           " is in no face",
                                       file.name, line);
  }
  return CGAL::Polygon_mesh_processing::locate_vertex<double>(v, tm);
}

} // namespace internal

/*!
\brief locates the pairs of a feature file on the source and target meshes.

Index pairs name the vertices in the order of `vertices(mesh)`, which for a `Surface_mesh` read
from a file is the file's own vertex order. Point pairs are snapped to the nearest point of each
surface (`Polygon_mesh_processing::locate_with_AABB_tree()`): a face and barycentric coordinates.
\tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
\param file the parsed feature file
\param source the source mesh
\param target the target mesh
\return one located pair per record, in file order
\throws Cross_parameterization_error with code `index_out_of_range` (`file:line`), or `empty_mesh`
        when points must be snapped onto a mesh without faces
*/
template <class TriangleMesh>
std::vector<Located_feature_pair<TriangleMesh>> locate_feature_pairs(const Feature_file& file,
                                                                     const TriangleMesh& source,
                                                                     const TriangleMesh& target)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Pair = Located_feature_pair<TriangleMesh>;
  using Point = typename Pair::Point;
  std::vector<Pair> out;
  if(file.form == Feature_form::vertex_indices) {
    const auto sv = internal::vertices_in_order(source);
    const auto tv = internal::vertices_in_order(target);
    for(const Feature_record& r : file.pairs) {
      Pair p;
      p.line = r.line;
      p.source =
          internal::locate_feature_vertex(r.source_index, sv, source, "source", file, r.line);
      p.target =
          internal::locate_feature_vertex(r.target_index, tv, target, "target", file, r.line);
      p.source_point = get(CGAL::vertex_point, source, sv[r.source_index]);
      p.target_point = get(CGAL::vertex_point, target, tv[r.target_index]);
      out.push_back(p);
    }
  } else if(file.form == Feature_form::points) {
    using VPM = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type;
    using Tree = CGAL::AABB_tree<
        CGAL::AABB_traits<typename CGAL::Kernel_traits<Point>::Kernel,
                          CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, VPM>>>;
    if(faces(source).empty() || faces(target).empty())
      throw Cross_parameterization_error(Cross_parameterization_error_code::empty_mesh,
                                         "feature points cannot be snapped", file.name);
    Tree source_tree, target_tree;
    PMP::build_AABB_tree(source, source_tree);
    PMP::build_AABB_tree(target, target_tree);
    for(const Feature_record& r : file.pairs) {
      Pair p;
      p.line = r.line;
      p.source = PMP::locate_with_AABB_tree(
          Point(r.source_point[0], r.source_point[1], r.source_point[2]), source_tree, source);
      p.target = PMP::locate_with_AABB_tree(
          Point(r.target_point[0], r.target_point[1], r.target_point[2]), target_tree, target);
      p.source_point = PMP::construct_point(p.source, source);
      p.target_point = PMP::construct_point(p.target, target);
      out.push_back(p);
    }
  }
  return out;
}

/*!
\brief reads a feature file and locates its pairs on the source and target meshes.
\tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
\param path the feature file
\param source the source mesh
\param target the target mesh
\return one located pair per line of the file that holds a pair, in file order
\throws Cross_parameterization_error as `read_feature_file()` and `locate_feature_pairs()`
*/
template <class TriangleMesh>
std::vector<Located_feature_pair<TriangleMesh>>
read_feature_pairs(const std::string& path, const TriangleMesh& source, const TriangleMesh& target)
{
  return locate_feature_pairs(read_feature_file(path), source, target);
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_FEATURE_PAIRS_H
