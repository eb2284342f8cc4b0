#pragma once
/// Helpers for the drive-protocol tests: fixed keys, loopback addresses, and a drive's side of a
/// session on a real socket (a DriveSession behind a UdpSocket) to complete handshakes with.

#include <arpa/inet.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdint>

#include "seaforce/rt/drive_session.hpp"
#include "seaforce/rt/periodic_timer.hpp"
#include "seaforce/rt/udp_actuator.hpp"
#include "seaforce/rt/udp_socket.hpp"

namespace seaforce::rt::testing {

inline ProtocolKey fixed_key(std::uint8_t fill) {
  std::array<std::uint8_t, kProtocolKeySize> bytes{};
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(fill + i);
  return ProtocolKey(bytes);
}

inline sockaddr_in loopback(std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(0x7F000001);
  return a;
}

/// The drive's end of a session on a loopback socket, serviced by hand.
class LoopbackDrive {
 public:
  explicit LoopbackDrive(const ProtocolKey& key, int idle_limit = 30)
      : socket_({"127.0.0.1", 0}), session_(key, idle_limit, false) {}

  /// Receives one datagram (waiting up to 50 ms) and hands it to the session; answers a hello.
  DriveDatagram receive_one(CommandPacket& command) {
    std::array<std::uint8_t, kMaxPacketSize + 1> buffer{};
    sockaddr_in from{};
    if (!socket_.wait_readable(50'000'000)) return DriveDatagram::kDropped;
    const long n = socket_.receive(buffer, from);
    if (n < 0) return DriveDatagram::kDropped;
    const std::size_t length =
        static_cast<std::size_t>(n) > buffer.size() ? buffer.size() : static_cast<std::size_t>(n);
    HandshakeReply reply{};
    const DriveDatagram result =
        session_.handle(std::span<const std::uint8_t>(buffer.data(), length), from,
                        monotonic_now_ns(), command, reply);
    if (result == DriveDatagram::kReply) (void)socket_.send_to(reply, from);
    if (result == DriveDatagram::kFirstCommand) socket_.set_peer(from);
    return result;
  }

  /// Completes the handshake with `actuator`: hello, challenge, hello, accept, then the
  /// confirming command, answered with one feedback datagram as a drive would.
  void open_session(UdpActuator& actuator) {
    CommandPacket command;
    actuator.send_hello();
    for (int round = 0; round < 2; ++round) {
      ASSERT_EQ(receive_one(command), DriveDatagram::kReply);
      ASSERT_TRUE(actuator.socket().wait_readable(50'000'000));
      ASSERT_FALSE(actuator.poll_handshake());
    }
    ASSERT_EQ(receive_one(command), DriveDatagram::kFirstCommand);
    ASSERT_TRUE(command.flags & kCommandHandshake);
    FeedbackPacket answer;
    answer.command_ack = command.sequence;
    ASSERT_TRUE(socket_.send(session_.seal(answer)));
    ASSERT_TRUE(actuator.socket().wait_readable(50'000'000));
    ASSERT_TRUE(actuator.poll_handshake());
    actuator.start();  // established already: returns at once
  }

  UdpSocket& socket() { return socket_; }
  DriveSession& session() { return session_; }

 private:
  UdpSocket socket_;
  DriveSession session_;
};

}  // namespace seaforce::rt::testing
