// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// One polycube structure for the two meshes of a pair (ALGORITHM.md section 2, issue 6 item 3):
// two valid six-direction labelings whose charts correspond one to one, with the same directions,
// the same adjacency and the same cyclic order of neighbours around every chart (hence the same
// corners), each mesh keeping its own plane coordinates.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_PAIR_POLYCUBE_H
#define CGAL_POLYCUBE_CROSS_PARAM_PAIR_POLYCUBE_H

#include <CGAL/Polycube_cross_param/Error.h>
#include <CGAL/Polycube_cross_param/Polycube_labeling.h>
#include <CGAL/Polycube_cross_param/internal/Pair_polycube/pairing.h>

#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief The reasons why the paired labeling (`pair_target_labeling()`) fails.

Every code has its own message, given by `message(Pair_polycube_error_code)`.
*/
enum class Pair_polycube_error_code : int {
  /// the pairing needed more work than `Pair_polycube_options::max_work` allows
  work_limit_exceeded = 1
};

/*!
\brief returns the message of a paired-labeling error code.
\param code the error code
\return a short, human-readable sentence describing the code
*/
inline const char* message(Pair_polycube_error_code code)
{
  switch(code) {
  case Pair_polycube_error_code::work_limit_exceeded:
    return "the paired labeling needed more work than its limit (Pair_polycube_options::max_work) allows";
  }
  return "unknown paired-labeling error";
}

/*!
\brief Exception thrown by `pair_target_labeling()` and `compute_paired_labelings()`.

Its kind is `Failure_kind::method_failed` (the input is valid, the method gave up): a program
reports it with exit status 3.
*/
class Pair_polycube_error : public Error
{
public:
  /*!
  \brief constructs an error.
  \param code what went wrong
  \param work the work units counted when the pairing stopped
  \param limit the limit that was passed
  \param step the step of the pairing that passed it (e.g. "contact repair")
  */
  Pair_polycube_error(Pair_polycube_error_code code, std::size_t work, std::size_t limit, const std::string& step)
      : Error(Failure_kind::method_failed, std::string(message(code)) + ": " + std::to_string(work) + " units for " +
                                               std::to_string(limit) + ", passed in the " + step),
        code_(code), work_(work), limit_(limit), step_(step)
  {
  }

  /// \return the error code.
  Pair_polycube_error_code code() const noexcept { return code_; }
  /// \return the work units counted when the pairing stopped.
  std::size_t work() const noexcept { return work_; }
  /// \return the limit that was passed.
  std::size_t limit() const noexcept { return limit_; }
  /// \return the step of the pairing that passed the limit.
  const std::string& step() const noexcept { return step_; }

private:
  Pair_polycube_error_code code_;
  std::size_t work_;
  std::size_t limit_;
  std::string step_;
};

/*!
\brief The result of comparing the chart structures of two labelings under a chart correspondence.
*/
struct Chart_structure_comparison
{
  bool same = false;               ///< whether the two structures are equal
  std::size_t source_charts = 0;   ///< charts of the source labeling
  std::size_t target_charts = 0;   ///< charts of the target labeling
  std::size_t source_corners = 0;  ///< corners (vertices where three or more charts meet) of the source
  std::size_t target_corners = 0;  ///< corners of the target
  /// For every target chart (index of `check_polycube_labeling()` on the target), its source chart.
  std::vector<std::size_t> target_to_source_chart;
  /// The first difference found, in words ("" when `same`).
  std::string message;
};

/*!
\brief compares the chart structures of two labelings: same number of charts, every target chart
made of faces of one source chart id and each source chart hit once, same directions, and around
every chart the same cyclic sequence of neighbouring charts (this fixes the adjacency graph, the
arcs and the corners).
\tparam TriangleMesh a model of `FaceListGraph`
\param source the source mesh
\param source_labels a labeling of `source` (0..5 per face)
\param target the target mesh
\param target_labels a labeling of `target`
\param target_chart_id for every target face, the source chart (index of
`check_polycube_labeling(source, source_labels).chart_of_face`) it is meant to belong to
\return the comparison, with the chart correspondence when the structures agree
*/
template <class TriangleMesh>
Chart_structure_comparison compare_chart_structures(const TriangleMesh& source, const std::vector<int>& source_labels,
                                                    const TriangleMesh& target, const std::vector<int>& target_labels,
                                                    const std::vector<std::size_t>& target_chart_id)
{
  namespace il = internal::labeling;
  const il::Face_graph gs = il::make_face_graph(source, parameters::default_values());
  const il::Face_graph gt = il::make_face_graph(target, parameters::default_values());
  const il::Chart_structure ss = il::analyse_charts(gs, source_labels);
  const il::Chart_structure st = il::analyse_charts(gt, target_labels);
  const internal::pair_polycube::Comparison c = internal::pair_polycube::compare(ss, st, target_chart_id);
  Chart_structure_comparison r;
  r.same = c.same;
  r.message = c.message;
  r.source_charts = ss.charts.size();
  r.target_charts = st.charts.size();
  r.source_corners = ss.corners.size();
  r.target_corners = st.corners.size();
  r.target_to_source_chart = c.target_to_source;
  return r;
}

/*!
\brief Options of the paired labeling, with their defaults. All lengths are relative to the
target's bounding-box diagonal (scale-free).
*/
struct Pair_polycube_options
{
  /// Options of the automatic labeling of the source (when no source labeling is given).
  Labeling_options source_labeling;
  /// Length scale of the distance term of the data cost: a target face at this fraction of the
  /// diagonal from a chart's region costs 1 for that chart (linear in the distance).
  double distance_scale = 0.02;
  /// Weight of the normal term \f$1 - n\cdot d\f$ (face normal against the chart's direction).
  double normal_weight = 0.5;
  /// Number of nearest source samples examined per target face (their charts are the candidates).
  std::size_t neighbours = 48;
  /// Potts weights (edge length over mean edge length) tried in order after the nearest-chart
  /// transfers; 0 entries are skipped. Which attempt is returned: see `misfit_tolerance` and
  /// `structured_attempts`.
  std::vector<double> smoothness = {1.0, 3.0, 0.3};
  /// Try the nearest-chart transfer first (exact for a mesh paired with itself); when false only
  /// the graph cuts are tried (smoother chart boundaries).
  bool nearest_first = true;
  /// Try, after the nearest-chart transfer, the chart of least data cost per face (distance and
  /// normal terms), before the graph cuts. Off by default: on automatic camel/horse it did not
  /// give the source's structure (eighth session).
  bool nearest_with_normals = false;
  /// An attempt that gives the source's structure is returned at once when the target's misfit
  /// to its normals (area-weighted mean of \f$1 - n\cdot d\f$) is at most the source's plus this;
  /// otherwise the attempts continue (see `structured_attempts`).
  double misfit_tolerance = 0.02;
  /// Number of attempts giving the source's structure (each with a misfit above the tolerance)
  /// gathered before the one of least misfit is returned; 1 (default) returns the first that
  /// gives the structure. Measured with 2 on automatic camel/horse (33 charts): the graph cut
  /// w=1 was kept (misfit 0.345 against 0.353 for "nearest"), but the semi-regular cross map had
  /// 51 flipped triangles instead of 47 and the run 87 % more CPU, so it is not the default.
  std::size_t structured_attempts = 1;
  /// Charts smaller than this fraction of the source's area are merged into a neighbouring chart
  /// (`merge_small_charts()`) by `compute_paired_labelings()` before the source labeling is
  /// carried to the target; 0 disables it. Measured end to end (automatic camel/horse, eighth
  /// session): 0.002 merges 3 charts (39 -> 33), the semi-regular cross map has 47 flipped
  /// triangles instead of 70, E_angle 4.762 for 4.769; 0.005 (default) 6 merges (27 charts), 26
  /// flipped, E_angle 4.80, 24 % less CPU; 0.01 17 flipped but E_angle 6.33. cow/horse at 0.005:
  /// 1 merge (11 charts), 2 flipped instead of 6, E_angle 3.37 for 4.41; torus/donut unchanged.
  double min_chart_area = 0.005;
  /// Maximum number of rounds of the contact repair (relabel a face on a contact between charts
  /// that are not adjacent on the source).
  std::size_t max_repair_rounds = 60;
  /// Maximum number of rounds of the local structure repair that follows the chart-aware repair:
  /// around a chart whose cyclic sequence of neighbours differs from the source's, the faces along
  /// a boundary arc that the source does not have (a neighbour touched twice, an extra contact)
  /// are relabelled, 1 to 8 rings deep on either side, to the chart, to the arc's neighbour or to
  /// the neighbours before and after it; the candidate that brings the structure closest to the
  /// source's (charts, neighbour sequences, corners, violations) is kept while it gets closer.
  /// 0 disables it. A source chart missing on the target is first grown as one region (from the
  /// face of least cost for it, over faces whose normal fits its direction, to its share of the
  /// source's area), kept when the structure gets closer; the other edits are not tried while a
  /// chart is still missing.
  std::size_t structure_repair_rounds = 12;
  /// Budget of the local structure repair of one attempt: at most this many candidate edits are
  /// scored (each followed by the chart-aware repair and a structure check). A count, not a time,
  /// so the result does not depend on the machine or its load.
  std::size_t structure_repair_evaluations = 400;
  /// Rounds of the normal fit that follows once the target has the source's structure but fits
  /// its normals worse than the source fits its own (mean of area times \f$1 - n\cdot d\f$ over the
  /// area): the boundary faces whose normal fits a neighbouring chart better by more than 0.3 in
  /// \f$n\cdot d\f$ are given to it (all at once, else the best half, quarter, eighth), kept only
  /// when the structure stays the same and the misfit falls. 0 disables it. A mesh paired with
  /// itself is not changed (equal misfits). Off by default: on automatic camel/horse 8 rounds took
  /// the flipped triangles from 70 to 40 but the pairing's CPU about three times, and cow/horse's
  /// cross map E_angle rose from 4.64 to 5.91 (seventh session, not yet understood).
  std::size_t normal_fit_rounds = 0;
  /// Whether the local structure repair first grows a source chart the target lacks (from its
  /// least-cost target face over faces whose normal fits its direction, up to its share of the
  /// source's area; kept only when the structure distance falls).
  bool grow_missing_charts = false;
  /// Hard limit of the work of one `pair_target_labeling()` call, in work units (about one face
  /// visit of the repair loops each; every step is charged before it runs, so the count is
  /// deterministic). When it is passed the pairing stops with a `Pair_polycube_error` of code
  /// `Pair_polycube_error_code::work_limit_exceeded`. The default, 4e9, is about a minute of
  /// CPU; 0 disables the limit.
  std::size_t max_work = 4000000000u;
  /// Iterations of the non-rigid deformation of the source onto the target before the chart ids
  /// are carried (non-rigid ICP: nearest points of compatible normals both ways, a displacement
  /// field regularised by the source's graph Laplacian, its weight decreasing geometrically from
  /// `deformation_stiffness_start` to `deformation_stiffness_end`); 0 keeps the bounding-box map.
  std::size_t deformation_iterations = 10;
  /// Laplacian weight of the first deformation iteration (relative to a data weight of 1 per vertex).
  double deformation_stiffness_start = 200;
  /// Laplacian weight of the last deformation iteration.
  double deformation_stiffness_end = 2;
};

/*!
\brief A labeling whose small charts were merged into neighbouring charts (`merge_small_charts()`).
*/
struct Chart_merge_result
{
  std::vector<int> labels;   ///< the labeling after the merges (0..5 per face)
  std::size_t merged = 0;    ///< the number of charts merged into a neighbour
  Labeling_check check;      ///< `check_polycube_labeling()` of `labels`
};

/*!
\brief merges every chart of a labeling smaller than a fraction of the mesh's area into a
neighbouring chart, smallest first: into the neighbour whose direction the chart's face normals
fit best (area-weighted mean of \f$n\cdot d\f$), else the next best, keeping a merge only when
the labeling stays valid (`check_polycube_labeling()`); a chart no merge keeps valid stays.

A tiny chart of the source (e.g. a sliver of 0.05 % of the camel's area between two legs) has to
be carried to the target as a chart of its own, where it rarely fits; merged before the pairing,
it is no part of the shared structure.
\tparam TriangleMesh a model of `FaceListGraph`
\param mesh the mesh
\param labels a labeling of `mesh` (0..5 per face, face index order)
\param min_area_fraction charts with less than this fraction of the mesh's area are merged; 0
merges none
\return the labeling after the merges, their number and its check (valid when `labels` was)
*/
template <class TriangleMesh>
Chart_merge_result merge_small_charts(const TriangleMesh& mesh, const std::vector<int>& labels, double min_area_fraction)
{
  namespace il = internal::labeling;
  const il::Face_graph g = il::make_face_graph(mesh, parameters::default_values());
  Chart_merge_result r;
  r.labels = internal::pair_polycube::merge_small_chart_labels(g, labels, min_area_fraction, r.merged);
  r.check = il::check(g, r.labels);
  return r;
}

/*!
\brief Two labelings with one polycube structure.
*/
struct Pair_labelings
{
  std::vector<int> source_labels;                ///< the source labeling (0..5 per face)
  std::vector<int> target_labels;                ///< the target labeling
  std::vector<std::size_t> source_chart_of_face; ///< the chart of every source face (its id)
  std::vector<std::size_t> target_chart_of_face; ///< the source chart id given to every target face
  Labeling_check source_check;                   ///< `check_polycube_labeling()` of the source labels
  Labeling_check target_check;                   ///< `check_polycube_labeling()` of the target labels
  Chart_structure_comparison structure;          ///< the structure comparison of the returned labelings
  /// Whether both labelings are valid and have the same structure.
  bool shared = false;
  /// How the target labeling was obtained ("nearest", "graph cut w=...", or of the best failure).
  std::string route;
  std::size_t attempts = 0;          ///< target attempts made
  /// One line per target attempt: its route, labeling check and structure comparison.
  std::vector<std::string> attempt_messages;
  /// Work units counted by the pairing (see `Pair_polycube_options::max_work`).
  std::size_t work = 0;
  /// Candidate edits of the local structure repair scored (all attempts).
  std::size_t structure_evaluations = 0;
  double seconds_source = 0;         ///< time of the source labeling (0 when given)
  double seconds_target = 0;         ///< time of the target labeling (all attempts, repair and checks)
};

/*!
\brief computes a target labeling with the chart structure of a given valid source labeling.

The target must be aligned with the source (e.g. `transform_mesh()` with the matrix of
`align_meshes()`). The source's face centroids are mapped affinely, axis by axis, from the
source's bounding box onto the target's, and every target face gets, for every source chart among
those of its `Pair_polycube_options::neighbours` nearest samples, the data cost
\f$d/(\delta L) + w_n (1 - n\cdot d_c)\f$ (\f$d\f$ the distance to the chart's samples, \f$L\f$
the diagonal, \f$\delta\f$ `distance_scale`, \f$d_c\f$ the chart's direction; other charts cost
much more). The labels are the chart ids, not directions. Attempts, in order: the nearest chart
(argmin of the data cost without the normal term: exact for a mesh paired with itself), the
chart of least data cost (`nearest_with_normals`), then a Potts multi-label graph cut (`CGAL::alpha_expansion_graphcut` with
`CGAL::Alpha_expansion_MaxFlow_tag`) per `smoothness` weight. After every attempt a chart-aware
repair keeps each chart id's largest connected region, regrows the freed faces from the kept
regions by increasing cost (so every region stays connected), and relabels faces on contacts
between charts that are not adjacent on the source while this lowers the number of such contacts.
The direction labeling (chart id to its direction) is then checked with
`check_polycube_labeling()` and `compare_chart_structures()`. The first attempt passing both
whose misfit to the target's normals is within `misfit_tolerance` of the source's own is
returned; otherwise, of the first `structured_attempts` passing both, the one of least misfit;
without any, the attempt with the fewest problems (`shared` false). Every budget is a count
(rounds, candidate edits, work units), never a time: the result is the same on every machine and
under any load.
\tparam TriangleMesh a model of `FaceListGraph`
\param source the source mesh
\param source_labels a valid labeling of the source
\param aligned_target the target, aligned with the source
\param options the options
\return the two labelings and their comparison
\throws Pair_polycube_error with code `Pair_polycube_error_code::work_limit_exceeded` when the
pairing needs more than `Pair_polycube_options::max_work` work units
*/
template <class TriangleMesh>
Pair_labelings pair_target_labeling(const TriangleMesh& source, const std::vector<int>& source_labels,
                                    const TriangleMesh& aligned_target,
                                    const Pair_polycube_options& options = Pair_polycube_options())
{
  namespace il = internal::labeling;
  namespace ipp = internal::pair_polycube;
  const auto t0 = std::chrono::steady_clock::now();
  Pair_labelings r;
  r.source_labels = source_labels;
  const il::Face_graph gs = il::make_face_graph(source, parameters::default_values());
  const il::Face_graph gt = il::make_face_graph(aligned_target, parameters::default_values());
  const il::Chart_structure ss = il::analyse_charts(gs, source_labels);
  r.source_check = il::check(gs, source_labels);
  r.source_chart_of_face = ss.chart_of_face;
  ipp::Pairing_parameters pp;
  pp.distance_scale = options.distance_scale;
  pp.normal_weight = options.normal_weight;
  pp.neighbours = options.neighbours;
  pp.smoothness = options.smoothness;
  pp.max_repair_rounds = options.max_repair_rounds;
  pp.nearest = options.nearest_first;
  pp.structure_rounds = options.structure_repair_rounds;
  pp.structure_evaluations = options.structure_repair_evaluations;
  pp.normal_fit_rounds = options.normal_fit_rounds;
  pp.grow_missing_charts = options.grow_missing_charts;
  pp.nearest_with_normals = options.nearest_with_normals;
  pp.misfit_tolerance = options.misfit_tolerance;
  pp.structured_attempts = options.structured_attempts;
  pp.max_work = options.max_work;
  pp.deformation.iterations = options.deformation_iterations;
  pp.deformation.stiffness_start = options.deformation_stiffness_start;
  pp.deformation.stiffness_end = options.deformation_stiffness_end;
  ipp::Pairing_result pr;
  try {
    pr = ipp::pair_labeling(gs, ss, gt, pp);
  } catch(const ipp::Work_limit_reached& w) {
    throw Pair_polycube_error(Pair_polycube_error_code::work_limit_exceeded, w.work, w.limit, w.where);
  }
  r.work = pr.work;
  r.structure_evaluations = pr.evaluations;
  r.target_chart_of_face = std::move(pr.chart_id);
  r.target_labels = std::move(pr.labels);
  r.route = pr.route;
  r.attempts = pr.attempts;
  r.attempt_messages = pr.messages;
  r.target_check = il::check(gt, r.target_labels);
  const il::Chart_structure st = il::analyse_charts(gt, r.target_labels);
  const ipp::Comparison c = ipp::compare(ss, st, r.target_chart_of_face);
  r.structure.same = c.same;
  r.structure.message = c.message;
  r.structure.source_charts = ss.charts.size();
  r.structure.target_charts = st.charts.size();
  r.structure.source_corners = ss.corners.size();
  r.structure.target_corners = st.corners.size();
  r.structure.target_to_source_chart = c.target_to_source;
  r.shared = c.same && r.source_check.valid() && r.target_check.valid();
  r.seconds_target = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

/*!
\brief computes two labelings with one polycube structure: the source labelled automatically
(`compute_polycube_labeling()`, its charts under `Pair_polycube_options::min_chart_area` merged by
`merge_small_charts()`), the target by `pair_target_labeling()`.
\tparam TriangleMesh a model of `FaceListGraph`
\param source the source mesh
\param aligned_target the target, aligned with the source
\param options the options
\return the two labelings and their comparison (`shared` false when the source labeling is not
valid or the target could not be given its structure)
\throws Pair_polycube_error as `pair_target_labeling()`
*/
template <class TriangleMesh>
Pair_labelings compute_paired_labelings(const TriangleMesh& source, const TriangleMesh& aligned_target,
                                        const Pair_polycube_options& options = Pair_polycube_options())
{
  const auto t0 = std::chrono::steady_clock::now();
  const Labeling_result ls = compute_polycube_labeling(source, options.source_labeling);
  std::vector<int> labels = ls.labels;
  if(options.min_chart_area > 0 && ls.check.valid())
    labels = merge_small_charts(source, ls.labels, options.min_chart_area).labels;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Pair_labelings r = pair_target_labeling(source, labels, aligned_target, options);
  r.seconds_source = s;
  return r;
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_PAIR_POLYCUBE_H
