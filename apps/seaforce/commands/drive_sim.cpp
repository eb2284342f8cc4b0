/// seaforce drive-sim --config FILE.yaml --key-file KEY [--bind 127.0.0.1:47300] [--duration S]
///                    [faults]
/// Plays drive + SEA + human (SimulatedSea) on the other side of the drive protocol, for
/// `seaforce run --hardware udp` with the same key file (`seaforce keygen KEY` makes one).
/// Loopback only unless --allow-network. Injectable, seeded
/// faults: packet loss, duplication, corruption and delay in either direction, and scheduled
/// sensor faults (--inject). docs/realtime.md describes the protocol and the clocking.

#ifdef SEAFORCE_RT_AVAILABLE

#include <atomic>
#include <csignal>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "build_info_json.hpp"
#include "command_registry.hpp"
#include "output_directory.hpp"
#include "realtime_options.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/rt/drive_simulator.hpp"
#include "seaforce/rt/periodic_timer.hpp"
#include "seaforce/rt/protocol_key.hpp"
#include "seaforce/rt/realtime_thread.hpp"
#include "seaforce/rt/sample_fault_injector.hpp"

namespace seaforce::cli {
namespace {

using namespace seaforce::rt;

struct DriveSimOptions {
  RealtimeCommandOptions realtime;  // the scenario, the real-time settings, --inject
  std::string bind = "127.0.0.1:" + std::to_string(kDefaultDrivePort);
  bool allow_network = false;
  std::string key_file;
  double duration = 0.0;
  std::string port_file;
  std::string json;
  LinkFaultOptions feedback;
  LinkFaultOptions command;
  bool seed_given = false;
  std::uint64_t seed = 0;
  bool quiet = false;
};

std::atomic<bool> g_stop{false};
extern "C" void on_drive_signal(int) { g_stop.store(true); }

nlohmann::json to_json(const LinkFaultCounters& c) {
  return {{"submitted", c.submitted}, {"lost", c.lost},       {"duplicated", c.duplicated},
          {"corrupted", c.corrupted}, {"delayed", c.delayed}, {"queue_full", c.queue_full}};
}

nlohmann::json to_json(const DriveCounters& c) {
  nlohmann::json dropped;
  for (std::size_t i = 1; i < kParseStatusCount; ++i) {
    dropped[std::string(to_string(static_cast<ParseStatus>(i)))] = c.link.dropped[i];
  }
  return {{"steps", c.steps},
          {"steps_on_command", c.steps_on_command},
          {"steps_on_timeout", c.steps_on_timeout},
          {"feedback_sent", c.feedback_sent},
          {"feedback_dropped_by_sensor_fault", c.feedback_dropped},
          {"watchdog_trips", c.watchdog_trips},
          {"ack_lag_trips", c.ack_lag_trips},
          {"handshakes",
           {{"hellos", c.session.hellos},
            {"challenges", c.session.challenges},
            {"stale_challenges", c.session.stale_challenges},
            {"replayed_hellos", c.session.replayed_hellos},
            {"refused", c.session.handshakes_refused},
            {"sessions", c.link.sessions},
            {"closes", c.session.closes}}},
          {"commands",
           {{"received", c.link.datagrams},
            {"accepted", c.link.accepted},
            {"dropped", dropped},
            {"dropped_total", c.link.dropped_total()},
            {"foreign", c.link.foreign},
            {"lost", c.link.lost},
            {"duplicates", c.link.duplicates},
            {"old", c.link.old}}},
          {"datagrams_sent", c.link.sent},
          {"send_errors", c.link.send_errors},
          {"feedback_faults", to_json(c.feedback_faults)},
          {"command_faults", to_json(c.command_faults)}};
}

void run(DriveSimOptions o) {
  const RealtimeConfig settings = load_realtime(o.realtime, "drive-sim", kDriveSimSections);
  const Scenario& scenario = settings.scenario;
  DriveSimulatorOptions d;
  d.bind = parse_endpoint(o.bind, "--bind");
  d.allow_non_loopback = o.allow_network;
  d.key = read_key_file(o.key_file, "--key-file");
  d.watchdog_periods = settings.drive_sim.watchdog_periods;
  d.max_feedback_lag = settings.drive_sim.max_feedback_lag;
  d.unsafe_long_timeouts = settings.drive_sim.unsafe_long_timeouts;
  const std::uint64_t seed = o.seed_given ? o.seed : scenario.sim.seed;
  o.feedback.seed = seed;
  o.command.seed = seed ^ 0x5EAF0C3Eull;  // an independent stream for the other direction
  d.feedback_faults = o.feedback;
  d.command_faults = o.command;
  d.drive.counter_bits = settings.link.counter_bits;
  d.drive.counter_offset = settings.link.counter_offset;
  d.drive.sequence_bits = settings.link.sequence_bits;
  d.drive.sequence_offset = settings.drive_sim.sequence_offset;
  d.drive.faults = settings.sensor_faults;
  // The runner's range: a NaN or a huge value would otherwise run for ever.
  Validator("drive-sim").in_range("--duration", o.duration, 0.0, 1e7, "s").throw_if_invalid();
  DriveSimulator drive(scenario, d);
  // Loud whatever --quiet says: a safety timeout beyond its bound is the operator's decision.
  for (const std::string& w : drive.warnings()) std::cerr << "warning: " << w << std::endl;

  RealtimeStatus status;
  RealtimeOptions realtime;
  realtime.priority = settings.drive_sim.priority;
  realtime.cpu = settings.drive_sim.cpu;
  realtime.lock_memory = false;
  make_current_thread_realtime(realtime, status);
  if (!o.port_file.empty()) {
    replace_file(o.port_file, std::to_string(drive.port()) + "\n");
  }
  if (!o.quiet) {
    std::cout << "seaforce drive-sim: " << scenario.name << " listening on " << d.bind.host << ":"
              << drive.port() << " at " << scenario.sim.control_rate << " Hz"
              << (o.feedback.any() || o.command.any() ? ", with packet faults" : "")
              << (d.drive.faults.size() > 0 ? ", with sensor faults" : "") << std::endl;
    for (const std::string& w : status.warnings) std::cout << "  warning: " << w << std::endl;
  }

  g_stop = false;
  std::signal(SIGINT, on_drive_signal);
  std::signal(SIGTERM, on_drive_signal);
  const std::int64_t start = monotonic_now_ns();
  drive.run(o.duration, g_stop);
  const double elapsed = static_cast<double>(monotonic_now_ns() - start) * 1e-9;
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  const DriveCounters& c = drive.counters();
  if (!o.quiet) {
    std::cout << "seaforce drive-sim: " << c.steps << " periods in " << elapsed << " s ("
              << c.steps_on_command << " on command, " << c.steps_on_timeout
              << " self-clocked); commands accepted " << c.link.accepted << ", dropped "
              << c.link.dropped_total() << ", lost " << c.link.lost << "; feedback sent "
              << c.feedback_sent << " (lost " << c.feedback_faults.lost << ", duplicated "
              << c.feedback_faults.duplicated << ", corrupted " << c.feedback_faults.corrupted
              << ", delayed " << c.feedback_faults.delayed << "); sessions " << c.link.sessions
              << ", handshakes refused " << c.session.handshakes_refused << " (hellos challenged "
              << c.session.challenges << ", stale challenges " << c.session.stale_challenges
              << ", replayed " << c.session.replayed_hellos << "), foreign " << c.link.foreign
              << ", forged " << c.link.dropped_by(ParseStatus::kBadTag) << "; watchdog trips "
              << c.watchdog_trips << ", feedback-ack trips " << c.ack_lag_trips << std::endl;
  }
  if (!o.json.empty()) {
    nlohmann::json j = to_json(c);
    j["elapsed_s"] = elapsed;
    j["port"] = drive.port();
    j["safety_timeouts"] = {{"watchdog_periods", d.watchdog_periods},
                            {"max_feedback_lag", d.max_feedback_lag},
                            {"unsafe_long_timeouts", d.unsafe_long_timeouts},
                            {"worst_case_command_hold_s", drive.worst_case_command_hold()},
                            {"warnings", drive.warnings()}};
    j["build"] = build_info_json();
    replace_file(o.json, j.dump(2) + "\n");
  }
}

void add_drive_sim(CLI::App& app) {
  auto o = std::make_shared<DriveSimOptions>();
  CLI::App* cmd = app.add_subcommand(
      "drive-sim", "Play drive + SEA + human over the UDP drive protocol (for run --hardware udp)");
  add_realtime_options(*cmd, o->realtime, kDriveSimSections);
  cmd->add_option("--bind", o->bind, "Listen on HOST:PORT (numeric; port 0 = any free port)");
  cmd->add_flag("--allow-network", o->allow_network, "Permit addresses outside 127.0.0.0/8");
  cmd->add_option("--key-file", o->key_file,
                  "The protocol's shared key (mode 0600; `seaforce keygen PATH` makes one)")
      ->required();
  cmd->add_option("--duration", o->duration, "Run time [s]; 0 = until SIGINT/SIGTERM");
  cmd->add_option("--port-file", o->port_file, "Write the bound port to this file");
  cmd->add_option("--json", o->json, "Write the counters as JSON to this file at the end");
  cmd->add_option("--loss", o->feedback.loss, "Feedback packets lost [probability]");
  cmd->add_option("--duplicate", o->feedback.duplicate,
                  "Feedback packets sent twice [probability]");
  cmd->add_option("--corrupt", o->feedback.corrupt,
                  "Feedback packets with a flipped bit [probability]");
  cmd->add_option("--delay", o->feedback.delay, "Feedback packets held back [probability]");
  cmd->add_option("--delay-periods", o->feedback.delay_periods,
                  "How long a delayed packet is held [periods]");
  cmd->add_option("--command-loss", o->command.loss,
                  "Commands lost before the drive [probability]");
  cmd->add_option("--command-duplicate", o->command.duplicate, "Commands duplicated [probability]");
  cmd->add_option("--command-corrupt", o->command.corrupt, "Commands corrupted [probability]");
  cmd->add_option("--command-delay", o->command.delay, "Commands delayed [probability]");
  cmd->add_option("--seed", o->seed, "Seed of the packet faults (default: sim.seed)")
      ->each([o](const std::string&) { o->seed_given = true; });
  cmd->add_flag("-q,--quiet", o->quiet, "Print nothing");
  cmd->callback([o] {
    if (auto e = o->feedback.validate("drive-sim")) throw ConfigError(*e);
    if (auto e = o->command.validate("drive-sim.command")) throw ConfigError(*e);
    run(*o);
  });
}

const CommandRegistration kDriveSim("drive-sim", &add_drive_sim);

}  // namespace
}  // namespace seaforce::cli

#endif  // SEAFORCE_RT_AVAILABLE
