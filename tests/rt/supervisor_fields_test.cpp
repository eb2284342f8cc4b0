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
