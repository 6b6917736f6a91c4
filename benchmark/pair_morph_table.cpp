// Runs the polycube_morph program on the benchmark pairs of issue 6 and prints one table with every
// report.json field and the time of every stage (median of --runs runs), wall time and peak
// memory per run, and the failures with their stage and reason.
// usage: pair_morph_table [--runs N] [--out DIR] [--program PATH] [--scaling] [SOURCE TARGET ...]
//   Without pairs: the generated animal pair, then the six pairs of issue 6 in PCP_MESH_DIR.
//   --scaling: the generated animal pair Loop-subdivided 0, 1 and 2 times (about 10k, 40k and
//   160k faces per mesh) instead, with time and peak memory.
//   Each run writes DIR/<pair>/run_K/ (report.json, stderr.txt and the program's outputs).
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/subdivision_method_3.h>

#include <nlohmann/json.hpp>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

struct Run_result
{
  int status = -1;
  double wall = 0;      // seconds
  double peak_mib = 0;  // peak resident memory of the program
  json report;          // empty when report.json could not be read
};

Run_result run_program(const std::string& program, const std::vector<std::string>& args, const fs::path& dir)
{
  Run_result r;
  fs::create_directories(dir);
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if(pid == 0) {
    const std::string err = (dir / "stderr.txt").string(), out = (dir / "stdout.txt").string();
    if(!std::freopen(err.c_str(), "w", stderr) || !std::freopen(out.c_str(), "w", stdout))
      _exit(127);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(program.c_str()));
    for(const std::string& a : args)
      argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(program.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  struct rusage usage
  {
  };
  wait4(pid, &status, 0, &usage);
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.peak_mib = double(usage.ru_maxrss) / 1024.0; // kilobytes on Linux
  std::ifstream in(dir / "report.json");
  if(in) {
    try {
      in >> r.report;
    } catch(const std::exception&) {
      r.report = json();
    }
  }
  return r;
}

double median(std::vector<double> v)
{
  if(v.empty())
    return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// "x" for a missing or null field, else the number with the given format.
std::string num(const json& j, const char* group, const char* key, const char* fmt = "%.3f")
{
  if(!j.contains(group) || !j[group].contains(key) || j[group][key].is_null())
    return "-";
  const json& v = j[group][key];
  char buf[64];
  if(v.is_boolean())
    return v.get<bool>() ? "yes" : "no";
  if(v.is_number_integer() || v.is_number_unsigned())
    std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(v.get<double>()));
  else if(v.is_number())
    std::snprintf(buf, sizeof buf, fmt, v.get<double>());
  else
    return v.dump();
  return buf;
}

std::string stem(const std::string& f) { return fs::path(f).stem().string(); }

} // namespace

int main(int argc, char** argv)
{
  int runs = 3;
  bool scaling = false;
  std::string out_dir = "pair_morph_table_out";
#ifdef PCP_POLYCUBE_MORPH
  std::string program = PCP_POLYCUBE_MORPH;
#else
  std::string program = "polycube_morph"; // built without the examples: give --program
#endif
  std::vector<std::string> files;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--runs" && i + 1 < argc)
      runs = std::max(1, std::atoi(argv[++i]));
    else if(a == "--out" && i + 1 < argc)
      out_dir = argv[++i];
    else if(a == "--program" && i + 1 < argc)
      program = argv[++i];
    else if(a == "--scaling")
      scaling = true;
    else
      files.push_back(a);
  }
  std::vector<std::pair<std::string, std::string>> pairs;
  for(std::size_t i = 0; i + 1 < files.size(); i += 2)
    pairs.emplace_back(files[i], files[i + 1]);
  const std::string g = PCP_GENERATED_DIR;
  if(pairs.empty() && scaling) {
    using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
    fs::create_directories(out_dir);
    for(int level = 0; level < 3; ++level) {
      std::pair<std::string, std::string> p;
      for(const char* name : {"animal_a", "animal_b"}) {
        Mesh m;
        if(!CGAL::IO::read_polygon_mesh(g + "/" + name + ".off", m)) {
          std::cerr << "cannot read " << g << "/" << name << ".off\n";
          return 1;
        }
        if(level > 0)
          CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(level));
        const std::string f = out_dir + "/" + name + "_x" + std::to_string(1 << (2 * level)) + ".off";
        CGAL::IO::write_polygon_mesh(f, m, CGAL::parameters::stream_precision(17));
        (p.first.empty() ? p.first : p.second) = f;
      }
      pairs.push_back(p);
    }
  }
  if(pairs.empty()) {
    const char* env = std::getenv("PCP_MESH_DIR");
    const std::string m = (env && *env) ? env : PCP_MESH_DIR_DEFAULT;
    pairs = {{g + "/animal_a.off", g + "/animal_b.off"},
             {m + "/camel_closed_cgal.off", m + "/horse_closed_vhacd.off"},
             {m + "/venus_closed_50k_vhacd.off", m + "/maxplanck_closed_nf25k.off"},
             {m + "/cow_libigl.off", m + "/horse_closed_vhacd.off"},
             {m + "/torus_cinolib.obj", m + "/donut_jsb.obj"},
             {m + "/eight_cgal.off", m + "/eight_766v_cfwen.off"},
             {m + "/spot.obj", m + "/blub_cinolib.obj"}};
  }

  const std::vector<std::string> stages{"read",       "input",     "alignment", "source_labeling", "source_map",
                                        "target_labeling", "target_map", "composition", "remeshing", "remesh_metrics",
                                        "frames",     "gltf",      "total"};
  struct Row
  {
    std::string name;
    std::vector<Run_result> runs;
  };
  std::vector<Row> rows;
  for(const auto& p : pairs) {
    Row row;
    row.name = stem(p.first) + "/" + stem(p.second);
    for(int k = 0; k < runs; ++k) {
      const fs::path dir = fs::path(out_dir) / (stem(p.first) + "__" + stem(p.second)) / ("run_" + std::to_string(k));
      row.runs.push_back(run_program(program, {p.first, p.second, "--out", dir.string()}, dir));
      const Run_result& r = row.runs.back();
      std::fprintf(stderr, "[pair_morph_table] %s run %d: exit %d, %.1f s, %.0f MiB\n", row.name.c_str(), k, r.status,
                   r.wall, r.peak_mib);
      if(r.status == 2 || r.report.is_null())
        break; // bad input: the same on every run
    }
    rows.push_back(row);
  }

  std::printf("\n## Cross map quality (last run; cross_map on the semi-regular pair, target scaled to the source's area)\n\n");
  std::printf("| pair | exit | F_S cert | F_T cert | C bijective | C flipped | E_angle | E_area | L2 stretch | L2 eff | Linf | "
              "sym. Dirichlet | feature err | Hausdorff S %% | Hausdorff T %% | remesh V/F | polycube vox/sq/faces/corners/genus | "
              "F_S E_angle/E_area | F_T E_angle/E_area | alignment |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for(const Row& row : rows) {
    const Run_result& r = row.runs.back();
    const json& j = r.report;
    if(j.is_null()) {
      std::printf("| %s | %d | no report.json |\n", row.name.c_str(), r.status);
      continue;
    }
    std::printf("| %s | %d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s/%s | %s/%s/%s/%s/%s | %s/%s | %s/%s | %s |\n",
                row.name.c_str(), r.status, num(j, "source_map", "bijective").c_str(),
                num(j, "target_map", "bijective").c_str(), num(j, "cross_map", "bijective").c_str(),
                num(j, "cross_map", "flipped").c_str(), num(j, "cross_map", "e_angle").c_str(),
                num(j, "cross_map", "e_area").c_str(), num(j, "cross_map", "l2_stretch").c_str(),
                num(j, "cross_map", "l2_efficiency").c_str(), num(j, "cross_map", "linf_stretch", "%.3g").c_str(),
                num(j, "cross_map", "symmetric_dirichlet", "%.3g").c_str(),
                num(j, "cross_map", "feature_max_error", "%.4f").c_str(),
                num(j, "cross_map", "hausdorff_source_pct", "%.2f").c_str(),
                num(j, "cross_map", "hausdorff_target_pct", "%.2f").c_str(), num(j, "remesh", "vertices").c_str(),
                num(j, "remesh", "faces").c_str(), num(j, "polycube", "voxels").c_str(),
                num(j, "polycube", "squarelets").c_str(), num(j, "polycube", "faces").c_str(),
                num(j, "polycube", "corners").c_str(), num(j, "polycube", "genus").c_str(),
                num(j, "source_map", "e_angle", "%.3g").c_str(), num(j, "source_map", "e_area", "%.3g").c_str(),
                num(j, "target_map", "e_angle", "%.3g").c_str(), num(j, "target_map", "e_area", "%.3g").c_str(),
                j.contains("alignment") && j["alignment"]["method"].is_string()
                    ? j["alignment"]["method"].get<std::string>().c_str()
                    : "-");
  }

  // Stages the program reported beyond the usual ones (e.g. retries of the cross map), before "total".
  std::vector<std::string> all_stages(stages.begin(), stages.end() - 1);
  for(const Row& row : rows)
    for(const Run_result& r : row.runs)
      if(!r.report.is_null() && r.report.contains("seconds") && r.report["seconds"].is_object())
        for(auto it = r.report["seconds"].begin(); it != r.report["seconds"].end(); ++it)
          if(std::find(stages.begin(), stages.end(), it.key()) == stages.end() &&
             std::find(all_stages.begin(), all_stages.end(), it.key()) == all_stages.end())
            all_stages.push_back(it.key());
  all_stages.push_back("total");

  std::printf("\n## Seconds per stage (median of the runs), wall time and peak memory\n\n| pair | runs | V/F source | V/F target |");
  for(const std::string& s : all_stages)
    std::printf(" %s |", s.c_str());
  std::printf(" wall | peak MiB |\n|---|---|---|---|");
  for(std::size_t i = 0; i < all_stages.size() + 2; ++i)
    std::printf("---|");
  std::printf("\n");
  for(const Row& row : rows) {
    const json& j = row.runs.back().report;
    std::printf("| %s | %zu | %s/%s | %s/%s |", row.name.c_str(), row.runs.size(), num(j, "source", "vertices").c_str(),
                num(j, "source", "faces").c_str(), num(j, "target", "vertices").c_str(), num(j, "target", "faces").c_str());
    for(const std::string& s : all_stages) {
      std::vector<double> v;
      for(const Run_result& r : row.runs)
        if(!r.report.is_null() && r.report["seconds"].contains(s) && r.report["seconds"][s].is_number())
          v.push_back(r.report["seconds"][s].get<double>());
      if(v.empty())
        std::printf(" - |");
      else
        std::printf(" %.2f |", median(v));
    }
    std::vector<double> wall, mem;
    for(const Run_result& r : row.runs) {
      wall.push_back(r.wall);
      mem.push_back(r.peak_mib);
    }
    std::printf(" %.2f | %.0f |\n", median(wall), median(mem));
  }

  std::printf("\n## Failures (exit status != 0: stage and reason, last run)\n\n");
  std::size_t failures = 0;
  for(const Row& row : rows) {
    const Run_result& r = row.runs.back();
    if(r.status == 0)
      continue;
    ++failures;
    std::string stage = "-", why = "(no report.json; see stderr.txt)";
    if(!r.report.is_null() && r.report.contains("status")) {
      const json& s = r.report["status"];
      if(s["failed_stage"].is_string())
        stage = s["failed_stage"].get<std::string>();
      if(s["failure"].is_string())
        why = s["failure"].get<std::string>();
    }
    std::printf("- %s: exit %d, stage %s: %s\n", row.name.c_str(), r.status, stage.c_str(), why.c_str());
  }
  if(failures == 0)
    std::printf("- none\n");
  return 0;
}
