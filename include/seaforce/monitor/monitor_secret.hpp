#pragma once
/// The monitor's session secret: whoever holds it may watch the run, stop it and change the
/// controller's gains; every request without it is refused (403). Made fresh for each run, or
/// read from a file only its owner can read (like the drive protocol's key file).

#include <string>
#include <string_view>

namespace seaforce::monitor {

/// 32 random bytes (libsodium) as 64 lower-case hex digits.
[[nodiscard]] std::string make_monitor_secret();

/// The first line of `path`, which must be a regular file of mode 0600 or 0400 holding 16 to 256
/// printable characters without spaces. ConfigError naming `field`, the file and what is wrong.
[[nodiscard]] std::string read_monitor_secret(const std::string& path, const std::string& field);

/// Compares in time that depends on the lengths only (sodium_memcmp).
[[nodiscard]] bool secret_matches(std::string_view given, std::string_view secret) noexcept;

}  // namespace seaforce::monitor
