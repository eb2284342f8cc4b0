#include "seaforce/config/field_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <string_view>

#include "seaforce/control/controller_config.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_values.hpp"

namespace seaforce {
namespace {

// Counts the direct members of an aggregate: the largest N for which T{x1, ..., xN} compiles
// with arguments that convert to anything. Lets the test notice a field added to a shared
// struct but missing from the table.
struct AnyValue {
  template <class T>
  operator T() const;  // declared only: used in unevaluated contexts
};
template <class T, class... Args>
constexpr std::size_t count_members() {
  if constexpr (requires { T{Args{}..., AnyValue{}}; }) {
    return count_members<T, Args..., AnyValue>();
  } else {
    return sizeof...(Args);
  }
}

std::size_t keys_in(std::string_view section) { return section_keys(section).size(); }

TEST(FieldTable, CoversEveryMemberOfEveryScenarioStruct) {
  EXPECT_EQ(keys_in(""), count_members<Scenario>());
  EXPECT_EQ(keys_in("plant"), count_members<SeaParameters>());
  EXPECT_EQ(keys_in("human"), count_members<HumanParameters>());
  EXPECT_EQ(keys_in("contact"), count_members<ContactParameters>());
  EXPECT_EQ(keys_in("sensors"), count_members<SensorParameters>());
  EXPECT_EQ(keys_in("reference"), count_members<ReferenceParameters>());
  EXPECT_EQ(keys_in("controller.nominal"), count_members<NominalModel>());
  EXPECT_EQ(keys_in("controller.resonator"), count_members<ResonatorConfig>());
  EXPECT_EQ(keys_in("sim"), count_members<SimulationParameters>());
}

// The top-level names a visit() declares (sections once).
struct DeclaredNames {
  template <class M>
  void field(std::string_view name, M&, const FieldSpec&) {
    names.emplace(name);
  }
  template <class S>
  void section(std::string_view name, S&) {
    names.emplace(name);
  }
  std::set<std::string> names;
};

// What the presets of a law declare: the fields a file sets (visit()) and those its kinds set
// (visit_preset(), e.g. ISM's boundary).
template <class Law>
std::size_t declared_members() {
  using Parameters = typename Law::Parameters;
  DeclaredNames declared;
  for (const ControllerRow& row : kControllerRegistry) {
    if (row.law != kLawIndex<Law>) continue;
    Parameters p = std::get<Parameters>(row.preset());
    p.visit(declared);
    if constexpr (requires { p.visit_preset(declared); }) p.visit_preset(declared);
  }
  return declared.names.size();
}

template <class Law>
void expect_every_member_declared() {
  EXPECT_EQ(declared_members<Law>(), count_members<typename Law::Parameters>())
      << Law::LawType::kClassName;
}
template <class... Laws>
void expect_every_member_declared(LawList<Laws...>) {
  (expect_every_member_declared<Laws>(), ...);
}

TEST(FieldTable, EveryMemberOfEveryLawIsDeclared) {
  // A member added to a law's Parameters but not to its visit() is neither validated nor
  // settable from a file (nor an attribute in Python).
  expect_every_member_declared(ControllerLaws{});
}

TEST(FieldTable, TopLevelSectionsAreTheScenarioLayout) {
  const std::vector<std::string> expected = {"name",      "description", "plant",
                                             "human",     "contact",     "sensors",
                                             "reference", "controller",  "sim"};
  EXPECT_EQ(section_keys(""), expected);
  const std::vector<std::string> nested = {"nominal", "resonator"};
  for (const std::string& n : nested) {
    EXPECT_NE(std::find(scenario_sections().begin(), scenario_sections().end(), "controller." + n),
              scenario_sections().end())
        << n;
  }
}

TEST(FieldTable, PublicNamesExist) {
  for (const char* path : {"plant.spring_stiffness",
                           "plant.motor_inertia",
                           "plant.link_inertia",
                           "plant.motor_friction",
                           "human.stiffness",
                           "human.damping",
                           "human.inertia",
                           "human.release_time",
                           "reference.kind",
                           "reference.amplitude",
                           "reference.frequency",
                           "controller.kind",
                           "controller.switching_gain",
                           "controller.nominal.spring_stiffness",
                           "controller.nominal.motor_inertia",
                           "controller.nominal.link_inertia",
                           "controller.nominal.torque_constant",
                           "sim.duration",
                           "sim.control_rate",
                           "sim.seed"}) {
    EXPECT_NE(find_field(path), nullptr) << path;
  }
}

TEST(FieldTable, PathsAreUniqueAndSectionsContiguous) {
  std::set<std::string> seen;
  for (const FieldInfo& f : scenario_fields()) EXPECT_TRUE(seen.insert(f.path).second) << f.path;
  // A section's fields are adjacent, so to_yaml() opens each section once.
  const auto& fields = scenario_fields();
  for (const std::string& section : scenario_sections()) {
    std::vector<std::size_t> at;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (fields[i].path.rfind(section + ".", 0) == 0) at.push_back(i);
    }
    ASSERT_FALSE(at.empty()) << section;
    EXPECT_EQ(at.back() - at.front() + 1, at.size()) << section << " is split";
  }
}

TEST(FieldTable, EveryFieldHasADescriptionAndAllowedValues) {
  for (const FieldInfo& f : scenario_fields()) {
    EXPECT_FALSE(f.description.empty()) << f.path;
    EXPECT_FALSE(f.allowed.empty()) << f.path;
    if (f.type == FieldType::kEnum) {
      EXPECT_GE(f.choices.size(), 2u) << f.path;
    }
  }
}

// The documented range of a plain numeric field is read from Scenario::validate(): it must be
// found for every one, i.e. validate() checks every numeric field with a standard message.
TEST(FieldTable, NumericRangesComeFromScenarioValidate) {
  for (const FieldInfo& f : scenario_fields()) {
    if (f.type != FieldType::kNumber && f.type != FieldType::kNumberOrAuto &&
        f.type != FieldType::kInteger) {
      continue;
    }
    EXPECT_EQ(f.allowed.find("validate"), std::string::npos) << f.path << ": " << f.allowed;
    EXPECT_TRUE(f.allowed.front() == '[' || f.allowed.front() == '(' || f.path == "contact.side")
        << f.path << ": " << f.allowed;
  }
  EXPECT_EQ(find_field("plant.spring_stiffness")->allowed, "(0, 1e+06]");
  EXPECT_EQ(find_field("controller.lambda1")->allowed, "(0, 1e+05] or auto");
  EXPECT_EQ(find_field("sim.plant_substeps")->allowed, "[1, 1000]");
}

// The unit in the table and the unit validate() prints agree, so messages and docs speak alike.
TEST(FieldTable, UnitsAgreeWithScenarioValidate) {
  for (const FieldInfo& f : scenario_fields()) {
    if (f.type != FieldType::kNumber) continue;
    Scenario s = default_scenario_for(f);
    f.set(s, "-1e300");
    const auto problem = s.validate();
    if (!problem || problem->rfind(f.path + " = ", 0) != 0) continue;
    const auto close = problem->find_first_of("])", problem->find("allowed ") + 9);
    if (close == std::string::npos) continue;
    std::string unit = problem->substr(close + 1);
    if (!unit.empty() && unit.front() == ' ') unit.erase(0, 1);
    unit = unit.substr(0, unit.find(" ("));  // "s (sim.duration)" -> "s"
    EXPECT_EQ(unit, f.unit) << f.path << ": " << *problem;
  }
}

TEST(FieldTable, DefaultScenarioIsValid) { EXPECT_EQ(Scenario{}.validate(), std::nullopt); }

TEST(FieldTable, EveryFieldReadsBackWhatItWrites) {
  for (const FieldInfo& f : scenario_fields()) {
    const Scenario s = default_scenario_for(f);
    const std::string text = f.get(s);
    Scenario copy = s;
    f.set(copy, text);
    EXPECT_EQ(f.get(copy), text) << f.path;
  }
}

TEST(FieldTable, ControllerNamesMatchTheControlLibrary) {
  const FieldInfo* kind = find_field("controller.kind");
  ASSERT_NE(kind, nullptr);
  for (std::size_t i = 0; i < kind->choices.size(); ++i) {
    EXPECT_EQ(to_string(static_cast<ControllerKind>(i)), kind->choices[i]);
  }
  EXPECT_EQ(to_string(static_cast<ControllerKind>(kind->choices.size())), "unknown");
}

TEST(FieldTable, SetFieldParsesEachType) {
  Scenario s;
  set_field(s, "plant.spring_stiffness", "2.5e0");
  EXPECT_EQ(s.plant.spring_stiffness, 2.5);
  set_field(s, "controller.lambda1", "auto");
  EXPECT_TRUE(std::isnan(*find_number(s.controller, "lambda1")));
  set_field(s, "controller.lambda2", "+1200");
  EXPECT_EQ(*find_number(s.controller, "lambda2"), 1200.0);
  set_field(s, "sim.plant_substeps", "7");
  EXPECT_EQ(s.sim.plant_substeps, 7);
  set_field(s, "sim.seed", "18446744073709551615");
  EXPECT_EQ(s.sim.seed, 18446744073709551615ull);
  set_field(s, "contact.enabled", "True");
  EXPECT_TRUE(s.contact.enabled);
  set_field(s, "reference.kind", "chirp");
  EXPECT_EQ(s.reference.kind, ReferenceKind::kChirp);
  set_field(s, "sim.engine", "mujoco");
  EXPECT_EQ(s.sim.engine, PlantEngineKind::kMujoco);
  set_field(s, "name", "a: b # c");
  EXPECT_EQ(s.name, "a: b # c");
  EXPECT_EQ(get_field(s, "controller.lambda1"), "auto");
  EXPECT_EQ(get_field(s, "contact.enabled"), "true");
  EXPECT_EQ(get_field(s, "sim.engine"), "mujoco");
}

TEST(FieldTable, NumbersRoundTripExactly) {
  Scenario s;
  s.plant.motor_inertia = 0.1 + 0.2;  // not a short decimal
  Scenario t;
  set_field(t, "plant.motor_inertia", get_field(s, "plant.motor_inertia"));
  EXPECT_EQ(t.plant.motor_inertia, s.plant.motor_inertia);
}

TEST(FieldTable, UnknownPathSuggestsTheClosestName) {
  Scenario s;
  try {
    set_field(s, "plant.spring_stifness", "1");
    FAIL() << "accepted an unknown path";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "unknown key 'plant.spring_stifness' (did you mean 'plant.spring_stiffness'?)");
  }
  EXPECT_EQ(unknown_key_message("controler"),
            "unknown key 'controler' (did you mean 'controller'?)");
  EXPECT_EQ(unknown_key_message("plant.switching_gain"),
            "unknown key 'plant.switching_gain' (did you mean 'controller.switching_gain'?)");
  EXPECT_NE(unknown_key_message("sim.zzzzzzzzzz").find("sim has: duration, control_rate"),
            std::string::npos);
}

}  // namespace
}  // namespace seaforce
