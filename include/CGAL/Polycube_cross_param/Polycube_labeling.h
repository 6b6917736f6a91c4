// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Six-direction polycube labelings of a triangle mesh (ALGORITHM.md section 3, step 1): reading a
// labeling file, checking that it can be the labeling of a polycube, and computing one
// automatically (normal directions, a Potts graph cut, a validity repair loop).
#ifndef CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_LABELING_H
#define CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_LABELING_H

#include <CGAL/Polycube_cross_param/Error.h>
#include <CGAL/Polycube_cross_param/internal/Polycube_labeling/automatic.h>
#include <CGAL/Polycube_cross_param/internal/Polycube_labeling/charts.h>
#include <CGAL/Polycube_cross_param/internal/Polycube_labeling/face_graph.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstddef>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief The six directions a face of a polycube labeling can have, with the integer values of the
labeling files (0..5 = +X, -X, +Y, -Y, +Z, -Z).

A labeling is a `std::vector<int>` of these values, indexed by face index (the order of
`faces(tm)`, i.e. the face index map of the mesh, which for a mesh read from a file is the order of
the faces in the file).
*/
enum class Direction_label : int {
  positive_x = 0, ///< +X
  negative_x = 1, ///< -X
  positive_y = 2, ///< +Y
  negative_y = 3, ///< -Y
  positive_z = 4, ///< +Z
  negative_z = 5  ///< -Z
};

/*!
\brief returns the axis of a label.
\param label a label in 0..5
\return 0, 1 or 2 for X, Y or Z
*/
inline int label_axis(int label) { return label / 2; }

/*!
\brief returns the opposite direction of a label (+X and -X, ...).
\param label a label in 0..5
\return the label of the opposite direction
*/
inline int opposite_label(int label) { return label ^ 1; }

/*!
\brief returns the unit vector of a label's direction.
\param label a label in 0..5
\return the direction as {x, y, z}
*/
inline std::array<double, 3> label_direction(int label)
{
  std::array<double, 3> d{{0, 0, 0}};
  d[label / 2] = (label % 2 == 0) ? 1.0 : -1.0;
  return d;
}

/*!
\brief returns the name of a label ("+X", "-X", ...).
\param label a label in 0..5
\return its name, or "?" outside 0..5
*/
inline std::string label_name(int label)
{
  static const char* names[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
  return (label >= 0 && label < 6) ? names[label] : "?";
}

/*!
\brief The error codes of the labeling stage.
*/
enum class Labeling_error_code : int {
  cannot_open = 1,        ///< the labeling file cannot be opened
  not_an_integer = 2,     ///< a line of the file is not one integer
  label_out_of_range = 3, ///< a label is not in 0..5
  wrong_face_count = 4,   ///< the number of labels differs from the number of faces
  not_a_triangle_mesh = 5 ///< the mesh has a face that is not a triangle, or a border
};

/*!
\brief returns the message of a labeling error code.
\param code the error code
\return a one-line description of `code`
*/
inline std::string labeling_error_message(Labeling_error_code code)
{
  switch(code) {
  case Labeling_error_code::cannot_open:
    return "cannot open the labeling file";
  case Labeling_error_code::not_an_integer:
    return "a line of the labeling file is not one integer";
  case Labeling_error_code::label_out_of_range:
    return "a label is not in 0..5 (+X,-X,+Y,-Y,+Z,-Z)";
  case Labeling_error_code::wrong_face_count:
    return "the number of labels differs from the number of faces";
  case Labeling_error_code::not_a_triangle_mesh:
    return "the mesh is not a closed triangle mesh";
  }
  return "unknown labeling error";
}

/*!
\brief Exception thrown by the labeling stage on invalid input (always `Failure_kind::bad_input`).
*/
class Labeling_error : public Error
{
public:
  /*!
  \brief constructs the exception.
  \param code what is wrong
  \param detail where it is wrong (file, line, value)
  \param line the 1-based line of the file, or 0
  */
  Labeling_error(Labeling_error_code code, const std::string& detail, std::size_t line = 0)
      : Error(Failure_kind::bad_input, labeling_error_message(code) + ": " + detail), code_(code), line_(line)
  {}

  /// \return the error code.
  Labeling_error_code code() const noexcept { return code_; }

  /// \return the 1-based line of the labeling file where the error is, or 0.
  std::size_t line() const noexcept { return line_; }

private:
  Labeling_error_code code_;
  std::size_t line_;
};

/*!
\brief reads a labeling from a stream: one integer in 0..5 per line; blank lines and lines
starting with `#` are skipped.
\param in the stream
\param name the name used in error messages (e.g. the file name)
\return the labels in line order
\throws Labeling_error with the 1-based line number when a line is not one integer or not in 0..5
*/
inline std::vector<int> read_labeling(std::istream& in, const std::string& name = "<stream>")
{
  std::vector<int> labels;
  std::string line;
  std::size_t line_number = 0;
  while(std::getline(in, line)) {
    ++line_number;
    if(!line.empty() && line.back() == '\r')
      line.pop_back();
    const std::size_t first = line.find_first_not_of(" \t");
    if(first == std::string::npos || line[first] == '#')
      continue;
    std::istringstream ls(line);
    long value = 0;
    std::string rest;
    if(!(ls >> value) || (ls >> rest))
      throw Labeling_error(Labeling_error_code::not_an_integer,
                           name + ":" + std::to_string(line_number) + ": '" + line + "'", line_number);
    if(value < 0 || value > 5)
      throw Labeling_error(Labeling_error_code::label_out_of_range,
                           name + ":" + std::to_string(line_number) + ": " + std::to_string(value), line_number);
    labels.push_back(int(value));
  }
  return labels;
}

/*!
\brief reads a labeling file (`*_labeling.txt`, `*.flag`): one integer in 0..5 per line, in the
face order of the mesh.
\param file the path of the file
\param expected_faces the number of faces of the mesh, or 0 to accept any count
\return the labels in line order
\throws Labeling_error (cannot open, a bad line with its number, or a count other than `expected_faces`)
*/
inline std::vector<int> read_labeling(const std::string& file, std::size_t expected_faces = 0)
{
  std::ifstream in(file);
  if(!in)
    throw Labeling_error(Labeling_error_code::cannot_open, file);
  std::vector<int> labels = read_labeling(in, file);
  if(expected_faces != 0 && labels.size() != expected_faces)
    throw Labeling_error(Labeling_error_code::wrong_face_count,
                         file + ": " + std::to_string(labels.size()) + " labels for " +
                             std::to_string(expected_faces) + " faces");
  return labels;
}

/*!
\brief writes a labeling in the format `read_labeling()` reads.
\param file the path of the file (created or replaced)
\param labels the labels in face order
\return whether the file was written
*/
inline bool write_labeling(const std::string& file, const std::vector<int>& labels)
{
  std::ofstream out(file);
  for(int l : labels)
    out << l << '\n';
  return bool(out);
}

/*!
\brief The kinds of violations of polycube-labeling validity.
*/
enum class Labeling_violation_code : int {
  chart_not_a_disk = 1,       ///< a chart is not a topological disk (Euler characteristic or boundary loops other than 1)
  opposite_charts_adjacent = 2, ///< two charts of opposite directions share an edge
  impossible_corner = 3,      ///< at a vertex where three or more charts meet, the directions cannot form a polycube vertex
  wrong_turning_number = 4,   ///< the boundary of a disk chart does not turn by one full turn (too few corners, or turning back)
  mesh_border = 5,            ///< a face has no neighbour across an edge (the mesh is not closed)
  degenerate_edge = 6,        ///< a chart boundary arc, along axis c, has end corners on one plane of axis c (a polycube edge of length zero)
  /// the directions of the polycube edges order the planes of an axis in a cycle, for every choice
  /// of the directions the mesh leaves free (and of the reversals of the mesh's own directions on
  /// a cycle) that lets every chart turn by four quarter turns: no plane coordinates give every
  /// edge a positive length
  plane_order_cycle = 7
};

/*!
\brief returns the name of a violation code.
\param code the code
\return a short name
*/
inline std::string labeling_violation_name(Labeling_violation_code code)
{
  switch(code) {
  case Labeling_violation_code::chart_not_a_disk:
    return "chart_not_a_disk";
  case Labeling_violation_code::opposite_charts_adjacent:
    return "opposite_charts_adjacent";
  case Labeling_violation_code::impossible_corner:
    return "impossible_corner";
  case Labeling_violation_code::wrong_turning_number:
    return "wrong_turning_number";
  case Labeling_violation_code::mesh_border:
    return "mesh_border";
  case Labeling_violation_code::degenerate_edge:
    return "degenerate_edge";
  case Labeling_violation_code::plane_order_cycle:
    return "plane_order_cycle";
  }
  return "unknown";
}

/*!
\brief One violation of validity, with an example element.
*/
struct Labeling_violation
{
  Labeling_violation_code code; ///< what is wrong
  std::size_t chart;            ///< the chart concerned (index into the charts of the check), or `npos`
  std::size_t face;             ///< an example face (face index), or `npos`
  std::size_t vertex;           ///< an example vertex (vertex index), or `npos`
  std::string message;          ///< a complete sentence naming the elements and counts
  /// "no element".
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
};

/*!
\brief One polycube edge of a labeling: a boundary arc between two disk charts, with the direction
the polycube gives it along its axis.
*/
struct Labeling_edge
{
  std::size_t chart_a;      ///< the chart walking the arc forward (the smaller chart index)
  std::size_t chart_b;      ///< the chart on the other side
  std::size_t first_vertex; ///< the corner where the arc starts, walking the boundary of `chart_a` with the chart on the left
  std::size_t last_vertex;  ///< the corner where it ends
  int axis;                 ///< the axis the edge runs along (0, 1, 2 for X, Y, Z), orthogonal to both charts
  /// +1 when the edge runs from `first_vertex` to `last_vertex` along the positive axis, -1 along the negative one.
  int direction;
  /// Whether the mesh leaves the direction open (the displacement of the end corners along the
  /// axis is below 0.2 times the arc's length): the direction is then the one chosen so that
  /// both charts and all others turn by four quarter turns.
  bool free;
  /// Whether the direction is against the one the mesh decides (not `free`): the directions the
  /// mesh decides order the planes of the axis in a cycle, and the check reverses this edge to
  /// break it while every chart still turns by four quarter turns.
  bool reversed;
};

/*!
\brief The result of checking a labeling: every violation, and a summary of its charts.
*/
struct Labeling_check
{
  /// Every violation found (an opposite adjacency is listed once per pair of charts).
  std::vector<Labeling_violation> violations;
  /// The chart of every face (face index order).
  std::vector<std::size_t> chart_of_face;
  /// The label of every chart.
  std::vector<int> chart_labels;
  std::size_t charts = 0;  ///< number of charts
  std::size_t corners = 0; ///< number of vertices where three or more charts meet
  /// The polycube edges between disk charts, with one direction each, consistent between the two
  /// charts of every edge (see `check_polycube_labeling()`).
  std::vector<Labeling_edge> edges;
  /// Number of violations per code (index: the code's integer value; 0 unused).
  std::array<std::size_t, 8> count{{0, 0, 0, 0, 0, 0, 0, 0}};

  /// \return whether the labeling has no violation.
  bool valid() const { return violations.empty(); }

  /// \return a one-line summary ("valid, 24 charts, 40 corners" or the counts per violation code).
  std::string summary() const
  {
    std::string s = (valid() ? "valid, " : "INVALID, ") + std::to_string(charts) + " charts, " +
                     std::to_string(corners) + " corners";
    for(int c = 1; c <= 7; ++c)
      if(count[std::size_t(c)] > 0)
        s += ", " + std::to_string(count[std::size_t(c)]) + " " +
             labeling_violation_name(static_cast<Labeling_violation_code>(c));
    return s;
  }
};

/// \cond SKIP_IN_MANUAL
namespace internal {
namespace labeling {

inline Labeling_check check(const Face_graph& g, const std::vector<int>& labels)
{
  Labeling_check r;
  const Chart_structure s = analyse_charts(g, labels);
  r.chart_of_face = s.chart_of_face;
  r.charts = s.charts.size();
  r.corners = s.corners.size();
  for(const Chart& c : s.charts)
    r.chart_labels.push_back(c.label);
  auto add = [&](Labeling_violation_code code, std::size_t chart, std::size_t face, std::size_t vertex,
                 const std::string& msg) {
    r.violations.push_back(Labeling_violation{code, chart, face, vertex, msg});
    ++r.count[std::size_t(code)];
  };
  const std::size_t npos = Labeling_violation::npos;
  auto chart_text = [&](std::size_t c) {
    return "chart " + std::to_string(c) + " (" + label_name(s.charts[c].label) + ", " +
           std::to_string(s.charts[c].faces.size()) + " faces)";
  };
  for(std::size_t f = 0; f < g.num_faces(); ++f)
    for(int i = 0; i < 3; ++i)
      if(g.neighbor[f][i] == no_index) {
        add(Labeling_violation_code::mesh_border, s.chart_of_face[f], f, g.vertices[f][i],
            "face " + std::to_string(f) + " has a border edge: a polycube labeling needs a closed mesh");
        f = g.num_faces() - 1;
        break;
      }
  for(std::size_t c = 0; c < s.charts.size(); ++c) {
    const Chart& chart = s.charts[c];
    if(!chart.disk())
      add(Labeling_violation_code::chart_not_a_disk, c, chart.faces.front(), npos,
          chart_text(c) + " is not a disk: Euler characteristic " + std::to_string(chart.euler) + ", " +
              std::to_string(chart.loops.size()) + " boundary loop(s), e.g. face " + std::to_string(chart.faces.front()));
  }
  std::set<std::pair<std::size_t, std::size_t>> reported;
  for(const auto& e : s.opposite_edges) {
    const std::size_t f = e.first, n = g.neighbor[e.first][e.second];
    std::size_t a = s.chart_of_face[f], b = s.chart_of_face[n];
    if(a > b)
      std::swap(a, b);
    if(!reported.insert({a, b}).second)
      continue;
    add(Labeling_violation_code::opposite_charts_adjacent, a, f, g.vertices[f][e.second],
        chart_text(a) + " and " + chart_text(b) + " have opposite directions and share an edge, e.g. between faces " +
            std::to_string(f) + " and " + std::to_string(n));
  }
  for(const Corner_vertex& cv : s.corners) {
    if(corner_is_possible(cv))
      continue;
    std::string seq;
    for(int l : cv.sector_labels)
      seq += (seq.empty() ? "" : " ") + label_name(l);
    add(Labeling_violation_code::impossible_corner, cv.sector_charts.front(), npos, cv.vertex,
        "vertex " + std::to_string(cv.vertex) + " where " + std::to_string(cv.sector_labels.size()) +
            " charts meet (" + seq + ", boundary edges per axis X/Y/Z " + std::to_string(cv.edges_per_axis[0]) + "/" +
            std::to_string(cv.edges_per_axis[1]) + "/" + std::to_string(cv.edges_per_axis[2]) +
            ") cannot be a polycube vertex");
  }
  for(std::size_t c = 0; c < s.charts.size(); ++c) {
    const Chart& chart = s.charts[c];
    if(!chart.disk())
      continue;
    int turns = 0, left = 0, right = 0, reversals = 0;
    if(chart_turning(chart, s.charts, turns, left, right, reversals))
      continue;
    std::string why;
    if(chart.arcs.size() < 2)
      why = "its boundary has no corner (one neighbouring chart)";
    else
      why = "turning number " + std::to_string(turns) + " quarter turns (" + std::to_string(left) + " convex, " +
            std::to_string(right) + " concave corners, " + std::to_string(reversals) + " reversals over " +
            std::to_string(chart.arcs.size()) + " arcs), a polycube face needs 4";
    add(Labeling_violation_code::wrong_turning_number, c, chart.faces.front(), npos, chart_text(c) + ": " + why);
  }
  {
    const Edge_directions dirs = edge_directions(s);
    for(const Edge_direction& e : dirs.edges)
      r.edges.push_back(
          Labeling_edge{e.chart_a, e.chart_b, e.first, e.last, e.axis, e.direction, e.free, e.reversed});
    if(dirs.cycle_edge != no_index) {
      static const char* names[3] = {"X", "Y", "Z"};
      const Edge_direction& e = dirs.edges[dirs.cycle_edge];
      std::size_t decided = 0;
      for(std::size_t k : dirs.cycle)
        decided += !dirs.edges[k].free;
      add(Labeling_violation_code::plane_order_cycle, e.chart_a, s.charts[e.chart_a].faces.front(), e.first,
          "the directions of " + std::to_string(dirs.cycle.size()) + " polycube edges along " + names[e.axis] + " (" +
              std::to_string(decided) + " of them decided by the mesh" +
              (dirs.mesh_cycle.empty() ? std::string()
                                       : ", whose own directions have a cycle of " + std::to_string(dirs.mesh_cycle.size()) +
                                             " edges that no reversal keeping every chart's four quarter turns breaks") +
              ") order their planes in a cycle, so one of them has no positive length, e.g. the edge between " +
              chart_text(e.chart_a) + " and " + chart_text(e.chart_b) + " from vertex " + std::to_string(e.first) +
              " to vertex " + std::to_string(e.last));
    }
    for(std::size_t c : dirs.inconsistent_charts)
      add(Labeling_violation_code::wrong_turning_number, c, s.charts[c].faces.front(), npos,
          chart_text(c) + ": its boundary turns by four quarter turns only with directions of the arcs the mesh "
                          "leaves free that its neighbours cannot share (" +
              std::to_string(s.charts[c].arcs.size()) + " arcs)");
  }
  static const char* axis_names[3] = {"X", "Y", "Z"};
  for(const Degenerate_arc& d : degenerate_arcs(s, g.num_vertices())) {
    const std::string ax = axis_names[d.axis];
    const std::string why = d.end_chart_first == d.end_chart_last
                                ? "both touch " + chart_text(d.end_chart_first)
                                : "they touch " + chart_text(d.end_chart_first) + " and " + chart_text(d.end_chart_last) +
                                      ", which lie on one " + ax + " plane (joined through corners)";
    add(Labeling_violation_code::degenerate_edge, d.chart_a, s.charts[d.chart_a].faces.front(), d.first,
        "the polycube edge between " + chart_text(d.chart_a) + " and " + chart_text(d.chart_b) + ", from vertex " +
            std::to_string(d.first) + " to vertex " + std::to_string(d.last) + " along " + ax +
            ", has no length: its end corners must lie on two different " + ax + " planes, but " + why);
  }
  return r;
}

} // namespace labeling
} // namespace internal
/// \endcond

/*!
\brief checks that a six-direction labeling of a closed triangle mesh can be the labeling of a
polycube, and reports every violation with an example.

A chart is a connected set of faces with one label (connected across edges). The labeling is valid
when
- every chart is a topological disk (Euler characteristic 1 and one boundary loop);
- no two charts of opposite directions share an edge (each chart boundary arc is a polycube edge,
  whose two charts have orthogonal directions, and it runs along the third axis);
- at every vertex where three or more charts meet, the boundary edges around it, each along the
  axis orthogonal to its two charts, pair up by axis leaving nothing or exactly one edge per axis,
  and use at least two axes (the vertex configurations of a polycube; Mestrallet et al. 2025);
- the boundary of every chart, walked with the chart on its left and each arc directed along its
  axis, turns by exactly four quarter turns (convex minus concave corners) without turning back,
  as the boundary of a polycube face does; this also rejects charts with fewer than four corners.
  An arc's direction is the sign of the net displacement of its end points along its axis; when
  that displacement is below 0.2 times the arc's length (the mesh does not extend the arc along
  its axis, e.g. the end of a thin step) both directions are tried, with one direction per arc
  shared by its two charts (a search over these free directions; `Labeling_check::edges` gives the
  chosen ones);
- every polycube edge has a length: the charts of one axis meeting at a corner lie on one plane,
  and so do, transitively, all charts joined by such corners; the two end corners of an arc
  (between charts of axes a and b, running along the third axis c) must touch charts of axis c on
  two different planes (`Labeling_violation_code::degenerate_edge`);
- the directions of the edges order the planes of each axis without a cycle
  (`Labeling_violation_code::plane_order_cycle`). The free directions are searched for an order
  without a cycle with every chart turning by four quarter turns; when the directions the mesh
  decides have a cycle on their own, the decided edges whose two planes lie in one strongly
  connected component of that order are searched too (an edge reversed that way has
  `Labeling_edge::reversed` set, and the map stage takes that direction). A cycle is reported
  when no choice breaks it (for the mesh's own cycles: when the bounded search was complete).

The first three conditions and the last one are combinatorial; the turning number uses the
positions of the arc end points, and is a necessary condition (the free directions are made
consistent between the two charts of an arc). The separations the map stage adds between sides
of one chart polygon that would meet are not part of the check.
\tparam TriangleMesh a model of `FaceListGraph`
\tparam NamedParameters a sequence of named parameters
\param tm a closed triangle mesh
\param labels one label in 0..5 per face, in face index order
\param np an optional sequence of named parameters among: `vertex_point_map`, `vertex_index_map`,
`face_index_map`
\return the violations and the charts
\throws Labeling_error if a face is not a triangle, the number of labels differs from the number
of faces, or a label is out of range
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Labeling_check check_polycube_labeling(const TriangleMesh& tm, const std::vector<int>& labels,
                                       const NamedParameters& np = parameters::default_values())
{
  const internal::labeling::Face_graph g = internal::labeling::make_face_graph(tm, np);
  if(!g.triangles)
    throw Labeling_error(Labeling_error_code::not_a_triangle_mesh, "a face is not a triangle");
  if(labels.size() != g.num_faces())
    throw Labeling_error(Labeling_error_code::wrong_face_count,
                         std::to_string(labels.size()) + " labels for " + std::to_string(g.num_faces()) + " faces");
  for(std::size_t f = 0; f < labels.size(); ++f)
    if(labels[f] < 0 || labels[f] > 5)
      throw Labeling_error(Labeling_error_code::label_out_of_range,
                           "face " + std::to_string(f) + ": " + std::to_string(labels[f]));
  return internal::labeling::check(g, labels);
}

/*!
\brief Options of the automatic labeling, with their defaults. All costs are scale-free.
*/
struct Labeling_options
{
  /// Run the Potts graph cut after the per-face normal labeling.
  bool graph_cut = true;
  /// Weights of the Potts smoothness term per edge (edge length over mean edge length), relative
  /// to the data term per face (area over mean area times the fidelity cost), tried in order (each
  /// with every `absorb_ratios` value) until the repaired labeling is valid; the result is the
  /// first valid one, else the one with the lowest weighted violation count of the repair. Larger: fewer, more compact charts.
  std::vector<double> compactness = {1.0, 2.0, 0.5, 3.0};
  /// Width of the Gaussian fidelity cost \f$1 - \exp(-\frac12((n\cdot d - 1)/\sigma)^2)\f$ of
  /// giving a face of unit normal \f$n\f$ the direction \f$d\f$.
  double fidelity_sigma = 0.2;
  /// Run the validity repair loop.
  bool repair = true;
  /// Charts with less than this fraction of the total area are absorbed into a neighbour first.
  double min_chart_area_fraction = 1e-3;
  /// Maximum number of repair rounds (one accepted edit per round).
  std::size_t max_repair_rounds = 400;
  /// Maximum number of candidate edits tried per round.
  std::size_t max_trials_per_round = 200;
  /// Weight, in the repair objective, of the area fraction of misaligned normals
  /// (\f$\sum A (1 - n\cdot d) / \sum A\f$) against the violations (weights 1 to 4 each).
  double repair_fidelity_weight = 10.0;
  /// Ratios of neighbour area to chart area up to which the repair may relabel a whole
  /// neighbouring chart with the label of a chart whose boundary turns wrongly; one attempt per
  /// value (for each compactness), in order: the small ratio keeps the labeling close to the
  /// normals, the unbounded one (infinity) merges more readily and reaches validity more often.
  std::vector<double> absorb_ratios = {2.0, std::numeric_limits<double>::infinity()};
  /// Further values of `repair_fidelity_weight`, each tried with the whole (compactness, absorb
  /// ratio) schedule once every attempt with `repair_fidelity_weight` has stayed invalid: a
  /// lower weight lets the repair move labels further from the normals. The attempts of a
  /// labeling found valid earlier are unchanged; a labeling that stays invalid costs one more
  /// schedule per value. Empty by default: measured with {3}, blub_cinolib.obj becomes valid but
  /// far from its normals (misfit 0.41 against 0.13), and the map stage cannot realise it; the
  /// other invalid shared meshes stay invalid.
  std::vector<double> fallback_fidelity_weights = {};
  /// After every attempt above has stayed invalid, run the whole schedule again with ridge cuts:
  /// a chart with several boundary loops (a ring around a handle) is first cut once by a ridge or
  /// a groove (a strip keeping the chart's direction, raised or lowered by two walls) before the
  /// steps (one wall, which needs a second cut elsewhere to have a height), and a chart pinched at
  /// a vertex first gives the faces of one of its sectors there to the chart beside them.
  /// Labelings found valid earlier are unchanged.
  bool ridge_cuts = true;
  /// After every attempt above has stayed invalid, a last pass: the repair of the best labeling
  /// found continues, then the (compactness, absorb ratio) schedule runs again from the graph cuts,
  /// with ridge cuts, and with the check's own rule for the plane order in the objective besides
  /// the ridge attempts' strict one (a cycle that reversing directions the mesh decides would
  /// break, every chart still turning by four quarter turns, does not count, so the repair may pass
  /// through such labelings; a result is valid only without them, as in the ridge attempts). The
  /// repair may then also split the plane of a cycle of the plane order (at a corner where two
  /// charts of one axis touch, which puts them on one plane, the faces of one of them around it
  /// take the label of another chart met there) and cut a ring pinched at a vertex (its one
  /// boundary loop taken as the two loops it joins there). The pass has a trial budget of its own,
  /// `max_trials / 4`. Labelings found valid earlier are unchanged. Measured: blub_cinolib.obj
  /// becomes valid (6 charts, far from its normals: misfit 0.44 against 0.13; map certified,
  /// E_angle 1.97).
  bool last_pass = true;
  /// Two-edit look-ahead of the repair, used in a round where no single edit lowers the
  /// objective: the number of best rejected edits each followed by a second edit (0: no
  /// look-ahead).
  std::size_t lookahead_width = 4;
  /// Two-edit look-ahead: the number of second edits evaluated after each of the
  /// `lookahead_width` rejected edits (the look-ahead evaluates at most the product per round).
  std::size_t lookahead_trials = 60;
  /// Budget of the whole labeling in candidate edits evaluated by the repair (all attempts, the
  /// look-ahead included): once spent, the running repair stops before its next round or
  /// look-ahead branch and no further attempt starts (the result is then the best attempt so far,
  /// and `Labeling_result::budget_spent` is set). The count does not depend on the machine or its
  /// load, so neither does the result. Measured without a limit: the labelings that end valid
  /// use at most 15,749 trials (rocker_arm.obj, 22.7 s of CPU; camel_closed_cgal.off 10,932); the
  /// default caps a mesh that stays invalid at about a minute of CPU. The last pass
  /// (`Labeling_options::last_pass`) has a budget of its own, `max_trials / 4`.
  std::size_t max_trials = 40000;
  /// Wall-clock safety bound of the whole labeling in seconds (all attempts), applied like
  /// `max_trials` (`Labeling_result::timed_out` is then set). Off (infinity) by default: with a
  /// finite value the result may depend on the machine's speed and load.
  double max_seconds = std::numeric_limits<double>::infinity();
};

/*!
\brief The result of the automatic labeling, with what each step did.
*/
struct Labeling_result
{
  std::vector<int> labels;                ///< one label per face, in face index order
  std::size_t charts_by_normals = 0;      ///< charts of the per-face normal labeling
  std::size_t charts_after_graph_cut = 0; ///< charts after the graph cut (of the returned attempt)
  std::size_t charts = 0;                 ///< charts of the final labeling
  std::size_t repair_rounds = 0;          ///< rounds of the repair loop
  std::size_t repair_edits = 0;           ///< accepted edits (including tiny-chart absorptions)
  std::size_t repair_trials = 0;          ///< candidate edits evaluated
  Labeling_check check;                   ///< the independent check of the final labeling
  /// Area-weighted mean of \f$1 - n\cdot d\f$ (face normal against its label's direction) of the
  /// per-face normal labeling: the lower bound of `misfit`.
  double misfit_by_normals = 0;
  /// Area-weighted mean of \f$1 - n\cdot d\f$ of the returned labeling (0: every face labelled
  /// by its exact normal direction; 1: 90 degrees on average).
  double misfit = 0;
  double compactness = 0;                 ///< the compactness of the returned attempt
  double absorb_ratio = 0;                ///< the absorb ratio of the returned attempt
  double fidelity_weight = 0;             ///< the repair fidelity weight of the returned attempt
  bool ridge_cuts = false;                ///< whether the returned attempt cut rings by ridges (`Labeling_options::ridge_cuts`)
  bool last_pass = false;                 ///< whether the returned attempt is one of the last pass (`Labeling_options::last_pass`)
  std::size_t attempts = 0;               ///< number of (compactness, absorb ratio, fidelity weight) attempts made
  double seconds_graph_cut = 0;           ///< time of the graph cuts (all attempts)
  double seconds_repair = 0;              ///< time of the repair loops (all attempts)
  std::size_t total_trials = 0;           ///< candidate edits evaluated by the repairs of all attempts
  bool budget_spent = false;              ///< the `Labeling_options::max_trials` budget was spent
  bool timed_out = false;                 ///< the `Labeling_options::max_seconds` budget was spent
};

/*!
\brief computes a six-direction polycube labeling of a closed triangle mesh: each face gets the
direction closest to its normal, a Potts graph cut (`CGAL::alpha_expansion_graphcut` with
`CGAL::Alpha_expansion_MaxFlow_tag`) makes the charts compact, and a greedy repair loop edits the
labels around each violation of `check_polycube_labeling()` (absorbing small charts, bands along
opposite contacts relabelled with an orthogonal direction, strips cutting charts with several
boundary loops, relabelled corner neighbourhoods; for a degenerate edge, a strip cutting the chart
both its ends touch into two, so that a step cutting a ring gets its partner on the other side,
or the end chart grown over a short edge; for a cycle of the plane order, a chart of the cycle
flipped to the opposite direction; a disk chart whose boundary turns once the wrong way round,
every corner concave, flipped to the opposite direction), keeping an edit only when it lowers a weighted count of
violations. When no single edit helps, the few best rejected edits are each followed by a second
edit around their violations (a two-edit look-ahead, bounded by `Labeling_options::lookahead_width`
and `Labeling_options::lookahead_trials`). Each candidate edit is evaluated on an updated chart
analysis: the charts the edit does not touch are kept, a big chart the edit only trims or extends
is updated around the edit, and only the other touched charts are flooded again. The whole
labeling stops after `Labeling_options::max_trials` candidate edits (a count, so the result does not
depend on the machine's load), or at `Labeling_options::max_seconds` when that is finite. The attempts run the compactness schedule with
every absorb ratio, first with `Labeling_options::repair_fidelity_weight`, then with each of
`Labeling_options::fallback_fidelity_weights`, then (`Labeling_options::ridge_cuts`) all of these
again with rings cut by ridges and grooves before steps, then (`Labeling_options::last_pass`) the
last pass, and stop at the first valid labeling.

The result is checked independently; it may still be invalid (see `Labeling_result::check`).
\tparam TriangleMesh a model of `FaceListGraph`
\tparam NamedParameters a sequence of named parameters
\param tm a closed triangle mesh
\param options the options
\param np an optional sequence of named parameters among: `vertex_point_map`, `vertex_index_map`,
`face_index_map`
\return the labels, the chart counts of every step and the check of the final labeling
\throws Labeling_error if a face is not a triangle
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Labeling_result compute_polycube_labeling(const TriangleMesh& tm, const Labeling_options& options = Labeling_options(),
                                          const NamedParameters& np = parameters::default_values())
{
  using Clock = std::chrono::steady_clock;
  namespace il = internal::labeling;
  const il::Face_graph g = il::make_face_graph(tm, np);
  if(!g.triangles)
    throw Labeling_error(Labeling_error_code::not_a_triangle_mesh, "a face is not a triangle");
  Labeling_result best;
  bool have_best = false, best_valid = false;
  double best_score = std::numeric_limits<double>::infinity();
  const std::vector<int> by_normals = il::normal_labeling(g);
  const std::size_t charts_by_normals = il::analyse_charts(g, by_normals).charts.size();
  std::vector<double> schedule = options.compactness;
  if(schedule.empty() || !options.graph_cut)
    schedule.assign(1, schedule.empty() ? 1.0 : schedule.front());
  double seconds_graph_cut = 0, seconds_repair = 0;
  std::vector<double> ratios = options.absorb_ratios;
  if(ratios.empty())
    ratios.assign(1, std::numeric_limits<double>::infinity());
  struct Attempt
  {
    double compactness, ratio, fidelity_weight;
    bool ridges;
    bool last = false;      // an attempt of the last pass (Labeling_options::last_pass)
    bool from_best = false; // repair the best labeling so far instead of a new graph cut
  };
  std::vector<Attempt> attempts;
  std::vector<double> weights(1, options.repair_fidelity_weight);
  if(options.repair)
    weights.insert(weights.end(), options.fallback_fidelity_weights.begin(), options.fallback_fidelity_weights.end());
  for(bool ridges : {false, true}) {
    if(ridges && !(options.repair && options.ridge_cuts))
      break;
    for(double w : weights)
      for(double compactness : schedule)
        for(double ratio : ratios)
          attempts.push_back(Attempt{compactness, ratio, w, ridges});
  }
  if(options.repair && options.last_pass) {
    attempts.push_back(Attempt{0, 0, options.repair_fidelity_weight, options.ridge_cuts, true, true});
    for(double compactness : schedule)
      for(double ratio : ratios)
        attempts.push_back(Attempt{compactness, ratio, options.repair_fidelity_weight, options.ridge_cuts, true});
  }
  const std::size_t last_budget = options.max_trials / 4;
  std::size_t last_trials = 0;
  const auto start = Clock::now();
  const Clock::time_point deadline =
      options.max_seconds < 1e9
          ? start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>((std::max)(0.0, options.max_seconds)))
          : Clock::time_point::max();
  bool timed_out = false, budget_spent = false;
  std::size_t total_trials = 0;
  for(const auto& attempt : attempts) {
    // The last pass has a budget of its own; the other attempts share `max_trials`.
    if(best.attempts > 0 && (attempt.last ? last_trials >= last_budget : total_trials >= options.max_trials)) {
      budget_spent = true;
      if(attempt.last)
        break;
      continue;
    }
    if(best.attempts > 0 && Clock::now() >= deadline) {
      timed_out = true;
      break;
    }
    const double compactness = attempt.from_best ? best.compactness : attempt.compactness;
    const double ratio = attempt.from_best ? best.absorb_ratio : attempt.ratio;
    Labeling_result r;
    const auto t0 = Clock::now();
    r.charts_by_normals = charts_by_normals;
    if(attempt.from_best) {
      r.labels = best.labels;
      r.charts_after_graph_cut = best.charts_after_graph_cut;
    } else {
      r.labels = by_normals;
      if(options.graph_cut)
        il::graph_cut(g, r.labels, compactness, options.fidelity_sigma);
      r.charts_after_graph_cut = il::analyse_charts(g, r.labels).charts.size();
    }
    const auto t1 = Clock::now();
    if(options.repair) {
      const std::size_t budget = attempt.last ? last_budget - last_trials
                                              : (options.max_trials > total_trials ? options.max_trials - total_trials : 0);
      const il::Repair_statistics st =
          il::repair(g, r.labels, options.max_repair_rounds, options.min_chart_area_fraction,
                     options.max_trials_per_round, attempt.fidelity_weight, ratio, options.lookahead_width,
                     options.lookahead_trials, deadline, budget, attempt.ridges, attempt.last);
      timed_out = timed_out || st.timed_out;
      budget_spent = budget_spent || st.budget_spent;
      total_trials += st.trials;
      if(attempt.last)
        last_trials += st.trials;
      r.repair_rounds = st.iterations;
      r.repair_edits = st.edits;
      r.repair_trials = st.trials;
    }
    const auto t2 = Clock::now();
    r.check = il::check(g, r.labels);
    r.charts = r.check.charts;
    r.compactness = compactness;
    r.absorb_ratio = ratio;
    r.fidelity_weight = attempt.fidelity_weight;
    r.ridge_cuts = attempt.ridges;
    r.last_pass = attempt.last;
    seconds_graph_cut += std::chrono::duration<double>(t1 - t0).count();
    seconds_repair += std::chrono::duration<double>(t2 - t1).count();
    ++best.attempts;
    // Among invalid attempts, the lowest weighted violation count (the repair's objective): one
    // chart covering a whole genus-2 surface is one violation, but far from a polycube.
    const il::Scored r_scored = il::score(g, r.labels, options.repair_fidelity_weight, attempt.ridges, attempt.last);
    const double r_score = r_scored.score;
    // A ridge attempt is valid only with a plane order that the mesh's own directions do not
    // make cyclic (otherwise the map stage must reverse a wall and the wall's chart turns wrongly,
    // or the separations it adds between the sides of a chart close a cycle).
    const bool r_valid = r.check.valid() && (!attempt.ridges || r_scored.violations == 0);
    // (An invalid result of the last pass, scored by another rule, does not replace the best.)
    if(!have_best || (r_valid && !best_valid) || (r_valid == best_valid && !attempt.last && r_score < best_score)) {
      best_valid = r_valid;
      best_score = r_score;
      const std::size_t attempts = best.attempts;
      best = std::move(r);
      best.attempts = attempts;
      have_best = true;
    }
    if(best_valid)
      break;
  }
  auto mean_misfit = [&](const std::vector<int>& labels) {
    double m = 0;
    for(std::size_t f = 0; f < g.num_faces(); ++f)
      m += g.areas[f] * (1.0 - il::alignment(g, f, labels[f]));
    return g.total_area > 0 ? m / g.total_area : 0.0;
  };
  best.misfit_by_normals = mean_misfit(by_normals);
  best.misfit = mean_misfit(best.labels);
  best.seconds_graph_cut = seconds_graph_cut;
  best.seconds_repair = seconds_repair;
  best.timed_out = timed_out;
  best.budget_spent = budget_spent;
  best.total_trials = total_trials;
  return best;
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_LABELING_H
