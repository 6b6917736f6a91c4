// Issue 8's speed bar: baking and applying a 1024 x 1024 polycube atlas for camel -> horse,
// beyond the cross-parameterization itself, under 3 s (median of 3).
// The pair goes through the entry function CGAL::polycube_cross_parameterize() once (not timed:
// it is the cross-parameterization), by default with the shipped pair polycube
// data/polycubes/camel_horse.polycube (both meshes labelled with its structure by
// label_mesh_from_polycube()). Then, RUNS times, what transfer_texture does beyond it:
//   bake  = Polycube_texture_transfer (the map's polycube subdivided for even texel density, the
//           atlas, the map's evaluation, the unfolder) + bake_source() (the source's own texture,
//           else the procedural checkerboard: texel preimages through the inverse source map,
//           colours, gutters);
//   apply = the target's layout on the atlas (its vertices' points on the source polycube through
//           the cross map, unfolded and split along the squarelets) + the textured mesh (per-corner UVs);
//   and, reported apart, the source's own layout (transfer_texture's source.obj and morph.glb).
// Prints one row per run (wall and CPU seconds) and the median, min and max, with the atlas size,
// texel counts and pieces.
// usage: texture_timing [--runs N] [--polycube FILE | --automatic] [--components] [SOURCE TARGET]
//   SOURCE TARGET: mesh files (names without a folder are looked up in PCP_MESH_DIR); default
//   camel_closed_cgal.off horse_closed_vhacd.off with data/polycubes/camel_horse.polycube.
//   --automatic: the automatic structure instead of a polycube file. --components: also time the
//   atlas and split components on a synthetic 1024 x 1024 box atlas first.
// Exit status: 0 done, 1 usage, 2 unreadable input, 3 no cross map.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Polycube_io.h>
#include <CGAL/Polycube_cross_param/Polycube_texture_atlas.h>
#include <CGAL/Polycube_cross_param/Procedural_textures.h>
#include <CGAL/Polycube_cross_param/Shape_interpolation.h>
#include <CGAL/Polycube_cross_param/Squarelet_split.h>
#include <CGAL/Polycube_cross_param/Texture_transfer.h>
#include <CGAL/Polycube_cross_param/Textured_obj_io.h>
#include <CGAL/Polycube_cross_param/check_mesh.h>
#include <CGAL/polycube_cross_parameterize.h>

#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace pcp = CGAL::Polycube_cross_param;
namespace fs = std::filesystem;
using Surface = pcp::Polycube_surface<>;
using Clock = std::chrono::steady_clock;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

namespace {

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// The components that do not need a polycube map, on a 2 x 2 x 7 box (64 squarelets of 128 x 128
// texels = 1024 x 1024 interior texels): baking by position, gutters, splitting a soup of small
// triangles, the textured mesh.
void time_components()
{
  std::vector<pcp::Cell> voxels;
  for(int i = 0; i < 2; ++i)
    for(int j = 0; j < 2; ++j)
      for(int k = 0; k < 7; ++k)
        voxels.push_back({{i, j, k}});
  const pcp::Polycube polycube = pcp::Polycube::unit(voxels);
  const Surface surface(polycube);
  pcp::Texture_atlas_options options;
  options.tile_size = 128;
  pcp::Polycube_texture_atlas<> atlas(surface, options);
  std::cout << "components on a box: " << surface.number_of_squarelets() << " squarelets, atlas " << atlas.width()
            << " x " << atlas.height() << "\n";
  auto t = Clock::now();
  atlas.bake_from_position(pcp::position_color(polycube));
  std::cout << "  bake colour by position (gutters included): " << seconds_since(t) << " s\n";
  t = Clock::now();
  atlas.fill_gutters();
  std::cout << "  fill gutters alone:                         " << seconds_since(t) << " s\n";
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u01(0, 1), angle(0, 6.283185307179586);
  std::vector<pcp::Unfolded_triangle> soup;
  std::vector<Surface::Point_3> positions;
  for(std::size_t k = 0; k < 40000; ++k) {
    pcp::Unfolded_triangle tri;
    tri.reference = Surface::face_descriptor(static_cast<unsigned>(rng() % surface.number_of_squarelets()));
    const double cx = u01(rng), cy = u01(rng), a = angle(rng);
    for(std::size_t c = 0; c < 3; ++c) {
      const double b = a + 2.0943951023931953 * static_cast<double>(c);
      tri.corners[c] = {{cx + 0.09 * std::cos(b), cy + 0.09 * std::sin(b)}};
      tri.vertices[c] = positions.size();
      positions.emplace_back(tri.corners[c][0], tri.corners[c][1], 0);
    }
    soup.push_back(tri);
  }
  const pcp::Squarelet_unfolder<> unfolder(surface);
  std::vector<pcp::Unfolded_triangle> kept;
  for(const pcp::Unfolded_triangle& tri : soup) {
    try { // triangles over a polycube corner are refused
      unfolder.split(std::vector<pcp::Unfolded_triangle>{tri});
      kept.push_back(tri);
    } catch(const pcp::Texture_error&) {
    }
  }
  t = Clock::now();
  const pcp::Squarelet_split split = unfolder.split(kept);
  std::cout << "  split " << kept.size() << " small triangles into " << split.triangles.size() << ": "
            << seconds_since(t) << " s\n";
  t = Clock::now();
  const pcp::Textured_mesh mesh = pcp::make_textured_mesh(split, kept, positions, atlas, "texture.png");
  std::cout << "  textured mesh (" << mesh.uvs.size() << " UVs):           " << seconds_since(t) << " s\n\n";
}

struct Run
{
  double bake = 0, apply = 0, source_layout = 0; // wall seconds
  double bake_cpu = 0, apply_cpu = 0;            // CPU seconds
};

std::string mesh_path(const std::string& name)
{
  if(fs::path(name).has_parent_path())
    return name;
  const char* env = std::getenv("PCP_MESH_DIR");
  return (fs::path(env && *env ? env : PCP_MESH_DIR_DEFAULT) / name).string();
}

} // namespace

int main(int argc, char** argv)
{
  int runs = 3;
  bool components = false, automatic = false;
  std::string polycube_file = (fs::path(__FILE__).parent_path().parent_path() / "data" / "polycubes" / "camel_horse.polycube").string();
  std::vector<std::string> files;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--runs" && i + 1 < argc)
      runs = std::atoi(argv[++i]);
    else if(a == "--polycube" && i + 1 < argc)
      polycube_file = argv[++i];
    else if(a == "--automatic")
      automatic = true;
    else if(a == "--components")
      components = true;
    else if(!a.empty() && a[0] != '-')
      files.push_back(a);
    else {
      std::cerr << "usage: texture_timing [--runs N] [--polycube FILE | --automatic] [--components] [SOURCE TARGET]\n";
      return 1;
    }
  }
  if(runs < 1 || (files.size() != 0 && files.size() != 2)) {
    std::cerr << "usage: texture_timing [--runs N] [--polycube FILE | --automatic] [--components] [SOURCE TARGET]\n";
    return 1;
  }
  if(components)
    time_components();
  const std::string source_file = mesh_path(files.empty() ? "camel_closed_cgal.off" : files[0]);
  const std::string target_file = mesh_path(files.empty() ? "horse_closed_vhacd.off" : files[1]);

  Mesh source, target;
  pcp::Source_texture texture;
  pcp::Cross_parameterization_options options;
  try {
    pcp::read_closed_manifold_mesh(source_file, source);
    pcp::read_closed_manifold_mesh(target_file, target);
    texture = pcp::read_source_texture(source_file);
    if(texture.has_uvs && texture.textured.triangles.size() == num_faces(source))
      source = pcp::make_surface_mesh(texture.textured);
    if(!automatic)
      options.polycube = pcp::read_polycube(polycube_file);
  } catch(const pcp::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  std::cout << "pair " << source_file << " (" << num_faces(source) << " triangles) -> " << target_file << " ("
            << num_faces(target) << " triangles), structure: " << (automatic ? std::string("automatic") : polycube_file)
            << "\n";
  auto t = Clock::now();
  const double c0 = cpu_seconds();
  const pcp::Cross_parameterization_result r = CGAL::polycube_cross_parameterize(source, target, options);
  std::cout << "cross-parameterization (not part of the measure): " << seconds_since(t) << " s wall, "
            << cpu_seconds() - c0 << " s CPU; " << (r.computed() ? "computed" : "failed: " + r.failure)
            << (r.bijective ? ", certified bijective" : ", NOT certified bijective") << "\n";
  const pcp::Cross_map_result& cm = r.cross_map;
  if(!r.computed() || !cm.source_map || !cm.source_map->polycube())
    return 3;

  const std::vector<pcp::Index_triangle> source_triangles = pcp::index_triangles(source);
  const std::vector<pcp::Index_triangle> target_triangles = pcp::index_triangles(target);
  const auto target_points = pcp::vertex_points(target);
  std::vector<Run> measured;
  std::size_t width = 0, height = 0, squarelets = 0, rasterized = 0, located = 0, pieces = 0, clamped = 0;
  int tile = 0;
  std::cout << "\n run |  bake s | apply s | bake+apply s | CPU bake+apply s | source layout s\n";
  for(int k = 0; k < runs; ++k) {
    Run run;
    t = Clock::now();
    double c = cpu_seconds();
    pcp::Polycube_texture_transfer<> transfer(*cm.source_map, source);
    const pcp::Atlas_preimages& pre = transfer.bake_source(source, texture);
    run.bake = seconds_since(t);
    run.bake_cpu = cpu_seconds() - c;
    t = Clock::now();
    c = cpu_seconds();
    const pcp::Polycube_uv_layout layout = transfer.layout_of_locations(target_triangles, cm.target_to_source);
    const pcp::Textured_mesh out =
        pcp::make_textured_mesh(layout.split, layout.triangles, target_points, transfer.atlas(), "polycube_texture.png");
    run.apply = seconds_since(t);
    run.apply_cpu = cpu_seconds() - c;
    t = Clock::now();
    const pcp::Polycube_uv_layout own = transfer.layout_of_vertices(source_triangles);
    run.source_layout = seconds_since(t);
    measured.push_back(run);
    width = std::size_t(transfer.atlas().width());
    height = std::size_t(transfer.atlas().height());
    tile = transfer.atlas().tile_size();
    squarelets = transfer.surface().number_of_squarelets();
    rasterized = pre.rasterized;
    located = pre.located;
    pieces = out.triangles.size();
    clamped = layout.clamped.size();
    std::cout << std::fixed << std::setprecision(3) << std::setw(4) << k + 1 << " | " << std::setw(7) << run.bake
              << " | " << std::setw(7) << run.apply << " | " << std::setw(12) << run.bake + run.apply << " | "
              << std::setw(16) << run.bake_cpu + run.apply_cpu << " | " << std::setw(7) << run.source_layout << " ("
              << own.split.triangles.size() << " pieces)\n";
  }
  auto stats = [&](auto value) {
    std::vector<double> v;
    for(const Run& run : measured)
      v.push_back(value(run));
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    const double median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    return std::array<double, 3>{{median, v.front(), v.back()}};
  };
  const std::array<double, 3> b = stats([](const Run& x) { return x.bake; });
  const std::array<double, 3> a = stats([](const Run& x) { return x.apply; });
  const std::array<double, 3> ba = stats([](const Run& x) { return x.bake + x.apply; });
  const std::array<double, 3> cpu = stats([](const Run& x) { return x.bake_cpu + x.apply_cpu; });
  const std::array<double, 3> sl = stats([](const Run& x) { return x.source_layout; });
  std::cout << "\n" << runs << " runs     |  median |     min |     max\n";
  auto row = [](const char* name, const std::array<double, 3>& s) {
    std::cout << name << " | " << std::setw(7) << s[0] << " | " << std::setw(7) << s[1] << " | " << std::setw(7) << s[2] << "\n";
  };
  row("bake s      ", b);
  row("apply s     ", a);
  row("bake+apply s", ba);
  row("CPU s       ", cpu);
  row("src layout s", sl);
  std::cout << "\natlas " << width << " x " << height << " (" << squarelets << " squarelets of " << tile << " x " << tile
            << " texels, " << squarelets * std::size_t(tile) * std::size_t(tile) << " interior texels; " << rasterized
            << " rasterized, " << located << " located by the inverse evaluation); target " << target_triangles.size()
            << " triangles -> " << pieces << " pieces, " << clamped << " clamped\n"
            << "bar: bake + apply under 3 s (median of " << runs << "): " << (ba[0] < 3 ? "met" : "NOT met") << " ("
            << ba[0] << " s)\n";
  return 0;
}
