// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_MORPH_GLTF_H
#define CGAL_POLYCUBE_CROSS_PARAM_MORPH_GLTF_H

/*!
\file Morph_gltf.h
\brief Writes a morph as one glTF 2.0 binary file (`.glb`) with morph targets and an animation
that a viewer plays.

Layout of the file:
- one mesh, one triangle primitive; its base `POSITION`s are frame 0 (the source positions);
- one morph target per later frame `k = 1 .. count-1`, holding the displacement
  `frame_k - frame_0`; one target per frame (rather than one target `target - source`) keeps the
  file exact for any `Shape_interpolator`, not only for `Linear_interpolation`;
- one animation, channel `weights` of the node, `LINEAR` sampler with key `k` at time
  `k * duration / (count - 1)` seconds and weights `e_k` (all zero at key 0): at a key time the
  viewer shows exactly frame `k`, between keys it blends two neighbouring frames linearly;
- positions are stored as 32-bit floats relative to the bounding-box centre of frame 0, which
  is the node's translation (a double in the JSON), so that far-away meshes keep their precision.

This header includes `tiny_gltf.h` (Debian's `libtinygltf-dev`, a shared library that already
holds the implementation: do not define `TINYGLTF_IMPLEMENTATION`); link `TinyGLTF::TinyGLTF`.
*/

#include <CGAL/Polycube_cross_param/Cross_parameterization_error.h>
#include <CGAL/Polycube_cross_param/Image_io.h>
#include <CGAL/Polycube_cross_param/Shape_interpolation.h>

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {

/// Options of `write_morph_glb()`.
struct Morph_gltf_options
{
  double duration_seconds =
      2.0; ///< the time from the first to the last frame in the animation (default 2 s)
  std::string name = "morph"; ///< the name of the mesh, node and animation
};

/*!
\brief A texture for `write_morph_glb()`: the textured vertices (each a weighted combination of
at most three vertices of the morph, e.g. a vertex of a triangle split along the squarelets of a
polycube atlas), their texture coordinates, the triangles over them and the image.

glTF has one texture coordinate per vertex, so a morph vertex where the texture has a seam (a
vertex on a squarelet edge, with one UV in each tile) appears once per UV; every textured vertex
follows the morph as the same combination of its morph vertices in every frame (exact for a
split point on a morph triangle, which stays on that triangle).
*/
struct Morph_texture
{
  /// For every textured vertex, the morph vertices it combines (indices into the interpolator's vertices).
  std::vector<std::array<std::size_t, 3>> vertex_sources;
  /// For every textured vertex, the weights of its `vertex_sources` (summing to 1).
  std::vector<std::array<double, 3>> vertex_weights;
  /// For every textured vertex, its texture coordinates, OBJ convention (`v` up; stored as `1 - v` in glTF).
  std::vector<std::array<double, 2>> uvs;
  /// The triangles, indices into the textured vertices.
  std::vector<Index_triangle> triangles;
  /// The texture image (1 to 4 channels), embedded in the file as PNG.
  Image image;
};

namespace internal {

inline int gltf_add_view(tinygltf::Model& model, const void* data, std::size_t bytes, int target)
{
  std::vector<unsigned char>& buf = model.buffers[0].data;
  const std::size_t offset = buf.size(); // always a multiple of 4: every element is 4 bytes
  buf.resize(offset + bytes);
  std::memcpy(buf.data() + offset, data, bytes);
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = offset;
  v.byteLength = bytes;
  if(target != 0)
    v.target = target;
  model.bufferViews.push_back(v);
  return static_cast<int>(model.bufferViews.size()) - 1;
}

inline int gltf_add_accessor(tinygltf::Model& model, int view, int component, std::size_t count,
                             int type, std::vector<double> min_values = {},
                             std::vector<double> max_values = {})
{
  tinygltf::Accessor a;
  a.bufferView = view;
  a.byteOffset = 0;
  a.componentType = component;
  a.count = count;
  a.type = type;
  a.minValues = std::move(min_values);
  a.maxValues = std::move(max_values);
  model.accessors.push_back(a);
  return static_cast<int>(model.accessors.size()) - 1;
}

// A VEC3 float accessor with the min/max the glTF specification requires for positions.
inline int gltf_add_vec3(tinygltf::Model& model, const std::vector<float>& xyz)
{
  std::vector<double> lo(3, 0.0), hi(3, 0.0);
  for(std::size_t i = 0; i < xyz.size(); ++i) {
    const int a = static_cast<int>(i % 3);
    if(i < 3 || xyz[i] < lo[a])
      lo[a] = xyz[i];
    if(i < 3 || xyz[i] > hi[a])
      hi[a] = xyz[i];
  }
  const int view =
      gltf_add_view(model, xyz.data(), xyz.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
  return gltf_add_accessor(model, view, TINYGLTF_COMPONENT_TYPE_FLOAT, xyz.size() / 3,
                           TINYGLTF_TYPE_VEC3, lo, hi);
}

} // namespace internal

namespace internal {

// Adds TEXCOORD_0, a material with the base-colour texture and the image (PNG in a buffer view).
inline void gltf_add_texture(tinygltf::Model& model, tinygltf::Primitive& prim, const Morph_texture& texture)
{
  std::vector<float> st(2 * texture.uvs.size());
  for(std::size_t i = 0; i < texture.uvs.size(); ++i) {
    st[2 * i] = static_cast<float>(texture.uvs[i][0]);
    st[2 * i + 1] = static_cast<float>(1.0 - texture.uvs[i][1]);
  }
  const int uv_view = gltf_add_view(model, st.data(), st.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
  prim.attributes["TEXCOORD_0"] =
      gltf_add_accessor(model, uv_view, TINYGLTF_COMPONENT_TYPE_FLOAT, texture.uvs.size(), TINYGLTF_TYPE_VEC2);
  std::vector<unsigned char> png;
  auto sink = [](void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    const unsigned char* bytes = static_cast<const unsigned char*>(data);
    out->insert(out->end(), bytes, bytes + size);
  };
  if(stbi_write_png_to_func(sink, &png, texture.image.width, texture.image.height, texture.image.channels,
                            texture.image.pixels.data(), texture.image.width * texture.image.channels) == 0)
    throw Cross_parameterization_error(Cross_parameterization_error_code::write_failed,
                                       "the texture could not be encoded as PNG", "");
  while(png.size() % 4 != 0)
    png.push_back(0); // keep every buffer view 4-byte aligned
  tinygltf::Image image;
  image.name = "texture";
  image.mimeType = "image/png";
  image.bufferView = gltf_add_view(model, png.data(), png.size(), 0);
  model.images.push_back(image);
  tinygltf::Sampler sampler;
  sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
  sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
  sampler.wrapS = TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
  sampler.wrapT = TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
  model.samplers.push_back(sampler);
  tinygltf::Texture tex;
  tex.source = 0;
  tex.sampler = 0;
  model.textures.push_back(tex);
  tinygltf::Material material;
  material.name = "polycube_texture";
  material.pbrMetallicRoughness.baseColorTexture.index = 0;
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 1.0;
  material.doubleSided = false;
  model.materials.push_back(material);
  prim.material = 0;
}

// The textured vertices' positions at any time: combinations of the morph's positions.
template <class Point_3> class Textured_vertex_interpolator : public Shape_interpolator<Point_3>
{
public:
  Textured_vertex_interpolator(const Shape_interpolator<Point_3>& base, const Morph_texture& texture)
      : base_(base), texture_(texture)
  {
  }
  std::size_t number_of_vertices() const override { return texture_.vertex_sources.size(); }
  void positions(double t, std::vector<Point_3>& out) const override
  {
    base_.positions(t, frame_);
    out.clear();
    out.reserve(texture_.vertex_sources.size());
    for(std::size_t i = 0; i < texture_.vertex_sources.size(); ++i) {
      double p[3] = {0, 0, 0};
      for(std::size_t k = 0; k < 3; ++k) {
        const double w = texture_.vertex_weights[i][k];
        if(w == 0)
          continue;
        const Point_3& q = frame_[texture_.vertex_sources[i][k]];
        p[0] += w * CGAL::to_double(q.x());
        p[1] += w * CGAL::to_double(q.y());
        p[2] += w * CGAL::to_double(q.z());
      }
      out.emplace_back(p[0], p[1], p[2]);
    }
  }
  using Shape_interpolator<Point_3>::positions;

private:
  const Shape_interpolator<Point_3>& base_;
  const Morph_texture& texture_;
  mutable std::vector<Point_3> frame_;
};

template <class Point_3>
void write_morph_glb_impl(const std::string& path, const std::vector<Index_triangle>& triangles,
                          const Shape_interpolator<Point_3>& interpolator, std::size_t count,
                          const Morph_gltf_options& options, const Morph_texture* texture)
{
  using Code = Cross_parameterization_error_code;
  const std::vector<double> times = frame_times(count);
  const std::size_t n = interpolator.number_of_vertices();
  check_triangles(triangles, n);
  if(triangles.size() * 3 > 0xFFFFFFFFu || n > 0xFFFFFFFFu)
    throw Cross_parameterization_error(Code::incompatible_positions,
                                       "too many vertices or triangles for glTF");

  std::vector<Point_3> base;
  interpolator.positions(times[0], base);
  double lo[3], hi[3];
  for(int a = 0; a < 3; ++a)
    lo[a] = hi[a] = CGAL::to_double(base[0][a]);
  for(const Point_3& p : base)
    for(int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], CGAL::to_double(p[a]));
      hi[a] = std::max(hi[a], CGAL::to_double(p[a]));
    }
  const double centre[3] = {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "CGAL Polycube_cross_param";
  model.buffers.resize(1);

  std::vector<std::uint32_t> idx;
  idx.reserve(3 * triangles.size());
  for(const Index_triangle& t : triangles)
    for(std::size_t v : t)
      idx.push_back(static_cast<std::uint32_t>(v));
  const int idx_view = gltf_add_view(model, idx.data(), idx.size() * 4,
                                               TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  const int idx_acc = gltf_add_accessor(
      model, idx_view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, idx.size(), TINYGLTF_TYPE_SCALAR);

  std::vector<float> xyz(3 * n);
  for(std::size_t i = 0; i < n; ++i)
    for(int a = 0; a < 3; ++a)
      xyz[3 * i + a] = static_cast<float>(CGAL::to_double(base[i][a]) - centre[a]);
  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.indices = idx_acc;
  prim.attributes["POSITION"] = gltf_add_vec3(model, xyz);
  if(texture != nullptr)
    gltf_add_texture(model, prim, *texture);

  std::vector<Point_3> frame;
  for(std::size_t k = 1; k < count; ++k) {
    interpolator.positions(times[k], frame);
    std::vector<float> d(3 * n);
    for(std::size_t i = 0; i < n; ++i)
      for(int a = 0; a < 3; ++a)
        d[3 * i + a] = static_cast<float>((CGAL::to_double(frame[i][a]) - centre[a]) -
                                          static_cast<double>(xyz[3 * i + a]));
    prim.targets.push_back({{"POSITION", gltf_add_vec3(model, d)}});
  }

  tinygltf::Mesh mesh;
  mesh.name = options.name;
  mesh.primitives.push_back(prim);
  mesh.weights.assign(count - 1, 0.0);
  model.meshes.push_back(mesh);

  tinygltf::Node node;
  node.name = options.name;
  node.mesh = 0;
  node.translation = {centre[0], centre[1], centre[2]};
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  // animation: key k at k * duration / (count - 1), weights e_k
  std::vector<float> key_times(count), weights(count * (count - 1), 0.f);
  for(std::size_t k = 0; k < count; ++k) {
    key_times[k] = static_cast<float>(times[k] * options.duration_seconds);
    if(k > 0)
      weights[k * (count - 1) + (k - 1)] = 1.f;
  }
  const int tv = gltf_add_view(model, key_times.data(), key_times.size() * 4, 0);
  const int ta =
      gltf_add_accessor(model, tv, TINYGLTF_COMPONENT_TYPE_FLOAT, count,
                                  TINYGLTF_TYPE_SCALAR, {key_times.front()}, {key_times.back()});
  const int wv = gltf_add_view(model, weights.data(), weights.size() * 4, 0);
  const int wa = gltf_add_accessor(model, wv, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                             weights.size(), TINYGLTF_TYPE_SCALAR);
  tinygltf::Animation anim;
  anim.name = options.name;
  tinygltf::AnimationSampler sampler;
  sampler.input = ta;
  sampler.output = wa;
  sampler.interpolation = "LINEAR";
  anim.samplers.push_back(sampler);
  tinygltf::AnimationChannel channel;
  channel.sampler = 0;
  channel.target_node = 0;
  channel.target_path = "weights";
  anim.channels.push_back(channel);
  model.animations.push_back(anim);
  model.buffers[0].data.shrink_to_fit();

  tinygltf::TinyGLTF writer;
  if(!writer.WriteGltfSceneToFile(&model, path, /*embedImages*/ true, /*embedBuffers*/ true,
                                  /*prettyPrint*/ false,
                                  /*writeBinary*/ true))
    throw Cross_parameterization_error(Code::write_failed, "tinygltf could not write the glTF file",
                                       path);
}

} // namespace internal

/*!
\brief writes `count` evenly spaced frames of a morph as one glTF 2.0 binary file with one morph
target per frame after the first and an animation of the morph weights (layout in `Morph_gltf.h`).
\tparam Point_3 the point type
\param path the `.glb` file
\param triangles the connectivity shared by all frames
\param interpolator the shape interpolation
\param count the number of frames (at least 2)
\param options the duration and the names
\throws Cross_parameterization_error with code `invalid_frame_count`, `incompatible_positions`,
        or `write_failed` when tinygltf cannot write the file
*/
template <class Point_3>
void write_morph_glb(const std::string& path, const std::vector<Index_triangle>& triangles,
                     const Shape_interpolator<Point_3>& interpolator, std::size_t count,
                     const Morph_gltf_options& options = Morph_gltf_options())
{
  internal::write_morph_glb_impl(path, triangles, interpolator, count, options, nullptr);
}

/*!
\brief writes a textured morph as one glTF 2.0 binary file: as `write_morph_glb()` without a
texture, on the textured vertices of `texture` (each following the morph as the combination of
its morph vertices), with their texture coordinates (`TEXCOORD_0`), one material whose base
colour is the texture, and the image embedded as PNG (one buffer view, `image/png`), sampled
linearly and clamped to its edge.
\tparam Point_3 the point type
\param path the `.glb` file
\param texture the textured vertices, their triangles and the image (e.g. from
       `make_morph_texture()` in `Texture_transfer.h`)
\param interpolator the shape interpolation of the morph vertices
\param count the number of frames (at least 2)
\param options the duration and the names
\throws Cross_parameterization_error with code `invalid_frame_count`, `incompatible_positions`
        (also for a texture whose sizes disagree or that names a missing vertex, or an empty
        image), or `write_failed`
*/
template <class Point_3>
void write_morph_glb(const std::string& path, const Morph_texture& texture,
                     const Shape_interpolator<Point_3>& interpolator, std::size_t count,
                     const Morph_gltf_options& options = Morph_gltf_options())
{
  using Code = Cross_parameterization_error_code;
  const std::size_t n = texture.vertex_sources.size();
  if(texture.vertex_weights.size() != n || texture.uvs.size() != n || n == 0)
    throw Cross_parameterization_error(Code::incompatible_positions,
                                       std::to_string(n) + " textured vertices, " +
                                           std::to_string(texture.vertex_weights.size()) + " weights, " +
                                           std::to_string(texture.uvs.size()) + " texture coordinates");
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t k = 0; k < 3; ++k)
      if(texture.vertex_weights[i][k] != 0 && texture.vertex_sources[i][k] >= interpolator.number_of_vertices())
        throw Cross_parameterization_error(Code::incompatible_positions,
                                           "textured vertex " + std::to_string(i) + " names morph vertex " +
                                               std::to_string(texture.vertex_sources[i][k]) + " of " +
                                               std::to_string(interpolator.number_of_vertices()));
  if(!texture.image.is_valid() || texture.image.empty())
    throw Cross_parameterization_error(Code::incompatible_positions, "the texture image is empty or inconsistent");
  const internal::Textured_vertex_interpolator<Point_3> textured(interpolator, texture);
  internal::write_morph_glb_impl(path, texture.triangles, textured, count, options, &texture);
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_MORPH_GLTF_H
