#include "seaforce/config/controller_yaml.hpp"

#include <gtest/gtest.h>

#include <string>

#include "seaforce/config/field_table.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

std::string error_of(auto&& load) {
  try {
    load();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

/// The message without its "source:line: " prefix.
std::string after_line(const std::string& message) {
  const auto colon = message.find(": ");
  return colon == std::string::npos ? message : message.substr(colon + 2);
}

TEST(ControllerYaml, ASectionIsReadAsTheScenarioFileReadsItsControllerSection) {
  const ControllerConfig c =
      load_controller_yaml("kind: ilar\nswitching_gain: 0.4\nresonator:\n  gain: 0.3\n", "c.yaml");
  Scenario s = load_scenario_string(
      "controller:\n  kind: ilar\n  switching_gain: 0.4\n  resonator:\n    gain: 0.3\n", "s.yaml");
  Scenario from_section;
  from_section.controller = c;
  EXPECT_TRUE(same_fields(from_section, s));
  EXPECT_EQ(get_field(from_section, "controller.resonator.gain"), "0.3");
}

TEST(ControllerYaml, ABadFieldGetsTheScenarioFilesMessageAtItsOwnLine) {
  for (const std::string& bad :
       {std::string("switching_gain: -1"), std::string("switching_gian: 0.4"),
        std::string("p_gain: 1"), std::string("resonator: 3")}) {
    SCOPED_TRACE(bad);
    const std::string section = error_of(
        [&] { (void)load_controller_yaml("kind: ilar\n" + bad + "\n", "controller_yaml"); });
    const std::string file = error_of([&] {
      (void)load_scenario_string("controller:\n  kind: ilar\n  " + bad + "\n", "s.yaml");
    });
    ASSERT_FALSE(section.empty());
    EXPECT_EQ(section.rfind("controller_yaml:2: ", 0), 0u) << section;
    EXPECT_EQ(file.rfind("s.yaml:3: ", 0), 0u) << file;
    EXPECT_EQ(after_line(section), after_line(file));
  }
}

TEST(ControllerYaml, ASectionThatIsNotAMapIsRefused) {
  const std::string message = error_of([] { (void)load_controller_yaml("- 1\n", "c.yaml"); });
  EXPECT_NE(message.find("the section controller must be a map of its keys (kind, "),
            std::string::npos)
      << message;
}

TEST(ControllerYaml, WrittenSectionsReadBackToTheSameFieldsForEveryKind) {
  for (const ControllerRow& row : kControllerRegistry) {
    SCOPED_TRACE(std::string(row.name));
    ControllerConfig c(row.kind);
    c.nominal().spring_stiffness = 1.3;  // not the plant's: must be written, not follow it
    c.torque_limit() = 1.25;
    const std::string text = controller_to_yaml(c);
    Scenario written;
    written.controller = c;
    Scenario read;
    read.controller = load_controller_yaml(text, "controller.yaml");
    EXPECT_TRUE(same_fields(written, read)) << text;
    EXPECT_EQ(text.find("\ncontroller:\n"), std::string::npos) << text;
  }
}

}  // namespace
}  // namespace seaforce
