#pragma once
/// The metrics a calibration target can name: the numbers the paper reports for its Section 5
/// experiments, measured on one simulated run as `seaforce reproduce` measures them
/// (sim/experiment_measures.hpp). One table declares each metric's name, unit, what it needs of
/// the run and its description; parsing, messages and docs read it.
///
///   rms_mean, max_mean, rms_std, max_std    Table 4: mean / standard deviation over whole
///                                           reference periods after the settling time of the
///                                           per-period RMS / max |e| [Nm] (sine reference)
///   surface_reaching_time                   Fig. 10: first time after the step with |w| within
///                                           the band of surface_reaching_band() [s] (step
///                                           reference, a law with a sliding variable)

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace seaforce {

enum class TargetMetric : std::uint8_t {
  kRmsMean,
  kMaxMean,
  kRmsStd,
  kMaxStd,
  kSurfaceReachingTime,
};

struct TargetMetricInfo {
  TargetMetric metric;
  std::string_view name;
  std::string_view unit;
  bool periodic;  ///< needs a sine reference and whole periods after the settling time
  std::string_view description;
};

/// Every metric, in enum order.
[[nodiscard]] std::span<const TargetMetricInfo> target_metrics() noexcept;
[[nodiscard]] const TargetMetricInfo& info(TargetMetric metric) noexcept;
[[nodiscard]] std::string_view to_string(TargetMetric metric) noexcept;
/// Throws ConfigError "<where> = 'NAME' is not a target metric: allowed rms_mean, ...".
[[nodiscard]] TargetMetric parse_target_metric(std::string_view name, std::string_view where);

}  // namespace seaforce
