#include "residual_outliers.hpp"

#include <algorithm>
#include <cmath>

namespace seaforce::identification_detail {

namespace {

double median(std::vector<double> x) {
  if (x.empty()) return 0.0;
  const auto middle = x.begin() + static_cast<std::ptrdiff_t>(x.size() / 2);
  std::nth_element(x.begin(), middle, x.end());
  return *middle;
}

double measurement_spread(const std::vector<double>& x) {
  const auto [low, high] = std::minmax_element(x.begin(), x.end());
  return x.empty() ? 0.0 : *high - *low;
}

}  // namespace

OutlierScan residual_outliers(const std::vector<double>& predicted,
                              const std::vector<double>& measured, double resolution) {
  OutlierScan scan;
  const std::size_t n = std::min(predicted.size(), measured.size());
  std::vector<double> residual(n);
  for (std::size_t i = 0; i < n; ++i) residual[i] = predicted[i] - measured[i];
  const double centre = median(residual);
  std::vector<double> deviation(n);
  for (std::size_t i = 0; i < n; ++i) deviation[i] = std::fabs(residual[i] - centre);
  scan.spread = std::max({1.4826 * median(deviation), resolution / std::sqrt(12.0),
                          1.0e-6 * measurement_spread(measured)});
  if (!(scan.spread > 0.0)) return scan;
  const double bound = kOutlierSpreads * scan.spread;
  // Runs of outlying samples: short ones are glitches, long ones model error (kept).
  for (std::size_t i = 0; i < n;) {
    if (deviation[i] <= bound) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < n && deviation[end] > bound) ++end;
    if (end - i <= kMaxGlitchSamples) {
      for (std::size_t k = i; k < end; ++k) scan.rows.push_back(k);
    }
    i = end;
  }
  return scan;
}

}  // namespace seaforce::identification_detail
