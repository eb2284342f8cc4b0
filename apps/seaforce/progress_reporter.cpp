#include "progress_reporter.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <utility>

namespace seaforce::cli {
namespace {

// A terminal line redraws at most this often: more is flicker and wasted writes.
constexpr std::chrono::milliseconds kTerminalInterval{200};
// Plain lines: one per tenth of the work, and one at least this often when the work is slow.
constexpr std::chrono::seconds kLinesInterval{5};
constexpr std::size_t kLineSteps = 10;

std::string duration_text(double seconds) {
  char buffer[32];
  if (seconds < 10.0) {
    std::snprintf(buffer, sizeof(buffer), "%.1f s", seconds);
  } else if (seconds < 120.0) {
    std::snprintf(buffer, sizeof(buffer), "%.0f s", seconds);
  } else {
    const long total = std::lround(seconds);
    std::snprintf(buffer, sizeof(buffer), "%ld:%02ld:%02ld", total / 3600, total / 60 % 60,
                  total % 60);
  }
  return buffer;
}

}  // namespace

ProgressStyle progress_style(bool quiet) {
  if (quiet) return ProgressStyle::kSilent;
  return ::isatty(STDERR_FILENO) != 0 ? ProgressStyle::kTerminal : ProgressStyle::kLines;
}

std::string progress_text(const std::string& label, const std::string& unit, std::size_t done,
                          std::size_t total, std::size_t diverged, double elapsed_s,
                          bool count_divergence, bool finished) {
  const double fraction = total == 0 ? 1.0 : static_cast<double>(done) / static_cast<double>(total);
  char buffer[128];
  std::snprintf(buffer, sizeof(buffer), "%zu/%zu %s (%d%%)", done, total, unit.c_str(),
                static_cast<int>(std::floor(100.0 * fraction)));
  std::string text = "seaforce: " + label + ": " + buffer;
  if (elapsed_s > 0.0 && done > 0) {
    const double rate = static_cast<double>(done) / elapsed_s;
    std::snprintf(buffer, sizeof(buffer), rate < 100.0 ? ", %.3g %s/s" : ", %.0f %s/s", rate,
                  unit.c_str());
    text += buffer;
  }
  if (finished || done >= total) {
    text += ", in " + duration_text(elapsed_s);
  } else if (done > 0) {
    text += ", ETA " + duration_text(elapsed_s * static_cast<double>(total - done) /
                                     static_cast<double>(done));
  } else {
    text += ", ETA unknown";
  }
  if (count_divergence) text += ", " + std::to_string(diverged) + " diverged";
  return text;
}

ProgressReporter::ProgressReporter(std::string label, std::size_t total, std::string unit,
                                   ProgressStyle style, bool count_divergence)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      style_(style),
      count_divergence_(count_divergence),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

ProgressReporter::~ProgressReporter() { finish(); }

void ProgressReporter::advance(bool diverged) {
  if (diverged) diverged_.fetch_add(1);
  done_.fetch_add(1);
  maybe_print();
}

void ProgressReporter::set_done(std::size_t done) {
  done_.store(done);
  maybe_print();
}

void ProgressReporter::message(std::ostream& to, const std::string& line) {
  const std::lock_guard lock(printer_);
  if (line_drawn_) std::cerr << "\r\033[K" << std::flush;
  to << line << '\n' << std::flush;
  if (line_drawn_) print_locked(false);
}

void ProgressReporter::finish() {
  const std::lock_guard lock(printer_);
  if (finished_) return;
  finished_ = true;
  print_locked(true);
}

void ProgressReporter::maybe_print() {
  if (style_ == ProgressStyle::kSilent) return;
  // Only one thread prints; the others carry on simulating.
  std::unique_lock lock(printer_, std::try_to_lock);
  if (!lock.owns_lock() || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  if (style_ == ProgressStyle::kTerminal) {
    if (now - last_print_ < kTerminalInterval && done_.load() < total_) return;
  } else {
    const std::size_t tenth = total_ == 0 ? kLineSteps : done_.load() * kLineSteps / total_;
    if (tenth == last_tenth_ && now - last_print_ < kLinesInterval) return;
  }
  print_locked(false);
}

void ProgressReporter::print_locked(bool final) {
  if (style_ == ProgressStyle::kSilent) return;
  const auto now = std::chrono::steady_clock::now();
  const std::size_t done = done_.load();
  const std::size_t tenth = total_ == 0 ? kLineSteps : done * kLineSteps / total_;
  // A plain final line only when the last periodic line did not already say the same.
  if (final && style_ == ProgressStyle::kLines && tenth == last_tenth_ && done >= total_) return;
  const std::string text =
      progress_text(label_, unit_, done, total_, diverged_.load(),
                    std::chrono::duration<double>(now - start_).count(), count_divergence_, final);
  if (style_ == ProgressStyle::kTerminal) {
    std::cerr << '\r' << text << "\033[K" << (final ? "\n" : "") << std::flush;
    line_drawn_ = !final;
  } else {
    std::cerr << text << '\n' << std::flush;
  }
  last_print_ = now;
  last_tenth_ = tenth;
}

}  // namespace seaforce::cli
