#ifdef SEAFORCE_RT_AVAILABLE

#include "realtime_options.hpp"

#include <algorithm>
#include <memory>
#include <optional>

#include "seaforce/config/scenario_builder.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/rt/settings.hpp"
#include "seaforce/rt/simulated_drive.hpp"

namespace seaforce::cli {
namespace {

using rt::SettingValue;

constexpr std::string_view kTop = "realtime";

struct SectionRow {
  RealtimeSection section;
  std::string_view name;      ///< the key under realtime:
  std::string_view commands;  ///< the commands that read it, for messages and docs
  std::string_view doc;
};

constexpr SectionRow kSectionRows[] = {
    {RealtimeSection::kLink, "link", "`seaforce run` and `seaforce drive-sim`",
     "how the drive's counters are read; both ends of the drive protocol must agree"},
    {RealtimeSection::kRunner, "runner", "`seaforce run`", "its real-time loop"},
    {RealtimeSection::kSupervisor, "supervisor", "`seaforce run`",
     "the safety supervisor's limits (docs/realtime.md#the-safety-supervisor); defaults shown "
     "for the built-in scenario: torque_limit, max_deflection, growth_floor, "
     "reaction_torque_cap and max_sliding_variable follow the scenario's controller"},
    {RealtimeSection::kDriveSim, "drive_sim", "`seaforce drive-sim`",
     "the simulated drive's side of the protocol"},
};

const SectionRow* find_row(std::string_view name) {
  for (const SectionRow& row : kSectionRows) {
    if (row.name == name) return &row;
  }
  return nullptr;
}

const SectionRow& row_of(RealtimeSection section) {
  for (const SectionRow& row : kSectionRows) {
    if (row.section == section) return row;
  }
  throw std::logic_error("a real-time section without a row");
}

rt::SupervisorConfig default_supervisor() {
  const Scenario scenario;
  return rt::supervisor_config_for(scenario, rt::encoder_spec_for(scenario, 32, 0));
}

/// Calls f with the struct that holds section's settings in config.
template <class F>
void with_section(RealtimeConfig& config, rt::SupervisorConfig& supervisor, RealtimeSection section,
                  F f) {
  switch (section) {
    case RealtimeSection::kLink:
      return f(config.link);
    case RealtimeSection::kRunner:
      return f(config.runner);
    case RealtimeSection::kSupervisor:
      return f(supervisor);
    case RealtimeSection::kDriveSim:
      return f(config.drive_sim);
  }
}

std::vector<SettingValue> section_values(RealtimeSection section) {
  RealtimeConfig config;
  rt::SupervisorConfig supervisor = default_supervisor();
  std::vector<SettingValue> values;
  with_section(config, supervisor, section, [&](const auto& s) { values = rt::setting_values(s); });
  return values;
}

std::string help_text(const SettingValue& v, std::string_view section) {
  std::string text(v.spec.doc);
  if (!v.spec.unit.empty()) text += " [" + std::string(v.spec.unit) + "]";
  if (v.type == "integer" || v.type == "number") {
    text += "; " + to_string(v.spec.range, v.type == "integer");
  }
  return text + " (default " + v.text + "; realtime." + std::string(section) + "." + v.path + ")";
}

std::string path_in(const SectionRow& row, std::string_view key) {
  return std::string(kTop) + "." + std::string(row.name) + "." + std::string(key);
}

/// Where the last assignment to path (under realtime.) was given, or "".
std::string origin_of(const std::vector<RealtimeAssignment>& given, std::string_view path) {
  for (auto it = given.rbegin(); it != given.rend(); ++it) {
    if (std::string(kTop) + "." + it->path == path) return it->origin + ": ";
  }
  return {};
}

template <class T>
void check_ranges(const T& settings, const SectionRow& row,
                  const std::vector<RealtimeAssignment>& given) {
  if (const auto e = check_fields(settings, std::string(kTop) + "." + std::string(row.name))) {
    throw ConfigError(origin_of(given, e->path) + e->message());
  }
}

}  // namespace

void add_realtime_options(CLI::App& command, RealtimeCommandOptions& options,
                          std::span<const RealtimeSection> sections) {
  add_scenario_options(command, options.scenario);
  for (const RealtimeSection section : sections) {
    const SectionRow& row = row_of(section);
    for (const SettingValue& v : section_values(section)) {
      if (v.spec.flag.empty()) continue;
      const std::string flag = "--" + std::string(v.spec.flag);
      const std::string path = std::string(row.name) + "." + v.path;
      if (v.type == "boolean") {
        const std::string opposite = v.text == "true" ? "false" : "true";
        command.add_flag_function(
            flag,
            [&options, path, opposite, flag](std::int64_t) {
              options.flags.push_back({path, opposite, flag});
            },
            help_text(v, row.name) + "; sets it " + opposite);
      } else {
        command
            .add_option_function<std::string>(
                flag,
                [&options, path, flag](const std::string& value) {
                  options.flags.push_back({path, value, flag});
                },
                help_text(v, row.name))
            ->type_name(v.type == "integer"  ? "INT"
                        : v.type == "number" ? "FLOAT"
                                             : "NAME");
      }
    }
    if (section == RealtimeSection::kSupervisor) {
      command
          .add_option_function<std::vector<std::string>>(
              "--supervisor",
              [&options](const std::vector<std::string>& assignments) {
                for (const std::string& a : assignments) {
                  const auto eq = a.find('=');
                  if (eq == std::string::npos) {
                    throw ConfigError("--supervisor '" + a + "' is not of the form KEY=VALUE");
                  }
                  std::string key = a.substr(0, eq);
                  if (key.starts_with("supervisor.")) key = key.substr(11);
                  options.flags.push_back(
                      {"supervisor." + key, a.substr(eq + 1), "--supervisor '" + a + "'"});
                }
              },
              "A supervisor limit KEY=VALUE, as realtime.supervisor.KEY (repeatable; "
              "docs/realtime_settings.md)")
          ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    }
  }
  command.add_option("--inject", options.inject,
                     "sim: a sensor fault KIND@START[+LENGTH][=MAGNITUDE] (repeatable)");
}

RealtimeConfig load_realtime(const RealtimeCommandOptions& options, std::string_view command,
                             std::span<const RealtimeSection> sections) {
  ScenarioBuilder builder;
  builder.accept_section(std::string(kTop));
  const LoadedScenario loaded = load_scenario_options(options.scenario, builder);

  std::vector<RealtimeAssignment> given;
  for (const ScenarioBuilder::SectionEntry& e : loaded.entries) {
    given.push_back({e.path.substr(kTop.size() + 1), e.value, e.origin});
  }
  given.insert(given.end(), options.flags.begin(), options.flags.end());

  RealtimeConfig config;
  config.scenario = loaded.scenario;
  rt::SupervisorConfig supervisor = default_supervisor();
  for (const RealtimeAssignment& a : given) {
    const std::string where = a.origin + ": ";
    const auto dot = a.path.find('.');
    const SectionRow* row = find_row(a.path.substr(0, dot));
    if (row == nullptr || dot == std::string::npos) {
      std::string known;
      for (const SectionRow& r : kSectionRows)
        known += (known.empty() ? "" : ", ") + std::string(r.name);
      throw ConfigError(where + "unknown key '" + std::string(kTop) + "." + a.path +
                        "' (realtime: holds the sections " + known + ")");
    }
    if (std::find(sections.begin(), sections.end(), row->section) == sections.end()) {
      throw ConfigError(where + path_in(*row, a.path.substr(dot + 1)) + " is a setting of " +
                        std::string(row->commands) + ": `seaforce " + std::string(command) +
                        "` does not use it (remove it, or use a scenario file per command)");
    }
    try {
      with_section(config, supervisor, row->section, [&](auto& s) {
        rt::set_setting(s, std::string(kTop) + "." + std::string(row->name), a.path.substr(dot + 1),
                        a.value);
      });
    } catch (const ConfigError& e) {
      throw ConfigError(where + e.what());
    }
    if (row->section == RealtimeSection::kSupervisor) config.supervisor.push_back(a);
  }
  for (const RealtimeSection section : sections) {
    const SectionRow& row = row_of(section);
    if (section == RealtimeSection::kSupervisor) continue;  // supervisor_for(): on the backend's
    with_section(config, supervisor, section, [&](const auto& s) { check_ranges(s, row, given); });
  }
  for (const std::string& spec : options.inject) {
    if (!config.sensor_faults.add(rt::parse_sample_fault(spec, "--inject"))) {
      throw ConfigError("--inject: at most " + std::to_string(rt::SampleFaultInjector::kMaxEvents) +
                        " faults");
    }
  }
  return config;
}

rt::SupervisorConfig supervisor_for(const RealtimeConfig& config, const rt::EncoderSpec& encoders) {
  rt::SupervisorConfig supervisor = rt::supervisor_config_for(config.scenario, encoders);
  supervisor.sequence_bits = config.link.sequence_bits;
  const std::string prefix =
      std::string(kTop) + "." + std::string(row_of(RealtimeSection::kSupervisor).name);
  for (const RealtimeAssignment& a : config.supervisor) {
    rt::set_setting(supervisor, prefix, a.path.substr(a.path.find('.') + 1), a.value);
  }
  check_ranges(supervisor, row_of(RealtimeSection::kSupervisor), config.supervisor);
  if (const auto problem = supervisor.validate(prefix)) throw ConfigError(*problem);
  return supervisor;
}

std::string realtime_settings_markdown() {
  std::string md =
      "# Real-time settings\n\n"
      "Generated by `seaforce config-doc --realtime` from the settings' declarations "
      "(`rt/realtime_settings.hpp`, `SupervisorConfig::visit`): do not edit.\n\n"
      "They live in the scenario file's `realtime:` section, one map per section, and each can "
      "be given on the command line: by its flag where it has one, by `--set "
      "realtime.SECTION.KEY=VALUE`, and for the supervisor by `--supervisor KEY=VALUE`. The "
      "command line wins over the file. A section that the command does not read is an error.\n\n"
      "```yaml\nrealtime:\n  runner: {priority: 70, trace_every: 2}\n  supervisor: {missing_limit: "
      "5, reaction: zero_torque}\n```\n";
  for (const SectionRow& row : kSectionRows) {
    md += "\n## realtime." + std::string(row.name) + "\n\nRead by " + std::string(row.commands) +
          ": " + std::string(row.doc) + ".\n\n";
    md += "| key | type | unit | allowed | default | flag | description |\n";
    md += "|---|---|---|---|---|---|---|\n";
    for (const SettingValue& v : section_values(row.section)) {
      const bool number = v.type == "integer" || v.type == "number";
      md += "| `" + v.path + "` | " + v.type + " | " + std::string(v.spec.unit) + " | " +
            (number ? to_string(v.spec.range, v.type == "integer") : std::string()) + " | `" +
            v.text + "` | " + (v.spec.flag.empty() ? "" : "`--" + std::string(v.spec.flag) + "`") +
            " | " + std::string(v.spec.doc) + " |\n";
    }
  }
  return md;
}

}  // namespace seaforce::cli

#endif  // SEAFORCE_RT_AVAILABLE
