#pragma once
// A run's checkpoint: one file, DIR/checkpoint/state.bin, written atomically (the previous
// one stays until the new one is whole). It holds which build wrote it, the resolved scene,
// where the run stood, and the state every piece saved (sph/state_archive.hpp), and ends
// with a hash of all before it, checked before any of it is used. A restart
// continues only in the same build and scene unless forced: another build may round
// differently, another scene may not fit the state (docs/output.md, "Checkpoints and restart").
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace bsph {

// A checkpoint that cannot be used: missing, not one, cut short, another build or scene.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CheckpointHeader {
  std::string build;   // build_id() of the program that wrote it
  std::string scene;   // the resolved scene, as scene.resolved.toml holds it
  std::string source;  // the scene file it came from
  int dimension = 0;
  double time = 0.0;  // where the run stood: the end of this step
  long step = 0;
};

struct Checkpoint {
  std::filesystem::path file;
  CheckpointHeader header;
  std::string state;
};

std::filesystem::path checkpoint_file(const std::filesystem::path& run_dir);

// This program's identity: a hash of its own executable, so that a rebuild from changed
// sources (or with other flags) counts as another build.
const std::string& build_id();

void write_checkpoint(const std::filesystem::path& run_dir, const CheckpointHeader& header, std::string_view state);
Checkpoint read_checkpoint(const std::filesystem::path& run_dir);

// Throws CheckpointError unless the checkpoint was written by this build for this resolved
// scene (the "# From:" line aside: the same scene may be named by another path).
void check_checkpoint_matches(const Checkpoint& c, std::string_view resolved_scene);

}  // namespace bsph
