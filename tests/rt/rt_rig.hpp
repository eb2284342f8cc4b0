#pragma once
/// Test rig: one ControlCycle driven period by period against either backend, deterministic and
/// bounded. `sim` steps the in-process plant; `udp` talks over real loopback sockets to a
/// DriveSimulator stepped in lock-step in the same thread (each wait is bounded by kWaitNs), so
/// both backends see the same sample at the same index and the same faults trip the same checks.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>

#include "seaforce/control/any_controller.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/rt/control_cycle.hpp"
#include "seaforce/rt/drive_simulator.hpp"
#include "seaforce/rt/safety_supervisor.hpp"
#include "seaforce/rt/sim_actuator.hpp"
#include "seaforce/rt/udp_actuator.hpp"
#include "seaforce/sim/scenario.hpp"

namespace seaforce::rt::testing {

enum class Backend { kSim, kUdp };

inline std::string backend_name(Backend b) { return b == Backend::kSim ? "sim" : "udp"; }

/// The default scenario: ILA, 0.2 Nm at 4 Hz, held then released at 1.4 s, 3 kHz.
inline Scenario rig_scenario() { return Scenario{}; }

struct RigOptions {
  SimulatedDriveOptions drive;
  LinkFaultOptions feedback_faults;
  LinkFaultOptions command_faults;
  std::function<void(SupervisorConfig&)> supervisor;  ///< edits the scenario defaults
  CommandMode mode = CommandMode::kTorque;
};

template <class C = AnyController>
class Rig {
 public:
  static constexpr std::int64_t kWaitNs = 50'000'000;  // 50 ms: generous on a loaded machine

  Rig(Backend backend, const Scenario& scenario, const RigOptions& options,
      std::function<C(const ControllerConfig&)> factory = nullptr)
      : backend_(backend), scenario_(scenario) {
    if constexpr (std::is_constructible_v<C, AnyController>) {
      if (!factory) {
        const double dt = scenario.sim.control_period();
        factory = [dt](const ControllerConfig& c) { return C(make_controller(c, dt)); };
      }
    }
    if (backend == Backend::kSim) {
      hardware_ = std::make_unique<SimActuator>(scenario, options.drive);
    } else {
      const ProtocolKey key = ProtocolKey::generate();
      DriveSimulatorOptions d;
      d.bind = {"127.0.0.1", 0};
      d.key = key;
      d.drive = options.drive;
      d.feedback_faults = options.feedback_faults;
      d.command_faults = options.command_faults;
      drive_ = std::make_unique<DriveSimulator>(scenario, d);
      UdpActuatorOptions u;
      u.drive = {"127.0.0.1", drive_->port()};
      u.key = key;
      u.encoders = drive_->encoders();
      u.mode = options.mode;
      auto udp = std::make_unique<UdpActuator>(u);
      udp_ = udp.get();
      hardware_ = std::move(udp);
      handshake();
    }
    SupervisorConfig config = supervisor_config_for(scenario, hardware_->encoders());
    config.clean_samples = 30;  // activate after 10 ms, so short tests reach kActive
    config.sequence_bits = options.drive.sequence_bits;
    if (options.supervisor) options.supervisor(config);
    supervisor_.configure(config, scenario.sim.control_period());
    controllers_ = std::make_unique<TripleBuffer<ControllerSlot<C>>>(
        ControllerSlot<C>{scenario.controller, factory(scenario.controller), 0});
    cycle_ = std::make_unique<ControlCycle<C>>(*hardware_, supervisor_, *controllers_, scenario,
                                               options.mode);
    // udp: the session is open and its confirming feedback carries sample 0; the drive answers
    // each period's command, so period k reads sample k in both backends.
    hardware_->start();
  }

  /// One controller period (and, for udp, one drive period after it).
  TraceRecord step(const CycleTiming& timing = {}) {
    if (drive_ && feedback_pending_) udp_->socket().wait_readable(kWaitNs);
    const TraceRecord record = cycle_->step(timing);
    if (drive_) wait_and_step_drive();
    return record;
  }

  /// Steps until `done(record)` or `limit` periods; returns the number of periods run.
  int run_until(const std::function<bool(const TraceRecord&)>& done, int limit,
                const std::function<CycleTiming(int)>& timing = nullptr) {
    for (int i = 0; i < limit; ++i) {
      const TraceRecord r = step(timing ? timing(i) : CycleTiming{});
      if (done(r)) return i + 1;
    }
    return limit;
  }
  void run(int periods) {
    for (int i = 0; i < periods; ++i) step();
  }

  /// udp: reads the feedback still in flight after the last step (outside any period), so that
  /// link counters can be compared with the drive's exactly.
  void drain_feedback() {
    if (!drive_ || !feedback_pending_) return;
    udp_->socket().wait_readable(kWaitNs);
    SensorSample ignored;
    (void)udp_->read(ignored);
    feedback_pending_ = false;
  }

  /// udp: the drive process dies (its socket closes); the loop goes on alone.
  void kill_drive() {
    drive_.reset();
    feedback_pending_ = false;
  }

  SafetySupervisor& supervisor() { return supervisor_; }
  ActuatorInterface& hardware() { return *hardware_; }
  DriveSimulator* drive() { return drive_.get(); }
  TripleBuffer<ControllerSlot<C>>& controllers() { return *controllers_; }
  ControlCycle<C>& cycle() { return *cycle_; }
  Backend backend() const { return backend_; }

 private:
  // The handshake that UdpActuator::start() would block on (hello, challenge, hello, accept,
  // confirming command, feedback), with the drive serviced in between.
  // A handshake that a packet fault broke starts again, as start() would.
  void handshake() {
    for (int attempt = 0; attempt < 10 && !udp_->established(); ++attempt) {
      udp_->send_hello();
      for (int round = 0; round < 3 && !udp_->established(); ++round) {
        drive_->socket().wait_readable(kWaitNs);
        (void)drive_->service(monotonic_now_ns());
        udp_->socket().wait_readable(kWaitNs);
        (void)udp_->poll_handshake();
      }
    }
    ASSERT_TRUE(udp_->established()) << "no session with the drive";
  }

  void wait_and_step_drive() {
    drive_->socket().wait_readable(kWaitNs);
    const std::uint64_t sent = drive_->counters().link.sent;
    drive_->step_now(monotonic_now_ns());
    feedback_pending_ = drive_->counters().link.sent > sent;
  }

  Backend backend_;
  Scenario scenario_;
  std::unique_ptr<ActuatorInterface> hardware_;
  UdpActuator* udp_ = nullptr;
  std::unique_ptr<DriveSimulator> drive_;
  SafetySupervisor supervisor_;
  std::unique_ptr<TripleBuffer<ControllerSlot<C>>> controllers_;
  std::unique_ptr<ControlCycle<C>> cycle_;
  bool feedback_pending_ = false;
};

/// The safe reaction's stated worst case (docs/realtime.md), checked on one period in fault:
/// zero torque with the stage off (zero_torque, or damping after reaction_damping_time); zero
/// on a held velocity; otherwise exactly -b omega_m, capped.
inline void expect_reaction_bounds(const TraceRecord& r, const SafetySupervisor& supervisor,
                                   bool stage_enabled) {
  const SupervisorConfig& cfg = supervisor.config();
  ASSERT_TRUE(std::isfinite(r.tau_command));
  const auto damping_periods =
      static_cast<std::uint64_t>(std::llround(cfg.reaction_damping_time * 3000.0));
  if (cfg.reaction == SafeReaction::kZeroTorque ||
      supervisor.periods_in_fault() >= damping_periods) {
    EXPECT_EQ(r.tau_command, 0.0);
    EXPECT_FALSE(stage_enabled) << "safe torque off";
  } else if (r.fresh == 0) {
    EXPECT_EQ(r.tau_command, 0.0) << "damping on a held velocity";
  } else {
    EXPECT_LE(std::abs(r.tau_command), cfg.reaction_torque_cap);
    EXPECT_EQ(r.tau_command,
              clamp_symmetric(-cfg.reaction_damping * r.omega_m, cfg.reaction_torque_cap));
  }
}

}  // namespace seaforce::rt::testing
