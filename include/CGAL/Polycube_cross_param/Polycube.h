// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_H
#define CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_H

#include <CGAL/Polycube_cross_param/Polycube_error.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/// The index (i,j,k) of a cell of a rectilinear grid; a voxel is a cell inside the polycube.
using Cell = std::array<int, 3>;

/*!
\brief A polycube in voxel form: a set of cells (voxels) of a rectilinear grid.

Along each axis `a` the grid has `number_of_cells(a) + 1` grid lines with strictly increasing
coordinates `grid_lines(a)[0] < ... < grid_lines(a)[n]`; cell `i` along `a` spans
`[grid_lines(a)[i], grid_lines(a)[i+1]]`. A <i>unit</i> polycube has grid lines 0,1,2,...;
fitting a polycube to a mesh keeps the voxels and moves the grid lines (`set_grid_lines()`).

The surface is the set of squarelets, the unit faces between an inside and an outside cell
(cells outside the grid are outside). A valid polycube (`validate()`) has at least one voxel,
all voxels inside the grid, no duplicate voxel, and a surface that is one closed connected
2-manifold: no two voxels touch only along an edge or at a vertex, the voxels are
face-connected and enclose no cavity.

Constructors and modifiers do not validate: an invalid voxel set can be built, examined
(`diagnose()`, `non_manifold_elements()`) and repaired.
*/
class Polycube
{
public:
  /// Grid-line coordinates of the three axes.
  using Grid_lines = std::array<std::vector<double>, 3>;

  /// The largest number of cells along one axis that the reader and the surface accept.
  static constexpr int max_cells_per_axis = (1 << 19) - 1;

  /// The largest total number of grid cells that the reader accepts (the voxel form stores one
  /// byte per grid cell).
  static constexpr long long max_cells = 1LL << 28;

  /// constructs an empty polycube with no grid cell.
  Polycube() { rebuild(); }

  /*!
  \brief constructs a polycube from its grid lines and its voxels.
  \param grid_lines per axis, the grid-line coordinates (should be strictly increasing)
  \param voxels the cells inside the polycube, in any order
  */
  Polycube(Grid_lines grid_lines, std::vector<Cell> voxels)
    : lines_(std::move(grid_lines)), voxels_(std::move(voxels))
  {
    rebuild();
  }

  /*!
  \brief constructs a unit polycube: grid lines 0,1,...,`number_of_cells[a]` along each axis.
  \param number_of_cells the number of cells along X, Y, Z
  \param voxels the cells inside the polycube, in any order
  */
  Polycube(const std::array<int, 3>& number_of_cells, std::vector<Cell> voxels)
    : lines_(unit_lines(number_of_cells)), voxels_(std::move(voxels))
  {
    rebuild();
  }

  /*!
  \brief constructs the unit polycube whose grid is the smallest one, starting at cell 0, that
  contains the voxels.
  \param voxels the cells inside the polycube, with non-negative indices
  \return the polycube
  */
  static Polycube unit(std::vector<Cell> voxels)
  {
    std::array<int, 3> n{{0, 0, 0}};
    for(const Cell& c : voxels)
      for(int a = 0; a < 3; ++a)
        n[a] = (std::max)(n[a], c[a] + 1);
    return Polycube(n, std::move(voxels));
  }

  /// \name Grid
  /// @{

  /*!
  \brief returns the grid-line coordinates of an axis.
  \param axis 0, 1 or 2 for X, Y, Z
  \return the coordinates, one per grid line
  */
  const std::vector<double>& grid_lines(int axis) const { return lines_.at(axis); }

  /// \return the grid-line coordinates of the three axes.
  const Grid_lines& all_grid_lines() const { return lines_; }

  /*!
  \brief returns the coordinate of one grid line.
  \param axis 0, 1 or 2
  \param index the grid-line index, in `[0, number_of_cells(axis)]`
  \return its coordinate
  */
  double grid_line(int axis, int index) const { return lines_.at(axis).at(index); }

  /*!
  \brief returns the number of cells of the grid along an axis.
  \param axis 0, 1 or 2
  \return the number of grid lines minus one (0 when there are fewer than two lines)
  */
  int number_of_cells(int axis) const { return n_.at(axis); }

  /// \return the numbers of cells along X, Y, Z.
  const std::array<int, 3>& number_of_cells() const { return n_; }

  /*!
  \brief replaces the grid-line coordinates of an axis, keeping the voxels (used by fitting).
  \param axis 0, 1 or 2
  \param lines the new coordinates: as many as before, finite and strictly increasing
  \throws Polycube_error `grid_line_count_mismatch`, `non_finite_grid_line` or
          `unsorted_grid_lines`; the polycube is then unchanged.
  */
  void set_grid_lines(int axis, std::vector<double> lines)
  {
    if(lines.size() != lines_.at(axis).size())
      throw Polycube_error(Polycube_error_code::grid_line_count_mismatch,
                           axis_name(axis) + " has " + std::to_string(lines_.at(axis).size()) +
                             " grid lines, " + std::to_string(lines.size()) + " given",
                           0, axis);
    if(std::optional<Polycube_error> e = check_lines(axis, lines))
      throw *e;
    lines_[axis] = std::move(lines);
  }

  /// \return whether the grid lines of each axis are 0,1,2,... .
  bool is_unit() const
  {
    for(int a = 0; a < 3; ++a)
      for(std::size_t i = 0; i < lines_[a].size(); ++i)
        if(lines_[a][i] != static_cast<double>(i))
          return false;
    return true;
  }

  /*!
  \brief tells whether a cell index lies in the grid.
  \param c the cell
  \return whether `0 <= c[a] < number_of_cells(a)` for each axis
  */
  bool is_in_grid(const Cell& c) const
  {
    for(int a = 0; a < 3; ++a)
      if(c[a] < 0 || c[a] >= n_[a])
        return false;
    return true;
  }

  /*!
  \brief returns the box of a cell.
  \param c the cell, in the grid
  \return the minimum corner (x,y,z) then the maximum corner
  */
  std::array<double, 6> cell_box(const Cell& c) const
  {
    return {{lines_[0].at(c[0]), lines_[1].at(c[1]), lines_[2].at(c[2]), lines_[0].at(c[0] + 1),
             lines_[1].at(c[1] + 1), lines_[2].at(c[2] + 1)}};
  }

  /// @}
  /// \name Voxels
  /// @{

  /*!
  \brief tells whether a cell is a voxel.
  \param i the cell index along X
  \param j the cell index along Y
  \param k the cell index along Z
  \return whether the cell is in the grid and inside the polycube (false outside the grid)
  */
  bool is_voxel(int i, int j, int k) const { return is_voxel(Cell{{i, j, k}}); }

  /*!
  \brief tells whether a cell is a voxel.
  \param c the cell
  \return whether the cell is in the grid and inside the polycube (false outside the grid)
  */
  bool is_voxel(const Cell& c) const { return is_in_grid(c) && occupancy_[linear(c)] != 0; }

  /// \return the voxels, sorted lexicographically by (i,j,k); duplicates and cells outside the
  /// grid given to the constructor are kept (`validate()` rejects them).
  const std::vector<Cell>& voxels() const { return voxels_; }

  /// \return the number of voxels.
  std::size_t number_of_voxels() const { return voxels_.size(); }

  /*!
  \brief makes a cell a voxel.
  \param c a cell in the grid
  \return false when it already was a voxel or is outside the grid (nothing changes), else true
  */
  bool insert_voxel(const Cell& c)
  {
    if(!is_in_grid(c) || is_voxel(c))
      return false;
    voxels_.insert(std::lower_bound(voxels_.begin(), voxels_.end(), c), c);
    occupancy_[linear(c)] = 1;
    return true;
  }

  /*!
  \brief makes a voxel an outside cell.
  \param c a cell
  \return false when it was not a voxel (nothing changes), else true
  */
  bool erase_voxel(const Cell& c)
  {
    if(!is_voxel(c))
      return false;
    voxels_.erase(std::remove(voxels_.begin(), voxels_.end(), c), voxels_.end());
    occupancy_[linear(c)] = 0;
    return true;
  }

  /// @}
  /// \name Validation
  /// @{

  /*!
  \brief finds the first reason why the polycube is invalid.

  Checked in this order: grid lines of X, Y, Z (count, finiteness, order), no voxel, voxels
  outside the grid, duplicate voxels, edge contacts (over all grid edges), non-manifold
  vertices, face-connectivity of the voxels, cavities.
  \return the error describing the problem and its grid element, or nothing when valid
  */
  std::optional<Polycube_error> diagnose() const
  {
    for(int a = 0; a < 3; ++a)
      if(std::optional<Polycube_error> e = check_lines(a, lines_[a]))
        return e;
    if(voxels_.empty())
      return Polycube_error(Polycube_error_code::empty);
    for(const Cell& c : voxels_)
      if(!is_in_grid(c))
        return Polycube_error(Polycube_error_code::voxel_outside_grid,
                              "voxel " + cell_text(c) + ", grid of " + cell_text(n_) + " cells", 0, -1, c);
    for(std::size_t i = 1; i < voxels_.size(); ++i)
      if(voxels_[i] == voxels_[i - 1])
        return Polycube_error(Polycube_error_code::duplicate_voxel, "voxel " + cell_text(voxels_[i]), 0, -1,
                              voxels_[i]);
    std::vector<Polycube_error> nm = non_manifold_elements(true);
    if(!nm.empty())
      return nm.front();
    return check_components();
  }

  /// \return whether `diagnose()` finds no problem.
  bool is_valid() const { return !diagnose().has_value(); }

  /*!
  \brief checks the polycube.
  \throws Polycube_error the first problem `diagnose()` finds
  */
  void validate() const
  {
    if(std::optional<Polycube_error> e = diagnose())
      throw *e;
  }

  /*!
  \brief lists every grid edge and grid vertex where the surface is not a 2-manifold.

  An edge is reported (`edge_contact`) when, of its four cells, exactly the two diagonally
  opposite ones are voxels. A vertex is reported (`vertex_contact`) when it has no non-manifold
  edge but the squarelets around it do not form a single disk: among its eight cells the voxels,
  or the outside cells, are not face-connected (e.g. two voxels touching at a vertex only, or six
  voxels leaving two opposite empty cells). Voxels outside the grid are ignored.
  \param first_only stop at the first element found (all edges are examined before vertices)
  \return the errors, one per element: edges first, then vertices, each in lexicographic order
  */
  std::vector<Polycube_error> non_manifold_elements(bool first_only = false) const
  {
    std::vector<Polycube_error> out;
    std::vector<char> bad_vertex(static_cast<std::size_t>(n_[0] + 1) * (n_[1] + 1) * (n_[2] + 1), 0);
    auto vlin = [&](const Cell& v) {
      return (static_cast<std::size_t>(v[0]) * (n_[1] + 1) + v[1]) * (n_[2] + 1) + v[2];
    };
    // Edges along axis a from grid vertex v to v + e_a.
    for(int a = 0; a < 3; ++a) {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      Cell v;
      for(v[0] = 0; v[0] <= n_[0]; ++v[0])
        for(v[1] = 0; v[1] <= n_[1]; ++v[1])
          for(v[2] = 0; v[2] <= n_[2]; ++v[2]) {
            if(v[a] >= n_[a])
              continue;
            bool in[4];
            for(int q = 0; q < 4; ++q) {
              Cell cell = v;
              // Cyclic order around the edge: (-,-), (+,-), (+,+), (-,+).
              cell[b] -= (q == 0 || q == 3) ? 1 : 0;
              cell[c] -= (q <= 1) ? 1 : 0;
              in[q] = is_voxel(cell);
            }
            if(in[0] == in[2] && in[1] == in[3] && in[0] != in[1]) {
              out.emplace_back(Polycube_error_code::edge_contact,
                               "grid edge from vertex " + cell_text(v) + " along " + axis_name(a), 0, a, v);
              if(first_only)
                return out;
              Cell w = v;
              ++w[a];
              bad_vertex[vlin(v)] = 1;
              bad_vertex[vlin(w)] = 1;
            }
          }
    }
    Cell v;
    for(v[0] = 0; v[0] <= n_[0]; ++v[0])
      for(v[1] = 0; v[1] <= n_[1]; ++v[1])
        for(v[2] = 0; v[2] <= n_[2]; ++v[2]) {
          if(bad_vertex[vlin(v)])
            continue;
          if(!vertex_is_manifold(v)) {
            out.emplace_back(Polycube_error_code::vertex_contact, "grid vertex " + cell_text(v), 0, -1, v);
            if(first_only)
              return out;
          }
        }
    return out;
  }

  /// @}
  /// \name Topology of the surface
  /// @{

  /// \return the number of squarelets (boundary faces between a voxel and an outside cell).
  std::size_t number_of_squarelets() const
  {
    std::size_t f = 0;
    for(const Cell& c : voxels_) {
      if(!is_in_grid(c))
        continue;
      for(int a = 0; a < 3; ++a)
        for(int s = -1; s <= 1; s += 2) {
          Cell d = c;
          d[a] += s;
          if(!is_voxel(d))
            ++f;
        }
    }
    return f;
  }

  /// \return the number of grid vertices on the surface (with one to seven voxels around them).
  std::size_t number_of_surface_vertices() const
  {
    std::size_t count = 0;
    Cell v;
    for(v[0] = 0; v[0] <= n_[0]; ++v[0])
      for(v[1] = 0; v[1] <= n_[1]; ++v[1])
        for(v[2] = 0; v[2] <= n_[2]; ++v[2]) {
          const int k = voxels_around_vertex(v);
          if(k > 0 && k < 8)
            ++count;
        }
    return count;
  }

  /*!
  \brief computes the Euler characteristic V - E + F of the squarelet surface.
  \return V - F (each quad squarelet has four edges, each shared by two squarelets: E = 2F)
  \throws Polycube_error when the polycube is invalid (`validate()`)
  */
  long euler_characteristic() const
  {
    validate();
    return static_cast<long>(number_of_surface_vertices()) - static_cast<long>(number_of_squarelets());
  }

  /*!
  \brief computes the genus of the surface from Euler's formula, `(2 - chi) / 2`.
  \return the genus
  \throws Polycube_error when the polycube is invalid (`validate()`)
  */
  int genus() const { return static_cast<int>((2 - euler_characteristic()) / 2); }

  /// @}

  /*!
  \brief compares two polycubes.
  \param other the other polycube
  \return whether the grid lines and the voxels are equal
  */
  bool operator==(const Polycube& other) const { return lines_ == other.lines_ && voxels_ == other.voxels_; }

  /*!
  \brief compares two polycubes.
  \param other the other polycube
  \return whether the grid lines or the voxels differ
  */
  bool operator!=(const Polycube& other) const { return !(*this == other); }

  /*!
  \brief returns the name of an axis.
  \param axis 0, 1 or 2
  \return "X", "Y" or "Z"
  */
  static std::string axis_name(int axis)
  {
    static const char* names[3] = {"X", "Y", "Z"};
    return (axis >= 0 && axis < 3) ? names[axis] : "?";
  }

private:
  static Grid_lines unit_lines(const std::array<int, 3>& n)
  {
    Grid_lines g;
    for(int a = 0; a < 3; ++a)
      for(int i = 0; i <= (std::max)(n[a], 0); ++i)
        g[a].push_back(static_cast<double>(i));
    return g;
  }

  static std::string cell_text(const Cell& c)
  {
    return "(" + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]) + ")";
  }

  static std::optional<Polycube_error> check_lines(int axis, const std::vector<double>& l)
  {
    if(l.size() < 2)
      return Polycube_error(Polycube_error_code::too_few_grid_lines,
                            axis_name(axis) + " has " + std::to_string(l.size()) + " grid lines", 0, axis);
    for(std::size_t i = 0; i < l.size(); ++i)
      if(!std::isfinite(l[i]))
        return Polycube_error(Polycube_error_code::non_finite_grid_line,
                              axis_name(axis) + " grid line " + std::to_string(i), 0, axis, {{-1, -1, -1}},
                              static_cast<int>(i));
    for(std::size_t i = 1; i < l.size(); ++i)
      if(!(l[i - 1] < l[i]))
        return Polycube_error(Polycube_error_code::unsorted_grid_lines,
                              axis_name(axis) + " grid line " + std::to_string(i) + " (" + std::to_string(l[i]) +
                                ") is not greater than line " + std::to_string(i - 1) + " (" +
                                std::to_string(l[i - 1]) + ")",
                              0, axis, {{-1, -1, -1}}, static_cast<int>(i));
    return std::nullopt;
  }

  void rebuild()
  {
    for(int a = 0; a < 3; ++a)
      n_[a] = lines_[a].size() >= 2 ? static_cast<int>(lines_[a].size()) - 1 : 0;
    std::sort(voxels_.begin(), voxels_.end());
    occupancy_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2], 0);
    for(const Cell& c : voxels_)
      if(is_in_grid(c))
        occupancy_[linear(c)] = 1;
  }

  std::size_t linear(const Cell& c) const
  {
    return (static_cast<std::size_t>(c[0]) * n_[1] + c[1]) * n_[2] + c[2];
  }

  int voxels_around_vertex(const Cell& v) const
  {
    int k = 0;
    for(int o = 0; o < 8; ++o)
      if(is_voxel(v[0] - 1 + (o & 1), v[1] - 1 + ((o >> 1) & 1), v[2] - 1 + ((o >> 2) & 1)))
        ++k;
    return k;
  }

  // The squarelets around a vertex form one disk iff, among its eight cells (octants), the
  // voxels are face-connected and the outside cells are face-connected (given manifold edges:
  // the link is then a union of disjoint cycles, and one cycle leaves exactly two regions).
  bool vertex_is_manifold(const Cell& v) const
  {
    bool in[8];
    int k = 0;
    for(int o = 0; o < 8; ++o) {
      in[o] = is_voxel(v[0] - 1 + (o & 1), v[1] - 1 + ((o >> 1) & 1), v[2] - 1 + ((o >> 2) & 1));
      k += in[o] ? 1 : 0;
    }
    if(k == 0 || k == 8)
      return true;
    int components = 0;
    bool seen[8] = {false, false, false, false, false, false, false, false};
    for(int s = 0; s < 8; ++s) {
      if(seen[s])
        continue;
      ++components;
      int stack[8], top = 0;
      stack[top++] = s;
      seen[s] = true;
      while(top > 0) {
        const int o = stack[--top];
        for(int bit = 0; bit < 3; ++bit) {
          const int p = o ^ (1 << bit);
          if(!seen[p] && in[p] == in[o]) {
            seen[p] = true;
            stack[top++] = p;
          }
        }
      }
    }
    return components == 2;
  }

  // Face-connectivity of the voxels, then of the outside cells in the grid padded by one layer.
  std::optional<Polycube_error> check_components() const
  {
    const std::array<int, 3> m{{n_[0] + 2, n_[1] + 2, n_[2] + 2}};
    auto plin = [&](const Cell& c) {
      return (static_cast<std::size_t>(c[0] + 1) * m[1] + (c[1] + 1)) * m[2] + (c[2] + 1);
    };
    auto flood = [&](const Cell& start, bool inside, std::vector<char>& seen) {
      std::vector<Cell> stack{start};
      seen[plin(start)] = 1;
      while(!stack.empty()) {
        const Cell c = stack.back();
        stack.pop_back();
        for(int a = 0; a < 3; ++a)
          for(int s = -1; s <= 1; s += 2) {
            Cell d = c;
            d[a] += s;
            if(d[a] < -1 || d[a] > n_[a])
              continue;
            if(is_voxel(d) != inside || seen[plin(d)])
              continue;
            seen[plin(d)] = 1;
            stack.push_back(d);
          }
      }
    };
    std::vector<char> seen(static_cast<std::size_t>(m[0]) * m[1] * m[2], 0);
    flood(voxels_.front(), true, seen);
    for(const Cell& c : voxels_)
      if(!seen[plin(c)])
        return Polycube_error(Polycube_error_code::disconnected,
                              "voxel " + cell_text(c) + " is not face-connected to voxel " +
                                cell_text(voxels_.front()),
                              0, -1, c);
    flood(Cell{{-1, -1, -1}}, false, seen);
    Cell c;
    for(c[0] = 0; c[0] < n_[0]; ++c[0])
      for(c[1] = 0; c[1] < n_[1]; ++c[1])
        for(c[2] = 0; c[2] < n_[2]; ++c[2])
          if(!seen[plin(c)])
            return Polycube_error(Polycube_error_code::cavity,
                                  "empty cell " + cell_text(c) + " is enclosed by voxels", 0, -1, c);
    return std::nullopt;
  }

  Grid_lines lines_;
  std::vector<Cell> voxels_;
  std::array<int, 3> n_{{0, 0, 0}};
  std::vector<unsigned char> occupancy_;
};

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_H
