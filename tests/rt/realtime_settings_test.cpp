// The settings declared in visit() (rt/settings.hpp): text in and out of every member type,
// unknown keys and bad text refused naming the key, ranges checked from the declarations.

#include "seaforce/rt/realtime_settings.hpp"

#include <gtest/gtest.h>

#include "seaforce/core/config_error.hpp"
#include "seaforce/rt/safety_supervisor.hpp"
#include "seaforce/rt/settings.hpp"

namespace seaforce::rt {
namespace {

TEST(RealtimeSettings, SetsEveryKindOfField) {
  SupervisorConfig c;
  set_setting(c, "supervisor", "missing_limit", "7");
  set_setting(c, "supervisor", "torque_limit", "1.5");
  set_setting(c, "supervisor", "reaction", "zero_torque");
  set_setting(c, "supervisor", "encoders.counter_bits", "16");
  set_setting(c, "supervisor", "anomaly_flags", "3");
  EXPECT_EQ(c.missing_limit, 7);
  EXPECT_DOUBLE_EQ(c.torque_limit, 1.5);
  EXPECT_EQ(c.reaction, SafeReaction::kZeroTorque);
  EXPECT_EQ(c.encoders.counter_bits, 16);
  EXPECT_EQ(c.anomaly_flags, 3);
  RunnerSettings r;
  set_setting(r, "realtime.runner", "lock_memory", "false");
  set_setting(r, "realtime.runner", "mode", "current");
  EXPECT_FALSE(r.lock_memory);
  EXPECT_EQ(r.mode, CommandMode::kCurrent);
}

TEST(RealtimeSettings, RefusesUnknownKeysAndBadTextNamingThem) {
  SupervisorConfig c;
  try {
    set_setting(c, "supervisor", "missing_limt", "7");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'supervisor.missing_limt'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("missing_limit"), std::string::npos);
  }
  EXPECT_THROW(set_setting(c, "supervisor", "missing_limit", "seven"), ConfigError);
  EXPECT_THROW(set_setting(c, "supervisor", "missing_limit", "3000000000"), ConfigError);
  EXPECT_THROW(set_setting(c, "supervisor", "torque_limit", "1.5x"), ConfigError);
  EXPECT_THROW(set_setting(c, "supervisor", "torque_limit", "nan"), ConfigError);
  EXPECT_THROW(set_setting(c, "supervisor", "reaction", "brake"), ConfigError);
  LinkSettings link;
  EXPECT_THROW(set_setting(link, "realtime.link", "counter_offset", "-1"), ConfigError);
  RunnerSettings r;
  EXPECT_THROW(set_setting(r, "realtime.runner", "lock_memory", "1"), ConfigError);
}

TEST(RealtimeSettings, EveryFieldPrintsAndSetsBackTheSameValue) {
  SupervisorConfig c;
  c.reaction = SafeReaction::kZeroTorque;
  c.limit_cycle_rms = 0.35;
  c.oscillation_window = 900;
  SupervisorConfig d;
  for (const SettingValue& v : setting_values(c)) set_setting(d, "supervisor", v.path, v.text);
  const auto a = setting_values(c);
  const auto b = setting_values(d);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].text, b[i].text) << a[i].path;
}

TEST(RealtimeSettings, AValueOutsideItsDeclaredRangeIsNamedWithTheRangeAndUnit) {
  SupervisorConfig c;
  c.missing_limit = -1;
  const std::optional<ValidationError> e = check_fields(c, "realtime.supervisor");
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->path, "realtime.supervisor.missing_limit");
  EXPECT_EQ(e->value, "-1");
  EXPECT_EQ(e->allowed, "[0, 100000000]");
  EXPECT_EQ(e->unit, "samples");
  EXPECT_EQ(c.validate(), e->message().substr(std::string("realtime.").size()));

  c = SupervisorConfig{};
  c.watchdog_timeout = 0.0;
  ASSERT_TRUE(c.validate().has_value());
  EXPECT_EQ(*c.validate(), "supervisor.watchdog_timeout = 0 is out of range: allowed (0, 10] s");
}

TEST(RealtimeSettings, TheRulesBetweenFieldsStayInValidate) {
  SupervisorConfig c;
  c.oscillation_window = 10;
  c.oscillation_reversals = 11;
  EXPECT_FALSE(check_fields(c, "supervisor").has_value());
  ASSERT_TRUE(c.validate().has_value());
  EXPECT_NE(c.validate()->find("supervisor.oscillation_reversals"), std::string::npos);
  c = SupervisorConfig{};
  c.torque_limit = 0.2;  // below the default reaction_torque_cap, 0.3
  ASSERT_TRUE(c.validate().has_value());
  EXPECT_NE(c.validate()->find("supervisor.reaction_torque_cap"), std::string::npos);
  EXPECT_FALSE(SupervisorConfig{}.validate().has_value());
}

}  // namespace
}  // namespace seaforce::rt
