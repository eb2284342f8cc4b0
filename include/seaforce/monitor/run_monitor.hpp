#pragma once
/// The monitor wired to a running rt::Runner: Stop is Runner::request_stop("operator stop"), the
/// same safe stop as Ctrl-C (zero torque, then the power stage off) with its own reason in the
/// report; a gain change is change_gain() on the scenario the runner runs, and the page's gain
/// table follows it. What `seaforce run --monitor` uses; any program with a Runner can do the
/// same.
///
///   rt::TelemetryPublisher telemetry;            // options.telemetry = &telemetry
///   Runner<AnyController> runner(..., options);
///   RunMonitor monitor(monitor_options, runner, live, telemetry, meta);
///   monitor.server().start();
///   ... monitor.server().serve_pending() on the thread that owns `live` ...

#include <string>
#include <vector>

#include "seaforce/monitor/gain_change.hpp"
#include "seaforce/monitor/monitor_server.hpp"
#include "seaforce/rt/settings.hpp"

namespace seaforce::monitor {

/// The fields of scenario.controller as controller.* paths with their values and units.
[[nodiscard]] std::vector<GainField> gain_fields(const Scenario& scenario);

template <class Runner>
class RunMonitor {
 public:
  RunMonitor(const MonitorOptions& options, Runner& runner, Scenario& live,
             rt::TelemetryPublisher& telemetry, MonitorMeta meta)
      : runner_(runner), live_(live), period_(live.sim.control_period()) {
    meta.gains = gain_fields(live);
    MonitorHandlers handlers;
    handlers.stop = [this] { runner_.request_stop("operator stop"); };
    handlers.gain = [this](const std::string& field, const std::string& value) {
      GainChange change = change_gain(runner_, live_, field, value);
      if (change.applied) server_->set_gains(gain_fields(live_));
      return change;
    };
    handlers.run_time = [this] { return static_cast<double>(runner_.cycles()) * period_; };
    server_ =
        std::make_unique<MonitorServer>(options, telemetry, std::move(handlers), std::move(meta));
  }

  [[nodiscard]] MonitorServer& server() noexcept { return *server_; }

 private:
  Runner& runner_;
  Scenario& live_;
  double period_;
  std::unique_ptr<MonitorServer> server_;
};

}  // namespace seaforce::monitor
