// libFuzzer target: the drive's session logic (DriveSession) against an attacker who sees every
// datagram of a real session and may replay, reorder, truncate, bit-flip, reseal with a wrong
// key, send garbage or open handshakes of its own, from the controller's address or another.
//
// The input is a script of 4-byte steps: [operation, argument, argument, argument]. A genuine
// ControllerSession sends its hello and commands when the script says so. Invariants:
//   - every command the drive applies is one the genuine controller sealed, byte for byte, and
//     applied at most once, in increasing sequence order;
//   - the drive never switches to a session the genuine controller did not open.
// Built and run by fuzz/run.sh.

#include <arpa/inet.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "seaforce/rt/controller_session.hpp"
#include "seaforce/rt/drive_session.hpp"
#include "seaforce/rt/udp_socket.hpp"

namespace {

using namespace seaforce::rt;

sockaddr_in address(std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(0x7F000001);
  return a;
}

ProtocolKey key(std::uint8_t fill) {
  std::array<std::uint8_t, 32> k{};
  k.fill(fill);
  return ProtocolKey(k);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ProtocolKey shared = key(0x5A);
  static const ProtocolKey other = key(0xA5);
  const sockaddr_in controller_address = address(40000);
  const sockaddr_in intruder_address = address(40001);

  DriveSession drive(shared, 4, false);
  ControllerSession controller(shared);
  ControllerSession intruder(other);
  std::vector<std::vector<std::uint8_t>> wire;  // every datagram the genuine controller sent
  std::vector<CommandBytes> genuine;            // its commands, by sequence - 1
  std::uint32_t genuine_session = 0;
  std::uint32_t last_applied = 0;
  std::uint32_t applied_session = 0;

  std::int64_t now = 1'000'000'000;  // the drive's clock; the script moves it
  const auto deliver = [&](auto& self, std::span<const std::uint8_t> bytes,
                           const sockaddr_in& from) -> void {
    CommandPacket command;
    HandshakeReply reply{};
    const DriveDatagram result = drive.handle(bytes, from, now, command, reply);
    if (result == DriveDatagram::kReply && same_endpoint(from, controller_address)) {
      // The genuine controller answers a challenge to its hello at once (recorded on the wire).
      HelloBytes again{};
      if (controller.challenge(reply, again) == ParseStatus::kOk) {
        wire.emplace_back(again.begin(), again.end());
        self(self, again, from);
      } else if (controller.accept(reply) == ParseStatus::kOk) {
        genuine_session = controller.session();
      }
    }
    if (result == DriveDatagram::kCommand || result == DriveDatagram::kFirstCommand) {
      if (command.session != genuine_session || drive.session() != genuine_session) std::abort();
      if (command.sequence == 0 || command.sequence > genuine.size()) std::abort();
      const CommandBytes& original = genuine[command.sequence - 1];
      if (std::memcmp(original.data(), bytes.data(), original.size()) != 0) std::abort();
      if (applied_session == command.session && command.sequence <= last_applied) std::abort();
      applied_session = command.session;
      last_applied = command.sequence;
    }
  };

  for (std::size_t at = 0; at + 4 <= size; at += 4) {
    const std::uint8_t op = data[at];
    const std::uint8_t a = data[at + 1];
    const std::uint8_t b = data[at + 2];
    const std::uint8_t c = data[at + 3];
    const auto pick = [&]() -> std::vector<std::uint8_t>* {
      if (wire.empty()) return nullptr;
      return &wire[(static_cast<std::size_t>(a) << 8 | b) % wire.size()];
    };
    switch (op % 10) {
      case 0: {  // the genuine controller opens a (new) session
        const HelloBytes hello = controller.hello();
        genuine.clear();
        genuine_session = 0;
        wire.emplace_back(hello.begin(), hello.end());
        deliver(deliver, hello, controller_address);
        break;
      }
      case 1: {  // the genuine controller sends a command
        CommandPacket p;
        p.flags = (a & 1) ? kCommandEnable : 0;
        p.setpoint = static_cast<float>(b) / 100.0f;
        p.feedback_ack = c;
        CommandBytes bytes;
        if (!controller.seal(p, bytes)) break;
        genuine.push_back(bytes);
        wire.emplace_back(bytes.begin(), bytes.end());
        deliver(deliver, bytes, controller_address);
        break;
      }
      case 2:  // replay a captured datagram from the controller's address
      case 3:  // ... or from another
        if (auto* d = pick())
          deliver(deliver, *d, op % 10 == 2 ? controller_address : intruder_address);
        break;
      case 4:  // flip one bit of a captured datagram
        if (auto* d = pick()) {
          std::vector<std::uint8_t> copy = *d;
          copy[c % copy.size()] ^= static_cast<std::uint8_t>(1u << (b % 8));
          deliver(deliver, copy, controller_address);
        }
        break;
      case 5:  // truncate a captured datagram
        if (auto* d = pick()) {
          deliver(deliver, std::span<const std::uint8_t>(d->data(), c % d->size()),
                  controller_address);
        }
        break;
      case 6:  // reseal a tampered captured datagram with the wrong key
        if (auto* d = pick()) {
          std::vector<std::uint8_t> copy = *d;
          copy[kHeaderSize + c % (copy.size() - kHeaderSize)] ^= b;
          const PacketAuthenticator wrong(other.bytes());
          reseal(copy, wrong);
          deliver(deliver, copy, controller_address);
        }
        break;
      case 7: {  // an intruder with another key tries a handshake of its own
        const HelloBytes hello = intruder.hello();
        deliver(deliver, hello, (a & 1) ? controller_address : intruder_address);
        break;
      }
      case 8:  // the drive runs a period without a command; its clock moves on (up to 0.26 s)
        drive.note_idle_period();
        now += 333'333 + static_cast<std::int64_t>(c) * 1'000'000;
        break;
      case 9: {  // garbage
        std::vector<std::uint8_t> noise(1 + c % kMaxPacketSize);
        for (std::size_t i = 0; i < noise.size(); ++i)
          noise[i] = static_cast<std::uint8_t>(a + b * i);
        deliver(deliver, noise, controller_address);
        break;
      }
    }
  }
  return 0;
}
