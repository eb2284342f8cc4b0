#pragma once
/// The options `seaforce run` and `seaforce drive-sim` share: the scenario, the real-time
/// settings (rt/realtime_settings.hpp, SupervisorConfig) and the sensor faults. A setting is read,
/// in this order, from the scenario file's `realtime:` section, from `--set realtime.X.Y=V`, and
/// from its flag (declared with the field: `--priority`, `--no-mlock`, ...) or, for the
/// supervisor, `--supervisor KEY=VALUE`. A `realtime:` key of a section the command does not use
/// is an error naming the section's command; every value is checked against its declaration.
///
///   auto o = std::make_shared<RealtimeCommandOptions>();
///   add_realtime_options(*cmd, *o, kRunSections);
///   cmd->callback([o] { RealtimeConfig c = load_realtime(*o, "run", kRunSections); ... });

#ifdef SEAFORCE_RT_AVAILABLE

#include <CLI/CLI.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "scenario_options.hpp"
#include "seaforce/rt/realtime_settings.hpp"
#include "seaforce/rt/safety_supervisor.hpp"
#include "seaforce/rt/sample_fault_injector.hpp"
#include "seaforce/sim/scenario.hpp"

namespace seaforce::cli {

/// The sections of `realtime:`, each read by the commands named in realtime_options.cpp.
enum class RealtimeSection { kLink, kRunner, kSupervisor, kDriveSim };

inline constexpr RealtimeSection kRunSections[] = {RealtimeSection::kLink, RealtimeSection::kRunner,
                                                   RealtimeSection::kSupervisor};
inline constexpr RealtimeSection kDriveSimSections[] = {RealtimeSection::kLink,
                                                        RealtimeSection::kDriveSim};

/// One value given for a setting: its path under `realtime.`, the text and where it was given.
struct RealtimeAssignment {
  std::string path;  ///< "runner.priority"
  std::string value;
  std::string origin;  ///< "configs/x.yaml:12", "--priority"
};

struct RealtimeCommandOptions {
  ScenarioOptions scenario;
  std::vector<RealtimeAssignment> flags;  ///< from the settings' flags, in the order given
  std::vector<std::string> inject;        ///< --inject KIND@START[+LENGTH][=MAGNITUDE]
};

/// Everything a command reads before it starts: the scenario and its settings.
struct RealtimeConfig {
  Scenario scenario;
  rt::LinkSettings link;
  rt::RunnerSettings runner;
  rt::DriveSimSettings drive_sim;
  /// Applied on top of the defaults that follow the scenario and the backend (supervisor_for()).
  std::vector<RealtimeAssignment> supervisor;
  rt::SampleFaultInjector sensor_faults;
};

/// Adds --config/--controller/--set, --inject, and the flag of every field of these sections
/// (and --supervisor for the supervisor's).
void add_realtime_options(CLI::App& command, RealtimeCommandOptions& options,
                          std::span<const RealtimeSection> sections);

/// Loads the scenario with its `realtime:` section and applies every setting in order. Throws
/// ConfigError naming where a value was given, its path, value and allowed range; a key of a
/// section not in `sections` is refused, naming the commands that read it.
[[nodiscard]] RealtimeConfig load_realtime(const RealtimeCommandOptions& options,
                                           std::string_view command,
                                           std::span<const RealtimeSection> sections);

/// The supervisor's limits: supervisor_config_for(scenario, encoders), the link's sequence
/// width, then config.supervisor in order, validated (ConfigError).
[[nodiscard]] rt::SupervisorConfig supervisor_for(const RealtimeConfig& config,
                                                  const rt::EncoderSpec& encoders);

/// The Markdown reference of every real-time setting (docs/realtime_settings.md).
[[nodiscard]] std::string realtime_settings_markdown();

}  // namespace seaforce::cli

#endif  // SEAFORCE_RT_AVAILABLE
