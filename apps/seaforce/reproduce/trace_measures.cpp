#include "reproduce/trace_measures.hpp"

#include <algorithm>
#include <cmath>

#include "seaforce/core/numeric.hpp"

namespace seaforce::reproduce {

double next_period_start(double t, double frequency) {
  return std::ceil(t * frequency - 1e-9) / frequency;
}

double error_peak_after(const Trace& trace, double begin) {
  const auto t = trace.column("t");
  const auto d = trace.column("tau_d");
  const auto s = trace.column("tau_s");
  double peak = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= begin && std::isfinite(s[i] - d[i])) peak = std::max(peak, std::abs(s[i] - d[i]));
  }
  return peak;
}

double normalised_difference(const Trace& a, double amplitude_a, const Trace& b, double amplitude_b,
                             double step_time) {
  const auto ta = a.column("t");
  const auto sa = a.column("tau_s");
  const auto sb = b.column("tau_s");
  const std::size_t n = std::min(sa.size(), sb.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (ta[i] < step_time) continue;
    worst = std::max(worst, std::abs(sa[i] / amplitude_a - sb[i] / amplitude_b));
  }
  return worst;
}

}  // namespace seaforce::reproduce
