#include "seaforce/rt/supervisor_fields.hpp"

#include <gtest/gtest.h>

#include "seaforce/core/config_error.hpp"

namespace seaforce::rt {
namespace {

TEST(SupervisorFields, SetsEveryKindOfField) {
  SupervisorConfig c;
  set_supervisor_field(c, "missing_limit=7");
  set_supervisor_field(c, "supervisor.torque_limit=1.5");
  set_supervisor_field(c, "reaction=zero_torque");
  set_supervisor_field(c, "encoders.counter_bits=16");
  EXPECT_EQ(c.missing_limit, 7);
  EXPECT_DOUBLE_EQ(c.torque_limit, 1.5);
  EXPECT_EQ(c.reaction, SafeReaction::kZeroTorque);
  EXPECT_EQ(c.encoders.counter_bits, 16);
}

TEST(SupervisorFields, TheOscillationAndReactionLimitsAreSettable) {
  SupervisorConfig c;
  set_supervisor_field(c, "saturation_level=0.9");
  set_supervisor_field(c, "oscillation_window=900");
  set_supervisor_field(c, "oscillation_duty=0.4");
  set_supervisor_field(c, "oscillation_reversals=6");
  set_supervisor_field(c, "growth_half_cycles=3");
  set_supervisor_field(c, "growth_floor=0.3");
  set_supervisor_field(c, "reaction_damping_time=0.25");
  EXPECT_DOUBLE_EQ(c.saturation_level, 0.9);
  EXPECT_EQ(c.oscillation_window, 900);
  EXPECT_DOUBLE_EQ(c.oscillation_duty, 0.4);
  EXPECT_EQ(c.oscillation_reversals, 6);
  EXPECT_EQ(c.growth_half_cycles, 3);
  EXPECT_DOUBLE_EQ(c.growth_floor, 0.3);
  EXPECT_DOUBLE_EQ(c.reaction_damping_time, 0.25);
  EXPECT_FALSE(c.validate().has_value());
  c.oscillation_window = 100000;
  ASSERT_TRUE(c.validate().has_value());
  EXPECT_NE(c.validate()->find("supervisor.oscillation_window"), std::string::npos);
}

TEST(SupervisorFields, RejectsUnknownKeysAndBadValuesNamingThem) {
  SupervisorConfig c;
  try {
    set_supervisor_field(c, "missing_limt=7");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("supervisor.missing_limt"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("missing_limit"), std::string::npos);
  }
  EXPECT_THROW(set_supervisor_field(c, "missing_limit=seven"), ConfigError);
  EXPECT_THROW(set_supervisor_field(c, "torque_limit=1.5x"), ConfigError);
  EXPECT_THROW(set_supervisor_field(c, "reaction=brake"), ConfigError);
  EXPECT_THROW(set_supervisor_field(c, "torque_limit"), ConfigError);
}

TEST(SupervisorFields, EveryFieldPrintsAndSetsBackTheSameValue) {
  SupervisorConfig c;
  c.reaction = SafeReaction::kZeroTorque;
  c.spike_margin = 3.5;
  SupervisorConfig d;
  for (const auto& [key, value] : supervisor_fields(c)) set_supervisor_field(d, key + "=" + value);
  EXPECT_EQ(supervisor_fields(d), supervisor_fields(c));
  EXPECT_EQ(supervisor_field_names().size(), supervisor_fields(c).size());
}

}  // namespace
}  // namespace seaforce::rt
