// The stability guard: a run that goes wrong stops with exit code 3, names the particle,
// quantity, neighbours' range, step and time, writes failure.vtp with the particle flagged,
// and leaves every earlier snapshot intact and listed.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "support/temp_dir.hpp"

namespace bsph {
namespace {

struct Result {
  int code;
  std::string output;
};

Result run(const std::string& args) {
  const std::string cmd = std::string(BLASTSPH_BINARY) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every file the .pvd lists exists and is a complete VTK XML file.
void expect_series_intact(const std::filesystem::path& dir, std::size_t at_least) {
  const std::string pvd = slurp(dir / "particles.pvd");
  ASSERT_NE(pvd.find("</VTKFile>"), std::string::npos);
  const std::regex entry("file=\"([^\"]+)\"");
  std::size_t count = 0;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), entry); it != std::sregex_iterator(); ++it) {
    const std::string vtp = slurp(dir / (*it)[1].str());
    EXPECT_NE(vtp.find("</VTKFile>"), std::string::npos) << (*it)[1];
    ++count;
  }
  EXPECT_GE(count, at_least);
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
                     out.string() + " --quiet --variant cubic:kernel.type=cubic_spline,kernel.eta=1.2"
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
