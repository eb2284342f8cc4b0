#include "seaforce/rt/udp_socket.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <system_error>
#include <utility>

#include "seaforce/core/config_error.hpp"

namespace seaforce::rt {

UdpEndpoint parse_endpoint(const std::string& text, const std::string& field) {
  UdpEndpoint endpoint;
  std::string port_text = text;
  const auto colon = text.rfind(':');
  if (colon != std::string::npos) {
    endpoint.host = text.substr(0, colon);
    port_text = text.substr(colon + 1);
  }
  unsigned value = 0;
  const auto* end = port_text.data() + port_text.size();
  const auto result = std::from_chars(port_text.data(), end, value);
  if (port_text.empty() || result.ec != std::errc() || result.ptr != end || value > 65535) {
    throw ConfigError(field + " = '" + text +
                      "' is not an endpoint: expected HOST:PORT or PORT, port in [0, 65535]");
  }
  endpoint.port = static_cast<std::uint16_t>(value);
  return endpoint;
}

bool is_loopback(const sockaddr_in& address) noexcept {
  return (ntohl(address.sin_addr.s_addr) >> 24) == 127;
}

bool same_endpoint(const sockaddr_in& a, const sockaddr_in& b) noexcept {
  return a.sin_addr.s_addr == b.sin_addr.s_addr && a.sin_port == b.sin_port;
}

sockaddr_in resolve_endpoint(const UdpEndpoint& endpoint, bool allow_non_loopback,
                             const std::string& field) {
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(endpoint.port);
  if (inet_pton(AF_INET, endpoint.host.c_str(), &address.sin_addr) != 1) {
    throw ConfigError(field + " = '" + endpoint.host +
                      "' is not a numeric IPv4 address (names are not resolved)");
  }
  if (!allow_non_loopback && !is_loopback(address)) {
    throw ConfigError(field + " = '" + endpoint.host +
                      "' is not a loopback address: allowed 127.0.0.0/8 unless non-loopback "
                      "addresses are enabled explicitly (--allow-network)");
  }
  return address;
}

UdpSocket::UdpSocket(const UdpEndpoint& local, bool allow_non_loopback)
    : allow_non_loopback_(allow_non_loopback) {
  const sockaddr_in address = resolve_endpoint(local, allow_non_loopback, "bind address");
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "socket");
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0) {
    const int error = errno;
    close();
    throw std::system_error(error, std::generic_category(),
                            "bind " + local.host + ":" + std::to_string(local.port));
  }
  sockaddr_in bound{};
  socklen_t length = sizeof(bound);
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &length);
  local_port_ = ntohs(bound.sin_port);
}

UdpSocket::~UdpSocket() { close(); }

UdpSocket::UdpSocket(UdpSocket&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      allow_non_loopback_(other.allow_non_loopback_),
      local_port_(other.local_port_),
      has_peer_(other.has_peer_),
      peer_(other.peer_) {}

UdpSocket& UdpSocket::operator=(UdpSocket&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = std::exchange(other.fd_, -1);
    allow_non_loopback_ = other.allow_non_loopback_;
    local_port_ = other.local_port_;
    has_peer_ = other.has_peer_;
    peer_ = other.peer_;
  }
  return *this;
}

void UdpSocket::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void UdpSocket::set_peer(const UdpEndpoint& peer) {
  set_peer(resolve_endpoint(peer, allow_non_loopback_, "peer address"));
}

void UdpSocket::set_peer(const sockaddr_in& peer) noexcept {
  peer_ = peer;
  has_peer_ = true;
}

bool UdpSocket::send(std::span<const std::uint8_t> bytes) noexcept {
  if (!has_peer_) return false;
  return send_to(bytes, peer_);
}

bool UdpSocket::send_to(std::span<const std::uint8_t> bytes, const sockaddr_in& to) noexcept {
  if (fd_ < 0 || (!allow_non_loopback_ && !is_loopback(to))) return false;
  const ssize_t sent = ::sendto(fd_, bytes.data(), bytes.size(), MSG_DONTWAIT,
                                reinterpret_cast<const sockaddr*>(&to), sizeof(to));
  return sent == static_cast<ssize_t>(bytes.size());
}

long UdpSocket::receive(std::span<std::uint8_t> buffer, sockaddr_in& from) noexcept {
  if (fd_ < 0) return -1;
  socklen_t length = sizeof(from);
  // MSG_TRUNC makes the kernel return the datagram's real length even when it does not fit,
  // so an oversized packet is seen (and dropped) as such instead of as a truncated one.
  const ssize_t n = ::recvfrom(fd_, buffer.data(), buffer.size(), MSG_DONTWAIT | MSG_TRUNC,
                               reinterpret_cast<sockaddr*>(&from), &length);
  if (n < 0) return -1;
  return static_cast<long>(n);
}

bool UdpSocket::wait_readable(std::int64_t timeout_ns) noexcept {
  if (fd_ < 0) return false;
  pollfd p{fd_, POLLIN, 0};
  if (timeout_ns < 0) timeout_ns = 0;
  const timespec timeout{static_cast<time_t>(timeout_ns / 1'000'000'000),
                         static_cast<long>(timeout_ns % 1'000'000'000)};
  return ::ppoll(&p, 1, &timeout, nullptr) > 0 && (p.revents & POLLIN) != 0;
}

}  // namespace seaforce::rt
