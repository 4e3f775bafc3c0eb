#include "io/study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "io/atomic_file.hpp"
#include "io/run_directory.hpp"
#include "io/scene_parser.hpp"
#include "sim/driver.hpp"

namespace bsph {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::vector<std::string> error_names = {"density", "velocity", "pressure", "internal_energy"};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string spacing_tag(double dx) { return fmt::format("dx_{:.6g}", dx); }

std::string csv_cell(const json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) return fmt::format("{:.6g}", v.get<double>());
  return v.dump();
}

}  // namespace

StudyVariant parse_variant(const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos || colon == 0)
    throw std::invalid_argument("--variant " + text + ": expected name:key=value[,key=value...]");
  StudyVariant v{text.substr(0, colon), {}};
  std::string cur;
  int depth = 0;
  for (char c : text.substr(colon + 1)) {
    if (c == '[') ++depth;
    if (c == ']') --depth;
    if (c == ',' && depth == 0) {
      if (!cur.empty()) v.overrides.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) v.overrides.push_back(cur);
  if (v.overrides.empty()) throw std::invalid_argument("--variant " + text + ": no key=value after the name");
  return v;
}

StudyResult run_study(const StudyOptions& opt) {
  std::vector<StudyVariant> variants = opt.variants;
  if (variants.empty()) variants.push_back({"base", {}});
  // Validate all scenes first: a typo in the last variant must not surface after an hour.
  struct Job {
    const StudyVariant* variant;
    double dx;
    Scene scene;
  };
  std::vector<Job> jobs;
  for (const auto& v : variants)
    for (double dx : opt.resolutions) {
      std::vector<std::string> o = opt.overrides;
      o.insert(o.end(), v.overrides.begin(), v.overrides.end());
      o.push_back(fmt::format("resolution.spacing={:.17g}", dx));
      jobs.push_back({&v, dx, parse_scene_file(opt.scene_path, o)});
    }
  check_output_dir(opt.out, opt.overwrite);
  for (const auto& j : jobs) check_output_dir(opt.out / j.variant->name / spacing_tag(j.dx), opt.overwrite);
  fs::create_directories(opt.out);

  StudyResult res;
  std::map<std::string, json> previous;  // per variant: the last row, for the observed order
  std::optional<StoppedRun> stopped;      // a signal stopped a run: study.csv keeps the rows so far
  for (std::size_t k = 0; k < jobs.size() && !stopped; ++k) {
    const Job& j = jobs[k];
    const fs::path dir = opt.out / j.variant->name / spacing_tag(j.dx);
    spdlog::info("study [{}/{}] variant {}, spacing {:g} m -> {}", k + 1, jobs.size(), j.variant->name, j.dx,
                 dir.string());
    std::vector<double> walls, cpus;
    json summary;
    std::string status = "completed";
    for (int r = 0; r < opt.repeats; ++r) {
      try {
        RunOptions run{dir, opt.threads, true, opt.progress};
        run.command_line = opt.command_line;
        summary = run_scene(j.scene, run);
      } catch (const UnstableRun& e) {
        status = "failed";
        spdlog::warn("study: variant {}, spacing {:g}: the run went unstable: {}", j.variant->name, j.dx,
                     e.failure.fault.detail);
        break;
      } catch (const StoppedRun& e) {
        status = "interrupted";
        stopped = e;
        break;
      }
      walls.push_back(summary["wall_s"].get<double>());
      cpus.push_back(summary["cpu_s"].get<double>());
    }
    json row;
    row["variant"] = j.variant->name;
    row["spacing_m"] = j.dx;
    row["status"] = status;
    if (status == "completed") {
      const double wall = median(walls);
      row["particles"] = summary["particles"];
      row["steps"] = summary["steps"];
      row["wall_s"] = wall;
      row["cpu_s"] = median(cpus);
      row["particle_updates_per_s"] = summary["particle_updates"].get<double>() / wall;
      for (const auto& e : error_names) {
        const bool has = summary.contains("errors") && summary["errors"]["L1"].contains(e);
        row["L1_" + e] = has ? summary["errors"]["L1"][e] : json(nullptr);
        const auto& prev = previous[j.variant->name];
        if (has && !prev.is_null() && !prev["L1_" + e].is_null() && prev["spacing_m"].get<double>() != j.dx) {
          const double e0 = prev["L1_" + e].get<double>(), e1 = row["L1_" + e].get<double>();
          row["order_" + e] = std::log(e0 / e1) / std::log(prev["spacing_m"].get<double>() / j.dx);
        } else {
          row["order_" + e] = nullptr;
        }
      }
      previous[j.variant->name] = row;
    } else {
      res.all_completed = false;
    }
    res.rows.push_back(row);
  }

  // study.csv
  std::vector<std::string> cols = {"variant", "spacing_m", "status", "particles", "steps", "wall_s", "cpu_s",
                                   "particle_updates_per_s"};
  for (const auto& e : error_names) cols.push_back("L1_" + e);
  for (const auto& e : error_names) cols.push_back("order_" + e);
  std::string csv;
  for (std::size_t c = 0; c < cols.size(); ++c) csv += (c ? "," : "") + cols[c];
  csv += "\n";
  for (const auto& row : res.rows) {
    for (std::size_t c = 0; c < cols.size(); ++c) csv += (c ? "," : "") + (row.contains(cols[c]) ? csv_cell(row[cols[c]]) : "");
    csv += "\n";
  }
  write_file_atomic(opt.out / "study.csv", csv);
  if (stopped) throw *stopped;

  // study.png, drawn by the matplotlib script (the solver itself has no plotting library).
  if (!opt.plot_script.empty() && fs::exists(opt.plot_script)) {
    const std::string cmd = fmt::format("/usr/bin/python3 '{}' '{}' --png '{}' > '{}' 2>&1", opt.plot_script,
                                        (opt.out / "study.csv").string(), (opt.out / "study.png").string(),
                                        (opt.out / "study_plot.log").string());
    res.plotted = std::system(cmd.c_str()) == 0 && fs::exists(opt.out / "study.png");
    res.plot_message = res.plotted ? (opt.out / "study.png").string()
                                   : "plotting failed; see " + (opt.out / "study_plot.log").string();
    if (res.plotted) fs::remove(opt.out / "study_plot.log");
  } else {
    res.plot_message = "no plot: script " + opt.plot_script + " not found";
  }
  return res;
}

std::string study_table(const StudyResult& r) {
  std::string out = fmt::format("{:<12} {:>10} {:>9} {:>7} {:>9} {:>10} {:>11} {:>11} {:>11} {:>11} {:>6}\n", "variant",
                                "spacing", "particles", "steps", "wall_s", "updates/s", "L1 rho", "L1 v", "L1 p",
                                "L1 u", "order");
  for (const auto& row : r.rows) {
    if (row["status"] != "completed") {
      out += fmt::format("{:<12} {:>10.4g}   {}\n", row["variant"].get<std::string>(), row["spacing_m"].get<double>(),
                         row["status"].get<std::string>());
      continue;
    }
    auto cell = [&](const char* k) { return row[k].is_null() ? std::string("-") : fmt::format("{:.3e}", row[k].get<double>()); };
    out += fmt::format("{:<12} {:>10.4g} {:>9} {:>7} {:>9.3g} {:>10.3g} {:>11} {:>11} {:>11} {:>11} {:>6}\n",
                       row["variant"].get<std::string>(), row["spacing_m"].get<double>(), row["particles"].get<long>(),
                       row["steps"].get<long>(), row["wall_s"].get<double>(), row["particle_updates_per_s"].get<double>(),
                       cell("L1_density"), cell("L1_velocity"), cell("L1_pressure"), cell("L1_internal_energy"),
                       row["order_density"].is_null() ? std::string("-")
                                                      : fmt::format("{:.2f}", row["order_density"].get<double>()));
  }
  return out;
}

}  // namespace bsph
