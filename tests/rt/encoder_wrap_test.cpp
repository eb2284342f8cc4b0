// Encoder counters and sequence numbers that wrap at 2^16 and 2^32, in both directions, through
// both backends: the controller sees exactly what it sees without any wrap.

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>
#include <vector>

#include "rt_rig.hpp"

namespace seaforce::rt {
namespace {

using testing::Backend;
using testing::Rig;
using testing::RigOptions;

constexpr int kPeriods = 3000;  // 1 s: four periods of the 4 Hz reference, hold and release

std::vector<TraceRecord> run(Backend backend, const RigOptions& options) {
  Rig<> rig(backend, testing::rig_scenario(), options);
  rig.supervisor().request_enable();
  std::vector<TraceRecord> trace;
  for (int i = 0; i < kPeriods; ++i) trace.push_back(rig.step());
  EXPECT_EQ(rig.supervisor().state(), SupervisorState::kActive)
      << to_string(rig.supervisor().latched());
  EXPECT_EQ(rig.supervisor().counters().spikes_rejected, 0u);
  return trace;
}

class CounterWrap : public ::testing::TestWithParam<std::tuple<Backend, int>> {};

TEST_P(CounterWrap, EncoderCountersWrappingBothWaysChangeNothing) {
  const auto [backend, bits] = GetParam();
  const std::uint32_t wrap_distance = 300;  // counts between the zero position and the wrap
  RigOptions plain;
  plain.drive.counter_bits = bits;
  RigOptions wrapped = plain;
  wrapped.drive.counter_offset = counter_mask(bits) - wrap_distance + 1;  // 2^bits - 300

  const auto reference = run(backend, plain);
  const auto shifted = run(backend, wrapped);
  const double rad_per_count = 2.0 * kPi / 20000.0;
  int forwards = 0;
  int backwards = 0;
  for (std::size_t i = 1; i < reference.size(); ++i) {
    ASSERT_EQ(shifted[i].theta_m, reference[i].theta_m) << "period " << i;
    ASSERT_EQ(shifted[i].theta_h, reference[i].theta_h) << "period " << i;
    ASSERT_EQ(shifted[i].tau_command, reference[i].tau_command) << "period " << i;
    // The raw counter wraps where the angle crosses +wrap_distance counts.
    const auto before = std::llround(reference[i - 1].theta_m / rad_per_count);
    const auto after = std::llround(reference[i].theta_m / rad_per_count);
    if (before < wrap_distance && after >= wrap_distance) ++forwards;
    if (before >= wrap_distance && after < wrap_distance) ++backwards;
  }
  EXPECT_GT(forwards, 0) << "the motor encoder must wrap forwards";
  EXPECT_GT(backwards, 0) << "and backwards";
}

TEST_P(CounterWrap, SequenceNumbersWrappingAreNeitherLostNorRepeated) {
  const auto [backend, bits] = GetParam();
  RigOptions o;
  o.drive.sequence_bits = bits;
  o.drive.sequence_offset = counter_mask(bits) - 99;  // wraps after 100 samples
  Rig<> rig(backend, testing::rig_scenario(), o);
  rig.supervisor().request_enable();
  rig.run(1000);
  const SupervisorCounters& c = rig.supervisor().counters();
  EXPECT_EQ(rig.supervisor().state(), SupervisorState::kActive);
  EXPECT_EQ(c.lost, 0u);
  EXPECT_EQ(c.repeated, 0u);
  EXPECT_EQ(c.accepted, 1000u) << "udp: period 0 reads the handshake's confirming feedback";
  if (backend == Backend::kUdp) {
    EXPECT_EQ(rig.hardware().link_counters().sessions, 1u);
    EXPECT_EQ(rig.hardware().link_counters().lost, 0u);
  }
}

std::string name(const ::testing::TestParamInfo<std::tuple<Backend, int>>& info) {
  return testing::backend_name(std::get<0>(info.param)) + "_" +
         std::to_string(std::get<1>(info.param)) + "bit";
}

INSTANTIATE_TEST_SUITE_P(BothBackends, CounterWrap,
                         ::testing::Combine(::testing::Values(Backend::kSim, Backend::kUdp),
                                            ::testing::Values(16, 32)),
                         name);

}  // namespace
}  // namespace seaforce::rt
