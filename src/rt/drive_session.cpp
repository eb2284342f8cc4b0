#include "seaforce/rt/drive_session.hpp"

#include <sodium.h>

#include "seaforce/rt/udp_socket.hpp"

namespace seaforce::rt {

namespace {
ProtocolKey initialized(const ProtocolKey& key) {
  initialize_crypto();
  return key;
}

void add(ReplayCounters& total, const ReplayCounters& more) noexcept {
  total.accepted += more.accepted;
  total.lost += more.lost;
  total.duplicates += more.duplicates;
  total.old += more.old;
}

bool is_zero(const Nonce& n) noexcept { return sodium_is_zero(n.data(), n.size()) == 1; }
}  // namespace

DriveSession::DriveSession(const ProtocolKey& key, int idle_limit, bool allow_non_loopback)
    : key_(initialized(key)),
      handshake_auth_(key_.bytes()),
      challenge_auth_(ProtocolKey::generate().bytes()),
      idle_limit_(idle_limit),
      allow_non_loopback_(allow_non_loopback) {}

DriveDatagram DriveSession::drop(ParseStatus status) noexcept {
  ++link_.dropped[static_cast<std::size_t>(status)];
  return DriveDatagram::kDropped;
}

Nonce DriveSession::challenge_for(const Nonce& client_nonce, const sockaddr_in& from,
                                  std::int64_t epoch) const noexcept {
  // nonce (16) || IPv4 address (4, network order) || port (2, network order) || epoch (8, LE)
  std::array<std::uint8_t, kNonceSize + 4 + 2 + 8> input{};
  std::size_t at = 0;
  for (const std::uint8_t b : client_nonce) input[at++] = b;
  const auto* address = reinterpret_cast<const std::uint8_t*>(&from.sin_addr.s_addr);
  for (int i = 0; i < 4; ++i) input[at++] = address[i];
  const auto* port = reinterpret_cast<const std::uint8_t*>(&from.sin_port);
  for (int i = 0; i < 2; ++i) input[at++] = port[i];
  for (int i = 0; i < 8; ++i) input[at++] = static_cast<std::uint8_t>(epoch >> (8 * i));
  const Tag tag = challenge_auth_.tag(input);
  Nonce challenge{};
  static_assert(kTagSize == kNonceSize);
  for (std::size_t i = 0; i < challenge.size(); ++i) challenge[i] = tag[i];
  return challenge;
}

bool DriveSession::challenge_valid(const HelloPacket& hello, const sockaddr_in& from,
                                   std::int64_t now_ns) const noexcept {
  if (is_zero(hello.challenge)) return false;
  const std::int64_t epoch = now_ns / kChallengeEpochNs;
  for (const std::int64_t e : {epoch, epoch - 1}) {
    const Nonce expected = challenge_for(hello.client_nonce, from, e);
    if (sodium_memcmp(expected.data(), hello.challenge.data(), expected.size()) == 0) return true;
  }
  return false;
}

bool DriveSession::seen_before(const Nonce& client_nonce) noexcept {
  for (std::size_t i = 0; i < remembered_count_; ++i) {
    if (sodium_memcmp(remembered_[i].data(), client_nonce.data(), client_nonce.size()) == 0) {
      return true;
    }
  }
  remembered_[remembered_next_] = client_nonce;
  remembered_next_ = (remembered_next_ + 1) % remembered_.size();
  if (remembered_count_ < remembered_.size()) ++remembered_count_;
  return false;
}

DriveDatagram DriveSession::handle_hello(std::span<const std::uint8_t> bytes,
                                         const sockaddr_in& from, std::int64_t now_ns,
                                         HandshakeReply& reply) noexcept {
  HelloPacket hello;
  const ParseStatus status = decode(bytes, handshake_auth_, hello);
  if (status != ParseStatus::kOk) return drop(status);
  ++counters_.hellos;
  if (!replaceable()) {
    ++counters_.handshakes_refused;
    return DriveDatagram::kDropped;
  }
  if (!challenge_valid(hello, from, now_ns)) {
    // Not fresh: answered with a challenge, and nothing else changes.
    if (!is_zero(hello.challenge)) ++counters_.stale_challenges;
    ++counters_.challenges;
    reply = encode(ChallengePacket{hello.client_nonce, challenge_for(hello.client_nonce, from,
                                                                     now_ns / kChallengeEpochNs)},
                   handshake_auth_);
    return DriveDatagram::kReply;
  }
  if (seen_before(hello.client_nonce)) {
    ++counters_.replayed_hellos;
    return DriveDatagram::kDropped;
  }
  AcceptPacket accept;
  accept.session = random_session_id();
  accept.client_nonce = hello.client_nonce;
  accept.drive_nonce = random_nonce();
  const ProtocolKey session_key =
      derive_session_key(key_, accept.client_nonce, accept.drive_nonce, accept.session);
  pending_ = true;
  pending_session_ = accept.session;
  pending_auth_ = PacketAuthenticator(session_key.bytes());
  pending_from_ = from;
  reply = encode(accept, handshake_auth_);
  return DriveDatagram::kReply;
}

DriveDatagram DriveSession::handle(std::span<const std::uint8_t> bytes, const sockaddr_in& from,
                                   std::int64_t now_ns, CommandPacket& command,
                                   HandshakeReply& reply) noexcept {
  ++link_.datagrams;
  if (!allow_non_loopback_ && !is_loopback(from)) {
    ++link_.foreign;
    return DriveDatagram::kDropped;
  }
  if (peek_type(bytes) == static_cast<std::uint8_t>(PacketType::kHello)) {
    return handle_hello(bytes, from, now_ns, reply);
  }

  const bool from_peer = session_ != 0 && same_endpoint(from, peer_);
  const bool from_pending = pending_ && same_endpoint(from, pending_from_);
  if (!from_peer && !from_pending) {
    ++link_.foreign;
    return DriveDatagram::kDropped;
  }
  ParseStatus status = ParseStatus::kWrongSession;
  if (from_peer && active_) {
    status = decode(bytes, session_auth_, session_, command);
    if (status == ParseStatus::kOk) {
      if (window_.observe(command.sequence) != ReplayVerdict::kFresh) {
        return DriveDatagram::kDropped;  // counted by the window
      }
      idle_periods_ = 0;
      return DriveDatagram::kCommand;
    }
  }
  if (status == ParseStatus::kWrongSession && from_pending) {
    status = decode(bytes, pending_auth_, pending_session_, command);
    if (status == ParseStatus::kOk) {
      // The handshake is complete: the new session replaces the current one.
      add(past_windows_, window_.counters());
      window_.reset();
      (void)window_.observe(command.sequence);
      active_ = true;
      session_ = pending_session_;
      session_auth_ = pending_auth_;
      peer_ = pending_from_;
      pending_ = false;
      pending_auth_ = PacketAuthenticator();
      feedback_sequence_ = 0;
      idle_periods_ = 0;
      ++link_.sessions;
      return DriveDatagram::kFirstCommand;
    }
  }
  return drop(status);
}

void DriveSession::close() noexcept {
  if (!active_) return;
  active_ = false;
  session_auth_ = PacketAuthenticator();
  ++counters_.closes;
}

FeedbackBytes DriveSession::seal(FeedbackPacket& packet) noexcept {
  packet.session = session_;
  packet.sequence = ++feedback_sequence_;
  return encode(packet, session_auth_);
}

LinkCounters DriveSession::link_counters() const noexcept {
  LinkCounters c = link_;
  ReplayCounters total = past_windows_;
  add(total, window_.counters());
  c.set_sequence_counts(total);
  return c;
}

}  // namespace seaforce::rt
