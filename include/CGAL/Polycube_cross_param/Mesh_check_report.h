// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_MESH_CHECK_REPORT_H
#define CGAL_POLYCUBE_CROSS_PARAM_MESH_CHECK_REPORT_H

/*!
\file Mesh_check_report.h
\brief The report of the input check: every defect of a mesh file with a count and an example,
the repairs applied, sizes, components, border cycles and genus, as text or JSON.
*/

#include <CGAL/Polycube_cross_param/Mesh_defect.h>

#include <cstddef>
#include <cstdio>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

namespace internal {
inline std::string json_string(const std::string& s)
{
  std::string out = "\"";
  for(const char c : s) {
    switch(c) {
    case '"': out += "\\\""; break;
    case '\\': out += "\\\\"; break;
    case '\n': out += "\\n"; break;
    case '\t': out += "\\t"; break;
    case '\r': out += "\\r"; break;
    default:
      if(static_cast<unsigned char>(c) < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof(buf), "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
        out += buf;
      } else {
        out += c;
      }
    }
  }
  return out + "\"";
}
} // namespace internal

/*!
\brief The result of checking one mesh file: what was read, every defect found (one entry per
defect code, with a count and one example element), and the repairs that were applied.

Element indices in examples are 0-based indices into the vertices and faces as read from the file,
unless a repair that renumbers them (welding, dropping vertices or faces, triangulating, keeping
the largest component) was applied; they then refer to the repaired mesh.
*/
class Mesh_check_report
{
public:
  std::string file;   ///< the file checked
  std::string format; ///< the format recognised, e.g. `"OFF"`, `"STL binary"`

  std::size_t file_vertices = 0; ///< vertices in the file (after welding bit-identical STL corners)
  std::size_t file_faces = 0;    ///< faces in the file

  std::size_t vertices = 0; ///< vertices of the checked surface (after repairs)
  std::size_t faces = 0;    ///< valid faces of the checked surface (after repairs)
  std::size_t edges = 0;    ///< distinct edges of the valid faces
  std::size_t components = 0;    ///< connected components (faces sharing a vertex are connected)
  std::size_t border_cycles_count = 0; ///< border cycles (0 for a closed surface)
  std::optional<long long> euler_characteristic; ///< V - E + F over the used vertices, when the faces are valid
  std::optional<int> genus; ///< total genus from Euler's formula per component, set only for a manifold orientable surface

  bool mesh_built = false; ///< whether the output face graph was filled (the soup is a valid oriented polygon mesh)
  bool geometry_checked = false; ///< whether degenerate faces and self-intersections were tested (all coordinates finite)

  std::vector<Mesh_defect_entry> defects; ///< the defects, ordered by precedence (see `Mesh_defect`)
  std::vector<std::string> repairs;       ///< the repairs applied, each with what it changed
  std::vector<std::string> notes;         ///< what the reader ignored, and why checks were skipped

  /// \return the entry of defect `d`, or `nullptr` when the report does not contain it.
  /// \param d the defect
  const Mesh_defect_entry* find(Mesh_defect d) const
  {
    for(const Mesh_defect_entry& e : defects)
      if(e.code == d) return &e;
    return nullptr;
  }

  /// \return whether the report contains defect `d`.
  /// \param d the defect
  bool has(Mesh_defect d) const { return find(d) != nullptr; }

  /// \return the set of defect codes in the report.
  std::set<Mesh_defect> codes() const
  {
    std::set<Mesh_defect> s;
    for(const Mesh_defect_entry& e : defects) s.insert(e.code);
    return s;
  }

  /// \return whether the report contains a fatal defect (see `is_fatal()`).
  bool has_fatal_defect() const
  {
    for(const Mesh_defect_entry& e : defects)
      if(is_fatal(e.code)) return true;
    return false;
  }

  /*!
  \brief tells whether the mesh can enter the pipeline: one closed, manifold, consistently
  oriented triangle mesh without degenerate faces or isolated vertices. Warnings (duplicate
  points, self-intersections) are allowed.
  \return `true` when the output mesh was built and no fatal defect was found
  */
  bool is_usable_closed_manifold() const { return mesh_built && !has_fatal_defect(); }

  /*!
  \brief returns the primary defect: the fatal defect of highest precedence (smallest code), or
  the first warning when there is no fatal defect.
  \return the primary defect, or nothing for a clean mesh
  */
  std::optional<Mesh_defect> primary_defect() const
  {
    std::optional<Mesh_defect> best;
    for(const Mesh_defect_entry& e : defects) {
      if(!best) { best = e.code; continue; }
      const bool fe = is_fatal(e.code), fb = is_fatal(*best);
      if((fe && !fb) || (fe == fb && static_cast<int>(e.code) < static_cast<int>(*best))) best = e.code;
    }
    return best;
  }

  /// \return the exit status of a program checking this file: 0 when usable, 2 (`Failure_kind::bad_input`) otherwise.
  int exit_status() const
  {
    return is_usable_closed_manifold() ? 0 : static_cast<int>(Failure_kind::bad_input);
  }

  /*!
  \brief returns a one-line message for entry `e`, naming the file, the count and the example.
  \param e a defect entry of this report
  \return e.g. `"pig.off: the surface is not closed: border cycles: 7 (e.g. cycle through vertex 12)"`
  */
  std::string message(const Mesh_defect_entry& e) const
  {
    std::string m = (file.empty() ? std::string("<mesh>") : file) + ": " + mesh_defect_message(e.code);
    if(e.count > 0) m += ": " + std::to_string(e.count);
    if(!e.example.empty()) m += (e.count > 0 ? " (e.g. " : " (") + e.example + ")";
    return m;
  }

  /// \return the message of the primary defect, or an empty string for a clean mesh.
  std::string primary_message() const
  {
    const std::optional<Mesh_defect> p = primary_defect();
    return p ? message(*find(*p)) : std::string();
  }

  /// \return the human-readable report, several lines.
  std::string text() const
  {
    std::ostringstream o;
    o << (file.empty() ? std::string("<mesh>") : file) << " (" << (format.empty() ? "?" : format) << ")\n";
    o << "  read: " << file_vertices << " vertices, " << file_faces << " faces\n";
    o << "  checked: " << vertices << " vertices, " << faces << " faces, " << edges << " edges, "
      << components << " component(s), " << border_cycles_count << " border cycle(s)";
    if(euler_characteristic) o << ", Euler characteristic " << *euler_characteristic;
    o << ", genus " << (genus ? std::to_string(*genus) : std::string("n/a")) << "\n";
    for(const std::string& r : repairs) o << "  repair: " << r << "\n";
    for(const std::string& n : notes) o << "  note: " << n << "\n";
    if(defects.empty()) o << "  no defect\n";
    for(const Mesh_defect_entry& e : defects) {
      o << "  " << (is_fatal(e.code) ? "error" : "warning") << " [" << static_cast<int>(e.code) << " "
        << mesh_defect_name(e.code) << "] " << mesh_defect_message(e.code);
      if(e.count > 0) o << ": " << e.count;
      if(!e.example.empty()) o << (e.count > 0 ? " (e.g. " : " (") << e.example << ")";
      o << "\n";
    }
    o << "  verdict: " << (is_usable_closed_manifold() ? "usable closed manifold triangle mesh" : "NOT usable");
    if(const std::optional<Mesh_defect> p = primary_defect(); p && is_fatal(*p))
      o << " (primary defect: " << mesh_defect_name(*p) << ")";
    o << "\n";
    return o.str();
  }

  /// \return the report as one JSON object (keys: file, format, counts, genus, usable, primary_defect, defects, repairs, notes).
  std::string json() const
  {
    using internal::json_string;
    std::ostringstream o;
    o << "{\"file\":" << json_string(file) << ",\"format\":" << json_string(format)
      << ",\"file_vertices\":" << file_vertices << ",\"file_faces\":" << file_faces << ",\"vertices\":" << vertices
      << ",\"faces\":" << faces << ",\"edges\":" << edges << ",\"components\":" << components
      << ",\"border_cycles\":" << border_cycles_count << ",\"euler_characteristic\":"
      << (euler_characteristic ? std::to_string(*euler_characteristic) : std::string("null"))
      << ",\"genus\":" << (genus ? std::to_string(*genus) : std::string("null"))
      << ",\"mesh_built\":" << (mesh_built ? "true" : "false")
      << ",\"geometry_checked\":" << (geometry_checked ? "true" : "false")
      << ",\"usable\":" << (is_usable_closed_manifold() ? "true" : "false") << ",\"exit_status\":" << exit_status()
      << ",\"primary_defect\":";
    if(const std::optional<Mesh_defect> p = primary_defect()) o << json_string(mesh_defect_name(*p));
    else o << "null";
    o << ",\"defects\":[";
    for(std::size_t i = 0; i < defects.size(); ++i) {
      const Mesh_defect_entry& e = defects[i];
      o << (i ? "," : "") << "{\"code\":" << static_cast<int>(e.code) << ",\"name\":" << json_string(mesh_defect_name(e.code))
        << ",\"fatal\":" << (is_fatal(e.code) ? "true" : "false") << ",\"message\":" << json_string(mesh_defect_message(e.code))
        << ",\"count\":" << e.count << ",\"example\":" << json_string(e.example) << "}";
    }
    o << "],\"repairs\":[";
    for(std::size_t i = 0; i < repairs.size(); ++i) o << (i ? "," : "") << json_string(repairs[i]);
    o << "],\"notes\":[";
    for(std::size_t i = 0; i < notes.size(); ++i) o << (i ? "," : "") << json_string(notes[i]);
    o << "]}";
    return o.str();
  }
};

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_MESH_CHECK_REPORT_H
