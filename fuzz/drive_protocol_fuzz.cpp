// libFuzzer target: the drive-protocol parsers (every packet type) on arbitrary bytes.
//
// Invariants checked on every input:
//   - decode() never reads outside the input (AddressSanitizer) and never crashes;
//   - raw bytes never authenticate: without the key the fuzzer cannot make a valid tag;
//   - the same bytes resealed with the key (tag and checksum recomputed) reach the field checks,
//     and whatever then decodes re-encodes to the very same bytes (the format has no slack);
//   - resealed with another key, nothing decodes: the tag is checked before any field is used.
// Built and run by fuzz/run.sh.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "seaforce/rt/drive_protocol.hpp"

namespace {

using namespace seaforce::rt;

std::array<std::uint8_t, 32> key_bytes(std::uint8_t fill) {
  std::array<std::uint8_t, 32> k{};
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = static_cast<std::uint8_t>(fill + 7 * i);
  return k;
}

const PacketAuthenticator& right_key() {
  static const PacketAuthenticator auth = [] {
    initialize_crypto();
    return PacketAuthenticator(std::span<const std::uint8_t, 32>(key_bytes(1)));
  }();
  return auth;
}

const PacketAuthenticator& wrong_key() {
  static const PacketAuthenticator auth(std::span<const std::uint8_t, 32>(key_bytes(2)));
  return auth;
}

std::uint32_t header_session(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < kHeaderSize) return 0;
  return static_cast<std::uint32_t>(bytes[8] | (bytes[9] << 8) | (bytes[10] << 16)) |
         (static_cast<std::uint32_t>(bytes[11]) << 24);
}

template <class Bytes>
void require_same(const Bytes& again, std::span<const std::uint8_t> bytes) {
  if (again.size() != bytes.size() || std::memcmp(again.data(), bytes.data(), bytes.size()) != 0) {
    std::abort();  // a packet that decodes must be exactly what encode() writes
  }
}

// How many of the five types decode; each that does must round-trip.
int decode_all(std::span<const std::uint8_t> bytes, const PacketAuthenticator& auth) {
  int ok = 0;
  const std::uint32_t session = header_session(bytes);
  if (CommandPacket c; decode(bytes, auth, session, c) == ParseStatus::kOk) {
    require_same(encode(c, auth), bytes);
    ++ok;
  }
  if (FeedbackPacket f; decode(bytes, auth, session, f) == ParseStatus::kOk) {
    require_same(encode(f, auth), bytes);
    ++ok;
  }
  if (HelloPacket h; decode(bytes, auth, h) == ParseStatus::kOk) {
    require_same(encode(h, auth), bytes);
    ++ok;
  }
  if (AcceptPacket a; decode(bytes, auth, a) == ParseStatus::kOk) {
    require_same(encode(a, auth), bytes);
    ++ok;
  }
  if (ChallengePacket c; decode(bytes, auth, c) == ParseStatus::kOk) {
    require_same(encode(c, auth), bytes);
    ++ok;
  }
  if (ok > 1) std::abort();  // the type byte decides: one type at most
  return ok;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> raw(data, size);
  if (decode_all(raw, right_key()) != 0) std::abort();  // a forged tag
  if (size >= kTrailerSize && size <= kMaxPacketSize + 8) {
    std::vector<std::uint8_t> sealed(data, data + size);
    reseal(sealed, right_key());
    (void)decode_all(sealed, right_key());
    if (decode_all(sealed, wrong_key()) != 0) std::abort();
  }
  return 0;
}
