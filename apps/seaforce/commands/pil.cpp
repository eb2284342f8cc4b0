/// seaforce pil --config FILE --controller KIND [--set ...] --target m7|m4 [--firmware ELF]
///              --out DIR
/// Processor-in-the-loop: runs the scenario's closed loop with the controller on the emulated
/// microcontroller (QEMU, the firmware of examples/firmware) and again on the host, and writes
/// DIR/trace.csv and DIR/metrics.json of the target's run, DIR/config.yaml and DIR/pil.json
/// (the comparison, the instructions and stack of update(), flash and RAM; docs/embedded.md).
/// Exit 1 when the target cannot be run or stops answering, 5 when its torque differs from the
/// host's in any bit.

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "build_info_json.hpp"
#include "command_registry.hpp"
#include "output_directory.hpp"
#include "run_metrics.hpp"
#include "scenario_options.hpp"
#include "seaforce/config/field_table.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/io/trace_writer.hpp"
#include "seaforce/pil/pil_run.hpp"

#ifndef SEAFORCE_FIRMWARE_DIR
#define SEAFORCE_FIRMWARE_DIR ""
#endif

namespace seaforce::cli {
namespace {

struct PilOptions {
  ScenarioOptions scenario;
  std::string target = "m7";
  std::string firmware;
  std::string qemu = "qemu-system-arm";
  double reply_timeout = 2.0;
  std::string out;
  bool quiet = false;
};

/// The firmware the desktop build made for a target (cmake/seaforceFirmware.cmake).
std::filesystem::path built_firmware(const std::string& target) {
  return std::filesystem::path(SEAFORCE_FIRMWARE_DIR) / target / "seaforce_pil_firmware.elf";
}

std::string whole(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f", value);
  return text;
}

nlohmann::json report_json(const pil::PilReport& r) {
  return {
      {"target", r.target},
      {"machine", r.machine},
      {"firmware", r.firmware},
      {"samples", r.samples},
      {"bit_identical", r.bit_identical},
      {"differing_samples", r.differing_samples},
      {"max_abs_tau_m_difference", r.max_abs_tau_m_difference},
      {"target_failed", r.target_failed},
      {"failure", r.failure},
      {"update_instructions",
       {{"mean", r.instructions_mean},
        {"max", r.instructions_max},
        {"method",
         "SysTick ticks around sf_controller_update() under QEMU -icount, minus the ticks of an "
         "empty timed interval, divided by the ticks per instruction of a calibration loop of a "
         "known instruction count"},
        {"ticks_per_instruction", r.ticks_per_instruction},
        {"timing_overhead_ticks", r.timing_overhead_ticks}}},
      {"update_stack_bytes", r.stack_bytes},
      {"firmware_size",
       {{"flash_bytes", r.size.flash_bytes},
        {"ram_bytes", r.size.ram_bytes},
        {"stack_reserved_bytes", r.size.stack_bytes}}},
      {"qemu_exit_code", r.qemu_exit_code},
  };
}

void run(const PilOptions& options) {
  const Scenario scenario = load_scenario_options(options.scenario);  // ConfigError: exit 2
  pil::PilSettings settings;
  settings.target = options.target;
  (void)pil::machine_of_target(options.target);  // refuses a bad --target before any work
  settings.qemu.qemu = options.qemu;
  settings.qemu.reply_timeout = options.reply_timeout;
  settings.qemu.firmware = options.firmware.empty() ? built_firmware(options.target)
                                                    : std::filesystem::path(options.firmware);
  OutputDirectory output(options.out, "pil");
  const pil::PilResult result = pil::run_pil(scenario, settings);

  const std::string effective = to_yaml(result.target.scenario);
  io::write_trace(output.path() / "trace.csv", result.target.trace, io::TraceFormat::kCsv,
                  {effective});
  nlohmann::json metrics = run_metrics_json(result.target.scenario, result.target.trace);
  metrics["build"] = build_info_json();
  write_text_file(output.path() / "metrics.json", metrics.dump(2) + "\n");
  write_text_file(output.path() / "config.yaml", effective);
  nlohmann::json report = report_json(result.report);
  report["controller"] = get_field(scenario, "controller.kind");
  report["build"] = build_info_json();
  write_text_file(output.path() / "pil.json", report.dump(2) + "\n");
  output.commit();

  const pil::PilReport& r = result.report;
  if (r.target_failed) {
    throw ExitFailure("pil: the target failed: " + r.failure + " (" + output.target().string() +
                          " holds the run up to there)",
                      kExitRuntime);
  }
  if (!r.bit_identical) {
    throw ExitFailure("pil: tau_m on the target differs from the host's in " +
                          std::to_string(r.differing_samples) + " of " + std::to_string(r.samples) +
                          " periods, by up to " + format_number(r.max_abs_tau_m_difference) + " Nm",
                      kExitNoResult);
  }
  if (!options.quiet) {
    std::cout << "seaforce: pil: " << report["controller"].get<std::string>() << " on " << r.target
              << " (" << r.machine << "): tau_m bit-identical to the host over " << r.samples
              << " periods; update() " << format_number(r.instructions_mean)
              << " instructions mean, " << format_number(r.instructions_max) << " max, "
              << r.stack_bytes << " B stack; firmware " << r.size.flash_bytes << " B flash, "
              << r.size.ram_bytes << " B RAM; wrote " << (output.target() / "").string()
              << "{trace.csv, metrics.json, config.yaml, pil.json}\n";
  }
}

void add_pil(CLI::App& app) {
  auto options = std::make_shared<PilOptions>();
  CLI::App* cmd = app.add_subcommand(
      "pil",
      "Processor-in-the-loop: the controller on an emulated Cortex-M (QEMU) against the "
      "simulated plant, compared with the host");
  add_scenario_options(*cmd, options->scenario);
  cmd->add_option("--target", options->target,
                  "m7 (Cortex-M7, double FPU, QEMU mps2-an500) or m4 (Cortex-M4, single FPU, "
                  "QEMU mps2-an386)")
      ->check(CLI::IsMember({"m7", "m4"}));
  cmd->add_option("--firmware", options->firmware,
                  "The firmware ELF (default: the one the build made for --target)");
  cmd->add_option("--qemu", options->qemu, "The emulator (default: qemu-system-arm on PATH)");
  cmd->add_option("--reply-timeout", options->reply_timeout,
                  "Seconds the firmware has to answer each frame; then the run stops (exit 1)")
      ->check(CLI::Range(0.01, 60.0));
  cmd->add_option("-o,--out", options->out,
                  "Output directory, replaced as a whole at the end of a successful run")
      ->required();
  cmd->add_flag("-q,--quiet", options->quiet, "Print nothing on success");
  cmd->callback([options] { run(*options); });
}

const CommandRegistration kPil("pil", &add_pil);

}  // namespace
}  // namespace seaforce::cli
