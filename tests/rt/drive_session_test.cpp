// The session handshake and the authentication of commands at the drive, as pure logic (no
// sockets): handshake, replays, reordering, forged and foreign datagrams, a second client trying
// to take over, replayed hellos (refused or answered with a challenge, never disturbing a
// pending handshake), and a restart as a new handshake.

#include "seaforce/rt/drive_session.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "protocol_test_support.hpp"
#include "seaforce/rt/controller_session.hpp"

namespace seaforce::rt {
namespace {

using testing::fixed_key;
using testing::loopback;

constexpr int kIdleLimit = 30;

struct Pair {
  ProtocolKey key = fixed_key(7);
  DriveSession drive{key, kIdleLimit, false};
  ControllerSession controller{key};
  sockaddr_in controller_address = loopback(41000);

  DriveDatagram deliver(std::span<const std::uint8_t> bytes, const sockaddr_in& from,
                        CommandPacket* applied = nullptr) {
    CommandPacket command;
    HandshakeReply reply{};
    const DriveDatagram result = drive.handle(bytes, from, now, command, reply);
    last_reply = reply;
    if (applied) *applied = command;
    return result;
  }
  /// hello -> challenge: the hello to send again, with the drive's challenge.
  HelloBytes challenged_hello(ControllerSession& c, const sockaddr_in& from) {
    EXPECT_EQ(deliver(c.hello(), from), DriveDatagram::kReply);
    HelloBytes again{};
    EXPECT_EQ(c.challenge(last_reply, again), ParseStatus::kOk);
    return again;
  }
  /// hello -> challenge -> hello -> accept -> first command; returns the first command's bytes.
  CommandBytes open() {
    EXPECT_EQ(deliver(challenged_hello(controller, controller_address), controller_address),
              DriveDatagram::kReply);
    EXPECT_EQ(controller.accept(last_reply), ParseStatus::kOk);
    const CommandBytes first = command(0.0f);
    EXPECT_EQ(deliver(first, controller_address), DriveDatagram::kFirstCommand);
    return first;
  }
  CommandBytes command(float setpoint, std::uint16_t flags = kCommandEnable) {
    CommandPacket p;
    p.flags = flags;
    p.setpoint = setpoint;
    CommandBytes b{};
    EXPECT_TRUE(controller.seal(p, b));
    return b;
  }
  HandshakeReply last_reply{};
  std::int64_t now = 5'000'000'000;  // the drive's clock [ns]
};

bool applied(DriveDatagram d) {
  return d == DriveDatagram::kCommand || d == DriveDatagram::kFirstCommand;
}

TEST(DriveSession, AHandshakeOpensASessionWhoseCommandsAreAppliedOnce) {
  Pair p;
  p.open();
  EXPECT_TRUE(p.drive.active());
  EXPECT_EQ(p.drive.session(), p.controller.session());
  CommandPacket got;
  const CommandBytes c = p.command(0.25f);
  EXPECT_EQ(p.deliver(c, p.controller_address, &got), DriveDatagram::kCommand);
  EXPECT_EQ(got.setpoint, 0.25f);
  EXPECT_EQ(p.deliver(c, p.controller_address), DriveDatagram::kDropped);
  const LinkCounters link = p.drive.link_counters();
  EXPECT_EQ(link.accepted, 2u);
  EXPECT_EQ(link.duplicates, 1u);
  EXPECT_EQ(link.sessions, 1u);
}

TEST(DriveSession, ReplayedCommandsAreCountedAndDroppedNeverARestart) {
  Pair p;
  p.open();
  std::vector<CommandBytes> sent;
  for (int i = 0; i < 2000; ++i) {
    sent.push_back(p.command(0.1f));
    ASSERT_EQ(p.deliver(sent.back(), p.controller_address), DriveDatagram::kCommand);
  }
  // Replays from far back (the old protocol took a jump back of more than 1024 as a restart and
  // applied it), from within the window, and of the newest.
  for (const std::size_t i : {0u, 5u, 900u, 1990u, 1999u}) {
    EXPECT_EQ(p.deliver(sent[i], p.controller_address), DriveDatagram::kDropped) << i;
  }
  const LinkCounters link = p.drive.link_counters();
  EXPECT_EQ(link.sessions, 1u);
  EXPECT_EQ(link.accepted, 2001u);
  EXPECT_EQ(link.duplicates + link.old, 5u);
}

TEST(DriveSession, ReorderedAndDuplicatedCommandsApplyOnlyNewerOnesEachOnce) {
  std::mt19937 random(11);
  for (int trial = 0; trial < 20; ++trial) {
    Pair p;
    p.open();
    std::vector<CommandBytes> stream;
    for (int i = 0; i < 200; ++i) {
      stream.push_back(p.command(static_cast<float>(i)));
      if (random() % 4 == 0) stream.push_back(stream.back());  // duplicated on the wire
    }
    // Local reordering: swap neighbours at random.
    for (std::size_t i = 0; i + 1 < stream.size(); ++i) {
      if (random() % 3 == 0) std::swap(stream[i], stream[i + 1]);
    }
    std::uint32_t last = 1;  // the first command opened the session
    std::size_t applied_count = 0;
    for (const CommandBytes& b : stream) {
      CommandPacket got;
      if (applied(p.deliver(b, p.controller_address, &got))) {
        EXPECT_GT(got.sequence, last);
        last = got.sequence;
        ++applied_count;
      }
    }
    const LinkCounters link = p.drive.link_counters();
    EXPECT_EQ(link.accepted, applied_count + 1);
    EXPECT_EQ(link.accepted + link.duplicates + link.old, stream.size() + 1);
  }
}

TEST(DriveSession, RandomBitFlippedTruncatedAndForgedDatagramsNeverApply) {
  Pair p;
  p.open();
  std::mt19937 random(5);
  const PacketAuthenticator wrong(fixed_key(8).bytes());
  const CommandBytes model = p.command(0.5f);
  ASSERT_EQ(p.deliver(model, p.controller_address), DriveDatagram::kCommand);
  std::uint64_t attempts = 0;
  for (int i = 0; i < 20000; ++i) {
    std::vector<std::uint8_t> d(model.begin(), model.end());
    switch (i % 5) {
      case 0:  // noise
        d.resize(random() % (kMaxPacketSize + 8));
        for (auto& b : d) b = static_cast<std::uint8_t>(random());
        break;
      case 1:  // 1..4 bit flips
        for (int f = 0, n = 1 + static_cast<int>(random() % 4); f < n; ++f) {
          const std::size_t bit = random() % (d.size() * 8);
          d[bit / 8] = static_cast<std::uint8_t>(d[bit / 8] ^ (1u << (bit % 8)));
        }
        break;
      case 2:  // truncated
        d.resize(random() % d.size());
        break;
      case 3:  // tampered and resealed with another key
        d[kHeaderSize + random() % 24] ^= static_cast<std::uint8_t>(1 + random() % 255);
        reseal(d, wrong);
        break;
      case 4:  // tampered, checksum made right, tag left alone
        d[kHeaderSize + random() % 24] ^= static_cast<std::uint8_t>(1 + random() % 255);
        reseal(d, wrong);
        std::copy(model.end() - kTrailerSize, model.end() - 4, d.end() - kTrailerSize);
        d.resize(d.size() - 4);
        d.resize(d.size() + 4);
        break;
    }
    ++attempts;
    EXPECT_FALSE(applied(p.deliver(d, p.controller_address))) << "datagram " << i;
  }
  const LinkCounters link = p.drive.link_counters();
  EXPECT_EQ(link.accepted, 2u) << "only the genuine commands";
  // Flips that cancel out leave the genuine datagram: a duplicate.
  EXPECT_EQ(link.dropped_total() + link.duplicates, attempts);
  EXPECT_GT(link.dropped_by(ParseStatus::kBadTag), 3000u);
  EXPECT_GT(link.dropped_by(ParseStatus::kBadChecksum), 3000u);
  EXPECT_GT(link.dropped_by(ParseStatus::kWrongSize), 3000u);
  // The genuine controller still commands the drive.
  EXPECT_EQ(p.deliver(p.command(0.3f), p.controller_address), DriveDatagram::kCommand);
}

TEST(DriveSession, ASecondClientCannotTakeOverALiveSession) {
  Pair p;
  p.open();
  const sockaddr_in intruder_address = loopback(41001);
  // Without the key: its hello fails the tag; its commands come from a foreign address.
  ControllerSession stranger(fixed_key(9));
  EXPECT_EQ(p.deliver(stranger.hello(), intruder_address), DriveDatagram::kDropped);
  EXPECT_EQ(p.drive.link_counters().dropped_by(ParseStatus::kBadTag), 1u);
  EXPECT_EQ(p.deliver(p.command(0.1f), intruder_address), DriveDatagram::kDropped);
  EXPECT_EQ(p.drive.link_counters().foreign, 1u);
  // Even with the key, from another process: refused while the session is live.
  ControllerSession rival(p.key);
  EXPECT_EQ(p.deliver(rival.hello(), intruder_address), DriveDatagram::kDropped);
  EXPECT_EQ(p.drive.counters().handshakes_refused, 1u);
  // A replay of the genuine controller's own hello is refused too.
  ControllerSession echo(p.key);
  const HelloBytes hello = echo.hello();
  EXPECT_EQ(p.deliver(hello, p.controller_address), DriveDatagram::kDropped);
  EXPECT_EQ(p.drive.counters().handshakes_refused, 2u);
  // The session goes on, and is the same one.
  EXPECT_EQ(p.deliver(p.command(0.2f), p.controller_address), DriveDatagram::kCommand);
  EXPECT_EQ(p.drive.session(), p.controller.session());
  EXPECT_EQ(p.drive.link_counters().sessions, 1u);
}

TEST(DriveSession, AReplayedHelloIsAtMostChallengedAndCanNeverBeCompleted) {
  Pair p;
  const HelloBytes first = p.controller.hello();
  ASSERT_EQ(p.deliver(first, p.controller_address), DriveDatagram::kReply);
  HelloBytes hello{};
  ASSERT_EQ(p.controller.challenge(p.last_reply, hello), ParseStatus::kOk);
  ASSERT_EQ(p.deliver(hello, p.controller_address), DriveDatagram::kReply);
  ASSERT_EQ(p.controller.accept(p.last_reply), ParseStatus::kOk);
  std::vector<CommandBytes> captured;
  for (int i = 0; i < 5; ++i) {
    captured.push_back(p.command(0.4f, i == 4 ? kCommandClose : kCommandEnable));
    ASSERT_TRUE(applied(p.deliver(captured.back(), p.controller_address)));
  }
  p.drive.close();  // the controller closed with its last command
  EXPECT_FALSE(p.drive.active());
  // The attacker replays both hellos and every command it saw. The challenged hello is a replay
  // (refused, in its challenge's lifetime) or stale (challenged again, later); the first gets a
  // challenge nobody without the key can answer. No pending session, nothing applied.
  EXPECT_EQ(p.deliver(hello, p.controller_address), DriveDatagram::kDropped);
  EXPECT_EQ(p.drive.counters().replayed_hellos, 1u);
  EXPECT_EQ(p.deliver(first, p.controller_address), DriveDatagram::kReply);
  p.now += 2 * kChallengeEpochNs;
  EXPECT_EQ(p.deliver(hello, p.controller_address), DriveDatagram::kReply);
  EXPECT_EQ(p.drive.counters().stale_challenges, 1u);
  for (const CommandBytes& c : captured) {
    EXPECT_EQ(p.deliver(c, p.controller_address), DriveDatagram::kDropped);
  }
  EXPECT_FALSE(p.drive.active());
  EXPECT_EQ(p.drive.link_counters().dropped_by(ParseStatus::kWrongSession), captured.size())
      << "the closed session's, and no pending handshake to match";
  EXPECT_EQ(p.drive.link_counters().sessions, 1u);
}

TEST(DriveSession, AFloodOfRecordedHellosNeverTakesOverAPendingHandshake) {
  // Before (version 2), every authentic hello replaced the pending handshake: a recorded hello
  // replayed faster than the runner's first command left the runner with an accept that led
  // nowhere. Now the recorded hellos, from another run or from this one, from another address
  // or the runner's own, are challenged or refused, and the genuine handshake completes.
  Pair p;
  const sockaddr_in attacker = loopback(41009);
  Pair earlier;  // another drive process, earlier: its challenge is not this drive's
  ControllerSession recorded(p.key);
  const HelloBytes old_first = recorded.hello();
  HelloBytes old_challenged{};
  ASSERT_EQ(earlier.deliver(old_first, earlier.controller_address), DriveDatagram::kReply);
  ASSERT_EQ(recorded.challenge(earlier.last_reply, old_challenged), ParseStatus::kOk);
  ControllerSession live(p.key);  // a hello of this drive's, recorded in flight
  const HelloBytes live_challenged = p.challenged_hello(live, attacker);
  ASSERT_EQ(p.deliver(live_challenged, attacker), DriveDatagram::kReply);

  const HelloBytes genuine = p.challenged_hello(p.controller, p.controller_address);
  ASSERT_EQ(p.deliver(genuine, p.controller_address), DriveDatagram::kReply);
  ASSERT_EQ(p.controller.accept(p.last_reply), ParseStatus::kOk);
  constexpr int kCopies = 2000;
  for (int i = 0; i < kCopies; ++i) {
    const sockaddr_in& from = i % 2 ? attacker : p.controller_address;
    (void)p.deliver(old_first, from);
    (void)p.deliver(old_challenged, from);
    (void)p.deliver(live_challenged, from);
    (void)p.deliver(genuine, from);
  }
  EXPECT_EQ(p.deliver(p.command(0.0f), p.controller_address), DriveDatagram::kFirstCommand);
  EXPECT_EQ(p.drive.session(), p.controller.session());
  const DriveSessionCounters& c = p.drive.counters();
  EXPECT_EQ(c.stale_challenges, static_cast<std::uint64_t>(kCopies + kCopies / 2 + kCopies / 2))
      << "the earlier run's hello everywhere; this run's from the other address";
  EXPECT_EQ(c.replayed_hellos, static_cast<std::uint64_t>(kCopies / 2 + kCopies / 2));
}

TEST(DriveSession, ARestartIsANewHandshakeOnceTheOldSessionIsSilent) {
  Pair p;
  p.open();
  const CommandBytes old_command = p.command(0.1f);
  ASSERT_EQ(p.deliver(old_command, p.controller_address), DriveDatagram::kCommand);
  const std::uint32_t old_session = p.drive.session();
  // The controller restarts (new process, new port, same key): refused while the old session is
  // live, accepted once it has been silent for more than idle_limit periods.
  Pair restarted;
  ControllerSession& fresh = restarted.controller;
  const sockaddr_in new_address = loopback(41002);
  EXPECT_EQ(p.deliver(fresh.hello(), new_address), DriveDatagram::kDropped);
  for (int i = 0; i < kIdleLimit; ++i) p.drive.note_idle_period();
  EXPECT_EQ(p.deliver(fresh.hello(), new_address), DriveDatagram::kDropped);
  p.drive.note_idle_period();
  ASSERT_EQ(p.deliver(p.challenged_hello(fresh, new_address), new_address), DriveDatagram::kReply);
  // Until its first command, the old session still holds the drive.
  EXPECT_EQ(p.drive.session(), old_session);
  ASSERT_EQ(fresh.accept(p.last_reply), ParseStatus::kOk);
  CommandPacket c;
  CommandBytes first{};
  ASSERT_TRUE(fresh.seal(c, first));
  EXPECT_EQ(p.deliver(first, new_address), DriveDatagram::kFirstCommand);
  EXPECT_NE(p.drive.session(), old_session);
  // The old session's datagrams are now worthless, replayed from either address.
  EXPECT_EQ(p.deliver(old_command, p.controller_address), DriveDatagram::kDropped);
  EXPECT_EQ(p.deliver(old_command, new_address), DriveDatagram::kDropped);
  EXPECT_EQ(p.drive.link_counters().foreign, 1u);
  EXPECT_EQ(p.drive.link_counters().dropped_by(ParseStatus::kWrongSession), 1u);
  EXPECT_EQ(p.drive.link_counters().sessions, 2u);
}

TEST(ControllerSession, TakesOnlyTheChallengeAndTheAcceptOfItsNewestHello) {
  Pair p;
  ControllerSession& controller = p.controller;
  const sockaddr_in from = p.controller_address;
  ASSERT_EQ(p.deliver(controller.hello(), from), DriveDatagram::kReply);
  const HandshakeReply old_challenge = p.last_reply;
  ASSERT_EQ(p.deliver(controller.hello(), from), DriveDatagram::kReply);
  const HandshakeReply new_challenge = p.last_reply;
  HelloBytes again{};
  EXPECT_EQ(controller.challenge(old_challenge, again), ParseStatus::kWrongSession);
  ASSERT_EQ(controller.challenge(new_challenge, again), ParseStatus::kOk);
  ASSERT_EQ(p.deliver(again, from), DriveDatagram::kReply);
  const HandshakeReply accept = p.last_reply;
  EXPECT_EQ(controller.accept(new_challenge), ParseStatus::kWrongType) << "a challenge";
  EXPECT_EQ(controller.accept(accept), ParseStatus::kOk);
  EXPECT_EQ(controller.accept(accept), ParseStatus::kWrongSession) << "a replayed accept";
  EXPECT_EQ(controller.challenge(new_challenge, again), ParseStatus::kWrongSession);
  ControllerSession stranger(fixed_key(9));
  (void)stranger.hello();
  EXPECT_EQ(stranger.accept(accept), ParseStatus::kBadTag);
}

}  // namespace
}  // namespace seaforce::rt
