// The udp backend and the drive simulator over real loopback sockets: injected loss,
// duplication, corruption and delay are counted exactly; malformed packets of every kind are
// dropped under their reason; foreign senders and non-loopback addresses are refused; the
// protocol in current mode and the drive's own watchdog behave as documented.

#include <gtest/gtest.h>

#include <cmath>

#include "rt_rig.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/rt/drive_protocol.hpp"
#include "seaforce/rt/udp_socket.hpp"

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
  // Each lost packet is a period without a sample (plus period 0, before the first answer),
  // and the supervisor sees the same gaps in the sequence numbers.
  EXPECT_EQ(missing, supervisor_lost + 1);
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
  EXPECT_EQ(rig.supervisor().counters().accepted, static_cast<std::uint64_t>(kPeriods) - 1);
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
  FeedbackPacket p;
  p.sequence = 1000;
  FeedbackBytes good = encode(p);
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
  send(encode(CommandPacket{}));  // a command where feedback belongs
  rig.run(3);
  const LinkCounters c = rig.hardware().link_counters();
  EXPECT_EQ(c.dropped_by(ParseStatus::kWrongVersion), 1u);
  EXPECT_EQ(c.dropped_by(ParseStatus::kWrongSize), 2u);
  EXPECT_EQ(c.dropped_by(ParseStatus::kBadChecksum), 1u);
  EXPECT_EQ(c.dropped_by(ParseStatus::kBadMagic), 1u);
  EXPECT_EQ(c.dropped_by(ParseStatus::kWrongType), 1u);
  EXPECT_EQ(c.dropped_total(), 6u);
}

TEST(UdpLink, DatagramsFromAnotherAddressAreIgnored) {
  Rig<> rig(Backend::kUdp, testing::rig_scenario(), {});
  rig.run(5);
  UdpSocket intruder({"127.0.0.1", 0});
  intruder.set_peer(
      UdpEndpoint{"127.0.0.1", static_cast<UdpActuator&>(rig.hardware()).local_port()});
  FeedbackPacket p;
  p.sequence = 5000;
  ASSERT_TRUE(intruder.send(encode(p)));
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
  EXPECT_EQ(udp.hardware().link_counters().accepted, 2999u) << "all but period 0";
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

TEST(DriveSimulator, WatchdogCutsTorqueWhenCommandsStopUntilADisabledCommand) {
  DriveSimulatorOptions o;
  o.bind = {"127.0.0.1", 0};
  o.watchdog_periods = 10;
  DriveSimulator drive(testing::rig_scenario(), o);
  UdpSocket controller({"127.0.0.1", 0});
  controller.set_peer(UdpEndpoint{"127.0.0.1", drive.port()});
  CommandPacket c;
  c.flags = kCommandEnable;
  c.setpoint = 0.5f;
  c.sequence = 1;
  ASSERT_TRUE(controller.send(encode(c)));
  ASSERT_TRUE(drive.socket().wait_readable(50'000'000));
  std::int64_t now = 1'000'000'000;
  EXPECT_TRUE(drive.service(now));
  EXPECT_TRUE(drive.drive().enabled());
  const std::int64_t period = 333'333;
  EXPECT_FALSE(drive.service(now + period)) << "waits 1.5 periods for a late command";
  int steps = 0;
  for (int i = 0; i < 40; ++i) {
    now += period * 2;
    if (drive.service(now)) ++steps;
  }
  EXPECT_EQ(steps, 40) << "without commands the drive keeps its own clock";
  EXPECT_TRUE(drive.watchdog_tripped());
  EXPECT_FALSE(drive.drive().enabled());
  EXPECT_EQ(drive.counters().watchdog_trips, 1u);
  SensorSample s;
  ASSERT_TRUE(drive.drive().sample(s));
  EXPECT_TRUE(s.drive_status & kFeedbackWatchdog);
  EXPECT_TRUE(s.drive_status & kFeedbackFault);

  c.sequence = 2;  // still enabled: the trip stays
  ASSERT_TRUE(controller.send(encode(c)));
  ASSERT_TRUE(drive.socket().wait_readable(50'000'000));
  drive.service(now += period);
  EXPECT_TRUE(drive.watchdog_tripped());
  c.sequence = 3;
  c.flags = 0;  // disabled: acknowledged
  ASSERT_TRUE(controller.send(encode(c)));
  ASSERT_TRUE(drive.socket().wait_readable(50'000'000));
  drive.service(now += period);
  EXPECT_FALSE(drive.watchdog_tripped());
}

}  // namespace
}  // namespace seaforce::rt
