#pragma once
// Progress of a run on stderr: a one-line bar redrawn in place on a terminal (simulated time,
// step, dt and the binding limit, ETA), fitted to the terminal's width at every redraw, and a
// plain log line every few seconds otherwise, so logs of batch jobs stay readable.
#include <chrono>
#include <cstdio>
#include <string>

#include "diagnostics/run_observer.hpp"

namespace bsph {

// The redrawn line, at most columns - 1 characters (the last column would wrap on some
// terminals): the bar narrows from 24 to 10 cells, then the statistics are cut at the right.
std::string progress_line(double fraction, const std::string& stats, int columns);

// The width of the terminal on stderr (80 when it does not say).
int terminal_columns();

template <int D>
class ProgressReporter final : public RunObserver<D> {
 public:
  ProgressReporter(double end_time, bool enabled, double log_interval_s = 5.0);
  void on_start(const Particles<D>& P, const StepInfo& info) override;
  void on_step(const Particles<D>& P, const StepInfo& info) override;
  void on_failure(const Particles<D>& P, const StepInfo& info, const RunFailure& f) override;
  void on_finish(const Particles<D>& P, const StepInfo& info) override;

 private:
  void draw(const StepInfo& info, bool final);
  double end_;
  bool enabled_, tty_;
  double log_interval_;
  std::chrono::steady_clock::time_point start_, last_;
  bool drawn_ = false;
};

extern template class ProgressReporter<1>;
extern template class ProgressReporter<2>;

}  // namespace bsph
