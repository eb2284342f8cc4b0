#include "seaforce/rt/packet_authenticator.hpp"

namespace seaforce::rt {

static_assert(kTagSize >= crypto_generichash_BYTES_MIN && kTagSize <= crypto_generichash_BYTES_MAX);

PacketAuthenticator::PacketAuthenticator(std::span<const std::uint8_t, 32> key) noexcept
    : keyed_(true) {
  crypto_generichash_init(&keyed_state_, key.data(), key.size(), kTagSize);
}

PacketAuthenticator::~PacketAuthenticator() { sodium_memzero(&keyed_state_, sizeof(keyed_state_)); }

Tag PacketAuthenticator::tag(std::span<const std::uint8_t> message) const noexcept {
  crypto_generichash_state state = keyed_state_;
  crypto_generichash_update(&state, message.data(), message.size());
  Tag out{};
  crypto_generichash_final(&state, out.data(), out.size());
  sodium_memzero(&state, sizeof(state));
  return out;
}

bool PacketAuthenticator::verify(std::span<const std::uint8_t> message,
                                 std::span<const std::uint8_t, kTagSize> tag) const noexcept {
  if (!keyed_) return false;
  const Tag expected = this->tag(message);
  return crypto_verify_16(expected.data(), tag.data()) == 0;
}

}  // namespace seaforce::rt
