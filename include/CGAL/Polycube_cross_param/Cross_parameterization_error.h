// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_CROSS_PARAMETERIZATION_ERROR_H
#define CGAL_POLYCUBE_CROSS_PARAM_CROSS_PARAMETERIZATION_ERROR_H

#include <CGAL/Polycube_cross_param/Error.h>

#include <string>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief The reasons why the cross-parameterization stage (feature file, alignment, morph output)
rejects its input or fails.

Every code has its own message, given by `message(Cross_parameterization_error_code)`, and its
own kind, given by `kind(Cross_parameterization_error_code)`.
*/
enum class Cross_parameterization_error_code : int {
  cannot_open_file = 1,   ///< a feature file cannot be opened for reading
  bad_token_count,        ///< a feature line has neither 2 nor 6 values
  not_a_number,           ///< a value is not a finite number (indices: an integer >= 0)
  mixed_forms,            ///< a feature file mixes index lines and point lines
  index_out_of_range,     ///< a feature vertex index is not below the mesh's vertex count
  too_few_pairs,          ///< fewer than 3 feature pairs for a similarity transform
  degenerate_pairs,       ///< the feature points are (nearly) collinear or coincident
  invalid_transform,      ///< a user transform is not finite, not affine or not invertible
  empty_mesh,             ///< a mesh has no face, or encloses no volume
  incompatible_positions, ///< position sets differ in size, or a face names a missing vertex
  invalid_frame_count,    ///< fewer than 2 morph frames are requested
  write_failed,           ///< an output file cannot be written
  not_closed_triangle_mesh, ///< a mesh is not one closed, connected, manifold triangle mesh
  genus_mismatch            ///< the two meshes of a pair have different genus
};

/*!
\brief returns the message of a cross-parameterization error code.
\param code the error code
\return a short, human-readable sentence describing the code
*/
inline const char* message(Cross_parameterization_error_code code)
{
  using C = Cross_parameterization_error_code;
  switch(code) {
  case C::cannot_open_file:
    return "cannot open the file";
  case C::bad_token_count:
    return "a feature line needs 2 values (i j) or 6 values (x0 y0 z0 x1 y1 z1)";
  case C::not_a_number:
    return "not a valid number";
  case C::mixed_forms:
    return "a feature file must use one form only (index pairs or point pairs)";
  case C::index_out_of_range:
    return "vertex index out of range";
  case C::too_few_pairs:
    return "at least 3 feature pairs are needed for a similarity transform";
  case C::degenerate_pairs:
    return "the feature points are collinear or coincident";
  case C::invalid_transform:
    return "the transform is not a finite invertible affine matrix";
  case C::empty_mesh:
    return "the mesh has no face or encloses no volume";
  case C::incompatible_positions:
    return "the position sets do not match the connectivity";
  case C::invalid_frame_count:
    return "at least 2 frames are needed";
  case C::write_failed:
    return "cannot write the output file";
  case C::not_closed_triangle_mesh:
    return "the mesh is not one closed, connected, manifold triangle mesh";
  case C::genus_mismatch:
    return "the two meshes have different genus (the same genus is required)";
  }
  return "unknown cross-parameterization error";
}

/*!
\brief returns whether a code means a wrong input or a failure of the method.
\param code the error code
\return `Failure_kind::method_failed` for `write_failed`, `Failure_kind::bad_input` otherwise
*/
inline Failure_kind kind(Cross_parameterization_error_code code)
{
  return code == Cross_parameterization_error_code::write_failed ? Failure_kind::method_failed
                                                                 : Failure_kind::bad_input;
}

/*!
\brief Exception thrown by the cross-parameterization stage: feature files, alignment, morph output.

Besides its code it carries the file and the 1-based line concerned, when there is one; its
message then starts with `file:line: `.
*/
class Cross_parameterization_error : public Error
{
public:
  /*!
  \brief constructs an error.
  \param code what is wrong
  \param detail what and where, appended to the code's message (may be empty)
  \param file the file concerned (may be empty)
  \param line the 1-based line in `file`, 0 when the error is not about a line
  */
  Cross_parameterization_error(Cross_parameterization_error_code code,
                               const std::string& detail = std::string(),
                               const std::string& file = std::string(), int line = 0)
      : Error(::CGAL::Polycube_cross_param::kind(code), compose(code, detail, file, line)),
        code_(code), file_(file), line_(line)
  {
  }

  /// \return the error code.
  Cross_parameterization_error_code code() const noexcept { return code_; }
  /// \return the file concerned, empty when none.
  const std::string& file() const noexcept { return file_; }
  /// \return the 1-based line in `file()`, 0 when the error is not about a line.
  int line() const noexcept { return line_; }

private:
  static std::string compose(Cross_parameterization_error_code code, const std::string& detail,
                             const std::string& file, int line)
  {
    std::string s;
    if(!file.empty()) {
      s += file;
      if(line > 0)
        s += ":" + std::to_string(line);
      s += ": ";
    }
    s += message(code);
    if(!detail.empty())
      s += ": " + detail;
    return s;
  }

  Cross_parameterization_error_code code_;
  std::string file_;
  int line_;
};

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_CROSS_PARAMETERIZATION_ERROR_H
