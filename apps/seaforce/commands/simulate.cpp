/// seaforce simulate --config FILE.yaml [--controller NAME] [--set key=value]... --out DIR [--plot]
/// Runs one closed-loop simulation and writes DIR/trace.csv, DIR/metrics.json and DIR/config.yaml
/// (the effective configuration: `--config DIR/config.yaml` repeats the run exactly); with --plot
/// also DIR/four_panel.png (seaforce.plot, python_plot.hpp). Ends with a one-line summary.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "python_plot.hpp"
#include "run_metrics.hpp"
#include "scenario_options.hpp"
#include "seaforce/config/field_table.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/sim/closed_loop.hpp"
#include "trace_csv.hpp"

namespace seaforce::cli {
namespace {

struct SimulateOptions {
  ScenarioOptions scenario;
  std::string out;
  bool quiet = false;
  bool plot = false;
};

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  out.flush();
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
}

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
  const std::filesystem::path out(options.out);
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (error || !std::filesystem::is_directory(out)) {
    throw std::runtime_error(out.string() + ": cannot create the output directory" +
                             (error ? ": " + error.message() : std::string()));
  }
  const SimulationResult result = simulate(scenario);
  write_trace_csv(out / "trace.csv", result.trace);
  const nlohmann::json metrics = run_metrics_json(result.scenario, result.trace);
  write_text(out / "metrics.json", metrics.dump(2) + "\n");
  write_text(out / "config.yaml", to_yaml(result.scenario));
  std::string files = "trace.csv, metrics.json, config.yaml";
  if (options.plot) {
    std::vector<std::string> args = {
        "--title", result.scenario.name + ": " + get_field(result.scenario, "controller.kind")};
    if (result.scenario.human.schedule == HumanSchedule::kHoldRelease) {
      args.insert(args.end(),
                  {"--release-time", format_number(result.scenario.human.release_time)});
    }
    render_plots("simulate", out, args);
    files += ", four_panel.png";
  }
  if (!options.quiet) std::cout << summary_line(result, metrics, out, files) << "\n";
}

void add_simulate(CLI::App& app) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Run one closed-loop simulation; write trace.csv, metrics.json, config.yaml");
  add_scenario_options(*cmd, options->scenario);
  cmd->add_option("-o,--out", options->out, "Output directory (created if missing)")->required();
  cmd->add_flag("-q,--quiet", options->quiet, "Print nothing on success");
  cmd->add_flag("--plot", options->plot,
                "Also write DIR/four_panel.png (needs Python with matplotlib and numpy)");
  cmd->callback([options] { run(*options); });
}

const CommandRegistration kSimulate("simulate", &add_simulate);

}  // namespace
}  // namespace seaforce::cli
