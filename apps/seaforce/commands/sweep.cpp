/// seaforce sweep [--config FILE] --param dotted.key=START:STOP:N[:log]... [--controller a,b,c]
///                [--set k=v]... [--metric NAME] --out DIR [--threads N]
///                [--monte-carlo N --perturb dotted.key=REL%... [--distribution uniform|normal]
///                 [--seed S]] [--shard K/N]
///
/// Runs the scenario at every point of the parameter grid (cartesian product of the --param
/// ranges) for each listed controller and, with --monte-carlo, for N randomly perturbed plants at
/// each point: the plan, the runs and the statistics are the library's (seaforce/sweep/sweep.hpp),
/// this verb parses the options and writes the outputs (sweep_output.hpp). Simulations run on
/// --threads std::threads; the results do not depend on the thread count. Writes DIR/sweep.csv,
/// DIR/sweep.json and, with --monte-carlo, DIR/statistics.csv; with --plot also
/// DIR/sweep_distribution.png and DIR/sweep_grid.png (python_plot.hpp). Progress goes to stderr
/// (progress_reporter.hpp); stdout gets a table of the --metric columns (comma-separated; the
/// first one picks each controller's best grid point) or, with --monte-carlo, their mean, std and
/// worst per controller and grid point.
///
/// With --shard K/N only the K-th of N blocks of runs is run (sweep/shard.hpp): DIR/sweep.csv
/// and DIR/sweep.json hold those runs, sweep.json a "shard" record with the plan's fingerprint,
/// and `seaforce merge` joins the parts into the outputs of the whole sweep.

#include "seaforce/sweep/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "command_registry.hpp"
#include "exit_codes.hpp"
#include "monte_carlo_options.hpp"
#include "output_directory.hpp"
#include "progress_reporter.hpp"
#include "python_plot.hpp"
#include "scenario_options.hpp"
#include "seaforce/config/run_memory.hpp"
#include "seaforce/config/scenario_builder.hpp"
#include "sweep_output.hpp"

namespace seaforce::cli {
namespace {

using nlohmann::json;

struct SweepOptions {
  ScenarioOptions scenario;
  std::vector<std::string> params;
  std::string metric = "whole_run.rms";
  std::string out;
  unsigned threads = 2;
  MonteCarloOptions monte_carlo;
  std::string shard;
  bool quiet = false;
  bool plot = false;
};

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    while (!item.empty() && item.front() == ' ') item.erase(item.begin());
    while (!item.empty() && item.back() == ' ') item.pop_back();
    items.push_back(item);
  }
  return items;
}

SweepSpec sweep_spec(const SweepOptions& o) {
  SweepSpec spec;
  if (!o.scenario.controller.empty()) spec.controllers = split_list(o.scenario.controller);
  spec.overrides = o.scenario.overrides;
  spec.parameters = o.params;
  apply_monte_carlo_options(o.monte_carlo, spec);
  return spec;
}

std::vector<std::size_t> shown_metrics(const SweepLayout& layout, const std::string& list) {
  std::vector<std::size_t> shown;
  for (const std::string& name : split_list(list)) {
    const std::size_t m = layout.metric_index(name);
    if (m == layout.metrics.size()) {
      std::string names;
      for (const std::string& n : layout.metrics) names += (names.empty() ? "" : ", ") + n;
      throw UsageError("--metric '" + name +
                       "': unknown metric for this scenario; one of: " + names);
    }
    shown.push_back(m);
  }
  if (shown.empty()) throw UsageError("--metric is empty: give a metric name");
  return shown;
}

// The largest trace decides: if it fits as many times as threads run at once, every run fits
// (one read of the available memory, not one per run).
void check_memory(const SweepPlan& plan, RunRange runs, unsigned threads) {
  if (runs.size() == 0) return;
  const bool perturbed = plan.layout().is_monte_carlo();
  std::size_t largest = runs.begin;
  std::uint64_t bytes = 0;
  for (std::size_t i = runs.begin; i < runs.end; ++i) {
    const SweepRunIndex at = plan.layout().locate(i);
    if (!perturbed && at.sample != 0) continue;
    const std::uint64_t b = trace_bytes(
        perturbed ? plan.scenario(i) : plan.point_scenario(at.controller, at.grid_point));
    if (b > bytes) {
      bytes = b;
      largest = i;
    }
  }
  check_memory_for_runs(plan.scenario(largest), std::min<std::size_t>(threads, runs.size()),
                        "the sweep");
}

std::string fingerprint_text(std::uint64_t fingerprint) {
  char text[20];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(fingerprint));
  return text;
}

void print_done(const SweepOptions& o, const SweepLayout& layout, std::size_t runs, double seconds,
                std::size_t diverged, const std::filesystem::path& out) {
  std::cout << "seaforce: sweep: ";
  if (!o.shard.empty()) std::cout << "shard " << o.shard << ": " << runs << " of ";
  std::cout << (o.shard.empty() ? runs : layout.runs()) << " runs";
  std::cout << " (" << layout.controllers.size()
            << (layout.controllers.size() == 1 ? " controller x " : " controllers x ")
            << layout.grid.size() << (layout.grid.size() == 1 ? " grid point" : " grid points");
  if (layout.is_monte_carlo()) {
    std::cout << " x " << o.monte_carlo.samples << " samples, " << to_string(layout.distribution)
              << ", seed " << o.monte_carlo.seed;
  }
  char timing[64];
  std::snprintf(timing, sizeof(timing), "%.2f", seconds);
  const bool statistics = layout.is_monte_carlo() && o.shard.empty();
  std::cout << ") on " << o.threads << (o.threads == 1 ? " thread" : " threads") << " in " << timing
            << " s, " << diverged << " diverged; wrote " << (out / "sweep.csv").string()
            << ", sweep.json" << (statistics ? ", statistics.csv" : "")
            << (o.plot ? ", sweep_*.png" : "") << "\n";
}

void run(const SweepOptions& o) {
  const SweepSpec spec = sweep_spec(o);
  ScenarioBuilder base;
  if (!o.scenario.config.empty()) base.merge_file(o.scenario.config);
  const SweepPlan plan(base, spec);
  for (const std::string& warning : plan.warnings()) {
    std::cerr << "seaforce: warning: " << warning << "\n";
  }
  const SweepLayout& layout = plan.layout();
  std::optional<Shard> shard;
  if (!o.shard.empty()) shard = parse_shard(o.shard);
  const RunRange range = shard ? shard_runs(plan.runs(), *shard) : RunRange{0, plan.runs()};
  std::vector<std::size_t> shown = shown_metrics(layout, o.metric);

  if (o.plot && shard) throw UsageError("--plot with --shard: plot the merged sweep instead");
  if (o.plot) require_plotting("drop --plot");
  check_memory(plan, range, o.threads);
  OutputDirectory output(o.out, "sweep");
  const std::filesystem::path out(o.out);

  const auto started = std::chrono::steady_clock::now();
  ProgressReporter progress("sweep", range.size(), "runs", progress_style(o.quiet));
  const std::vector<SweepRow> rows = run_sweep(
      plan, range, o.threads, [&](const SweepRow& r) { progress.advance(r.summary.diverged); });
  progress.finish();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  SweepReport report{layout, rows, sweep_statistics(layout, rows), std::move(shown)};
  const json config = o.scenario.config.empty() ? json(nullptr) : json(o.scenario.config);
  json j = sweep_json_header(report, config, o.scenario.overrides);
  j["runs"] = runs_json(layout, rows);
  if (shard) {
    j["shard"] = {
        {"index", shard->index},     {"count", shard->count},
        {"first_run", range.begin},  {"end_run", range.end},
        {"total_runs", plan.runs()}, {"fingerprint", fingerprint_text(plan.fingerprint())}};
  } else {
    add_summary_json(j, report);
  }
  write_text_file(output.path() / "sweep.csv",
                  sweep_csv_header(layout) + sweep_csv_rows(layout, rows));
  write_text_file(output.path() / "sweep.json", j.dump(2) + "\n");
  if (layout.is_monte_carlo() && !shard) {
    write_text_file(output.path() / "statistics.csv", statistics_csv(report));
  }
  if (o.plot) render_plots("sweep", output.path(), {"--metric", report.primary_name()});
  output.commit();

  std::size_t diverged = 0;
  for (const SweepRow& r : rows) diverged += r.summary.diverged ? 1 : 0;
  print_done(o, layout, rows.size(), seconds, diverged, out);
  if (!shard) print_summary(report);

  // Every file is written; a run with NaN or Inf makes the whole sweep untrustworthy.
  std::size_t non_finite = 0;
  const SweepRow* first = nullptr;
  for (const SweepRow& r : rows) {
    if (!r.summary.non_finite) continue;
    ++non_finite;
    if (!first) first = &r;
  }
  if (first) {
    throw NonFiniteResult("sweep: " + std::to_string(non_finite) + " of " +
                          std::to_string(rows.size()) +
                          " runs produced non-finite values (divergence_reason non_finite in "
                          "sweep.csv); the first, " +
                          layout.run_label(first->run) + ": " + *first->summary.non_finite);
  }
}

void add_sweep(CLI::App& app) {
  auto options = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Run a scenario over a parameter grid and/or Monte Carlo plant perturbations for several "
      "controllers; write sweep.csv and sweep.json");
  add_scenario_options(*cmd, options->scenario);
  cmd->get_option("--controller")
      ->description(
          "Controllers to run, comma-separated (e.g. ila,ilar); default: the "
          "configuration's controller.kind");
  cmd->add_option("-p,--param", options->params,
                  "Sweep a numeric field: dotted.key=START:STOP:N[:log] (repeatable; the grid is "
                  "the cartesian product, first --param slowest)")
      ->take_all()
      ->allow_extra_args(false);
  cmd->add_option(
      "-m,--metric", options->metric,
      "Metrics summarised on stdout, comma-separated sweep.csv columns; the first picks "
      "the best point (default whole_run.rms)");
  cmd->add_option("-o,--out", options->out,
                  "Output directory, replaced as a whole at the end of a successful run")
      ->required();
  cmd->add_option("-j,--threads", options->threads, "Simulation threads (default 2)")
      ->check(CLI::Range(1u, 256u));
  add_monte_carlo_options(*cmd, options->monte_carlo, "controller and grid point");
  cmd->add_option("--shard", options->shard,
                  "Run only part K of N (1 <= K <= N) of the runs, e.g. 2/8; join the parts "
                  "with `seaforce merge`");
  cmd->add_flag("-q,--quiet", options->quiet, "No progress on stderr");
  cmd->add_flag("--plot", options->plot,
                "Also write sweep_distribution.png and, for one or two --param, sweep_grid.png "
                "(needs Python with matplotlib and numpy)");
  cmd->callback([options] { run(*options); });
}

const CommandRegistration kSweep("sweep", &add_sweep);

}  // namespace
}  // namespace seaforce::cli
