#pragma once
/// A non-blocking IPv4 UDP socket for the drive protocol, loopback by default.
///
/// Addresses are numeric only (inet_pton: no name resolution, no DNS on the control path). A
/// socket refuses to bind to, or send to, an address outside 127.0.0.0/8 unless
/// allow_non_loopback is set: a controller must be told explicitly to talk to a network.
/// Construction and configuration throw; send(), receive() and wait_readable() are noexcept and
/// allocation-free for the real-time loop.

#include <netinet/in.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace seaforce::rt {

struct UdpEndpoint {
  std::string host = "127.0.0.1";  ///< numeric IPv4 address
  std::uint16_t port = 0;          ///< 0 = any free port (bind only)
};

/// Parses "127.0.0.1:47000" or "47000" (host 127.0.0.1). Throws ConfigError naming `field`.
[[nodiscard]] UdpEndpoint parse_endpoint(const std::string& text, const std::string& field);

/// Throws ConfigError when host is not a numeric IPv4 address, or not loopback while
/// allow_non_loopback is false.
[[nodiscard]] sockaddr_in resolve_endpoint(const UdpEndpoint& endpoint, bool allow_non_loopback,
                                           const std::string& field);

[[nodiscard]] bool is_loopback(const sockaddr_in& address) noexcept;
[[nodiscard]] bool same_endpoint(const sockaddr_in& a, const sockaddr_in& b) noexcept;

class UdpSocket {
 public:
  /// Binds to `local` (throws ConfigError for a bad or refused address, std::system_error when
  /// the kernel refuses, e.g. the port is taken).
  explicit UdpSocket(const UdpEndpoint& local, bool allow_non_loopback = false);
  ~UdpSocket();
  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  /// The destination of send(). Throws like the constructor.
  void set_peer(const UdpEndpoint& peer);
  /// Sets the destination from an address already checked (e.g. the sender of a valid packet).
  void set_peer(const sockaddr_in& peer) noexcept;
  [[nodiscard]] bool has_peer() const noexcept { return has_peer_; }
  [[nodiscard]] const sockaddr_in& peer() const noexcept { return peer_; }

  /// Sends one datagram to the peer; false when there is none or the kernel refused.
  bool send(std::span<const std::uint8_t> bytes) noexcept;
  /// Sends one datagram to `to` (e.g. the answer to a handshake from a new peer); loopback only
  /// unless allow_non_loopback.
  bool send_to(std::span<const std::uint8_t> bytes, const sockaddr_in& to) noexcept;

  /// Receives one datagram if any is queued. Returns its real length (which may exceed
  /// buffer.size(): the excess is discarded, and the caller sees the true size), or -1 when
  /// nothing is queued. `from` gets the sender.
  long receive(std::span<std::uint8_t> buffer, sockaddr_in& from) noexcept;

  /// Waits until a datagram is queued or timeout_ns passes; true when one is queued.
  bool wait_readable(std::int64_t timeout_ns) noexcept;

  [[nodiscard]] std::uint16_t local_port() const noexcept { return local_port_; }
  [[nodiscard]] int fd() const noexcept { return fd_; }
  [[nodiscard]] bool allow_non_loopback() const noexcept { return allow_non_loopback_; }

 private:
  void close() noexcept;

  int fd_ = -1;
  bool allow_non_loopback_ = false;
  std::uint16_t local_port_ = 0;
  bool has_peer_ = false;
  sockaddr_in peer_{};
};

}  // namespace seaforce::rt
