// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_MESH_DEFECT_H
#define CGAL_POLYCUBE_CROSS_PARAM_MESH_DEFECT_H

/*!
\file Mesh_defect.h
\brief The error codes of the input stage: one code per defect a mesh file can have, a message
and a stable name per code, the precedence that picks the code a program reports, and the
exception `Mesh_input_error`.
*/

#include <CGAL/Polycube_cross_param/Error.h>

#include <cstddef>
#include <string>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief The defects of an input mesh file, one code per defect.

The numeric order of the codes is their <b>precedence</b>: when a report holds several fatal
defects, the one with the smallest value is the primary defect, the one a program names in its
error message and carries in `Mesh_input_error::code()`. The order goes from "the file cannot be
read at all" through "the polygons are not valid" and "the surface is not a manifold" to "the
surface is a manifold but not a single closed triangle mesh", because an earlier defect usually
causes or hides the later ones (a duplicated face makes its edges non-manifold, a non-manifold
edge makes the orientation undefined). The last codes are warnings (see `is_fatal()`): they are
reported but a mesh with only warnings is usable.
*/
enum class Mesh_defect : int {
  cannot_open_file = 1,     ///< the file does not exist or cannot be read
  unknown_format,           ///< the extension or the header names no supported format (OFF, OBJ, PLY, STL)
  empty_file,               ///< the file has no content at all
  truncated_file,           ///< the file ends before the data its header announces
  malformed_file,           ///< a token or a line cannot be parsed
  empty_mesh,               ///< the file was read but holds no face
  invalid_coordinates,      ///< a vertex has a NaN or infinite coordinate
  index_out_of_range,       ///< a face refers to a vertex that does not exist
  polygon_too_small,        ///< a face has fewer than three corners
  face_repeats_vertex,      ///< a face uses the same vertex twice
  duplicate_faces,          ///< several faces use the same set of vertices
  non_manifold_edges,       ///< an edge has more than two incident faces
  non_manifold_vertices,    ///< the faces around a vertex form more than one fan
  non_orientable,           ///< no consistent orientation exists (e.g. a Moebius strip)
  inconsistent_orientation, ///< orientable, but neighbouring faces are oriented oppositely
  not_triangles,            ///< some faces have more than three corners
  border_cycles,            ///< the surface is open: it has border cycles
  several_components,       ///< the surface has more than one connected component
  degenerate_faces,         ///< some faces have zero area (collinear or coincident corners)
  isolated_vertices,        ///< some vertices are used by no face
  duplicate_points,         ///< distinct vertices have bit-identical positions (warning)
  self_intersections,       ///< some pairs of faces intersect (warning: never fatal alone)
  genus_mismatch            ///< two meshes that must have the same genus do not
};

/// The number of codes of `Mesh_defect`; the codes are the integers 1 to this number.
constexpr int number_of_mesh_defects = static_cast<int>(Mesh_defect::genus_mismatch);

/*!
\brief returns the human-readable description of a defect (one sentence fragment, no file name).
\param d the defect
\return the message, never empty for a valid code
*/
inline const char* mesh_defect_message(Mesh_defect d)
{
  switch(d) {
  case Mesh_defect::cannot_open_file: return "the file cannot be opened";
  case Mesh_defect::unknown_format: return "the file format is not supported (OFF, OBJ, PLY, STL)";
  case Mesh_defect::empty_file: return "the file is empty";
  case Mesh_defect::truncated_file: return "the file ends before the data its header announces";
  case Mesh_defect::malformed_file: return "the file contains text or data that cannot be parsed";
  case Mesh_defect::empty_mesh: return "the file holds no face";
  case Mesh_defect::invalid_coordinates: return "vertices with NaN or infinite coordinates";
  case Mesh_defect::index_out_of_range: return "faces referring to vertices that do not exist";
  case Mesh_defect::polygon_too_small: return "faces with fewer than three corners";
  case Mesh_defect::face_repeats_vertex: return "faces using the same vertex twice";
  case Mesh_defect::duplicate_faces: return "faces repeating the vertex set of another face";
  case Mesh_defect::non_manifold_edges: return "non-manifold edges (more than two incident faces)";
  case Mesh_defect::non_manifold_vertices: return "non-manifold vertices (faces around the vertex form several fans)";
  case Mesh_defect::non_orientable: return "the surface is not orientable";
  case Mesh_defect::inconsistent_orientation: return "edges where the two incident faces are oriented inconsistently";
  case Mesh_defect::not_triangles: return "faces that are not triangles";
  case Mesh_defect::border_cycles: return "the surface is not closed: border cycles";
  case Mesh_defect::several_components: return "the surface has several connected components";
  case Mesh_defect::degenerate_faces: return "degenerate faces (zero area)";
  case Mesh_defect::isolated_vertices: return "isolated vertices (used by no face)";
  case Mesh_defect::duplicate_points: return "distinct vertices at identical positions";
  case Mesh_defect::self_intersections: return "pairs of intersecting faces (self-intersections)";
  case Mesh_defect::genus_mismatch: return "the two meshes have different genus";
  }
  return "";
}

/*!
\brief returns the stable identifier of a defect, as used in JSON reports (e.g. `"border_cycles"`).
\param d the defect
\return the identifier, never empty for a valid code
*/
inline const char* mesh_defect_name(Mesh_defect d)
{
  switch(d) {
  case Mesh_defect::cannot_open_file: return "cannot_open_file";
  case Mesh_defect::unknown_format: return "unknown_format";
  case Mesh_defect::empty_file: return "empty_file";
  case Mesh_defect::truncated_file: return "truncated_file";
  case Mesh_defect::malformed_file: return "malformed_file";
  case Mesh_defect::empty_mesh: return "empty_mesh";
  case Mesh_defect::invalid_coordinates: return "invalid_coordinates";
  case Mesh_defect::index_out_of_range: return "index_out_of_range";
  case Mesh_defect::polygon_too_small: return "polygon_too_small";
  case Mesh_defect::face_repeats_vertex: return "face_repeats_vertex";
  case Mesh_defect::duplicate_faces: return "duplicate_faces";
  case Mesh_defect::non_manifold_edges: return "non_manifold_edges";
  case Mesh_defect::non_manifold_vertices: return "non_manifold_vertices";
  case Mesh_defect::non_orientable: return "non_orientable";
  case Mesh_defect::inconsistent_orientation: return "inconsistent_orientation";
  case Mesh_defect::not_triangles: return "not_triangles";
  case Mesh_defect::border_cycles: return "border_cycles";
  case Mesh_defect::several_components: return "several_components";
  case Mesh_defect::degenerate_faces: return "degenerate_faces";
  case Mesh_defect::isolated_vertices: return "isolated_vertices";
  case Mesh_defect::duplicate_points: return "duplicate_points";
  case Mesh_defect::self_intersections: return "self_intersections";
  case Mesh_defect::genus_mismatch: return "genus_mismatch";
  }
  return "";
}

/*!
\brief tells whether a defect makes a mesh unusable as a closed manifold triangle mesh.

Duplicate points (coincident but topologically distinct vertices) and self-intersections are
warnings: every stage tolerates them, and they are fatal only for the optional TetGen route.
\param d the defect
\return `false` for `duplicate_points` and `self_intersections`, `true` otherwise
*/
inline bool is_fatal(Mesh_defect d)
{
  return d != Mesh_defect::duplicate_points && d != Mesh_defect::self_intersections;
}

/*!
\brief One defect found in a mesh: its code, how many elements have it, and one example element.
*/
struct Mesh_defect_entry
{
  Mesh_defect code = Mesh_defect::malformed_file; ///< the defect
  std::size_t count = 0;   ///< the number of offending elements (faces, edges, vertices, pairs, cycles, components)
  std::string example;     ///< one offending element, e.g. `"face 12 (vertices 3 8 8)"` or `"line 7"`
};

/*!
\brief The exception thrown when an input mesh cannot be used.

Its `kind()` is always `Failure_kind::bad_input` (exit status 2); `code()` is the primary defect
(the fatal defect of highest precedence, see `Mesh_defect`).
*/
class Mesh_input_error : public Error
{
public:
  /*!
  \brief constructs the error.
  \param code the primary defect
  \param file the file the defect was found in (may be empty)
  \param message the complete message (it should name the file, the count and an example)
  */
  Mesh_input_error(Mesh_defect code, const std::string& file, const std::string& message)
    : Error(Failure_kind::bad_input, message), code_(code), file_(file)
  {}

  /// \return the primary defect.
  Mesh_defect code() const noexcept { return code_; }

  /// \return the file the defect was found in.
  const std::string& file() const noexcept { return file_; }

private:
  Mesh_defect code_;
  std::string file_;
};

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_MESH_DEFECT_H
