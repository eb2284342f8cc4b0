// The udp backend and the drive simulator over real loopback sockets: injected loss,
// duplication, corruption and delay are counted exactly; malformed packets of every kind are
// dropped under their reason; foreign senders and non-loopback addresses are refused; the
// protocol in current mode and the drive's own watchdog behave as documented.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

#include "protocol_test_support.hpp"
#include "rt_rig.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/rt/drive_protocol.hpp"
#include "seaforce/rt/udp_socket.hpp"
#include "support/allocation_counter.hpp"

namespace seaforce::rt {
namespace {

using testing::Backend;
using testing::Rig;
using testing::RigOptions;

constexpr int kPeriods = 1500;

/// Supervisor limits loose enough that link faults are counted without tripping it.
void tolerant(SupervisorConfig& c) {
  c.missing_limit = 1000;
  c.repeat_limit = 1000;
  c.max_sequence_gap = 1000;
}

RigOptions with_feedback_faults(LinkFaultOptions f) {
  RigOptions o;
  o.feedback_faults = f;
  o.supervisor = tolerant;
  return o;
}

TEST(UdpLink, CorruptedPacketsAreAllDroppedAndCounted) {
  Rig<> rig(Backend::kUdp, testing::rig_scenario(),
            with_feedback_faults({.corrupt = 0.2, .seed = 5}));
  rig.supervisor().request_enable();
  rig.run(kPeriods);
  rig.drain_feedback();
  const LinkFaultCounters& injected = rig.drive()->counters().feedback_faults;
  const LinkCounters link = rig.hardware().link_counters();
  ASSERT_GT(injected.corrupted, 200u);
  EXPECT_EQ(link.dropped_total(), injected.corrupted) << "CRC-32 catches every single-bit flip";
  EXPECT_EQ(link.accepted + link.dropped_total(), link.datagrams);
  EXPECT_EQ(link.datagrams, rig.drive()->counters().link.sent);
  EXPECT_EQ(rig.supervisor().state(), SupervisorState::kActive);
}

TEST(UdpLink, LostPacketsAreCountedAsSequenceGaps) {
  Rig<> rig(Backend::kUdp, testing::rig_scenario(), with_feedback_faults({.loss = 0.1, .seed = 6}));
  rig.supervisor().request_enable();
  rig.run(kPeriods);
  const std::uint64_t missing = rig.supervisor().counters().missing;
  const std::uint64_t supervisor_lost = rig.supervisor().counters().lost;
  rig.drain_feedback();
  const std::uint64_t injected = rig.drive()->counters().feedback_faults.lost;
  const LinkCounters link = rig.hardware().link_counters();
  ASSERT_GT(injected, 50u);
  // Losses after the last packet received are not yet seen as a gap.
  EXPECT_LE(link.lost, injected);
  EXPECT_GE(link.lost + 20, injected);
  EXPECT_EQ(link.accepted + injected, rig.drive()->counters().feedback_sent);
  // Each lost packet is a period without a sample (period 0 reads the handshake's confirming
  // feedback), and the supervisor sees the same gaps in the sequence numbers.
  EXPECT_EQ(missing, supervisor_lost);
  EXPECT_GE(supervisor_lost + 20, injected);
}

TEST(UdpLink, DuplicatedPacketsAreCountedAndNotUsedTwice) {
  Rig<> rig(Backend::kUdp, testing::rig_scenario(),
            with_feedback_faults({.duplicate = 0.15, .seed = 7}));
  rig.supervisor().request_enable();
  rig.run(kPeriods);
  const std::uint64_t injected = rig.drive()->counters().feedback_faults.duplicated;
  ASSERT_GT(injected, 100u);
  EXPECT_EQ(rig.hardware().link_counters().duplicates, injected);
  EXPECT_EQ(rig.supervisor().counters().repeated, 0u)
      << "a duplicate beside its original is ignored";
  EXPECT_EQ(rig.supervisor().counters().accepted, static_cast<std::uint64_t>(kPeriods))
      << "period 0 reads the handshake's confirming feedback";
}

TEST(UdpLink, DelayedPacketsArriveOldAndAreDropped) {
  Rig<> rig(Backend::kUdp, testing::rig_scenario(),
            with_feedback_faults({.delay = 0.1, .delay_periods = 3, .seed = 8}));
  rig.supervisor().request_enable();
  rig.run(kPeriods);
  const LinkFaultCounters& injected = rig.drive()->counters().feedback_faults;
  const LinkCounters link = rig.hardware().link_counters();
  ASSERT_GT(injected.delayed, 50u);
  EXPECT_GT(link.old, 0u);
  EXPECT_LE(link.old, injected.delayed);
  EXPECT_EQ(link.accepted + link.old + link.duplicates, link.datagrams);
}

TEST(UdpLink, CorruptedCommandsAreCountedByTheDrive) {
  RigOptions o;
  o.command_faults = {.corrupt = 0.2, .seed = 9};
  o.supervisor = tolerant;
  Rig<> rig(Backend::kUdp, testing::rig_scenario(), o);
  rig.run(kPeriods);
  const DriveCounters& d = rig.drive()->counters();
  ASSERT_GT(d.command_faults.corrupted, 200u);
  EXPECT_EQ(d.link.dropped_total(), d.command_faults.corrupted);
}

TEST(UdpLink, MalformedPacketsAreDroppedUnderTheirReason) {
  Rig<> rig(Backend::kUdp, testing::rig_scenario(), {});
  rig.run(5);  // the drive now knows the controller's address
  // Sealed with a key the controller does not share: everything before the tag is checked first.
  const PacketAuthenticator stranger(ProtocolKey::generate().bytes());
  FeedbackPacket p;
  p.session = rig.drive()->session();
  p.sequence = 1000;
  FeedbackBytes good = encode(p, stranger);
  auto send = [&](std::span<const std::uint8_t> b) { ASSERT_TRUE(rig.drive()->socket().send(b)); };
  FeedbackBytes wrong_version = good;
  wrong_version[2] = 9;
  send(wrong_version);
  send(std::span<const std::uint8_t>(good.data(), 20));  // truncated
  std::array<std::uint8_t, 200> oversized{};
  std::copy(good.begin(), good.end(), oversized.begin());
  send(oversized);
  FeedbackBytes bad_crc = good;
  bad_crc[21] ^= 4;
  send(bad_crc);
  FeedbackBytes bad_magic = good;
  bad_magic[1] = 'X';
  send(bad_magic);
  send(encode(CommandPacket{}, stranger));  // a command where feedback belongs
  send(good);                               // forged: the right session, another key
  FeedbackPacket other_session = p;
  other_session.session = p.session + 1;
  send(encode(other_session, stranger));
  rig.run(3);
  const LinkCounters c = rig.hardware().link_counters();
  EXPECT_EQ(c.dropped_by(ParseStatus::kWrongVersion), 1u);
  EXPECT_EQ(c.dropped_by(ParseStatus::kWrongSize), 2u);
  EXPECT_EQ(c.dropped_by(ParseStatus::kBadChecksum), 1u);
  EXPECT_EQ(c.dropped_by(ParseStatus::kBadMagic), 1u);
  EXPECT_EQ(c.dropped_by(ParseStatus::kWrongType), 1u);
  EXPECT_EQ(c.dropped_by(ParseStatus::kBadTag), 1u);
  EXPECT_EQ(c.dropped_by(ParseStatus::kWrongSession), 1u);
  EXPECT_EQ(c.dropped_total(), 8u);
  EXPECT_EQ(rig.supervisor().counters().lost, 0u) << "no forged sequence number was seen";
}

TEST(UdpLink, DatagramsFromAnotherAddressAreIgnored) {
  Rig<> rig(Backend::kUdp, testing::rig_scenario(), {});
  rig.run(5);
  UdpSocket intruder({"127.0.0.1", 0});
  intruder.set_peer(
      UdpEndpoint{"127.0.0.1", static_cast<UdpActuator&>(rig.hardware()).local_port()});
  FeedbackPacket p;
  p.sequence = 5000;
  ASSERT_TRUE(intruder.send(encode(p, PacketAuthenticator(ProtocolKey::generate().bytes()))));
  rig.run(3);
  EXPECT_EQ(rig.hardware().link_counters().foreign, 1u);
  EXPECT_EQ(rig.supervisor().counters().lost, 0u) << "the forged sequence number was never seen";
}

TEST(UdpLink, NonLoopbackAddressesAreRefusedUnlessAllowed) {
  EXPECT_THROW(UdpSocket({"10.1.2.3", 0}), ConfigError);
  EXPECT_THROW(UdpSocket({"0.0.0.0", 0}), ConfigError);
  EXPECT_THROW(UdpSocket({"localhost", 0}), ConfigError) << "names are not resolved";
  UdpActuatorOptions o;
  o.drive = {"192.168.0.10", 47300};
  EXPECT_THROW(UdpActuator{o}, ConfigError);
  // Allowed explicitly, the address check passes (nothing is bound or sent here).
  EXPECT_NO_THROW((void)resolve_endpoint({"192.168.0.10", 47300}, true, "drive"));
  EXPECT_NO_THROW(UdpSocket({"127.0.0.2", 0}));
}

TEST(UdpLink, EndpointsParseWithAndWithoutHost) {
  const UdpEndpoint a = parse_endpoint("127.0.0.1:47301", "--drive");
  EXPECT_EQ(a.host, "127.0.0.1");
  EXPECT_EQ(a.port, 47301);
  const UdpEndpoint b = parse_endpoint("47302", "--drive");
  EXPECT_EQ(b.host, "127.0.0.1");
  EXPECT_EQ(b.port, 47302);
  EXPECT_THROW((void)parse_endpoint("127.0.0.1:99999", "--drive"), ConfigError);
  EXPECT_THROW((void)parse_endpoint("127.0.0.1:", "--drive"), ConfigError);
}

TEST(UdpLink, ReproducesTheSimBackendPeriodForPeriod) {
  const Scenario s = testing::rig_scenario();
  Rig<> sim(Backend::kSim, s, {});
  Rig<> udp(Backend::kUdp, s, {});
  sim.supervisor().request_enable();
  udp.supervisor().request_enable();
  double max_difference = 0.0;
  bool both_active = false;
  for (int i = 0; i < 3000; ++i) {
    const TraceRecord a = sim.step();
    const TraceRecord b = udp.step();
    if (i > 0) max_difference = std::max(max_difference, std::abs(a.tau_s - b.tau_s));
    both_active = both_active || (a.state == 2 && b.state == 2);
  }
  EXPECT_TRUE(both_active);
  // The wire carries velocities and the setpoint as float32: a few counts of difference at most.
  EXPECT_LT(max_difference, 2e-3);
  EXPECT_EQ(udp.hardware().link_counters().accepted, 3000u)
      << "period 0 too: the handshake's confirming feedback";
}

TEST(UdpLink, CurrentModeDrivesThePlantLikeTorqueMode) {
  const Scenario s = testing::rig_scenario();
  RigOptions current;
  current.mode = CommandMode::kCurrent;
  Rig<> torque_rig(Backend::kUdp, s, {});
  Rig<> current_rig(Backend::kUdp, s, current);
  torque_rig.supervisor().request_enable();
  current_rig.supervisor().request_enable();
  double max_difference = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const TraceRecord a = torque_rig.step();
    const TraceRecord b = current_rig.step();
    max_difference = std::max(max_difference, std::abs(a.tau_s - b.tau_s));
  }
  EXPECT_LT(max_difference, 2e-3);
  EXPECT_GT(std::abs(current_rig.drive()->drive().sea().delivered_motor_torque()), 0.0);
}

/// A DriveSimulator and a UdpActuator in one thread, the drive serviced by hand with a
/// simulated clock: for tests of the drive's own safety reactions.
class HandClockedLink {
 public:
  static constexpr std::int64_t kPeriodNs = 333'333;

  explicit HandClockedLink(int watchdog_periods = 10, int max_feedback_lag = 30,
                           bool unsafe_long_timeouts = false) {
    const ProtocolKey key = ProtocolKey::generate();
    DriveSimulatorOptions o;
    o.bind = {"127.0.0.1", 0};
    o.key = key;
    o.watchdog_periods = watchdog_periods;
    o.max_feedback_lag = max_feedback_lag;
    o.unsafe_long_timeouts = unsafe_long_timeouts;
    drive_ = std::make_unique<DriveSimulator>(testing::rig_scenario(), o);
    UdpActuatorOptions u;
    u.drive = {"127.0.0.1", drive_->port()};
    u.key = key;
    u.encoders = drive_->encoders();
    controller_ = std::make_unique<UdpActuator>(u);
    controller_->send_hello();
    for (int round = 0; round < 3; ++round) {  // challenge, accept, confirmation
      EXPECT_FALSE(service(0.0)) << "the handshake runs no period";
      EXPECT_TRUE(controller_->socket().wait_readable(50'000'000));
      (void)controller_->poll_handshake();
    }
    EXPECT_TRUE(controller_->established());
    controller_->start();    // established already: returns at once
    controller_->write({});  // the first, disabled command completes the handshake
    EXPECT_TRUE(service());
  }

  /// Services the drive once, `periods` periods after the previous call.
  bool service(double periods = 1.0) {
    (void)drive_->socket().wait_readable(periods > 0 ? 50'000'000 : 0);
    now_ += static_cast<std::int64_t>(periods * kPeriodNs);
    return drive_->service(now_);
  }
  /// Services the drive once, `ns` later, without waiting for a datagram: the controller is
  /// gone.
  bool idle(std::int64_t ns) {
    now_ += ns;
    return drive_->service(now_);
  }
  [[nodiscard]] std::int64_t now() const { return now_; }
  /// One controller period: read (unless the feedback direction is cut), write, drive period.
  void period(double torque, bool feedback_reaches_controller = true) {
    if (feedback_reaches_controller) {
      (void)controller_->socket().wait_readable(50'000'000);
      SensorSample s;
      (void)controller_->read(s);
    }
    controller_->write({CommandMode::kTorque, torque});
    EXPECT_TRUE(service());
  }

  DriveSimulator& drive() { return *drive_; }
  UdpActuator& controller() { return *controller_; }

 private:
  std::unique_ptr<DriveSimulator> drive_;
  std::unique_ptr<UdpActuator> controller_;
  std::int64_t now_ = 1'000'000'000;
};

TEST(DriveSimulator, WatchdogCutsTorqueWhenCommandsStopUntilADisabledCommand) {
  HandClockedLink link(10);
  link.controller().enable();
  link.period(0.5);
  EXPECT_TRUE(link.drive().drive().enabled());
  EXPECT_FALSE(link.service(1.0)) << "waits 1.5 periods for a late command";
  int steps = 0;
  for (int i = 0; i < 40; ++i) {
    if (link.service(2.0)) ++steps;
  }
  EXPECT_EQ(steps, 40) << "without commands the drive keeps its own clock";
  EXPECT_TRUE(link.drive().watchdog_tripped());
  EXPECT_FALSE(link.drive().drive().enabled());
  EXPECT_EQ(link.drive().counters().watchdog_trips, 1u);
  SensorSample s;
  ASSERT_TRUE(link.drive().drive().sample(s));
  EXPECT_TRUE(s.drive_status & kFeedbackWatchdog);
  EXPECT_TRUE(s.drive_status & kFeedbackFault);

  link.period(0.5);  // still enabled: the trip stays
  EXPECT_TRUE(link.drive().watchdog_tripped());
  link.controller().disable();  // disabled: acknowledged
  link.period(0.0);
  EXPECT_FALSE(link.drive().watchdog_tripped());
}

TEST(DriveSimulator, AOneWayFeedbackFailureEndsInZeroTorqueWithinTheStatedBound) {
  // Worst case (drive_simulator.hpp): when feedback stops reaching the controller while its
  // commands still reach the drive, the drive applies at most max_feedback_lag more commands,
  // each within its torque limit, i.e. at most max_feedback_lag periods, then zero torque with
  // the stage off. Before, such a link ran on for ever: the watchdog saw commands arriving.
  constexpr int kLag = 30;
  constexpr double kTorque = 0.4;  // the controller insists on a torque computed from old data
  HandClockedLink link(10, kLag);
  link.controller().enable();
  for (int i = 0; i < 100; ++i) link.period(kTorque);
  ASSERT_TRUE(link.drive().drive().enabled());
  ASSERT_EQ(link.drive().counters().ack_lag_trips, 0u) << "a sound link never trips";

  const double limit = testing::rig_scenario().plant.motor_torque_limit;
  int enabled_periods = 0;
  for (int i = 0; i < 3000; ++i) {
    link.period(kTorque, /*feedback_reaches_controller=*/false);
    const SimulatedSea& sea = link.drive().drive().sea();
    if (link.drive().drive().enabled()) {
      ++enabled_periods;
      EXPECT_LE(std::abs(sea.delivered_motor_torque()), limit);
    }
  }
  EXPECT_EQ(enabled_periods, kLag);
  EXPECT_TRUE(link.drive().ack_lag_tripped());
  EXPECT_EQ(link.drive().counters().ack_lag_trips, 1u);
  EXPECT_EQ(link.drive().counters().watchdog_trips, 0u) << "commands kept arriving";
  EXPECT_EQ(link.drive().drive().sea().delivered_motor_torque(), 0.0);
  SensorSample s;
  ASSERT_TRUE(link.drive().drive().sample(s));
  EXPECT_TRUE(s.drive_status & kFeedbackAckLag);
  EXPECT_TRUE(s.drive_status & kFeedbackFault);
  EXPECT_FALSE(s.drive_status & kFeedbackEnabled);

  // Feedback back, an enabled command: still off. Disabled commands clear the trip once the
  // controller has drained the backlog (64 datagrams a period) and acknowledges fresh feedback.
  link.period(kTorque);
  EXPECT_TRUE(link.drive().ack_lag_tripped());
  link.controller().disable();
  int periods_to_clear = 0;
  while (link.drive().ack_lag_tripped() && periods_to_clear < 100) {
    link.period(0.0);
    ++periods_to_clear;
  }
  EXPECT_FALSE(link.drive().ack_lag_tripped());
  EXPECT_LE(periods_to_clear, 3000 / 64 + 2);
}

DriveSimulatorOptions timeouts(int watchdog_periods, int max_feedback_lag, bool unsafe) {
  DriveSimulatorOptions o;
  o.bind = {"127.0.0.1", 0};
  o.key = ProtocolKey::generate();
  o.watchdog_periods = watchdog_periods;
  o.max_feedback_lag = max_feedback_lag;
  o.unsafe_long_timeouts = unsafe;
  return o;
}

std::string construction_error(const DriveSimulatorOptions& o) {
  try {
    const DriveSimulator drive(testing::rig_scenario(), o);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(DriveSimulator, SafetyTimeoutsBeyondATenthOfASecondAreRefused) {
  // Before, --watchdog-periods 1000000 was accepted: 333 s of the last command, stage on, after
  // the controller died. At 3 kHz the bound is 300 periods.
  ASSERT_EQ(max_safe_timeout_periods(testing::rig_scenario().sim.control_period()), 300);
  EXPECT_EQ(construction_error(timeouts(1'000'000, 30, false)),
            "drive_sim.watchdog_periods (--watchdog-periods) = 1000000 is out of range: allowed "
            "[1, 300] periods (0.1 s at 3000 Hz); a bench that needs more gives "
            "--unsafe-long-timeouts");
  EXPECT_EQ(construction_error(timeouts(30, 301, false)),
            "drive_sim.max_feedback_lag (--max-feedback-lag) = 301 is out of range: allowed "
            "[1, 300] periods (0.1 s at 3000 Hz); a bench that needs more gives "
            "--unsafe-long-timeouts");
  EXPECT_EQ(construction_error(timeouts(0, 30, false)).substr(0, 67),
            "drive_sim.watchdog_periods (--watchdog-periods) = 0 is out of range");
  EXPECT_EQ(construction_error(timeouts(300, 300, false)), "(accepted)");
  EXPECT_EQ(construction_error(timeouts(1'000'001, 30, true)),
            "drive_sim.watchdog_periods (--watchdog-periods) = 1000001 is out of range: allowed "
            "[1, 1000000] periods with --unsafe-long-timeouts");
}

TEST(DriveSimulator, TheUnsafeOverrideAllowsLongTimeoutsAndSaysSo) {
  const DriveSimulator safe(testing::rig_scenario(), timeouts(300, 300, true));
  EXPECT_TRUE(safe.warnings().empty()) << "within the bound the override changes nothing";
  const DriveSimulator unsafe(testing::rig_scenario(), timeouts(1'000'000, 600, true));
  ASSERT_EQ(unsafe.warnings().size(), 2u);
  EXPECT_EQ(unsafe.warnings()[0],
            "UNSAFE: drive_sim.watchdog_periods = 1000000 periods holds a command for up to "
            "333.333 s at 3000 Hz (safe limit 300 periods, 0.1 s), allowed by "
            "--unsafe-long-timeouts");
  EXPECT_NE(unsafe.warnings()[1].find("max_feedback_lag = 600 periods"), std::string::npos);
  // On the drive's clock: whole nanoseconds per period (333333 ns at 3 kHz).
  EXPECT_NEAR(unsafe.worst_case_command_hold(), (1'000'000 + 1.5) * 333'333e-9, 1e-6);
}

TEST(DriveSimulator, AtTheLargestSafeWatchdogTheDriveHoldsADeadControllersCommandAtMostATenth) {
  // The controller dies after an enabled 0.5 Nm command. On the drive's own clock, the command
  // is held for watchdog_periods self-clocked periods, then the stage is off: the worst case
  // docs/realtime.md states, (watchdog_periods + 1.5) periods = 100.5 ms at 3 kHz.
  const int largest = max_safe_timeout_periods(testing::rig_scenario().sim.control_period());
  HandClockedLink link(largest);
  link.controller().enable();
  link.period(0.5);
  const std::int64_t last_command = link.now();
  int held_periods = 0;
  std::int64_t off_at = 0;
  for (int i = 0; i < 4 * largest && off_at == 0; ++i) {
    // Half-period steps (rounded up, so never early): the stage-off time to within T/2.
    if (!link.idle(HandClockedLink::kPeriodNs / 2 + 1)) continue;
    if (link.drive().drive().enabled()) {
      ++held_periods;
      EXPECT_NEAR(link.drive().drive().sea().delivered_motor_torque(), 0.5, 1e-6);
    } else {
      off_at = link.now();
    }
  }
  const double hold = static_cast<double>(off_at - last_command) * 1e-9;
  std::printf("watchdog_periods %d: %d periods held, stage off %.4f s after the last command\n",
              largest, held_periods, hold);
  EXPECT_EQ(held_periods, largest);
  EXPECT_NEAR(hold, link.drive().worst_case_command_hold(),
              0.5 * HandClockedLink::kPeriodNs * 1e-9);
  EXPECT_LE(hold, kMaxSafeHoldTime + 1.5 / 3000.0 + 1e-6);
  EXPECT_TRUE(link.drive().watchdog_tripped());
  for (int i = 0; i < 10; ++i) (void)link.idle(HandClockedLink::kPeriodNs);  // actuation delay
  EXPECT_EQ(link.drive().drive().sea().delivered_motor_torque(), 0.0);
}

TEST(DriveSimulator, AuthenticatedPeriodsAllocateNothingOnEitherSide) {
  HandClockedLink link;
  link.controller().enable();
  for (int i = 0; i < 10; ++i) link.period(0.1);
  seaforce::testing::AllocationCounter counter;
  for (int i = 0; i < 500; ++i) link.period(0.1);
  EXPECT_EQ(counter.allocations(), 0u) << "seal, verify, replay window, acknowledgement check";
  EXPECT_EQ(link.drive().counters().link.accepted, 511u + 1u) << "and the confirming command";
}

TEST(DriveSimulator, AReplayFloodOfARecordedHelloNoLongerDeniesTheRunnerItsSession) {
  // Before (protocol version 2): every authentic hello took over the drive's pending handshake.
  // A hello recorded from an earlier run, replayed at a few thousand per second from another
  // local socket, left the runner with an accept that led nowhere: every command dropped as
  // foreign, no retry, and the loop ended in sample_missing. Now the recorded hello only earns
  // challenges, and the runner's session works. Loopback only, at most 20000 datagrams, 3 s.
  const ProtocolKey key = ProtocolKey::generate();
  DriveSimulatorOptions o;
  o.bind = {"127.0.0.1", 0};
  o.key = key;
  DriveSimulator drive(testing::rig_scenario(), o);
  const HelloBytes recorded = ControllerSession(key).hello();  // its controller is long gone
  const std::uint16_t port = drive.port();
  std::atomic<bool> stop{false};
  std::atomic<int> flooded{0};
  std::thread drive_thread([&] { drive.run(3.0, stop); });
  std::int64_t flood_ns = 0;
  std::thread flood([&] {
    // 5000 a second on average whatever the sleep's granularity: each wake-up catches up.
    UdpSocket attacker({"127.0.0.1", 0});
    attacker.set_peer(UdpEndpoint{"127.0.0.1", port});
    const std::int64_t start = monotonic_now_ns();
    const std::int64_t end = start + 3'000'000'000;
    while (!stop.load() && flooded.load() < 20000 && monotonic_now_ns() < end) {
      const std::int64_t due = (monotonic_now_ns() - start) / 200'000 + 1;
      while (flooded.load() < due && flooded.load() < 20000) {
        (void)attacker.send(recorded);
        flooded.fetch_add(1);
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    flood_ns = monotonic_now_ns() - start;
  });
  while (flooded.load() < 200) std::this_thread::sleep_for(std::chrono::milliseconds(1));

  UdpActuatorOptions u;
  u.drive = {"127.0.0.1", port};
  u.key = key;
  u.encoders = drive.encoders();
  UdpActuator runner(u);
  bool started = true;
  try {
    runner.start();
  } catch (const std::exception& e) {
    started = false;
    ADD_FAILURE() << e.what();
  }
  // As `seaforce run` does between start() and its loop's first period (the real-time thread is
  // made, its memory locked): on version 2 the flood took the pending handshake meanwhile.
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  // 300 periods, each waiting up to 0.2 s for the drive's answer (a loaded machine).
  constexpr int kPeriods = 300;
  const int flood_before_periods = flooded.load();
  int samples = 0;
  SensorSample s;
  if (started && runner.read(s) == ReadStatus::kSample) ++samples;  // the confirmation's
  for (int i = 1; i < kPeriods && started; ++i) {
    runner.write({});
    const std::int64_t give_up = monotonic_now_ns() + 200'000'000;
    bool answered = false;
    while (!(answered = runner.read(s) == ReadStatus::kSample) && monotonic_now_ns() < give_up) {
      (void)runner.socket().wait_readable(give_up - monotonic_now_ns());
    }
    if (answered) ++samples;
  }
  const int flood_during = flooded.load() - flood_before_periods;
  stop = true;
  flood.join();
  drive_thread.join();
  std::printf(
      "flood: %d recorded hellos in %.3f s (%.0f/s), %d during the runner's periods; drive: "
      "%llu hellos challenged, %llu sessions\n",
      flooded.load(), static_cast<double>(flood_ns) * 1e-9,
      flooded.load() / (static_cast<double>(flood_ns) * 1e-9), flood_during,
      static_cast<unsigned long long>(drive.counters().session.challenges),
      static_cast<unsigned long long>(drive.counters().link.sessions));
  EXPECT_GT(flood_during, 0) << "the flood went on while the runner commanded";
  EXPECT_EQ(samples, kPeriods) << "every period got its feedback";
  EXPECT_EQ(drive.counters().link.sessions, 1u);
  EXPECT_EQ(drive.counters().link.foreign, 0u) << "no command of the runner's dropped";
  EXPECT_GE(drive.counters().session.challenges, 200u) << "the recorded hello got challenges";
}

TEST(DriveSimulator, ASecondProcessCanNeitherCommandNorTakeOverTheDrive) {
  // Before: the first local process to send a valid command owned drive-sim. Now an intruder,
  // with its own socket and no key (or even with the key), is counted and ignored, and the
  // runner's session goes on.
  HandClockedLink link;
  link.controller().enable();
  UdpSocket intruder({"127.0.0.1", 0});
  intruder.set_peer(UdpEndpoint{"127.0.0.1", link.drive().port()});
  ControllerSession stranger(ProtocolKey::generate());
  const std::uint32_t session = link.drive().session();
  for (int i = 0; i < 50; ++i) {
    ASSERT_TRUE(intruder.send(stranger.hello()));
    CommandPacket forged;
    forged.session = session;
    forged.sequence = 1'000'000u + static_cast<std::uint32_t>(i);
    forged.flags = kCommandEnable;
    forged.setpoint = 5.0f;
    ASSERT_TRUE(
        intruder.send(encode(forged, PacketAuthenticator(ProtocolKey::generate().bytes()))));
    link.period(0.1);
  }
  const DriveCounters& c = link.drive().counters();
  EXPECT_EQ(c.link.dropped_by(ParseStatus::kBadTag), 50u) << "hellos without the key";
  EXPECT_EQ(c.link.foreign, 50u) << "commands from another address";
  EXPECT_EQ(link.drive().session(), session);
  EXPECT_EQ(c.link.sessions, 1u);
  EXPECT_EQ(c.steps_on_command, 51u);  // the first command, then one per period
  EXPECT_LE(std::abs(link.drive().drive().sea().delivered_motor_torque()), 0.1 + 1e-6);
}

}  // namespace
}  // namespace seaforce::rt
