#include "seaforce/rt/udp_actuator.hpp"

#include <array>

#include "seaforce/rt/periodic_timer.hpp"

namespace seaforce::rt {

UdpActuator::UdpActuator(const UdpActuatorOptions& options)
    : options_(options),
      socket_(options.local, options.allow_non_loopback),
      drive_address_(resolve_endpoint(options.drive, options.allow_non_loopback, "drive address")),
      tracker_(options.sequence_bits) {
  socket_.set_peer(drive_address_);
}

void UdpActuator::start() { send_command(0.0); }

void UdpActuator::stop() noexcept {
  enabled_ = false;
  constexpr int kGoodbyeCommands = 3;
  for (int i = 0; i < kGoodbyeCommands; ++i) send_command(0.0);
}

void UdpActuator::send_command(double setpoint) noexcept {
  CommandPacket packet;
  packet.sequence = sequence_++;
  packet.flags = enabled_ ? kCommandEnable : 0;
  packet.host_time_ns = static_cast<std::uint64_t>(monotonic_now_ns());
  packet.setpoint = static_cast<float>(enabled_ ? setpoint : 0.0);
  packet.mode = options_.mode;
  packet.feedback_ack = tracker_.newest();
  const CommandBytes bytes = encode(packet);
  if (socket_.send(bytes)) {
    ++counters_.sent;
  } else {
    ++counters_.send_errors;
  }
}

void UdpActuator::write(const ActuatorCommand& command) noexcept {
  // The wire mode is fixed by the options; a command in the other unit is converted by the
  // caller (ControlCycle), so a mismatch here sends zero rather than a wrong unit.
  send_command(command.mode == options_.mode ? command.setpoint : 0.0);
}

ReadStatus UdpActuator::read(SensorSample& out) noexcept {
  // One byte more than the largest packet: with MSG_TRUNC the true length is reported anyway.
  std::array<std::uint8_t, kMaxPacketSize + 1> buffer{};
  bool have_new = false;
  bool have_any = false;
  FeedbackPacket chosen;
  for (int i = 0; i < options_.max_datagrams_per_read; ++i) {
    sockaddr_in from{};
    const long n = socket_.receive(buffer, from);
    if (n < 0) break;
    ++counters_.datagrams;
    if (!same_endpoint(from, drive_address_)) {
      ++counters_.foreign;
      continue;
    }
    FeedbackPacket packet;
    const std::size_t length =
        static_cast<std::size_t>(n) > buffer.size() ? buffer.size() : static_cast<std::size_t>(n);
    const ParseStatus status = decode(std::span<const std::uint8_t>(buffer.data(), length), packet);
    if (status != ParseStatus::kOk) {
      ++counters_.dropped[static_cast<std::size_t>(status)];
      continue;
    }
    const SequenceVerdict verdict = tracker_.observe(packet.sequence);
    if (carries_new_data(verdict)) {
      chosen = packet;
      have_new = true;
      have_any = true;
      ++counters_.accepted;
    } else if (!have_new) {
      chosen = packet;
      have_any = true;
    }
  }
  const SequenceCounters& s = tracker_.counters();
  counters_.lost = s.lost;
  counters_.duplicates = s.duplicates;
  counters_.old = s.old;
  counters_.restarts = s.restarts;
  if (!have_any) return ReadStatus::kNoSample;

  out.sequence = chosen.sequence;
  out.timestamp_ns = chosen.drive_time_ns;
  out.motor_counts = chosen.motor_counts;
  out.link_counts = chosen.link_counts;
  out.motor_velocity = chosen.motor_velocity;
  out.link_velocity = chosen.link_velocity;
  out.applied_torque = chosen.applied_torque;
  out.drive_status = chosen.status;
  return ReadStatus::kSample;
}

LinkCounters UdpActuator::link_counters() const noexcept { return counters_; }

}  // namespace seaforce::rt
