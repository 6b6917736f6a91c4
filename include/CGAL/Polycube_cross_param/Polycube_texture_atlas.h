// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_TEXTURE_ATLAS_H
#define CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_TEXTURE_ATLAS_H

#include <CGAL/Polycube_cross_param/Image_io.h>
#include <CGAL/Polycube_cross_param/Polycube_surface.h>
#include <CGAL/Polycube_cross_param/Texture_error.h>
#include <CGAL/Polycube_cross_param/internal/Squarelet_frames.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/// An RGB colour, each channel in [0, 1].
using Color = std::array<double, 3>;

/*!
\brief Options of `Polycube_texture_atlas`, with their defaults.
*/
struct Texture_atlas_options
{
  /// Texels per side of a tile (the S of S x S), a power of two; 0 chooses the largest power of
  /// two (at least `gutter`) for which the packed atlas fits in `target_size` x `target_size`
  /// (or the smallest one if none fits).
  int tile_size = 0;
  /// Width in texels of the border around each tile, filled from the neighbouring squarelets;
  /// 1 is enough for bilinear filtering, more keeps the first mipmap levels seamless too. At
  /// least 1 and at most the tile size.
  int gutter = 2;
  /// The side, in texels, the automatic tile size aims at (not exceeded when possible).
  int target_size = 1024;
};

/*!
\brief A texture atlas on a polycube surface: every squarelet is a tile of S x S texels, with
gutters filled from the neighbouring squarelets so that bilinear filtering shows no seam.

<b>Layout.</b> With `g` the gutter and `P = S + 2 g` the pitch, squarelet number `k` (its index
in `Polycube_surface::mesh()`) occupies the `P x P` block in column `k % columns()` and row
`k / columns()` of the image (row 0 at the top); its interior starts at pixel
`(x0, y0) = (col P + g, row P + g)` (`tile_origin()`). Texel `(i, j)` of a tile, `i` along `s`
and `j` along `t`, is pixel `(x0 + i, y0 + S - 1 - j)`, so `t` runs upwards in the image like
`v`; `i, j` in `[0, S)` are interior texels, `[-g, 0)` and `[S, S + g)` the gutter.

<b>Texel centres.</b> Interior texel `(i, j)` holds the colour at the squarelet point
\f$ s = (i + 1/2)/S,\ t = (j + 1/2)/S \f$. The texture coordinates of a point `(s, t)` are
\f[ u = \frac{x_0 + s\,S}{W}, \qquad v = 1 - \frac{y_0 + (1 - t)\,S}{H} \f]
(`uv()`), with `W x H` the image size: the OBJ convention, `v` up (glTF uses `1 - v`). The
squarelet's square maps exactly onto its interior texels' outer boundary, so `s = 0` lies
halfway between the first interior texel and the first gutter texel.

<b>Gutters.</b> A gutter texel across a side of a squarelet is a copy of the texel of the
neighbouring squarelet across that squarelet edge that lies at the same place once the two are
unfolded into one plane (in the same plane or across a convex or concave polycube edge): the
neighbour's frame is turned and, when the normals have different signs, mirrored accordingly.
Texel centres map to texel centres, so a bilinear lookup at a point of a squarelet edge reads
the same four values, with the same weights, from both tiles. At a corner of the tile the
`g x g` gutter block is copied from the diagonal squarelet when the vertex is flat (4
squarelets); at a polycube corner (3, 5 or 6 squarelets) the block gets one value per squarelet,
chosen so that lookups along both edges at the vertex still agree from both sides: with
\f$ x_0 \dots x_{n-1} \f$ the corner texels of the squarelets around the vertex in cyclic order,
the block values \f$ K_k \f$ solve \f$ K_{k+1} - K_k = x_{k-1} - x_{k+2} \f$ (indices mod n),
with mean equal to the mean of the \f$ x_k \f$ (for 3 squarelets: their average), shifted if
needed to stay in [0, 255]; when the contrast around the vertex is too strong for that, the
values are clamped and lookups there may differ (counted by `clamped_corners()`).

The atlas keeps a pointer to the surface, which must outlive it.

\tparam GeomTraits the kernel of the `Polycube_surface`
*/
template <class GeomTraits = Exact_predicates_inexact_constructions_kernel>
class Polycube_texture_atlas
{
public:
  /// The polycube surface type.
  using Surface = Polycube_surface<GeomTraits>;
  /// A squarelet.
  using face_descriptor = typename Surface::face_descriptor;
  /// The point type.
  using Point_3 = typename Surface::Point_3;

  /*!
  \brief lays out an atlas on a polycube surface; its image is black until `bake()`.
  \param surface the polycube surface
  \param options tile size, gutter, target size
  \throws Texture_error `invalid_atlas_options` for a tile size that is not 0 or a power of two,
          a gutter < 1 or larger than the tile size, or a target size < 1
  */
  explicit Polycube_texture_atlas(const Surface& surface, const Texture_atlas_options& options = Texture_atlas_options())
    : surface_(&surface), frames_(surface), gutter_(options.gutter)
  {
    const int S = options.tile_size, g = options.gutter, T = options.target_size;
    if(g < 1 || T < 1 || S < 0 || (S > 0 && ((S & (S - 1)) != 0 || S < g)) || S > (1 << 16))
      throw Texture_error(Texture_error_code::invalid_atlas_options,
                          "tile size " + std::to_string(S) + ", gutter " + std::to_string(g) + ", target size " +
                            std::to_string(T));
    const int n = static_cast<int>(surface.number_of_squarelets());
    if(S > 0) {
      tile_ = S;
      columns_ = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
    } else {
      int smallest = 1;
      while(smallest < g)
        smallest *= 2;
      tile_ = 0;
      for(int s = 1 << 16; s >= smallest && tile_ == 0; s /= 2) {
        const int p = s + 2 * g;
        const int cols = (std::min)(n, T / p);
        if(cols >= 1 && ((n + cols - 1) / cols) * p <= T) {
          tile_ = s;
          columns_ = cols;
        }
      }
      if(tile_ == 0) {
        tile_ = smallest;
        columns_ = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
      }
    }
    columns_ = (std::max)(1, columns_);
    rows_ = (std::max)(1, (n + columns_ - 1) / columns_);
    image_ = Image(columns_ * pitch(), rows_ * pitch(), 3, 0);
  }

  /// \return the polycube surface.
  const Surface& surface() const { return *surface_; }
  /// \return the number of texels S along each side of a tile.
  int tile_size() const { return tile_; }
  /// \return the gutter width g in texels.
  int gutter() const { return gutter_; }
  /// \return the pitch S + 2g of the tile grid, in texels.
  int pitch() const { return tile_ + 2 * gutter_; }
  /// \return the number of tile columns.
  int columns() const { return columns_; }
  /// \return the number of tile rows.
  int rows() const { return rows_; }
  /// \return the image width W in texels.
  int width() const { return image_.width; }
  /// \return the image height H in texels.
  int height() const { return image_.height; }
  /// \return the atlas image (RGB).
  const Image& image() const { return image_; }
  /// \return the atlas image (RGB), e.g. to paint into it before `fill_gutters()`.
  Image& image() { return image_; }

  /*!
  \brief returns the pixel of the first interior texel of a tile's top row.
  \param f a squarelet
  \return `(x0, y0)`: texel `(0, S-1)` of the tile of `f`
  */
  std::array<int, 2> tile_origin(face_descriptor f) const
  {
    const int k = static_cast<int>(static_cast<std::size_t>(f));
    return {{(k % columns_) * pitch() + gutter_, (k / columns_) * pitch() + gutter_}};
  }

  /*!
  \brief returns the pixel of a texel of a tile.
  \param f a squarelet
  \param i the texel index along `s`, in `[-g, S + g)`
  \param j the texel index along `t`, in `[-g, S + g)`
  \return its pixel `(x, y)` in the image
  */
  std::array<int, 2> texel_pixel(face_descriptor f, int i, int j) const
  {
    const std::array<int, 2> o = tile_origin(f);
    return {{o[0] + i, o[1] + tile_ - 1 - j}};
  }

  /*!
  \brief returns the texture coordinates of a point on the polycube.
  \param q a point on the polycube (a squarelet of the surface, `s, t` in [0,1])
  \return `(u, v)` in [0,1]^2, OBJ convention (`v` up)
  \throws Texture_error `invalid_point` if `q` is not a valid point of the surface
  */
  std::array<double, 2> uv(const Polycube_point& q) const
  {
    check(q);
    const std::array<int, 2> o = tile_origin(q.squarelet);
    const double x = o[0] + q.s * tile_, y = o[1] + (1 - q.t) * tile_;
    return {{x / image_.width, 1 - y / image_.height}};
  }

  /*!
  \brief finds the point on the polycube at texture coordinates, the inverse of `uv()`.
  \param uv texture coordinates, OBJ convention
  \param tolerance how far outside a tile's interior, in texels, a point is still accepted
         (and clamped onto the tile's border)
  \return the point, or nothing in a gutter or an unused tile
  */
  std::optional<Polycube_point> point_at_uv(const std::array<double, 2>& uv, double tolerance = 1e-6) const
  {
    const double x = uv[0] * image_.width, y = (1 - uv[1]) * image_.height;
    if(!(x >= 0 && y >= 0 && x <= image_.width && y <= image_.height))
      return std::nullopt;
    const int col = (std::min)(columns_ - 1, static_cast<int>(x / pitch()));
    const int row = (std::min)(rows_ - 1, static_cast<int>(y / pitch()));
    const std::size_t k = static_cast<std::size_t>(row) * columns_ + col;
    if(k >= surface_->number_of_squarelets())
      return std::nullopt;
    const face_descriptor f(static_cast<typename Surface::Mesh::size_type>(k));
    const std::array<int, 2> o = tile_origin(f);
    const double s = (x - o[0]) / tile_, t = 1 - (y - o[1]) / tile_;
    const double tol = tolerance / tile_;
    if(s < -tol || s > 1 + tol || t < -tol || t > 1 + tol)
      return std::nullopt;
    Polycube_point q;
    q.squarelet = f;
    q.s = std::clamp(s, 0.0, 1.0);
    q.t = std::clamp(t, 0.0, 1.0);
    return q;
  }

  /*!
  \brief returns the 3D position of a point on the polycube (the polycube's grid lines), without
  the checks of `Polycube_surface::point()`: fast enough to be called for every texel.
  \param f a squarelet
  \param s the coordinate along the squarelet's first axis, in [0,1]
  \param t the coordinate along its second axis, in [0,1]
  \return the position
  */
  Point_3 position(face_descriptor f, double s, double t) const
  {
    const std::array<double, 3> p = frames_.position(f, s, t);
    return Point_3(p[0], p[1], p[2]);
  }

  /*!
  \brief bakes a colour function into every interior texel, then fills the gutters.
  \tparam ColorFunction a callable `Color(face_descriptor f, double s, double t)`
  \param colour gives the colour at a point of the polycube; it is called once per interior
         texel, at its centre (see the class description), channels clamped to [0, 1]
  */
  template <class ColorFunction>
  void bake(const ColorFunction& colour)
  {
    const int S = tile_;
    for(face_descriptor f : surface_->mesh().faces())
      for(int j = 0; j < S; ++j) {
        const double t = (j + 0.5) / S;
        for(int i = 0; i < S; ++i) {
          const Color c = colour(f, (i + 0.5) / S, t);
          const std::array<int, 2> p = texel_pixel(f, i, j);
          for(int k = 0; k < 3; ++k)
            image_(p[0], p[1], k) = to_byte(c[static_cast<std::size_t>(k)]);
        }
      }
    fill_gutters();
  }

  /*!
  \brief bakes a function of the 3D position on the polycube surface (see `bake()`).
  \tparam PositionColorFunction a callable `Color(const Point_3&)`
  \param colour gives the colour at a 3D point of the polycube surface
  */
  template <class PositionColorFunction>
  void bake_from_position(const PositionColorFunction& colour)
  {
    bake([&](face_descriptor f, double s, double t) { return colour(position(f, s, t)); });
  }

  /*!
  \brief fills every gutter texel from the interior texels of the neighbouring squarelets (see
  the class description); `bake()` calls it, call it after changing the interior texels.
  */
  void fill_gutters()
  {
    const int S = tile_, g = gutter_;
    clamped_corners_ = 0;
    // Edge strips: copies of the neighbour's texels, through the unfolding across the edge.
    for(face_descriptor f : surface_->mesh().faces())
      for(int side = 0; side < 4; ++side) {
        const internal::Side_map& sm = frames_.side(f, side);
        for(int d = 1; d <= g; ++d)
          for(int k = 0; k < S; ++k) {
            int i = k, j = k;
            switch(side) {
            case 0: i = -d; break;
            case 1: i = S - 1 + d; break;
            case 2: j = -d; break;
            default: j = S - 1 + d; break;
            }
            const internal::Vec2 p = sm.to_neighbour(center(i, j));
            copy_texel(f, i, j, sm.neighbour, p);
          }
      }
    // Corner blocks.
    const auto& m = surface_->mesh();
    for(face_descriptor f : m.faces())
      for(int cs = 0; cs <= 1; ++cs)
        for(int ct = 0; ct <= 1; ++ct) {
          const auto h = frames_.halfedge_to_corner(f, cs, ct);
          const std::size_t n = m.degree(m.target(h));
          if(n == 4) {
            for(int d1 = 1; d1 <= g; ++d1)
              for(int d2 = 1; d2 <= g; ++d2) {
                const int i = cs == 0 ? -d1 : S - 1 + d1, j = ct == 0 ? -d2 : S - 1 + d2;
                const auto found = frames_.follow(f, center(i, j), 2);
                if(found)
                  copy_texel(f, i, j, found->first, found->second);
              }
            continue;
          }
          bool clamped = false;
          const std::array<std::uint8_t, 3> K = cone_corner_value(f, h, clamped);
          if(clamped)
            ++clamped_corners_;
          for(int d1 = 1; d1 <= g; ++d1)
            for(int d2 = 1; d2 <= g; ++d2) {
              const std::array<int, 2> p = texel_pixel(f, cs == 0 ? -d1 : S - 1 + d1, ct == 0 ? -d2 : S - 1 + d2);
              for(int c = 0; c < 3; ++c)
                image_(p[0], p[1], c) = K[static_cast<std::size_t>(c)];
            }
        }
  }

  /*!
  \brief returns how many corner blocks the last `fill_gutters()` had to clamp.

  At a polycube corner the block values are exact (lookups agree from both sides) unless the
  contrast between the squarelets' corner texels is so strong that no choice of the free constant
  keeps every value in [0, 255]; such blocks are clamped and counted here.
  \return the number of clamped (squarelet, corner) blocks
  */
  std::size_t clamped_corners() const { return clamped_corners_; }

  /*!
  \brief samples the atlas with bilinear filtering at a point on the polycube.
  \param q a point on the polycube
  \return the colour at `uv(q)`
  \throws Texture_error `invalid_point` if `q` is not a valid point of the surface
  */
  Color sample(const Polycube_point& q) const
  {
    const std::array<double, 2> t = uv(q);
    const std::array<double, 4> c = sample_uv(image_, t[0], t[1]);
    return {{c[0], c[1], c[2]}};
  }

  /*!
  \brief returns one texel of a tile.
  \param f a squarelet
  \param i the texel index along `s`, in `[-g, S + g)`
  \param j the texel index along `t`, in `[-g, S + g)`
  \return its colour (bytes / 255)
  */
  Color texel(face_descriptor f, int i, int j) const
  {
    const std::array<int, 2> p = texel_pixel(f, i, j);
    return {{image_(p[0], p[1], 0) / 255.0, image_(p[0], p[1], 1) / 255.0, image_(p[0], p[1], 2) / 255.0}};
  }

  /*!
  \brief writes the atlas image as a PNG file.
  \param path the file (overwritten)
  \throws Texture_error `cannot_write_image`
  */
  void write_png(const std::string& path) const { Polycube_cross_param::write_png(path, image_); }

private:
  internal::Vec2 center(int i, int j) const { return {{(i + 0.5) / tile_, (j + 0.5) / tile_}}; }

  void check(const Polycube_point& q) const
  {
    if(!(static_cast<std::size_t>(q.squarelet) < surface_->number_of_squarelets()) || !(q.s >= 0 && q.s <= 1) ||
       !(q.t >= 0 && q.t <= 1))
      throw Texture_error(Texture_error_code::invalid_point,
                          "squarelet " + std::to_string(static_cast<std::size_t>(q.squarelet)) + ", s = " +
                            std::to_string(q.s) + ", t = " + std::to_string(q.t));
  }

  int texel_index(double x) const
  {
    return std::clamp(static_cast<int>(std::lround(x * tile_ - 0.5)), 0, tile_ - 1);
  }

  void copy_texel(face_descriptor f, int i, int j, face_descriptor from, const internal::Vec2& p)
  {
    const std::array<int, 2> dst = texel_pixel(f, i, j), src = texel_pixel(from, texel_index(p[0]), texel_index(p[1]));
    for(int c = 0; c < 3; ++c)
      image_(dst[0], dst[1], c) = image_(src[0], src[1], c);
  }

  // The corner-block value of squarelet f at the cone vertex target(h) (see the class doc).
  std::array<std::uint8_t, 3> cone_corner_value(face_descriptor f, typename Surface::halfedge_descriptor h, bool& clamped) const
  {
    const auto& m = surface_->mesh();
    std::vector<face_descriptor> ring;
    for(face_descriptor r : faces_around_target(h, m))
      ring.push_back(r);
    const int n = static_cast<int>(ring.size());
    const int k = static_cast<int>(std::find(ring.begin(), ring.end(), f) - ring.begin());
    std::array<std::uint8_t, 3> out{{0, 0, 0}};
    for(int c = 0; c < 3; ++c) {
      std::vector<long> x(static_cast<std::size_t>(n)), P(static_cast<std::size_t>(n), 0);
      for(int r = 0; r < n; ++r) {
        const std::array<int, 2> cr = frames_.corner(ring[static_cast<std::size_t>(r)], m.target(h));
        const std::array<int, 2> p =
          texel_pixel(ring[static_cast<std::size_t>(r)], cr[0] == 0 ? 0 : tile_ - 1, cr[1] == 0 ? 0 : tile_ - 1);
        x[static_cast<std::size_t>(r)] = image_(p[0], p[1], c);
      }
      auto X = [&](int r) { return x[static_cast<std::size_t>(((r % n) + n) % n)]; };
      long sum_x = 0, sum_p = 0;
      for(int r = 0; r + 1 < n; ++r)
        P[static_cast<std::size_t>(r + 1)] = P[static_cast<std::size_t>(r)] + X(r - 1) - X(r + 2);
      for(int r = 0; r < n; ++r) {
        sum_x += x[static_cast<std::size_t>(r)];
        sum_p += P[static_cast<std::size_t>(r)];
      }
      long C = std::lround(static_cast<double>(sum_x - sum_p) / n);
      // Keep every K in [0, 255] when the spread of the P allows it.
      const long p_min = *std::min_element(P.begin(), P.end()), p_max = *std::max_element(P.begin(), P.end());
      if(p_max - p_min <= 255)
        C = std::clamp(C, -p_min, 255 - p_max);
      else
        clamped = true;
      out[static_cast<std::size_t>(c)] =
        static_cast<std::uint8_t>(std::clamp(C + P[static_cast<std::size_t>(k)], 0L, 255L));
    }
    return out;
  }

  const Surface* surface_;
  internal::Squarelet_frames<GeomTraits> frames_;
  int tile_ = 1;
  int gutter_ = 1;
  int columns_ = 1;
  int rows_ = 1;
  std::size_t clamped_corners_ = 0;
  Image image_;
};

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_POLYCUBE_TEXTURE_ATLAS_H
