#pragma once
// What a stopped or failed run may leave in its directory: complete files only.
#include <algorithm>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "support/scene_run.hpp"

namespace bsph::test {

// The snapshots particles.pvd lists, in its order.
inline std::vector<std::string> listed_snapshots(const std::filesystem::path& dir) {
  std::vector<std::string> files;
  const std::string pvd = read_text((dir / "particles.pvd").string());
  const std::regex file_attr("file=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), file_attr); it != std::sregex_iterator(); ++it)
    files.push_back((*it)[1].str());
  return files;
}

// The first file that is not whole (a temporary, a VTK file without its closing tag, a
// summary.json cut short, a snapshot the .pvd lists but that is missing or cut), or "".
inline std::string first_broken_file(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  auto whole_vtk = [](const fs::path& f) {
    const std::string text = read_text(f.string());
    return text.size() > 12 && text.ends_with("</VTKFile>\n");
  };
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp.") != std::string::npos) return name;
    if ((e.path().extension() == ".vtp" || e.path().extension() == ".pvd") && !whole_vtk(e.path())) return name;
    if (name == "summary.json" && !read_text(e.path().string()).ends_with("}\n")) return name;
  }
  if (fs::exists(dir / "particles.pvd"))
    for (const auto& f : listed_snapshots(dir))
      if (!fs::exists(dir / f) || !whole_vtk(dir / f)) return f;
  return "";
}

// What differs between two run directories, "" when nothing: the files each holds (the
// checkpoint aside), every file's bytes, and summary.json's keys and values but for the run's
// own cost (wall and CPU seconds, rate, memory) and restarted_from.
inline std::string run_differences(const std::filesystem::path& a, const std::filesystem::path& b) {
  namespace fs = std::filesystem;
  auto files = [](const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      const std::string rel = fs::relative(e.path(), dir).string();
      if (e.is_regular_file() && !rel.starts_with("checkpoint/")) out.push_back(rel);
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  const auto fa = files(a), fb = files(b);
  if (fa != fb) return "the directories hold different files";
  std::string diff;
  for (const auto& f : fa) {
    if (f == "summary.json") {
      auto clean = [](nlohmann::json j) {
        for (const char* k : {"wall_s", "cpu_s", "particle_updates_per_s", "peak_memory_mib", "restarted_from", "provenance"}) j.erase(k);
        return j;
      };
      const auto ja = clean(nlohmann::json::parse(read_text((a / f).string())));
      const auto jb = clean(nlohmann::json::parse(read_text((b / f).string())));
      if (ja != jb) diff += " summary.json (" + nlohmann::json::diff(ja, jb).dump() + ")";
    } else if (read_text((a / f).string()) != read_text((b / f).string())) {
      diff += " " + f;
    }
  }
  return diff;
}

}  // namespace bsph::test
