#include "seaforce/analysis/run_metrics_stream.hpp"

#include <string>
#include <utility>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"
#include "signal_checks.hpp"

namespace seaforce {

namespace {

RunMetricsStreamSettings validated(RunMetricsStreamSettings s) {
  Validator("run metrics stream")
      .positive("sample_period", s.sample_period, 1.0e9, "s")
      .require(s.samples >= 2, "samples", "= " + std::to_string(s.samples) + " must be >= 2")
      .in_range("reference_frequency", s.reference_frequency, 0.0, 1.0e9, "Hz")
      .throw_if_invalid();
  return s;
}

}  // namespace

RunMetricsStream::RunMetricsStream(RunMetricsStreamSettings settings)
    : settings_(validated(std::move(settings))),
      times_(settings_.samples),
      command_(settings_.samples),
      divergence_(settings_.divergence) {
  // The grid run_closed_loop records: SimulatedSea::time() after i steps.
  for (std::size_t i = 0; i < times_.size(); ++i) {
    times_[i] = static_cast<double>(i) * settings_.sample_period;
  }
  const std::span<const double> t(times_);
  for (const TimeWindow& window : settings_.windows) {
    Window w;
    const detail::IndexRange r = detail::select(t, window);
    w.first = r.first;
    w.last = r.last;
    if (settings_.reference_frequency > 0.0) {
      const detail::PeriodGrid grid =
          detail::whole_periods(t, settings_.reference_frequency, window, "run metrics stream");
      w.period_start = grid.start;
      w.period_length = grid.period;
      w.period_first.assign(grid.count, r.last);
      w.period_last.assign(grid.count, r.last);
      // Periods are consecutive runs of samples; a sample outside every period is skipped.
      for (std::size_t i = r.first; i < r.last; ++i) {
        const std::size_t k = grid.index(t[i]);
        if (k >= grid.count) continue;
        if (w.period_first[k] == r.last) w.period_first[k] = i;
        w.period_last[k] = i + 1;
      }
      // An empty period (coarser samples than periods) holds none, where the stream's cursor
      // passes over it.
      std::size_t previous = r.first;
      for (std::size_t k = 0; k < grid.count; ++k) {
        if (w.period_first[k] == r.last) w.period_first[k] = w.period_last[k] = previous;
        previous = w.period_last[k];
      }
      w.periods.reset(grid.count, grid.start, grid.period);
    }
    windows_.push_back(std::move(w));
  }
  const detail::IndexRange command = detail::select(t, settings_.command_window);
  command_first_ = command.first;
  command_last_ = command.last;
  divergence_.reset(0.0);
  divergence_.reserve(times_.back());
  reset();
}

void RunMetricsStream::reset() noexcept {
  for (Window& w : windows_) {
    w.error.reset();
    w.period = 0;
    if (!w.period_last.empty())
      w.periods.reset(w.period_last.size(), w.period_start, w.period_length);
  }
  effort_.reset();
  divergence_.reset(0.0);  // the grid starts at t = 0
  added_ = 0;
  off_grid_ = false;
}

StreamedMetrics RunMetricsStream::finish() {
  if (off_grid_ || added_ != times_.size()) {
    throw ConfigError("run metrics stream: " + std::to_string(added_) + " samples added, " +
                      std::to_string(times_.size()) + " expected at t = i * " +
                      format_number(settings_.sample_period) + " s" +
                      (off_grid_ ? " (some off that grid)" : ""));
  }
  StreamedMetrics m;
  m.samples = added_;
  for (const Window& w : windows_) {
    m.error.push_back(w.error.summary());
    if (settings_.reference_frequency > 0.0) m.periodic.push_back(w.periods.statistics());
  }
  m.effort = effort_.effort();
  ChatteringSettings chattering = settings_.chattering;
  chattering.window = settings_.command_window;
  m.chattering = spectrum_.index(times_, command_, chattering);
  m.divergence = divergence_.report(times_.back(), times_.size());
  return m;
}

}  // namespace seaforce
