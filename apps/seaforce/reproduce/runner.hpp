#pragma once
/// Runs the plan's simulations on a few threads and reports each experiment as soon as all of
/// its runs are done, in plan order (one progress line per experiment with its wall time).

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "reproduce/plan.hpp"
#include "seaforce/analysis/metrics.hpp"
#include "seaforce/sim/scenario.hpp"
#include "seaforce/sim/trace.hpp"

namespace seaforce::reproduce {

/// One finished simulation.
struct RunResult {
  RunSpec spec;
  Scenario scenario;           ///< the effective scenario (file + overrides)
  std::optional<Trace> trace;  ///< the samples, when spec.keep_trace
  /// summarize_run() over [spec.settle_time, end) (divergence over the whole run); periodic
  /// statistics only for sine references.
  RunMetrics metrics;
  /// The first NaN or Inf of the trace (sim/run_metrics.hpp describe_non_finite()), if any.
  std::optional<std::string> non_finite;
  double wall_seconds = 0.0;       ///< compute time of this run [s]
  double simulated_seconds = 0.0;  ///< [s]
};

/// All the runs of one experiment, in the plan's order.
struct ExperimentResult {
  const ExperimentSpec* spec = nullptr;
  std::vector<RunResult> runs;
  double wall_seconds = 0.0;  ///< sum of the runs' compute times [s]

  /// The run with this id; throws std::out_of_range naming it.
  [[nodiscard]] const RunResult& run(const std::string& id) const;
};

struct RunnerSettings {
  std::filesystem::path configs_dir;  ///< where the plan's config files live
  /// Merged after every config file, before the run's overrides (`--model`); empty: none.
  std::filesystem::path model;
  unsigned threads = 2;  ///< worker threads (>= 1)
  /// Called on the worker thread after each simulation (progress): must be thread-safe.
  std::function<void(const RunResult&)> on_run_done;
};

/// Called on the main thread once per experiment, in plan order, as soon as it is complete. It
/// may release the traces it no longer needs (reset RunResult::trace) to bound the memory.
using ExperimentDone = std::function<void(ExperimentResult&)>;

/// Loads every run's scenario (throws ConfigError before any simulation starts if one is bad),
/// simulates them on settings.threads threads and returns the results in plan order.
[[nodiscard]] std::vector<ExperimentResult> run_plan(const std::vector<ExperimentSpec>& plan,
                                                     const RunnerSettings& settings,
                                                     const ExperimentDone& on_done);

/// The scenario of one run: configs_dir / spec.config, then the model file (when not empty),
/// then spec.overrides.
[[nodiscard]] Scenario load_run_scenario(const RunSpec& spec,
                                         const std::filesystem::path& configs_dir,
                                         const std::filesystem::path& model = {});

}  // namespace seaforce::reproduce
