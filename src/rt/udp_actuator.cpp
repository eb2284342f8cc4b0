#include "seaforce/rt/udp_actuator.hpp"

#include <array>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/rt/periodic_timer.hpp"

namespace seaforce::rt {

namespace {
const UdpActuatorOptions& validated(const UdpActuatorOptions& options) {
  if (!options.key) {
    throw ConfigError(
        "udp.key: the udp backend needs the drive's shared key: give --key-file PATH (make one "
        "with `seaforce keygen PATH`)");
  }
  Validator("udp")
      .in_range("handshake_timeout", options.handshake_timeout, 0.001, 600.0)
      .in_range_int("max_datagrams_per_read", options.max_datagrams_per_read, 1, 1'000'000)
      .throw_if_invalid();
  return options;
}
}  // namespace

UdpActuator::UdpActuator(const UdpActuatorOptions& options)
    : options_(validated(options)),
      socket_(options.local, options.allow_non_loopback),
      drive_address_(resolve_endpoint(options.drive, options.allow_non_loopback, "drive address")),
      session_(*options.key) {
  socket_.set_peer(drive_address_);
}

void UdpActuator::send_hello() noexcept {
  // Not counted in `sent`, which counts commands; a lost hello is simply sent again.
  ++counters_.handshake_attempts;
  confirmed_ = false;
  first_sample_ready_ = false;
  (void)socket_.send(session_.hello());
}

void UdpActuator::take_handshake_datagram(std::span<const std::uint8_t> bytes) noexcept {
  ParseStatus status = ParseStatus::kWrongType;
  const std::uint8_t type = peek_type(bytes);
  if (type == static_cast<std::uint8_t>(PacketType::kChallenge)) {
    HelloBytes again{};
    status = session_.challenge(bytes, again);
    if (status == ParseStatus::kOk) (void)socket_.send(again);
  } else if (type == static_cast<std::uint8_t>(PacketType::kAccept)) {
    status = session_.accept(bytes);
    if (status == ParseStatus::kOk) {
      ++counters_.sessions;
      send_command(0.0, kCommandHandshake);  // disabled; the drive answers without a period
    }
  } else if (type == static_cast<std::uint8_t>(PacketType::kFeedback) && session_.established()) {
    ++counters_.datagrams;  // feedback, counted as the loop's are
    FeedbackPacket packet;
    ReplayVerdict verdict = ReplayVerdict::kTooOld;
    status = session_.open(bytes, packet, verdict);
    if (status == ParseStatus::kOk && verdict == ReplayVerdict::kFresh) {
      first_sample_ = packet;
      first_sample_ready_ = true;
      confirmed_ = true;
    }
  }
  // The handshake's own datagrams are counted as a session, not among the feedback datagrams.
  if (status != ParseStatus::kOk) {
    if (type != static_cast<std::uint8_t>(PacketType::kFeedback)) ++counters_.datagrams;
    ++counters_.dropped[static_cast<std::size_t>(status)];
  }
}

bool UdpActuator::poll_handshake() noexcept {
  std::array<std::uint8_t, kMaxPacketSize + 1> buffer{};
  for (int i = 0; i < options_.max_datagrams_per_read && !confirmed_; ++i) {
    sockaddr_in from{};
    const long n = socket_.receive(buffer, from);
    if (n < 0) break;
    if (!same_endpoint(from, drive_address_)) {
      ++counters_.datagrams;
      ++counters_.foreign;
      continue;
    }
    const std::size_t length =
        static_cast<std::size_t>(n) > buffer.size() ? buffer.size() : static_cast<std::size_t>(n);
    take_handshake_datagram(std::span<const std::uint8_t>(buffer.data(), length));
  }
  return confirmed_;
}

void UdpActuator::start() {
  if (confirmed_) return;
  const std::int64_t deadline =
      monotonic_now_ns() + static_cast<std::int64_t>(options_.handshake_timeout * 1e9);
  while (!confirmed_ && monotonic_now_ns() < deadline) {
    send_hello();
    const std::int64_t retry = monotonic_now_ns() + kHandshakeRetryNs;
    while (!poll_handshake() && monotonic_now_ns() < retry) {
      socket_.wait_readable(retry - monotonic_now_ns());
    }
  }
  if (!confirmed_) {
    char timeout[32];
    std::snprintf(timeout, sizeof(timeout), "%g", options_.handshake_timeout);
    throw std::runtime_error(
        "udp: no authenticated session with the drive at " + options_.drive.host + ":" +
        std::to_string(options_.drive.port) + " within " + timeout + " s (" +
        std::to_string(counters_.handshake_attempts) +
        " handshakes tried): is it running, with the same key file, and not held by another "
        "live session?");
  }
}

void UdpActuator::stop() noexcept {
  enabled_ = false;
  constexpr int kGoodbyeCommands = 3;
  for (int i = 0; i < kGoodbyeCommands; ++i) {
    send_command(0.0, i + 1 == kGoodbyeCommands ? kCommandClose : 0);
  }
}

void UdpActuator::send_command(double setpoint, std::uint16_t extra_flags) noexcept {
  CommandPacket packet;
  packet.flags = static_cast<std::uint16_t>((enabled_ ? kCommandEnable : 0) | extra_flags);
  packet.host_time_ns = static_cast<std::uint64_t>(monotonic_now_ns());
  packet.setpoint = static_cast<float>(enabled_ ? setpoint : 0.0);
  packet.mode = options_.mode;
  packet.feedback_ack = session_.window().newest();
  CommandBytes bytes;
  if (session_.seal(packet, bytes) && socket_.send(bytes)) {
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
  // The handshake's confirming feedback is the first sample; anything newer replaces it.
  bool have_new = first_sample_ready_;
  bool have_any = have_new;
  FeedbackPacket chosen = first_sample_;
  first_sample_ready_ = false;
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
    ReplayVerdict verdict = ReplayVerdict::kTooOld;
    const std::size_t length =
        static_cast<std::size_t>(n) > buffer.size() ? buffer.size() : static_cast<std::size_t>(n);
    const ParseStatus status =
        session_.open(std::span<const std::uint8_t>(buffer.data(), length), packet, verdict);
    if (status != ParseStatus::kOk) {
      ++counters_.dropped[static_cast<std::size_t>(status)];
      continue;
    }
    if (verdict == ReplayVerdict::kFresh) {
      chosen = packet;
      have_new = true;
      have_any = true;
    } else if (!have_new) {
      chosen = packet;
      have_any = true;
    }
  }
  if (!have_any) return ReadStatus::kNoSample;

  out.sequence = chosen.sample_sequence;
  out.timestamp_ns = chosen.drive_time_ns;
  out.motor_counts = chosen.motor_counts;
  out.link_counts = chosen.link_counts;
  out.motor_velocity = chosen.motor_velocity;
  out.link_velocity = chosen.link_velocity;
  out.applied_torque = chosen.applied_torque;
  out.drive_status = chosen.status;
  // The age of the sample in commands: how many this side sent after the one the drive applied
  // when it latched the encoders. An acknowledgement of a command never sent is no answer to
  // anything this side said: the largest age, so that it is never used.
  const std::uint32_t newest = session_.newest_command();
  out.command_age = chosen.command_ack <= newest ? newest - chosen.command_ack : UINT32_MAX;
  return ReadStatus::kSample;
}

LinkCounters UdpActuator::link_counters() const noexcept {
  LinkCounters c = counters_;
  c.set_sequence_counts(session_.window().counters());
  return c;
}

}  // namespace seaforce::rt
