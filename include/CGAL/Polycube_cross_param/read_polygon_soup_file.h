// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_READ_POLYGON_SOUP_FILE_H
#define CGAL_POLYCUBE_CROSS_PARAM_READ_POLYGON_SOUP_FILE_H

/*!
\file read_polygon_soup_file.h
\brief Tolerant readers of OFF, OBJ, PLY and STL files into a polygon soup, which keep the file's
vertex order and report a `Mesh_defect` instead of crashing on broken files.
*/

#include <CGAL/Polycube_cross_param/Mesh_defect.h>
#include <CGAL/Polycube_cross_param/internal/Soup_readers.h>

#include <array>
#include <cstddef>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief A polygon soup as read from a file: points in the file's order and polygons as lists of
point indices, in the file's order.

No check is made while reading: an index may be out of range (`invalid_index` marks an OBJ index
that cannot be resolved, such as 0 or a negative index before the first vertex), a coordinate may
be NaN, a polygon may have fewer than three corners. `check_polygon_soup()` finds all of that.
*/
struct Polygon_soup
{
  /// A point: its three coordinates as read (`double`).
  using Point = std::array<double, 3>;
  /// A polygon: the indices of its corners in `points`, in the file's order.
  using Polygon = std::vector<std::size_t>;

  /// The index stored for a corner whose index in the file cannot be resolved.
  static constexpr std::size_t invalid_index = (std::numeric_limits<std::size_t>::max)();

  std::vector<Point> points;     ///< the vertices, in the file's order
  std::vector<Polygon> polygons; ///< the faces, in the file's order
};

/*!
\brief The outcome of reading a file into a `Polygon_soup`.
*/
struct Soup_reading
{
  bool ok = false;           ///< `true` when the whole file could be parsed
  Mesh_defect_entry error;   ///< when `ok` is `false`: why (`cannot_open_file`, `unknown_format`, `empty_file`, `truncated_file` or `malformed_file`) and where
  std::string format;        ///< the format recognised, e.g. `"OFF"`, `"PLY binary_little_endian"`, `"STL binary"`
  std::vector<std::string> notes; ///< what was read but ignored, e.g. `"12 OBJ line elements (l) ignored"`
  std::size_t welded_points = 0;  ///< STL only: corners merged because their coordinates are bit-identical
};

/*!
\brief reads a polygon soup from the bytes of a file in a given format.

Formats: `"off"` (OFF and its variants `NOFF`, `COFF`, `STOFF`, `4OFF`, comments anywhere, also
before the header), `"obj"` (`v` and `f` with `v`, `v/vt`, `v//vn`, `v/vt/vn` corners and
negative indices; `vt`, `vn`, `l`, `p`, groups and materials ignored), `"ply"` (ASCII, binary
little and big endian; any element and property layout; `vertex_indices` or `vertex_index`
lists), `"stl"` (ASCII and binary; corners with bit-identical coordinates are merged into one
vertex, NaN corners never, in the order of their first occurrence).

\param bytes the content of the file
\param format the format, case-insensitive (the file extension without dot)
\param soup the soup, cleared and then filled; on failure it holds what was read before the error
\param file the file name used in notes (may be empty)
\return whether the content could be parsed, the format and what was ignored
*/
inline Soup_reading read_polygon_soup_from_bytes(const std::string& bytes, const std::string& format,
                                                 Polygon_soup& soup, const std::string& file = "")
{
  Soup_reading r;
  soup.points.clear();
  soup.polygons.clear();
  internal::Soup_reader_result res;
  const std::string f = internal::to_lower(format);
  if(bytes.empty()) {
    r.error = {Mesh_defect::empty_file, 0, file.empty() ? std::string("the content") : file};
    r.format = f;
    return r;
  }
  if(f == "off")
    res = internal::read_off(bytes, soup.points, soup.polygons);
  else if(f == "obj")
    res = internal::read_obj(bytes, soup.points, soup.polygons);
  else if(f == "ply")
    res = internal::read_ply(bytes, soup.points, soup.polygons);
  else if(f == "stl")
    res = internal::read_stl(bytes, soup.points, soup.polygons);
  else {
    r.error = {Mesh_defect::unknown_format, 0,
               "extension '" + format + "' (supported: off, obj, ply, stl)"};
    return r;
  }
  r.ok = res.ok;
  r.format = res.format;
  r.notes = res.notes;
  r.welded_points = res.welded;
  if(!res.ok)
    r.error = {res.code, 0, res.where};
  return r;
}

/*!
\brief reads a mesh file (OFF, OBJ, PLY or STL, chosen by the extension) into a polygon soup.

The file is only read, never written. See `read_polygon_soup_from_bytes()` for the formats.
\param path the file
\param soup the soup, cleared and then filled
\return whether the file could be read and parsed, the format and what was ignored
*/
inline Soup_reading read_polygon_soup_file(const std::string& path, Polygon_soup& soup)
{
  soup.points.clear();
  soup.polygons.clear();
  std::ifstream in(path, std::ios::binary);
  if(!in) {
    Soup_reading r;
    r.error = {Mesh_defect::cannot_open_file, 0, path};
    return r;
  }
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if(in.bad()) {
    Soup_reading r;
    r.error = {Mesh_defect::cannot_open_file, 0, path + " (read error)"};
    return r;
  }
  const std::string::size_type dot = path.find_last_of('.');
  const std::string::size_type slash = path.find_last_of("/\\");
  std::string ext;
  if(dot != std::string::npos && (slash == std::string::npos || dot > slash))
    ext = path.substr(dot + 1);
  return read_polygon_soup_from_bytes(bytes, ext, soup, path);
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_READ_POLYGON_SOUP_FILE_H
