// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_TEXTURED_OBJ_IO_H
#define CGAL_POLYCUBE_CROSS_PARAM_TEXTURED_OBJ_IO_H

#include <CGAL/Polycube_cross_param/Texture_error.h>

#include <array>
#include <charconv>
#include <cstddef>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/*!
\brief A triangle mesh with per-corner texture coordinates and one texture image, as stored in
an OBJ file with its MTL file.

Corner `c` of triangle `f` is at `positions[triangles[f][c]]` with texture coordinates
`uvs[uv_triangles[f][c]]` (OBJ convention: `v` up, see `Image`), so a vertex may have several
texture coordinates (one per tile it touches).
*/
struct Textured_mesh
{
  std::vector<std::array<double, 3>> positions;            ///< vertex positions
  std::vector<std::array<double, 2>> uvs;                  ///< texture coordinates
  std::vector<std::array<std::size_t, 3>> triangles;       ///< triangles, indices into `positions`
  std::vector<std::array<std::size_t, 3>> uv_triangles;    ///< per-corner indices into `uvs`, one per triangle
  std::string material = "polycube_texture";               ///< material name (`newmtl` / `usemtl`)
  std::string texture;                                     ///< image file of `map_Kd`, relative to the MTL file
  /// The MTL file `read_textured_obj()` read ("" when none; not used by `write_textured_obj()`):
  /// `texture` is relative to its folder.
  std::string material_file;
};

/*!
\brief writes a textured mesh as an OBJ file and an MTL file next to it (the OBJ's stem with the
extension `.mtl`), which names the texture image (not written here: see `write_png()`).

The OBJ has `mtllib`, `v`, `vt`, `usemtl` and `f v/vt v/vt v/vt` lines; the MTL one material
with white `Ka`/`Kd`, no specular and `map_Kd texture`. MeshLab and Blender open such files.
\param obj_path the OBJ file (overwritten), e.g. `out/target.obj` (the MTL is `out/target.mtl`)
\param mesh the mesh; `uv_triangles` must have one entry per triangle
\throws Texture_error `invalid_triangle` for an index out of range or missing corner UVs,
        `cannot_write_mesh` when a file cannot be written
*/
inline void write_textured_obj(const std::string& obj_path, const Textured_mesh& mesh)
{
  if(mesh.uv_triangles.size() != mesh.triangles.size())
    throw Texture_error(Texture_error_code::invalid_triangle, "one corner-UV triple per triangle is required");
  for(std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for(int c = 0; c < 3; ++c)
      if(mesh.triangles[f][static_cast<std::size_t>(c)] >= mesh.positions.size() ||
         mesh.uv_triangles[f][static_cast<std::size_t>(c)] >= mesh.uvs.size())
        throw Texture_error(Texture_error_code::invalid_triangle, "triangle " + std::to_string(f) + " of " + obj_path);
  const std::filesystem::path obj(obj_path);
  std::filesystem::path mtl = obj;
  mtl.replace_extension(".mtl");
  {
    std::ofstream out(mtl);
    if(!out)
      throw Texture_error(Texture_error_code::cannot_write_mesh, mtl.string());
    out << "# written by Polycube_cross_param\nnewmtl " << mesh.material << "\nKa 1 1 1\nKd 1 1 1\nKs 0 0 0\nd 1\nillum 1\n";
    if(!mesh.texture.empty())
      out << "map_Kd " << mesh.texture << '\n';
    if(!out)
      throw Texture_error(Texture_error_code::cannot_write_mesh, mtl.string());
  }
  std::ofstream out(obj, std::ios::binary);
  if(!out)
    throw Texture_error(Texture_error_code::cannot_write_mesh, obj.string());
  // Numbers are formatted with std::to_chars (shortest form that reads back exactly), in a buffer.
  std::string buf;
  buf.reserve(1 << 20);
  auto num = [&buf](auto x) {
    char tmp[32];
    const std::to_chars_result r = std::to_chars(tmp, tmp + sizeof(tmp), x);
    buf.append(tmp, r.ptr);
  };
  auto flush = [&](bool force) {
    if(force || buf.size() > (1u << 20) - 256) {
      out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  };
  buf += "# written by Polycube_cross_param: " + std::to_string(mesh.positions.size()) + " vertices, " +
         std::to_string(mesh.triangles.size()) + " triangles\nmtllib " + mtl.filename().string() + '\n';
  for(const std::array<double, 3>& p : mesh.positions) {
    buf += "v ";
    num(p[0]);
    buf += ' ';
    num(p[1]);
    buf += ' ';
    num(p[2]);
    buf += '\n';
    flush(false);
  }
  for(const std::array<double, 2>& t : mesh.uvs) {
    buf += "vt ";
    num(t[0]);
    buf += ' ';
    num(t[1]);
    buf += '\n';
    flush(false);
  }
  buf += "usemtl " + mesh.material + '\n';
  for(std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    buf += 'f';
    for(std::size_t c = 0; c < 3; ++c) {
      buf += ' ';
      num(mesh.triangles[f][c] + 1);
      buf += '/';
      num(mesh.uv_triangles[f][c] + 1);
    }
    buf += '\n';
    flush(false);
  }
  flush(true);
  if(!out)
    throw Texture_error(Texture_error_code::cannot_write_mesh, obj.string());
}

namespace internal {

// Resolves an OBJ index (1-based, or negative: relative to the end) against a count.
inline std::size_t obj_index(const std::string& token, std::size_t count, const std::string& where)
{
  char* end = nullptr;
  const long i = std::strtol(token.c_str(), &end, 10);
  if(token.empty() || *end != '\0' || i == 0)
    throw Texture_error(Texture_error_code::cannot_read_mesh, "bad index '" + token + "' at " + where);
  const long r = i > 0 ? i - 1 : static_cast<long>(count) + i;
  if(r < 0 || static_cast<std::size_t>(r) >= count)
    throw Texture_error(Texture_error_code::cannot_read_mesh, "index " + token + " out of range at " + where);
  return static_cast<std::size_t>(r);
}

inline void read_mtl(const std::filesystem::path& path, const std::string& wanted, Textured_mesh& mesh)
{
  std::ifstream in(path);
  if(!in)
    throw Texture_error(Texture_error_code::cannot_read_mesh, "cannot open " + path.string());
  std::string line, current, first_texture, first_name;
  bool found = false;
  while(std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if(key == "newmtl")
      ls >> current;
    else if(key == "map_Kd") {
      // The file name is the last token (options such as -s come first).
      std::string tok, last;
      while(ls >> tok)
        last = tok;
      if(first_texture.empty()) {
        first_texture = last;
        first_name = current;
      }
      if(!wanted.empty() && current == wanted && !found) {
        mesh.texture = last;
        found = true;
      }
    }
  }
  if(!found) {
    mesh.texture = first_texture;
    if(wanted.empty() && !first_name.empty())
      mesh.material = first_name;
  }
}

} // namespace internal

/*!
\brief reads an OBJ file with per-corner texture coordinates, and the texture named by its MTL
file.

Reads `v`, `vt`, `f` (polygons are fan-triangulated; indices `v`, `v/vt`, `v/vt/vn`, `v//vn`,
negative ones relative to the end), `usemtl` and `mtllib`; other lines are ignored. The MTL file
is `mtl_path` if given, else the OBJ's `mtllib` (relative to the OBJ's folder); `texture` is the
`map_Kd` of the material used (or of the first material), relative to the MTL file's folder.
\param obj_path the OBJ file
\param mtl_path an MTL file to use instead of the OBJ's `mtllib` (e.g. when the OBJ has none)
\return the mesh; a corner without texture coordinates gets index `std::size_t(-1)`
\throws Texture_error `cannot_read_mesh` if a file cannot be opened or a line is malformed
*/
inline Textured_mesh read_textured_obj(const std::string& obj_path, const std::string& mtl_path = "")
{
  std::ifstream in(obj_path);
  if(!in)
    throw Texture_error(Texture_error_code::cannot_read_mesh, "cannot open " + obj_path);
  Textured_mesh mesh;
  mesh.material.clear();
  std::string line, mtllib;
  std::size_t line_number = 0;
  const std::size_t none = (std::numeric_limits<std::size_t>::max)();
  while(std::getline(in, line)) {
    ++line_number;
    const std::string where = obj_path + ":" + std::to_string(line_number);
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if(key == "v") {
      std::array<double, 3> p;
      if(!(ls >> p[0] >> p[1] >> p[2]))
        throw Texture_error(Texture_error_code::cannot_read_mesh, "bad vertex at " + where);
      mesh.positions.push_back(p);
    } else if(key == "vt") {
      std::array<double, 2> t{{0, 0}};
      if(!(ls >> t[0]))
        throw Texture_error(Texture_error_code::cannot_read_mesh, "bad texture coordinate at " + where);
      ls >> t[1];
      mesh.uvs.push_back(t);
    } else if(key == "f") {
      std::vector<std::size_t> v, t;
      std::string tok;
      while(ls >> tok) {
        const std::size_t slash = tok.find('/');
        v.push_back(internal::obj_index(tok.substr(0, slash), mesh.positions.size(), where));
        std::size_t ti = none;
        if(slash != std::string::npos) {
          const std::size_t slash2 = tok.find('/', slash + 1);
          const std::string vt = tok.substr(slash + 1, slash2 == std::string::npos ? std::string::npos : slash2 - slash - 1);
          if(!vt.empty())
            ti = internal::obj_index(vt, mesh.uvs.size(), where);
        }
        t.push_back(ti);
      }
      if(v.size() < 3)
        throw Texture_error(Texture_error_code::cannot_read_mesh, "face with fewer than 3 vertices at " + where);
      for(std::size_t k = 1; k + 1 < v.size(); ++k) {
        mesh.triangles.push_back({{v[0], v[k], v[k + 1]}});
        mesh.uv_triangles.push_back({{t[0], t[k], t[k + 1]}});
      }
    } else if(key == "mtllib") {
      std::getline(ls >> std::ws, mtllib);
      while(!mtllib.empty() && (mtllib.back() == '\r' || mtllib.back() == ' '))
        mtllib.pop_back();
    } else if(key == "usemtl" && mesh.material.empty()) {
      ls >> mesh.material;
    }
  }
  std::filesystem::path mtl;
  if(!mtl_path.empty())
    mtl = mtl_path;
  else if(!mtllib.empty())
    mtl = std::filesystem::path(obj_path).parent_path() / mtllib;
  if(!mtl.empty()) {
    internal::read_mtl(mtl, mesh.material, mesh);
    mesh.material_file = mtl.string();
  }
  if(mesh.material.empty())
    mesh.material = "default";
  return mesh;
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_TEXTURED_OBJ_IO_H
