// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_IO_H
#define CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_IO_H

#include <CGAL/Polycube_cross_param/Polycube.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

namespace internal {

inline std::vector<std::string> polycube_tokens(const std::string& line)
{
  const std::string text = line.substr(0, line.find('#'));
  std::istringstream in(text);
  std::vector<std::string> out;
  for(std::string t; in >> t;)
    out.push_back(t);
  return out;
}

inline bool parse_int(const std::string& t, int& v)
{
  const char* end = t.data() + t.size();
  const std::from_chars_result r = std::from_chars(t.data(), end, v);
  return r.ec == std::errc() && r.ptr == end;
}

inline bool parse_double(const std::string& t, double& v)
{
  const char* b = t.data();
  const char* end = b + t.size();
  if(b != end && *b == '+')
    ++b;
  const std::from_chars_result r = std::from_chars(b, end, v);
  return r.ec == std::errc() && r.ptr == end;
}

inline std::string format_double(double x)
{
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, x); // shortest round-trip form
  return std::string(buf, r.ptr);
}

} // namespace internal

/*!
\brief reads a polycube in the package's text format and validates it.

The format (documented in the README):
\code
polycube 1            # header: magic word and format version
# optional grid lines, one line per axis, all coordinates strictly increasing:
x 0 1 2.5
y 0 1
z 0 1
voxels 3              # the number of voxel lines that follow
0 0 0                 # one voxel "i j k" per line: integer cell indices, from 0
1 0 0
0 0 1
\endcode
`#` starts a comment up to the end of the line; blank lines are ignored anywhere. An axis
without grid lines gets the unit grid 0,1,...,m+1 where m is the largest voxel index along it.
\param in the stream
\param name the name of the source, used in messages (e.g. the file path)
\return the polycube, valid (`Polycube::validate()`)
\throws Polycube_error with `line()` set to the 1-based line of the problem: `bad_header`,
        `bad_token` (a non-numeric token, or a non-integer voxel index), `truncated_file`
        (a voxel line with fewer than three indices, or fewer voxel lines than announced),
        `unexpected_content`, the grid-line codes, `voxel_outside_grid`, `duplicate_voxel`,
        `empty`, and the surface codes (`edge_contact`, `vertex_contact`, `disconnected`,
        `cavity`: the line is that of the last listed voxel around the grid element),
        `grid_too_large` (more than `Polycube::max_cells_per_axis` cells along an axis or
        `Polycube::max_cells` in all)
*/
inline Polycube read_polycube(std::istream& in, const std::string& name = "<stream>")
{
  using Code = Polycube_error_code;
  auto fail = [&](Code code, int line, const std::string& what) -> Polycube_error {
    return Polycube_error(code, what + " (" + name + ")", line);
  };
  std::string text;
  int line = 0;
  bool header = false;
  std::array<std::optional<std::vector<double>>, 3> lines;
  std::array<int, 3> lines_at{{0, 0, 0}};
  long expected = -1;
  int voxels_line = 0;
  std::vector<Cell> voxels;
  std::map<Cell, int> line_of;
  while(std::getline(in, text)) {
    ++line;
    const std::vector<std::string> tok = internal::polycube_tokens(text);
    if(tok.empty())
      continue;
    if(!header) {
      if(tok[0] != "polycube")
        throw fail(Code::bad_header, line, "expected 'polycube 1', found '" + tok[0] + "'");
      if(tok.size() < 2)
        throw fail(Code::bad_header, line, "the header has no version");
      int version = 0;
      if(!internal::parse_int(tok[1], version) || version != 1)
        throw fail(Code::bad_header, line, "unsupported version '" + tok[1] + "' (this reader knows version 1)");
      if(tok.size() > 2)
        throw fail(Code::unexpected_content, line, "extra tokens after the header");
      header = true;
      continue;
    }
    if(expected < 0) {
      const std::string& kw = tok[0];
      if(kw == "x" || kw == "y" || kw == "z") {
        const int a = kw[0] - 'x';
        if(lines[a])
          throw fail(Code::unexpected_content, line,
                     "second grid-line line for axis " + Polycube::axis_name(a) + " (first on line " +
                       std::to_string(lines_at[a]) + ")");
        if(static_cast<long long>(tok.size()) - 2 > Polycube::max_cells_per_axis)
          throw fail(Code::grid_too_large, line, "more than " + std::to_string(Polycube::max_cells_per_axis) +
                                                   " cells along " + Polycube::axis_name(a));
        std::vector<double> l;
        for(std::size_t i = 1; i < tok.size(); ++i) {
          double x = 0;
          if(!internal::parse_double(tok[i], x))
            throw fail(Code::bad_token, line, "grid-line coordinate '" + tok[i] + "' is not a number");
          if(!std::isfinite(x))
            throw fail(Code::non_finite_grid_line, line, "grid-line coordinate '" + tok[i] + "'");
          if(!l.empty() && !(l.back() < x))
            throw fail(Code::unsorted_grid_lines, line,
                       "axis " + Polycube::axis_name(a) + ": " + tok[i] + " follows " + tok[i - 1]);
          l.push_back(x);
        }
        if(l.size() < 2)
          throw fail(Code::too_few_grid_lines, line, "axis " + Polycube::axis_name(a) + " needs at least two grid lines");
        lines[a] = std::move(l);
        lines_at[a] = line;
        continue;
      }
      if(kw == "voxels") {
        int n = 0;
        if(tok.size() < 2)
          throw fail(Code::truncated_file, line, "'voxels' needs the number of voxels");
        if(!internal::parse_int(tok[1], n) || n < 0)
          throw fail(Code::bad_token, line, "voxel count '" + tok[1] + "' is not a non-negative integer");
        if(tok.size() > 2)
          throw fail(Code::unexpected_content, line, "extra tokens after the voxel count");
        expected = n;
        voxels_line = line;
        continue;
      }
      throw fail(Code::unexpected_content, line, "unknown keyword '" + kw + "' (expected x, y, z or voxels)");
    }
    if(static_cast<long>(voxels.size()) == expected)
      throw fail(Code::unexpected_content, line,
                 "content after the " + std::to_string(expected) + " announced voxels");
    if(tok.size() < 3)
      throw fail(Code::truncated_file, line, "a voxel needs three indices, found " + std::to_string(tok.size()));
    if(tok.size() > 3)
      throw fail(Code::unexpected_content, line, "a voxel has three indices, found " + std::to_string(tok.size()));
    Cell c;
    for(int a = 0; a < 3; ++a)
      if(!internal::parse_int(tok[a], c[a]))
        throw fail(Code::bad_token, line, "voxel index '" + tok[a] + "' is not an integer");
    for(int a = 0; a < 3; ++a)
      if(!lines[a] && c[a] >= Polycube::max_cells_per_axis)
        throw fail(Code::grid_too_large, line, "voxel index " + tok[a] + " along " + Polycube::axis_name(a) +
                                                 " (at most " + std::to_string(Polycube::max_cells_per_axis - 1) + ")");
    for(int a = 0; a < 3; ++a)
      if(c[a] < 0 || (lines[a] && c[a] + 1 >= static_cast<int>(lines[a]->size())))
        throw Polycube_error(Code::voxel_outside_grid,
                             "voxel (" + tok[0] + ", " + tok[1] + ", " + tok[2] + "): index along " +
                               Polycube::axis_name(a) + " outside the grid (" + name + ")",
                             line, a, c);
    const auto inserted = line_of.emplace(c, line);
    if(!inserted.second)
      throw Polycube_error(Code::duplicate_voxel,
                           "voxel (" + tok[0] + ", " + tok[1] + ", " + tok[2] + ") already on line " +
                             std::to_string(inserted.first->second) + " (" + name + ")",
                           line, -1, c);
    voxels.push_back(c);
  }
  if(!header)
    throw fail(Code::bad_header, (std::max)(line, 1), "the file has no header 'polycube 1'");
  if(expected < 0)
    throw fail(Code::truncated_file, line, "the file ends before the 'voxels' line");
  if(static_cast<long>(voxels.size()) < expected)
    throw fail(Code::truncated_file, line,
               "the file ends after " + std::to_string(voxels.size()) + " of " + std::to_string(expected) + " voxels");

  Polycube::Grid_lines grid;
  for(int a = 0; a < 3; ++a) {
    if(lines[a]) {
      grid[a] = *lines[a];
      continue;
    }
    int m = 0;
    for(const Cell& c : voxels)
      m = (std::max)(m, c[a] + 1);
    for(int i = 0; i <= (std::max)(m, 1); ++i)
      grid[a].push_back(i);
  }
  const long long cells = static_cast<long long>(grid[0].size() - 1) * static_cast<long long>(grid[1].size() - 1) *
                          static_cast<long long>(grid[2].size() - 1);
  if(cells > Polycube::max_cells)
    throw fail(Code::grid_too_large, voxels_line, std::to_string(cells) + " grid cells (at most " +
                                                    std::to_string(Polycube::max_cells) + ")");
  Polycube p(std::move(grid), std::move(voxels));
  if(std::optional<Polycube_error> e = p.diagnose()) {
    // Locate the problem in the file: the last listed voxel among the cells around it.
    std::vector<Cell> around;
    const Cell g = e->element();
    switch(e->code()) {
    case Code::edge_contact: {
      const int b = (e->axis() + 1) % 3, c = (e->axis() + 2) % 3;
      for(int q = 0; q < 4; ++q) {
        Cell x = g;
        x[b] -= q & 1;
        x[c] -= (q >> 1) & 1;
        around.push_back(x);
      }
      break;
    }
    case Code::vertex_contact:
      for(int o = 0; o < 8; ++o)
        around.push_back(Cell{{g[0] - (o & 1), g[1] - ((o >> 1) & 1), g[2] - ((o >> 2) & 1)}});
      break;
    case Code::cavity:
      for(int a = 0; a < 3; ++a)
        for(int s = -1; s <= 1; s += 2) {
          Cell x = g;
          x[a] += s;
          around.push_back(x);
        }
      break;
    default:
      around.push_back(g);
    }
    int at = voxels_line;
    for(const Cell& x : around) {
      auto it = line_of.find(x);
      if(it != line_of.end())
        at = (std::max)(at, it->second);
    }
    throw Polycube_error(e->code(), e->detail() + " (" + name + ")", at, e->axis(), e->element(), e->grid_line_index());
  }
  return p;
}

/*!
\brief reads and validates a polycube file (format of `read_polycube(std::istream&, const std::string&)`).
\param path the file path
\return the polycube
\throws Polycube_error `cannot_open_file`, or any error of the stream version
*/
inline Polycube read_polycube(const std::string& path)
{
  std::ifstream in(path);
  if(!in)
    throw Polycube_error(Polycube_error_code::cannot_open_file, path);
  return read_polycube(in, path);
}

/*!
\brief writes a polycube in the package's text format.

The grid lines are written for every axis unless the polycube `is_unit()` and `always_grid` is
false; coordinates are written in the shortest form that reads back to the same double.
\param out the stream
\param polycube the polycube (written as it is, even invalid)
\param always_grid write the grid lines of a unit polycube too
\throws Polycube_error `write_failed` when the stream fails
*/
inline void write_polycube(std::ostream& out, const Polycube& polycube, bool always_grid = false)
{
  out << "polycube 1\n";
  out << "# " << polycube.number_of_voxels() << " voxels on a grid of " << polycube.number_of_cells(0) << " x "
      << polycube.number_of_cells(1) << " x " << polycube.number_of_cells(2) << " cells\n";
  // A unit grid is implied by the voxels only when each axis's last cell holds a voxel.
  bool implied = polycube.is_unit() && !always_grid;
  for(int a = 0; a < 3 && implied; ++a) {
    int m = 0;
    for(const Cell& c : polycube.voxels())
      m = (std::max)(m, c[a] + 1);
    implied = ((std::max)(m, 1) == polycube.number_of_cells(a));
  }
  if(!implied)
    for(int a = 0; a < 3; ++a) {
      out << static_cast<char>('x' + a);
      for(double x : polycube.grid_lines(a))
        out << ' ' << internal::format_double(x);
      out << '\n';
    }
  out << "voxels " << polycube.number_of_voxels() << '\n';
  for(const Cell& c : polycube.voxels())
    out << c[0] << ' ' << c[1] << ' ' << c[2] << '\n';
  out.flush();
  if(!out)
    throw Polycube_error(Polycube_error_code::write_failed, "stream error");
}

/*!
\brief writes a polycube file (format of `write_polycube(std::ostream&, const Polycube&, bool)`).
\param path the file path (created or replaced)
\param polycube the polycube
\param always_grid write the grid lines of a unit polycube too
\throws Polycube_error `cannot_open_file` or `write_failed`
*/
inline void write_polycube(const std::string& path, const Polycube& polycube, bool always_grid = false)
{
  std::ofstream out(path);
  if(!out)
    throw Polycube_error(Polycube_error_code::cannot_open_file, path);
  write_polycube(out, polycube, always_grid);
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_IO_H
