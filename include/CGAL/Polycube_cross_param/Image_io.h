// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_IMAGE_IO_H
#define CGAL_POLYCUBE_CROSS_PARAM_IMAGE_IO_H

#include <CGAL/Polycube_cross_param/Texture_error.h>

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief An 8-bit image: `width` x `height` pixels of `channels` bytes, row-major, row 0 at the top
(as stored in PNG files).

Pixel `(x, y)` covers `[x, x+1] x [y, y+1]` in continuous pixel coordinates: its centre is at
`(x + 0.5, y + 0.5)`. Texture coordinates follow the OBJ convention: `(u, v) = (0, 0)` is the
bottom-left corner of the image and `(1, 1)` the top-right one, so the pixel coordinates of
`(u, v)` are `(u * width, (1 - v) * height)` (glTF's `v` is `1 - v`).

The image functions use stb (Debian's `libstb-dev`). The package's CMake target links Debian's
compiled `libstb` when it exists; a program built without it must compile stb's implementation
in exactly one of its translation units:
\code
#define CGAL_PCP_STB_IMPLEMENTATION
#include <CGAL/Polycube_cross_param/internal/Stb_implementation.h>
\endcode
*/
struct Image
{
  int width = 0;                    ///< number of columns
  int height = 0;                   ///< number of rows
  int channels = 0;                 ///< bytes per pixel, 1 to 4 (grey, grey+alpha, RGB, RGBA)
  std::vector<std::uint8_t> pixels; ///< `width * height * channels` bytes, row 0 first

  /// constructs an empty image.
  Image() = default;

  /*!
  \brief constructs an image filled with one byte value.
  \param w the width
  \param h the height
  \param c the number of channels, 1 to 4
  \param fill the value of every byte
  \throws Texture_error `invalid_image` if a size is negative or `c` is not in 1..4
  */
  Image(int w, int h, int c, std::uint8_t fill = 0) : width(w), height(h), channels(c)
  {
    if(w < 0 || h < 0 || c < 1 || c > 4)
      throw Texture_error(Texture_error_code::invalid_image,
                          std::to_string(w) + " x " + std::to_string(h) + " x " + std::to_string(c));
    pixels.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(c), fill);
  }

  /// \return whether the image has no pixel.
  bool empty() const { return width == 0 || height == 0; }

  /// \return whether the sizes, the channel count and the number of bytes agree.
  bool is_valid() const
  {
    return width >= 0 && height >= 0 && channels >= 1 && channels <= 4 &&
           pixels.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                              static_cast<std::size_t>(channels);
  }

  /*!
  \brief accesses one byte.
  \param x the column, in `[0, width)`
  \param y the row, in `[0, height)`
  \param c the channel, in `[0, channels)`
  \return the byte
  */
  std::uint8_t& operator()(int x, int y, int c)
  {
    return pixels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
                    static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)];
  }

  /*!
  \brief reads one byte.
  \param x the column, in `[0, width)`
  \param y the row, in `[0, height)`
  \param c the channel, in `[0, channels)`
  \return the byte
  */
  std::uint8_t operator()(int x, int y, int c) const
  {
    return pixels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
                    static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)];
  }
};

/*!
\brief reads an image file (PNG, and the other formats stb decodes: JPEG, BMP, TGA, ...).
\param path the file
\param channels the number of channels wanted (1 to 4, converted by stb), or 0 for the file's own
\return the image, row 0 at the top
\throws Texture_error `cannot_read_image` (with stb's reason) if the file cannot be opened or
        decoded, `invalid_image` if `channels` is not in 0..4
*/
inline Image read_image(const std::string& path, int channels = 0)
{
  if(channels < 0 || channels > 4)
    throw Texture_error(Texture_error_code::invalid_image, "requested channels " + std::to_string(channels));
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, channels);
  if(data == nullptr) {
    const char* why = stbi_failure_reason();
    throw Texture_error(Texture_error_code::cannot_read_image, path + " (" + (why ? why : "unknown reason") + ")");
  }
  Image im;
  im.width = w;
  im.height = h;
  im.channels = channels == 0 ? n : channels;
  im.pixels.assign(data, data + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) *
                                  static_cast<std::size_t>(im.channels));
  stbi_image_free(data);
  return im;
}

/*!
\brief writes an image as a PNG file.
\param path the file (overwritten)
\param image a valid, non-empty image
\throws Texture_error `invalid_image` for an invalid or empty image, `cannot_write_image` if
        writing fails
*/
inline void write_png(const std::string& path, const Image& image)
{
  if(!image.is_valid() || image.empty())
    throw Texture_error(Texture_error_code::invalid_image, "cannot write an empty or inconsistent image to " + path);
  if(stbi_write_png(path.c_str(), image.width, image.height, image.channels, image.pixels.data(),
                    image.width * image.channels) == 0)
    throw Texture_error(Texture_error_code::cannot_write_image, path);
}

/*!
\brief samples an image with bilinear filtering at continuous pixel coordinates.

Pixel centres are at half-integers (see `Image`); outside the centres of the border pixels the
image is clamped to its border (GL's `CLAMP_TO_EDGE`).
\param image a valid, non-empty image
\param x the continuous column coordinate, in `[0, width]` for points on the image
\param y the continuous row coordinate (0 at the top), in `[0, height]`
\return the channels in [0, 1] (byte / 255); channels the image lacks are 0
*/
inline std::array<double, 4> sample_bilinear(const Image& image, double x, double y)
{
  const double fx = std::clamp(x - 0.5, 0.0, static_cast<double>(image.width - 1));
  const double fy = std::clamp(y - 0.5, 0.0, static_cast<double>(image.height - 1));
  const int x0 = (std::min)(static_cast<int>(fx), image.width - 1), y0 = (std::min)(static_cast<int>(fy), image.height - 1);
  const int x1 = (std::min)(x0 + 1, image.width - 1), y1 = (std::min)(y0 + 1, image.height - 1);
  const double ax = fx - x0, ay = fy - y0;
  std::array<double, 4> out{{0, 0, 0, 0}};
  for(int c = 0; c < image.channels; ++c) {
    const double top = (1 - ax) * image(x0, y0, c) + ax * image(x1, y0, c);
    const double bottom = (1 - ax) * image(x0, y1, c) + ax * image(x1, y1, c);
    out[static_cast<std::size_t>(c)] = ((1 - ay) * top + ay * bottom) / 255.0;
  }
  return out;
}

/*!
\brief samples an image with bilinear filtering at texture coordinates (OBJ convention, `v` up).
\param image a valid, non-empty image
\param u the horizontal texture coordinate, 0 at the left border, 1 at the right one
\param v the vertical texture coordinate, 0 at the bottom border, 1 at the top one
\return the channels in [0, 1]; channels the image lacks are 0
*/
inline std::array<double, 4> sample_uv(const Image& image, double u, double v)
{
  return sample_bilinear(image, u * image.width, (1 - v) * image.height);
}

/*!
\brief converts a value in [0, 1] to a byte, rounding to nearest (values outside are clamped).
\param value the value
\return `round(255 * clamp(value, 0, 1))`
*/
inline std::uint8_t to_byte(double value)
{
  if(!(value > 0))
    return 0;
  if(value >= 1)
    return 255;
  return static_cast<std::uint8_t>(std::lround(255.0 * value));
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_IMAGE_IO_H
