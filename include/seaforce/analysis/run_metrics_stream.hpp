#pragma once
/// The metrics of a run computed while it runs, sample by sample, instead of from a stored
/// trace: the error statistics of several windows (whole-window and per reference period),
/// the control effort and chattering of the command over one window, and divergence over the
/// whole run. Samples come at t_i = i T (the grid of run_closed_loop), so which window and which
/// reference period a sample belongs to is worked out once, at construction, with the very
/// rules of metrics.hpp (the same window selection and period grid on that time grid); the
/// sums are the accumulators of metric_accumulators.hpp. The results therefore equal those of
/// error_summary, periodic_error_statistics, control_effort, chattering_index and
/// detect_divergence on the stored signals, bit for bit (tested).
///
/// Memory: one column, the command tau_m, is kept (the chattering index is a spectrum of the
/// whole window, not a running sum); the other signals are not stored.
///
///   RunMetricsStream stream(settings);          // allocates; ConfigError on bad settings
///   stream.reset();                             // a new run, same settings, no allocation
///   stream.add(t, tau_d, tau_s, tau_m);         // once per sample, no allocation
///   StreamedMetrics m = stream.finish();

#include <cstddef>
#include <vector>

#include "seaforce/analysis/chattering_spectrum.hpp"
#include "seaforce/analysis/metric_accumulators.hpp"
#include "seaforce/analysis/metrics.hpp"

namespace seaforce {

struct RunMetricsStreamSettings {
  double sample_period = 0.0;        ///< T [s]: sample i is at t = i T
  std::size_t samples = 0;           ///< samples in the run (at least 2)
  std::vector<TimeWindow> windows;   ///< error statistics are computed for each
  double reference_frequency = 0.0;  ///< [Hz]; 0 = not periodic: no periodic statistics
  TimeWindow command_window;         ///< effort and chattering of tau_m over this window
  ChatteringSettings chattering;     ///< its own window is replaced by command_window
  DivergenceSettings divergence;     ///< over the whole run
  bool operator==(const RunMetricsStreamSettings&) const = default;
};

struct StreamedMetrics {
  std::vector<ErrorSummary> error;                ///< one per window
  std::vector<PeriodicErrorStatistics> periodic;  ///< one per window; empty when not periodic
  ControlEffort effort;
  ChatteringIndex chattering;
  DivergenceReport divergence;
  std::size_t samples = 0;  ///< samples added
};

class RunMetricsStream {
 public:
  explicit RunMetricsStream(RunMetricsStreamSettings settings);

  [[nodiscard]] const RunMetricsStreamSettings& settings() const noexcept { return settings_; }
  /// The sample times t_i = i T the stream expects.
  [[nodiscard]] const std::vector<double>& times() const noexcept { return times_; }

  /// Forgets the samples, keeps the memory.
  void reset() noexcept;

  /// The next sample. A sample beyond settings.samples, or at another time than the grid's, is
  /// not used and makes finish() throw.
  void add(double t, double tau_d, double tau_s, double tau_m) noexcept {
    const std::size_t i = added_++;
    if (i >= times_.size() || t != times_[i]) {
      off_grid_ = true;
      return;
    }
    const double e = tau_s - tau_d;
    for (Window& w : windows_) {
      if (i < w.first || i >= w.last) continue;
      w.error.add(e);
      const std::size_t periods = w.period_last.size();
      while (w.period < periods && i >= w.period_last[w.period]) ++w.period;
      if (w.period < periods && i >= w.period_first[w.period]) w.periods.add(w.period, e);
    }
    if (i >= command_first_ && i < command_last_) effort_.add(tau_m);
    command_[i] = tau_m;
    divergence_.add(t, tau_d, tau_s, tau_m);
  }

  /// The metrics of the samples added. Throws ConfigError unless exactly settings.samples
  /// samples were added on the grid.
  [[nodiscard]] StreamedMetrics finish();

 private:
  struct Window {
    std::size_t first = 0;  ///< samples [first, last) are in the window
    std::size_t last = 0;
    ErrorAccumulator error;
    /// Reference period k holds samples [period_first[k], period_last[k]).
    std::vector<std::size_t> period_first;
    std::vector<std::size_t> period_last;
    double period_start = 0.0;   ///< [s]
    double period_length = 0.0;  ///< [s]
    std::size_t period = 0;      ///< the period of the last sample
    PeriodicErrorAccumulator periods;
  };

  RunMetricsStreamSettings settings_;
  std::vector<double> times_;
  std::vector<Window> windows_;
  std::size_t command_first_ = 0;
  std::size_t command_last_ = 0;
  std::vector<double> command_;  // tau_m, for the chattering spectrum
  ChatteringSpectrum spectrum_;
  ErrorAccumulator effort_;
  DivergenceAccumulator divergence_;
  std::size_t added_ = 0;
  bool off_grid_ = false;
};

}  // namespace seaforce
