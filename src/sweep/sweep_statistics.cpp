#include "seaforce/sweep/sweep_statistics.hpp"

#include <cmath>

#include "seaforce/sweep/run_summary.hpp"

namespace seaforce {

std::vector<GroupStatistics> sweep_statistics(const SweepLayout& layout,
                                              std::span<const SweepRow> rows) {
  std::vector<GroupStatistics> groups;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const SweepRunIndex at = layout.locate(rows[i].run);
    if (groups.empty() || groups.back().controller != at.controller ||
        groups.back().grid_point != at.grid_point) {
      groups.push_back({at.controller, at.grid_point, i, 0, 0, {}, {}});
    }
    GroupStatistics& g = groups.back();
    ++g.runs;
    if (rows[i].summary.diverged) {
      ++g.diverged;
      g.diverged_samples.push_back(at.sample);
    }
  }
  std::vector<double> values;
  for (GroupStatistics& g : groups) {
    for (std::size_t m = 0; m < layout.metrics.size(); ++m) {
      values.clear();
      for (std::size_t i = g.first; i < g.first + g.runs; ++i) {
        if (!rows[i].summary.diverged) values.push_back(rows[i].summary.values[m]);
      }
      g.metrics.push_back(metric_statistics(values, higher_is_better(layout.metrics[m])));
    }
  }
  return groups;
}

std::vector<std::optional<std::size_t>> best_rows(const SweepLayout& layout,
                                                  std::span<const SweepRow> rows,
                                                  std::size_t metric) {
  const bool higher = higher_is_better(layout.metrics.at(metric));
  std::vector<std::optional<std::size_t>> best(layout.controllers.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const SweepRow& r = rows[i];
    if (r.summary.diverged) continue;
    const double v = r.summary.values[metric];
    if (!std::isfinite(v)) continue;
    std::optional<std::size_t>& b = best[layout.locate(r.run).controller];
    const double current = b ? rows[*b].summary.values[metric] : 0.0;
    if (!b || (higher ? v > current : v < current)) b = i;
  }
  return best;
}

}  // namespace seaforce
