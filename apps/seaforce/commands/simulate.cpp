/// seaforce simulate --config FILE.yaml [--controller NAME] [--set key=value]... --out DIR [--plot]
/// Runs one closed-loop simulation and writes DIR/trace.csv (or trace.h5 with --trace-format
/// hdf5), DIR/metrics.json and DIR/config.yaml (the effective configuration: `--config
/// DIR/config.yaml` repeats the run exactly); with --plot also DIR/four_panel.png
/// (seaforce.plot, python_plot.hpp). Ends with a one-line summary. A run that produced NaN or Inf
/// still writes its files, then exits with kExitNonFinite (exit_codes.hpp) saying where.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "build_info_json.hpp"
#include "command_registry.hpp"
#include "output_directory.hpp"
#include "python_plot.hpp"
#include "run_metrics.hpp"
#include "scenario_options.hpp"
#include "seaforce/config/field_table.hpp"
#include "seaforce/config/run_memory.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/io/trace_writer.hpp"
#include "seaforce/sim/closed_loop.hpp"
#include "trace_format_option.hpp"

namespace seaforce::cli {
namespace {

struct SimulateOptions {
  ScenarioOptions scenario;
  std::string out;
  io::TraceFormat trace_format = io::TraceFormat::kCsv;
  bool quiet = false;
  bool plot = false;
};

std::string rounded(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.4g", value);
  return buffer;
}

std::string metric_text(const nlohmann::json& value) {
  return value.is_number() ? rounded(value.get<double>()) : "n/a";
}

// "seaforce: simulate: NAME with KIND: RMS error X Nm, max Y Nm, not diverged; wrote DIR/{...}"
std::string summary_line(const SimulationResult& result, const nlohmann::json& metrics,
                         const std::filesystem::path& out, const std::string& files) {
  const nlohmann::json none;
  const nlohmann::json error =
      metrics.value("whole_run", nlohmann::json::object()).value("error", none);
  const nlohmann::json divergence = metrics.value("divergence", none);
  std::string line = "seaforce: simulate: " + result.scenario.name + " with " +
                     get_field(result.scenario, "controller.kind") + ": RMS error " +
                     metric_text(error.value("rms", none)) + " Nm, max " +
                     metric_text(error.value("max_abs", none)) + " Nm, ";
  if (divergence.is_object() && divergence.value("diverged", false)) {
    line += "DIVERGED (" + divergence.value("reason", std::string("?")) + " at " +
            metric_text(divergence.value("time", none)) + " s)";
  } else if (divergence.is_object()) {
    line += "not diverged";
  } else {
    line += "divergence not assessed";
  }
  return line + "; wrote " + (out / "").string() + "{" + files + "}";
}

void run(const SimulateOptions& options) {
  const Scenario scenario = load_scenario_options(options.scenario);  // ConfigError: exit 2
  if (options.plot) require_plotting("drop --plot");
  check_memory_for_runs(scenario, 1, "the simulation");
  OutputDirectory output(options.out, "simulate");
  const std::filesystem::path out(options.out);
  const SimulationResult result = simulate(scenario);
  const std::string effective = to_yaml(result.scenario);
  const std::filesystem::path trace_name = io::trace_file_name(options.trace_format);
  io::write_trace(output.path() / trace_name, result.trace, options.trace_format, {effective});
  nlohmann::json metrics = run_metrics_json(result.scenario, result.trace);
  metrics["build"] = build_info_json();
  write_text_file(output.path() / "metrics.json", metrics.dump(2) + "\n");
  write_text_file(output.path() / "config.yaml", effective);
  std::string files = trace_name.string() + ", metrics.json, config.yaml";
  if (options.plot) {
    std::vector<std::string> args = {
        "--title", result.scenario.name + ": " + get_field(result.scenario, "controller.kind")};
    if (result.scenario.human.schedule == HumanSchedule::kHoldRelease) {
      args.insert(args.end(),
                  {"--release-time", format_number(result.scenario.human.release_time)});
    }
    render_plots("simulate", output.path(), args);
    files += ", four_panel.png";
  }
  output.commit();
  if (const auto bad = describe_non_finite(result.trace)) {
    throw NonFiniteResult("simulate: the run produced non-finite values, first " + *bad +
                          "; the files in " + output.target().string() +
                          " are kept for inspection");
  }
  if (!options.quiet) std::cout << summary_line(result, metrics, out, files) << "\n";
}

void add_simulate(CLI::App& app) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Run one closed-loop simulation; write trace.csv, metrics.json, config.yaml");
  add_scenario_options(*cmd, options->scenario);
  add_trace_format_option(*cmd, options->trace_format);
  cmd->add_option("-o,--out", options->out,
                  "Output directory, replaced as a whole at the end of a successful run")
      ->required();
  cmd->add_flag("-q,--quiet", options->quiet, "Print nothing on success");
  cmd->add_flag("--plot", options->plot,
                "Also write DIR/four_panel.png (needs Python with matplotlib and numpy)");
  cmd->callback([options] { run(*options); });
}

const CommandRegistration kSimulate("simulate", &add_simulate);

}  // namespace
}  // namespace seaforce::cli
