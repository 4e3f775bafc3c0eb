#pragma once
// All or nothing: every output is written under a temporary name beside its final one and
// renamed into place only when all of them are complete, so a failure (or a kill) never
// leaves a half-written walls.txt that the solver would read.
#include <filesystem>
#include <string_view>
#include <vector>

namespace bsph::geom {

class StagedOutput {
 public:
  StagedOutput() = default;
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;
  ~StagedOutput();  // removes every temporary not committed

  // The temporary path to write `final` to.
  std::filesystem::path stage(const std::filesystem::path& final);
  void write_text(const std::filesystem::path& final, std::string_view text);
  void commit();  // rename(2) each temporary over its final name

 private:
  struct Item {
    std::filesystem::path temp, final;
  };
  std::vector<Item> items_;
  bool done_ = false;
};

}  // namespace bsph::geom
