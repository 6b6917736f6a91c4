// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_MORPH_OUTPUT_H
#define CGAL_POLYCUBE_CROSS_PARAM_MORPH_OUTPUT_H

/*!
\file Morph_output.h
\brief Writes the frames of a morph as OFF files `frame_000.off`, `frame_001.off`, ... (one
connectivity, the positions of each frame, 17 significant digits so that a reader gets the
doubles back). The glTF file is written by `Morph_gltf.h`.
*/

#include <CGAL/Polycube_cross_param/Cross_parameterization_error.h>
#include <CGAL/Polycube_cross_param/Shape_interpolation.h>

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief returns the file name of frame `k` of `count`: `frame_KKK.off`, with at least 3 digits
(more when `count` exceeds 1000).
\param k the frame index
\param count the number of frames
\return the name, e.g. `frame_007.off`
*/
inline std::string frame_file_name(std::size_t k, std::size_t count)
{
  std::size_t digits = 3;
  for(std::size_t m = 1000; count > m; m *= 10)
    ++digits;
  std::string n = std::to_string(k);
  if(n.size() < digits)
    n.insert(0, digits - n.size(), '0');
  return "frame_" + n + ".off";
}

/*!
\brief writes a triangle mesh as an OFF file with 17 significant digits.
\tparam Point_3 the point type
\param path the file
\param points the vertex positions
\param triangles the triangles (indices into `points`)
\throws Cross_parameterization_error with code `incompatible_positions` for a bad index,
        `write_failed` when the file cannot be written
*/
template <class Point_3>
void write_triangle_off(const std::string& path, const std::vector<Point_3>& points,
                        const std::vector<Index_triangle>& triangles)
{
  check_triangles(triangles, points.size());
  std::ofstream out(path, std::ios::binary);
  if(!out)
    throw Cross_parameterization_error(Cross_parameterization_error_code::write_failed, "", path);
  out.precision(17);
  out << "OFF\n" << points.size() << ' ' << triangles.size() << " 0\n";
  for(const Point_3& p : points)
    out << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y()) << ' ' << CGAL::to_double(p.z())
        << '\n';
  for(const Index_triangle& t : triangles)
    out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  out.flush();
  if(!out)
    throw Cross_parameterization_error(Cross_parameterization_error_code::write_failed, "", path);
}

/*!
\brief writes `count` evenly spaced frames (`frame_times()`) of a morph as OFF files in a folder.
\tparam Point_3 the point type
\param folder the output folder (created when missing)
\param triangles the connectivity shared by all frames
\param interpolator the shape interpolation
\param count the number of frames (at least 2: the source and the target)
\return the paths written, in frame order
\throws Cross_parameterization_error with code `invalid_frame_count`, `incompatible_positions`
        or `write_failed`
*/
template <class Point_3>
std::vector<std::string>
write_morph_frames_off(const std::string& folder, const std::vector<Index_triangle>& triangles,
                       const Shape_interpolator<Point_3>& interpolator, std::size_t count)
{
  const std::vector<double> times = frame_times(count);
  check_triangles(triangles, interpolator.number_of_vertices());
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  std::vector<std::string> paths;
  std::vector<Point_3> p;
  for(std::size_t k = 0; k < count; ++k) {
    interpolator.positions(times[k], p);
    paths.push_back((std::filesystem::path(folder) / frame_file_name(k, count)).string());
    write_triangle_off(paths.back(), p, triangles);
  }
  return paths;
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_MORPH_OUTPUT_H
