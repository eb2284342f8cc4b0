// Every controller key with every controller kind: a key is accepted exactly when the kind's
// law declares it, and otherwise refused with a message naming the key and the kind.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "seaforce/config/field_table.hpp"
#include "seaforce/config/scenario_builder.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/control/controller_registry.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_values.hpp"

namespace seaforce {
namespace {

// What the kind's law declares, from its own visit() (not from the field table under test).
bool law_declares(const ControllerRow& row, std::string_view key) {
  const std::vector<FieldValue> fields =
      std::visit([](const auto& p) { return field_values(p); }, row.preset());
  for (const FieldValue& f : fields) {
    if ("controller." + f.path == key) return true;
  }
  return false;
}

TEST(ControllerKeys, EveryKeyIsAcceptedExactlyByTheKindsWhoseLawDeclaresIt) {
  std::size_t keys = 0, refusals = 0;
  for (const FieldInfo& f : scenario_fields()) {
    if (!f.path.starts_with("controller.") || f.path == "controller.kind") continue;
    ++keys;
    const std::string value = f.default_value();  // a valid value of the field
    for (const ControllerRow& row : kControllerRegistry) {
      const std::string file = "controller:\n  kind: " + std::string(row.name) + "\n" + "  " +
                               f.path.substr(std::string("controller.").size()) + ": " + value +
                               "\n";
      std::string error;
      try {
        (void)load_scenario_string(file, "keys.yaml");
      } catch (const ConfigError& e) {
        error = e.what();
      }
      if (law_declares(row, f.path)) {
        EXPECT_EQ(error, "") << f.path << " with kind " << row.name;
      } else {
        ++refusals;
        EXPECT_NE(error.find(f.path), std::string::npos) << row.name << ": " << error;
        EXPECT_NE(error.find("kind '" + std::string(row.name) + "'"), std::string::npos)
            << f.path << ": " << error;
      }
    }
  }
  EXPECT_GT(keys, 30u);
  EXPECT_GT(refusals, keys);  // most keys belong to one family of laws
}

TEST(ControllerKeys, AnOverrideOfAnotherKindsKeyNamesTheKeyTheKindAndWhatItAccepts) {
  ScenarioBuilder b;
  b.apply_override("controller.kind=pid");
  try {
    b.apply_override("controller.switching_gain=0.3");
    FAIL();
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("controller.switching_gain is not a field of controller kind 'pid'"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("it is used by sm, ism, ila, ilar"), std::string::npos) << what;
    EXPECT_NE(what.find("pid accepts: kind, nominal, torque_limit, p_gain"), std::string::npos)
        << what;
  }
}

TEST(ControllerKeys, TheKindIsAppliedFirstWhereverTheFileWritesIt) {
  const Scenario s =
      load_scenario_string("controller:\n  p_gain: 5.0\n  kind: pid\n", "order.yaml");
  EXPECT_EQ(s.controller.kind(), ControllerKind::kPid);
  EXPECT_EQ(*find_number(s.controller, "p_gain"), 5.0);
}

TEST(ControllerKeys, AKindOverrideAfterAFileKeepsTheValuesSetForFieldsItShares) {
  // sm with g = 0 (configs/zero_gain_mismatch.yaml's law) run as ism: g stays 0, the integral
  // surface's own fields are ISM's preset; then as pd: no switching gain, PD's preset gains.
  ScenarioBuilder b;
  b.merge_yaml("controller:\n  kind: sm\n  switching_gain: 0.0\n", "sm.yaml");
  b.apply_override("controller.kind=ism");
  const Scenario ism = b.build();
  EXPECT_EQ(*find_number(ism.controller, "switching_gain"), 0.0);
  EXPECT_EQ(*find_number(ism.controller, "reset_threshold"), 30.0);
  b.apply_override("controller.kind=pd");
  const Scenario pd = b.build();
  EXPECT_EQ(find_number(pd.controller, "switching_gain"), nullptr);
  EXPECT_EQ(*find_number(pd.controller, "p_gain"), 1.3);
}

bool refused(const std::string& yaml) {
  try {
    (void)load_scenario_string(yaml, "bug.yaml");
  } catch (const ConfigError&) {
    return true;
  }
  return false;
}

TEST(ControllerKeys, TheKeysIssue10NamesAreRefused) {
  // Accepted and ignored before the laws declared their fields (this test fails there).
  const std::string kind = "controller:\n  kind: ";
  for (const char* k : {"pid", "stw", "adaptive"}) {
    EXPECT_TRUE(refused(kind + k + "\n  switching_gain: 0.3\n")) << k;
  }
  for (const char* k : {"sm", "ism"})
    EXPECT_TRUE(refused(kind + k + "\n  boundary_layer: 15\n")) << k;
  for (const char* k : {"sm", "ism", "ila", "pid"}) {
    EXPECT_TRUE(refused(kind + k + "\n  resonator:\n    gain: 0.3\n")) << k;
  }
  EXPECT_TRUE(refused(kind + "sm\n  lambda2: 900\n"));  // SM's lambda1 is its only surface gain
}

}  // namespace
}  // namespace seaforce
