// Scene fuzzing: every scene of the corpus (tests/io/scene_fuzz.hpp, mutations of shipped
// cases that break them for certain) and every bad --set value is refused with its place
// named (file:line:column, or the --set option), never accepted, never a crash; and through
// the command line, exit code 2 with no output directory left behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "io/scene_fuzz.hpp"
#include "io/scene_parser.hpp"
#include "support/command.hpp"
#include "support/scene_run.hpp"
#include "support/temp_dir.hpp"

namespace bsph {
namespace {

const std::vector<std::string> bases = {"cases/sod_1d.toml",
                                        "cases/sod_2d.toml",
                                        "cases/planar/unprotected_1d.toml",
                                        "cases/explosives/detonation_slab_1d.toml",
                                        "cases/materials/air_polystyrene_tube.toml",
                                        "cases/stability/leblanc.toml",
                                        "cases/explosives/free_air_hemisphere.toml"};

// The first issue's place: "FILE:LINE:COLUMN: key: message", or "--set ...: key: message".
// Returns "" when it is there, else what was printed.
std::string unlocated(const SceneError& e, const std::string& file) {
  const std::string first = e.issues().front().str();
  if (first.rfind("--set ", 0) == 0) return "";
  if (first.rfind(file + ":", 0) == 0 && std::regex_search(first.substr(file.size()), std::regex(R"(^:[0-9]+:[0-9]+: )")))
    return "";
  return first;
}

int exit_code_of(const std::string& args) { return test::run_command(std::string(BLASTSPH_BINARY) + " " + args).code; }

TEST(SceneFuzz, EveryBrokenSceneIsRefusedWithItsPlace) {
  test::TempDir dir("fuzz");
  std::size_t scenes = 0, through_cli = 0;
  for (const auto& base : bases) {
    const std::string path = test::source_path(base);
    for (const auto& b : test::broken_scenes(test::read_text(path))) {
      ++scenes;
      try {
        parse_scene_text(b.text, path, {});
        ADD_FAILURE() << base << ": accepted after " << b.what;
        continue;
      } catch (const SceneError& e) {
        // An empty file has no line to point at: its issues name the file.
        if (b.what != "empty file") {
          EXPECT_EQ(unlocated(e, path), "") << base << ", " << b.what;
        }
      }
      // One in twenty through the command line as a user runs it.
      if (scenes % 20 != 0) continue;
      const auto file = dir / ("s" + std::to_string(scenes) + ".toml");
      std::ofstream(file, std::ios::binary) << b.text;
      const auto out = dir / ("out" + std::to_string(scenes));
      EXPECT_EQ(exit_code_of("run " + file.string() + " --out " + out.string()), 2) << base << ", " << b.what;
      EXPECT_FALSE(std::filesystem::exists(out)) << base << ", " << b.what;
      ++through_cli;
    }
  }
  RecordProperty("scenes", std::to_string(scenes));
  EXPECT_GE(scenes, 300u);
  EXPECT_GE(through_cli, 15u);
}

TEST(SceneFuzz, EveryBrokenOverrideIsRefusedAndNamed) {
  const std::string path = test::source_path("cases/sod_1d.toml");
  const std::string text = test::read_text(path);
  const auto overrides = test::broken_overrides({"scene.end_time", "scene.dimension", "resolution.spacing",
                                                 "kernel.eta", "viscosity.alpha", "material[0].gamma",
                                                 "region[0].density", "region[1].pressure", "output.interval"});
  test::TempDir dir("fuzz");
  std::size_t n = 0;
  for (const auto& o : overrides) {
    ++n;
    try {
      parse_scene_text(text, path, {o});
      ADD_FAILURE() << "accepted: --set " << o;
      continue;
    } catch (const SceneError& e) {
      const std::string first = e.issues().front().str();
      // Named by the option itself; a bad value the file's key then refuses may also point
      // at the key's line in the file.
      EXPECT_TRUE(first.rfind("--set ", 0) == 0 || unlocated(e, path).empty()) << o << " -> " << first;
    }
    if (n % 10 != 0) continue;
    const auto out = dir / ("out" + std::to_string(n));
    // Through the shell: the value quoted as a user would.
    std::string quoted;
    for (char c : o) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    EXPECT_EQ(exit_code_of("run " + path + " --out " + out.string() + " --set '" + quoted + "'"), 2) << o;
    EXPECT_FALSE(std::filesystem::exists(out)) << o;
  }
  EXPECT_GE(n, 100u);
}

// The check itself can fail: a scene the mutations leave valid, or a message without its
// place, is caught by the assertions above.
TEST(SceneFuzz, TheChecksFireOnAValidSceneAndAnUnlocatedMessage) {
  const std::string path = test::source_path("cases/sod_1d.toml");
  EXPECT_NO_THROW(parse_scene_text(test::read_text(path), path, {}));  // would be "accepted"
  const SceneError unplaced({{path, "scene", "missing"}});
  EXPECT_NE(unlocated(unplaced, path), "");
  const SceneError placed({{path + ":3:1", "scene", "missing"}});
  EXPECT_EQ(unlocated(placed, path), "");
}

}  // namespace
}  // namespace bsph
