// `seaforce reproduce [--out DIR] [--quick]`: runs every experiment of the paper's Section 5 in
// simulation with the shipped configs, then renders the figures with seaforce.plot in one Python
// process (python_plot.hpp) and writes report.md, summary.json, table4.csv/.md and manifest.json.

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "command_registry.hpp"
#include "data_paths.hpp"
#include "output_directory.hpp"
#include "progress_reporter.hpp"
#include "python_plot.hpp"
#include "reproduce/report.hpp"
#include "reproduce/reproduction.hpp"
#include "reproduce/runner.hpp"
#include "seaforce/core/config_error.hpp"
#include "trace_format_option.hpp"

namespace {

namespace fs = std::filesystem;
using seaforce::reproduce::ExperimentResult;

struct Options {
  std::string out = "out/reproduce";
  bool quick = false;
  bool no_plots = false;
  bool quiet = false;
  unsigned jobs = 0;  // 0 = min(2, hardware threads)
  std::string configs;
  std::string model;
  seaforce::io::TraceFormat trace_format = seaforce::io::TraceFormat::kCsv;
};

void run(const Options& options) {
  const auto start = std::chrono::steady_clock::now();
  if (!options.no_plots) seaforce::cli::require_plotting("pass --no-plots");
  seaforce::cli::OutputDirectory output(options.out, "reproduce");
  const fs::path& out = output.path();
  fs::create_directories(out / "traces");

  seaforce::reproduce::PlanSettings plan_settings;
  plan_settings.quick = options.quick;

  seaforce::reproduce::RunnerSettings runner;
  runner.configs_dir =
      options.configs.empty() ? seaforce::cli::configs_dir() : fs::path(options.configs);
  runner.model = options.model;
  if (!runner.model.empty() && !fs::is_regular_file(runner.model)) {
    throw seaforce::ConfigError("--model " + options.model + ": no such file");
  }
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  runner.threads = options.jobs != 0 ? options.jobs : std::min(2u, hardware);

  seaforce::reproduce::Report report;
  report.threads = runner.threads;
  report.model = options.model;
  seaforce::reproduce::Reproduction reproduction(
      {plan_settings, runner.configs_dir, out, options.trace_format, runner.model}, report);
  const auto& plan = reproduction.plan();

  std::size_t runs = 0;
  for (const auto& e : plan) runs += e.runs.size();
  std::cout << "seaforce reproduce" << (options.quick ? " --quick" : "") << ": " << plan.size()
            << " experiments, " << runs << " simulations on " << runner.threads
            << " thread(s), configs from " << runner.configs_dir.string()
            << (options.model.empty() ? "" : ", model " + options.model) << std::endl;

  seaforce::cli::ProgressReporter progress("reproduce", runs, "runs",
                                           seaforce::cli::progress_style(options.quiet));
  runner.on_run_done = [&progress](const seaforce::reproduce::RunResult& r) {
    progress.advance(r.metrics.divergence.diverged);
  };
  std::size_t index = 0;
  std::vector<std::string> non_finite;  // "experiment/run: where"
  auto on_done = [&](ExperimentResult& e) {
    for (const auto& r : e.runs) {
      if (r.non_finite) non_finite.push_back(e.spec->id + "/" + r.spec.id + ": " + *r.non_finite);
    }
    const auto eval_start = std::chrono::steady_clock::now();
    double simulated = 0.0;
    for (const auto& r : e.runs) simulated += r.simulated_seconds;
    reproduction.evaluate(e);
    const double eval =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - eval_start).count();
    report.simulation_wall_seconds += e.wall_seconds;
    report.simulated_seconds += simulated;
    const std::string line =
        fmt::format("[{:2}/{}] {:<10} {:<62} {:6.2f} s  ({} run{}, {:.0f} s simulated)", ++index,
                    plan.size(), e.spec->id, e.spec->title, e.wall_seconds + eval, e.runs.size(),
                    e.runs.size() == 1 ? "" : "s", simulated);
    report.progress.push_back(line);
    progress.message(std::cout, line);
  };
  (void)seaforce::reproduce::run_plan(plan, runner, on_done);
  progress.finish();
  reproduction.finish();

  seaforce::reproduce::write_manifest(out, report);
  seaforce::reproduce::write_table4(out, report.table4);
  double plot_seconds = -1.0;
  if (!options.no_plots) {
    // report.md is written after the figures so that it states their rendering time.
    std::cout << "rendering figures with " << seaforce::cli::python_interpreter() << std::endl;
    plot_seconds = seaforce::cli::render_plots("reproduce", out);
  }
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  seaforce::reproduce::write_report(out, report, total, plot_seconds);
  output.commit();

  std::size_t yes = 0;
  for (const auto& c : report.claims) yes += c.verdict == seaforce::reproduce::Verdict::kYes;
  std::cout << "claims reproduced: " << yes << " of " << report.claims.size() << "; wrote "
            << (output.target() / "report.md").string() << " in " << total << " s" << std::endl;
  if (!non_finite.empty()) {
    throw seaforce::cli::NonFiniteResult(fmt::format(
        "reproduce: {} run(s) produced non-finite values, so the report cannot be trusted; the "
        "first, {}",
        non_finite.size(), non_finite.front()));
  }
  const std::vector<std::string> undetermined = seaforce::reproduce::undetermined_claims(report);
  if (!undetermined.empty()) {
    throw seaforce::cli::NonFiniteResult(fmt::format(
        "reproduce: {} claim(s) rest on a NaN or Inf, so they have no verdict and the report "
        "cannot be trusted; the first, {}",
        undetermined.size(), undetermined.front()));
  }
}

void add_reproduce(CLI::App& app) {
  auto options = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "reproduce",
      "Run every experiment of the paper's Section 5 in simulation and write figures, Table 4 "
      "and a report");
  cmd->add_option("--out", options->out,
                  "Output directory, replaced as a whole at the end of a successful run")
      ->capture_default_str();
  cmd->add_flag("--quick", options->quick, "Shorter runs and a coarser sweep (CI)");
  cmd->add_option("--jobs", options->jobs, "Simulation threads (default: min(2, cores))");
  cmd->add_option("--configs", options->configs,
                  "Directory of the scenario files (default: the shipped configs/)");
  cmd->add_option("--model", options->model,
                  "A partial scenario merged after every scenario file, before each run's "
                  "overrides (e.g. calibrate's calibrated.yaml)");
  seaforce::cli::add_trace_format_option(*cmd, options->trace_format);
  cmd->add_flag("--no-plots", options->no_plots,
                "Skip rendering the PNGs (manifest, CSVs and report only)");
  cmd->add_flag("-q,--quiet", options->quiet, "No progress line on stderr");
  cmd->callback([options] { run(*options); });
}

const seaforce::cli::CommandRegistration kReproduce("reproduce", &add_reproduce);

}  // namespace
