// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_TEXTURE_ERROR_H
#define CGAL_POLYCUBE_CROSS_PARAM_TEXTURE_ERROR_H

#include <CGAL/Polycube_cross_param/Error.h>

#include <string>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief The reasons why a texture operation (atlas, image or textured-mesh I/O, splitting along
squarelets) fails.

Every code has its own message, given by `message(Texture_error_code)`.
*/
enum class Texture_error_code : int {
  invalid_atlas_options = 1, ///< a tile size that is not a power of two, a gutter < 1 or > the tile size, a target size < 1
  invalid_image,             ///< an image has a size or channel count that does not fit its pixels or the operation
  cannot_read_image,         ///< an image file cannot be opened or decoded
  cannot_write_image,        ///< an image file cannot be written
  cannot_read_mesh,          ///< an OBJ or MTL file cannot be opened, or a line of it is malformed
  cannot_write_mesh,         ///< an OBJ or MTL file cannot be written
  invalid_point,             ///< a point on the polycube names no squarelet of the atlas, or is outside [0,1]^2
  invalid_triangle,          ///< a triangle of a soup names an unknown vertex or squarelet, or has non-finite coordinates
  not_unfoldable,            ///< points or a triangle cannot be unfolded into one squarelet's frame (e.g. around a cone vertex)
  polycube_mismatch,         ///< an atlas is not on the voxel form of a polycube map (or the map has none), or a chart lies on no squarelet
  invalid_location           ///< a surface location names no face of the mesh, or a texture needs UVs the mesh does not have
};

/*!
\brief returns the message of a texture error code.
\param code the error code
\return a short, human-readable sentence describing the code
*/
inline const char* message(Texture_error_code code)
{
  switch(code) {
  case Texture_error_code::invalid_atlas_options: return "invalid texture atlas options";
  case Texture_error_code::invalid_image: return "invalid image";
  case Texture_error_code::cannot_read_image: return "cannot read the image";
  case Texture_error_code::cannot_write_image: return "cannot write the image";
  case Texture_error_code::cannot_read_mesh: return "cannot read the textured mesh";
  case Texture_error_code::cannot_write_mesh: return "cannot write the textured mesh";
  case Texture_error_code::invalid_point: return "invalid point on the polycube";
  case Texture_error_code::invalid_triangle: return "invalid triangle";
  case Texture_error_code::not_unfoldable: return "cannot unfold into one squarelet's frame";
  case Texture_error_code::polycube_mismatch: return "the atlas and the polycube map are not on the same polycube";
  case Texture_error_code::invalid_location: return "invalid surface location or texture coordinates";
  }
  return "unknown texture error";
}

/*!
\brief Exception thrown by the texture components (atlas, image and OBJ I/O, splitting).

Its kind is `Failure_kind::method_failed` for `not_unfoldable` (valid input the method cannot
handle) and `Failure_kind::bad_input` for every other code.
*/
class Texture_error : public Error
{
public:
  /*!
  \brief constructs a texture error.
  \param code the error code
  \param detail what and where (a file name, a squarelet, a line), appended to the code's message
  */
  Texture_error(Texture_error_code code, const std::string& detail)
    : Error(code == Texture_error_code::not_unfoldable ? Failure_kind::method_failed : Failure_kind::bad_input,
            std::string(message(code)) + (detail.empty() ? "" : ": " + detail)),
      code_(code)
  {
  }

  /// \return the error code.
  Texture_error_code code() const noexcept { return code_; }

private:
  Texture_error_code code_;
};

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_TEXTURE_ERROR_H
