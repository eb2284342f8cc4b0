// libFuzzer target: the drive-protocol parsers (both packet types) on arbitrary bytes.
//
// Invariants checked on every input:
//   - decode() never reads outside the input (AddressSanitizer) and never crashes;
//   - whatever decodes as a packet re-encodes to the very same bytes (the format has no slack);
//   - the same bytes with a recomputed checksum reach the field checks, so the fuzzer explores
//     what lies behind the CRC-32 instead of stopping at it.
// Built and run by fuzz/run.sh.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "seaforce/rt/crc32.hpp"
#include "seaforce/rt/drive_protocol.hpp"

namespace {

using namespace seaforce::rt;

template <class Packet>
void check_round_trip(std::span<const std::uint8_t> bytes) {
  Packet packet;
  if (decode(bytes, packet) != ParseStatus::kOk) return;
  const auto again = encode(packet);
  if (again.size() != bytes.size() || std::memcmp(again.data(), bytes.data(), bytes.size()) != 0) {
    std::abort();  // a packet that decodes must be exactly what encode() writes
  }
}

void check(std::span<const std::uint8_t> bytes) {
  check_round_trip<FeedbackPacket>(bytes);
  check_round_trip<CommandPacket>(bytes);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> raw(data, size);
  check(raw);
  if (size >= 8 && size <= kMaxPacketSize + 8) {
    std::vector<std::uint8_t> fixed(data, data + size);
    const std::uint32_t crc = crc32(std::span<const std::uint8_t>(fixed.data(), size - 4));
    for (int i = 0; i < 4; ++i) fixed[size - 4 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
    check(fixed);
  }
  return 0;
}
