#include "seaforce/sweep/metric_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace seaforce {

MetricStatistics metric_statistics(std::span<const double> values, bool higher_is_better) {
  MetricStatistics s;
  double sum = 0.0;
  double lo = kInf;
  double hi = -kInf;
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    ++s.count;
    sum += v;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (s.count == 0) return s;
  s.mean = sum / static_cast<double>(s.count);
  // Two passes: the sum of squared deviations from the mean, not the difference of large sums.
  if (s.count >= 2) {
    double squares = 0.0;
    for (const double v : values) {
      if (std::isfinite(v)) squares += (v - s.mean) * (v - s.mean);
    }
    s.std = std::sqrt(squares / static_cast<double>(s.count - 1));
  }
  s.worst = higher_is_better ? lo : hi;
  s.best = higher_is_better ? hi : lo;
  return s;
}

}  // namespace seaforce
