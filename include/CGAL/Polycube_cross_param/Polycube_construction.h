// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_CONSTRUCTION_H
#define CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_CONSTRUCTION_H

#include <CGAL/Polycube_cross_param/Error.h>
#include <CGAL/Polycube_cross_param/Polycube.h>
#include <CGAL/Polycube_cross_param/internal/Grid_line_optimizer.h>
#include <CGAL/Polycube_cross_param/internal/Indexed_triangles.h>
#include <CGAL/Polycube_cross_param/internal/Voxel_set_repair.h>
#include <CGAL/Polycube_cross_param/internal/Winding_occupancy.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief The reasons why the automatic construction of a polycube fails.
*/
enum class Polycube_construction_error_code : int {
  empty_mesh = 1,     ///< the mesh has no face
  mesh_not_closed,    ///< the mesh has border edges, so it bounds no volume
  degenerate_mesh,    ///< the mesh encloses no volume (flat, or all coordinates equal)
  invalid_options,    ///< an option is out of range
  no_valid_polycube   ///< no valid polycube of the required genus was found within the limits
};

/*!
\brief returns the message of a construction error code.
\param code the error code
\return a short sentence describing the code
*/
inline const char* message(Polycube_construction_error_code code)
{
  switch(code) {
  case Polycube_construction_error_code::empty_mesh: return "the mesh has no face";
  case Polycube_construction_error_code::mesh_not_closed: return "the mesh is not closed";
  case Polycube_construction_error_code::degenerate_mesh: return "the mesh encloses no volume";
  case Polycube_construction_error_code::invalid_options: return "invalid construction option";
  case Polycube_construction_error_code::no_valid_polycube:
    return "no valid polycube of the mesh's genus within the size limits";
  }
  return "unknown construction error";
}

/*!
\brief Exception thrown by `construct_polycube()`.

Of kind `Failure_kind::bad_input` for a mesh or option that cannot be used, and
`Failure_kind::method_failed` for `no_valid_polycube`.
*/
class Polycube_construction_error : public Error
{
public:
  /*!
  \brief constructs an error.
  \param code what went wrong
  \param detail what and where, appended to the code's message (may be empty)
  */
  explicit Polycube_construction_error(Polycube_construction_error_code code,
                                       const std::string& detail = std::string())
    : Error(code == Polycube_construction_error_code::no_valid_polycube ? Failure_kind::method_failed
                                                                         : Failure_kind::bad_input,
            std::string("polycube construction: ") + message(code) + (detail.empty() ? "" : ": " + detail)),
      code_(code)
  {}

  /// \return the error code.
  Polycube_construction_error_code code() const noexcept { return code_; }

private:
  Polycube_construction_error_code code_;
};

/*!
\brief Options of `construct_polycube()`, with their defaults.

All lengths are relative to the mesh's bounding box, so the result does not depend on the
mesh's scale or position.
*/
struct Polycube_construction_options
{
  /// Number of fine sampling cells along the longest side of the bounding box: the occupancy
  /// (fraction of each fine cell inside the mesh) is computed on this grid, and grid lines are
  /// chosen among its lines.
  int fine_resolution = 160;
  /// The line search starts from every `start_step`-th fine line.
  int start_step = 2;
  /// Largest total number of grid lines (over the three axes) of a candidate polycube.
  int max_grid_lines = 45;
  /// If positive: use at most this many grid lines in total (and the smallest symmetric
  /// difference among such polycubes); 0 chooses the number automatically.
  int grid_lines = 0;
  /// Largest number of voxels of the result, for a genus-0 mesh.
  std::size_t max_voxels = 200;
  /// Voxels allowed in addition per handle of the target genus (each handle needs its own ring
  /// of voxels): the limit is `max_voxels + voxels_per_handle * genus`.
  std::size_t voxels_per_handle = 50;
  /// Automatic choice: each grid line costs this fraction of the (weighted) mesh volume in the
  /// score `weighted_difference + line_cost * grid lines` (see `Polycube_candidate`).
  double line_cost = 0.004;
  /// Local thickness (relative to the longest bounding-box side) below which parts weigh more in
  /// the symmetric difference, so that limbs keep their voxel columns.
  double thin_reference = 0.3;
  /// Largest weight of a unit of volume of a thin part (1: plain symmetric difference).
  double max_weight = 20;
  /// Genus required of the polycube; negative: the mesh's genus (Euler characteristic).
  int target_genus = -1;
  /// If the search fails, it is retried this many times with a 1.5 times finer sampling (at most
  /// 240 cells along the longest side), 1.5 times more grid lines and twice the voxels.
  int retries = 2;
};

/*!
\brief One polycube examined by `construct_polycube()` (one number of grid lines).
*/
struct Polycube_candidate
{
  int grid_lines = 0;                  ///< total number of grid lines, after cropping to the voxels
  std::array<int, 3> lines_per_axis{{0, 0, 0}}; ///< grid lines per axis, after cropping
  std::size_t voxels = 0;              ///< number of voxels after repair
  bool manifold = false;               ///< whether the repaired surface is a closed 2-manifold
  int genus = -1;                      ///< genus of the repaired surface (-1 if not manifold)
  double symmetric_difference = 0;     ///< symmetric difference volume / mesh volume
  /// The weighted symmetric difference minimised by the line search (thin parts weigh more, see
  /// `Polycube_construction_options::thin_reference`), relative to the weighted mesh volume.
  double weighted_difference = 0;
  std::size_t repaired_cells = 0;      ///< cells added or removed by component, cavity and contact repair
};

/*!
\brief What `construct_polycube()` did and measured.
*/
struct Polycube_construction_report
{
  int mesh_genus = 0;                  ///< genus of the mesh from Euler's formula
  int mesh_components = 0;             ///< connected components of the mesh
  double mesh_volume = 0;              ///< volume enclosed by the mesh (absolute signed volume)
  int target_genus = 0;                ///< genus required of the polycube
  int fine_resolution = 0;             ///< fine sampling resolution of the successful attempt
  std::array<int, 3> fine_cells{{0, 0, 0}}; ///< fine cells per axis of the successful attempt
  std::vector<Polycube_candidate> candidates; ///< every polycube examined, by number of lines
  Polycube_candidate chosen;           ///< the polycube returned
  double seconds = 0;                  ///< wall time
};

namespace internal {

struct Construction_candidate
{
  Polycube_candidate summary;
  Fine_lines lines;        // cropped, fine indices
  std::vector<Cell> cells; // in the cropped grid
};

inline Construction_candidate evaluate_grid(const Grid_line_optimizer& opt, const Fine_lines& L,
                                            double mesh_fine_volume, double weighted_volume)
{
  Construction_candidate cand;
  const Grid_line_optimizer::Tables t = opt.coarse_tables(L);
  const std::vector<double>& in = t.in;
  const std::vector<double>& vol = t.vol;
  Dense_voxels v(std::array<int, 3>{{int(L[0].size()) - 1, int(L[1].size()) - 1, int(L[2].size()) - 1}});
  for(std::size_t i = 0; i < in.size(); ++i) v.in[i] = t.excl[i] > t.incl[i] ? 1 : 0;
  const std::vector<unsigned char> initial = v.in;
  auto flip_cost = [&](std::size_t id) {
    return v.in[id] ? t.excl[id] - t.incl[id] : t.incl[id] - t.excl[id];
  };
  bool manifold = false;
  for(int round = 0; round < 6; ++round) {
    keep_largest_component(v);
    fill_cavities(v);
    const bool ok = repair_contacts(v, flip_cost);
    const std::size_t comps = keep_largest_component(v);
    const std::size_t filled = fill_cavities(v);
    if(ok && comps <= 1 && filled == 0 && non_manifold_vertices(v).empty()) {
      manifold = true;
      break;
    }
  }
  std::size_t changed = 0;
  double sd = 0, wd = 0;
  for(std::size_t i = 0; i < in.size(); ++i) {
    changed += v.in[i] != initial[i] ? 1 : 0;
    sd += v.in[i] ? vol[i] - in[i] : in[i];
    wd += v.in[i] ? t.incl[i] : t.excl[i];
  }
  cand.summary.weighted_difference = weighted_volume > 0 ? wd / weighted_volume : 0;
  cand.summary.repaired_cells = changed;
  cand.summary.voxels = v.count();
  cand.summary.manifold = manifold && cand.summary.voxels > 0;
  cand.summary.genus = cand.summary.manifold ? int((2 - euler_characteristic(v)) / 2) : -1;
  cand.summary.symmetric_difference = mesh_fine_volume > 0 ? sd / mesh_fine_volume : 0;
  if(cand.summary.voxels == 0) return cand;
  std::array<int, 3> lo{{v.m[0], v.m[1], v.m[2]}}, hi{{-1, -1, -1}};
  for(std::size_t i = 0; i < v.in.size(); ++i)
    if(v.in[i]) {
      const auto c = v.cell(i);
      for(int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], c[a]);
        hi[a] = std::max(hi[a], c[a]);
      }
    }
  for(int a = 0; a < 3; ++a) {
    cand.lines[a].assign(L[a].begin() + lo[a], L[a].begin() + hi[a] + 2);
    cand.summary.lines_per_axis[a] = int(cand.lines[a].size());
    cand.summary.grid_lines += int(cand.lines[a].size());
  }
  for(std::size_t i = 0; i < v.in.size(); ++i)
    if(v.in[i]) {
      const auto c = v.cell(i);
      cand.cells.push_back({{c[0] - lo[0], c[1] - lo[1], c[2] - lo[2]}});
    }
  return cand;
}

} // namespace internal

/*!
\brief constructs a polycube (voxels on a rectilinear grid) approximating a closed triangle mesh.

The grid lines are placed where the shape's extent changes, so that thin limbs keep their own
voxel columns with few voxels:
1. the fraction of every cell of a fine uniform grid lying inside the mesh is computed with
   winding numbers along axis-parallel lines (exact for closed meshes, also when they
   self-intersect; the median over the three axis directions makes a line through a mesh edge
   or vertex harmless);
2. from every `start_step`-th fine line, lines are removed greedily, the one whose removal
   increases the symmetric-difference volume between mesh and voxel set the least (a coarse
   cell is a voxel when more than half of it is inside), and, below `max_grid_lines`, every line
   is moved to its best fine position by coordinate descent;
3. each such grid gives a candidate: largest face-connected component, filled cavities, edge and
   vertex contacts repaired by adding or removing the voxel that costs the least volume, then the
   genus of its surface (Euler);
4. among the candidates of the required genus with at most `max_voxels` (plus
   `voxels_per_handle` per handle) voxels, the one with
   the best score (see `Polycube_construction_options::line_cost`) is returned.

\tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map (polygons are
fan-triangulated)
\param tm a closed mesh
\param options the options, see `Polycube_construction_options`
\param report if not null, receives the measurements and every candidate examined
\return a valid polycube (its `validate()` passes) whose genus is the target genus, with grid
lines in the coordinates of `tm`
\throws Polycube_construction_error if the mesh is empty, not closed or flat, an option is
invalid, or (kind `method_failed`) no candidate within the limits has the target genus
*/
template <class TriangleMesh>
Polycube construct_polycube(const TriangleMesh& tm,
                            const Polycube_construction_options& options = Polycube_construction_options(),
                            Polycube_construction_report* report = nullptr)
{
  using Code = Polycube_construction_error_code;
  const auto t0 = std::chrono::steady_clock::now();
  if(options.fine_resolution < 8 || options.start_step < 1 || options.max_grid_lines < 6 ||
     options.retries < 0 || !(options.line_cost >= 0) || !(options.thin_reference >= 0) ||
     !(options.max_weight >= 1) || (options.grid_lines != 0 && options.grid_lines < 6))
    throw Polycube_construction_error(Code::invalid_options,
                                      "need fine_resolution >= 8, start_step >= 1, max_grid_lines >= 6, "
                                      "grid_lines 0 or >= 6, retries >= 0, line_cost >= 0, thin_reference >= 0, max_weight >= 1");
  const internal::Indexed_triangles mesh = internal::copy_triangles(tm);
  if(mesh.triangles.empty()) throw Polycube_construction_error(Code::empty_mesh);
  if(!mesh.closed) throw Polycube_construction_error(Code::mesh_not_closed);
  Polycube_construction_report rep;
  rep.mesh_genus = mesh.genus(&rep.mesh_components);
  rep.target_genus = options.target_genus >= 0 ? options.target_genus : rep.mesh_genus;
  const internal::Triangle_soup soup = mesh.soup();
  const double signed_volume = soup.signed_volume();
  rep.mesh_volume = std::abs(signed_volume);
  const std::array<double, 6> bb = mesh.bbox();
  const double extent = std::max({bb[3] - bb[0], bb[4] - bb[1], bb[5] - bb[2]});
  if(!(extent > 0) || !(rep.mesh_volume > 1e-12 * extent * extent * extent))
    throw Polycube_construction_error(Code::degenerate_mesh,
                                      "volume " + std::to_string(rep.mesh_volume));
  const int orientation = signed_volume > 0 ? 1 : -1;

  int resolution = options.fine_resolution;
  int max_lines = options.grid_lines > 0 ? options.grid_lines : options.max_grid_lines;
  std::size_t max_voxels = options.max_voxels + options.voxels_per_handle * std::size_t(std::max(0, rep.target_genus));
  const internal::Construction_candidate* best = nullptr;
  std::vector<internal::Construction_candidate> all;
  internal::Point3d origin{{0, 0, 0}};
  double h = 1;
  for(int attempt = 0; attempt <= options.retries && best == nullptr; ++attempt) {
    all.clear();
    rep.candidates.clear();
    h = extent / resolution;
    std::array<int, 3> n;
    for(int a = 0; a < 3; ++a) {
      const double ext = bb[a + 3] - bb[a];
      n[a] = std::max(3, int(std::ceil(ext / h)) + 2); // one empty cell of margin on each side
      origin[a] = 0.5 * (bb[a] + bb[a + 3]) - 0.5 * n[a] * h;
    }
    rep.fine_resolution = resolution;
    rep.fine_cells = n;
    // The occupancy only lives until the optimizer has its prefix sums (memory: about 40 bytes
    // per fine cell at the peak).
    auto occ = std::make_unique<internal::Fine_occupancy>(
        internal::compute_occupancy(soup, origin, h, n, orientation));
    // Thin parts weigh more: a unit of volume of local thickness t (fine cells) costs
    // clamp(T / t, 1, max_weight) with T = thin_reference * resolution, inside and outside alike.
    const double T = options.thin_reference * resolution;
    auto weight = [&](const std::vector<float>& thickness) {
      std::vector<float> w(thickness.size());
      for(std::size_t i = 0; i < w.size(); ++i)
        w[i] = float(std::min(options.max_weight, std::max(1.0, T / std::max(1e-3, double(thickness[i])))));
      return w;
    };
    const internal::Grid_line_optimizer opt(*occ, weight(occ->inside_thickness), weight(occ->outside_thickness));
    occ.reset();
    const double mesh_fine_volume = rep.mesh_volume / (h * h * h);
    const double weighted_volume = opt.cost_excluded({{0, 0, 0}}, n);
    internal::Fine_lines L;
    for(int a = 0; a < 3; ++a) {
      for(int p = 0; p < n[a]; p += options.start_step) L[a].push_back(p);
      L[a].push_back(n[a]);
    }
    // Cropping a candidate drops at most the two outer (empty) lines per axis.
    const int eval_max = max_lines + 6;
    auto interior = [&L] { return int(L[0].size() + L[1].size() + L[2].size()) - 6; };
    while(interior() > 0) {
      if(interior() <= eval_max) {
        for(int sweep = 0; sweep < 4 && opt.descend(L) > 1e-9; ++sweep) {}
        internal::Construction_candidate c = internal::evaluate_grid(opt, L, mesh_fine_volume, weighted_volume);
        if(c.summary.voxels > 0) {
          rep.candidates.push_back(c.summary);
          all.push_back(std::move(c));
        }
      }
      if(!opt.remove_one(L)) break;
    }
    double best_score = std::numeric_limits<double>::max();
    for(const internal::Construction_candidate& c : all) {
      const Polycube_candidate& s = c.summary;
      if(!s.manifold || s.genus != rep.target_genus || s.voxels > max_voxels ||
         s.grid_lines > max_lines)
        continue;
      const double score = options.grid_lines > 0
                               ? s.weighted_difference
                               : s.weighted_difference + options.line_cost * s.grid_lines;
      if(score < best_score) {
        best_score = score;
        best = &c;
      }
    }
    if(best == nullptr) {
      resolution = std::max(resolution, std::min(resolution * 3 / 2, 240)); // memory grows as its cube
      if(options.grid_lines == 0) max_lines = max_lines * 3 / 2;
      max_voxels *= 2;
    }
  }
  if(best == nullptr) {
    std::string found;
    for(const Polycube_candidate& s : rep.candidates)
      if(s.manifold) found += " " + std::to_string(s.genus);
    throw Polycube_construction_error(
        Code::no_valid_polycube,
        "target genus " + std::to_string(rep.target_genus) + ", up to " + std::to_string(max_lines) +
            " grid lines, " + std::to_string(max_voxels) + " voxels, fine resolution " +
            std::to_string(rep.fine_resolution) + "; manifold candidates had genus" +
            (found.empty() ? std::string(" (none)") : found));
  }
  Polycube::Grid_lines lines;
  for(int a = 0; a < 3; ++a)
    for(int p : best->lines[a]) lines[a].push_back(origin[a] + p * h);
  Polycube result(lines, best->cells);
  result.validate();
  rep.chosen = best->summary;
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if(report) *report = rep;
  return result;
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_CONSTRUCTION_H
