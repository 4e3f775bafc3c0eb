#pragma once
// What the driver (sim/driver.hpp) tells the pieces that watch a run (writers, probes,
// recorders, progress): they see the particles read-only at the moments they care about and
// never steer the run. At the end each tells its part of the run's results: its keys of
// summary.json, its lines of the console report, and the files it wants written into the
// run directory (io/run_directory.cpp writes them, atomically).
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "sph/particle_fault.hpp"
#include "sph/particles.hpp"
#include "sph/state_archive.hpp"
#include "sph/timestep.hpp"

namespace bsph {

struct EvalReport;    // sph/eval_context.hpp
struct TimeBinStats;  // sph/individual_steps.hpp

struct StepInfo {
  double time = 0.0;
  long step = 0;
  double dt = 0.0;        // the step taken (shortened to land on output and end times)
  double dt_limit = 0.0;  // the step the limits allowed
  DtLimit limit = DtLimit::Cfl;
  std::uint64_t particle_updates = 0;  // sum over steps of particles advanced
  const EvalReport* eval = nullptr;    // the last evaluation
  const TimeBinStats* bins = nullptr;  // with individual time steps only
  int stopped_by = 0;                  // the signal that stopped the run early (sim/stop_request.hpp), else 0
};

// A run that cannot go on: a fault at one particle, at a time and step.
struct RunFailure {
  ParticleFault fault;
  double time;
  long step;
};

// A file an observer wants in the run directory: its name there and its content.
struct OutputFile {
  std::string name;
  std::string content;
};

template <int D>
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_start(const Particles<D>&, const StepInfo&) {}
  virtual void on_step(const Particles<D>&, const StepInfo&) {}
  // At t = 0, at every output time and at the end time (or where a signal stopped the run).
  virtual void on_snapshot(const Particles<D>&, const StepInfo&) {}
  virtual void on_failure(const Particles<D>&, const StepInfo&, const RunFailure&) {}
  // At the end time, or where a signal stopped the run (info.stopped_by says which).
  virtual void on_finish(const Particles<D>&, const StepInfo&) {}

  // After the run (completed or failed): its keys of summary.json and lines of the report.
  virtual void summarize(nlohmann::json& /*summary*/, std::vector<std::string>& /*report*/) const {}
  virtual std::vector<OutputFile> files() const { return {}; }
  // For a checkpoint, both ways (sph/state_archive.hpp): everything it gathered so far, so
  // that a restarted run's summary and files equal an uninterrupted one's.
  virtual void persist(StateArchive&) {}
};

}  // namespace bsph
