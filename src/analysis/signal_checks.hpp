#pragma once
/// Private to src/analysis: argument checks and window selection shared by the metrics.

#include <cstddef>
#include <span>
#include <string>

#include "seaforce/analysis/metrics.hpp"

namespace seaforce::detail {

/// Throws ConfigError unless t is finite and strictly increasing with at least min_samples.
void check_time(std::span<const double> t, std::size_t min_samples, const char* what);
/// Throws ConfigError unless x has as many samples as t.
void check_length(std::span<const double> t, std::span<const double> x, const char* name,
                  const char* what);

/// Samples [first, last) inside a window, with a tolerance of 1e-6 sample periods at both ends
/// so that window edges computed in floating point select the samples they name.
struct IndexRange {
  std::size_t first = 0;
  std::size_t last = 0;
  [[nodiscard]] std::size_t size() const noexcept { return last - first; }
};
[[nodiscard]] IndexRange select(std::span<const double> t, TimeWindow window);

/// The whole reference periods of a window (see metrics.hpp): periods [start + k P,
/// start + (k+1) P), k < count.
struct PeriodGrid {
  double start = 0.0;   ///< [s]
  double period = 0.0;  ///< P [s]
  std::size_t count = 0;
  /// The period a time falls in (tolerance 1e-9 periods), or count when outside.
  [[nodiscard]] std::size_t index(double time) const noexcept;
};
[[nodiscard]] PeriodGrid whole_periods(std::span<const double> t, double frequency,
                                       TimeWindow window, const char* what);

}  // namespace seaforce::detail
