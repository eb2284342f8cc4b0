#include "seaforce/tune/tune_objective.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// Linear interpolation between the order statistics of sorted values (numpy's default).
double quantile(const std::vector<double>& sorted, double q) {
  const double position = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

}  // namespace

std::string_view to_string(TuneStatistic s) noexcept {
  switch (s) {
    case TuneStatistic::kP95:
      return "p95";
    case TuneStatistic::kWorst:
      return "worst";
    default:
      return "mean";
  }
}

TuneStatistic parse_tune_statistic(std::string_view name) {
  if (name == "mean") return TuneStatistic::kMean;
  if (name == "p95") return TuneStatistic::kP95;
  if (name == "worst") return TuneStatistic::kWorst;
  throw ConfigError("--statistic '" + std::string(name) + "': expected mean, p95 or worst");
}

double sample_statistic(std::span<const double> values, TuneStatistic statistic,
                        bool higher_is_better) {
  if (values.empty()) return kNaN;
  std::vector<double> sorted(values.begin(), values.end());
  for (const double v : sorted) {
    if (!std::isfinite(v)) return kNaN;
  }
  std::sort(sorted.begin(), sorted.end());
  switch (statistic) {
    case TuneStatistic::kP95:
      return quantile(sorted, higher_is_better ? 0.05 : 0.95);
    case TuneStatistic::kWorst:
      return higher_is_better ? sorted.front() : sorted.back();
    default: {
      double sum = 0.0;
      for (const double v : sorted) sum += v;
      return sum / static_cast<double>(sorted.size());
    }
  }
}

bool MetricLimit::holds(double value) const noexcept {
  return at_most ? value <= bound : value >= bound;
}

double MetricLimit::violation(double value) const noexcept {
  if (holds(value)) return 0.0;
  if (!std::isfinite(value)) return kInf;
  return std::abs(value - bound) / std::max(std::abs(bound), 1e-12);
}

MetricLimit parse_metric_limit(std::string_view spec) {
  MetricLimit l;
  l.spec = std::string(spec);
  const auto fail = [&](const std::string& message) {
    throw ConfigError("--limit '" + l.spec + "': " + message);
  };
  std::size_t op = spec.find("<=");
  if (op == std::string_view::npos) {
    op = spec.find(">=");
    l.at_most = false;
  }
  if (op == std::string_view::npos) {
    fail("expected METRIC<=BOUND or METRIC>=BOUND, e.g. chattering.rms_above_cutoff<=0.05");
  }
  l.metric = std::string(trim(spec.substr(0, op)));
  if (l.metric.empty()) fail("the metric before the comparison is empty");
  const std::string_view text = trim(spec.substr(op + 2));
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), l.bound);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
      !std::isfinite(l.bound)) {
    fail("the bound '" + std::string(text) + "' is not a finite number");
  }
  return l;
}

}  // namespace seaforce
