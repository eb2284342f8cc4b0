#pragma once
/// The message authentication code of every drive-protocol datagram: keyed BLAKE2b (libsodium's
/// crypto_generichash) with a 32-byte key and a 16-byte (128-bit) output. The handshake is
/// authenticated with the long-term key, commands and feedback with the session's key.
///
/// The key block is absorbed once, at construction; each tag() then copies that state and hashes
/// only the message, which halves the cost for short datagrams. Real-time safe after
/// construction: no allocation, no exception; verify() compares in constant time.

#include <sodium.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace seaforce::rt {

inline constexpr std::size_t kTagSize = 16;
using Tag = std::array<std::uint8_t, kTagSize>;

class PacketAuthenticator {
 public:
  /// Holds no key: verify() is false for every input (a session not yet established).
  PacketAuthenticator() noexcept = default;
  /// initialize_crypto() must have run (protocol_key.hpp).
  explicit PacketAuthenticator(std::span<const std::uint8_t, 32> key) noexcept;
  PacketAuthenticator(const PacketAuthenticator&) noexcept = default;
  PacketAuthenticator& operator=(const PacketAuthenticator&) noexcept = default;
  ~PacketAuthenticator();

  [[nodiscard]] bool keyed() const noexcept { return keyed_; }
  [[nodiscard]] Tag tag(std::span<const std::uint8_t> message) const noexcept;
  /// True when `tag` is the tag of `message` under this key.
  [[nodiscard]] bool verify(std::span<const std::uint8_t> message,
                            std::span<const std::uint8_t, kTagSize> tag) const noexcept;

 private:
  crypto_generichash_state keyed_state_{};
  bool keyed_ = false;
};

}  // namespace seaforce::rt
