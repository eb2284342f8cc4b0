#pragma once
/// The long-term secret of the drive protocol: 32 random bytes that the controller and the drive
/// both hold, read from a key file and never from a scenario or a command line. Every session
/// derives its own key from it (session_key.hpp), so the long-term key only ever authenticates
/// the handshake.
///
/// Key file: exactly 64 hexadecimal digits (the 32 bytes, most significant nibble first), an
/// optional trailing newline and nothing else; a regular file that neither group nor others may
/// read, write or execute (mode 0600 or 0400), like an SSH private key. `seaforce keygen PATH`
/// writes one from libsodium's randombytes.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace seaforce::rt {

inline constexpr std::size_t kProtocolKeySize = 32;

/// sodium_init(), once per process (idempotent and thread-safe). Configuration time only: throws
/// std::runtime_error when libsodium cannot initialise (no entropy source).
void initialize_crypto();

/// 32 secret bytes, wiped when destroyed.
class ProtocolKey {
 public:
  ProtocolKey() noexcept = default;
  explicit ProtocolKey(const std::array<std::uint8_t, kProtocolKeySize>& bytes) noexcept
      : bytes_(bytes) {}
  ProtocolKey(const ProtocolKey&) noexcept = default;
  ProtocolKey& operator=(const ProtocolKey&) noexcept = default;
  ~ProtocolKey();

  /// A fresh key from libsodium's CSPRNG (calls initialize_crypto()).
  [[nodiscard]] static ProtocolKey generate();

  [[nodiscard]] std::span<const std::uint8_t, kProtocolKeySize> bytes() const noexcept {
    return bytes_;
  }

 private:
  std::array<std::uint8_t, kProtocolKeySize> bytes_{};
};

/// Reads and checks a key file (format above). Throws ConfigError naming `field`, the path and
/// what is wrong: missing, not a regular file, accessible by group or others, or not 64 hex digits.
[[nodiscard]] ProtocolKey read_key_file(const std::string& path,
                                        const std::string& field = "--key-file");

/// Writes a new random key to `path`, created with mode 0600. Refuses to overwrite an existing
/// file (ConfigError); std::system_error when the file cannot be written.
void write_new_key_file(const std::string& path);

}  // namespace seaforce::rt
