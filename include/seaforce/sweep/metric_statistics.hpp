#pragma once
/// Mean, spread and worst case of one metric over a group of runs (a Monte Carlo sample set).

#include <cstddef>
#include <span>

#include "seaforce/core/numeric.hpp"

namespace seaforce {

struct MetricStatistics {
  std::size_t count = 0;  ///< finite values used [-]
  double mean = kNaN;
  double std = kNaN;    ///< sample standard deviation (n - 1); NaN below two values
  double worst = kNaN;  ///< the largest value, or the smallest when higher is better
  double best = kNaN;   ///< the other end
};

/// Statistics of the finite values (NaN and Inf are left out); all NaN when none is finite.
[[nodiscard]] MetricStatistics metric_statistics(std::span<const double> values,
                                                 bool higher_is_better);

}  // namespace seaforce
