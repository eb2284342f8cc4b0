// libFuzzer target: the safety supervisor's input path, fed from wire bytes.
//
// The input is cut into frames. Each frame carries a feedback datagram (its tag and checksum
// recomputed with a fixed session key, so that it parses and its contents reach the supervisor),
// then 16 bytes with the
// period's read status, timing, lifecycle request and controller output. Every period checks:
// the supervisor never crashes, its command is finite and within the torque limit, the state is
// one of the four, and a latched fault is only left through an accepted clear.
// Built and run by fuzz/run.sh.

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "seaforce/rt/drive_protocol.hpp"
#include "seaforce/rt/safety_supervisor.hpp"

namespace {

using namespace seaforce;
using namespace seaforce::rt;

constexpr std::size_t kFrame = kFeedbackPacketSize + 16;

const PacketAuthenticator& session_key() {
  static const PacketAuthenticator auth = [] {
    initialize_crypto();
    std::array<std::uint8_t, 32> key{};
    key.fill(0x42);
    return PacketAuthenticator(std::span<const std::uint8_t, 32>(key));
  }();
  return auth;
}

template <class T>
T read(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

SupervisorConfig fuzz_config(std::uint8_t selector) {
  SupervisorConfig c;
  c.clean_samples = 1 + selector % 8;  // short, so that every state is reachable
  c.encoders.counter_bits = (selector & 0x10) ? 16 : 32;
  c.sequence_bits = (selector & 0x20) ? 16 : 32;
  c.reaction = (selector & 0x40) ? SafeReaction::kZeroTorque : SafeReaction::kDamping;
  c.drive_enable_timeout = 2;
  return c;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  SafetySupervisor supervisor(fuzz_config(data[0]), 1.0 / 3000.0);
  const double limit = supervisor.config().torque_limit;
  for (std::size_t offset = 1; offset + kFrame <= size; offset += kFrame) {
    const std::uint8_t* f = data + offset;
    std::uint8_t datagram[kFeedbackPacketSize];
    std::memcpy(datagram, f, kFeedbackPacketSize);
    reseal(datagram, session_key());
    const std::uint32_t session = read<std::uint32_t>(datagram + 8);  // little-endian host

    FeedbackPacket packet;
    SensorSample sample;
    ReadStatus status = ReadStatus::kNoSample;
    if (decode(std::span<const std::uint8_t>(datagram, kFeedbackPacketSize), session_key(), session,
               packet) == ParseStatus::kOk) {
      status = ReadStatus::kSample;
      sample.sequence = packet.sample_sequence;
      sample.timestamp_ns = packet.drive_time_ns;
      sample.motor_counts = packet.motor_counts;
      sample.link_counts = packet.link_counts;
      sample.motor_velocity = packet.motor_velocity;
      sample.link_velocity = packet.link_velocity;
      sample.applied_torque = packet.applied_torque;
      sample.drive_status = packet.status;
    }
    const std::uint8_t* tail = f + kFeedbackPacketSize;
    const std::uint8_t control = tail[0];
    if (control & 0x01) status = ReadStatus::kNoSample;
    CycleTiming timing;
    timing.lateness_ns = static_cast<std::int64_t>(read<std::uint32_t>(tail + 1));
    timing.overrun = (control & 0x02) != 0;

    const SupervisorState before = supervisor.state();
    bool cleared = false;
    if (control & 0x04) supervisor.request_enable();
    if (control & 0x08) supervisor.request_disable();
    if (control & 0x10) cleared = supervisor.request_clear();
    if (before == SupervisorState::kFault && supervisor.state() != SupervisorState::kFault &&
        !cleared) {
      std::abort();  // a fault was left without an accepted clear
    }

    supervisor.check_input(status, sample, timing);
    ControllerOutput output;
    output.tau_m = static_cast<double>(read<float>(tail + 5)) * ((control & 0x20) ? 1e6 : 1.0);
    output.w = static_cast<double>(read<float>(tail + 9));
    output.status.flags = (control & 0x40) ? read<std::uint16_t>(tail + 13) : 0;
    // The last byte of the frame: a tracking error of +-6.4 Nm in 0.05 Nm steps, enough to drive
    // the oscillation check's growth signature.
    const double tracking_error = static_cast<double>(static_cast<std::int8_t>(tail[15])) * 0.05;
    const SupervisedCommand command = supervisor.check_output(output, tracking_error);

    if (!std::isfinite(command.torque) || std::abs(command.torque) > limit) std::abort();
    if (!supervisor.measurement().fresh && command.torque != 0.0) {
      std::abort();  // a command computed from a measurement that is not fresh
    }
    if (static_cast<int>(supervisor.state()) > static_cast<int>(SupervisorState::kFault)) {
      std::abort();
    }
    if (supervisor.state() == SupervisorState::kFault && supervisor.latched().empty()) {
      std::abort();  // in fault, something must be latched
    }
  }
  return 0;
}
