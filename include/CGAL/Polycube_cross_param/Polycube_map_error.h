// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_MAP_ERROR_H
#define CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_MAP_ERROR_H

#include <CGAL/Polycube_cross_param/Error.h>

#include <string>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief The error codes of the polycube map stage.
*/
enum class Polycube_map_error_code : int {
  not_a_triangle_mesh = 1,   ///< a face of the mesh is not a triangle (bad input)
  not_closed_manifold = 2,   ///< the mesh has a border, a non-manifold edge or inconsistent orientation (bad input)
  bad_labeling = 3,          ///< the labeling has the wrong size or a label outside 0..5 (bad input)
  invalid_labeling = 4,      ///< the labeling is not the labeling of a polycube (bad input)
  unrealizable_polycube = 5, ///< no plane coordinates realise the labeling's polycube (method failed)
  cut_failed = 6,            ///< a chart could not be cut into rectangles along mesh paths (method failed)
  embedding_failed = 7       ///< the linear solve of a patch failed (method failed)
};

/*!
\brief returns the message of a polycube map error code.
\param code the code
\return a one-line description
*/
inline std::string polycube_map_error_message(Polycube_map_error_code code)
{
  switch(code) {
  case Polycube_map_error_code::not_a_triangle_mesh:
    return "the mesh has a face that is not a triangle";
  case Polycube_map_error_code::not_closed_manifold:
    return "the mesh is not a closed, consistently oriented manifold";
  case Polycube_map_error_code::bad_labeling:
    return "the labeling does not fit the mesh";
  case Polycube_map_error_code::invalid_labeling:
    return "the labeling is not a valid polycube labeling";
  case Polycube_map_error_code::unrealizable_polycube:
    return "the polycube of the labeling cannot be realised with plane coordinates";
  case Polycube_map_error_code::cut_failed:
    return "a chart could not be cut into rectangles";
  case Polycube_map_error_code::embedding_failed:
    return "the embedding of a patch failed";
  }
  return "unknown polycube map error";
}

/*!
\brief returns whether an error code of the polycube map stage means bad input (else the method failed).
\param code the code
\return true for the codes of bad input
*/
inline bool polycube_map_error_is_bad_input(Polycube_map_error_code code)
{
  return code == Polycube_map_error_code::not_a_triangle_mesh || code == Polycube_map_error_code::not_closed_manifold ||
         code == Polycube_map_error_code::bad_labeling || code == Polycube_map_error_code::invalid_labeling;
}

/*!
\brief Exception thrown by the polycube map stage.
*/
class Polycube_map_error : public Error
{
public:
  /*!
  \brief constructs the exception.
  \param code what went wrong
  \param detail where, with counts and an example element
  */
  Polycube_map_error(Polycube_map_error_code code, const std::string& detail)
      : Error(polycube_map_error_is_bad_input(code) ? Failure_kind::bad_input : Failure_kind::method_failed,
              polycube_map_error_message(code) + ": " + detail),
        code_(code)
  {}

  /// \return the error code.
  Polycube_map_error_code code() const noexcept { return code_; }

private:
  Polycube_map_error_code code_;
};

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_MAP_ERROR_H
