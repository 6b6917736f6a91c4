// Polycube maps on the shared meshes (issue 5 item 6): one row per mesh with the automatic
// labeling (or a shipped one), each mesh in a child process (peak memory per mesh, crashes and
// time-outs isolated). With --scaling MESH: the mesh remeshed isotropically to about 10k, 40k and
// 160k faces, time and memory per size and the fitted exponent of time against faces.
// usage: polycube_map_table [--scaling MESH [--write-remeshed DIR]] [--timeout S] [MESH ...]   (names relative
//        to PCP_MESH_DIR; a name "mesh.obj=labels.txt" uses that labeling; --write-remeshed writes the
//        remeshed scaling meshes as DIR/scaling_<target>.off, for profiling them one at a time)
// Times: wall seconds in the process, and the CPU seconds (user + system) of the child process,
// which a loaded machine does not inflate.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Polycube_cross_param/Polycube_labeling.h>
#include <CGAL/Polycube_cross_param/Polycube_map.h>
#include <CGAL/Polycube_cross_param/internal/Load_mesh.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace pcp = CGAL::Polycube_cross_param;
using Mesh = pcp::Polycube_map::Mesh;
using Clock = std::chrono::steady_clock;

namespace {

// One mapping in this process; returns the table cells (without memory). The stage columns are
// CPU seconds (std::clock()); seconds_total is the wall time of the whole mapping.
std::string map_one(const Mesh& mesh, const std::string& labeling_file, double& seconds_total)
{
  const auto t0 = Clock::now();
  const std::clock_t c0 = std::clock();
  std::vector<int> labels;
  double s_label = 0;
  if(labeling_file.empty()) {
    const pcp::Labeling_result lr = pcp::compute_polycube_labeling(mesh);
    labels = lr.labels;
    s_label = double(std::clock() - c0) / CLOCKS_PER_SEC;
    if(!lr.check.valid()) {
      seconds_total = std::chrono::duration<double>(Clock::now() - t0).count();
      return "| - | " + std::to_string(s_label) + " | - | - | - | - | - | - | - | no: labeling " + lr.check.summary();
    }
  } else {
    labels = pcp::read_labeling(labeling_file, num_faces(mesh));
  }
  try {
    // The options of the polycube_map program: the angle-and-area energy, coarse meshes
    // subdivided to 10000 faces, the whole-map relaxation stopped below 1e-3 relative gain, 4
    // stretch reweighting passes of the pieces' mean-value embeddings.
    pcp::Polycube_map_options options;
    options.energy = pcp::Polycube_map_energy::angle_and_area;
    options.minimum_faces = 10000;
    options.global_relaxation_tolerance = 1e-3;
    options.stretch_reweighting_passes = 4;
    const pcp::Polycube_map map(mesh, labels, options);
    const pcp::Distortion_result d = map.distortion();
    seconds_total = std::chrono::duration<double>(Clock::now() - t0).count();
    std::ostringstream o;
    o.precision(3);
    double s[7] = {0, 0, 0, 0, 0, 0, 0};
    const char* names[7] = {"labeling_check", "polycube", "cuts", "embedding", "relaxation", "certificate", "repair"};
    for(const auto& st : map.stage_cpu_seconds())
      for(int i = 0; i < 7; ++i)
        if(st.first == names[i])
          s[i] = st.second;
    o << "| " << (map.polycube() ? long(map.polycube()->number_of_voxels()) : -1) << " | " << s_label << " | "
      << s[1] + s[0] << " | " << s[2] << " | " << s[3] + s[6] << " | " << s[4] << " | " << s[5] << " | " << d.e_angle
      << " | " << d.e_area << " | " << d.l2_stretch << " | "
      << (map.certificate().bijective ? "yes" : "NO: " + map.certificate().message);
    return o.str();
  } catch(const pcp::Error& e) {
    seconds_total = std::chrono::duration<double>(Clock::now() - t0).count();
    return "| - | " + std::to_string(s_label) + " | - | - | - | - | - | - | - | - | no: " + e.what();
  }
}

// Runs f in a child process; returns its one-line output, peak memory (MiB) and status.
template <class F>
std::string in_child(F f, double& mib, int timeout, double* cpu = nullptr)
{
  int fd[2];
  if(pipe(fd) != 0)
    return "pipe failed";
  const pid_t pid = fork();
  if(pid == 0) {
    close(fd[0]);
    alarm(unsigned(timeout));
    const std::string line = f();
    if(write(fd[1], line.data(), line.size()) < 0)
      _exit(1);
    _exit(0);
  }
  close(fd[1]);
  std::string out;
  char buf[4096];
  ssize_t n;
  while((n = read(fd[0], buf, sizeof buf)) > 0)
    out.append(buf, std::size_t(n));
  close(fd[0]);
  int status = 0;
  struct rusage ru;
  wait4(pid, &status, 0, &ru);
  mib = double(ru.ru_maxrss) / 1024.0;
  if(cpu)
    *cpu = double(ru.ru_utime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec) + double(ru.ru_stime.tv_sec) +
           1e-6 * double(ru.ru_stime.tv_usec);
  if(WIFSIGNALED(status))
    out += " (killed by signal " + std::to_string(WTERMSIG(status)) + (WTERMSIG(status) == SIGALRM ? ": time-out" : "") + ")";
  return out;
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> names;
  std::string scaling, write_remeshed;
  int timeout = 300;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--scaling" && i + 1 < argc) scaling = argv[++i];
    else if(a == "--timeout" && i + 1 < argc) timeout = std::atoi(argv[++i]);
    else if(a == "--write-remeshed" && i + 1 < argc) write_remeshed = argv[++i];
    else names.push_back(a);
  }
  const char* env = std::getenv("PCP_MESH_DIR");
  const std::string dir = env && *env ? env : PCP_MESH_DIR_DEFAULT;
  if(scaling.empty() && names.empty())
    names = {"B0_surface_mambo.obj=B0_polycube_labeling.txt", "bone003_polycube_layout.obj=bone003_polycube_layout.flag",
             "B0_surface_mambo.obj", "bone003_polycube_layout.obj", "camel_closed_cgal.off", "horse_closed_vhacd.off",
             "venus_closed_50k_vhacd.off", "venus_closed_711v_vhacd.off", "maxplanck_closed_nf25k.off",
             "torus_cinolib.obj", "eight_cgal.off", "eight_766v_cfwen.off", "bunny_libigl.off", "armadillo_cgal.off",
             "elephant_libigl.obj", "cow_libigl.off", "spot.obj", "blub_cinolib.obj", "donut_jsb.obj", "bob_jsb.obj",
             "bob_small_gc.ply", "kitten_euclid.off", "rocker_arm.obj", "joint_genus2_cgal.off", "fandisk_libigl.off",
             "cube_meshed_cgal.off", "camelhead_libigl.off"};
  if(!names.empty()) {
    std::vector<double> e_angles, e_areas;
    std::cout << "| mesh | faces | voxels | CPU s labeling | CPU s polycube | CPU s cuts | CPU s embedding+repair | CPU s relaxation | "
                 "CPU s certificate | s total (wall) | CPU s total | MiB peak | E_angle | E_area | L2 | bijective |\n"
                 "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for(const std::string& spec : names) {
      const std::size_t eq = spec.find('=');
      const std::string name = spec.substr(0, eq);
      const std::string lab = eq == std::string::npos ? "" : dir + "/" + spec.substr(eq + 1);
      double mib = 0, cpu = 0;
      const std::string line = in_child(
          [&]() {
            Mesh m;
            if(!CGAL::IO::read_polygon_mesh(dir + "/" + name, m) || !CGAL::is_triangle_mesh(m) || !CGAL::is_closed(m))
              return std::string("| ? | - | - | - | - | - | - | - | - | - | - | - | no: not a closed triangle mesh as read");
            double total = 0;
            const std::string cells = map_one(m, lab, total);
            std::ostringstream o;
            o << num_faces(m) << " " << cells << " @" << total;
            return o.str();
          },
          mib, timeout, &cpu);
      // Move the total time next to the memory column.
      std::string faces = line.substr(0, line.find(' '));
      std::string rest = line.substr(line.find(' ') + 1);
      std::string total = "-";
      const std::size_t at = rest.rfind(" @");
      if(at != std::string::npos) {
        total = rest.substr(at + 2);
        rest = rest.substr(0, at);
      }
      // rest = "| voxels | lab | poly | cuts | emb | relax | cert | E_angle | E_area | L2 | bij"
      std::vector<std::string> cells;
      std::stringstream ss(rest);
      std::string cell;
      while(std::getline(ss, cell, '|'))
        cells.push_back(cell);
      std::cout << "| " << name << (lab.empty() ? "" : " (shipped labeling)") << " | " << faces;
      for(std::size_t i = 1; i < cells.size(); ++i) {
        std::cout << " |" << cells[i];
        if(i == 7)
          std::cout << " | " << total << " | " << cpu << " | " << int(mib);
      }
      std::cout << " |" << std::endl;
      // cells: 1 voxels, 2 labeling, 3 polycube, 4 cuts, 5 embedding, 6 relaxation, 7 certificate,
      // 8 E_angle, 9 E_area, 10 L2, 11 bijective.
      if(lab.empty() && cells.size() >= 12 && cells[11].find("yes") != std::string::npos) {
        e_angles.push_back(std::atof(cells[8].c_str()));
        e_areas.push_back(std::atof(cells[9].c_str()));
      }
    }
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      const std::size_t n = v.size();
      return n == 0 ? 0.0 : (n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
    };
    std::size_t automatic = 0;
    for(const std::string& spec : names)
      automatic += spec.find('=') == std::string::npos;
    std::cout << "\n" << e_angles.size() << " of " << automatic
              << " rows with the automatic labeling certified bijective; over them median E_angle " << median(e_angles)
              << ", median E_area " << median(e_areas) << "\n";
  }
  if(!scaling.empty()) {
    Mesh base;
    if(!CGAL::IO::read_polygon_mesh(dir + "/" + scaling, base)) {
      std::cerr << "cannot read " << scaling << "\n";
      return 2;
    }
    namespace PMP = CGAL::Polygon_mesh_processing;
    const double area = PMP::area(base);
    std::vector<double> lf, lt, lc;
    std::cout << "\n| target faces | faces | s mapping (wall) | CPU s mapping | MiB peak | voxels | CPU s labeling | CPU s polycube | "
                 "CPU s cuts | CPU s embedding+repair | CPU s relaxation | CPU s certificate | E_angle | E_area | L2 | bijective |\n"
                 "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for(double target : {10000.0, 40000.0, 160000.0}) {
      double mib = 0, cpu = 0;
      const std::string line = in_child(
          [&]() {
            Mesh m = base;
            // Equilateral triangles of edge L have area L^2 sqrt(3)/4.
            const double L = std::sqrt(4 * area / (std::sqrt(3.0) * target));
            PMP::isotropic_remeshing(faces(m), L, m, CGAL::parameters::number_of_iterations(3));
            m.collect_garbage();
            if(!write_remeshed.empty())
              CGAL::IO::write_polygon_mesh(write_remeshed + "/scaling_" + std::to_string(long(target)) + ".off", m,
                                           CGAL::parameters::stream_precision(17));
            const std::clock_t remeshed = std::clock();
            double total = 0;
            const std::string cells = map_one(m, "", total);
            std::ostringstream o;
            o << num_faces(m) << " " << total << " " << double(std::clock() - remeshed) / CLOCKS_PER_SEC << " " << cells;
            return o.str();
          },
          mib, timeout, &cpu);
      std::istringstream in(line);
      double f = 0, t = 0, c = 0;
      in >> f >> t >> c;
      std::string rest;
      std::getline(in, rest);
      std::cout << "| " << target << " | " << f << " | " << t << " | " << c << " | " << int(mib) << " " << rest << std::endl;
      if(f > 0 && t > 0 && c > 0) {
        lf.push_back(std::log(f));
        lt.push_back(std::log(t));
        lc.push_back(std::log(c));
      }
    }
    auto slope = [&](const std::vector<double>& ly) {
      double mx = 0, my = 0;
      for(std::size_t i = 0; i < lf.size(); ++i) {
        mx += lf[i];
        my += ly[i];
      }
      mx /= double(lf.size());
      my /= double(lf.size());
      double sxy = 0, sxx = 0;
      for(std::size_t i = 0; i < lf.size(); ++i) {
        sxy += (lf[i] - mx) * (ly[i] - my);
        sxx += (lf[i] - mx) * (lf[i] - mx);
      }
      return sxy / sxx;
    };
    if(lf.size() >= 2)
      std::cout << "\nfitted time exponent (log time vs log faces, labeling included, remeshing not): wall " << slope(lt)
                << ", CPU " << slope(lc) << "\n";
  }
  return 0;
}
