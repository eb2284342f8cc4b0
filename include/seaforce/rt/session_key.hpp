#pragma once
/// Per-session keys of the drive protocol. The handshake exchanges two random 16-byte nonces, one
/// from each side, and the drive picks a session number; both sides then derive the session's
/// key as keyed BLAKE2b-256 under the long-term key of
///   "seaforce-drive-session" || client_nonce || drive_nonce || session (u32, little-endian).
/// A captured session is therefore worthless in any other: its datagrams carry another session
/// number and fail the other session's tag, and a replayed hello cannot be completed without the
/// long-term key.

#include <array>
#include <cstdint>

#include "seaforce/rt/protocol_key.hpp"

namespace seaforce::rt {

inline constexpr std::size_t kNonceSize = 16;
using Nonce = std::array<std::uint8_t, kNonceSize>;

/// A nonce from libsodium's CSPRNG (initialize_crypto() must have run).
[[nodiscard]] Nonce random_nonce() noexcept;
/// A session number from the CSPRNG, never 0 (0 marks "no session" on the wire).
[[nodiscard]] std::uint32_t random_session_id() noexcept;

[[nodiscard]] ProtocolKey derive_session_key(const ProtocolKey& key, const Nonce& client_nonce,
                                             const Nonce& drive_nonce,
                                             std::uint32_t session) noexcept;

}  // namespace seaforce::rt
