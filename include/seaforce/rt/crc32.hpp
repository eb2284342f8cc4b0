#pragma once
/// CRC-32 as used by Ethernet, zlib and PNG (IEEE 802.3): reflected polynomial 0xEDB88320,
/// initial value 0xFFFFFFFF, final XOR 0xFFFFFFFF. The check value of "123456789" is 0xCBF43926.
///
/// It protects every drive-protocol packet (docs/realtime.md). A table-driven byte-wise form is
/// fast enough for 32- and 48-byte packets at 3 kHz (tens of nanoseconds) and needs no
/// allocation; the table is built at compile time.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace seaforce::rt {

namespace detail {
[[nodiscard]] constexpr std::array<std::uint32_t, 256> make_crc32_table() noexcept {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int bit = 0; bit < 8; ++bit) c = (c & 1u) ? (0xEDB88320u ^ (c >> 1)) : (c >> 1);
    table[i] = c;
  }
  return table;
}
inline constexpr std::array<std::uint32_t, 256> kCrc32Table = make_crc32_table();
}  // namespace detail

/// Continues a CRC over more bytes: crc32_update(crc32_update(0, a), b) == crc32(a + b).
[[nodiscard]] constexpr std::uint32_t crc32_update(std::uint32_t crc,
                                                   std::span<const std::uint8_t> bytes) noexcept {
  std::uint32_t c = ~crc;
  for (const std::uint8_t b : bytes) c = detail::kCrc32Table[(c ^ b) & 0xFFu] ^ (c >> 8);
  return ~c;
}

/// The CRC-32 of a byte string.
[[nodiscard]] constexpr std::uint32_t crc32(std::span<const std::uint8_t> bytes) noexcept {
  return crc32_update(0, bytes);
}

}  // namespace seaforce::rt
