// The stability guard: a run that goes wrong stops with exit code 3, names the particle,
// quantity, neighbours' range, step and time, writes failure.vtp with the particle flagged,
// and leaves every earlier snapshot intact and listed.
#include <gtest/gtest.h>

#include <sstream>

#include <nlohmann/json.hpp>

#include "support/command.hpp"
#include "support/run_files.hpp"
#include "support/temp_dir.hpp"

namespace bsph {
namespace {

test::CommandResult run(const std::string& args) { return test::run_command(std::string(BLASTSPH_BINARY) + " " + args); }

std::string slurp(const std::filesystem::path& p) { return test::read_text(p.string()); }

// Every file the .pvd lists exists and is a complete VTK XML file, and nothing is cut.
void expect_series_intact(const std::filesystem::path& dir, std::size_t at_least) {
  EXPECT_EQ(test::first_broken_file(dir), "");
  EXPECT_GE(test::listed_snapshots(dir).size(), at_least);
}

// The strong blast of Toro's test 3 with every safeguard removed (no dissipation, CFL 1,
// no energy or density limits): particles interpenetrate and the h solve breaks down (or
// an internal energy goes negative). Snapshots every 0.5 ms: the leapfrog fails in step 29 at
// t = 1.65 ms, after four of them (the predictor-corrector after 14).
TEST(Guard, UnstableRunStopsWithExitCodeThreeAndKeepsEarlierOutput) {
  test::TempDir dir("guard");
  const auto out = dir / "run";
  const auto r = run("run " + test::source_path("cases/stability/toro_3.toml") + " --out " + out.string() +
                     " --quiet --set time.cfl=1 --set time.accel=1 --set time.energy_change=0"
                     " --set time.density_change=0 --set viscosity.alpha=0 --set conductivity.kappa=0"
                     " --set viscosity.switch=none --set conductivity.switch=none --set output.interval=0.0005");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("the run went unstable: particle id"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("neighbours within 2h have rho"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("during step"), std::string::npos) << r.output;
  expect_series_intact(out, 3);
  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_FALSE(summary["failure"]["quantity"].get<std::string>().empty());
  const std::string failure = slurp(out / "failure.vtp");
  EXPECT_NE(failure.find("Name=\"fault\""), std::string::npos);
}

// dt collapse: with the threshold set just below 1, the first step shorter than the first
// one trips the guard, naming the time-step limit and the particle that set it.
TEST(Guard, TimeStepCollapseIsReported) {
  test::TempDir dir("guard");
  const auto out = dir / "run";
  const auto r = run("run " + test::source_path("cases/sod_1d.toml") + " --out " + out.string() +
                     " --quiet --set time.dt_collapse=0.999 --set resolution.spacing=0.01");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("time step: dt collapsed to"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("limit binds at this particle"), std::string::npos) << r.output;
  expect_series_intact(out, 1);
}

TEST(Study, WritesTheTableAndThePlot) {
  test::TempDir dir("study");
  const auto out = dir / "study";
  const auto r = run("study " + test::source_path("cases/sod_1d.toml") + " --resolutions 0.02,0.01 --out " +
                     out.string() + " --variant cubic:kernel.type=cubic_spline,kernel.eta=1.2"
                     " --variant wendland:kernel.type=wendland_c6");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string csv = slurp(out / "study.csv");
  std::istringstream lines(csv);
  std::string header, line;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("variant,spacing_m,status,particles,steps,wall_s,cpu_s,particle_updates_per_s,L1_density", 0), 0u)
      << header;
  std::vector<std::string> rows;
  while (std::getline(lines, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 4u) << csv;
  EXPECT_EQ(rows[0].rfind("cubic,0.02,completed,50,", 0), 0u) << rows[0];
  EXPECT_EQ(rows[3].rfind("wendland,0.01,completed,100,", 0), 0u) << rows[3];
  EXPECT_GT(std::filesystem::file_size(out / "study.png"), 10000u);
  EXPECT_TRUE(std::filesystem::exists(out / "wendland" / "dx_0.01" / "summary.json"));
  EXPECT_NE(r.output.find("L1 rho"), std::string::npos) << r.output;  // the table is printed
}

}  // namespace
}  // namespace bsph
