#pragma once
// A run that writes its output directory: scene.resolved.toml, the particle series
// (particles.pvd + .vtp), and summary.json at the end (see docs/output.md).
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/checkpoint_file.hpp"
#include "sim/scene.hpp"

namespace bsph {

struct RunOptions {
  std::filesystem::path out;
  int threads = 0;         // 0: OpenMP's default
  bool overwrite = false;  // replace an earlier run's files in `out`
  bool progress = true;
  // Continue the run in `out` from this checkpoint (read_checkpoint(out)) instead of starting
  // it; `force`: even when another build wrote it or the scene changed.
  const Checkpoint* restart = nullptr;
  bool force = false;
  std::string command_line = "";  // for summary.json's provenance (io/provenance.hpp)
};

// The directory cannot be used (exists as a file, holds an earlier run without --overwrite).
class OutputDirError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A signal stopped the run after a whole step (sim/stop_request.hpp); its files are written.
class StoppedRun : public std::runtime_error {
 public:
  StoppedRun(int signal, double time, long step, std::filesystem::path checkpoint)
      : std::runtime_error("stopped by a signal"), signal(signal), time(time), step(step), checkpoint(std::move(checkpoint)) {}
  int signal;
  double time;
  long step;
  std::filesystem::path checkpoint;  // where its state was saved (empty: it could not be)
};

// Checks that `out` may receive a run, before anything is created.
void check_output_dir(const std::filesystem::path& out, bool overwrite);

// Removes an earlier run's files from `dir` (only those, never anything else there).
void remove_earlier_run(const std::filesystem::path& dir);

// Runs the scene (or continues it from opt.restart; a checkpoint that does not fit throws
// CheckpointError before anything is written) and returns the summary (also in out/summary.json); `report`, if given,
// receives the lines of the console report the run's pieces wrote. A run that goes unstable
// throws UnstableRun after writing its summary (status "failed") and a snapshot of the
// failing state with the faulty particle flagged (out/failure.vtp); one that a signal stops
// throws StoppedRun after writing a snapshot of the state it reached and its summary (status
// "interrupted").
nlohmann::json run_scene(const Scene& scene, const RunOptions& opt, std::vector<std::string>* report = nullptr);

}  // namespace bsph
