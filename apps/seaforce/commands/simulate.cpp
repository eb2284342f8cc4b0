/// seaforce simulate --config FILE.yaml [--controller NAME] [--set key=value]... --out DIR
/// Runs one closed-loop simulation and writes DIR/trace.csv (or trace.h5 with --trace-format
/// hdf5), DIR/metrics.json and DIR/config.yaml (the effective configuration: `--config
/// DIR/config.yaml` repeats the run exactly).

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "command_registry.hpp"
#include "run_metrics.hpp"
#include "scenario_options.hpp"
#include "seaforce/config/field_table.hpp"
#include "seaforce/config/scenario_yaml.hpp"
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
};

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  out.flush();
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
}

std::string rounded(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3g", value);
  return buffer;
}

void run(const SimulateOptions& options) {
  const Scenario scenario = load_scenario_options(options.scenario);  // ConfigError: exit 2
  const std::filesystem::path out(options.out);
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (error || !std::filesystem::is_directory(out)) {
    throw std::runtime_error(out.string() + ": cannot create the output directory" +
                             (error ? ": " + error.message() : std::string()));
  }
  const SimulationResult result = simulate(scenario);
  const std::string effective = to_yaml(result.scenario);
  const std::filesystem::path trace_file = out / io::trace_file_name(options.trace_format);
  io::write_trace(trace_file, result.trace, options.trace_format, {effective});
  const nlohmann::json metrics = run_metrics_json(result.scenario, result.trace);
  write_text(out / "metrics.json", metrics.dump(2) + "\n");
  write_text(out / "config.yaml", effective);
  if (!options.quiet) {
    const auto& error_rms = metrics["whole_run"]["error"]["rms"];
    std::cout << "seaforce: " << result.scenario.name << " with "
              << get_field(result.scenario, "controller.kind") << ": " << result.trace.size()
              << " samples, RMS error "
              << (error_rms.is_number() ? rounded(error_rms.get<double>()) : "n/a") << " Nm; wrote "
              << trace_file.string() << ", metrics.json, config.yaml\n";
  }
}

void add_simulate(CLI::App& app) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Run one closed-loop simulation; write trace.csv, metrics.json, config.yaml");
  add_scenario_options(*cmd, options->scenario);
  add_trace_format_option(*cmd, options->trace_format);
  cmd->add_option("-o,--out", options->out, "Output directory (created if missing)")->required();
  cmd->add_flag("-q,--quiet", options->quiet, "Print nothing on success");
  cmd->callback([options] { run(*options); });
}

const CommandRegistration kSimulate("simulate", &add_simulate);

}  // namespace
}  // namespace seaforce::cli
