/// seaforce run --config FILE.yaml --hardware sim|udp [--duration S] [--out trace.csv]
///              [--json report.json] [options]
/// Runs the scenario's controller in real time against a hardware backend, under the safety
/// supervisor, and reports wake-up latency, period jitter, overruns and update() time
/// (docs/realtime.md). Parameters can be changed while it runs: --watch reloads the config file
/// when it changes, --commands reads `set controller.KEY=VALUE`, `enable`, `disable`, `clear`,
/// `status` and `stop` lines from standard input. A run that ends with the supervisor in fault
/// exits with kExitFault (exit_codes.hpp) unless --allow-fault-exit-zero. --monitor HOST:PORT
/// serves the operator's live page (docs/monitor.md); a stop from it also exits kExitFault.

#ifdef SEAFORCE_RT_AVAILABLE

#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "build_info_json.hpp"
#include "command_registry.hpp"
#include "exit_codes.hpp"
#include "output_directory.hpp"
#include "progress_reporter.hpp"
#include "realtime_options.hpp"
#include "seaforce/config/scenario_builder.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/control/any_controller.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/io/column_data.hpp"
#include "seaforce/rt/protocol_key.hpp"
#include "seaforce/rt/runner.hpp"
#include "seaforce/rt/sample_fault_injector.hpp"
#include "seaforce/rt/settings.hpp"
#include "seaforce/rt/sim_actuator.hpp"
#include "seaforce/rt/udp_actuator.hpp"
#include "trace_format_option.hpp"
#ifdef SEAFORCE_MONITOR_AVAILABLE
#include "data_paths.hpp"
#include "seaforce/monitor/monitor_secret.hpp"
#include "seaforce/monitor/run_monitor.hpp"
#endif

namespace seaforce::cli {
namespace {

using namespace seaforce::rt;

struct RunOptions {
  RealtimeCommandOptions realtime;  // the scenario, the real-time settings, --inject
  std::string hardware;
  std::optional<double> duration;  // not given: the scenario's sim.duration
  std::string out;
  io::TraceFormat trace_format = io::TraceFormat::kCsv;
  bool trace_format_given = false;
  std::string json;
  // udp
  std::string drive = "127.0.0.1:" + std::to_string(kDefaultDrivePort);
  std::string bind = "127.0.0.1:0";
  bool allow_network = false;
  std::string key_file;
  // live changes
  bool watch = false;
  bool commands = false;
  bool allow_fault_exit_zero = false;
  bool quiet = false;
  // the operator's page (docs/monitor.md)
  std::string monitor;
  bool monitor_allow_remote = false;
  std::string monitor_secret_file;
};

std::atomic<bool> g_interrupted{false};
extern "C" void on_signal(int) { g_interrupted.store(true); }

nlohmann::json to_json(const LatencySummary& s) {
  return {{"count", s.count},   {"mean_us", s.mean_us},  {"p50_us", s.p50_us},
          {"p99_us", s.p99_us}, {"p99_9_us", s.p999_us}, {"max_us", s.max_us},
          {"min_us", s.min_us}};
}

nlohmann::json to_json(const LinkCounters& c) {
  nlohmann::json dropped;
  for (std::size_t i = 1; i < kParseStatusCount; ++i) {
    dropped[std::string(to_string(static_cast<ParseStatus>(i)))] = c.dropped[i];
  }
  return {{"sent", c.sent},
          {"send_errors", c.send_errors},
          {"received", c.datagrams},
          {"accepted", c.accepted},
          {"dropped", dropped},
          {"dropped_total", c.dropped_total()},
          {"foreign", c.foreign},
          {"lost", c.lost},
          {"duplicates", c.duplicates},
          {"old", c.old},
          {"sessions", c.sessions},
          {"handshake_attempts", c.handshake_attempts}};
}

nlohmann::json to_json(const RunReport& r, const SupervisorConfig& supervisor) {
  nlohmann::json conditions;
  for (const SafetyFault f : kAllSafetyFaults) {
    conditions[std::string(to_string(f))] =
        r.supervisor.condition_cycles[static_cast<std::size_t>(f)];
  }
  nlohmann::json limits;
  for (const SettingValue& v : setting_values(supervisor)) limits[v.path] = v.text;
  nlohmann::json latched = nlohmann::json::array();
  for (const SafetyFault f : kAllSafetyFaults) {
    if (r.latched.has(f)) latched.push_back(std::string(to_string(f)));
  }
  return {
      {"hardware", r.hardware},
      {"controller", r.controller},
      {"control_rate_hz", r.control_rate},
      {"requested_duration_s", r.requested_duration},
      {"elapsed_s", r.elapsed},
      {"cycles", r.cycles},
      {"expected_cycles", r.expected_cycles},
      {"overruns", r.overruns},
      {"skipped_periods", r.skipped_periods},
      {"wakeup_latency", to_json(r.wakeup_latency)},
      {"period_jitter", to_json(r.period_jitter)},
      {"update_time", to_json(r.update_time)},
      {"cycle_time", to_json(r.cycle_time)},
      {"realtime",
       {{"sched_fifo", r.realtime.fifo},
        {"priority", r.realtime.priority},
        {"affinity", r.realtime.affinity},
        {"cpu", r.realtime.cpu},
        {"memory_locked", r.realtime.memory_locked},
        {"warnings", r.warnings}}},
      {"supervisor",
       {{"final_state", std::string(to_string(r.final_state))},
        {"latched", latched},
        {"first_fault",
         r.first_fault ? nlohmann::json(std::string(to_string(*r.first_fault))) : nlohmann::json()},
        {"accepted", r.supervisor.accepted},
        {"missing", r.supervisor.missing},
        {"repeated", r.supervisor.repeated},
        {"stale", r.supervisor.stale},
        {"late", r.supervisor.late},
        {"lost", r.supervisor.lost},
        {"spikes_rejected", r.supervisor.spikes_rejected},
        {"torque_clamped", r.supervisor.torque_clamped},
        {"slew_limited", r.supervisor.slew_limited},
        {"fault_trips", r.supervisor.fault_trips},
        {"clears_rejected", r.supervisor.clears_rejected},
        {"condition_cycles", conditions},
        {"config", limits}}},
      {"link", to_json(r.link)},
      {"tracking",
       {{"active_cycles", r.active_cycles},
        {"rms_error_nm", r.rms_error},
        {"max_abs_error_nm", r.max_abs_error},
        {"stale_zero_periods", r.stale_zero_periods}}},
      {"reaction",
       {{"fault_periods", r.fault_periods},
        {"torque_periods", r.fault_torque_periods},
        {"max_abs_torque_nm", r.fault_max_abs_torque}}},
      {"final_controller",
       {{"kind", std::string(to_string(r.final_controller.kind()))},
        {"parameter_version", r.final_parameter_version},
        {"nominal",
         {{"spring_stiffness", r.final_controller.nominal().spring_stiffness},
          {"motor_inertia", r.final_controller.nominal().motor_inertia},
          {"link_inertia", r.final_controller.nominal().link_inertia},
          {"torque_constant", r.final_controller.nominal().torque_constant}}}}},
      {"trace",
       {{"records", r.trace_records},
        {"dropped", r.trace_dropped},
        {"write_lost", r.trace_write_lost},
        {"complete", !r.trace_write_failed && r.trace_dropped == 0},
        {"error",
         r.trace_write_error.empty() ? nlohmann::json() : nlohmann::json(r.trace_write_error)}}},
      {"parameter_updates", r.parameter_updates},
      {"requests_rejected", r.requests_rejected},
  };
}

std::unique_ptr<ActuatorInterface> make_hardware(const RunOptions& o, const RealtimeConfig& c) {
  const Scenario& scenario = c.scenario;
  if (o.hardware == "sim") {
    if (!o.key_file.empty()) throw UsageError("--key-file is for --hardware udp, not sim");
    SimulatedDriveOptions d;
    d.counter_bits = c.link.counter_bits;
    d.counter_offset = c.link.counter_offset;
    d.sequence_bits = c.link.sequence_bits;
    d.faults = c.sensor_faults;
    return std::make_unique<SimActuator>(scenario, d);
  }
  if (o.hardware == "udp") {
    if (!o.realtime.inject.empty()) {
      throw UsageError("--inject acts on the sim backend; give it to `seaforce drive-sim` for udp");
    }
    UdpActuatorOptions u;
    u.local = parse_endpoint(o.bind, "--bind");
    u.drive = parse_endpoint(o.drive, "--drive");
    if (u.drive.port == 0) {
      throw ConfigError("--drive = '" + o.drive +
                        "': port 0 names no drive (allowed: a port in 1..65535)");
    }
    u.allow_non_loopback = o.allow_network;
    if (o.key_file.empty()) {
      throw UsageError("--hardware udp needs --key-file PATH, the drive's shared key");
    }
    u.key = read_key_file(o.key_file, "--key-file");
    u.encoders = encoder_spec_for(scenario, c.link.counter_bits, c.link.counter_offset);
    u.mode = c.runner.mode;
    return std::make_unique<UdpActuator>(u);
  }
  throw ConfigError("--hardware = '" + o.hardware + "' is not a backend (allowed: sim, udp)");
}

/// Handles one --commands line; false for `stop`.
bool handle_command(const std::string& line, Runner<AnyController>& runner, Scenario& live) {
  std::string text = line;
  while (!text.empty() && (text.back() == '\r' || text.back() == ' ')) text.pop_back();
  if (text.empty()) return true;
  if (text == "stop") return false;
  if (text == "enable") {
    runner.request_enable();
  } else if (text == "disable") {
    runner.request_disable();
  } else if (text == "clear") {
    runner.request_clear();
  } else if (text == "status") {
    std::cout << "seaforce run: cycle " << runner.cycles() << ", " << to_string(runner.state())
              << ", latched " << to_string(runner.latched()) << ", parameters version "
              << runner.parameter_version() << std::endl;
  } else if (text.rfind("set ", 0) == 0) {
    const std::string assignment = text.substr(4);
    if (assignment.rfind("controller.", 0) != 0) {
      std::cerr << "seaforce run: only controller.* can change while running: " << assignment
                << std::endl;
      return true;
    }
    try {
      Scenario next = live;
      apply_override(next, assignment);
      next.validate_or_throw();
      runner.set_controller_config(next.controller);
      live = next;
      std::cout << "seaforce run: " << assignment << " applied" << std::endl;
    } catch (const ConfigError& e) {
      std::cerr << "seaforce run: rejected: " << e.what() << std::endl;
    }
  } else {
    std::cerr << "seaforce run: unknown command '" << text
              << "' (enable, disable, clear, status, set controller.KEY=VALUE, stop)" << std::endl;
  }
  return true;
}

/// Refuses two of --config, --out and --json naming the same file: one would overwrite the other.
void check_distinct_files(const RunOptions& o) {
  const std::pair<const char*, const std::string*> files[] = {
      {"--config", &o.realtime.scenario.config}, {"--out", &o.out}, {"--json", &o.json}};
  for (std::size_t i = 0; i < std::size(files); ++i) {
    for (std::size_t j = i + 1; j < std::size(files); ++j) {
      if (files[i].second->empty() || files[j].second->empty()) continue;
      std::error_code error;
      const auto a = std::filesystem::weakly_canonical(*files[i].second, error);
      const auto b = std::filesystem::weakly_canonical(*files[j].second, error);
      if (!error && a == b) {
        throw UsageError(std::string(files[i].first) + " and " + files[j].first +
                         " name the same file '" + *files[j].second + "'");
      }
    }
  }
}

/// What --watch takes from a changed file: its controller: section (with --controller and every
/// --set applied again), over the running scenario. Every field of `live` counts as set, so a
/// controller.nominal.* field that the file leaves out keeps its running value instead of
/// following an edited plant. nullopt when the controller did not change. ConfigError when the
/// new controller is invalid (checked against the running plant and settings).
std::optional<Scenario> reload_controller(const RunOptions& o, const Scenario& live) {
  const ScenarioOptions& file = o.realtime.scenario;
  ScenarioBuilder builder(live);
  builder.accept_section("realtime");  // read at the start only, as every section but controller:
  builder.merge_file(file.config);
  if (!file.controller.empty()) {
    builder.set("controller.kind", file.controller, "--controller '" + file.controller + "'");
  }
  for (const std::string& assignment : file.overrides) builder.apply_override(assignment);
  const Scenario edited = builder.resolve();

  Scenario others = edited;
  others.controller = live.controller;
  if (to_yaml(others) != to_yaml(live)) {
    std::cerr << "seaforce run: " << file.config
              << ": only the controller: section is applied while running; the changes to the "
                 "other sections are ignored"
              << std::endl;
  }
  Scenario next = live;
  next.controller = edited.controller;
  if (to_yaml(next) == to_yaml(live)) return std::nullopt;
  if (auto problem = next.validate()) throw ConfigError(file.config + ": " + *problem);
  return next;
}

#ifdef SEAFORCE_MONITOR_AVAILABLE
using LiveMonitor = monitor::RunMonitor<Runner<AnyController>>;

std::unique_ptr<LiveMonitor> start_monitor(const RunOptions& o, Runner<AnyController>& runner,
                                           Scenario& live, TelemetryPublisher& telemetry,
                                           const ActuatorInterface& hardware,
                                           const SupervisorConfig& supervisor, double duration) {
  monitor::MonitorOptions m;
  m.address = o.monitor;
  m.allow_remote = o.monitor_allow_remote;
  m.secret = o.monitor_secret_file.empty()
                 ? monitor::make_monitor_secret()
                 : monitor::read_monitor_secret(o.monitor_secret_file, "--monitor-secret-file");
  m.web_dir = data_dir() / "web";
  monitor::MonitorMeta meta{live.name,
                            std::string(to_string(live.controller.kind())),
                            std::string(hardware.name()),
                            live.sim.control_rate,
                            telemetry.options().rate,
                            duration,
                            supervisor.torque_limit,
                            {}};
  auto view = std::make_unique<LiveMonitor>(m, runner, live, telemetry, meta);
  view->server().start();
  const std::string url = view->server().url();
  std::cout << "seaforce run: monitor at "
            << (o.monitor_secret_file.empty()
                    ? url
                    : url.substr(0, url.find("?secret=")) + "?secret=<the secret in " +
                          o.monitor_secret_file + ">")
            << std::endl;
  return view;
}
#endif

void run(const RunOptions& o) {
  const RealtimeConfig settings = load_realtime(o.realtime, "run", kRunSections);  // ConfigError
  const Scenario& scenario = settings.scenario;
  check_distinct_files(o);
  if (o.trace_format_given && o.out.empty()) {
    throw UsageError("--trace-format " + std::string(io::to_string(o.trace_format)) +
                     " needs --out: without it no trace is written");
  }
  const bool hdf5 = o.trace_format == io::TraceFormat::kHdf5;
  if (o.watch && o.realtime.scenario.config.empty()) {
    throw UsageError("--watch needs --config: there is no file to watch");
  }
  std::unique_ptr<ActuatorInterface> hardware = make_hardware(o, settings);
  const SupervisorConfig supervisor = supervisor_for(settings, hardware->encoders());

  // The trace goes to a temporary file beside --out, renamed onto it only when it is whole.
  std::optional<StagedFile> trace_file;
  if (!o.out.empty()) trace_file.emplace(o.out);

  RunnerOptions options;
  options.duration = o.duration.value_or(scenario.sim.duration);
  options.realtime.priority = settings.runner.priority;
  options.realtime.cpu = settings.runner.cpu;
  options.realtime.lock_memory = settings.runner.lock_memory;
  if (hdf5) {
    options.keep_trace = true;
  } else if (trace_file) {
    options.trace_csv = trace_file->path();
  }
  options.trace_decimation = settings.runner.trace_every;
  options.auto_enable = settings.runner.enable;
  options.mode = settings.runner.mode;
  if (o.monitor.empty() && (o.monitor_allow_remote || !o.monitor_secret_file.empty())) {
    throw UsageError(
        std::string(o.monitor_allow_remote ? "--monitor-allow-remote" : "--monitor-secret-file") +
        " needs --monitor HOST:PORT: without it no page is served");
  }
#ifdef SEAFORCE_MONITOR_AVAILABLE
  std::optional<TelemetryPublisher> telemetry;
  if (!o.monitor.empty()) options.telemetry = &telemetry.emplace();
#else
  if (!o.monitor.empty()) throw UsageError("--monitor: this build has no monitor (cpp-httplib)");
#endif
  const double dt = scenario.sim.control_period();
  Runner<AnyController> runner(
      *hardware, scenario, supervisor,
      [dt](const ControllerConfig& c) { return make_controller(c, dt); }, options);

  std::cout << "seaforce run: " << scenario.name << " on " << hardware->name() << ", "
            << to_string(scenario.controller.kind()) << " at " << scenario.sim.control_rate
            << " Hz for ";
  if (options.duration > 0) {
    std::cout << options.duration << " s" << std::endl;
  } else {
    std::cout << "until stopped" << std::endl;
  }

  // The main thread owns `live`: --watch, --commands and the page's gain changes all go here.
  Scenario live = scenario;
#ifdef SEAFORCE_MONITOR_AVAILABLE
  std::unique_ptr<LiveMonitor> view;
  if (telemetry) {
    view = start_monitor(o, runner, live, *telemetry, *hardware, supervisor, options.duration);
  }
#endif
  g_interrupted = false;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::atomic<bool> finished{false};
  RunReport report;
  std::exception_ptr failure;
  std::thread loop([&] {
    try {
      report = runner.run();
    } catch (...) {
      failure = std::current_exception();
    }
    finished = true;
  });

  // The main thread watches for signals, file changes and command lines; the loop never waits
  // for it.
  std::filesystem::file_time_type stamp{};
  const bool watching = o.watch;
  if (watching) stamp = std::filesystem::last_write_time(o.realtime.scenario.config);
  bool stdin_open = o.commands;
  std::string pending;
  auto next_watch = std::chrono::steady_clock::now();
  std::optional<ProgressReporter> progress;
  if (options.duration > 0) {
    progress.emplace(
        "run",
        static_cast<std::size_t>(std::llround(options.duration / scenario.sim.control_period())),
        "cycles", progress_style(o.quiet), /*count_divergence=*/false);
  }
  while (!finished) {
    if (progress) progress->set_done(runner.cycles());
    if (g_interrupted) runner.request_stop("interrupted");
#ifdef SEAFORCE_MONITOR_AVAILABLE
    if (view) view->server().serve_pending();
#endif
    if (stdin_open) {
      pollfd p{STDIN_FILENO, POLLIN, 0};
      if (::poll(&p, 1, 50) > 0) {
        char buffer[512];
        const ssize_t n = ::read(STDIN_FILENO, buffer, sizeof(buffer));
        if (n <= 0) {
          stdin_open = false;
        } else {
          pending.append(buffer, static_cast<std::size_t>(n));
          for (auto nl = pending.find('\n'); nl != std::string::npos; nl = pending.find('\n')) {
            const std::string line = pending.substr(0, nl);
            pending.erase(0, nl + 1);
            if (!handle_command(line, runner, live)) runner.request_stop();
          }
        }
      }
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    if (watching && std::chrono::steady_clock::now() >= next_watch) {
      next_watch = std::chrono::steady_clock::now() + std::chrono::milliseconds(200);
      std::error_code error;
      const auto now_stamp = std::filesystem::last_write_time(o.realtime.scenario.config, error);
      if (!error && now_stamp != stamp) {
        stamp = now_stamp;
        try {
          if (const std::optional<Scenario> next = reload_controller(o, live)) {
            runner.set_controller_config(next->controller);
            live = *next;
            std::cout << "seaforce run: reloaded the controller from " << o.realtime.scenario.config
                      << std::endl;
          } else {
            std::cout << "seaforce run: " << o.realtime.scenario.config
                      << " changed, the controller did not" << std::endl;
          }
        } catch (const ConfigError& e) {
          std::cerr << "seaforce run: reload rejected: " << e.what() << std::endl;
        }
      }
    }
  }
  loop.join();
#ifdef SEAFORCE_MONITOR_AVAILABLE
  if (view) {
    view->server().finish(report.stop.reason.empty() ? "ran its duration" : report.stop.reason);
    view->server().stop();
  }
#endif
  if (progress) {
    progress->set_done(runner.cycles());
    progress->finish();
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (failure) std::rethrow_exception(failure);

  if (hdf5 && trace_file && !report.trace_write_failed) {
    // The loop and the logging thread have ended: this thread is the only one using HDF5.
    io::write_columns_hdf5(trace_file->path(), runner.recorded_trace().columns(),
                           {to_yaml(scenario)});
  }
  print_report(std::cout, report);
  if (!o.json.empty()) {
    nlohmann::json j = to_json(report, supervisor);
    j["build"] = build_info_json();
    if (!report.stop.reason.empty()) {
      j["stop"] = {{"reason", report.stop.reason},
                   {"seen_after_request_us", report.stop.seen_after_request * 1e6},
                   {"periods_after_request", report.stop.periods_after_request},
                   {"zero_torque_after_seen_us", report.stop.zero_torque_after_seen * 1e6}};
    }
#ifdef SEAFORCE_MONITOR_AVAILABLE
    if (view) {
      nlohmann::json events = nlohmann::json::array();
      for (const monitor::OperatorEvent& e : view->server().events()) {
        events.push_back({{"run_time_s", e.run_time},
                          {"wall_time", e.wall_time},
                          {"kind", e.kind},
                          {"text", e.text}});
      }
      j["operator"] = events;
    }
#endif
    replace_file(o.json, j.dump(2) + "\n");
  }
  if (trace_file && report.trace_write_failed) {
    // The staged file is removed: --out keeps what it held before this run.
    throw std::runtime_error(
        "--out " + o.out + ": the trace is incomplete, not written: " + report.trace_write_error +
        "; " + std::to_string(hdf5 ? report.trace_records : report.trace_write_lost) + " of " +
        std::to_string(report.trace_records) + " records lost");
  }
  if (trace_file) trace_file->commit();
  if (report.final_state == SupervisorState::kFault && !o.allow_fault_exit_zero) {
    throw ExitFailure("the run ended in fault: first " +
                          std::string(report.first_fault ? to_string(*report.first_fault)
                                                         : std::string_view("unknown")) +
                          ", latched " + to_string(report.latched) +
                          " (--allow-fault-exit-zero exits 0 after a fault)",
                      kExitFault);
  }
  if (report.stop.reason == "operator stop") {
    throw ExitFailure("the operator stopped the run from the monitor page", kExitFault);
  }
}

void add_run(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Run the controller in real time against hardware (sim, udp), supervised");
  add_realtime_options(*cmd, o->realtime, kRunSections);
  cmd->add_option("--hardware", o->hardware,
                  "Backend: sim (in-process plant) or udp (drive protocol)")
      ->required();
  cmd->add_option("--duration", o->duration,
                  "Run time [s], 0..1e7; 0 = until stopped (default: sim.duration)");
  cmd->add_option("-o,--out", o->out, "Write the trace to this file (--trace-format)");
  add_trace_format_option(*cmd, o->trace_format);
  cmd->add_option("--json", o->json, "Write the report as JSON to this file");
  cmd->add_option("--drive", o->drive,
                  "udp: the drive's address HOST:PORT (numeric, loopback unless --allow-network)");
  cmd->add_option("--bind", o->bind, "udp: the local address HOST:PORT (port 0 = any)");
  cmd->add_flag("--allow-network", o->allow_network, "udp: permit addresses outside 127.0.0.0/8");
  cmd->add_option("--key-file", o->key_file,
                  "udp: the drive protocol's shared key (mode 0600; `seaforce keygen PATH`)");
  cmd->add_flag("--watch", o->watch, "Reload the controller when the config file changes");
  cmd->add_flag("--commands", o->commands,
                "Read commands from standard input (see docs/realtime.md)");
  cmd->add_flag("--allow-fault-exit-zero", o->allow_fault_exit_zero,
                "Exit 0 even when the run ends in fault (default: exit 3)");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress line on stderr");
  cmd->add_option("--monitor", o->monitor,
                  "Serve the operator's live page at HOST:PORT (numeric; loopback unless "
                  "--monitor-allow-remote; port 0 = any), see docs/monitor.md");
  cmd->add_flag("--monitor-allow-remote", o->monitor_allow_remote,
                "--monitor: permit an address outside 127.0.0.0/8");
  cmd->add_option("--monitor-secret-file", o->monitor_secret_file,
                  "--monitor: read the page's secret from this file (mode 0600) instead of "
                  "making and printing one");
  cmd->callback([o, cmd] {
    o->trace_format_given = cmd->get_option("--trace-format")->count() > 0;
    run(*o);
  });
}

const CommandRegistration kRun("run", &add_run);

}  // namespace
}  // namespace seaforce::cli

#endif  // SEAFORCE_RT_AVAILABLE
