#pragma once
/// What a calibration fits and to what: the free model parameters (scenario fields with a box and
/// a start) and the targets, each a number the paper reports for one experiment, measured on one
/// run of a shipped scenario file with overrides, as `seaforce reproduce` runs it. Targets of role
/// `fit` make the least-squares objective; targets of role `predict` are never seen by the search
/// and are only evaluated before and after it, so that they test the fitted model.
///
/// The YAML form (configs/calibration/paper.yaml is the documented example):
///
///   configs: ..                  # scenario files, relative to this file
///   optimizer: bobyqa            # bobyqa | sbplx (NLopt)
///   budget: 120                  # evaluations of the fit targets at most, every start together
///   starts: 2                    # the start, then starts - 1 points drawn from seed
///   seed: 1                      # only with starts >= 2
///   parameters:
///     - {path: plant.motor_friction, lower: 0.0, upper: 0.4}       # start: the first target's
///     - {path: sensors.acceleration_cutoff, lower: 5, upper: 100, log: true, start: 15}
///   targets:
///     - id: high_ila_rms
///       source: Table 4, high impedance, ILA, RMS
///       config: sine_held.yaml
///       set: [controller.kind=ila]
///       metric: rms_mean          # target_metric.hpp
///       settle_time: 1.0          # [s]; periodic metrics
///       periods: 120              # sim.duration = settle_time + periods / frequency
///       paper: 13.9e-3            # in the metric's unit
///       scale: 13.9e-3            # the residual is weight (model - paper) / scale; default
///       |paper| weight: 1.0 role: fit                 # fit | predict
///
/// Each run is the file, then the parameters' values, then the target's `set` overrides, then
/// sim.duration from `periods` (so an override of a fitted field wins, as in reproduce).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "seaforce/calibration/target_metric.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/sim/experiment_measures.hpp"

namespace seaforce {

/// --quick: periodic targets average at most this many periods (reproduce --quick's count).
inline constexpr std::size_t kQuickPeriods = kTable4QuickPeriods;

/// A free model parameter: a numeric scenario field (config/field_table.hpp) in [lower, upper],
/// searched on the unit interval, linearly or, with log, geometrically (lower > 0).
struct CalibrationParameter {
  std::string path;     ///< e.g. "plant.motor_friction"
  double lower = 0.0;   ///< [field unit]
  double upper = 0.0;   ///< [field unit], > lower
  double start = kNaN;  ///< [field unit]; NaN: the value in the first target's scenario
  bool log = false;

  /// [0, 1] -> [lower, upper] (clamped).
  [[nodiscard]] double from_unit(double u) const noexcept;
  /// [lower, upper] -> [0, 1] (clamped).
  [[nodiscard]] double to_unit(double value) const noexcept;
};

enum class TargetRole : std::uint8_t { kFit, kPredict };
/// "fit", "predict".
[[nodiscard]] std::string_view to_string(TargetRole role) noexcept;

struct CalibrationTarget {
  std::string id;                      ///< unique
  std::string source;                  ///< where the paper reports it, for the reader
  std::string config;                  ///< scenario file, relative to CalibrationSpec::configs_dir
  std::vector<std::string> overrides;  ///< "dotted.key=value", after the parameters
  TargetMetric metric = TargetMetric::kRmsMean;
  double settle_time = 1.0;  ///< [s] periodic metrics: statistics from here on
  /// Periodic metrics: whole periods averaged; the run's sim.duration is set to hold them.
  /// 0: the scenario's own duration.
  std::size_t periods = 0;
  double paper = kNaN;  ///< the paper's value [metric unit]
  double scale = kNaN;  ///< [metric unit] > 0; NaN: |paper|
  double weight = 1.0;  ///< > 0
  TargetRole role = TargetRole::kFit;

  /// scale, or |paper| when it is not given.
  [[nodiscard]] double effective_scale() const noexcept;
};

enum class CalibrationOptimizer : std::uint8_t { kBobyqa, kSbplx };
/// "bobyqa", "sbplx".
[[nodiscard]] std::string_view to_string(CalibrationOptimizer optimizer) noexcept;

struct CalibrationSpec {
  std::filesystem::path configs_dir;  ///< where the targets' scenario files are
  std::vector<CalibrationParameter> parameters;
  std::vector<CalibrationTarget> targets;
  CalibrationOptimizer optimizer = CalibrationOptimizer::kBobyqa;
  std::size_t budget = 120;  ///< fit evaluations at most, all starts together
  std::size_t starts = 1;    ///< >= 1
  /// Draws the starts after the first; only allowed with starts >= 2 (it changes nothing else).
  std::optional<std::uint64_t> seed;
  bool quick = false;    ///< periodic targets over at most kQuickPeriods periods
  unsigned threads = 2;  ///< simulation threads per evaluation (the result does not depend on it)
};

/// The evaluations one start needs at least: the start itself, then BOBYQA's 2n + 1
/// interpolation points, or Sbplx's simplex of n + 1 points and one step [-].
[[nodiscard]] std::size_t minimum_budget_per_start(CalibrationOptimizer optimizer,
                                                   std::size_t parameters) noexcept;

/// Reads the YAML form above; relative `configs` is taken from the file's folder (default: the
/// folder itself). Throws ConfigError naming the file, the line and the key for an unknown or
/// duplicate key, a missing required key or a value of the wrong type. The values' ranges and
/// the scenarios are checked by Calibrator's constructor.
[[nodiscard]] CalibrationSpec load_calibration_spec(const std::filesystem::path& file);

}  // namespace seaforce
