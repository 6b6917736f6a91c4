// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_ERROR_H
#define CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_ERROR_H

#include <CGAL/Polycube_cross_param/Error.h>

#include <array>
#include <string>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief The reasons why a polycube, a polycube file or a query on a polycube is rejected.

Every code has its own message, given by `message(Polycube_error_code)`.
*/
enum class Polycube_error_code : int {
  too_few_grid_lines = 1,   ///< an axis has fewer than two grid lines (no cell)
  non_finite_grid_line,     ///< a grid-line coordinate is infinite or NaN
  unsorted_grid_lines,      ///< the grid lines of an axis are not strictly increasing
  grid_line_count_mismatch, ///< new grid lines for an axis do not have the old count
  empty,                    ///< the polycube has no voxel
  voxel_outside_grid,       ///< a voxel index lies outside the grid
  duplicate_voxel,          ///< a voxel is listed twice
  edge_contact,             ///< two voxels touch only along a grid edge (non-manifold edge)
  vertex_contact,           ///< the surface is non-manifold at a grid vertex
  disconnected,             ///< the voxels are not face-connected (several surface components)
  cavity,                   ///< the voxels enclose an empty region (several surface components)
  cannot_open_file,         ///< a polycube file cannot be opened for reading or writing
  bad_header,               ///< the first line of a polycube file is not the expected header
  bad_token,                ///< a token of a polycube file is not a number of the expected type
  truncated_file,           ///< a polycube file ends, or a line ends, before the expected data
  unexpected_content,       ///< a polycube file has an unknown keyword or extra tokens
  write_failed,             ///< writing a polycube file failed
  invalid_structure,        ///< a combinatorial polycube structure is inconsistent
  invalid_point,            ///< a point on the polycube names no squarelet or has s,t outside [0,1]
  point_not_on_surface,     ///< a 3D point is not on the polycube surface
  grid_too_large            ///< the grid has too many cells (see `Polycube::max_cells_per_axis`)
};

/*!
\brief returns the message of a polycube error code.
\param code the error code
\return a short, human-readable sentence describing the code
*/
inline const char* message(Polycube_error_code code)
{
  switch(code) {
  case Polycube_error_code::too_few_grid_lines: return "an axis has fewer than two grid lines";
  case Polycube_error_code::non_finite_grid_line: return "a grid-line coordinate is not finite";
  case Polycube_error_code::unsorted_grid_lines: return "grid lines are not strictly increasing";
  case Polycube_error_code::grid_line_count_mismatch: return "wrong number of grid lines for the axis";
  case Polycube_error_code::empty: return "the polycube has no voxel";
  case Polycube_error_code::voxel_outside_grid: return "a voxel lies outside the grid";
  case Polycube_error_code::duplicate_voxel: return "a voxel is listed twice";
  case Polycube_error_code::edge_contact: return "two voxels touch only along a grid edge (non-manifold surface)";
  case Polycube_error_code::vertex_contact: return "the surface is non-manifold at a grid vertex";
  case Polycube_error_code::disconnected: return "the voxels are not face-connected";
  case Polycube_error_code::cavity: return "the voxels enclose a cavity";
  case Polycube_error_code::cannot_open_file: return "cannot open the polycube file";
  case Polycube_error_code::bad_header: return "the file does not start with the polycube header";
  case Polycube_error_code::bad_token: return "a token is not a number of the expected type";
  case Polycube_error_code::truncated_file: return "the data ends before what was announced";
  case Polycube_error_code::unexpected_content: return "unexpected content";
  case Polycube_error_code::write_failed: return "writing the polycube file failed";
  case Polycube_error_code::invalid_structure: return "the combinatorial polycube structure is inconsistent";
  case Polycube_error_code::invalid_point: return "invalid point on the polycube";
  case Polycube_error_code::point_not_on_surface: return "the point is not on the polycube surface";
  case Polycube_error_code::grid_too_large: return "the grid has too many cells";
  }
  return "unknown polycube error";
}

/*!
\brief Exception thrown when a polycube, a polycube file or a query on a polycube is invalid.

It is always of kind `Failure_kind::bad_input`. Besides its code it carries where the problem is:
the file line (`line()`), the axis (`axis()`) and the grid element (`element()`), as documented
per code:
- grid-line codes: `axis()` and `grid_line_index()` (the first offending line);
- `voxel_outside_grid`, `duplicate_voxel`: `element()` is the voxel;
- `edge_contact`: the grid edge from grid vertex `element()` to `element()` plus one along `axis()`;
- `vertex_contact`: `element()` is the grid vertex;
- `disconnected`, `cavity`: `element()` is a cell of the second component found;
- file codes: `line()` is the 1-based line number (0 when not from a file).
*/
class Polycube_error : public Error
{
public:
  /*!
  \brief constructs an error.
  \param code what is wrong
  \param detail what and where, appended to the code's message (may be empty)
  \param line the 1-based line of a file, 0 when the error does not come from a file
  \param axis the axis (0, 1, 2 for X, Y, Z) concerned, or -1
  \param element a voxel or grid vertex concerned (see the class description)
  \param grid_line_index the index of the offending grid line, or -1
  */
  Polycube_error(Polycube_error_code code, const std::string& detail = std::string(), int line = 0,
                 int axis = -1, const std::array<int, 3>& element = {{-1, -1, -1}},
                 int grid_line_index = -1)
    : Error(Failure_kind::bad_input, compose(code, detail, line)), code_(code), detail_(detail), line_(line),
      axis_(axis), element_(element), grid_line_index_(grid_line_index)
  {}

  /// \return the error code.
  Polycube_error_code code() const noexcept { return code_; }
  /// \return the detail given at construction (the message without the code's sentence).
  const std::string& detail() const noexcept { return detail_; }
  /// \return the 1-based line number in the file, 0 when the error does not come from a file.
  int line() const noexcept { return line_; }
  /// \return the axis concerned (0, 1, 2), or -1.
  int axis() const noexcept { return axis_; }
  /// \return the voxel or grid vertex concerned, or (-1,-1,-1).
  const std::array<int, 3>& element() const noexcept { return element_; }
  /// \return the index of the offending grid line, or -1.
  int grid_line_index() const noexcept { return grid_line_index_; }

private:
  static std::string compose(Polycube_error_code code, const std::string& detail, int line)
  {
    std::string s = "polycube: ";
    if(line > 0)
      s += "line " + std::to_string(line) + ": ";
    s += message(code);
    if(!detail.empty())
      s += ": " + detail;
    return s;
  }

  Polycube_error_code code_;
  std::string detail_;
  int line_;
  int axis_;
  std::array<int, 3> element_;
  int grid_line_index_;
};

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_ERROR_H
