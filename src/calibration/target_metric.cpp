#include "seaforce/calibration/target_metric.hpp"

#include <array>

#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

constexpr std::array<TargetMetricInfo, 5> kMetrics{{
    {TargetMetric::kRmsMean, "rms_mean", "Nm", true,
     "mean over whole reference periods after the settling time of the per-period RMS of e "
     "(Table 4's RMS)"},
    {TargetMetric::kMaxMean, "max_mean", "Nm", true,
     "mean of the per-period max |e| (Table 4's Max)"},
    {TargetMetric::kRmsStd, "rms_std", "Nm", true,
     "standard deviation of the per-period RMS (Table 4's sigma_RMS)"},
    {TargetMetric::kMaxStd, "max_std", "Nm", true,
     "standard deviation of the per-period max |e| (Table 4's sigma_Max)"},
    {TargetMetric::kSurfaceReachingTime, "surface_reaching_time", "s", false,
     "first time after the step at which |w| is within 5 % of the boundary layer (Fig. 10)"},
}};

}  // namespace

std::span<const TargetMetricInfo> target_metrics() noexcept { return kMetrics; }

const TargetMetricInfo& info(TargetMetric metric) noexcept {
  return kMetrics[static_cast<std::size_t>(metric)];
}

std::string_view to_string(TargetMetric metric) noexcept { return info(metric).name; }

TargetMetric parse_target_metric(std::string_view name, std::string_view where) {
  std::string allowed;
  for (const TargetMetricInfo& m : kMetrics) {
    if (m.name == name) return m.metric;
    allowed += (allowed.empty() ? "" : ", ") + std::string(m.name);
  }
  throw ConfigError(std::string(where) + " = '" + std::string(name) +
                    "' is not a target metric: allowed " + allowed);
}

}  // namespace seaforce
