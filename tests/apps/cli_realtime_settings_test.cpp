// The real-time settings of `seaforce run` and `seaforce drive-sim`: read from the scenario
// file's realtime: section, overridden by their flags, checked against their declarations, and
// refused by a command that does not read them.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_support_test.hpp"

namespace seaforce::testing {
namespace {

const std::filesystem::path kRepository = SEAFORCE_SOURCE_DIR;

// A short run that tolerates a loaded machine's stalls (as tests/rt/cli_smoke.sh does) and
// takes no real-time privileges.
std::vector<std::string> short_run(const ScratchDir& dir, const std::string& config) {
  return {"run",
          "--hardware",
          "sim",
          "--config",
          config,
          "--duration",
          "0.2",
          "--quiet",
          "--allow-fault-exit-zero",
          "--out",
          (dir.path() / "trace.csv").string(),
          "--json",
          (dir.path() / "report.json").string()};
}

const char* const kFile = R"(name: rt_settings
realtime:
  runner:
    priority: 0
    lock_memory: false
    trace_every: 10
  supervisor:
    watchdog_timeout: 1
    missing_limit: 7
    reaction: zero_torque
)";

nlohmann::json report(const ScratchDir& dir) {
  return nlohmann::json::parse(read_file(dir.path() / "report.json"));
}

TEST(CliRealtimeSettings, TheScenarioFilesSettingsTakeEffect) {
  ScratchDir dir("rt_settings_file");
  const auto config = dir.path() / "rt.yaml";
  write_file(config, kFile);
  const CommandResult r = run_seaforce(short_run(dir, config.string()), dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = report(dir);
  EXPECT_EQ(j["supervisor"]["config"]["missing_limit"], "7");
  EXPECT_EQ(j["supervisor"]["config"]["reaction"], "zero_torque");
  EXPECT_EQ(j["supervisor"]["config"]["watchdog_timeout"], "1");
  EXPECT_FALSE(j["realtime"]["sched_fifo"].get<bool>());
  EXPECT_FALSE(j["realtime"]["memory_locked"].get<bool>());
  // Every 10th period traced.
  const auto cycles = j["cycles"].get<std::uint64_t>();
  const auto records = j["trace"]["records"].get<std::uint64_t>();
  ASSERT_GT(cycles, 100u);
  EXPECT_NEAR(static_cast<double>(records), static_cast<double>(cycles) / 10.0, 1.0);
}

TEST(CliRealtimeSettings, AFlagOverridesTheFile) {
  ScratchDir dir("rt_settings_flag");
  const auto config = dir.path() / "rt.yaml";
  write_file(config, kFile);
  std::vector<std::string> args = short_run(dir, config.string());
  for (const std::string a :
       {"--trace-every", "1", "--supervisor", "missing_limit=9", "--reaction", "damping"}) {
    args.push_back(a);
  }
  const CommandResult r = run_seaforce(args, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = report(dir);
  EXPECT_EQ(j["supervisor"]["config"]["missing_limit"], "9");
  EXPECT_EQ(j["supervisor"]["config"]["reaction"], "damping");
  EXPECT_EQ(j["trace"]["records"].get<std::uint64_t>(), j["cycles"].get<std::uint64_t>());
}

TEST(CliRealtimeSettings, AnOutOfRangeValueNamesTheFieldTheRangeAndWhereItWasSet) {
  ScratchDir dir("rt_settings_range");
  const auto config = dir.path() / "rt.yaml";
  write_file(config, "realtime:\n  supervisor:\n    missing_limit: -1\n");
  CommandResult r = run_seaforce(short_run(dir, config.string()), dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("rt.yaml:3: realtime.supervisor.missing_limit = -1 is out of range: "
                       "allowed [0, 100000000] samples"),
            std::string::npos)
      << r.err;

  write_file(config, "name: ok\n");
  std::vector<std::string> args = short_run(dir, config.string());
  args.insert(args.end(), {"--trace-every", "0"});
  r = run_seaforce(args, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--trace-every: realtime.runner.trace_every = 0 is out of range: allowed "
                       "[1, 1000000] periods"),
            std::string::npos)
      << r.err;
}

TEST(CliRealtimeSettings, ASettingOfAnotherCommandIsAnError) {
  ScratchDir dir("rt_settings_unused");
  const auto config = dir.path() / "rt.yaml";
  write_file(config, kFile);
  // drive-sim does not run the supervisor.
  CommandResult r = run_seaforce({"drive-sim", "--config", config.string(), "--key-file",
                                  (dir.path() / "none.key").string(), "--duration", "0.1"},
                                 dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("realtime.runner.priority is a setting of `seaforce run`: `seaforce "
                       "drive-sim` does not use it"),
            std::string::npos)
      << r.err;
  // run does not play the drive.
  write_file(config, "realtime:\n  drive_sim: {watchdog_periods: 60}\n");
  r = run_seaforce(short_run(dir, config.string()), dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("realtime.drive_sim.watchdog_periods is a setting of `seaforce drive-sim`"),
            std::string::npos)
      << r.err;
  // simulate runs nothing in real time.
  write_file(config, kFile);
  r = run_seaforce(
      {"simulate", "--config", config.string(), "--out", (dir.path() / "sim.csv").string()},
      dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown key 'realtime'"), std::string::npos) << r.err;
  // An unknown key of a section is named with the known ones.
  write_file(config, "realtime:\n  runner: {priorty: 3}\n");
  r = run_seaforce(short_run(dir, config.string()), dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown key 'realtime.runner.priorty' (known: priority, cpu"),
            std::string::npos)
      << r.err;
}

// The drive's safety timeouts are bounded to 0.1 s of periods; beyond it only with the loud
// override, which warns and is recorded in the report.
TEST(CliRealtimeSettings, DriveSafetyTimeoutsAreBoundedUnlessTheUnsafeOverrideIsGiven) {
  ScratchDir dir("rt_settings_timeouts");
  const std::string key = (dir.path() / "drive.key").string();
  ASSERT_EQ(run_seaforce({"keygen", key}, dir.path()).exit_code, 0);
  const std::vector<std::string> drive = {"drive-sim",   "--key-file", key,   "--bind",
                                          "127.0.0.1:0", "--duration", "0.05"};
  for (const std::string flag : {"--watchdog-periods", "--max-feedback-lag"}) {
    std::vector<std::string> args = drive;
    args.insert(args.end(), {flag, "1000000"});
    const CommandResult r = run_seaforce(args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << flag;
    EXPECT_NE(r.err.find("(" + flag +
                         ") = 1000000 is out of range: allowed [1, 300] periods (0.1 s "
                         "at 3000 Hz); a bench that needs more gives --unsafe-long-timeouts"),
              std::string::npos)
        << r.err;
  }
  std::vector<std::string> args = drive;
  const auto report = dir.path() / "drive.json";
  args.insert(args.end(), {"--watchdog-periods", "1000000", "--unsafe-long-timeouts", "--quiet",
                           "--json", report.string()});
  const CommandResult r = run_seaforce(args, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: UNSAFE: drive_sim.watchdog_periods = 1000000 periods holds a "
                       "command for up to 333.333 s"),
            std::string::npos)
      << r.err;
  const nlohmann::json j = nlohmann::json::parse(read_file(report));
  EXPECT_EQ(j["safety_timeouts"]["unsafe_long_timeouts"], true);
  EXPECT_EQ(j["safety_timeouts"]["warnings"].size(), 1u);
  EXPECT_NEAR(j["safety_timeouts"]["worst_case_command_hold_s"].get<double>(), 333.3338, 1e-3);
}

// docs/realtime_settings.md is generated from the declarations.
TEST(CliRealtimeSettings, TheReferenceIsUpToDate) {
  ScratchDir dir("rt_settings_doc");
  const CommandResult r = run_seaforce({"config-doc", "--realtime"}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("| `missing_limit` | integer | samples | [0, 100000000] | `30` |"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(read_file(kRepository / "docs" / "realtime_settings.md"), r.out)
      << "regenerate: seaforce config-doc --realtime > docs/realtime_settings.md";
}

}  // namespace
}  // namespace seaforce::testing

namespace seaforce::testing {
namespace {

// docs/drive_protocol.md is generated from the layout declaration that the encoder uses
// (tests/rt/drive_protocol_doc_test.cpp checks the committed file against encoded datagrams).
TEST(CliRealtimeSettings, TheWireFormatReferenceIsUpToDate) {
  ScratchDir dir("protocol_doc");
  const CommandResult r = run_seaforce({"config-doc", "--protocol"}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(kRepository / "docs" / "drive_protocol.md"), r.out)
      << "regenerate: seaforce config-doc --protocol > docs/drive_protocol.md";
}

}  // namespace
}  // namespace seaforce::testing
