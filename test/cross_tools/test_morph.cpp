// Morph output: linear interpolation behind the interpolation interface, OFF frames, one glTF
// binary with morph targets and an animation loaded back with tinygltf; two-sided Hausdorff.
// This is the one translation unit of the test binary that includes tiny_gltf.h.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "cross_test_util.h"
#include "test_support.h"

#include <CGAL/Polycube_cross_param/Hausdorff_distance.h>
#include <CGAL/Polycube_cross_param/Morph_output.h>
#include <CGAL/Polycube_cross_param/Shape_interpolation.h>
#ifdef PCP_HAVE_TINYGLTF
#include <CGAL/Polycube_cross_param/Morph_gltf.h>
#endif

#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/generators.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>

namespace PCP = CGAL::Polycube_cross_param;
using Cp_code = PCP::Cross_parameterization_error_code;
using namespace pcp_cross_test;

namespace {

// A compatible pair: a mesh and the same connectivity deformed (a twist and a bulge), far from the
// origin.
struct Morph_pair
{
  std::vector<Point> source, target;
  std::vector<PCP::Index_triangle> triangles;
  double diagonal = 0;
};

Morph_pair make_pair_from(const Mesh& m, double offset)
{
  Morph_pair p;
  p.triangles = PCP::index_triangles(m);
  p.diagonal = bbox_diagonal(m);
  for(const Point& q : PCP::vertex_points(m)) {
    const double a = 0.8 * q.z() / p.diagonal;
    p.source.emplace_back(q.x() + offset, q.y() + offset, q.z() - offset);
    p.target.emplace_back(std::cos(a) * q.x() - std::sin(a) * q.y() + offset + 0.3 * p.diagonal,
                          std::sin(a) * q.x() + std::cos(a) * q.y() + offset, 1.3 * q.z() - offset);
  }
  return p;
}

std::string morph_temp_dir(const std::string& name)
{
  const std::filesystem::path d =
      std::filesystem::path(PCP_BINARY_DIR) / "test_output" / "cross_tools" / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

} // namespace

TEST(LinearInterpolation, InterpolatesAndKeepsTheEndsExact)
{
  const std::vector<Point> a{Point(0, 0, 0), Point(1, 2, 3)}, b{Point(2, 0, 0), Point(1, -2, 5)};
  const PCP::Linear_interpolation<Point> lin(a, b);
  const PCP::Shape_interpolator<Point>& I = lin; // used through the interface
  EXPECT_EQ(I.number_of_vertices(), 2u);
  EXPECT_EQ(I.positions(0.0), a);
  EXPECT_EQ(I.positions(1.0), b);
  EXPECT_EQ(I.positions(-3.0), a);
  const std::vector<Point> h = I.positions(0.25);
  EXPECT_DOUBLE_EQ(h[0].x(), 0.5);
  EXPECT_DOUBLE_EQ(h[1].y(), 1.0);
  EXPECT_DOUBLE_EQ(h[1].z(), 3.5);
  try {
    PCP::Linear_interpolation<Point>(a, {Point(0, 0, 0)});
    ADD_FAILURE() << "no error";
  } catch(const PCP::Cross_parameterization_error& e) {
    EXPECT_EQ(e.code(), Cp_code::incompatible_positions);
  }
  const std::vector<double> t = PCP::frame_times(5);
  EXPECT_EQ(t, (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
  EXPECT_THROW(PCP::frame_times(1), PCP::Cross_parameterization_error);
}

// The triangles with each one's smallest vertex first (same orientation): a mesh read back may
// start its faces at another corner.
namespace {
std::vector<PCP::Index_triangle> canonical_corners(std::vector<PCP::Index_triangle> triangles)
{
  for(auto& t : triangles)
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  return triangles;
}
} // namespace

TEST(MorphFrames, WritesNumberedOffFramesThatReadBack)
{
  EXPECT_EQ(PCP::frame_file_name(7, 11), "frame_007.off");
  EXPECT_EQ(PCP::frame_file_name(12, 2000), "frame_0012.off");
  Mesh m;
  CGAL::make_icosahedron(m, Point(0, 0, 0), 1.0);
  const Morph_pair p = make_pair_from(m, 1e3);
  const PCP::Linear_interpolation<Point> lin(p.source, p.target);
  const std::string dir = morph_temp_dir("frames");
  const auto paths = PCP::write_morph_frames_off(dir, p.triangles, lin, 11);
  ASSERT_EQ(paths.size(), 11u);
  EXPECT_EQ(std::filesystem::path(paths[10]).filename().string(), "frame_010.off");
  const std::vector<double> times = PCP::frame_times(11);
  for(std::size_t k = 0; k < paths.size(); ++k) {
    const Mesh f = read_mesh(paths[k]);
    ASSERT_EQ(num_vertices(f), p.source.size());
    EXPECT_EQ(canonical_corners(PCP::index_triangles(f)), canonical_corners(p.triangles));
    const std::vector<Point> expected = lin.positions(times[k]);
    std::size_t i = 0;
    for(auto v : vertices(f))
      EXPECT_EQ(f.point(v), expected[i++]); // 17 digits: exact
  }
  // errors: frame count, bad triangle, unwritable folder
  EXPECT_THROW(PCP::write_morph_frames_off(dir, p.triangles, lin, 1),
               PCP::Cross_parameterization_error);
  std::vector<PCP::Index_triangle> bad = p.triangles;
  bad[3][1] = p.source.size();
  try {
    PCP::write_morph_frames_off(dir, bad, lin, 3);
    ADD_FAILURE() << "no error";
  } catch(const PCP::Cross_parameterization_error& e) {
    EXPECT_EQ(e.code(), Cp_code::incompatible_positions);
  }
  try {
    PCP::write_triangle_off(dir, p.source, p.triangles); // a folder, not a file
    ADD_FAILURE() << "no error";
  } catch(const PCP::Cross_parameterization_error& e) {
    EXPECT_EQ(e.code(), Cp_code::write_failed);
    EXPECT_EQ(e.kind(), PCP::Failure_kind::method_failed);
  }
}

#ifdef PCP_HAVE_TINYGLTF
namespace {

// Reads accessor `index` of a loaded glTF model as floats (tightly packed or strided).
std::vector<float> read_floats(const tinygltf::Model& model, int index, int components)
{
  const tinygltf::Accessor& a = model.accessors.at(index);
  EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const tinygltf::BufferView& v = model.bufferViews.at(a.bufferView);
  const std::vector<unsigned char>& data = model.buffers.at(v.buffer).data;
  const std::size_t stride = v.byteStride ? v.byteStride : components * sizeof(float);
  std::vector<float> out(a.count * components);
  for(std::size_t i = 0; i < a.count; ++i)
    std::memcpy(&out[i * components], data.data() + v.byteOffset + a.byteOffset + i * stride,
                components * sizeof(float));
  return out;
}

} // namespace

// The acceptance test of the glTF output: it loads back with tinygltf, the base mesh has the
// vertex count, and the morph targets with the animation's weights at each key time reproduce
// the frames written as OFF within 1e-5 of the bounding-box diagonal.
TEST(MorphGltf, LoadsBackAndReproducesTheFrames)
{
  const std::string path = pcp_test::generated_mesh("animal_a.off");
  Mesh m;
  if(std::filesystem::exists(path))
    m = read_mesh(path);
  else
    CGAL::make_icosahedron(m, Point(0, 0, 0), 1.0);
  for(double offset : {0.0, 1e4}) {
    SCOPED_TRACE("offset " + std::to_string(offset));
    const Morph_pair p = make_pair_from(m, offset);
    const PCP::Linear_interpolation<Point> lin(p.source, p.target);
    const std::string dir = morph_temp_dir("gltf");
    const std::size_t count = 11;
    const auto t0 = std::chrono::steady_clock::now();
    const auto frames = PCP::write_morph_frames_off(dir, p.triangles, lin, count);
    const auto t1 = std::chrono::steady_clock::now();
    const std::string glb = dir + "/morph.glb";
    PCP::Morph_gltf_options o;
    o.duration_seconds = 3;
    PCP::write_morph_glb(glb, p.triangles, lin, count, o);
    const auto t2 = std::chrono::steady_clock::now();
    std::cout << "[morph] " << p.source.size() << " vertices, " << count << " frames: OFF "
              << std::chrono::duration<double>(t1 - t0).count() << " s, glb "
              << std::chrono::duration<double>(t2 - t1).count() << " s, "
              << std::filesystem::file_size(glb) << " bytes\n";

    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, glb)) << err;
    EXPECT_TRUE(err.empty()) << err;
    EXPECT_EQ(model.asset.version, "2.0");
    ASSERT_EQ(model.meshes.size(), 1u);
    ASSERT_EQ(model.meshes[0].primitives.size(), 1u);
    const tinygltf::Primitive& prim = model.meshes[0].primitives[0];
    EXPECT_EQ(prim.mode, TINYGLTF_MODE_TRIANGLES);
    const std::vector<float> base = read_floats(model, prim.attributes.at("POSITION"), 3);
    ASSERT_EQ(base.size(), 3 * p.source.size()); // the base mesh has the vertex count
    EXPECT_EQ(model.accessors[prim.indices].count, 3 * p.triangles.size());
    ASSERT_EQ(prim.targets.size(), count - 1);
    std::vector<std::vector<float>> targets;
    for(const auto& t : prim.targets)
      targets.push_back(read_floats(model, t.at("POSITION"), 3));
    ASSERT_EQ(model.nodes.size(), 1u);
    const std::vector<double> tr = model.nodes[0].translation;
    ASSERT_EQ(tr.size(), 3u);
    ASSERT_EQ(model.animations.size(), 1u);
    const tinygltf::Animation& anim = model.animations[0];
    ASSERT_EQ(anim.channels.size(), 1u);
    EXPECT_EQ(anim.channels[0].target_path, "weights");
    EXPECT_EQ(anim.channels[0].target_node, 0);
    const tinygltf::AnimationSampler& s = anim.samplers.at(anim.channels[0].sampler);
    EXPECT_EQ(s.interpolation, "LINEAR");
    const std::vector<float> times = read_floats(model, s.input, 1);
    const std::vector<float> weights = read_floats(model, s.output, 1);
    ASSERT_EQ(times.size(), count);
    ASSERT_EQ(weights.size(), count * (count - 1));
    EXPECT_FLOAT_EQ(times.back(), 3.0f);
    double worst = 0;
    for(std::size_t k = 0; k < count; ++k) {
      // the viewer's position at key time k: base + sum_j w_kj target_j, moved by the node
      const Mesh f = read_mesh(frames[k]);
      std::size_t i = 0;
      for(auto v : vertices(f)) {
        for(int a = 0; a < 3; ++a) {
          double x = base[3 * i + a];
          for(std::size_t j = 0; j + 1 < count; ++j)
            x += weights[k * (count - 1) + j] * targets[j][3 * i + a];
          worst = std::max(worst, std::abs(x + tr[a] - f.point(v)[a]) / p.diagonal);
        }
        ++i;
      }
    }
    std::cout << "[morph] glTF vs OFF frames: worst " << worst << " of the bbox diagonal\n";
    EXPECT_LT(worst, 1e-5);
  }
}
#endif

TEST(HausdorffDistance, IsTwoSidedAndSeesALostPart)
{
  Mesh a;
  CGAL::make_hexahedron(Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0),
                        Point(0, 1, 1), Point(0, 0, 1), Point(1, 0, 1), Point(1, 1, 1), a);
  CGAL::Polygon_mesh_processing::triangulate_faces(a);
  // b: the same cube with a long spike: b's samples near a are fine, but a misses the spike
  Mesh b = a;
  CGAL::Polygon_mesh_processing::isotropic_remeshing(faces(b), 0.2, b);
  Mesh::Vertex_index top;
  double best = 1e9;
  for(auto v : vertices(b)) {
    const Point& q = b.point(v);
    const double d = std::abs(q.x() - 0.5) + std::abs(q.y() - 0.5) + std::abs(q.z() - 1);
    if(d < best)
      best = d, top = v;
  }
  b.point(top) = Point(b.point(top).x(), b.point(top).y(), 3.0);
  const PCP::Hausdorff_distance h = PCP::two_sided_Hausdorff_distance(a, b);
  // one side barely sees the spike (only the cube's top near its foot is off b), the other sees
  // its tip 2 above the cube
  EXPECT_LT(h.mesh_to_reference, 0.1);
  EXPECT_NEAR(h.reference_to_mesh, 2.0, 1e-6);
  EXPECT_DOUBLE_EQ(h.distance, h.reference_to_mesh);
  EXPECT_NEAR(h.percent, 100 * 2.0 / h.diagonal, 1e-9);
  const PCP::Hausdorff_distance self = PCP::two_sided_Hausdorff_distance(a, a);
  EXPECT_EQ(self.distance, 0.0);
  EXPECT_THROW(PCP::two_sided_Hausdorff_distance(Mesh(), a), PCP::Cross_parameterization_error);
}

TEST(HausdorffDistance, IsReproducibleAndGivesTheCallersGeneratorBack)
{
  // a remeshed cube against a copy with a dent: the largest distance of the cube's samples is
  // reached inside faces, at points CGAL draws from its default generator
  Mesh a;
  CGAL::make_hexahedron(Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0),
                        Point(0, 1, 1), Point(0, 0, 1), Point(1, 0, 1), Point(1, 1, 1), a);
  CGAL::Polygon_mesh_processing::triangulate_faces(a);
  Mesh b = a;
  CGAL::Polygon_mesh_processing::isotropic_remeshing(faces(b), 0.15, b);
  for(auto v : vertices(b)) {
    const Point& q = b.point(v);
    b.point(v) = Point(q.x(), q.y(), q.z() * (1 - 0.1 * std::sin(3 * q.x()) * std::sin(2 * q.y())));
  }
  CGAL::Random before = CGAL::get_default_random();
  const PCP::Hausdorff_distance h1 = PCP::two_sided_Hausdorff_distance(b, a);
  EXPECT_EQ(CGAL::get_default_random().get_int(0, 1 << 30), before.get_int(0, 1 << 30));
  CGAL::get_default_random() = CGAL::Random(987u); // another caller state: the same result
  const PCP::Hausdorff_distance h2 = PCP::two_sided_Hausdorff_distance(b, a);
  EXPECT_GT(h1.distance, 0.0);
  EXPECT_EQ(h1.mesh_to_reference, h2.mesh_to_reference);
  EXPECT_EQ(h1.reference_to_mesh, h2.reference_to_mesh);
}

TEST(HausdorffDistance, OfARemeshedCopyIsSmall)
{
  PCP_REQUIRE_MESH_DIR();
  const Mesh camel = read_mesh(pcp_test::shared_mesh("camel_closed_cgal.off"));
  Mesh copy = camel;
  CGAL::Polygon_mesh_processing::isotropic_remeshing(faces(copy), 0.02 * bbox_diagonal(camel),
                                                     copy);
  const auto t0 = std::chrono::steady_clock::now();
  const PCP::Hausdorff_distance h = PCP::two_sided_Hausdorff_distance(copy, camel);
  std::cout << "[hausdorff] camel remeshed (" << num_faces(copy)
            << " faces) vs camel: " << h.percent << " % (" << h.mesh_to_reference << " / "
            << h.reference_to_mesh << "), "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
            << " s\n";
  // the remesh loses detail of the thin tail and ears: seen from the original's side only
  EXPECT_GT(h.reference_to_mesh, h.mesh_to_reference);
  EXPECT_DOUBLE_EQ(h.percent, 100 * h.reference_to_mesh / h.diagonal);
  EXPECT_LT(h.percent, 3.0);
}
