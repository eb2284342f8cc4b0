#pragma once
/// Statistics of a sweep's rows, per controller and grid point: the mean, spread and worst case
/// of every metric over the Monte Carlo samples that did not diverge (metric_statistics.hpp), and
/// the best grid point of each controller. They depend on the rows alone, so the statistics of
/// merged shards are those of the whole sweep.
///
///   const std::vector<SweepRow> rows = run_sweep(plan, {0, plan.runs()}, 2);
///   for (const GroupStatistics& g : sweep_statistics(plan.layout(), rows)) g.metrics[0].mean;

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "seaforce/sweep/metric_statistics.hpp"
#include "seaforce/sweep/sweep_plan.hpp"
#include "seaforce/sweep/sweep_row.hpp"

namespace seaforce {

/// The rows of one (controller, grid point) pair: consecutive in run order.
struct GroupStatistics {
  std::size_t controller = 0;
  std::size_t grid_point = 0;
  std::size_t first = 0;  ///< position of the group's first row in the rows given
  std::size_t runs = 0;
  std::size_t diverged = 0;
  std::vector<std::size_t> diverged_samples;
  std::vector<MetricStatistics> metrics;  ///< one per SweepLayout::metrics
};

/// One group per run of consecutive rows with the same controller and grid point.
[[nodiscard]] std::vector<GroupStatistics> sweep_statistics(const SweepLayout& layout,
                                                            std::span<const SweepRow> rows);

/// Per controller (layout order): the position in rows of its run with the best value of metric
/// among those that did not diverge and are finite, or nullopt when there is none.
[[nodiscard]] std::vector<std::optional<std::size_t>> best_rows(const SweepLayout& layout,
                                                                std::span<const SweepRow> rows,
                                                                std::size_t metric);

}  // namespace seaforce
