#include "seaforce/rt/controller_session.hpp"

#include <sodium.h>

namespace seaforce::rt {

namespace {
ProtocolKey initialized(const ProtocolKey& key) {
  initialize_crypto();
  return key;
}
}  // namespace

ControllerSession::ControllerSession(const ProtocolKey& key)
    : key_(initialized(key)), handshake_auth_(key_.bytes()) {}

HelloBytes ControllerSession::hello() noexcept {
  nonce_ = random_nonce();
  hello_sent_ = true;
  established_ = false;
  session_ = 0;
  session_auth_ = PacketAuthenticator();
  sequence_ = 0;
  window_.reset();
  return encode(HelloPacket{nonce_, Nonce{}}, handshake_auth_);
}

ParseStatus ControllerSession::challenge(std::span<const std::uint8_t> bytes,
                                         HelloBytes& out) noexcept {
  ChallengePacket packet;
  const ParseStatus status = decode(bytes, handshake_auth_, packet);
  if (status != ParseStatus::kOk) return status;
  if (!hello_sent_ || established_ ||
      sodium_memcmp(packet.client_nonce.data(), nonce_.data(), nonce_.size()) != 0) {
    return ParseStatus::kWrongSession;
  }
  out = encode(HelloPacket{nonce_, packet.challenge}, handshake_auth_);
  return ParseStatus::kOk;
}

ParseStatus ControllerSession::accept(std::span<const std::uint8_t> bytes) noexcept {
  AcceptPacket packet;
  const ParseStatus status = decode(bytes, handshake_auth_, packet);
  if (status != ParseStatus::kOk) return status;
  if (!hello_sent_ || established_ ||
      sodium_memcmp(packet.client_nonce.data(), nonce_.data(), nonce_.size()) != 0) {
    return ParseStatus::kWrongSession;
  }
  const ProtocolKey session_key =
      derive_session_key(key_, packet.client_nonce, packet.drive_nonce, packet.session);
  session_auth_ = PacketAuthenticator(session_key.bytes());
  session_ = packet.session;
  established_ = true;
  return ParseStatus::kOk;
}

bool ControllerSession::seal(CommandPacket& packet, CommandBytes& out) noexcept {
  if (!established_ || sequence_ == UINT32_MAX) return false;
  packet.session = session_;
  packet.sequence = ++sequence_;
  out = encode(packet, session_auth_);
  return true;
}

ParseStatus ControllerSession::open(std::span<const std::uint8_t> bytes, FeedbackPacket& out,
                                    ReplayVerdict& verdict) noexcept {
  FeedbackPacket packet;
  const ParseStatus status = decode(bytes, session_auth_, session_, packet);
  if (status != ParseStatus::kOk) return status;
  verdict = window_.observe(packet.sequence);
  out = packet;
  return ParseStatus::kOk;
}

}  // namespace seaforce::rt
