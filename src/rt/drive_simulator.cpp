#include "seaforce/rt/drive_simulator.hpp"

#include <array>
#include <cmath>
#include <cstdio>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/rt/periodic_timer.hpp"

namespace seaforce::rt {

int max_safe_timeout_periods(double control_period) noexcept {
  // The small epsilon keeps 0.1 s / (1/3000 s) at 300 despite rounding.
  const double periods = std::floor(kMaxSafeHoldTime / control_period + 1e-9);
  if (!(periods >= 1.0)) return 1;  // NaN too
  return periods > kMaxUnsafeTimeoutPeriods ? kMaxUnsafeTimeoutPeriods : static_cast<int>(periods);
}

namespace {
std::string format_seconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", seconds);
  return text;
}

// A safety timeout beyond kMaxSafeHoldTime needs unsafe_long_timeouts; the message names the
// setting, its flag, the value, the allowed range and what it means at this rate.
void check_timeout(std::string_view field, std::string_view flag, int value, double period,
                   bool unsafe, std::vector<std::string>& warnings) {
  const int safe_max = max_safe_timeout_periods(period);
  const int max = unsafe ? kMaxUnsafeTimeoutPeriods : safe_max;
  const std::string rate = format_seconds(1.0 / period) + " Hz";
  if (value < 1 || value > max) {
    throw ConfigError("drive_sim." + std::string(field) + " (--" + std::string(flag) +
                      ") = " + std::to_string(value) + " is out of range: allowed [1, " +
                      std::to_string(max) + "] periods" +
                      (unsafe ? " with --unsafe-long-timeouts"
                              : " (" + format_seconds(kMaxSafeHoldTime) + " s at " + rate +
                                    "); a bench that needs more gives --unsafe-long-timeouts"));
  }
  if (value > safe_max) {
    warnings.push_back("UNSAFE: drive_sim." + std::string(field) + " = " + std::to_string(value) +
                       " periods holds a command for up to " + format_seconds(value * period) +
                       " s at " + rate + " (safe limit " + std::to_string(safe_max) + " periods, " +
                       format_seconds(kMaxSafeHoldTime) + " s), allowed by --unsafe-long-timeouts");
  }
}

const DriveSimulatorOptions& validated(const DriveSimulatorOptions& options, double period,
                                       std::vector<std::string>& warnings) {
  if (!options.key) {
    throw ConfigError(
        "drive.key: the drive needs the shared key of its controllers: give --key-file PATH "
        "(make one with `seaforce keygen PATH`)");
  }
  if (auto e = options.feedback_faults.validate("drive.feedback_faults")) throw ConfigError(*e);
  if (auto e = options.command_faults.validate("drive.command_faults")) throw ConfigError(*e);
  check_timeout("watchdog_periods", "watchdog-periods", options.watchdog_periods, period,
                options.unsafe_long_timeouts, warnings);
  check_timeout("max_feedback_lag", "max-feedback-lag", options.max_feedback_lag, period,
                options.unsafe_long_timeouts, warnings);
  Validator("drive")
      .in_range_int("max_datagrams_per_service", options.max_datagrams_per_service, 1, 1'000'000)
      .throw_if_invalid();
  return options;
}
}  // namespace

DriveSimulator::DriveSimulator(const Scenario& scenario, const DriveSimulatorOptions& options)
    : options_(validated(options, scenario.sim.control_period(), warnings_)),
      drive_(scenario, options.drive),
      socket_(options.bind, options.allow_non_loopback),
      period_ns_(static_cast<std::int64_t>(std::llround(scenario.sim.control_period() * 1e9))),
      feedback_faults_(options.feedback_faults),
      command_faults_(options.command_faults),
      session_(*options.key, options.watchdog_periods, options.allow_non_loopback) {}

void DriveSimulator::handle_datagram(std::span<const std::uint8_t> bytes, const sockaddr_in& from,
                                     std::int64_t now_ns) noexcept {
  CommandPacket packet;
  HandshakeReply reply{};
  switch (session_.handle(bytes, from, now_ns, packet, reply)) {
    case DriveDatagram::kReply:
      // Straight back to the sender: the handshake is not a period of the drive.
      // Counted as a handshake (counters().session), not among the feedback datagrams sent.
      if (!socket_.send_to(reply, from)) ++counters_.link.send_errors;
      break;
    case DriveDatagram::kFirstCommand:
      socket_.set_peer(from);
      [[fallthrough]];
    case DriveDatagram::kCommand:
      if ((packet.flags & kCommandHandshake) != 0) {
        // The handshake's confirmation: the newest sample, no period, nothing applied.
        // A restarted session waits for its first command as the first one did.
        send_feedback(true, packet.sequence);
        stepped_once_ = false;
        idle_since_ns_ = now_ns;
        break;
      }
      command_ = packet;
      fresh_command_ = true;
      break;
    case DriveDatagram::kDropped:
      break;
  }
}

double DriveSimulator::worst_case_command_hold() const noexcept {
  return (options_.watchdog_periods + 1.5) * static_cast<double>(period_ns_) * 1e-9;
}

bool DriveSimulator::drain(std::int64_t now_ns) noexcept {
  std::array<std::uint8_t, kMaxPacketSize + 1> buffer{};
  fresh_command_ = false;
  for (int i = 0; i < options_.max_datagrams_per_service; ++i) {
    sockaddr_in from{};
    const long n = socket_.receive(buffer, from);
    if (n < 0) break;
    const std::size_t length =
        static_cast<std::size_t>(n) > buffer.size() ? buffer.size() : static_cast<std::size_t>(n);
    // Command-direction faults act as the wire would, before the drive parses anything.
    command_faults_.submit(
        std::span<const std::uint8_t>(buffer.data(), length),
        [&](std::span<const std::uint8_t> b) { handle_datagram(b, from, now_ns); });
  }
  // A delayed datagram is taken as coming from the session's controller (the injector keeps bytes
  // only); a delayed hello is lost, and sent again by its controller.
  command_faults_.tick([&](std::span<const std::uint8_t> b) {
    if (socket_.has_peer()) handle_datagram(b, socket_.peer(), now_ns);
  });
  const LinkCounters received = session_.link_counters();
  const std::uint64_t sent = counters_.link.sent;
  const std::uint64_t send_errors = counters_.link.send_errors;
  counters_.link = received;
  counters_.link.sent = sent;
  counters_.link.send_errors = send_errors;
  counters_.session = session_.counters();
  counters_.command_faults = command_faults_.counters();
  return fresh_command_;
}

void DriveSimulator::step(bool on_command, std::int64_t now_ns) noexcept {
  if (on_command) {
    periods_without_command_ = 0;
    ++counters_.steps_on_command;
    // A disabled command acknowledges a watchdog trip.
    if (watchdog_tripped_ && !command_.enabled()) watchdog_tripped_ = false;
    check_feedback_ack();
  } else {
    ++counters_.steps_on_timeout;
    session_.note_idle_period();
    // Armed only while the power stage is on: a disabled drive applies no torque, so a
    // controller that is slow to start (or has stopped after disabling) is no hazard.
    if (command_.enabled() && ++periods_without_command_ > options_.watchdog_periods &&
        !watchdog_tripped_) {
      watchdog_tripped_ = true;
      ++counters_.watchdog_trips;
    }
  }
  drive_.set_enabled(command_.enabled() && !watchdog_tripped_ && !ack_lag_tripped_);
  drive_.set_status_bits(
      static_cast<std::uint16_t>((watchdog_tripped_ ? (kFeedbackWatchdog | kFeedbackFault) : 0) |
                                 (ack_lag_tripped_ ? (kFeedbackAckLag | kFeedbackFault) : 0)));
  drive_.step(command_.mode, static_cast<double>(command_.setpoint));
  ++counters_.steps;
  last_step_ns_ = now_ns;
  last_step_on_command_ = on_command;
  stepped_once_ = true;
  // Feedback answers commands only, as process data answers the master's frame on a fieldbus: a
  // controller that stalls finds one answer waiting, not a backlog of self-clocked periods.
  send_feedback(on_command, command_.sequence);
  if (on_command && command_.closes()) session_.close();
}

void DriveSimulator::check_feedback_ack() noexcept {
  // An acknowledgement of feedback never sent cannot come from a sound controller: as bad as none.
  const std::uint32_t sent = session_.feedback_sequence();
  const std::uint32_t ack = command_.feedback_ack;
  const std::uint64_t lag = ack <= sent ? sent - ack : UINT64_MAX;
  const bool within = lag <= static_cast<std::uint64_t>(options_.max_feedback_lag);
  if (!within && command_.enabled() && !ack_lag_tripped_) {
    ack_lag_tripped_ = true;
    ++counters_.ack_lag_trips;
  } else if (ack_lag_tripped_ && within && !command_.enabled()) {
    ack_lag_tripped_ = false;
  }
}

void DriveSimulator::send_feedback(bool answer, std::uint32_t command_ack) noexcept {
  SensorSample s;
  if (!answer) {
    // Nothing to send; delayed packets still leave on time.
  } else if (!drive_.sample(s)) {
    ++counters_.feedback_dropped;
  } else if (session_.active()) {
    FeedbackPacket packet;
    packet.sample_sequence = s.sequence;
    packet.status = s.drive_status;
    packet.drive_time_ns = s.timestamp_ns;
    packet.motor_counts = s.motor_counts;
    packet.link_counts = s.link_counts;
    packet.motor_velocity = static_cast<float>(s.motor_velocity);
    packet.link_velocity = static_cast<float>(s.link_velocity);
    packet.applied_torque = static_cast<float>(s.applied_torque);
    // A sample that a scheduled feedback_delay holds back answers the command of its time.
    packet.command_ack = s.command_age < command_ack ? command_ack - s.command_age : 0;
    const FeedbackBytes bytes = session_.seal(packet);
    ++counters_.feedback_sent;
    feedback_faults_.submit(bytes, [&](std::span<const std::uint8_t> b) {
      if (socket_.send(b))
        ++counters_.link.sent;
      else
        ++counters_.link.send_errors;
    });
  }
  feedback_faults_.tick([&](std::span<const std::uint8_t> b) {
    if (socket_.send(b))
      ++counters_.link.sent;
    else
      ++counters_.link.send_errors;
  });
  counters_.feedback_faults = feedback_faults_.counters();
}

bool DriveSimulator::service(std::int64_t now_ns) noexcept {
  if (drain(now_ns)) {
    step(true, now_ns);
    return true;
  }
  if (session_.active() && !stepped_once_ && now_ns >= idle_since_ns_ + period_ns_) {
    // Confirmed, never commanded: no period runs, but the silence counts towards letting
    // another handshake replace the session (a controller that died right after its handshake).
    session_.note_idle_period();
    idle_since_ns_ = now_ns;
    // The drive's periods go on while it waits for its first command: a feedback that an
    // injected delay holds back (the session's confirmation) leaves after its periods, as over
    // a slow link, not never.
    feedback_faults_.tick([&](std::span<const std::uint8_t> b) {
      if (socket_.send(b))
        ++counters_.link.sent;
      else
        ++counters_.link.send_errors;
    });
  }
  // No new command: the plant goes on in real time. Without a session there is nobody to answer
  // and nothing to simulate.
  if (session_.active() && stepped_once_ && now_ns >= next_self_step_ns()) {
    step(false, now_ns);
    return true;
  }
  return false;
}

std::int64_t DriveSimulator::next_self_step_ns() const noexcept {
  // After a commanded step, wait one and a half periods: commands arrive once a period with
  // jitter, and stepping just before a late one would run two periods back to back. Without
  // commands the drive then keeps its own period.
  return last_step_ns_ + (last_step_on_command_ ? period_ns_ + period_ns_ / 2 : period_ns_);
}

void DriveSimulator::step_now(std::int64_t now_ns) noexcept {
  const bool fresh = drain(now_ns);
  step(fresh, now_ns);
}

void DriveSimulator::run(double duration, const std::atomic<bool>& stop) noexcept {
  const std::int64_t start = monotonic_now_ns();
  // Up to 1e9 s (32 years) converts to nanoseconds without overflow; longer, and NaN, is
  // "until stopped", as 0 is.
  const std::int64_t end = duration > 0.0 && duration < 1e9
                               ? start + static_cast<std::int64_t>(duration * 1e9)
                               : INT64_MAX;
  while (!stop.load(std::memory_order_relaxed)) {
    const std::int64_t now = monotonic_now_ns();
    if (now >= end) break;
    // Sleep on the socket until a command arrives or the next self-clocked step is due.
    const std::int64_t due = stepped_once_ ? next_self_step_ns() : now + period_ns_;
    const std::int64_t wait = due - now;
    if (wait > 0) socket_.wait_readable(wait < 100'000'000 ? wait : 100'000'000);
    service(monotonic_now_ns());
  }
}

}  // namespace seaforce::rt
