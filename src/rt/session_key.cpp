#include "seaforce/rt/session_key.hpp"

#include <sodium.h>

#include <string_view>

namespace seaforce::rt {

Nonce random_nonce() noexcept {
  Nonce n{};
  randombytes_buf(n.data(), n.size());
  return n;
}

std::uint32_t random_session_id() noexcept {
  std::uint32_t id = 0;
  while (id == 0) id = randombytes_random();
  return id;
}

ProtocolKey derive_session_key(const ProtocolKey& key, const Nonce& client_nonce,
                               const Nonce& drive_nonce, std::uint32_t session) noexcept {
  constexpr std::string_view kLabel = "seaforce-drive-session";
  std::array<std::uint8_t, kLabel.size() + 2 * kNonceSize + 4> input{};
  std::size_t at = 0;
  for (const char c : kLabel) input[at++] = static_cast<std::uint8_t>(c);
  for (const std::uint8_t b : client_nonce) input[at++] = b;
  for (const std::uint8_t b : drive_nonce) input[at++] = b;
  for (int i = 0; i < 4; ++i) input[at++] = static_cast<std::uint8_t>(session >> (8 * i));
  std::array<std::uint8_t, kProtocolKeySize> derived{};
  crypto_generichash(derived.data(), derived.size(), input.data(), input.size(), key.bytes().data(),
                     key.bytes().size());
  ProtocolKey out(derived);
  sodium_memzero(derived.data(), derived.size());
  return out;
}

}  // namespace seaforce::rt
