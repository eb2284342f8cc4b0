#include "seaforce/rt/drive_session.hpp"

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
}  // namespace

DriveSession::DriveSession(const ProtocolKey& key, int idle_limit, bool allow_non_loopback)
    : key_(initialized(key)),
      handshake_auth_(key_.bytes()),
      idle_limit_(idle_limit),
      allow_non_loopback_(allow_non_loopback) {}

DriveDatagram DriveSession::drop(ParseStatus status) noexcept {
  ++link_.dropped[static_cast<std::size_t>(status)];
  return DriveDatagram::kDropped;
}

DriveDatagram DriveSession::handle(std::span<const std::uint8_t> bytes, const sockaddr_in& from,
                                   CommandPacket& command, AcceptBytes& reply) noexcept {
  ++link_.datagrams;
  if (!allow_non_loopback_ && !is_loopback(from)) {
    ++link_.foreign;
    return DriveDatagram::kDropped;
  }
  if (peek_type(bytes) == static_cast<std::uint8_t>(PacketType::kHello)) {
    HelloPacket hello;
    const ParseStatus status = decode(bytes, handshake_auth_, hello);
    if (status != ParseStatus::kOk) return drop(status);
    ++counters_.hellos;
    if (!replaceable()) {
      ++counters_.handshakes_refused;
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
