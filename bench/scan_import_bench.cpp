// Importing a scan-sized HM3D scene: time and peak memory, one table. The scene is house 1
// subdivided as a stand-in for a scan: a ~1M-triangle render mesh with two embedded JPEG
// textures and a ~250k-triangle semantic mesh (vertex colours) + semantic.txt, written in
// HM3D's layout. Each import runs in a fresh process, so its peak memory is its own.
//   ./build/bench/bench_scan_import [--triangles N] [--semantic-triangles N] [--dir DIR]
// (no benchmark library loop: import takes seconds and is measured once per row).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "sim/hm3d_fixtures.hpp"
#include "sim/hm3d_scene.hpp"
#include "sim/house_generator.hpp"
#include "sim/navmesh.hpp"
#include "sim/renderer.hpp"
#include "sim/scene_subdivide.hpp"

namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }
// CPU seconds (user + system) of this process, or of its finished children.
double cpuSeconds(int who) {
  rusage u{};
  getrusage(who, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
double peakMiB(int who) {
  rusage u{};
  getrusage(who, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // kilobytes on Linux
}

int writeScene(const fs::path& dir, std::size_t triangles, std::size_t semantic_triangles) {
  const tango::sim::Scene house = tango::sim::generateHouse(1);
  const tango::sim::Scene semantic = tango::sim::subdivideToTriangles(house, semantic_triangles);
  const tango::sim::Scene render = tango::sim::subdivideToTriangles(house, triangles);
  tango::test::writeSceneAsHm3d(semantic, dir, "SCANSCANSCA", 1.0, &render);
  std::printf("| files | render %zu triangles, %.1f MiB | semantic %zu triangles, %.1f MiB |\n", render.triangles.size(),
              fs::file_size(dir / "SCANSCANSCA.glb") / 1048576.0, semantic.triangles.size(),
              fs::file_size(dir / "SCANSCANSCA.semantic.glb") / 1048576.0);
  return 0;
}

// One row per step; the process's peak RSS (and the assimp parser child's) at the end.
int importScene(const fs::path& dir, bool with_world) {
  auto t0 = Clock::now();
  const tango::sim::Scene scene = tango::sim::importHm3dScene(dir / "SCANSCANSCA.glb", dir / "SCANSCANSCA.semantic.glb",
                                                              dir / "SCANSCANSCA.semantic.txt");
  const double import_s = seconds(t0);
  std::printf("| import (assimp + id transfer) | %.2f s wall, %.2f s CPU | %zu triangles, %zu instances |\n", import_s,
              cpuSeconds(RUSAGE_SELF) + cpuSeconds(RUSAGE_CHILDREN), scene.triangles.size(), scene.instances.size());
  if (with_world) {
    t0 = Clock::now();
    const tango::sim::Renderer renderer(scene);
    std::printf("| renderer setup (clusters, hierarchy) | %.2f s wall | |\n", seconds(t0));
    t0 = Clock::now();
    const tango::sim::NavMesh navmesh = tango::sim::NavMesh::build(scene, tango::sim::NavMeshConfig{});
    std::printf("| navmesh build | %.2f s wall | %.1f m2 navigable |\n", seconds(t0), navmesh.navigableArea());
  }
  std::printf("| peak memory | %.0f MiB this process | %.0f MiB assimp parser process |\n", peakMiB(RUSAGE_SELF),
              peakMiB(RUSAGE_CHILDREN));
  return 0;
}

// Runs this program again with `args` and waits (fresh process: its own peak memory).
int runSelf(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    std::string self = fs::read_symlink("/proc/self/exe").string();
    argv.push_back(self.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(self.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t triangles = 1000000, semantic = 250000;
  fs::path dir = fs::temp_directory_path() / "tango_scan_import_bench";
  std::string mode;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--triangles" && i + 1 < argc) triangles = std::stoul(argv[++i]);
    else if (a == "--semantic-triangles" && i + 1 < argc) semantic = std::stoul(argv[++i]);
    else if (a == "--dir" && i + 1 < argc) dir = argv[++i];
    else if (a == "write" || a == "import" || a == "import-only") mode = a;
    else {
      std::fprintf(stderr, "usage: %s [--triangles N] [--semantic-triangles N] [--dir DIR]\n", argv[0]);
      return 2;
    }
  }
  try {
    if (mode == "write") return writeScene(dir, triangles, semantic);
    if (mode == "import") return importScene(dir, true);
    if (mode == "import-only") return importScene(dir, false);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  fs::create_directories(dir);
  std::printf("| step | time | notes |\n|---|---|---|\n");
  std::fflush(stdout);
  const std::vector<std::string> where{"--dir", dir.string(), "--triangles", std::to_string(triangles),
                                       "--semantic-triangles", std::to_string(semantic)};
  auto with = [&](const char* m) {
    std::vector<std::string> a = where;
    a.push_back(m);
    return a;
  };
  if (runSelf(with("write")) != 0 || runSelf(with("import-only")) != 0 || runSelf(with("import")) != 0) return 1;
  fs::remove_all(dir);
  return 0;
}
