#pragma once
/// The outputs of `seaforce sweep` and `seaforce merge`, formatted from a sweep's layout and rows
/// (sweep/sweep.hpp), so that merged shards write the same bytes as the whole sweep:
///   sweep.csv        one row per run, in run order; metrics of sweep/run_summary.hpp
///   sweep.json       the same runs, the grid, the options, and with Monte Carlo the statistics
///                    per controller and grid point (else each controller's best grid point)
///   statistics.csv   per controller and grid point: mean, std and worst of every metric over
///                    the samples that did not diverge, and how many diverged
/// and the summary table on stdout.

#include <cstddef>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "seaforce/sweep/sweep.hpp"

namespace seaforce::cli {

/// A sweep's rows with what the outputs need besides them.
struct SweepReport {
  const SweepLayout& layout;
  std::span<const SweepRow> rows;
  std::vector<GroupStatistics> groups;  ///< sweep_statistics(layout, rows)
  std::vector<std::size_t> shown;       ///< the --metric list, indices into layout.metrics

  [[nodiscard]] std::size_t primary() const { return shown.front(); }
  [[nodiscard]] const std::string& primary_name() const { return layout.metrics[primary()]; }
};

/// The header line of sweep.csv and its data rows (one line per row, no header).
[[nodiscard]] std::string sweep_csv_header(const SweepLayout& layout);
[[nodiscard]] std::string sweep_csv_rows(const SweepLayout& layout, std::span<const SweepRow> rows);

[[nodiscard]] std::string statistics_csv(const SweepReport& report);

/// sweep.json without its runs, statistics and best points: the options and the layout.
/// config: the configuration file's path or null; overrides: the --set list.
[[nodiscard]] nlohmann::json sweep_json_header(const SweepReport& report,
                                               const nlohmann::json& config,
                                               const std::vector<std::string>& overrides);
/// The "runs" array of sweep.json.
[[nodiscard]] nlohmann::json runs_json(const SweepLayout& layout, std::span<const SweepRow> rows);
/// Adds "statistics" (Monte Carlo) or "best" to a sweep.json.
void add_summary_json(nlohmann::json& sweep, const SweepReport& report);

/// The table of the --metric columns on stdout, or with Monte Carlo their mean, std and worst
/// per controller and grid point.
void print_summary(const SweepReport& report);

}  // namespace seaforce::cli
