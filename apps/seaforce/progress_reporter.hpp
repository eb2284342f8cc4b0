#pragma once
/// Progress of a long command (reproduce, sweep, run with a duration) on stderr, so that stdout
/// stays parseable. On a terminal it is one line that redraws itself in place; otherwise (a log
/// file, CI) a plain line at every tenth of the work and at least every 5 s; quiet prints nothing.
///
///   ProgressReporter progress("sweep", runs.size(), "runs", progress_style(options.quiet));
///   run_in_parallel(n, threads, [&](std::size_t i) { ...; progress.advance(diverged); });
///   progress.finish();
///
/// It lives in apps/ rather than include/seaforce/: it formats text for a terminal, and the
/// library has no long batch API of its own to report on (a library caller knows its own loop
/// and its own output).

#include <atomic>
#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <mutex>
#include <string>

namespace seaforce::cli {

enum class ProgressStyle {
  kSilent,    ///< -q/--quiet
  kTerminal,  ///< one self-updating line (carriage return, erase to end of line)
  kLines,     ///< plain periodic lines
};

/// kSilent when quiet, else kTerminal when stderr is a terminal, else kLines.
[[nodiscard]] ProgressStyle progress_style(bool quiet);

/// What a progress line says, without the redraw codes, e.g.
/// "seaforce: sweep: 3/6 runs (50%), 2.1 runs/s, ETA 1.4 s, 0 diverged".
/// elapsed_s is the wall time since the start [s]; the diverged count is left out when
/// count_divergence is false (a real-time run has faults, not divergence).
[[nodiscard]] std::string progress_text(const std::string& label, const std::string& unit,
                                        std::size_t done, std::size_t total, std::size_t diverged,
                                        double elapsed_s, bool count_divergence);

class ProgressReporter {
 public:
  /// label names the command ("sweep"), unit what is counted ("runs"); total > 0.
  ProgressReporter(std::string label, std::size_t total, std::string unit, ProgressStyle style,
                   bool count_divergence = true);
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;
  ~ProgressReporter();

  /// One unit done (diverged or not). Safe from any thread: the counters are atomic and at
  /// most one thread prints at a time; a thread that finds the printer busy does not wait.
  void advance(bool diverged = false);
  /// Sets the count done (a loop that counts on its own, e.g. the real-time runner's cycles).
  void set_done(std::size_t done);
  /// Writes line and a newline to `to` (stdout, say) without tearing the terminal line.
  void message(std::ostream& to, const std::string& line);
  /// Prints the final state (on a terminal, ends the line). Later calls do nothing.
  void finish();

 private:
  void maybe_print();
  void print_locked(bool final);

  const std::string label_;
  const std::string unit_;
  const std::size_t total_;
  const ProgressStyle style_;
  const bool count_divergence_;
  const std::chrono::steady_clock::time_point start_;
  std::atomic<std::size_t> done_{0};
  std::atomic<std::size_t> diverged_{0};

  std::mutex printer_;  // guards everything below and the writes to stderr
  std::chrono::steady_clock::time_point last_print_;
  std::size_t last_tenth_ = 0;  // plain lines: the tenth of the work last reported
  bool line_drawn_ = false;     // terminal: a line is on screen without its newline
  bool finished_ = false;
};

}  // namespace seaforce::cli
