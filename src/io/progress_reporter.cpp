#include "io/progress_reporter.hpp"

#include <algorithm>
#include <string>

#include <fmt/format.h>
#include <sys/ioctl.h>
#include <unistd.h>

namespace bsph {
namespace {

std::string clock_text(double s) {
  if (!(s >= 0.0) || s > 1e7) return "--:--";
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600) return fmt::format("{}:{:02d}:{:02d}", t / 3600, (t / 60) % 60, t % 60);
  return fmt::format("{:02d}:{:02d}", t / 60, t % 60);
}

const char* limit_name(DtLimit l) { return dt_limit_names[static_cast<int>(l)]; }

}  // namespace

std::string progress_line(double fraction, const std::string& stats, int columns) {
  const int room = std::max(columns - 1, 1);
  const int fixed = 2 + 4 + 2;  // the brackets, "100%", two spaces
  const int bar = std::clamp(room - fixed - static_cast<int>(stats.size()), 10, 24);
  const int filled = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * bar);
  std::string line = fmt::format("[{}{}] {:3.0f}%  {}", std::string(filled, '#'), std::string(bar - filled, '.'),
                                 100.0 * std::clamp(fraction, 0.0, 1.0), stats);
  if (static_cast<int>(line.size()) > room) line.resize(room);
  return line;
}

int terminal_columns() {
  winsize w{};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 0) return w.ws_col;
  return 80;
}

template <int D>
ProgressReporter<D>::ProgressReporter(double end_time, bool enabled, double log_interval_s)
    : end_(end_time), enabled_(enabled), tty_(::isatty(STDERR_FILENO) == 1), log_interval_(log_interval_s) {}

template <int D>
void ProgressReporter<D>::on_start(const Particles<D>&, const StepInfo&) {
  start_ = last_ = std::chrono::steady_clock::now();
}

template <int D>
void ProgressReporter<D>::on_step(const Particles<D>&, const StepInfo& info) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < (tty_ ? 0.1 : log_interval_)) return;
  last_ = now;
  draw(info, false);
}

template <int D>
void ProgressReporter<D>::draw(const StepInfo& info, bool final) {
  const double frac = end_ > 0.0 ? std::min(1.0, info.time / end_) : 1.0;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = frac > 0.0 ? elapsed * (1.0 - frac) / frac : -1.0;
  // Most telling first: a narrow terminal cuts the line at the right.
  const std::string stats = fmt::format("t = {:.4e} / {:.4e} s  ETA {}  step {}  dt {:.3e} s ({})  elapsed {}",
                                        info.time, end_, final ? "00:00" : clock_text(eta), info.step, info.dt,
                                        limit_name(info.limit), clock_text(elapsed));
  if (tty_) {
    // Read at every redraw: the user may resize the window during a run.
    fmt::print(stderr, "\r{}\x1b[K", progress_line(frac, stats, terminal_columns()));
    if (final) fmt::print(stderr, "\n");
    drawn_ = true;
  } else {
    fmt::print(stderr, "progress {:5.1f}%  {}\n", 100.0 * frac, stats);
  }
  std::fflush(stderr);
}

template <int D>
void ProgressReporter<D>::on_failure(const Particles<D>&, const StepInfo&, const RunFailure&) {
  if (enabled_ && tty_ && drawn_) fmt::print(stderr, "\n");
}

template <int D>
void ProgressReporter<D>::on_finish(const Particles<D>&, const StepInfo& info) {
  if (enabled_) draw(info, true);
}

template class ProgressReporter<1>;
template class ProgressReporter<2>;

}  // namespace bsph
