#include "io/obstacle_loader.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fcntl.h>
#include <vector>

#include <fmt/format.h>

#include "io/atomic_file.hpp"
#include "io/scene_error.hpp"
#include "io/wall_file_reader.hpp"

extern char** environ;

namespace bsph {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const Scene& scene, const std::string& key, const std::string& message) {
  throw SceneError({SceneIssue{fmt::format("{}:{}", scene.source, scene.obstacles.line), "obstacles." + key, message}});
}

// Runs argv[0] with its output going to `log`; returns the exit status (-1: not started).
int run_logged(const std::vector<std::string>& args, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

bool same(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max({1.0, std::abs(a), std::abs(b)}); }

}  // namespace

ScratchDir::ScratchDir() {
  std::string name = (fs::temp_directory_path() / "blastsph-XXXXXX").string();
  if (!mkdtemp(name.data())) throw std::runtime_error("cannot make a scratch directory under " + fs::temp_directory_path().string());
  path = name;
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  fs::remove_all(path, ec);
}

std::string geometry_tool_path() {
  if (const char* env = std::getenv("BLASTSPH_GEOMETRY"); env && *env) return env;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path sibling = self.parent_path() / "blastsph-geometry";
    if (fs::is_regular_file(sibling, ec)) return sibling.string();
  }
  return BLASTSPH_GEOMETRY_TOOL;
}

WallGeometry load_obstacles(const Scene& scene, const fs::path& dir) {
  const ObstaclesSpec& o = scene.obstacles;
  fs::path walls = o.walls;
  if (!o.geometry.empty()) {
    const std::string tool = geometry_tool_path();
    fs::create_directories(dir);
    const auto& lo = scene.domain.min;
    const auto& hi = scene.domain.max;
    const bool periodic = scene.domain.faces[1][0] == FaceKind::Periodic;
    const std::vector<std::string> args{tool, o.geometry, "--out", dir.string(), "--overwrite", "--quiet",
                                        "--spacing", fmt::format("{:.17g}", scene.spacing),
                                        "--domain", fmt::format("{:.17g}", lo[0]), fmt::format("{:.17g}", lo[1]),
                                        fmt::format("{:.17g}", hi[0]), fmt::format("{:.17g}", hi[1]),
                                        periodic ? "--periodic-y" : "--no-periodic-y",
                                        "--layers", std::to_string(o.layers),
                                        "--max-particles", fmt::format("{:.17g}", scene.max_particles)};
    const fs::path log = dir / "geometry.log";
    const int status = run_logged(args, log);
    if (status == -1) fail(scene, "geometry", fmt::format("could not run the geometry tool {} (set BLASTSPH_GEOMETRY to its path)", tool));
    if (status != 0)
      fail(scene, "geometry", fmt::format("blastsph-geometry rejected {} (exit code {}):\n{}", o.geometry, status, read_file(log)));
    walls = dir / "walls.txt";
  }
  WallGeometry g;
  try {
    g = read_wall_file(walls);
  } catch (const WallFileError& e) {
    fail(scene, o.geometry.empty() ? "walls" : "geometry", e.what());
  }
  // What the tool made must be for this lattice: the mask removes its cells.
  const std::string key = o.geometry.empty() ? "walls" : "geometry";
  if (!same(g.spacing, scene.spacing))
    fail(scene, key, fmt::format("{} was made for spacing {} m, the scene's is {} m", g.source, g.spacing, scene.spacing));
  for (int d = 0; d < 2; ++d)
    if (!same(g.domain_lo[d], scene.domain.min[d]) || !same(g.domain_hi[d], scene.domain.max[d]))
      fail(scene, key, fmt::format("{} was made for the domain ({}, {}) .. ({}, {}), not the scene's", g.source,
                                   g.domain_lo[0], g.domain_lo[1], g.domain_hi[0], g.domain_hi[1]));
  for (int d = 0; d < 2; ++d) {
    const long cells = std::max(1L, std::lround((scene.domain.max[d] - scene.domain.min[d]) / scene.spacing));
    if (g.cells[d] != cells)
      fail(scene, key, fmt::format("{}'s mask has {} cells along axis {}, the scene's lattice {}", g.source, g.cells[d], d, cells));
  }
  if (g.periodic_y != (scene.domain.faces[1][0] == FaceKind::Periodic))
    fail(scene, key, fmt::format("{} has periodic_y = {}, unlike the scene's y faces", g.source, g.periodic_y ? 1 : 0));
  return g;
}

}  // namespace bsph
