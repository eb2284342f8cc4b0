/// seaforce export-firmware [--config FILE] [--controller KIND] [--set key=value]... --out DIR
/// Configures the scenario's controller on the host, as `simulate` would (the same field-named
/// errors, exit 2), and writes what a drive's firmware needs to run it bit for bit
/// (embedded/firmware_export.hpp, docs/embedded.md): DIR/seaforce_params.h (C99),
/// DIR/seaforce_law.hpp (C++) and DIR/controller.yaml (the section sf_image_from_yaml() reads).

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "output_directory.hpp"
#include "scenario_options.hpp"
#include "seaforce/control/any_controller.hpp"
#include "seaforce/embedded/firmware_export.hpp"

namespace seaforce::cli {
namespace {

struct ExportFirmwareOptions {
  ScenarioOptions scenario;
  std::string out;
  bool quiet = false;
};

/// The command line after --config, as the headers record it.
std::vector<std::string> settings_of(const ScenarioOptions& options) {
  std::vector<std::string> settings;
  if (!options.controller.empty()) settings.push_back("--controller " + options.controller);
  for (const std::string& o : options.overrides) settings.push_back("--set " + o);
  return settings;
}

void run(const ExportFirmwareOptions& options) {
  const Scenario scenario = load_scenario_options(options.scenario);  // ConfigError: exit 2
  OutputDirectory output(options.out, "export-firmware");
  const AnyController controller =
      make_controller(scenario.controller, scenario.sim.control_period());
  const FirmwareFiles files = export_firmware(
      controller,
      {options.scenario.config, settings_of(options.scenario), scenario.sim.control_rate});
  write_text_file(output.path() / kParamsHeaderName, files.params_header);
  write_text_file(output.path() / kLawHeaderName, files.law_header);
  write_text_file(output.path() / kControllerYamlName, files.controller_yaml);
  output.commit();
  if (!options.quiet) {
    std::cout << "seaforce: export-firmware: " << to_string(controller.kind()) << " at "
              << scenario.sim.control_rate << " Hz, " << controller.image().count
              << " numbers; wrote " << (output.target() / "").string() << "{" << kParamsHeaderName
              << ", " << kLawHeaderName << ", " << kControllerYamlName << "}\n";
  }
}

void add_export_firmware(CLI::App& app) {
  auto options = std::make_shared<ExportFirmwareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export-firmware",
      "Configure the controller on the host; write seaforce_params.h, seaforce_law.hpp and "
      "controller.yaml for a drive's firmware");
  add_scenario_options(*cmd, options->scenario);
  cmd->add_option("-o,--out", options->out,
                  "Output directory, replaced as a whole at the end of a successful export")
      ->required();
  cmd->add_flag("-q,--quiet", options->quiet, "Print nothing on success");
  cmd->callback([options] { run(*options); });
}

const CommandRegistration kExportFirmware("export-firmware", &add_export_firmware);

}  // namespace
}  // namespace seaforce::cli
