#include "seaforce/rt/crc32.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string_view>

namespace seaforce::rt {
namespace {

std::span<const std::uint8_t> bytes_of(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

TEST(Crc32, MatchesTheStandardCheckValue) {
  // The catalogued check value of CRC-32/ISO-HDLC (Ethernet, zlib) for "123456789".
  EXPECT_EQ(crc32(bytes_of("123456789")), 0xCBF43926u);
  EXPECT_EQ(crc32(bytes_of("")), 0x00000000u);
  EXPECT_EQ(crc32(bytes_of("The quick brown fox jumps over the lazy dog")), 0x414FA339u);
}

TEST(Crc32, IsComputedAtCompileTime) {
  constexpr std::array<std::uint8_t, 9> digits{'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  static_assert(crc32(digits) == 0xCBF43926u);
}

TEST(Crc32, IncrementalUpdateEqualsOneShot) {
  const std::string_view text = "series elastic actuator";
  const std::uint32_t one_shot = crc32(bytes_of(text));
  const std::uint32_t split =
      crc32_update(crc32(bytes_of(text.substr(0, 7))), bytes_of(text.substr(7)));
  EXPECT_EQ(split, one_shot);
}

TEST(Crc32, DetectsEverySingleBitFlipOfAPacket) {
  std::array<std::uint8_t, 44> packet{};
  for (std::size_t i = 0; i < packet.size(); ++i)
    packet[i] = static_cast<std::uint8_t>(i * 37 + 11);
  const std::uint32_t reference = crc32(packet);
  for (std::size_t bit = 0; bit < packet.size() * 8; ++bit) {
    auto flipped = packet;
    flipped[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    EXPECT_NE(crc32(flipped), reference) << "bit " << bit;
  }
}

}  // namespace
}  // namespace seaforce::rt
