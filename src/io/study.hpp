#pragma once
// Error against run time: one scene at several resolutions and in several variants (each a
// set of overrides), every run a full run directory, then DIR/study.csv and DIR/study.png.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace bsph {

struct StudyVariant {
  std::string name;
  std::vector<std::string> overrides;  // key=value
};

struct StudyOptions {
  std::string scene_path;
  std::vector<double> resolutions;     // spacings, m
  std::vector<std::string> overrides;  // applied to every run
  std::vector<StudyVariant> variants;  // none: one variant "base"
  std::filesystem::path out;
  int threads = 0;
  int repeats = 1;  // runs per point; wall and CPU seconds are the medians
  bool overwrite = false;
  bool progress = true;
  std::string plot_script;  // paraview/study_plot.py
  std::string command_line = "";  // the study's, in each run's provenance
};

// Parses "name:key=value,key=value" (commas inside [...] belong to the value).
StudyVariant parse_variant(const std::string& text);

struct StudyResult {
  std::vector<nlohmann::json> rows;
  bool all_completed = true;
  bool plotted = false;
  std::string plot_message;
};

// Validates every (variant, resolution) scene before running any; throws SceneError.
StudyResult run_study(const StudyOptions& opt);

// The table as text, for the terminal.
std::string study_table(const StudyResult& r);

}  // namespace bsph
