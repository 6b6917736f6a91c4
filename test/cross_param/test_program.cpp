// Tests of the polycube_morph program: exit status 2 with what and where on bad input, and on a
// pair it can certify (a generated mesh with itself) exit 0, every report.json field, and a
// morph.glb that loads back with tinygltf and reproduces the written frames.
// No CGAL header here: this translation unit only runs the program and reads its files.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "test_support.h"

#ifdef PCP_HAVE_JSON
#include <nlohmann/json.hpp>
#endif
#ifdef PCP_HAVE_TINYGLTF
#include <tiny_gltf.h>
#endif

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Program_run
{
  int status = -1;
  std::string err;
};

std::string temp_dir(const std::string& name)
{
  const fs::path d = fs::temp_directory_path() / ("pcp_cross_param_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

std::string quote(const std::string& s) { return "'" + s + "'"; }

// Runs a program with the arguments, stderr captured into a file.
Program_run run_program(const std::string& program, const std::string& args, const std::string& dir)
{
  Program_run r;
  const std::string err = dir + "/stderr.txt";
  const std::string cmd = quote(program) + " " + args + " > " + quote(dir + "/stdout.txt") + " 2> " + quote(err);
  const int s = std::system(cmd.c_str());
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  return r;
}

// Runs polycube_morph with the arguments.
Program_run run(const std::string& args, const std::string& dir)
{
#ifdef PCP_POLYCUBE_MORPH
  return run_program(PCP_POLYCUBE_MORPH, args, dir);
#else
  (void)args;
  (void)dir;
  ADD_FAILURE() << "built without the polycube_morph target";
  return Program_run();
#endif
}

struct Off
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
};

Off read_off(const std::string& file)
{
  Off m;
  std::ifstream in(file);
  std::string magic;
  std::size_t nv = 0, nf = 0, ne = 0;
  in >> magic >> nv >> nf >> ne;
  EXPECT_EQ(magic, "OFF") << file;
  m.points.resize(nv);
  for(auto& p : m.points)
    in >> p[0] >> p[1] >> p[2];
  m.triangles.resize(nf);
  for(auto& t : m.triangles) {
    std::size_t k = 0;
    in >> k >> t[0] >> t[1] >> t[2];
    EXPECT_EQ(k, 3u);
  }
  EXPECT_TRUE(bool(in)) << file;
  return m;
}

double diagonal(const Off& m)
{
  std::array<double, 3> lo{{1e300, 1e300, 1e300}}, hi{{-1e300, -1e300, -1e300}};
  for(const auto& p : m.points)
    for(int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                   (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

} // namespace

TEST(PolycubeMorphProgram, MissingFileIsBadInput)
{
  const std::string dir = temp_dir("missing");
  const Program_run r = run(quote(dir + "/no_such_mesh.off") + " " + quote(pcp_test::generated_mesh("blob.off")) + " --out " +
                        quote(dir + "/out"),
                    dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("no_such_mesh.off"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/out/report.json")) << "a failed run still writes its report";
}

TEST(PolycubeMorphProgram, BadFeatureLineNamesFileAndLine)
{
  const std::string dir = temp_dir("features");
  const std::string blob = quote(pcp_test::generated_mesh("blob.off"));
  {
    std::ofstream f(dir + "/pairs.txt");
    f << "# two pairs, then a bad line\n0 0\n1 1\n\n2 3 4   # three values\n";
  }
  Program_run r = run(blob + " " + blob + " --features " + quote(dir + "/pairs.txt") + " --out " + quote(dir + "/out"), dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("pairs.txt:5"), std::string::npos) << r.err;
  {
    std::ofstream f(dir + "/range.txt");
    f << "0 0\r\n1 1\r\n2 99999999\r\n";
  }
  r = run(blob + " " + blob + " --features " + quote(dir + "/range.txt") + " --out " + quote(dir + "/out"), dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("range.txt:3"), std::string::npos) << r.err;
  {
    std::ofstream f(dir + "/nan.txt");
    f << "0 0\nx 1\n";
  }
  r = run(blob + " " + blob + " --features " + quote(dir + "/nan.txt") + " --out " + quote(dir + "/out"), dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("nan.txt:2"), std::string::npos) << r.err;
}

// --transform FILE: 12 or 16 numbers, comments and CRLF allowed; errors are exit 2 with the file
// (and the line of a bad token); a good file is the alignment used (method "user").
TEST(PolycubeMorphProgram, TransformFileIsTheAlignmentOrBadInput)
{
  const std::string dir = temp_dir("transform");
  const std::string blob = quote(pcp_test::generated_mesh("blob.off"));
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream f(dir + "/" + name, std::ios::binary);
    f << text;
    return quote(dir + "/" + name);
  };
  auto morph = [&](const std::string& transform) {
    return run(blob + " " + blob + " --transform " + transform + " --frames 2 --samples 2 --out " + quote(dir + "/out"),
               dir);
  };
  Program_run r = morph(write("token.txt", "1 0 0 0\n0 1 0 0 # fine\n0 0 x 0\n"));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("token.txt:3"), std::string::npos) << r.err;
  r = morph(write("count.txt", "1 0 0 0\n0 1 0 0\n0 0 1\n"));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("12 or 16"), std::string::npos) << r.err;
  r = morph(write("singular.txt", "1 0 0 0\n0 1 0 0\n0 0 0 0\n"));
  EXPECT_EQ(r.status, 2) << r.err;
  r = morph(write("last_row.txt", "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 1 1\n"));
  EXPECT_EQ(r.status, 2) << r.err;
  r = morph(quote(dir + "/missing.txt"));
  EXPECT_EQ(r.status, 2) << r.err;
  // blob onto itself through a user identity (12 values, CRLF, comments): certified, method user
  r = morph(write("identity.txt", "# identity\r\n1 0 0 0\r\n0 1 0 0 0 0 1 0 # two rows\r\n"));
  EXPECT_EQ(r.status, 0) << r.err;
#ifdef PCP_HAVE_JSON
  nlohmann::json j;
  {
    std::ifstream in(dir + "/out/report.json");
    ASSERT_NO_THROW(in >> j);
  }
  EXPECT_EQ(j["alignment"]["method"].get<std::string>(), "user");
  const std::vector<double> m = j["alignment"]["matrix"].get<std::vector<double>>();
  ASSERT_EQ(m.size(), 16u);
  for(std::size_t k = 0; k < 16; ++k)
    EXPECT_EQ(m[k], k % 5 == 0 ? 1.0 : 0.0) << k;
#endif
}

// transfer_texture never writes over an input: a target named target.obj in the output folder
// is refused with exit 2 before anything is computed, and the file is left as it was.
TEST(TransferTextureProgram, NeverOverwritesAnInput)
{
#ifdef PCP_TRANSFER_TEXTURE
  const std::string dir = temp_dir("transfer_overwrite");
  fs::copy_file(pcp_test::generated_mesh("blob.off"), dir + "/target.off");
  {
    // the blob as an OBJ named like the program's output
    std::ifstream in(dir + "/target.off");
    std::ofstream out(dir + "/target.obj");
    std::string header;
    std::size_t nv = 0, nf = 0, ne = 0;
    in >> header >> nv >> nf >> ne;
    for(std::size_t i = 0; i < nv; ++i) {
      double x, y, z;
      in >> x >> y >> z;
      out << "v " << x << ' ' << y << ' ' << z << '\n';
    }
    for(std::size_t i = 0; i < nf; ++i) {
      std::size_t k, a, b, c;
      in >> k >> a >> b >> c;
      out << "f " << a + 1 << ' ' << b + 1 << ' ' << c + 1 << '\n';
    }
  }
  auto contents = [](const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const std::string before = contents(dir + "/target.obj");
  ASSERT_GT(before.size(), 100u);
  const Program_run r = run_program(PCP_TRANSFER_TEXTURE,
                                    quote(dir + "/target.off") + " " + quote(dir + "/target.obj") + " --out " + quote(dir),
                                    dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("would overwrite the input"), std::string::npos) << r.err;
  EXPECT_EQ(contents(dir + "/target.obj"), before);
  EXPECT_FALSE(fs::exists(dir + "/polycube_texture.png"));
#else
  ADD_FAILURE() << "built without the transfer_texture target";
#endif
}

TEST(PolycubeMorphProgram, OtherBadInputs)
{
  const std::string dir = temp_dir("other");
  const std::string blob = quote(pcp_test::generated_mesh("blob.off"));
  const std::string torus = quote(pcp_test::generated_mesh("torus.off"));
  Program_run r = run(blob + " " + torus + " --out " + quote(dir + "/out"), dir);
  EXPECT_EQ(r.status, 2) << "genus mismatch: " << r.err;
  EXPECT_NE(r.err.find("genus"), std::string::npos) << r.err;
  r = run(blob + " " + blob + " --frames 1 --out " + quote(dir + "/out"), dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("frames"), std::string::npos) << r.err;
  // an output that would overwrite an input: the input is left untouched
  const std::string copy = dir + "/report.json";
  fs::copy_file(pcp_test::generated_mesh("blob.off"), copy);
  const auto size = fs::file_size(copy);
  r = run(quote(copy) + " " + blob + " --out " + quote(dir), dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("overwrite"), std::string::npos) << r.err;
  EXPECT_EQ(fs::file_size(copy), size);
}

// A generated mesh with itself: the pipeline certifies it (exit 0), the report has every field of
// issue 6 item 9, and morph.glb reproduces the frames.
TEST(PolycubeMorphProgram, IdentityPairEndToEnd)
{
  const std::string dir = temp_dir("identity");
  const std::string mesh = quote(pcp_test::generated_mesh("animal_a.off"));
  const std::string out = dir + "/out";
  const std::size_t frames = 5;
  const Program_run r = run(mesh + " " + mesh + " --frames " + std::to_string(frames) + " --samples 3 --out " + quote(out), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  for(const char* f : {"source_on_target.off", "remesh_source.off", "remesh_target.off", "morph.glb", "report.json",
                       "frame_000.off", "frame_004.off"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  EXPECT_FALSE(fs::exists(out + "/frame_005.off"));
  const Off remesh = read_off(out + "/remesh_source.off");
  const Off remesh_t = read_off(out + "/remesh_target.off");
  ASSERT_EQ(remesh.points.size(), remesh_t.points.size());
  EXPECT_EQ(remesh.triangles, remesh_t.triangles);
  const double diag = diagonal(remesh);
  double worst_pair = 0;
  for(std::size_t i = 0; i < remesh.points.size(); ++i)
    for(int a = 0; a < 3; ++a)
      worst_pair = std::max(worst_pair, std::abs(remesh.points[i][a] - remesh_t.points[i][a]));
  EXPECT_LE(worst_pair, 1e-6 * diag) << "identity: the two remeshes coincide";

#ifdef PCP_HAVE_JSON
  nlohmann::json j;
  {
    std::ifstream in(out + "/report.json");
    ASSERT_NO_THROW(in >> j);
  }
  const std::vector<std::string> quality{"bijective",    "flipped",       "e_angle",      "e_area",
                                         "l2_stretch",   "l2_efficiency", "linf_stretch", "symmetric_dirichlet"};
  auto has = [&](const nlohmann::json& o, const std::string& group, const std::vector<std::string>& keys) {
    ASSERT_TRUE(o.contains(group) && o[group].is_object()) << group;
    for(const std::string& k : keys) {
      EXPECT_TRUE(o[group].contains(k)) << group << "." << k;
      if(o[group].contains(k)) {
        EXPECT_FALSE(o[group][k].is_null()) << group << "." << k;
      }
    }
  };
  has(j, "source", {"file", "vertices", "faces", "genus"});
  has(j, "target", {"file", "vertices", "faces", "genus"});
  has(j, "alignment", {"method", "matrix"});
  has(j, "polycube", {"voxels", "squarelets", "faces", "corners", "genus"});
  has(j, "source_map", quality);
  has(j, "target_map", quality);
  std::vector<std::string> cross = quality;
  cross.insert(cross.end(), {"hausdorff_source_pct", "hausdorff_target_pct"});
  has(j, "cross_map", cross);
  EXPECT_TRUE(j["cross_map"].contains("feature_max_error")); // null without a feature file
  has(j, "remesh", {"vertices", "faces"});
  has(j, "seconds", {"total", "read", "alignment", "source_labeling", "source_map", "target_labeling", "target_map",
                     "composition", "remeshing", "remesh_metrics", "frames", "gltf"});
  ASSERT_EQ(j["alignment"]["matrix"].size(), 16u);
  EXPECT_EQ(j["source"]["genus"], 0);
  EXPECT_EQ(j["polycube"]["genus"], 0);
  EXPECT_TRUE(j["cross_map"]["bijective"].get<bool>());
  // cross_map.flipped == 0 is checked by IdentityPairRemeshHasNoFlippedTriangle
  EXPECT_LE(j["cross_map"]["flipped"].get<std::size_t>(), remesh.triangles.size());
  EXPECT_EQ(j["remesh"]["vertices"].get<std::size_t>(), remesh.points.size());
  EXPECT_EQ(j["remesh"]["faces"].get<std::size_t>(), remesh.triangles.size());
  EXPECT_NEAR(j["cross_map"]["e_angle"].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(j["cross_map"]["e_area"].get<double>(), 1.0, 1e-6);
  EXPECT_LT(j["cross_map"]["hausdorff_source_pct"].get<double>(), 5.0);
  EXPECT_EQ(j["status"]["exit_status"], 0);
#else
  ADD_FAILURE() << "built without nlohmann_json: report.json not checked";
#endif

#ifdef PCP_HAVE_TINYGLTF
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, out + "/morph.glb")) << err;
  ASSERT_EQ(model.meshes.size(), 1u);
  ASSERT_EQ(model.meshes[0].primitives.size(), 1u);
  const tinygltf::Primitive& prim = model.meshes[0].primitives[0];
  auto floats = [&](int index, int components) {
    const tinygltf::Accessor& a = model.accessors.at(std::size_t(index));
    const tinygltf::BufferView& v = model.bufferViews.at(std::size_t(a.bufferView));
    const std::vector<unsigned char>& data = model.buffers.at(std::size_t(v.buffer)).data;
    const std::size_t stride = v.byteStride ? v.byteStride : std::size_t(components) * sizeof(float);
    std::vector<float> o(a.count * std::size_t(components));
    for(std::size_t i = 0; i < a.count; ++i)
      std::memcpy(&o[i * std::size_t(components)], data.data() + v.byteOffset + a.byteOffset + i * stride,
                  std::size_t(components) * sizeof(float));
    return o;
  };
  const std::vector<float> base = floats(prim.attributes.at("POSITION"), 3);
  ASSERT_EQ(base.size(), 3 * remesh.points.size()) << "the base mesh has the remesh's vertex count";
  EXPECT_EQ(model.accessors.at(std::size_t(prim.indices)).count, 3 * remesh.triangles.size());
  ASSERT_EQ(prim.targets.size(), frames - 1);
  std::vector<std::vector<float>> targets;
  for(const auto& t : prim.targets)
    targets.push_back(floats(t.at("POSITION"), 3));
  ASSERT_EQ(model.animations.size(), 1u);
  const tinygltf::AnimationSampler& s = model.animations[0].samplers.at(0);
  const std::vector<float> weights = floats(s.output, 1);
  ASSERT_EQ(weights.size(), frames * (frames - 1));
  const std::vector<double> tr = model.nodes.at(0).translation;
  ASSERT_EQ(tr.size(), 3u);
  double worst = 0;
  for(std::size_t k = 0; k < frames; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%03zu.off", k);
    const Off f = read_off(out + name);
    ASSERT_EQ(f.points.size(), remesh.points.size());
    for(std::size_t i = 0; i < f.points.size(); ++i)
      for(int a = 0; a < 3; ++a) {
        double x = base[3 * i + std::size_t(a)];
        for(std::size_t t = 0; t + 1 < frames; ++t)
          x += weights[k * (frames - 1) + t] * targets[t][3 * i + std::size_t(a)];
        worst = std::max(worst, std::abs(x + tr[std::size_t(a)] - f.points[i][a]) / diag);
      }
  }
  std::cout << "[cross_param] morph.glb vs frames: worst " << worst << " of the diagonal\n";
  EXPECT_LT(worst, 1e-5);
#else
  ADD_FAILURE() << "built without tinygltf: morph.glb not checked";
#endif
}

// Issue 6 acceptance: cross_map.flipped is 0 (target-side triangles of the semi-regular pair whose
// normal opposes the surface's) for the identity pair, at the default sampling and one coarser.
// History: 18 flipped at --samples 3 and 34 at 4 in the fourth session, 0 since the remesh repair.
// --samples 8 still leaves 2 in the fold between head and ear (CompatibleRemeshing's
// DISABLED_NoFlippedTriangleOnAnimalAtSamples8 holds that bar).
TEST(PolycubeMorphProgram, IdentityPairRemeshHasNoFlippedTriangle)
{
  const std::string dir = temp_dir("identity_flips");
  const std::string mesh = quote(pcp_test::generated_mesh("animal_a.off"));
  for(const std::string& samples : {std::string(), std::string(" --samples 3")})
  {
    SCOPED_TRACE(samples.empty() ? "default samples" : samples);
    const std::string out = dir + (samples.empty() ? "/out_default" : "/out_3");
    const Program_run r = run(mesh + " " + mesh + " --frames 2" + samples + " --out " + quote(out), dir);
    ASSERT_EQ(r.status, 0) << r.err;
#ifdef PCP_HAVE_JSON
    nlohmann::json j;
    std::ifstream in(out + "/report.json");
    ASSERT_NO_THROW(in >> j);
    EXPECT_EQ(j["cross_map"]["flipped"], 0);
    EXPECT_EQ(j["cross_map"]["vertex_map"]["flipped"], 0);
    EXPECT_GT(j["remesh"]["faces"].get<std::size_t>(), 1000u);
#else
    ADD_FAILURE() << "built without nlohmann_json: report.json not checked";
#endif
  }
}

#if defined(PCP_HAVE_JSON) && defined(PCP_HAVE_TINYGLTF)
namespace {

// What a textured morph.glb holds: per-vertex UVs, a base-colour texture and its decoded image.
struct Textured_glb
{
  std::size_t vertices = 0;
  std::vector<float> uvs;
  int image_width = 0, image_height = 0;
  std::size_t distinct_colours = 0;
  double two_main_colours = 0; // share of the pixels of the two most frequent colours
  std::size_t morph_targets = 0;
};

Textured_glb read_textured_glb(const std::string& file)
{
  Textured_glb g;
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  EXPECT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, file)) << err;
  if(model.meshes.size() != 1 || model.meshes[0].primitives.size() != 1) {
    ADD_FAILURE() << file << ": one mesh with one primitive expected";
    return g;
  }
  const tinygltf::Primitive& prim = model.meshes[0].primitives[0];
  g.vertices = model.accessors.at(std::size_t(prim.attributes.at("POSITION"))).count;
  g.morph_targets = prim.targets.size();
  const auto uv = prim.attributes.find("TEXCOORD_0");
  if(uv == prim.attributes.end()) {
    ADD_FAILURE() << file << ": no TEXCOORD_0";
    return g;
  }
  const tinygltf::Accessor& a = model.accessors.at(std::size_t(uv->second));
  EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  EXPECT_EQ(a.type, TINYGLTF_TYPE_VEC2);
  const tinygltf::BufferView& v = model.bufferViews.at(std::size_t(a.bufferView));
  const std::vector<unsigned char>& data = model.buffers.at(std::size_t(v.buffer)).data;
  const std::size_t stride = v.byteStride ? v.byteStride : 2 * sizeof(float);
  g.uvs.resize(2 * a.count);
  for(std::size_t i = 0; i < a.count; ++i)
    std::memcpy(&g.uvs[2 * i], data.data() + v.byteOffset + a.byteOffset + i * stride, 2 * sizeof(float));
  // The material's base colour texture, its image decoded by tinygltf.
  const tinygltf::Material& m = model.materials.at(std::size_t(prim.material));
  const int tex = m.pbrMetallicRoughness.baseColorTexture.index;
  const tinygltf::Image& img = model.images.at(std::size_t(model.textures.at(std::size_t(tex)).source));
  EXPECT_EQ(img.mimeType, "image/png");
  g.image_width = img.width;
  g.image_height = img.height;
  const std::size_t c = std::size_t(std::max(img.component, 1));
  std::vector<std::uint32_t> colours;
  for(std::size_t i = 0; i + c <= img.image.size(); i += c) {
    std::uint32_t x = 0;
    for(std::size_t k = 0; k < std::min<std::size_t>(c, 3); ++k)
      x = x * 256 + img.image[i + k];
    colours.push_back(x);
  }
  std::sort(colours.begin(), colours.end());
  std::vector<std::size_t> counts;
  for(std::size_t i = 0; i < colours.size();) {
    std::size_t j = i;
    while(j < colours.size() && colours[j] == colours[i])
      ++j;
    counts.push_back(j - i);
    i = j;
  }
  g.distinct_colours = counts.size();
  std::sort(counts.rbegin(), counts.rend());
  if(!colours.empty())
    g.two_main_colours = double(counts[0] + (counts.size() > 1 ? counts[1] : 0)) / double(colours.size());
  return g;
}

void expect_textured_outputs(const std::string& out, const nlohmann::json& j, const Textured_glb& g, std::size_t frames)
{
  for(const char* f : {"target.obj", "target.mtl", "source.obj", "source.mtl", "polycube_texture.png", "morph.glb"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  std::ifstream mtl(out + "/target.mtl");
  std::stringstream ss;
  ss << mtl.rdbuf();
  EXPECT_NE(ss.str().find("map_Kd polycube_texture.png"), std::string::npos) << ss.str();
  ASSERT_TRUE(j.contains("texture")) << j.dump(2);
  const nlohmann::json& tx = j["texture"];
  EXPECT_EQ(g.image_width, tx["atlas"]["width"].get<int>());
  EXPECT_EQ(g.image_height, tx["atlas"]["height"].get<int>());
  EXPECT_EQ(g.morph_targets, frames - 1);
  // One textured vertex per remesh vertex and tile it touches: at least the remesh's vertices.
  EXPECT_GE(g.vertices, j["remesh"]["vertices"].get<std::size_t>());
  ASSERT_EQ(g.uvs.size(), 2 * g.vertices);
  for(float u : g.uvs) {
    EXPECT_GE(u, 0.0f);
    EXPECT_LE(u, 1.0f);
  }
  EXPECT_EQ(tx["morph_layout"]["triangles"].get<std::size_t>(), j["remesh"]["faces"].get<std::size_t>());
  EXPECT_TRUE(j["morph"]["textured"].get<bool>());
}

nlohmann::json read_json(const std::string& file)
{
  nlohmann::json j;
  std::ifstream in(file);
  EXPECT_NO_THROW(in >> j) << file;
  return j;
}

} // namespace

// --texture without a textured source: a procedural checkerboard (two colours in the atlas) on
// the target, the source and a textured morph.glb.
TEST(PolycubeMorphProgram, TextureOptionWithoutSourceTextureIsProcedural)
{
  const std::string dir = temp_dir("texture_procedural");
  const std::string mesh = quote(pcp_test::generated_mesh("animal_a.off"));
  const std::string out = dir + "/out";
  const Program_run r = run(mesh + " " + mesh + " --frames 3 --samples 2 --out " + quote(out) + " --texture", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = read_json(out + "/report.json");
  EXPECT_EQ(j["texture"]["source"], "procedural 3D checkerboard");
  EXPECT_TRUE(j["texture"]["image"].is_null());
  const Textured_glb g = read_textured_glb(out + "/morph.glb");
  expect_textured_outputs(out, j, g, 3);
  std::cout << "[cross_param] procedural textured glb: " << g.vertices << " vertices, atlas " << g.image_width << " x "
            << g.image_height << ", " << g.distinct_colours << " distinct colours, the two main ones "
            << g.two_main_colours << " of the pixels\n";
  EXPECT_GE(g.distinct_colours, 2u);
  // The checkerboard's two colours, but for the fill of unused atlas cells and filtered corners.
  EXPECT_GE(g.two_main_colours, 0.9);
  EXPECT_LE(g.distinct_colours, 64u);
}

// A source OBJ with per-corner UVs and an MTL naming an image keeps its own texture: the image is
// baked (many colours), not the checkerboard.
TEST(PolycubeMorphProgram, TexturedObjSourceKeepsItsImage)
{
  PCP_REQUIRE_MESH_DIR();
  const std::string dir = temp_dir("texture_image");
  const Off m = read_off(pcp_test::generated_mesh("animal_a.off"));
  std::array<double, 3> lo{{1e300, 1e300, 1e300}}, hi{{-1e300, -1e300, -1e300}};
  for(const auto& p : m.points)
    for(int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  {
    // UVs: the x-y projection over the bounding box, one per vertex.
    std::ofstream obj(dir + "/animal_textured.obj");
    obj << "mtllib animal_textured.mtl\n";
    for(const auto& p : m.points)
      obj << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    for(const auto& p : m.points)
      obj << "vt " << (p[0] - lo[0]) / (hi[0] - lo[0]) << ' ' << (p[1] - lo[1]) / (hi[1] - lo[1]) << '\n';
    obj << "usemtl skin\n";
    for(const auto& t : m.triangles)
      obj << "f " << t[0] + 1 << '/' << t[0] + 1 << ' ' << t[1] + 1 << '/' << t[1] + 1 << ' ' << t[2] + 1 << '/'
          << t[2] + 1 << '\n';
    std::ofstream mtl(dir + "/animal_textured.mtl");
    mtl << "newmtl skin\nKd 1 1 1\nmap_Kd " << pcp_test::shared_mesh("spot_texture.png") << '\n';
  }
  const std::string out = dir + "/out";
  const Program_run r = run(quote(dir + "/animal_textured.obj") + " " + quote(pcp_test::generated_mesh("animal_a.off")) +
                                " --frames 2 --samples 2 --out " + quote(out) + " --texture",
                            dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = read_json(out + "/report.json");
  EXPECT_EQ(j["texture"]["source"], "image");
  EXPECT_NE(j["texture"]["image"].get<std::string>().find("spot_texture.png"), std::string::npos);
  const Textured_glb g = read_textured_glb(out + "/morph.glb");
  expect_textured_outputs(out, j, g, 2);
  std::cout << "[cross_param] image textured glb: " << g.vertices << " vertices, " << g.distinct_colours
            << " distinct colours, the two main ones " << g.two_main_colours << " of the pixels\n";
  EXPECT_GE(g.distinct_colours, 100u) << "the image, not a checkerboard";
  // An image for a source without UVs is bad input.
  const Program_run bad = run(quote(pcp_test::generated_mesh("animal_a.off")) + " " +
                                  quote(pcp_test::generated_mesh("animal_a.off")) + " --out " + quote(dir + "/bad") +
                                  " --texture=" + quote(pcp_test::shared_mesh("spot_texture.png")),
                              dir);
  EXPECT_EQ(bad.status, 2) << bad.err;
  EXPECT_NE(bad.err.find("vt"), std::string::npos) << bad.err;
}
#endif

#ifdef PCP_HAVE_JSON
// --polycube: both meshes of the generated animal pair labelled with the structure of the
// shipped animal_a.polycube (26 planes), the cross map on the two given labelings.
TEST(PolycubeMorphProgram, UserPolycubeLabelsBothMeshes)
{
  const std::string dir = temp_dir("user_polycube");
  const std::string out = dir + "/out";
  const Program_run r = run(quote(pcp_test::generated_mesh("animal_a.off")) + " " +
                                quote(pcp_test::generated_mesh("animal_b.off")) + " --polycube " +
                                quote(pcp_test::test_data("../../data/polycubes/animal_a.polycube")) +
                                " --frames 2 --samples 2 --out " + quote(out),
                            dir);
  ASSERT_EQ(r.status, 0) << r.err; // certified since the cross map takes given labelings (measured 16:30 UTC)
  nlohmann::json j;
  {
    std::ifstream in(out + "/report.json");
    ASSERT_NO_THROW(in >> j);
  }
  EXPECT_TRUE(j["seconds"].contains("source_polycube_labeling")) << j["seconds"].dump();
  EXPECT_TRUE(j["seconds"].contains("target_polycube_labeling")) << j["seconds"].dump();
  EXPECT_EQ(j["status"]["exit_status"], 0);
  EXPECT_TRUE(j["status"]["failed_stage"].is_null());
  // Both labelings have the file's structure: the polycube has its 26 planes as faces and its 44 corners.
  EXPECT_EQ(j["polycube"]["faces"], 26) << j["polycube"].dump();
  EXPECT_EQ(j["polycube"]["corners"], 44) << j["polycube"].dump();
  EXPECT_TRUE(j["source_map"]["bijective"].get<bool>());
  EXPECT_TRUE(j["target_map"]["bijective"].get<bool>());
  EXPECT_TRUE(j["cross_map"]["bijective"].get<bool>());
}
#endif

#ifdef PCP_HAVE_JSON
// --features through the feature-constrained cross map (patch layouts): three pairs on the
// generated animal pair (middle of the back and of both flanks) land exactly.
TEST(PolycubeMorphProgram, FeaturePairsLandExactlyThroughTheLayouts)
{
  const std::string dir = temp_dir("feature_layout");
  const std::string out = dir + "/out";
  const Program_run r = run(quote(pcp_test::generated_mesh("animal_a.off")) + " " +
                                quote(pcp_test::generated_mesh("animal_b.off")) + " --features " +
                                quote(pcp_test::test_data("features/animal_pair_body_3.txt")) +
                                " --frames 2 --samples 8 --out " + quote(out),
                            dir);
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json j;
  {
    std::ifstream in(out + "/report.json");
    ASSERT_NO_THROW(in >> j);
  }
  const nlohmann::json& c = j["cross_map"];
  EXPECT_EQ(j["alignment"]["method"], "features");
  ASSERT_TRUE(c["feature_layout"].get<bool>()) << c["feature_layout_failure"];
  EXPECT_TRUE(c["feature_layout_failure"].is_null());
  EXPECT_LE(c["feature_max_error"].get<double>(), 1e-9);
  EXPECT_GT(c["feature_max_error_without_layout"].get<double>(), c["feature_max_error"].get<double>());
  EXPECT_TRUE(c["bijective"].get<bool>());
  // The semi-regular pair (and so the morph) goes through the layouts too: at 8 samples per
  // squarelet edge its own feature error is well below the plain map's (measured 0.0079 against
  // 0.0277 of the diagonal; 0.0215 at 4 samples, 0.060 at 2: the remesh's resolution). Through
  // the plain map it would stay near 0.0277 however fine the remesh.
  ASSERT_TRUE(c["remesh_feature_max_error"].is_number());
  EXPECT_LT(c["remesh_feature_max_error"].get<double>(), 0.5 * c["feature_max_error_without_layout"].get<double>());
  EXPECT_EQ(c["flipped"], 0);
}
#endif

// The other example programs: each one runs on a small input and answers bad arguments and
// bad files with its documented exit status and a message, never a crash.
namespace {

// Reads a whole file (empty when it cannot be read).
std::string file_text(const std::string& file)
{
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs the example program whose path CMake passed (nullptr: the target does not exist).
Program_run run_example(const char* program, const char* name, const std::string& args, const std::string& dir)
{
  if(program == nullptr) {
    ADD_FAILURE() << "built without the " << name << " target";
    return Program_run();
  }
  return run_program(program, args, dir);
}

#ifdef PCP_MAKE_POLYCUBE
const char* const make_polycube_program = PCP_MAKE_POLYCUBE;
#else
const char* const make_polycube_program = nullptr;
#endif
#ifdef PCP_POLYCUBE_SURFACE
const char* const polycube_surface_program = PCP_POLYCUBE_SURFACE;
#else
const char* const polycube_surface_program = nullptr;
#endif
#ifdef PCP_MESH_DISTORTION
const char* const mesh_distortion_program = PCP_MESH_DISTORTION;
#else
const char* const mesh_distortion_program = nullptr;
#endif
#ifdef PCP_POLYCUBE_MAP
const char* const polycube_map_program = PCP_POLYCUBE_MAP;
#else
const char* const polycube_map_program = nullptr;
#endif
#ifdef PCP_POLYCUBE_TEXTURE
const char* const polycube_texture_program = PCP_POLYCUBE_TEXTURE;
#else
const char* const polycube_texture_program = nullptr;
#endif

// The number after `key` in `text` (NaN when absent).
double value_after(const std::string& text, const std::string& key)
{
  const std::size_t at = text.find(key);
  if(at == std::string::npos)
    return std::nan("");
  return std::strtod(text.c_str() + at + key.size(), nullptr);
}

} // namespace

TEST(ExamplePrograms, MakePolycubeAndPolycubeSurfaceOnAGeneratedTorus)
{
  const std::string dir = temp_dir("make_polycube");
  const Program_run made = run_example(make_polycube_program, "make_polycube",
                                       quote(pcp_test::generated_mesh("torus.off")) + " --out " +
                                           quote(dir + "/torus.polycube") + " --obj " + quote(dir + "/torus_polycube.off"),
                                       dir);
  ASSERT_EQ(made.status, 0) << made.err;
  const std::string made_out = file_text(dir + "/stdout.txt");
  EXPECT_EQ(value_after(made_out, "genus: "), 1.0) << made_out;
  ASSERT_TRUE(fs::exists(dir + "/torus.polycube"));
  EXPECT_EQ(file_text(dir + "/torus_polycube.off").rfind("OFF", 0), 0u) << "the surface (quads) as OFF";

  const Program_run surface = run_example(polycube_surface_program, "polycube_surface",
                                          quote(dir + "/torus.polycube") + " --off " + quote(dir + "/surface.off") +
                                              " --color-by face " + quote(dir + "/colors.txt"),
                                          dir);
  ASSERT_EQ(surface.status, 0) << surface.err;
  const std::string surface_out = file_text(dir + "/stdout.txt");
  EXPECT_EQ(value_after(surface_out, "genus "), 1.0) << surface_out;
  const double squarelets = value_after(surface_out, "squarelets ");
  const Off s = read_off(dir + "/surface.off");
  EXPECT_EQ(double(s.triangles.size()), 2 * squarelets) << "two triangles per squarelet";
  std::ifstream colors(dir + "/colors.txt");
  std::size_t values = 0;
  for(double x; colors >> x; ++values)
    EXPECT_TRUE(x >= 0 && x < 1) << x;
  EXPECT_EQ(values, s.triangles.size()) << "one colour value per triangle";
}

TEST(ExamplePrograms, MeshDistortionOfAMeshWithItselfIsOne)
{
  const std::string dir = temp_dir("mesh_distortion");
  const std::string animal = quote(pcp_test::generated_mesh("animal_a.off"));
  const Program_run r = run_example(mesh_distortion_program, "mesh_distortion", animal + " " + animal, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string out = file_text(dir + "/stdout.txt");
  EXPECT_NEAR(value_after(out, "E_angle "), 1.0, 1e-9) << out;
  EXPECT_NEAR(value_after(out, "E_area "), 1.0, 1e-9) << out;
  EXPECT_EQ(value_after(out, "flipped "), 0.0) << out;
}

#ifdef PCP_HAVE_JSON
TEST(ExamplePrograms, PolycubeMapCertifiesAGeneratedTorus)
{
  const std::string dir = temp_dir("polycube_map");
  const std::string out = dir + "/out";
  const Program_run r = run_example(polycube_map_program, "polycube_map",
                                    quote(pcp_test::generated_mesh("torus.off")) + " --out " + quote(out), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json j;
  {
    std::ifstream in(out + "/report.json");
    ASSERT_NO_THROW(in >> j);
  }
  EXPECT_TRUE(j["bijective"].get<bool>());
  EXPECT_EQ(j["flipped"].get<int>(), 0);
  EXPECT_EQ(j["polycube"]["genus"].get<int>(), 1);
  EXPECT_GE(j["e_angle"].get<double>(), 1.0);
  EXPECT_FALSE(read_off(out + "/mesh_on_polycube.off").triangles.empty());
}
#endif

TEST(ExamplePrograms, PolycubeTextureWritesTheTexturedRing)
{
  const std::string dir = temp_dir("polycube_texture");
  const Program_run r = run_example(polycube_texture_program, "polycube_texture",
                                    "--tile 8 --out " + quote(dir + "/out"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  for(const char* f : {"polycube.obj", "polycube.mtl", "polycube_texture.png"})
    EXPECT_GT(fs::file_size(dir + "/out/" + f), 0u) << f;
}

TEST(ExamplePrograms, BadArgumentsAndFilesGetTheirExitStatusAndAMessage)
{
  const std::string dir = temp_dir("bad_inputs");
  const std::string missing = quote(dir + "/no_such_file.off");
  const std::string torus = quote(pcp_test::generated_mesh("torus.off"));
  const std::string broken_polycube = quote(pcp_test::test_data("polycube/bad_header.polycube"));
  struct Case
  {
    const char* program;
    const char* name;
    std::string args;
    int status;
  };
  const std::vector<Case> cases = {
      {make_polycube_program, "make_polycube", missing, 2},
      {make_polycube_program, "make_polycube", torus + " --lines many", 1},
      {make_polycube_program, "make_polycube", torus + " --polycube " + broken_polycube, 2},
      {polycube_surface_program, "polycube_surface", broken_polycube, 2},
      {polycube_surface_program, "polycube_surface", missing, 2},
      {polycube_surface_program, "polycube_surface",
       quote(pcp_test::test_data("polycube/genus_2_fitted.polycube")) + " --color-by colour " + quote(dir + "/c.txt"), 2},
      {mesh_distortion_program, "mesh_distortion", torus + " " + quote(pcp_test::generated_mesh("animal_a.off")), 2},
      {mesh_distortion_program, "mesh_distortion", torus + " " + missing, 2},
      {polycube_map_program, "polycube_map", missing, 2},
      {polycube_map_program, "polycube_map", quote(pcp_test::test_data("broken/non_manifold_edge.off")) + " --out " +
                                                 quote(dir + "/map_out"), 2},
      {polycube_texture_program, "polycube_texture", "--tile many --out " + quote(dir + "/tex_out"), 2},
      {polycube_texture_program, "polycube_texture", broken_polycube + " --out " + quote(dir + "/tex_out"), 2},
  };
  for(const Case& c : cases) {
    const Program_run r = run_example(c.program, c.name, c.args, dir);
    EXPECT_EQ(r.status, c.status) << c.name << " " << c.args << "\n" << r.err;
    EXPECT_FALSE(r.err.empty()) << c.name << " " << c.args << ": no message";
  }
}
