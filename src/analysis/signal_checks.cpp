#include "signal_checks.hpp"

#include <algorithm>
#include <cmath>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce::detail {

namespace {
constexpr double kPeriodTolerance = 1.0e-9;  // [periods]
constexpr double kSampleTolerance = 1.0e-6;  // [sample periods]
}  // namespace

void check_time(std::span<const double> t, std::size_t min_samples, const char* what) {
  if (t.size() < min_samples) {
    throw ConfigError(std::string(what) + ": t has " + std::to_string(t.size()) +
                      " samples, at least " + std::to_string(min_samples) + " needed");
  }
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!is_finite(t[i])) {
      throw ConfigError(std::string(what) + ": t[" + std::to_string(i) +
                        "] = " + format_number(t[i]) + " is not finite");
    }
    if (i > 0 && !(t[i] > t[i - 1])) {
      throw ConfigError(std::string(what) + ": t must increase strictly (t[" + std::to_string(i) +
                        "] = " + format_number(t[i]) + " after " + format_number(t[i - 1]) + ")");
    }
  }
}

void check_length(std::span<const double> t, std::span<const double> x, const char* name,
                  const char* what) {
  if (x.size() != t.size()) {
    throw ConfigError(std::string(what) + ": " + name + " has " + std::to_string(x.size()) +
                      " samples, t has " + std::to_string(t.size()));
  }
}

IndexRange select(std::span<const double> t, TimeWindow window) {
  if (t.empty()) return {};
  const double dt = t.size() > 1 ? (t.back() - t.front()) / static_cast<double>(t.size() - 1) : 0.0;
  const double tolerance = kSampleTolerance * dt;
  const auto first = std::lower_bound(t.begin(), t.end(), window.begin - tolerance);
  const auto last = std::lower_bound(first, t.end(), window.end - tolerance);
  return {static_cast<std::size_t>(first - t.begin()), static_cast<std::size_t>(last - t.begin())};
}

std::size_t PeriodGrid::index(double time) const noexcept {
  const double position = (time - start) / period + kPeriodTolerance;
  if (!(position >= 0.0) || position >= static_cast<double>(count)) return count;
  return static_cast<std::size_t>(position);
}

PeriodGrid whole_periods(std::span<const double> t, double frequency, TimeWindow window,
                         const char* what) {
  Validator(what).positive("frequency", frequency, 1.0e9, "Hz").throw_if_invalid();
  check_time(t, 2, what);
  PeriodGrid grid;
  grid.period = 1.0 / frequency;
  const double last_span = t[t.size() - 1] - t[t.size() - 2];
  grid.start = std::max(window.begin, t.front());
  const double end = std::min(window.end, t.back() + last_span);
  if (end > grid.start) {
    grid.count =
        static_cast<std::size_t>(std::floor((end - grid.start) / grid.period + kPeriodTolerance));
  }
  return grid;
}

}  // namespace seaforce::detail
