#pragma once
/// The drive's side of the drive protocol with a simulated SEA and human behind it: the engine
/// of `seaforce drive-sim`, and of the udp tests (in process, over real loopback sockets).
///
/// Sessions: only an authenticated session commands the drive (drive_session.hpp): hellos are
/// answered (a challenge, or for a fresh one an accept), commands of the session are applied
/// once each, everything else is counted and dropped. The confirming command of a handshake
/// (kCommandHandshake) is answered with the newest sample; no period runs and nothing is
/// applied. Feedback goes to the session's controller only, sealed with the session's key.
///
/// Clocking: like an EtherCAT slave clocked by the master's cyclic frame, the drive runs one
/// period when a new valid command arrives: it applies the command, steps the plant, latches the
/// encoders and answers with a feedback packet at once, so the controller finds it at its next
/// wake-up. When commands stop (1.5 periods without one), service() steps on its own every
/// period (the plant does not wait for the controller) with the last command held, and sends
/// nothing: feedback answers commands.
///
/// Both directions are watched, while the power stage is enabled:
///  - commands: after watchdog_periods self-clocked periods the power stage goes off and the drive
///    reports kFeedbackWatchdog | kFeedbackFault;
///  - feedback: each command acknowledges the newest feedback it was computed from. When a
///    command arrives whose acknowledgement lags the newest feedback sent by more than
///    max_feedback_lag datagrams (feedback no longer reaches the controller, or the controller
///    no longer reads it), the power stage goes off and the drive reports kFeedbackAckLag |
///    kFeedbackFault. Worst case of a feedback-only link failure: max_feedback_lag more commands
///    applied (each within the drive's torque limit), i.e. max_feedback_lag periods, then zero
///    torque.
/// Either trip holds until the controller sends a disabled command (with an acknowledgement
/// within the bound, for the second): its acknowledgement of the fault.
///
/// Both bounds are safety timeouts, so they are capped: at most kMaxSafeHoldTime (0.1 s) worth
/// of periods at the scenario's rate (300 at 3 kHz). Worst case after the controller dies: the
/// last command held for watchdog_periods self-clocked periods, (watchdog_periods + 1.5)
/// periods after it arrived, on the drive's clock. A bench that truly needs longer sets
/// unsafe_long_timeouts (up to 10^6 periods, 333 s at 3 kHz): warnings() then says so.
///
/// Faults for tests: packet faults on both directions (link_fault_injector.hpp), sensor faults
/// on the samples (sample_fault_injector.hpp).

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "seaforce/rt/actuator_interface.hpp"
#include "seaforce/rt/drive_session.hpp"
#include "seaforce/rt/link_fault_injector.hpp"
#include "seaforce/rt/protocol_key.hpp"
#include "seaforce/rt/simulated_drive.hpp"
#include "seaforce/rt/udp_actuator.hpp"
#include "seaforce/rt/udp_socket.hpp"

namespace seaforce::rt {

/// The longest a safety timeout of the drive may hold a command without unsafe_long_timeouts [s].
inline constexpr double kMaxSafeHoldTime = 0.1;
/// The largest watchdog_periods and max_feedback_lag allowed with unsafe_long_timeouts [periods].
inline constexpr int kMaxUnsafeTimeoutPeriods = 1'000'000;

/// kMaxSafeHoldTime in whole periods of this length [s] (at least 1).
[[nodiscard]] int max_safe_timeout_periods(double control_period) noexcept;

struct DriveSimulatorOptions {
  UdpEndpoint bind{"127.0.0.1", kDefaultDrivePort};  ///< where the drive listens
  bool allow_non_loopback = false;
  std::optional<ProtocolKey> key;  ///< the shared key (read_key_file()); required
  int watchdog_periods = 30;       ///< periods without a valid command before torque off [periods]
  /// Largest accepted lag of a command's feedback acknowledgement [feedback datagrams].
  int max_feedback_lag = 30;
  /// Allows watchdog_periods and max_feedback_lag beyond kMaxSafeHoldTime (benches only).
  bool unsafe_long_timeouts = false;
  LinkFaultOptions feedback_faults;  ///< on drive -> controller packets
  LinkFaultOptions command_faults;   ///< on controller -> drive packets
  SimulatedDriveOptions drive;
  int max_datagrams_per_service = 64;  ///< bound on the work of one service() [datagrams]
};

struct DriveCounters {
  LinkCounters link;             ///< commands received, dropped by reason, replay window, sessions
  DriveSessionCounters session;  ///< hellos, refused handshakes, closes
  std::uint64_t steps = 0;       ///< plant periods run
  std::uint64_t steps_on_command = 0;
  std::uint64_t steps_on_timeout = 0;
  std::uint64_t feedback_sent = 0;     ///< feedback packets handed to the link (before faults)
  std::uint64_t feedback_dropped = 0;  ///< samples dropped by a scheduled sensor fault
  std::uint64_t watchdog_trips = 0;
  std::uint64_t ack_lag_trips = 0;  ///< stops because feedback was not acknowledged in time
  LinkFaultCounters feedback_faults;
  LinkFaultCounters command_faults;
};

class DriveSimulator {
 public:
  /// Validates and binds (ConfigError, std::system_error).
  DriveSimulator(const Scenario& scenario, const DriveSimulatorOptions& options);

  /// Drains the queued commands; steps when a new one arrived, or when a period has passed
  /// since the last step (now_ns on CLOCK_MONOTONIC). True when it stepped.
  bool service(std::int64_t now_ns) noexcept;
  /// Drains the queued commands and steps once, whatever arrived (lock-step tests).
  void step_now(std::int64_t now_ns) noexcept;

  /// Runs service() until `stop` or duration [s] (0 = until stop), sleeping on the socket in
  /// between. Not real-time itself, but nothing in it allocates.
  void run(double duration, const std::atomic<bool>& stop) noexcept;

  [[nodiscard]] std::uint16_t port() const noexcept { return socket_.local_port(); }
  [[nodiscard]] const DriveCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] const SimulatedDrive& drive() const noexcept { return drive_; }
  [[nodiscard]] const EncoderSpec& encoders() const noexcept { return drive_.encoders(); }
  [[nodiscard]] bool has_session() const noexcept { return session_.active(); }
  [[nodiscard]] std::uint32_t session() const noexcept { return session_.session(); }
  [[nodiscard]] bool watchdog_tripped() const noexcept { return watchdog_tripped_; }
  [[nodiscard]] bool ack_lag_tripped() const noexcept { return ack_lag_tripped_; }
  [[nodiscard]] UdpSocket& socket() noexcept { return socket_; }
  /// The longest the drive holds the last command after commands stop, before the watchdog
  /// turns the stage off: (watchdog_periods + 1.5) periods [s], on the drive's clock.
  [[nodiscard]] double worst_case_command_hold() const noexcept;
  /// One line per safety timeout beyond kMaxSafeHoldTime (only with unsafe_long_timeouts).
  [[nodiscard]] const std::vector<std::string>& warnings() const noexcept { return warnings_; }

 private:
  /// Receives, filters and parses; true when a new valid command arrived.
  bool drain(std::int64_t now_ns) noexcept;
  void handle_datagram(std::span<const std::uint8_t> bytes, const sockaddr_in& from,
                       std::int64_t now_ns) noexcept;
  void step(bool on_command, std::int64_t now_ns) noexcept;
  void check_feedback_ack() noexcept;
  void send_feedback(bool answer, std::uint32_t command_ack) noexcept;
  [[nodiscard]] std::int64_t next_self_step_ns() const noexcept;

  std::vector<std::string> warnings_;  // first: validation fills it before options_ is set
  DriveSimulatorOptions options_;
  SimulatedDrive drive_;
  UdpSocket socket_;
  std::int64_t period_ns_;
  LinkFaultInjector feedback_faults_;
  LinkFaultInjector command_faults_;
  DriveSession session_;
  DriveCounters counters_;

  CommandPacket command_;       // the command being applied
  bool fresh_command_ = false;  // a new command arrived since the last step
  int periods_without_command_ = 0;
  bool watchdog_tripped_ = false;
  bool ack_lag_tripped_ = false;
  std::int64_t last_step_ns_ = 0;
  bool last_step_on_command_ = false;
  bool stepped_once_ = false;
  // A session confirmed but not yet commanded runs no period: its silence is counted from here.
  std::int64_t idle_since_ns_ = 0;
};

}  // namespace seaforce::rt
