#pragma once
/// A closed-loop run summarised while it runs, for sweeps of many runs: no trace is stored.
/// Each row of run_closed_loop() goes to a RunMetricsStream (analysis/run_metrics_stream.hpp:
/// error statistics per window, effort, chattering, divergence), and the few whole-run figures
/// a sweep reports besides are counted on the way: periods at the torque limit, max |w| and the
/// periods inside the boundary layer, and the first non-finite value of a defined trace column
/// (the earliest row, then the leftmost column, as Trace::first_non_finite()).
///
/// A StreamedRunner is a per-thread workspace: the stream, its buffers and its window plan are
/// kept from run to run and rebuilt only when the metric settings change, and so is the
/// reference, sampled once (tabulated_reference.hpp): a Monte Carlo sample costs the simulation
/// and one spectrum, not an allocation of the whole trace.
///
///   StreamedRunner runner;                                // one per thread
///   const StreamedRun& r = runner.run(scenario, settings); // ConfigError on a bad scenario
///   r.metrics.error[0].rms;

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "seaforce/analysis/metric_accumulators.hpp"
#include "seaforce/analysis/run_metrics_stream.hpp"
#include "seaforce/sim/closed_loop.hpp"
#include "seaforce/sim/scenario.hpp"
#include "seaforce/sim/tabulated_reference.hpp"
#include "seaforce/sim/trace.hpp"

namespace seaforce {

struct StreamedRun {
  StreamedMetrics metrics;
  std::size_t samples = 0;    ///< control periods run
  std::size_t saturated = 0;  ///< periods whose status has kStatusSaturated
  double max_abs_w = kNaN;    ///< max |w| [Nm/s]; NaN (and undefined) without a sliding variable
  std::size_t inside_boundary = 0;  ///< periods with |w| <= controller.boundary_layer
  /// The first NaN or Inf in a column the controller defines (defined_columns()).
  std::optional<Trace::NonFiniteValue> first_non_finite;
};

/// run_closed_loop()'s rows into a RunMetricsStream and the counts of StreamedRun.
class StreamingTraceSink {
 public:
  StreamingTraceSink(RunMetricsStream& stream, std::array<bool, Trace::kDoubleColumns> defined,
                     double boundary_layer) noexcept
      : stream_(stream),
        defined_(defined),
        defined_mask_(masks(defined)),
        boundary_layer_(boundary_layer) {}

  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] std::size_t capacity() const noexcept { return stream_.settings().samples; }

  void record(const TraceRow& row) noexcept {
    stream_.add(row.t, row.tau_d, row.tau_s, row.tau_m);
    saturated_ += (row.status & kStatusSaturated) != 0 ? 1 : 0;
    max_abs_w_ = max_abs_keeping_nan(max_abs_w_, row.w);
    inside_ += std::fabs(row.w) <= boundary_layer_ ? 1 : 0;
    if (!first_non_finite_) check_finite(row);
    ++size_;
  }

  /// Fills everything but the metrics.
  void counts(StreamedRun& out) const noexcept {
    out.samples = size_;
    out.saturated = saturated_;
    out.max_abs_w = defined_[Trace::column_index("w")] && size_ > 0 ? max_abs_w_ : kNaN;
    out.inside_boundary = inside_;
    out.first_non_finite = first_non_finite_;
  }

 private:
  void check_finite(const TraceRow& row) noexcept {
    const std::array<double, Trace::kDoubleColumns> values = Trace::double_values(row);
    // v - v is +0 (all bits clear) exactly when v is finite, NaN otherwise: one OR of the
    // masked bit patterns tests every defined column at once, without a branch per column.
    std::uint64_t non_finite = 0;
    for (std::size_t c = 0; c < values.size(); ++c) {
      non_finite |= std::bit_cast<std::uint64_t>(values[c] - values[c]) & defined_mask_[c];
    }
    if (non_finite == 0) return;
    for (std::size_t c = 0; c < values.size(); ++c) {
      if (defined_[c] && !is_finite(values[c])) {
        first_non_finite_ = Trace::NonFiniteValue{c, size_, values[c]};
        return;
      }
    }
  }

  static std::array<std::uint64_t, Trace::kDoubleColumns> masks(
      const std::array<bool, Trace::kDoubleColumns>& defined) noexcept {
    std::array<std::uint64_t, Trace::kDoubleColumns> out{};
    for (std::size_t c = 0; c < out.size(); ++c) out[c] = defined[c] ? ~std::uint64_t{0} : 0;
    return out;
  }

  RunMetricsStream& stream_;
  std::array<bool, Trace::kDoubleColumns> defined_;
  std::array<std::uint64_t, Trace::kDoubleColumns> defined_mask_;  // all ones for a defined column
  double boundary_layer_;
  std::size_t size_ = 0;
  std::size_t saturated_ = 0;
  double max_abs_w_ = 0.0;
  std::size_t inside_ = 0;
  std::optional<Trace::NonFiniteValue> first_non_finite_;
};

class StreamedRunner {
 public:
  /// Validates and runs the scenario from rest (as simulate() does) and summarises it with
  /// these metric settings; settings.samples and sample_period must be the scenario's
  /// control_steps() and control_period() (ConfigError otherwise). The result stays valid until
  /// the next run.
  const StreamedRun& run(const Scenario& scenario, const RunMetricsStreamSettings& settings);

 private:
  std::optional<RunMetricsStream> stream_;
  TabulatedReference reference_;
  StreamedRun result_;
};

}  // namespace seaforce
